//! Deterministic reference values: Table IV (gust RMS values) and the exact
//! RMS of the uncoupled model — stationary and about Case's 100 s running
//! mean from the Lyapunov equation, and the expected measurements of a
//! finite run from rest from the Lyapunov differential equation.

use super::data::{AircraftData, PgLevel, ProgramData, VariantSet};
use super::gusts::{roll_gust_gain, GustFilterBank, GustScaling};
use super::model::{Eq27Model, FlightCondition};
use super::response::{ResponseSet, Variable};
use super::Case1967Error;
use mavpc_numerics::linsys::{lyapunov, van_loan, Matrix};
use serde::{Deserialize, Serialize};

/// Table IV for one aircraft and scale (Case prints L = 500 ft): the gust
/// input RMS values from the filters' Lyapunov covariances, and Case's
/// voltages [100σ].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GustInputRms {
    pub aircraft: u8,
    pub scale_ft: f64,
    pub semi_span_ft: f64,
    pub k0: f64,
    pub sqrt_k0: f64,
    pub sigma_hat: f64,
    /// σ_s²/σ̂² of the α_g filter (Case: 0.98).
    pub alpha_g_variance_ratio: f64,
    pub sigma_alpha_g: f64,
    /// In units of k0σ̂ (Case: 12.2).
    pub alpha_g_rate_rms_per_k0_sigma: f64,
    pub sigma_alpha_g_rate: f64,
    /// In units of k0σ̂ (Case: 6.94).
    pub p_g_rms_per_k0_sigma: f64,
    pub sigma_p_g_spectral: f64,
    pub sigma_p_g_table_iv: f64,
    pub volts_alpha_g: f64,
    pub volts_alpha_g_rate: f64,
    pub volts_p_g_spectral: f64,
    pub volts_p_g_table_iv: f64,
}

/// Table IV values for `aircraft` at `scale_ft`.
pub fn table_4(
    aircraft: &AircraftData,
    program: &ProgramData,
    scale_ft: f64,
) -> Result<GustInputRms, Case1967Error> {
    let k0 = aircraft.break_frequency_k0(scale_ft);
    let bank = GustFilterBank::new(k0, 1.0)?;
    let angle = bank.angle.output_rms()?;
    let roll = bank.roll.output_rms()?[0];
    let sigma_hat = program.gust_intensity_fps.value / aircraft.airspeed_fps.value;
    let level = |l| roll_gust_gain(l, k0, sigma_hat) * roll;
    let (spectral, table_iv) = (level(PgLevel::Spectral), level(PgLevel::TableIv));
    Ok(GustInputRms {
        aircraft: aircraft.id,
        scale_ft,
        semi_span_ft: aircraft.semi_span_ft.value,
        k0,
        sqrt_k0: k0.sqrt(),
        sigma_hat,
        alpha_g_variance_ratio: angle[0].powi(2),
        sigma_alpha_g: sigma_hat * angle[0],
        alpha_g_rate_rms_per_k0_sigma: angle[1] / k0,
        sigma_alpha_g_rate: sigma_hat * angle[1],
        p_g_rms_per_k0_sigma: roll / k0,
        sigma_p_g_spectral: spectral,
        sigma_p_g_table_iv: table_iv,
        volts_alpha_g: 100.0 * sigma_hat * angle[0],
        volts_alpha_g_rate: 100.0 * sigma_hat * angle[1],
        volts_p_g_spectral: 100.0 * spectral,
        volts_p_g_table_iv: 100.0 * table_iv,
    })
}

/// Exact RMS of the uncoupled response (κ = 0, linear): stationary, and
/// about the running mean (the variance after the high-pass Ts/(1 + Ts) that
/// Case's circuit measures).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UncoupledRms {
    pub stationary: ResponseSet<f64>,
    pub about_running_mean: ResponseSet<f64>,
}

/// One case setting for the reference computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceCase {
    pub scale_ft: f64,
    pub condition: FlightCondition,
    pub correlation_rho: f64,
}

/// The window of one simulated run: its length and the burn-in after which
/// the plain statistics start (both in seconds of real time).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunWindow {
    pub duration_s: f64,
    pub burn_in_s: f64,
}

