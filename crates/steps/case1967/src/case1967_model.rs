//! Step `case1967_model`: the deterministic half of the Case (1967) rebuild —
//! the Eq 2.7 model of both aircraft from the rebuilt Table I, the uncoupled
//! lateral quartic and roots (Table II), ν ↔ C_mα (Table III), the gust
//! filters against the exact spectra (Table IV, Figs 1 and 2) and the exact
//! (Lyapunov) uncoupled RMS that the simulated runs must reproduce.
//!
//! Its `model` artifact is the validated aircraft data, which
//! `case1967_runs` simulates: the data file is parsed and checked once, and
//! an edit that leaves the data unchanged (a comment) stops there.

use crate::figures::{physical, spectrum_curves, SpectrumPoint};
use mavpc_case1967::data::{
    AircraftData, CaseData, Confidence, PgLevel, Recovered, VariantSet, WholeDerivative,
};
use mavpc_case1967::model::FlightCondition;
use mavpc_case1967::modes::{lateral_modes, table_2, table_3, ModeCharacteristics};
use mavpc_case1967::reference::{
    table_4, uncoupled_rms, GustInputRms, ReferenceCase, UncoupledRms,
};
use mavpc_case1967::response::Variable;
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::turbulence::{mean_square_1d, IsotropicSpectrum, WavenumberCutoff};
use mavpc_render::figures::{Dash, Figure, Legend, Panel, Series};
use mavpc_render::tables::{Precision, Table};
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `case1967_model`.
    pub struct Case1967ModelParams {
        /// Points of the Fig 1 and Fig 2 spectrum curves (logarithmic in k1).
        spectrum_points: usize = 161, unit "1";
        /// k1/k0 range of Fig 1 (Case plots k0/10 to 100 k0).
        fig_1_range_k0: [f64; 2] = [0.1, 100.0], unit "k0";
        /// k1/k0 range of Fig 2 (Case's axis reaches 1000 k0).
        fig_2_range_k0: [f64; 2] = [0.1, 1000.0], unit "k0";
    }
}

/// The Case (1967) model step.
pub struct Case1967Model;

/// The `model` artifact: the validated aircraft data and program of runs, and
/// where they came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case1967ModelArtifact {
    /// The data file, relative to the project root.
    pub source: String,
    pub data: CaseData,
}

/// The validated aircraft data and program of runs, for `case1967_runs`.
pub const MODEL: ValueId<Case1967ModelArtifact> = ValueId::new("model");
/// Table I, rebuilt, with confidence labels.
pub const TABLE_1: TableId<Table1Row> = TableId::new("case1967_table_1");
/// Table II: the lateral mode characteristics.
pub const TABLE_2: TableId<ModeRow> = TableId::new("case1967_table_2");
/// The lateral roots (Appendix A), with and without roll stiffness.
pub const LATERAL_ROOTS: TableId<LateralRootRow> = TableId::new("case1967_lateral_roots");
/// The lateral characteristic quartic in (10k1) (Appendix A).
pub const LATERAL_QUARTIC: TableId<QuarticRow> = TableId::new("case1967_lateral_quartic");
/// Table III: C_mα for each ν.
pub const TABLE_3: TableId<Table3Row> = TableId::new("case1967_table_3");
/// Table IV: the RMS values of the gust inputs.
pub const TABLE_4: TableId<GustInputRow> = TableId::new("case1967_table_4");
/// The shaping filters against the exact spectra (Appendix C).
pub const FILTER_RMS: TableId<FilterRow> = TableId::new("case1967_filter_rms");
/// The exact (Lyapunov) uncoupled lateral RMS.
pub const UNCOUPLED_RMS: TableId<UncoupledRmsRow> = TableId::new("case1967_uncoupled_rms");
/// The exact short-period σ_α (Fig 13 reference).
pub const SIGMA_ALPHA: TableId<SigmaAlphaRow> = TableId::new("case1967_sigma_alpha");
/// Fig 1: the α_g/β_g spectrum.
pub const FIG_1: FigureId = FigureId::new("case1967_fig_1");
/// Fig 2: the spanwise-gradient spectrum.
pub const FIG_2: FigureId = FigureId::new("case1967_fig_2");

/// One quantity of Table I for both aircraft, with its confidence labels
/// (C confirmed, R read, I inferred, U an assumption).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table1Row {
    pub quantity: String,
    pub aircraft_1: f64,
    pub aircraft_2: f64,
    pub confidence_1: Confidence,
    pub confidence_2: Confidence,
}

