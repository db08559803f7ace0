//! Continuous-time algebraic Riccati equation (the CARE of Eq 8-7):
//! AᵀX + XA − XBR⁻¹BᵀX + Q = 0.
//!
//! No well-kept Rust crate solves the CARE (nalgebra and faer stop at
//! factorizations), so it is written here. The solver is the Hamiltonian
//! matrix-sign-function method (Roberts 1971, with Byers' determinant scaling)
//! followed by Newton–Kleinman refinement (Kleinman 1968) started from the
//! stabilizing gain the sign function gives. Each Newton step is a Lyapunov
//! equation, solved by `crate::linsys::lyapunov` (Kronecker form): the designs
//! here have n ≤ 10 supplemented states, so the n² × n² system is 100 × 100.
//! Bartels–Stewart would only pay off for n ≳ 30.

use super::ControlError;
use crate::linsys::{eigen, lyapunov, serde_matrix, Complex, Matrix};
use serde::{Deserialize, Serialize};

/// Largest number of sign-function iterations (quadratic convergence needs ~10).
const MAX_SIGN_ITERATIONS: usize = 100;
/// Largest number of Newton–Kleinman refinement steps.
const MAX_NEWTON_ITERATIONS: usize = 12;
/// Relative threshold on σ_min of the PBH matrices for "rank deficient".
const PBH_RANK_TOLERANCE: f64 = 1e-10;

/// Solution X of the CARE with its accuracy.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CareSolution {
    /// The stabilizing solution X = Xᵀ ⪰ 0.
    #[serde(with = "serde_matrix")]
    pub x: Matrix,
    /// ‖AᵀX + XA − XBR⁻¹BᵀX + Q‖_F.
    pub residual_norm: f64,
    /// residual_norm / max(1, ‖X‖_F).
    pub relative_residual: f64,
    /// Sign-function iterations used for the starting solution.
    pub sign_iterations: usize,
    /// Newton–Kleinman refinement steps taken after it.
    pub newton_iterations: usize,
    /// max Re λ(A − BR⁻¹BᵀX) (negative: X is stabilizing).
    pub closed_loop_spectral_abscissa: f64,
}

/// Solves AᵀX + XA − XBR⁻¹BᵀX + Q = 0 for the stabilizing X.
///
/// Checks first that Q = Qᵀ ⪰ 0, R = Rᵀ ≻ 0, (A, B) is stabilizable and
/// (Q, A) detectable (PBH tests on the eigenvalues of A with Re λ ≥ 0); each
/// failure is a distinct error naming the offending eigenvalue.
pub fn solve_care(
    a: &Matrix,
    b: &Matrix,
    q: &Matrix,
    r: &Matrix,
) -> Result<CareSolution, ControlError> {
    let n = a.nrows();
    let m = b.ncols();
    check_shape("A", a, n, n)?;
    check_shape("B", b, n, m)?;
    check_shape("Q", q, n, n)?;
    check_shape("R", r, m, m)?;
    check_symmetric("Q", q)?;
    check_symmetric("R", r)?;
    let q_min = q.clone().symmetric_eigen().eigenvalues.min();
    if q_min < -1e-12 * q.norm().max(1.0) {
        return Err(ControlError::NotPositive {
            name: "Q",
            expected: "positive semidefinite",
            min_eigenvalue: q_min,
        });
    }
    let r_chol = r.clone().cholesky().ok_or(ControlError::NotPositive {
        name: "R",
        expected: "positive definite",
        min_eigenvalue: r.clone().symmetric_eigen().eigenvalues.min(),
    })?;
    check_stabilizable_detectable(a, b, q)?;

    let g = b * r_chol.solve(&b.transpose());
    let (x0, sign_iterations) = sign_function_solution(a, &g, q)?;
    let (x, newton_iterations) = newton_kleinman(a, b, q, &r_chol, &g, x0)?;
    let residual_norm = care_residual(a, &g, q, &x).norm();
    let closed_loop = a - &g * &x;
    Ok(CareSolution {
        relative_residual: residual_norm / x.norm().max(1.0),
        residual_norm,
        sign_iterations,
        newton_iterations,
        closed_loop_spectral_abscissa: spectral_abscissa(&closed_loop)?,
        x,
    })
}

/// AᵀX + XA − XGX + Q with G = BR⁻¹Bᵀ.
fn care_residual(a: &Matrix, g: &Matrix, q: &Matrix, x: &Matrix) -> Matrix {
    a.transpose() * x + x * a - x * g * x + q
}

/// max Re λ(A).
pub(crate) fn spectral_abscissa(a: &Matrix) -> Result<f64, ControlError> {
    Ok(eigenvalues(a)?
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max))
}

/// Eigenvalues of A (through `crate::linsys::eigen`).
pub(crate) fn eigenvalues(a: &Matrix) -> Result<Vec<Complex>, ControlError> {
    Ok(eigen(a)
        .map_err(ControlError::Eigen)?
        .into_iter()
        .map(|mode| mode.eigenvalue)
        .collect())
}

fn check_shape(
    name: &'static str,
    m: &Matrix,
    rows: usize,
    cols: usize,
) -> Result<(), ControlError> {
    if m.shape() != (rows, cols) {
        return Err(ControlError::Shape {
            name,
            expected: (rows, cols),
            found: m.shape(),
        });
    }
    Ok(())
}

fn check_symmetric(name: &'static str, m: &Matrix) -> Result<(), ControlError> {
    let asym = (m - m.transpose()).amax();
    if asym > 1e-12 * m.amax().max(1.0) {
        return Err(ControlError::NotSymmetric {
            name,
            asymmetry: asym,
        });
    }
    Ok(())
}

