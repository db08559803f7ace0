//! Engine behaviour on a small pipeline of test-only step kinds: ordering,
//! caching, invalidation of exactly the downstream steps, corruption recovery,
//! crash safety under SIGKILL, failure isolation and configuration errors.

mod common;

use mavpc_engine::{
    ConfigErrorKind, Engine, Freshness, InputSpec, Inputs, Outcome, OutputSpec, Outputs, Pipeline,
    Publish, Registry, RunOptions, RunSummary, SilentReporter, Step, StepContext,
};
use mavpc_render::figures::{Figure, Panel, Series};
use mavpc_render::tables::Table;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

mavpc_engine::step_params! {
    /// Parameters of `scale`.
    pub struct ScaleParams {
        /// Multiplier.
        factor: f64 = 1.0, unit "1";
        /// Published table id.
        table_id: String = "table_scaled".into(), unit "";
    }
}

/// Reads a number from a text file and multiplies it.
struct Scale;
impl Step for Scale {
    type Params = ScaleParams;
    const KIND: &'static str = "scale";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "multiply the number in a file";
    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::file("data", &["txt"], "a number")]
    }
    fn outputs(p: &ScaleParams) -> Vec<OutputSpec> {
        vec![
            OutputSpec::internal("number", "the product"),
            OutputSpec::new(
                "table",
                Publish::Table(p.table_id.clone()),
                "the product as a table",
            ),
        ]
    }
    fn run(p: &ScaleParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let f = inputs.file("data")?;
        let x: f64 = f
            .text()?
            .trim()
            .parse()
            .map_err(|e| anyhow::anyhow!("{}: not a number ({e})", f.path))?;
        let mut t = Table::new("scaled", &["value"]);
        t.push(vec![(x * p.factor).into()]);
        let mut out = Outputs::new();
        out.value("number", &(x * p.factor))?;
        out.table("table", t);
        Ok(out)
    }
}

mavpc_engine::step_params! {
    /// Parameters of `sum`.
    pub struct SumParams {}
}

/// Adds upstream numbers.
struct Sum;
impl Step for Sum {
    type Params = SumParams;
    const KIND: &'static str = "sum";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "add numbers";
    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact("parts", "numbers").many()]
    }
    fn outputs(_: &SumParams) -> Vec<OutputSpec> {
        vec![OutputSpec::model("eq_total", "the sum")]
    }
    fn run(_: &SumParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let total: f64 = inputs
            .artifacts("parts")
            .iter()
            .map(|a| a.decode::<f64>())
            .sum::<anyhow::Result<f64>>()?;
        let mut out = Outputs::new();
        out.value("eq_total", &serde_json::json!({ "total": total }))?;
        Ok(out)
    }
}

mavpc_engine::step_params! {
    /// Parameters of `slow`.
    pub struct SlowParams {
        /// How long to work.
        millis: u64 = 0, unit "ms";
        /// A file created when the work starts (lets a test kill the run mid-step).
        marker: String = String::new(), unit "";
    }
}

/// Plots its input after a delay.
struct Slow;
impl Step for Slow {
    type Params = SlowParams;
    const KIND: &'static str = "slow";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "plot after a delay";
    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact("source", "a model with `total`")]
    }
    fn outputs(_: &SlowParams) -> Vec<OutputSpec> {
        vec![
            OutputSpec::figure("fig_9_1", "a figure"),
            OutputSpec::new(
                "summary",
                Publish::Results("SUMMARY.md".into()),
                "a document",
            ),
        ]
    }
    fn run(p: &SlowParams, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs> {
        let v: serde_json::Value = inputs.value("source")?;
        let total = v["total"].as_f64().unwrap_or(f64::NAN);
        if !p.marker.is_empty() {
            std::fs::write(&p.marker, b"started")?;
        }
        ctx.set_work(10, "chunks");
        for _ in 0..10 {
            std::thread::sleep(std::time::Duration::from_millis(p.millis / 10));
            ctx.advance(1);
        }
        let x: Vec<f64> = (0..20).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|t| total * (t / 5.0).sin()).collect();
        let fig = Figure::single(
            "test",
            Panel::new("total", "t (s)", "y").with(Series::line("y", &x, &y)),
        );
        let mut out = Outputs::new();
        out.figure("fig_9_1", fig);
        out.text("summary", format!("total = {total}\n"));
        Ok(out)
    }
}

