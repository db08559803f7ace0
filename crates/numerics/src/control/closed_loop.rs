//! The Chapter 8 closed loop as one parametric model: Eq 8-2 under the Eq 8-9
//! tracker (Fig 8-1) with the linearized position kinematics (Eq 3-56), so that
//! a polynomial-chaos expansion in I gives x_E, y_E and the aircraft states
//! jointly.

use super::kinematics::{append_position_kinematics, ReferenceFlight};
use super::tracker::{tracking_closed_loop, TrackerGains};
use super::ControlError;
use crate::linsys::{Matrix, ParametricStateSpace};

/// A(I) = F_0 + I·F_1 (+ …) of the closed loop of Fig 8-1 around the
/// parametric plant, with x_E and y_E appended: states [∫(ψ − ψ_cmd), plant
/// states, x_E, y_E], inputs [ψ_cmd, reference_flight].
///
/// The gains and the kinematics do not depend on I, so F_0 is the closed loop
/// of the plant at I = 0 and each higher coefficient F_k is the plant's A_k
/// placed in the plant block (matched by state name), zero elsewhere: exact,
/// no differencing. B is constant in I because the plant's B is (checked).
pub fn parametric_tracking_loop(
    plant: &ParametricStateSpace,
    gains: &TrackerGains,
    reference: &ReferenceFlight,
) -> Result<ParametricStateSpace, ControlError> {
    if plant.b.iter().skip(1).any(|bk| bk.amax() != 0.0) {
        return Err(ControlError::ParametricInput);
    }
    let at_zero =
        append_position_kinematics(&tracking_closed_loop(&plant.at(0.0), gains)?, reference)?;
    let n = at_zero.n_states();
    let positions: Vec<usize> = plant
        .states
        .iter()
        .map(|s| {
            at_zero
                .state_index(&s.name)
                .ok_or_else(|| ControlError::UnknownState(s.name.clone()))
        })
        .collect::<Result<_, _>>()?;
    let mut a = vec![at_zero.a.clone()];
    for ak in plant.a.iter().skip(1) {
        let mut f = Matrix::zeros(n, n);
        for (i, &pi) in positions.iter().enumerate() {
            for (j, &pj) in positions.iter().enumerate() {
                f[(pi, pj)] = ak[(i, j)];
            }
        }
        a.push(f);
    }
    Ok(ParametricStateSpace {
        states: at_zero.states,
        inputs: at_zero.inputs,
        parameter: plant.parameter.clone(),
        parameter_reference: plant.parameter_reference,
        a,
        b: vec![at_zero.b],
    })
}
