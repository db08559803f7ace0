//! Step `path_monte_carlo`: the Monte Carlo validation of Algorithm 7.2 that
//! the dissertation does not have. It samples the random inputs of the same
//! model (for the GenMAV: the germ ξ, hence I = mean + sd·ξ and the initial
//! state Σ_k c_k He_k(ξ); for the point mass: (u, v)), simulates each path
//! exactly, decides every event on it and estimates every probability of
//! Tables 8-1/8-2 with Wilson confidence intervals, against Algorithm 7.2 and
//! the germ-space method in the same table.

use super::decomposition::{crossing_panel, CrossingDistribution, GaussianFit};
use super::germ_space::{self, TableProbabilities};
use super::lqr::Controller;
use super::path_evaluation::{Example, PathEvaluationArtifact, YesNo};
use super::path_setup::build_flight;
use anyhow::Context;
use mavpc_aero::missions::{monte_carlo_mission, parse_mission, Mission, MissionFlight};
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Publish, Step, StepContext, TableId,
};
use mavpc_numerics::probability::{Estimate, EventRule, GermSpaceOptions, MonteCarloCounts};
use mavpc_render::figures::{Figure, Legend, Marker, Panel, Series, SeriesKind};
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `path_monte_carlo`.
    pub struct PathMonteCarloParams {
        /// The example (fixes the artifact ids; must match the evaluation's).
        example: Example = Example::Collision, unit "";
        /// Two-sided confidence level of the Wilson intervals.
        confidence_level: f64 = 0.95, unit "1";
        /// Germ nodes (midpoint grid of the density over ±8.5) of the
        /// surrogate's crossing distributions in the decomposition.
        crossing_nodes: usize = 20001, unit "1";
    }
}

/// The Monte Carlo validation step.
pub struct PathMonteCarlo;

/// The artifacts of one example's Monte Carlo check.
pub struct MonteCarloIds {
    /// Every probability by Algorithm 7.2, the germ-space method and Monte Carlo.
    pub table: TableId<MonteCarloRow>,
    /// The same against Algorithm 7.2, published under the table's id.
    pub figure: FigureId,
    /// The figure's artifact name (the table holds the id as its name).
    pub figure_artifact: &'static str,
    /// Algorithm 7.2 − Monte Carlo split into its causes, and the first-level
    /// pdfs behind it (PC vehicles only).
    pub decomposition: Option<(TableId<DecompositionRow>, FigureId)>,
}

impl MonteCarloIds {
    /// The figure's declaration among the step's outputs.
    fn figure_output(&self, doc: &str) -> OutputSpec {
        OutputSpec::new(
            self.figure_artifact,
            Publish::Figure(self.figure.id().to_owned()),
            doc,
        )
    }
}

/// Section 7.3's demonstration.
pub const CHAPTER7_DEMO: MonteCarloIds = MonteCarloIds {
    table: TableId::new("ch7_demo_monte_carlo"),
    figure: FigureId::new("ch7_demo_monte_carlo"),
    figure_artifact: "ch7_demo_monte_carlo_figure",
    decomposition: None,
};

/// Section 8.3's collision example (Table 8-1).
pub const COLLISION: MonteCarloIds = MonteCarloIds {
    table: TableId::new("ch8_collision_monte_carlo"),
    figure: FigureId::new("ch8_collision_monte_carlo"),
    figure_artifact: "ch8_collision_monte_carlo_figure",
    decomposition: Some((
        TableId::new("ch8_collision_decomposition"),
        FigureId::new("ch8_collision_first_level_pdfs"),
    )),
};

/// Section 8.4's sensing example (Table 8-2).
pub const SENSING: MonteCarloIds = MonteCarloIds {
    table: TableId::new("ch8_sensing_monte_carlo"),
    figure: FigureId::new("ch8_sensing_monte_carlo"),
    figure_artifact: "ch8_sensing_monte_carlo_figure",
    decomposition: Some((
        TableId::new("ch8_sensing_decomposition"),
        FigureId::new("ch8_sensing_first_level_pdfs"),
    )),
};

