//! Response-surface term algebra: coded factors, polynomial terms, model matrices and
//! the exact transformation between natural-unit and coded coefficients.

use super::RegressionError;
use crate::linsys::Matrix;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One experimental factor with its response-surface coding z = (x − center)/half_range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Factor {
    /// Short key used in term names (`a`, `L`, `ad`, … as in `a*L`, `I^2`).
    pub key: String,
    /// Coding centre c (natural units).
    pub center: f64,
    /// Coding half-range h (natural units), so that x = c ± h codes to ±1.
    pub half_range: f64,
}

impl Factor {
    /// Factor with an explicit coding; the half-range must be finite and positive.
    pub fn new(key: &str, center: f64, half_range: f64) -> Result<Self, RegressionError> {
        if !(half_range.is_finite() && half_range > 0.0) {
            return Err(RegressionError::InvalidHalfRange {
                key: key.to_owned(),
                half_range,
            });
        }
        Ok(Self {
            key: key.to_owned(),
            center,
            half_range,
        })
    }

    /// Standard coding on the extremes of the tested values: c = (min + max)/2 and
    /// h = (max − min)/2, so the lowest level codes to −1 and the highest to +1 whatever
    /// the middle level is (a middle level off-centre, like I = 2.71 % between 0.89 % and
    /// 3.85 %, codes to a value other than 0).
    pub fn from_extremes(key: &str, values: &[f64]) -> Result<Self, RegressionError> {
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if max.partial_cmp(&min) != Some(std::cmp::Ordering::Greater) {
            return Err(RegressionError::DegenerateFactor {
                key: key.to_owned(),
                value: min,
            });
        }
        Self::new(key, 0.5 * (min + max), 0.5 * (max - min))
    }

    /// Coded value z = (x − c)/h.
    pub fn code(&self, natural: f64) -> f64 {
        (natural - self.center) / self.half_range
    }

    /// Natural value x = c + h·z.
    pub fn decode(&self, coded: f64) -> f64 {
        self.center + self.half_range * coded
    }
}

/// A monomial in the factors: the intercept (no factor), a main effect `x`, a two-factor
/// interaction `x*y` or a square `x^2` (any degree is representable).
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Term {
    /// Factor indices of the monomial, sorted, repeated for powers.
    factors: Vec<usize>,
}

impl Term {
    /// The constant term.
    pub fn intercept() -> Self {
        Self { factors: vec![] }
    }

    /// Monomial Π x_i over the given factor indices (order irrelevant, repeats are powers).
    pub fn product(factors: &[usize]) -> Self {
        let mut factors = factors.to_vec();
        factors.sort_unstable();
        Self { factors }
    }

    /// Total degree (0 for the intercept, 1 for a main effect, 2 for interactions and squares).
    pub fn degree(&self) -> usize {
        self.factors.len()
    }

    /// Sorted factor indices, repeated for powers.
    pub fn factor_indices(&self) -> &[usize] {
        &self.factors
    }

    /// Power of factor `index` in the monomial.
    pub fn power_of(&self, index: usize) -> usize {
        self.factors.iter().filter(|&&i| i == index).count()
    }

    fn value(&self, point: &[f64]) -> f64 {
        self.factors.iter().map(|&i| point[i]).product()
    }
}

/// Units of a model matrix or of a coefficient vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Units {
    /// Factors in their physical units (deg, deg/s, %).
    Natural,
    /// Factors coded to z = (x − c)/h.
    Coded,
}

/// A set of coded factors over which polynomial response-surface models are built.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseSurface {
    factors: Vec<Factor>,
}

impl ResponseSurface {
    /// Response surface over `factors` (keys must be unique).
    pub fn new(factors: Vec<Factor>) -> Result<Self, RegressionError> {
        for (i, f) in factors.iter().enumerate() {
            if factors[..i].iter().any(|g| g.key == f.key) {
                return Err(RegressionError::DuplicateFactor { key: f.key.clone() });
            }
        }
        Ok(Self { factors })
    }

