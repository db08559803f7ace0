//! Step `case1967_model`: the deterministic half of the Case (1967) rebuild —
//! the Eq 2.7 model of both aircraft from the rebuilt Table I, the uncoupled
//! lateral quartic and roots (Table II), ν ↔ C_mα (Table III), the gust
//! filters against the exact spectra (Table IV, Figs 1 and 2) and the exact
//! (Lyapunov) uncoupled RMS that the simulated runs must reproduce.
//!
//! Its `model` artifact is the validated aircraft data, which
//! `case1967_runs` simulates: the data file is parsed and checked once, and
//! an edit that leaves the data unchanged (a comment) stops there.

use crate::figures::{spectrum_curves, SpectrumPoint};
use mavpc_case1967::data::{AircraftData, CaseData, PgLevel, Recovered, VariantSet};
use mavpc_case1967::modes::{lateral_modes, table_2, table_3};
use mavpc_case1967::reference::{table_4, uncoupled_rms, ReferenceCase, UncoupledRms};
use mavpc_case1967::response::Variable;
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::turbulence::{mean_square_1d, IsotropicSpectrum, WavenumberCutoff};
use mavpc_render::figures::{Dash, Figure, Legend, Panel, Series};
use mavpc_render::tables::{Cell, Precision, Table};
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
            OutputSpec::internal(
                "model",
                "the validated aircraft data and program of runs, for case1967_runs",
            ),
            OutputSpec::table("case1967_table_1", "rebuilt Table I with confidence labels"),
            OutputSpec::table(
                "case1967_table_2",
                "lateral mode characteristics (Table II)",
            ),
            OutputSpec::table(
                "case1967_lateral_roots",
                "lateral roots, control fixed, with and without roll stiffness",
            ),
            OutputSpec::table(
                "case1967_lateral_quartic",
                "lateral characteristic quartic in (10k1), as Case prints it",
            ),
            OutputSpec::table("case1967_table_3", "C_mα for each ν (Table III)"),
            OutputSpec::table("case1967_table_4", "gust input RMS values (Table IV)"),
            OutputSpec::table(
                "case1967_filter_rms",
                "shaping filters against the exact spectra (Appendix C figures)",
            ),
            OutputSpec::table(
                "case1967_uncoupled_rms",
                "exact uncoupled lateral RMS, stationary and about the 100 s running mean",
            ),
            OutputSpec::table(
                "case1967_sigma_alpha",
                "exact short-period RMS α for every ν and scale (Fig 13 reference)",
            ),
            OutputSpec::figure(
                "case1967_fig_1",
                "α_g/β_g spectrum: k2′ = 50k0, k2′ = ∞ and the simulated (filter) spectrum",
            ),
            OutputSpec::figure(
                "case1967_fig_2",
                "spanwise-gradient spectrum Φ_y: exact and simulated (filter)",
            ),
        ]
    }

    fn run(p: &Case1967ModelParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let file = inputs.file("aircraft")?;
        let data = CaseData::from_yaml_str(file.text()?)
            .map_err(|e| anyhow::anyhow!("{}: {e}", file.path))?;
        let context = |what: &str| format!("{}: {what}", file.path);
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
        out.table("case1967_table_1", table_1(&aircraft, &data, &note));
        out.table(
            "case1967_table_2",
            mode_table(&aircraft, &variants, &note).map_err(|e| anyhow::anyhow!(context(&e)))?,
        );
        let (roots, quartic) = root_tables(&aircraft, &data, &variants, &note)
            .map_err(|e| anyhow::anyhow!(context(&e)))?;
        out.table("case1967_lateral_roots", roots);
        out.table("case1967_lateral_quartic", quartic);
        out.table(
            "case1967_table_3",
            pitch_stiffness_table(&aircraft, &variants, &note)
                .map_err(|e| anyhow::anyhow!(context(&e)))?,
        );
        out.table(
            "case1967_table_4",
            gust_table(&aircraft, &data, &note).map_err(|e| anyhow::anyhow!(context(&e)))?,
        );
        out.table("case1967_filter_rms", filter_table(&data, &note)?);
        let (lateral, alpha) =
            reference_tables(&data, &variants, &note).map_err(|e| anyhow::anyhow!(context(&e)))?;
        out.table("case1967_uncoupled_rms", lateral);
        out.table("case1967_sigma_alpha", alpha);
        let [lo1, hi1] = p.fig_1_range_k0;
        let [lo2, hi2] = p.fig_2_range_k0;
        out.figure(
            "case1967_fig_1",
            figure_1(&spectrum_curves(lo1, hi1, p.spectrum_points)?, [lo1, hi1]),
        );
        out.figure(
            "case1967_fig_2",
            figure_2(&spectrum_curves(lo2, hi2, p.spectrum_points)?, [lo2, hi2]),
        );
        out.value(
            "model",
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

fn confidence(r: &Recovered) -> Cell {
    format!("{:?}", r.confidence).into()
}

/// Table I: every recovered value of both aircraft with its confidence label.
fn table_1(aircraft: &[&AircraftData; 2], data: &CaseData, note: &str) -> Table {
    let mut t = Table::new(
        "Case (1967) Table I, rebuilt: aircraft data (derivatives per rad, rates non-dimensional, cross-coupling derivatives per rad of α)",
        &[
            "quantity",
            "aircraft_1",
            "aircraft_2",
            "confidence_1",
            "confidence_2",
        ],
    )
    .with_precision("aircraft_1", Precision::Significant(4))
    .with_precision("aircraft_2", Precision::Significant(4))
    .note(note)
    .note("Confidence: C confirmed by an independent calculation, R read, I inferred, U an assumption.")
    .note("The rebuilt A1 C_l_alpha_r and the intercept of the A1 C_l_r' form have the opposite sign to the printed readings (the data file gives the evidence; the C_lαr sign is a variant switch of the runs).");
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
    for (label, get) in rows {
        let (a, b) = (get(aircraft[0]), get(aircraft[1]));
        t.push(vec![
            label.into(),
            a.value.into(),
            b.value.into(),
            confidence(a),
            confidence(b),
        ]);
    }
    let k0 = |a: &AircraftData| a.break_frequency_k0(data.program.reference_scale_ft.value);
    t.push(vec![
        format!("k0m (L = {} ft)", data.program.reference_scale_ft.value).into(),
        k0(aircraft[0]).into(),
        k0(aircraft[1]).into(),
        "C".into(),
        "C".into(),
    ]);
    type Whole = fn(&AircraftData) -> &mavpc_case1967::data::WholeDerivative;
    let whole: [(&str, Whole); 5] = [
        ("C_l_beta'", |a| &a.whole_derivatives.c_l_beta),
        ("C_l_r'", |a| &a.whole_derivatives.c_l_r),
        ("C_n_beta'", |a| &a.whole_derivatives.c_n_beta),
        ("C_n_p'", |a| &a.whole_derivatives.c_n_p),
        ("C_n_r'", |a| &a.whole_derivatives.c_n_r),
    ];
    for (label, get) in whole {
        let (a, b) = (get(aircraft[0]), get(aircraft[1]));
        let parts: [(&str, f64, f64); 3] = [
            ("constant", a.constant, b.constant),
            ("C_L coefficient", a.linear, b.linear),
            ("C_L^2 coefficient", a.quadratic, b.quadratic),
        ];
        for (part, x, y) in parts {
            t.push(vec![
                format!("{label} {part}").into(),
                x.into(),
                y.into(),
                format!("{:?}", a.confidence).into(),
                format!("{:?}", b.confidence).into(),
            ]);
        }
    }
    t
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
    let mut t = Table::new(
        "Case (1967) Table II from the model: characteristics of the lateral modes (control fixed, C_lφ = 0); seconds = airseconds × t*",
        &[
            "mode",
            "quantity",
            "aircraft_1_asec",
            "aircraft_1_s",
            "aircraft_2_asec",
            "aircraft_2_s",
        ],
    )
    .with_all_precision(Precision::Significant(4))
    .note(note)
    .note("k1_DR rows: rad/asec and rad/s. t_half = ln 2/|Re λ|.");
    type Get = fn(&mavpc_case1967::modes::ModeCharacteristics) -> (f64, f64);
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
    for (mode, quantity, get) in rows {
        let ((a1, s1), (a2, s2)) = (get(&m[0]), get(&m[1]));
        t.push(vec![
            mode.into(),
            quantity.into(),
            a1.into(),
            s1.into(),
            a2.into(),
            s2.into(),
        ]);
    }
    Ok(t)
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
    let mut roots = Table::new(
        "Case (1967) lateral roots k1 (rad/asec) of the model, control fixed; complex pairs as Re ± i·Im",
        &[
            "aircraft",
            "roll_stiffness_clphi",
            "mode",
            "real_rad_per_asec",
            "imag_rad_per_asec",
        ],
    )
    .with_precision("real_rad_per_asec", Precision::Significant(4))
    .with_precision("imag_rad_per_asec", Precision::Significant(4))
    .note(note)
    .note("Case's printed Aircraft 1 Dutch-roll damping does not follow from his own printed quartic; the report compares.");
    let mut quartic = Table::new(
        "Case (1967) lateral characteristic quartic of the model: (10k1)⁴ + c1(10k1)³ + c2(10k1)² + c3(10k1) + c4 = 0",
        &["aircraft", "roll_stiffness_clphi", "c1", "c2", "c3", "c4"],
    )
    .with_precision("c1", Precision::Significant(4))
    .with_precision("c2", Precision::Significant(4))
    .with_precision("c3", Precision::Significant(4))
    .with_precision("c4", Precision::Significant(4))
    .note(note)
    .note("Case prints the Aircraft 1 quartic only (C_lφ = 0); the Aircraft 2 quartic is lost.");
    for a in aircraft {
        for clphi in roll_stiffnesses(data) {
            let modes = lateral_modes(a, clphi, variants).map_err(|e| e.to_string())?;
            for (name, re, im) in named_modes(&modes.roots) {
                roots.push(vec![
                    f64::from(a.id).into(),
                    clphi.into(),
                    name.into(),
                    re.into(),
                    im.into(),
                ]);
            }
            let q = modes.quartic_in_10k1;
            quartic.push(vec![
                f64::from(a.id).into(),
                clphi.into(),
                q[1].into(),
                q[2].into(),
                q[3].into(),
                q[4].into(),
            ]);
        }
    }
    Ok((roots, quartic))
}

/// Table III: C_mα for each ν from the short-period frequency formula.
fn pitch_stiffness_table(
    aircraft: &[&AircraftData; 2],
    variants: &VariantSet,
    note: &str,
) -> Result<Table, String> {
    let mut t = Table::new(
        "Case (1967) Table III from the model: C_mα giving (k1)_SP = ν·(k1)_DR, from (k1)_SP² = (C_mq C_zα/(2μ) − C_mα)/i_B",
        &[
            "aircraft",
            "nu",
            "c_m_alpha",
            "static_margin_pct_chord",
            "short_period_frequency_rad_per_asec",
            "short_period_damping_ratio",
            "nu_with_model_dutch_roll",
        ],
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("aircraft", Precision::Plain)
    .with_precision("nu", Precision::Plain)
    .note(note)
    .note("(k1)_DR is the value Case used (0.148, 0.163 rad/asec); the last column recomputes ν with the model's own Dutch-roll frequency. Static margin −C_mα(b/2)/(C_Lα c̄)·100 (Case's %c column uses b/2 as moment reference length). Damping ratio > 1: over-damped (two real roots).");
    for a in aircraft {
        for row in table_3(a, variants).map_err(|e| e.to_string())? {
            t.push(vec![
                f64::from(a.id).into(),
                row.nu.into(),
                row.c_m_alpha.into(),
                row.static_margin_pct_chord.into(),
                row.short_period_frequency_rad_per_asec.into(),
                row.short_period_damping_ratio.into(),
                row.nu_with_model_dutch_roll.into(),
            ]);
        }
    }
    Ok(t)
}

/// Table IV at the reference scale, with both p̂_g levels.
fn gust_table(aircraft: &[&AircraftData; 2], data: &CaseData, note: &str) -> Result<Table, String> {
    let scale = data.program.reference_scale_ft.value;
    let g = [
        table_4(aircraft[0], &data.program, scale).map_err(|e| e.to_string())?,
        table_4(aircraft[1], &data.program, scale).map_err(|e| e.to_string())?,
    ];
    let mut t = Table::new(
        format!(
            "Case (1967) Table IV from the filters: RMS values of the gust inputs (σ = {} fps, L = {scale} ft, u0 = {} fps)",
            data.program.gust_intensity_fps.value, aircraft[0].airspeed_fps.value
        ),
        &["quantity", "aircraft_1", "aircraft_2"],
    )
    .with_precision("aircraft_1", Precision::Significant(4))
    .with_precision("aircraft_2", Precision::Significant(4))
    .note(note)
    .note("Two p̂_g levels: `spectral` is the level of the printed filter F_y; `table_iv` the level Case's Table IV implies, the filter level times 1/√k0 (the report's own inconsistency). Both are simulated.");
    type Get = fn(&mavpc_case1967::reference::GustInputRms) -> f64;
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
    for (label, get) in rows {
        t.push(vec![label.into(), get(&g[0]).into(), get(&g[1]).into()]);
    }
    Ok(t)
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
    let mut t = Table::new(
        "Case (1967) gust filters against the exact spectra (k2′ = 50 k0), in units of σ̂ and k0",
        &["quantity", "filter", "exact"],
    )
    .with_precision("filter", Precision::Significant(4))
    .with_precision("exact", Precision::Significant(4))
    .note(note)
    .note("Exact: Eq 3.19 and Eq 3.21 by adaptive quadrature, integrated over all k1. RMS(α̇_g) has no exact counterpart: k1²Φ̂ decays as 1/k1 and its integral diverges without a k1 cut-off. The filter's Φ_y is read at k1 = 0.1 k0, above the 10⁻³ k0 tape-drift high-pass; the exact one at k1 = 0.");
    t.push(vec![
        "alpha_g_variance_ratio".into(),
        gust.alpha_g_variance_ratio.into(),
        exact_variance.into(),
    ]);
    t.push(vec![
        "alpha_g_dot_rms_per_k0_sigma".into(),
        gust.alpha_g_rate_rms_per_k0_sigma.into(),
        Cell::Missing,
    ]);
    t.push(vec![
        "phi_y_at_zero_per_k0_sigma2".into(),
        bank.roll.output_spectrum(0, low_frequency)?.into(),
        spectrum.spanwise_gradient_spectrum_1d(0.0, cutoff)?.into(),
    ]);
    t.push(vec![
        "p_g_rms_per_k0_sigma".into(),
        gust.p_g_rms_per_k0_sigma.into(),
        exact_p_g.into(),
    ]);
    Ok(t)
}

/// Physical unit of a recorded variable and the factor from model units
/// (rad, or rate × t*) to it.
pub(crate) fn physical(v: Variable, t_star_s: f64) -> (&'static str, f64) {
    match v {
        Variable::YawRate | Variable::RollRate => ("deg/s", 1f64.to_degrees() / t_star_s),
        Variable::Alpha | Variable::Beta | Variable::Phi => ("deg", 1f64.to_degrees()),
    }
}

/// The exact uncoupled lateral RMS (both p̂_g levels, every scale and roll
/// stiffness of the program) and the exact short-period σ_α (every ν and
/// scale), from the Lyapunov covariance.
fn reference_tables(
    data: &CaseData,
    variants: &VariantSet,
    note: &str,
) -> Result<(Table, Table), String> {
    let mut lateral = Table::new(
        "Case (1967) exact RMS of the uncoupled lateral response (Lyapunov): stationary and about Case's running mean",
        &[
            "aircraft",
            "scale_ft",
            "roll_stiffness_clphi",
            "pg_level",
            "variable",
            "stationary_model_units",
            "about_running_mean_model_units",
            "stationary_physical",
            "about_running_mean_physical",
            "physical_unit",
        ],
    )
    .with_precision("stationary_model_units", Precision::Significant(4))
    .with_precision("about_running_mean_model_units", Precision::Significant(4))
    .with_precision("stationary_physical", Precision::Significant(3))
    .with_precision("about_running_mean_physical", Precision::Significant(3))
    .note(note)
    .note(format!(
        "Model units: angles in rad, rates non-dimensional (p̂ = p t*, r̂ = r t*). About the running mean: the variance after the high-pass Ts/(1 + Ts) with T = {} s, what Case's Appendix D circuit measures in a long run.",
        data.program.averaging_time_s.value
    ));
    let mut alpha = Table::new(
        "Case (1967) exact short-period RMS α (Lyapunov), stationary and about the running mean",
        &[
            "aircraft",
            "scale_ft",
            "nu",
            "sigma_alpha_rad",
            "sigma_alpha_about_running_mean_rad",
        ],
    )
    .with_precision("sigma_alpha_rad", Precision::Significant(4))
    .with_precision(
        "sigma_alpha_about_running_mean_rad",
        Precision::Significant(4),
    )
    .note(note);
    let rms = |a: &AircraftData, scale_ft: f64, nu: f64, clphi: f64, v: &VariantSet| {
        uncoupled_rms(
            a,
            &data.program,
            &ReferenceCase {
                scale_ft,
                condition: mavpc_case1967::model::FlightCondition {
                    frequency_ratio_nu: nu,
                    roll_stiffness_clphi: clphi,
                    equilibrium_sideslip_rad: 0.0,
                },
                correlation_rho: 0.0,
            },
            v,
        )
        .map_err(|e| e.to_string())
    };
    let lateral_variables = [
        Variable::Beta,
        Variable::Phi,
        Variable::YawRate,
        Variable::RollRate,
    ];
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
                    let r: UncoupledRms = rms(a, scale, nu, clphi, &v)?;
                    for var in lateral_variables {
                        let (unit, factor) = physical(var, t_star);
                        let (s, m) = (*r.stationary.get(var), *r.about_running_mean.get(var));
                        lateral.push(vec![
                            f64::from(a.id).into(),
                            scale.into(),
                            clphi.into(),
                            serde_label(&pg_level).into(),
                            var.name().into(),
                            s.into(),
                            m.into(),
                            (s * factor).into(),
                            (m * factor).into(),
                            unit.into(),
                        ]);
                    }
                }
            }
        }
        for scale in scales(data) {
            for &nu in &a.frequency_ratios_nu {
                let r = rms(a, scale, nu, 0.0, variants)?;
                alpha.push(vec![
                    f64::from(a.id).into(),
                    scale.into(),
                    nu.into(),
                    r.stationary.alpha.into(),
                    r.about_running_mean.alpha.into(),
                ]);
            }
        }
    }
    Ok((lateral, alpha))
}

/// The serde name of a unit enum variant (`table_iv`), so tables use the
/// spelling of the data file and the parameters.
pub(crate) fn serde_label<T: Serialize>(value: &T) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_default()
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
    let mut panel = Panel::new(title, "Reduced frequency k1/k0", y_label)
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
