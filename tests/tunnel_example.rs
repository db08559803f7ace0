//! The worked example `data/examples/turbulent_slopes` end to end: its data are
//! what its truth generates, byte for byte; its pipeline, run in a scratch
//! copy, recovers the true terms and coefficients, derives the moment trim of
//! the true surfaces, and publishes an Eq 6-38 equal to the ratio rule of
//! Eq 6-37 applied to finite-difference derivatives of the true surfaces; a
//! second design runs through `pc_expand`; designs that cannot support the
//! full quadratic are refused, each with its own message.
//!
//! The example's noise is seeded and orthogonal to the full quadratic model:
//! the fit returns the truth up to the ten significant digits of the file.

mod common;

use common::{repo, split_csv};
use mavpc_aero::avl::parse_avl_model;
use mavpc_engine::{Engine, Outcome, Pipeline, RunOptions, RunSummary, SilentReporter};
use mavpc_reconstruct::example::{generate_example, ExampleTruth};
use std::collections::BTreeMap;
use std::path::PathBuf;

const EXAMPLE: &str = "data/examples/turbulent_slopes";

fn shipped_truth() -> ExampleTruth {
    let path = repo().join(EXAMPLE).join("truth.yaml");
    ExampleTruth::parse(&std::fs::read_to_string(&path).unwrap(), "truth.yaml").unwrap()
}

/// A scratch project holding the example directory (its data generated from
/// `truth`, its pipeline as shipped or as given) and the AVL model it uses.
struct Project {
    _dir: tempfile::TempDir,
    example: PathBuf,
}

impl Project {
    fn new(truth: &ExampleTruth, pipeline: Option<&str>) -> Self {
        let dir = tempfile::tempdir().unwrap();
        let example = dir.path().join(EXAMPLE);
        std::fs::create_dir_all(&example).unwrap();
        std::fs::create_dir_all(dir.path().join("data/avl")).unwrap();
        std::fs::copy(
            repo().join("data/avl/genmav.yaml"),
            dir.path().join("data/avl/genmav.yaml"),
        )
        .unwrap();
        let data = generate_example(truth, "truth.yaml").unwrap();
        std::fs::write(example.join(&data.file_name), &data.csv).unwrap();
        let shipped = std::fs::read_to_string(repo().join(EXAMPLE).join("pipeline.yaml")).unwrap();
        std::fs::write(example.join("pipeline.yaml"), pipeline.unwrap_or(&shipped)).unwrap();
        Self { _dir: dir, example }
    }

    fn run(&self) -> RunSummary {
        let p = Pipeline::load(&self.example.join("pipeline.yaml"), &mavpc::registry()).unwrap();
        Engine::new(&p)
            .run(&RunOptions::default(), &SilentReporter)
            .unwrap()
    }

    /// Rewrites every run of the data file by `edit` (its cells, by column
    /// name), dropping those for which it returns `None`.
    fn edit_runs(&self, edit: &RunEdit) {
        let path = self.example.join("dynamic_reef_sweep.csv");
        let text = std::fs::read_to_string(&path).unwrap();
        let header_line = text.lines().find(|l| l.starts_with("run_id")).unwrap();
        let header = split_csv(header_line);
        let mut out = String::new();
        for line in text.lines() {
            if !line.starts_with("sweep-") {
                out.push_str(&format!("{line}\n"));
                continue;
            }
            let cells = header.iter().cloned().zip(split_csv(line)).collect();
            if let Some(cells) = edit(cells) {
                let row: Vec<&str> = header.iter().map(|h| cells[h].as_str()).collect();
                out.push_str(&format!("{}\n", row.join(",")));
            }
        }
        std::fs::write(path, out).unwrap();
    }

    /// A published table as rows of cells by column.
    fn table(&self, id: &str) -> Vec<BTreeMap<String, String>> {
        let path = self
            .example
            .join("results/tables")
            .join(format!("{id}.csv"));
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        let header = split_csv(lines.next().unwrap());
        lines
            .map(|l| header.iter().cloned().zip(split_csv(l)).collect())
            .collect()
    }

    /// A published matrix equation.
    fn model(&self, id: &str) -> serde_json::Value {
        let path = self
            .example
            .join("results/models")
            .join(format!("{id}.json"));
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    }
}

/// Only the regression, on the example's data (for the refused designs),
/// with the given `off_design` policy.
fn regression_only(off_design: &str) -> String {
    format!(
        "results_dir: results
steps:
  dynamic_sweep:
    kind: dynamic_regression
    inputs:
      data: dynamic_reef_sweep.csv
    params:
      family: sweep
      off_design: {off_design}
"
    )
}

fn failure(summary: &RunSummary, step: &str) -> String {
    match summary.outcomes.iter().find(|(n, _)| n == step) {
        Some((_, Outcome::Failed { message })) => message.clone(),
        other => panic!("{step} did not fail: {other:?}"),
    }
}

