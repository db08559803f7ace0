//! Step `pc_simulate`: simulations of the expanded system — single modes
//! excited (Figs 6-14…6-17 and the Chapter 5 examples, Figs 5-1…5-6, here on
//! the GenMAV model), the Eq 6-41 example (Figs 6-18, 6-19) for the standard
//! and the as-published expansion, and the wider intensity distribution
//! σ = 2 % (Figs 6-20, 6-21).

use crate::band_runs::{
    sample_moments, variance_z, BandRuns, ModeOutput, RunKind, SpreadShape, BAND_SIGMAS,
};
use crate::channels::{channel_moments, longitudinal_initial_state, Channel};
use crate::expansion::{
    expansion_input, expansion_inputs, Convention, ConventionExpansion, PcExpansion,
    EQ_6_41_INITIAL_STATE, SIGMA_SHORT, VARIANCE_NOTE,
};
use crate::figures::{
    bounds_series, cluster_eigenvalue_markers, covering_range, eigenvalue_panel, widened,
    Coordinate,
};
use crate::modes::{
    expansion_notes, longitudinal_clusters, modes_table, ModeRow, CLUSTER_NAMES, PHUGOID,
    SHORT_PERIOD,
};
use crate::reference::deterministic_start_moments;
use anyhow::Context;
use mavpc_engine::{FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId};
use mavpc_numerics::polychaos::density::sample_germ;
use mavpc_numerics::polychaos::modes::ModalClusters;
use mavpc_numerics::polychaos::{
    simulate_expanded, GermDistribution, InputHistory, StateMoments, TimeGrid,
};
use mavpc_render::figures::{Figure, Legend, Panel, Series};
use mavpc_render::tables::{format_significant, Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `pc_simulate`.
    pub struct PcSimulateParams {
        /// The short-period mode of Fig 6-14 (this step's numbering, see ch6_pc_modes).
        short_period_mode: usize = 1, unit "1";
        /// The phugoid mode of Fig 6-16.
        phugoid_mode: usize = 7, unit "1";
        /// Window of the short-period responses (Figs 6-14, 6-15; Figs 5-4, 5-6 show
        /// 0–1.4 s of it).
        short_period_horizon_s: f64 = 1.5, unit "s";
        /// Output interval of the short-period responses.
        short_period_dt_s: f64 = 0.005, unit "s";
        /// Window of the phugoid responses (Figs 6-16, 6-17, 6-21, 5-1, 5-2; Figs 5-3 and
        /// 5-5 show 0–40 s of it).
        phugoid_horizon_s: f64 = 60.0, unit "s";
        /// Output interval of the phugoid responses.
        phugoid_dt_s: f64 = 0.05, unit "s";
        /// The mode of Figs 5-1…5-3 (u under one mode; the text does not say which).
        fig_5_1_mode: usize = 9, unit "1";
        /// The mode of Fig 5-4 (q with non-zero initial uncertainty).
        fig_5_4_mode: usize = 1, unit "1";
        /// The two modes of Fig 5-5 ("Mode 7 and Mode 11").
        fig_5_5_modes: Vec<usize> = vec![7, 11], unit "1";
        /// The two modes of Fig 5-6 ("Mode 3 and Mode 6").
        fig_5_6_modes: Vec<usize> = vec![3, 6], unit "1";
        /// Monte Carlo runs overlaid in Fig 5-2 (each kind: PC surrogate and
        /// frozen model, on the same germ samples).
        fig_5_2_runs: usize = 100, unit "1";
        /// Seed of the Fig 5-2 germ samples (one ChaCha8 stream per run).
        fig_5_2_seed: u64 = 2012, unit "";
        /// Initial state of the example simulation (u, w, q, θ), known exactly: Eq 6-41.
        initial_state: Vec<f64> = EQ_6_41_INITIAL_STATE.to_vec(), unit "m/s, m/s, rad/s, rad";
        /// Window of Fig 6-18.
        example_horizon_s: f64 = 100.0, unit "s";
        /// Window of Fig 6-19 (its tick labels run to 4 s; the text says three seconds).
        example_window_s: f64 = 4.0, unit "s";
        /// Output interval of the example simulation (2 ms resolves the envelope peaks
        /// of the 14 rad/s short period to < 0.01 %).
        example_dt_s: f64 = 0.002, unit "s";
        /// Times of the ch6_example_simulation table.
        example_times_s: Vec<f64> = vec![0.5, 1.0, 2.0, 3.0, 10.0, 50.0, 100.0], unit "s";
        /// Standard deviation of the wider distribution (Section 6.5.7).
        wide_intensity_std_pct: f64 = 2.0, unit "%";
    }
}

/// The simulation step.
pub struct PcSimulate;

/// Fig 5-1: u under one mode, mean ± 3σ.
pub const FIG_5_1: FigureId = FigureId::new("fig_5_1");
/// Fig 5-2: Fig 5-1 over Monte Carlo runs of the PC surrogate, and beside
/// it over frozen-model runs from the same random initial state.
pub const FIG_5_2: FigureId = FigureId::new("fig_5_2");
/// Fig 5-3: mean, σ and skewness of u under one mode.
pub const FIG_5_3: FigureId = FigureId::new("fig_5_3");
/// Fig 5-4: q under a short-period mode, initial uncertainty.
pub const FIG_5_4: FigureId = FigureId::new("fig_5_4");
/// Fig 5-5: q bounds under two phugoid modes.
pub const FIG_5_5: FigureId = FigureId::new("fig_5_5");
/// Fig 5-6: θ mean and σ under two short-period modes.
pub const FIG_5_6: FigureId = FigureId::new("fig_5_6");
/// Fig 6-14: the mean of the states under one short-period mode.
pub const FIG_6_14: FigureId = FigureId::new("fig_6_14");
/// Fig 6-15: mean and bounds under every short-period mode.
pub const FIG_6_15: FigureId = FigureId::new("fig_6_15");
/// Fig 6-16: the mean of the states under one phugoid mode.
pub const FIG_6_16: FigureId = FigureId::new("fig_6_16");
/// Fig 6-17: mean and bounds under every phugoid mode.
pub const FIG_6_17: FigureId = FigureId::new("fig_6_17");
/// Fig 6-18: the Eq 6-41 example over the long window.
pub const FIG_6_18: FigureId = FigureId::new("fig_6_18");
/// Fig 6-19: the Eq 6-41 example, the first seconds.
pub const FIG_6_19: FigureId = FigureId::new("fig_6_19");
/// Fig 6-20: expanded eigenvalues for σ = 1 % and the wider σ.
pub const FIG_6_20: FigureId = FigureId::new("fig_6_20");
/// Fig 6-21: mean and bounds under the stable phugoid modes of the wider σ.
pub const FIG_6_21: FigureId = FigureId::new("fig_6_21");
/// Fig 5-2: how many Monte Carlo runs leave the mean ± 3σ bounds, against
/// the exact probability.
pub const MONTE_CARLO_RUNS: TableId<MonteCarloRunsRow> = TableId::new("ch5_monte_carlo_runs");
/// Figs 5-5, 5-6: the spread of each mode against Monte Carlo runs.
pub const MODE_CONTRAST: TableId<ModeContrastRow> = TableId::new("ch5_mode_contrast");
/// Eq 6-41 example: mean and 3σ at selected times, both conventions.
pub const EXAMPLE_SIMULATION: TableId<ExampleRow> = TableId::new("ch6_example_simulation");
/// Eq 6-41 example: extremes of mean ± 3σ per window, both conventions.
pub const EXAMPLE_ENVELOPES: TableId<EnvelopeRow> = TableId::new("ch6_example_envelopes");
/// Sec 6.5.7: the modes of the expansion with the wider intensity distribution.
pub const WIDE_DISTRIBUTION_MODES: TableId<ModeRow> = TableId::new("ch6_wide_distribution_modes");

