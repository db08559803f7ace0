//! Case (1967): how each published table, figure and quoted value of the
//! report is compared with the digital rebuild (`case1967_model`,
//! `case1967_runs`).
//!
//! Tolerances: the rebuilt Table I is transcribed, so it is compared to the
//! printed digits. Case's roots, quartic and Table II are his own arithmetic
//! on a Table I printed to two or three figures: they are compared within the
//! range the rounding of the printed Table I allows ([`crate::rounding`]);
//! Table IV's rate rows within the range of the printed filter figures and
//! k0m.

use crate::case1967_model::Case1967ModelArtifact;
use crate::case1967_model::{
    FIG_1, FIG_2, FILTER_RMS, LATERAL_QUARTIC, LATERAL_ROOTS, TABLE_1, TABLE_2, TABLE_3, TABLE_4,
};
use crate::case1967_runs::{
    UncoupledCheckRow, CLAIMS, ETA, ETA_FIGURES, EXTRA_LENGTH, FIG_13, FIG_14, FIG_4, FIG_5, FIG_6,
    UNCOUPLED_CHECK,
};
use crate::rounding::{rounding_ranges, OUTPUTS};
use mavpc_case1967::data::serde_name;
use mavpc_case1967::statistics::Measure;
use mavpc_published::PublishedEntry;
use mavpc_render::tables::format_significant;
use mavpc_report::assess::{printed_cell, Assessment, ClaimVerdict, Evidence};
use mavpc_report::comparison::{Interval, Printed, Tolerance};
use mavpc_report::context::{Comparison, Context};

/// The variant set and measure whose claims the report quotes: the first
/// variant set of `case1967_runs` (the figures' one) and Case's own circuit.
const CLAIMS_MEASURE: Measure = Measure::Circuit;

/// The assessment of a Case (1967) item, if it has one.
pub fn assess(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    Some(match id {
        _ if TABLE_1.is(id) => table_1(ctx, entry),
        "case1967_prose_lateral_roots" => lateral_roots(ctx, entry),
        _ if TABLE_2.is(id) => table_2(ctx, entry),
        _ if TABLE_3.is(id) => Assessment::new(&[TABLE_3.id()])
            .with(ctx.compare_table(
                id,
                TABLE_3,
                &[("aircraft", "aircraft"), ("nu", "nu")],
                &[("c_m_alpha", "c_m_alpha"), ("static_margin_pct_chord", "static_margin_pct_chord")],
                Tolerance::default(),
            ))
            .note("C_mα is derived from ν with the short-period formula, not copied; the Aircraft 2 C_mα column is illegible in the OCR, so only its static margins are compared.")
            .deviation("C_mα at ν = 2.76 is −0.2307 against the printed −0.230: the formula's term i_B(ν (k1)_DR)² carries the rounding of the printed (k1)_DR = 0.148 (±0.3 %, ±0.7 % squared). The static margins are Case's arithmetic with a moment reference length he does not state: Aircraft 1's 4.7 and 18.3 imply a factor −%c/C_mα near 79 instead of the (b/2)/(C_Lα c̄)·100 = 81.25 that fits A1 at ν = 1.73, and Aircraft 2's follow from his C_mα rounded to two figures (−0.13 → 2.84, −1.35 → 29.5, against our unrounded −0.1309 → 2.86 and −1.351 → 29.52). The static margin does not enter the simulation."),
        _ if TABLE_4.is(id) => table_4(ctx, entry),
        "case1967_prose_filter_rms" => filter_rms(ctx, entry),
        "case1967_table_program" => Assessment::new(&[ETA.id(), EXTRA_LENGTH.id()]).note(
            "Every row of the program is a case of case1967_eta (coupled and uncoupled arm on the same gust sample, replicated), and the extra-length row is case1967_extra_length. Aircraft 1's roll-stiffness case is run at both readings: ν = 2.76 (the table) and ν = 2.0 (the text; nu_from_text_reading = yes). β0 = 0.1 is read in rad.",
        ),
        "case1967_prose_findings" => findings(ctx),
        // Case's block and analog-computer diagrams (Figs 3 and 15–20).
        _ if id.starts_with("case1967_fig_")
            && matches!(entry.content.as_deref(), Some("diagram" | "photograph")) =>
        {
            Assessment::new(&[]).note("A block or analog-computer diagram: it carries no data.")
        }
        _ if figure_note(id).is_some() => figure(ctx, entry),
        _ => return None,
    })
}

