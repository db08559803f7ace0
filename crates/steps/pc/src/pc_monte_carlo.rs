//! Step `pc_monte_carlo`: the accuracy check the dissertation never makes.
//! The intensity is sampled, the parametric model simulated exactly per
//! sample, and the mean and σ of every state compared with the PC result of
//! each order over 0–20 s, with confidence intervals; a Gauss-quadrature
//! reference of the exact solution separates PC truncation error from
//! sampling error. Also the `mavpc bench` cases of Section 6.5.
//!
//! Only 0–20 s is compared: for a Gaussian intensity the linear model is
//! unstable above Ĩ = 9.6 %, and past about 30 s the exact moments are
//! dominated by those far tails (E\[θ²\] grows without bound), so no finite
//! method — PC, Monte Carlo or quadrature — converges to them there.

use crate::expansion::{
    expansion_input, expansion_inputs, PcExpansion, EQ_6_41_INITIAL_STATE, EXPANSION_INPUT,
    VARIANCE_NOTE,
};
use crate::figures::positive;
use crate::pc_expand::{PcExpand, EXPANSION, MODEL_INPUT};
use crate::reference::{peak_std, ExactReference};
use anyhow::Context;
use mavpc_engine::bench::{median_seconds, BenchCase, Measurement};
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, StepRun, TableId,
};
use mavpc_numerics::polychaos::convergence::MomentErrors;
use mavpc_numerics::polychaos::monte_carlo::{monte_carlo, MonteCarloResult, MonteCarloSettings};
use mavpc_numerics::polychaos::statistics::state_moments;
use mavpc_numerics::polychaos::{InputHistory, MomentSeries, StateMoments};
use mavpc_render::figures::{Figure, Legend, Panel, Series};
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal};
use std::path::Path;

mavpc_engine::step_params! {
    /// Parameters of `pc_monte_carlo`.
    pub struct PcMonteCarloParams {
        /// Monte Carlo samples of the intensity.
        n_samples: usize = 20_000, unit "1";
        /// Seed (one ChaCha8 stream per sample).
        seed: u64 = 20_120_501, unit "";
        /// Two-sided confidence level of the Monte Carlo intervals.
        confidence_level: f64 = 0.95, unit "1";
        /// Compared window (see the module documentation for why not longer).
        horizon_s: f64 = 20.0, unit "s";
        /// Output interval of the exact simulations.
        dt_s: f64 = 0.05, unit "s";
        /// Expansion orders compared.
        orders: Vec<usize> = (1..=9).collect(), unit "1";
        /// Order of the per-state table ch6_pc_monte_carlo.
        table_order: usize = 5, unit "1";
        /// Times of the per-state table.
        report_times_s: Vec<f64> = vec![0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 15.0, 20.0], unit "s";
        /// Orders drawn in the error figure.
        figure_orders: Vec<usize> = vec![1, 3, 5, 7, 9], unit "1";
        /// Gauss nodes of the exact reference.
        quadrature_nodes: usize = 40, unit "1";
        /// Initial state (u, w, q, θ), known exactly: Eq 6-41.
        initial_state: Vec<f64> = EQ_6_41_INITIAL_STATE.to_vec(), unit "m/s, m/s, rad/s, rad";
    }
}

/// The Monte Carlo check step.
pub struct PcMonteCarlo;

/// PC against Monte Carlo: mean and σ of every state at selected times.
pub const PC_MONTE_CARLO: TableId<StateComparisonRow> = TableId::new("ch6_pc_monte_carlo");
/// PC of each order against Monte Carlo and the exact reference.
pub const PC_MONTE_CARLO_BY_ORDER: TableId<OrderComparisonRow> =
    TableId::new("ch6_pc_monte_carlo_by_order");
/// The errors of the mean and σ against time, several orders and Monte Carlo.
pub const PC_MONTE_CARLO_ERROR: FigureId = FigureId::new("ch6_pc_monte_carlo_error");

