//! Gaussian building blocks: the standard normal pdf/cdf, box probabilities and
//! truncated (and renormalized) moments in one and two dimensions, and the
//! Gauss–Legendre and Gauss–Hermite rules behind them.
//!
//! One dimension is exact (closed-form recurrence). Two dimensions use a
//! semi-analytic rule: the conditional z2 | z1 is integrated exactly (the 1-D
//! recurrence) and the outer z1 integral by composite 16-point Gauss–Legendre on
//! ±10σ panels of width ≤ σ/2, with extra panel breaks where the conditional
//! mean of z2 meets a bound (the integrand steepens there when |ρ| → 1). This is
//! accurate to ~1e-13 and needs no bivariate-normal CDF (statrs has none).

use super::ProbabilityError;
use crate::polychaos::{gauss_rule, Family};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// Number of Gauss–Legendre nodes per panel of the 2-D rule.
const PANEL_NODES: usize = 16;
/// Half-width, in standard deviations, beyond which the outer integral is cut.
const OUTER_RANGE_SD: f64 = 10.0;

/// φ(z).
pub fn std_normal_pdf(z: f64) -> f64 {
    if z.is_infinite() {
        return 0.0;
    }
    (-0.5 * z * z).exp() / (2.0 * PI).sqrt()
}

/// Φ(z), through erfc so that the lower tail keeps its relative accuracy.
/// libm's erfc (musl port, ≲ 1 ulp) is used: statrs' erfc errs by up to ~5e-11,
/// which the 2-D rule and the crossing-time sums would inherit.
pub fn std_normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z * FRAC_1_SQRT_2)
}

/// P(α < Z < β) for Z ~ N(0, 1), evaluated in the tail it lies in.
pub fn std_normal_interval(alpha: f64, beta: f64) -> f64 {
    if beta <= alpha {
        return 0.0;
    }
    if alpha >= 0.0 {
        std_normal_cdf(-alpha) - std_normal_cdf(-beta)
    } else if beta <= 0.0 {
        std_normal_cdf(beta) - std_normal_cdf(alpha)
    } else {
        1.0 - std_normal_cdf(alpha) - std_normal_cdf(-beta)
    }
}

/// Unnormalized moments E[Y^k 1{lo < Y < hi}], k = 0..=max_order, of
/// Y ~ N(mean, sd²) (exact). T_k of Z = (Y − mean)/sd follow the recurrence
/// T_0 = Φ(β) − Φ(α), T_1 = φ(α) − φ(β), T_k = (k−1)T_{k−2} + α^{k−1}φ(α) − β^{k−1}φ(β);
/// E[Y^k 1] = Σ_r C(k,r) mean^{k−r} sd^r T_r. sd = 0 is a point mass.
pub fn normal_interval_moments(mean: f64, sd: f64, lo: f64, hi: f64, max_order: usize) -> Vec<f64> {
    if sd == 0.0 {
        let inside = lo < mean && mean < hi;
        return (0..=max_order)
            .map(|k| if inside { mean.powi(k as i32) } else { 0.0 })
            .collect();
    }
    let (alpha, beta) = ((lo - mean) / sd, (hi - mean) / sd);
    let edge = |z: f64, k: usize| {
        if z.is_infinite() {
            0.0
        } else {
            z.powi(k as i32) * std_normal_pdf(z)
        }
    };
    let mut t = vec![0.0; max_order + 1];
    t[0] = std_normal_interval(alpha, beta);
    if max_order >= 1 {
        t[1] = edge(alpha, 0) - edge(beta, 0);
    }
    for k in 2..=max_order {
        t[k] = (k - 1) as f64 * t[k - 2] + edge(alpha, k - 1) - edge(beta, k - 1);
    }
    (0..=max_order)
        .map(|k| {
            (0..=k)
                .map(|r| binomial(k, r) * mean.powi((k - r) as i32) * sd.powi(r as i32) * t[r])
                .sum()
        })
        .collect()
}

/// A truncated and renormalized 1-D normal distribution (Fig 7-12).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TruncatedNormal {
    /// P(lo < Y < hi) of the untruncated distribution.
    pub probability: f64,
    /// E[Y^k | lo < Y < hi], k = 0..=max_order.
    pub raw_moments: Vec<f64>,
    pub mean: f64,
    pub variance: f64,
}

/// Truncation of N(mean, sd²) to (lo, hi), renormalized to integrate to one.
pub fn truncated_normal(
    mean: f64,
    sd: f64,
    lo: f64,
    hi: f64,
    max_order: usize,
) -> Result<TruncatedNormal, ProbabilityError> {
    let m = normal_interval_moments(mean, sd, lo, hi, max_order.max(2));
    if m[0].is_nan() || m[0] <= 0.0 {
        return Err(ProbabilityError::NegligibleEvent { probability: m[0] });
    }
    let raw: Vec<f64> = m.iter().map(|v| v / m[0]).collect();
    // Variance from the centred recurrence would be more accurate far in a tail;
    // E[Y²] − E[Y]² is adequate for the standardized use made of it here.
    let mean_t = raw[1];
    Ok(TruncatedNormal {
        probability: m[0],
        variance: (raw[2] - mean_t * mean_t).max(0.0),
        mean: mean_t,
        raw_moments: raw[..=max_order].to_vec(),
    })
}

