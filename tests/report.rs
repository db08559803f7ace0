//! The reproduction report: deterministic, complete in its references, and
//! every erratum it lists is used by a comparison.

mod common;

use common::{copy_dir, repo};
use mavpc_engine::{Engine, Pipeline, Publish, RunOptions, SilentReporter};
use mavpc_published::PublishedDocument;
use std::collections::BTreeSet;
use std::sync::OnceLock;

/// The shipped pipeline's report, twice: from a full run in a scratch copy of
/// the project, and from rerunning only the report step there (forced, on the
/// cached upstream artifacts).
struct ShippedReports {
    first: String,
    forced: String,
}

fn shipped_reports() -> &'static ShippedReports {
    static REPORTS: OnceLock<ShippedReports> = OnceLock::new();
    REPORTS.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("mavpc-report-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        copy_dir(&repo().join("data"), &dir.join("data"));
        std::fs::copy(repo().join("pipeline.yaml"), dir.join("pipeline.yaml")).unwrap();
        let p = Pipeline::load(&dir.join("pipeline.yaml"), &mavpc::registry()).unwrap();
        let run = |force: Vec<String>| {
            let options = RunOptions {
                only: vec!["report".into()],
                force,
                ..Default::default()
            };
            let summary = Engine::new(&p).run(&options, &SilentReporter).unwrap();
            assert!(summary.failed().is_empty(), "{:?}", summary.outcomes);
            std::fs::read_to_string(dir.join("results/REPORT.md")).unwrap()
        };
        let first = run(Vec::new());
        let forced = run(vec!["report".into()]);
        let _ = std::fs::remove_dir_all(&dir);
        ShippedReports { first, forced }
    })
}

/// The ids in the first column of the report's errata table.
fn listed_errata(report: &str) -> Vec<&str> {
    let (_, section) = report
        .split_once("## Errata in the publications")
        .expect("REPORT.md has an errata section");
    section
        .lines()
        .take_while(|l| !l.starts_with("## "))
        .filter_map(|l| l.strip_prefix("| ")?.split(" |").next())
        .filter(|id| *id != "id" && !id.starts_with("---"))
        .collect()
}

#[test]
fn the_report_is_byte_identical_across_runs_and_uses_every_erratum() {
    let reports = shipped_reports();
    let first = reports.first.as_str();
    assert!(
        first == reports.forced,
        "two runs produced different reports"
    );
    assert!(first.contains("## Summary"));
    let errata = listed_errata(first);
    assert!(errata.len() >= 20, "errata table unreadable: {errata:?}");
    let (body, _) = first.split_once("## Errata in the publications").unwrap();
    for id in errata {
        assert!(
            body.contains(&format!("({id})")),
            "erratum {id} is listed but no comparison uses it"
        );
    }
}

#[test]
fn every_published_item_is_assessed_and_nothing_is_unexplained() {
    let report = shipped_reports().first.as_str();
    for verdict in ["**not yet implemented**", "**MISMATCH (unexplained)**"] {
        let hits: Vec<&str> = report
            .split("\n### ")
            .filter(|section| section.contains(verdict))
            .filter_map(|section| section.lines().next())
            .collect();
        assert!(hits.is_empty(), "items with verdict {verdict}: {hits:?}");
    }
}

#[test]
fn every_numbered_artifact_of_the_pipeline_has_a_published_counterpart() {
    let published: BTreeSet<String> = std::fs::read_dir(repo().join("data/published"))
        .unwrap()
        .flatten()
        .filter(|e| e.path().extension().is_some_and(|x| x == "yaml"))
        .flat_map(|e| {
            PublishedDocument::load(&e.path())
                .unwrap()
                .entries
                .into_iter()
                .map(|x| x.id)
        })
        .collect();
    let p = Pipeline::load(&repo().join("pipeline.yaml"), &mavpc::registry()).unwrap();
    for step in &p.steps {
        for out in &step.outputs {
            let id = match &out.publish {
                Publish::Table(id) | Publish::Figure(id) | Publish::Model(id) => id,
                _ => continue,
            };
            let numbered = ["table_", "fig_", "eq_", "case1967_table_", "case1967_fig_"]
                .iter()
                .any(|p| {
                    id.strip_prefix(p)
                        .is_some_and(|rest| rest.chars().next().is_some_and(|c| c.is_ascii_digit()))
                });
            if numbered {
                assert!(
                    published.contains(id),
                    "step `{}` publishes `{id}`, which data/published/ does not know",
                    step.name
                );
            }
        }
    }
}
