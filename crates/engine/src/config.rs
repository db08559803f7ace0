//! pipeline.yaml: its format, and validation into a runnable [`Pipeline`].
//!
//! ```yaml
//! steps:
//!   static_tunnel:                       # the step's name (unique)
//!     kind: static_tunnel                # a registered step kind (`mavpc steps`)
//!     inputs:
//!       data: data/tunnel/static_rmit.csv  # a file or glob, relative to this file
//!     params: {}                         # typed; every key has a default
//!   avl_scaling:
//!     kind: avl_scaling
//!     inputs:
//!       regression: dynamic_sweep.model  # an artifact of another step
//!       avl: data/avl/genmav.yaml
//! ```
//!
//! Optional top-level keys: `results_dir` (default `results`) and
//! `figures_dir` (default `paper_figures`). The DAG follows from the artifact
//! references; nothing else wires it.

use super::dag;
use super::ids::OutputSpec;
use super::publish::Layout;
use super::step::{Accepts, BoundRun, InputSpec, Prepared, Registry, StepKind};
use mavpc_yaml::{JsonImage, OrderedMap};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

/// What went wrong in a pipeline file, and where.
#[derive(Debug)]
pub struct ConfigError {
    /// The pipeline file as the user named it.
    pub file: String,
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// YAML key path, e.g. `steps.avl_scaling.inputs.regression`.
    pub key: String,
    pub kind: ConfigErrorKind,
    pub message: String,
}

