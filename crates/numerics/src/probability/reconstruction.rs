//! Time series of state moments (what a PC simulation delivers) and the
//! reconstruction of a joint pdf from them at each time (Algorithm 7.2,
//! "Reconstruct pdf of g(x) and joint pdfs of g(x) and physical states").
//!
//! Every reconstruction is written as a latent Gaussian copula: the standardized
//! variable (v − mean)/σ = h(z) with z ~ N(0, R) and h increasing.
//!
//! - [`Reconstruction::Gaussian`] (the dissertation's two-moment pdf): h(z) = z and
//!   R the correlation matrix, i.e. v ~ N(mean, Σ).
//! - [`Reconstruction::PowerNormal`] (higher-moment option): h is the cubic
//!   Hermite polynomial matching mean, variance, skewness and kurtosis
//!   (Fleishman's power method, solved with the Eq 7-20 machinery), kept only
//!   where the moments support it: the fit is exact and h is strictly increasing;
//!   elsewhere the variable falls back to h(z) = z and is listed in `fallbacks`.
//!   Variables whose higher moments are not given (NaN) keep h(z) = z.
//!   R is the latent correlation that reproduces each Pearson correlation exactly
//!   (Vale & Maurelli 1983: for h_j = Σ a_k He_k, Cov = Σ_k k!·a_jk·a_lk·ρ^k),
//!   projected onto the nearest correlation matrix by eigenvalue clipping.

use super::matching::{hermite_to_monomial, match_hermite_coefficients};
use super::ProbabilityError;
use crate::linsys::{serde_matrix, Matrix};
use serde::{Deserialize, Serialize};

/// Relative threshold below which a standard deviation counts as zero.
const DETERMINISTIC_SD: f64 = 1e-12;

/// How the pdf is rebuilt from the moments at each time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Reconstruction {
    /// Two moments, joint Gaussian (the dissertation's choice).
    #[default]
    Gaussian,
    /// Four marginal moments (power-normal marginals) with a Gaussian copula.
    PowerNormal,
}

/// Moments of a set of variables at a sequence of times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentTrajectory {
    /// Variable names, e.g. `x_E`, `y_E`, `phi`, the other states, and the germ.
    pub variables: Vec<String>,
    pub times_s: Vec<f64>,
    /// Mean vector at each time.
    pub means: Vec<Vec<f64>>,
    /// Covariance matrix at each time.
    #[serde(with = "serde_matrix::list")]
    pub covariances: Vec<Matrix>,
    /// Skewness of each variable at each time (needed for `PowerNormal`;
    /// NaN: not given, the variable keeps a Gaussian marginal).
    #[serde(default)]
    pub skewness: Option<Vec<Vec<f64>>>,
    /// Excess kurtosis of each variable at each time (needed for
    /// `PowerNormal`; NaN: not given).
    #[serde(default)]
    pub excess_kurtosis: Option<Vec<Vec<f64>>>,
}

impl MomentTrajectory {
    /// Checks lengths and shapes, increasing times and symmetric covariances.
    pub fn validate(&self) -> Result<(), ProbabilityError> {
        let (n, nt) = (self.variables.len(), self.times_s.len());
        let bad = |what: String| Err(ProbabilityError::Trajectory(what));
        if nt < 2 {
            return bad(format!("{nt} times: expected at least 2"));
        }
        if let Some(w) = self.times_s.windows(2).find(|w| w[1] <= w[0]) {
            return bad(format!("times must increase, found {} then {}", w[0], w[1]));
        }
        if self.means.len() != nt || self.covariances.len() != nt {
            return bad(format!(
                "{} means and {} covariances for {nt} times",
                self.means.len(),
                self.covariances.len()
            ));
        }
        for (k, (m, c)) in self.means.iter().zip(&self.covariances).enumerate() {
            if m.len() != n || c.shape() != (n, n) {
                return bad(format!(
                    "time index {k}: mean or covariance does not match {n} variables"
                ));
            }
        }
        for (name, field) in [
            ("skewness", &self.skewness),
            ("excess_kurtosis", &self.excess_kurtosis),
        ] {
            if let Some(f) = field {
                if f.len() != nt || f.iter().any(|row| row.len() != n) {
                    return bad(format!("{name} must have {nt} rows of {n} values"));
                }
            }
        }
        Ok(())
    }

