//! Eq 6-37/6-38: the AVL model of Eq 6-36 made parametric in turbulence
//! intensity by the entry-by-entry ratio rule
//!
//! ```text
//! A_ij(I) = A_AVL,ij · P_ij(I) / P_ij(0)      (rows u̇, ẇ, q̇; columns u, w)
//! ```
//!
//! where P_ij(I) is the dissertation's own linear-model expression for entry
//! (i, j) (Eq 6-25…6-34) evaluated with the Table 4-13 coefficients and the
//! I-dependent trim coefficients of Eq 6-7…6-9. P_ij is exactly quadratic in I,
//! so A1_ij = A_AVL,ij·c1/c0 and A2_ij = A_AVL,ij·c2/c0 (Sec 6.2: "the relative
//! effect of turbulence intensity is maintained").
//!
//! # Derivation of the entry expressions
//!
//! Solving Eq 6-25…6-27 for (u̇, ẇ, q̇) with Δα = Δw/u0 and Δα̇ = Δẇ/u0
//! (Eq 6-30/6-31) and writing c = cos α0, s = sin α0, κu = u0/V, κw = w0/V,
//! M = m·u0/(Q·S) (the "mass time"), and L_α̇, D_α̇, M_α̇ for the α̇ derivatives
//! at trim, every entry of the u and w columns is a constant factor times
//!
//! ```text
//! G   = 1/(M + c·L_α̇ + s·D_α̇),   K = (s·L_α̇ − c·D_α̇)·G
//! X_t = s·CL_t − c·CD_t,           P21 = c·CL_t + s·CD_t
//! P11 = X_t − K·P21
//! C22 = Z_α/(2κu) − κw·P21
//! P12 = κw·X_t + X_α/(2κu) + K·C22
//! P31 = CM_t − M_α̇·G·P21
//! P32 = κw·CM_t + CM_α/(2κu) + M_α̇·G·C22
//! ```
//!
//! with X_α, Z_α the ∆α brackets of Eq 6-25/6-26. The constant factors (ρ, S,
//! c_ref, m, I_y, g) cancel in the ratio, which is why the rule can be applied
//! although the GenMAV's mass and inertia are not printed. Only CL_t, CD_t and
//! CM_t carry I (the sweep model has no I cross terms with α, α̇ or θ̇), so only
//! the u and w columns of rows u̇, ẇ, q̇ depend on I, as Eq 6-38 shows.
//!
//! # Conventions
//!
//! Reproducing the printed Eq 6-38 to its printed digits needs the printed
//! formulas *with their slips* (Z_α bracket c·(CD_t − CL_α), Eq 6-25's single
//! CD_α²·α0, natural-unit slopes used as if per radian, u0 = V cos α0) and the
//! α̇ pitching coupling with the opposite sign to the printed Eq 6-34 (with the
//! printed sign the two row-3 I² coefficients come out with the wrong sign, for
//! any trim). Each is a [`ScalingConventions`] switch, so the physically
//! consistent alternatives can be selected and compared.

use super::{LongitudinalError, LongitudinalStates};
use crate::tunnel::{AerodynamicCoefficient, DynamicModel};
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Signal, StateSpace};
use serde::{Deserialize, Serialize};
use std::ops::{Add, Mul, Sub};

/// The Table 4-13 terms of one coefficient that the linear model uses, in the
/// regression's natural units (α in deg, α̇ in deg/s, I in %). Terms with the
/// configuration factor (Λ_LE or Γ) vanish because the model is derived for
/// Λ_LE = 0 (Sec 6.1); θ̇ terms enter only the q column, which is not scaled.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoefficientTerms {
    pub constant: f64,
    pub alpha_per_deg: f64,
    pub alpha_squared_per_deg2: f64,
    pub alpha_dot_per_deg_s: f64,
    /// The α–α̇ cross term, per deg per deg/s.
    pub alpha_alpha_dot: f64,
    pub intensity_per_pct: f64,
    pub intensity_squared_per_pct2: f64,
}

impl CoefficientTerms {
    /// The coefficient at α = `alpha` (regression units), I = 0, all rates 0.
    fn at_alpha(&self, alpha: f64) -> f64 {
        self.constant + self.alpha_per_deg * alpha + self.alpha_squared_per_deg2 * alpha * alpha
    }
}

