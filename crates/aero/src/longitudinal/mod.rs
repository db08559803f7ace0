//! The longitudinal GenMAV model parametric in turbulence intensity
//! (Roberts 2012, Ch. 6.1–6.4): the AVL-ratio scaling of the wind-tunnel
//! regression (Eq 6-25…6-38), its tangent linearization (Eq 6-39/6-40) and the
//! modal analysis over turbulence intensity (Figs 6-1…6-10, Tables 6-1…6-4).
//!
//! Plain numerical functions on typed inputs (`mavpc_numerics::linsys` models, the
//! `crate::tunnel` fits); no knowledge of the pipeline, no I/O.

mod assignment;
mod linearization;
mod modes;
mod scaling;

pub use assignment::min_cost_assignment;
pub use linearization::{polynomial_derivative_at, tangent_linearization};
pub use modes::{
    find_phugoid_split, modal_sweep, mode_shape, phugoid_discriminant, track_modes,
    unwrap_phase_deg, ModalSweep, ModeRole, ModeShape, PhugoidSplit, RelativeComponent,
    TrackedBranch,
};
pub use scaling::{
    scale_avl_model, trim_alpha_from_avl, AlphaDotCoupling, AvlScaling, CoefficientTerms,
    ScaledEntry, ScalingConventions, SlopeUnits, TrimState, TrimVelocity, TunnelCoefficients,
    XAlphaForm, ZAlphaForm,
};

/// Indices of the longitudinal states u, w, q, θ in a model's state list
/// (found by name, so a model may order or extend its states freely).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LongitudinalStates {
    pub u: usize,
    pub w: usize,
    pub q: usize,
    pub theta: usize,
}

impl LongitudinalStates {
    pub fn of(states: &[mavpc_numerics::linsys::Signal]) -> Result<Self, LongitudinalError> {
        let find = |name: &str| {
            states.iter().position(|s| s.name == name).ok_or_else(|| {
                LongitudinalError::MissingState {
                    name: name.to_owned(),
                }
            })
        };
        Ok(Self {
            u: find("u")?,
            w: find("w")?,
            q: find("q")?,
            theta: find("theta")?,
        })
    }
}

/// Errors of the longitudinal model computations.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LongitudinalError {
    #[error("the model has no state `{name}`; expected the longitudinal states u, w, q, theta")]
    MissingState { name: String },
    #[error("the regression has no {response} model; expected CL, CD and CM")]
    MissingResponse { response: &'static str },
    #[error(
        "the {response} regression has no term `{term}`; expected the main effects 1, a, ad and I"
    )]
    MissingTerm {
        response: &'static str,
        term: String,
    },
    #[error(
        "the {response} regression keeps the term `{term}` ({coefficient:e}): the ratio rule of Eq 6-37 scales only \
         the trim coefficients with I, so I may appear only as I, I² or with the configuration factor (zero here)"
    )]
    UnsupportedIntensityTerm {
        response: &'static str,
        term: String,
        coefficient: f64,
    },
    #[error(
        "entry A({rate}, {state}): the tunnel-theory expression is {c0:e} at I = 0, so the ratio of Eq 6-37 is undefined"
    )]
    DegenerateEntry {
        rate: String,
        state: String,
        c0: f64,
    },
    #[error("{what} must be finite and {expected}, got {value}")]
    InvalidValue {
        what: &'static str,
        expected: &'static str,
        value: f64,
    },
    #[error("eigen-decomposition at parameter {parameter}: {message}")]
    Eigen { parameter: f64, message: String },
    #[error("{what}: {message}")]
    Modes { what: &'static str, message: String },
}
