//! Monte Carlo validation of Algorithm 7.2 (the dissertation has none): sample
//! trajectories, decide each event on each, and count. Every probability of a
//! tree (and any success criterion) follows from the counts of the 2^m event
//! combinations, with Wilson score confidence intervals.

use super::path::{PathEvent, SuccessCriterion};
use super::ProbabilityError;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The random stream of sample `index` of a study seeded with `seed`: one
/// ChaCha8 stream per sample, so results do not depend on evaluation order.
pub fn sample_rng(seed: u64, index: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index);
    rng
}

/// One simulated path, sampled on a time grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampledPath {
    pub times_s: Vec<f64>,
    pub x_m: Vec<f64>,
    pub y_m: Vec<f64>,
    pub roll_rad: Vec<f64>,
}

/// How an event is decided on one path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventRule {
    /// The event as Algorithm 7.2 defines it (Eq 7-17): y (and roll) in bounds
    /// where the path first crosses x = x_POI (linear interpolation).
    AtPositionOfInterest,
    /// Any sample of the path inside the zone's bounds in x, y (and roll): the
    /// physical event that Eq 7-17 approximates.
    AnywhereInZone,
}

/// Geometry an event needs for [`EventRule::AnywhereInZone`]; the POI rule
/// uses only the event's POI and region.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EventGeometry {
    pub event: PathEvent,
    pub x_range_m: [f64; 2],
    pub y_variable: String,
    pub roll_variable: String,
}

/// Counts of each event combination (bit k of the mask = event k occurred).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloCounts {
    pub events: Vec<String>,
    pub rule: EventRule,
    pub n_samples: u64,
    pub mask_counts: Vec<u64>,
    /// Samples that never reached each event's POI (event counted false).
    pub never_crossed: Vec<u64>,
}

/// A Monte Carlo probability with its confidence interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    pub probability: f64,
    pub lower: f64,
    pub upper: f64,
    /// Number of samples in the conditioning event.
    pub n: u64,
}

/// Where the samples `x` first cross `x_poi` upwards: (i, f) with the
/// crossing at x[i] + f·(x[i+1] − x[i]) (linear interpolation); (0, 0) if
/// there is no such crossing but the path starts at or past it; None if it
/// never gets there.
pub fn first_crossing(x: &[f64], x_poi: f64) -> Option<(usize, f64)> {
    (0..x.len().saturating_sub(1))
        .find(|&i| x[i] < x_poi && x[i + 1] >= x_poi)
        .map(|i| (i, (x_poi - x[i]) / (x[i + 1] - x[i])))
        .or_else(|| x.first().is_some_and(|&x0| x0 >= x_poi).then_some((0, 0.0)))
}

/// Bitmask of the events that occur on `path`, and the events whose POI it never reached.
pub fn event_mask(path: &SampledPath, events: &[EventGeometry], rule: EventRule) -> (u32, u32) {
    let mut mask = 0;
    let mut missed = 0;
    for (k, g) in events.iter().enumerate() {
        let value = |name: &str, i: usize, f: f64| {
            let series = if name == g.y_variable {
                &path.y_m
            } else {
                &path.roll_rad
            };
            series[i] + f * (series.get(i + 1).copied().unwrap_or(series[i]) - series[i])
        };
        let occurred = match rule {
            EventRule::AtPositionOfInterest => match first_crossing(&path.x_m, g.event.poi_x_m) {
                Some((i, f)) => g.event.region.contains(|name| value(name, i, f)),
                None => {
                    missed |= 1 << k;
                    false
                }
            },
            EventRule::AnywhereInZone => (0..path.x_m.len()).any(|i| {
                (g.x_range_m[0]..=g.x_range_m[1]).contains(&path.x_m[i])
                    && g.event.region.contains(|name| value(name, i, 0.0))
            }),
        };
        if occurred {
            mask |= 1 << k;
        }
    }
    (mask, missed)
}

