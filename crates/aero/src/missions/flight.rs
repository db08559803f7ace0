//! The vehicles that fly the missions: moment providers for Algorithm 7.2 and
//! path samplers for its Monte Carlo check.
//!
//! - [`PointMassFlight`]: the constant-velocity demonstrator of Section 7.3
//!   with a Gaussian (u, v). Its dynamics are linear and deterministic, so the
//!   mean and covariance propagate exactly and the state stays Gaussian.
//! - [`PcClosedLoopFlight`]: the GenMAV closed loop of Chapter 8 (Eq 8-2 under
//!   the Eq 8-9 tracker, with the Eq 3-56 position kinematics) expanded in
//!   Hermite polynomials of the germ ξ, I = mean + sd·ξ (Eq 8-10). Moments of
//!   x_E, y_E, φ and every other state come jointly from the PC coefficients.
//!
//! Both implement [`MissionFlight`]; [`evaluate_mission`] runs Algorithm 7.2
//! on any of them, [`monte_carlo_mission`] counts the same events on
//! sampled paths and [`germ_space_mission`] measures them exactly on the PC
//! surrogate as sets of germ values.

use super::{GaussianInitialState, Mission, RandomPcInitialConditions};
use mavpc_numerics::control::{
    constant_velocity_vehicle, ControlError, DiscreteSimulation, InputSignal, TimeGrid,
    REFERENCE_FLIGHT_INPUT, X_EARTH_STATE, Y_EARTH_STATE,
};
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Vector};
use mavpc_numerics::polychaos::{
    expand, statistics, Basis, Family, Normalization, RandomParameter,
};
use mavpc_numerics::probability::{
    evaluate_tree, event_mask, events_from_screening, germ_space_probabilities,
    match_hermite_coefficients, monte_carlo_counts, sample_rng, screen_zones, ConditionedState,
    EventGeometry, EventRule, GermSpaceOptions, GermSpaceProbabilities, MomentTrajectory,
    MonteCarloCounts, PathEvent, PathOptions, PathVariables, ProbabilityTree, Reconstruction,
    SampledPath, ScreenedZone,
};
use rand_distr::{Distribution, StandardNormal};

/// Roll angle, the third path variable (sensing targets bound it).
pub const ROLL_STATE: &str = "phi";
/// The germ ξ, carried as a variable of the PC moment trajectories so that
/// conditioning keeps each state's covariance with it: Eq 7-20 fixes a
/// coefficient set only up to ξ → −ξ, and that covariance picks the sign.
pub const GERM_VARIABLE: &str = "xi";

/// The path variables (x, y, roll) every flight provides.
pub fn path_variables() -> PathVariables {
    PathVariables {
        x: X_EARTH_STATE.into(),
        y: Y_EARTH_STATE.into(),
        roll: ROLL_STATE.into(),
    }
}

