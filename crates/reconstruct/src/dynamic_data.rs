//! Reconstruction of the REEF dynamic data sets (Sec 4.2): one face-centred central
//! composite design per family, responses from known coefficients plus noise.
//!
//! Design: the text says only "face-centered central composite design". The generator
//! uses the full 2⁵ factorial (32 runs at the extreme levels), the 10 face points (one
//! factor at an extreme, the others at their middle level) and 6 centre points: 48 runs,
//! 27 residual degrees of freedom for the 21-term quadratic model. The middle level of I
//! is the tested Grid-1 intensity 2.71 %, which is not the coding centre 2.37 %.
//!
//! Responses: y = model(truth coefficients) + e. With [`NoiseKind::OrthogonalToFullModel`]
//! the noise vector g (seeded Gaussian) is projected orthogonal to the column space of the
//! full quadratic model matrix and scaled to ‖e‖ = σ·sqrt(N − 21), so the full-model
//! residual sd is exactly σ; least squares on any model containing the true terms then
//! returns the truth exactly, every absent term gets estimate 0 and p = 1, and backward
//! elimination removes exactly the absent terms. Estimates, standard errors, p-values and
//! R² do not depend on the seed. I.i.d. noise at any realistic level cannot reproduce
//! 3-significant-figure tables (each estimate moves by its standard error), so
//! [`NoiseKind::Independent`] serves robustness tests only.

use super::reconciled::ReconciledCoefficients;
use super::ReconstructError;
use mavpc_aero::tunnel::{
    AerodynamicCoefficient, DynamicFactor, DynamicFamily, DynamicRun, PointType, TurbulenceGrid,
};
use mavpc_numerics::linsys::Matrix;
use mavpc_numerics::probability::sample_rng;
use mavpc_numerics::regression::{fit_ols, Factor, ResponseSurface, Units};
use mavpc_published::PublishedDocument;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Factor levels and flow/reference quantities of the dynamic tests.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicDesign {
    /// (low, middle, high) natural levels per factor.
    pub levels: BTreeMap<DynamicFactor, [f64; 3]>,
    pub airspeed_m_s: f64,
    /// Air density for q = ½ρV² (ISA sea level; the text gives none).
    pub air_density_kg_m3: f64,
    /// Reference area for the force columns. Assumption: span × root chord of the
    /// unswept GenMAV wing (the text gives no area); the analysis uses the coefficients.
    pub reference_area_m2: f64,
    /// Reference chord for the pitching moment (root chord).
    pub reference_chord_m: f64,
    /// Replicated centre points per family.
    pub center_points: usize,
}

/// One point of the design, in standard order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignPoint {
    /// 1-based standard order.
    pub std_order: u32,
    pub point_type: PointType,
    /// Level index per family factor: −1 low, 0 middle, +1 high.
    pub level_index: [i8; 5],
}

impl DynamicDesign {
    /// Levels from Sec 4.2.2 (cross-checked against Table 4-12 for I), airspeed from
    /// Sec 4.2.2, GenMAV span and root chord from Sec 4.2.1; 6 centre points.
    pub fn from_published(doc: &PublishedDocument) -> Result<Self, ReconstructError> {
        let table = doc.entry("prose_4_dynamic_factor_levels")?;
        let mut levels = BTreeMap::new();
        for factor in DynamicFactor::ALL {
            let mut values = table.row_numbers(table.row_labelled(factor.column())?)?;
            values.sort_by(f64::total_cmp);
            let triple: [f64; 3] =
                values
                    .try_into()
                    .map_err(|v: Vec<f64>| ReconstructError::LengthMismatch {
                        what: format!("levels of {}", factor.column()),
                        expected: 3,
                        got: v.len(),
                    })?;
            levels.insert(factor, triple);
        }
        let table_4_12 = doc.entry("table_4_12")?;
        let measured: Vec<f64> = (0..table_4_12.rows.len())
            .map(|i| table_4_12.number(i, "turbulence_intensity_pct"))
            .collect::<Result<_, _>>()?;
        if measured != levels[&DynamicFactor::TurbulenceIntensity] {
            return Err(ReconstructError::Inconsistent(format!(
                "Table 4-12 intensities {measured:?} differ from the Sec 4.2.2 levels {:?}",
                levels[&DynamicFactor::TurbulenceIntensity]
            )));
        }
        let conditions = doc.entry("prose_4_dynamic_conditions")?;
        let span_m = conditions.value("span_m")?;
        let root_chord_m = conditions.value("root_chord_m")?;
        Ok(Self {
            levels,
            airspeed_m_s: conditions.value("airspeed_m_s")?,
            air_density_kg_m3: 1.225,
            reference_area_m2: span_m * root_chord_m,
            reference_chord_m: root_chord_m,
            center_points: 6,
        })
    }

