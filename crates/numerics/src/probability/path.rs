//! Algorithm 7.2 (stochastic path evaluation): screening, positions of
//! interest, and the full conditional-probability tree with mission success
//! (Eq 7-13…7-16, 8-11…8-13).
//!
//! The algorithm is expressed over moment trajectories and a re-simulation
//! callback, so any simulator can feed it: the PC expanded system (as in the
//! dissertation), exact Gaussian propagation, or collocation.
//!
//! Tree: for events E_1..E_m ordered by their POI along the path, node C (a
//! set of events, the conditioning history) holds P(E_k | C) for every k after
//! C's last event. Its child C ∪ {k} is simulated from the state conditioned at
//! POI_k on E_k ("Project joint pdf segments onto φi's to produce conditional
//! initial conditions; Simulate PPC under new initial conditions"). Any
//! intersection then follows from the chain rule, e.g.
//! P(NF3 ∩ NF2 ∩ NF1) = P(NF3 | NF2 ∩ NF1)·P(NF2 | NF1)·P(NF1).

use super::conditioning::{Bound, ConditionedState, Region};
use super::crossing::{CrossingOptions, PoiDistribution};
use super::reconstruction::{MomentTrajectory, Reconstruction};
use super::ProbabilityError;
use serde::{Deserialize, Serialize};

/// What passing through a zone means for the mission.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ZoneKind {
    /// Obstacle: the mission fails if the path crosses it (NF_i).
    NoFly,
    /// Desired final position (RFP).
    FinalPosition,
    /// Sensing target: y and roll must lie in bounds over it (S_i).
    SensingTarget,
}

impl ZoneKind {
    /// The zone's name in the dissertation's words (table rows, legends).
    pub fn name(self) -> &'static str {
        match self {
            ZoneKind::NoFly => "no-fly zone",
            ZoneKind::FinalPosition => "final position",
            ZoneKind::SensingTarget => "sensing target",
        }
    }
}

/// A zone of interest (Section 7.2) in the earth frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Zone {
    pub name: String,
    pub kind: ZoneKind,
    pub x_range_m: [f64; 2],
    pub y_range_m: [f64; 2],
    /// Roll bounds, for sensing targets (±0.2 rad in Section 8.4).
    #[serde(default)]
    pub roll_range_rad: Option<[f64; 2]>,
}

/// Names of the path variables in the moment trajectories.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathVariables {
    pub x: String,
    pub y: String,
    pub roll: String,
}

impl Zone {
    /// The region g(x) must lie in at the POI: y in range, and roll for targets.
    pub fn region(&self, vars: &PathVariables) -> Region {
        let mut bounds = vec![Bound {
            variable: vars.y.clone(),
            lo: self.y_range_m[0],
            hi: self.y_range_m[1],
        }];
        if let Some([lo, hi]) = self.roll_range_rad {
            bounds.push(Bound {
                variable: vars.roll.clone(),
                lo,
                hi,
            });
        }
        Region::single(bounds)
    }
}

/// Screening settings (the "user set threshold" of Section 8.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScreeningOptions {
    /// Half-width, in σ, of the mean ± kσ envelope a zone must touch.
    pub envelope_sigma: f64,
    /// Smallest P(zone | x = x_POI) for a zone to be kept.
    pub probability_threshold: f64,
    /// Candidate x positions (evenly spaced over the zone's x range) searched for the POI.
    pub poi_candidates: usize,
}

/// Settings of Algorithm 7.2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathOptions {
    pub reconstruction: Reconstruction,
    pub screening: ScreeningOptions,
    /// Moments of the conditioned state handed to the re-simulation (Eq 7-20: 4 for order 3).
    pub matched_moments: usize,
    /// Conditioning events less likely than this are not re-simulated; the
    /// conditionals below them are reported as not computed (counted as 0).
    pub min_conditioning_probability: f64,
    /// Crossing-time components lighter than this are dropped.
    pub min_component_weight: f64,
    /// See [`CrossingOptions::max_step_sd`] (None: Eq 7-19 on the simulation grid).
    pub max_crossing_step_sd: Option<f64>,
}

