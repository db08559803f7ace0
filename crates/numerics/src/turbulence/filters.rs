//! Shaping filters: single-input state-space systems ż = A z + B n, y = C z,
//! driven by unit-intensity white noise n (E[n(t)n(t′)] = δ(t − t′)).
//!
//! With that normalisation the two-sided output spectrum is |H(iω)|²/(2π) and
//! the output variance (1/2π)∫|H|²dω = C P Cᵀ, with P the stationary
//! (Lyapunov) covariance. Case (1967) writes his filters F for a noise source of
//! density N0, Φ_out = |F|²N0; the unit-intensity filter is H = F·√(2πN0).

use super::TurbulenceError;
use crate::linsys::{lyapunov, serde_matrix, Complex, Matrix};
use serde::{Deserialize, Serialize};

/// One first-order factor of a transfer function: (s + zero)/(s + pole), or
/// 1/(s + pole) without a zero. A zero at 0 gives the high-pass s/(s + pole).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    pub zero: Option<f64>,
    pub pole: f64,
}

impl Section {
    /// 1/(s + pole).
    pub fn lag(pole: f64) -> Self {
        Self { zero: None, pole }
    }
    /// (s + zero)/(s + pole).
    pub fn lead_lag(zero: f64, pole: f64) -> Self {
        Self {
            zero: Some(zero),
            pole,
        }
    }
}

/// A strictly proper single-input shaping filter with one or more outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShapingFilter {
    #[serde(with = "serde_matrix")]
    pub a: Matrix,
    /// Noise input column (n × 1).
    #[serde(with = "serde_matrix")]
    pub b: Matrix,
    /// One row per output.
    #[serde(with = "serde_matrix")]
    pub c: Matrix,
    pub output_names: Vec<String>,
}

impl ShapingFilter {
    /// gain·Π sections, realised as the series connection of the sections in
    /// the order given (each a one-state system with a direct term for a
    /// lead-lag). The product must be strictly proper (at least one pure lag),
    /// since white noise cannot pass through a direct term.
    pub fn from_sections(
        gain: f64,
        sections: &[Section],
        output_name: &str,
    ) -> Result<Self, TurbulenceError> {
        if let Some(s) = sections
            .iter()
            .find(|s| !(s.pole.is_finite() && s.pole > 0.0))
        {
            return Err(TurbulenceError::InvalidParameter {
                name: "section pole",
                reason: format!(
                    "expected a stable pole s = −p with p > 0, got p = {}",
                    s.pole
                ),
            });
        }
        let n = sections.len();
        let mut a = Matrix::zeros(n, n);
        let mut b = Matrix::zeros(n, 1);
        // Running output map y = c·z + d·n of the chain built so far.
        let mut c = Matrix::zeros(1, n);
        let mut d = 1.0;
        for (i, s) in sections.iter().enumerate() {
            // Section i: ż_i = −p z_i + y_prev; y = (zero − p)·z_i + y_prev (lead-lag)
            // or y = z_i (lag).
            a[(i, i)] = -s.pole;
            for j in 0..i {
                a[(i, j)] = c[(0, j)];
            }
            b[(i, 0)] = d;
            match s.zero {
                Some(zero) => c[(0, i)] = zero - s.pole,
                None => {
                    c.fill(0.0);
                    c[(0, i)] = 1.0;
                    d = 0.0;
                }
            }
        }
        if d != 0.0 {
            return Err(TurbulenceError::InvalidParameter {
                name: "sections",
                reason:
                    "expected at least one pure lag 1/(s + p): the filter must be strictly proper"
                        .into(),
            });
        }
        Ok(Self {
            a,
            b,
            c: c * gain,
            output_names: vec![output_name.to_owned()],
        })
    }

    /// Appends the time derivative of output `of` as a new output, C·A·z,
    /// valid when C·B = 0 (relative degree ≥ 2): Case takes α̇_g "before the
    /// last integrator" this way.
    pub fn with_derivative_output(
        mut self,
        of: usize,
        name: &str,
    ) -> Result<Self, TurbulenceError> {
        let row = self.c.row(of).into_owned();
        let cb = (&row * &self.b)[(0, 0)];
        let scale = row.norm() * self.b.norm();
        if cb.abs() > 1e-12 * scale {
            return Err(TurbulenceError::InvalidParameter {
                name: "derivative output",
                reason: format!(
                    "output '{}' has relative degree 1 (C·B = {cb:e}); its derivative contains white noise",
                    self.output_names[of]
                ),
            });
        }
        let derivative = &row * &self.a;
        let last = self.c.nrows();
        self.c = self.c.insert_row(last, 0.0);
        self.c.row_mut(last).copy_from(&derivative);
        self.output_names.push(name.to_owned());
        Ok(self)
    }

