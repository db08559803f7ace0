//! Step `modal_parametric`: eigen-analysis of the quadratic (Eq 6-38) and the
//! linearized (Eq 6-40) models over turbulence intensity (Sec 6.3, 6.4.2,
//! 6.4.3): root loci (Figs 6-1, 6-6), damping and frequency (6-2, 6-7), mode
//! shapes relative to θ (6-3…6-5, 6-8…6-10), the phugoid split, and the
//! parameterized columns of Tables 6-1…6-4 at the nominal intensity.

use mavpc_aero::longitudinal::{
    find_phugoid_split, modal_sweep, mode_shape, unwrap_phase_deg, LongitudinalStates, ModalSweep,
    ModeRole, ModeShape, PhugoidSplit, RelativeComponent,
};
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::control::ComplexValue;
use mavpc_numerics::linsys::{
    damping_ratio, eigen, natural_frequency, Complex, ParametricStateSpace,
};
use mavpc_render::figures::{Figure, Legend, Marker, Panel, Series};
use mavpc_render::tables::{Cell, Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `modal_parametric`. Axis ranges default to the
    /// dissertation's (first and last tick labels of each figure).
    pub struct ModalParametricParams {
        /// Start of the intensity sweep (Sec 6.3.1: "from 0% to 10%").
        intensity_min_pct: f64 = 0.0, unit "%";
        /// End of the intensity sweep.
        intensity_max_pct: f64 = 10.0, unit "%";
        /// Sweep resolution (the range must be a whole number of steps).
        intensity_step_pct: f64 = 0.01, unit "%";
        /// Intensity of the parameterized columns of Tables 6-1…6-4 (the
        /// linearization point: Eq 6-40 at Ĩ = 0).
        nominal_intensity_pct: f64 = 3.5, unit "%";
        /// U0 in α = w/U0 (the 13 m/s of the tunnel tests, Sec 4.2.2).
        flight_speed_m_s: f64 = 13.0, unit "m/s";
        /// The phugoid split is searched up to this intensity (the linear
        /// model splits beyond the plotted range).
        split_search_max_pct: f64 = 20.0, unit "%";
        /// Figs 6-1/6-6, left: real axis.
        root_locus_real_axis: [f64; 2] = [-6.0, 2.0], unit "1/s";
        /// Figs 6-1/6-6, left: imaginary axis.
        root_locus_imaginary_axis: [f64; 2] = [-15.0, 15.0], unit "rad/s";
        /// Figs 6-1/6-6, right (phugoid zoom): real axis.
        phugoid_zoom_real_axis: [f64; 2] = [-1.5, 1.5], unit "1/s";
        /// Figs 6-1/6-6, right: imaginary axis.
        phugoid_zoom_imaginary_axis: [f64; 2] = [-1.0, 1.0], unit "rad/s";
        /// Figs 6-2/6-7: damping-ratio axis.
        damping_axis: [f64; 2] = [-1.0, 1.0], unit "1";
        /// Figs 6-2/6-7: frequency axis.
        frequency_axis_rad_s: [f64; 2] = [0.0, 16.0], unit "rad/s";
        /// Figs 6-3/6-8: relative-magnitude axis.
        short_period_magnitude_axis: [f64; 2] = [0.0, 16.0], unit "1";
        /// Figs 6-4/6-5/6-9/6-10: relative-magnitude axis.
        phugoid_magnitude_axis: [f64; 2] = [-10.0, 80.0], unit "1";
        /// Figs 6-3…6-5, 6-8…6-10: relative-phase axis.
        phase_axis_deg: [f64; 2] = [0.0, 200.0], unit "deg";
    }
}

/// The parametric modal-analysis step.
pub struct ModalParametric;

/// One mode at the nominal intensity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NominalMode {
    /// The member with Im λ > 0.
    pub eigenvalue: ComplexValue,
    pub damping_ratio: f64,
    pub natural_frequency_rad_s: f64,
    pub shape: ModeShape,
}

/// The `nominal_modes` artifact: the parameterized columns of Tables
/// 6-1…6-4, for steps that put them beside the expanded system's modes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NominalModes {
    pub equation: String,
    pub turbulence_intensity_pct: f64,
    pub flight_speed_m_s: f64,
    pub short_period: NominalMode,
    pub phugoid: NominalMode,
    pub data_note: String,
}

