//! The Wiener–Askey polynomial families of Table 5-1 and the germ
//! distributions they are orthogonal for.
//!
//! Every family is described by the three-term recurrence of its monic
//! polynomials, π_{k+1}(x) = (x − a_k) π_k(x) − b_k π_{k−1}(x), π_0 = 1,
//! π_{−1} = 0, with respect to the *probability* measure of the germ (b_0 = 1).
//! Then ⟨π_k²⟩ = b_0 b_1 ⋯ b_k, the mean of the germ is a_0 and its variance b_1.
//! Recurrence coefficients and norms are the classical closed forms
//! (Abramowitz & Stegun 22.2 and 22.7, rescaled to probability measures).

use super::PolyChaosError;
use rand::Rng;
use rand_distr::{Beta, Distribution, Gamma, StandardNormal, Uniform};
use serde::{Deserialize, Serialize};
use statrs::function::factorial::factorial;
use statrs::function::gamma::ln_gamma;

/// A Wiener–Askey family (Table 5-1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "name", rename_all = "snake_case", deny_unknown_fields)]
pub enum Family {
    /// Probabilists' Hermite He_k (He_2 = ξ² − 1); germ ξ ~ N(0, 1).
    Hermite,
    /// Legendre; germ ξ ~ Uniform(−1, 1).
    Legendre,
    /// Generalized Laguerre L^(α), α > −1; germ ξ ~ Gamma(shape α + 1, scale 1)
    /// on (0, ∞).
    Laguerre { alpha: f64 },
    /// Jacobi P^(α,β), α, β > −1; germ density ∝ (1 − ξ)^α (1 + ξ)^β on
    /// (−1, 1), i.e. (1 + ξ)/2 ~ Beta(β + 1, α + 1).
    Jacobi { alpha: f64, beta: f64 },
}

/// Scaling of the basis polynomials. Both span the same space; expanded
/// models in the two are similar (same eigenvalues) and give the same
/// statistics once the norms are used (see `statistics`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Normalization {
    /// Leading coefficient 1 (for Hermite: He_k, ⟨He_k²⟩ = k!, the
    /// dissertation's basis).
    Monic,
    /// ⟨φ_k²⟩ = 1.
    Orthonormal,
}

/// The distribution of the germ ξ that a family is orthogonal for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "name", rename_all = "snake_case", deny_unknown_fields)]
pub enum GermDistribution {
    Normal {
        mean: f64,
        std_dev: f64,
    },
    Uniform {
        low: f64,
        high: f64,
    },
    Gamma {
        shape: f64,
        scale: f64,
    },
    /// (ξ − low)/(high − low) ~ Beta(a, b), density ∝ y^{a−1}(1 − y)^{b−1}.
    Beta {
        a: f64,
        b: f64,
        low: f64,
        high: f64,
    },
}

impl GermDistribution {
    /// Probability density at x.
    pub fn pdf(&self, x: f64) -> f64 {
        match *self {
            Self::Normal { mean, std_dev } => {
                let z = (x - mean) / std_dev;
                (-0.5 * z * z).exp() / (std_dev * (2.0 * std::f64::consts::PI).sqrt())
            }
            Self::Uniform { low, high } => {
                if (low..=high).contains(&x) {
                    1.0 / (high - low)
                } else {
                    0.0
                }
            }
            Self::Gamma { shape, scale } => {
                if x <= 0.0 {
                    return 0.0;
                }
                let y = x / scale;
                ((shape - 1.0) * y.ln() - y - ln_gamma(shape)).exp() / scale
            }
            Self::Beta { a, b, low, high } => {
                if x <= low || x >= high {
                    return 0.0;
                }
                let width = high - low;
                let y = (x - low) / width;
                let ln_beta = ln_gamma(a) + ln_gamma(b) - ln_gamma(a + b);
                ((a - 1.0) * y.ln() + (b - 1.0) * (1.0 - y).ln() - ln_beta).exp() / width
            }
        }
    }

    /// One draw from the distribution; fails for invalid parameters
    /// (non-positive shapes or spreads, empty intervals).
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<f64, PolyChaosError> {
        let invalid = |reason: String| PolyChaosError::InvalidArgument {
            what: "germ distribution",
            reason,
        };
        Ok(match *self {
            Self::Normal { mean, std_dev } => {
                if !(std_dev.is_finite() && std_dev > 0.0 && mean.is_finite()) {
                    return Err(invalid(format!("N({mean}, {std_dev}²): expected σ > 0")));
                }
                let z: f64 = StandardNormal.sample(rng);
                mean + std_dev * z
            }
            Self::Uniform { low, high } => Uniform::new(low, high)
                .map_err(|e| invalid(format!("U({low}, {high}): {e}")))?
                .sample(rng),
            Self::Gamma { shape, scale } => Gamma::new(shape, scale)
                .map_err(|e| invalid(format!("Gamma({shape}, {scale}): {e}")))?
                .sample(rng),
            Self::Beta { a, b, low, high } => {
                if low.partial_cmp(&high) != Some(std::cmp::Ordering::Less) {
                    return Err(invalid(format!("Beta on ({low}, {high}): empty interval")));
                }
                let y = Beta::new(a, b)
                    .map_err(|e| invalid(format!("Beta({a}, {b}): {e}")))?
                    .sample(rng);
                low + (high - low) * y
            }
        })
    }
}

