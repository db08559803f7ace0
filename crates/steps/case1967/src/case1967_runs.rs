//! Step `case1967_runs`: Case's program of runs (Section 4.1) rebuilt as a
//! replicated Monte Carlo — every coupled run paired with an uncoupled run on
//! the same gust sample, many independent seeded pairs per case so that the
//! coupling ratio η = σ_coupled/σ_uncoupled carries a 95 % interval, the
//! Appendix D circuit emulated beside the plain statistics, one extra-length
//! run for the critical case, and the report's claims S1–S9 judged.
//!
//! Each p̂_g level listed in the parameters is one variant set (Case's Table IV
//! and his filter disagree on it by a factor 1/√k0); all variant sets run on
//! the same gust samples (common random numbers), so their differences are
//! not sampling noise. The first variant set is the one drawn in the figures;
//! tables carry every variant set, named by its label.

use super::case1967_model::Case1967ModelArtifact;
use crate::figures::{
    eta_ratio_versus_correlation, eta_versus_nu, physical, sigma_alpha_versus_nu, EtaPoint,
    EtaSeries,
};
use mavpc_case1967::claims::{evaluate_claims, Verdict};
use mavpc_case1967::data::{
    serde_name, CaseData, DerivativeReading, PgLevel, SideForceTrim, TimeUnitReading, VariantSet,
};
use mavpc_case1967::program::{program_of_runs, Program, RunCase};
use mavpc_case1967::reference::{finite_run_rms, uncoupled_rms, ReferenceCase, RunWindow};
use mavpc_case1967::response::{ResponseSet, Variable};
use mavpc_case1967::runs::{
    program_samples, run_extra_length, run_program_with_progress, CaseResult, ExtraLengthResult,
    ProgramConfig, ProgramResult,
};
use mavpc_case1967::simulate::{
    time_history, ArmOutcome, PairOutcome, Simulation, SimulationConfig, TimeHistory,
};
use mavpc_case1967::statistics::{CaseSummary, Measure};
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::statistics::MeanInterval;
use mavpc_render::figures::{format_number, Figure, Legend, Marker, Panel, Series, SeriesKind};
use mavpc_render::tables::{format_significant, Precision, Table};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

mavpc_engine::step_params! {
    /// Parameters of `case1967_runs`.
    pub struct Case1967RunsParams {
        /// Independent coupled/uncoupled pairs (gust samples of Case's run
        /// length) per case for the first variant set (the one in the
        /// figures). Case ran one; the default gives a 95 % interval of at
        /// most about ±0.01 on η (the widest is Aircraft 2 at L = 500 ft).
        replicates: u32 = 288, unit "pairs";
        /// Pairs per case for the other variant sets (the second p̂_g level):
        /// fewer, to keep the step near half a minute on two cores; their
        /// intervals are about √(replicates/comparison_replicates) wider.
        comparison_replicates: u32 = 64, unit "pairs";
        /// Base seed of the ChaCha8 gust streams (one stream per aircraft,
        /// scale and replicate; recorded in the outputs).
        seed: u64 = 1967, unit "";
        /// The p̂_g levels to simulate, one variant set each: `spectral` (the
        /// printed filter F_y, RMS 6.92 k0σ̂), `table_iv` (Case's Table IV level,
        /// 6.94 √k0 σ̂) or `off` (diagnostic). The first is drawn in the figures.
        pg_levels: Vec<PgLevel> = vec![PgLevel::Spectral, PgLevel::TableIv], unit "";
        /// Aircraft 2's t* for the real-time quantities (T = 100 s, run lengths):
        /// `table_i` (0.168 s) or `semi_span_over_airspeed` (0.150 s); null: the
        /// data file's reading.
        time_unit: Option<TimeUnitReading> = None, unit "";
        /// Aircraft 1's C_lαr: `rebuilt` (+0.92) or `as_printed` (−0.92); null:
        /// the data file's reading.
        clar_reading: Option<DerivativeReading> = None, unit "";
        /// Whether C_mα̇ multiplies Dα + Dα_g (true) or only Dα (false); null:
        /// the data file's reading.
        cmadot_on_gust: Option<bool> = None, unit "";
        /// Side-force trim with β0: `none` or `y0`; null: the data file's reading.
        beta0_side_force_trim: Option<SideForceTrim> = None, unit "";
        /// The η measure of the figures: `circuit` (Case's Appendix D variance
        /// about the 100 s running mean, what he recorded) or `stationary`
        /// (plain standard deviation after the burn-in). Tables and claims carry
        /// both.
        measure: Measure = Measure::Circuit, unit "";
        /// Batch length of the extra-length run's batch means (≥ 10× the
        /// longest correlation time of Aircraft 2's β, φ, r: spiral ≈ 15 s).
        extra_length_batch_s: f64 = 300.0, unit "s";
        /// Replicate whose gust sample the time histories (Figs 4–6) show.
        history_replicate: u32 = 0, unit "";
        /// Points per time-history trace (the RK4 steps are thinned to it).
        history_points: usize = 2000, unit "1";
        /// η axis of Figs 7–12: Case's legible top tick 1.2; the bottom is
        /// below his 1.0 because the rebuilt model gives η < 1 in places.
        eta_axis: [f64; 2] = [0.95, 1.2], unit "1";
    }
}

/// The program-of-runs step.
pub struct Case1967Runs;

