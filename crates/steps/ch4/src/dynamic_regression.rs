//! Step `dynamic_regression`: the REEF dynamic tests of Sec 4.2 for one model
//! family — full quadratic response surfaces in coded units (Eq 4-16…4-18),
//! backward elimination with p-value pruning, natural and coded tables
//! (Tables 4-13…4-16), the significance of every term, Figures 4-10/4-11.

use super::tunnel_data::{provenance_note, read_dynamic};
use mavpc_aero::tunnel::{
    design_summary, fit_dynamic_models, turbulence_response_curves, DesignSummary, DynamicFactor,
    DynamicFamily, DynamicModel, DynamicRun, SectionConditions, TurbulenceGrid,
    TurbulenceResponseCurves,
};
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::regression::{EliminationOptions, ForcedTerms, TermDecision};
use mavpc_render::figures::{Figure, Legend, Panel, Series, SeriesKind};
use mavpc_render::tables::{Precision, QuantityRow, Table};
use serde::{Deserialize, Serialize};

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
        /// Runs off the design's levels (a value of a factor that no other run
        /// uses while its other values each have several runs, like α = 7° in
        /// a ±10° design): `accept` fits them and names each in a warning and
        /// in the tables' notes; `reject` (strict mode) stops with an error
        /// naming the first.
        off_design: OffDesignPolicy = OffDesignPolicy::Accept, unit "";
    }
}

/// What to do with runs off the design's levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OffDesignPolicy {
    /// Fit them, with a warning naming each.
    Accept,
    /// Strict mode: an error naming the first.
    Reject,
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

/// The artifacts of one family's fit.
pub struct FamilyIds {
    /// Tables 4-13 / 4-15: coefficients in natural units.
    pub natural: TableId<CoefficientRow>,
    /// Tables 4-14 / 4-16: coefficients in coded units.
    pub coded: TableId<CoefficientRow>,
    pub term_significance: TableId<TermSignificanceRow>,
    pub fit_summary: TableId<FitSummaryRow>,
    /// The CL maximum and CM line along I at the figure's conditions.
    pub turbulence_section: TableId<QuantityRow>,
    /// Figs 4-10 / 4-11.
    pub figure: FigureId,
}

/// The sweep family (Tables 4-13/4-14, Fig 4-10).
pub const SWEEP: FamilyIds = FamilyIds {
    natural: TableId::new("table_4_13"),
    coded: TableId::new("table_4_14"),
    term_significance: TableId::new("ch4_sweep_term_significance"),
    fit_summary: TableId::new("ch4_sweep_fit_summary"),
    turbulence_section: TableId::new("ch4_sweep_turbulence_section"),
    figure: FigureId::new("fig_4_10"),
};

/// The dihedral family (Tables 4-15/4-16, Fig 4-11).
pub const DIHEDRAL: FamilyIds = FamilyIds {
    natural: TableId::new("table_4_15"),
    coded: TableId::new("table_4_16"),
    term_significance: TableId::new("ch4_dihedral_term_significance"),
    fit_summary: TableId::new("ch4_dihedral_fit_summary"),
    turbulence_section: TableId::new("ch4_dihedral_turbulence_section"),
    figure: FigureId::new("fig_4_11"),
};

/// Table 4-12: the turbulence grids and their intensities.
pub const TABLE_4_12: TableId<IntensityRow> = TableId::new("table_4_12");
/// The fitted models, for the Chapter 6 scaling.
pub const MODEL: ValueId<FittedFamily> = ValueId::new("model");

/// The published ids of `family`.
pub fn ids(family: DynamicFamily) -> &'static FamilyIds {
    match family {
        DynamicFamily::Sweep => &SWEEP,
        DynamicFamily::Dihedral => &DIHEDRAL,
    }
}

/// One term of Tables 4-13…4-16 (0 where the elimination removed it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoefficientRow {
    /// The term key (`a`, `a*I`, `I^2`, …).
    pub term: String,
    pub description: String,
    #[serde(rename = "CL")]
    pub cl: f64,
    #[serde(rename = "CD")]
    pub cd: f64,
    #[serde(rename = "CM")]
    pub cm: f64,
}

/// One full-model term of one response: the elimination's decision and its t-tests.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TermSignificanceRow {
    pub response: String,
    pub term: String,
    pub description: String,
    /// `forced`, `retained` or `dropped`.
    pub decision: String,
    pub elimination_step: Option<usize>,
    pub full_estimate_coded: f64,
    pub full_standard_error_coded: f64,
    pub full_p_value: f64,
    pub decision_estimate_coded: f64,
    pub decision_p_value: f64,
    pub natural_estimate: Option<f64>,
}

/// The fit statistics of one response.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitSummaryRow {
    pub response: String,
    pub observations: usize,
    pub terms: usize,
    pub residual_dof: usize,
    pub residual_sd: f64,
    pub r_squared: f64,
    pub adjusted_r_squared: f64,
    pub full_model_r_squared: f64,
}

