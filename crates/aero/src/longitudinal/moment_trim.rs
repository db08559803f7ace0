//! The trim state of the fitted surfaces themselves (Eq 6-22…6-24), for data
//! whose trim nobody has calibrated.
//!
//! The trim conditions of Sec 6.1 are, with the thrust terms of the unpowered
//! AVL model zero (a glide),
//!
//! ```text
//! 0 = CL_trim·sin α0 − CD_trim·cos α0 − C_W·sin θ0      (Eq 6-22 ÷ Q·S_ref)
//! 0 = −CL_trim·cos α0 − CD_trim·sin α0 + C_W·cos θ0     (Eq 6-23 ÷ Q·S_ref)
//! 0 = CM_trim                                            (Eq 6-24 ÷ Q·S_ref·c_ref)
//! ```
//!
//! with C_W = m·g/(Q·S_ref) the weight coefficient. α0 is therefore where the
//! fitted CM(α) is zero, taken at I = 0, α̇ = θ̇ = 0 and the configuration
//! factor 0 — the point of Eq 6-7…6-9 whose I = 0 values are the trim
//! coefficients and about which the ratio rule of Eq 6-37 normalizes
//! (P_ij(0)); the I terms of CM_trim are then the turbulence's disturbance of
//! that trim. The zero must have ∂CM/∂α < 0 (a statically stable trim) and lie
//! in the tested α range (no extrapolation). CL_trim and CD_trim are the
//! fitted surfaces there; Eq 6-22/6-23 give C_W = √(CL² + CD²) and the pitch
//! attitude θ0 = α0 − atan(CD/CL), i.e. the glide path γ = −atan(CD/CL).

use super::response_derivatives::TunnelCoefficients;
use super::LongitudinalError;
use serde::{Deserialize, Serialize};

/// The moment trim of the fitted surfaces (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MomentTrim {
    /// α0, where CM(α; I = 0) = 0 (Eq 6-24) [deg].
    pub alpha_deg: f64,
    /// ∂CM/∂α at α0, I = 0 (negative: stable) [1/deg].
    pub pitching_moment_slope_per_deg: f64,
    /// CL_trim, CD_trim, CM_trim at α0, I = 0 (Eq 6-7…6-9).
    pub lift_coefficient: f64,
    pub drag_coefficient: f64,
    pub pitching_moment_coefficient: f64,
    /// θ0 of Eq 6-22/6-23 without thrust [rad].
    pub pitch_attitude_rad: f64,
    /// C_W = m·g/(Q·S_ref) of Eq 6-22/6-23 without thrust.
    pub weight_coefficient: f64,
}

impl MomentTrim {
    /// α0 [rad].
    pub fn alpha_rad(&self) -> f64 {
        self.alpha_deg.to_radians()
    }
}

/// Subintervals of the tested α range searched for a sign change of CM.
const SEARCH_STEPS: u32 = 1000;

/// The moment trim of `tunnel` (module documentation): the lowest zero of
/// CM(α; I = 0) with negative slope in the tested α range, found by a sign
/// change on a grid and refined by bisection to the last bit.
pub fn moment_trim(tunnel: &TunnelCoefficients) -> Result<MomentTrim, LongitudinalError> {
    let cm = |alpha_deg: f64| tunnel.pitching_moment.value(alpha_deg).coefficient(0);
    let [low, high] = tunnel.alpha_range_deg;
    let at = |k: u32| low + (high - low) * f64::from(k) / f64::from(SEARCH_STEPS);
    let bracket = (0..SEARCH_STEPS)
        .map(|k| (at(k), at(k + 1)))
        .find(|&(a, b)| cm(a) >= 0.0 && cm(b) < 0.0)
        .ok_or(LongitudinalError::NoStableMomentTrim {
            alpha_min_deg: low,
            alpha_max_deg: high,
            cm_at_min: cm(low),
            cm_at_max: cm(high),
        })?;
    let alpha_deg = bisect_sign_change(cm, bracket);
    let [cl, cd, cm0] = tunnel.trim_at(alpha_deg);
    let (s, c) = alpha_deg.to_radians().sin_cos();
    // Eq 6-22/6-23 without thrust: C_W·(sin θ0, cos θ0) = (CL·s − CD·c, CL·c + CD·s).
    let (sin_part, cos_part) = (cl * s - cd * c, cl * c + cd * s);
    if cos_part <= 0.0 || cos_part.is_nan() {
        return Err(LongitudinalError::NoUprightGlide {
            alpha_deg,
            lift_coefficient: cl,
            drag_coefficient: cd,
        });
    }
    Ok(MomentTrim {
        alpha_deg,
        pitching_moment_slope_per_deg: tunnel
            .pitching_moment
            .alpha_derivative(alpha_deg)
            .coefficient(0),
        lift_coefficient: cl,
        drag_coefficient: cd,
        pitching_moment_coefficient: cm0,
        pitch_attitude_rad: sin_part.atan2(cos_part),
        weight_coefficient: sin_part.hypot(cos_part),
    })
}

