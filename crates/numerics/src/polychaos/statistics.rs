//! Statistics of a physical state from its PC coefficients.
//!
//! With x(ξ) = Σ c_k φ_k(ξ) and φ_0 = 1, orthogonality gives E\[x\] = c_0
//! (Eq 5-27) and Var\[x\] = Σ_{k≥1} c_k² ⟨φ_k²⟩. The dissertation's Eq 5-26,
//! E\[x²\] = Σ c_k², holds only for an orthonormal basis; for the monic He
//! basis it omits the factors ⟨He_k²⟩ = k!. Higher moments are integrated
//! exactly with the basis's cached Gauss rule (2p + 1 nodes, exact to degree
//! 4p + 1 ≥ the degree 4p of (x − μ)⁴).

use super::quadrature::{gauss_rule, GaussRule};
use super::{Basis, PcTrajectory, PolyChaosError};
use serde::{Deserialize, Serialize};

/// Mean, variance and standardized third and fourth moments of one state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StateMoments {
    pub mean: f64,
    pub variance: f64,
    pub std_dev: f64,
    /// E\[(x − μ)³\]/σ³; `None` when the variance is zero.
    pub skewness: Option<f64>,
    /// E\[(x − μ)⁴\]/σ⁴ (3 for a Gaussian, not the excess); `None` when the
    /// variance is zero.
    pub kurtosis: Option<f64>,
}

/// Mean and standard deviation over time of one quantity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentSeries {
    pub times_s: Vec<f64>,
    pub mean: Vec<f64>,
    pub std_dev: Vec<f64>,
}

impl MomentSeries {
    pub fn from_moments(times_s: &[f64], moments: &[StateMoments]) -> Self {
        Self {
            times_s: times_s.to_vec(),
            mean: moments.iter().map(|m| m.mean).collect(),
            std_dev: moments.iter().map(|m| m.std_dev).collect(),
        }
    }
}

/// E\[x\] = c_0 (Eq 5-27).
pub fn mean(coefficients: &[f64]) -> f64 {
    coefficients.first().copied().unwrap_or(0.0)
}

/// Var\[x\] = Σ_{k≥1} c_k² ⟨φ_k²⟩ (Eq 5-26 corrected for the basis norms).
pub fn variance(basis: &Basis, coefficients: &[f64]) -> f64 {
    covariance(basis, coefficients, coefficients)
}

/// Cov\[x, y\] = Σ_{k≥1} a_k b_k ⟨φ_k²⟩ for two quantities expanded in the
/// same germ.
pub fn covariance(basis: &Basis, a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(basis.norms_squared())
        .skip(1)
        .map(|((x, y), h)| x * y * h)
        .sum()
}

/// All moments of one state.
pub fn moments(basis: &Basis, coefficients: &[f64]) -> Result<StateMoments, PolyChaosError> {
    basis.check_length("state coefficients", coefficients)?;
    let mu = mean(coefficients);
    let var = variance(basis, coefficients);
    let (skewness, kurtosis) = if var > 0.0 {
        let (m3, m4) = central_moments_34(basis, coefficients, mu);
        (Some(m3 / var.powf(1.5)), Some(m4 / (var * var)))
    } else {
        (None, None)
    };
    Ok(StateMoments {
        mean: mu,
        variance: var,
        std_dev: var.sqrt(),
        skewness,
        kurtosis,
    })
}

/// E\[(x − μ_x)^r (y − μ_y)^s\] for two quantities in the same germ, exact
/// (Gauss rule of enough nodes for degree (r + s)p).
pub fn joint_central_moment(
    basis: &Basis,
    a: &[f64],
    b: &[f64],
    r: u32,
    s: u32,
) -> Result<f64, PolyChaosError> {
    basis.check_length("first quantity", a)?;
    basis.check_length("second quantity", b)?;
    let degree = (r + s) as usize * basis.order();
    let own_rule;
    let rule: &GaussRule = if degree <= 4 * basis.order() + 1 {
        basis.rule()
    } else {
        own_rule = gauss_rule(basis.family(), GaussRule::nodes_for_degree(degree))?;
        &own_rule
    };
    let (ma, mb) = (mean(a), mean(b));
    Ok(rule.integrate(|x| {
        let (xa, xb) = (
            basis.evaluate_expansion(a, x),
            basis.evaluate_expansion(b, x),
        );
        (xa - ma).powi(r as i32) * (xb - mb).powi(s as i32)
    }))
}

