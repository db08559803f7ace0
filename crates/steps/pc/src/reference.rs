//! The exact reference of the order studies (Sec 6.5.1 and the Monte Carlo
//! check): the frozen solutions from an exactly known initial state integrated
//! over the germ with a Gauss rule, the standard expansion of any order
//! simulated from the same state, and their moment errors.

use crate::channels::longitudinal_initial_state;
use crate::expansion::{Convention, PcExpansion};
use anyhow::Context;
use mavpc_numerics::polychaos::convergence::{moment_errors, MomentErrors};
use mavpc_numerics::polychaos::monte_carlo::quadrature_reference;
use mavpc_numerics::polychaos::statistics::state_moments;
use mavpc_numerics::polychaos::{
    initial, simulate_expanded, ExpandedSystem, InputHistory, MomentSeries, Normalization,
    PcTrajectory, TimeGrid,
};

/// Simulates `system` from the exactly known physical state `x0` (Eq 6-41
/// style: only the 0th-order coefficients set) without input, and returns
/// the trajectory and the mean and σ of every physical state.
pub fn deterministic_start_moments(
    system: &ExpandedSystem,
    x0: &mavpc_numerics::linsys::Vector,
    grid: &TimeGrid,
) -> anyhow::Result<(PcTrajectory, Vec<MomentSeries>)> {
    let start = initial::deterministic(&system.basis, x0.as_slice());
    let trajectory = simulate_expanded(system, &start, grid, &InputHistory::Zero)
        .context("simulating the expanded system")?;
    let series = (0..system.n_physical_states())
        .map(|i| {
            let m = state_moments(&system.basis, &trajectory, i)?;
            Ok(MomentSeries::from_moments(&trajectory.times_s, &m))
        })
        .collect::<Result<Vec<_>, mavpc_numerics::polychaos::PolyChaosError>>()?;
    Ok((trajectory, series))
}

/// The worst (largest) of each error over several states.
pub fn worst_errors(errors: &[MomentErrors]) -> MomentErrors {
    let mut w = errors[0];
    for e in &errors[1..] {
        w.max_abs_mean_error = w.max_abs_mean_error.max(e.max_abs_mean_error);
        w.max_abs_std_error = w.max_abs_std_error.max(e.max_abs_std_error);
        w.max_mean_error_over_std = w.max_mean_error_over_std.max(e.max_mean_error_over_std);
        w.max_relative_std_error = w.max_relative_std_error.max(e.max_relative_std_error);
        w.max_mean_error_over_peak_std = w
            .max_mean_error_over_peak_std
            .max(e.max_mean_error_over_peak_std);
        w.max_std_error_over_peak_std = w
            .max_std_error_over_peak_std
            .max(e.max_std_error_over_peak_std);
    }
    w
}

/// The largest σ of a series (the scale of its peak-relative errors).
pub fn peak_std(series: &MomentSeries) -> f64 {
    series.std_dev.iter().copied().fold(0.0, f64::max)
}

/// One simulation of the standard expansion from an exactly known state.
pub struct StandardRun {
    pub system: ExpandedSystem,
    pub trajectory: PcTrajectory,
    /// Mean and σ of every physical state.
    pub series: Vec<MomentSeries>,
}

/// The exact reference of the order studies: the frozen solutions from an
/// exactly known initial state, integrated over ξ with a Gauss rule of the
/// germ (non-intrusive), on the comparison grid.
pub struct ExactReference {
    pub grid: TimeGrid,
    pub x0: mavpc_numerics::linsys::Vector,
    pub series: Vec<MomentSeries>,
}

impl ExactReference {
    /// The reference for the standard convention of `expansion` from the
    /// initial state (u, w, q, θ), over 0…`horizon_s` every `dt_s`.
    pub fn new(
        expansion: &PcExpansion,
        initial_state: &[f64],
        dt_s: f64,
        horizon_s: f64,
        nodes: usize,
    ) -> anyhow::Result<Self> {
        let x0 = longitudinal_initial_state(&expansion.model, initial_state)?;
        let grid = TimeGrid::to_horizon(dt_s, horizon_s)?;
        let series = quadrature_reference(
            &expansion.model.model,
            expansion.settings.family,
            &expansion.standard.system.parameter,
            |_| x0.clone(),
            &grid,
            &InputHistory::Zero,
            nodes,
        )
        .context("quadrature reference")?
        .series;
        Ok(Self { grid, x0, series })
    }

    /// The standard expansion of `order` simulated from the same state.
    pub fn run(
        &self,
        expansion: &PcExpansion,
        order: usize,
        normalization: Normalization,
    ) -> anyhow::Result<StandardRun> {
        let e = expansion.settings.expansion(
            &expansion.model.model,
            Convention::Standard,
            expansion.settings.intensity_std_pct,
            order,
            normalization,
        )?;
        let (trajectory, series) = deterministic_start_moments(&e.system, &self.x0, &self.grid)?;
        Ok(StandardRun {
            system: e.system,
            trajectory,
            series,
        })
    }

    /// Worst errors over the states of `candidate` against `reference`
    /// (the quadrature when `None`) over the whole grid.
    pub fn errors(
        &self,
        candidate: &[MomentSeries],
        reference: Option<&[MomentSeries]>,
    ) -> anyhow::Result<MomentErrors> {
        let horizon = self.grid.n_steps as f64 * self.grid.dt_s;
        let per_state = reference
            .unwrap_or(&self.series)
            .iter()
            .zip(candidate)
            .map(|(r, c)| moment_errors(r, c, horizon))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(worst_errors(&per_state))
    }
}
