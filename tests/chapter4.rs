//! Chapter 4 through the pipeline: the shipped (reconstructed) data return the
//! published statistics; new tunnel data rerun exactly the steps that depend on
//! them and the outputs follow the new data; bad data fail with a located error
//! and publish nothing.

mod common;

use common::repo;
use mavpc_aero::tunnel::DynamicFamily;
use mavpc_engine::{Engine, Outcome, Pipeline, RunOptions, RunSummary, SilentReporter};
use mavpc_numerics::regression::Units;
use mavpc_published::PublishedDocument;
use mavpc_reconstruct::{
    dynamic_runs_to_csv_string, generate_dynamic, CsvProvenance, DynamicDesign, DynamicNoise,
    DynamicTruth,
};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const PIPELINE: &str = "\
steps:
  static_tunnel:
    kind: static_tunnel
    inputs:
      data: data/tunnel/static_rmit.csv
  dynamic_sweep:
    kind: dynamic_regression
    inputs:
      data: data/tunnel/dynamic_reef_sweep.csv
    params:
      family: sweep
  dynamic_dihedral:
    kind: dynamic_regression
    inputs:
      data: data/tunnel/dynamic_reef_dihedral.csv
    params:
      family: dihedral
";

/// A scratch project with the shipped tunnel data.
struct Project {
    dir: PathBuf,
    _scratch: tempfile::TempDir,
}

impl Project {
    fn new(tag: &str) -> Self {
        let scratch = common::scratch_dir(&format!("ch4-{tag}"));
        let dir = scratch.path().to_path_buf();
        std::fs::create_dir_all(dir.join("data/tunnel")).unwrap();
        for f in [
            "static_rmit.csv",
            "dynamic_reef_sweep.csv",
            "dynamic_reef_dihedral.csv",
        ] {
            std::fs::copy(
                repo().join("data/tunnel").join(f),
                dir.join("data/tunnel").join(f),
            )
            .unwrap();
        }
        std::fs::write(dir.join("pipeline.yaml"), PIPELINE).unwrap();
        Self {
            dir,
            _scratch: scratch,
        }
    }

    fn run(&self) -> RunSummary {
        let p = Pipeline::load(&self.dir.join("pipeline.yaml"), &mavpc::registry()).unwrap();
        Engine::new(&p)
            .run(&RunOptions::default(), &SilentReporter)
            .unwrap()
    }

    /// A published CSV table as rows of cells.
    fn table(&self, id: &str) -> Vec<BTreeMap<String, String>> {
        read_csv(&self.dir.join("results/tables").join(format!("{id}.csv")))
    }
}

fn read_csv(path: &Path) -> Vec<BTreeMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines
        .map(|l| {
            header
                .iter()
                .map(|h| h.to_string())
                .zip(l.split(',').map(str::to_owned))
                .collect()
        })
        .collect()
}

fn ran(s: &RunSummary) -> Vec<&str> {
    s.outcomes
        .iter()
        .filter(|(_, o)| matches!(o, Outcome::Ran { .. }))
        .map(|(n, _)| n.as_str())
        .collect()
}

fn published() -> PublishedDocument {
    PublishedDocument::load(&repo().join("data/published/roberts2012_ch4.yaml")).unwrap()
}

/// `x` shown with as many decimals as `printed` has equals `printed`.
fn rounds_to(x: f64, printed: &str) -> bool {
    let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len());
    format!("{x:.decimals$}").parse::<f64>().ok() == printed.parse::<f64>().ok()
}

/// `x` to 3 significant figures equals the printed mantissa-exponent string.
fn same_3sf(x: f64, printed: &str) -> bool {
    let p: f64 = printed.parse().unwrap();
    if p == 0.0 {
        return x.abs() < 1e-12;
    }
    format!("{x:.2e}").parse::<f64>().unwrap() == format!("{p:.2e}").parse::<f64>().unwrap()
}

