//! Exact probabilities of events of a single-germ expansion.
//!
//! Every random quantity of a one-germ expansion is a function of the same
//! ξ, so an event such as "the state leaves mean ± 3σ" is a set of germ
//! values {ξ : g(ξ) > level}. Its probability is the germ measure of a
//! union of intervals, found by scanning the germ's support and bisecting
//! every crossing of the level: no sampling, exact up to the scan's
//! resolution (an excursion narrower than one scan cell can be missed) and
//! the bisection tolerance.

use super::{Basis, GermDistribution, PolyChaosError, StateMoments};
use statrs::distribution::{Beta, ContinuousCDF, Gamma, Normal};

/// Standard deviations of a Normal or Gamma germ scanned on either side
/// of its mean: the mass beyond 12σ is below 1e-32 for a Normal germ.
const TAIL_STD_DEVS: f64 = 12.0;
/// Bisection steps per crossing (the interval shrinks by 2⁻⁶⁰).
const BISECTION_STEPS: usize = 60;

impl GermDistribution {
    /// Cumulative distribution function at x.
    pub fn cdf(&self, x: f64) -> Result<f64, PolyChaosError> {
        let invalid = |reason: String| PolyChaosError::InvalidArgument {
            what: "germ distribution",
            reason,
        };
        Ok(match *self {
            Self::Normal { mean, std_dev } => Normal::new(mean, std_dev)
                .map_err(|e| invalid(format!("N({mean}, {std_dev}²): {e}")))?
                .cdf(x),
            Self::Uniform { low, high } => ((x - low) / (high - low)).clamp(0.0, 1.0),
            Self::Gamma { shape, scale } => Gamma::new(shape, 1.0 / scale)
                .map_err(|e| invalid(format!("Gamma({shape}, {scale}): {e}")))?
                .cdf(x.max(0.0)),
            Self::Beta { a, b, low, high } => Beta::new(a, b)
                .map_err(|e| invalid(format!("Beta({a}, {b}): {e}")))?
                .cdf(((x - low) / (high - low)).clamp(0.0, 1.0)),
        })
    }

    /// The interval scanned for germ sets: the support, cut at
    /// [`TAIL_STD_DEVS`] standard deviations where it is unbounded.
    pub fn scan_interval(&self) -> (f64, f64) {
        match *self {
            Self::Normal { mean, std_dev } => (
                mean - TAIL_STD_DEVS * std_dev,
                mean + TAIL_STD_DEVS * std_dev,
            ),
            Self::Uniform { low, high } | Self::Beta { low, high, .. } => (low, high),
            Self::Gamma { shape, scale } => (
                0.0,
                scale * (shape + TAIL_STD_DEVS * (4.0 * shape).sqrt().max(2.0)),
            ),
        }
    }
}

/// The set {ξ : g(ξ) > level} as disjoint intervals, and its probability.
#[derive(Debug, Clone, PartialEq)]
pub struct GermSet {
    pub intervals: Vec<(f64, f64)>,
    pub probability: f64,
}

