//! Typed access to `data/published/*.yaml` (format: `data/published/README.md`): every
//! number is kept as its printed string and parsed only on request, so that a
//! comparison can derive its tolerance from the printed digits.
//!
//! Read only by the report and by `mavpc reconstruct-data`; the pipeline's
//! computations never see published numbers.
mod errata;

pub use errata::{Erratum, ErratumKind};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// One published-values file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PublishedDocument {
    pub source: String,
    pub entries: Vec<PublishedEntry>,
    /// Where the printed values of these entries are wrong, with the evidence.
    #[serde(default)]
    pub errata: Vec<Erratum>,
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
    /// Empty where the scan is illegible (`null` in the transcription).
    #[serde(deserialize_with = "illegible_as_empty")]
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
    /// Empty where the scan is illegible (`null` in the transcription).
    #[serde(deserialize_with = "illegible_as_empty")]
    pub label: String,
    /// Extreme tick labels; an illegible one (`null`) is empty.
    #[serde(default, deserialize_with = "illegible_items_as_empty")]
    pub range: Vec<String>,
}

/// A transcribed string that the scan does not show (`null`) as the empty
/// string: no number can be parsed from it, and nothing prints it as "null".
fn illegible_as_empty<'de, D: serde::Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    Ok(Option::<String>::deserialize(d)?.unwrap_or_default())
}

/// [`illegible_as_empty`] for each string of a list.
fn illegible_items_as_empty<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Vec<String>, D::Error> {
    let items = Vec::<Option<String>>::deserialize(d)?;
    Ok(items.into_iter().map(Option::unwrap_or_default).collect())
}

impl PublishedDocument {
    /// Parses a YAML document and checks its errata; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Self, PublishedError> {
        let document: Self = mavpc_yaml::from_str(text).map_err(|e| PublishedError::Parse {
            what: file.to_owned(),
            message: e.to_string(),
        })?;
        errata::check(file, &document)?;
        Ok(document)
    }

    /// Parses a YAML document given as text (errors name it "published values (YAML)").
    pub fn from_yaml_str(text: &str) -> Result<Self, PublishedError> {
        Self::parse("published values (YAML)", text)
    }

    /// Loads a YAML file.
    pub fn load(path: &Path) -> Result<Self, PublishedError> {
        let text = std::fs::read_to_string(path).map_err(|e| PublishedError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::parse(&path.display().to_string(), &text)
    }

    /// Parses the documents read together, (file name, text) each, and checks
    /// what spans them: no two errata share an id.
    pub fn parse_all<'t>(
        files: impl IntoIterator<Item = (&'t str, &'t str)>,
    ) -> Result<Vec<Self>, PublishedError> {
        let mut ids = BTreeMap::new();
        files
            .into_iter()
            .map(|(file, text)| {
                let document = Self::parse(file, text)?;
                errata::check_unique_ids(file, &document.errata, &mut ids)?;
                Ok(document)
            })
            .collect()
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
    #[error("{file}: erratum `{id}`, field `{field}`: {message}")]
    Erratum {
        file: String,
        id: String,
        field: &'static str,
        message: String,
    },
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

    /// The printed text of `item`, named as the report's comparisons name it:
    /// `label: column` for a table cell (the label is the row's leading cells
    /// joined by ", "), a value's name, `symbol(row,column)` for a matrix entry
    /// (1-based numbers, or state and input names). None for the kinds whose
    /// items are not transcribed one by one (figures, formulas).
    pub fn printed_item(&self, item: &str) -> Result<Option<&str>, PublishedError> {
        match self.kind.as_str() {
            "table" => {
                let (label, column) = item
                    .rsplit_once(": ")
                    .ok_or_else(|| self.missing(format!("cell `{item}` (`label: column`)")))?;
                self.cell(self.row_led_by(label)?, column).map(Some)
            }
            "values" => self
                .values
                .get(item)
                .map(|v| Some(v.printed.as_str()))
                .ok_or_else(|| self.missing(format!("value `{item}`"))),
            "matrices" => self.matrix_item(item).map(Some),
            _ => Ok(None),
        }
    }

    /// Index of the row whose leading cells, joined by ", ", read `label`.
    fn row_led_by(&self, label: &str) -> Result<usize, PublishedError> {
        self.rows
            .iter()
            .position(|row| {
                let mut leading = String::new();
                row.iter().map_while(Option::as_deref).any(|cell| {
                    if !leading.is_empty() {
                        leading.push_str(", ");
                    }
                    leading.push_str(cell);
                    leading == label
                })
            })
            .ok_or_else(|| self.missing(format!("row `{label}`")))
    }

    /// The printed entry `symbol(row,column)` of a matrix.
    fn matrix_item(&self, item: &str) -> Result<&str, PublishedError> {
        let index = |name: &str| match name.parse::<usize>() {
            Ok(n) => n.checked_sub(1),
            Err(_) => (self.states.iter().position(|s| s == name))
                .or_else(|| self.inputs.iter().position(|s| s == name)),
        };
        item.strip_suffix(')')
            .and_then(|i| i.split_once('('))
            .and_then(|(symbol, indices)| {
                let (row, column) = indices.split_once(',')?;
                let matrix = self.matrices.get(symbol)?;
                matrix.get(index(row)?)?.get(index(column)?)
            })
            .map(String::as_str)
            .ok_or_else(|| self.missing(format!("matrix entry `{item}`")))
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
