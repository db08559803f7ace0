//! Chapter 4: how each published table, figure, equation and quoted value is
//! compared with ours.

use mavpc_published::PublishedEntry;
use mavpc_report::assess::{axis_notes, Assessment};
use mavpc_report::comparison::Tolerance;
use mavpc_report::context::Context;

const CONFIGURATION_KEY: [(&str, &str); 2] = [
    ("sweep_le_deg", "sweep_le_deg"),
    ("turbulence_intensity_pct", "turbulence_intensity_pct"),
];

/// The assessment of a Chapter 4 item, if it has one.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        "table_4_1" | "table_4_2" => nrmsd(ctx, id, &[("beta_0", "beta_0"), ("beta_3", "beta_-3"), ("beta_6", "beta_-6"), ("beta_9", "beta_-9")])
            .note("The printed column headers read β = 0, 3, 6, 9; the test matrix and the signs of the data are β = 0, −3, −6, −9."),
        "table_4_3" | "table_4_4" | "table_4_5" => nrmsd(
            ctx,
            id,
            &[("alpha_-5", "alpha_-5"), ("alpha_0", "alpha_0"), ("alpha_5", "alpha_5"), ("alpha_10", "alpha_10"), ("alpha_15", "alpha_15")],
        ),
        "table_4_6" => table_4_6(ctx),
        "table_4_7" | "table_4_9" => slopes(ctx, id, "N"),
        "table_4_8" | "table_4_10" | "table_4_11" => slopes(ctx, id, "Nm"),
        "table_4_12" => {
            let ours = |grid: &str| ctx.cell("table_4_12", "grid", grid, "turbulence_intensity_pct");
            let rows = [("None", "none"), ("Grid 1", "grid1"), ("Grid 2", "grid2")];
            let printed = ctx.published(id)?;
            let comparisons = rows
                .iter()
                .zip(&printed.rows)
                .filter_map(|((label, grid), row)| {
                    ctx.compare(id, label, row.get(1)?.as_deref()?, ours(grid), Tolerance::default())
                })
                .collect();
            Assessment::new(&["table_4_12"]).with(comparisons).note(
                "The intensities are design levels carried by the data files, not measured by mavpc.",
            )
        }
        "table_4_13" | "table_4_14" | "table_4_15" | "table_4_16" => Assessment::new(&[id])
            .with(ctx.compare_table(id, id, &[("term", "term")], &[("CL", "CL"), ("CD", "CD"), ("CM", "CM")], Tolerance::default()))
            .note("Coefficients are compared to the printed three significant figures; 0 marks a term removed by the backward elimination. The term sets are those of the published models."),
        "eq_4_10" => Assessment::new(&["ch4_neutral_point", "table_4_7", "table_4_8"]).with(ctx.compare_values(
            id,
            &[
                ("my_alpha_Nm_per_deg", ctx.cell_where("table_4_8", &CONFIGURATION[0], "mean_Nm_per_deg")),
                ("lift_alpha_N_per_deg", ctx.cell_where("table_4_7", &CONFIGURATION[0], "mean_N_per_deg")),
                ("x_np_unswept_m", neutral_point(ctx, "x_np_unswept_m")),
            ],
            Tolerance::default(),
        )),
        "eq_4_11" => Assessment::new(&["ch4_neutral_point", "table_4_7", "table_4_8"]).with(ctx.compare_values(
            id,
            &[
                ("my_alpha_Nm_per_deg", ctx.cell_where("table_4_8", &CONFIGURATION[1], "mean_Nm_per_deg")),
                ("lift_alpha_N_per_deg", ctx.cell_where("table_4_7", &CONFIGURATION[1], "mean_N_per_deg")),
                ("x_np_swept_m", neutral_point(ctx, "x_np_swept_m")),
            ],
            Tolerance::default(),
        )),
        "eq_4_12" => Assessment::new(&["ch4_neutral_point"]).with(ctx.compare_values(
            id,
            &[
                ("delta_x_np_m", neutral_point(ctx, "delta_x_np_m")),
                ("delta_x_np_prose_cm", neutral_point(ctx, "delta_x_np_m").map(|m| 100.0 * m)),
                ("x_np_upper_bound_prose_cm", neutral_point(ctx, "x_mac_shift_sine_m").map(|m| 100.0 * m)),
            ],
            Tolerance::default(),
        ))
        .note("\"Could have moved up to 3.2 cm\" is the MAC shift of Eq 4-14, compared with ours."),
        "eq_4_14" => Assessment::new(&["ch4_neutral_point"])
            .with(ctx.compare_values(
                id,
                &[
                    ("x_mac_m", neutral_point(ctx, "x_mac_shift_sine_m")),
                    ("x_mac_prose_cm", neutral_point(ctx, "x_mac_shift_sine_m").map(|m| 100.0 * m)),
                ],
                Tolerance::default(),
            ))
            .note(format!(
                "Eq 4-14 projects the sweep with sin Λ; the standard leading-edge offset of the MAC uses tan Λ and gives {} m.",
                neutral_point(ctx, "x_mac_shift_tangent_m").map_or("–".into(), |v| mavpc_render::tables::format_significant(v, 3))
            )),
        "prose_4_geometry" => Assessment::new(&["ch4_neutral_point"])
            .with(ctx.compare_values(id, &[("aspect_ratio", neutral_point(ctx, "aspect_ratio"))], Tolerance::default()))
            .note("Span, area and chords are inputs of the analysis (step parameters), not results."),
        "prose_4_percentages" => percentages(ctx),
        "prose_4_nrmsd" => nrmsd_claim(ctx),
        "fig_4_10" | "fig_4_11" => {
            let family = if id == "fig_4_10" { "sweep" } else { "dihedral" };
            let section = format!("ch4_{family}_turbulence_section");
            let maximum = ctx.cell(&section, "quantity", "cl_max_intensity_pct", "value");
            let mut a = Assessment::new(&[id, section.as_str()]).note(format!(
                "The CL maximum lies at I = {} % (the text: \"between 2 % and 3 %\").",
                maximum.map_or("–".into(), |v| mavpc_render::tables::format_significant(v, 4))
            ));
            a.notes.extend(axis_notes(ctx, entry, id));
            if id == "fig_4_10" {
                a = a.note(
                    "At the stated Λ = 30° the CM curve cannot lie on the printed CM axis (−0.45 … 0): the printed natural model gives −0.545 … −0.492 there, and Λ = 0 would fit (−0.44 … −0.39). The figure image is not available to settle how it was drawn; ours is drawn at the stated conditions.",
                );
            }
            a
        }
        "fig_4_3" | "fig_4_4" | "fig_4_5" | "fig_4_6" => Assessment::new(&[id]).note(
            "The dissertation draws 3-D surfaces over α and β; ours draws each force and moment against α with one line per β.",
        ),
        "fig_4_7" => {
            let mut a = Assessment::new(&[id]);
            a.notes.extend(axis_notes(ctx, entry, id));
            a
        }
        _ => return None,
    })
}

