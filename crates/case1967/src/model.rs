//! Case (1967) Eq 2.7: short-period and lateral equations with gust inputs,
//! in Etkin's non-dimensional form (time in airseconds t̂ = t/t*, t* = (b/2)/u0).
//!
//! The printed Eq 2.7 is mostly unreadable. It is rebuilt from its legible
//! rolling-moment line, from the scaled analog equations of Appendix B (which
//! contain exactly the terms below), from the remark that "the α̇_g input term
//! required in the equations of motion is just −q_g", and from Appendix C (α̇_g
//! and q̂_g "available before the last integrator"). Gusts enter as
//! aerodynamic perturbations of α, β, q̂ and p̂ (quasi-steady aerodynamics);
//! yaw rate gets none; the speed equation is dropped. With A = α + α_g,
//! B = β + β_g, P = p̂ + p̂_g:
//!
//! ```text
//! 2μ Dα − 2μ q̂          = C_zα A
//! i_B Dq̂                = C_mα A + C_mα̇ (Dα + Dα_g) + C_mq (q̂ + q̂_g),   q̂_g = −Dα_g
//! 2μ Dβ + 2μ r̂ − C_L0 φ = C_yβ B + C_yp P + C_yr r̂ (+ y0)
//! i_A Dp̂ − i_E Dr̂       = C_lβ B + κC_lαβ A·B + C_lp P + C_lr r̂ + κC_lαr A·r̂ + C_lφ φ + C_l0
//! i_C Dr̂ − i_E Dp̂       = C_nβ B + κC_nαβ A·B + C_np P + κC_nαp A·P + C_nr r̂ + κC_nαr A·r̂ + C_n0
//! Dφ = p̂
//! ```
//!
//! κ = 1 is the coupled mode, κ = 0 the uncoupled one (cross-coupling
//! derivatives off: the lateral equations are then linear and independent of
//! α). C_l0 = −C_lβ β0 and C_n0 = −C_nβ β0 are the control moments that hold
//! the equilibrium sideslip β0, so β is the total sideslip; with β0 ≠ 0 the
//! products give first-order forcings C_lαβ β0 A and C_nαβ β0 A. The i_E signs
//! are those for which Aircraft 2's Dutch roll is stable, as printed.

use super::data::{AircraftData, DerivativeReading, SideForceTrim, VariantSet};
use super::Case1967Error;
use mavpc_numerics::linsys::{Matrix, Vector};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// State (α, q̂, β, p̂, r̂, φ).
pub type State = SVector<f64, 6>;
pub const ALPHA: usize = 0;
pub const PITCH_RATE: usize = 1;
pub const BETA: usize = 2;
pub const ROLL_RATE: usize = 3;
pub const YAW_RATE: usize = 4;
pub const PHI: usize = 5;
/// Indices of the lateral states (β, p̂, r̂, φ).
pub const LATERAL: [usize; 4] = [BETA, ROLL_RATE, YAW_RATE, PHI];

/// Replicate runs advanced together, one per lane, so that the compiler
/// vectorises the simulation across replicates.
pub const LANES: usize = 4;
/// One value per lane.
pub type Lanes = [f64; LANES];
/// A state per lane, structure of arrays: `x[k][l]` is state `k` of lane `l`.
pub type StateLanes = [Lanes; 6];

/// Gust inputs per lane.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GustLanes {
    pub alpha_g: Lanes,
    pub alpha_g_rate: Lanes,
    pub beta_g: Lanes,
    pub p_g: Lanes,
}

/// The settings Case varied between runs that enter the equations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlightCondition {
    /// ν = (k1)_SP/(k1)_DR, which sets C_mα.
    pub frequency_ratio_nu: f64,
    pub roll_stiffness_clphi: f64,
    pub equilibrium_sideslip_rad: f64,
}

/// Gust inputs at one instant: α_g, α̇_g (= −q̂_g), β_g, p̂_g.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct GustInputs {
    pub alpha_g: f64,
    pub alpha_g_rate: f64,
    pub beta_g: f64,
    pub p_g: f64,
}

