//! Algorithm 7.1: the crossing-time pdf at x = x_POI (Eq 7-19) and the
//! distribution of the other variables conditioned on x = x_POI, as the
//! crossing-time mixture of the per-time conditionals
//! P(· | x = x_POI) = Σ_i P(· | x = x_POI ∩ t = t_i)·P(t_c = t_i).
//!
//! The dissertation conditions the joint pdf at each t_i on x = x_POI and
//! weights by P(t_c = t_i), as implemented here. (A first-passage density would
//! also weight by the crossing speed, Rice's formula; with a deterministic
//! speed the two agree, which the tests use.)

use super::normal::std_normal_cdf;
use super::reconstruction::{reconstruct_at, MomentTrajectory, ReconstructedState, Reconstruction};
use super::ProbabilityError;
use crate::linsys::{Matrix, Vector};
use serde::{Deserialize, Serialize};

/// Eq 7-19 on the trajectory's time grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CrossingTimePdf {
    pub x_poi_m: f64,
    pub times_s: Vec<f64>,
    /// P(t_c = t_i), normalized to sum to one.
    pub probability: Vec<f64>,
    /// P(x ≥ x_POI | t = t_i).
    pub exceedance: Vec<f64>,
    /// P(x ≥ x_POI | t_1): Algorithm 7.1 assumes 0 (mass already past x_POI at the start).
    pub initial_exceedance: f64,
    /// 1 − P(x ≥ x_POI | t_n): Algorithm 7.1 assumes 0 (mass not yet arrived at the end).
    pub final_deficit: f64,
    /// Σ of the negative increments set to zero: Algorithm 7.1 assumes P(x ≥ x_POI | t)
    /// increases monotonically.
    pub negative_increment_mass: f64,
}

/// P(x ≥ x_POI | t = t_i) at every time, then Eq 7-19:
/// P(t_c = t_i) = P(x ≥ x_POI | t_i) − P(x ≥ x_POI | t_{i−1}) with P(· | t_0) = 0.
/// Negative increments are set to zero and the result renormalized; the
/// departures from the algorithm's assumptions are reported.
pub fn crossing_time_pdf(
    states: &[ReconstructedState],
    x: usize,
    x_poi_m: f64,
) -> Result<CrossingTimePdf, ProbabilityError> {
    let exceedance: Vec<f64> = states
        .iter()
        .map(|s| {
            if s.is_deterministic(x) {
                f64::from(u8::from(s.mean[x] >= x_poi_m))
            } else {
                1.0 - std_normal_cdf(s.latent_of(x, x_poi_m))
            }
        })
        .collect();
    let mut previous = 0.0;
    let mut negative = 0.0;
    let mut increments: Vec<f64> = exceedance
        .iter()
        .map(|&e| {
            let d = e - previous;
            previous = e;
            if d < 0.0 {
                negative -= d;
                0.0
            } else {
                d
            }
        })
        .collect();
    let total: f64 = increments.iter().sum();
    if total.is_nan() || total <= 0.0 {
        return Err(ProbabilityError::NeverCrosses { x_poi_m });
    }
    increments.iter_mut().for_each(|d| *d /= total);
    Ok(CrossingTimePdf {
        x_poi_m,
        times_s: states.iter().map(|s| s.time_s).collect(),
        probability: increments,
        initial_exceedance: exceedance[0],
        final_deficit: 1.0 - exceedance[exceedance.len() - 1],
        negative_increment_mass: negative,
        exceedance,
    })
}

/// One term of the crossing-time mixture: the latent Gaussian at t_i
/// conditioned on x = x_POI.
#[derive(Debug, Clone)]
pub(super) struct Component {
    pub time_index: usize,
    pub weight: f64,
    pub latent_mean: Vector,
    pub latent_cov: Matrix,
}

/// How the crossing-time mixture is formed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingOptions {
    pub reconstruction: Reconstruction,
    /// Components with P(t_c = t_i) at or below this are dropped.
    pub min_component_weight: f64,
    /// Largest step of the standardized crossing variable (x_POI − E[x])/σ_x
    /// between mixture components. Eq 7-19 on the simulation grid places each
    /// increment's conditional at the end of its interval; when x moves by more
    /// than about σ_x per step (13 m/s against σ_x ≈ 0.4 m at dt = 0.05 s) that
    /// one-sided rule biases the conditional (by half a step in ξ for the germ).
    /// With `Some(h)` the moments are interpolated linearly in time inside the
    /// crossing window and components are placed where (x_POI − E[x])/σ_x passes
    /// each multiple of h (within ±9), so consecutive components differ by ≤ h
    /// however narrow σ_x is. `None` applies Eq 7-19 on the grid as the
    /// dissertation does.
    pub max_step_sd: Option<f64>,
}

