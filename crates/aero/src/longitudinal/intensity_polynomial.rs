//! Polynomials c0 + c1·I + c2·I² + … in the turbulence intensity I (%): every
//! stability derivative of the scaling (a partial derivative of a fitted
//! response surface at trim) and every entry expression P_ij(I) is one.
//!
//! Written by hand because the scaling needs only sums, scalar multiples,
//! products and one reciprocal series, with a fixed order of floating-point
//! operations (a constant factor multiplies each coefficient exactly as a
//! scalar would, so the Eq 6-38 of a surface without I cross terms is the same
//! to the last bit as with plain numbers).

use std::ops::{Add, Mul, Sub};

/// Σ_k c_k·I^k (I in %); `coefficients()[k]` is c_k.
#[derive(Debug, Clone, PartialEq)]
pub struct IntensityPolynomial(Vec<f64>);

impl IntensityPolynomial {
    /// The constant polynomial `c`.
    pub fn constant(c: f64) -> Self {
        Self(vec![c])
    }

    /// The polynomial with these coefficients (c0 first; empty means 0).
    pub fn from_coefficients(coefficients: Vec<f64>) -> Self {
        if coefficients.is_empty() {
            Self::constant(0.0)
        } else {
            Self(coefficients)
        }
    }

    pub fn coefficients(&self) -> &[f64] {
        &self.0
    }

    /// c_k (0 beyond the stored degree).
    pub fn coefficient(&self, k: usize) -> f64 {
        self.0.get(k).copied().unwrap_or(0.0)
    }

    /// Adds `c` to c_k.
    pub fn add_to(&mut self, k: usize, c: f64) {
        if self.0.len() <= k {
            self.0.resize(k + 1, 0.0);
        }
        self.0[k] += c;
    }

    /// True when no coefficient beyond c0 is nonzero.
    pub fn is_constant(&self) -> bool {
        self.0[1..].iter().all(|c| *c == 0.0)
    }

    /// The value at I (Horner).
    pub fn at(&self, intensity_pct: f64) -> f64 {
        self.0
            .iter()
            .rev()
            .fold(0.0, |acc, c| acc * intensity_pct + c)
    }

    /// Each coefficient through `f` (a scalar operation applied termwise).
    pub fn map(&self, f: impl Fn(f64) -> f64) -> Self {
        Self(self.0.iter().map(|&c| f(c)).collect())
    }

    /// The product; a constant factor multiplies each coefficient as a scalar.
    pub fn times(&self, other: &Self) -> Self {
        if other.is_constant() {
            return self.map(|c| c * other.0[0]);
        }
        if self.is_constant() {
            return other.map(|c| self.0[0] * c);
        }
        let mut product = vec![0.0; self.0.len() + other.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in other.0.iter().enumerate() {
                product[i + j] += a * b;
            }
        }
        Self(product)
    }

    /// The first `degree + 1` coefficients (the rest dropped).
    pub fn truncated(mut self, degree: usize) -> Self {
        self.0.truncate(degree + 1);
        self
    }

    /// At least `len` coefficients (zeros appended).
    pub fn padded(mut self, len: usize) -> Self {
        if self.0.len() < len {
            self.0.resize(len, 0.0);
        }
        self
    }

    /// The Taylor series of 1/p about I = 0 to degree `degree` (p(0) ≠ 0):
    /// g_0 = 1/p_0, g_k = −(Σ_{j=1..k} p_j·g_{k−j})/p_0.
    pub fn reciprocal_series(&self, degree: usize) -> Self {
        let p0 = self.0[0];
        let mut g = vec![1.0 / p0];
        for k in 1..=degree {
            let s: f64 = (1..=k).map(|j| self.coefficient(j) * g[k - j]).sum();
            g.push(-s / p0);
        }
        Self(g)
    }
}

impl Add for IntensityPolynomial {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let (mut long, short) = if self.0.len() >= o.0.len() {
            (self.0, o.0)
        } else {
            (o.0, self.0)
        };
        for (l, s) in long.iter_mut().zip(short) {
            *l += s;
        }
        Self(long)
    }
}

impl Sub for IntensityPolynomial {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + o * -1.0
    }
}

impl Mul<f64> for IntensityPolynomial {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        self.map(|c| c * k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_matches_pointwise_values() {
        let p = IntensityPolynomial::from_coefficients(vec![1.0, -0.5, 0.25]);
        let q = IntensityPolynomial::from_coefficients(vec![2.0, 3.0]);
        for i in [0.0, 0.7, 3.85] {
            let (pv, qv) = (p.at(i), q.at(i));
            assert!(((p.clone() + q.clone()).at(i) - (pv + qv)).abs() < 1e-12);
            assert!(((p.clone() - q.clone()).at(i) - (pv - qv)).abs() < 1e-12);
            assert!((p.times(&q).at(i) - pv * qv).abs() < 1e-12);
        }
    }

    #[test]
    fn reciprocal_series_converges_to_the_reciprocal() {
        let d = IntensityPolynomial::from_coefficients(vec![3.75, 0.02]);
        let g = d.reciprocal_series(8);
        for i in [0.0, 1.0, 3.85] {
            assert!((g.at(i) - 1.0 / d.at(i)).abs() < 1e-15, "{i}");
        }
        // A constant gives exactly 1/p0 and zeros.
        let c = IntensityPolynomial::constant(4.0).reciprocal_series(2);
        assert_eq!(c.coefficients(), &[0.25, -0.0, -0.0]);
    }
}
