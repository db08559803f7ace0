//! What the polynomial-chaos steps of Section 6.5 share: the `expansion`
//! artifact, the intensity conventions (standard and as-published), the
//! physical output channels u, α, q, θ, mode clustering with its cluster
//! names, and figure helpers for mean ± 3σ bounds.

use anyhow::Context;
use mavpc_aero::models::ModelArtifact;
use mavpc_numerics::linsys::{damping_ratio, natural_frequency, Complex, ParametricStateSpace};
use mavpc_numerics::polychaos::convergence::{moment_errors, MomentErrors};
use mavpc_numerics::polychaos::modes::{cluster_modes, ModalClusters};
use mavpc_numerics::polychaos::monte_carlo::quadrature_reference;
use mavpc_numerics::polychaos::statistics::{output_moments, state_moments};
use mavpc_numerics::polychaos::{
    expand, initial, simulate_expanded, Basis, ExpandedSystem, Family, InputHistory, MomentSeries,
    Normalization, PcTrajectory, RandomParameter, StateMoments, TimeGrid,
};
use mavpc_render::figures::{Marker, Series, SeriesKind};
use mavpc_render::tables::{Cell, Precision, Table};
use serde::{Deserialize, Serialize};

/// Eq 6-41: u = 2 m/s, w = 1 m/s, q = −0.2 rad/s, θ = 0.1 rad, known exactly
/// (all higher-order coefficients zero).
pub const EQ_6_41_INITIAL_STATE: [f64; 4] = [2.0, 1.0, -0.2, 0.1];

/// How every σ of these steps is computed (stated in table and figure notes).
pub const VARIANCE_NOTE: &str = "σ from Var = Σ_{k≥1} c_k²⟨φ_k²⟩ (Eq 5-26 corrected for the basis \
    norms: Eq 5-26 as printed, Σ c_k², holds only for an orthonormal basis); bounds are mean ± 3σ.";

/// Which "as-published" reading of the expansion is written beside the
/// standard one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AsPublishedVariant {
    /// No as-published variant.
    None,
    /// The least-squares fit of the expansion centre and spread to the 72
    /// numbers of Tables 6-1…6-4.
    BestFit,
    /// The clean reading: 3.5 % counted twice (Ĩ centred at 3.5) and the
    /// physicists' weight e^{−x²} used as the pdf (spread σ/√2).
    CleanShift,
}

/// The convention of one expansion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Convention {
    /// I ~ (mean, σ) as stated in Section 6.5.7: Ĩ = (mean − 3.5) + (σ/σ_ξ)·(ξ − E ξ).
    Standard,
    BestFit,
    CleanShift,
}

impl Convention {
    /// Identifier for table cells and column names.
    pub fn id(&self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::BestFit => "as_published_best_fit",
            Self::CleanShift => "as_published_clean_shift",
        }
    }

    /// Short name for legends and captions.
    pub fn short_label(&self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::BestFit => "as published (best fit)",
            Self::CleanShift => "as published (clean shift)",
        }
    }
}

/// Caption-sized statement of how σ is computed.
pub const SIGMA_SHORT: &str = "σ² = Σ_{k≥1} c_k²⟨φ_k²⟩";

/// Widens a single-panel figure so that its caption fits on the title line.
pub fn widened(mut figure: mavpc_render::figures::Figure) -> mavpc_render::figures::Figure {
    figure.width_px = figure.width_px.max(960);
    figure
}

/// The settings that define the expansions, as `pc_expand` received them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExpansionSettings {
    pub family: Family,
    pub normalization: Normalization,
    pub order: usize,
    pub intensity_mean_pct: f64,
    pub intensity_std_pct: f64,
    pub as_published: AsPublishedVariant,
    /// Mean and σ of Ĩ for the best-fit variant.
    pub best_fit_mean_pct: f64,
    pub best_fit_std_pct: f64,
}

/// One expansion of the model: its convention, a label for captions, the
/// intensity distribution it implies and the expanded system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConventionExpansion {
    pub convention: Convention,
    pub label: String,
    /// Mean and σ of the absolute intensity I the expansion represents.
    pub intensity_mean_pct: f64,
    pub intensity_std_pct: f64,
    pub system: ExpandedSystem,
}

/// The `expansion` artifact of `pc_expand`: the model it expanded (with its
/// provenance), the settings, the standard expansion and the as-published
/// variant, and the trim speed for α = w/U0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PcExpansion {
    pub model: ModelArtifact,
    pub settings: ExpansionSettings,
    pub u0_m_s: f64,
    pub standard: ConventionExpansion,
    pub as_published: Option<ConventionExpansion>,
}