    /// Full 2⁵ factorial in Yates order (first factor fastest), then the face points
    /// (factor by factor, low then high), then the centre points.
    pub fn points(&self) -> Vec<DesignPoint> {
        let k = 5;
        let mut points: Vec<([i8; 5], PointType)> = (0..1usize << k)
            .map(|r| {
                let mut l = [0i8; 5];
                for (j, v) in l.iter_mut().enumerate() {
                    *v = if (r >> j) & 1 == 1 { 1 } else { -1 };
                }
                (l, PointType::Factorial)
            })
            .collect();
        for j in 0..k {
            for side in [-1i8, 1] {
                let mut l = [0i8; 5];
                l[j] = side;
                points.push((l, PointType::Axial));
            }
        }
        points.extend((0..self.center_points).map(|_| ([0i8; 5], PointType::Center)));
        points
            .into_iter()
            .enumerate()
            .map(|(i, (level_index, point_type))| DesignPoint {
                std_order: i as u32 + 1,
                point_type,
                level_index,
            })
            .collect()
    }

    fn level(&self, factor: DynamicFactor, index: i8) -> f64 {
        self.levels[&factor][(index + 1) as usize]
    }
}

/// Known coefficients of one response.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseTruth {
    pub family: DynamicFamily,
    pub coefficient: AerodynamicCoefficient,
    /// Units the coefficients are given in.
    pub units: Units,
    /// Coefficient per term key (`1`, `a`, `a*L`, `I^2`, …); absent terms are zero.
    pub coefficients: BTreeMap<String, f64>,
}

/// Known models of all responses, with the coding they are expressed in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicTruth {
    /// (centre, half-range) per factor key.
    pub coding: BTreeMap<String, (f64, f64)>,
    pub responses: Vec<ResponseTruth>,
}

impl DynamicTruth {
    /// The reconciled published models, in the given units. Coded units are the faithful
    /// choice: the stored six-figure natural values lose the cancellation-sensitive coded
    /// dihedral CL I entry, while the exact inverse of the stored coded values rounds to
    /// both printed tables.
    pub fn from_reconciled(reconciled: &ReconciledCoefficients, units: Units) -> Self {
        let coding = reconciled
            .coding
            .iter()
            .map(|(k, c)| (k.clone(), (c.center, c.half_range)))
            .collect();
        let responses = DynamicFamily::ALL
            .iter()
            .flat_map(|&family| {
                AerodynamicCoefficient::ALL
                    .iter()
                    .map(move |&coefficient| (family, coefficient))
            })
            .map(|(family, coefficient)| {
                let response = reconciled.family(family).response(coefficient);
                ResponseTruth {
                    family,
                    coefficient,
                    units,
                    coefficients: match units {
                        Units::Natural => response.natural.clone(),
                        Units::Coded => response.coded.clone(),
                    },
                }
            })
            .collect();
        Self { coding, responses }
    }

    fn response(
        &self,
        family: DynamicFamily,
        coefficient: AerodynamicCoefficient,
    ) -> Result<&ResponseTruth, ReconstructError> {
        self.responses
            .iter()
            .find(|r| r.family == family && r.coefficient == coefficient)
            .ok_or_else(|| ReconstructError::MissingTruth {
                family: family.name().into(),
                coefficient: coefficient.symbol().into(),
            })
    }

    /// The response surface of a family in this truth's coding.
    fn surface(&self, family: DynamicFamily) -> Result<ResponseSurface, ReconstructError> {
        let factors = family
            .factors()
            .iter()
            .map(|f| {
                let &(center, half_range) =
                    self.coding
                        .get(f.key())
                        .ok_or_else(|| ReconstructError::MissingCoding {
                            key: f.key().into(),
                        })?;
                Ok(Factor::new(f.key(), center, half_range)?)
            })
            .collect::<Result<Vec<_>, ReconstructError>>()?;
        Ok(ResponseSurface::new(factors)?)
    }
}

/// How the response noise is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoiseKind {
    /// Projected orthogonal to the full quadratic model, full-model residual sd exactly σ.
    OrthogonalToFullModel,
    /// I.i.d. Gaussian N(0, σ²).
    Independent,
}

/// Noise of the generated responses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DynamicNoise {
    pub kind: NoiseKind,
    pub sigma_lift: f64,
    pub sigma_drag: f64,
    pub sigma_pitching_moment: f64,
    /// Seed of the ChaCha8 streams (one stream per family and response, one per family
    /// for the run order).
    pub seed: u64,
}

