//! Step `static_tunnel`: the RMIT static tests of Sec 4.1 — per-subset lines,
//! NRMSD (Tables 4-1…4-5), slope statistics (Tables 4-6…4-11), the neutral
//! point and MAC shift (Eq 4-9…4-14), Figures 4-3…4-7.

use super::tunnel_data::{provenance_note, read_static, StaticLevels};
use mavpc_aero::tunnel::{
    analyse_static, neutral_point_shift, FlightAngle, LoadChannel, StaticAnalysis,
    StaticConfiguration, StaticDerivative, StaticRun, WingGeometry,
};
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_render::figures::{Figure, Legend, Marker, Panel, Series};
use mavpc_render::tables::{Cell, Precision, QuantityRow, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `static_tunnel`.
    pub struct StaticTunnelParams {
        /// Allowed factor levels of the data file (an empty list allows any value);
        /// defaults to the RMIT test matrix of Sec 4.1.2.
        levels: StaticLevels = StaticLevels::default(), unit "deg, %";
        /// Span of the test wings (Sec 4.1.1).
        span_m: f64 = 0.8, unit "m";
        /// Wing area (Sec 4.1.1).
        area_m2: f64 = 0.2, unit "m²";
        /// Root chord (Sec 4.1.1).
        root_chord_m: f64 = 0.3, unit "m";
        /// Tip chord as used in Eq 4-14 (0.2 m; the taper ratio 0.67 gives 0.201 m).
        tip_chord_m: f64 = 0.2, unit "m";
    }
}

/// The static-test analysis step.
pub struct StaticTunnel;

/// Tables 4-1…4-5: NRMSD per subset (columns per held angle, from the data).
pub const TABLE_4_1: TableId = TableId::new("table_4_1");
pub const TABLE_4_2: TableId = TableId::new("table_4_2");
pub const TABLE_4_3: TableId = TableId::new("table_4_3");
pub const TABLE_4_4: TableId = TableId::new("table_4_4");
pub const TABLE_4_5: TableId = TableId::new("table_4_5");
/// Table 4-6: the Lα slopes of the reference configuration.
pub const TABLE_4_6: TableId<SlopeRow> = TableId::new("table_4_6");
/// Tables 4-7…4-11: mean and sd per configuration (column names carry the unit).
pub const TABLE_4_7: TableId = TableId::new("table_4_7");
pub const TABLE_4_8: TableId = TableId::new("table_4_8");
pub const TABLE_4_9: TableId = TableId::new("table_4_9");
pub const TABLE_4_10: TableId = TableId::new("table_4_10");
pub const TABLE_4_11: TableId = TableId::new("table_4_11");
/// Eq 4-9…4-14: neutral points and the MAC shift.
pub const NEUTRAL_POINT: TableId<QuantityRow> = TableId::new("ch4_neutral_point");
/// Sec 4.1.5: percent changes of the mean derivatives.
pub const PERCENT_CHANGES: TableId<PercentChangeRow> = TableId::new("ch4_percent_changes");
/// Sec 4.1.3: the NRMSD claims per derivative.
pub const NRMSD_SUMMARY: TableId<NrmsdSummaryRow> = TableId::new("ch4_nrmsd_summary");
/// Figs 4-3…4-6: forces and moments per configuration.
pub const FIG_4_3: FigureId = FigureId::new("fig_4_3");
pub const FIG_4_4: FigureId = FigureId::new("fig_4_4");
pub const FIG_4_5: FigureId = FigureId::new("fig_4_5");
pub const FIG_4_6: FigureId = FigureId::new("fig_4_6");
/// Fig 4-7: lift curves with their regression lines.
pub const FIG_4_7: FigureId = FigureId::new("fig_4_7");
/// Every subset line and derivative summary, for downstream use.
pub const ANALYSIS: ValueId<StaticAnalysis> = ValueId::new("analysis");