/// The classes of pipeline errors (tests and callers match on these).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConfigErrorKind {
    Unreadable,
    Syntax,
    UnknownKind,
    DuplicateStep,
    UnknownInput,
    MissingInput,
    MissingFile,
    BadReference,
    WrongInputType,
    Params,
    Cycle,
    DuplicateOutput,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        if !self.key.is_empty() {
            write!(f, ": {}", self.key)?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for ConfigError {}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPipeline {
    #[serde(default)]
    results_dir: Option<String>,
    #[serde(default)]
    figures_dir: Option<String>,
    steps: OrderedMap<RawStep>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStep {
    kind: String,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    inputs: OrderedMap<OneOrMany>,
    #[serde(default)]
    params: JsonImage,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum OneOrMany {
    One(String),
    Many(Vec<String>),
}

/// Where an input comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// A file, relative to the project root with `/` separators.
    File(String),
    /// Artifact `name` of step number `step`.
    Artifact { step: usize, name: String },
}

/// The sources bound to one input slot.
#[derive(Debug, Clone)]
pub struct SlotBinding {
    pub slot: String,
    /// The sources as written in the pipeline file (globs unexpanded).
    pub written: Vec<String>,
    pub sources: Vec<Source>,
}

/// One configured step.
pub struct StepInstance {
    pub name: String,
    pub kind: &'static str,
    pub version: u32,
    /// Whether the step's key includes the publication directories.
    pub reads_layout: bool,
    pub description: Option<String>,
    /// Canonical parameters (typed, defaults filled in).
    pub params: serde_json::Value,
    pub outputs: Vec<OutputSpec>,
    pub inputs: Vec<SlotBinding>,
    pub run: BoundRun,
    /// Line of the step's name in the pipeline file.
    pub line: Option<usize>,
}

impl StepInstance {
    /// Indices of the steps this one consumes artifacts from (sorted, unique).
    pub fn upstream(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .inputs
            .iter()
            .flat_map(|b| &b.sources)
            .filter_map(|s| match s {
                Source::Artifact { step, .. } => Some(*step),
                Source::File(_) => None,
            })
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// Every input file (project-relative).
    pub fn input_files(&self) -> Vec<&str> {
        self.inputs
            .iter()
            .flat_map(|b| &b.sources)
            .filter_map(|s| match s {
                Source::File(f) => Some(f.as_str()),
                Source::Artifact { .. } => None,
            })
            .collect()
    }
}

/// What the command line changes on top of the pipeline file.
#[derive(Debug, Clone, Default)]
pub struct Overrides {
    /// `STEP.KEY=VALUE` (KEY may be a dotted path into the step's params; VALUE
    /// is YAML: `7`, `[2, 1, 1]`, `thesis`).
    pub set: Vec<String>,
    /// Publish into this directory (figures in its `paper_figures/`) instead of
    /// the pipeline's; the cache stays the pipeline's.
    pub results: Option<PathBuf>,
}

/// A validated pipeline: steps in declaration order plus a topological order.
pub struct Pipeline {
    /// Directory of the pipeline file; input paths are relative to it.
    pub root: PathBuf,
    /// The pipeline file as the user named it (for messages).
    pub file: String,
    pub results_dir: PathBuf,
    pub figures_dir: PathBuf,
    /// The content-addressed store: the pipeline's own `results_dir/.cache`,
    /// shared by runs publishing elsewhere (`--results`).
    pub cache_dir: PathBuf,
    /// The `--set` overrides applied (recorded in the manifest).
    pub overrides: Vec<String>,
    pub steps: Vec<StepInstance>,
    /// Step indices in execution order.
    pub order: Vec<usize>,
}

impl Pipeline {
    /// Reads and validates a pipeline file against the registered step kinds.
    pub fn load(path: &Path, registry: &Registry) -> Result<Self, ConfigError> {
        Self::load_with(path, registry, &Overrides::default())
    }

    /// [`load`](Self::load) with command-line overrides.
    pub fn load_with(
        path: &Path,
        registry: &Registry,
        overrides: &Overrides,
    ) -> Result<Self, ConfigError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
            file: file.clone(),
            line: None,
            column: None,
            key: String::new(),
            kind: ConfigErrorKind::Unreadable,
            message: format!("cannot read the pipeline file: {e}"),
        })?;
        let root = path
            .parent()
            .map(|p| {
                if p.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    p
                }
            })
            .unwrap_or(Path::new("."))
            .to_path_buf();
        let mut pipeline = Self::parse_with(&text, &file, &root, registry, &overrides.set)?;
        if let Some(dir) = &overrides.results {
            pipeline.results_dir = dir.clone();
            pipeline.figures_dir = dir.join("paper_figures");
            pipeline.check_unique_outputs(&Locator {
                text: &text,
                file: &file,
            })?;
        }
        Ok(pipeline)
    }

    /// The manifest committed beside the cache: the lock file a fresh clone is
    /// checked against.
    pub fn lock_manifest(&self) -> PathBuf {
        self.cache_dir
            .parent()
            .unwrap_or(&self.results_dir)
            .join("manifest.json")
    }

    /// Validates pipeline text; `root` resolves input paths.
    pub fn parse(
        text: &str,
        file: &str,
        root: &Path,
        registry: &Registry,
    ) -> Result<Self, ConfigError> {
        Self::parse_with(text, file, root, registry, &[])
    }

    /// [`parse`](Self::parse) with `--set STEP.KEY=VALUE` overrides applied to
    /// the steps' params before they are type-checked.
    pub fn parse_with(
        text: &str,
        file: &str,
        root: &Path,
        registry: &Registry,
        set: &[String],
    ) -> Result<Self, ConfigError> {
        let at = Locator { text, file };
        let mut raw = read_raw_pipeline(&at)?;
        let applied = set
            .iter()
            .map(|o| apply_override(&mut raw, o))
            .collect::<Result<Vec<_>, _>>()?;
        // First pass: kinds and parameters (outputs depend on parameters).
        let prepared = raw
            .steps
            .0
            .iter()
            .map(|(name, step)| {
                prepare_step(&at, registry, name, step).map_err(|e| blame_override(e, &applied))
            })
            .collect::<Result<Vec<_>, _>>()?;
        // Second pass: inputs, now that every step's outputs are known.
        let referents = Referents {
            names: raw.steps.0.iter().map(|(n, _)| n.as_str()).collect(),
            outputs: prepared
                .iter()
                .map(|(_, p)| p.outputs.iter().map(|o| o.name.clone()).collect())
                .collect(),
            root,
        };
        let key_lines = mavpc_yaml::KeyLines::new(text);
        let mut steps = Vec::with_capacity(prepared.len());
        for (index, ((name, step), (kind, p))) in raw.steps.0.iter().zip(prepared).enumerate() {
            let inputs = bind_inputs(&at, &referents, index, name, step, kind)?;
            steps.push(StepInstance {
                name: name.clone(),
                kind: kind.kind(),
                version: kind.version(),
                reads_layout: kind.reads_layout(),
                description: step.description.clone(),
                params: p.params,
                outputs: p.outputs,
                inputs,
                run: p.run,
                line: key_lines.line(&["steps", name]),
            });
        }
        let order = execution_order(&at, &steps)?;
        let dir = |d: &Option<String>, default: &str| root.join(d.as_deref().unwrap_or(default));
        let pipeline = Self {
            root: root.to_path_buf(),
            file: file.to_owned(),
            results_dir: dir(&raw.results_dir, "results"),
            figures_dir: dir(&raw.figures_dir, "paper_figures"),
            cache_dir: dir(&raw.results_dir, "results").join(".cache"),
            overrides: set.to_vec(),
            steps,
            order,
        };
        pipeline.check_unique_outputs(&at)?;
        Ok(pipeline)
    }

    /// Rejects two steps publishing the same path.
    fn check_unique_outputs(&self, at: &Locator) -> Result<(), ConfigError> {
        let layout = self.layout();
        let mut owners: BTreeMap<String, &str> = BTreeMap::new();
        for step in &self.steps {
            for out in &step.outputs {
                for path in layout.paths(&out.publish, &step.name, &out.name) {
                    if let Some(other) = owners.insert(path.clone(), &step.name) {
                        return Err(at.error(
                            ConfigErrorKind::DuplicateOutput,
                            &["steps", &step.name],
                            format!("publishes `{path}`, which step `{other}` publishes too"),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// The publication directories relative to the root.
    pub fn layout(&self) -> Layout {
        let rel = |p: &Path| normalize(&p.strip_prefix(&self.root).unwrap_or(p).to_string_lossy());
        Layout {
            results: rel(&self.results_dir),
            figures: rel(&self.figures_dir),
        }
    }

    /// Index of the step called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.steps.iter().position(|s| s.name == name)
    }
}

/// Builds errors located in the pipeline text (the line of their key path).
struct Locator<'a> {
    text: &'a str,
    file: &'a str,
}

impl Locator<'_> {
    fn error(&self, kind: ConfigErrorKind, key: &[&str], message: String) -> ConfigError {
        ConfigError {
            file: self.file.to_owned(),
            line: mavpc_yaml::KeyLines::new(self.text).line(key),
            column: None,
            key: key.join("."),
            kind,
            message,
        }
    }
}

/// What an input may refer to: the steps (by name, with the names of their
/// outputs) and the files under `root`.
struct Referents<'a> {
    names: Vec<&'a str>,
    outputs: Vec<Vec<String>>,
    root: &'a Path,
}

/// The pipeline file's YAML, with at least one step.
fn read_raw_pipeline(at: &Locator) -> Result<RawPipeline, ConfigError> {
    let raw: RawPipeline = mavpc_yaml::from_str(at.text).map_err(|e| {
        duplicate_step(at.text, at.file, &e).unwrap_or(ConfigError {
            file: at.file.to_owned(),
            line: e.line,
            column: e.column,
            key: String::new(),
            kind: ConfigErrorKind::Syntax,
            message: explain_syntax(&e.message),
        })
    })?;
    if raw.steps.0.is_empty() {
        return Err(at.error(
            ConfigErrorKind::Syntax,
            &["steps"],
            "no steps are defined".into(),
        ));
    }
    Ok(raw)
}

/// An applied `--set`: as written, and the key path it sets
/// (`steps.STEP.params.KEY…`).
struct Applied<'a> {
    written: &'a str,
    key: Vec<String>,
}

/// Sets `STEP.KEY=VALUE` in the raw pipeline; VALUE is read as YAML.
fn apply_override<'a>(raw: &mut RawPipeline, written: &'a str) -> Result<Applied<'a>, ConfigError> {
    let error = |kind, key: String, message: String| ConfigError {
        file: format!("--set {written}"),
        line: None,
        column: None,
        key,
        kind,
        message,
    };
    let (path, value) = written.split_once('=').ok_or_else(|| {
        error(
            ConfigErrorKind::Syntax,
            String::new(),
            "expected STEP.KEY=VALUE".into(),
        )
    })?;
    let mut keys = path.trim().split('.');
    let step_name = keys.next().unwrap_or_default();
    let params: Vec<&str> = keys.collect();
    if params.is_empty() || params.iter().any(|k| k.is_empty()) {
        return Err(error(
            ConfigErrorKind::Syntax,
            String::new(),
            "expected STEP.KEY=VALUE".into(),
        ));
    }
    let Some(step) = raw.steps.0.iter_mut().find(|(n, _)| n == step_name) else {
        let names: Vec<&str> = raw.steps.0.iter().map(|(n, _)| n.as_str()).collect();
        return Err(error(
            ConfigErrorKind::UnknownKind,
            format!("steps.{step_name}"),
            format!(
                "no step `{step_name}`{}; steps: {}",
                did_you_mean(step_name, &names),
                names.join(", ")
            ),
        ));
    };
    let parsed: JsonImage = mavpc_yaml::from_str(value).map_err(|e| {
        error(
            ConfigErrorKind::Params,
            format!("steps.{step_name}.params.{}", params.join(".")),
            format!("the value is not YAML: {}", e.message),
        )
    })?;
    let mut node = &mut step.1.params.0;
    for k in &params {
        if !node.is_object() {
            *node = serde_json::Value::Object(Default::default());
        }
        node = node
            .as_object_mut()
            .expect("made an object")
            .entry(k.to_string())
            .or_insert(serde_json::Value::Null);
    }
    *node = parsed.0;
    let mut key = vec![
        "steps".to_owned(),
        step_name.to_owned(),
        "params".to_owned(),
    ];
    key.extend(params.iter().map(|k| k.to_string()));
    Ok(Applied { written, key })
}

