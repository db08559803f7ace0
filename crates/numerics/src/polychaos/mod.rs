//! Polynomial chaos (PC) for linear systems with one random parameter
//! (Roberts 2012, Chapter 5; used in Sections 6.5, 7.3 and 8.2).
//!
//! A random parameter p = c + s·ξ, with ξ the *germ* drawn from one of the
//! Wiener–Askey distributions, enters a model ẋ = A(p)x + B(p)u polynomial in p.
//! Every state is expanded as x(t, ξ) = Σ_{k=0..p} x_k(t) φ_k(ξ) in the
//! polynomials orthogonal for the germ's distribution, and the Galerkin
//! projection turns the random model into a deterministic one of n(p+1) states
//! (Eq 5-16…5-20). Statistics of any physical state follow from its
//! coefficients; the expansion is also a cheap surrogate x(ξ) to sample.
//!
//! The module has no knowledge of aircraft or of the pipeline:
//! - [`family`]: Hermite (probabilists'), Legendre, Laguerre(α), Jacobi(α, β);
//!   recurrences, exact norms, evaluation, the germ distributions.
//! - [`quadrature`]: Gauss rules by Golub–Welsch.
//! - [`basis`]: a truncated basis with its norms, triple products ⟨φᵢφⱼφₖ⟩ and
//!   Galerkin operators G_d; projection and the Eq 5-24 product.
//! - [`parameter`]: the physical parameter as an affine map of the germ.
//! - [`galerkin`]: the expanded state-space model and expanded gains (Eq 8-10).
//! - [`initial`]: deterministic, random and moment-matched initial conditions.
//! - [`modes`]: expanded modes clustered around the physical ones, numbered
//!   by the parameter value they represent.
//! - [`simulate`]: exact (matrix-exponential) time simulation.
//! - [`statistics`]: mean, variance, skewness, kurtosis, joint moments.
//! - [`density`]: surrogate sampling, kernel and moment-based pdfs.
//! - [`germ_sets`]: exact probabilities of events as sets of germ values.
//! - [`monte_carlo`]: Monte Carlo and Gauss-quadrature references.
//! - [`convergence`]: energy per order, the Fig 6-11/6-12 modal quantity,
//!   moment errors against a reference.
//!
//! Only one germ ξ is supported (a univariate basis). Every random quantity of
//! an expanded model is a function of that same ξ, so all states are
//! functionally dependent on each other.

pub mod basis;
pub mod convergence;
pub mod density;
pub mod family;
pub mod galerkin;
pub mod germ_sets;
pub mod initial;
pub mod modes;
pub mod monte_carlo;
pub mod parameter;
pub mod quadrature;
pub mod simulate;
pub mod statistics;

#[cfg(test)]
mod validation_tests;

pub use basis::Basis;
pub use family::{Family, GermDistribution, Normalization};
pub use galerkin::{expand, ExpandedSystem};
pub use parameter::RandomParameter;
pub use quadrature::{gauss_rule, GaussRule};
pub use simulate::{simulate_expanded, InputHistory, PcTrajectory, TimeGrid};
pub use statistics::{MomentSeries, StateMoments};

/// Errors of the polynomial-chaos module; each message says what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolyChaosError {
    #[error("invalid {family} parameter: {reason}")]
    InvalidFamily {
        family: &'static str,
        reason: String,
    },
    #[error("a Gauss rule needs at least one node, got {0}")]
    EmptyRule(usize),
    #[error("{what}: norm ⟨φ_{order}²⟩ = {value} is not a finite positive number; use the orthonormal normalization for orders this high")]
    NormOutOfRange {
        what: &'static str,
        order: usize,
        value: f64,
    },
    #[error("dimension mismatch in {what}: expected {expected}, got {got}")]
    DimensionMismatch {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    #[error("invalid argument {what}: {reason}")]
    InvalidArgument { what: &'static str, reason: String },
    #[error("eigen-decomposition failed: {0}")]
    Eigen(String),
    #[error("moments not realizable by any distribution: {0}")]
    MomentsNotRealizable(String),
    #[error("moments not supported by the {method} reconstruction: {reason}")]
    MomentsNotSupported {
        method: &'static str,
        reason: String,
    },
}
