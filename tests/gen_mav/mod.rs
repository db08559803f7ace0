//! Shared test scaffolding: the dissertation's models (Eq 6-40 with the
//! reference-set coefficients, Eq 8-1 as printed, Eq 8-8 weights), the
//! mission flights built from them as the pipeline builds them, and a
//! collocation reference for the PC moments.
#![allow(dead_code)]

use mavpc_numerics::control::*;
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Signal, StateSpace};

pub fn signals(names: &[(&str, &str)]) -> Vec<Signal> {
    names.iter().map(|(n, u)| Signal::new(n, u)).collect()
}

/// Eq 6-40 with the unrounded tangent-linearization coefficients of the
/// reference parameter set (analysis notes, ch6 appendix), B(3,1) = 3.798.
pub fn eq_6_40() -> ParametricStateSpace {
    #[rustfmt::skip]
    let a0 = Matrix::from_row_slice(4, 4, &[
        -0.0279816235, 1.04507640, -2.515, -9.81,
        -1.21567458, -3.25027620, 12.31, 0.0,
        0.606021438, -15.9734398, -6.222, 0.0,
        0.0, 0.0, 1.0, 0.0,
    ]);
    #[rustfmt::skip]
    let a1 = Matrix::from_row_slice(4, 4, &[
        0.00335324733, -0.110712271, 0.0, 0.0,
        0.129242580, 0.244813858, 0.0, 0.0,
        -0.0332434048, 0.549560175, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ]);
    ParametricStateSpace {
        states: signals(&[("u", "m/s"), ("w", "m/s"), ("q", "rad/s"), ("theta", "rad")]),
        inputs: signals(&[("delta_e", "rad")]),
        parameter: Signal::new("turbulence_intensity_pct", "%"),
        parameter_reference: 3.5,
        a: vec![a0, a1],
        b: vec![Matrix::from_column_slice(
            4,
            1,
            &[-0.0105, 0.1302, 3.798, 0.0],
        )],
    }
}

/// Eq 8-1 as printed.
pub fn eq_8_1() -> StateSpace {
    #[rustfmt::skip]
    let a = Matrix::from_row_slice(9, 9, &[
        -0.0232, 0.9007, -2.515, -9.81, 0.0, 0.0, 0.0, 0.0, 0.0,
        -1.0483, -2.9010, 12.31, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.7266, -17.93, -6.222, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, -0.2187, 2.549, -12.70, 9.81, 0.0,
        0.0, 0.0, 0.0, 0.0, -38.93, -23.69, -15.27, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, -0.4904, 2.402, -1.189, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
    ]);
    #[rustfmt::skip]
    let b = Matrix::from_row_slice(9, 3, &[
        -0.0105, -8.346e-10, -5.807e-11,
        0.1302, -6.761e-9, 4.106e-11,
        3.798, 5.724e-9, 2.266e-9,
        0.0, 0.0, 0.0,
        4.170e-10, 4.926e-3, -2.521e-2,
        9.448e-8, -2.871, -0.1903,
        -1.722e-8, -0.2607, 0.7774,
        0.0, 0.0, 0.0,
        0.0, 0.0, 0.0,
    ]);
    let states = signals(&[
        ("u", "m/s"),
        ("w", "m/s"),
        ("q", "rad/s"),
        ("theta", "rad"),
        ("v", "m/s"),
        ("p", "rad/s"),
        ("r", "rad/s"),
        ("phi", "rad"),
        ("psi", "rad"),
    ]);
    let inputs = signals(&[("delta_e", "rad"), ("delta_a", "rad"), ("delta_r", "rad")]);
    StateSpace::new(states, inputs, a, b).unwrap()
}

/// Eq 8-8: Q = diag(1.5, 1 × 8, 0), R = I3.
pub fn eq_8_8() -> (Matrix, Matrix) {
    let mut q = Matrix::identity(10, 10);
    q[(0, 0)] = 1.5;
    q[(9, 9)] = 0.0;
    (q, Matrix::identity(3, 3))
}

pub fn reproducing_gains() -> TrackerGains {
    let model =
        lateral_parametric_model(&eq_6_40(), &eq_8_1(), &LateralModelOptions::default()).unwrap();
    let (q, r) = eq_8_8();
    design_tracker(&model.at(0.0), "psi", &q, &r).unwrap()
}

use mavpc_aero::missions::{
    evaluate_mission, monte_carlo_mission, Mission, MissionEvaluation, PcClosedLoopFlight,
    PointMassFlight, Vehicle,
};
use mavpc_numerics::linsys::Vector;
use mavpc_numerics::probability::{
    gauss_hermite, hermite_values, EventRule, MonteCarloCounts, Reconstruction,
};

