//! Loader of `data/reconstruction/ch4_reconciled_coefficients.json`: unrounded
//! coefficients of the six published response-surface models, consistent with both the
//! natural and the coded printed tables after the three errata (provenance in
//! `data/reconstruction/README.md`).

use super::{read_text, ReconstructError};
use mavpc_aero::tunnel::{AerodynamicCoefficient, DynamicFamily};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// Coding centre and half-range of one factor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FactorCoding {
    pub center: f64,
    pub half_range: f64,
}

/// One response column, keyed by term (`1`, `a`, `a*L`, `I^2`, …).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReconciledResponse {
    pub natural: BTreeMap<String, f64>,
    pub coded: BTreeMap<String, f64>,
    pub natural_printed_corrected: BTreeMap<String, String>,
    pub coded_printed_corrected: BTreeMap<String, String>,
}

/// The three responses of one family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReconciledFamily {
    #[serde(rename = "CL")]
    pub lift: ReconciledResponse,
    #[serde(rename = "CD")]
    pub drag: ReconciledResponse,
    #[serde(rename = "CM")]
    pub pitching_moment: ReconciledResponse,
}

impl ReconciledFamily {
    /// The response of one coefficient.
    pub fn response(&self, coefficient: AerodynamicCoefficient) -> &ReconciledResponse {
        match coefficient {
            AerodynamicCoefficient::Lift => &self.lift,
            AerodynamicCoefficient::Drag => &self.drag,
            AerodynamicCoefficient::PitchingMoment => &self.pitching_moment,
        }
    }
}

/// The whole file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReconciledCoefficients {
    pub coding: BTreeMap<String, FactorCoding>,
    pub note: String,
    pub sweep: ReconciledFamily,
    pub dihedral: ReconciledFamily,
}

impl ReconciledCoefficients {
    /// Parse the JSON text.
    pub fn from_json_str(text: &str) -> Result<Self, ReconstructError> {
        serde_json::from_str(text).map_err(|e| ReconstructError::Parse {
            what: "reconciled coefficients (JSON)".into(),
            message: e.to_string(),
        })
    }

    /// Load the JSON file.
    pub fn load(path: &Path) -> Result<Self, ReconstructError> {
        Self::from_json_str(&read_text(path)?)
    }

    /// The models of one family.
    pub fn family(&self, family: DynamicFamily) -> &ReconciledFamily {
        match family {
            DynamicFamily::Sweep => &self.sweep,
            DynamicFamily::Dihedral => &self.dihedral,
        }
    }
}
