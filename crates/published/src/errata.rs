//! Errata of the publications: the `errata:` list of a published-values file
//! (format: `data/published/README.md`). Each erratum names the printed item it
//! corrects (the entry id and the item as the report's comparisons name it),
//! the printed and the corrected value, and the evidence: which other printed
//! table or equation contradicts the printed value, and which recomputation
//! shows it. The entries keep the printed value; only the report's comparisons
//! use the correction, and the report shows both.

use crate::{parse_printed, PublishedDocument, PublishedError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// What an erratum corrects.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ErratumKind {
    /// A printed number the report compares: `corrected` is a number.
    #[default]
    Number,
    /// A formula or a statement that no compared number depends on.
    Text,
}

/// One erratum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Erratum {
    pub id: String,
    /// Id of the published entry it corrects, in the same file.
    pub entry: String,
    /// The compared item, as the report's comparisons name it (see
    /// [`crate::PublishedEntry::printed_item`]).
    pub item: String,
    #[serde(default)]
    pub kind: ErratumKind,
    pub printed: String,
    pub corrected: String,
    /// The argument, with the numbers that make it.
    pub evidence: String,
}

impl Erratum {
    fn error(&self, file: &str, field: &'static str, message: String) -> PublishedError {
        PublishedError::Erratum {
            file: file.to_owned(),
            id: self.id.clone(),
            field,
            message,
        }
    }

    /// Checks the erratum against the document that holds it.
    fn check(&self, file: &str, document: &PublishedDocument) -> Result<(), PublishedError> {
        let fields = [
            ("id", &self.id),
            ("entry", &self.entry),
            ("item", &self.item),
            ("printed", &self.printed),
            ("corrected", &self.corrected),
            ("evidence", &self.evidence),
        ];
        if let Some((field, _)) = fields.iter().find(|(_, text)| text.trim().is_empty()) {
            return Err(self.error(file, field, "is empty".into()));
        }
        let entry = document.entry(&self.entry).map_err(|_| {
            let message = format!("no entry `{}` in this file", self.entry);
            self.error(file, "entry", message)
        })?;
        if self.kind == ErratumKind::Text {
            return Ok(());
        }
        if !parse_printed(&self.id, &self.corrected).is_ok_and(f64::is_finite) {
            let message = format!("`{}` is not a number", self.corrected);
            return Err(self.error(file, "corrected", message));
        }
        let printed = entry
            .printed_item(&self.item)
            .map_err(|e| self.error(file, "item", e.to_string()))?;
        match printed {
            Some(printed) if printed != self.printed => {
                let message = format!(
                    "`{}`, but entry `{}` prints `{printed}` at `{}`",
                    self.printed, self.entry, self.item
                );
                Err(self.error(file, "printed", message))
            }
            _ => Ok(()),
        }
    }
}

/// Checks every erratum of `document` (read from `file`).
pub(crate) fn check(file: &str, document: &PublishedDocument) -> Result<(), PublishedError> {
    check_unique_ids(file, &document.errata, &mut BTreeMap::new())?;
    document
        .errata
        .iter()
        .try_for_each(|e| e.check(file, document))
}

