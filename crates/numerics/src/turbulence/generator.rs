//! Seeded gust generation by exact discretisation of a shaping filter.
//!
//! Over a step h the filter state obeys z_{k+1} = Φ z_k + w_k exactly, with
//! Φ = e^{Ah} and w_k ~ N(0, Q_d), Q_d = ∫₀ʰ e^{Aτ}BBᵀe^{Aᵀτ}dτ (Van Loan).
//! The samples are therefore exact at the step times for any h: no
//! band-limiting or noise-bandwidth assumption enters. The first state is drawn
//! from the stationary (Lyapunov) covariance, so the output has no start-up
//! transient.

use super::filters::ShapingFilter;
use super::TurbulenceError;
use crate::linsys::{lyapunov, van_loan, Matrix, Vector};
use rand::Rng;
use rand_distr::StandardNormal;

/// Symmetric square root of a covariance, S = V·diag(√max(λ, 0))·Vᵀ so that
/// S Sᵀ = M. Eigenvalues below zero, which round-off produces in the badly
/// conditioned Q_d of a filter with widely spread poles, are clipped to zero.
pub fn symmetric_square_root(covariance: &Matrix) -> Matrix {
    let sym = (covariance + covariance.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let roots = eig.eigenvalues.map(|l| l.max(0.0).sqrt());
    &eig.eigenvectors * Matrix::from_diagonal(&roots) * eig.eigenvectors.transpose()
}

/// A shaping filter discretised exactly for a fixed step.
#[derive(Debug, Clone)]
pub struct DiscreteShapingFilter {
    pub step: f64,
    /// Φ = e^{Ah}.
    pub transition: Matrix,
    /// S with S Sᵀ = Q_d.
    pub noise_factor: Matrix,
    /// S with S Sᵀ = P, the stationary covariance.
    pub stationary_factor: Matrix,
    pub output: Matrix,
}

impl DiscreteShapingFilter {
    pub fn new(filter: &ShapingFilter, step: f64) -> Result<Self, TurbulenceError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(TurbulenceError::InvalidParameter {
                name: "step",
                reason: format!("expected a positive time step, got {step}"),
            });
        }
        let intensity = &filter.b * filter.b.transpose();
        let (transition, qd) = van_loan(&filter.a, &intensity, step);
        // Van Loan's block exponential contains e^{−Ah}, which overflows for
        // a fast stable pole times a long step.
        if transition.iter().chain(qd.iter()).any(|x| !x.is_finite()) {
            return Err(TurbulenceError::InvalidParameter {
                name: "step",
                reason: format!(
                    "h = {step} is too long for the exact discretisation of this filter (‖A‖h = {:.0}; \
                     e^{{−Ah}} overflows): expected ‖A‖h ≲ 700",
                    filter.a.amax() * step
                ),
            });
        }
        let p = lyapunov(&filter.a, &intensity).map_err(TurbulenceError::Lyapunov)?;
        Ok(Self {
            step,
            transition,
            noise_factor: symmetric_square_root(&qd),
            stationary_factor: symmetric_square_root(&p),
            output: filter.c.clone(),
        })
    }

    pub fn n_states(&self) -> usize {
        self.transition.nrows()
    }
}

/// The running state of one gust process: a discretised filter, its state and
/// scratch buffers (so that stepping does not allocate).
#[derive(Debug, Clone)]
pub struct GustProcess<'f> {
    filter: &'f DiscreteShapingFilter,
    state: Vector,
    next: Vector,
    normals: Vector,
}

impl<'f> GustProcess<'f> {
    /// Starts in the stationary distribution, z₀ = S_P ξ with ξ ~ N(0, I).
    pub fn stationary<R: Rng>(filter: &'f DiscreteShapingFilter, rng: &mut R) -> Self {
        let n = filter.n_states();
        let mut process = Self {
            filter,
            state: Vector::zeros(n),
            next: Vector::zeros(n),
            normals: Vector::zeros(n),
        };
        process.draw_normals(rng);
        process
            .state
            .gemv(1.0, &filter.stationary_factor, &process.normals, 0.0);
        process
    }

    fn draw_normals<R: Rng>(&mut self, rng: &mut R) {
        for x in self.normals.iter_mut() {
            *x = rng.sample(StandardNormal);
        }
    }

    /// z ← Φ z + S_Q ξ: one exact step of length h.
    pub fn advance<R: Rng>(&mut self, rng: &mut R) {
        self.draw_normals(rng);
        self.next
            .gemv(1.0, &self.filter.transition, &self.state, 0.0);
        self.next
            .gemv(1.0, &self.filter.noise_factor, &self.normals, 1.0);
        std::mem::swap(&mut self.state, &mut self.next);
    }