/// The tables of the five derivatives, in Table 4-1…4-5 and 4-7…4-11 order,
/// with the unit of their slopes.
const DERIVATIVES: [(StaticDerivative, TableId, TableId, &str); 5] = [
    (StaticDerivative::LiftAlpha, TABLE_4_1, TABLE_4_7, "N"),
    (
        StaticDerivative::PitchMomentAlpha,
        TABLE_4_2,
        TABLE_4_8,
        "Nm",
    ),
    (StaticDerivative::SideforceBeta, TABLE_4_3, TABLE_4_9, "N"),
    (
        StaticDerivative::RollMomentBeta,
        TABLE_4_4,
        TABLE_4_10,
        "Nm",
    ),
    (StaticDerivative::YawMomentBeta, TABLE_4_5, TABLE_4_11, "Nm"),
];

/// Figures 4-3…4-6 in order: (sweep index, turbulence index).
const CONFIGURATION_FIGURES: [(FigureId, usize, usize); 4] = [
    (FIG_4_3, 0, 0),
    (FIG_4_4, 0, 1),
    (FIG_4_5, 1, 0),
    (FIG_4_6, 1, 1),
];

/// A row of Table 4-6: one subset's slope, or the mean or sample sd of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SlopeRow {
    /// `slope`, `mean` or `sample_sd`.
    pub statistic: String,
    pub beta_deg: Option<f64>,
    #[serde(rename = "lift_curve_slope_N_per_deg")]
    pub lift_curve_slope_n_per_deg: f64,
}

/// A percent change of Sec 4.1.5 between two configurations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PercentChangeRow {
    /// The derivative's symbol (`Lα`, `MYα`, …).
    pub derivative: String,
    /// `sweep_smooth`, `sweep_turbulent`, `turbulence_unswept` or `turbulence_swept`.
    pub change: String,
    pub from_sweep_le_deg: f64,
    pub from_turbulence_intensity_pct: f64,
    pub to_sweep_le_deg: f64,
    pub to_turbulence_intensity_pct: f64,
    pub percent_change_pct: f64,
}

/// The NRMSD values of one derivative: how many, how many below 5 %, means, maximum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NrmsdSummaryRow {
    pub derivative: String,
    pub subsets: usize,
    pub below_5_pct: usize,
    pub mean_smooth_pct: f64,
    pub mean_turbulent_pct: f64,
    pub max_pct: f64,
}