/// A parameter error at (or inside) a key some `--set` wrote names that
/// override instead of a line of the pipeline file.
fn blame_override(mut e: ConfigError, applied: &[Applied]) -> ConfigError {
    let culprit = applied.iter().rev().find(|a| {
        let k = a.key.join(".");
        let leaf = a.key.last().map_or("", String::as_str);
        e.key == k
            || e.key.starts_with(&format!("{k}."))
            || (k.starts_with(&format!("{}.", e.key)) && e.message.contains(&format!("`{leaf}`")))
    });
    if let Some(a) = culprit {
        e.file = format!("--set {}", a.written);
        e.line = None;
        e.column = None;
    }
    e
}

/// One step's registered kind and its typed parameters (which fix its outputs).
fn prepare_step<'r>(
    at: &Locator,
    registry: &'r Registry,
    name: &str,
    step: &RawStep,
) -> Result<(&'r dyn StepKind, Prepared), ConfigError> {
    if name.contains(['.', '/', '*']) || name.is_empty() {
        return Err(at.error(
            ConfigErrorKind::Syntax,
            &["steps", name],
            "step names may not be empty or contain `.`, `/` or `*`".into(),
        ));
    }
    let kind = registry.get(&step.kind).ok_or_else(|| {
        let known: Vec<&str> = registry.kinds().iter().map(|k| k.kind()).collect();
        at.error(
            ConfigErrorKind::UnknownKind,
            &["steps", name, "kind"],
            format!(
                "unknown step kind `{}`{}; registered kinds: {} (see `mavpc steps`)",
                step.kind,
                did_you_mean(&step.kind, &known),
                known.join(", ")
            ),
        )
    })?;
    let params = match &step.params.0 {
        serde_json::Value::Null => serde_json::Value::Object(Default::default()),
        v => v.clone(),
    };
    let prepared = kind.prepare(params).map_err(|e| {
        let mut key = vec!["steps", name, "params"];
        key.extend(e.path.iter().map(String::as_str));
        at.error(
            ConfigErrorKind::Params,
            &key,
            format!(
                "{} (see `mavpc steps {}` for the parameters)",
                e.message,
                kind.kind()
            ),
        )
    })?;
    Ok((kind, prepared))
}

