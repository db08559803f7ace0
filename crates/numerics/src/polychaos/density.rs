//! Sampling the expansion as a surrogate, and probability densities of a
//! state: a kernel estimate from surrogate samples, a Gaussian from two
//! moments, and a maximum-entropy density from four moments (Section 5.2:
//! "a probability density function that satisfies those expectations").

use super::quadrature::gauss_rule;
use super::{Basis, Family, PolyChaosError};
use nalgebra::{Matrix4, Vector4};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// `n_samples` draws of the germ, one ChaCha8 stream per sample
/// (`seed_from_u64(seed)`, stream = sample index), so sample i does not
/// depend on how many others are drawn or in which order.
pub fn sample_germ(
    family: Family,
    n_samples: usize,
    seed: u64,
) -> Result<Vec<f64>, PolyChaosError> {
    family.validate()?;
    let distribution = family.distribution();
    let base = ChaCha8Rng::seed_from_u64(seed);
    (0..n_samples)
        .map(|i| {
            let mut rng = base.clone();
            rng.set_stream(i as u64);
            distribution.sample(&mut rng)
        })
        .collect()
}

/// The surrogate x(ξ) = Σ c_k φ_k(ξ) at each germ sample. Evaluating
/// several states at the *same* germ samples gives joint samples.
pub fn evaluate_surrogate(
    basis: &Basis,
    coefficients: &[f64],
    germ: &[f64],
) -> Result<Vec<f64>, PolyChaosError> {
    basis.check_length("surrogate coefficients", coefficients)?;
    Ok(germ
        .iter()
        .map(|&x| basis.evaluate_expansion(coefficients, x))
        .collect())
}

/// A density evaluated on a grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DensityCurve {
    pub x: Vec<f64>,
    pub density: Vec<f64>,
}

/// Gaussian kernel density estimate with Silverman's rule-of-thumb
/// bandwidth h = 0.9·min(σ̂, IQR/1.34)·n^{−1/5} (Silverman 1986, Eq 3.31),
/// which is near-optimal for unimodal, moderately skewed samples and
/// oversmooths multimodal ones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KernelDensity {
    pub bandwidth: f64,
    samples: Vec<f64>,
}

impl KernelDensity {
    /// Needs at least two samples with a positive spread.
    pub fn silverman(samples: &[f64]) -> Result<Self, PolyChaosError> {
        let n = samples.len();
        if n < 2 || samples.iter().any(|x| !x.is_finite()) {
            return Err(PolyChaosError::InvalidArgument {
                what: "kernel density samples",
                reason: format!("{n} samples, expected at least 2, all finite"),
            });
        }
        let mean = samples.iter().sum::<f64>() / n as f64;
        let sd = (samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        let mut sorted = samples.to_vec();
        sorted.sort_by(f64::total_cmp);
        let iqr = quantile(&sorted, 0.75) - quantile(&sorted, 0.25);
        let spread = if iqr > 0.0 { sd.min(iqr / 1.34) } else { sd };
        if spread <= 0.0 {
            return Err(PolyChaosError::InvalidArgument {
                what: "kernel density samples",
                reason: "all samples are equal; a deterministic state has no density".into(),
            });
        }
        Ok(Self {
            bandwidth: 0.9 * spread * (n as f64).powf(-0.2),
            samples: sorted,
        })
    }

    pub fn density(&self, x: f64) -> f64 {
        let h = self.bandwidth;
        let norm = 1.0 / (self.samples.len() as f64 * h * (2.0 * std::f64::consts::PI).sqrt());
        norm * self
            .samples
            .iter()
            .map(|s| (-0.5 * ((x - s) / h).powi(2)).exp())
            .sum::<f64>()
    }

    pub fn curve(&self, x: &[f64]) -> DensityCurve {
        DensityCurve {
            x: x.to_vec(),
            density: x.iter().map(|&v| self.density(v)).collect(),
        }
    }
}

/// Linear-interpolation quantile of sorted data (type 7).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, frac) = (pos.floor() as usize, pos.fract());
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + frac * (sorted[hi] - sorted[lo])
}

/// N(mean, std_dev²) on a grid: the two-moment reconstruction.
pub fn gaussian_curve(mean: f64, std_dev: f64, x: &[f64]) -> Result<DensityCurve, PolyChaosError> {
    if !(std_dev.is_finite() && std_dev > 0.0) {
        return Err(PolyChaosError::MomentsNotSupported {
            method: "Gaussian",
            reason: format!("std_dev = {std_dev}, expected finite and > 0"),
        });
    }
    let d = super::GermDistribution::Normal { mean, std_dev };
    Ok(DensityCurve {
        x: x.to_vec(),
        density: x.iter().map(|&v| d.pdf(v)).collect(),
    })
}

