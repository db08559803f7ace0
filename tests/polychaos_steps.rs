//! The Section 6.5 polynomial-chaos steps run as a pipeline on the Eq 6-40
//! fixture (a test-only `test_fixture_model` step stands in for `linearize`),
//! checked against independent computations (frozen models at the Gauss
//! nodes), the analysis notes' verified reference numbers, Monte Carlo
//! intervals, the published tables (for the as-published variant, with the
//! notes' tolerances) and byte-identical reruns.

use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    Engine, InputSpec, Inputs, OutputSpec, Outputs, Pipeline, RunOptions, SilentReporter, Step,
    StepContext,
};
use mavpc_numerics::linsys::{eigen, Complex};
use mavpc_steps_pc::pc_convergence::{COEFFICIENT_ENERGY, CONVERGENCE, MODAL_ORDER_PROFILE};
use mavpc_steps_pc::pc_expand::{ConventionIds, AS_PUBLISHED, CLEAN_SHIFT, STANDARD};
use mavpc_steps_pc::pc_monte_carlo::{PC_MONTE_CARLO, PC_MONTE_CARLO_BY_ORDER};
use mavpc_steps_pc::pc_simulate::{EXAMPLE_ENVELOPES, EXAMPLE_SIMULATION, WIDE_DISTRIBUTION_MODES};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

mavpc_engine::step_params! {
    /// Parameters of `test_fixture_model`.
    pub struct FixtureParams {}
}

/// Emits a model artifact read from a JSON file (stands in for `linearize`).
struct FixtureModel;
impl Step for FixtureModel {
    type Params = FixtureParams;
    const KIND: &'static str = "test_fixture_model";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "a model artifact from a JSON file (tests only)";
    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::file(
            "model",
            &["json"],
            "a ModelArtifact as JSON",
        )]
    }
    fn outputs(_: &FixtureParams) -> Vec<OutputSpec> {
        vec![OutputSpec::internal("model", "the model")]
    }
    fn run(_: &FixtureParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let f = inputs.file("model")?;
        let model: ModelArtifact = serde_json::from_str(f.text()?)?;
        let mut out = Outputs::new();
        out.value("model", &model)?;
        Ok(out)
    }
}

const PIPELINE: &str = "\
steps:
  linearize:
    kind: test_fixture_model
    inputs:
      model: data/eq_6_40_model.json
  pc_expand:
    kind: pc_expand
    inputs:
      model: linearize.model
  pc_convergence:
    kind: pc_convergence
    inputs:
      expansion: pc_expand.expansion
  pc_simulate:
    kind: pc_simulate
    inputs:
      expansion: pc_expand.expansion
  pc_monte_carlo:
    kind: pc_monte_carlo
    inputs:
      expansion: pc_expand.expansion
    params:
      confidence_level: 0.9999
";

fn fixture_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/eq_6_40_model.json")
}

/// A project directory with the pipeline and the fixture, run once.
fn run_project(tag: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("pc-steps-{tag}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("data")).unwrap();
    std::fs::copy(fixture_path(), dir.join("data/eq_6_40_model.json")).unwrap();
    std::fs::write(dir.join("pipeline.yaml"), PIPELINE).unwrap();
    let mut registry = mavpc::registry();
    registry.register::<FixtureModel>();
    let pipeline = Pipeline::load(&dir.join("pipeline.yaml"), &registry).unwrap();
    let summary = Engine::new(&pipeline)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
    assert!(summary.failed().is_empty(), "{:?}", summary.outcomes);
    dir
}

fn project() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| run_project("main"))
}

/// A published CSV table: header → column of cells.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(id: &str) -> Self {
        let text =
            std::fs::read_to_string(project().join(format!("results/tables/{id}.csv"))).unwrap();
        let mut lines = text
            .lines()
            .map(|l| l.split(',').map(str::to_owned).collect());
        Self {
            header: lines.next().unwrap(),
            rows: lines.collect(),
        }
    }

    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    fn num(&self, row: usize, name: &str) -> f64 {
        self.rows[row][self.col(name)].parse().unwrap()
    }

    fn text(&self, row: usize, name: &str) -> &str {
        &self.rows[row][self.col(name)]
    }

    /// Rows whose column `name` equals `value`.
    fn rows_where(&self, name: &str, value: &str) -> Vec<usize> {
        (0..self.rows.len())
            .filter(|&r| self.text(r, name) == value)
            .collect()
    }
}

