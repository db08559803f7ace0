//! Chapter 6, Sections 6.1–6.4: how each published equation, figure and quoted
//! value of the turbulence-parametric model is compared with ours. (Section 6.5,
//! its polynomial chaos expansion, is assessed by the polynomial chaos steps.)

use crate::avl_scaling::{AVL_SCALING, AVL_SCALING_CONVENTIONS, EQ_6_38};
use crate::linearize::EQ_6_40;
use crate::modal_parametric::{
    ParametricModeRow, PhugoidSplitRow, FIGURES, FIG_6_1, FIG_6_2, FIG_6_7, PARAMETRIC_MODES,
    PHUGOID_SPLIT,
};
use mavpc_engine::ModelId;
use mavpc_published::PublishedEntry;
use mavpc_render::figures::{Figure, SeriesKind};
use mavpc_render::tables::format_significant;
use mavpc_report::assess::{
    figure, matrices, printed_cell, printed_tolerance, short, worst_relative, Assessment,
    ClaimVerdict, Evidence,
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
        "eq_6_35" => avl_structure(ctx, entry).evidence(Evidence::InputEcho),
        "eq_6_36" => Assessment::new(&[EQ_6_38.id()])
            .with(matrices(ctx, entry, EQ_6_38.id(), &[("A", "A0"), ("B", "B")]))
            .evidence(Evidence::InputEcho)
            .note(
                "Eq 6-36 is an input (data/avl/genmav.yaml). It is compared with the constant matrix of our \
Eq 6-38 (A0 = A_AVL under the ratio rule of Eq 6-37) and its B to check the transcription.",
            ),
        _ if EQ_6_38.is(id) => parametric_model(ctx, entry, EQ_6_38),
        _ if EQ_6_40.is(id) => parametric_model(ctx, entry, EQ_6_40)
            .finding(
                "Eq 6-40 prints B(q̇, δe) as 13.7980 where Eq 6-36, Eq 8-2 and the Eq 8-9 gains all carry the AVL value 3.798 (E6.1).",
                "A typo: the linear model's elevator effectiveness is not that printed; every downstream result here uses 3.798.",
            )
            .note(
            "Eq 6-40 is the tangent linearization of Eq 6-38 at 3.5 % (Eq 6-39) from the unrounded coefficients. From \
the printed Eq 6-38 digits instead, d(A11) and d(A22) differ from the printed ones by several units of the last digit, yet \
every entry lies in the range the rounding of the printed Eq 6-38 allows (the printed-model control of Eq 8-2, whose \
longitudinal block repeats Eq 6-40 digit for digit).",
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
            .evidence(Evidence::InputEcho)
            .note("The linearization point is an input (linearize's `linearization_intensity_pct`), recorded in our Eq 6-40."),
        "prose_6_phugoid_split" => phugoid_split(ctx, entry),
        "prose_6_linearization" => linearization_claim(ctx),
        "prose_6_parametric_sweep" | "prose_6_trim_speed" => Assessment::new(&[FIG_6_1.id()])
            .evidence(Evidence::InputEcho)
            .note("Inputs of the analysis (modal_parametric's intensity grid, pc_expand's and modal_parametric's trim speed U0 = 13 m/s): listed, not judged."),
        _ if FIG_6_1.is(id) => short_period_claims(ctx, figure(ctx, entry)),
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
        .evidence(Evidence::Fitted)
        .calibration(
            format!("the six calibrated values of avl_scaling ({})", calibrated_values(ctx)),
            "the 24 printed numbers of Eq 6-38/6-40, from the printed Table 4-13 (the text speaks of five trim values)",
        )
        .deviation(format!(
            "Our intensity coefficients scale with our Table 4-13 intensity terms, which come from the regression on \
the reconstructed tunnel data and agree with the printed Table 4-13 only to its three significant figures ({}). \
Six values (the text speaks of five trim values) were calibrated ({}) so that the ratio rule reproduces all 24 printed \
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
    with_modes(ctx, Assessment::new(&[PHUGOID_SPLIT.id(), PARAMETRIC_MODES.id()]))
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

/// The calibrated values of our Eq 6-38, as its model artifact (the one
/// whose equation is Eq 6-38 and which lists conventions) lists them.
fn calibrated_values(ctx: &Context) -> String {
    ctx.all_artifacts()
        .find(|a| {
            a.value.get("equation").and_then(|e| e.as_str()) == Some("Eq 6-38")
                && a.value.get("conventions").is_some()
        })
        .and_then(|a| a.value.get("conventions")?.as_array().cloned())
        .unwrap_or_default()
        .iter()
        .filter_map(|c| c.as_str())
        .filter(|c| c.contains("(calibrated against the publication"))
        .filter_map(|c| c.split(" (calibrated").next())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The finite (I, y) points of series number `index` in panel `panel` of our
/// figure `figure`.
fn series(
    ctx: &Context,
    figure: mavpc_engine::FigureId,
    panel: usize,
    index: usize,
) -> Vec<[f64; 2]> {
    let Some(fig) = ctx.artifact(figure).and_then(|a| a.decode::<Figure>().ok()) else {
        return Vec::new();
    };
    match fig
        .panels
        .get(panel)
        .and_then(|p| p.series.get(index))
        .map(|s| &s.kind)
    {
        Some(SeriesKind::Line { points }) => points
            .iter()
            .copied()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .collect(),
        _ => Vec::new(),
    }
}

/// Sec 6.3.1 on Fig 6-1: the short-period damping "increases slightly for
/// small levels of turbulence but decreases much more dramatically", and its
/// frequency "gets slightly smaller" (our Fig 6-2 curves of Eq 6-38, short
/// period = the first series).
fn short_period_claims(ctx: &Context, a: Assessment) -> Assessment {
    let zeta = series(ctx, FIG_6_2, 0, 0);
    let omega = series(ctx, FIG_6_2, 1, 0);
    let (Some(first), Some(last)) = (zeta.first(), zeta.last()) else {
        return a;
    };
    let peak = zeta
        .iter()
        .copied()
        .fold(*first, |m, p| if p[1] > m[1] { p } else { m });
    let rises_then_falls =
        peak[0] > first[0] && peak[0] < last[0] && (peak[1] - last[1]) > (peak[1] - first[1]);
    let falling = omega.windows(2).all(|w| w[1][1] <= w[0][1]);
    let (w0, w1) = (
        omega.first().map_or(f64::NAN, |p| p[1]),
        omega.last().map_or(f64::NAN, |p| p[1]),
    );
    a.claim(
        "the short-period damping ratio \"increases slightly for small levels of turbulence but decreases much more dramatically as turbulence levels get larger\"",
        if rises_then_falls { ClaimVerdict::Supported } else { ClaimVerdict::NotSupported },
        format!(
            "Our Eq 6-38: ζ = {} at I = {} %, largest {} at {} %, {} at {} %.",
            short(first[1]), short(first[0]), short(peak[1]), short(peak[0]), short(last[1]), short(last[0])
        ),
        Evidence::Fitted,
    )
    .claim(
        "the short-period frequency \"gets slightly smaller as turbulence levels increases\"",
        if falling && w1 < w0 { ClaimVerdict::Supported } else { ClaimVerdict::NotSupported },
        format!("Our Eq 6-38: ω_n falls monotonically from {} to {} rad/s over the plotted range.", short(w0), short(w1)),
        Evidence::Fitted,
    )
}

/// The largest relative difference of the linear model's (Eq 6-40) series
/// from the quadratic model's (Eq 6-38) of Fig 6-7 panel `panel` (0 damping,
/// 1 frequency) for mode `role` (0 short period, 1 and 2 phugoid), over
/// I ≤ `up_to_pct`, and where it occurs.
fn linear_vs_quadratic(
    ctx: &Context,
    panel: usize,
    role: usize,
    up_to_pct: f64,
) -> Option<(f64, f64)> {
    let quadratic = series(ctx, FIG_6_7, panel, role);
    let linear = series(ctx, FIG_6_7, panel, 3 + role);
    quadratic
        .iter()
        .filter(|q| q[0] <= up_to_pct + 1e-9)
        .filter_map(|q| {
            let l = linear.iter().find(|l| (l[0] - q[0]).abs() < 1e-9)?;
            Some(((l[1] - q[1]) / q[1], q[0]))
        })
        .max_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
}

/// Sec 6.4.2: "the linearized system is in agreement with the quadratic
/// system on the frequency and damping ratios of the longitudinal modes until
/// turbulence intensity exceeds 7%" — taken as ω_n within 5 % and ζ within
/// 15 % for both modes over 0…7 %.
fn linearization_claim(ctx: &Context) -> Assessment {
    let describe = |name: &str, d: Option<(f64, f64)>| {
        d.map_or(format!("{name} –"), |(r, i)| {
            format!("{name} {:+.1} % (at I = {} %)", 100.0 * r, short(i))
        })
    };
    let sp_w = linear_vs_quadratic(ctx, 1, 0, 7.0);
    let sp_z = linear_vs_quadratic(ctx, 0, 0, 7.0);
    let ph_w = linear_vs_quadratic(ctx, 1, 2, 7.0);
    let ph_z = linear_vs_quadratic(ctx, 0, 2, 7.0);
    let worst = |d: Option<(f64, f64)>| d.map_or(f64::NAN, |(r, _)| r.abs());
    let verdict = if [sp_w, sp_z, ph_w, ph_z].iter().any(Option::is_none) {
        ClaimVerdict::Inconclusive
    } else if worst(sp_w) <= 0.05
        && worst(ph_w) <= 0.05
        && worst(sp_z) <= 0.15
        && worst(ph_z) <= 0.15
    {
        ClaimVerdict::Supported
    } else {
        ClaimVerdict::NotSupported
    };
    Assessment::new(&[FIG_6_7.id(), PARAMETRIC_MODES.id()]).claim(
        "\"the linearized system is in agreement with the quadratic system on the frequency and damping ratios of the longitudinal modes until turbulence intensity exceeds 7%\" (read as ω_n within 5 %, ζ within 15 %)",
        verdict,
        format!(
            "Largest differences of our Eq 6-40 from our Eq 6-38 over 0…7 % (Fig 6-7): short period {}, {}; phugoid {}, {}.",
            describe("ω_n", sp_w), describe("ζ", sp_z), describe("ω_n", ph_w), describe("ζ", ph_z)
        ),
        Evidence::Fitted,
    )
    .note("Our Eq 6-38/6-40 carry the calibrated trim values, which make them agree with the printed matrices to ≤ 0.12 %; the printed matrices give the same picture (phugoid ω_n of Eq 6-40 +23 % at I = 0).")
}

/// The modes of our Eq 6-38 at I = 0 and 3.5 % for the report's modes table
/// (one line per complex pair).
fn with_modes(ctx: &Context, mut a: Assessment) -> Assessment {
    let rows: Vec<ParametricModeRow> = ctx.rows(&PARAMETRIC_MODES);
    for intensity in [0.0, 3.5] {
        for (mode, prefix) in [("short period", "short period"), ("phugoid", "phugoid")] {
            if let Some(r) = rows.iter().find(|r| {
                r.model == "Eq 6-38"
                    && r.turbulence_intensity_pct == intensity
                    && r.mode.starts_with(prefix)
                    && r.eigenvalue_imag_rad_s >= 0.0
            }) {
                a = a.mode(
                    mode,
                    format!("Eq 6-38, I = {intensity} %"),
                    r.eigenvalue_real_per_s,
                    r.eigenvalue_imag_rad_s,
                );
            }
        }
    }
    a
}