/// The published ids of `example`.
pub fn ids(example: Example) -> &'static MonteCarloIds {
    match example {
        Example::Chapter7Demo => &CHAPTER7_DEMO,
        Example::Collision => &COLLISION,
        Example::Sensing => &SENSING,
    }
}

/// One probability by Algorithm 7.2, the germ-space method and Monte Carlo
/// (empty where a conditional is undefined).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloRow {
    pub probability: String,
    pub algorithm_7_2: Option<f64>,
    pub germ_space: Option<f64>,
    pub monte_carlo_at_poi: Option<f64>,
    pub at_poi_lower: f64,
    pub at_poi_upper: f64,
    pub at_poi_conditioning_paths: u64,
    /// Whether Algorithm 7.2 lies in the interval of `monte_carlo_at_poi`.
    pub algorithm_within_interval: Option<YesNo>,
    /// Whether the germ-space method lies in that interval.
    pub germ_space_within_interval: Option<YesNo>,
    pub monte_carlo_in_zone: Option<f64>,
    pub in_zone_lower: f64,
    pub in_zone_upper: f64,
}

impl Step for PathMonteCarlo {
    type Params = PathMonteCarloParams;
    const KIND: &'static str = "path_monte_carlo";
    const VERSION: u32 = 4;
    const SUMMARY: &'static str =
        "Monte Carlo check of Algorithm 7.2: every probability of a mission with confidence intervals";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::file(
                "mission",
                &["yaml", "yml"],
                "the mission file the evaluation used",
            ),
            InputSpec::artifact("evaluation", "the `evaluation` of a path_evaluation step"),
            InputSpec::artifact(
                "controller",
                "the `controller` of step lqr (needed by closed-loop GenMAV missions)",
            )
            .optional(),
        ]
    }

    fn outputs(p: &PathMonteCarloParams) -> Vec<OutputSpec> {
        let ids = ids(p.example);
        let mut out = vec![
            ids.table
                .output("every probability from Algorithm 7.2 and from Monte Carlo with intervals"),
            ids.figure_output("Monte Carlo estimates with intervals against Algorithm 7.2"),
        ];
        if let Some((table, figure)) = ids.decomposition {
            out.push(table.output("Algorithm 7.2 − Monte Carlo split into its causes"));
            out.push(figure.output(
                "the surrogate's pdf of y at each first-level POI and its fitted Gaussian",
            ));
        }
        out
    }

    fn run(
        p: &PathMonteCarloParams,
        inputs: &Inputs,
        ctx: &StepContext,
    ) -> anyhow::Result<Outputs> {
        let file = inputs.file("mission")?;
        let mission = parse_mission(file.text()?, &file.path)?;
        let evaluation: PathEvaluationArtifact = inputs.value("evaluation")?;
        check_inputs(p, &mission, &file.path, &evaluation)?;
        let z = normal_quantile(0.5 + p.confidence_level / 2.0);
        let controller: Option<Controller> = inputs.optional_value("controller")?;
        let (flight, notes) = build_flight(&mission, &file.path, controller.as_ref(), false, None)?;
        let n = mission.monte_carlo.n_samples.value;
        ctx.set_work(n, "paths");
        let rules = [EventRule::AtPositionOfInterest, EventRule::AnywhereInZone];
        let counts = monte_carlo_mission(
            flight.as_ref(),
            &mission,
            &evaluation.events,
            &rules,
            mission.monte_carlo.seed.value,
            n,
        )
        .with_context(|| format!("{}: Monte Carlo", file.path))?;
        ctx.advance(n);
        let rows = comparison_rows(&evaluation, &mission, &counts, z);

        let ids = ids(p.example);
        let mut out = Outputs::new();
        out.table(
            ids.table,
            comparison_table(&evaluation, &rows, p, n, &notes),
        );
        out.figure(ids.figure_artifact, comparison_figure(&rows, p, n, &notes));
        if let Some((table, figure)) = ids.decomposition {
            let d = decompose(
                flight.as_ref(),
                &mission,
                &evaluation,
                &rows,
                p.crossing_nodes,
            )?;
            out.table(table, decomposition_table(table, &d, &notes));
            out.figure(
                figure,
                decomposition_figure(&mission, &evaluation, &d, &notes),
            );
        }
        Ok(out)
    }
}

