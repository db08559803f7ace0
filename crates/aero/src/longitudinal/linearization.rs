//! Eq 6-39/6-40: tangent linearization of a parametric model about a nominal
//! parameter value. (Generic over `ParametricStateSpace`; a candidate for
//! `mavpc_numerics::linsys`.)

use super::LongitudinalError;
use mavpc_numerics::linsys::{Matrix, ParametricStateSpace, Signal};

/// d/dp Σₖ pᵏ·C_k at p (rows × cols taken from the first coefficient).
pub fn polynomial_derivative_at(coefficients: &[Matrix], p: f64) -> Matrix {
    let (rows, cols) = coefficients.first().map_or((0, 0), Matrix::shape);
    coefficients
        .iter()
        .enumerate()
        .skip(1)
        .fold(Matrix::zeros(rows, cols), |acc, (k, c)| {
            acc + c * (k as f64 * p.powi(k as i32 - 1))
        })
}

/// Eq 6-39/6-40: substitutes I = I0 + Ĩ into A(I) (and B(I)) and drops Ĩ² and
/// higher: A(Ĩ) = A(I0) + Ĩ·A′(I0). `nominal` is the physical parameter value
/// I0 (for Eq 6-38, whose reference is 0, the intensity in %); the result is
/// written in the deviation `deviation` (its reference is I0). B keeps its
/// single coefficient when it does not depend on the parameter.
pub fn tangent_linearization(
    model: &ParametricStateSpace,
    nominal: f64,
    deviation: Signal,
) -> Result<ParametricStateSpace, LongitudinalError> {
    if !nominal.is_finite() {
        return Err(LongitudinalError::InvalidValue {
            what: "the linearization point",
            expected: "a number",
            value: nominal,
        });
    }
    let p0 = nominal - model.parameter_reference;
    let b = if model.b.len() > 1 {
        vec![model.b_at(p0), polynomial_derivative_at(&model.b, p0)]
    } else {
        model.b.clone()
    };
    Ok(ParametricStateSpace {
        states: model.states.clone(),
        inputs: model.inputs.clone(),
        parameter: deviation,
        parameter_reference: nominal,
        a: vec![model.a_at(p0), polynomial_derivative_at(&model.a, p0)],
        b,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quadratic() -> ParametricStateSpace {
        ParametricStateSpace {
            states: vec![Signal::new("x", "1"), Signal::new("y", "1")],
            inputs: vec![Signal::new("v", "1")],
            parameter: Signal::new("p", "%"),
            parameter_reference: 0.0,
            a: vec![
                Matrix::from_row_slice(2, 2, &[1.0, 2.0, 3.0, 4.0]),
                Matrix::from_row_slice(2, 2, &[0.5, 0.0, -1.0, 0.0]),
                Matrix::from_row_slice(2, 2, &[0.25, 0.0, 2.0, 0.0]),
            ],
            b: vec![
                Matrix::from_column_slice(2, 1, &[1.0, 0.0]),
                Matrix::from_column_slice(2, 1, &[0.0, 3.0]),
            ],
        }
    }

    #[test]
    fn tangent_of_a_quadratic_is_exact() {
        let m = quadratic();
        let lin = tangent_linearization(&m, 3.5, Signal::new("dp", "%")).unwrap();
        assert_eq!(lin.parameter_reference, 3.5);
        // A(3.5) = A0 + 3.5 A1 + 12.25 A2; A'(3.5) = A1 + 7 A2 (Sec 6.4.1).
        let a0 = &m.a[0] + &m.a[1] * 3.5 + &m.a[2] * 12.25;
        let a1 = &m.a[1] + &m.a[2] * 7.0;
        assert!((&lin.a[0] - a0).amax() < 1e-14);
        assert!((&lin.a[1] - a1).amax() < 1e-14);
        assert!((&lin.b[1] - &m.b[1]).amax() == 0.0);
        // At the linearization point, the models agree exactly.
        assert!((lin.a_at(0.0) - m.a_at(3.5)).amax() < 1e-14);
    }
}