    pub fn n_states(&self) -> usize {
        self.a.nrows()
    }

    pub fn n_outputs(&self) -> usize {
        self.c.nrows()
    }

    /// Index of the output called `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.output_names.iter().position(|n| n == name)
    }

    /// H(iω) = C (iωI − A)⁻¹ B for every output.
    pub fn frequency_response(&self, omega: f64) -> Result<Vec<Complex>, TurbulenceError> {
        let n = self.n_states();
        let m = Matrix::identity(n, n).map(|x| Complex::new(0.0, x * omega))
            - self.a.map(|x| Complex::new(x, 0.0));
        let rhs = self.b.map(|x| Complex::new(x, 0.0));
        let z = m
            .lu()
            .solve(&rhs)
            .ok_or(TurbulenceError::SingularFrequencyResponse { omega })?;
        let h = self.c.map(|x| Complex::new(x, 0.0)) * z;
        Ok(h.iter().copied().collect())
    }

    /// Two-sided spectrum of output `output` at ω: |H(iω)|²/(2π).
    pub fn output_spectrum(&self, output: usize, omega: f64) -> Result<f64, TurbulenceError> {
        Ok(self.frequency_response(omega)?[output].norm_sqr() / (2.0 * std::f64::consts::PI))
    }

    /// Stationary state covariance P: A P + P Aᵀ + B Bᵀ = 0.
    pub fn stationary_covariance(&self) -> Result<Matrix, TurbulenceError> {
        lyapunov(&self.a, &(&self.b * self.b.transpose())).map_err(TurbulenceError::Lyapunov)
    }

    /// Stationary RMS of every output, √(C P Cᵀ)ᵢᵢ.
    pub fn output_rms(&self) -> Result<Vec<f64>, TurbulenceError> {
        let p = self.stationary_covariance()?;
        let cov = &self.c * p * self.c.transpose();
        Ok((0..self.n_outputs())
            .map(|i| cov[(i, i)].max(0.0).sqrt())
            .collect())
    }
}

/// Output names of the Case filters.
pub const GUST_ANGLE: &str = "gust_angle";
pub const GUST_ANGLE_RATE: &str = "gust_angle_rate";
pub const ROLL_RATE_GUST: &str = "roll_rate_gust";

/// Case (1967) Appendix C, the α_g and β_g filter for unit σ̂:
/// H(ŝ) = √(3k0)·(ŝ + k0/√3)/(ŝ + k0)²·100k0/(ŝ + 100k0).
///
/// The Dryden transverse filter times a lag at 100k0, which stands in for the
/// spanwise cutoff k2′ = 50k0 of Eq 3.19. Relative degree 2, so the second
/// output, the gust-angle rate α̇_g (= −q̂_g), is finite. Reconstruction: the
/// 100k0 lag is the one reproducing both of Case's calibration figures,
/// σ_s² = 0.98σ̂² and RMS(α̇_g) = 12.2k0σ̂ (a lag at 50k0 or 200k0 gives
/// 8.6 or 17.3 for the latter).
pub fn case_gust_angle_filter(k0: f64) -> Result<ShapingFilter, TurbulenceError> {
    check_k0(k0)?;
    let lag = 100.0 * k0;
    ShapingFilter::from_sections(
        (3.0 * k0).sqrt() * lag,
        &[
            Section::lag(k0),
            Section::lead_lag(k0 / 3f64.sqrt(), k0),
            Section::lag(lag),
        ],
        GUST_ANGLE,
    )?
    .with_derivative_output(0, GUST_ANGLE_RATE)
}