fn model() -> ModelArtifact {
    serde_json::from_str(&std::fs::read_to_string(fixture_path()).unwrap()).unwrap()
}

/// Roots of He_6 = x⁶ − 15x⁴ + 45x² − 15 by bisection on y = x² (independent
/// of the Golub–Welsch code), ascending.
fn he6_roots() -> Vec<f64> {
    let cubic = |y: f64| y * y * y - 15.0 * y * y + 45.0 * y - 15.0;
    let mut positive: Vec<f64> = [(0.0, 1.0), (1.0, 5.0), (5.0, 15.0)]
        .iter()
        .map(|&(mut lo, mut hi)| {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if cubic(lo) * cubic(mid) <= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            (0.5 * (lo + hi)).sqrt()
        })
        .collect();
    let mut roots: Vec<f64> = positive.iter().rev().map(|r| -r).collect();
    roots.append(&mut positive);
    roots
}

/// The frozen model's (short period, phugoid) eigenpairs at Ĩ, Im λ > 0.
fn frozen_modes(intensity_deviation: f64) -> Vec<mavpc_numerics::linsys::Mode> {
    let mut modes: Vec<_> = eigen(&model().model.a_at(intensity_deviation))
        .unwrap()
        .into_iter()
        .filter(|m| m.eigenvalue.im > 0.0)
        .collect();
    modes.sort_by(|a, b| b.eigenvalue.norm().total_cmp(&a.eigenvalue.norm()));
    modes
}

/// |x/θ| and phase lead (deg, [−90, 270)) of u, α = w/13, q.
fn shape(v: &nalgebra::DVector<Complex>) -> [(f64, f64); 3] {
    let theta = v[3];
    [v[0], v[1] / 13.0, v[2]].map(|x| {
        let r = x / theta;
        let mut phase = r.arg().to_degrees();
        if phase < -90.0 {
            phase += 360.0;
        }
        (r.norm(), phase)
    })
}

#[test]
fn expanded_eigenvalues_are_the_frozen_eigenvalues_at_the_hermite_nodes() {
    let modes = Csv::read(STANDARD.modes.id());
    let expanded = modes.rows_where("system", "expanded");
    assert_eq!(expanded.len(), 12);
    let nodes = he6_roots();
    for (cluster, name) in ["short_period", "phugoid"].iter().enumerate() {
        let rows: Vec<usize> = expanded
            .iter()
            .copied()
            .filter(|&r| modes.text(r, "cluster") == *name)
            .collect();
        assert_eq!(rows.len(), 6);
        // Numbered by increasing effective intensity = 3.5 + the node.
        for (&r, &x) in rows.iter().zip(&nodes) {
            assert!((modes.num(r, "effective_intensity_pct") - (3.5 + x)).abs() < 1e-8);
            assert!(modes.num(r, "effective_intensity_imag_pct").abs() < 1e-8);
            let frozen = frozen_modes(x)[cluster].eigenvalue;
            let l = Complex::new(
                modes.num(r, "eigenvalue_real_per_s"),
                modes.num(r, "eigenvalue_imag_rad_s"),
            );
            assert!((l - frozen).norm() < 1e-9, "{l} vs {frozen}");
        }
    }
    // Numbered short period 1…6, phugoid 7…12.
    let numbers: Vec<f64> = expanded.iter().map(|&r| modes.num(r, "mode")).collect();
    assert_eq!(numbers, (1..=12).map(f64::from).collect::<Vec<_>>());
    // Analysis notes §5(a), computed from the printed 4-figure Eq 6-40: the
    // unrounded coefficients move them by < 0.01.
    let printed_sp = [(-4.9849, 14.8055), (-4.2508, 13.0770)];
    let printed_ph = [(-0.1775, 1.1237), (-0.0868, 0.7952)];
    for (rows, printed) in [(&expanded[..6], printed_sp), (&expanded[6..], printed_ph)] {
        for (&r, (re, im)) in [rows[0], rows[5]].iter().zip(printed) {
            assert!((modes.num(r, "eigenvalue_real_per_s") - re).abs() < 1e-2);
            assert!((modes.num(r, "eigenvalue_imag_rad_s") - im).abs() < 1e-2);
        }
    }
}

