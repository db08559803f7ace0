//! Adaptive Gauss–Kronrod quadrature (7-point Gauss, 15-point Kronrod).
//!
//! Written here because no crate of mavpc's dependency list integrates a
//! general function (statrs has special functions only, nalgebra and faer are
//! linear algebra). The algorithm is QUADPACK's QAG: the interval with the
//! largest error estimate is bisected until the summed estimate meets the
//! tolerance. A semi-infinite range is mapped onto (0, 1] by x = a + (1 − t)/t;
//! the Kronrod nodes are interior, so t = 0 is never evaluated.

use super::TurbulenceError;

/// Kronrod abscissae on [−1, 1] (non-negative half; the odd-indexed ones are
/// also the 7-point Gauss abscissae).
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for the Kronrod nodes 1, 3, 5, 7.
const GAUSS_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Stopping rule: |error| ≤ max(absolute, relative·|value|), within
/// `max_subintervals` bisections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadratureTolerance {
    pub absolute: f64,
    pub relative: f64,
    pub max_subintervals: usize,
}

impl Default for QuadratureTolerance {
    fn default() -> Self {
        Self {
            absolute: 0.0,
            relative: 1e-10,
            max_subintervals: 2000,
        }
    }
}

/// Value of an integral and its (conservative) error estimate |K15 − G7|.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature {
    pub value: f64,
    pub error_estimate: f64,
}

struct Panel {
    lower: f64,
    upper: f64,
    value: f64,
    error: f64,
}

fn kronrod_panel(f: &impl Fn(f64) -> f64, lower: f64, upper: f64) -> Panel {
    let centre = 0.5 * (lower + upper);
    let half = 0.5 * (upper - lower);
    let f_centre = f(centre);
    let mut kronrod = KRONROD_WEIGHTS[7] * f_centre;
    let mut gauss = GAUSS_WEIGHTS[3] * f_centre;
    for (j, (&node, &weight)) in KRONROD_NODES[..7]
        .iter()
        .zip(&KRONROD_WEIGHTS[..7])
        .enumerate()
    {
        let pair = f(centre - half * node) + f(centre + half * node);
        kronrod += weight * pair;
        if j % 2 == 1 {
            gauss += GAUSS_WEIGHTS[j / 2] * pair;
        }
    }
    Panel {
        lower,
        upper,
        value: kronrod * half,
        error: ((kronrod - gauss) * half).abs(),
    }
}

/// ∫_lower^upper f(x) dx over a finite interval.
pub fn integrate(
    f: impl Fn(f64) -> f64,
    lower: f64,
    upper: f64,
    tolerance: QuadratureTolerance,
) -> Result<Quadrature, TurbulenceError> {
    if !(lower.is_finite() && upper.is_finite()) {
        return Err(TurbulenceError::InvalidParameter {
            name: "integration limits",
            reason: format!("expected finite limits, got [{lower}, {upper}]"),
        });
    }
    let mut panels = vec![kronrod_panel(&f, lower, upper)];
    loop {
        let value: f64 = panels.iter().map(|p| p.value).sum();
        let error: f64 = panels.iter().map(|p| p.error).sum();
        if !(value.is_finite() && error.is_finite()) {
            return Err(TurbulenceError::QuadratureNotConverged {
                lower,
                upper,
                reason: "the integrand returned a non-finite value".into(),
            });
        }
        if error <= tolerance.absolute.max(tolerance.relative * value.abs()) {
            return Ok(Quadrature {
                value,
                error_estimate: error,
            });
        }
        if panels.len() >= tolerance.max_subintervals {
            return Err(TurbulenceError::QuadratureNotConverged {
                lower,
                upper,
                reason: format!(
                    "error estimate {error:.3e} above tolerance after {} subintervals",
                    panels.len()
                ),
            });
        }
        let worst = panels
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.error.total_cmp(&b.1.error))
            .map_or(0, |(i, _)| i);
        let panel = panels.swap_remove(worst);
        let middle = 0.5 * (panel.lower + panel.upper);
        panels.push(kronrod_panel(&f, panel.lower, middle));
        panels.push(kronrod_panel(&f, middle, panel.upper));
    }
}

/// ∫_lower^∞ f(x) dx, through x = lower + (1 − t)/t, dx = dt/t².
pub fn integrate_to_infinity(
    f: impl Fn(f64) -> f64,
    lower: f64,
    tolerance: QuadratureTolerance,
) -> Result<Quadrature, TurbulenceError> {
    integrate(|t| f(lower + (1.0 - t) / t) / (t * t), 0.0, 1.0, tolerance)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_integrals() {
        let tol = QuadratureTolerance::default();
        // ∫_0^π sin x dx = 2.
        let q = integrate(f64::sin, 0.0, std::f64::consts::PI, tol).unwrap();
        assert!((q.value - 2.0).abs() < 1e-12);
        // ∫_0^∞ dx/(1+x²) = π/2.
        let q = integrate_to_infinity(|x| 1.0 / (1.0 + x * x), 0.0, tol).unwrap();
        assert!((q.value - std::f64::consts::FRAC_PI_2).abs() < 1e-10);
        // A sharp peak: ∫_{-1}^{1} ε/(x² + ε²) dx = 2 atan(1/ε).
        let eps = 1e-4;
        let q = integrate(|x| eps / (x * x + eps * eps), -1.0, 1.0, tol).unwrap();
        assert!((q.value - 2.0 * (1.0 / eps).atan()).abs() < 1e-8);
    }

    #[test]
    fn reports_failure_instead_of_a_wrong_value() {
        let tol = QuadratureTolerance {
            max_subintervals: 10,
            ..QuadratureTolerance::default()
        };
        let err = integrate(|x: f64| 1.0 / x.abs().sqrt(), -1.0, 1.0, tol).unwrap_err();
        assert!(matches!(
            err,
            TurbulenceError::QuadratureNotConverged { .. }
        ));
    }
}