/// Exact expected measurements of one finite uncoupled run that starts, as
/// the simulation does, with the aircraft at rest, the gust filters
/// stationary and Case's circuits at zero.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FiniteRunRms {
    /// √ of the expected mean square of x − x_eq over (burn-in, end]: what
    /// the Monte Carlo's `rms_about_equilibrium` estimates.
    pub after_burn_in: ResponseSet<f64>,
    /// √ of the expected circuit variance at the end of the run: what the
    /// Monte Carlo's `circuit_rms` estimates.
    pub circuit_at_end: ResponseSet<f64>,
}

/// The uncoupled aircraft with its gust filters and a running mean per
/// recorded variable, as one linear system ż = A z + B n driven by the unit
/// white noises (n4, n5, n3): state [aircraft (6) | α_g filter | β_g filter |
/// p̂_g filter | running means (5)], time in airseconds.
struct AugmentedUncoupled {
    a: Matrix,
    /// B W Bᵀ, with E[n4 n5] = ρ (the correlator).
    noise: Matrix,
    /// First and one-past-last index of the filter states.
    filters: (usize, usize),
    /// Index of the first running-mean state.
    running_means: usize,
    averaging_time_asec: f64,
    time_unit_s: f64,
}

impl AugmentedUncoupled {
    fn new(
        aircraft: &AircraftData,
        program: &ProgramData,
        case: &ReferenceCase,
        variants: &VariantSet,
    ) -> Result<Self, Case1967Error> {
        let model = Eq27Model::new(aircraft, &case.condition, variants)?;
        let lin = model.uncoupled_linear();
        let bank = GustFilterBank::new(aircraft.break_frequency_k0(case.scale_ft), 1.0)?;
        let scaling = GustScaling::new(
            aircraft,
            program,
            case.scale_ft,
            case.correlation_rho,
            variants.pg_level,
        )?;
        let time_unit_s = variants.time_unit_s(aircraft);
        let (na, nr) = (bank.angle.n_states(), bank.roll.n_states());
        let (o_a, o_b, o_p) = (6, 6 + na, 6 + 2 * na);
        let o_m = o_p + nr;
        let n = o_m + Variable::ALL.len();
        let averaging_time_asec = program.averaging_time_s.value / time_unit_s;
        let mut a = Matrix::zeros(n, n);
        a.view_mut((0, 0), (6, 6)).copy_from(&lin.a);
        // Gust inputs g = (α_g, α̇_g, β_g, p̂_g) as outputs of the filter states.
        let (c_y, c_dy) = (bank.angle.c.row(0), bank.angle.c.row(1));
        let gust_maps = [
            (0, o_a, c_y * scaling.sigma_hat),
            (1, o_a, c_dy * scaling.sigma_hat),
            (2, o_b, c_y * scaling.sigma_hat),
            (3, o_p, bank.roll.c.row(0) * scaling.roll_gain),
        ];
        for (input, offset, row) in &gust_maps {
            let block = lin.g.column(*input) * row;
            let mut target = a.view_mut((0, *offset), (6, row.ncols()));
            target += block;
        }
        a.view_mut((o_a, o_a), (na, na)).copy_from(&bank.angle.a);
        a.view_mut((o_b, o_b), (na, na)).copy_from(&bank.angle.a);
        a.view_mut((o_p, o_p), (nr, nr)).copy_from(&bank.roll.a);
        // Running mean x̄' = (x − x̄)/T for each recorded variable.
        for (i, v) in Variable::ALL.iter().enumerate() {
            a[(o_m + i, v.state_index())] = 1.0 / averaging_time_asec;
            a[(o_m + i, o_m + i)] = -1.0 / averaging_time_asec;
        }
        let mut b = Matrix::zeros(n, 3);
        b.view_mut((o_a, 0), (na, 1)).copy_from(&bank.angle.b);
        b.view_mut((o_b, 1), (na, 1)).copy_from(&bank.angle.b);
        b.view_mut((o_p, 2), (nr, 1)).copy_from(&bank.roll.b);
        let rho = case.correlation_rho;
        let w = Matrix::from_row_slice(3, 3, &[1.0, rho, 0.0, rho, 1.0, 0.0, 0.0, 0.0, 1.0]);
        Ok(Self {
            a,
            noise: &b * w * b.transpose(),
            filters: (o_a, o_m),
            running_means: o_m,
            averaging_time_asec,
            time_unit_s,
        })
    }