#[test]
fn shipped_data_reproduce_tables_4_1_to_4_11_at_printed_precision() {
    let project = Project::new("static");
    project.run();
    let doc = published();
    // NRMSD tables: rows in the same configuration order, one value per held angle.
    for id in [
        "table_4_1",
        "table_4_2",
        "table_4_3",
        "table_4_4",
        "table_4_5",
    ] {
        let ours = project.table(id);
        let entry = doc.entry(id).unwrap();
        assert_eq!(ours.len(), entry.rows.len(), "{id}: row count");
        for (row, printed) in ours.iter().zip(&entry.rows) {
            let ordered: Vec<f64> = entry.columns[2..]
                .iter()
                .enumerate()
                .map(|(j, _)| {
                    let key = ours_column_for(id, j);
                    row[&key].parse().unwrap()
                })
                .collect();
            for (x, p) in ordered.iter().zip(&printed[2..]) {
                let p = p.as_deref().unwrap();
                assert!(
                    rounds_to(*x, p),
                    "{id}: ours {x} does not round to printed {p}"
                );
            }
        }
    }
    // Slope statistics: mean and sample sd per configuration.
    for id in [
        "table_4_7",
        "table_4_8",
        "table_4_9",
        "table_4_10",
        "table_4_11",
    ] {
        let ours = project.table(id);
        let entry = doc.entry(id).unwrap();
        for (row, printed) in ours.iter().zip(&entry.rows) {
            let mean = row
                .iter()
                .find(|(k, _)| k.starts_with("mean_"))
                .unwrap()
                .1
                .parse::<f64>()
                .unwrap();
            let sd = row
                .iter()
                .find(|(k, _)| k.starts_with("sd_"))
                .unwrap()
                .1
                .parse::<f64>()
                .unwrap();
            assert!(
                rounds_to(mean, printed[2].as_deref().unwrap()),
                "{id} mean {mean} vs {:?}",
                printed[2]
            );
            assert!(
                rounds_to(sd, printed[3].as_deref().unwrap()),
                "{id} sd {sd} vs {:?}",
                printed[3]
            );
        }
    }
    // Table 4-6: the four slopes as printed; the mean is 0.5314 (the printed
    // 0.5134 transposes two digits), the sample sd 0.0183.
    let t46 = project.table("table_4_6");
    let slopes: Vec<f64> = t46
        .iter()
        .filter(|r| r["statistic"] == "slope")
        .map(|r| r["lift_curve_slope_N_per_deg"].parse().unwrap())
        .collect();
    for (x, p) in slopes.iter().zip(["0.5210", "0.5439", "0.5111", "0.5496"]) {
        assert!(rounds_to(*x, p), "{x} vs {p}");
    }
    let stat = |s: &str| {
        t46.iter().find(|r| r["statistic"] == s).unwrap()["lift_curve_slope_N_per_deg"]
            .parse::<f64>()
            .unwrap()
    };
    assert!(rounds_to(stat("mean"), "0.5314"));
    assert!(rounds_to(stat("sample_sd"), "0.0183"));
    // Neutral points: Eq 4-10 0.0465 m; Eq 4-11 0.0609 m (printed 0.0610).
    let np: BTreeMap<String, f64> = project
        .table("ch4_neutral_point")
        .iter()
        .map(|r| (r["quantity"].clone(), r["value"].parse().unwrap()))
        .collect();
    assert!(rounds_to(np["x_np_unswept_m"], "0.0465"));
    assert!(rounds_to(np["x_np_swept_m"], "0.0609"));
    assert!(rounds_to(np["x_mac_shift_sine_m"], "0.0324"));
    assert!(rounds_to(np["aspect_ratio"], "3.2"));
}

/// Our column for the j-th published NRMSD column (published order: held
/// levels as tested, β = 0, −3, −6, −9 or α = −5 … 15).
fn ours_column_for(id: &str, j: usize) -> String {
    match id {
        "table_4_1" | "table_4_2" => format!("nrmsd_pct_beta_{}", [0, -3, -6, -9][j]),
        _ => format!("nrmsd_pct_alpha_{}", [-5, 0, 5, 10, 15][j]),
    }
}

