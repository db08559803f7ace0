//! State-space model types shared by every step that consumes a linear model.

use super::{serde_matrix, Matrix};
use serde::{Deserialize, Serialize};

/// A named signal (state or input) with its unit, e.g. `u` in `m/s`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Signal {
    pub name: String,
    pub unit: String,
}

impl Signal {
    pub fn new(name: &str, unit: &str) -> Self {
        Self {
            name: name.to_owned(),
            unit: unit.to_owned(),
        }
    }
}

/// ẋ = A x + B u with named states and inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StateSpace {
    pub states: Vec<Signal>,
    pub inputs: Vec<Signal>,
    #[serde(with = "serde_matrix")]
    pub a: Matrix,
    #[serde(with = "serde_matrix")]
    pub b: Matrix,
}

impl StateSpace {
    /// Checks that A is n×n and B is n×m for the named states and inputs.
    pub fn new(
        states: Vec<Signal>,
        inputs: Vec<Signal>,
        a: Matrix,
        b: Matrix,
    ) -> Result<Self, String> {
        let (n, m) = (states.len(), inputs.len());
        if a.shape() != (n, n) {
            return Err(format!(
                "A is {}×{}, expected {n}×{n} for {n} states",
                a.nrows(),
                a.ncols()
            ));
        }
        if b.shape() != (n, m) {
            return Err(format!(
                "B is {}×{}, expected {n}×{m} for {n} states and {m} inputs",
                b.nrows(),
                b.ncols()
            ));
        }
        Ok(Self {
            states,
            inputs,
            a,
            b,
        })
    }

    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    /// Index of the state called `name`.
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.states.iter().position(|s| s.name == name)
    }
}

/// A model polynomial in one scalar parameter p:
/// A(p) = Σₖ pᵏ·A_k, B(p) = Σₖ pᵏ·B_k (Eq 6-38 is quadratic, Eq 6-40 linear).
///
/// `parameter_reference` is the physical value at p = 0: Eq 6-40 is written in
/// Ĩ = I − 3.5 %, so its reference is 3.5.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametricStateSpace {
    pub states: Vec<Signal>,
    pub inputs: Vec<Signal>,
    pub parameter: Signal,
    pub parameter_reference: f64,
    #[serde(with = "serde_matrix::list")]
    pub a: Vec<Matrix>,
    #[serde(with = "serde_matrix::list")]
    pub b: Vec<Matrix>,
}

impl ParametricStateSpace {
    /// Polynomial degree of A(p) (0 for a constant model).
    pub fn a_degree(&self) -> usize {
        self.a.len().saturating_sub(1)
    }

    /// A(p) by Horner's rule.
    pub fn a_at(&self, p: f64) -> Matrix {
        horner(&self.a, p, self.states.len(), self.states.len())
    }

    /// B(p) by Horner's rule.
    pub fn b_at(&self, p: f64) -> Matrix {
        horner(&self.b, p, self.states.len(), self.inputs.len())
    }

    /// dA/dp at p.
    pub fn a_derivative_at(&self, p: f64) -> Matrix {
        let n = self.states.len();
        let mut d = Matrix::zeros(n, n);
        for (k, ak) in self.a.iter().enumerate().skip(1) {
            d += ak * (k as f64 * p.powi(k as i32 - 1));
        }
        d
    }

    /// The frozen model at parameter value p.
    pub fn at(&self, p: f64) -> StateSpace {
        StateSpace {
            states: self.states.clone(),
            inputs: self.inputs.clone(),
            a: self.a_at(p),
            b: self.b_at(p),
        }
    }
}

fn horner(coeffs: &[Matrix], p: f64, rows: usize, cols: usize) -> Matrix {
    coeffs
        .iter()
        .rev()
        .fold(Matrix::zeros(rows, cols), |acc, c| acc * p + c)
}
