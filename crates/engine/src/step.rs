//! The step API: how a computation plugs into the engine.
//!
//! A step is a function from typed inputs and typed parameters to named
//! artifacts. It never touches paths: the engine reads its input files, hands it
//! upstream artifacts as typed values, and owns hashing, storage and
//! publication of what it returns.

use super::artifact::{Artifact, Outputs, UpstreamArtifact};
use super::ids::OutputSpec;
use super::progress::StepProgress;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::collections::BTreeMap;
use std::marker::PhantomData;

/// Documentation of one parameter, for `mavpc steps`.
#[derive(Debug, Clone)]
pub struct ParamDoc {
    pub name: &'static str,
    pub ty: &'static str,
    pub unit: &'static str,
    pub doc: String,
    pub default: serde_json::Value,
}

/// A step's parameter struct: deserialized from the `params:` mapping of
/// pipeline.yaml with defaults for every field and unknown keys rejected.
/// Implement it with [`step_params!`](crate::step_params).
pub trait StepParams: Serialize + DeserializeOwned + Default + Send + Sync + 'static {
    fn param_docs() -> Vec<ParamDoc>;
}

/// What an input slot accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Accepts {
    /// Files (paths or globs relative to pipeline.yaml) with one of these
    /// extensions.
    File { extensions: &'static [&'static str] },
    /// Artifacts of other steps (`step.artifact`, or `step.*` for all of them).
    Artifact,
}

/// One named input slot of a step kind.
#[derive(Debug, Clone)]
pub struct InputSpec {
    pub name: &'static str,
    pub doc: &'static str,
    pub accepts: Accepts,
    /// Whether the slot takes a list (several files or artifacts).
    pub many: bool,
    pub optional: bool,
}

impl InputSpec {
    pub const fn file(
        name: &'static str,
        extensions: &'static [&'static str],
        doc: &'static str,
    ) -> Self {
        Self {
            name,
            doc,
            accepts: Accepts::File { extensions },
            many: false,
            optional: false,
        }
    }

    pub const fn artifact(name: &'static str, doc: &'static str) -> Self {
        Self {
            name,
            doc,
            accepts: Accepts::Artifact,
            many: false,
            optional: false,
        }
    }

    pub const fn many(mut self) -> Self {
        self.many = true;
        self
    }

    pub const fn optional(mut self) -> Self {
        self.optional = true;
        self
    }
}

/// One input file, read by the engine.
#[derive(Debug, Clone)]
pub struct InputFile {
    /// Path relative to the project root, `/`-separated (for messages).
    pub path: String,
    pub bytes: Vec<u8>,
    pub hash: String,
}

impl InputFile {
    /// The content as UTF-8 text, or an error naming the file.
    pub fn text(&self) -> anyhow::Result<&str> {
        std::str::from_utf8(&self.bytes)
            .map_err(|e| anyhow::anyhow!("{}: not UTF-8 text ({e})", self.path))
    }
}

/// A resolved input: a file or an upstream artifact.
#[derive(Debug, Clone)]
pub enum Input {
    File(InputFile),
    Artifact(UpstreamArtifact),
}

/// The inputs of one run of a step, by slot.
#[derive(Debug, Default)]
pub struct Inputs {
    pub(crate) slots: BTreeMap<String, Vec<Input>>,
}

impl Inputs {
    /// All inputs of `slot` (empty for an absent optional slot).
    pub fn all(&self, slot: &str) -> &[Input] {
        self.slots.get(slot).map_or(&[], Vec::as_slice)
    }

    /// The single file of `slot`.
    pub fn file(&self, slot: &str) -> anyhow::Result<&InputFile> {
        match self.all(slot) {
            [Input::File(f)] => Ok(f),
            other => anyhow::bail!(
                "input `{slot}`: expected exactly one file, got {}",
                other.len()
            ),
        }
    }

    /// The files of `slot`, in the order written (globs sorted).
    pub fn files(&self, slot: &str) -> Vec<&InputFile> {
        self.all(slot)
            .iter()
            .filter_map(|i| match i {
                Input::File(f) => Some(f),
                Input::Artifact(_) => None,
            })
            .collect()
    }

