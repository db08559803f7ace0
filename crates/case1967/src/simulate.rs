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
//!
//! Up to [`LANES`] replicate samples are advanced together, one per lane of
//! structure-of-arrays states, so that the compiler vectorises across
//! replicates; every lane performs the operations of a lone run in the same
//! order, so a sample's results do not depend on its lane or neighbours.

use super::data::{AircraftData, CaseData, VariantSet};
use super::gusts::{
    scale_ft_key, GustFilterBank, GustSampleId, GustScaling, SampleKind, UnitGust,
    UnitGustGenerator,
};
use super::model::{Eq27Model, GustInputs, Lanes, State, StateLanes, LANES};
use super::program::RunCase;
use super::response::{ResponseSet, Variable};
use super::Case1967Error;
use mavpc_numerics::turbulence::{rk4_step_sampled_lanes, Rk4Stage, RunningMeanVariance};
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
    /// States × RK4 steps simulated for this sample (every arm): the unit
    /// of the simulation's cost.
    pub state_steps: u64,
}

const N_VAR: usize = Variable::ALL.len();
/// One value per variable and lane.
type VariableLanes = [Lanes; N_VAR];

/// Case's circuits plus the plain and batch statistics of one arm in one
/// lane, as read at the end of a run.
#[derive(Debug, Clone)]
struct Meters {
    circuits: [RunningMeanVariance; N_VAR],
    sum: [f64; N_VAR],
    sum_sq: [f64; N_VAR],
    count: u64,
    peak: [f64; N_VAR],
    max_mean: [f64; N_VAR],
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

/// The meters of one arm in every lane (structure of arrays).
#[derive(Debug, Clone)]
struct MeterLanes {
    /// The circuit's weight and zero start.
    circuit: RunningMeanVariance,
    mean: VariableLanes,
    variance: VariableLanes,
    sum: VariableLanes,
    sum_sq: VariableLanes,
    count: u64,
    peak: VariableLanes,
    max_mean: VariableLanes,
    batch_sum: VariableLanes,
    batch_sum_sq: VariableLanes,
    batch_count: u64,
    batch_length: u64,
    batches: Vec<[ResponseSet<f64>; LANES]>,
}

impl MeterLanes {
    fn new(circuit: RunningMeanVariance, batch_length: u64) -> Self {
        let zero = [[0.0; LANES]; N_VAR];
        Self {
            circuit,
            mean: [[circuit.mean(); LANES]; N_VAR],
            variance: [[circuit.variance(); LANES]; N_VAR],
            sum: zero,
            sum_sq: zero,
            count: 0,
            peak: zero,
            max_mean: zero,
            batch_sum: zero,
            batch_sum_sq: zero,
            batch_count: 0,
            batch_length,
            batches: Vec::new(),
        }
    }