const FIGURE_IDS: [&str; 10] = [
    "fig_6_1", "fig_6_2", "fig_6_3", "fig_6_4", "fig_6_5", "fig_6_6", "fig_6_7", "fig_6_8",
    "fig_6_9", "fig_6_10",
];

/// The published tables of the nominal modes: id, role, magnitude (or phase).
const NOMINAL_TABLES: [(&str, bool, bool); 4] = [
    ("ch6_table_6_1_parameterized", true, false),
    ("ch6_table_6_2_parameterized", true, true),
    ("ch6_table_6_3_parameterized", false, false),
    ("ch6_table_6_4_parameterized", false, true),
];

impl Step for ModalParametric {
    type Params = ModalParametricParams;
    const KIND: &'static str = "modal_parametric";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "modes of Eq 6-38 and Eq 6-40 over turbulence intensity: Figs 6-1…6-10, phugoid split, Tables 6-1…6-4 (parameterized)";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::artifact(
                "quadratic",
                "the quadratic model (avl_scaling `model`, Eq 6-38)",
            ),
            InputSpec::artifact(
                "linear",
                "the linearized model (linearize `model`, Eq 6-40)",
            ),
        ]
    }

    fn outputs(_: &ModalParametricParams) -> Vec<OutputSpec> {
        let docs = [
            "root locus of Eq 6-38 over I, with the phugoid zoom",
            "damping ratio and frequency of the Eq 6-38 modes against I",
            "short-period shape of Eq 6-38 relative to θ against I",
            "shape of the phugoid branch that becomes divergent (Eq 6-38)",
            "shape of the phugoid branch that becomes convergent (Eq 6-38)",
            "root locus of Eq 6-40 over I, with the phugoid zoom",
            "damping ratio and frequency: Eq 6-38 against Eq 6-40",
            "short-period shape: Eq 6-38 against Eq 6-40",
            "divergent phugoid branch shape: Eq 6-38 against Eq 6-40",
            "convergent phugoid branch shape: Eq 6-38 against Eq 6-40",
        ];
        let mut out: Vec<OutputSpec> = FIGURE_IDS
            .iter()
            .zip(docs)
            .map(|(id, doc)| OutputSpec::figure(id, doc))
            .collect();
        for (id, short_period, phase) in NOMINAL_TABLES {
            out.push(OutputSpec::table(
                id,
                format!(
                    "{} of u, α, q relative to θ, {} mode, parameterized system",
                    if phase { "phase leads" } else { "magnitudes" },
                    if short_period {
                        "short-period"
                    } else {
                        "phugoid"
                    }
                ),
            ));
        }
        out.push(OutputSpec::table(
            "ch6_phugoid_split",
            "intensity at which the phugoid splits into two real roots, both models",
        ));
        out.push(OutputSpec::table(
            "ch6_parametric_modes",
            "eigenvalues, damping and frequency at the start, nominal and end of the sweep",
        ));
        out.push(OutputSpec::internal(
            "nominal_modes",
            "short-period and phugoid eigenvalues and shapes at the nominal intensity",
        ));
        out
    }

    fn run(
        p: &ModalParametricParams,
        inputs: &Inputs,
        ctx: &StepContext,
    ) -> anyhow::Result<Outputs> {
        let quadratic: ModelArtifact = inputs.value("quadratic")?;
        let linear: ModelArtifact = inputs.value("linear")?;
        let grid = intensity_grid(p)?;
        ctx.set_work(2 * grid.len() as u64, "intensities");
        let sweep = |m: &ModelArtifact| {
            let s = modal_sweep(&m.model, &grid, p.flight_speed_m_s)
                .map_err(|e| anyhow::anyhow!("{}: {e}", m.equation));
            ctx.advance(grid.len() as u64);
            s
        };
        let (q_sweep, l_sweep) = (sweep(&quadratic)?, sweep(&linear)?);
        let split = |m: &ModelArtifact| {
            find_phugoid_split(
                &m.model,
                p.intensity_min_pct,
                p.split_search_max_pct,
                p.intensity_step_pct,
            )
            .map_err(|e| anyhow::anyhow!("{}: {e}", m.equation))
        };
        let (q_split, l_split) = (split(&quadratic)?, split(&linear)?);
        let nominal = nominal_modes(&linear, p)?;
        let note = format!(
            "{} α = w/U0 with U0 = {} m/s.",
            quadratic.data_note,
            mavpc_render::tables::format_full(p.flight_speed_m_s)
        );
        let names = ModelNames {
            quadratic: &quadratic.equation,
            linear: &linear.equation,
        };

        let mut out = Outputs::new();
        out.figure(
            "fig_6_1",
            root_locus(
                &q_sweep,
                &format!(
                    "Eigenvalues of the parameterized system ({})",
                    names.quadratic
                ),
                p,
                &note,
            ),
        );
        out.figure(
            "fig_6_6",
            root_locus(
                &l_sweep,
                &format!(
                    "Eigenvalues of the linearized parametric system ({})",
                    names.linear
                ),
                p,
                &note,
            ),
        );
        out.figure("fig_6_2", damping_frequency(&[&q_sweep], names, p, &note));
        out.figure(
            "fig_6_7",
            damping_frequency(&[&q_sweep, &l_sweep], names, p, &note),
        );
        for (single, comparison, role) in [
            ("fig_6_3", "fig_6_8", ModeRole::ShortPeriod),
            ("fig_6_4", "fig_6_9", ModeRole::PhugoidDivergent),
            ("fig_6_5", "fig_6_10", ModeRole::PhugoidConvergent),
        ] {
            out.figure(single, shape_figure(&[&q_sweep], role, names, p, &note));
            out.figure(
                comparison,
                shape_figure(&[&q_sweep, &l_sweep], role, names, p, &note),
            );
        }
        for (id, short_period, phase) in NOMINAL_TABLES {
            out.table(id, nominal_table(&nominal, short_period, phase, &note));
        }
        out.table(
            "ch6_phugoid_split",
            split_table(&[(&quadratic, q_split), (&linear, l_split)], p, &note),
        );
        out.table(
            "ch6_parametric_modes",
            modes_table(&[(&quadratic, &q_sweep), (&linear, &l_sweep)], p, &note),
        );
        out.value("nominal_modes", &nominal)?;
        Ok(out)
    }
}