fn assert_all_ran(summary: &RunSummary) {
    for (name, outcome) in &summary.outcomes {
        assert!(
            matches!(outcome, Outcome::Ran { .. }),
            "{name}: {outcome:?}"
        );
    }
}

/// The value of a term (`1`, `a`, `a*I`, `I^2`) at α [deg], α̇ [deg/s], I [%]
/// with Λ = θ̇ = 0, evaluated here, independently of the crates.
fn term_value(term: &str, alpha: f64, alpha_dot: f64, intensity: f64) -> f64 {
    if term == "1" {
        return 1.0;
    }
    term.split('*')
        .map(|factor| {
            let (key, power) = factor.split_once('^').unwrap_or((factor, "1"));
            let x = match key {
                "a" => alpha,
                "ad" => alpha_dot,
                "I" => intensity,
                "L" | "td" => 0.0,
                _ => panic!("term {term}"),
            };
            x.powi(power.parse().unwrap())
        })
        .product()
}

/// A true surface at (α, α̇, I), Λ = θ̇ = 0.
fn surface(coefficients: &BTreeMap<String, f64>, alpha: f64, alpha_dot: f64, i: f64) -> f64 {
    coefficients
        .iter()
        .map(|(t, c)| c * term_value(t, alpha, alpha_dot, i))
        .sum()
}

/// The zero of the true CM(α; I = 0) by bisection on the tested range.
fn true_moment_trim_deg(truth: &ExampleTruth) -> f64 {
    let cm = |a: f64| surface(&truth.coefficients.pitching_moment, a, 0.0, 0.0);
    let (mut lo, mut hi) = (-8.0, 8.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if cm(m) > 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    0.5 * (lo + hi)
}

/// Eq 6-38 at intensity `i` entry by entry, (u̇, ẇ, q̇) × (u, w), by the ratio
/// rule A_ij(I) = A_AVL,ij·P_ij(I)/P_ij(0) with the example's conventions
/// (per-radian slopes, corrected Z and X brackets, α̇ coupling as printed,
/// u0 = V cos α0), every derivative a central difference of the true surfaces
/// at the moment trim.
fn ratio_rule(truth: &ExampleTruth, a_avl: &[[f64; 4]; 4], mass_time_s: f64, i: f64) -> [f64; 6] {
    let alpha0 = true_moment_trim_deg(truth);
    let per_rad = 180.0 / std::f64::consts::PI;
    let (h, t) = (1e-3, &truth.coefficients);
    let at = |c: &BTreeMap<String, f64>, a: f64, ad: f64, i: f64| surface(c, a, ad, i);
    let d_alpha =
        |c, i| (at(c, alpha0 + h, 0.0, i) - at(c, alpha0 - h, 0.0, i)) / (2.0 * h) * per_rad;
    let d_alpha_dot = |c, i| (at(c, alpha0, h, i) - at(c, alpha0, -h, i)) / (2.0 * h) * per_rad;
    let p = |i: f64| {
        let (s, c) = alpha0.to_radians().sin_cos();
        let [cl, cd, cm] = [&t.lift, &t.drag, &t.pitching_moment].map(|x| at(x, alpha0, 0.0, i));
        let [cl_a, cd_a, cm_a] = [&t.lift, &t.drag, &t.pitching_moment].map(|x| d_alpha(x, i));
        let [l_ad, d_ad, m_ad] = [&t.lift, &t.drag, &t.pitching_moment].map(|x| d_alpha_dot(x, i));
        let g = 1.0 / (mass_time_s + c * l_ad + s * d_ad);
        let k = (s * l_ad - c * d_ad) * g;
        let x_t = s * cl - c * cd;
        let p21 = c * cl + s * cd;
        let x_alpha = s * (cl_a + cd) + c * (cl - cd_a);
        let z_alpha = -c * (cl_a + cd) + s * (cl - cd_a);
        let c22 = z_alpha / (2.0 * c) - s * p21;
        [
            x_t - k * p21,
            s * x_t + x_alpha / (2.0 * c) + k * c22,
            p21,
            c22,
            cm - m_ad * g * p21,
            s * cm + cm_a / (2.0 * c) + m_ad * g * c22,
        ]
    };
    let (p0, pi) = (p(0.0), p(i));
    let cells = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)];
    std::array::from_fn(|n| a_avl[cells[n].0][cells[n].1] * pi[n] / p0[n])
}

/// A(I) = Σ A_k·I^k of a published Eq 6-38.
fn a_at(eq: &serde_json::Value, i: f64) -> [[f64; 4]; 4] {
    let mut a = [[0.0; 4]; 4];
    for k in 0.. {
        let Some(m) = eq.get(format!("A{k}")) else {
            break;
        };
        for (r, row) in a.iter_mut().enumerate() {
            for (c, x) in row.iter_mut().enumerate() {
                *x += m[r][c].as_f64().unwrap() * i.powi(k);
            }
        }
    }
    a
}