impl Step for StaticTunnel {
    type Params = StaticTunnelParams;
    const KIND: &'static str = "static_tunnel";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "RMIT static tests (Sec 4.1): NRMSD, slope statistics, neutral point, Figs 4-3…4-7";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::file(
            "data",
            &["csv"],
            "static tunnel runs (schema in data/README.md; raw readings are drift-corrected)",
        )]
    }

    fn outputs(_: &StaticTunnelParams) -> Vec<OutputSpec> {
        let mut out: Vec<OutputSpec> = DERIVATIVES
            .iter()
            .map(|(d, nrmsd, _, _)| {
                nrmsd.output(format!("NRMSD of every {} subset (Eq 4-1)", d.symbol()))
            })
            .collect();
        out.push(
            TABLE_4_6.output("Lα slopes per β and their mean and sample sd (unswept, smooth)"),
        );
        out.extend(DERIVATIVES.iter().map(|(d, _, stats, _)| {
            stats.output(format!(
                "mean and sample sd of {} per configuration",
                d.symbol()
            ))
        }));
        out.push(
            NEUTRAL_POINT.output("neutral points, their shift and the MAC shift (Eq 4-9…4-14)"),
        );
        out.push(
            PERCENT_CHANGES.output("percent changes of the mean derivatives quoted in Sec 4.1.5"),
        );
        out.push(
            NRMSD_SUMMARY.output("NRMSD below 5 %, means and maxima per table (Sec 4.1.3 prose)"),
        );
        out.extend(
            CONFIGURATION_FIGURES.iter().map(|(id, _, _)| {
                id.output("forces and moments against α per β, one configuration")
            }),
        );
        out.push(FIG_4_7.output("lift curves per β with their regression lines"));
        out.push(ANALYSIS.output("every subset line and derivative summary"));
        out
    }

    fn run(p: &StaticTunnelParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let file = inputs.file("data")?;
        let note = provenance_note(file);
        let (runs, drift_corrected) = read_static(file, &p.levels)?;
        let analysis = analyse_static(&runs).map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let configurations = configurations(&analysis);
        let sweeps = distinct(configurations.iter().map(|c| c.sweep_le_deg));
        let intensities = distinct(configurations.iter().map(|c| c.turbulence_intensity_pct));
        let note = if drift_corrected {
            format!("{note} Raw readings drift-corrected (Sec 4.1.2; algorithm in mavpc_aero::tunnel::drift).")
        } else {
            note
        };

        let mut out = Outputs::new();
        for (derivative, nrmsd_id, stats_id, unit) in DERIVATIVES {
            out.table(
                nrmsd_id,
                nrmsd_table(&analysis, derivative, &configurations, &note),
            );
            out.table(
                stats_id,
                statistics_table(&analysis, derivative, &sweeps, &intensities, unit, &note)?,
            );
        }
        let reference = StaticConfiguration {
            sweep_le_deg: sweeps[0],
            turbulence_intensity_pct: intensities[0],
        };
        out.table(TABLE_4_6, slope_table(&analysis, reference, &note)?);
        let geometry = WingGeometry {
            span_m: p.span_m,
            area_m2: p.area_m2,
            root_chord_m: p.root_chord_m,
            tip_chord_m: p.tip_chord_m,
        };
        out.table(
            NEUTRAL_POINT,
            neutral_point_table(&analysis, &sweeps, &intensities, &geometry, &note)?,
        );
        out.table(
            PERCENT_CHANGES,
            percent_table(&analysis, &sweeps, &intensities, &note)?,
        );
        out.table(NRMSD_SUMMARY, nrmsd_summary(&analysis, &intensities, &note));
        for (id, s, i) in CONFIGURATION_FIGURES {
            if let (Some(&sweep), Some(&intensity)) = (sweeps.get(s), intensities.get(i)) {
                out.figure(id, configuration_figure(&runs, sweep, intensity, &note));
            } else {
                anyhow::bail!(
                    "{}: Figures 4-3…4-6 need two sweeps and two turbulence levels",
                    file.path
                );
            }
        }
        out.figure(
            FIG_4_7,
            lift_curve_figure(&analysis, &runs, reference, &note)?,
        );
        out.value(ANALYSIS, &analysis)?;
        Ok(out)
    }
}

fn distinct(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// Configurations in the analysis order (turbulence outer, sweep inner), as in
/// Tables 4-1…4-5.
fn configurations(analysis: &StaticAnalysis) -> Vec<StaticConfiguration> {
    let mut seen: Vec<StaticConfiguration> = Vec::new();
    for s in &analysis.summaries {
        if !seen.contains(&s.configuration) {
            seen.push(s.configuration);
        }
    }
    seen
}

fn angle_name(angle: FlightAngle) -> &'static str {
    match angle {
        FlightAngle::Alpha => "alpha",
        FlightAngle::Beta => "beta",
    }
}

/// Tables 4-1…4-5: one row per configuration, one NRMSD per held angle (Eq 4-1).
fn nrmsd_table(
    analysis: &StaticAnalysis,
    derivative: StaticDerivative,
    configurations: &[StaticConfiguration],
    note: &str,
) -> Table {
    let held = derivative.held_angle();
    let levels: Vec<f64> = analysis
        .summary(configurations[0], derivative)
        .map(|s| s.subsets.iter().map(|l| l.held_angle_deg).collect())
        .unwrap_or_default();
    let names: Vec<String> = [
        "sweep_le_deg".to_owned(),
        "turbulence_intensity_pct".to_owned(),
    ]
    .into_iter()
    .chain(
        levels
            .iter()
            .map(|l| format!("nrmsd_pct_{}_{l}", angle_name(held))),
    )
    .collect();
    let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut t = Table::new(
        format!(
            "Normalized root mean square deviation for {} (Eq 4-1), %",
            derivative.symbol()
        ),
        &name_refs,
    )
    .with_all_precision(Precision::Decimals(2))
    .with_precision("sweep_le_deg", Precision::Plain)
    .with_precision("turbulence_intensity_pct", Precision::Plain)
    .note(note);
    for &c in configurations {
        let mut row: Vec<Cell> = vec![c.sweep_le_deg.into(), c.turbulence_intensity_pct.into()];
        match analysis.summary(c, derivative) {
            Ok(s) => row.extend(levels.iter().map(|&l| {
                s.subsets
                    .iter()
                    .find(|x| x.held_angle_deg == l)
                    .map_or(Cell::Missing, |x| x.nrmsd_pct.into())
            })),
            Err(_) => row.extend(levels.iter().map(|_| Cell::Missing)),
        }
        t.push(row);
    }
    t
}