/// Half-width, in standard deviations, of the support on which the
/// maximum-entropy density is solved.
const MAX_ENTROPY_HALF_WIDTH_STD: f64 = 10.0;
/// The density at the support edges, relative to its peak, above which the
/// solution is rejected as an artefact of the truncation.
const MAX_ENTROPY_EDGE_TOLERANCE: f64 = 1e-6;
/// Diagnosis shared by every failure of the maximum-entropy iteration.
const HEAVY_TAILS: &str = "the moments need tails heavier than exp(quartic) allows, so no \
    maximum-entropy density exists on the real line (use the surrogate's kernel density)";

/// Four-moment maximum-entropy density
/// f(x) = exp(λ_0 + λ_1 z + λ_2 z² + λ_3 z³ + λ_4 z⁴)/σ, z = (x − μ)/σ,
/// the least-informative density with the given mean, variance, skewness and
/// kurtosis.
///
/// Chosen over Gram–Charlier/Edgeworth because it is positive by
/// construction and reproduces the four moments exactly; the Gram–Charlier
/// A series is a valid density only for excess kurtosis in [0, 4] and
/// |skewness| ≲ 1.05, which excludes the platykurtic (even bimodal) states
/// that phase spread produces in lightly damped oscillatory modes.
///
/// Solved by damped Newton on the convex dual, min_λ log∫e^{λ·T(z)}dz − λ·m,
/// over z ∈ [−10, 10] with composite Gauss–Legendre quadrature. A density
/// of this form on the whole real line needs λ_4 < 0; moments that need
/// heavier tails than that allows (e.g. symmetric with kurtosis > 3) have no
/// maximum-entropy density on ℝ (Junk 2000). On the truncated support they
/// show as a solution with mass piled at the edges, or as a Newton iteration
/// that stalls or does not converge; all three are returned as
/// [`PolyChaosError::MomentsNotSupported`], never as a density. About a
/// quarter of the Eq 6-41 (state, time) pairs at 1–20 s hit this (skewness
/// up to ±3, kurtosis up to 18); their pdf then comes from the surrogate
/// ([`KernelDensity`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaxEntropyDensity {
    pub mean: f64,
    pub std_dev: f64,
    /// λ_0…λ_4 of the standardized density.
    pub lambda: [f64; 5],
    pub half_width_std: f64,
}

impl MaxEntropyDensity {
    /// `kurtosis` is the non-excess E\[(x−μ)⁴\]/σ⁴.
    pub fn fit(
        mean: f64,
        variance: f64,
        skewness: f64,
        kurtosis: f64,
    ) -> Result<Self, PolyChaosError> {
        const METHOD: &str = "maximum-entropy";
        if ![mean, variance, skewness, kurtosis]
            .iter()
            .all(|v| v.is_finite())
            || variance <= 0.0
        {
            return Err(PolyChaosError::MomentsNotSupported {
                method: METHOD,
                reason: format!(
                    "mean {mean}, variance {variance}: expected finite moments and variance > 0"
                ),
            });
        }
        if kurtosis <= skewness * skewness + 1.0 {
            return Err(PolyChaosError::MomentsNotRealizable(format!(
                "kurtosis {kurtosis} must exceed skewness² + 1 = {}",
                skewness * skewness + 1.0
            )));
        }
        let (nodes, weights) = composite_legendre(MAX_ENTROPY_HALF_WIDTH_STD)?;
        let target = Vector4::new(0.0, 1.0, skewness, kurtosis);
        let dual = |lambda: &Vector4<f64>| Dual::at(lambda, &target, &nodes, &weights);
        let not_supported = |why: &str| PolyChaosError::MomentsNotSupported {
            method: METHOD,
            reason: format!("{HEAVY_TAILS}: {why}"),
        };
        let mut lambda = Vector4::new(0.0, -0.5, 0.0, 0.0);
        let mut current = dual(&lambda);
        for _ in 0..200 {
            if current.gradient.amax() < 1e-10 {
                let density = Self {
                    mean,
                    std_dev: variance.sqrt(),
                    lambda: [
                        -current.log_mass,
                        lambda[0],
                        lambda[1],
                        lambda[2],
                        lambda[3],
                    ],
                    half_width_std: MAX_ENTROPY_HALF_WIDTH_STD,
                };
                return density.check_edges();
            }
            let step = current
                .hessian
                .cholesky()
                .map(|c| c.solve(&current.gradient))
                .ok_or_else(|| {
                    not_supported("singular moment covariance in the Newton iteration")
                })?;
            // Backtracking (Armijo) line search on the convex dual.
            let decrease = current.gradient.dot(&step);
            let mut t = 1.0;
            loop {
                let trial = lambda - step * t;
                let next = dual(&trial);
                if next.value.is_finite() && next.value <= current.value - 1e-4 * t * decrease {
                    lambda = trial;
                    current = next;
                    break;
                }
                t *= 0.5;
                if t < 1e-12 {
                    return Err(not_supported("the Newton line search stalled"));
                }
            }
        }
        Err(not_supported("no convergence in 200 Newton steps"))
    }

