//! Neutral point and mean-aerodynamic-chord shift of the static tests (Sec 4.1.4,
//! Eq 4-9…4-14).

use super::static_analysis::{StaticAnalysis, StaticDerivative};
use super::static_runs::StaticConfiguration;
use super::TunnelError;
use serde::{Deserialize, Serialize};

/// Planform of a straight-tapered wing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WingGeometry {
    pub span_m: f64,
    pub area_m2: f64,
    pub root_chord_m: f64,
    pub tip_chord_m: f64,
}

impl WingGeometry {
    /// Aspect ratio b²/S.
    pub fn aspect_ratio(&self) -> f64 {
        self.span_m * self.span_m / self.area_m2
    }

    /// Taper ratio c_tip/c_root.
    pub fn taper_ratio(&self) -> f64 {
        self.tip_chord_m / self.root_chord_m
    }

    /// Mean aerodynamic chord (2/3)·c_r·(1 + λ + λ²)/(1 + λ).
    pub fn mean_aerodynamic_chord_m(&self) -> f64 {
        let l = self.taper_ratio();
        2.0 / 3.0 * self.root_chord_m * (1.0 + l + l * l) / (1.0 + l)
    }
}

/// How the leading-edge sweep moves the mean aerodynamic chord in Eq 4-13.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SweepProjection {
    /// sin Λ, as printed in Eq 4-13 (right if the panel length were held fixed).
    Sine,
    /// tan Λ, the standard leading-edge offset of the MAC for a fixed span (the text holds
    /// the span at 0.8 m).
    Tangent,
}

/// Longitudinal shift of the mean aerodynamic chord by the leading-edge sweep, Eq 4-13:
/// x_MAC = trig(Λ_LE)·(b/2)·(c_r + 2 c_t)/(3 (c_r + c_t)).
pub fn mac_leading_edge_shift_m(
    geometry: &WingGeometry,
    sweep_le_deg: f64,
    projection: SweepProjection,
) -> f64 {
    let sweep = sweep_le_deg.to_radians();
    let trig = match projection {
        SweepProjection::Sine => sweep.sin(),
        SweepProjection::Tangent => sweep.tan(),
    };
    let (root, tip) = (geometry.root_chord_m, geometry.tip_chord_m);
    trig * geometry.span_m / 2.0 * (root + 2.0 * tip) / (3.0 * (root + tip))
}

/// Neutral point aft of the balance moment reference, Eq 4-9: x_np = −MYα/Lα (m when
/// MYα is in N·m/deg and Lα in N/deg). Eq 4-9 is printed without the minus sign, but its
/// evaluations (Eq 4-10/4-11) are printed positive for negative MYα, i.e. as the aft
/// distance computed here.
pub fn neutral_point_m(pitch_moment_alpha_nm_per_deg: f64, lift_alpha_n_per_deg: f64) -> f64 {
    -pitch_moment_alpha_nm_per_deg / lift_alpha_n_per_deg
}

/// Eq 4-10…4-14 from the analysed derivative means and the wing geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NeutralPointShift {
    pub unswept: StaticConfiguration,
    pub swept: StaticConfiguration,
    /// Eq 4-10.
    pub x_np_unswept_m: f64,
    /// Eq 4-11.
    pub x_np_swept_m: f64,
    /// Eq 4-12: x_np,swept − x_np,unswept.
    pub delta_x_np_m: f64,
    /// Eq 4-14 as printed (sin Λ).
    pub x_mac_shift_m: f64,
    /// Eq 4-14 with the standard tan Λ.
    pub x_mac_shift_tangent_m: f64,
    /// b²/S (Sec 4.1.1 prints 0.8, the span).
    pub aspect_ratio: f64,
    pub mean_aerodynamic_chord_m: f64,
}

/// Neutral points of the unswept and swept wing from the mean Lα and MYα (Tables 4-7 and
/// 4-8, smooth flow in the text) and the MAC shift of the swept wing.
pub fn neutral_point_shift(
    analysis: &StaticAnalysis,
    unswept: StaticConfiguration,
    swept: StaticConfiguration,
    geometry: &WingGeometry,
) -> Result<NeutralPointShift, TunnelError> {
    let x_np = |c: StaticConfiguration| -> Result<f64, TunnelError> {
        Ok(neutral_point_m(
            analysis
                .summary(c, StaticDerivative::PitchMomentAlpha)?
                .mean_slope,
            analysis.summary(c, StaticDerivative::LiftAlpha)?.mean_slope,
        ))
    };
    let x_np_unswept_m = x_np(unswept)?;
    let x_np_swept_m = x_np(swept)?;
    let sweep_deg = swept.sweep_le_deg - unswept.sweep_le_deg;
    Ok(NeutralPointShift {
        unswept,
        swept,
        x_np_unswept_m,
        x_np_swept_m,
        delta_x_np_m: x_np_swept_m - x_np_unswept_m,
        x_mac_shift_m: mac_leading_edge_shift_m(geometry, sweep_deg, SweepProjection::Sine),
        x_mac_shift_tangent_m: mac_leading_edge_shift_m(
            geometry,
            sweep_deg,
            SweepProjection::Tangent,
        ),
        aspect_ratio: geometry.aspect_ratio(),
        mean_aerodynamic_chord_m: geometry.mean_aerodynamic_chord_m(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_4_13_closed_forms() {
        let wing = WingGeometry {
            span_m: 2.0,
            area_m2: 1.5,
            root_chord_m: 1.0,
            tip_chord_m: 0.5,
        };
        // (c_r + 2c_t)/(3(c_r + c_t)) = 2/4.5; b/2 = 1.
        let lever = 2.0 / 4.5;
        let s = mac_leading_edge_shift_m(&wing, 30.0, SweepProjection::Sine);
        assert!((s - 0.5 * lever).abs() < 1e-15);
        let t = mac_leading_edge_shift_m(&wing, 45.0, SweepProjection::Tangent);
        assert!((t - lever).abs() < 1e-15);
        assert!((wing.aspect_ratio() - 4.0 / 1.5).abs() < 1e-15);
        // Rectangular wing: MAC = chord.
        let rect = WingGeometry {
            tip_chord_m: 1.0,
            ..wing
        };
        assert!((rect.mean_aerodynamic_chord_m() - 1.0).abs() < 1e-15);
        assert!((neutral_point_m(-0.02, 0.5) - 0.04).abs() < 1e-15);
    }
}