impl PathOptions {
    pub fn crossing(&self) -> CrossingOptions {
        CrossingOptions {
            reconstruction: self.reconstruction,
            min_component_weight: self.min_component_weight,
            max_step_sd: self.max_crossing_step_sd,
        }
    }
}

/// Screening result for one zone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScreenedZone {
    pub name: String,
    /// The mean ± kσ envelope of (x, y[, roll]) meets the zone at some time.
    pub envelope_conflict: bool,
    /// x positions searched and P(zone | x) at each (empty if the envelope missed).
    pub candidate_x_m: Vec<f64>,
    pub candidate_probability: Vec<f64>,
    /// The candidate with the largest probability (Section 7.2's POI).
    pub poi_x_m: Option<f64>,
    pub probability_at_poi: f64,
    /// Kept for the tree: envelope conflict and probability ≥ threshold.
    pub kept: bool,
}

/// Screens every zone against `trajectory` and finds its POI.
pub fn screen_zones(
    trajectory: &MomentTrajectory,
    vars: &PathVariables,
    zones: &[Zone],
    options: &PathOptions,
) -> Result<Vec<ScreenedZone>, ProbabilityError> {
    let (ix, iy) = (trajectory.index_of(&vars.x)?, trajectory.index_of(&vars.y)?);
    // The roll variable is needed only for zones with roll bounds.
    let ir = trajectory.index_of(&vars.roll);
    let n = options.screening.poi_candidates;
    if n < 1 {
        return Err(ProbabilityError::Region(
            "poi_candidates must be ≥ 1".into(),
        ));
    }
    zones
        .iter()
        .map(|zone| {
            let k = options.screening.envelope_sigma;
            let touches = |j: usize, range: [f64; 2], t: usize| {
                let s = trajectory.covariances[t][(j, j)].max(0.0).sqrt();
                let m = trajectory.means[t][j];
                m + k * s >= range[0] && m - k * s <= range[1]
            };
            let roll = match (zone.roll_range_rad, &ir) {
                (Some(r), Ok(j)) => Some((*j, r)),
                (Some(_), Err(_)) => {
                    return Err(ProbabilityError::UnknownVariable(vars.roll.clone()))
                }
                (None, _) => None,
            };
            let envelope_conflict = (0..trajectory.times_s.len()).any(|t| {
                touches(ix, zone.x_range_m, t)
                    && touches(iy, zone.y_range_m, t)
                    && roll.is_none_or(|(j, r)| touches(j, r, t))
            });
            let mut screened = ScreenedZone {
                name: zone.name.clone(),
                envelope_conflict,
                candidate_x_m: Vec::new(),
                candidate_probability: Vec::new(),
                poi_x_m: None,
                probability_at_poi: 0.0,
                kept: false,
            };
            if !envelope_conflict {
                return Ok(screened);
            }
            // P(zone | x) needs only x and the bounded variables: reconstruct
            // just those (the marginal of the joint reconstruction).
            let region = zone.region(vars);
            let mut names = vec![vars.x.as_str(), vars.y.as_str()];
            if zone.roll_range_rad.is_some() {
                names.push(vars.roll.as_str());
            }
            let marginal = trajectory.select(&names)?;
            for c in 0..n {
                let f = if n == 1 {
                    0.5
                } else {
                    c as f64 / (n - 1) as f64
                };
                let x = zone.x_range_m[0] + f * (zone.x_range_m[1] - zone.x_range_m[0]);
                let p = probability_at(&marginal, 0, x, &region, options)?;
                screened.candidate_x_m.push(x);
                screened.candidate_probability.push(p);
                if p > screened.probability_at_poi || screened.poi_x_m.is_none() {
                    screened.probability_at_poi = p;
                    screened.poi_x_m = Some(x);
                }
            }
            screened.kept = screened.probability_at_poi >= options.screening.probability_threshold;
            Ok(screened)
        })
        .collect()
}

