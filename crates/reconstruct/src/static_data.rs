//! Reconstruction of the RMIT static data set (Sec 4.1): 5 α × 4 β × 2 Λ_LE × 2 I = 80 runs.
//!
//! Every analysed subset (one line per β over α for lift and My, one line per α over β
//! for sideforce, Mx and Mz) is built as y = c + s·x + k·u:
//! - u is a unit vector orthogonal to [1, x], so the least-squares slope of the subset is
//!   exactly s and its residual exactly k·u;
//! - the slopes s of a configuration are mean + sd·z with a standardized pattern z (mean 0,
//!   sample sd 1), so their mean and sample sd are exactly the printed ones (the published
//!   Table 4-6 slopes are used as they are where they exist);
//! - k ≥ 0 is solved by bisection so that the subset's NRMSD (Eq 4-1) equals the printed
//!   value.
//!
//! Why not random noise: with 2–3 residual degrees of freedom per subset, the NRMSD and
//! slope scatter of i.i.d. noise vary so widely from subset to subset that no noise level
//! reproduces Tables 4-1…4-11; only a construction hits them exactly. The patterns are
//! RNG-free: z over the four β is the standardized Table 4-6 pattern, z over the five α a
//! standardized ramp; u is a discrete orthogonal polynomial in the level index (concave,
//! stall-like quadratic for lift, cubic for My, a quadratic/cubic blend alternating in sign
//! with α for the β-derivatives).
//!
//! Intercepts: lift is zero at α = −2° (the zero-lift angle of a NACA 2410 section); the
//! other channels start from zero at α = 0 or β = 0 and are then shifted by a constant per
//! channel and configuration so that the data lie inside the z-axis limits of
//! Figures 4-3…4-6 with a margin (a constant shift changes neither slopes nor NRMSD). Drag is
//! not analysed in Chapter 4; it is filled from a simple drag polar and scaled down if it
//! would leave its axis.

use super::ReconstructError;
use mavpc_aero::tunnel::{
    nrmsd, BalanceLoads, BalanceReading, FlightAngle, LoadChannel, RawBalanceReadings,
    StaticConfiguration, StaticDerivative, StaticRun,
};
use mavpc_numerics::linsys::Matrix;
use mavpc_numerics::regression::fit_ols;
use mavpc_published::PublishedDocument;
use serde::{Deserialize, Serialize};
use statrs::statistics::Statistics;

/// Published statistics of one derivative in one configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DerivativeTargets {
    pub derivative: StaticDerivative,
    /// Mean of the subset slopes (Tables 4-7…4-11).
    pub mean_slope: f64,
    /// Sample sd of the subset slopes (Tables 4-7…4-11).
    pub sample_sd_slope: f64,
    /// Individual subset slopes where published (Table 4-6); otherwise built from the
    /// mean, sd and pattern.
    pub slopes: Option<Vec<f64>>,
    /// NRMSD per subset in percent (Tables 4-1…4-5), in held-angle level order.
    pub nrmsd_pct: Vec<f64>,
}

/// Axis range of one channel in the configuration's figure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisLimits {
    pub channel: LoadChannel,
    pub lower: f64,
    pub upper: f64,
}

/// Targets of one configuration (one of Figures 4-3…4-6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConfigurationTargets {
    pub configuration: StaticConfiguration,
    pub derivatives: Vec<DerivativeTargets>,
    pub axis_limits: Vec<AxisLimits>,
}

/// Everything the static generator needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticTargets {
    /// α levels, ascending (the regressor of the α-derivatives).
    pub alpha_levels_deg: Vec<f64>,
    /// β levels in table order (0, −3, −6, −9).
    pub beta_levels_deg: Vec<f64>,
    pub airspeed_m_s: f64,
    pub wing_area_m2: f64,
    /// Standardized slope pattern over the β levels (α-derivatives).
    pub alpha_slope_pattern: Vec<f64>,
    /// Standardized slope pattern over the α levels (β-derivatives).
    pub beta_slope_pattern: Vec<f64>,
    pub configurations: Vec<ConfigurationTargets>,
}

/// Published tables of each derivative: (NRMSD table, mean ± sd table).
fn published_tables(derivative: StaticDerivative) -> (&'static str, &'static str) {
    match derivative {
        StaticDerivative::LiftAlpha => ("table_4_1", "table_4_7"),
        StaticDerivative::PitchMomentAlpha => ("table_4_2", "table_4_8"),
        StaticDerivative::SideforceBeta => ("table_4_3", "table_4_9"),
        StaticDerivative::RollMomentBeta => ("table_4_4", "table_4_10"),
        StaticDerivative::YawMomentBeta => ("table_4_5", "table_4_11"),
    }
}

/// Figures 4-3…4-6, one per configuration (their `conditions` say which).
const CONFIGURATION_FIGURES: [&str; 4] = ["fig_4_3", "fig_4_4", "fig_4_5", "fig_4_6"];

const CONFIGURATION_COLUMNS: [&str; 2] = ["sweep_le_deg", "turbulence_intensity_pct"];

fn standardize(values: &[f64]) -> Vec<f64> {
    let mean = values.iter().mean();
    let sd = values.iter().std_dev();
    values.iter().map(|v| (v - mean) / sd).collect()
}

