//! The rebuilt aircraft data of Case (1967) Appendix A (Table I), the program
//! constants, the program of runs (Section 4.1) and the readings of the
//! report's ambiguous items (the variant switches of Eq 2.7), as stored in
//! `data/case1967/aircraft.yaml`.

use super::Case1967Error;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Recovery confidence of a value (see the data file's header).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Confidence {
    /// Confirmed by an independent calculation.
    C,
    /// Read: legible and plausible, unchecked.
    R,
    /// Inferred from fragments, physics or standard forms.
    I,
    /// Unrecoverable: an assumption.
    U,
}

/// A recovered value with its confidence; `printed_reading` is a printed
/// value that `value` overrides.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Recovered {
    pub value: f64,
    pub confidence: Confidence,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub printed_reading: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// A C_L-dependent "whole" derivative C′ = constant + linear·C_L + quadratic·C_L²
/// (Case Eq 2.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WholeDerivative {
    pub constant: f64,
    pub linear: f64,
    pub quadratic: f64,
    pub confidence: Confidence,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub printed_constant: Option<f64>,
}

impl WholeDerivative {
    /// C′ at C_L.
    pub fn at(&self, lift_coefficient: f64) -> f64 {
        self.constant + lift_coefficient * (self.linear + lift_coefficient * self.quadratic)
    }

    /// The cross-coupling derivative ∂C′/∂α = (linear + 2·quadratic·C_L0)·C_Lα
    /// (Eq 2.3–2.5, second-order terms in α dropped).
    pub fn alpha_derivative(&self, lift_coefficient: f64, lift_slope: f64) -> f64 {
        (self.linear + 2.0 * self.quadratic * lift_coefficient) * lift_slope
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LongitudinalData {
    pub pitch_inertia_ib: Recovered,
    pub c_z_alpha: Recovered,
    pub c_m_alpha_dot: Recovered,
    pub c_m_q: Recovered,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralData {
    pub roll_inertia_ia: Recovered,
    pub yaw_inertia_ic: Recovered,
    pub product_inertia_ie: Recovered,
    pub c_y_beta: Recovered,
    pub c_y_p: Recovered,
    pub c_y_r: Recovered,
    pub c_l_beta: Recovered,
    pub c_l_alpha_beta: Recovered,
    pub c_l_p: Recovered,
    pub c_l_r: Recovered,
    pub c_l_alpha_r: Recovered,
    pub c_n_beta: Recovered,
    pub c_n_alpha_beta: Recovered,
    pub c_n_p: Recovered,
    pub c_n_alpha_p: Recovered,
    pub c_n_r: Recovered,
    pub c_n_alpha_r: Recovered,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WholeDerivatives {
    pub c_l_beta: WholeDerivative,
    pub c_l_r: WholeDerivative,
    pub c_n_beta: WholeDerivative,
    pub c_n_p: WholeDerivative,
    pub c_n_r: WholeDerivative,
}

/// One aircraft of Table I.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftData {
    pub id: u8,
    pub description: String,
    pub wing_loading_psf: Recovered,
    pub semi_span_ft: Recovered,
    pub aspect_ratio: Recovered,
    pub airspeed_fps: Recovered,
    pub lift_coefficient_cl0: Recovered,
    pub lift_slope_cla_per_rad: Recovered,
    pub relative_density_mu: Recovered,
    pub mean_chord_ft: Recovered,
    pub time_unit_tstar_s: Recovered,
    pub longitudinal: LongitudinalData,
    pub lateral: LateralData,
    pub whole_derivatives: WholeDerivatives,
    pub nu_reference_dutch_roll_frequency_rad_per_asec: Recovered,
    pub frequency_ratios_nu: Vec<f64>,
}

impl AircraftData {
    /// k0 = (b/2)/L for a scale L in ft.
    pub fn break_frequency_k0(&self, scale_ft: f64) -> f64 {
        self.semi_span_ft.value / scale_ft
    }
}

/// One row of Case's program of runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProgramRow {
    /// Case's count of analog runs for the row.
    pub runs: u32,
    pub aircraft: u8,
    pub scale_ft: f64,
    pub nu: Vec<f64>,
    /// Values of ν that the report's text gives instead of the table's.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub text_reading_nu: Vec<f64>,
    pub rho: Vec<f64>,
    pub roll_stiffness_clphi: f64,
    pub equilibrium_sideslip_rad: f64,
    #[serde(default)]
    pub extra_length: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProgramData {
    pub gust_intensity_fps: Recovered,
    pub reference_scale_ft: Recovered,
    pub averaging_time_s: Recovered,
    pub run_length_s: Recovered,
    pub extra_length_run_s: Recovered,
    pub runs: Vec<ProgramRow>,
}

/// Contents of `data/case1967/aircraft.yaml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseData {
    pub aircraft: Vec<AircraftData>,
    pub program: ProgramData,
    pub variants: VariantSet,
}

impl CaseData {
    /// Parses the YAML text; errors name the offending key.
    pub fn from_yaml_str(text: &str) -> Result<Self, Case1967Error> {
        // The YAML error names the key path ("aircraft[0].lateral: missing field
        // `c_l_p`") and its line and column.
        let data: Self = mavpc_yaml::from_str(text).map_err(|e| Case1967Error::Data {
            reason: e.to_string(),
        })?;
        data.validate()?;
        Ok(data)
    }

    /// Reads and parses the data file at `path`.
    pub fn load(path: &Path) -> Result<Self, Case1967Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Case1967Error::Data {
            reason: format!("cannot read {}: {e}", path.display()),
        })?;
        Self::from_yaml_str(&text)
    }

