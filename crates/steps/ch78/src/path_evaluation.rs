//! Step `path_evaluation`: Algorithm 7.2 on one mission of Chapters 7–8 —
//! screening, positions of interest, Algorithm 7.1 at each of them, the
//! truncated and renormalized pdfs, their projection back onto PC initial
//! conditions (Eq 7-20), the re-simulations and the conditional-probability
//! tree with mission success (Eq 7-13…7-16, 8-11…8-13). One kind for the three
//! examples: the `example` parameter fixes the artifact ids (Figs 7-7…7-12;
//! Figs 8-2…8-8 and Table 8-1; Figs 8-9…8-13 and Table 8-2).

use super::germ_space::{
    germ_space_tree, GermOrderRow, GermSpaceTree, OrderSearch, TableProbabilities,
};
use super::lqr::Controller;
pub use super::path_figures::PathFigure;
use super::path_figures::{Drawing, FigureContext};
use super::path_setup::build_flight;
pub use super::path_setup::{Example, PathEvaluationParams, YesNo};
use anyhow::Context;
use mavpc_aero::missions::{evaluate_mission, parse_mission, Mission, MissionEvaluation, Vehicle};
use mavpc_engine::{
    FigureId, InputFile, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId,
    ValueId,
};
use mavpc_numerics::probability::{
    PathEvent, Reconstruction, ScreenedZone, SuccessCriterion, TableRow, TotalProbabilityCheck,
};
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

/// The artifacts of one example's evaluation.
pub struct EvaluationIds {
    /// Table 8-1 / 8-2 (Section 7.3 prints none): every conditional of the
    /// tree and the mission success.
    pub probabilities: TableId<ProbabilityRow>,
    /// The screening of every zone.
    pub screening: TableId<ScreeningRow>,
    /// The order convergence check of the germ-space method (PC vehicles only).
    pub germ_orders: Option<TableId<GermOrderRow>>,
    /// The figures, in the dissertation's order, with its captions.
    pub figures: &'static [PathFigure],
}

pub const FIG_7_7: FigureId = FigureId::new("fig_7_7");
pub const FIG_7_8: FigureId = FigureId::new("fig_7_8");
pub const FIG_7_9: FigureId = FigureId::new("fig_7_9");
pub const FIG_7_10: FigureId = FigureId::new("fig_7_10");
pub const FIG_7_11: FigureId = FigureId::new("fig_7_11");
pub const FIG_7_12: FigureId = FigureId::new("fig_7_12");
pub const FIG_8_2: FigureId = FigureId::new("fig_8_2");
pub const FIG_8_3: FigureId = FigureId::new("fig_8_3");
pub const FIG_8_4: FigureId = FigureId::new("fig_8_4");
pub const FIG_8_5: FigureId = FigureId::new("fig_8_5");
pub const FIG_8_6: FigureId = FigureId::new("fig_8_6");
pub const FIG_8_7: FigureId = FigureId::new("fig_8_7");
pub const FIG_8_8: FigureId = FigureId::new("fig_8_8");
pub const FIG_8_9: FigureId = FigureId::new("fig_8_9");
pub const FIG_8_10: FigureId = FigureId::new("fig_8_10");
pub const FIG_8_11: FigureId = FigureId::new("fig_8_11");
pub const FIG_8_12: FigureId = FigureId::new("fig_8_12");
pub const FIG_8_13: FigureId = FigureId::new("fig_8_13");

/// Section 7.3: the demonstration (Figs 7-7…7-12).
pub const CHAPTER7_DEMO: EvaluationIds = EvaluationIds {
    probabilities: TableId::new("ch7_demo_probabilities"),
    screening: TableId::new("ch7_demo_screening"),
    germ_orders: None,
    figures: &[
        PathFigure::new(FIG_7_7, "Time PDF", Drawing::CrossingTime { zone: "NF1" }),
        PathFigure::new(
            FIG_7_8,
            "X conditional Y PDF",
            Drawing::LateralPdf {
                zone: "NF1",
                truncated: false,
            },
        ),
        PathFigure::new(
            FIG_7_9,
            "Probability of entering first no-fly zone demonstration",
            Drawing::ZonePdf { zone: "NF1" },
        ),
        PathFigure::new(
            FIG_7_10,
            "Probability of entering second no-fly zone demonstration",
            Drawing::ZonePdf { zone: "NF2" },
        ),
        PathFigure::new(
            FIG_7_11,
            "Probability of reaching final position demonstration",
            Drawing::ZonePdf { zone: "RFP" },
        ),
        PathFigure::new(
            FIG_7_12,
            "Normalized pdf of y position at x_POI1 conditional upon conflict with NF1",
            Drawing::LateralPdf {
                zone: "NF1",
                truncated: true,
            },
        ),
    ],
};

