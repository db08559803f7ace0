//! Polynomial chaos (Chapter 5 and Section 6.5): the steps `pc_expand`,
//! `pc_convergence`, `pc_simulate` and `pc_monte_carlo` on the linear model
//! Eq 6-40, the time-domain Monte Carlo checks of `genmav_turbulence_mc`
//! (Sec 6.5, Sec 9.2), their benchmarks and their report assessments.

mod assess;
mod assess_section_6_5;
mod band_runs;
mod channels;
pub mod expansion;
mod figures;
pub mod genmav_turbulence_mc;
mod modes;
pub mod pc_convergence;
pub mod pc_expand;
pub mod pc_monte_carlo;
pub mod pc_simulate;
mod printed_control;
mod reference;

pub use assess::assess as assess_chapter_5;
pub use assess_section_6_5::assess_section_6_5;
pub use genmav_turbulence_mc::GenmavTurbulenceMc;
pub use modes::ModeRow;
pub use pc_convergence::PcConvergence;
pub use pc_expand::PcExpand;
pub use pc_monte_carlo::{PcMonteCarlo, BENCH_PC_COMPUTE, BENCH_PC_VS_MONTE_CARLO};
pub use pc_simulate::PcSimulate;

/// Registers this chapter's step kinds.
pub fn register(registry: &mut mavpc_engine::Registry) {
    registry
        .register::<PcExpand>()
        .register::<PcConvergence>()
        .register::<PcSimulate>()
        .register::<PcMonteCarlo>()
        .register::<GenmavTurbulenceMc>();
}
