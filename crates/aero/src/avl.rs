//! The AVL model file `data/avl/genmav.yaml` (Eq 6-36, Eq 8-1): its schema and
//! its content as typed state-space models.
//!
//! The file is the single source of the AVL numbers; the Chapter 6 and 8 steps
//! read it through [`parse_avl_model`]. Every key of the file is part of the
//! schema (unknown keys are rejected), so a typo in a hand edit fails loudly.

use mavpc_numerics::linsys::{Matrix, Signal, StateSpace};
use serde::Deserialize;

/// The file as written: provenance, trim notes, the longitudinal model
/// (Eq 6-36) and the full nine-state model (Eq 8-1).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct AvlFile {
    provenance: Provenance,
    trim: Trim,
    longitudinal: ModelBlock,
    full: ModelBlock,
    notes: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Provenance {
    document: String,
    longitudinal: String,
    full: String,
    values: String,
    model: String,
    units: String,
    cross_checks: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Trim {
    flight_speed_m_per_s: f64,
    flight_speed_source: String,
    theta0_rad: f64,
    theta0_source: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ModelBlock {
    source: String,
    states: Vec<FileSignal>,
    inputs: Vec<FileSignal>,
    #[serde(rename = "A")]
    a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    b: Vec<Vec<f64>>,
}

/// A state or input: mavpc name, unit, and the symbol the document prints.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileSignal {
    name: String,
    unit: String,
    /// The symbol the document prints (documentation for readers of the file;
    /// mavpc uses `name`).
    #[serde(rename = "printed")]
    _printed: serde::de::IgnoredAny,
}

/// The AVL stability model of the GenMAV as the steps use it.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlModel {
    /// Eq 6-36: states u, w, q, θ; input δe.
    pub longitudinal: StateSpace,
    /// Eq 8-1: states u, w, q, θ, v, p, r, φ, ψ; inputs δe, δa, δr.
    pub full: StateSpace,
    /// Trim speed the AVL run refers to (Sec 4.2.2, not printed with Eq 6-36).
    pub flight_speed_m_s: f64,
    /// Trim pitch angle implied by the gravity entries.
    pub theta0_rad: f64,
    /// Where the numbers come from, for the notes of downstream artifacts.
    pub provenance_note: String,
    /// How the units were decided (the control-deflection unit is not printed).
    pub units_note: String,
}

/// Parses the text of `data/avl/genmav.yaml`; `path` names the file in messages.
pub fn parse_avl_model(text: &str, path: &str) -> anyhow::Result<AvlModel> {
    let file: AvlFile = mavpc_yaml::from_str(text).map_err(|e| {
        anyhow::anyhow!("{path}: not an AVL model file (schema in src/steps/avl_data.rs): {e}")
    })?;
    let longitudinal = state_space(&file.longitudinal).map_err(|e| {
        anyhow::anyhow!("{path}: `longitudinal` ({}): {e}", file.longitudinal.source)
    })?;
    let full = state_space(&file.full)
        .map_err(|e| anyhow::anyhow!("{path}: `full` ({}): {e}", file.full.source))?;
    check_embedding(&longitudinal, &full).map_err(|e| {
        anyhow::anyhow!(
            "{path}: the longitudinal block of `full` must equal `longitudinal` ({}): {e}",
            file.provenance.cross_checks
        )
    })?;
    anyhow::ensure!(
        file.trim.flight_speed_m_per_s.is_finite() && file.trim.flight_speed_m_per_s > 0.0,
        "{path}: trim.flight_speed_m_per_s must be a positive speed, got {}",
        file.trim.flight_speed_m_per_s
    );
    let p = &file.provenance;
    Ok(AvlModel {
        longitudinal,
        full,
        flight_speed_m_s: file.trim.flight_speed_m_per_s,
        theta0_rad: file.trim.theta0_rad,
        provenance_note: format!(
            "AVL model of the GenMAV from {path}: {} and {} of {} ({} {}; speed: {}; θ0: {}).",
            p.longitudinal,
            p.full,
            p.document.trim(),
            p.model.trim(),
            p.values.trim(),
            file.trim.flight_speed_source.trim(),
            file.trim.theta0_source.trim(),
        ),
        units_note: format!("{} {}", p.units.trim(), file.notes.trim()),
    })
}

