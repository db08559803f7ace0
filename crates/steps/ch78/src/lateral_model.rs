//! Step `lateral_model`: the 9-state parametric GenMAV model of Eq 8-2 from the
//! longitudinal model of Eq 6-40 and the full AVL model of Eq 8-1, with the
//! turbulence distribution of Section 8.1 (I ~ N(0, 1 %) about the 3.5 %
//! nominal) and the reference flight of the position kinematics.

use anyhow::Context;
use mavpc_aero::avl::parse_avl_model;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    InputSpec, Inputs, ModelId, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::control::{
    lateral_parametric_model, InputMatrixSource, LateralModelOptions, ReferenceFlight,
    LONGITUDINAL_STATES,
};
use mavpc_numerics::linsys::{
    damping_ratio, eigen, natural_frequency, Complex, Matrix, ParametricStateSpace, StateSpace,
};
use mavpc_render::equations::parametric_json;
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `lateral_model`.
    pub struct LateralModelParams {
        /// Section 8.1 rule for the lateral turbulence terms: "the first order
        /// term in turbulence is roughly one-tenth the size of the zeroth order
        /// term and of the opposite sign", in the columns multiplied by a flight
        /// velocity. The only lateral velocity is v, so A1 = factor·A0 in the v
        /// column of the lateral rows; −0.1 gives the printed 0.0219, 3.893, 0.0490.
        lateral_turbulence_factor: f64 = -0.1, unit "1";
        /// Correction (on by default): flip the signs of L_r = A(p, r) and
        /// N_p = A(r, p). Eq 8-1/8-2 print −15.27 and +2.402, which make the
        /// lateral block unstable without a Dutch roll; the flipped signs give a
        /// normal aircraft, reproduce the Eq 8-9 lateral gains and make the PC
        /// closed loop of Eq 8-10 stable (see `ch8_lateral_modes`).
        flip_roll_yaw_coupling_signs: bool = true, unit "";
        /// Elevator rows of B: `avl` (Eq 8-1's, B(3,1) = 3.798, as Eq 8-2
        /// prints) or `longitudinal_model` (the upstream Eq 6-40's B).
        input_matrix: InputMatrixSource = InputMatrixSource::Avl, unit "";
        /// Mean of the intensity deviation I (Section 8.1: 0 %, i.e. 3.5 % absolute).
        turbulence_mean_pct: f64 = 0.0, unit "%";
        /// Standard deviation of I (Section 8.1: 1 %).
        turbulence_sd_pct: f64 = 1.0, unit "%";
        /// Order p of the Hermite expansion of every state (Section 8.1: fifth
        /// order, 9·6 = 54 states).
        pc_order: usize = 5, unit "1";
        /// Reference vertical speed w0 of the linearized kinematics (Eq 3-54
        /// takes stability axes, w0 = 0). U0 and θ0 come from the AVL trim.
        reference_w0_m_s: f64 = 0.0, unit "m/s";
    }
}

/// The lateral-model step.
pub struct LateralModel;

/// The `vehicle` artifact: everything the controller design and the path
/// evaluation need to know about the aircraft and its uncertainty.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LateralVehicle {
    /// Eq 8-2: A(I) = A0 + I·A1 in the deviation I from 3.5 %, with the
    /// corrections of the parameters applied.
    pub model: ModelArtifact,
    /// Eq 8-1 with the same lateral corrections: the model the text of
    /// Section 8.2 says the controller was designed on.
    pub avl_model: StateSpace,
    pub turbulence_mean_pct: f64,
    pub turbulence_sd_pct: f64,
    pub pc_order: usize,
    /// Trim of the linearized position kinematics (Eq 3-56).
    pub reference_flight: ReferenceFlight,
}

