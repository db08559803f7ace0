//! Step `lqr`: the LQR heading tracker of Section 8.2 — the supplemented
//! system with the heading integral (Eq 8-4, 8-5), the CARE with Q and R of
//! Eq 8-8 (Eq 8-7), the gains Kff and K (Eq 8-9) and the closed-loop
//! eigenvalues of the physical loop and of the PC loop with Kronecker gains
//! (Eq 8-10).

use super::lateral_model::{sorted_eigenvalues, LateralVehicle};
use anyhow::Context;
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::control::{
    design_tracker, integral_state_name, pc_closed_loop_matrix, TrackerGains,
};
use mavpc_numerics::linsys::{damping_ratio, natural_frequency, Complex, Matrix, StateSpace};
use mavpc_numerics::polychaos::{expand, Basis, Family, Normalization, RandomParameter};
use mavpc_render::equations::matrix_json;
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

/// The plant the gains are designed on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignModel {
    /// Eq 8-2 at the mean of I (3.5 % absolute). Only this model reproduces
    /// the Eq 8-9 gains: a documented correction of the text.
    ParametricMean,
    /// Eq 8-1 (the AVL longitudinal block, with the lateral corrections of
    /// `lateral_model`), as Section 8.2 says; its gains differ from Eq 8-9.
    Avl,
}

mavpc_engine::step_params! {
    /// Parameters of `lqr`.
    pub struct LqrParams {
        /// Diagonal of Q on [∫ψ, u, w, q, θ, v, p, r, φ, ψ] (Eq 8-8: 1.5 on the
        /// integral, 1 on the regulated states, 0 on ψ).
        q_diagonal: Vec<f64> = vec![1.5, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0], unit "1/(state unit)²";
        /// Diagonal of R on [δe, δa, δr] (Eq 8-8: the identity).
        r_diagonal: Vec<f64> = vec![1.0, 1.0, 1.0], unit "1/rad²";
        /// The state whose integral is added first (Eq 8-4).
        tracked_state: String = "psi".into(), unit "";
        /// Design plant: `parametric_mean` (Eq 8-2 at the mean of I; correction,
        /// default: reproduces Eq 8-9) or `avl` (Eq 8-1, as the text says).
        design_model: DesignModel = DesignModel::ParametricMean, unit "";
    }
}

/// The LQR design step.
pub struct Lqr;

/// The `controller` artifact: the vehicle and the gains designed for it.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Controller {
    pub vehicle: LateralVehicle,
    pub design_model: DesignModel,
    pub gains: TrackerGains,
}