/// Moments of physical state `state` at every time of a trajectory.
pub fn state_moments(
    basis: &Basis,
    trajectory: &PcTrajectory,
    state: usize,
) -> Result<Vec<StateMoments>, PolyChaosError> {
    if state >= trajectory.n_physical_states {
        return Err(PolyChaosError::InvalidArgument {
            what: "state index",
            reason: format!(
                "{state}, expected < {} physical states",
                trajectory.n_physical_states
            ),
        });
    }
    (0..trajectory.times_s.len())
        .map(|k| moments(basis, trajectory.state_coefficients(k, state)))
        .collect()
}

/// Moments of a linear output y = Σ_i w_i x_i at every time.
pub fn output_moments(
    basis: &Basis,
    trajectory: &PcTrajectory,
    weights: &[f64],
) -> Result<Vec<StateMoments>, PolyChaosError> {
    (0..trajectory.times_s.len())
        .map(|k| moments(basis, &trajectory.output_coefficients(k, weights)?))
        .collect()
}

/// Third and fourth central moments with the cached rule (uses the cached
/// basis values at the nodes instead of re-evaluating the polynomials).
fn central_moments_34(basis: &Basis, c: &[f64], mu: f64) -> (f64, f64) {
    let values = basis.values_at_nodes();
    let rule = basis.rule();
    let (mut m3, mut m4) = (0.0, 0.0);
    for (q, w) in rule.weights.iter().enumerate() {
        let x: f64 = c
            .iter()
            .enumerate()
            .map(|(k, ck)| ck * values[(q, k)])
            .sum();
        let d = x - mu;
        let d2 = d * d;
        m3 += w * d2 * d;
        m4 += w * d2 * d2;
    }
    (m3, m4)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polychaos::{Family, Normalization};

    #[test]
    fn moments_of_known_polynomials_of_a_gaussian() {
        // x = ξ² (He: c = [1, 0, 1]) is χ²₁: mean 1, variance 2,
        // skewness √8, kurtosis 15.
        let basis = Basis::new(Family::Hermite, 2, Normalization::Monic).unwrap();
        let m = moments(&basis, &[1.0, 0.0, 1.0]).unwrap();
        assert!((m.mean - 1.0).abs() < 1e-15);
        assert!((m.variance - 2.0).abs() < 1e-14);
        assert!((m.skewness.unwrap() - 8f64.sqrt()).abs() < 1e-12);
        assert!((m.kurtosis.unwrap() - 15.0).abs() < 1e-11);
        let zero = moments(&basis, &[3.0, 0.0, 0.0]).unwrap();
        assert_eq!(
            (zero.variance, zero.skewness, zero.kurtosis),
            (0.0, None, None)
        );
        assert!(moments(&basis, &[1.0, 2.0]).is_err());
    }

    #[test]
    fn uniform_germ_moments() {
        // x = ξ ~ U(−1,1): variance 1/3, skewness 0, kurtosis 9/5.
        for normalization in [Normalization::Monic, Normalization::Orthonormal] {
            let basis = Basis::new(Family::Legendre, 3, normalization).unwrap();
            let c = basis.project(|x| x, 3).unwrap();
            let m = moments(&basis, &c).unwrap();
            assert!((m.variance - 1.0 / 3.0).abs() < 1e-14);
            assert!(m.skewness.unwrap().abs() < 1e-13);
            assert!((m.kurtosis.unwrap() - 1.8).abs() < 1e-13);
        }
    }

    #[test]
    fn joint_moments_match_direct_quadrature() {
        // x = ξ, y = ξ²: Cov = E[ξ³] = 0, E[(x)(y−1)²] = E[ξ⁵ − 2ξ³ + ξ] = 0,
        // E[x²(y−1)] = E[ξ⁴ − ξ²] = 2, E[x² (y−1)²] = E[ξ⁶ − 2ξ⁴ + ξ²] = 10.
        let basis = Basis::new(Family::Hermite, 2, Normalization::Orthonormal).unwrap();
        let x = basis.project(|t| t, 3).unwrap();
        let y = basis.project(|t| t * t, 3).unwrap();
        assert!(covariance(&basis, &x, &y).abs() < 1e-14);
        assert!(joint_central_moment(&basis, &x, &y, 1, 2).unwrap().abs() < 1e-13);
        assert!((joint_central_moment(&basis, &x, &y, 2, 1).unwrap() - 2.0).abs() < 1e-13);
        assert!((joint_central_moment(&basis, &x, &y, 2, 2).unwrap() - 10.0).abs() < 1e-12);
        // Beyond the cached rule's degree: E[x⁴ (y−1)²] = E[ξ⁸ − 2ξ⁶ + ξ⁴] = 105 − 30 + 3.
        assert!((joint_central_moment(&basis, &x, &y, 4, 2).unwrap() - 78.0).abs() < 1e-10);
    }
}
