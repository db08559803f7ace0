//! Chapters 7–8 (path probabilities and LQR tracking): the steps
//! `lateral_model` (Eq 8-2), `lqr` (Eq 8-8/8-9), `path_evaluation`
//! (Algorithms 7.1/7.2 for the three examples, Figs 7-7…8-13, Tables 8-1/8-2)
//! with the germ-space method beside them, and `path_monte_carlo`, and their
//! report assessments.

mod assess;
mod decomposition;
pub mod germ_space;
pub mod lateral_model;
pub mod lqr;
pub mod path_evaluation;
mod path_figures;
pub mod path_monte_carlo;
mod path_setup;
pub mod printed_control;

pub use assess::assess;
pub use lateral_model::{LateralModel, LateralVehicle};
pub use lqr::{Controller, DesignModel, Lqr};
pub use path_evaluation::{Example, PathEvaluation, PathEvaluationArtifact};
pub use path_monte_carlo::PathMonteCarlo;

/// Registers this chapter's step kinds.
pub fn register(registry: &mut mavpc_engine::Registry) {
    registry
        .register::<LateralModel>()
        .register::<Lqr>()
        .register::<PathEvaluation>()
        .register::<PathMonteCarlo>();
}
