//! From comparisons to a verdict for every published table, figure, equation
//! and quoted value.

use crate::comparison::{Interval, Printed, Tolerance};
use crate::context::{Comparison, Context};
use mavpc_published::PublishedEntry;
use mavpc_render::figures::{Figure, Panel, SeriesKind};
use serde::{Deserialize, Serialize};

/// A chapter's assessments: the assessment of a published item, or None if
/// the item is not the chapter's.
pub type AssessFn = fn(&Context, &PublishedEntry) -> Option<Assessment>;

/// The outcome for one published item.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Every compared value within its tolerance.
    Reproduced,
    /// Within tolerance once documented errata of the publication are applied.
    ReproducedAfterErratum,
    /// Differs beyond tolerance for a documented reason (reconstruction limits,
    /// a convention the publication does not state, …).
    Deviates(String),
    /// The publication's values cannot be obtained by any reading we found;
    /// ours are the standard result.
    NotReproducible(String),
    /// No number compared; the item's claims carry the verdict (the
    /// least favourable of them).
    Claim(ClaimVerdict),
    /// Regenerated figure (no numeric comparison possible without the image).
    Regenerated,
    /// Inputs of the analysis quoted by the text: listed, not judged.
    Input,
    /// A photograph or conceptual diagram: listed, not regenerated.
    NotRegenerated(String),
    /// Implemented but outside tolerance with no documented reason: a defect.
    Mismatch,
    /// No artifact yet.
    NotImplemented,
}

impl Verdict {
    pub fn label(&self) -> &'static str {
        match self {
            Verdict::Reproduced => "reproduced",
            Verdict::ReproducedAfterErratum => "reproduced after erratum",
            Verdict::Deviates(_) => "deviates (explained)",
            Verdict::NotReproducible(_) => "not reproducible as printed",
            Verdict::Claim(v) => v.label(),
            Verdict::Regenerated => "regenerated",
            Verdict::Input => "input (listed, not judged)",
            Verdict::NotRegenerated(_) => "not regenerated (photograph/diagram)",
            Verdict::Mismatch => "MISMATCH (unexplained)",
            Verdict::NotImplemented => "not yet implemented",
        }
    }

    /// Dashboard order.
    pub const ORDER: [&'static str; 12] = [
        "reproduced",
        "reproduced after erratum",
        "deviates (explained)",
        "not reproducible as printed",
        "claim supported",
        "claim inconclusive",
        "claim not supported",
        "regenerated",
        "input (listed, not judged)",
        "not regenerated (photograph/diagram)",
        "MISMATCH (unexplained)",
        "not yet implemented",
    ];
}

pub use crate::evidence::Evidence;

/// The verdict on a claim of the text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClaimVerdict {
    Supported,
    Inconclusive,
    NotSupported,
}

impl ClaimVerdict {
    pub const ALL: [ClaimVerdict; 3] = [
        ClaimVerdict::Supported,
        ClaimVerdict::Inconclusive,
        ClaimVerdict::NotSupported,
    ];

    pub fn label(self) -> &'static str {
        match self {
            ClaimVerdict::Supported => "claim supported",
            ClaimVerdict::NotSupported => "claim not supported",
            ClaimVerdict::Inconclusive => "claim inconclusive",
        }
    }
}

/// A statement of the text checked against ours, with its own verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// The claim, quoted or paraphrased.
    pub statement: String,
    pub verdict: ClaimVerdict,
    /// What we measured, with the numbers.
    pub finding: String,
    pub evidence: Evidence,
}

/// A value calibrated (fitted) on published numbers: listed under the
/// report's conventions, and the comparisons with the numbers it was fitted
/// to carry [`Evidence::Fitted`].
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// The parameter and its value (`pc_expand.best_fit_mean_pct = 3.681 %`).
    pub value: String,
    /// The published numbers it was fitted to.
    pub fitted_to: String,
}

/// One of the report's front-page findings and what follows from it.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    pub finding: String,
    pub consequence: String,
}

