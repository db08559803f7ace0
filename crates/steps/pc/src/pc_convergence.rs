//! Step `pc_convergence`: the order study of Section 6.5.1. Figures 6-11 and
//! 6-12 show the dissertation's quantity (average relative magnitude of the
//! modal components per polynomial order) with its normalization stated and
//! its orthonormal counterpart, which is flat by construction; the test of
//! convergence is the mean and σ of every state for orders 1…9 against a
//! high-order expansion and a Gauss-quadrature reference of the exact
//! parametric solution, and the coefficient energy per order.

use crate::expansion::{
    expansion_input, expansion_inputs, Convention, PcExpansion, EQ_6_41_INITIAL_STATE,
    VARIANCE_NOTE,
};
use crate::figures::{covering_range, positive, widened, Coordinate};
use crate::reference::{ExactReference, StandardRun};
use anyhow::Context;
use mavpc_engine::{FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId};
use mavpc_numerics::polychaos::convergence::{
    energy_per_order, modal_order_profile, ModalOrderProfile, MomentErrors,
};
use mavpc_numerics::polychaos::Normalization;
use mavpc_render::figures::{Figure, Legend, Marker, Panel, Series, SeriesKind};
use mavpc_render::tables::{Cell, Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `pc_convergence`.
    pub struct PcConvergenceParams {
        /// Order of the Fig 6-11 expansion (Section 6.5.1: "up to the 9th order").
        convergence_order: usize = 9, unit "1";
        /// Order of the Fig 6-12 expansion, the one used for the analysis.
        analysis_order: usize = 5, unit "1";
        /// Orders whose mean and σ are tested against the references.
        orders: Vec<usize> = (1..=9).collect(), unit "1";
        /// Order of the high-order PC reference (orthonormal basis).
        reference_order: usize = 20, unit "1";
        /// Gauss nodes of the quadrature reference (exact frozen solutions at the
        /// nodes; 40 Gauss–Hermite nodes reach ξ = ±8.1, inside the region where
        /// Eq 6-40 is stable).
        quadrature_nodes: usize = 40, unit "1";
        /// Time window of the moment comparison (beyond ~30 s the Gaussian tails
        /// reach intensities where the linear model is unstable and exact moments
        /// lose meaning).
        horizon_s: f64 = 20.0, unit "s";
        /// Output interval of the exact (matrix-exponential) simulation.
        dt_s: f64 = 0.05, unit "s";
        /// Initial state (u, w, q, θ), known exactly: Eq 6-41.
        initial_state: Vec<f64> = EQ_6_41_INITIAL_STATE.to_vec(), unit "m/s, m/s, rad/s, rad";
    }
}

/// The order-study step.
pub struct PcConvergence;

/// Fig 6-11: the modal order profile of the 9th-order expansion.
pub const FIG_6_11: FigureId = FigureId::new("fig_6_11");
/// Fig 6-12: the modal order profile of the 5th-order expansion.
pub const FIG_6_12: FigureId = FigureId::new("fig_6_12");
/// The Fig 6-11/6-12 quantity per order: a column pair per expansion order,
/// convention and normalization.
pub const MODAL_ORDER_PROFILE: TableId = TableId::new("ch6_pc_modal_order_profile");
/// Mean and σ errors per order; the [`ExpansionSize`] columns, then errors
/// against the quadrature and against the order-`reference_order` PC (named
/// after it).
pub const CONVERGENCE: TableId = TableId::new("ch6_pc_convergence");
/// The share of the variance in each polynomial order: a column per state.
pub const COEFFICIENT_ENERGY: TableId = TableId::new("ch6_pc_coefficient_energy");
/// Moment errors against the order and the variance share per order.
pub const CONVERGENCE_ERRORS: FigureId = FigureId::new("ch6_pc_convergence_errors");

/// The leading columns of [`CONVERGENCE`]: a tested order and the size of
/// its expanded system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExpansionSize {
    pub order: usize,
    pub expanded_states: usize,
}

impl Step for PcConvergence {
    type Params = PcConvergenceParams;
    const KIND: &'static str = "pc_convergence";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "PC order study (Sec 6.5.1): Figs 6-11/6-12 with stated normalization, moment errors and coefficient energy per order";

