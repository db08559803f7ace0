//! Linear regression for the wind-tunnel analyses: ordinary least squares with the
//! classical inference statistics, the response-surface term algebra (factors coded on
//! their extremes, full quadratic models, the exact natural ↔ coded coefficient
//! transformation) and backward elimination by p-value.
//!
//! This module knows nothing of aircraft, tunnels or the pipeline. Model matrices are
//! [`crate::linsys::Matrix`] with one row per observation and one column per term.

mod elimination;
mod ols;
mod response_surface;

pub use elimination::{
    backward_elimination, fit_response_surface, BackwardElimination, EliminationOptions,
    EliminationStep, ForcedTerms, ResponseSurfaceFit, TermDecision, TermEliminationStep,
    TermEstimate, TermSignificance, TermStatistics, DEFAULT_ALPHA_OUT,
};
pub use ols::{fit_ols, OlsFit};
pub use response_surface::{CodingTransform, Factor, ResponseSurface, Term, Units};

/// Errors of the regression building blocks.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RegressionError {
    #[error("model matrix has {rows} rows but the response has {len} values; expected one value per row")]
    DimensionMismatch { rows: usize, len: usize },
    #[error("{observations} observations cannot estimate {terms} coefficients and a residual variance; expected more observations than terms")]
    NoResidualDegreesOfFreedom { observations: usize, terms: usize },
    #[error("model matrix is rank deficient: column {column} is numerically a combination of the preceding columns")]
    RankDeficient { column: usize },
    #[error("factor `{key}` has no spread (all values equal {value}); expected at least two distinct levels")]
    DegenerateFactor { key: String, value: f64 },
    #[error("factor `{key}` has half-range {half_range}; expected a finite positive number")]
    InvalidHalfRange { key: String, half_range: f64 },
    #[error("factor key `{key}` appears twice; expected unique keys")]
    DuplicateFactor { key: String },
    #[error("unknown term `{key}`: expected `1`, a factor key, `x*y` or `x^2` with factor keys {known:?}")]
    UnknownTerm { key: String, known: Vec<String> },
    #[error("term set is not closed under the coding: natural term `{term}` expands into coded term `{missing}`, which is not in the set")]
    TermSetNotClosed { term: String, missing: String },
    #[error("expected {expected} values (one per {what}), got {got}")]
    LengthMismatch {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    #[error("alpha_out = {0}; expected a significance threshold in (0, 1]")]
    InvalidThreshold(f64),
}