/// The two aircraft columns of published rows (printed label, our quantity)
/// against `ours(quantity)`, our [aircraft 1, aircraft 2] values.
fn compare_aircraft_rows(
    ctx: &Context,
    entry: &PublishedEntry,
    ours: impl Fn(&str) -> Option<[f64; 2]>,
    rows: &[(&str, &str)],
    tolerance: impl Fn(&str, usize) -> Tolerance,
) -> Vec<Comparison> {
    let mut out = Vec::new();
    for (printed_row, our_row) in rows {
        for (i, column) in ["aircraft_1", "aircraft_2"].into_iter().enumerate() {
            let Some(text) = printed_cell(entry, printed_row, column) else {
                continue;
            };
            out.extend(ctx.compare(
                &entry.id,
                &format!("{printed_row}: {column}"),
                text,
                ours(our_row).map(|v| v[i]),
                tolerance(printed_row, i),
            ));
        }
    }
    out
}

fn table_1(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    // The primed (whole) derivatives print as C_L polynomials; where one is a
    // bare number it is the constant part of ours.
    let whole = [
        ("C_l_beta'", "C_l_beta' constant"),
        ("C_l_r'", "C_l_r' constant"),
        ("C_n_beta'", "C_n_beta' constant"),
        ("C_n_p'", "C_n_p' constant"),
        ("C_n_r'", "C_n_r' constant"),
    ];
    let rows = ctx.rows(&TABLE_1);
    let ours = |quantity: &str| {
        rows.iter()
            .find(|r| r.quantity == quantity)
            .map(|r| [r.aircraft_1, r.aircraft_2])
    };
    let plain: Vec<Comparison> = ctx
        .compare_table(
            &entry.id,
            TABLE_1,
            &[("quantity", "quantity")],
            &[("aircraft_1", "aircraft_1"), ("aircraft_2", "aircraft_2")],
            Tolerance::default(),
        )
        .into_iter()
        .filter(|c| !c.item.contains("': "))
        .collect();
    Assessment::new(&[TABLE_1.id()])
        .evidence(Evidence::InputEcho)
        .with(plain)
        .with(compare_aircraft_rows(ctx, entry, ours, &whole, |_, _| Tolerance::default()))
        .note("The C_L-dependent (whole) derivatives are compared as text in case1967_table_1 (constant, C_L and C_L² coefficients); Aircraft 1's C_l_r' intercept is +0.01 in the rebuild (the OCR's −0.01 would give C_l_r = 0.105, not the 0.125 printed in the same table, and a spiral root −0.0017 against the printed −0.00073).")
        .deviation("Aircraft 1's C_l_alpha_r prints as −0.92; the rebuild uses +0.92 = 0.23 × C_Lα, the sign of the positive C_L slope of the printed C_l_r' (Aircraft 2: +0.18 × 2.6 = +0.47), by the rule C_α· = b·C_Lα that every other cross-coupling derivative of Table I obeys. No eigenvalue checks it, so the sign stays a variant switch of case1967_runs (`clar_reading: as_printed`).")
}

