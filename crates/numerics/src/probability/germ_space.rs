//! Germ-space evaluation of a path's event tree (beyond the dissertation).
//!
//! With a single Gaussian germ ξ ~ N(0, 1) the PC surrogate path is a
//! deterministic function of ξ, so each event ("y and φ in bounds where the
//! path first crosses x_POI") is a set of germ values and the outcome of all m
//! events, a bitmask, is piecewise constant in ξ. Finding the ξ where the mask
//! changes (a scan, then bisection to a tolerance) splits the real line into
//! intervals; the Gaussian measure of the intervals of each mask is the atom
//! P(exactly these events). Every marginal, conditional and success
//! probability is a sum of atoms, so the tree is coherent by construction
//! (atoms ≥ 0, summing to 1) and exact for the PC model up to the bisection
//! tolerance, without reconstruction, re-simulation or sampling.

use super::normal::std_normal_cdf;
use super::path::{SuccessCriterion, TotalProbabilityCheck};
use super::ProbabilityError;
use serde::{Deserialize, Serialize};

/// How the mask changes are located.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GermSpaceOptions {
    /// The scan covers ξ ∈ [−germ_range, germ_range]; beyond it each tail gets
    /// the mask of the scan's end (the tails hold 2Φ(−germ_range) of mass).
    pub germ_range: f64,
    /// Equally spaced scan points; a change of the mask is found whenever two
    /// neighbouring points differ (an interval narrower than the spacing
    /// that starts and ends between two points would be missed).
    pub scan_points: usize,
    /// Width in ξ at which a bisection stops.
    pub tolerance: f64,
}

impl Default for GermSpaceOptions {
    fn default() -> Self {
        Self {
            germ_range: 8.5,
            scan_points: 4001,
            tolerance: 1e-10,
        }
    }
}

/// A maximal germ interval with one outcome of every event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GermInterval {
    /// ξ bounds; None where the interval is unbounded (the ends of the line).
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    /// Bit k set: event k occurs for every ξ of the interval.
    pub mask: u32,
    /// Its Gaussian measure Φ(upper) − Φ(lower).
    pub probability: f64,
}

/// The tree of one mission as Gaussian measures of germ intervals.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GermSpaceProbabilities {
    pub events: Vec<String>,
    pub intervals: Vec<GermInterval>,
    /// P(exactly the events of mask) for every mask of 2^m.
    pub atoms: Vec<f64>,
    /// Outcome evaluations spent (scan plus bisection).
    pub evaluations: usize,
}

/// Splits the germ line into intervals of constant `mask_at(ξ)` and measures
/// them (see the module documentation).
pub fn germ_space_probabilities(
    events: &[String],
    options: &GermSpaceOptions,
    mask_at: impl Fn(f64) -> u32,
) -> Result<GermSpaceProbabilities, ProbabilityError> {
    let m = events.len();
    if m > 16 {
        return Err(ProbabilityError::Region(format!(
            "{m} events: at most 16 supported"
        )));
    }
    let GermSpaceOptions {
        germ_range,
        scan_points,
        tolerance,
    } = *options;
    if !(germ_range > 0.0 && scan_points >= 2 && tolerance > 0.0) {
        return Err(ProbabilityError::Region(format!(
            "germ-space options {options:?}: expected germ_range > 0, scan_points ≥ 2, tolerance > 0"
        )));
    }
    let h = 2.0 * germ_range / (scan_points - 1) as f64;
    let mut evaluations = scan_points;
    let scan: Vec<(f64, u32)> = (0..scan_points)
        .map(|i| {
            let xi = -germ_range + i as f64 * h;
            (xi, mask_at(xi))
        })
        .collect();
    // (ξ of the change, mask to its right)
    let mut changes: Vec<(f64, u32)> = Vec::new();
    for pair in scan.windows(2) {
        let [(a, ma), (b, mb)] = [pair[0], pair[1]];
        if ma != mb {
            bisect(
                &mask_at,
                (a, ma),
                (b, mb),
                tolerance,
                &mut changes,
                &mut evaluations,
            );
        }
    }
    let mut bounds = vec![(None, scan[0].1)];
    bounds.extend(changes.into_iter().map(|(xi, mask)| (Some(xi), mask)));
    let cdf = |xi: Option<f64>, unbounded: f64| std_normal_cdf(xi.unwrap_or(unbounded));
    let intervals: Vec<GermInterval> = bounds
        .iter()
        .enumerate()
        .map(|(i, &(lower, mask))| {
            let upper = bounds.get(i + 1).and_then(|b| b.0);
            GermInterval {
                lower,
                upper,
                mask,
                probability: cdf(upper, f64::INFINITY) - cdf(lower, f64::NEG_INFINITY),
            }
        })
        .collect();
    let mut atoms = vec![0.0; 1 << m];
    for g in &intervals {
        atoms[g.mask as usize] += g.probability;
    }
    Ok(GermSpaceProbabilities {
        events: events.to_vec(),
        intervals,
        atoms,
        evaluations,
    })
}

