//! Step `path_monte_carlo`: the Monte Carlo validation of Algorithm 7.2 that
//! the dissertation does not have. It samples the random inputs of the same
//! model (for the GenMAV: the germ ξ, hence I = mean + sd·ξ and the initial
//! state Σ_k c_k He_k(ξ); for the point mass: (u, v)), simulates each path
//! exactly, decides every event on it and estimates every probability of
//! Tables 8-1/8-2 with Wilson confidence intervals.

use super::lqr::Controller;
use super::path_evaluation::{build_flight, Example, PathEvaluationArtifact, YesNo};
use anyhow::Context;
use mavpc_aero::missions::{monte_carlo_mission, parse_mission, surrogate_mission, Mission};
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Publish, Step, StepContext, TableId,
};
use mavpc_numerics::probability::{Estimate, EventRule, MonteCarloCounts};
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
        /// Equal-probability germ nodes of the PC-surrogate column (PC missions
        /// only): the events decided on the expansion itself at ξ_i = Φ⁻¹((i + ½)/N),
        /// exact for the PC model up to 1/(2N) per change of an outcome along ξ.
        surrogate_nodes: u64 = 20000, unit "1";
    }
}

/// The Monte Carlo validation step.
pub struct PathMonteCarlo;

/// The artifacts of one example's Monte Carlo check.
pub struct MonteCarloIds {
    /// Every probability by Algorithm 7.2, the PC surrogate and Monte Carlo.
    pub table: TableId<MonteCarloRow>,
    /// The same against Algorithm 7.2, published under the table's id.
    pub figure: FigureId,
    /// The figure's artifact name (the table holds the id as its name).
    pub figure_artifact: &'static str,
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
};

/// Section 8.3's collision example (Table 8-1).
pub const COLLISION: MonteCarloIds = MonteCarloIds {
    table: TableId::new("ch8_collision_monte_carlo"),
    figure: FigureId::new("ch8_collision_monte_carlo"),
    figure_artifact: "ch8_collision_monte_carlo_figure",
};

/// Section 8.4's sensing example (Table 8-2).
pub const SENSING: MonteCarloIds = MonteCarloIds {
    table: TableId::new("ch8_sensing_monte_carlo"),
    figure: FigureId::new("ch8_sensing_monte_carlo"),
    figure_artifact: "ch8_sensing_monte_carlo_figure",
};

/// The published ids of `example`.
pub fn ids(example: Example) -> &'static MonteCarloIds {
    match example {
        Example::Chapter7Demo => &CHAPTER7_DEMO,
        Example::Collision => &COLLISION,
        Example::Sensing => &SENSING,
    }
}

/// One probability by Algorithm 7.2, the PC surrogate and Monte Carlo (empty
/// where a conditional is undefined).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarloRow {
    pub probability: String,
    pub algorithm_7_2: Option<f64>,
    pub pc_surrogate: Option<f64>,
    pub monte_carlo_at_poi: Option<f64>,
    pub at_poi_lower: f64,
    pub at_poi_upper: f64,
    pub at_poi_conditioning_paths: u64,
    /// Whether Algorithm 7.2 lies in the interval of `monte_carlo_at_poi`.
    pub algorithm_within_interval: Option<YesNo>,
    pub monte_carlo_in_zone: Option<f64>,
    pub in_zone_lower: f64,
    pub in_zone_upper: f64,
}

impl Step for PathMonteCarlo {
    type Params = PathMonteCarloParams;
    const KIND: &'static str = "path_monte_carlo";
    const VERSION: u32 = 2;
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
        vec![
            ids.table
                .output("every probability from Algorithm 7.2 and from Monte Carlo with intervals"),
            ids.figure_output("Monte Carlo estimates with intervals against Algorithm 7.2"),
        ]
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
        let (flight, notes) = build_flight(&mission, file, controller.as_ref(), false)?;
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
        let surrogate = surrogate_mission(
            flight.as_ref(),
            &mission,
            &evaluation.events,
            p.surrogate_nodes.max(1),
        )
        .with_context(|| format!("{}: PC surrogate", file.path))?;
        let rows = comparison_rows(&evaluation, &mission, &counts, surrogate.as_ref(), z);

