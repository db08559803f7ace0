//! The random model parameter as an affine function of the germ.

use super::{Family, PolyChaosError};
use crate::linsys::Matrix;
use serde::{Deserialize, Serialize};

/// p = center + scale·ξ, in the units of the model's parameter.
///
/// For Eq 6-40, whose parameter is the turbulence-intensity deviation
/// Ĩ = I − 3.5 % (Eq 6-39), the intended expansion I ~ N(3.5 %, 1 %) with a
/// Hermite germ is center = 0, scale = 1. The "as-published" variant that
/// best matches Tables 6-1…6-4 is center = 3.681, scale = 0.6735 (it counts
/// the 3.5 % twice and uses the e^{−x²} weight's spread 1/√2 ≈ 0.71).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomParameter {
    pub center: f64,
    pub scale: f64,
}

impl RandomParameter {
    /// The affine map giving p the requested mean and standard deviation
    /// for the family's germ: scale = σ/σ_ξ, center = mean − scale·E\[ξ\].
    pub fn from_mean_std(family: Family, mean: f64, std_dev: f64) -> Result<Self, PolyChaosError> {
        family.validate()?;
        if !(mean.is_finite() && std_dev.is_finite() && std_dev >= 0.0) {
            return Err(PolyChaosError::InvalidArgument {
                what: "random parameter",
                reason: format!("mean {mean}, std_dev {std_dev}: expected finite, std_dev ≥ 0"),
            });
        }
        let scale = std_dev / family.germ_variance().sqrt();
        Ok(Self {
            center: mean - scale * family.germ_mean(),
            scale,
        })
    }

    /// p at germ value ξ.
    pub fn value(&self, xi: f64) -> f64 {
        self.center + self.scale * xi
    }

    /// E\[p\] for the family's germ.
    pub fn mean(&self, family: Family) -> f64 {
        self.value(family.germ_mean())
    }

    /// Standard deviation of p for the family's germ.
    pub fn std_dev(&self, family: Family) -> f64 {
        self.scale.abs() * family.germ_variance().sqrt()
    }

    /// Re-expands a matrix polynomial in p, Σ_k p^k M_k, as a polynomial in
    /// ξ: (c + sξ)^k = Σ_d C(k, d) c^{k−d} s^d ξ^d, so the ξ^d coefficient is
    /// Σ_{k≥d} C(k, d) c^{k−d} s^d M_k. Same degree as the input.
    pub fn coefficients_in_germ(&self, in_parameter: &[Matrix]) -> Vec<Matrix> {
        let Some(first) = in_parameter.first() else {
            return Vec::new();
        };
        let (rows, cols) = first.shape();
        (0..in_parameter.len())
            .map(|d| {
                let mut m = Matrix::zeros(rows, cols);
                let mut binomial = 1.0; // C(k, d), starting at k = d
                for (k, mk) in in_parameter.iter().enumerate().skip(d) {
                    if k > d {
                        binomial = binomial * k as f64 / (k - d) as f64;
                    }
                    let factor =
                        binomial * self.center.powi((k - d) as i32) * self.scale.powi(d as i32);
                    m += mk * factor;
                }
                m
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn re_expansion_reproduces_the_polynomial_at_every_germ_value() {
        let m: Vec<Matrix> = (0..4)
            .map(|k| Matrix::from_fn(2, 3, |i, j| (1 + i + 2 * j + 3 * k) as f64 * 0.3 - 1.0))
            .collect();
        let parameter = RandomParameter {
            center: 1.7,
            scale: -0.45,
        };
        let in_germ = parameter.coefficients_in_germ(&m);
        for xi in [-2.0, -0.3, 0.0, 0.8, 3.1] {
            let p: f64 = parameter.value(xi);
            let direct = m
                .iter()
                .enumerate()
                .fold(Matrix::zeros(2, 3), |acc, (k, mk)| {
                    acc + mk * p.powi(k as i32)
                });
            let via = in_germ
                .iter()
                .enumerate()
                .fold(Matrix::zeros(2, 3), |acc, (d, md)| {
                    acc + md * xi.powi(d as i32)
                });
            assert!((direct - via).amax() < 1e-12);
        }
    }

    #[test]
    fn mean_std_constructor_inverts_mean_and_std_dev() {
        for family in crate::polychaos::family::tests::all_families() {
            let r = RandomParameter::from_mean_std(family, 3.5, 0.8).unwrap();
            assert!((r.mean(family) - 3.5).abs() < 1e-13);
            assert!((r.std_dev(family) - 0.8).abs() < 1e-13);
        }
        assert!(RandomParameter::from_mean_std(Family::Hermite, 0.0, -1.0).is_err());
    }
}