    /// A Gaussian description (no higher moments) from means and covariances,
    /// e.g. of exact linear propagation.
    pub fn gaussian(
        variables: Vec<String>,
        times_s: Vec<f64>,
        means: &[crate::linsys::Vector],
        covariances: Vec<Matrix>,
    ) -> Self {
        Self {
            variables,
            times_s,
            means: means.iter().map(|m| m.iter().copied().collect()).collect(),
            covariances,
            skewness: None,
            excess_kurtosis: None,
        }
    }

    /// The moments of the variables `names` only (in that order). Its
    /// reconstruction is the marginal of the full one: both build every pair's
    /// latent correlation from that pair alone (exactly so unless the
    /// power-normal latent correlation needed eigenvalue clipping).
    pub fn select(&self, names: &[&str]) -> Result<Self, ProbabilityError> {
        let idx: Vec<usize> = names
            .iter()
            .map(|n| self.index_of(n))
            .collect::<Result<_, _>>()?;
        let pick = |rows: &Vec<Vec<f64>>| -> Vec<Vec<f64>> {
            rows.iter()
                .map(|r| idx.iter().map(|&j| r[j]).collect())
                .collect()
        };
        Ok(Self {
            variables: names.iter().map(|n| (*n).to_owned()).collect(),
            times_s: self.times_s.clone(),
            means: pick(&self.means),
            covariances: self
                .covariances
                .iter()
                .map(|c| Matrix::from_fn(idx.len(), idx.len(), |a, b| c[(idx[a], idx[b])]))
                .collect(),
            skewness: self.skewness.as_ref().map(pick),
            excess_kurtosis: self.excess_kurtosis.as_ref().map(pick),
        })
    }

    /// Index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Result<usize, ProbabilityError> {
        self.variables
            .iter()
            .position(|v| v == name)
            .ok_or_else(|| ProbabilityError::UnknownVariable(name.to_owned()))
    }
}

/// The reconstructed joint distribution of all variables at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct ReconstructedState {
    pub time_s: f64,
    pub mean: Vec<f64>,
    /// σ_j; zero for deterministic variables.
    pub sd: Vec<f64>,
    /// Monomial coefficients of h_j (standardized value as a function of the latent z_j).
    pub transforms: Vec<Vec<f64>>,
    /// Latent correlation R.
    pub latent_correlation: Matrix,
    /// Variables that fell back to the Gaussian marginal.
    pub fallbacks: Vec<usize>,
}

impl ReconstructedState {
    pub fn is_deterministic(&self, j: usize) -> bool {
        self.sd[j] == 0.0
    }

    /// h_j(z).
    pub fn transform(&self, j: usize, z: f64) -> f64 {
        polynomial_value(&self.transforms[j], z)
    }

    /// h_j'(z).
    pub fn transform_slope(&self, j: usize, z: f64) -> f64 {
        let c = &self.transforms[j];
        (1..c.len())
            .rev()
            .fold(0.0, |acc, k| acc * z + k as f64 * c[k])
    }

    /// Latent z with h_j(z) = (value − mean_j)/σ_j (h_j is increasing; bisection
    /// safeguarded Newton). ±∞ maps to ±∞.
    pub fn latent_of(&self, j: usize, value: f64) -> f64 {
        if value.is_infinite() {
            return value;
        }
        let target = (value - self.mean[j]) / self.sd[j];
        if self.transforms[j].len() <= 2 {
            return target;
        }
        let (mut lo, mut hi) = (-1.0, 1.0);
        while self.transform(j, lo) > target {
            lo *= 2.0;
        }
        while self.transform(j, hi) < target {
            hi *= 2.0;
        }
        let mut z = 0.5 * (lo + hi);
        for _ in 0..200 {
            let f = self.transform(j, z) - target;
            if f > 0.0 {
                hi = z;
            } else {
                lo = z;
            }
            let slope = self.transform_slope(j, z);
            let newton = z - f / slope;
            z = if slope > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (hi - lo) < 1e-15 * (1.0 + z.abs()) || f.abs() < 1e-15 {
                break;
            }
        }
        z
    }
}

/// Reconstructs the joint distribution at every time of `trajectory`.
pub fn reconstruct(
    trajectory: &MomentTrajectory,
    method: Reconstruction,
) -> Result<Vec<ReconstructedState>, ProbabilityError> {
    trajectory.validate()?;
    (0..trajectory.times_s.len())
        .map(|k| reconstruct_at(trajectory, k, method))
        .collect()
}

