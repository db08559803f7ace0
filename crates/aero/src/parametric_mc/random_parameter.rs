//! Monte Carlo of a model parametric in turbulence intensity,
//! ẋ = A(Ĩ)x, with one intensity deviation Ĩ drawn per trajectory — the
//! time-domain check of a polynomial-chaos result (Roberts 2012, §6.5: Ĩ
//! Gaussian with σ_I = 1 % or 2 %, initial condition Eq 6-41).
//!
//! Each trajectory is linear time-invariant, so it is propagated exactly:
//! x_{k+1} = e^{A(Ĩ)Δt} x_k.

use super::ParametricMcError;
use mavpc_numerics::linsys::{eigen, expm, Matrix, ParametricStateSpace, Signal, Vector};
use mavpc_numerics::probability::sample_rng;
use mavpc_numerics::statistics::MeanInterval;
use rand::Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// Ĩ_j = σ·ξ_j, ξ_j ~ N(0, 1), sample j drawn from its own ChaCha8 stream j
/// of `seed` (so a sample does not depend on how many are drawn).
pub fn gaussian_parameter_samples(sigma: f64, n_samples: usize, seed: u64) -> Vec<f64> {
    (0..n_samples)
        .map(|j| sigma * sample_rng(seed, j as u64).sample::<f64, _>(StandardNormal))
        .collect()
}

/// Moments of every state over the samples, on the time grid t_k = kΔt.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloMoments {
    pub states: Vec<Signal>,
    pub time: Vec<f64>,
    pub n_samples: usize,
    /// [time][state]
    pub mean: Vec<Vec<f64>>,
    /// 95 % t-interval half-width of the mean.
    pub mean_half_width_95: Vec<Vec<f64>>,
    pub sd: Vec<Vec<f64>>,
    /// 95 % chi-square interval of the sd (exact for Gaussian states,
    /// approximate otherwise).
    pub sd_lower_95: Vec<Vec<f64>>,
    pub sd_upper_95: Vec<Vec<f64>>,
    pub skewness: Vec<Vec<f64>>,
    /// Fraction of trajectories outside mean ± 3 sd at each time (the
    /// dissertation's Fig 5-2 count).
    pub fraction_outside_3sd: Vec<Vec<f64>>,
    /// Samples whose A(Ĩ) has an eigenvalue with positive real part.
    pub unstable_samples: usize,
}

/// Propagates x0 exactly for each parameter sample (the deviation Ĩ, i.e.
/// the model's polynomial variable) over `n_steps` steps of `step`, and
/// returns the moments with their intervals.
pub fn monte_carlo_parametric(
    model: &ParametricStateSpace,
    initial_state: &Vector,
    parameter_samples: &[f64],
    step: f64,
    n_steps: usize,
) -> Result<MonteCarloMoments, ParametricMcError> {
    let n = model.states.len();
    if initial_state.len() != n {
        return Err(ParametricMcError::Dimension(format!(
            "initial state has {} entries, the model {n} states",
            initial_state.len()
        )));
    }
    if parameter_samples.len() < 2 || !step.is_finite() || step <= 0.0 {
        return Err(ParametricMcError::Invalid(format!(
            "expected ≥ 2 samples and a positive step, got {} samples and step {step}",
            parameter_samples.len()
        )));
    }
    let (transitions, unstable_samples) = transitions(model, parameter_samples, step)?;
    // Time-major: every trajectory advanced one step at a time, so memory
    // grows with the number of samples, not with samples × steps.
    let mut states: Vec<Vector> = vec![initial_state.clone(); parameter_samples.len()];

    let m = parameter_samples.len() as f64;
    let chi = ChiSquared::new(m - 1.0).map_err(|e| ParametricMcError::Numerical(e.to_string()))?;
    let (chi_low, chi_high) = (chi.inverse_cdf(0.025), chi.inverse_cdf(0.975));
    let mut out = MonteCarloMoments {
        states: model.states.clone(),
        time: (0..=n_steps).map(|k| k as f64 * step).collect(),
        n_samples: parameter_samples.len(),
        mean: Vec::new(),
        mean_half_width_95: Vec::new(),
        sd: Vec::new(),
        sd_lower_95: Vec::new(),
        sd_upper_95: Vec::new(),
        skewness: Vec::new(),
        fraction_outside_3sd: Vec::new(),
        unstable_samples,
    };
    for k in 0..=n_steps {
        if k > 0 {
            for (x, phi) in states.iter_mut().zip(&transitions) {
                *x = phi * &*x;
            }
        }
        let per_state: Vec<StateMoments> = (0..n)
            .map(|i| StateMoments::of(&states.iter().map(|x| x[i]).collect::<Vec<f64>>()))
            .collect();
        out.push_time(&per_state, chi_low, chi_high);
    }
    Ok(out)
}