#[derive(Clone, Copy)]
struct ModelNames<'a> {
    quadratic: &'a str,
    linear: &'a str,
}

/// I = min + k·step, k = 0…n (exact multiples, no accumulated rounding).
fn intensity_grid(p: &ModalParametricParams) -> anyhow::Result<Vec<f64>> {
    let (lo, hi, h) = (
        p.intensity_min_pct,
        p.intensity_max_pct,
        p.intensity_step_pct,
    );
    anyhow::ensure!(
        lo.is_finite() && hi.is_finite() && h.is_finite() && h > 0.0 && hi > lo,
        "params: expected intensity_min_pct < intensity_max_pct and intensity_step_pct > 0, got {lo}, {hi}, {h}"
    );
    let n = ((hi - lo) / h).round();
    anyhow::ensure!(
        (n * h - (hi - lo)).abs() <= 1e-9 * (hi - lo) && n <= 1e6,
        "params: the range {lo}…{hi} % must be a whole number (at most 10⁶) of steps of {h} %"
    );
    Ok((0..=n as usize).map(|k| lo + k as f64 * h).collect())
}

/// The short-period and phugoid modes of the linear model at the nominal
/// intensity (Tables 6-1…6-4 use Eq 6-40 at Ĩ = 0): the pair of largest |λ|
/// is the short period, the other pair the phugoid (it must be oscillatory).
fn nominal_modes(
    linear: &ModelArtifact,
    p: &ModalParametricParams,
) -> anyhow::Result<NominalModes> {
    let m: &ParametricStateSpace = &linear.model;
    let states = LongitudinalStates::of(&m.states)
        .map_err(|e| anyhow::anyhow!("{}: {e}", linear.equation))?;
    let i = p.nominal_intensity_pct;
    let mut modes = eigen(&m.a_at(i - m.parameter_reference))
        .map_err(|e| anyhow::anyhow!("{} at I = {i} %: {e}", linear.equation))?;
    modes.retain(|x| x.eigenvalue.im > 0.0);
    modes.sort_by(|x, y| y.eigenvalue.norm().total_cmp(&x.eigenvalue.norm()));
    anyhow::ensure!(
        modes.len() == 2,
        "{} at I = {i} %: expected an oscillatory short period and phugoid, got {} oscillatory pairs",
        linear.equation,
        modes.len()
    );
    let nominal = |k: usize| NominalMode {
        eigenvalue: modes[k].eigenvalue.into(),
        damping_ratio: damping_ratio(modes[k].eigenvalue),
        natural_frequency_rad_s: natural_frequency(modes[k].eigenvalue),
        shape: mode_shape(&modes[k], &states, p.flight_speed_m_s),
    };
    Ok(NominalModes {
        equation: linear.equation.clone(),
        turbulence_intensity_pct: i,
        flight_speed_m_s: p.flight_speed_m_s,
        short_period: nominal(0),
        phugoid: nominal(1),
        data_note: linear.data_note.clone(),
    })
}