    /// The upstream artifacts of `slot`.
    pub fn artifacts(&self, slot: &str) -> Vec<&UpstreamArtifact> {
        self.all(slot)
            .iter()
            .filter_map(|i| match i {
                Input::Artifact(a) => Some(a),
                Input::File(_) => None,
            })
            .collect()
    }

    /// The single upstream artifact of `slot`, deserialized into `T`.
    pub fn value<T: DeserializeOwned>(&self, slot: &str) -> anyhow::Result<T> {
        match self.artifacts(slot).as_slice() {
            [a] => a.decode(),
            other => anyhow::bail!(
                "input `{slot}`: expected exactly one artifact, got {}",
                other.len()
            ),
        }
    }

    /// The single input of `slot` if it is given (optional slots).
    pub fn optional_value<T: DeserializeOwned>(&self, slot: &str) -> anyhow::Result<Option<T>> {
        if self.all(slot).is_empty() {
            Ok(None)
        } else {
            self.value(slot).map(Some)
        }
    }
}

/// What a running step may use besides its inputs: its name and progress.
pub struct StepContext<'a> {
    pub step_name: &'a str,
    pub(crate) progress: &'a dyn StepProgress,
}

impl StepContext<'_> {
    /// Declares `total` units of work (replicas, sweep points, …) for the
    /// progress display.
    pub fn set_work(&self, total: u64, unit: &str) {
        self.progress.set_work(self.step_name, total, unit);
    }

    /// Reports `done` more units of work; thread-safe.
    pub fn advance(&self, done: u64) {
        self.progress.advance(self.step_name, done);
    }
}

/// A step kind. Implementations live in `crate::steps`.
pub trait Step: Send + Sync + 'static {
    type Params: StepParams;
    /// The registered name (`kind:` in pipeline.yaml).
    const KIND: &'static str;
    /// Bumped whenever the algorithm or its outputs change: part of the cache key.
    const VERSION: u32;
    /// Whether the outputs depend on where the run publishes (the results and
    /// figures directories); the cache key then includes them.
    const READS_LAYOUT: bool = false;
    /// One line for `mavpc steps`.
    const SUMMARY: &'static str;

    fn inputs() -> Vec<InputSpec>;
    fn outputs(params: &Self::Params) -> Vec<OutputSpec>;
    fn run(params: &Self::Params, inputs: &Inputs, ctx: &StepContext) -> anyhow::Result<Outputs>;
}

/// A step's runner with its parameters bound, ready to execute.
pub type BoundRun = Box<dyn Fn(&Inputs, &StepContext) -> anyhow::Result<Outputs> + Send + Sync>;

/// A configured step instance: canonical parameters, declared outputs and the
/// runner.
pub struct Prepared {
    pub params: serde_json::Value,
    pub outputs: Vec<OutputSpec>,
    pub run: BoundRun,
}

/// Type-erased [`Step`], so the registry can hold every kind.
pub trait StepKind: Send + Sync {
    fn kind(&self) -> &'static str;
    fn version(&self) -> u32;
    fn reads_layout(&self) -> bool;
    fn summary(&self) -> &'static str;
    fn param_docs(&self) -> Vec<ParamDoc>;
    fn inputs(&self) -> Vec<InputSpec>;
    /// The outputs with default parameters (for `mavpc steps`).
    fn default_outputs(&self) -> Vec<OutputSpec>;
    /// Parses the parameters (a JSON image of the YAML mapping) and binds them.
    fn prepare(&self, params: serde_json::Value) -> Result<Prepared, ParamError>;
}

/// A parameter that failed to deserialize: the path inside `params` and why.
#[derive(Debug, Clone)]
pub struct ParamError {
    pub path: Vec<String>,
    pub message: String,
}

struct Registered<S>(PhantomData<S>);

