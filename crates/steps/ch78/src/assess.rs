//! Chapters 7 and 8: how each published equation, table, figure and quoted
//! value of the LQR tracking control and the stochastic path evaluation is
//! compared with ours.

use crate::lateral_model::{EQ_8_2, LATERAL_MODES, VEHICLE};
use crate::lqr::{
    DesignCheckRow, DesignModel, CLOSED_LOOP_EIGENVALUES, CONTROLLER, EQ_8_9, LQR_DESIGN,
};
use crate::path_evaluation::{self as evaluation, EvaluationIds, ProbabilityRow, YesNo, FIG_8_11};
use crate::path_monte_carlo::{self as monte_carlo, MonteCarloIds, MonteCarloRow};
use crate::printed_control::{
    gains_from_printed_model, linearized_printed_quadratic, printed_linear_model,
    LongitudinalRanges, PrintedTree,
};
use mavpc_engine::{ModelId, TableId};
use mavpc_numerics::probability::{chain_rule_atoms, TotalProbabilityCheck, ZoneKind};
use mavpc_published::ErratumKind;
use mavpc_published::PublishedEntry;
use mavpc_report::assess::{axis_notes, printed_cell, short, Assessment, Evidence};
use mavpc_report::comparison::{Interval, Printed, Tolerance};
use mavpc_report::context::{Comparison, Context};
use serde::de::DeserializeOwned;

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
inherit that (K(1,θ) 5.322 against 5.325). The printed-model control rows redo the computation on the printed \
digits (the block from the printed Eq 6-40 and Eq 6-38, the tracker on the printed Eq 8-2 and Eq 8-8): where they \
too miss, the printed result does not follow from the printed model to its printed digits.";

/// The assessment of a Chapter 7 or 8 item, if it has one.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        "eq_8_1" => eq_8_1(ctx, entry),
        _ if EQ_8_2.is(id) => eq_8_2(ctx, entry),
        "eq_8_8" => eq_8_8(ctx, id),
        _ if EQ_8_9.is(id) => eq_8_9(ctx, entry),
        _ if evaluation::COLLISION.probabilities.is(id) => {
            probability_table(ctx, &evaluation::COLLISION, &monte_carlo::COLLISION)
        }
        _ if evaluation::SENSING.probabilities.is(id) => {
            probability_table(ctx, &evaluation::SENSING, &monte_carlo::SENSING)
        }
        "prose_8_model" => prose_8_model(ctx, id),
        "prose_8_collision" => prose_8_collision(ctx, id),
        "prose_8_sensing" => prose_8_sensing(ctx, id),
        "prose_7_moment_matching" | "prose_7_two_moment_reconstruction" => Assessment::new(&[evaluation::CHAPTER7_DEMO.probabilities.id()]).note(
            "Method statements: Eq 7-20 matches as many moments of each state as its expansion order allows (the method note of ch7_demo_probabilities and Tables 8-1/8-2 says how many); the two-moment Gaussian reconstruction uses exactly the means, variances and covariances of x, y (and φ for sensing) listed here. path_evaluation.reconstruction = power_normal adds skewness and kurtosis where the moments admit it.",
        ),
        "fig_8_1" => Assessment::new(&[]).note("The loop of Fig 8-1 is built by control::parametric_tracking_loop (closed loop with the heading integral and the Eq 3-56 kinematics)."),
        _ if has_figure(&evaluation::CHAPTER7_DEMO, id) => demonstration_figure(ctx, entry),
        _ if has_figure(&evaluation::COLLISION, id) || has_figure(&evaluation::SENSING, id) => {
            mission_figure(ctx, entry)
        }
        _ => return None,
    })
}