/// The `summary` artifact: every case's statistics per variant set (the
/// per-pair outcomes are not kept: they are large and follow from the seed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case1967RunsSummary {
    /// What the runs simulate, and the readings of the garbled report they
    /// rest on (the `conventions` of a model artifact, listed by the report).
    pub equation: String,
    pub conventions: Vec<String>,
    pub seed: u64,
    pub run_length_s: f64,
    pub variant_sets: Vec<VariantSetSummary>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariantSetSummary {
    pub variants: VariantSet,
    pub label: String,
    pub replicates: u32,
    pub cases: Vec<CaseStatistics>,
    pub extra_length: ExtraLengthSummary,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseStatistics {
    pub case: RunCase,
    pub summary: CaseSummary,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExtraLengthSummary {
    pub case_id: String,
    pub duration_s: f64,
    pub batch_length_s: f64,
    pub coupled_diverged: bool,
    pub uncoupled_diverged: bool,
    pub batch_eta: ResponseSet<MeanInterval>,
    pub coupled_peak_deviation: ResponseSet<f64>,
    pub coupled_max_abs_running_mean: ResponseSet<f64>,
}

/// Every case's statistics per variant set, for the record.
pub const RUNS_SUMMARY: ValueId<Case1967RunsSummary> = ValueId::new("summary");
/// η per case, variable, measure and variant set.
pub const ETA: TableId<EtaRow> = TableId::new("case1967_eta");
/// The report's claims S1–S9, judged.
pub const CLAIMS: TableId<ClaimVerdictRow> = TableId::new("case1967_claims");
/// The uncoupled runs against the exact (Lyapunov) RMS.
pub const UNCOUPLED_CHECK: TableId<UncoupledCheckRow> = TableId::new("case1967_uncoupled_check");
/// The extra-length run of the critical case.
pub const EXTRA_LENGTH: TableId<ExtraLengthRow> = TableId::new("case1967_extra_length");
/// Fig 4: the time histories of a typical run.
pub const FIG_4: FigureId = FigureId::new("case1967_fig_4");
/// A run as a reader names it (the run id stays in the tables and the
/// manifest): aircraft, scale length, ν, and ρ, C_lφ, β0 where not zero.
fn run_description(case: &RunCase) -> String {
    let c = &case.condition;
    let mut parts = vec![
        format!("aircraft {}", case.aircraft),
        format!("L = {} ft", format_number(case.scale_ft, 4)),
        format!("ν = {}", format_number(c.frequency_ratio_nu, 3)),
    ];
    for (name, v, unit) in [
        ("ρ", case.correlation_rho, ""),
        ("C_{lφ}", c.roll_stiffness_clphi, ""),
        ("β_0", c.equilibrium_sideslip_rad, " rad"),
    ] {
        if v != 0.0 {
            parts.push(format!("{name} = {}{unit}", format_number(v, 3)));
        }
    }
    parts.join(", ")
}

/// Fig 5: coupled against uncoupled roll rate.
pub const FIG_5: FigureId = FigureId::new("case1967_fig_5");
/// Fig 6: the running mean and variance of a typical run (Appendix D).
pub const FIG_6: FigureId = FigureId::new("case1967_fig_6");
/// Fig 13: RMS α against ν with L as parameter.
pub const FIG_13: FigureId = FigureId::new("case1967_fig_13");
/// Fig 14: η(ρ)/η(0) against the gust correlation ρ.
pub const FIG_14: FigureId = FigureId::new("case1967_fig_14");

/// One of Figs 7–12: η against ν for one aircraft and scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EtaFigure {
    pub figure: FigureId,
    /// Case's figure number.
    pub number: u32,
    pub aircraft: u8,
    pub scale_ft: f64,
}

/// Figs 7–12.
pub const ETA_FIGURES: [EtaFigure; 6] = [
    eta_figure("case1967_fig_7", 7, 1, 500.0),
    eta_figure("case1967_fig_8", 8, 1, 1000.0),
    eta_figure("case1967_fig_9", 9, 1, 2000.0),
    eta_figure("case1967_fig_10", 10, 2, 500.0),
    eta_figure("case1967_fig_11", 11, 2, 1000.0),
    eta_figure("case1967_fig_12", 12, 2, 2000.0),
];

const fn eta_figure(id: &'static str, number: u32, aircraft: u8, scale_ft: f64) -> EtaFigure {
    EtaFigure {
        figure: FigureId::new(id),
        number,
        aircraft,
        scale_ft,
    }
}

/// One case, variable, measure and variant set of the η table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EtaRow {
    /// The variant set's label.
    pub variants: String,
    pub case_id: String,
    pub aircraft: u64,
    pub scale_ft: f64,
    pub nu: f64,
    pub rho: f64,
    pub roll_stiffness_clphi: f64,
    pub equilibrium_sideslip_rad: f64,
    /// `yes` where ν is the report text's reading rather than the table's.
    pub nu_from_text_reading: String,
    pub variable: String,
    pub measure: Measure,
    pub pairs: usize,
    pub diverged_coupled: usize,
    /// Mean over pairs of η, with its 95 % t-interval.
    pub eta_mean: f64,
    pub eta_ci95_low: f64,
    pub eta_ci95_high: f64,
    /// √(Σσ_c²/Σσ_u²) over the pairs.
    pub eta_pooled: f64,
    pub eta_single_pair_sd: f64,
    pub eta_max: f64,
    /// Mean over pairs of the coupled over the uncoupled peak |deviation|.
    pub peak_ratio_mean: f64,
}

/// One claim S1–S9 judged for one variant set and measure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClaimVerdictRow {
    pub variants: String,
    pub measure: Measure,
    pub id: String,
    pub claim: String,
    pub measured: String,
    pub verdict: Verdict,
}

/// One case and variable of the uncoupled check (model units): each Monte
/// Carlo measure with its 95 % interval against the exact expectation of the
/// same finite run from the same initial state, and the stationary values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UncoupledCheckRow {
    pub variants: String,
    pub case_id: String,
    pub variable: String,
    pub mc_rms_about_equilibrium: f64,
    pub mc_ci95_low: f64,
    pub mc_ci95_high: f64,
    pub exact_finite_run_rms: f64,
    /// `yes` when exact_finite_run_rms lies in the interval.
    pub finite_run_within_ci95: String,
    pub exact_stationary_rms: f64,
    pub mc_circuit_rms: f64,
    pub mc_circuit_ci95_low: f64,
    pub mc_circuit_ci95_high: f64,
    pub exact_finite_run_circuit_rms: f64,
    /// `yes` when exact_finite_run_circuit_rms lies in the interval.
    pub circuit_within_ci95: String,
    /// The stationary RMS about the running mean (a circuit started long before).
    pub exact_stationary_circuit_rms: f64,
}

