//! The architecture as ARCHITECTURE.md states it, checked against the code:
//! the crate graph (which workspace crate may depend on which, and which
//! heavy crates the numerical layers must never pull in) and the DAG section,
//! which must be what `mavpc dag pipeline.yaml` prints.

mod common;

use common::repo;
use std::collections::{BTreeMap, BTreeSet};

/// Every workspace crate with the workspace crates it may depend on.
const LAYERS: &[(&str, &[&str])] = &[
    ("mavpc-numerics", &[]),
    ("mavpc-yaml", &[]),
    ("mavpc-published", &["mavpc-yaml"]),
    ("mavpc-render", &["mavpc-numerics"]),
    ("mavpc-ingest", &[]),
    ("mavpc-engine", &["mavpc-yaml", "mavpc-render"]),
    ("mavpc-aero", &["mavpc-numerics", "mavpc-yaml"]),
    ("mavpc-case1967", &["mavpc-numerics", "mavpc-yaml"]),
    (
        "mavpc-reconstruct",
        &[
            "mavpc-numerics",
            "mavpc-aero",
            "mavpc-published",
            "mavpc-yaml",
        ],
    ),
    (
        "mavpc-report",
        &["mavpc-engine", "mavpc-render", "mavpc-published"],
    ),
    ("mavpc-steps-ch4", STEP_BASE_AND_INGEST),
    ("mavpc-steps-ch6", STEP_BASE_AND_CH4),
    ("mavpc-steps-pc", STEP_BASE_AND_CH6),
    ("mavpc-steps-ch78", STEP_BASE),
    ("mavpc-steps-case1967", STEP_BASE_AND_CASE),
];

/// What every chapter's steps stand on.
const STEP_BASE: &[&str] = &[
    "mavpc-numerics",
    "mavpc-aero",
    "mavpc-render",
    "mavpc-engine",
    "mavpc-report",
    "mavpc-published",
];
const STEP_BASE_AND_INGEST: &[&str] = &[
    "mavpc-numerics",
    "mavpc-aero",
    "mavpc-render",
    "mavpc-engine",
    "mavpc-report",
    "mavpc-published",
    "mavpc-ingest",
];
const STEP_BASE_AND_CH4: &[&str] = &[
    "mavpc-numerics",
    "mavpc-aero",
    "mavpc-render",
    "mavpc-engine",
    "mavpc-report",
    "mavpc-published",
    "mavpc-steps-ch4",
];
const STEP_BASE_AND_CH6: &[&str] = &[
    "mavpc-numerics",
    "mavpc-aero",
    "mavpc-render",
    "mavpc-engine",
    "mavpc-report",
    "mavpc-published",
    "mavpc-steps-ch6",
];
const STEP_BASE_AND_CASE: &[&str] = &[
    "mavpc-numerics",
    "mavpc-case1967",
    "mavpc-render",
    "mavpc-engine",
    "mavpc-report",
    "mavpc-published",
];

/// Crates that know nothing of files, rendering or the pipeline must not pull
/// in the data-frame, plotting, progress or cache machinery.
const NUMERICAL_LAYERS: &[&str] = &["mavpc-numerics", "mavpc-aero", "mavpc-case1967"];
const HEAVY: &[&str] = &[
    "polars",
    "plotters",
    "indicatif",
    "blake3",
    "clap",
    "mavpc-engine",
];

/// The `[dependencies]` of one manifest (not dev- or build-dependencies).
fn dependencies(manifest: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut in_dependencies = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_dependencies = line == "[dependencies]";
            continue;
        }
        if in_dependencies && !line.is_empty() && !line.starts_with('#') {
            let name = line.split(['.', '=', ' ']).next().unwrap_or_default();
            out.insert(name.to_owned());
        }
    }
    out
}

/// Every member crate's name with its dependencies.
fn members() -> BTreeMap<String, BTreeSet<String>> {
    let mut out = BTreeMap::new();
    let mut dirs = vec![repo().join("crates")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap().flatten() {
            let path = entry.path();
            let manifest = path.join("Cargo.toml");
            if manifest.is_file() {
                let text = std::fs::read_to_string(&manifest).unwrap();
                let name = text
                    .lines()
                    .find_map(|l| l.trim().strip_prefix("name = "))
                    .unwrap()
                    .trim_matches('"')
                    .to_owned();
                out.insert(name, dependencies(&text));
            } else if path.is_dir() {
                dirs.push(path);
            }
        }
    }
    out
}

#[test]
fn each_crate_depends_only_on_the_layers_below_it() {
    let members = members();
    let layers: BTreeMap<&str, &[&str]> = LAYERS.iter().copied().collect();
    assert_eq!(
        members.keys().map(String::as_str).collect::<BTreeSet<_>>(),
        layers.keys().copied().collect::<BTreeSet<_>>(),
        "every workspace crate has its place in LAYERS (and ARCHITECTURE.md)"
    );
    for (name, deps) in &members {
        let allowed = layers[name.as_str()];
        for dep in deps.iter().filter(|d| d.starts_with("mavpc")) {
            assert!(
                allowed.contains(&dep.as_str()),
                "{name} depends on {dep}, which ARCHITECTURE.md does not allow"
            );
        }
    }
    for name in NUMERICAL_LAYERS {
        let heavy: Vec<&String> = members[*name]
            .iter()
            .filter(|d| HEAVY.contains(&d.as_str()))
            .collect();
        assert!(heavy.is_empty(), "{name} must not depend on {heavy:?}");
    }
}

#[test]
fn the_dag_section_is_what_mavpc_dag_prints() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_mavpc"))
        .args(["dag", "pipeline.yaml"])
        .current_dir(repo())
        .output()
        .unwrap();
    assert!(out.status.success());
    let printed = String::from_utf8(out.stdout).unwrap();
    let doc = std::fs::read_to_string(repo().join("ARCHITECTURE.md")).unwrap();
    let begin = "<!-- generated by `mavpc dag pipeline.yaml`: begin -->\n```text\n";
    let end = "```\n<!-- generated by `mavpc dag pipeline.yaml`: end -->";
    let start = doc
        .find(begin)
        .expect("ARCHITECTURE.md has the DAG section")
        + begin.len();
    let stop = doc[start..].find(end).expect("the DAG section is closed") + start;
    assert_eq!(
        &doc[start..stop],
        printed,
        "ARCHITECTURE.md's DAG section is stale: paste the output of `mavpc dag pipeline.yaml`"
    );
}
