//! Eq 7-20: polynomial-chaos coefficients of a physical state from its moments.
//!
//! A state expanded to order p in the probabilists' Hermite basis (monic He_k,
//! ⟨He_k²⟩ = k!), v = Σ_k c_k He_k(ξ) with ξ ~ N(0, 1), has moments
//! E[v^j] = E[(Σ c_k He_k(ξ))^j]. Matching the first K moments of a target
//! distribution gives K equations; with K = p + 1 unknowns (Eq 7-20's "four
//! equations and four unknowns" for p = 3) the system is square. The same
//! machinery fitted with p = 3 to (mean, variance, skewness, kurtosis) is
//! Fleishman's power-normal transform, used by the higher-moment reconstruction.
//!
//! Solved in standardized form (v = mean + σ·Σ d_k He_k): d_0 = 0, and
//! Levenberg–Marquardt on the standardized central moments 2..K, the
//! expectations by Gauss–Hermite quadrature exact for the polynomial degrees
//! involved. Not every moment set is reachable by a degree-p polynomial of a
//! Gaussian (e.g. a uniform-like truncated normal has excess kurtosis −1.2,
//! below the cubic's reach of about −1.15), so the result reports the moments
//! actually achieved instead of claiming Eq 7-20's "exact calculation".

use super::normal::gauss_hermite;
use super::ProbabilityError;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Convergence threshold on the standardized moment residual.
const EXACT_TOLERANCE: f64 = 1e-10;
const MAX_ITERATIONS: usize = 200;

/// Result of Eq 7-20 for one state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HermiteMomentMatch {
    /// c_0..c_{n_terms−1}: v = Σ c_k He_k(ξ).
    pub coefficients: Vec<f64>,
    /// Standardized central moments E[((v − mean)/σ)^k], k = 3..=K, achieved.
    pub achieved_standardized_moments: Vec<f64>,
    /// Largest |achieved − target| over the standardized moments 3..=K.
    pub max_standardized_error: f64,
    /// Whether the match is exact to 1e-10 (otherwise a least-squares best fit).
    pub exact: bool,
}

/// Eq 7-20: coefficients of an `n_terms`-term Hermite expansion matching the
/// mean and the central moments μ_2..μ_K (`central_moments[0]` is μ_2), with
/// K = 1 + central_moments.len() ≤ n_terms. Coefficients above K−1 are zero.
///
/// ξ → −ξ leaves all moments unchanged and flips the odd coefficients; the
/// solution with c_1 of the sign of `germ_covariance` (the state's covariance
/// with ξ, when known) is returned, c_1 ≥ 0 otherwise.
pub fn match_hermite_coefficients(
    mean: f64,
    central_moments: &[f64],
    n_terms: usize,
    germ_covariance: Option<f64>,
) -> Result<HermiteMomentMatch, ProbabilityError> {
    let k_max = 1 + central_moments.len();
    if central_moments.is_empty() || k_max > n_terms {
        return Err(ProbabilityError::MomentMatch(format!(
            "{} moments for {n_terms} coefficients: expected 2 ≤ K ≤ n_terms",
            k_max
        )));
    }
    let variance = central_moments[0];
    if variance.is_nan() || variance < 0.0 || !mean.is_finite() {
        return Err(ProbabilityError::MomentMatch(format!(
            "mean {mean}, variance {variance}: expected finite mean and variance ≥ 0"
        )));
    }
    let sd = variance.sqrt();
    let mut coefficients = vec![0.0; n_terms];
    coefficients[0] = mean;
    if sd == 0.0 {
        return Ok(HermiteMomentMatch {
            coefficients,
            achieved_standardized_moments: vec![0.0; k_max - 2],
            max_standardized_error: 0.0,
            exact: true,
        });
    }
    let targets: Vec<f64> = central_moments[1..]
        .iter()
        .enumerate()
        .map(|(i, m)| m / sd.powi(i as i32 + 3))
        .collect();
    let n_unknowns = k_max - 1; // d_1..d_{K−1}
    let quadrature = HermiteQuadrature::new(n_unknowns, k_max);
    let (d, residual) = standardized_fit(&quadrature, &targets, n_unknowns);
    let flip = match germ_covariance {
        Some(c) if c != 0.0 => (d[0] < 0.0) != (c < 0.0),
        _ => d[0] < 0.0,
    };
    for (k, dk) in d.iter().enumerate() {
        let sign = if flip && k % 2 == 0 { -1.0 } else { 1.0 };
        coefficients[k + 1] = sd * sign * dk;
    }
    let achieved = quadrature.standardized_moments(&d);
    let max_err = residual.iter().skip(1).fold(0.0_f64, |m, r| m.max(r.abs()));
    let variance_err = residual[0].abs();
    Ok(HermiteMomentMatch {
        coefficients,
        achieved_standardized_moments: achieved[1..].to_vec(),
        max_standardized_error: max_err.max(variance_err),
        exact: max_err.max(variance_err) < EXACT_TOLERANCE,
    })
}