#[test]
fn shipped_data_reproduce_the_published_term_sets_and_coefficients() {
    let project = Project::new("dynamic");
    project.run();
    let doc = published();
    // The three printed typos (argued in the report): Table 4-13 CL α–θ̇,
    // Table 4-14 CM θ̇, Table 4-16 CL Γ.
    let corrected = |id: &str, term: &str, column: &str, printed: &str| -> String {
        match (id, term, column) {
            ("table_4_13", "a*td", "CL") => "4.44e-4".into(),
            ("table_4_14", "td", "CM") => "-1.23e-2".into(),
            ("table_4_16", "G", "CL") => "1.28e-2".into(),
            _ => printed.to_owned(),
        }
    };
    for id in ["table_4_13", "table_4_14", "table_4_15", "table_4_16"] {
        let ours = project.table(id);
        let entry = doc.entry(id).unwrap();
        assert_eq!(
            ours.len(),
            entry.rows.len(),
            "{id}: the retained term sets differ"
        );
        for printed in &entry.rows {
            let term = printed[0].as_deref().unwrap();
            let row = ours
                .iter()
                .find(|r| r["term"] == term)
                .unwrap_or_else(|| panic!("{id}: term {term} missing"));
            for (k, column) in ["CL", "CD", "CM"].iter().enumerate() {
                let p = corrected(id, term, column, printed[2 + k].as_deref().unwrap());
                let x: f64 = row[*column].parse().unwrap();
                assert!(
                    same_3sf(x, &p),
                    "{id} {term} {column}: ours {x} vs printed {p}"
                );
            }
        }
    }
    let section: BTreeMap<String, f64> = project
        .table("ch4_sweep_turbulence_section")
        .iter()
        .map(|r| (r["quantity"].clone(), r["value"].parse().unwrap()))
        .collect();
    // The reconciled coefficients put the CL maximum at 2.2277 % (printed
    // coefficients: 2.2239 %), "between 2 % and 3 %" as the text says.
    assert!(
        (section["cl_max_intensity_pct"] - 2.2277).abs() < 5e-4,
        "{section:?}"
    );
}

#[test]
fn new_tunnel_data_rerun_only_their_downstream_and_the_outputs_follow_them() {
    let project = Project::new("swap");
    assert_eq!(ran(&project.run()).len(), 3);

    // A different sweep family: every CL coefficient doubled.
    let design = DynamicDesign::from_published(&published()).unwrap();
    let reconciled = mavpc_reconstruct::reconciled::ReconciledCoefficients::load(
        &repo().join("data/reconstruction/ch4_reconciled_coefficients.json"),
    )
    .unwrap();
    let mut truth = DynamicTruth::from_reconciled(&reconciled, Units::Natural);
    for r in &mut truth.responses {
        if r.family == DynamicFamily::Sweep
            && r.coefficient == mavpc_aero::tunnel::AerodynamicCoefficient::Lift
        {
            for v in r.coefficients.values_mut() {
                *v *= 2.0;
            }
        }
    }
    let runs = generate_dynamic(
        &design,
        &truth,
        DynamicFamily::Sweep,
        &DynamicNoise::recommended(7),
    )
    .unwrap();
    let text = dynamic_runs_to_csv_string(
        &runs,
        &CsvProvenance {
            title: "test data".into(),
            details: vec![],
        },
    );
    std::fs::write(project.dir.join("data/tunnel/dynamic_reef_sweep.csv"), text).unwrap();

    let summary = project.run();
    assert_eq!(
        ran(&summary),
        vec!["dynamic_sweep"],
        "only the step reading the new file reruns"
    );
    let t = project.table("table_4_13");
    let natural = &truth
        .responses
        .iter()
        .find(|r| {
            r.family == DynamicFamily::Sweep
                && r.coefficient == mavpc_aero::tunnel::AerodynamicCoefficient::Lift
        })
        .unwrap()
        .coefficients;
    for (term, value) in natural {
        let row = t
            .iter()
            .find(|r| &r["term"] == term)
            .unwrap_or_else(|| panic!("term {term} missing"));
        let x: f64 = row["CL"].parse().unwrap();
        assert!(
            (x - value).abs() <= 1e-6 * value.abs().max(1e-3),
            "{term}: {x} vs {value}"
        );
    }
}

#[test]
fn bad_tunnel_data_fail_with_a_located_error_and_publish_nothing() {
    let project = Project::new("bad");
    let path = project.dir.join("data/tunnel/static_rmit.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    // Corrupt the lift of the fifth data row.
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let first_data = lines
        .iter()
        .position(|l| l.starts_with("sweep_le_deg"))
        .unwrap()
        + 1;
    let target = first_data + 4;
    let mut cells: Vec<String> = lines[target].split(',').map(str::to_owned).collect();
    cells[7] = "n/a".into();
    lines[target] = cells.join(",");
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();

    let out = std::process::Command::new(env!("CARGO_BIN_EXE_mavpc"))
        .args(["run", "pipeline.yaml"])
        .current_dir(&project.dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "a failed step exits with 1");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let expected = format!(
        "data/tunnel/static_rmit.csv:{}, column `lift_N`: `n/a` is not a number",
        target + 1
    );
    assert!(
        stderr.contains(&expected),
        "stderr:\n{stderr}\nexpected: {expected}"
    );
    assert!(
        !project.dir.join("results/tables/table_4_1.csv").exists(),
        "nothing of the failed step is published"
    );
    assert!(
        project.dir.join("results/tables/table_4_13.csv").exists(),
        "independent steps still ran"
    );
}
