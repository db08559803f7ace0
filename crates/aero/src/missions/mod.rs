//! Mission definitions of Sections 7.3, 8.3 and 8.4 as data
//! (`data/missions/*.yaml`): commanded heading, initial-condition
//! distributions, zones of interest, screening thresholds and success criteria.
//!
//! The dissertation gives the geometry only through figures and a few bounds in
//! the text, so every value carries its provenance ([`Provenance`]) and a note.
//! [`load_mission`] is the dedicated loader, the only file I/O of the module;
//! [`flight`] holds the vehicles that fly the missions and runs Algorithm 7.2
//! and its Monte Carlo check on them.

pub mod flight;

pub use flight::{
    evaluate_mission, germ_space_mission, monte_carlo_mission, path_variables, surrogate_mission,
    FlightError, MissionEvaluation, MissionFlight, PcClosedLoopFlight, PointMassFlight,
    GERM_VARIABLE, ROLL_STATE,
};

use mavpc_numerics::control::{InputSignal, TimeGrid};
use mavpc_numerics::probability::{
    sample_rng, PathOptions, Reconstruction, ScreeningOptions, SuccessCriterion, Zone, ZoneKind,
};
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// How a value was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Provenance {
    /// Stated in the dissertation's text.
    Text,
    /// Read from a figure's axis limits or plotted content.
    FigureAxis,
    /// Chosen where the dissertation gives nothing; the note says why.
    Assumption,
    /// Computed from other values of the file; the note says how.
    Derived,
}

/// A value with its provenance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sourced<T> {
    pub value: T,
    pub source: Provenance,
    #[serde(default)]
    pub note: String,
}

/// Simulation grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    pub dt_s: Sourced<f64>,
    pub duration_s: Sourced<f64>,
}

/// Piecewise-linear commanded heading ψ_cmd(t).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadingCommand {
    pub times_s: Sourced<Vec<f64>>,
    pub values_rad: Sourced<Vec<f64>>,
}

/// Gaussian initial state of the constant-velocity demonstrator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaussianInitialState {
    /// Means of (u_dev, v) in m/s.
    pub mean_m_s: Sourced<[f64; 2]>,
    /// Standard deviations of (u_dev, v) in m/s.
    pub sd_m_s: Sourced<[f64; 2]>,
    pub correlation: Sourced<f64>,
}

/// "The initial states of the aircraft are given random distributions by
/// assigning the states of the expanded system to be number selected by a random
/// number generator" (Section 8.3): coefficient k of state j is
/// state_scale_j · order_amplitude_k · U(−1, 1), drawn from `seed`. The
/// expansion order itself belongs to the vehicle model (Section 8.1), not to
/// the mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomPcInitialConditions {
    pub seed: Sourced<u64>,
    /// Amplitude per order k = 0, 1, …; orders beyond the list start at 0.
    pub order_amplitude: Sourced<Vec<f64>>,
    /// Scale per aircraft state (u, w, q, theta, v, p, r, phi, psi).
    pub state_scale: Sourced<BTreeMap<String, f64>>,
}

/// The vehicle and its uncertainty.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Vehicle {
    /// ẋ = U + u_dev, ẏ = v with Gaussian (u_dev, v): the Section 7.3 demonstration.
    ConstantVelocity {
        speed_m_s: Sourced<f64>,
        initial_state: GaussianInitialState,
    },
    /// The GenMAV of Eq 8-2 under the Eq 8-9 tracker.
    GenMavClosedLoop(Box<ClosedLoopVehicle>),
}

/// What a mission sets for the GenMAV of Eq 8-2 under the Eq 8-9 tracker: the
/// commanded heading and the random initial state. The model, its turbulence
/// distribution, the expansion order and the reference flight of the
/// kinematics come with the vehicle model (steps `lateral_model` and `lqr`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClosedLoopVehicle {
    pub heading_command: HeadingCommand,
    pub initial_conditions: RandomPcInitialConditions,
}

/// A zone of interest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZoneSpec {
    pub name: String,
    pub kind: ZoneKind,
    pub x_range_m: Sourced<[f64; 2]>,
    pub y_range_m: Sourced<[f64; 2]>,
    #[serde(default)]
    pub roll_range_rad: Option<Sourced<[f64; 2]>>,
}

