//! Reading and validating tabular data files with polars.
//!
//! polars parses the CSV (with `#` comment lines for provenance headers) and
//! types it from the [`CsvSchema`] (numbers as `f64`, text as strings); nulls,
//! non-finite values, levels and repeated runs are then checked column by
//! column, so that an error names the file, the line, the column and what was
//! expected, before any analysis sees the data. The result is a typed
//! [`DataFrame`] in which every run is unique.
//!
//! Files as spreadsheets, LabVIEW and pandas export them read as they are: a
//! UTF-8 byte-order mark, CRLF line ends, quoted cells, columns in any order,
//! extra columns, no final newline, and a second header row of units (checked
//! against the schema's units) are all accepted.

use polars::prelude::*;
use polars_io::prelude::*;
use std::collections::BTreeMap;
use std::fmt;
use std::io::Cursor;
use std::sync::Arc;

/// The expected type of a column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnType {
    /// A finite number.
    Number,
    /// Free text (identifiers, labels).
    Text,
}

/// One expected column.
#[derive(Debug, Clone)]
pub struct ColumnSpec {
    pub name: String,
    pub ty: ColumnType,
    /// Unit, for messages and documentation (also carried in the name).
    pub unit: &'static str,
    /// Allowed values (numbers compared to 1e-9 relative), if restricted.
    pub levels: Option<Vec<Level>>,
    pub doc: &'static str,
}

/// An allowed value.
#[derive(Debug, Clone, PartialEq)]
pub enum Level {
    Number(f64),
    Text(&'static str),
}

impl fmt::Display for Level {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Level::Number(x) => write!(f, "{x}"),
            Level::Text(s) => f.write_str(s),
        }
    }
}

impl ColumnSpec {
    pub fn number(name: impl Into<String>, unit: &'static str, doc: &'static str) -> Self {
        Self {
            name: name.into(),
            ty: ColumnType::Number,
            unit,
            levels: None,
            doc,
        }
    }

    pub fn text(name: impl Into<String>, doc: &'static str) -> Self {
        Self {
            name: name.into(),
            ty: ColumnType::Text,
            unit: "",
            levels: None,
            doc,
        }
    }

    /// Restricts a number column to `levels`.
    pub fn levels(mut self, levels: &[f64]) -> Self {
        self.levels = Some(levels.iter().map(|&x| Level::Number(x)).collect());
        self
    }