fn role_label(role: ModeRole) -> &'static str {
    match role {
        ModeRole::ShortPeriod => "short period",
        ModeRole::PhugoidDivergent => "phugoid that becomes unstable",
        ModeRole::PhugoidConvergent => "phugoid that becomes stable",
    }
}

fn role_color(role: ModeRole) -> usize {
    match role {
        ModeRole::ShortPeriod => 0,
        ModeRole::PhugoidDivergent => 1,
        ModeRole::PhugoidConvergent => 2,
    }
}

const ROLES: [ModeRole; 3] = [
    ModeRole::ShortPeriod,
    ModeRole::PhugoidDivergent,
    ModeRole::PhugoidConvergent,
];

/// Figs 6-1/6-6: every branch as a curve in the complex plane, the ends of the
/// sweep marked; left all eigenvalues, right the phugoid zoom.
fn root_locus(sweep: &ModalSweep, caption: &str, p: &ModalParametricParams, note: &str) -> Figure {
    let panel = |title: &str, x: [f64; 2], y: [f64; 2], legend: Legend| {
        let mut panel = Panel::new(title, "Real Axis", "Imaginary Axis")
            .x_range(x[0], x[1])
            .y_range(y[0], y[1])
            .legend(legend);
        let mut labelled = Vec::new();
        for b in &sweep.branches {
            let re: Vec<f64> = within(&b.eigenvalues.iter().map(|l| l.re).collect::<Vec<_>>(), x);
            let im: Vec<f64> = within(&b.eigenvalues.iter().map(|l| l.im).collect::<Vec<_>>(), y);
            let label = if labelled.contains(&b.role) {
                ""
            } else {
                role_label(b.role)
            };
            labelled.push(b.role);
            panel.push(Series::line(label, &re, &im).color(role_color(b.role)));
        }
        for (k, (marker, name)) in [
            (Marker::Circle, p.intensity_min_pct),
            (Marker::Cross, p.intensity_max_pct),
        ]
        .into_iter()
        .enumerate()
        {
            let at = |l: &[Complex]| if k == 0 { l[0] } else { l[l.len() - 1] };
            // Markers outside the axes would be drawn on the frame: leave them out.
            let inside: Vec<Complex> = sweep
                .branches
                .iter()
                .map(|b| at(&b.eigenvalues))
                .filter(|l| (x[0]..=x[1]).contains(&l.re) && (y[0]..=y[1]).contains(&l.im))
                .collect();
            let re: Vec<f64> = inside.iter().map(|l| l.re).collect();
            let im: Vec<f64> = inside.iter().map(|l| l.im).collect();
            panel.push(
                Series::markers(
                    format!("I = {} %", mavpc_render::tables::format_full(name)),
                    &re,
                    &im,
                    marker,
                )
                .color(6),
            );
        }
        panel
    };
    Figure::grid(
        format!(
            "{caption}, I from {} % to {} % (all eigenvalues on the left, phugoid zoom on the right)",
            mavpc_render::tables::format_full(p.intensity_min_pct),
            mavpc_render::tables::format_full(p.intensity_max_pct)
        ),
        2,
        vec![
            panel(
                "All eigenvalues",
                p.root_locus_real_axis,
                p.root_locus_imaginary_axis,
                Legend::UpperRight,
            ),
            panel(
                "Phugoid eigenvalues",
                p.phugoid_zoom_real_axis,
                p.phugoid_zoom_imaginary_axis,
                Legend::Hidden,
            ),
        ],
    )
    .with_footnote(note)
}

