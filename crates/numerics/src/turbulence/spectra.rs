//! Spectra of homogeneous isotropic turbulence in Case's non-dimensional
//! variables (Case 1967, Section III): lengths in semi-spans b/2, velocities in
//! u0, reduced frequency k = Ω·b/2, break frequency k0 = (b/2)/L.
//!
//! All spectra are two-sided: the mean square is ∫_{−∞}^{∞} Φ dk. The
//! one-dimensional spectra are obtained from the two-dimensional one by
//! numerical quadrature over the spanwise wavenumber k2, exactly as Case
//! defines them (Eq 3.14, 3.21); their closed forms are used only by the tests.

use super::quadrature::{integrate, integrate_to_infinity, QuadratureTolerance};
use super::TurbulenceError;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

/// Upper limit of a wavenumber integral (Case's k1′ or k2′).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WavenumberCutoff {
    Finite(f64),
    Infinite,
}

impl WavenumberCutoff {
    fn validated(self) -> Result<Self, TurbulenceError> {
        match self {
            Self::Finite(c) if !(c.is_finite() && c > 0.0) => {
                Err(TurbulenceError::InvalidParameter {
                    name: "wavenumber cutoff",
                    reason: format!("expected a positive finite cutoff, got {c}"),
                })
            }
            other => Ok(other),
        }
    }
}

/// Isotropic turbulence of intensity σ̂ = σ/u0 and break frequency
/// k0 = (b/2)/L, with an exponential longitudinal correlation e^{−r/L}
/// (the Dryden spectrum, Case Eq 3.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IsotropicSpectrum {
    pub break_frequency_k0: f64,
    pub intensity_sigma_hat: f64,
}

/// Integrand tolerance of the inner (k2) quadratures; the outer mean-square
/// integrals use a looser one so that the nested error stays consistent.
const INNER: QuadratureTolerance = QuadratureTolerance {
    absolute: 0.0,
    relative: 1e-11,
    max_subintervals: 4000,
};
const OUTER: QuadratureTolerance = QuadratureTolerance {
    absolute: 0.0,
    relative: 1e-8,
    max_subintervals: 4000,
};

impl IsotropicSpectrum {
    pub fn new(break_frequency_k0: f64, intensity_sigma_hat: f64) -> Result<Self, TurbulenceError> {
        if !(break_frequency_k0.is_finite() && break_frequency_k0 > 0.0) {
            return Err(TurbulenceError::InvalidParameter {
                name: "break_frequency_k0",
                reason: format!("expected k0 = (b/2)/L > 0, got {break_frequency_k0}"),
            });
        }
        if !(intensity_sigma_hat.is_finite() && intensity_sigma_hat >= 0.0) {
            return Err(TurbulenceError::InvalidParameter {
                name: "intensity_sigma_hat",
                reason: format!("expected σ/u0 ≥ 0, got {intensity_sigma_hat}"),
            });
        }
        Ok(Self {
            break_frequency_k0,
            intensity_sigma_hat,
        })
    }

    /// Case (1967) Eq 3.9: Φ̂(k1, k2) = 3σ̂²k0(k1² + k2²) / [4π(k1² + k2² + k0²)^{5/2}],
    /// the spectrum of the component normal to the flight plane.
    pub fn spectrum_2d(&self, k1: f64, k2: f64) -> f64 {
        let k0 = self.break_frequency_k0;
        let s2 = self.intensity_sigma_hat.powi(2);
        let kk = k1 * k1 + k2 * k2;
        3.0 * s2 * k0 * kk / (4.0 * std::f64::consts::PI * (kk + k0 * k0).powf(2.5))
    }

    /// ∫_{−c}^{c} weight(k2)·Φ̂(k1, k2) dk2 for an even weight.
    fn spanwise_integral(
        &self,
        k1: f64,
        cutoff_k2: WavenumberCutoff,
        weight: impl Fn(f64) -> f64,
    ) -> Result<f64, TurbulenceError> {
        let integrand = |k2: f64| weight(k2) * self.spectrum_2d(k1, k2);
        let half = match cutoff_k2.validated()? {
            WavenumberCutoff::Finite(c) => integrate(integrand, 0.0, c, INNER)?,
            WavenumberCutoff::Infinite => integrate_to_infinity(integrand, 0.0, INNER)?,
        };
        Ok(2.0 * half.value)
    }

