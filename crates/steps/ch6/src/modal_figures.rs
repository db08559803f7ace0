//! The figures of `modal_parametric` (Sec 6.3, 6.4.2, 6.4.3): root loci
//! (Figs 6-1, 6-6), damping and frequency (Figs 6-2, 6-7) and mode shapes
//! relative to θ (Figs 6-3…6-5, 6-8…6-10) against turbulence intensity.

use crate::modal_params::{role_label, ModalParametricParams, ROLES};
use mavpc_aero::longitudinal::{
    unwrap_phase_deg, ModalSweep, ModeRole, ModeShape, RelativeComponent,
};
use mavpc_numerics::linsys::{damping_ratio, natural_frequency, Complex};
use mavpc_render::figures::{Dash, Figure, Legend, Marker, Panel, Series};
use mavpc_render::tables::format_full;

/// The equations of the two models, for the captions.
#[derive(Clone, Copy)]
pub(crate) struct ModelNames<'a> {
    pub quadratic: &'a str,
    pub linear: &'a str,
}

fn role_color(role: ModeRole) -> usize {
    match role {
        ModeRole::ShortPeriod => 0,
        ModeRole::PhugoidDivergent => 1,
        ModeRole::PhugoidConvergent => 2,
    }
}

/// Figs 6-1/6-6: every branch as a curve in the complex plane, the ends of the
/// sweep marked; left all eigenvalues, right the phugoid zoom.
pub(crate) fn root_locus(
    sweep: &ModalSweep,
    caption: &str,
    p: &ModalParametricParams,
    note: &str,
) -> Figure {
    Figure::grid(
        format!(
            "{caption}, I from {} % to {} % (all eigenvalues on the left, phugoid zoom on the right)",
            format_full(p.intensity_min_pct),
            format_full(p.intensity_max_pct)
        ),
        2,
        vec![
            locus_panel(
                sweep,
                "All eigenvalues",
                [p.root_locus_real_axis, p.root_locus_imaginary_axis],
                Legend::UpperRight,
                p,
            ),
            locus_panel(
                sweep,
                "Phugoid eigenvalues",
                [p.phugoid_zoom_real_axis, p.phugoid_zoom_imaginary_axis],
                Legend::Hidden,
                p,
            ),
        ],
    )
    .with_footnote(note)
    .declare(2, &[ROLES.len() + 2, 0])
}

/// One panel of Figs 6-1/6-6 over the real and imaginary `axes`: a line per
/// branch (each mode named once in the legend) and the ends of the sweep.
fn locus_panel(
    sweep: &ModalSweep,
    title: &str,
    axes: [[f64; 2]; 2],
    legend: Legend,
    p: &ModalParametricParams,
) -> Panel {
    let [x, y] = axes;
    let mut panel = Panel::new(title, "Real part (1/s)", "Imaginary part (rad/s)").legend(legend);
    if legend == Legend::Hidden {
        // The zoom: the published frame widened to every phugoid eigenvalue;
        // the short-period branches lie outside it by design.
        let [px, py] = phugoid_extent(sweep);
        panel = panel
            .x_range(x[0].min(px[0]), x[1].max(px[1]))
            .y_range(y[0].min(py[0]), y[1].max(py[1]))
            .clipping("zoom on the phugoid: the short-period branches lie outside");
    } else {
        panel = panel
            .x_range_covering(x[0], x[1])
            .y_range_covering(y[0], y[1]);
    }
    let mut labelled = Vec::new();
    for b in &sweep.branches {
        let re: Vec<f64> = b.eigenvalues.iter().map(|l| l.re).collect();
        let im: Vec<f64> = b.eigenvalues.iter().map(|l| l.im).collect();
        let label = if labelled.contains(&b.role) {
            ""
        } else {
            role_label(b.role)
        };
        labelled.push(b.role);
        panel.push(Series::line(label, &re, &im).color(role_color(b.role)));
    }
    panel.push(end_markers(
        sweep,
        false,
        p.intensity_min_pct,
        Marker::Circle,
    ));
    panel.push(end_markers(sweep, true, p.intensity_max_pct, Marker::Cross));
    panel
}

/// The real and imaginary extent of the phugoid branches, padded by 5 %.
fn phugoid_extent(sweep: &ModalSweep) -> [[f64; 2]; 2] {
    let mut e = [[f64::INFINITY, f64::NEG_INFINITY]; 2];
    for b in sweep
        .branches
        .iter()
        .filter(|b| b.role != ModeRole::ShortPeriod)
    {
        for l in &b.eigenvalues {
            for (k, v) in [l.re, l.im].into_iter().enumerate() {
                e[k] = [e[k][0].min(v), e[k][1].max(v)];
            }
        }
    }
    e.map(|[lo, hi]| {
        let pad = 0.05 * (hi - lo);
        [lo - pad, hi + pad]
    })
}

/// The eigenvalues at the start (or, if `last`, the end) of the sweep, at
/// `intensity_pct`.
fn end_markers(sweep: &ModalSweep, last: bool, intensity_pct: f64, marker: Marker) -> Series {
    let at = |l: &[Complex]| if last { l[l.len() - 1] } else { l[0] };
    let inside: Vec<Complex> = sweep.branches.iter().map(|b| at(&b.eigenvalues)).collect();
    let re: Vec<f64> = inside.iter().map(|l| l.re).collect();
    let im: Vec<f64> = inside.iter().map(|l| l.im).collect();
    Series::markers(
        format!("I = {} %", format_full(intensity_pct)),
        &re,
        &im,
        marker,
    )
    .color(BLACK)
}

