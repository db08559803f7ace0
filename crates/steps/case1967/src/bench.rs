//! `mavpc bench` cases of the Case (1967) program of runs: the whole program
//! as the step runs it (wall time, core-seconds per case-equivalent, the
//! widest interval), and the simulation kernel on one thread against the
//! floating-point floor of the machine.
//!
//! CPU time comes from Linux's /proc (per thread: `schedstat`, in ns; per
//! process: `stat`, in clock ticks of 1/100 s), because wall time on a shared
//! machine says little about the cost of the computation.

use crate::case1967_runs::{program_configs, Case1967RunsParams};
use mavpc_case1967::data::CaseData;
use mavpc_case1967::gusts::SampleKind;
use mavpc_case1967::program::{program_of_runs, RunCase};
use mavpc_case1967::response::Variable;
use mavpc_case1967::runs::{run_extra_length, run_program_with_progress};
use mavpc_case1967::simulate::{Simulation, SimulationConfig};
use mavpc_case1967::statistics::Measure;
use mavpc_engine::bench::{BenchCase, Measurement};
use rayon::prelude::*;
use std::time::Instant;

/// Replicates per case-equivalent: one case at the default replicate count.
const PAIRS_PER_CASE_EQUIVALENT: f64 = 288.0;

/// Floating-point operations per arm and RK4 step, counted in the code:
/// four right-hand sides of Eq 2.7 (63 each: 3 gust sums, α̇ 3, q̂̇ 9, β̇ 10,
/// roll moment 15, yaw moment 17, the inverse inertia 6), the RK4 stages and
/// combination (72), the gust scaling of three stages (36), the deviations
/// (5), the circuits with their peak of the mean (50) and the plain sums and
/// peaks (25). The gust generation, shared by all arms of a sample, is left
/// out (its cost is mostly the normal draws).
pub const FLOPS_PER_ARM_STEP: f64 = 63.0 * 4.0 + 72.0 + 36.0 + 5.0 + 50.0 + 25.0;
/// States per arm (α, q̂, β, p̂, r̂, φ).
const STATES: f64 = 6.0;

/// CPU time of the calling thread, s.
fn thread_cpu_seconds() -> anyhow::Result<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat")?;
    let ns: f64 = text
        .split_whitespace()
        .next()
        .ok_or_else(|| anyhow::anyhow!("/proc/thread-self/schedstat: empty"))?
        .parse()?;
    Ok(ns * 1e-9)
}

/// CPU time (user + system) of this process, all threads, s.
fn process_cpu_seconds() -> anyhow::Result<f64> {
    let text = std::fs::read_to_string("/proc/self/stat")?;
    // Fields after the parenthesised command name; utime and stime are
    // fields 14 and 15 of the whole line.
    let rest = text
        .rsplit_once(')')
        .ok_or_else(|| anyhow::anyhow!("/proc/self/stat: no command name"))?
        .1;
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| -> anyhow::Result<f64> {
        Ok(fields
            .get(i)
            .ok_or_else(|| anyhow::anyhow!("/proc/self/stat: field {} missing", i + 3))?
            .parse::<f64>()?)
    };
    Ok((ticks(11)? + ticks(12)?) / 100.0)
}

/// The step's whole program of runs: every variant set at its replicate
/// count and every extra-length run, with the default parameters; wall and
/// CPU time, case-equivalents and the widest 95 % half-width of η.
pub fn program_bench_case() -> BenchCase {
    BenchCase {
        name: "case1967_runs: the whole program of the step (every variant set, extra-length runs)",
        run: |root| {
            let data = CaseData::load(&root.join("data/case1967/aircraft.yaml"))?;
            let program = program_of_runs(&data);
            let p = Case1967RunsParams::default();
            let configs = program_configs(&p, &data.variants);
            let (wall, cpu) = (Instant::now(), process_cpu_seconds()?);
            let results = configs
                .iter()
                .map(|c| run_program_with_progress(&data, &program.cases, c, &|| {}))
                .collect::<Result<Vec<_>, _>>()?;
            configs
                .par_iter()
                .map(|c| {
                    run_extra_length(&data, &program.extra_length[0], c, p.extra_length_batch_s)
                })
                .collect::<Result<Vec<_>, _>>()?;
            let (seconds, core_seconds) =
                (wall.elapsed().as_secs_f64(), process_cpu_seconds()? - cpu);
            let extra_pairs =
                data.program.extra_length_run_s.value / data.program.run_length_s.value;
            let case_equivalents = configs
                .iter()
                .map(|c| {
                    (program.cases.len() as f64 * f64::from(c.replicates) + extra_pairs)
                        / PAIRS_PER_CASE_EQUIVALENT
                })
                .sum::<f64>();
            let widest = results[0]
                .cases
                .iter()
                .flat_map(|c| {
                    Variable::LATERAL_ETA.map(|v| {
                        c.summary
                            .eta(Measure::Circuit)
                            .get(v)
                            .per_pair
                            .half_width_95
                    })
                })
                .fold(0.0, f64::max);
            Ok(vec![
                Measurement::info(
                    format!(
                        "{} cases × ({}) pairs, {} threads",
                        program.cases.len(),
                        configs
                            .iter()
                            .map(|c| c.replicates.to_string())
                            .collect::<Vec<_>>()
                            .join(" + "),
                        rayon::current_num_threads()
                    ),
                    case_equivalents,
                    "case-equivalents",
                ),
                Measurement::at_most("wall time of the whole program", seconds, "s", 12.0),
                Measurement::info("CPU time of the whole program", core_seconds, "core-s"),
                Measurement::at_most(
                    "CPU time per case-equivalent (288 pairs of one case)",
                    core_seconds / case_equivalents,
                    "core-s",
                    0.8,
                ),
                Measurement::at_most(
                    "widest 95 % half-width of η, first variant set (β, φ, r; circuit)",
                    widest,
                    "1",
                    0.01,
                ),
            ])
        },
    }
}

