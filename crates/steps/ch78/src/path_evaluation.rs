//! Step `path_evaluation`: Algorithm 7.2 on one mission of Chapters 7–8 —
//! screening, positions of interest, Algorithm 7.1 at each of them, the
//! truncated and renormalized pdfs, their projection back onto PC initial
//! conditions (Eq 7-20), the re-simulations and the conditional-probability
//! tree with mission success (Eq 7-13…7-16, 8-11…8-13). One kind for the three
//! examples: the `example` parameter fixes the artifact ids (Figs 7-7…7-12;
//! Figs 8-2…8-8 and Table 8-1; Figs 8-9…8-13 and Table 8-2).

use super::lqr::Controller;
use anyhow::Context;
use mavpc_aero::missions::{
    evaluate_mission, parse_mission, path_variables, FigureAxes, Mission, MissionEvaluation,
    MissionFlight, PcClosedLoopFlight, PointMassFlight, Vehicle,
};
use mavpc_engine::{InputFile, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::control::parametric_tracking_loop;
use mavpc_numerics::probability::{
    crossing_time_pdf, reconstruct, Bound, MomentTrajectory, PathEvent, PoiDistribution,
    Reconstruction, Region, ScreenedZone, TableRow, TotalProbabilityCheck, Zone, ZoneKind,
};
use mavpc_render::figures::{Figure, Legend, Panel, Series, SeriesKind};
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

/// Which of the dissertation's examples a mission file is evaluated as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Example {
    /// Section 7.3: two no-fly zones and a final position (Figs 7-7…7-12).
    Chapter7Demo,
    /// Section 8.3: collision avoidance (Figs 8-2…8-8, Table 8-1).
    Collision,
    /// Section 8.4: target sensing (Figs 8-9…8-13, Table 8-2, Eq 8-13).
    Sensing,
}

impl Example {
    /// Prefix of the ids of the tables the dissertation does not number.
    pub fn prefix(self) -> &'static str {
        match self {
            Self::Chapter7Demo => "ch7_demo",
            Self::Collision => "ch8_collision",
            Self::Sensing => "ch8_sensing",
        }
    }

    /// The probability table (Table 8-1, Table 8-2; Section 7.3 prints none).
    fn probability_table(self) -> String {
        match self {
            Self::Chapter7Demo => "ch7_demo_probabilities".into(),
            Self::Collision => "table_8_1".into(),
            Self::Sensing => "table_8_2".into(),
        }
    }

    /// The figure ids with the dissertation's captions.
    fn figures(self) -> &'static [(&'static str, &'static str)] {
        match self {
            Self::Chapter7Demo => &[
                ("fig_7_7", "Time PDF"),
                ("fig_7_8", "X conditional Y PDF"),
                ("fig_7_9", "Probability of entering first no-fly zone demonstration"),
                ("fig_7_10", "Probability of entering second no-fly zone demonstration"),
                ("fig_7_11", "Probability of reaching final position demonstration"),
                (
                    "fig_7_12",
                    "Normalized pdf of y position at x_POI1 conditional upon conflict with NF1",
                ),
            ],
            Self::Collision => &[
                ("fig_8_2", "Environment and vehicle mean path"),
                ("fig_8_3", "Probability density functions at all possible collisions"),
                (
                    "fig_8_4",
                    "Joint pdf of φ and y position conditional on aircraft at x_POI1",
                ),
                (
                    "fig_8_5",
                    "Renormalized joint pdf of φ and y position conditional on conflict with NF1",
                ),
                (
                    "fig_8_6",
                    "Lateral position pdfs at NF2, NF3 and desired final position conditional upon conflict with NF1",
                ),
                (
                    "fig_8_7",
                    "Lateral position pdf at NF3 and desired final position conditional upon conflict with NF2",
                ),
                (
                    "fig_8_8",
                    "Lateral position pdf at desired final position conditional upon conflict with NF3",
                ),
            ],
            Self::Sensing => &[
                ("fig_8_9", "Environment and vehicle mean path"),
                (
                    "fig_8_10",
                    "Longitudinal positions most likely to result in successful sensing",
                ),
                (
                    "fig_8_11",
                    "PDF of aircraft lateral position and roll angle at x_POI1",
                ),
                (
                    "fig_8_12",
                    "PDF of aircraft lateral position and roll angle at x_POI3",
                ),
                (
                    "fig_8_13",
                    "PDF of aircraft lateral position and roll angle at x_POI4 conditional upon successful sensing of target 3",
                ),
            ],
        }
    }
}

