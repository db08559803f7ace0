//! Time simulation by exact discretization.
//!
//! x_{k+1} = Φ x_k + Γ u_k with Φ = e^{A dt} and Γ the zero-order-hold input
//! matrix (`linsys::zoh`). For inputs held constant over each step this is
//! the exact solution at the grid times, whatever dt: there is no truncation
//! error to accumulate, only round-off, so long horizons (100 s and more) are
//! as accurate as short ones for a stable A.

use super::{ExpandedSystem, PolyChaosError};
use crate::linsys::{expm, zoh, Matrix, StateSpace, Vector};
use serde::{Deserialize, Serialize};

/// Uniform time grid t_k = k·dt, k = 0…n_steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeGrid {
    pub dt_s: f64,
    pub n_steps: usize,
}

impl TimeGrid {
    /// Checks dt > 0 and finite.
    pub fn new(dt_s: f64, n_steps: usize) -> Result<Self, PolyChaosError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(PolyChaosError::InvalidArgument {
                what: "time step dt_s",
                reason: format!("{dt_s}, expected a finite positive number"),
            });
        }
        Ok(Self { dt_s, n_steps })
    }

    /// The grid whose steps of `dt_s` reach `horizon_s` (rounded to the
    /// nearest whole number of steps).
    pub fn to_horizon(dt_s: f64, horizon_s: f64) -> Result<Self, PolyChaosError> {
        let grid = Self::new(dt_s, 0)?;
        if !(horizon_s.is_finite() && horizon_s >= 0.0) {
            return Err(PolyChaosError::InvalidArgument {
                what: "horizon_s",
                reason: format!("{horizon_s}, expected a finite number ≥ 0"),
            });
        }
        Ok(Self {
            n_steps: (horizon_s / dt_s).round() as usize,
            ..grid
        })
    }

    /// t_0 … t_n.
    pub fn times_s(&self) -> Vec<f64> {
        (0..=self.n_steps).map(|k| k as f64 * self.dt_s).collect()
    }

    /// Index of the grid time equal to `t_s` (within 1e-9·dt).
    pub fn index_of(&self, t_s: f64) -> Option<usize> {
        let k = (t_s / self.dt_s).round();
        let ok = k >= 0.0
            && (k as usize) <= self.n_steps
            && (k * self.dt_s - t_s).abs() <= 1e-9 * self.dt_s;
        ok.then_some(k as usize)
    }
}

/// Inputs held constant over each step (zero-order hold).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InputHistory {
    /// Free response.
    Zero,
    /// The same input vector at every step.
    Constant(Vec<f64>),
    /// One input vector per step (n_steps entries; the value over [t_k, t_{k+1})).
    PerStep(Vec<Vec<f64>>),
}

impl InputHistory {
    fn check(&self, n_inputs: usize, n_steps: usize) -> Result<(), PolyChaosError> {
        let mismatch = |expected, got| PolyChaosError::DimensionMismatch {
            what: "input vector",
            expected,
            got,
        };
        match self {
            Self::Zero => Ok(()),
            Self::Constant(u) if u.len() != n_inputs => Err(mismatch(n_inputs, u.len())),
            Self::Constant(_) => Ok(()),
            Self::PerStep(us) => {
                if us.len() != n_steps {
                    return Err(PolyChaosError::DimensionMismatch {
                        what: "input history (one vector per step)",
                        expected: n_steps,
                        got: us.len(),
                    });
                }
                match us.iter().find(|u| u.len() != n_inputs) {
                    Some(u) => Err(mismatch(n_inputs, u.len())),
                    None => Ok(()),
                }
            }
        }
    }

    fn at(&self, step: usize) -> Option<&[f64]> {
        match self {
            Self::Zero => None,
            Self::Constant(u) => Some(u),
            Self::PerStep(us) => Some(&us[step]),
        }
    }
}

/// Propagates ẋ = A x + B u exactly over `grid`, calling `visit(k, x_k)` at
/// every grid time, k = 0…n_steps (shared by the PC simulation and the
/// Monte Carlo / quadrature references).
pub fn propagate(
    system: &StateSpace,
    x0: &Vector,
    grid: &TimeGrid,
    inputs: &InputHistory,
    mut visit: impl FnMut(usize, &Vector),
) -> Result<(), PolyChaosError> {
    let n = system.n_states();
    if x0.len() != n {
        return Err(PolyChaosError::DimensionMismatch {
            what: "initial state",
            expected: n,
            got: x0.len(),
        });
    }
    inputs.check(system.inputs.len(), grid.n_steps)?;
    let (phi, gamma): (Matrix, Option<Matrix>) = match inputs {
        InputHistory::Zero => (expm(&(&system.a * grid.dt_s)), None),
        _ => {
            let d = zoh(&system.a, &system.b, grid.dt_s);
            (d.phi, Some(d.gamma))
        }
    };
    let mut x = x0.clone();
    let mut next = Vector::zeros(n);
    visit(0, &x);
    for k in 0..grid.n_steps {
        next.gemv(1.0, &phi, &x, 0.0);
        if let (Some(g), Some(u)) = (&gamma, inputs.at(k)) {
            next.gemv(1.0, g, &Vector::from_column_slice(u), 1.0);
        }
        std::mem::swap(&mut x, &mut next);
        visit(k + 1, &x);
    }
    Ok(())
}