/// The one-step transition e^{A(Ĩ)Δt} of every sample, and how many samples
/// have an unstable A(Ĩ).
fn transitions(
    model: &ParametricStateSpace,
    parameter_samples: &[f64],
    step: f64,
) -> Result<(Vec<Matrix>, usize), ParametricMcError> {
    let mut unstable_samples = 0;
    let transitions = parameter_samples
        .iter()
        .map(|&p| {
            let a = model.a_at(p);
            let modes = eigen(&a).map_err(ParametricMcError::Numerical)?;
            unstable_samples += usize::from(modes.iter().any(|m| m.eigenvalue.re > 0.0));
            Ok(expm(&(a * step)))
        })
        .collect::<Result<_, ParametricMcError>>()?;
    Ok((transitions, unstable_samples))
}

/// The moments of one state over the samples at one time.
struct StateMoments {
    /// Mean with its 95 % interval, and the sd.
    interval: MeanInterval,
    skewness: f64,
    /// Fraction of samples outside mean ± 3 sd.
    outside_3sd: f64,
}

impl StateMoments {
    fn of(values: &[f64]) -> Self {
        let m = values.len() as f64;
        let interval = MeanInterval::of(values);
        let third = values
            .iter()
            .map(|v| (v - interval.mean).powi(3))
            .sum::<f64>()
            / m;
        let skewness = if interval.sd > 0.0 {
            third / interval.sd.powi(3)
        } else {
            0.0
        };
        let outside_3sd = values
            .iter()
            .filter(|v| (*v - interval.mean).abs() > 3.0 * interval.sd)
            .count() as f64
            / m;
        Self {
            interval,
            skewness,
            outside_3sd,
        }
    }
}

impl MonteCarloMoments {
    /// Appends one time's moments; the sd interval uses the chi-square
    /// quantiles `chi_low` (2.5 %) and `chi_high` (97.5 %) of n − 1 degrees of freedom.
    fn push_time(&mut self, per_state: &[StateMoments], chi_low: f64, chi_high: f64) {
        let m = self.n_samples as f64;
        let column =
            |f: &dyn Fn(&StateMoments) -> f64| -> Vec<f64> { per_state.iter().map(f).collect() };
        self.mean.push(column(&|s| s.interval.mean));
        self.mean_half_width_95
            .push(column(&|s| s.interval.half_width_95));
        self.sd.push(column(&|s| s.interval.sd));
        self.sd_lower_95
            .push(column(&|s| s.interval.sd * ((m - 1.0) / chi_high).sqrt()));
        self.sd_upper_95
            .push(column(&|s| s.interval.sd * ((m - 1.0) / chi_low).sqrt()));
        self.skewness.push(column(&|s| s.skewness));
        self.fraction_outside_3sd.push(column(&|s| s.outside_3sd));
    }
}

/// How well reference moments (e.g. polynomial chaos) agree with the Monte
/// Carlo: the fraction of (time, state) points where the reference mean lies
/// in the MC mean interval, and likewise for the sd.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceAgreement {
    pub mean_inside_fraction: f64,
    pub sd_inside_fraction: f64,
    /// Largest |reference − MC mean| in units of the MC half-width.
    pub worst_mean_deviation: f64,
}