/// (sweep, intensity) of the unswept-smooth and swept-smooth configurations.
const CONFIGURATION: [[(&str, &str); 2]; 2] = [
    [("sweep_le_deg", "0"), ("turbulence_intensity_pct", "1.2")],
    [("sweep_le_deg", "10"), ("turbulence_intensity_pct", "1.2")],
];

fn neutral_point(ctx: &Context, quantity: &str) -> Option<f64> {
    ctx.cell("ch4_neutral_point", "quantity", quantity, "value")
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
    Assessment::new(&[id]).with(ctx.compare_table(
        id,
        id,
        &CONFIGURATION_KEY,
        &pairs,
        Tolerance::default(),
    ))
}

fn slopes(ctx: &Context, id: &str, unit: &str) -> Assessment {
    let mean = format!("mean_{unit}_per_deg");
    let sd = format!("sd_{unit}_per_deg");
    Assessment::new(&[id]).with(ctx.compare_table(
        id,
        id,
        &CONFIGURATION_KEY,
        &[(mean.as_str(), mean.as_str()), (sd.as_str(), sd.as_str())],
        Tolerance::default(),
    ))
}

fn table_4_6(ctx: &Context) -> Assessment {
    let id = "table_4_6";
    let Some(printed) = ctx.published(id) else {
        return Assessment::new(&[id]);
    };
    let comparisons = printed
        .rows
        .iter()
        .filter_map(|row| {
            let label = row.first()?.as_deref()?;
            let text = row.get(1)?.as_deref()?;
            let ours = match label {
                "Mean" => ctx.cell(
                    "table_4_6",
                    "statistic",
                    "mean",
                    "lift_curve_slope_N_per_deg",
                ),
                "σ" => ctx.cell(
                    "table_4_6",
                    "statistic",
                    "sample_sd",
                    "lift_curve_slope_N_per_deg",
                ),
                beta => ctx.cell_where(
                    "table_4_6",
                    &[("statistic", "slope"), ("beta_deg", beta)],
                    "lift_curve_slope_N_per_deg",
                ),
            };
            ctx.compare(
                id,
                &format!("{label}: lift_curve_slope_N_per_deg"),
                text,
                ours,
                Tolerance::default(),
            )
        })
        .collect();
    Assessment::new(&[id]).with(comparisons)
}

