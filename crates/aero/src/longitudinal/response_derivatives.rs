//! The fitted response surfaces of CL, CD and CM (Table 4-13, natural units:
//! α in deg, α̇ and θ̇ in deg/s, I in %) as the scaling of Eq 6-37 needs them:
//! every stability derivative of the tunnel-theory expressions (Eq 6-25…6-34)
//! is a partial derivative of the surface at the trim point, a polynomial in I.
//!
//! The trim point is α = α_d (the derivative angle of attack), α̇ = θ̇ = 0 and
//! the configuration factor (Λ_LE or Γ) = 0, where the linear model is derived
//! (Sec 6.1). Any term the stepwise regression keeps maps to these
//! derivatives, except one whose θ̇ derivative depends on I (`td*I`): that
//! would scale the q column of A, for which the ratio rule is not defined
//! (see [`LongitudinalError::UnmappableTerm`]).

use super::intensity_polynomial::IntensityPolynomial;
use super::LongitudinalError;
use crate::tunnel::{AerodynamicCoefficient, DynamicModel};
use serde::{Deserialize, Serialize};

/// One term c·α^p·α̇^q·θ̇^r·X^s·I^k of a fitted surface (X the configuration
/// factor), with its name in the regression tables.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfaceTerm {
    pub term: String,
    pub coefficient: f64,
    alpha: u32,
    alpha_dot: u32,
    theta_dot: u32,
    configuration: u32,
    intensity: u32,
}

impl SurfaceTerm {
    /// Parses a term name of the regression tables (`1`, `a`, `a*I`, `I^2`,
    /// `ad*td`; factor keys a, ad, td, I and the configuration factor L or G).
    pub fn parse(term: &str, coefficient: f64) -> Result<Self, LongitudinalError> {
        let mut t = Self {
            term: term.to_owned(),
            coefficient,
            alpha: 0,
            alpha_dot: 0,
            theta_dot: 0,
            configuration: 0,
            intensity: 0,
        };
        if term.trim() == "1" {
            return Ok(t);
        }
        for part in term.split('*') {
            let (key, power) = match part.trim().split_once('^') {
                Some((key, power)) => (key, power.parse::<u32>().ok()),
                None => (part.trim(), Some(1)),
            };
            let slot = match key {
                "a" => &mut t.alpha,
                "ad" => &mut t.alpha_dot,
                "td" => &mut t.theta_dot,
                "L" | "G" => &mut t.configuration,
                "I" => &mut t.intensity,
                _ => return Err(unknown_term(term)),
            };
            *slot += power.ok_or_else(|| unknown_term(term))?;
        }
        Ok(t)
    }

    /// ∂^d/∂α^d (d = `d_alpha`) and ∂^e/∂α̇^e (e = `d_alpha_dot` ≤ 1) of the
    /// term at α = `alpha`, α̇ = θ̇ = X = 0, without its I factor; `None` when
    /// it vanishes there.
    fn partial_without_intensity(&self, d_alpha: u32, d_alpha_dot: u32, alpha: f64) -> Option<f64> {
        if self.theta_dot > 0
            || self.configuration > 0
            || self.alpha_dot != d_alpha_dot
            || self.alpha < d_alpha
        {
            return None;
        }
        let falling: u32 = (self.alpha - d_alpha + 1..=self.alpha).product();
        let mut value = self.coefficient * f64::from(falling);
        for _ in d_alpha..self.alpha {
            value *= alpha;
        }
        Some(value)
    }

    /// Whether the θ̇ derivative of the term at trim depends on I.
    fn pitch_rate_derivative_depends_on_intensity(&self) -> bool {
        self.theta_dot == 1
            && self.intensity > 0
            && self.alpha_dot == 0
            && self.configuration == 0
            && self.coefficient != 0.0
    }
}

fn unknown_term(term: &str) -> LongitudinalError {
    LongitudinalError::UnknownTerm {
        term: term.to_owned(),
    }
}

/// One fitted coefficient (CL, CD or CM): its retained terms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoefficientSurface {
    pub terms: Vec<SurfaceTerm>,
}

impl CoefficientSurface {
    /// From `(term name, natural coefficient)` pairs.
    pub fn from_terms<'a>(
        terms: impl IntoIterator<Item = (&'a str, f64)>,
    ) -> Result<Self, LongitudinalError> {
        let terms = terms
            .into_iter()
            .map(|(t, c)| SurfaceTerm::parse(t, c))
            .collect::<Result<_, _>>()?;
        Ok(Self { terms })
    }