impl Step for Lqr {
    type Params = LqrParams;
    const KIND: &'static str = "lqr";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "Sec 8.2: LQR heading tracker (CARE), Eq 8-9 gains, physical and PC closed-loop eigenvalues (Eq 8-10)";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            "vehicle",
            "the `vehicle` of step lateral_model (Eq 8-2 and its uncertainty)",
        )]
    }

    fn outputs(_: &LqrParams) -> Vec<OutputSpec> {
        vec![
            OutputSpec::internal("controller", "the vehicle with the designed tracker gains"),
            OutputSpec::model("eq_8_9", "the gains Kff and K of Eq 8-9"),
            OutputSpec::table(
                "ch8_lqr_design",
                "CARE residual, iterations, stability margins and the checks the gains must pass",
            ),
            OutputSpec::table(
                "ch8_closed_loop_eigenvalues",
                "eigenvalues of the physical design loop and of the PC closed loop of Eq 8-10",
            ),
        ]
    }

    fn run(p: &LqrParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let vehicle: LateralVehicle = inputs.value("vehicle")?;
        let parametric = &vehicle.model.model;
        let plant: StateSpace = match p.design_model {
            DesignModel::ParametricMean => parametric.at(vehicle.turbulence_mean_pct),
            DesignModel::Avl => vehicle.avl_model.clone(),
        };
        let (n, m) = (plant.n_states(), plant.inputs.len());
        if p.q_diagonal.len() != n + 1 || p.r_diagonal.len() != m {
            anyhow::bail!(
                "q_diagonal has {} entries and r_diagonal {}: expected {} (the integral and {n} states) and {m} (inputs)",
                p.q_diagonal.len(),
                p.r_diagonal.len(),
                n + 1
            );
        }
        let q = Matrix::from_diagonal(&nalgebra::DVector::from_column_slice(&p.q_diagonal));
        let r = Matrix::from_diagonal(&nalgebra::DVector::from_column_slice(&p.r_diagonal));
        let gains = design_tracker(&plant, &p.tracked_state, &q, &r)
            .context("designing the LQR tracker (Eq 8-7)")?;

        // Eq 8-10: the PC closed loop of Eq 8-2 with Kronecker gains.
        let basis = Basis::new(Family::Hermite, vehicle.pc_order, Normalization::Monic)?;
        let parameter = RandomParameter::from_mean_std(
            Family::Hermite,
            vehicle.turbulence_mean_pct,
            vehicle.turbulence_sd_pct,
        )?;
        let expanded = expand(parametric, &basis, &parameter)?;
        let pc_closed = pc_closed_loop_matrix(
            &expanded.state_space.a,
            &expanded.coefficient_input_matrix,
            basis.n_terms(),
            &gains,
        )?;
        let pc_eigenvalues = sorted_eigenvalues(&pc_closed)?;
        let design_eigenvalues: Vec<Complex> = {
            let mut v: Vec<Complex> = gains
                .closed_loop_eigenvalues
                .iter()
                .map(|l| Complex::new(l.re, l.im))
                .collect();
            v.sort_by(|x, y| x.re.total_cmp(&y.re).then(y.im.total_cmp(&x.im)));
            v
        };
        let abscissa = |v: &[Complex]| v.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max);

        let data_note = vehicle.model.data_note.clone();
        let design_label = match p.design_model {
            DesignModel::ParametricMean => format!(
                "Eq 8-2 at I = {} % (the mean; correction of Section 8.2, which names Eq 8-1)",
                vehicle.turbulence_mean_pct
            ),
            DesignModel::Avl => "Eq 8-1 (AVL longitudinal block, as Section 8.2 says)".into(),
        };
        let mut notes = vec![
            data_note.clone(),
            format!("Designed on {design_label}."),
            format!(
                "u = −Kff·∫({0} − {0}_cmd) − K·x; K_supp = R⁻¹B_suppᵀX = [Kff, K] with the integral state {1} first (Eq 8-4…8-7).",
                p.tracked_state,
                integral_state_name(&p.tracked_state)
            ),
            format!(
                "Q = diag({:?}), R = diag({:?}) (Eq 8-8).",
                p.q_diagonal, p.r_diagonal
            ),
        ];
        notes.extend(vehicle.model.conventions.iter().cloned());
        let kff = Matrix::from_column_slice(m, 1, &gains.kff);
        let mut json = matrix_json(
            &gains.states,
            &gains.inputs,
            &[("K", &gains.k), ("Kff", &kff)],
            &notes,
        );
        json["tracked_state"] = serde_json::json!(p.tracked_state);
        json["care_residual_norm"] = serde_json::json!(gains.care.residual_norm);

        let design = design_table(
            p,
            &gains,
            &plant,
            abscissa(&pc_eigenvalues),
            &vehicle,
            &data_note,
        );
        let mut eig = Table::new(
            format!(
                "Closed-loop eigenvalues: the physical design loop (A_supp − B_supp·K_supp, {} states) and the PC closed loop of Eq 8-10 ({} states: Eq 8-2 expanded in He_0…He_{}, I ~ N({}, {}²) %, Kronecker gains, one integrator per PC coefficient)",
                n + 1,
                (n + 1) * basis.n_terms(),
                vehicle.pc_order,
                vehicle.turbulence_mean_pct,
                vehicle.turbulence_sd_pct
            ),
            &[
                "loop",
                "eigenvalue_re_per_s",
                "eigenvalue_im_rad_s",
                "damping_ratio",
                "natural_frequency_rad_s",
            ],
        )
        .with_all_precision(Precision::Significant(4))
        .with_precision("loop", Precision::Plain)
        .note(&data_note);
        for (label, values) in [("physical", &design_eigenvalues), ("pc", &pc_eigenvalues)] {
            for lambda in values.iter() {
                eig.push(vec![
                    label.into(),
                    lambda.re.into(),
                    lambda.im.into(),
                    damping_ratio(*lambda).into(),
                    natural_frequency(*lambda).into(),
                ]);
            }
        }

        let mut out = Outputs::new();
        out.value(
            "controller",
            &Controller {
                vehicle,
                design_model: p.design_model,
                gains,
            },
        )?;
        out.value("eq_8_9", &json)?;
        out.table("ch8_lqr_design", design);
        out.table("ch8_closed_loop_eigenvalues", eig);
        Ok(out)
    }
}

