//! What a report entry can look at — our artifacts, the published values, the
//! errata — and the comparison primitives entries are built from.

use crate::comparison::{check, Printed, Tolerance};
use mavpc_engine::{ArtifactName, TableId, UpstreamArtifact, ValueId};
use mavpc_published::{Erratum, ErratumKind, PublishedDocument, PublishedEntry};
use mavpc_render::tables::{Cell, Table};
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;

/// One compared number.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Where in the published item (row label and column, or value name).
    pub item: String,
    pub printed: Printed,
    /// The value compared against when an erratum corrects the printed one.
    pub corrected: Option<Printed>,
    /// The id of that erratum.
    pub erratum: Option<String>,
    pub ours: f64,
    pub absolute_difference: f64,
    pub relative_difference: f64,
    pub tolerance: String,
    pub within: bool,
    /// The comparison's own evidence class, where it differs from its item's.
    pub evidence: Option<crate::evidence::Evidence>,
}

/// Everything the entries can read.
pub struct Context<'a> {
    /// Every upstream artifact by its full reference (`step.name`).
    by_reference: BTreeMap<String, &'a UpstreamArtifact>,
    /// Artifacts by name alone (`table_6_1`), for names only one step publishes:
    /// a name two steps share (`model`) must be asked for by its reference.
    artifacts: BTreeMap<String, &'a UpstreamArtifact>,
    tables: BTreeMap<String, Table>,
    published: BTreeMap<String, PublishedEntry>,
    /// The errata of the documents, in document order.
    errata: Vec<Erratum>,
}

impl<'a> Context<'a> {
    /// Indexes upstream artifacts by reference and by name (the part after
    /// `step.`, where unique) and the published entries by id, and gathers the
    /// documents' errata.
    pub fn new(artifacts: &[&'a UpstreamArtifact], documents: &[PublishedDocument]) -> Self {
        let mut by_name = BTreeMap::new();
        let mut shared_names = std::collections::BTreeSet::new();
        let mut tables = BTreeMap::new();
        for a in artifacts {
            let name = a
                .reference
                .split_once('.')
                .map_or(a.reference.as_str(), |(_, n)| n)
                .to_owned();
            if a.kind == "table" {
                if let Ok(t) = a.decode::<Table>() {
                    tables.insert(name.clone(), t);
                }
            }
            if by_name.insert(name.clone(), *a).is_some() {
                shared_names.insert(name);
            }
        }
        for name in &shared_names {
            by_name.remove(name);
        }
        let published = documents
            .iter()
            .flat_map(|d| d.entries.iter().map(|e| (e.id.clone(), e.clone())))
            .collect();
        Self {
            by_reference: artifacts
                .iter()
                .map(|a| (a.reference.clone(), *a))
                .collect(),
            artifacts: by_name,
            tables,
            published,
            errata: documents.iter().flat_map(|d| d.errata.clone()).collect(),
        }
    }

    /// An artifact by reference (`avl_scaling.model`) or by unique name (`table_6_1`).
    pub fn artifact(&self, name: impl ArtifactName) -> Option<&'a UpstreamArtifact> {
        let name = name.artifact_name();
        self.by_reference
            .get(name)
            .or_else(|| self.artifacts.get(name))
            .copied()
    }

    /// Every upstream artifact, in reference order.
    pub fn all_artifacts(&self) -> impl Iterator<Item = &'a UpstreamArtifact> + '_ {
        self.by_reference.values().copied()
    }

    pub fn table(&self, name: impl ArtifactName) -> Option<&Table> {
        self.tables.get(name.artifact_name())
    }

    /// The rows of our table `id` as the type the step filled them from
    /// (none if the table is absent).
    ///
    /// # Panics
    /// If the table does not have the columns of `R` (the step and its id
    /// disagree: a programming error).
    pub fn rows<R: DeserializeOwned>(&self, id: &TableId<R>) -> Vec<R> {
        self.table(id).map_or_else(Vec::new, |t| {
            t.rows()
                .unwrap_or_else(|e| panic!("table `{}`: {e}", id.id()))
        })
    }

    /// Our value artifact `id`, decoded (none if absent or of another shape).
    pub fn decode<T: DeserializeOwned>(&self, id: &ValueId<T>) -> Option<T> {
        self.artifact(id)?.decode().ok()
    }

    pub fn published(&self, id: &str) -> Option<&PublishedEntry> {
        self.published.get(id)
    }

    /// Every published entry, by id.
    pub fn published_entries(&self) -> impl Iterator<Item = &PublishedEntry> {
        self.published.values()
    }

    /// Every erratum of the published documents, in document order.
    pub fn errata(&self) -> impl Iterator<Item = &Erratum> {
        self.errata.iter()
    }

    /// The artifact's JSON value, if it exists.
    pub fn value(&self, name: impl ArtifactName) -> Option<&serde_json::Value> {
        self.artifact(name).map(|a| &a.value)
    }