impl ExpansionSettings {
    /// The random parameter Ĩ = c + s·ξ of `convention` for a model whose
    /// parameter is the deviation from `reference` (3.5 % for Eq 6-40), with
    /// spread `std_pct` for the standard and clean-shift conventions.
    pub fn parameter(
        &self,
        convention: Convention,
        reference_pct: f64,
        std_pct: f64,
    ) -> anyhow::Result<RandomParameter> {
        let (mean, std) = match convention {
            Convention::Standard => (self.intensity_mean_pct - reference_pct, std_pct),
            Convention::BestFit => (self.best_fit_mean_pct, self.best_fit_std_pct),
            // The mean intensity taken as the mean of the deviation itself.
            Convention::CleanShift => (self.intensity_mean_pct, std_pct / 2f64.sqrt()),
        };
        RandomParameter::from_mean_std(self.family, mean, std)
            .with_context(|| format!("{convention:?} expansion parameter"))
    }

    /// Expands `model` in `convention` at `order` and `normalization`.
    pub fn expansion(
        &self,
        model: &ParametricStateSpace,
        convention: Convention,
        std_pct: f64,
        order: usize,
        normalization: Normalization,
    ) -> anyhow::Result<ConventionExpansion> {
        let reference = model.parameter_reference;
        let parameter = self.parameter(convention, reference, std_pct)?;
        let basis = Basis::new(self.family, order, normalization)
            .with_context(|| format!("{} basis of order {order}", self.family.name()))?;
        let system = expand(model, &basis, &parameter)
            .with_context(|| format!("expanding {} ({convention:?})", model.parameter.name))?;
        let mean = reference + parameter.mean(self.family);
        let std = parameter.std_dev(self.family);
        let label = match convention {
            Convention::Standard => format!(
                "standard: I ~ {}({mean} %, σ = {std} %)",
                germ_name(self.family)
            ),
            Convention::BestFit => format!(
                "as published, best fit: Ĩ centred at {} % (I at {mean:.4} %) with σ = {std} % \
                 (calibrated against Tables 6-1…6-4, not derived)",
                parameter.mean(self.family)
            ),
            Convention::CleanShift => format!(
                "as published, clean reading: Ĩ centred at {} % (3.5 % counted twice, I at \
                 {mean} %) with σ = {std:.4} % (physicists' weight e^(−x²) taken as the pdf)",
                parameter.mean(self.family)
            ),
        };
        Ok(ConventionExpansion {
            convention,
            label,
            intensity_mean_pct: mean,
            intensity_std_pct: std,
            system,
        })
    }

    /// The as-published convention, if one is requested.
    pub fn as_published_convention(&self) -> Option<Convention> {
        match self.as_published {
            AsPublishedVariant::None => None,
            AsPublishedVariant::BestFit => Some(Convention::BestFit),
            AsPublishedVariant::CleanShift => Some(Convention::CleanShift),
        }
    }
}

fn germ_name(family: Family) -> &'static str {
    match family {
        Family::Hermite => "N",
        Family::Legendre => "Uniform",
        Family::Laguerre { .. } => "Gamma",
        Family::Jacobi { .. } => "Beta",
    }
}

impl PcExpansion {
    /// The expansions to report: the standard one, then the variant.
    pub fn conventions(&self) -> impl Iterator<Item = &ConventionExpansion> {
        std::iter::once(&self.standard).chain(self.as_published.as_ref())
    }

    /// Notes every table and figure computed from this expansion carries.
    pub fn provenance(&self) -> String {
        format!("{} ({})", self.model.data_note, self.model.equation)
    }

    /// The output channels u, α, q, θ of the model.
    pub fn channels(&self) -> anyhow::Result<Vec<Channel>> {
        channels(&self.model, self.u0_m_s)
    }
}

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

/// Names of the two clusters of the longitudinal model, by decreasing |λ|.
pub const CLUSTER_NAMES: [&str; 2] = ["short_period", "phugoid"];

