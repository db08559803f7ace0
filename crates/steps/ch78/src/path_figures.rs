//! The figures of step `path_evaluation` (Figs 7-7…7-12, 8-2…8-13): maps of
//! the zones with the mean path and the pdfs of y at the positions of
//! interest, the crossing-time probabilities of Eq 7-19, the pdfs of y given
//! x = x_POI (Algorithm 7.1) and the joint pdfs of roll and y, each drawn on
//! the node of the conditional-probability tree it belongs to.

use mavpc_aero::missions::{path_variables, FigureAxes, Mission, MissionEvaluation};
use mavpc_engine::FigureId;
use mavpc_numerics::probability::{
    crossing_time_pdf, reconstruct, Bound, MomentTrajectory, PoiDistribution, Region, Zone,
    ZoneKind,
};
use mavpc_render::figures::{Figure, Legend, Panel, Series, SeriesKind};

/// One figure of an example: its id, the dissertation's caption and what it shows.
pub struct PathFigure {
    pub id: FigureId,
    pub caption: &'static str,
    pub(crate) drawing: Drawing,
}

impl PathFigure {
    pub(crate) const fn new(id: FigureId, caption: &'static str, drawing: Drawing) -> Self {
        Self {
            id,
            caption,
            drawing,
        }
    }
}

