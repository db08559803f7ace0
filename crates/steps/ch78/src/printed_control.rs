//! Printed-model controls of Chapter 8: the same computation as the chain's,
//! done on the printed upstream digits. Set beside the chain's result, a
//! control tells "our upstream drifts" apart from "the printed result does
//! not follow from the printed model".
//!
//! - Eq 8-9: the LQR tracker designed, as the `lqr` step designs it, on the
//!   printed digits of Eq 8-2 (at I = 0, with the sign corrections of L_r and
//!   N_p the report applies) and the printed Q and R of Eq 8-8.
//! - Eq 8-2: its longitudinal block from the printed Eq 6-40 (which it
//!   repeats) and from the printed Eq 6-38 by the tangent linearization of
//!   Eq 6-39/6-40, each entry over the rounding of the printed coefficients.
//! - Tables 8-1/8-2: the mission success of Eq 8-11…8-13 from the printed
//!   conditionals, over their rounding.

use mavpc_numerics::control::{design_tracker, TrackerGains};
use mavpc_numerics::linsys::{Matrix, StateSpace};
use mavpc_numerics::probability::probability_label;
use mavpc_published::PublishedEntry;
use mavpc_report::assess::{printed_entry_range, printed_matrix as printed_cells};
use mavpc_report::comparison::{Interval, Printed};
use std::collections::BTreeMap;

/// A printed matrix (`symbol` of `entry`) as numbers, each entry passed
/// through `corrected(item, printed)` (the errata, items named
/// `symbol(state,column)`); None if one is missing or not a number, or the
/// size differs from `rows` × `columns`.
pub fn printed_matrix(
    entry: &PublishedEntry,
    symbol: &str,
    shape: (usize, usize),
    corrected: impl Fn(&str, &str) -> String,
) -> Option<Matrix> {
    let column_names = if symbol == "B" {
        &entry.inputs
    } else {
        &entry.states
    };
    let cells = printed_cells(entry, symbol, shape, |i, j, text| {
        let item = format!(
            "{symbol}({},{})",
            entry.states.get(i)?,
            column_names.get(j)?
        );
        Some(corrected(&item, text))
    })?;
    Some(Matrix::from_fn(shape.0, shape.1, |i, j| cells[i][j].value))
}

/// The tracker gains of `plant` with its A and B replaced by the printed
/// Eq 8-2 `eq_8_2` (A0, B) and weighted by the printed Eq 8-8 `eq_8_8` (Q, R).
pub fn gains_from_printed_model(
    plant: &StateSpace,
    tracked_state: &str,
    eq_8_2: &PublishedEntry,
    eq_8_8: &PublishedEntry,
    corrected: impl Fn(&str, &str) -> String,
) -> Option<TrackerGains> {
    let (n, m) = (plant.n_states(), plant.inputs.len());
    let mut printed = plant.clone();
    printed.a = printed_matrix(eq_8_2, "A0", (n, n), &corrected)?;
    printed.b = printed_matrix(eq_8_2, "B", (n, m), &corrected)?;
    let q = printed_matrix(eq_8_8, "Q", (n + 1, n + 1), |_, t| t.to_owned())?;
    let r = printed_matrix(eq_8_8, "R", (m, m), |_, t| t.to_owned())?;
    design_tracker(&printed, tracked_state, &q, &r).ok()
}

/// A longitudinal model A(Ĩ) = A0 + Ĩ·A1 with its elevator column, every
/// entry as the range the printed digits it comes from allow, indexed like
/// the printed equation (`states`).
#[derive(Debug, Clone, PartialEq)]
pub struct LongitudinalRanges {
    pub states: Vec<String>,
    pub a0: Vec<Vec<Interval>>,
    pub a1: Vec<Vec<Interval>>,
    pub b: Vec<Interval>,
}

impl LongitudinalRanges {
    /// Entry (`row`, `column`) of `A0` or `A1` by state name, or of `B` in
    /// row `row` (its one column, the elevator; `column` is not read).
    pub fn get(&self, symbol: &str, row: &str, column: &str) -> Option<Interval> {
        let index = |s: &str| self.states.iter().position(|x| x == s);
        let i = index(row)?;
        match symbol {
            "A0" => self.a0.get(i)?.get(index(column)?).copied(),
            "A1" => self.a1.get(i)?.get(index(column)?).copied(),
            "B" => self.b.get(i).copied(),
            _ => None,
        }
    }
}