/// The figures of single modes excited, in the order of the outputs.
const MODAL_FIGURES: [(FigureId, &str); 12] = [
    (FIG_5_1, "u under one mode, mean ± 3σ"),
    (
        FIG_5_2,
        "Fig 5-1 overlaid on Monte Carlo runs of the PC surrogate and of the frozen model",
    ),
    (FIG_5_3, "mean, σ and skewness of u under one mode"),
    (FIG_5_4, "q under a short-period mode: initial uncertainty"),
    (FIG_5_5, "q bounds under two phugoid modes"),
    (FIG_5_6, "θ mean and σ under two short-period modes"),
    (
        FIG_6_14,
        "mean of all four states for one short period mode",
    ),
    (
        FIG_6_15,
        "mean and bounds of the states for all short period modes",
    ),
    (FIG_6_16, "mean of all four states for one phugoid mode"),
    (
        FIG_6_17,
        "mean and bounds of the states for all phugoid modes",
    ),
    (FIG_6_20, "expanded eigenvalues for σ = 1 % and the wider σ"),
    (
        FIG_6_21,
        "mean and bounds under the stable phugoid modes of the wider σ",
    ),
];

/// The Fig 5-2 count of Monte Carlo runs of one kind outside the mean ± 3σ
/// bounds, with its interval and the exact expectation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloRunsRow {
    pub mode: usize,
    /// `pc_surrogate` (the figure the text describes) or `frozen_model`.
    pub run_kind: String,
    pub runs: usize,
    /// Runs that leave mean ± 3σ at some output time.
    pub runs_outside_bounds: usize,
    /// 95 % Wilson interval of the count (runs × the interval of the probability).
    pub outside_ci95_low: f64,
    pub outside_ci95_high: f64,
    /// Exact probability that a run leaves the bounds at some output time.
    pub exact_probability_outside: f64,
    /// runs × exact_probability_outside.
    pub expected_runs_outside: f64,
    /// Share of all (run, output time) samples outside.
    pub fraction_of_samples_outside: f64,
    pub expected_fraction_of_samples_outside: f64,
    pub seed: u64,
}

/// One mode of Figs 5-5/5-6: the shape of its spread (see
/// [`SpreadShape`]) in the PC solution, in surrogate samples and in
/// frozen-model runs from the same random initial state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeContrastRow {
    pub figure: String,
    pub mode: usize,
    pub channel: String,
    pub eigenvalue_re: f64,
    pub eigenvalue_im: f64,
    pub window_s: f64,
    pub pc_sigma_to_mean: f64,
    pub pc_sigma_pinch: f64,
    pub surrogate_sigma_pinch: f64,
    /// (s²_MC − σ²_PC) in standard errors of s²_MC at the peak of σ_PC.
    pub surrogate_variance_z_at_peak: f64,
    pub frozen_sigma_to_mean: f64,
    pub frozen_sigma_pinch: f64,
    pub runs: usize,
}

/// Mean and 3σ of u, α, q, θ at one time of the Eq 6-41 example.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExampleRow {
    /// The expansion's [`Convention::id`].
    pub convention: String,
    pub time_s: f64,
    pub u_mean_m_s: f64,
    pub u_three_sigma_m_s: f64,
    pub alpha_mean_deg: f64,
    pub alpha_three_sigma_deg: f64,
    pub q_mean_deg_s: f64,
    pub q_three_sigma_deg_s: f64,
    pub theta_mean_deg: f64,
    pub theta_three_sigma_deg: f64,
}

/// The envelope of the Eq 6-41 example over one window: min of mean − 3σ and
/// max of mean + 3σ of u, α, q, θ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeRow {
    /// The expansion's [`Convention::id`].
    pub convention: String,
    /// The window 0…`window_s`.
    pub window_s: f64,
    pub u_min_m_s: f64,
    pub u_max_m_s: f64,
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
    pub q_min_deg_s: f64,
    pub q_max_deg_s: f64,
    pub theta_min_deg: f64,
    pub theta_max_deg: f64,
}

impl Step for PcSimulate {
    type Params = PcSimulateParams;
    const KIND: &'static str = "pc_simulate";
    const VERSION: u32 = 3;
    const SUMMARY: &'static str =
        "PC simulations (Sec 5.4.2, 6.5.4-6.5.7): modal responses, Eq 6-41 example, σ = 2 %, Figs 5-1…5-6, 6-14…6-21";

    fn inputs() -> Vec<InputSpec> {
        expansion_inputs()
    }

    fn outputs(_: &PcSimulateParams) -> Vec<OutputSpec> {
        let mut out: Vec<OutputSpec> = MODAL_FIGURES
            .iter()
            .map(|(id, doc)| id.output(*doc))
            .collect();
        out.extend([
            FIG_6_18.output("Eq 6-41 example, mean ± 3σ of u, α, q, θ over the long window"),
            FIG_6_19.output("Eq 6-41 example, the first seconds"),
            MONTE_CARLO_RUNS.output(
                "Fig 5-2: Monte Carlo runs outside the mean ± 3σ bounds against the exact probability",
            ),
            EXAMPLE_SIMULATION.output(
                "Eq 6-41 example: mean and 3σ of u, α, q, θ at selected times, both conventions",
            ),
            EXAMPLE_ENVELOPES
                .output("Eq 6-41 example: extremes of mean ± 3σ per window, both conventions"),
            WIDE_DISTRIBUTION_MODES
                .output("modes of the expansion with the wider intensity distribution"),
            MODE_CONTRAST.output(
                "Figs 5-5, 5-6: the spread of each mode, PC against surrogate and frozen-model Monte Carlo",
            ),
        ]);
        out
    }

