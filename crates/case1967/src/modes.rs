//! Control-fixed modes of the uncoupled model: the lateral characteristic
//! quartic and roots (Case 1967, Appendix A), Table II (mode characteristics)
//! and Table III (C_mα for each ν).

use super::data::{AircraftData, VariantSet};
use super::model::{pitch_stiffness_for_nu, short_period_frequency, Eq27Model, FlightCondition};
use super::Case1967Error;
use mavpc_numerics::linsys::{damping_ratio, eigen, Complex, Matrix};
use serde::{Deserialize, Serialize};

/// Coefficients c₀…c_n (c₀ = 1) of det(λI − A) = λⁿ + c₁λⁿ⁻¹ + … + c_n by
/// the Faddeev–LeVerrier recursion (exact in exact arithmetic, independent of
/// any eigen-solver). Not in `linsys`, which has no characteristic polynomial.
pub fn characteristic_polynomial(a: &Matrix) -> Vec<f64> {
    let n = a.nrows();
    let mut coefficients = vec![1.0];
    let mut m = Matrix::zeros(n, n);
    for k in 1..=n {
        m = a * &m + Matrix::identity(n, n) * coefficients[k - 1];
        let c = -(a * &m).trace() / k as f64;
        coefficients.push(c);
    }
    coefficients
}

/// The lateral roots and quartic, control fixed, for one roll stiffness.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LateralModes {
    /// Roots k1 (rad/asec), as (re, im), in `linsys::eigen` order.
    pub roots: Vec<(f64, f64)>,
    /// Quartic in (10k1), as Case prints it: [1, c₁, c₂, c₃, c₄] of
    /// (10k1)⁴ + c₁(10k1)³ + c₂(10k1)² + c₃(10k1) + c₄ = 0.
    pub quartic_in_10k1: [f64; 5],
}

/// Lateral roots and quartic for the given roll stiffness (the lateral
/// matrix does not depend on ν or on the gust settings).
pub fn lateral_modes(
    aircraft: &AircraftData,
    roll_stiffness_clphi: f64,
    variants: &VariantSet,
) -> Result<LateralModes, Case1967Error> {
    let model = Eq27Model::new(
        aircraft,
        &FlightCondition {
            frequency_ratio_nu: 1.0,
            roll_stiffness_clphi,
            equilibrium_sideslip_rad: 0.0,
        },
        variants,
    )?;
    let a = model.lateral_matrix();
    let modes = eigen(&a).map_err(Case1967Error::Numerical)?;
    let c = characteristic_polynomial(&a);
    let mut quartic = [0.0; 5];
    for (k, q) in quartic.iter_mut().enumerate() {
        *q = c[k] * 10f64.powi(k as i32);
    }
    Ok(LateralModes {
        roots: modes
            .iter()
            .map(|m| (m.eigenvalue.re, m.eigenvalue.im))
            .collect(),
        quartic_in_10k1: quartic,
    })
}

/// Table II: spiral, roll and Dutch-roll characteristics (C_lφ = 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeCharacteristics {
    pub spiral_root: f64,
    pub roll_root: f64,
    pub dutch_roll_root: (f64, f64),
    pub spiral_half_life_asec: f64,
    pub spiral_half_life_s: f64,
    pub roll_half_life_asec: f64,
    pub roll_half_life_s: f64,
    /// (k1)_DR, the damped frequency |Im λ|.
    pub dutch_roll_frequency_rad_per_asec: f64,
    pub dutch_roll_frequency_rad_per_s: f64,
    pub dutch_roll_half_life_asec: f64,
    pub dutch_roll_half_life_s: f64,
}