    /// Density at x (zero outside μ ± 10σ).
    pub fn density(&self, x: f64) -> f64 {
        let z = (x - self.mean) / self.std_dev;
        if z.abs() > self.half_width_std {
            return 0.0;
        }
        self.standardized(z).exp() / self.std_dev
    }

    pub fn curve(&self, x: &[f64]) -> DensityCurve {
        DensityCurve {
            x: x.to_vec(),
            density: x.iter().map(|&v| self.density(v)).collect(),
        }
    }

    fn standardized(&self, z: f64) -> f64 {
        let l = &self.lambda;
        l[0] + z * (l[1] + z * (l[2] + z * (l[3] + z * l[4])))
    }

    fn check_edges(self) -> Result<Self, PolyChaosError> {
        let l = self.half_width_std;
        // Peak of the log-density: max over a fine grid is enough here.
        let peak = (0..=4000)
            .map(|i| self.standardized(-l + 2.0 * l * i as f64 / 4000.0))
            .fold(f64::NEG_INFINITY, f64::max);
        let edge = self.standardized(-l).max(self.standardized(l));
        if edge - peak > MAX_ENTROPY_EDGE_TOLERANCE.ln() {
            return Err(PolyChaosError::MomentsNotSupported {
                method: "maximum-entropy",
                reason: format!(
                    "{HEAVY_TAILS}: mass piles up at ±10σ (λ4 = {:.3e})",
                    self.lambda[4]
                ),
            });
        }
        Ok(self)
    }
}

/// The maximum-entropy dual Γ(λ) = log∫e^{λ·T(z)}dz − λ·m with
/// T(z) = (z, z², z³, z⁴), its gradient E_λ\[T\] − m and Hessian Cov_λ[T].
struct Dual {
    value: f64,
    gradient: Vector4<f64>,
    hessian: Matrix4<f64>,
    log_mass: f64,
}

impl Dual {
    fn at(lambda: &Vector4<f64>, target: &Vector4<f64>, nodes: &[f64], weights: &[f64]) -> Self {
        let features = |z: f64| Vector4::new(z, z * z, z * z * z, z * z * z * z);
        let exponents: Vec<f64> = nodes.iter().map(|&z| lambda.dot(&features(z))).collect();
        // Shift by the largest exponent so that exp never overflows.
        let shift = exponents.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut mass = 0.0;
        let mut first = Vector4::zeros();
        let mut second = Matrix4::zeros();
        for ((&z, &w), e) in nodes.iter().zip(weights).zip(&exponents) {
            let p = w * (e - shift).exp();
            let t = features(z);
            mass += p;
            first += t * p;
            second += t * t.transpose() * p;
        }
        let expectation = first / mass;
        let log_mass = mass.ln() + shift;
        Self {
            value: log_mass - lambda.dot(target),
            gradient: expectation - target,
            hessian: second / mass - expectation * expectation.transpose(),
            log_mass,
        }
    }
}