mavpc_engine::step_params! {
    /// Parameters of `fail`.
    pub struct FailParams {}
}

/// Always fails.
struct Fail;
impl Step for Fail {
    type Params = FailParams;
    const KIND: &'static str = "fail";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str = "fail";
    fn inputs() -> Vec<InputSpec> {
        vec![]
    }
    fn outputs(_: &FailParams) -> Vec<OutputSpec> {
        vec![OutputSpec::internal("nothing", "never produced")]
    }
    fn run(_: &FailParams, _: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        anyhow::bail!("deliberate failure")
    }
}

fn registry() -> Registry {
    let mut r = Registry::new();
    r.register::<Scale>()
        .register::<Sum>()
        .register::<Slow>()
        .register::<Fail>();
    r
}

const PIPELINE: &str = "\
steps:
  a:
    kind: scale
    inputs:
      data: data/a.txt
    params:
      factor: 2.0
      table_id: table_a
  b:
    kind: scale
    inputs:
      data: data/b.txt
    params:
      factor: 3.0
      table_id: table_b
  total:
    kind: sum
    inputs:
      parts: [a.number, b.number]
  plot:
    kind: slow
    inputs:
      source: total.eq_total
    params:
      millis: MILLIS
      marker: MARKER
  lone:
    kind: scale
    inputs:
      data: data/lone.txt
    params:
      table_id: table_lone
";

struct Project {
    dir: PathBuf,
    _scratch: tempfile::TempDir,
}

impl Project {
    fn new(tag: &str, millis: u64, marker: &str) -> Self {
        let scratch = common::scratch_dir(&format!("engine-{tag}"));
        let dir = scratch.path().to_path_buf();
        std::fs::create_dir_all(dir.join("data")).unwrap();
        std::fs::write(dir.join("data/a.txt"), "1.5\n").unwrap();
        std::fs::write(dir.join("data/b.txt"), "4\n").unwrap();
        std::fs::write(dir.join("data/lone.txt"), "7\n").unwrap();
        let text = PIPELINE
            .replace("MILLIS", &millis.to_string())
            .replace("MARKER", &format!("\"{marker}\""));
        std::fs::write(dir.join("pipeline.yaml"), text).unwrap();
        Self {
            dir,
            _scratch: scratch,
        }
    }

    /// The cache object behind a published file, found through the manifest.
    fn cache_object(&self, published: &str) -> PathBuf {
        let manifest: serde_json::Value =
            serde_json::from_slice(&std::fs::read(self.dir.join("results/manifest.json")).unwrap())
                .unwrap();
        let hash = manifest["artifacts"][published]["hash"].as_str().unwrap();
        self.dir
            .join("results/.cache/objects")
            .join(&hash[..2])
            .join(hash)
    }

    fn pipeline(&self) -> Pipeline {
        Pipeline::load(&self.dir.join("pipeline.yaml"), &registry()).unwrap()
    }

    fn run_with(&self, options: RunOptions) -> RunSummary {
        let p = self.pipeline();
        Engine::new(&p)
            .run(&options, &SilentReporter)
            .unwrap_or_else(|e| panic!("run failed: {e:#}"))
    }

    fn run(&self) -> RunSummary {
        self.run_with(RunOptions::default())
    }

    /// Every published file (outside the cache) with its bytes; the manifest
    /// without the measured step costs, which differ between runs.
    fn published(&self) -> BTreeMap<String, Vec<u8>> {
        let mut files = common::published_files(&self.dir, &[]);
        if let Some(m) = files.get_mut("results/manifest.json") {
            let mut v: serde_json::Value = serde_json::from_slice(m).unwrap();
            for step in v["steps"].as_object_mut().unwrap().values_mut() {
                step.as_object_mut().unwrap().remove("cost");
            }
            *m = serde_json::to_vec_pretty(&v).unwrap();
        }
        files
    }

