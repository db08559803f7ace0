//! Step `avl_scaling`: the AVL model of Eq 6-36 made parametric in turbulence
//! intensity by the ratio rule of Eq 6-37, from the sweep-family regression
//! (Table 4-13) → Eq 6-38 (Sec 6.1–6.2).

use crate::equation::{publish_equation, DocumentId};
use mavpc_aero::avl::parse_avl_model;
use mavpc_aero::avl::AvlModel;
use mavpc_aero::longitudinal::{
    moment_trim, scale_avl_model, trim_alpha_from_avl, AlphaDotCoupling, AvlScaling, MomentTrim,
    ScalingConventions, SlopeUnits, TrimState, TrimVelocity, TunnelCoefficients, XAlphaForm,
    ZAlphaForm,
};
use mavpc_aero::models::ModelArtifact;
use mavpc_aero::tunnel::DynamicFamily;
use mavpc_engine::{
    InputSpec, Inputs, ModelId, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_render::tables::{format_full, Precision, Table};
use mavpc_steps_ch4::FittedFamily;
use serde::{Deserialize, Serialize};

/// Where the trim state comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimSource {
    /// The `trim_*` and `derivative_alpha_rad` parameters (calibrated against
    /// the publication).
    Calibrated,
    /// Derived without the publication: α0 = asin(−A(u̇, q)/V) from the AVL
    /// model, CL/CD/CM from the regression at α0 (I = 0, zero rates), the α
    /// cross terms at α0; only `mass_time_s` is taken from the parameters.
    APriori,
    /// Derived from the regression alone (Eq 6-22…6-24 without thrust): α0
    /// where the fitted CM(α; I = 0) is zero with negative slope in the tested
    /// α range, CL/CD there, θ0 and the weight coefficient of the glide; only
    /// `mass_time_s` is taken from the parameters. Needs `slope_units:
    /// per_radian`.
    MomentTrim,
}

mavpc_engine::step_params! {
    /// Parameters of `avl_scaling`. None of the trim values is printed in the
    /// dissertation: the defaults are calibrated against the publication (a
    /// minimax fit of all 24 printed numbers of Eq 6-38 and Eq 6-40), not
    /// derived; `trim: a_priori` derives them instead.
    pub struct AvlScalingParams {
        /// Trim source: `calibrated` (the values below), `a_priori` (α0 from
        /// the AVL entry A(u̇, q), trim coefficients from the regression at α0)
        /// or `moment_trim` (α0 where the fitted CM is zero at I = 0, Eq 6-24;
        /// needs `slope_units: per_radian`).
        trim: TrimSource = TrimSource::Calibrated, unit "";
        /// Trim angle of attack α0 in the sines and cosines of Eq 6-25…6-34.
        /// Calibrated against the publication, not derived (the AVL entry
        /// A(u̇, q) = −V sin α0 + X_q independently gives 0.1947).
        trim_alpha_rad: f64 = 0.195446, unit "rad";
        /// Mass time M = m·u0/(Q·S_ref), the only mass-dependent quantity left
        /// after the ratio (it enters next to the α̇ derivatives). Calibrated
        /// against the publication, not derived (GenMAV mass and inertia are
        /// not printed); also used by `trim: a_priori`.
        mass_time_s: f64 = 3.755191, unit "s";
        /// CL_trim at I = 0 (Eq 6-7). Calibrated against the publication, not
        /// derived (no single α of Table 4-13 gives all three trim values).
        trim_lift_coefficient: f64 = 0.671178, unit "1";
        /// CD_trim at I = 0 (Eq 6-8). Calibrated against the publication, not derived.
        trim_drag_coefficient: f64 = 0.021956, unit "1";
        /// CM_trim at I = 0 (Eq 6-9). Calibrated against the publication, not
        /// derived (the tunnel model is not moment-trimmed: its reference point
        /// is not the centre of gravity).
        trim_pitching_moment_coefficient: f64 = -0.225770, unit "1";
        /// α at which the α–α̇ cross terms and CD_α²·α are evaluated (calibrated
        /// set: 0, i.e. the cross terms are not used).
        derivative_alpha_rad: f64 = 0.0, unit "rad";
        /// How the per-degree slopes enter: `natural_as_is` (as if per radian,
        /// as the dissertation did; reproduces Eq 6-38) or `per_radian`
        /// (converted, physically consistent).
        slope_units: SlopeUnits = SlopeUnits::NaturalAsIs, unit "";
        /// Z-equation ∆α bracket: `thesis` (c·(CD_t − CL_α), as printed in Eq 6-26
        /// and needed by Eq 6-38) or `corrected` (−c·(CL_α + CD_t)).
        z_alpha_form: ZAlphaForm = ZAlphaForm::Thesis, unit "";
        /// X-equation CD_α² factor: `thesis` (1, Eq 6-25) or `corrected` (2).
        x_alpha_form: XAlphaForm = XAlphaForm::Thesis, unit "";
        /// α̇ coupling signs: `pitch_reversed` (CM_α̇ coupling opposite to the
        /// printed Eq 6-34; reproduces Eq 6-38), `all_reversed` (all α̇
        /// derivatives reversed: conventional signs, nearly as good),
        /// `as_printed` or `removed`.
        alpha_dot_coupling: AlphaDotCoupling = AlphaDotCoupling::PitchReversed, unit "";
        /// Trim velocities: `body_components` (u0 = V cos α0, w0 = V sin α0) or
        /// `flight_speed_u0` (u0 = V).
        trim_velocity: TrimVelocity = TrimVelocity::BodyComponents, unit "";
        /// Regression terms to leave out of the scaling, by name as in the
        /// regression tables (`td*I`): needed only for a term the ratio rule
        /// cannot map (a θ̇·I term would scale the q column); each one dropped
        /// is noted in Eq 6-38.
        drop_terms: Vec<String> = Vec::new(), unit "";
    }
}