/// Tables 4-7…4-11: mean and sample sd of the slopes (sweep outer, turbulence inner).
fn statistics_table(
    analysis: &StaticAnalysis,
    derivative: StaticDerivative,
    sweeps: &[f64],
    intensities: &[f64],
    unit: &str,
    note: &str,
) -> anyhow::Result<Table> {
    let mean = format!("mean_{unit}_per_deg");
    let sd = format!("sd_{unit}_per_deg");
    let mut t = Table::new(
        format!(
            "{} average derivatives and sample standard deviations ({unit}/deg)",
            derivative.symbol()
        ),
        &["sweep_le_deg", "turbulence_intensity_pct", &mean, &sd],
    )
    .with_precision(&mean, Precision::Significant(4))
    .with_precision(&sd, Precision::Significant(3))
    .note(note)
    .note("σ is the sample standard deviation (n − 1) of the per-subset slopes.");
    for &sweep_le_deg in sweeps {
        for &turbulence_intensity_pct in intensities {
            let c = StaticConfiguration {
                sweep_le_deg,
                turbulence_intensity_pct,
            };
            let s = analysis.summary(c, derivative)?;
            t.push(vec![
                sweep_le_deg.into(),
                turbulence_intensity_pct.into(),
                s.mean_slope.into(),
                s.sample_sd_slope.into(),
            ]);
        }
    }
    Ok(t)
}

/// Table 4-6: the four Lα slopes of the reference configuration, their mean and sd.
fn slope_table(
    analysis: &StaticAnalysis,
    reference: StaticConfiguration,
    note: &str,
) -> anyhow::Result<Table> {
    let s = analysis.summary(reference, StaticDerivative::LiftAlpha)?;
    let row = |statistic: &str, beta_deg: Option<f64>, slope: f64| SlopeRow {
        statistic: statistic.to_owned(),
        beta_deg,
        lift_curve_slope_n_per_deg: slope,
    };
    let rows: Vec<SlopeRow> = s
        .subsets
        .iter()
        .map(|line| row("slope", Some(line.held_angle_deg), line.slope))
        .chain([
            row("mean", None, s.mean_slope),
            row("sample_sd", None, s.sample_sd_slope),
        ])
        .collect();
    Ok(TABLE_4_6
        .table(
            format!(
                "Lift-curve slope per sideslip angle, mean and sample sd (Λ = {} deg, I = {} %)",
                reference.sweep_le_deg, reference.turbulence_intensity_pct
            ),
            &rows,
        )
        .with_precision("lift_curve_slope_N_per_deg", Precision::Decimals(4))
        .note(note))
}