/// One variable of the extra-length run of one variant set (model units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExtraLengthRow {
    pub variants: String,
    pub case_id: String,
    pub duration_s: f64,
    pub batch_length_s: f64,
    pub batches: usize,
    /// `yes` or `no`.
    pub coupled_diverged: String,
    pub variable: String,
    pub batch_eta_mean: f64,
    pub batch_eta_ci95_half_width: f64,
    pub coupled_peak_deviation: f64,
    pub coupled_max_abs_running_mean: f64,
}

/// Fig 4 (and Fig 6): "a typical run", whose caption fragment reads
/// "= 1.0, COUPLED" — Aircraft 2 is the only one run at ν = 1.0; L = 500 ft.
const TYPICAL_RUN: (u8, f64, f64) = (2, 500.0, 1.0);
/// Fig 5: coupled against uncoupled roll rate, Aircraft 2, L = 500 ft, ν = 2.0
/// (Case shows a section of the extra-length run; here a replicate of that case).
const ROLL_RATE_RUN: (u8, f64, f64) = (2, 500.0, 2.0);

impl Step for Case1967Runs {
    type Params = Case1967RunsParams;
    const KIND: &'static str = "case1967_runs";
    const VERSION: u32 = 4;
    const SUMMARY: &'static str =
        "Case (1967) program of runs as a replicated Monte Carlo: η with intervals, claims S1–S9, Figs 4–14";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            "model",
            "the validated Case aircraft data and program (case1967_model.model)",
        )]
    }

    fn outputs(_: &Case1967RunsParams) -> Vec<OutputSpec> {
        let mut out = vec![
            RUNS_SUMMARY.output("η, RMS and peak statistics of every case per variant set"),
            ETA.output(
                "η per case, variable, measure and variant set: mean, 95 % interval, pooled, single-pair sd, maximum",
            ),
            CLAIMS.output(
                "the report's claims S1–S9: claim, measured value, verdict, per variant set and measure",
            ),
            UNCOUPLED_CHECK.output(
                "uncoupled Monte Carlo RMS against the exact RMS of the same finite run (and the stationary values)",
            ),
            EXTRA_LENGTH.output("the extra-length run: divergence, batch-means η, peaks"),
            FIG_4.output("time histories of a typical coupled run"),
            FIG_5.output("coupled and uncoupled roll rate, A2, L = 500 ft, ν = 2.0"),
            FIG_6.output("running mean and variance estimates of a typical run"),
        ];
        out.extend(ETA_FIGURES.iter().map(|f| {
            f.figure.output(format!(
                "η_β, η_φ, η_r against ν, Aircraft {}, L = {} ft",
                f.aircraft, f.scale_ft
            ))
        }));
        out.push(FIG_13.output("RMS α against ν with L as parameter, both aircraft"));
        out.push(FIG_14.output("η(ρ)/η(0) against the gust correlation ρ"));
        out
    }

    fn run(p: &Case1967RunsParams, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs> {
        let artifact: Case1967ModelArtifact = inputs.value("model")?;
        let data = &artifact.data;
        check_params(p)?;
        let program = program_of_runs(data);
        let extra_case = program.extra_length.first().ok_or_else(|| {
            anyhow::anyhow!(
                "{}: the program of runs has no extra-length row (expected one, Case's one-hour run)",
                artifact.source
            )
        })?;
        let configs = program_configs(p, &data.variants);
        let results = run_programs(data, &program, &configs, ctx)
            .map_err(|e| anyhow::anyhow!("{}: program of runs: {e}", artifact.source))?;
        let extra = configs
            .par_iter()
            .map(|config| run_extra_length(data, extra_case, config, p.extra_length_batch_s))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| anyhow::anyhow!("{}: extra-length run: {e}", artifact.source))?;

        let note = provenance(&artifact, p);
        let mut out = Outputs::new();
        out.table(ETA, eta_table(&results, &note));
        out.table(CLAIMS, claims_table(&results, &extra, &note));
        out.table(
            UNCOUPLED_CHECK,
            uncoupled_check_table(data, &results, &note)?,
        );
        out.table(EXTRA_LENGTH, extra_length_table(&results, &extra, &note));
        figures(&mut out, data, &program, &results[0], p)?;
        out.value(RUNS_SUMMARY, &runs_summary(p, data, &results, &extra))?;
        Ok(out)
    }
}

/// The parameters the replicated program needs: a p̂_g level and at least
/// two pairs per case.
fn check_params(p: &Case1967RunsParams) -> anyhow::Result<()> {
    anyhow::ensure!(
        !p.pg_levels.is_empty(),
        "param `pg_levels`: expected at least one p̂_g level"
    );
    anyhow::ensure!(
        p.replicates >= 2 && p.comparison_replicates >= 2,
        "params `replicates`, `comparison_replicates`: expected at least 2 pairs per case for an interval, got {} and {}",
        p.replicates,
        p.comparison_replicates
    );
    Ok(())
}

/// One program configuration per p̂_g level: the first with `replicates`
/// pairs per case, the others with `comparison_replicates`.
pub(crate) fn program_configs(p: &Case1967RunsParams, data: &VariantSet) -> Vec<ProgramConfig> {
    p.pg_levels
        .iter()
        .enumerate()
        .map(|(i, &pg_level)| ProgramConfig {
            replicates: if i == 0 {
                p.replicates
            } else {
                p.comparison_replicates
            },
            base_seed: p.seed,
            variants: variants(p, data, pg_level),
            simulation: SimulationConfig::default(),
        })
        .collect()
}

