//! The future-work scheme of Roberts (2012) §9.2: Dryden turbulence drives
//! the gusts, and a moving average of its intensity schedules the model
//! parametric in intensity,
//!   ẋ = A(I(t) − I_ref)·(x + E·g(t)),   g = (u_g, w_g),
//! where E·g is the gust's equivalent state perturbation (aerodynamic forces
//! depend on the air-relative state: for states (u, w, …) E has −1 at u and
//! at w; for an angle-of-attack state the w_g entry is −1/V, Δα = −w_g/V, as
//! Case's α_g = −ŵ_g). Only states whose columns of A are purely aerodynamic
//! may be perturbed (not θ, nor the kinematic q term).
//!
//! The intensity estimate is Case's Appendix D circuit applied to u_g:
//! I(t) = 100·√v(t)/V (percent, as the dissertation's I = u_rms/U), with v
//! the running variance of time constant T, started at the stationary σ_u²
//! (no start-up transient). For an exponential gust correlation (time τ = L_u/V)
//! and T ≫ τ its relative standard deviation is ≈ ½√(τ/T).
//!
//! The result is compared with a frozen-intensity run, A(Ī − I_ref) with
//! Ī = 100σ_u/V, on the same gust sample: η_i = σ_scheduled/σ_frozen, the
//! analogue of Case's coupled/uncoupled ratio. As T → ∞, I(t) → Ī and η → 1.

