//! Chapters 7 and 8: how each published equation, table, figure and quoted
//! value of the LQR tracking control and the stochastic path evaluation is
//! compared with ours.

use mavpc_published::PublishedEntry;
use mavpc_report::assess::{axis_notes, Assessment};
use mavpc_report::comparison::Tolerance;
use mavpc_report::context::{Comparison, Context};

/// Why the mission probabilities can only be compared qualitatively.
const RECONSTRUCTED_MISSIONS: &str = "The dissertation gives the mission geometry, the heading command and the \
initial-condition distributions only through figure axes and a few bounds in the text; data/missions/*.yaml \
reconstructs them (each value with its provenance), so the printed probabilities can be compared only \
qualitatively. The printed tables and ours obey the same laws (inclusion–exclusion of Eq 8-11, the chain rule of \
Eq 8-12/8-13), which the tests check for ours.";

/// Why the longitudinal entries differ in the last printed digits.
const LONGITUDINAL_FROM_CHAIN: &str = "The longitudinal block is Eq 6-40 as the Chapter 4–6 chain regenerates it \
from the reconstructed tunnel data (linearize.model), not the printed Eq 6-40: its entries differ from the \
printed ones in the third or fourth figure (e.g. X_u −0.02802 against −0.02798), and the longitudinal gains \
inherit that (K(1,θ) 5.322 against 5.325). With the printed Eq 6-40 the gains agree with the printed ones to \
within 0.06 % (ratios 0.9994–1.0004, tests/control_steps.rs), which is still 1–3 units of the last printed \
digit for several gains: the published gains were computed from unrounded matrices.";