    /// The stationary covariance (Lyapunov).
    fn stationary(&self) -> Result<Matrix, Case1967Error> {
        lyapunov(&self.a, &self.noise).map_err(Case1967Error::Numerical)
    }

    /// The covariance at the start of a run: aircraft at rest and running
    /// means at zero, the gust filters in their stationary state (the unit
    /// gust generator draws its first state from the stationary law).
    fn run_start(&self, stationary: &Matrix) -> Matrix {
        let (lo, hi) = self.filters;
        let mut p0 = Matrix::zeros(stationary.nrows(), stationary.ncols());
        p0.view_mut((lo, lo), (hi - lo, hi - lo))
            .copy_from(&stationary.view((lo, lo), (hi - lo, hi - lo)));
        p0
    }

    /// E[x²] of variable `v`.
    fn mean_square(p: &Matrix, v: Variable) -> f64 {
        p[(v.state_index(), v.state_index())]
    }

    /// E[(x − x̄)²] of variable `v`, x̄ its running mean.
    fn about_running_mean(&self, p: &Matrix, v: Variable) -> f64 {
        let (x, m) = (v.state_index(), self.running_means + v.position());
        p[(x, x)] - 2.0 * p[(x, m)] + p[(m, m)]
    }
}

/// Stationary covariance of the [`AugmentedUncoupled`] system, solved by
/// Lyapunov. α is included: its stationary RMS is Fig 13's σ_α.
pub fn uncoupled_rms(
    aircraft: &AircraftData,
    program: &ProgramData,
    case: &ReferenceCase,
    variants: &VariantSet,
) -> Result<UncoupledRms, Case1967Error> {
    let system = AugmentedUncoupled::new(aircraft, program, case, variants)?;
    let p = system.stationary()?;
    Ok(UncoupledRms {
        stationary: ResponseSet::from_fn(|v| {
            AugmentedUncoupled::mean_square(&p, v).max(0.0).sqrt()
        }),
        about_running_mean: ResponseSet::from_fn(|v| {
            system.about_running_mean(&p, v).max(0.0).sqrt()
        }),
    })
}

/// Largest covariance step of [`finite_run_rms`] (airseconds): the fastest
/// uncoupled dynamics are ≈ 0.4 rad/asec, so Simpson's rule on this grid is
/// exact to far below the Monte Carlo intervals.
const COVARIANCE_STEP_ASEC: f64 = 0.25;

/// Exact expected measurements of a finite uncoupled run from the
/// simulation's initial state: the covariance P(t) of the
/// [`AugmentedUncoupled`] system from [`AugmentedUncoupled::run_start`] by the
/// Lyapunov differential equation Ṗ = AP + PAᵀ + BWBᵀ, stepped exactly
/// (Van Loan), then
/// - the mean square after the burn-in: (1/(t_e − t_b)) ∫_{t_b}^{t_e} E[x²] dt;
/// - Case's circuit at the end, v' = ((x − x̄)² − v)/T from v(0) = 0:
///   E[v(t_e)] = (1/T) ∫_0^{t_e} e^{−(t_e − s)/T} E[(x − x̄)²](s) ds,
///
/// both by Simpson's rule on the covariance grid. The Monte Carlo updates
/// its circuit once per RK4 step with weight 1 − e^{−Δt/T}; the continuous
/// circuit differs from it by O(Δt/T) ≈ 1e-4, negligible.
pub fn finite_run_rms(
    aircraft: &AircraftData,
    program: &ProgramData,
    case: &ReferenceCase,
    variants: &VariantSet,
    window: &RunWindow,
) -> Result<FiniteRunRms, Case1967Error> {
    if !(window.burn_in_s >= 0.0 && window.duration_s > window.burn_in_s) {
        return Err(Case1967Error::Numerical(format!(
            "run window: expected 0 ≤ burn-in < duration, got burn-in {} s, duration {} s",
            window.burn_in_s, window.duration_s
        )));
    }
    let system = AugmentedUncoupled::new(aircraft, program, case, variants)?;
    let p0 = system.run_start(&system.stationary()?);
    let (t_b, t_e) = (
        window.burn_in_s / system.time_unit_s,
        window.duration_s / system.time_unit_s,
    );
    let burn_in = covariance_path(&system.a, &system.noise, p0, t_b)?;
    let start = burn_in.p[burn_in.p.len() - 1].clone();
    let run = covariance_path(&system.a, &system.noise, start, t_e - t_b)?;
    let tau = system.averaging_time_asec;
    let circuit = |v: Variable| {
        let weighted = |path: &CovariancePath, offset: f64| {
            simpson(
                path.step,
                |k| {
                    let s = offset + k as f64 * path.step;
                    (-(t_e - s) / tau).exp() * system.about_running_mean(&path.p[k], v)
                },
                path.p.len(),
            )
        };
        (weighted(&burn_in, 0.0) + weighted(&run, t_b)) / tau
    };
    Ok(FiniteRunRms {
        after_burn_in: ResponseSet::from_fn(|v| {
            let integral = simpson(
                run.step,
                |k| AugmentedUncoupled::mean_square(&run.p[k], v),
                run.p.len(),
            );
            (integral / (t_e - t_b)).max(0.0).sqrt()
        }),
        circuit_at_end: ResponseSet::from_fn(|v| circuit(v).max(0.0).sqrt()),
    })
}

