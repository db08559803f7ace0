//! Chapter 4 wind-tunnel analyses: the static RMIT tests (per-subset derivative slopes,
//! NRMSD, neutral point and MAC shift, drift correction; Sec 4.1) and the dynamic REEF
//! tests (quadratic response-surface models of CL, CD, CM with backward elimination, and
//! the turbulence-intensity sections of Figures 4-10/4-11; Sec 4.2).
//!
//! Plain data types and functions; reading and writing files is done elsewhere.

pub mod columns;
mod design;
mod drift;
mod dynamic_analysis;
mod stability;
mod static_analysis;
mod static_runs;
mod turbulence_curves;

pub use design::{design_summary, DesignSummary, FactorLevels, Level, OffDesignPoint};
pub use drift::{drift_correct_runs, drift_corrected_loads};
pub use dynamic_analysis::{
    family_design_points, fit_dynamic_models, AerodynamicCoefficient, DynamicFactor, DynamicFamily,
    DynamicModel, DynamicRun, PointType, TurbulenceGrid,
};
pub use stability::{
    mac_leading_edge_shift_m, neutral_point_m, neutral_point_shift, NeutralPointShift,
    SweepProjection, WingGeometry,
};
pub use static_analysis::{
    analyse_static, nrmsd, DerivativeSummary, StaticAnalysis, StaticDerivative, SubsetLine,
};
pub use static_runs::{
    BalanceLoads, BalanceReading, FlightAngle, LoadChannel, RawBalanceReadings,
    StaticConfiguration, StaticRun,
};
pub use turbulence_curves::{
    turbulence_response_curves, CurveExtremum, SectionConditions, SectionCurve,
    TurbulenceResponseCurves,
};

use mavpc_numerics::regression::RegressionError;

/// Errors of the tunnel analyses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TunnelError {
    #[error(transparent)]
    Regression(#[from] RegressionError),
    #[error("no runs for {what}; expected at least one")]
    NoRuns { what: String },
    #[error("{derivative:?} subset at held angle {held_angle_deg} deg has {points} points; expected at least 3 for a line with a residual")]
    SubsetTooSmall {
        derivative: StaticDerivative,
        held_angle_deg: f64,
        points: usize,
    },
    #[error("NRMSD needs measured values with a nonzero range (Eq 4-1); got {count} values all equal to {value}")]
    FlatMeasurements { count: usize, value: f64 },
    #[error("expected {expected} {what}, got {got}")]
    LengthMismatch {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    #[error("no {derivative:?} summary for sweep {sweep_le_deg} deg, turbulence {turbulence_intensity_pct} %")]
    MissingSummary {
        derivative: StaticDerivative,
        sweep_le_deg: f64,
        turbulence_intensity_pct: f64,
    },
    #[error("drift correction needs distinct pre and post reading times; both are at {time_s} s")]
    CoincidentDriftReadings { time_s: f64 },
    #[error("section conditions give no value for factor `{key}`; expected one per factor other than `{free}`")]
    MissingCondition { key: String, free: String },
    #[error(
        "factor `{key}` (column `{column}`) has {} level(s) ({}); the full quadratic model needs at least 3 levels \
         of every factor to estimate its square term `{key}^2`: add runs at a third level",
        levels.len(),
        levels.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", ")
    )]
    TooFewLevels {
        column: &'static str,
        key: &'static str,
        levels: Vec<f64>,
    },
    #[error(
        "the design cannot support the full quadratic model: term `{term}` is numerically a combination of the \
         terms before it, so the runs do not vary its factors ({factors}) independently; add runs that do"
    )]
    DesignRankDeficient { term: String, factors: String },
    #[error("model mismatch: {0}")]
    ModelMismatch(String),
    #[error("least-squares line fit failed: {0}")]
    LineFit(String),
}