/// Case (1967) Table III / Section 4.1: the C_mα giving short-period
/// frequency ν·(k1)_DR, from (k1)_SP² = (C_mq C_zα/(2μ) − C_mα)/i_B, with
/// (k1)_DR the value Case used (0.148, 0.163).
pub fn pitch_stiffness_for_nu(aircraft: &AircraftData, nu: f64) -> f64 {
    let lon = &aircraft.longitudinal;
    let k_sp = nu
        * aircraft
            .nu_reference_dutch_roll_frequency_rad_per_asec
            .value;
    lon.c_m_q.value * lon.c_z_alpha.value / (2.0 * aircraft.relative_density_mu.value)
        - lon.pitch_inertia_ib.value * k_sp * k_sp
}

/// Undamped short-period frequency (k1)_SP = √((C_mq C_zα/(2μ) − C_mα)/i_B),
/// rad/asec (independent of C_mα̇).
pub fn short_period_frequency(aircraft: &AircraftData, c_m_alpha: f64) -> f64 {
    let lon = &aircraft.longitudinal;
    ((lon.c_m_q.value * lon.c_z_alpha.value / (2.0 * aircraft.relative_density_mu.value)
        - c_m_alpha)
        / lon.pitch_inertia_ib.value)
        .max(0.0)
        .sqrt()
}

/// The coefficients of Eq 2.7 for one aircraft, flight condition and variant
/// set (built by [`Eq27Model::new`]; serialisable for the record).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Eq27Model {
    pub two_mu: f64,
    pub pitch_inertia_ib: f64,
    pub c_z_alpha: f64,
    pub c_m_alpha: f64,
    pub c_m_alpha_dot: f64,
    pub c_m_q: f64,
    /// 1 when C_mα̇ multiplies Dα_g too, else 0.
    pub c_m_alpha_dot_gust_factor: f64,
    pub lift_coefficient_cl0: f64,
    pub c_y_beta: f64,
    pub c_y_p: f64,
    pub c_y_r: f64,
    pub side_force_trim_y0: f64,
    pub roll_inertia_ia: f64,
    pub yaw_inertia_ic: f64,
    pub product_inertia_ie: f64,
    pub c_l_beta: f64,
    pub c_l_alpha_beta: f64,
    pub c_l_p: f64,
    pub c_l_r: f64,
    pub c_l_alpha_r: f64,
    pub c_l_phi: f64,
    pub c_l0: f64,
    pub c_n_beta: f64,
    pub c_n_alpha_beta: f64,
    pub c_n_p: f64,
    pub c_n_alpha_p: f64,
    pub c_n_r: f64,
    pub c_n_alpha_r: f64,
    pub c_n0: f64,
    /// 1/(2μ), 1/i_B and [i_A, −i_E; −i_E, i_C]⁻¹, precomputed because the
    /// right-hand side is evaluated ~10⁹ times per program.
    #[serde(skip)]
    inverse_two_mu: f64,
    #[serde(skip)]
    inverse_pitch_inertia: f64,
    #[serde(skip)]
    inverse_lateral_inertia: [[f64; 2]; 2],
}

/// The affine part of the model at κ = 0: ẋ = A x + G g + c, with
/// g = (α_g, α̇_g, β_g, p̂_g).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModel {
    pub a: Matrix,
    pub g: Matrix,
    pub constant: Vector,
}

