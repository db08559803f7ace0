//! Case (1967) and the GenMAV turbulence Monte Carlo through the pipeline:
//! the published tables carry the verified reference values, the replicated
//! program is deterministic whatever the thread count, its uncoupled runs
//! agree with the exact RMS, and the GenMAV Monte Carlo agrees with the PC
//! moments (run on a test-only Eq 6-40 fixture standing in for the Chapter 6
//! `linearize` step).

mod common;

use common::repo;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    ArtifactName, Engine, FigureId, InputSpec, Inputs, OutputSpec, Outputs, Pipeline, Registry,
    RunOptions, RunSummary, SilentReporter, Step, StepContext,
};
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Signal};
use mavpc_steps_case1967::case1967_model::{
    FIG_1, FIG_2, FILTER_RMS, LATERAL_QUARTIC, LATERAL_ROOTS, SIGMA_ALPHA, TABLE_2, TABLE_3,
    TABLE_4, UNCOUPLED_RMS,
};
use mavpc_steps_case1967::case1967_runs::{
    CLAIMS, ETA, ETA_FIGURES, EXTRA_LENGTH, FIG_13, FIG_14, FIG_4, FIG_5, FIG_6, UNCOUPLED_CHECK,
};
use std::collections::BTreeMap;
use std::path::PathBuf;

mavpc_engine::step_params! {
    /// Parameters of the Eq 6-40 fixture.
    pub struct FixtureParams {}
}

/// Test-only stand-in for the Chapter 6 `linearize` step: Eq 6-40 from the
/// unrounded reference set S4 of the Chapter 6 analysis note (appendix,
/// "Eq 6-40 constant" and "Eq 6-40 slope" columns, with the AVL q and θ
/// columns of Eq 6-36 and B of Eq 6-36).
struct Eq640Fixture;
impl Step for Eq640Fixture {
    type Params = FixtureParams;
    const KIND: &'static str = "eq_6_40_fixture";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "Eq 6-40 reference numbers (test fixture)";
    fn inputs() -> Vec<InputSpec> {
        vec![]
    }
    fn outputs(_: &FixtureParams) -> Vec<OutputSpec> {
        vec![OutputSpec::internal("model", "Eq 6-40")]
    }
    fn run(_: &FixtureParams, _: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let a0 = Matrix::from_row_slice(
            4,
            4,
            &[
                -0.0279816235,
                1.04507640,
                -2.515,
                -9.81,
                -1.21567458,
                -3.25027620,
                12.31,
                0.0,
                0.606021438,
                -15.9734398,
                -6.222,
                0.0,
                0.0,
                0.0,
                1.0,
                0.0,
            ],
        );
        let a1 = Matrix::from_row_slice(
            4,
            4,
            &[
                0.00335324733,
                -0.110712271,
                0.0,
                0.0,
                0.129242580,
                0.244813858,
                0.0,
                0.0,
                -0.0332434048,
                0.549560175,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
            ],
        );
        let model = ParametricStateSpace {
            states: vec![
                Signal::new("u", "m/s"),
                Signal::new("w", "m/s"),
                Signal::new("q", "rad/s"),
                Signal::new("theta", "rad"),
            ],
            inputs: vec![Signal::new("delta_e", "rad")],
            parameter: Signal::new("turbulence_intensity_deviation", "%"),
            parameter_reference: 3.5,
            a: vec![a0, a1],
            b: vec![Matrix::from_row_slice(4, 1, &[-0.0105, 0.1302, 3.798, 0.0])],
        };
        let mut out = Outputs::new();
        out.value(
            "model",
            &ModelArtifact {
                equation: "Eq 6-40".into(),
                data_note: "Test fixture: the Chapter 6 note's reference numbers.".into(),
                conventions: vec![],
                model,
            },
        )?;
        Ok(out)
    }
}

fn registry() -> Registry {
    let mut r = mavpc::registry();
    r.register::<Eq640Fixture>();
    r
}

/// A scratch project with the Case data file and a pipeline.
struct Project {
    dir: PathBuf,
    _scratch: tempfile::TempDir,
}

impl Project {
    fn new(tag: &str, pipeline: &str) -> Self {
        let scratch = common::scratch_dir(&format!("case-{tag}"));
        let dir = scratch.path().to_path_buf();
        std::fs::create_dir_all(dir.join("data/case1967")).unwrap();
        std::fs::copy(
            repo().join("data/case1967/aircraft.yaml"),
            dir.join("data/case1967/aircraft.yaml"),
        )
        .unwrap();
        std::fs::write(dir.join("pipeline.yaml"), pipeline).unwrap();
        Self {
            dir,
            _scratch: scratch,
        }
    }

