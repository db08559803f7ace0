//! Synthetic example data sets with a known truth (`mavpc generate-example DIR`).
//!
//! A `truth.yaml` states the coefficients of CL, CD and CM in natural units (α in
//! deg, α̇ and θ̇ in deg/s, I in %), the low, middle and high level of every factor,
//! a design, the noise and the flow; the generator writes the data file it
//! describes, deterministically (same truth, same bytes). Nothing of the
//! dissertation enters: this is data whose truth is known because it was chosen.
//!
//! The design, in standard order: the 2⁵ factorial at the low and high levels
//! (`factorial: full`), or its half fraction 2⁵⁻¹ in which the last factor (I) has
//! the sign of the product of the other four (`half`: resolution V, so every
//! two-factor interaction stays estimable), or none; the 10 face points
//! (`face_points`: one factor at its low or high level, the others at their middle
//! level); `center_runs` runs at the middle levels; `extra_runs`, each at the
//! middle levels except for the factors it names (other intensities, say); then
//! `replicates`, the runs of the listed standard orders once more.
//!
//! Responses: the truth plus noise orthogonal to the full quadratic model (seeded
//! ChaCha8, full-model residual sd exactly σ), as in the reconstruction, so the
//! fitted coefficients equal the truth to the file's ten significant digits and
//! the stepwise regression keeps exactly the true terms when each stands well
//! above its standard error.

use super::csv::{dynamic_runs_with_banner, format_shortest_significant};
use super::dynamic_data::{
    runs_from_plan, DynamicNoise, DynamicTruth, NoiseKind, PlannedRun, ResponseTruth, RunPlan,
    TunnelFlow,
};
use super::ReconstructError;
use mavpc_aero::tunnel::{
    AerodynamicCoefficient, DynamicFactor, DynamicFamily, PointType, TurbulenceGrid,
};
use mavpc_numerics::linsys::Matrix;
use mavpc_numerics::regression::{Factor, ResponseSurface, Units};
use serde::Deserialize;
use std::collections::BTreeMap;

/// The name of the truth file in an example directory.
pub const TRUTH_FILE: &str = "truth.yaml";

/// A `truth.yaml` (module documentation).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExampleTruth {
    /// One line saying what the data set is (the file's second comment line).
    pub title: String,
    pub family: DynamicFamily,
    /// The data file written beside `truth.yaml`.
    pub output: String,
    /// Seed of the noise and of the run order.
    pub seed: u64,
    /// σ of the noise per response.
    pub noise: PerResponse<f64>,
    pub flow: TunnelFlow,
    /// Low, middle and high level per factor, by data-file column.
    pub levels: BTreeMap<String, [f64; 3]>,
    /// The intensities each grid gives (the `grid` column), by grid name.
    pub grids: BTreeMap<String, Vec<f64>>,
    pub design: ExampleDesign,
    /// Natural-unit coefficient per term (`1`, `a`, `a*I`, `I^2`, …) per response.
    pub coefficients: PerResponse<BTreeMap<String, f64>>,
}

/// One value per response, keyed CL, CD, CM.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerResponse<T> {
    #[serde(rename = "CL")]
    pub lift: T,
    #[serde(rename = "CD")]
    pub drag: T,
    #[serde(rename = "CM")]
    pub pitching_moment: T,
}

impl<T> PerResponse<T> {
    fn get(&self, c: AerodynamicCoefficient) -> &T {
        match c {
            AerodynamicCoefficient::Lift => &self.lift,
            AerodynamicCoefficient::Drag => &self.drag,
            AerodynamicCoefficient::PitchingMoment => &self.pitching_moment,
        }
    }
}

/// The runs of the design (module documentation).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExampleDesign {
    pub factorial: Factorial,
    pub face_points: bool,
    #[serde(default)]
    pub center_runs: usize,
    /// Factor values by column; the factors not named are at their middle level.
    #[serde(default)]
    pub extra_runs: Vec<BTreeMap<String, f64>>,
    /// Standard orders (1-based) run once more, at the end.
    #[serde(default)]
    pub replicates: Vec<u32>,
}

/// The two-level part of the design.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Factorial {
    /// 2⁵ runs.
    Full,
    /// 2⁵⁻¹ runs, I = the product of the other four signs (resolution V).
    Half,
    None,
}

/// A generated example: the data file's name and text.
#[derive(Debug, Clone, PartialEq)]
pub struct ExampleData {
    pub file_name: String,
    pub csv: String,
}

impl ExampleTruth {
    /// Parses `text` (the truth file `file`, for messages).
    pub fn parse(text: &str, file: &str) -> Result<Self, ReconstructError> {
        mavpc_yaml::from_str(text).map_err(|e| ReconstructError::Parse {
            what: file.to_owned(),
            message: e.to_string(),
        })
    }
}

/// An error in the truth file `file` at `key`.
fn truth_error(file: &str, key: impl Into<String>, message: impl Into<String>) -> ReconstructError {
    ReconstructError::ExampleTruth {
        file: file.to_owned(),
        key: key.into(),
        message: message.into(),
    }
}