/// CL, CD and CM terms of the sweep-family regression (Table 4-13).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TunnelCoefficients {
    pub lift: CoefficientTerms,
    pub drag: CoefficientTerms,
    pub pitching_moment: CoefficientTerms,
}

impl TunnelCoefficients {
    /// The terms of the fitted CL, CD and CM models (natural units). A retained
    /// I cross term with α, α̇ or θ̇ is an error: the ratio rule scales only the
    /// trim coefficients (a θ̇–I term, as in the dihedral model's CM, would make
    /// A(q̇, q) depend on I, which Eq 6-38 does not provide for).
    pub fn from_models(models: &[DynamicModel]) -> Result<Self, LongitudinalError> {
        let find = |c: AerodynamicCoefficient| -> Result<CoefficientTerms, LongitudinalError> {
            let m = models.iter().find(|m| m.coefficient == c).ok_or(
                LongitudinalError::MissingResponse {
                    response: c.symbol(),
                },
            )?;
            terms_of(m)
        };
        Ok(Self {
            lift: find(AerodynamicCoefficient::Lift)?,
            drag: find(AerodynamicCoefficient::Drag)?,
            pitching_moment: find(AerodynamicCoefficient::PitchingMoment)?,
        })
    }

    /// CL, CD, CM at α = `alpha_rad`, I = 0 and zero rates; `units` says how the
    /// angle enters the per-degree polynomials.
    pub fn trim_at(&self, alpha_rad: f64, units: SlopeUnits) -> [f64; 3] {
        let a = units.regression_alpha(alpha_rad);
        [
            self.lift.at_alpha(a),
            self.drag.at_alpha(a),
            self.pitching_moment.at_alpha(a),
        ]
    }
}

fn terms_of(m: &DynamicModel) -> Result<CoefficientTerms, LongitudinalError> {
    let response = m.coefficient.symbol();
    let configuration = m.family.configuration_factor().key();
    let required = |key: &str| {
        m.fit
            .natural_coefficient(key)
            .ok_or_else(|| LongitudinalError::MissingTerm {
                response,
                term: key.to_owned(),
            })
    };
    let optional = |key: &str| m.fit.natural_coefficient(key).unwrap_or(0.0);
    for e in &m.fit.natural {
        let factors: Vec<&str> = e.term.split('*').collect();
        let has_intensity = factors.iter().any(|f| *f == "I" || f.starts_with("I^"));
        let with_configuration = factors.contains(&configuration);
        let pure_intensity = e.term == "I" || e.term == "I^2";
        if has_intensity && !pure_intensity && !with_configuration && e.statistics.estimate != 0.0 {
            return Err(LongitudinalError::UnsupportedIntensityTerm {
                response,
                term: e.term.clone(),
                coefficient: e.statistics.estimate,
            });
        }
    }
    Ok(CoefficientTerms {
        constant: required("1")?,
        alpha_per_deg: required("a")?,
        alpha_squared_per_deg2: optional("a^2"),
        alpha_dot_per_deg_s: required("ad")?,
        alpha_alpha_dot: optional("a*ad"),
        intensity_per_pct: required("I")?,
        intensity_squared_per_pct2: optional("I^2"),
    })
}

/// How the natural-unit slopes of Table 4-13 enter the radian-based equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlopeUnits {
    /// As the dissertation evidently did: the per-deg and per-deg/s numbers are
    /// used as if they were per rad and per rad/s, and an angle in radians is
    /// put into the per-degree polynomials as it is (reproduces Eq 6-38; a fit
    /// with the slopes free returns the tabulated per-degree values).
    NaturalAsIs,
    /// Physically consistent: slopes converted to per rad and per rad/s
    /// (×180/π per angle), angles converted to degrees before they enter the
    /// polynomials.
    PerRadian,
}

impl SlopeUnits {
    /// Factor turning a per-degree (or per deg/s) slope into the one used.
    fn slope_factor(self) -> f64 {
        match self {
            SlopeUnits::NaturalAsIs => 1.0,
            SlopeUnits::PerRadian => 180.0 / std::f64::consts::PI,
        }
    }

