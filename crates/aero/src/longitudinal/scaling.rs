//! Eq 6-37/6-38: the AVL model of Eq 6-36 made parametric in turbulence
//! intensity by the entry-by-entry ratio rule
//!
//! ```text
//! A_ij(I) = A_AVL,ij · P_ij(I) / P_ij(0)      (rows u̇, ẇ, q̇; columns u, w)
//! ```
//!
//! where P_ij(I) is the dissertation's own linear-model expression for entry
//! (i, j) (Eq 6-25…6-34) evaluated with the stability derivatives of the
//! fitted surfaces at trim, each a polynomial in I (Eq 6-7…6-9 for the trim
//! coefficients; [`TunnelCoefficients`]). Writing P_ij = c0 + c1·I + c2·I² + …,
//! A_k,ij = A_AVL,ij·c_k/c0 (Sec 6.2: "the relative effect of turbulence
//! intensity is maintained"). With the Table 4-13 terms P_ij is exactly
//! quadratic; an α·I term makes the α slopes linear in I (still quadratic
//! entries), and an α̇·I term makes the α̇ derivatives linear in I, so G below
//! and with it every entry is rational in I: then A(I) is the entries' Taylor
//! series about I = 0, to the degree at which the next term is negligible.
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
//! although the GenMAV's mass and inertia are not printed. Only the u and w
//! columns of rows u̇, ẇ, q̇ depend on I, as Eq 6-38 shows; a θ̇·I term, which
//! would make the q column depend on I, cannot be mapped (it must be dropped
//! explicitly).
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

use super::intensity_polynomial::IntensityPolynomial;
use super::response_derivatives::{CoefficientSurface, TunnelCoefficients};
use super::{LongitudinalError, LongitudinalStates};
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Signal, StateSpace};
use serde::{Deserialize, Serialize};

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
    pub fn regression_alpha(self, alpha_rad: f64) -> f64 {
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
    /// Coefficients c0, c1, c2, … of the normalized expression P_ij(I).
    pub expression: Vec<f64>,
    /// r_k = c_k/c0 (per %^k) for k = 1, 2, ….
    pub relative_per_pct: Vec<f64>,
    /// A_k,ij = A_AVL,ij·r_k for k = 1, 2, ….
    pub coefficients: Vec<f64>,
}

/// Eq 6-38 and how each parametric entry was obtained.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AvlScaling {
    /// A(I) = A0 + A1·I + A2·I² + … (I in %, reference 0), B(I) = B_AVL.
    pub model: ParametricStateSpace,
    pub entries: Vec<ScaledEntry>,
    /// When the α̇ derivatives depend on I the entries are rational in I
    /// (they sit in G): the degree of the Taylor series used, else `None`.
    pub series_degree: Option<usize>,
}

