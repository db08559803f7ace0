//! Step `genmav_turbulence_mc`: the Case (1967) machinery turned on the
//! dissertation's GenMAV model parametric in turbulence intensity (Eq 6-40,
//! ẋ = (A0 + Ĩ A1)x, Ĩ = I − 3.5 %):
//!
//! 1. a time-domain Monte Carlo with the intensity of each trajectory drawn
//!    from the polynomial-chaos step's distribution (Ĩ ~ N(0, σ_I²), σ_I = 1 %
//!    as in §6.5, 2 % as in §6.5.7) from the Eq 6-41 initial condition,
//!    propagated exactly, its mean and σ with 95 % intervals against the
//!    Hermite PC mean and σ. The PC reference is computed here with
//!    `mavpc_numerics::polychaos` (Galerkin projection, exact propagation), not read
//!    from the PC step, so the check does not depend on that step's settings;
//! 2. the future work of the dissertation's §9.2: Dryden gusts drive the
//!    model while a moving average of their intensity (Case's Appendix D
//!    circuit) schedules it, against the same run with the intensity frozen
//!    at its nominal value, for several averaging times.

use mavpc_aero::models::ModelArtifact;
use mavpc_aero::parametric_mc::{
    compare_with_reference, gaussian_parameter_samples, monte_carlo_parametric,
    scheduled_intensity_run, MonteCarloMoments, ScheduledConfig, ScheduledResult,
};
use mavpc_engine::{FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId};
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Vector};
use mavpc_numerics::polychaos::{
    expand, initial, simulate_expanded, statistics, Basis, Family, InputHistory, Normalization,
    RandomParameter, StateMoments, TimeGrid,
};
use mavpc_numerics::turbulence::DrydenTurbulence;
use mavpc_render::figures::{format_number, Figure, Legend, Panel, Series, SeriesKind};
use mavpc_render::tables::{Precision, Table};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `genmav_turbulence_mc`.
    pub struct GenmavTurbulenceMcParams {
        /// Standard deviations σ_I of the turbulence intensity, one Monte Carlo
        /// each (§6.5: 1 %; §6.5.7: 2 %). The first is drawn in the figure.
        intensity_sd_pct: Vec<f64> = vec![1.0, 2.0], unit "%";
        /// Trajectories per Monte Carlo.
        samples: usize = 2000, unit "trajectories";
        /// Base seed (one ChaCha8 stream per trajectory; the Dryden example
        /// uses seed + 1).
        seed: u64 = 2012, unit "";
        /// Initial state (u, w, q, θ), exactly known (Eq 6-41).
        initial_state: Vec<f64> = vec![2.0, 1.0, -0.2, 0.1], unit "m/s, m/s, rad/s, rad";
        /// Simulated time (the dissertation's Figs 6-14…6-21 span 100 s).
        horizon_s: f64 = 100.0, unit "s";
        /// Output step of the Monte Carlo and PC trajectories (both exact at
        /// the grid times).
        step_s: f64 = 0.1, unit "s";
        /// Hermite PC order of the reference (the dissertation uses 5).
        pc_order: usize = 5, unit "1";
        /// Times listed in the comparison table.
        table_times_s: Vec<f64> = vec![0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0], unit "s";
        /// §9.2 example: airspeed V (the GenMAV tests ran at 13 m/s, Sec 4.2.2).
        airspeed_m_s: f64 = 13.0, unit "m/s";
        /// §9.2 example: Dryden scale of the longitudinal gust L_u (an assumed
        /// low-altitude value; the dissertation gives none).
        scale_u_m: f64 = 20.0, unit "m";
        /// §9.2 example: Dryden scale of the vertical gust L_w.
        scale_w_m: f64 = 10.0, unit "m";
        /// §9.2 example: averaging times T of the intensity estimate; the last
        /// one should be long enough to freeze the schedule (η → 1).
        averaging_times_s: Vec<f64> = vec![2.0, 5.0, 20.0, 100.0, 1.0e6], unit "s";
        /// §9.2 example: the averaging time whose history the figure shows.
        history_averaging_time_s: f64 = 5.0, unit "s";
        /// §9.2 example: simulated time per averaging time.
        scheduled_duration_s: f64 = 1200.0, unit "s";
        /// §9.2 example: statistics start here.
        scheduled_burn_in_s: f64 = 60.0, unit "s";
        /// §9.2 example: gust sample step h (the RK4 step is 2h).
        gust_step_s: f64 = 0.01, unit "s";
    }
}

