//! References for validating an expansion: Monte Carlo over the germ, and a
//! Gauss quadrature of the exact parametric solution (non-intrusive).
//!
//! Both freeze the model at p = c + s·ξ for each germ value and propagate it
//! exactly (`simulate::propagate`), so the only approximation is the
//! sampling (Monte Carlo) or the quadrature in ξ.

use super::density::sample_germ;
use super::quadrature::gauss_rule;
use super::simulate::propagate;
use super::{Family, InputHistory, MomentSeries, PolyChaosError, RandomParameter, TimeGrid};
use crate::linsys::{ParametricStateSpace, Signal, Vector};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal};

/// Monte Carlo run settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloSettings {
    pub n_samples: usize,
    pub seed: u64,
    /// Two-sided confidence level of the reported intervals, e.g. 0.95.
    pub confidence_level: f64,
}

/// Sample mean and standard deviation of one state over time, with the
/// half-widths of their confidence intervals:
/// mean ± z·σ̂/√n, and σ ± z·σ̂·√((κ̂ − 1)/(4n)) (delta method on the sample
/// variance, κ̂ the sample kurtosis), z the normal quantile of the level.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloSeries {
    pub moments: MomentSeries,
    pub mean_half_width: Vec<f64>,
    pub std_dev_half_width: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloResult {
    pub settings: MonteCarloSettings,
    pub states: Vec<Signal>,
    /// One series per physical state.
    pub series: Vec<MonteCarloSeries>,
}

/// Mean and standard deviation per state of the exact parametric solution
/// integrated over ξ with an n-node Gauss rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuadratureReference {
    pub n_nodes: usize,
    pub states: Vec<Signal>,
    pub series: Vec<MomentSeries>,
}

/// Monte Carlo: sample ξ (one seeded stream per sample), simulate the frozen
/// model exactly from x0(ξ), accumulate mean, variance and kurtosis per time
/// with the one-pass update of Pébay (2008), in sample order (deterministic).
pub fn monte_carlo(
    model: &ParametricStateSpace,
    family: Family,
    parameter: &RandomParameter,
    x0_of_germ: impl Fn(f64) -> Vector,
    grid: &TimeGrid,
    inputs: &InputHistory,
    settings: &MonteCarloSettings,
) -> Result<MonteCarloResult, PolyChaosError> {
    if settings.n_samples < 2
        || !(settings.confidence_level > 0.0 && settings.confidence_level < 1.0)
    {
        return Err(PolyChaosError::InvalidArgument {
            what: "Monte Carlo settings",
            reason: format!(
                "{} samples at level {}: expected ≥ 2 samples and a level in (0, 1)",
                settings.n_samples, settings.confidence_level
            ),
        });
    }
    let n = model.states.len();
    let times = grid.times_s();
    let mut acc = vec![RunningMoments::default(); times.len() * n];
    for xi in sample_germ(family, settings.n_samples, settings.seed)? {
        let frozen = model.at(parameter.value(xi));
        propagate(&frozen, &x0_of_germ(xi), grid, inputs, |k, x| {
            for (i, a) in acc[k * n..(k + 1) * n].iter_mut().enumerate() {
                a.push(x[i]);
            }
        })?;
    }
    let z = Normal::standard().inverse_cdf(0.5 + 0.5 * settings.confidence_level);
    let series = (0..n)
        .map(|i| {
            let per_time: Vec<&RunningMoments> =
                (0..times.len()).map(|k| &acc[k * n + i]).collect();
            let sd: Vec<f64> = per_time.iter().map(|a| a.std_dev()).collect();
            let count = settings.n_samples as f64;
            MonteCarloSeries {
                moments: MomentSeries {
                    times_s: times.clone(),
                    mean: per_time.iter().map(|a| a.mean).collect(),
                    std_dev: sd.clone(),
                },
                mean_half_width: sd.iter().map(|s| z * s / count.sqrt()).collect(),
                std_dev_half_width: per_time
                    .iter()
                    .zip(&sd)
                    .map(|(a, s)| z * s * ((a.kurtosis() - 1.0).max(0.0) / (4.0 * count)).sqrt())
                    .collect(),
            }
        })
        .collect();
    Ok(MonteCarloResult {
        settings: *settings,
        states: model.states.clone(),
        series,
    })
}

