//! Step `dynamic_regression`: the REEF dynamic tests of Sec 4.2 for one model
//! family — full quadratic response surfaces in coded units (Eq 4-16…4-18),
//! backward elimination with p-value pruning, natural and coded tables
//! (Tables 4-13…4-16), the significance of every term, Figures 4-10/4-11.

use super::tunnel_data::{provenance_note, read_dynamic};
use mavpc_aero::tunnel::{
    fit_dynamic_models, turbulence_response_curves, DynamicFactor, DynamicFamily, DynamicModel,
    DynamicRun, SectionConditions, TurbulenceGrid, TurbulenceResponseCurves,
};
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::regression::{EliminationOptions, ForcedTerms, TermDecision};
use mavpc_render::figures::{Figure, Legend, Panel, Series, SeriesKind};
use mavpc_render::tables::{Cell, Precision, Table};

mavpc_engine::step_params! {
    /// Parameters of `dynamic_regression`.
    pub struct DynamicRegressionParams {
        /// Model family: `sweep` (factor Λ_LE, Tables 4-13/4-14, Fig 4-10) or
        /// `dihedral` (factor Γ, Tables 4-15/4-16, Fig 4-11).
        family: DynamicFamily = DynamicFamily::Sweep, unit "";
        /// Backward elimination drops the least significant removable term while
        /// its two-sided p-value exceeds this threshold (the text does not state
        /// its value; on the shipped data any value in 3e-9…1 gives the
        /// published term sets).
        alpha_out: f64 = 0.05, unit "1";
        /// Terms never removed: `main_effects` (all five, as every published model
        /// keeps them) or `{keys: [a, ad, …]}`.
        forced: ForcedTerms = ForcedTerms::MainEffects, unit "";
        /// Angle of attack of the Fig 4-10/4-11 section (Sec 4.2.3).
        section_alpha_deg: f64 = 5.0, unit "deg";
        /// Sweep (sweep family) or dihedral (dihedral family) of the section:
        /// Λ = 30° for Fig 4-10, Γ = 5° for Fig 4-11 (negative: the family default).
        section_configuration_deg: f64 = -1.0, unit "deg";
        /// Intensity range of the section (the figures extrapolate beyond the
        /// tested 0.89…3.85 %).
        section_intensity_max_pct: f64 = 5.0, unit "%";
        /// Also publish Table 4-12 (grids and intensities tested) from these data.
        intensity_table: bool = false, unit "";
        /// CL axis of the figure ([] for automatic); the dissertation's is 0…1.4.
        figure_cl_axis: Vec<f64> = vec![0.0, 1.4], unit "1";
        /// CM axis of the figure ([] for automatic). The dissertation's is −0.45…0,
        /// which the sweep model's CM at the stated Λ = 30° does not reach, so the
        /// default is automatic.
        figure_cm_axis: Vec<f64> = Vec::new(), unit "1";
    }
}

/// The dynamic-test regression step.
pub struct DynamicRegression;

/// The `model` artifact: the CL, CD and CM fits of one family, with the
/// provenance note of the data they came from (downstream artifacts repeat it,
/// so "reconstructed data" follows the numbers through the pipeline).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FittedFamily {
    pub family: DynamicFamily,
    pub data_note: String,
    /// CL, CD, CM in that order.
    pub models: Vec<DynamicModel>,
}

/// Published ids per family: natural table, coded table, figure.
fn ids(family: DynamicFamily) -> (&'static str, &'static str, &'static str) {
    match family {
        DynamicFamily::Sweep => ("table_4_13", "table_4_14", "fig_4_10"),
        DynamicFamily::Dihedral => ("table_4_15", "table_4_16", "fig_4_11"),
    }
}

