//! `results/manifest.json`: for every published file, the step, cache key,
//! input hashes, parameters and program version that produced it.
//!
//! The manifest carries no timestamps, so it changes only when an artifact
//! does. Files a previous complete run published that the pipeline no longer
//! produces (a step removed or renamed) are deleted, so `results/` never holds
//! an artifact nothing accounts for.

use super::cache::{Cache, InputHash, Producer, StepRecord};
use super::config::Pipeline;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

#[derive(Debug, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    pub pipeline: String,
    /// Whether every step of the pipeline is current.
    pub complete: bool,
    pub steps: BTreeMap<String, StepEntry>,
    /// Steps without current artifacts (failed, skipped or not selected).
    pub stale_steps: Vec<String>,
    /// Published path → what produced it.
    pub artifacts: BTreeMap<String, ArtifactEntry>,
}

#[derive(Debug, Serialize, Deserialize)]
pub struct StepEntry {
    pub kind: String,
    pub version: u32,
    pub key: String,
    pub params: serde_json::Value,
    pub inputs: BTreeMap<String, Vec<InputHash>>,
    pub produced_by: Producer,
}

#[derive(Debug, Serialize, Deserialize)]
pub struct ArtifactEntry {
    pub step: String,
    pub artifact: String,
    /// BLAKE3 of the file's content.
    pub hash: String,
    pub key: String,
}

/// The manifest path of a pipeline.
pub fn path(pipeline: &Pipeline) -> PathBuf {
    pipeline.results_dir.join("manifest.json")
}

/// Reads an existing manifest.
pub fn read(pipeline: &Pipeline) -> Option<Manifest> {
    serde_json::from_slice(&std::fs::read(path(pipeline)).ok()?).ok()
}

/// Writes the manifest for the given step records (None: not current).
pub fn write(
    pipeline: &Pipeline,
    cache: &Cache,
    records: &[Option<StepRecord>],
    complete: bool,
) -> anyhow::Result<PathBuf> {
    let mut steps = BTreeMap::new();
    let mut artifacts = BTreeMap::new();
    let mut stale_steps = Vec::new();
    for (step, record) in pipeline.steps.iter().zip(records) {
        let Some(r) = record else {
            stale_steps.push(step.name.clone());
            continue;
        };
        steps.insert(
            step.name.clone(),
            StepEntry {
                kind: r.material.kind.clone(),
                version: r.material.version,
                key: r.key.clone(),
                params: r.material.params.clone(),
                inputs: r.material.inputs.clone(),
                produced_by: r.produced_by.clone(),
            },
        );
        for (name, a) in &r.artifacts {
            for f in &a.files {
                artifacts.insert(
                    f.path.clone(),
                    ArtifactEntry {
                        step: step.name.clone(),
                        artifact: name.clone(),
                        hash: f.content.object.clone(),
                        key: r.key.clone(),
                    },
                );
            }
        }
    }
    if complete {
        if let Some(previous) = read(pipeline) {
            for orphan in previous
                .artifacts
                .keys()
                .filter(|p| !artifacts.contains_key(*p))
            {
                let _ = std::fs::remove_file(pipeline.root.join(orphan));
            }
        }
    }
    let manifest = Manifest {
        format: 1,
        pipeline: std::path::Path::new(&pipeline.file)
            .file_name()
            .map_or_else(
                || pipeline.file.clone(),
                |n| n.to_string_lossy().into_owned(),
            ),
        complete: complete && stale_steps.is_empty(),
        steps,
        stale_steps,
        artifacts,
    };
    let mut bytes = serde_json::to_vec_pretty(&manifest)?;
    bytes.push(b'\n');
    let dest = path(pipeline);
    if std::fs::read(&dest).ok().as_deref() != Some(bytes.as_slice()) {
        std::fs::create_dir_all(&pipeline.results_dir)?;
        cache.write_atomic(&dest, &bytes)?;
    }
    Ok(dest)
}
