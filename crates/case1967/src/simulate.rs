//! Lock-step simulation of coupled (κ = 1) and uncoupled (κ = 0) arms on a
//! common gust sample, with Case's measurement circuits emulated.
//!
//! The gusts are exact samples at step h; each arm is advanced by RK4 with
//! step 2h whose stages fall on the samples. Every case of one aircraft and
//! scale is advanced on the same unit gust sample, so a sample is generated
//! once for all of them. Measurements are taken every RK4 step on the
//! deviation from equilibrium (so a β0 offset causes no start-up artefact in
//! the circuits):
//! - Case's circuit (Appendix D): running mean and variance about it, time
//!   constant T, from zero at t = 0; η is read from the variances at the end;
//! - plain statistics after a burn-in (standard deviation about the sample
//!   mean);
//! - batch variances over consecutive batches (long runs);
//! - the peak |deviation| after the burn-in.

use super::data::{AircraftData, CaseData, VariantSet};
use super::gusts::{
    scale_ft_key, GustFilterBank, GustSampleId, GustScaling, SampleKind, UnitGust,
    UnitGustGenerator,
};
use super::model::{Eq27Model, GustInputs, State};
use super::program::RunCase;
use super::response::{ResponseSet, Variable};
use super::Case1967Error;
use mavpc_numerics::turbulence::{rk4_step_sampled, Rk4Stage, RunningMeanVariance};
use serde::{Deserialize, Serialize};

/// Thresholds beyond which a run counts as divergent (besides non-finite
/// values). They are far outside the linear range (the largest uncoupled
/// RMS of the program, A1's φ at the Table IV p̂_g level, is ≈ 2.5 rad), so
/// they catch exponential growth, not large stable responses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DivergenceCriteria {
    /// |x − x_eq| in rad (angles) or non-dimensional rate.
    pub max_abs_deviation: f64,
    /// |running mean of x − x_eq|.
    pub max_abs_running_mean: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimulationConfig {
    /// k0·h for the gust step h. The default 0.0013 gives the analysis
    /// note's h = 0.01 asec for Aircraft 1 at L = 500 ft and keeps the
    /// resolution of the gust spectrum (all breaks ∝ k0) the same for every
    /// aircraft and scale.
    pub gust_step_times_k0: f64,
    /// Upper limit of h, for the aircraft dynamics (fastest ≈ 0.4 rad/asec).
    pub max_gust_step_asec: f64,
    /// Plain statistics start here (Case: the first T is weighted lightly).
    pub burn_in_s: f64,
    /// Batch length for batch means, 0 for none.
    pub batch_length_s: f64,
    pub divergence: DivergenceCriteria,
    /// κ of the coupled arm: 1 for Case's coupled mode. Other values are
    /// diagnostics that scale every cross-coupling derivative (0 makes both
    /// arms identical, so η ≡ 1).
    pub coupled_kappa: f64,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        Self {
            gust_step_times_k0: 0.0013,
            max_gust_step_asec: 0.05,
            burn_in_s: 100.0,
            batch_length_s: 0.0,
            divergence: DivergenceCriteria {
                max_abs_deviation: 50.0,
                max_abs_running_mean: 10.0,
            },
            coupled_kappa: 1.0,
        }
    }
}

impl SimulationConfig {
    /// The gust step h (asec) at break frequency k0.
    pub fn gust_step_asec(&self, k0: f64) -> f64 {
        (self.gust_step_times_k0 / k0).min(self.max_gust_step_asec)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DivergenceReason {
    NonFinite,
    Deviation,
    RunningMean,
}

/// Where and why an arm was stopped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Divergence {
    pub time_s: f64,
    pub variable: Variable,
    pub value: f64,
    pub reason: DivergenceReason,
}

/// Measurements of one arm (one run).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArmOutcome {
    /// √v at the end of the run (Case's circuit).
    pub circuit_rms: ResponseSet<f64>,
    /// Running mean at the end of the run.
    pub circuit_mean: ResponseSet<f64>,
    /// Standard deviation after the burn-in.
    pub stationary_rms: ResponseSet<f64>,
    /// Root mean square of x − x_eq after the burn-in: unbiased for the
    /// stationary RMS of a response whose mean is the equilibrium (the
    /// uncoupled arm), where the standard deviation about the sample mean is
    /// biased low by the variance of that mean.
    pub rms_about_equilibrium: ResponseSet<f64>,
    /// Largest |x − x_eq| after the burn-in.
    pub peak_deviation: ResponseSet<f64>,
    /// Largest |running mean| over the run.
    pub max_abs_circuit_mean: ResponseSet<f64>,
    /// RMS about the batch mean in each batch (empty without batches).
    pub batch_rms: Vec<ResponseSet<f64>>,
    pub divergence: Option<Divergence>,
}

