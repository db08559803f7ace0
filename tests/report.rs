//! The reproduction report: deterministic, complete in its references, every
//! erratum it lists used by a comparison, its tallies those of its
//! machine-readable twin, fitted values disclosed and out of the headline,
//! every transcribed claim assessed, no long paragraph said twice, and the
//! printed-model controls beside the chain results they check.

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
    /// The twin tables of the first run (CSV rows split into cells).
    items: Vec<Vec<String>>,
    comparisons: Vec<Vec<String>>,
    claims: Vec<Vec<String>>,
}

/// The rows of a CSV written by the render crate (quoted cells may hold commas).
fn csv_rows(text: &str) -> Vec<Vec<String>> {
    text.lines().map(common::split_csv).collect()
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
        let table = |name: &str| {
            csv_rows(
                &std::fs::read_to_string(dir.join(format!("results/tables/{name}.csv"))).unwrap(),
            )
        };
        let (items, comparisons, claims) = (
            table("report_items"),
            table("report_comparisons"),
            table("report_claims"),
        );
        let forced = run(vec!["report".into()]);
        let _ = std::fs::remove_dir_all(&dir);
        ShippedReports {
            first,
            forced,
            items,
            comparisons,
            claims,
        }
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

/// The cells of column `name` of a twin table (header in row 0).
fn column<'t>(rows: &'t [Vec<String>], name: &str) -> Vec<&'t str> {
    let j = rows[0]
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", rows[0]));
    rows[1..].iter().map(|r| r[j].as_str()).collect()
}

/// The section of REPORT.md under heading `heading`, up to the next `## `.
fn section<'r>(report: &'r str, heading: &str) -> &'r str {
    let (_, rest) = report
        .split_once(&format!("\n## {heading}\n"))
        .unwrap_or_else(|| panic!("REPORT.md has no section {heading}"));
    rest.split("\n## ").next().unwrap()
}

/// The classes the headline counts.
const HEADLINE: [&str; 2] = ["independent", "printed_arithmetic"];

#[test]
fn the_summary_tallies_are_those_of_the_machine_readable_twin() {
    let r = shipped_reports();
    let summary = section(&r.first, "Summary");
    let (verdicts, classes, headline) = (
        column(&r.items, "verdict"),
        column(&r.items, "evidence"),
        column(&r.items, "headline"),
    );
    let values = column(&r.items, "values");
    for ((class, h), n) in classes.iter().zip(&headline).zip(&values) {
        let expected = HEADLINE.contains(class) && *n != "0";
        assert_eq!(
            *h == "yes",
            expected,
            "{class} with {n} values: headline {h}"
        );
    }
    let distinct: BTreeSet<&str> = verdicts.iter().copied().collect();
    for verdict in distinct {
        let all = verdicts.iter().filter(|v| **v == verdict).count();
        let in_headline = verdicts
            .iter()
            .zip(&headline)
            .filter(|(v, h)| **v == verdict && **h == "yes")
            .count();
        let row = format!("| {verdict} | {in_headline} | {all} |");
        assert!(summary.contains(&row), "summary lacks `{row}`");
    }
    // Values per evidence class, from the comparisons twin.
    let (evidence, within) = (
        column(&r.comparisons, "evidence"),
        column(&r.comparisons, "within"),
    );
    for (class, label) in [
        ("independent", "independent"),
        ("printed_arithmetic", "arithmetic on printed numbers"),
        ("by_construction", "consistent by construction"),
        ("input_echo", "input echo"),
        ("fitted", "fitted"),
    ] {
        let values = evidence.iter().filter(|e| **e == class).count();
        let ok = evidence
            .iter()
            .zip(&within)
            .filter(|(e, w)| **e == class && **w == "yes")
            .count();
        let row = format!(" | {values} | {ok} |");
        let line = summary
            .lines()
            .find(|l| l.starts_with(&format!("| {label} |")))
            .unwrap_or_else(|| panic!("summary lacks the {label} row"));
        assert!(
            line.ends_with(&row),
            "`{line}` against {values} values, {ok} within"
        );
    }
    assert!(evidence.contains(&"fitted") && evidence.contains(&"by_construction"));
}

#[test]
fn every_fitted_value_is_disclosed_and_left_out_of_the_headline() {
    let r = shipped_reports();
    let conventions = section(&r.first, "Conventions and calibrated values");
    let ids = column(&r.comparisons, "id");
    let fitted: BTreeSet<&str> = ids
        .iter()
        .zip(column(&r.comparisons, "evidence"))
        .filter(|(_, e)| *e == "fitted")
        .map(|(id, _)| *id)
        .collect();
    assert!(
        fitted.contains("table_6_1") && fitted.contains("eq_6_38"),
        "{fitted:?}"
    );
    for id in &fitted {
        let anchor = format!("(#{})", id.replace('_', "-"));
        assert!(
            conventions.contains(&anchor),
            "{id} has fitted comparisons but no calibration in the conventions section"
        );
    }
    for must in [
        "best_fit_mean_pct",
        "trim_alpha_rad",
        "six calibrated values",
    ] {
        assert!(conventions.contains(must), "conventions lack {must}");
    }
    // The headline counts items of independent or arithmetic evidence only.
    for ((id, class), headline) in column(&r.items, "id")
        .iter()
        .zip(column(&r.items, "evidence"))
        .zip(column(&r.items, "headline"))
    {
        if class == "fitted" {
            assert_eq!(headline, "no", "{id} is fitted yet in the headline");
        }
    }
    // The front matter comes before the chapters it governs.
    let at = |h: &str| r.first.find(h).unwrap_or_else(|| panic!("no {h}"));
    assert!(at("## Findings") < at("## Summary"));
    assert!(at("## Conventions and calibrated values") < at("## Chapter 4"));
}

