//! Decimal rounding to significant digits, the one implementation behind
//! every formatter that prints a number to a number of significant figures
//! (the tables' display format and the reconstructed data files' shortest
//! text).

/// `x` rounded to `digits` significant decimal digits (at least one), as the
/// nearest `f64` of the correctly rounded decimal: Rust's exponent formatting
/// rounds the exact binary value half to even, and parsing the text back is
/// exact to the last bit.
pub fn round_significant(x: f64, digits: usize) -> f64 {
    if !x.is_finite() {
        return x;
    }
    format!("{:.*e}", digits.max(1) - 1, x)
        .parse()
        .expect("Rust's exponent format parses back")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_to_significant_digits() {
        assert_eq!(round_significant(9.9996, 4), 10.0);
        assert_eq!(round_significant(0.052149, 3), 0.0521);
        assert_eq!(round_significant(-123456.789012345, 10), -123456.789);
        assert_eq!(round_significant(6.929941e-5, 6), 6.92994e-5);
        assert_eq!(round_significant(0.0, 3), 0.0);
        assert_eq!(round_significant(1.25, 0), 1.0);
        assert!(round_significant(f64::NAN, 3).is_nan());
        // The exact binary value decides: 2.675 is 2.67499999… in binary.
        assert_eq!(round_significant(2.675, 3), 2.67);
    }
}
