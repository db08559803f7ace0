//! LQR heading-tracking control of Chapter 8: the CARE solver, the
//! integral-augmented tracker (Eq 8-4…8-10), the Eq 8-2 parametric model, the
//! linearized position kinematics (Eq 3-49/3-50), the parametric closed loop
//! with positions, and closed-loop simulation.
//!
//! Plain numerical functions: no knowledge of the pipeline, no I/O.

mod care;
mod closed_loop;
mod kinematics;
mod lateral;
mod simulate;
mod tracker;

pub use care::{solve_care, CareSolution};
pub use closed_loop::parametric_tracking_loop;
pub use kinematics::{
    append_position_kinematics, constant_velocity_vehicle, ReferenceFlight, REFERENCE_FLIGHT_INPUT,
    X_EARTH_STATE, Y_EARTH_STATE,
};
pub use lateral::{
    lateral_parametric_model, InputMatrixSource, LateralModelOptions, LATERAL_VELOCITY_STATE,
    LONGITUDINAL_STATES, ROLL_RATE_STATE, YAW_RATE_STATE,
};
pub use simulate::{first_order_hold, DiscreteSimulation, FirstOrderHold, InputSignal, TimeGrid};
pub use tracker::{
    closed_loop_eigenvalues, command_input_name, design_tracker, integral_state_name,
    kronecker_gains, pc_closed_loop_matrix, supplemented_system, tracking_closed_loop,
    ComplexValue, TrackerGains,
};

/// Errors of the control module.
#[derive(Debug, thiserror::Error)]
pub enum ControlError {
    #[error("{name} is {}×{}, expected {}×{}", found.0, found.1, expected.0, expected.1)]
    Shape {
        name: &'static str,
        expected: (usize, usize),
        found: (usize, usize),
    },
    #[error("{name} must be symmetric (max |M − Mᵀ| = {asymmetry:e})")]
    NotSymmetric { name: &'static str, asymmetry: f64 },
    #[error("{name} must be {expected} (smallest eigenvalue {min_eigenvalue:e})")]
    NotPositive {
        name: &'static str,
        expected: &'static str,
        min_eigenvalue: f64,
    },
    #[error(
        "(A, B) is not stabilizable: the mode λ = {eigenvalue_re} + {eigenvalue_im}j (Re λ ≥ 0) is not reachable from the inputs"
    )]
    NotStabilizable {
        eigenvalue_re: f64,
        eigenvalue_im: f64,
    },
    #[error("(Q, A) is not detectable: the mode λ = {eigenvalue_re} + {eigenvalue_im}j (Re λ ≥ 0) is not weighted by Q")]
    NotDetectable {
        eigenvalue_re: f64,
        eigenvalue_im: f64,
    },
    #[error("the Hamiltonian matrix has eigenvalues on (or numerically at) the imaginary axis: no stabilizing CARE solution")]
    HamiltonianImaginaryAxis,
    #[error("{method} did not converge in {iterations} iterations")]
    NoConvergence {
        method: &'static str,
        iterations: usize,
    },
    #[error("Newton–Kleinman step met a non-stabilizing gain (expected A − BK Hurwitz)")]
    NotStabilizing,
    #[error("eigen-decomposition failed: {0}")]
    Eigen(String),
    #[error("Lyapunov solve failed: {0}")]
    Lyapunov(String),
    #[error("invalid model: {0}")]
    Model(String),
    #[error("no state named `{0}` in the model")]
    UnknownState(String),
    #[error("no input named `{0}` in the model")]
    UnknownInput(String),
    #[error("the longitudinal model must be linear in the parameter (Eq 6-40), found degree {found_degree}")]
    NotLinearInParameter { found_degree: usize },
    #[error("the longitudinal model's B must not depend on the parameter")]
    ParametricInput,
    #[error("gains were designed for other states or inputs than this plant has")]
    GainLayout,
    #[error("input signal: {0}")]
    Signal(String),
}

#[cfg(test)]
mod tests;