/// One characteristic of a lateral mode (Table II), in airseconds and seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    pub mode: String,
    /// `t_half` or `k1_DR`.
    pub quantity: String,
    pub aircraft_1_asec: f64,
    pub aircraft_1_s: f64,
    pub aircraft_2_asec: f64,
    pub aircraft_2_s: f64,
}

/// One lateral mode's root k1 = Re ± i·Im (rad/asec).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LateralRootRow {
    pub aircraft: u64,
    pub roll_stiffness_clphi: f64,
    /// `spiral`, `roll`, `dutch_roll` or `roll_spiral`.
    pub mode: String,
    pub real_rad_per_asec: f64,
    pub imag_rad_per_asec: f64,
}

/// The lateral quartic (10k1)⁴ + c1(10k1)³ + c2(10k1)² + c3(10k1) + c4.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QuarticRow {
    pub aircraft: u64,
    pub roll_stiffness_clphi: f64,
    pub c1: f64,
    pub c2: f64,
    pub c3: f64,
    pub c4: f64,
}

/// One ν of Table III.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table3Row {
    pub aircraft: u64,
    pub nu: f64,
    pub c_m_alpha: f64,
    pub static_margin_pct_chord: f64,
    pub short_period_frequency_rad_per_asec: f64,
    pub short_period_damping_ratio: f64,
    pub nu_with_model_dutch_roll: f64,
}

/// One quantity of Table IV for both aircraft.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GustInputRow {
    pub quantity: String,
    pub aircraft_1: f64,
    pub aircraft_2: f64,
}

/// One filter figure of Appendix C against the exact spectrum's, if it has one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilterRow {
    pub quantity: String,
    pub filter: f64,
    pub exact: Option<f64>,
}

/// The exact uncoupled RMS of one lateral variable, stationary and about
/// Case's running mean, in model and physical units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UncoupledRmsRow {
    pub aircraft: u64,
    pub scale_ft: f64,
    pub roll_stiffness_clphi: f64,
    pub pg_level: PgLevel,
    pub variable: String,
    pub stationary_model_units: f64,
    pub about_running_mean_model_units: f64,
    pub stationary_physical: f64,
    pub about_running_mean_physical: f64,
    pub physical_unit: String,
}

/// The exact short-period σ_α of one aircraft, scale and ν.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SigmaAlphaRow {
    pub aircraft: u64,
    pub scale_ft: f64,
    pub nu: f64,
    pub sigma_alpha_rad: f64,
    pub sigma_alpha_about_running_mean_rad: f64,
}

/// Spanwise cut-off k2′/k0 of Case's filters (Appendix C: "k2′ = 50 k0").
const SPANWISE_CUTOFF_OVER_K0: f64 = 50.0;

impl Step for Case1967Model {
    type Params = Case1967ModelParams;
    const KIND: &'static str = "case1967_model";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "Case (1967) Eq 2.7 model: Tables I–IV, lateral roots, exact uncoupled RMS, Figs 1–2";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::file(
            "aircraft",
            &["yaml"],
            "rebuilt Table I, program constants and program of runs (data/case1967/aircraft.yaml)",
        )]
    }

    fn outputs(_: &Case1967ModelParams) -> Vec<OutputSpec> {
        vec![
            MODEL.output("the validated aircraft data and program of runs, for case1967_runs"),
            TABLE_1.output("rebuilt Table I with confidence labels"),
            TABLE_2.output("lateral mode characteristics (Table II)"),
            LATERAL_ROOTS.output("lateral roots, control fixed, with and without roll stiffness"),
            LATERAL_QUARTIC.output("lateral characteristic quartic in (10k1), as Case prints it"),
            TABLE_3.output("C_mα for each ν (Table III)"),
            TABLE_4.output("gust input RMS values (Table IV)"),
            FILTER_RMS.output("shaping filters against the exact spectra (Appendix C figures)"),
            UNCOUPLED_RMS
                .output("exact uncoupled lateral RMS, stationary and about the 100 s running mean"),
            SIGMA_ALPHA.output("exact short-period RMS α for every ν and scale (Fig 13 reference)"),
            FIG_1.output(
                "α_g/β_g spectrum: k2′ = 50k0, k2′ = ∞ and the simulated (filter) spectrum",
            ),
            FIG_2.output("spanwise-gradient spectrum Φ_y: exact and simulated (filter)"),
        ]
    }

    fn run(p: &Case1967ModelParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let file = inputs.file("aircraft")?;
        let data = CaseData::from_yaml_str(file.text()?)
            .map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let in_file = |e: String| anyhow::anyhow!("{}: {e}", file.path);
        let aircraft = [
            aircraft(&data, 1, &file.path)?,
            aircraft(&data, 2, &file.path)?,
        ];
        let variants = data.variants;
        let note = format!(
            "Model built from {} (Case 1967 Table I rebuilt from a poor OCR; each value carries a confidence label), with the data file's readings of the ambiguous items: {}.",
            file.path,
            variants.label()
        );

        let mut out = Outputs::new();
        out.table(TABLE_1, table_1(&aircraft, &data, &note));
        out.table(
            TABLE_2,
            mode_table(&aircraft, &variants, &note).map_err(in_file)?,
        );
        let (roots, quartic) = root_tables(&aircraft, &data, &variants, &note).map_err(in_file)?;
        out.table(LATERAL_ROOTS, roots);
        out.table(LATERAL_QUARTIC, quartic);
        out.table(
            TABLE_3,
            pitch_stiffness_table(&aircraft, &variants, &note).map_err(in_file)?,
        );
        out.table(
            TABLE_4,
            gust_table(&aircraft, &data, &note).map_err(in_file)?,
        );
        out.table(FILTER_RMS, filter_table(&data, &note)?);
        out.table(
            UNCOUPLED_RMS,
            uncoupled_rms_table(&data, &variants, &note).map_err(in_file)?,
        );
        out.table(
            SIGMA_ALPHA,
            sigma_alpha_table(&data, &variants, &note).map_err(in_file)?,
        );
        spectrum_figures(&mut out, p)?;
        out.value(
            MODEL,
            &Case1967ModelArtifact {
                source: file.path.clone(),
                data,
            },
        )?;
        Ok(out)
    }
}

