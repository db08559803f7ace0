//! Dryden turbulence in the MIL-F-8785C form, dimensional (any consistent
//! units: lengths L, speeds σ and V, time τ = L/V).
//!
//! Filters are written for **unit-intensity** white noise, as every filter of
//! this module (output variance (1/2π)∫|H|²dω):
//!   H_u(s) = σ_u √(2τ_u)/(1 + τ_u s),
//!   H_v(s) = σ_v √τ_v (1 + √3τ_v s)/(1 + τ_v s)²   (H_w likewise).
//! MIL-F-8785C prints σ_u √(2L_u/(πV))/(1 + (L_u/V)s) and
//! σ_v √(L_v/(πV))(1 + √3(L_v/V)s)/(1 + (L_v/V)s)², which assume white noise
//! of unit *one-sided* spectral density (σ² = ∫₀^∞|H|²dω). The two differ by
//! √π; feeding the handbook filter with unit-intensity noise, or these
//! filters with unit-density noise, is the classic factor-√π error.

use super::filters::{Section, ShapingFilter};
use super::TurbulenceError;
use serde::{Deserialize, Serialize};

pub const LONGITUDINAL_GUST: &str = "u_g";
pub const LATERAL_GUST: &str = "v_g";
pub const VERTICAL_GUST: &str = "w_g";

/// Intensities σ and scale lengths L of the three Dryden components at
/// airspeed V.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DrydenTurbulence {
    pub airspeed: f64,
    pub sigma_u: f64,
    pub sigma_v: f64,
    pub sigma_w: f64,
    pub scale_u: f64,
    pub scale_v: f64,
    pub scale_w: f64,
}

impl DrydenTurbulence {
    /// MIL-F-8785C low-altitude model (altitude 0 < h ≤ 1000 ft above ground),
    /// in feet and feet per second:
    ///   L_w = h,  L_u = L_v = h/(0.177 + 0.000823h)^1.2,
    ///   σ_w = 0.1·W20,  σ_u = σ_v = σ_w/(0.177 + 0.000823h)^0.4,
    /// with W20 the wind speed at 20 ft.
    pub fn mil_f_8785c_low_altitude(
        altitude_ft: f64,
        wind_speed_at_20ft_fps: f64,
        airspeed_fps: f64,
    ) -> Result<Self, TurbulenceError> {
        if !(altitude_ft > 0.0 && altitude_ft <= 1000.0) {
            return Err(TurbulenceError::InvalidParameter {
                name: "altitude_ft",
                reason: format!(
                    "the low-altitude model holds for 0 < h ≤ 1000 ft, got {altitude_ft}"
                ),
            });
        }
        let factor = 0.177 + 0.000823 * altitude_ft;
        let sigma_w = 0.1 * wind_speed_at_20ft_fps;
        let sigma_uv = sigma_w / factor.powf(0.4);
        let scale_uv = altitude_ft / factor.powf(1.2);
        Self {
            airspeed: airspeed_fps,
            sigma_u: sigma_uv,
            sigma_v: sigma_uv,
            sigma_w,
            scale_u: scale_uv,
            scale_v: scale_uv,
            scale_w: altitude_ft,
        }
        .validated()
    }

    /// Checks that V and every L are positive and every σ non-negative.
    pub fn validated(self) -> Result<Self, TurbulenceError> {
        let positive = [self.airspeed, self.scale_u, self.scale_v, self.scale_w];
        let non_negative = [self.sigma_u, self.sigma_v, self.sigma_w];
        if positive.iter().all(|x| x.is_finite() && *x > 0.0)
            && non_negative.iter().all(|x| x.is_finite() && *x >= 0.0)
        {
            Ok(self)
        } else {
            Err(TurbulenceError::InvalidParameter {
                name: "Dryden turbulence",
                reason: format!("expected V, L > 0 and σ ≥ 0, got {self:?}"),
            })
        }
    }

    /// H_u(s) = σ_u √(2τ_u)/(1 + τ_u s), τ_u = L_u/V.
    pub fn longitudinal_filter(&self) -> Result<ShapingFilter, TurbulenceError> {
        let tau = self.scale_u / self.airspeed;
        ShapingFilter::from_sections(
            self.sigma_u * (2.0 / tau).sqrt(),
            &[Section::lag(1.0 / tau)],
            LONGITUDINAL_GUST,
        )
    }