/// The AVL-ratio scaling step.
pub struct AvlRatioScaling;

/// Eq 6-38 as a [`ModelArtifact`], for `linearize` and `modal_parametric`.
pub const MODEL: ValueId<ModelArtifact> = ValueId::new("model");
/// Eq 6-38: A0, A1, A2, B (I in %).
pub const EQ_6_38: ModelId = ModelId::new("eq_6_38");
/// Eq 6-38 in LaTeX.
pub const EQ_6_38_TEX: DocumentId = DocumentId::new("eq_6_38_tex", "models/eq_6_38.tex");
/// The ratio rule of Eq 6-37 entry by entry.
pub const AVL_SCALING: TableId<ScaledEntryRow> = TableId::new("ch6_avl_scaling");
/// The conventions and trim values of the scaling.
pub const AVL_SCALING_CONVENTIONS: TableId<ConventionRow> =
    TableId::new("ch6_avl_scaling_conventions");

/// One scaled entry (i, j) of Eq 6-37: A_ij(I) = A_AVL,ij·P_ij(I)/P_ij(0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScaledEntryRow {
    /// The state whose derivative the row of A gives (`u` for u̇).
    pub rate_of: String,
    /// The state of the column of A.
    pub state: String,
    /// A_AVL,ij (Eq 6-36), the constant of Eq 6-38.
    pub avl_value: f64,
    /// c0, c1, c2 of the normalized tunnel-theory expression P_ij(I).
    pub expression_c0: f64,
    pub expression_c1_per_pct: f64,
    pub expression_c2_per_pct2: f64,
    /// r1 = c1/c0 and r2 = c2/c0.
    pub ratio_r1_per_pct: f64,
    pub ratio_r2_per_pct2: f64,
    /// A1_ij and A2_ij of Eq 6-38.
    pub a1_per_pct: f64,
    pub a2_per_pct2: f64,
}

/// One setting of the scaling with its status (calibrated, derived,
/// convention), for the conventions table and the model's `conventions` list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConventionRow {
    pub setting: String,
    pub value: String,
    pub status: String,
    pub meaning: String,
}

impl ConventionRow {
    fn new(setting: &str, value: String, status: &str, meaning: &str) -> Self {
        Self {
            setting: setting.to_owned(),
            value,
            status: status.to_owned(),
            meaning: meaning.to_owned(),
        }
    }
}

