//! Static (RMIT) tests, Sec 4.1: per-subset least-squares lines, mean and sample standard
//! deviation of the slopes (Tables 4-6…4-11) and the NRMSD of each subset (Eq 4-1,
//! Tables 4-1…4-5).

use super::static_runs::{FlightAngle, LoadChannel, StaticConfiguration, StaticRun};
use super::TunnelError;
use serde::{Deserialize, Serialize};
use statrs::statistics::Statistics;

/// The five static derivatives of Tables 4-6…4-11 (Eq 4-2…4-6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum StaticDerivative {
    /// Lα = ∂L/∂α (Eq 4-2), N/deg.
    LiftAlpha,
    /// MYα = ∂MY/∂α (Eq 4-3), N·m/deg.
    PitchMomentAlpha,
    /// Yβ = ∂Y/∂β (Eq 4-4), N/deg.
    SideforceBeta,
    /// MXβ = ∂MX/∂β (Eq 4-5), N·m/deg.
    RollMomentBeta,
    /// MZβ = ∂MZ/∂β (Eq 4-6), N·m/deg.
    YawMomentBeta,
}

impl StaticDerivative {
    /// All five, in table order.
    pub const ALL: [StaticDerivative; 5] = [
        StaticDerivative::LiftAlpha,
        StaticDerivative::PitchMomentAlpha,
        StaticDerivative::SideforceBeta,
        StaticDerivative::RollMomentBeta,
        StaticDerivative::YawMomentBeta,
    ];

    /// The dissertation's symbol (Lα, MYα, Yβ, MXβ, MZβ).
    pub fn symbol(self) -> &'static str {
        match self {
            StaticDerivative::LiftAlpha => "Lα",
            StaticDerivative::PitchMomentAlpha => "MYα",
            StaticDerivative::SideforceBeta => "Yβ",
            StaticDerivative::RollMomentBeta => "MXβ",
            StaticDerivative::YawMomentBeta => "MZβ",
        }
    }

    /// The balance channel differentiated.
    pub fn channel(self) -> LoadChannel {
        match self {
            StaticDerivative::LiftAlpha => LoadChannel::Lift,
            StaticDerivative::PitchMomentAlpha => LoadChannel::PitchMoment,
            StaticDerivative::SideforceBeta => LoadChannel::Sideforce,
            StaticDerivative::RollMomentBeta => LoadChannel::RollMoment,
            StaticDerivative::YawMomentBeta => LoadChannel::YawMoment,
        }
    }

    /// The angle the derivative is taken with respect to (the regressor of each line).
    pub fn with_respect_to(self) -> FlightAngle {
        match self {
            StaticDerivative::LiftAlpha | StaticDerivative::PitchMomentAlpha => FlightAngle::Alpha,
            _ => FlightAngle::Beta,
        }
    }

    /// The angle held fixed within one subset (one line per level of it).
    pub fn held_angle(self) -> FlightAngle {
        match self.with_respect_to() {
            FlightAngle::Alpha => FlightAngle::Beta,
            FlightAngle::Beta => FlightAngle::Alpha,
        }
    }
}

/// NRMSD of measured values against model predictions, Eq 4-1:
/// sqrt(Σ (y_i − ŷ_i)²/n) / (max y − min y), as a fraction (Tables 4-1…4-5 print percent).
pub fn nrmsd(measured: &[f64], predicted: &[f64]) -> Result<f64, TunnelError> {
    if measured.len() != predicted.len() || measured.is_empty() {
        return Err(TunnelError::LengthMismatch {
            what: "predictions (one per measured value)",
            expected: measured.len(),
            got: predicted.len(),
        });
    }
    let max = measured.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = measured.iter().copied().fold(f64::INFINITY, f64::min);
    if max.partial_cmp(&min) != Some(std::cmp::Ordering::Greater) {
        return Err(TunnelError::FlatMeasurements {
            count: measured.len(),
            value: min,
        });
    }
    let sum_of_squares: f64 = measured
        .iter()
        .zip(predicted)
        .map(|(y, p)| (y - p).powi(2))
        .sum();
    Ok((sum_of_squares / measured.len() as f64).sqrt() / (max - min))
}

/// The least-squares line of one subset (one held angle).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SubsetLine {
    /// Value of the held angle (β for α-derivatives, α for β-derivatives), deg.
    pub held_angle_deg: f64,
    /// Slope: the derivative estimate of this subset (per degree).
    pub slope: f64,
    pub intercept: f64,
    /// NRMSD of the subset about its line, Eq 4-1, in percent (Tables 4-1…4-5).
    pub nrmsd_pct: f64,
    pub points: usize,
}