/// The covariance at equally spaced times 0, step, …, an even number of
/// steps spanning a duration.
struct CovariancePath {
    step: f64,
    p: Vec<Matrix>,
}

/// P(t) of ż = A z + noise of intensity `noise` from P(0) = `p0` over
/// `duration` (airseconds): an even number of steps of at most
/// [`COVARIANCE_STEP_ASEC`], each exact, P ← Φ P Φᵀ + Q_d (Van Loan).
fn covariance_path(
    a: &Matrix,
    noise: &Matrix,
    p0: Matrix,
    duration: f64,
) -> Result<CovariancePath, Case1967Error> {
    let steps = 2 * (duration / (2.0 * COVARIANCE_STEP_ASEC)).ceil().max(1.0) as usize;
    let step = duration / steps as f64;
    let (phi, qd) = van_loan(a, noise, step);
    let mut p = Vec::with_capacity(steps + 1);
    p.push(p0);
    for k in 0..steps {
        let next = &phi * &p[k] * phi.transpose() + &qd;
        if next.iter().any(|x| !x.is_finite()) {
            return Err(Case1967Error::Numerical(
                "finite-run covariance: non-finite value (unstable uncoupled model?)".into(),
            ));
        }
        p.push(next);
    }
    Ok(CovariancePath { step, p })
}