fn avl_matrix() -> [[f64; 4]; 4] {
    let text = std::fs::read_to_string(repo().join("data/avl/genmav.yaml")).unwrap();
    let avl = parse_avl_model(&text, "genmav.yaml").unwrap();
    std::array::from_fn(|r| std::array::from_fn(|c| avl.longitudinal.a[(r, c)]))
}

/// Table 4-13 of the run holds exactly the true terms, each at its true
/// value; returns the largest absolute error.
fn check_recovered_coefficients(project: &Project, truth: &ExampleTruth) -> f64 {
    let mut worst = 0.0f64;
    for row in project.table("table_4_13") {
        for (column, true_terms) in [
            ("CL", &truth.coefficients.lift),
            ("CD", &truth.coefficients.drag),
            ("CM", &truth.coefficients.pitching_moment),
        ] {
            let fitted: f64 = row[column].parse().unwrap();
            match true_terms.get(&row["term"]) {
                Some(&c) => worst = worst.max((fitted - c).abs()),
                None => assert_eq!(fitted, 0.0, "{column} {} is not true", row["term"]),
            }
        }
    }
    assert!(worst < 1e-9, "largest coefficient error {worst}");
    worst
}

/// The published Eq 6-38 against the finite-difference ratio rule at
/// `intensities`; returns the largest relative difference.
fn check_eq_6_38(project: &Project, truth: &ExampleTruth, intensities: &[f64]) -> f64 {
    let eq = project.model("eq_6_38");
    let a_avl = avl_matrix();
    assert_eq!(a_at(&eq, 0.0), a_avl, "A0 is the AVL model");
    let mut worst = 0.0f64;
    for &i in intensities {
        let want = ratio_rule(truth, &a_avl, 3.755191, i);
        let got = a_at(&eq, i);
        for (n, (r, c)) in [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)]
            .iter()
            .enumerate()
        {
            let rel = (got[*r][*c] - want[n]).abs() / want[n].abs();
            assert!(
                rel < 1e-7,
                "I = {i}, A({r}, {c}): {} vs {}",
                got[*r][*c],
                want[n]
            );
            worst = worst.max(rel);
        }
    }
    worst
}

#[test]
fn the_example_data_are_what_the_truth_generates() {
    let data = generate_example(&shipped_truth(), "truth.yaml").unwrap();
    let committed = std::fs::read_to_string(repo().join(EXAMPLE).join(&data.file_name)).unwrap();
    assert!(
        committed == data.csv,
        "regenerate: mavpc generate-example {EXAMPLE}"
    );
    // Not labelled as the dissertation's reconstruction (which would hide the
    // calibrated-trim warning), and the design is the unbalanced one described.
    assert!(!committed.to_ascii_lowercase().contains("reconstructed"));
    let runs = committed
        .lines()
        .filter(|l| l.starts_with("sweep-"))
        .count();
    assert_eq!(runs, 16 + 10 + 2 + 4 + 3);
}

#[test]
fn the_example_pipeline_recovers_the_truth_its_trim_and_eq_6_38() {
    let truth = shipped_truth();
    let project = Project::new(&truth, None);
    let summary = project.run();
    assert_all_ran(&summary);
    let names: Vec<&str> = summary.outcomes.iter().map(|(n, _)| n.as_str()).collect();
    assert!(names.contains(&"pc_expand"), "{names:?}");
    let coefficient_error = check_recovered_coefficients(&project, &truth);

    // The moment trim: α0 where the true CM(α; I = 0) = 0.03 − 0.012·α vanishes.
    let settings: BTreeMap<String, f64> = project
        .table("ch6_avl_scaling_conventions")
        .into_iter()
        .filter_map(|r| Some((r["setting"].clone(), r["value"].parse().ok()?)))
        .collect();
    let alpha0 = true_moment_trim_deg(&truth);
    assert!((alpha0 - 2.5).abs() < 1e-12);
    let (cl, cd) = (
        surface(&truth.coefficients.lift, alpha0, 0.0, 0.0),
        surface(&truth.coefficients.drag, alpha0, 0.0, 0.0),
    );
    let trim_errors = [
        settings["trim_alpha_rad"] - alpha0.to_radians(),
        settings["trim_lift_coefficient"] - cl,
        settings["trim_drag_coefficient"] - cd,
        settings["trim_pitching_moment_coefficient"],
        settings["trim_pitch_attitude_rad"] - (alpha0.to_radians() - (cd / cl).atan()),
        settings["weight_coefficient"] - cl.hypot(cd),
    ];
    assert!(
        trim_errors.iter().all(|e| e.abs() < 1e-9),
        "{trim_errors:?}"
    );
    assert_eq!(
        settings["trim_pitching_moment_slope_per_deg"].signum(),
        -1.0
    );

    // Eq 6-38: quadratic in I (α·I and I² terms only), equal to the ratio rule.
    let eq = project.model("eq_6_38");
    assert!(eq.get("A2").is_some() && eq.get("A3").is_none());
    let eq_error = check_eq_6_38(&project, &truth, &[0.0, 1.5, 3.0, 4.5, 6.0]);
    eprintln!(
        "coefficients within {coefficient_error:.1e}, trim within {:.1e}, Eq 6-38 within {eq_error:.1e} (relative)",
        trim_errors.iter().fold(0.0f64, |m, e| m.max(e.abs()))
    );
}

