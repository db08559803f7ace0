//! Step `avl_scaling`: the AVL model of Eq 6-36 made parametric in turbulence
//! intensity by the ratio rule of Eq 6-37, from the sweep-family regression
//! (Table 4-13) → Eq 6-38 (Sec 6.1–6.2).

use mavpc_aero::avl::parse_avl_model;
use mavpc_aero::longitudinal::{
    scale_avl_model, trim_alpha_from_avl, AlphaDotCoupling, AvlScaling, ScalingConventions,
    SlopeUnits, TrimState, TrimVelocity, TunnelCoefficients, XAlphaForm, ZAlphaForm,
};
use mavpc_aero::models::ModelArtifact;
use mavpc_aero::tunnel::DynamicFamily;
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Publish, Step, StepContext};
use mavpc_render::equations::{parametric_json, parametric_latex};
use mavpc_render::tables::{Precision, Table};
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
}

mavpc_engine::step_params! {
    /// Parameters of `avl_scaling`. None of the trim values is printed in the
    /// dissertation: the defaults are calibrated against the publication (a
    /// minimax fit of all 24 printed numbers of Eq 6-38 and Eq 6-40), not
    /// derived; `trim: a_priori` derives them instead.
    pub struct AvlScalingParams {
        /// Trim source: `calibrated` (the values below) or `a_priori` (α0 from
        /// the AVL entry A(u̇, q), trim coefficients from the regression at α0).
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
    }
}

/// The AVL-ratio scaling step.
pub struct AvlRatioScaling;

impl Step for AvlRatioScaling {
    type Params = AvlScalingParams;
    const KIND: &'static str = "avl_scaling";
    const VERSION: u32 = 1;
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
            OutputSpec::internal(
                "model",
                "Eq 6-38 as a ModelArtifact (A0 + A1·I + A2·I², I in %)",
            ),
            OutputSpec::model("eq_6_38", "Eq 6-38: A0, A1, A2, B (I in %)"),
            OutputSpec::new(
                "eq_6_38_tex",
                Publish::Results("models/eq_6_38.tex".into()),
                "Eq 6-38 in LaTeX",
            ),
            OutputSpec::table(
                "ch6_avl_scaling",
                "per scaled entry: AVL value, tunnel-theory expression c0 + c1·I + c2·I², ratios, A1, A2",
            ),
            OutputSpec::table(
                "ch6_avl_scaling_conventions",
                "the conventions and trim values used, and their status (calibrated, derived, convention)",
            ),
        ]
    }

    fn run(p: &AvlScalingParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let regression: FittedFamily = inputs.value("regression")?;
        anyhow::ensure!(
            regression.family == DynamicFamily::Sweep,
            "input `regression`: expected the sweep-family model (Table 4-13, Sec 6.1), got the {} family",
            regression.family.name()
        );
        let file = inputs.file("avl")?;
        let avl = parse_avl_model(file.text()?, &file.path)?;
        let tunnel = TunnelCoefficients::from_models(&regression.models)
            .map_err(|e| anyhow::anyhow!("input `regression`: {e}"))?;
        let conventions = ScalingConventions {
            slope_units: p.slope_units,
            z_alpha_form: p.z_alpha_form,
            x_alpha_form: p.x_alpha_form,
            alpha_dot_coupling: p.alpha_dot_coupling,
            trim_velocity: p.trim_velocity,
        };
        let trim = trim_state(p, &tunnel, &avl)?;
        let scaling = scale_avl_model(&avl.longitudinal, &tunnel, &trim, &conventions)
            .map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let settings = settings(p, &trim, &conventions);
        let conventions_text: Vec<String> = settings
            .iter()
            .map(|s| format!("{} = {} ({}): {}", s.name, s.value, s.status, s.meaning))
            .collect();
        let artifact = ModelArtifact {
            equation: "Eq 6-38".into(),
            data_note: regression.data_note.clone(),
            conventions: conventions_text.clone(),
            model: scaling.model.clone(),
        };
        let mut notes = vec![
            regression.data_note.clone(),
            avl.provenance_note.clone(),
            "A(I) = A0 + A1·I + A2·I², I = turbulence intensity in %; A0 and B are the AVL model (Eq 6-36); \
             only the u and w columns of rows u̇, ẇ, q̇ depend on I (ratio rule of Eq 6-37)."
                .to_owned(),
        ];
        notes.extend(conventions_text);

        let mut out = Outputs::new();
        out.value("model", &artifact)?;
        out.value("eq_6_38", &parametric_json(&scaling.model, &notes))?;
        let mut comments = vec![
            "Eq 6-38 (Roberts 2012): longitudinal GenMAV model parametric in turbulence intensity I (%)."
                .to_owned(),
            "Generated by mavpc (step avl_scaling); do not edit.".to_owned(),
        ];
        comments.extend(notes.iter().cloned());
        out.text(
            "eq_6_38_tex",
            parametric_latex(&scaling.model, "I", 4, &comments),
        );
        out.table(
            "ch6_avl_scaling",
            entries_table(&scaling, &regression.data_note),
        );
        out.table(
            "ch6_avl_scaling_conventions",
            settings_table(&settings, &regression.data_note),
        );
        Ok(out)
    }
}