/// Case's quartic and roots of the lateral modes (Appendix A), control fixed,
/// C_lφ = 0.
fn lateral_roots(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let quartics = ctx.rows(&LATERAL_QUARTIC);
    let quartic = quartics
        .iter()
        .find(|q| q.aircraft == 1 && q.roll_stiffness_clphi == 0.0);
    let roots = ctx.rows(&LATERAL_ROOTS);
    let root = |aircraft: u64, mode: &str| {
        roots
            .iter()
            .find(|r| r.aircraft == aircraft && r.roll_stiffness_clphi == 0.0 && r.mode == mode)
    };
    let mut named = Vec::new();
    for (aircraft, prefix) in [(1, "a1"), (2, "a2")] {
        for (name, mode, imaginary) in [
            ("spiral_root", "spiral", false),
            ("roll_root", "roll", false),
            ("dutch_roll_real", "dutch_roll", false),
            ("dutch_roll_imag", "dutch_roll", true),
        ] {
            let part = root(aircraft, mode).map(|r| {
                if imaginary {
                    r.imag_rad_per_asec
                } else {
                    r.real_rad_per_asec
                }
            });
            named.push((format!("{prefix}_{name}"), part));
        }
    }
    let ranges = rounding(ctx);
    let range = |aircraft: usize, output: &str| {
        let k = OUTPUTS.iter().position(|o| *o == output)?;
        ranges.as_ref()?.get(aircraft)?.get(k).copied()
    };
    let mut comparisons = Vec::new();
    for (name, ours) in &named {
        let aircraft = usize::from(!name.starts_with("a1_"));
        let tolerance =
            range(aircraft, &name[3..]).map_or_else(Tolerance::default, Tolerance::InputRounding);
        comparisons.extend(ctx.compare_values(&entry.id, &[(name.as_str(), *ours)], tolerance));
    }
    for (name, ours) in [
        ("a1_quartic_c3", quartic.map(|q| q.c1)),
        ("a1_quartic_c2", quartic.map(|q| q.c2)),
        ("a1_quartic_c1", quartic.map(|q| q.c3)),
        ("a1_quartic_c0", quartic.map(|q| q.c4)),
    ] {
        let tolerance =
            range(0, &name[3..]).map_or_else(Tolerance::default, Tolerance::InputRounding);
        comparisons.extend(ctx.compare_values(&entry.id, &[(name, ours)], tolerance));
    }
    Assessment::new(&[LATERAL_ROOTS.id(), LATERAL_QUARTIC.id()])
        .with(comparisons)
        .note("Case writes the quartic as (10k1)⁴ + 3.35(10k1)³ + 2.84(10k1)² + 7.01(10k1) + 0.0513; his c3 … c0 are our c1 … c4 of case1967_lateral_quartic. Roots at C_lφ = 0, control fixed. Each is compared within the range the rounding of the printed Table I allows (first-order propagation of every nonzero entry's half unit). That range holds the printed −0.00815 too: EC.1 rests on Case's own printed quartic, whose roots give −0.00949, not on Table I.")
}

/// The range of every [`OUTPUTS`] entry over the rounding of the printed
/// Table I, per aircraft.
fn rounding(ctx: &Context) -> Option<[Vec<Interval>; 2]> {
    let model: Case1967ModelArtifact = ctx.artifact("case1967_model.model")?.decode().ok()?;
    let printed = ctx.published(TABLE_1.id())?;
    let range = |id: u8, column: &str| {
        let j = printed.column(column).ok()?;
        let cells: Vec<Printed> = printed
            .rows
            .iter()
            .filter_map(|r| Printed::parse(r.get(j)?.as_deref()?))
            .collect();
        rounding_ranges(model.data.aircraft(id).ok()?, &model.data.variants, &cells)
    };
    Some([range(1, "aircraft_1")?, range(2, "aircraft_2")?])
}

