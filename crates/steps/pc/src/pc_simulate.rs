//! Step `pc_simulate`: simulations of the expanded system — single modes
//! excited (Figs 6-14…6-17 and the Chapter 5 examples, Figs 5-1…5-6, here on
//! the GenMAV model), the Eq 6-41 example (Figs 6-18, 6-19) for the standard
//! and the as-published expansion, and the wider intensity distribution
//! σ = 2 % (Figs 6-20, 6-21).

use crate::channels::{channel_moments, longitudinal_initial_state, Channel};
use crate::expansion::{
    expansion_input, Convention, ConventionExpansion, PcExpansion, EQ_6_41_INITIAL_STATE,
    SIGMA_SHORT, VARIANCE_NOTE,
};
use crate::figures::{
    bounds_series, cluster_eigenvalue_markers, covering_range, widened, Coordinate,
};
use crate::modes::{expansion_notes, longitudinal_clusters, modes_table, CLUSTER_NAMES};
use crate::reference::deterministic_start_moments;
use anyhow::Context;
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::linsys::Vector;
use mavpc_numerics::polychaos::density::sample_germ;
use mavpc_numerics::polychaos::modes::ModalClusters;
use mavpc_numerics::polychaos::simulate::propagate;
use mavpc_numerics::polychaos::{simulate_expanded, InputHistory, StateMoments, TimeGrid};
use mavpc_render::figures::{Figure, Legend, Panel, Series};
use mavpc_render::tables::{Cell, Precision, Table};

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
        /// Monte Carlo runs overlaid in Fig 5-2.
        fig_5_2_runs: usize = 100, unit "1";
        /// Seed of the Fig 5-2 runs (one ChaCha8 stream per run).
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

const MODAL_FIGURES: [(&str, &str); 12] = [
    ("fig_5_1", "u under one mode, mean ± 3σ"),
    (
        "fig_5_2",
        "Fig 5-1 overlaid on Monte Carlo runs of the parametric model",
    ),
    ("fig_5_3", "mean, σ and skewness of u under one mode"),
    (
        "fig_5_4",
        "q under a short-period mode: initial uncertainty",
    ),
    ("fig_5_5", "q bounds under two phugoid modes"),
    ("fig_5_6", "θ mean and σ under two short-period modes"),
    (
        "fig_6_14",
        "mean of all four states for one short period mode",
    ),
    (
        "fig_6_15",
        "mean and bounds of the states for all short period modes",
    ),
    ("fig_6_16", "mean of all four states for one phugoid mode"),
    (
        "fig_6_17",
        "mean and bounds of the states for all phugoid modes",
    ),
    (
        "fig_6_20",
        "expanded eigenvalues for σ = 1 % and the wider σ",
    ),
    (
        "fig_6_21",
        "mean and bounds under the stable phugoid modes of the wider σ",
    ),
];