impl DynamicNoise {
    /// Orthogonal noise with σ = 0.005 (CL), 0.0005 (CD), 0.005 (CM): every published term
    /// then has p ≤ 3e−9 and R² ≈ 0.9998–0.99997, realistic but far inside the noise
    /// budget that the published term sets allow (CL ≲ 0.02, CD ≲ 0.005, CM ≲ 0.07 at
    /// α_out = 0.05 for this design).
    pub fn recommended(seed: u64) -> Self {
        Self {
            kind: NoiseKind::OrthogonalToFullModel,
            sigma_lift: 0.005,
            sigma_drag: 0.0005,
            sigma_pitching_moment: 0.005,
            seed,
        }
    }

    /// σ of one response.
    pub fn sigma(&self, coefficient: AerodynamicCoefficient) -> f64 {
        match coefficient {
            AerodynamicCoefficient::Lift => self.sigma_lift,
            AerodynamicCoefficient::Drag => self.sigma_drag,
            AerodynamicCoefficient::PitchingMoment => self.sigma_pitching_moment,
        }
    }
}

/// The first of a family's four ChaCha8 streams: CL, CD and CM noise, then the
/// run order.
fn family_stream(family: DynamicFamily) -> u64 {
    4 * family as u64
}

/// The runs of one family (48 for the default design), in standard order.
pub fn generate_dynamic(
    design: &DynamicDesign,
    truth: &DynamicTruth,
    family: DynamicFamily,
    noise: &DynamicNoise,
) -> Result<Vec<DynamicRun>, ReconstructError> {
    let surface = truth.surface(family)?;
    let factors = family.factors();
    check_design_coding(design, &factors, &surface)?;
    let points = design.points();
    let i_column = factors
        .iter()
        .position(|&f| f == DynamicFactor::TurbulenceIntensity)
        .expect("every family has the turbulence-intensity factor");
    let plan = RunPlan {
        natural: Matrix::from_fn(points.len(), factors.len(), |i, j| {
            design.level(factors[j], points[i].level_index[j])
        }),
        runs: points
            .iter()
            .map(|p| PlannedRun {
                std_order: p.std_order,
                point_type: p.point_type,
                grid: TurbulenceGrid::ALL[(p.level_index[i_column] + 1) as usize],
            })
            .collect(),
        other_configuration: design.levels[&family_other_configuration(family)][0],
    };
    runs_from_plan(&plan, truth, family, &surface, noise, &design.flow())
}

/// The configuration factor a family does not vary (Γ for the sweep family).
fn family_other_configuration(family: DynamicFamily) -> DynamicFactor {
    match family {
        DynamicFamily::Sweep => DynamicFactor::Dihedral,
        DynamicFamily::Dihedral => DynamicFactor::SweepLe,
    }
}

/// The flow and reference quantities that turn coefficients into the force
/// and moment columns.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TunnelFlow {
    pub airspeed_m_s: f64,
    pub air_density_kg_m3: f64,
    pub reference_area_m2: f64,
    pub reference_chord_m: f64,
}

impl DynamicDesign {
    /// The flow of these tests.
    pub fn flow(&self) -> TunnelFlow {
        TunnelFlow {
            airspeed_m_s: self.airspeed_m_s,
            air_density_kg_m3: self.air_density_kg_m3,
            reference_area_m2: self.reference_area_m2,
            reference_chord_m: self.reference_chord_m,
        }
    }
}

/// What a run is besides its design point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlannedRun {
    pub std_order: u32,
    pub point_type: PointType,
    pub grid: TurbulenceGrid,
}

/// The runs of a data set: their design points (natural units, a column per
/// factor of the family) and what they are.
pub(crate) struct RunPlan {
    pub natural: Matrix,
    pub runs: Vec<PlannedRun>,
    /// The value of the configuration factor the family does not vary.
    pub other_configuration: f64,
}

