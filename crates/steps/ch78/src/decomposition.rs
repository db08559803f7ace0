//! Why Algorithm 7.2 differs from Monte Carlo, per probability: the
//! difference split into PC truncation (germ-space probability of the PC
//! surrogate − Monte Carlo, sampling noise included), first-level
//! reconstruction (a Gaussian fitted to the surrogate's exact (y, φ) at the
//! first crossing of x_POI − the surrogate's own probability there), the
//! crossing-time treatment (Algorithm 7.2's first-level probability, whose
//! pdf at the POI is Algorithm 7.1's mixture over crossing times − that
//! Gaussian), and for conditionals and success the re-simulation from matched
//! moments (Eq 7-20) with everything upstream of it (Algorithm 7.2 − germ space).

use mavpc_aero::missions::{path_variables, MissionFlight};
use mavpc_numerics::probability::{
    bivariate_box_moments, first_crossing, std_normal_interval, std_normal_pdf, Region,
};
use mavpc_render::figures::{Legend, Panel, Series, SeriesKind};
use serde::{Deserialize, Serialize};

/// Half-width of the germ range sampled, in σ of ξ.
const GERM_RANGE: f64 = 8.5;

/// The surrogate's (y, φ) at the first crossing of one POI, weighted by the
/// germ density on a midpoint grid (paths that never cross are left out, so
/// the weights sum to P(crossing)).
pub struct CrossingDistribution {
    pub weights: Vec<f64>,
    pub values: Vec<[f64; 2]>,
}

/// A Gaussian fitted to the first two moments of a [`CrossingDistribution`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GaussianFit {
    pub crossing_probability: f64,
    pub mean: [f64; 2],
    pub covariance: [[f64; 2]; 2],
}

impl CrossingDistribution {
    /// (y, φ) where the surrogate path of each of `nodes` germ values first
    /// crosses `poi_x_m`. None for flights without a germ expansion.
    pub fn of(flight: &dyn MissionFlight, poi_x_m: f64, nodes: usize) -> Option<Self> {
        let h = 2.0 * GERM_RANGE / nodes as f64;
        let (mut weights, mut values) = (Vec::new(), Vec::new());
        for i in 0..nodes {
            let xi = -GERM_RANGE + (i as f64 + 0.5) * h;
            let path = flight.surrogate_path(xi)?;
            let Some((j, f)) = first_crossing(&path.x_m, poi_x_m) else {
                continue;
            };
            let at = |s: &[f64]| s[j] + f * (s.get(j + 1).copied().unwrap_or(s[j]) - s[j]);
            weights.push(std_normal_pdf(xi) * h);
            values.push([at(&path.y_m), at(&path.roll_rad)]);
        }
        Some(Self { weights, values })
    }

    /// The Gaussian with the same crossing probability, mean and covariance.
    pub fn gaussian(&self) -> GaussianFit {
        let p: f64 = self.weights.iter().sum();
        let expect = |f: &dyn Fn(&[f64; 2]) -> f64| -> f64 {
            self.weights
                .iter()
                .zip(&self.values)
                .map(|(w, v)| w * f(v))
                .sum::<f64>()
                / p
        };
        let mean = [expect(&|v| v[0]), expect(&|v| v[1])];
        let c = |a: usize, b: usize| expect(&|v| (v[a] - mean[a]) * (v[b] - mean[b]));
        GaussianFit {
            crossing_probability: p,
            mean,
            covariance: [[c(0, 0), c(0, 1)], [c(1, 0), c(1, 1)]],
        }
    }

    /// The weighted histogram of y with `bins` bins over [lo, hi], as a step
    /// line of densities (per metre, of the crossing distribution).
    pub fn y_histogram(&self, lo: f64, hi: f64, bins: usize) -> Vec<[f64; 2]> {
        let width = (hi - lo) / bins as f64;
        let total: f64 = self.weights.iter().sum();
        let mut mass = vec![0.0; bins];
        for (w, v) in self.weights.iter().zip(&self.values) {
            let b = ((v[0] - lo) / width).floor();
            if b >= 0.0 && (b as usize) < bins {
                mass[b as usize] += w / total;
            }
        }
        mass.iter()
            .enumerate()
            .flat_map(|(b, m)| {
                let x0 = lo + b as f64 * width;
                [[x0, m / width], [x0 + width, m / width]]
            })
            .collect()
    }
}

impl GaussianFit {
    /// P(crossing) · the Gaussian probability of `region` (y, φ boxes).
    pub fn probability(&self, region: &Region) -> f64 {
        let vars = path_variables();
        let box_probability = |bounds: &[mavpc_numerics::probability::Bound]| {
            let (mut lo, mut hi) = ([f64::NEG_INFINITY; 2], [f64::INFINITY; 2]);
            for b in bounds {
                let k = usize::from(b.variable != vars.y);
                lo[k] = b.lo;
                hi[k] = b.hi;
            }
            let sd = self.covariance[0][0].sqrt();
            if lo[1] == f64::NEG_INFINITY && hi[1] == f64::INFINITY {
                let z = |v: f64| (v - self.mean[0]) / sd;
                std_normal_interval(z(lo[0]), z(hi[0]))
            } else {
                bivariate_box_moments(self.mean, self.covariance, lo, hi, 0)[0][0]
            }
        };
        self.crossing_probability * region.boxes.iter().map(|b| box_probability(b)).sum::<f64>()
    }

    /// The fitted density of y (per metre, of the crossing distribution).
    pub fn y_density(&self, y: f64) -> f64 {
        let sd = self.covariance[0][0].sqrt();
        std_normal_pdf((y - self.mean[0]) / sd) / sd
    }
}

/// One first-level event's panel: the surrogate's histogram of y at the
/// crossing of x_POI, the fitted Gaussian and the zone's y bounds.
pub fn crossing_panel(
    name: &str,
    poi_x_m: f64,
    y_range_m: [f64; 2],
    distribution: &CrossingDistribution,
    fit: &GaussianFit,
) -> Panel {
    let sd = fit.covariance[0][0].sqrt();
    let (lo, hi) = (
        (fit.mean[0] - 4.0 * sd).min(y_range_m[0] - sd),
        (fit.mean[0] + 4.0 * sd).max(y_range_m[1] + sd),
    );
    let gaussian: Vec<[f64; 2]> = (0..=200)
        .map(|i| {
            let y = lo + (hi - lo) * i as f64 / 200.0;
            [y, fit.y_density(y)]
        })
        .collect();
    Panel::new(
        format!("{name} at x_POI = {poi_x_m:.0} m"),
        "y at the first x_POI crossing (m)",
        "Probability density (1/m)",
    )
    .x_range(lo, hi)
    .legend(Legend::UpperRight)
    .with(
        Series::new(
            "PC surrogate (histogram over ξ)",
            SeriesKind::Line {
                points: distribution.y_histogram(lo, hi, 60),
            },
        )
        .color(0),
    )
    .with(
        Series::new(
            "fitted Gaussian (same mean, σ)",
            SeriesKind::Line { points: gaussian },
        )
        .color(1),
    )
    .with(
        Series::new("zone bounds", SeriesKind::VLine { x: y_range_m[0] })
            .color(7)
            .dotted(),
    )
    .with(
        Series::new("", SeriesKind::VLine { x: y_range_m[1] })
            .color(7)
            .dotted(),
    )
}