/// Errors of setting up or flying a mission.
#[derive(Debug, thiserror::Error)]
pub enum FlightError {
    #[error("vehicle model: {0}")]
    Control(#[from] ControlError),
    #[error("polynomial chaos: {0}")]
    PolyChaos(#[from] mavpc_numerics::polychaos::PolyChaosError),
    #[error("path evaluation: {0}")]
    Probability(#[from] mavpc_numerics::probability::ProbabilityError),
    #[error("{0}")]
    Setup(String),
}

/// A vehicle flying a mission's time grid.
pub trait MissionFlight: Sync {
    /// Moments of every variable from t = 0 (the root of Algorithm 7.2).
    fn root(&self) -> &MomentTrajectory;

    /// Algorithm 7.2's "Project joint pdf segments onto φi's to produce
    /// conditional initial conditions; Simulate PPC under new initial
    /// conditions": the moments from the grid time nearest
    /// `state.restart_time_s`, started from the conditioned state.
    fn resimulate(
        &self,
        state: &ConditionedState,
        matched_moments: usize,
    ) -> Result<MomentTrajectory, String>;

    /// One Monte Carlo path from stream `index` of `seed` (the random inputs
    /// of the model drawn from their distribution).
    fn sample_path(&self, seed: u64, index: u64) -> Result<SampledPath, String>;

    /// For a PC model: the expansion itself evaluated at germ value `xi`, the
    /// path x(t, ξ) = Σ_k c_k(t) He_k(ξ) of the surrogate. None for other models.
    fn surrogate_path(&self, _xi: f64) -> Option<SampledPath> {
        None
    }
}

/// Grid index nearest `t_s`, kept at least one step before the end so that a
/// restarted trajectory has two times.
fn restart_index(grid: &TimeGrid, t_s: f64) -> usize {
    let k = ((t_s - grid.start_s) / grid.dt_s).round().max(0.0) as usize;
    k.min(grid.n_steps.saturating_sub(1))
}

/// Section 7.3's demonstrator: ẋ_E = U + u, ẏ_E = v, (u, v) Gaussian and
/// constant along each path. Re-simulation propagates the conditioned mean
/// and covariance (two moments: exact for the linear dynamics, Gaussian by
/// assumption afterwards).
pub struct PointMassFlight {
    propagator: GaussianPropagator,
    grid: TimeGrid,
    mean0: Vector,
    /// Lower Cholesky factor of the (u, v) covariance.
    velocity_factor: Matrix,
    root: MomentTrajectory,
}

/// Exact mean and covariance propagation of a deterministic linear model.
struct GaussianPropagator {
    simulation: DiscreteSimulation,
    variables: Vec<String>,
}

impl GaussianPropagator {
    fn propagate(&self, start: usize, mean: &Vector, cov: &Matrix) -> MomentTrajectory {
        let (means, covs) = self.simulation.propagate_moments(start, mean, cov);
        MomentTrajectory::gaussian(
            self.variables.clone(),
            self.simulation.times_s[start..].to_vec(),
            &means,
            covs,
        )
    }
}

impl PointMassFlight {
    pub fn new(
        speed_m_s: f64,
        initial: &GaussianInitialState,
        grid: TimeGrid,
    ) -> Result<Self, FlightError> {
        let model = constant_velocity_vehicle(speed_m_s);
        let simulation = DiscreteSimulation::new(&model, &[InputSignal::Constant(1.0)], &grid)?;
        let variables: Vec<String> = model.states.iter().map(|s| s.name.clone()).collect();
        let [mu, mv] = initial.mean_m_s.value;
        let [su, sv] = initial.sd_m_s.value;
        let rho = initial.correlation.value;
        if !(su >= 0.0 && sv >= 0.0 && (-1.0..=1.0).contains(&rho)) {
            return Err(FlightError::Setup(format!(
                "initial state: sd ({su}, {sv}) and correlation {rho}: expected sd ≥ 0 and |ρ| ≤ 1"
            )));
        }
        let index = |name: &str| {
            model
                .state_index(name)
                .ok_or_else(|| ControlError::UnknownState(name.to_owned()))
        };
        let (iu, iv) = (index("u")?, index("v")?);
        let mut mean0 = Vector::zeros(model.n_states());
        mean0[iu] = mu;
        mean0[iv] = mv;
        let velocity_factor =
            Matrix::from_row_slice(2, 2, &[su, 0.0, rho * sv, sv * (1.0 - rho * rho).sqrt()]);
        let mut cov0 = Matrix::zeros(model.n_states(), model.n_states());
        let velocity_cov = &velocity_factor * velocity_factor.transpose();
        for (a, &ia) in [iu, iv].iter().enumerate() {
            for (b, &ib) in [iu, iv].iter().enumerate() {
                cov0[(ia, ib)] = velocity_cov[(a, b)];
            }
        }
        let propagator = GaussianPropagator {
            simulation,
            variables,
        };
        let root = propagator.propagate(0, &mean0, &cov0);
        Ok(Self {
            propagator,
            grid,
            mean0,
            velocity_factor,
            root,
        })
    }
}

impl MissionFlight for PointMassFlight {
    fn root(&self) -> &MomentTrajectory {
        &self.root
    }

    fn resimulate(&self, state: &ConditionedState, _: usize) -> Result<MomentTrajectory, String> {
        if state.variables != self.propagator.variables {
            return Err("conditioned state has other variables than the point mass".into());
        }
        let start = restart_index(&self.grid, state.restart_time_s);
        let mean = Vector::from_column_slice(&state.mean);
        Ok(self.propagator.propagate(start, &mean, &state.covariance))
    }

    fn sample_path(&self, seed: u64, index: u64) -> Result<SampledPath, String> {
        let mut rng = sample_rng(seed, index);
        let z = Vector::from_iterator(2, (0..2).map(|_| StandardNormal.sample(&mut rng)));
        let uv = &self.velocity_factor * z;
        let variables = &self.propagator.variables;
        let position = |name: &str| variables.iter().position(|v| v == name);
        let mut x0 = self.mean0.clone();
        for (name, value) in [("u", uv[0]), ("v", uv[1])] {
            let j =
                position(name).ok_or_else(|| format!("the point mass has no state `{name}`"))?;
            x0[j] += value;
        }
        let simulation = &self.propagator.simulation;
        let (x, y) = match (position(X_EARTH_STATE), position(Y_EARTH_STATE)) {
            (Some(x), Some(y)) => (x, y),
            _ => return Err("the point mass has no earth-frame position".into()),
        };
        let mut series = simulation.run_selected(&x0, &[x, y]).into_iter();
        let (x_m, y_m) = (
            series.next().unwrap_or_default(),
            series.next().unwrap_or_default(),
        );
        Ok(SampledPath {
            times_s: simulation.times_s.clone(),
            roll_rad: vec![0.0; x_m.len()],
            x_m,
            y_m,
        })
    }
}

/// The Chapter 8 closed loop expanded in probabilists' Hermite polynomials
/// He_0..He_p of ξ ~ N(0, 1) (Section 8.1: fifth order), I = mean + sd·ξ.
///
/// The expansion is the Galerkin projection of the parametric closed loop
/// (`control::parametric_tracking_loop`). Gains and B do not depend on I, so
/// this equals the plant's expansion closed with the Kronecker gains of
/// Eq 8-10 (and the expanded integrator), with the position rows added.
/// Deterministic inputs (ψ_cmd, the reference flight) enter the 0th
/// coefficients only; the coefficients are propagated exactly with a
/// first-order hold (the heading command is piecewise linear on the grid).
pub struct PcClosedLoopFlight {
    propagator: PcPropagator,
    parameter: RandomParameter,
    closed_loop: ParametricStateSpace,
    /// The deterministic inputs sampled on the grid (shared by every path).
    input_samples: Matrix,
    grid: TimeGrid,
    initial_coefficients: Vec<Vec<f64>>,
    /// Indices of x_E, y_E and φ among the states.
    path_states: [usize; 3],
    /// PC coefficients of x_E, y_E and φ from t = 0 (times × orders), the
    /// surrogate paths as functions of ξ.
    path_coefficients: [Matrix; 3],
    root: MomentTrajectory,
}

/// The deterministic inputs of the closed loop: ψ_cmd(t) = `heading` for the
/// command, 1 for the reference flight (which must be one of exactly two inputs).
fn deterministic_inputs(
    closed_loop: &ParametricStateSpace,
    heading: &InputSignal,
) -> Result<Vec<InputSignal>, FlightError> {
    if closed_loop.inputs.len() != 2
        || !closed_loop
            .inputs
            .iter()
            .any(|s| s.name == REFERENCE_FLIGHT_INPUT)
    {
        return Err(FlightError::Setup(format!(
            "closed loop inputs {:?}: expected the heading command and `{REFERENCE_FLIGHT_INPUT}`",
            closed_loop
                .inputs
                .iter()
                .map(|s| s.name.as_str())
                .collect::<Vec<_>>()
        )));
    }
    Ok(closed_loop
        .inputs
        .iter()
        .map(|s| {
            if s.name == REFERENCE_FLIGHT_INPUT {
                InputSignal::Constant(1.0)
            } else {
                heading.clone()
            }
        })
        .collect())
}

/// Indices of x_E, y_E and φ among `state_names`.
fn path_state_indices(state_names: &[String]) -> Result<[usize; 3], ControlError> {
    let index = |name: &str| {
        state_names
            .iter()
            .position(|s| s == name)
            .ok_or_else(|| ControlError::UnknownState(name.to_owned()))
    };
    Ok([
        index(X_EARTH_STATE)?,
        index(Y_EARTH_STATE)?,
        index(ROLL_STATE)?,
    ])
}

/// The expanded system on the grid and the moments of its states.
struct PcPropagator {
    basis: Basis,
    simulation: DiscreteSimulation,
    state_names: Vec<String>,
    /// States whose skewness and excess kurtosis are computed (empty: none).
    higher_moment_states: Vec<usize>,
}

impl PcClosedLoopFlight {
    /// `closed_loop`: states incl. x_E, y_E and inputs [command, reference
    /// flight] as `parametric_tracking_loop` returns them; `heading`: ψ_cmd(t);
    /// `higher_moments`: also compute skewness and excess kurtosis for the
    /// power-normal reconstruction.
    ///
    /// Higher moments are given for the path variables x_E, y_E and φ only,
    /// the variables whose pdf Algorithm 7.2 integrates over bounds; the other
    /// states get NaN (not given), so they keep Gaussian marginals in the
    /// copula and their conditioned moments follow from their latent
    /// regression on the path variables. A power-normal marginal for all 13
    /// variables costs 13 Fleishman fits and 78 latent-correlation solves per
    /// crossing-time component (about 9 s per example instead of well under
    /// 1 s) for event probabilities that differ by less than 0.01.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        closed_loop: ParametricStateSpace,
        turbulence_mean_pct: f64,
        turbulence_sd_pct: f64,
        order: usize,
        heading: InputSignal,
        grid: TimeGrid,
        initial: &RandomPcInitialConditions,
        higher_moments: bool,
    ) -> Result<Self, FlightError> {
        let basis = Basis::new(Family::Hermite, order, Normalization::Monic)?;
        let parameter = RandomParameter::from_mean_std(
            Family::Hermite,
            turbulence_mean_pct,
            turbulence_sd_pct,
        )?;
        let inputs = deterministic_inputs(&closed_loop, &heading)?;
        let expanded = expand(&closed_loop, &basis, &parameter)?;
        let input_samples = DiscreteSimulation::sample_inputs(&inputs, &grid)?;
        let simulation =
            DiscreteSimulation::from_samples(&expanded.state_space, &input_samples, &grid)?;
        let state_names: Vec<String> = closed_loop.states.iter().map(|s| s.name.clone()).collect();
        let path_states = path_state_indices(&state_names)?;
        let names: Vec<&str> = state_names.iter().map(String::as_str).collect();
        let initial_coefficients = initial
            .draw(&names, basis.n_terms())
            .map_err(|e| FlightError::Setup(format!("initial conditions: {e}")))?;
        let propagator = PcPropagator {
            basis,
            simulation,
            state_names,
            higher_moment_states: if higher_moments {
                path_states.to_vec()
            } else {
                Vec::new()
            },
        };
        let history = propagator
            .simulation
            .run(&propagator.coefficient_vector(&initial_coefficients));
        let root = propagator.moments_of(0, &history);
        let terms = propagator.basis.n_terms();
        let path_coefficients = path_states
            .map(|j| Matrix::from_fn(history.len(), terms, |t, k| history[t][j * terms + k]));
        Ok(Self {
            propagator,
            parameter,
            closed_loop,
            input_samples,
            grid,
            initial_coefficients,
            path_states,
            path_coefficients,
            root,
        })
    }

    /// The seeded PC initial coefficients c_jk (state j, order k).
    pub fn initial_coefficients(&self) -> &[Vec<f64>] {
        &self.initial_coefficients
    }

    /// Names of the physical states, in the order of the coefficients.
    pub fn state_names(&self) -> &[String] {
        &self.propagator.state_names
    }

    /// The parametric closed loop being expanded.
    pub fn closed_loop(&self) -> &ParametricStateSpace {
        &self.closed_loop
    }
}

impl PcPropagator {
    /// State-major coefficient vector (state j, order k at j(p+1) + k).
    fn coefficient_vector(&self, coefficients: &[Vec<f64>]) -> Vector {
        Vector::from_iterator(
            coefficients.len() * self.basis.n_terms(),
            coefficients.iter().flatten().copied(),
        )
    }

    /// Moments of the states and the germ along the PC trajectory from grid
    /// index `start`: E = c_0, Cov = Σ_{k≥1} ⟨He_k²⟩ a_k b_k, Cov(·, ξ) = c_1,
    /// and skewness and excess kurtosis by Gauss quadrature for the
    /// `higher_moment_states` (NaN for the others, 0 for the Gaussian germ).
    fn moments_from(&self, start: usize, x0: &Vector) -> MomentTrajectory {
        self.moments_of(start, &self.simulation.run_from(start, x0))
    }

    /// [`Self::moments_from`] of a coefficient history that starts at grid index `start`.
    fn moments_of(&self, start: usize, history: &[Vector]) -> MomentTrajectory {
        let (n, terms) = (self.state_names.len(), self.basis.n_terms());
        let norms = self.basis.norms_squared();
        let mut means = Vec::with_capacity(history.len());
        let mut covariances = Vec::with_capacity(history.len());
        let mut skewness = Vec::new();
        let mut kurtosis = Vec::new();
        for x in history {
            let c = Matrix::from_fn(n, terms, |j, k| x[j * terms + k]);
            let mut cov = Matrix::zeros(n + 1, n + 1);
            for j in 0..n {
                for l in j..n {
                    let v: f64 = (1..terms).map(|k| norms[k] * c[(j, k)] * c[(l, k)]).sum();
                    cov[(j, l)] = v;
                    cov[(l, j)] = v;
                }
                cov[(j, n)] = norms[1] * c[(j, 1)];
                cov[(n, j)] = cov[(j, n)];
            }
            cov[(n, n)] = norms[1];
            let mut mean: Vec<f64> = (0..n).map(|j| c[(j, 0)]).collect();
            mean.push(0.0);
            if !self.higher_moment_states.is_empty() {
                let (mut s, mut k): (Vec<f64>, Vec<f64>) = (0..n)
                    .map(|j| {
                        if !self.higher_moment_states.contains(&j) {
                            return (f64::NAN, f64::NAN);
                        }
                        let row: Vec<f64> = (0..terms).map(|q| c[(j, q)]).collect();
                        statistics::moments(&self.basis, &row).map_or((0.0, 0.0), |m| {
                            (
                                m.skewness.unwrap_or(0.0),
                                m.kurtosis.map_or(0.0, |k| k - 3.0),
                            )
                        })
                    })
                    .unzip();
                s.push(0.0);
                k.push(0.0);
                skewness.push(s);
                kurtosis.push(k);
            }
            means.push(mean);
            covariances.push(cov);
        }
        let mut variables = self.state_names.clone();
        variables.push(GERM_VARIABLE.into());
        let higher = !self.higher_moment_states.is_empty();
        MomentTrajectory {
            variables,
            times_s: self.simulation.times_s[start..].to_vec(),
            means,
            covariances,
            skewness: higher.then_some(skewness),
            excess_kurtosis: higher.then_some(kurtosis),
        }
    }
}

impl MissionFlight for PcClosedLoopFlight {
    fn root(&self) -> &MomentTrajectory {
        &self.root
    }

    /// Eq 7-20 for every state: the coefficients matching its first
    /// `matched_moments` conditioned moments (at most p + 1), the sign of ξ
    /// chosen from its conditioned covariance with the germ.
    fn resimulate(
        &self,
        state: &ConditionedState,
        matched_moments: usize,
    ) -> Result<MomentTrajectory, String> {
        let position = |name: &str| {
            state
                .variables
                .iter()
                .position(|v| v == name)
                .ok_or_else(|| format!("conditioned state has no variable `{name}`"))
        };
        let germ = position(GERM_VARIABLE)?;
        let propagator = &self.propagator;
        let terms = propagator.basis.n_terms();
        let coefficients = propagator
            .state_names
            .iter()
            .map(|name| {
                let j = position(name)?;
                let k = matched_moments
                    .min(terms)
                    .min(state.central_moments[j].len() + 1)
                    .max(2);
                match_hermite_coefficients(
                    state.mean[j],
                    &state.central_moments[j][..k - 1],
                    terms,
                    Some(state.covariance[(j, germ)]),
                )
                .map(|fit| fit.coefficients)
                .map_err(|e| format!("state `{name}`: {e}"))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let start = restart_index(&self.grid, state.restart_time_s);
        Ok(propagator.moments_from(start, &propagator.coefficient_vector(&coefficients)))
    }

    /// ξ ~ N(0, 1), I = mean + sd·ξ, the initial state Σ_k c_jk He_k(ξ): the
    /// random model the expansion represents, simulated exactly at that I.
    fn sample_path(&self, seed: u64, index: u64) -> Result<SampledPath, String> {
        let mut rng = sample_rng(seed, index);
        let xi: f64 = StandardNormal.sample(&mut rng);
        let model = self.closed_loop.at(self.parameter.value(xi));
        let simulation = DiscreteSimulation::from_samples(&model, &self.input_samples, &self.grid)
            .map_err(|e| e.to_string())?;
        let he = self.propagator.basis.evaluate(xi);
        let x0 = Vector::from_iterator(
            self.initial_coefficients.len(),
            self.initial_coefficients
                .iter()
                .map(|c| c.iter().zip(&he).map(|(a, b)| a * b).sum::<f64>()),
        );
        let mut series = simulation.run_selected(&x0, &self.path_states).into_iter();
        let mut next = || series.next().unwrap_or_default();
        Ok(SampledPath {
            times_s: simulation.times_s.clone(),
            x_m: next(),
            y_m: next(),
            roll_rad: next(),
        })
    }

    fn surrogate_path(&self, xi: f64) -> Option<SampledPath> {
        let he = Vector::from_vec(self.propagator.basis.evaluate(xi));
        let [x, y, roll] = self
            .path_coefficients
            .each_ref()
            .map(|c| (c * &he).as_slice().to_vec());
        Some(SampledPath {
            times_s: self.grid.times(),
            x_m: x,
            y_m: y,
            roll_rad: roll,
        })
    }
}

/// Algorithm 7.2 on one mission: screening, POIs, the tree, and the moment
/// trajectory of every node (for the figures).
#[derive(Debug, Clone)]
pub struct MissionEvaluation {
    pub options: PathOptions,
    pub screened: Vec<ScreenedZone>,
    pub tree: ProbabilityTree,
    /// The root under `[]` and each re-simulation under its conditioning
    /// events (indices into `tree.events`), in the order they were run.
    pub trajectories: Vec<(Vec<usize>, MomentTrajectory)>,
}

impl MissionEvaluation {
    /// The moment trajectory of the node conditioned on `given`.
    pub fn trajectory(&self, given: &[usize]) -> Option<&MomentTrajectory> {
        self.trajectories
            .iter()
            .find(|(g, _)| g == given)
            .map(|(_, t)| t)
    }
}

/// Screens the mission's zones, finds their POIs and runs the
/// conditional-probability tree of Algorithm 7.2 with `reconstruction`.
pub fn evaluate_mission(
    flight: &dyn MissionFlight,
    mission: &Mission,
    reconstruction: Reconstruction,
) -> Result<MissionEvaluation, FlightError> {
    let options = mission.path_options(reconstruction);
    let vars = path_variables();
    let zones = mission.zones();
    let root = flight.root();
    let screened = screen_zones(root, &vars, &zones, &options)?;
    let events = events_from_screening(&zones, &screened, &vars);
    let mut trajectories = vec![(Vec::new(), root.clone())];
    let matched = options.matched_moments;
    let tree = evaluate_tree(root, events, &vars.x, &options, |state, given| {
        let next = flight.resimulate(state, matched)?;
        trajectories.push((given.to_vec(), next.clone()));
        Ok(next)
    })?;
    Ok(MissionEvaluation {
        options,
        screened,
        tree,
        trajectories,
    })
}

/// Monte Carlo counts of `events` on `n_samples` paths of `flight` (stream i
/// of `seed` for path i), under each of `rules`.
pub fn monte_carlo_mission(
    flight: &dyn MissionFlight,
    mission: &Mission,
    events: &[PathEvent],
    rules: &[EventRule],
    seed: u64,
    n_samples: u64,
) -> Result<Vec<MonteCarloCounts>, FlightError> {
    let geometry = event_geometry(mission, events)?;
    Ok(monte_carlo_counts(&geometry, rules, n_samples, |i| {
        flight.sample_path(seed, i)
    })?)
}

/// The events with the zone geometry the in-zone rule needs.
fn event_geometry(
    mission: &Mission,
    events: &[PathEvent],
) -> Result<Vec<EventGeometry>, FlightError> {
    let vars = path_variables();
    let zones = mission.zones();
    events
        .iter()
        .map(|e| {
            let zone = zones.iter().find(|z| z.name == e.name).ok_or_else(|| {
                FlightError::Setup(format!("event `{}` is not a zone of the mission", e.name))
            })?;
            Ok(EventGeometry {
                event: e.clone(),
                x_range_m: zone.x_range_m,
                y_variable: vars.y.clone(),
                roll_variable: vars.roll.clone(),
            })
        })
        .collect()
}

/// The events of `events` decided on `n_nodes` surrogate paths of `flight`
/// at the equal-probability germ nodes ξ_i = Φ⁻¹((i + ½)/n_nodes): a brute-force
/// germ grid whose count ratios are the midpoint-rule probabilities of the PC
/// model itself, with an error of at most 1/(2·n_nodes) per change of an
/// event's outcome along ξ. None if the flight has no germ expansion.
pub fn surrogate_mission(
    flight: &dyn MissionFlight,
    mission: &Mission,
    events: &[PathEvent],
    n_nodes: u64,
) -> Result<Option<MonteCarloCounts>, FlightError> {
    use statrs::distribution::{ContinuousCDF, Normal};
    if flight.surrogate_path(0.0).is_none() {
        return Ok(None);
    }
    let geometry = event_geometry(mission, events)?;
    let n = n_nodes.max(1);
    let mut counts = monte_carlo_counts(&geometry, &[EventRule::AtPositionOfInterest], n, |i| {
        let xi = Normal::standard().inverse_cdf((i as f64 + 0.5) / n as f64);
        flight
            .surrogate_path(xi)
            .ok_or_else(|| "no surrogate path".to_owned())
    })?;
    Ok(counts.pop())
}

/// The events of `events` (at their POIs, Eq 7-17) as sets of germ values of
/// the PC surrogate of `flight`, measured exactly (see
/// [`germ_space_probabilities`]). None if the flight has no germ expansion.
pub fn germ_space_mission(
    flight: &dyn MissionFlight,
    mission: &Mission,
    events: &[PathEvent],
    options: &GermSpaceOptions,
) -> Result<Option<GermSpaceProbabilities>, FlightError> {
    if flight.surrogate_path(0.0).is_none() {
        return Ok(None);
    }
    let geometry = event_geometry(mission, events)?;
    let names: Vec<String> = events.iter().map(|e| e.name.clone()).collect();
    let mask_at = |xi: f64| {
        flight.surrogate_path(xi).map_or(0, |path| {
            event_mask(&path, &geometry, EventRule::AtPositionOfInterest).0
        })
    };
    Ok(Some(germ_space_probabilities(&names, options, mask_at)?))
}