impl StaticTargets {
    /// Targets from the published Chapter 4 values: test matrix (Sec 4.1.2), wing area
    /// (Sec 4.1.1), Tables 4-1…4-11 and the axis limits of Figures 4-3…4-6.
    pub fn from_published(doc: &PublishedDocument) -> Result<Self, ReconstructError> {
        let matrix = doc.entry("prose_4_static_test_matrix")?;
        let levels = |label: &str| matrix.row_numbers(matrix.row_labelled(label)?);
        let alpha_levels_deg = levels("alpha_deg")?;
        let beta_levels_deg = levels("beta_deg")?;
        let airspeed_m_s =
            *levels("airspeed_m_s")?
                .first()
                .ok_or_else(|| ReconstructError::MissingField {
                    id: matrix.id.clone(),
                    what: "airspeed".into(),
                })?;
        let wing_area_m2 = doc.entry("prose_4_geometry")?.value("wing_area_m2")?;

        let table_4_6 = doc.entry("table_4_6")?;
        let reference = StaticConfiguration {
            sweep_le_deg: table_4_6.condition(CONFIGURATION_COLUMNS[0])?,
            turbulence_intensity_pct: table_4_6.condition(CONFIGURATION_COLUMNS[1])?,
        };
        let reference_slopes = beta_levels_deg
            .iter()
            .map(|&b| {
                table_4_6.number(
                    table_4_6.row_matching(&["beta_deg"], &[b])?,
                    "lift_curve_slope_N_per_deg",
                )
            })
            .collect::<Result<Vec<_>, _>>()?;

        let summary_table = doc.entry(published_tables(StaticDerivative::LiftAlpha).1)?;
        let configurations = (0..summary_table.rows.len())
            .map(|row| {
                let configuration = StaticConfiguration {
                    sweep_le_deg: summary_table.number(row, CONFIGURATION_COLUMNS[0])?,
                    turbulence_intensity_pct: summary_table
                        .number(row, CONFIGURATION_COLUMNS[1])?,
                };
                let derivatives = StaticDerivative::ALL
                    .iter()
                    .map(|&derivative| {
                        // Table 4-6 prints the subset slopes of Lα in its configuration.
                        let slopes = (derivative == StaticDerivative::LiftAlpha
                            && configuration == reference)
                            .then(|| reference_slopes.clone());
                        DerivativeTargets::from_published(doc, derivative, configuration, slopes)
                    })
                    .collect::<Result<Vec<_>, ReconstructError>>()?;
                Ok(ConfigurationTargets {
                    configuration,
                    derivatives,
                    axis_limits: published_axis_limits(doc, configuration)?,
                })
            })
            .collect::<Result<Vec<_>, ReconstructError>>()?;

        let ramp: Vec<f64> = (0..alpha_levels_deg.len()).map(|i| i as f64).collect();
        Ok(Self {
            alpha_slope_pattern: standardize(&reference_slopes),
            beta_slope_pattern: standardize(&ramp),
            alpha_levels_deg,
            beta_levels_deg,
            airspeed_m_s,
            wing_area_m2,
            configurations,
        })
    }
}

impl DerivativeTargets {
    /// The printed mean and sample sd of the slopes (Tables 4-7…4-11) and the
    /// NRMSD per subset (Tables 4-1…4-5) of `derivative` in `configuration`.
    fn from_published(
        doc: &PublishedDocument,
        derivative: StaticDerivative,
        configuration: StaticConfiguration,
        slopes: Option<Vec<f64>>,
    ) -> Result<Self, ReconstructError> {
        let key = configuration_key(configuration);
        let (nrmsd_id, summary_id) = published_tables(derivative);
        let summary = doc.entry(summary_id)?;
        let i = summary.row_matching(&CONFIGURATION_COLUMNS, &key)?;
        let nrmsd_table = doc.entry(nrmsd_id)?;
        let j = nrmsd_table.row_matching(&CONFIGURATION_COLUMNS, &key)?;
        Ok(Self {
            derivative,
            mean_slope: summary.number(i, &summary.columns[2])?,
            sample_sd_slope: summary.number(i, &summary.columns[3])?,
            slopes,
            nrmsd_pct: nrmsd_table.columns[2..]
                .iter()
                .map(|c| nrmsd_table.number(j, c))
                .collect::<Result<_, _>>()?,
        })
    }

    /// One slope per held-angle level: the printed ones, or mean + sd·z for the
    /// standardized `pattern` z; the NRMSD values must also be one per level.
    fn subset_slopes(&self, pattern: &[f64], levels: usize) -> Result<Vec<f64>, ReconstructError> {
        let slopes: Vec<f64> = match &self.slopes {
            Some(s) => s.clone(),
            None => pattern
                .iter()
                .map(|z| self.mean_slope + self.sample_sd_slope * z)
                .collect(),
        };
        for (what, got) in [
            ("slopes", slopes.len()),
            ("NRMSD values", self.nrmsd_pct.len()),
        ] {
            if got != levels {
                return Err(ReconstructError::LengthMismatch {
                    what: format!("{:?} {what} (one per held-angle level)", self.derivative),
                    expected: levels,
                    got,
                });
            }
        }
        Ok(slopes)
    }
}

