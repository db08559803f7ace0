//! Initial conditions of an expanded system (state-major coefficient vectors).
//!
//! Only functions of the single germ ξ can be represented. An initial
//! uncertainty *independent* of the parameter would need a second germ and a
//! tensor (multivariate) basis, which this module does not build; such cases
//! are handled by conditioning on ξ (see [`from_mean_std`]) or by a
//! Monte Carlo reference.

use super::{Basis, PolyChaosError};
use crate::linsys::Vector;

/// Eq 6-41: an exactly known initial state x0 sets only the 0th coefficients
/// (x_{i,0} = x0_i, all higher orders zero).
pub fn deterministic(basis: &Basis, x0: &[f64]) -> Vector {
    let terms = basis.n_terms();
    let mut x = Vector::zeros(x0.len() * terms);
    for (i, &xi) in x0.iter().enumerate() {
        x[i * terms] = xi;
    }
    x
}

/// Projects a random initial state given as a function of the germ,
/// x0(ξ) ∈ ℝⁿ, with an `n_nodes` Gauss rule: x_{i,k} = ⟨x0_i φ_k⟩/⟨φ_k²⟩.
/// Exact when x0 is a polynomial of degree ≤ 2·n_nodes − 1 − p.
pub fn project(
    basis: &Basis,
    n_states: usize,
    x0_of_germ: impl Fn(f64) -> Vector,
    n_nodes: usize,
) -> Result<Vector, PolyChaosError> {
    let rule = super::gauss_rule(basis.family(), n_nodes)?;
    let terms = basis.n_terms();
    let mut x = Vector::zeros(n_states * terms);
    for (&node, &w) in rule.nodes.iter().zip(&rule.weights) {
        let value = x0_of_germ(node);
        if value.len() != n_states {
            return Err(PolyChaosError::DimensionMismatch {
                what: "initial state x0(ξ)",
                expected: n_states,
                got: value.len(),
            });
        }
        let phi = basis.evaluate(node);
        for i in 0..n_states {
            for (k, pk) in phi.iter().enumerate() {
                x[i * terms + k] += w * value[i] * pk / basis.norm_squared(k);
            }
        }
    }
    Ok(x)
}

/// Coefficients giving each state a target mean and standard deviation in
/// the same germ (the mean–variance part of Eq 7-20):
/// x_i(ξ) = μ_i + (σ_i/√⟨φ_1²⟩) φ_1(ξ).
///
/// What this implies:
/// - every state is an affine function of ξ, so the marginal of each state is
///   the germ's distribution shifted and scaled (Gaussian for Hermite,
///   uniform for Legendre); only two moments are matched;
/// - all states are perfectly correlated with each other and with the model
///   parameter p = c + sξ: correlation sign(σ_i σ_j) between states and
///   sign(σ_i·s) with p. The sign of each entry of `signed_std_devs` chooses
///   that direction; a state that should be independent of p cannot be
///   represented with one germ.
pub fn from_mean_std(
    basis: &Basis,
    means: &[f64],
    signed_std_devs: &[f64],
) -> Result<Vector, PolyChaosError> {
    if means.len() != signed_std_devs.len() {
        return Err(PolyChaosError::DimensionMismatch {
            what: "standard deviations (one per mean)",
            expected: means.len(),
            got: signed_std_devs.len(),
        });
    }
    if basis.order() == 0 && signed_std_devs.iter().any(|s| *s != 0.0) {
        return Err(PolyChaosError::InvalidArgument {
            what: "basis order",
            reason: "an order-0 basis cannot carry variance; expected order ≥ 1".into(),
        });
    }
    let mut x = deterministic(basis, means);
    let terms = basis.n_terms();
    for (i, s) in signed_std_devs.iter().enumerate() {
        if *s != 0.0 {
            x[i * terms + 1] = s / basis.norm_squared(1).sqrt();
        }
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polychaos::statistics::{covariance, mean, variance};
    use crate::polychaos::{Family, Normalization};

    #[test]
    fn projected_polynomial_initial_condition_is_recovered() {
        let basis = Basis::new(Family::Hermite, 4, Normalization::Monic).unwrap();
        // x0(ξ) = [1 + 2ξ, ξ² − 1 + 3ξ³] in He: [1, 2, 0, 0, 0], [0, 9, 1, 3, 0].
        let x = project(
            &basis,
            2,
            |xi| Vector::from_vec(vec![1.0 + 2.0 * xi, xi * xi - 1.0 + 3.0 * xi.powi(3)]),
            5,
        )
        .unwrap();
        let expected = [1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 9.0, 1.0, 3.0, 0.0];
        for (a, b) in x.iter().zip(expected) {
            assert!((a - b).abs() < 1e-12, "{x}");
        }
        assert!(project(&basis, 3, |_| Vector::zeros(2), 5).is_err());
    }

    #[test]
    fn mean_std_initial_condition_has_the_targets_in_every_basis() {
        for family in crate::polychaos::family::tests::all_families() {
            for normalization in [Normalization::Monic, Normalization::Orthonormal] {
                let basis = Basis::new(family, 3, normalization).unwrap();
                let x = from_mean_std(&basis, &[2.0, -1.0], &[0.5, -0.2]).unwrap();
                let (u, w) = (&x.as_slice()[..4], &x.as_slice()[4..]);
                assert!((mean(u) - 2.0).abs() < 1e-15 && (mean(w) + 1.0).abs() < 1e-15);
                assert!((variance(&basis, u) - 0.25).abs() < 1e-14);
                assert!((variance(&basis, w) - 0.04).abs() < 1e-14);
                // Perfect anti-correlation between the two states.
                assert!((covariance(&basis, u, w) + 0.1).abs() < 1e-14);
            }
        }
        let basis = Basis::new(Family::Hermite, 0, Normalization::Monic).unwrap();
        assert!(from_mean_std(&basis, &[1.0], &[1.0]).is_err());
    }
}