impl Step for DynamicRegression {
    type Params = DynamicRegressionParams;
    const KIND: &'static str = "dynamic_regression";
    const VERSION: u32 = 3;
    const SUMMARY: &'static str =
        "REEF dynamic tests (Sec 4.2): stepwise quadratic response surfaces, Tables 4-13…4-16, Figs 4-10/4-11";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::file(
            "data",
            &["csv"],
            "dynamic tunnel runs of one family (schema in data/README.md)",
        )]
    }

    fn outputs(p: &DynamicRegressionParams) -> Vec<OutputSpec> {
        let (natural, coded, figure) = ids(p.family);
        let f = p.family.name();
        let mut out = vec![
            OutputSpec::internal(
                "model",
                "the fitted CL, CD and CM models (coded and natural, with statistics)",
            ),
            OutputSpec::table(natural, format!("{f} model, natural units")),
            OutputSpec::table(coded, format!("{f} model, coded units")),
            OutputSpec::table(
                &format!("ch4_{f}_term_significance"),
                "every full-model term: kept or dropped, and why",
            ),
            OutputSpec::table(
                &format!("ch4_{f}_fit_summary"),
                "observations, terms, residual sd, R² and adjusted R² per response",
            ),
            OutputSpec::table(
                &format!("ch4_{f}_turbulence_section"),
                "the CL maximum and CM slope along I at the figure's conditions",
            ),
            OutputSpec::figure(
                figure,
                "CL and CM against turbulence intensity at the stated conditions",
            ),
        ];
        if p.intensity_table {
            out.push(OutputSpec::table(
                "table_4_12",
                "turbulence grids and the intensities tested",
            ));
        }
        out
    }

    fn run(
        p: &DynamicRegressionParams,
        inputs: &Inputs,
        _: &StepContext,
    ) -> anyhow::Result<Outputs> {
        let file = inputs.file("data")?;
        let note = provenance_note(file);
        let runs = read_dynamic(file)?;
        if let Some(r) = runs.iter().find(|r| r.family != p.family) {
            anyhow::bail!(
                "{}: run `{}` belongs to the {} family but this step fits the {} family",
                file.path,
                r.run_id,
                r.family.name(),
                p.family.name()
            );
        }
        let options = EliminationOptions {
            alpha_out: p.alpha_out,
            forced: p.forced.clone(),
        };
        let models = fit_dynamic_models(&runs, p.family, &options)
            .map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let conditions = section_conditions(p);
        let curves = turbulence_response_curves(&models[0], &models[2], &conditions)?;

        let (natural_id, coded_id, figure_id) = ids(p.family);
        let f = p.family.name();
        let mut out = Outputs::new();
        out.value(
            "model",
            &FittedFamily {
                family: p.family,
                data_note: note.clone(),
                models: models.clone(),
            },
        )?;
        out.table(natural_id, coefficient_table(&models, false, &note));
        out.table(coded_id, coefficient_table(&models, true, &note));
        out.table(
            &format!("ch4_{f}_term_significance"),
            significance_table(&models, p.alpha_out, &note),
        );
        out.table(&format!("ch4_{f}_fit_summary"), fit_summary(&models, &note));
        out.table(
            &format!("ch4_{f}_turbulence_section"),
            section_table(&curves, &note),
        );
        out.figure(figure_id, section_figure(&curves, p, &note)?);
        if p.intensity_table {
            out.table("table_4_12", intensity_table(&runs, &note));
        }
        Ok(out)
    }
}

fn section_conditions(p: &DynamicRegressionParams) -> SectionConditions {
    let mut c = match p.family {
        DynamicFamily::Sweep => SectionConditions::figure_4_10(),
        DynamicFamily::Dihedral => SectionConditions::figure_4_11(),
    };
    c.fixed.insert(
        DynamicFactor::AngleOfAttack.key().to_owned(),
        p.section_alpha_deg,
    );
    if p.section_configuration_deg >= 0.0 {
        c.fixed.insert(
            p.family.configuration_factor().key().to_owned(),
            p.section_configuration_deg,
        );
    }
    c.intensity_max_pct = p.section_intensity_max_pct;
    c
}

/// A readable name for a term key (`a*ad` → `α–α̇`).
fn term_label(key: &str) -> String {
    let factor = |k: &str| {
        match k {
            "a" => "α",
            "L" => "Λ_LE",
            "G" => "Γ",
            "ad" => "α̇",
            "td" => "θ̇",
            "I" => "I",
            other => other,
        }
        .to_owned()
    };
    match key {
        "1" => "0th order".into(),
        k if k.contains('*') => k.split('*').map(factor).collect::<Vec<_>>().join("–"),
        k if k.ends_with("^2") => format!("{}²", factor(k.trim_end_matches("^2"))),
        k => factor(k),
    }
}

