//! The pipeline engine: configuration, DAG, cache, runner.
//!
//! It knows nothing of aerodynamics: step kinds come from a [`Registry`] the
//! caller builds (`mavpc::registry()` for mavpc), and artifacts are
//! tables, figures, values and texts.

mod artifact;
pub mod bench;
pub mod cache;
mod config;
pub mod dag;
mod harness;
mod ids;
pub mod manifest;
mod progress;
mod publish;
mod rehydrate;
mod runner;
pub mod schema;
mod step;

pub use artifact::{Artifact, Outputs, UpstreamArtifact};
pub use cache::StepCost;
pub use config::{
    ConfigError, ConfigErrorKind, Overrides, Pipeline, SlotBinding, Source, StepInstance,
};
pub use harness::StepRun;
pub use ids::{ArtifactName, FigureId, ModelId, OutputSpec, Publish, TableId, Untyped, ValueId};
pub use progress::{
    default_reporter, human_seconds, Outcome, PlainReporter, Reporter, SilentReporter, StepProgress,
};
pub use publish::Layout;
pub use runner::{Engine, Freshness, RunOptions, RunSummary, Status};
pub use step::{
    Accepts, Input, InputFile, InputSpec, Inputs, ParamDoc, Registry, Step, StepContext, StepKind,
    StepParams,
};