/// A panel against turbulence intensity over the sweep.
fn intensity_panel(
    title: &str,
    y_label: &str,
    y_axis: [f64; 2],
    legend: Legend,
    p: &ModalParametricParams,
) -> Panel {
    Panel::new(title, "Turbulence intensity (%)", y_label)
        .x_range(p.intensity_min_pct, p.intensity_max_pct)
        .y_range_covering(y_axis[0], y_axis[1])
        .legend(legend)
}

/// Figs 6-2 (one model: short period dashed, divergent phugoid solid,
/// convergent phugoid dotted) and 6-7 (models compared: first solid, second
/// dashed; modes by colour).
pub(crate) fn damping_frequency(
    sweeps: &[&ModalSweep],
    names: ModelNames,
    p: &ModalParametricParams,
    note: &str,
) -> Figure {
    let mut damping = intensity_panel(
        "Damping ratio",
        "Damping ratio ζ (–)",
        p.damping_axis,
        Legend::LowerLeft,
        p,
    );
    let mut frequency = intensity_panel(
        "Natural frequency",
        "Frequency (rad/s)",
        p.frequency_axis_rad_s,
        Legend::Hidden,
        p,
    );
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
                    (false, _, ModeRole::PhugoidConvergent) => s.dash_dot(),
                }
            };
            damping.push(style(Series::line(label, &sweep.intensity_pct, &zeta)));
            frequency.push(style(Series::line(label, &sweep.intensity_pct, &omega)));
        }
    }
    let keyed = [&mut damping, &mut frequency].map(|panel| {
        if comparison {
            model_key(panel, Dash::Dashed);
        }
        panel.legend != Legend::Hidden
    });
    let entries = ROLES.len() + if comparison { 2 } else { 0 };
    Figure::grid(
        damping_frequency_caption(comparison, names),
        2,
        vec![damping, frequency],
    )
    .with_footnote(note)
    .declare(2, &keyed.map(|shown| if shown { entries } else { 0 }))
}

/// The line-style key of a two-model figure: the quadratic model solid,
/// the linear one in `linear` (modes or components are told by colour).
fn model_key(panel: &mut Panel, linear: Dash) {
    panel.push(Series::line("quadratic model", &[], &[]).color(BLACK));
    let mut key = Series::line("linear model", &[], &[]).color(BLACK);
    key.dash = linear;
    panel.push(key);
}

/// The palette's black, for keys that stand for every colour.
const BLACK: usize = 6;

fn damping_frequency_caption(comparison: bool, names: ModelNames) -> String {
    if comparison {
        format!(
            "Frequency and damping of modes of the quadratic ({}, solid) and linear ({}, dashed) parametric systems",
            names.quadratic, names.linear
        )
    } else {
        format!(
            "Frequency and damping of modes of the parameterized system ({}; short period dashed, phugoid that \
             becomes unstable solid, phugoid that becomes stable dash-dot)",
            names.quadratic
        )
    }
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
pub(crate) fn shape_figure(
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
    let mut magnitude = intensity_panel(
        "Relative magnitude",
        "Relative magnitude (–)",
        magnitude_axis,
        magnitude_legend,
        p,
    );
    let mut phase = intensity_panel(
        "Relative phase",
        "Relative phase (deg)",
        p.phase_axis_deg,
        phase_legend,
        p,
    );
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
                    (true, _, _) | (false, _, 2) => s.dash_dot(),
                    (false, _, _) => s.dashed(),
                }
            };
            magnitude.push(style(Series::line(
                label.as_str(),
                &sweep.intensity_pct,
                &mags,
            )));
            phase.push(style(Series::line(
                label.as_str(),
                &sweep.intensity_pct,
                &phases,
            )));
        }
    }
    let keyed = [&mut magnitude, &mut phase].map(|panel| {
        if comparison {
            model_key(panel, Dash::DashDot);
        }
        panel.legend != Legend::Hidden
    });
    let entries = 3 + if comparison { 2 } else { 0 };
    Figure::grid(
        shape_caption(role, comparison, names),
        2,
        vec![magnitude, phase],
    )
    .with_footnote(note)
    .declare(2, &keyed.map(|shown| if shown { entries } else { 0 }))
}

fn shape_caption(role: ModeRole, comparison: bool, names: ModelNames) -> String {
    let mode = match role {
        ModeRole::ShortPeriod => "short period mode",
        ModeRole::PhugoidDivergent => "phugoid mode that becomes a divergent mode",
        ModeRole::PhugoidConvergent => "phugoid mode that becomes a convergent mode",
    };
    if comparison {
        format!(
            "Relative magnitude and phase (lead) of states with respect to θ in the {mode} of the parameterized \
             system (quadratic {} solid, linear {} dash-dot)",
            names.quadratic, names.linear
        )
    } else {
        format!(
            "Relative magnitude and phase (lead) of states with respect to θ in the {mode} of the parameterized \
             system ({}; u component solid, α component dashed, q component dash-dot)",
            names.quadratic
        )
    }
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