/// The evaluation must be of this example and mission, the confidence level a
/// probability.
fn check_inputs(
    p: &PathMonteCarloParams,
    mission: &Mission,
    mission_path: &str,
    evaluation: &PathEvaluationArtifact,
) -> anyhow::Result<()> {
    if evaluation.example != p.example || evaluation.mission_id != mission.id {
        anyhow::bail!(
            "input `evaluation` is of example {:?} on mission `{}`, but this step checks example {:?} on {mission_path} (mission `{}`)",
            evaluation.example,
            evaluation.mission_id,
            p.example,
            mission.id
        );
    }
    if !(p.confidence_level > 0.0 && p.confidence_level < 1.0) {
        anyhow::bail!(
            "confidence_level = {}: expected a value in (0, 1)",
            p.confidence_level
        );
    }
    Ok(())
}

/// One probability by every method.
struct Comparison {
    label: String,
    algorithm: Option<f64>,
    /// The PC model's own probability (None for models without a germ expansion).
    germ_space: Option<f64>,
    at_poi: Estimate,
    in_zone: Estimate,
}

fn comparison_rows(
    evaluation: &PathEvaluationArtifact,
    mission: &Mission,
    counts: &[MonteCarloCounts],
    z: f64,
) -> Vec<Comparison> {
    let (poi, zone) = (&counts[0], &counts[1]);
    let index = |name: &str| evaluation.events.iter().position(|e| e.name == name);
    let germ = |label: &str| {
        let g = evaluation.germ_space.as_ref()?;
        g.values.iter().find(|v| v.label == label)?.value
    };
    let mut rows: Vec<Comparison> = evaluation
        .rows
        .iter()
        .filter_map(|row| {
            let event = index(&row.event)?;
            let given: Vec<usize> = row.given.iter().filter_map(|g| index(g)).collect();
            Some(Comparison {
                label: row.label.clone(),
                algorithm: row.probability,
                germ_space: germ(&row.label),
                at_poi: poi.conditional(event, &given, z),
                in_zone: zone.conditional(event, &given, z),
            })
        })
        .collect();
    rows.push(Comparison {
        label: "P(success)".into(),
        algorithm: Some(evaluation.success),
        germ_space: germ("P(success)"),
        at_poi: poi.success(&mission.success.mission, z),
        in_zone: zone.success(&mission.success.mission, z),
    });
    if let (Some(criterion), Some(p)) = (&mission.success.partial, evaluation.partial_success) {
        rows.push(Comparison {
            label: "P(partial success)".into(),
            algorithm: Some(p),
            germ_space: germ("P(partial success)"),
            at_poi: poi.success(criterion, z),
            in_zone: zone.success(criterion, z),
        });
    }
    rows
}

impl Comparison {
    /// Its row of the Monte Carlo table.
    fn row(&self) -> MonteCarloRow {
        let defined = |e: &Estimate| (e.n > 0).then_some(e.probability);
        let within = |value: Option<f64>| {
            value.filter(|_| self.at_poi.n > 0).map(|a| {
                YesNo::from(a >= self.at_poi.lower - 1e-12 && a <= self.at_poi.upper + 1e-12)
            })
        };
        MonteCarloRow {
            probability: self.label.clone(),
            algorithm_7_2: self.algorithm,
            germ_space: self.germ_space,
            monte_carlo_at_poi: defined(&self.at_poi),
            at_poi_lower: self.at_poi.lower,
            at_poi_upper: self.at_poi.upper,
            at_poi_conditioning_paths: self.at_poi.n,
            algorithm_within_interval: within(self.algorithm),
            germ_space_within_interval: within(self.germ_space),
            monte_carlo_in_zone: defined(&self.in_zone),
            in_zone_lower: self.in_zone.lower,
            in_zone_upper: self.in_zone.upper,
        }
    }
}