/// (Λ_LE, I) of a configuration, as the published tables' configuration columns.
fn configuration_key(configuration: StaticConfiguration) -> [f64; 2] {
    [
        configuration.sweep_le_deg,
        configuration.turbulence_intensity_pct,
    ]
}

/// The z-axis limits of every channel in the figure of `configuration`
/// (Figures 4-3…4-6; none if no figure shows it).
fn published_axis_limits(
    doc: &PublishedDocument,
    configuration: StaticConfiguration,
) -> Result<Vec<AxisLimits>, ReconstructError> {
    let key = configuration_key(configuration);
    let mut axis_limits = Vec::new();
    for id in CONFIGURATION_FIGURES {
        let figure = doc.entry(id)?;
        if [
            figure.condition(CONFIGURATION_COLUMNS[0])?,
            figure.condition(CONFIGURATION_COLUMNS[1])?,
        ] == key
        {
            for channel in LoadChannel::ALL {
                let (lower, upper) = figure.panel_range(channel.column(), "z")?;
                axis_limits.push(AxisLimits {
                    channel,
                    lower,
                    upper,
                });
            }
        }
    }
    Ok(axis_limits)
}

/// Drag polar used to fill the (unanalysed) drag channel:
/// D = q·S·(CD0 + k·CL²)·(1 + k_β·β²), CL = L/(q·S).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DragPolar {
    /// Air density for q = ½ρV² (ISA sea level; the text gives none).
    pub air_density_kg_m3: f64,
    pub zero_lift_drag_coefficient: f64,
    pub induced_drag_factor: f64,
    pub sideslip_drag_factor_per_deg2: f64,
}

impl Default for DragPolar {
    fn default() -> Self {
        Self {
            air_density_kg_m3: 1.225,
            zero_lift_drag_coefficient: 0.04,
            induced_drag_factor: 0.16,
            sideslip_drag_factor_per_deg2: 0.002,
        }
    }
}

/// Mid-times of the four averaging windows of a run (s after the tare). Sec 4.1.2 gives
/// the window lengths (5 s, 2 min, 5 s, 5 s) but not the ramp or spin-down times; the
/// default assumes 30 s to reach speed and 60 s to stop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunTimeline {
    pub pre_mid_s: f64,
    pub main_mid_s: f64,
    pub post_mid_s: f64,
    pub wind_off_mid_s: f64,
}

impl Default for RunTimeline {
    fn default() -> Self {
        Self {
            pre_mid_s: 32.5,
            main_mid_s: 95.0,
            post_mid_s: 157.5,
            wind_off_mid_s: 222.5,
        }
    }
}

/// A linear balance drift d(t) = offset + rate·t for synthesizing raw readings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SyntheticDrift {
    pub offset: BalanceLoads,
    pub rate_per_s: BalanceLoads,
    pub timeline: RunTimeline,
}

impl SyntheticDrift {
    /// The four readings of a run whose drift-free loads are `loads`.
    fn readings(&self, loads: &BalanceLoads) -> RawBalanceReadings {
        let reading = |t: f64, wind_on: bool| {
            let drift = self.offset.zip_with(&self.rate_per_s, |d0, r| d0 + r * t);
            BalanceReading {
                mid_time_s: t,
                loads: drift.zip_with(loads, |d, l| if wind_on { d + l } else { d }),
            }
        };
        RawBalanceReadings {
            pre: reading(self.timeline.pre_mid_s, true),
            main: reading(self.timeline.main_mid_s, true),
            post: reading(self.timeline.post_mid_s, true),
            wind_off: reading(self.timeline.wind_off_mid_s, false),
        }
    }
}

/// Choices of the static generator that the text does not fix.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticGeneratorOptions {
    /// Zero-lift angle of attack (NACA 2410 section: about −2°).
    pub zero_lift_alpha_deg: f64,
    /// Margin kept inside each figure axis, as a fraction of the axis range.
    pub axis_margin_fraction: f64,
    pub drag: DragPolar,
    /// If set, each run also carries raw readings with this drift, so that the drift
    /// correction returns the generated loads.
    pub raw_readings: Option<SyntheticDrift>,
}

impl Default for StaticGeneratorOptions {
    fn default() -> Self {
        Self {
            zero_lift_alpha_deg: -2.0,
            axis_margin_fraction: 0.02,
            drag: DragPolar::default(),
            raw_readings: None,
        }
    }
}

fn unit(v: &[f64]) -> Vec<f64> {
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.iter().map(|x| x / norm).collect()
}

fn line_design(x: &[f64]) -> Matrix {
    Matrix::from_fn(x.len(), 2, |i, j| if j == 0 { 1.0 } else { x[i] })
}

/// Discrete orthogonal polynomial of `degree` in the level index t = 0…n−1: the residual
/// of t^degree on 1, t, …, t^(degree−1) (for n = 5: degree 2 ∝ (2, −1, −2, −1, 2),
/// degree 3 ∝ (−1, 2, 0, −2, 1); for n = 4: (1, −1, −1, 1), (−1, 3, −3, 1)).
fn index_polynomial(n: usize, degree: usize) -> Result<Vec<f64>, ReconstructError> {
    let x = Matrix::from_fn(n, degree, |i, j| (i as f64).powi(j as i32));
    let y: Vec<f64> = (0..n).map(|i| (i as f64).powi(degree as i32)).collect();
    Ok(fit_ols(&x, &y)?.residuals)
}