/// The program of runs under every configuration, counting gust samples as
/// the step's progress.
fn run_programs(
    data: &CaseData,
    program: &Program,
    configs: &[ProgramConfig],
    ctx: &StepContext,
) -> Result<Vec<ProgramResult>, mavpc_case1967::Case1967Error> {
    ctx.set_work(
        configs
            .iter()
            .map(|c| program_samples(&program.cases, c.replicates))
            .sum(),
        "gust samples",
    );
    configs
        .iter()
        .map(|config| run_program_with_progress(data, &program.cases, config, &|| ctx.advance(1)))
        .collect()
}

/// The `summary` artifact: the readings of every variant set and its cases'
/// statistics.
fn runs_summary(
    p: &Case1967RunsParams,
    data: &CaseData,
    results: &[ProgramResult],
    extra: &[ExtraLengthResult],
) -> Case1967RunsSummary {
    Case1967RunsSummary {
        equation: "Case (1967) Eq 2.7, program of runs (Sec 4.1)".into(),
        conventions: results
            .iter()
            .map(|r| {
                format!(
                    "readings {} ({} pairs per case; `mavpc steps case1967_runs` lists the alternatives)",
                    r.variants_label,
                    r.replicates
                )
            })
            .chain(std::iter::once(format!(
                "figure measure = {} (`measure`; the η table gives both)",
                serde_name(&p.measure)
            )))
            .collect(),
        seed: p.seed,
        run_length_s: data.program.run_length_s.value,
        variant_sets: results
            .iter()
            .zip(extra)
            .map(|(r, e)| summarise(r, e))
            .collect(),
    }
}

/// The data file's readings with the parameters' overrides and `pg_level`.
fn variants(p: &Case1967RunsParams, data: &VariantSet, pg_level: PgLevel) -> VariantSet {
    VariantSet {
        pg_level,
        time_unit: p.time_unit.unwrap_or(data.time_unit),
        clar_reading: p.clar_reading.unwrap_or(data.clar_reading),
        cmadot_on_gust: p.cmadot_on_gust.unwrap_or(data.cmadot_on_gust),
        beta0_side_force_trim: p
            .beta0_side_force_trim
            .unwrap_or(data.beta0_side_force_trim),
    }
}

fn provenance(artifact: &Case1967ModelArtifact, p: &Case1967RunsParams) -> String {
    format!(
        "Simulated from {} (Case 1967 rebuilt from a poor OCR): independent coupled/uncoupled pairs of {} s per case ({} for the first variant set, {} for the others), ChaCha8 base seed {}, gust samples common to all cases of an aircraft and scale and to all variant sets. Case ran one pair per case.",
        artifact.source,
        artifact.data.program.run_length_s.value,
        p.replicates,
        p.comparison_replicates,
        p.seed
    )
}

fn summarise(r: &ProgramResult, e: &ExtraLengthResult) -> VariantSetSummary {
    VariantSetSummary {
        variants: r.variants,
        label: r.variants_label.clone(),
        replicates: r.replicates,
        cases: r
            .cases
            .iter()
            .map(|c| CaseStatistics {
                case: c.case.clone(),
                summary: c.summary.clone(),
            })
            .collect(),
        extra_length: ExtraLengthSummary {
            case_id: e.case.id.clone(),
            duration_s: e.pair.duration_s,
            batch_length_s: e.batch_length_s,
            coupled_diverged: e.pair.coupled.divergence.is_some(),
            uncoupled_diverged: e.pair.uncoupled.divergence.is_some(),
            batch_eta: e.batch_eta.clone(),
            coupled_peak_deviation: e.pair.coupled.peak_deviation.clone(),
            coupled_max_abs_running_mean: e.pair.coupled.max_abs_circuit_mean.clone(),
        },
    }
}

const MEASURES: [Measure; 2] = [Measure::Circuit, Measure::Stationary];

/// `yes` or `no`, as the tables print a flag.
fn yes_no(flag: bool) -> String {
    (if flag { "yes" } else { "no" }).into()
}

/// The η row of one case, variable and measure of variant set `r`.
fn eta_row(r: &ProgramResult, c: &CaseResult, v: Variable, measure: Measure) -> EtaRow {
    let k = &c.case;
    let e = c.summary.eta(measure).get(v);
    EtaRow {
        variants: r.variants_label.clone(),
        case_id: k.id.clone(),
        aircraft: k.aircraft.into(),
        scale_ft: k.scale_ft,
        nu: k.condition.frequency_ratio_nu,
        rho: k.correlation_rho,
        roll_stiffness_clphi: k.condition.roll_stiffness_clphi,
        equilibrium_sideslip_rad: k.condition.equilibrium_sideslip_rad,
        nu_from_text_reading: yes_no(k.from_text_reading),
        variable: v.name().into(),
        measure,
        pairs: c.summary.n_pairs,
        diverged_coupled: c.summary.n_diverged_coupled,
        eta_mean: e.per_pair.mean,
        eta_ci95_low: e.per_pair.lower(),
        eta_ci95_high: e.per_pair.upper(),
        eta_pooled: e.pooled,
        eta_single_pair_sd: e.per_pair.sd,
        eta_max: e.per_pair.max,
        peak_ratio_mean: c.summary.peak_ratio.get(v).mean,
    }
}