/// The runs of `plan`: the responses of `truth` (in the coding of `surface`)
/// plus noise, the run order shuffled with the noise's seed, the force and
/// moment columns from `flow`.
pub(crate) fn runs_from_plan(
    plan: &RunPlan,
    truth: &DynamicTruth,
    family: DynamicFamily,
    surface: &ResponseSurface,
    noise: &DynamicNoise,
    flow: &TunnelFlow,
) -> Result<Vec<DynamicRun>, ReconstructError> {
    let factors = family.factors();
    let natural = &plan.natural;
    let n = plan.runs.len();
    let responses = family_responses(truth, family, surface, natural, noise)?;
    let mut run_order: Vec<u32> = (1..=n as u32).collect();
    run_order.shuffle(&mut sample_rng(noise.seed, family_stream(family) + 3));
    let dynamic_pressure_pa = 0.5 * flow.air_density_kg_m3 * flow.airspeed_m_s.powi(2);
    let q_s = dynamic_pressure_pa * flow.reference_area_m2;
    let value_of = |factor: DynamicFactor, i: usize| match factors.iter().position(|&f| f == factor)
    {
        Some(j) => natural[(i, j)],
        None => plan.other_configuration,
    };
    Ok(plan
        .runs
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let (cl, cd, cm) = (
                responses[&AerodynamicCoefficient::Lift][i],
                responses[&AerodynamicCoefficient::Drag][i],
                responses[&AerodynamicCoefficient::PitchingMoment][i],
            );
            DynamicRun {
                run_id: format!("{}-{:02}", family.name(), p.std_order),
                family,
                std_order: p.std_order,
                run_order: run_order[i],
                point_type: p.point_type,
                grid: p.grid,
                turbulence_intensity_pct: value_of(DynamicFactor::TurbulenceIntensity, i),
                sweep_le_deg: value_of(DynamicFactor::SweepLe, i),
                dihedral_deg: value_of(DynamicFactor::Dihedral, i),
                alpha_deg: value_of(DynamicFactor::AngleOfAttack, i),
                alpha_dot_deg_s: value_of(DynamicFactor::AlphaDot, i),
                theta_dot_deg_s: value_of(DynamicFactor::ThetaDot, i),
                airspeed_m_s: flow.airspeed_m_s,
                dynamic_pressure_Pa: dynamic_pressure_pa,
                CL: cl,
                CD: cd,
                CM: cm,
                lift_N: cl * q_s,
                drag_N: cd * q_s,
                pitch_moment_Nm: cm * q_s * flow.reference_chord_m,
            }
        })
        .collect())
}

/// CL, CD and CM of `family` at the design points `natural`: the truth plus
/// noise, each response's noise drawn from its own stream.
fn family_responses(
    truth: &DynamicTruth,
    family: DynamicFamily,
    surface: &ResponseSurface,
    natural: &Matrix,
    noise: &DynamicNoise,
) -> Result<BTreeMap<AerodynamicCoefficient, Vec<f64>>, ReconstructError> {
    let full_model =
        surface.model_matrix(natural, &surface.full_quadratic_terms(), Units::Coded)?;
    let mut responses = BTreeMap::new();
    for (c, &coefficient) in AerodynamicCoefficient::ALL.iter().enumerate() {
        let response = truth.response(family, coefficient)?;
        let mean = true_response(surface, natural, response)?;
        let mut rng = sample_rng(noise.seed, family_stream(family) + c as u64);
        let e = response_noise(&full_model, noise, coefficient, &mut rng)?;
        responses.insert(
            coefficient,
            mean.iter()
                .zip(&e)
                .map(|(m, e)| m + e)
                .collect::<Vec<f64>>(),
        );
    }
    Ok(responses)
}

/// Every factor's low and high design levels must code to −1 and +1 in the
/// truth's coding.
fn check_design_coding(
    design: &DynamicDesign,
    factors: &[DynamicFactor],
    surface: &ResponseSurface,
) -> Result<(), ReconstructError> {
    for (factor, coding) in factors.iter().zip(surface.factors()) {
        let [low, _, high] = design.levels[factor];
        let (low_coded, high_coded) = (coding.code(low), coding.code(high));
        if (low_coded + 1.0).abs() > 1e-9 || (high_coded - 1.0).abs() > 1e-9 {
            return Err(ReconstructError::CodingMismatch {
                key: factor.key().into(),
                low_coded,
                high_coded,
            });
        }
    }
    Ok(())
}

/// The truth model's response at the design points `natural`.
fn true_response(
    surface: &ResponseSurface,
    natural: &Matrix,
    response: &ResponseTruth,
) -> Result<mavpc_numerics::linsys::Vector, ReconstructError> {
    let terms = response
        .coefficients
        .keys()
        .map(|k| surface.parse_term(k))
        .collect::<Result<Vec<_>, _>>()?;
    let values: Vec<f64> = response.coefficients.values().copied().collect();
    let x = surface.model_matrix(natural, &terms, response.units)?;
    Ok(&x * mavpc_numerics::linsys::Vector::from_vec(values))
}