/// Unit vector along the part of `shape` orthogonal to [1, x] (a no-op projection for
/// equally spaced levels, where the index polynomials are already orthogonal to lines).
fn orthonormal_to_line(shape: &[f64], x: &[f64]) -> Result<Vec<f64>, ReconstructError> {
    Ok(unit(&fit_ols(&line_design(x), shape)?.residuals))
}

/// The unit residual vectors of every subset.
struct ResidualShapes {
    lift: Vec<f64>,
    pitch_moment: Vec<f64>,
    /// One per α level (the β-derivative subsets).
    beta: Vec<Vec<f64>>,
}

impl ResidualShapes {
    fn new(alpha_deg: &[f64], beta_deg: &[f64]) -> Result<Self, ReconstructError> {
        let quadratic_alpha = index_polynomial(alpha_deg.len(), 2)?;
        let lift = orthonormal_to_line(
            &quadratic_alpha.iter().map(|v| -v).collect::<Vec<_>>(),
            alpha_deg,
        )?;
        let pitch_moment = orthonormal_to_line(&index_polynomial(alpha_deg.len(), 3)?, alpha_deg)?;
        let quadratic_beta = unit(&index_polynomial(beta_deg.len(), 2)?);
        let cubic_beta = unit(&index_polynomial(beta_deg.len(), 3)?);
        let beta = (0..alpha_deg.len())
            .map(|i| {
                let sign = if i % 2 == 0 { 0.5 } else { -0.5 };
                let shape: Vec<f64> = quadratic_beta
                    .iter()
                    .zip(&cubic_beta)
                    .map(|(q, c)| q + sign * c)
                    .collect();
                orthonormal_to_line(&shape, beta_deg)
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            lift,
            pitch_moment,
            beta,
        })
    }

    fn residual(&self, derivative: StaticDerivative, held_index: usize) -> &[f64] {
        match derivative {
            StaticDerivative::LiftAlpha => &self.lift,
            StaticDerivative::PitchMomentAlpha => &self.pitch_moment,
            _ => &self.beta[held_index],
        }
    }
}

/// k ≥ 0 with NRMSD(base + k·u, base) = target (Eq 4-1), by bisection. As k → ∞ the NRMSD
/// tends to rms(u)/range(u), so larger targets are unreachable with this u.
fn residual_scale(
    base: &[f64],
    u: &[f64],
    target: f64,
    derivative: StaticDerivative,
    held_angle_deg: f64,
) -> Result<f64, ReconstructError> {
    if target == 0.0 {
        return Ok(0.0);
    }
    let at = |k: f64| -> Result<f64, ReconstructError> {
        let y: Vec<f64> = base.iter().zip(u).map(|(b, v)| b + k * v).collect();
        Ok(nrmsd(&y, base)?)
    };
    let supremum = nrmsd(u, &vec![0.0; u.len()])?;
    let unattainable = || ReconstructError::UnattainableNrmsd {
        derivative,
        held_angle_deg,
        target_pct: 100.0 * target,
        supremum_pct: 100.0 * supremum,
    };
    if target >= supremum {
        return Err(unattainable());
    }
    let mut high = 1e-6;
    while at(high)? < target {
        high *= 2.0;
        if !high.is_finite() {
            return Err(unattainable());
        }
    }
    let mut low = 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (low + high);
        if mid <= low || mid >= high {
            break;
        }
        if at(mid)? < target {
            low = mid;
        } else {
            high = mid;
        }
    }
    Ok(0.5 * (low + high))
}

/// Shift `values` by a constant so that they lie inside [lower + m, upper − m],
/// m = margin·(upper − lower); no shift if they already do.
fn shift_into_axis(
    values: &mut [f64],
    limits: &AxisLimits,
    margin_fraction: f64,
) -> Result<(), ReconstructError> {
    let margin = margin_fraction * (limits.upper - limits.lower);
    let (low, high) = (limits.lower + margin, limits.upper - margin);
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if max - min > high - low {
        return Err(ReconstructError::AxisTooNarrow {
            channel: limits.channel,
            data_span: max - min,
            lower: limits.lower,
            upper: limits.upper,
        });
    }
    let shift = if min < low {
        low - min
    } else if max > high {
        high - max
    } else {
        0.0
    };
    values.iter_mut().for_each(|v| *v += shift);
    Ok(())
}

/// The 80-run (for the published targets) static data set; rows ordered by
/// configuration, then β, then α.
pub fn generate_static(
    targets: &StaticTargets,
    options: &StaticGeneratorOptions,
) -> Result<Vec<StaticRun>, ReconstructError> {
    for (what, pattern, n) in [
        (
            "alpha_slope_pattern",
            &targets.alpha_slope_pattern,
            targets.beta_levels_deg.len(),
        ),
        (
            "beta_slope_pattern",
            &targets.beta_slope_pattern,
            targets.alpha_levels_deg.len(),
        ),
    ] {
        if pattern.len() != n {
            return Err(ReconstructError::LengthMismatch {
                what: format!("{what} entries (one per held-angle level)"),
                expected: n,
                got: pattern.len(),
            });
        }
        let (mean, sd) = (pattern.iter().mean(), pattern.iter().std_dev());
        if mean.abs() > 1e-9 || (sd - 1.0).abs() > 1e-9 {
            return Err(ReconstructError::PatternNotStandardized {
                what: what.into(),
                mean,
                sd,
            });
        }
    }
    let shapes = ResidualShapes::new(&targets.alpha_levels_deg, &targets.beta_levels_deg)?;
    let mut runs = Vec::new();
    for configuration in &targets.configurations {
        runs.extend(generate_configuration(
            targets,
            configuration,
            &shapes,
            options,
        )?);
    }
    Ok(runs)
}