/// One derivative in one configuration: its per-subset lines and their summary (one cell
/// of Tables 4-7…4-11, one row of Tables 4-1…4-5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DerivativeSummary {
    pub configuration: StaticConfiguration,
    pub derivative: StaticDerivative,
    /// One line per held-angle level: α ascending, β descending (0, −3, −6, −9: the
    /// column order of Tables 4-1…4-6).
    pub subsets: Vec<SubsetLine>,
    /// Mean of the subset slopes.
    pub mean_slope: f64,
    /// Sample (n − 1) standard deviation of the subset slopes: Table 4-6 prints σ = 0.0183
    /// for slopes whose sample sd is 0.01833 (population sd 0.01587).
    pub sample_sd_slope: f64,
}

/// All derivative summaries of a static data set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticAnalysis {
    /// Configurations ordered by turbulence intensity, then sweep (the row order of
    /// Tables 4-1…4-5); within a configuration, derivatives in table order.
    pub summaries: Vec<DerivativeSummary>,
}

impl StaticAnalysis {
    /// The summary of `derivative` in `configuration`.
    pub fn summary(
        &self,
        configuration: StaticConfiguration,
        derivative: StaticDerivative,
    ) -> Result<&DerivativeSummary, TunnelError> {
        self.summaries
            .iter()
            .find(|s| s.configuration == configuration && s.derivative == derivative)
            .ok_or(TunnelError::MissingSummary {
                derivative,
                sweep_le_deg: configuration.sweep_le_deg,
                turbulence_intensity_pct: configuration.turbulence_intensity_pct,
            })
    }

    /// Percent change of the magnitude of the mean derivative from `reference` to
    /// `changed`, 100·(|m₁| − |m₀|)/|m₀|: the "x % increase" statements of Sec 4.1.3.
    pub fn percent_change(
        &self,
        derivative: StaticDerivative,
        reference: StaticConfiguration,
        changed: StaticConfiguration,
    ) -> Result<f64, TunnelError> {
        let m0 = self.summary(reference, derivative)?.mean_slope.abs();
        let m1 = self.summary(changed, derivative)?.mean_slope.abs();
        Ok(100.0 * (m1 - m0) / m0)
    }
}