fn aircraft<'d>(data: &'d CaseData, id: u8, path: &str) -> anyhow::Result<&'d AircraftData> {
    data.aircraft(id)
        .map_err(|e| anyhow::anyhow!("{path}: {e} (the Case tables need aircraft 1 and 2)"))
}

/// A Table I row of two recovered values.
fn recovered_row(quantity: String, a: &Recovered, b: &Recovered) -> Table1Row {
    Table1Row {
        quantity,
        aircraft_1: a.value,
        aircraft_2: b.value,
        confidence_1: a.confidence,
        confidence_2: b.confidence,
    }
}

/// Table I: every recovered value of both aircraft with its confidence label.
fn table_1(aircraft: &[&AircraftData; 2], data: &CaseData, note: &str) -> Table {
    let mut rows = recovered_rows(aircraft);
    let k0 = |a: &AircraftData| a.break_frequency_k0(data.program.reference_scale_ft.value);
    rows.push(Table1Row {
        quantity: format!("k0m (L = {} ft)", data.program.reference_scale_ft.value),
        aircraft_1: k0(aircraft[0]),
        aircraft_2: k0(aircraft[1]),
        confidence_1: Confidence::C,
        confidence_2: Confidence::C,
    });
    rows.extend(whole_derivative_rows(aircraft));
    TABLE_1.table(
        "Case (1967) Table I, rebuilt: aircraft data (derivatives per rad, rates non-dimensional, cross-coupling derivatives per rad of α)",
        &rows,
    )
    .with_precision("aircraft_1", Precision::Significant(4))
    .with_precision("aircraft_2", Precision::Significant(4))
    .note(note)
    .note("Confidence: C confirmed by an independent calculation, R read, I inferred, U an assumption.")
    .note("The rebuilt A1 C_l_alpha_r and the intercept of the A1 C_l_r' form have the opposite sign to the printed readings (the data file gives the evidence; the C_lαr sign is a variant switch of the runs).")
}