    fn run(p: &PcSimulateParams, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs> {
        let expansion = expansion_input(inputs)?;
        let channels = expansion.channels()?;
        ctx.set_work(4, "simulation groups");
        let study = ModalStudy::new(&expansion, &channels, p)?;
        ctx.advance(1);

        let mut out = Outputs::new();
        modal_figures(&mut out, p, &study)?;
        chapter_5_figures(&mut out, p, &study)?;
        ctx.advance(1);

        example(&mut out, p, &expansion, &channels)?;
        ctx.advance(1);

        wide_distribution(&mut out, p, &study)?;
        ctx.advance(1);
        Ok(out)
    }
}

/// The response of every expanded mode excited alone (initial state the
/// real part of its unit-norm eigenvector): moments of each channel.
struct ModalResponses {
    grid: TimeGrid,
    times_s: Vec<f64>,
    /// Per mode number − 1, per channel, per time.
    moments: Vec<Vec<Vec<StateMoments>>>,
}

impl ModalResponses {
    fn new(
        conv: &ConventionExpansion,
        clusters: &ModalClusters,
        grid: TimeGrid,
        channels: &[Channel],
    ) -> anyhow::Result<Self> {
        let moments = clusters
            .modes
            .iter()
            .map(|m| {
                let trajectory =
                    simulate_expanded(&conv.system, &m.initial_state(), &grid, &InputHistory::Zero)
                        .with_context(|| format!("simulating mode {}", m.number))?;
                channel_moments(&conv.system, &trajectory, channels)
            })
            .collect::<anyhow::Result<Vec<_>>>()?;
        Ok(Self {
            grid,
            times_s: grid.times_s(),
            moments,
        })
    }

    /// Moments of `channel` under mode `number` up to `t_max_s`.
    fn window(
        &self,
        number: usize,
        channel: usize,
        t_max_s: f64,
    ) -> anyhow::Result<(&[f64], &[StateMoments])> {
        let per_mode = self
            .moments
            .get(number.wrapping_sub(1))
            .with_context(|| format!("mode {number}: expected 1…{}", self.moments.len()))?;
        let n = self
            .times_s
            .iter()
            .take_while(|&&t| t <= t_max_s + 1e-9)
            .count();
        Ok((&self.times_s[..n], &per_mode[channel][..n]))
    }

    fn horizon(&self) -> f64 {
        self.times_s.last().copied().unwrap_or(0.0)
    }
}

/// The standard expansion's modes, each excited alone, over the
/// short-period and the phugoid windows.
struct ModalStudy<'a> {
    expansion: &'a PcExpansion,
    channels: &'a [Channel],
    clusters: ModalClusters,
    short: ModalResponses,
    long: ModalResponses,
    /// The expansion's provenance, every figure's footnote.
    note: String,
}

impl<'a> ModalStudy<'a> {
    fn new(
        expansion: &'a PcExpansion,
        channels: &'a [Channel],
        p: &PcSimulateParams,
    ) -> anyhow::Result<Self> {
        let standard = &expansion.standard;
        let clusters = longitudinal_clusters(&expansion.model, &standard.system)?;
        let short_grid = TimeGrid::to_horizon(p.short_period_dt_s, p.short_period_horizon_s)?;
        let long_grid = TimeGrid::to_horizon(p.phugoid_dt_s, p.phugoid_horizon_s)?;
        Ok(Self {
            short: ModalResponses::new(standard, &clusters, short_grid, channels)?,
            long: ModalResponses::new(standard, &clusters, long_grid, channels)?,
            expansion,
            channels,
            clusters,
            note: expansion.provenance(),
        })
    }

    /// Index of channel `name`.
    fn channel(&self, name: &str) -> usize {
        self.channels
            .iter()
            .position(|c| c.name == name)
            .unwrap_or(0)
    }
}

/// A modal figure's caption: the dissertation's title, what is shown, and
/// how the mode is excited (alone, from the real part of its eigenvector of
/// unit 2-norm in the model's units, so that the response is Re(v e^{λt})
/// and its scale is arbitrary) and σ computed.
fn modal_caption(title: &str, detail: &str) -> String {
    format!("{title} ({detail}; x(0) = Re v, v the unit-norm eigenvector; {SIGMA_SHORT})")
}

/// A one-panel modal figure under its [`modal_caption`], widened.
fn modal_figure(title: &str, detail: &str, panel: Panel, note: &str) -> Figure {
    widened(Figure::single(modal_caption(title, detail), panel).with_footnote(note))
}

/// Figs 6-14…6-17: the mean of every channel under one short-period and one
/// phugoid mode, and the bounds under every mode of each cluster.
fn modal_figures(
    out: &mut Outputs,
    p: &PcSimulateParams,
    study: &ModalStudy,
) -> anyhow::Result<()> {
    for (mean_id, bounds_id, responses, mode, cluster, kind) in [
        (
            FIG_6_14,
            FIG_6_15,
            &study.short,
            p.short_period_mode,
            SHORT_PERIOD,
            "short period",
        ),
        (
            FIG_6_16,
            FIG_6_17,
            &study.long,
            p.phugoid_mode,
            PHUGOID,
            "phugoid",
        ),
    ] {
        out.figure(
            mean_id,
            mean_figure(responses, mode, kind, study.channels, &study.note)?,
        );
        out.figure(
            bounds_id,
            cluster_bounds_figure(responses, study, cluster, kind)?,
        );
    }
    Ok(())
}

/// Figs 6-14 and 6-16: the mean of every channel under one mode.
fn mean_figure(
    responses: &ModalResponses,
    mode: usize,
    kind: &str,
    channels: &[Channel],
    note: &str,
) -> anyhow::Result<Figure> {
    let horizon = responses.horizon();
    let mut panel = Panel::new(
        format!("Mode {mode}"),
        "Time (s)",
        "Mean (each state in its unit, see legend)",
    )
    .x_range(0.0, horizon)
    .legend(Legend::LowerRight);
    for (i, c) in channels.iter().enumerate() {
        let (t, m) = responses.window(mode, i, horizon)?;
        let mean: Vec<f64> = m.iter().map(|s| s.mean).collect();
        panel.push(Series::line(c.label, t, &mean).color(i));
    }
    Ok(modal_figure(
        &format!("Mean values of all 4 states for one {kind} mode"),
        &format!("mode {mode}, standard expansion"),
        panel,
        note,
    ))
}

