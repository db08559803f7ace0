//! Numerical building blocks of mavpc. They know nothing of the pipeline, of
//! files or of rendering: typed values in, typed values out.
//!
//! - [`linsys`]: state-space models (also parametric in one variable),
//!   matrix exponential, discretization, eigen-decomposition, Lyapunov;
//! - [`regression`]: OLS with standard errors and t-tests, response-surface
//!   coding, backward elimination (Chapter 4);
//! - [`polychaos`]: Wiener–Askey bases, quadrature, Galerkin projection,
//!   statistics and densities (Chapter 5);
//! - [`control`]: CARE, LQR tracking, the lateral model (Chapter 8);
//! - [`probability`]: crossing-time pdfs and path probabilities (Chapter 7);
//! - [`turbulence`]: spectra, shaping filters, Dryden, running statistics;
//! - [`statistics`]: sample means with Student-t intervals.

pub mod control;
pub mod decimal;
pub mod linsys;
pub mod polychaos;
pub mod probability;
pub mod regression;
pub mod statistics;
pub mod turbulence;