/// Figs 6-2 (one model: short period dashed, divergent phugoid solid,
/// convergent phugoid dotted) and 6-7 (models compared: first solid, second
/// dashed; modes by colour).
fn damping_frequency(
    sweeps: &[&ModalSweep],
    names: ModelNames,
    p: &ModalParametricParams,
    note: &str,
) -> Figure {
    let mut damping = Panel::new("Damping ratio", "Turbulence Intensity (%)", "Damping Ratio")
        .x_range(p.intensity_min_pct, p.intensity_max_pct)
        .y_range(p.damping_axis[0], p.damping_axis[1])
        .legend(Legend::LowerLeft);
    let mut frequency = Panel::new(
        "Natural frequency",
        "Turbulence Intensity (%)",
        "Frequency (rad/s)",
    )
    .x_range(p.intensity_min_pct, p.intensity_max_pct)
    .y_range(p.frequency_axis_rad_s[0], p.frequency_axis_rad_s[1])
    .legend(Legend::Hidden);
    let comparison = sweeps.len() > 1;
    for (k, sweep) in sweeps.iter().enumerate() {
        for role in ROLES {
            let b = sweep.branch(role);
            let zeta: Vec<f64> = b.eigenvalues.iter().map(|&l| damping_ratio(l)).collect();
            let omega: Vec<f64> = b
                .eigenvalues
                .iter()
                .map(|&l| natural_frequency(l))
                .collect();
            // Models are told apart by line style (caption); the legend
            // names the modes once.
            let label = if k == 0 { role_label(role) } else { "" };
            let style = |s: Series| {
                let s = s.color(role_color(role));
                match (comparison, k, role) {
                    (true, 0, _) | (false, _, ModeRole::PhugoidDivergent) => s,
                    (true, _, _) | (false, _, ModeRole::ShortPeriod) => s.dashed(),
                    (false, _, ModeRole::PhugoidConvergent) => s.dotted(),
                }
            };
            damping.push(style(Series::line(
                label,
                &sweep.intensity_pct,
                &within(&zeta, p.damping_axis),
            )));
            frequency.push(style(Series::line(
                label,
                &sweep.intensity_pct,
                &within(&omega, p.frequency_axis_rad_s),
            )));
        }
    }
    let caption = if comparison {
        format!(
            "Frequency and damping of modes of the quadratic ({}, solid) and linear ({}, dashed) parametric systems",
            names.quadratic, names.linear
        )
    } else {
        format!(
            "Frequency and damping of modes of the parameterized system ({}; short period dashed, phugoid that \
             becomes unstable solid, phugoid that becomes stable dotted)",
            names.quadratic
        )
    };
    Figure::grid(caption, 2, vec![damping, frequency]).with_footnote(note)
}

