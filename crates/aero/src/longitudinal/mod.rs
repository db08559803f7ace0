//! The longitudinal GenMAV model parametric in turbulence intensity
//! (Roberts 2012, Ch. 6.1–6.4): the AVL-ratio scaling of the wind-tunnel
//! regression (Eq 6-25…6-38), its tangent linearization (Eq 6-39/6-40) and the
//! modal analysis over turbulence intensity (Figs 6-1…6-10, Tables 6-1…6-4).
//!
//! Plain numerical functions on typed inputs (`mavpc_numerics::linsys` models, the
//! `crate::tunnel` fits); no knowledge of the pipeline, no I/O.

mod assignment;
mod intensity_polynomial;
mod linearization;
mod modes;
mod moment_trim;
mod response_derivatives;
mod scaling;

pub use assignment::min_cost_assignment;
pub use intensity_polynomial::IntensityPolynomial;
pub use linearization::{polynomial_derivative_at, tangent_linearization};
pub use modes::{
    find_phugoid_split, modal_sweep, mode_shape, phugoid_discriminant, track_modes,
    unwrap_phase_deg, ModalSweep, ModeRole, ModeShape, PhugoidSplit, RelativeComponent,
    TrackedBranch,
};
pub use moment_trim::{moment_trim, MomentTrim};
pub use response_derivatives::{CoefficientSurface, SurfaceTerm, TunnelCoefficients};
pub use scaling::{
    scale_avl_model, trim_alpha_from_avl, AlphaDotCoupling, AvlScaling, ScaledEntry,
    ScalingConventions, SlopeUnits, TrimState, TrimVelocity, XAlphaForm, ZAlphaForm,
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
    #[error("the regression term `{term}` is not a product of the factors a, ad, td, I and L or G (powers as `^p`)")]
    UnknownTerm { term: String },
    #[error(
        "the {response} regression keeps the term `{term}` ({coefficient:e}): it makes the pitch-rate derivative \
         depend on I, which would scale the q column of A; the ratio rule of Eq 6-37 is defined for the u and w \
         columns only (the q column mixes the kinematic u0 with the aerodynamic derivative, and their dimensional \
         factors, the unpublished mass and inertia, do not cancel in a ratio). Leave it out explicitly with the \
         avl_scaling parameter `drop_terms: [\"{term}\"]` (the run notes it in Eq 6-38), or refit without it"
    )]
    UnmappableTerm {
        response: &'static str,
        term: String,
        coefficient: f64,
    },
    #[error(
        "the α̇ derivatives change so much with I that the series of 1/(M + c·L_α̇ + s·D_α̇) has not converged at \
         degree {degree} over I ≤ {intensity_max_pct} % (ratio of successive terms {ratio}); the tunnel-theory entries \
         are not usefully polynomial in I: check the `ad*I` terms of the regression"
    )]
    DivergentSeries {
        degree: usize,
        intensity_max_pct: f64,
        ratio: f64,
    },
    #[error(
        "entry A({rate}, {state}): the tunnel-theory expression is {c0:e} at I = 0, so the ratio of Eq 6-37 is undefined"
    )]
    DegenerateEntry {
        rate: String,
        state: String,
        c0: f64,
    },
    #[error(
        "the fitted CM(α) at I = 0 has no zero with negative slope in the tested range α = {alpha_min_deg}…{alpha_max_deg}° \
         (CM = {cm_at_min} at {alpha_min_deg}°, {cm_at_max} at {alpha_max_deg}°): there is no statically stable moment \
         trim (Eq 6-24 without thrust, CM_trim = 0) to derive the trim state from; check the sign of the CM `a` term, \
         or use `trim: a_priori` or `trim: calibrated`"
    )]
    NoStableMomentTrim {
        alpha_min_deg: f64,
        alpha_max_deg: f64,
        cm_at_min: f64,
        cm_at_max: f64,
    },
    #[error(
        "at the moment trim α0 = {alpha_deg}° the fitted CL = {lift_coefficient} and CD = {drag_coefficient} give \
         CL·cos α0 + CD·sin α0 ≤ 0: no upright glide satisfies Eq 6-23 (lift must carry the weight)"
    )]
    NoUprightGlide {
        alpha_deg: f64,
        lift_coefficient: f64,
        drag_coefficient: f64,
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