/// The design summary: CARE accuracy and the identities any CARE gain of this
/// structure must satisfy.
fn design_table(
    p: &LqrParams,
    gains: &TrackerGains,
    plant: &StateSpace,
    pc_abscissa: f64,
    vehicle: &LateralVehicle,
    data_note: &str,
) -> Table {
    let mut t = Table::new(
        "LQR design of Section 8.2: accuracy of the CARE solution and checks of the gains",
        &["quantity", "value", "meaning"],
    )
    .note(data_note)
    .note("The integral state's column of A_supp is zero, so every stabilizing CARE gain satisfies Kffᵀ·R·Kff = Q(∫ψ, ∫ψ).");
    let kff_weighted: f64 = gains
        .kff
        .iter()
        .zip(&p.r_diagonal)
        .map(|(k, r)| k * k * r)
        .sum();
    let tracked = plant.state_index(&p.tracked_state).unwrap_or(0);
    let kff_k_psi: f64 = gains
        .kff
        .iter()
        .zip(gains.k.column(tracked).iter())
        .zip(&p.r_diagonal)
        .map(|((a, b), r)| a * b * r)
        .sum();
    let care = &gains.care;
    let rows: Vec<(&str, f64, String)> = vec![
        (
            "care_residual_norm",
            care.residual_norm,
            "‖AᵀX + XA − XBR⁻¹BᵀX + Q‖_F".into(),
        ),
        (
            "care_relative_residual",
            care.relative_residual,
            "residual / max(1, ‖X‖_F)".into(),
        ),
        (
            "sign_function_iterations",
            care.sign_iterations as f64,
            "Hamiltonian sign-function iterations (stabilizing start)".into(),
        ),
        (
            "newton_kleinman_iterations",
            care.newton_iterations as f64,
            "Newton–Kleinman refinement steps".into(),
        ),
        (
            "design_spectral_abscissa_per_s",
            care.closed_loop_spectral_abscissa,
            "max Re λ(A_supp − B_supp·K_supp) on the design plant".into(),
        ),
        (
            "pc_spectral_abscissa_per_s",
            pc_abscissa,
            format!(
                "max Re λ of the PC closed loop (Eq 8-10, p = {})",
                vehicle.pc_order
            ),
        ),
        (
            "kff_weighted_norm_squared",
            kff_weighted,
            "Kffᵀ·R·Kff (must equal Q(∫ψ, ∫ψ))".into(),
        ),
        ("q_integral_weight", p.q_diagonal[0], "Q(∫ψ, ∫ψ)".into()),
        (
            "x_integral_integral",
            care.x[(0, 0)],
            "X(∫ψ, ∫ψ) (equals Kffᵀ·R·K_ψ)".into(),
        ),
        ("kff_weighted_k_psi", kff_k_psi, "Kffᵀ·R·K(·, ψ)".into()),
    ];
    for (q, v, meaning) in rows {
        t.push(vec![q.into(), v.into(), meaning.into()]);
    }
    t
}