    /// Output `i`, C_i z.
    pub fn output(&self, i: usize) -> f64 {
        self.filter.output.row(i).tr_dot(&self.state)
    }
}

/// [`GustProcess`] for a filter of exactly `N` states, in fixed-size arrays:
/// the same draws and the same operations in the same order (so the same
/// sample to the last bit), without the dynamic-size dispatch, for the inner
/// loop of long simulations.
#[derive(Debug, Clone)]
pub struct FixedGustProcess<const N: usize> {
    transition: [[f64; N]; N],
    noise_factor: [[f64; N]; N],
    output: Vec<[f64; N]>,
    state: [f64; N],
}

/// y_i = Σ_j a_ij x_j, summed in the order of nalgebra's `gemv` (from the
/// first column), added to `y` when `accumulate`.
#[inline(always)]
fn fixed_gemv<const N: usize>(y: &mut [f64; N], a: &[[f64; N]; N], x: &[f64; N], accumulate: bool) {
    for (i, yi) in y.iter_mut().enumerate() {
        let mut sum = if accumulate {
            *yi + a[i][0] * x[0]
        } else {
            a[i][0] * x[0]
        };
        for j in 1..N {
            sum += a[i][j] * x[j];
        }
        *yi = sum;
    }
}

impl<const N: usize> FixedGustProcess<N> {
    /// Starts in the stationary distribution, as [`GustProcess::stationary`];
    /// an error unless the filter has `N` states.
    pub fn stationary<R: Rng>(
        filter: &DiscreteShapingFilter,
        rng: &mut R,
    ) -> Result<Self, TurbulenceError> {
        if filter.n_states() != N {
            return Err(TurbulenceError::InvalidParameter {
                name: "filter states",
                reason: format!("expected {N} states, got {}", filter.n_states()),
            });
        }
        let square = |m: &Matrix| std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
        let mut process = Self {
            transition: square(&filter.transition),
            noise_factor: square(&filter.noise_factor),
            output: (0..filter.output.nrows())
                .map(|i| std::array::from_fn(|j| filter.output[(i, j)]))
                .collect(),
            state: [0.0; N],
        };
        let normals = Self::normals(rng);
        fixed_gemv(
            &mut process.state,
            &square(&filter.stationary_factor),
            &normals,
            false,
        );
        Ok(process)
    }

    #[inline(always)]
    fn normals<R: Rng>(rng: &mut R) -> [f64; N] {
        let mut normals = [0.0; N];
        for x in normals.iter_mut() {
            *x = rng.sample(StandardNormal);
        }
        normals
    }

    /// z ← Φ z + S_Q ξ: one exact step of length h.
    #[inline]
    pub fn advance<R: Rng>(&mut self, rng: &mut R) {
        let normals = Self::normals(rng);
        let mut next = [0.0; N];
        fixed_gemv(&mut next, &self.transition, &self.state, false);
        fixed_gemv(&mut next, &self.noise_factor, &normals, true);
        self.state = next;
    }

    /// Output `i`, C_i z (summed from zero in state order, as `tr_dot`).
    #[inline]
    pub fn output(&self, i: usize) -> f64 {
        let mut sum = 0.0;
        for (c, z) in self.output[i].iter().zip(&self.state) {
            sum += c * z;
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::turbulence::filters::{case_gust_angle_filter, Section};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn square_root_reproduces_the_covariance_and_clips() {
        let m = Matrix::from_row_slice(2, 2, &[4.0, 1.0, 1.0, 3.0]);
        let s = symmetric_square_root(&m);
        assert!((&s * s.transpose() - &m).norm() < 1e-12);
        // A slightly indefinite matrix is clipped to the nearest PSD one.
        let m = Matrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0 - 1e-14]);
        let s = symmetric_square_root(&m);
        assert!(s.iter().all(|x| x.is_finite()));
        assert!((&s * s.transpose() - &m).norm() < 1e-12);
    }