/// PC coefficients over time: `coefficients[k]` is the state-major vector
/// (n(p+1) entries) at `times_s[k]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PcTrajectory {
    pub times_s: Vec<f64>,
    pub n_physical_states: usize,
    pub n_terms: usize,
    pub coefficients: Vec<Vec<f64>>,
}

impl PcTrajectory {
    /// Coefficients x_{i,0…p} of physical state i at time index k.
    pub fn state_coefficients(&self, step: usize, state: usize) -> &[f64] {
        &self.coefficients[step][state * self.n_terms..(state + 1) * self.n_terms]
    }

    /// Coefficients of a linear output y = Σ_i w_i x_i (e.g. α = w/U0 in
    /// degrees): by linearity y_k = Σ_i w_i x_{i,k}.
    pub fn output_coefficients(
        &self,
        step: usize,
        weights: &[f64],
    ) -> Result<Vec<f64>, PolyChaosError> {
        if weights.len() != self.n_physical_states {
            return Err(PolyChaosError::DimensionMismatch {
                what: "output weights (one per physical state)",
                expected: self.n_physical_states,
                got: weights.len(),
            });
        }
        let mut y = vec![0.0; self.n_terms];
        for (i, w) in weights.iter().enumerate() {
            for (yk, xk) in y.iter_mut().zip(self.state_coefficients(step, i)) {
                *yk += w * xk;
            }
        }
        Ok(y)
    }
}

/// Simulates the expanded system from the coefficient vector `x0` (see
/// `initial`) with deterministic inputs.
pub fn simulate_expanded(
    system: &ExpandedSystem,
    x0: &Vector,
    grid: &TimeGrid,
    inputs: &InputHistory,
) -> Result<PcTrajectory, PolyChaosError> {
    let mut coefficients = Vec::with_capacity(grid.n_steps + 1);
    propagate(&system.state_space, x0, grid, inputs, |_, x| {
        coefficients.push(x.as_slice().to_vec())
    })?;
    Ok(PcTrajectory {
        times_s: grid.times_s(),
        n_physical_states: system.n_physical_states(),
        n_terms: system.n_terms(),
        coefficients,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linsys::Signal;

    fn oscillator() -> StateSpace {
        // Lightly damped oscillator ωn = 1, ζ = 0.01, forced through x2.
        StateSpace::new(
            vec![Signal::new("x1", "m"), Signal::new("x2", "m/s")],
            vec![Signal::new("f", "N")],
            Matrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, -0.02]),
            Matrix::from_row_slice(2, 1, &[0.0, 1.0]),
        )
        .unwrap()
    }

    #[test]
    fn long_horizon_stepping_equals_the_one_shot_exponential() {
        let sys = oscillator();
        let grid = TimeGrid::to_horizon(0.05, 100.0).unwrap();
        let x0 = Vector::from_vec(vec![1.0, 0.0]);
        let mut last = Vector::zeros(2);
        propagate(&sys, &x0, &grid, &InputHistory::Zero, |_, x| {
            last = x.clone()
        })
        .unwrap();
        let exact = expm(&(&sys.a * 100.0)) * &x0;
        assert!(
            (&last - &exact).norm() < 1e-11 * exact.norm(),
            "{last} vs {exact}"
        );
    }

    #[test]
    fn constant_input_reaches_the_static_gain_and_matches_the_closed_form() {
        // x1(t) for a unit step on ẍ + 0.02ẋ + x = f: 1 − e^{−ζt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t).
        let sys = oscillator();
        let grid = TimeGrid::to_horizon(0.1, 30.0).unwrap();
        let mut out = Vec::new();
        propagate(
            &sys,
            &Vector::zeros(2),
            &grid,
            &InputHistory::Constant(vec![1.0]),
            |_, x| out.push(x[0]),
        )
        .unwrap();
        let (z, wd) = (0.01f64, (1.0f64 - 1e-4).sqrt());
        for (k, t) in grid.times_s().iter().enumerate() {
            let exact = 1.0 - (-z * t).exp() * ((wd * t).cos() + z / wd * (wd * t).sin());
            assert!((out[k] - exact).abs() < 1e-12, "t={t}");
        }
        let bad = InputHistory::PerStep(vec![vec![1.0]; 3]);
        assert!(propagate(&sys, &Vector::zeros(2), &grid, &bad, |_, _| ()).is_err());
    }

    #[test]
    fn grid_indexing() {
        let g = TimeGrid::to_horizon(0.05, 100.0).unwrap();
        assert_eq!(g.n_steps, 2000);
        assert_eq!(g.index_of(0.5), Some(10));
        assert_eq!(g.index_of(100.0), Some(2000));
        assert_eq!(g.index_of(0.52), None);
        assert!(TimeGrid::new(0.0, 3).is_err());
    }
}
