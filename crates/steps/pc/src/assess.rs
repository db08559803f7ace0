//! Chapter 5: how the published table, figures and quoted values of the
//! polynomial chaos theory chapter are compared with ours. The chapter's
//! example system is not identified in the text; ours is the fifth-order
//! expansion of Eq 6-40 (the GenMAV model of Chapter 6).

use crate::band_runs::RunKind;
use crate::pc_expand::EXPANSION;
use crate::pc_simulate::{
    MonteCarloRunsRow, FIG_5_1, FIG_5_2, FIG_5_3, FIG_5_4, FIG_5_5, FIG_5_6, MODE_CONTRAST,
    MONTE_CARLO_RUNS,
};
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
        "prose_5_example_modes" => mode_contrast(
            ctx,
            Assessment::new(&[FIG_5_5.id(), FIG_5_6.id(), MODE_CONTRAST.id()])
                .note(
                    "Mode labels of the unidentified example system. Our Figs 5-5 and 5-6 show the modes with the same \
numbers (7 and 11, 3 and 6) of our expansion: phugoid modes for Fig 5-5, short-period modes for Fig 5-6.",
                )
                .finding(
                    "The example system of Chapter 5 (Figs 5-1…5-6, the 3-of-100 Monte Carlo check) is never identified in the text.",
                    "Its figures and numbers cannot be reproduced, only illustrated: ours use the Eq 6-40 expansion, so they agree in kind, not in value.",
                ),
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
            if FIG_5_3.is(id) {
                a = a.deviation(
                    "The printed figure draws the skewness, a dimensionless number, on the \"U (m/s)\" axis of the mean \
and σ; ours draws it on its own dimensionless axis below them (same curves).",
                );
            }
            if FIG_5_5.is(id) || FIG_5_6.is(id) {
                a = mode_contrast(ctx, a);
            }
            a.notes.extend(axis_notes(ctx, entry, id));
            a
        }
        _ => return None,
    })
}

/// P(X ≥ k) for X ~ Binomial(n, p).
fn binomial_upper_tail(n: usize, k: usize, p: f64) -> f64 {
    let below: f64 = (0..k.min(n + 1))
        .map(|j| {
            let ln_choose = statrs::function::factorial::ln_binomial(n as u64, j as u64);
            (ln_choose + j as f64 * p.ln() + (n - j) as f64 * (1.0 - p).ln()).exp()
        })
        .sum();
    (1.0 - below).max(0.0)
}

/// One Fig 5-2 row in words: the count, its interval and the exact expectation.
fn runs_in_words(r: &MonteCarloRunsRow) -> String {
    format!(
        "{} of {} {} runs leave the bounds (95 % interval {}…{}; exact probability {}, expected {}); {} % of the \
(run, time) samples lie outside (expected {} %)",
        r.runs_outside_bounds,
        r.runs,
        r.run_kind.replace('_', "-"),
        format_significant(r.outside_ci95_low, 3),
        format_significant(r.outside_ci95_high, 3),
        format_significant(r.exact_probability_outside, 3),
        format_significant(r.expected_runs_outside, 3),
        format_significant(100.0 * r.fraction_of_samples_outside, 3),
        format_significant(100.0 * r.expected_fraction_of_samples_outside, 3),
    )
}

