//! A fresh clone is fresh: the committed manifest is a lock file, and the
//! committed files hold every cache object of the records it lists.
//!
//! `results/.cache` is not committed. When a step's current key has no record
//! in the cache but the committed manifest has one, the record's objects are
//! rebuilt from the published files — each file's bytes verified against the
//! hash the manifest records, and each artifact's JSON image found among its
//! published files (or, for a text, rebuilt as the JSON string of the text and
//! verified likewise). A file edited, missing or of another version makes the
//! step stale; nothing unverified enters the cache.

use super::artifact::Artifact;
use super::cache::StepRecord;
use super::manifest;
use super::publish::json_image;
use std::collections::HashMap;
use std::path::Path;

/// The step records of the committed manifest, by cache key.
#[derive(Default)]
pub struct Committed {
    by_key: HashMap<String, StepRecord>,
    /// Wall seconds of each step's committed run, by step name.
    costs: HashMap<String, f64>,
}

impl Committed {
    /// The records of the manifest at `path` (none if it is absent or of another format).
    pub fn read(path: &Path) -> Self {
        let Some(m) = manifest::read_path(path) else {
            return Self::default();
        };
        let costs = m
            .steps
            .iter()
            .filter_map(|(name, e)| Some((name.clone(), e.cost.as_ref()?.wall_s)))
            .collect();
        let by_key = m
            .steps
            .iter()
            .map(|(name, entry)| (entry.key.clone(), entry.record(name)))
            .filter(|(key, record)| record.material.key() == *key)
            .collect();
        Self { by_key, costs }
    }

    /// What step `name` took in the committed run (wall seconds).
    pub fn cost(&self, name: &str) -> Option<f64> {
        self.costs.get(name).copied()
    }

    /// The committed record for `key`.
    pub fn get(&self, key: &str) -> Option<&StepRecord> {
        self.by_key.get(key)
    }

    /// The key material of the committed run of step `name` (to explain why it
    /// is stale when the cache has no last run).
    pub fn last_run(&self, name: &str) -> Option<&super::cache::KeyMaterial> {
        self.by_key
            .values()
            .map(|r| &r.material)
            .find(|m| m.step == name)
    }
}

/// The bytes of every object of `record`, read from the published files under
/// `root` and verified; an error names the first file that does not match.
pub fn objects(root: &Path, record: &StepRecord) -> Result<Vec<Vec<u8>>, String> {
    let mut objects = Vec::new();
    for (name, artifact) in &record.artifacts {
        let mut value_found = false;
        for file in &artifact.files {
            let bytes = std::fs::read(root.join(&file.path))
                .map_err(|e| format!("committed file `{}`: {e}", file.path))?;
            if bytes.len() as u64 != file.content.size
                || super::cache::hash_bytes(&bytes) != file.content.object
            {
                return Err(format!(
                    "committed file `{}` differs from the manifest",
                    file.path
                ));
            }
            value_found |= file.content == artifact.value;
            objects.push(bytes);
        }
        if !value_found {
            objects.push(text_image(name, artifact, objects.last())?);
        }
    }
    Ok(objects)
}

/// The JSON image of a text artifact, rebuilt from its one published file.
fn text_image(
    name: &str,
    artifact: &super::cache::ArtifactRecord,
    file: Option<&Vec<u8>>,
) -> Result<Vec<u8>, String> {
    let unbuildable = || format!("the data of artifact `{name}` is not among its committed files");
    let text = match (artifact.kind.as_str(), artifact.files.len(), file) {
        ("text", 1, Some(bytes)) => String::from_utf8(bytes.clone()).map_err(|_| unbuildable())?,
        _ => return Err(unbuildable()),
    };
    let image = json_image(&Artifact::Text(text))?;
    if image.len() as u64 != artifact.value.size
        || super::cache::hash_bytes(&image) != artifact.value.object
    {
        return Err(unbuildable());
    }
    Ok(image)
}