/// The vehicle for the controller design and the path evaluation.
pub const VEHICLE: ValueId<LateralVehicle> = ValueId::new("vehicle");
/// Eq 8-2: A0, A1 and B with the distribution of I.
pub const EQ_8_2: ModelId = ModelId::new("eq_8_2");
/// The lateral modes of Eq 8-2 at I = 0, printed and corrected signs.
pub const LATERAL_MODES: TableId<LateralModeRow> = TableId::new("ch8_lateral_modes");

/// One eigenvalue of the lateral-directional block of Eq 8-2 at I = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LateralModeRow {
    /// `printed` (L_r, N_p as Eq 8-1/8-2 print them) or `corrected`.
    pub signs: String,
    pub l_r: f64,
    pub n_p: f64,
    pub eigenvalue_re_per_s: f64,
    pub eigenvalue_im_rad_s: f64,
    /// NaN for the neutral heading mode (λ = 0).
    pub damping_ratio: f64,
    pub natural_frequency_rad_s: f64,
}

impl Step for LateralModel {
    type Params = LateralModelParams;
    const KIND: &'static str = "lateral_model";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "Eq 8-2: 9-state GenMAV model parametric in turbulence intensity (Sec 8.1), I ~ N(0, 1 %)";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::artifact(
                "model",
                "the longitudinal model of Eq 6-40 (a ModelArtifact, linear in I − 3.5 %)",
            ),
            InputSpec::file(
                "avl",
                &["yaml", "yml"],
                "the AVL model file with the trim and the full-state model of Eq 8-1",
            ),
        ]
    }

    fn outputs(_: &LateralModelParams) -> Vec<OutputSpec> {
        vec![
            VEHICLE.output(
                "Eq 8-2, the corrected Eq 8-1, the turbulence distribution and the reference flight",
            ),
            EQ_8_2.output("A0, A1 and B of Eq 8-2 with the parameter distribution"),
            LATERAL_MODES.output(
                "lateral modes of Eq 8-2 at I = 0 with the printed and the corrected L_r, N_p",
            ),
        ]
    }

    fn run(p: &LateralModelParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let longitudinal: ModelArtifact = inputs.value("model")?;
        let avl_file = inputs.file("avl")?;
        let avl = parse_avl_model(avl_file.text()?, &avl_file.path)?;
        if !(p.turbulence_sd_pct.is_finite() && p.turbulence_sd_pct >= 0.0) {
            anyhow::bail!(
                "turbulence_sd_pct = {}: expected a finite value ≥ 0",
                p.turbulence_sd_pct
            );
        }
        let (model, printed_model) = eq_8_2_models(p, &longitudinal, &avl.full, &avl_file.path)?;
        let artifact = ModelArtifact {
            equation: "Eq 8-2".into(),
            data_note: longitudinal.data_note.clone(),
            conventions: conventions(p, &longitudinal, &avl_file.path, &model),
            model,
        };

        let mut out = Outputs::new();
        out.value(EQ_8_2, &eq_8_2_json(p, &artifact))?;
        out.table(
            LATERAL_MODES,
            lateral_modes_table(&avl.full, &printed_model, &artifact)?,
        );
        out.value(
            VEHICLE,
            &LateralVehicle {
                avl_model: corrected_avl_model(&avl.full, &artifact.model),
                model: artifact,
                turbulence_mean_pct: p.turbulence_mean_pct,
                turbulence_sd_pct: p.turbulence_sd_pct,
                pc_order: p.pc_order,
                reference_flight: ReferenceFlight {
                    u0_m_s: avl.flight_speed_m_s,
                    w0_m_s: p.reference_w0_m_s,
                    theta0_rad: avl.theta0_rad,
                },
            },
        )?;
        Ok(out)
    }
}