fn trim_state(
    p: &AvlScalingParams,
    tunnel: &TunnelCoefficients,
    avl: &mavpc_aero::avl::AvlModel,
) -> anyhow::Result<TrimState> {
    Ok(match p.trim {
        TrimSource::Calibrated => TrimState {
            alpha_rad: p.trim_alpha_rad,
            mass_time_s: p.mass_time_s,
            lift_coefficient: p.trim_lift_coefficient,
            drag_coefficient: p.trim_drag_coefficient,
            pitching_moment_coefficient: p.trim_pitching_moment_coefficient,
            derivative_alpha_rad: p.derivative_alpha_rad,
        },
        TrimSource::APriori => {
            let alpha = trim_alpha_from_avl(&avl.longitudinal, avl.flight_speed_m_s)?;
            let [cl, cd, cm] = tunnel.trim_at(alpha, p.slope_units);
            TrimState {
                alpha_rad: alpha,
                mass_time_s: p.mass_time_s,
                lift_coefficient: cl,
                drag_coefficient: cd,
                pitching_moment_coefficient: cm,
                derivative_alpha_rad: alpha,
            }
        }
    })
}

/// One setting of the scaling with its status, for the conventions table and
/// the model's `conventions` list.
struct Setting {
    name: &'static str,
    value: String,
    status: &'static str,
    meaning: &'static str,
}

fn enum_name<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_default()
}