fn state_space(block: &ModelBlock) -> Result<StateSpace, String> {
    let signals = |v: &[FileSignal]| -> Vec<Signal> {
        v.iter().map(|s| Signal::new(&s.name, &s.unit)).collect()
    };
    let a = rows_to_matrix(&block.a, "A")?;
    let b = rows_to_matrix(&block.b, "B")?;
    StateSpace::new(signals(&block.states), signals(&block.inputs), a, b)
}

fn rows_to_matrix(rows: &[Vec<f64>], symbol: &str) -> Result<Matrix, String> {
    let ncols = rows.first().map_or(0, Vec::len);
    if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != ncols) {
        return Err(format!(
            "{symbol} row {} has {} entries, expected {ncols} like row 1",
            i + 1,
            r.len()
        ));
    }
    if rows.iter().flatten().any(|x| !x.is_finite()) {
        return Err(format!("{symbol} has a non-finite entry"));
    }
    Ok(Matrix::from_fn(rows.len(), ncols, |i, j| rows[i][j]))
}

/// The longitudinal model must be the leading block of the full model (same
/// state and input names, same numbers), as the file's cross-check states.
fn check_embedding(longitudinal: &StateSpace, full: &StateSpace) -> Result<(), String> {
    let (n, m) = (longitudinal.states.len(), longitudinal.inputs.len());
    if full.states.len() < n || full.inputs.len() < m {
        return Err("the full model has fewer states or inputs".into());
    }
    if full.states[..n] != longitudinal.states[..] || full.inputs[..m] != longitudinal.inputs[..] {
        return Err("state or input names or units differ".into());
    }
    if full.a.view((0, 0), (n, n)) != longitudinal.a
        || full.b.view((0, 0), (n, m)) != longitudinal.b
    {
        return Err("A or B entries differ".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHIPPED: &str = include_str!("../../../data/avl/genmav.yaml");

    #[test]
    fn shipped_file_parses_into_eq_6_36_and_eq_8_1() {
        let m = parse_avl_model(SHIPPED, "data/avl/genmav.yaml").unwrap();
        assert_eq!(m.longitudinal.a.shape(), (4, 4));
        assert_eq!(m.full.a.shape(), (9, 9));
        assert_eq!(m.full.b.shape(), (9, 3));
        // Spot checks against the printed Eq 6-36.
        assert_eq!(m.longitudinal.a[(1, 1)], -2.9010);
        assert_eq!(m.longitudinal.a[(2, 2)], -6.222);
        assert_eq!(m.longitudinal.b[(2, 0)], 3.798);
        assert_eq!(m.longitudinal.inputs[0], Signal::new("delta_e", "rad"));
        assert_eq!(m.longitudinal.states[3], Signal::new("theta", "rad"));
        assert_eq!(m.flight_speed_m_s, 13.0);
        assert!(m.provenance_note.contains("Eq 6-36"));
    }

    #[test]
    fn unknown_keys_and_inconsistent_blocks_are_rejected() {
        let typo = SHIPPED.replacen("flight_speed_m_per_s: 13", "flight_speed: 13", 1);
        let e = parse_avl_model(&typo, "x.yaml").unwrap_err().to_string();
        assert!(e.contains("x.yaml") && e.contains("flight_speed"), "{e}");
        let edited = SHIPPED.replacen(
            "[-1.0483, -2.9010, 12.31, 0]",
            "[-1.0483, -2.9, 12.31, 0]",
            1,
        );
        let e = parse_avl_model(&edited, "x.yaml").unwrap_err().to_string();
        assert!(e.contains("longitudinal block"), "{e}");
        let ragged = SHIPPED.replacen("[0.7266, -17.93, -6.222, 0]", "[0.7266, -17.93, -6.222]", 1);
        let e = parse_avl_model(&ragged, "x.yaml").unwrap_err().to_string();
        assert!(e.contains("row 3 has 3 entries"), "{e}");
    }
}