/// Eq 8-2 from the longitudinal model and Eq 8-1 (`avl`), with the options
/// of `p` and, for comparison, with the printed signs of L_r and N_p.
fn eq_8_2_models(
    p: &LateralModelParams,
    longitudinal: &ModelArtifact,
    avl: &StateSpace,
    avl_path: &str,
) -> anyhow::Result<(ParametricStateSpace, ParametricStateSpace)> {
    let options = LateralModelOptions {
        lateral_turbulence_factor: p.lateral_turbulence_factor,
        flip_roll_yaw_coupling_signs: p.flip_roll_yaw_coupling_signs,
        input_matrix: p.input_matrix,
    };
    let model =
        lateral_parametric_model(&longitudinal.model, avl, &options).with_context(|| {
            format!(
                "building Eq 8-2 from `model` ({}) and {avl_path}",
                longitudinal.equation
            )
        })?;
    let printed = LateralModelOptions {
        flip_roll_yaw_coupling_signs: false,
        ..options
    };
    let printed_model = lateral_parametric_model(&longitudinal.model, avl, &printed)?;
    Ok((model, printed_model))
}

/// Eq 8-1 with the lateral block of Eq 8-2 at I = 0 (the corrected L_r, N_p):
/// the model Section 8.2 says the controller was designed on.
fn corrected_avl_model(avl: &StateSpace, model: &ParametricStateSpace) -> StateSpace {
    let mut corrected = avl.clone();
    let lateral_rows = lateral_indices(avl);
    for &i in &lateral_rows {
        for &j in &lateral_rows {
            corrected.a[(i, j)] = model.a[0][(i, j)];
        }
    }
    corrected
}

/// How Eq 8-2 was assembled from the upstream model and Eq 8-1 (Section 8.1),
/// after the upstream model's own conventions.
fn conventions(
    p: &LateralModelParams,
    longitudinal: &ModelArtifact,
    avl_path: &str,
    model: &ParametricStateSpace,
) -> Vec<String> {
    let mut conventions = longitudinal.conventions.clone();
    conventions.push(format!(
        "Eq 8-2 longitudinal block: {} at I = 0 and its slope (the upstream model), lateral block from Eq 8-1 ({avl_path}).",
        longitudinal.equation
    ));
    conventions.push(format!(
        "Lateral turbulence rule: A1 = {}·A0 in the v column of the lateral rows (Section 8.1).",
        p.lateral_turbulence_factor
    ));
    conventions.push(if p.flip_roll_yaw_coupling_signs {
        "Correction: L_r = A(p, r) and N_p = A(r, p) with signs flipped from the printed −15.27 and +2.402 (required by the Eq 8-9 gains, the lateral modes and PC stability).".into()
    } else {
        "L_r and N_p with their printed signs (−15.27, +2.402): the lateral block is unstable.".into()
    });
    conventions.push(match p.input_matrix {
        InputMatrixSource::Avl => "B from Eq 8-1 (B(3,1) = 3.798, as Eq 8-2 prints).".into(),
        InputMatrixSource::LongitudinalModel => format!(
            "Elevator rows of B from {} instead of Eq 8-1.",
            longitudinal.equation
        ),
    });
    conventions.push(format!(
        "I ~ N({}, {}²) % about {} %, expanded in He_0…He_{} (Section 8.1).",
        p.turbulence_mean_pct, p.turbulence_sd_pct, model.parameter_reference, p.pc_order
    ));
    conventions
}

/// The published Eq 8-2: its matrices, provenance and conventions, and the
/// distribution of I.
fn eq_8_2_json(p: &LateralModelParams, artifact: &ModelArtifact) -> serde_json::Value {
    let mut notes = vec![artifact.data_note.clone()];
    notes.extend(artifact.conventions.iter().cloned());
    let mut json = parametric_json(&artifact.model, &notes);
    json["parameter"]["distribution"] = serde_json::json!({
        "kind": "normal",
        "mean": p.turbulence_mean_pct,
        "sd": p.turbulence_sd_pct,
    });
    json
}