/// The GenMAV turbulence Monte Carlo step.
pub struct GenmavTurbulenceMc;

/// The input slot that takes the Eq 6-40 model.
const MODEL_INPUT: &str = "model";

/// Monte Carlo mean and σ with 95 % intervals against PC, per σ_I, time and state.
pub const TIME_DOMAIN_MC_VS_PC: TableId<TimeDomainRow> = TableId::new("ch6_time_domain_mc_vs_pc");
/// Per σ_I: how often the PC moments fall in the Monte Carlo intervals.
pub const TIME_DOMAIN_MC_VS_PC_SUMMARY: TableId<TimeDomainSummaryRow> =
    TableId::new("ch6_time_domain_mc_vs_pc_summary");
/// PC mean ± 3σ against the Monte Carlo mean ± 3 sd, four states.
pub const TIME_DOMAIN_MC_VS_PC_TRAJECTORIES: FigureId =
    FigureId::new("ch6_time_domain_mc_vs_pc_trajectories");
/// §9.2 example per averaging time: a column per state for η and for the
/// frozen rms.
pub const SCHEDULED_DRYDEN: TableId = TableId::new("ch9_scheduled_dryden");
/// §9.2 example: the intensity estimate, the response and η against T.
pub const SCHEDULED_DRYDEN_HISTORIES: FigureId = FigureId::new("ch9_scheduled_dryden_histories");

/// Monte Carlo against PC for one σ_I, time and state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeDomainRow {
    pub intensity_sd_pct: f64,
    pub time_s: f64,
    pub state: String,
    pub unit: String,
    pub mc_mean: f64,
    pub mc_mean_ci95_half_width: f64,
    pub pc_mean: f64,
    pub mc_sd: f64,
    pub mc_sd_ci95_low: f64,
    pub mc_sd_ci95_high: f64,
    pub pc_sd: f64,
    pub mc_skewness: f64,
    /// None where the PC variance is zero.
    pub pc_skewness: Option<f64>,
    pub mc_fraction_outside_3sd: f64,
}

/// Monte Carlo against PC over whole trajectories, for one σ_I.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeDomainSummaryRow {
    pub intensity_sd_pct: f64,
    pub samples: usize,
    pub pc_mean_inside_fraction: f64,
    pub pc_sd_inside_fraction: f64,
    pub worst_mean_deviation_half_widths: f64,
    pub unstable_samples: usize,
    pub negative_intensity_samples: usize,
    pub max_fraction_outside_3sd: f64,
}

/// Turbulence intensity of the model's reference (Eq 6-39: Ĩ = I − 3.5 %).
fn nominal_intensity_pct(model: &ParametricStateSpace) -> f64 {
    model.parameter_reference
}