impl<S: Step> StepKind for Registered<S> {
    fn kind(&self) -> &'static str {
        S::KIND
    }

    fn version(&self) -> u32 {
        S::VERSION
    }

    fn reads_layout(&self) -> bool {
        S::READS_LAYOUT
    }

    fn summary(&self) -> &'static str {
        S::SUMMARY
    }

    fn param_docs(&self) -> Vec<ParamDoc> {
        S::Params::param_docs()
    }

    fn inputs(&self) -> Vec<InputSpec> {
        S::inputs()
    }

    fn default_outputs(&self) -> Vec<OutputSpec> {
        S::outputs(&S::Params::default())
    }

    fn prepare(&self, params: serde_json::Value) -> Result<Prepared, ParamError> {
        let typed: S::Params =
            serde_path_to_error::deserialize(params).map_err(|e| ParamError {
                path: e
                    .path()
                    .iter()
                    .map(|s| s.to_string())
                    .filter(|s| s != "?")
                    .collect(),
                message: e.into_inner().to_string(),
            })?;
        let canonical = serde_json::to_value(&typed).map_err(|e| ParamError {
            path: vec![],
            message: format!("parameters do not serialize: {e}"),
        })?;
        let outputs = S::outputs(&typed);
        Ok(Prepared {
            params: canonical,
            outputs,
            run: Box::new(move |inputs, ctx| S::run(&typed, inputs, ctx)),
        })
    }
}

/// The set of step kinds a pipeline may use.
#[derive(Default)]
pub struct Registry {
    kinds: Vec<Box<dyn StepKind>>,
}

impl Registry {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds step kind `S`.
    ///
    /// # Panics
    /// If a kind of the same name is already registered (a programming error).
    pub fn register<S: Step>(&mut self) -> &mut Self {
        assert!(
            self.get(S::KIND).is_none(),
            "step kind `{}` registered twice",
            S::KIND
        );
        self.kinds.push(Box::new(Registered::<S>(PhantomData)));
        self
    }

    pub fn get(&self, kind: &str) -> Option<&dyn StepKind> {
        self.kinds
            .iter()
            .find(|k| k.kind() == kind)
            .map(|k| k.as_ref())
    }

    /// Every kind, sorted by name.
    pub fn kinds(&self) -> Vec<&dyn StepKind> {
        let mut v: Vec<&dyn StepKind> = self.kinds.iter().map(|k| k.as_ref()).collect();
        v.sort_by_key(|k| k.kind());
        v
    }
}

impl Artifact {
    /// Short name of the artifact kind for messages.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Artifact::Table(_) => "table",
            Artifact::Figure(_) => "figure",
            Artifact::Value(_) => "value",
            Artifact::Text(_) => "text",
        }
    }
}

/// Declares a parameter struct with per-field docs, units and defaults, and
/// implements [`StepParams`] for it:
///
/// ```
/// mavpc_engine::step_params! {
///     /// Parameters of an example step.
///     pub struct ExampleParams {
///         /// Polynomial order of the expansion.
///         order: usize = 5, unit "1";
///         /// Standard deviation of the turbulence intensity.
///         sigma_pct: f64 = 1.0, unit "%";
///     }
/// }
/// let p = ExampleParams::default();
/// assert_eq!(p.order, 5);
/// ```
#[macro_export]
macro_rules! step_params {
    (
        $(#[$meta:meta])*
        pub struct $name:ident {
            $(
                $(#[doc = $doc:literal])*
                $field:ident : $ty:ty = $default:expr, unit $unit:literal;
            )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields, default)]
        pub struct $name {
            $( $(#[doc = $doc])* pub $field: $ty, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        impl $crate::StepParams for $name {
            fn param_docs() -> Vec<$crate::ParamDoc> {
                let defaults = Self::default();
                let _ = &defaults; // a struct without fields has nothing to document
                vec![$(
                    $crate::ParamDoc {
                        name: stringify!($field),
                        ty: stringify!($ty),
                        unit: $unit,
                        doc: [$($doc),*].iter().map(|l: &&str| l.trim()).collect::<Vec<_>>().join(" "),
                        default: serde_json::to_value(&defaults.$field).unwrap_or(serde_json::Value::Null),
                    },
                )*]
            }
        }
    };
}