#[test]
fn every_transcribed_claim_is_assessed() {
    let r = shipped_reports();
    let assessed: BTreeSet<&str> = column(&r.items, "id").into_iter().collect();
    for e in std::fs::read_dir(repo().join("data/published"))
        .unwrap()
        .flatten()
    {
        if e.path().extension().is_none_or(|x| x != "yaml") {
            continue;
        }
        for entry in PublishedDocument::load(&e.path()).unwrap().entries {
            if entry.id.contains("prose_") {
                assert!(
                    assessed.contains(entry.id.as_str()),
                    "{} is never assessed",
                    entry.id
                );
            }
        }
    }
    let with_claims: BTreeSet<&str> = column(&r.claims, "id").into_iter().collect();
    for id in [
        "prose_4_nrmsd",
        "prose_4_percentages",
        "fig_4_10",
        "fig_4_11",
        "fig_6_1",
        "prose_6_linearization",
        "table_6_1",
        "case1967_prose_findings",
    ] {
        assert!(with_claims.contains(id), "{id} has no claim verdict");
    }
    for v in column(&r.claims, "verdict") {
        assert!(
            [
                "claim supported",
                "claim not supported",
                "claim inconclusive"
            ]
            .contains(&v),
            "{v}"
        );
    }
}

/// Paragraphs, list items and table cells of a Markdown text.
fn segments(text: &str) -> Vec<&str> {
    text.split("\n\n")
        .flat_map(|block| block.split('\n'))
        .flat_map(|line| line.split(" | "))
        .map(|s| s.trim_start_matches(['-', '|', ' ']).trim())
        .collect()
}

#[test]
fn no_long_paragraph_is_said_twice() {
    let report = shipped_reports().first.as_str();
    let mut seen = BTreeSet::new();
    for s in segments(report) {
        if s.chars().count() > mavpc_report::render::REPEATED_PARAGRAPH_CHARS {
            assert!(seen.insert(s), "said twice: {s}");
        }
    }
}

/// The compared values of item `id` whose name contains `marker`: (their
/// evidence classes, how many are within tolerance).
fn values_named<'r>(r: &'r ShippedReports, id: &str, marker: &str) -> (Vec<&'r str>, usize) {
    let (ids, items) = (column(&r.comparisons, "id"), column(&r.comparisons, "item"));
    let (evidence, within) = (
        column(&r.comparisons, "evidence"),
        column(&r.comparisons, "within"),
    );
    let rows: Vec<usize> = (0..ids.len())
        .filter(|&k| ids[k] == id && items[k].contains(marker))
        .collect();
    (
        rows.iter().map(|&k| evidence[k]).collect(),
        rows.iter().filter(|&&k| within[k] == "yes").count(),
    )
}

#[test]
fn printed_model_controls_stand_beside_the_chain_results() {
    let r = shipped_reports();
    // Tables 6-1…6-4: the parameterized column from the printed Eq 6-40. It
    // misses u/θ (2.4264 against 2.427), α/θ (0.98943 against 0.9891) and
    // the phugoid α phase (8.69° against 8.655°), among others.
    let mut within = 0;
    for id in ["table_6_1", "table_6_2", "table_6_3", "table_6_4"] {
        let (classes, ok) = values_named(r, id, "(printed-model control)");
        assert_eq!(classes, ["printed_arithmetic"; 3], "{id}");
        within += ok;
        // The unfitted clean-shift reading is compared, as independent evidence.
        let (classes, _) = values_named(r, id, "clean shift");
        assert!(
            classes.len() == 18 && classes.iter().all(|c| *c == "independent"),
            "{id}: {classes:?}"
        );
    }
    assert_eq!(within, 7);
    // Eq 8-9: all 30 gains designed on the printed Eq 8-2.
    assert_eq!(
        values_named(r, "eq_8_9", "(printed-model control)").0.len(),
        30
    );
    // Eq 8-2: its longitudinal block follows from the printed Eq 6-40 and,
    // within its rounding, from the printed Eq 6-38.
    for source in ["from the printed Eq 6-40", "from the printed Eq 6-38"] {
        let (classes, ok) = values_named(r, "eq_8_2", source);
        assert_eq!((classes.len(), ok), (36, 36), "{source}");
    }
    // The printed Tables 8-1/8-2 follow their own Eq 8-11 and Eq 8-13.
    for (id, marker) in [("table_8_1", "(Eq 8-11)"), ("prose_8_sensing", "(Eq 8-13)")] {
        assert_eq!(
            values_named(r, id, marker),
            (vec!["printed_arithmetic"], 1),
            "{id}"
        );
    }
}
