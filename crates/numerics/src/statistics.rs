//! Sample statistics with Student-t intervals: what every Monte Carlo check
//! of the project reports (replicate means, their 95 % intervals, differences).

use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, StudentsT};

/// Sample mean with a two-sided 95 % Student-t interval, plus the spread of
/// the single values (sd, min, max).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanInterval {
    pub n: usize,
    pub mean: f64,
    /// t_{0.975, n−1}·sd/√n; NaN for n < 2.
    pub half_width_95: f64,
    /// Single-value standard deviation (n − 1 denominator).
    pub sd: f64,
    pub min: f64,
    pub max: f64,
}

/// t_{0.975, dof}.
fn t_quantile_975(dof: f64) -> f64 {
    StudentsT::new(0.0, 1.0, dof).map_or(f64::NAN, |t| t.inverse_cdf(0.975))
}

impl MeanInterval {
    pub fn of(values: &[f64]) -> Self {
        let n = values.len();
        let nf = n as f64;
        let mean = values.iter().sum::<f64>() / nf;
        let sd = if n > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (nf - 1.0)).sqrt()
        } else {
            f64::NAN
        };
        let half_width_95 = if n > 1 {
            t_quantile_975(nf - 1.0) * sd / nf.sqrt()
        } else {
            f64::NAN
        };
        Self {
            n,
            mean,
            half_width_95,
            sd,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// Interval of a − b for independent samples (Welch–Satterthwaite
    /// degrees of freedom).
    pub fn difference(a: &Self, b: &Self) -> Difference {
        let (va, vb) = (a.sd.powi(2) / a.n as f64, b.sd.powi(2) / b.n as f64);
        let dof = (va + vb).powi(2) / (va * va / (a.n as f64 - 1.0) + vb * vb / (b.n as f64 - 1.0));
        Difference {
            estimate: a.mean - b.mean,
            half_width_95: t_quantile_975(dof) * (va + vb).sqrt(),
        }
    }

    pub fn lower(&self) -> f64 {
        self.mean - self.half_width_95
    }

    pub fn upper(&self) -> f64 {
        self.mean + self.half_width_95
    }
}

/// A difference with its 95 % interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Difference {
    pub estimate: f64,
    pub half_width_95: f64,
}

impl Difference {
    /// Interval of the mean of paired differences a_i − b_i (common random
    /// numbers: same gust sample i).
    pub fn paired(a: &[f64], b: &[f64]) -> Self {
        let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
        let m = MeanInterval::of(&d);
        Self {
            estimate: m.mean,
            half_width_95: m.half_width_95,
        }
    }

    /// > 0 beyond its interval.
    pub fn significantly_positive(&self) -> bool {
        self.estimate - self.half_width_95 > 0.0
    }

    /// < 0 beyond its interval.
    pub fn significantly_negative(&self) -> bool {
        self.estimate + self.half_width_95 < 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_interval_closed_form() {
        // 1..=5: mean 3, sd √2.5, t_{0.975,4} = 2.776445.
        let m = MeanInterval::of(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(m.mean, 3.0);
        assert!((m.sd - 2.5f64.sqrt()).abs() < 1e-15);
        assert!((m.half_width_95 - 2.776_445 * 2.5f64.sqrt() / 5f64.sqrt()).abs() < 1e-5);
        assert_eq!((m.min, m.max), (1.0, 5.0));
        let d = Difference::paired(&[2.0, 3.0, 4.5], &[1.0, 2.0, 3.0]);
        assert!((d.estimate - 7.0 / 6.0).abs() < 1e-15 && d.significantly_positive());
        // Welch with equal sizes and variances: dof = 2(n − 1).
        let w = MeanInterval::difference(&m, &m);
        assert_eq!(w.estimate, 0.0);
        assert!((w.half_width_95 - 2.306_004 * (2.0 * 2.5 / 5.0f64).sqrt()).abs() < 1e-5);
    }
}
