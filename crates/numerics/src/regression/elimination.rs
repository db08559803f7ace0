//! Backward elimination by p-value, and the response-surface fit built on it (Sec 4.2.3:
//! "quadratic regression models … adjusted using … p-values to eliminate insignificant
//! terms").

use super::ols::{fit_ols, two_sided_p_value, OlsFit};
use super::response_surface::{ResponseSurface, Term, Units};
use super::RegressionError;
use crate::linsys::Matrix;
use serde::{Deserialize, Serialize};

/// Default elimination threshold: a term stays if its two-sided p-value is ≤ 0.05. The
/// threshold of the original analysis is not stated; on data generated from the
/// published models every published term has p ≪ 0.01 and every absent one p ≈ 1, so any
/// threshold in between returns the published term sets.
pub const DEFAULT_ALPHA_OUT: f64 = 0.05;

/// Estimate and t-test of one coefficient.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TermStatistics {
    pub estimate: f64,
    pub standard_error: f64,
    pub t_value: f64,
    /// Two-sided p-value of H₀: coefficient = 0.
    pub p_value: f64,
}

impl TermStatistics {
    fn of(fit: &OlsFit, index: usize) -> Self {
        Self {
            estimate: fit.coefficients[index],
            standard_error: fit.standard_errors[index],
            t_value: fit.t_values[index],
            p_value: fit.p_values[index],
        }
    }
}

/// One step of [`backward_elimination`]: the column dropped and its statistics in the
/// model it was dropped from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EliminationStep {
    /// Column of the full model matrix.
    pub column: usize,
    pub statistics: TermStatistics,
    /// Number of columns of the model the column was dropped from.
    pub model_size: usize,
    /// Adjusted R² of that model.
    pub adjusted_r_squared_before: f64,
}

/// Result of [`backward_elimination`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BackwardElimination {
    /// Fit of all columns.
    pub full_fit: OlsFit,
    /// Dropped columns, in order.
    pub steps: Vec<EliminationStep>,
    /// Columns of the final model, in their original order.
    pub retained_columns: Vec<usize>,
    /// Fit of the retained columns (coefficients in `retained_columns` order).
    pub final_fit: OlsFit,
}

/// Backward elimination: fit, drop the removable column with the largest p-value if that
/// p-value exceeds `alpha_out`, refit, repeat. Columns with `removable[j] == false` are
/// always kept. Ties go to the first column in order, so the result is deterministic.
pub fn backward_elimination(
    x: &Matrix,
    y: &[f64],
    removable: &[bool],
    alpha_out: f64,
) -> Result<BackwardElimination, RegressionError> {
    if !(alpha_out > 0.0 && alpha_out <= 1.0) {
        return Err(RegressionError::InvalidThreshold(alpha_out));
    }
    if removable.len() != x.ncols() {
        return Err(RegressionError::LengthMismatch {
            what: "column of the model matrix",
            expected: x.ncols(),
            got: removable.len(),
        });
    }
    let full_fit = fit_ols(x, y)?;
    let mut retained: Vec<usize> = (0..x.ncols()).collect();
    let mut fit = full_fit.clone();
    let mut steps = Vec::new();
    loop {
        let worst = (0..retained.len())
            .filter(|&i| removable[retained[i]] && !fit.p_values[i].is_nan())
            .fold(None, |best: Option<usize>, i| match best {
                Some(b) if fit.p_values[b] >= fit.p_values[i] => Some(b),
                _ => Some(i),
            });
        let Some(position) = worst.filter(|&i| fit.p_values[i] > alpha_out) else {
            break;
        };
        steps.push(EliminationStep {
            column: retained[position],
            statistics: TermStatistics::of(&fit, position),
            model_size: retained.len(),
            adjusted_r_squared_before: fit.adjusted_r_squared,
        });
        retained.remove(position);
        fit = fit_ols(&x.select_columns(&retained), y)?;
    }
    Ok(BackwardElimination {
        full_fit,
        steps,
        retained_columns: retained,
        final_fit: fit,
    })
}

/// Terms that elimination may never remove (the intercept is always kept).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ForcedTerms {
    /// All main effects (every published Chapter 4 model keeps all five, including ones
    /// that would not survive on their own, so the published sets imply forcing them).
    MainEffects,
    /// An explicit list of term keys (`a`, `a*ad`, …); an empty list forces nothing.
    Keys(Vec<String>),
}