impl Step for AvlRatioScaling {
    type Params = AvlScalingParams;
    const KIND: &'static str = "avl_scaling";
    const VERSION: u32 = 2;
    const SUMMARY: &'static str =
        "AVL model made parametric in turbulence intensity by the ratio rule (Eq 6-37) → Eq 6-38";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::artifact(
                "regression",
                "the sweep-family regression of CL, CD, CM (dynamic_regression `model`, Table 4-13)",
            ),
            InputSpec::file("avl", &["yaml"], "the AVL model (data/avl/genmav.yaml)"),
        ]
    }

    fn outputs(_: &AvlScalingParams) -> Vec<OutputSpec> {
        vec![
            MODEL.output("Eq 6-38 as a ModelArtifact (A0 + A1·I + A2·I² + …, I in %)"),
            EQ_6_38.output("Eq 6-38: A0, A1, A2 (and higher powers if the surface implies them), B (I in %)"),
            EQ_6_38_TEX.output("Eq 6-38 in LaTeX"),
            AVL_SCALING.output(
                "per scaled entry: AVL value, tunnel-theory expression c0 + c1·I + c2·I², ratios, A1, A2",
            ),
            AVL_SCALING_CONVENTIONS.output(
                "the conventions and trim values used, and their status (calibrated, derived, convention)",
            ),
        ]
    }

    fn run(p: &AvlScalingParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let regression = sweep_regression(inputs)?;
        let file = inputs.file("avl")?;
        let avl = parse_avl_model(file.text()?, &file.path)?;
        let tunnel = TunnelCoefficients::from_models(&regression.models, &p.drop_terms)
            .map_err(|e| anyhow::anyhow!("input `regression`: {e}"))?;
        let conventions = scaling_conventions(p);
        let (trim, glide) = trim_state(p, &tunnel, &avl, inputs, &regression.data_note)?;
        let scaling = scale_avl_model(&avl.longitudinal, &tunnel, &trim, &conventions)
            .map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let settings = settings(p, &trim, glide.as_ref(), &conventions);
        let conventions_text: Vec<String> = settings.iter().map(convention_sentence).collect();
        let mut notes = equation_notes(&regression, &avl, &scaling, &tunnel, &conventions_text);
        notes.extend(calibration_warning(p.trim, &regression));

        let mut out = Outputs::new();
        out.value(
            MODEL,
            &ModelArtifact {
                equation: "Eq 6-38".into(),
                data_note: regression.data_note.clone(),
                conventions: conventions_text,
                model: scaling.model.clone(),
            },
        )?;
        publish_equation::<Self>(
            &mut out,
            EQ_6_38,
            EQ_6_38_TEX,
            &scaling.model,
            "Eq 6-38 (Roberts 2012): longitudinal GenMAV model parametric in turbulence intensity I (%).",
            "I",
            &notes,
        )?;
        out.table(AVL_SCALING, entries_table(&scaling, &regression.data_note));
        out.table(
            AVL_SCALING_CONVENTIONS,
            settings_table(&settings, &regression.data_note),
        );
        Ok(out)
    }
}

/// The input `regression`, which must be the sweep family (Table 4-13, Sec 6.1).
fn sweep_regression(inputs: &Inputs) -> anyhow::Result<FittedFamily> {
    let regression: FittedFamily = inputs.value("regression")?;
    anyhow::ensure!(
        regression.family == DynamicFamily::Sweep,
        "input `regression`: expected the sweep-family model (Table 4-13, Sec 6.1), got the {} family",
        regression.family.name()
    );
    Ok(regression)
}

fn scaling_conventions(p: &AvlScalingParams) -> ScalingConventions {
    ScalingConventions {
        slope_units: p.slope_units,
        z_alpha_form: p.z_alpha_form,
        x_alpha_form: p.x_alpha_form,
        alpha_dot_coupling: p.alpha_dot_coupling,
        trim_velocity: p.trim_velocity,
    }
}

/// The notes of Eq 6-38: provenance of the regression and of the AVL model,
/// the form of A(I), terms left out, and the conventions used.
fn equation_notes(
    regression: &FittedFamily,
    avl: &AvlModel,
    scaling: &AvlScaling,
    tunnel: &TunnelCoefficients,
    conventions: &[String],
) -> Vec<String> {
    let mut notes = vec![
        regression.data_note.clone(),
        avl.provenance_note.clone(),
        format!(
            "A(I) = {}, I = turbulence intensity in %; A0 and B are the AVL model (Eq 6-36); \
             only the u and w columns of rows u̇, ẇ, q̇ depend on I (ratio rule of Eq 6-37).",
            polynomial_form(scaling.model.a.len() - 1)
        ),
    ];
    if let Some(n) = scaling.series_degree {
        notes.push(format!(
            "The regression's α̇ derivatives depend on I, so the tunnel-theory entries are rational in I \
             (through G = 1/(M + c·L_α̇ + s·D_α̇)): A(I) is their Taylor series about I = 0 to degree {n}, \
             where the next term is below 1e-13 of G over I ≤ {} %.",
            format_full(tunnel.intensity_max_pct)
        ));
    }
    if !tunnel.dropped.is_empty() {
        notes.push(format!(
            "Left out of the scaling by the parameter `drop_terms`: {}.",
            tunnel.dropped.join(", ")
        ));
    }
    notes.extend(conventions.iter().cloned());
    notes
}