/// Section 8.3: collision avoidance (Figs 8-2…8-8, Table 8-1).
pub const COLLISION: EvaluationIds = EvaluationIds {
    probabilities: TableId::new("table_8_1"),
    screening: TableId::new("ch8_collision_screening"),
    germ_orders: Some(TableId::new("ch8_collision_germ_orders")),
    figures: &[
        PathFigure::new(
            FIG_8_2,
            "Environment and vehicle mean path",
            Drawing::Environment,
        ),
        PathFigure::new(
            FIG_8_3,
            "Probability density functions at all possible collisions",
            Drawing::EveryZonePdf,
        ),
        PathFigure::new(
            FIG_8_4,
            "Joint pdf of φ and y position conditional on aircraft at x_POI1",
            Drawing::JointPdf {
                zone: "NF1",
                truncated: false,
            },
        ),
        PathFigure::new(
            FIG_8_5,
            "Renormalized joint pdf of φ and y position conditional on conflict with NF1",
            Drawing::JointPdf {
                zone: "NF1",
                truncated: true,
            },
        ),
        PathFigure::new(
            FIG_8_6,
            "Lateral position pdfs at NF2, NF3 and desired final position conditional upon conflict with NF1",
            Drawing::Resimulated { zone: "NF1" },
        ),
        PathFigure::new(
            FIG_8_7,
            "Lateral position pdf at NF3 and desired final position conditional upon conflict with NF2",
            Drawing::Resimulated { zone: "NF2" },
        ),
        PathFigure::new(
            FIG_8_8,
            "Lateral position pdf at desired final position conditional upon conflict with NF3",
            Drawing::Resimulated { zone: "NF3" },
        ),
    ],
};

/// Section 8.4: target sensing (Figs 8-9…8-13, Table 8-2, Eq 8-13).
pub const SENSING: EvaluationIds = EvaluationIds {
    probabilities: TableId::new("table_8_2"),
    screening: TableId::new("ch8_sensing_screening"),
    germ_orders: Some(TableId::new("ch8_sensing_germ_orders")),
    figures: &[
        PathFigure::new(
            FIG_8_9,
            "Environment and vehicle mean path",
            Drawing::Environment,
        ),
        PathFigure::new(
            FIG_8_10,
            "Longitudinal positions most likely to result in successful sensing",
            Drawing::PositionsOfInterest,
        ),
        PathFigure::new(
            FIG_8_11,
            "PDF of aircraft lateral position and roll angle at x_POI1",
            Drawing::TargetJointPdf { zone: "S1" },
        ),
        PathFigure::new(
            FIG_8_12,
            "PDF of aircraft lateral position and roll angle at x_POI3",
            Drawing::TargetJointPdf { zone: "S3" },
        ),
        PathFigure::new(
            FIG_8_13,
            "PDF of aircraft lateral position and roll angle at x_POI4 conditional upon successful sensing of target 3",
            Drawing::ConditionalJointPdf {
                zone: "S4",
                given: "S3",
            },
        ),
    ],
};

/// Events, screening, every conditional probability and mission success, for
/// the Monte Carlo check and the report.
pub const EVALUATION: ValueId<PathEvaluationArtifact> = ValueId::new("evaluation");

/// The published ids of `example`.
pub fn ids(example: Example) -> &'static EvaluationIds {
    match example {
        Example::Chapter7Demo => &CHAPTER7_DEMO,
        Example::Collision => &COLLISION,
        Example::Sensing => &SENSING,
    }
}

/// One probability of Tables 8-1/8-2 by Algorithm 7.2 (as published) and by
/// the germ-space method (empty where the conditioning event was not
/// re-simulated, or has probability 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbabilityRow {
    /// e.g. `P(NF3 | NF2 ∩ NF1)`, `P(success)`.
    pub probability: String,
    pub algorithm_7_2: Option<f64>,
    /// The same probability of the PC surrogate, exactly (germ intervals).
    pub germ_space: Option<f64>,
}

