//! Replicate statistics of the coupling ratio η = σ_coupled/σ_uncoupled.

use super::response::{ResponseSet, Variable};
use super::simulate::{ArmOutcome, PairOutcome};
use mavpc_numerics::statistics::MeanInterval;
use serde::{Deserialize, Serialize};

/// η over the replicate pairs of one case, for one variable and measure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EtaSummary {
    /// Mean of the per-pair η_i, its interval, the single-pair sd (the
    /// scatter one analog pair would show) and the largest single-pair η.
    pub per_pair: MeanInterval,
    /// √(Σσ_c²/Σσ_u²).
    pub pooled: f64,
}

/// Which measurement an η comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// Case's circuit: variance about the 100 s running mean, at the end of
    /// the run.
    Circuit,
    /// Plain standard deviation after the burn-in.
    Stationary,
}

impl Measure {
    pub fn rms(self, arm: &ArmOutcome) -> &ResponseSet<f64> {
        match self {
            Measure::Circuit => &arm.circuit_rms,
            Measure::Stationary => &arm.stationary_rms,
        }
    }
}

/// η_i of every non-divergent pair.
pub fn eta_per_pair(pairs: &[PairOutcome], variable: Variable, measure: Measure) -> Vec<f64> {
    valid(pairs)
        .map(|p| measure.rms(&p.coupled).get(variable) / measure.rms(&p.uncoupled).get(variable))
        .collect()
}

/// η_i of two cases on the same gust samples (matched by sample index),
/// keeping the samples where neither case diverged.
pub fn paired_eta(
    a: &[PairOutcome],
    b: &[PairOutcome],
    variable: Variable,
    measure: Measure,
) -> (Vec<f64>, Vec<f64>) {
    let eta = |p: &PairOutcome| {
        measure.rms(&p.coupled).get(variable) / measure.rms(&p.uncoupled).get(variable)
    };
    let ok = |p: &PairOutcome| p.coupled.divergence.is_none() && p.uncoupled.divergence.is_none();
    a.iter()
        .filter_map(|pa| {
            let pb = b.iter().find(|pb| pb.sample == pa.sample)?;
            (ok(pa) && ok(pb)).then(|| (eta(pa), eta(pb)))
        })
        .unzip()
}

fn valid(pairs: &[PairOutcome]) -> impl Iterator<Item = &PairOutcome> {
    pairs
        .iter()
        .filter(|p| p.coupled.divergence.is_none() && p.uncoupled.divergence.is_none())
}

/// Statistics of one case over its replicate pairs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    pub n_pairs: usize,
    pub n_diverged_coupled: usize,
    pub n_diverged_uncoupled: usize,
    pub eta_circuit: ResponseSet<EtaSummary>,
    pub eta_stationary: ResponseSet<EtaSummary>,
    pub uncoupled_circuit_rms: ResponseSet<MeanInterval>,
    pub uncoupled_stationary_rms: ResponseSet<MeanInterval>,
    pub coupled_stationary_rms: ResponseSet<MeanInterval>,
    /// Coupled over uncoupled peak |deviation| per pair (Case: "up to 50 %
    /// greater" at times).
    pub peak_ratio: ResponseSet<MeanInterval>,
}

impl CaseSummary {
    pub fn of(pairs: &[PairOutcome]) -> Self {
        let eta = |measure: Measure| {
            ResponseSet::from_fn(|v| {
                let (c2, u2) = valid(pairs).fold((0.0, 0.0), |(c, u), p| {
                    (
                        c + measure.rms(&p.coupled).get(v).powi(2),
                        u + measure.rms(&p.uncoupled).get(v).powi(2),
                    )
                });
                EtaSummary {
                    per_pair: MeanInterval::of(&eta_per_pair(pairs, v, measure)),
                    pooled: (c2 / u2).sqrt(),
                }
            })
        };
        let rms = |arm: fn(&PairOutcome) -> &ResponseSet<f64>| {
            ResponseSet::from_fn(|v| {
                MeanInterval::of(&valid(pairs).map(|p| *arm(p).get(v)).collect::<Vec<_>>())
            })
        };
        Self {
            n_pairs: pairs.len(),
            n_diverged_coupled: pairs
                .iter()
                .filter(|p| p.coupled.divergence.is_some())
                .count(),
            n_diverged_uncoupled: pairs
                .iter()
                .filter(|p| p.uncoupled.divergence.is_some())
                .count(),
            eta_circuit: eta(Measure::Circuit),
            eta_stationary: eta(Measure::Stationary),
            uncoupled_circuit_rms: rms(|p| &p.uncoupled.circuit_rms),
            uncoupled_stationary_rms: rms(|p| &p.uncoupled.stationary_rms),
            coupled_stationary_rms: rms(|p| &p.coupled.stationary_rms),
            peak_ratio: ResponseSet::from_fn(|v| {
                MeanInterval::of(
                    &valid(pairs)
                        .map(|p| {
                            p.coupled.peak_deviation.get(v) / p.uncoupled.peak_deviation.get(v)
                        })
                        .collect::<Vec<_>>(),
                )
            }),
        }
    }

    pub fn eta(&self, measure: Measure) -> &ResponseSet<EtaSummary> {
        match measure {
            Measure::Circuit => &self.eta_circuit,
            Measure::Stationary => &self.eta_stationary,
        }
    }
}