impl Eq27Model {
    pub fn new(
        aircraft: &AircraftData,
        condition: &FlightCondition,
        variants: &VariantSet,
    ) -> Result<Self, Case1967Error> {
        if !condition.frequency_ratio_nu.is_finite() || condition.frequency_ratio_nu <= 0.0 {
            return Err(Case1967Error::InvalidSetting {
                name: "frequency_ratio_nu",
                reason: format!("expected ν > 0, got {}", condition.frequency_ratio_nu),
            });
        }
        let lon = &aircraft.longitudinal;
        let lat = &aircraft.lateral;
        let beta0 = condition.equilibrium_sideslip_rad;
        let c_l_alpha_r = match variants.clar_reading {
            DerivativeReading::Rebuilt => lat.c_l_alpha_r.value,
            DerivativeReading::AsPrinted => lat
                .c_l_alpha_r
                .printed_reading
                .unwrap_or(lat.c_l_alpha_r.value),
        };
        let two_mu = 2.0 * aircraft.relative_density_mu.value;
        let (ia, ic, ie) = (
            lat.roll_inertia_ia.value,
            lat.yaw_inertia_ic.value,
            lat.product_inertia_ie.value,
        );
        let det = ia * ic - ie * ie;
        Ok(Self {
            inverse_two_mu: 1.0 / two_mu,
            inverse_pitch_inertia: 1.0 / lon.pitch_inertia_ib.value,
            inverse_lateral_inertia: [[ic / det, ie / det], [ie / det, ia / det]],
            two_mu,
            pitch_inertia_ib: lon.pitch_inertia_ib.value,
            c_z_alpha: lon.c_z_alpha.value,
            c_m_alpha: pitch_stiffness_for_nu(aircraft, condition.frequency_ratio_nu),
            c_m_alpha_dot: lon.c_m_alpha_dot.value,
            c_m_q: lon.c_m_q.value,
            c_m_alpha_dot_gust_factor: if variants.cmadot_on_gust { 1.0 } else { 0.0 },
            lift_coefficient_cl0: aircraft.lift_coefficient_cl0.value,
            c_y_beta: lat.c_y_beta.value,
            c_y_p: lat.c_y_p.value,
            c_y_r: lat.c_y_r.value,
            side_force_trim_y0: match variants.beta0_side_force_trim {
                SideForceTrim::None => 0.0,
                SideForceTrim::Y0 => -lat.c_y_beta.value * beta0,
            },
            roll_inertia_ia: lat.roll_inertia_ia.value,
            yaw_inertia_ic: lat.yaw_inertia_ic.value,
            product_inertia_ie: lat.product_inertia_ie.value,
            c_l_beta: lat.c_l_beta.value,
            c_l_alpha_beta: lat.c_l_alpha_beta.value,
            c_l_p: lat.c_l_p.value,
            c_l_r: lat.c_l_r.value,
            c_l_alpha_r,
            c_l_phi: condition.roll_stiffness_clphi,
            c_l0: -lat.c_l_beta.value * beta0,
            c_n_beta: lat.c_n_beta.value,
            c_n_alpha_beta: lat.c_n_alpha_beta.value,
            c_n_p: lat.c_n_p.value,
            c_n_alpha_p: lat.c_n_alpha_p.value,
            c_n_r: lat.c_n_r.value,
            c_n_alpha_r: lat.c_n_alpha_r.value,
            c_n0: -lat.c_n_beta.value * beta0,
        })
    }

    /// Dx of Eq 2.7 with coupling factor κ (1 coupled, 0 uncoupled).
    #[inline(always)]
    pub fn derivative(&self, x: &State, g: &GustInputs, kappa: f64) -> State {
        let (alpha, q, beta, p, r, phi) = (
            x[ALPHA],
            x[PITCH_RATE],
            x[BETA],
            x[ROLL_RATE],
            x[YAW_RATE],
            x[PHI],
        );
        let a = alpha + g.alpha_g;
        let b = beta + g.beta_g;
        let pp = p + g.p_g;
        let q_g = -g.alpha_g_rate;
        let alpha_dot = q + self.c_z_alpha * a * self.inverse_two_mu;
        let q_dot = (self.c_m_alpha * a
            + self.c_m_alpha_dot * (alpha_dot + self.c_m_alpha_dot_gust_factor * g.alpha_g_rate)
            + self.c_m_q * (q + q_g))
            * self.inverse_pitch_inertia;
        let beta_dot = -r
            + (self.lift_coefficient_cl0 * phi
                + self.c_y_beta * b
                + self.c_y_p * pp
                + self.c_y_r * r
                + self.side_force_trim_y0)
                * self.inverse_two_mu;
        let roll = self.c_l_beta * b
            + kappa * (self.c_l_alpha_beta * a * b + self.c_l_alpha_r * a * r)
            + self.c_l_p * pp
            + self.c_l_r * r
            + self.c_l_phi * phi
            + self.c_l0;
        let yaw = self.c_n_beta * b
            + kappa
                * (self.c_n_alpha_beta * a * b
                    + self.c_n_alpha_p * a * pp
                    + self.c_n_alpha_r * a * r)
            + self.c_n_p * pp
            + self.c_n_r * r
            + self.c_n0;
        // [i_A, −i_E; −i_E, i_C]·(Dp̂, Dr̂) = (roll, yaw).
        let m = &self.inverse_lateral_inertia;
        let p_dot = m[0][0] * roll + m[0][1] * yaw;
        let r_dot = m[1][0] * roll + m[1][1] * yaw;
        State::new(alpha_dot, q_dot, beta_dot, p_dot, r_dot, p)
    }

