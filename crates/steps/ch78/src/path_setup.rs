//! What the path-evaluation step and the germ-space method beside it share:
//! which example a mission file is evaluated as, the step's parameters, and the
//! vehicle that flies the mission (Section 7.3's point mass or the Eq 8-9
//! closed loop expanded in the germ of Eq 8-10).

use super::lqr::Controller;
use anyhow::Context;
use mavpc_aero::missions::{Mission, MissionFlight, PcClosedLoopFlight, PointMassFlight, Vehicle};
use mavpc_numerics::control::parametric_tracking_loop;
use mavpc_numerics::probability::Reconstruction;
use serde::{Deserialize, Serialize};

/// Which of the dissertation's examples a mission file is evaluated as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Example {
    /// Section 7.3: two no-fly zones and a final position (Figs 7-7…7-12).
    Chapter7Demo,
    /// Section 8.3: collision avoidance (Figs 8-2…8-8, Table 8-1).
    Collision,
    /// Section 8.4: target sensing (Figs 8-9…8-13, Table 8-2, Eq 8-13).
    Sensing,
}

/// A yes/no cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum YesNo {
    Yes,
    No,
}

impl From<bool> for YesNo {
    fn from(b: bool) -> Self {
        if b {
            Self::Yes
        } else {
            Self::No
        }
    }
}

mavpc_engine::step_params! {
    /// Parameters of `path_evaluation`.
    pub struct PathEvaluationParams {
        /// The example the mission file is evaluated as (fixes the artifact ids):
        /// `chapter7_demo` (Figs 7-7…7-12), `collision` (Figs 8-2…8-8,
        /// Table 8-1) or `sensing` (Figs 8-9…8-13, Table 8-2).
        example: Example = Example::Collision, unit "";
        /// How the joint pdfs are rebuilt from the moments: `gaussian` (two
        /// moments, the dissertation's choice) or `power_normal` (mean, variance,
        /// skewness and kurtosis per variable with a Gaussian copula, used for a
        /// variable only where those moments admit a monotone cubic transform;
        /// elsewhere it falls back to Gaussian).
        reconstruction: Reconstruction = Reconstruction::Gaussian, unit "";
        /// Points per axis of the pdf curves and heatmaps in the figures.
        pdf_grid_points: usize = 121, unit "1";
        /// Width of a pdf drawn over the map at its POI, as a fraction of the
        /// x-axis width at the density's maximum (display only).
        overlay_width_fraction: f64 = 0.08, unit "1";
        /// Highest PC order tried by the germ-space method's convergence check
        /// (it starts at the vehicle model's order).
        germ_max_order: usize = 10, unit "1";
        /// The germ-space order is accepted when no probability of the table
        /// changes by more than this from the order below.
        germ_order_tolerance: f64 = 1e-4, unit "1";
    }
}

/// The vehicle of `mission` and the provenance notes of its model and geometry.
pub(crate) fn build_flight(
    mission: &Mission,
    mission_path: &str,
    controller: Option<&Controller>,
    higher_moments: bool,
    order: Option<usize>,
) -> anyhow::Result<(Box<dyn MissionFlight>, Vec<String>)> {
    let geometry = format!(
        "Mission geometry from {}: reconstructed from the dissertation's figure axes and text (see the file), so probabilities compare with the published ones only qualitatively.",
        mission_path
    );
    match &mission.vehicle {
        Vehicle::ConstantVelocity {
            speed_m_s,
            initial_state,
        } => {
            let flight = PointMassFlight::new(speed_m_s.value, initial_state, mission.time_grid())
                .with_context(|| format!("{}: the constant-velocity vehicle", mission_path))?;
            let note = format!(
                "Vehicle: the constant-velocity point mass of Section 7.3 at {} m/s with Gaussian (u, v), propagated exactly (no aerodynamic model, no tunnel data).",
                speed_m_s.value
            );
            Ok((Box::new(flight), vec![note, geometry]))
        }
        Vehicle::GenMavClosedLoop(vehicle) => {
            let controller = controller.ok_or_else(|| {
                anyhow::anyhow!(
                    "{}: a closed-loop GenMAV mission needs the `controller` input (lqr.controller)",
                    mission_path
                )
            })?;
            let v = &controller.vehicle;
            let closed_loop =
                parametric_tracking_loop(&v.model.model, &controller.gains, &v.reference_flight)?;
            let order = order.unwrap_or(v.pc_order);
            let heading = mission
                .heading_signal()
                .ok_or_else(|| anyhow::anyhow!("{}: no heading command", mission_path))?;
            let flight = PcClosedLoopFlight::new(
                closed_loop,
                v.turbulence_mean_pct,
                v.turbulence_sd_pct,
                order,
                heading,
                mission.time_grid(),
                &vehicle.initial_conditions,
                higher_moments,
            )
            .with_context(|| format!("{}: the PC closed loop", mission_path))?;
            let note = format!(
                "Vehicle: {} under the Eq 8-9 tracker with the Eq 3-56 kinematics, expanded in He_0…He_{} of I ~ N({}, {}²) % (Eq 8-10). {}",
                v.model.equation, order, v.turbulence_mean_pct, v.turbulence_sd_pct, v.model.data_note
            );
            Ok((Box::new(flight), vec![note, geometry]))
        }
    }
}
