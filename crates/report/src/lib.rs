//! The reproduction report's machinery: what an assessment can look at
//! ([`context::Context`]: our artifacts, the published values, the errata),
//! comparisons with printed digits ([`comparison`]), verdicts ([`assess`])
//! and the rendering of `results/REPORT.md` ([`render`]).
//!
//! It knows no chapter: each chapter's step crate assesses its own published
//! items with these primitives, and the report step collects them.

pub mod assess;
pub mod comparison;
pub mod context;
pub mod evidence;
pub mod render;

use assess::{Assessment, Verdict};
use mavpc_published::PublishedEntry;

/// One published item with its assessment and verdict.
pub struct ItemReport<'a> {
    pub entry: &'a PublishedEntry,
    pub assessment: Assessment,
    pub verdict: Verdict,
}