/// Magnitudes and continuous phases of u, α, q relative to θ along a branch.
fn shape_curves(sweep: &ModalSweep, role: ModeRole) -> [(&'static str, Vec<f64>, Vec<f64>); 3] {
    let b = sweep.branch(role);
    let curve = |pick: fn(&ModeShape) -> RelativeComponent| {
        let c: Vec<RelativeComponent> = b.shapes.iter().map(pick).collect();
        let phases: Vec<f64> = c.iter().map(|x| x.phase_lead_deg).collect();
        (
            c.iter().map(|x| x.magnitude).collect::<Vec<_>>(),
            display_phase(&phases),
        )
    };
    let (u, a, q) = (curve(|s| s.u), curve(|s| s.alpha), curve(|s| s.q));
    [("u", u.0, u.1), ("α", a.0, a.1), ("q", q.0, q.1)]
}

/// Figs 6-3…6-5 (one model: u solid, α dashed, q dotted) and 6-8…6-10 (two
/// models: first solid, second dotted; components by colour).
fn shape_figure(
    sweeps: &[&ModalSweep],
    role: ModeRole,
    names: ModelNames,
    p: &ModalParametricParams,
    note: &str,
) -> Figure {
    let magnitude_axis = if role == ModeRole::ShortPeriod {
        p.short_period_magnitude_axis
    } else {
        p.phugoid_magnitude_axis
    };
    // The legend goes where the curves leave room: the upper left of the
    // phugoid magnitudes, the upper right of the short-period phases.
    let (magnitude_legend, phase_legend) = if role == ModeRole::ShortPeriod {
        (Legend::Hidden, Legend::UpperRight)
    } else {
        (Legend::UpperLeft, Legend::Hidden)
    };
    let mut magnitude = Panel::new(
        "Relative magnitude",
        "Turbulence Intensity (%)",
        "Relative Magnitude",
    )
    .x_range(p.intensity_min_pct, p.intensity_max_pct)
    .y_range(magnitude_axis[0], magnitude_axis[1])
    .legend(magnitude_legend);
    let mut phase = Panel::new(
        "Relative phase",
        "Turbulence Intensity (%)",
        "Relative Phase (deg)",
    )
    .x_range(p.intensity_min_pct, p.intensity_max_pct)
    .y_range(p.phase_axis_deg[0], p.phase_axis_deg[1])
    .legend(phase_legend);
    let comparison = sweeps.len() > 1;
    for (k, sweep) in sweeps.iter().enumerate() {
        for (c, (component, mags, phases)) in shape_curves(sweep, role).into_iter().enumerate() {
            let label = if k == 0 {
                format!("{component} component")
            } else {
                String::new()
            };
            let style = |s: Series| {
                let s = s.color(c);
                match (comparison, k, c) {
                    (true, 0, _) | (false, _, 0) => s,
                    (true, _, _) | (false, _, 2) => s.dotted(),
                    (false, _, _) => s.dashed(),
                }
            };
            magnitude.push(style(Series::line(
                label.as_str(),
                &sweep.intensity_pct,
                &within(&mags, magnitude_axis),
            )));
            phase.push(style(Series::line(
                label.as_str(),
                &sweep.intensity_pct,
                &within(&phases, p.phase_axis_deg),
            )));
        }
    }
    let mode = match role {
        ModeRole::ShortPeriod => "short period mode",
        ModeRole::PhugoidDivergent => "phugoid mode that becomes a divergent mode",
        ModeRole::PhugoidConvergent => "phugoid mode that becomes a convergent mode",
    };
    let caption = if comparison {
        format!(
            "Relative magnitude and phase (lead) of states with respect to θ in the {mode} of the parameterized \
             system (quadratic {} solid, linear {} dotted)",
            names.quadratic, names.linear
        )
    } else {
        format!(
            "Relative magnitude and phase (lead) of states with respect to θ in the {mode} of the parameterized \
             system ({}; u component solid, α component dashed, q component dotted)",
            names.quadratic
        )
    };
    Figure::grid(caption, 2, vec![magnitude, phase]).with_footnote(note)
}

/// Values outside `range` become NaN, which breaks the line: the renderer
/// would otherwise draw them along the frame.
fn within(values: &[f64], range: [f64; 2]) -> Vec<f64> {
    values
        .iter()
        .map(|&v| {
            if (range[0]..=range[1]).contains(&v) {
                v
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// A phase series for plotting: continuous along I ([`unwrap_phase_deg`]),
/// shifted by whole turns so that its median lies in [−90°, 270°) — the
/// dissertation's 0…200° axes then show a mode slightly below 0° (the
/// linear model's phugoid α at small I) as negative rather than near 360°.
fn display_phase(phases_deg: &[f64]) -> Vec<f64> {
    let unwrapped = unwrap_phase_deg(phases_deg);
    let mut sorted = unwrapped.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted.get(sorted.len() / 2).copied().unwrap_or(0.0);
    let turns = ((median + 90.0) / 360.0).floor();
    unwrapped.iter().map(|p| p - 360.0 * turns).collect()
}

/// Tables 6-1…6-4, parameterized columns.
fn nominal_table(n: &NominalModes, short_period: bool, phase: bool, note: &str) -> Table {
    let (mode, name) = if short_period {
        (&n.short_period, "short_period")
    } else {
        (&n.phugoid, "phugoid")
    };
    let column = format!("parameterized_{name}{}", if phase { "_deg" } else { "" });
    let caption = format!(
        "{} relative to θ for the {} mode of the parameterized system ({} at I = {} %)",
        if phase {
            "Phase lead of states"
        } else {
            "Magnitudes of state fluctuations"
        },
        if short_period {
            "short period"
        } else {
            "phugoid"
        },
        n.equation,
        mavpc_render::tables::format_full(n.turbulence_intensity_pct)
    );
    let mut t = Table::new(caption, &["state", column.as_str()])
        .with_precision(&column, Precision::Significant(4))
        .note(note)
        .note(if phase {
            "Phase lead arg(x/θ) in degrees, in [0, 360), of the mode's member with Im λ > 0."
        } else {
            "|x/θ|: u in (m/s)/rad, α in rad/rad, q in (rad/s)/rad."
        });
    let s = mode.shape;
    for (state, c) in [("u", s.u), ("alpha", s.alpha), ("q", s.q)] {
        let value = if phase { c.phase_lead_deg } else { c.magnitude };
        t.push(vec![state.into(), value.into()]);
    }
    t
}

fn split_table(
    splits: &[(&ModelArtifact, Option<PhugoidSplit>)],
    p: &ModalParametricParams,
    note: &str,
) -> Table {
    let mut t = Table::new(
        "Turbulence intensity at which the phugoid splits into two real roots (one convergent, one divergent)",
        &[
            "model",
            "phugoid_split_intensity_pct",
            "double_root_per_s",
            "within_plotted_range",
        ],
    )
    .with_precision("phugoid_split_intensity_pct", Precision::Decimals(4))
    .with_precision("double_root_per_s", Precision::Significant(5))
    .note(note)
    .note(format!(
        "Bisection on the phugoid pair's discriminant (λa − λb)² to 1e-12 %, bracketed in steps of {} % up to {} %; \
         empty: no split up to that intensity.",
        mavpc_render::tables::format_full(p.intensity_step_pct),
        mavpc_render::tables::format_full(p.split_search_max_pct)
    ));
    for (m, s) in splits {
        let within = s.map(|s| s.intensity_pct <= p.intensity_max_pct);
        t.push(vec![
            m.equation.as_str().into(),
            s.map(|s| s.intensity_pct).into(),
            s.map(|s| s.double_root_per_s).into(),
            match within {
                Some(true) => "yes".into(),
                Some(false) => "no".into(),
                None => Cell::Missing,
            },
        ]);
    }
    t
}

/// Eigenvalues, damping and frequency of every tracked branch at the first,
/// nominal (nearest grid point) and last intensity of the sweep.
fn modes_table(
    sweeps: &[(&ModelArtifact, &ModalSweep)],
    p: &ModalParametricParams,
    note: &str,
) -> Table {
    let mut t = Table::new(
        "Longitudinal modes of the parametric models at selected turbulence intensities",
        &[
            "model",
            "turbulence_intensity_pct",
            "mode",
            "eigenvalue_real_per_s",
            "eigenvalue_imag_rad_s",
            "damping_ratio",
            "natural_frequency_rad_s",
        ],
    )
    .with_all_precision(Precision::Significant(5))
    .with_precision("model", Precision::Plain)
    .with_precision("mode", Precision::Plain)
    .with_precision("turbulence_intensity_pct", Precision::Plain)
    .note(note)
    .note("Short period: the member with Im λ > 0 at the start of the sweep; branches tracked continuously in I.");
    for (m, sweep) in sweeps {
        let grid = &sweep.intensity_pct;
        let nominal = grid
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1 - p.nominal_intensity_pct)
                    .abs()
                    .total_cmp(&(b.1 - p.nominal_intensity_pct).abs())
            })
            .map_or(0, |(k, _)| k);
        for k in [0, nominal, grid.len() - 1] {
            for role in ROLES {
                let l = sweep.branch(role).eigenvalues[k];
                t.push(vec![
                    m.equation.as_str().into(),
                    grid[k].into(),
                    role_label(role).into(),
                    l.re.into(),
                    l.im.into(),
                    damping_ratio(l).into(),
                    natural_frequency(l).into(),
                ]);
            }
        }
    }
    t
}