/// The rows of Table I that are recovered values of the data file.
fn recovered_rows(aircraft: &[&AircraftData; 2]) -> Vec<Table1Row> {
    type Get = fn(&AircraftData) -> &Recovered;
    let rows: [(&str, Get); 31] = [
        ("W/S", |a| &a.wing_loading_psf),
        ("b/2 ft", |a| &a.semi_span_ft),
        ("A", |a| &a.aspect_ratio),
        ("u0 fps", |a| &a.airspeed_fps),
        ("C_L0", |a| &a.lift_coefficient_cl0),
        ("C_L_alpha per rad", |a| &a.lift_slope_cla_per_rad),
        ("mu", |a| &a.relative_density_mu),
        ("c ft", |a| &a.mean_chord_ft),
        ("i_B", |a| &a.longitudinal.pitch_inertia_ib),
        ("C_z_alpha", |a| &a.longitudinal.c_z_alpha),
        ("C_m_alpha_dot", |a| &a.longitudinal.c_m_alpha_dot),
        ("C_m_q", |a| &a.longitudinal.c_m_q),
        ("i_A", |a| &a.lateral.roll_inertia_ia),
        ("i_C", |a| &a.lateral.yaw_inertia_ic),
        ("i_E", |a| &a.lateral.product_inertia_ie),
        ("C_y_beta", |a| &a.lateral.c_y_beta),
        ("C_y_p", |a| &a.lateral.c_y_p),
        ("C_y_r", |a| &a.lateral.c_y_r),
        ("C_l_p", |a| &a.lateral.c_l_p),
        ("C_l_beta", |a| &a.lateral.c_l_beta),
        ("C_l_alpha_beta", |a| &a.lateral.c_l_alpha_beta),
        ("C_l_r", |a| &a.lateral.c_l_r),
        ("C_l_alpha_r", |a| &a.lateral.c_l_alpha_r),
        ("C_n_beta", |a| &a.lateral.c_n_beta),
        ("C_n_alpha_beta", |a| &a.lateral.c_n_alpha_beta),
        ("C_n_p", |a| &a.lateral.c_n_p),
        ("C_n_alpha_p", |a| &a.lateral.c_n_alpha_p),
        ("C_n_r", |a| &a.lateral.c_n_r),
        ("C_n_alpha_r", |a| &a.lateral.c_n_alpha_r),
        ("t* sec", |a| &a.time_unit_tstar_s),
        ("(k1)_DR used for nu", |a| {
            &a.nu_reference_dutch_roll_frequency_rad_per_asec
        }),
    ];
    rows.iter()
        .map(|(label, get)| recovered_row((*label).into(), get(aircraft[0]), get(aircraft[1])))
        .collect()
}

/// The rows of Table I that are the C_L polynomials of the whole (primed)
/// derivatives (Eq 2.2): constant, C_L and C_L² coefficients.
fn whole_derivative_rows(aircraft: &[&AircraftData; 2]) -> Vec<Table1Row> {
    type Whole = fn(&AircraftData) -> &WholeDerivative;
    let whole: [(&str, Whole); 5] = [
        ("C_l_beta'", |a| &a.whole_derivatives.c_l_beta),
        ("C_l_r'", |a| &a.whole_derivatives.c_l_r),
        ("C_n_beta'", |a| &a.whole_derivatives.c_n_beta),
        ("C_n_p'", |a| &a.whole_derivatives.c_n_p),
        ("C_n_r'", |a| &a.whole_derivatives.c_n_r),
    ];
    let mut rows = Vec::new();
    for (label, get) in whole {
        let (a, b) = (get(aircraft[0]), get(aircraft[1]));
        let parts: [(&str, f64, f64); 3] = [
            ("constant", a.constant, b.constant),
            ("C_L coefficient", a.linear, b.linear),
            ("C_L^2 coefficient", a.quadratic, b.quadratic),
        ];
        rows.extend(parts.into_iter().map(|(part, x, y)| Table1Row {
            quantity: format!("{label} {part}"),
            aircraft_1: x,
            aircraft_2: y,
            confidence_1: a.confidence,
            confidence_2: b.confidence,
        }));
    }
    rows
}

/// Table II: half-lives and the Dutch-roll frequency, in airseconds and
/// seconds, control fixed, C_lφ = 0.
fn mode_table(
    aircraft: &[&AircraftData; 2],
    variants: &VariantSet,
    note: &str,
) -> Result<Table, String> {
    let m = [
        table_2(aircraft[0], variants).map_err(|e| e.to_string())?,
        table_2(aircraft[1], variants).map_err(|e| e.to_string())?,
    ];
    type Get = fn(&ModeCharacteristics) -> (f64, f64);
    let rows: [(&str, &str, Get); 4] = [
        ("spiral", "t_half", |c| {
            (c.spiral_half_life_asec, c.spiral_half_life_s)
        }),
        ("roll", "t_half", |c| {
            (c.roll_half_life_asec, c.roll_half_life_s)
        }),
        ("dutch_roll", "k1_DR", |c| {
            (
                c.dutch_roll_frequency_rad_per_asec,
                c.dutch_roll_frequency_rad_per_s,
            )
        }),
        ("dutch_roll", "t_half", |c| {
            (c.dutch_roll_half_life_asec, c.dutch_roll_half_life_s)
        }),
    ];
    let rows: Vec<ModeRow> = rows
        .iter()
        .map(|(mode, quantity, get)| {
            let ((a1, s1), (a2, s2)) = (get(&m[0]), get(&m[1]));
            ModeRow {
                mode: (*mode).into(),
                quantity: (*quantity).into(),
                aircraft_1_asec: a1,
                aircraft_1_s: s1,
                aircraft_2_asec: a2,
                aircraft_2_s: s2,
            }
        })
        .collect();
    Ok(TABLE_2.table(
        "Case (1967) Table II from the model: characteristics of the lateral modes (control fixed, C_lφ = 0); seconds = airseconds × t*",
        &rows,
    )
    .with_all_precision(Precision::Significant(4))
    .note(note)
    .note("k1_DR rows: rad/asec and rad/s. t_half = ln 2/|Re λ|."))
}