    /// The aircraft with Table I number `id`.
    pub fn aircraft(&self, id: u8) -> Result<&AircraftData, Case1967Error> {
        self.aircraft
            .iter()
            .find(|a| a.id == id)
            .ok_or_else(|| Case1967Error::Data {
                reason: format!(
                    "no aircraft with id {id} (expected one of {:?})",
                    self.ids()
                ),
            })
    }

    fn ids(&self) -> Vec<u8> {
        self.aircraft.iter().map(|a| a.id).collect()
    }

    fn validate(&self) -> Result<(), Case1967Error> {
        let fail = |reason: String| Err(Case1967Error::Data { reason });
        let ids = self.ids();
        if ids.iter().enumerate().any(|(i, id)| ids[..i].contains(id)) {
            return fail(format!("aircraft: duplicate id in {ids:?}"));
        }
        for a in &self.aircraft {
            let positive = [
                ("semi_span_ft", a.semi_span_ft.value),
                ("airspeed_fps", a.airspeed_fps.value),
                ("relative_density_mu", a.relative_density_mu.value),
                ("time_unit_tstar_s", a.time_unit_tstar_s.value),
                (
                    "longitudinal.pitch_inertia_ib",
                    a.longitudinal.pitch_inertia_ib.value,
                ),
                ("lateral.roll_inertia_ia", a.lateral.roll_inertia_ia.value),
                ("lateral.yaw_inertia_ic", a.lateral.yaw_inertia_ic.value),
                (
                    "nu_reference_dutch_roll_frequency_rad_per_asec",
                    a.nu_reference_dutch_roll_frequency_rad_per_asec.value,
                ),
            ];
            if let Some((key, v)) = positive.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
                return fail(format!(
                    "aircraft {}: {key} must be positive, got {v}",
                    a.id
                ));
            }
            let l = &a.lateral;
            if l.roll_inertia_ia.value * l.yaw_inertia_ic.value
                <= l.product_inertia_ie.value.powi(2)
            {
                return fail(format!(
                    "aircraft {}: lateral inertias must satisfy i_A·i_C > i_E²",
                    a.id
                ));
            }
            if let Some(nu) = a
                .frequency_ratios_nu
                .iter()
                .find(|nu| !nu.is_finite() || **nu <= 0.0)
            {
                return fail(format!(
                    "aircraft {}: frequency_ratios_nu must be positive, got {nu}",
                    a.id
                ));
            }
        }
        for (i, row) in self.program.runs.iter().enumerate() {
            if !ids.contains(&row.aircraft) {
                return fail(format!(
                    "program.runs[{i}].aircraft: no aircraft {} (have {ids:?})",
                    row.aircraft
                ));
            }
            if !row.scale_ft.is_finite()
                || row.scale_ft <= 0.0
                || row.nu.is_empty()
                || row.rho.is_empty()
            {
                return fail(format!(
                    "program.runs[{i}]: expected scale_ft > 0 and non-empty nu and rho lists"
                ));
            }
            if let Some(rho) = row.rho.iter().find(|r| !(0.0..=1.0).contains(*r)) {
                return fail(format!(
                    "program.runs[{i}].rho: expected 0 ≤ ρ ≤ 1, got {rho}"
                ));
            }
        }
        Ok(())
    }
}