fn generate_configuration(
    targets: &StaticTargets,
    config: &ConfigurationTargets,
    shapes: &ResidualShapes,
    options: &StaticGeneratorOptions,
) -> Result<Vec<StaticRun>, ReconstructError> {
    let (alpha, beta) = (&targets.alpha_levels_deg, &targets.beta_levels_deg);
    let mut loads = vec![BalanceLoads::default(); alpha.len() * beta.len()];
    for derivative in StaticDerivative::ALL {
        let target = config
            .derivatives
            .iter()
            .find(|t| t.derivative == derivative)
            .ok_or(ReconstructError::MissingTarget {
                derivative,
                sweep_le_deg: config.configuration.sweep_le_deg,
                turbulence_intensity_pct: config.configuration.turbulence_intensity_pct,
            })?;
        write_subset_lines(&mut loads, targets, target, shapes, options)?;
        let channel = derivative.channel();
        if let Some(limits) = config.axis_limits.iter().find(|l| l.channel == channel) {
            let mut values: Vec<f64> = loads.iter().map(|l| l.get(channel)).collect();
            shift_into_axis(&mut values, limits, options.axis_margin_fraction)?;
            loads
                .iter_mut()
                .zip(values)
                .for_each(|(l, v)| *l.get_mut(channel) = v);
        }
    }
    fill_drag(&mut loads, beta, alpha.len(), targets, config, options);
    let runs = (0..beta.len())
        .flat_map(|b| (0..alpha.len()).map(move |a| (a, b)))
        .map(|(a, b)| {
            let loads = loads[cell_index(alpha.len(), a, b)];
            StaticRun {
                sweep_le_deg: config.configuration.sweep_le_deg,
                turbulence_intensity_pct: config.configuration.turbulence_intensity_pct,
                alpha_deg: alpha[a],
                beta_deg: beta[b],
                airspeed_m_s: targets.airspeed_m_s,
                raw: options.raw_readings.map(|d| d.readings(&loads)),
                loads,
            }
        })
        .collect();
    Ok(runs)
}

/// The channel of `target`'s derivative in `loads` (cells β-major, α fastest):
/// per held-angle level, the line with the target slope plus its residual
/// shape scaled to the target NRMSD.
fn write_subset_lines(
    loads: &mut [BalanceLoads],
    targets: &StaticTargets,
    target: &DerivativeTargets,
    shapes: &ResidualShapes,
    options: &StaticGeneratorOptions,
) -> Result<(), ReconstructError> {
    let derivative = target.derivative;
    let (alpha, beta) = (&targets.alpha_levels_deg, &targets.beta_levels_deg);
    let (x, held, pattern) = match derivative.with_respect_to() {
        FlightAngle::Alpha => (alpha, beta, &targets.alpha_slope_pattern),
        FlightAngle::Beta => (beta, alpha, &targets.beta_slope_pattern),
    };
    let slopes = target.subset_slopes(pattern, held.len())?;
    let channel = derivative.channel();
    for (i, &held_angle_deg) in held.iter().enumerate() {
        let s = slopes[i];
        let intercept = if derivative == StaticDerivative::LiftAlpha {
            -options.zero_lift_alpha_deg * s
        } else {
            0.0
        };
        let base: Vec<f64> = x.iter().map(|v| intercept + s * v).collect();
        let u = shapes.residual(derivative, i);
        let k = residual_scale(
            &base,
            u,
            target.nrmsd_pct[i] / 100.0,
            derivative,
            held_angle_deg,
        )?;
        for (j, (b, v)) in base.iter().zip(u).enumerate() {
            let cell = match derivative.with_respect_to() {
                FlightAngle::Alpha => cell_index(alpha.len(), j, i),
                FlightAngle::Beta => cell_index(alpha.len(), i, j),
            };
            *loads[cell].get_mut(channel) = b + k * v;
        }
    }
    Ok(())
}

/// The cell of α level `a` and β level `b` in a configuration's loads (β-major,
/// α fastest: the run order of the file).
fn cell_index(alpha_count: usize, a: usize, b: usize) -> usize {
    b * alpha_count + a
}