/// The PC and Monte Carlo mean and σ of one state at one time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StateComparisonRow {
    /// The state's name and unit, `u (m/s)`.
    pub state: String,
    pub time_s: f64,
    pub pc_mean: f64,
    pub monte_carlo_mean: f64,
    pub monte_carlo_mean_half_width: f64,
    pub pc_std: f64,
    pub monte_carlo_std: f64,
    pub monte_carlo_std_half_width: f64,
    /// 1 when the PC mean lies in the Monte Carlo interval, 0 otherwise.
    pub pc_mean_inside_interval: usize,
    /// 1 when the PC σ lies in the Monte Carlo interval, 0 otherwise.
    pub pc_std_inside_interval: usize,
}

/// One order of the PC expansion against Monte Carlo and the exact reference.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderComparisonRow {
    pub order: usize,
    pub max_mean_deviation_in_half_widths: f64,
    pub max_std_deviation_in_half_widths: f64,
    pub fraction_inside_intervals: f64,
    pub max_mean_error_over_peak_std: f64,
    pub max_std_error_over_peak_std: f64,
    pub monte_carlo_samples_for_equal_accuracy: f64,
}

impl Step for PcMonteCarlo {
    type Params = PcMonteCarloParams;
    const KIND: &'static str = "pc_monte_carlo";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "PC against Monte Carlo (beyond the dissertation): mean and σ of every state per order, 0–20 s, with confidence intervals";

    fn inputs() -> Vec<InputSpec> {
        expansion_inputs()
    }

    fn outputs(_: &PcMonteCarloParams) -> Vec<OutputSpec> {
        vec![
            PC_MONTE_CARLO.output(
                "PC and Monte Carlo mean and σ of every state at selected times, with intervals",
            ),
            PC_MONTE_CARLO_BY_ORDER.output(
                "per order: deviation from Monte Carlo in interval half-widths, error against the exact reference, samples for equal accuracy",
            ),
            PC_MONTE_CARLO_ERROR.output(
                "error of the mean and σ against time for several orders, and the Monte Carlo error",
            ),
        ]
    }