mavpc_engine::step_params! {
    /// Parameters of `path_evaluation`.
    pub struct PathEvaluationParams {
        /// The example the mission file is evaluated as (fixes the artifact ids):
        /// `chapter7_demo` (Figs 7-7…7-12), `collision` (Figs 8-2…8-8,
        /// Table 8-1) or `sensing` (Figs 8-9…8-13, Table 8-2).
        example: Example = Example::Collision, unit "";
        /// How the joint pdfs are rebuilt from the moments: `gaussian` (two
        /// moments, the dissertation's choice) or `power_normal` (mean, variance,
        /// skewness and kurtosis per variable with a Gaussian copula, used for a
        /// variable only where those moments admit a monotone cubic transform;
        /// elsewhere it falls back to Gaussian).
        reconstruction: Reconstruction = Reconstruction::Gaussian, unit "";
        /// Points per axis of the pdf curves and heatmaps in the figures.
        pdf_grid_points: usize = 121, unit "1";
        /// Width of a pdf drawn over the map at its POI, as a fraction of the
        /// x-axis width at the density's maximum (display only).
        overlay_width_fraction: f64 = 0.08, unit "1";
    }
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
}

impl Step for PathEvaluation {
    type Params = PathEvaluationParams;
    const KIND: &'static str = "path_evaluation";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "Algorithms 7.1/7.2 on one mission: POIs, conditional-probability tree, mission success (Ch. 7–8)";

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
        let prefix = p.example.prefix();
        let mut out = vec![
            OutputSpec::internal(
                "evaluation",
                "events, screening, every conditional probability and mission success",
            ),
            OutputSpec::table(
                &p.example.probability_table(),
                "every probability of the conditional tree and the mission success",
            ),
            OutputSpec::table(
                &format!("{prefix}_screening"),
                "screening of every zone: envelope conflict, POI, probability at the POI",
            ),
        ];
        out.extend(
            p.example
                .figures()
                .iter()
                .map(|(id, doc)| OutputSpec::figure(id, *doc)),
        );
        out
    }

    fn run(p: &PathEvaluationParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let file = inputs.file("mission")?;
        let mission = parse_mission(file.text()?, &file.path)?;
        let controller: Option<Controller> = inputs.optional_value("controller")?;
        let (flight, mut notes) = build_flight(
            &mission,
            file,
            controller.as_ref(),
            p.reconstruction == Reconstruction::PowerNormal,
        )?;
        let evaluation = evaluate_mission(flight.as_ref(), &mission, p.reconstruction)
            .with_context(|| format!("{}: Algorithm 7.2", file.path))?;
        notes.push(method_note(&evaluation, p.reconstruction));
        let ctx = FigureContext {
            mission: &mission,
            evaluation: &evaluation,
            zones: mission.zones(),
            footnote: footnote(&mission, file, controller.as_ref()),
            grid_points: p.pdf_grid_points.max(11),
            overlay_width: p.overlay_width_fraction,
        };
        let artifact = artifact(p, &mission, &evaluation, notes.clone());
        let mut out = Outputs::new();
        out.table(
            &p.example.probability_table(),
            probability_table(p.example, &mission, &artifact, &notes),
        );
        out.table(
            &format!("{}_screening", p.example.prefix()),
            screening_table(&mission, &evaluation, &notes),
        );
        for (id, figure) in figures(p.example, &ctx)? {
            out.figure(id, figure);
        }
        out.value("evaluation", &artifact)?;
        Ok(out)
    }
}