fn settings(p: &AvlScalingParams, trim: &TrimState, c: &ScalingConventions) -> Vec<Setting> {
    let trim_status = match p.trim {
        TrimSource::Calibrated => "calibrated against the publication, not derived",
        TrimSource::APriori => "derived (a-priori trim)",
    };
    let number = mavpc_render::tables::format_full;
    vec![
        Setting {
            name: "trim",
            value: enum_name(&p.trim),
            status: "choice",
            meaning: "source of the trim state",
        },
        Setting {
            name: "trim_alpha_rad",
            value: number(trim.alpha_rad),
            status: trim_status,
            meaning: "α0 in the sines and cosines of Eq 6-25…6-34",
        },
        Setting {
            name: "mass_time_s",
            value: number(trim.mass_time_s),
            status: "calibrated against the publication, not derived",
            meaning: "M = m·u0/(Q·S_ref), next to the α̇ derivatives",
        },
        Setting {
            name: "trim_lift_coefficient",
            value: number(trim.lift_coefficient),
            status: trim_status,
            meaning: "CL_trim at I = 0 (Eq 6-7)",
        },
        Setting {
            name: "trim_drag_coefficient",
            value: number(trim.drag_coefficient),
            status: trim_status,
            meaning: "CD_trim at I = 0 (Eq 6-8)",
        },
        Setting {
            name: "trim_pitching_moment_coefficient",
            value: number(trim.pitching_moment_coefficient),
            status: trim_status,
            meaning: "CM_trim at I = 0 (Eq 6-9)",
        },
        Setting {
            name: "derivative_alpha_rad",
            value: number(trim.derivative_alpha_rad),
            status: trim_status,
            meaning: "α of the α–α̇ cross terms and CD_α²·α",
        },
        Setting {
            name: "slope_units",
            value: enum_name(&c.slope_units),
            status: convention_status(c.slope_units == SlopeUnits::NaturalAsIs),
            meaning: "natural_as_is: per-degree slopes used as if per radian",
        },
        Setting {
            name: "z_alpha_form",
            value: enum_name(&c.z_alpha_form),
            status: convention_status(c.z_alpha_form == ZAlphaForm::Thesis),
            meaning: "thesis: Eq 6-26's c·(CD_t − CL_α), a derivation slip",
        },
        Setting {
            name: "x_alpha_form",
            value: enum_name(&c.x_alpha_form),
            status: convention_status(c.x_alpha_form == XAlphaForm::Thesis),
            meaning: "thesis: Eq 6-25's single CD_α²·α0",
        },
        Setting {
            name: "alpha_dot_coupling",
            value: enum_name(&c.alpha_dot_coupling),
            status: convention_status(c.alpha_dot_coupling == AlphaDotCoupling::PitchReversed),
            meaning: "pitch_reversed: CM_α̇ coupling opposite to the printed Eq 6-34",
        },
        Setting {
            name: "trim_velocity",
            value: enum_name(&c.trim_velocity),
            status: convention_status(c.trim_velocity == TrimVelocity::BodyComponents),
            meaning: "body_components: u0 = V cos α0, w0 = V sin α0",
        },
    ]
}

fn convention_status(reproducing: bool) -> &'static str {
    if reproducing {
        "convention reproducing the publication"
    } else {
        "alternative convention"
    }
}

fn settings_table(settings: &[Setting], note: &str) -> Table {
    let mut t = Table::new(
        "Conventions and trim values of the AVL-ratio scaling (Eq 6-37/6-38)",
        &["setting", "value", "status", "meaning"],
    )
    .note(note)
    .note(
        "The trim state is not printed in the dissertation; the calibrated values are a minimax fit to the \
         printed digits of Eq 6-38 and Eq 6-40, not a derivation.",
    );
    for s in settings {
        t.push(vec![
            s.name.into(),
            s.value.as_str().into(),
            s.status.into(),
            s.meaning.into(),
        ]);
    }
    t
}

fn entries_table(scaling: &AvlScaling, note: &str) -> Table {
    let mut t = Table::new(
        "AVL-ratio scaling of Eq 6-37 per entry: A_ij(I) = A_AVL,ij·P_ij(I)/P_ij(0)",
        &[
            "rate_of",
            "state",
            "avl_value",
            "expression_c0",
            "expression_c1_per_pct",
            "expression_c2_per_pct2",
            "ratio_r1_per_pct",
            "ratio_r2_per_pct2",
            "a1_per_pct",
            "a2_per_pct2",
        ],
    )
    .with_all_precision(Precision::Significant(6))
    .with_precision("rate_of", Precision::Plain)
    .with_precision("state", Precision::Plain)
    .note(note)
    .note(
        "P_ij: normalized tunnel-theory expression of entry (i, j) from Eq 6-25…6-34 with the Table 4-13 \
         coefficients (constant factors that cancel in the ratio dropped); r1 = c1/c0, r2 = c2/c0.",
    );
    for e in &scaling.entries {
        t.push(vec![
            e.rate_of.as_str().into(),
            e.state.as_str().into(),
            e.avl_value.into(),
            e.expression[0].into(),
            e.expression[1].into(),
            e.expression[2].into(),
            e.relative_linear_per_pct.into(),
            e.relative_quadratic_per_pct2.into(),
            e.linear_coefficient.into(),
            e.quadratic_coefficient.into(),
        ]);
    }
    t
}
