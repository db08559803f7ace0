//! Time-domain checks of a model parametric in turbulence intensity (Roberts
//! 2012, Eq 6-38/6-40), reusing the Case (1967) machinery: seeded Gaussian
//! sampling with confidence intervals, Dryden filters with exact
//! discretisation, and the Appendix D averaging circuit. Generic over
//! [`mavpc_numerics::linsys::ParametricStateSpace`]; no aircraft numbers here.
//!
//! - [`random_parameter`]: Monte Carlo with one random intensity per
//!   trajectory, exact propagation, moments with intervals, comparison with
//!   reference (polynomial-chaos) moments;
//! - [`scheduled`]: the dissertation's §9.2 future work, Dryden gusts plus a
//!   moving-average intensity scheduling the model, against a frozen-intensity
//!   run.

pub mod random_parameter;
pub mod scheduled;

pub use random_parameter::{
    compare_with_reference, gaussian_parameter_samples, monte_carlo_parametric, MonteCarloMoments,
};
pub use scheduled::{scheduled_intensity_run, ScheduledConfig, ScheduledResult};

/// Errors of the parametric Monte Carlo module.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParametricMcError {
    #[error("dimension mismatch: {0}")]
    Dimension(String),
    #[error("invalid setting: {0}")]
    Invalid(String),
    #[error("numerical failure: {0}")]
    Numerical(String),
    #[error(transparent)]
    Turbulence(#[from] mavpc_numerics::turbulence::TurbulenceError),
}
