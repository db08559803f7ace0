//! Chapter 5: how the published table, figures and quoted values of the
//! polynomial chaos theory chapter are compared with ours. The chapter's
//! example system is not identified in the text; ours is the fifth-order
//! expansion of Eq 6-40 (the GenMAV model of Chapter 6).

use crate::pc_expand::EXPANSION;
use crate::pc_simulate::{FIG_5_1, FIG_5_2, FIG_5_3, FIG_5_4, FIG_5_5, FIG_5_6, MONTE_CARLO_RUNS};
use mavpc_published::PublishedEntry;
use mavpc_render::tables::format_significant;
use mavpc_report::assess::{axis_notes, Assessment};
use mavpc_report::comparison::Tolerance;
use mavpc_report::context::Context;

const EXAMPLE_SYSTEM: &str = "The text does not identify the example system of Figs 5-1…5-6; ours is the fifth-order \
expansion of Eq 6-40 (I ~ N(3.5 %, 1 %)), modes numbered as in Sec 6.5, so the curves can differ from the printed ones \
in scale and shape.";

/// The assessment of a Chapter 5 item, if it has one.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        "table_5_1" => Assessment::new(&[EXPANSION.name()]).note(
            "A table of names (the Wiener–Askey correspondence), implemented rather than computed: the polychaos module \
provides all four families — Hermite (Gaussian), Legendre (uniform), Jacobi (beta), Laguerre (gamma) — with Gauss \
quadrature and exact triple products, chosen by pc_expand's `family` parameter (Hermite, as in the dissertation).",
        ),
        "prose_5_monte_carlo" => monte_carlo(ctx),
        "prose_5_example_modes" => Assessment::new(&[FIG_5_5.id(), FIG_5_6.id()]).note(
            "Mode labels of the unidentified example system. Our Figs 5-5 and 5-6 show the modes with the same numbers \
(7 and 11, 3 and 6) of our expansion: phugoid modes for Fig 5-5, short-period modes for Fig 5-6.",
        )
        .finding(
            "The example system of Chapter 5 (Figs 5-1…5-6, the 3-of-100 Monte Carlo check) is never identified in the text.",
            "Its figures and numbers cannot be reproduced, only illustrated: ours use the Eq 6-40 expansion, so they agree in kind, not in value.",
        ),
        _ if [FIG_5_1, FIG_5_2, FIG_5_3, FIG_5_4, FIG_5_5, FIG_5_6]
            .iter()
            .any(|f| f.is(id)) =>
        {
            let mut a = Assessment::new(&[id])
                .note(EXAMPLE_SYSTEM)
                .note(crate::assess_section_6_5::MODAL_SCALE);
            if [FIG_5_1, FIG_5_2, FIG_5_5].iter().any(|f| f.is(id)) {
                a = a.note(
                    "The variance bounds are mean ± 3σ with Var = Σ_{k≥1} c_k²⟨φ_k²⟩ for the monic basis (E5.2).",
                );
            }
            a.notes.extend(axis_notes(ctx, entry, id));
            a
        }
        _ => return None,
    })
}

/// Sec 5.4.2.3: 100 Monte Carlo runs against the mean ± 3σ bounds of Fig 5-2.
fn monte_carlo(ctx: &Context) -> Assessment {
    let row = ctx.rows(&MONTE_CARLO_RUNS).into_iter().next();
    let row = row.as_ref();
    // A Gaussian state lies inside mean ± 3σ with probability erf(3/√2).
    let gaussian_inside_pct = 100.0 * statrs::function::erf::erf(3.0 / std::f64::consts::SQRT_2);
    let runs = row.map(|r| r.runs as f64);
    let outside = row.map(|r| r.runs_outside_bounds as f64);
    let fraction = row.map(|r| r.fraction_of_samples_outside);
    let mode = row.map(|r| r.mode);
    Assessment::new(&[MONTE_CARLO_RUNS.id(), FIG_5_2.id()])
        .with(ctx.compare_values(
            "prose_5_monte_carlo",
            &[
                ("monte_carlo_runs", runs),
                ("runs_outside_bounds", outside),
            ],
            Tolerance::Absolute(0.0),
        ))
        .with(ctx.compare_values(
            "prose_5_monte_carlo",
            &[(
                "expected_fraction_inside_if_gaussian_pct",
                Some(gaussian_inside_pct),
            )],
            Tolerance::default(),
        ))
        .deviation(format!(
            "The example system is not identified. Ours (u under mode {} of the Eq 6-40 expansion, {} frozen-model runs) \
has {} runs leaving the bounds at some time and {} % of all (run, time) samples outside: under a single expanded mode the \
PC solution is a fixed random shape times one deterministic oscillation, so its σ vanishes at every zero crossing of the \
mean while each exact frozen run, at its own frequency, does not. The printed 3 of 100 is not a property such a modal \
comparison has in general.",
            mode.map_or("–".into(), |m| format!("{m}")),
            runs.map_or("–".into(), |m| format!("{m}")),
            outside.map_or("–".into(), |m| format!("{m}")),
            fraction.map_or("–".into(), |f| format_significant(100.0 * f, 3)),
        ))
        .note(format!(
            "99.7 % is the Gaussian probability of lying within ±3σ, erf(3/√2) = {} % (compared to its printed digits). \
The bounds are mean ± 3σ (\"bound_width_sigma\"), with the variance corrected for the basis norms (E5.2).",
            format_significant(gaussian_inside_pct, 5)
        ))
}
