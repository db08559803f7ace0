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
    /// The range a value computed from the publication's own printed inputs
    /// can take when each input lies anywhere in the half-unit interval of its
    /// printed digits (interval arithmetic): ours must lie in that range or
    /// round to the printed text.
    InputRounding(Interval),
    /// A printed-model control: the value recomputed from other printed
    /// numbers of the publication, whose rounding allows this range. The
    /// printed value follows from them when the range meets the half-unit
    /// interval of its digits.
    PrintedInputs(Interval),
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
            Tolerance::InputRounding(range) | Tolerance::PrintedInputs(range) => {
                range.distance_to_edge(printed.value).max(printed.half_unit)
            }
        }
    }

    /// Human-readable bound ("±5e-5", "0.2 %").
    pub fn describe(&self, printed: &Printed) -> String {
        match *self {
            Tolerance::LastDigit(_) => format!("±{}", short(self.bound(printed))),
            Tolerance::Relative(r) => format!("{} %", short(100.0 * r)),
            Tolerance::Absolute(a) => format!("±{}", short(a)),
            Tolerance::InputRounding(r) => format!("input rounding {}", r.describe()),
            Tolerance::PrintedInputs(r) => format!("printed inputs allow {}", r.describe()),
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
    let within = match tolerance {
        Tolerance::InputRounding(range) => {
            range.hull(Interval::printed_value(printed)).contains(ours)
        }
        Tolerance::PrintedInputs(range) => range.meets(Interval::printed_value(printed)),
        _ => absolute_difference <= bound * (1.0 + 1e-9) + 1e-300,
    };
    NumberCheck {
        printed: printed.clone(),
        ours,
        absolute_difference,
        relative_difference,
        bound,
        within: ours.is_finite() && within,
    }
}

/// A closed interval of reals: the propagation of printed digits' rounding
/// through arithmetic (written here because the four operations on closed
/// intervals of finite reals are all the report needs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    /// Every value the printed text can stand for: ± half a unit of its last digit.
    pub fn printed(text: &str) -> Option<Self> {
        Printed::parse(text).map(|p| Self::printed_value(&p))
    }

    pub fn printed_value(p: &Printed) -> Self {
        Self {
            lo: p.value - p.half_unit,
            hi: p.value + p.half_unit,
        }
    }

    /// "lo … hi" at four significant figures.
    pub fn describe(&self) -> String {
        format!(
            "{} … {}",
            mavpc_render::tables::format_significant(self.lo, 4),
            mavpc_render::tables::format_significant(self.hi, 4)
        )
    }

    pub fn exact(x: f64) -> Self {
        Self { lo: x, hi: x }
    }

    pub fn contains(&self, x: f64) -> bool {
        let slack = 1e-12 * self.lo.abs().max(self.hi.abs());
        x >= self.lo - slack && x <= self.hi + slack
    }

    /// Whether the two intervals share a point.
    pub fn meets(&self, other: Interval) -> bool {
        let slack = 1e-12 * self.lo.abs().max(self.hi.abs());
        self.lo <= other.hi + slack && other.lo <= self.hi + slack
    }

    /// The smallest interval holding both.
    pub fn hull(&self, other: Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// The larger distance from `x` to an end.
    fn distance_to_edge(&self, x: f64) -> f64 {
        (x - self.lo).abs().max((self.hi - x).abs())
    }

    fn from_corners(corners: [f64; 4]) -> Interval {
        Interval {
            lo: corners.iter().copied().fold(f64::INFINITY, f64::min),
            hi: corners.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// |x| as an interval.
    pub fn abs(self) -> Interval {
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            Interval {
                lo: -self.hi,
                hi: -self.lo,
            }
        } else {
            Interval {
                lo: 0.0,
                hi: self.hi.max(-self.lo),
            }
        }
    }
}

impl std::ops::Add for Interval {
    type Output = Interval;
    fn add(self, o: Interval) -> Interval {
        Interval {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }
}

impl std::ops::Sub for Interval {
    type Output = Interval;
    fn sub(self, o: Interval) -> Interval {
        Interval {
            lo: self.lo - o.hi,
            hi: self.hi - o.lo,
        }
    }
}

impl std::ops::Mul for Interval {
    type Output = Interval;
    fn mul(self, o: Interval) -> Interval {
        Interval::from_corners([
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ])
    }
}

impl std::ops::Div for Interval {
    type Output = Interval;
    /// A divisor that contains 0 gives the whole real line.
    fn div(self, o: Interval) -> Interval {
        if o.lo <= 0.0 && o.hi >= 0.0 {
            return Interval {
                lo: f64::NEG_INFINITY,
                hi: f64::INFINITY,
            };
        }
        Interval::from_corners([
            self.lo / o.lo,
            self.lo / o.hi,
            self.hi / o.lo,
            self.hi / o.hi,
        ])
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
    fn input_rounding_ranges_follow_the_printed_digits() {
        // Eq 4-11: 0.0402/0.660 may be anything in 0.06079…0.06103, so the
        // printed 0.0610 is no rounding error.
        let r = Interval::printed("0.0402").unwrap() / Interval::printed("0.660").unwrap();
        assert!(
            (r.lo - 0.060788).abs() < 1e-5 && (r.hi - 0.061033).abs() < 1e-5,
            "{r:?}"
        );
        let p = Printed::parse("0.0610").unwrap();
        assert!(check(&p, 0.06091, Tolerance::InputRounding(r)).within);
        assert!(!check(&p, 0.06091, Tolerance::default()).within);
        assert!(!check(&p, 0.0612, Tolerance::InputRounding(r)).within);
        let d = Interval::printed("0.679").unwrap() - Interval::printed("0.660").unwrap();
        assert!((d.lo - 0.018).abs() < 1e-12 && (d.hi - 0.020).abs() < 1e-12);
        assert_eq!(
            Interval { lo: -2.0, hi: 1.0 }.abs(),
            Interval { lo: 0.0, hi: 2.0 }
        );
    }

    #[test]
    fn a_printed_value_follows_from_printed_inputs_when_their_range_meets_it() {
        // Eq 6-40's Z_w slope from the printed Eq 6-38: −0.444 + 2·3.5·0.0985
        // = 0.2455 ± 0.00085 holds the printed 0.2448, which the half-unit
        // rule alone would reject.
        let seven = Interval::exact(7.0);
        let r = Interval::printed("-0.444").unwrap() + seven * Interval::printed("0.0985").unwrap();
        let p = Printed::parse("0.2448").unwrap();
        let mid = 0.5 * (r.lo + r.hi);
        assert!(check(&p, mid, Tolerance::PrintedInputs(r)).within);
        assert!(!check(&p, mid, Tolerance::default()).within);
        let narrow = Interval::exact(mid);
        assert!(!check(&p, mid, Tolerance::PrintedInputs(narrow)).within);
        assert!(!check(&p, f64::NAN, Tolerance::PrintedInputs(r)).within);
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
