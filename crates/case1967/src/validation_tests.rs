//! Simulation-level tests: Monte Carlo against the exact (Lyapunov) values,
//! limits of the coupling, determinism, and the whole program.

use super::data::tests::case_data;
use super::data::{CaseData, DerivativeReading, PgLevel, VariantSet};
use super::gusts::SampleKind;
use super::program::{program_of_runs, RunCase};
use super::reference::{uncoupled_rms, ReferenceCase};
use super::response::Variable;
use super::runs::{run_extra_length, run_program, ProgramConfig};
use super::simulate::{time_history, Simulation, SimulationConfig};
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

/// Uncoupled arm: replicate mean of the mean square about equilibrium
/// against the Lyapunov variance (within 3.5 standard errors), and Case's
/// circuit variance against the high-passed variance times 1 − e^{−t/T}
/// (the circuit starts from zero), within 3.5 s.e. plus 1 %.
fn check_uncoupled_against_lyapunov(id: &str, variants: VariantSet, replicates: u32) {
    let data = case_data();
    let c = case(&data, id);
    let result = run_program(
        &data,
        std::slice::from_ref(&c),
        &config(replicates, variants),
    )
    .unwrap();
    let pairs = &result.cases[0].pairs;
    let aircraft = data.aircraft(c.aircraft).unwrap();
    let exact = uncoupled_rms(
        aircraft,
        &data.program,
        &ReferenceCase {
            scale_ft: c.scale_ft,
            condition: c.condition,
            correlation_rho: c.correlation_rho,
        },
        &variants,
    )
    .unwrap();
    let start_weight =
        1.0 - (-data.program.run_length_s.value / data.program.averaging_time_s.value).exp();
    for v in Variable::ALL {
        let ms = MeanInterval::of(
            &pairs
                .iter()
                .map(|p| p.uncoupled.rms_about_equilibrium.get(v).powi(2))
                .collect::<Vec<_>>(),
        );
        let target = exact.stationary.get(v).powi(2);
        let se = ms.sd / (ms.n as f64).sqrt();
        assert!(
            (ms.mean - target).abs() < 3.5 * se,
            "{id} {v:?}: MC {} ± {se} vs exact {target}",
            ms.mean
        );
        let circuit = MeanInterval::of(
            &pairs
                .iter()
                .map(|p| p.uncoupled.circuit_rms.get(v).powi(2))
                .collect::<Vec<_>>(),
        );
        let target = exact.about_running_mean.get(v).powi(2) * start_weight;
        let se = circuit.sd / (circuit.n as f64).sqrt();
        assert!(
            (circuit.mean - target).abs() < 3.5 * se + 0.01 * target,
            "{id} {v:?}: circuit {} ± {se} vs {target}",
            circuit.mean
        );
    }
}

#[test]
fn uncoupled_monte_carlo_rms_matches_lyapunov() {
    check_uncoupled_against_lyapunov(
        "a2_l500_nu2.00_rho0.00_clphi0.00_beta0_0.00",
        VariantSet::default(),
        24,
    );
    let table_iv = VariantSet {
        pg_level: PgLevel::TableIv,
        ..VariantSet::default()
    };
    check_uncoupled_against_lyapunov("a1_l500_nu2.76_rho0.00_clphi-0.05_beta0_0.00", table_iv, 24);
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