/// The assessment of a Chapter 7 or 8 item, if it has one.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        "eq_8_1" => Assessment::new(&["eq_8_2", "ch8_lateral_modes"])
            .with(matrix_comparisons(ctx, entry, "eq_8_2", &[("A", "A0"), ("B", "B")], |symbol, r, c| {
                symbol == "B" || !(is_longitudinal(r) || is_longitudinal(c))
            }))
            .note("Eq 8-1 is an input (data/avl/genmav.yaml). Its lateral block and B are compared with the Eq 8-2 we build from it; its longitudinal block is not used: the Eq 8-9 gains are reproduced only with Eq 8-2 at I = 0 (Eq 6-40 at 3.5 %), not with the AVL block Section 8.2 names (E8.6).")
            .note(lateral_modes_note(ctx)),
        "eq_8_2" => with_largest_miss(
            Assessment::new(&["eq_8_2", "ch8_lateral_modes"])
                .with(matrix_comparisons(ctx, entry, "eq_8_2", &[("A0", "A0"), ("A1", "A1"), ("B", "B")], |_, _, _| true)),
        )
            .deviation(LONGITUDINAL_FROM_CHAIN)
            .note("Lateral turbulence terms by the Section 8.1 rule (lateral_model.lateral_turbulence_factor = −0.1, v column only): they reproduce the printed 0.0219, 3.893, 0.0490 exactly.")
            .note(lateral_modes_note(ctx)),
        "eq_8_8" => Assessment::new(&["ch8_lqr_design", "eq_8_9"])
            .with(
                [
                    ctx.compare(id, "Q(int_psi,int_psi)", "1.5", design(ctx, "kff_weighted_norm_squared"), Tolerance::default()),
                ]
                .into_iter()
                .flatten()
                .collect(),
            )
            .note("Q and R are parameters of step lqr with Eq 8-8 as defaults. Compared: Q(∫ψ, ∫ψ) recovered from our gains by the CARE identity Kffᵀ·R·Kff = Q(∫ψ, ∫ψ), which holds because the integral state's column of A_supp is zero; the published Kff gives 0.3502² + 1.174² = 1.5009, which confirms Q(1,1) = 1.5, R = I and a continuous-time design."),
        "eq_8_9" => with_largest_miss(
            Assessment::new(&["eq_8_9", "ch8_lqr_design", "ch8_closed_loop_eigenvalues"])
                .with(matrix_comparisons(ctx, entry, "eq_8_9", &[("Kff", "Kff"), ("K", "K")], |_, _, _| true)),
        )
            .deviation(format!(
                "{LONGITUDINAL_FROM_CHAIN} K(2,v) = 0.02011 against the printed 0.02008 (0.16 %) also with the printed model; every other lateral gain matches to four figures."
            ))
            .note(format!(
                "Designed on Eq 8-2 at I = 0 with L_r, N_p sign-corrected (E8.1–E8.4, E8.6). CARE residual ‖AᵀX + XA − XBR⁻¹BᵀX + Q‖_F = {}, max Re λ of the design loop {} /s and of the PC closed loop of Eq 8-10 (p = 5, Kronecker gains) {} /s (ch8_lqr_design, ch8_closed_loop_eigenvalues).",
                short(design(ctx, "care_residual_norm")),
                short(design(ctx, "design_spectral_abscissa_per_s")),
                short(design(ctx, "pc_spectral_abscissa_per_s")),
            )),
        "table_8_1" | "table_8_2" => {
            let (prefix, mc) = if id == "table_8_1" {
                ("ch8_collision", "ch8_collision_monte_carlo")
            } else {
                ("ch8_sensing", "ch8_sensing_monte_carlo")
            };
            let screening = format!("{prefix}_screening");
            Assessment::new(&[id, mc, screening.as_str()])
                .with(ctx.compare_table(id, id, &[("probability", "probability")], &[("value", "value")], Tolerance::default()))
                .deviation(RECONSTRUCTED_MISSIONS)
                .note(monte_carlo_note(ctx, mc))
        }
        "prose_8_model" => {
            let order = ctx.value("vehicle").and_then(|v| v["pc_order"].as_f64());
            let (n_states, n_inputs) = ctx
                .value("eq_8_2")
                .map(|v| (v["states"].as_array().map_or(0, Vec::len), v["inputs"].as_array().map_or(0, Vec::len)))
                .unwrap_or((0, 0));
            let terms = order.map(|p| p + 1.0);
            let distribution = |k: &str| ctx.value("eq_8_2").and_then(|v| v["parameter"]["distribution"][k].as_f64());
            Assessment::new(&["eq_8_2", "vehicle"])
                .with(ctx.compare_values(
                    id,
                    &[
                        ("turbulence_intensity_mean_pct", distribution("mean")),
                        ("turbulence_intensity_sd_pct", distribution("sd")),
                        ("expanded_states", terms.map(|t| t * n_states as f64)),
                        ("expanded_inputs", terms.map(|t| t * n_inputs as f64)),
                    ],
                    Tolerance::default(),
                ))
                .note(format!(
                    "Hermite order {} (printed \"fifth\"); the Section 8.1 turbulence rule is applied with factor −0.1 (printed \"roughly one-tenth … of the opposite sign\"): A1/A0 in the v column = {}.",
                    order.map_or("–".into(), |p| format!("{p}")),
                    short(v_column_ratio(ctx)),
                ))
        }
        "prose_8_collision" => {
            let kept = count_rows(ctx, "ch8_collision_screening", |kind, kept| kind == "no-fly zone" && kept);
            let ignored = count_rows(ctx, "ch8_collision_screening", |kind, kept| kind == "no-fly zone" && !kept);
            Assessment::new(&["ch8_collision_screening"])
                .with(ctx.compare_values(id, &[("obstacles_kept", kept)], Tolerance::default()))
                .note(format!(
                    "Screening (mean ± kσ envelope, then P(zone | x_POI) against the mission's threshold) keeps {} no-fly zones and ignores {} (printed \"the two remaining obstacles are ignored\").",
                    kept.map_or("–".into(), |v| format!("{v}")),
                    ignored.map_or("–".into(), |v| format!("{v}"))
                ))
        }
        "prose_8_sensing" => Assessment::new(&["table_8_2", "ch8_sensing_screening"])
            .with(ctx.compare_values(
                id,
                &[(
                    "partial_success",
                    ctx.cell("table_8_2", "probability", "P(partial success)", "value"),
                )],
                Tolerance::default(),
            ))
            .deviation(RECONSTRUCTED_MISSIONS)
            .note("The four targets, the roll bounds ±0.2 rad (±11.5°) and the lateral bounds of targets 3 (−93…−83 m) and 4 (−10…+10 m) are inputs of data/missions/sensing.yaml taken from this text. Eq 8-13's partial success is computed by the same chain rule, P(S4 | S2 ∩ S1)·P(S2 | S1)·P(S1)."),
        "prose_7_moment_matching" | "prose_7_two_moment_reconstruction" => Assessment::new(&["ch7_demo_probabilities"]).note(
            "Method statements: Eq 7-20 matches as many moments of each state as its expansion order allows (the method note of ch7_demo_probabilities and Tables 8-1/8-2 says how many); the two-moment Gaussian reconstruction uses exactly the means, variances and covariances of x, y (and φ for sensing) listed here. path_evaluation.reconstruction = power_normal adds skewness and kurtosis where the moments admit it.",
        ),
        "fig_8_1" => Assessment::new(&[]).note("The loop of Fig 8-1 is built by control::parametric_tracking_loop (closed loop with the heading integral and the Eq 3-56 kinematics)."),
        "fig_7_7" | "fig_7_8" | "fig_7_9" | "fig_7_10" | "fig_7_11" | "fig_7_12" => {
            let mut a = Assessment::new(&[id]).note(
                "Section 7.3's demonstration vehicle is a constant-velocity point mass with Gaussian (u, v) and a reconstructed geometry (data/missions/ch7_demo.yaml): Algorithm 7.1 is exact for it, so the figure checks the method, not the dissertation's numbers.",
            );
            a.notes.extend(axis_notes(ctx, entry, id));
            a
        }
        "fig_8_2" | "fig_8_3" | "fig_8_4" | "fig_8_5" | "fig_8_6" | "fig_8_7" | "fig_8_8" | "fig_8_9" | "fig_8_10" | "fig_8_11" | "fig_8_12" | "fig_8_13" => {
            let mut a = Assessment::new(&[id]).note(RECONSTRUCTED_MISSIONS);
            a.notes.extend(axis_notes(ctx, entry, id));
            if id == "fig_8_11" {
                a = a.note("The printed roll axis −0.3 … 0.3 is labelled in degrees but matches the ±0.2 rad bounds of the text only in radians; ours is drawn in degrees.");
            }
            a
        }
        _ => return None,
    })
}