#[test]
fn mode_shape_tables_are_the_frozen_mode_shapes_at_the_nodes() {
    let nodes = he6_roots();
    for (table, cluster, phases, first_mode) in [
        (STANDARD.mode_shapes[0], 0, false, 1),
        (STANDARD.mode_shapes[1], 0, true, 1),
        (STANDARD.mode_shapes[2], 1, false, 7),
        (STANDARD.mode_shapes[3], 1, true, 7),
    ] {
        let id = table.id();
        let t = Csv::read(id);
        let suffix = if phases { "_deg" } else { "" };
        let parameterized = shape(&frozen_modes(0.0)[cluster].vector);
        let name = ["short_period", "phugoid"][cluster];
        for (row, expected) in parameterized.iter().enumerate() {
            let v = t.num(row, &format!("parameterized_{name}{suffix}"));
            let e = if phases { expected.1 } else { expected.0 };
            assert!((v - e).abs() < 1e-9 * e.abs().max(1.0), "{id}: {v} vs {e}");
        }
        for (i, &x) in nodes.iter().enumerate() {
            let s = shape(&frozen_modes(x)[cluster].vector);
            for (row, expected) in s.iter().enumerate() {
                let v = t.num(row, &format!("expanded_mode_{}{suffix}", first_mode + i));
                let e = if phases { expected.1 } else { expected.0 };
                assert!(
                    (v - e).abs() < 1e-6 * e.abs().max(1.0),
                    "{id} mode {}: {v} vs {e}",
                    first_mode + i
                );
            }
        }
    }
    // Analysis notes §5(a): the short-period mode at the node +3.324 has
    // |u| 2.389, |α| 0.9827, |q| 13.75, phases 178.7, 9.505, 108.0 (printed
    // Eq 6-40; the unrounded coefficients stay within 0.3 %).
    let (m, p) = (
        Csv::read(STANDARD.mode_shapes[0].id()),
        Csv::read(STANDARD.mode_shapes[1].id()),
    );
    for (row, (mag, phase)) in [(2.389, 178.7), (0.9827, 9.505), (13.75, 108.0)]
        .iter()
        .enumerate()
    {
        assert!((m.num(row, "expanded_mode_6") / mag - 1.0).abs() < 3e-3);
        assert!((p.num(row, "expanded_mode_6_deg") - phase).abs() < 0.3);
    }
}

#[test]
fn table_6_5_phases_are_zero_or_180_degrees_for_the_standard_expansion() {
    let t = Csv::read(STANDARD.theta_phases.id());
    assert_eq!(t.rows.len(), 6);
    for row in 0..6 {
        for col in ["mode_10_deg", "mode_11_deg"] {
            let phase = t.num(row, col);
            assert!(
                phase.abs() < 1e-6 || (phase - 180.0).abs() < 1e-6,
                "theta_{row} {col}: {phase}"
            );
        }
    }
    // θ_k/θ_0 = He_k(x)/k! at the mode's node (monic basis): mode 10 is the
    // fourth phugoid mode, node +0.6167.
    let x = he6_roots()[3];
    let he = [1.0, x, x * x - 1.0, x.powi(3) - 3.0 * x];
    let factorial = [1.0, 1.0, 2.0, 6.0];
    for k in 0..4 {
        let expected = he[k] / factorial[k];
        let magnitude = t.num(k, "mode_10_relative_magnitude");
        assert!((magnitude - expected.abs()).abs() < 1e-8, "k={k}");
    }
}

/// Published (Tables 6-1…6-4) magnitude and phase rows per mode, and the
/// implied eigenvalue λ = q_0/θ_0.
struct PublishedMode {
    magnitudes: [f64; 3],
    phases: [f64; 3],
    lambda: Complex,
}

fn published_modes(cluster: usize) -> Vec<PublishedMode> {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/published/roberts2012_ch6.yaml"),
    )
    .unwrap();
    let doc: serde_json::Value = mavpc_yaml::from_str(&text).unwrap();
    let table = |id: &str| -> Vec<Vec<f64>> {
        let entry = doc["entries"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["id"] == id)
            .unwrap();
        entry["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array().unwrap()[2..]
                    .iter()
                    .map(|c| c.as_str().unwrap().parse().unwrap())
                    .collect()
            })
            .collect()
    };
    let (m, p) = if cluster == 0 {
        (table("table_6_1"), table("table_6_2"))
    } else {
        (table("table_6_3"), table("table_6_4"))
    };
    (0..6)
        .map(|j| PublishedMode {
            magnitudes: [m[0][j], m[1][j], m[2][j]],
            phases: [p[0][j], p[1][j], p[2][j]],
            lambda: Complex::from_polar(m[2][j], p[2][j].to_radians()),
        })
        .collect()
}