/// Table II: every printed cell within the range Table I's rounding allows.
fn table_2(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let ranges = rounding(ctx);
    let mut comparisons = Vec::new();
    for row in &entry.rows {
        let (Some(Some(mode)), Some(Some(quantity))) = (row.first(), row.get(1)) else {
            continue;
        };
        for (aircraft, unit) in [(0, "asec"), (0, "s"), (1, "asec"), (1, "s")] {
            let column = format!("aircraft_{}_{unit}", aircraft + 1);
            let Some(text) = printed_cell_where(entry, row, &column) else {
                continue;
            };
            let output = format!("{mode}, {quantity}: {unit}");
            let range = OUTPUTS
                .iter()
                .position(|o| *o == output)
                .and_then(|k| ranges.as_ref()?.get(aircraft)?.get(k).copied());
            let ours = ctx.cell_where(TABLE_2, &[("mode", mode), ("quantity", quantity)], &column);
            comparisons.extend(ctx.compare(
                &entry.id,
                &format!("{mode}, {quantity}: {column}"),
                text,
                ours,
                range.map_or_else(Tolerance::default, Tolerance::InputRounding),
            ));
        }
    }
    Assessment::new(&[TABLE_2.id()])
        .with(comparisons)
        .note("Compared within the range the rounding of the printed Table I allows (see the lateral roots); the spiral half-lives are 1/|root| of a root near zero, so their first-order range is wide and only bounds them loosely. The Aircraft 1 Dutch-roll half-life follows the printed root −0.00815, which the report's own quartic contradicts (erratum EC.1); seconds are airseconds × t* with Table I's t* (0.262 s, 0.168 s).")
}

/// The printed cell of `column` in `row` of published table `entry`.
fn printed_cell_where<'e>(
    entry: &'e PublishedEntry,
    row: &'e [Option<String>],
    column: &str,
) -> Option<&'e str> {
    row.get(entry.column(column).ok()?)?.as_deref()
}

/// Table IV's σ_α̇g and σ_pg rows: 12.2·k0m·σ̂ and 6.94·k0m·σ̂ over the
/// rounding of Case's printed filter figures and k0m (his σ̂ = σ/u0 is
/// exact: 10/250; ×100 for volts).
fn rate_rounding(ctx: &Context, entry: &PublishedEntry, row: &str, aircraft: usize) -> Tolerance {
    let column = ["aircraft_1", "aircraft_2"][aircraft];
    let name = if row.contains("alpha_g_dot") {
        "alpha_g_dot_rms_per_k0_sigma"
    } else {
        "p_g_rms_per_k0_sigma"
    };
    let figure = ctx
        .published("case1967_prose_filter_rms")
        .and_then(|p| Interval::printed(&p.values.get(name)?.printed));
    let k0m = printed_cell(entry, "k0m", column).and_then(Interval::printed);
    let sigma = printed_cell(entry, "sigma_alpha_g", column).and_then(Printed::parse);
    let volts = if row.starts_with('[') { 100.0 } else { 1.0 };
    match (figure, k0m, sigma) {
        (Some(f), Some(k), Some(s)) => {
            Tolerance::InputRounding(f * k * Interval::exact(s.value * volts))
        }
        _ => Tolerance::default(),
    }
}