/// A note with the largest relative difference among the values outside
/// tolerance, so a reader sees the size of a documented deviation at once.
fn with_largest_miss(a: Assessment) -> Assessment {
    let misses: Vec<&Comparison> = a.comparisons.iter().filter(|c| !c.within).collect();
    let Some(worst) = misses
        .iter()
        .max_by(|x, y| x.relative_difference.total_cmp(&y.relative_difference))
    else {
        return a;
    };
    let note = format!(
        "{} of {} values outside the half-unit tolerance; the largest relative difference is {} % ({}).",
        misses.len(),
        a.comparisons.len(),
        mavpc_render::tables::format_significant(100.0 * worst.relative_difference, 2),
        worst.item
    );
    a.note(note)
}

fn is_longitudinal(state: &str) -> bool {
    mavpc_numerics::control::LONGITUDINAL_STATES.contains(&state)
}

fn design(ctx: &Context, quantity: &str) -> Option<f64> {
    ctx.cell("ch8_lqr_design", "quantity", quantity, "value")
}

fn short(x: Option<f64>) -> String {
    x.map_or("–".into(), |v| {
        mavpc_render::tables::format_significant(v, 4)
    })
}

/// Compares every printed matrix entry (published symbol → our symbol in the
/// JSON model `ours`) that `keep(symbol, row, column)` selects. Items are named
/// `symbol(row,column)` with state and input names (K and Kff rows by number).
fn matrix_comparisons(
    ctx: &Context,
    entry: &PublishedEntry,
    ours: &str,
    symbols: &[(&str, &str)],
    keep: impl Fn(&str, &str, &str) -> bool,
) -> Vec<Comparison> {
    let Some(model) = ctx.value(ours) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (published, our_symbol) in symbols {
        let Some(rows) = entry.matrices.get(*published) else {
            continue;
        };
        let gains = published.starts_with('K');
        let (row_names, column_names): (Vec<String>, Vec<String>) = match (gains, *published) {
            (true, _) => (
                (1..=rows.len()).map(|i| i.to_string()).collect(),
                entry.states.clone(),
            ),
            (false, "B") => (entry.states.clone(), entry.inputs.clone()),
            _ => (entry.states.clone(), entry.states.clone()),
        };
        for (i, row) in rows.iter().enumerate() {
            for (j, printed) in row.iter().enumerate() {
                let (r, c) = (
                    row_names.get(i).map_or("", String::as_str),
                    column_names.get(j).map_or("", String::as_str),
                );
                if !keep(published, r, c) {
                    continue;
                }
                let item = if *published == "Kff" {
                    format!("Kff({r})")
                } else {
                    format!("{published}({r},{c})")
                };
                let value = model[*our_symbol][i][j].as_f64();
                out.extend(ctx.compare(&entry.id, &item, printed, value, Tolerance::default()));
            }
        }
    }
    out
}