impl ProbabilityRow {
    /// The Algorithm 7.2 value of `probability` among `rows`.
    pub fn find(rows: &[Self], probability: &str) -> Option<f64> {
        rows.iter()
            .find(|r| r.probability == probability)
            .and_then(|r| r.algorithm_7_2)
    }
}

/// The screening of one zone (Section 7.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScreeningRow {
    pub zone: String,
    /// `no-fly zone`, `final position` or `sensing target`.
    pub kind: String,
    pub envelope_conflict: YesNo,
    pub poi_x_m: Option<f64>,
    pub probability_at_poi: f64,
    pub kept: YesNo,
}

/// The path-evaluation step.
pub struct PathEvaluation;

/// The `evaluation` artifact: what the Monte Carlo check and the report need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathEvaluationArtifact {
    pub example: Example,
    pub mission_id: String,
    pub reconstruction: Reconstruction,
    /// Provenance of the vehicle model and of the mission geometry.
    pub notes: Vec<String>,
    pub screened: Vec<ScreenedZone>,
    pub events: Vec<PathEvent>,
    pub rows: Vec<TableRow>,
    pub success: f64,
    pub partial_success: Option<f64>,
    pub total_probability: TotalProbabilityCheck,
    /// Conditioning events not re-simulated (below the threshold) and their probability.
    pub unexpanded: Vec<(Vec<String>, f64)>,
    /// The same tree by the germ-space method (PC vehicles only).
    pub germ_space: Option<GermSpaceTree>,
}

impl Step for PathEvaluation {
    type Params = PathEvaluationParams;
    const KIND: &'static str = "path_evaluation";
    /// 3: the Eq 7-20 moment matching integrates with the project's one
    /// Gauss–Hermite rule (Christoffel weights), which moves Tables 8-1/8-2 by
    /// at most 2.2e-11.
    const VERSION: u32 = 3;
    const SUMMARY: &'static str =
        "Algorithms 7.1/7.2 and the germ-space method on one mission: POIs, conditional-probability tree, mission success (Ch. 7–8)";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::file(
                "mission",
                &["yaml", "yml"],
                "a mission file (data/missions/)",
            ),
            InputSpec::artifact(
                "controller",
                "the `controller` of step lqr (needed by closed-loop GenMAV missions)",
            )
            .optional(),
        ]
    }

    fn outputs(p: &PathEvaluationParams) -> Vec<OutputSpec> {
        let ids = ids(p.example);
        let mut out = vec![
            EVALUATION
                .output("events, screening, every conditional probability and mission success"),
            ids.probabilities
                .output("every probability of the conditional tree and the mission success"),
            ids.screening
                .output("screening of every zone: envelope conflict, POI, probability at the POI"),
        ];
        out.extend(
            ids.germ_orders
                .map(|t| t.output("the germ-space method's order convergence check")),
        );
        out.extend(ids.figures.iter().map(|f| f.id.output(f.caption)));
        out
    }

    fn run(p: &PathEvaluationParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let file = inputs.file("mission")?;
        let mission = parse_mission(file.text()?, &file.path)?;
        let controller: Option<Controller> = inputs.optional_value("controller")?;
        let (flight, mut notes) = build_flight(
            &mission,
            &file.path,
            controller.as_ref(),
            p.reconstruction == Reconstruction::PowerNormal,
            None,
        )?;
        let evaluation = evaluate_mission(flight.as_ref(), &mission, p.reconstruction)
            .with_context(|| format!("{}: Algorithm 7.2", file.path))?;
        notes.push(method_note(&evaluation, p.reconstruction));
        let rows = evaluation.tree.table_rows();
        let germ = germ_space_tree(
            &mission,
            &file.path,
            controller.as_ref(),
            &evaluation.tree.events,
            &TableProbabilities {
                rows: &rows,
                success: &mission.success.mission,
                partial: mission.success.partial.as_ref(),
            },
            OrderSearch {
                max_order: p.germ_max_order,
                tolerance: p.germ_order_tolerance,
                min_conditioning: mission.algorithm.min_conditioning_probability.value,
            },
        )
        .with_context(|| format!("{}: germ-space method", file.path))?;
        let artifact = artifact(p, &mission, &evaluation, notes.clone(), germ);

        let ids = ids(p.example);
        let mut out = Outputs::new();
        out.table(
            ids.probabilities,
            probability_table(p.example, &mission, &artifact, &notes),
        );
        out.table(
            ids.screening,
            screening_table(p.example, &mission, &evaluation, &notes),
        );
        if let (Some(id), Some(germ)) = (ids.germ_orders, &artifact.germ_space) {
            out.table(id, germ_order_table(id, germ, &notes));
        }
        let figures = FigureContext {
            mission: &mission,
            evaluation: &evaluation,
            zones: mission.zones(),
            footnote: footnote(&mission, file, controller.as_ref()),
            grid_points: p.pdf_grid_points.max(11),
            overlay_width: p.overlay_width_fraction,
        };
        for figure in ids.figures {
            out.figure(figure.id, figures.draw(figure)?);
        }
        out.value(EVALUATION, &artifact)?;
        Ok(out)
    }
}