    /// The number an angle in radians becomes in the regression polynomials.
    fn regression_alpha(self, alpha_rad: f64) -> f64 {
        match self {
            SlopeUnits::NaturalAsIs => alpha_rad,
            SlopeUnits::PerRadian => alpha_rad.to_degrees(),
        }
    }
}

/// The ∆α bracket of the Z equation (Eq 6-26).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ZAlphaForm {
    /// As printed: c·(CD_t − CL_α) + s·(CL_t − CD_α − 2·CD_α²·α). A derivation
    /// slip (Z = −L cos α − D sin α gives −c·(CL_α + CD_t)), but the one the
    /// published Eq 6-38 needs.
    Thesis,
    /// −c·(CL_α + CD_t) + s·(CL_t − CD_α − 2·CD_α²·α).
    Corrected,
}

/// The ∆α bracket of the X equation (Eq 6-25).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum XAlphaForm {
    /// As printed: s·(CL_α + CD_t) + c·(CL_t − CD_α − CD_α²·α).
    Thesis,
    /// With the factor 2 of ∂(CD_α²·α²)/∂α: c·(CL_t − CD_α − 2·CD_α²·α).
    Corrected,
}

/// Sign of the α̇ (∆ẇ/u0) coupling through the α̇ derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AlphaDotCoupling {
    /// As printed in Eq 6-32…6-34.
    AsPrinted,
    /// CM_α̇ coupling reversed (reproduces Eq 6-38 best: the row-3 I² terms
    /// +0.000345 and −0.00270 need it).
    PitchReversed,
    /// All α̇ derivatives reversed (CL_α̇ > 0, CM_α̇ < 0: the conventional signs;
    /// reproduces Eq 6-38 almost as well).
    AllReversed,
    /// No α̇ coupling (then the row-3 I² terms vanish).
    Removed,
}

impl AlphaDotCoupling {
    /// Signs applied to (L_α̇, D_α̇, M_α̇).
    fn signs(self) -> [f64; 3] {
        match self {
            AlphaDotCoupling::AsPrinted => [1.0, 1.0, 1.0],
            AlphaDotCoupling::PitchReversed => [1.0, 1.0, -1.0],
            AlphaDotCoupling::AllReversed => [-1.0, -1.0, -1.0],
            AlphaDotCoupling::Removed => [0.0, 0.0, 0.0],
        }
    }
}

/// Trim velocity components entering the ratio (through u0/V and w0/V).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimVelocity {
    /// u0 = V cos α0, w0 = V sin α0 (Eq 6-28/6-29).
    BodyComponents,
    /// u0 = V, w0 = V sin α0 (the small-angle reading; fits Eq 6-38 worse).
    FlightSpeedU0,
}

/// The convention switches of the scaling; `Default` is the set that
/// reproduces the published Eq 6-38.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ScalingConventions {
    pub slope_units: SlopeUnits,
    pub z_alpha_form: ZAlphaForm,
    pub x_alpha_form: XAlphaForm,
    pub alpha_dot_coupling: AlphaDotCoupling,
    pub trim_velocity: TrimVelocity,
}

impl Default for ScalingConventions {
    fn default() -> Self {
        Self {
            slope_units: SlopeUnits::NaturalAsIs,
            z_alpha_form: ZAlphaForm::Thesis,
            x_alpha_form: XAlphaForm::Thesis,
            alpha_dot_coupling: AlphaDotCoupling::PitchReversed,
            trim_velocity: TrimVelocity::BodyComponents,
        }
    }
}

/// The trim state the expressions are evaluated at. None of it is printed in
/// the dissertation (see the step's parameters for the calibrated values).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrimState {
    /// α0 in the sines and cosines of Eq 6-25…6-34.
    pub alpha_rad: f64,
    /// M = m·u0/(Q·S_ref): enters only next to the α̇ derivatives (through G).
    pub mass_time_s: f64,
    /// CL_trim, CD_trim, CM_trim at I = 0 (Eq 6-7…6-9 without the I terms).
    pub lift_coefficient: f64,
    pub drag_coefficient: f64,
    pub pitching_moment_coefficient: f64,
    /// α at which the α-dependent derivative terms (α–α̇ cross terms, CD_α²·α)
    /// are evaluated, in radians (entered per [`SlopeUnits`]).
    pub derivative_alpha_rad: f64,
}

