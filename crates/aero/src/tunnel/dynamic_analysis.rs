//! Dynamic (REEF) tests, Sec 4.2: quadratic response-surface models of CL, CD and CM
//! over (α, Λ_LE or Γ, α̇, θ̇, I), selected by backward elimination (Tables 4-13…4-16).

use super::{columns, design_summary, TunnelError};
use mavpc_numerics::linsys::Matrix;
use mavpc_numerics::regression::{
    fit_response_surface, EliminationOptions, Factor, RegressionError, ResponseSurface,
    ResponseSurfaceFit,
};
use serde::{Deserialize, Serialize};

/// The two model families of Sec 4.2.3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DynamicFamily {
    /// Sec 4.2.3.1: configuration factor Λ_LE (Γ = 0).
    Sweep,
    /// Sec 4.2.3.2: configuration factor Γ (Λ_LE = 0).
    Dihedral,
}

impl DynamicFamily {
    /// Both families.
    pub const ALL: [DynamicFamily; 2] = [DynamicFamily::Sweep, DynamicFamily::Dihedral];

    /// The model factors in table order (α, Λ_LE or Γ, α̇, θ̇, I), Eq 4-17/4-18.
    pub fn factors(self) -> [DynamicFactor; 5] {
        [
            DynamicFactor::AngleOfAttack,
            self.configuration_factor(),
            DynamicFactor::AlphaDot,
            DynamicFactor::ThetaDot,
            DynamicFactor::TurbulenceIntensity,
        ]
    }

    /// Λ_LE for the sweep family, Γ for the dihedral family.
    pub fn configuration_factor(self) -> DynamicFactor {
        match self {
            DynamicFamily::Sweep => DynamicFactor::SweepLe,
            DynamicFamily::Dihedral => DynamicFactor::Dihedral,
        }
    }

    /// Name used in file names and the `family` column.
    pub fn name(self) -> &'static str {
        match self {
            DynamicFamily::Sweep => "sweep",
            DynamicFamily::Dihedral => "dihedral",
        }
    }
}

/// The six factors of the dynamic tests (Sec 4.2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum DynamicFactor {
    AngleOfAttack,
    SweepLe,
    Dihedral,
    AlphaDot,
    ThetaDot,
    TurbulenceIntensity,
}

impl DynamicFactor {
    /// All six, in data-file column order.
    pub const ALL: [DynamicFactor; 6] = [
        DynamicFactor::TurbulenceIntensity,
        DynamicFactor::SweepLe,
        DynamicFactor::Dihedral,
        DynamicFactor::AngleOfAttack,
        DynamicFactor::AlphaDot,
        DynamicFactor::ThetaDot,
    ];

    /// Key in term names (`a*L`, `td*I`, `I^2`).
    pub fn key(self) -> &'static str {
        match self {
            DynamicFactor::AngleOfAttack => "a",
            DynamicFactor::SweepLe => "L",
            DynamicFactor::Dihedral => "G",
            DynamicFactor::AlphaDot => "ad",
            DynamicFactor::ThetaDot => "td",
            DynamicFactor::TurbulenceIntensity => "I",
        }
    }

    /// Column name in `data/tunnel/dynamic_reef_*.csv` (I in percent, θ̇ signed).
    pub fn column(self) -> &'static str {
        match self {
            DynamicFactor::AngleOfAttack => columns::ALPHA.name,
            DynamicFactor::SweepLe => columns::SWEEP_LE.name,
            DynamicFactor::Dihedral => columns::DIHEDRAL.name,
            DynamicFactor::AlphaDot => columns::ALPHA_DOT.name,
            DynamicFactor::ThetaDot => columns::THETA_DOT.name,
            DynamicFactor::TurbulenceIntensity => columns::TURBULENCE_INTENSITY.name,
        }
    }
}

/// Kind of a point of the face-centred central composite design.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PointType {
    Factorial,
    Axial,
    Center,
    /// A run outside the composite design (at a further level of a factor).
    Additional,
}

impl PointType {
    /// Every kind, in design order.
    pub const ALL: [PointType; 4] = [
        PointType::Factorial,
        PointType::Axial,
        PointType::Center,
        PointType::Additional,
    ];

    /// Value of the `point_type` column.
    pub fn name(self) -> &'static str {
        match self {
            PointType::Factorial => "factorial",
            PointType::Axial => "axial",
            PointType::Center => "center",
            PointType::Additional => "additional",
        }
    }
}

/// Turbulence grid installed for a run (Table 4-12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TurbulenceGrid {
    None,
    Grid1,
    Grid2,
}

impl TurbulenceGrid {
    /// Every grid, in order of increasing intensity (Table 4-12).
    pub const ALL: [TurbulenceGrid; 3] = [
        TurbulenceGrid::None,
        TurbulenceGrid::Grid1,
        TurbulenceGrid::Grid2,
    ];

    /// Value of the `grid` column.
    pub fn name(self) -> &'static str {
        match self {
            TurbulenceGrid::None => "none",
            TurbulenceGrid::Grid1 => "grid1",
            TurbulenceGrid::Grid2 => "grid2",
        }
    }
}

/// The three modelled coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum AerodynamicCoefficient {
    Lift,
    Drag,
    PitchingMoment,
}