/// The vehicle of `mission` and the provenance notes of its model and geometry.
pub(super) fn build_flight(
    mission: &Mission,
    file: &InputFile,
    controller: Option<&Controller>,
    higher_moments: bool,
) -> anyhow::Result<(Box<dyn MissionFlight>, Vec<String>)> {
    let geometry = format!(
        "Mission geometry from {}: reconstructed from the dissertation's figure axes and text (see the file), so probabilities compare with the published ones only qualitatively.",
        file.path
    );
    match &mission.vehicle {
        Vehicle::ConstantVelocity {
            speed_m_s,
            initial_state,
        } => {
            let flight = PointMassFlight::new(speed_m_s.value, initial_state, mission.time_grid())
                .with_context(|| format!("{}: the constant-velocity vehicle", file.path))?;
            let note = format!(
                "Vehicle: the constant-velocity point mass of Section 7.3 at {} m/s with Gaussian (u, v), propagated exactly (no aerodynamic model, no tunnel data).",
                speed_m_s.value
            );
            Ok((Box::new(flight), vec![note, geometry]))
        }
        Vehicle::GenMavClosedLoop(vehicle) => {
            let controller = controller.ok_or_else(|| {
                anyhow::anyhow!(
                    "{}: a closed-loop GenMAV mission needs the `controller` input (lqr.controller)",
                    file.path
                )
            })?;
            let v = &controller.vehicle;
            let closed_loop =
                parametric_tracking_loop(&v.model.model, &controller.gains, &v.reference_flight)?;
            let heading = mission
                .heading_signal()
                .ok_or_else(|| anyhow::anyhow!("{}: no heading command", file.path))?;
            let flight = PcClosedLoopFlight::new(
                closed_loop,
                v.turbulence_mean_pct,
                v.turbulence_sd_pct,
                v.pc_order,
                heading,
                mission.time_grid(),
                &vehicle.initial_conditions,
                higher_moments,
            )
            .with_context(|| format!("{}: the PC closed loop", file.path))?;
            let note = format!(
                "Vehicle: {} under the Eq 8-9 tracker with the Eq 3-56 kinematics, expanded in He_0…He_{} of I ~ N({}, {}²) % (Eq 8-10). {}",
                v.model.equation, v.pc_order, v.turbulence_mean_pct, v.turbulence_sd_pct, v.model.data_note
            );
            Ok((Box::new(flight), vec![note, geometry]))
        }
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
        Example::Chapter7Demo => {
            "Probabilities of the Section 7.3 demonstration (Eq 7-16)".to_owned()
        }
        Example::Collision => {
            "Probabilities calculated for collision example of path evaluation algorithm".to_owned()
        }
        Example::Sensing => {
            "Probabilities calculated for sensing example of path evaluation algorithm".to_owned()
        }
    };
    let mut t = Table::new(caption, &["probability", "value"])
        .with_precision("value", Precision::Decimals(4));
    for row in &a.rows {
        t.push(vec![row.label.as_str().into(), row.probability.into()]);
    }
    t.push(vec!["P(success)".into(), a.success.into()]);
    if let Some(partial) = a.partial_success {
        t.push(vec!["P(partial success)".into(), partial.into()]);
    }
    let criterion = |c: &mavpc_numerics::probability::SuccessCriterion| {
        let mut s = format!("all of {:?}", c.required);
        if !c.forbidden.is_empty() {
            s.push_str(&format!(", none of {:?}", c.forbidden));
        }
        s
    };
    let mut t = t.note(format!(
        "Success: {} (inclusion–exclusion over the tree, Eq 7-15/7-16/8-11; chain rule for Eq 8-12).",
        criterion(&mission.success.mission)
    ));
    if let Some(partial) = &mission.success.partial {
        t = t.note(format!(
            "Partial success (Eq 8-13): {}.",
            criterion(partial)
        ));
    }
    t = t.note(format!(
        "Law of total probability over the 2^{} event combinations: atoms sum to {:.12}, smallest atom {:.3e} (negative mass {:.3e}).",
        a.events.len(),
        a.total_probability.atom_sum,
        a.total_probability.min_atom,
        a.total_probability.negative_mass
    ));
    for n in notes {
        t = t.note(n.as_str());
    }
    t
}