/// Every case's η: one row per variant set, case, variable and measure.
fn eta_table(results: &[ProgramResult], note: &str) -> Table {
    let mut rows = Vec::new();
    for r in results {
        for c in &r.cases {
            for v in Variable::LATERAL_ETA {
                rows.extend(MEASURES.map(|measure| eta_row(r, c, v, measure)));
            }
        }
    }
    ETA.table(
        "Case (1967) coupling ratio η = σ_coupled/σ_uncoupled per case: mean over pairs with its 95 % t-interval, pooled √(Σσ_c²/Σσ_u²), single-pair sd and maximum",
        &rows,
    )
    .with_precision("eta_mean", Precision::Decimals(4))
    .with_precision("eta_ci95_low", Precision::Decimals(4))
    .with_precision("eta_ci95_high", Precision::Decimals(4))
    .with_precision("eta_pooled", Precision::Decimals(4))
    .with_precision("eta_single_pair_sd", Precision::Decimals(4))
    .with_precision("eta_max", Precision::Decimals(4))
    .with_precision("peak_ratio_mean", Precision::Decimals(3))
    .note(note)
    .note("Measures: `circuit` is Case's Appendix D variance about the 100 s running mean read at the end of the run; `stationary` the plain standard deviation after a 100 s burn-in. Pairs with a divergent arm are excluded from η (none diverged unless `diverged_coupled` > 0).")
    .note("peak_ratio_mean: mean over pairs of the coupled over the uncoupled peak |deviation| after the burn-in (Case discusses peaks besides RMS values).")
}

fn claims_table(results: &[ProgramResult], extra: &[ExtraLengthResult], note: &str) -> Table {
    let mut rows = Vec::new();
    for (r, e) in results.iter().zip(extra) {
        for measure in MEASURES {
            rows.extend(evaluate_claims(r, Some(e), measure).into_iter().map(|row| {
                ClaimVerdictRow {
                    variants: row.variants_label,
                    measure,
                    id: row.id,
                    claim: row.claim,
                    measured: row.measured,
                    verdict: row.verdict,
                }
            }));
        }
    }
    CLAIMS.table(
        "Case (1967) claims S1–S9 against the replicated program: the claim, what was measured, and the verdict",
        &rows,
    )
    .note(note)
    .note("Judging rules: significant means outside the 95 % interval; differences within one aircraft and scale are paired (same gust samples), others Welch intervals. A trend is supported when the claimed sign is significant in at least half of the comparisons and the opposite sign in none, not supported when the opposite sign is significant more often, inconclusive otherwise. Case ran one pair per case; his single-pair values compare with the single-pair spread (eta_single_pair_sd, eta_max in case1967_eta).")
}

/// The uncoupled arms against the exact finite-run and stationary RMS, for
/// every case without correlation or equilibrium sideslip (whose uncoupled
/// arms are shared).
fn uncoupled_check_table(
    data: &CaseData,
    results: &[ProgramResult],
    note: &str,
) -> anyhow::Result<Table> {
    let mut rows = Vec::new();
    for r in results {
        for c in r.cases.iter().filter(|c| {
            c.case.correlation_rho == 0.0 && c.case.condition.equilibrium_sideslip_rad == 0.0
        }) {
            rows.extend(uncoupled_check_rows(data, r, c)?);
        }
    }
    Ok(UNCOUPLED_CHECK.table(
        "Case (1967) uncoupled runs against the exact RMS of the same finite run: Monte Carlo mean with its 95 % interval",
        &rows,
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("variants", Precision::Plain)
    .with_precision("finite_run_within_ci95", Precision::Plain)
    .with_precision("circuit_within_ci95", Precision::Plain)
    .note(note)
    .note("Model units (rad; p̂ = p t*, r̂ = r t*). mc_rms_about_equilibrium: √ of the mean over pairs of the mean square about equilibrium after the burn-in; mc_circuit_rms: √ of the mean over pairs of Case's circuit variance at the end of the run; intervals: √ of the 95 % t-interval of the mean square. α is the coupled arm's (the short period has no lateral terms).")
    .note(format!(
        "exact_finite_run_*: the expectation of the same measurement on the same run — aircraft at rest at t = 0, gust filters stationary, circuits from zero — from the Lyapunov differential equation of the uncoupled model with its gust filters and running means, over the run ({} s, burn-in {} s). exact_stationary_*: the stationary Lyapunov values, which a run from rest does not reach when a mode is slow against the run (Aircraft 1's spiral, ≈ 360 s).",
        data.program.run_length_s.value,
        SimulationConfig::default().burn_in_s
    )))
}

/// `yes` when `x` lies in `interval`.
fn within(x: f64, interval: (f64, f64)) -> String {
    yes_no(interval.0 <= x && x <= interval.1)
}

/// The uncoupled check of case `c` of variant set `r`, one row per variable.
fn uncoupled_check_rows(
    data: &CaseData,
    r: &ProgramResult,
    c: &CaseResult,
) -> anyhow::Result<Vec<UncoupledCheckRow>> {
    let aircraft = data.aircraft(c.case.aircraft)?;
    let reference = ReferenceCase {
        scale_ft: c.case.scale_ft,
        condition: c.case.condition,
        correlation_rho: 0.0,
    };
    let window = RunWindow {
        duration_s: r.run_length_s,
        burn_in_s: SimulationConfig::default().burn_in_s,
    };
    let exact = uncoupled_rms(aircraft, &data.program, &reference, &r.variants)?;
    let finite = finite_run_rms(aircraft, &data.program, &reference, &r.variants, &window)?;
    // √ of the mean over pairs of a mean square, and of its interval.
    let rms_interval = |v: Variable, rms: fn(&ArmOutcome) -> &ResponseSet<f64>| {
        let m = MeanInterval::of(
            &c.pairs
                .iter()
                .map(|p| rms(arm(p, v)).get(v).powi(2))
                .collect::<Vec<_>>(),
        );
        (m.mean.sqrt(), (m.lower().max(0.0).sqrt(), m.upper().sqrt()))
    };
    Ok(Variable::ALL
        .iter()
        .map(|&v| {
            let (mc, ci) = rms_interval(v, |a| &a.rms_about_equilibrium);
            let (circuit, circuit_ci) = rms_interval(v, |a| &a.circuit_rms);
            let (run, run_circuit) = (*finite.after_burn_in.get(v), *finite.circuit_at_end.get(v));
            UncoupledCheckRow {
                variants: r.variants_label.clone(),
                case_id: c.case.id.clone(),
                variable: v.name().into(),
                mc_rms_about_equilibrium: mc,
                mc_ci95_low: ci.0,
                mc_ci95_high: ci.1,
                exact_finite_run_rms: run,
                finite_run_within_ci95: within(run, ci),
                exact_stationary_rms: *exact.stationary.get(v),
                mc_circuit_rms: circuit,
                mc_circuit_ci95_low: circuit_ci.0,
                mc_circuit_ci95_high: circuit_ci.1,
                exact_finite_run_circuit_rms: run_circuit,
                circuit_within_ci95: within(run_circuit, circuit_ci),
                exact_stationary_circuit_rms: *exact.about_running_mean.get(v),
            }
        })
        .collect())
}

/// The arm that carries variable `v` of a pair: the uncoupled one, except α,
/// which the coupled arm integrates (it does not depend on κ).
fn arm(pair: &PairOutcome, v: Variable) -> &ArmOutcome {
    if v == Variable::Alpha {
        &pair.coupled
    } else {
        &pair.uncoupled
    }
}

fn extra_length_table(results: &[ProgramResult], extra: &[ExtraLengthResult], note: &str) -> Table {
    let mut rows = Vec::new();
    for (r, e) in results.iter().zip(extra) {
        rows.extend(Variable::LATERAL_ETA.map(|v| {
            let b = e.batch_eta.get(v);
            ExtraLengthRow {
                variants: r.variants_label.clone(),
                case_id: e.case.id.clone(),
                duration_s: e.pair.duration_s,
                batch_length_s: e.batch_length_s,
                batches: b.n,
                coupled_diverged: yes_no(e.pair.coupled.divergence.is_some()),
                variable: v.name().into(),
                batch_eta_mean: b.mean,
                batch_eta_ci95_half_width: b.half_width_95,
                coupled_peak_deviation: *e.pair.coupled.peak_deviation.get(v),
                coupled_max_abs_running_mean: *e.pair.coupled.max_abs_circuit_mean.get(v),
            }
        }));
    }
    EXTRA_LENGTH.table(
        "Case (1967) extra-length run (critical case): divergence, η from batch means, coupled peaks",
        &rows,
    )
    .with_precision("batch_eta_mean", Precision::Decimals(4))
    .with_precision("batch_eta_ci95_half_width", Precision::Decimals(4))
    .with_precision("coupled_peak_deviation", Precision::Significant(3))
    .with_precision("coupled_max_abs_running_mean", Precision::Significant(3))
    .note(note)
    .note("Model units (rad; r̂ = r t*). Batch means: η per non-overlapping batch after the burn-in, mean and t-interval over batches.")
}

fn symbol(v: Variable) -> &'static str {
    match v {
        Variable::Alpha => "α",
        Variable::Beta => "β",
        Variable::Phi => "φ",
        Variable::YawRate => "r",
        Variable::RollRate => "p",
    }
}

