//! Step `linearize`: Eq 6-38 linearized in turbulence intensity about
//! I0 = 3.5 % (Eq 6-39) → Eq 6-40 (Sec 6.4.1).

use crate::equation::{publish_equation, DocumentId};
use mavpc_aero::longitudinal::tangent_linearization;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    InputSpec, Inputs, ModelId, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Signal};
use mavpc_render::tables::{format_full, Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `linearize`.
    pub struct LinearizeParams {
        /// Nominal intensity I0 of Eq 6-39 (Sec 6.4.1: with σ = 1 % the range
        /// stays mostly inside the tested 0.89…3.85 % and above 0).
        linearization_intensity_pct: f64 = 3.5, unit "%";
    }
}

/// The linearization step.
pub struct Linearize;

/// Eq 6-40 as a [`ModelArtifact`], for `modal_parametric` and the polynomial
/// chaos and control steps.
pub const MODEL: ValueId<ModelArtifact> = ValueId::new("model");
/// Eq 6-40: A0, A1, B (Ĩ = I − I0 in %).
pub const EQ_6_40: ModelId = ModelId::new("eq_6_40");
/// Eq 6-40 in LaTeX.
pub const EQ_6_40_TEX: DocumentId = DocumentId::new("eq_6_40_tex", "models/eq_6_40.tex");
/// Constant, slope and dropped curvature of every parametric entry.
pub const LINEARIZATION: TableId<LinearizationRow> = TableId::new("ch6_linearization");

/// One entry (i, j) of Eq 6-40 whose slope is nonzero.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearizationRow {
    /// The state whose derivative the row of A gives (`u` for u̇).
    pub rate_of: String,
    /// The state of the column of A.
    pub state: String,
    /// A0_ij = A_ij(I0).
    pub constant: f64,
    /// A1_ij = A′_ij(I0).
    pub slope_per_pct: f64,
    /// ½A″_ij(I0), which the tangent drops.
    pub dropped_curvature_per_pct2: f64,
}

impl Step for Linearize {
    type Params = LinearizeParams;
    const KIND: &'static str = "linearize";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "Eq 6-38 linearized in turbulence intensity about I0 (tangent, Eq 6-39) → Eq 6-40";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            "model",
            "the quadratic parametric model (avl_scaling `model`, Eq 6-38)",
        )]
    }

    fn outputs(_: &LinearizeParams) -> Vec<OutputSpec> {
        vec![
            MODEL.output("Eq 6-40 as a ModelArtifact (A0 + Ĩ·A1, Ĩ = I − I0 in %)"),
            EQ_6_40.output("Eq 6-40: A0, A1, B (Ĩ = I − I0 in %)"),
            EQ_6_40_TEX.output("Eq 6-40 in LaTeX"),
            LINEARIZATION.output(
                "per parametric entry: constant and slope of Eq 6-40, and the dropped curvature",
            ),
        ]
    }

    fn run(p: &LinearizeParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let quadratic: ModelArtifact = inputs.value("model")?;
        let i0 = p.linearization_intensity_pct;
        let model = tangent_linearization(
            &quadratic.model,
            i0,
            Signal::new("turbulence_intensity_deviation", "%"),
        )
        .map_err(|e| anyhow::anyhow!("input `model` ({}): {e}", quadratic.equation))?;
        let conventions = linearization_conventions(&quadratic, i0);
        let mut notes = vec![
            quadratic.data_note.clone(),
            format!(
                "A(Ĩ) = A0 + Ĩ·A1 with Ĩ = I − {} % (turbulence intensity deviation in %).",
                format_full(i0)
            ),
        ];
        notes.extend(conventions.iter().cloned());

        let mut out = Outputs::new();
        out.value(
            MODEL,
            &ModelArtifact {
                equation: "Eq 6-40".into(),
                data_note: quadratic.data_note.clone(),
                conventions,
                model: model.clone(),
            },
        )?;
        publish_equation::<Self>(
            &mut out,
            EQ_6_40,
            EQ_6_40_TEX,
            &model,
            "Eq 6-40 (Roberts 2012): Eq 6-38 linearized in the turbulence intensity deviation Ĩ (%).",
            "\\tilde{I}",
            &notes,
        )?;
        out.table(LINEARIZATION, linearization_table(&quadratic, &model, i0));
        Ok(out)
    }
}

/// The conventions of Eq 6-38 and the two of the linearization (Eq 6-39, B).
fn linearization_conventions(quadratic: &ModelArtifact, i0: f64) -> Vec<String> {
    let mut conventions = quadratic.conventions.clone();
    conventions.push(format!(
        "Tangent linearization of {} about I0 = {} % (Eq 6-39): A(Ĩ) = A(I0) + Ĩ·A′(I0) with Ĩ = I − I0, \
         Ĩ² and higher dropped, from the unrounded coefficients.",
        quadratic.equation,
        format_full(i0)
    ));
    conventions.push(
        "B is the AVL input matrix of Eq 6-36 unchanged. Eq 6-40 prints its B(q̇, δe) with a spurious leading \
         digit 1 (Eq 6-36, Eq 8-2 and the Eq 8-9 gains all agree on the AVL value): a typo, not copied."
            .to_owned(),
    );
    conventions
}

/// ½A″(I0) = Σ_k C(k, 2)·p0^(k−2)·A_k of a model polynomial in p = I − reference.
fn half_second_derivative(m: &ParametricStateSpace, i0: f64) -> Matrix {
    let p0 = i0 - m.parameter_reference;
    m.a.iter().enumerate().skip(2).fold(
        Matrix::zeros(m.states.len(), m.states.len()),
        |acc, (k, a)| acc + a * ((k * (k - 1) / 2) as f64 * p0.powi(k as i32 - 2)),
    )
}

/// Every entry whose slope is nonzero: constant, slope and the curvature ½A″
/// that the linearization drops (zero for a model linear in I).
fn linearization_table(quadratic: &ModelArtifact, linear: &ParametricStateSpace, i0: f64) -> Table {
    let half_second = half_second_derivative(&quadratic.model, i0);
    let n = linear.states.len();
    let rows: Vec<LinearizationRow> = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .filter(|&(i, j)| linear.a[1][(i, j)] != 0.0)
        .map(|(i, j)| LinearizationRow {
            rate_of: linear.states[i].name.clone(),
            state: linear.states[j].name.clone(),
            constant: linear.a[0][(i, j)],
            slope_per_pct: linear.a[1][(i, j)],
            dropped_curvature_per_pct2: half_second[(i, j)],
        })
        .collect();
    LINEARIZATION
        .table(
            format!(
                "Linearization of {} about I0 = {} %: A(Ĩ) = A0 + Ĩ·A1 (Eq 6-40)",
                quadratic.equation,
                format_full(i0)
            ),
            &rows,
        )
        .with_precision("constant", Precision::Significant(6))
        .with_precision("slope_per_pct", Precision::Significant(6))
        .with_precision("dropped_curvature_per_pct2", Precision::Significant(6))
        .note(quadratic.data_note.as_str())
}