fn table_4(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let exact = [
        ("b/2 ft", "b/2 ft"),
        ("k0m", "k0m"),
        ("sqrt(k0m)", "sqrt(k0m)"),
    ];
    let rate = [
        ("sigma_alpha_g_dot", "sigma_alpha_g_dot"),
        (
            "[100 sigma_alpha_g_dot] volts",
            "[100 sigma_alpha_g_dot] volts",
        ),
        ("sigma_p_g", "sigma_p_g (spectral level)"),
        (
            "[100 sigma_p_g] volts",
            "[100 sigma_p_g] volts (spectral level)",
        ),
    ];
    let rows = ctx.rows(&TABLE_4);
    let ours = |quantity: &str| {
        rows.iter()
            .find(|r| r.quantity == quantity)
            .map(|r| [r.aircraft_1, r.aircraft_2])
    };
    let table_iv_level = |aircraft: usize| {
        ours("sigma_p_g (table_iv level)")
            .map_or("–".into(), |v| format_significant(v[aircraft], 3))
    };
    // Case's σ_αg is the nominal σ̂ = σ/u0, not the RMS the filter delivers
    // (√(σ_s²/σ̂²)·σ̂): compare like with like.
    let variance_ratio = ctx
        .rows(&FILTER_RMS)
        .iter()
        .find(|r| r.quantity == "alpha_g_variance_ratio")
        .map(|r| r.filter);
    let nominal = |quantity: &str| {
        let delivered = ours(quantity.strip_suffix(" nominal")?)?;
        let ratio = variance_ratio?.sqrt();
        Some(delivered.map(|v| v / ratio))
    };
    let nominal_rows = [
        ("sigma_alpha_g", "sigma_alpha_g nominal"),
        (
            "[100 sigma_alpha_g] volts",
            "[100 sigma_alpha_g] volts nominal",
        ),
    ];
    Assessment::new(&[TABLE_4.id(), FILTER_RMS.id()])
        .with_evidence(
            Evidence::InputEcho,
            compare_aircraft_rows(ctx, entry, ours, &exact, |_, _| Tolerance::default()),
        )
        .with(compare_aircraft_rows(ctx, entry, ours, &rate, |row, i| rate_rounding(ctx, entry, row, i)))
        .with_evidence(
            Evidence::InputEcho,
            compare_aircraft_rows(ctx, entry, nominal, &nominal_rows, |_, _| Tolerance::default()),
        )
        .note("The σ_α̇g and σ_pg rows are Case's 12.2·k0m·σ̂ and 6.94·k0m·σ̂ (σ̂ = σ/u0 exactly): compared within the range of his printed filter figures and k0m; the filters give 12.17 and 6.924.")
        .note(format!(
            "Case lists σ_αg = σ/u0 (4.00 V), the nominal intensity, compared here with ours (an input echo: σ = 10 fps, u0 = 250 fps); the RMS the filter actually delivers is √{}·σ̂ = {} (his own σ_s² = 0.98 σ²).",
            variance_ratio.map_or("–".into(), |v| format_significant(v, 3)),
            ours("sigma_alpha_g").map_or("–".into(), |v| format_significant(v[0], 3)),
        ))
        .note(format!(
            "p̂_g is compared at the level of the printed filter F_y (erratum EC.2); the level Table IV prints is our `table_iv` level, {} and {} — both levels are simulated by case1967_runs.",
            table_iv_level(0),
            table_iv_level(1)
        ))
}

fn filter_rms(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let rows = ctx.rows(&FILTER_RMS);
    let row = |q: &str| rows.iter().find(|r| r.quantity == q);
    let exact = |q: &str| {
        row(q)
            .and_then(|r| r.exact)
            .map_or("–".into(), |v| format_significant(v, 4))
    };
    let names = [
        "alpha_g_variance_ratio",
        "alpha_g_dot_rms_per_k0_sigma",
        "phi_y_at_zero_per_k0_sigma2",
        "p_g_rms_per_k0_sigma",
    ];
    let pairs: Vec<(&str, Option<f64>)> = names
        .iter()
        .map(|n| (*n, row(n).map(|r| r.filter)))
        .collect();
    Assessment::new(&[FILTER_RMS.id(), TABLE_4.id()])
        .with(ctx.compare_values(&entry.id, &pairs, Tolerance::default()))
        .note(format!(
            "Ours are the printed filters' own integrals; the exact spectra with k2′ = 50 k0 give σ_s²/σ̂² = {}, Φ_y(0) = {} and RMS(p̂_g) = {} k0σ̂. The filter gain 1.81, the lag 100 k0, the cut-off 50 k0 and the 10⁻³ k0 high-pass are inputs of the filters (used as printed), not results.",
            exact("alpha_g_variance_ratio"),
            exact("phi_y_at_zero_per_k0_sigma2"),
            exact("p_g_rms_per_k0_sigma"),
        ))
        .deviation("Case evaluated these integrals with tables (his Reference 11, not available) from filter constants printed to two or three figures; our quadrature of the same filters differs by at most 0.5 % (σ_s²/σ̂² 0.985 against his 0.98; RMS(p̂_g) 6.924 against 6.94). The alternatives that would move these figures (lag at 50 k0 or 200 k0: σ_s² = 0.971 or 0.993; a single 40 k0 pole: RMS(p̂_g) = 11.3) are far off, so the filters are confirmed.")
}

