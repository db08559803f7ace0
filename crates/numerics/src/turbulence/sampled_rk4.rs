//! Classical Runge–Kutta for a system driven by a sampled gust signal.
//!
//! Gusts come from an exact discretisation at step h (see `generator`), so
//! they are known exactly at t, t + h, t + 2h, and nowhere else. An RK4 step of
//! length 2h evaluates the right-hand side exactly at those times (its start,
//! mid-point and end stages), so no input interpolation enters.

use nalgebra::{allocator::Allocator, DefaultAllocator, Dim, OVector};

/// The time at which an RK4 stage evaluates the right-hand side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rk4Stage {
    /// t
    Start,
    /// t + h (stages 2 and 3)
    Middle,
    /// t + 2h
    End,
}

/// One RK4 step of length `step` (= 2h) for ẋ = f(stage, x).
#[inline]
pub fn rk4_step_sampled<D, F>(x: &OVector<f64, D>, step: f64, mut f: F) -> OVector<f64, D>
where
    D: Dim,
    DefaultAllocator: Allocator<D>,
    F: FnMut(Rk4Stage, &OVector<f64, D>) -> OVector<f64, D>,
{
    let half = 0.5 * step;
    let k1 = f(Rk4Stage::Start, x);
    let k2 = f(Rk4Stage::Middle, &(x + &k1 * half));
    let k3 = f(Rk4Stage::Middle, &(x + &k2 * half));
    let k4 = f(Rk4Stage::End, &(x + &k3 * step));
    x + (k1 + (k2 + k3) * 2.0 + k4) * (step / 6.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{SVector, Vector1};

    #[test]
    fn fourth_order_convergence_with_a_sampled_input() {
        // ẋ = −x + sin t, x(0) = 0: x(t) = (sin t − cos t + e^{−t})/2.
        let exact = |t: f64| 0.5 * (t.sin() - t.cos() + (-t).exp());
        let error = |h: f64| {
            let n = (2.0 / (2.0 * h)).round() as usize;
            let mut x = Vector1::new(0.0);
            for k in 0..n {
                let t = 2.0 * h * k as f64;
                x = rk4_step_sampled(&x, 2.0 * h, |stage, x: &SVector<f64, 1>| {
                    let ts = match stage {
                        Rk4Stage::Start => t,
                        Rk4Stage::Middle => t + h,
                        Rk4Stage::End => t + 2.0 * h,
                    };
                    Vector1::new(-x[0] + ts.sin())
                });
            }
            (x[0] - exact(2.0)).abs()
        };
        let (e1, e2) = (error(0.05), error(0.025));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "observed order {order}");
    }
}