/// The joint distribution of all variables given x = x_POI (Algorithm 7.1).
#[derive(Debug, Clone)]
pub struct PoiDistribution {
    pub(super) states: Vec<ReconstructedState>,
    pub(super) components: Vec<Component>,
    pub crossing: CrossingTimePdf,
    pub x_index: usize,
}

/// Exceedance below this (or above 1 − this) lies outside the crossing window.
const WINDOW_EPSILON: f64 = 1e-15;
/// Sub-steps are placed for standardized crossing values within ±Z_RANGE.
const Z_RANGE: f64 = 9.0;

impl PoiDistribution {
    /// Conditions every time with P(t_c = t_i) > `min_component_weight` on
    /// x = x_POI. In latent coordinates z (x ↔ z_x by the increasing marginal
    /// transform), z | z_x = z* ~ N(R_·x z*, R − R_·x R_x·). Only the crossing
    /// window (where a Gaussian P(x ≥ x_POI | t) is strictly between 1e-15 and
    /// 1 − 1e-15, plus two grid points each side) is reconstructed.
    pub fn new(
        trajectory: &MomentTrajectory,
        x_index: usize,
        x_poi_m: f64,
        options: &CrossingOptions,
    ) -> Result<Self, ProbabilityError> {
        let rows = crossing_window(trajectory, x_index, x_poi_m, options.max_step_sd)?;
        let states = rows
            .iter()
            .map(|row| reconstruct_row(trajectory, row, options.reconstruction))
            .collect::<Result<Vec<_>, _>>()?;
        let mut crossing = crossing_time_pdf(&states, x_index, x_poi_m)?;
        let last = trajectory.times_s.len() - 1;
        crossing.final_deficit = 1.0 - gaussian_exceedance(trajectory, last, x_index, x_poi_m);
        let mut components = Vec::new();
        let mut kept = 0.0;
        for (i, (&w, s)) in crossing.probability.iter().zip(&states).enumerate() {
            if w <= options.min_component_weight {
                continue;
            }
            let r = &s.latent_correlation;
            let (mean, cov) = if s.is_deterministic(x_index) {
                (Vector::zeros(r.nrows()), r.clone())
            } else {
                let z_star = s.latent_of(x_index, x_poi_m);
                let col = r.column(x_index).into_owned();
                (&col * z_star, r - &col * col.transpose())
            };
            kept += w;
            components.push(Component {
                time_index: i,
                weight: w,
                latent_mean: mean,
                latent_cov: cov,
            });
        }
        components.iter_mut().for_each(|c| c.weight /= kept);
        Ok(Self {
            states,
            components,
            crossing,
            x_index,
        })
    }

    /// Density of variable `j` at `value` given x = x_POI (Fig 7-8).
    pub fn marginal_pdf(&self, j: usize, value: f64) -> f64 {
        self.components
            .iter()
            .map(|c| {
                let s = &self.states[c.time_index];
                let var = c.latent_cov[(j, j)];
                if s.is_deterministic(j) || var <= 0.0 {
                    return 0.0;
                }
                let z = s.latent_of(j, value);
                let sd = var.sqrt();
                let u = (z - c.latent_mean[j]) / sd;
                c.weight * (-0.5 * u * u).exp()
                    / (sd * (2.0 * std::f64::consts::PI).sqrt())
                    / (s.sd[j] * s.transform_slope(j, z))
            })
            .sum()
    }

    /// Joint density of variables `a` and `b` at (va, vb) given x = x_POI
    /// (Figs 8-4, 8-11…8-13).
    pub fn joint_pdf(&self, a: usize, b: usize, va: f64, vb: f64) -> f64 {
        self.components
            .iter()
            .map(|c| {
                let s = &self.states[c.time_index];
                if s.is_deterministic(a) || s.is_deterministic(b) {
                    return 0.0;
                }
                let (za, zb) = (s.latent_of(a, va), s.latent_of(b, vb));
                let (saa, sbb, sab) = (
                    c.latent_cov[(a, a)],
                    c.latent_cov[(b, b)],
                    c.latent_cov[(a, b)],
                );
                let det = saa * sbb - sab * sab;
                if det <= 0.0 {
                    return 0.0;
                }
                let (da, db) = (za - c.latent_mean[a], zb - c.latent_mean[b]);
                let quad = (sbb * da * da - 2.0 * sab * da * db + saa * db * db) / det;
                let jac = s.sd[a] * s.transform_slope(a, za) * s.sd[b] * s.transform_slope(b, zb);
                c.weight * (-0.5 * quad).exp() / (2.0 * std::f64::consts::PI * det.sqrt()) / jac
            })
            .sum()
    }
}

/// A point of the crossing window: grid index `i` and fraction `f` towards i + 1.
#[derive(Debug, Clone, Copy)]
struct WindowRow {
    i: usize,
    f: f64,
}