/// The roll stiffnesses of the program (C_lφ = 0 always included), in order.
fn roll_stiffnesses(data: &CaseData) -> Vec<f64> {
    let mut v = vec![0.0];
    for row in &data.program.runs {
        if !v.contains(&row.roll_stiffness_clphi) {
            v.push(row.roll_stiffness_clphi);
        }
    }
    v
}

/// The turbulence scales of the program, in order.
fn scales(data: &CaseData) -> Vec<f64> {
    let mut v = Vec::new();
    for row in &data.program.runs {
        if !v.contains(&row.scale_ft) {
            v.push(row.scale_ft);
        }
    }
    v
}

/// Mode names of lateral roots: real roots are spiral (the smaller
/// magnitude) and roll; of the complex pairs the faster one is the Dutch
/// roll, the other the roll–spiral oscillation that roll stiffness creates.
/// One entry per mode, (name, Re λ, |Im λ|).
fn named_modes(roots: &[(f64, f64)]) -> Vec<(&'static str, f64, f64)> {
    let mut real: Vec<f64> = roots.iter().filter(|r| r.1 == 0.0).map(|r| r.0).collect();
    real.sort_by(|a, b| b.total_cmp(a));
    let mut pairs: Vec<(f64, f64)> = roots.iter().filter(|r| r.1 > 0.0).copied().collect();
    pairs.sort_by(|a, b| b.1.total_cmp(&a.1));
    let real_names = ["spiral", "roll"];
    let pair_names = ["dutch_roll", "roll_spiral"];
    real.iter()
        .zip(real_names)
        .map(|(re, name)| (name, *re, 0.0))
        .chain(
            pairs
                .iter()
                .zip(pair_names)
                .map(|((re, im), name)| (name, *re, *im)),
        )
        .collect()
}

/// The lateral roots per mode and the quartic in (10k1), for each roll
/// stiffness of the program.
fn root_tables(
    aircraft: &[&AircraftData; 2],
    data: &CaseData,
    variants: &VariantSet,
    note: &str,
) -> Result<(Table, Table), String> {
    let (mut roots, mut quartics) = (Vec::new(), Vec::new());
    for a in aircraft {
        for clphi in roll_stiffnesses(data) {
            let modes = lateral_modes(a, clphi, variants).map_err(|e| e.to_string())?;
            roots.extend(named_modes(&modes.roots).into_iter().map(|(name, re, im)| {
                LateralRootRow {
                    aircraft: a.id.into(),
                    roll_stiffness_clphi: clphi,
                    mode: name.into(),
                    real_rad_per_asec: re,
                    imag_rad_per_asec: im,
                }
            }));
            let q = modes.quartic_in_10k1;
            quartics.push(QuarticRow {
                aircraft: a.id.into(),
                roll_stiffness_clphi: clphi,
                c1: q[1],
                c2: q[2],
                c3: q[3],
                c4: q[4],
            });
        }
    }
    let roots = LATERAL_ROOTS.table(
        "Case (1967) lateral roots k1 (rad/asec) of the model, control fixed; complex pairs as Re ± i·Im",
        &roots,
    )
    .with_precision("real_rad_per_asec", Precision::Significant(4))
    .with_precision("imag_rad_per_asec", Precision::Significant(4))
    .note(note)
    .note("Case's printed Aircraft 1 Dutch-roll damping does not follow from his own printed quartic; the report compares.");
    let quartic = LATERAL_QUARTIC.table(
        "Case (1967) lateral characteristic quartic of the model: (10k1)⁴ + c1(10k1)³ + c2(10k1)² + c3(10k1) + c4 = 0",
        &quartics,
    )
    .with_precision("c1", Precision::Significant(4))
    .with_precision("c2", Precision::Significant(4))
    .with_precision("c3", Precision::Significant(4))
    .with_precision("c4", Precision::Significant(4))
    .note(note)
    .note("Case prints the Aircraft 1 quartic only (C_lφ = 0); the Aircraft 2 quartic is lost.");
    Ok((roots, quartic))
}

