//! A truncated PC basis φ_0…φ_p with its norms, triple products and Galerkin
//! operators.

use super::quadrature::{gauss_rule, GaussRule};
use super::{Family, Normalization, PolyChaosError};
use crate::linsys::Matrix;
use serde::{Deserialize, Serialize};

/// What identifies a basis (the serialized form of [`Basis`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BasisSpec {
    pub family: Family,
    pub order: usize,
    pub normalization: Normalization,
}

/// Basis of order p (p + 1 polynomials) of one family and normalization.
///
/// Caches the norms ⟨φ_k²⟩, a Gauss rule of 2p + 1 nodes with the basis
/// values at its nodes (exact for every integrand of degree ≤ 4p + 1: triple
/// products, fourth moments of an expansion), and the Galerkin operators
/// G_d[k, j] = ⟨ξ^d φ_j φ_k⟩ / ⟨φ_k²⟩ for d ≤ 2p + 1, which that rule
/// integrates exactly. Higher d are computed on request with a larger rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BasisSpec", into = "BasisSpec")]
pub struct Basis {
    spec: BasisSpec,
    norms_squared: Vec<f64>,
    rule: GaussRule,
    values_at_nodes: Matrix,
    galerkin: Vec<Matrix>,
}

impl TryFrom<BasisSpec> for Basis {
    type Error = PolyChaosError;
    fn try_from(spec: BasisSpec) -> Result<Self, Self::Error> {
        Self::new(spec.family, spec.order, spec.normalization)
    }
}

impl From<Basis> for BasisSpec {
    fn from(basis: Basis) -> Self {
        basis.spec
    }
}

impl Basis {
    /// Builds the basis and its caches. Fails for invalid family parameters
    /// or when a monic norm overflows (e.g. Hermite beyond order 170).
    pub fn new(
        family: Family,
        order: usize,
        normalization: Normalization,
    ) -> Result<Self, PolyChaosError> {
        family.validate()?;
        let norms_squared: Vec<f64> = (0..=order)
            .map(|k| match normalization {
                Normalization::Monic => family.monic_norm_squared(k),
                Normalization::Orthonormal => 1.0,
            })
            .collect();
        if let Some((k, &value)) = norms_squared
            .iter()
            .enumerate()
            .find(|(_, v)| !(v.is_finite() && **v > 0.0))
        {
            return Err(PolyChaosError::NormOutOfRange {
                what: family.name(),
                order: k,
                value,
            });
        }
        let spec = BasisSpec {
            family,
            order,
            normalization,
        };
        let rule = gauss_rule(family, 2 * order + 1)?;
        let values_at_nodes = values_at(&spec, &rule);
        let mut basis = Self {
            spec,
            norms_squared,
            rule,
            values_at_nodes,
            galerkin: Vec::new(),
        };
        basis.galerkin = (0..=2 * order + 1)
            .map(|d| basis.galerkin_with(&basis.rule, &basis.values_at_nodes, d))
            .collect();
        Ok(basis)
    }

    pub fn family(&self) -> Family {
        self.spec.family
    }

    /// Highest polynomial order p.
    pub fn order(&self) -> usize {
        self.spec.order
    }

    pub fn normalization(&self) -> Normalization {
        self.spec.normalization
    }

    pub fn spec(&self) -> BasisSpec {
        self.spec
    }

    /// Number of basis polynomials, p + 1.
    pub fn n_terms(&self) -> usize {
        self.spec.order + 1
    }

    /// ⟨φ_k²⟩ (k! for monic Hermite, 1 for orthonormal).
    pub fn norm_squared(&self, k: usize) -> f64 {
        self.norms_squared[k]
    }

    pub fn norms_squared(&self) -> &[f64] {
        &self.norms_squared
    }

    /// φ_0(x)…φ_p(x).
    pub fn evaluate(&self, x: f64) -> Vec<f64> {
        let mut out = vec![0.0; self.n_terms()];
        self.spec
            .family
            .evaluate_into(self.spec.normalization, x, &mut out);
        out
    }

    /// The surrogate Σ c_k φ_k(x) (Eq 5-7).
    pub fn evaluate_expansion(&self, coefficients: &[f64], x: f64) -> f64 {
        self.evaluate(x)
            .iter()
            .zip(coefficients)
            .map(|(p, c)| p * c)
            .sum()
    }

    /// The cached rule of 2p + 1 nodes (exact to degree 4p + 1).
    pub fn rule(&self) -> &GaussRule {
        &self.rule
    }

    /// φ_k at the nodes of [`Basis::rule`]: row = node, column = k.
    pub fn values_at_nodes(&self) -> &Matrix {
        &self.values_at_nodes
    }

