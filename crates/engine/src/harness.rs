//! Running one step outside the runner: no cache, no publication, inputs in
//! memory. `mavpc bench` and the tests use it to time or probe a step alone.

use crate::artifact::{Artifact, Outputs, UpstreamArtifact};
use crate::progress::SilentReporter;
use crate::step::{Input, InputFile, Inputs, Step, StepContext};
use std::path::Path;

/// The inputs of one step run, built slot by slot.
#[derive(Debug, Default)]
pub struct StepRun {
    inputs: Inputs,
}

impl StepRun {
    pub fn new() -> Self {
        Self::default()
    }

    fn push(mut self, slot: &str, input: Input) -> Self {
        self.inputs
            .slots
            .entry(slot.to_owned())
            .or_default()
            .push(input);
        self
    }

    /// Adds the file `path` (relative to `root`, as pipeline.yaml writes it) to `slot`.
    pub fn file(self, slot: &str, root: &Path, path: &str) -> anyhow::Result<Self> {
        let bytes = std::fs::read(root.join(path))
            .map_err(|e| anyhow::anyhow!("{path}: cannot read ({e})"))?;
        Ok(self.push(
            slot,
            Input::File(InputFile {
                path: path.to_owned(),
                bytes,
                hash: String::new(),
            }),
        ))
    }

    /// Adds a value artifact (`reference` is `step.artifact`) to `slot`.
    pub fn value(
        self,
        slot: &str,
        reference: &str,
        value: &impl serde::Serialize,
    ) -> anyhow::Result<Self> {
        let value = serde_json::to_value(value)
            .map_err(|e| anyhow::anyhow!("`{reference}` does not serialize: {e}"))?;
        Ok(self.push(
            slot,
            Input::Artifact(UpstreamArtifact {
                reference: reference.to_owned(),
                hash: String::new(),
                producer_key: String::new(),
                kind: "value".into(),
                value,
                published: Vec::new(),
            }),
        ))
    }

    /// Adds the value artifact `name` that step `step` returned in `outputs` to `slot`.
    pub fn output(
        self,
        slot: &str,
        outputs: &Outputs,
        step: &str,
        name: &str,
    ) -> anyhow::Result<Self> {
        match outputs.get(name) {
            Some(Artifact::Value(value)) => self.value(slot, &format!("{step}.{name}"), value),
            _ => anyhow::bail!("step `{step}` returned no value artifact `{name}`"),
        }
    }

    /// Runs step `S` once on these inputs.
    pub fn run<S: Step>(&self, params: &S::Params) -> anyhow::Result<Outputs> {
        let ctx = StepContext {
            step_name: S::KIND,
            progress: &SilentReporter,
        };
        S::run(params, &self.inputs, &ctx)
    }
}