/// Worst relative magnitude error, worst phase error (u, q) and α phase
/// error of our modes matched to the published ones by nearest eigenvalue.
fn deviation_from_publication(ids: &ConventionIds, cluster: usize) -> (f64, f64, f64) {
    let modes = Csv::read(ids.modes.id());
    let mags = Csv::read(ids.mode_shape(cluster, false).id());
    let phases = Csv::read(ids.mode_shape(cluster, true).id());
    let ours: Vec<(f64, Complex)> = modes
        .rows_where("system", "expanded")
        .into_iter()
        .filter(|&r| modes.text(r, "cluster") == ["short_period", "phugoid"][cluster])
        .map(|r| {
            (
                modes.num(r, "mode"),
                Complex::new(
                    modes.num(r, "eigenvalue_real_per_s"),
                    modes.num(r, "eigenvalue_imag_rad_s"),
                ),
            )
        })
        .collect();
    let (mut mag_err, mut phase_err, mut alpha_phase_err) = (0.0f64, 0.0f64, 0.0f64);
    for published in published_modes(cluster) {
        let (number, _) = ours
            .iter()
            .min_by(|a, b| {
                (a.1 - published.lambda)
                    .norm()
                    .total_cmp(&(b.1 - published.lambda).norm())
            })
            .unwrap();
        for row in 0..3 {
            let m = mags.num(row, &format!("expanded_mode_{number}"));
            let p = phases.num(row, &format!("expanded_mode_{number}_deg"));
            mag_err = mag_err.max((m / published.magnitudes[row] - 1.0).abs());
            let dp = (p - published.phases[row]).abs();
            if row == 1 {
                alpha_phase_err = alpha_phase_err.max(dp);
            } else {
                phase_err = phase_err.max(dp);
            }
        }
    }
    (mag_err, phase_err, alpha_phase_err)
}

#[test]
fn as_published_variant_meets_the_notes_tolerances_and_the_standard_does_not() {
    // Analysis notes §5(b): magnitudes 2 % (SP) and 7 % (PH), phases 2°
    // (α phugoid 5°); the best fit reaches 1.3 %, 1.5 %, 1.5°, 4.0°.
    let (sp_mag, sp_phase, sp_alpha) = deviation_from_publication(&AS_PUBLISHED, 0);
    assert!(
        sp_mag < 0.02 && sp_phase < 2.0 && sp_alpha < 2.0,
        "{sp_mag} {sp_phase} {sp_alpha}"
    );
    let (ph_mag, ph_phase, ph_alpha) = deviation_from_publication(&AS_PUBLISHED, 1);
    assert!(
        ph_mag < 0.07 && ph_phase < 2.0 && ph_alpha < 5.0,
        "{ph_mag} {ph_phase} {ph_alpha}"
    );
    // The standard expansion misses: phugoid magnitudes by tens of %.
    let (std_mag, _, std_alpha) = deviation_from_publication(&STANDARD, 1);
    assert!(std_mag > 0.3 && std_alpha > 10.0, "{std_mag} {std_alpha}");
}

#[test]
fn the_unfitted_clean_shift_reading_lies_between_the_standard_and_the_fit() {
    // Analysis notes §1 (printed Eq 6-40): the clean shift (m = 3.5, s = 1/√2)
    // misses by ≤ 1.6 % (SP magnitudes), ≤ 1.8° (SP phases), ≤ 6.9 % (PH
    // magnitudes), ≤ 0.25° (PH u, q phases) and 4.4° (PH α phase).
    let (sp_mag, sp_phase, sp_alpha) = deviation_from_publication(&CLEAN_SHIFT, 0);
    assert!(
        sp_mag < 0.017 && sp_phase < 1.9 && sp_alpha < 1.9,
        "{sp_mag} {sp_phase} {sp_alpha}"
    );
    let (ph_mag, ph_phase, ph_alpha) = deviation_from_publication(&CLEAN_SHIFT, 1);
    assert!(
        ph_mag < 0.07 && ph_phase < 0.3 && ph_alpha < 4.5,
        "{ph_mag} {ph_phase} {ph_alpha}"
    );
    // Its nodes are 3.5 + 3.5 + x/√2 at the He_6 roots x: 4.65 … 9.35 %.
    let modes = Csv::read(CLEAN_SHIFT.modes.id());
    let nodes: Vec<f64> = modes
        .rows_where("system", "expanded")
        .into_iter()
        .filter(|&r| modes.text(r, "cluster") == "short_period")
        .map(|r| modes.num(r, "effective_intensity_pct"))
        .collect();
    for (node, x) in nodes.iter().zip(he6_roots()) {
        assert!((node - (7.0 + x / 2f64.sqrt())).abs() < 1e-9, "{node} {x}");
    }
}