pub(super) fn reconstruct_at(
    tr: &MomentTrajectory,
    k: usize,
    method: Reconstruction,
) -> Result<ReconstructedState, ProbabilityError> {
    let n = tr.variables.len();
    let cov = &tr.covariances[k];
    let mean = tr.means[k].clone();
    let sd: Vec<f64> = (0..n)
        .map(|j| {
            let s = cov[(j, j)].max(0.0).sqrt();
            if s <= DETERMINISTIC_SD * (1.0 + mean[j].abs()) {
                0.0
            } else {
                s
            }
        })
        .collect();
    let identity = vec![0.0, 1.0];
    let mut transforms = vec![identity.clone(); n];
    let mut hermite = vec![vec![0.0, 1.0]; n];
    let mut fallbacks = Vec::new();
    if method == Reconstruction::PowerNormal {
        let (Some(skew), Some(kurt)) = (&tr.skewness, &tr.excess_kurtosis) else {
            return Err(ProbabilityError::Trajectory(
                "the power-normal reconstruction needs skewness and excess_kurtosis".into(),
            ));
        };
        let (skew, kurt) = (&skew[k], &kurt[k]);
        for j in (0..n).filter(|&j| sd[j] > 0.0) {
            let not_given = !(skew[j].is_finite() && kurt[j].is_finite());
            if not_given || (skew[j].abs() < 1e-9 && kurt[j].abs() < 1e-9) {
                continue;
            }
            let fit = match_hermite_coefficients(0.0, &[1.0, skew[j], kurt[j] + 3.0], 4, None)?;
            let mono = hermite_to_monomial(&fit.coefficients);
            if fit.exact && strictly_increasing_cubic(&mono) {
                transforms[j] = mono;
                hermite[j] = fit.coefficients;
            } else {
                fallbacks.push(j);
            }
        }
    }
    let mut r = Matrix::identity(n, n);
    for i in 0..n {
        for j in (i + 1)..n {
            if sd[i] > 0.0 && sd[j] > 0.0 {
                let pearson = (cov[(i, j)] / (sd[i] * sd[j])).clamp(-1.0, 1.0);
                let rho = latent_correlation(&hermite[i], &hermite[j], pearson);
                r[(i, j)] = rho;
                r[(j, i)] = rho;
            }
        }
    }
    Ok(ReconstructedState {
        time_s: tr.times_s[k],
        mean,
        sd,
        transforms,
        latent_correlation: nearest_correlation(r),
        fallbacks,
    })
}

/// h'(z) = a1 + 2a2 z + 3a3 z² > 0 for all z.
fn strictly_increasing_cubic(a: &[f64]) -> bool {
    let (a1, a2, a3) = (
        a[1],
        a.get(2).copied().unwrap_or(0.0),
        a.get(3).copied().unwrap_or(0.0),
    );
    if a3 == 0.0 {
        return a2 == 0.0 && a1 > 0.0;
    }
    a3 > 0.0 && 4.0 * a2 * a2 - 12.0 * a3 * a1 < 0.0
}

/// ρ with Σ_k k!·a_k·b_k·ρ^k = pearson (He coefficients a, b of unit-variance
/// transforms), by bisection; clamped to ±1 when out of reach.
fn latent_correlation(a: &[f64], b: &[f64], pearson: f64) -> f64 {
    let f = |rho: f64| {
        let mut fact = 1.0;
        let mut sum = 0.0;
        for k in 1..a.len().min(b.len()) {
            fact *= k as f64;
            sum += fact * a[k] * b[k] * rho.powi(k as i32);
        }
        sum - pearson
    };
    if a.len() == 2 && b.len() == 2 {
        return pearson;
    }
    let (mut lo, mut hi) = (-1.0, 1.0);
    let (flo, fhi) = (f(lo), f(hi));
    if flo >= 0.0 {
        return -1.0;
    }
    if fhi <= 0.0 {
        return 1.0;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Clips negative eigenvalues and rescales to a unit diagonal (a matrix that
/// is already positive definite, as every Gaussian one is, is returned as is
/// after a Cholesky test, without the eigen-decomposition).
fn nearest_correlation(r: Matrix) -> Matrix {
    if r.clone().cholesky().is_some() {
        return r;
    }
    let eig = r.clone().symmetric_eigen();
    if eig.eigenvalues.min() >= 0.0 {
        return r;
    }
    let clipped = eig.eigenvalues.map(|l| l.max(0.0));
    let m = &eig.eigenvectors * Matrix::from_diagonal(&clipped) * eig.eigenvectors.transpose();
    let d: Vec<f64> = (0..m.nrows())
        .map(|i| m[(i, i)].max(1e-300).sqrt())
        .collect();
    Matrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] / (d[i] * d[j]))
}

/// Σ_k c_k z^k by Horner's rule.
pub fn polynomial_value(c: &[f64], z: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, ck| acc * z + ck)
}