/// Figs 6-15, 6-17: mean and bounds of every channel for every mode of a
/// cluster.
fn cluster_bounds_figure(
    responses: &ModalResponses,
    study: &ModalStudy,
    cluster: usize,
    kind: &str,
) -> anyhow::Result<Figure> {
    let numbers: Vec<usize> = study
        .clusters
        .in_cluster(cluster)
        .map(|m| m.number)
        .collect();
    bounds_grid(
        responses,
        &numbers,
        study.channels,
        modal_caption(
            &format!(
                "Mean and variance bounds of longitudinal states for all {} {kind} modes",
                numbers.len()
            ),
            &format!(
                "solid: mean, dashed: mean ± 3σ; {}",
                study.expansion.standard.convention.short_label()
            ),
        ),
        &study.note,
    )
}

/// The palette's black, for keys that stand for every colour.
const BLACK: usize = 6;

/// The panel of channel `c`, the `i`-th, over 0…`window_s` (the legend on
/// the first panel only).
fn channel_panel(i: usize, c: &Channel, window_s: f64) -> Panel {
    Panel::new(c.label, "Time (s)", c.label)
        .x_range(0.0, window_s)
        .legend(if i == 0 { Legend::Auto } else { Legend::Hidden })
}

/// The y label of a panel holding every channel: their units.
fn channels_label(channels: &[Channel]) -> String {
    channels
        .iter()
        .map(|c| c.label)
        .collect::<Vec<_>>()
        .join(", ")
}

/// One panel per listed mode (a grid of two columns), each with the mean
/// (solid) and mean ± 3σ (dashed) of every channel in the channel's colour;
/// the channels are named in the first panel's legend. Twelve curves of
/// every mode on one channel's axes could not be told apart.
fn bounds_grid(
    responses: &ModalResponses,
    numbers: &[usize],
    channels: &[Channel],
    caption: String,
    note: &str,
) -> anyhow::Result<Figure> {
    let horizon = responses.horizon();
    let mut panels = Vec::new();
    for (k, &number) in numbers.iter().enumerate() {
        let legend = if k == 0 { Legend::Auto } else { Legend::Hidden };
        let mut panel = Panel::new(
            format!("Mode {number}"),
            "Time (s)",
            channels_label(channels),
        )
        .x_range(0.0, horizon)
        .legend(legend);
        for (i, c) in channels.iter().enumerate() {
            let (t, m) = responses.window(number, i, horizon)?;
            let name = c.label.split(" (").next().unwrap_or(c.label);
            panel.series.extend(bounds_series(name, "", t, m, i));
        }
        // The line-style key: the bounds are dashed in their channel's colour.
        panel.push(Series::line("mean ± 3σ", &[], &[]).color(BLACK).dashed());
        panels.push(panel);
    }
    let entries: Vec<usize> = (0..numbers.len())
        .map(|k| if k == 0 { channels.len() + 1 } else { 0 })
        .collect();
    Ok(Figure::grid(caption, 2, panels)
        .with_footnote(note)
        .declare(numbers.len(), &entries))
}

/// Figs 5-1…5-6 and the Fig 5-2 Monte Carlo count.
fn chapter_5_figures(
    out: &mut Outputs,
    p: &PcSimulateParams,
    study: &ModalStudy,
) -> anyhow::Result<()> {
    let (u, q, theta) = (
        study.channel("u"),
        study.channel("q"),
        study.channel("theta"),
    );
    let mode = p.fig_5_1_mode;
    out.figure(FIG_5_1, fig_5_1(study, mode, u)?);
    let runs = band_runs(study, mode, u, p)?;
    out.figure(FIG_5_2, fig_5_2(study, mode, u, &runs)?);
    out.table(
        MONTE_CARLO_RUNS,
        monte_carlo_runs_table(mode, &runs, p, &study.note),
    );
    out.figure(FIG_5_3, fig_5_3(study, mode, u)?);
    out.figure(FIG_5_4, fig_5_4(study, p.fig_5_4_mode, q)?);
    out.figure(FIG_5_5, fig_5_5(study, &p.fig_5_5_modes, q)?);
    out.figure(FIG_5_6, fig_5_6(study, &p.fig_5_6_modes, theta)?);
    out.table(MODE_CONTRAST, mode_contrast_table(study, p)?);
    Ok(())
}

/// The single-mode panel of Figs 5-1…5-4 over 0…`window_s`.
fn mode_panel(mode: usize, y_label: &str, window_s: f64, legend: Legend) -> Panel {
    Panel::new(format!("Mode {mode}"), "Time (s)", y_label)
        .x_range(0.0, window_s)
        .legend(legend)
}

/// Mean and the mean ± 3σ bounds of Figs 5-1, 5-2 and 5-4.
fn variance_bounds(t: &[f64], m: &[StateMoments]) -> Vec<Series> {
    bounds_series("Mean", "Variance Bounds (mean ± 3σ)", t, m, 0)
}

/// Fig 5-1: u under one mode, mean ± 3σ over 0–60 s.
fn fig_5_1(study: &ModalStudy, mode: usize, u: usize) -> anyhow::Result<Figure> {
    let (t, m) = study.long.window(mode, u, 60.0)?;
    let mut panel = mode_panel(mode, "U (m/s)", 60.0, Legend::LowerRight);
    panel.series.extend(variance_bounds(t, m));
    Ok(modal_figure(
        "Example of time evolution of mean and variance bounds",
        &format!("u, mode {mode} of the GenMAV expansion, mean ± 3σ"),
        panel,
        &study.note,
    ))
}

/// The random initial state of Figs 5-1…5-3 and its germ, for captions.
fn modal_initial_distribution(study: &ModalStudy) -> String {
    let germ = match study.expansion.settings.family.distribution() {
        GermDistribution::Normal { mean, std_dev } => format!("N({mean}, {}²)", std_dev),
        GermDistribution::Uniform { low, high } => format!("U({low}, {high})"),
        GermDistribution::Gamma { shape, scale } => format!("Gamma({shape}, {scale})"),
        GermDistribution::Beta { a, b, low, high } => format!("Beta({a}, {b}) on ({low}, {high})"),
    };
    format!("x(0, ξ) = Σ_k Re(v_k) φ_k(ξ), ξ ~ {germ}")
}

