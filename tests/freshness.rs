//! The committed `results/` and `paper_figures/` are what the pipeline produces
//! from the committed data: regenerate everything in a scratch copy and compare
//! byte for byte (tables, models, REPORT.md, figures; the manifest without the
//! git revision, which a scratch copy outside git cannot know, and the
//! measured costs).
//!
//! And a clone is fresh: the committed files match the committed manifest, so
//! a copy without the cache has nothing to run.
//!
//! When this fails after a deliberate change, regenerate and commit:
//! `cargo run --release -- run pipeline.yaml`.

mod common;

use common::{copy_dir, published_files, repo};
use mavpc_engine::{Engine, Freshness, Pipeline, RunOptions, SilentReporter};

#[test]
fn a_clone_without_the_cache_is_fresh_and_a_run_is_a_no_op() {
    let scratch = common::scratch_dir("clone");
    let dir = scratch.path().to_path_buf();
    for d in ["data", "paper_figures"] {
        copy_dir(&repo().join(d), &dir.join(d));
    }
    // What git checks out of results/: everything but the (ignored) cache.
    std::fs::create_dir_all(dir.join("results")).unwrap();
    for entry in std::fs::read_dir(repo().join("results")).unwrap().flatten() {
        let dest = dir.join("results").join(entry.file_name());
        if entry.file_name() == ".cache" {
            continue;
        } else if entry.path().is_dir() {
            copy_dir(&entry.path(), &dest);
        } else {
            std::fs::copy(entry.path(), dest).unwrap();
        }
    }
    std::fs::copy(repo().join("pipeline.yaml"), dir.join("pipeline.yaml")).unwrap();
    let committed = published_files(&dir, &[]);
    let p = Pipeline::load(&dir.join("pipeline.yaml"), &mavpc::registry()).unwrap();
    let status = Engine::new(&p).status(&[], false).unwrap();
    let stale: Vec<_> = status
        .steps
        .iter()
        .filter(|(_, f)| !matches!(f, Freshness::Fresh { .. }))
        .collect();
    assert!(stale.is_empty(), "stale in a clone: {stale:?}");
    let summary = Engine::new(&p)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
    let ran: Vec<_> = summary
        .outcomes
        .iter()
        .filter(|(_, o)| !matches!(o, mavpc_engine::Outcome::Cached))
        .collect();
    assert!(ran.is_empty(), "a run in a clone ran {ran:?}");
    let after = published_files(&dir, &[]);
    assert!(after == committed, "a no-op run changed published files");

    // Published elsewhere, only the report (whose links depend on where it
    // is published) is stale: its cached REPORT.md cannot serve both places.
    let elsewhere = Pipeline::load_with(
        &dir.join("pipeline.yaml"),
        &mavpc::registry(),
        &mavpc_engine::Overrides {
            set: Vec::new(),
            results: Some(dir.join("experiments/a")),
        },
    )
    .unwrap();
    let status = Engine::new(&elsewhere).status(&[], false).unwrap();
    let stale: Vec<_> = status
        .steps
        .iter()
        .filter(|(_, f)| !matches!(f, Freshness::Fresh { .. }))
        .map(|(name, _)| name.as_str())
        .collect();
    assert_eq!(stale, vec!["report"], "stale when publishing elsewhere");
}

/// The manifest with every `produced_by` and `cost` removed.
fn manifest_without_producers(bytes: &[u8]) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_slice(bytes).expect("manifest is JSON");
    if let Some(steps) = v.get_mut("steps").and_then(|s| s.as_object_mut()) {
        for step in steps.values_mut() {
            if let Some(o) = step.as_object_mut() {
                o.remove("produced_by");
                o.remove("cost");
            }
        }
    }
    v
}

#[test]
fn committed_results_are_what_the_pipeline_produces() {
    let scratch = common::scratch_dir("freshness");
    let dir = scratch.path().to_path_buf();
    copy_dir(&repo().join("data"), &dir.join("data"));
    std::fs::copy(repo().join("pipeline.yaml"), dir.join("pipeline.yaml")).unwrap();
    let p = Pipeline::load(&dir.join("pipeline.yaml"), &mavpc::registry()).unwrap();
    let summary = Engine::new(&p)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
    assert!(summary.failed().is_empty(), "{:?}", summary.outcomes);

    let fresh = published_files(&dir, &[]);
    let committed = published_files(&repo(), &[]);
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