    /// Restricts a text column to `levels`.
    pub fn text_levels(mut self, levels: &[&'static str]) -> Self {
        self.levels = Some(levels.iter().map(|&s| Level::Text(s)).collect());
        self
    }
}

/// The columns a file must have, and which of them identify a run.
#[derive(Debug, Clone)]
pub struct CsvSchema {
    /// What the file holds, for messages ("static RMIT tunnel data").
    pub description: &'static str,
    pub columns: Vec<ColumnSpec>,
    /// Columns whose combination must be unique (one row per run).
    pub key: Vec<&'static str>,
}

/// A data file that does not follow its schema.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}{}{}: {message}", line.map(|l| format!(":{l}")).unwrap_or_default(), column.as_ref().map(|c| format!(", column `{c}`")).unwrap_or_default())]
pub struct IngestError {
    pub file: String,
    /// 1-based line in the file.
    pub line: Option<usize>,
    pub column: Option<String>,
    pub message: String,
}

/// The UTF-8 byte-order mark some tools write before the first line.
const BYTE_ORDER_MARK: &[u8] = b"\xEF\xBB\xBF";

/// `bytes` without a leading UTF-8 byte-order mark.
pub fn without_byte_order_mark(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(BYTE_ORDER_MARK).unwrap_or(bytes)
}

/// Parses and validates `bytes` (the content of `file`) against `schema`.
pub fn read_csv(file: &str, bytes: &[u8], schema: &CsvSchema) -> Result<DataFrame, IngestError> {
    let err = |line: Option<usize>, column: Option<&str>, message: String| IngestError {
        file: file.to_owned(),
        line,
        column: column.map(str::to_owned),
        message,
    };
    let bytes = without_byte_order_mark(bytes);
    let (header_line, mut data_lines) = line_numbers(bytes);
    let mut raw = read_text_frame(bytes, schema, data_lines.len()).map_err(|e| match e {
        FrameError::Unreadable(message) => err(None, None, message),
        FrameError::NoRows(message) => err(header_line, None, message),
    })?;
    check_required_columns(&raw, schema).map_err(|message| err(header_line, None, message))?;
    let units_rows = usize::from(is_units_row(&raw, schema));
    if units_rows == 1 {
        check_units_row(&raw, schema)
            .map_err(|(column, message)| err(Some(data_lines[0]), Some(&column), message))?;
        raw = raw.slice(1, raw.height() - 1);
        data_lines.remove(0);
        if raw.height() == 0 {
            return Err(err(
                header_line,
                None,
                "the file has a header and a units row but no data rows".into(),
            ));
        }
    }
    let typed = read_typed_frame(bytes, schema, units_rows, raw.height())
        .map_err(|message| err(None, None, message))?;
    let mut columns = Vec::with_capacity(schema.columns.len());
    for spec in &schema.columns {
        let cells = raw
            .column(&spec.name)
            .and_then(|c| c.str().cloned())
            .map_err(|e| {
                err(
                    header_line,
                    Some(&spec.name),
                    format!("cannot read the column: {e}"),
                )
            })?;
        let column = match spec.ty {
            ColumnType::Number => typed
                .column(&spec.name)
                .and_then(|c| c.f64().cloned())
                .map_err(|e| (0, format!("cannot read the column as numbers: {e}")))
                .and_then(|parsed| number_column(spec, &parsed, &cells)),
            ColumnType::Text => text_column(spec, &cells),
        }
        .map_err(|(row, message)| err(Some(data_lines[row]), Some(&spec.name), message))?;
        columns.push(column);
    }
    let df = DataFrame::new(raw.height(), columns).map_err(|e| err(None, None, e.to_string()))?;
    check_unique_runs(&df, schema, &data_lines)
        .map_err(|(line, message)| err(line, None, message))?;
    Ok(df)
}

/// Why a file gives no frame of text cells.
enum FrameError {
    /// Not CSV, or not all its data lines parsed.
    Unreadable(String),
    /// A header and nothing else.
    NoRows(String),
}

/// The file as a frame of text cells (`#` lines skipped), with one row per data
/// line and at least one row.
fn read_text_frame(
    bytes: &[u8],
    schema: &CsvSchema,
    data_lines: usize,
) -> Result<DataFrame, FrameError> {
    let raw = CsvReadOptions::default()
        .with_has_header(true)
        .with_infer_schema_length(Some(0)) // every column as text: cells are checked below
        .with_parse_options(CsvParseOptions::default().with_comment_prefix(Some("#")))
        .into_reader_with_file_handle(Cursor::new(bytes.to_vec()))
        .finish()
        .map_err(|e| {
            FrameError::Unreadable(format!(
                "not a readable CSV file ({} expected): {e}",
                schema.description
            ))
        })?;
    if raw.height() != data_lines {
        return Err(FrameError::Unreadable(format!(
            "parsed {} rows but the file has {data_lines} data lines (unbalanced quotes?)",
            raw.height(),
        )));
    }
    if raw.height() == 0 {
        return Err(FrameError::NoRows(
            "the file has a header but no data rows".into(),
        ));
    }
    Ok(raw)
}

/// The data rows as polars types them: number columns parsed as `f64` by
/// polars' CSV reader (a cell it cannot parse, or an empty one, is null), text
/// columns as strings; `units_rows` rows after the header are skipped.
fn read_typed_frame(
    bytes: &[u8],
    schema: &CsvSchema,
    units_rows: usize,
    rows: usize,
) -> Result<DataFrame, String> {
    let dtypes = Schema::from_iter(schema.columns.iter().map(|c| {
        let dtype = match c.ty {
            ColumnType::Number => DataType::Float64,
            ColumnType::Text => DataType::String,
        };
        Field::new(c.name.as_str().into(), dtype)
    }));
    let typed = CsvReadOptions::default()
        .with_has_header(true)
        .with_schema_overwrite(Some(Arc::new(dtypes)))
        .with_infer_schema_length(Some(0))
        .with_ignore_errors(true) // unparsable cells become null and are explained below
        .with_skip_rows_after_header(units_rows)
        .with_parse_options(CsvParseOptions::default().with_comment_prefix(Some("#")))
        .into_reader_with_file_handle(Cursor::new(bytes.to_vec()))
        .finish()
        .map_err(|e| format!("not a readable CSV file: {e}"))?;
    if typed.height() != rows {
        return Err(format!(
            "read {} typed rows but {rows} data rows",
            typed.height()
        ));
    }
    Ok(typed)
}

/// The first cell of `column` (trimmed), if any.
fn first_cell(raw: &DataFrame, column: &str) -> Option<String> {
    let cells = raw.column(column).ok()?.str().ok()?.clone();
    cells.get(0).map(|c| c.trim().to_owned())
}

/// Whether the first data row is a row of units (a second header row): no
/// number column of the schema holds a number there.
fn is_units_row(raw: &DataFrame, schema: &CsvSchema) -> bool {
    let mut numbers = schema
        .columns
        .iter()
        .filter(|c| c.ty == ColumnType::Number)
        .peekable();
    numbers.peek().is_some()
        && numbers.all(|c| {
            first_cell(raw, &c.name).is_some_and(|t| !t.is_empty() && t.parse::<f64>().is_err())
        })
}

/// Each unit of a units row must be the schema's (or blank, `-` or `1` for a
/// dimensionless or text column); an error names the column.
fn check_units_row(raw: &DataFrame, schema: &CsvSchema) -> Result<(), (String, String)> {
    for c in &schema.columns {
        let unit = first_cell(raw, &c.name).unwrap_or_default();
        let dimensionless = matches!(c.unit, "" | "1");
        let blank = matches!(unit.as_str(), "" | "-" | "–" | "1");
        let ok = unit == c.unit || (dimensionless && blank) || (c.ty == ColumnType::Text && blank);
        if !ok {
            let expected = if dimensionless { "none" } else { c.unit };
            return Err((
                c.name.clone(),
                format!(
                    "the units row gives `{unit}`; expected `{expected}` (convert the column, or correct the unit)"
                ),
            ));
        }
    }
    Ok(())
}

/// Every column of the schema must be in the header (extra columns are allowed).
fn check_required_columns(raw: &DataFrame, schema: &CsvSchema) -> Result<(), String> {
    let present: Vec<String> = raw
        .get_column_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let missing: Vec<&str> = schema
        .columns
        .iter()
        .map(|c| c.name.as_str())
        .filter(|n| !present.iter().any(|p| p == n))
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    Err(format!(
        "missing required column(s) {} for {}; the header has: {}",
        missing
            .iter()
            .map(|m| format!("`{m}`"))
            .collect::<Vec<_>>()
            .join(", "),
        schema.description,
        present.join(", ")
    ))
}

/// A number column as polars parsed it: every cell a finite number, at one of
/// the allowed levels if any; an error gives the data row (0-based) and the
/// message. A cell polars left null is explained from its text; polars' float
/// reader skips leading blanks but not trailing ones (fixed-width exports pad
/// with them), so a number padded on the right is read from its trimmed text.
fn number_column(
    spec: &ColumnSpec,
    parsed: &Float64Chunked,
    cells: &StringChunked,
) -> Result<Column, (usize, String)> {
    let text = |row: usize| cells.get(row).map(str::trim).unwrap_or("").to_owned();
    let mut values = Vec::with_capacity(parsed.len());
    for (row, value) in parsed.iter().enumerate() {
        let x = match value {
            Some(x) => x,
            None if text(row).is_empty() => {
                return Err((
                    row,
                    format!("empty cell; expected a number in {}", unit_text(spec)),
                ))
            }
            None => text(row).parse::<f64>().map_err(|_| {
                (
                    row,
                    format!(
                        "`{}` is not a number (expected {})",
                        text(row),
                        unit_text(spec)
                    ),
                )
            })?,
        };
        values.push(x);
    }
    let values = Float64Chunked::from_vec(spec.name.as_str().into(), values);
    if let Some(row) = values.is_finite().iter().position(|f| f != Some(true)) {
        return Err((
            row,
            format!(
                "`{}` is not finite; NaN and infinite values are not allowed",
                text(row)
            ),
        ));
    }
    if let Some(levels) = &spec.levels {
        let allowed = |x: f64| {
            levels
                .iter()
                .any(|l| matches!(l, Level::Number(v) if (v - x).abs() <= 1e-9 * v.abs().max(1.0)))
        };
        if let Some((row, x)) = values
            .into_no_null_iter()
            .enumerate()
            .find(|&(_, x)| !allowed(x))
        {
            return Err((
                row,
                format!(
                    "{x} is not an allowed level; expected one of {}",
                    list(levels)
                ),
            ));
        }
    }
    Ok(values.into_column())
}

/// A text column: every cell non-empty, one of the allowed levels if any; an
/// error gives the data row (0-based) and the message.
fn text_column(spec: &ColumnSpec, cells: &StringChunked) -> Result<Column, (usize, String)> {
    let mut values = Vec::with_capacity(cells.len());
    for (row, cell) in cells.iter().enumerate() {
        let text = cell.map(str::trim).unwrap_or("");
        if text.is_empty() {
            return Err((row, "empty cell; expected text".into()));
        }
        if let Some(levels) = &spec.levels {
            if !levels
                .iter()
                .any(|l| matches!(l, Level::Text(s) if *s == text))
            {
                return Err((
                    row,
                    format!("`{text}` is not allowed; expected one of {}", list(levels)),
                ));
            }
        }
        values.push(text.to_owned());
    }
    Ok(Column::new(spec.name.as_str().into(), values))
}

/// Rejects repeated runs (same key columns) with the lines of both.
fn check_unique_runs(
    df: &DataFrame,
    schema: &CsvSchema,
    data_lines: &[usize],
) -> Result<(), (Option<usize>, String)> {
    if schema.key.is_empty() {
        return Ok(());
    }
    let keys = df
        .select(schema.key.iter().copied())
        .map_err(|e| (None, e.to_string()))?;
    let duplicated = keys.is_duplicated().map_err(|e| (None, e.to_string()))?;
    let rows: Vec<usize> = duplicated
        .iter()
        .enumerate()
        .filter_map(|(i, d)| d.unwrap_or(false).then_some(i))
        .collect();
    if rows.is_empty() {
        return Ok(());
    }
    // Group the duplicated rows by their key text to name a pair.
    let mut groups: BTreeMap<String, Vec<usize>> = BTreeMap::new();
    for &r in &rows {
        let key: Vec<String> = schema
            .key
            .iter()
            .map(|k| {
                df.column(k)
                    .ok()
                    .and_then(|c| c.get(r).ok())
                    .map_or_else(String::new, |v| v.to_string())
            })
            .collect();
        groups.entry(key.join(", ")).or_default().push(r);
    }
    let (key, group) = groups
        .iter()
        .min_by_key(|(_, g)| g[0])
        .expect("at least one duplicated group");
    Err((
        Some(data_lines[group[1]]),
        format!(
            "duplicate run: ({}) = ({key}) already appears on line {}; each run may appear once",
            schema.key.join(", "),
            data_lines[group[0]]
        ),
    ))
}

/// The column names of the header line (after `#` comments), for choosing a
/// schema variant before validation.
pub fn header_columns(bytes: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(without_byte_order_mark(bytes))
        .lines()
        .find(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|l| {
            l.split(',')
                .map(|c| c.trim().trim_matches('"').to_owned())
                .collect()
        })
        .unwrap_or_default()
}

/// The 1-based line of the header and of every data row (skipping `#`
/// comments and blank lines), so errors can point into the file.
fn line_numbers(bytes: &[u8]) -> (Option<usize>, Vec<usize>) {
    let text = String::from_utf8_lossy(bytes);
    let mut content = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|(i, _)| i + 1);
    let header = content.next();
    (header, content.collect())
}