/// Mean ± 95 % error bars at the given abscissae.
fn interval_bars(label: &str, bars: impl IntoIterator<Item = (f64, MeanInterval)>) -> Series {
    Series::new(
        label,
        SeriesKind::ErrorBars {
            points: bars
                .into_iter()
                .map(|(x, m)| [x, m.mean, m.lower(), m.upper()])
                .collect(),
        },
    )
}

/// Mean ± 95 % error bars of η points against ν.
fn error_bars(label: &str, points: &[EtaPoint]) -> Series {
    interval_bars(label, points.iter().map(|q| (q.nu, q.eta)))
}

/// One panel of Figs 7–12: η of one variable against ν.
fn eta_panel(s: &EtaSeries, range: [f64; 2]) -> Panel {
    let nu: Vec<f64> = s.points.iter().map(|q| q.nu).collect();
    let mean: Vec<f64> = s.points.iter().map(|q| q.eta.mean).collect();
    let spread = |sign: f64| -> Vec<f64> {
        s.points
            .iter()
            .map(|q| q.eta.mean + sign * q.eta.sd)
            .collect()
    };
    let v = symbol(s.variable);
    let mut panel = Panel::new(
        format!(
            "η_{v} (uncoupled σ_{v} = {} {})",
            format_significant(s.uncoupled_rms_physical, 3),
            s.uncoupled_rms_unit
        ),
        "ν = (k1)_SP/(k1)_DR",
        format!("η_{v} (–)"),
    )
    .y_range(range[0], range[1])
    .legend(Legend::UpperLeft)
    .with(Series::band("single pair ± 1 sd", &nu, &spread(-1.0), &spread(1.0)).color(7))
    .with(Series::line("mean over pairs", &nu, &mean).color(0))
    .with(error_bars("95 % interval", &s.points).color(0))
    .with(
        Series::new("", SeriesKind::HLine { y: 1.0 })
            .color(7)
            .dotted(),
    );
    let extras = [
        ("C_lφ = −0.05", &s.roll_stiffness_points, 3, Marker::Square),
        (
            "β_0 = 0.1 rad",
            &s.equilibrium_sideslip_points,
            1,
            Marker::Triangle,
        ),
    ];
    for (label, points, color, marker) in extras {
        if points.is_empty() {
            continue;
        }
        let x: Vec<f64> = points.iter().map(|q| q.nu).collect();
        let y: Vec<f64> = points.iter().map(|q| q.eta.mean).collect();
        panel.push(Series::markers(label, &x, &y, marker).color(color));
        panel.push(error_bars("", points).color(color));
    }
    panel
}

fn case_at(
    program: &Program,
    (aircraft, scale_ft, nu): (u8, f64, f64),
) -> anyhow::Result<&RunCase> {
    program
        .cases
        .iter()
        .find(|c| {
            c.aircraft == aircraft
                && c.scale_ft == scale_ft
                && c.condition.frequency_ratio_nu == nu
                && c.is_unstabilised()
                && c.correlation_rho == 0.0
        })
        .ok_or_else(|| {
            anyhow::anyhow!(
                "the program of runs has no unstabilised case of Aircraft {aircraft} at L = {scale_ft} ft, ν = {nu}"
            )
        })
}

