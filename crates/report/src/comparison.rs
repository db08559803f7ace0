//! Comparing a computed number with a printed one.
//!
//! A printed number carries its own precision: "0.5210" claims four decimals,
//! "6.60e-1" three significant figures. By default a computed value reproduces
//! a printed one when it lies within half a unit of the last printed digit (it
//! rounds to the same text); a comparison may widen that (in units of the last
//! digit, or relative) with a stated reason.

use serde::{Deserialize, Serialize};

/// A number as printed, with the half-unit of its last digit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Printed {
    pub text: String,
    pub value: f64,
    /// Half a unit in the last printed place.
    pub half_unit: f64,
}

impl Printed {
    /// Parses "0.5210", "-1.23e-3", "6.60e-1", "12", "5%", "13.94" (a trailing
    /// `%` or `°` is ignored). None for non-numbers.
    pub fn parse(text: &str) -> Option<Self> {
        let t = text.trim().trim_end_matches(['%', '°']).trim();
        let value: f64 = t.parse().ok()?;
        if !value.is_finite() {
            return None;
        }
        let (mantissa, exponent) = match t.find(['e', 'E']) {
            Some(i) => (&t[..i], t[i + 1..].parse::<i32>().ok()?),
            None => (t, 0),
        };
        let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
        Some(Self {
            text: text.trim().to_owned(),
            value,
            half_unit: 0.5 * 10f64.powi(exponent - decimals),
        })
    }
}

/// How close a computed value must be.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Tolerance {
    /// `units` × the printed last-digit unit (0.5: rounds to the printed text).
    LastDigit(f64),
    /// A fraction of the printed magnitude.
    Relative(f64),
    /// An absolute bound, in the value's unit.
    Absolute(f64),
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance::LastDigit(0.5)
    }
}

impl Tolerance {
    /// The bound for a printed value.
    pub fn bound(&self, printed: &Printed) -> f64 {
        match *self {
            Tolerance::LastDigit(units) => units * 2.0 * printed.half_unit,
            Tolerance::Relative(r) => r * printed.value.abs(),
            Tolerance::Absolute(a) => a,
        }
    }

    /// Human-readable bound ("±5e-5", "0.2 %").
    pub fn describe(&self, printed: &Printed) -> String {
        match *self {
            Tolerance::LastDigit(_) => format!("±{}", short(self.bound(printed))),
            Tolerance::Relative(r) => format!("{} %", short(100.0 * r)),
            Tolerance::Absolute(a) => format!("±{}", short(a)),
        }
    }
}

fn short(x: f64) -> String {
    mavpc_render::tables::format_significant(x, 2)
}

/// One computed value against one printed value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NumberCheck {
    pub printed: Printed,
    pub ours: f64,
    pub absolute_difference: f64,
    /// |Δ| / |printed| (infinite for a printed zero with a nonzero difference).
    pub relative_difference: f64,
    pub bound: f64,
    pub within: bool,
}

/// Compares `ours` with `printed` under `tolerance`. A tiny slack (1e-9 of
/// the bound) absorbs binary representation of decimal printed values.
pub fn check(printed: &Printed, ours: f64, tolerance: Tolerance) -> NumberCheck {
    let absolute_difference = (ours - printed.value).abs();
    let relative_difference = if printed.value == 0.0 {
        if absolute_difference == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    } else {
        absolute_difference / printed.value.abs()
    };
    let bound = tolerance.bound(printed);
    NumberCheck {
        printed: printed.clone(),
        ours,
        absolute_difference,
        relative_difference,
        bound,
        within: ours.is_finite() && absolute_difference <= bound * (1.0 + 1e-9) + 1e-300,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_precision_follows_the_digits() {
        let cases = [
            ("0.5210", 0.5210, 5e-5),
            ("-1.23e-3", -1.23e-3, 5e-6),
            ("6.60e-1", 0.66, 5e-4),
            ("12", 12.0, 0.5),
            ("5%", 5.0, 0.5),
            ("2.4e2", 240.0, 5.0),
        ];
        for (t, v, h) in cases {
            let p = Printed::parse(t).unwrap();
            assert_eq!(p.value, v, "{t}");
            assert!(
                (p.half_unit - h).abs() < 1e-15 * h.max(1.0),
                "{t}: {}",
                p.half_unit
            );
        }
        assert!(Printed::parse("no change").is_none());
        assert!(Printed::parse("NaN").is_none());
    }

    #[test]
    fn verdicts_within_outside_and_at_the_edge() {
        let p = Printed::parse("0.5210").unwrap();
        assert!(check(&p, 0.52104, Tolerance::default()).within);
        assert!(check(&p, 0.52096, Tolerance::default()).within);
        assert!(!check(&p, 0.52106, Tolerance::default()).within);
        assert!(check(&p, 0.5215, Tolerance::Relative(0.002)).within);
        assert!(!check(&p, 0.5225, Tolerance::Relative(0.002)).within);
        assert!(!check(&p, f64::NAN, Tolerance::Absolute(1.0)).within);
        // The transposed mean of Table 4-6: 0.5314 computed against 0.5134 printed.
        let t46 = Printed::parse("0.5134").unwrap();
        let c = check(&t46, 0.53140, Tolerance::default());
        assert!(!c.within && (c.absolute_difference - 0.018).abs() < 1e-12);
        assert!(
            check(
                &Printed::parse("0.5314").unwrap(),
                0.53140,
                Tolerance::default()
            )
            .within
        );
    }
}
