//! Tests of the probability module against closed forms, independent
//! quadrature and seeded Monte Carlo.

use super::*;
use crate::control::{DiscreteSimulation, InputSignal, TimeGrid};
use crate::linsys::{Matrix, Signal, StateSpace, Vector};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// Composite midpoint rule, as an independent check on the closed forms.
fn midpoint(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    (0..n).map(|i| f(a + (i as f64 + 0.5) * h)).sum::<f64>() * h
}

#[test]
fn truncated_moments_match_quadrature() {
    let (m, s, lo, hi) = (1.3, 0.7, 0.2, 2.9);
    let t = normal_interval_moments(m, s, lo, hi, 6);
    for (k, tk) in t.iter().enumerate() {
        let q = midpoint(
            |y| y.powi(k as i32) * std_normal_pdf((y - m) / s) / s,
            lo,
            hi,
            200_000,
        );
        assert!(
            (tk - q).abs() < 1e-9 * q.abs().max(1e-3),
            "k = {k}: {tk} vs {q}"
        );
    }
    let tn = truncated_normal(m, s, f64::NEG_INFINITY, f64::INFINITY, 4).unwrap();
    assert!((tn.probability - 1.0).abs() < 1e-15);
    assert!((tn.mean - m).abs() < 1e-14 && (tn.variance - s * s).abs() < 1e-14);
    assert!(
        (tn.raw_moments[4] - (m.powi(4) + 6.0 * m * m * s * s + 3.0 * s.powi(4))).abs() < 1e-12
    );
}

#[test]
fn quadrature_rules_are_exact_to_their_degree() {
    let (x, w) = gauss_legendre(8);
    for k in 0..16 {
        let exact = if k % 2 == 0 {
            2.0 / (k as f64 + 1.0)
        } else {
            0.0
        };
        let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k)).sum();
        assert!((q - exact).abs() < 1e-14, "GL degree {k}");
    }
    let (x, w) = gauss_hermite(6);
    let moments = [
        1.0, 0.0, 1.0, 0.0, 3.0, 0.0, 15.0, 0.0, 105.0, 0.0, 945.0, 0.0,
    ];
    for (k, exact) in moments.iter().enumerate() {
        let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k as i32)).sum();
        let size: f64 = x
            .iter()
            .zip(&w)
            .map(|(x, w)| w * x.abs().powi(k as i32))
            .sum();
        assert!((q - exact).abs() < 1e-13 * size, "GH degree {k}");
    }
}

#[test]
fn bivariate_box_against_closed_forms() {
    // Orthant: P(Z1 > 0, Z2 > 0) = 1/4 + asin(ρ)/(2π),
    // E[Z1 1{Z1 > 0, Z2 > 0}] = (1 + ρ)/(2√(2π)).
    // ρ = 1 (τ = 0: Z2 a function of Z1) is the degenerate case of a
    // single-germ PC state.
    for rho in [-0.9, 0.0, 0.3, 0.99, 0.99999, 1.0] {
        let t = bivariate_box_moments(
            [0.0, 0.0],
            [[1.0, rho], [rho, 1.0]],
            [0.0, 0.0],
            [f64::INFINITY; 2],
            2,
        );
        let p = 0.25 + rho.asin() / (2.0 * std::f64::consts::PI);
        assert!((t[0][0] - p).abs() < 1e-11, "ρ = {rho}: {} vs {p}", t[0][0]);
        let m1 = (1.0 + rho) / (2.0 * (2.0 * std::f64::consts::PI).sqrt());
        assert!((t[1][0] - m1).abs() < 1e-11, "ρ = {rho}");
    }
    // Independence: the table factorizes into 1-D tables.
    let t = bivariate_box_moments(
        [0.5, -1.0],
        [[2.0, 0.0], [0.0, 0.5]],
        [-1.0, -1.5],
        [1.5, 0.0],
        4,
    );
    let a = normal_interval_moments(0.5, 2f64.sqrt(), -1.0, 1.5, 4);
    let b = normal_interval_moments(-1.0, 0.5f64.sqrt(), -1.5, 0.0, 4);
    for i in 0..=4 {
        for j in 0..=4 {
            assert!((t[i][j] - a[i] * b[j]).abs() < 1e-13);
        }
    }
}