/// Fig 5-2: Fig 5-1 over the Monte Carlo runs, one panel per kind: PC
/// surrogate (the text's "Monte Carlo runs of a PCE system") and frozen
/// model, each titled with its count outside and the exact expectation.
fn fig_5_2(study: &ModalStudy, mode: usize, u: usize, runs: &[BandRuns]) -> anyhow::Result<Figure> {
    let (t, m) = study.long.window(mode, u, 60.0)?;
    let panels = runs
        .iter()
        .map(|r| {
            let mut panel = Panel::new(
                format!(
                    "{}: {} of {} leave the bounds (expected {})",
                    r.kind.label(),
                    r.outside,
                    r.paths.len(),
                    format_significant(r.exact_probability * r.paths.len() as f64, 3),
                ),
                "Time (s)",
                "U (m/s)",
            )
            .x_range(0.0, 60.0)
            .legend(Legend::LowerRight);
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            for run in &r.paths {
                xs.extend_from_slice(t);
                xs.push(f64::NAN);
                ys.extend_from_slice(&run[..t.len()]);
                ys.push(f64::NAN);
            }
            panel.push(Series::line("MC Runs", &xs, &ys).color(7));
            panel.series.extend(variance_bounds(t, m));
            panel
        })
        .collect();
    Ok(widened(
        Figure::grid(
            format!(
                "Comparison of mean and variance bounds to Monte Carlo runs (u, mode {mode}, mean ± {BAND_SIGMAS}σ; {}, one ξ per run for x(0) and Ĩ)",
                modal_initial_distribution(study)
            ),
            1,
            panels,
        )
        .with_footnote(&study.note),
    ))
}

/// Channel `channel` under mode `mode` of `responses`, as runs are drawn
/// from it.
fn mode_output<'a>(
    study: &'a ModalStudy,
    responses: &'a ModalResponses,
    mode: usize,
    channel: usize,
) -> anyhow::Result<ModeOutput<'a>> {
    let expansion = study.expansion;
    let system = &expansion.standard.system;
    let grid = responses.grid;
    let initial = study.clusters.mode(mode)?.initial_state();
    let trajectory = simulate_expanded(system, &initial, &grid, &InputHistory::Zero)?;
    let weights = &study.channels[channel].weights;
    let coefficients = (0..=grid.n_steps)
        .map(|k| trajectory.output_coefficients(k, weights))
        .collect::<Result<Vec<_>, _>>()?;
    let (_, moments) = responses.window(mode, channel, responses.horizon())?;
    Ok(ModeOutput {
        system,
        model: &expansion.model.model,
        grid,
        weights,
        initial,
        coefficients,
        moments,
    })
}

/// Fig 5-2's runs of both kinds on the same germ samples.
fn band_runs(
    study: &ModalStudy,
    mode: usize,
    u: usize,
    p: &PcSimulateParams,
) -> anyhow::Result<Vec<BandRuns>> {
    let output = mode_output(study, &study.long, mode, u)?;
    let germ = sample_germ(
        study.expansion.settings.family,
        p.fig_5_2_runs,
        p.fig_5_2_seed,
    )?;
    [RunKind::PcSurrogate, RunKind::FrozenModel]
        .into_iter()
        .map(|kind| output.runs(kind, &germ))
        .collect()
}

/// Runs per mode of the Figs 5-5/5-6 Monte Carlo check.
const CONTRAST_RUNS: usize = 2000;

/// The Figs 5-5/5-6 check of one mode and channel over 0…`window_s`.
fn mode_contrast_row(
    study: &ModalStudy,
    (figure, responses, window_s): (FigureId, &ModalResponses, f64),
    mode: usize,
    channel: usize,
    germ: &[f64],
) -> anyhow::Result<ModeContrastRow> {
    let output = mode_output(study, responses, mode, channel)?;
    let (t, exact) = responses.window(mode, channel, window_s)?;
    let pc: Vec<(f64, f64)> = exact.iter().map(|m| (m.mean, m.std_dev)).collect();
    let lambda = study.clusters.mode(mode)?.eigenvalue;
    let shape = |moments: &[(f64, f64)]| SpreadShape::of(t, moments, lambda.re);
    let paths = |kind| -> Vec<Vec<f64>> { germ.iter().map(|&xi| output.path(kind, xi)).collect() };
    let surrogate_paths = paths(RunKind::PcSurrogate);
    let surrogate = sample_moments(&surrogate_paths, t.len());
    let frozen = sample_moments(&paths(RunKind::FrozenModel), t.len());
    let peak = (0..pc.len())
        .max_by(|&a, &b| pc[a].1.total_cmp(&pc[b].1))
        .unwrap_or(0);
    let (pc_shape, frozen_shape) = (shape(&pc), shape(&frozen));
    Ok(ModeContrastRow {
        figure: figure.id().into(),
        mode,
        channel: study.channels[channel].name.into(),
        eigenvalue_re: lambda.re,
        eigenvalue_im: lambda.im,
        window_s,
        pc_sigma_to_mean: pc_shape.sigma_to_mean,
        pc_sigma_pinch: pc_shape.sigma_pinch,
        surrogate_sigma_pinch: shape(&surrogate).sigma_pinch,
        surrogate_variance_z_at_peak: variance_z(&surrogate_paths, peak, &exact[peak]),
        frozen_sigma_to_mean: frozen_shape.sigma_to_mean,
        frozen_sigma_pinch: frozen_shape.sigma_pinch,
        runs: germ.len(),
    })
}

/// Figs 5-5 (q, phugoid window to 40 s) and 5-6 (θ, short-period window
/// to 1.4 s): each mode's spread in the PC solution against Monte Carlo.
fn mode_contrast_table(study: &ModalStudy, p: &PcSimulateParams) -> anyhow::Result<Table> {
    let germ = sample_germ(
        study.expansion.settings.family,
        CONTRAST_RUNS,
        p.fig_5_2_seed,
    )?;
    let mut rows = Vec::new();
    for (figure, responses, window, modes, channel) in [
        (FIG_5_5, &study.long, 40.0, &p.fig_5_5_modes, "q"),
        (FIG_5_6, &study.short, 1.4, &p.fig_5_6_modes, "theta"),
    ] {
        for &mode in modes {
            rows.push(mode_contrast_row(
                study,
                (figure, responses, window),
                mode,
                study.channel(channel),
                &germ,
            )?);
        }
    }
    Ok(MODE_CONTRAST
        .table(
            "Figs 5-5, 5-6: the spread of each mode, PC solution against surrogate and frozen-model Monte Carlo",
            &rows,
        )
        .with_all_precision(Precision::Significant(3))
        .with_precision("figure", Precision::Plain)
        .with_precision("channel", Precision::Plain)
        .note(format!(
            "Each mode excited alone from x(0, ξ) = Σ_k Re(v_k) φ_k(ξ); {CONTRAST_RUNS} germ samples (seed {}). \
             Every curve is taken without the mode's decay (× e^(−Re λ t)): sigma_to_mean = max σ / max |mean|, \
             sigma_pinch = min σ / max σ over the window (0: σ vanishes once per half-cycle). surrogate: samples of \
             the PC solution, checking the σ formula (surrogate_variance_z_at_peak: sample variance minus PC \
             variance in standard errors, from the PC kurtosis, at the peak of σ); frozen: the model frozen at Ĩ(ξ) from the same x(0, ξ).",
            p.fig_5_2_seed
        ))
        .note(VARIANCE_NOTE)
        .note(&study.note))
}

