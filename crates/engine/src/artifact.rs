//! Artifacts: what steps return and what downstream steps receive.

use crate::ids::ArtifactName;
use mavpc_render::figures::Figure;
use mavpc_render::tables::Table;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::collections::BTreeMap;

/// One artifact value as a step returns it.
#[derive(Debug, Clone)]
pub enum Artifact {
    /// Published as CSV, Markdown and LaTeX.
    Table(Table),
    /// Rendered to PNG and SVG.
    Figure(Figure),
    /// Typed data (serialized with serde), published as JSON.
    Value(serde_json::Value),
    /// Text published verbatim (Markdown report, LaTeX rendering).
    Text(String),
}

/// The named artifacts a step returns; must match its declared outputs exactly.
#[derive(Debug, Default)]
pub struct Outputs {
    pub(crate) items: BTreeMap<String, Artifact>,
}

impl Outputs {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn table(&mut self, name: impl ArtifactName, table: Table) -> &mut Self {
        self.items
            .insert(name.artifact_name().to_owned(), Artifact::Table(table));
        self
    }

    pub fn figure(&mut self, name: impl ArtifactName, figure: Figure) -> &mut Self {
        self.items
            .insert(name.artifact_name().to_owned(), Artifact::Figure(figure));
        self
    }

    /// Stores `value` serialized with serde.
    pub fn value<T: Serialize>(
        &mut self,
        name: impl ArtifactName,
        value: &T,
    ) -> anyhow::Result<&mut Self> {
        let name = name.artifact_name();
        let v = serde_json::to_value(value)
            .map_err(|e| anyhow::anyhow!("artifact `{name}` does not serialize: {e}"))?;
        self.items.insert(name.to_owned(), Artifact::Value(v));
        Ok(self)
    }

    pub fn text(&mut self, name: impl ArtifactName, text: String) -> &mut Self {
        self.items
            .insert(name.artifact_name().to_owned(), Artifact::Text(text));
        self
    }

    /// The artifact `name`, if the step returned it.
    pub fn get(&self, name: impl ArtifactName) -> Option<&Artifact> {
        self.items.get(name.artifact_name())
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.items.keys().map(String::as_str)
    }
}

/// An artifact of an upstream step, as a downstream step receives it.
#[derive(Debug, Clone)]
pub struct UpstreamArtifact {
    /// `step.artifact`.
    pub reference: String,
    /// Content hash of the artifact (its cache identity).
    pub hash: String,
    /// The cache key of the run that produced it.
    pub producer_key: String,
    /// `table`, `figure`, `value` or `text`.
    pub kind: String,
    /// The artifact's JSON image (a table or figure in its serde form).
    pub value: serde_json::Value,
    /// Paths it is published at, relative to the project root.
    pub published: Vec<String>,
}

impl UpstreamArtifact {
    /// The artifact deserialized into `T`, with an error naming it.
    pub fn decode<T: DeserializeOwned>(&self) -> anyhow::Result<T> {
        serde_json::from_value(self.value.clone()).map_err(|e| {
            anyhow::anyhow!(
                "artifact `{}` does not have the expected structure ({}): {e}",
                self.reference,
                std::any::type_name::<T>()
            )
        })
    }
}