/// The trim coefficient of Eq 6-7…6-9 as a polynomial in I: the surface at
/// the derivative angle of attack with its I = 0 value replaced by `at_zero`.
fn trim_polynomial(at_zero: f64, surface: &CoefficientSurface, alpha: f64) -> IntensityPolynomial {
    let mut c = surface.value(alpha).padded(3);
    let mut coefficients = c.coefficients().to_vec();
    coefficients[0] = at_zero;
    c = IntensityPolynomial::from_coefficients(coefficients);
    c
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
    let p = EntryExpressions::new(tunnel, trim, conventions)?;
    let n = avl.n_states();
    let pairs = [
        (ix.u, ix.u, &p.p11),
        (ix.u, ix.w, &p.p12),
        (ix.w, ix.u, &p.p21),
        (ix.w, ix.w, &p.c22),
        (ix.q, ix.u, &p.p31),
        (ix.q, ix.w, &p.p32),
    ];
    let len = pairs
        .iter()
        .map(|(_, _, e)| e.coefficients().len())
        .max()
        .unwrap_or(3)
        .max(3);
    let mut a = vec![avl.a.clone()];
    a.extend((1..len).map(|_| Matrix::zeros(n, n)));
    let mut entries = Vec::with_capacity(pairs.len());
    for (row, col, expression) in pairs {
        let entry = scaled_entry(avl, row, col, expression.clone().padded(len))?;
        for (k, c) in entry.coefficients.iter().enumerate() {
            a[k + 1][(row, col)] = *c;
        }
        entries.push(entry);
    }
    Ok(AvlScaling {
        model: ParametricStateSpace {
            states: avl.states.clone(),
            inputs: avl.inputs.clone(),
            parameter: Signal::new("turbulence_intensity", "%"),
            parameter_reference: 0.0,
            a,
            b: vec![avl.b.clone()],
        },
        entries,
        series_degree: p.series_degree,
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
    p11: IntensityPolynomial,
    p12: IntensityPolynomial,
    p21: IntensityPolynomial,
    c22: IntensityPolynomial,
    p31: IntensityPolynomial,
    p32: IntensityPolynomial,
    series_degree: Option<usize>,
}

/// The stability derivatives at trim (Eq 6-25…6-34), each a polynomial in I:
/// partial derivatives of the fitted surfaces at the trim point.
struct TrimDerivatives {
    cl_t: IntensityPolynomial,
    cd_t: IntensityPolynomial,
    cm_t: IntensityPolynomial,
    /// CL_α, CD_α (without the α² term), CM_α, per the slope units.
    cl_alpha: IntensityPolynomial,
    cd_alpha: IntensityPolynomial,
    cm_alpha: IntensityPolynomial,
    /// CD_α²·α at the derivative angle of attack.
    cd_alpha2_a: f64,
    /// L_α̇, D_α̇, M_α̇ with the coupling signs.
    l_ad: IntensityPolynomial,
    d_ad: IntensityPolynomial,
    m_ad: IntensityPolynomial,
}

impl TrimDerivatives {
    fn new(
        tunnel: &TunnelCoefficients,
        trim: &TrimState,
        conventions: &ScalingConventions,
    ) -> Self {
        let units = conventions.slope_units;
        let k = units.slope_factor();
        let a = units.regression_alpha(trim.derivative_alpha_rad);
        let (cl, cd, cm) = (&tunnel.lift, &tunnel.drag, &tunnel.pitching_moment);
        let [sl, sd, sm] = conventions.alpha_dot_coupling.signs();
        // α̇ derivatives at trim, Eq 6-32…6-34 brackets [C_α̇ + C_α–α̇·α0].
        let alpha_dot =
            |s: &CoefficientSurface, sign: f64| s.alpha_dot_derivative(a).map(|c| sign * (c * k));
        Self {
            cl_t: trim_polynomial(trim.lift_coefficient, cl, a),
            cd_t: trim_polynomial(trim.drag_coefficient, cd, a),
            cm_t: trim_polynomial(trim.pitching_moment_coefficient, cm, a),
            cl_alpha: cl.alpha_derivative(a).map(|c| c * k),
            cd_alpha: cd.alpha_derivative_without_square(a).map(|c| c * k),
            cm_alpha: cm.alpha_derivative(a).map(|c| c * k),
            cd_alpha2_a: cd.alpha_squared() * a * k,
            l_ad: alpha_dot(cl, sl),
            d_ad: alpha_dot(cd, sd),
            m_ad: alpha_dot(cm, sm),
        }
    }
}

/// G = 1/(M + c·L_α̇ + s·D_α̇) as a polynomial in I: exact when the α̇
/// derivatives do not depend on I, else its Taylor series about I = 0 to the
/// degree at which the next term is below 1e-13 of G over the design's
/// intensities (with that degree).
fn g_series(
    denominator: IntensityPolynomial,
    intensity_max_pct: f64,
) -> Result<(IntensityPolynomial, Option<usize>), LongitudinalError> {
    const MAX_DEGREE: usize = 24;
    if denominator.is_constant() {
        let g = 1.0 / denominator.coefficient(0);
        return Ok((IntensityPolynomial::constant(g), None));
    }
    let series = denominator.reciprocal_series(MAX_DEGREE + 1);
    let g0 = series.coefficient(0).abs();
    let term = |k: usize| (series.coefficient(k) * intensity_max_pct.powi(k as i32)).abs();
    match (2..=MAX_DEGREE).find(|&n| term(n + 1) <= 1e-13 * g0) {
        Some(n) => Ok((series.truncated(n), Some(n))),
        None => Err(LongitudinalError::DivergentSeries {
            degree: MAX_DEGREE,
            intensity_max_pct,
            ratio: term(MAX_DEGREE + 1) / term(MAX_DEGREE).max(f64::MIN_POSITIVE),
        }),
    }
}

impl EntryExpressions {
    /// P11…P32 from the Table 4-13 surfaces at the trim state, with the
    /// chosen conventions.
    fn new(
        tunnel: &TunnelCoefficients,
        trim: &TrimState,
        conventions: &ScalingConventions,
    ) -> Result<Self, LongitudinalError> {
        let (c, s) = (trim.alpha_rad.cos(), trim.alpha_rad.sin());
        let (kappa_u, kappa_w) = match conventions.trim_velocity {
            TrimVelocity::BodyComponents => (c, s),
            TrimVelocity::FlightSpeedU0 => (1.0, s),
        };
        let d = TrimDerivatives::new(tunnel, trim, conventions);
        let constant = IntensityPolynomial::constant;

        let denominator = constant(trim.mass_time_s) + d.l_ad.clone() * c + d.d_ad.clone() * s;
        let (g, series_degree) = g_series(denominator, tunnel.intensity_max_pct)?;
        let k_coupling = (d.l_ad.clone() * s - d.d_ad.clone() * c).times(&g);
        let m_ad_g = d.m_ad.times(&g);
        let x_trim = d.cl_t.clone() * s - d.cd_t.clone() * c;
        let p21 = d.cl_t.clone() * c + d.cd_t.clone() * s;
        let x_cd_alpha2 = match conventions.x_alpha_form {
            XAlphaForm::Thesis => 1.0,
            XAlphaForm::Corrected => 2.0,
        };
        let x_alpha = (d.cl_alpha.clone() + d.cd_t.clone()) * s
            + (d.cl_t.clone() - (d.cd_alpha.clone() + constant(x_cd_alpha2 * d.cd_alpha2_a))) * c;
        let z_alpha_c = match conventions.z_alpha_form {
            ZAlphaForm::Thesis => (d.cd_t.clone() - d.cl_alpha.clone()) * c,
            ZAlphaForm::Corrected => (d.cl_alpha.clone() + d.cd_t.clone()) * -c,
        };
        let z_alpha =
            z_alpha_c + (d.cl_t.clone() - (d.cd_alpha.clone() + constant(2.0 * d.cd_alpha2_a))) * s;

        let c22 = z_alpha * (0.5 / kappa_u) - p21.clone() * kappa_w;
        let truncate = |p: IntensityPolynomial| match series_degree {
            Some(n) => p.truncated(n),
            None => p,
        };
        Ok(Self {
            p11: truncate(x_trim.clone() - p21.times(&k_coupling)),
            p12: truncate(x_trim * kappa_w + x_alpha * (0.5 / kappa_u) + c22.times(&k_coupling)),
            p31: truncate(d.cm_t.clone() - p21.times(&m_ad_g)),
            p32: truncate(
                d.cm_t * kappa_w + d.cm_alpha.map(|x| x * 0.5 / kappa_u) + c22.times(&m_ad_g),
            ),
            p21: truncate(p21),
            c22: truncate(c22),
            series_degree,
        })
    }
}

/// Entry (row, col) of Eq 6-38 from its expression p = c0 + c1·I + c2·I² + …:
/// A_k = A_AVL·c_k/c0 (c0 must not vanish).
fn scaled_entry(
    avl: &StateSpace,
    row: usize,
    col: usize,
    p: IntensityPolynomial,
) -> Result<ScaledEntry, LongitudinalError> {
    let expression = p.coefficients().to_vec();
    let c0 = expression[0];
    let scale = expression.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !c0.is_finite() || c0.abs() <= 1e-12 * scale {
        return Err(LongitudinalError::DegenerateEntry {
            rate: avl.states[row].name.clone(),
            state: avl.states[col].name.clone(),
            c0,
        });
    }
    let avl_value = avl.a[(row, col)];
    let relative: Vec<f64> = expression[1..].iter().map(|ck| ck / c0).collect();
    Ok(ScaledEntry {
        rate_of: avl.states[row].name.clone(),
        state: avl.states[col].name.clone(),
        avl_value,
        coefficients: relative.iter().map(|r| avl_value * r).collect(),
        relative_per_pct: relative,
        expression,
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// Table 4-13 as printed (OCR dots restored), the terms the scaling uses.
    pub(crate) fn printed_table_4_13() -> TunnelCoefficients {
        let terms = |constant, alpha, a2, ad, a_ad, i, i2| {
            CoefficientSurface::from_terms([
                ("1", constant),
                ("a", alpha),
                ("ad", ad),
                ("I", i),
                ("a*ad", a_ad),
                ("a^2", a2),
                ("I^2", i2),
            ])
            .unwrap()
        };
        TunnelCoefficients {
            lift: terms(0.660, 0.0723, 0.0, -0.0204, -5.85e-5, 0.145, -0.0326),
            drag: terms(0.0207, 0.00486, 1.16e-3, 6.93e-5, -2.24e-4, -4.24e-4, 0.0),
            pitching_moment: terms(-0.223, -0.0435, 0.0, 0.0124, 4.42e-4, 0.0105, 0.0),
            intensity_max_pct: 3.85,
            alpha_range_deg: [-10.0, 10.0],
            dropped: Vec::new(),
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
                e.coefficients[0],
                e.coefficients[1],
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
            .flat_map(|(e, (p1, p2))| [rel(e.coefficients[0], p1), rel(e.coefficients[1], p2)])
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
        assert!(rel(printed.entries[4].coefficients[1], -0.000338373) < 1e-5);
        assert!(rel(printed.entries[5].coefficients[1], 0.00267823) < 1e-5);
        // No α̇ coupling: the row-3 I² terms vanish; A31 c1 = −0.0337924.
        let none = run(ScalingConventions {
            alpha_dot_coupling: AlphaDotCoupling::Removed,
            ..d
        });
        assert_eq!(none.entries[4].coefficients[1], 0.0);
        assert!(rel(none.entries[4].coefficients[0], -0.0337924) < 1e-5);
        // The corrected Z bracket changes the w column (A22) but not A21.
        let corrected = run(ScalingConventions {
            z_alpha_form: ZAlphaForm::Corrected,
            ..d
        });
        assert_eq!(
            corrected.entries[2].coefficients[0],
            run(d).entries[2].coefficients[0]
        );
        assert!(rel(corrected.entries[3].coefficients[0], -0.444400260) > 0.01);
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
        let [cl, cd, cm] = tunnel.trim_at(SlopeUnits::NaturalAsIs.regression_alpha(alpha));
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
        assert!(rel(r.entries[0].coefficients[0], -0.00604509) < 2e-6);
        assert!(rel(r.entries[4].coefficients[1], 0.000338880) < 2e-6);
        assert!(rel(r.entries[5].coefficients[0], 0.558499) < 2e-6);
    }

    #[test]
    fn per_radian_convention_converts_angles_and_slopes() {
        let tunnel = printed_table_4_13();
        let alpha = 0.2_f64;
        // Per radian the angle enters the per-degree polynomials in degrees.
        let [cl, cd, _] = tunnel.trim_at(SlopeUnits::PerRadian.regression_alpha(alpha));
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
                .clone()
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

    /// A generating response surface: (term name, coefficient, its value at
    /// (α, α̇, I)), so the test evaluates the surface without the crate.
    type Truth = Vec<(&'static str, f64, fn(f64, f64, f64) -> f64)>;

    fn surface_of(truth: &Truth) -> CoefficientSurface {
        CoefficientSurface::from_terms(truth.iter().map(|(t, c, _)| (*t, *c))).unwrap()
    }

    fn evaluate(truth: &Truth, alpha: f64, alpha_dot: f64, intensity: f64) -> f64 {
        truth
            .iter()
            .map(|(_, c, f)| c * f(alpha, alpha_dot, intensity))
            .sum()
    }

    /// Eq 6-38 pointwise by the ratio rule, with every derivative a central
    /// finite difference of the generating surfaces (default conventions).
    fn ratio_rule_by_finite_differences(
        truths: [&Truth; 3],
        trim: &TrimState,
        intensity: f64,
    ) -> [f64; 6] {
        // Central differences are exact for these quadratic surfaces up to rounding.
        let h = 1e-2;
        let a_d = trim.derivative_alpha_rad;
        let at = |t: &Truth, a, ad, i| evaluate(t, a, ad, i);
        let d_alpha = |t: &Truth, i| (at(t, a_d + h, 0.0, i) - at(t, a_d - h, 0.0, i)) / (2.0 * h);
        let d_alpha_dot = |t: &Truth, i| (at(t, a_d, h, i) - at(t, a_d, -h, i)) / (2.0 * h);
        let [cl, cd, cm] = truths;
        let cd_a2 = (at(cd, a_d + h, 0.0, 0.0) - 2.0 * at(cd, a_d, 0.0, 0.0)
            + at(cd, a_d - h, 0.0, 0.0))
            / (h * h)
            / 2.0;
        let p = |i: f64| {
            let (c, s) = (trim.alpha_rad.cos(), trim.alpha_rad.sin());
            let trim_of =
                |t: &Truth, at_zero: f64| at_zero + at(t, a_d, 0.0, i) - at(t, a_d, 0.0, 0.0);
            let cl_t = trim_of(cl, trim.lift_coefficient);
            let cd_t = trim_of(cd, trim.drag_coefficient);
            let cm_t = trim_of(cm, trim.pitching_moment_coefficient);
            let (cl_a, cm_a) = (d_alpha(cl, i), d_alpha(cm, i));
            let cd_a = d_alpha(cd, i) - 2.0 * cd_a2 * a_d;
            let (l_ad, d_ad, m_ad) = (d_alpha_dot(cl, i), d_alpha_dot(cd, i), -d_alpha_dot(cm, i));
            let g = 1.0 / (trim.mass_time_s + c * l_ad + s * d_ad);
            let k = (s * l_ad - c * d_ad) * g;
            let x_t = s * cl_t - c * cd_t;
            let p21 = c * cl_t + s * cd_t;
            let x_a = s * (cl_a + cd_t) + c * (cl_t - cd_a - cd_a2 * a_d);
            let z_a = c * (cd_t - cl_a) + s * (cl_t - cd_a - 2.0 * cd_a2 * a_d);
            let c22 = z_a / (2.0 * c) - s * p21;
            [
                x_t - k * p21,
                s * x_t + x_a / (2.0 * c) + k * c22,
                p21,
                c22,
                cm_t - m_ad * g * p21,
                s * cm_t + cm_a / (2.0 * c) + m_ad * g * c22,
            ]
        };
        let (p0, pi) = (p(0.0), p(intensity));
        let avl = eq_6_36();
        let cells = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)];
        std::array::from_fn(|n| avl.a[cells[n]] * pi[n] / p0[n])
    }

    fn table_4_13_truth() -> [Truth; 3] {
        let one: fn(f64, f64, f64) -> f64 = |_, _, _| 1.0;
        let a: fn(f64, f64, f64) -> f64 = |a, _, _| a;
        let a2: fn(f64, f64, f64) -> f64 = |a, _, _| a * a;
        let ad: fn(f64, f64, f64) -> f64 = |_, ad, _| ad;
        let a_ad: fn(f64, f64, f64) -> f64 = |a, ad, _| a * ad;
        let i: fn(f64, f64, f64) -> f64 = |_, _, i| i;
        let i2: fn(f64, f64, f64) -> f64 = |_, _, i| i * i;
        let terms = |c: [f64; 7]| -> Truth {
            vec![
                ("1", c[0], one),
                ("a", c[1], a),
                ("a^2", c[2], a2),
                ("ad", c[3], ad),
                ("a*ad", c[4], a_ad),
                ("I", c[5], i),
                ("I^2", c[6], i2),
            ]
        };
        [
            terms([0.660, 0.0723, 0.0, -0.0204, -5.85e-5, 0.145, -0.0326]),
            terms([0.0207, 0.00486, 1.16e-3, 6.93e-5, -2.24e-4, -4.24e-4, 0.0]),
            terms([-0.223, -0.0435, 0.0, 0.0124, 4.42e-4, 0.0105, 0.0]),
        ]
    }

    /// Runs the scaling on `truths` and checks A(I) against the pointwise
    /// ratio rule at several intensities; returns the number of matrices.
    fn check_against_finite_differences(truths: &[Truth; 3], tolerance: f64) -> usize {
        let tunnel = TunnelCoefficients {
            lift: surface_of(&truths[0]),
            drag: surface_of(&truths[1]),
            pitching_moment: surface_of(&truths[2]),
            intensity_max_pct: 3.85,
            alpha_range_deg: [-10.0, 10.0],
            dropped: Vec::new(),
        };
        let trim = TrimState {
            derivative_alpha_rad: 0.05,
            ..s4()
        };
        let r =
            scale_avl_model(&eq_6_36(), &tunnel, &trim, &ScalingConventions::default()).unwrap();
        let cells = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)];
        for i in [0.0, 0.89, 2.0, 3.85] {
            let want =
                ratio_rule_by_finite_differences([&truths[0], &truths[1], &truths[2]], &trim, i);
            let got = r.model.a_at(i);
            for (n, cell) in cells.iter().enumerate() {
                assert!(
                    (got[*cell] - want[n]).abs() <= tolerance * want[n].abs(),
                    "I = {i}, entry {cell:?}: {} vs {}",
                    got[*cell],
                    want[n]
                );
            }
        }
        r.model.a.len()
    }

    #[test]
    fn any_intensity_term_follows_the_ratio_rule_by_finite_differences() {
        let ai: fn(f64, f64, f64) -> f64 = |a, _, i| a * i;
        let adi: fn(f64, f64, f64) -> f64 = |_, ad, i| ad * i;
        let i2: fn(f64, f64, f64) -> f64 = |_, _, i| i * i;
        // The printed Table 4-13 terms: quadratic in I.
        assert_eq!(
            check_against_finite_differences(&table_4_13_truth(), 1e-8),
            3
        );
        // α·I in CL and CM (turbulence changes the lift and moment slopes).
        let mut alpha_i = table_4_13_truth();
        alpha_i[0].push(("a*I", 4.0e-3, ai));
        alpha_i[2].push(("a*I", -2.5e-3, ai));
        assert_eq!(check_against_finite_differences(&alpha_i, 1e-8), 3);
        // I² in CD and CM.
        let mut squares = table_4_13_truth();
        squares[1].push(("I^2", 2.0e-4, i2));
        squares[2].push(("I^2", -1.5e-3, i2));
        assert_eq!(check_against_finite_differences(&squares, 1e-8), 3);
        // α̇·I in CL and CM: rational entries, a Taylor series of higher degree.
        let mut alpha_dot_i = table_4_13_truth();
        alpha_dot_i[0].push(("ad*I", 1.5e-3, adi));
        alpha_dot_i[2].push(("ad*I", -8.0e-4, adi));
        let degree = check_against_finite_differences(&alpha_dot_i, 1e-8) - 1;
        assert!(degree > 2, "degree {degree}");
    }
}
