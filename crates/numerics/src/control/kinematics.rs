//! Linearized earth-frame position kinematics (Eq 3-49, 3-50, 3-56) appended
//! to a state-space model as two extra states.

use super::ControlError;
use crate::linsys::{Matrix, Signal, StateSpace};
use serde::{Deserialize, Serialize};

/// Earth-frame longitudinal position state appended by [`append_position_kinematics`].
pub const X_EARTH_STATE: &str = "x_E";
/// Earth-frame lateral position state.
pub const Y_EARTH_STATE: &str = "y_E";
/// Constant input (held at 1) that carries the reference ground speed ẋ_E0.
pub const REFERENCE_FLIGHT_INPUT: &str = "reference_flight";

/// Reference (trim) flight condition the kinematics are linearized about, with
/// v0 = p0 = q0 = r0 = φ0 = ψ0 = 0 (Eq 3-54).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceFlight {
    /// Reference body-axis forward speed u0.
    pub u0_m_s: f64,
    /// Reference body-axis vertical speed w0. Eq 3-54 takes w0 = 0 (stability
    /// axes); the general value is kept for body-axis models.
    pub w0_m_s: f64,
    /// Reference pitch angle θ0. The AVL models of Eq 6-36/8-1 have
    /// A(u, θ) = −g and A(w, θ) = 0, i.e. θ0 = 0.
    pub theta0_rad: f64,
}

impl ReferenceFlight {
    /// ẋ_E at the reference condition: u0 cos θ0 + w0 sin θ0 (Eq 3-57 for w0 = 0).
    pub fn ground_speed_m_s(&self) -> f64 {
        self.u0_m_s * self.theta0_rad.cos() + self.w0_m_s * self.theta0_rad.sin()
    }
}

/// Appends x_E and y_E to `model` (which must have states u, w, v, theta,
/// phi, psi; other states such as an integral are carried along). Linearizing
/// Eq 3-49 and Eq 3-50 about `reference` (φ0 = ψ0 = v0 = 0) gives
///
/// - ẋ_E = ẋ_E0 + cos θ0·Δu + sin θ0·Δw + (w0 cos θ0 − u0 sin θ0)·Δθ,
/// - ẏ_E = Δv + (u0 cos θ0 + w0 sin θ0)·Δψ − w0·Δφ,
///
/// which for w0 = 0 is Eq 3-56 (Eq 3-58 prints "− v" in the ẏ row; Eq 3-50 and
/// Eq 3-56 both have + v). The constant ẋ_E0 enters through a new input
/// [`REFERENCE_FLIGHT_INPUT`], to be held at 1, so that x_E is the absolute
/// position and y_E the absolute lateral offset from the initial track.
pub fn append_position_kinematics(
    model: &StateSpace,
    reference: &ReferenceFlight,
) -> Result<StateSpace, ControlError> {
    let index = |name: &str| {
        model
            .state_index(name)
            .ok_or_else(|| ControlError::UnknownState(name.to_owned()))
    };
    let (n, m) = (model.n_states(), model.inputs.len());
    let (st, ct) = reference.theta0_rad.sin_cos();
    let (u0, w0) = (reference.u0_m_s, reference.w0_m_s);
    let mut a = Matrix::zeros(n + 2, n + 2);
    a.view_mut((0, 0), (n, n)).copy_from(&model.a);
    let (x_row, y_row) = (n, n + 1);
    a[(x_row, index("u")?)] += ct;
    a[(x_row, index("w")?)] += st;
    a[(x_row, index("theta")?)] += w0 * ct - u0 * st;
    a[(y_row, index("v")?)] += 1.0;
    a[(y_row, index("psi")?)] += u0 * ct + w0 * st;
    a[(y_row, index("phi")?)] += -w0;
    let mut b = Matrix::zeros(n + 2, m + 1);
    b.view_mut((0, 0), (n, m)).copy_from(&model.b);
    b[(x_row, m)] = reference.ground_speed_m_s();
    let mut states = model.states.clone();
    states.push(Signal::new(X_EARTH_STATE, "m"));
    states.push(Signal::new(Y_EARTH_STATE, "m"));
    let mut inputs = model.inputs.clone();
    inputs.push(Signal::new(REFERENCE_FLIGHT_INPUT, "1"));
    StateSpace::new(states, inputs, a, b).map_err(ControlError::Model)
}

/// The point-mass demonstrator of Section 7.3 (whose axes, x 0…25 m over
/// crossing times 0…30 s, rule out the 13 m/s aircraft): ẋ_E = U + u,
/// ẏ_E = v with constant velocity perturbations (u̇ = v̇ = 0). States
/// [x_E, y_E, u, v]; input [`REFERENCE_FLIGHT_INPUT`] held at 1 carries U.
pub fn constant_velocity_vehicle(speed_m_s: f64) -> StateSpace {
    let mut a = Matrix::zeros(4, 4);
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    let mut b = Matrix::zeros(4, 1);
    b[(0, 0)] = speed_m_s;
    StateSpace {
        states: vec![
            Signal::new(X_EARTH_STATE, "m"),
            Signal::new(Y_EARTH_STATE, "m"),
            Signal::new("u", "m/s"),
            Signal::new("v", "m/s"),
        ],
        inputs: vec![Signal::new(REFERENCE_FLIGHT_INPUT, "1")],
        a,
        b,
    }
}