/// The lateral-directional modes at I = 0 with the printed (`printed_model`)
/// and the corrected (`artifact`) signs of L_r and N_p.
fn lateral_modes_table(
    avl: &StateSpace,
    printed_model: &ParametricStateSpace,
    artifact: &ModelArtifact,
) -> anyhow::Result<Table> {
    let lateral_rows = lateral_indices(avl);
    let (ip, ir) = (index(avl, "p")?, index(avl, "r")?);
    let mut rows = Vec::new();
    for (label, a0) in [
        ("printed", &printed_model.a[0]),
        ("corrected", &artifact.model.a[0]),
    ] {
        let block = submatrix(a0, &lateral_rows);
        for lambda in sorted_eigenvalues(&block)? {
            rows.push(LateralModeRow {
                signs: label.into(),
                l_r: a0[(ip, ir)],
                n_p: a0[(ir, ip)],
                eigenvalue_re_per_s: lambda.re,
                eigenvalue_im_rad_s: lambda.im,
                damping_ratio: damping_ratio(lambda),
                natural_frequency_rad_s: natural_frequency(lambda),
            });
        }
    }
    Ok(LATERAL_MODES
        .table(
            "Lateral-directional modes of Eq 8-2 at I = 0 (states v, p, r, φ, ψ) with the printed and the corrected signs of L_r and N_p",
            &rows,
        )
        .with_all_precision(Precision::Significant(4))
        .with_precision("signs", Precision::Plain)
        .note(&artifact.data_note)
        .note("The printed signs give a real unstable pair and no Dutch roll; the corrected signs give roll subsidence, Dutch roll, spiral and the neutral heading mode."))
}

fn index(model: &StateSpace, name: &str) -> anyhow::Result<usize> {
    model
        .state_index(name)
        .ok_or_else(|| anyhow::anyhow!("the AVL model has no state `{name}`"))
}

/// Indices of the lateral-directional states: every state that is not
/// longitudinal (v, p, r, φ, ψ in Eq 8-1).
fn lateral_indices(model: &StateSpace) -> Vec<usize> {
    (0..model.n_states())
        .filter(|&i| !LONGITUDINAL_STATES.contains(&model.states[i].name.as_str()))
        .collect()
}

fn submatrix(a: &Matrix, indices: &[usize]) -> Matrix {
    Matrix::from_fn(indices.len(), indices.len(), |i, j| {
        a[(indices[i], indices[j])]
    })
}

/// Eigenvalues sorted by real part, then imaginary part (deterministic order
/// for tables), with −0 and round-off-level parts written as 0.
pub(super) fn sorted_eigenvalues(a: &Matrix) -> anyhow::Result<Vec<Complex>> {
    let scale = a.amax().max(1.0);
    let clean = |x: f64| if x.abs() < 1e-12 * scale { 0.0 } else { x };
    let mut v: Vec<Complex> = eigen(a)
        .map_err(|e| anyhow::anyhow!("eigen-decomposition failed: {e}"))?
        .into_iter()
        .map(|m| Complex::new(clean(m.eigenvalue.re), clean(m.eigenvalue.im)))
        .collect();
    sort_eigenvalues(&mut v);
    Ok(v)
}

/// Orders eigenvalues by real part, then by imaginary part, the positive one
/// of a conjugate pair first (the order of the eigenvalue tables).
pub(super) fn sort_eigenvalues(v: &mut [Complex]) {
    v.sort_by(|x, y| x.re.total_cmp(&y.re).then(y.im.total_cmp(&x.im)));
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_numerics::control::LATERAL_VELOCITY_STATE;

    #[test]
    fn lateral_states_of_eq_8_1() {
        let text = include_str!("../../../../data/avl/genmav.yaml");
        let model = parse_avl_model(text, "genmav.yaml").unwrap().full;
        assert_eq!(lateral_indices(&model), vec![4, 5, 6, 7, 8]);
        assert_eq!(model.states[4].name, LATERAL_VELOCITY_STATE);
        assert_eq!(model.states[8].name, "psi");
        assert_eq!(model.a[(5, 6)], -15.27);
    }
}
