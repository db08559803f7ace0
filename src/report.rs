//! Step `report`: every published table, figure, equation and quoted value of
//! the two documents beside ours, with differences, tolerances, verdicts,
//! errata and the conventions in use → `results/REPORT.md`.
//!
//! The only step that reads `data/published/`. It compares; it never feeds a
//! published number back into a result.

use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Publish, Step, StepContext};
use mavpc_published::{PublishedDocument, PublishedEntry};
use mavpc_report::assess::AssessFn;
use mavpc_report::assess::{verdict, Assessment};
use mavpc_report::context::Context;
use mavpc_report::{render, ItemReport};

mavpc_engine::step_params! {
    /// Parameters of `report`.
    pub struct ReportParams {}
}

/// The reproduction report step.
pub struct Report;

impl Step for Report {
    type Params = ReportParams;
    const KIND: &'static str = "report";
    const VERSION: u32 = 8;
    /// REPORT.md links our figures relative to the results directory.
    const READS_LAYOUT: bool = true;
    const SUMMARY: &'static str =
        "REPORT.md: every published table and figure beside ours, verdicts, errata, conventions";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::artifact(
                "artifacts",
                "the artifacts to report on (`step.*` for all of a step's)",
            )
            .many(),
            InputSpec::file(
                "published",
                &["yaml"],
                "the transcribed published values (data/published/*.yaml)",
            )
            .many(),
        ]
    }

    fn outputs(_: &ReportParams) -> Vec<OutputSpec> {
        vec![
            OutputSpec::new(
                "report",
                Publish::Results("REPORT.md".into()),
                "the reproduction report",
            ),
            OutputSpec::table(
                "report_comparisons",
                "every compared number: printed, ours, difference, tolerance, verdict",
            ),
            OutputSpec::table(
                "report_dashboard",
                "how many published items reproduce, per verdict, in the headline and in all",
            ),
            OutputSpec::table(
                "report_items",
                "every published item: verdict, evidence class, headline, values and claims",
            ),
            OutputSpec::table(
                "report_claims",
                "every claim of the text with its verdict and evidence class",
            ),
        ]
    }

    fn run(_: &ReportParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let files = inputs.files("published");
        let texts = files
            .iter()
            .map(|f| Ok((f.path.as_str(), f.text()?)))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let documents = PublishedDocument::parse_all(texts)?;
        let artifacts = inputs.artifacts("artifacts");
        let ctx = Context::new(&artifacts, &documents);
        let mut entries: Vec<&PublishedEntry> = ctx.published_entries().collect();
        entries.sort_by_key(|e| render::sort_key(&e.id));
        let items: Vec<ItemReport> = entries
            .into_iter()
            .filter_map(|entry| {
                let assessment = assess_item(&ctx, entry)?;
                let verdict = verdict(&ctx, entry, &assessment);
                Some(ItemReport {
                    entry,
                    assessment,
                    verdict,
                })
            })
            .collect();
        let mut out = Outputs::new();
        out.text("report", render::markdown(&ctx, &items));
        out.table("report_comparisons", render::comparison_table(&items));
        out.table("report_dashboard", render::dashboard_table(&items));
        out.table("report_items", render::items_table(&items));
        out.table("report_claims", render::claims_table(&items));
        Ok(out)
    }
}

/// Every chapter's assessments, asked in turn for each published item.
const CHAPTERS: [AssessFn; 6] = [
    mavpc_steps_ch4::assess,
    mavpc_steps_pc::assess_chapter_5,
    mavpc_steps_ch6::assess,
    mavpc_steps_pc::assess_section_6_5,
    mavpc_steps_ch78::assess,
    mavpc_steps_case1967::assess,
];