/// Composite 8-node Gauss–Legendre rule on [−L, L] with 50 panels
/// (weights include the panel Jacobian; they sum to 2L).
fn composite_legendre(half_width: f64) -> Result<(Vec<f64>, Vec<f64>), PolyChaosError> {
    let panel_rule = gauss_rule(Family::Legendre, 8)?;
    let panels = 50;
    let width = 2.0 * half_width / panels as f64;
    let mut nodes = Vec::with_capacity(panels * 8);
    let mut weights = Vec::with_capacity(panels * 8);
    for p in 0..panels {
        let center = -half_width + (p as f64 + 0.5) * width;
        for (&x, &w) in panel_rule.nodes.iter().zip(&panel_rule.weights) {
            nodes.push(center + 0.5 * width * x);
            // The probability weights of U(−1,1) sum to 1; the panel length is `width`.
            weights.push(w * width);
        }
    }
    Ok((nodes, weights))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polychaos::statistics::moments;
    use crate::polychaos::Normalization;

    #[test]
    fn germ_samples_are_reproducible_and_stream_per_sample() {
        let a = sample_germ(Family::Hermite, 100, 7).unwrap();
        let b = sample_germ(Family::Hermite, 100, 7).unwrap();
        assert_eq!(a, b);
        let prefix = sample_germ(Family::Hermite, 10, 7).unwrap();
        assert_eq!(&a[..10], &prefix[..]);
        assert_ne!(a, sample_germ(Family::Hermite, 100, 8).unwrap());
    }

    #[test]
    fn germ_samples_have_the_distribution_moments_within_their_confidence_interval() {
        // Mean of n draws: |x̄ − E ξ| < 4σ_ξ/√n (fails with probability 6e-5).
        let n = 20_000;
        for family in crate::polychaos::family::tests::all_families() {
            let s = sample_germ(family, n, 11).unwrap();
            let m = s.iter().sum::<f64>() / n as f64;
            let half = 4.0 * (family.germ_variance() / n as f64).sqrt();
            assert!((m - family.germ_mean()).abs() < half, "{family:?}: {m}");
        }
    }

    #[test]
    fn kernel_density_of_a_gaussian_surrogate() {
        // x = 1 + 2ξ: N(1, 4). At the mode the estimate has expectation
        // 1/√(2π(σ² + h²)) and standard deviation √(f R(K)/(n h)),
        // R(K) = 1/(2√π); require it within 4 standard deviations.
        let basis = Basis::new(Family::Hermite, 3, Normalization::Monic).unwrap();
        let germ = sample_germ(Family::Hermite, 20_000, 3).unwrap();
        let xs = evaluate_surrogate(&basis, &[1.0, 2.0, 0.0, 0.0], &germ).unwrap();
        let kde = KernelDensity::silverman(&xs).unwrap();
        let expected_h = 0.9 * 2.0 * 20_000f64.powf(-0.2);
        assert!((kde.bandwidth - expected_h).abs() < 0.05 * expected_h);
        let pi = std::f64::consts::PI;
        let h = kde.bandwidth;
        let smoothed_peak = 1.0 / (2.0 * pi * (4.0 + h * h)).sqrt();
        let sd = (smoothed_peak / (2.0 * pi.sqrt()) / (20_000.0 * h)).sqrt();
        let estimate = kde.density(1.0);
        assert!(
            (estimate - smoothed_peak).abs() < 4.0 * sd,
            "{estimate} vs {smoothed_peak} ± {sd}"
        );
        assert!(KernelDensity::silverman(&[2.0, 2.0, 2.0]).is_err());
    }

    #[test]
    fn max_entropy_reproduces_the_uniform_and_gaussian_cases() {
        // Gaussian moments → λ = (−ln√(2π), 0, −1/2, 0, 0).
        let d = MaxEntropyDensity::fit(2.0, 0.25, 0.0, 3.0).unwrap();
        assert!((d.lambda[2] + 0.5).abs() < 1e-8 && d.lambda[4].abs() < 1e-8);
        let g = super::super::GermDistribution::Normal {
            mean: 2.0,
            std_dev: 0.5,
        };
        assert!((d.density(2.3) - g.pdf(2.3)).abs() < 1e-8);
        // Platykurtic, skewed: x = ξ + 0.3ξ² − … a bounded Legendre surrogate.
        let basis = Basis::new(Family::Legendre, 2, Normalization::Monic).unwrap();
        let c = basis.project(|x| x + 0.3 * x * x, 3).unwrap();
        let m = moments(&basis, &c).unwrap();
        let (s, k) = (m.skewness.unwrap(), m.kurtosis.unwrap());
        assert!(k < 3.0);
        let d = MaxEntropyDensity::fit(m.mean, m.variance, s, k).unwrap();
        // Its moments are the targets.
        let rule = gauss_rule(Family::Legendre, 200).unwrap();
        let (lo, hi) = (m.mean - 10.0 * m.std_dev, m.mean + 10.0 * m.std_dev);
        let map = |x: f64| lo + (x + 1.0) * 0.5 * (hi - lo);
        let integral =
            |f: &dyn Fn(f64) -> f64| rule.integrate(|x| f(map(x)) * d.density(map(x))) * (hi - lo);
        assert!((integral(&|_| 1.0) - 1.0).abs() < 1e-8);
        assert!((integral(&|x| x) - m.mean).abs() < 1e-8);
        let z4 = integral(&|x| ((x - m.mean) / m.std_dev).powi(4));
        assert!((z4 - k).abs() < 1e-7);
    }

    #[test]
    fn max_entropy_rejects_unsupported_moments() {
        assert!(matches!(
            MaxEntropyDensity::fit(0.0, 1.0, 1.0, 1.5),
            Err(PolyChaosError::MomentsNotRealizable(_))
        ));
        // Symmetric and leptokurtic: no maxent density on ℝ.
        assert!(matches!(
            MaxEntropyDensity::fit(0.0, 1.0, 0.0, 4.0),
            Err(PolyChaosError::MomentsNotSupported { .. })
        ));
        assert!(MaxEntropyDensity::fit(0.0, 0.0, 0.0, 3.0).is_err());
    }
}
