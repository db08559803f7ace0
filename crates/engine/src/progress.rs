//! Progress display: indicatif bars on a terminal, plain log lines otherwise.

use crate::cache::StepCost;
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::collections::HashMap;
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::Duration;

/// Sub-progress a running step reports (replicas done, sweep points, …).
pub trait StepProgress: Send + Sync {
    fn set_work(&self, step: &str, total: u64, unit: &str);
    fn advance(&self, step: &str, done: u64);
}

/// How a step ended, for the display and the run summary.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Its cached artifacts were current.
    Cached,
    /// It ran; what it took.
    Ran {
        cost: StepCost,
    },
    Failed {
        message: String,
    },
    /// Not run because an upstream step failed.
    Skipped {
        upstream: String,
    },
}

/// Receives the runner's events.
pub trait Reporter: StepProgress {
    /// `total` steps will be considered.
    fn begin(&self, total: usize);
    fn started(&self, step: &str, why: &str);
    fn finished(&self, step: &str, outcome: &Outcome);
    fn end(&self);
}

/// Picks the terminal display when stderr is a terminal, else plain lines.
pub fn default_reporter() -> Box<dyn Reporter> {
    if std::io::stderr().is_terminal() {
        Box::new(TerminalReporter::new())
    } else {
        Box::new(PlainReporter::default())
    }
}

fn outcome_line(step: &str, outcome: &Outcome) -> String {
    match outcome {
        Outcome::Cached => format!("cached  {step}"),
        Outcome::Ran { cost } => format!(
            "done    {step} (wall {}, cpu {})",
            human_seconds(cost.wall_s),
            human_seconds(cost.cpu_s)
        ),
        Outcome::Failed { message } => format!("FAILED  {step}: {message}"),
        Outcome::Skipped { upstream } => format!("skipped {step} (upstream `{upstream}` failed)"),
    }
}

/// `0.012 s` → `12 ms`, `75.2 s` → `1 min 15 s`.
pub fn human_seconds(s: f64) -> String {
    if s < 1.0 {
        format!("{:.0} ms", s * 1e3)
    } else if s < 60.0 {
        format!("{s:.1} s")
    } else {
        format!("{} min {:.0} s", (s / 60.0).floor(), s % 60.0)
    }
}

/// Log lines on stderr, for CI logs and pipes.
#[derive(Default)]
pub struct PlainReporter {
    state: Mutex<PlainState>,
}

#[derive(Default)]
struct PlainState {
    total: usize,
    finished: usize,
    /// Per step: (total work, done, last quarter printed, unit).
    work: HashMap<String, (u64, u64, u64, String)>,
}

impl StepProgress for PlainReporter {
    fn set_work(&self, step: &str, total: u64, unit: &str) {
        let mut s = self.state.lock().expect("progress lock");
        s.work
            .insert(step.to_owned(), (total, 0, 0, unit.to_owned()));
    }

    fn advance(&self, step: &str, done: u64) {
        let mut s = self.state.lock().expect("progress lock");
        if let Some((total, sofar, quarter, unit)) = s.work.get_mut(step) {
            *sofar += done;
            let q = (*sofar * 4).checked_div(*total).map_or(4, |q| q.min(4));
            if q > *quarter && q < 4 {
                *quarter = q;
                eprintln!("        {step}: {sofar}/{total} {unit}");
            }
        }
    }
}

impl Reporter for PlainReporter {
    fn begin(&self, total: usize) {
        self.state.lock().expect("progress lock").total = total;
    }

    fn started(&self, step: &str, why: &str) {
        eprintln!("run     {step}: {why}");
    }

    fn finished(&self, step: &str, outcome: &Outcome) {
        let mut s = self.state.lock().expect("progress lock");
        s.finished += 1;
        eprintln!(
            "[{:>2}/{}] {}",
            s.finished,
            s.total,
            outcome_line(step, outcome)
        );
    }

    fn end(&self) {}
}

/// An overall bar plus one line per running step.
pub struct TerminalReporter {
    multi: MultiProgress,
    overall: ProgressBar,
    running: Mutex<HashMap<String, ProgressBar>>,
}

impl TerminalReporter {
    fn new() -> Self {
        let multi = MultiProgress::with_draw_target(ProgressDrawTarget::stderr());
        let overall = multi.add(ProgressBar::new(0));
        overall.set_style(
            ProgressStyle::with_template("{prefix:>7} [{bar:30}] {pos}/{len} steps, {elapsed}")
                .expect("valid template")
                .progress_chars("=> "),
        );
        overall.set_prefix("mavpc");
        Self {
            multi,
            overall,
            running: Mutex::new(HashMap::new()),
        }
    }
}

impl StepProgress for TerminalReporter {
    fn set_work(&self, step: &str, total: u64, unit: &str) {
        if let Some(bar) = self.running.lock().expect("progress lock").get(step) {
            bar.set_length(total);
            bar.set_position(0);
            bar.set_style(
                ProgressStyle::with_template(&format!(
                    "{{prefix:>7}} {step} [{{bar:20}}] {{pos}}/{{len}} {unit} {{eta}}"
                ))
                .expect("valid template")
                .progress_chars("=> "),
            );
        }
    }

    fn advance(&self, step: &str, done: u64) {
        if let Some(bar) = self.running.lock().expect("progress lock").get(step) {
            bar.inc(done);
        }
    }
}

impl Reporter for TerminalReporter {
    fn begin(&self, total: usize) {
        self.overall.set_length(total as u64);
    }

    fn started(&self, step: &str, why: &str) {
        let bar = self.multi.add(ProgressBar::new_spinner());
        bar.set_style(
            ProgressStyle::with_template("{prefix:>7} {spinner} {msg}").expect("valid template"),
        );
        bar.set_prefix("running");
        bar.set_message(format!("{step} — {why}"));
        bar.enable_steady_tick(Duration::from_millis(120));
        self.running
            .lock()
            .expect("progress lock")
            .insert(step.to_owned(), bar);
    }

    fn finished(&self, step: &str, outcome: &Outcome) {
        if let Some(bar) = self.running.lock().expect("progress lock").remove(step) {
            bar.finish_and_clear();
            self.multi.remove(&bar);
        }
        if *outcome != Outcome::Cached {
            let _ = self.multi.println(outcome_line(step, outcome));
        }
        self.overall.inc(1);
    }

    fn end(&self) {
        self.overall.finish_and_clear();
    }
}

/// Reports nothing (library use and tests).
pub struct SilentReporter;

impl StepProgress for SilentReporter {
    fn set_work(&self, _: &str, _: u64, _: &str) {}
    fn advance(&self, _: &str, _: u64) {}
}

impl Reporter for SilentReporter {
    fn begin(&self, _: usize) {}
    fn started(&self, _: &str, _: &str) {}
    fn finished(&self, _: &str, _: &Outcome) {}
    fn end(&self) {}
}