/// Screening and Algorithm 7.2 settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AlgorithmSpec {
    pub envelope_sigma: Sourced<f64>,
    pub probability_threshold: Sourced<f64>,
    pub poi_candidates: Sourced<usize>,
    pub matched_moments: Sourced<usize>,
    pub min_conditioning_probability: Sourced<f64>,
    /// See `probability::CrossingOptions::max_step_sd` (null: Eq 7-19 on the grid).
    pub max_crossing_step_sd: Sourced<Option<f64>>,
}

/// Success criteria.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuccessSpec {
    pub mission: SuccessCriterion,
    /// Eq 8-13's partial success, where the text defines one.
    #[serde(default)]
    pub partial: Option<SuccessCriterion>,
}

/// Monte Carlo validation settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloSpec {
    pub seed: Sourced<u64>,
    pub n_samples: Sourced<u64>,
}

/// Axis limits of a figure the mission reproduces.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigureAxes {
    pub x: [f64; 2],
    pub y: [f64; 2],
    pub x_label: String,
    pub y_label: String,
}

/// One mission file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mission {
    pub id: String,
    pub title: String,
    /// How the geometry was reconstructed.
    pub reconstruction_notes: String,
    pub vehicle: Vehicle,
    pub simulation: SimulationSpec,
    pub zones: Vec<ZoneSpec>,
    pub algorithm: AlgorithmSpec,
    pub success: SuccessSpec,
    pub monte_carlo: MonteCarloSpec,
    /// Figure id (fig_8_2, …) → axis limits read from the dissertation.
    pub figures: BTreeMap<String, FigureAxes>,
}

/// Errors of mission loading.
#[derive(Debug, thiserror::Error)]
pub enum MissionError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{origin}: {key}: {message}")]
    Invalid {
        origin: String,
        key: String,
        message: String,
    },
}

/// Reads and validates a mission file.
pub fn load_mission(path: &Path) -> Result<Mission, MissionError> {
    let text = std::fs::read_to_string(path).map_err(|source| MissionError::Io {
        path: path.display().to_string(),
        source,
    })?;
    parse_mission(&text, &path.display().to_string())
}

/// Parses and validates mission YAML; `origin` names the source in errors.
/// The YAML parser's messages name the offending key path (e.g. `zones[2].kind`).
pub fn parse_mission(text: &str, origin: &str) -> Result<Mission, MissionError> {
    let mission: Mission = mavpc_yaml::from_str(text).map_err(|e| MissionError::Parse {
        origin: origin.to_owned(),
        message: e.to_string(),
    })?;
    mission.validate(origin)?;
    Ok(mission)
}

impl Mission {
    fn validate(&self, origin: &str) -> Result<(), MissionError> {
        let invalid = |key: String, message: String| {
            Err(MissionError::Invalid {
                origin: origin.to_owned(),
                key,
                message,
            })
        };
        let increasing = |r: [f64; 2]| r[0] < r[1];
        for (i, z) in self.zones.iter().enumerate() {
            for (name, r) in [
                ("x_range_m", z.x_range_m.value),
                ("y_range_m", z.y_range_m.value),
            ]
            .into_iter()
            .chain(
                z.roll_range_rad
                    .as_ref()
                    .map(|r| ("roll_range_rad", r.value)),
            ) {
                if !increasing(r) {
                    return invalid(
                        format!("zones[{i}].{name}"),
                        format!("[{}, {}]: expected lower < upper", r[0], r[1]),
                    );
                }
            }
            if (z.kind == ZoneKind::SensingTarget) != z.roll_range_rad.is_some() {
                return invalid(
                    format!("zones[{i}].roll_range_rad"),
                    "required for sensing targets and only for them".into(),
                );
            }
        }
        let names: Vec<&str> = self.zones.iter().map(|z| z.name.as_str()).collect();
        for (key, criterion) in [
            ("success.mission", Some(&self.success.mission)),
            ("success.partial", self.success.partial.as_ref()),
        ] {
            for name in criterion
                .iter()
                .flat_map(|c| c.required.iter().chain(&c.forbidden))
            {
                if !names.contains(&name.as_str()) {
                    return invalid(key.into(), format!("`{name}` is not a zone name"));
                }
            }
        }
        if !(self.simulation.dt_s.value > 0.0
            && self.simulation.duration_s.value > self.simulation.dt_s.value)
        {
            return invalid("simulation".into(), "expected 0 < dt_s < duration_s".into());
        }
        if let (Vehicle::GenMavClosedLoop(vehicle), Some(signal)) =
            (&self.vehicle, self.heading_signal())
        {
            if let Err(e) = signal.validate() {
                return invalid("vehicle.heading_command".into(), e.to_string());
            }
            if vehicle.initial_conditions.order_amplitude.value.is_empty() {
                return invalid(
                    "vehicle.initial_conditions.order_amplitude".into(),
                    "expected at least the order-0 amplitude".into(),
                );
            }
        }
        if self.algorithm.poi_candidates.value < 1 || self.algorithm.matched_moments.value < 2 {
            return invalid(
                "algorithm".into(),
                "expected poi_candidates ≥ 1 and matched_moments ≥ 2".into(),
            );
        }
        Ok(())
    }