/// The sources of every input of step number `index`; every required slot must be bound.
fn bind_inputs(
    at: &Locator,
    referents: &Referents,
    index: usize,
    name: &str,
    step: &RawStep,
    kind: &dyn StepKind,
) -> Result<Vec<SlotBinding>, ConfigError> {
    let specs = kind.inputs();
    let bindings = step
        .inputs
        .0
        .iter()
        .map(|(slot, value)| {
            let key = ["steps", name, "inputs", slot.as_str()];
            let spec = specs.iter().find(|s| s.name == slot).ok_or_else(|| {
                let slots: Vec<&str> = specs.iter().map(|s| s.name).collect();
                at.error(
                    ConfigErrorKind::UnknownInput,
                    &key,
                    format!(
                        "step kind `{}` has no input `{slot}`{}; its inputs are: {}",
                        kind.kind(),
                        did_you_mean(slot, &slots),
                        if slots.is_empty() {
                            "(none)".into()
                        } else {
                            slots.join(", ")
                        }
                    ),
                )
            })?;
            bind_slot(referents, index, name, slot, value, spec)
                .map_err(|(kind, message)| at.error(kind, &key, message))
        })
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(missing) = specs
        .iter()
        .find(|s| !s.optional && !bindings.iter().any(|b| b.slot == s.name))
    {
        return Err(at.error(
            ConfigErrorKind::MissingInput,
            &["steps", name, "inputs"],
            format!(
                "required input `{}` is not given ({})",
                missing.name, missing.doc
            ),
        ));
    }
    Ok(bindings)
}

