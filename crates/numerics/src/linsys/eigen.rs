//! Eigen-decomposition of real non-symmetric matrices.

use super::{Complex, Matrix};
use nalgebra::DVector;

/// One eigenpair: A v = λ v, v normalized to unit 2-norm with its
/// largest-magnitude component real and positive (so the output is
/// deterministic; the dissertation's tables use ratios, which do not depend on
/// the scaling).
#[derive(Debug, Clone)]
pub struct Mode {
    pub eigenvalue: Complex,
    pub vector: DVector<Complex>,
}

/// Eigenpairs of `a` (faer's Hessenberg QR; nalgebra has no non-symmetric
/// eigenvectors), ordered by decreasing imaginary part, then decreasing real
/// part.
pub fn eigen(a: &Matrix) -> Result<Vec<Mode>, String> {
    let n = a.nrows();
    if a.ncols() != n {
        return Err(format!("eigen: matrix is {}×{}, not square", n, a.ncols()));
    }
    if a.iter().any(|x| !x.is_finite()) {
        return Err("eigen: matrix has non-finite entries".into());
    }
    let fa = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let evd = fa
        .eigen()
        .map_err(|e| format!("eigen: decomposition did not converge ({e:?})"))?;
    let (u, s) = (evd.U(), evd.S());
    let mut modes: Vec<Mode> = (0..n)
        .map(|k| {
            let v = DVector::from_fn(n, |i, _| u[(i, k)]);
            Mode {
                eigenvalue: s.column_vector()[k],
                vector: normalize(v),
            }
        })
        .collect();
    modes.sort_by(|x, y| {
        y.eigenvalue
            .im
            .total_cmp(&x.eigenvalue.im)
            .then(y.eigenvalue.re.total_cmp(&x.eigenvalue.re))
    });
    Ok(modes)
}

fn normalize(v: DVector<Complex>) -> DVector<Complex> {
    let norm = v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    let pivot = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(Complex::new(1.0, 0.0));
    if norm == 0.0 || pivot.norm() == 0.0 {
        return v;
    }
    let phase = pivot.conj() / pivot.norm();
    v.map(|c| c * phase / norm)
}

/// Damping ratio ζ = −Re λ / |λ|.
pub fn damping_ratio(lambda: Complex) -> f64 {
    -lambda.re / lambda.norm()
}

/// Undamped natural frequency ωn = |λ| (rad/s when λ is in 1/s).
pub fn natural_frequency(lambda: Complex) -> f64 {
    lambda.norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenpairs_satisfy_definition() {
        let a = Matrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, -4.0, -0.4, 1.0, 0.0, 0.0, -2.0]);
        let modes = eigen(&a).unwrap();
        let ac = a.map(|x| Complex::new(x, 0.0));
        for m in &modes {
            let r = &ac * &m.vector - &m.vector * m.eigenvalue;
            assert!(r.norm() < 1e-12, "residual {}", r.norm());
        }
        // Characteristic polynomial (s + 2)(s² + 0.4 s + 4): roots −2, −0.2 ± j·√3.96.
        let wd = 3.96f64.sqrt();
        assert!((modes[0].eigenvalue - Complex::new(-0.2, wd)).norm() < 1e-12);
        assert!((modes[2].eigenvalue - Complex::new(-0.2, -wd)).norm() < 1e-12);
        assert!((modes[1].eigenvalue - Complex::new(-2.0, 0.0)).norm() < 1e-12);
        assert!((damping_ratio(modes[0].eigenvalue) - 0.1).abs() < 1e-12);
        assert!((natural_frequency(modes[0].eigenvalue) - 2.0).abs() < 1e-12);
    }
}
