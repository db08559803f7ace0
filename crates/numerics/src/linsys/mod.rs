//! Linear time-invariant systems: state-space models, matrix exponentials, exact
//! discretization, eigen-analysis and Lyapunov equations.
//!
//! This module knows nothing of aircraft or of the pipeline. Matrices are
//! `nalgebra::DMatrix<f64>`; the non-symmetric eigen-decomposition (with
//! eigenvectors) comes from faer, which nalgebra lacks.

mod discretize;
mod eigen;
mod lyapunov;
mod model;
pub mod serde_matrix;

pub use discretize::{expm, van_loan, zoh, Discretized};
pub use eigen::{damping_ratio, eigen, natural_frequency, Mode};
pub use lyapunov::lyapunov;
pub use model::{ParametricStateSpace, Signal, StateSpace};

/// Dense real matrix used throughout mavpc.
pub type Matrix = nalgebra::DMatrix<f64>;
/// Dense real column vector.
pub type Vector = nalgebra::DVector<f64>;
/// Complex scalar (shared by nalgebra and faer).
pub type Complex = nalgebra::Complex<f64>;