/// One eigenvalue for the report's compact modes table.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeLine {
    /// The mode (`short period`).
    pub mode: String,
    /// The model and condition (`Eq 6-38, I = 3.5 %`).
    pub condition: String,
    pub real_per_s: f64,
    pub imag_rad_s: f64,
}

/// What an assessor found for one item.
#[derive(Debug, Clone, Default)]
pub struct Assessment {
    pub comparisons: Vec<Comparison>,
    /// Our artifacts shown for this item (names, e.g. `table_4_1`).
    pub ours: Vec<String>,
    pub notes: Vec<String>,
    /// A documented reason why values may lie outside tolerance.
    pub deviation: Option<String>,
    /// The publication's item is not reproducible by any reading (reason).
    pub not_reproducible: Option<String>,
    /// The evidence class of the item's comparisons (a comparison may carry
    /// its own; None is [`Evidence::Independent`]).
    pub evidence: Option<Evidence>,
    pub claims: Vec<Claim>,
    pub calibrations: Vec<Calibration>,
    pub findings: Vec<Finding>,
    pub modes: Vec<ModeLine>,
}

impl Assessment {
    pub fn new(ours: &[&str]) -> Self {
        Self {
            ours: ours.iter().map(|s| (*s).to_owned()).collect(),
            ..Default::default()
        }
    }

    pub fn with(mut self, comparisons: Vec<Comparison>) -> Self {
        self.comparisons.extend(comparisons);
        self
    }

    /// Adds comparisons of their own evidence class (e.g. a fitted variant
    /// beside independent columns).
    pub fn with_evidence(mut self, evidence: Evidence, comparisons: Vec<Comparison>) -> Self {
        self.comparisons
            .extend(comparisons.into_iter().map(|mut c| {
                c.evidence = Some(evidence);
                c
            }));
        self
    }

    /// The evidence class of the item's comparisons.
    pub fn evidence(mut self, evidence: Evidence) -> Self {
        self.evidence = Some(evidence);
        self
    }

    /// The class of the item as a whole.
    pub fn item_evidence(&self) -> Evidence {
        self.evidence.unwrap_or(Evidence::Independent)
    }

    /// The class of one of the item's comparisons.
    pub fn evidence_of(&self, c: &Comparison) -> Evidence {
        c.evidence.unwrap_or_else(|| self.item_evidence())
    }

    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// A claim of the text with its own verdict.
    pub fn claim(
        mut self,
        statement: impl Into<String>,
        verdict: ClaimVerdict,
        finding: impl Into<String>,
        evidence: Evidence,
    ) -> Self {
        self.claims.push(Claim {
            statement: statement.into(),
            verdict,
            finding: finding.into(),
            evidence,
        });
        self
    }

    /// A value calibrated on published numbers (`fitted_to`).
    pub fn calibration(mut self, value: impl Into<String>, fitted_to: impl Into<String>) -> Self {
        self.calibrations.push(Calibration {
            value: value.into(),
            fitted_to: fitted_to.into(),
        });
        self
    }

    /// A finding for the report's front page, with its consequence.
    pub fn finding(mut self, finding: impl Into<String>, consequence: impl Into<String>) -> Self {
        self.findings.push(Finding {
            finding: finding.into(),
            consequence: consequence.into(),
        });
        self
    }

    /// An eigenvalue for the report's compact modes table.
    pub fn mode(
        mut self,
        mode: impl Into<String>,
        condition: impl Into<String>,
        real_per_s: f64,
        imag_rad_s: f64,
    ) -> Self {
        self.modes.push(ModeLine {
            mode: mode.into(),
            condition: condition.into(),
            real_per_s,
            imag_rad_s,
        });
        self
    }

    /// A documented reason why values may lie outside tolerance.
    pub fn deviation(mut self, reason: impl Into<String>) -> Self {
        self.deviation = Some(reason.into());
        self
    }

    /// The publication's item is not reproducible by any reading (reason).
    pub fn not_reproducible(mut self, reason: impl Into<String>) -> Self {
        self.not_reproducible = Some(reason.into());
        self
    }
}