    /// The factors, in model order.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// Index of the factor with key `key`.
    pub fn factor_index(&self, key: &str) -> Option<usize> {
        self.factors.iter().position(|f| f.key == key)
    }

    /// The full quadratic model (Eq 4-16…4-18): intercept, the main effects in factor
    /// order, the two-factor interactions x_i·x_j (i < j, lexicographic) and the squares.
    /// For k factors this is 1 + k + k(k−1)/2 + k terms (21 for k = 5).
    pub fn full_quadratic_terms(&self) -> Vec<Term> {
        let k = self.factors.len();
        let mut terms = vec![Term::intercept()];
        terms.extend((0..k).map(|i| Term::product(&[i])));
        terms.extend((0..k).flat_map(|i| (i + 1..k).map(move |j| Term::product(&[i, j]))));
        terms.extend((0..k).map(|i| Term::product(&[i, i])));
        terms
    }

    /// Name of a term: `1`, `a`, `a*L`, `I^2` (factors in model order, powers as `^p`).
    pub fn term_key(&self, term: &Term) -> String {
        if term.factors.is_empty() {
            return "1".to_owned();
        }
        let mut parts = Vec::new();
        let mut rest = term.factors.as_slice();
        while let Some(&first) = rest.first() {
            let power = rest.iter().take_while(|&&i| i == first).count();
            let key = &self.factors[first].key;
            parts.push(if power == 1 {
                key.clone()
            } else {
                format!("{key}^{power}")
            });
            rest = &rest[power..];
        }
        parts.join("*")
    }

    /// Parse a term name produced by [`Self::term_key`] (factor order in the name is free).
    pub fn parse_term(&self, key: &str) -> Result<Term, RegressionError> {
        let unknown = || RegressionError::UnknownTerm {
            key: key.to_owned(),
            known: self.factors.iter().map(|f| f.key.clone()).collect(),
        };
        if key.trim() == "1" {
            return Ok(Term::intercept());
        }
        let mut factors = Vec::new();
        for part in key.split('*') {
            let (name, power) = match part.trim().split_once('^') {
                Some((name, power)) => (name, power.parse::<usize>().map_err(|_| unknown())?),
                None => (part.trim(), 1),
            };
            let index = self.factor_index(name).ok_or_else(unknown)?;
            factors.extend(std::iter::repeat_n(index, power));
        }
        Ok(Term::product(&factors))
    }

    /// Model matrix: one row per point (rows of `natural_points`, factor values in natural
    /// units, columns in factor order), one column per term, evaluated in `units`.
    pub fn model_matrix(
        &self,
        natural_points: &Matrix,
        terms: &[Term],
        units: Units,
    ) -> Result<Matrix, RegressionError> {
        if natural_points.ncols() != self.factors.len() {
            return Err(RegressionError::LengthMismatch {
                what: "factor (columns of the point matrix)",
                expected: self.factors.len(),
                got: natural_points.ncols(),
            });
        }
        let points: Vec<Vec<f64>> = natural_points
            .row_iter()
            .map(|row| {
                row.iter()
                    .zip(&self.factors)
                    .map(|(&x, f)| match units {
                        Units::Natural => x,
                        Units::Coded => f.code(x),
                    })
                    .collect()
            })
            .collect();
        Ok(Matrix::from_fn(points.len(), terms.len(), |i, j| {
            terms[j].value(&points[i])
        }))
    }

    /// The exact linear map between natural and coded coefficients of a model with the
    /// given terms (Sec 4.2.3: the coded table is "scaled" from the natural one).
    pub fn coding_transform(&self, terms: &[Term]) -> Result<CodingTransform, RegressionError> {
        CodingTransform::new(self, terms)
    }