/// Settings of [`fit_response_surface`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EliminationOptions {
    /// A removable term is dropped while its p-value exceeds this threshold.
    pub alpha_out: f64,
    /// Terms never removed.
    pub forced: ForcedTerms,
}

impl Default for EliminationOptions {
    fn default() -> Self {
        Self {
            alpha_out: DEFAULT_ALPHA_OUT,
            forced: ForcedTerms::MainEffects,
        }
    }
}

/// A named coefficient with its t-test.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TermEstimate {
    pub term: String,
    #[serde(flatten)]
    pub statistics: TermStatistics,
}

/// A dropped term in the order of elimination.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TermEliminationStep {
    /// 1-based step number.
    pub step: usize,
    pub term: String,
    /// Coded-unit statistics in the model the term was dropped from.
    pub statistics: TermStatistics,
    /// Number of terms of that model.
    pub model_size: usize,
    pub adjusted_r_squared_before: f64,
}

/// What happened to a term of the full model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TermDecision {
    /// Kept because it is forced (or the intercept).
    Forced,
    /// Kept because its p-value is at most the threshold.
    Retained,
    /// Removed by elimination.
    Dropped,
}

/// The significance statistics behind the keeping or dropping of one full-model term.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TermSignificance {
    pub term: String,
    pub decision: TermDecision,
    /// Step at which the term was dropped (1-based), if it was.
    pub elimination_step: Option<usize>,
    /// Coded-unit statistics in the full model.
    pub full_model: TermStatistics,
    /// Coded-unit statistics where the decision was made: the final model for kept terms,
    /// the model it was dropped from for dropped ones.
    pub at_decision: TermStatistics,
    /// Natural-unit coefficient in the final model (kept terms only).
    pub natural_estimate: Option<f64>,
}

/// A response-surface model selected by backward elimination, in coded and natural units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseSurfaceFit {
    /// Factors and their coding.
    pub surface: ResponseSurface,
    pub options: EliminationOptions,
    /// Retained terms, in full-model order.
    pub terms: Vec<Term>,
    /// Coded coefficients of the retained terms with their t-tests.
    pub coded: Vec<TermEstimate>,
    /// Natural coefficients T⁻¹·a of the retained terms; standard errors from the
    /// transformed covariance T⁻¹·Σ·T⁻ᵀ (identical to a refit in natural units).
    pub natural: Vec<TermEstimate>,
    pub observations: usize,
    pub residual_dof: usize,
    pub residual_sd: f64,
    pub r_squared: f64,
    pub adjusted_r_squared: f64,
    pub full_model_r_squared: f64,
    pub full_model_adjusted_r_squared: f64,
    pub steps: Vec<TermEliminationStep>,
    /// One row per full-model term, in full-model order.
    pub significance: Vec<TermSignificance>,
}

impl ResponseSurfaceFit {
    /// Natural coefficients in `terms` order.
    pub fn natural_coefficients(&self) -> Vec<f64> {
        self.natural.iter().map(|e| e.statistics.estimate).collect()
    }

    /// Coded coefficient of the term named `key` (0 if the term was dropped).
    pub fn coded_coefficient(&self, key: &str) -> Option<f64> {
        lookup(&self.coded, &self.significance, key)
    }

    /// Natural coefficient of the term named `key` (0 if the term was dropped).
    pub fn natural_coefficient(&self, key: &str) -> Option<f64> {
        lookup(&self.natural, &self.significance, key)
    }

    /// Keys of the retained terms.
    pub fn retained_keys(&self) -> Vec<&str> {
        self.coded.iter().map(|e| e.term.as_str()).collect()
    }
}

fn lookup(estimates: &[TermEstimate], all: &[TermSignificance], key: &str) -> Option<f64> {
    match estimates.iter().find(|e| e.term == key) {
        Some(e) => Some(e.statistics.estimate),
        None => all.iter().any(|s| s.term == key).then_some(0.0),
    }
}