/// Runs `n_samples` samples of `sampler(index)` and counts the event
/// combinations under each of `rules` (one count set per rule, from the same
/// paths).
///
/// Samples are spread over the available cores in contiguous blocks. Each
/// sample draws from its own stream (see [`sample_rng`]) and counts are sums,
/// so the result does not depend on the number of threads. If samples fail,
/// the error of the lowest failing index is returned.
pub fn monte_carlo_counts<S>(
    events: &[EventGeometry],
    rules: &[EventRule],
    n_samples: u64,
    sampler: S,
) -> Result<Vec<MonteCarloCounts>, ProbabilityError>
where
    S: Fn(u64) -> Result<SampledPath, String> + Sync,
{
    let m = events.len();
    if m > 16 {
        return Err(ProbabilityError::Region(format!(
            "{m} events: at most 16 supported"
        )));
    }
    let threads = std::thread::available_parallelism()
        .map_or(1, usize::from)
        .min(n_samples.max(1) as usize) as u64;
    let block = n_samples.div_ceil(threads.max(1));
    let count_block = |range: std::ops::Range<u64>| {
        let mut counts = vec![(vec![0u64; 1 << m], vec![0u64; m]); rules.len()];
        for i in range {
            let path = sampler(i).map_err(|e| (i, e))?;
            for (rule, (mask_counts, never)) in rules.iter().zip(&mut counts) {
                let (mask, missed) = event_mask(&path, events, *rule);
                mask_counts[mask as usize] += 1;
                for (k, c) in never.iter_mut().enumerate() {
                    *c += u64::from(missed >> k & 1);
                }
            }
        }
        Ok::<_, (u64, String)>(counts)
    };
    let blocks: Vec<Result<_, (u64, String)>> = std::thread::scope(|scope| {
        let count_block = &count_block;
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let range = (t * block).min(n_samples)..((t + 1) * block).min(n_samples);
                scope.spawn(move || count_block(range))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err((0, "a Monte Carlo worker panicked".into())))
            })
            .collect()
    });
    let mut totals = vec![(vec![0u64; 1 << m], vec![0u64; m]); rules.len()];
    let mut first_error: Option<(u64, String)> = None;
    for block in blocks {
        match block {
            Ok(counts) => {
                for ((tm, tn), (bm, bn)) in totals.iter_mut().zip(counts) {
                    tm.iter_mut().zip(bm).for_each(|(a, b)| *a += b);
                    tn.iter_mut().zip(bn).for_each(|(a, b)| *a += b);
                }
            }
            Err(e) if first_error.as_ref().is_none_or(|f| e.0 < f.0) => first_error = Some(e),
            Err(_) => {}
        }
    }
    if let Some((i, e)) = first_error {
        return Err(ProbabilityError::Resimulation(format!("sample {i}: {e}")));
    }
    Ok(rules
        .iter()
        .zip(totals)
        .map(|(rule, (mask_counts, never_crossed))| MonteCarloCounts {
            events: events.iter().map(|g| g.event.name.clone()).collect(),
            rule: *rule,
            n_samples,
            mask_counts,
            never_crossed,
        })
        .collect())
}

/// Wilson score interval for `successes` out of `n` at normal quantile `z`.
pub fn wilson_interval(successes: u64, n: u64, z: f64) -> Estimate {
    if n == 0 {
        return Estimate {
            probability: f64::NAN,
            lower: 0.0,
            upper: 1.0,
            n,
        };
    }
    let (k, nf) = (successes as f64, n as f64);
    let p = k / nf;
    let denom = 1.0 + z * z / nf;
    let centre = (p + z * z / (2.0 * nf)) / denom;
    let half = z * (p * (1.0 - p) / nf + z * z / (4.0 * nf * nf)).sqrt() / denom;
    Estimate {
        probability: p,
        lower: (centre - half).max(0.0),
        upper: (centre + half).min(1.0),
        n,
    }
}

impl MonteCarloCounts {
    fn count(&self, predicate: impl Fn(usize) -> bool) -> u64 {
        self.mask_counts
            .iter()
            .enumerate()
            .filter(|(mask, _)| predicate(*mask))
            .map(|(_, c)| c)
            .sum()
    }

    fn mask_of(&self, names: &[String]) -> Option<usize> {
        names
            .iter()
            .map(|n| self.events.iter().position(|e| e == n).map(|k| 1usize << k))
            .sum()
    }

    /// P(event | ∩ given) = #(event ∧ given)/#given, with its Wilson interval.
    pub fn conditional(&self, event: usize, given: &[usize], z: f64) -> Estimate {
        let g: usize = given.iter().map(|k| 1usize << k).sum();
        let n = self.count(|mask| mask & g == g);
        let k = self.count(|mask| mask & g == g && mask >> event & 1 == 1);
        wilson_interval(k, n, z)
    }

    /// P(success) with its Wilson interval.
    pub fn success(&self, criterion: &SuccessCriterion, z: f64) -> Estimate {
        let Some(required) = self.mask_of(&criterion.required) else {
            return wilson_interval(0, self.n_samples, z);
        };
        // Forbidden events that are not counted here (screened out) are ignored.
        let forbidden: usize = criterion
            .forbidden
            .iter()
            .filter_map(|n| self.mask_of(std::slice::from_ref(n)))
            .sum();
        let k = self.count(|mask| mask & required == required && mask & forbidden == 0);
        wilson_interval(k, self.n_samples, z)
    }
}
