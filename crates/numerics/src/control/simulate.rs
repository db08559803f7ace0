//! Time simulation of linear models with first-order-hold inputs, for the
//! closed-loop trajectories of Chapter 8 and the Monte Carlo validation.

use super::ControlError;
use crate::linsys::{expm, Matrix, StateSpace, Vector};
use serde::{Deserialize, Serialize};

/// Exact first-order-hold discretization: for inputs linear between samples,
/// x_{k+1} = Φ x_k + Γ0 u_k + Γ1 u_{k+1}. From the augmented exponential
/// exp([[A dt, B dt, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γa, Γb], [0, I, I], [0, 0, I]]
/// with Γ0 = Γa − Γb and Γ1 = Γb. (`linsys` has only the zero-order hold.)
#[derive(Debug, Clone)]
pub struct FirstOrderHold {
    pub phi: Matrix,
    pub gamma0: Matrix,
    pub gamma1: Matrix,
}

/// See [`FirstOrderHold`].
pub fn first_order_hold(a: &Matrix, b: &Matrix, dt: f64) -> FirstOrderHold {
    let (n, m) = (a.nrows(), b.ncols());
    let mut aug = Matrix::zeros(n + 2 * m, n + 2 * m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * dt));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * dt));
    aug.view_mut((n, n + m), (m, m))
        .copy_from(&Matrix::identity(m, m));
    let e = expm(&aug);
    let gamma_a = e.view((0, n), (n, m)).into_owned();
    let gamma_b = e.view((0, n + m), (n, m)).into_owned();
    FirstOrderHold {
        phi: e.view((0, 0), (n, n)).into_owned(),
        gamma0: &gamma_a - &gamma_b,
        gamma1: gamma_b,
    }
}

/// An input signal of time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum InputSignal {
    /// Held at one value (e.g. 1 for the reference-flight input).
    Constant(f64),
    /// Linear between breakpoints (times increasing), constant outside them.
    PiecewiseLinear { times_s: Vec<f64>, values: Vec<f64> },
}

impl InputSignal {
    /// Checks breakpoints: equal lengths, at least one, strictly increasing times.
    pub fn validate(&self) -> Result<(), ControlError> {
        if let Self::PiecewiseLinear { times_s, values } = self {
            if times_s.is_empty() || times_s.len() != values.len() {
                return Err(ControlError::Signal(format!(
                    "{} breakpoint times and {} values: expected equal, non-zero counts",
                    times_s.len(),
                    values.len()
                )));
            }
            if let Some(w) = times_s.windows(2).find(|w| w[1] <= w[0]) {
                return Err(ControlError::Signal(format!(
                    "breakpoint times must increase strictly, found {} then {}",
                    w[0], w[1]
                )));
            }
        }
        Ok(())
    }

    /// Value at time t.
    pub fn value_at(&self, t: f64) -> f64 {
        match self {
            Self::Constant(v) => *v,
            Self::PiecewiseLinear { times_s, values } => {
                let k = times_s.partition_point(|&tk| tk <= t);
                if k == 0 {
                    values[0]
                } else if k == times_s.len() {
                    values[k - 1]
                } else {
                    let f = (t - times_s[k - 1]) / (times_s[k] - times_s[k - 1]);
                    values[k - 1] + f * (values[k] - values[k - 1])
                }
            }
        }
    }
}

/// A uniform time grid t_k = start_s + k·dt_s, k = 0..=n_steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeGrid {
    pub start_s: f64,
    pub dt_s: f64,
    pub n_steps: usize,
}

impl TimeGrid {
    pub fn times(&self) -> Vec<f64> {
        (0..=self.n_steps)
            .map(|k| self.start_s + k as f64 * self.dt_s)
            .collect()
    }
}

/// A discretized model with its sampled inputs, reused for many initial
/// conditions (Monte Carlo) or for mean and covariance propagation.
#[derive(Debug, Clone)]
pub struct DiscreteSimulation {
    pub hold: FirstOrderHold,
    pub times_s: Vec<f64>,
    /// Column k: Γ0 u_k + Γ1 u_{k+1} (n × n_steps).
    pub forcing: Matrix,
}

