//! Typed access to `data/published/*.yaml` (format: `data/published/README.md`): every
//! number is kept as its printed string and parsed only on request, so that a
//! comparison can derive its tolerance from the printed digits.
//!
//! Read only by the report and by `mavpc reconstruct-data`; the pipeline's
//! computations never see published numbers.
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// One published-values file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PublishedDocument {
    pub source: String,
    pub entries: Vec<PublishedEntry>,
}

/// One table, value list or figure (fields not used by a kind are empty).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PublishedEntry {
    pub id: String,
    pub kind: String,
    #[serde(default)]
    pub title: String,
    #[serde(default)]
    pub location: String,
    #[serde(default)]
    pub columns: Vec<String>,
    #[serde(default)]
    pub rows: Vec<Vec<Option<String>>>,
    #[serde(default)]
    pub values: BTreeMap<String, PublishedValue>,
    #[serde(default)]
    pub content: Option<String>,
    /// Test conditions a table or figure belongs to (printed strings).
    #[serde(default)]
    pub conditions: BTreeMap<String, String>,
    /// Sub-plots of a multi-panel figure.
    #[serde(default)]
    pub panels: Vec<FigurePanel>,
    #[serde(default)]
    pub axes: BTreeMap<String, FigureAxis>,
    #[serde(default)]
    pub units: BTreeMap<String, String>,
    #[serde(default)]
    pub notes: Option<String>,
    /// Matrix equations: row and column names.
    #[serde(default)]
    pub states: Vec<String>,
    #[serde(default)]
    pub inputs: Vec<String>,
    /// Matrices of a `matrices` entry by symbol (`A0`, `B`), as rows of printed strings.
    #[serde(default)]
    pub matrices: BTreeMap<String, Vec<Vec<String>>>,
}

/// A printed scalar.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PublishedValue {
    pub printed: String,
    #[serde(default)]
    pub unit: Option<String>,
    #[serde(default)]
    pub quote: Option<String>,
}

/// One panel of a figure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FigurePanel {
    /// What the panel shows (a quantity name or a position such as "left").
    #[serde(alias = "name")]
    pub quantity: String,
    pub axes: BTreeMap<String, FigureAxis>,
}

/// A figure axis: label and extreme tick labels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FigureAxis {
    pub label: String,
    #[serde(default)]
    pub range: Vec<String>,
}

impl PublishedDocument {
    /// Parse a YAML document.
    pub fn from_yaml_str(text: &str) -> Result<Self, PublishedError> {
        mavpc_yaml::from_str(text).map_err(|e| PublishedError::Parse {
            what: "published values (YAML)".into(),
            message: e.to_string(),
        })
    }

    /// Load a YAML file.
    pub fn load(path: &Path) -> Result<Self, PublishedError> {
        let text = std::fs::read_to_string(path).map_err(|e| PublishedError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_yaml_str(&text).map_err(|e| match e {
            PublishedError::Parse { message, .. } => PublishedError::Parse {
                what: path.display().to_string(),
                message,
            },
            other => other,
        })
    }

    /// The entry with id `id`.
    pub fn entry(&self, id: &str) -> Result<&PublishedEntry, PublishedError> {
        self.entries
            .iter()
            .find(|e| e.id == id)
            .ok_or_else(|| PublishedError::MissingEntry { id: id.to_owned() })
    }
}

/// Errors reading published values.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PublishedError {
    #[error("cannot read `{path}`: {message}")]
    Io { path: String, message: String },
    #[error("cannot parse {what}: {message}")]
    Parse { what: String, message: String },
    #[error("published entry `{id}` is missing from data/published/")]
    MissingEntry { id: String },
    #[error("published entry `{id}` has no {what}")]
    MissingField { id: String, what: String },
    #[error("published entry `{id}`: cannot read `{text}` as a number")]
    BadNumber { id: String, text: String },
}

/// Parse a printed number ("6.60e-1", "0.0183", "12.18", "5%").
pub fn parse_printed(id: &str, text: &str) -> Result<f64, PublishedError> {
    text.trim()
        .trim_end_matches('%')
        .parse::<f64>()
        .map_err(|_| PublishedError::BadNumber {
            id: id.to_owned(),
            text: text.to_owned(),
        })
}

impl PublishedEntry {
    fn missing(&self, what: String) -> PublishedError {
        PublishedError::MissingField {
            id: self.id.clone(),
            what,
        }
    }

    /// Index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize, PublishedError> {
        self.columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| self.missing(format!("column `{name}`")))
    }

    /// Printed cell (row index, column name).
    pub fn cell(&self, row: usize, column: &str) -> Result<&str, PublishedError> {
        let j = self.column(column)?;
        self.rows
            .get(row)
            .and_then(|r| r.get(j))
            .and_then(|c| c.as_deref())
            .ok_or_else(|| self.missing(format!("cell in row {row}, column `{column}`")))
    }

    /// Numeric cell (row index, column name).
    pub fn number(&self, row: usize, column: &str) -> Result<f64, PublishedError> {
        parse_printed(&self.id, self.cell(row, column)?)
    }

    /// Index of the first row whose cells in `columns` hold the numbers `values`.
    pub fn row_matching(&self, columns: &[&str], values: &[f64]) -> Result<usize, PublishedError> {
        (0..self.rows.len())
            .find(|&i| {
                columns
                    .iter()
                    .zip(values)
                    .all(|(c, v)| self.number(i, c).is_ok_and(|x| x == *v))
            })
            .ok_or_else(|| self.missing(format!("row with {columns:?} = {values:?}")))
    }

    /// Index of the row whose first cell is `label`.
    pub fn row_labelled(&self, label: &str) -> Result<usize, PublishedError> {
        self.rows
            .iter()
            .position(|r| r.first().and_then(|c| c.as_deref()) == Some(label))
            .ok_or_else(|| self.missing(format!("row `{label}`")))
    }

    /// The numeric non-empty cells of a row after its first (label) cell.
    pub fn row_numbers(&self, row: usize) -> Result<Vec<f64>, PublishedError> {
        self.rows[row]
            .iter()
            .skip(1)
            .flatten()
            .map(|c| parse_printed(&self.id, c))
            .collect()
    }

    /// A printed scalar value.
    pub fn value(&self, name: &str) -> Result<f64, PublishedError> {
        let v = self
            .values
            .get(name)
            .ok_or_else(|| self.missing(format!("value `{name}`")))?;
        parse_printed(&self.id, &v.printed)
    }

    /// A numeric test condition.
    pub fn condition(&self, name: &str) -> Result<f64, PublishedError> {
        let c = self
            .conditions
            .get(name)
            .ok_or_else(|| self.missing(format!("condition `{name}`")))?;
        parse_printed(&self.id, c)
    }

    /// Range (lower, upper) of axis `axis` of the panel showing `quantity`.
    pub fn panel_range(&self, quantity: &str, axis: &str) -> Result<(f64, f64), PublishedError> {
        let range = self
            .panels
            .iter()
            .find(|p| p.quantity == quantity)
            .and_then(|p| p.axes.get(axis))
            .map(|a| a.range.as_slice())
            .ok_or_else(|| self.missing(format!("panel `{quantity}` with axis `{axis}`")))?;
        match range {
            [lower, upper] => Ok((
                parse_printed(&self.id, lower)?,
                parse_printed(&self.id, upper)?,
            )),
            _ => Err(self.missing(format!(
                "two-value range of axis `{axis}` of panel `{quantity}`"
            ))),
        }
    }
}