fn gaussian_exceedance(tr: &MomentTrajectory, i: usize, x: usize, x_poi: f64) -> f64 {
    let sd = tr.covariances[i][(x, x)].max(0.0).sqrt();
    let m = tr.means[i][x];
    if sd == 0.0 {
        f64::from(u8::from(m >= x_poi))
    } else {
        1.0 - std_normal_cdf((x_poi - m) / sd)
    }
}

fn crossing_window(
    tr: &MomentTrajectory,
    x: usize,
    x_poi: f64,
    max_step_sd: Option<f64>,
) -> Result<Vec<WindowRow>, ProbabilityError> {
    tr.validate()?;
    let n = tr.times_s.len();
    let e: Vec<f64> = (0..n)
        .map(|i| gaussian_exceedance(tr, i, x, x_poi))
        .collect();
    let inside = |i: usize| e[i] > WINDOW_EPSILON && e[i] < 1.0 - WINDOW_EPSILON;
    let first_inside = (0..n).find(|&i| inside(i) || e[i] >= 1.0 - WINDOW_EPSILON);
    let Some(first) = first_inside else {
        return Err(ProbabilityError::NeverCrosses { x_poi_m: x_poi });
    };
    let last = (first..n).rev().find(|&i| inside(i)).unwrap_or(first);
    let (lo, hi) = (first.saturating_sub(2), (last + 2).min(n - 1));
    // Standardized crossing variable at fraction f of interval i (moments
    // interpolated linearly, as in `reconstruct_row`).
    let z_at = |i: usize, f: f64| {
        let m = tr.means[i][x] + f * (tr.means[i + 1][x] - tr.means[i][x]);
        let v = tr.covariances[i][(x, x)]
            + f * (tr.covariances[i + 1][(x, x)] - tr.covariances[i][(x, x)]);
        if v > 0.0 {
            (x_poi - m) / v.sqrt()
        } else {
            (x_poi - m).signum() * f64::INFINITY
        }
    };
    let mut rows = Vec::new();
    for i in lo..=hi {
        rows.push(WindowRow { i, f: 0.0 });
        if i == hi {
            break;
        }
        // Sub-steps where the interval carries exceedance mass: the fractions at
        // which z passes each multiple of h inside ±Z_RANGE (bisection on z(f)).
        let Some(h) = max_step_sd else { continue };
        if e[i] >= 1.0 - WINDOW_EPSILON || e[i + 1] <= WINDOW_EPSILON {
            continue;
        }
        let (z0, z1) = (z_at(i, 0.0), z_at(i, 1.0));
        let (zmin, zmax) = (z0.min(z1).max(-Z_RANGE), z0.max(z1).min(Z_RANGE));
        let mut targets: Vec<f64> = ((zmin / h).ceil() as i64..=(zmax / h).floor() as i64)
            .map(|k| k as f64 * h)
            .filter(|z| *z > z0.min(z1) && *z < z0.max(z1))
            .collect();
        if z1 > z0 {
            targets.reverse();
        }
        let mut fractions: Vec<f64> = targets
            .iter()
            .map(|&target| {
                let (mut a, mut b) = (0.0, 1.0);
                for _ in 0..60 {
                    let mid = 0.5 * (a + b);
                    if (z_at(i, mid) - target) * (z0 - target) > 0.0 {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                0.5 * (a + b)
            })
            .filter(|f| *f > 0.0 && *f < 1.0)
            .collect();
        fractions.sort_by(f64::total_cmp);
        fractions.dedup();
        rows.extend(fractions.into_iter().map(|f| WindowRow { i, f }));
    }
    Ok(rows)
}

/// Linear interpolation of the moments at a window row, then reconstruction.
fn reconstruct_row(
    tr: &MomentTrajectory,
    row: &WindowRow,
    method: Reconstruction,
) -> Result<ReconstructedState, ProbabilityError> {
    let lerp = |a: &[f64], b: &[f64]| -> Vec<f64> {
        a.iter().zip(b).map(|(x, y)| x + row.f * (y - x)).collect()
    };
    let j = (row.i + 1).min(tr.times_s.len() - 1);
    let pick =
        |v: &Option<Vec<Vec<f64>>>| v.as_ref().map(|rows| vec![lerp(&rows[row.i], &rows[j])]);
    let single = MomentTrajectory {
        variables: tr.variables.clone(),
        times_s: vec![tr.times_s[row.i] + row.f * (tr.times_s[j] - tr.times_s[row.i])],
        means: vec![lerp(&tr.means[row.i], &tr.means[j])],
        covariances: vec![
            &tr.covariances[row.i] + (&tr.covariances[j] - &tr.covariances[row.i]) * row.f,
        ],
        skewness: pick(&tr.skewness),
        excess_kurtosis: pick(&tr.excess_kurtosis),
    };
    reconstruct_at(&single, 0, method)
}