#[test]
fn eq_7_20_recovers_a_known_expansion_and_reports_unreachable_targets() {
    // v = Σ c_k He_k(ξ) with known c: its moments must give c back.
    let c = [0.4, 1.1, 0.25, -0.08];
    let (x, w) = gauss_hermite(20);
    let v: Vec<f64> = x
        .iter()
        .map(|&xi| {
            hermite_values(xi, 3)
                .iter()
                .zip(&c)
                .map(|(h, c)| h * c)
                .sum()
        })
        .collect();
    let raw = |k: i32| v.iter().zip(&w).map(|(v, w)| w * v.powi(k)).sum::<f64>();
    let mean = raw(1);
    let central: Vec<f64> = (2..=4)
        .map(|k| v.iter().zip(&w).map(|(v, w)| w * (v - mean).powi(k)).sum())
        .collect();
    let fit = match_hermite_coefficients(mean, &central, 4, Some(1.0)).unwrap();
    assert!(fit.exact);
    for (a, b) in fit.coefficients.iter().zip(&c) {
        assert!((a - b).abs() < 1e-8, "{:?}", fit.coefficients);
    }
    // The same moments with a negative germ covariance give the ξ → −ξ mirror.
    let mirrored = match_hermite_coefficients(mean, &central, 4, Some(-1.0)).unwrap();
    assert!(
        (mirrored.coefficients[1] + c[1]).abs() < 1e-8
            && (mirrored.coefficients[2] - c[2]).abs() < 1e-8
    );
    // A uniform distribution (excess kurtosis −1.2) is beyond a cubic's reach.
    let uniform = match_hermite_coefficients(0.0, &[1.0 / 3.0, 0.0, 1.0 / 5.0], 4, None).unwrap();
    assert!(!uniform.exact && uniform.max_standardized_error > 1e-3);
    // but not beyond a degree-5 expansion matching 4 moments… and 6 with p = 5:
    let six =
        match_hermite_coefficients(0.0, &[1.0 / 3.0, 0.0, 1.0 / 5.0, 0.0, 1.0 / 7.0], 6, None)
            .unwrap();
    assert!(six.exact, "{six:?}");
}

/// ẋ = U + u, ẏ = v, u̇ = v̇ = 0 (Section 7.3's demonstration type): exact
/// Gaussian moments for Gaussian (u, v) with x(0) = y(0) = 0.
fn constant_velocity_trajectory(
    speed: f64,
    mean_uv: [f64; 2],
    cov_uv: [[f64; 2]; 2],
    t_end: f64,
) -> MomentTrajectory {
    let states = ["x_E", "y_E", "u", "v", "phi"];
    let mut a = Matrix::zeros(5, 5);
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    let mut b = Matrix::zeros(5, 1);
    b[(0, 0)] = speed;
    let ss = StateSpace::new(
        states.iter().map(|s| Signal::new(s, "1")).collect(),
        vec![Signal::new("one", "1")],
        a,
        b,
    )
    .unwrap();
    let grid = TimeGrid {
        start_s: 0.0,
        dt_s: 0.05,
        n_steps: (t_end / 0.05) as usize,
    };
    let sim = DiscreteSimulation::new(&ss, &[InputSignal::Constant(1.0)], &grid).unwrap();
    let mean0 = Vector::from_column_slice(&[0.0, 0.0, mean_uv[0], mean_uv[1], 0.0]);
    let mut cov0 = Matrix::zeros(5, 5);
    cov0[(2, 2)] = cov_uv[0][0];
    cov0[(2, 3)] = cov_uv[0][1];
    cov0[(3, 2)] = cov_uv[1][0];
    cov0[(3, 3)] = cov_uv[1][1];
    // φ: an independent N(0, 0.1²) variable, for 2-D regions.
    cov0[(4, 4)] = 0.01;
    let (means, covs) = sim.propagate_moments(0, &mean0, &cov0);
    MomentTrajectory {
        variables: states.iter().map(|s| s.to_string()).collect(),
        times_s: sim.times_s.clone(),
        means: means.iter().map(|m| m.iter().copied().collect()).collect(),
        covariances: covs,
        skewness: None,
        excess_kurtosis: None,
    }
}

