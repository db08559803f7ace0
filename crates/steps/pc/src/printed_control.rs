//! Printed-model controls of Section 6.5: the computations of Tables 6-1…6-4
//! done on the printed Eq 6-40 instead of the chain's. Set beside the chain's
//! result, they tell "our Eq 6-40 drifts" apart from "the printed table does
//! not follow from the printed model".
//!
//! - The parameterized columns: the short-period and phugoid modes of the
//!   printed Eq 6-40 at Ĩ = 0, relative to θ.
//! - The intensities of the expanded columns: for a model linear in Ĩ every
//!   expanded mode is a parametric mode at one intensity, and |q/θ| = |λ| is
//!   its modal frequency, so the printed |q/θ| of a mode fixes, through the
//!   printed Eq 6-40, the intensity it represents.

use crate::pc_expand::shape;
use mavpc_numerics::linsys::{eigen, Matrix, Mode};
use mavpc_published::PublishedEntry;
use mavpc_report::assess::printed_matrix;

/// The longitudinal states in the order [`shape`] reads them.
const STATES: [&str; 4] = ["u", "w", "q", "theta"];

/// Eq 6-40's A0 and A1 as printed (`eq_6_40`), states ordered u, w, q, θ.
pub fn printed_eq_6_40(entry: &PublishedEntry) -> Option<[Matrix; 2]> {
    let n = entry.states.len();
    let order: Vec<usize> = STATES
        .iter()
        .map(|s| entry.states.iter().position(|x| x == s))
        .collect::<Option<_>>()?;
    let matrix = |symbol: &str| {
        let cells = printed_matrix(entry, symbol, (n, n), |_, _, t| Some(t.to_owned()))?;
        Some(Matrix::from_fn(4, 4, |i, j| {
            cells[order[i]][order[j]].value
        }))
    };
    Some([matrix("A0")?, matrix("A1")?])
}

/// The short-period and phugoid modes of `a` (Im λ > 0), in the order of
/// [`crate::modes::CLUSTER_NAMES`] (decreasing |λ|); None unless `a` has exactly two
/// oscillatory pairs.
fn oscillatory_modes(a: &Matrix) -> Option<[Mode; 2]> {
    let mut modes: Vec<Mode> = eigen(a)
        .ok()?
        .into_iter()
        .filter(|m| m.eigenvalue.im > 1e-9 * m.eigenvalue.norm())
        .collect();
    modes.sort_by(|x, y| y.eigenvalue.norm().total_cmp(&x.eigenvalue.norm()));
    let [short_period, phugoid]: [Mode; 2] = modes.try_into().ok()?;
    Some([short_period, phugoid])
}

/// Magnitude and phase lead (deg) of u, α = w/U0 and q relative to θ, as in
/// Tables 6-1…6-4, of each cluster's mode of `a0` (the model at Ĩ = 0):
/// `[cluster][state]`.
pub fn parameterized_shapes(a0: &Matrix, u0_m_s: f64) -> Option<[[(f64, f64); 3]; 2]> {
    let modes = oscillatory_modes(a0)?;
    Some(modes.map(|m| shape([0, 1, 2, 3].map(|i| m.vector[i]), u0_m_s)))
}

/// The modal frequency |λ| of `cluster` of A0 + Ĩ·A1.
fn frequency(model: &[Matrix; 2], cluster: usize, deviation: f64) -> Option<f64> {
    let a = &model[0] + &model[1] * deviation;
    oscillatory_modes(&a).map(|m| m[cluster].eigenvalue.norm())
}

/// The deviation Ĩ (%) at which mode `cluster` of A0 + Ĩ·A1 (`model`) has
/// modal frequency `target`: the first crossing on a 0.05 % grid from
/// `from_pct` up to where the cluster stops oscillating (at most 20 % on),
/// refined by bisection. None if |λ| never crosses `target`.
pub fn deviation_with_frequency(
    model: &[Matrix; 2],
    cluster: usize,
    target: f64,
    from_pct: f64,
) -> Option<f64> {
    let residual = |x: f64| frequency(model, cluster, x).map(|f| f - target);
    let step = 0.05;
    let (mut lo, mut f_lo) = (from_pct, residual(from_pct)?);
    for k in 1..=400 {
        let hi = from_pct + step * k as f64;
        let f_hi = residual(hi)?;
        if f_lo * f_hi <= 0.0 {
            return Some(bisect(residual, (lo, f_lo), hi));
        }
        (lo, f_lo) = (hi, f_hi);
    }
    None
}

/// The root of `residual` in [lo, hi], given its value `f_lo` at `lo` and a
/// sign change over the interval.
fn bisect(residual: impl Fn(f64) -> Option<f64>, (mut lo, f_lo): (f64, f64), mut hi: f64) -> f64 {
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        match residual(mid) {
            Some(f) if f * f_lo > 0.0 => lo = mid,
            _ => hi = mid,
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modes::{PHUGOID, SHORT_PERIOD};
    use mavpc_published::PublishedDocument;

    fn eq_6_40() -> [Matrix; 2] {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../../data/published/roberts2012_ch6.yaml"),
        )
        .unwrap();
        let doc = PublishedDocument::from_yaml_str(&text).unwrap();
        let entry = doc.entries.iter().find(|e| e.id == "eq_6_40").unwrap();
        printed_eq_6_40(entry).unwrap()
    }

    /// The printed Eq 6-40 gives short-period u/θ 2.4264 (printed 2.427),
    /// α/θ 0.98943 (0.9891) and a phugoid α phase of 8.69° (8.655°).
    #[test]
    fn the_printed_model_gives_the_review_numbers() {
        let [sp, ph] = parameterized_shapes(&eq_6_40()[0], 13.0).unwrap();
        assert!((sp[0].0 - 2.4264).abs() < 1e-4, "{sp:?}");
        assert!((sp[1].0 - 0.98943).abs() < 1e-5, "{sp:?}");
        assert!((ph[1].1 - 8.69).abs() < 0.01, "{ph:?}");
        // q/θ is λ itself: its magnitude is the modal frequency.
        assert!((sp[2].0 - 14.713).abs() < 1e-3, "{sp:?}");
    }

    #[test]
    fn inverting_a_frequency_returns_the_deviation_that_gave_it() {
        let model = eq_6_40();
        for (cluster, deviation) in [(SHORT_PERIOD, 2.0), (PHUGOID, 4.5)] {
            let f = frequency(&model, cluster, deviation).unwrap();
            let back = deviation_with_frequency(&model, cluster, f, -3.5).unwrap();
            assert!((back - deviation).abs() < 1e-9, "{cluster}: {back}");
        }
        assert!(deviation_with_frequency(&model, SHORT_PERIOD, 1e3, -3.5).is_none());
    }
}