/// The data set `truth` (read from `file`) describes.
pub fn generate_example(truth: &ExampleTruth, file: &str) -> Result<ExampleData, ReconstructError> {
    let factors = truth.family.factors();
    let levels = factor_levels(truth, file)?;
    let (points, mut runs) = design_points(&truth.design, &levels, &factors, file)?;
    for (run, point) in runs.iter_mut().zip(&points) {
        run.grid = grid_of(truth, point[4], file)?;
    }
    let natural = Matrix::from_fn(points.len(), factors.len(), |i, j| points[i][j]);
    let surface = ResponseSurface::new(
        factors
            .iter()
            .enumerate()
            .map(|(j, f)| Factor::from_extremes(f.key(), natural.column(j).as_slice()))
            .collect::<Result<Vec<_>, _>>()?,
    )?;
    let dynamic_truth = natural_truth(truth, &surface, file)?;
    let noise = DynamicNoise {
        kind: NoiseKind::OrthogonalToFullModel,
        sigma_lift: truth.noise.lift,
        sigma_drag: truth.noise.drag,
        sigma_pitching_moment: truth.noise.pitching_moment,
        seed: truth.seed,
    };
    let plan = RunPlan {
        natural,
        runs,
        other_configuration: 0.0,
    };
    let generated = runs_from_plan(
        &plan,
        &dynamic_truth,
        truth.family,
        &surface,
        &noise,
        &truth.flow,
    )?;
    Ok(ExampleData {
        file_name: truth.output.clone(),
        csv: dynamic_runs_with_banner(&generated, &banner(truth, &plan.runs)),
    })
}

/// Low, middle and high level of each factor of the family, in family order;
/// a missing or unknown column is an error naming it.
fn factor_levels(truth: &ExampleTruth, file: &str) -> Result<Vec<[f64; 3]>, ReconstructError> {
    let factors = truth.family.factors();
    if let Some(unknown) = truth
        .levels
        .keys()
        .find(|k| !factors.iter().any(|f| f.column() == k.as_str()))
    {
        return Err(truth_error(
            file,
            format!("levels.{unknown}"),
            format!("not a factor of the {} family", truth.family.name()),
        ));
    }
    factors
        .iter()
        .map(|f| {
            let [low, middle, high] = *truth.levels.get(f.column()).ok_or_else(|| {
                truth_error(file, "levels", format!("no levels of `{}`", f.column()))
            })?;
            if low < middle && middle < high {
                Ok([low, middle, high])
            } else {
                Err(truth_error(
                    file,
                    format!("levels.{}", f.column()),
                    "expected low < middle < high",
                ))
            }
        })
        .collect()
}

/// The design points (natural values in family order) and their runs, in
/// standard order (module documentation); grids are set later.
fn design_points(
    design: &ExampleDesign,
    levels: &[[f64; 3]],
    factors: &[DynamicFactor; 5],
    file: &str,
) -> Result<(Vec<[f64; 5]>, Vec<PlannedRun>), ReconstructError> {
    let middle: [f64; 5] = std::array::from_fn(|j| levels[j][1]);
    let mut points: Vec<([f64; 5], PointType)> = two_level_points(design.factorial, levels)
        .into_iter()
        .map(|p| (p, PointType::Factorial))
        .collect();
    if design.face_points {
        for j in 0..5 {
            for side in [0, 2] {
                let mut p = middle;
                p[j] = levels[j][side];
                points.push((p, PointType::Axial));
            }
        }
    }
    points.extend((0..design.center_runs).map(|_| (middle, PointType::Center)));
    for (i, extra) in design.extra_runs.iter().enumerate() {
        let mut p = middle;
        for (column, &value) in extra {
            let j = factors
                .iter()
                .position(|f| f.column() == column.as_str())
                .ok_or_else(|| {
                    truth_error(
                        file,
                        format!("design.extra_runs[{i}].{column}"),
                        "not a factor",
                    )
                })?;
            p[j] = value;
        }
        points.push((p, PointType::Additional));
    }
    let planned = points.len();
    for &k in &design.replicates {
        let index = (k as usize).checked_sub(1).filter(|&i| i < planned);
        let i = index.ok_or_else(|| {
            truth_error(
                file,
                "design.replicates",
                format!("standard order {k} is not one of the {planned} planned runs"),
            )
        })?;
        points.push(points[i]);
    }
    let runs = (1..)
        .zip(&points)
        .map(|(std_order, &(_, point_type))| PlannedRun {
            std_order,
            point_type,
            grid: TurbulenceGrid::None,
        })
        .collect();
    Ok((points.into_iter().map(|(p, _)| p).collect(), runs))
}