/// Eq 4-9…4-14 for smooth flow (the lowest intensity), unswept against swept.
fn neutral_point_table(
    analysis: &StaticAnalysis,
    sweeps: &[f64],
    intensities: &[f64],
    geometry: &WingGeometry,
    note: &str,
) -> anyhow::Result<Table> {
    let at = |sweep_le_deg: f64| StaticConfiguration {
        sweep_le_deg,
        turbulence_intensity_pct: intensities[0],
    };
    let np = neutral_point_shift(
        analysis,
        at(sweeps[0]),
        at(*sweeps.last().expect("a sweep")),
        geometry,
    )?;
    let rows = [
        QuantityRow::new("x_np_unswept_m", np.x_np_unswept_m),
        QuantityRow::new("x_np_swept_m", np.x_np_swept_m),
        QuantityRow::new("delta_x_np_m", np.delta_x_np_m),
        QuantityRow::new("x_mac_shift_sine_m", np.x_mac_shift_m),
        QuantityRow::new("x_mac_shift_tangent_m", np.x_mac_shift_tangent_m),
        QuantityRow::new("aspect_ratio", np.aspect_ratio),
        QuantityRow::new("mean_aerodynamic_chord_m", np.mean_aerodynamic_chord_m),
    ];
    Ok(NEUTRAL_POINT
        .table(
            "Neutral points from the static derivatives and the shift of the mean aerodynamic chord (Eq 4-9…4-14)",
            &rows,
        )
        .with_precision("value", Precision::Significant(4))
        .note(note)
        .note("x_np = −MYα/Lα (Eq 4-9), measured aft of the balance reference; x_mac uses sin Λ as Eq 4-14 does, tan Λ for comparison."))
}

/// The percent changes of Sec 4.1.5: sweep at each turbulence level, turbulence
/// at each sweep.
fn percent_table(
    analysis: &StaticAnalysis,
    sweeps: &[f64],
    intensities: &[f64],
    note: &str,
) -> anyhow::Result<Table> {
    let c = |s: f64, i: f64| StaticConfiguration {
        sweep_le_deg: s,
        turbulence_intensity_pct: i,
    };
    let (s0, s1, i0, i1) = (
        sweeps[0],
        *sweeps.last().expect("sweep"),
        intensities[0],
        *intensities.last().expect("intensity"),
    );
    let mut rows = Vec::new();
    for (derivative, _, _, _) in DERIVATIVES {
        for (change, from, to) in [
            ("sweep_smooth", c(s0, i0), c(s1, i0)),
            ("sweep_turbulent", c(s0, i1), c(s1, i1)),
            ("turbulence_unswept", c(s0, i0), c(s0, i1)),
            ("turbulence_swept", c(s1, i0), c(s1, i1)),
        ] {
            rows.push(PercentChangeRow {
                derivative: derivative.symbol().to_owned(),
                change: change.to_owned(),
                from_sweep_le_deg: from.sweep_le_deg,
                from_turbulence_intensity_pct: from.turbulence_intensity_pct,
                to_sweep_le_deg: to.sweep_le_deg,
                to_turbulence_intensity_pct: to.turbulence_intensity_pct,
                percent_change_pct: analysis.percent_change(derivative, from, to)?,
            });
        }
    }
    Ok(PERCENT_CHANGES
        .table(
            "Percent change of the magnitude of the mean derivatives, 100·(|m₁| − |m₀|)/|m₀| (Sec 4.1.5)",
            &rows,
        )
        .with_precision("percent_change_pct", Precision::Decimals(2))
        .note(note))
}

/// How many NRMSD values are below 5 %, their means in smooth and turbulent
/// flow, and the maximum, per derivative (the Sec 4.1.3 claims).
fn nrmsd_summary(analysis: &StaticAnalysis, intensities: &[f64], note: &str) -> Table {
    let mut rows = Vec::new();
    for (derivative, _, _, _) in DERIVATIVES {
        let lines: Vec<(f64, f64)> = analysis
            .summaries
            .iter()
            .filter(|s| s.derivative == derivative)
            .flat_map(|s| {
                s.subsets
                    .iter()
                    .map(move |l| (s.configuration.turbulence_intensity_pct, l.nrmsd_pct))
            })
            .collect();
        let mean_at = |i: f64| {
            let v: Vec<f64> = lines
                .iter()
                .filter(|(x, _)| *x == i)
                .map(|(_, n)| *n)
                .collect();
            v.iter().sum::<f64>() / v.len().max(1) as f64
        };
        rows.push(NrmsdSummaryRow {
            derivative: derivative.symbol().to_owned(),
            subsets: lines.len(),
            below_5_pct: lines.iter().filter(|(_, n)| *n < 5.0).count(),
            mean_smooth_pct: mean_at(intensities[0]),
            mean_turbulent_pct: mean_at(*intensities.last().expect("intensity")),
            max_pct: lines
                .iter()
                .map(|(_, n)| *n)
                .fold(f64::NEG_INFINITY, f64::max),
        });
    }
    NRMSD_SUMMARY
        .table(
            "NRMSD per derivative: values below 5 %, means in smooth and turbulent flow, maximum",
            &rows,
        )
        .with_all_precision(Precision::Decimals(2))
        .with_precision("subsets", Precision::Plain)
        .with_precision("below_5_pct", Precision::Plain)
        .note(note)
}