/// Records the ids of `errata` (from `file`) in `seen` (id → file), failing on
/// an id already there.
pub(crate) fn check_unique_ids(
    file: &str,
    errata: &[Erratum],
    seen: &mut BTreeMap<String, String>,
) -> Result<(), PublishedError> {
    for e in errata {
        if let Some(first) = seen.insert(e.id.clone(), file.to_owned()) {
            return Err(e.error(file, "id", format!("already used in `{first}`")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::{PublishedDocument, PublishedError};

    const ENTRIES: &str = "
source: roberts2012
entries:
  - id: table_4_6
    kind: table
    columns: [beta_deg, statistic, slope]
    rows:
      - ['0', null, '0.5210']
      - ['Mean', 'all', '0.5134']
  - id: eq_4_11
    kind: values
    values:
      x_np_m: {printed: '0.0610'}
  - id: eq_8_1
    kind: matrices
    states: [u, w]
    inputs: [delta_e]
    matrices:
      A: [['-0.02', '1.0'], ['2.402', '-15.27']]
      B: [['0.1'], ['3.798']]
  - id: eq_5_17
    kind: formula
";

    /// The document of `ENTRIES` with `errata` (YAML list items) appended.
    fn parse(errata: &str) -> Result<PublishedDocument, PublishedError> {
        PublishedDocument::parse("ch.yaml", &format!("{ENTRIES}errata:\n{errata}"))
    }

    fn erratum(entry: &str, item: &str, printed: &str, corrected: &str) -> String {
        format!(
            "  - {{id: E1, entry: {entry}, item: '{item}', printed: '{printed}', corrected: '{corrected}', evidence: why}}\n"
        )
    }

    fn error(errata: &str) -> String {
        parse(errata).unwrap_err().to_string()
    }

    #[test]
    fn items_name_cells_values_and_matrix_entries() {
        for (entry, item, printed) in [
            ("table_4_6", "Mean: slope", "0.5134"),
            ("table_4_6", "Mean, all: slope", "0.5134"),
            ("eq_4_11", "x_np_m", "0.0610"),
            ("eq_8_1", "A(w,u)", "2.402"),
            ("eq_8_1", "A(2,2)", "-15.27"),
            ("eq_8_1", "B(w,delta_e)", "3.798"),
        ] {
            let d = parse(&erratum(entry, item, printed, "1.0")).unwrap();
            assert_eq!(d.errata[0].item, item);
        }
        let text = "  - {id: E1, entry: eq_5_17, item: denominator, kind: text, printed: '⟨Δ²⟩', corrected: '⟨φ_k²⟩', evidence: why}\n";
        assert!(parse(text).is_ok());
    }

    #[test]
    fn errors_name_the_file_the_erratum_and_the_field() {
        let e = error(&erratum("table_4_7", "Mean: slope", "0.5134", "0.5314"));
        assert_eq!(
            e,
            "ch.yaml: erratum `E1`, field `entry`: no entry `table_4_7` in this file"
        );
        let e = error(&erratum("table_4_6", "Median: slope", "0.5134", "0.5314"));
        assert_eq!(
            e,
            "ch.yaml: erratum `E1`, field `item`: published entry `table_4_6` has no row `Median`"
        );
        let e = error(&erratum("eq_8_1", "A(p,r)", "-15.27", "15.27"));
        assert!(
            e.contains("field `item`") && e.contains("matrix entry `A(p,r)`"),
            "{e}"
        );
        let e = error(&erratum("eq_4_11", "x_np_m", "0.061", "0.0609"));
        assert_eq!(
            e,
            "ch.yaml: erratum `E1`, field `printed`: `0.061`, but entry `eq_4_11` prints `0.0610` at `x_np_m`"
        );
        let e = error(&erratum("eq_4_11", "x_np_m", "0.0610", "0.06O9"));
        assert_eq!(
            e,
            "ch.yaml: erratum `E1`, field `corrected`: `0.06O9` is not a number"
        );
        let e = error("  - {id: E1, entry: eq_4_11, item: x_np_m, printed: '0.0610', corrected: '0.0609', evidence: ' '}\n");
        assert_eq!(e, "ch.yaml: erratum `E1`, field `evidence`: is empty");
    }

    #[test]
    fn ids_are_unique_within_and_across_files() {
        let one = erratum("eq_4_11", "x_np_m", "0.0610", "0.0609");
        let e = error(&format!("{one}{one}"));
        assert_eq!(
            e,
            "ch.yaml: erratum `E1`, field `id`: already used in `ch.yaml`"
        );
        let text = format!("{ENTRIES}errata:\n{one}");
        let e = PublishedDocument::parse_all([("a.yaml", text.as_str()), ("b.yaml", &text)])
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "b.yaml: erratum `E1`, field `id`: already used in `a.yaml`"
        );
    }
}
