//! Chapter 4: how each published table, figure, equation and quoted value is
//! compared with ours.

use crate::dynamic_regression::{ids, IntensityRow, DIHEDRAL, SWEEP, TABLE_4_12};
use crate::static_tunnel::{
    NrmsdSummaryRow, PercentChangeRow, SlopeRow, FIG_4_3, FIG_4_4, FIG_4_5, FIG_4_6, FIG_4_7,
    NEUTRAL_POINT, NRMSD_SUMMARY, PERCENT_CHANGES, TABLE_4_1, TABLE_4_10, TABLE_4_11, TABLE_4_2,
    TABLE_4_3, TABLE_4_4, TABLE_4_5, TABLE_4_6, TABLE_4_7, TABLE_4_8, TABLE_4_9,
};
use mavpc_aero::tunnel::DynamicFamily;
use mavpc_engine::TableId;
use mavpc_published::PublishedEntry;
use mavpc_render::tables::{format_significant, QuantityRow};
use mavpc_report::assess::{axis_notes, Assessment, ClaimVerdict, Evidence};
use mavpc_report::comparison::{Interval, Printed, Tolerance};
use mavpc_report::context::Context;

const CONFIGURATION_KEY: [(&str, &str); 2] = [
    ("sweep_le_deg", "sweep_le_deg"),
    ("turbulence_intensity_pct", "turbulence_intensity_pct"),
];

/// The derivative symbols of Tables 4-1…4-5, in order.
const DERIVATIVES: [&str; 5] = ["Lα", "MYα", "Yβ", "MXβ", "MZβ"];

/// Whether `id` names one of `tables`.
fn one_of(id: &str, tables: &[TableId]) -> bool {
    tables.iter().any(|t| t.is(id))
}

/// The assessment of a Chapter 4 item, if it has one.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        _ if one_of(id, &[TABLE_4_1, TABLE_4_2]) => nrmsd(ctx, id, &[("beta_0", "beta_0"), ("beta_3", "beta_-3"), ("beta_6", "beta_-6"), ("beta_9", "beta_-9")])
            .note("The printed column headers read β = 0, 3, 6, 9; the test matrix and the signs of the data are β = 0, −3, −6, −9."),
        _ if one_of(id, &[TABLE_4_3, TABLE_4_4, TABLE_4_5]) => nrmsd(
            ctx,
            id,
            &[("alpha_-5", "alpha_-5"), ("alpha_0", "alpha_0"), ("alpha_5", "alpha_5"), ("alpha_10", "alpha_10"), ("alpha_15", "alpha_15")],
        ),
        _ if TABLE_4_6.is(id) => table_4_6(ctx, entry),
        _ if one_of(id, &[TABLE_4_7, TABLE_4_9]) => slopes(ctx, id, "N"),
        _ if one_of(id, &[TABLE_4_8, TABLE_4_10, TABLE_4_11]) => slopes(ctx, id, "Nm"),
        _ if TABLE_4_12.is(id) => table_4_12(ctx, entry),
        _ if [&SWEEP, &DIHEDRAL].iter().any(|f| f.natural.is(id) || f.coded.is(id)) => Assessment::new(&[id])
            .with(ctx.compare_table(id, id, &[("term", "term")], &[("CL", "CL"), ("CD", "CD"), ("CM", "CM")], Tolerance::default()))
            .evidence(Evidence::ByConstruction)
            .note("Coefficients are compared to the printed three significant figures; 0 marks a term removed by the backward elimination. The term sets are those of the published models."),
        "eq_4_10" => neutral_point_equation(ctx, id, 0, "x_np_unswept_m"),
        "eq_4_11" => neutral_point_equation(ctx, id, 1, "x_np_swept_m"),
        "eq_4_12" => neutral_point_shift(ctx, id),
        "eq_4_14" => Assessment::new(&[NEUTRAL_POINT.id()])
            .with(ctx.compare_values(
                id,
                &[
                    ("x_mac_m", neutral_point(ctx, "x_mac_shift_sine_m")),
                    ("x_mac_prose_cm", neutral_point(ctx, "x_mac_shift_sine_m").map(|m| 100.0 * m)),
                ],
                Tolerance::default(),
            ))
            .evidence(Evidence::PrintedArithmetic)
            .note(format!(
                "Eq 4-14 projects the sweep with sin Λ; the standard leading-edge offset of the MAC uses tan Λ and gives {} m.",
                neutral_point(ctx, "x_mac_shift_tangent_m").map_or("–".into(), |v| format_significant(v, 3))
            )),
        "prose_4_geometry" => Assessment::new(&[NEUTRAL_POINT.id()])
            .with(ctx.compare_values(id, &[("aspect_ratio", neutral_point(ctx, "aspect_ratio"))], Tolerance::default()))
            .evidence(Evidence::PrintedArithmetic)
            .note("Span, area and chords are inputs of the analysis (step parameters), not results."),
        "prose_4_percentages" => percentages(ctx),
        "prose_4_static_test_matrix" | "prose_4_dynamic_conditions" | "prose_4_dynamic_factor_levels" => Assessment::new(&[])
            .evidence(Evidence::InputEcho)
            .note("Test conditions: inputs of the reconstructed tunnel data (data/tunnel/, see data/README.md) and of the steps' parameters."),
        "prose_4_nrmsd" => nrmsd_claim(ctx),
        _ if SWEEP.figure.is(id) || DIHEDRAL.figure.is(id) => turbulence_section_figure(ctx, entry),
        _ if [FIG_4_3, FIG_4_4, FIG_4_5, FIG_4_6].iter().any(|f| f.is(id)) => Assessment::new(&[id]).note(
            "The dissertation draws 3-D surfaces over α and β; ours draws each force and moment against α with one line per β.",
        ),
        _ if FIG_4_7.is(id) => {
            let mut a = Assessment::new(&[id]);
            a.notes.extend(axis_notes(ctx, entry, FIG_4_7));
            a
        }
        _ => return None,
    })
}

