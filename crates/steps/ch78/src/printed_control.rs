//! The printed-model control of Eq 8-9: the LQR tracker designed, as the
//! `lqr` step designs it, on the printed digits of Eq 8-2 (at I = 0, with the
//! sign corrections of L_r and N_p the report applies) and the printed Q and
//! R of Eq 8-8. Set beside the chain's gains, it tells "our Eq 8-2 drifts"
//! apart from "the printed gains do not follow from the printed model".

use mavpc_numerics::control::{design_tracker, TrackerGains};
use mavpc_numerics::linsys::{Matrix, StateSpace};
use mavpc_published::PublishedEntry;
use mavpc_report::comparison::Printed;

/// A printed matrix (`symbol` of `entry`) as numbers, each entry passed
/// through `corrected(item, printed)` (the errata); None if one is missing or
/// not a number, or the size differs from `rows` × `columns`.
pub fn printed_matrix(
    entry: &PublishedEntry,
    symbol: &str,
    (rows, columns): (usize, usize),
    corrected: impl Fn(&str, &str) -> String,
) -> Option<Matrix> {
    let printed = entry.matrices.get(symbol)?;
    if printed.len() != rows || printed.iter().any(|r| r.len() != columns) {
        return None;
    }
    let column_names = if symbol == "B" {
        &entry.inputs
    } else {
        &entry.states
    };
    let mut m = Matrix::zeros(rows, columns);
    for (i, row) in printed.iter().enumerate() {
        for (j, text) in row.iter().enumerate() {
            let item = format!(
                "{symbol}({},{})",
                entry.states.get(i)?,
                column_names.get(j)?
            );
            m[(i, j)] = Printed::parse(&corrected(&item, text))?.value;
        }
    }
    Some(m)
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