    /// ∂^d C/∂α^d · ∂^e C/∂α̇^e at α = `alpha`, α̇ = θ̇ = X = 0, as a polynomial
    /// in I (regression units), over the terms `keep` accepts.
    fn partial(
        &self,
        d_alpha: u32,
        d_alpha_dot: u32,
        alpha: f64,
        keep: impl Fn(&SurfaceTerm) -> bool,
    ) -> IntensityPolynomial {
        let mut p = IntensityPolynomial::constant(0.0);
        for t in self.terms.iter().filter(|t| keep(t)) {
            if let Some(v) = t.partial_without_intensity(d_alpha, d_alpha_dot, alpha) {
                p.add_to(t.intensity as usize, v);
            }
        }
        p
    }

    /// C(α, I) at zero rates and X = 0, as a polynomial in I.
    pub fn value(&self, alpha: f64) -> IntensityPolynomial {
        self.partial(0, 0, alpha, |_| true)
    }

    /// ∂C/∂α at α (all terms), a polynomial in I.
    pub fn alpha_derivative(&self, alpha: f64) -> IntensityPolynomial {
        self.partial(1, 0, alpha, |_| true)
    }

    /// ∂C/∂α at α without the α² term (whose contribution 2·C_α²·α the
    /// Eq 6-25/6-26 brackets write out separately, per convention).
    pub fn alpha_derivative_without_square(&self, alpha: f64) -> IntensityPolynomial {
        self.partial(1, 0, alpha, |t| !t.is_alpha_squared())
    }

    /// The pure α² coefficient C_α² (0 if dropped).
    pub fn alpha_squared(&self) -> f64 {
        self.terms
            .iter()
            .filter(|t| t.is_alpha_squared())
            .map(|t| t.coefficient)
            .sum()
    }

    /// ∂C/∂α̇ at α, a polynomial in I (Eq 6-32…6-34 brackets C_α̇ + C_α·α̇·α).
    pub fn alpha_dot_derivative(&self, alpha: f64) -> IntensityPolynomial {
        self.partial(0, 1, alpha, |_| true)
    }
}

impl SurfaceTerm {
    fn is_alpha_squared(&self) -> bool {
        self.alpha == 2
            && self.alpha_dot + self.theta_dot + self.configuration + self.intensity == 0
    }
}

/// CL, CD and CM surfaces of the sweep-family regression (Table 4-13), the
/// largest intensity of the design (for the series of a rational entry) and
/// the tested range of α (where a moment trim may be sought).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TunnelCoefficients {
    pub lift: CoefficientSurface,
    pub drag: CoefficientSurface,
    pub pitching_moment: CoefficientSurface,
    pub intensity_max_pct: f64,
    /// Lowest and highest α of the design [deg].
    pub alpha_range_deg: [f64; 2],
    /// Terms left out by request (`response: term`), for the notes.
    pub dropped: Vec<String>,
}

impl TunnelCoefficients {
    /// The surfaces of the fitted CL, CD and CM models, without the terms
    /// named in `drop` (which must be term names). A retained term that cannot
    /// be mapped (`td*I`) is an error naming it and the way out.
    pub fn from_models(
        models: &[DynamicModel],
        drop: &[String],
    ) -> Result<Self, LongitudinalError> {
        for name in drop {
            SurfaceTerm::parse(name, 0.0)?;
        }
        let mut dropped = Vec::new();
        let mut intensity_max_pct: f64 = 0.0;
        let mut alpha_range_deg = [f64::INFINITY, f64::NEG_INFINITY];
        let mut find =
            |c: AerodynamicCoefficient| -> Result<CoefficientSurface, LongitudinalError> {
                let m = models.iter().find(|m| m.coefficient == c).ok_or(
                    LongitudinalError::MissingResponse {
                        response: c.symbol(),
                    },
                )?;
                if let Some(i) = m.fit.surface.factor_index("I") {
                    let f = &m.fit.surface.factors()[i];
                    intensity_max_pct = intensity_max_pct.max(f.center + f.half_range);
                }
                if let Some(i) = m.fit.surface.factor_index("a") {
                    let f = &m.fit.surface.factors()[i];
                    alpha_range_deg[0] = alpha_range_deg[0].min(f.center - f.half_range);
                    alpha_range_deg[1] = alpha_range_deg[1].max(f.center + f.half_range);
                }
                let mut terms = Vec::new();
                for e in &m.fit.natural {
                    if drop.iter().any(|d| same_term(d, &e.term)) {
                        dropped.push(format!("{}: {}", c.symbol(), e.term));
                        continue;
                    }
                    terms.push((e.term.as_str(), e.statistics.estimate));
                }
                let surface = CoefficientSurface::from_terms(terms)?;
                check_mappable(c.symbol(), &surface)?;
                Ok(surface)
            };
        Ok(Self {
            lift: find(AerodynamicCoefficient::Lift)?,
            drag: find(AerodynamicCoefficient::Drag)?,
            pitching_moment: find(AerodynamicCoefficient::PitchingMoment)?,
            intensity_max_pct,
            alpha_range_deg,
            dropped,
        })
    }