impl Step for PcSimulate {
    type Params = PcSimulateParams;
    const KIND: &'static str = "pc_simulate";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "PC simulations (Sec 5.4.2, 6.5.4-6.5.7): modal responses, Eq 6-41 example, σ = 2 %, Figs 5-1…5-6, 6-14…6-21";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            "expansion",
            "the `expansion` artifact of pc_expand",
        )]
    }

    fn outputs(_: &PcSimulateParams) -> Vec<OutputSpec> {
        let mut out: Vec<OutputSpec> = MODAL_FIGURES
            .iter()
            .map(|(id, doc)| OutputSpec::figure(id, *doc))
            .collect();
        out.push(OutputSpec::figure(
            "fig_6_18",
            "Eq 6-41 example, mean ± 3σ of u, α, q, θ over the long window",
        ));
        out.push(OutputSpec::figure(
            "fig_6_19",
            "Eq 6-41 example, the first seconds",
        ));
        out.push(OutputSpec::table(
            "ch5_monte_carlo_runs",
            "Fig 5-2: how many Monte Carlo runs leave the mean ± 3σ bounds",
        ));
        out.push(OutputSpec::table(
            "ch6_example_simulation",
            "Eq 6-41 example: mean and 3σ of u, α, q, θ at selected times, both conventions",
        ));
        out.push(OutputSpec::table(
            "ch6_example_envelopes",
            "Eq 6-41 example: extremes of mean ± 3σ per window, both conventions",
        ));
        out.push(OutputSpec::table(
            "ch6_wide_distribution_modes",
            "modes of the expansion with the wider intensity distribution",
        ));
        out
    }

    fn run(p: &PcSimulateParams, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs> {
        let expansion = expansion_input(inputs)?;
        let channels = expansion.channels()?;
        let note = expansion.provenance();
        let standard = &expansion.standard;
        let clusters = longitudinal_clusters(&expansion.model, &standard.system)?;
        let short_grid = TimeGrid::to_horizon(p.short_period_dt_s, p.short_period_horizon_s)?;
        let long_grid = TimeGrid::to_horizon(p.phugoid_dt_s, p.phugoid_horizon_s)?;
        ctx.set_work(4, "simulation groups");
        let short = ModalResponses::new(standard, &clusters, &short_grid, &channels)?;
        let long = ModalResponses::new(standard, &clusters, &long_grid, &channels)?;
        ctx.advance(1);

        let mut out = Outputs::new();
        out.figure(
            "fig_6_14",
            mean_figure(
                &short,
                p.short_period_mode,
                "short period",
                &channels,
                &note,
            )?,
        );
        out.figure(
            "fig_6_15",
            cluster_bounds_figure(
                &short,
                &clusters,
                0,
                &channels,
                standard,
                &note,
                "short period",
            )?,
        );
        out.figure(
            "fig_6_16",
            mean_figure(&long, p.phugoid_mode, "phugoid", &channels, &note)?,
        );
        out.figure(
            "fig_6_17",
            cluster_bounds_figure(&long, &clusters, 1, &channels, standard, &note, "phugoid")?,
        );
        chapter_5_figures(&mut out, p, &expansion, &clusters, &short, &long, &channels)?;
        ctx.advance(1);

        example(&mut out, p, &expansion, &channels)?;
        ctx.advance(1);

        let wide = expansion.settings.expansion(
            &expansion.model.model,
            Convention::Standard,
            p.wide_intensity_std_pct,
            expansion.settings.order,
            expansion.settings.normalization,
        )?;
        let wide_clusters = longitudinal_clusters(&expansion.model, &wide.system)?;
        out.figure(
            "fig_6_20",
            wide_eigenvalue_figure(standard, &clusters, &wide, &wide_clusters, &note),
        );
        let wide_long = ModalResponses::new(&wide, &wide_clusters, &long_grid, &channels)?;
        out.figure(
            "fig_6_21",
            stable_phugoid_figure(&wide, &wide_clusters, &wide_long, &channels, &note)?,
        );
        out.table(
            "ch6_wide_distribution_modes",
            modes_table(
                &expansion,
                &wide,
                &wide_clusters,
                &expansion_notes(&expansion, &wide),
            ),
        );
        ctx.advance(1);
        Ok(out)
    }
}

/// The response of every expanded mode excited alone (initial state the
/// real part of its unit-norm eigenvector): moments of each channel.
struct ModalResponses {
    times_s: Vec<f64>,
    /// Per mode number − 1, per channel, per time.
    moments: Vec<Vec<Vec<StateMoments>>>,
}

