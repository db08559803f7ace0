//! Data for the digital counterparts of Case's figures: plain series, which
//! the pipeline turns into plots.
//! - Figs 1 and 2: exact spectra against the shaping filters;
//! - Figs 4–6: time histories (`mavpc_case1967::simulate::time_history`);
//! - Figs 7–12: η against ν per aircraft and scale;
//! - Fig 13: σ_α against ν, Monte Carlo and exact;
//! - Fig 14: η(ρ)/η(0).

use mavpc_case1967::data::CaseData;
use mavpc_case1967::gusts::GustFilterBank;
use mavpc_case1967::reference::{uncoupled_rms, ReferenceCase};
use mavpc_case1967::response::Variable;
use mavpc_case1967::runs::{CaseResult, ProgramResult};
use mavpc_case1967::statistics::{paired_eta, Measure};
use mavpc_case1967::Case1967Error;
use mavpc_numerics::statistics::MeanInterval;
use mavpc_numerics::turbulence::{IsotropicSpectrum, WavenumberCutoff};
use serde::{Deserialize, Serialize};

/// One frequency of Figs 1 and 2, normalised by k0 (independent of k0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpectrumPoint {
    pub k1_over_k0: f64,
    /// Fig 1: Φ̂(k1)·k0/σ̂², Eq 3.19 with k2′ = 50k0.
    pub velocity_exact_cutoff: f64,
    /// Fig 1: the same with k2′ = ∞ (Dryden).
    pub velocity_exact_infinite: f64,
    /// Fig 1: the α_g filter's |H|²/(2π)·k0/σ̂².
    pub velocity_filter: f64,
    /// Fig 2: Φ̂_y(k1)/(k0σ̂²), Eq 3.21 with k2′ = 50k0.
    pub spanwise_gradient_exact: f64,
    /// Fig 2: the p̂_g filter (with its high-pass).
    pub spanwise_gradient_filter: f64,
}

/// Figs 1–2 on a logarithmic grid of `points` values of k1/k0 from
/// `from_k0` to `to_k0` (Case plots k0/10 to 100k0 and 300k0).
pub fn spectrum_curves(
    from_k0: f64,
    to_k0: f64,
    points: usize,
) -> Result<Vec<SpectrumPoint>, Case1967Error> {
    // Normalised spectra do not depend on k0: compute at k0 = 1, σ̂ = 1.
    let spectrum = IsotropicSpectrum::new(1.0, 1.0)?;
    let bank = GustFilterBank::new(1.0, 1e-3)?;
    let cutoff = WavenumberCutoff::Finite(50.0);
    let step = (to_k0 / from_k0).ln() / (points.max(2) - 1) as f64;
    (0..points)
        .map(|i| {
            let k = from_k0 * (step * i as f64).exp();
            Ok(SpectrumPoint {
                k1_over_k0: k,
                velocity_exact_cutoff: spectrum.velocity_spectrum_1d(k, cutoff)?,
                velocity_exact_infinite: spectrum
                    .velocity_spectrum_1d(k, WavenumberCutoff::Infinite)?,
                velocity_filter: bank.angle.output_spectrum(0, k)?,
                spanwise_gradient_exact: spectrum.spanwise_gradient_spectrum_1d(k, cutoff)?,
                spanwise_gradient_filter: bank.roll.output_spectrum(0, k)?,
            })
        })
        .collect()
}

/// One ν of an η curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EtaPoint {
    pub case_id: String,
    pub nu: f64,
    pub eta: MeanInterval,
    pub pooled: f64,
}

/// Figs 7–12: η of one variable against ν for one aircraft and scale, with
/// the separate C_lφ and β0 points at that scale and the uncoupled RMS
/// printed on Case's figures (deg or deg/s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EtaSeries {
    pub aircraft: u8,
    pub scale_ft: f64,
    pub variable: Variable,
    pub measure: Measure,
    pub points: Vec<EtaPoint>,
    pub roll_stiffness_points: Vec<EtaPoint>,
    pub equilibrium_sideslip_points: Vec<EtaPoint>,
    pub uncoupled_rms_physical: f64,
    pub uncoupled_rms_unit: String,
}

/// Physical unit of a recorded variable and the factor from model units
/// (rad, or rate × t*) to it.
pub(crate) fn physical(v: Variable, t_star_s: f64) -> (&'static str, f64) {
    match v {
        Variable::YawRate | Variable::RollRate => ("deg/s", 1f64.to_degrees() / t_star_s),
        Variable::Alpha | Variable::Beta | Variable::Phi => ("deg", 1f64.to_degrees()),
    }
}

fn point(c: &CaseResult, v: Variable, measure: Measure) -> EtaPoint {
    let e = c.summary.eta(measure).get(v);
    EtaPoint {
        case_id: c.case.id.clone(),
        nu: c.case.condition.frequency_ratio_nu,
        eta: e.per_pair,
        pooled: e.pooled,
    }
}