/// Case (1967) Appendix C, the p_g filter F_y (a Bode fit to √Φ_y of Eq 3.21
/// with k2′ = 50k0) for unit σ̂, in series with the high-pass ŝ/(ŝ + 10⁻³k0)
/// Case used against tape-recorder drift:
/// H(ŝ) = 1.81√(3k0)·(5/9)(ŝ + 9k0)/(ŝ + 5k0)·(40k0)²/(ŝ + 40k0)²
///        ·(280/100)(ŝ + 100k0)/(ŝ + 280k0)·ŝ/(ŝ + 10⁻³k0).
///
/// Reconstruction: the 40k0 pole is double (a single one gives RMS 11.3k0σ̂,
/// against Case's 6.94); as written the filter gives |H(0⁺)|²/(2π) = 1.564k0σ̂²
/// (printed 1.56) and RMS 6.92k0σ̂.
pub fn case_roll_gradient_filter(k0: f64) -> Result<ShapingFilter, TurbulenceError> {
    check_k0(k0)?;
    let gain = 1.81 * (3.0 * k0).sqrt() * (5.0 / 9.0) * (40.0 * k0).powi(2) * (280.0 / 100.0);
    ShapingFilter::from_sections(
        gain,
        &[
            Section::lead_lag(9.0 * k0, 5.0 * k0),
            Section::lag(40.0 * k0),
            Section::lag(40.0 * k0),
            Section::lead_lag(100.0 * k0, 280.0 * k0),
            Section::lead_lag(0.0, 1e-3 * k0),
        ],
        ROLL_RATE_GUST,
    )
}