/// The factorial points at the low (sign −) and high (+) levels, first factor
/// fastest; in the half fraction the last factor's sign is the product of the
/// others'.
fn two_level_points(factorial: Factorial, levels: &[[f64; 3]]) -> Vec<[f64; 5]> {
    let free = match factorial {
        Factorial::Full => 5,
        Factorial::Half => 4,
        Factorial::None => return Vec::new(),
    };
    (0..1u32 << free)
        .map(|r| {
            let mut high = [false; 5];
            for (j, h) in high.iter_mut().enumerate().take(free) {
                *h = (r >> j) & 1 == 1;
            }
            if free == 4 {
                // sign(I) = Π signs: high when an even number of the four are low.
                high[4] = high[..4].iter().filter(|h| !**h).count() % 2 == 0;
            }
            std::array::from_fn(|j| levels[j][if high[j] { 2 } else { 0 }])
        })
        .collect()
}

/// The grid whose intensities include `intensity_pct`.
fn grid_of(
    truth: &ExampleTruth,
    intensity_pct: f64,
    file: &str,
) -> Result<TurbulenceGrid, ReconstructError> {
    let listed = |name: &str| {
        truth.grids.get(name).is_some_and(|list| {
            list.iter()
                .any(|&v| (v - intensity_pct).abs() <= 1e-9 * v.abs().max(1.0))
        })
    };
    if let Some(unknown) = truth
        .grids
        .keys()
        .find(|k| !TurbulenceGrid::ALL.iter().any(|g| g.name() == k.as_str()))
    {
        return Err(truth_error(
            file,
            format!("grids.{unknown}"),
            "not a grid (none, grid1, grid2)",
        ));
    }
    TurbulenceGrid::ALL
        .into_iter()
        .find(|g| listed(g.name()))
        .ok_or_else(|| {
            truth_error(
                file,
                "grids",
                format!("no grid lists the intensity {intensity_pct} % of the design"),
            )
        })
}

/// The truth as natural-unit response models over `surface`; a term set that
/// the coding does not map onto itself (an `a*I` without `a`, say) is an
/// error, since its natural table would then hold terms that are not true.
fn natural_truth(
    truth: &ExampleTruth,
    surface: &ResponseSurface,
    file: &str,
) -> Result<DynamicTruth, ReconstructError> {
    let mut responses = Vec::new();
    for c in AerodynamicCoefficient::ALL {
        let coefficients = truth.coefficients.get(c).clone();
        coefficients
            .keys()
            .map(|k| surface.parse_term(k))
            .collect::<Result<Vec<_>, _>>()
            .and_then(|terms| surface.coding_transform(&terms))
            .map_err(|e| {
                truth_error(file, format!("coefficients.{}", c.symbol()), e.to_string())
            })?;
        responses.push(ResponseTruth {
            family: truth.family,
            coefficient: c,
            units: Units::Natural,
            coefficients,
        });
    }
    Ok(DynamicTruth {
        coding: surface
            .factors()
            .iter()
            .map(|f| (f.key.clone(), (f.center, f.half_range)))
            .collect(),
        responses,
    })
}

/// The comment block of the data file: what it is, how it was made.
fn banner(truth: &ExampleTruth, runs: &[PlannedRun]) -> Vec<String> {
    let count = |t: PointType| runs.iter().filter(|r| r.point_type == t).count();
    let replicates = truth.design.replicates.len();
    let sigma = |c| format_shortest_significant(*truth.noise.get(c), 6);
    vec![
        "SYNTHETIC EXAMPLE DATA - NOT MEASUREMENTS".to_owned(),
        truth.title.clone(),
        "Generated from the known coefficients in truth.yaml beside this file (natural units), so".to_owned(),
        "this project's regression can be checked against them. Regenerate (or --check) with:".to_owned(),
        "  cargo run --release -- generate-example <this directory>".to_owned(),
        format!(
            "Design: {} runs ({} factorial, {} axial, {} center, {} additional, of which {replicates} replicate earlier runs).",
            runs.len(),
            count(PointType::Factorial),
            count(PointType::Axial),
            count(PointType::Center),
            count(PointType::Additional),
        ),
        format!(
            "Noise orthogonal to the full quadratic model (sigma CL {}, CD {}, CM {}; ChaCha8 seed {}).",
            sigma(AerodynamicCoefficient::Lift),
            sigma(AerodynamicCoefficient::Drag),
            sigma(AerodynamicCoefficient::PitchingMoment),
            truth.seed
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_half_fraction_has_the_sign_of_i_the_product_of_the_others() {
        let levels = [[-1.0, 0.0, 1.0]; 5];
        let half = two_level_points(Factorial::Half, &levels);
        assert_eq!(half.len(), 16);
        for p in &half {
            assert_eq!(p[4], p[0] * p[1] * p[2] * p[3]);
        }
        // Resolution V: every main effect and two-factor interaction column is
        // balanced (sums to zero), so none is aliased with the intercept.
        for i in 0..5 {
            assert_eq!(half.iter().map(|p| p[i]).sum::<f64>(), 0.0);
            for j in i + 1..5 {
                assert_eq!(half.iter().map(|p| p[i] * p[j]).sum::<f64>(), 0.0);
            }
        }
        assert_eq!(two_level_points(Factorial::Full, &levels).len(), 32);
        assert!(two_level_points(Factorial::None, &levels).is_empty());
    }
}