/// Table II from the roots: t½ = ln 2/|Re λ| (asec), seconds = asec × t*.
/// Expects two real roots (spiral, the smaller magnitude; roll) and one
/// stable complex pair (Dutch roll).
pub fn table_2(
    aircraft: &AircraftData,
    variants: &VariantSet,
) -> Result<ModeCharacteristics, Case1967Error> {
    let modes = lateral_modes(aircraft, 0.0, variants)?;
    let roots: Vec<Complex> = modes
        .roots
        .iter()
        .map(|&(re, im)| Complex::new(re, im))
        .collect();
    let mut real: Vec<f64> = roots.iter().filter(|r| r.im == 0.0).map(|r| r.re).collect();
    let pair = roots.iter().find(|r| r.im > 0.0).copied();
    let (Some(dr), 2) = (pair, real.len()) else {
        return Err(Case1967Error::Numerical(format!(
            "aircraft {}: expected two real roots and a complex pair, got {roots:?}",
            aircraft.id
        )));
    };
    real.sort_by(|a, b| b.total_cmp(a));
    let (spiral, roll) = (real[0], real[1]);
    let t_star = variants.time_unit_s(aircraft);
    let half_life = |re: f64| std::f64::consts::LN_2 / re.abs();
    Ok(ModeCharacteristics {
        spiral_root: spiral,
        roll_root: roll,
        dutch_roll_root: (dr.re, dr.im),
        spiral_half_life_asec: half_life(spiral),
        spiral_half_life_s: half_life(spiral) * t_star,
        roll_half_life_asec: half_life(roll),
        roll_half_life_s: half_life(roll) * t_star,
        dutch_roll_frequency_rad_per_asec: dr.im,
        dutch_roll_frequency_rad_per_s: dr.im / t_star,
        dutch_roll_half_life_asec: half_life(dr.re),
        dutch_roll_half_life_s: half_life(dr.re) * t_star,
    })
}

/// One row of Table III.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PitchStiffnessRow {
    pub nu: f64,
    /// From ν by the short-period frequency formula (not copied).
    pub c_m_alpha: f64,
    /// −C_mα(b/2)/(C_Lα c̄)·100: the report's %c column, which uses b/2 as
    /// moment reference length (the notation list says b).
    pub static_margin_pct_chord: f64,
    pub short_period_frequency_rad_per_asec: f64,
    pub short_period_damping_ratio: f64,
    /// ν recomputed with the model's own Dutch-roll frequency.
    pub nu_with_model_dutch_roll: f64,
}

/// Table III for every ν of the aircraft.
pub fn table_3(
    aircraft: &AircraftData,
    variants: &VariantSet,
) -> Result<Vec<PitchStiffnessRow>, Case1967Error> {
    let model_dr = table_2(aircraft, variants)?.dutch_roll_frequency_rad_per_asec;
    aircraft
        .frequency_ratios_nu
        .iter()
        .map(|&nu| {
            let c_m_alpha = pitch_stiffness_for_nu(aircraft, nu);
            let model = Eq27Model::new(
                aircraft,
                &FlightCondition {
                    frequency_ratio_nu: nu,
                    roll_stiffness_clphi: 0.0,
                    equilibrium_sideslip_rad: 0.0,
                },
                variants,
            )?;
            let sp = eigen(&model.short_period_matrix()).map_err(Case1967Error::Numerical)?;
            let omega = short_period_frequency(aircraft, c_m_alpha);
            Ok(PitchStiffnessRow {
                nu,
                c_m_alpha,
                static_margin_pct_chord: -c_m_alpha * aircraft.semi_span_ft.value
                    / (aircraft.lift_slope_cla_per_rad.value * aircraft.mean_chord_ft.value)
                    * 100.0,
                short_period_frequency_rad_per_asec: omega,
                short_period_damping_ratio: short_period_damping(
                    &sp.iter().map(|m| m.eigenvalue).collect::<Vec<_>>(),
                ),
                nu_with_model_dutch_roll: omega / model_dr,
            })
        })
        .collect()
}

