//! Unit tests of the control module against closed forms and an independent
//! Newton–Kleinman run.

use super::*;
use crate::linsys::{Matrix, Signal, StateSpace, Vector};

fn signals(names: &[(&str, &str)]) -> Vec<Signal> {
    names.iter().map(|(n, u)| Signal::new(n, u)).collect()
}

#[test]
fn care_double_integrator_closed_form() {
    // ẍ = u, Q = I, R = 1: X = [[√3, 1], [1, √3]], K = [1, √3].
    let a = Matrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = Matrix::from_column_slice(2, 1, &[0.0, 1.0]);
    let s = solve_care(&a, &b, &Matrix::identity(2, 2), &Matrix::identity(1, 1)).unwrap();
    let r3 = 3f64.sqrt();
    let expected = Matrix::from_row_slice(2, 2, &[r3, 1.0, 1.0, r3]);
    assert!((&s.x - expected).amax() < 1e-12, "{}", s.x);
    assert!(s.residual_norm < 1e-12);
    assert!(s.closed_loop_spectral_abscissa < 0.0);
}

#[test]
fn care_scalar_closed_form_unstable_plant() {
    // ẋ = a x + b u: X = r (a + √(a² + b² q / r)) / b².
    let (a, b, q, r) = (0.7, 2.0, 3.0, 0.5);
    let s = solve_care(
        &Matrix::from_element(1, 1, a),
        &Matrix::from_element(1, 1, b),
        &Matrix::from_element(1, 1, q),
        &Matrix::from_element(1, 1, r),
    )
    .unwrap();
    let exact = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
    assert!((s.x[(0, 0)] - exact).abs() < 1e-13 * exact);
}

#[test]
fn care_rejects_unstabilizable_and_undetectable() {
    let a = Matrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
    let b = Matrix::from_column_slice(2, 1, &[0.0, 1.0]);
    let err = solve_care(&a, &b, &Matrix::identity(2, 2), &Matrix::identity(1, 1)).unwrap_err();
    assert!(
        matches!(err, ControlError::NotStabilizable { eigenvalue_re, .. } if (eigenvalue_re - 1.0).abs() < 1e-12)
    );
    let q = Matrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
    let err = solve_care(&a, &Matrix::identity(2, 2), &q, &Matrix::identity(2, 2)).unwrap_err();
    assert!(matches!(err, ControlError::NotDetectable { .. }), "{err}");
    let err = solve_care(
        &a,
        &Matrix::identity(2, 2),
        &Matrix::identity(2, 2),
        &Matrix::zeros(2, 2),
    )
    .unwrap_err();
    assert!(matches!(err, ControlError::NotPositive { name: "R", .. }));
}

#[test]
fn care_matches_independent_newton_from_other_start() {
    // A random stable 4-state system: Newton–Kleinman from K0 = 0 (stabilizing
    // because A is Hurwitz) must reach the same X as the sign-function route.
    #[rustfmt::skip]
    let a = Matrix::from_row_slice(4, 4, &[
        -1.0, 0.5, 0.0, 0.2,
        -0.3, -2.0, 1.0, 0.0,
        0.0, -1.0, -0.5, 0.4,
        0.1, 0.0, -0.2, -1.5,
    ]);
    let b = Matrix::from_row_slice(4, 2, &[1.0, 0.0, 0.0, 0.5, 0.3, 0.0, 0.0, 1.0]);
    let q = Matrix::from_diagonal(&Vector::from_column_slice(&[2.0, 1.0, 0.5, 1.0]));
    let r = Matrix::from_row_slice(2, 2, &[1.0, 0.2, 0.2, 2.0]);
    let s = solve_care(&a, &b, &q, &r).unwrap();
    let rinv = r.clone().try_inverse().unwrap();
    let mut x = Matrix::zeros(4, 4);
    for _ in 0..30 {
        let k = &rinv * b.transpose() * &x;
        let ac = &a - &b * &k;
        x = crate::linsys::lyapunov(&ac.transpose(), &(&q + k.transpose() * &r * &k)).unwrap();
    }
    assert!((&s.x - &x).amax() < 1e-11, "{}", (&s.x - &x).amax());
}

#[test]
fn first_order_hold_is_exact_for_a_ramp() {
    // ẋ = −a x + u, u = t: x(t) = (t − 1/a + e^{−a t}/a)/a from x(0) = 0.
    let a = 0.8;
    let model = StateSpace::new(
        signals(&[("x", "1")]),
        signals(&[("u", "1")]),
        Matrix::from_element(1, 1, -a),
        Matrix::from_element(1, 1, 1.0),
    )
    .unwrap();
    let grid = TimeGrid {
        start_s: 0.0,
        dt_s: 0.5,
        n_steps: 10,
    };
    let ramp = InputSignal::PiecewiseLinear {
        times_s: vec![0.0, 10.0],
        values: vec![0.0, 10.0],
    };
    let sim = DiscreteSimulation::new(&model, &[ramp], &grid).unwrap();
    let xs = sim.run(&Vector::zeros(1));
    for (t, x) in sim.times_s.iter().zip(&xs) {
        let exact = (t - 1.0 / a + (-a * t).exp() / a) / a;
        assert!((x[0] - exact).abs() < 1e-13, "t = {t}");
    }
}