fn check_k0(k0: f64) -> Result<(), TurbulenceError> {
    if k0.is_finite() && k0 > 0.0 {
        Ok(())
    } else {
        Err(TurbulenceError::InvalidParameter {
            name: "k0",
            reason: format!("expected the break frequency k0 = (b/2)/L > 0, got {k0}"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::turbulence::quadrature::{integrate_to_infinity, QuadratureTolerance};
    use crate::turbulence::spectra::{mean_square_1d, IsotropicSpectrum, WavenumberCutoff};
    use std::f64::consts::PI;

    const K0: f64 = 0.13;

    /// |H(iω)|² of the Case α_g filter from its printed factors (independent
    /// of the state-space realisation).
    fn angle_filter_magnitude_squared(w: f64) -> f64 {
        let k0 = K0;
        3.0 * k0 * (w * w + k0 * k0 / 3.0) / (w * w + k0 * k0).powi(2) * (100.0 * k0).powi(2)
            / (w * w + (100.0 * k0).powi(2))
    }

    #[test]
    fn realisation_reproduces_the_printed_transfer_function() {
        let f = case_gust_angle_filter(K0).unwrap();
        for &w in &[0.0, 0.3 * K0, K0, 10.0 * K0, 100.0 * K0, 1000.0 * K0] {
            let h = f.frequency_response(w).unwrap();
            assert!((h[0].norm_sqr() / angle_filter_magnitude_squared(w) - 1.0).abs() < 1e-10);
            // The derivative output is iω·H.
            assert!((h[1] - h[0] * Complex::new(0.0, w)).norm() <= 1e-10 * h[1].norm().max(1e-12));
        }
    }

    #[test]
    fn filter_spectra_integrate_to_their_lyapunov_variances() {
        // (1/2π)∫|H|²dω by quadrature against C P Cᵀ: the realisation and
        // the Lyapunov solution are independent computations.
        let tol = QuadratureTolerance::default();
        for f in [
            case_gust_angle_filter(K0).unwrap(),
            case_roll_gradient_filter(K0).unwrap(),
        ] {
            let rms = f.output_rms().unwrap();
            for (i, r) in rms.iter().enumerate() {
                // Split at 1 to resolve the 10⁻³k0 high-pass of the p_g filter.
                let g = |w: f64| 2.0 * f.output_spectrum(i, w).unwrap();
                let low = crate::turbulence::quadrature::integrate(g, 0.0, 1.0, tol)
                    .unwrap()
                    .value;
                let high = integrate_to_infinity(g, 1.0, tol).unwrap().value;
                assert!(
                    ((low + high).sqrt() / r - 1.0).abs() < 1e-6,
                    "{} output {i}",
                    f.output_names[i]
                );
            }
        }
    }

    #[test]
    fn case_filter_calibration_figures() {
        // Analysis note §3.5 (verified) and Case Appendix C (printed):
        // σ_s²/σ̂² = 0.985 (0.98), RMS α̇_g = 12.17 k0σ̂ (12.2),
        // RMS p̂_g = 6.924 k0σ̂ (6.94), |F_y(0)|²N0 = 1.564 k0σ̂² (1.56).
        let f = case_gust_angle_filter(K0).unwrap();
        let rms = f.output_rms().unwrap();
        assert!((rms[0].powi(2) - 0.985).abs() < 5e-4, "{}", rms[0]);
        assert!((rms[1] / K0 - 12.17).abs() < 5e-3, "{}", rms[1] / K0);
        let p = case_roll_gradient_filter(K0).unwrap();
        assert!((p.output_rms().unwrap()[0] / K0 - 6.924).abs() < 1e-3);
        // Plateau below the lead-lag (k = 0.5k0), above the 10⁻³k0 high-pass.
        let plateau = p.output_spectrum(0, 0.05 * K0).unwrap() / K0;
        assert!((plateau - 1.564).abs() < 2e-3, "{plateau}");
    }

    #[test]
    fn filter_spectra_against_the_exact_spectra() {
        // Fig 1: the α_g filter follows Eq 3.19 (k2′ = 50k0) within 1 % up to
        // about 10k0 (1.0 % at 10k0) and within 13 % up to 100k0 (Case's
        // "reasonably well"); its mean square is within 1 % of the exact one
        // (0.985 vs 0.981).
        let s = IsotropicSpectrum::new(K0, 1.0).unwrap();
        let c = WavenumberCutoff::Finite(50.0 * K0);
        let f = case_gust_angle_filter(K0).unwrap();
        for (k_over_k0, tolerance) in [
            (0.1, 0.01),
            (1.0, 0.01),
            (3.0, 0.01),
            (7.0, 0.01),
            (10.0, 0.011),
            (50.0, 0.135),
            (100.0, 0.135),
        ] {
            let k = k_over_k0 * K0;
            let ratio = f.output_spectrum(0, k).unwrap() / s.velocity_spectrum_1d(k, c).unwrap();
            assert!(
                (ratio - 1.0).abs() < tolerance,
                "k = {k_over_k0}k0: filter/exact = {ratio}"
            );
        }
        let exact_ms =
            mean_square_1d(|k| s.velocity_spectrum_1d(k, c), WavenumberCutoff::Infinite).unwrap();
        assert!((f.output_rms().unwrap()[0].powi(2) / exact_ms - 1.0).abs() < 0.01);
        // Fig 2: the F_y fit is within about 10 % of Eq 3.21 from k0/10 to 300k0,
        // and its RMS within 3 % of the exact one without a k1 cutoff (6.92 vs 6.77).
        let p = case_roll_gradient_filter(K0).unwrap();
        for &k in &[0.1 * K0, K0, 10.0 * K0, 50.0 * K0, 100.0 * K0, 300.0 * K0] {
            let exact = s.spanwise_gradient_spectrum_1d(k, c).unwrap();
            let ratio = p.output_spectrum(0, k).unwrap() / exact;
            assert!(
                (ratio - 1.0).abs() < 0.12,
                "k = {k}: filter/exact = {ratio}"
            );
        }
        let exact_pg = mean_square_1d(
            |k| s.spanwise_gradient_spectrum_1d(k, c),
            WavenumberCutoff::Infinite,
        )
        .unwrap()
        .sqrt();
        assert!((p.output_rms().unwrap()[0] / exact_pg - 1.0).abs() < 0.03);
    }

    #[test]
    fn derivative_of_a_relative_degree_one_output_is_refused() {
        let f = ShapingFilter::from_sections(1.0, &[Section::lag(1.0)], "y").unwrap();
        assert!(f.with_derivative_output(0, "dy").is_err());
        assert!(ShapingFilter::from_sections(1.0, &[Section::lead_lag(1.0, 2.0)], "y").is_err());
        // First-order check of the realisation: 1/(s + 2) has variance 1/(2·2).
        let f = ShapingFilter::from_sections(1.0, &[Section::lag(2.0)], "y").unwrap();
        assert!((f.output_rms().unwrap()[0].powi(2) - 0.25).abs() < 1e-14);
        assert!((f.output_spectrum(0, 0.0).unwrap() - 0.25 / (2.0 * PI)).abs() < 1e-15);
    }
}