/// The one-line provenance under every figure.
fn footnote(mission: &Mission, file: &InputFile, controller: Option<&Controller>) -> String {
    let model = match (&mission.vehicle, controller) {
        (Vehicle::GenMavClosedLoop(_), Some(c)) => c.vehicle.model.data_note.clone(),
        _ => "Section 7.3 point mass.".into(),
    };
    format!("{model} Mission geometry reconstructed: {}.", file.path)
}

fn method_note(evaluation: &MissionEvaluation, reconstruction: Reconstruction) -> String {
    let o = &evaluation.options;
    format!(
        "Reconstruction: {}; re-simulation from {} matched moments (Eq 7-20); crossing-time components {}; conditionals below {} are not re-simulated (printed –, counted 0).",
        match reconstruction {
            Reconstruction::Gaussian => "two-moment Gaussian (the dissertation's)",
            Reconstruction::PowerNormal =>
                "power-normal marginals from four moments with a Gaussian copula (Gaussian where the moments do not support it)",
        },
        o.matched_moments,
        match o.max_crossing_step_sd {
            Some(h) => format!("every {h} σ_x of the crossing variable (moments interpolated in time)"),
            None => "on the simulation grid (Eq 7-19 as printed)".into(),
        },
        o.min_conditioning_probability
    )
}

fn artifact(
    p: &PathEvaluationParams,
    mission: &Mission,
    evaluation: &MissionEvaluation,
    notes: Vec<String>,
    germ_space: Option<GermSpaceTree>,
) -> PathEvaluationArtifact {
    let tree = &evaluation.tree;
    let names = |set: &[usize]| -> Vec<String> {
        set.iter().map(|&k| tree.events[k].name.clone()).collect()
    };
    PathEvaluationArtifact {
        example: p.example,
        mission_id: mission.id.clone(),
        reconstruction: p.reconstruction,
        notes,
        screened: evaluation.screened.clone(),
        events: tree.events.clone(),
        rows: tree.table_rows(),
        success: tree.success_probability(&mission.success.mission),
        partial_success: mission
            .success
            .partial
            .as_ref()
            .map(|c| tree.success_probability(c)),
        total_probability: tree.total_probability_check(),
        unexpanded: tree
            .unexpanded
            .iter()
            .map(|(set, p)| (names(set), *p))
            .collect(),
        germ_space,
    }
}

/// Tables 8-1/8-2: every conditional in the dissertation's order, then success.
fn probability_table(
    example: Example,
    mission: &Mission,
    a: &PathEvaluationArtifact,
    notes: &[String],
) -> Table {
    let caption = match example {
        Example::Chapter7Demo => "Probabilities of the Section 7.3 demonstration (Eq 7-16)",
        Example::Collision => {
            "Probabilities calculated for collision example of path evaluation algorithm"
        }
        Example::Sensing => {
            "Probabilities calculated for sensing example of path evaluation algorithm"
        }
    };
    let mut algorithm: Vec<(String, Option<f64>)> = a
        .rows
        .iter()
        .map(|row| (row.label.clone(), row.probability))
        .collect();
    algorithm.push(("P(success)".into(), Some(a.success)));
    if let Some(partial) = a.partial_success {
        algorithm.push(("P(partial success)".into(), Some(partial)));
    }
    let germ = |label: &str| {
        a.germ_space.as_ref().and_then(|g| {
            g.values
                .iter()
                .find(|v| v.label == label)
                .and_then(|v| v.value)
        })
    };
    let rows: Vec<ProbabilityRow> = algorithm
        .into_iter()
        .map(|(label, value)| ProbabilityRow {
            germ_space: germ(&label),
            probability: label,
            algorithm_7_2: value,
        })
        .collect();
    let mut t = ids(example)
        .probabilities
        .table(caption, &rows)
        .with_precision("algorithm_7_2", Precision::Decimals(4))
        .with_precision("germ_space", Precision::Decimals(4))
        .note(format!(
            "Success: {} (inclusion–exclusion over the tree, Eq 7-15/7-16/8-11; chain rule for Eq 8-12).",
            criterion(&mission.success.mission)
        ));
    if let Some(partial) = &mission.success.partial {
        t = t.note(format!(
            "Partial success (Eq 8-13): {}.",
            criterion(partial)
        ));
    }
    t = coherence_notes(a).into_iter().fold(t, |t, n| t.note(n));
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}

