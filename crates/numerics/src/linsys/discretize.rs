//! Matrix exponential and exact discretization of continuous LTI systems.

use super::Matrix;

/// e^{A}: nalgebra's scaling-and-squaring Padé approximant (Higham 2005).
pub fn expm(a: &Matrix) -> Matrix {
    a.exp()
}

/// Exact zero-order-hold discretization: x_{k+1} = Φ x_k + Γ u_k.
#[derive(Debug, Clone)]
pub struct Discretized {
    pub phi: Matrix,
    pub gamma: Matrix,
}

/// Zero-order hold over `dt` via the augmented exponential
/// exp([[A, B], [0, 0]]·dt) = [[Φ, Γ], [0, I]].
pub fn zoh(a: &Matrix, b: &Matrix, dt: f64) -> Discretized {
    let (n, m) = (a.nrows(), b.ncols());
    let mut aug = Matrix::zeros(n + m, n + m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * dt));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * dt));
    let e = expm(&aug);
    Discretized {
        phi: e.view((0, 0), (n, n)).into_owned(),
        gamma: e.view((0, n), (n, m)).into_owned(),
    }
}

/// Van Loan's method: for ẋ = A x + w with white noise of intensity W
/// (E[w(t)wᵀ(s)] = W δ(t−s)), returns (Φ, Q_d) with Φ = e^{A dt} and
/// Q_d = ∫₀^dt e^{Aτ} W e^{Aᵀτ} dτ, the covariance of the discrete noise.
pub fn van_loan(a: &Matrix, w: &Matrix, dt: f64) -> (Matrix, Matrix) {
    let n = a.nrows();
    let mut m = Matrix::zeros(2 * n, 2 * n);
    m.view_mut((0, 0), (n, n)).copy_from(&(-a * dt));
    m.view_mut((0, n), (n, n)).copy_from(&(w * dt));
    m.view_mut((n, n), (n, n)).copy_from(&(a.transpose() * dt));
    let e = expm(&m);
    let phi_t = e.view((n, n), (n, n)).into_owned();
    let phi = phi_t.transpose();
    let qd = &phi * e.view((0, n), (n, n));
    // Symmetrize: round-off makes Q_d slightly asymmetric.
    let qd = (&qd + qd.transpose()) * 0.5;
    (phi, qd)
}
