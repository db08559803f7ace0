//! Stochastic path evaluation of Chapter 7: Algorithm 7.1 (crossing-time pdf,
//! conditional pdfs at a position of interest), Algorithm 7.2 (screening, box
//! probabilities, truncated and renormalized pdfs, Eq 7-20 moment matching, the
//! conditional-probability tree and mission success), the higher-moment
//! reconstruction option, a seeded Monte Carlo counter for validation, and the
//! exact germ-space evaluation of a single-germ PC surrogate's event tree.
//!
//! Inputs are time series of moments ([`MomentTrajectory`]) and a re-simulation
//! callback, so that the PC simulation (or any other propagator) can feed them.

mod conditioning;
mod crossing;
mod germ_space;
mod matching;
mod monte_carlo;
mod normal;
mod path;
mod reconstruction;

pub use conditioning::{Bound, ConditionedState, Region};
pub use crossing::{crossing_time_pdf, CrossingOptions, CrossingTimePdf, PoiDistribution};
pub use germ_space::{
    germ_space_probabilities, GermInterval, GermSpaceOptions, GermSpaceProbabilities,
};
pub use matching::{
    hermite_to_monomial, hermite_values, match_hermite_coefficients, HermiteMomentMatch,
};
pub use monte_carlo::{
    event_mask, first_crossing, monte_carlo_counts, sample_rng, wilson_interval, Estimate,
    EventGeometry, EventRule, MonteCarloCounts, SampledPath,
};
pub use normal::{
    bivariate_box_moments, gauss_hermite, gauss_legendre, normal_interval_moments, std_normal_cdf,
    std_normal_interval, std_normal_pdf, truncated_normal, TruncatedNormal,
};
pub use path::{
    chain_rule_atoms, evaluate_tree, events_from_screening, probability_label, screen_zones,
    PathEvent, PathOptions, PathVariables, ProbabilityTree, ScreenedZone, ScreeningOptions,
    SuccessCriterion, TableRow, TotalProbabilityCheck, TreeNode, Zone, ZoneKind,
};
pub use reconstruction::{reconstruct, MomentTrajectory, ReconstructedState, Reconstruction};

/// Errors of the probability module.
#[derive(Debug, thiserror::Error)]
pub enum ProbabilityError {
    #[error("moment trajectory: {0}")]
    Trajectory(String),
    #[error("no variable named `{0}` in the moment trajectory")]
    UnknownVariable(String),
    #[error("P(x ≥ {x_poi_m} m) never increases over the trajectory: the path does not reach the position of interest")]
    NeverCrosses { x_poi_m: f64 },
    #[error("conditioning event has probability {probability:e}: too small to define a conditional distribution")]
    NegligibleEvent { probability: f64 },
    #[error("region: {0}")]
    Region(String),
    #[error("moment matching (Eq 7-20): {0}")]
    MomentMatch(String),
    #[error("re-simulation failed: {0}")]
    Resimulation(String),
}

#[cfg(test)]
mod tests;