/// Fit the full quadratic model (Eq 4-16…4-18) in coded units on the points
/// `natural_points` (rows = runs, columns = factors in natural units), select terms by
/// backward elimination (intercept and forced terms kept) and express the selected model
/// in both coded and natural units.
pub fn fit_response_surface(
    surface: &ResponseSurface,
    natural_points: &Matrix,
    y: &[f64],
    options: &EliminationOptions,
) -> Result<ResponseSurfaceFit, RegressionError> {
    let terms = surface.full_quadratic_terms();
    let keys: Vec<String> = terms.iter().map(|t| surface.term_key(t)).collect();
    let forced = forced_terms(surface, &terms, &options.forced)?;
    let removable: Vec<bool> = terms
        .iter()
        .map(|t| t.degree() > 0 && !forced.contains(t))
        .collect();
    let x = surface.model_matrix(natural_points, &terms, Units::Coded)?;
    let selection = backward_elimination(&x, y, &removable, options.alpha_out)?;
    let final_fit = &selection.final_fit;
    let retained: Vec<Term> = selection
        .retained_columns
        .iter()
        .map(|&j| terms[j].clone())
        .collect();

    let transform = surface.coding_transform(&retained)?;
    let natural_values = transform.to_natural(&final_fit.coefficients)?;
    let natural_covariance = transform.covariance_to_natural(&final_fit.covariance)?;
    let natural = natural_estimates(&keys, &selection, &natural_values, &natural_covariance);
    let coded = selection
        .retained_columns
        .iter()
        .enumerate()
        .map(|(i, &j)| TermEstimate {
            term: keys[j].clone(),
            statistics: TermStatistics::of(final_fit, i),
        })
        .collect();

    let steps: Vec<TermEliminationStep> = selection
        .steps
        .iter()
        .enumerate()
        .map(|(i, s)| TermEliminationStep {
            step: i + 1,
            term: keys[s.column].clone(),
            statistics: s.statistics,
            model_size: s.model_size,
            adjusted_r_squared_before: s.adjusted_r_squared_before,
        })
        .collect();
    let significance = (0..terms.len())
        .map(|j| term_significance(j, &keys, &removable, &selection, &natural_values, &steps))
        .collect();

    Ok(ResponseSurfaceFit {
        surface: surface.clone(),
        options: options.clone(),
        terms: retained,
        coded,
        natural,
        observations: final_fit.observations,
        residual_dof: final_fit.residual_dof,
        residual_sd: final_fit.residual_sd,
        r_squared: final_fit.r_squared,
        adjusted_r_squared: final_fit.adjusted_r_squared,
        full_model_r_squared: selection.full_fit.r_squared,
        full_model_adjusted_r_squared: selection.full_fit.adjusted_r_squared,
        steps,
        significance,
    })
}

/// The retained terms in natural units: estimates `natural_values` (retained
/// order) with standard errors from `natural_covariance`, t and p values.
fn natural_estimates(
    keys: &[String],
    selection: &BackwardElimination,
    natural_values: &[f64],
    natural_covariance: &Matrix,
) -> Vec<TermEstimate> {
    selection
        .retained_columns
        .iter()
        .enumerate()
        .map(|(i, &j)| {
            let standard_error = natural_covariance[(i, i)].sqrt();
            let t_value = natural_values[i] / standard_error;
            TermEstimate {
                term: keys[j].clone(),
                statistics: TermStatistics {
                    estimate: natural_values[i],
                    standard_error,
                    t_value,
                    p_value: two_sided_p_value(t_value, selection.final_fit.residual_dof),
                },
            }
        })
        .collect()
}

/// The terms backward elimination may not drop: the main effects, or the listed keys.
fn forced_terms(
    surface: &ResponseSurface,
    terms: &[Term],
    forced: &ForcedTerms,
) -> Result<Vec<Term>, RegressionError> {
    match forced {
        ForcedTerms::MainEffects => Ok(terms.iter().filter(|t| t.degree() == 1).cloned().collect()),
        ForcedTerms::Keys(list) => list.iter().map(|k| surface.parse_term(k)).collect(),
    }
}

