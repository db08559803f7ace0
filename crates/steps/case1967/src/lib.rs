//! Case (1967): the steps `case1967_model` (Tables I–IV, lateral roots, exact
//! RMS, Figs 1–2) and `case1967_runs` (the program of runs, η with intervals,
//! the claims, Figs 4–14), the data of their figures, their benchmark and
//! their report assessments.

mod assess;
mod bench;
pub mod case1967_model;
pub mod case1967_runs;
mod figures;
pub mod rounding;

pub use assess::assess;
pub use bench::{kernel_bench_case, program_bench_case};
pub use case1967_model::{Case1967Model, Case1967ModelArtifact};
pub use case1967_runs::{Case1967Runs, Case1967RunsSummary};

/// Registers this chapter's step kinds.
pub fn register(registry: &mut mavpc_engine::Registry) {
    registry
        .register::<Case1967Model>()
        .register::<Case1967Runs>();
}