/// P(region | x = x_poi), zero if the path never reaches x_poi.
fn probability_at(
    trajectory: &MomentTrajectory,
    ix: usize,
    x_poi: f64,
    region: &Region,
    options: &PathOptions,
) -> Result<f64, ProbabilityError> {
    match PoiDistribution::new(trajectory, ix, x_poi, &options.crossing()) {
        Ok(poi) => poi.region_probability(region, &trajectory.variables),
        Err(ProbabilityError::NeverCrosses { .. }) => Ok(0.0),
        Err(e) => Err(e),
    }
}

/// An event of the tree: a kept zone at its POI.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathEvent {
    pub name: String,
    pub kind: ZoneKind,
    pub poi_x_m: f64,
    pub region: Region,
}

/// Events from the kept zones, ordered along the path.
pub fn events_from_screening(
    zones: &[Zone],
    screened: &[ScreenedZone],
    vars: &PathVariables,
) -> Vec<PathEvent> {
    let mut events: Vec<PathEvent> = zones
        .iter()
        .zip(screened)
        .filter(|(_, s)| s.kept)
        .filter_map(|(z, s)| {
            s.poi_x_m.map(|x| PathEvent {
                name: z.name.clone(),
                kind: z.kind,
                poi_x_m: x,
                region: z.region(vars),
            })
        })
        .collect();
    events.sort_by(|a, b| a.poi_x_m.total_cmp(&b.poi_x_m));
    events
}

/// One node of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TreeNode {
    /// Conditioning events (indices into `events`, increasing).
    pub given: Vec<usize>,
    /// P(E_k | given) for k after the last given event (None before it).
    pub conditional: Vec<Option<f64>>,
    /// The conditioned state the node's trajectory was simulated from (None at the root).
    pub initial_state: Option<ConditionedState>,
}

/// The conditional-probability tree of Algorithm 7.2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbabilityTree {
    pub events: Vec<PathEvent>,
    pub nodes: Vec<TreeNode>,
    pub reconstruction: Reconstruction,
    pub matched_moments: usize,
    /// Conditioning events skipped as below `min_conditioning_probability`:
    /// (given set including the event, its conditional probability).
    pub unexpanded: Vec<(Vec<usize>, f64)>,
}

/// A mission success criterion: all `required` events and none of `forbidden`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuccessCriterion {
    pub required: Vec<String>,
    #[serde(default)]
    pub forbidden: Vec<String>,
}

/// One line of Table 8-1/8-2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    /// e.g. "P(NF3 | NF2 ∩ NF1)".
    pub label: String,
    pub event: String,
    pub given: Vec<String>,
    /// None when the conditioning event was below the threshold (printed 0 in the dissertation).
    pub probability: Option<f64>,
}

/// Law-of-total-probability check over the 2^m atoms "exactly these events".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TotalProbabilityCheck {
    /// Σ of all atoms (1 up to round-off whenever the tree is complete).
    pub atom_sum: f64,
    /// Smallest atom: negative values expose conditionals that no joint
    /// distribution could produce (the reconstruction's inconsistency).
    pub min_atom: f64,
    /// Σ of the negative atoms.
    pub negative_mass: f64,
}

/// Runs the tree from `root`. `resimulate(state, given)` must return the
/// moment trajectory of the system started at `state.restart_time_s` from the
/// conditioned state (for the PC system: coefficients by Eq 7-20).
pub fn evaluate_tree<F>(
    root: &MomentTrajectory,
    events: Vec<PathEvent>,
    x_variable: &str,
    options: &PathOptions,
    mut resimulate: F,
) -> Result<ProbabilityTree, ProbabilityError>
where
    F: FnMut(&ConditionedState, &[usize]) -> Result<MomentTrajectory, String>,
{
    let mut tree = ProbabilityTree {
        events,
        nodes: Vec::new(),
        reconstruction: options.reconstruction,
        matched_moments: options.matched_moments,
        unexpanded: Vec::new(),
    };
    let mut stack = vec![(Vec::new(), root.clone(), None)];
    while let Some((given, trajectory, initial_state)) = stack.pop() {
        let node = expand_node(
            &mut tree,
            &given,
            &trajectory,
            x_variable,
            options,
            &mut resimulate,
            &mut stack,
        )?;
        tree.nodes.push(TreeNode {
            given,
            conditional: node,
            initial_state,
        });
    }
    tree.nodes.sort_by(|a, b| {
        a.given
            .len()
            .cmp(&b.given.len())
            .then(a.given.cmp(&b.given))
    });
    Ok(tree)
}