    /// Entry (`row`, `column`), 0-based, of matrix `symbol` of our model
    /// artifact `name` (one JSON object with each matrix under its symbol as an
    /// array of rows, as published in `results/models/<name>.json`).
    pub fn matrix_entry(
        &self,
        name: impl ArtifactName,
        symbol: &str,
        row: usize,
        column: usize,
    ) -> Option<f64> {
        self.value(name)?
            .get(symbol)?
            .get(row)?
            .get(column)?
            .as_f64()
    }

    /// A number in our table `table`: the row whose `key_column` cell equals
    /// `key` (text or number text), column `column`.
    pub fn cell(
        &self,
        table: impl ArtifactName,
        key_column: &str,
        key: &str,
        column: &str,
    ) -> Option<f64> {
        self.cell_where(table, &[(key_column, key)], column)
    }

    /// A number in our table: the first row whose cells in `keys` match.
    pub fn cell_where(
        &self,
        table: impl ArtifactName,
        keys: &[(&str, &str)],
        column: &str,
    ) -> Option<f64> {
        let t = self.table(table)?;
        let c = t.column_index(column)?;
        let idx: Vec<(usize, &str)> = keys
            .iter()
            .map(|(col, v)| t.column_index(col).map(|i| (i, *v)))
            .collect::<Option<_>>()?;
        t.rows
            .iter()
            .find(|r| idx.iter().all(|(i, v)| cell_matches(&r[*i], v)))
            .and_then(|r| match r[c] {
                Cell::Number(x) => Some(x),
                _ => None,
            })
    }

    /// Compares `ours` with the printed text `printed` of published `entry`,
    /// applying the number erratum for (`entry`, `item`) if there is one.
    pub fn compare(
        &self,
        entry: &str,
        item: &str,
        printed: &str,
        ours: Option<f64>,
        tolerance: Tolerance,
    ) -> Option<Comparison> {
        let printed = Printed::parse(printed)?;
        let erratum = self
            .errata
            .iter()
            .find(|e| e.kind == ErratumKind::Number && e.entry == entry && e.item == item);
        let corrected = erratum.and_then(|e| Printed::parse(&e.corrected));
        let reference = corrected.as_ref().unwrap_or(&printed);
        let ours = ours.unwrap_or(f64::NAN);
        let c = check(reference, ours, tolerance);
        Some(Comparison {
            item: item.to_owned(),
            tolerance: tolerance.describe(reference),
            printed,
            corrected,
            erratum: erratum.map(|e| e.id.clone()),
            ours,
            absolute_difference: c.absolute_difference,
            relative_difference: c.relative_difference,
            within: c.within,
            evidence: None,
        })
    }

    /// Compares every cell of published table `entry` whose column is listed
    /// in `columns` (published column → our column) with our table `ours`,
    /// matching rows by `key` (published column → our column).
    pub fn compare_table(
        &self,
        entry: &str,
        ours: impl ArtifactName,
        key: &[(&str, &str)],
        columns: &[(&str, &str)],
        tolerance: Tolerance,
    ) -> Vec<Comparison> {
        let Some(p) = self.published(entry) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for (i, row) in p.rows.iter().enumerate() {
            let label_cells: Vec<(String, String)> = key
                .iter()
                .filter_map(|(pc, oc)| {
                    let j = p.column(pc).ok()?;
                    Some(((*oc).to_owned(), row.get(j)?.clone()?))
                })
                .collect();
            let label = label_cells
                .iter()
                .map(|(_, v)| v.as_str())
                .collect::<Vec<_>>()
                .join(", ");
            let keys: Vec<(&str, &str)> = label_cells
                .iter()
                .map(|(c, v)| (c.as_str(), v.as_str()))
                .collect();
            for (pc, oc) in columns {
                let Ok(j) = p.column(pc) else {
                    continue;
                };
                let Some(Some(text)) = row.get(j) else {
                    continue;
                };
                let value = self.cell_where(&ours, &keys, oc);
                let item = if label.is_empty() {
                    format!("row {}, {pc}", i + 1)
                } else {
                    format!("{label}: {pc}")
                };
                out.extend(self.compare(entry, &item, text, value, tolerance));
            }
        }
        out
    }

    /// Compares published scalar values (by name) with numbers of ours.
    pub fn compare_values(
        &self,
        entry: &str,
        pairs: &[(&str, Option<f64>)],
        tolerance: Tolerance,
    ) -> Vec<Comparison> {
        let Some(p) = self.published(entry) else {
            return Vec::new();
        };
        pairs
            .iter()
            .filter_map(|(name, ours)| {
                let v = p.values.get(*name)?;
                self.compare(entry, name, &v.printed, *ours, tolerance)
            })
            .collect()
    }
}

/// Whether a table cell shows `key` (text equal, or the same number).
fn cell_matches(cell: &Cell, key: &str) -> bool {
    match cell {
        Cell::Text(s) => s == key,
        Cell::Number(x) => key
            .trim()
            .parse::<f64>()
            .is_ok_and(|k| (k - x).abs() <= 1e-9 * k.abs().max(1.0)),
        Cell::Missing => false,
    }
}