fn comparison_table(
    evaluation: &PathEvaluationArtifact,
    rows: &[Comparison],
    p: &PathMonteCarloParams,
    n: u64,
    notes: &[String],
) -> Table {
    let level = 100.0 * p.confidence_level;
    let rows: Vec<MonteCarloRow> = rows.iter().map(Comparison::row).collect();
    let t = ids(p.example)
        .table
        .table(
            format!(
                "Every probability of the {} example from Algorithm 7.2 and from {n} Monte Carlo paths, with {level} % Wilson intervals",
                evaluation.mission_id
            ),
            &rows,
        )
        .with_all_precision(Precision::Decimals(4))
        .with_precision("probability", Precision::Plain)
        .with_precision("at_poi_conditioning_paths", Precision::Plain)
        .with_precision("algorithm_within_interval", Precision::Plain)
        .with_precision("germ_space_within_interval", Precision::Plain)
        .note(format!(
            "Algorithm 7.2 with the {:?} reconstruction (step path_evaluation).",
            evaluation.reconstruction
        ))
        .note("at_poi: the event as Algorithm 7.2 defines it (Eq 7-17), y (and roll) in bounds where the path first crosses x_POI. in_zone: any sample of the path inside the zone's x, y (and roll) bounds, the physical event Eq 7-17 stands for.")
        .note(germ_note(evaluation))
        .note("Conditionals count the paths in which every conditioning event occurred (at_poi_conditioning_paths); with none, the estimate is undefined (empty, interval [0, 1]). Success uses the events kept by the screening, as Algorithm 7.2 does.");
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}

/// How the germ-space column was computed.
fn germ_note(evaluation: &PathEvaluationArtifact) -> String {
    match &evaluation.germ_space {
        Some(g) => format!(
            "germ_space: the same events (at x_POI) as sets of germ values ξ of the order-{} PC surrogate, each probability the Gaussian measure of a union of ξ-intervals (step path_evaluation; order from its convergence check): the PC model's own probabilities without reconstruction, re-simulation or sampling. Algorithm 7.2 minus germ_space is the error of the method (reconstruction, crossing-time treatment, re-simulation); germ_space minus monte_carlo_at_poi is the PC truncation plus sampling noise.",
            g.order
        ),
        None => "germ_space: empty, the vehicle has no germ expansion.".into(),
    }
}

/// Every probability by Monte Carlo (both event rules, with intervals) and
/// by the germ-space method against Algorithm 7.2.
fn comparison_figure(
    rows: &[Comparison],
    p: &PathMonteCarloParams,
    n: u64,
    notes: &[String],
) -> Figure {
    let level = 100.0 * p.confidence_level;
    let [poi_bars, poi_points] = interval_series(
        rows,
        |r| &r.at_poi,
        format!("event at x_POI (Eq 7-17), {level} % interval"),
        0,
        Marker::Circle,
    );
    let [zone_bars, zone_points] = interval_series(
        rows,
        |r| &r.in_zone,
        format!("anywhere in the zone, {level} % interval"),
        1,
        Marker::Cross,
    );
    let surrogate = Series::new(
        "germ-space method (the PC model's own probability, exact)",
        SeriesKind::Markers {
            points: rows
                .iter()
                .filter_map(|r| Some([r.algorithm?, r.germ_space?]))
                .collect(),
            marker: Marker::Triangle,
        },
    )
    .color(2);
    let equal = Series::new(
        "equal",
        SeriesKind::Line {
            points: vec![[0.0, 0.0], [1.0, 1.0]],
        },
    )
    .color(7)
    .dotted();
    let panel = Panel::new(
        "Algorithm 7.2 against Monte Carlo",
        "Algorithm 7.2 probability",
        "Monte Carlo probability",
    )
    .x_range(0.0, 1.0)
    .y_range(0.0, 1.0)
    .legend(Legend::UpperLeft)
    .with(equal)
    .with(poi_bars)
    .with(poi_points)
    .with(surrogate)
    .with(zone_bars)
    .with(zone_points);
    Figure::single(
        format!(
            "Every probability of the mission tree and mission success: Monte Carlo ({n} paths) and the germ-space method against Algorithm 7.2; points on the dotted line agree"
        ),
        panel,
    )
    .with_footnote(notes.join(" "))
}