/// The time histories of `case` on the history replicate, thinned to about
/// `history_points` points.
fn history(
    data: &CaseData,
    simulation: &Simulation,
    case: &RunCase,
    p: &Case1967RunsParams,
) -> anyhow::Result<TimeHistory> {
    let aircraft = data.aircraft(case.aircraft)?;
    let t_star = simulation.variants.time_unit_s(aircraft);
    let step = 2.0
        * simulation
            .config
            .gust_step_asec(aircraft.break_frequency_k0(case.scale_ft));
    let duration = data.program.run_length_s.value;
    let steps = duration / t_star / step;
    let every = (steps / p.history_points.max(1) as f64).ceil().max(1.0) as usize;
    Ok(time_history(
        simulation,
        case,
        p.history_replicate,
        duration,
        every,
    )?)
}

/// A single-panel figure at the width of two panels, for long time axes and
/// footnotes.
fn wide(mut figure: Figure) -> Figure {
    figure.width_px = 1000;
    figure.height_px = 480;
    figure
}

fn scaled(values: &[f64], factor: f64) -> Vec<f64> {
    values.iter().map(|x| x * factor).collect()
}

/// Figs 4–14 of the first variant set.
fn figures(
    out: &mut Outputs,
    data: &CaseData,
    program: &Program,
    primary: &ProgramResult,
    p: &Case1967RunsParams,
) -> anyhow::Result<()> {
    let base_note = format!(
        "Simulated, rebuilt Case (1967) data: {} pairs × {} s per case, seed {}; model variants as listed in REPORT.md and the manifest",
        primary.replicates, data.program.run_length_s.value, p.seed
    );
    let footnote = format!("{base_note}; η: {}.", serde_name(&p.measure));
    eta_figures(out, data, primary, p, &footnote)?;
    out.figure(
        FIG_13,
        figure_13(data, primary)?.with_footnote(format!("{base_note}.")),
    );
    out.figure(
        FIG_14,
        wide(figure_14(primary, p.measure).with_footnote(footnote)),
    );
    history_figures(out, data, program, primary, p)
}

/// Figs 7–12: η_β, η_φ, η_r against ν per aircraft and scale.
fn eta_figures(
    out: &mut Outputs,
    data: &CaseData,
    primary: &ProgramResult,
    p: &Case1967RunsParams,
    footnote: &str,
) -> anyhow::Result<()> {
    let series = eta_versus_nu(data, primary, p.measure)?;
    for EtaFigure {
        figure,
        number: n,
        aircraft,
        scale_ft: scale,
    } in ETA_FIGURES
    {
        let of: Vec<&EtaSeries> = series
            .iter()
            .filter(|s| s.aircraft == aircraft && s.scale_ft == scale)
            .collect();
        anyhow::ensure!(
            of.len() == Variable::LATERAL_ETA.len(),
            "Fig {n}: the program of runs has no unstabilised cases of Aircraft {aircraft} at L = {scale} ft"
        );
        out.figure(
            figure,
            Figure::grid(
                format!(
                    "Case (1967) Fig {n}: comparison of coupled and uncoupled response, Aircraft {aircraft}, L = {scale} ft — η = σ_coupled/σ_uncoupled against ν, mean over {} pairs with its 95 % interval and the single-pair spread",
                    primary.replicates
                ),
                3,
                of.iter().map(|s| eta_panel(s, p.eta_axis)).collect(),
            )
            .with_footnote(footnote),
        );
    }
    Ok(())
}

/// Fig 13: RMS α against ν with L as parameter, exact lines and simulated bars.
fn figure_13(data: &CaseData, primary: &ProgramResult) -> anyhow::Result<Figure> {
    let series = sigma_alpha_versus_nu(data, primary)?;
    let panels = [1u8, 2]
        .map(|aircraft| {
            let mut panel = Panel::new(
                format!("Aircraft {aircraft}"),
                "ν = (k1)_SP/(k1)_DR",
                "RMS α (rad)",
            )
            .legend(Legend::LowerRight);
            for (i, s) in series.iter().filter(|s| s.aircraft == aircraft).enumerate() {
                let nu: Vec<f64> = s.points.iter().map(|q| q.nu).collect();
                let exact: Vec<f64> = s.points.iter().map(|q| q.exact).collect();
                panel.push(Series::line(format!("L = {} ft", s.scale_ft), &nu, &exact).color(i));
                panel.push(
                    interval_bars("", s.points.iter().map(|q| (q.nu, q.monte_carlo))).color(i),
                );
            }
            panel
        })
        .into();
    Ok(Figure::grid(
        "Case (1967) Fig 13: RMS α against ν with the scale L as parameter (stationary) — lines exact (Lyapunov), bars simulated mean ± 95 %",
        2,
        panels,
    ))
}

/// Fig 14: η(ρ)/η(0) against the gust correlation ρ, A2, L = 500 ft, ν = 2.0.
fn figure_14(primary: &ProgramResult, measure: Measure) -> Figure {
    let mut panel = Panel::new(
        "Aircraft 2, L = 500 ft, ν = 2.0",
        "correlation coefficient ρ (–)",
        "η(ρ)/η(0)",
    )
    .legend(Legend::UpperLeft)
    .with(
        Series::new("", SeriesKind::HLine { y: 1.0 })
            .color(7)
            .dotted(),
    );
    for (i, s) in eta_ratio_versus_correlation(primary, measure)
        .iter()
        .enumerate()
    {
        // Offset in ρ so that the three variables' bars do not hide each other.
        let offset = 0.012 * (i as f64 - 1.0);
        let rho: Vec<f64> = s.points.iter().map(|q| q.rho + offset).collect();
        let mean: Vec<f64> = s.points.iter().map(|q| q.ratio.mean).collect();
        let v = symbol(s.variable);
        panel.push(Series::line(format!("η_{v}"), &rho, &mean).color(i));
        panel.push(interval_bars("", s.points.iter().map(|q| (q.rho + offset, q.ratio))).color(i));
    }
    Figure::single(
        "Case (1967) Fig 14: effect of α_g/β_g correlation — η(ρ)/η(0) per pair (same gust noise), mean with its 95 % interval (points offset in ρ for legibility)",
        panel,
    )
}