/// Eq 8-1 (an input): its lateral block and B against the Eq 8-2 built from it.
fn eq_8_1(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    with_lateral_modes(ctx, Assessment::new(&[EQ_8_2.id(), LATERAL_MODES.id()]))
        .evidence(Evidence::InputEcho)
        .finding(
            "The printed lateral block of Eq 8-1/8-2 has L_r and N_p with the wrong signs (E8.1–E8.4): as printed it has an unstable real root and no Dutch roll.",
            "Nothing of Chapter 8 can be run on the matrices as printed; the Eq 8-9 gains, the lateral modes and the PC closed loop all require the sign-corrected L_r, N_p, which every result here uses.",
        )
        .with(matrix_comparisons(ctx, entry, EQ_8_2, &[("A", "A0"), ("B", "B")], |symbol, r, c| {
            symbol == "B" || !(is_longitudinal(r) || is_longitudinal(c))
        }))
        .note("Eq 8-1 is an input (data/avl/genmav.yaml). Its lateral block and B are compared with the Eq 8-2 we build from it; its longitudinal block is not used: the Eq 8-9 gains are reproduced only with Eq 8-2 at I = 0 (Eq 6-40 at 3.5 %), not with the AVL block Section 8.2 names (E8.6).")
        .note(lateral_modes_note(ctx))
}

/// Eq 8-2: every entry of A0, A1 and B.
fn eq_8_2(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let from_eq_8_1 = |symbol: &str, r: &str, c: &str| {
        symbol == "B" || (symbol == "A0" && !(is_longitudinal(r) || is_longitudinal(c)))
    };
    with_largest_miss(
        Assessment::new(&[EQ_8_2.id(), LATERAL_MODES.id()])
            .with_evidence(
                Evidence::InputEcho,
                matrix_comparisons(ctx, entry, EQ_8_2, &[("A0", "A0"), ("A1", "A1"), ("B", "B")], from_eq_8_1),
            )
            .with(matrix_comparisons(
                ctx,
                entry,
                EQ_8_2,
                &[("A0", "A0"), ("A1", "A1"), ("B", "B")],
                |s, r, c| !from_eq_8_1(s, r, c),
            ))
            .evidence(Evidence::Fitted),
    )
    .with_evidence(Evidence::PrintedArithmetic, longitudinal_control(ctx, entry))
    .deviation(LONGITUDINAL_FROM_CHAIN)
    .note(longitudinal_control_note(ctx, entry))
    .note("Lateral turbulence terms by the Section 8.1 rule (lateral_model.lateral_turbulence_factor = −0.1, v column only, read from \"roughly one-tenth … of the opposite sign\" so that it reproduces the printed 0.0219, 3.893, 0.0490). The lateral A0 and B are Eq 8-1 read back (input echo); the longitudinal block (Eq 6-40, calibrated) and A1 are fitted.")
    .calibration(
        "lateral_model.lateral_turbulence_factor = −0.1",
        "the printed lateral turbulence terms 0.0219, 3.893, 0.0490 of Eq 8-2",
    )
}

/// Eq 8-8: Q(∫ψ, ∫ψ) recovered from our gains by the CARE identity.
fn eq_8_8(ctx: &Context, id: &str) -> Assessment {
    let design = ctx.rows(&LQR_DESIGN);
    let printed_kff = ctx
        .published(EQ_8_9.id())
        .and_then(|e| e.matrices.get("Kff"))
        .map(|rows| {
            rows.iter()
                .filter_map(|r| Interval::printed(r.first()?))
                .fold(Interval::exact(0.0), |sum, k| sum + k * k)
        });
    let midpoint = printed_kff.map(|r| 0.5 * (r.lo + r.hi));
    Assessment::new(&[LQR_DESIGN.id(), EQ_8_9.id()])
        .with(
            ctx.compare(
                id,
                "Q(int_psi,int_psi)",
                "1.5",
                DesignCheckRow::find(&design, "kff_weighted_norm_squared"),
                Tolerance::default(),
            )
            .into_iter()
            .collect(),
        )
        .evidence(Evidence::InputEcho)
        .with_evidence(
            Evidence::PrintedArithmetic,
            ctx.compare(
                id,
                "Q(int_psi,int_psi) from the printed Kff",
                "1.5",
                midpoint,
                printed_kff.map_or_else(Tolerance::default, Tolerance::PrintedInputs),
            )
            .into_iter()
            .collect(),
        )
        .note("Q and R are parameters of step lqr with Eq 8-8 as defaults, so Q(∫ψ, ∫ψ) recovered from our gains is an input echo; the independent check is the printed Kff. Compared: Q(∫ψ, ∫ψ) recovered from our gains by the CARE identity Kffᵀ·R·Kff = Q(∫ψ, ∫ψ), which holds because the integral state's column of A_supp is zero; the published Kff gives 0.3502² + 1.174² = 1.5009, which confirms Q(1,1) = 1.5, R = I and a continuous-time design.")
}