/// The Sec 4.1.5 percent changes (printed as magnitudes: "a 23 % decrease").
fn percentages(ctx: &Context) -> Assessment {
    let id = "prose_4_percentages";
    let Some(printed) = ctx.published(id) else {
        return Assessment::new(&["ch4_percent_changes"]);
    };
    let symbol = |prefix: &str| match prefix {
        "lift_alpha" => "Lα",
        "my_alpha" => "MYα",
        "y_beta" => "Yβ",
        "mx_beta" => "MXβ",
        _ => "MZβ",
    };
    let comparisons = printed
        .values
        .iter()
        .filter_map(|(name, v)| {
            let stem = name.strip_suffix("_pct")?;
            let (derivative, change) = [
                "sweep_smooth",
                "sweep_turbulent",
                "turbulence_unswept",
                "turbulence_swept",
            ]
            .iter()
            .find_map(|c| stem.strip_suffix(&format!("_{c}")).map(|d| (symbol(d), *c)))?;
            let ours = ctx
                .cell_where(
                    "ch4_percent_changes",
                    &[("derivative", derivative), ("change", change)],
                    "percent_change_pct",
                )
                .map(f64::abs);
            ctx.compare(id, name, &v.printed, ours, Tolerance::default())
        })
        .collect();
    let sweep_vs_turbulence = ["Lα", "MYα", "Yβ", "MXβ", "MZβ"]
        .iter()
        .filter_map(|d| {
            let get = |c: &str| {
                ctx.cell_where(
                    "ch4_percent_changes",
                    &[("derivative", d), ("change", c)],
                    "percent_change_pct",
                )
            };
            let (t, s) = (get("turbulence_unswept")?.abs(), get("sweep_smooth")?.abs());
            (t <= s).then(|| format!("{d} (turbulence {t:.1} % vs sweep {s:.1} %)"))
        })
        .collect::<Vec<_>>();
    let mut a = Assessment::new(&["ch4_percent_changes"])
        .with(comparisons)
        .note("Percent changes of the magnitudes of the mean derivatives, computed from our Tables 4-7…4-11.");
    if !sweep_vs_turbulence.is_empty() {
        a = a.note(format!(
            "The claim of Sec 4.1.5 that turbulence changes every derivative more than sweep does fails for {}.",
            sweep_vs_turbulence.join(", ")
        ));
    }
    a
}

/// "The vast majority of NRMSD values are below 5 %".
fn nrmsd_claim(ctx: &Context) -> Assessment {
    let sum = |column: &str| -> f64 {
        ["Lα", "MYα", "Yβ", "MXβ", "MZβ"]
            .iter()
            .filter_map(|d| ctx.cell("ch4_nrmsd_summary", "derivative", d, column))
            .sum()
    };
    let (below, all) = (sum("below_5_pct"), sum("subsets"));
    let my = ctx
        .cell("ch4_nrmsd_summary", "derivative", "MYα", "below_5_pct")
        .unwrap_or(f64::NAN);
    Assessment::new(&["ch4_nrmsd_summary"])
        .note(format!(
            "Claim: \"the vast majority of values are below 5 %\". Our NRMSD tables: {below} of {all} values ({:.0} %) are below 5 %, and {my} of the 16 MYα values.",
            100.0 * below / all
        ))
        .note("The claim is not supported as stated: two thirds are below 5 %, and none of the MYα subsets.")
}