    fn run(p: &PcMonteCarloParams, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs> {
        let expansion = expansion_input(inputs)?;
        anyhow::ensure!(
            p.orders.contains(&p.table_order),
            "table_order {} must be one of the compared orders {:?}",
            p.table_order,
            p.orders
        );
        let note = expansion.provenance();
        let study = Study::new(&expansion, &reference(&expansion, p)?, p, ctx)?;
        let mut out = Outputs::new();
        out.table(PC_MONTE_CARLO, state_table(&study, p, &note)?);
        out.table(PC_MONTE_CARLO_BY_ORDER, order_table(&study, p, &note));
        out.figure(PC_MONTE_CARLO_ERROR, error_figure(&study, p, &note));
        Ok(out)
    }
}

/// The exact reference of the comparison, from the step's parameters.
fn reference(expansion: &PcExpansion, p: &PcMonteCarloParams) -> anyhow::Result<ExactReference> {
    ExactReference::new(
        expansion,
        &p.initial_state,
        p.dt_s,
        p.horizon_s,
        p.quadrature_nodes,
    )
}

/// `settings.n_samples` frozen solutions of the standard expansion's
/// intensity distribution from the initial state of `setup`, on its grid.
fn run_monte_carlo(
    expansion: &PcExpansion,
    setup: &ExactReference,
    settings: &MonteCarloSettings,
) -> anyhow::Result<MonteCarloResult> {
    Ok(monte_carlo(
        &expansion.model.model,
        expansion.settings.family,
        &expansion.standard.system.parameter,
        |_| setup.x0.clone(),
        &setup.grid,
        &InputHistory::Zero,
        settings,
    )?)
}

/// The mean and σ of every state of a Monte Carlo result.
fn monte_carlo_moments(mc: &MonteCarloResult) -> Vec<MomentSeries> {
    mc.series.iter().map(|s| s.moments.clone()).collect()
}

/// Mean, σ and full moments (for the kurtosis) of every physical state for
/// one order of the standard expansion.
fn pc_moments(
    reference: &ExactReference,
    expansion: &PcExpansion,
    order: usize,
) -> anyhow::Result<(Vec<MomentSeries>, Vec<Vec<StateMoments>>)> {
    let run = reference.run(expansion, order, expansion.settings.normalization)?;
    let moments = (0..run.system.n_physical_states())
        .map(|i| state_moments(&run.system.basis, &run.trajectory, i))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((run.series, moments))
}

/// Monte Carlo samples whose confidence half-widths at `level` equal a
/// relative accuracy ε of the peak σ of every state at every time:
/// n = max over states and times of max((z σ/(ε σ_peak))²,
/// z²(κ − 1)/4·(σ/(ε σ_peak))²), the half-widths of `monte_carlo`'s
/// intervals solved for n (κ the state's kurtosis, from the PC moments).
fn samples_for_accuracy(
    reference: &ExactReference,
    moments: &[Vec<StateMoments>],
    epsilon: f64,
    level: f64,
) -> f64 {
    let z = Normal::standard().inverse_cdf(0.5 + 0.5 * level);
    let mut n: f64 = 0.0;
    for (state, exact) in moments.iter().zip(&reference.series) {
        let peak = peak_std(exact);
        for m in state {
            let r = m.std_dev / (epsilon * peak);
            let kurtosis = m.kurtosis.unwrap_or(3.0);
            n = n
                .max((z * r).powi(2))
                .max(z * z * (kurtosis - 1.0) / 4.0 * r * r);
        }
    }
    n.ceil()
}

/// The peak-relative accuracy of an order: its worse of mean and σ.
fn accuracy(e: &MomentErrors) -> f64 {
    e.max_mean_error_over_peak_std
        .max(e.max_std_error_over_peak_std)
}

/// One compared order.
struct OrderResult {
    order: usize,
    series: Vec<MomentSeries>,
    against_quadrature: MomentErrors,
    /// max |Δμ| / mean half-width and max |Δσ| / σ half-width over states
    /// and times after t = 0, and the share of (state, time) pairs with both
    /// inside their intervals.
    mean_deviation_in_half_widths: f64,
    std_deviation_in_half_widths: f64,
    fraction_inside: f64,
    samples_for_equal_accuracy: f64,
}

struct Study {
    state_names: Vec<String>,
    times_s: Vec<f64>,
    monte_carlo: MonteCarloResult,
    monte_carlo_against_quadrature: MomentErrors,
    quadrature_fraction_inside: f64,
    quadrature: Vec<MomentSeries>,
    orders: Vec<OrderResult>,
}

/// Deviation of `candidate` from the Monte Carlo result in units of its
/// interval half-widths (t > 0: at t = 0 the initial state is exact).
fn deviation(mc: &MonteCarloResult, candidate: &[MomentSeries]) -> (f64, f64, f64) {
    let (mut mean_dev, mut std_dev_dev) = (0.0f64, 0.0f64);
    let (mut inside, mut total) = (0usize, 0usize);
    for (s, c) in mc.series.iter().zip(candidate) {
        for k in 1..c.times_s.len() {
            let dm = (c.mean[k] - s.moments.mean[k]).abs() / s.mean_half_width[k];
            let ds = (c.std_dev[k] - s.moments.std_dev[k]).abs() / s.std_dev_half_width[k];
            mean_dev = mean_dev.max(dm);
            std_dev_dev = std_dev_dev.max(ds);
            total += 1;
            inside += usize::from(dm <= 1.0 && ds <= 1.0);
        }
    }
    (mean_dev, std_dev_dev, inside as f64 / total.max(1) as f64)
}

impl Study {
    fn new(
        expansion: &PcExpansion,
        setup: &ExactReference,
        p: &PcMonteCarloParams,
        ctx: &StepContext,
    ) -> anyhow::Result<Self> {
        ctx.set_work(p.orders.len() as u64 + 1, "runs");
        let settings = MonteCarloSettings {
            n_samples: p.n_samples,
            seed: p.seed,
            confidence_level: p.confidence_level,
        };
        let mc = run_monte_carlo(expansion, setup, &settings).context("Monte Carlo reference")?;
        ctx.advance(1);
        let monte_carlo_against_quadrature = setup.errors(&monte_carlo_moments(&mc), None)?;
        let (_, _, quadrature_fraction_inside) = deviation(&mc, &setup.series);
        let mut orders = Vec::new();
        for &order in &p.orders {
            let (series, moments) = pc_moments(setup, expansion, order)?;
            let against_quadrature = setup.errors(&series, None)?;
            let (mean_dev, std_dev_dev, fraction_inside) = deviation(&mc, &series);
            orders.push(OrderResult {
                order,
                samples_for_equal_accuracy: samples_for_accuracy(
                    setup,
                    &moments,
                    accuracy(&against_quadrature),
                    p.confidence_level,
                ),
                series,
                against_quadrature,
                mean_deviation_in_half_widths: mean_dev,
                std_deviation_in_half_widths: std_dev_dev,
                fraction_inside,
            });
            ctx.advance(1);
        }
        Ok(Self {
            state_names: expansion
                .model
                .model
                .states
                .iter()
                .map(|s| format!("{} ({})", s.name, s.unit))
                .collect(),
            times_s: setup.grid.times_s(),
            monte_carlo: mc,
            monte_carlo_against_quadrature,
            quadrature_fraction_inside,
            quadrature: setup.series.clone(),
            orders,
        })
    }
}

/// How the Monte Carlo reference was drawn, for the notes.
fn settings_note(p: &PcMonteCarloParams) -> String {
    format!(
        "Monte Carlo: {} samples of ξ (seed {}, one ChaCha8 stream per sample), Ĩ = c + s·ξ of \
         the standard convention, each sample's frozen model propagated exactly from the Eq 6-41 \
         state; {} % intervals: mean ± z·σ̂/√n, σ ± z·σ̂·√((κ̂ − 1)/(4n)). Window 0–{} s every {} \
         s (longer windows are meaningless for a Gaussian intensity: the model is unstable above \
         Ĩ = 9.6 % and the exact moments are dominated by those tails).",
        p.n_samples,
        p.seed,
        100.0 * p.confidence_level,
        p.horizon_s,
        p.dt_s
    )
}

/// `ch6_pc_monte_carlo`: PC of the table order against Monte Carlo per
/// state and listed time.
fn state_table(study: &Study, p: &PcMonteCarloParams, note: &str) -> anyhow::Result<Table> {
    let order = study
        .orders
        .iter()
        .find(|o| o.order == p.table_order)
        .context("table order not computed")?;
    let grid_dt = study.times_s.get(1).copied().unwrap_or(p.dt_s);
    let mut rows = Vec::new();
    for (i, name) in study.state_names.iter().enumerate() {
        let mc = &study.monte_carlo.series[i];
        let pc = &order.series[i];
        for &time in &p.report_times_s {
            let k = (time / grid_dt).round() as usize;
            anyhow::ensure!(
                k < study.times_s.len()
                    && (study.times_s[k] - time).abs() < 1e-9 * grid_dt.max(1.0),
                "report_times_s: {time} s is not an output time of the 0–{} s window",
                p.horizon_s
            );
            let inside = |d: f64, h: f64| usize::from(d.abs() <= h);
            rows.push(StateComparisonRow {
                state: name.clone(),
                time_s: time,
                pc_mean: pc.mean[k],
                monte_carlo_mean: mc.moments.mean[k],
                monte_carlo_mean_half_width: mc.mean_half_width[k],
                pc_std: pc.std_dev[k],
                monte_carlo_std: mc.moments.std_dev[k],
                monte_carlo_std_half_width: mc.std_dev_half_width[k],
                pc_mean_inside_interval: inside(
                    pc.mean[k] - mc.moments.mean[k],
                    mc.mean_half_width[k],
                ),
                pc_std_inside_interval: inside(
                    pc.std_dev[k] - mc.moments.std_dev[k],
                    mc.std_dev_half_width[k],
                ),
            });
        }
    }
    Ok(PC_MONTE_CARLO
        .table(
            format!(
                "PC (order {}) against Monte Carlo: mean and σ of every state",
                p.table_order
            ),
            &rows,
        )
        .with_all_precision(Precision::Significant(4))
        .with_precision("state", Precision::Plain)
        .with_precision("time_s", Precision::Plain)
        .with_precision("pc_mean_inside_interval", Precision::Plain)
        .with_precision("pc_std_inside_interval", Precision::Plain)
        .note("States in the model's units (m/s, rad/s, rad); inside: 1 when the PC value lies in the Monte Carlo interval.")
        .note(settings_note(p))
        .note(VARIANCE_NOTE)
        .note(note))
}

/// `ch6_pc_monte_carlo_by_order`: every compared order.
fn order_table(study: &Study, p: &PcMonteCarloParams, note: &str) -> Table {
    let rows: Vec<OrderComparisonRow> = study
        .orders
        .iter()
        .map(|o| OrderComparisonRow {
            order: o.order,
            max_mean_deviation_in_half_widths: o.mean_deviation_in_half_widths,
            max_std_deviation_in_half_widths: o.std_deviation_in_half_widths,
            fraction_inside_intervals: o.fraction_inside,
            max_mean_error_over_peak_std: o.against_quadrature.max_mean_error_over_peak_std,
            max_std_error_over_peak_std: o.against_quadrature.max_std_error_over_peak_std,
            monte_carlo_samples_for_equal_accuracy: o.samples_for_equal_accuracy,
        })
        .collect();
    let mc = &study.monte_carlo_against_quadrature;
    PC_MONTE_CARLO_BY_ORDER
        .table(
            format!(
                "PC of each order against Monte Carlo and against the exact reference, 0–{} s",
                p.horizon_s
            ),
            &rows,
        )
        .with_all_precision(Precision::Significant(3))
        .with_precision("order", Precision::Plain)
        .with_precision(
            "monte_carlo_samples_for_equal_accuracy",
            Precision::Significant(3),
        )
        .note(format!(
            "Deviations: worst over states and output times t > 0 of |PC − MC| in units of the \
             Monte Carlo half-width; fraction: share of (state, time) pairs with mean and σ both \
             inside. Errors: worst |Δμ| and |Δσ| against a {}-node Gauss quadrature of the exact \
             frozen solutions, relative to each state's peak σ. Samples for equal accuracy: the \
             Monte Carlo size whose {} % half-widths equal that error at every time.",
            p.quadrature_nodes,
            100.0 * p.confidence_level
        ))
        .note(format!(
            "The Monte Carlo result itself differs from the quadrature reference by at most {:.3e} \
             (mean) and {:.3e} (σ) of the peak σ; the reference lies inside the Monte Carlo \
             intervals at {:.1} % of the (state, time) pairs.",
            mc.max_mean_error_over_peak_std,
            mc.max_std_error_over_peak_std,
            100.0 * study.quadrature_fraction_inside
        ))
        .note(settings_note(p))
        .note(VARIANCE_NOTE)
        .note(note)
}

/// At each output time, the worst over the states of `deviation(reference,
/// other, time)` relative to the state's peak σ in `reference` (NaN where it
/// is 0: a gap on the log axis).
fn worst_relative_to_peak<T>(
    reference: &[MomentSeries],
    other: &[T],
    deviation: impl Fn(&MomentSeries, &T, usize) -> f64,
) -> Vec<f64> {
    let n = reference[0].times_s.len();
    let worst: Vec<f64> = (0..n)
        .map(|k| {
            reference
                .iter()
                .zip(other)
                .map(|(r, o)| deviation(r, o, k) / peak_std(r))
                .fold(0.0, f64::max)
        })
        .collect();
    positive(&worst)
}

/// Worst over the states, at each time, of |x − reference|/peak σ for the
/// mean (`std == false`) or σ.
fn error_in_time(reference: &[MomentSeries], candidate: &[MomentSeries], std: bool) -> Vec<f64> {
    worst_relative_to_peak(reference, candidate, |r, c, k| {
        let d = if std {
            c.std_dev[k] - r.std_dev[k]
        } else {
            c.mean[k] - r.mean[k]
        };
        d.abs()
    })
}

/// The errors of the mean and σ against time (`ch6_pc_monte_carlo_error`).
fn error_figure(study: &Study, p: &PcMonteCarloParams, note: &str) -> Figure {
    let mc_series = monte_carlo_moments(&study.monte_carlo);
    let panels = [(false, "mean"), (true, "σ")]
        .into_iter()
        .map(|(std, what)| error_panel(study, &mc_series, p, std, what))
        .collect();
    Figure::grid(
        format!(
            "Error of PC (orders {:?}) and of Monte Carlo ({} samples) against a {}-node \
             quadrature of the exact solution (Eq 6-41 start, standard, worst state, relative to \
             peak σ)",
            p.figure_orders, p.n_samples, p.quadrature_nodes
        ),
        2,
        panels,
    )
    .with_footnote(note)
}

/// The error of the mean (`std == false`) or σ against time: the drawn PC
/// orders, Monte Carlo, and the Monte Carlo half-width.
fn error_panel(
    study: &Study,
    mc_series: &[MomentSeries],
    p: &PcMonteCarloParams,
    std: bool,
    what: &str,
) -> Panel {
    let mut panel = Panel::new(
        format!("Error of the {what}"),
        "Time (s)",
        format!("|Δ{what}| / peak σ (worst state)"),
    )
    .x_range(0.0, p.horizon_s)
    .y_log()
    .legend(Legend::LowerRight);
    for (k, o) in study
        .orders
        .iter()
        .filter(|o| p.figure_orders.contains(&o.order))
        .enumerate()
    {
        panel.push(
            Series::line(
                format!("PC order {}", o.order),
                &study.times_s,
                &error_in_time(&study.quadrature, &o.series, std),
            )
            .color(k),
        );
    }
    panel.push(
        Series::line(
            format!("Monte Carlo, n = {}", p.n_samples),
            &study.times_s,
            &error_in_time(&study.quadrature, mc_series, std),
        )
        .color(6)
        .dotted(),
    );
    let half_width =
        worst_relative_to_peak(&study.quadrature, &study.monte_carlo.series, |_, s, k| {
            if std {
                s.std_dev_half_width[k]
            } else {
                s.mean_half_width[k]
            }
        });
    panel.push(
        Series::line(
            format!("Monte Carlo {} % half-width", 100.0 * p.confidence_level),
            &study.times_s,
            &half_width,
        )
        .color(6)
        .dashed(),
    );
    panel
}

// ------------------------------------------------------------- benchmarks

/// Relative accuracy (of the peak σ, mean and σ, over 0–20 s) at which PC
/// and Monte Carlo are compared in `mavpc bench`.
const BENCH_ACCURACY: f64 = 0.01;

/// The `expansion` artifact of the last pipeline run.
fn load_expansion(root: &Path) -> anyhow::Result<PcExpansion> {
    let path = root
        .join("results/artifacts/pc_expand")
        .join(format!("{}.json", EXPANSION.name()));
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "{}: not found; run `mavpc run pipeline.yaml` first (the benchmark uses the model \
             of the last run)",
            path.display()
        )
    })?;
    serde_json::from_str(&text).with_context(|| {
        format!(
            "{}: expected the `expansion` artifact of pc_expand",
            path.display()
        )
    })
}