/// The printed ranges of matrix `symbol` (n × columns) of `entry`, each
/// entry passed through `corrected(item, printed)` (items `symbol(i,j)`,
/// 1-based, as the Eq 6-40 errata name them).
fn ranges(
    entry: &PublishedEntry,
    symbol: &str,
    shape: (usize, usize),
    corrected: &impl Fn(&str, &str) -> String,
) -> Option<Vec<Vec<Interval>>> {
    let cells = printed_cells(entry, symbol, shape, |i, j, text| {
        Some(corrected(&format!("{symbol}({},{})", i + 1, j + 1), text))
    })?;
    Some(
        cells
            .iter()
            .map(|row| row.iter().map(printed_entry_range).collect())
            .collect(),
    )
}

/// Eq 6-40 as printed (`eq_6_40`, errata applied by `corrected`): the
/// longitudinal block Eq 8-2 repeats.
pub fn printed_linear_model(
    eq_6_40: &PublishedEntry,
    corrected: impl Fn(&str, &str) -> String,
) -> Option<LongitudinalRanges> {
    let n = eq_6_40.states.len();
    Some(LongitudinalRanges {
        states: eq_6_40.states.clone(),
        a0: ranges(eq_6_40, "A0", (n, n), &corrected)?,
        a1: ranges(eq_6_40, "A1", (n, n), &corrected)?,
        b: column(ranges(eq_6_40, "B", (n, 1), &corrected)?),
    })
}

/// Eq 6-40 from the printed Eq 6-38 (`eq_6_38`: A(I) = A0 + A1·I + A2·I²) by
/// the tangent linearization at `i0_pct` (Eq 6-39): A(I0) and A′(I0) =
/// A1 + 2·I0·A2, over the rounding of every printed coefficient; B as printed.
pub fn linearized_printed_quadratic(
    eq_6_38: &PublishedEntry,
    i0_pct: f64,
) -> Option<LongitudinalRanges> {
    let n = eq_6_38.states.len();
    let as_printed = |_: &str, t: &str| t.to_owned();
    let [c0, c1, c2] = ["A0", "A1", "A2"].map(|s| ranges(eq_6_38, s, (n, n), &as_printed));
    let (c0, c1, c2) = (c0?, c1?, c2?);
    let (i0, two_i0) = (Interval::exact(i0_pct), Interval::exact(2.0 * i0_pct));
    let combine = |f: &dyn Fn(usize, usize) -> Interval| -> Vec<Vec<Interval>> {
        (0..n).map(|i| (0..n).map(|j| f(i, j)).collect()).collect()
    };
    Some(LongitudinalRanges {
        states: eq_6_38.states.clone(),
        a0: combine(&|i, j| c0[i][j] + i0 * (c1[i][j] + i0 * c2[i][j])),
        a1: combine(&|i, j| c1[i][j] + two_i0 * c2[i][j]),
        b: column(ranges(eq_6_38, "B", (n, 1), &as_printed)?),
    })
}

/// The single column of an n × 1 matrix.
fn column(m: Vec<Vec<Interval>>) -> Vec<Interval> {
    m.into_iter().filter_map(|r| r.first().copied()).collect()
}

/// A printed Table 8-1/8-2: its events in printed order (the order of the
/// conditioning in Eq 8-11…8-13) and every printed probability by label.
pub struct PrintedTree {
    pub events: Vec<String>,
    values: BTreeMap<String, Printed>,
}

impl PrintedTree {
    /// The `probability`/`value` columns of a printed table; None without them.
    pub fn read(entry: &PublishedEntry) -> Option<Self> {
        let (label, value) = (
            entry.column("probability").ok()?,
            entry.column("value").ok()?,
        );
        let rows: Vec<(String, Printed)> = entry
            .rows
            .iter()
            .filter_map(|r| {
                let printed = Printed::parse(r.get(value)?.as_deref()?)?;
                Some((r.get(label)?.clone()?, printed))
            })
            .collect();
        let events = rows
            .iter()
            .filter_map(|(l, _)| l.strip_prefix("P(")?.strip_suffix(')'))
            .filter(|e| !e.contains('|') && !e.contains("success"))
            .map(String::from)
            .collect();
        Some(Self {
            events,
            values: rows.into_iter().collect(),
        })
    }

    /// The printed P(events[k] | ∩ events[given]) (`given` increasing,
    /// printed latest first: "P(NF3 | NF2 ∩ NF1)").
    pub fn conditional(&self, k: usize, given: &[usize]) -> Option<&Printed> {
        let names: Vec<String> = given
            .iter()
            .rev()
            .map(|&g| self.events[g].clone())
            .collect();
        self.values.get(&probability_label(&self.events[k], &names))
    }

    /// P(∩ `set`) (`set` increasing) by the chain rule over the printed
    /// conditionals: the value at the printed digits and its range over their
    /// rounding (a probability stays within [0, 1]).
    fn intersection(&self, set: &[usize]) -> Option<(f64, Interval)> {
        (0..set.len()).try_fold((1.0, Interval::exact(1.0)), |(v, r), i| {
            let p = self.conditional(set[i], &set[..i])?;
            let range = Interval::printed_value(p);
            let range = Interval {
                lo: range.lo.max(0.0),
                hi: range.hi.min(1.0),
            };
            Some((v * p.value, r * range))
        })
    }

