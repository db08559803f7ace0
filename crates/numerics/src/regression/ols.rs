//! Ordinary least squares with standard errors, t statistics and two-sided p-values.

use super::RegressionError;
use crate::linsys::{Matrix, Vector};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, StudentsT};

/// Result of an ordinary least-squares fit y = X·b + e.
///
/// The statistics are the textbook ones (e.g. Montgomery, *Design and Analysis of
/// Experiments*): σ̂² = RSS/(n − k), Cov(b) = σ̂²·(XᵀX)⁻¹, t = b/SE and the two-sided
/// p-value of H₀: b = 0 from Student's t with n − k degrees of freedom.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OlsFit {
    /// Least-squares estimates, one per column of X.
    pub coefficients: Vec<f64>,
    /// Standard errors sqrt(diag(σ̂²·(XᵀX)⁻¹)).
    pub standard_errors: Vec<f64>,
    /// t statistics b/SE.
    pub t_values: Vec<f64>,
    /// Two-sided p-values 2·P(T > |t|), T ~ Student's t with `residual_dof` degrees of freedom.
    pub p_values: Vec<f64>,
    /// Coefficient covariance σ̂²·(XᵀX)⁻¹.
    #[serde(with = "crate::linsys::serde_matrix")]
    pub covariance: Matrix,
    /// Residuals y − X·b, one per observation.
    pub residuals: Vec<f64>,
    /// Residual sum of squares.
    pub residual_sum_of_squares: f64,
    /// Residual standard deviation σ̂ = sqrt(RSS/(n − k)).
    pub residual_sd: f64,
    /// Residual degrees of freedom n − k.
    pub residual_dof: usize,
    /// Coefficient of determination 1 − RSS/TSS (TSS about the mean of y: X is assumed to
    /// contain the constant in its column space).
    pub r_squared: f64,
    /// Adjusted coefficient of determination 1 − (1 − R²)(n − 1)/(n − k).
    pub adjusted_r_squared: f64,
    /// Number of observations n.
    pub observations: usize,
}

/// Fit y = X·b by least squares and compute the inference statistics.
///
/// Solved with a Householder QR factorization X = QR (no normal equations, so the
/// conditioning is that of X, not of XᵀX); (XᵀX)⁻¹ = R⁻¹R⁻ᵀ. The factorization is done
/// here rather than through `linfa-linear`, because that crate returns only the
/// estimates while every statistic needs R itself (its QR solution is used as an
/// independent cross-check in the tests).
pub fn fit_ols(x: &Matrix, y: &[f64]) -> Result<OlsFit, RegressionError> {
    let (n, k) = x.shape();
    if y.len() != n {
        return Err(RegressionError::DimensionMismatch {
            rows: n,
            len: y.len(),
        });
    }
    if n <= k {
        return Err(RegressionError::NoResidualDegreesOfFreedom {
            observations: n,
            terms: k,
        });
    }
    let qr = x.clone().qr();
    let r = qr.r();
    let largest_pivot = r.diagonal().amax();
    let tolerance = largest_pivot * n as f64 * f64::EPSILON;
    if let Some(column) = (0..k).find(|&i| r[(i, i)].abs() <= tolerance) {
        return Err(RegressionError::RankDeficient { column });
    }
    let y = Vector::from_column_slice(y);
    let mut qty = y.clone();
    qr.q_tr_mul(&mut qty);
    let coefficients = r
        .solve_upper_triangular(&qty.rows(0, k).into_owned())
        .ok_or(RegressionError::RankDeficient { column: k - 1 })?;
    let r_inverse = r
        .solve_upper_triangular(&Matrix::identity(k, k))
        .ok_or(RegressionError::RankDeficient { column: k - 1 })?;

    let residuals = &y - x * &coefficients;
    let residual_sum_of_squares = residuals.norm_squared();
    let residual_dof = n - k;
    let variance = residual_sum_of_squares / residual_dof as f64;
    let covariance = &r_inverse * r_inverse.transpose() * variance;
    let standard_errors: Vec<f64> = (0..k).map(|i| covariance[(i, i)].sqrt()).collect();
    let t_values: Vec<f64> = coefficients
        .iter()
        .zip(&standard_errors)
        .map(|(b, se)| b / se)
        .collect();
    let p_values = t_values
        .iter()
        .map(|&t| two_sided_p_value(t, residual_dof))
        .collect();

    let mean = y.mean();
    let total_sum_of_squares: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    let r_squared = 1.0 - residual_sum_of_squares / total_sum_of_squares;
    let adjusted_r_squared = 1.0 - (1.0 - r_squared) * (n - 1) as f64 / residual_dof as f64;

    Ok(OlsFit {
        coefficients: coefficients.iter().copied().collect(),
        standard_errors,
        t_values,
        p_values,
        covariance,
        residuals: residuals.iter().copied().collect(),
        residual_sum_of_squares,
        residual_sd: variance.sqrt(),
        residual_dof,
        r_squared,
        adjusted_r_squared,
        observations: n,
    })
}

