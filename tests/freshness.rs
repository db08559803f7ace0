//! The committed `results/` and `paper_figures/` are what the pipeline produces
//! from the committed data: regenerate everything in a scratch copy and compare
//! byte for byte (tables, models, REPORT.md, figures; the manifest without the
//! git revision, which a scratch copy outside git cannot know).
//!
//! When this fails after a deliberate change, regenerate and commit:
//! `cargo run --release -- run pipeline.yaml`.

mod common;

use common::{copy_dir, published_files, repo};
use mavpc_engine::{Engine, Pipeline, RunOptions, SilentReporter};

/// The manifest with every `produced_by` removed.
fn manifest_without_producers(bytes: &[u8]) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_slice(bytes).expect("manifest is JSON");
    if let Some(steps) = v.get_mut("steps").and_then(|s| s.as_object_mut()) {
        for step in steps.values_mut() {
            if let Some(o) = step.as_object_mut() {
                o.remove("produced_by");
            }
        }
    }
    v
}

#[test]
fn committed_results_are_what_the_pipeline_produces() {
    let dir = std::env::temp_dir().join(format!("mavpc-freshness-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    copy_dir(&repo().join("data"), &dir.join("data"));
    std::fs::copy(repo().join("pipeline.yaml"), dir.join("pipeline.yaml")).unwrap();
    let p = Pipeline::load(&dir.join("pipeline.yaml"), &mavpc::registry()).unwrap();
    let summary = Engine::new(&p)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
    assert!(summary.failed().is_empty(), "{:?}", summary.outcomes);

    let fresh = published_files(&dir, &[]);
    let committed = published_files(&repo(), &[]);
    let _ = std::fs::remove_dir_all(&dir);
    let mut stale = Vec::new();
    for (path, bytes) in &fresh {
        let same = match committed.get(path) {
            None => false,
            Some(c) if path == "results/manifest.json" => {
                manifest_without_producers(c) == manifest_without_producers(bytes)
            }
            Some(c) => c == bytes,
        };
        if !same {
            stale.push(path.clone());
        }
    }
    let extra: Vec<&String> = committed
        .keys()
        .filter(|k| !fresh.contains_key(*k))
        .collect();
    assert!(
        stale.is_empty() && extra.is_empty(),
        "committed results are stale; run `cargo run --release -- run pipeline.yaml` and commit.\n\
         differ or missing: {stale:?}\nnot produced any more: {extra:?}"
    );
}