/// The data note, with the runs off the design's levels named (file, data row,
/// run and factor) under `accept`; under `reject` the first is an error.
fn with_off_design_note(
    note: String,
    file: &str,
    design: &DesignSummary,
    policy: OffDesignPolicy,
) -> anyhow::Result<String> {
    let described: Vec<String> = design
        .off_design
        .iter()
        .map(|o| {
            format!(
                "{file}: data row {} (run `{}`): {} = {} is used by no other run",
                o.run + 1,
                o.run_id,
                o.factor.column(),
                o.value
            )
        })
        .collect();
    match (described.first(), policy) {
        (None, _) => Ok(note),
        (Some(first), OffDesignPolicy::Reject) => anyhow::bail!(
            "{first}: an off-design point, rejected by `off_design: reject` (remove the run, or set `off_design: accept`)"
        ),
        (Some(_), OffDesignPolicy::Accept) => {
            for d in &described {
                eprintln!("warning: {d}: off-design point, fitted (`off_design: reject` stops instead)");
            }
            Ok(format!(
                "{note} Off-design points fitted: {}.",
                described.join("; ")
            ))
        }
    }
}

/// One turbulence grid of Table 4-12.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntensityRow {
    pub grid: String,
    pub turbulence_intensity_pct: f64,
    pub runs: usize,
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
        let ids = ids(p.family);
        let f = p.family.name();
        let mut out = vec![
            MODEL.output("the fitted CL, CD and CM models (coded and natural, with statistics)"),
            ids.natural.output(format!("{f} model, natural units")),
            ids.coded.output(format!("{f} model, coded units")),
            ids.term_significance
                .output("every full-model term: kept or dropped, and why"),
            ids.fit_summary
                .output("observations, terms, residual sd, R² and adjusted R² per response"),
            ids.turbulence_section
                .output("the CL maximum and CM slope along I at the figure's conditions"),
            ids.figure
                .output("CL and CM against turbulence intensity at the stated conditions"),
        ];
        if p.intensity_table {
            out.push(TABLE_4_12.output("turbulence grids and the intensities tested"));
        }
        out
    }

    fn run(
        p: &DynamicRegressionParams,
        inputs: &Inputs,
        _: &StepContext,
    ) -> anyhow::Result<Outputs> {
        let file = inputs.file("data")?;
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
        let family_runs: Vec<&DynamicRun> = runs.iter().collect();
        let design = design_summary(&family_runs, p.family);
        let note = with_off_design_note(provenance_note(file), &file.path, &design, p.off_design)?;
        let options = EliminationOptions {
            alpha_out: p.alpha_out,
            forced: p.forced.clone(),
        };
        let models = fit_dynamic_models(&runs, p.family, &options)
            .map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let conditions = section_conditions(p);
        let curves = turbulence_response_curves(&models[0], &models[2], &conditions)?;

        let ids = ids(p.family);
        let mut out = Outputs::new();
        out.value(
            MODEL,
            &FittedFamily {
                family: p.family,
                data_note: note.clone(),
                models: models.clone(),
            },
        )?;
        out.table(ids.natural, coefficient_table(&models, false, &note));
        out.table(ids.coded, coefficient_table(&models, true, &note));
        out.table(
            ids.term_significance,
            significance_table(&models, p.alpha_out, &note),
        );
        out.table(ids.fit_summary, fit_summary(&models, &note));
        out.table(
            ids.turbulence_section,
            section_table(&curves, p.family, &note),
        );
        out.figure(ids.figure, section_figure(&curves, p, &note)?);
        if p.intensity_table {
            out.table(TABLE_4_12, intensity_table(&runs, &note));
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
    let coefficient = |m: &DynamicModel, key: &str| {
        if coded {
            m.fit.coded_coefficient(key)
        } else {
            m.fit.natural_coefficient(key)
        }
        .unwrap_or(0.0)
    };
    let rows: Vec<CoefficientRow> = retained_union(models)
        .into_iter()
        .map(|key| CoefficientRow {
            description: term_label(&key),
            cl: coefficient(&models[0], &key),
            cd: coefficient(&models[1], &key),
            cm: coefficient(&models[2], &key),
            term: key,
        })
        .collect();
    let ids = ids(family);
    let id = if coded { ids.coded } else { ids.natural };
    id.table(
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
        &rows,
    )
    .with_all_precision(Precision::Significant(3))
    .note(note)
    .note("0: term removed by backward elimination for that response.")
}

/// Every full-model term of every response: decision, step, statistics.
fn significance_table(models: &[DynamicModel], alpha_out: f64, note: &str) -> Table {
    let rows: Vec<TermSignificanceRow> = models
        .iter()
        .flat_map(|m| {
            m.fit.significance.iter().map(|s| TermSignificanceRow {
                response: m.coefficient.symbol().to_owned(),
                term: s.term.clone(),
                description: term_label(&s.term),
                decision: match s.decision {
                    TermDecision::Forced => "forced",
                    TermDecision::Retained => "retained",
                    TermDecision::Dropped => "dropped",
                }
                .to_owned(),
                elimination_step: s.elimination_step,
                full_estimate_coded: s.full_model.estimate,
                full_standard_error_coded: s.full_model.standard_error,
                full_p_value: s.full_model.p_value,
                decision_estimate_coded: s.at_decision.estimate,
                decision_p_value: s.at_decision.p_value,
                natural_estimate: s.natural_estimate,
            })
        })
        .collect();
    ids(models[0].family)
        .term_significance
        .table(
            format!(
                "Backward elimination of the {} models (α_out = {alpha_out}): full-model and at-decision t-tests in coded units",
                models[0].family.name()
            ),
            &rows,
        )
        .with_all_precision(Precision::Significant(3))
        .with_precision("elimination_step", Precision::Plain)
        .note(note)
}

fn fit_summary(models: &[DynamicModel], note: &str) -> Table {
    let rows: Vec<FitSummaryRow> = models
        .iter()
        .map(|m| FitSummaryRow {
            response: m.coefficient.symbol().to_owned(),
            observations: m.fit.observations,
            terms: m.fit.terms.len(),
            residual_dof: m.fit.residual_dof,
            residual_sd: m.fit.residual_sd,
            r_squared: m.fit.r_squared,
            adjusted_r_squared: m.fit.adjusted_r_squared,
            full_model_r_squared: m.fit.full_model_r_squared,
        })
        .collect();
    ids(models[0].family)
        .fit_summary
        .table(
            format!("Fit statistics of the {} models", models[0].family.name()),
            &rows,
        )
        .with_all_precision(Precision::Significant(6))
        .with_precision("observations", Precision::Plain)
        .with_precision("terms", Precision::Plain)
        .with_precision("residual_dof", Precision::Plain)
        .note(note)
}

fn section_table(curves: &TurbulenceResponseCurves, family: DynamicFamily, note: &str) -> Table {
    let cm = &curves.pitching_moment.polynomial;
    let rows: Vec<QuantityRow> = [
        QuantityRow::new(
            "cl_max_intensity_pct",
            curves.lift.maximum.map(|m| m.intensity_pct),
        ),
        QuantityRow::new("cl_max", curves.lift.maximum.map(|m| m.value)),
        QuantityRow::new(
            "cl_at_zero_intensity",
            curves.lift.polynomial.first().copied(),
        ),
        QuantityRow::new("cm_at_zero_intensity", cm.first().copied()),
        QuantityRow::new("cm_slope_per_pct", cm.get(1).copied()),
        QuantityRow::new(
            "cm_at_max_intensity",
            curves.pitching_moment.values.last().copied(),
        ),
    ]
    .into_iter()
    .chain(
        curves
            .conditions
            .fixed
            .iter()
            .map(|(k, v)| QuantityRow::new(format!("condition_{k}"), *v)),
    )
    .collect();
    ids(family)
        .turbulence_section
        .table(
            "CL and CM along turbulence intensity at the figure's conditions: CL maximum, CM line",
            &rows,
        )
        .with_precision("value", Precision::Significant(5))
        .note(note)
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
    let mut lift = Panel::new("Lift coefficient", "Turbulence intensity (%)", "C_L (–)")
        .legend(Legend::LowerLeft)
        .with(Series::line("C_L", x, &curves.lift.values).color(0));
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
        "C_M (–)",
    )
    .legend(Legend::LowerRight)
    .with(Series::line("C_M", x, &curves.pitching_moment.values).color(1));
    lift.x.range = Some([
        curves.conditions.intensity_min_pct,
        curves.conditions.intensity_max_pct,
    ]);
    moment.x.range = lift.x.range;
    // The published axes, widened where our curves leave them.
    lift.y.range = axis("figure_cl_axis", &p.figure_cl_axis)?;
    moment.y.range = axis("figure_cm_axis", &p.figure_cm_axis)?;
    (lift.y.cover, moment.y.cover) = (true, true);
    Ok(Figure::grid(
        format!(
            "Lift and pitch coefficient changes with turbulence intensity in the {} model ({}; \
             the dissertation's axes, widened where a curve leaves them)",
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
    let rows: Vec<IntensityRow> = [
        TurbulenceGrid::None,
        TurbulenceGrid::Grid1,
        TurbulenceGrid::Grid2,
    ]
    .into_iter()
    .filter_map(|grid| {
        let at: Vec<&DynamicRun> = runs.iter().filter(|r| r.grid == grid).collect();
        at.first().map(|first| IntensityRow {
            grid: grid.name().to_owned(),
            turbulence_intensity_pct: first.turbulence_intensity_pct,
            runs: at.len(),
        })
    })
    .collect();
    TABLE_4_12
        .table("Experimental turbulence intensities tested", &rows)
        .note(note)
}