/// The assessment of one published item, or None for items that are inputs or
/// formulas rather than results (they are listed, not judged).
fn assess_item(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    if let Some(a) = CHAPTERS.iter().find_map(|assess| assess(ctx, entry)) {
        return Some(a);
    }
    let id = entry.id.as_str();
    let numbered = id.starts_with("table_")
        || id.starts_with("fig_")
        || id.starts_with("case1967_table_")
        || id.starts_with("case1967_fig_");
    let has_numbers =
        !entry.rows.is_empty() || !entry.values.is_empty() || entry.kind == "matrices";
    if numbered || (id.starts_with("eq_") && has_numbers) {
        // Not assessed yet: shown as regenerated (figures with an artifact) or not implemented.
        return Some(Assessment::new(&[id]));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_engine::UpstreamArtifact;
    use mavpc_render::tables::Table;
    use mavpc_report::assess::Verdict;

    const PUBLISHED: &str = "
source: roberts2012
entries:
  - id: table_4_6
    kind: table
    title: Finding mean slope and standard deviation
    location: Table 4-6
    columns: [beta_deg, lift_curve_slope_N_per_deg]
    rows:
      - ['0', '0.5210']
      - ['Mean', '0.5134']
errata:
  - id: E4.1
    entry: table_4_6
    item: 'Mean: lift_curve_slope_N_per_deg'
    printed: '0.5134'
    corrected: '0.5314'
    evidence: Transposed digits.
";

    fn artifact(slope: f64, mean: f64) -> UpstreamArtifact {
        let mut t = Table::new(
            "t",
            &["statistic", "beta_deg", "lift_curve_slope_N_per_deg"],
        );
        t.push(vec!["slope".into(), 0.0.into(), slope.into()]);
        t.push(vec![
            "mean".into(),
            mavpc_render::tables::Cell::Missing,
            mean.into(),
        ]);
        UpstreamArtifact {
            reference: "static_tunnel.table_4_6".into(),
            hash: "h".into(),
            producer_key: "k".repeat(64),
            kind: "table".into(),
            value: serde_json::to_value(&t).unwrap(),
            published: vec!["results/tables/table_4_6.csv".into()],
        }
    }

    fn verdict_for(slope: f64, mean: f64) -> (Verdict, Vec<bool>) {
        let doc = PublishedDocument::from_yaml_str(PUBLISHED).unwrap();
        let a = artifact(slope, mean);
        let ctx = Context::new(&[&a], &[doc]);
        let entry = ctx.published("table_4_6").unwrap().clone();
        let assessment = assess_item(&ctx, &entry).unwrap();
        let within = assessment.comparisons.iter().map(|c| c.within).collect();
        (verdict(&ctx, &entry, &assessment), within)
    }

    #[test]
    fn verdicts_within_outside_and_after_an_erratum() {
        // The slope rounds to the printed 0.5210; the mean matches the corrected
        // 0.5314 of erratum E4.1, not the printed 0.5134.
        assert_eq!(
            verdict_for(0.52104, 0.53140),
            (Verdict::ReproducedAfterErratum, vec![true, true])
        );
        // A slope outside half a unit of the last digit is a mismatch.
        assert_eq!(
            verdict_for(0.52110, 0.53140),
            (Verdict::Mismatch, vec![false, true])
        );
        // Matching the printed (wrong) mean does not reproduce it: the erratum stands.
        assert_eq!(verdict_for(0.52100, 0.51340).0, Verdict::Mismatch);
    }

    #[test]
    fn items_without_artifacts_are_not_implemented_and_photographs_are_listed() {
        let doc = PublishedDocument::from_yaml_str(
            "source: roberts2012\nentries:\n  - {id: fig_4_1, kind: figure, title: setup, location: Fig 4-1, content: photograph}\n  - {id: fig_6_1, kind: figure, title: roots, location: Fig 6-1, content: plot}\n",
        )
        .unwrap();
        let ctx = Context::new(&[], &[doc]);
        let photo = ctx.published("fig_4_1").unwrap().clone();
        let plot = ctx.published("fig_6_1").unwrap().clone();
        let a = assess_item(&ctx, &photo).unwrap();
        assert!(matches!(
            verdict(&ctx, &photo, &a),
            Verdict::NotRegenerated(_)
        ));
        let a = assess_item(&ctx, &plot).unwrap();
        assert_eq!(verdict(&ctx, &plot, &a), Verdict::NotImplemented);
    }
}