/// Simpson's rule ∫ f over `points` (odd) equally spaced samples f(k), step `h`.
fn simpson(h: f64, f: impl Fn(usize) -> f64, points: usize) -> f64 {
    let n = points - 1;
    let inner: f64 = (1..n)
        .map(|k| if k % 2 == 1 { 4.0 } else { 2.0 } * f(k))
        .sum();
    h / 3.0 * (f(0) + inner + f(n))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::tests::case_data;

    #[test]
    fn table_4_against_the_report() {
        // Printed: √k0m 0.361 / 0.274, σ_αg 0.04, σ_α̇g 0.0634 / 0.0366,
        // σ_pg 0.100 / 0.076 (the Table IV level), volts 4.00, 6.34 / 3.66 (OCR 3.60),
        // 10.0 / 7.60. Model values to the printed rounding (1.5 units for
        // the derivative, whose 12.17 Case rounds to 12.2).
        let data = case_data();
        let expected = [
            (1, 0.361, 0.0634, 0.100, 6.34, 10.0),
            (2, 0.274, 0.0366, 0.076, 3.66, 7.60),
        ];
        for (id, sqrt_k0, rate, pg, volts_rate, volts_pg) in expected {
            let t = table_4(data.aircraft(id).unwrap(), &data.program, 500.0).unwrap();
            assert!((t.sqrt_k0 - sqrt_k0).abs() < 5e-4);
            assert!((t.sigma_alpha_g - 0.04).abs() < 5e-4, "{}", t.sigma_alpha_g);
            assert!(
                (t.sigma_alpha_g_rate - rate).abs() < 1.5e-4,
                "{}",
                t.sigma_alpha_g_rate
            );
            assert!(
                (t.sigma_p_g_table_iv - pg).abs() < 5e-4,
                "{}",
                t.sigma_p_g_table_iv
            );
            assert!((t.volts_alpha_g_rate - volts_rate).abs() < 0.015);
            assert!((t.volts_p_g_table_iv - volts_pg).abs() < 0.05);
            // The spectral level (note §3.7): 6.92 k0σ̂ = 0.0360 / 0.0208.
            assert!((t.p_g_rms_per_k0_sigma - 6.924).abs() < 1e-3);
        }
    }

    fn check(
        aircraft: u8,
        scale_ft: f64,
        clphi: f64,
        pg_level: PgLevel,
        expected: [(f64, f64); 4],
    ) {
        // Note §5.7 (model units, 4 significant figures): σ_β, σ_φ, σ_p̂, σ_r̂,
        // stationary / about the 100 s running mean.
        let data = case_data();
        let variants = VariantSet {
            pg_level,
            ..VariantSet::default()
        };
        let case = ReferenceCase {
            scale_ft,
            condition: FlightCondition {
                frequency_ratio_nu: 2.0,
                roll_stiffness_clphi: clphi,
                equilibrium_sideslip_rad: 0.0,
            },
            correlation_rho: 0.0,
        };
        let r = uncoupled_rms(
            data.aircraft(aircraft).unwrap(),
            &data.program,
            &case,
            &variants,
        )
        .unwrap();
        let vars = [
            Variable::Beta,
            Variable::Phi,
            Variable::RollRate,
            Variable::YawRate,
        ];
        for (v, (stationary, about_mean)) in vars.iter().zip(expected) {
            let (s, m) = (*r.stationary.get(*v), *r.about_running_mean.get(*v));
            assert!(
                (s / stationary - 1.0).abs() < 1e-3,
                "A{aircraft} L{scale_ft} {v:?}: {s} vs {stationary}"
            );
            assert!(
                (m / about_mean - 1.0).abs() < 1e-3,
                "A{aircraft} L{scale_ft} {v:?}: {m} vs {about_mean}"
            );
        }
    }

    #[test]
    fn uncoupled_lyapunov_rms_against_the_note() {
        check(
            1,
            500.0,
            0.0,
            PgLevel::Spectral,
            [
                (0.1024, 0.09274),
                (0.8497, 0.4353),
                (0.02043, 0.02040),
                (0.02738, 0.01630),
            ],
        );
        check(
            1,
            2000.0,
            -0.05,
            PgLevel::Spectral,
            [
                (0.05079, 0.05015),
                (0.05362, 0.05307),
                (0.007990, 0.007988),
                (0.004408, 0.004400),
            ],
        );
        check(
            2,
            500.0,
            0.0,
            PgLevel::Spectral,
            [
                (0.07786, 0.07773),
                (0.2463, 0.2428),
                (0.03499, 0.03499),
                (0.01017, 0.01014),
            ],
        );
        check(
            2,
            1000.0,
            -0.05,
            PgLevel::Spectral,
            [
                (0.04146, 0.04101),
                (0.09375, 0.09353),
                (0.01652, 0.01652),
                (0.004250, 0.004247),
            ],
        );
        check(
            1,
            1000.0,
            0.0,
            PgLevel::TableIv,
            [
                (0.2028, 0.1586),
                (2.440, 1.190),
                (0.04312, 0.04301),
                (0.07510, 0.03897),
            ],
        );
        check(
            2,
            2000.0,
            0.0,
            PgLevel::TableIv,
            [
                (0.06163, 0.06084),
                (0.4242, 0.3948),
                (0.02474, 0.02473),
                (0.009527, 0.009143),
            ],
        );
    }

    #[test]
    fn covariance_path_and_simpson_against_the_first_order_closed_form() {
        // ẋ = −a x + w, intensity q, from P(0) = 0: P(t) = q(1 − e^{−2at})/(2a),
        // whose mean over [t_b, t_e] has a closed form.
        let (a, q, t_b, t_e) = (0.05, 0.3, 40.0, 130.0);
        let am = Matrix::from_element(1, 1, -a);
        let qm = Matrix::from_element(1, 1, q);
        let burn = covariance_path(&am, &qm, Matrix::zeros(1, 1), t_b).unwrap();
        let run = covariance_path(&am, &qm, burn.p[burn.p.len() - 1].clone(), t_e - t_b).unwrap();
        let mean = simpson(run.step, |k| run.p[k][(0, 0)], run.p.len()) / (t_e - t_b);
        let exact = q / (2.0 * a)
            * (1.0 - ((-2.0 * a * t_b).exp() - (-2.0 * a * t_e).exp()) / (2.0 * a * (t_e - t_b)));
        assert!((mean / exact - 1.0).abs() < 1e-10, "{mean} vs {exact}");
    }

    #[test]
    fn finite_run_tends_to_the_stationary_values_for_long_runs() {
        // Aircraft 2's slowest mode is ≈ 15 s: a 20 000 s run after a
        // 2 000 s burn-in is stationary to < 0.1 %, its circuit too; Aircraft
        // 1's 400 s run from rest is not (its spiral mode is ≈ 360 s).
        let data = case_data();
        let case = ReferenceCase {
            scale_ft: 500.0,
            condition: FlightCondition {
                frequency_ratio_nu: 2.0,
                roll_stiffness_clphi: 0.0,
                equilibrium_sideslip_rad: 0.0,
            },
            correlation_rho: 0.0,
        };
        let variants = VariantSet::default();
        let long = RunWindow {
            duration_s: 20_000.0,
            burn_in_s: 2_000.0,
        };
        let a2 = data.aircraft(2).unwrap();
        let exact = uncoupled_rms(a2, &data.program, &case, &variants).unwrap();
        let finite = finite_run_rms(a2, &data.program, &case, &variants, &long).unwrap();
        for v in Variable::ALL {
            let (s, f) = (exact.stationary.get(v), finite.after_burn_in.get(v));
            assert!((f / s - 1.0).abs() < 1e-3, "{v:?}: {f} vs {s}");
            let (s, f) = (
                exact.about_running_mean.get(v),
                finite.circuit_at_end.get(v),
            );
            assert!((f / s - 1.0).abs() < 1e-3, "{v:?}: circuit {f} vs {s}");
        }
        let a1 = data.aircraft(1).unwrap();
        let window = RunWindow {
            duration_s: data.program.run_length_s.value,
            burn_in_s: 100.0,
        };
        let exact = uncoupled_rms(a1, &data.program, &case, &variants).unwrap();
        let finite = finite_run_rms(a1, &data.program, &case, &variants, &window).unwrap();
        assert!(finite.after_burn_in.phi < 0.95 * exact.stationary.phi);
        let bad = RunWindow {
            duration_s: 10.0,
            burn_in_s: 20.0,
        };
        assert!(finite_run_rms(a1, &data.program, &case, &variants, &bad).is_err());
    }

    #[test]
    fn short_period_alpha_rms_against_the_note() {
        // Note §5.7, σ_α stationary (rad).
        let data = case_data();
        let expected = [
            (
                1,
                500.0,
                [(1.73, 0.02608), (2.00, 0.02880), (2.76, 0.03452)].as_slice(),
            ),
            (
                1,
                2000.0,
                [(1.73, 0.03500), (2.00, 0.03641), (2.76, 0.03870)].as_slice(),
            ),
            (
                2,
                500.0,
                [
                    (0.74, 0.03090),
                    (1.0, 0.03639),
                    (1.5, 0.04277),
                    (2.0, 0.04599),
                ]
                .as_slice(),
            ),
            (
                2,
                1000.0,
                [
                    (0.74, 0.03537),
                    (1.0, 0.03909),
                    (1.5, 0.04250),
                    (2.0, 0.04393),
                ]
                .as_slice(),
            ),
        ];
        for (id, scale_ft, rows) in expected {
            for &(nu, sigma) in rows {
                let case = ReferenceCase {
                    scale_ft,
                    condition: FlightCondition {
                        frequency_ratio_nu: nu,
                        roll_stiffness_clphi: 0.0,
                        equilibrium_sideslip_rad: 0.0,
                    },
                    correlation_rho: 0.0,
                };
                let r = uncoupled_rms(
                    data.aircraft(id).unwrap(),
                    &data.program,
                    &case,
                    &VariantSet::default(),
                )
                .unwrap();
                assert!(
                    (r.stationary.alpha / sigma - 1.0).abs() < 1e-3,
                    "A{id} L{scale_ft} ν{nu}: {}",
                    r.stationary.alpha
                );
            }
        }
    }
}
