//! Simulation-level tests: Monte Carlo against the exact (Lyapunov) values,
//! limits of the coupling, determinism, and the whole program.

use super::data::tests::case_data;
use super::data::{CaseData, DerivativeReading, PgLevel, VariantSet};
use super::gusts::SampleKind;
use super::program::{program_of_runs, RunCase};
use super::reference::{finite_run_rms, uncoupled_rms, ReferenceCase, RunWindow};
use super::response::{ResponseSet, Variable};
use super::runs::{run_extra_length, run_program, ProgramConfig};
use super::simulate::{time_history, ArmOutcome, Simulation, SimulationConfig};
use mavpc_numerics::statistics::MeanInterval;

fn case(data: &CaseData, id: &str) -> RunCase {
    let p = program_of_runs(data);
    p.cases.into_iter().find(|c| c.id == id).unwrap()
}

fn config(replicates: u32, variants: VariantSet) -> ProgramConfig {
    ProgramConfig {
        replicates,
        base_seed: 1967,
        variants,
        simulation: SimulationConfig::default(),
    }
}

/// Uncoupled arm against the exact expectation of the same finite run from
/// the same initial state (aircraft at rest, filters stationary, circuits at
/// zero): the replicate mean of the mean square about equilibrium after the
/// burn-in, and of Case's circuit variance at the end, each within 3.5
/// standard errors. Returns, per variable, the stationary (Lyapunov) mean
/// square's distance from the Monte Carlo mean in standard errors.
fn check_uncoupled_against_finite_run(
    id: &str,
    variants: VariantSet,
    replicates: u32,
) -> Vec<(Variable, f64)> {
    let data = case_data();
    let c = case(&data, id);
    let config = config(replicates, variants);
    let result = run_program(&data, std::slice::from_ref(&c), &config).unwrap();
    let pairs = &result.cases[0].pairs;
    let aircraft = data.aircraft(c.aircraft).unwrap();
    let reference = ReferenceCase {
        scale_ft: c.scale_ft,
        condition: c.condition,
        correlation_rho: c.correlation_rho,
    };
    let window = RunWindow {
        duration_s: data.program.run_length_s.value,
        burn_in_s: config.simulation.burn_in_s,
    };
    let exact = finite_run_rms(aircraft, &data.program, &reference, &variants, &window).unwrap();
    let stationary = uncoupled_rms(aircraft, &data.program, &reference, &variants).unwrap();
    let mean_square = |rms: fn(&ArmOutcome) -> &ResponseSet<f64>, v: Variable| {
        let ms = MeanInterval::of(
            &pairs
                .iter()
                .map(|p| rms(&p.uncoupled).get(v).powi(2))
                .collect::<Vec<_>>(),
        );
        (ms.mean, ms.sd / (ms.n as f64).sqrt())
    };
    Variable::ALL
        .iter()
        .map(|&v| {
            let (ms, se) = mean_square(|a| &a.rms_about_equilibrium, v);
            let target = exact.after_burn_in.get(v).powi(2);
            assert!(
                (ms - target).abs() < 3.5 * se,
                "{id} {v:?}: MC {ms} ± {se} vs exact finite run {target}"
            );
            let (circuit, se_c) = mean_square(|a| &a.circuit_rms, v);
            let target_c = exact.circuit_at_end.get(v).powi(2);
            assert!(
                (circuit - target_c).abs() < 3.5 * se_c,
                "{id} {v:?}: circuit {circuit} ± {se_c} vs exact finite run {target_c}"
            );
            (v, (stationary.stationary.get(v).powi(2) - ms).abs() / se)
        })
        .collect()
}

#[test]
fn uncoupled_monte_carlo_matches_the_exact_finite_run() {
    // Both aircraft at both shorter scales, and the Table IV level with
    // roll stiffness.
    for id in [
        "a1_l500_nu2.00_rho0.00_clphi0.00_beta0_0.00",
        "a1_l1000_nu2.00_rho0.00_clphi0.00_beta0_0.00",
        "a2_l500_nu2.00_rho0.00_clphi0.00_beta0_0.00",
        "a2_l1000_nu2.00_rho0.00_clphi0.00_beta0_0.00",
    ] {
        let distance = check_uncoupled_against_finite_run(id, VariantSet::default(), 96);
        if id.starts_with("a1_l1000") {
            // The stationary value is not what a 400 s run from rest
            // measures: Aircraft 1's spiral mode (≈ 360 s) has not settled.
            let phi = distance.iter().find(|(v, _)| *v == Variable::Phi).unwrap();
            assert!(phi.1 > 3.5, "{id}: stationary φ only {} s.e. away", phi.1);
        }
    }
    let table_iv = VariantSet {
        pg_level: PgLevel::TableIv,
        ..VariantSet::default()
    };
    check_uncoupled_against_finite_run(
        "a1_l500_nu2.76_rho0.00_clphi-0.05_beta0_0.00",
        table_iv,
        24,
    );
}

