//! One table value rendered three ways: CSV (plain numbers, for machines),
//! Markdown (for the report and code hosts) and LaTeX booktabs (for papers).
//!
//! CSV cells carry full precision (shortest round-trip representation), so a
//! rerun that changes nothing produces byte-identical files. Markdown and LaTeX
//! use each column's display precision.

mod rows;

pub use rows::{columns_of, RowError};

use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// A table artifact: a caption, named columns, rows of cells and notes
/// (provenance such as "computed from reconstructed data").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table {
    pub caption: String,
    pub columns: Vec<Column>,
    pub rows: Vec<Vec<Cell>>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

/// A column: its CSV header (units in the name, e.g. `slope_N_per_deg`) and how
/// its numbers are shown in Markdown/LaTeX.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    pub name: String,
    pub display: Precision,
}

/// Display precision of a column's numbers in Markdown and LaTeX.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Precision {
    /// The shortest text that round-trips (factor levels, counts, ids).
    Plain,
    /// Significant figures, switching to scientific notation for very small or
    /// large magnitudes.
    Significant(u8),
    /// Fixed number of decimals.
    Decimals(u8),
}

/// The row of a table of named quantities (`quantity`, `value`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QuantityRow {
    pub quantity: String,
    pub value: Option<f64>,
}

impl QuantityRow {
    pub fn new(quantity: impl Into<String>, value: impl Into<Option<f64>>) -> Self {
        Self {
            quantity: quantity.into(),
            value: value.into(),
        }
    }

    /// The value of `quantity` among `rows`.
    pub fn find(rows: &[Self], quantity: &str) -> Option<f64> {
        rows.iter().find(|r| r.quantity == quantity)?.value
    }
}

/// One cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Cell {
    Number(f64),
    Text(String),
    Missing,
}

impl From<f64> for Cell {
    fn from(x: f64) -> Self {
        Cell::Number(x)
    }
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Cell::Text(s.to_owned())
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Self {
        Cell::Text(s)
    }
}

impl From<usize> for Cell {
    fn from(x: usize) -> Self {
        Cell::Number(x as f64)
    }
}

impl<T: Into<Cell>> From<Option<T>> for Cell {
    fn from(x: Option<T>) -> Self {
        x.map_or(Cell::Missing, Into::into)
    }
}

impl Table {
    /// An empty table with the given caption and columns shown as
    /// [`Precision::Plain`]; use [`Table::with_precision`] for measured values.
    pub fn new(caption: impl Into<String>, columns: &[&str]) -> Self {
        Self {
            caption: caption.into(),
            columns: columns
                .iter()
                .map(|c| Column {
                    name: (*c).to_owned(),
                    display: Precision::Plain,
                })
                .collect(),
            rows: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// Sets the display precision of column `name`.
    ///
    /// # Panics
    /// If there is no such column (a programming error in a step).
    pub fn with_precision(mut self, name: &str, display: Precision) -> Self {
        let col = self
            .columns
            .iter_mut()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("table has no column `{name}`"));
        col.display = display;
        self
    }

    /// Sets every column's display precision.
    pub fn with_all_precision(mut self, display: Precision) -> Self {
        for c in &mut self.columns {
            c.display = display;
        }
        self
    }

    /// Appends a row.
    ///
    /// # Panics
    /// If the row length differs from the number of columns.
    pub fn push(&mut self, row: Vec<Cell>) {
        assert_eq!(
            row.len(),
            self.columns.len(),
            "row has {} cells, table `{}` has {} columns",
            row.len(),
            self.caption,
            self.columns.len()
        );
        self.rows.push(row);
    }

    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// Index of column `name`.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.name == name)
    }

    /// The number in row `row`, column `name`, if it is a number.
    pub fn number(&self, row: usize, name: &str) -> Option<f64> {
        match self.rows.get(row)?.get(self.column_index(name)?)? {
            Cell::Number(x) => Some(*x),
            _ => None,
        }
    }