/// The half-unit interval of printed value `name` of published entry `id`.
fn printed_value(ctx: &Context, id: &str, name: &str) -> Option<Interval> {
    Interval::printed(&ctx.published(id)?.values.get(name)?.printed)
}

/// x_np = |MYα|/Lα (Eq 4-9) over the rounding of the printed inputs of
/// Eq 4-10 or 4-11 (`id`).
fn printed_neutral_point(ctx: &Context, id: &str) -> Option<Interval> {
    Some(
        printed_value(ctx, id, "my_alpha_Nm_per_deg")?.abs()
            / printed_value(ctx, id, "lift_alpha_N_per_deg")?,
    )
}

/// A tolerance from a propagated range, or the half-unit rule without one.
fn rounding_of(range: Option<Interval>) -> Tolerance {
    range.map_or_else(Tolerance::default, Tolerance::InputRounding)
}

/// Eq 4-12: the shift of the neutral point, over the rounding of the printed
/// Eq 4-10/4-11 inputs.
fn neutral_point_shift(ctx: &Context, id: &str) -> Assessment {
    let shift = printed_neutral_point(ctx, "eq_4_11")
        .zip(printed_neutral_point(ctx, "eq_4_10"))
        .map(|(swept, unswept)| swept - unswept);
    let in_cm = shift.map(|s| s * Interval::exact(100.0));
    let ours = neutral_point(ctx, "delta_x_np_m");
    Assessment::new(&[NEUTRAL_POINT.id()])
        .with(ctx.compare_values(id, &[("delta_x_np_m", ours)], rounding_of(shift)))
        .with(ctx.compare_values(id, &[("delta_x_np_prose_cm", ours.map(|m| 100.0 * m))], rounding_of(in_cm)))
        .with(ctx.compare_values(
            id,
            &[("x_np_upper_bound_prose_cm", neutral_point(ctx, "x_mac_shift_sine_m").map(|m| 100.0 * m))],
            Tolerance::default(),
        ))
        .evidence(Evidence::PrintedArithmetic)
        .note("The shift is compared within the range the rounding of the printed MYα and Lα of Eq 4-10/4-11 allows; \"could have moved up to 3.2 cm\" is the MAC shift of Eq 4-14.")
}
/// (sweep, intensity) of the unswept-smooth and swept-smooth configurations.
const CONFIGURATION: [[(&str, &str); 2]; 2] = [
    [("sweep_le_deg", "0"), ("turbulence_intensity_pct", "1.2")],
    [("sweep_le_deg", "10"), ("turbulence_intensity_pct", "1.2")],
];

fn neutral_point(ctx: &Context, quantity: &str) -> Option<f64> {
    QuantityRow::find(&ctx.rows(&NEUTRAL_POINT), quantity)
}