type Pending = Vec<(Vec<usize>, MomentTrajectory, Option<ConditionedState>)>;

fn expand_node<F>(
    tree: &mut ProbabilityTree,
    given: &[usize],
    trajectory: &MomentTrajectory,
    x_variable: &str,
    options: &PathOptions,
    resimulate: &mut F,
    stack: &mut Pending,
) -> Result<Vec<Option<f64>>, ProbabilityError>
where
    F: FnMut(&ConditionedState, &[usize]) -> Result<MomentTrajectory, String>,
{
    let m = tree.events.len();
    let first = given.last().map_or(0, |l| l + 1);
    let ix = trajectory.index_of(x_variable)?;
    let mut conditional = vec![None; m];
    for (k, slot) in conditional.iter_mut().enumerate().skip(first) {
        let event = &tree.events[k];
        let poi = match PoiDistribution::new(trajectory, ix, event.poi_x_m, &options.crossing()) {
            Ok(p) => p,
            Err(ProbabilityError::NeverCrosses { .. }) => {
                *slot = Some(0.0);
                continue;
            }
            Err(e) => return Err(e),
        };
        let p = poi.region_probability(&event.region, &trajectory.variables)?;
        *slot = Some(p);
        if k + 1 == m {
            continue;
        }
        let mut child: Vec<usize> = given.to_vec();
        child.push(k);
        if p <= options.min_conditioning_probability {
            tree.unexpanded.push((child, p));
            continue;
        }
        let state = poi.condition(
            &event.region,
            &trajectory.variables,
            options.matched_moments,
            options.min_conditioning_probability,
        )?;
        let next = resimulate(&state, &child).map_err(ProbabilityError::Resimulation)?;
        next.validate()?;
        stack.push((child, next, Some(state)));
    }
    Ok(conditional)
}

impl ProbabilityTree {
    fn node(&self, given: &[usize]) -> Option<&TreeNode> {
        self.nodes.iter().find(|n| n.given == given)
    }

    fn index_of(&self, name: &str) -> Option<usize> {
        self.events.iter().position(|e| e.name == name)
    }

    /// P(E_event | ∩ given) by event indices; None if not computed.
    pub fn conditional(&self, event: usize, given: &[usize]) -> Option<f64> {
        self.node(given)
            .and_then(|n| n.conditional.get(event).copied().flatten())
    }

    /// P(∩ set) by the chain rule along the path order; conditionals that were
    /// not computed (below the conditioning threshold) count as 0.
    pub fn intersection(&self, set: &[usize]) -> f64 {
        let mut sorted = set.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        let mut p = 1.0;
        for i in 0..sorted.len() {
            p *= self.conditional(sorted[i], &sorted[..i]).unwrap_or(0.0);
        }
        p
    }

