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

/// [`rk4_step_sampled`] for `L` independent systems at once, stored as
/// structure of arrays (`x[i][l]` is state `i` of system `l`) so that the
/// compiler can vectorise across systems. Each system sees the same operations
/// in the same order as [`rk4_step_sampled`], so the result is the same to the
/// last bit.
#[inline(always)]
pub fn rk4_step_sampled_lanes<const N: usize, const L: usize, F>(
    x: &[[f64; L]; N],
    step: f64,
    mut f: F,
) -> [[f64; L]; N]
where
    F: FnMut(Rk4Stage, &[[f64; L]; N]) -> [[f64; L]; N],
{
    // Plain loops rather than `array::from_fn`, whose closures the
    // optimiser does not always inline in this inner loop.
    let half = 0.5 * step;
    let ahead = |k: &[[f64; L]; N], h: f64| -> [[f64; L]; N] {
        let mut y = *x;
        for (yi, ki) in y.iter_mut().zip(k) {
            for (y, k) in yi.iter_mut().zip(ki) {
                *y += k * h;
            }
        }
        y
    };
    let k1 = f(Rk4Stage::Start, x);
    let k2 = f(Rk4Stage::Middle, &ahead(&k1, half));
    let k3 = f(Rk4Stage::Middle, &ahead(&k2, half));
    let k4 = f(Rk4Stage::End, &ahead(&k3, step));
    let sixth = step / 6.0;
    let mut next = *x;
    for i in 0..N {
        for l in 0..L {
            next[i][l] += (k1[i][l] + (k2[i][l] + k3[i][l]) * 2.0 + k4[i][l]) * sixth;
        }
    }
    next
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{SVector, Vector1};

    #[test]
    fn lanes_are_the_scalar_step_to_the_bit() {
        // A coupled nonlinear system, different in every lane.
        let f = |c: f64, stage: Rk4Stage, x: [f64; 2]| {
            let u = match stage {
                Rk4Stage::Start => 0.3,
                Rk4Stage::Middle => -0.7,
                Rk4Stage::End => 1.1,
            };
            [x[1] * c, -x[0] * x[0] * x[1] + u / 3.0]
        };
        let coef = [0.5, 1.0, 1.7, -0.2];
        let start = [[0.1, -0.4, 0.9, 2.0], [1.0, 0.3, -1.3, 0.05]];
        let lanes = rk4_step_sampled_lanes(&start, 0.37, |stage, x| {
            let d: [[f64; 2]; 4] = std::array::from_fn(|l| f(coef[l], stage, [x[0][l], x[1][l]]));
            std::array::from_fn(|i| std::array::from_fn(|l| d[l][i]))
        });
        for l in 0..4 {
            let x = SVector::<f64, 2>::new(start[0][l], start[1][l]);
            let scalar = rk4_step_sampled(&x, 0.37, |stage, x: &SVector<f64, 2>| {
                SVector::<f64, 2>::from(f(coef[l], stage, [x[0], x[1]]))
            });
            assert_eq!(scalar[0].to_bits(), lanes[0][l].to_bits());
            assert_eq!(scalar[1].to_bits(), lanes[1][l].to_bits());
        }
    }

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