/// The Monte Carlo estimates `pick` of the defined probabilities against
/// Algorithm 7.2: their intervals (labelled) and their points.
fn interval_series(
    rows: &[Comparison],
    pick: fn(&Comparison) -> &Estimate,
    label: String,
    color: usize,
    marker: Marker,
) -> [Series; 2] {
    let bars: Vec<[f64; 4]> = rows
        .iter()
        .filter_map(|r| {
            let e = pick(r);
            let a = r.algorithm?;
            (e.n > 0).then_some([a, e.probability, e.lower, e.upper])
        })
        .collect();
    let points = bars.iter().map(|b| [b[0], b[1]]).collect();
    [
        Series::new(label, SeriesKind::ErrorBars { points: bars }).color(color),
        Series::new("", SeriesKind::Markers { points, marker }).color(color),
    ]
}

/// Φ⁻¹(p).
fn normal_quantile(p: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, Normal};
    Normal::standard().inverse_cdf(p)
}

#[cfg(test)]
mod tests {
    use super::normal_quantile;

    #[test]
    fn quantile_of_the_95_percent_interval() {
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-9);
    }
}

/// The decomposition of one mission.
struct Decomposition {
    rows: Vec<DecompositionRow>,
    order: usize,
    /// Per first-level event: its crossing distribution and Gaussian fit.
    first_level: Vec<(CrossingDistribution, GaussianFit)>,
}

/// Algorithm 7.2 − Monte Carlo of one probability, split into its causes (see
/// the `decomposition` module); each part is empty where it does not apply,
/// and the parts of a row sum to `total`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecompositionRow {
    pub probability: String,
    pub algorithm_7_2: Option<f64>,
    pub monte_carlo_at_poi: Option<f64>,
    /// The PC surrogate of the vehicle model's order, exactly (germ space).
    pub pc_surrogate: Option<f64>,
    /// First level: Gaussian fitted to the surrogate's (y, φ) at the crossing.
    pub gaussian_at_crossing: Option<f64>,
    /// algorithm_7_2 − monte_carlo_at_poi.
    pub total: Option<f64>,
    /// pc_surrogate − monte_carlo_at_poi (PC truncation plus sampling noise).
    pub pc_truncation: Option<f64>,
    /// gaussian_at_crossing − pc_surrogate.
    pub reconstruction: Option<f64>,
    /// algorithm_7_2 − gaussian_at_crossing (Algorithm 7.1's crossing-time mixture).
    pub crossing_time: Option<f64>,
    /// Conditionals and success: algorithm_7_2 − pc_surrogate (re-simulation
    /// from matched moments, Eq 7-20, with the first-level errors it inherits).
    pub resimulation: Option<f64>,
}

