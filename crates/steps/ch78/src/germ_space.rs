//! The germ-space method beside Algorithm 7.2 (beyond the dissertation): with
//! the single germ ξ of Eq 8-10 every event of the tree is a set of germ
//! values of the PC surrogate, so every probability of Tables 8-1/8-2 is the
//! Gaussian measure of a union of ξ-intervals (coherent by construction, exact
//! up to PC truncation). The expansion order is chosen by a convergence check:
//! the order is raised from the vehicle model's until no probability of the
//! table changes by more than a tolerance.

use super::lqr::{Controller, CONTROLLER};
use super::path_setup::{build_flight, PathEvaluationParams, YesNo};
use anyhow::Context;
use mavpc_aero::missions::{
    evaluate_mission, germ_space_mission, monte_carlo_mission, parse_mission, Mission,
    MissionFlight,
};
use mavpc_engine::bench::{BenchCase, Measurement};
use mavpc_numerics::probability::{
    EventRule, GermSpaceOptions, GermSpaceProbabilities, PathEvent, Reconstruction,
    SuccessCriterion, TableRow,
};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// How the order of the germ-space surrogate is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrderSearch {
    /// Highest expansion order tried.
    pub max_order: usize,
    /// Largest change of any probability between consecutive orders accepted
    /// as converged.
    pub tolerance: f64,
    /// Conditionals count in the check only where P(∩ given) is at least this
    /// at both orders (the mission's conditioning threshold of Algorithm 7.2):
    /// below it a conditional is a ratio of vanishing tail masses that no
    /// Monte Carlo of the table's size resolves.
    pub min_conditioning: f64,
}

/// One order of the convergence check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GermOrderRow {
    pub order: usize,
    /// max |P_order − P_(order−1)| over every probability of the table
    /// (empty at the first order).
    pub largest_change: Option<f64>,
    /// The probability where that change occurs.
    pub largest_change_at: String,
    pub success: f64,
    /// Changes of the event outcomes along ξ (boundaries of the germ intervals).
    pub germ_interval_bounds: usize,
    pub chosen: YesNo,
}

/// The germ-space tree of one mission at the chosen order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GermSpaceTree {
    pub order: usize,
    /// Whether the change to the chosen order is within the tolerance.
    pub converged: bool,
    pub tolerance: f64,
    pub probabilities: GermSpaceProbabilities,
    /// Every probability of the table, in the order of its rows.
    pub values: Vec<TableValue>,
    pub orders: Vec<GermOrderRow>,
}

/// One probability of the table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableValue {
    pub label: String,
    /// None where the conditioning event is empty.
    pub value: Option<f64>,
    /// P(∩ given) (1 for marginals and success).
    pub conditioning: f64,
}

/// The labels and definitions of a table's probabilities: the tree's rows,
/// then mission success and (if any) partial success.
pub struct TableProbabilities<'a> {
    pub rows: &'a [TableRow],
    pub success: &'a SuccessCriterion,
    pub partial: Option<&'a SuccessCriterion>,
}

impl TableProbabilities<'_> {
    /// Every probability of the table from the germ intervals `g`.
    pub fn values(&self, g: &GermSpaceProbabilities) -> Vec<TableValue> {
        let index = |name: &str| g.events.iter().position(|e| e == name);
        let mut out: Vec<TableValue> = self
            .rows
            .iter()
            .map(|row| {
                let given: Option<Vec<usize>> = row.given.iter().map(|n| index(n)).collect();
                let (value, conditioning) = match (index(&row.event), given) {
                    (Some(k), Some(given)) => (g.conditional(k, &given), g.intersection(&given)),
                    _ => (None, 0.0),
                };
                TableValue {
                    label: row.label.clone(),
                    value,
                    conditioning,
                }
            })
            .collect();
        let success = |label: &str, c: &SuccessCriterion| TableValue {
            label: label.into(),
            value: Some(g.success_probability(c)),
            conditioning: 1.0,
        };
        out.push(success("P(success)", self.success));
        if let Some(partial) = self.partial {
            out.push(success("P(partial success)", partial));
        }
        out
    }
}