/// Runs step `S` with default parameters on one upstream value.
fn run_default<S: Step>(slot: &str, value: &impl serde::Serialize) -> anyhow::Result<Outputs> {
    StepRun::new()
        .value(slot, &format!("bench.{slot}"), value)?
        .run::<S>(&S::Params::default())
}

/// The compute time of the whole Section 6.5 PC work: the steps
/// `pc_expand`, `pc_convergence` and `pc_simulate` with default parameters
/// (tables and figure descriptions built, not rendered).
fn bench_pc_compute(root: &Path) -> anyhow::Result<Vec<Measurement>> {
    let model = load_expansion(root)?.model;
    let mut each = [0.0; 3];
    let total = median_seconds(3, || {
        let t0 = std::time::Instant::now();
        let expanded = run_default::<PcExpand>(MODEL_INPUT, &model)?;
        let expansion = match expanded.get(EXPANSION) {
            Some(mavpc_engine::Artifact::Value(v)) => v.clone(),
            _ => anyhow::bail!("pc_expand returned no `expansion` value"),
        };
        let t1 = std::time::Instant::now();
        run_default::<super::PcConvergence>(EXPANSION_INPUT, &expansion)?;
        let t2 = std::time::Instant::now();
        run_default::<super::PcSimulate>(EXPANSION_INPUT, &expansion)?;
        let t3 = std::time::Instant::now();
        each = [
            (t1 - t0).as_secs_f64(),
            (t2 - t1).as_secs_f64(),
            (t3 - t2).as_secs_f64(),
        ];
        Ok(())
    })?;
    Ok(vec![
        Measurement::at_most(
            "PC expansion + all simulations (pc_expand, pc_convergence, pc_simulate; median of 3)",
            total,
            "s",
            2.0,
        ),
        Measurement::info("of which pc_expand (last run)", each[0], "s"),
        Measurement::info("of which pc_convergence (last run)", each[1], "s"),
        Measurement::info("of which pc_simulate (last run)", each[2], "s"),
    ])
}