    fn manifest_bytes(&self) -> Vec<u8> {
        std::fs::read(self.dir.join("results/manifest.json")).unwrap()
    }
}

/// Asserts two file sets are identical, naming the files that differ.
fn assert_same_files(a: &BTreeMap<String, Vec<u8>>, b: &BTreeMap<String, Vec<u8>>, what: &str) {
    let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    let differing: Vec<&&String> = keys.iter().filter(|k| a.get(**k) != b.get(**k)).collect();
    assert!(
        differing.is_empty(),
        "{what}: these files differ: {differing:?}"
    );
}

fn ran(summary: &RunSummary) -> Vec<&str> {
    summary
        .outcomes
        .iter()
        .filter(|(_, o)| matches!(o, Outcome::Ran { .. }))
        .map(|(n, _)| n.as_str())
        .collect()
}

#[test]
fn first_run_runs_everything_in_order_and_rerun_is_all_cached() {
    let project = Project::new("rerun", 0, "");
    let first = project.run();
    assert_eq!(ran(&first), vec!["a", "b", "total", "plot", "lone"]);
    let files = project.published();
    for f in [
        "results/tables/table_a.csv",
        "results/tables/table_a.md",
        "results/tables/table_a.tex",
        "results/models/eq_total.json",
        "paper_figures/fig_9_1.png",
        "paper_figures/fig_9_1.svg",
        "results/figures/fig_9_1.csv",
        "results/figures/fig_9_1.json",
        "paper_figures/README.md",
        "results/SUMMARY.md",
        "results/artifacts/a/number.json",
        "results/manifest.json",
    ] {
        assert!(
            files.contains_key(f),
            "{f} not published; have {:?}",
            files.keys()
        );
    }
    assert_eq!(
        files["results/models/eq_total.json"],
        b"{\n  \"total\": 15.0\n}\n"
    );

    let manifest = project.manifest_bytes();
    let second = project.run();
    assert!(ran(&second).is_empty(), "rerun ran {:?}", ran(&second));
    assert!(
        project.manifest_bytes() == manifest,
        "the manifest of a no-op run is unchanged"
    );
    assert!(second.outcomes.iter().all(|(_, o)| *o == Outcome::Cached));
    assert_same_files(
        &project.published(),
        &files,
        "a cached rerun must leave byte-identical outputs",
    );

    let status = Engine::new(&project.pipeline()).status(&[], false).unwrap();
    assert!(status
        .steps
        .iter()
        .all(|(_, f)| matches!(f, Freshness::Fresh { .. })));
}

#[test]
fn editing_an_input_file_reruns_exactly_its_downstream() {
    let project = Project::new("input", 0, "");
    project.run();
    std::fs::write(project.dir.join("data/a.txt"), "2.5\n").unwrap();

    let status = Engine::new(&project.pipeline()).status(&[], false).unwrap();
    let reasons: BTreeMap<&str, &Freshness> =
        status.steps.iter().map(|(n, f)| (n.as_str(), f)).collect();
    match reasons["a"] {
        Freshness::Stale { reasons } => {
            assert_eq!(reasons, &vec!["input file `data/a.txt` changed".to_owned()])
        }
        other => panic!("a should be stale, is {other:?}"),
    }
    match reasons["total"] {
        Freshness::Stale { reasons } => assert!(
            reasons.iter().any(|r| r == "upstream `a` is stale"),
            "{reasons:?}"
        ),
        other => panic!("total should be stale, is {other:?}"),
    }
    assert!(matches!(reasons["b"], Freshness::Fresh { .. }));
    assert!(matches!(reasons["lone"], Freshness::Fresh { .. }));

    let summary = project.run();
    assert_eq!(ran(&summary), vec!["a", "total", "plot"]);
    let files = project.published();
    assert_eq!(
        files["results/models/eq_total.json"],
        b"{\n  \"total\": 17.0\n}\n"
    );
}