    /// H_v(s) = σ_v √τ_v (1 + √3τ_v s)/(1 + τ_v s)².
    pub fn lateral_filter(&self) -> Result<ShapingFilter, TurbulenceError> {
        transverse_filter(self.sigma_v, self.scale_v / self.airspeed, LATERAL_GUST)
    }

    /// H_w(s) = σ_w √τ_w (1 + √3τ_w s)/(1 + τ_w s)².
    pub fn vertical_filter(&self) -> Result<ShapingFilter, TurbulenceError> {
        transverse_filter(self.sigma_w, self.scale_w / self.airspeed, VERTICAL_GUST)
    }
}

/// σ√τ(1 + √3τs)/(1 + τs)² = σ√(3/τ)·(s + 1/(√3τ))/(s + 1/τ)²; the same form as
/// Case's α_g filter without its 100k0 lag (τ = 1/k0).
fn transverse_filter(sigma: f64, tau: f64, name: &str) -> Result<ShapingFilter, TurbulenceError> {
    ShapingFilter::from_sections(
        sigma * (3.0 / tau).sqrt(),
        &[
            Section::lag(1.0 / tau),
            Section::lead_lag(1.0 / (3f64.sqrt() * tau), 1.0 / tau),
        ],
        name,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn turbulence() -> DrydenTurbulence {
        DrydenTurbulence {
            airspeed: 13.0,
            sigma_u: 0.46,
            sigma_v: 0.4,
            sigma_w: 0.3,
            scale_u: 50.0,
            scale_v: 25.0,
            scale_w: 10.0,
        }
        .validated()
        .unwrap()
    }

    #[test]
    fn filters_have_the_dryden_variances() {
        let t = turbulence();
        let pairs = [
            (t.longitudinal_filter().unwrap(), t.sigma_u),
            (t.lateral_filter().unwrap(), t.sigma_v),
            (t.vertical_filter().unwrap(), t.sigma_w),
        ];
        for (f, sigma) in pairs {
            assert!(
                (f.output_rms().unwrap()[0] / sigma - 1.0).abs() < 1e-10,
                "{}",
                f.output_names[0]
            );
        }
    }

    #[test]
    fn handbook_spectra_differ_by_the_noise_normalisation() {
        // MIL-F-8785C one-sided spectra in temporal frequency,
        // Φ_u(ω) = σ_u²(2L_u/(πV))/(1 + (L_uω/V)²) and
        // Φ_v(ω) = σ_v²(L_v/(πV))(1 + 3(L_vω/V)²)/(1 + (L_vω/V)²)²,
        // equal |H_handbook|²; ours is |H|² = π|H_handbook|².
        let t = turbulence();
        let (u, v) = (
            t.longitudinal_filter().unwrap(),
            t.lateral_filter().unwrap(),
        );
        for &w in &[0.0, 0.1, 0.26, 1.0, 7.0] {
            let tu = t.scale_u * w / t.airspeed;
            let phi_u = t.sigma_u.powi(2) * 2.0 * t.scale_u / (PI * t.airspeed) / (1.0 + tu * tu);
            let hu = u.frequency_response(w).unwrap()[0].norm_sqr();
            assert!((hu / (PI * phi_u) - 1.0).abs() < 1e-12);
            let tv = t.scale_v * w / t.airspeed;
            let phi_v = t.sigma_v.powi(2) * t.scale_v / (PI * t.airspeed) * (1.0 + 3.0 * tv * tv)
                / (1.0 + tv * tv).powi(2);
            let hv = v.frequency_response(w).unwrap()[0].norm_sqr();
            assert!((hv / (PI * phi_v) - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn low_altitude_parameters() {
        // h = 500 ft, W20 = 30 fps: factor = 0.5885, σ_w = 3 fps,
        // σ_u = 3/0.5885^0.4 = 3.711 fps, L_u = 500/0.5885^1.2 = 942.3 ft.
        let t = DrydenTurbulence::mil_f_8785c_low_altitude(500.0, 30.0, 200.0).unwrap();
        assert!((t.sigma_w - 3.0).abs() < 1e-12);
        assert!((t.sigma_u - 3.0 / 0.5885f64.powf(0.4)).abs() < 1e-9);
        assert!((t.scale_u - 500.0 / 0.5885f64.powf(1.2)).abs() < 1e-9);
        assert_eq!(t.scale_w, 500.0);
        assert!(DrydenTurbulence::mil_f_8785c_low_altitude(2000.0, 30.0, 200.0).is_err());
    }
}