/// PC against Monte Carlo at equal accuracy of mean and σ over 0–20 s: the
/// lowest order whose error against the exact reference is within
/// [`BENCH_ACCURACY`] of the peak σ, against the Monte Carlo run whose 95 %
/// intervals are that narrow.
fn bench_pc_vs_monte_carlo(root: &Path) -> anyhow::Result<Vec<Measurement>> {
    let expansion = load_expansion(root)?;
    let p = PcMonteCarloParams::default();
    let setup = reference(&expansion, &p)?;
    let (order, moments, achieved) = (1..=20)
        .find_map(|order| {
            let (series, moments) = pc_moments(&setup, &expansion, order).ok()?;
            let e = accuracy(&setup.errors(&series, None).ok()?);
            (e <= BENCH_ACCURACY).then_some((order, moments, e))
        })
        .context("no order ≤ 20 reaches the benchmark accuracy")?;
    let n_samples = samples_for_accuracy(&setup, &moments, achieved, p.confidence_level) as usize;
    let pc_s = median_seconds(5, || {
        setup
            .run(&expansion, order, expansion.settings.normalization)
            .map(|_| ())
    })?;
    let settings = MonteCarloSettings {
        n_samples,
        seed: p.seed,
        confidence_level: p.confidence_level,
    };
    let mut mc_error = 0.0;
    let mc_s = median_seconds(1, || {
        let mc = run_monte_carlo(&expansion, &setup, &settings)?;
        mc_error = accuracy(&setup.errors(&monte_carlo_moments(&mc), None)?);
        Ok(())
    })?;
    Ok(vec![
        Measurement::at_least(
            "Monte Carlo time / PC time at equal accuracy of mean and σ (0–20 s)",
            mc_s / pc_s,
            "×",
            100.0,
        ),
        Measurement::info(
            "PC order reaching 1 % of the peak σ (mean and σ, vs 40-node quadrature)",
            order as f64,
            "",
        ),
        Measurement::info("PC error achieved (of the peak σ)", achieved, ""),
        Measurement::info(
            "PC: expand, simulate, moments (median of 5)",
            pc_s * 1e3,
            "ms",
        ),
        Measurement::info(
            "Monte Carlo samples for the same accuracy (95 % half-widths)",
            n_samples as f64,
            "",
        ),
        Measurement::info("Monte Carlo run with that many samples", mc_s, "s"),
        Measurement::info("Monte Carlo error achieved (of the peak σ)", mc_error, ""),
    ])
}

/// `mavpc bench` case: compute time of all Section 6.5 PC work (≤ 2 s).
pub const BENCH_PC_COMPUTE: BenchCase = BenchCase {
    name: "pc_compute",
    run: bench_pc_compute,
};

/// `mavpc bench` case: PC against Monte Carlo at equal accuracy (≥ 100×).
pub const BENCH_PC_VS_MONTE_CARLO: BenchCase = BenchCase {
    name: "pc_vs_monte_carlo",
    run: bench_pc_vs_monte_carlo,
};