/// Eq 4-10 / 4-11: the two mean derivatives of one configuration (from the
/// reconstructed data) and its neutral point (arithmetic on them, compared
/// within the range the rounding of the printed derivatives allows).
fn neutral_point_equation(ctx: &Context, id: &str, configuration: usize, x_np: &str) -> Assessment {
    let key = &CONFIGURATION[configuration];
    Assessment::new(&[NEUTRAL_POINT.id(), TABLE_4_7.id(), TABLE_4_8.id()])
        .with_evidence(
            Evidence::ByConstruction,
            ctx.compare_values(
                id,
                &[
                    (
                        "my_alpha_Nm_per_deg",
                        ctx.cell_where(TABLE_4_8, key, "mean_Nm_per_deg"),
                    ),
                    (
                        "lift_alpha_N_per_deg",
                        ctx.cell_where(TABLE_4_7, key, "mean_N_per_deg"),
                    ),
                ],
                Tolerance::default(),
            ),
        )
        .with(ctx.compare_values(
            id,
            &[(x_np, neutral_point(ctx, x_np))],
            rounding_of(printed_neutral_point(ctx, id)),
        ))
        .evidence(Evidence::PrintedArithmetic)
}

fn nrmsd(ctx: &Context, id: &str, levels: &[(&str, &str)]) -> Assessment {
    let columns: Vec<(String, String)> = levels
        .iter()
        .map(|(p, o)| (format!("nrmsd_pct_{p}"), format!("nrmsd_pct_{o}")))
        .collect();
    let pairs: Vec<(&str, &str)> = columns
        .iter()
        .map(|(p, o)| (p.as_str(), o.as_str()))
        .collect();
    Assessment::new(&[id])
        .with(ctx.compare_table(id, id, &CONFIGURATION_KEY, &pairs, Tolerance::default()))
        .evidence(Evidence::ByConstruction)
}

fn slopes(ctx: &Context, id: &str, unit: &str) -> Assessment {
    let mean = format!("mean_{unit}_per_deg");
    let sd = format!("sd_{unit}_per_deg");
    Assessment::new(&[id])
        .with(ctx.compare_table(
            id,
            id,
            &CONFIGURATION_KEY,
            &[(mean.as_str(), mean.as_str()), (sd.as_str(), sd.as_str())],
            Tolerance::default(),
        ))
        .evidence(Evidence::ByConstruction)
}

fn table_4_6(ctx: &Context, printed: &PublishedEntry) -> Assessment {
    let rows: Vec<SlopeRow> = ctx.rows(&TABLE_4_6);
    let slope = |statistic: &str, beta: Option<&str>| {
        rows.iter()
            .find(|r| {
                r.statistic == statistic
                    && beta.is_none_or(|b| {
                        r.beta_deg.is_some_and(|x| b.trim().parse::<f64>() == Ok(x))
                    })
            })
            .map(|r| r.lift_curve_slope_n_per_deg)
    };
    let comparisons = printed
        .rows
        .iter()
        .filter_map(|row| {
            let label = row.first()?.as_deref()?;
            let text = row.get(1)?.as_deref()?;
            let ours = match label {
                "Mean" => slope("mean", None),
                "σ" => slope("sample_sd", None),
                beta => slope("slope", Some(beta)),
            };
            ctx.compare(
                &printed.id,
                &format!("{label}: lift_curve_slope_N_per_deg"),
                text,
                ours,
                Tolerance::default(),
            )
        })
        .collect();
    Assessment::new(&[TABLE_4_6.id()])
        .with(comparisons)
        .evidence(Evidence::ByConstruction)
}

fn table_4_12(ctx: &Context, printed: &PublishedEntry) -> Assessment {
    let rows: Vec<IntensityRow> = ctx.rows(&TABLE_4_12);
    let ours = |grid: &str| {
        rows.iter()
            .find(|r| r.grid == grid)
            .map(|r| r.turbulence_intensity_pct)
    };
    let labels = [("None", "none"), ("Grid 1", "grid1"), ("Grid 2", "grid2")];
    let comparisons = labels
        .iter()
        .zip(&printed.rows)
        .filter_map(|((label, grid), row)| {
            ctx.compare(
                &printed.id,
                label,
                row.get(1)?.as_deref()?,
                ours(grid),
                Tolerance::default(),
            )
        })
        .collect();
    Assessment::new(&[TABLE_4_12.id()])
        .with(comparisons)
        .evidence(Evidence::InputEcho)
        .note("The intensities are design levels carried by the data files, not measured by mavpc.")
}