    /// ⟨φ_i φ_j φ_k⟩, exact (degree ≤ 3p, within the cached rule's reach).
    pub fn triple_product(&self, i: usize, j: usize, k: usize) -> f64 {
        let v = &self.values_at_nodes;
        self.rule
            .weights
            .iter()
            .enumerate()
            .map(|(q, w)| w * v[(q, i)] * v[(q, j)] * v[(q, k)])
            .sum()
    }

    /// G_d[k, j] = ⟨ξ^d φ_j φ_k⟩ / ⟨φ_k²⟩, the Galerkin operator of the
    /// monomial ξ^d: row k is the projection of ξ^d φ_j on φ_k. G_0 = I.
    /// This is Eq 5-17/5-18 written per monomial, with ⟨φ_k²⟩ where Eq 5-17
    /// prints ⟨Δ²⟩ (that slip only cancels for He with s = 1, where
    /// ⟨Δ²⟩ = ⟨φ_1²⟩ = 1).
    pub fn galerkin_operator(&self, degree: usize) -> Result<Matrix, PolyChaosError> {
        if let Some(g) = self.galerkin.get(degree) {
            return Ok(g.clone());
        }
        let rule = gauss_rule(
            self.spec.family,
            GaussRule::nodes_for_degree(degree + 2 * self.spec.order),
        )?;
        let values = values_at(&self.spec, &rule);
        Ok(self.galerkin_with(&rule, &values, degree))
    }

    /// Pseudo-spectral projection c_k = ⟨f φ_k⟩/⟨φ_k²⟩ with an `n_nodes`
    /// Gauss rule (exact when f is a polynomial of degree ≤ 2·n_nodes − 1 − p).
    pub fn project(
        &self,
        f: impl Fn(f64) -> f64,
        n_nodes: usize,
    ) -> Result<Vec<f64>, PolyChaosError> {
        let rule = gauss_rule(self.spec.family, n_nodes)?;
        let mut c = vec![0.0; self.n_terms()];
        for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
            let fx = f(x);
            for (ck, pk) in c.iter_mut().zip(self.evaluate(x)) {
                *ck += w * fx * pk;
            }
        }
        for (ck, h) in c.iter_mut().zip(&self.norms_squared) {
            *ck /= h;
        }
        Ok(c)
    }

    /// Eq 5-24: Galerkin product of two expansions,
    /// c_k = Σ_ij a_i b_j ⟨φ_i φ_j φ_k⟩/⟨φ_k²⟩ (truncated at order p).
    pub fn product(&self, a: &[f64], b: &[f64]) -> Result<Vec<f64>, PolyChaosError> {
        self.check_length("product operand a", a)?;
        self.check_length("product operand b", b)?;
        let n = self.n_terms();
        Ok((0..n)
            .map(|k| {
                let mut sum = 0.0;
                for (i, ai) in a.iter().enumerate() {
                    for (j, bj) in b.iter().enumerate() {
                        sum += ai * bj * self.triple_product(i, j, k);
                    }
                }
                sum / self.norms_squared[k]
            })
            .collect())
    }

    /// Checks that a coefficient vector has p + 1 entries.
    pub fn check_length(&self, what: &'static str, c: &[f64]) -> Result<(), PolyChaosError> {
        if c.len() == self.n_terms() {
            Ok(())
        } else {
            Err(PolyChaosError::DimensionMismatch {
                what,
                expected: self.n_terms(),
                got: c.len(),
            })
        }
    }

    fn galerkin_with(&self, rule: &GaussRule, values: &Matrix, degree: usize) -> Matrix {
        let n = self.n_terms();
        let mut g = Matrix::zeros(n, n);
        for (q, (&x, &w)) in rule.nodes.iter().zip(&rule.weights).enumerate() {
            let wx = w * x.powi(degree as i32);
            for k in 0..n {
                let wk = wx * values[(q, k)] / self.norms_squared[k];
                for j in 0..n {
                    g[(k, j)] += wk * values[(q, j)];
                }
            }
        }
        g
    }
}