/// Figures 4-3…4-6: each force and moment against α, one line per β.
fn configuration_figure(runs: &[StaticRun], sweep: f64, intensity: f64, note: &str) -> Figure {
    let runs: Vec<&StaticRun> = runs
        .iter()
        .filter(|r| r.sweep_le_deg == sweep && r.turbulence_intensity_pct == intensity)
        .collect();
    let betas = distinct(runs.iter().map(|r| r.beta_deg));
    let labels = [
        (LoadChannel::Drag, "Drag", "Drag (N)"),
        (LoadChannel::Sideforce, "Side force", "Side force (N)"),
        (LoadChannel::Lift, "Lift", "Lift (N)"),
        (LoadChannel::RollMoment, "Rolling moment", "M_x (N·m)"),
        (LoadChannel::PitchMoment, "Pitching moment", "M_y (N·m)"),
        (LoadChannel::YawMoment, "Yawing moment", "M_z (N·m)"),
    ];
    let panels = labels
        .iter()
        .map(|&(channel, title, label)| {
            let mut panel = Panel::new(title, "α (deg)", label);
            for (k, &beta) in betas.iter().rev().enumerate() {
                let mut points: Vec<(f64, f64)> = runs
                    .iter()
                    .filter(|r| r.beta_deg == beta)
                    .map(|r| (r.alpha_deg, r.loads.get(channel)))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                let (x, y): (Vec<f64>, Vec<f64>) = points.into_iter().unzip();
                panel.push(Series::line(format!("β = {beta}°"), &x, &y).color(k));
                panel.push(Series::markers("", &x, &y, Marker::Circle).color(k));
            }
            panel
        })
        .collect();
    Figure::grid(
        format!(
            "{} wing model in {} flow (Λ = {sweep}°, I = {intensity} %): forces and moments against α per β",
            if sweep == 0.0 { "Unswept" } else { "Swept" },
            if intensity == 1.2 { "smooth" } else { "turbulent" }
        ),
        3,
        panels,
    )
    .with_footnote(note)
}

/// Figure 4-7: lift against α per β, data (solid) and the regression line (dashed).
fn lift_curve_figure(
    analysis: &StaticAnalysis,
    runs: &[StaticRun],
    reference: StaticConfiguration,
    note: &str,
) -> anyhow::Result<Figure> {
    let summary = analysis.summary(reference, StaticDerivative::LiftAlpha)?;
    let panels = summary
        .subsets
        .iter()
        .map(|line| {
            let mut points: Vec<(f64, f64)> = runs
                .iter()
                .filter(|r| r.configuration() == reference && r.beta_deg == line.held_angle_deg)
                .map(|r| (r.alpha_deg, r.loads.lift_N))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (x, y): (Vec<f64>, Vec<f64>) = points.into_iter().unzip();
            let fit: Vec<f64> = x.iter().map(|a| line.intercept + line.slope * a).collect();
            Panel::new(
                format!("β = {}°", line.held_angle_deg),
                "α (deg)",
                "Lift (N)",
            )
            .legend(Legend::UpperLeft)
            .with(Series::line("experimental data", &x, &y).color(0))
            .with(
                Series::line(
                    format!("regression, slope {:.4} N/deg", line.slope),
                    &x,
                    &fit,
                )
                .color(1)
                .dashed(),
            )
        })
        .collect();
    Ok(Figure::grid(
        format!(
            "Lift curves at each sideslip angle (Λ = {}°, I = {} %): data and least-squares lines",
            reference.sweep_le_deg, reference.turbulence_intensity_pct
        ),
        2,
        panels,
    )
    .with_footnote(note))
}