use super::ParametricMcError;
use mavpc_numerics::linsys::Matrix;
use mavpc_numerics::linsys::{ParametricStateSpace, Signal, Vector};
use mavpc_numerics::turbulence::{
    rk4_step_sampled, DiscreteShapingFilter, DrydenTurbulence, GustProcess, Rk4Stage,
    RunningMeanVariance,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduledConfig {
    /// In the model's units (e.g. m, m/s, s).
    pub turbulence: DrydenTurbulence,
    /// n × 2: state perturbation per unit (u_g, w_g).
    #[serde(with = "mavpc_numerics::linsys::serde_matrix")]
    pub gust_entry: Matrix,
    /// T of the intensity estimate.
    pub averaging_time: f64,
    /// Gust sample step h (the RK4 step is 2h).
    pub gust_step: f64,
    pub duration: f64,
    /// Statistics start here.
    pub burn_in: f64,
    pub seed: u64,
    /// Record every n-th RK4 step (0: no history).
    pub record_every: usize,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ScheduledHistory {
    pub time: Vec<f64>,
    pub intensity_pct: Vec<f64>,
    /// [time][state]
    pub scheduled: Vec<Vec<f64>>,
    pub frozen: Vec<Vec<f64>>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduledResult {
    pub states: Vec<Signal>,
    /// Ī = 100σ_u/V.
    pub nominal_intensity_pct: f64,
    pub intensity_mean_pct: f64,
    /// sd of I(t)/Ī after the burn-in.
    pub intensity_relative_sd: f64,
    /// ½√(τ_u/T).
    pub predicted_intensity_relative_sd: f64,
    pub rms_scheduled: Vec<f64>,
    pub rms_frozen: Vec<f64>,
    pub eta: Vec<f64>,
    pub history: ScheduledHistory,
}

/// Runs the scheduled and frozen models side by side on one Dryden sample.
pub fn scheduled_intensity_run(
    model: &ParametricStateSpace,
    config: &ScheduledConfig,
) -> Result<ScheduledResult, ParametricMcError> {
    let n = model.states.len();
    check_config(config, n)?;
    let turbulence = config.turbulence.validated()?;
    let u_filter =
        DiscreteShapingFilter::new(&turbulence.longitudinal_filter()?, config.gust_step)?;
    let w_filter = DiscreteShapingFilter::new(&turbulence.vertical_filter()?, config.gust_step)?;
    let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
    let mut u_gust = GustProcess::stationary(&u_filter, &mut rng);
    let mut w_gust = GustProcess::stationary(&w_filter, &mut rng);
    let step = 2.0 * config.gust_step;
    let mut estimator = RunningMeanVariance::new(config.averaging_time, config.gust_step)?
        .with_initial(0.0, turbulence.sigma_u.powi(2));
    let intensity = |v: f64| 100.0 * v.max(0.0).sqrt() / turbulence.airspeed;
    let nominal = intensity(turbulence.sigma_u.powi(2));
    let frozen_a = model.a_at(nominal - model.parameter_reference);

    // One gust sample: the gust vector and the intensity estimate after it.
    let mut sample = |advance: bool| -> (Vector, f64) {
        if advance {
            u_gust.advance(&mut rng);
            w_gust.advance(&mut rng);
            estimator.update(u_gust.output(0));
        }
        (
            Vector::from_vec(vec![u_gust.output(0), w_gust.output(0)]),
            intensity(estimator.variance()),
        )
    };

    let n_steps = (config.duration / step).round() as usize;
    let mut x_scheduled = Vector::zeros(n);
    let mut x_frozen = Vector::zeros(n);
    let mut statistics = SideBySideStatistics::new(n);
    let mut history = ScheduledHistory::default();
    let mut start = sample(false);
    for k in 0..n_steps {
        let middle = sample(true);
        let end = sample(true);
        let stages = [&start, &middle, &end];
        let at = |stage: Rk4Stage| match stage {
            Rk4Stage::Start => stages[0],
            Rk4Stage::Middle => stages[1],
            Rk4Stage::End => stages[2],
        };
        x_scheduled = rk4_step_sampled(&x_scheduled, step, |stage, x| {
            let (g, i) = at(stage);
            model.a_at(i - model.parameter_reference) * (x + &config.gust_entry * g)
        });
        x_frozen = rk4_step_sampled(&x_frozen, step, |stage, x| {
            let (g, _) = at(stage);
            &frozen_a * (x + &config.gust_entry * g)
        });
        let time = (k + 1) as f64 * step;
        if time > config.burn_in {
            statistics.add(&x_scheduled, &x_frozen, end.1);
        }
        if config.record_every > 0 && k % config.record_every == 0 {
            history.record(time, end.1, &x_scheduled, &x_frozen);
        }
        start = end;
    }
    Ok(statistics.finish(model, &turbulence, config.averaging_time, nominal, history))
}

/// The gust entry must be n × 2 and the times ordered.
fn check_config(config: &ScheduledConfig, n: usize) -> Result<(), ParametricMcError> {
    if config.gust_entry.shape() != (n, 2) {
        return Err(ParametricMcError::Dimension(format!(
            "gust_entry is {}×{}, expected {n}×2 for (u_g, w_g)",
            config.gust_entry.nrows(),
            config.gust_entry.ncols()
        )));
    }
    if !(config.gust_step > 0.0 && config.duration > config.burn_in && config.burn_in >= 0.0) {
        return Err(ParametricMcError::Invalid(format!(
            "expected gust_step > 0 and duration > burn_in ≥ 0, got {}, {}, {}",
            config.gust_step, config.duration, config.burn_in
        )));
    }
    Ok(())
}

/// Running sums of the scheduled and frozen states and of the intensity
/// estimate after the burn-in.
struct SideBySideStatistics {
    sum_scheduled: Vector,
    sum_frozen: Vector,
    squares_scheduled: Vector,
    squares_frozen: Vector,
    i_sum: f64,
    i_sq: f64,
    count: usize,
}

impl SideBySideStatistics {
    fn new(n: usize) -> Self {
        Self {
            sum_scheduled: Vector::zeros(n),
            sum_frozen: Vector::zeros(n),
            squares_scheduled: Vector::zeros(n),
            squares_frozen: Vector::zeros(n),
            i_sum: 0.0,
            i_sq: 0.0,
            count: 0,
        }
    }

    fn add(&mut self, scheduled: &Vector, frozen: &Vector, intensity_pct: f64) {
        self.sum_scheduled += scheduled;
        self.sum_frozen += frozen;
        self.squares_scheduled += scheduled.component_mul(scheduled);
        self.squares_frozen += frozen.component_mul(frozen);
        self.i_sum += intensity_pct;
        self.i_sq += intensity_pct * intensity_pct;
        self.count += 1;
    }

    /// The run's result: Ī = `nominal` (%), the intensity statistics against
    /// their prediction ½√(τ_u/T) for averaging time T, and η per state.
    fn finish(
        self,
        model: &ParametricStateSpace,
        turbulence: &DrydenTurbulence,
        averaging_time: f64,
        nominal: f64,
        history: ScheduledHistory,
    ) -> ScheduledResult {
        let c = self.count as f64;
        let (rms_scheduled, rms_frozen) = self.rms();
        let i_mean = self.i_sum / c;
        ScheduledResult {
            states: model.states.clone(),
            nominal_intensity_pct: nominal,
            intensity_mean_pct: i_mean,
            intensity_relative_sd: (self.i_sq / c - i_mean * i_mean).max(0.0).sqrt() / nominal,
            predicted_intensity_relative_sd: 0.5
                * (turbulence.scale_u / turbulence.airspeed / averaging_time).sqrt(),
            eta: rms_scheduled
                .iter()
                .zip(&rms_frozen)
                .map(|(s, f)| s / f)
                .collect(),
            rms_scheduled,
            rms_frozen,
            history,
        }
    }

    /// Standard deviations of the scheduled and frozen states.
    fn rms(&self) -> (Vec<f64>, Vec<f64>) {
        let c = self.count as f64;
        let sd = |sum: &Vector, sq: &Vector| -> Vec<f64> {
            (0..sum.len())
                .map(|i| (sq[i] / c - (sum[i] / c).powi(2)).max(0.0).sqrt())
                .collect()
        };
        (
            sd(&self.sum_scheduled, &self.squares_scheduled),
            sd(&self.sum_frozen, &self.squares_frozen),
        )
    }
}

impl ScheduledHistory {
    fn record(&mut self, time: f64, intensity_pct: f64, scheduled: &Vector, frozen: &Vector) {
        self.time.push(time);
        self.intensity_pct.push(intensity_pct);
        self.scheduled.push(scheduled.iter().copied().collect());
        self.frozen.push(frozen.iter().copied().collect());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_numerics::linsys::lyapunov;

    /// A synthetic two-state "aircraft": states (u, w), damping and
    /// stiffness falling with intensity (no GenMAV numbers).
    fn model() -> ParametricStateSpace {
        ParametricStateSpace {
            states: vec![Signal::new("u", "m/s"), Signal::new("w", "m/s")],
            inputs: vec![],
            parameter: Signal::new("turbulence_intensity_deviation", "%"),
            parameter_reference: 3.5,
            a: vec![
                Matrix::from_row_slice(2, 2, &[-0.3, 1.0, -4.0, -1.2]),
                Matrix::from_row_slice(2, 2, &[0.0, 0.0, 0.3, 0.15]),
            ],
            b: vec![Matrix::zeros(2, 0)],
        }
    }

    fn config(averaging_time: f64) -> ScheduledConfig {
        ScheduledConfig {
            turbulence: DrydenTurbulence {
                airspeed: 13.0,
                sigma_u: 0.455,
                sigma_v: 0.455,
                sigma_w: 0.455,
                scale_u: 13.0,
                scale_v: 6.5,
                scale_w: 6.5,
            },
            gust_entry: Matrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -1.0]),
            averaging_time,
            gust_step: 0.02,
            duration: 2000.0,
            burn_in: 20.0,
            seed: 9,
            record_every: 0,
        }
    }

    #[test]
    fn infinite_averaging_time_freezes_the_schedule() {
        let r = scheduled_intensity_run(&model(), &config(1e13)).unwrap();
        for e in &r.eta {
            assert!((e - 1.0).abs() < 1e-9, "{e}");
        }
        assert!((r.nominal_intensity_pct - 3.5).abs() < 1e-12);
        assert!(r.intensity_relative_sd < 1e-9);
    }

    #[test]
    fn intensity_estimate_scatter_and_the_frozen_rms() {
        // τ_u = L_u/V = 1 s, T = 25 s: predicted relative sd ½√(1/25) = 0.1.
        // The scatter of I(t) over 2000 s (≈ 80 windows) within 20 %.
        let r = scheduled_intensity_run(&model(), &config(25.0)).unwrap();
        assert!((r.predicted_intensity_relative_sd - 0.1).abs() < 1e-12);
        assert!(
            (r.intensity_relative_sd / 0.1 - 1.0).abs() < 0.2,
            "{}",
            r.intensity_relative_sd
        );
        assert!((r.intensity_mean_pct / r.nominal_intensity_pct - 1.0).abs() < 0.05);
        // Frozen run against the Lyapunov RMS of [model | u filter | w filter].
        let c = config(25.0);
        let m = model();
        let a0 = m.a_at(0.0);
        let (u, w) = (
            c.turbulence.longitudinal_filter().unwrap(),
            c.turbulence.vertical_filter().unwrap(),
        );
        let (nu, nw) = (u.n_states(), w.n_states());
        let n = 2 + nu + nw;
        let mut a = Matrix::zeros(n, n);
        a.view_mut((0, 0), (2, 2)).copy_from(&a0);
        let ae = &a0 * &c.gust_entry;
        a.view_mut((0, 2), (2, nu))
            .copy_from(&(ae.column(0) * u.c.row(0)));
        a.view_mut((0, 2 + nu), (2, nw))
            .copy_from(&(ae.column(1) * w.c.row(0)));
        a.view_mut((2, 2), (nu, nu)).copy_from(&u.a);
        a.view_mut((2 + nu, 2 + nu), (nw, nw)).copy_from(&w.a);
        let mut b = Matrix::zeros(n, 2);
        b.view_mut((2, 0), (nu, 1)).copy_from(&u.b);
        b.view_mut((2 + nu, 1), (nw, 1)).copy_from(&w.b);
        let p = lyapunov(&a, &(&b * b.transpose())).unwrap();
        for i in 0..2 {
            // One 2000 s run: ≈ 1000 correlation times, ±5 % is > 3 s.e.
            assert!(
                (r.rms_frozen[i] / p[(i, i)].sqrt() - 1.0).abs() < 0.05,
                "state {i}"
            );
        }
        // A finite window modulates the dynamics: η differs from 1, mildly.
        assert!(r.eta.iter().all(|e| (e - 1.0).abs() < 0.2));
        assert!(r.eta.iter().any(|e| (e - 1.0).abs() > 1e-4));
    }
}