    /// Polynomial in one factor obtained by fixing all the others: for the natural model
    /// y = Σ b_t·t(x), returns p with y = Σ_k p[k]·x_free^k at x_j = `natural_point[j]`
    /// (j ≠ free; the free entry is ignored). Exact: each monomial contributes
    /// b_t·Π_{j≠free} x_j to the power of x_free it carries.
    pub fn section_polynomial(
        &self,
        terms: &[Term],
        natural_coefficients: &[f64],
        free_factor: usize,
        natural_point: &[f64],
    ) -> Result<Vec<f64>, RegressionError> {
        check_length(
            "coefficient (one per term)",
            terms.len(),
            natural_coefficients.len(),
        )?;
        check_length("factor", self.factors.len(), natural_point.len())?;
        let degree = terms
            .iter()
            .map(|t| t.power_of(free_factor))
            .max()
            .unwrap_or(0);
        let mut polynomial = vec![0.0; degree + 1];
        for (term, b) in terms.iter().zip(natural_coefficients) {
            let fixed: f64 = term
                .factors
                .iter()
                .filter(|&&i| i != free_factor)
                .map(|&i| natural_point[i])
                .product();
            polynomial[term.power_of(free_factor)] += b * fixed;
        }
        Ok(polynomial)
    }
}

fn check_length(what: &'static str, expected: usize, got: usize) -> Result<(), RegressionError> {
    if expected == got {
        Ok(())
    } else {
        Err(RegressionError::LengthMismatch {
            what,
            expected,
            got,
        })
    }
}

/// Linear map a = T·b from natural coefficients b to coded coefficients a of one model.
///
/// Substituting x_i = c_i + h_i·z_i into a natural monomial Π x_i and expanding gives a
/// sum of coded monomials over the sub-multisets of its factors, each with weight
/// Π_{kept} h_i · Π_{dropped} c_i. For the quadratic model this is (Sec 4.2.3):
/// a0 = b0 + Σ b_i c_i + Σ_{i<j} b_ij c_i c_j + Σ b_ii c_i²,
/// a_i = h_i (b_i + 2 b_ii c_i + Σ_{j≠i} b_ij c_j), a_ij = h_i h_j b_ij, a_ii = h_i² b_ii.
/// T is triangular in the degree (a monomial only feeds monomials of lower degree), so
/// the inverse map is an exact back-substitution from the highest degree down.
#[derive(Debug, Clone, PartialEq)]
pub struct CodingTransform {
    terms: Vec<Term>,
    matrix: Matrix,
}

impl CodingTransform {
    fn new(surface: &ResponseSurface, terms: &[Term]) -> Result<Self, RegressionError> {
        let position: BTreeMap<&Term, usize> =
            terms.iter().enumerate().map(|(i, t)| (t, i)).collect();
        let mut matrix = Matrix::zeros(terms.len(), terms.len());
        for (column, term) in terms.iter().enumerate() {
            for (monomial, weight) in expand_in_coded_units(surface, term) {
                if weight == 0.0 {
                    continue;
                }
                let row =
                    *position
                        .get(&monomial)
                        .ok_or_else(|| RegressionError::TermSetNotClosed {
                            term: surface.term_key(term),
                            missing: surface.term_key(&monomial),
                        })?;
                matrix[(row, column)] += weight;
            }
        }
        Ok(Self {
            terms: terms.to_vec(),
            matrix,
        })
    }

    /// The terms, in coefficient order.
    pub fn terms(&self) -> &[Term] {
        &self.terms
    }

    /// T with coded = T·natural.
    pub fn matrix(&self) -> &Matrix {
        &self.matrix
    }

    /// Coded coefficients of the model whose natural coefficients are `natural`.
    pub fn to_coded(&self, natural: &[f64]) -> Result<Vec<f64>, RegressionError> {
        check_length(
            "coefficient (one per term)",
            self.terms.len(),
            natural.len(),
        )?;
        Ok((0..self.terms.len())
            .map(|i| {
                (0..self.terms.len())
                    .map(|j| self.matrix[(i, j)] * natural[j])
                    .sum()
            })
            .collect())
    }