    /// P(all of `required`, none of `forbidden`) by inclusion–exclusion over
    /// the forbidden events (Eq 8-11; Eq 8-12/8-13 have none). Forbidden
    /// events the table does not list (screened out) do not occur.
    pub fn success(&self, required: &[&str], forbidden: &[&str]) -> Option<(f64, Interval)> {
        let index = |e: &&str| self.events.iter().position(|x| x == e);
        let required: Vec<usize> = required.iter().map(index).collect::<Option<_>>()?;
        let forbidden: Vec<usize> = forbidden.iter().filter_map(index).collect();
        (0..1usize << forbidden.len()).try_fold((0.0, Interval::exact(0.0)), |(v, r), subset| {
            let mut set = required.clone();
            set.extend(
                (0..forbidden.len())
                    .filter(|b| subset >> b & 1 == 1)
                    .map(|b| forbidden[b]),
            );
            set.sort_unstable();
            let (p, range) = self.intersection(&set)?;
            Some(if subset.count_ones() % 2 == 0 {
                (v + p, r + range)
            } else {
                (v - p, r - range)
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_published::PublishedDocument;

    fn entry(id: &str) -> PublishedEntry {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../../data/published/roberts2012_ch6.yaml"),
        )
        .unwrap();
        let doc = PublishedDocument::from_yaml_str(&text).unwrap();
        doc.entries.into_iter().find(|e| e.id == id).unwrap()
    }

    /// The printed Eq 6-38 linearized at 3.5 %: Z_w = −2.90 − 0.444·3.5 +
    /// 0.0985·3.5² = −3.247375 ± (0.005 + 3.5·0.0005 + 3.5²·0.00005) and the
    /// slope −0.444 + 7·0.0985 = 0.2455 ± 0.00085 hold the printed −3.250 and
    /// 0.2448.
    #[test]
    fn the_printed_quadratic_model_linearized_holds_the_printed_linear_one() {
        let r = linearized_printed_quadratic(&entry("eq_6_38"), 3.5).unwrap();
        let zw = r.a0[1][1];
        assert!((0.5 * (zw.lo + zw.hi) + 3.247375).abs() < 1e-9, "{zw:?}");
        assert!((0.5 * (zw.hi - zw.lo) - 0.0073625).abs() < 1e-9, "{zw:?}");
        assert!(zw.meets(Interval::printed("-3.250").unwrap()));
        let slope = r.a1[1][1];
        assert!(
            (0.5 * (slope.lo + slope.hi) - 0.2455).abs() < 1e-4,
            "{slope:?}"
        );
        assert!(slope.meets(Interval::printed("0.2448").unwrap()));
        // Structural zeros and the kinematic row stay exact.
        assert_eq!(r.a1[3][0], Interval::exact(0.0));
        assert_eq!(r.a0[3][2], Interval::exact(1.0));
        let printed = printed_linear_model(&entry("eq_6_40"), |_, t| t.to_owned()).unwrap();
        assert_eq!(printed.b[2], Interval::printed("13.7980").unwrap());
    }

    fn tree(id: &str) -> PrintedTree {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../../data/published/roberts2012_ch8.yaml"),
        )
        .unwrap();
        let doc = PublishedDocument::from_yaml_str(&text).unwrap();
        PrintedTree::read(doc.entries.iter().find(|e| e.id == id).unwrap()).unwrap()
    }

    /// Eq 8-11 on the printed Table 8-1: 0.8603 − 0.8471·0.3566 = 0.5582;
    /// Eq 8-13 on Table 8-2: 1·0.9412·0.9826 = 0.9248; Eq 8-12: 0.
    #[test]
    fn the_printed_success_follows_from_the_printed_conditionals() {
        let t = tree("table_8_1");
        assert_eq!(t.events, ["NF1", "NF2", "NF3", "RFP"]);
        let (v, r) = t.success(&["RFP"], &["NF1", "NF2", "NF3", "NF4"]).unwrap();
        assert!((v - (0.8603 - 0.8471 * 0.3566)).abs() < 1e-12, "{v}");
        assert!(r.meets(Interval::printed("0.5582").unwrap()), "{r:?}");
        let t = tree("table_8_2");
        let (v, _) = t.success(&["S1", "S2", "S4"], &[]).unwrap();
        assert!((v - 0.9412 * 0.9826).abs() < 1e-12, "{v}");
        assert_eq!(t.success(&["S1", "S2", "S3", "S4"], &[]).unwrap().0, 0.0);
    }
}