/// Terms retained by any response, in full-model order.
fn retained_union(models: &[DynamicModel]) -> Vec<String> {
    models[0]
        .fit
        .significance
        .iter()
        .map(|s| s.term.clone())
        .filter(|t| {
            models.iter().any(|m| {
                m.fit
                    .significance
                    .iter()
                    .any(|s| &s.term == t && s.decision != TermDecision::Dropped)
            })
        })
        .collect()
}

/// Tables 4-13…4-16: one row per retained term, 0 where a response dropped it.
fn coefficient_table(models: &[DynamicModel], coded: bool, note: &str) -> Table {
    let family = models[0].family;
    let mut t = Table::new(
        format!(
            "{} {} model: coefficients of CL, CD and CM{}",
            if coded { "Coded" } else { "Natural" },
            family.name(),
            if coded {
                " in coded units z = (x − c)/h (I in %: c = 2.37, h = 1.48 on the shipped data)"
            } else {
                " in natural units (deg, deg/s, %)"
            }
        ),
        &["term", "description", "CL", "CD", "CM"],
    )
    .with_all_precision(Precision::Significant(3))
    .note(note)
    .note("0: term removed by backward elimination for that response.");
    for key in retained_union(models) {
        let mut row: Vec<Cell> = vec![key.as_str().into(), term_label(&key).into()];
        for m in models {
            let v = if coded {
                m.fit.coded_coefficient(&key)
            } else {
                m.fit.natural_coefficient(&key)
            };
            row.push(v.unwrap_or(0.0).into());
        }
        t.push(row);
    }
    t
}

/// Every full-model term of every response: decision, step, statistics.
fn significance_table(models: &[DynamicModel], alpha_out: f64, note: &str) -> Table {
    let mut t = Table::new(
        format!(
            "Backward elimination of the {} models (α_out = {alpha_out}): full-model and at-decision t-tests in coded units",
            models[0].family.name()
        ),
        &[
            "response",
            "term",
            "description",
            "decision",
            "elimination_step",
            "full_estimate_coded",
            "full_standard_error_coded",
            "full_p_value",
            "decision_estimate_coded",
            "decision_p_value",
            "natural_estimate",
        ],
    )
    .with_all_precision(Precision::Significant(3))
    .with_precision("elimination_step", Precision::Plain)
    .note(note);
    for m in models {
        for s in &m.fit.significance {
            t.push(vec![
                m.coefficient.symbol().into(),
                s.term.as_str().into(),
                term_label(&s.term).into(),
                match s.decision {
                    TermDecision::Forced => "forced",
                    TermDecision::Retained => "retained",
                    TermDecision::Dropped => "dropped",
                }
                .into(),
                s.elimination_step.into(),
                s.full_model.estimate.into(),
                s.full_model.standard_error.into(),
                s.full_model.p_value.into(),
                s.at_decision.estimate.into(),
                s.at_decision.p_value.into(),
                s.natural_estimate.into(),
            ]);
        }
    }
    t
}

fn fit_summary(models: &[DynamicModel], note: &str) -> Table {
    let mut t = Table::new(
        format!("Fit statistics of the {} models", models[0].family.name()),
        &[
            "response",
            "observations",
            "terms",
            "residual_dof",
            "residual_sd",
            "r_squared",
            "adjusted_r_squared",
            "full_model_r_squared",
        ],
    )
    .with_all_precision(Precision::Significant(6))
    .with_precision("observations", Precision::Plain)
    .with_precision("terms", Precision::Plain)
    .with_precision("residual_dof", Precision::Plain)
    .note(note);
    for m in models {
        let f = &m.fit;
        t.push(vec![
            m.coefficient.symbol().into(),
            f.observations.into(),
            f.terms.len().into(),
            f.residual_dof.into(),
            f.residual_sd.into(),
            f.r_squared.into(),
            f.adjusted_r_squared.into(),
            f.full_model_r_squared.into(),
        ]);
    }
    t
}