/// One coupled/uncoupled pair on one gust sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairOutcome {
    pub case_id: String,
    pub sample: GustSampleId,
    pub base_seed: u64,
    pub duration_s: f64,
    pub coupled: ArmOutcome,
    pub uncoupled: ArmOutcome,
}

/// Recorded series of one arm.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ArmHistory {
    /// x − x_eq.
    pub response: ResponseSet<Vec<f64>>,
    pub running_mean: ResponseSet<Vec<f64>>,
    pub running_variance: ResponseSet<Vec<f64>>,
}

/// Time histories of one case (Case Figs 4–6).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TimeHistory {
    pub case_id: String,
    pub time_s: Vec<f64>,
    pub alpha_g: Vec<f64>,
    pub beta_g: Vec<f64>,
    pub p_g: Vec<f64>,
    pub coupled: ArmHistory,
    pub uncoupled: ArmHistory,
}

/// Result of advancing a set of cases on one gust sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleOutcome {
    pub pairs: Vec<PairOutcome>,
    /// One per case when recording was asked for, else empty.
    pub histories: Vec<TimeHistory>,
}

const N_VAR: usize = Variable::ALL.len();

/// Case's circuits plus the plain and batch statistics of one arm.
#[derive(Debug, Clone)]
struct Meters {
    circuits: [RunningMeanVariance; N_VAR],
    sum: [f64; N_VAR],
    sum_sq: [f64; N_VAR],
    count: u64,
    peak: [f64; N_VAR],
    max_mean: [f64; N_VAR],
    batch_sum: [f64; N_VAR],
    batch_sum_sq: [f64; N_VAR],
    batch_count: u64,
    batch_length: u64,
    batches: Vec<ResponseSet<f64>>,
}

fn rms_about_mean(sum: f64, sum_sq: f64, n: u64) -> f64 {
    if n == 0 {
        return f64::NAN;
    }
    let n = n as f64;
    (sum_sq / n - (sum / n).powi(2)).max(0.0).sqrt()
}

impl Meters {
    fn new(circuit: RunningMeanVariance, batch_length: u64) -> Self {
        Self {
            circuits: [circuit; N_VAR],
            sum: [0.0; N_VAR],
            sum_sq: [0.0; N_VAR],
            count: 0,
            peak: [0.0; N_VAR],
            max_mean: [0.0; N_VAR],
            batch_sum: [0.0; N_VAR],
            batch_sum_sq: [0.0; N_VAR],
            batch_count: 0,
            batch_length,
            batches: Vec::new(),
        }
    }

    /// Records one sample of deviations; `plain` after the burn-in.
    fn record(&mut self, deviation: &[f64; N_VAR], plain: bool) {
        for (i, &d) in deviation.iter().enumerate() {
            self.circuits[i].update(d);
            self.max_mean[i] = self.max_mean[i].max(self.circuits[i].mean().abs());
        }
        if !plain {
            return;
        }
        for (i, &d) in deviation.iter().enumerate() {
            self.sum[i] += d;
            self.sum_sq[i] += d * d;
            self.peak[i] = self.peak[i].max(d.abs());
        }
        self.count += 1;
        if self.batch_length == 0 {
            return;
        }
        for (i, &d) in deviation.iter().enumerate() {
            self.batch_sum[i] += d;
            self.batch_sum_sq[i] += d * d;
        }
        self.batch_count += 1;
        if self.batch_count == self.batch_length {
            let (s, s2, n) = (self.batch_sum, self.batch_sum_sq, self.batch_count);
            self.batches.push(ResponseSet::from_fn(|v| {
                rms_about_mean(s[v.position()], s2[v.position()], n)
            }));
            self.batch_sum = [0.0; N_VAR];
            self.batch_sum_sq = [0.0; N_VAR];
            self.batch_count = 0;
        }
    }