/// Eq 8-9: every gain, with the accuracy of the design.
fn eq_8_9(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let rows = ctx.rows(&LQR_DESIGN);
    let design = |quantity: &str| dash_or(DesignCheckRow::find(&rows, quantity), short);
    with_largest_miss(with_closed_loop_modes(
        ctx,
        Assessment::new(&[EQ_8_9.id(), LQR_DESIGN.id(), CLOSED_LOOP_EIGENVALUES.id()]).with(
            matrix_comparisons(ctx, entry, EQ_8_9, &[("Kff", "Kff"), ("K", "K")], |_, _, _| true),
        ),
    ))
    .with_evidence(Evidence::PrintedArithmetic, printed_model_control(ctx, entry))
    .deviation(LONGITUDINAL_FROM_CHAIN)
    .note(control_note(ctx, entry))
    .note(format!(
        "Designed on Eq 8-2 at I = 0 with L_r, N_p sign-corrected (E8.1–E8.4, E8.6). CARE residual ‖AᵀX + XA − XBR⁻¹BᵀX + Q‖_F = {}, max Re λ of the design loop {} /s and of the PC closed loop of Eq 8-10 (p = 5, Kronecker gains) {} /s (ch8_lqr_design, ch8_closed_loop_eigenvalues).",
        design("care_residual_norm"),
        design("design_spectral_abscissa_per_s"),
        design("pc_spectral_abscissa_per_s"),
    ))
}

/// A success criterion of Chapter 8: (the name of its printed value, the
/// equation, the events required, the events forbidden).
type Criterion = (
    &'static str,
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
);

/// Eq 8-11: the collision mission reaches RFP and enters no no-fly zone.
const EQ_8_11: Criterion = ("P(success)", "Eq 8-11", &["RFP"], &["NF1", "NF2", "NF3"]);
/// Eq 8-12: the sensing mission senses all four targets.
const EQ_8_12: Criterion = ("P(success)", "Eq 8-12", &["S1", "S2", "S3", "S4"], &[]);
/// Eq 8-13: the partial success, targets 1, 2 and 4.
const EQ_8_13: Criterion = ("partial_success", "Eq 8-13", &["S1", "S2", "S4"], &[]);

/// Tables 8-1/8-2: every printed probability, with our Monte Carlo check
/// and the printed table's own arithmetic and structure.
fn probability_table(ctx: &Context, ids: &EvaluationIds, mc: &MonteCarloIds) -> Assessment {
    let id = ids.probabilities.id();
    let criterion = if ids
        .probabilities
        .is(evaluation::COLLISION.probabilities.id())
    {
        EQ_8_11
    } else {
        EQ_8_12
    };
    let comparisons = ctx.compare_table(
        id,
        ids.probabilities,
        &[("probability", "probability")],
        &[("value", "algorithm_7_2")],
        Tolerance::default(),
    );
    let structure = structure_note(&comparisons);
    let printed = ctx.published(id);
    Assessment::new(&[id, mc.table.id(), ids.screening.id()])
        .with(comparisons)
        .with_evidence(
            Evidence::PrintedArithmetic,
            printed_success(ctx, id, printed, criterion, |name| {
                printed.and_then(|e| printed_cell(e, name, "value"))
            }),
        )
        .deviation(RECONSTRUCTED_MISSIONS)
        .note(monte_carlo_note(ctx, mc))
        .note(printed_coherence_note(printed))
        .note(structure)
}

/// The success of `criterion` by the chain rule and inclusion–exclusion on
/// the printed conditionals of table `tree`, against the printed value that
/// `printed_value(name)` finds (item `… from the printed conditionals (Eq 8-1x)`).
fn printed_success<'e>(
    ctx: &Context,
    entry: &str,
    tree: Option<&PublishedEntry>,
    (name, equation, required, forbidden): Criterion,
    printed_value: impl Fn(&str) -> Option<&'e str>,
) -> Vec<Comparison> {
    let Some((value, range)) = tree
        .and_then(PrintedTree::read)
        .and_then(|t| t.success(required, forbidden))
    else {
        return Vec::new();
    };
    let Some(text) = printed_value(name) else {
        return Vec::new();
    };
    ctx.compare(
        entry,
        &format!("{name} from the printed conditionals ({equation})"),
        text,
        Some(value),
        Tolerance::PrintedInputs(range),
    )
    .into_iter()
    .collect()
}

