//! Chapter 6, Sections 6.1–6.4: how each published equation, figure and quoted
//! value of the turbulence-parametric model is compared with ours. (Section 6.5,
//! its polynomial chaos expansion, is assessed by the polynomial chaos steps.)

use crate::avl_scaling::{AVL_SCALING, AVL_SCALING_CONVENTIONS, EQ_6_38};
use crate::linearize::EQ_6_40;
use crate::modal_parametric::{PhugoidSplitRow, FIGURES, PHUGOID_SPLIT};
use mavpc_engine::ModelId;
use mavpc_published::PublishedEntry;
use mavpc_render::tables::format_significant;
use mavpc_report::assess::{
    figure, matrices, printed_cell, printed_tolerance, short, worst_relative, Assessment,
};
use mavpc_report::comparison::{Printed, Tolerance};
use mavpc_report::context::Context;
use mavpc_steps_ch4::dynamic_regression::{CoefficientRow, SWEEP};

/// The assessment of a Chapter 6 (Sec 6.1–6.4) item, if it has one. Inputs of the analysis
/// (the linearization point, the sweep range, the trim speed, the assumed
/// spread: step parameters) are listed, not judged.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        "eq_6_35" => avl_structure(ctx, entry),
        "eq_6_36" => Assessment::new(&[EQ_6_38.id()])
            .with(matrices(ctx, entry, EQ_6_38.id(), &[("A", "A0"), ("B", "B")]))
            .note(
                "Eq 6-36 is an input (data/avl/genmav.yaml). It is compared with the constant matrix of our \
Eq 6-38 (A0 = A_AVL under the ratio rule of Eq 6-37) and its B to check the transcription.",
            ),
        _ if EQ_6_38.is(id) => parametric_model(ctx, entry, EQ_6_38),
        _ if EQ_6_40.is(id) => parametric_model(ctx, entry, EQ_6_40).note(
            "Eq 6-40 is the tangent linearization of Eq 6-38 at 3.5 % (Eq 6-39) from the unrounded coefficients; \
computed from the printed Eq 6-38 digits instead it would miss d(A11) and d(A22) by several units of the last digit.",
        ),
        "eq_6_39" => Assessment::new(&[EQ_6_40.id()])
            .with(ctx.compare_values(
                id,
                &[(
                    "nominal_intensity_pct",
                    ctx.value(EQ_6_40)
                        .and_then(|v| v.get("parameter")?.get("reference")?.as_f64()),
                )],
                Tolerance::default(),
            ))
            .note("The linearization point is an input (linearize's `linearization_intensity_pct`), recorded in our Eq 6-40."),
        "prose_6_phugoid_split" => phugoid_split(ctx, entry),
        // Figs 6-1…6-10 (Sec 6.3–6.4); Figs 6-11 onwards belong to Section 6.5.
        _ if FIGURES.iter().any(|f| f.is(id)) => figure(ctx, entry),
        _ => return None,
    })
}

/// Eq 6-35: the numbers printed in the symbolic AVL matrices (`A_1_4` …).
fn avl_structure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let comparisons = entry
        .values
        .iter()
        .filter_map(|(name, v)| {
            let mut parts = name.split('_');
            let symbol = match parts.next()? {
                "A" => "A0",
                other => other,
            };
            let i: usize = parts.next()?.parse().ok()?;
            let j: usize = parts.next()?.parse().ok()?;
            let ours = ctx.matrix_entry(EQ_6_38, symbol, i - 1, j - 1);
            ctx.compare(
                &entry.id,
                name,
                &v.printed,
                ours,
                printed_tolerance(&v.printed),
            )
        })
        .collect();
    Assessment::new(&[EQ_6_38.id()]).with(comparisons).note(
        "The printed numbers of the symbolic AVL structure (−g, the kinematic row θ̇ = q, no elevator term in θ̇), \
compared with our Eq 6-38 constant matrix; zeros and ones are exact.",
    )
}

/// Eq 6-38 / Eq 6-40 entry by entry, with the reason our I-coefficients
/// differ in the last printed digit.
fn parametric_model(ctx: &Context, entry: &PublishedEntry, ours: ModelId) -> Assessment {
    let symbols: Vec<(&str, &str)> = entry
        .matrices
        .keys()
        .map(|s| (s.as_str(), s.as_str()))
        .collect();
    let comparisons = matrices(ctx, entry, ours.id(), &symbols);
    let worst = worst_relative(&comparisons);
    Assessment::new(&[ours.id(), AVL_SCALING.id(), SWEEP.natural.id()])
        .with(comparisons)
        .deviation(format!(
            "Our intensity coefficients scale with our Table 4-13 intensity terms, which come from the regression on \
the reconstructed tunnel data and agree with the printed Table 4-13 only to its three significant figures ({}). \
The five trim values were calibrated ({}) so that the ratio rule reproduces all 24 printed \
numbers of Eq 6-38/6-40 from the printed Table 4-13 (≤ 0.12 % and ≤ 0.04 %); carried through our regression \
coefficients the worst entry outside half a unit of its last digit differs by {:.2} %. The AVL constant matrix, \
the q and θ columns, B and every structural zero are reproduced.",
            table_4_13_drift(ctx),
            AVL_SCALING_CONVENTIONS.id(),
            100.0 * worst
        ))
}

/// "CL_I ours vs printed (+x %)" for the Table 4-13 terms that carry the
/// intensity dependence of Eq 6-38.
fn table_4_13_drift(ctx: &Context) -> String {
    let Some(printed) = ctx.published(SWEEP.natural.id()) else {
        return "Table 4-13 not transcribed".into();
    };
    let rows: Vec<CoefficientRow> = ctx.rows(&SWEEP.natural);
    let cl: fn(&CoefficientRow) -> f64 = |r| r.cl;
    let cm: fn(&CoefficientRow) -> f64 = |r| r.cm;
    [
        ("I", "CL", cl, "CL_I"),
        ("I^2", "CL", cl, "CL_I²"),
        ("I", "CM", cm, "CM_I"),
        ("ad", "CM", cm, "CM_α̇"),
    ]
    .iter()
    .filter_map(|(term, column, coefficient, name)| {
        let p = Printed::parse(printed_cell(printed, term, column)?)?;
        let ours = rows.iter().find(|r| r.term == *term).map(*coefficient)?;
        Some(format!(
            "{name} {} vs {} ({:+.2} %)",
            format_significant(ours, 5),
            p.text,
            100.0 * (ours - p.value) / p.value
        ))
    })
    .collect::<Vec<_>>()
    .join(", ")
}

/// "7.4 % according to this model".
fn phugoid_split(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let rows: Vec<PhugoidSplitRow> = ctx.rows(&PHUGOID_SPLIT);
    let split = |model: &str| {
        rows.iter()
            .find(|r| r.model == model)
            .and_then(|r| r.phugoid_split_intensity_pct)
    };
    Assessment::new(&[PHUGOID_SPLIT.id()])
        .with(ctx.compare_values(
            &entry.id,
            &[("phugoid_split_intensity_pct", split("Eq 6-38"))],
            Tolerance::default(),
        ))
        .deviation(
            "The printed Eq 6-38 itself splits at 7.348 % (recomputed from its printed coefficients), which rounds to \
7.3 %, not 7.4 %; the text's value reads like the first sampled intensity past the split on a 0.1 % grid. Ours, from our \
Eq 6-38, agrees with the printed equation's 7.348 % to within its Table 4-13 drift.",
        )
        .note(format!(
            "The linear Eq 6-40 splits only at {} % (outside the plotted 0–10 %).",
            split("Eq 6-40").map_or("–".into(), short)
        ))
}
