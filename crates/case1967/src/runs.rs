//! The program of runs with replicates: many independent seeded gust
//! samples per case, in parallel across (aircraft and scale, replicate).
//!
//! Each task simulates one gust sample (one ChaCha8 stream, fixed by the
//! aircraft, the scale and the replicate index) for all the cases of its
//! aircraft and scale, so results do not depend on the number of threads or
//! on scheduling, and all cases of one aircraft and scale share their samples
//! (common random numbers across ν, ρ, C_lφ, β0 and variant sets).

use super::data::{CaseData, VariantSet};
use super::gusts::SampleKind;
use super::model::LANES;
use super::program::RunCase;
use super::response::ResponseSet;
use super::simulate::{PairOutcome, Simulation, SimulationConfig};
use super::statistics::CaseSummary;
use super::Case1967Error;
use mavpc_numerics::statistics::MeanInterval;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProgramConfig {
    pub replicates: u32,
    pub base_seed: u64,
    pub variants: VariantSet,
    pub simulation: SimulationConfig,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    pub case: RunCase,
    pub summary: CaseSummary,
    /// One per replicate, in replicate order.
    pub pairs: Vec<PairOutcome>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProgramResult {
    pub variants: VariantSet,
    pub variants_label: String,
    pub base_seed: u64,
    pub replicates: u32,
    pub run_length_s: f64,
    pub cases: Vec<CaseResult>,
}

impl ProgramResult {
    pub fn case(&self, id: &str) -> Option<&CaseResult> {
        self.cases.iter().find(|c| c.case.id == id)
    }
}

/// Runs every case `config.replicates` times for Case's run length.
pub fn run_program(
    data: &CaseData,
    cases: &[RunCase],
    config: &ProgramConfig,
) -> Result<ProgramResult, Case1967Error> {
    run_program_with_progress(data, cases, config, &|| {})
}

/// The number of gust samples [`run_program`] simulates (one per aircraft
/// and scale of `cases` and replicate): the units of its progress report.
pub fn program_samples(cases: &[RunCase], replicates: u32) -> u64 {
    sample_groups(cases).len() as u64 * u64::from(replicates)
}

/// Cases grouped by aircraft and scale: the cases one gust sample serves.
fn sample_groups(cases: &[RunCase]) -> Vec<Vec<&RunCase>> {
    let mut groups: Vec<Vec<&RunCase>> = Vec::new();
    for case in cases {
        match groups
            .iter_mut()
            .find(|g| g[0].aircraft == case.aircraft && g[0].scale_ft == case.scale_ft)
        {
            Some(g) => g.push(case),
            None => groups.push(vec![case]),
        }
    }
    groups
}

/// [`run_program`], calling `sample_done` (from any thread) after each of
/// the [`program_samples`] gust samples.
pub fn run_program_with_progress(
    data: &CaseData,
    cases: &[RunCase],
    config: &ProgramConfig,
    sample_done: &(dyn Fn() + Sync),
) -> Result<ProgramResult, Case1967Error> {
    let groups = sample_groups(cases);
    let simulation = Simulation {
        data,
        variants: config.variants,
        config: config.simulation,
        base_seed: config.base_seed,
    };
    let duration_s = data.program.run_length_s.value;
    // One task per aircraft and scale and block of LANES replicates, which
    // are advanced together.
    let replicates: Vec<u32> = (0..config.replicates).collect();
    let tasks: Vec<(usize, &[u32])> = (0..groups.len())
        .flat_map(|g| replicates.chunks(LANES).map(move |block| (g, block)))
        .collect();
    let outcomes = tasks
        .par_iter()
        .map(|&(g, block)| {
            let outcomes =
                simulation.run_samples(&groups[g], SampleKind::Replicate, block, duration_s, None);
            block.iter().for_each(|_| sample_done());
            outcomes
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut by_case: Vec<Vec<PairOutcome>> = vec![Vec::new(); cases.len()];
    for outcome in outcomes.into_iter().flatten() {
        for pair in outcome.pairs {
            if let Some(i) = cases.iter().position(|c| c.id == pair.case_id) {
                by_case[i].push(pair);
            }
        }
    }
    Ok(ProgramResult {
        variants: config.variants,
        variants_label: config.variants.label(),
        base_seed: config.base_seed,
        replicates: config.replicates,
        run_length_s: duration_s,
        cases: cases
            .iter()
            .zip(by_case)
            .map(|(case, pairs)| CaseResult {
                case: case.clone(),
                summary: CaseSummary::of(&pairs),
                pairs,
            })
            .collect(),
    })
}

/// The extra-length run: one pair over `program.extra_length_run_s`, with
/// batch means.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExtraLengthResult {
    pub case: RunCase,
    pub pair: PairOutcome,
    pub batch_length_s: f64,
    /// η over non-overlapping batches (after the burn-in): mean of the
    /// per-batch σ_c/σ_u with its t-interval.
    pub batch_eta: ResponseSet<MeanInterval>,
}

/// Runs `case` once for the extra length, with batches of `batch_length_s`
/// (≥ 10× the longest correlation time of the variables compared).
pub fn run_extra_length(
    data: &CaseData,
    case: &RunCase,
    config: &ProgramConfig,
    batch_length_s: f64,
) -> Result<ExtraLengthResult, Case1967Error> {
    let simulation = Simulation {
        data,
        variants: config.variants,
        config: SimulationConfig {
            batch_length_s,
            ..config.simulation
        },
        base_seed: config.base_seed,
    };
    let outcome = simulation.run_sample(
        &[case],
        SampleKind::ExtraLength,
        0,
        data.program.extra_length_run_s.value,
        None,
    )?;
    let pair = outcome
        .pairs
        .into_iter()
        .next()
        .ok_or_else(|| Case1967Error::Numerical("no pair simulated".into()))?;
    let batch_eta = ResponseSet::from_fn(|v| {
        let ratios: Vec<f64> = pair
            .coupled
            .batch_rms
            .iter()
            .zip(&pair.uncoupled.batch_rms)
            .map(|(c, u)| c.get(v) / u.get(v))
            .collect();
        MeanInterval::of(&ratios)
    });
    Ok(ExtraLengthResult {
        case: case.clone(),
        pair,
        batch_length_s,
        batch_eta,
    })
}