/// α0 from the AVL entry A(u̇, q) = −w0 + X_q ≈ −V sin α0 (X_q neglected: the
/// tunnel-theory X_q changes α0 by only about 0.01°), for the a-priori trim.
pub fn trim_alpha_from_avl(
    avl: &StateSpace,
    flight_speed_m_s: f64,
) -> Result<f64, LongitudinalError> {
    let s = LongitudinalStates::of(&avl.states)?;
    let x_q = avl.a[(s.u, s.q)];
    let ratio = -x_q / flight_speed_m_s;
    if !ratio.is_finite() || !(-1.0..=1.0).contains(&ratio) {
        return Err(LongitudinalError::InvalidValue {
            what: "−A(u̇, q)/V (the sine of the trim angle of attack)",
            expected: "within [−1, 1]",
            value: ratio,
        });
    }
    Ok(ratio.asin())
}

/// One scaled entry of Eq 6-38 with its diagnostics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScaledEntry {
    /// The state whose derivative the row gives (`u` for u̇).
    pub rate_of: String,
    /// The state of the column.
    pub state: String,
    /// A_AVL entry (Eq 6-36) = the constant of Eq 6-38.
    pub avl_value: f64,
    /// Coefficients c0, c1, c2 of the normalized expression P_ij(I).
    pub expression: [f64; 3],
    /// r1 = c1/c0 (per %) and r2 = c2/c0 (per %²).
    pub relative_linear_per_pct: f64,
    pub relative_quadratic_per_pct2: f64,
    /// A1_ij = A_AVL,ij·r1 and A2_ij = A_AVL,ij·r2.
    pub linear_coefficient: f64,
    pub quadratic_coefficient: f64,
}

/// Eq 6-38 and how each parametric entry was obtained.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AvlScaling {
    /// A(I) = A0 + A1·I + A2·I² (I in %, reference 0), B(I) = B_AVL.
    pub model: ParametricStateSpace,
    pub entries: Vec<ScaledEntry>,
}

/// A polynomial c0 + c1·I + c2·I² (every expression of the scaling is one).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Quadratic([f64; 3]);

impl Quadratic {
    fn constant(c: f64) -> Self {
        Self([c, 0.0, 0.0])
    }
}

impl Add for Quadratic {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self([self.0[0] + o.0[0], self.0[1] + o.0[1], self.0[2] + o.0[2]])
    }
}

impl Sub for Quadratic {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + o * -1.0
    }
}

impl Mul<f64> for Quadratic {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        Self(self.0.map(|c| c * k))
    }
}

/// The trim coefficient of Eq 6-7…6-9 as a polynomial in I.
fn trim_polynomial(at_zero: f64, terms: &CoefficientTerms) -> Quadratic {
    Quadratic([
        at_zero,
        terms.intensity_per_pct,
        terms.intensity_squared_per_pct2,
    ])
}

/// Eq 6-38 from the AVL model (Eq 6-36), the regression (Table 4-13) and a
/// trim state, by the ratio rule of Eq 6-37 (module documentation).
pub fn scale_avl_model(
    avl: &StateSpace,
    tunnel: &TunnelCoefficients,
    trim: &TrimState,
    conventions: &ScalingConventions,
) -> Result<AvlScaling, LongitudinalError> {
    let ix = LongitudinalStates::of(&avl.states)?;
    check_trim_is_finite(trim)?;
    let p = EntryExpressions::new(tunnel, trim, conventions);
    let n = avl.n_states();
    let mut a1 = Matrix::zeros(n, n);
    let mut a2 = Matrix::zeros(n, n);
    let mut entries = Vec::with_capacity(6);
    for (row, col, p) in [
        (ix.u, ix.u, p.p11),
        (ix.u, ix.w, p.p12),
        (ix.w, ix.u, p.p21),
        (ix.w, ix.w, p.c22),
        (ix.q, ix.u, p.p31),
        (ix.q, ix.w, p.p32),
    ] {
        let entry = scaled_entry(avl, row, col, p)?;
        a1[(row, col)] = entry.linear_coefficient;
        a2[(row, col)] = entry.quadratic_coefficient;
        entries.push(entry);
    }
    Ok(AvlScaling {
        model: ParametricStateSpace {
            states: avl.states.clone(),
            inputs: avl.inputs.clone(),
            parameter: Signal::new("turbulence_intensity", "%"),
            parameter_reference: 0.0,
            a: vec![avl.a.clone(), a1, a2],
            b: vec![avl.b.clone()],
        },
        entries,
    })
}