/// All η-against-ν series of a program result.
pub fn eta_versus_nu(
    data: &CaseData,
    result: &ProgramResult,
    measure: Measure,
) -> Result<Vec<EtaSeries>, Case1967Error> {
    let mut keys: Vec<(u8, f64)> = Vec::new();
    for c in &result.cases {
        if !keys.contains(&(c.case.aircraft, c.case.scale_ft)) {
            keys.push((c.case.aircraft, c.case.scale_ft));
        }
    }
    let mut series = Vec::new();
    for (aircraft, scale_ft) in keys {
        let t_star = result.variants.time_unit_s(data.aircraft(aircraft)?);
        let at_scale = |c: &&CaseResult| {
            c.case.aircraft == aircraft
                && c.case.scale_ft == scale_ft
                && c.case.correlation_rho == 0.0
        };
        let mut base: Vec<&CaseResult> = result
            .cases
            .iter()
            .filter(at_scale)
            .filter(|c| c.case.is_unstabilised())
            .collect();
        base.sort_by(|a, b| {
            a.case
                .condition
                .frequency_ratio_nu
                .total_cmp(&b.case.condition.frequency_ratio_nu)
        });
        for v in Variable::LATERAL_ETA {
            let (unit, scale) = physical(v, t_star);
            let uncoupled = base.first().map_or(f64::NAN, |c| match measure {
                Measure::Circuit => c.summary.uncoupled_circuit_rms.get(v).mean,
                Measure::Stationary => c.summary.uncoupled_stationary_rms.get(v).mean,
            });
            series.push(EtaSeries {
                aircraft,
                scale_ft,
                variable: v,
                measure,
                points: base.iter().map(|c| point(c, v, measure)).collect(),
                roll_stiffness_points: result
                    .cases
                    .iter()
                    .filter(at_scale)
                    .filter(|c| c.case.condition.roll_stiffness_clphi != 0.0)
                    .map(|c| point(c, v, measure))
                    .collect(),
                equilibrium_sideslip_points: result
                    .cases
                    .iter()
                    .filter(at_scale)
                    .filter(|c| c.case.condition.equilibrium_sideslip_rad != 0.0)
                    .map(|c| point(c, v, measure))
                    .collect(),
                uncoupled_rms_physical: uncoupled * scale,
                uncoupled_rms_unit: unit.into(),
            });
        }
    }
    Ok(series)
}

/// One ν of Fig 13.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SigmaAlphaPoint {
    pub nu: f64,
    /// Stationary σ_α (rad) over the replicates.
    pub monte_carlo: MeanInterval,
    /// Exact stationary σ_α (Lyapunov).
    pub exact: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SigmaAlphaSeries {
    pub aircraft: u8,
    pub scale_ft: f64,
    pub points: Vec<SigmaAlphaPoint>,
}

/// Fig 13: σ_α against ν with L as parameter, both aircraft.
pub fn sigma_alpha_versus_nu(
    data: &CaseData,
    result: &ProgramResult,
) -> Result<Vec<SigmaAlphaSeries>, Case1967Error> {
    let mut out: Vec<SigmaAlphaSeries> = Vec::new();
    for c in result
        .cases
        .iter()
        .filter(|c| c.case.is_unstabilised() && c.case.correlation_rho == 0.0)
    {
        let exact = uncoupled_rms(
            data.aircraft(c.case.aircraft)?,
            &data.program,
            &ReferenceCase {
                scale_ft: c.case.scale_ft,
                condition: c.case.condition,
                correlation_rho: 0.0,
            },
            &result.variants,
        )?
        .stationary
        .alpha;
        let p = SigmaAlphaPoint {
            nu: c.case.condition.frequency_ratio_nu,
            monte_carlo: c.summary.coupled_stationary_rms.alpha,
            exact,
        };
        match out
            .iter_mut()
            .find(|s| s.aircraft == c.case.aircraft && s.scale_ft == c.case.scale_ft)
        {
            Some(s) => s.points.push(p),
            None => out.push(SigmaAlphaSeries {
                aircraft: c.case.aircraft,
                scale_ft: c.case.scale_ft,
                points: vec![p],
            }),
        }
    }
    for s in &mut out {
        s.points.sort_by(|a, b| a.nu.total_cmp(&b.nu));
    }
    Ok(out)
}

/// One ρ of Fig 14.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RatioPoint {
    pub rho: f64,
    /// Mean over pairs of η_i(ρ)/η_i(0) (same gust noise: paired).
    pub ratio: MeanInterval,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RatioSeries {
    pub variable: Variable,
    pub measure: Measure,
    pub points: Vec<RatioPoint>,
}

