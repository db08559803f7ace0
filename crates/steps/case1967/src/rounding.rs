//! What Case's printed Table I allows: his roots, quartic and Table II are
//! his own arithmetic on a Table I he printed rounded to two or three
//! figures, so a value of ours reproduces his when it lies in the range his
//! inputs' rounding allows.
//!
//! The range is propagated to first order: every nonzero Table I value is
//! moved by ± half a unit of its printed last digit, one at a time, and the
//! half-differences of each output are summed (the linearized worst case
//! over the input box; the outputs are smooth in Table I over so small a
//! box). A printed zero is a structural zero, not a rounded number, and
//! stays.

use mavpc_case1967::data::{AircraftData, VariantSet};
use mavpc_case1967::modes::{lateral_modes, table_2};
use mavpc_report::comparison::{Interval, Printed};
use serde_json::Value;

/// The outputs propagated, in [`outputs`] order.
pub const OUTPUTS: [&str; 16] = [
    "spiral, t_half: asec",
    "spiral, t_half: s",
    "roll, t_half: asec",
    "roll, t_half: s",
    "dutch_roll, k1_DR: asec",
    "dutch_roll, k1_DR: s",
    "dutch_roll, t_half: asec",
    "dutch_roll, t_half: s",
    "spiral_root",
    "roll_root",
    "dutch_roll_real",
    "dutch_roll_imag",
    "quartic_c3",
    "quartic_c2",
    "quartic_c1",
    "quartic_c0",
];

/// Table II (asec, s), the roots (control fixed, C_lφ = 0) and the quartic
/// coefficients of `aircraft`, in [`OUTPUTS`] order.
pub fn outputs(aircraft: &AircraftData, variants: &VariantSet) -> Option<Vec<f64>> {
    let t = table_2(aircraft, variants).ok()?;
    let q = lateral_modes(aircraft, 0.0, variants).ok()?.quartic_in_10k1;
    Some(vec![
        t.spiral_half_life_asec,
        t.spiral_half_life_s,
        t.roll_half_life_asec,
        t.roll_half_life_s,
        t.dutch_roll_frequency_rad_per_asec,
        t.dutch_roll_frequency_rad_per_s,
        t.dutch_roll_half_life_asec,
        t.dutch_roll_half_life_s,
        t.spiral_root,
        t.roll_root,
        t.dutch_roll_root.0,
        t.dutch_roll_root.1,
        q[1],
        q[2],
        q[3],
        q[4],
    ])
}

/// Half a unit of the last digit of `x` as Table I prints it: the printed
/// text of an equal value among `printed` (Table I's cells of the aircraft),
/// else the shortest decimal form of `x`.
fn half_unit(x: f64, printed: &[Printed]) -> f64 {
    printed
        .iter()
        .find(|p| (p.value - x).abs() <= 1e-12 * x.abs())
        .map_or_else(
            || Printed::parse(&format!("{x}")).map_or(0.0, |p| p.half_unit),
            |p| p.half_unit,
        )
}

/// JSON pointers of every recovered (printed) value of the aircraft data.
fn recovered_values(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Object(map) if map.contains_key("confidence") && map.contains_key("value") => {
            out.push(format!("{at}/value"));
        }
        Value::Object(map) => {
            for (k, child) in map {
                recovered_values(child, format!("{at}/{k}"), out);
            }
        }
        Value::Array(items) => {
            for (k, child) in items.iter().enumerate() {
                recovered_values(child, format!("{at}/{k}"), out);
            }
        }
        _ => {}
    }
}

/// The outputs with the value at `pointer` replaced by `x`.
fn outputs_with(base: &Value, pointer: &str, x: f64, variants: &VariantSet) -> Option<Vec<f64>> {
    let mut v = base.clone();
    *v.pointer_mut(pointer)? = Value::from(x);
    outputs(&serde_json::from_value(v).ok()?, variants)
}

/// The range of each of [`OUTPUTS`] over the rounding of Table I
/// (`printed`: the printed cells of this aircraft's column).
pub fn rounding_ranges(
    aircraft: &AircraftData,
    variants: &VariantSet,
    printed: &[Printed],
) -> Option<Vec<Interval>> {
    let centre = outputs(aircraft, variants)?;
    let base = serde_json::to_value(aircraft).ok()?;
    let mut pointers = Vec::new();
    recovered_values(&base, String::new(), &mut pointers);
    let mut spread = vec![0.0; centre.len()];
    for pointer in pointers {
        let x = base.pointer(&pointer)?.as_f64()?;
        let h = half_unit(x, printed);
        if x == 0.0 || h == 0.0 {
            continue;
        }
        let (up, down) = (
            outputs_with(&base, &pointer, x + h, variants)?,
            outputs_with(&base, &pointer, x - h, variants)?,
        );
        for (s, (u, d)) in spread.iter_mut().zip(up.iter().zip(&down)) {
            *s += 0.5 * (u - d).abs();
        }
    }
    Some(
        centre
            .iter()
            .zip(&spread)
            .map(|(c, s)| Interval {
                lo: c - s,
                hi: c + s,
            })
            .collect(),
    )
}
