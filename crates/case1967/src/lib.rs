//! Case (1967): C_L-coupling of the lateral motion of two aircraft in
//! atmospheric turbulence, rebuilt digitally.
//!
//! - [`data`]: Table I, program constants, program of runs and the readings
//!   of the ambiguous items (loader for `data/case1967/aircraft.yaml`);
//! - [`model`]: Eq 2.7, coupled and uncoupled, under those readings, and the
//!   ν ↔ C_mα relation (Table III);
//! - [`modes`]: lateral quartic and roots, Tables II and III;
//! - [`gusts`]: the seeded gust block (filters, correlator, streams);
//! - [`reference`]: Table IV and the exact (Lyapunov) uncoupled RMS;
//! - [`response`]: the recorded variables;
//! - [`program`]: the program of runs as a list of cases;
//! - [`simulate`]: lock-step coupled/uncoupled RK4 on common gusts, with the
//!   Appendix D measurement emulated, divergence detection, time histories;
//! - [`runs`]: replicates in parallel, the extra-length run;
//! - [`statistics`]: η statistics with intervals;
//! - [`claims`]: the report's claims S1–S9 judged.
pub mod claims;
pub mod data;
pub mod gusts;
pub mod model;
pub mod modes;
pub mod program;
pub mod reference;
pub mod response;
pub mod runs;
pub mod simulate;
pub mod statistics;

#[cfg(test)]
mod validation_tests;

/// Errors of the Case (1967) module; each message says what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Case1967Error {
    #[error("aircraft data: {reason}")]
    Data { reason: String },
    #[error("invalid {name}: {reason}")]
    InvalidSetting { name: &'static str, reason: String },
    #[error("numerical failure: {0}")]
    Numerical(String),
    #[error(transparent)]
    Turbulence(#[from] mavpc_numerics::turbulence::TurbulenceError),
}