/// Clusters the modes of `system` around the modes of the model at the
/// linearisation point (Ĩ = 0), numbered short period first; the reference
/// state of the effective intensity is θ. Fails unless the model has exactly
/// the two oscillatory modes the names assume.
pub fn longitudinal_clusters(
    model: &ModelArtifact,
    system: &ExpandedSystem,
) -> anyhow::Result<ModalClusters> {
    let [.., theta] = longitudinal_indices(model)?;
    let clusters = cluster_modes(system, &model.model.a_at(0.0), theta)
        .context("clustering the expanded modes")?;
    anyhow::ensure!(
        clusters.physical.len() == 2
            && clusters
                .physical
                .iter()
                .all(|m| m.eigenvalue.im > 1e-9 * m.eigenvalue.norm()),
        "{}: expected two oscillatory modes (short period and phugoid) at the linearisation \
         point, got eigenvalues {:?}",
        model.equation,
        clusters
            .physical
            .iter()
            .map(|m| m.eigenvalue)
            .collect::<Vec<_>>()
    );
    Ok(clusters)
}

/// How modes are numbered, for table notes.
pub const NUMBERING_NOTE: &str = "Modes are numbered short period first, then phugoid; inside \
    each cluster by increasing effective intensity I_eff = 3.5 + c + s·E[ξθ]/E[θ] (the Gauss node \
    the mode represents: for a model linear in Ĩ each expanded mode is the parametric mode frozen \
    at one node). The dissertation's numbering follows its eigen-solver's output order, which the \
    text does not state.";

/// Notes every table of one expansion carries: provenance, the expansion
/// and the mode numbering.
pub fn expansion_notes(expansion: &PcExpansion, conv: &ConventionExpansion) -> Vec<String> {
    let s = &conv.system;
    vec![
        expansion.provenance(),
        format!(
            "Expansion: {}; {} basis of order {} ({:?}), {} states.",
            conv.label,
            s.basis.family().name(),
            s.basis.order(),
            s.basis.normalization(),
            s.state_space.n_states()
        ),
        NUMBERING_NOTE.to_owned(),
    ]
}

/// Every expanded mode with its eigenvalue and effective intensity, and the
/// parameterized modes at Ĩ = 0.
pub fn modes_table(
    expansion: &PcExpansion,
    conv: &ConventionExpansion,
    clusters: &ModalClusters,
    notes: &[String],
) -> Table {
    let reference = expansion.model.model.parameter_reference;
    let mut t = Table::new(
        format!("Modes of the expanded system — {}", conv.label),
        &[
            "mode",
            "system",
            "cluster",
            "eigenvalue_real_per_s",
            "eigenvalue_imag_rad_s",
            "damping_ratio",
            "natural_frequency_rad_s",
            "effective_germ",
            "effective_intensity_pct",
            "effective_intensity_imag_pct",
        ],
    )
    .with_all_precision(Precision::Significant(5))
    .with_precision("mode", Precision::Plain);
    let row =
        |mode: Cell, system: &str, cluster: usize, l: Complex, germ: Cell, i: Option<Complex>| {
            vec![
                mode,
                system.into(),
                CLUSTER_NAMES[cluster].into(),
                l.re.into(),
                l.im.into(),
                damping_ratio(l).into(),
                natural_frequency(l).into(),
                germ,
                i.map(|c| reference + c.re).into(),
                i.map(|c| c.im).into(),
            ]
        };
    for (c, m) in clusters.physical.iter().enumerate() {
        t.push(row(
            Cell::Missing,
            "parameterized",
            c,
            m.eigenvalue,
            Cell::Missing,
            Some(Complex::new(0.0, 0.0)),
        ));
    }
    for m in &clusters.modes {
        t.push(row(
            m.number.into(),
            "expanded",
            m.cluster,
            m.eigenvalue,
            m.effective_germ.map(|g| g.re).into(),
            m.effective_parameter,
        ));
    }
    let mut t = t.note(
        "One row per conjugate pair (the eigenvalue with positive imaginary part). Effective \
         germ: E[ξθ]/E[θ] of the mode's θ expansion; effective intensity 3.5 + c + s·(that \
         value), its imaginary part zero up to round-off for a separable expansion.",
    );
    for n in notes {
        t = t.note(n.clone());
    }
    t
}

/// |a/b| and the phase lead of a over b in degrees, wrapped to [−90°, 270°)
/// (so phases near 0° and near 180° both print without a jump).
pub fn ratio_magnitude_phase(a: Complex, b: Complex) -> (f64, f64) {
    let r = a / b;
    let mut phase = r.arg().to_degrees();
    if phase < -90.0 {
        phase += 360.0;
    }
    (r.norm(), phase)
}

