//! The parameters of `modal_parametric` and the mode roles its tables and
//! figures share.

use mavpc_aero::longitudinal::ModeRole;

mavpc_engine::step_params! {
    /// Parameters of `modal_parametric`. Axis ranges default to the
    /// dissertation's (first and last tick labels of each figure).
    pub struct ModalParametricParams {
        /// Start of the intensity sweep (Sec 6.3.1: "from 0% to 10%").
        intensity_min_pct: f64 = 0.0, unit "%";
        /// End of the intensity sweep.
        intensity_max_pct: f64 = 10.0, unit "%";
        /// Sweep resolution (the range must be a whole number of steps).
        intensity_step_pct: f64 = 0.01, unit "%";
        /// Intensity of the parameterized columns of Tables 6-1…6-4 (the
        /// linearization point: Eq 6-40 at Ĩ = 0).
        nominal_intensity_pct: f64 = 3.5, unit "%";
        /// U0 in α = w/U0 (the 13 m/s of the tunnel tests, Sec 4.2.2).
        flight_speed_m_s: f64 = 13.0, unit "m/s";
        /// The phugoid split is searched up to this intensity (the linear
        /// model splits beyond the plotted range).
        split_search_max_pct: f64 = 20.0, unit "%";
        /// Figs 6-1/6-6, left: real axis.
        root_locus_real_axis: [f64; 2] = [-6.0, 2.0], unit "1/s";
        /// Figs 6-1/6-6, left: imaginary axis.
        root_locus_imaginary_axis: [f64; 2] = [-15.0, 15.0], unit "rad/s";
        /// Figs 6-1/6-6, right (phugoid zoom): real axis.
        phugoid_zoom_real_axis: [f64; 2] = [-1.5, 1.5], unit "1/s";
        /// Figs 6-1/6-6, right: imaginary axis.
        phugoid_zoom_imaginary_axis: [f64; 2] = [-1.0, 1.0], unit "rad/s";
        /// Figs 6-2/6-7: damping-ratio axis.
        damping_axis: [f64; 2] = [-1.0, 1.0], unit "1";
        /// Figs 6-2/6-7: frequency axis.
        frequency_axis_rad_s: [f64; 2] = [0.0, 16.0], unit "rad/s";
        /// Figs 6-3/6-8: relative-magnitude axis.
        short_period_magnitude_axis: [f64; 2] = [0.0, 16.0], unit "1";
        /// Figs 6-4/6-5/6-9/6-10: relative-magnitude axis.
        phugoid_magnitude_axis: [f64; 2] = [-10.0, 80.0], unit "1";
        /// Figs 6-3…6-5, 6-8…6-10: relative-phase axis.
        phase_axis_deg: [f64; 2] = [0.0, 200.0], unit "deg";
    }
}

/// The mode names of the legends and of the modes table.
pub(crate) fn role_label(role: ModeRole) -> &'static str {
    match role {
        ModeRole::ShortPeriod => "short period",
        ModeRole::PhugoidDivergent => "phugoid that becomes unstable",
        ModeRole::PhugoidConvergent => "phugoid that becomes stable",
    }
}

pub(crate) const ROLES: [ModeRole; 3] = [
    ModeRole::ShortPeriod,
    ModeRole::PhugoidDivergent,
    ModeRole::PhugoidConvergent,
];