/// The printed table's structural zeros (exclusive or unreachable events)
/// against ours.
fn structure_note(comparisons: &[Comparison]) -> String {
    let zeros: Vec<&Comparison> = comparisons
        .iter()
        .filter(|c| c.printed.value == 0.0)
        .collect();
    let ours: Vec<String> = zeros
        .iter()
        .filter(|c| c.ours.abs() >= 5e-5)
        .map(|c| format!("{} = {}", c.item.trim_end_matches(": value"), short(c.ours)))
        .collect();
    format!(
        "Structure: the printed table has {} probabilities printed 0.0000 (events it makes exclusive or unreachable); ours \
agrees on {} of them{}.",
        zeros.len(),
        zeros.len() - ours.len(),
        if ours.is_empty() {
            String::new()
        } else {
            format!(" and differs on {}", ours.join(", "))
        }
    )
}

/// The law of total probability over the printed conditionals: P(∩S) by
/// the chain rule from the printed values, then every atom by
/// inclusion–exclusion (the printed 0.0000 count as 0).
fn printed_atoms(entry: &PublishedEntry) -> Option<TotalProbabilityCheck> {
    let tree = PrintedTree::read(entry)?;
    Some(chain_rule_atoms(tree.events.len(), |k, given| {
        tree.conditional(k, given).map(|p| p.value)
    }))
}

/// What the law of total probability says about the printed table.
fn printed_coherence_note(entry: Option<&PublishedEntry>) -> String {
    match entry.and_then(printed_atoms) {
        Some(c) if c.min_atom < -1e-12 => format!(
            "Finding on the printed table (Algorithm 7.2 as published): its conditionals are not a probability assignment. The chain rule and inclusion–exclusion over all printed values give atoms P(exactly these events) summing to {:.4} with smallest atom {:.4} (negative mass {:.4}); no joint distribution of the events has these conditionals.",
            c.atom_sum, c.min_atom, c.negative_mass
        ),
        Some(c) => format!(
            "The printed conditionals are coherent: smallest atom {:.2e}.",
            c.min_atom
        ),
        None => "The printed table has no probability/value columns.".into(),
    }
}

/// Section 8.1: the distribution of I and the size of the expanded system.
fn prose_8_model(ctx: &Context, id: &str) -> Assessment {
    let order = ctx.decode(&VEHICLE).map(|v| v.pc_order as f64);
    let model = ctx.value(EQ_8_2);
    let (n_states, n_inputs) = model
        .map(|v| {
            (
                v["states"].as_array().map_or(0, Vec::len),
                v["inputs"].as_array().map_or(0, Vec::len),
            )
        })
        .unwrap_or((0, 0));
    let terms = order.map(|p| p + 1.0);
    let distribution = |k: &str| model.and_then(|v| v["parameter"]["distribution"][k].as_f64());
    Assessment::new(&[EQ_8_2.id(), VEHICLE.name()])
        .evidence(Evidence::InputEcho)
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
            dash_or(order, |p| p.to_string()),
            dash_or(v_column_ratio(ctx), short),
        ))
}

/// Section 8.3: the obstacles the screening keeps and ignores.
fn prose_8_collision(ctx: &Context, id: &str) -> Assessment {
    let screening = evaluation::COLLISION.screening;
    let rows = our_rows(ctx, &screening);
    let no_fly = ZoneKind::NoFly.name();
    let count = |kept: YesNo| {
        rows.as_ref().map(|rows| {
            rows.iter()
                .filter(|r| r.kind == no_fly && r.kept == kept)
                .count() as f64
        })
    };
    let (kept, ignored) = (count(YesNo::Yes), count(YesNo::No));
    Assessment::new(&[screening.id()])
        .with(ctx.compare_values(id, &[("obstacles_kept", kept)], Tolerance::default()))
        .evidence(Evidence::InputEcho)
        .finding(
            "The mission probabilities of Tables 8-1/8-2 cannot be reproduced: the mission geometry, heading command and initial-condition distributions are given only through figure axes and a few bounds.",
            "Chapter 8's numbers can be compared only in their structure; ours are computed on reconstructed missions (data/missions/*.yaml) and checked against their own Monte Carlo.",
        )
        .note("The reconstructed geometry (data/missions/collision.yaml) places the boxes so that three are kept: the count is an input echo.")
        .note(format!(
            "Screening (mean ± kσ envelope, then P(zone | x_POI) against the mission's threshold) keeps {} no-fly zones and ignores {} (printed \"the two remaining obstacles are ignored\").",
            dash_or(kept, |v| v.to_string()),
            dash_or(ignored, |v| v.to_string())
        ))
}