/// The verdict of an assessment, given which of its artifacts exist.
pub fn verdict(ctx: &Context, entry: &PublishedEntry, a: &Assessment) -> Verdict {
    if entry.kind == "figure" && matches!(entry.content.as_deref(), Some("photograph" | "diagram"))
    {
        return Verdict::NotRegenerated(entry.content.clone().unwrap_or_default());
    }
    if a.comparisons.is_empty() && a.claims.is_empty() && a.item_evidence() == Evidence::InputEcho {
        return Verdict::Input;
    }
    if a.ours.is_empty() || a.ours.iter().any(|o| ctx.artifact(o).is_none()) {
        return Verdict::NotImplemented;
    }
    if let Some(reason) = &a.not_reproducible {
        return Verdict::NotReproducible(reason.clone());
    }
    if a.comparisons.is_empty() {
        return match a.claims.iter().map(|c| c.verdict).max() {
            Some(worst) => Verdict::Claim(worst),
            None => Verdict::Regenerated,
        };
    }
    if a.comparisons.iter().all(|c| c.within) {
        return if a.comparisons.iter().any(|c| c.erratum.is_some()) {
            Verdict::ReproducedAfterErratum
        } else {
            Verdict::Reproduced
        };
    }
    match &a.deviation {
        Some(reason) => Verdict::Deviates(reason.clone()),
        None => Verdict::Mismatch,
    }
}

/// Checks that our figure's data lie inside the published axes, panel by
/// panel (published panels in order, or the single `axes`), as notes.
pub fn axis_notes(
    ctx: &Context,
    entry: &PublishedEntry,
    figure: impl mavpc_engine::ArtifactName,
) -> Vec<String> {
    let Some(fig) = ctx.artifact(figure).and_then(|a| a.decode::<Figure>().ok()) else {
        return Vec::new();
    };
    let published = published_y_ranges(entry);
    if published.len() != fig.panels.len() {
        return Vec::new();
    }
    let mut notes = Vec::new();
    for ((quantity, [lo, hi]), panel) in published.iter().zip(&fig.panels) {
        let Some((min, max)) = y_extent(panel) else {
            continue;
        };
        let span = (hi - lo).abs().max(f64::MIN_POSITIVE);
        let outside = min < lo - 0.01 * span || max > hi + 0.01 * span;
        let name = if quantity.is_empty() {
            panel.title.clone()
        } else {
            quantity.clone()
        };
        notes.push(format!(
            "{name}: our data span {} … {}; the published axis is {lo} … {hi}{}",
            short(min),
            short(max),
            if outside {
                " — **outside the published axis**"
            } else {
                " (inside)"
            }
        ));
    }
    notes
}

/// The printed y-axis range of each panel (quantity, [lower, upper]): of the
/// published panels in order, or of the single `axes` (with no quantity).
fn published_y_ranges(entry: &PublishedEntry) -> Vec<(String, [f64; 2])> {
    if entry.panels.is_empty() {
        return entry
            .axes
            .get("y")
            .and_then(|a| range(&a.range))
            .map(|r| vec![(String::new(), r)])
            .unwrap_or_default();
    }
    entry
        .panels
        .iter()
        .filter_map(|p| {
            p.axes
                .get("y")
                .and_then(|a| range(&a.range))
                .map(|r| (p.quantity.clone(), r))
        })
        .collect()
}

/// The smallest and largest finite y value of our panel's lines, markers and
/// bands (None if it has none).
fn y_extent(panel: &Panel) -> Option<(f64, f64)> {
    let ys: Vec<f64> = panel
        .series
        .iter()
        .flat_map(|s| match &s.kind {
            SeriesKind::Line { points } | SeriesKind::Markers { points, .. } => {
                points.iter().map(|p| p[1]).collect()
            }
            SeriesKind::Band { lower, upper, .. } => lower.iter().chain(upper).copied().collect(),
            _ => Vec::new(),
        })
        .filter(|v| v.is_finite())
        .collect();
    if ys.is_empty() {
        return None;
    }
    Some(
        ys.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            }),
    )
}