    fn inputs() -> Vec<InputSpec> {
        expansion_inputs()
    }

    fn outputs(_: &PcConvergenceParams) -> Vec<OutputSpec> {
        vec![
            FIG_6_11.output(
                "average relative magnitude of modal components per order, 9th-order expansion",
            ),
            FIG_6_12.output(
                "average relative magnitude of modal components per order, 5th-order expansion",
            ),
            MODAL_ORDER_PROFILE
                .output("the Fig 6-11/6-12 quantity for both conventions and normalizations"),
            CONVERGENCE.output(
                "mean and σ errors per order against the quadrature and high-order references",
            ),
            COEFFICIENT_ENERGY
                .output("share of the variance carried by each polynomial order, per state"),
            CONVERGENCE_ERRORS
                .output("moment errors against order and coefficient energy per order"),
        ]
    }

    fn run(p: &PcConvergenceParams, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs> {
        let expansion = expansion_input(inputs)?;
        anyhow::ensure!(
            !p.orders.is_empty() && p.orders.iter().all(|&o| o >= 1),
            "orders {:?}: expected a non-empty list of orders ≥ 1",
            p.orders
        );
        let note = expansion.provenance();
        let mut out = Outputs::new();

        let profiles = modal_profiles(&expansion, &[p.analysis_order, p.convergence_order])?;
        for (id, order, published_y) in [
            (FIG_6_11, p.convergence_order, 0.35),
            (FIG_6_12, p.analysis_order, 0.4),
        ] {
            out.figure(id, profile_figure(&profiles, order, published_y, &note));
        }
        out.table(MODAL_ORDER_PROFILE, profile_table(&profiles, &note));

        let study = moment_study(&expansion, p, ctx)?;
        out.table(CONVERGENCE, convergence_table(&study, p, &note));
        out.table(COEFFICIENT_ENERGY, energy_table(&study, &note));
        out.figure(CONVERGENCE_ERRORS, convergence_figure(&study, p, &note));
        Ok(out)
    }
}

/// One modal order profile: its order, convention and normalization.
struct Profile {
    order: usize,
    convention: Convention,
    normalization: Normalization,
    profile: ModalOrderProfile,
}

/// The Fig 6-11/6-12 quantity for every order, convention and normalization.
fn modal_profiles(expansion: &PcExpansion, orders: &[usize]) -> anyhow::Result<Vec<Profile>> {
    let mut out = Vec::new();
    for &order in orders {
        for conv in expansion.conventions() {
            for normalization in [Normalization::Monic, Normalization::Orthonormal] {
                let e = expansion.settings.expansion(
                    &expansion.model.model,
                    conv.convention,
                    expansion.settings.intensity_std_pct,
                    order,
                    normalization,
                )?;
                out.push(Profile {
                    order,
                    convention: conv.convention,
                    normalization,
                    profile: modal_order_profile(&e.system)
                        .with_context(|| format!("modal order profile, order {order}"))?,
                });
            }
        }
    }
    Ok(out)
}

const PROFILE_DEFINITION: &str = "Average relative magnitude: the mean of |v[i(p+1) + k]| over \
    the 4 physical states i and every oscillatory mode (conjugates included) of the expanded \
    system, eigenvectors v scaled to unit 2-norm (Matlab's `eig` normalization), per polynomial \
    order k — the quantity Section 6.5.1 describes.";

const PROFILE_CAVEAT: &str = "It measures the basis scaling, not convergence: with monic He_k \
    the coefficients carry 1/k!-like factors and decay; with an orthonormal basis each order \
    carries exactly 1/(p+1) of every mode's energy (flat by construction). Convergence is tested \
    in ch6_pc_convergence.";

/// Fig 6-11 / 6-12: the profile of the standard expansion of `order`, monic
/// and orthonormal, over the dissertation's y axis 0…`published_y`.
fn profile_figure(profiles: &[Profile], order: usize, published_y: f64, note: &str) -> Figure {
    let k: Vec<f64> = (0..=order).map(|k| k as f64).collect();
    let mut series = Vec::new();
    for (normalization, label, color, marker) in [
        (
            Normalization::Monic,
            "monic He_k (the dissertation's basis)",
            0,
            Marker::Circle,
        ),
        (
            Normalization::Orthonormal,
            "orthonormal: 1/(p+1) of the energy per order",
            1,
            Marker::Square,
        ),
    ] {
        if let Some(pr) = profiles.iter().find(|pr| {
            pr.order == order
                && pr.convention == Convention::Standard
                && pr.normalization == normalization
        }) {
            series.push(Series::line(label, &k, &pr.profile.mean_magnitude).color(color));
            series.push(Series::markers("", &k, &pr.profile.mean_magnitude, marker).color(color));
        }
    }
    let y = covering_range([0.0, published_y], &series, Coordinate::Y);
    let mut panel = Panel::new(
        "mean |component| of unit-2-norm eigenvectors",
        "Polynomial order k (–)",
        "Average relative magnitude (–)",
    )
    .x_range(-0.25, order as f64 + 0.25)
    .y_range(y[0], y[1])
    .legend(Legend::UpperRight);
    for s in series {
        panel.push(s);
    }
    widened(
        Figure::single(
            format!(
                "Average relative magnitude of modal components when using {} order PC \
                 approximation (standard convention; the definition and its caveat are in \
                 the report)",
                ordinal(order)
            ),
            panel,
        )
        .with_footnote(note),
    )
}

/// `n` as the captions spell it.
fn ordinal(n: usize) -> String {
    match n {
        1 => "first".into(),
        2 => "second".into(),
        3 => "third".into(),
        5 => "fifth".into(),
        9 => "ninth".into(),
        _ => format!("{n}th"),
    }
}

/// The normalization in column names.
fn normalization_name(n: Normalization) -> &'static str {
    match n {
        Normalization::Monic => "monic",
        Normalization::Orthonormal => "orthonormal",
    }
}

