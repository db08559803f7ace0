//! The physical quantities of the Section 6.5 steps: the longitudinal states
//! u, w, q, θ of the model and the output channels u, α = w/U0, q, θ in
//! display units, with their moments along a trajectory.

use anyhow::Context;
use mavpc_aero::models::ModelArtifact;
use mavpc_numerics::polychaos::statistics::output_moments;
use mavpc_numerics::polychaos::{ExpandedSystem, PcTrajectory, StateMoments};

/// A physical quantity shown in the figures: a linear combination of the
/// model states, in display units.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// `u`, `alpha`, `q`, `theta`.
    pub name: &'static str,
    /// Axis label with unit, in the dissertation's wording.
    pub label: &'static str,
    pub weights: Vec<f64>,
}

/// The state names and units the Section 6.5 steps need from the model.
const LONGITUDINAL_STATES: [(&str, &str); 4] =
    [("u", "m/s"), ("w", "m/s"), ("q", "rad/s"), ("theta", "rad")];

/// Indices of u, w, q, θ in the model, or an error naming what is missing.
pub fn longitudinal_indices(model: &ModelArtifact) -> anyhow::Result<[usize; 4]> {
    let states = &model.model.states;
    let mut out = [0; 4];
    for (slot, (name, unit)) in out.iter_mut().zip(LONGITUDINAL_STATES) {
        let i = states
            .iter()
            .position(|s| s.name == name)
            .with_context(|| {
                format!(
                    "{}: no state `{name}`; expected the longitudinal states u, w, q, theta",
                    model.equation
                )
            })?;
        anyhow::ensure!(
            states[i].unit == unit,
            "{}: state `{name}` is in {}, expected {unit}",
            model.equation,
            states[i].unit
        );
        *slot = i;
    }
    Ok(out)
}

/// A physical initial state given as (u, w, q, θ) in the model's units, as
/// a vector over the model's states (any other state zero).
pub fn longitudinal_initial_state(
    model: &ModelArtifact,
    values: &[f64],
) -> anyhow::Result<mavpc_numerics::linsys::Vector> {
    anyhow::ensure!(
        values.len() == 4 && values.iter().all(|v| v.is_finite()),
        "initial state {values:?}: expected four finite numbers (u m/s, w m/s, q rad/s, θ rad)"
    );
    let mut x = mavpc_numerics::linsys::Vector::zeros(model.model.states.len());
    for (i, v) in longitudinal_indices(model)?.into_iter().zip(values) {
        x[i] = *v;
    }
    Ok(x)
}

/// u (m/s), α = w/U0 (deg), q (deg/s), θ (deg).
pub fn channels(model: &ModelArtifact, u0_m_s: f64) -> anyhow::Result<Vec<Channel>> {
    anyhow::ensure!(
        u0_m_s.is_finite() && u0_m_s > 0.0,
        "trim speed u0_m_s = {u0_m_s}: expected a positive number"
    );
    let [u, w, q, theta] = longitudinal_indices(model)?;
    let n = model.model.states.len();
    let deg = 180.0 / std::f64::consts::PI;
    let weights = |i: usize, factor: f64| {
        let mut v = vec![0.0; n];
        v[i] = factor;
        v
    };
    Ok(vec![
        Channel {
            name: "u",
            label: "u (m/s)",
            weights: weights(u, 1.0),
        },
        Channel {
            name: "alpha",
            label: "alpha (deg)",
            weights: weights(w, deg / u0_m_s),
        },
        Channel {
            name: "q",
            label: "q (deg/s)",
            weights: weights(q, deg),
        },
        Channel {
            name: "theta",
            label: "theta (deg)",
            weights: weights(theta, deg),
        },
    ])
}

/// Moments of every channel at every time of a trajectory.
pub fn channel_moments(
    system: &ExpandedSystem,
    trajectory: &PcTrajectory,
    channels: &[Channel],
) -> anyhow::Result<Vec<Vec<StateMoments>>> {
    channels
        .iter()
        .map(|c| {
            output_moments(&system.basis, trajectory, &c.weights)
                .with_context(|| format!("moments of {}", c.name))
        })
        .collect()
}
