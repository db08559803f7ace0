//! CL and CM against turbulence intensity at fixed states and configuration
//! (Figures 4-10 and 4-11).

use super::dynamic_analysis::{AerodynamicCoefficient, DynamicFactor, DynamicFamily, DynamicModel};
use super::TunnelError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Where a section through a fitted model is taken: fixed natural values of every factor
/// but I, and the plotted intensity range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionConditions {
    /// Natural value per factor key (`a`, `L` or `G`, `ad`, `td`).
    pub fixed: BTreeMap<String, f64>,
    pub intensity_min_pct: f64,
    pub intensity_max_pct: f64,
    /// Number of evenly spaced intensities, ends included.
    pub points: usize,
}

impl SectionConditions {
    fn stated(configuration: (DynamicFactor, f64)) -> Self {
        let fixed = [
            (DynamicFactor::AngleOfAttack, 5.0),
            (DynamicFactor::AlphaDot, 0.0),
            (DynamicFactor::ThetaDot, 0.0),
            configuration,
        ]
        .into_iter()
        .map(|(f, v)| (f.key().to_owned(), v))
        .collect();
        Self {
            fixed,
            intensity_min_pct: 0.0,
            intensity_max_pct: 5.0,
            points: 101,
        }
    }

    /// Figure 4-10 as stated in Sec 4.2.3.1: α = 5°, α̇ = 0, θ̇ = 0, Λ_LE = 30°, I = 0…5 %.
    pub fn figure_4_10() -> Self {
        Self::stated((DynamicFactor::SweepLe, 30.0))
    }

    /// Figure 4-11 as stated in Sec 4.2.3.2: α = 5°, α̇ = 0, θ̇ = 0, Γ = 5°, I = 0…5 %.
    pub fn figure_4_11() -> Self {
        Self::stated((DynamicFactor::Dihedral, 5.0))
    }

    /// The plotted intensities.
    pub fn intensities_pct(&self) -> Vec<f64> {
        let n = self.points.max(2);
        let step = (self.intensity_max_pct - self.intensity_min_pct) / (n - 1) as f64;
        (0..n)
            .map(|i| self.intensity_min_pct + step * i as f64)
            .collect()
    }
}

/// Location and value of a maximum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CurveExtremum {
    pub intensity_pct: f64,
    pub value: f64,
}

/// One coefficient along the section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionCurve {
    pub coefficient: AerodynamicCoefficient,
    /// p with value = Σ p[k]·I^k (I in %), exact for the fitted quadratic.
    pub polynomial: Vec<f64>,
    /// Values at the section's intensities.
    pub values: Vec<f64>,
    /// Maximum of the curve in closed form, I* = −p1/(2 p2), value p0 − p1²/(4 p2), when
    /// the curve is a concave quadratic (reported even if I* lies outside the plotted range).
    pub maximum: Option<CurveExtremum>,
}

/// Figure 4-10 or 4-11: CL and CM against I.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TurbulenceResponseCurves {
    pub family: DynamicFamily,
    pub conditions: SectionConditions,
    pub intensity_pct: Vec<f64>,
    pub lift: SectionCurve,
    pub pitching_moment: SectionCurve,
}

/// CL and CM of the fitted natural models along I at the given conditions.
pub fn turbulence_response_curves(
    lift: &DynamicModel,
    pitching_moment: &DynamicModel,
    conditions: &SectionConditions,
) -> Result<TurbulenceResponseCurves, TunnelError> {
    let expect = |m: &DynamicModel, c: AerodynamicCoefficient| {
        if m.coefficient == c && m.family == lift.family {
            Ok(())
        } else {
            Err(TunnelError::ModelMismatch(format!(
                "expected a {} model of the {} family, got {} of the {} family",
                c.symbol(),
                lift.family.name(),
                m.coefficient.symbol(),
                m.family.name()
            )))
        }
    };
    expect(lift, AerodynamicCoefficient::Lift)?;
    expect(pitching_moment, AerodynamicCoefficient::PitchingMoment)?;
    let intensity_pct = conditions.intensities_pct();
    Ok(TurbulenceResponseCurves {
        family: lift.family,
        conditions: conditions.clone(),
        lift: section(lift, conditions, &intensity_pct)?,
        pitching_moment: section(pitching_moment, conditions, &intensity_pct)?,
        intensity_pct,
    })
}

fn section(
    model: &DynamicModel,
    conditions: &SectionConditions,
    intensity_pct: &[f64],
) -> Result<SectionCurve, TunnelError> {
    let surface = &model.fit.surface;
    let free_key = DynamicFactor::TurbulenceIntensity.key();
    let free = surface
        .factor_index(free_key)
        .ok_or_else(|| TunnelError::MissingCondition {
            key: free_key.to_owned(),
            free: free_key.to_owned(),
        })?;
    let point = surface
        .factors()
        .iter()
        .enumerate()
        .map(|(i, f)| match (i == free, conditions.fixed.get(&f.key)) {
            (true, _) => Ok(0.0),
            (false, Some(&v)) => Ok(v),
            (false, None) => Err(TunnelError::MissingCondition {
                key: f.key.clone(),
                free: free_key.to_owned(),
            }),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let polynomial = surface.section_polynomial(
        &model.fit.terms,
        &model.fit.natural_coefficients(),
        free,
        &point,
    )?;
    let values = intensity_pct
        .iter()
        .map(|&x| polynomial.iter().rev().fold(0.0, |acc, p| acc * x + p))
        .collect();
    let maximum = match polynomial.as_slice() {
        [p0, p1, p2] if *p2 < 0.0 => Some(CurveExtremum {
            intensity_pct: -p1 / (2.0 * p2),
            value: p0 - p1 * p1 / (4.0 * p2),
        }),
        _ => None,
    };
    Ok(SectionCurve {
        coefficient: model.coefficient,
        polynomial,
        values,
        maximum,
    })
}