/// The simulation kernel on one thread: Aircraft 2 at L = 500 ft (the
/// largest group of cases) on two blocks of lanes, ns per simulated
/// state-step against the machine's floor at [`FLOPS_PER_ARM_STEP`].
pub fn kernel_bench_case() -> BenchCase {
    BenchCase {
        name: "case1967_runs: simulation kernel on one thread (A2, L = 500 ft)",
        run: |root| {
            let data = CaseData::load(&root.join("data/case1967/aircraft.yaml"))?;
            let program = program_of_runs(&data);
            let cases: Vec<&RunCase> = program
                .cases
                .iter()
                .filter(|c| c.aircraft == 2 && c.scale_ft == 500.0)
                .collect();
            let simulation = Simulation {
                data: &data,
                variants: data.variants,
                config: SimulationConfig::default(),
                base_seed: Case1967RunsParams::default().seed,
            };
            let lanes = mavpc_case1967::model::LANES as u32;
            let cpu = thread_cpu_seconds()?;
            let mut state_steps = 0u64;
            for block in 0..2 {
                let indices: Vec<u32> = (block * lanes..(block + 1) * lanes).collect();
                let duration = data.program.run_length_s.value;
                for outcome in simulation.run_samples(
                    &cases,
                    SampleKind::Replicate,
                    &indices,
                    duration,
                    None,
                )? {
                    state_steps += outcome.state_steps;
                }
            }
            let ns = (thread_cpu_seconds()? - cpu) * 1e9 / state_steps as f64;
            let peak = peak_flops_per_second()?;
            let floor_ns = FLOPS_PER_ARM_STEP / STATES / peak * 1e9;
            Ok(vec![
                Measurement::info("simulated state-steps", state_steps as f64, "state-steps"),
                Measurement::info("CPU time per state-step (gusts included)", ns, "ns"),
                Measurement::info(
                    "FLOPs per state-step (counted)",
                    FLOPS_PER_ARM_STEP / STATES,
                    "FLOP",
                ),
                Measurement::info(
                    "peak f64 add + multiply rate of one core (measured)",
                    peak * 1e-9,
                    "GFLOP/s",
                ),
                Measurement::info("floor per state-step at that peak", floor_ns, "ns"),
                Measurement::at_most(
                    "time per state-step over the floor",
                    ns / floor_ns,
                    "×",
                    10.0,
                ),
            ])
        },
    }
}

/// The peak rate of independent f64 multiply–add pairs on one core, as this
/// build compiles them (vectorised, no fused multiply–add): independent
/// accumulators x ← x·m + c (24: the SSE registers, less two), in thread CPU time.
fn peak_flops_per_second() -> anyhow::Result<f64> {
    const WIDTH: usize = 24;
    let (m, c) = (std::hint::black_box(0.999_999), std::hint::black_box(1e-9));
    let mut x = [1.0f64; WIDTH];
    let iterations = 20_000_000usize;
    let cpu = thread_cpu_seconds()?;
    for _ in 0..iterations {
        for v in x.iter_mut() {
            *v = *v * m + c;
        }
    }
    std::hint::black_box(&x);
    let seconds = thread_cpu_seconds()? - cpu;
    Ok(2.0 * (WIDTH * iterations) as f64 / seconds)
}
