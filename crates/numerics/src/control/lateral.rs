//! The 9-state parametric model of Eq 8-2, built from the longitudinal model of
//! Eq 6-40 and the full AVL model of Eq 8-1.

use super::ControlError;
use crate::linsys::{Matrix, ParametricStateSpace, StateSpace};
use serde::{Deserialize, Serialize};

/// Longitudinal states shared by Eq 6-40 and Eq 8-1, in Section 8.1's names.
pub const LONGITUDINAL_STATES: [&str; 4] = ["u", "w", "q", "theta"];
/// Lateral-directional velocity, whose column carries the turbulence rule.
pub const LATERAL_VELOCITY_STATE: &str = "v";
/// Roll rate and yaw rate, whose cross terms L_r and N_p the sign fix concerns.
pub const ROLL_RATE_STATE: &str = "p";
pub const YAW_RATE_STATE: &str = "r";

/// Where the elevator column's longitudinal rows of B come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum InputMatrixSource {
    /// B of Eq 8-1 unchanged, which is what Eq 8-2 prints (B(3,1) = 3.798).
    #[default]
    Avl,
    /// The longitudinal model's B in the longitudinal rows of its input column
    /// (for variant studies: an Eq 6-40 read as printed carries B(3,1) = 13.798).
    LongitudinalModel,
}

/// Options of the Eq 8-2 construction; `Default` is the reproducing model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralModelOptions {
    /// Section 8.1 rule: "the first order term in turbulence is roughly one-tenth
    /// the size of the zeroth order term and of the opposite sign", applied to the
    /// columns multiplied by a flight velocity. The only lateral velocity is v,
    /// so A1 = factor · A0 in the v column of the lateral rows. The factor −0.1
    /// reproduces the printed 0.0219, 3.893, 0.0490 exactly.
    pub lateral_turbulence_factor: f64,
    /// Flip the signs of L_r = A(p, r) and N_p = A(r, p). Eq 8-1 and Eq 8-2
    /// print −15.27 and +2.402; with them the lateral matrix has eigenvalues
    /// {2.90, 0.507, 0, −14.25 ± 7.47j} (unstable, no Dutch roll), while the
    /// flipped signs give a normal aircraft (roll −20.8, Dutch roll
    /// −1.96 ± 8.31j, spiral −0.347, heading 0). A least-squares fit of the
    /// lateral p and r columns to the Eq 8-9 lateral gains moves exactly these
    /// two entries, to −1.000× their printed values, and the PC closed loop of
    /// Eq 8-10 is stable only with the flip. Default: on.
    pub flip_roll_yaw_coupling_signs: bool,
    /// Source of the elevator column's longitudinal rows.
    pub input_matrix: InputMatrixSource,
}

impl Default for LateralModelOptions {
    fn default() -> Self {
        Self {
            lateral_turbulence_factor: -0.1,
            flip_roll_yaw_coupling_signs: true,
            input_matrix: InputMatrixSource::Avl,
        }
    }
}

/// Eq 8-2: A(I) = A0 + I·A1 on the states of `full_avl` (Eq 8-1).
///
/// - Longitudinal block of A0 and A1: the linear parametric model (Eq 6-40, in
///   the perturbation I about its `parameter_reference`), matched by state name.
/// - Lateral block of A0: Eq 8-1's, with the optional L_r/N_p sign fix.
/// - Lateral block of A1: the turbulence rule on the v column (p and r columns
///   and the kinematic rows stay constant).
/// - B: Eq 8-1's (constant in I), or with the longitudinal model's elevator rows.
///
/// The controller of Section 8.2 is designed on this model at I = 0 (the mean),
/// not on Eq 8-1's AVL longitudinal block: only then do the Eq 8-9 gains follow.
pub fn lateral_parametric_model(
    longitudinal: &ParametricStateSpace,
    full_avl: &StateSpace,
    options: &LateralModelOptions,
) -> Result<ParametricStateSpace, ControlError> {
    if longitudinal.a.len() != 2 {
        return Err(ControlError::NotLinearInParameter {
            found_degree: longitudinal.a_degree(),
        });
    }
    if longitudinal.b.iter().skip(1).any(|bk| bk.amax() != 0.0) {
        return Err(ControlError::ParametricInput);
    }
    let full_index = |name: &str| {
        full_avl
            .state_index(name)
            .ok_or_else(|| ControlError::UnknownState(name.to_owned()))
    };
    let long_index = |name: &str| {
        longitudinal
            .states
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(|| ControlError::UnknownState(name.to_owned()))
    };
    let n = full_avl.n_states();
    let mut a0 = full_avl.a.clone();
    let mut a1 = Matrix::zeros(n, n);
    for row in LONGITUDINAL_STATES {
        for col in LONGITUDINAL_STATES {
            let (i, j) = (full_index(row)?, full_index(col)?);
            let (li, lj) = (long_index(row)?, long_index(col)?);
            a0[(i, j)] = longitudinal.a[0][(li, lj)];
            a1[(i, j)] = longitudinal.a[1][(li, lj)];
        }
    }
    let long_rows: Vec<usize> = LONGITUDINAL_STATES
        .iter()
        .map(|s| full_index(s))
        .collect::<Result<_, _>>()?;
    if options.flip_roll_yaw_coupling_signs {
        let (p, r) = (full_index(ROLL_RATE_STATE)?, full_index(YAW_RATE_STATE)?);
        a0[(p, r)] = -a0[(p, r)];
        a0[(r, p)] = -a0[(r, p)];
    }
    let v = full_index(LATERAL_VELOCITY_STATE)?;
    for i in (0..n).filter(|i| !long_rows.contains(i)) {
        a1[(i, v)] = options.lateral_turbulence_factor * a0[(i, v)];
    }
    let mut b = full_avl.b.clone();
    if options.input_matrix == InputMatrixSource::LongitudinalModel {
        for (lk, input) in longitudinal.inputs.iter().enumerate() {
            let col = full_avl
                .inputs
                .iter()
                .position(|s| s.name == input.name)
                .ok_or_else(|| ControlError::UnknownInput(input.name.clone()))?;
            for name in LONGITUDINAL_STATES {
                b[(full_index(name)?, col)] = longitudinal.b[0][(long_index(name)?, lk)];
            }
        }
    }
    Ok(ParametricStateSpace {
        states: full_avl.states.clone(),
        inputs: full_avl.inputs.clone(),
        parameter: longitudinal.parameter.clone(),
        parameter_reference: longitudinal.parameter_reference,
        a: vec![a0, a1],
        b: vec![b],
    })
}
