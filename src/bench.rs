//! `mavpc bench`: the performance targets, measured (never asserted in tests,
//! where timing would make them flaky).
//!
//! Three kinds of measurement:
//! - the engine: wall time of a no-op `mavpc run` and of `mavpc status` on a
//!   fully cached pipeline, as a user sees them (a fresh process each time);
//! - every step's compute time, from one forced run of the whole pipeline with
//!   one job at a time in a scratch copy of the project;
//! - special cases registered by steps ([`crate::bench_cases`]), such as
//!   polynomial chaos against Monte Carlo at equal accuracy.

use mavpc_engine::bench::{median_seconds, Measurement};
use mavpc_engine::{Engine, Outcome, Pipeline, Registry, RunOptions, SilentReporter};
use std::path::{Path, PathBuf};

/// Runs every benchmark (or those whose name contains `filter`) and renders a
/// Markdown report.
pub fn run(
    pipeline_file: &Path,
    registry: &Registry,
    repeat: usize,
    filter: Option<&str>,
) -> anyhow::Result<String> {
    let root = pipeline_file
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut sections: Vec<(String, Vec<Measurement>)> = Vec::new();
    let wanted = |name: &str| filter.is_none_or(|f| name.contains(f));
    if wanted("engine") {
        sections.push((
            "engine: no-op run and status on a cached pipeline".into(),
            engine(pipeline_file, repeat)?,
        ));
    }
    if wanted("steps") {
        sections.push((
            "steps: compute time of each step (forced, one job)".into(),
            steps(pipeline_file, registry)?,
        ));
    }
    for case in crate::bench_cases() {
        if wanted(case.name) {
            sections.push((case.name.to_owned(), (case.run)(root)?));
        }
    }
    let mut out = String::from("# mavpc benchmarks\n");
    for (title, ms) in sections {
        out.push_str(&format!(
            "\n## {title}\n\n| measurement | value | target | verdict |\n|---|---|---|---|\n"
        ));
        for m in ms {
            let target = m.target.map_or_else(String::new, |t| {
                format!(
                    "{} {} {}",
                    if m.at_least { "≥" } else { "≤" },
                    mavpc_render::tables::format_significant(t, 3),
                    m.unit
                )
            });
            out.push_str(&format!(
                "| {} | {} {} | {target} | {} |\n",
                m.what,
                mavpc_render::tables::format_significant(m.value, 3),
                m.unit,
                m.verdict()
            ));
        }
    }
    Ok(out)
}

/// No-op `run` and `status` in fresh processes of this executable.
fn engine(pipeline_file: &Path, repeat: usize) -> anyhow::Result<Vec<Measurement>> {
    let exe = std::env::current_exe()?;
    let invoke = |args: &[&str]| -> anyhow::Result<()> {
        let status = std::process::Command::new(&exe)
            .args(args)
            .arg(pipeline_file)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status()?;
        anyhow::ensure!(status.success(), "`mavpc {}` failed", args.join(" "));
        Ok(())
    };
    invoke(&["run"])?; // populate the cache
    let run_s = median_seconds(repeat, || invoke(&["run"]))?;
    let status_s = median_seconds(repeat, || invoke(&["status"]))?;
    Ok(vec![
        Measurement::at_most(
            "no-op `mavpc run` (median wall time)",
            run_s * 1e3,
            "ms",
            100.0,
        ),
        Measurement::at_most(
            "`mavpc status` (median wall time)",
            status_s * 1e3,
            "ms",
            100.0,
        ),
    ])
}

/// Every step's wall-time budget (seconds, on 2 cores), in one place: the
/// Case (1967) program of runs has the 12 s; every other step is held
/// to [`DEFAULT_STEP_BUDGET_S`].
const STEP_BUDGETS_S: &[(&str, f64)] = &[("case1967_runs", 12.0)];

/// The budget of a step not listed in [`STEP_BUDGETS_S`].
const DEFAULT_STEP_BUDGET_S: f64 = 2.0;

fn step_budget_s(step: &str) -> f64 {
    STEP_BUDGETS_S
        .iter()
        .find(|(s, _)| *s == step)
        .map_or(DEFAULT_STEP_BUDGET_S, |(_, b)| *b)
}

/// A forced, serial run of the whole pipeline in a scratch copy of the project.
fn steps(pipeline_file: &Path, registry: &Registry) -> anyhow::Result<Vec<Measurement>> {
    let root = pipeline_file
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let scratch_dir = tempfile::Builder::new().prefix("mavpc-bench-").tempdir()?;
    let scratch = scratch_dir.path();
    copy_dir(&root.join("data"), &scratch.join("data"))?;
    let name = pipeline_file
        .file_name()
        .ok_or_else(|| anyhow::anyhow!("no pipeline file name"))?;
    std::fs::copy(pipeline_file, scratch.join(name))?;
    let pipeline = Pipeline::load(&scratch.join(name), registry)?;
    let summary = Engine::new(&pipeline).run(
        &RunOptions {
            force_all: true,
            jobs: 1,
            ..Default::default()
        },
        &SilentReporter,
    );
    let summary = summary?;
    let mut out: Vec<Measurement> = summary
        .outcomes
        .iter()
        .filter_map(|(step, o)| match o {
            Outcome::Ran { cost } => Some(Measurement::at_most(
                format!(
                    "step `{step}` wall (cpu of its thread {})",
                    mavpc_engine::human_seconds(cost.cpu_s)
                ),
                cost.wall_s,
                "s",
                step_budget_s(step),
            )),
            _ => None,
        })
        .collect();
    // Over budget first, then the slowest.
    out.sort_by(|a, b| {
        (a.verdict() != "MISSES")
            .cmp(&(b.verdict() != "MISSES"))
            .then(b.value.total_cmp(&a.value))
    });
    let total: f64 = out.iter().map(|m| m.value).sum();
    out.push(Measurement::info("all steps, one at a time", total, "s"));
    anyhow::ensure!(
        summary.failed().is_empty(),
        "steps failed: {:?}",
        summary.failed()
    );
    Ok(out)
}

fn copy_dir(from: &Path, to: &PathBuf) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let dest = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &dest)?;
        } else {
            std::fs::copy(entry.path(), dest)?;
        }
    }
    Ok(())
}