    fn run(&self) -> RunSummary {
        let p = Pipeline::load(&self.dir.join("pipeline.yaml"), &registry()).unwrap();
        let summary = Engine::new(&p)
            .run(&RunOptions::default(), &SilentReporter)
            .unwrap();
        assert!(summary.failed().is_empty(), "{:?}", summary.outcomes);
        summary
    }

    /// `mavpc run pipeline.yaml` in a fresh process with `threads` rayon threads.
    fn run_cli(&self, threads: usize) {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_mavpc"))
            .args(["run", "pipeline.yaml"])
            .env("RAYON_NUM_THREADS", threads.to_string())
            .current_dir(&self.dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "mavpc run failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }

    fn table(&self, id: impl ArtifactName) -> Vec<BTreeMap<String, String>> {
        let id = id.artifact_name();
        let text =
            std::fs::read_to_string(self.dir.join("results/tables").join(format!("{id}.csv")))
                .unwrap_or_else(|e| panic!("table {id}: {e}"));
        read_csv(&text)
    }

    fn bytes(&self, relative: &str) -> Vec<u8> {
        std::fs::read(self.dir.join(relative)).unwrap_or_else(|e| panic!("{relative}: {e}"))
    }
}

/// Rows of a CSV table (no quoted commas in the columns read here; quoted
/// text cells are kept whole).
fn read_csv(text: &str) -> Vec<BTreeMap<String, String>> {
    let mut lines = text.lines();
    let header: Vec<String> = common::split_csv(lines.next().unwrap());
    lines
        .map(|l| header.iter().cloned().zip(common::split_csv(l)).collect())
        .collect()
}

/// The published CSV of table `id`, relative to the project.
fn table_file(id: impl ArtifactName) -> String {
    format!("results/tables/{}.csv", id.artifact_name())
}

/// The published figure `id` in format `extension`, relative to the project.
fn figure_file(id: FigureId, extension: &str) -> String {
    format!("paper_figures/{}.{extension}", id.id())
}

fn num(row: &BTreeMap<String, String>, column: &str) -> f64 {
    row[column]
        .parse()
        .unwrap_or_else(|e| panic!("{column} = {:?}: {e}", row[column]))
}

fn find<'a>(
    rows: &'a [BTreeMap<String, String>],
    keys: &[(&str, &str)],
) -> &'a BTreeMap<String, String> {
    rows.iter()
        .find(|r| keys.iter().all(|(k, v)| r[*k] == *v))
        .unwrap_or_else(|| panic!("no row with {keys:?}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

fn case_pipeline(replicates: u32, seed: u64) -> String {
    format!(
        "\
steps:
  case1967_model:
    kind: case1967_model
    inputs:
      aircraft: data/case1967/aircraft.yaml
    params:
      spectrum_points: 41
  case1967_runs:
    kind: case1967_runs
    inputs:
      model: case1967_model.model
    params:
      replicates: {replicates}
      comparison_replicates: {replicates}
      seed: {seed}
      pg_levels: [spectral, table_iv]
      history_points: 200
"
    )
}

#[test]
fn model_tables_carry_the_verified_reference_values() {
    let project = Project::new("model", &case_pipeline(2, 1));
    let p = Pipeline::load(&project.dir.join("pipeline.yaml"), &registry()).unwrap();
    let summary = Engine::new(&p)
        .run(
            &RunOptions {
                only: vec!["case1967_model".into()],
                ..Default::default()
            },
            &SilentReporter,
        )
        .unwrap();
    assert!(summary.failed().is_empty());

    // Printed A1 quartic (Appendix A): 3.35, 2.84, 7.01, 0.0513, within 0.5 % (note §5.6).
    let quartic = project.table(LATERAL_QUARTIC);
    let a1 = find(
        &quartic,
        &[("aircraft", "1"), ("roll_stiffness_clphi", "0")],
    );
    for (c, printed) in [("c1", 3.35), ("c2", 2.84), ("c3", 7.01), ("c4", 0.0513)] {
        assert!(rel(num(a1, c), printed) < 0.005, "{c}: {}", num(a1, c));
    }
    // Table II within 1.5 % of the printed values, except the A1 Dutch-roll
    // half-life, the report's own inconsistency (model 72.3 asec, note §4.3).
    let modes = project.table(TABLE_2);
    let spiral = find(&modes, &[("mode", "spiral")]);
    assert!(rel(num(spiral, "aircraft_1_asec"), 944.0) < 0.015);
    assert!(rel(num(spiral, "aircraft_2_s"), 10.6) < 0.015);
    let dr = find(&modes, &[("mode", "dutch_roll"), ("quantity", "t_half")]);
    assert!((num(dr, "aircraft_1_asec") - 72.3).abs() < 0.2);
    assert!(rel(num(dr, "aircraft_2_asec"), 60.0) < 0.015);
    // Roll stiffness merges spiral and roll (note §4.3): A2 −0.042 ± 0.038i.
    let roots = project.table(LATERAL_ROOTS);
    let merged = find(
        &roots,
        &[
            ("aircraft", "2"),
            ("roll_stiffness_clphi", "-0.05"),
            ("mode", "roll_spiral"),
        ],
    );
    assert!((num(merged, "real_rad_per_asec") + 0.042).abs() < 1e-3);
    assert!((num(merged, "imag_rad_per_asec") - 0.038).abs() < 1e-3);
    // Table III: the seven C_mα from the ν formula (note §4.4).
    let t3 = project.table(TABLE_3);
    for (a, nu, cma) in [
        ("1", "1.73", -0.0118),
        ("1", "2.76", -0.2307),
        ("2", "0.74", -0.1309),
        ("2", "2", -1.3509),
    ] {
        let row = find(&t3, &[("aircraft", a), ("nu", nu)]);
        assert!((num(row, "c_m_alpha") - cma).abs() < 1e-4, "A{a} ν {nu}");
    }
    // Filters (note §3.4–3.5): 0.985 / 12.17 / 1.564 / 6.924; exact 0.981, 1.562, 6.77.
    let filters = project.table(FILTER_RMS);
    for (q, filter, exact) in [
        ("alpha_g_variance_ratio", 0.985, Some(0.981)),
        ("alpha_g_dot_rms_per_k0_sigma", 12.17, None),
        ("phi_y_at_zero_per_k0_sigma2", 1.564, Some(1.562)),
        ("p_g_rms_per_k0_sigma", 6.924, Some(6.77)),
    ] {
        let row = find(&filters, &[("quantity", q)]);
        assert!(
            rel(num(row, "filter"), filter) < 1e-3,
            "{q}: {}",
            row["filter"]
        );
        match exact {
            Some(e) => assert!(rel(num(row, "exact"), e) < 1e-3, "{q}: {}", row["exact"]),
            None => assert_eq!(row["exact"], ""),
        }
    }
    // Table IV: σ_α̇g 0.0634 / 0.0366, the Table IV p̂_g level 0.100 / 0.076.
    let t4 = project.table(TABLE_4);
    let rate = find(&t4, &[("quantity", "sigma_alpha_g_dot")]);
    assert!((num(rate, "aircraft_1") - 0.0634).abs() < 1.5e-4);
    assert!((num(rate, "aircraft_2") - 0.0366).abs() < 1.5e-4);
    let pg = find(&t4, &[("quantity", "sigma_p_g (table_iv level)")]);
    assert!((num(pg, "aircraft_1") - 0.100).abs() < 5e-4);
    assert!((num(pg, "aircraft_2") - 0.076).abs() < 5e-4);
    // Exact uncoupled RMS (note §5.7, model units): A1 L = 500, spectral, σ_φ 0.8497 / 0.4353;
    // A2 L = 1000, C_lφ = −0.05, σ_β 0.04146 / 0.04101; A1 L = 1000, Table IV level, σ_φ 2.440 / 1.190.
    let lyapunov = project.table(UNCOUPLED_RMS);
    for (a, l, clphi, pg, v, stationary, about_mean) in [
        ("1", "500", "0", "spectral", "phi", 0.8497, 0.4353),
        ("2", "1000", "-0.05", "spectral", "beta", 0.04146, 0.04101),
        ("1", "1000", "0", "table_iv", "phi", 2.440, 1.190),
    ] {
        let row = find(
            &lyapunov,
            &[
                ("aircraft", a),
                ("scale_ft", l),
                ("roll_stiffness_clphi", clphi),
                ("pg_level", pg),
                ("variable", v),
            ],
        );
        assert!(rel(num(row, "stationary_model_units"), stationary) < 1e-3);
        assert!(rel(num(row, "about_running_mean_model_units"), about_mean) < 1e-3);
    }
    let alpha = project.table(SIGMA_ALPHA);
    let row = find(
        &alpha,
        &[("aircraft", "2"), ("scale_ft", "500"), ("nu", "2")],
    );
    assert!(rel(num(row, "sigma_alpha_rad"), 0.04599) < 1e-3);
    for f in [FIG_1, FIG_2] {
        assert!(project.dir.join(figure_file(f, "svg")).exists());
    }
}

#[test]
fn replicated_program_is_deterministic_and_complete() {
    let (replicates, seed) = (3, 11);
    let first = Project::new("runs-a", &case_pipeline(replicates, seed));
    first.run_cli(3);
    // The same seed on one thread: byte-identical η, claims and figures.
    let second = Project::new("runs-b", &case_pipeline(replicates, seed));
    second.run_cli(1);
    let files = [
        table_file(ETA),
        table_file(CLAIMS),
        table_file(UNCOUPLED_CHECK),
        table_file(EXTRA_LENGTH),
        figure_file(ETA_FIGURES[3].figure, "svg"),
        figure_file(FIG_4, "svg"),
    ];
    for f in &files {
        assert!(first.bytes(f) == second.bytes(f), "{f} differs");
    }
    // Another seed: other gust samples, other η.
    let third = Project::new("runs-c", &case_pipeline(replicates, seed + 1));
    third.run();
    assert!(first.bytes(&table_file(ETA)) != third.bytes(&table_file(ETA)));

    let eta = first.table(ETA);
    // 29 cases × (β, φ, r) × 2 measures × 2 variant sets.
    assert_eq!(eta.len(), 29 * 3 * 2 * 2);
    for row in &eta {
        assert_eq!(num(row, "pairs"), f64::from(replicates));
        assert_eq!(num(row, "diverged_coupled"), 0.0, "{row:?}");
        let (lo, mean, hi) = (
            num(row, "eta_ci95_low"),
            num(row, "eta_mean"),
            num(row, "eta_ci95_high"),
        );
        assert!(lo <= mean && mean <= hi && mean <= num(row, "eta_max"));
        assert!(mean > 0.5 && mean < 2.0, "{row:?}");
    }
    let claims = first.table(CLAIMS);
    assert_eq!(claims.len(), 10 * 2 * 2);
    let verdicts = ["supported", "not_supported", "inconclusive"];
    assert!(claims
        .iter()
        .all(|r| verdicts.contains(&r["verdict"].as_str())));
    // Every variant set names its p̂_g level.
    for label in ["pg=spectral", "pg=table_iv"] {
        assert!(eta.iter().any(|r| r["variants"].starts_with(label)));
    }
    let extra = first.table(EXTRA_LENGTH);
    assert!(extra.iter().all(|r| r["coupled_diverged"] == "no"));
    assert!(extra.iter().all(|r| num(r, "duration_s") > 3500.0));
    let eta_figures = ETA_FIGURES.map(|f| f.figure);
    for f in [FIG_4, FIG_5, FIG_6]
        .iter()
        .chain(&eta_figures)
        .chain(&[FIG_13, FIG_14])
    {
        assert!(first.dir.join(figure_file(*f, "png")).exists());
    }
}

#[test]
fn uncoupled_runs_agree_with_the_lyapunov_rms() {
    // Eight pairs per case: the Monte Carlo mean square about equilibrium
    // against the exact stationary variance. Each interval covers with ≈ 95 %
    // probability; the rows are not independent (common gust samples), so
    // the test asks for 80 % of them and for every miss to be near.
    let project = Project::new("uncoupled", &case_pipeline(8, 5));
    project.run();
    let rows = project.table(UNCOUPLED_CHECK);
    let inside = rows
        .iter()
        .filter(|r| {
            let exact = num(r, "exact_stationary_rms");
            num(r, "mc_ci95_low") <= exact && exact <= num(r, "mc_ci95_high")
        })
        .count();
    assert!(
        inside as f64 >= 0.8 * rows.len() as f64,
        "{inside} of {} inside",
        rows.len()
    );
    for r in &rows {
        assert!(
            rel(
                num(r, "mc_rms_about_equilibrium"),
                num(r, "exact_stationary_rms")
            ) < 0.5,
            "{r:?}"
        );
    }
}

fn genmav_pipeline() -> &'static str {
    "\
steps:
  linearize:
    kind: eq_6_40_fixture
  genmav_turbulence_mc:
    kind: genmav_turbulence_mc
    inputs:
      model: linearize.model
    params:
      samples: 2000
      horizon_s: 20.0
      step_s: 0.2
      table_times_s: [1.0, 5.0, 10.0, 20.0]
      averaging_times_s: [20.0, 1.0e6]
      history_averaging_time_s: 20.0
      scheduled_duration_s: 1200.0
"
}

#[test]
fn genmav_monte_carlo_agrees_with_polynomial_chaos() {
    let project = Project::new("genmav", genmav_pipeline());
    project.run();
    let summary = project.table("ch6_time_domain_mc_vs_pc_summary");
    for row in &summary {
        // Every (time, state) point after t = 0: PC mean within 2.5 Monte Carlo
        // half-widths (≈ 4.9 standard errors) and mostly inside the intervals.
        assert!(
            num(row, "worst_mean_deviation_half_widths") < 2.5,
            "{row:?}"
        );
        assert!(num(row, "pc_mean_inside_fraction") > 0.8, "{row:?}");
        // Eq 6-40 is unstable only for Ĩ > 9.6 %: ≥ 4.8σ even at σ_I = 2 %.
        assert_eq!(num(row, "unstable_samples"), 0.0);
    }
    // The σ agreement holds at σ_I = 1 %; at 2 % the order-5 expansion the
    // dissertation uses is not converged late in the run (its σ drifts from
    // the Monte Carlo's by ~20 % at 20 s; order 9 closes most of the gap), so
    // it is reported, not asserted.
    let at_1 = find(&summary, &[("intensity_sd_pct", "1")]);
    assert!(num(at_1, "pc_sd_inside_fraction") > 0.8, "{at_1:?}");
    // Negative intensities (3.5 % + Ĩ < 0): P = Φ(−3.5/σ_I): 0.023 % at 1 %, 4.0 % at 2 %.
    let at_2 = find(&summary, &[("intensity_sd_pct", "2")]);
    let expected = 2000.0 * 0.040059;
    let sd = (2000.0f64 * 0.040059 * (1.0 - 0.040059)).sqrt();
    assert!((num(at_2, "negative_intensity_samples") - expected).abs() < 4.0 * sd);

    let table = project.table("ch6_time_domain_mc_vs_pc");
    assert_eq!(table.len(), 2 * 4 * 4);
    let scheduled = project.table("ch9_scheduled_dryden");
    let frozen = find(&scheduled, &[("averaging_time_s", "1000000")]);
    for s in ["u", "w", "q", "theta"] {
        assert!(
            (num(frozen, &format!("eta_{s}")) - 1.0).abs() < 0.01,
            "{frozen:?}"
        );
    }
    // T = 20 s, τ_u = L_u/V = 20/13 s: the intensity estimate scatters as ½√(τ_u/T)
    // (within 30 %: 1200 s hold only ~60 windows).
    let short = find(&scheduled, &[("averaging_time_s", "20")]);
    let predicted = num(short, "predicted_intensity_relative_sd");
    assert!((predicted - 0.5 * (20.0f64 / 13.0 / 20.0).sqrt()).abs() < 1e-12);
    assert!(
        rel(num(short, "intensity_relative_sd"), predicted) < 0.3,
        "{short:?}"
    );
    assert!(project
        .dir
        .join("paper_figures/ch9_scheduled_dryden_histories.svg")
        .exists());
    assert!(project
        .dir
        .join("paper_figures/ch6_time_domain_mc_vs_pc_trajectories.svg")
        .exists());
}

#[test]
fn an_initial_state_of_the_wrong_size_fails_with_a_message() {
    let registry = registry();
    let kind = registry.get("genmav_turbulence_mc").unwrap();
    let docs = kind.param_docs();
    assert!(docs.iter().any(|d| d.name == "intensity_sd_pct"));
    let project = Project::new(
        "genmav-bad",
        &genmav_pipeline().replace(
            "samples: 2000",
            "samples: 50\n      initial_state: [1.0, 2.0]",
        ),
    );
    let p = Pipeline::load(&project.dir.join("pipeline.yaml"), &registry).unwrap();
    let summary = Engine::new(&p)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
    let failed = summary.failed();
    assert_eq!(failed.len(), 1, "{failed:?}");
    let message = format!("{:?}", summary.outcomes);
    assert!(message.contains("initial_state"), "{message}");
}