fn crossing_options(max_step_sd: Option<f64>) -> CrossingOptions {
    CrossingOptions {
        reconstruction: Reconstruction::Gaussian,
        min_component_weight: 0.0,
        max_step_sd,
    }
}

fn y_bound(lo: f64, hi: f64) -> Bound {
    Bound {
        variable: "y_E".into(),
        lo,
        hi,
    }
}

#[test]
fn crossing_time_pdf_sums_to_one_and_matches_direct_simulation() {
    let (speed, a) = (1.0, 10.0);
    let mean_uv = [0.0, 0.05];
    let cov_uv = [[0.01, 0.004], [0.004, 0.04]];
    let traj = constant_velocity_trajectory(speed, mean_uv, cov_uv, 30.0);
    let states = reconstruct(&traj, Reconstruction::Gaussian).unwrap();
    let pdf = crossing_time_pdf(&states, 0, a).unwrap();
    assert!((pdf.probability.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    assert!(pdf.final_deficit < 1e-10 && pdf.negative_increment_mass == 0.0);
    // Exact: t_c = a/(U + u), so P(t_c ≤ t) = P(u ≥ a/t − U).
    let mut cdf = 0.0;
    for (t, p) in pdf.times_s.iter().zip(&pdf.probability) {
        cdf += p;
        if *t > 0.0 {
            let exact = 1.0 - std_normal_cdf((a / t - speed - mean_uv[0]) / cov_uv[0][0].sqrt());
            assert!((cdf - exact).abs() < 1e-10, "t = {t}: {cdf} vs {exact}");
        }
    }
    // Conditional y at the crossing against a direct simulation of (u, v).
    let poi = PoiDistribution::new(&traj, 0, a, &crossing_options(None)).unwrap();
    let region = Region::single(vec![y_bound(0.0, 2.0)]);
    let p = poi.region_probability(&region, &traj.variables).unwrap();
    let cond = poi.condition(&region, &traj.variables, 4, 1e-9).unwrap();
    let chol = Matrix::from_row_slice(
        2,
        2,
        &[cov_uv[0][0], cov_uv[0][1], cov_uv[1][0], cov_uv[1][1]],
    )
    .cholesky()
    .unwrap();
    let mut rng = sample_rng(7, 0);
    let n = 200_000;
    let (mut hits, mut sum_y, mut sum_y2) = (0u64, 0.0, 0.0);
    for _ in 0..n {
        let z = Vector::from_iterator(2, (0..2).map(|_| rng.sample::<f64, _>(StandardNormal)));
        let uv = chol.l() * z;
        let (u, v) = (mean_uv[0] + uv[0], mean_uv[1] + uv[1]);
        let y = v * a / (speed + u);
        if (0.0..=2.0).contains(&y) {
            hits += 1;
            sum_y += y;
            sum_y2 += y * y;
        }
    }
    let est = wilson_interval(hits, n, 4.0);
    assert!(p >= est.lower && p <= est.upper, "{p} vs {est:?}");
    let mc_mean = sum_y / hits as f64;
    let mc_var = sum_y2 / hits as f64 - mc_mean * mc_mean;
    let se = (mc_var / hits as f64).sqrt();
    let y = traj.index_of("y_E").unwrap();
    assert!(
        (cond.mean[y] - mc_mean).abs() < 4.0 * se,
        "{} vs {mc_mean}",
        cond.mean[y]
    );
    assert!((cond.covariance[(y, y)] / mc_var - 1.0).abs() < 0.02);
    // Restart: the mean crossing time of the conditioned paths.
    assert!(cond.restart_time_s > 9.0 && cond.restart_time_s < 11.0);
    // x is exactly x_POI in the conditioned state.
    assert!((cond.mean[0] - a).abs() < 1e-9 && cond.covariance[(0, 0)].abs() < 1e-9);
}

#[test]
fn region_and_complement_obey_total_probability() {
    let traj = constant_velocity_trajectory(1.0, [0.0, 0.05], [[0.01, 0.004], [0.004, 0.04]], 25.0);
    let poi = PoiDistribution::new(&traj, 0, 10.0, &crossing_options(Some(0.1))).unwrap();
    let vars = &traj.variables;
    let all = Region::single(vec![
        y_bound(f64::NEG_INFINITY, f64::INFINITY),
        Bound {
            variable: "phi".into(),
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        },
    ]);
    let target = Region::single(vec![
        y_bound(-0.5, 1.5),
        Bound {
            variable: "phi".into(),
            lo: -0.05,
            hi: 0.2,
        },
    ]);
    let rest = target.complement().unwrap();
    let (p_in, p_out) = (
        poi.region_probability(&target, vars).unwrap(),
        poi.region_probability(&rest, vars).unwrap(),
    );
    assert!((p_in + p_out - 1.0).abs() < 1e-12, "{p_in} + {p_out}");
    // Law of total expectation and variance over the partition.
    let whole = poi.condition(&all, vars, 4, 0.0).unwrap();
    let inside = poi.condition(&target, vars, 4, 0.0).unwrap();
    let outside = poi.condition(&rest, vars, 4, 0.0).unwrap();
    for j in 0..vars.len() {
        let m = p_in * inside.mean[j] + p_out * outside.mean[j];
        assert!(
            (m - whole.mean[j]).abs() < 1e-10 * (1.0 + whole.mean[j].abs()),
            "mean {j}"
        );
        for l in 0..vars.len() {
            let second = |s: &ConditionedState| s.covariance[(j, l)] + s.mean[j] * s.mean[l];
            let e = p_in * second(&inside) + p_out * second(&outside);
            assert!(
                (e - second(&whole)).abs() < 1e-9 * (1.0 + second(&whole).abs()),
                "cov {j},{l}"
            );
        }
    }
    // Unconstrained conditioning reproduces the x-conditioned mixture's own moments:
    // y | x = 10 at t_i is N(μ_y + β(x_POI − μ_x), ·); its mixture mean is checked by MC above.
    assert!((whole.probability - 1.0).abs() < 1e-12);
}

#[test]
fn power_normal_reconstruction_recovers_a_cubic_marginal() {
    // y = μ + σ h(z) with a known monotone cubic h: the reconstruction from its
    // four moments must reproduce P(y ≤ c) exactly, where a Gaussian does not.
    let h = [0.0, 0.8, 0.2, 0.05]; // He coefficients, rescaled to unit variance below
    let var: f64 = h
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, c)| (1..=k).product::<usize>() as f64 * c * c)
        .sum();
    let scale = 1.0 / var.sqrt();
    let h: Vec<f64> = h.iter().map(|c| c * scale).collect();
    let (x, w) = gauss_hermite(20);
    let vals: Vec<f64> = x
        .iter()
        .map(|&z| {
            hermite_values(z, 3)
                .iter()
                .zip(&h)
                .map(|(a, b)| a * b)
                .sum()
        })
        .collect();
    let m = |k: i32| vals.iter().zip(&w).map(|(v, w)| w * v.powi(k)).sum::<f64>();
    let (skew, kurt) = (m(3), m(4) - 3.0);
    let (mu, sigma) = (5.0, 2.0);
    let traj = MomentTrajectory {
        variables: vec!["x_E".into(), "y_E".into()],
        times_s: vec![0.0, 1.0],
        means: vec![vec![0.0, mu]; 2],
        covariances: vec![Matrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, sigma * sigma]); 2],
        skewness: Some(vec![vec![0.0, skew]; 2]),
        excess_kurtosis: Some(vec![vec![0.0, kurt]; 2]),
    };
    let states = reconstruct(&traj, Reconstruction::PowerNormal).unwrap();
    assert!(states[0].fallbacks.is_empty());
    let c = 9.0;
    // Exact: P(y ≤ c) = Φ(h⁻¹((c − μ)/σ)) with the true h (bisection on the He form).
    let target = (c - mu) / sigma;
    let (mut lo, mut hi) = (-10.0, 10.0);
    for _ in 0..200 {
        let mid: f64 = 0.5 * (lo + hi);
        let v: f64 = hermite_values(mid, 3)
            .iter()
            .zip(&h)
            .map(|(a, b)| a * b)
            .sum();
        if v > target {
            hi = mid
        } else {
            lo = mid
        }
    }
    let exact = std_normal_cdf(0.5 * (lo + hi));
    let rebuilt = std_normal_cdf(states[0].latent_of(1, c));
    assert!((rebuilt - exact).abs() < 1e-9, "{rebuilt} vs {exact}");
    let gaussian = std_normal_cdf((c - mu) / sigma);
    assert!((gaussian - exact).abs() > 1e-3);
}