impl Step for GenmavTurbulenceMc {
    type Params = GenmavTurbulenceMcParams;
    const KIND: &'static str = "genmav_turbulence_mc";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "GenMAV Eq 6-40 with random intensity: time-domain Monte Carlo vs PC, and the §9.2 scheduled-Dryden example";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            MODEL_INPUT,
            "the longitudinal model linear in turbulence intensity (linearize.model, Eq 6-40)",
        )]
    }

    fn outputs(_: &GenmavTurbulenceMcParams) -> Vec<OutputSpec> {
        vec![
            TIME_DOMAIN_MC_VS_PC.output(
                "Monte Carlo mean and σ with 95 % intervals against the PC mean and σ, per σ_I, time and state",
            ),
            TIME_DOMAIN_MC_VS_PC_SUMMARY.output(
                "per σ_I: how often the PC moments fall in the Monte Carlo intervals, unstable and negative-intensity samples",
            ),
            TIME_DOMAIN_MC_VS_PC_TRAJECTORIES
                .output("PC mean ± 3σ against the Monte Carlo mean ± 3 sd, four states"),
            SCHEDULED_DRYDEN.output(
                "§9.2 example: intensity estimate scatter and η = σ_scheduled/σ_frozen per averaging time",
            ),
            SCHEDULED_DRYDEN_HISTORIES.output(
                "§9.2 example: moving-average intensity, scheduled against frozen response, η against T",
            ),
        ]
    }

    fn run(
        p: &GenmavTurbulenceMcParams,
        inputs: &Inputs,
        ctx: &StepContext,
    ) -> anyhow::Result<Outputs> {
        let artifact: ModelArtifact = inputs.value(MODEL_INPUT)?;
        let model = &artifact.model;
        let source = inputs
            .artifacts(MODEL_INPUT)
            .first()
            .map_or_else(String::new, |a| a.reference.clone());
        check_params(p, model, &source)?;
        let note = format!(
            "Model: {} from {source}. {}",
            artifact.equation, artifact.data_note
        );
        ctx.set_work(
            (p.intensity_sd_pct.len() + p.averaging_times_s.len()) as u64,
            "runs",
        );
        let checks = random_intensity_checks(model, p, ctx)?;
        let turbulence = dryden(model, p);
        let gust_entry = gust_entry(model).map_err(|e| anyhow::anyhow!("{source}: {e}"))?;
        let scheduled = scheduled_runs(model, &turbulence, &gust_entry, p, ctx)?;

        let mut out = Outputs::new();
        out.table(
            TIME_DOMAIN_MC_VS_PC,
            comparison_table(model, &checks, p, &note),
        );
        out.table(
            TIME_DOMAIN_MC_VS_PC_SUMMARY,
            summary_table(model, &checks, p, &note),
        );
        out.figure(
            TIME_DOMAIN_MC_VS_PC_TRAJECTORIES,
            comparison_figure(model, &checks[0], p, &note),
        );
        out.table(
            SCHEDULED_DRYDEN,
            scheduled_table(model, &turbulence, &scheduled, p, &note),
        );
        out.figure(
            SCHEDULED_DRYDEN_HISTORIES,
            scheduled_figure(model, &scheduled, shown_history(p)?, p, &note),
        );
        Ok(out)
    }
}

/// At least one σ_I, and an initial state for every state of the model.
fn check_params(
    p: &GenmavTurbulenceMcParams,
    model: &ParametricStateSpace,
    source: &str,
) -> anyhow::Result<()> {
    anyhow::ensure!(
        !p.intensity_sd_pct.is_empty(),
        "param `intensity_sd_pct`: expected at least one σ_I"
    );
    anyhow::ensure!(
        p.initial_state.len() == model.states.len(),
        "param `initial_state`: {} values, but {source} has {} states ({})",
        p.initial_state.len(),
        model.states.len(),
        state_names(model)
    );
    Ok(())
}

/// The Monte Carlo and PC moments of every σ_I, in parallel.
fn random_intensity_checks(
    model: &ParametricStateSpace,
    p: &GenmavTurbulenceMcParams,
    ctx: &StepContext,
) -> anyhow::Result<Vec<IntensityCheck>> {
    p.intensity_sd_pct
        .par_iter()
        .map(|&sigma| {
            let c = random_intensity_check(model, p, sigma);
            ctx.advance(1);
            c
        })
        .collect()
}

/// The §9.2 example for every averaging time, in parallel.
fn scheduled_runs(
    model: &ParametricStateSpace,
    turbulence: &DrydenTurbulence,
    gust_entry: &Matrix,
    p: &GenmavTurbulenceMcParams,
    ctx: &StepContext,
) -> anyhow::Result<Vec<ScheduledResult>> {
    p.averaging_times_s
        .par_iter()
        .map(|&t| {
            // Only the run the figure shows keeps a history (≈ 2000 points).
            let record_every = if t == p.history_averaging_time_s {
                (p.scheduled_duration_s / (2.0 * p.gust_step_s) / 2000.0)
                    .ceil()
                    .max(1.0) as usize
            } else {
                0
            };
            let r = scheduled_intensity_run(
                model,
                &ScheduledConfig {
                    turbulence: *turbulence,
                    gust_entry: gust_entry.clone(),
                    averaging_time: t,
                    gust_step: p.gust_step_s,
                    duration: p.scheduled_duration_s,
                    burn_in: p.scheduled_burn_in_s,
                    seed: p.seed + 1,
                    record_every,
                },
            )
            .map_err(|e| anyhow::anyhow!("§9.2 example, T = {t} s: {e}"));
            ctx.advance(1);
            r
        })
        .collect()
}