    fn outcome(&self, divergence: Option<Divergence>) -> ArmOutcome {
        ArmOutcome {
            circuit_rms: ResponseSet::from_fn(|v| self.circuits[v.position()].rms()),
            circuit_mean: ResponseSet::from_fn(|v| self.circuits[v.position()].mean()),
            stationary_rms: ResponseSet::from_fn(|v| {
                rms_about_mean(
                    self.sum[v.position()],
                    self.sum_sq[v.position()],
                    self.count,
                )
            }),
            rms_about_equilibrium: ResponseSet::from_fn(|v| {
                (self.sum_sq[v.position()] / self.count as f64).sqrt()
            }),
            peak_deviation: ResponseSet::from_fn(|v| self.peak[v.position()]),
            max_abs_circuit_mean: ResponseSet::from_fn(|v| self.max_mean[v.position()]),
            batch_rms: self.batches.clone(),
            divergence,
        }
    }
}

/// One arm: a model, its gust scaling, state, coupling factor, meters and
/// divergence flag.
#[derive(Debug, Clone)]
struct Arm {
    model: Eq27Model,
    scaling: GustScaling,
    equilibrium: State,
    kappa: f64,
    state: State,
    meters: Meters,
    divergence: Option<Divergence>,
    history: Option<ArmHistory>,
}

impl Arm {
    fn step(
        &mut self,
        unit: &[UnitGust; 3],
        step_asec: f64,
        time_s: f64,
        plain: bool,
        criteria: &DivergenceCriteria,
    ) {
        if self.divergence.is_some() {
            return;
        }
        let gusts = unit.map(|u| self.scaling.apply(&u));
        let (model, kappa) = (&self.model, self.kappa);
        self.state = rk4_step_sampled(&self.state, step_asec, |stage, x| {
            let g = match stage {
                Rk4Stage::Start => &gusts[0],
                Rk4Stage::Middle => &gusts[1],
                Rk4Stage::End => &gusts[2],
            };
            model.derivative(x, g, kappa)
        });
        let deviation: [f64; N_VAR] = std::array::from_fn(|i| {
            let k = Variable::ALL[i].state_index();
            self.state[k] - self.equilibrium[k]
        });
        self.meters.record(&deviation, plain);
        self.divergence = detect_divergence(&deviation, &self.meters, time_s, criteria);
    }

    fn record_history(&mut self) {
        if let Some(h) = self.history.as_mut() {
            for (i, v) in Variable::ALL.iter().enumerate() {
                let k = v.state_index();
                h.response
                    .get_mut(*v)
                    .push(self.state[k] - self.equilibrium[k]);
                h.running_mean
                    .get_mut(*v)
                    .push(self.meters.circuits[i].mean());
                h.running_variance
                    .get_mut(*v)
                    .push(self.meters.circuits[i].variance());
            }
        }
    }

    /// Same deviation dynamics for κ = 0: identical lateral equations apart
    /// from constant (trim) terms, and the same gust scaling. α is not
    /// compared: at κ = 0 the lateral equations do not contain it.
    fn same_uncoupled_lateral(&self, other: &Self) -> bool {
        let (a, b) = (
            self.model.uncoupled_linear(),
            other.model.uncoupled_linear(),
        );
        let rows = |m: &mavpc_numerics::linsys::Matrix| {
            mavpc_numerics::linsys::Matrix::from_fn(4, m.ncols(), |i, j| {
                m[(super::model::LATERAL[i], j)]
            })
        };
        self.scaling == other.scaling && rows(&a.a) == rows(&b.a) && rows(&a.g) == rows(&b.g)
    }
}