/// The germ-space tree of `events` on `mission`, its order chosen by
/// [`OrderSearch`] from the vehicle model's order up. None for vehicles
/// without a germ expansion (the Section 7.3 point mass).
pub fn germ_space_tree(
    mission: &Mission,
    mission_path: &str,
    controller: Option<&Controller>,
    events: &[PathEvent],
    table: &TableProbabilities,
    search: OrderSearch,
) -> anyhow::Result<Option<GermSpaceTree>> {
    let Some(first) = controller.map(|c| c.vehicle.pc_order) else {
        return Ok(None);
    };
    let options = GermSpaceOptions::default();
    let mut orders: Vec<GermOrderRow> = Vec::new();
    let mut previous: Option<(GermSpaceProbabilities, Vec<TableValue>)> = None;
    for order in first..=search.max_order.max(first) {
        let (flight, _) = build_flight(mission, mission_path, controller, false, Some(order))?;
        let Some(g) = evaluate(flight.as_ref(), mission, events, &options)? else {
            return Ok(None);
        };
        let values = table.values(&g);
        let change = previous
            .as_ref()
            .map(|(_, p)| largest_change(p, &values, search.min_conditioning));
        orders.push(GermOrderRow {
            order,
            largest_change: change.as_ref().map(|c| c.0),
            largest_change_at: change.map_or_else(String::new, |c| c.1),
            success: g.success_probability(table.success),
            germ_interval_bounds: g.intervals.len() - 1,
            chosen: YesNo::No,
        });
        let converged = orders
            .last()
            .and_then(|r| r.largest_change)
            .is_some_and(|c| c <= search.tolerance);
        previous = Some((g, values));
        if converged || order >= search.max_order {
            break;
        }
    }
    let Some((probabilities, values)) = previous else {
        return Ok(None);
    };
    let last = orders.len() - 1;
    orders[last].chosen = YesNo::Yes;
    Ok(Some(GermSpaceTree {
        order: orders[last].order,
        converged: orders[last]
            .largest_change
            .is_some_and(|c| c <= search.tolerance),
        tolerance: search.tolerance,
        probabilities,
        values,
        orders,
    }))
}

/// The germ-space probabilities of `events` on `flight`.
pub fn evaluate(
    flight: &dyn MissionFlight,
    mission: &Mission,
    events: &[PathEvent],
    options: &GermSpaceOptions,
) -> anyhow::Result<Option<GermSpaceProbabilities>> {
    Ok(germ_space_mission(flight, mission, events, options)?)
}

/// The largest change between two orders' probabilities and where it occurs,
/// over the probabilities whose conditioning events have at least
/// `min_conditioning` at both orders.
fn largest_change(a: &[TableValue], b: &[TableValue], min_conditioning: f64) -> (f64, String) {
    a.iter()
        .zip(b)
        .filter(|(x, y)| x.conditioning.min(y.conditioning) >= min_conditioning)
        .filter_map(|(x, y)| Some(((x.value? - y.value?).abs(), x.label.clone())))
        .fold(
            (0.0, String::new()),
            |best, c| {
                if c.0 > best.0 {
                    c
                } else {
                    best
                }
            },
        )
}

// ------------------------------------------------------------- benchmarks

/// `mavpc bench`: Algorithm 7.2, the germ-space method and the 10⁴-path Monte
/// Carlo on the Chapter 8 missions, with the controller of the last run.
pub const BENCH: BenchCase = BenchCase {
    name: "path_probabilities: Algorithm 7.2, germ space and Monte Carlo",
    run: bench_path_probabilities,
};