fn range(r: &[String]) -> Option<[f64; 2]> {
    match r {
        [a, b] => Some([Printed::parse(a)?.value, Printed::parse(b)?.value]),
        _ => None,
    }
}

/// A number at four significant figures, for prose.
pub fn short(x: f64) -> String {
    mavpc_render::tables::format_significant(x, 4)
}

/// A regenerated figure with its axis check.
pub fn figure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let mut a = Assessment::new(&[entry.id.as_str()]);
    a.notes.extend(axis_notes(ctx, entry, &entry.id));
    a
}

/// Our value moved by whole turns to the branch nearest the printed angle, so
/// that 359.9° and −0.1° compare as 0.2° apart.
pub fn nearest_branch_deg(ours: Option<f64>, printed: &str) -> Option<f64> {
    let p = Printed::parse(printed)?.value;
    ours.map(|o| o + 360.0 * ((p - o) / 360.0).round())
}

/// A printed structural zero is exact; anything else is compared to half a
/// unit of its last digit.
pub fn printed_tolerance(printed: &str) -> Tolerance {
    match Printed::parse(printed) {
        Some(p) if p.value == 0.0 => Tolerance::Absolute(0.0),
        _ => Tolerance::default(),
    }
}

/// The printed cell of published table `entry` in the row whose first cell is
/// `key`.
pub fn printed_cell<'e>(entry: &'e PublishedEntry, key: &str, column: &str) -> Option<&'e str> {
    entry.cell(entry.row_labelled(key).ok()?, column).ok()
}

/// Printed matrix `symbol` of `entry` (`rows` × `columns`), every entry
/// parsed from the text `text(row, column, printed)` gives (the printed text,
/// or an erratum's correction); None if the size differs or an entry is
/// missing or not a number.
pub fn printed_matrix(
    entry: &PublishedEntry,
    symbol: &str,
    (rows, columns): (usize, usize),
    text: impl Fn(usize, usize, &str) -> Option<String>,
) -> Option<Vec<Vec<Printed>>> {
    let printed = entry.matrices.get(symbol)?;
    if printed.len() != rows || printed.iter().any(|r| r.len() != columns) {
        return None;
    }
    printed
        .iter()
        .enumerate()
        .map(|(i, row)| {
            row.iter()
                .enumerate()
                .map(|(j, t)| Printed::parse(&text(i, j, t)?))
                .collect()
        })
        .collect()
}

/// What a printed matrix entry can stand for: a printed integer (a
/// structural 0, the kinematic 1) is exact, anything else lies within half a
/// unit of its last digit.
pub fn printed_entry_range(p: &Printed) -> Interval {
    if p.value.fract() == 0.0 && !p.text.contains(['.', 'e', 'E']) {
        Interval::exact(p.value)
    } else {
        Interval::printed_value(p)
    }
}

/// The largest relative difference among the comparisons outside tolerance.
pub fn worst_relative(comparisons: &[Comparison]) -> f64 {
    comparisons
        .iter()
        .filter(|c| !c.within && c.relative_difference.is_finite())
        .map(|c| c.relative_difference)
        .fold(0.0, f64::max)
}

pub fn worst_absolute(comparisons: &[&Comparison]) -> f64 {
    comparisons
        .iter()
        .map(|c| c.absolute_difference)
        .fold(0.0, f64::max)
}

/// Every entry of the published matrices (published symbol → our symbol)
/// against our model artifact `ours`.
pub fn matrices(
    ctx: &Context,
    entry: &PublishedEntry,
    ours: &str,
    symbols: &[(&str, &str)],
) -> Vec<Comparison> {
    let mut out = Vec::new();
    for (published, our_symbol) in symbols {
        let Some(rows) = entry.matrices.get(*published) else {
            continue;
        };
        for (i, row) in rows.iter().enumerate() {
            for (j, text) in row.iter().enumerate() {
                let item = format!("{published}({},{})", i + 1, j + 1);
                let value = ctx.matrix_entry(ours, our_symbol, i, j);
                out.extend(ctx.compare(&entry.id, &item, text, value, printed_tolerance(text)));
            }
        }
    }
    out
}