/// The uncoupled Monte Carlo against the exact RMS: how many (case,
/// variable) rows hold the exact value inside the Monte Carlo interval, for
/// the finite run and for the stationary value, and the case that shows why.
fn uncoupled_check(ctx: &Context) -> Option<String> {
    let rows: Vec<UncoupledCheckRow> = ctx.rows(&UNCOUPLED_CHECK);
    if rows.is_empty() {
        return None;
    }
    let inside = |r: &&UncoupledCheckRow, x: f64| r.mc_ci95_low <= x && x <= r.mc_ci95_high;
    let count = |f: &dyn Fn(&&UncoupledCheckRow) -> bool| rows.iter().filter(f).count();
    let finite = count(&|r| r.finite_run_within_ci95 == "yes");
    let circuit = count(&|r| r.circuit_within_ci95 == "yes");
    let stationary = count(&|r| inside(r, r.exact_stationary_rms));
    let example = rows
        .iter()
        .filter(|r| r.variable == "phi" && r.case_id.starts_with("a1_l1000"))
        .map(|r| {
            format!(
                " Aircraft 1, L = 1000 ft, φ ({}): Monte Carlo {} [{}, {}], exact finite run {}, stationary {}.",
                r.variants,
                format_significant(r.mc_rms_about_equilibrium, 3),
                format_significant(r.mc_ci95_low, 3),
                format_significant(r.mc_ci95_high, 3),
                format_significant(r.exact_finite_run_rms, 3),
                format_significant(r.exact_stationary_rms, 3),
            )
        })
        .next()
        .unwrap_or_default();
    let mut misses: Vec<String> = Vec::new();
    for r in rows.iter().filter(|r| r.finite_run_within_ci95 != "yes") {
        let case = r.case_id.split('_').take(2).collect::<Vec<_>>().join("_");
        let level = r.variants.split(',').next().unwrap_or_default();
        let key = format!(
            "{level} {case} {} ({})",
            r.variable,
            format_significant(r.mc_rms_about_equilibrium / r.exact_finite_run_rms, 3)
        );
        if !misses.contains(&key) {
            misses.push(key);
        }
    }
    let misses = if misses.is_empty() {
        String::new()
    } else {
        format!(
            " Outside the interval (mean square after the burn-in; Monte Carlo over exact in brackets): {}. At the spectral level these are fast variables (p̂, α) off by about 1 %, as they were against the stationary values: an effect of the simulation's discretization, not of the run length. At the Table IV level (64 pairs) they are Aircraft 1's β, φ and r, below the exact value while the circuit measure agrees; the per-run mean squares of the slow spiral are strongly skewed at that level, a likely but unverified reason.",
            misses.join("; ")
        )
    };
    Some(format!(
        "Uncoupled Monte Carlo against exact values (case1967_uncoupled_check, {n} case × variable rows; evidence: independent — \
simulation against the Lyapunov differential equation): the exact expectation of the same finite run from the same initial \
state (aircraft at rest, gust filters stationary, circuits from zero) lies inside the 95 % interval in {finite} of {n} rows for \
the mean square after the burn-in and in {circuit} of {n} for Case's circuit at the end of the run; the stationary Lyapunov value \
only in {stationary} of {n}. The runs start from rest and Aircraft 1's spiral mode (≈ 360 s) does not settle within a 400 s run, so \
its φ and r stay below their stationary RMS: a bias of the finite run, not of the simulation.{example}{misses}",
        n = rows.len()
    ))
}