impl Family {
    /// Short name used in messages and state labels.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Hermite => "hermite",
            Self::Legendre => "legendre",
            Self::Laguerre { .. } => "laguerre",
            Self::Jacobi { .. } => "jacobi",
        }
    }

    /// Checks α > −1 (and β > −1), finite.
    pub fn validate(&self) -> Result<(), PolyChaosError> {
        let check = |name: &str, v: f64| {
            if v.is_finite() && v > -1.0 {
                Ok(())
            } else {
                Err(PolyChaosError::InvalidFamily {
                    family: self.name(),
                    reason: format!("{name} = {v}, expected a finite number > −1"),
                })
            }
        };
        match *self {
            Self::Hermite | Self::Legendre => Ok(()),
            Self::Laguerre { alpha } => check("alpha", alpha),
            Self::Jacobi { alpha, beta } => check("alpha", alpha).and(check("beta", beta)),
        }
    }

    /// The germ distribution the family is orthogonal for (Table 5-1).
    pub fn distribution(&self) -> GermDistribution {
        match *self {
            Self::Hermite => GermDistribution::Normal {
                mean: 0.0,
                std_dev: 1.0,
            },
            Self::Legendre => GermDistribution::Uniform {
                low: -1.0,
                high: 1.0,
            },
            Self::Laguerre { alpha } => GermDistribution::Gamma {
                shape: alpha + 1.0,
                scale: 1.0,
            },
            Self::Jacobi { alpha, beta } => GermDistribution::Beta {
                a: beta + 1.0,
                b: alpha + 1.0,
                low: -1.0,
                high: 1.0,
            },
        }
    }

    /// Monic recurrence coefficients (a_k, b_k) of the probability measure;
    /// b_0 = 1 is the total mass.
    pub fn recurrence(&self, k: usize) -> (f64, f64) {
        let kf = k as f64;
        match *self {
            Self::Hermite => (0.0, if k == 0 { 1.0 } else { kf }),
            Self::Legendre => (
                0.0,
                if k == 0 {
                    1.0
                } else {
                    kf * kf / (4.0 * kf * kf - 1.0)
                },
            ),
            Self::Laguerre { alpha } => (
                2.0 * kf + alpha + 1.0,
                if k == 0 { 1.0 } else { kf * (kf + alpha) },
            ),
            Self::Jacobi { alpha, beta } => jacobi_recurrence(alpha, beta, k),
        }
    }

    /// Exact ⟨π_k²⟩ of the monic polynomial under the germ's probability
    /// measure, from the classical closed forms:
    /// Hermite k!; Legendre 2^{2k}(k!)⁴ / ((2k)!²(2k+1));
    /// Laguerre k!·Γ(k+α+1)/Γ(α+1);
    /// Jacobi 2^{2k} k! Γ(k+α+1)Γ(k+β+1)Γ(k+α+β+1)Γ(α+β+2) /
    /// ((2k+α+β+1) Γ(2k+α+β+1)² Γ(α+1)Γ(β+1)).
    pub fn monic_norm_squared(&self, k: usize) -> f64 {
        if k == 0 {
            return 1.0;
        }
        let kf = k as f64;
        let ln_fact = ln_gamma(kf + 1.0);
        match *self {
            Self::Hermite => factorial(k as u64),
            Self::Legendre => (2.0 * kf * std::f64::consts::LN_2 + 4.0 * ln_fact
                - 2.0 * ln_gamma(2.0 * kf + 1.0)
                - (2.0 * kf + 1.0).ln())
            .exp(),
            Self::Laguerre { alpha } => {
                (ln_fact + ln_gamma(kf + alpha + 1.0) - ln_gamma(alpha + 1.0)).exp()
            }
            Self::Jacobi { alpha, beta } => {
                let s = alpha + beta;
                (2.0 * kf * std::f64::consts::LN_2
                    + ln_fact
                    + ln_gamma(kf + alpha + 1.0)
                    + ln_gamma(kf + beta + 1.0)
                    + ln_gamma(kf + s + 1.0)
                    + ln_gamma(s + 2.0)
                    - (2.0 * kf + s + 1.0).ln()
                    - 2.0 * ln_gamma(2.0 * kf + s + 1.0)
                    - ln_gamma(alpha + 1.0)
                    - ln_gamma(beta + 1.0))
                .exp()
            }
        }
    }

    /// Mean of the germ (a_0).
    pub fn germ_mean(&self) -> f64 {
        self.recurrence(0).0
    }

    /// Variance of the germ (b_1).
    pub fn germ_variance(&self) -> f64 {
        self.recurrence(1).1
    }

    /// Values φ_0(x)…φ_p(x) written into `out` (length p + 1), by the monic
    /// recurrence or, for the orthonormal basis, by its normalized form
    /// √b_{k+1} φ_{k+1} = (x − a_k) φ_k − √b_k φ_{k−1}, which stays O(1) at
    /// high order.
    pub fn evaluate_into(&self, normalization: Normalization, x: f64, out: &mut [f64]) {
        let Some(first) = out.first_mut() else {
            return;
        };
        *first = 1.0;
        // π_{−1} = 0, so the k = 0 step needs no special case.
        for k in 0..out.len() - 1 {
            let (a, b) = self.recurrence(k);
            let previous = if k == 0 { 0.0 } else { out[k - 1] };
            out[k + 1] = match normalization {
                Normalization::Monic => (x - a) * out[k] - b * previous,
                Normalization::Orthonormal => {
                    let b_next = self.recurrence(k + 1).1;
                    ((x - a) * out[k] - b.sqrt() * previous) / b_next.sqrt()
                }
            };
        }
    }

    /// Values and derivatives of the orthonormal polynomials φ_0…φ_n at x
    /// (used to polish Gauss nodes and compute Christoffel weights).
    pub(super) fn orthonormal_with_derivative(&self, x: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut value = vec![0.0; n + 1];
        let mut slope = vec![0.0; n + 1];
        value[0] = 1.0;
        for k in 0..n {
            let (a, b) = self.recurrence(k);
            let b_next = self.recurrence(k + 1).1.sqrt();
            let (v_prev, d_prev) = if k == 0 {
                (0.0, 0.0)
            } else {
                (value[k - 1], slope[k - 1])
            };
            let coupling = b.sqrt();
            value[k + 1] = ((x - a) * value[k] - coupling * v_prev) / b_next;
            slope[k + 1] = (value[k] + (x - a) * slope[k] - coupling * d_prev) / b_next;
        }
        (value, slope)
    }
}