impl AerodynamicCoefficient {
    /// CL, CD, CM (table column order).
    pub const ALL: [AerodynamicCoefficient; 3] = [
        AerodynamicCoefficient::Lift,
        AerodynamicCoefficient::Drag,
        AerodynamicCoefficient::PitchingMoment,
    ];

    /// Column name and table header.
    pub fn symbol(self) -> &'static str {
        match self {
            AerodynamicCoefficient::Lift => "CL",
            AerodynamicCoefficient::Drag => "CD",
            AerodynamicCoefficient::PitchingMoment => "CM",
        }
    }
}

/// One dynamic run (schema of `data/tunnel/dynamic_reef_{sweep,dihedral}.csv`). Field
/// names are the data-file columns, with their unit and coefficient symbols, hence the
/// lint exception.
#[allow(non_snake_case)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicRun {
    pub run_id: String,
    pub family: DynamicFamily,
    pub std_order: u32,
    pub run_order: u32,
    pub point_type: PointType,
    pub grid: TurbulenceGrid,
    pub turbulence_intensity_pct: f64,
    pub sweep_le_deg: f64,
    pub dihedral_deg: f64,
    pub alpha_deg: f64,
    pub alpha_dot_deg_s: f64,
    pub theta_dot_deg_s: f64,
    pub airspeed_m_s: f64,
    pub dynamic_pressure_Pa: f64,
    pub CL: f64,
    pub CD: f64,
    pub CM: f64,
    pub lift_N: f64,
    pub drag_N: f64,
    pub pitch_moment_Nm: f64,
}

impl DynamicRun {
    /// Natural value of one factor.
    pub fn factor(&self, factor: DynamicFactor) -> f64 {
        match factor {
            DynamicFactor::AngleOfAttack => self.alpha_deg,
            DynamicFactor::SweepLe => self.sweep_le_deg,
            DynamicFactor::Dihedral => self.dihedral_deg,
            DynamicFactor::AlphaDot => self.alpha_dot_deg_s,
            DynamicFactor::ThetaDot => self.theta_dot_deg_s,
            DynamicFactor::TurbulenceIntensity => self.turbulence_intensity_pct,
        }
    }

    /// Value of one coefficient.
    pub fn coefficient(&self, coefficient: AerodynamicCoefficient) -> f64 {
        match coefficient {
            AerodynamicCoefficient::Lift => self.CL,
            AerodynamicCoefficient::Drag => self.CD,
            AerodynamicCoefficient::PitchingMoment => self.CM,
        }
    }
}

/// The response surface of one family, coded on the extremes of the factor values in the
/// runs (which is what makes the published coded and natural tables agree: c_I = 2.37,
/// h_I = 1.48 from I ∈ {0.89, 2.71, 3.85}), and the natural design points (rows = runs
/// of that family, columns = `family.factors()`).
pub fn family_design_points(
    runs: &[&DynamicRun],
    family: DynamicFamily,
) -> Result<(ResponseSurface, Matrix), TunnelError> {
    let factors = family.factors();
    let points = Matrix::from_fn(runs.len(), factors.len(), |i, j| runs[i].factor(factors[j]));
    let coded = factors
        .iter()
        .enumerate()
        .map(|(j, f)| Factor::from_extremes(f.key(), points.column(j).as_slice()))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((ResponseSurface::new(coded)?, points))
}

/// One fitted model: a column of Tables 4-13/4-14 (sweep) or 4-15/4-16 (dihedral).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicModel {
    pub family: DynamicFamily,
    pub coefficient: AerodynamicCoefficient,
    pub fit: ResponseSurfaceFit,
}

/// CL, CD and CM models of one family from the runs of that family in `runs` (other
/// runs are ignored): full quadratic in coded units, backward elimination per `options`.
pub fn fit_dynamic_models(
    runs: &[DynamicRun],
    family: DynamicFamily,
    options: &EliminationOptions,
) -> Result<Vec<DynamicModel>, TunnelError> {
    let runs: Vec<&DynamicRun> = runs.iter().filter(|r| r.family == family).collect();
    if runs.is_empty() {
        return Err(TunnelError::NoRuns {
            what: format!("the {} family", family.name()),
        });
    }
    design_summary(&runs, family).check_supports_full_quadratic()?;
    let (surface, points) = family_design_points(&runs, family)?;
    AerodynamicCoefficient::ALL
        .iter()
        .map(|&coefficient| {
            let y: Vec<f64> = runs.iter().map(|r| r.coefficient(coefficient)).collect();
            let fit = fit_response_surface(&surface, &points, &y, options)
                .map_err(|e| name_deficient_term(&surface, e))?;
            Ok(DynamicModel {
                family,
                coefficient,
                fit,
            })
        })
        .collect()
}

/// A rank deficiency of the full quadratic model as the term (and its
/// factors) that the design cannot separate from the terms before it.
fn name_deficient_term(surface: &ResponseSurface, e: RegressionError) -> TunnelError {
    match e {
        RegressionError::RankDeficient { column } => {
            match surface.full_quadratic_terms().get(column) {
                Some(term) => {
                    let mut factors: Vec<&str> = term
                        .factor_indices()
                        .iter()
                        .map(|&i| surface.factors()[i].key.as_str())
                        .collect();
                    factors.dedup();
                    TunnelError::DesignRankDeficient {
                        term: surface.term_key(term),
                        factors: factors.join(", "),
                    }
                }
                None => TunnelError::Regression(e),
            }
        }
        e => TunnelError::Regression(e),
    }
}