impl ModalResponses {
    fn new(
        conv: &ConventionExpansion,
        clusters: &ModalClusters,
        grid: &TimeGrid,
        channels: &[Channel],
    ) -> anyhow::Result<Self> {
        let moments = clusters
            .modes
            .iter()
            .map(|m| {
                let trajectory =
                    simulate_expanded(&conv.system, &m.initial_state(), grid, &InputHistory::Zero)
                        .with_context(|| format!("simulating mode {}", m.number))?;
                channel_moments(&conv.system, &trajectory, channels)
            })
            .collect::<anyhow::Result<Vec<_>>>()?;
        Ok(Self {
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

/// A modal figure's caption: the dissertation's title, what is shown, and
/// how the mode is excited (alone, from the real part of its eigenvector of
/// unit 2-norm in the model's units, so that the response is Re(v e^{λt})
/// and its scale is arbitrary) and σ computed.
fn modal_caption(title: &str, detail: &str) -> String {
    format!("{title} ({detail}; x(0) = Re v, v the unit-norm eigenvector; {SIGMA_SHORT})")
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
    let mut panel = Panel::new(format!("Mode {mode}"), "Time (s)", "")
        .x_range(0.0, horizon)
        .legend(Legend::LowerRight);
    for (i, c) in channels.iter().enumerate() {
        let (t, m) = responses.window(mode, i, horizon)?;
        let mean: Vec<f64> = m.iter().map(|s| s.mean).collect();
        panel.push(Series::line(c.label, t, &mean).color(i));
    }
    Ok(widened(
        Figure::single(
            modal_caption(
                &format!("Mean values of all 4 states for one {kind} mode"),
                &format!("mode {mode}, standard expansion"),
            ),
            panel,
        )
        .with_footnote(note),
    ))
}

/// Figs 6-15, 6-17: mean and bounds of every channel for every mode of a
/// cluster.
fn cluster_bounds_figure(
    responses: &ModalResponses,
    clusters: &ModalClusters,
    cluster: usize,
    channels: &[Channel],
    conv: &ConventionExpansion,
    note: &str,
    kind: &str,
) -> anyhow::Result<Figure> {
    let numbers: Vec<usize> = clusters.in_cluster(cluster).map(|m| m.number).collect();
    bounds_grid(
        responses,
        &numbers,
        channels,
        modal_caption(
            &format!(
                "Mean and variance bounds of longitudinal states for all {} {kind} modes",
                numbers.len()
            ),
            &format!(
                "solid: mean, dashed: mean ± 3σ; {}",
                conv.convention.short_label()
            ),
        ),
        note,
    )
}

/// Four panels (one per channel), mean and bounds of each listed mode.
fn bounds_grid(
    responses: &ModalResponses,
    numbers: &[usize],
    channels: &[Channel],
    caption: String,
    note: &str,
) -> anyhow::Result<Figure> {
    let horizon = responses.horizon();
    let mut panels = Vec::new();
    for (i, c) in channels.iter().enumerate() {
        let mut panel = Panel::new(c.label, "Time (s)", c.label)
            .x_range(0.0, horizon)
            .legend(if i == 0 {
                Legend::UpperRight
            } else {
                Legend::Hidden
            });
        for (k, &number) in numbers.iter().enumerate() {
            let (t, m) = responses.window(number, i, horizon)?;
            for s in bounds_series(&format!("mode {number}"), "", t, m, k) {
                panel.push(s);
            }
        }
        panels.push(panel);
    }
    Ok(Figure::grid(caption, 2, panels).with_footnote(note))
}

/// Index of channel `name`.
fn channel(channels: &[Channel], name: &str) -> usize {
    channels.iter().position(|c| c.name == name).unwrap_or(0)
}

/// Figs 5-1…5-6 and the Fig 5-2 Monte Carlo count.
fn chapter_5_figures(
    out: &mut Outputs,
    p: &PcSimulateParams,
    expansion: &PcExpansion,
    clusters: &ModalClusters,
    short: &ModalResponses,
    long: &ModalResponses,
    channels: &[Channel],
) -> anyhow::Result<()> {
    let note = expansion.provenance();
    let (u, q, theta) = (
        channel(channels, "u"),
        channel(channels, "q"),
        channel(channels, "theta"),
    );
    let mode = p.fig_5_1_mode;
    let (t, m) = long.window(mode, u, 60.0)?;
    let bounds = bounds_series("Mean", "Variance Bounds (mean ± 3σ)", t, m, 0);
    let mut fig_5_1 = Panel::new(format!("Mode {mode}"), "Time (s)", "U (m/s)")
        .x_range(0.0, 60.0)
        .legend(Legend::LowerRight);
    for s in bounds.iter().cloned() {
        fig_5_1.push(s);
    }
    out.figure(
        "fig_5_1",
        widened(
            Figure::single(
                modal_caption(
                    "Example of time evolution of mean and variance bounds",
                    &format!("u, mode {mode} of the GenMAV expansion, mean ± 3σ"),
                ),
                fig_5_1,
            )
            .with_footnote(note.clone()),
        ),
    );

    let runs = monte_carlo_runs(
        expansion,
        clusters,
        mode,
        &long_grid_of(long)?,
        &channels[u],
        p,
    )?;
    let (outside, peak_fraction, sample_fraction) = count_outside(&runs, m);
    let mut fig_5_2 = Panel::new(format!("Mode {mode}"), "Time (s)", "U (m/s)")
        .x_range(0.0, 60.0)
        .legend(Legend::LowerRight);
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for run in &runs {
        xs.extend_from_slice(t);
        xs.push(f64::NAN);
        ys.extend_from_slice(&run[..t.len()]);
        ys.push(f64::NAN);
    }
    fig_5_2.push(Series::line("MC Runs", &xs, &ys).color(7));
    for s in bounds {
        fig_5_2.push(s);
    }
    out.figure(
        "fig_5_2",
        widened(
            Figure::single(
                modal_caption(
                    "Comparison of mean and variance bounds to Monte Carlo runs",
                    &format!(
                        "u, mode {mode}; {} frozen-model runs, {outside} leave the bounds",
                        runs.len()
                    ),
                ),
                fig_5_2,
            )
            .with_footnote(note.clone()),
        ),
    );
    let mut runs_table = Table::new(
        "Monte Carlo runs of Fig 5-2 outside the mean ± 3σ bounds",
        &[
            "mode",
            "runs",
            "runs_outside_bounds",
            "max_fraction_outside_at_one_time",
            "fraction_of_samples_outside",
            "seed",
        ],
    )
    .with_precision("max_fraction_outside_at_one_time", Precision::Significant(3))
    .with_precision("fraction_of_samples_outside", Precision::Significant(3))
    .note(format!(
        "u over 0–{} s every {} s. A run counts as outside if it leaves mean ± 3σ at any output \
         time; samples: all (run, output time) pairs (0.27 % for a Gaussian state). Under one \
         expanded mode the PC solution is a fixed random shape times one deterministic \
         oscillation, so its σ vanishes at every zero crossing of the mean while the exact \
         frozen solutions, each at its own frequency, do not. Each run: one germ sample ξ (seeded ChaCha8, one stream per run), the model frozen \
         at Ĩ = c + s·ξ, initial state Σ_k v_k φ_k(ξ) from the mode's coefficients, exact \
         propagation.",
        p.phugoid_horizon_s, p.phugoid_dt_s
    ))
    .note(VARIANCE_NOTE)
    .note(note.clone());
    runs_table.push(vec![
        mode.into(),
        runs.len().into(),
        outside.into(),
        peak_fraction.into(),
        sample_fraction.into(),
        (p.fig_5_2_seed as f64).into(),
    ]);
    out.table("ch5_monte_carlo_runs", runs_table);

    let (t40, m40) = long.window(mode, u, 40.0)?;
    let mut fig_5_3 = Panel::new(format!("Mode {mode}"), "Time (s)", "U (m/s)")
        .x_range(0.0, 40.0)
        .legend(Legend::LowerRight);
    let pick = |f: &dyn Fn(&StateMoments) -> f64| m40.iter().map(f).collect::<Vec<f64>>();
    fig_5_3.push(Series::line("Mean (m/s)", t40, &pick(&|s| s.mean)).color(0));
    fig_5_3.push(Series::line("σ (m/s)", t40, &pick(&|s| s.std_dev)).color(1));
    fig_5_3.push(
        Series::line(
            "Skewness (–)",
            t40,
            &pick(&|s| s.skewness.unwrap_or(f64::NAN)),
        )
        .color(2),
    );
    out.figure(
        "fig_5_3",
        widened(
            Figure::single(
                modal_caption(
                    "Mean, variance, and skewness of state under one mode of expanded system",
                    &format!("u, mode {mode}; spread drawn as σ"),
                ),
                fig_5_3,
            )
            .with_footnote(note.clone()),
        ),
    );

    let mode4 = p.fig_5_4_mode;
    let (t14, m14) = short.window(mode4, q, 1.4)?;
    let mut fig_5_4 = Panel::new(format!("Mode {mode4}"), "Time (s)", "Q (deg/s)")
        .x_range(0.0, 1.4)
        .legend(Legend::UpperRight);
    for s in bounds_series("Mean", "Variance Bounds (mean ± 3σ)", t14, m14, 0) {
        fig_5_4.push(s);
    }
    out.figure(
        "fig_5_4",
        widened(
            Figure::single(
                modal_caption(
                    "Example of initial uncertainty in expanded system modal analysis",
                    &format!("q, mode {mode4}, mean ± 3σ"),
                ),
                fig_5_4,
            )
            .with_footnote(note.clone()),
        ),
    );

    let mut fig_5_5 = Panel::new("q bounds", "Time (s)", "Q Variance Bounds (deg/s)")
        .x_range(0.0, 40.0)
        .legend(Legend::UpperRight);
    for (k, &n) in p.fig_5_5_modes.iter().enumerate() {
        let (t, m) = long.window(n, q, 40.0)?;
        let [_, upper, lower] = bounds_series("", "", t, m, k)
            .try_into()
            .map_err(|_| anyhow::anyhow!("bounds series: expected mean, upper and lower"))?;
        fig_5_5.push(Series {
            label: format!("Mode {n}"),
            ..upper
        });
        fig_5_5.push(lower);
    }
    out.figure(
        "fig_5_5",
        widened(
            Figure::single(
                modal_caption(
                    "Example of variation in state uncertainty between modes of expanded system",
                    &format!("q, mean ± 3σ, modes {:?}", p.fig_5_5_modes),
                ),
                fig_5_5,
            )
            .with_footnote(note.clone()),
        ),
    );

    let mut fig_5_6 = Panel::new("θ", "Time (s)", "Theta (deg)")
        .x_range(0.0, 1.4)
        .legend(Legend::UpperRight);
    for (k, &n) in p.fig_5_6_modes.iter().enumerate() {
        let (t, m) = short.window(n, theta, 1.4)?;
        let mean: Vec<f64> = m.iter().map(|s| s.mean).collect();
        let sd: Vec<f64> = m.iter().map(|s| s.std_dev).collect();
        fig_5_6.push(Series::line(format!("Mode {n} − Mean"), t, &mean).color(k));
        fig_5_6.push(
            Series::line(format!("Mode {n} − σ"), t, &sd)
                .color(k)
                .dashed(),
        );
    }
    out.figure(
        "fig_5_6",
        widened(
            Figure::single(
                modal_caption(
                    "Example of variation of means and variances between modes of expanded system",
                    &format!("θ, modes {:?}; spread drawn as σ", p.fig_5_6_modes),
                ),
                fig_5_6,
            )
            .with_footnote(note),
        ),
    );
    Ok(())
}

fn long_grid_of(responses: &ModalResponses) -> anyhow::Result<TimeGrid> {
    let t = &responses.times_s;
    anyhow::ensure!(
        t.len() >= 2,
        "modal responses need at least two output times"
    );
    Ok(TimeGrid::new(t[1] - t[0], t.len() - 1)?)
}

/// Fig 5-2: u of `runs` frozen-parameter simulations from the modal
/// initial state evaluated at sampled germ values.
fn monte_carlo_runs(
    expansion: &PcExpansion,
    clusters: &ModalClusters,
    mode: usize,
    grid: &TimeGrid,
    u: &Channel,
    p: &PcSimulateParams,
) -> anyhow::Result<Vec<Vec<f64>>> {
    let system = &expansion.standard.system;
    let (n, terms) = (system.n_physical_states(), system.n_terms());
    let coefficients = clusters.mode(mode)?.initial_state();
    let family = expansion.settings.family;
    sample_germ(family, p.fig_5_2_runs, p.fig_5_2_seed)?
        .into_iter()
        .map(|xi| {
            let phi = system.basis.evaluate(xi);
            let x0 = Vector::from_fn(n, |i, _| {
                (0..terms)
                    .map(|k| coefficients[i * terms + k] * phi[k])
                    .sum()
            });
            let frozen = expansion.model.model.at(system.parameter.value(xi));
            let mut u_values = Vec::with_capacity(grid.n_steps + 1);
            propagate(&frozen, &x0, grid, &InputHistory::Zero, |_, x| {
                u_values.push(u.weights.iter().zip(x.iter()).map(|(w, v)| w * v).sum())
            })?;
            Ok(u_values)
        })
        .collect()
}

/// Runs that leave mean ± 3σ at any time, the largest fraction of runs
/// outside at one time, and the fraction of all (run, time) samples outside.
fn count_outside(runs: &[Vec<f64>], moments: &[StateMoments]) -> (usize, f64, f64) {
    let outside_at = |run: &[f64], k: usize| {
        let m = &moments[k];
        (run[k] - m.mean).abs() > 3.0 * m.std_dev
    };
    let n = moments.len();
    let count = runs
        .iter()
        .filter(|r| (0..n).any(|k| outside_at(r, k)))
        .count();
    let per_time: Vec<usize> = (0..n)
        .map(|k| runs.iter().filter(|r| outside_at(r, k)).count())
        .collect();
    let peak = per_time.iter().copied().max().unwrap_or(0);
    let total: usize = per_time.iter().sum();
    let runs_count = runs.len().max(1) as f64;
    (
        count,
        peak as f64 / runs_count,
        total as f64 / (runs_count * n.max(1) as f64),
    )
}

/// The dissertation's y axes of Figs 6-18 (long window) and 6-19 (first
/// seconds), per channel u, α, q, θ.
const FIG_6_18_Y: [[f64; 2]; 4] = [[-3.0, 3.0], [-2.0, 5.0], [-40.0, 30.0], [-10.0, 15.0]];
const FIG_6_19_Y: [[f64; 2]; 4] = [[-2.0, 3.0], [-2.0, 5.0], [-40.0, 30.0], [-5.0, 15.0]];

/// Points per curve drawn in the example figures.
const FIGURE_POINTS: usize = 2000;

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
    let times = grid.times_s();
    let mut runs: Vec<(&ConventionExpansion, Vec<Vec<StateMoments>>)> = Vec::new();
    for conv in expansion.conventions() {
        let (trajectory, _) = deterministic_start_moments(&conv.system, &x0, &grid)?;
        runs.push((conv, channel_moments(&conv.system, &trajectory, channels)?));
    }

    let mut table = Table::new(
        "Eq 6-41 example simulation: mean and 3σ of u, α, q, θ",
        &[
            "convention",
            "time_s",
            "u_mean_m_s",
            "u_three_sigma_m_s",
            "alpha_mean_deg",
            "alpha_three_sigma_deg",
            "q_mean_deg_s",
            "q_three_sigma_deg_s",
            "theta_mean_deg",
            "theta_three_sigma_deg",
        ],
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("convention", Precision::Plain)
    .with_precision("time_s", Precision::Plain);
    for (conv, moments) in &runs {
        for &t in &p.example_times_s {
            let k = grid.index_of(t).with_context(|| {
                format!(
                    "example_times_s: {t} s is not a multiple of example_dt_s within the horizon"
                )
            })?;
            let mut row: Vec<Cell> = vec![conv.convention.id().into(), t.into()];
            for m in moments {
                row.push(m[k].mean.into());
                row.push((3.0 * m[k].std_dev).into());
            }
            table.push(row);
        }
    }
    let labels: Vec<String> = runs.iter().map(|(c, _)| c.label.clone()).collect();
    let mut table = table
        .note(format!(
            "Initial state Eq 6-41 (u, w, q, θ) = {:?} (m/s, m/s, rad/s, rad), known exactly; \
             α = w/U0 with U0 = {} m/s; angles in degrees.",
            p.initial_state, expansion.u0_m_s
        ))
        .note(VARIANCE_NOTE);
    for l in &labels {
        table = table.note(format!("Expansion: {l}."));
    }
    out.table("ch6_example_simulation", table.note(note.clone()));

    let mut envelopes = Table::new(
        "Eq 6-41 example: envelope (min of mean − 3σ, max of mean + 3σ) per window",
        &[
            "convention",
            "window_s",
            "u_min_m_s",
            "u_max_m_s",
            "alpha_min_deg",
            "alpha_max_deg",
            "q_min_deg_s",
            "q_max_deg_s",
            "theta_min_deg",
            "theta_max_deg",
        ],
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("convention", Precision::Plain)
    .with_precision("window_s", Precision::Plain);
    for window in [p.example_horizon_s, p.example_window_s] {
        let n = times.iter().take_while(|&&t| t <= window + 1e-9).count();
        for (conv, moments) in &runs {
            let mut row: Vec<Cell> = vec![conv.convention.id().into(), window.into()];
            for m in moments {
                let lo = m[..n]
                    .iter()
                    .map(|s| s.mean - 3.0 * s.std_dev)
                    .fold(f64::INFINITY, f64::min);
                let hi = m[..n]
                    .iter()
                    .map(|s| s.mean + 3.0 * s.std_dev)
                    .fold(f64::NEG_INFINITY, f64::max);
                row.push(lo.into());
                row.push(hi.into());
            }
            envelopes.push(row);
        }
    }
    out.table(
        "ch6_example_envelopes",
        envelopes
            .note(format!(
                "Extremes over the output times every {} s of each window starting at 0 s.",
                p.example_dt_s
            ))
            .note(VARIANCE_NOTE)
            .note(note.clone()),
    );

    for (id, window, published) in [
        ("fig_6_18", p.example_horizon_s, FIG_6_18_Y),
        ("fig_6_19", p.example_window_s, FIG_6_19_Y),
    ] {
        let n = times.iter().take_while(|&&t| t <= window + 1e-9).count();
        let stride = n.div_ceil(FIGURE_POINTS).max(1);
        let picked: Vec<usize> = (0..n).step_by(stride).collect();
        let t: Vec<f64> = picked.iter().map(|&k| times[k]).collect();
        let mut panels = Vec::new();
        for (i, c) in channels.iter().enumerate() {
            let mut series = Vec::new();
            for (k, (conv, moments)) in runs.iter().enumerate() {
                let m: Vec<StateMoments> = picked.iter().map(|&j| moments[i][j]).collect();
                let name = conv.convention.short_label();
                series.extend(bounds_series(
                    &format!("{name}: mean"),
                    &format!("{name}: mean ± 3σ"),
                    &t,
                    &m,
                    k,
                ));
            }
            let y = covering_range(published[i], &series, Coordinate::Y);
            let mut panel = Panel::new(c.label, "Time (s)", c.label)
                .x_range(0.0, window)
                .y_range(y[0], y[1])
                .legend(if i == 0 {
                    Legend::UpperRight
                } else {
                    Legend::Hidden
                });
            for s in series {
                panel.push(s);
            }
            panels.push(panel);
        }
        out.figure(
            id,
            Figure::grid(
                format!(
                    "Mean and variance bounds of all states for example simulation (Eq 6-41, \
                     0–{window} s; {SIGMA_SHORT}; the dissertation's axes, widened where a curve \
                     leaves them)"
                ),
                2,
                panels,
            )
            .with_footnote(note.clone()),
        );
    }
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
    let mut panels = Vec::new();
    for (c, name) in CLUSTER_NAMES.iter().enumerate() {
        let mut series = Vec::new();
        for (k, (conv, cl)) in [(standard, clusters), (wide, wide_clusters)]
            .into_iter()
            .enumerate()
        {
            series.push(cluster_eigenvalue_markers(
                cl,
                c,
                format!("Std Dev = {}", conv.intensity_std_pct),
                k,
            ));
        }
        let (px, py) = FIG_6_20_AXES[c];
        let x = covering_range(px, &series, Coordinate::X);
        let y = covering_range(py, &series, Coordinate::Y);
        let mut panel = Panel::new(name.replace('_', " "), "Real Axis", "Imaginary Axis")
            .x_range(x[0], x[1])
            .y_range(y[0], y[1])
            .legend(if c == 0 {
                Legend::LowerRight
            } else {
                Legend::UpperRight
            });
        for s in series {
            panel.push(s);
        }
        panels.push(panel);
    }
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
    let phugoid: Vec<_> = clusters.in_cluster(1).collect();
    let stable: Vec<usize> = phugoid
        .iter()
        .filter(|m| m.eigenvalue.re < 0.0 && m.eigenvalue.im > 0.0)
        .map(|m| m.number)
        .collect();
    bounds_grid(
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
    )
}