/// The Fig 5-2 counts of both kinds of run under `mode`.
fn monte_carlo_runs_table(
    mode: usize,
    runs: &[BandRuns],
    p: &PcSimulateParams,
    note: &str,
) -> Table {
    let rows: Vec<MonteCarloRunsRow> = runs
        .iter()
        .map(|r| {
            let n = r.paths.len();
            MonteCarloRunsRow {
                mode,
                run_kind: r.kind.id().into(),
                runs: n,
                runs_outside_bounds: r.outside,
                outside_ci95_low: r.outside_interval.0 * n as f64,
                outside_ci95_high: r.outside_interval.1 * n as f64,
                exact_probability_outside: r.exact_probability,
                expected_runs_outside: r.exact_probability * n as f64,
                fraction_of_samples_outside: r.fraction_of_samples,
                expected_fraction_of_samples_outside: r.expected_fraction_of_samples,
                seed: p.fig_5_2_seed,
            }
        })
        .collect();
    MONTE_CARLO_RUNS
        .table(
            "Monte Carlo runs of Fig 5-2 outside the mean ± 3σ bounds, against the exact probability",
            &rows,
        )
        .with_all_precision(Precision::Significant(4))
        .with_precision("run_kind", Precision::Plain)
        .note(format!(
            "u over 0–{} s every {} s. A run counts as outside if it leaves mean ± 3σ at some output \
             time; samples: all (run, output time) pairs (0.27 % for a Gaussian output at one time). \
             pc_surrogate: samples of the PC solution x(t, ξ) = Σ_k c_k(t) φ_k(ξ), whose distribution the \
             bounds describe exactly; frozen_model: the model frozen at Ĩ = c + s·ξ from the same \
             x(0, ξ), exact propagation. Both use the same germ samples ξ (seeded ChaCha8, one stream \
             per run). exact_probability_outside: the germ measure of {{ξ : max_t |x(t, ξ) − μ(t)|/σ(t) > 3}} \
             (scan of ±12σ of the germ in 800 cells, crossings bisected); expected fraction: the \
             germ-density midpoint rule on the same cells. The interval is the 95 % Wilson interval \
             of the count.",
            p.phugoid_horizon_s, p.phugoid_dt_s
        ))
        .note(VARIANCE_NOTE)
        .note(note)
}

/// Fig 5-3: mean, σ and skewness of u under one mode over 0–40 s. The
/// dissertation draws all three on one "U (m/s)" axis; the skewness is
/// dimensionless, so it gets its own panel below the mean and σ.
fn fig_5_3(study: &ModalStudy, mode: usize, u: usize) -> anyhow::Result<Figure> {
    let (t40, m40) = study.long.window(mode, u, 40.0)?;
    let pick = |f: &dyn Fn(&StateMoments) -> f64| m40.iter().map(f).collect::<Vec<f64>>();
    let mut moments = mode_panel(mode, "U (m/s)", 40.0, Legend::LowerRight);
    moments.push(Series::line("Mean (m/s)", t40, &pick(&|s| s.mean)).color(0));
    moments.push(Series::line("σ (m/s)", t40, &pick(&|s| s.std_dev)).color(1));
    let mut skewness = Panel::new("Skewness", "Time (s)", "Skewness of u (–)")
        .x_range(0.0, 40.0)
        .legend(Legend::Hidden);
    skewness.push(
        Series::line(
            "Skewness (–)",
            t40,
            &pick(&|s| s.skewness.unwrap_or(f64::NAN)),
        )
        .color(2),
    );
    Ok(widened(
        Figure::grid(
            format!(
                "Mean, variance, and skewness of state under one mode of expanded system (u, mode {mode}; spread as σ; skewness on its own axis; {})",
                modal_initial_distribution(study)
            ),
            1,
            vec![moments, skewness],
        )
        .with_footnote(&study.note),
    ))
}

/// Fig 5-4: q under a short-period mode, mean ± 3σ over 0–1.4 s.
fn fig_5_4(study: &ModalStudy, mode: usize, q: usize) -> anyhow::Result<Figure> {
    let (t14, m14) = study.short.window(mode, q, 1.4)?;
    let mut panel = mode_panel(mode, "Q (deg/s)", 1.4, Legend::UpperRight);
    panel.series.extend(variance_bounds(t14, m14));
    Ok(modal_figure(
        "Example of initial uncertainty in expanded system modal analysis",
        &format!("q, mode {mode}, mean ± 3σ"),
        panel,
        &study.note,
    ))
}

/// Fig 5-5: the q bounds of two phugoid modes over 0–40 s.
fn fig_5_5(study: &ModalStudy, modes: &[usize], q: usize) -> anyhow::Result<Figure> {
    let mut panel = Panel::new("q bounds", "Time (s)", "Q Variance Bounds (deg/s)")
        .x_range(0.0, 40.0)
        .legend(Legend::UpperRight);
    for (k, &n) in modes.iter().enumerate() {
        let (t, m) = study.long.window(n, q, 40.0)?;
        let [_, upper, lower] = bounds_series("", "", t, m, k)
            .try_into()
            .map_err(|_| anyhow::anyhow!("bounds series: expected mean, upper and lower"))?;
        panel.push(Series {
            label: format!("Mode {n}"),
            ..upper
        });
        panel.push(lower);
    }
    Ok(modal_figure(
        "Example of variation in state uncertainty between modes of expanded system",
        &format!("q, mean ± 3σ, modes {modes:?}"),
        panel,
        &study.note,
    ))
}

