//! Case (1967) Appendix D: the exponential running mean and running variance
//! about that mean, two first-order low-pass circuits of time constant T:
//!   x̄(t) = (1/T)∫_{−∞}^{t} x(t′)e^{−(t−t′)/T}dt′,   v(t) = LPF_T[(x − x̄)²].
//!
//! The expectation of v in steady state is the variance of x after the
//! high-pass Ts/(1 + Ts), not the stationary variance of x; a slow mode (Case's
//! Aircraft 1 spiral, 360 s) makes the two differ. The same estimator, applied to
//! a gust velocity, is the moving-average intensity estimate of the
//! dissertation's future-work scheme.

use super::TurbulenceError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunningMeanVariance {
    /// 1 − e^{−Δt/T}: the exact update weight of a first-order low-pass
    /// whose input is held constant over each sample interval Δt.
    weight: f64,
    mean: f64,
    variance: f64,
}

impl RunningMeanVariance {
    /// Circuits of time constant `time_constant`, updated every
    /// `sample_interval` (same unit), starting from zero as Case's did; the
    /// start is then weighted by e^{−t/T}.
    pub fn new(time_constant: f64, sample_interval: f64) -> Result<Self, TurbulenceError> {
        if !(time_constant > 0.0 && sample_interval > 0.0 && sample_interval.is_finite()) {
            return Err(TurbulenceError::InvalidParameter {
                name: "running mean/variance",
                reason: format!(
                    "expected a positive time constant and sample interval, got T = {time_constant}, Δt = {sample_interval}"
                ),
            });
        }
        Ok(Self {
            weight: -(-sample_interval / time_constant).exp_m1(),
            mean: 0.0,
            variance: 0.0,
        })
    }

    /// Starts the circuits at given values (e.g. the known stationary mean
    /// and variance, to remove the start-up transient).
    pub fn with_initial(mut self, mean: f64, variance: f64) -> Self {
        self.mean = mean;
        self.variance = variance;
        self
    }

    /// One sample: x̄ ← x̄ + w(x − x̄), then v ← v + w((x − x̄)² − v).
    pub fn update(&mut self, x: f64) {
        Self::update_parts(self.weight, &mut self.mean, &mut self.variance, x);
    }

    /// [`RunningMeanVariance::update`] on circuits held elsewhere (e.g. in
    /// arrays across many runs, for vectorised simulation): the weight
    /// [`RunningMeanVariance::weight`], the mean and the variance.
    #[inline(always)]
    pub fn update_parts(weight: f64, mean: &mut f64, variance: &mut f64, x: f64) {
        *mean += weight * (x - *mean);
        let d = x - *mean;
        *variance += weight * (d * d - *variance);
    }

    /// The update weight 1 − e^{−Δt/T}.
    pub fn weight(&self) -> f64 {
        self.weight
    }

    pub fn mean(&self) -> f64 {
        self.mean
    }

    pub fn variance(&self) -> f64 {
        self.variance
    }

    pub fn rms(&self) -> f64 {
        self.variance.max(0.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_response_of_the_mean_circuit() {
        // x̄(t) = 1 − e^{−t/T} for a unit step, at the sample times.
        let (t_const, dt) = (100.0, 0.5);
        let mut m = RunningMeanVariance::new(t_const, dt).unwrap();
        for _ in 0..400 {
            m.update(1.0);
        }
        assert!((m.mean() - (1.0 - (-200.0f64 / t_const).exp())).abs() < 1e-12);
        // Variance about the lagging mean: LPF of e^{−2t/T}, which is
        // e^{−t/T}(1 − e^{−t/T}) = 0.1170 at t = 2T.
        let e = (-2.0f64).exp();
        assert!(
            (m.variance() - e * (1.0 - e)).abs() < 2e-3,
            "{}",
            m.variance()
        );
    }

    #[test]
    fn variance_of_a_sine_about_its_running_mean() {
        // For x = sin ωt with ωT ≫ 1, x̄ → 0 and v → 1/2 (less a ripple of
        // order 1/(ωT)).
        let (t_const, dt, w) = (50.0, 0.01, 3.0);
        let mut m = RunningMeanVariance::new(t_const, dt)
            .unwrap()
            .with_initial(0.0, 0.5);
        for k in 0..100_000 {
            m.update((w * k as f64 * dt).sin());
        }
        assert!(m.mean().abs() < 2.0 / (w * t_const));
        assert!((m.variance() - 0.5).abs() < 2.0 / (w * t_const));
        assert!(RunningMeanVariance::new(0.0, 1.0).is_err());
    }
}
