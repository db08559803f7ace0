//! Case (1967) Appendix C correlation circuit for the vertical and side gusts.
//!
//! From two independent unit noises n1, n2 the circuit forms
//! n4 = (n1 + a n2)/√(1 + a²) (to the α_g filter) and
//! n5 = (n1 − a n2)/√(1 + a²) (to the β_g filter), which have unit intensity
//! and correlation ρ = (1 − a²)/(1 + a²). Because both go through identical
//! linear filters, the same mix applied to the two filter outputs (or to their
//! states, or to the exact discrete noise increments) gives the same joint
//! process, with coherence ρ² at every frequency.

use super::TurbulenceError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Correlator {
    /// Gain a of the circuit, 0 ≤ a ≤ 1.
    pub gain_a: f64,
}

impl Correlator {
    /// a = √((1 − ρ)/(1 + ρ)) for 0 ≤ ρ ≤ 1 (the range Case ran; his remark
    /// on negative ρ, reversing n2, would only swap n4 and n5).
    pub fn from_correlation(rho: f64) -> Result<Self, TurbulenceError> {
        if !(0.0..=1.0).contains(&rho) {
            return Err(TurbulenceError::InvalidParameter {
                name: "correlation rho",
                reason: format!("expected 0 ≤ ρ ≤ 1, got {rho}"),
            });
        }
        Ok(Self {
            gain_a: ((1.0 - rho) / (1.0 + rho)).sqrt(),
        })
    }

    /// ρ = (1 − a²)/(1 + a²).
    pub fn correlation(&self) -> f64 {
        let a2 = self.gain_a * self.gain_a;
        (1.0 - a2) / (1.0 + a2)
    }

    /// (n4, n5) from (n1, n2).
    #[inline]
    pub fn mix(&self, n1: f64, n2: f64) -> (f64, f64) {
        let norm = 1.0 / (1.0 + self.gain_a * self.gain_a).sqrt();
        (
            (n1 + self.gain_a * n2) * norm,
            (n1 - self.gain_a * n2) * norm,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use rand_distr::StandardNormal;

    #[test]
    fn gains_of_the_case_correlations() {
        // Analysis note §3.6: ρ = 0, 0.25, 0.5, 0.75, 1 ↔ a = 1, 0.7746, 0.5774, 0.3780, 0.
        for (rho, a) in [
            (0.0, 1.0),
            (0.25, 0.7746),
            (0.5, 0.5774),
            (0.75, 0.3780),
            (1.0, 0.0),
        ] {
            let c = Correlator::from_correlation(rho).unwrap();
            assert!((c.gain_a - a).abs() < 5e-5, "ρ = {rho}");
            assert!((c.correlation() - rho).abs() < 1e-14);
        }
        assert!(Correlator::from_correlation(-0.1).is_err());
    }

    #[test]
    fn sampled_correlation_within_its_confidence_interval() {
        // Sample ρ̂ of n4, n5: for Gaussian pairs, Fisher's z = atanh(ρ̂) has
        // standard error 1/√(N − 3). Unit variances within 4 s.e. too.
        let n = 40_000;
        let mut rng = ChaCha8Rng::seed_from_u64(2024);
        for rho in [0.0, 0.25, 0.5, 0.75] {
            let c = Correlator::from_correlation(rho).unwrap();
            let (mut s44, mut s55, mut s45) = (0.0, 0.0, 0.0);
            for _ in 0..n {
                let (n4, n5) = c.mix(rng.sample(StandardNormal), rng.sample(StandardNormal));
                s44 += n4 * n4;
                s55 += n5 * n5;
                s45 += n4 * n5;
            }
            let nf = n as f64;
            let r = s45 / (s44 * s55).sqrt();
            let z_se = 1.0 / (nf - 3.0).sqrt();
            assert!(
                (r.atanh() - rho.atanh()).abs() < 3.0 * z_se,
                "ρ = {rho}: {r}"
            );
            let var_se = (2.0 / nf).sqrt();
            assert!((s44 / nf - 1.0).abs() < 4.0 * var_se && (s55 / nf - 1.0).abs() < 4.0 * var_se);
        }
    }
}