fn values_at(spec: &BasisSpec, rule: &GaussRule) -> Matrix {
    let n = spec.order + 1;
    let mut m = Matrix::zeros(rule.len(), n);
    let mut row = vec![0.0; n];
    for (q, &x) in rule.nodes.iter().enumerate() {
        spec.family.evaluate_into(spec.normalization, x, &mut row);
        for k in 0..n {
            m[(q, k)] = row[k];
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polychaos::family::tests::{all_families, germ_moment};
    use statrs::function::factorial::factorial;

    const NORMS: [Normalization; 2] = [Normalization::Monic, Normalization::Orthonormal];

    #[test]
    fn bases_are_orthogonal_with_the_closed_form_norms() {
        for family in all_families() {
            for normalization in NORMS {
                let basis = Basis::new(family, 7, normalization).unwrap();
                // A rule with more nodes than the cached one, to check the
                // cached values do not hide an inconsistency.
                let rule = gauss_rule(family, 12).unwrap();
                for i in 0..=7 {
                    for j in 0..=7 {
                        let ip = rule.integrate(|x| basis.evaluate(x)[i] * basis.evaluate(x)[j]);
                        let expected = if i == j { basis.norm_squared(i) } else { 0.0 };
                        let scale = (basis.norm_squared(i) * basis.norm_squared(j)).sqrt();
                        assert!(
                            (ip - expected).abs() < 1e-11 * scale,
                            "{family:?} {normalization:?} ({i},{j}): {ip}"
                        );
                    }
                }
            }
        }
    }

    /// Monomial coefficients of the monic polynomials (independent route:
    /// recurrence on coefficient vectors, low order only).
    fn monic_coefficients(family: Family, order: usize) -> Vec<Vec<f64>> {
        let mut polys: Vec<Vec<f64>> = vec![vec![1.0]];
        for k in 0..order {
            let (a, b) = family.recurrence(k);
            let mut next = vec![0.0; k + 2];
            for (i, c) in polys[k].iter().enumerate() {
                next[i + 1] += c;
                next[i] -= a * c;
            }
            if k > 0 {
                for (i, c) in polys[k - 1].iter().enumerate() {
                    next[i] -= b * c;
                }
            }
            polys.push(next);
        }
        polys
    }

    #[test]
    fn triple_products_equal_analytic_moment_integrals_for_every_family() {
        // ⟨π_i π_j π_k⟩ expanded in monomials and integrated with the
        // distributions' closed-form moments.
        let p = 4;
        for family in all_families() {
            let basis = Basis::new(family, p, Normalization::Monic).unwrap();
            let polys = monic_coefficients(family, p);
            for i in 0..=p {
                for j in 0..=p {
                    for k in 0..=p {
                        let mut exact = 0.0;
                        let mut scale = 0.0;
                        for (a, ca) in polys[i].iter().enumerate() {
                            for (b, cb) in polys[j].iter().enumerate() {
                                for (c, cc) in polys[k].iter().enumerate() {
                                    let m = germ_moment(family, a + b + c);
                                    exact += ca * cb * cc * m;
                                    scale += (ca * cb * cc * m).abs();
                                }
                            }
                        }
                        let e = basis.triple_product(i, j, k);
                        assert!(
                            (e - exact).abs() <= 1e-11 * scale.max(1.0),
                            "{family:?} ({i},{j},{k}): {e} vs {exact}"
                        );
                    }
                }
            }
        }
    }

    /// Σ w |φ_i φ_j φ_k| over the cached rule: the size of the terms the
    /// quadrature sum cancels, hence the scale of its round-off.
    fn rounding_scale(basis: &Basis, i: usize, j: usize, k: usize) -> f64 {
        let v = basis.values_at_nodes();
        (0..basis.rule().len())
            .map(|q| basis.rule().weights[q] * (v[(q, i)] * v[(q, j)] * v[(q, k)]).abs())
            .sum()
    }

    #[test]
    fn hermite_triple_products_match_the_closed_form() {
        // ⟨He_i He_j He_k⟩ = i!j!k!/((s−i)!(s−j)!(s−k)!) for s = (i+j+k)/2
        // integer with s ≥ i, j, k; zero otherwise.
        let basis = Basis::new(Family::Hermite, 8, Normalization::Monic).unwrap();
        let f = |n: usize| factorial(n as u64);
        for i in 0..=8 {
            for j in 0..=8 {
                for k in 0..=8 {
                    let sum = i + j + k;
                    let s = sum / 2;
                    let exact = if sum % 2 == 0 && s >= i && s >= j && s >= k {
                        f(i) * f(j) * f(k) / (f(s - i) * f(s - j) * f(s - k))
                    } else {
                        0.0
                    };
                    let e = basis.triple_product(i, j, k);
                    let scale = rounding_scale(&basis, i, j, k);
                    assert!(
                        (e - exact).abs() <= 1e-13 * scale,
                        "({i},{j},{k}): {e} vs {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn legendre_triple_products_match_the_wigner_3j_closed_form() {
        // Adams–Neumann: ⟨P_i P_j P_k⟩ (uniform on (−1,1), standard P with
        // P(1) = 1) = (i j k; 0 0 0)² =
        // (2s−2i)!(2s−2j)!(2s−2k)!/(2s+1)! · [s!/((s−i)!(s−j)!(s−k)!)]²,
        // 2s = i+j+k even, triangle inequality. Standard P_k = c_k π_k with
        // c_k = (2k)!/(2^k k!²).
        let basis = Basis::new(Family::Legendre, 6, Normalization::Monic).unwrap();
        let f = |n: usize| factorial(n as u64);
        let lead = |k: usize| f(2 * k) / (2f64.powi(k as i32) * f(k) * f(k));
        for i in 0..=6 {
            for j in 0..=6 {
                for k in 0..=6 {
                    let sum = i + j + k;
                    let s = sum / 2;
                    let exact = if sum % 2 == 0 && s >= i && s >= j && s >= k {
                        let r = f(s) / (f(s - i) * f(s - j) * f(s - k));
                        f(2 * s - 2 * i) * f(2 * s - 2 * j) * f(2 * s - 2 * k) / f(2 * s + 1)
                            * r
                            * r
                    } else {
                        0.0
                    };
                    let e = basis.triple_product(i, j, k) * lead(i) * lead(j) * lead(k);
                    assert!((e - exact).abs() < 1e-13, "({i},{j},{k}): {e} vs {exact}");
                }
            }
        }
    }

    #[test]
    fn first_galerkin_operator_is_the_recurrence() {
        // ξ π_j = π_{j+1} + a_j π_j + b_j π_{j−1}, so for the monic basis
        // G_1[k, j] = 1 (k = j+1), a_j (k = j), b_j (k = j−1).
        for family in all_families() {
            let basis = Basis::new(family, 6, Normalization::Monic).unwrap();
            let g = basis.galerkin_operator(1).unwrap();
            for k in 0..=6 {
                for j in 0..=6 {
                    let expected = if k == j + 1 {
                        1.0
                    } else if k == j {
                        family.recurrence(j).0
                    } else if k + 1 == j {
                        family.recurrence(j).1
                    } else {
                        0.0
                    };
                    assert!(
                        (g[(k, j)] - expected).abs() < 1e-11 * expected.abs().max(1.0),
                        "{family:?} G1[{k},{j}] = {}",
                        g[(k, j)]
                    );
                }
            }
            let g0 = basis.galerkin_operator(0).unwrap();
            assert!((g0 - Matrix::identity(7, 7)).amax() < 1e-12);
        }
    }

    #[test]
    fn uncached_galerkin_operators_agree_with_products_of_the_recurrence() {
        // ⟨ξ^d φ_j φ_k⟩ for d beyond the cache equals the same quantity
        // obtained by applying the (untruncated) recurrence d times to φ_j.
        let p = 2;
        let basis = Basis::new(Family::Hermite, p, Normalization::Monic).unwrap();
        let d = 2 * p + 3;
        let g = basis.galerkin_operator(d).unwrap();
        // Untruncated multiplication by ξ in He coefficients of order ≤ p + d.
        let big = p + d;
        for j in 0..=p {
            let mut c = vec![0.0; big + 1];
            c[j] = 1.0;
            for _ in 0..d {
                let mut next = vec![0.0; big + 1];
                for (m, cm) in c.iter().enumerate() {
                    if *cm == 0.0 {
                        continue;
                    }
                    if m < big {
                        next[m + 1] += cm;
                    }
                    if m > 0 {
                        next[m - 1] += cm * m as f64;
                    }
                }
                c = next;
            }
            for k in 0..=p {
                assert!(
                    (g[(k, j)] - c[k]).abs() < 1e-9 * c[k].abs().max(1.0),
                    "G[{k},{j}]"
                );
            }
        }
    }

    #[test]
    fn projection_and_product_follow_eq_5_24() {
        let basis = Basis::new(Family::Legendre, 6, Normalization::Orthonormal).unwrap();
        // 5 nodes project exactly up to degree 2·5 − 1 − p = 3.
        let a = basis.project(|x| 1.0 + 2.0 * x, 5).unwrap();
        let b = basis.project(|x| x * x - 0.5 * x, 5).unwrap();
        let c = basis.product(&a, &b).unwrap();
        let exact = basis
            .project(|x| (1.0 + 2.0 * x) * (x * x - 0.5 * x), 5)
            .unwrap();
        for (ci, ei) in c.iter().zip(&exact) {
            assert!((ci - ei).abs() < 1e-13, "{c:?} vs {exact:?}");
        }
        assert!(basis.product(&a[..3], &b).is_err());
    }

    #[test]
    fn basis_round_trips_through_serde() {
        let basis = Basis::new(
            Family::Jacobi {
                alpha: 1.0,
                beta: 2.0,
            },
            4,
            Normalization::Monic,
        )
        .unwrap();
        let json = serde_json::to_string(&basis).unwrap();
        let back: Basis = serde_json::from_str(&json).unwrap();
        assert_eq!(back, basis);
        assert!(serde_json::from_str::<Basis>(
            r#"{"family":{"name":"laguerre","alpha":-2.0},"order":3,"normalization":"monic"}"#
        )
        .is_err());
    }
}