/// The sources written for input `slot` of step number `index` (`name`), checked
/// against the slot's spec.
fn bind_slot(
    referents: &Referents,
    index: usize,
    name: &str,
    slot: &str,
    value: &OneOrMany,
    spec: &InputSpec,
) -> Result<SlotBinding, (ConfigErrorKind, String)> {
    let written: Vec<&str> = match value {
        OneOrMany::One(s) => vec![s.as_str()],
        OneOrMany::Many(v) => v.iter().map(String::as_str).collect(),
    };
    let mut sources = Vec::new();
    for w in &written {
        sources.extend(resolve_source(w, spec.accepts, referents)?);
    }
    if sources.is_empty() {
        return Err((
            ConfigErrorKind::MissingInput,
            "the input lists nothing".into(),
        ));
    }
    if !spec.many && sources.len() > 1 {
        return Err((
            ConfigErrorKind::WrongInputType,
            format!(
                "input `{slot}` takes exactly one source, got {}",
                sources.len()
            ),
        ));
    }
    if sources
        .iter()
        .any(|s| matches!(s, Source::Artifact { step, .. } if *step == index))
    {
        return Err((
            ConfigErrorKind::Cycle,
            format!("step `{name}` consumes its own artifact"),
        ));
    }
    Ok(SlotBinding {
        slot: slot.to_owned(),
        written: written.iter().map(|w| (*w).to_owned()).collect(),
        sources,
    })
}

/// The steps in execution order, or the cycle that prevents one.
fn execution_order(at: &Locator, steps: &[StepInstance]) -> Result<Vec<usize>, ConfigError> {
    let deps: Vec<Vec<usize>> = steps.iter().map(StepInstance::upstream).collect();
    dag::topological_order(&deps).map_err(|cycle| {
        let path: Vec<&str> = cycle.iter().map(|&i| steps[i].name.as_str()).collect();
        at.error(
            ConfigErrorKind::Cycle,
            &["steps", path[0], "inputs"],
            format!("the steps form a cycle: {}", path.join(" → ")),
        )
    })
}

/// Interprets one written input: `step.artifact`, `step.*`, or a path/glob.
fn resolve_source(
    written: &str,
    accepts: Accepts,
    referents: &Referents,
) -> Result<Vec<Source>, (ConfigErrorKind, String)> {
    let Referents {
        names,
        outputs,
        root,
    } = referents;
    let as_reference = written
        .split_once('.')
        .filter(|(step, _)| !written.contains('/') && names.contains(step));
    match (accepts, as_reference) {
        (Accepts::Artifact, Some((step, artifact))) => {
            let index = names.iter().position(|n| *n == step).expect("name checked above");
            let available = &outputs[index];
            if artifact == "*" {
                return Ok(available
                    .iter()
                    .map(|name| Source::Artifact {
                        step: index,
                        name: name.clone(),
                    })
                    .collect());
            }
            if !available.iter().any(|a| a == artifact) {
                let list: Vec<&str> = available.iter().map(String::as_str).collect();
                return Err((
                    ConfigErrorKind::BadReference,
                    format!(
                        "step `{step}` has no artifact `{artifact}`{}; it produces: {}",
                        did_you_mean(artifact, &list),
                        list.join(", ")
                    ),
                ));
            }
            Ok(vec![Source::Artifact {
                step: index,
                name: artifact.to_owned(),
            }])
        }
        (Accepts::Artifact, None) => Err((
            ConfigErrorKind::BadReference,
            format!(
                "`{written}` is not an artifact reference: expected `<step>.<artifact>` or `<step>.*` naming a step of this pipeline ({})",
                names.join(", ")
            ),
        )),
        (Accepts::File { .. }, Some((step, _))) => Err((
            ConfigErrorKind::WrongInputType,
            format!("`{written}` names an artifact of step `{step}`, but this input takes files"),
        )),
        (Accepts::File { extensions }, None) => {
            let files = expand_files(written, root)?;
            if let Some(bad) = files.iter().find(|f| !extensions.iter().any(|e| f.ends_with(&format!(".{e}")))) {
                return Err((
                    ConfigErrorKind::WrongInputType,
                    format!("`{bad}`: expected a file ending in {}", extensions.iter().map(|e| format!(".{e}")).collect::<Vec<_>>().join(" or ")),
                ));
            }
            Ok(files.into_iter().map(Source::File).collect())
        }
    }
}