    /// Records one sample of deviations in every lane; `plain` after the
    /// burn-in.
    #[allow(
        clippy::needless_range_loop,
        reason = "lanes index several arrays in lockstep"
    )]
    #[inline(always)]
    fn record(&mut self, deviation: &VariableLanes, plain: bool) {
        let weight = self.circuit.weight();
        for (i, d) in deviation.iter().enumerate() {
            for l in 0..LANES {
                let (mean, variance) = (&mut self.mean[i][l], &mut self.variance[i][l]);
                RunningMeanVariance::update_parts(weight, mean, variance, d[l]);
                self.max_mean[i][l] = self.max_mean[i][l].max(mean.abs());
            }
        }
        if !plain {
            return;
        }
        for (i, d) in deviation.iter().enumerate() {
            for l in 0..LANES {
                self.sum[i][l] += d[l];
                self.sum_sq[i][l] += d[l] * d[l];
                self.peak[i][l] = self.peak[i][l].max(d[l].abs());
            }
        }
        self.count += 1;
        if self.batch_length > 0 {
            self.record_batch(deviation);
        }
    }

    #[allow(
        clippy::needless_range_loop,
        reason = "lanes index several arrays in lockstep"
    )]
    fn record_batch(&mut self, deviation: &VariableLanes) {
        for (i, d) in deviation.iter().enumerate() {
            for l in 0..LANES {
                self.batch_sum[i][l] += d[l];
                self.batch_sum_sq[i][l] += d[l] * d[l];
            }
        }
        self.batch_count += 1;
        if self.batch_count == self.batch_length {
            let (s, s2, n) = (&self.batch_sum, &self.batch_sum_sq, self.batch_count);
            self.batches.push(std::array::from_fn(|l| {
                ResponseSet::from_fn(|v| rms_about_mean(s[v.position()][l], s2[v.position()][l], n))
            }));
            self.batch_sum = [[0.0; LANES]; N_VAR];
            self.batch_sum_sq = [[0.0; LANES]; N_VAR];
            self.batch_count = 0;
        }
    }

    /// The meters of lane `l`.
    fn lane(&self, l: usize) -> Meters {
        let at = |m: &VariableLanes| std::array::from_fn(|i| m[i][l]);
        Meters {
            circuits: std::array::from_fn(|i| {
                self.circuit
                    .with_initial(self.mean[i][l], self.variance[i][l])
            }),
            sum: at(&self.sum),
            sum_sq: at(&self.sum_sq),
            count: self.count,
            peak: at(&self.peak),
            max_mean: at(&self.max_mean),
            batches: self.batches.iter().map(|b| b[l].clone()).collect(),
        }
    }
}

/// What a history records of one arm in one lane at one step.
#[derive(Debug, Clone, Copy)]
struct HistoryPoint {
    response: [f64; N_VAR],
    mean: [f64; N_VAR],
    variance: [f64; N_VAR],
}

/// A lane stopped by a divergence: its outcome and history point, frozen at
/// the step the divergence was detected (the lane's arithmetic goes on, and
/// is ignored).
#[derive(Debug, Clone)]
struct Stopped {
    outcome: ArmOutcome,
    point: HistoryPoint,
}

/// One arm in every lane: a model, its gust scaling, the states, coupling
/// factor, meters and stopped lanes.
#[derive(Debug, Clone)]
struct Arm {
    model: Eq27Model,
    scaling: GustScaling,
    equilibrium: State,
    kappa: f64,
    state: StateLanes,
    meters: MeterLanes,
    stopped: [Option<Stopped>; LANES],
    /// One per lane, when recording.
    history: Option<Vec<ArmHistory>>,
}

impl Arm {
    /// One RK4 step of every lane on the unit gusts at its start, middle
    /// and end.
    #[inline(always)]
    fn step(
        &mut self,
        unit: &[[UnitGust; LANES]; 3],
        step_asec: f64,
        time_s: f64,
        plain: bool,
        criteria: &DivergenceCriteria,
    ) {
        // Not `unit.map`, which the optimiser does not inline here.
        let gusts = [
            self.scaling.apply_lanes(&unit[0]),
            self.scaling.apply_lanes(&unit[1]),
            self.scaling.apply_lanes(&unit[2]),
        ];
        let (model, kappa) = (&self.model, self.kappa);
        self.state = rk4_step_sampled_lanes(&self.state, step_asec, |stage, x| {
            let g = match stage {
                Rk4Stage::Start => &gusts[0],
                Rk4Stage::Middle => &gusts[1],
                Rk4Stage::End => &gusts[2],
            };
            model.derivative_lanes(x, g, kappa)
        });
        let mut deviation: VariableLanes = [[0.0; LANES]; N_VAR];
        for (d, v) in deviation.iter_mut().zip(Variable::ALL) {
            let k = v.state_index();
            for (d, x) in d.iter_mut().zip(&self.state[k]) {
                *d = x - self.equilibrium[k];
            }
        }
        self.meters.record(&deviation, plain);
        if beyond_criteria(&deviation, &self.meters.mean, criteria) {
            self.stop_divergent(&deviation, time_s, criteria);
        }
    }