/// Levenberg–Marquardt from d = (1, 0, …) on the standardized moment
/// residual: the standardized coefficients d_1..d_{K−1} and their residual.
fn standardized_fit(
    quadrature: &HermiteQuadrature,
    targets: &[f64],
    n_unknowns: usize,
) -> (DVector<f64>, DVector<f64>) {
    let mut d = DVector::<f64>::zeros(n_unknowns);
    d[0] = 1.0;
    let mut residual = quadrature.residual(&d, targets);
    let mut lambda = 1e-3;
    for _ in 0..MAX_ITERATIONS {
        if residual.amax() < EXACT_TOLERANCE * 1e-2 {
            break;
        }
        let jac = quadrature.jacobian(&d);
        let jtj = jac.transpose() * &jac;
        let jtr = jac.transpose() * &residual;
        let mut improved = false;
        for _ in 0..30 {
            let damped =
                &jtj + DMatrix::from_diagonal(&jtj.diagonal().map(|v| lambda * v.max(1e-12)));
            let Some(step) = damped.lu().solve(&jtr) else {
                lambda *= 10.0;
                continue;
            };
            let trial = &d - step;
            let trial_residual = quadrature.residual(&trial, targets);
            if trial_residual.norm() < residual.norm() {
                d = trial;
                residual = trial_residual;
                lambda = (lambda * 0.3).max(1e-12);
                improved = true;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    (d, residual)
}

/// Values He_0(x)..He_n(x) (He_{k+1} = x He_k − k He_{k−1}).
pub fn hermite_values(x: f64, n: usize) -> Vec<f64> {
    let mut he = vec![1.0; n + 1];
    if n >= 1 {
        he[1] = x;
    }
    for k in 1..n {
        he[k + 1] = x * he[k] - k as f64 * he[k - 1];
    }
    he
}

/// Converts Σ_k c_k He_k(x) to monomial coefficients Σ_k a_k x^k.
pub fn hermite_to_monomial(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    // Monomial coefficients of He_k by the recurrence.
    let mut prev = vec![0.0; n];
    let mut cur = vec![0.0; n];
    let mut out = vec![0.0; n];
    if n == 0 {
        return out;
    }
    cur[0] = 1.0;
    for (k, ck) in c.iter().enumerate() {
        for (o, h) in out.iter_mut().zip(&cur) {
            *o += ck * h;
        }
        let mut next = vec![0.0; n];
        for i in 0..n {
            if i + 1 < n {
                next[i + 1] += cur[i];
            }
            next[i] -= k as f64 * prev[i];
        }
        prev = std::mem::replace(&mut cur, next);
    }
    out
}

/// Gauss–Hermite evaluation of the moments of Q(ξ) = Σ_{k≥1} d_k He_k(ξ).
struct HermiteQuadrature {
    nodes: Vec<f64>,
    weights: Vec<f64>,
    /// He_1..He_n at every node.
    he: Vec<Vec<f64>>,
    k_max: usize,
}

impl HermiteQuadrature {
    fn new(n_unknowns: usize, k_max: usize) -> Self {
        // E[Q^{k−1} He_i] has degree ≤ n_unknowns·k_max: exact with that/2 + 1 nodes.
        let n_nodes = (n_unknowns * k_max) / 2 + 2;
        let (nodes, weights) = gauss_hermite(n_nodes);
        let he = nodes
            .iter()
            .map(|&x| hermite_values(x, n_unknowns)[1..].to_vec())
            .collect();
        Self {
            nodes,
            weights,
            he,
            k_max,
        }
    }

    fn q_at(&self, d: &DVector<f64>) -> Vec<f64> {
        self.he
            .iter()
            .map(|h| h.iter().zip(d.iter()).map(|(a, b)| a * b).sum())
            .collect()
    }

    /// E[Q^k], k = 2..=K.
    fn standardized_moments(&self, d: &DVector<f64>) -> Vec<f64> {
        let q = self.q_at(d);
        (2..=self.k_max)
            .map(|k| {
                q.iter()
                    .zip(&self.weights)
                    .map(|(v, w)| w * v.powi(k as i32))
                    .sum()
            })
            .collect()
    }

    /// [E[Q²] − 1, E[Q³] − t_3, …].
    fn residual(&self, d: &DVector<f64>, targets: &[f64]) -> DVector<f64> {
        let m = self.standardized_moments(d);
        DVector::from_iterator(
            m.len(),
            m.iter()
                .enumerate()
                .map(|(i, v)| v - if i == 0 { 1.0 } else { targets[i - 1] }),
        )
    }

    /// ∂E[Q^k]/∂d_i = k·E[Q^{k−1} He_i].
    fn jacobian(&self, d: &DVector<f64>) -> DMatrix<f64> {
        let q = self.q_at(d);
        let n = d.len();
        DMatrix::from_fn(self.k_max - 1, n, |row, i| {
            let k = row + 2;
            (0..self.nodes.len())
                .map(|node| {
                    self.weights[node] * k as f64 * q[node].powi(k as i32 - 1) * self.he[node][i]
                })
                .sum()
        })
    }
}