/// Fig 5-6: θ mean and σ under two short-period modes over 0–1.4 s.
fn fig_5_6(study: &ModalStudy, modes: &[usize], theta: usize) -> anyhow::Result<Figure> {
    let mut panel = Panel::new("θ", "Time (s)", "Theta (deg)")
        .x_range(0.0, 1.4)
        .legend(Legend::UpperRight);
    for (k, &n) in modes.iter().enumerate() {
        let (t, m) = study.short.window(n, theta, 1.4)?;
        let mean: Vec<f64> = m.iter().map(|s| s.mean).collect();
        let sd: Vec<f64> = m.iter().map(|s| s.std_dev).collect();
        panel.push(Series::line(format!("Mode {n} − Mean"), t, &mean).color(k));
        panel.push(
            Series::line(format!("Mode {n} − σ"), t, &sd)
                .color(k)
                .dashed(),
        );
    }
    Ok(modal_figure(
        "Example of variation of means and variances between modes of expanded system",
        &format!("θ, modes {modes:?}; spread drawn as σ"),
        panel,
        &study.note,
    ))
}

/// The dissertation's y axes of Figs 6-18 (long window) and 6-19 (first
/// seconds), per channel u, α, q, θ.
const FIG_6_18_Y: [[f64; 2]; 4] = [[-3.0, 3.0], [-2.0, 5.0], [-40.0, 30.0], [-10.0, 15.0]];
const FIG_6_19_Y: [[f64; 2]; 4] = [[-2.0, 3.0], [-2.0, 5.0], [-40.0, 30.0], [-5.0, 15.0]];

/// Points per curve drawn in the example figures.
const FIGURE_POINTS: usize = 2000;

/// The Eq 6-41 example in one convention: the moments of u, α, q, θ at
/// every time.
struct ExampleRun<'a> {
    conv: &'a ConventionExpansion,
    moments: [Vec<StateMoments>; 4],
}