    #[test]
    fn discretised_white_noise_has_the_stationary_variance() {
        // First-order lag 1/(s + a): variance 1/(2a) and lag-one
        // autocorrelation e^{−ah}, for any step h. Sample estimates within
        // 4 standard errors (batch-means standard error of the variance).
        let a = 2.0;
        let f =
            crate::turbulence::filters::ShapingFilter::from_sections(1.0, &[Section::lag(a)], "y")
                .unwrap();
        let h = 0.05;
        let d = DiscreteShapingFilter::new(&f, h).unwrap();
        assert!((d.transition[(0, 0)] - (-a * h).exp()).abs() < 1e-14);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let mut p = GustProcess::stationary(&d, &mut rng);
        let (n_batches, batch) = (100, 4000);
        let mut batch_vars = Vec::with_capacity(n_batches);
        let (mut lag_sum, mut count) = (0.0, 0.0);
        for _ in 0..n_batches {
            let mut s2 = 0.0;
            for _ in 0..batch {
                let y0 = p.output(0);
                p.advance(&mut rng);
                let y1 = p.output(0);
                s2 += y0 * y0;
                lag_sum += y0 * y1;
                count += 1.0;
            }
            batch_vars.push(s2 / batch as f64);
        }
        let var = batch_vars.iter().sum::<f64>() / n_batches as f64;
        let se = (batch_vars.iter().map(|v| (v - var).powi(2)).sum::<f64>()
            / (n_batches as f64 * (n_batches as f64 - 1.0)))
            .sqrt();
        assert!((var - 0.25).abs() < 4.0 * se, "var {var} ± {se}");
        let rho1 = lag_sum / count / var;
        assert!((rho1 - (-a * h).exp()).abs() < 0.01, "{rho1}");
    }

    #[test]
    fn case_filter_samples_match_the_lyapunov_rms() {
        // Output and derivative RMS of the three-state α_g filter, sampled
        // at h = 0.1/k0 (coarse on purpose: the discretisation is exact).
        let k0 = 0.13;
        let f = case_gust_angle_filter(k0).unwrap();
        let exact = f.output_rms().unwrap();
        let d = DiscreteShapingFilter::new(&f, 0.1 / k0).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut sums = [0.0; 2];
        let mut batches = Vec::new();
        for _ in 0..50 {
            let mut p = GustProcess::stationary(&d, &mut rng);
            let mut s = [0.0; 2];
            for _ in 0..2000 {
                p.advance(&mut rng);
                s[0] += p.output(0).powi(2);
                s[1] += p.output(1).powi(2);
            }
            batches.push(s[0] / 2000.0);
            sums[0] += s[0];
            sums[1] += s[1];
        }
        let n = 50.0 * 2000.0;
        let var = sums[0] / n;
        let se = (batches.iter().map(|v| (v - var).powi(2)).sum::<f64>() / (50.0 * 49.0)).sqrt();
        assert!(
            (var - exact[0].powi(2)).abs() < 4.0 * se,
            "{var} vs {} ± {se}",
            exact[0].powi(2)
        );
        // The derivative decorrelates within a few steps: ±3 % is ≳ 4 s.e.
        assert!(((sums[1] / n).sqrt() / exact[1] - 1.0).abs() < 0.03);
    }

    #[test]
    fn overlong_step_is_an_error_not_nan() {
        let f = case_gust_angle_filter(0.13).unwrap();
        assert!(DiscreteShapingFilter::new(&f, 77.0).is_err());
    }

    #[test]
    fn fixed_size_process_is_the_dynamic_one_to_the_bit() {
        for (f, seed) in [
            (case_gust_angle_filter(0.075).unwrap(), 5),
            (
                crate::turbulence::filters::case_roll_gradient_filter(0.13).unwrap(),
                6,
            ),
        ] {
            let d = DiscreteShapingFilter::new(&f, 0.0173).unwrap();
            let (mut r1, mut r2) = (
                ChaCha8Rng::seed_from_u64(seed),
                ChaCha8Rng::seed_from_u64(seed),
            );
            let mut dynamic = GustProcess::stationary(&d, &mut r1);
            let outputs = |p: &GustProcess, q: &dyn Fn(usize) -> f64| {
                (0..f.c.nrows()).all(|i| p.output(i).to_bits() == q(i).to_bits())
            };
            match d.n_states() {
                3 => {
                    let mut fixed = FixedGustProcess::<3>::stationary(&d, &mut r2).unwrap();
                    for _ in 0..1000 {
                        assert!(outputs(&dynamic, &|i| fixed.output(i)));
                        dynamic.advance(&mut r1);
                        fixed.advance(&mut r2);
                    }
                }
                5 => {
                    let mut fixed = FixedGustProcess::<5>::stationary(&d, &mut r2).unwrap();
                    for _ in 0..1000 {
                        assert!(outputs(&dynamic, &|i| fixed.output(i)));
                        dynamic.advance(&mut r1);
                        fixed.advance(&mut r2);
                    }
                }
                n => panic!("unexpected {n} states"),
            }
            assert!(FixedGustProcess::<4>::stationary(&d, &mut r2).is_err());
        }
    }

    #[test]
    fn same_seed_same_sample() {
        let f = case_gust_angle_filter(0.075).unwrap();
        let d = DiscreteShapingFilter::new(&f, 0.02).unwrap();
        let run = |seed| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut p = GustProcess::stationary(&d, &mut rng);
            (0..100)
                .map(|_| {
                    p.advance(&mut rng);
                    p.output(0)
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }
}