/// Fig 14: η(ρ)/η(0) for the correlated-gust cases (A2, L = 500 ft, ν = 2).
pub fn eta_ratio_versus_correlation(result: &ProgramResult, measure: Measure) -> Vec<RatioSeries> {
    let series: Vec<&CaseResult> = result
        .cases
        .iter()
        .filter(|c| {
            c.case.aircraft == 2
                && c.case.scale_ft == 500.0
                && c.case.condition.frequency_ratio_nu == 2.0
                && c.case.is_unstabilised()
        })
        .collect();
    let Some(base) = series.iter().find(|c| c.case.correlation_rho == 0.0) else {
        return Vec::new();
    };
    Variable::LATERAL_ETA
        .iter()
        .map(|&v| {
            let mut points: Vec<RatioPoint> = series
                .iter()
                .map(|c| {
                    let (x, y) = paired_eta(&c.pairs, &base.pairs, v, measure);
                    RatioPoint {
                        rho: c.case.correlation_rho,
                        ratio: MeanInterval::of(
                            &x.iter().zip(&y).map(|(a, b)| a / b).collect::<Vec<_>>(),
                        ),
                    }
                })
                .collect();
            points.sort_by(|a, b| a.rho.total_cmp(&b.rho));
            RatioSeries {
                variable: v,
                measure,
                points,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_case1967::data::{CaseData, VariantSet};
    use mavpc_case1967::program::program_of_runs;
    use mavpc_case1967::runs::{run_program, ProgramConfig};
    use mavpc_case1967::simulate::SimulationConfig;
    use std::f64::consts::PI;

    fn case_data() -> CaseData {
        CaseData::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../data/case1967/aircraft.yaml"
        )))
        .unwrap()
    }

    #[test]
    fn spectrum_curves_of_figs_1_and_2() {
        let curves = spectrum_curves(0.1, 100.0, 31).unwrap();
        assert_eq!(curves.len(), 31);
        assert!(
            (curves[0].k1_over_k0 - 0.1).abs() < 1e-12
                && (curves[30].k1_over_k0 - 100.0).abs() < 1e-9
        );
        // Dryden at k1 = k0: (1/2π)(1 + 3)/2² = 1/(2π); the k1 grid hits k0 at i = 10.
        assert!((curves[10].velocity_exact_infinite - 1.0 / (2.0 * PI)).abs() < 1e-9);
        // Low frequencies: filter, cutoff and Dryden agree; Φ_y(0⁺) ≈ 1.56.
        let low = &curves[0];
        assert!((low.velocity_filter / low.velocity_exact_cutoff - 1.0).abs() < 0.01);
        assert!(
            (low.spanwise_gradient_exact - 1.56).abs() < 0.01,
            "{}",
            low.spanwise_gradient_exact
        );
        // At 100k0 the finite cutoff removes content that Dryden keeps.
        assert!(curves[30].velocity_exact_cutoff < 0.9 * curves[30].velocity_exact_infinite);
    }

    #[test]
    fn series_of_figs_7_to_14() {
        let data = case_data();
        let cases: Vec<_> = program_of_runs(&data)
            .cases
            .into_iter()
            .filter(|c| c.aircraft == 2 && c.scale_ft == 500.0)
            .collect();
        let config = ProgramConfig {
            replicates: 3,
            base_seed: 5,
            variants: VariantSet::default(),
            simulation: SimulationConfig::default(),
        };
        let result = run_program(&data, &cases, &config).unwrap();
        let eta = eta_versus_nu(&data, &result, Measure::Circuit).unwrap();
        assert_eq!(eta.len(), 3);
        for s in &eta {
            let nus: Vec<f64> = s.points.iter().map(|p| p.nu).collect();
            assert_eq!(nus, vec![0.74, 1.0, 1.5, 2.0]);
            assert_eq!(
                (
                    s.roll_stiffness_points.len(),
                    s.equilibrium_sideslip_points.len()
                ),
                (1, 1)
            );
        }
        // The printed uncoupled RMS is the circuit RMS in degrees (β).
        let beta = eta.iter().find(|s| s.variable == Variable::Beta).unwrap();
        let first = result
            .cases
            .iter()
            .find(|c| c.case.id == beta.points[0].case_id)
            .unwrap();
        assert!(
            (beta.uncoupled_rms_physical
                - first.summary.uncoupled_circuit_rms.beta.mean.to_degrees())
            .abs()
                < 1e-12
        );
        let alpha = sigma_alpha_versus_nu(&data, &result).unwrap();
        assert_eq!(alpha.len(), 1);
        // Note §5.7: σ_α(A2, L = 500, ν = 2) = 0.04599 exactly; three 400 s runs within 10 %.
        let last = alpha[0].points.last().unwrap();
        assert!((last.exact - 0.04599).abs() < 5e-5);
        assert!((last.monte_carlo.mean / last.exact - 1.0).abs() < 0.1);
        let ratio = eta_ratio_versus_correlation(&result, Measure::Circuit);
        assert_eq!(ratio.len(), 3);
        for s in &ratio {
            assert_eq!(
                s.points.iter().map(|p| p.rho).collect::<Vec<_>>(),
                vec![0.0, 0.25, 0.5, 0.75, 1.0]
            );
            // η(0)/η(0) = 1 pair by pair.
            assert_eq!((s.points[0].ratio.mean, s.points[0].ratio.sd), (1.0, 0.0));
        }
    }
}