    /// [`Eq27Model::derivative`] in every lane: the same function, so the
    /// same operations in the same order (and the same bits) per lane.
    #[inline(always)]
    pub fn derivative_lanes(&self, x: &StateLanes, g: &GustLanes, kappa: f64) -> StateLanes {
        let mut dx = [[0.0; LANES]; 6];
        for l in 0..LANES {
            let d = self.derivative(
                &State::from_fn(|k, _| x[k][l]),
                &GustInputs {
                    alpha_g: g.alpha_g[l],
                    alpha_g_rate: g.alpha_g_rate[l],
                    beta_g: g.beta_g[l],
                    p_g: g.p_g[l],
                },
                kappa,
            );
            for (k, row) in dx.iter_mut().enumerate() {
                row[l] = d[k];
            }
        }
        dx
    }

    /// The uncoupled (κ = 0) model is affine in (x, g): its matrices are read
    /// off the same right-hand side the simulation integrates, column by
    /// column (exact up to round-off), so the eigenvalue and Lyapunov
    /// computations cannot drift from the simulated equations.
    pub fn uncoupled_linear(&self) -> LinearModel {
        let zero_gust = GustInputs::default();
        let constant = self.derivative(&State::zeros(), &zero_gust, 0.0);
        let a = Matrix::from_fn(6, 6, |i, j| {
            self.derivative(
                &State::from_fn(|k, _| f64::from(u8::from(k == j))),
                &zero_gust,
                0.0,
            )[i] - constant[i]
        });
        let unit_gusts = [
            GustInputs {
                alpha_g: 1.0,
                ..zero_gust
            },
            GustInputs {
                alpha_g_rate: 1.0,
                ..zero_gust
            },
            GustInputs {
                beta_g: 1.0,
                ..zero_gust
            },
            GustInputs {
                p_g: 1.0,
                ..zero_gust
            },
        ];
        let g = Matrix::from_fn(6, 4, |i, j| {
            self.derivative(&State::zeros(), &unit_gusts[j], 0.0)[i] - constant[i]
        });
        LinearModel {
            a,
            g,
            constant: Vector::from_iterator(6, constant.iter().copied()),
        }
    }

    /// The uncoupled lateral matrix (β, p̂, r̂, φ), control fixed.
    pub fn lateral_matrix(&self) -> Matrix {
        let a = self.uncoupled_linear().a;
        Matrix::from_fn(4, 4, |i, j| a[(LATERAL[i], LATERAL[j])])
    }

    /// The short-period matrix (α, q̂).
    pub fn short_period_matrix(&self) -> Matrix {
        self.uncoupled_linear().a.view((0, 0), (2, 2)).into_owned()
    }