/// A path or a glob → existing files, project-relative, sorted.
fn expand_files(written: &str, root: &Path) -> Result<Vec<String>, (ConfigErrorKind, String)> {
    if !written.contains(['*', '?', '[']) {
        return if root.join(written).is_file() {
            Ok(vec![normalize(written)])
        } else {
            Err((
                ConfigErrorKind::MissingFile,
                format!(
                    "file `{written}` does not exist (paths are relative to the pipeline file)"
                ),
            ))
        };
    }
    let pattern = root.join(written);
    let entries = glob::glob(&pattern.to_string_lossy()).map_err(|e| {
        (
            ConfigErrorKind::Syntax,
            format!("`{written}` is not a valid glob: {e}"),
        )
    })?;
    let mut files: Vec<String> = entries
        .filter_map(Result::ok)
        .filter(|p| p.is_file())
        .filter_map(|p| {
            // glob drops a leading `./`, so a root of `.` may not prefix the matches.
            let relative = p.strip_prefix(root).ok().or(if root == Path::new(".") {
                Some(p.as_path())
            } else {
                None
            })?;
            Some(normalize(&relative.to_string_lossy()))
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err((
            ConfigErrorKind::MissingFile,
            format!("no file matches `{written}`"),
        ));
    }
    Ok(files)
}

/// A project-relative path with `/` separators and no leading `./`.
fn normalize(p: &str) -> String {
    p.replace('\\', "/").trim_start_matches("./").to_owned()
}

/// A duplicate step name (the parser rejects a repeated key and places it at
/// its second definition), with the line of its first definition.
fn duplicate_step(text: &str, file: &str, e: &mavpc_yaml::YamlError) -> Option<ConfigError> {
    let name = e.duplicate_key.as_deref()?;
    let first = mavpc_yaml::KeyLines::new(text)
        .exact(&["steps", name])
        .filter(|&l| Some(l) != e.line)?;
    Some(ConfigError {
        file: file.to_owned(),
        line: e.line,
        column: None,
        key: format!("steps.{name}"),
        kind: ConfigErrorKind::DuplicateStep,
        message: format!(
            "duplicate step name `{name}` (first defined on line {first}); every step needs its own name"
        ),
    })
}

/// Rewords the YAML library's messages where they are cryptic.
fn explain_syntax(message: &str) -> String {
    if message.contains("unknown field") {
        format!("{message} (allowed top-level keys: steps, results_dir, figures_dir; step keys: kind, description, inputs, params)")
    } else if message.contains("did not match any variant of untagged enum OneOrMany") {
        "an input must be a path, a glob, an artifact reference or a list of them".into()
    } else if let Some(key) = message.strip_suffix("expected mapping start") {
        format!("{key}expected a mapping (`key: value` entries)")
    } else {
        message.to_owned()
    }
}

/// ` (did you mean `x`?)` when a candidate is within edit distance 2.
pub(crate) fn did_you_mean(word: &str, candidates: &[&str]) -> String {
    candidates
        .iter()
        .map(|c| (edit_distance(word, c), *c))
        .filter(|(d, _)| *d <= 2)
        .min()
        .map(|(_, c)| format!(" (did you mean `{c}`?)"))
        .unwrap_or_default()
}

/// Levenshtein distance (a dozen lines; not worth a dependency).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = if ca == *cb {
                prev
            } else {
                1 + prev.min(row[j]).min(cur)
            };
            prev = cur;
        }
    }
    row[b.len()]
}