/// Section 8.4 and Eq 8-13: the partial success of the sensing mission.
fn prose_8_sensing(ctx: &Context, id: &str) -> Assessment {
    let ids = &evaluation::SENSING;
    let partial = ProbabilityRow::find(&ctx.rows(&ids.probabilities), "P(partial success)");
    let printed = ctx.published(id);
    Assessment::new(&[ids.probabilities.id(), ids.screening.id()])
        .with(ctx.compare_values(id, &[("partial_success", partial)], Tolerance::default()))
        .with_evidence(
            Evidence::PrintedArithmetic,
            printed_success(ctx, id, ctx.published(ids.probabilities.id()), EQ_8_13, |name| {
                Some(printed?.values.get(name)?.printed.as_str())
            }),
        )
        .deviation(RECONSTRUCTED_MISSIONS)
        .note("The four targets, the roll bounds ±0.2 rad (±11.5°) and the lateral bounds of targets 3 (−93…−83 m) and 4 (−10…+10 m) are inputs of data/missions/sensing.yaml taken from this text. Eq 8-13's partial success is computed by the same chain rule, P(S4 | S2 ∩ S1)·P(S2 | S1)·P(S1).")
}

/// Whether `id` names one of the figures of `ids`.
fn has_figure(ids: &EvaluationIds, id: &str) -> bool {
    ids.figures.iter().any(|f| f.id.is(id))
}

/// Figs 7-7…7-12: the point-mass demonstration checks the method.
fn demonstration_figure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let mut a = Assessment::new(&[entry.id.as_str()]).note(
        "Section 7.3's demonstration vehicle is a constant-velocity point mass with Gaussian (u, v) and a reconstructed geometry (data/missions/ch7_demo.yaml): Algorithm 7.1 is exact for it, so the figure checks the method, not the dissertation's numbers.",
    );
    a.notes.extend(axis_notes(ctx, entry, &entry.id));
    a
}

/// Figs 8-2…8-13: drawn on the reconstructed missions.
fn mission_figure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let mut a = Assessment::new(&[entry.id.as_str()]).note(RECONSTRUCTED_MISSIONS);
    a.notes.extend(axis_notes(ctx, entry, &entry.id));
    if FIG_8_11.is(&entry.id) {
        a = a.note("The printed roll axis −0.3 … 0.3 is labelled in degrees but matches the ±0.2 rad bounds of the text only in radians; ours is drawn in degrees.");
    }
    a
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

/// `x` shown by `show`, or a dash where we have none.
fn dash_or(x: Option<f64>, show: fn(f64) -> String) -> String {
    x.map_or("–".into(), show)
}

/// The rows of our table `id`, or None where it is absent.
fn our_rows<R: DeserializeOwned>(ctx: &Context, id: &TableId<R>) -> Option<Vec<R>> {
    ctx.table(id).map(|_| ctx.rows(id))
}