/// Replaces the α entries of `uncoupled` by those of `coupled`: α does not
/// depend on κ, and a shared uncoupled arm integrates another case's α.
fn with_alpha_of(uncoupled: &mut ArmOutcome, coupled: &ArmOutcome) {
    uncoupled.circuit_rms.alpha = coupled.circuit_rms.alpha;
    uncoupled.circuit_mean.alpha = coupled.circuit_mean.alpha;
    uncoupled.stationary_rms.alpha = coupled.stationary_rms.alpha;
    uncoupled.rms_about_equilibrium.alpha = coupled.rms_about_equilibrium.alpha;
    uncoupled.peak_deviation.alpha = coupled.peak_deviation.alpha;
    uncoupled.max_abs_circuit_mean.alpha = coupled.max_abs_circuit_mean.alpha;
    for (u, c) in uncoupled.batch_rms.iter_mut().zip(&coupled.batch_rms) {
        u.alpha = c.alpha;
    }
}

fn detect_divergence(
    deviation: &[f64; N_VAR],
    meters: &Meters,
    time_s: f64,
    criteria: &DivergenceCriteria,
) -> Option<Divergence> {
    deviation.iter().enumerate().find_map(|(i, &d)| {
        let mean = meters.circuits[i].mean();
        let reason = if !d.is_finite() || !mean.is_finite() {
            DivergenceReason::NonFinite
        } else if d.abs() > criteria.max_abs_deviation {
            DivergenceReason::Deviation
        } else if mean.abs() > criteria.max_abs_running_mean {
            DivergenceReason::RunningMean
        } else {
            return None;
        };
        Some(Divergence {
            time_s,
            variable: Variable::ALL[i],
            value: d,
            reason,
        })
    })
}

/// The simulation settings shared by every sample of a program.
#[derive(Debug, Clone)]
pub struct Simulation<'d> {
    pub data: &'d CaseData,
    pub variants: VariantSet,
    pub config: SimulationConfig,
    pub base_seed: u64,
}

/// The RK4 time grid of one sample: step 2h (asec), t* (s) and the number
/// of steps.
#[derive(Debug, Clone, Copy)]
struct TimeGrid {
    step_asec: f64,
    t_star_s: f64,
    steps: usize,
}

impl TimeGrid {
    /// The time in seconds after `k` steps.
    fn time_s(&self, k: usize) -> f64 {
        k as f64 * self.step_asec * self.t_star_s
    }
}

/// The arms advanced on one gust sample: the coupled arm of every case and
/// the distinct uncoupled arms.
struct Arms {
    coupled: Vec<Arm>,
    uncoupled: Vec<Arm>,
    /// The index in `uncoupled` of each case's uncoupled arm.
    uncoupled_of: Vec<usize>,
}

impl Arms {
    fn all_mut(&mut self) -> impl Iterator<Item = &mut Arm> {
        self.coupled.iter_mut().chain(self.uncoupled.iter_mut())
    }
}

/// The recorded steps: their times and unit gusts.
#[derive(Default)]
struct Recording {
    times_s: Vec<f64>,
    gusts: Vec<UnitGust>,
}

/// The first of `cases`, which must all be of one aircraft and scale (a gust
/// sample serves one).
fn one_aircraft_and_scale<'c>(cases: &[&'c RunCase]) -> Result<&'c RunCase, Case1967Error> {
    let first = *cases.first().ok_or(Case1967Error::InvalidSetting {
        name: "cases",
        reason: "expected at least one case".into(),
    })?;
    if let Some(c) = cases
        .iter()
        .find(|c| c.aircraft != first.aircraft || c.scale_ft != first.scale_ft)
    {
        return Err(Case1967Error::InvalidSetting {
            name: "cases",
            reason: format!(
                "a gust sample serves one aircraft and scale; {} differs from {}",
                c.id, first.id
            ),
        });
    }
    Ok(first)
}