    /// P(success): inclusion–exclusion over the forbidden events,
    /// Σ_{S ⊆ F} (−1)^{|S|} P(∩R ∩ ∩S) (Eq 7-15, 7-16, 8-11; Eq 8-12/8-13 for F = ∅).
    /// A required event that screening removed makes the probability 0; a
    /// forbidden one is ignored (its probability was below the threshold).
    pub fn success_probability(&self, criterion: &SuccessCriterion) -> f64 {
        let Some(required) = criterion
            .required
            .iter()
            .map(|n| self.index_of(n))
            .collect::<Option<Vec<usize>>>()
        else {
            return 0.0;
        };
        let forbidden: Vec<usize> = criterion
            .forbidden
            .iter()
            .filter_map(|n| self.index_of(n))
            .collect();
        (0..1usize << forbidden.len())
            .map(|mask| {
                let mut set = required.clone();
                set.extend(
                    (0..forbidden.len())
                        .filter(|b| mask >> b & 1 == 1)
                        .map(|b| forbidden[b]),
                );
                let sign = if mask.count_ones() % 2 == 0 {
                    1.0
                } else {
                    -1.0
                };
                sign * self.intersection(&set)
            })
            .sum()
    }

    /// Atoms P(exactly A) of the tree's conditionals (see [`chain_rule_atoms`]).
    pub fn total_probability_check(&self) -> TotalProbabilityCheck {
        chain_rule_atoms(self.events.len(), |k, given| self.conditional(k, given))
    }

    /// Every conditional in the order of Tables 8-1/8-2: by number of
    /// conditioning events, then conditioning set, then event.
    pub fn table_rows(&self) -> Vec<TableRow> {
        let m = self.events.len();
        let mut sets: Vec<Vec<usize>> = (0..1usize << m).map(|s| bits(s, m)).collect();
        sets.sort_by(|a, b| a.len().cmp(&b.len()).then(a.cmp(b)));
        let mut rows = Vec::new();
        for given in sets {
            let first = given.last().map_or(0, |l| l + 1);
            for k in first..m {
                let names: Vec<String> = given
                    .iter()
                    .rev()
                    .map(|&g| self.events[g].name.clone())
                    .collect();
                rows.push(TableRow {
                    label: probability_label(&self.events[k].name, &names),
                    event: self.events[k].name.clone(),
                    given: names,
                    probability: self.conditional(k, &given),
                });
            }
        }
        rows
    }
}

/// The label of P(event | ∩ given) as Tables 8-1/8-2 print it, `given` latest
/// first: `P(NF3 | NF2 ∩ NF1)`.
pub fn probability_label(event: &str, given: &[String]) -> String {
    if given.is_empty() {
        format!("P({event})")
    } else {
        format!("P({event} | {})", given.join(" ∩ "))
    }
}

/// The law of total probability for m events given by their conditionals
/// P(E_k | ∩ given) (given increasing, all before k; None counts as 0, as a
/// conditional below the conditioning threshold does): P(∩S) by the chain rule
/// along the path order, then every atom P(exactly A) = Σ_{S ⊇ A} (−1)^{|S∖A|}
/// P(∩S). Negative atoms expose conditionals that no joint distribution has.
pub fn chain_rule_atoms(
    m: usize,
    conditional: impl Fn(usize, &[usize]) -> Option<f64>,
) -> TotalProbabilityCheck {
    let full = 1usize << m;
    let intersection = |set: &[usize]| -> f64 {
        (0..set.len())
            .map(|i| conditional(set[i], &set[..i]).unwrap_or(0.0))
            .product()
    };
    let inter: Vec<f64> = (0..full).map(|s| intersection(&bits(s, m))).collect();
    let atoms: Vec<f64> = (0..full)
        .map(|a| {
            (0..full)
                .filter(|s| s & a == a)
                .map(|s| {
                    let sign = if (s & !a).count_ones() % 2 == 0 {
                        1.0
                    } else {
                        -1.0
                    };
                    sign * inter[s]
                })
                .sum()
        })
        .collect();
    TotalProbabilityCheck {
        atom_sum: atoms.iter().sum(),
        min_atom: atoms.iter().copied().fold(f64::INFINITY, f64::min),
        negative_mass: atoms.iter().filter(|a| **a < 0.0).sum(),
    }
}

/// Indices of the set bits of `mask` (m bits).
fn bits(mask: usize, m: usize) -> Vec<usize> {
    (0..m).filter(|b| mask >> b & 1 == 1).collect()
}