fn section_table(curves: &TurbulenceResponseCurves, note: &str) -> Table {
    let mut t = Table::new(
        "CL and CM along turbulence intensity at the figure's conditions: CL maximum, CM line",
        &["quantity", "value"],
    )
    .with_precision("value", Precision::Significant(5))
    .note(note);
    let cm = &curves.pitching_moment.polynomial;
    let rows: Vec<(&str, Option<f64>)> = vec![
        (
            "cl_max_intensity_pct",
            curves.lift.maximum.map(|m| m.intensity_pct),
        ),
        ("cl_max", curves.lift.maximum.map(|m| m.value)),
        (
            "cl_at_zero_intensity",
            curves.lift.polynomial.first().copied(),
        ),
        ("cm_at_zero_intensity", cm.first().copied()),
        ("cm_slope_per_pct", cm.get(1).copied()),
        (
            "cm_at_max_intensity",
            curves.pitching_moment.values.last().copied(),
        ),
    ];
    for (q, v) in rows {
        t.push(vec![q.into(), v.into()]);
    }
    for (k, v) in &curves.conditions.fixed {
        t.push(vec![format!("condition_{k}").into(), (*v).into()]);
    }
    t
}

/// An axis range parameter: empty for automatic, else exactly two values.
fn axis(name: &str, range: &[f64]) -> anyhow::Result<Option<[f64; 2]>> {
    match range {
        [] => Ok(None),
        [lo, hi] if lo < hi => Ok(Some([*lo, *hi])),
        _ => anyhow::bail!(
            "parameter `{name}`: expected [] or [low, high] with low < high, got {range:?}"
        ),
    }
}

/// Figure 4-10/4-11: CL and CM against I, the CL maximum marked.
fn section_figure(
    curves: &TurbulenceResponseCurves,
    p: &DynamicRegressionParams,
    note: &str,
) -> anyhow::Result<Figure> {
    let family = p.family;
    let x = &curves.intensity_pct;
    let conditions: Vec<String> = curves
        .conditions
        .fixed
        .iter()
        .map(|(k, v)| {
            format!(
                "{} = {v}{}",
                term_label(k),
                if k == "ad" || k == "td" {
                    " deg/s"
                } else {
                    "°"
                }
            )
        })
        .collect();
    let mut lift = Panel::new("Lift coefficient", "Turbulence intensity (%)", "CL")
        .legend(Legend::LowerLeft)
        .with(Series::line("CL", x, &curves.lift.values).color(0));
    if let Some(m) = curves.lift.maximum {
        lift.push(
            Series::new(
                format!("maximum at I = {:.3} %", m.intensity_pct),
                SeriesKind::VLine { x: m.intensity_pct },
            )
            .color(6)
            .dotted(),
        );
    }
    let mut moment = Panel::new(
        "Pitching-moment coefficient",
        "Turbulence intensity (%)",
        "CM",
    )
    .legend(Legend::LowerRight)
    .with(Series::line("CM", x, &curves.pitching_moment.values).color(1));
    lift.x.range = Some([
        curves.conditions.intensity_min_pct,
        curves.conditions.intensity_max_pct,
    ]);
    moment.x.range = lift.x.range;
    lift.y.range = axis("figure_cl_axis", &p.figure_cl_axis)?;
    moment.y.range = axis("figure_cm_axis", &p.figure_cm_axis)?;
    Ok(Figure::grid(
        format!(
            "Lift and pitch coefficient changes with turbulence intensity in the {} model ({})",
            family.name(),
            conditions.join(", ")
        ),
        2,
        vec![lift, moment],
    )
    .with_footnote(note))
}

/// Table 4-12: the grids and the intensities measured with them.
fn intensity_table(runs: &[DynamicRun], note: &str) -> Table {
    let mut t = Table::new(
        "Experimental turbulence intensities tested",
        &["grid", "turbulence_intensity_pct", "runs"],
    )
    .note(note);
    for grid in [
        TurbulenceGrid::None,
        TurbulenceGrid::Grid1,
        TurbulenceGrid::Grid2,
    ] {
        let at: Vec<&DynamicRun> = runs.iter().filter(|r| r.grid == grid).collect();
        if let Some(first) = at.first() {
            t.push(vec![
                grid.name().into(),
                first.turbulence_intensity_pct.into(),
                at.len().into(),
            ]);
        }
    }
    t
}