/// The p̂_g level (Table IV inconsistency). `Spectral` is the level of the
/// printed filter, RMS 6.92k0σ̂; `TableIv` multiplies it by 1/√k0, giving
/// Table IV's printed σ_pg = 6.94√k0m·σ̂ at L = 500 ft and the √k0 law the
/// report describes for the other scales (a fixed filter gain whose time scale
/// is changed). `Off` is a diagnostic that removes p̂_g.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PgLevel {
    Spectral,
    TableIv,
    Off,
}

/// Which t* (seconds per airsecond) converts Case's real-time quantities
/// (T = 100 s, run lengths): Table I's value (0.262 s, 0.168 s) or b/(2u0)
/// (0.260 s, 0.150 s). Only Aircraft 2 differs materially.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TimeUnitReading {
    TableI,
    SemiSpanOverAirspeed,
}

/// Rebuilt value or printed reading of C_lαr (they differ for Aircraft 1:
/// +0.92 rebuilt, −0.92 printed).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DerivativeReading {
    Rebuilt,
    AsPrinted,
}

/// Side-force trim with β0: none (equilibrium φ0 = −C_yβ β0/C_L0) or a
/// constant y0 = −C_yβ β0 (equilibrium φ0 = 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SideForceTrim {
    None,
    Y0,
}

/// The readings of the ambiguous items of the rebuild; `Default` is the
/// analysis note's default (first option of each switch).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariantSet {
    pub pg_level: PgLevel,
    pub time_unit: TimeUnitReading,
    pub clar_reading: DerivativeReading,
    /// C_mα̇ multiplies Dα + Dα_g (true) or only Dα.
    pub cmadot_on_gust: bool,
    pub beta0_side_force_trim: SideForceTrim,
}

impl Default for VariantSet {
    fn default() -> Self {
        Self {
            pg_level: PgLevel::Spectral,
            time_unit: TimeUnitReading::TableI,
            clar_reading: DerivativeReading::Rebuilt,
            cmadot_on_gust: true,
            beta0_side_force_trim: SideForceTrim::None,
        }
    }
}

impl VariantSet {
    /// Short label, e.g. `pg=spectral,tstar=table_i,clar=rebuilt,cmadot=gust,trim=none`.
    pub fn label(&self) -> String {
        format!(
            "pg={},tstar={},clar={},cmadot={},trim={}",
            serde_name(&self.pg_level),
            serde_name(&self.time_unit),
            serde_name(&self.clar_reading),
            if self.cmadot_on_gust {
                "gust"
            } else {
                "no_gust"
            },
            serde_name(&self.beta0_side_force_trim)
        )
    }