/// Sec 5.4.2.3: 100 Monte Carlo runs against the mean ± 3σ bounds of Fig 5-2.
fn monte_carlo(ctx: &Context) -> Assessment {
    let rows = ctx.rows(&MONTE_CARLO_RUNS);
    let surrogate = rows
        .iter()
        .find(|r| r.run_kind == RunKind::PcSurrogate.id());
    let frozen = rows
        .iter()
        .find(|r| r.run_kind == RunKind::FrozenModel.id());
    // A Gaussian state lies inside mean ± 3σ with probability erf(3/√2).
    let gaussian_inside_pct = 100.0 * statrs::function::erf::erf(3.0 / std::f64::consts::SQRT_2);
    let runs = surrogate.map(|r| r.runs as f64);
    let outside = surrogate.map(|r| r.runs_outside_bounds as f64);
    let mut a = Assessment::new(&[MONTE_CARLO_RUNS.id(), FIG_5_2.id()])
        .with(ctx.compare_values(
            "prose_5_monte_carlo",
            &[("monte_carlo_runs", runs), ("runs_outside_bounds", outside)],
            Tolerance::Absolute(0.0),
        ))
        .with(ctx.compare_values(
            "prose_5_monte_carlo",
            &[(
                "expected_fraction_inside_if_gaussian_pct",
                Some(gaussian_inside_pct),
            )],
            Tolerance::default(),
        ));
    if let Some(r) = surrogate {
        a = a.deviation(format!(
            "The example system is not identified. Ours is u under mode {} of the Eq 6-40 expansion, the runs samples \
of the PC surrogate x(t, ξ) (\"Monte Carlo runs of a PCE system\") with the initial state and germ of the bounds: {}. \
The count agrees with the exact probability of leaving the bounds (the germ measure of the set of ξ whose run leaves \
them; evidence: independent, Monte Carlo against an exact computation). For our output the printed 3 of 100 would be \
P(X ≥ 3) = {} under Binomial(100, {}); the printed count is a property of the dissertation's example, not of ±3σ \
bounds in general: the output of a PC surrogate is a polynomial of the Gaussian germ, not Gaussian.",
            r.mode,
            runs_in_words(r),
            format_significant(binomial_upper_tail(r.runs, 3, r.exact_probability_outside), 3),
            format_significant(r.exact_probability_outside, 3),
        ));
    }
    if let Some(r) = frozen {
        a = a.note(format!(
            "Drawn separately (second panel): runs of the model frozen at Ĩ = c + s·ξ from the same random initial state \
x(0, ξ) = Σ_k Re(v_k) φ_k(ξ): {}. They are not what the bounds describe: under a single expanded mode the PC solution is \
one oscillation at the mode's frequency whose σ nearly vanishes at every zero crossing of the mean, while each frozen \
run oscillates at its own frequency. The earlier version of this figure counted these runs against the PC bounds.",
            runs_in_words(r)
        ));
    }
    a.note(format!(
        "99.7 % is the Gaussian probability of lying within ±3σ, erf(3/√2) = {} % (compared to its printed digits). \
The bounds are mean ± 3σ (\"bound_width_sigma\"), with the variance corrected for the basis norms (E5.2).",
        format_significant(gaussian_inside_pct, 5)
    ))
}

/// Figs 5-5/5-6: what the Monte Carlo check of each mode's spread shows.
fn mode_contrast(ctx: &Context, mut a: Assessment) -> Assessment {
    let rows = ctx.rows(&MODE_CONTRAST);
    let each: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "{} mode {} ({}): σ-to-mean {}, pinch {} (surrogate Monte Carlo: pinch {}, peak variance {} standard errors from the PC variance; \
frozen model: σ-to-mean {}, pinch {})",
                r.figure,
                r.mode,
                r.channel,
                format_significant(r.pc_sigma_to_mean, 3),
                format_significant(r.pc_sigma_pinch, 3),
                format_significant(r.surrogate_sigma_pinch, 3),
                format_significant(r.surrogate_variance_z_at_peak, 2),
                format_significant(r.frozen_sigma_to_mean, 3),
                format_significant(r.frozen_sigma_pinch, 3),
            )
        })
        .collect();
    let largest_pinch = rows.iter().map(|r| r.pc_sigma_pinch).fold(0.0, f64::max);
    if !each.is_empty() {
        a = a.deviation(format!(
            "Checked against Monte Carlo (ch5_mode_contrast; curves without the mode's decay; pinch = min σ / max σ, 0 when \
σ vanishes every half-cycle): {}. The surrogate samples reproduce the PC σ, so the figures draw our expansion \
correctly (evidence: independent, sampling against the moment formula). Under one mode σ² = Σ_(k≥1) ⟨φ_k²⟩ Re(v_k \
e^(λt))², which pinches to zero exactly when the eigenvector's coefficients v_1…v_p are in phase (the mechanism of the \
dissertation's Table 6-5). To leading order an expanded eigenvector is the physical one at a germ node times a real \
eigenvector of the Galerkin germ operator, so its coefficients are in phase or opposite and σ/mean is the same for every \
state of a mode; only the variation of the physical eigenvector with Ĩ \
breaks this, and at σ_I = 1 % it is small. In our GenMAV expansion they are nearly in phase in these four modes (pinch ≤ {}), so Fig \
5-5's contrast for the unidentified example (Mode 7 pinching, Mode 11 not) is absent from ours, and Fig 5-6's (Mode 3 \
mean-dominated, Mode 6 variance-dominated) appears only as a ratio: our Mode 6 carries far more of its motion in σ than \
Mode 3, but Mode 3's σ still exceeds its mean. Both are properties of our modes, not errors of the figures. The \
frozen-model runs pinch much less over Fig 5-5's 40 s, where their frequencies spread; over Fig 5-6's 1.4 s they have not \
yet dephased.",
            each.join("; "),
            format_significant(largest_pinch, 2)
        ));
    }
    a
}