/// Figs 4–6: time histories of the typical run and the roll-rate run on the
/// history replicate.
fn history_figures(
    out: &mut Outputs,
    data: &CaseData,
    program: &Program,
    primary: &ProgramResult,
    p: &Case1967RunsParams,
) -> anyhow::Result<()> {
    let simulation = Simulation {
        data,
        variants: primary.variants,
        config: SimulationConfig::default(),
        base_seed: p.seed,
    };
    let typical = case_at(program, TYPICAL_RUN)?;
    let typical_history = history(data, &simulation, typical, p)?;
    let t_star = primary
        .variants
        .time_unit_s(data.aircraft(typical.aircraft)?);
    let history_note = format!(
        "Simulated from the rebuilt Case (1967) data: replicate {}, seed {}; model variants as listed in REPORT.md and the manifest.",
        p.history_replicate, p.seed
    );
    out.figure(
        FIG_4,
        figure_4(typical, &typical_history, t_star).with_footnote(history_note.clone()),
    );
    let roll_case = case_at(program, ROLL_RATE_RUN)?;
    let roll = history(data, &simulation, roll_case, p)?;
    out.figure(
        FIG_5,
        wide(figure_5(roll_case, &roll, t_star).with_footnote(history_note.clone())),
    );
    out.figure(
        FIG_6,
        figure_6(data, typical, &typical_history, t_star).with_footnote(history_note),
    );
    Ok(())
}

/// Fig 4: α, β, φ and r of the typical coupled run, with the gusts α_g, β_g.
fn figure_4(typical: &RunCase, history: &TimeHistory, t_star: f64) -> Figure {
    let t = &history.time_s;
    let gusts = [
        (Variable::Alpha, Some(("α_g", &history.alpha_g))),
        (Variable::Beta, Some(("β_g", &history.beta_g))),
        (Variable::Phi, None),
        (Variable::YawRate, None),
    ];
    let panels = gusts
        .iter()
        .map(|(v, gust)| {
            let (unit, factor) = physical(*v, t_star);
            let mut panel = Panel::new(symbol(*v), "time (s)", format!("{} ({unit})", symbol(*v)))
                .legend(Legend::UpperRight)
                .with(
                    Series::line(
                        "coupled",
                        t,
                        &scaled(history.coupled.response.get(*v), factor),
                    )
                    .color(0),
                );
            if let Some((name, g)) = gust {
                panel.push(Series::line(*name, t, &scaled(g, factor)).color(7).dotted());
            }
            panel
        })
        .collect();
    Figure::grid(
        format!(
            "Case (1967) Fig 4: recorded time histories of a typical run ({}, coupled), deviations from equilibrium",
            run_description(typical)
        ),
        2,
        panels,
    )
}

/// Fig 5: coupled against uncoupled roll rate of the roll-rate run.
fn figure_5(roll_case: &RunCase, roll: &TimeHistory, t_star: f64) -> Figure {
    let (unit, factor) = physical(Variable::RollRate, t_star);
    Figure::single(
        format!(
            "Case (1967) Fig 5: comparison of coupled and uncoupled roll-rate response ({})",
            run_description(roll_case)
        ),
        Panel::new(
            "Aircraft 2, L = 500 ft, ν = 2.0",
            "time (s)",
            format!("p ({unit})"),
        )
        .with(
            Series::line(
                "uncoupled",
                &roll.time_s,
                &scaled(&roll.uncoupled.response.roll_rate_p, factor),
            )
            .color(7),
        )
        .with(
            Series::line(
                "coupled",
                &roll.time_s,
                &scaled(&roll.coupled.response.roll_rate_p, factor),
            )
            .color(0),
        ),
    )
}

/// Fig 6: the Appendix D running mean and √variance of β, φ and r of the
/// typical run, coupled and uncoupled.
fn figure_6(data: &CaseData, typical: &RunCase, history: &TimeHistory, t_star: f64) -> Figure {
    let t = &history.time_s;
    let mut panels = Vec::new();
    // Case records the mean and variance of α, β, φ and r (Sec 3).
    for v in [
        Variable::Alpha,
        Variable::Beta,
        Variable::Phi,
        Variable::YawRate,
    ] {
        let (unit, factor) = physical(v, t_star);
        let s = symbol(v);
        let arms = [
            ("coupled", &history.coupled, 0),
            ("uncoupled", &history.uncoupled, 7),
        ];
        let mut mean = Panel::new(
            format!("running mean of {s}"),
            "time (s)",
            format!("mean {s} ({unit})"),
        );
        let mut rms = Panel::new(
            format!("√ running variance of {s} about the mean"),
            "time (s)",
            format!("√variance of {s} ({unit})"),
        )
        .legend(Legend::LowerRight);
        for (name, arm, color) in arms {
            mean.push(Series::line(name, t, &scaled(arm.running_mean.get(v), factor)).color(color));
            let root: Vec<f64> = arm
                .running_variance
                .get(v)
                .iter()
                .map(|x| x.max(0.0).sqrt() * factor)
                .collect();
            rms.push(Series::line(name, t, &root).color(color));
        }
        panels.push(mean);
        panels.push(rms);
    }
    Figure::grid(
        format!(
            "Case (1967) Fig 6: time histories of the mean and variance estimates (Appendix D circuit, T = {} s), {}",
            data.program.averaging_time_s.value,
            run_description(typical)
        ),
        2,
        panels,
    )
}