/// The time history of `case` from the histories of its coupled arm and its
/// (shared) uncoupled arm, if they were recorded; the uncoupled α is the
/// coupled one.
fn case_history(
    case: &RunCase,
    coupled: &Arm,
    uncoupled: &Arm,
    recording: &Recording,
) -> Option<TimeHistory> {
    let (ch, uh) = (coupled.history.as_ref()?, uncoupled.history.as_ref()?);
    let mut uh = uh.clone();
    uh.response.alpha.clone_from(&ch.response.alpha);
    uh.running_mean.alpha.clone_from(&ch.running_mean.alpha);
    uh.running_variance
        .alpha
        .clone_from(&ch.running_variance.alpha);
    let gusts: Vec<GustInputs> = recording
        .gusts
        .iter()
        .map(|g| coupled.scaling.apply(g))
        .collect();
    Some(TimeHistory {
        case_id: case.id.clone(),
        time_s: recording.times_s.clone(),
        alpha_g: gusts.iter().map(|g| g.alpha_g).collect(),
        beta_g: gusts.iter().map(|g| g.beta_g).collect(),
        p_g: gusts.iter().map(|g| g.p_g).collect(),
        coupled: ch.clone(),
        uncoupled: uh,
    })
}

impl Simulation<'_> {
    /// Advances every case in `cases` (all of one aircraft and scale) for
    /// `duration_s` seconds on gust sample (`kind`, `index`), recording
    /// every `record_every`-th RK4 step if asked.
    ///
    /// Each case has its coupled arm; cases whose uncoupled lateral
    /// equations and gust scaling coincide (all ν of a scale, and β0, which
    /// only moves the equilibrium) share one uncoupled arm, as one uncoupled
    /// analog run served all ν in Case's program. The uncoupled α of a case
    /// is its coupled α (the short period has no lateral terms).
    pub fn run_sample(
        &self,
        cases: &[&RunCase],
        kind: SampleKind,
        index: u32,
        duration_s: f64,
        record_every: Option<usize>,
    ) -> Result<SampleOutcome, Case1967Error> {
        let first = one_aircraft_and_scale(cases)?;
        let aircraft = self.data.aircraft(first.aircraft)?;
        let sample = GustSampleId {
            kind,
            aircraft: first.aircraft,
            scale_ft: scale_ft_key(first.scale_ft)?,
            index,
        };
        let t_star = self.variants.time_unit_s(aircraft);
        let k0 = aircraft.break_frequency_k0(first.scale_ft);
        let h = self.config.gust_step_asec(k0);
        let step = 2.0 * h;
        let grid = TimeGrid {
            step_asec: step,
            t_star_s: t_star,
            steps: (duration_s / t_star / step).round() as usize,
        };
        let bank = GustFilterBank::new(k0, h)?;
        let mut arms = self.arms(aircraft, cases, grid, record_every.is_some())?;
        let recording = self.advance(&mut arms, &bank, sample, grid, record_every);
        Ok(self.outcome(cases, &arms, sample, grid.time_s(grid.steps), &recording))
    }

    /// The coupled arm of every case and the distinct uncoupled arms (see
    /// [`Simulation::run_sample`]).
    fn arms(
        &self,
        aircraft: &AircraftData,
        cases: &[&RunCase],
        grid: TimeGrid,
        record: bool,
    ) -> Result<Arms, Case1967Error> {
        let (step, t_star) = (grid.step_asec, grid.t_star_s);
        let mut arms = Arms {
            coupled: Vec::with_capacity(cases.len()),
            uncoupled: Vec::new(),
            uncoupled_of: Vec::with_capacity(cases.len()),
        };
        for case in cases {
            arms.coupled.push(self.arm(
                aircraft,
                case,
                self.config.coupled_kappa,
                step,
                t_star,
                record,
            )?);
            let candidate = self.arm(aircraft, case, 0.0, step, t_star, record)?;
            match arms
                .uncoupled
                .iter()
                .position(|u| u.same_uncoupled_lateral(&candidate))
            {
                Some(i) => arms.uncoupled_of.push(i),
                None => {
                    arms.uncoupled_of.push(arms.uncoupled.len());
                    arms.uncoupled.push(candidate);
                }
            }
        }
        Ok(arms)
    }

    /// Advances every arm over the grid on the unit gusts of `sample`,
    /// recording every `record_every`-th step if asked.
    fn advance(
        &self,
        arms: &mut Arms,
        bank: &GustFilterBank,
        sample: GustSampleId,
        grid: TimeGrid,
        record_every: Option<usize>,
    ) -> Recording {
        let mut recording = Recording::default();
        let mut generator = UnitGustGenerator::new(bank, sample.rng(self.base_seed));
        let mut start = generator.current();
        for k in 0..grid.steps {
            let unit = [start, generator.advance(), generator.advance()];
            let time_s = grid.time_s(k + 1);
            let plain = time_s > self.config.burn_in_s;
            for arm in arms.all_mut() {
                arm.step(
                    &unit,
                    grid.step_asec,
                    time_s,
                    plain,
                    &self.config.divergence,
                );
            }
            if record_every.is_some_and(|n| k % n.max(1) == 0) {
                for arm in arms.all_mut() {
                    arm.record_history();
                }
                recording.times_s.push(time_s);
                recording.gusts.push(unit[2]);
            }
            start = unit[2];
        }
        recording
    }

    /// Every case's pair outcome, and its time history if recorded.
    fn outcome(
        &self,
        cases: &[&RunCase],
        arms: &Arms,
        sample: GustSampleId,
        duration_s: f64,
        recording: &Recording,
    ) -> SampleOutcome {
        let mut pairs = Vec::with_capacity(cases.len());
        let mut histories = Vec::new();
        for ((case, c), &u) in cases.iter().zip(&arms.coupled).zip(&arms.uncoupled_of) {
            let u = &arms.uncoupled[u];
            let coupled_outcome = c.meters.outcome(c.divergence);
            let mut uncoupled_outcome = u.meters.outcome(u.divergence);
            with_alpha_of(&mut uncoupled_outcome, &coupled_outcome);
            pairs.push(PairOutcome {
                case_id: case.id.clone(),
                sample,
                base_seed: self.base_seed,
                duration_s,
                coupled: coupled_outcome,
                uncoupled: uncoupled_outcome,
            });
            histories.extend(case_history(case, c, u, recording));
        }
        SampleOutcome { pairs, histories }
    }

    fn arm(
        &self,
        aircraft: &AircraftData,
        case: &RunCase,
        kappa: f64,
        step_asec: f64,
        t_star: f64,
        record: bool,
    ) -> Result<Arm, Case1967Error> {
        let model = Eq27Model::new(aircraft, &case.condition, &self.variants)?;
        let equilibrium = model.equilibrium()?;
        let scaling = GustScaling::new(
            aircraft,
            &self.data.program,
            case.scale_ft,
            case.correlation_rho,
            self.variants.pg_level,
        )?;
        let averaging_asec = self.data.program.averaging_time_s.value / t_star;
        let circuit = RunningMeanVariance::new(averaging_asec, step_asec)?;
        let batch_length = (self.config.batch_length_s / t_star / step_asec).round() as u64;
        Ok(Arm {
            model,
            scaling,
            equilibrium,
            kappa,
            state: equilibrium,
            meters: Meters::new(circuit, batch_length),
            divergence: None,
            history: record.then(ArmHistory::default),
        })
    }
}

/// Figs 4–6: coupled and uncoupled time histories of one case with the
/// running mean and variance, on replicate gust sample `index`, every
/// `record_every`-th RK4 step. The same simulation settings and index as a
/// program run give the same sample.
pub fn time_history(
    simulation: &Simulation,
    case: &RunCase,
    index: u32,
    duration_s: f64,
    record_every: usize,
) -> Result<TimeHistory, Case1967Error> {
    simulation
        .run_sample(
            &[case],
            SampleKind::Replicate,
            index,
            duration_s,
            Some(record_every),
        )?
        .histories
        .pop()
        .ok_or_else(|| Case1967Error::Numerical("no history recorded".into()))
}