    /// Natural coefficients of the model whose coded coefficients are `coded` (exact
    /// back-substitution, highest degree first).
    pub fn to_natural(&self, coded: &[f64]) -> Result<Vec<f64>, RegressionError> {
        let n = self.terms.len();
        check_length("coefficient (one per term)", n, coded.len())?;
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| std::cmp::Reverse(self.terms[i].degree()));
        let mut natural = vec![0.0; n];
        for &row in &order {
            let higher: f64 = (0..n)
                .filter(|&j| j != row)
                .map(|j| self.matrix[(row, j)] * natural[j])
                .sum();
            natural[row] = (coded[row] - higher) / self.matrix[(row, row)];
        }
        Ok(natural)
    }

    /// Covariance of the natural coefficients, T⁻¹·Σ·T⁻ᵀ, from that of the coded ones.
    pub fn covariance_to_natural(
        &self,
        coded_covariance: &Matrix,
    ) -> Result<Matrix, RegressionError> {
        let n = self.terms.len();
        check_length("row of the covariance", n, coded_covariance.nrows())?;
        let mut inverse = Matrix::zeros(n, n);
        for j in 0..n {
            let mut unit = vec![0.0; n];
            unit[j] = 1.0;
            let column = self.to_natural(&unit)?;
            inverse.set_column(j, &crate::linsys::Vector::from_vec(column));
        }
        Ok(&inverse * coded_covariance * inverse.transpose())
    }
}