fn screening_table(mission: &Mission, evaluation: &MissionEvaluation, notes: &[String]) -> Table {
    let o = &evaluation.options.screening;
    let mut t = Table::new(
        format!(
            "Screening of the zones of interest: mean ± {}σ envelope, then P(zone | x = x_POI) at {} candidate positions; kept at ≥ {}",
            o.envelope_sigma, o.poi_candidates, o.probability_threshold
        ),
        &[
            "zone",
            "kind",
            "envelope_conflict",
            "poi_x_m",
            "probability_at_poi",
            "kept",
        ],
    )
    .with_precision("poi_x_m", Precision::Decimals(1))
    .with_precision("probability_at_poi", Precision::Significant(4));
    for (zone, s) in mission.zones.iter().zip(&evaluation.screened) {
        t.push(vec![
            s.name.as_str().into(),
            kind_name(zone.kind).into(),
            yes_no(s.envelope_conflict).into(),
            s.poi_x_m.into(),
            s.probability_at_poi.into(),
            yes_no(s.kept).into(),
        ]);
    }
    notes.iter().fold(t, |t, n| t.note(n.as_str()))
}

pub(super) fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn kind_name(kind: ZoneKind) -> &'static str {
    match kind {
        ZoneKind::NoFly => "no-fly zone",
        ZoneKind::FinalPosition => "final position",
        ZoneKind::SensingTarget => "sensing target",
    }
}

/// What the figure builders share.
struct FigureContext<'a> {
    mission: &'a Mission,
    evaluation: &'a MissionEvaluation,
    zones: Vec<Zone>,
    footnote: String,
    grid_points: usize,
    overlay_width: f64,
}

/// Palette index per zone kind, and for the mean path and pdfs.
const ZONE_COLORS: [(ZoneKind, usize); 3] = [
    (ZoneKind::NoFly, 6),
    (ZoneKind::FinalPosition, 2),
    (ZoneKind::SensingTarget, 2),
];
const PATH_COLOR: usize = 0;
const ENVELOPE_COLOR: usize = 5;
const PDF_COLOR: usize = 1;
/// Heatmap cells below this fraction of the peak density are left blank.
const HEATMAP_FLOOR: f64 = 1e-3;
const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