/// The fate of term (column) `j` of the full model: forced or retained, with
/// its final-model statistics and natural-unit estimate (`natural_values`, in
/// retained order), or dropped, with its statistics at the elimination step.
fn term_significance(
    j: usize,
    keys: &[String],
    removable: &[bool],
    selection: &BackwardElimination,
    natural_values: &[f64],
    steps: &[TermEliminationStep],
) -> TermSignificance {
    let full_model = TermStatistics::of(&selection.full_fit, j);
    match selection.retained_columns.iter().position(|&c| c == j) {
        Some(i) => TermSignificance {
            term: keys[j].clone(),
            decision: if removable[j] {
                TermDecision::Retained
            } else {
                TermDecision::Forced
            },
            elimination_step: None,
            full_model,
            at_decision: TermStatistics::of(&selection.final_fit, i),
            natural_estimate: Some(natural_values[i]),
        },
        None => {
            let step = steps
                .iter()
                .find(|s| s.term == keys[j])
                .expect("every removed column has an elimination step");
            TermSignificance {
                term: keys[j].clone(),
                decision: TermDecision::Dropped,
                elimination_step: Some(step.step),
                full_model,
                at_decision: step.statistics,
                natural_estimate: None,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regression::Factor;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    /// Two factors on a 3×3 grid replicated twice (18 runs), x1 ∈ {0, 5, 10}, x2 ∈ {−1, 0, 1}.
    fn grid() -> (ResponseSurface, Matrix) {
        let surface = ResponseSurface::new(vec![
            Factor::from_extremes("u", &[0.0, 10.0]).unwrap(),
            Factor::from_extremes("v", &[-1.0, 1.0]).unwrap(),
        ])
        .unwrap();
        let points = Matrix::from_fn(18, 2, |i, j| {
            if j == 0 {
                (i % 3) as f64 * 5.0
            } else {
                ((i / 3) % 3) as f64 - 1.0
            }
        });
        (surface, points)
    }

    #[test]
    fn elimination_drops_null_terms_and_keeps_forced_ones() {
        let (surface, points) = grid();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        // True natural model: 1 + 0.2 u + 0.5 u·v (no v, no squares), small noise.
        let y: Vec<f64> = points
            .row_iter()
            .map(|p| {
                let e: f64 = StandardNormal.sample(&mut rng);
                1.0 + 0.2 * p[0] + 0.5 * p[0] * p[1] + 0.01 * e
            })
            .collect();
        let fit =
            fit_response_surface(&surface, &points, &y, &EliminationOptions::default()).unwrap();
        assert_eq!(fit.retained_keys(), vec!["1", "u", "v", "u*v"]);
        assert_eq!(fit.steps.len(), 2);
        assert_eq!(fit.steps[0].model_size, 6);
        assert_eq!(fit.steps[1].model_size, 5);
        assert!(fit.steps.iter().all(|s| s.statistics.p_value > 0.05));
        let v = fit.significance.iter().find(|s| s.term == "v").unwrap();
        assert_eq!(v.decision, TermDecision::Forced);
        let uv = fit.significance.iter().find(|s| s.term == "u*v").unwrap();
        assert_eq!(uv.decision, TermDecision::Retained);
        assert!(uv.at_decision.p_value < 1e-10);
        // Natural coefficients and standard errors equal a refit in natural units.
        let refit = fit_ols(
            &surface
                .model_matrix(&points, &fit.terms, Units::Natural)
                .unwrap(),
            &y,
        )
        .unwrap();
        for (i, e) in fit.natural.iter().enumerate() {
            let s = e.statistics;
            assert!((s.estimate - refit.coefficients[i]).abs() < 1e-12 * (1.0 + s.estimate.abs()));
            assert!((s.standard_error / refit.standard_errors[i] - 1.0).abs() < 1e-9);
            assert!((s.p_value - refit.p_values[i]).abs() < 1e-9);
        }
        assert!((fit.natural_coefficient("u*v").unwrap() - 0.5).abs() < 0.01);
        assert_eq!(fit.natural_coefficient("v^2"), Some(0.0));
        assert_eq!(fit.natural_coefficient("w"), None);
    }

    #[test]
    fn forcing_nothing_lets_main_effects_go_and_threshold_one_keeps_all() {
        let (surface, points) = grid();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let y: Vec<f64> = points
            .row_iter()
            .map(|p| {
                let e: f64 = StandardNormal.sample(&mut rng);
                2.0 + 0.3 * p[0] * p[0] + 1e-3 * e
            })
            .collect();
        let none = EliminationOptions {
            alpha_out: 0.05,
            forced: ForcedTerms::Keys(vec![]),
        };
        let fit = fit_response_surface(&surface, &points, &y, &none).unwrap();
        assert!(fit.retained_keys().contains(&"u^2"));
        assert!(!fit.retained_keys().contains(&"v"));
        let all = EliminationOptions {
            alpha_out: 1.0,
            forced: ForcedTerms::Keys(vec![]),
        };
        let fit = fit_response_surface(&surface, &points, &y, &all).unwrap();
        assert_eq!(fit.terms.len(), 6);
        assert!(fit.steps.is_empty());
        assert_eq!(
            fit_response_surface(
                &surface,
                &points,
                &y,
                &EliminationOptions {
                    alpha_out: 0.0,
                    ..all
                }
            ),
            Err(RegressionError::InvalidThreshold(0.0))
        );
    }
}
