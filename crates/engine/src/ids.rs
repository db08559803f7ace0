//! Artifact ids: each declared once, as a constant next to the step that
//! publishes it, and used by that step (its outputs and its run), by the
//! report and by the tests alike. A table's id carries its row type, so a
//! reader gets the rows as the struct the step filled.

use mavpc_render::tables::Table;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::marker::PhantomData;

/// Anything that names an artifact of a step's outputs.
pub trait ArtifactName {
    fn artifact_name(&self) -> &str;
}

impl ArtifactName for str {
    fn artifact_name(&self) -> &str {
        self
    }
}

impl ArtifactName for String {
    fn artifact_name(&self) -> &str {
        self
    }
}

impl<T: ArtifactName + ?Sized> ArtifactName for &T {
    fn artifact_name(&self) -> &str {
        (**self).artifact_name()
    }
}

/// The row type of a table built cell by cell (its columns depend on the
/// data, e.g. one per polynomial order).
pub enum Untyped {}

/// A table published as `results/tables/<id>.{csv,md,tex}`, with rows of type `R`.
pub struct TableId<R = Untyped> {
    id: &'static str,
    row: PhantomData<fn() -> R>,
}

impl<R> Clone for TableId<R> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<R> Copy for TableId<R> {}

impl<R> TableId<R> {
    pub const fn new(id: &'static str) -> Self {
        Self {
            id,
            row: PhantomData,
        }
    }

    pub const fn id(&self) -> &'static str {
        self.id
    }

    /// Whether `id` (e.g. a published entry's id) names this table.
    pub fn is(&self, id: &str) -> bool {
        self.id == id
    }

    /// Its declaration among a step's outputs.
    pub fn output(&self, doc: impl Into<String>) -> OutputSpec {
        OutputSpec::table(self.id, doc)
    }
}

impl<R: Serialize + DeserializeOwned> TableId<R> {
    /// The table of `rows`, its columns those of `R`.
    pub fn table(&self, caption: impl Into<String>, rows: &[R]) -> Table {
        Table::from_rows(caption, rows)
    }
}

impl<R> ArtifactName for TableId<R> {
    fn artifact_name(&self) -> &str {
        self.id
    }
}

/// A figure published as `paper_figures/<id>.{png,svg}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FigureId(&'static str);

impl FigureId {
    pub const fn new(id: &'static str) -> Self {
        Self(id)
    }

    pub const fn id(&self) -> &'static str {
        self.0
    }

    /// Whether `id` (e.g. a published entry's id) names this artifact.
    pub fn is(&self, id: &str) -> bool {
        self.0 == id
    }

    /// Its declaration among a step's outputs.
    pub fn output(&self, doc: impl Into<String>) -> OutputSpec {
        OutputSpec::figure(self.0, doc)
    }
}

impl ArtifactName for FigureId {
    fn artifact_name(&self) -> &str {
        self.0
    }
}

/// A matrix equation published as `results/models/<id>.json`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelId(&'static str);

impl ModelId {
    pub const fn new(id: &'static str) -> Self {
        Self(id)
    }

    pub const fn id(&self) -> &'static str {
        self.0
    }

    /// Whether `id` (e.g. a published entry's id) names this artifact.
    pub fn is(&self, id: &str) -> bool {
        self.0 == id
    }

    /// Its declaration among a step's outputs.
    pub fn output(&self, doc: impl Into<String>) -> OutputSpec {
        OutputSpec::model(self.0, doc)
    }
}

impl ArtifactName for ModelId {
    fn artifact_name(&self) -> &str {
        self.0
    }
}

/// Typed data a step hands downstream (`results/artifacts/<step>/<name>.json`).
pub struct ValueId<T> {
    name: &'static str,
    value: PhantomData<fn() -> T>,
}

impl<T> Clone for ValueId<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for ValueId<T> {}

impl<T> ValueId<T> {
    pub const fn new(name: &'static str) -> Self {
        Self {
            name,
            value: PhantomData,
        }
    }

    pub const fn name(&self) -> &'static str {
        self.name
    }

    /// Its declaration among a step's outputs.
    pub fn output(&self, doc: impl Into<String>) -> OutputSpec {
        OutputSpec::internal(self.name, doc)
    }
}

impl<T> ArtifactName for ValueId<T> {
    fn artifact_name(&self) -> &str {
        self.name
    }
}

/// Where an artifact is published. Every artifact is also cached.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Publish {
    /// `results/tables/<id>.csv`, `.md` and `.tex` (a table artifact).
    Table(String),
    /// `results/models/<id>.json` (a value artifact).
    Model(String),
    /// `paper_figures/<id>.png` and `.svg`, with the figure's data and
    /// description in `results/figures/<id>.csv` and `.json` (a figure artifact).
    Figure(String),
    /// `results/<relative path>` (a text or value artifact), e.g. `REPORT.md`.
    Results(String),
    /// `results/artifacts/<step>/<name>.json`: typed data other steps consume.
    Internal,
}

/// One artifact a step declares, known before it runs (so `dag`, `status` and
/// reference checking work without running anything).
#[derive(Debug, Clone)]
pub struct OutputSpec {
    pub name: String,
    pub doc: String,
    pub publish: Publish,
}

impl OutputSpec {
    pub fn new(name: impl Into<String>, publish: Publish, doc: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            doc: doc.into(),
            publish,
        }
    }

    /// A table published under its own name as id (`table_4_1`).
    pub fn table(id: &str, doc: impl Into<String>) -> Self {
        Self::new(id, Publish::Table(id.to_owned()), doc)
    }

    /// A figure published under its own name as id (`fig_4_10`).
    pub fn figure(id: &str, doc: impl Into<String>) -> Self {
        Self::new(id, Publish::Figure(id.to_owned()), doc)
    }

    /// A model published under its own name as id (`eq_6_40`).
    pub fn model(id: &str, doc: impl Into<String>) -> Self {
        Self::new(id, Publish::Model(id.to_owned()), doc)
    }

    /// Typed data for downstream steps.
    pub fn internal(name: &str, doc: impl Into<String>) -> Self {
        Self::new(name, Publish::Internal, doc)
    }
}