#[test]
fn modal_order_profile_is_the_notes_quantity_and_flat_when_orthonormal() {
    let t = Csv::read(MODAL_ORDER_PROFILE.id());
    // Analysis notes §1 (printed Eq 6-40, 3 decimals).
    let cases = [
        (
            "p5_standard_monic",
            &[0.153, 0.192, 0.160, 0.097, 0.050, 0.022][..],
        ),
        (
            "p9_standard_monic",
            &[
                0.121, 0.160, 0.154, 0.120, 0.079, 0.047, 0.023, 0.010, 0.003, 0.001,
            ][..],
        ),
        (
            "p5_as_published_best_fit_monic",
            &[0.150, 0.189, 0.158, 0.096, 0.049, 0.021][..],
        ),
    ];
    for (stem, expected) in cases {
        for (k, e) in expected.iter().enumerate() {
            let v = t.num(k, &format!("{stem}_mean_magnitude"));
            assert!((v - e).abs() < 1.5e-3, "{stem} k={k}: {v} vs {e}");
        }
    }
    for p in [5usize, 9] {
        for k in 0..=p {
            let e = t.num(k, &format!("p{p}_standard_orthonormal_mean_energy"));
            assert!((e - 1.0 / (p + 1) as f64).abs() < 1e-10);
        }
    }
}

#[test]
fn moment_errors_fall_with_the_order_and_the_variance_concentrates_in_low_orders() {
    let t = Csv::read(CONVERGENCE.id());
    let error = |row: usize| {
        t.num(row, "max_mean_error_over_peak_std")
            .max(t.num(row, "max_std_error_over_peak_std"))
    };
    // Orders 1…9 in rows 0…8: every two orders gain at least a factor 4.
    for row in [0, 2, 4, 6] {
        assert!(error(row + 2) < error(row) / 4.0, "order {}", row + 1);
    }
    assert!(error(8) < 1e-4, "{}", error(8));
    let energy = Csv::read(COEFFICIENT_ENERGY.id());
    for state in ["u", "w", "q", "theta"] {
        let col = format!("{state}_variance_share");
        let total: f64 = (0..9).map(|r| energy.num(r, &col)).sum();
        assert!((total - 1.0).abs() < 1e-12);
        assert!(energy.num(8, &col) < 1e-4 * energy.num(0, &col), "{state}");
    }
}

#[test]
fn pc_mean_and_sigma_lie_inside_the_monte_carlo_intervals() {
    let t = Csv::read(PC_MONTE_CARLO.id());
    assert_eq!(t.rows.len(), 4 * 8);
    for r in 0..t.rows.len() {
        assert_eq!(t.text(r, "pc_mean_inside_interval"), "1", "row {r}");
        assert_eq!(t.text(r, "pc_std_inside_interval"), "1", "row {r}");
    }
    let by_order = Csv::read(PC_MONTE_CARLO_BY_ORDER.id());
    // Order 5 inside everywhere at the 99.99 % level; order 1 is told apart.
    assert!(by_order.num(4, "fraction_inside_intervals") > 0.999);
    assert!(by_order.num(0, "max_std_deviation_in_half_widths") > 1.0);
    // Equal accuracy needs more Monte Carlo samples as the order rises.
    for row in 0..8 {
        assert!(
            by_order.num(row + 1, "monte_carlo_samples_for_equal_accuracy")
                > by_order.num(row, "monte_carlo_samples_for_equal_accuracy")
        );
    }
}