    /// Case (1967) Eq 3.14 and 3.19: the one-dimensional spectrum of α_g (and
    /// β_g), Φ̂(k1) = ∫_{−k2′}^{k2′} Φ̂(k1, k2) dk2. With an infinite cutoff it
    /// is the Dryden transverse spectrum σ̂²/(2πk0)·k0²(k0² + 3k1²)/(k1² + k0²)².
    pub fn velocity_spectrum_1d(
        &self,
        k1: f64,
        cutoff_k2: WavenumberCutoff,
    ) -> Result<f64, TurbulenceError> {
        self.spanwise_integral(k1, cutoff_k2, |_| 1.0)
    }

    /// Case (1967) Eq 3.20: the streamwise-gradient spectrum of q̂_g,
    /// Φ̂_x(k1) = k1²·Φ̂(k1).
    pub fn streamwise_gradient_spectrum_1d(
        &self,
        k1: f64,
        cutoff_k2: WavenumberCutoff,
    ) -> Result<f64, TurbulenceError> {
        Ok(k1 * k1 * self.velocity_spectrum_1d(k1, cutoff_k2)?)
    }

    /// Case (1967) Eq 3.21: the spanwise-gradient spectrum of p̂_g,
    /// Φ̂_y(k1) = ∫_{−k2′}^{k2′} k2²·Φ̂(k1, k2) dk2. The integral diverges
    /// logarithmically as k2′ → ∞, which is why Case needs a finite cutoff
    /// (k2′ = 50k0): an infinite one is rejected.
    pub fn spanwise_gradient_spectrum_1d(
        &self,
        k1: f64,
        cutoff_k2: WavenumberCutoff,
    ) -> Result<f64, TurbulenceError> {
        if cutoff_k2 == WavenumberCutoff::Infinite {
            return Err(TurbulenceError::InvalidParameter {
                name: "cutoff_k2",
                reason: "the spanwise-gradient spectrum (Eq 3.21) needs a finite k2′; it \
                         diverges logarithmically otherwise"
                    .into(),
            });
        }
        self.spanwise_integral(k1, cutoff_k2, |k2| k2 * k2)
    }
}