/// Table III: C_mα for each ν from the short-period frequency formula.
fn pitch_stiffness_table(
    aircraft: &[&AircraftData; 2],
    variants: &VariantSet,
    note: &str,
) -> Result<Table, String> {
    let mut rows = Vec::new();
    for a in aircraft {
        for row in table_3(a, variants).map_err(|e| e.to_string())? {
            rows.push(Table3Row {
                aircraft: a.id.into(),
                nu: row.nu,
                c_m_alpha: row.c_m_alpha,
                static_margin_pct_chord: row.static_margin_pct_chord,
                short_period_frequency_rad_per_asec: row.short_period_frequency_rad_per_asec,
                short_period_damping_ratio: row.short_period_damping_ratio,
                nu_with_model_dutch_roll: row.nu_with_model_dutch_roll,
            });
        }
    }
    Ok(TABLE_3.table(
        "Case (1967) Table III from the model: C_mα giving (k1)_SP = ν·(k1)_DR, from (k1)_SP² = (C_mq C_zα/(2μ) − C_mα)/i_B",
        &rows,
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("aircraft", Precision::Plain)
    .with_precision("nu", Precision::Plain)
    .note(note)
    .note("(k1)_DR is the value Case used (0.148, 0.163 rad/asec); the last column recomputes ν with the model's own Dutch-roll frequency. Static margin −C_mα(b/2)/(C_Lα c̄)·100 (Case's %c column uses b/2 as moment reference length). Damping ratio > 1: over-damped (two real roots)."))
}

/// Table IV at the reference scale, with both p̂_g levels.
fn gust_table(aircraft: &[&AircraftData; 2], data: &CaseData, note: &str) -> Result<Table, String> {
    let scale = data.program.reference_scale_ft.value;
    let g = [
        table_4(aircraft[0], &data.program, scale).map_err(|e| e.to_string())?,
        table_4(aircraft[1], &data.program, scale).map_err(|e| e.to_string())?,
    ];
    type Get = fn(&GustInputRms) -> f64;
    let rows: [(&str, Get); 11] = [
        ("b/2 ft", |r| r.semi_span_ft),
        ("k0m", |r| r.k0),
        ("sqrt(k0m)", |r| r.sqrt_k0),
        ("sigma_alpha_g", |r| r.sigma_alpha_g),
        ("sigma_alpha_g_dot", |r| r.sigma_alpha_g_rate),
        ("sigma_p_g (spectral level)", |r| r.sigma_p_g_spectral),
        ("sigma_p_g (table_iv level)", |r| r.sigma_p_g_table_iv),
        ("[100 sigma_alpha_g] volts", |r| r.volts_alpha_g),
        ("[100 sigma_alpha_g_dot] volts", |r| r.volts_alpha_g_rate),
        ("[100 sigma_p_g] volts (spectral level)", |r| {
            r.volts_p_g_spectral
        }),
        ("[100 sigma_p_g] volts (table_iv level)", |r| {
            r.volts_p_g_table_iv
        }),
    ];
    let rows: Vec<GustInputRow> = rows
        .iter()
        .map(|(label, get)| GustInputRow {
            quantity: (*label).into(),
            aircraft_1: get(&g[0]),
            aircraft_2: get(&g[1]),
        })
        .collect();
    Ok(TABLE_4.table(
        format!(
            "Case (1967) Table IV from the filters: RMS values of the gust inputs (σ = {} fps, L = {scale} ft, u0 = {} fps)",
            data.program.gust_intensity_fps.value, aircraft[0].airspeed_fps.value
        ),
        &rows,
    )
    .with_precision("aircraft_1", Precision::Significant(4))
    .with_precision("aircraft_2", Precision::Significant(4))
    .note(note)
    .note("Two p̂_g levels: `spectral` is the level of the printed filter F_y; `table_iv` the level Case's Table IV implies, the filter level times 1/√k0 (the report's own inconsistency). Both are simulated."))
}

/// The filters' calibration figures (Appendix C) against the exact spectra
/// of Eq 3.19 and 3.21 with k2′ = 50k0, in units independent of k0 and σ̂.
fn filter_table(data: &CaseData, note: &str) -> anyhow::Result<Table> {
    let k0 = 1.0;
    let gust = table_4(
        data.aircraft(1)?,
        &data.program,
        data.program.reference_scale_ft.value,
    )?;
    let bank = mavpc_case1967::gusts::GustFilterBank::new(k0, 1e-3)?;
    let spectrum = IsotropicSpectrum::new(k0, 1.0)?;
    let cutoff = WavenumberCutoff::Finite(SPANWISE_CUTOFF_OVER_K0 * k0);
    let exact_variance = mean_square_1d(
        |k| spectrum.velocity_spectrum_1d(k, cutoff),
        WavenumberCutoff::Infinite,
    )?;
    let exact_p_g = mean_square_1d(
        |k| spectrum.spanwise_gradient_spectrum_1d(k, cutoff),
        WavenumberCutoff::Infinite,
    )?
    .sqrt();
    let low_frequency = 0.1 * k0;
    let row = |quantity: &str, filter: f64, exact: Option<f64>| FilterRow {
        quantity: quantity.into(),
        filter,
        exact,
    };
    let rows = [
        row(
            "alpha_g_variance_ratio",
            gust.alpha_g_variance_ratio,
            Some(exact_variance),
        ),
        row(
            "alpha_g_dot_rms_per_k0_sigma",
            gust.alpha_g_rate_rms_per_k0_sigma,
            None,
        ),
        row(
            "phi_y_at_zero_per_k0_sigma2",
            bank.roll.output_spectrum(0, low_frequency)?,
            Some(spectrum.spanwise_gradient_spectrum_1d(0.0, cutoff)?),
        ),
        row(
            "p_g_rms_per_k0_sigma",
            gust.p_g_rms_per_k0_sigma,
            Some(exact_p_g),
        ),
    ];
    Ok(FILTER_RMS.table(
        "Case (1967) gust filters against the exact spectra (k2′ = 50 k0), in units of σ̂ and k0",
        &rows,
    )
    .with_precision("filter", Precision::Significant(4))
    .with_precision("exact", Precision::Significant(4))
    .note(note)
    .note("Exact: Eq 3.19 and Eq 3.21 by adaptive quadrature, integrated over all k1. RMS(α̇_g) has no exact counterpart: k1²Φ̂ decays as 1/k1 and its integral diverges without a k1 cut-off. The filter's Φ_y is read at k1 = 0.1 k0, above the 10⁻³ k0 tape-drift high-pass; the exact one at k1 = 0."))
}

/// The exact (Lyapunov) RMS of aircraft `a` at one scale, ν and roll
/// stiffness, without gust correlation.
fn exact_rms(
    a: &AircraftData,
    data: &CaseData,
    (scale_ft, nu, clphi): (f64, f64, f64),
    variants: &VariantSet,
) -> Result<UncoupledRms, String> {
    uncoupled_rms(
        a,
        &data.program,
        &ReferenceCase {
            scale_ft,
            condition: FlightCondition {
                frequency_ratio_nu: nu,
                roll_stiffness_clphi: clphi,
                equilibrium_sideslip_rad: 0.0,
            },
            correlation_rho: 0.0,
        },
        variants,
    )
    .map_err(|e| e.to_string())
}

/// The exact uncoupled lateral RMS, both p̂_g levels, every scale and roll
/// stiffness of the program, from the Lyapunov covariance.
fn uncoupled_rms_table(
    data: &CaseData,
    variants: &VariantSet,
    note: &str,
) -> Result<Table, String> {
    let lateral_variables = [
        Variable::Beta,
        Variable::Phi,
        Variable::YawRate,
        Variable::RollRate,
    ];
    let mut rows = Vec::new();
    for a in &data.aircraft {
        let t_star = variants.time_unit_s(a);
        // The uncoupled lateral response does not depend on ν (no α in it).
        let nu = a.frequency_ratios_nu.first().copied().unwrap_or(1.0);
        for pg_level in [PgLevel::Spectral, PgLevel::TableIv] {
            let v = VariantSet {
                pg_level,
                ..*variants
            };
            for scale in scales(data) {
                for clphi in roll_stiffnesses(data) {
                    let r = exact_rms(a, data, (scale, nu, clphi), &v)?;
                    for var in lateral_variables {
                        let (unit, factor) = physical(var, t_star);
                        let (s, m) = (*r.stationary.get(var), *r.about_running_mean.get(var));
                        rows.push(UncoupledRmsRow {
                            aircraft: a.id.into(),
                            scale_ft: scale,
                            roll_stiffness_clphi: clphi,
                            pg_level,
                            variable: var.name().into(),
                            stationary_model_units: s,
                            about_running_mean_model_units: m,
                            stationary_physical: s * factor,
                            about_running_mean_physical: m * factor,
                            physical_unit: unit.into(),
                        });
                    }
                }
            }
        }
    }
    Ok(UNCOUPLED_RMS.table(
        "Case (1967) exact RMS of the uncoupled lateral response (Lyapunov): stationary and about Case's running mean",
        &rows,
    )
    .with_precision("stationary_model_units", Precision::Significant(4))
    .with_precision("about_running_mean_model_units", Precision::Significant(4))
    .with_precision("stationary_physical", Precision::Significant(3))
    .with_precision("about_running_mean_physical", Precision::Significant(3))
    .note(note)
    .note(format!(
        "Model units: angles in rad, rates non-dimensional (p̂ = p t*, r̂ = r t*). About the running mean: the variance after the high-pass Ts/(1 + Ts) with T = {} s, what Case's Appendix D circuit measures in a long run.",
        data.program.averaging_time_s.value
    )))
}

/// The exact short-period σ_α, every ν and scale, from the Lyapunov covariance.
fn sigma_alpha_table(data: &CaseData, variants: &VariantSet, note: &str) -> Result<Table, String> {
    let mut rows = Vec::new();
    for a in &data.aircraft {
        for scale in scales(data) {
            for &nu in &a.frequency_ratios_nu {
                let r = exact_rms(a, data, (scale, nu, 0.0), variants)?;
                rows.push(SigmaAlphaRow {
                    aircraft: a.id.into(),
                    scale_ft: scale,
                    nu,
                    sigma_alpha_rad: r.stationary.alpha,
                    sigma_alpha_about_running_mean_rad: r.about_running_mean.alpha,
                });
            }
        }
    }
    Ok(SIGMA_ALPHA.table(
        "Case (1967) exact short-period RMS α (Lyapunov), stationary and about the running mean",
        &rows,
    )
    .with_precision("sigma_alpha_rad", Precision::Significant(4))
    .with_precision(
        "sigma_alpha_about_running_mean_rad",
        Precision::Significant(4),
    )
    .note(note))
}

/// Figs 1 and 2 over their k1/k0 ranges.
fn spectrum_figures(out: &mut Outputs, p: &Case1967ModelParams) -> anyhow::Result<()> {
    let [lo1, hi1] = p.fig_1_range_k0;
    let [lo2, hi2] = p.fig_2_range_k0;
    out.figure(
        FIG_1,
        figure_1(&spectrum_curves(lo1, hi1, p.spectrum_points)?, [lo1, hi1]),
    );
    out.figure(
        FIG_2,
        figure_2(&spectrum_curves(lo2, hi2, p.spectrum_points)?, [lo2, hi2]),
    );
    Ok(())
}

/// One curve of a Case spectrum figure: label, the column it draws, colour, dash.
type SpectrumCurve = (&'static str, fn(&SpectrumPoint) -> f64, usize, Dash);

/// A Case spectrum figure (Figs 1 and 2): log-log spectra against k1/k0.
fn spectrum_figure(
    points: &[SpectrumPoint],
    range: [f64; 2],
    (title, y_label): (&str, &str),
    curves: &[SpectrumCurve],
    caption: &str,
) -> Figure {
    let k: Vec<f64> = points.iter().map(|p| p.k1_over_k0).collect();
    let mut panel = Panel::new(title, "Reduced frequency k_1/k_0 (–)", y_label)
        .x_log()
        .y_log()
        .x_range(range[0], range[1])
        .legend(Legend::LowerLeft);
    for &(label, get, color, dash) in curves {
        let mut series =
            Series::line(label, &k, &points.iter().map(get).collect::<Vec<_>>()).color(color);
        series.dash = dash;
        panel = panel.with(series);
    }
    Figure::single(caption, panel).with_footnote("Normalised spectra: independent of k0 and σ̂.")
}

/// Case Fig 1: the α_g/β_g spectrum Φ̂(k1)·k0/σ̂² against k1/k0.
fn figure_1(points: &[SpectrumPoint], range: [f64; 2]) -> Figure {
    spectrum_figure(
        points,
        range,
        ("Spectrum function: vertical and side velocity components", "Φ(k1)·k0/σ̂²"),
        &[
            ("k2′ = 50 k0", |p| p.velocity_exact_cutoff, 0, Dash::Solid),
            ("k2′ = ∞", |p| p.velocity_exact_infinite, 1, Dash::Dashed),
            ("simulated spectrum", |p| p.velocity_filter, 2, Dash::Dotted),
        ],
        "Case (1967) Fig 1: spectrum of α_g and β_g, exact (Eq 3.19, k2′ = 50 k0 and ∞) and simulated (Appendix C filter)",
    )
}

/// Case Fig 2: the spanwise-gradient spectrum Φ̂_y(k1)/(k0σ̂²) against k1/k0.
fn figure_2(points: &[SpectrumPoint], range: [f64; 2]) -> Figure {
    spectrum_figure(
        points,
        range,
        ("Spectrum function: spanwise gradient of vertical velocity", "Φ_y(k1)/(k0σ̂²)"),
        &[
            ("exact, k2′ = 50 k0", |p| p.spanwise_gradient_exact, 0, Dash::Solid),
            ("simulated spectrum", |p| p.spanwise_gradient_filter, 2, Dash::Dotted),
        ],
        "Case (1967) Fig 2: spectrum of the spanwise gradient of the vertical velocity, exact (Eq 3.21) and simulated (filter F_y with its 10⁻³ k0 high-pass)",
    )
}