/// {ξ : g(ξ) > level} for a continuous g, scanned on `cells` equal cells
/// of the germ's [`GermDistribution::scan_interval`], each crossing of the
/// level bisected.
pub fn germ_set_above(
    distribution: GermDistribution,
    g: impl Fn(f64) -> f64,
    level: f64,
    cells: usize,
) -> Result<GermSet, PolyChaosError> {
    if cells == 0 {
        return Err(PolyChaosError::InvalidArgument {
            what: "germ scan cells",
            reason: "0, expected at least 1".into(),
        });
    }
    let (lo, hi) = distribution.scan_interval();
    let width = (hi - lo) / cells as f64;
    let above = |x: f64| g(x) > level;
    let crossing = |mut a: f64, mut b: f64, a_above: bool| {
        for _ in 0..BISECTION_STEPS {
            let m = 0.5 * (a + b);
            if above(m) == a_above {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    let mut intervals = Vec::new();
    let mut start = above(lo).then_some(lo);
    let mut previous = (lo, start.is_some());
    for k in 1..=cells {
        let x = if k == cells {
            hi
        } else {
            lo + k as f64 * width
        };
        let now = above(x);
        if now != previous.1 {
            let edge = crossing(previous.0, x, previous.1);
            match start.take() {
                Some(s) => intervals.push((s, edge)),
                None => start = Some(edge),
            }
        }
        previous = (x, now);
    }
    if let Some(s) = start {
        intervals.push((s, hi));
    }
    let mut probability = 0.0;
    for &(a, b) in &intervals {
        probability += distribution.cdf(b)? - distribution.cdf(a)?;
    }
    // An interval reaching a cut tail carries the mass beyond it too.
    if intervals.first().is_some_and(|i| i.0 == lo) {
        probability += distribution.cdf(lo)?;
    }
    if intervals.last().is_some_and(|i| i.1 == hi) {
        probability += 1.0 - distribution.cdf(hi)?;
    }
    Ok(GermSet {
        intervals,
        probability,
    })
}

/// Band half-widths σ_k below this fraction of the largest are skipped: at
/// such a time the surrogate equals its mean for every ξ.
const VANISHING_SPREAD: f64 = 1e-12;

/// The surrogate path x(t_k, ξ) = Σ_j c_j(t_k) φ_j(ξ) of one output, from its
/// coefficients at every time.
pub fn surrogate_path(basis: &Basis, coefficients: &[Vec<f64>], xi: f64) -> Vec<f64> {
    let phi = basis.evaluate(xi);
    coefficients
        .iter()
        .map(|c| c.iter().zip(&phi).map(|(a, b)| a * b).sum())
        .collect()
}

/// The times whose band half-width is not vanishing.
fn band_times(moments: &[StateMoments]) -> Vec<usize> {
    let largest = moments.iter().map(|m| m.std_dev).fold(0.0, f64::max);
    (0..moments.len())
        .filter(|&k| moments[k].std_dev > VANISHING_SPREAD * largest)
        .collect()
}

/// The largest distance of `path` from the band centre in units of σ:
/// max_k |x_k − μ_k|/σ_k over `times`.
fn band_distance(path: &[f64], moments: &[StateMoments], times: &[usize]) -> f64 {
    times
        .iter()
        .map(|&k| (path[k] - moments[k].mean).abs() / moments[k].std_dev)
        .fold(0.0, f64::max)
}

/// How many `paths` leave mean ± `width`·σ at some time, and the fraction of
/// all (path, time) samples outside.
pub fn paths_outside_band(
    paths: &[Vec<f64>],
    moments: &[StateMoments],
    width: f64,
) -> (usize, f64) {
    let times = band_times(moments);
    let outside = paths
        .iter()
        .filter(|p| band_distance(p, moments, &times) > width)
        .count();
    let samples: usize = paths
        .iter()
        .map(|p| {
            times
                .iter()
                .filter(|&&k| (p[k] - moments[k].mean).abs() > width * moments[k].std_dev)
                .count()
        })
        .sum();
    let total = (paths.len() * moments.len()).max(1) as f64;
    (outside, samples as f64 / total)
}

/// The exact probability that the path of germ value ξ, `path(ξ)`, leaves
/// mean ± `width`·σ at some time: the germ set {ξ : max_k |x_k(ξ) − μ_k|/σ_k
/// > width} by [`germ_set_above`] on `cells` cells.
pub fn probability_outside_band(
    distribution: GermDistribution,
    path: impl Fn(f64) -> Vec<f64>,
    moments: &[StateMoments],
    width: f64,
    cells: usize,
) -> Result<GermSet, PolyChaosError> {
    let times = band_times(moments);
    germ_set_above(
        distribution,
        |xi| band_distance(&path(xi), moments, &times),
        width,
        cells,
    )
}

/// The expected fraction of (path, time) samples outside mean ± `width`·σ
/// (as counted by [`paths_outside_band`]), (1/N) Σ_k P(|x_k − μ_k| > width σ_k), by the germ-density midpoint rule
/// on `cells` cells of the scan interval (error O(cell width · density at
/// the band edges)).
pub fn expected_fraction_outside_band(
    distribution: GermDistribution,
    path: impl Fn(f64) -> Vec<f64>,
    moments: &[StateMoments],
    width: f64,
    cells: usize,
) -> f64 {
    let times = band_times(moments);
    let (lo, hi) = distribution.scan_interval();
    let h = (hi - lo) / cells.max(1) as f64;
    let (mut mass, mut outside) = (0.0, 0.0);
    for i in 0..cells.max(1) {
        let xi = lo + (i as f64 + 0.5) * h;
        let w = distribution.pdf(xi) * h;
        let p = path(xi);
        let n = times
            .iter()
            .filter(|&&k| (p[k] - moments[k].mean).abs() > width * moments[k].std_dev)
            .count();
        mass += w;
        outside += w * n as f64;
    }
    outside / (mass * moments.len().max(1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    const NORMAL: GermDistribution = GermDistribution::Normal {
        mean: 0.0,
        std_dev: 1.0,
    };

    #[test]
    fn three_sigma_of_a_gaussian_and_of_a_squared_germ() {
        // |ξ| > 3: 0.2700 %.
        let set = germ_set_above(NORMAL, f64::abs, 3.0, 1000).unwrap();
        assert_eq!(set.intervals.len(), 2);
        assert!((set.intervals[0].1 + 3.0).abs() < 1e-12);
        assert!((set.probability - 0.002_699_796_063_260_2).abs() < 1e-12);
        // y = ξ² − 1 (mean 0, σ = √2): P(|y| > 3√2) = P(|ξ| > √(1 + 3√2)).
        let s = 2f64.sqrt();
        let y = germ_set_above(NORMAL, |x| ((x * x - 1.0) / s).abs(), 3.0, 1000).unwrap();
        let edge = (1.0 + 3.0 * s).sqrt();
        let exact = 2.0 * (1.0 - NORMAL.cdf(edge).unwrap());
        assert!((y.probability - exact).abs() < 1e-12, "{}", y.probability);
        assert!(germ_set_above(NORMAL, f64::abs, 3.0, 0).is_err());
    }

    #[test]
    fn sets_reaching_the_support_edges_and_other_germs() {
        let uniform = GermDistribution::Uniform {
            low: -1.0,
            high: 1.0,
        };
        let set = germ_set_above(uniform, |x| x, 0.5, 7).unwrap();
        assert!((set.probability - 0.25).abs() < 1e-14);
        let whole = germ_set_above(NORMAL, |_| 1.0, 0.0, 3).unwrap();
        assert!((whole.probability - 1.0).abs() < 1e-15);
        let gamma = GermDistribution::Gamma {
            shape: 2.0,
            scale: 1.0,
        };
        // P(ξ > 3) = (1 + 3)e^{−3} for Gamma(2, 1).
        let tail = germ_set_above(gamma, |x| x, 3.0, 500).unwrap();
        assert!((tail.probability - 4.0 * (-3.0f64).exp()).abs() < 1e-12);
    }
}