fn lateral_modes_note(ctx: &Context) -> String {
    let Some(t) = ctx.table("ch8_lateral_modes") else {
        return "ch8_lateral_modes is missing.".into();
    };
    let (Some(k), Some(re), Some(im)) = (
        t.column_index("signs"),
        t.column_index("eigenvalue_re_per_s"),
        t.column_index("eigenvalue_im_rad_s"),
    ) else {
        return "ch8_lateral_modes has unexpected columns.".into();
    };
    let list = |label: &str| -> String {
        t.rows
            .iter()
            .filter(|r| matches!(&r[k], mavpc_render::tables::Cell::Text(s) if s == label))
            .filter_map(|r| match (&r[re], &r[im]) {
                (mavpc_render::tables::Cell::Number(a), mavpc_render::tables::Cell::Number(b))
                    if *b >= 0.0 =>
                {
                    Some(if *b == 0.0 {
                        mavpc_render::tables::format_significant(*a, 4)
                    } else {
                        format!(
                            "{} ± {}j",
                            mavpc_render::tables::format_significant(*a, 4),
                            mavpc_render::tables::format_significant(*b, 4)
                        )
                    })
                }
                _ => None,
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "Lateral modes at I = 0 (ch8_lateral_modes): printed signs {{{}}} (unstable, no Dutch roll); corrected L_r, N_p {{{}}} (roll, Dutch roll, spiral, heading).",
        list("printed"),
        list("corrected")
    )
}

/// A1/A0 of the v column of the L_v row (the rule's factor as applied).
fn v_column_ratio(ctx: &Context) -> Option<f64> {
    let m = ctx.value("eq_8_2")?;
    let states: Vec<&str> = m["states"]
        .as_array()?
        .iter()
        .filter_map(|s| s.as_str())
        .collect();
    let (p, v) = (
        states.iter().position(|s| *s == "p")?,
        states.iter().position(|s| *s == "v")?,
    );
    Some(m["A1"][p][v].as_f64()? / m["A0"][p][v].as_f64()?)
}

/// Rows of a screening table by kind and kept flag.
fn count_rows(ctx: &Context, table: &str, select: impl Fn(&str, bool) -> bool) -> Option<f64> {
    let t = ctx.table(table)?;
    let (k, kept) = (t.column_index("kind")?, t.column_index("kept")?);
    let text = |c: &mavpc_render::tables::Cell| match c {
        mavpc_render::tables::Cell::Text(s) => s.clone(),
        _ => String::new(),
    };
    Some(
        t.rows
            .iter()
            .filter(|r| select(&text(&r[k]), text(&r[kept]) == "yes"))
            .count() as f64,
    )
}

/// How Algorithm 7.2 compares with the Monte Carlo of the same model.
fn monte_carlo_note(ctx: &Context, table: &str) -> String {
    let Some(t) = ctx.table(table) else {
        return format!("{table} is missing.");
    };
    let Some(j) = t.column_index("algorithm_within_interval") else {
        return format!("{table} has no algorithm_within_interval column.");
    };
    let decided: Vec<bool> = t
        .rows
        .iter()
        .filter_map(|r| match &r[j] {
            mavpc_render::tables::Cell::Text(s) if s == "yes" || s == "no" => Some(s == "yes"),
            _ => None,
        })
        .collect();
    format!(
        "Monte Carlo of the same model ({table}, the dissertation has none): Algorithm 7.2 lies inside the Monte Carlo confidence interval for {} of {} decided probabilities; the PC-surrogate column shows how much of the difference is the two-moment Gaussian reconstruction rather than the PC model.",
        decided.iter().filter(|b| **b).count(),
        decided.len()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_engine::UpstreamArtifact;
    use mavpc_published::PublishedDocument;

    const PUBLISHED: &str = "
source: roberts2012
entries:
  - id: eq_8_9
    kind: matrices
    title: LQR tracking gains
    location: Eq 8-9
    states: [u, w]
    inputs: [delta_elev]
    matrices:
      Kff:
        - ['-0.3502']
      K:
        - ['-0.1181', '-0.3737']
";

    fn gains(k_u: f64) -> UpstreamArtifact {
        let value = serde_json::json!({
            "states": ["u", "w"],
            "inputs": ["delta_e"],
            "Kff": [[-0.35025]],
            "K": [[k_u, -0.37368]],
        });
        UpstreamArtifact {
            reference: "lqr.eq_8_9".into(),
            hash: "h".into(),
            producer_key: "k".repeat(64),
            kind: "value".into(),
            value,
            published: vec!["results/models/eq_8_9.json".into()],
        }
    }

    fn comparisons(k_u: f64) -> Vec<Comparison> {
        let doc = PublishedDocument::from_yaml_str(PUBLISHED).unwrap();
        let a = gains(k_u);
        let ctx = Context::new(&[&a], &[doc]);
        let entry = ctx.published("eq_8_9").unwrap().clone();
        matrix_comparisons(
            &ctx,
            &entry,
            "eq_8_9",
            &[("Kff", "Kff"), ("K", "K")],
            |_, _, _| true,
        )
    }

    #[test]
    fn gains_are_compared_entry_by_entry_with_the_k_u_erratum() {
        let c = comparisons(-0.18098);
        let items: Vec<&str> = c.iter().map(|c| c.item.as_str()).collect();
        assert_eq!(items, ["Kff(1)", "K(1,u)", "K(1,w)"]);
        assert!(c.iter().all(|c| c.within), "{c:?}");
        assert_eq!(c[1].erratum, Some("E8.5"));
        // The printed digit error itself is not accepted.
        assert!(!comparisons(-0.1181)[1].within);
    }

    #[test]
    fn largest_miss_names_the_worst_item() {
        let a = with_largest_miss(Assessment::new(&["eq_8_9"]).with(comparisons(-0.1181)));
        let note = a.notes.last().unwrap();
        assert!(
            note.starts_with("1 of 3 values") && note.contains("K(1,u)"),
            "{note}"
        );
    }
}