/// Compares reference mean and sd series ([time][state], same grid).
pub fn compare_with_reference(
    mc: &MonteCarloMoments,
    reference_mean: &[Vec<f64>],
    reference_sd: &[Vec<f64>],
) -> Result<ReferenceAgreement, ParametricMcError> {
    if reference_mean.len() != mc.mean.len() || reference_sd.len() != mc.sd.len() {
        return Err(ParametricMcError::Dimension(format!(
            "reference series have {} and {} times, the Monte Carlo {}",
            reference_mean.len(),
            reference_sd.len(),
            mc.mean.len()
        )));
    }
    let (mut mean_in, mut sd_in, mut total, mut worst) = (0usize, 0usize, 0usize, 0.0f64);
    // From the first step on: the initial state is exactly known, so at t = 0
    // both spreads are rounding noise and their ratio means nothing.
    for k in 1..mc.mean.len() {
        for i in 0..mc.states.len() {
            let hw = mc.mean_half_width_95[k][i];
            let dev = (reference_mean[k][i] - mc.mean[k][i]).abs();
            mean_in += usize::from(dev <= hw);
            sd_in += usize::from(
                (mc.sd_lower_95[k][i]..=mc.sd_upper_95[k][i]).contains(&reference_sd[k][i]),
            );
            total += 1;
            if hw > 0.0 {
                worst = worst.max(dev / hw);
            }
        }
    }
    Ok(ReferenceAgreement {
        mean_inside_fraction: mean_in as f64 / total as f64,
        sd_inside_fraction: sd_in as f64 / total as f64,
        worst_mean_deviation: worst,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_numerics::linsys::Matrix;

    /// ẋ = (a0 + p·a1)x, a scalar model with closed-form lognormal moments.
    fn scalar_model(a0: f64, a1: f64) -> ParametricStateSpace {
        ParametricStateSpace {
            states: vec![Signal::new("x", "1")],
            inputs: vec![],
            parameter: Signal::new("turbulence_intensity_deviation", "%"),
            parameter_reference: 3.5,
            a: vec![
                Matrix::from_element(1, 1, a0),
                Matrix::from_element(1, 1, a1),
            ],
            b: vec![Matrix::zeros(1, 0)],
        }
    }

    #[test]
    fn moments_of_a_lognormal_response_within_their_intervals() {
        // x(t) = exp((a0 + a1 p)t), p ~ N(0, σ²):
        // E x = e^{a0 t + (a1 σ t)²/2}, Var x = e^{2a0 t}(e^{2(a1σt)²} − e^{(a1σt)²}).
        let (a0, a1, sigma) = (-0.5, 0.2, 1.0);
        let samples = gaussian_parameter_samples(sigma, 4000, 42);
        let mc = monte_carlo_parametric(
            &scalar_model(a0, a1),
            &Vector::from_element(1, 1.0),
            &samples,
            0.5,
            8,
        )
        .unwrap();
        let mut reference_mean = Vec::new();
        let mut reference_sd = Vec::new();
        for &t in &mc.time {
            let s2 = (a1 * sigma * t).powi(2);
            reference_mean.push(vec![(a0 * t + 0.5 * s2).exp()]);
            reference_sd.push(vec![
                ((2.0 * a0 * t).exp() * ((2.0 * s2).exp() - s2.exp())).sqrt()
            ]);
        }
        let agreement = compare_with_reference(&mc, &reference_mean, &reference_sd).unwrap();
        // 9 times: a 95 % interval may miss once by chance, not more.
        assert!(agreement.mean_inside_fraction >= 8.0 / 9.0, "{agreement:?}");
        assert!(agreement.worst_mean_deviation < 1.6, "{agreement:?}");
        // Skewed response (lognormal): positive skewness once t > 0.
        assert!(mc.skewness[8][0] > 0.3);
        // The sd interval is a Gaussian-theory one; the last point has skewness
        // ≈ 1, so check the sd only to 5 %.
        assert!((mc.sd[8][0] / reference_sd[8][0] - 1.0).abs() < 0.05);
    }

    #[test]
    fn zero_spread_reproduces_the_nominal_solution_and_counts_unstable_samples() {
        let model = scalar_model(-0.5, 0.2);
        let mc = monte_carlo_parametric(
            &model,
            &Vector::from_element(1, 2.0),
            &[0.0, 0.0, 0.0],
            0.25,
            4,
        )
        .unwrap();
        for (k, t) in mc.time.iter().enumerate() {
            assert!((mc.mean[k][0] - 2.0 * (-0.5 * t).exp()).abs() < 1e-14);
            assert!(mc.sd[k][0] < 1e-14);
        }
        // A(p) = −0.5 + 0.2p is unstable for p > 2.5: samples 3.0 and 4.0.
        let mc = monte_carlo_parametric(
            &model,
            &Vector::from_element(1, 1.0),
            &[0.0, 2.0, 3.0, 4.0, -1.0],
            0.1,
            1,
        )
        .unwrap();
        assert_eq!(mc.unstable_samples, 2);
        assert_eq!(
            gaussian_parameter_samples(1.0, 5, 3)[..3],
            gaussian_parameter_samples(1.0, 3, 3)[..]
        );
    }
}