impl FigureContext<'_> {
    fn axes(&self, id: &str) -> Option<&FigureAxes> {
        self.mission.figures.get(id)
    }

    /// A panel with the mission file's axis ranges and labels for `id`, or the defaults.
    fn panel(&self, id: &str, title: &str, x_label: &str, y_label: &str) -> Panel {
        match self.axes(id) {
            Some(a) => Panel::new(title, a.x_label.as_str(), a.y_label.as_str())
                .x_range(a.x[0], a.x[1])
                .y_range(a.y[0], a.y[1]),
            None => Panel::new(title, x_label, y_label),
        }
    }

    fn event_index(&self, name: &str) -> Option<usize> {
        self.evaluation
            .tree
            .events
            .iter()
            .position(|e| e.name == name)
    }

    /// The distribution of the path variables at the POI of `event`: the
    /// figures need x, y and roll only, so only those are reconstructed.
    /// Returns it with the trajectory of those variables it was built on.
    fn poi(
        &self,
        trajectory: &MomentTrajectory,
        event: usize,
    ) -> anyhow::Result<(PoiDistribution, MomentTrajectory)> {
        let vars = path_variables();
        let mut names = vec![vars.x.as_str(), vars.y.as_str()];
        if trajectory.index_of(&vars.roll).is_ok() {
            names.push(vars.roll.as_str());
        }
        let marginal = trajectory.select(&names)?;
        let poi = PoiDistribution::new(
            &marginal,
            0,
            self.evaluation.tree.events[event].poi_x_m,
            &self.evaluation.options.crossing(),
        )?;
        Ok((poi, marginal))
    }

    /// Mean and standard deviation of `variable` given x = x_POI.
    fn conditional_moments(
        &self,
        poi: &PoiDistribution,
        trajectory: &MomentTrajectory,
        variable: &str,
    ) -> anyhow::Result<(f64, f64)> {
        let everywhere = Region::single(vec![Bound {
            variable: variable.into(),
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        }]);
        let s = poi.condition(&everywhere, &trajectory.variables, 2, 0.0)?;
        let j = trajectory.index_of(variable)?;
        Ok((s.mean[j], s.covariance[(j, j)].max(0.0).sqrt()))
    }

    fn zone_series(&self) -> Vec<Series> {
        let mut labelled: Vec<ZoneKind> = Vec::new();
        self.zones
            .iter()
            .map(|z| {
                let label = if labelled.contains(&z.kind) {
                    String::new()
                } else {
                    labelled.push(z.kind);
                    kind_name(z.kind).to_owned()
                };
                let color = ZONE_COLORS
                    .iter()
                    .find(|(k, _)| *k == z.kind)
                    .map_or(6, |(_, c)| *c);
                Series::new(
                    label,
                    SeriesKind::Rect {
                        x: z.x_range_m,
                        y: z.y_range_m,
                        filled: false,
                    },
                )
                .color(color)
            })
            .collect()
    }

    fn mean_path(&self, trajectory: &MomentTrajectory, label: &str) -> anyhow::Result<Series> {
        let vars = path_variables();
        let (ix, iy) = (trajectory.index_of(&vars.x)?, trajectory.index_of(&vars.y)?);
        let x: Vec<f64> = trajectory.means.iter().map(|m| m[ix]).collect();
        let y: Vec<f64> = trajectory.means.iter().map(|m| m[iy]).collect();
        Ok(Series::line(label, &x, &y).color(PATH_COLOR))
    }

    /// The screening envelope mean ± kσ of y along the mean path.
    fn envelope(&self, trajectory: &MomentTrajectory) -> anyhow::Result<Series> {
        let vars = path_variables();
        let (ix, iy) = (trajectory.index_of(&vars.x)?, trajectory.index_of(&vars.y)?);
        let k = self.evaluation.options.screening.envelope_sigma;
        let x: Vec<f64> = trajectory.means.iter().map(|m| m[ix]).collect();
        let sd = |c: &mavpc_numerics::linsys::Matrix| c[(iy, iy)].max(0.0).sqrt();
        let lo: Vec<f64> = trajectory
            .means
            .iter()
            .zip(&trajectory.covariances)
            .map(|(m, c)| m[iy] - k * sd(c))
            .collect();
        let hi: Vec<f64> = trajectory
            .means
            .iter()
            .zip(&trajectory.covariances)
            .map(|(m, c)| m[iy] + k * sd(c))
            .collect();
        Ok(Series::band(format!("mean ± {k}σ of y"), &x, &lo, &hi).color(ENVELOPE_COLOR))
    }

    /// The pdf of y given x = x_POI drawn sideways at x_POI (Figs 7-9…7-11, 8-3).
    fn overlay(
        &self,
        trajectory: &MomentTrajectory,
        event: usize,
        x_width: f64,
        label: &str,
    ) -> anyhow::Result<Vec<Series>> {
        let (poi, marginal) = self.poi(trajectory, event)?;
        let vars = path_variables();
        let iy = marginal.index_of(&vars.y)?;
        let (mean, sd) = self.conditional_moments(&poi, &marginal, &vars.y)?;
        let y = linspace(mean - 4.0 * sd, mean + 4.0 * sd, self.grid_points);
        let f: Vec<f64> = y.iter().map(|&v| poi.marginal_pdf(iy, v)).collect();
        let peak = f.iter().copied().fold(0.0, f64::max);
        let x_poi = self.evaluation.tree.events[event].poi_x_m;
        let scale = if peak > 0.0 {
            self.overlay_width * x_width / peak
        } else {
            0.0
        };
        let x: Vec<f64> = f.iter().map(|v| x_poi + scale * v).collect();
        Ok(vec![
            Series::line(label, &x, &y).color(PDF_COLOR),
            Series::new("", SeriesKind::VLine { x: x_poi })
                .color(PDF_COLOR)
                .dotted(),
        ])
    }

    /// A map: zones, the mean path of the node conditioned on `given`, and
    /// the pdfs of y at the POIs of `events`.
    fn map(
        &self,
        id: &str,
        title: &str,
        given: &[usize],
        events: &[usize],
        envelope: bool,
    ) -> anyhow::Result<Panel> {
        let mut panel = self
            .panel(id, title, "X position (m)", "Y position (m)")
            .legend(Legend::UpperLeft);
        let Some(trajectory) = self.evaluation.trajectory(given) else {
            anyhow::bail!("no trajectory for the node {given:?}")
        };
        if envelope {
            panel.push(self.envelope(trajectory)?);
        }
        for s in self.zone_series() {
            panel.push(s);
        }
        panel.push(self.mean_path(trajectory, "mean path")?);
        let x_width = panel.x.range.map_or_else(
            || {
                let lo = self
                    .zones
                    .iter()
                    .map(|z| z.x_range_m[0])
                    .fold(0.0, f64::min);
                let hi = self
                    .zones
                    .iter()
                    .map(|z| z.x_range_m[1])
                    .fold(0.0, f64::max);
                hi - lo
            },
            |r| r[1] - r[0],
        );
        for (i, &e) in events.iter().enumerate() {
            let label = if i == 0 { "pdf of y at x_POI" } else { "" };
            for s in self.overlay(trajectory, e, x_width, label)? {
                panel.push(s);
            }
        }
        Ok(panel)
    }

    /// Joint pdf of roll (deg) and y given x = x_POI of `event` on the node
    /// `given`, optionally truncated to the event's region and renormalized.
    fn joint_pdf_panel(
        &self,
        title: &str,
        given: &[usize],
        event: usize,
        truncated: bool,
    ) -> anyhow::Result<Panel> {
        let trajectory = self
            .evaluation
            .trajectory(given)
            .ok_or_else(|| anyhow::anyhow!("no trajectory for the node {given:?}"))?;
        let vars = path_variables();
        let (poi, marginal) = self.poi(trajectory, event)?;
        let (iy, ir) = (marginal.index_of(&vars.y)?, marginal.index_of(&vars.roll)?);
        let (my, sy) = self.conditional_moments(&poi, &marginal, &vars.y)?;
        let (mr, sr) = self.conditional_moments(&poi, &marginal, &vars.roll)?;
        let zone = &self.zones[self.zone_index(event)];
        let (mut y_lo, mut y_hi) = (my - 4.0 * sy, my + 4.0 * sy);
        let (mut r_lo, mut r_hi) = (mr - 4.0 * sr, mr + 4.0 * sr);
        let region = &self.evaluation.tree.events[event].region;
        let probability = if truncated {
            y_lo = y_lo.max(zone.y_range_m[0]);
            y_hi = y_hi.min(zone.y_range_m[1]);
            if let Some([lo, hi]) = zone.roll_range_rad {
                r_lo = r_lo.max(lo);
                r_hi = r_hi.min(hi);
            }
            poi.region_probability(region, &marginal.variables)?
        } else {
            1.0
        };
        let y = linspace(y_lo, y_hi, self.grid_points);
        let roll = linspace(r_lo, r_hi, self.grid_points);
        let z: Vec<Vec<f64>> = y
            .iter()
            .map(|&yv| {
                roll.iter()
                    .map(|&rv| {
                        let inside = !truncated
                            || region.contains(|name| if name == vars.y { yv } else { rv });
                        if inside && probability > 0.0 {
                            poi.joint_pdf(iy, ir, yv, rv) / probability / DEG_PER_RAD
                        } else {
                            0.0
                        }
                    })
                    .collect()
            })
            .collect();
        let peak = z.iter().flatten().copied().fold(0.0, f64::max);
        let z: Vec<Vec<f64>> = z
            .into_iter()
            .map(|row| {
                row.into_iter()
                    .map(|v| if v < HEATMAP_FLOOR * peak { 0.0 } else { v })
                    .collect()
            })
            .collect();
        let roll_deg: Vec<f64> = roll.iter().map(|r| r * DEG_PER_RAD).collect();
        let mut panel = Panel::new(title, "Roll angle (deg)", "Y position (m)")
            .legend(Legend::UpperRight)
            .with(Series::new(
                "",
                SeriesKind::Heatmap {
                    x: roll_deg,
                    y: y.clone(),
                    z,
                },
            ));
        let roll_bounds = zone
            .roll_range_rad
            .map_or([r_lo, r_hi], |r| r)
            .map(|r| r * DEG_PER_RAD);
        panel.push(
            Series::new(
                format!("{} bounds", zone.name),
                SeriesKind::Rect {
                    x: roll_bounds,
                    y: zone.y_range_m,
                    filled: false,
                },
            )
            .color(3),
        );
        Ok(panel
            .x_range(r_lo * DEG_PER_RAD, r_hi * DEG_PER_RAD)
            .y_range(y[0], y[y.len() - 1]))
    }

    fn zone_index(&self, event: usize) -> usize {
        let name = &self.evaluation.tree.events[event].name;
        self.zones.iter().position(|z| &z.name == name).unwrap_or(0)
    }

    fn figure(&self, caption: String, panel: Panel) -> Figure {
        Figure::single(caption, panel).with_footnote(self.footnote.clone())
    }

    /// A figure that cannot be drawn because a zone was screened out or a
    /// conditional was not computed: an empty map saying why.
    fn missing(&self, id: &str, caption: &str, why: String) -> Figure {
        let panel = self.panel(id, &why, "X position (m)", "Y position (m)");
        let panel = self.zone_series().into_iter().fold(panel, |p, s| p.with(s));
        self.figure(format!("{caption} (not drawn: {why})"), panel)
    }
}

fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1).max(1) as f64)
        .collect()
}

/// The figures of `example`, in its declared order.
fn figures(example: Example, ctx: &FigureContext) -> anyhow::Result<Vec<(&'static str, Figure)>> {
    let mut out = Vec::new();
    for &(id, doc) in example.figures() {
        out.push((id, figure(example, id, doc, ctx)?));
    }
    Ok(out)
}

fn figure(
    example: Example,
    id: &'static str,
    caption: &str,
    ctx: &FigureContext,
) -> anyhow::Result<Figure> {
    let events = &ctx.evaluation.tree.events;
    let all: Vec<usize> = (0..events.len()).collect();
    let need = |name: &str| {
        ctx.event_index(name)
            .ok_or_else(|| format!("zone {name} is not an event after screening"))
    };
    // The node conditioned on `name`, if it was re-simulated.
    let node = |name: &str| -> Result<Vec<usize>, String> {
        let k = need(name)?;
        ctx.evaluation
            .trajectory(&[k])
            .map(|_| vec![k])
            .ok_or_else(|| format!("P({name}) is below the conditioning threshold"))
    };
    let later = |k: usize| -> Vec<usize> { ((k + 1)..events.len()).collect() };
    let probability = |k: usize, given: &[usize]| ctx.evaluation.tree.conditional(k, given);
    let root = ctx
        .evaluation
        .trajectory(&[])
        .expect("the root trajectory is stored");
    let done = |panel: Panel| Ok(ctx.figure(caption.to_owned(), panel));
    let result: Result<anyhow::Result<Figure>, String> = match (example, id) {
        (Example::Chapter7Demo, "fig_7_7") => need("NF1").map(|k| -> anyhow::Result<Figure> {
            let vars = path_variables();
            let states = reconstruct(root, ctx.evaluation.options.reconstruction)?;
            let pdf = crossing_time_pdf(&states, root.index_of(&vars.x)?, events[k].poi_x_m)?;
            let title = format!(
                "P(t_c = t_i), Eq 7-19 on the grid, at x_POI = {:.2} m of NF1 (Σ = {:.6})",
                events[k].poi_x_m,
                pdf.probability.iter().sum::<f64>()
            );
            done(
                ctx.panel(id, &title, "Crossing time (s)", "Probability")
                    .legend(Legend::Hidden)
                    .with(
                        Series::line("P(t_c = t_i)", &pdf.times_s, &pdf.probability)
                            .color(PDF_COLOR),
                    ),
            )
        }),
        (Example::Chapter7Demo, "fig_7_8" | "fig_7_12") => {
            need("NF1").map(|k| -> anyhow::Result<Figure> {
                let vars = path_variables();
                let (poi, marginal) = ctx.poi(root, k)?;
                let iy = marginal.index_of(&vars.y)?;
                let zone = &ctx.zones[ctx.zone_index(k)];
                let truncated = id == "fig_7_12";
                let p_nf1 = poi.region_probability(&events[k].region, &marginal.variables)?;
                let (lo, hi, divisor) = match ctx.axes(id) {
                    _ if truncated => (zone.y_range_m[0], zone.y_range_m[1], p_nf1),
                    Some(a) => (a.x[0], a.x[1], 1.0),
                    None => {
                        let (m, s) = ctx.conditional_moments(&poi, &marginal, &vars.y)?;
                        (m - 4.0 * s, m + 4.0 * s, 1.0)
                    }
                };
                let y = linspace(lo, hi, ctx.grid_points);
                let f: Vec<f64> = y
                    .iter()
                    .map(|&v| poi.marginal_pdf(iy, v) / divisor)
                    .collect();
                let title = if truncated {
                    format!(
                        "f(y | x = x_POI, {lo} ≤ y ≤ {hi}) = f(y | x = x_POI)/P(NF1), P(NF1) = {p_nf1:.4}"
                    )
                } else {
                    format!(
                        "f(y | x = x_POI) at x_POI = {:.2} m of NF1 (Algorithm 7.1)",
                        events[k].poi_x_m
                    )
                };
                done(
                    ctx.panel(id, &title, "Y position (m)", "Probability density (1/m)")
                        .legend(Legend::Hidden)
                        .with(Series::line("pdf", &y, &f).color(PDF_COLOR)),
                )
            })
        }
        (Example::Chapter7Demo, "fig_7_9" | "fig_7_10" | "fig_7_11") => {
            let name = match id {
                "fig_7_9" => "NF1",
                "fig_7_10" => "NF2",
                _ => "RFP",
            };
            need(name).map(|k| -> anyhow::Result<Figure> {
                let title = format!(
                    "P({name}) = {:.4} at x_POI = {:.2} m",
                    probability(k, &[]).unwrap_or(0.0),
                    events[k].poi_x_m
                );
                done(ctx.map(id, &title, &[], &[k], false)?)
            })
        }
        (Example::Collision, "fig_8_2") | (Example::Sensing, "fig_8_9") => Ok(done(ctx.map(
            id,
            "Zones, mean path and the screening envelope",
            &[],
            &[],
            true,
        )?)),
        (Example::Collision, "fig_8_3") => Ok(done(ctx.map(
            id,
            "pdf of y at the POI of every zone kept by the screening",
            &[],
            &all,
            false,
        )?)),
        (Example::Sensing, "fig_8_10") => {
            let mut panel = ctx.map(id, "x_POI of every target (dashed)", &[], &[], false)?;
            for (i, e) in events.iter().enumerate() {
                panel.push(
                    Series::new(
                        if i == 0 { "x_POI" } else { "" },
                        SeriesKind::VLine { x: e.poi_x_m },
                    )
                    .color(PDF_COLOR)
                    .dashed(),
                );
            }
            Ok(done(panel))
        }
        (Example::Collision, "fig_8_4" | "fig_8_5") => {
            need("NF1").map(|k| -> anyhow::Result<Figure> {
                let truncated = id == "fig_8_5";
                let title = if truncated {
                    "f(φ, y | x = x_POI1, NF1) per deg·m"
                } else {
                    "f(φ, y | x = x_POI1) per deg·m"
                };
                done(ctx.joint_pdf_panel(title, &[], k, truncated)?)
            })
        }
        (Example::Collision, "fig_8_6" | "fig_8_7" | "fig_8_8") => {
            let name = match id {
                "fig_8_6" => "NF1",
                "fig_8_7" => "NF2",
                _ => "NF3",
            };
            node(name).map(|given| -> anyhow::Result<Figure> {
                let title = format!("Re-simulated (Eq 7-20) from conflict with {name}");
                done(ctx.map(id, &title, &given, &later(given[0]), false)?)
            })
        }
        (Example::Sensing, "fig_8_11" | "fig_8_12") => {
            let name = if id == "fig_8_11" { "S1" } else { "S3" };
            need(name).map(|k| -> anyhow::Result<Figure> {
                let title = format!(
                    "f(φ, y | x = x_POI of {name}) per deg·m; P({name}) = {:.4}",
                    probability(k, &[]).unwrap_or(0.0)
                );
                done(ctx.joint_pdf_panel(&title, &[], k, false)?)
            })
        }
        (Example::Sensing, "fig_8_13") => node("S3").and_then(|given| {
            need("S4").map(|k| -> anyhow::Result<Figure> {
                let title = format!(
                    "f(φ, y | x = x_POI of S4, S3) per deg·m; P(S4 | S3) = {:.4}",
                    probability(k, &given).unwrap_or(0.0)
                );
                done(ctx.joint_pdf_panel(&title, &given, k, false)?)
            })
        }),
        _ => unreachable!("figure {id} is not declared for {example:?}"),
    };
    match result {
        Ok(figure) => figure,
        Err(why) => Ok(ctx.missing(id, caption, why)),
    }
}