#[test]
fn monte_carlo_is_reproducible_and_intervals_cover() {
    let draw = |seed: u64| {
        (0..1000u64)
            .map(|i| {
                let mut rng = sample_rng(seed, i);
                let z: f64 = StandardNormal.sample(&mut rng);
                z
            })
            .collect::<Vec<f64>>()
    };
    assert_eq!(draw(3), draw(3));
    assert_ne!(draw(3), draw(4));
    let e = wilson_interval(30, 1000, 1.96);
    assert!(e.lower < 0.03 && e.upper > 0.03 && e.lower > 0.02 && e.upper < 0.045);
}

/// Events with closed-form germ sets: E0 = {ξ > 1}, E1 = {|ξ| < 0.5},
/// E2 = {|ξ| > √2} ∪ {|ξ − 0.8| < 0.003} (narrow, but wider than the scan).
fn synthetic_mask(xi: f64) -> u32 {
    u32::from(xi > 1.0)
        | u32::from(xi.abs() < 0.5) << 1
        | u32::from(xi.abs() > 2f64.sqrt() || (xi - 0.8).abs() < 0.003) << 2
}

fn synthetic_events() -> Vec<String> {
    ["E0", "E1", "E2"].map(String::from).to_vec()
}

#[test]
fn germ_space_atoms_match_closed_forms_and_a_brute_force_grid() {
    let g = germ_space_probabilities(
        &synthetic_events(),
        &GermSpaceOptions::default(),
        synthetic_mask,
    )
    .unwrap();
    let check = g.total_probability_check();
    assert!(
        (check.atom_sum - 1.0).abs() < 1e-14 && check.min_atom >= 0.0,
        "{check:?}"
    );
    let phi = std_normal_cdf;
    let tail = phi(-2f64.sqrt());
    assert!((g.intersection(&[0]) - phi(-1.0)).abs() < 1e-10);
    assert!((g.intersection(&[1]) - (phi(0.5) - phi(-0.5))).abs() < 1e-10);
    assert!((g.intersection(&[2]) - (2.0 * tail + phi(0.803) - phi(0.797))).abs() < 1e-10);
    assert!((g.conditional(2, &[0]).unwrap() - tail / phi(-1.0)).abs() < 1e-9);
    assert_eq!(g.conditional(1, &[0]), Some(0.0), "E1 and E0 are disjoint");
    assert_eq!(g.conditional(0, &[0, 1]), None, "E0 ∩ E1 is empty");
    // Brute force: the mask on a 2·10⁶-point midpoint grid of the density.
    let (n, half) = (2_000_000, 9.0);
    let h = 2.0 * half / f64::from(n);
    let mut atoms = [0.0f64; 8];
    for i in 0..n {
        let xi = -half + (f64::from(i) + 0.5) * h;
        atoms[synthetic_mask(xi) as usize] += std_normal_pdf(xi) * h;
    }
    for (mask, (a, b)) in g.atoms.iter().zip(atoms).enumerate() {
        // Each of the 8 boundaries costs the grid at most h·φ(0) < 0.4 h.
        assert!((a - b).abs() < 3.2 * h, "atom {mask}: {a} vs grid {b}");
    }
}
#[test]
fn germ_space_success_is_a_sum_of_atoms_and_options_are_checked() {
    let g = germ_space_probabilities(
        &synthetic_events(),
        &GermSpaceOptions::default(),
        synthetic_mask,
    )
    .unwrap();
    let criterion = SuccessCriterion {
        required: vec!["E2".into()],
        forbidden: vec!["E0".into(), "E9".into()],
    };
    let direct = g.atoms[4] + g.atoms[6];
    assert!((g.success_probability(&criterion) - direct).abs() < 1e-15);
    let bad = GermSpaceOptions {
        scan_points: 1,
        ..GermSpaceOptions::default()
    };
    assert!(germ_space_probabilities(&synthetic_events(), &bad, synthetic_mask).is_err());
}
