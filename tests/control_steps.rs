//! The Chapter 7–8 steps through the engine: the pipeline.yaml entries of
//! `lateral_model`, `lqr`, `path_evaluation` and `path_monte_carlo`, fed by a
//! test-only step named `linearize` that publishes Eq 6-40 with the analysis
//! notes' reference-set coefficients in place of the Chapter 4–6 chain (so the
//! gains can be checked against the notes' independently reproduced values).
//! Asserts the published gains, the artifacts of every example, the laws the
//! tables must obey and byte-identical reruns.

mod gen_mav;

mod common;

use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    Engine, FigureId, InputSpec, Inputs, ModelId, Outcome, OutputSpec, Outputs, Pipeline,
    RunOptions, SilentReporter, Step, StepContext, TableId,
};
use mavpc_steps_ch78::lateral_model::EQ_8_2;
use mavpc_steps_ch78::lqr::{EQ_8_9, LQR_DESIGN};
use mavpc_steps_ch78::path_evaluation::{
    CHAPTER7_DEMO, COLLISION, FIG_7_12, FIG_7_7, FIG_8_13, FIG_8_2, FIG_8_5, FIG_8_8, SENSING,
};
use mavpc_steps_ch78::path_monte_carlo;
use std::collections::BTreeMap;
use std::path::PathBuf;

mavpc_engine::step_params! {
    /// Parameters of the fixture.
    pub struct FixtureParams {}
}

/// Publishes Eq 6-40 as `linearize.model` (the contract of the Chapter 6 step).
struct ReferenceEq640;
impl Step for ReferenceEq640 {
    type Params = FixtureParams;
    const KIND: &'static str = "reference_eq_6_40";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "test fixture: Eq 6-40 from the analysis notes";
    fn inputs() -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(_: &FixtureParams) -> Vec<OutputSpec> {
        vec![OutputSpec::internal("model", "Eq 6-40")]
    }
    fn run(_: &FixtureParams, _: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let mut model = gen_mav::eq_6_40();
        model.parameter =
            mavpc_numerics::linsys::Signal::new("turbulence_intensity_deviation", "%");
        let mut out = Outputs::new();
        out.value(
            "model",
            &ModelArtifact {
                equation: "Eq 6-40".into(),
                data_note: "Test fixture: Eq 6-40 with the reference-set coefficients.".into(),
                conventions: vec!["Tangent linearization at 3.5 %.".into()],
                model,
            },
        )?;
        Ok(out)
    }
}

/// The Chapter 7–8 section of the real pipeline.yaml, after the fixture.
fn pipeline_text() -> String {
    let text = std::fs::read_to_string(root().join("pipeline.yaml")).unwrap();
    let start = text
        .find("  # Chapters 7–8")
        .expect("pipeline.yaml has the Chapters 7–8 section");
    let rest = &text[start..];
    let end = rest[1..].find("\n  # ").map_or(rest.len(), |i| i + 1);
    format!(
        "steps:\n  linearize:\n    kind: reference_eq_6_40\n\n{}",
        &rest[..end]
    )
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A project directory with the data the section reads; Monte Carlo reduced
/// to `samples` paths per example to keep the test short.
struct Project {
    dir: PathBuf,
    _scratch: tempfile::TempDir,
}

impl Project {
    fn new(tag: &str, samples: u64) -> Self {
        let scratch = common::scratch_dir(&format!("ch8-{tag}"));
        let dir = scratch.path().to_path_buf();
        for sub in ["data/avl", "data/missions"] {
            std::fs::create_dir_all(dir.join(sub)).unwrap();
        }
        std::fs::copy(
            root().join("data/avl/genmav.yaml"),
            dir.join("data/avl/genmav.yaml"),
        )
        .unwrap();
        for name in ["ch7_demo", "collision", "sensing"] {
            let rel = format!("data/missions/{name}.yaml");
            let text = std::fs::read_to_string(root().join(&rel)).unwrap();
            let text = text.replace(
                "n_samples: {value: 10000,",
                &format!("n_samples: {{value: {samples},"),
            );
            assert!(text.contains(&format!("value: {samples},")), "{rel}");
            std::fs::write(dir.join(&rel), text).unwrap();
        }
        std::fs::write(dir.join("pipeline.yaml"), pipeline_text()).unwrap();
        Self {
            dir,
            _scratch: scratch,
        }
    }

    fn run(&self) -> Vec<(String, Outcome)> {
        let mut registry = mavpc::registry();
        registry.register::<ReferenceEq640>();
        let text = std::fs::read_to_string(self.dir.join("pipeline.yaml")).unwrap();
        let p = Pipeline::parse(&text, "pipeline.yaml", &self.dir, &registry).unwrap();
        Engine::new(&p)
            .run(&RunOptions::default(), &SilentReporter)
            .unwrap()
            .outcomes
    }

    /// A published model's JSON.
    fn model(&self, id: ModelId) -> serde_json::Value {
        let rel = format!("results/models/{}.json", id.id());
        serde_json::from_str(&std::fs::read_to_string(self.dir.join(rel)).unwrap()).unwrap()
    }

    /// A published table's CSV as rows of cells (header first).
    fn csv<R>(&self, id: TableId<R>) -> Vec<Vec<String>> {
        let id = id.id();
        let text = std::fs::read_to_string(self.dir.join(format!("results/tables/{id}.csv")))
            .unwrap_or_else(|e| panic!("{id}: {e}"));
        text.lines().map(split_csv_line).collect()
    }

    fn has_figure(&self, id: FigureId) -> bool {
        self.dir
            .join(format!("paper_figures/{}.png", id.id()))
            .exists()
    }

    fn published(&self) -> BTreeMap<String, Vec<u8>> {
        common::published_files(&self.dir, &["manifest.json"])
    }
}

/// RFC 4180 fields of one line (quotes only around fields that need them).
fn split_csv_line(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().unwrap().push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(String::new()),
            (c, _) => fields.last_mut().unwrap().push(c),
        }
    }
    fields
}

