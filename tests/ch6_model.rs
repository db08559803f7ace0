//! Chapter 6 model steps end to end on the shipped pipeline.yaml and data:
//! avl_scaling (Eq 6-38), linearize (Eq 6-40) and modal_parametric (Figs
//! 6-1…6-10, phugoid split, Tables 6-1…6-4 parameterized columns), against
//! the printed values (data/published/roberts2012_ch6.yaml), the analysis
//! notes' reference numbers and independent computations.
//!
//! The regression behind these runs returns the reconciled, unrounded
//! Table 4-13 coefficients (data/reconstruction), which differ from the
//! printed ones in the fourth digit (CL_I 0.145341 for 0.145): the model
//! coefficients therefore differ from the printed Eq 6-38 by up to a few
//! tenths of a percent, more than the printed rounding. The algorithm itself
//! is tested against the notes' nine-figure values with the printed
//! coefficients in the unit tests of `mavpc_aero::longitudinal`.

mod common;

use common::copy_dir;
use mavpc_engine::{Engine, FigureId, ModelId, Pipeline, RunOptions, SilentReporter};
use mavpc_steps_ch6::avl_scaling::{EQ_6_38, EQ_6_38_TEX};
use mavpc_steps_ch6::equation::DocumentId;
use mavpc_steps_ch6::linearize::{EQ_6_40, EQ_6_40_TEX};
use mavpc_steps_ch6::modal_parametric::{
    FIGURES, FIG_6_9, PARAMETRIC_MODES, PHUGOID_SPLIT, TABLE_6_1_PARAMETERIZED,
    TABLE_6_2_PARAMETERIZED, TABLE_6_3_PARAMETERIZED, TABLE_6_4_PARAMETERIZED,
};
use mavpc_yaml::JsonImage;
use serde_json::Value;
use std::path::{Path, PathBuf};

struct Project {
    dir: PathBuf,
    _scratch: tempfile::TempDir,
}

impl Project {
    /// A scratch copy of pipeline.yaml and data/, with the Chapter 6 steps run.
    fn run(tag: &str) -> Self {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let scratch = common::scratch_dir(&format!("ch6-{tag}"));
        let dir = scratch.path().to_path_buf();
        copy_dir(&root.join("data"), &dir.join("data"));
        std::fs::copy(root.join("pipeline.yaml"), dir.join("pipeline.yaml")).unwrap();
        let p = Pipeline::load(&dir.join("pipeline.yaml"), &mavpc::registry()).unwrap();
        let summary = Engine::new(&p)
            .run(
                &RunOptions {
                    only: vec!["modal_parametric".into()],
                    ..Default::default()
                },
                &SilentReporter,
            )
            .unwrap();
        assert!(summary.failed().is_empty(), "{:?}", summary.failed());
        Self {
            dir,
            _scratch: scratch,
        }
    }

    fn model(&self, id: ModelId) -> Value {
        serde_json::from_slice(&self.bytes(&model_path(id))).unwrap()
    }

    /// A published CSV table as rows of cells (header first).
    fn csv(&self, id: &str) -> Vec<Vec<String>> {
        let text = String::from_utf8(self.bytes(&table_path(id))).unwrap();
        text.lines()
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect()
    }

    fn bytes(&self, path: &str) -> Vec<u8> {
        std::fs::read(self.dir.join(path)).unwrap()
    }
}

fn model_path(id: ModelId) -> String {
    format!("results/models/{}.json", id.id())
}

fn table_path(id: &str) -> String {
    format!("results/tables/{id}.csv")
}

fn figure_path(id: FigureId, extension: &str) -> String {
    format!("paper_figures/{}.{extension}", id.id())
}

fn document_path(id: DocumentId) -> String {
    format!("results/{}", id.path())
}

/// The printed matrices of entry `id` of data/published/roberts2012_ch6.yaml.
fn published(id: &str) -> Value {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("data/published/roberts2012_ch6.yaml")).unwrap();
    let doc: JsonImage = mavpc_yaml::from_str(&text).unwrap();
    doc.0["entries"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["id"] == id)
        .unwrap_or_else(|| panic!("no published entry {id}"))
        .clone()
}

fn printed(entry: &Value, matrix: &str, i: usize, j: usize) -> f64 {
    entry["matrices"][matrix][i][j]
        .as_str()
        .unwrap()
        .parse()
        .unwrap()
}

fn entry(model: &Value, matrix: &str, i: usize, j: usize) -> f64 {
    model[matrix][i][j].as_f64().unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

const PARAMETRIC: [(usize, usize); 6] = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)];