    /// CSV: a header row and plain numbers at full precision (RFC 4180 quoting
    /// for text that needs it). Notes are not part of the CSV; they travel in the
    /// Markdown/LaTeX renderings and the report.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        let header: Vec<String> = self.columns.iter().map(|c| csv_text(&c.name)).collect();
        out.push_str(&header.join(","));
        out.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row
                .iter()
                .map(|cell| match cell {
                    Cell::Number(x) => format_full(*x),
                    Cell::Text(s) => csv_text(s),
                    Cell::Missing => String::new(),
                })
                .collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }

    /// GitHub-flavoured Markdown with the caption in bold and the notes below.
    pub fn to_markdown(&self) -> String {
        let mut out = format!("**{}**\n\n", self.caption);
        let header: Vec<String> = self.columns.iter().map(|c| md_text(&c.name)).collect();
        let _ = writeln!(out, "| {} |", header.join(" | "));
        let rule: Vec<&str> = self.columns.iter().map(|_| "---").collect();
        let _ = writeln!(out, "| {} |", rule.join(" | "));
        for row in &self.rows {
            let cells: Vec<String> = row
                .iter()
                .zip(&self.columns)
                .map(|(cell, col)| match cell {
                    Cell::Number(x) => format_display(*x, col.display),
                    Cell::Text(s) => md_text(s),
                    Cell::Missing => "–".to_owned(),
                })
                .collect();
            let _ = writeln!(out, "| {} |", cells.join(" | "));
        }
        for note in &self.notes {
            let _ = write!(out, "\n_{}_\n", md_text(note));
        }
        out
    }

    /// A LaTeX `table` with booktabs rules (`\usepackage{booktabs}`).
    pub fn to_latex(&self) -> String {
        let mut out = String::from("\\begin{table}[htbp]\n\\centering\n");
        let _ = writeln!(out, "\\caption{{{}}}", tex_text(&self.caption));
        let align: String = self
            .columns
            .iter()
            .enumerate()
            .map(|(j, _)| if self.is_numeric_column(j) { 'r' } else { 'l' })
            .collect();
        let _ = writeln!(out, "\\begin{{tabular}}{{{align}}}\n\\toprule");
        let header: Vec<String> = self.columns.iter().map(|c| tex_text(&c.name)).collect();
        let _ = writeln!(out, "{} \\\\\n\\midrule", header.join(" & "));
        for row in &self.rows {
            let cells: Vec<String> = row
                .iter()
                .zip(&self.columns)
                .map(|(cell, col)| match cell {
                    Cell::Number(x) => {
                        format!("${}$", tex_number(&format_display(*x, col.display)))
                    }
                    Cell::Text(s) => tex_text(s),
                    Cell::Missing => "--".to_owned(),
                })
                .collect();
            let _ = writeln!(out, "{} \\\\", cells.join(" & "));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
        for note in &self.notes {
            let _ = writeln!(out, "\\par\\smallskip\\footnotesize {}", tex_text(note));
        }
        out.push_str("\\end{table}\n");
        out
    }

    fn is_numeric_column(&self, j: usize) -> bool {
        self.rows
            .iter()
            .all(|r| matches!(r[j], Cell::Number(_) | Cell::Missing))
    }
}

/// Full-precision, locale-free number text: the shortest representation that
/// round-trips, in scientific notation outside [1e-4, 1e15).
pub fn format_full(x: f64) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let a = x.abs();
    if a == 0.0 {
        "0".into()
    } else if (1e-4..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Number text at a display precision.
pub fn format_display(x: f64, p: Precision) -> String {
    if !x.is_finite() {
        return format_full(x);
    }
    match p {
        Precision::Plain => format_full(x),
        Precision::Decimals(d) => {
            let s = format!("{:.*}", d as usize, x);
            if s.trim_start_matches('-')
                .chars()
                .all(|c| c == '0' || c == '.')
            {
                s.trim_start_matches('-').to_owned()
            } else {
                s
            }
        }
        Precision::Significant(n) => format_significant(x, n.max(1)),
    }
}

/// `n` significant figures; scientific notation (`1.23e-5`) when the magnitude
/// is below 1e-3 or at least 1e6.
pub fn format_significant(x: f64, n: u8) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let n = n as i32;
    let a = x.abs();
    // Round first, then decide the exponent, so 9.9996 → "10.00", not "9.9996".
    let rounded = mavpc_numerics::decimal::round_significant(x, n as usize);
    let exp = rounded.abs().log10().floor() as i32;
    if !(1e-3..1e6).contains(&a) {
        return format!("{:.*e}", (n - 1) as usize, x);
    }
    let decimals = (n - 1 - exp).max(0) as usize;
    format!("{rounded:.decimals$}")
}

fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

fn md_text(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// Escapes LaTeX special characters in running text.
pub fn tex_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '\\' => out.push_str("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(ch);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            _ => out.push(ch),
        }
    }
    out
}

/// `1.23e-5` → `1.23\times10^{-5}` inside math mode.
fn tex_number(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) => format!("{m}\\times10^{{{}}}", e.trim_start_matches('+')),
        None => s.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Table {
        let mut t = Table::new(
            "Lift slope, 10% & more",
            &["beta_deg", "slope_N_per_deg", "label"],
        )
        .with_precision("slope_N_per_deg", Precision::Decimals(4));
        t.push(vec![0.0.into(), 0.52104.into(), "a,b".into()]);
        t.push(vec![(-3.0).into(), 1.2e-7.into(), Cell::Missing]);
        t.note("computed from reconstructed data")
    }

    #[test]
    fn csv_is_plain_and_round_trips() {
        let csv = sample().to_csv();
        assert_eq!(
            csv,
            "beta_deg,slope_N_per_deg,label\n0,0.52104,\"a,b\"\n-3,1.2e-7,\n"
        );
        for x in [0.1, 1.0 / 3.0, -2.5e-9, 6.02e23, 123456.789] {
            assert_eq!(format_full(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn display_precision() {
        assert_eq!(format_significant(0.0123456, 3), "0.0123");
        assert_eq!(format_significant(9.9996, 4), "10.00");
        assert_eq!(format_significant(-1.234e-5, 3), "-1.23e-5");
        assert_eq!(format_significant(13.94, 4), "13.94");
        assert_eq!(format_display(-0.00001, Precision::Decimals(2)), "0.00");
    }

    #[test]
    fn markdown_and_latex_render_every_row() {
        let t = sample();
        let md = t.to_markdown();
        assert!(md.contains("| 0 | 0.5210 | a,b |"), "{md}");
        assert!(md.contains("_computed from reconstructed data_"));
        let tex = t.to_latex();
        assert!(tex.contains("\\caption{Lift slope, 10\\% \\& more}"));
        assert!(tex.contains("$0.0000$"), "{tex}");
        assert!(tex.contains("\\toprule") && tex.contains("\\bottomrule"));
    }
}