/// Mean, mean + 3σ and mean − 3σ of one channel as three line series (the
/// bounds dashed, unlabelled when `bounds_label` is empty).
pub fn bounds_series(
    mean_label: &str,
    bounds_label: &str,
    times_s: &[f64],
    moments: &[StateMoments],
    color: usize,
) -> Vec<Series> {
    let mean: Vec<f64> = moments.iter().map(|m| m.mean).collect();
    let upper: Vec<f64> = moments.iter().map(|m| m.mean + 3.0 * m.std_dev).collect();
    let lower: Vec<f64> = moments.iter().map(|m| m.mean - 3.0 * m.std_dev).collect();
    vec![
        Series::line(mean_label, times_s, &mean).color(color),
        Series::line(bounds_label, times_s, &upper)
            .color(color)
            .dashed(),
        Series::line("", times_s, &lower).color(color).dashed(),
    ]
}

/// Which coordinate of the plotted points [`covering_range`] covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    X,
    Y,
}

/// The extent of the finite `coordinate` values of `series` (lines,
/// markers, bands).
fn extent(series: &[Series], coordinate: Coordinate) -> Option<[f64; 2]> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut take = |v: f64| {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    };
    let index = usize::from(coordinate == Coordinate::Y);
    for s in series {
        match &s.kind {
            SeriesKind::Line { points } | SeriesKind::Markers { points, .. } => {
                points.iter().for_each(|p| take(p[index]))
            }
            SeriesKind::Band { x, lower, upper } => match coordinate {
                Coordinate::X => x.iter().for_each(|&v| take(v)),
                Coordinate::Y => lower.iter().chain(upper).for_each(|&v| take(v)),
            },
            _ => {}
        }
    }
    (lo <= hi).then_some([lo, hi])
}

/// The dissertation's axis range, widened to contain every plotted point
/// (so curves that leave the published axes stay visible, and the widening
/// itself shows where they do).
pub fn covering_range(published: [f64; 2], series: &[Series], coordinate: Coordinate) -> [f64; 2] {
    match extent(series, coordinate) {
        Some([lo, hi]) => {
            let pad = 0.03 * (hi.max(published[1]) - lo.min(published[0]));
            [
                if lo < published[0] {
                    lo - pad
                } else {
                    published[0]
                },
                if hi > published[1] {
                    hi + pad
                } else {
                    published[1]
                },
            ]
        }
        None => published,
    }
}

/// The `expansion` input of the downstream steps.
pub fn expansion_input(inputs: &mavpc_engine::Inputs) -> anyhow::Result<PcExpansion> {
    inputs
        .value("expansion")
        .context("input `expansion`: expected the `expansion` artifact of a pc_expand step")
}

/// The eigenvalues of one mode cluster and their conjugates as a marker series
/// of Figs 6-13 and 6-20: circles for the first expansion drawn, crosses for
/// the second (colour `k`).
pub fn cluster_eigenvalue_markers(
    clusters: &ModalClusters,
    cluster: usize,
    label: String,
    k: usize,
) -> Series {
    let (x, y): (Vec<f64>, Vec<f64>) = clusters
        .in_cluster(cluster)
        .flat_map(|m| {
            [
                (m.eigenvalue.re, m.eigenvalue.im),
                (m.eigenvalue.re, -m.eigenvalue.im),
            ]
        })
        .unzip();
    let marker = if k == 0 {
        Marker::Circle
    } else {
        Marker::Cross
    };
    Series::markers(label, &x, &y, marker).color(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_wrap_to_minus_90_to_270() {
        let deg = |d: f64| Complex::from_polar(2.0, d.to_radians());
        for (d, expected) in [
            (186.6, 186.6),
            (-0.5, -0.5),
            (-100.0, 260.0),
            (269.0, 269.0),
        ] {
            let (m, p) = ratio_magnitude_phase(deg(d), Complex::new(1.0, 0.0));
            assert!(
                (m - 2.0).abs() < 1e-12 && (p - expected).abs() < 1e-9,
                "{d}: {p}"
            );
        }
    }

    #[test]
    fn covering_range_keeps_the_published_axes_unless_data_leave_them() {
        let inside = [Series::line("", &[0.0, 1.0], &[-1.0, 2.0])];
        assert_eq!(
            covering_range([-3.0, 3.0], &inside, Coordinate::Y),
            [-3.0, 3.0]
        );
        let outside = [Series::line("", &[0.0, 1.0], &[-1.0, 32.4])];
        let r = covering_range([-40.0, 30.0], &outside, Coordinate::Y);
        assert_eq!(r[0], -40.0);
        assert!(r[1] > 32.4 && r[1] < 35.0);
        assert_eq!(
            covering_range([0.0, 1.0], &outside, Coordinate::X),
            [0.0, 1.0]
        );
    }
}