    /// t* in seconds for this reading.
    pub fn time_unit_s(&self, aircraft: &AircraftData) -> f64 {
        match self.time_unit {
            TimeUnitReading::TableI => aircraft.time_unit_tstar_s.value,
            TimeUnitReading::SemiSpanOverAirspeed => {
                aircraft.semi_span_ft.value / aircraft.airspeed_fps.value
            }
        }
    }
}

/// The serde name of a unit enum variant (`table_iv`), so labels, tables and
/// data files use one spelling.
pub fn serde_name<T: Serialize>(value: &T) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_default()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn case_data() -> CaseData {
        CaseData::load(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../data/case1967/aircraft.yaml"
        )))
        .unwrap()
    }

    #[test]
    fn variant_defaults_are_the_notes_and_the_data_files() {
        assert_eq!(case_data().variants, VariantSet::default());
        assert_eq!(
            VariantSet::default().label(),
            "pg=spectral,tstar=table_i,clar=rebuilt,cmadot=gust,trim=none"
        );
    }

    #[test]
    fn loads_and_the_table_i_values_follow_from_the_whole_derivatives() {
        // Eq 2.2–2.6: each Table I derivative at C_L0 and each cross-coupling
        // derivative equals its whole-derivative form, to Table I's printed
        // rounding (half a unit in the last place: −0.884 prints −0.88).
        let data = case_data();
        for a in &data.aircraft {
            let (cl0, cla) = (a.lift_coefficient_cl0.value, a.lift_slope_cla_per_rad.value);
            let w = &a.whole_derivatives;
            let l = &a.lateral;
            let pairs = [
                (w.c_l_beta.at(cl0), l.c_l_beta.value, 5e-4),
                (w.c_l_r.at(cl0), l.c_l_r.value, 5e-4),
                (w.c_n_beta.at(cl0), l.c_n_beta.value, 5e-5),
                (w.c_n_p.at(cl0), l.c_n_p.value, 5e-4),
                (w.c_n_r.at(cl0), l.c_n_r.value, 5e-4),
                (
                    w.c_l_beta.alpha_derivative(cl0, cla),
                    l.c_l_alpha_beta.value,
                    5e-3,
                ),
                (
                    w.c_l_r.alpha_derivative(cl0, cla),
                    l.c_l_alpha_r.value,
                    5e-3,
                ),
                (
                    w.c_n_beta.alpha_derivative(cl0, cla),
                    l.c_n_alpha_beta.value,
                    5e-4,
                ),
                (
                    w.c_n_p.alpha_derivative(cl0, cla),
                    l.c_n_alpha_p.value,
                    5e-4,
                ),
                (
                    w.c_n_r.alpha_derivative(cl0, cla),
                    l.c_n_alpha_r.value,
                    5e-4,
                ),
            ];
            for (i, (from_form, table, tol)) in pairs.iter().enumerate() {
                assert!(
                    (from_form - table).abs() <= *tol,
                    "aircraft {} item {i}: {from_form} vs {table}",
                    a.id
                );
            }
        }
    }

    #[test]
    fn run_counts_of_the_program_table() {
        // Case's count: one uncoupled run for all ν of a row, but one per ρ.
        for row in &case_data().program.runs {
            let expected = if row.rho.len() > 1 {
                2 * row.rho.len()
            } else {
                row.nu.len() + 1
            };
            assert_eq!(row.runs as usize, expected, "{row:?}");
        }
    }

    #[test]
    fn errors_name_the_key() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../data/case1967/aircraft.yaml"
        ))
        .unwrap()
        .replacen("      c_l_p: {value: -0.40, confidence: C}\n", "", 1);
        let err = CaseData::from_yaml_str(&text).unwrap_err().to_string();
        assert!(err.contains("c_l_p") && err.contains("lateral"), "{err}");
        let text = "aircraft: []\nprogram: 3\n";
        let err = CaseData::from_yaml_str(text).unwrap_err().to_string();
        assert!(err.contains("program"), "{err}");
    }
}
