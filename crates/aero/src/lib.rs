//! Aerodynamics and the studies built on it, without the pipeline:
//!
//! - [`tunnel`]: the Chapter 4 wind-tunnel analyses on typed runs;
//! - [`longitudinal`]: the Chapter 6 model parametric in turbulence intensity
//!   (AVL-ratio scaling, linearization, modal sweeps);
//! - [`avl`]: the AVL stability model of `data/avl/genmav.yaml` (Eq 6-36, Eq 8-1);
//! - [`models`]: the state-space model passed between steps and its published
//!   JSON and LaTeX forms;
//! - [`missions`]: the mission definitions of Chapters 7–8 and the vehicles
//!   that fly them;
//! - [`parametric_mc`]: Monte Carlo of a model parametric in turbulence intensity.

pub mod avl;
pub mod longitudinal;
pub mod missions;
pub mod models;
pub mod parametric_mc;
pub mod tunnel;