#[test]
fn a_design_at_other_intensities_without_a_centre_run_runs_through_pc_expand() {
    let mut truth = shipped_truth();
    truth
        .levels
        .insert("turbulence_intensity_pct".into(), [1.0, 2.0, 5.0]);
    truth.grids = [("none", 1.0), ("grid1", 2.0), ("grid2", 5.0)]
        .map(|(g, i)| (g.to_owned(), vec![i]))
        .into_iter()
        .collect();
    truth.design.center_runs = 0;
    truth.design.extra_runs.clear();
    truth.design.replicates.clear();
    let project = Project::new(&truth, None);
    let summary = project.run();
    assert_all_ran(&summary);
    check_recovered_coefficients(&project, &truth);
    check_eq_6_38(&project, &truth, &[1.0, 2.0, 5.0]);
    // The two parameterized modes and the short-period and phugoid pairs of
    // the expansion, one row per pair: 2 × (order 5 + 1).
    assert_eq!(project.table("ch6_pc_modes").len(), 2 + 2 * 6);
}

/// A run edit for [`Project::edit_runs`].
type RunEdit = dyn Fn(BTreeMap<String, String>) -> Option<BTreeMap<String, String>>;

#[test]
fn each_design_that_cannot_support_the_full_quadratic_is_refused_in_its_own_words() {
    // The example's runs edited as a user's files might be, or the example's
    // truth with one more run; strict about off-design points.
    let refusal = |truth: &ExampleTruth, edit: Option<&RunEdit>| {
        let project = Project::new(truth, Some(&regression_only("reject")));
        if let Some(edit) = edit {
            project.edit_runs(edit);
        }
        failure(&project.run(), "dynamic_sweep")
    };
    // The factorial runs only: every factor has 2 levels; the first is named.
    let factorial_only: &RunEdit = &|run| (run["point_type"] == "factorial").then_some(run);
    let e = refusal(&shipped_truth(), Some(factorial_only));
    assert!(
        e.contains("factor `a` (column `alpha_deg`) has 2 level(s) (-8, 8)")
            && e.contains("at least 3 levels"),
        "{e}"
    );
    // Λ always set together with α (Λ = 15° + 15/8·α): three levels each,
    // but the runs cannot tell the Λ effect from the α effect.
    let sweep_with_alpha: &RunEdit = &|mut run| {
        let alpha: f64 = run["alpha_deg"].parse().unwrap();
        run.insert(
            "sweep_le_deg".into(),
            (15.0 + 15.0 / 8.0 * alpha).to_string(),
        );
        Some(run)
    };
    let e = refusal(&shipped_truth(), Some(sweep_with_alpha));
    assert!(
        e.contains(
            "cannot support the full quadratic model: term `L` is numerically a combination"
        ),
        "{e}"
    );
    // A run at α = 7° in the ±8° design, with `off_design: reject`.
    let mut truth = shipped_truth();
    truth
        .design
        .extra_runs
        .push([("alpha_deg".to_owned(), 7.0)].into_iter().collect());
    let e = refusal(&truth, None);
    assert!(
        e.contains("dynamic_reef_sweep.csv: data row 33 (run `sweep-33`): alpha_deg = 7 is used by no other run")
            && e.contains("rejected by `off_design: reject`"),
        "{e}"
    );
}

#[test]
fn the_generator_names_the_key_of_a_bad_truth() {
    let mut truth = shipped_truth();
    truth.levels.remove("alpha_deg");
    let e = generate_example(&truth, "truth.yaml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("truth.yaml: `levels`: no levels of `alpha_deg`"),
        "{e}"
    );
    let mut truth = shipped_truth();
    truth.coefficients.lift.remove("a");
    let e = generate_example(&truth, "truth.yaml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`coefficients.CL`") && e.contains("not closed"),
        "{e}"
    );
    let mut truth = shipped_truth();
    truth.design.replicates.push(99);
    let e = generate_example(&truth, "truth.yaml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("`design.replicates`: standard order 99"), "{e}");
}