/// The index of the averaging time whose history the figure shows.
fn shown_history(p: &GenmavTurbulenceMcParams) -> anyhow::Result<usize> {
    p.averaging_times_s
        .iter()
        .position(|t| *t == p.history_averaging_time_s)
        .ok_or_else(|| {
            anyhow::anyhow!(
                "param `history_averaging_time_s` = {}: expected one of `averaging_times_s` {:?}",
                p.history_averaging_time_s,
                p.averaging_times_s
            )
        })
}

/// The model's state names, for messages.
fn state_names(model: &ParametricStateSpace) -> String {
    model
        .states
        .iter()
        .map(|s| s.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Monte Carlo and PC moments of one σ_I on the same time grid.
struct IntensityCheck {
    sigma_pct: f64,
    monte_carlo: MonteCarloMoments,
    /// [state][time]
    pc: Vec<Vec<StateMoments>>,
    negative_intensity_samples: usize,
}

/// Monte Carlo over Ĩ ~ N(0, σ_I²) and the Hermite PC of the same model from
/// the Eq 6-41 state, on one grid.
fn random_intensity_check(
    model: &ParametricStateSpace,
    p: &GenmavTurbulenceMcParams,
    sigma_pct: f64,
) -> anyhow::Result<IntensityCheck> {
    let grid = TimeGrid::to_horizon(p.step_s, p.horizon_s)?;
    let samples = gaussian_parameter_samples(sigma_pct, p.samples, p.seed);
    let x0 = Vector::from_column_slice(&p.initial_state);
    let monte_carlo = monte_carlo_parametric(model, &x0, &samples, grid.dt_s, grid.n_steps)?;
    let basis = Basis::new(Family::Hermite, p.pc_order, Normalization::Monic)?;
    // The model's parameter is the deviation Ĩ (mean 0), as the samples.
    let parameter = RandomParameter::from_mean_std(Family::Hermite, 0.0, sigma_pct)?;
    let expanded = expand(model, &basis, &parameter)?;
    let trajectory = simulate_expanded(
        &expanded,
        &initial::deterministic(&basis, &p.initial_state),
        &grid,
        &InputHistory::Zero,
    )?;
    let pc = (0..model.states.len())
        .map(|i| statistics::state_moments(&basis, &trajectory, i))
        .collect::<Result<Vec<_>, _>>()?;
    let nominal = nominal_intensity_pct(model);
    Ok(IntensityCheck {
        sigma_pct,
        monte_carlo,
        pc,
        negative_intensity_samples: samples.iter().filter(|s| nominal + **s < 0.0).count(),
    })
}

/// [time][state] series of one PC moment.
fn pc_series(check: &IntensityCheck, get: fn(&StateMoments) -> f64) -> Vec<Vec<f64>> {
    (0..check.monte_carlo.time.len())
        .map(|k| check.pc.iter().map(|s| get(&s[k])).collect())
        .collect()
}

/// `ch6_time_domain_mc_vs_pc`: both moments at the listed times.
fn comparison_table(
    model: &ParametricStateSpace,
    checks: &[IntensityCheck],
    p: &GenmavTurbulenceMcParams,
    note: &str,
) -> Table {
    let mut rows = Vec::new();
    for c in checks {
        let mc = &c.monte_carlo;
        for &time in &p.table_times_s {
            let Some(k) = mc
                .time
                .iter()
                .position(|x| (x - time).abs() < 1e-9 * p.step_s.max(1.0))
            else {
                continue;
            };
            for (i, s) in model.states.iter().enumerate() {
                let pc = &c.pc[i][k];
                rows.push(TimeDomainRow {
                    intensity_sd_pct: c.sigma_pct,
                    time_s: mc.time[k],
                    state: s.name.clone(),
                    unit: s.unit.clone(),
                    mc_mean: mc.mean[k][i],
                    mc_mean_ci95_half_width: mc.mean_half_width_95[k][i],
                    pc_mean: pc.mean,
                    mc_sd: mc.sd[k][i],
                    mc_sd_ci95_low: mc.sd_lower_95[k][i],
                    mc_sd_ci95_high: mc.sd_upper_95[k][i],
                    pc_sd: pc.std_dev,
                    mc_skewness: mc.skewness[k][i],
                    pc_skewness: pc.skewness,
                    mc_fraction_outside_3sd: mc.fraction_outside_3sd[k][i],
                });
            }
        }
    }
    TIME_DOMAIN_MC_VS_PC.table(
        format!(
            "Time-domain Monte Carlo of the GenMAV model with I = {} % + Ĩ, Ĩ ~ N(0, σ_I²) drawn per trajectory, from the Eq 6-41 initial condition, against Hermite PC of order {}",
            nominal_intensity_pct(model),
            p.pc_order
        ),
        &rows,
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("intensity_sd_pct", Precision::Plain)
    .with_precision("time_s", Precision::Plain)
    .note(note)
    .note(format!(
        "{} trajectories per σ_I, each propagated exactly (e^(A(Ĩ)Δt)); one ChaCha8 stream per trajectory, base seed {}. The PC moments are computed in this step from the same model (Galerkin projection, exact propagation), not read from the PC step. sd intervals: chi-square (exact for Gaussian states).",
        p.samples, p.seed
    ))
}

/// `ch6_time_domain_mc_vs_pc_summary`: agreement over whole trajectories.
fn summary_table(
    model: &ParametricStateSpace,
    checks: &[IntensityCheck],
    p: &GenmavTurbulenceMcParams,
    note: &str,
) -> Table {
    let rows: Vec<TimeDomainSummaryRow> = checks
        .iter()
        .map(|c| {
            let mean = pc_series(c, |m| m.mean);
            let sd = pc_series(c, |m| m.std_dev);
            let agreement = compare_with_reference(&c.monte_carlo, &mean, &sd);
            let mc = &c.monte_carlo;
            let max_outside = mc
                .fraction_outside_3sd
                .iter()
                .flatten()
                .copied()
                .fold(0.0, f64::max);
            let (inside_mean, inside_sd, worst) =
                agreement.map_or((f64::NAN, f64::NAN, f64::NAN), |a| {
                    (
                        a.mean_inside_fraction,
                        a.sd_inside_fraction,
                        a.worst_mean_deviation,
                    )
                });
            TimeDomainSummaryRow {
                intensity_sd_pct: c.sigma_pct,
                samples: p.samples,
                pc_mean_inside_fraction: inside_mean,
                pc_sd_inside_fraction: inside_sd,
                worst_mean_deviation_half_widths: worst,
                unstable_samples: mc.unstable_samples,
                negative_intensity_samples: c.negative_intensity_samples,
                max_fraction_outside_3sd: max_outside,
            }
        })
        .collect();
    TIME_DOMAIN_MC_VS_PC_SUMMARY
        .table(
            "Time-domain Monte Carlo against PC, whole trajectories: fraction of (time, state) points where the PC moment lies in the Monte Carlo 95 % interval",
            &rows,
        )
        .with_precision("pc_mean_inside_fraction", Precision::Decimals(3))
        .with_precision("pc_sd_inside_fraction", Precision::Decimals(3))
        .with_precision("worst_mean_deviation_half_widths", Precision::Significant(3))
        .with_precision("max_fraction_outside_3sd", Precision::Decimals(4))
        .note(note)
        .note(format!(
            "Every grid time from t = 0 counts (at t = 0 both spreads are zero). A 95 % interval misses its target in about 5 % of points by chance (neighbouring times are strongly correlated, so the fraction varies more than binomially). Unstable: eig(A0 + Ĩ A1) with a positive real part. Negative intensity: {} % + Ĩ < 0 (kept, to test the PC algebra on the same Gaussian law). The dissertation's Fig 5-2 found 3 of 100 paths outside ±3σ.",
            nominal_intensity_pct(model)
        ))
}

/// PC mean ± 3σ against the Monte Carlo mean ± 3 sd for one σ_I.
fn comparison_figure(
    model: &ParametricStateSpace,
    check: &IntensityCheck,
    p: &GenmavTurbulenceMcParams,
    note: &str,
) -> Figure {
    let mc = &check.monte_carlo;
    let t = &mc.time;
    let panels = model
        .states
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let (unit, k) = display_unit(&s.unit);
            let pc = &check.pc[i];
            let pc_mean: Vec<f64> = pc.iter().map(|m| k * m.mean).collect();
            let band = |sign: f64| -> Vec<f64> {
                pc.iter()
                    .map(|m| k * (m.mean + sign * 3.0 * m.std_dev))
                    .collect()
            };
            let mc_line = |sign: f64| -> Vec<f64> {
                (0..t.len())
                    .map(|j| k * (mc.mean[j][i] + sign * 3.0 * mc.sd[j][i]))
                    .collect()
            };
            let symbol = state_symbol(&s.name);
            Panel::new(symbol, "time (s)", format!("{symbol} ({unit})"))
                .legend(Legend::UpperRight)
                .with(Series::band("PC mean ± 3σ", t, &band(-1.0), &band(1.0)).color(0))
                .with(Series::line("PC mean", t, &pc_mean).color(0))
                .with(
                    Series::line("Monte Carlo mean", t, &mc_line(0.0))
                        .color(1)
                        .dashed(),
                )
                .with(
                    Series::line("Monte Carlo mean ± 3 sd", t, &mc_line(1.0))
                        .color(1)
                        .dotted(),
                )
                .with(Series::line("", t, &mc_line(-1.0)).color(1).dotted())
        })
        .collect();
    Figure::grid(
        format!(
            "GenMAV response with random turbulence intensity (σ_I = {} %): Hermite PC (order {}) against a time-domain Monte Carlo of {} trajectories",
            check.sigma_pct, p.pc_order, p.samples
        ),
        2,
        panels,
    )
    .with_footnote(note)
}

/// Isotropic Dryden turbulence at the model's nominal intensity:
/// σ_u = σ_v = σ_w = I·V/100.
fn dryden(model: &ParametricStateSpace, p: &GenmavTurbulenceMcParams) -> DrydenTurbulence {
    let sigma = nominal_intensity_pct(model) / 100.0 * p.airspeed_m_s;
    DrydenTurbulence {
        airspeed: p.airspeed_m_s,
        sigma_u: sigma,
        sigma_v: sigma,
        sigma_w: sigma,
        scale_u: p.scale_u_m,
        scale_v: p.scale_w_m,
        scale_w: p.scale_w_m,
    }
}

/// The air-relative perturbation of the gusts: −u_g on u and −w_g on w
/// (body-axis velocities; the aerodynamic forces depend on x − E·g's
/// complement, i.e. on the velocity relative to the air).
fn gust_entry(model: &ParametricStateSpace) -> Result<Matrix, String> {
    let index = |name: &str| {
        model
            .states
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(|| {
                format!(
                    "expected a state named `{name}` for the gust input, the model has {}",
                    state_names(model)
                )
            })
    };
    let mut e = Matrix::zeros(model.states.len(), 2);
    e[(index("u")?, 0)] = -1.0;
    e[(index("w")?, 1)] = -1.0;
    Ok(e)
}

/// `ch9_scheduled_dryden`: the intensity estimate and η per averaging time.
fn scheduled_table(
    model: &ParametricStateSpace,
    turbulence: &DrydenTurbulence,
    runs: &[ScheduledResult],
    p: &GenmavTurbulenceMcParams,
    note: &str,
) -> Table {
    let mut columns = vec![
        "averaging_time_s".to_owned(),
        "intensity_mean_pct".into(),
        "intensity_relative_sd".into(),
        "predicted_intensity_relative_sd".into(),
    ];
    for s in &model.states {
        columns.push(format!("eta_{}", s.name));
    }
    for s in &model.states {
        columns.push(format!(
            "rms_frozen_{}_{}",
            s.name,
            s.unit.replace('/', "_per_")
        ));
    }
    let names: Vec<&str> = columns.iter().map(String::as_str).collect();
    // η and the frozen rms of every state of the model: the columns depend on the data.
    let mut t = Table::new(
        format!(
            "Dissertation §9.2 example: Dryden gusts (V = {} m/s, σ_u = σ_w = {:.4} m/s, L_u = {} m, L_w = {} m) drive the model while a moving average of the intensity schedules it; η = σ_scheduled/σ_frozen on the same gust sample",
            turbulence.airspeed, turbulence.sigma_u, turbulence.scale_u, turbulence.scale_w
        ),
        &names,
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("averaging_time_s", Precision::Plain)
    .note(note)
    .note(format!(
        "I(t) = 100·√v(t)/V with v Case's Appendix D running variance of u_g (time constant T). Frozen: the model at the nominal intensity {} %. {} s per run after a {} s burn-in, gust step {} s, seed {}. Predicted relative sd of I: ½√(τ_u/T), τ_u = L_u/V. As T grows the schedule freezes and η → 1.",
        nominal_intensity_pct(model),
        p.scheduled_duration_s,
        p.scheduled_burn_in_s,
        p.gust_step_s,
        p.seed + 1
    ));
    for (r, &time) in runs.iter().zip(&p.averaging_times_s) {
        let mut row = vec![
            time.into(),
            r.intensity_mean_pct.into(),
            r.intensity_relative_sd.into(),
            r.predicted_intensity_relative_sd.into(),
        ];
        row.extend(r.eta.iter().map(|&e| e.into()));
        row.extend(r.rms_frozen.iter().map(|&e| e.into()));
        t.push(row);
    }
    t
}

/// The unit a figure shows a model unit in, and the factor to it: angles in
/// degrees, as every other Chapter 6 figure.
fn display_unit(unit: &str) -> (&str, f64) {
    match unit {
        "rad" => ("deg", 1f64.to_degrees()),
        "rad/s" => ("deg/s", 1f64.to_degrees()),
        other => (other, 1.0),
    }
}

/// A model state's symbol in a figure (`theta` is θ).
fn state_symbol(name: &str) -> &str {
    match name {
        "theta" => "θ",
        "alpha" => "α",
        other => other,
    }
}

/// The §9.2 histories of one averaging time, and η against T.
fn scheduled_figure(
    model: &ParametricStateSpace,
    runs: &[ScheduledResult],
    shown: usize,
    p: &GenmavTurbulenceMcParams,
    note: &str,
) -> Figure {
    let r = &runs[shown];
    let h = &r.history;
    let intensity = Panel::new(
        format!(
            "moving-average intensity, T = {} s",
            p.averaging_times_s[shown]
        ),
        "time (s)",
        "I (%)",
    )
    .with(Series::line("I(t)", &h.time, &h.intensity_pct).color(0))
    .with(
        Series::new(
            format!("nominal {} %", format_number(r.nominal_intensity_pct, 4)),
            SeriesKind::HLine {
                y: r.nominal_intensity_pct,
            },
        )
        .color(7)
        .dashed(),
    );
    let pitch = model
        .states
        .iter()
        .position(|s| s.name == "theta")
        .unwrap_or(model.states.len() - 1);
    let state = &model.states[pitch];
    let column = |rows: &[Vec<f64>]| -> Vec<f64> { rows.iter().map(|x| x[pitch]).collect() };
    let symbol = state_symbol(&state.name);
    let (unit, k) = display_unit(&state.unit);
    let scaled = |v: Vec<f64>| -> Vec<f64> { v.into_iter().map(|x| k * x).collect() };
    let response = Panel::new(
        format!("{symbol} response"),
        "time (s)",
        format!("{symbol} ({unit})"),
    )
    .with(Series::line("frozen intensity", &h.time, &scaled(column(&h.frozen))).color(7))
    .with(Series::line("scheduled", &h.time, &scaled(column(&h.scheduled))).color(0));
    let mut eta = Panel::new(
        "η = σ_{scheduled}/σ_{frozen}",
        "averaging time T (s)",
        "η (–)",
    )
    .x_log()
    .legend(Legend::UpperRight)
    .with(
        Series::new("", SeriesKind::HLine { y: 1.0 })
            .color(7)
            .dotted(),
    );
    for (i, s) in model.states.iter().enumerate() {
        let y: Vec<f64> = runs.iter().map(|r| r.eta[i]).collect();
        let name = format!("η_{{{}}}", state_symbol(&s.name));
        eta.push(Series::line(name, &p.averaging_times_s, &y).color(i));
    }
    Figure::grid(
        "Dissertation §9.2 future work: Dryden turbulence drives the GenMAV model while a moving average of its intensity schedules A(I), against the same gusts with the intensity frozen",
        3,
        vec![intensity, response, eta],
    )
    .with_footnote(note)
}