impl DiscreteSimulation {
    /// Discretizes `model` on `grid` with one signal per input (sampled on the
    /// grid, first-order hold in between: exact for piecewise-linear signals
    /// whose breakpoints lie on the grid).
    pub fn new(
        model: &StateSpace,
        inputs: &[InputSignal],
        grid: &TimeGrid,
    ) -> Result<Self, ControlError> {
        Self::from_samples(model, &Self::sample_inputs(inputs, grid)?, grid)
    }

    /// The signals sampled at the grid times: row j is input j (m × (n_steps + 1)).
    /// Sample once and reuse with [`Self::from_samples`] for many models.
    pub fn sample_inputs(inputs: &[InputSignal], grid: &TimeGrid) -> Result<Matrix, ControlError> {
        for signal in inputs {
            signal.validate()?;
        }
        let times = grid.times();
        Ok(Matrix::from_fn(inputs.len(), times.len(), |j, k| {
            inputs[j].value_at(times[k])
        }))
    }

    /// [`Self::new`] with the inputs already sampled on `grid`.
    pub fn from_samples(
        model: &StateSpace,
        samples: &Matrix,
        grid: &TimeGrid,
    ) -> Result<Self, ControlError> {
        if samples.shape() != (model.inputs.len(), grid.n_steps + 1) {
            return Err(ControlError::Signal(format!(
                "{}×{} input samples for a model with {} inputs on {} grid times",
                samples.nrows(),
                samples.ncols(),
                model.inputs.len(),
                grid.n_steps + 1
            )));
        }
        if grid.dt_s.is_nan() || grid.dt_s <= 0.0 {
            return Err(ControlError::Signal(format!(
                "time step {} s: expected > 0",
                grid.dt_s
            )));
        }
        let hold = first_order_hold(&model.a, &model.b, grid.dt_s);
        let n = grid.n_steps;
        let forcing = &hold.gamma0 * samples.columns(0, n) + &hold.gamma1 * samples.columns(1, n);
        Ok(Self {
            hold,
            times_s: grid.times(),
            forcing,
        })
    }

    /// States at every grid time from x(t_0) = x0.
    pub fn run(&self, x0: &Vector) -> Vec<Vector> {
        self.run_from(0, x0)
    }

    /// States at grid times t_start.. from x(t_start) = x0 (restarts mid-grid).
    pub fn run_from(&self, start: usize, x0: &Vector) -> Vec<Vector> {
        let mut states = Vec::with_capacity(self.times_s.len().saturating_sub(start));
        states.push(x0.clone());
        for k in start..self.forcing.ncols() {
            let mut next = self.forcing.column(k).into_owned();
            next.gemv(1.0, &self.hold.phi, states.last().unwrap_or(x0), 1.0);
            states.push(next);
        }
        states
    }

    /// The states `selected` at every grid time from x(t_0) = x0 (one series
    /// per selected state), stepping in place: the Monte Carlo inner loop,
    /// which needs a few states of many paths.
    pub fn run_selected(&self, x0: &Vector, selected: &[usize]) -> Vec<Vec<f64>> {
        let mut series: Vec<Vec<f64>> = selected
            .iter()
            .map(|&j| {
                let mut v = Vec::with_capacity(self.times_s.len());
                v.push(x0[j]);
                v
            })
            .collect();
        let mut x = x0.clone();
        let mut next = x0.clone();
        for k in 0..self.forcing.ncols() {
            next.copy_from(&self.forcing.column(k));
            next.gemv(1.0, &self.hold.phi, &x, 1.0);
            std::mem::swap(&mut x, &mut next);
            for (s, &j) in series.iter_mut().zip(selected) {
                s.push(x[j]);
            }
        }
        series
    }

    /// Mean and covariance at grid times t_start.. for a random state at t_start with
    /// mean `mean0` and covariance `cov0` (the dynamics are deterministic, so
    /// m_{k+1} = Φ m_k + f_k and P_{k+1} = Φ P_k Φᵀ: exact for any distribution).
    pub fn propagate_moments(
        &self,
        start: usize,
        mean0: &Vector,
        cov0: &Matrix,
    ) -> (Vec<Vector>, Vec<Matrix>) {
        let means = self.run_from(start, mean0);
        let mut covs = Vec::with_capacity(means.len());
        covs.push(cov0.clone());
        for _ in start..self.forcing.ncols() {
            let p = covs.last().unwrap_or(cov0);
            let next = &self.hold.phi * p * self.hold.phi.transpose();
            covs.push((&next + next.transpose()) * 0.5);
        }
        (means, covs)
    }
}