#[test]
fn eta_is_exactly_one_without_coupling() {
    let data = case_data();
    let cases = [
        case(&data, "a2_l500_nu2.00_rho0.00_clphi0.00_beta0_0.10"),
        case(&data, "a2_l500_nu2.00_rho0.50_clphi0.00_beta0_0.00"),
    ];
    let mut cfg = config(1, VariantSet::default());
    cfg.simulation.coupled_kappa = 0.0;
    let result = run_program(&data, &cases, &cfg).unwrap();
    for c in &result.cases {
        let p = &c.pairs[0];
        assert_eq!(
            p.coupled.circuit_rms, p.uncoupled.circuit_rms,
            "{}",
            c.case.id
        );
        assert_eq!(p.coupled.stationary_rms, p.uncoupled.stationary_rms);
        assert_eq!(c.summary.eta_circuit.beta.per_pair.mean, 1.0);
    }
}

#[test]
fn eta_tends_to_one_with_the_cross_derivatives() {
    // Scaling every cross-coupling derivative by κ: the expected variance
    // change is O(κ²) (the first-order correlation of the bilinear response
    // with the linear one is a third moment of Gaussian gusts), but a finite
    // sample keeps a zero-mean O(κ) part, so only a decrease at least
    // linear in κ is asserted.
    let data = case_data();
    let cases = [case(&data, "a2_l500_nu2.00_rho0.00_clphi0.00_beta0_0.00")];
    let excess = |kappa: f64| {
        let mut cfg = config(4, VariantSet::default());
        cfg.simulation.coupled_kappa = kappa;
        let r = run_program(&data, &cases, &cfg).unwrap();
        Variable::LATERAL_ETA
            .iter()
            .map(|v| (r.cases[0].summary.eta_stationary.get(*v).pooled - 1.0).abs())
            .fold(0.0, f64::max)
    };
    let (full, quarter, small) = (excess(1.0), excess(0.25), excess(0.05));
    assert!(full > 0.02, "{full}");
    assert!(quarter < 0.3 * full, "{quarter} vs {full}");
    assert!(
        small < 0.1 * full && small < quarter,
        "{small} vs {quarter}, {full}"
    );
}

#[test]
fn same_seed_same_eta_whatever_the_thread_count() {
    let data = case_data();
    let p = program_of_runs(&data);
    let cases: Vec<RunCase> = p
        .cases
        .into_iter()
        .filter(|c| c.scale_ft == 2000.0)
        .collect();
    let cfg = config(3, VariantSet::default());
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run_program(&data, &cases, &cfg).unwrap())
    };
    let one = run(1);
    assert_eq!(one, run(2));
    let other = run_program(
        &data,
        &cases,
        &ProgramConfig {
            base_seed: 1968,
            ..cfg
        },
    )
    .unwrap();
    assert_ne!(
        one.cases[0].summary.eta_circuit.beta,
        other.cases[0].summary.eta_circuit.beta
    );
}

#[test]
fn no_divergence_in_the_whole_program_and_the_extra_length_run() {
    // One replicate of every case for three variant sets, and the one-hour run.
    let data = case_data();
    let program = program_of_runs(&data);
    for variants in [
        VariantSet::default(),
        VariantSet {
            pg_level: PgLevel::TableIv,
            ..VariantSet::default()
        },
        VariantSet {
            clar_reading: DerivativeReading::AsPrinted,
            ..VariantSet::default()
        },
    ] {
        let r = run_program(&data, &program.cases, &config(1, variants)).unwrap();
        for c in &r.cases {
            assert_eq!(
                c.summary.n_diverged_coupled + c.summary.n_diverged_uncoupled,
                0,
                "{} {}",
                variants.label(),
                c.case.id
            );
        }
    }
    let long = run_extra_length(
        &data,
        &program.extra_length[0],
        &config(1, VariantSet::default()),
        150.0,
    )
    .unwrap();
    assert!(long.pair.coupled.divergence.is_none());
    assert!((long.pair.duration_s - 3600.0).abs() < 0.1);
    // (3600 − 100 s burn-in)/150 s = 23 whole batches.
    assert_eq!(long.pair.coupled.batch_rms.len(), 23);
    assert!(long.batch_eta.beta.mean > 0.9 && long.batch_eta.beta.mean < 1.3);
}

#[test]
fn time_history_is_the_program_sample() {
    let data = case_data();
    let c = case(&data, "a2_l1000_nu1.50_rho0.00_clphi0.00_beta0_0.00");
    let simulation = Simulation {
        data: &data,
        variants: VariantSet::default(),
        config: SimulationConfig::default(),
        base_seed: 1967,
    };
    let duration = 20.0;
    let h = time_history(&simulation, &c, 2, duration, 1).unwrap();
    let pair = simulation
        .run_sample(&[&c], SampleKind::Replicate, 2, duration, None)
        .unwrap()
        .pairs
        .remove(0);
    let steps =
        (duration / 0.168 / (2.0 * SimulationConfig::default().gust_step_asec(37.5 / 1000.0)))
            .round() as usize;
    assert_eq!(h.time_s.len(), steps);
    assert_eq!(h.coupled.response.beta.len(), steps);
    assert_eq!(h.alpha_g.len(), steps);
    // The last record is the last step: its circuit variance is the pair's.
    assert_eq!(
        h.coupled.running_variance.phi[steps - 1].sqrt(),
        pair.coupled.circuit_rms.phi
    );
    assert_eq!(
        h.uncoupled.running_mean.beta[steps - 1],
        pair.uncoupled.circuit_mean.beta
    );
    assert_eq!(h.uncoupled.response.alpha, h.coupled.response.alpha);
    assert!(h
        .coupled
        .response
        .beta
        .iter()
        .zip(&h.uncoupled.response.beta)
        .any(|(a, b)| a != b));
}