fn bench_path_probabilities(root: &Path) -> anyhow::Result<Vec<Measurement>> {
    let path = root
        .join("results/artifacts/lqr")
        .join(format!("{}.json", CONTROLLER.name()));
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "{}: not found; run `mavpc run pipeline.yaml` first (the benchmark uses the controller of the last run)",
            path.display()
        )
    })?;
    let controller: Controller = serde_json::from_str(&text)
        .with_context(|| format!("{}: expected the `controller` of step lqr", path.display()))?;
    let mut out = Vec::new();
    for name in ["collision", "sensing"] {
        out.extend(bench_mission(root, name, &controller)?);
    }
    Ok(out)
}

/// Times the three methods on one mission file.
fn bench_mission(
    root: &Path,
    name: &str,
    controller: &Controller,
) -> anyhow::Result<Vec<Measurement>> {
    let relative = format!("data/missions/{name}.yaml");
    let text = std::fs::read_to_string(root.join(&relative)).with_context(|| relative.clone())?;
    let mission = parse_mission(&text, &relative)?;
    let clock = Instant::now();
    let (flight, _) = build_flight(&mission, &relative, Some(controller), false, None)?;
    let evaluation = evaluate_mission(flight.as_ref(), &mission, Reconstruction::Gaussian)?;
    let algorithm_s = clock.elapsed().as_secs_f64();
    let rows = evaluation.tree.table_rows();
    let table = TableProbabilities {
        rows: &rows,
        success: &mission.success.mission,
        partial: mission.success.partial.as_ref(),
    };
    let defaults = PathEvaluationParams::default();
    let search = OrderSearch {
        max_order: defaults.germ_max_order,
        tolerance: defaults.germ_order_tolerance,
        min_conditioning: mission.algorithm.min_conditioning_probability.value,
    };
    let events = &evaluation.tree.events;
    let order = germ_space_tree(
        &mission,
        &relative,
        Some(controller),
        events,
        &table,
        search,
    )?
    .map_or(controller.vehicle.pc_order, |g| g.order);
    let clock = Instant::now();
    let (germ_flight, _) = build_flight(&mission, &relative, Some(controller), false, Some(order))?;
    evaluate(
        germ_flight.as_ref(),
        &mission,
        events,
        &GermSpaceOptions::default(),
    )?;
    let germ_s = clock.elapsed().as_secs_f64();
    let n = mission.monte_carlo.n_samples.value;
    let clock = Instant::now();
    let rules = [EventRule::AtPositionOfInterest];
    monte_carlo_mission(
        flight.as_ref(),
        &mission,
        events,
        &rules,
        mission.monte_carlo.seed.value,
        n,
    )?;
    let monte_carlo_s = clock.elapsed().as_secs_f64();
    Ok(timings(
        name,
        order,
        n,
        [algorithm_s, germ_s, monte_carlo_s],
    ))
}

/// The measurements of one mission: seconds of Algorithm 7.2, the germ-space
/// method (at `order`) and `n` Monte Carlo paths, and their ratios.
fn timings(
    name: &str,
    order: usize,
    n: u64,
    [algorithm_s, germ_s, monte_carlo_s]: [f64; 3],
) -> Vec<Measurement> {
    vec![
        Measurement::info(
            format!("{name}: Algorithm 7.2 (flight set-up and tree)"),
            algorithm_s,
            "s",
        ),
        Measurement::info(
            format!("{name}: germ-space method at order {order} (flight set-up and tree)"),
            germ_s,
            "s",
        ),
        Measurement::info(
            format!("{name}: Monte Carlo, {n} paths"),
            monte_carlo_s,
            "s",
        ),
        Measurement::at_least(
            format!("{name}: Monte Carlo time / germ-space time"),
            monte_carlo_s / germ_s,
            "×",
            100.0,
        ),
        Measurement::info(
            format!("{name}: Algorithm 7.2 time / germ-space time"),
            algorithm_s / germ_s,
            "×",
        ),
    ]
}