/// With `trim: calibrated` on data other than the shipped reconstruction, a
/// note that the calibrated trim belongs to the dissertation's data.
fn calibration_warning(trim: TrimSource, regression: &FittedFamily) -> Option<String> {
    let shipped = regression
        .data_note
        .starts_with("Computed from reconstructed data (");
    (trim == TrimSource::Calibrated && !shipped).then(|| {
        "Warning: `trim: calibrated` uses the trim state fitted to the dissertation's printed Eq 6-38 for its own \
         data; these data are not the shipped reconstruction, so use `trim: moment_trim` (α0 where this \
         regression's CM is zero, with `slope_units: per_radian`) or `trim: a_priori` (α0 from the AVL model, \
         trim coefficients from this regression at α0)."
            .to_owned()
    })
}

/// `A0 + A1·I + A2·I²`, or with more powers.
fn polynomial_form(degree: usize) -> String {
    let power = |k: usize| match k {
        0 => "A0".to_owned(),
        1 => "A1·I".to_owned(),
        2 => "A2·I²".to_owned(),
        k => format!("A{k}·I^{k}"),
    };
    (0..=degree).map(power).collect::<Vec<_>>().join(" + ")
}

/// The trim state per `trim`, with the moment trim's glide when derived
/// from it.
fn trim_state(
    p: &AvlScalingParams,
    tunnel: &TunnelCoefficients,
    avl: &AvlModel,
    inputs: &Inputs,
    data_note: &str,
) -> anyhow::Result<(TrimState, Option<MomentTrim>)> {
    let derived = |alpha_rad: f64, [cl, cd, cm]: [f64; 3]| TrimState {
        alpha_rad,
        mass_time_s: p.mass_time_s,
        lift_coefficient: cl,
        drag_coefficient: cd,
        pitching_moment_coefficient: cm,
        derivative_alpha_rad: alpha_rad,
    };
    Ok(match p.trim {
        TrimSource::Calibrated => (
            TrimState {
                alpha_rad: p.trim_alpha_rad,
                mass_time_s: p.mass_time_s,
                lift_coefficient: p.trim_lift_coefficient,
                drag_coefficient: p.trim_drag_coefficient,
                pitching_moment_coefficient: p.trim_pitching_moment_coefficient,
                derivative_alpha_rad: p.derivative_alpha_rad,
            },
            None,
        ),
        TrimSource::APriori => {
            let alpha = trim_alpha_from_avl(&avl.longitudinal, avl.flight_speed_m_s)?;
            let coefficients = tunnel.trim_at(p.slope_units.regression_alpha(alpha));
            (derived(alpha, coefficients), None)
        }
        TrimSource::MomentTrim => {
            let glide = surface_moment_trim(p, tunnel, inputs, data_note)?;
            let coefficients = [
                glide.lift_coefficient,
                glide.drag_coefficient,
                glide.pitching_moment_coefficient,
            ];
            (derived(glide.alpha_rad(), coefficients), Some(glide))
        }
    })
}

/// The moment trim of the regression's own surfaces (Eq 6-22…6-24), which
/// is an angle in the regression's degrees: only per-radian slopes put it
/// back into the per-degree polynomials as that angle. An error names the
/// input and, through `data_note`, the data file.
fn surface_moment_trim(
    p: &AvlScalingParams,
    tunnel: &TunnelCoefficients,
    inputs: &Inputs,
    data_note: &str,
) -> anyhow::Result<MomentTrim> {
    anyhow::ensure!(
        p.slope_units == SlopeUnits::PerRadian,
        "`trim: moment_trim` needs `slope_units: per_radian` (got `{}`): the zero of CM is an angle in degrees, the \
         regression's unit, and `natural_as_is` would put its radian value into the per-degree polynomials, where CM \
         is not zero",
        enum_name(&p.slope_units)
    );
    moment_trim(tunnel).map_err(|e| {
        let regression = inputs.artifacts("regression");
        let source = regression.first().map_or("", |a| a.reference.as_str());
        anyhow::anyhow!("`trim: moment_trim`, input `regression` ({source}; {data_note}): {e}")
    })
}

fn enum_name<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_default()
}

/// The status of a value fitted to the printed digits.
const CALIBRATED: &str = "calibrated against the publication, not derived";
/// The status of a value derived from the fitted CM's zero (Eq 6-24).
const MOMENT_TRIM: &str = "derived (moment trim of the fitted surfaces, Eq 6-22…6-24)";