/// ζ of a complex pair, or for two real roots λ1, λ2 the equivalent
/// −(λ1 + λ2)/(2√(λ1λ2)) (> 1: over-damped).
fn short_period_damping(roots: &[Complex]) -> f64 {
    if roots[0].im != 0.0 {
        damping_ratio(roots[0])
    } else {
        -(roots[0].re + roots[1].re) / (2.0 * (roots[0].re * roots[1].re).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::tests::case_data;

    fn rel(a: f64, b: f64) -> f64 {
        (a / b - 1.0).abs()
    }

    #[test]
    fn faddeev_leverrier_against_known_polynomial() {
        // (s + 2)(s² + 0.4s + 4) = s³ + 2.4s² + 4.8s + 8.
        let a = Matrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, -4.0, -0.4, 1.0, 0.0, 0.0, -2.0]);
        let c = characteristic_polynomial(&a);
        for (x, y) in c.iter().zip([1.0, 2.4, 4.8, 8.0]) {
            assert!((x - y).abs() < 1e-12);
        }
    }

    #[test]
    fn aircraft_1_quartic_and_roots_against_the_report() {
        // Printed (Appendix A): (10k1)⁴ + 3.35(10k1)³ + 2.84(10k1)² + 7.01(10k1) + 0.0513,
        // roots −0.00073, −0.315, −0.00815 ± 0.148i. Note §5.6 hard checks:
        // quartic within 0.5 %, spiral −0.00073, roll −0.3156, DR frequency 0.1486;
        // the DR damping is the report's inconsistency (model −0.00959, printed −0.00815).
        let data = case_data();
        let v = VariantSet::default();
        let modes = lateral_modes(data.aircraft(1).unwrap(), 0.0, &v).unwrap();
        for (c, printed) in modes.quartic_in_10k1[1..]
            .iter()
            .zip([3.35, 2.84, 7.01, 0.0513])
        {
            assert!(rel(*c, printed) < 0.005, "{c} vs {printed}");
        }
        let t = table_2(data.aircraft(1).unwrap(), &v).unwrap();
        assert!(rel(t.spiral_root, -0.00073) < 0.01, "{}", t.spiral_root);
        assert!(rel(t.roll_root, -0.3156) < 0.001, "{}", t.roll_root);
        assert!(rel(t.dutch_roll_frequency_rad_per_asec, 0.1486) < 0.001);
        assert!(
            rel(t.dutch_roll_root.0, -0.00959) < 0.01,
            "{}",
            t.dutch_roll_root.0
        );
    }

    #[test]
    fn aircraft_2_roots_against_the_report() {
        // Printed: −0.011, −0.1025, −0.0115 ± 0.163i; note: −0.01102, −0.1024, −0.01161 ± 0.1625i.
        let data = case_data();
        let t = table_2(data.aircraft(2).unwrap(), &VariantSet::default()).unwrap();
        assert!(rel(t.spiral_root, -0.011) < 0.011, "{}", t.spiral_root);
        assert!(rel(t.roll_root, -0.1025) < 0.005);
        assert!(
            rel(t.dutch_roll_root.0, -0.0115) < 0.011,
            "{}",
            t.dutch_roll_root.0
        );
        assert!(rel(t.dutch_roll_frequency_rad_per_asec, 0.163) < 0.005);
    }

    #[test]
    fn table_2_within_the_notes_tolerance() {
        // Table II to ≤ 1.5 %, except Aircraft 1's DR half-life (expect 72.3 asec,
        // not the printed 84.8). Printed values: (asec, s) pairs.
        let data = case_data();
        let v = VariantSet::default();
        let t1 = table_2(data.aircraft(1).unwrap(), &v).unwrap();
        let checks1 = [
            (t1.spiral_half_life_asec, 944.0),
            (t1.spiral_half_life_s, 246.0),
            (t1.roll_half_life_asec, 2.19),
            (t1.roll_half_life_s, 0.57),
            (t1.dutch_roll_frequency_rad_per_asec, 0.148),
            (t1.dutch_roll_frequency_rad_per_s, 0.565),
        ];
        let t2 = table_2(data.aircraft(2).unwrap(), &v).unwrap();
        let checks2 = [
            (t2.spiral_half_life_asec, 63.0),
            (t2.spiral_half_life_s, 10.6),
            (t2.roll_half_life_asec, 6.7),
            (t2.roll_half_life_s, 1.13),
            (t2.dutch_roll_frequency_rad_per_asec, 0.163),
            (t2.dutch_roll_frequency_rad_per_s, 0.97),
            (t2.dutch_roll_half_life_asec, 60.0),
            (t2.dutch_roll_half_life_s, 10.1),
        ];
        for (i, (model, printed)) in checks1.iter().chain(checks2.iter()).enumerate() {
            assert!(
                rel(*model, *printed) < 0.015,
                "item {i}: {model} vs {printed}"
            );
        }
        assert!(
            (t1.dutch_roll_half_life_asec - 72.3).abs() < 0.2,
            "{}",
            t1.dutch_roll_half_life_asec
        );
    }

    #[test]
    fn roll_stiffness_merges_spiral_and_roll() {
        // Note §4.3: with C_lφ = −0.05, A1 −0.135 ± 0.060i and DR −0.032 ± 0.158i;
        // A2 −0.042 ± 0.038i and DR −0.026 ± 0.217i.
        let data = case_data();
        for (id, expected) in [
            (1, [(-0.032, 0.158), (-0.135, 0.060)]),
            (2, [(-0.026, 0.217), (-0.042, 0.038)]),
        ] {
            let m =
                lateral_modes(data.aircraft(id).unwrap(), -0.05, &VariantSet::default()).unwrap();
            for (root, (re, im)) in m.roots.iter().take(2).zip(expected) {
                assert!(
                    (root.0 - re).abs() < 1e-3 && (root.1 - im).abs() < 1e-3,
                    "A{id}: {root:?}"
                );
            }
        }
    }

    #[test]
    fn table_3_from_the_nu_formula() {
        // Printed C_mα (A2 column rebuilt from the legible %c, note §4.4) and %c.
        let data = case_data();
        let printed = [
            (
                1,
                [(-0.012f64, 1.0f64), (-0.059, 4.7), (-0.230, 18.3)].as_slice(),
            ),
            (
                2,
                [(-0.13, 2.8), (-0.29, 6.4), (-0.73, 16.0), (-1.35, 29.6)].as_slice(),
            ),
        ];
        for (id, rows) in printed {
            let table = table_3(data.aircraft(id).unwrap(), &VariantSet::default()).unwrap();
            for (row, &(cma, pct)) in table.iter().zip(rows) {
                // One unit in the last printed place (−0.2307 prints −0.230).
                let unit = if id == 1 { 1e-3 } else { 1e-2 };
                assert!(
                    (row.c_m_alpha - cma).abs() <= unit,
                    "A{id} ν {}: {}",
                    row.nu,
                    row.c_m_alpha
                );
                // %c: Aircraft 2 to the printed rounding; Aircraft 1's column
                // implies (b/2)/(C_Lα c̄) ≈ 79 instead of 81.25 (e.g. c̄ ≈ 20.5 ft),
                // so only within 3 % (4.83 vs 4.7, 18.7 vs 18.3).
                let tolerance = if id == 2 { 0.1 } else { 0.05 + 0.03 * pct };
                assert!(
                    (row.static_margin_pct_chord - pct).abs() <= tolerance,
                    "A{id} ν {}: {}",
                    row.nu,
                    row.static_margin_pct_chord
                );
                // The frequency formula and the simulated short-period equations agree.
                let model = Eq27Model::new(
                    data.aircraft(id).unwrap(),
                    &FlightCondition {
                        frequency_ratio_nu: row.nu,
                        roll_stiffness_clphi: 0.0,
                        equilibrium_sideslip_rad: 0.0,
                    },
                    &VariantSet::default(),
                )
                .unwrap();
                let det = model.short_period_matrix().determinant();
                assert!((det - row.short_period_frequency_rad_per_asec.powi(2)).abs() < 1e-12);
            }
        }
        // Note §4.4 damping ratios: A1 1.04, 0.90, 0.65; A2 0.71, 0.53, 0.35, 0.26.
        let z1: Vec<f64> = table_3(data.aircraft(1).unwrap(), &VariantSet::default())
            .unwrap()
            .iter()
            .map(|r| r.short_period_damping_ratio)
            .collect();
        let z2: Vec<f64> = table_3(data.aircraft(2).unwrap(), &VariantSet::default())
            .unwrap()
            .iter()
            .map(|r| r.short_period_damping_ratio)
            .collect();
        for (z, e) in z1
            .iter()
            .chain(&z2)
            .zip([1.04, 0.90, 0.65, 0.71, 0.53, 0.35, 0.26])
        {
            assert!((z - e).abs() < 0.006, "{z} vs {e}");
        }
    }
}