/// The Eq 6-41 example: Figs 6-18, 6-19 and their tables.
fn example(
    out: &mut Outputs,
    p: &PcSimulateParams,
    expansion: &PcExpansion,
    channels: &[Channel],
) -> anyhow::Result<()> {
    let note = expansion.provenance();
    let x0 = longitudinal_initial_state(&expansion.model, &p.initial_state)?;
    let grid = TimeGrid::to_horizon(p.example_dt_s, p.example_horizon_s)?;
    let runs = expansion
        .conventions()
        .map(|conv| {
            let (trajectory, _) = deterministic_start_moments(&conv.system, &x0, &grid)?;
            let moments = channel_moments(&conv.system, &trajectory, channels)?
                .try_into()
                .map_err(|_| anyhow::anyhow!("expected the channels u, α, q, θ"))?;
            Ok(ExampleRun { conv, moments })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    out.table(
        EXAMPLE_SIMULATION,
        example_table(&runs, &grid, p, expansion.u0_m_s, &note)?,
    );
    let times = grid.times_s();
    out.table(EXAMPLE_ENVELOPES, envelope_table(&runs, &times, p, &note));
    for (id, window, published) in [
        (FIG_6_18, p.example_horizon_s, FIG_6_18_Y),
        (FIG_6_19, p.example_window_s, FIG_6_19_Y),
    ] {
        out.figure(
            id,
            example_figure(&runs, &times, channels, window, published, &note),
        );
    }
    Ok(())
}

/// Mean and 3σ of u, α, q, θ at the listed times, both conventions.
fn example_table(
    runs: &[ExampleRun],
    grid: &TimeGrid,
    p: &PcSimulateParams,
    u0_m_s: f64,
    note: &str,
) -> anyhow::Result<Table> {
    let mut rows = Vec::new();
    for run in runs {
        for &t in &p.example_times_s {
            let k = grid.index_of(t).with_context(|| {
                format!(
                    "example_times_s: {t} s is not a multiple of example_dt_s within the horizon"
                )
            })?;
            let [u, alpha, q, theta] = run.moments.each_ref().map(|m| m[k]);
            rows.push(ExampleRow {
                convention: run.conv.convention.id().to_owned(),
                time_s: t,
                u_mean_m_s: u.mean,
                u_three_sigma_m_s: 3.0 * u.std_dev,
                alpha_mean_deg: alpha.mean,
                alpha_three_sigma_deg: 3.0 * alpha.std_dev,
                q_mean_deg_s: q.mean,
                q_three_sigma_deg_s: 3.0 * q.std_dev,
                theta_mean_deg: theta.mean,
                theta_three_sigma_deg: 3.0 * theta.std_dev,
            });
        }
    }
    let table = EXAMPLE_SIMULATION
        .table(
            "Eq 6-41 example simulation: mean and 3σ of u, α, q, θ",
            &rows,
        )
        .with_all_precision(Precision::Significant(4))
        .with_precision("convention", Precision::Plain)
        .with_precision("time_s", Precision::Plain)
        .note(format!(
            "Initial state Eq 6-41 (u, w, q, θ) = {:?} (m/s, m/s, rad/s, rad), known exactly; \
             α = w/U0 with U0 = {} m/s; angles in degrees.",
            p.initial_state, u0_m_s
        ))
        .note(VARIANCE_NOTE);
    Ok(runs
        .iter()
        .fold(table, |t, run| {
            t.note(format!("Expansion: {}.", run.conv.label))
        })
        .note(note))
}

/// Number of output times in the window 0…`window_s`.
fn in_window(times: &[f64], window_s: f64) -> usize {
    times.iter().take_while(|&&t| t <= window_s + 1e-9).count()
}

/// The extremes (min of mean − 3σ, max of mean + 3σ) of one channel.
fn envelope(moments: &[StateMoments]) -> (f64, f64) {
    let lo = moments
        .iter()
        .map(|s| s.mean - 3.0 * s.std_dev)
        .fold(f64::INFINITY, f64::min);
    let hi = moments
        .iter()
        .map(|s| s.mean + 3.0 * s.std_dev)
        .fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

/// The envelopes of u, α, q, θ over the long window and the first seconds,
/// both conventions.
fn envelope_table(runs: &[ExampleRun], times: &[f64], p: &PcSimulateParams, note: &str) -> Table {
    let mut rows = Vec::new();
    for window in [p.example_horizon_s, p.example_window_s] {
        let n = in_window(times, window);
        for run in runs {
            let [u, alpha, q, theta] = run.moments.each_ref().map(|m| envelope(&m[..n]));
            rows.push(EnvelopeRow {
                convention: run.conv.convention.id().to_owned(),
                window_s: window,
                u_min_m_s: u.0,
                u_max_m_s: u.1,
                alpha_min_deg: alpha.0,
                alpha_max_deg: alpha.1,
                q_min_deg_s: q.0,
                q_max_deg_s: q.1,
                theta_min_deg: theta.0,
                theta_max_deg: theta.1,
            });
        }
    }
    EXAMPLE_ENVELOPES
        .table(
            "Eq 6-41 example: envelope (min of mean − 3σ, max of mean + 3σ) per window",
            &rows,
        )
        .with_all_precision(Precision::Significant(4))
        .with_precision("convention", Precision::Plain)
        .with_precision("window_s", Precision::Plain)
        .note(format!(
            "Extremes over the output times every {} s of each window starting at 0 s.",
            p.example_dt_s
        ))
        .note(VARIANCE_NOTE)
        .note(note)
}

/// Figs 6-18 / 6-19: mean and bounds of u, α, q, θ over 0…`window` s in
/// both conventions, on the dissertation's axes `published` (widened where a
/// curve leaves them).
fn example_figure(
    runs: &[ExampleRun],
    times: &[f64],
    channels: &[Channel],
    window: f64,
    published: [[f64; 2]; 4],
    note: &str,
) -> Figure {
    let n = in_window(times, window);
    let stride = n.div_ceil(FIGURE_POINTS).max(1);
    let picked: Vec<usize> = (0..n).step_by(stride).collect();
    let t: Vec<f64> = picked.iter().map(|&k| times[k]).collect();
    let panels = channels
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut series = Vec::new();
            for (k, run) in runs.iter().enumerate() {
                let m: Vec<StateMoments> = picked.iter().map(|&j| run.moments[i][j]).collect();
                let name = run.conv.convention.short_label();
                series.extend(bounds_series(
                    &format!("{name}: mean"),
                    &format!("{name}: mean ± 3σ"),
                    &t,
                    &m,
                    k,
                ));
            }
            let y = covering_range(published[i], &series, Coordinate::Y);
            let mut panel = channel_panel(i, c, window).y_range(y[0], y[1]);
            panel.series.extend(series);
            panel
        })
        .collect();
    Figure::grid(
        format!(
            "Mean and variance bounds of all states for example simulation (Eq 6-41, \
             0–{window} s; {SIGMA_SHORT}; the dissertation's axes, widened where a curve \
             leaves them)"
        ),
        2,
        panels,
    )
    .with_footnote(note)
}

/// Sec 6.5.7: the standard expansion with the wider intensity distribution —
/// its eigenvalues beside the σ = 1 % ones (Fig 6-20), its stable phugoid
/// modes (Fig 6-21) and its mode list.
fn wide_distribution(
    out: &mut Outputs,
    p: &PcSimulateParams,
    study: &ModalStudy,
) -> anyhow::Result<()> {
    let expansion = study.expansion;
    let wide = expansion.settings.expansion(
        &expansion.model.model,
        Convention::Standard,
        p.wide_intensity_std_pct,
        expansion.settings.order,
        expansion.settings.normalization,
    )?;
    let wide_clusters = longitudinal_clusters(&expansion.model, &wide.system)?;
    out.figure(
        FIG_6_20,
        wide_eigenvalue_figure(
            &expansion.standard,
            &study.clusters,
            &wide,
            &wide_clusters,
            &study.note,
        ),
    );
    let wide_long = ModalResponses::new(&wide, &wide_clusters, study.long.grid, study.channels)?;
    out.figure(
        FIG_6_21,
        stable_phugoid_figure(
            &wide,
            &wide_clusters,
            &wide_long,
            study.channels,
            &study.note,
        )?,
    );
    out.table(
        WIDE_DISTRIBUTION_MODES,
        modes_table(
            WIDE_DISTRIBUTION_MODES,
            expansion,
            &wide,
            &wide_clusters,
            &expansion_notes(expansion, &wide),
        ),
    );
    Ok(())
}

/// The dissertation's axes of Fig 6-20: short period, phugoid (x, y).
const FIG_6_20_AXES: [([f64; 2], [f64; 2]); 2] =
    [([-4.5, -3.0], [-15.0, 15.0]), ([-0.6, 0.6], [-1.0, 1.0])];

/// Fig 6-20: the expanded eigenvalues for σ = 1 % and the wider σ.
fn wide_eigenvalue_figure(
    standard: &ConventionExpansion,
    clusters: &ModalClusters,
    wide: &ConventionExpansion,
    wide_clusters: &ModalClusters,
    note: &str,
) -> Figure {
    let panels = CLUSTER_NAMES
        .iter()
        .enumerate()
        .map(|(c, name)| {
            let series = [(standard, clusters), (wide, wide_clusters)]
                .into_iter()
                .enumerate()
                .map(|(k, (conv, cl))| {
                    cluster_eigenvalue_markers(
                        cl,
                        c,
                        format!("Std Dev = {}", conv.intensity_std_pct),
                        k,
                    )
                })
                .collect();
            eigenvalue_panel(
                name.replace('_', " "),
                FIG_6_20_AXES[c],
                if c == 0 {
                    Legend::LowerRight
                } else {
                    Legend::UpperRight
                },
                series,
            )
        })
        .collect();
    Figure::grid(
        format!(
            "Eigenvalues of expanded system using two distributions of turbulence intensity \
             (standard expansion, σ = {} % and {} %; the dissertation's axes, widened where \
             eigenvalues leave them)",
            standard.intensity_std_pct, wide.intensity_std_pct
        ),
        2,
        panels,
    )
    .with_footnote(note)
}

/// Fig 6-21: mean and bounds under every stable phugoid mode of the wider
/// distribution.
fn stable_phugoid_figure(
    wide: &ConventionExpansion,
    clusters: &ModalClusters,
    responses: &ModalResponses,
    channels: &[Channel],
    note: &str,
) -> anyhow::Result<Figure> {
    let phugoid: Vec<_> = clusters.in_cluster(PHUGOID).collect();
    let stable: Vec<usize> = phugoid
        .iter()
        .filter(|m| m.eigenvalue.re < 0.0 && m.eigenvalue.im > 0.0)
        .map(|m| m.number)
        .collect();
    let figure = bounds_grid(
        responses,
        &stable,
        channels,
        modal_caption(
            "Mean and variance bounds of longitudinal states for all stable phugoid modes, given a \
             wider distribution of turbulence intensity",
            &format!(
                "σ = {} %: {} of {} phugoid modes stable",
                wide.intensity_std_pct,
                stable.len(),
                phugoid.len()
            ),
        ),
        note,
    )?;
    // The dissertation shows five: one of its six phugoid pairs leaves for the
    // real axis at the wider σ (Fig 6-20); ours does not, so every stable mode
    // is drawn and the count is said, not forced.
    Ok(figure.comparing(format!(
        "The dissertation shows 5 stable phugoid modes; ours has {} of {}: no phugoid pair \
         reaches the real axis at σ = {} % (Fig 6-20).",
        stable.len(),
        phugoid.len(),
        wide.intensity_std_pct
    )))
}
