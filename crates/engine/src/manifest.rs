//! `results/manifest.json`: for every published file, the step, cache key,
//! input hashes, parameters and program version that produced it.
//!
//! It is also the project's lock file: each step entry holds the complete
//! record of the run that produced its artifacts (key material, and per
//! artifact its kind, identity hash, JSON-image object and published files),
//! so a clone without `results/.cache` rebuilds the cache from the committed
//! files, each verified against its hash (`rehydrate`).
//!
//! The manifest carries no timestamps; it changes only when a step reruns
//! (its artifacts, producer or measured cost). Files a previous complete run published that the pipeline no longer
//! produces (a step removed or renamed) are deleted, so `results/` never holds
//! an artifact nothing accounts for.

use super::cache::{ArtifactRecord, Cache, InputHash, KeyMaterial, Producer, StepCost, StepRecord};
use super::config::Pipeline;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The manifest format; 2 added the records (`engine`, `artifacts`, `cost`)
/// and `overrides`.
pub const FORMAT: u32 = 2;

#[derive(Debug, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    pub pipeline: String,
    /// `--set STEP.KEY=VALUE` overrides the run applied on top of the pipeline file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub overrides: Vec<String>,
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
    /// The engine's key version (part of the key material).
    pub engine: u32,
    pub kind: String,
    pub version: u32,
    pub key: String,
    pub params: serde_json::Value,
    pub inputs: BTreeMap<String, Vec<InputHash>>,
    /// The publication directories, for a step whose key includes them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layout: Option<[String; 2]>,
    pub produced_by: Producer,
    /// What the run took (absent for records rebuilt from a clone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cost: Option<StepCost>,
    /// Artifact name → kind, identity hash, JSON image and published files.
    pub artifacts: BTreeMap<String, ArtifactRecord>,
}

impl StepEntry {
    /// The step record this entry describes (the cache's form of it).
    pub fn record(&self, step: &str) -> StepRecord {
        StepRecord {
            key: self.key.clone(),
            material: KeyMaterial {
                engine: self.engine,
                step: step.to_owned(),
                kind: self.kind.clone(),
                version: self.version,
                params: self.params.clone(),
                inputs: self.inputs.clone(),
                layout: self.layout.clone(),
            },
            produced_by: self.produced_by.clone(),
            cost: self.cost.clone(),
            artifacts: self.artifacts.clone(),
        }
    }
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

/// Reads an existing manifest (None if absent, unreadable or of another format).
pub fn read(pipeline: &Pipeline) -> Option<Manifest> {
    read_path(&path(pipeline))
}

/// Reads the manifest at `path`.
pub fn read_path(path: &std::path::Path) -> Option<Manifest> {
    serde_json::from_slice::<Manifest>(&std::fs::read(path).ok()?)
        .ok()
        .filter(|m| m.format == FORMAT)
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
                engine: r.material.engine,
                kind: r.material.kind.clone(),
                version: r.material.version,
                key: r.key.clone(),
                params: r.material.params.clone(),
                inputs: r.material.inputs.clone(),
                layout: r.material.layout.clone(),
                produced_by: r.produced_by.clone(),
                cost: r.cost.clone(),
                artifacts: r.artifacts.clone(),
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
        format: FORMAT,
        overrides: pipeline.overrides.clone(),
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