fn fill_drag(
    loads: &mut [BalanceLoads],
    beta: &[f64],
    alpha_count: usize,
    targets: &StaticTargets,
    config: &ConfigurationTargets,
    options: &StaticGeneratorOptions,
) {
    let polar = &options.drag;
    let q_s = 0.5 * polar.air_density_kg_m3 * targets.airspeed_m_s.powi(2) * targets.wing_area_m2;
    for (cell, l) in loads.iter_mut().enumerate() {
        let cl = l.lift_N / q_s;
        let b = beta[cell / alpha_count];
        l.drag_N = q_s
            * (polar.zero_lift_drag_coefficient + polar.induced_drag_factor * cl * cl)
            * (1.0 + polar.sideslip_drag_factor_per_deg2 * b * b);
    }
    if let Some(limits) = config
        .axis_limits
        .iter()
        .find(|l| l.channel == LoadChannel::Drag)
    {
        let ceiling = limits.upper - options.axis_margin_fraction * (limits.upper - limits.lower);
        let max = loads
            .iter()
            .map(|l| l.drag_N)
            .fold(f64::NEG_INFINITY, f64::max);
        if max > ceiling {
            loads.iter_mut().for_each(|l| l.drag_N *= ceiling / max);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::csv::parse_records;
    use crate::fixtures::{as_printed, published_chapter_4};
    use crate::{static_runs_to_csv_string, CsvProvenance};
    use mavpc_aero::tunnel::{
        analyse_static, drift_correct_runs, neutral_point_shift, StaticAnalysis, WingGeometry,
    };

    fn provenance() -> CsvProvenance {
        CsvProvenance {
            title: "Roberts (2012) Sec 4.1 static tests (test)".into(),
            details: vec![],
        }
    }

    fn published_runs() -> (PublishedDocument, Vec<StaticRun>) {
        let doc = published_chapter_4();
        let targets = StaticTargets::from_published(&doc).unwrap();
        let runs = generate_static(&targets, &StaticGeneratorOptions::default()).unwrap();
        (doc, runs)
    }

    fn configuration(sweep_le_deg: f64, turbulence_intensity_pct: f64) -> StaticConfiguration {
        StaticConfiguration {
            sweep_le_deg,
            turbulence_intensity_pct,
        }
    }

    fn analysis_after_csv_round_trip(runs: &[StaticRun]) -> StaticAnalysis {
        let back: Vec<StaticRun> = parse_records(&static_runs_to_csv_string(runs, &provenance()));
        assert_eq!(back.len(), runs.len());
        analyse_static(&back).unwrap()
    }

    #[test]
    fn all_60_published_groups_recovered_after_csv_round_trip() {
        let (doc, runs) = published_runs();
        assert_eq!(runs.len(), 80);
        let analysis = analysis_after_csv_round_trip(&runs);
        let mut groups = 0;
        for derivative in StaticDerivative::ALL {
            let (nrmsd_id, summary_id) = published_tables(derivative);
            let (summary_table, nrmsd_table) =
                (doc.entry(summary_id).unwrap(), doc.entry(nrmsd_id).unwrap());
            for row in 0..summary_table.rows.len() {
                let config = configuration(
                    summary_table.number(row, "sweep_le_deg").unwrap(),
                    summary_table
                        .number(row, "turbulence_intensity_pct")
                        .unwrap(),
                );
                let summary = analysis.summary(config, derivative).unwrap();
                for (value, column) in [(summary.mean_slope, 2), (summary.sample_sd_slope, 3)] {
                    let printed = summary_table
                        .cell(row, &summary_table.columns[column])
                        .unwrap();
                    assert_eq!(
                        as_printed(value, printed),
                        printed,
                        "{summary_id} {config:?}"
                    );
                    groups += 1;
                }
                let j = nrmsd_table
                    .row_matching(
                        &CONFIGURATION_COLUMNS,
                        &[config.sweep_le_deg, config.turbulence_intensity_pct],
                    )
                    .unwrap();
                for (line, column) in summary.subsets.iter().zip(&nrmsd_table.columns[2..]) {
                    let printed = nrmsd_table.cell(j, column).unwrap();
                    assert_eq!(
                        as_printed(line.nrmsd_pct, printed),
                        printed,
                        "{nrmsd_id} {config:?} {column}"
                    );
                }
                groups += 1;
            }
        }
        assert_eq!(groups, 60);

        // Table 4-6: the four slopes as printed; the mean is 0.5314 (printed 0.5134, a digit
        // transposition; Table 4-7 uses 0.531) and σ the sample sd 0.0183.
        let table_4_6 = doc.entry("table_4_6").unwrap();
        let lift = analysis
            .summary(configuration(0.0, 1.2), StaticDerivative::LiftAlpha)
            .unwrap();
        for (i, line) in lift.subsets.iter().enumerate() {
            let printed = table_4_6.cell(i, "lift_curve_slope_N_per_deg").unwrap();
            assert_eq!(as_printed(line.slope, printed), printed);
        }
        let mean_row = table_4_6.row_labelled("Mean").unwrap();
        let printed_mean = table_4_6
            .cell(mean_row, "lift_curve_slope_N_per_deg")
            .unwrap();
        assert_eq!(printed_mean, "0.5134");
        assert_eq!(as_printed(lift.mean_slope, printed_mean), "0.5314");
        let sd_row = table_4_6.row_labelled("σ").unwrap();
        let printed_sd = table_4_6
            .cell(sd_row, "lift_curve_slope_N_per_deg")
            .unwrap();
        assert_eq!(as_printed(lift.sample_sd_slope, printed_sd), printed_sd);
    }

    #[test]
    fn generated_data_lie_inside_the_figure_axes() {
        let doc = published_chapter_4();
        let targets = StaticTargets::from_published(&doc).unwrap();
        let runs = generate_static(&targets, &StaticGeneratorOptions::default()).unwrap();
        for config in &targets.configurations {
            assert_eq!(config.axis_limits.len(), 6);
            for limits in &config.axis_limits {
                for run in runs
                    .iter()
                    .filter(|r| r.configuration() == config.configuration)
                {
                    let v = run.loads.get(limits.channel);
                    assert!(
                        v > limits.lower && v < limits.upper,
                        "{:?} {v} outside {limits:?}",
                        config.configuration
                    );
                }
            }
        }
        // Lift is zero at α = −2° up to the residual: the intercept of each lift line is 2·slope.
        let analysis = analyse_static(&runs).unwrap();
        for s in analysis
            .summaries
            .iter()
            .filter(|s| s.derivative == StaticDerivative::LiftAlpha)
        {
            for line in &s.subsets {
                assert!((line.intercept - 2.0 * line.slope).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn neutral_point_and_mac_shift_eq_4_10_to_4_14() {
        let (doc, runs) = published_runs();
        let analysis = analyse_static(&runs).unwrap();
        let g = doc.entry("prose_4_geometry").unwrap();
        let wing = WingGeometry {
            span_m: g.value("span_m").unwrap(),
            area_m2: g.value("wing_area_m2").unwrap(),
            root_chord_m: g.value("root_chord_m").unwrap(),
            tip_chord_m: g.value("tip_chord_m").unwrap(),
        };
        let shift = neutral_point_shift(
            &analysis,
            configuration(0.0, 1.2),
            configuration(10.0, 1.2),
            &wing,
        )
        .unwrap();
        let printed = |id: &str, name: &str| doc.entry(id).unwrap().values[name].printed.clone();
        let x_unswept = printed("eq_4_10", "x_np_unswept_m");
        assert_eq!(as_printed(shift.x_np_unswept_m, &x_unswept), x_unswept);
        // Eq 4-11: −0.0402/0.660 = 0.06091, printed 0.0610 (rounding erratum) …
        assert_eq!(printed("eq_4_11", "x_np_swept_m"), "0.0610");
        assert_eq!(as_printed(shift.x_np_swept_m, "0.0610"), "0.0609");
        // … so Δx_np is 0.0144 m, printed 0.0145 m.
        assert_eq!(as_printed(shift.delta_x_np_m, "0.0145"), "0.0144");
        let x_mac = printed("eq_4_14", "x_mac_m");
        assert_eq!(as_printed(shift.x_mac_shift_m, &x_mac), x_mac);
        assert_eq!(as_printed(shift.x_mac_shift_tangent_m, &x_mac), "0.0329");
        // Sec 4.1.1 prints aspect ratio 0.8 (the span); b²/S = 3.2.
        assert_eq!(printed("prose_4_geometry", "aspect_ratio"), "0.8");
        assert!((shift.aspect_ratio - 3.2).abs() < 1e-12);
    }

    #[test]
    fn prose_percentages_of_sec_4_1_3() {
        let (doc, runs) = published_runs();
        let analysis = analyse_static(&runs).unwrap();
        let prose = doc.entry("prose_4_percentages").unwrap();
        let (smooth, rough) = (1.2, 7.4);
        let mut checked = 0;
        for (name, value) in &prose.values {
            let derivative = [
                ("lift_alpha_", StaticDerivative::LiftAlpha),
                ("my_alpha_", StaticDerivative::PitchMomentAlpha),
                ("y_beta_", StaticDerivative::SideforceBeta),
                ("mx_beta_", StaticDerivative::RollMomentBeta),
                ("mz_beta_", StaticDerivative::YawMomentBeta),
            ]
            .into_iter()
            .find_map(|(prefix, d)| name.starts_with(prefix).then_some(d))
            .unwrap();
            let (from, to) = [
                ("_sweep_smooth_pct", (0.0, smooth), (10.0, smooth)),
                ("_sweep_turbulent_pct", (0.0, rough), (10.0, rough)),
                ("_turbulence_unswept_pct", (0.0, smooth), (0.0, rough)),
                ("_turbulence_swept_pct", (10.0, smooth), (10.0, rough)),
            ]
            .into_iter()
            .find_map(|(suffix, a, b)| {
                name.ends_with(suffix)
                    .then_some((configuration(a.0, a.1), configuration(b.0, b.1)))
            })
            .unwrap();
            let computed = analysis.percent_change(derivative, from, to).unwrap().abs();
            let shown = as_printed(computed, &value.printed);
            // Two rounding errata (computed from the data means): 2.88 % printed 2.8 %,
            // 32.5 % printed 32 %.
            let expected = match name.as_str() {
                "lift_alpha_turbulence_swept_pct" => "2.9",
                "mx_beta_turbulence_unswept_pct" => "33",
                _ => value.printed.as_str(),
            };
            assert_eq!(shown, expected, "{name}");
            checked += 1;
        }
        assert_eq!(checked, 16);
    }

    #[test]
    fn raw_readings_round_trip_through_the_drift_correction() {
        let doc = published_chapter_4();
        let targets = StaticTargets::from_published(&doc).unwrap();
        let clean = generate_static(&targets, &StaticGeneratorOptions::default()).unwrap();
        let drift = SyntheticDrift {
            offset: BalanceLoads {
                lift_N: 0.02,
                mz_Nm: -0.003,
                ..Default::default()
            },
            rate_per_s: BalanceLoads {
                drag_N: 1e-4,
                sideforce_N: -2e-4,
                lift_N: 5e-4,
                mx_Nm: 1e-5,
                my_Nm: -3e-5,
                mz_Nm: 2e-5,
            },
            timeline: RunTimeline::default(),
        };
        let options = StaticGeneratorOptions {
            raw_readings: Some(drift),
            ..Default::default()
        };
        let with_raw = generate_static(&targets, &options).unwrap();
        let csv = static_runs_to_csv_string(&with_raw, &provenance());
        let header = csv.lines().find(|l| !l.starts_with('#')).unwrap();
        assert_eq!(header.split(',').count(), 11 + 28);
        // Uncorrected main readings differ from the loads; correction restores them.
        let uncorrected = with_raw[0].raw.unwrap().main.loads;
        assert!((uncorrected.lift_N - clean[0].loads.lift_N).abs() > 0.01);
        let corrected = drift_correct_runs(&with_raw).unwrap();
        for (c, r) in corrected.iter().zip(&clean) {
            for channel in LoadChannel::ALL {
                assert!((c.loads.get(channel) - r.loads.get(channel)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn residual_patterns_are_the_orthogonal_polynomials() {
        let same_direction = |v: &[f64], reference: &[f64]| {
            let (v, r) = (unit(v), unit(reference));
            v.iter().zip(&r).all(|(a, b)| (a - b).abs() < 1e-12)
        };
        assert!(same_direction(
            &index_polynomial(5, 2).unwrap(),
            &[2.0, -1.0, -2.0, -1.0, 2.0]
        ));
        assert!(same_direction(
            &index_polynomial(5, 3).unwrap(),
            &[-1.0, 2.0, 0.0, -2.0, 1.0]
        ));
        assert!(same_direction(
            &index_polynomial(4, 2).unwrap(),
            &[1.0, -1.0, -1.0, 1.0]
        ));
        assert!(same_direction(
            &index_polynomial(4, 3).unwrap(),
            &[-1.0, 3.0, -3.0, 1.0]
        ));
        let alpha = [-5.0, 0.0, 5.0, 10.0, 15.0];
        let beta = [0.0, -3.0, -6.0, -9.0];
        let shapes = ResidualShapes::new(&alpha, &beta).unwrap();
        assert!(same_direction(&shapes.lift, &[-2.0, 1.0, 2.0, 1.0, -2.0]));
        for (i, u) in shapes.beta.iter().enumerate() {
            // Unit length and orthogonal to [1, β]: the subset's slope is untouched.
            let dot = |w: &[f64]| u.iter().zip(w).map(|(a, b)| a * b).sum::<f64>();
            assert!(
                (dot(u) - 1.0).abs() < 1e-12
                    && dot(&[1.0; 4]).abs() < 1e-12
                    && dot(&beta).abs() < 1e-12,
                "{i}"
            );
        }
        assert!(!same_direction(&shapes.beta[0], &shapes.beta[1]));
    }

    #[test]
    fn generation_is_deterministic() {
        let (_, a) = published_runs();
        let (_, b) = published_runs();
        assert_eq!(
            static_runs_to_csv_string(&a, &provenance()),
            static_runs_to_csv_string(&b, &provenance())
        );
    }

    #[test]
    fn a_different_target_set_is_recovered() {
        let doc = published_chapter_4();
        let mut targets = StaticTargets::from_published(&doc).unwrap();
        for config in &mut targets.configurations {
            for d in &mut config.derivatives {
                d.mean_slope *= 1.3;
                d.sample_sd_slope *= 0.5;
                d.slopes = None;
                d.nrmsd_pct.iter_mut().for_each(|v| *v *= 0.8);
            }
        }
        // Steeper slopes no longer fit the published figure axes: reported, not clipped.
        assert!(matches!(
            generate_static(&targets, &StaticGeneratorOptions::default()),
            Err(ReconstructError::AxisTooNarrow { .. })
        ));
        targets
            .configurations
            .iter_mut()
            .for_each(|c| c.axis_limits.clear());
        let runs = generate_static(&targets, &StaticGeneratorOptions::default()).unwrap();
        let analysis = analysis_after_csv_round_trip(&runs);
        for config in &targets.configurations {
            for d in &config.derivatives {
                let s = analysis
                    .summary(config.configuration, d.derivative)
                    .unwrap();
                assert!((s.mean_slope / d.mean_slope - 1.0).abs() < 1e-8);
                assert!((s.sample_sd_slope / d.sample_sd_slope - 1.0).abs() < 1e-7);
                for (line, target) in s.subsets.iter().zip(&d.nrmsd_pct) {
                    assert!((line.nrmsd_pct / target - 1.0).abs() < 1e-7);
                }
            }
        }
        // An NRMSD beyond what the residual shape can give is reported, not faked.
        targets.configurations[0].derivatives[0].nrmsd_pct[0] = 60.0;
        assert!(matches!(
            generate_static(&targets, &StaticGeneratorOptions::default()),
            Err(ReconstructError::UnattainableNrmsd { .. })
        ));
    }
}