/// Every number of the trim state must be finite.
fn check_trim_is_finite(trim: &TrimState) -> Result<(), LongitudinalError> {
    for (what, value) in [
        ("the trim angle of attack α0 [rad]", trim.alpha_rad),
        ("the mass time M [s]", trim.mass_time_s),
        ("CL_trim", trim.lift_coefficient),
        ("CD_trim", trim.drag_coefficient),
        ("CM_trim", trim.pitching_moment_coefficient),
        (
            "the derivative angle of attack [rad]",
            trim.derivative_alpha_rad,
        ),
    ] {
        if !value.is_finite() {
            return Err(LongitudinalError::InvalidValue {
                what,
                expected: "a number",
                value,
            });
        }
    }
    Ok(())
}

/// The entry expressions P_ij(I) of the u and w columns (module documentation).
struct EntryExpressions {
    p11: Quadratic,
    p12: Quadratic,
    p21: Quadratic,
    c22: Quadratic,
    p31: Quadratic,
    p32: Quadratic,
}

impl EntryExpressions {
    /// P11…P32 from the Table 4-13 terms at the trim state, with the chosen
    /// conventions.
    fn new(
        tunnel: &TunnelCoefficients,
        trim: &TrimState,
        conventions: &ScalingConventions,
    ) -> Self {
        let (c, s) = (trim.alpha_rad.cos(), trim.alpha_rad.sin());
        let (kappa_u, kappa_w) = match conventions.trim_velocity {
            TrimVelocity::BodyComponents => (c, s),
            TrimVelocity::FlightSpeedU0 => (1.0, s),
        };
        let units = conventions.slope_units;
        let k = units.slope_factor();
        let a = units.regression_alpha(trim.derivative_alpha_rad);
        let (cl, cd, cm) = (&tunnel.lift, &tunnel.drag, &tunnel.pitching_moment);

        let cl_t = trim_polynomial(trim.lift_coefficient, cl);
        let cd_t = trim_polynomial(trim.drag_coefficient, cd);
        let cm_t = trim_polynomial(trim.pitching_moment_coefficient, cm);
        let one = Quadratic::constant(1.0);

        // α slopes and the CD_α²·α term (per rad after the unit factor).
        let (cl_alpha, cd_alpha, cm_alpha) = (
            cl.alpha_per_deg * k,
            cd.alpha_per_deg * k,
            cm.alpha_per_deg * k,
        );
        let cd_alpha2_a = cd.alpha_squared_per_deg2 * a * k;
        // α̇ derivatives at trim, Eq 6-32…6-34 brackets [C_α̇ + C_α–α̇·α0].
        let [sl, sd, sm] = conventions.alpha_dot_coupling.signs();
        let alpha_dot = |t: &CoefficientTerms| (t.alpha_dot_per_deg_s + t.alpha_alpha_dot * a) * k;
        let (l_ad, d_ad, m_ad) = (sl * alpha_dot(cl), sd * alpha_dot(cd), sm * alpha_dot(cm));

        let g = 1.0 / (trim.mass_time_s + c * l_ad + s * d_ad);
        let k_coupling = (s * l_ad - c * d_ad) * g;
        let x_trim = cl_t * s - cd_t * c;
        let p21 = cl_t * c + cd_t * s;
        let x_cd_alpha2 = match conventions.x_alpha_form {
            XAlphaForm::Thesis => 1.0,
            XAlphaForm::Corrected => 2.0,
        };
        let x_alpha =
            (one * cl_alpha + cd_t) * s + (cl_t - one * (cd_alpha + x_cd_alpha2 * cd_alpha2_a)) * c;
        let z_alpha_c = match conventions.z_alpha_form {
            ZAlphaForm::Thesis => (cd_t - one * cl_alpha) * c,
            ZAlphaForm::Corrected => (one * cl_alpha + cd_t) * -c,
        };
        let z_alpha = z_alpha_c + (cl_t - one * (cd_alpha + 2.0 * cd_alpha2_a)) * s;

        let c22 = z_alpha * (0.5 / kappa_u) - p21 * kappa_w;
        Self {
            p11: x_trim - p21 * k_coupling,
            p12: x_trim * kappa_w + x_alpha * (0.5 / kappa_u) + c22 * k_coupling,
            p21,
            c22,
            p31: cm_t - p21 * (m_ad * g),
            p32: cm_t * kappa_w + one * (cm_alpha * 0.5 / kappa_u) + c22 * (m_ad * g),
        }
    }
}