/// The noise e of one response at the rows of `full_model` (the full quadratic
/// model matrix): σ·g, or g projected orthogonal to the full model and scaled to
/// ‖e‖ = σ·sqrt(N − terms), for g drawn from `rng`.
fn response_noise(
    full_model: &Matrix,
    noise: &DynamicNoise,
    coefficient: AerodynamicCoefficient,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<f64>, ReconstructError> {
    let (n, n_terms) = full_model.shape();
    let g: Vec<f64> = (0..n).map(|_| StandardNormal.sample(rng)).collect();
    let sigma = noise.sigma(coefficient);
    Ok(match noise.kind {
        NoiseKind::Independent => g.iter().map(|v| sigma * v).collect(),
        NoiseKind::OrthogonalToFullModel => {
            let residual = fit_ols(full_model, &g)?.residuals;
            let norm = residual.iter().map(|v| v * v).sum::<f64>().sqrt();
            let scale = sigma * ((n - n_terms) as f64).sqrt() / norm;
            residual.iter().map(|v| scale * v).collect()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::csv::parse_records;
    use crate::fixtures::{published_chapter_4, reconciled_chapter_4};
    use crate::{dynamic_runs_to_csv_string, CsvProvenance};
    use mavpc_aero::tunnel::{
        family_design_points, fit_dynamic_models, turbulence_response_curves, DynamicModel,
        SectionConditions,
    };
    use mavpc_numerics::regression::{EliminationOptions, ForcedTerms, TermDecision};

    fn design() -> DynamicDesign {
        DynamicDesign::from_published(&published_chapter_4()).unwrap()
    }

    fn coded_truth() -> DynamicTruth {
        DynamicTruth::from_reconciled(&reconciled_chapter_4(), Units::Coded)
    }

    fn via_csv(runs: &[DynamicRun]) -> Vec<DynamicRun> {
        let provenance = CsvProvenance {
            title: "test".into(),
            details: vec![],
        };
        parse_records(&dynamic_runs_to_csv_string(runs, &provenance))
    }

    fn models(
        family: DynamicFamily,
        truth: &DynamicTruth,
        noise: &DynamicNoise,
        options: &EliminationOptions,
    ) -> Vec<DynamicModel> {
        let runs = via_csv(&generate_dynamic(&design(), truth, family, noise).unwrap());
        fit_dynamic_models(&runs, family, options).unwrap()
    }

    /// Published tables (natural, coded) of a family.
    fn tables(family: DynamicFamily) -> (&'static str, &'static str) {
        match family {
            DynamicFamily::Sweep => ("table_4_13", "table_4_14"),
            DynamicFamily::Dihedral => ("table_4_15", "table_4_16"),
        }
    }

    /// The three errata (evidence in the report): each corrected value is the one the
    /// other table of the pair implies.
    fn corrected(table: &str, term: &str, column: &str, printed: &str) -> String {
        match (table, term, column) {
            ("table_4_13", "a*td", "CL") => "4.44e-4".into(),
            ("table_4_14", "td", "CM") => "-1.23e-2".into(),
            ("table_4_16", "G", "CL") => "1.28e-2".into(),
            _ => printed.into(),
        }
    }

    #[test]
    fn face_centred_design_and_its_coding() {
        let design = design();
        let runs = generate_dynamic(
            &design,
            &coded_truth(),
            DynamicFamily::Sweep,
            &DynamicNoise::recommended(1),
        )
        .unwrap();
        assert_eq!(runs.len(), 48);
        let count = |t: PointType| runs.iter().filter(|r| r.point_type == t).count();
        assert_eq!(
            (
                count(PointType::Factorial),
                count(PointType::Axial),
                count(PointType::Center)
            ),
            (32, 10, 6)
        );
        let mut order: Vec<u32> = runs.iter().map(|r| r.run_order).collect();
        order.sort_unstable();
        assert_eq!(order, (1..=48).collect::<Vec<_>>());
        assert!(runs
            .iter()
            .all(|r| r.dihedral_deg == 0.0 && r.airspeed_m_s == 13.0));
        let center = runs
            .iter()
            .find(|r| r.point_type == PointType::Center)
            .unwrap();
        assert_eq!(
            (center.turbulence_intensity_pct, center.grid),
            (2.71, TurbulenceGrid::Grid1)
        );
        assert_eq!(center.theta_dot_deg_s, -10.0);
        // Coding derived from the data's extremes equals the coding of the truth.
        let refs: Vec<&DynamicRun> = runs.iter().collect();
        let (surface, _) = family_design_points(&refs, DynamicFamily::Sweep).unwrap();
        let coding = &coded_truth().coding;
        for f in surface.factors() {
            let (c, h) = coding[&f.key];
            assert!(
                (f.center - c).abs() < 1e-12 && (f.half_range - h).abs() < 1e-12,
                "{}",
                f.key
            );
        }
        let i = &surface.factors()[4];
        assert!((i.code(2.71) - 0.2297).abs() < 1e-4);
        // Force columns: q = ½·1.225·13², S = 0.610·0.127.
        assert!((center.dynamic_pressure_Pa - 103.5125).abs() < 1e-9);
        assert!((center.lift_N - center.CL * 103.5125 * 0.610 * 0.127).abs() < 1e-9);
    }

    #[test]
    fn published_term_sets_and_both_tables_recovered_after_csv_round_trip() {
        let doc = published_chapter_4();
        for family in DynamicFamily::ALL {
            let fitted = models(
                family,
                &coded_truth(),
                &DynamicNoise::recommended(2012),
                &EliminationOptions::default(),
            );
            let (natural_id, coded_id) = tables(family);
            for model in &fitted {
                let column = model.coefficient.symbol();
                let mut published_terms = Vec::new();
                for (id, units) in [(natural_id, Units::Natural), (coded_id, Units::Coded)] {
                    let table = doc.entry(id).unwrap();
                    for row in 0..table.rows.len() {
                        let term = table.cell(row, "term").unwrap();
                        let printed = corrected(id, term, column, table.cell(row, column).unwrap());
                        let estimate = match units {
                            Units::Natural => model.fit.natural_coefficient(term),
                            Units::Coded => model.fit.coded_coefficient(term),
                        }
                        .unwrap();
                        if printed == "0.00" {
                            assert_eq!(estimate, 0.0, "{id} {term} {column} should be dropped");
                        } else {
                            assert_eq!(format!("{estimate:.2e}"), printed, "{id} {term} {column}");
                            if units == Units::Natural {
                                published_terms.push(term.to_owned());
                            }
                        }
                    }
                }
                assert_eq!(
                    model.fit.retained_keys(),
                    published_terms,
                    "{family:?} {column}"
                );
            }
        }
    }

    #[test]
    fn statistics_do_not_depend_on_the_seed() {
        let options = EliminationOptions::default();
        let a = models(
            DynamicFamily::Dihedral,
            &coded_truth(),
            &DynamicNoise::recommended(1),
            &options,
        );
        let b = models(
            DynamicFamily::Dihedral,
            &coded_truth(),
            &DynamicNoise::recommended(99),
            &options,
        );
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.fit.retained_keys(), y.fit.retained_keys());
            for (s, t) in x.fit.coded.iter().zip(&y.fit.coded) {
                let (s, t) = (s.statistics, t.statistics);
                // Equal up to the 10-digit rounding of the CSV round trip.
                assert!((s.estimate - t.estimate).abs() < 1e-6 * s.standard_error);
                assert!((s.standard_error / t.standard_error - 1.0).abs() < 1e-6);
                assert!(
                    (s.p_value.log10() - t.p_value.log10()).abs()
                        < 1e-4 * s.p_value.log10().abs().max(1.0)
                );
            }
            assert!((x.fit.r_squared - y.fit.r_squared).abs() < 1e-12);
        }
    }

    #[test]
    fn significance_statistics_of_kept_and_dropped_terms() {
        let fitted = models(
            DynamicFamily::Sweep,
            &coded_truth(),
            &DynamicNoise::recommended(7),
            &EliminationOptions::default(),
        );
        // Full-model residual sd is σ by construction; R² as verified in the analysis notes
        // (sweep CL/CD/CM 0.99995/0.99996/0.99987).
        for (model, r2) in fitted.iter().zip([0.99995, 0.99996, 0.99987]) {
            assert!(
                (model.fit.r_squared - r2).abs() < 6e-6,
                "{:?} R² {}",
                model.coefficient,
                model.fit.r_squared
            );
            assert_eq!(model.fit.significance.len(), 21);
            for row in &model.fit.significance {
                match row.decision {
                    TermDecision::Retained => {
                        assert!(row.at_decision.p_value <= 3e-9, "{}", row.term)
                    }
                    TermDecision::Dropped => {
                        assert!(
                            row.at_decision.p_value > 0.99 && row.full_model.p_value > 0.99,
                            "{}",
                            row.term
                        );
                        assert!(row.natural_estimate.is_none() && row.elimination_step.is_some());
                    }
                    TermDecision::Forced => assert!(row.natural_estimate.is_some()),
                }
            }
            let dropped = model
                .fit
                .significance
                .iter()
                .filter(|r| r.decision == TermDecision::Dropped)
                .count();
            assert_eq!(dropped, model.fit.steps.len());
            assert_eq!(model.fit.steps.first().unwrap().model_size, 21);
        }
        // Dihedral CL keeps its I term only because main effects are forced (p ≈ 0.27).
        let dihedral = models(
            DynamicFamily::Dihedral,
            &coded_truth(),
            &DynamicNoise::recommended(7),
            &EliminationOptions::default(),
        );
        let i = dihedral[0]
            .fit
            .significance
            .iter()
            .find(|r| r.term == "I")
            .unwrap();
        assert_eq!(i.decision, TermDecision::Forced);
        assert!(
            (i.at_decision.p_value - 0.27).abs() < 0.01,
            "{}",
            i.at_decision.p_value
        );
    }

    fn iid_noise(seed: u64) -> DynamicNoise {
        DynamicNoise {
            kind: NoiseKind::Independent,
            sigma_lift: 0.005,
            sigma_drag: 0.002,
            sigma_pitching_moment: 0.02,
            seed,
        }
    }

    #[test]
    fn noisy_design_recovers_the_truth_within_a_few_standard_errors() {
        let truth = coded_truth();
        let options = EliminationOptions {
            alpha_out: 0.01,
            forced: ForcedTerms::MainEffects,
        };
        // A seed for which elimination returns the published term sets of all six
        // responses (≈ 91–94 % of seeds per response at these σ; 11 and 13 of seeds 0…19
        // for all three responses of the sweep and dihedral family).
        for family in DynamicFamily::ALL {
            let fitted = models(family, &truth, &iid_noise(4), &options);
            for model in &fitted {
                let true_terms = &truth
                    .response(family, model.coefficient)
                    .unwrap()
                    .coefficients;
                let mut keys: Vec<&str> = model.fit.retained_keys();
                let surface = &model.fit.surface;
                let mut expected: Vec<&str> = true_terms.keys().map(|k| k.as_str()).collect();
                let order = |k: &&str| {
                    surface
                        .full_quadratic_terms()
                        .iter()
                        .position(|t| surface.term_key(t) == *k)
                };
                keys.sort_by_key(order);
                expected.sort_by_key(order);
                assert_eq!(keys, expected, "{:?}", model.coefficient);
                for e in &model.fit.coded {
                    let z =
                        (e.statistics.estimate - true_terms[&e.term]) / e.statistics.standard_error;
                    assert!(z.abs() < 4.0, "{:?} {} z = {z}", model.coefficient, e.term);
                }
            }
        }
    }

    #[test]
    fn standard_errors_are_calibrated_under_iid_noise() {
        // Full model (no elimination): (b − β)/SE ~ Student t with 27 dof, so about 5 % of
        // |z| exceed t_0.975(27) = 2.052.
        let truth = coded_truth();
        let keep_all = EliminationOptions {
            alpha_out: 1.0,
            forced: ForcedTerms::MainEffects,
        };
        let (mut exceed, mut total) = (0usize, 0usize);
        for seed in 0..20 {
            for model in models(
                DynamicFamily::Dihedral,
                &truth,
                &iid_noise(100 + seed),
                &keep_all,
            ) {
                let true_terms = &truth
                    .response(DynamicFamily::Dihedral, model.coefficient)
                    .unwrap()
                    .coefficients;
                for e in &model.fit.coded {
                    let beta = true_terms.get(&e.term).copied().unwrap_or(0.0);
                    exceed += usize::from(
                        ((e.statistics.estimate - beta) / e.statistics.standard_error).abs()
                            > 2.052,
                    );
                    total += 1;
                }
            }
        }
        let rate = exceed as f64 / total as f64;
        assert_eq!(total, 20 * 3 * 21);
        assert!((0.025..0.08).contains(&rate), "exceedance rate {rate}");
    }

    #[test]
    fn turbulence_sections_of_figures_4_10_and_4_11() {
        let doc = published_chapter_4();
        let reconciled = reconciled_chapter_4();
        // Independent closed form at α̇ = θ̇ = 0 (every α̇, θ̇ term vanishes):
        // CL(I) = [b0 + 5 b_a + x·b_x + 5x·b_ax] + b_I·I + b_II·I², x = Λ = 30 or Γ = 5.
        let direct = |family: DynamicFamily, x_key: &str, x: f64| {
            let b = &reconciled.family(family).lift.natural;
            let get = |k: &str| b.get(k).copied().unwrap_or(0.0);
            let p0 =
                get("1") + 5.0 * get("a") + x * get(x_key) + 5.0 * x * get(&format!("a*{x_key}"));
            (
                -get("I") / (2.0 * get("I^2")),
                p0 - get("I").powi(2) / (4.0 * get("I^2")),
            )
        };
        for (family, conditions, i_star, (i_direct, cl_direct), cm_slope) in [
            (
                DynamicFamily::Sweep,
                SectionConditions::figure_4_10(),
                "2.2277",
                direct(DynamicFamily::Sweep, "L", 30.0),
                "1.05e-2",
            ),
            (
                DynamicFamily::Dihedral,
                SectionConditions::figure_4_11(),
                "2.3667",
                direct(DynamicFamily::Dihedral, "G", 5.0),
                "1.81e-2",
            ),
        ] {
            let fitted = models(
                family,
                &coded_truth(),
                &DynamicNoise::recommended(5),
                &EliminationOptions::default(),
            );
            let curves = turbulence_response_curves(&fitted[0], &fitted[2], &conditions).unwrap();
            let max = curves.lift.maximum.unwrap();
            // Reference: stationary points of the reconciled coefficients (analysis notes §2).
            assert_eq!(format!("{:.4}", max.intensity_pct), i_star);
            assert!(
                (max.intensity_pct - i_direct).abs() < 1e-4 && (max.value - cl_direct).abs() < 1e-5
            );
            assert!(
                (2.0..3.0).contains(&max.intensity_pct),
                "\"between 2% and 3%\""
            );
            assert_eq!(curves.intensity_pct.len(), 101);
            assert_eq!(
                format!("{:.2e}", curves.pitching_moment.polynomial[1]),
                cm_slope
            );
            assert_eq!(
                curves.pitching_moment.polynomial.len(),
                2,
                "CM is linear in I"
            );
            let figure = doc
                .entry(if family == DynamicFamily::Sweep {
                    "fig_4_10"
                } else {
                    "fig_4_11"
                })
                .unwrap();
            let (cm_low, _) = figure.panel_range("CM", "y").unwrap();
            let below_axis = curves.pitching_moment.values.iter().all(|&v| v < cm_low);
            // At the stated Λ = 30° the sweep CM curve lies entirely below the printed CM
            // axis (−0.45…0); the dihedral one lies inside it.
            assert_eq!(below_axis, family == DynamicFamily::Sweep);
        }
    }

    #[test]
    fn a_different_truth_is_recovered() {
        let mut truth = coded_truth();
        for r in &mut truth.responses {
            r.coefficients.values_mut().for_each(|v| *v *= 0.9);
        }
        let lift = truth
            .responses
            .iter_mut()
            .find(|r| {
                r.family == DynamicFamily::Sweep && r.coefficient == AerodynamicCoefficient::Lift
            })
            .unwrap();
        lift.coefficients.insert("L*I".into(), 0.02);
        lift.coefficients.remove("a*ad");
        let fitted = models(
            DynamicFamily::Sweep,
            &truth,
            &DynamicNoise::recommended(8),
            &EliminationOptions::default(),
        );
        for model in &fitted {
            let true_terms = &truth
                .response(DynamicFamily::Sweep, model.coefficient)
                .unwrap()
                .coefficients;
            assert_eq!(model.fit.coded.len(), true_terms.len());
            for e in &model.fit.coded {
                assert!(
                    (e.statistics.estimate - true_terms[&e.term]).abs() < 1e-9,
                    "{}",
                    e.term
                );
            }
        }
        assert!(fitted[0].fit.retained_keys().contains(&"L*I"));
        // Natural-unit truth gives the same data as its coded transform.
        let natural_truth = DynamicTruth::from_reconciled(&reconciled_chapter_4(), Units::Natural);
        let from_natural = models(
            DynamicFamily::Dihedral,
            &natural_truth,
            &DynamicNoise::recommended(8),
            &EliminationOptions::default(),
        );
        for (model, response) in from_natural.iter().zip(AerodynamicCoefficient::ALL) {
            let natural = &natural_truth
                .response(DynamicFamily::Dihedral, response)
                .unwrap()
                .coefficients;
            for e in &model.fit.natural {
                assert!(
                    (e.statistics.estimate / natural[&e.term] - 1.0).abs() < 1e-7,
                    "{}",
                    e.term
                );
            }
        }
    }

    #[test]
    fn same_seed_same_bytes() {
        let provenance = CsvProvenance {
            title: "t".into(),
            details: vec![],
        };
        let text = |seed| {
            dynamic_runs_to_csv_string(
                &generate_dynamic(
                    &design(),
                    &coded_truth(),
                    DynamicFamily::Sweep,
                    &DynamicNoise::recommended(seed),
                )
                .unwrap(),
                &provenance,
            )
        };
        assert_eq!(text(4), text(4));
        assert_ne!(text(4), text(5));
    }
}