/// Figs 4-10/4-11: the CL maximum along I and the CM claim of the text, and
/// the axis check.
fn turbulence_section_figure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let family = if SWEEP.figure.is(&entry.id) {
        DynamicFamily::Sweep
    } else {
        DynamicFamily::Dihedral
    };
    let ids = ids(family);
    let section = ctx.rows(&ids.turbulence_section);
    let maximum = QuantityRow::find(&section, "cl_max_intensity_pct");
    let verdict = match maximum {
        Some(i) if (2.0..=3.0).contains(&i) => ClaimVerdict::Supported,
        Some(_) => ClaimVerdict::NotSupported,
        None => ClaimVerdict::Inconclusive,
    };
    let mut a = Assessment::new(&[ids.figure.id(), ids.turbulence_section.id()]).claim(
        "\"the maximum lift occurring for turbulence between 2% and 3%\"",
        verdict,
        format!(
            "The CL maximum of our model at the stated conditions lies at I = {} %.",
            maximum.map_or("–".into(), |v| format_significant(v, 4))
        ),
        Evidence::ByConstruction,
    );
    if family == DynamicFamily::Dihedral {
        a = cm_linear_claim(a, &section, entry);
    }
    a.notes.extend(axis_notes(ctx, entry, ids.figure));
    if family == DynamicFamily::Sweep {
        a = a.note(
            "At the stated Λ = 30° the CM curve cannot lie on the printed CM axis (−0.45 … 0): the printed natural model gives −0.545 … −0.492 there, and Λ = 0 would fit (−0.44 … −0.39). The figure image is not available to settle how it was drawn; ours is drawn at the stated conditions.",
        );
    }
    a
}

/// Fig 4-11: "the pitch moment is linear with the nose-down moment being
/// reduced as the turbulence increases": CM at the end of the printed I axis
/// against the straight line through CM(0) with the slope at 0.
fn cm_linear_claim(a: Assessment, section: &[QuantityRow], entry: &PublishedEntry) -> Assessment {
    let get = |q: &str| QuantityRow::find(section, q);
    let end_pct = entry
        .panels
        .iter()
        .find(|p| p.quantity == "CM")
        .and_then(|p| p.axes.get("x"))
        .and_then(|x| Printed::parse(x.range.get(1)?))
        .map(|p| p.value);
    let (Some(cm0), Some(slope), Some(cm_end), Some(end)) = (
        get("cm_at_zero_intensity"),
        get("cm_slope_per_pct"),
        get("cm_at_max_intensity"),
        end_pct,
    ) else {
        return a.claim(
            "\"the pitch moment is linear\"",
            ClaimVerdict::Inconclusive,
            "Our turbulence section lacks the CM values.",
            Evidence::ByConstruction,
        );
    };
    let curvature = cm_end - (cm0 + slope * end);
    let linear = curvature.abs() <= 1e-3 * cm0.abs();
    let reduced = cm0 < 0.0 && slope > 0.0;
    a.claim(
        "\"the pitch moment is linear with the nose-down moment being reduced as the turbulence increases\"",
        if linear && reduced { ClaimVerdict::Supported } else { ClaimVerdict::NotSupported },
        format!(
            "Our CM runs from {} at I = 0 to {} at {end} % with slope {} per %; it departs from the straight line by {} there.",
            format_significant(cm0, 4),
            format_significant(cm_end, 4),
            format_significant(slope, 3),
            format_significant(curvature, 2)
        ),
        Evidence::ByConstruction,
    )
}

/// The configurations a percent change of Sec 4.1.3 goes from and to
/// ((sweep, intensity) as printed in Tables 4-7…4-11).
fn change_configurations(kind: &str) -> Option<[(&'static str, &'static str); 2]> {
    Some(match kind {
        "sweep_smooth" => [("0", "1.2"), ("10", "1.2")],
        "sweep_turbulent" => [("0", "7.4"), ("10", "7.4")],
        "turbulence_unswept" => [("0", "1.2"), ("0", "7.4")],
        "turbulence_swept" => [("10", "1.2"), ("10", "7.4")],
        _ => return None,
    })
}

/// |Δ|x|/|x|| in % from the printed means of Tables 4-7…4-11 (`table`), over
/// their rounding.
fn printed_percent_change(ctx: &Context, table: TableId, kind: &str) -> Option<Interval> {
    let printed = ctx.published(table.id())?;
    let column = printed.columns.iter().find(|c| c.starts_with("mean_"))?;
    let mean = |(sweep, intensity): (&str, &str)| {
        let row = printed.rows.iter().find(|r| {
            r.first().and_then(|c| c.as_deref()) == Some(sweep)
                && r.get(1).and_then(|c| c.as_deref()) == Some(intensity)
        })?;
        let j = printed.column(column).ok()?;
        Interval::printed(row.get(j)?.as_deref()?).map(Interval::abs)
    };
    let [from, to] = change_configurations(kind)?;
    let (a, b) = (mean(from)?, mean(to)?);
    Some(((b - a) / a * Interval::exact(100.0)).abs())
}