/// `ch6_pc_modal_order_profile`: every computed profile per order.
fn profile_table(profiles: &[Profile], note: &str) -> Table {
    let max_order = profiles.iter().map(|p| p.order).max().unwrap_or(0);
    let mut columns = vec!["polynomial_order".to_owned()];
    for pr in profiles {
        let stem = format!(
            "p{}_{}_{}",
            pr.order,
            pr.convention.id(),
            normalization_name(pr.normalization)
        );
        columns.push(format!("{stem}_mean_magnitude"));
        columns.push(format!("{stem}_mean_energy"));
    }
    let column_refs: Vec<&str> = columns.iter().map(String::as_str).collect();
    // A column pair per computed profile: the columns depend on the parameters.
    let mut t = Table::new(
        "Average relative magnitude (and energy share) of modal components per polynomial order",
        &column_refs,
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("polynomial_order", Precision::Plain);
    for k in 0..=max_order {
        let mut row: Vec<Cell> = vec![k.into()];
        for pr in profiles {
            row.push(pr.profile.mean_magnitude.get(k).copied().into());
            row.push(pr.profile.mean_energy.get(k).copied().into());
        }
        t.push(row);
    }
    t.note(PROFILE_DEFINITION)
        .note("Energy share: mean over the modes of Σ_i |v[i(p+1) + k]|², summing to 1 over k.")
        .note(PROFILE_CAVEAT)
        .note(note)
}

/// One tested order: the size of its expanded system and its errors (worst
/// over states) against the quadrature reference and the high-order PC.
struct OrderErrors {
    order: usize,
    expanded_states: usize,
    against_quadrature: MomentErrors,
    against_high_order: MomentErrors,
}

/// The moment errors of every order against both references, and the
/// energy per order of the highest tested order.
struct MomentStudy {
    state_names: Vec<String>,
    reference_order: usize,
    rows: Vec<OrderErrors>,
    /// High-order PC against the quadrature reference.
    reference_check: MomentErrors,
    /// Highest tested order and, per state, the share of the time-integrated
    /// variance in each order k ≥ 1.
    energy_order: usize,
    energy_share: Vec<Vec<f64>>,
}

/// The mean and σ of every tested order against the quadrature and the
/// high-order PC, and the energy per order.
fn moment_study(
    expansion: &PcExpansion,
    p: &PcConvergenceParams,
    ctx: &StepContext,
) -> anyhow::Result<MomentStudy> {
    ctx.set_work(p.orders.len() as u64 + 2, "expansions");
    let reference = ExactReference::new(
        expansion,
        &p.initial_state,
        p.dt_s,
        p.horizon_s,
        p.quadrature_nodes,
    )?;
    ctx.advance(1);
    let high = reference.run(expansion, p.reference_order, Normalization::Orthonormal)?;
    ctx.advance(1);
    let reference_check = reference.errors(&high.series, None)?;
    let mut rows = Vec::new();
    let mut energy_order = 0;
    let mut energy_share = Vec::new();
    for &order in &p.orders {
        let run = reference.run(expansion, order, expansion.settings.normalization)?;
        rows.push(OrderErrors {
            order,
            expanded_states: run.system.state_space.n_states(),
            against_quadrature: reference.errors(&run.series, None)?,
            against_high_order: reference.errors(&run.series, Some(&high.series))?,
        });
        if order >= energy_order {
            energy_order = order;
            energy_share = variance_shares(&run)?;
        }
        ctx.advance(1);
    }
    Ok(MomentStudy {
        state_names: expansion
            .model
            .model
            .states
            .iter()
            .map(|s| s.name.clone())
            .collect(),
        reference_order: p.reference_order,
        rows,
        reference_check,
        energy_order,
        energy_share,
    })
}

/// Per physical state, the share of the time-integrated variance carried by
/// each order k ≥ 1.
fn variance_shares(run: &StandardRun) -> anyhow::Result<Vec<Vec<f64>>> {
    let terms = run.system.n_terms();
    (0..run.system.n_physical_states())
        .map(|i| {
            let mut total = vec![0.0; terms];
            for k in 0..run.trajectory.times_s.len() {
                let energy =
                    energy_per_order(&run.system.basis, run.trajectory.state_coefficients(k, i))?;
                for (t, e) in total.iter_mut().zip(energy) {
                    *t += e;
                }
            }
            let variance: f64 = total[1..].iter().sum();
            Ok(total[1..].iter().map(|e| e / variance).collect())
        })
        .collect()
}

/// `ch6_pc_convergence`: the worst errors of every tested order.
fn convergence_table(study: &MomentStudy, p: &PcConvergenceParams, note: &str) -> Table {
    let r = study.reference_order;
    let vs_high_mean = format!("max_mean_error_over_peak_std_vs_pc{r}");
    let vs_high_std = format!("max_std_error_over_peak_std_vs_pc{r}");
    // The last two columns are named after the reference order, a parameter.
    let mut t = Table::new(
        format!(
            "Convergence of the mean and σ of the states with the expansion order (standard \
             convention, Eq 6-41 initial state, 0–{} s)",
            p.horizon_s
        ),
        &[
            "order",
            "expanded_states",
            "max_mean_error_over_peak_std",
            "max_std_error_over_peak_std",
            "max_relative_std_error",
            &vs_high_mean,
            &vs_high_std,
        ],
    )
    .with_all_precision(Precision::Significant(3))
    .with_precision("order", Precision::Plain)
    .with_precision("expanded_states", Precision::Plain);
    for r in &study.rows {
        let (q, h) = (&r.against_quadrature, &r.against_high_order);
        t.push(vec![
            r.order.into(),
            r.expanded_states.into(),
            q.max_mean_error_over_peak_std.into(),
            q.max_std_error_over_peak_std.into(),
            q.max_relative_std_error.into(),
            h.max_mean_error_over_peak_std.into(),
            h.max_std_error_over_peak_std.into(),
        ]);
    }
    let c = &study.reference_check;
    t.note(format!(
        "Errors are the worst over the states u, w, q, θ and over 0–{} s (every {} s) of |Δμ| and \
         |Δσ| divided by the state's peak σ in the window; max_relative_std_error divides by σ(t) \
         itself. Reference: a {}-node Gauss quadrature in ξ of the exact frozen solutions \
         (non-intrusive), and the order-{r} orthonormal expansion, which itself differs from \
         the quadrature by at most {:.2e} (mean) and {:.2e} (σ) of the peak σ.",
        p.horizon_s,
        p.dt_s,
        p.quadrature_nodes,
        c.max_mean_error_over_peak_std,
        c.max_std_error_over_peak_std
    ))
    .note(VARIANCE_NOTE)
    .note("Monte Carlo comparisons per order: ch6_pc_monte_carlo_by_order.")
    .note(note)
}

/// `ch6_pc_coefficient_energy`: the variance share per order and state.
fn energy_table(study: &MomentStudy, note: &str) -> Table {
    let mut columns = vec!["polynomial_order".to_owned()];
    columns.extend(
        study
            .state_names
            .iter()
            .map(|s| format!("{s}_variance_share")),
    );
    let column_refs: Vec<&str> = columns.iter().map(String::as_str).collect();
    // A column per state of the model: the columns depend on the data.
    let mut t = Table::new(
        format!(
            "Share of the time-integrated variance carried by each polynomial order (order-{} \
             expansion, standard convention)",
            study.energy_order
        ),
        &column_refs,
    )
    .with_all_precision(Precision::Significant(3))
    .with_precision("polynomial_order", Precision::Plain);
    for k in 1..=study.energy_order {
        let mut row: Vec<Cell> = vec![k.into()];
        row.extend(study.energy_share.iter().map(|s| Cell::from(s[k - 1])));
        t.push(row);
    }
    t.note(
        "E_k(t) = c_k(t)²⟨φ_k²⟩ summed over the output times and divided by the summed variance \
         Σ_{k≥1} E_k(t): independent of the basis normalization. A converged expansion has \
         shares decaying in k.",
    )
    .note(note)
}

/// The moment errors against order and the variance share per order.
fn convergence_figure(study: &MomentStudy, p: &PcConvergenceParams, note: &str) -> Figure {
    Figure::grid(
        format!(
            "Convergence with the PC order (standard, Eq 6-41 start, 0–{} s): mean and σ errors \
             against a {}-node quadrature and the order-{} PC, and the variance share per order",
            p.horizon_s, p.quadrature_nodes, study.reference_order
        ),
        2,
        vec![error_panel(study, p), energy_panel(study)],
    )
    .with_footnote(note)
}

/// The worst mean and σ errors of each order against the quadrature and the
/// high-order PC.
fn error_panel(study: &MomentStudy, p: &PcConvergenceParams) -> Panel {
    let orders: Vec<f64> = study.rows.iter().map(|r| r.order as f64).collect();
    let pick =
        |f: &dyn Fn(&OrderErrors) -> f64| positive(&study.rows.iter().map(f).collect::<Vec<_>>());
    Panel::new(
        format!("Moment errors over 0–{} s", p.horizon_s),
        "Polynomial order p (–)",
        "max error / peak σ (–)",
    )
    .y_log()
    .legend(Legend::LowerLeft)
    .with(
        Series::line(
            "mean, vs quadrature",
            &orders,
            &pick(&|r| r.against_quadrature.max_mean_error_over_peak_std),
        )
        .color(0),
    )
    .with(
        Series::line(
            "σ, vs quadrature",
            &orders,
            &pick(&|r| r.against_quadrature.max_std_error_over_peak_std),
        )
        .color(1),
    )
    .with(
        Series::line(
            format!("σ, vs order-{} PC", study.reference_order),
            &orders,
            &pick(&|r| r.against_high_order.max_std_error_over_peak_std),
        )
        .color(2)
        .dashed(),
    )
}

/// The share of each state's time-integrated variance in each order k ≥ 1.
fn energy_panel(study: &MomentStudy) -> Panel {
    let k: Vec<f64> = (1..=study.energy_order).map(|k| k as f64).collect();
    let mut energy = Panel::new(
        format!("Variance share per order (p = {})", study.energy_order),
        "Polynomial order k (–)",
        "share of time-integrated variance (–)",
    )
    .y_log()
    .legend(Legend::LowerLeft);
    for (i, (name, share)) in study
        .state_names
        .iter()
        .zip(&study.energy_share)
        .enumerate()
    {
        energy.push(Series::line(name.as_str(), &k, &positive(share)).color(i));
        energy.push(
            Series::new(
                "",
                SeriesKind::Markers {
                    points: k
                        .iter()
                        .zip(positive(share))
                        .map(|(&a, b)| [a, b])
                        .collect(),
                    marker: Marker::Circle,
                },
            )
            .color(i),
        );
    }
    energy
}
