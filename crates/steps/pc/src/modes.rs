//! The modes of an expanded system (Sec 6.5.2–6.5.4): clustered into short
//! period and phugoid around the modes of the model at the linearisation
//! point, numbered, listed with their effective intensity, and compared state
//! by state relative to θ.

use crate::channels::longitudinal_indices;
use crate::expansion::{ConventionExpansion, PcExpansion};
use anyhow::Context;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::TableId;
use mavpc_numerics::linsys::{damping_ratio, natural_frequency, Complex};
use mavpc_numerics::polychaos::modes::{cluster_modes, ModalClusters};
use mavpc_numerics::polychaos::ExpandedSystem;
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

/// Names of the two clusters of the longitudinal model, by decreasing |λ|.
pub const CLUSTER_NAMES: [&str; 2] = ["short_period", "phugoid"];
/// The short-period cluster (an index into [`CLUSTER_NAMES`]).
pub const SHORT_PERIOD: usize = 0;
/// The phugoid cluster.
pub const PHUGOID: usize = 1;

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

/// One row of a mode list (`ch6_pc_modes`, `ch6_wide_distribution_modes`): a
/// mode of the model at Ĩ = 0 or an expanded mode, one row per conjugate pair
/// (the eigenvalue with positive imaginary part).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    /// The expanded mode's number (none for a parameterized mode).
    pub mode: Option<usize>,
    /// `parameterized` or `expanded`.
    pub system: String,
    /// One of [`CLUSTER_NAMES`].
    pub cluster: String,
    pub eigenvalue_real_per_s: f64,
    pub eigenvalue_imag_rad_s: f64,
    pub damping_ratio: f64,
    pub natural_frequency_rad_s: f64,
    /// E[ξθ]/E[θ] of the mode's θ expansion (none for a parameterized mode).
    pub effective_germ: Option<f64>,
    /// 3.5 + c + s·(effective germ): the intensity the mode represents.
    pub effective_intensity_pct: Option<f64>,
    pub effective_intensity_imag_pct: Option<f64>,
}

impl ModeRow {
    /// The row of eigenvalue `l` of `cluster`, its effective parameter Ĩ
    /// `parameter` measured from `reference_pct`.
    fn new(
        mode: Option<usize>,
        system: &str,
        cluster: usize,
        l: Complex,
        effective_germ: Option<f64>,
        parameter: Option<Complex>,
        reference_pct: f64,
    ) -> Self {
        Self {
            mode,
            system: system.to_owned(),
            cluster: CLUSTER_NAMES[cluster].to_owned(),
            eigenvalue_real_per_s: l.re,
            eigenvalue_imag_rad_s: l.im,
            damping_ratio: damping_ratio(l),
            natural_frequency_rad_s: natural_frequency(l),
            effective_germ,
            effective_intensity_pct: parameter.map(|c| reference_pct + c.re),
            effective_intensity_imag_pct: parameter.map(|c| c.im),
        }
    }
}

/// Every expanded mode with its eigenvalue and effective intensity, and the
/// parameterized modes at Ĩ = 0.
pub fn modes_table(
    id: TableId<ModeRow>,
    expansion: &PcExpansion,
    conv: &ConventionExpansion,
    clusters: &ModalClusters,
    notes: &[String],
) -> Table {
    let reference = expansion.model.model.parameter_reference;
    let parameterized = clusters.physical.iter().enumerate().map(|(c, m)| {
        ModeRow::new(
            None,
            "parameterized",
            c,
            m.eigenvalue,
            None,
            Some(Complex::new(0.0, 0.0)),
            reference,
        )
    });
    let expanded = clusters.modes.iter().map(|m| {
        ModeRow::new(
            Some(m.number),
            "expanded",
            m.cluster,
            m.eigenvalue,
            m.effective_germ.map(|g| g.re),
            m.effective_parameter,
            reference,
        )
    });
    let rows: Vec<ModeRow> = parameterized.chain(expanded).collect();
    let t = id
        .table(
            format!("Modes of the expanded system — {}", conv.label),
            &rows,
        )
        .with_all_precision(Precision::Significant(5))
        .with_precision("mode", Precision::Plain)
        .note(
            "One row per conjugate pair (the eigenvalue with positive imaginary part). Effective \
             germ: E[ξθ]/E[θ] of the mode's θ expansion; effective intensity 3.5 + c + s·(that \
             value), its imaginary part zero up to round-off for a separable expansion.",
        );
    with_notes(t, notes)
}

/// `table` with `notes` appended.
pub fn with_notes(table: Table, notes: &[String]) -> Table {
    notes.iter().fold(table, |t, n| t.note(n.clone()))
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
}