/// Monic Jacobi recurrence for the probability-normalized weight
/// (1 − x)^α (1 + x)^β: a_0 = (β − α)/(α + β + 2),
/// a_k = (β² − α²)/((2k + α + β)(2k + α + β + 2)),
/// b_1 = 4(α + 1)(β + 1)/((α + β + 2)²(α + β + 3)),
/// b_k = 4k(k + α)(k + β)(k + α + β)/((2k + α + β)²(2k + α + β + 1)(2k + α + β − 1)).
/// a_0 and b_1 are written separately because the general forms are 0/0 when
/// α + β = 0 (a_0) or α + β = −1 (b_1).
fn jacobi_recurrence(alpha: f64, beta: f64, k: usize) -> (f64, f64) {
    let s = alpha + beta;
    let kf = k as f64;
    let a = if k == 0 {
        (beta - alpha) / (s + 2.0)
    } else {
        (beta * beta - alpha * alpha) / ((2.0 * kf + s) * (2.0 * kf + s + 2.0))
    };
    let b = match k {
        0 => 1.0,
        1 => 4.0 * (alpha + 1.0) * (beta + 1.0) / ((s + 2.0).powi(2) * (s + 3.0)),
        _ => {
            let m = 2.0 * kf + s;
            4.0 * kf * (kf + alpha) * (kf + beta) * (kf + s) / (m * m * (m + 1.0) * (m - 1.0))
        }
    };
    (a, b)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Every family exercised by the tests, with non-trivial parameters.
    pub(crate) fn all_families() -> Vec<Family> {
        vec![
            Family::Hermite,
            Family::Legendre,
            Family::Laguerre { alpha: 0.0 },
            Family::Laguerre { alpha: 1.5 },
            Family::Jacobi {
                alpha: 0.5,
                beta: -0.3,
            },
            Family::Jacobi {
                alpha: 2.0,
                beta: 1.0,
            },
        ]
    }

    /// E\[ξⁿ\] from the distributions themselves (independent of the
    /// polynomial recurrences): normal (n−1)!!, uniform 1/(n+1), gamma
    /// (α+1)_n, and for Jacobi the moment recurrence obtained by integrating
    /// d/dx[(1−x)^{α+1}(1+x)^{β+1}xⁿ] = 0 by parts:
    /// m_{n+1} = ((β−α) m_n + n m_{n−1})/(n + α + β + 2).
    pub(crate) fn germ_moment(family: Family, n: usize) -> f64 {
        match family {
            Family::Hermite => {
                if n % 2 == 1 {
                    0.0
                } else {
                    (1..n).step_by(2).map(|i| i as f64).product()
                }
            }
            Family::Legendre => {
                if n % 2 == 1 {
                    0.0
                } else {
                    1.0 / (n as f64 + 1.0)
                }
            }
            Family::Laguerre { alpha } => (0..n).map(|i| alpha + 1.0 + i as f64).product(),
            Family::Jacobi { alpha, beta } => {
                let (mut previous, mut current) = (0.0, 1.0);
                for k in 0..n {
                    let kf = k as f64;
                    let next =
                        ((beta - alpha) * current + kf * previous) / (kf + alpha + beta + 2.0);
                    previous = current;
                    current = next;
                }
                current
            }
        }
    }

    #[test]
    fn closed_form_norms_equal_products_of_recurrence_coefficients() {
        for family in all_families() {
            let mut product = 1.0;
            for k in 0..=12 {
                product *= family.recurrence(k).1;
                let closed = family.monic_norm_squared(k);
                assert!(
                    (closed - product).abs() <= 1e-12 * product,
                    "{family:?} k={k}: closed {closed} vs product {product}"
                );
            }
        }
    }

    #[test]
    fn germ_mean_and_variance_match_distribution_moments() {
        for family in all_families() {
            let m1 = germ_moment(family, 1);
            let m2 = germ_moment(family, 2);
            assert!((family.germ_mean() - m1).abs() < 1e-14, "{family:?}");
            assert!(
                (family.germ_variance() - (m2 - m1 * m1)).abs() < 1e-13,
                "{family:?}"
            );
        }
    }

    #[test]
    fn legendre_is_jacobi_zero_zero() {
        let jac = Family::Jacobi {
            alpha: 0.0,
            beta: 0.0,
        };
        for k in 0..10 {
            let (a1, b1) = Family::Legendre.recurrence(k);
            let (a2, b2) = jac.recurrence(k);
            assert!((a1 - a2).abs() < 1e-15 && (b1 - b2).abs() < 1e-15);
            let (n1, n2) = (
                Family::Legendre.monic_norm_squared(k),
                jac.monic_norm_squared(k),
            );
            assert!((n1 - n2).abs() < 1e-13 * n1);
        }
    }

    #[test]
    fn hermite_evaluation_matches_explicit_polynomials() {
        let x = 0.7f64;
        let mut v = vec![0.0; 5];
        Family::Hermite.evaluate_into(Normalization::Monic, x, &mut v);
        let explicit = [
            1.0,
            x,
            x * x - 1.0,
            x.powi(3) - 3.0 * x,
            x.powi(4) - 6.0 * x * x + 3.0,
        ];
        for (a, b) in v.iter().zip(explicit) {
            assert!((a - b).abs() < 1e-14);
        }
        let mut o = vec![0.0; 5];
        Family::Hermite.evaluate_into(Normalization::Orthonormal, x, &mut o);
        for (k, (a, b)) in o.iter().zip(explicit).enumerate() {
            assert!((a - b / factorial(k as u64).sqrt()).abs() < 1e-14);
        }
    }

    #[test]
    fn invalid_parameters_are_rejected() {
        assert!(Family::Laguerre { alpha: -1.0 }.validate().is_err());
        assert!(Family::Jacobi {
            alpha: 0.0,
            beta: f64::NAN
        }
        .validate()
        .is_err());
        assert!(Family::Jacobi {
            alpha: -0.5,
            beta: -0.5
        }
        .validate()
        .is_ok());
    }

    #[test]
    fn pdf_integrates_to_one_and_has_the_germ_mean() {
        // Independent of the recurrences: trapezoid over a fine grid.
        for family in all_families() {
            let d = family.distribution();
            let (lo, hi) = match family {
                Family::Hermite => (-12.0, 12.0),
                Family::Laguerre { .. } => (0.0, 80.0),
                _ => (-1.0, 1.0),
            };
            let n = 400_000;
            let h = (hi - lo) / n as f64;
            let (mut mass, mut mean) = (0.0, 0.0);
            for i in 0..n {
                let x = lo + (i as f64 + 0.5) * h;
                mass += d.pdf(x) * h;
                mean += x * d.pdf(x) * h;
            }
            assert!((mass - 1.0).abs() < 2e-3, "{family:?} mass {mass}");
            assert!(
                (mean - family.germ_mean()).abs() < 5e-3,
                "{family:?} mean {mean}"
            );
        }
    }
}