/// Every setting of the scaling: the trim state, then the conventions.
fn settings(
    p: &AvlScalingParams,
    trim: &TrimState,
    glide: Option<&MomentTrim>,
    c: &ScalingConventions,
) -> Vec<ConventionRow> {
    let mut rows = trim_settings(p, trim);
    rows.extend(glide.map(glide_settings).into_iter().flatten());
    rows.extend(convention_settings(c));
    rows
}

/// The moment trim's glide (Eq 6-22/6-23 without thrust), which the ratio
/// rule does not use (θ0 enters only the AVL θ column, m·g cancels).
fn glide_settings(glide: &MomentTrim) -> Vec<ConventionRow> {
    let row = |setting, value, meaning| {
        ConventionRow::new(setting, format_full(value), MOMENT_TRIM, meaning)
    };
    vec![
        row(
            "trim_pitching_moment_slope_per_deg",
            glide.pitching_moment_slope_per_deg,
            "∂CM/∂α at α0, I = 0 (negative: a stable trim)",
        ),
        row(
            "trim_pitch_attitude_rad",
            glide.pitch_attitude_rad,
            "θ0 of the glide, Eq 6-22/6-23 without thrust (not used: A0 keeps the AVL θ column)",
        ),
        row(
            "weight_coefficient",
            glide.weight_coefficient,
            "C_W = m·g/(Q·S_ref) of the glide, Eq 6-22/6-23 (not used: it cancels in the ratio)",
        ),
    ]
}

/// The trim source and the trim state it gave (Eq 6-7…6-9, Eq 6-25…6-34).
fn trim_settings(p: &AvlScalingParams, trim: &TrimState) -> Vec<ConventionRow> {
    let trim_status = match p.trim {
        TrimSource::Calibrated => CALIBRATED,
        TrimSource::APriori => "derived (a-priori trim)",
        TrimSource::MomentTrim => MOMENT_TRIM,
    };
    let trim_value = |setting, value, meaning| {
        ConventionRow::new(setting, format_full(value), trim_status, meaning)
    };
    vec![
        ConventionRow::new(
            "trim",
            enum_name(&p.trim),
            "choice",
            "source of the trim state",
        ),
        trim_value(
            "trim_alpha_rad",
            trim.alpha_rad,
            "α0 in the sines and cosines of Eq 6-25…6-34",
        ),
        ConventionRow::new(
            "mass_time_s",
            format_full(trim.mass_time_s),
            CALIBRATED,
            "M = m·u0/(Q·S_ref), next to the α̇ derivatives",
        ),
        trim_value(
            "trim_lift_coefficient",
            trim.lift_coefficient,
            "CL_trim at I = 0 (Eq 6-7)",
        ),
        trim_value(
            "trim_drag_coefficient",
            trim.drag_coefficient,
            "CD_trim at I = 0 (Eq 6-8)",
        ),
        trim_value(
            "trim_pitching_moment_coefficient",
            trim.pitching_moment_coefficient,
            "CM_trim at I = 0 (Eq 6-9)",
        ),
        trim_value(
            "derivative_alpha_rad",
            trim.derivative_alpha_rad,
            "α of the α–α̇ cross terms and CD_α²·α",
        ),
    ]
}

/// The conventions of Eq 6-25…6-34, each marked as reproducing the
/// publication or as the alternative.
fn convention_settings(c: &ScalingConventions) -> Vec<ConventionRow> {
    let convention = |setting, value: String, reproducing: bool, meaning| {
        let status = if reproducing {
            "convention reproducing the publication"
        } else {
            "alternative convention"
        };
        ConventionRow::new(setting, value, status, meaning)
    };
    vec![
        convention(
            "slope_units",
            enum_name(&c.slope_units),
            c.slope_units == SlopeUnits::NaturalAsIs,
            "natural_as_is: per-degree slopes used as if per radian",
        ),
        convention(
            "z_alpha_form",
            enum_name(&c.z_alpha_form),
            c.z_alpha_form == ZAlphaForm::Thesis,
            "thesis: Eq 6-26's c·(CD_t − CL_α), a derivation slip",
        ),
        convention(
            "x_alpha_form",
            enum_name(&c.x_alpha_form),
            c.x_alpha_form == XAlphaForm::Thesis,
            "thesis: Eq 6-25's single CD_α²·α0",
        ),
        convention(
            "alpha_dot_coupling",
            enum_name(&c.alpha_dot_coupling),
            c.alpha_dot_coupling == AlphaDotCoupling::PitchReversed,
            "pitch_reversed: CM_α̇ coupling opposite to the printed Eq 6-34",
        ),
        convention(
            "trim_velocity",
            enum_name(&c.trim_velocity),
            c.trim_velocity == TrimVelocity::BodyComponents,
            "body_components: u0 = V cos α0, w0 = V sin α0",
        ),
    ]
}