/// What a figure shows; zones are named as in the mission file.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Drawing {
    /// Fig 7-7: P(t_c = t_i) of Eq 7-19 at the POI of `zone`.
    CrossingTime { zone: &'static str },
    /// Figs 7-8/7-12: f(y | x = x_POI) at the POI of `zone`, or (`truncated`)
    /// its part inside the zone renormalized by the zone's probability.
    LateralPdf { zone: &'static str, truncated: bool },
    /// Figs 7-9…7-11: the map with the pdf of y at the POI of `zone`.
    ZonePdf { zone: &'static str },
    /// Figs 8-2/8-9: the zones, the mean path and the screening envelope.
    Environment,
    /// Fig 8-3: the map with the pdf of y at the POI of every zone kept.
    EveryZonePdf,
    /// Fig 8-10: the map with the x_POI of every target.
    PositionsOfInterest,
    /// Figs 8-4/8-5: the joint pdf of roll and y at the POI of `zone`, or
    /// (`truncated`) inside the zone and renormalized.
    JointPdf { zone: &'static str, truncated: bool },
    /// Figs 8-6…8-8: the node re-simulated (Eq 7-20) from the conflict with
    /// `zone`, with the pdfs of y at the POIs of the later zones.
    Resimulated { zone: &'static str },
    /// Figs 8-11/8-12: the joint pdf of roll and y at the POI of `zone`, with
    /// the zone's probability.
    TargetJointPdf { zone: &'static str },
    /// Fig 8-13: the joint pdf of roll and y at the POI of `zone` on the node
    /// re-simulated from `given`, with the conditional probability.
    ConditionalJointPdf {
        zone: &'static str,
        given: &'static str,
    },
}

/// A figure's panel, or why it cannot be drawn (a zone screened out, a
/// conditional below the threshold).
type Drawn = Result<anyhow::Result<Panel>, String>;

/// What the figure builders share.
pub(super) struct FigureContext<'a> {
    pub(super) mission: &'a Mission,
    pub(super) evaluation: &'a MissionEvaluation,
    pub(super) zones: Vec<Zone>,
    pub(super) footnote: String,
    pub(super) grid_points: usize,
    pub(super) overlay_width: f64,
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
    /// `figure` drawn, or an empty map saying why it cannot be.
    pub(super) fn draw(&self, figure: &PathFigure) -> anyhow::Result<Figure> {
        let id = figure.id.id();
        let drawn: Drawn = match figure.drawing {
            Drawing::CrossingTime { zone } => self.crossing_time(id, zone),
            Drawing::LateralPdf { zone, truncated } => self.lateral_pdf(id, zone, truncated),
            Drawing::ZonePdf { zone } => self.zone_pdf(id, zone),
            Drawing::Environment => Ok(self.map(
                id,
                "Zones, mean path and the screening envelope",
                &[],
                &[],
                true,
            )),
            Drawing::EveryZonePdf => {
                let all: Vec<usize> = (0..self.evaluation.tree.events.len()).collect();
                Ok(self.map(
                    id,
                    "pdf of y at the POI of every zone kept by the screening",
                    &[],
                    &all,
                    false,
                ))
            }
            Drawing::PositionsOfInterest => Ok(self.positions_of_interest(id)),
            Drawing::JointPdf { zone, truncated } => self.event(zone).map(|k| {
                let title = if truncated {
                    format!("f(φ, y | x = x_POI1, {zone}) per deg·m")
                } else {
                    "f(φ, y | x = x_POI1) per deg·m".to_owned()
                };
                self.joint_pdf_panel(&title, &[], k, truncated)
            }),
            Drawing::Resimulated { zone } => self.resimulated(id, zone),
            Drawing::TargetJointPdf { zone } => self.event(zone).map(|k| {
                let title = format!(
                    "f(φ, y | x = x_POI of {zone}) per deg·m; P({zone}) = {:.4}",
                    self.probability(k, &[])
                );
                self.joint_pdf_panel(&title, &[], k, false)
            }),
            Drawing::ConditionalJointPdf { zone, given } => self.node(given).and_then(|node| {
                self.event(zone).map(|k| {
                    let title = format!(
                        "f(φ, y | x = x_POI of {zone}, {given}) per deg·m; P({zone} | {given}) = {:.4}",
                        self.probability(k, &node)
                    );
                    self.joint_pdf_panel(&title, &node, k, false)
                })
            }),
        };
        match drawn {
            Ok(panel) => Ok(self.figure(figure.caption.to_owned(), panel?)),
            Err(why) => Ok(self.missing(id, figure.caption, why)),
        }
    }

    /// The event of zone `name`, or why there is none.
    fn event(&self, name: &str) -> Result<usize, String> {
        self.evaluation
            .tree
            .events
            .iter()
            .position(|e| e.name == name)
            .ok_or_else(|| format!("zone {name} is not an event after screening"))
    }

    /// The node conditioned on zone `name`, if it was re-simulated.
    fn node(&self, name: &str) -> Result<Vec<usize>, String> {
        let k = self.event(name)?;
        self.evaluation
            .trajectory(&[k])
            .map(|_| vec![k])
            .ok_or_else(|| format!("P({name}) is below the conditioning threshold"))
    }

    /// P(event `k` | the events `given`), 0 where it was not computed.
    fn probability(&self, k: usize, given: &[usize]) -> f64 {
        self.evaluation.tree.conditional(k, given).unwrap_or(0.0)
    }

    fn root(&self) -> &MomentTrajectory {
        self.evaluation
            .trajectory(&[])
            .expect("the root trajectory is stored")
    }

    /// Fig 7-7: the crossing-time probabilities of Eq 7-19 at the POI of `zone`.
    fn crossing_time(&self, id: &str, zone: &str) -> Drawn {
        self.event(zone).map(|k| {
            let root = self.root();
            let x_poi = self.evaluation.tree.events[k].poi_x_m;
            let vars = path_variables();
            let states = reconstruct(root, self.evaluation.options.reconstruction)?;
            let pdf = crossing_time_pdf(&states, root.index_of(&vars.x)?, x_poi)?;
            let title = format!(
                "P(t_c = t_i), Eq 7-19 on the grid, at x_POI = {x_poi:.2} m of {zone} (Σ = {:.6})",
                pdf.probability.iter().sum::<f64>()
            );
            Ok(self
                .panel(id, &title, "Crossing time (s)", "Probability")
                .legend(Legend::Hidden)
                .with(
                    Series::line("P(t_c = t_i)", &pdf.times_s, &pdf.probability).color(PDF_COLOR),
                ))
        })
    }

    /// Figs 7-8/7-12: f(y | x = x_POI) at the POI of `zone` (Algorithm 7.1),
    /// or its part inside the zone divided by the zone's probability.
    fn lateral_pdf(&self, id: &str, zone: &str, truncated: bool) -> Drawn {
        self.event(zone).map(|k| {
            let event = &self.evaluation.tree.events[k];
            let vars = path_variables();
            let (poi, marginal) = self.poi(self.root(), k)?;
            let iy = marginal.index_of(&vars.y)?;
            let bounds = self.zones[self.zone_index(k)].y_range_m;
            let p_zone = poi.region_probability(&event.region, &marginal.variables)?;
            let (lo, hi, divisor) = match self.axes(id) {
                _ if truncated => (bounds[0], bounds[1], p_zone),
                Some(a) => (a.x[0], a.x[1], 1.0),
                None => {
                    let (m, s) = self.conditional_moments(&poi, &marginal, &vars.y)?;
                    (m - 4.0 * s, m + 4.0 * s, 1.0)
                }
            };
            let y = linspace(lo, hi, self.grid_points);
            let f: Vec<f64> = y
                .iter()
                .map(|&v| poi.marginal_pdf(iy, v) / divisor)
                .collect();
            let title = if truncated {
                format!(
                    "f(y | x = x_POI, {lo} ≤ y ≤ {hi}) = f(y | x = x_POI)/P({zone}), P({zone}) = {p_zone:.4}"
                )
            } else {
                format!(
                    "f(y | x = x_POI) at x_POI = {:.2} m of {zone} (Algorithm 7.1)",
                    event.poi_x_m
                )
            };
            Ok(self
                .panel(id, &title, "Y position (m)", "Probability density (1/m)")
                .legend(Legend::Hidden)
                .with(Series::line("pdf", &y, &f).color(PDF_COLOR)))
        })
    }

    /// Figs 7-9…7-11: the map with the pdf of y at the POI of `zone`.
    fn zone_pdf(&self, id: &str, zone: &str) -> Drawn {
        self.event(zone).map(|k| {
            let title = format!(
                "P({zone}) = {:.4} at x_POI = {:.2} m",
                self.probability(k, &[]),
                self.evaluation.tree.events[k].poi_x_m
            );
            self.map(id, &title, &[], &[k], false)
        })
    }

    /// Fig 8-10: the map with a dashed line at the x_POI of every target.
    fn positions_of_interest(&self, id: &str) -> anyhow::Result<Panel> {
        let mut panel = self.map(id, "x_POI of every target (dashed)", &[], &[], false)?;
        for (i, e) in self.evaluation.tree.events.iter().enumerate() {
            panel.push(
                Series::new(
                    if i == 0 { "x_POI" } else { "" },
                    SeriesKind::VLine { x: e.poi_x_m },
                )
                .color(PDF_COLOR)
                .dashed(),
            );
        }
        Ok(panel)
    }

    /// Figs 8-6…8-8: the node re-simulated from the conflict with `zone` and
    /// the pdfs of y at the POIs of the zones after it.
    fn resimulated(&self, id: &str, zone: &str) -> Drawn {
        self.node(zone).map(|given| {
            let later: Vec<usize> = ((given[0] + 1)..self.evaluation.tree.events.len()).collect();
            let title = format!("Re-simulated (Eq 7-20) from conflict with {zone}");
            self.map(id, &title, &given, &later, false)
        })
    }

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
                    z.kind.name().to_owned()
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
        let density = self.joint_density(trajectory, event, truncated)?;
        let zone = &self.zones[self.zone_index(event)];
        let [r_lo, r_hi] = density.roll_range_rad;
        let roll_deg: Vec<f64> = density.roll_rad.iter().map(|r| r * DEG_PER_RAD).collect();
        let (y_lo, y_hi) = (density.y[0], density.y[density.y.len() - 1]);
        let mut panel = Panel::new(title, "Roll angle (deg)", "Y position (m)")
            .legend(Legend::UpperRight)
            .with(Series::new(
                "",
                SeriesKind::Heatmap {
                    x: roll_deg,
                    y: density.y,
                    z: density.z,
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
            .y_range(y_lo, y_hi))
    }

    /// The joint pdf of y and roll given x = x_POI of `event` on a grid of
    /// mean ± 4σ (per m·deg), optionally truncated to the event's region and
    /// renormalized by its probability.
    fn joint_density(
        &self,
        trajectory: &MomentTrajectory,
        event: usize,
        truncated: bool,
    ) -> anyhow::Result<JointDensity> {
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
        Ok(JointDensity {
            z: blank_below_floor(z),
            y,
            roll_rad: roll,
            roll_range_rad: [r_lo, r_hi],
        })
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

/// A joint pdf of y and roll on a grid: `z[i][j]` at (`y[i]`, `roll_rad[j]`).
struct JointDensity {
    y: Vec<f64>,
    roll_rad: Vec<f64>,
    /// The roll range the grid spans.
    roll_range_rad: [f64; 2],
    z: Vec<Vec<f64>>,
}

/// `z` with the cells below [`HEATMAP_FLOOR`] of its peak set to 0.
fn blank_below_floor(z: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let peak = z.iter().flatten().copied().fold(0.0, f64::max);
    z.into_iter()
        .map(|row| {
            row.into_iter()
                .map(|v| if v < HEATMAP_FLOOR * peak { 0.0 } else { v })
                .collect()
        })
        .collect()
}
