//! Fig 5-2 (Sec 5.4.2): Monte Carlo runs against the mean ± 3σ bounds they
//! are drawn with, and the exact probability of leaving them.
//!
//! The bounds are the moments of the PC solution x(t, ξ) = Σ_k c_k(t) φ_k(ξ)
//! under one expanded mode, from the random initial state x(0, ξ) =
//! Σ_k c_k(0) φ_k(ξ) (c(0) = Re v, v the mode's eigenvector). Two kinds of
//! run share the same germ samples ξ:
//! - samples of that surrogate (the dissertation's "Monte Carlo runs of a
//!   PCE system"): the bounds describe exactly their distribution;
//! - the model frozen at Ĩ = c + s·ξ from the same x(0, ξ): they show how
//!   far the truncated expansion is from the parametric model.
//!
//! Every run is a function of ξ, so the probability that a run leaves the
//! bounds is the germ measure of a set of ξ, computed without sampling.

use mavpc_numerics::linsys::{expm, ParametricStateSpace, Vector};
use mavpc_numerics::polychaos::germ_sets::{
    expected_fraction_outside_band, paths_outside_band, probability_outside_band, surrogate_path,
};
use mavpc_numerics::polychaos::{ExpandedSystem, StateMoments, TimeGrid};
use mavpc_numerics::probability::wilson_interval;
use serde::{Deserialize, Serialize};

/// Half-width of the bounds in σ.
pub const BAND_SIGMAS: f64 = 3.0;
/// Germ cells scanned for the exact probabilities (±12σ of the germ in
/// cells of 0.03σ; narrower excursions would be missed).
const GERM_CELLS: usize = 800;
/// Normal quantile of the 95 % Wilson interval of an outside count.
const Z_95: f64 = 1.959_963_984_540_054;

/// What a run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunKind {
    /// A sample of the PC surrogate x(t, ξ).
    PcSurrogate,
    /// The parametric model frozen at Ĩ(ξ), from x(0, ξ).
    FrozenModel,
}

impl RunKind {
    pub fn label(self) -> &'static str {
        match self {
            Self::PcSurrogate => "PC surrogate runs x(t, ξ)",
            Self::FrozenModel => "frozen-model runs",
        }
    }

    pub fn id(self) -> &'static str {
        match self {
            Self::PcSurrogate => "pc_surrogate",
            Self::FrozenModel => "frozen_model",
        }
    }
}

/// Runs of one kind with their count outside the bounds and the exact
/// expectations.
#[derive(Debug, Clone, PartialEq)]
pub struct BandRuns {
    pub kind: RunKind,
    /// The output at every time, per germ sample.
    pub paths: Vec<Vec<f64>>,
    /// Runs that leave mean ± 3σ at some output time.
    pub outside: usize,
    /// 95 % Wilson interval of the probability behind `outside`.
    pub outside_interval: (f64, f64),
    /// Share of all (run, output time) samples outside.
    pub fraction_of_samples: f64,
    /// Exact probability that a run leaves the bounds at some output time.
    pub exact_probability: f64,
    /// Expected share of (run, time) samples outside.
    pub expected_fraction_of_samples: f64,
}

/// One output under one expanded mode: its PC coefficients and moments at
/// every output time, and the state coefficients at t = 0.
pub struct ModeOutput<'a> {
    pub system: &'a ExpandedSystem,
    pub model: &'a ParametricStateSpace,
    pub grid: TimeGrid,
    /// Output weights over the physical states.
    pub weights: &'a [f64],
    /// State-major coefficients at t = 0.
    pub initial: Vector,
    /// The output's coefficients at every time.
    pub coefficients: Vec<Vec<f64>>,
    pub moments: &'a [StateMoments],
}