/// A setting as one sentence of the model's `conventions` list.
fn convention_sentence(s: &ConventionRow) -> String {
    format!("{} = {} ({}): {}", s.setting, s.value, s.status, s.meaning)
}

fn settings_table(settings: &[ConventionRow], note: &str) -> Table {
    AVL_SCALING_CONVENTIONS
        .table(
            "Conventions and trim values of the AVL-ratio scaling (Eq 6-37/6-38)",
            settings,
        )
        .note(note)
        .note(
            "The trim state is not printed in the dissertation; the calibrated values are a minimax fit to the \
             printed digits of Eq 6-38 and Eq 6-40, not a derivation.",
        )
}

fn entries_table(scaling: &AvlScaling, note: &str) -> Table {
    let rows: Vec<ScaledEntryRow> = scaling
        .entries
        .iter()
        .map(|e| ScaledEntryRow {
            rate_of: e.rate_of.clone(),
            state: e.state.clone(),
            avl_value: e.avl_value,
            expression_c0: e.expression[0],
            expression_c1_per_pct: e.expression[1],
            expression_c2_per_pct2: e.expression[2],
            ratio_r1_per_pct: e.relative_per_pct[0],
            ratio_r2_per_pct2: e.relative_per_pct[1],
            a1_per_pct: e.coefficients[0],
            a2_per_pct2: e.coefficients[1],
        })
        .collect();
    let table = AVL_SCALING
        .table(
            "AVL-ratio scaling of Eq 6-37 per entry: A_ij(I) = A_AVL,ij·P_ij(I)/P_ij(0)",
            &rows,
        )
        .with_all_precision(Precision::Significant(6))
        .with_precision("rate_of", Precision::Plain)
        .with_precision("state", Precision::Plain)
        .note(note)
        .note(
            "P_ij: normalized tunnel-theory expression of entry (i, j) from Eq 6-25…6-34 with the Table 4-13 \
             coefficients (constant factors that cancel in the ratio dropped); r1 = c1/c0, r2 = c2/c0.",
        );
    match scaling.model.a.len() - 1 {
        2 => table,
        degree => table.note(format!(
            "A(I) has degree {degree} in I: the powers above I² are in results/models/eq_6_38.json."
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Linearize, ModalParametric};
    use mavpc_engine::{Artifact, ArtifactName, StepRun};
    use mavpc_steps_ch4::dynamic_regression::{self, DynamicRegression};
    use std::path::{Path, PathBuf};

    fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
    }

    /// The shipped sweep data with `extra(α, α̇, θ̇, I)` added to CL and CM
    /// (the regression's noise is orthogonal to the full quadratic, so the
    /// fit returns the shipped coefficients plus the added term), written to
    /// a scratch directory; returns that directory.
    fn generated_data(
        name: &str,
        extra_cl: f64,
        extra_cm: f64,
        term: fn([f64; 4]) -> f64,
    ) -> PathBuf {
        let text =
            std::fs::read_to_string(root().join("data/tunnel/dynamic_reef_sweep.csv")).unwrap();
        let mut lines: Vec<String> = Vec::new();
        let mut header: Vec<String> = Vec::new();
        for line in text.lines() {
            if line.starts_with('#') {
                continue; // not the shipped reconstruction any more
            }
            if header.is_empty() {
                header = line.split(',').map(str::to_owned).collect();
                lines.push(line.to_owned());
                continue;
            }
            let mut cells: Vec<String> = line.split(',').map(str::to_owned).collect();
            let col = |n: &str| header.iter().position(|h| h == n).unwrap();
            let x = |n: &str| cells[col(n)].parse::<f64>().unwrap();
            let t = term([
                x("alpha_deg"),
                x("alpha_dot_deg_s"),
                x("theta_dot_deg_s"),
                x("turbulence_intensity_pct"),
            ]);
            let updated = [("CL", extra_cl), ("CM", extra_cm)].map(|(c, k)| (col(c), x(c) + k * t));
            for (j, v) in updated {
                cells[j] = format!("{v:.12e}");
            }
            lines.push(cells.join(","));
        }
        let dir =
            std::env::temp_dir().join(format!("mavpc-avl-scaling-{name}-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("data/tunnel")).unwrap();
        std::fs::create_dir_all(dir.join("data/avl")).unwrap();
        std::fs::write(dir.join("data/tunnel/sweep.csv"), lines.join("\n")).unwrap();
        std::fs::copy(
            root().join("data/avl/genmav.yaml"),
            dir.join("data/avl/genmav.yaml"),
        )
        .unwrap();
        dir
    }

    /// dynamic_regression → avl_scaling (a-priori trim) → linearize →
    /// modal_parametric on `dir`; returns the regression and Eq 6-38.
    fn chain(
        dir: &Path,
        params: &AvlScalingParams,
    ) -> anyhow::Result<(FittedFamily, ModelArtifact, Vec<String>)> {
        let (regression, scaling) = regression_and_scaling(dir, params)?;
        let linear = StepRun::new()
            .output("model", &scaling, "avl_scaling", MODEL.name())?
            .run::<Linearize>(&Default::default())?;
        StepRun::new()
            .output("quadratic", &scaling, "avl_scaling", MODEL.name())?
            .output(
                "linear",
                &linear,
                "linearize",
                crate::linearize::MODEL.name(),
            )?
            .run::<ModalParametric>(&Default::default())?;
        let fitted: FittedFamily = value(&regression, dynamic_regression::MODEL.name());
        let model: ModelArtifact = value(&scaling, MODEL.name());
        let eq: serde_json::Value = value(&scaling, EQ_6_38.artifact_name());
        let notes = eq["notes"]
            .as_array()
            .map(|n| {
                n.iter()
                    .filter_map(|s| s.as_str().map(str::to_owned))
                    .collect()
            })
            .unwrap_or_default();
        Ok((fitted, model, notes))
    }

    /// dynamic_regression → avl_scaling on `dir`: both steps' outputs.
    fn regression_and_scaling(
        dir: &Path,
        params: &AvlScalingParams,
    ) -> anyhow::Result<(Outputs, Outputs)> {
        let regression = StepRun::new()
            .file("data", dir, "data/tunnel/sweep.csv")?
            .run::<DynamicRegression>(&Default::default())?;
        let scaling = StepRun::new()
            .output(
                "regression",
                &regression,
                "dynamic_sweep",
                dynamic_regression::MODEL.name(),
            )?
            .file("avl", dir, "data/avl/genmav.yaml")?
            .run::<AvlRatioScaling>(params)?;
        Ok((regression, scaling))
    }

    fn value<T: serde::de::DeserializeOwned>(outputs: &Outputs, name: &str) -> T {
        match outputs.get(name) {
            Some(Artifact::Value(v)) => serde_json::from_value(v.clone()).unwrap(),
            _ => panic!("no value artifact `{name}`"),
        }
    }

    fn a_priori() -> AvlScalingParams {
        AvlScalingParams {
            trim: TrimSource::APriori,
            ..Default::default()
        }
    }

    fn coefficient(f: &FittedFamily, response: usize, term: &str) -> f64 {
        f.models[response]
            .fit
            .natural_coefficient(term)
            .unwrap_or(0.0)
    }

    #[test]
    fn an_alpha_intensity_term_runs_through_the_whole_chain() {
        let dir = generated_data("alpha-i", 4.0e-3, -2.5e-3, |[a, _, _, i]| a * i);
        let (fitted, model, notes) = chain(&dir, &a_priori()).unwrap();
        // The regression recovers the generating terms.
        assert!((coefficient(&fitted, 0, "a*I") - 4.0e-3).abs() < 1e-9);
        assert!((coefficient(&fitted, 2, "a*I") + 2.5e-3).abs() < 1e-9);
        // Eq 6-38 stays quadratic; the w column's I slope follows CL_α(I).
        assert_eq!(model.model.a.len(), 3);
        assert!(
            notes
                .iter()
                .any(|n| n.starts_with("A(I) = A0 + A1·I + A2·I²,")),
            "{notes:?}"
        );
        // Not the shipped data with `trim: a_priori`: no calibration warning.
        assert!(!notes.iter().any(|n| n.starts_with("Warning")), "{notes:?}");
        // With the calibrated trim the run warns that it belongs to other data.
        let (_, _, calibrated) = chain(&dir, &Default::default()).unwrap();
        assert!(
            calibrated
                .iter()
                .any(|n| n.starts_with("Warning: `trim: calibrated`")),
            "{calibrated:?}"
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn an_alpha_dot_intensity_term_gives_a_higher_degree_that_the_chain_accepts() {
        let dir = generated_data("alpha-dot-i", 1.5e-3, -8.0e-4, |[_, ad, _, i]| ad * i);
        let (fitted, model, notes) = chain(&dir, &a_priori()).unwrap();
        assert!((coefficient(&fitted, 0, "ad*I") - 1.5e-3).abs() < 1e-9);
        assert!(model.model.a.len() > 3, "{}", model.model.a.len());
        assert!(
            notes
                .iter()
                .any(|n| n.contains("Taylor series about I = 0 to degree")),
            "{notes:?}"
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn a_pitch_rate_intensity_term_is_named_and_can_be_dropped() {
        let dir = generated_data("theta-dot-i", 0.0, 3.0e-3, |[_, _, td, i]| td * i);
        let e = chain(&dir, &a_priori()).unwrap_err().to_string();
        assert!(e.contains("`td*I`") && e.contains("drop_terms"), "{e}");
        let dropped = AvlScalingParams {
            drop_terms: vec!["td*I".to_owned()],
            ..a_priori()
        };
        let (_, _, notes) = chain(&dir, &dropped).unwrap();
        assert!(
            notes.iter().any(|n| n.contains("`drop_terms`: CM: td*I")),
            "{notes:?}"
        );
        std::fs::remove_dir_all(dir).ok();
    }

    fn moment_trimmed() -> AvlScalingParams {
        AvlScalingParams {
            trim: TrimSource::MomentTrim,
            slope_units: SlopeUnits::PerRadian,
            ..Default::default()
        }
    }

    /// The rows of the conventions table, by setting.
    fn settings_of(outputs: &Outputs) -> std::collections::BTreeMap<String, ConventionRow> {
        let Some(Artifact::Table(table)) = outputs.get(AVL_SCALING_CONVENTIONS.artifact_name())
        else {
            panic!("no conventions table");
        };
        let rows: Vec<ConventionRow> = table.rows().unwrap();
        rows.into_iter().map(|r| (r.setting.clone(), r)).collect()
    }

    #[test]
    fn moment_trim_is_the_stable_zero_of_the_fitted_moment() {
        let dir = generated_data("moment-trim", 0.0, 0.0, |_| 0.0);
        chain(&dir, &moment_trimmed()).unwrap();
        let (regression, scaling) = regression_and_scaling(&dir, &moment_trimmed()).unwrap();
        let fitted: FittedFamily = value(&regression, dynamic_regression::MODEL.name());
        // The shipped sweep CM at I = 0 and zero rates is linear in α: its zero.
        let (c0, ca) = (coefficient(&fitted, 2, "1"), coefficient(&fitted, 2, "a"));
        let alpha_deg = -c0 / ca;
        let rows = settings_of(&scaling);
        let number = |s: &str| rows[s].value.parse::<f64>().unwrap();
        assert!((number("trim_alpha_rad") - alpha_deg.to_radians()).abs() < 1e-12);
        assert!(number("trim_pitching_moment_coefficient").abs() < 1e-12);
        assert!(number("trim_pitching_moment_slope_per_deg") < 0.0);
        let cl = coefficient(&fitted, 0, "1") + coefficient(&fitted, 0, "a") * alpha_deg;
        assert!((number("trim_lift_coefficient") - cl).abs() < 1e-9);
        assert!(rows["weight_coefficient"].status.contains("Eq 6-22…6-24"));
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn moment_trim_errors_name_the_key_and_the_input() {
        let dir = generated_data("moment-trim-errors", 0.0, 0.1, |[a, _, _, _]| a);
        // Degrees put in as radians: refused, naming the key to change.
        let natural = AvlScalingParams {
            slope_units: SlopeUnits::NaturalAsIs,
            ..moment_trimmed()
        };
        let e = chain(&dir, &natural).unwrap_err().to_string();
        assert!(
            e.contains("`trim: moment_trim` needs `slope_units: per_radian` (got `natural_as_is`)"),
            "{e}"
        );
        // CM slope made positive (−0.0435 + 0.1 per deg): no stable zero.
        let e = chain(&dir, &moment_trimmed()).unwrap_err().to_string();
        assert!(
            e.contains(
                "input `regression` (dynamic_sweep.model; Computed from data/tunnel/sweep.csv.)"
            ) && e.contains("no zero with negative slope in the tested range α = -10…10°"),
            "{e}"
        );
        std::fs::remove_dir_all(dir).ok();
    }
}