/// Compares every printed matrix entry (published symbol → our symbol in the
/// JSON model `ours`) that `keep(symbol, row, column)` selects. Items are named
/// `symbol(row,column)` with state and input names (K and Kff rows by number).
fn matrix_comparisons(
    ctx: &Context,
    entry: &PublishedEntry,
    ours: ModelId,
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
    let Some(rows) = our_rows(ctx, &LATERAL_MODES) else {
        return format!("{} is missing.", LATERAL_MODES.id());
    };
    let list = |signs: &str| -> String {
        rows.iter()
            .filter(|r| r.signs == signs && r.eigenvalue_im_rad_s >= 0.0)
            .map(|r| {
                if r.eigenvalue_im_rad_s == 0.0 {
                    short(r.eigenvalue_re_per_s)
                } else {
                    format!(
                        "{} ± {}j",
                        short(r.eigenvalue_re_per_s),
                        short(r.eigenvalue_im_rad_s)
                    )
                }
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
    let m = ctx.value(EQ_8_2)?;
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

/// How Algorithm 7.2 compares with the Monte Carlo of the same model.
fn monte_carlo_note(ctx: &Context, mc: &MonteCarloIds) -> String {
    let table = mc.table.id();
    let Some(rows) = our_rows(ctx, &mc.table) else {
        return format!("{table} is missing.");
    };
    let count = |pick: fn(&MonteCarloRow) -> Option<YesNo>| {
        let decided: Vec<YesNo> = rows.iter().filter_map(pick).collect();
        let inside = decided.iter().filter(|w| **w == YesNo::Yes).count();
        format!("{inside} of {}", decided.len())
    };
    let decomposition = mc.decomposition.map_or(String::new(), |(table, figure)| {
        format!(
            " {} splits each difference into PC truncation, first-level reconstruction, crossing-time treatment and re-simulation; {} draws the surrogate's pdf at each first-level POI beside the Gaussian Algorithm 7.2 reconstructs there.",
            table.id(),
            figure.id()
        )
    });
    format!(
        "Monte Carlo of the same model ({table}, the dissertation has none): Algorithm 7.2 lies inside the Monte Carlo confidence interval for {} probabilities with conditioning paths, the germ-space method (exact for the PC surrogate, coherent by construction) for {}.{decomposition}",
        count(|r| r.algorithm_within_interval),
        count(|r| r.germ_space_within_interval),
    )
}

/// The sign-corrected lateral modes at I = 0, for the report's modes table.
fn with_lateral_modes(ctx: &Context, mut a: Assessment) -> Assessment {
    for r in our_rows(ctx, &LATERAL_MODES).unwrap_or_default() {
        if r.signs == "corrected" && r.eigenvalue_im_rad_s >= 0.0 {
            a = a.mode(
                "lateral (corrected L_r, N_p)",
                "Eq 8-2, I = 0",
                r.eigenvalue_re_per_s,
                r.eigenvalue_im_rad_s,
            );
        }
    }
    a
}

/// The physical LQR closed loop, for the report's modes table.
fn with_closed_loop_modes(ctx: &Context, mut a: Assessment) -> Assessment {
    for r in our_rows(ctx, &CLOSED_LOOP_EIGENVALUES).unwrap_or_default() {
        if r.closed_loop == "physical" && r.eigenvalue_im_rad_s >= 0.0 {
            a = a.mode(
                "LQR closed loop",
                "Eq 8-2 at I = 0 with the Eq 8-9 gains",
                r.eigenvalue_re_per_s,
                r.eigenvalue_im_rad_s,
            );
        }
    }
    a
}

/// The corrected text of printed item `item` of `entry` where a number
/// erratum corrects it, else `printed`.
fn corrected_text(ctx: &Context, entry: &str, item: &str, printed: &str) -> String {
    ctx.errata()
        .find(|e| e.kind == ErratumKind::Number && e.entry == entry && e.item == item)
        .map_or_else(|| printed.to_owned(), |e| e.corrected.clone())
}

/// Eq 8-9 designed on the printed Eq 8-2 (with E8.3/E8.4) and Eq 8-8: all
/// 30 gains against the printed digits (named `… (printed-model control)`).
fn printed_model_control(ctx: &Context, entry: &PublishedEntry) -> Vec<Comparison> {
    let (Some(controller), Some(eq_8_2), Some(eq_8_8)) = (
        ctx.decode(&CONTROLLER),
        ctx.published(EQ_8_2.id()),
        ctx.published("eq_8_8"),
    ) else {
        return Vec::new();
    };
    if controller.design_model != DesignModel::ParametricMean {
        return Vec::new();
    }
    let vehicle = &controller.vehicle;
    let plant = vehicle.model.model.at(vehicle.turbulence_mean_pct);
    let corrected = |item: &str, text: &str| corrected_text(ctx, EQ_8_2.id(), item, text);
    let Some(gains) = gains_from_printed_model(
        &plant,
        &controller.gains.tracked_state,
        eq_8_2,
        eq_8_8,
        corrected,
    ) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (symbol, rows) in [
        ("Kff", entry.matrices.get("Kff")),
        ("K", entry.matrices.get("K")),
    ] {
        for (i, row) in rows.into_iter().flatten().enumerate() {
            for (j, printed) in row.iter().enumerate() {
                let (item, ours) = if symbol == "Kff" {
                    (format!("Kff({})", i + 1), gains.kff.get(i).copied())
                } else {
                    let state = entry.states.get(j).map_or("", String::as_str);
                    let ours =
                        (i < gains.k.nrows() && j < gains.k.ncols()).then(|| gains.k[(i, j)]);
                    (format!("K({},{state})", i + 1), ours)
                };
                out.extend(
                    ctx.compare(&entry.id, &item, printed, ours, Tolerance::default())
                        .map(|mut c| {
                            c.item = format!("{item} (printed-model control)");
                            c
                        }),
                );
            }
        }
    }
    out
}

/// How many of the printed gains the printed model gives.
fn control_note(ctx: &Context, entry: &PublishedEntry) -> String {
    let control = printed_model_control(ctx, entry);
    let within = control.iter().filter(|c| c.within).count();
    let worst = control
        .iter()
        .max_by(|a, b| a.relative_difference.total_cmp(&b.relative_difference));
    format!(
        "Printed-model control: designed on the printed Eq 8-2 (L_r, N_p sign-corrected) with the printed Q and R, {within} of {} gains round to the printed digits; the largest difference is {} ({}).",
        control.len(),
        worst.map_or("–".into(), |c| format!("{:.3} %", 100.0 * c.relative_difference)),
        worst.map_or("–", |c| c.item.as_str()),
    )
}

/// The sources of the Eq 8-2 longitudinal control: the printed Eq 6-40
/// (E6.1 applied) and the printed Eq 6-38 linearized at the printed Eq 6-39
/// intensity, each named as its comparisons are.
fn longitudinal_sources(ctx: &Context) -> Vec<(&'static str, LongitudinalRanges)> {
    let eq_6_40 = ctx
        .published("eq_6_40")
        .and_then(|e| printed_linear_model(e, |item, text| corrected_text(ctx, &e.id, item, text)));
    let i0 = ctx
        .published("eq_6_39")
        .and_then(|e| Printed::parse(&e.values.get("nominal_intensity_pct")?.printed));
    let eq_6_38 = ctx
        .published("eq_6_38")
        .zip(i0)
        .and_then(|(e, i0)| linearized_printed_quadratic(e, i0.value));
    [
        ("from the printed Eq 6-40", eq_6_40),
        ("from the printed Eq 6-38", eq_6_38),
    ]
    .into_iter()
    .filter_map(|(name, r)| Some((name, r?)))
    .collect()
}

/// Eq 8-2's longitudinal A0, A1 and elevator column against the ranges the
/// printed Eq 6-40 and Eq 6-38 digits allow (named `… from the printed Eq 6-4x`).
fn longitudinal_control(ctx: &Context, entry: &PublishedEntry) -> Vec<Comparison> {
    let states = mavpc_numerics::control::LONGITUDINAL_STATES;
    let index = |s: &str| entry.states.iter().position(|x| x == s);
    let elevator = [entry.inputs.first().map_or("", String::as_str)];
    let mut out = Vec::new();
    for (source, ranges) in longitudinal_sources(ctx) {
        for symbol in ["A0", "A1", "B"] {
            let columns: &[&str] = if symbol == "B" { &elevator } else { &states };
            for (row, column) in states
                .iter()
                .flat_map(|r| columns.iter().map(move |c| (*r, *c)))
            {
                let printed_column = if symbol == "B" {
                    Some(0)
                } else {
                    index(column)
                };
                let text = index(row)
                    .zip(printed_column)
                    .and_then(|(i, j)| entry.matrices.get(symbol)?.get(i)?.get(j));
                let (Some(text), Some(range)) = (text, ranges.get(symbol, row, column)) else {
                    continue;
                };
                out.extend(ctx.compare(
                    &entry.id,
                    &format!("{symbol}({row},{column}) {source}"),
                    text,
                    Some(0.5 * (range.lo + range.hi)),
                    Tolerance::PrintedInputs(range),
                ));
            }
        }
    }
    out
}

/// How much of Eq 8-2's longitudinal block the printed Eq 6-40 and Eq 6-38 give.
fn longitudinal_control_note(ctx: &Context, entry: &PublishedEntry) -> String {
    let control = longitudinal_control(ctx, entry);
    let count = |source: &str| {
        let of: Vec<&Comparison> = control
            .iter()
            .filter(|c| c.item.ends_with(source))
            .collect();
        let misses: Vec<&str> = of
            .iter()
            .filter(|c| !c.within)
            .filter_map(|c| c.item.split(' ').next())
            .collect();
        format!(
            "{} of {}{}",
            of.len() - misses.len(),
            of.len(),
            if misses.is_empty() {
                String::new()
            } else {
                format!(" (not: {})", misses.join(", "))
            }
        )
    };
    format!(
        "Printed-model control of the longitudinal block (A0, A1 and the elevator column): the printed Eq 6-40 (B(q, δe) with E6.1) gives {} entries of Eq 8-2 within its rounding; the printed Eq 6-38, linearized at the printed 3.5 % of Eq 6-39, {} within the range its rounding allows. Where the printed equations agree with each other and ours does not, the difference is our drift (Table 4-13), not the publication's.",
        count("Eq 6-40"),
        count("Eq 6-38"),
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
errata:
  - id: E8.5
    entry: eq_8_9
    item: K(1,u)
    printed: '-0.1181'
    corrected: '-0.1810'
    evidence: Digit error.
";

    fn gains(k_u: f64) -> UpstreamArtifact {
        let value = serde_json::json!({
            "states": ["u", "w"],
            "inputs": ["delta_e"],
            "Kff": [[-0.35025]],
            "K": [[k_u, -0.37368]],
        });
        UpstreamArtifact {
            reference: format!("lqr.{}", EQ_8_9.id()),
            hash: "h".into(),
            producer_key: "k".repeat(64),
            kind: "value".into(),
            value,
            published: vec![format!("results/models/{}.json", EQ_8_9.id())],
        }
    }

    fn comparisons(k_u: f64) -> Vec<Comparison> {
        let doc = PublishedDocument::from_yaml_str(PUBLISHED).unwrap();
        let a = gains(k_u);
        let ctx = Context::new(&[&a], &[doc]);
        let entry = ctx.published(EQ_8_9.id()).unwrap().clone();
        matrix_comparisons(
            &ctx,
            &entry,
            EQ_8_9,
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
        assert_eq!(c[1].erratum.as_deref(), Some("E8.5"));
        // The printed digit error itself is not accepted.
        assert!(!comparisons(-0.1181)[1].within);
    }

    /// Table 8-2 as printed: P(S3) = 0.3551, P(S4) = 0.9999 and P(S4 | S3) = 0
    /// alone give P(neither) = 1 − 0.3551 − 0.9999 < 0; over all printed values
    /// the smallest atom is −0.2521.
    #[test]
    fn printed_table_8_2_is_not_a_probability_assignment() {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../../data/published/roberts2012_ch8.yaml"),
        )
        .unwrap();
        let doc = PublishedDocument::from_yaml_str(&text).unwrap();
        let entry = |id: &str| doc.entries.iter().find(|e| e.id == id).unwrap().clone();
        let c = printed_atoms(&entry("table_8_2")).unwrap();
        assert!((c.atom_sum - 1.0).abs() < 1e-12, "{c:?}");
        assert!((c.min_atom + 0.2521).abs() < 1e-4, "{c:?}");
        let c = printed_atoms(&entry("table_8_1")).unwrap();
        assert!((c.min_atom + 0.0030).abs() < 1e-4, "{c:?}");
        assert!(printed_coherence_note(Some(&entry("table_8_2"))).contains("-0.2521"));
    }

    #[test]
    fn largest_miss_names_the_worst_item() {
        let a = with_largest_miss(Assessment::new(&[EQ_8_9.id()]).with(comparisons(-0.1181)));
        let note = a.notes.last().unwrap();
        assert!(
            note.starts_with("1 of 3 values") && note.contains("K(1,u)"),
            "{note}"
        );
    }
}