        let ids = ids(p.example);
        let mut out = Outputs::new();
        out.table(
            ids.table,
            comparison_table(&evaluation, &rows, p, n, &notes),
        );
        out.figure(ids.figure_artifact, comparison_figure(&rows, p, n, &notes));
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
    surrogate: Option<f64>,
    at_poi: Estimate,
    in_zone: Estimate,
}

fn comparison_rows(
    evaluation: &PathEvaluationArtifact,
    mission: &Mission,
    counts: &[MonteCarloCounts],
    surrogate: Option<&MonteCarloCounts>,
    z: f64,
) -> Vec<Comparison> {
    let (poi, zone) = (&counts[0], &counts[1]);
    let point = |e: Estimate| (e.n > 0).then_some(e.probability);
    let index = |name: &str| evaluation.events.iter().position(|e| e.name == name);
    let mut rows: Vec<Comparison> = evaluation
        .rows
        .iter()
        .filter_map(|row| {
            let event = index(&row.event)?;
            let given: Vec<usize> = row.given.iter().filter_map(|g| index(g)).collect();
            Some(Comparison {
                label: row.label.clone(),
                algorithm: row.probability,
                surrogate: surrogate.and_then(|s| point(s.conditional(event, &given, z))),
                at_poi: poi.conditional(event, &given, z),
                in_zone: zone.conditional(event, &given, z),
            })
        })
        .collect();
    rows.push(Comparison {
        label: "P(success)".into(),
        algorithm: Some(evaluation.success),
        surrogate: surrogate.map(|s| s.success(&mission.success.mission, z).probability),
        at_poi: poi.success(&mission.success.mission, z),
        in_zone: zone.success(&mission.success.mission, z),
    });
    if let (Some(criterion), Some(p)) = (&mission.success.partial, evaluation.partial_success) {
        rows.push(Comparison {
            label: "P(partial success)".into(),
            algorithm: Some(p),
            surrogate: surrogate.map(|s| s.success(criterion, z).probability),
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
        let within = self
            .algorithm
            .filter(|_| self.at_poi.n > 0)
            .map(|a| YesNo::from(a >= self.at_poi.lower - 1e-12 && a <= self.at_poi.upper + 1e-12));
        MonteCarloRow {
            probability: self.label.clone(),
            algorithm_7_2: self.algorithm,
            pc_surrogate: self.surrogate,
            monte_carlo_at_poi: defined(&self.at_poi),
            at_poi_lower: self.at_poi.lower,
            at_poi_upper: self.at_poi.upper,
            at_poi_conditioning_paths: self.at_poi.n,
            algorithm_within_interval: within,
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
        .note(format!(
            "Algorithm 7.2 with the {:?} reconstruction (step path_evaluation).",
            evaluation.reconstruction
        ))
        .note("at_poi: the event as Algorithm 7.2 defines it (Eq 7-17), y (and roll) in bounds where the path first crosses x_POI. in_zone: any sample of the path inside the zone's x, y (and roll) bounds, the physical event Eq 7-17 stands for.")
        .note(format!("pc_surrogate: the same events (at x_POI) decided on the PC expansion itself at {} equal-probability germ values, i.e. the probabilities of the PC model with all its moments, without reconstruction or re-simulation (empty for models without a germ expansion). Algorithm 7.2 minus pc_surrogate is the error of the reconstruction and re-simulation; pc_surrogate minus monte_carlo_at_poi is the PC truncation error plus sampling noise.", p.surrogate_nodes))
        .note("Conditionals count the paths in which every conditioning event occurred (at_poi_conditioning_paths); with none, the estimate is undefined (empty, interval [0, 1]). Success uses the events kept by the screening, as Algorithm 7.2 does.");
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}

/// Every probability by Monte Carlo (both event rules, with intervals) and
/// by the PC surrogate against Algorithm 7.2.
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
        "PC surrogate (the PC model's own probability)",
        SeriesKind::Markers {
            points: rows
                .iter()
                .filter_map(|r| Some([r.algorithm?, r.surrogate?]))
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
            "Every probability of the mission tree and mission success: Monte Carlo ({n} paths) and the PC surrogate against Algorithm 7.2; points on the dotted line agree"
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