/// Two-sided p-value 2·P(T > |t|) of Student's t with `dof` ≥ 1 degrees of freedom
/// (statrs evaluates the survival function through the regularized incomplete beta
/// function, so p keeps its relative precision far into the tail).
pub(super) fn two_sided_p_value(t: f64, dof: usize) -> f64 {
    let students_t = StudentsT::new(0.0, 1.0, dof as f64)
        .expect("callers pass at least one residual degree of freedom");
    2.0 * students_t.sf(t.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use linfa::prelude::*;
    use linfa_linear::LinearRegression;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn line_design(x: &[f64]) -> Matrix {
        Matrix::from_fn(x.len(), 2, |i, j| if j == 0 { 1.0 } else { x[i] })
    }

    /// Simple linear regression in closed form (e.g. Montgomery & Runger, Sec 11-2/11-4):
    /// slope Sxy/Sxx, SE(slope) = s/sqrt(Sxx), SE(intercept) = s·sqrt(1/n + x̄²/Sxx).
    fn closed_form_line(x: &[f64], y: &[f64]) -> ([f64; 2], [f64; 2], f64) {
        let n = x.len() as f64;
        let xm = x.iter().sum::<f64>() / n;
        let ym = y.iter().sum::<f64>() / n;
        let sxx: f64 = x.iter().map(|v| (v - xm).powi(2)).sum();
        let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - xm) * (b - ym)).sum();
        let slope = sxy / sxx;
        let intercept = ym - slope * xm;
        let rss: f64 = x
            .iter()
            .zip(y)
            .map(|(a, b)| (b - intercept - slope * a).powi(2))
            .sum();
        let s = (rss / (n - 2.0)).sqrt();
        let se = [s * (1.0 / n + xm * xm / sxx).sqrt(), s / sxx.sqrt()];
        let syy: f64 = y.iter().map(|v| (v - ym).powi(2)).sum();
        ([intercept, slope], se, 1.0 - rss / syy)
    }

    fn assert_rel(a: f64, b: f64, tol: f64) {
        assert!((a - b).abs() <= tol * b.abs().max(1e-300), "{a} vs {b}");
    }

    #[test]
    fn simple_regression_matches_closed_form_with_one_residual_dof() {
        // dof = 1: Student's t is the Cauchy distribution, two-sided p = 1 − (2/π)·atan|t|.
        let x = [0.0, 1.0, 3.0];
        let y = [1.0, 2.5, 3.7];
        let fit = fit_ols(&line_design(&x), &y).unwrap();
        let (b, se, r2) = closed_form_line(&x, &y);
        for j in 0..2 {
            assert_rel(fit.coefficients[j], b[j], 1e-12);
            assert_rel(fit.standard_errors[j], se[j], 1e-12);
            let t = b[j] / se[j];
            let p = 1.0 - 2.0 / std::f64::consts::PI * t.abs().atan();
            assert_rel(fit.p_values[j], p, 1e-10);
        }
        assert_eq!(fit.residual_dof, 1);
        assert_rel(fit.r_squared, r2, 1e-12);
        assert_rel(fit.adjusted_r_squared, 1.0 - (1.0 - r2) * 2.0, 1e-12);
    }

    #[test]
    fn simple_regression_matches_closed_form_with_two_residual_dof() {
        // dof = 2: two-sided p = 1 − |t|/sqrt(2 + t²).
        let x = [-5.0, 0.0, 5.0, 10.0];
        let y = [-1.2, 1.1, 3.6, 4.9];
        let fit = fit_ols(&line_design(&x), &y).unwrap();
        let (b, se, _) = closed_form_line(&x, &y);
        for j in 0..2 {
            assert_rel(fit.coefficients[j], b[j], 1e-12);
            assert_rel(fit.standard_errors[j], se[j], 1e-12);
            let t = b[j] / se[j];
            assert_rel(fit.t_values[j], t, 1e-12);
            assert_rel(fit.p_values[j], 1.0 - t.abs() / (2.0 + t * t).sqrt(), 1e-10);
        }
    }

    #[test]
    fn tiny_p_values_keep_relative_precision() {
        // p = 1 − |t|/sqrt(2 + t²) = 2/(sqrt(2+t²)(sqrt(2+t²) + |t|)) without cancellation.
        let x = [0.0, 1.0, 2.0, 3.0];
        let y = [0.0, 1.0 + 1e-7, 2.0 - 1e-7, 3.0];
        let fit = fit_ols(&line_design(&x), &y).unwrap();
        let t = fit.t_values[1];
        let s = (2.0 + t * t).sqrt();
        assert!(fit.p_values[1] < 1e-12);
        assert_rel(fit.p_values[1], 2.0 / (s * (s + t.abs())), 1e-8);
    }

    #[test]
    fn quadratic_fit_agrees_with_linfa_linear() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let n = 30;
        let u: Vec<f64> = (0..n).map(|_| rng.random_range(-10.0..10.0)).collect();
        let v: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..20.0)).collect();
        let x = Matrix::from_fn(n, 6, |i, j| match j {
            0 => 1.0,
            1 => u[i],
            2 => v[i],
            3 => u[i] * v[i],
            4 => u[i] * u[i],
            _ => v[i] * v[i],
        });
        let y: Vec<f64> = (0..n)
            .map(|i| {
                0.3 + 0.07 * u[i] - 0.02 * v[i] + 4e-4 * u[i] * v[i] + rng.random_range(-0.01..0.01)
            })
            .collect();
        let fit = fit_ols(&x, &y).unwrap();
        let records = ndarray::Array2::from_shape_fn((n, 6), |(i, j)| x[(i, j)]);
        let dataset = Dataset::new(records, ndarray::Array1::from(y.clone()));
        let reference = LinearRegression::new()
            .with_intercept(false)
            .fit(&dataset)
            .unwrap();
        for (a, b) in fit.coefficients.iter().zip(reference.params()) {
            assert!((a - b).abs() <= 1e-10 * b.abs().max(1e-3), "{a} vs {b}");
        }
        // The residuals are orthogonal to every column of X.
        let residuals = Vector::from_vec(fit.residuals.clone());
        let xt_r = x.transpose() * residuals;
        assert!(xt_r.amax() < 1e-10);
    }

    #[test]
    fn rejects_rank_deficient_and_saturated_models() {
        let x = Matrix::from_fn(4, 3, |i, j| match j {
            0 => 1.0,
            1 => i as f64,
            _ => 2.0 * i as f64 - 1.0,
        });
        assert_eq!(
            fit_ols(&x, &[1.0, 2.0, 0.0, 4.0]),
            Err(RegressionError::RankDeficient { column: 2 })
        );
        assert_eq!(
            fit_ols(&line_design(&[0.0, 1.0]), &[1.0, 2.0]),
            Err(RegressionError::NoResidualDegreesOfFreedom {
                observations: 2,
                terms: 2
            })
        );
    }
}
