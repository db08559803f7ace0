//! Rendering: one [`tables::Table`] → CSV, Markdown and LaTeX; one
//! [`figures::Figure`] description → PNG and SVG in one publication style;
//! a state-space model → its published JSON and LaTeX ([`equations`]).
//! Knows nothing of the pipeline or of what the numbers mean.

pub mod equations;
pub mod figures;
pub mod tables;