#[test]
fn example_simulation_reproduces_the_notes_and_the_axis_argument() {
    let t = Csv::read(EXAMPLE_SIMULATION.id());
    let standard = t.rows_where("convention", "standard");
    // Analysis notes §4(a), standard convention, printed Eq 6-40: mean and
    // 3σ of u, α, q, θ at 1 s and 10 s. The unrounded coefficients change
    // them by < 1 % of the 3σ.
    let reference = [
        (
            1.0,
            [0.6958, 0.3099, 0.04391, 0.0383, 3.411, 0.2116, 9.963, 1.823],
        ),
        (
            10.0,
            [
                -0.4760, 0.5810, -0.00830, 0.006273, -2.625, 2.700, -1.125, 4.105,
            ],
        ),
    ];
    let columns = [
        "u_mean_m_s",
        "u_three_sigma_m_s",
        "alpha_mean_deg",
        "alpha_three_sigma_deg",
        "q_mean_deg_s",
        "q_three_sigma_deg_s",
        "theta_mean_deg",
        "theta_three_sigma_deg",
    ];
    for (time, values) in reference {
        let r = *standard
            .iter()
            .find(|&&r| t.num(r, "time_s") == time)
            .unwrap();
        for pair in 0..4 {
            let scale = values[2 * pair + 1];
            for j in 0..2 {
                let v = t.num(r, columns[2 * pair + j]);
                let e = values[2 * pair + j];
                assert!(
                    (v - e).abs() < 0.05 * scale,
                    "t={time} {}: {v} vs {e}",
                    columns[2 * pair + j]
                );
            }
        }
    }
    // The axis argument: Fig 6-18's q axis (to 30 deg/s) and Fig 6-19's θ
    // axis (down to −5 deg) contain the best-fit envelopes, not the standard.
    let e = Csv::read(EXAMPLE_ENVELOPES.id());
    let row = |conv: &str, window: f64| {
        *e.rows_where("convention", conv)
            .iter()
            .find(|&&r| e.num(r, "window_s") == window)
            .unwrap()
    };
    let (s100, b100) = (row("standard", 100.0), row("as_published_best_fit", 100.0));
    let (s4, b4) = (row("standard", 4.0), row("as_published_best_fit", 4.0));
    assert!(e.num(s100, "q_max_deg_s") > 30.0 && e.num(b100, "q_max_deg_s") < 30.0);
    assert!(e.num(s4, "theta_min_deg") < -5.0 && e.num(b4, "theta_min_deg") > -5.0);
}

#[test]
fn the_wider_distribution_keeps_every_phugoid_pair_oscillatory() {
    // Analysis notes §5(a): σ = 2 % gives short-period real parts
    // −5.351…−3.881, phugoid −0.224…−0.044, no real pair.
    let t = Csv::read(WIDE_DISTRIBUTION_MODES.id());
    let expanded = t.rows_where("system", "expanded");
    let real = |cluster: &str| -> Vec<f64> {
        expanded
            .iter()
            .filter(|&&r| t.text(r, "cluster") == cluster)
            .map(|&r| t.num(r, "eigenvalue_real_per_s"))
            .collect()
    };
    let (sp, ph) = (real("short_period"), real("phugoid"));
    let range = |v: &[f64]| {
        (
            v.iter().copied().fold(f64::INFINITY, f64::min),
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    };
    let ((sp_lo, sp_hi), (ph_lo, ph_hi)) = (range(&sp), range(&ph));
    assert!((sp_lo + 5.351).abs() < 0.01 && (sp_hi + 3.881).abs() < 0.01);
    assert!((ph_lo + 0.224).abs() < 0.002 && (ph_hi + 0.044).abs() < 0.002);
    assert_eq!(ph.len(), 6);
    assert!(expanded
        .iter()
        .all(|&r| t.num(r, "eigenvalue_imag_rad_s") > 0.1));
}

/// Every published file under results/ and paper_figures/ (not the cache).
fn published(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(dir: &Path, root: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let path = e.path();
            if path
                .file_name()
                .is_some_and(|n| n == ".cache" || n == "manifest.json")
            {
                continue;
            }
            if path.is_dir() {
                walk(&path, root, out);
            } else {
                let rel = path
                    .strip_prefix(root)
                    .unwrap()
                    .to_string_lossy()
                    .into_owned();
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    for top in ["results", "paper_figures"] {
        walk(&dir.join(top), dir, &mut out);
    }
    out
}

#[test]
fn a_second_project_run_publishes_identical_bytes() {
    let first = published(project());
    let again = run_project("again");
    let second = published(&again);
    let _ = std::fs::remove_dir_all(&again);
    assert!(first.len() > 40, "{} files", first.len());
    assert_eq!(
        first.keys().collect::<Vec<_>>(),
        second.keys().collect::<Vec<_>>()
    );
    for (path, bytes) in &first {
        assert!(&second[path] == bytes, "{path} differs between runs");
    }
}