#[test]
fn chapter_6_models_and_modes() {
    let project = Project::run("models");
    let q = project.model(EQ_6_38);
    let l = project.model(EQ_6_40);
    assert_eq!(q["states"], serde_json::json!(["u", "w", "q", "theta"]));
    assert_eq!(q["inputs"], serde_json::json!(["delta_e"]));
    assert_eq!(q["parameter"]["reference"], 0.0);
    assert_eq!(l["parameter"]["name"], "turbulence_intensity_deviation");
    assert_eq!(l["parameter"]["reference"], 3.5);

    // Eq 6-38 against the printed coefficients: within 0.5 % (the reconciled
    // regression coefficients move them by up to ≈0.3 %, see the file doc).
    let p38 = published("eq_6_38");
    let mut worst_38: f64 = 0.0;
    for (i, j) in PARAMETRIC {
        for m in ["A1", "A2"] {
            worst_38 = worst_38.max(rel(entry(&q, m, i, j), printed(&p38, m, i, j)));
        }
    }
    assert!(
        worst_38 < 5e-3,
        "Eq 6-38 worst relative deviation {worst_38}"
    );
    // Structure: I enters only the u and w columns of rows u̇, ẇ, q̇.
    for i in 0..4 {
        for j in 0..4 {
            if !PARAMETRIC.contains(&(i, j)) {
                assert_eq!(entry(&q, "A1", i, j), 0.0);
                assert_eq!(entry(&q, "A2", i, j), 0.0);
            }
        }
    }

    // Eq 6-40 = finite-difference tangent of Eq 6-38 at 3.5 %.
    let a38 = |i: usize, j: usize, x: f64| {
        entry(&q, "A0", i, j) + entry(&q, "A1", i, j) * x + entry(&q, "A2", i, j) * x * x
    };
    let h = 1e-3;
    for i in 0..4 {
        for j in 0..4 {
            let value = a38(i, j, 3.5);
            let slope = (a38(i, j, 3.5 + h) - a38(i, j, 3.5 - h)) / (2.0 * h);
            assert!((entry(&l, "A0", i, j) - value).abs() < 1e-12 * (1.0 + value.abs()));
            assert!((entry(&l, "A1", i, j) - slope).abs() < 1e-9 * (1.0 + slope.abs()));
        }
    }
    // Eq 6-40 against the printed numbers (0.5 %), and B: the AVL value,
    // which the printed B(3,1) exceeds by exactly the typo's leading 10.
    let p40 = published("eq_6_40");
    let mut worst_40: f64 = 0.0;
    for (i, j) in PARAMETRIC {
        for m in ["A0", "A1"] {
            worst_40 = worst_40.max(rel(entry(&l, m, i, j), printed(&p40, m, i, j)));
        }
    }
    assert!(
        worst_40 < 5e-3,
        "Eq 6-40 worst relative deviation {worst_40}"
    );
    let avl_b = printed(&published("eq_6_36"), "B", 2, 0);
    assert_eq!(entry(&l, "B", 2, 0), avl_b);
    assert!((printed(&p40, "B", 2, 0) - avl_b - 10.0).abs() < 1e-12);

    // Phugoid split: 7.35 ± 0.05 % (notes' acceptance tolerance; 7.346 with the
    // printed coefficients) and 13.10 % for the linear model.
    let split = project.csv(PHUGOID_SPLIT.id());
    assert_eq!(split[0][1], "phugoid_split_intensity_pct");
    let quadratic_split: f64 = split[1][1].parse().unwrap();
    let linear_split: f64 = split[2][1].parse().unwrap();
    assert!((quadratic_split - 7.35).abs() < 0.05, "{quadratic_split}");
    assert!((linear_split - 13.10).abs() < 0.05, "{linear_split}");
    assert_eq!(split[1][3], "yes");
    assert_eq!(split[2][3], "no");

    // Parameterized columns of Tables 6-1…6-4 against the printed values:
    // magnitudes within 1 %, phases within 0.5° (phugoid α phase, whose
    // magnitude is 0.004, within 0.5° of the notes' 8.691 instead of 8.655).
    for (id, published_id, tolerance, relative) in [
        (TABLE_6_1_PARAMETERIZED.id(), "table_6_1", 0.01, true),
        (TABLE_6_2_PARAMETERIZED.id(), "table_6_2", 0.5, false),
        (TABLE_6_3_PARAMETERIZED.id(), "table_6_3", 0.01, true),
        (TABLE_6_4_PARAMETERIZED.id(), "table_6_4", 0.5, false),
    ] {
        let ours = project.csv(id);
        let theirs = published(published_id);
        for (k, state) in ["u", "alpha", "q"].iter().enumerate() {
            let row = &theirs["rows"][k];
            assert_eq!(row[0], *state);
            assert_eq!(ours[k + 1][0], *state);
            let got: f64 = ours[k + 1][1].parse().unwrap();
            let mut want: f64 = row[1].as_str().unwrap().parse().unwrap();
            if published_id == "table_6_4" && *state == "alpha" {
                want = 8.691;
            }
            let deviation = if relative {
                rel(got, want)
            } else {
                (got - want).abs()
            };
            assert!(deviation <= tolerance, "{id} {state}: {got} vs {want}");
        }
    }

    // Every figure is published; the LaTeX renderings exist.
    for figure in FIGURES {
        assert!(!project.bytes(&figure_path(figure, "png")).is_empty());
    }
    let tex = String::from_utf8(project.bytes(&document_path(EQ_6_38_TEX))).unwrap();
    assert!(tex.contains("\\begin{equation}") && tex.contains("I^{2}"));
    let tex = String::from_utf8(project.bytes(&document_path(EQ_6_40_TEX))).unwrap();
    assert!(tex.contains("\\tilde{I}") && !tex.contains("I}^{2}"));
}

#[test]
fn chapter_6_outputs_are_deterministic() {
    let (a, b) = (Project::run("det-a"), Project::run("det-b"));
    for path in [
        model_path(EQ_6_38),
        model_path(EQ_6_40),
        table_path(PHUGOID_SPLIT.id()),
        table_path(PARAMETRIC_MODES.id()),
        figure_path(FIG_6_9, "svg"),
    ] {
        assert_eq!(a.bytes(&path), b.bytes(&path), "{path}");
    }
}