fn unit_text(spec: &ColumnSpec) -> String {
    if spec.unit.is_empty() {
        "a number".into()
    } else {
        spec.unit.to_string()
    }
}

fn list(levels: &[Level]) -> String {
    levels
        .iter()
        .map(|l| l.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The values of a number column (after [`read_csv`] validated it).
pub fn numbers(df: &DataFrame, name: &str) -> Vec<f64> {
    df.column(name)
        .and_then(|c| c.f64().cloned())
        .map(|c| c.iter().map(|x| x.unwrap_or(f64::NAN)).collect())
        .unwrap_or_else(|_| panic!("validated frame has number column `{name}`"))
}

/// The values of a text column (after [`read_csv`] validated it).
pub fn texts(df: &DataFrame, name: &str) -> Vec<String> {
    df.column(name)
        .and_then(|c| c.str().cloned())
        .map(|c| c.iter().map(|s| s.unwrap_or_default().to_owned()).collect())
        .unwrap_or_else(|_| panic!("validated frame has text column `{name}`"))
}

/// A Markdown description of a schema (column, unit, allowed values), for
/// `data/README.md`-style documentation and error help.
pub fn describe(schema: &CsvSchema) -> String {
    let mut out = String::from(
        "| column | type | unit | allowed values | meaning |\n|---|---|---|---|---|\n",
    );
    for c in &schema.columns {
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} |\n",
            c.name,
            match c.ty {
                ColumnType::Number => "number",
                ColumnType::Text => "text",
            },
            if c.unit.is_empty() { "–" } else { c.unit },
            c.levels
                .as_ref()
                .map_or_else(|| "any".to_owned(), |l| list(l)),
            c.doc
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn schema() -> CsvSchema {
        CsvSchema {
            description: "test data",
            columns: vec![
                ColumnSpec::number("alpha_deg", "deg", "angle of attack").levels(&[-5.0, 0.0, 5.0]),
                ColumnSpec::number("lift_N", "N", "lift"),
                ColumnSpec::text("family", "model family").text_levels(&["sweep", "dihedral"]),
            ],
            key: vec!["alpha_deg", "family"],
        }
    }

    fn read(text: &str) -> Result<DataFrame, IngestError> {
        read_csv("data/t.csv", text.as_bytes(), &schema())
    }

    #[test]
    fn valid_file_with_comments_and_extra_columns() {
        let df = read("# reconstructed\n# more\nalpha_deg,lift_N,family,note\n-5,1.5,sweep,a\n0,2.5,sweep,b\n5,3.5,dihedral,c\n").unwrap();
        assert_eq!(numbers(&df, "lift_N"), vec![1.5, 2.5, 3.5]);
        assert_eq!(texts(&df, "family"), vec!["sweep", "sweep", "dihedral"]);
    }

    #[test]
    fn each_error_names_file_line_and_column() {
        let cases = [
            (
                "alpha_deg,family\n0,sweep\n",
                Some(1),
                None,
                "missing required column(s) `lift_N`",
            ),
            (
                "alpha_deg,lift_N,family\n0,1,sweep\n5,x,sweep\n",
                Some(3),
                Some("lift_N"),
                "`x` is not a number",
            ),
            (
                "alpha_deg,lift_N,family\n0,NaN,sweep\n",
                Some(2),
                Some("lift_N"),
                "is not finite",
            ),
            (
                "alpha_deg,lift_N,family\n# c\n0,inf,sweep\n",
                Some(3),
                Some("lift_N"),
                "is not finite",
            ),
            (
                "alpha_deg,lift_N,family\n7,1,sweep\n",
                Some(2),
                Some("alpha_deg"),
                "7 is not an allowed level; expected one of -5, 0, 5",
            ),
            (
                "alpha_deg,lift_N,family\n0,1,swept\n",
                Some(2),
                Some("family"),
                "`swept` is not allowed",
            ),
            (
                "alpha_deg,lift_N,family\n0,,sweep\n",
                Some(2),
                Some("lift_N"),
                "empty cell",
            ),
            (
                "alpha_deg,lift_N,family\n0,1,sweep\n5,1,sweep\n0,2,sweep\n",
                Some(4),
                None,
                "duplicate run: (alpha_deg, family) = (0.0, \"sweep\") already appears on line 2",
            ),
            ("alpha_deg,lift_N,family\n", Some(1), None, "no data rows"),
        ];
        for (text, line, column, needle) in cases {
            let e = read(text).unwrap_err();
            assert_eq!(e.line, line, "{e}");
            assert_eq!(e.column.as_deref(), column, "{e}");
            assert!(
                e.to_string().contains(needle),
                "`{e}` should contain `{needle}`"
            );
            assert!(e.to_string().starts_with("data/t.csv"), "{e}");
        }
    }

    /// The frame as comparable text: every schema column in schema order.
    fn table_text(df: &DataFrame) -> String {
        let s = schema();
        let mut out = String::new();
        for c in &s.columns {
            let cells: Vec<String> = match c.ty {
                ColumnType::Number => numbers(df, &c.name)
                    .iter()
                    .map(|x| format!("{x:?}"))
                    .collect(),
                ColumnType::Text => texts(df, &c.name),
            };
            out.push_str(&format!("{}={}\n", c.name, cells.join(",")));
        }
        out
    }

    #[test]
    fn export_quirks_read_to_identical_tables() {
        let plain =
            "# provenance\nalpha_deg,lift_N,family\n-5,1.5,sweep\n0,2.5,sweep\n5,3.5,dihedral\n";
        let want = table_text(&read(plain).unwrap());
        let quirks = [
            ("byte-order mark", format!("\u{feff}{plain}")),
            ("CRLF", plain.replace('\n', "\r\n")),
            ("BOM and CRLF", format!("\u{feff}{}", plain.replace('\n', "\r\n"))),
            (
                "quoted cells",
                "alpha_deg,lift_N,family\n\"-5\",\"1.5\",\"sweep\"\n\"0\",\"2.5\",sweep\n5,\"3.5\",\"dihedral\"\n".to_owned(),
            ),
            (
                "columns in another order, extra column",
                "family,note,lift_N,alpha_deg\nsweep,x,1.5,-5\nsweep,y,2.5,0\ndihedral,z,3.5,5\n".to_owned(),
            ),
            ("no final newline", plain.trim_end().to_owned()),
            (
                "cells padded with blanks",
                "alpha_deg,lift_N,family\n-5 , 1.5,sweep \n 0,2.5 ,sweep\n5,3.5,dihedral\n".to_owned(),
            ),
            (
                "units row",
                "alpha_deg,lift_N,family\ndeg,N,\n-5,1.5,sweep\n0,2.5,sweep\n5,3.5,dihedral\n".to_owned(),
            ),
            (
                "units row, CRLF, BOM",
                "\u{feff}# c\r\nalpha_deg,lift_N,family\r\n\"deg\",\"N\",\"-\"\r\n-5,1.5,sweep\r\n0,2.5,sweep\r\n5,3.5,dihedral".to_owned(),
            ),
        ];
        for (quirk, text) in quirks {
            let got = read(&text).unwrap_or_else(|e| panic!("{quirk}: {e}"));
            assert_eq!(table_text(&got), want, "{quirk}");
        }
        // Error lines still count the file's own lines after a BOM and a units row.
        let e = read("\u{feff}# c\nalpha_deg,lift_N,family\ndeg,N,\n0,x,sweep\n").unwrap_err();
        assert_eq!(
            (e.line, e.column.as_deref()),
            (Some(4), Some("lift_N")),
            "{e}"
        );
    }

    #[test]
    fn a_wrong_unit_in_the_units_row_names_line_and_column() {
        let e = read("alpha_deg,lift_N,family\nrad,N,\n0,1,sweep\n").unwrap_err();
        assert_eq!(
            (e.line, e.column.as_deref()),
            (Some(2), Some("alpha_deg")),
            "{e}"
        );
        assert!(e.to_string().contains("gives `rad`; expected `deg`"), "{e}");
        let e = read("alpha_deg,lift_N,family\ndeg,N,\n").unwrap_err();
        assert!(e.to_string().contains("units row but no data rows"), "{e}");
    }
}