/// Section 8.1: I ~ N(0, 1 %) about 3.5 %, Hermite polynomials to fifth order.
pub const TURBULENCE_MEAN_PCT: f64 = 0.0;
pub const TURBULENCE_SD_PCT: f64 = 1.0;
pub const PC_ORDER: usize = 5;
/// U0 = 13 m/s, θ0 = 0 (the AVL trim of data/avl/genmav.yaml), w0 = 0.
pub const REFERENCE: ReferenceFlight = ReferenceFlight {
    u0_m_s: 13.0,
    w0_m_s: 0.0,
    theta0_rad: 0.0,
};

/// The closed loop of Fig 8-1 with positions, parametric in I.
pub fn closed_loop_model() -> ParametricStateSpace {
    let model =
        lateral_parametric_model(&eq_6_40(), &eq_8_1(), &LateralModelOptions::default()).unwrap();
    parametric_tracking_loop(&model, &reproducing_gains(), &REFERENCE).unwrap()
}

/// The PC flight of a closed-loop mission, as step `path_evaluation` builds it.
pub fn closed_loop_flight(mission: &Mission, higher_moments: bool) -> PcClosedLoopFlight {
    let Vehicle::GenMavClosedLoop(vehicle) = &mission.vehicle else {
        panic!("not a closed-loop mission");
    };
    PcClosedLoopFlight::new(
        closed_loop_model(),
        TURBULENCE_MEAN_PCT,
        TURBULENCE_SD_PCT,
        PC_ORDER,
        mission.heading_signal().unwrap(),
        mission.time_grid(),
        &vehicle.initial_conditions,
        higher_moments,
    )
    .unwrap()
}

/// The Section 7.3 point mass of a demonstration mission.
pub fn point_mass_flight(mission: &Mission) -> PointMassFlight {
    let Vehicle::ConstantVelocity {
        speed_m_s,
        initial_state,
    } = &mission.vehicle
    else {
        panic!("not a constant-velocity mission");
    };
    PointMassFlight::new(speed_m_s.value, initial_state, mission.time_grid()).unwrap()
}

pub fn evaluate(
    flight: &dyn mavpc_aero::missions::MissionFlight,
    mission: &Mission,
    reconstruction: Reconstruction,
) -> MissionEvaluation {
    evaluate_mission(flight, mission, reconstruction).unwrap()
}

/// Monte Carlo counts of the evaluation's events under `rule`.
pub fn monte_carlo(
    flight: &dyn mavpc_aero::missions::MissionFlight,
    mission: &Mission,
    evaluation: &MissionEvaluation,
    rule: EventRule,
    n_samples: u64,
) -> MonteCarloCounts {
    monte_carlo_mission(
        flight,
        mission,
        &evaluation.tree.events,
        &[rule],
        mission.monte_carlo.seed.value,
        n_samples,
    )
    .unwrap()
    .remove(0)
}

/// Exact single-germ moments of the closed loop by Gauss–Hermite collocation:
/// at each node ξ_i the closed loop at I(ξ_i) is simulated from the initial
/// state Σ_k c_jk He_k(ξ_i). Returns (means, covariances) of the states on
/// `mission`'s grid: the reference the PC (Galerkin) moments approximate.
pub fn collocation_moments(
    mission: &Mission,
    coefficients: &[Vec<f64>],
    n_nodes: usize,
) -> (Vec<Vector>, Vec<Matrix>) {
    let model = closed_loop_model();
    let heading = mission.heading_signal().unwrap();
    let (nodes, weights) = gauss_hermite(n_nodes);
    let runs: Vec<Vec<Vector>> = nodes
        .iter()
        .map(|&xi| {
            let at = model.at(TURBULENCE_MEAN_PCT + TURBULENCE_SD_PCT * xi);
            let sim = DiscreteSimulation::new(
                &at,
                &[heading.clone(), InputSignal::Constant(1.0)],
                &mission.time_grid(),
            )
            .unwrap();
            let he = hermite_values(xi, coefficients[0].len() - 1);
            let x0 = Vector::from_iterator(
                coefficients.len(),
                coefficients
                    .iter()
                    .map(|c| c.iter().zip(&he).map(|(a, b)| a * b).sum::<f64>()),
            );
            sim.run(&x0)
        })
        .collect();
    let n = coefficients.len();
    (0..runs[0].len())
        .map(|t| {
            let mean: Vector = runs.iter().zip(&weights).map(|(r, w)| &r[t] * *w).sum();
            let mut cov = Matrix::zeros(n, n);
            for (r, w) in runs.iter().zip(&weights) {
                let d = &r[t] - &mean;
                cov += &d * d.transpose() * *w;
            }
            (mean, cov)
        })
        .unzip()
}
