//! Atmospheric turbulence: spectra, shaping filters, seeded gust generation and
//! the measurement circuit of Case (1967), plus Dryden filters for general use.
//!
//! This module knows nothing of aircraft or of the pipeline:
//! - [`spectra`]: Case's non-dimensional 2-D isotropic spectrum (Eq 3.9) and
//!   the 1-D velocity and gradient spectra (Eq 3.14, 3.19–3.21) by quadrature;
//! - [`quadrature`]: adaptive Gauss–Kronrod integration;
//! - [`filters`]: shaping filters as state-space systems, Case's Appendix C
//!   filters for α_g/β_g and p_g;
//! - [`generator`]: exact (Van Loan) discretisation driven by seeded Gaussian
//!   white noise, from the stationary state;
//! - [`correlator`]: Case's circuit for correlated α_g/β_g;
//! - [`running`]: Case's Appendix D running mean and variance;
//! - [`dryden`]: MIL-F-8785C Dryden filters (dimensional);
//! - [`sampled_rk4`]: RK4 steps whose stages fall on the gust samples.

pub mod correlator;
pub mod dryden;
pub mod filters;
pub mod generator;
pub mod quadrature;
pub mod running;
pub mod sampled_rk4;
pub mod spectra;

pub use correlator::Correlator;
pub use dryden::DrydenTurbulence;
pub use filters::{case_gust_angle_filter, case_roll_gradient_filter, Section, ShapingFilter};
pub use generator::{symmetric_square_root, DiscreteShapingFilter, FixedGustProcess, GustProcess};
pub use running::RunningMeanVariance;
pub use sampled_rk4::{rk4_step_sampled, rk4_step_sampled_lanes, Rk4Stage};
pub use spectra::{mean_square_1d, IsotropicSpectrum, WavenumberCutoff};

/// Errors of the turbulence module; each message says what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TurbulenceError {
    #[error("invalid {name}: {reason}")]
    InvalidParameter { name: &'static str, reason: String },
    #[error("quadrature over [{lower}, {upper}] did not converge: {reason}")]
    QuadratureNotConverged {
        lower: f64,
        upper: f64,
        reason: String,
    },
    #[error("frequency response singular at ω = {omega} (a pole on the imaginary axis)")]
    SingularFrequencyResponse { omega: f64 },
    #[error("stationary covariance: {0} (expected a stable filter)")]
    Lyapunov(String),
}