/// Moments E[z1^a z2^b 1{box}] (a, b = 0..=max_order, so the table is square)
/// of (z1, z2) ~ N(mean, cov) over the box [lo1, hi1] × [lo2, hi2] (bounds may
/// be infinite). See the module doc for the rule.
pub fn bivariate_box_moments(
    mean: [f64; 2],
    cov: [[f64; 2]; 2],
    lo: [f64; 2],
    hi: [f64; 2],
    max_order: usize,
) -> Vec<Vec<f64>> {
    let mut table = vec![vec![0.0; max_order + 1]; max_order + 1];
    let s1 = cov[0][0].max(0.0).sqrt();
    if s1 == 0.0 {
        let inner =
            normal_interval_moments(mean[1], cov[1][1].max(0.0).sqrt(), lo[1], hi[1], max_order);
        let outer = normal_interval_moments(mean[0], 0.0, lo[0], hi[0], max_order);
        for a in 0..=max_order {
            for b in 0..=max_order {
                table[a][b] = outer[a] * inner[b];
            }
        }
        return table;
    }
    let beta = cov[0][1] / cov[0][0];
    let tau = (cov[1][1] - beta * cov[0][1]).max(0.0).sqrt();
    let from = lo[0].max(mean[0] - OUTER_RANGE_SD * s1);
    let to = hi[0].min(mean[0] + OUTER_RANGE_SD * s1);
    if to.is_nan() || from.is_nan() || to <= from {
        return table;
    }
    let mut breaks = vec![from, to];
    if beta != 0.0 {
        let width = tau / beta.abs();
        // Geometrically graded breaks around the z1 where the conditional mean
        // of z2 meets a bound: the inner integral varies on the scale τ/|β| there.
        // With τ = 0 (z2 a function of z1) it is a step at that z1: no grading.
        for bound in [lo[1], hi[1]].into_iter().filter(|b| b.is_finite()) {
            let z1 = mean[0] + (bound - mean[1]) / beta;
            breaks.push(z1);
            let mut offset = 0.5 * width;
            while offset > 0.0 && offset < s1 {
                breaks.push(z1 - offset);
                breaks.push(z1 + offset);
                offset *= 2.0;
            }
        }
    }
    breaks.retain(|b| *b >= from && *b <= to);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    // The panel rule is the same for every call (computed once).
    static PANEL_RULE: std::sync::OnceLock<(Vec<f64>, Vec<f64>)> = std::sync::OnceLock::new();
    let (nodes, weights) = PANEL_RULE.get_or_init(|| gauss_legendre(PANEL_NODES));
    let max_width = 0.5 * s1;
    for seg in breaks.windows(2) {
        let n_panels = ((seg[1] - seg[0]) / max_width).ceil().max(1.0) as usize;
        let h = (seg[1] - seg[0]) / n_panels as f64;
        for panel in 0..n_panels {
            let left = seg[0] + panel as f64 * h;
            for (x, w) in nodes.iter().zip(weights) {
                let z1 = left + 0.5 * h * (x + 1.0);
                let weight = 0.5 * h * w * std_normal_pdf((z1 - mean[0]) / s1) / s1;
                let inner = normal_interval_moments(
                    mean[1] + beta * (z1 - mean[0]),
                    tau,
                    lo[1],
                    hi[1],
                    max_order,
                );
                let mut z1_pow = weight;
                for row in table.iter_mut() {
                    for (cell, m) in row.iter_mut().zip(&inner) {
                        *cell += z1_pow * m;
                    }
                    z1_pow *= z1;
                }
            }
        }
    }
    table
}

/// Binomial coefficient C(n, k) as f64.
pub fn binomial(n: usize, k: usize) -> f64 {
    if k > n {
        return 0.0;
    }
    (0..k.min(n - k)).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

/// E[Z^k] for Z ~ N(0, sd²): (k−1)!!·sd^k for even k, 0 for odd k.
pub fn centred_normal_moment(sd: f64, k: usize) -> f64 {
    if k % 2 == 1 {
        return 0.0;
    }
    (1..k).step_by(2).fold(1.0, |acc, j| acc * j as f64) * sd.powi(k as i32)
}

/// n-point Gauss–Legendre rule on [−1, 1] (Newton iteration on P_n from the
/// Chebyshev guesses; nodes ascending).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pn1 = if n == 0 { 0.0 } else { p0 };
            dp = n as f64 * (x * pn - pn1) / (x * x - 1.0);
            let step = pn / dp;
            x -= step;
            if step.abs() < 1e-16 {
                break;
            }
        }
        nodes[n - 1 - i] = x;
        weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    (nodes, weights)
}

/// n-point Gauss–Hermite rule for the standard normal weight (probabilists'):
/// Σ w_i f(x_i) ≈ E[f(ξ)], exact for polynomials of degree ≤ 2n − 1, as
/// (nodes, weights). The one Hermite rule of the project: the polynomial-chaos
/// quadrature [`gauss_rule`] of [`Family::Hermite`] (Golub–Welsch with
/// Christoffel weights, accurate to the last bits in the tails too).
pub fn gauss_hermite(n: usize) -> (Vec<f64>, Vec<f64>) {
    let rule = gauss_rule(Family::Hermite, n.max(1)).expect("the Hermite family is valid");
    (rule.nodes, rule.weights)
}