/// Non-intrusive reference: the exact frozen solutions at the n Gauss nodes
/// of the germ, combined with the Gauss weights. Converges spectrally in n
/// for solutions smooth in ξ; with a Gaussian germ note that the largest node
/// grows like √(4n) and may reach parameter values where the frozen model is
/// unstable (for Eq 6-40 beyond Ĩ = 9.6), whose exponential growth then
/// dominates long-horizon moments.
pub fn quadrature_reference(
    model: &ParametricStateSpace,
    family: Family,
    parameter: &RandomParameter,
    x0_of_germ: impl Fn(f64) -> Vector,
    grid: &TimeGrid,
    inputs: &InputHistory,
    n_nodes: usize,
) -> Result<QuadratureReference, PolyChaosError> {
    let rule = gauss_rule(family, n_nodes)?;
    let n = model.states.len();
    let times = grid.times_s();
    // Per node, the trajectory: [node][time][state].
    let mut solutions: Vec<Vec<f64>> = Vec::with_capacity(n_nodes);
    for &xi in &rule.nodes {
        let frozen = model.at(parameter.value(xi));
        let mut traj = Vec::with_capacity(times.len() * n);
        propagate(&frozen, &x0_of_germ(xi), grid, inputs, |_, x| {
            traj.extend(x.iter())
        })?;
        solutions.push(traj);
    }
    let series = (0..n)
        .map(|i| {
            let mut mean = vec![0.0; times.len()];
            let mut std_dev = vec![0.0; times.len()];
            for k in 0..times.len() {
                let m: f64 = rule
                    .weights
                    .iter()
                    .zip(&solutions)
                    .map(|(w, s)| w * s[k * n + i])
                    .sum();
                let v: f64 = rule
                    .weights
                    .iter()
                    .zip(&solutions)
                    .map(|(w, s)| w * (s[k * n + i] - m).powi(2))
                    .sum();
                mean[k] = m;
                std_dev[k] = v.sqrt();
            }
            MomentSeries {
                times_s: times.clone(),
                mean,
                std_dev,
            }
        })
        .collect();
    Ok(QuadratureReference {
        n_nodes,
        states: model.states.clone(),
        series,
    })
}

/// One-pass central moments up to order 4 (Pébay 2008, Eq 1.5; the
/// classical Welford update extended to M3, M4).
#[derive(Debug, Clone, Copy, Default)]
struct RunningMoments {
    count: f64,
    mean: f64,
    m2: f64,
    m3: f64,
    m4: f64,
}

impl RunningMoments {
    fn push(&mut self, x: f64) {
        let n1 = self.count;
        self.count += 1.0;
        let n = self.count;
        let delta = x - self.mean;
        let delta_n = delta / n;
        let delta_n2 = delta_n * delta_n;
        let term1 = delta * delta_n * n1;
        self.mean += delta_n;
        self.m4 += term1 * delta_n2 * (n * n - 3.0 * n + 3.0) + 6.0 * delta_n2 * self.m2
            - 4.0 * delta_n * self.m3;
        self.m3 += term1 * delta_n * (n - 2.0) - 3.0 * delta_n * self.m2;
        self.m2 += term1;
    }

    /// Unbiased sample standard deviation.
    fn std_dev(&self) -> f64 {
        (self.m2 / (self.count - 1.0)).sqrt()
    }

    /// Sample kurtosis n·M4/M2² (3 for a Gaussian); 3 for zero spread.
    fn kurtosis(&self) -> f64 {
        if self.m2 > 0.0 {
            self.count * self.m4 / (self.m2 * self.m2)
        } else {
            3.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_moments_match_two_pass_formulas() {
        let data = [1.0, 4.0, -2.0, 0.5, 7.0, 3.3, -1.1];
        let mut r = RunningMoments::default();
        data.iter().for_each(|&x| r.push(x));
        let n = data.len() as f64;
        let m = data.iter().sum::<f64>() / n;
        let c = |p: i32| data.iter().map(|x| (x - m).powi(p)).sum::<f64>();
        assert!((r.mean - m).abs() < 1e-14);
        assert!((r.m2 - c(2)).abs() < 1e-12);
        assert!((r.m3 - c(3)).abs() < 1e-11);
        assert!((r.m4 - c(4)).abs() < 1e-10);
        assert!((r.kurtosis() - n * c(4) / (c(2) * c(2))).abs() < 1e-12);
    }
}
