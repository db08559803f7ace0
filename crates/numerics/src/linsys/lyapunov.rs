//! Continuous Lyapunov equation.

use super::Matrix;

/// Solves A X + X Aᵀ + Q = 0 (the stationary covariance of ẋ = A x + w with
/// noise intensity Q) through the Kronecker form (I⊗A + A⊗I) vec X = −vec Q.
/// O(n⁶): meant for the small systems here (n ≲ 30); A must be Hurwitz.
pub fn lyapunov(a: &Matrix, q: &Matrix) -> Result<Matrix, String> {
    let n = a.nrows();
    let eye = Matrix::identity(n, n);
    let k = eye.kronecker(a) + a.kronecker(&eye);
    let rhs = -Matrix::from_column_slice(n * n, 1, q.as_slice());
    let x = k
        .lu()
        .solve(&rhs)
        .ok_or_else(|| "lyapunov: singular operator (A has eigenvalues λi + λj = 0)".to_string())?;
    let x = Matrix::from_column_slice(n, n, x.as_slice());
    Ok((&x + x.transpose()) * 0.5)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linsys::van_loan;

    #[test]
    fn lyapunov_residual_and_first_order_case() {
        // ẋ = −a x + w, intensity q: stationary variance q / (2a).
        let a = Matrix::from_element(1, 1, -3.0);
        let q = Matrix::from_element(1, 1, 1.5);
        let x = lyapunov(&a, &q).unwrap();
        assert!((x[(0, 0)] - 0.25).abs() < 1e-14);

        let a = Matrix::from_row_slice(2, 2, &[0.0, 1.0, -2.0, -0.5]);
        let q = Matrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
        let x = lyapunov(&a, &q).unwrap();
        let r = &a * &x + &x * a.transpose() + &q;
        assert!(r.norm() < 1e-12);
    }

    #[test]
    fn van_loan_matches_first_order_closed_form() {
        // Q_d = q (1 − e^{−2a dt}) / (2a) for ẋ = −a x + w.
        let (a, q, dt) = (2.0, 0.7, 0.3);
        let (phi, qd) = van_loan(
            &Matrix::from_element(1, 1, -a),
            &Matrix::from_element(1, 1, q),
            dt,
        );
        assert!((phi[(0, 0)] - (-a * dt).exp()).abs() < 1e-14);
        let exact = q * (1.0 - (-2.0 * a * dt).exp()) / (2.0 * a);
        assert!((qd[(0, 0)] - exact).abs() < 1e-14);
    }
}
