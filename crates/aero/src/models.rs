//! Linear models as they travel between steps (their published JSON and LaTeX
//! forms are `mavpc_render::equations`).

use mavpc_numerics::linsys::ParametricStateSpace;
use serde::{Deserialize, Serialize};

/// A parametric state-space model passed from one step to the next (Eq 6-38,
/// Eq 6-40, Eq 8-2), with what a reader of any result computed from it must
/// know: where its numbers come from and which conventions produced them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelArtifact {
    /// The dissertation's equation, e.g. "Eq 6-40".
    pub equation: String,
    /// Provenance of the numbers (e.g. "Computed from reconstructed data …"),
    /// repeated in the notes of every table and figure computed from the model.
    pub data_note: String,
    /// Conventions and calibrated values in use, one sentence each (the report
    /// lists them).
    pub conventions: Vec<String>,
    pub model: ParametricStateSpace,
}
