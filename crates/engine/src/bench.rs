//! What a benchmark case is, so that step crates can contribute cases to
//! `mavpc bench` without depending on the command line. Timings are measured,
//! never asserted in tests.

use std::path::Path;
use std::time::Instant;

/// One measured quantity and the target it is held against.
#[derive(Debug, Clone)]
pub struct Measurement {
    pub what: String,
    pub value: f64,
    pub unit: &'static str,
    /// The target's upper bound (`value ≤ target` passes), or lower bound when
    /// `at_least` is set.
    pub target: Option<f64>,
    pub at_least: bool,
}

impl Measurement {
    pub fn at_most(what: impl Into<String>, value: f64, unit: &'static str, target: f64) -> Self {
        Self {
            what: what.into(),
            value,
            unit,
            target: Some(target),
            at_least: false,
        }
    }

    pub fn at_least(what: impl Into<String>, value: f64, unit: &'static str, target: f64) -> Self {
        Self {
            what: what.into(),
            value,
            unit,
            target: Some(target),
            at_least: true,
        }
    }

    pub fn info(what: impl Into<String>, value: f64, unit: &'static str) -> Self {
        Self {
            what: what.into(),
            value,
            unit,
            target: None,
            at_least: false,
        }
    }

    pub fn verdict(&self) -> &'static str {
        match self.target {
            None => "",
            Some(t)
                if (self.at_least && self.value >= t) || (!self.at_least && self.value <= t) =>
            {
                "meets"
            }
            Some(_) => "MISSES",
        }
    }
}

/// A benchmark contributed by a step module: it gets the project root (with the
/// shipped data) and returns its measurements.
pub struct BenchCase {
    pub name: &'static str,
    pub run: fn(&Path) -> anyhow::Result<Vec<Measurement>>,
}

/// Median of `n` timings of `f`, in seconds.
pub fn median_seconds(n: usize, mut f: impl FnMut() -> anyhow::Result<()>) -> anyhow::Result<f64> {
    let mut t = Vec::with_capacity(n);
    for _ in 0..n.max(1) {
        let t0 = Instant::now();
        f()?;
        t.push(t0.elapsed().as_secs_f64());
    }
    t.sort_by(f64::total_cmp);
    Ok(t[t.len() / 2])
}