fn decompose(
    flight: &dyn MissionFlight,
    mission: &Mission,
    evaluation: &PathEvaluationArtifact,
    rows: &[Comparison],
    crossing_nodes: usize,
) -> anyhow::Result<Decomposition> {
    let germ = germ_space::evaluate(
        flight,
        mission,
        &evaluation.events,
        &GermSpaceOptions::default(),
    )?
    .ok_or_else(|| anyhow::anyhow!("the decomposition needs a vehicle with a germ expansion"))?;
    let surrogate = TableProbabilities {
        rows: &evaluation.rows,
        success: &mission.success.mission,
        partial: mission.success.partial.as_ref(),
    }
    .values(&germ);
    let first_level: Vec<(CrossingDistribution, GaussianFit)> = evaluation
        .events
        .iter()
        .map(|e| {
            let d = CrossingDistribution::of(flight, e.poi_x_m, crossing_nodes.max(2))
                .ok_or_else(|| anyhow::anyhow!("no surrogate path"))?;
            let fit = d.gaussian();
            Ok((d, fit))
        })
        .collect::<anyhow::Result<_>>()?;
    let difference = |a: Option<f64>, b: Option<f64>| Some(a? - b?);
    let rows = rows
        .iter()
        .zip(&surrogate)
        .map(|(r, s)| {
            let mc = (r.at_poi.n > 0).then_some(r.at_poi.probability);
            let level = evaluation
                .events
                .iter()
                .position(|e| r.label == format!("P({})", e.name));
            let gaussian =
                level.map(|k| first_level[k].1.probability(&evaluation.events[k].region));
            DecompositionRow {
                probability: r.label.clone(),
                algorithm_7_2: r.algorithm,
                monte_carlo_at_poi: mc,
                pc_surrogate: s.value,
                gaussian_at_crossing: gaussian,
                total: difference(r.algorithm, mc),
                pc_truncation: difference(s.value, mc),
                reconstruction: difference(gaussian, s.value),
                crossing_time: difference(r.algorithm, gaussian),
                resimulation: level
                    .is_none()
                    .then(|| difference(r.algorithm, s.value))
                    .flatten(),
            }
        })
        .collect();
    Ok(Decomposition {
        rows,
        order: germ_order(evaluation),
        first_level,
    })
}

/// The vehicle model's order (the germ-space tree starts its check there).
fn germ_order(evaluation: &PathEvaluationArtifact) -> usize {
    evaluation
        .germ_space
        .as_ref()
        .and_then(|g| g.orders.first())
        .map_or(0, |o| o.order)
}

fn decomposition_table(
    id: TableId<DecompositionRow>,
    d: &Decomposition,
    notes: &[String],
) -> Table {
    let t = id
        .table(
            format!("Algorithm 7.2 − Monte Carlo split into its causes, per probability (PC surrogate of order {})", d.order),
            &d.rows,
        )
        .with_all_precision(Precision::Decimals(4))
        .with_precision("probability", Precision::Plain)
        .note("total = pc_truncation + reconstruction + crossing_time for the first-level probabilities, = pc_truncation + resimulation for conditionals and success. pc_truncation: the PC surrogate's exact probability (germ space) − Monte Carlo, which includes the Monte Carlo sampling noise (see the interval in the Monte Carlo table). reconstruction: a Gaussian with the mean and covariance of the surrogate's (y, φ) at the first crossing of x_POI (same POI, same crossing) − the surrogate's own probability there: the cost of the two-moment pdf. crossing_time: Algorithm 7.2 − that Gaussian: the cost of Algorithm 7.1's mixture over crossing times (Eq 7-19) against the exact crossing. resimulation: what the re-simulation from matched moments (Eq 7-20) adds to the first-level errors it inherits.");
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}

fn decomposition_figure(
    mission: &Mission,
    evaluation: &PathEvaluationArtifact,
    d: &Decomposition,
    notes: &[String],
) -> Figure {
    let zones = mission.zones();
    let panels: Vec<Panel> = evaluation
        .events
        .iter()
        .zip(&d.first_level)
        .filter_map(|(e, (dist, fit))| {
            let zone = zones.iter().find(|z| z.name == e.name)?;
            Some(crossing_panel(
                &e.name,
                e.poi_x_m,
                zone.y_range_m,
                dist,
                fit,
            ))
        })
        .collect();
    Figure::grid(
        format!("The PC surrogate's pdf of y at each first-level POI (histogram over the germ, order {}) and the Gaussian with its mean and σ that the reconstruction uses", d.order),
        2,
        panels,
    )
    .with_footnote(notes.join(" "))
}