/// Coded monomials (with weights) of the natural monomial `term`: the expansion of
/// Π_{i ∈ term} (c_i + h_i z_i) over the subsets of its factor positions.
fn expand_in_coded_units(surface: &ResponseSurface, term: &Term) -> BTreeMap<Term, f64> {
    let factors = &term.factors;
    let mut expansion = BTreeMap::new();
    for mask in 0..(1usize << factors.len()) {
        let mut kept = Vec::new();
        let mut weight = 1.0;
        for (position, &index) in factors.iter().enumerate() {
            let factor = &surface.factors[index];
            if mask & (1 << position) != 0 {
                kept.push(index);
                weight *= factor.half_range;
            } else {
                weight *= factor.center;
            }
        }
        *expansion.entry(Term::product(&kept)).or_insert(0.0) += weight;
    }
    expansion
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The dynamic-test coding of the sweep family (Sec 4.2.2 levels, coded on extremes).
    fn sweep_surface() -> ResponseSurface {
        ResponseSurface::new(vec![
            Factor::from_extremes("a", &[-10.0, 10.0]).unwrap(),
            Factor::from_extremes("L", &[0.0, 30.0]).unwrap(),
            Factor::from_extremes("ad", &[0.0, 20.0]).unwrap(),
            Factor::from_extremes("td", &[-20.0, 0.0]).unwrap(),
            Factor::from_extremes("I", &[0.89, 2.71, 3.85]).unwrap(),
        ])
        .unwrap()
    }

    #[test]
    fn coding_on_extremes() {
        let i = Factor::from_extremes("I", &[0.89, 2.71, 3.85]).unwrap();
        assert!((i.center - 2.37).abs() < 1e-12 && (i.half_range - 1.48).abs() < 1e-12);
        assert!((i.code(2.71) - 0.34 / 1.48).abs() < 1e-12);
        assert!((i.decode(i.code(3.3)) - 3.3).abs() < 1e-12);
        assert!(matches!(
            Factor::from_extremes("G", &[5.0, 5.0]),
            Err(RegressionError::DegenerateFactor { .. })
        ));
    }

    #[test]
    fn full_quadratic_terms_and_keys_round_trip() {
        let s = sweep_surface();
        let terms = s.full_quadratic_terms();
        assert_eq!(terms.len(), 21);
        let keys: Vec<String> = terms.iter().map(|t| s.term_key(t)).collect();
        assert_eq!(&keys[..7], &["1", "a", "L", "ad", "td", "I", "a*L"]);
        assert_eq!(keys[15], "td*I");
        assert_eq!(keys[20], "I^2");
        for (t, k) in terms.iter().zip(&keys) {
            assert_eq!(&s.parse_term(k).unwrap(), t);
        }
        assert_eq!(s.parse_term("I*td").unwrap(), s.parse_term("td*I").unwrap());
        assert!(s.parse_term("a*G").is_err());
    }

    #[test]
    fn worked_example_of_the_linear_shift() {
        // Coded CL_α of the sweep model: 10·(b_a + 15·b_aL + 10·b_a,ad − 10·b_a,td).
        let s = sweep_surface();
        let keys = ["1", "a", "L", "a*L", "a*ad", "a*td", "ad", "td", "I"];
        let terms: Vec<Term> = keys.iter().map(|k| s.parse_term(k).unwrap()).collect();
        let b = [
            0.0, 7.23e-2, 0.0, -3.06e-4, -5.85e-5, 4.44e-4, 0.0, 0.0, 0.0,
        ];
        let a = s.coding_transform(&terms).unwrap().to_coded(&b).unwrap();
        let expected = 10.0 * (7.23e-2 + 15.0 * -3.06e-4 + 10.0 * -5.85e-5 - 10.0 * 4.44e-4);
        assert!((a[1] - expected).abs() < 1e-15);
        assert!((a[3] - 150.0 * -3.06e-4).abs() < 1e-15);
    }

    #[test]
    fn coded_natural_round_trip_on_random_coefficients() {
        let s = sweep_surface();
        let terms = s.full_quadratic_terms();
        let transform = s.coding_transform(&terms).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for _ in 0..20 {
            let natural: Vec<f64> = (0..terms.len())
                .map(|_| rng.random_range(-1.0..1.0))
                .collect();
            let coded = transform.to_coded(&natural).unwrap();
            let back = transform.to_natural(&coded).unwrap();
            for (x, y) in natural.iter().zip(&back) {
                assert!((x - y).abs() < 1e-12, "{x} vs {y}");
            }
            // Both coefficient vectors describe the same function at random points.
            let points = Matrix::from_fn(5, 5, |_, j| {
                let f = &s.factors()[j];
                f.decode(rng.random_range(-1.5..1.5))
            });
            let yn = s.model_matrix(&points, &terms, Units::Natural).unwrap()
                * crate::linsys::Vector::from_vec(natural.clone());
            let yc = s.model_matrix(&points, &terms, Units::Coded).unwrap()
                * crate::linsys::Vector::from_vec(coded);
            assert!((yn - yc).amax() < 1e-9);
        }
    }

    #[test]
    fn non_hierarchical_term_sets_are_rejected() {
        let s = sweep_surface();
        // L*I expands into L (c_I ≠ 0); without L the coded model cannot represent it.
        let terms: Vec<Term> = ["1", "I", "L*I"]
            .iter()
            .map(|k| s.parse_term(k).unwrap())
            .collect();
        assert_eq!(
            s.coding_transform(&terms),
            Err(RegressionError::TermSetNotClosed {
                term: "L*I".into(),
                missing: "L".into()
            })
        );
        // α is centred at 0, so a*ad does not need ad.
        let terms: Vec<Term> = ["1", "a", "a*ad"]
            .iter()
            .map(|k| s.parse_term(k).unwrap())
            .collect();
        assert!(s.coding_transform(&terms).is_ok());
    }

    #[test]
    fn section_polynomial_is_exact() {
        let s = sweep_surface();
        let terms = s.full_quadratic_terms();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let b: Vec<f64> = (0..terms.len())
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let point = [5.0, 30.0, 0.0, 0.0, 0.0];
        let p = s.section_polynomial(&terms, &b, 4, &point).unwrap();
        assert_eq!(p.len(), 3);
        for intensity in [0.0, 1.3, 4.9] {
            let mut x = point;
            x[4] = intensity;
            let direct: f64 = terms.iter().zip(&b).map(|(t, c)| c * t.value(&x)).sum();
            let poly = p[0] + p[1] * intensity + p[2] * intensity * intensity;
            assert!((direct - poly).abs() < 1e-12);
        }
    }
}
