//! Convergence measures of an expansion.

use super::{Basis, ExpandedSystem, MomentSeries, PolyChaosError};
use crate::linsys::eigen;
use serde::{Deserialize, Serialize};

/// E_k = c_k²⟨φ_k²⟩ per order k: Σ_{k≥1} E_k is the variance and E_0 the
/// squared mean, whatever the normalization. A converged expansion has E_k
/// decaying in k.
pub fn energy_per_order(basis: &Basis, coefficients: &[f64]) -> Result<Vec<f64>, PolyChaosError> {
    basis.check_length("state coefficients", coefficients)?;
    Ok(coefficients
        .iter()
        .zip(basis.norms_squared())
        .map(|(c, h)| c * c * h)
        .collect())
}

/// The Fig 6-11/6-12 quantity and its energy counterpart, per polynomial
/// order k, over the oscillatory modes of the expanded system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalOrderProfile {
    /// Mean |v[i(p+1) + k]| over physical states i and oscillatory modes,
    /// eigenvectors v of unit 2-norm (Matlab's `eig` normalization): the
    /// "average relative magnitude of modal components" of Section 6.5.1.
    pub mean_magnitude: Vec<f64>,
    /// Mean over oscillatory modes of Σ_i |v[i(p+1) + k]|²; sums to 1 over k.
    pub mean_energy: Vec<f64>,
    pub n_modes: usize,
}

/// Section 6.5.1 / Figs 6-11, 6-12.
///
/// The quantity depends on the basis scaling: for monic He it decays with k
/// because the coefficients carry 1/k!-like factors, while for an orthonormal
/// basis and a model linear in ξ whose physical modes are all oscillatory its
/// energy is exactly flat, 1/(p+1) per order (the eigenvectors are v(x_i) ⊗ (√w_i φ_k(x_i))_k over the Gauss
/// nodes x_i, and Σ_i w_i φ_k(x_i)² = 1). It measures the basis scaling, not
/// convergence; [`energy_per_order`] of a simulated state does.
pub fn modal_order_profile(system: &ExpandedSystem) -> Result<ModalOrderProfile, PolyChaosError> {
    let modes = eigen(&system.state_space.a).map_err(PolyChaosError::Eigen)?;
    let (n, terms) = (system.n_physical_states(), system.n_terms());
    let mut magnitude = vec![0.0; terms];
    let mut energy = vec![0.0; terms];
    let mut count = 0;
    for mode in modes
        .iter()
        .filter(|m| m.eigenvalue.im.abs() > 1e-9 * m.eigenvalue.norm())
    {
        count += 1;
        for k in 0..terms {
            for i in 0..n {
                let c = mode.vector[i * terms + k].norm();
                magnitude[k] += c;
                energy[k] += c * c;
            }
        }
    }
    if count == 0 {
        return Err(PolyChaosError::InvalidArgument {
            what: "expanded system",
            reason: "no oscillatory modes; the Fig 6-11 quantity averages over oscillatory modes"
                .into(),
        });
    }
    Ok(ModalOrderProfile {
        mean_magnitude: magnitude.iter().map(|m| m / (count * n) as f64).collect(),
        mean_energy: energy.iter().map(|e| e / count as f64).collect(),
        n_modes: count,
    })
}

/// Worst-case differences of a candidate's mean and σ from a reference over
/// the times both share up to `t_max_s`, in absolute units, relative to the
/// reference σ at each time (harsh where σ(t) dips towards zero), and
/// relative to the peak reference σ of the window (the state's typical
/// spread). Times where the reference σ is below 1e-9 of its peak are left
/// out of the pointwise relative errors (a deterministic initial state has
/// σ = 0, which a quadrature reference reproduces only to round-off).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentErrors {
    pub max_abs_mean_error: f64,
    pub max_abs_std_error: f64,
    /// max |Δμ|/σ_ref.
    pub max_mean_error_over_std: f64,
    /// max |Δσ|/σ_ref.
    pub max_relative_std_error: f64,
    /// max |Δμ| / max σ_ref.
    pub max_mean_error_over_peak_std: f64,
    /// max |Δσ| / max σ_ref.
    pub max_std_error_over_peak_std: f64,
}

pub fn moment_errors(
    reference: &MomentSeries,
    candidate: &MomentSeries,
    t_max_s: f64,
) -> Result<MomentErrors, PolyChaosError> {
    if reference.times_s.len() != candidate.times_s.len()
        || reference
            .times_s
            .iter()
            .zip(&candidate.times_s)
            .any(|(a, b)| (a - b).abs() > 1e-9 * a.abs().max(1.0))
    {
        return Err(PolyChaosError::InvalidArgument {
            what: "moment series",
            reason: "reference and candidate must share the same time grid".into(),
        });
    }
    let mut e = MomentErrors {
        max_abs_mean_error: 0.0,
        max_abs_std_error: 0.0,
        max_mean_error_over_std: 0.0,
        max_relative_std_error: 0.0,
        max_mean_error_over_peak_std: 0.0,
        max_std_error_over_peak_std: 0.0,
    };
    let window: Vec<usize> = (0..reference.times_s.len())
        .filter(|&k| reference.times_s[k] <= t_max_s)
        .collect();
    let peak = window
        .iter()
        .map(|&k| reference.std_dev[k])
        .fold(0.0, f64::max);
    let floor = 1e-9 * peak;
    for k in window {
        let dm = (reference.mean[k] - candidate.mean[k]).abs();
        let ds = (reference.std_dev[k] - candidate.std_dev[k]).abs();
        e.max_abs_mean_error = e.max_abs_mean_error.max(dm);
        e.max_abs_std_error = e.max_abs_std_error.max(ds);
        let s = reference.std_dev[k];
        if s > floor {
            e.max_mean_error_over_std = e.max_mean_error_over_std.max(dm / s);
            e.max_relative_std_error = e.max_relative_std_error.max(ds / s);
        }
    }
    if peak > 0.0 {
        e.max_mean_error_over_peak_std = e.max_abs_mean_error / peak;
        e.max_std_error_over_peak_std = e.max_abs_std_error / peak;
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moment_errors_normalize_pointwise_and_by_the_peak() {
        let reference = MomentSeries {
            times_s: vec![0.0, 1.0, 2.0, 3.0],
            mean: vec![1.0, 2.0, 3.0, 4.0],
            std_dev: vec![1e-20, 2.0, 0.5, 9.0],
        };
        let candidate = MomentSeries {
            times_s: reference.times_s.clone(),
            mean: vec![1.0, 2.2, 3.0, 40.0],
            std_dev: vec![0.0, 2.0, 0.6, 0.0],
        };
        let e = moment_errors(&reference, &candidate, 2.5).unwrap();
        assert!((e.max_abs_mean_error - 0.2).abs() < 1e-12);
        assert!((e.max_abs_std_error - 0.1).abs() < 1e-12);
        assert!((e.max_mean_error_over_std - 0.1).abs() < 1e-12);
        assert!((e.max_relative_std_error - 0.2).abs() < 1e-12);
        assert!((e.max_mean_error_over_peak_std - 0.1).abs() < 1e-12);
        assert!((e.max_std_error_over_peak_std - 0.05).abs() < 1e-12);
        let mut shifted = candidate.clone();
        shifted.times_s[1] = 1.5;
        assert!(moment_errors(&reference, &shifted, 2.5).is_err());
    }
}