/// Every change of the mask in (a, b), located to `tolerance`, in increasing ξ.
fn bisect(
    mask_at: &impl Fn(f64) -> u32,
    (a, ma): (f64, u32),
    (b, mb): (f64, u32),
    tolerance: f64,
    changes: &mut Vec<(f64, u32)>,
    evaluations: &mut usize,
) {
    if b - a <= tolerance {
        changes.push((0.5 * (a + b), mb));
        return;
    }
    let mid = 0.5 * (a + b);
    let mm = mask_at(mid);
    *evaluations += 1;
    if mm != ma {
        bisect(mask_at, (a, ma), (mid, mm), tolerance, changes, evaluations);
    }
    if mm != mb {
        bisect(mask_at, (mid, mm), (b, mb), tolerance, changes, evaluations);
    }
}

impl GermSpaceProbabilities {
    fn index_of(&self, name: &str) -> Option<usize> {
        self.events.iter().position(|e| e == name)
    }

    /// Σ of the atoms whose mask `keep` selects.
    fn mass(&self, keep: impl Fn(usize) -> bool) -> f64 {
        self.atoms
            .iter()
            .enumerate()
            .filter(|(mask, _)| keep(*mask))
            .map(|(_, p)| p)
            .sum()
    }

    /// P(∩ set) by event indices.
    pub fn intersection(&self, set: &[usize]) -> f64 {
        let s: usize = set.iter().map(|k| 1usize << k).sum();
        self.mass(|mask| mask & s == s)
    }

    /// P(E_event | ∩ given); None where P(∩ given) = 0.
    pub fn conditional(&self, event: usize, given: &[usize]) -> Option<f64> {
        let denominator = self.intersection(given);
        let mut joint = given.to_vec();
        joint.push(event);
        (denominator > 0.0).then(|| self.intersection(&joint) / denominator)
    }

    /// P(all `required` and none of `forbidden`): a sum of atoms (Eq 7-15,
    /// 7-16, 8-11…8-13 evaluated exactly). A required event that is not
    /// among the events makes it 0; a forbidden one is ignored (screened out).
    pub fn success_probability(&self, criterion: &SuccessCriterion) -> f64 {
        let Some(required) = criterion
            .required
            .iter()
            .map(|n| self.index_of(n).map(|k| 1usize << k))
            .sum::<Option<usize>>()
        else {
            return 0.0;
        };
        let forbidden: usize = criterion
            .forbidden
            .iter()
            .filter_map(|n| self.index_of(n).map(|k| 1usize << k))
            .sum();
        self.mass(|mask| mask & required == required && mask & forbidden == 0)
    }

    /// The law-of-total-probability check (the atoms themselves).
    pub fn total_probability_check(&self) -> TotalProbabilityCheck {
        TotalProbabilityCheck {
            atom_sum: self.atoms.iter().sum(),
            min_atom: self.atoms.iter().copied().fold(f64::INFINITY, f64::min),
            negative_mass: self.atoms.iter().filter(|a| **a < 0.0).sum(),
        }
    }
}