    /// CL, CD, CM at α (regression units), I = 0 and zero rates.
    pub fn trim_at(&self, alpha: f64) -> [f64; 3] {
        [&self.lift, &self.drag, &self.pitching_moment].map(|s| s.value(alpha).coefficient(0))
    }
}

/// Whether two term names denote the same term (factor order free).
fn same_term(a: &str, b: &str) -> bool {
    match (SurfaceTerm::parse(a, 0.0), SurfaceTerm::parse(b, 0.0)) {
        (Ok(x), Ok(y)) => {
            (
                x.alpha,
                x.alpha_dot,
                x.theta_dot,
                x.configuration,
                x.intensity,
            ) == (
                y.alpha,
                y.alpha_dot,
                y.theta_dot,
                y.configuration,
                y.intensity,
            )
        }
        _ => false,
    }
}

fn check_mappable(response: &'static str, s: &CoefficientSurface) -> Result<(), LongitudinalError> {
    match s
        .terms
        .iter()
        .find(|t| t.pitch_rate_derivative_depends_on_intensity())
    {
        Some(t) => Err(LongitudinalError::UnmappableTerm {
            response,
            term: t.term.clone(),
            coefficient: t.coefficient,
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_are_partial_derivatives_in_intensity() {
        let s = CoefficientSurface::from_terms([
            ("1", 0.5),
            ("a", 0.07),
            ("a^2", 0.002),
            ("a*I", 0.004),
            ("ad", -0.02),
            ("a*ad", 1e-4),
            ("ad*I", 3e-3),
            ("I", 0.1),
            ("I^2", -0.03),
            ("L*a", 9.0),
            ("td", 0.5),
        ])
        .unwrap();
        let alpha = 3.0;
        // C(α, I) = 0.5 + 0.07α + 0.002α² + (0.1 + 0.004α)·I − 0.03·I².
        let v = s.value(alpha);
        assert!((v.coefficient(0) - (0.5 + 0.21 + 0.018)).abs() < 1e-15);
        assert!((v.coefficient(1) - (0.1 + 0.012)).abs() < 1e-15);
        assert_eq!(v.coefficient(2), -0.03);
        let d = s.alpha_derivative(alpha);
        assert!((d.coefficient(0) - (0.07 + 0.012)).abs() < 1e-15);
        assert_eq!(d.coefficient(1), 0.004);
        assert_eq!(
            s.alpha_derivative_without_square(alpha).coefficient(0),
            0.07
        );
        assert_eq!(s.alpha_squared(), 0.002);
        let ad = s.alpha_dot_derivative(alpha);
        assert!((ad.coefficient(0) - (-0.02 + 3e-4)).abs() < 1e-15);
        assert_eq!(ad.coefficient(1), 3e-3);
    }

    #[test]
    fn unknown_and_unmappable_terms_are_named() {
        let e = SurfaceTerm::parse("a*beta", 1.0).unwrap_err();
        assert!(e.to_string().contains("`a*beta`"), "{e}");
        let s = CoefficientSurface::from_terms([("1", 0.1), ("td*I", 2e-4)]).unwrap();
        let e = check_mappable("CM", &s).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("CM") && text.contains("`td*I`"), "{text}");
        assert!(text.contains("drop_terms"), "{text}");
        assert!(same_term("I*td", "td*I") && !same_term("td*I", "a*I"));
    }
}