fn findings(ctx: &Context) -> Assessment {
    let mut a = Assessment::new(&[
        CLAIMS.id(),
        ETA.id(),
        EXTRA_LENGTH.id(),
        UNCOUPLED_CHECK.id(),
    ]);
    if let Some(note) = uncoupled_check(ctx) {
        a = a.note(note);
    }
    let rows = ctx.rows(&CLAIMS);
    let primary = rows.first().map(|r| r.variants.as_str());
    for row in rows
        .iter()
        .filter(|r| Some(r.variants.as_str()) == primary && r.measure == CLAIMS_MEASURE)
    {
        let verdict = match serde_name(&row.verdict).as_str() {
            "supported" => ClaimVerdict::Supported,
            "not_supported" => ClaimVerdict::NotSupported,
            _ => ClaimVerdict::Inconclusive,
        };
        a = a.claim(
            format!("{} — {}", row.id, row.claim),
            verdict,
            row.measured.clone(),
            Evidence::Independent,
        );
    }
    if let Some(p) = primary {
        a = a.note(format!(
            "Verdicts above for the variant set {p} and Case's circuit measure; case1967_claims gives every variant set and the stationary measure."
        ));
    }
    a.note("The numbers quoted in the prose (u0 = 250 fps, σ = 10 fps, T = 100 s, runs of about six minutes, C_lφ = −0.05, the one-hour run) are the program's inputs, carried by data/case1967/aircraft.yaml. Case's percentages (\"of the order of 10 percent\", \"as high as 1▯ percent\", peaks up to 50 percent) are single-pair values; they compare with eta_single_pair_sd and eta_max of case1967_eta, not with the replicate means.")
}

/// What our figure shows against Case's lost one, for each of our figures.
fn figure_note(id: &str) -> Option<&'static str> {
    Some(match id {
        _ if FIG_1.is(id) => "Axes as Case's: k1 from k0/10 to 100 k0 (ours k1/k0, log), the spectrum normalised by σ̂²/k0; curves k2′ = 50 k0, k2′ = ∞ and the simulated (filter) spectrum as his legible labels.",
        _ if FIG_2.is(id) => "Axes as Case's, k1 up to 1000 k0 (ours k1/k0, log); Φ_y normalised by k0σ̂²; exact (k2′ = 50 k0) and simulated spectrum.",
        _ if FIG_4.is(id) => "Ours: a replicate of Aircraft 2, L = 500 ft, ν = 1.0 coupled (the caption fragment \"= 1.0, COUPLED\"; only Aircraft 2 runs at ν = 1.0), α, β, φ and r in deg and deg/s.",
        _ if FIG_5.is(id) => "Ours: coupled against uncoupled roll rate, Aircraft 2, L = 500 ft, ν = 2.0, a replicate of the critical case (Case's is a section of the extra-length run). Roll rate as the caption says (the text's \"pitch rate\" is taken as a slip).",
        _ if FIG_6.is(id) => "Ours: Case's Appendix D running mean and variance (T = 100 s) of the typical run of Fig 4.",
        _ if ETA_FIGURES.iter().any(|f| f.figure.is(id)) => "Ours: η_β, η_φ, η_r against ν with 95 % intervals over the replicated pairs (Case: one pair per point), the uncoupled RMS in the caption as on his figures; Fig 7 adds the C_lφ = −0.05 points, Fig 10 the C_lφ and β0 points. The η axis reaches below Case's 1.0 where our means do.",
        _ if FIG_13.is(id) => "Ours: σ_α against ν with L as parameter for both aircraft, Monte Carlo with intervals beside the exact (Lyapunov) values of case1967_sigma_alpha.",
        _ if FIG_14.is(id) => "Ours: η(ρ)/η(0) against ρ for Aircraft 2, L = 500 ft, ν = 2.0, as Case normalised it.",
        _ => return None,
    })
}

/// One of our figures: what it shows against Case's, and its axis check.
fn figure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let mut a = mavpc_report::assess::figure(ctx, entry);
    a.notes
        .splice(0..0, figure_note(&entry.id).map(str::to_owned));
    a
}
