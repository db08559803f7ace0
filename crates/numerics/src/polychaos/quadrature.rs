//! Gauss quadrature for the germ distributions (Golub & Welsch 1969).

use super::{Family, PolyChaosError};
use nalgebra::{DMatrix, SymmetricEigen};
use serde::{Deserialize, Serialize};

/// An n-node Gauss rule Σ wᵢ f(xᵢ) ≈ E\[f(ξ)\], exact for polynomials of degree
/// ≤ 2n − 1. Nodes ascend; weights sum to 1 (probability measure).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GaussRule {
    pub nodes: Vec<f64>,
    pub weights: Vec<f64>,
}

impl GaussRule {
    /// Σ wᵢ f(xᵢ).
    pub fn integrate(&self, f: impl Fn(f64) -> f64) -> f64 {
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(x))
            .sum()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True for a rule without nodes (never produced by [`gauss_rule`]).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Nodes needed for exactness up to polynomial degree `degree`.
    pub fn nodes_for_degree(degree: usize) -> usize {
        degree / 2 + 1
    }
}

/// The n-node Gauss rule of `family`.
///
/// Golub–Welsch: the nodes are the eigenvalues of the symmetric tridiagonal
/// Jacobi matrix (diagonal a_k, off-diagonal √b_k, k < n), found with
/// nalgebra's `SymmetricEigen`. Each node then gets one Newton step on the
/// orthonormal φ_n, and the weights are taken from the Christoffel function
/// wᵢ = 1/Σ_{k<n} φ_k(xᵢ)² rather than from squared eigenvector components:
/// both are exact in exact arithmetic, but the Christoffel form keeps full
/// relative accuracy for the tiny tail weights (≈1e-13 for 20 Hermite nodes,
/// ≈1e-48 for 60) that the eigenvector form only gets to an absolute 1e-16.
pub fn gauss_rule(family: Family, n: usize) -> Result<GaussRule, PolyChaosError> {
    family.validate()?;
    if n == 0 {
        return Err(PolyChaosError::EmptyRule(n));
    }
    let mut jacobi = DMatrix::<f64>::zeros(n, n);
    for k in 0..n {
        let (a, _) = family.recurrence(k);
        jacobi[(k, k)] = a;
        if k + 1 < n {
            let off = family.recurrence(k + 1).1.sqrt();
            jacobi[(k, k + 1)] = off;
            jacobi[(k + 1, k)] = off;
        }
    }
    let mut nodes: Vec<f64> = SymmetricEigen::new(jacobi)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    nodes.sort_by(f64::total_cmp);
    let mut weights = Vec::with_capacity(n);
    for x in &mut nodes {
        let (value, slope) = family.orthonormal_with_derivative(*x, n);
        if slope[n] != 0.0 {
            *x -= value[n] / slope[n];
        }
        let (value, _) = family.orthonormal_with_derivative(*x, n);
        let christoffel: f64 = value[..n].iter().map(|v| v * v).sum();
        weights.push(1.0 / christoffel);
    }
    Ok(GaussRule { nodes, weights })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polychaos::family::tests::{all_families, germ_moment};

    #[test]
    fn gauss_rules_are_exact_to_degree_2n_minus_1_for_every_family() {
        for family in all_families() {
            for n in [1, 2, 5, 8] {
                let rule = gauss_rule(family, n).unwrap();
                let total: f64 = rule.weights.iter().sum();
                assert!((total - 1.0).abs() < 1e-13, "{family:?} n={n}");
                for degree in 0..2 * n {
                    let exact = germ_moment(family, degree);
                    let q = rule.integrate(|x| x.powi(degree as i32));
                    let scale = germ_moment(family, 2 * degree.div_ceil(2)).max(1.0);
                    assert!(
                        (q - exact).abs() <= 1e-12 * scale,
                        "{family:?} n={n} degree {degree}: {q} vs {exact}"
                    );
                }
                // Degree 2n is *not* integrated exactly (the rule is not a
                // higher-order one by accident).
                let exact = germ_moment(family, 2 * n);
                let q = rule.integrate(|x| x.powi(2 * n as i32));
                assert!((q - exact).abs() > 1e-8 * exact.abs(), "{family:?} n={n}");
            }
        }
    }

    #[test]
    fn hermite_three_node_rule_is_the_textbook_one() {
        // He_3 roots 0, ±√3 with weights 2/3, 1/6 (probabilists' measure).
        let rule = gauss_rule(Family::Hermite, 3).unwrap();
        let s3 = 3f64.sqrt();
        for (x, e) in rule.nodes.iter().zip([-s3, 0.0, s3]) {
            assert!((x - e).abs() < 1e-15);
        }
        for (w, e) in rule.weights.iter().zip([1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0]) {
            assert!((w - e).abs() < 1e-15);
        }
    }

    #[test]
    fn tail_weights_keep_relative_accuracy() {
        // Abramowitz & Stegun Table 25.10, n = 20 (weight e^{−x²}): largest
        // node 5.387480890011233, weight 2.229393645534151e-13. The
        // probabilists' rule has nodes ×√2 and weights ÷√π.
        let rule = gauss_rule(Family::Hermite, 20).unwrap();
        let node = 5.387480890011233 * std::f64::consts::SQRT_2;
        let weight = 2.229393645534151e-13 / std::f64::consts::PI.sqrt();
        assert!((rule.nodes[19] - node).abs() < 1e-13 * node);
        assert!((rule.weights[19] - weight).abs() < 1e-11 * weight);
        assert!((rule.weights[0] - weight).abs() < 1e-11 * weight);
    }

    #[test]
    fn empty_rule_is_an_error() {
        assert_eq!(
            gauss_rule(Family::Hermite, 0),
            Err(PolyChaosError::EmptyRule(0))
        );
    }
}