/// Distinct values, sorted ascending (exact comparison: levels come from a test matrix).
fn distinct_sorted(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// Per-subset slopes, their mean and sample sd, and the NRMSD of each subset (Sec 4.1.3):
/// Lα and MYα from one line per β over α; Yβ, MXβ and MZβ from one line per α over β.
pub fn analyse_static(runs: &[StaticRun]) -> Result<StaticAnalysis, TunnelError> {
    if runs.is_empty() {
        return Err(TunnelError::NoRuns {
            what: "the static analysis".into(),
        });
    }
    let turbulence_levels = distinct_sorted(runs.iter().map(|r| r.turbulence_intensity_pct));
    let sweep_levels = distinct_sorted(runs.iter().map(|r| r.sweep_le_deg));
    let mut summaries = Vec::new();
    for &turbulence_intensity_pct in &turbulence_levels {
        for &sweep_le_deg in &sweep_levels {
            let configuration = StaticConfiguration {
                sweep_le_deg,
                turbulence_intensity_pct,
            };
            let in_configuration: Vec<&StaticRun> = runs
                .iter()
                .filter(|r| r.configuration() == configuration)
                .collect();
            if in_configuration.is_empty() {
                continue;
            }
            for derivative in StaticDerivative::ALL {
                summaries.push(summarise(configuration, derivative, &in_configuration)?);
            }
        }
    }
    Ok(StaticAnalysis { summaries })
}

fn summarise(
    configuration: StaticConfiguration,
    derivative: StaticDerivative,
    runs: &[&StaticRun],
) -> Result<DerivativeSummary, TunnelError> {
    let held = derivative.held_angle();
    let mut levels = distinct_sorted(runs.iter().map(|r| r.angle_deg(held)));
    if held == FlightAngle::Beta {
        levels.reverse();
    }
    let subsets = levels
        .iter()
        .map(|&level| {
            let mut subset: Vec<&&StaticRun> =
                runs.iter().filter(|r| r.angle_deg(held) == level).collect();
            subset.sort_by(|a, b| {
                a.angle_deg(derivative.with_respect_to())
                    .total_cmp(&b.angle_deg(derivative.with_respect_to()))
            });
            subset_line(derivative, level, &subset)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let slopes: Vec<f64> = subsets.iter().map(|s| s.slope).collect();
    Ok(DerivativeSummary {
        configuration,
        derivative,
        mean_slope: slopes.iter().mean(),
        sample_sd_slope: slopes.iter().std_dev(),
        subsets,
    })
}

fn subset_line(
    derivative: StaticDerivative,
    held_angle_deg: f64,
    subset: &[&&StaticRun],
) -> Result<SubsetLine, TunnelError> {
    if subset.len() < 3 {
        return Err(TunnelError::SubsetTooSmall {
            derivative,
            held_angle_deg,
            points: subset.len(),
        });
    }
    let x: Vec<f64> = subset
        .iter()
        .map(|r| r.angle_deg(derivative.with_respect_to()))
        .collect();
    let y: Vec<f64> = subset
        .iter()
        .map(|r| r.loads.get(derivative.channel()))
        .collect();
    let (slope, intercept, predicted) = least_squares_line(&x, &y)?;
    Ok(SubsetLine {
        held_angle_deg,
        slope,
        intercept,
        nrmsd_pct: 100.0 * nrmsd(&y, &predicted)?,
        points: subset.len(),
    })
}

/// The least-squares line y ≈ intercept + slope·x and its predictions, by
/// linfa-linear (these lines need only the estimates; the dynamic models, which
/// need standard errors and p-values, use [`mavpc_numerics::regression::fit_ols`]).
fn least_squares_line(x: &[f64], y: &[f64]) -> Result<(f64, f64, Vec<f64>), TunnelError> {
    use linfa::prelude::{Fit, Predict};
    let records = ndarray::Array2::from_shape_fn((x.len(), 1), |(i, _)| x[i]);
    let dataset = linfa::Dataset::new(records.clone(), ndarray::Array1::from(y.to_vec()));
    let line = linfa_linear::LinearRegression::new()
        .fit(&dataset)
        .map_err(|e| TunnelError::LineFit(e.to_string()))?;
    let predicted: ndarray::Array1<f64> = line.predict(&records);
    Ok((line.params()[0], line.intercept(), predicted.to_vec()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tunnel::BalanceLoads;

    #[test]
    fn nrmsd_follows_eq_4_1() {
        // Residuals (0.1, −0.2, 0.1): rms = sqrt(0.06/3); range of measured = 2.1 − 0.1.
        let measured = [0.1, 1.0, 2.1];
        let predicted = [0.0, 1.2, 2.0];
        let expected = (0.06f64 / 3.0).sqrt() / 2.0;
        assert!((nrmsd(&measured, &predicted).unwrap() - expected).abs() < 1e-15);
        assert!(matches!(
            nrmsd(&[1.0, 1.0], &[1.0, 0.0]),
            Err(TunnelError::FlatMeasurements { .. })
        ));
    }

    #[test]
    fn table_4_6_style_summary_uses_sample_sd() {
        // Exact lines L = s·(α + 2) per β: slopes recovered exactly, NRMSD 0, σ with n − 1.
        let slopes = [0.5210, 0.5439, 0.5111, 0.5496];
        let betas = [0.0, -3.0, -6.0, -9.0];
        let mut runs = Vec::new();
        for (s, b) in slopes.iter().zip(betas) {
            for a in [-5.0, 0.0, 5.0, 10.0, 15.0] {
                let wiggle = 1e-3 * (a * a - 10.0 * a - 25.0) * (b - 1.0);
                runs.push(StaticRun {
                    sweep_le_deg: 0.0,
                    turbulence_intensity_pct: 1.2,
                    alpha_deg: a,
                    beta_deg: b,
                    airspeed_m_s: 8.3,
                    loads: BalanceLoads {
                        lift_N: s * (a + 2.0),
                        my_Nm: -0.025 * a + wiggle,
                        sideforce_N: -0.15 * b + wiggle,
                        mx_Nm: -0.03 * b + wiggle,
                        mz_Nm: 0.027 * b + wiggle,
                        ..Default::default()
                    },
                    raw: None,
                });
            }
        }
        let analysis = analyse_static(&runs).unwrap();
        let config = runs[0].configuration();
        let lift = analysis
            .summary(config, StaticDerivative::LiftAlpha)
            .unwrap();
        let held: Vec<f64> = lift.subsets.iter().map(|s| s.held_angle_deg).collect();
        assert_eq!(held, betas);
        for (line, s) in lift.subsets.iter().zip(slopes) {
            assert!((line.slope - s).abs() < 1e-12 && line.nrmsd_pct < 1e-9);
        }
        let mean = slopes.iter().sum::<f64>() / 4.0;
        let var = slopes.iter().map(|s| (s - mean).powi(2)).sum::<f64>() / 3.0;
        assert!((lift.mean_slope - mean).abs() < 1e-15);
        assert!((lift.sample_sd_slope - var.sqrt()).abs() < 1e-15);
        let side = analysis
            .summary(config, StaticDerivative::SideforceBeta)
            .unwrap();
        assert_eq!(side.subsets.len(), 5);
        assert!(side
            .subsets
            .iter()
            .all(|s| s.nrmsd_pct > 0.0 && s.points == 4));
        // Drag is not analysed in Ch 4 (all zero here), so it raises no error.
        assert_eq!(analysis.summaries.len(), 5);
    }
}