#[test]
fn editing_a_param_reruns_that_step_and_its_dependents() {
    let project = Project::new("param", 0, "");
    project.run();
    let yaml = std::fs::read_to_string(project.dir.join("pipeline.yaml")).unwrap();
    std::fs::write(
        project.dir.join("pipeline.yaml"),
        yaml.replace("factor: 3.0", "factor: 5.0"),
    )
    .unwrap();
    let status = Engine::new(&project.pipeline()).status(&[], false).unwrap();
    let b = status.steps.iter().find(|(n, _)| n == "b").unwrap();
    match &b.1 {
        Freshness::Stale { reasons } => {
            assert_eq!(reasons, &vec!["param `factor`: 3.0 → 5.0".to_owned()])
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(ran(&project.run()), vec!["b", "total", "plot"]);
}

#[test]
fn a_changed_input_that_reproduces_the_same_artifact_stops_invalidation() {
    let project = Project::new("cutoff", 0, "");
    project.run();
    // Same number, different bytes: `b` reruns, but its artifact is identical.
    std::fs::write(project.dir.join("data/b.txt"), "4.0\n").unwrap();
    assert_eq!(ran(&project.run()), vec!["b"]);
}

#[test]
fn deleted_published_files_are_restored_and_corrupted_objects_rebuilt() {
    let project = Project::new("corrupt", 0, "");
    project.run();
    let reference = project.published();

    // A deleted published file is restored from the cache without rerunning.
    std::fs::remove_file(project.dir.join("results/tables/table_b.csv")).unwrap();
    let summary = project.run();
    assert!(ran(&summary).is_empty());
    assert_same_files(&project.published(), &reference, "restored outputs");

    // A corrupted cache object makes its step rerun and rebuild it.
    let object = project.cache_object("results/tables/table_b.csv");
    let mut bytes = std::fs::read(&object).unwrap();
    bytes[0] ^= 0x20;
    std::fs::write(&object, &bytes).unwrap();
    // Same size, other content: caught by the hash, and rebuilt from the
    // published file, whose hash matches the manifest, without rerunning.
    assert!(ran(&project.run()).is_empty());
    assert_eq!(std::fs::read(&object).unwrap()[0], bytes[0] ^ 0x20);
    // With the published copy damaged too, the step reruns.
    std::fs::write(&object, &bytes).unwrap();
    let published = project.dir.join("results/tables/table_b.csv");
    std::fs::write(&published, "edited\n").unwrap();
    let status = Engine::new(&project.pipeline()).status(&[], false).unwrap();
    match &status.steps.iter().find(|(n, _)| n == "b").unwrap().1 {
        Freshness::Stale { reasons } => assert!(reasons[0].contains("corrupted"), "{reasons:?}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(ran(&project.run()), vec!["b"]);
    assert_same_files(&project.published(), &reference, "restored outputs");

    // So does a deleted one.
    std::fs::remove_file(&object).unwrap();
    std::fs::write(&published, "edited\n").unwrap();
    assert_eq!(ran(&project.run()), vec!["b"]);
    assert_same_files(&project.published(), &reference, "restored outputs");
}

#[test]
fn parallel_and_serial_runs_agree_and_force_reruns() {
    let serial = Project::new("serial", 0, "");
    serial.run_with(RunOptions {
        jobs: 1,
        ..Default::default()
    });
    let parallel = Project::new("parallel", 0, "");
    parallel.run_with(RunOptions {
        jobs: 4,
        ..Default::default()
    });
    assert_same_files(
        &serial.published(),
        &parallel.published(),
        "serial vs parallel",
    );

    let forced = parallel.run_with(RunOptions {
        force: vec!["b".into()],
        ..Default::default()
    });
    assert_eq!(
        ran(&forced),
        vec!["b"],
        "forcing b reproduces its artifact, so total stays cached"
    );
    let only = parallel.run_with(RunOptions {
        only: vec!["total".into()],
        force_all: true,
        ..Default::default()
    });
    assert_eq!(ran(&only), vec!["a", "b", "total"]);
}

#[test]
fn a_failing_step_stops_only_its_dependents() {
    let project = Project::new("failure", 0, "");
    let yaml = std::fs::read_to_string(project.dir.join("pipeline.yaml")).unwrap();
    let yaml = yaml.replace(
        "  total:\n    kind: sum\n    inputs:\n      parts: [a.number, b.number]",
        "  broken:\n    kind: fail\n  total:\n    kind: sum\n    inputs:\n      parts: [a.number, b.number, broken.nothing]",
    );
    std::fs::write(project.dir.join("pipeline.yaml"), yaml).unwrap();
    let summary = project.run();
    let outcome = |name: &str| {
        summary
            .outcomes
            .iter()
            .find(|(n, _)| n == name)
            .unwrap()
            .1
            .clone()
    };
    assert!(
        matches!(outcome("broken"), Outcome::Failed { message } if message.contains("deliberate failure"))
    );
    assert!(matches!(outcome("total"), Outcome::Skipped { upstream } if upstream == "broken"));
    assert!(matches!(outcome("plot"), Outcome::Skipped { .. }));
    assert!(matches!(outcome("lone"), Outcome::Ran { .. }));
    assert!(matches!(outcome("a"), Outcome::Ran { .. }));
    assert_eq!(summary.failed(), vec!["broken", "total", "plot"]);
    let files = project.published();
    assert!(!files.contains_key("results/models/eq_total.json"));
    assert!(files.contains_key("results/tables/table_lone.csv"));
}

/// Environment variable that turns the kill test into its own child process.
const CHILD: &str = "MAVPC_ENGINE_KILL_CHILD";

#[test]
fn kill_child_process() {
    // Only meaningful as the child of `a_run_killed_mid_step_recovers_bit_identically`.
    let Ok(dir) = std::env::var(CHILD) else {
        return;
    };
    let p = Pipeline::load(&Path::new(&dir).join("pipeline.yaml"), &registry()).unwrap();
    Engine::new(&p)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
}

#[test]
fn a_run_killed_mid_step_recovers_bit_identically() {
    let reference = Project::new("kill-reference", 200, "");
    reference.run();

    let marker_dir = common::scratch_dir("kill-marker");
    let marker = marker_dir.path().join("marker");
    let project = Project::new("kill", 3000, marker.to_str().unwrap());
    let mut child = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "kill_child_process",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD, &project.dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !marker.exists() {
        assert!(
            t0.elapsed().as_secs() < 60,
            "the child never reached the slow step"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    let _ = std::fs::remove_file(&marker);

    // The killed step left nothing a later run would trust.
    let status = Engine::new(&project.pipeline()).status(&[], false).unwrap();
    assert!(matches!(
        status.steps.iter().find(|(n, _)| n == "plot").unwrap().1,
        Freshness::Stale { .. }
    ));
    assert!(!project.dir.join("paper_figures/fig_9_1.png").exists());

    // Rerun (quickly) and compare with the uninterrupted run.
    let yaml = std::fs::read_to_string(project.dir.join("pipeline.yaml")).unwrap();
    let yaml = yaml
        .replace("millis: 3000", "millis: 200")
        .replace(&format!("marker: \"{}\"", marker.display()), "marker: \"\"");
    std::fs::write(project.dir.join("pipeline.yaml"), yaml).unwrap();
    let summary = project.run();
    assert_eq!(ran(&summary), vec!["plot"], "only the killed step reruns");
    assert_same_files(
        &project.published(),
        &reference.published(),
        "killed and rerun vs uninterrupted",
    );
    let tmp = std::fs::read_dir(project.dir.join("results/.cache/tmp"))
        .unwrap()
        .count();
    assert_eq!(tmp, 0, "temporary files are cleared");
}

/// Parses `yaml` in a project that has data/a.txt and returns the error.
fn config_error(yaml: &str) -> mavpc_engine::ConfigError {
    let project = Project::new("config", 0, "");
    std::fs::write(project.dir.join("bad.yaml"), yaml).unwrap();
    match Pipeline::load(&project.dir.join("bad.yaml"), &registry()) {
        Ok(_) => panic!("expected an error for:\n{yaml}"),
        Err(e) => e,
    }
}

#[test]
fn malformed_pipelines_get_specific_located_errors() {
    let cases: Vec<(&str, ConfigErrorKind, Option<usize>, &str)> = vec![
        (
            "steps:\n  a:\n    kind: scale\n    inputs: {data: data/a.txt}\nextra: 1\n",
            ConfigErrorKind::Syntax,
            Some(5),
            "unknown field `extra`",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    input: {data: data/a.txt}\n",
            ConfigErrorKind::Syntax,
            Some(4),
            "unknown field `input`",
        ),
        (
            "steps:\n  a:\n    kind: scael\n",
            ConfigErrorKind::UnknownKind,
            Some(3),
            "unknown step kind `scael` (did you mean `scale`?)",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs:\n      data: data/missing.txt\n",
            ConfigErrorKind::MissingFile,
            Some(5),
            "file `data/missing.txt` does not exist",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs:\n      data: data/a.txt\n    params:\n      factor: two\n",
            ConfigErrorKind::Params,
            Some(7),
            "invalid type: string \"two\", expected f64",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs:\n      data: data/a.txt\n    params:\n      factr: 2\n",
            ConfigErrorKind::Params,
            Some(7),
            "unknown field `factr`",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs: {data: data/a.txt}\n  a:\n    kind: sum\n",
            ConfigErrorKind::DuplicateStep,
            Some(5),
            "duplicate step name `a` (first defined on line 2)",
        ),
        (
            "steps:\n  x:\n    kind: sum\n    inputs:\n      parts: [y.eq_total]\n  y:\n    kind: sum\n    inputs:\n      parts: [x.eq_total]\n",
            ConfigErrorKind::Cycle,
            Some(4),
            "the steps form a cycle",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs: {data: data/a.txt}\n  t:\n    kind: sum\n    inputs:\n      parts: [a.numbr]\n",
            ConfigErrorKind::BadReference,
            Some(8),
            "step `a` has no artifact `numbr` (did you mean `number`?)",
        ),
        (
            "steps:\n  t:\n    kind: sum\n",
            ConfigErrorKind::MissingInput,
            Some(2),
            "required input `parts` is not given",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs:\n      data: data/a.txt\n      extra: data/a.txt\n",
            ConfigErrorKind::UnknownInput,
            Some(6),
            "has no input `extra`",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs: {data: data/a.txt}\n  b:\n    kind: scale\n    inputs: {data: data/a.txt}\n",
            ConfigErrorKind::DuplicateOutput,
            Some(5),
            "publishes `results/tables/table_scaled.csv`, which step `a` publishes too",
        ),
        (
            "steps:\n  a:\n    kind: scale\n    inputs:\n      data: a.number\n",
            ConfigErrorKind::WrongInputType,
            Some(5),
            "names an artifact of step `a`, but this input takes files",
        ),
        (
            "steps:\n\ta:\n    kind: scale\n",
            ConfigErrorKind::Syntax,
            Some(2),
            "tabs disallowed",
        ),
        ("steps: [1, 2]\n", ConfigErrorKind::Syntax, Some(1), "expected a mapping"),
    ];
    for (yaml, kind, line, needle) in cases {
        let e = config_error(yaml);
        assert_eq!(e.kind, kind, "wrong kind for:\n{yaml}\ngot: {e}");
        assert_eq!(e.line, line, "wrong line for:\n{yaml}\ngot: {e}");
        assert!(
            e.to_string().contains(needle),
            "message for:\n{yaml}\nis: {e}\nexpected to contain: {needle}"
        );
        assert!(
            e.to_string().starts_with(&e.file),
            "the message names the file: {e}"
        );
    }
}

/// Copies the project without its cache, as `git clone` would give it.
fn clone_without_cache(from: &Project, tag: &str) -> Project {
    let to = Project::new(tag, 0, "");
    std::fs::remove_dir_all(&to.dir).unwrap();
    common::copy_dir(&from.dir, &to.dir);
    std::fs::remove_dir_all(to.dir.join("results/.cache")).unwrap();
    to
}

fn overridden(project: &Project, set: &[&str], results: Option<&str>) -> Pipeline {
    Pipeline::load_with(
        &project.dir.join("pipeline.yaml"),
        &registry(),
        &mavpc_engine::Overrides {
            set: set.iter().map(|s| s.to_string()).collect(),
            results: results.map(|r| project.dir.join(r)),
        },
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_fresh_clone_is_fresh_and_one_set_reruns_exactly_its_downstream() {
    let original = Project::new("lock", 0, "");
    original.run();
    let clone = clone_without_cache(&original, "lock-clone");
    let committed = clone.published();
    let manifest = clone.manifest_bytes();

    let status = Engine::new(&clone.pipeline()).status(&[], false).unwrap();
    for (name, f) in &status.steps {
        assert!(matches!(f, Freshness::Fresh { .. }), "{name}: {f:?}");
    }
    let summary = clone.run();
    assert!(ran(&summary).is_empty(), "ran {:?}", ran(&summary));
    assert_same_files(&clone.published(), &committed, "a no-op run in a clone");
    assert!(
        clone.manifest_bytes() == manifest,
        "the clone's manifest is unchanged"
    );

    // An override reruns exactly its downstream, publishing elsewhere.
    let p = overridden(&clone, &["b.factor=5"], Some("experiments/b5"));
    let summary = Engine::new(&p)
        .run(&RunOptions::default(), &SilentReporter)
        .unwrap();
    assert_eq!(ran(&summary), vec!["b", "total", "plot"]);
    assert_same_files(&clone.published(), &committed, "the committed outputs");
    let exp = |f: &str| std::fs::read_to_string(clone.dir.join("experiments/b5").join(f));
    assert_eq!(
        exp("models/eq_total.json").unwrap(),
        "{\n  \"total\": 23.0\n}\n"
    );
    assert!(
        exp("tables/table_lone.csv").is_ok(),
        "cached steps are published too"
    );
    let manifest: serde_json::Value = serde_json::from_str(&exp("manifest.json").unwrap()).unwrap();
    assert_eq!(manifest["overrides"], serde_json::json!(["b.factor=5"]));
    assert_eq!(manifest["steps"]["b"]["params"]["factor"], 5.0);
}

#[test]
fn an_edited_committed_file_makes_its_step_stale_in_a_clone() {
    let original = Project::new("lock-edit", 0, "");
    original.run();
    let clone = clone_without_cache(&original, "lock-edit-clone");
    std::fs::write(clone.dir.join("results/tables/table_a.md"), "edited\n").unwrap();
    let status = Engine::new(&clone.pipeline()).status(&[], false).unwrap();
    let state = |n: &str| status.steps.iter().find(|(s, _)| s == n).unwrap().1.clone();
    match state("a") {
        Freshness::Stale { reasons } => assert_eq!(
            reasons,
            vec!["committed file `results/tables/table_a.md` differs from the manifest"]
        ),
        other => panic!("{other:?}"),
    }
    assert!(matches!(state("b"), Freshness::Fresh { .. }));
    // It reruns, reproduces its artifacts, and nothing downstream reruns.
    assert_eq!(ran(&clone.run()), vec!["a"]);
    assert_same_files(&clone.published(), &original.published(), "restored");
}

#[test]
fn set_overrides_are_type_checked_with_located_errors() {
    let project = Project::new("set", 0, "");
    let error = |set: &str| {
        Pipeline::load_with(
            &project.dir.join("pipeline.yaml"),
            &registry(),
            &mavpc_engine::Overrides {
                set: vec![set.to_owned()],
                results: None,
            },
        )
        .err()
        .unwrap_or_else(|| panic!("`{set}` accepted"))
        .to_string()
    };
    assert_eq!(
        error("b.factor=two"),
        "--set b.factor=two: steps.b.params.factor: invalid type: string \"two\", expected f64 \
         (see `mavpc steps scale` for the parameters)"
    );
    let unknown = error("b.fctor=2");
    assert!(
        unknown.starts_with("--set b.fctor=2: steps.b.params.fctor: unknown field `fctor`"),
        "{unknown}"
    );
    assert!(error("bb.factor=2").contains("no step `bb` (did you mean `b`?)"));
    assert!(error("b=2").contains("expected STEP.KEY=VALUE"));
    // Values are YAML: a list, a quoted string.
    let p = overridden(&project, &["b.factor=2.5", "b.table_id='table_x'"], None);
    let b = &p.steps[p.index_of("b").unwrap()];
    assert_eq!(b.params["factor"], 2.5);
    assert_eq!(b.params["table_id"], "table_x");
}

#[test]
fn downstream_selects_a_step_its_dependents_and_what_they_need() {
    let project = Project::new("downstream", 0, "");
    let summary = project.run_with(RunOptions {
        downstream: vec!["total".into()],
        ..Default::default()
    });
    let considered: Vec<&str> = summary.outcomes.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(considered, vec!["a", "b", "total", "plot"]);
}

#[test]
fn the_committed_pipeline_schema_is_current_and_admits_the_shipped_pipeline() {
    let schema = mavpc_engine::schema::pipeline_schema(&mavpc::registry());
    let expected = serde_json::to_string_pretty(&schema).unwrap() + "\n";
    let committed =
        std::fs::read_to_string(common::repo().join("pipeline.schema.json")).unwrap_or_default();
    assert!(
        committed == expected,
        "pipeline.schema.json is stale: run `mavpc schema > pipeline.schema.json`"
    );
    // Every step of pipeline.yaml matches its kind's schema by key, and every
    // enum-valued parameter it sets is one of the listed variants.
    let text = std::fs::read_to_string(common::repo().join("pipeline.yaml")).unwrap();
    let pipeline: mavpc_yaml::JsonImage = mavpc_yaml::from_str(&text).unwrap();
    let kinds = schema["properties"]["steps"]["additionalProperties"]["oneOf"]
        .as_array()
        .unwrap();
    for (name, step) in pipeline.0["steps"].as_object().unwrap() {
        let kind = kinds
            .iter()
            .find(|k| k["properties"]["kind"]["const"] == step["kind"])
            .unwrap_or_else(|| panic!("{name}: kind not in the schema"));
        let declared = &kind["properties"]["params"]["properties"];
        for (key, value) in step["params"].as_object().into_iter().flatten() {
            let p = &declared[key];
            assert!(!p.is_null(), "{name}.params.{key} not in the schema");
            if let Some(variants) = p["enum"].as_array() {
                assert!(variants.contains(value), "{name}.params.{key} = {value}");
            }
        }
    }
}

#[test]
fn an_object_corrupted_in_place_with_its_size_and_mtime_kept_is_caught() {
    let project = Project::new("stat", 0, "");
    project.run();
    project.run(); // the second run trusts fingerprints recorded by the first
    let reference = project.published();
    let object = project.cache_object("results/tables/table_b.csv");
    // The object and its published copy, each flipped in one byte with the
    // size and modification time put back.
    for path in [object, project.dir.join("results/tables/table_b.csv")] {
        let mtime = std::fs::metadata(&path).unwrap().modified().unwrap();
        let mut bytes = std::fs::read(&path).unwrap();
        bytes[0] ^= 0x20;
        std::fs::write(&path, &bytes).unwrap();
        let f = std::fs::File::options().write(true).open(&path).unwrap();
        f.set_modified(mtime).unwrap();
        assert_eq!(std::fs::metadata(&path).unwrap().modified().unwrap(), mtime);
    }
    let status = Engine::new(&project.pipeline()).status(&[], false).unwrap();
    match &status.steps.iter().find(|(n, _)| n == "b").unwrap().1 {
        Freshness::Stale { reasons } => assert!(reasons[0].contains("corrupted"), "{reasons:?}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(ran(&project.run()), vec!["b"]);
    assert_same_files(&project.published(), &reference, "restored outputs");
    // `--verify` hashes everything, and finds all intact now.
    let verified = project.run_with(RunOptions {
        verify: true,
        ..Default::default()
    });
    assert!(ran(&verified).is_empty());
}