    /// Freezes every lane not yet stopped that diverged at this step.
    #[allow(
        clippy::needless_range_loop,
        reason = "lanes index several arrays in lockstep"
    )]
    #[cold]
    fn stop_divergent(
        &mut self,
        deviation: &VariableLanes,
        time_s: f64,
        criteria: &DivergenceCriteria,
    ) {
        for l in 0..LANES {
            if self.stopped[l].is_some() {
                continue;
            }
            let d = std::array::from_fn(|i| deviation[i][l]);
            let mean = std::array::from_fn(|i| self.meters.mean[i][l]);
            if let Some(divergence) = detect_divergence(&d, &mean, time_s, criteria) {
                self.stopped[l] = Some(Stopped {
                    outcome: self.meters.lane(l).outcome(Some(divergence)),
                    point: self.point(l),
                });
            }
        }
    }

    /// The history point of lane `l` now.
    fn point(&self, l: usize) -> HistoryPoint {
        HistoryPoint {
            response: std::array::from_fn(|i| {
                let k = Variable::ALL[i].state_index();
                self.state[k][l] - self.equilibrium[k]
            }),
            mean: std::array::from_fn(|i| self.meters.mean[i][l]),
            variance: std::array::from_fn(|i| self.meters.variance[i][l]),
        }
    }

    /// The outcome of lane `l`.
    fn outcome(&self, l: usize) -> ArmOutcome {
        match &self.stopped[l] {
            Some(stopped) => stopped.outcome.clone(),
            None => self.meters.lane(l).outcome(None),
        }
    }

    fn record_history(&mut self) {
        let points: [HistoryPoint; LANES] = std::array::from_fn(|l| match &self.stopped[l] {
            Some(stopped) => stopped.point,
            None => self.point(l),
        });
        if let Some(histories) = self.history.as_mut() {
            for (h, p) in histories.iter_mut().zip(&points) {
                for (i, v) in Variable::ALL.iter().enumerate() {
                    h.response.get_mut(*v).push(p.response[i]);
                    h.running_mean.get_mut(*v).push(p.mean[i]);
                    h.running_variance.get_mut(*v).push(p.variance[i]);
                }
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

/// Whether any lane is beyond the divergence criteria (or not finite): the
/// vectorisable test ahead of [`detect_divergence`], true exactly when
/// that finds a divergence in some lane.
#[inline(always)]
fn beyond_criteria(
    deviation: &VariableLanes,
    mean: &VariableLanes,
    criteria: &DivergenceCriteria,
) -> bool {
    let mut beyond = false;
    for (d, m) in deviation.iter().zip(mean) {
        for (d, m) in d.iter().zip(m) {
            let (d, m) = (d.abs(), m.abs());
            beyond |= (d > criteria.max_abs_deviation)
                | d.is_nan()
                | (m > criteria.max_abs_running_mean)
                | m.is_nan();
        }
    }
    beyond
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
    means: &[f64; N_VAR],
    time_s: f64,
    criteria: &DivergenceCriteria,
) -> Option<Divergence> {
    deviation.iter().enumerate().find_map(|(i, &d)| {
        let mean = means[i];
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

/// The recorded steps: their times and unit gusts (per lane).
#[derive(Default)]
struct Recording {
    times_s: Vec<f64>,
    gusts: Vec<[UnitGust; LANES]>,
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
    lane: usize,
) -> Option<TimeHistory> {
    let ch = coupled.history.as_ref()?.get(lane)?;
    let mut uh = uncoupled.history.as_ref()?.get(lane)?.clone();
    uh.response.alpha.clone_from(&ch.response.alpha);
    uh.running_mean.alpha.clone_from(&ch.running_mean.alpha);
    uh.running_variance
        .alpha
        .clone_from(&ch.running_variance.alpha);
    let gusts: Vec<GustInputs> = recording
        .gusts
        .iter()
        .map(|g| coupled.scaling.apply(&g[lane]))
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
        self.run_samples(cases, kind, &[index], duration_s, record_every)?
            .pop()
            .ok_or_else(|| Case1967Error::Numerical("no sample simulated".into()))
    }

    /// [`Simulation::run_sample`] for up to [`LANES`] samples (`indices`)
    /// advanced together, one per lane; the outcomes in the order of
    /// `indices`, each the same as alone.
    pub fn run_samples(
        &self,
        cases: &[&RunCase],
        kind: SampleKind,
        indices: &[u32],
        duration_s: f64,
        record_every: Option<usize>,
    ) -> Result<Vec<SampleOutcome>, Case1967Error> {
        if indices.is_empty() || indices.len() > LANES {
            return Err(Case1967Error::InvalidSetting {
                name: "sample indices",
                reason: format!(
                    "expected 1 to {LANES} samples advanced together, got {}",
                    indices.len()
                ),
            });
        }
        let first = one_aircraft_and_scale(cases)?;
        let aircraft = self.data.aircraft(first.aircraft)?;
        let scale_ft = scale_ft_key(first.scale_ft)?;
        let samples: Vec<GustSampleId> = indices
            .iter()
            .map(|&index| GustSampleId {
                kind,
                aircraft: first.aircraft,
                scale_ft,
                index,
            })
            .collect();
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
        let recording = self.advance(&mut arms, &bank, &samples, grid, record_every)?;
        let duration_s = grid.time_s(grid.steps);
        let state_steps = ((arms.coupled.len() + arms.uncoupled.len()) * 6 * grid.steps) as u64;
        Ok(samples
            .iter()
            .enumerate()
            .map(|(lane, &sample)| SampleOutcome {
                state_steps,
                ..self.outcome(cases, &arms, sample, lane, duration_s, &recording)
            })
            .collect())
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

    /// Advances every arm over the grid on the unit gusts of `samples` (one
    /// per lane; lanes beyond them see no gust and are ignored), recording
    /// every `record_every`-th step if asked.
    fn advance(
        &self,
        arms: &mut Arms,
        bank: &GustFilterBank,
        samples: &[GustSampleId],
        grid: TimeGrid,
        record_every: Option<usize>,
    ) -> Result<Recording, Case1967Error> {
        let mut recording = Recording::default();
        let mut generators = samples
            .iter()
            .map(|s| UnitGustGenerator::new(bank, s.rng(self.base_seed)))
            .collect::<Result<Vec<_>, _>>()?;
        let mut start = [UnitGust::default(); LANES];
        for (s, g) in start.iter_mut().zip(&generators) {
            *s = g.current();
        }
        for k in 0..grid.steps {
            let mut unit = [
                start,
                [UnitGust::default(); LANES],
                [UnitGust::default(); LANES],
            ];
            for (l, g) in generators.iter_mut().enumerate() {
                unit[1][l] = g.advance();
                unit[2][l] = g.advance();
            }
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
        Ok(recording)
    }

    /// Every case's pair outcome in `lane`, and its time history if
    /// recorded.
    fn outcome(
        &self,
        cases: &[&RunCase],
        arms: &Arms,
        sample: GustSampleId,
        lane: usize,
        duration_s: f64,
        recording: &Recording,
    ) -> SampleOutcome {
        let mut pairs = Vec::with_capacity(cases.len());
        let mut histories = Vec::new();
        for ((case, c), &u) in cases.iter().zip(&arms.coupled).zip(&arms.uncoupled_of) {
            let u = &arms.uncoupled[u];
            let coupled_outcome = c.outcome(lane);
            let mut uncoupled_outcome = u.outcome(lane);
            with_alpha_of(&mut uncoupled_outcome, &coupled_outcome);
            pairs.push(PairOutcome {
                case_id: case.id.clone(),
                sample,
                base_seed: self.base_seed,
                duration_s,
                coupled: coupled_outcome,
                uncoupled: uncoupled_outcome,
            });
            histories.extend(case_history(case, c, u, recording, lane));
        }
        SampleOutcome {
            pairs,
            histories,
            state_steps: 0,
        }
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
            state: std::array::from_fn(|k| [equilibrium[k]; LANES]),
            meters: MeterLanes::new(circuit, batch_length),
            stopped: std::array::from_fn(|_| None),
            history: record.then(|| vec![ArmHistory::default(); LANES]),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::tests::case_data;
    use crate::data::VariantSet;
    use crate::program::program_of_runs;
    use mavpc_numerics::turbulence::rk4_step_sampled;

    /// What the straightforward implementation measures of one arm.
    #[derive(Debug)]
    struct Reference {
        circuit_mean: [f64; N_VAR],
        circuit_rms: [f64; N_VAR],
        rms_about_equilibrium: [f64; N_VAR],
        peak: [f64; N_VAR],
        divergence_time_s: Option<f64>,
    }

    impl Reference {
        /// The same quantities read from an arm outcome of the simulation.
        fn of(outcome: &ArmOutcome) -> Self {
            let at = |s: &ResponseSet<f64>| Variable::ALL.map(|v| *s.get(v));
            Self {
                circuit_mean: at(&outcome.circuit_mean),
                circuit_rms: at(&outcome.circuit_rms),
                rms_about_equilibrium: at(&outcome.rms_about_equilibrium),
                peak: at(&outcome.peak_deviation),
                divergence_time_s: outcome.divergence.map(|d| d.time_s),
            }
        }

        /// Equal to the bit in the variables `from` on (NaN included).
        fn same_bits(&self, other: &Self, from: usize) -> bool {
            let same = |x: &[f64; N_VAR], y: &[f64; N_VAR]| {
                x[from..]
                    .iter()
                    .zip(&y[from..])
                    .all(|(x, y)| x.to_bits() == y.to_bits())
            };
            same(&self.circuit_mean, &other.circuit_mean)
                && same(&self.circuit_rms, &other.circuit_rms)
                && same(&self.rms_about_equilibrium, &other.rms_about_equilibrium)
                && same(&self.peak, &other.peak)
                && self.divergence_time_s == other.divergence_time_s
        }
    }

    /// One arm of one run, one step at a time, with nalgebra's RK4 step on
    /// the scalar right-hand side and the scalar circuits: the algorithm
    /// before the lanes, written plainly.
    fn reference_arm(
        sim: &Simulation,
        case: &RunCase,
        kappa: f64,
        index: u32,
        duration_s: f64,
    ) -> Reference {
        let aircraft = sim.data.aircraft(case.aircraft).unwrap();
        let t_star = sim.variants.time_unit_s(aircraft);
        let k0 = aircraft.break_frequency_k0(case.scale_ft);
        let h = sim.config.gust_step_asec(k0);
        let step = 2.0 * h;
        let bank = GustFilterBank::new(k0, h).unwrap();
        let model = Eq27Model::new(aircraft, &case.condition, &sim.variants).unwrap();
        let equilibrium = model.equilibrium().unwrap();
        let program = &sim.data.program;
        let scaling = GustScaling::new(
            aircraft,
            program,
            case.scale_ft,
            case.correlation_rho,
            sim.variants.pg_level,
        )
        .unwrap();
        let sample = GustSampleId {
            kind: SampleKind::Replicate,
            aircraft: case.aircraft,
            scale_ft: scale_ft_key(case.scale_ft).unwrap(),
            index,
        };
        let mut generator = UnitGustGenerator::new(&bank, sample.rng(sim.base_seed)).unwrap();
        let circuit =
            RunningMeanVariance::new(program.averaging_time_s.value / t_star, step).unwrap();
        let mut circuits = [circuit; N_VAR];
        let (mut sum_sq, mut peak, mut count) = ([0.0; N_VAR], [0.0; N_VAR], 0u64);
        let mut x = equilibrium;
        let mut start = generator.current();
        let mut divergence_time_s = None;
        for k in 0..(duration_s / t_star / step).round() as usize {
            let unit = [start, generator.advance(), generator.advance()];
            let g = unit.map(|u| scaling.apply(&u));
            x = rk4_step_sampled(&x, step, |stage, x| {
                let g = match stage {
                    Rk4Stage::Start => &g[0],
                    Rk4Stage::Middle => &g[1],
                    Rk4Stage::End => &g[2],
                };
                model.derivative(x, g, kappa)
            });
            let time_s = (k + 1) as f64 * step * t_star;
            let plain = time_s > sim.config.burn_in_s;
            count += u64::from(plain);
            let mut diverged = false;
            for (i, v) in Variable::ALL.iter().enumerate() {
                let d = x[v.state_index()] - equilibrium[v.state_index()];
                circuits[i].update(d);
                if plain {
                    sum_sq[i] += d * d;
                    peak[i] = f64::max(peak[i], d.abs());
                }
                let m = circuits[i].mean();
                let limits = &sim.config.divergence;
                diverged |= !d.is_finite()
                    || !m.is_finite()
                    || d.abs() > limits.max_abs_deviation
                    || m.abs() > limits.max_abs_running_mean;
            }
            if diverged {
                divergence_time_s = Some(time_s);
                break;
            }
            start = unit[2];
        }
        Reference {
            circuit_mean: circuits.map(|c| c.mean()),
            circuit_rms: circuits.map(|c| c.rms()),
            rms_about_equilibrium: sum_sq.map(|s| (s / count as f64).sqrt()),
            peak,
            divergence_time_s,
        }
    }

    /// Lanes advanced together give, in every lane, the straightforward run
    /// of that lane's sample to the last bit: for coupled arms, for
    /// uncoupled arms (whose α is the coupled one's, so only the lateral
    /// variables are compared), and with lanes stopped at different steps by
    /// the divergence test.
    #[test]
    fn lanes_reproduce_the_straightforward_run() {
        let data = case_data();
        let program = program_of_runs(&data);
        // Aircraft 2 at 500 ft: the first case owns the shared uncoupled
        // arm, the last (ρ = 1) its own.
        let cases: Vec<&RunCase> = program
            .cases
            .iter()
            .filter(|c| c.aircraft == 2 && c.scale_ft == 500.0)
            .collect();
        assert_eq!(cases.last().unwrap().correlation_rho, 1.0);
        let (duration_s, indices) = (120.0, [5, 2, 9]);
        for max_abs_deviation in [50.0, 0.05] {
            let mut config = SimulationConfig::default();
            config.divergence.max_abs_deviation = max_abs_deviation;
            let sim = Simulation {
                data: &data,
                variants: VariantSet::default(),
                config,
                base_seed: 1967,
            };
            let outcomes = sim
                .run_samples(&cases, SampleKind::Replicate, &indices, duration_s, None)
                .unwrap();
            let mut stops = Vec::new();
            for (outcome, &index) in outcomes.iter().zip(&indices) {
                for i in [0, cases.len() - 1] {
                    let (case, pair) = (cases[i], &outcome.pairs[i]);
                    assert_eq!(pair.case_id, case.id);
                    for (kappa, arm, from) in [(1.0, &pair.coupled, 0), (0.0, &pair.uncoupled, 1)] {
                        let reference = reference_arm(&sim, case, kappa, index, duration_s);
                        let got = Reference::of(arm);
                        assert!(
                            got.same_bits(&reference, from),
                            "{} κ = {kappa}, sample {index}: {got:?} against {reference:?}",
                            case.id
                        );
                        stops.push(reference.divergence_time_s);
                    }
                }
            }
            if max_abs_deviation < 1.0 {
                assert!(stops.iter().all(Option::is_some));
                assert!(stops.windows(2).any(|w| w[0] != w[1]), "{stops:?}");
            } else {
                assert!(stops.iter().all(Option::is_none));
            }
        }
    }
}
