//! mavpc: reproducible-research pipeline for *Polynomial Chaos Analysis of Micro
//! Air Vehicles in Turbulence* (Roberts 2012) and Case (1967).
//!
//! This crate is the application: it registers the step kinds of every
//! chapter (the `mavpc-steps-*` crates), assembles the report step from the
//! chapters' assessments, and provides the `mavpc` command line and `mavpc
//! bench`. ARCHITECTURE.md maps the workspace.

pub mod bench;
pub mod cli;
mod report;

pub use report::Report;

use mavpc_engine::bench::BenchCase;
use mavpc_engine::Registry;

/// Every step kind mavpc provides.
pub fn registry() -> Registry {
    let mut r = Registry::new();
    mavpc_steps_ch4::register(&mut r);
    mavpc_steps_ch6::register(&mut r);
    mavpc_steps_pc::register(&mut r);
    mavpc_steps_case1967::register(&mut r);
    mavpc_steps_ch78::register(&mut r);
    r.register::<Report>();
    r
}

/// Benchmarks of step computations beyond their run time (`mavpc bench`).
pub fn bench_cases() -> Vec<BenchCase> {
    vec![
        mavpc_steps_ch6::BENCH,
        mavpc_steps_pc::BENCH_PC_COMPUTE,
        mavpc_steps_pc::BENCH_PC_VS_MONTE_CARLO,
        mavpc_steps_case1967::program_bench_case(),
        mavpc_steps_case1967::kernel_bench_case(),
        mavpc_steps_ch78::germ_space::BENCH,
    ]
}