/// Entry (row, col) of Eq 6-38 from its expression p = c0 + c1·I + c2·I²:
/// A1 = A_AVL·c1/c0, A2 = A_AVL·c2/c0 (c0 must not vanish).
fn scaled_entry(
    avl: &StateSpace,
    row: usize,
    col: usize,
    p: Quadratic,
) -> Result<ScaledEntry, LongitudinalError> {
    let [c0, c1, c2] = p.0;
    let scale = p.0.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !c0.is_finite() || c0.abs() <= 1e-12 * scale {
        return Err(LongitudinalError::DegenerateEntry {
            rate: avl.states[row].name.clone(),
            state: avl.states[col].name.clone(),
            c0,
        });
    }
    let avl_value = avl.a[(row, col)];
    let (r1, r2) = (c1 / c0, c2 / c0);
    Ok(ScaledEntry {
        rate_of: avl.states[row].name.clone(),
        state: avl.states[col].name.clone(),
        avl_value,
        expression: [c0, c1, c2],
        relative_linear_per_pct: r1,
        relative_quadratic_per_pct2: r2,
        linear_coefficient: avl_value * r1,
        quadratic_coefficient: avl_value * r2,
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// Table 4-13 as printed (OCR dots restored), the terms the scaling uses.
    pub(crate) fn printed_table_4_13() -> TunnelCoefficients {
        let terms = |constant, alpha, a2, ad, a_ad, i, i2| CoefficientTerms {
            constant,
            alpha_per_deg: alpha,
            alpha_squared_per_deg2: a2,
            alpha_dot_per_deg_s: ad,
            alpha_alpha_dot: a_ad,
            intensity_per_pct: i,
            intensity_squared_per_pct2: i2,
        };
        TunnelCoefficients {
            lift: terms(0.660, 0.0723, 0.0, -0.0204, -5.85e-5, 0.145, -0.0326),
            drag: terms(0.0207, 0.00486, 1.16e-3, 6.93e-5, -2.24e-4, -4.24e-4, 0.0),
            pitching_moment: terms(-0.223, -0.0435, 0.0, 0.0124, 4.42e-4, 0.0105, 0.0),
        }
    }

    pub(crate) fn eq_6_36() -> StateSpace {
        let states = ["u", "w", "q", "theta"]
            .iter()
            .zip(["m/s", "m/s", "rad/s", "rad"])
            .map(|(n, u)| Signal::new(n, u))
            .collect();
        #[rustfmt::skip]
        let a = Matrix::from_row_slice(4, 4, &[
            -0.0232, 0.9007, -2.515, -9.81,
            -1.0483, -2.9010, 12.31, 0.0,
            0.7266, -17.93, -6.222, 0.0,
            0.0, 0.0, 1.0, 0.0,
        ]);
        let b = Matrix::from_column_slice(4, 1, &[-0.0105, 0.1302, 3.798, 0.0]);
        StateSpace::new(states, vec![Signal::new("delta_e", "rad")], a, b).unwrap()
    }

    /// Reference set S4 of the analysis notes (calibrated, not derived).
    pub(crate) fn s4() -> TrimState {
        TrimState {
            alpha_rad: 0.195446,
            mass_time_s: 3.755191,
            lift_coefficient: 0.671178,
            drag_coefficient: 0.021956,
            pitching_moment_coefficient: -0.225770,
            derivative_alpha_rad: 0.0,
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn printed_coefficients_give_the_appendix_values() {
        let r = scale_avl_model(
            &eq_6_36(),
            &printed_table_4_13(),
            &s4(),
            &ScalingConventions::default(),
        )
        .unwrap();
        // Analysis notes, appendix "Reference set S4, to nine significant
        // figures": (c0, c1, c2, A1, A2) for A11, A12, A21, A22, A31, A32.
        let reference: [[f64; 5]; 6] = [
            [
                0.109522431,
                0.0287288839,
                -0.00636555362,
                -0.00608560364,
                0.00134840728,
            ],
            [
                0.363714784,
                0.0780220395,
                -0.0175327349,
                0.193213073,
                -0.0434179062,
            ],
            [
                0.662663489,
                0.142157025,
                -0.0319793336,
                -0.224885196,
                0.0505896823,
            ],
            [
                -0.0879073734,
                -0.0134664114,
                0.00298355261,
                -0.444400260,
                0.0984591597,
            ],
            [
                -0.223570106,
                0.0109719293,
                -0.000106164193,
                -0.0356586307,
                0.000345032277,
            ],
            [
                -0.0657257504,
                0.00208384812,
                -9.90472348e-6,
                0.568474251,
                -0.00270201087,
            ],
        ];
        for (e, want) in r.entries.iter().zip(reference) {
            let got = [
                e.expression[0],
                e.expression[1],
                e.expression[2],
                e.linear_coefficient,
                e.quadratic_coefficient,
            ];
            for (g, w) in got.iter().zip(want) {
                assert!(
                    rel(*g, w) < 5e-9,
                    "A({}, {}): {g} vs {w}",
                    e.rate_of,
                    e.state
                );
            }
        }
        // Only the six entries depend on I; A0 and B are the AVL model.
        let m = &r.model;
        assert_eq!(m.a[0], eq_6_36().a);
        assert_eq!(m.b, vec![eq_6_36().b]);
        let nonzero = m.a[1].iter().filter(|x| **x != 0.0).count();
        assert_eq!(nonzero, 6);
        assert_eq!(m.a[1].column(2).amax() + m.a[1].column(3).amax(), 0.0);
    }

    #[test]
    fn printed_coefficients_reproduce_printed_eq_6_38_digits() {
        let r = scale_avl_model(
            &eq_6_36(),
            &printed_table_4_13(),
            &s4(),
            &ScalingConventions::default(),
        )
        .unwrap();
        // Printed Eq 6-38 I and I² coefficients; worst relative error 0.12 %
        // (analysis notes §2.5).
        let printed = [
            (-0.00608, 0.00135),
            (0.193, -0.0434),
            (-0.2249, 0.0506),
            (-0.444, 0.0985),
            (-0.0357, 0.000345),
            (0.568, -0.00270),
        ];
        let worst = r
            .entries
            .iter()
            .zip(printed)
            .flat_map(|(e, (p1, p2))| {
                [
                    rel(e.linear_coefficient, p1),
                    rel(e.quadratic_coefficient, p2),
                ]
            })
            .fold(0.0f64, f64::max);
        assert!(
            worst < 0.0013 && worst > 0.001,
            "worst relative error {worst}"
        );
    }

    #[test]
    fn convention_switches_change_what_the_notes_say() {
        let run = |conventions: ScalingConventions| {
            scale_avl_model(&eq_6_36(), &printed_table_4_13(), &s4(), &conventions).unwrap()
        };
        let d = ScalingConventions::default();
        // Printed α̇ sign: row-3 I² coefficients −0.000338373 and +0.00267823.
        let printed = run(ScalingConventions {
            alpha_dot_coupling: AlphaDotCoupling::AsPrinted,
            ..d
        });
        assert!(rel(printed.entries[4].quadratic_coefficient, -0.000338373) < 1e-5);
        assert!(rel(printed.entries[5].quadratic_coefficient, 0.00267823) < 1e-5);
        // No α̇ coupling: the row-3 I² terms vanish; A31 c1 = −0.0337924.
        let none = run(ScalingConventions {
            alpha_dot_coupling: AlphaDotCoupling::Removed,
            ..d
        });
        assert_eq!(none.entries[4].quadratic_coefficient, 0.0);
        assert!(rel(none.entries[4].linear_coefficient, -0.0337924) < 1e-5);
        // The corrected Z bracket changes the w column (A22) but not A21.
        let corrected = run(ScalingConventions {
            z_alpha_form: ZAlphaForm::Corrected,
            ..d
        });
        assert_eq!(
            corrected.entries[2].linear_coefficient,
            run(d).entries[2].linear_coefficient
        );
        assert!(rel(corrected.entries[3].linear_coefficient, -0.444400260) > 0.01);
        // The X_α factor on CD_α²·α is irrelevant at α = 0 (notes §2.3).
        let x2 = run(ScalingConventions {
            x_alpha_form: XAlphaForm::Corrected,
            ..d
        });
        assert_eq!(x2.model, run(d).model);
    }

    #[test]
    fn a_priori_trim_matches_the_notes() {
        // α0 from A(1,3): 0.194689; trims from Table 4-13 at that number (as a
        // per-degree input); A11 c1 = −0.00604509, A31 c2 = 0.000338880.
        let alpha = trim_alpha_from_avl(&eq_6_36(), 13.0).unwrap();
        assert!((alpha - 0.194689).abs() < 1e-6, "{alpha}");
        let tunnel = printed_table_4_13();
        let [cl, cd, cm] = tunnel.trim_at(alpha, SlopeUnits::NaturalAsIs);
        let trim = TrimState {
            alpha_rad: alpha,
            mass_time_s: 3.755191,
            lift_coefficient: cl,
            drag_coefficient: cd,
            pitching_moment_coefficient: cm,
            derivative_alpha_rad: alpha,
        };
        let r =
            scale_avl_model(&eq_6_36(), &tunnel, &trim, &ScalingConventions::default()).unwrap();
        assert!(rel(r.entries[0].linear_coefficient, -0.00604509) < 2e-6);
        assert!(rel(r.entries[4].quadratic_coefficient, 0.000338880) < 2e-6);
        assert!(rel(r.entries[5].linear_coefficient, 0.558499) < 2e-6);
    }

    #[test]
    fn per_radian_convention_converts_angles_and_slopes() {
        let tunnel = printed_table_4_13();
        let alpha = 0.2_f64;
        // Per radian the angle enters the per-degree polynomials in degrees.
        let [cl, cd, _] = tunnel.trim_at(alpha, SlopeUnits::PerRadian);
        let deg = alpha.to_degrees();
        assert!((cl - (0.660 + 0.0723 * deg)).abs() < 1e-12);
        assert!((cd - (0.0207 + 0.00486 * deg + 1.16e-3 * deg * deg)).abs() < 1e-12);
        // Slopes ×180/π: with the α̇ coupling removed and α = 0 in the cross
        // terms, A22's expression is the thesis one with CL_α, CD_α ×57.3.
        let conventions = |slope_units| ScalingConventions {
            slope_units,
            alpha_dot_coupling: AlphaDotCoupling::Removed,
            ..ScalingConventions::default()
        };
        let run = |units| {
            scale_avl_model(&eq_6_36(), &tunnel, &s4(), &conventions(units))
                .unwrap()
                .entries[3]
                .expression
        };
        let (natural, radian) = (run(SlopeUnits::NaturalAsIs), run(SlopeUnits::PerRadian));
        let t = s4();
        let (c, s) = (t.alpha_rad.cos(), t.alpha_rad.sin());
        let k = 180.0 / std::f64::consts::PI;
        let shift = (-c * 0.0723 * (k - 1.0) - s * 0.00486 * (k - 1.0)) / (2.0 * c);
        assert!((radian[0] - natural[0] - shift).abs() < 1e-12);
        assert_eq!(radian[1], natural[1]);
    }

    #[test]
    fn degenerate_entry_is_an_error() {
        let mut trim = s4();
        // P21 = c·CL_t + s·CD_t = 0 at I = 0.
        trim.drag_coefficient =
            -trim.lift_coefficient * trim.alpha_rad.cos() / trim.alpha_rad.sin();
        let e = scale_avl_model(
            &eq_6_36(),
            &printed_table_4_13(),
            &trim,
            &ScalingConventions::default(),
        )
        .unwrap_err();
        assert!(
            matches!(e, LongitudinalError::DegenerateEntry { ref rate, .. } if rate == "w"),
            "{e}"
        );
    }
}