    /// The time grid of the simulation.
    pub fn time_grid(&self) -> TimeGrid {
        let dt = self.simulation.dt_s.value;
        TimeGrid {
            start_s: 0.0,
            dt_s: dt,
            n_steps: (self.simulation.duration_s.value / dt).round() as usize,
        }
    }

    /// ψ_cmd(t) for the closed-loop vehicle.
    pub fn heading_signal(&self) -> Option<InputSignal> {
        match &self.vehicle {
            Vehicle::GenMavClosedLoop(vehicle) => Some(InputSignal::PiecewiseLinear {
                times_s: vehicle.heading_command.times_s.value.clone(),
                values: vehicle.heading_command.values_rad.value.clone(),
            }),
            Vehicle::ConstantVelocity { .. } => None,
        }
    }

    /// The zones as the probability module's type.
    pub fn zones(&self) -> Vec<Zone> {
        self.zones
            .iter()
            .map(|z| Zone {
                name: z.name.clone(),
                kind: z.kind,
                x_range_m: z.x_range_m.value,
                y_range_m: z.y_range_m.value,
                roll_range_rad: z.roll_range_rad.as_ref().map(|r| r.value),
            })
            .collect()
    }

    /// Algorithm 7.2 settings with the chosen reconstruction.
    pub fn path_options(&self, reconstruction: Reconstruction) -> PathOptions {
        PathOptions {
            reconstruction,
            screening: ScreeningOptions {
                envelope_sigma: self.algorithm.envelope_sigma.value,
                probability_threshold: self.algorithm.probability_threshold.value,
                poi_candidates: self.algorithm.poi_candidates.value,
            },
            matched_moments: self.algorithm.matched_moments.value,
            min_conditioning_probability: self.algorithm.min_conditioning_probability.value,
            min_component_weight: 1e-12,
            max_crossing_step_sd: self.algorithm.max_crossing_step_sd.value,
        }
    }
}

impl RandomPcInitialConditions {
    /// The seeded draw for an expansion of `n_terms` coefficients: `states`
    /// names in order → coefficients c_j0..c_j(n_terms−1) (states without a
    /// scale get zeros, e.g. the positions; orders beyond `order_amplitude` are
    /// zero). Errors if the mission sets amplitudes for more orders than the
    /// expansion has.
    pub fn draw(&self, states: &[&str], n_terms: usize) -> Result<Vec<Vec<f64>>, String> {
        let amp = &self.order_amplitude.value;
        if amp.len() > n_terms {
            return Err(format!(
                "order_amplitude has {} entries (orders 0…{}), but the expansion has only orders 0…{}",
                amp.len(),
                amp.len() - 1,
                n_terms.saturating_sub(1)
            ));
        }
        let mut rng = sample_rng(self.seed.value, 0);
        Ok(states
            .iter()
            .map(|s| {
                let scale = self.state_scale.value.get(*s).copied().unwrap_or(0.0);
                let mut c: Vec<f64> = amp
                    .iter()
                    .map(|a| {
                        let u: f64 = rng.random_range(-1.0..1.0);
                        scale * a * u
                    })
                    .collect();
                c.resize(n_terms, 0.0);
                c
            })
            .collect())
    }
}