/// The Sec 4.1.3 percent changes (printed as magnitudes: "a 23 % decrease"),
/// each within the range the rounding of the printed means allows, and the
/// Sec 4.1.5 claim that turbulence changes every derivative more than sweep.
fn percentages(ctx: &Context) -> Assessment {
    let id = "prose_4_percentages";
    let Some(printed) = ctx.published(id) else {
        return Assessment::new(&[PERCENT_CHANGES.id()]);
    };
    let rows: Vec<PercentChangeRow> = ctx.rows(&PERCENT_CHANGES);
    let change = |derivative: &str, change: &str| {
        rows.iter()
            .find(|r| r.derivative == derivative && r.change == change)
            .map(|r| r.percent_change_pct)
    };
    let derivative = |prefix: &str| match prefix {
        "lift_alpha" => ("Lα", TABLE_4_7),
        "my_alpha" => ("MYα", TABLE_4_8),
        "y_beta" => ("Yβ", TABLE_4_9),
        "mx_beta" => ("MXβ", TABLE_4_10),
        _ => ("MZβ", TABLE_4_11),
    };
    let comparisons = printed
        .values
        .iter()
        .filter_map(|(name, v)| {
            let stem = name.strip_suffix("_pct")?;
            let (prefix, kind) = [
                "sweep_smooth",
                "sweep_turbulent",
                "turbulence_unswept",
                "turbulence_swept",
            ]
            .iter()
            .find_map(|c| stem.strip_suffix(&format!("_{c}")).map(|d| (d, *c)))?;
            let (symbol, table) = derivative(prefix);
            let ours = change(symbol, kind).map(f64::abs);
            let range = printed_percent_change(ctx, table, kind);
            ctx.compare(id, name, &v.printed, ours, rounding_of(range))
        })
        .collect();
    let sweep_larger = DERIVATIVES
        .iter()
        .filter_map(|d| {
            let (t, s) = (
                change(d, "turbulence_unswept")?.abs(),
                change(d, "sweep_smooth")?.abs(),
            );
            (t <= s).then(|| format!("{d} (turbulence {t:.1} % vs sweep {s:.1} %)"))
        })
        .collect::<Vec<_>>();
    let (verdict, finding) = if sweep_larger.is_empty() {
        (ClaimVerdict::Supported, "Turbulence (1.2 → 7.4 %, unswept) changes every mean derivative more than sweep (0 → 10°, smooth) does.".to_owned())
    } else {
        (
            ClaimVerdict::NotSupported,
            format!(
                "Sweep changes more than turbulence does for {}.",
                sweep_larger.join(", ")
            ),
        )
    };
    Assessment::new(&[PERCENT_CHANGES.id()])
        .with(comparisons)
        .evidence(Evidence::PrintedArithmetic)
        .claim("Sec 4.1.5: turbulence changes every derivative by a larger percentage than sweep does", verdict, finding, Evidence::ByConstruction)
        .note("Percent changes of the magnitudes of the mean derivatives, computed from our Tables 4-7…4-11 and compared within the range the rounding of the printed means allows (2.8 % and 32 % fit theirs).")
}

/// "The vast majority of NRMSD values are below 5 %" (taken as at least 80 %).
fn nrmsd_claim(ctx: &Context) -> Assessment {
    let rows: Vec<NrmsdSummaryRow> = ctx.rows(&NRMSD_SUMMARY);
    let of_derivatives = rows
        .iter()
        .filter(|r| DERIVATIVES.contains(&r.derivative.as_str()));
    let below: usize = of_derivatives.clone().map(|r| r.below_5_pct).sum();
    let all: usize = of_derivatives.map(|r| r.subsets).sum();
    let my = rows
        .iter()
        .find(|r| r.derivative == "MYα")
        .map_or(f64::NAN, |r| r.below_5_pct as f64);
    let share = below as f64 / all as f64;
    let verdict = if all == 0 {
        ClaimVerdict::Inconclusive
    } else if share >= 0.8 {
        ClaimVerdict::Supported
    } else {
        ClaimVerdict::NotSupported
    };
    Assessment::new(&[NRMSD_SUMMARY.id()]).claim(
        "\"the vast majority of values are below 5 %\" (read as at least 80 %)",
        verdict,
        format!(
            "Our NRMSD tables: {below} of {all} values ({:.0} %) are below 5 %, and {my} of the 16 MYα values.",
            100.0 * share
        ),
        Evidence::ByConstruction,
    )
}