/// PBH tests: for every eigenvalue λ of A with Re λ ≥ 0, rank [A − λI, B] = n
/// (stabilizable) and rank [A − λI; Q] = n (detectable; ker Q = ker C for
/// Q = CᵀC, so Q can stand for C).
fn check_stabilizable_detectable(a: &Matrix, b: &Matrix, q: &Matrix) -> Result<(), ControlError> {
    let n = a.nrows();
    let scale = a.norm().max(b.norm()).max(q.norm()).max(1.0);
    let to_complex = |m: &Matrix| m.map(|v| Complex::new(v, 0.0));
    for lambda in eigenvalues(a)?
        .into_iter()
        .filter(|l| l.re >= -1e-9 * scale)
    {
        let shifted = to_complex(a) - nalgebra::DMatrix::<Complex>::identity(n, n) * lambda;
        let mut ctrl = nalgebra::DMatrix::<Complex>::zeros(n, n + b.ncols());
        ctrl.view_mut((0, 0), (n, n)).copy_from(&shifted);
        ctrl.view_mut((0, n), (n, b.ncols()))
            .copy_from(&to_complex(b));
        if min_singular_value(ctrl) < PBH_RANK_TOLERANCE * scale {
            return Err(ControlError::NotStabilizable {
                eigenvalue_re: lambda.re,
                eigenvalue_im: lambda.im,
            });
        }
        let mut obs = nalgebra::DMatrix::<Complex>::zeros(2 * n, n);
        obs.view_mut((0, 0), (n, n)).copy_from(&shifted);
        obs.view_mut((n, 0), (n, n)).copy_from(&to_complex(q));
        if min_singular_value(obs) < PBH_RANK_TOLERANCE * scale {
            return Err(ControlError::NotDetectable {
                eigenvalue_re: lambda.re,
                eigenvalue_im: lambda.im,
            });
        }
    }
    Ok(())
}

fn min_singular_value(m: nalgebra::DMatrix<Complex>) -> f64 {
    m.singular_values().min()
}

/// Stabilizing solution from the matrix sign function of the Hamiltonian
/// H = [[A, −G], [−Q, −Aᵀ]]: W = sign(H) by the scaled Newton iteration
/// Z ← (cZ + (cZ)⁻¹)/2, c = |det Z|^(−1/2n); the stable invariant subspace is
/// ker(W + I), so [W12; W22 + I] X = −[W11 + I; W21] (solved by SVD least squares).
fn sign_function_solution(
    a: &Matrix,
    g: &Matrix,
    q: &Matrix,
) -> Result<(Matrix, usize), ControlError> {
    let n = a.nrows();
    let mut z = Matrix::zeros(2 * n, 2 * n);
    z.view_mut((0, 0), (n, n)).copy_from(a);
    z.view_mut((0, n), (n, n)).copy_from(&(-g));
    z.view_mut((n, 0), (n, n)).copy_from(&(-q));
    z.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    let mut iterations = 0;
    loop {
        iterations += 1;
        let lu = z.clone().lu();
        let log_abs_det: f64 = lu.u().diagonal().iter().map(|d| d.abs().ln()).sum();
        let inverse = lu
            .try_inverse()
            .filter(|inv| inv.iter().all(|v| v.is_finite()));
        let Some(inverse) = inverse else {
            return Err(ControlError::HamiltonianImaginaryAxis);
        };
        let c = (-log_abs_det / (2 * n) as f64).exp();
        let next = (&z * c + inverse / c) * 0.5;
        let change = (&next - &z).norm();
        z = next;
        if change <= 1e-13 * z.norm() {
            break;
        }
        if iterations == MAX_SIGN_ITERATIONS {
            return Err(ControlError::NoConvergence {
                method: "matrix sign function",
                iterations,
            });
        }
    }
    let eye = Matrix::identity(n, n);
    let mut lhs = Matrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&z.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(z.view((n, n), (n, n)) + &eye));
    let mut rhs = Matrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(z.view((0, 0), (n, n)) + &eye)));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-z.view((n, 0), (n, n))));
    let x = lhs
        .svd(true, true)
        .solve(&rhs, 1e-14)
        .map_err(|_| ControlError::HamiltonianImaginaryAxis)?;
    Ok(((&x + x.transpose()) * 0.5, iterations))
}

/// Newton–Kleinman: K = R⁻¹BᵀX, then X ← solution of
/// (A − BK)ᵀX + X(A − BK) + Q + KᵀRK = 0, while the residual decreases.
fn newton_kleinman(
    a: &Matrix,
    b: &Matrix,
    q: &Matrix,
    r_chol: &nalgebra::Cholesky<f64, nalgebra::Dyn>,
    g: &Matrix,
    mut x: Matrix,
) -> Result<(Matrix, usize), ControlError> {
    let r = r_chol.l() * r_chol.l().transpose();
    let mut best = care_residual(a, g, q, &x).norm();
    let mut steps = 0;
    while steps < MAX_NEWTON_ITERATIONS && best > 1e-14 * x.norm().max(1.0) {
        let k = r_chol.solve(&(b.transpose() * &x));
        let closed = a - b * &k;
        if spectral_abscissa(&closed)? >= 0.0 {
            return Err(ControlError::NotStabilizing);
        }
        let forcing = q + k.transpose() * &r * &k;
        let candidate = lyapunov(&closed.transpose(), &forcing).map_err(ControlError::Lyapunov)?;
        let residual = care_residual(a, g, q, &candidate).norm();
        if residual >= best {
            break;
        }
        x = candidate;
        best = residual;
        steps += 1;
    }
    Ok((x, steps))
}