    /// Equilibrium with zero gusts: α = q̂ = 0 and the lateral state solving
    /// A x + c = 0 (with α = 0 the coupling products vanish, so it holds for
    /// κ = 1 too). With β0 and no side-force trim this is
    /// (β0, 0, 0, −C_yβ β0/C_L0) when C_lφ = 0.
    pub fn equilibrium(&self) -> Result<State, Case1967Error> {
        let lin = self.uncoupled_linear();
        let a = Matrix::from_fn(4, 4, |i, j| lin.a[(LATERAL[i], LATERAL[j])]);
        let c = Vector::from_fn(4, |i, _| -lin.constant[LATERAL[i]]);
        let x = a
            .lu()
            .solve(&c)
            .ok_or_else(|| Case1967Error::InvalidSetting {
                name: "equilibrium",
                reason: "the lateral matrix is singular (a zero root): no unique equilibrium"
                    .into(),
            })?;
        let mut state = State::zeros();
        for (i, &k) in LATERAL.iter().enumerate() {
            state[k] = x[i];
        }
        Ok(state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::tests::case_data;
    use crate::data::TimeUnitReading;

    fn condition(nu: f64, clphi: f64, beta0: f64) -> FlightCondition {
        FlightCondition {
            frequency_ratio_nu: nu,
            roll_stiffness_clphi: clphi,
            equilibrium_sideslip_rad: beta0,
        }
    }

    #[test]
    fn uncoupled_model_is_affine_and_matches_the_equations() {
        let data = case_data();
        let a2 = data.aircraft(2).unwrap();
        let m = Eq27Model::new(a2, &condition(2.0, 0.0, 0.1), &VariantSet::default()).unwrap();
        let lin = m.uncoupled_linear();
        let x = State::new(0.01, -0.002, 0.12, 0.003, -0.004, 0.2);
        let g = GustInputs {
            alpha_g: 0.03,
            alpha_g_rate: 0.01,
            beta_g: -0.02,
            p_g: 0.005,
        };
        let gv = Vector::from_vec(vec![g.alpha_g, g.alpha_g_rate, g.beta_g, g.p_g]);
        let xv = Vector::from_iterator(6, x.iter().copied());
        let affine = &lin.a * xv + &lin.g * gv + &lin.constant;
        let direct = m.derivative(&x, &g, 0.0);
        for i in 0..6 {
            assert!((affine[i] - direct[i]).abs() < 1e-14);
        }
        // Hand-written entries: Dβ row and Dφ = p̂.
        assert!((lin.a[(BETA, YAW_RATE)] + 1.0).abs() < 1e-15);
        assert!((lin.a[(BETA, BETA)] - a2.lateral.c_y_beta.value / (2.0 * 13.9)).abs() < 1e-15);
        assert!((lin.a[(PHI, ROLL_RATE)] - 1.0).abs() < 1e-15);
        // Gusts act only on α, q̂ (via α_g, α̇_g), and through β_g, p̂_g laterally.
        assert!(lin.g[(PHI, 3)] == 0.0 && lin.g[(ALPHA, 2)] == 0.0 && lin.g[(BETA, 0)] == 0.0);
        // Coupled terms: the difference κ = 1 − κ = 0 is the product terms.
        let d = m.derivative(&x, &g, 1.0) - direct;
        let (ia, ic, ie) = (2.7, 13.7, -3.1);
        let a_tot = x[ALPHA] + g.alpha_g;
        let roll = a_tot * (m.c_l_alpha_beta * (x[BETA] + g.beta_g) + m.c_l_alpha_r * x[YAW_RATE]);
        let yaw = a_tot * (m.c_n_alpha_p * (x[ROLL_RATE] + g.p_g));
        let det = ia * ic - ie * ie;
        assert!((d[ROLL_RATE] - (ic * roll + ie * yaw) / det).abs() < 1e-15);
        assert!((d[YAW_RATE] - (ie * roll + ia * yaw) / det).abs() < 1e-15);
    }

    #[test]
    fn equilibrium_sideslip() {
        let data = case_data();
        let a1 = data.aircraft(1).unwrap();
        let m = Eq27Model::new(a1, &condition(2.0, 0.0, 0.1), &VariantSet::default()).unwrap();
        let eq = m.equilibrium().unwrap();
        assert!((eq[BETA] - 0.1).abs() < 1e-12);
        assert!((eq[PHI] - 0.15 * 0.1 / 0.5).abs() < 1e-12);
        assert!(eq[ROLL_RATE].abs() < 1e-14 && eq[YAW_RATE].abs() < 1e-14);
        assert!(m.derivative(&eq, &GustInputs::default(), 1.0).norm() < 1e-14);
        let trimmed = VariantSet {
            beta0_side_force_trim: SideForceTrim::Y0,
            ..VariantSet::default()
        };
        let eq = Eq27Model::new(a1, &condition(2.0, 0.0, 0.1), &trimmed)
            .unwrap()
            .equilibrium()
            .unwrap();
        assert!(eq[PHI].abs() < 1e-12 && (eq[BETA] - 0.1).abs() < 1e-12);
    }

    #[test]
    fn readings_switch_the_coefficients() {
        let data = case_data();
        let a1 = data.aircraft(1).unwrap();
        let printed = VariantSet {
            clar_reading: DerivativeReading::AsPrinted,
            ..VariantSet::default()
        };
        let m = Eq27Model::new(a1, &condition(2.0, 0.0, 0.0), &printed).unwrap();
        assert_eq!(m.c_l_alpha_r, -0.92);
        let t = VariantSet {
            time_unit: TimeUnitReading::SemiSpanOverAirspeed,
            ..VariantSet::default()
        };
        assert!((t.time_unit_s(data.aircraft(2).unwrap()) - 0.150).abs() < 1e-15);
        assert_eq!(
            VariantSet::default().time_unit_s(data.aircraft(2).unwrap()),
            0.168
        );
    }
}