/// The point of [a, b] where `f` changes from ≥ 0 to < 0, by bisection until
/// the midpoint is no longer between the ends.
fn bisect_sign_change(f: impl Fn(f64) -> f64, (mut a, mut b): (f64, f64)) -> f64 {
    loop {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            return if f(b).abs() < f(a).abs() { b } else { a };
        }
        if f(m) >= 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::longitudinal::CoefficientSurface;

    fn tunnel(cm: &[(&str, f64)]) -> TunnelCoefficients {
        let surface = |terms: &[(&str, f64)]| {
            CoefficientSurface::from_terms(terms.iter().map(|(t, c)| (*t, *c))).unwrap()
        };
        TunnelCoefficients {
            lift: surface(&[("1", 0.55), ("a", 0.08), ("a*I", 0.004), ("I", 0.06)]),
            drag: surface(&[("1", 0.03), ("a", 0.002), ("a^2", 0.001)]),
            pitching_moment: surface(cm),
            intensity_max_pct: 6.0,
            alpha_range_deg: [-8.0, 8.0],
            dropped: Vec::new(),
        }
    }

    #[test]
    fn a_linear_moment_trims_where_it_is_zero_and_the_glide_follows() {
        // CM = 0.03 − 0.012·α (+ I terms, which do not move the I = 0 trim).
        let t = moment_trim(&tunnel(&[("1", 0.03), ("a", -0.012), ("a*I", -0.001)])).unwrap();
        assert!((t.alpha_deg - 2.5).abs() < 1e-13, "{}", t.alpha_deg);
        assert!(t.pitching_moment_coefficient.abs() < 1e-15);
        assert_eq!(t.pitching_moment_slope_per_deg, -0.012);
        let (cl, cd) = (0.55 + 0.08 * 2.5, 0.03 + 0.002 * 2.5 + 0.001 * 6.25);
        assert!((t.lift_coefficient - cl).abs() < 1e-14);
        assert!((t.drag_coefficient - cd).abs() < 1e-14);
        // Eq 6-22/6-23 hold with the glide's θ0 and C_W.
        let a = t.alpha_rad();
        let w = t.weight_coefficient;
        let theta = t.pitch_attitude_rad;
        assert!((cl * a.sin() - cd * a.cos() - w * theta.sin()).abs() < 1e-15);
        assert!((-cl * a.cos() - cd * a.sin() + w * theta.cos()).abs() < 1e-15);
        assert!((theta - (a - (cd / cl).atan())).abs() < 1e-15);
    }

    #[test]
    fn of_two_zeros_the_stable_one_is_taken() {
        // CM = −0.001·(α − 5)(α + 4): zeros at −4 (slope > 0) and 5 (slope < 0).
        let k = -0.001;
        let t = moment_trim(&tunnel(&[("1", -20.0 * k), ("a", -k), ("a^2", k)])).unwrap();
        assert!((t.alpha_deg - 5.0).abs() < 1e-12, "{}", t.alpha_deg);
        assert!(t.pitching_moment_slope_per_deg < 0.0);
    }

    #[test]
    fn a_surface_without_a_stable_zero_in_the_tested_range_is_an_error() {
        // Unstable (positive slope) and stable but beyond the tested ±8°.
        for cm in [[("1", -0.03), ("a", 0.012)], [("1", 0.2), ("a", -0.012)]] {
            let e = moment_trim(&tunnel(&cm)).unwrap_err();
            assert!(
                matches!(e, LongitudinalError::NoStableMomentTrim { alpha_min_deg, alpha_max_deg, .. }
                    if alpha_min_deg == -8.0 && alpha_max_deg == 8.0),
                "{e}"
            );
            let text = e.to_string();
            assert!(
                text.contains("α = -8…8°") && text.contains("Eq 6-24"),
                "{text}"
            );
        }
    }

    #[test]
    fn a_trim_without_lift_is_an_error() {
        let mut t = tunnel(&[("1", 0.03), ("a", -0.012)]);
        t.lift = CoefficientSurface::from_terms([("1", -0.5), ("a", 0.08)]).unwrap();
        let e = moment_trim(&t).unwrap_err();
        assert!(matches!(e, LongitudinalError::NoUprightGlide { .. }), "{e}");
        assert!(e.to_string().contains("CL"), "{e}");
    }
}