/// Mean square of a two-sided, even one-dimensional spectrum:
/// ∫_{−k1′}^{k1′} Φ(k1) dk1 (Case Eq 3.14).
pub fn mean_square_1d(
    spectrum: impl Fn(f64) -> Result<f64, TurbulenceError>,
    cutoff_k1: WavenumberCutoff,
) -> Result<f64, TurbulenceError> {
    // The quadrature integrand must be infallible: keep the first error aside.
    let failure = RefCell::new(None);
    let integrand = |k1: f64| match spectrum(k1) {
        Ok(v) => v,
        Err(e) => {
            failure.borrow_mut().get_or_insert(e);
            0.0
        }
    };
    let half = match cutoff_k1.validated()? {
        WavenumberCutoff::Finite(c) => integrate(integrand, 0.0, c, OUTER),
        WavenumberCutoff::Infinite => integrate_to_infinity(integrand, 0.0, OUTER),
    };
    if let Some(e) = failure.into_inner() {
        return Err(e);
    }
    Ok(2.0 * half?.value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const K0: f64 = 0.13;
    const SIGMA: f64 = 0.04;

    fn spectrum() -> IsotropicSpectrum {
        IsotropicSpectrum::new(K0, SIGMA).unwrap()
    }

    /// Eq 3.19, closed form with c = k2′ (derived in the analysis notes and
    /// independent of the quadrature).
    fn velocity_closed_form(k1: f64, c: f64) -> f64 {
        let a2 = k1 * k1 + K0 * K0;
        SIGMA * SIGMA * K0 * c * (3.0 * k1 * k1 * a2 + c * c * (3.0 * k1 * k1 + K0 * K0))
            / (2.0 * PI * a2 * a2 * (a2 + c * c).powf(1.5))
    }

    /// Eq 3.21 closed form.
    fn spanwise_gradient_closed_form(k1: f64, c: f64) -> f64 {
        let a2 = k1 * k1 + K0 * K0;
        let a = a2.sqrt();
        3.0 * SIGMA * SIGMA * K0 / (2.0 * PI)
            * ((c / a).asinh()
                - c / (a2 + c * c).sqrt()
                - K0 * K0 * c.powi(3) / (3.0 * a2 * (a2 + c * c).powf(1.5)))
    }

    fn dryden_transverse(k1: f64) -> f64 {
        SIGMA * SIGMA / (2.0 * PI * K0) * K0 * K0 * (K0 * K0 + 3.0 * k1 * k1)
            / (k1 * k1 + K0 * K0).powi(2)
    }

    #[test]
    fn two_dimensional_spectrum_integrates_to_the_variance() {
        // ∫∫ Φ̂ dk1 dk2 = σ̂² over the whole plane (Eq 3.9 normalisation).
        let s = spectrum();
        let total = mean_square_1d(
            |k1| s.velocity_spectrum_1d(k1, WavenumberCutoff::Infinite),
            WavenumberCutoff::Infinite,
        )
        .unwrap();
        assert!((total / (SIGMA * SIGMA) - 1.0).abs() < 1e-7, "{total}");
    }

    #[test]
    fn one_dimensional_spectra_match_their_closed_forms() {
        let s = spectrum();
        let c = 50.0 * K0;
        for &k1 in &[0.0, 0.1 * K0, K0, 7.0 * K0, 60.0 * K0, 300.0 * K0] {
            let v = s
                .velocity_spectrum_1d(k1, WavenumberCutoff::Finite(c))
                .unwrap();
            assert!(
                (v / velocity_closed_form(k1, c) - 1.0).abs() < 1e-9,
                "k1 = {k1}"
            );
            let d = s
                .velocity_spectrum_1d(k1, WavenumberCutoff::Infinite)
                .unwrap();
            assert!((d / dryden_transverse(k1) - 1.0).abs() < 1e-9, "k1 = {k1}");
            let y = s
                .spanwise_gradient_spectrum_1d(k1, WavenumberCutoff::Finite(c))
                .unwrap();
            assert!(
                (y / spanwise_gradient_closed_form(k1, c) - 1.0).abs() < 1e-9,
                "k1 = {k1}"
            );
            let x = s
                .streamwise_gradient_spectrum_1d(k1, WavenumberCutoff::Finite(c))
                .unwrap();
            assert!((x - k1 * k1 * v).abs() <= 1e-15 * x.abs().max(1e-300));
        }
    }

    #[test]
    fn case_reference_numbers_of_the_exact_spectra() {
        // Case (1967) Appendix C and analysis-note §3.4, with k2′ = 50k0:
        // Φ̂_y(0) = 1.562 k0σ̂² (printed 1.56), ∫Φ̂ dk1 = 0.981 σ̂², and the
        // p_g RMS of the exact Eq 3.21 spectrum without a k1 cutoff 6.77 k0σ̂.
        let s = spectrum();
        let c = WavenumberCutoff::Finite(50.0 * K0);
        let phi_y0 = s.spanwise_gradient_spectrum_1d(0.0, c).unwrap() / (K0 * SIGMA * SIGMA);
        assert!((phi_y0 - 1.562).abs() < 5e-4, "{phi_y0}");
        let ms =
            mean_square_1d(|k| s.velocity_spectrum_1d(k, c), WavenumberCutoff::Infinite).unwrap();
        assert!((ms / (SIGMA * SIGMA) - 0.981).abs() < 5e-4, "{ms}");
        let pg = mean_square_1d(
            |k| s.spanwise_gradient_spectrum_1d(k, c),
            WavenumberCutoff::Infinite,
        )
        .unwrap()
        .sqrt()
            / (K0 * SIGMA);
        assert!((pg - 6.77).abs() < 5e-3, "{pg}");
    }

    #[test]
    fn infinite_spanwise_cutoff_is_rejected_for_the_gradient() {
        assert!(spectrum()
            .spanwise_gradient_spectrum_1d(0.0, WavenumberCutoff::Infinite)
            .is_err());
        assert!(IsotropicSpectrum::new(-1.0, 0.04).is_err());
    }
}
