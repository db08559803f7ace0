//! Chapter 6, Sections 6.1–6.4 (the aircraft model parametric in turbulence):
//! the steps `avl_scaling` (Eq 6-37/6-38), `linearize` (Eq 6-40) and
//! `modal_parametric` (Figs 6-1…6-10, the parameterized columns of
//! Tables 6-1…6-4), their benchmark and their report assessments. Each step's
//! module declares the ids of the artifacts it publishes.

mod assess;
pub mod avl_scaling;
mod bench;
pub mod equation;
pub mod linearize;
mod modal_figures;
pub mod modal_parametric;
mod modal_params;

pub use assess::assess;
pub use avl_scaling::{AvlRatioScaling, AvlScalingParams, TrimSource};
pub use bench::CASE as BENCH;
pub use linearize::{Linearize, LinearizeParams};
pub use modal_parametric::{ModalParametric, NominalMode, NominalModes};
pub use modal_params::ModalParametricParams;

/// Registers this chapter's step kinds.
pub fn register(registry: &mut mavpc_engine::Registry) {
    registry
        .register::<AvlRatioScaling>()
        .register::<Linearize>()
        .register::<ModalParametric>();
}