/// The law of total probability over each method's tree.
fn coherence_notes(a: &PathEvaluationArtifact) -> Vec<String> {
    let mut notes = Vec::new();
    let check = &a.total_probability;
    notes.push(format!(
        "algorithm_7_2 (the dissertation's method): the law of total probability over the 2^{} event combinations gives atoms summing to {:.12}, smallest atom {:.3e} (negative mass {:.3e}){}.",
        a.events.len(),
        check.atom_sum,
        check.min_atom,
        check.negative_mass,
        if check.min_atom < -1e-12 {
            ": no joint distribution has these conditionals, because each re-simulation from matched moments (Eq 7-20) forgets the conditioned pdf beyond its moments"
        } else {
            ""
        }
    ));
    if let Some(g) = &a.germ_space {
        let c = g.probabilities.total_probability_check();
        notes.push(format!(
            "germ_space: every event is a set of germ values ξ of the order-{} PC surrogate (order chosen by the convergence check, {}), and every probability is the Gaussian measure of a union of {} ξ-intervals found by bisection; atoms sum to {:.12}, smallest atom {:.3e}: coherent by construction. Conditionals are empty where the conditioning set is empty.",
            g.order,
            if g.converged { "converged" } else { "NOT converged at the highest order tried" },
            g.probabilities.intervals.len(),
            c.atom_sum,
            c.min_atom
        ));
    }
    notes
}

/// The germ-space order convergence check.
fn germ_order_table(id: TableId<GermOrderRow>, g: &GermSpaceTree, notes: &[String]) -> Table {
    let t = id
        .table(
            format!(
                "Order convergence of the germ-space method: the largest change of any probability of the table from the order below; accepted at ≤ {}",
                g.tolerance
            ),
            &g.orders,
        )
        .with_precision("largest_change", Precision::Significant(3))
        .with_precision("success", Precision::Decimals(4))
        .note("The initial state keeps the mission's coefficients (orders beyond them are 0), so every order represents the same random model; the Monte Carlo of path_monte_carlo samples that model exactly. Conditionals whose conditioning probability is below the mission's min_conditioning_probability at either order are not part of the check.");
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}

/// A success criterion in words: the events required and those forbidden.
fn criterion(c: &SuccessCriterion) -> String {
    let mut s = format!("all of {:?}", c.required);
    if !c.forbidden.is_empty() {
        s.push_str(&format!(", none of {:?}", c.forbidden));
    }
    s
}

/// The screening of every zone of `mission`: envelope, POI, probability there.
fn screening_table(
    example: Example,
    mission: &Mission,
    evaluation: &MissionEvaluation,
    notes: &[String],
) -> Table {
    let o = &evaluation.options.screening;
    let rows: Vec<ScreeningRow> = mission
        .zones
        .iter()
        .zip(&evaluation.screened)
        .map(|(zone, s)| ScreeningRow {
            zone: s.name.clone(),
            kind: zone.kind.name().into(),
            envelope_conflict: s.envelope_conflict.into(),
            poi_x_m: s.poi_x_m,
            probability_at_poi: s.probability_at_poi,
            kept: s.kept.into(),
        })
        .collect();
    let caption = format!(
        "Screening of the zones of interest: mean ± {}σ envelope, then P(zone | x = x_POI) at {} candidate positions; kept at ≥ {}",
        o.envelope_sigma, o.poi_candidates, o.probability_threshold
    );
    let t = ids(example)
        .screening
        .table(caption, &rows)
        .with_precision("poi_x_m", Precision::Decimals(1))
        .with_precision("probability_at_poi", Precision::Significant(4));
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}