/// The number in column `column` of the row whose first cell is `label`
/// (None for an empty cell).
fn lookup(rows: &[Vec<String>], label: &str, column: &str) -> Option<f64> {
    let j = rows[0].iter().position(|c| c == column).unwrap();
    let row = rows
        .iter()
        .find(|r| r[0] == label)
        .unwrap_or_else(|| panic!("no row {label}"));
    row[j].parse().ok()
}

#[test]
fn chapter_8_section_runs_and_reproduces_the_gains() {
    let project = Project::new("run", 1000);
    let outcomes = project.run();
    for (name, outcome) in &outcomes {
        assert!(
            matches!(outcome, Outcome::Ran { .. }),
            "{name}: {outcome:?}"
        );
    }

    // Eq 8-9 against the analysis notes' independently reproduced gains (§3).
    let eq = project.model(EQ_8_9);
    let kff: Vec<f64> = eq["Kff"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[0].as_f64().unwrap())
        .collect();
    for (got, want) in kff.iter().zip([-2.1691e-08, -0.35025, 1.1736]) {
        assert!(
            (got - want).abs() < 1e-3 * want.abs(),
            "Kff {got} vs {want}"
        );
    }
    let k = |i: usize, j: usize| eq["K"][i][j].as_f64().unwrap();
    for (i, j, want) in [
        (0, 0, -0.18095),
        (0, 3, 5.3246),
        (1, 8, -1.1403),
        (2, 6, 2.1215),
        (2, 7, 1.7545),
        (2, 8, 3.7480),
    ] {
        assert!((k(i, j) - want).abs() < 1e-3 * want.abs(), "K[{i},{j}]");
    }
    assert_eq!(eq["states"][8], "psi");
    let design = project.csv(LQR_DESIGN);
    let value = |q: &str| lookup(&design, q, "value").unwrap();
    assert!(value("care_relative_residual") < 1e-12);
    assert!(value("design_spectral_abscissa_per_s") < 0.0);
    // Notes §3: the PC closed loop (p = 5) has max Re −0.190 with the sign fix.
    assert!((value("pc_spectral_abscissa_per_s") + 0.190).abs() < 2e-3);
    assert!((value("kff_weighted_norm_squared") - 1.5).abs() < 1e-9);
    assert!((value("x_integral_integral") - value("kff_weighted_k_psi")).abs() < 1e-8);

    // Eq 8-2: the printed v-column slopes 0.0219, 3.893, 0.0490.
    let eq82 = project.model(EQ_8_2);
    assert!((eq82["A1"][5][4].as_f64().unwrap() - 3.893).abs() < 1e-9);
    assert_eq!(eq82["parameter"]["distribution"]["sd"], 1.0);

    // Every example's probability table obeys the chain rule for success and
    // holds probabilities.
    for ids in [CHAPTER7_DEMO, COLLISION, SENSING] {
        let t = project.csv(ids.probabilities);
        assert_eq!(t[0], ["probability", "algorithm_7_2", "germ_space"]);
        for row in &t[1..] {
            for cell in &row[1..] {
                if let Ok(p) = cell.parse::<f64>() {
                    let id = ids.probabilities.id();
                    assert!((-1e-9..=1.0 + 1e-9).contains(&p), "{id} {}: {p}", row[0]);
                }
            }
        }
    }
    let t = project.csv(SENSING.probabilities);
    // Eq 8-13 by both methods.
    for (method, tolerance) in [("algorithm_7_2", 1e-12), ("germ_space", 1e-12)] {
        let get = |l: &str| lookup(&t, l, method).unwrap_or(0.0);
        let partial = get("P(S4 | S2 ∩ S1)") * get("P(S2 | S1)") * get("P(S1)");
        assert!(
            (get("P(partial success)") - partial).abs() < tolerance,
            "{method}"
        );
    }
    let t = project.csv(CHAPTER7_DEMO.probabilities);
    let get = |l: &str| lookup(&t, l, "algorithm_7_2").unwrap_or(0.0);
    // Eq 7-16.
    let eq_7_16 =
        get("P(RFP)") - get("P(RFP | NF1)") * get("P(NF1)") - get("P(RFP | NF2)") * get("P(NF2)")
            + get("P(RFP | NF2 ∩ NF1)") * get("P(NF2 | NF1)") * get("P(NF1)");
    assert!((get("P(success)") - eq_7_16).abs() < 1e-12);

    for fig in [FIG_7_7, FIG_7_12, FIG_8_2, FIG_8_5, FIG_8_8, FIG_8_13] {
        assert!(project.has_figure(fig), "{}", fig.id());
    }
    // The Monte Carlo table covers every row of Table 8-1 and success.
    let mc = project.csv(path_monte_carlo::COLLISION.table);
    assert_eq!(mc.len(), 1 + 16);
}

#[test]
fn chapter_8_section_reruns_byte_identically() {
    let (a, b) = (Project::new("det-a", 300), Project::new("det-b", 300));
    a.run();
    b.run();
    let (pa, pb) = (a.published(), b.published());
    assert!(!pa.is_empty());
    let differing: Vec<&String> = pa.keys().filter(|k| pa.get(*k) != pb.get(*k)).collect();
    assert!(differing.is_empty(), "differ: {differing:?}");
}