impl ModeOutput<'_> {
    /// The surrogate's output at germ value ξ.
    fn surrogate(&self, xi: f64) -> Vec<f64> {
        surrogate_path(&self.system.basis, &self.coefficients, xi)
    }

    /// The frozen model's output at ξ: ẋ = A(Ĩ(ξ)) x from x(0, ξ), exact
    /// (x_{k+1} = e^{A dt} x_k).
    fn frozen(&self, xi: f64) -> Vec<f64> {
        let (n, terms) = (self.system.n_physical_states(), self.system.n_terms());
        let phi = self.system.basis.evaluate(xi);
        let mut x = Vector::from_fn(n, |i, _| {
            (0..terms)
                .map(|k| self.initial[i * terms + k] * phi[k])
                .sum()
        });
        let a = self.model.a_at(self.system.parameter.value(xi));
        let step = expm(&(a * self.grid.dt_s));
        let output = |x: &Vector| self.weights.iter().zip(x.iter()).map(|(w, v)| w * v).sum();
        let mut path = Vec::with_capacity(self.grid.n_steps + 1);
        path.push(output(&x));
        for _ in 0..self.grid.n_steps {
            x = &step * &x;
            path.push(output(&x));
        }
        path
    }

    /// The path of `kind` at ξ.
    pub fn path(&self, kind: RunKind, xi: f64) -> Vec<f64> {
        match kind {
            RunKind::PcSurrogate => self.surrogate(xi),
            RunKind::FrozenModel => self.frozen(xi),
        }
    }

    /// Runs of `kind` at the germ samples, counted against the bounds, with
    /// the exact expectations.
    pub fn runs(&self, kind: RunKind, germ: &[f64]) -> anyhow::Result<BandRuns> {
        let paths: Vec<Vec<f64>> = germ.iter().map(|&xi| self.path(kind, xi)).collect();
        let (outside, fraction_of_samples) = paths_outside_band(&paths, self.moments, BAND_SIGMAS);
        let distribution = self.system.basis.family().distribution();
        let exact = probability_outside_band(
            distribution,
            |xi| self.path(kind, xi),
            self.moments,
            BAND_SIGMAS,
            GERM_CELLS,
        )?;
        let interval = wilson_interval(outside as u64, paths.len() as u64, Z_95);
        Ok(BandRuns {
            kind,
            outside,
            // The Wilson lower bound of 0 successes is 0 (not its round-off).
            outside_interval: (
                if outside == 0 { 0.0 } else { interval.lower },
                interval.upper,
            ),
            fraction_of_samples,
            exact_probability: exact.probability,
            expected_fraction_of_samples: expected_fraction_outside_band(
                distribution,
                |xi| self.path(kind, xi),
                self.moments,
                BAND_SIGMAS,
                GERM_CELLS,
            ),
            paths,
        })
    }
}

/// Sample mean and standard deviation of `paths` at each of the first `n`
/// times.
pub fn sample_moments(paths: &[Vec<f64>], n: usize) -> Vec<(f64, f64)> {
    let m = paths.len().max(2) as f64;
    (0..n)
        .map(|k| {
            let mean = paths.iter().map(|p| p[k]).sum::<f64>() / m;
            let var = paths.iter().map(|p| (p[k] - mean).powi(2)).sum::<f64>() / (m - 1.0);
            (mean, var.sqrt())
        })
        .collect()
}

/// How a mode's spread behaves over a window, each curve taken without the
/// mode's decay (times e^{−Re λ t}): the σ-to-mean ratio max σ / max |mean|
/// and the pinch min σ / max σ (0 when σ vanishes once per half-cycle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpreadShape {
    pub sigma_to_mean: f64,
    pub sigma_pinch: f64,
}

impl SpreadShape {
    /// The shape of (mean, σ) at `times_s` under decay rate `decay_per_s`.
    pub fn of(times_s: &[f64], moments: &[(f64, f64)], decay_per_s: f64) -> Self {
        let undecayed = |k: usize, v: f64| v * (-decay_per_s * times_s[k]).exp();
        let (mut mean_max, mut sigma_max, mut sigma_min) = (0.0f64, 0.0f64, f64::INFINITY);
        for (k, &(mean, sigma)) in moments.iter().enumerate() {
            mean_max = mean_max.max(undecayed(k, mean.abs()));
            sigma_max = sigma_max.max(undecayed(k, sigma));
            sigma_min = sigma_min.min(undecayed(k, sigma));
        }
        Self {
            sigma_to_mean: sigma_max / mean_max,
            sigma_pinch: sigma_min / sigma_max,
        }
    }
}

/// The sample variance of `paths` at time `k` minus the exact variance, in
/// standard errors of the sample variance from the exact moments:
/// se = √((μ₄ − σ⁴)/n), μ₄ = kurtosis·σ⁴ (the central limit theorem for
/// the variance, valid however heavy the tails).
pub fn variance_z(paths: &[Vec<f64>], k: usize, exact: &StateMoments) -> f64 {
    let n = paths.len() as f64;
    let mean = paths.iter().map(|p| p[k]).sum::<f64>() / n;
    let var = paths.iter().map(|p| (p[k] - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let kurtosis = exact.kurtosis.unwrap_or(f64::NAN);
    let se = ((kurtosis - 1.0) / n).sqrt() * exact.variance;
    (var - exact.variance) / se
}
