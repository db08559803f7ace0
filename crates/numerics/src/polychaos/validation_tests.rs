//! Validation of the whole expansion chain against exact results and the
//! independently verified reference numbers of the analysis of Chapters 5–8
//! (its Section 4 tables (a) and (b), Section 5(a) eigenvalues, Section 1
//! Fig 6-11/6-12 values). Eq 6-40 is used with the AVL q and θ columns of
//! Eq 6-36 and B(3,1) = 3.798 (the printed 13.7980 is a typo); its u and w
//! columns come either as printed or unrounded (see `PRINTED`).

use super::convergence::{energy_per_order, modal_order_profile, moment_errors};
use super::density::{evaluate_surrogate, sample_germ, KernelDensity, MaxEntropyDensity};
use super::monte_carlo::{monte_carlo, quadrature_reference, MonteCarloSettings};
use super::statistics::{self, output_moments, state_moments};
use super::*;
use crate::linsys::{eigen, Complex, Matrix, ParametricStateSpace, Signal, Vector};

const U0_M_PER_S: f64 = 13.0;

/// The u- and w-column constants and slopes of Eq 6-40 (X_u, X_w, Z_u, Z_w,
/// M_u, M_w).
struct Eq640Columns {
    constants: [f64; 6],
    slopes: [f64; 6],
}

/// Eq 6-40 as printed (4 significant figures). The reference numbers of the
/// analysis (Section 5(a) eigenvalues, tables (a) and (b)) were computed with
/// these: they reproduce to the last printed digit only with this set.
const PRINTED: Eq640Columns = Eq640Columns {
    constants: [-0.02798, 1.045, -1.216, -3.250, 0.6060, -15.97],
    slopes: [0.003352, -0.1107, 0.1292, 0.2448, -0.03324, 0.5494],
};

/// The unrounded tangent linearisation of Eq 6-38 at 3.5 % (set S4).
const UNROUNDED: Eq640Columns = Eq640Columns {
    constants: [
        -0.0279816235,
        1.04507640,
        -1.21567458,
        -3.25027620,
        0.606021438,
        -15.9734398,
    ],
    slopes: [
        0.00335324733,
        -0.110712271,
        0.129242580,
        0.244813858,
        -0.0332434048,
        0.549560175,
    ],
};

fn eq_6_40(columns: &Eq640Columns) -> ParametricStateSpace {
    let (c, s) = (&columns.constants, &columns.slopes);
    #[rustfmt::skip]
    let a0 = Matrix::from_row_slice(4, 4, &[
        c[0], c[1], -2.515, -9.81,
        c[2], c[3], 12.31, 0.0,
        c[4], c[5], -6.222, 0.0,
        0.0, 0.0, 1.0, 0.0,
    ]);
    #[rustfmt::skip]
    let a1 = Matrix::from_row_slice(4, 4, &[
        s[0], s[1], 0.0, 0.0,
        s[2], s[3], 0.0, 0.0,
        s[4], s[5], 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ]);
    let b = Matrix::from_row_slice(4, 1, &[-0.0105, 0.1302, 3.798, 0.0]);
    ParametricStateSpace {
        states: vec![
            Signal::new("u", "m/s"),
            Signal::new("w", "m/s"),
            Signal::new("q", "rad/s"),
            Signal::new("theta", "rad"),
        ],
        inputs: vec![Signal::new("delta_e", "rad")],
        parameter: Signal::new("turbulence_intensity_deviation", "%"),
        parameter_reference: 3.5,
        a: vec![a0, a1],
        b: vec![b, Matrix::zeros(4, 1)],
    }
}

const STANDARD: RandomParameter = RandomParameter {
    center: 0.0,
    scale: 1.0,
};
const BEST_FIT: RandomParameter = RandomParameter {
    center: 3.681,
    scale: 0.6735,
};

/// Eq 6-41: u0 = 2 m/s, w0 = 1 m/s, q0 = −0.2 rad/s, θ0 = 0.1 rad.
const EQ_6_41_X0: [f64; 4] = [2.0, 1.0, -0.2, 0.1];

/// Output weights for u (m/s), α = w/U0 (deg), q (deg/s), θ (deg).
fn output_weights() -> [[f64; 4]; 4] {
    let deg = 180.0 / std::f64::consts::PI;
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, deg / U0_M_PER_S, 0.0, 0.0],
        [0.0, 0.0, deg, 0.0],
        [0.0, 0.0, 0.0, deg],
    ]
}

fn expanded(
    parameter: RandomParameter,
    order: usize,
    normalization: Normalization,
) -> ExpandedSystem {
    let basis = Basis::new(Family::Hermite, order, normalization).unwrap();
    expand(&eq_6_40(&PRINTED), &basis, &parameter).unwrap()
}

fn sorted(mut v: Vec<Complex>) -> Vec<Complex> {
    v.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    v
}

fn eigenvalues(a: &Matrix) -> Vec<Complex> {
    sorted(
        eigen(a)
            .unwrap()
            .into_iter()
            .map(|m| m.eigenvalue)
            .collect(),
    )
}

/// A printed number and half a unit of its last printed digit.
fn printed(s: &str) -> (f64, f64) {
    let value: f64 = s.parse().unwrap();
    let (mantissa, exponent) = match s.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().unwrap()),
        None => (s, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    (value, 0.5 * 10f64.powi(exponent - decimals))
}

#[test]
fn eq_6_40_expanded_eigenvalues_match_section_5a_and_the_he6_nodes() {
    let sys = expanded(STANDARD, 5, Normalization::Monic);
    let pc = eigenvalues(&sys.state_space.a);
    // Section 5(a), printed to 4 decimals.
    let sp = [
        (-4.9849, 14.8055),
        (-4.8268, 14.4508),
        (-4.6865, 14.1284),
        (-4.5503, 13.8083),
        (-4.4097, 13.4698),
        (-4.2508, 13.0770),
    ];
    let ph = [
        (-0.1775, 1.1237),
        (-0.1576, 1.0628),
        (-0.1400, 1.0051),
        (-0.1232, 0.9452),
        (-0.1059, 0.8783),
        (-0.0868, 0.7952),
    ];
    let published: Vec<Complex> = sp
        .iter()
        .chain(&ph)
        .flat_map(|&(re, im)| [Complex::new(re, im), Complex::new(re, -im)])
        .collect();
    for (e, r) in pc.iter().zip(sorted(published)) {
        assert!(
            (e.re - r.re).abs() <= 5.1e-5 && (e.im - r.im).abs() <= 5.1e-5,
            "{e} vs {r}"
        );
    }
    // He_6 = x⁶ − 15x⁴ + 45x² − 15: roots by bisection on y = x², independent
    // of the Golub–Welsch code; the note lists ±0.6167, ±1.8892, ±3.3243.
    let cubic = |y: f64| y * y * y - 15.0 * y * y + 45.0 * y - 15.0;
    let bisect = |mut lo: f64, mut hi: f64| {
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if cubic(lo) * cubic(mid) <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let roots: Vec<f64> = [(0.0, 1.0), (1.0, 5.0), (5.0, 15.0)]
        .iter()
        .map(|&(lo, hi)| bisect(lo, hi).sqrt())
        .collect();
    for (r, printed_root) in roots.iter().zip([0.6167, 1.8892, 3.3243]) {
        assert!((r - printed_root).abs() < 5e-5);
    }
    let basis = Basis::new(Family::Hermite, 5, Normalization::Monic).unwrap();
    for columns in [&PRINTED, &UNROUNDED] {
        let model = eq_6_40(columns);
        let pc = eigenvalues(&expand(&model, &basis, &STANDARD).unwrap().state_space.a);
        let mut nodal = Vec::new();
        for r in roots.iter().flat_map(|&r| [r, -r]) {
            nodal.extend(
                eigen(&model.a_at(r))
                    .unwrap()
                    .into_iter()
                    .map(|m| m.eigenvalue),
            );
        }
        for (e, r) in pc.iter().zip(sorted(nodal)) {
            assert!((e - r).norm() < 1e-9, "{e} vs {r}");
        }
    }
    // Both normalizations give the same spectrum (similarity transform).
    let ortho = eigenvalues(
        &expanded(STANDARD, 5, Normalization::Orthonormal)
            .state_space
            .a,
    );
    for (a, b) in pc.iter().zip(&ortho) {
        assert!((a - b).norm() < 1e-10);
    }
    assert_eq!(sys.state_space.states[18].name, "theta_0");
}

fn check_eq_6_41_table(parameter: RandomParameter, table: &[(f64, [(&str, &str); 4])]) {
    let sys = expanded(parameter, 5, Normalization::Monic);
    let x0 = initial::deterministic(&sys.basis, &EQ_6_41_X0);
    let grid = TimeGrid::to_horizon(0.05, 100.0).unwrap();
    let traj = simulate_expanded(&sys, &x0, &grid, &InputHistory::Zero).unwrap();
    let weights = output_weights();
    let stats: Vec<Vec<StateMoments>> = weights
        .iter()
        .map(|w| output_moments(&sys.basis, &traj, w).unwrap())
        .collect();
    for (t, row) in table {
        let k = grid.index_of(*t).unwrap();
        for (output, (mean_s, three_sigma_s)) in row.iter().enumerate() {
            let (mean, mean_tol) = printed(mean_s);
            let (three_sigma, sigma_tol) = printed(three_sigma_s);
            let m = stats[output][k];
            assert!(
                (m.mean - mean).abs() <= mean_tol * 1.001,
                "t={t} output {output}: mean {} vs {mean}",
                m.mean
            );
            assert!(
                (3.0 * m.std_dev - three_sigma).abs() <= sigma_tol * 1.001,
                "t={t} output {output}: 3σ {} vs {three_sigma}",
                3.0 * m.std_dev
            );
        }
    }
}

#[test]
fn eq_6_41_simulation_reproduces_table_a_standard_convention() {
    check_eq_6_41_table(
        STANDARD,
        &[
            (
                0.5,
                [
                    ("1.569", "0.1316"),
                    ("0.2972", "0.2221"),
                    ("3.290", "1.207"),
                    ("6.972", "1.269"),
                ],
            ),
            (
                1.0,
                [
                    ("0.6958", "0.3099"),
                    ("0.04391", "0.0383"),
                    ("3.411", "0.2116"),
                    ("9.963", "1.823"),
                ],
            ),
            (
                2.0,
                [
                    ("-0.9908", "0.3525"),
                    ("0.03414", "0.02286"),
                    ("-5.589", "3.594"),
                    ("8.868", "0.5788"),
                ],
            ),
            (
                3.0,
                [
                    ("-1.503", "0.1951"),
                    ("-0.002085", "0.01825"),
                    ("-8.516", "1.658"),
                    ("1.106", "3.527"),
                ],
            ),
            (
                10.0,
                [
                    ("-0.4760", "0.5810"),
                    ("-0.00830", "0.006273"),
                    ("-2.625", "2.700"),
                    ("-1.125", "4.105"),
                ],
            ),
            (
                50.0,
                [
                    ("-1.39e-4", "0.01397"),
                    ("-4.6e-6", "2.24e-4"),
                    ("-9.4e-4", "0.0696"),
                    ("-1.52e-3", "0.0204"),
                ],
            ),
            (
                100.0,
                [
                    ("9.0e-6", "5.0e-5"),
                    ("1.3e-7", "1.7e-6"),
                    ("4.6e-5", "2.2e-4"),
                    ("3.6e-6", "2.5e-4"),
                ],
            ),
        ],
    );
}

#[test]
fn eq_6_41_simulation_reproduces_table_b_best_fit_convention() {
    check_eq_6_41_table(
        BEST_FIT,
        &[
            (
                0.5,
                [
                    ("1.735", "0.09466"),
                    ("0.5729", "0.1427"),
                    ("2.523", "0.1030"),
                    ("5.317", "0.979"),
                ],
            ),
            (
                1.0,
                [
                    ("1.109", "0.2469"),
                    ("0.1174", "0.05351"),
                    ("3.328", "0.2057"),
                    ("7.402", "1.620"),
                ],
            ),
            (
                2.0,
                [
                    ("-0.3831", "0.4567"),
                    ("0.0163", "0.005024"),
                    ("-1.410", "1.994"),
                    ("8.587", "0.8466"),
                ],
            ),
            (
                3.0,
                [
                    ("-1.440", "0.2789"),
                    ("-0.03306", "0.01696"),
                    ("-5.121", "2.590"),
                    ("5.091", "1.692"),
                ],
            ),
            (
                10.0,
                [
                    ("-0.05287", "1.171"),
                    ("0.01418", "0.04157"),
                    ("-0.3319", "4.019"),
                    ("4.108", "1.624"),
                ],
            ),
            (
                50.0,
                [
                    ("0.00385", "0.1282"),
                    ("1.9e-4", "0.0050"),
                    ("0.0122", "0.4051"),
                    ("0.00956", "0.2263"),
                ],
            ),
            (
                100.0,
                [
                    ("6.5e-4", "0.00274"),
                    ("2.1e-5", "1.2e-4"),
                    ("0.00197", "0.00785"),
                    ("-0.00227", "0.00629"),
                ],
            ),
        ],
    );
}

fn eq_6_41_trajectory(sys: &ExpandedSystem, dt_s: f64, horizon_s: f64) -> (TimeGrid, PcTrajectory) {
    let x0 = initial::deterministic(&sys.basis, &EQ_6_41_X0);
    let grid = TimeGrid::to_horizon(dt_s, horizon_s).unwrap();
    let traj = simulate_expanded(sys, &x0, &grid, &InputHistory::Zero).unwrap();
    (grid, traj)
}

/// min(mean − 3σ) and max(mean + 3σ) of each output over [0, horizon].
fn envelopes(parameter: RandomParameter, horizon_s: f64) -> Vec<(f64, f64)> {
    // dt = 2 ms resolves the 14 rad/s short-period peaks to < 0.01 %.
    let sys = expanded(parameter, 5, Normalization::Monic);
    let (_, traj) = eq_6_41_trajectory(&sys, 0.002, horizon_s);
    output_weights()
        .iter()
        .map(|w| {
            let stats = output_moments(&sys.basis, &traj, w).unwrap();
            let lo = stats
                .iter()
                .map(|m| m.mean - 3.0 * m.std_dev)
                .fold(f64::INFINITY, f64::min);
            let hi = stats
                .iter()
                .map(|m| m.mean + 3.0 * m.std_dev)
                .fold(f64::NEG_INFINITY, f64::max);
            (lo, hi)
        })
        .collect()
}

#[test]
fn eq_6_41_envelopes_contain_section_4_and_explain_the_figure_axes() {
    // Section 4 lists envelopes sampled at the output times of its
    // integrator (3 significant figures). The continuous envelope must
    // contain each printed one (within half a unit) and exceed it by no more
    // than a sampling allowance of 2 % (the q peaks of the 14 rad/s short
    // period are the most sensitive: −35.91 continuous, −35.4 printed).
    let cases = [
        (
            STANDARD,
            100.0,
            vec![
                ("-1.77", "2.12"),
                ("-1.95", "4.41"),
                ("-35.4", "32.4"),
                ("-8.59", "12.25"),
            ],
        ),
        (
            BEST_FIT,
            100.0,
            vec![
                ("-1.92", "2.13"),
                ("-1.78", "4.41"),
                ("-35.3", "25.7"),
                ("-8.01", "10.20"),
            ],
        ),
    ];
    let contains = |(lo, hi): (f64, f64), (lo_s, hi_s): (&str, &str)| {
        let ((lo_p, lo_tol), (hi_p, hi_tol)) = (printed(lo_s), printed(hi_s));
        assert!(
            lo <= lo_p + lo_tol && lo >= lo_p - 0.02 * lo_p.abs(),
            "low {lo} vs {lo_s}"
        );
        assert!(
            hi >= hi_p - hi_tol && hi <= hi_p + 0.02 * hi_p.abs(),
            "high {hi} vs {hi_s}"
        );
    };
    for (parameter, horizon, expected) in cases {
        for (envelope, printed_envelope) in envelopes(parameter, horizon).into_iter().zip(expected)
        {
            contains(envelope, printed_envelope);
        }
    }
    // θ over Fig 6-19's 0–4 s window: standard [−8.51, 12.25], best fit
    // [−4.05, 10.20].
    for (parameter, printed_envelope) in [
        (STANDARD, ("-8.51", "12.25")),
        (BEST_FIT, ("-4.05", "10.20")),
    ] {
        contains(envelopes(parameter, 4.0)[3], printed_envelope);
    }
    // The axis argument: Fig 6-18 (q up to 30 deg/s) and Fig 6-19 (θ down to
    // −5 deg over 0–4 s) contain the best-fit envelopes but not the standard.
    assert!(envelopes(STANDARD, 100.0)[2].1 > 30.0 && envelopes(BEST_FIT, 100.0)[2].1 < 30.0);
    assert!(envelopes(STANDARD, 4.0)[3].0 < -5.0 && envelopes(BEST_FIT, 4.0)[3].0 > -5.0);
}

#[test]
fn variance_does_not_depend_on_the_basis_normalization_but_eq_5_26_does() {
    let monic = expanded(BEST_FIT, 5, Normalization::Monic);
    let ortho = expanded(BEST_FIT, 5, Normalization::Orthonormal);
    let (grid, traj_m) = eq_6_41_trajectory(&monic, 0.05, 20.0);
    let (_, traj_o) = eq_6_41_trajectory(&ortho, 0.05, 20.0);
    for state in 0..4 {
        let m = state_moments(&monic.basis, &traj_m, state).unwrap();
        let o = state_moments(&ortho.basis, &traj_o, state).unwrap();
        for (a, b) in m.iter().zip(&o).skip(1) {
            assert!((a.mean - b.mean).abs() <= 1e-10 * a.mean.abs().max(a.std_dev));
            assert!(
                (a.variance - b.variance).abs() <= 1e-9 * a.variance,
                "{a:?} vs {b:?}"
            );
            assert!((a.skewness.unwrap() - b.skewness.unwrap()).abs() < 1e-6);
            assert!((a.kurtosis.unwrap() - b.kurtosis.unwrap()).abs() < 1e-6);
        }
    }
    // Section 4: θ at 10 s, best fit, 3σ = 1.624 deg with the norms and
    // 1.144 deg with Eq 5-26 (Σ x_k², no k!) applied to monic coefficients.
    let k = grid.index_of(10.0).unwrap();
    let theta_deg: Vec<f64> = traj_m
        .state_coefficients(k, 3)
        .iter()
        .map(|c| c.to_degrees())
        .collect();
    let correct = 3.0 * statistics::variance(&monic.basis, &theta_deg).sqrt();
    let eq_5_26 = 3.0 * theta_deg[1..].iter().map(|c| c * c).sum::<f64>().sqrt();
    assert!(
        (correct - 1.624).abs() <= 5e-4 && (eq_5_26 - 1.144).abs() <= 5e-4,
        "{correct} {eq_5_26}"
    );
}

#[test]
fn fig_6_11_6_12_modal_magnitudes_per_order_match_section_1() {
    let cases: [(RandomParameter, usize, Normalization, &[f64]); 6] = [
        (
            STANDARD,
            5,
            Normalization::Monic,
            &[0.153, 0.192, 0.160, 0.097, 0.050, 0.022],
        ),
        (
            BEST_FIT,
            5,
            Normalization::Monic,
            &[0.150, 0.189, 0.158, 0.096, 0.049, 0.021],
        ),
        (
            STANDARD,
            5,
            Normalization::Orthonormal,
            &[0.114, 0.130, 0.136, 0.127, 0.123, 0.141],
        ),
        (
            STANDARD,
            9,
            Normalization::Monic,
            &[
                0.121, 0.160, 0.154, 0.120, 0.079, 0.047, 0.023, 0.010, 0.003, 0.001,
            ],
        ),
        (
            BEST_FIT,
            9,
            Normalization::Monic,
            &[
                0.119, 0.158, 0.151, 0.119, 0.078, 0.047, 0.023, 0.009, 0.003, 0.001,
            ],
        ),
        (
            STANDARD,
            9,
            Normalization::Orthonormal,
            &[
                0.078, 0.088, 0.096, 0.099, 0.096, 0.101, 0.101, 0.095, 0.094, 0.109,
            ],
        ),
    ];
    for (parameter, order, normalization, expected) in cases {
        let profile = modal_order_profile(&expanded(parameter, order, normalization)).unwrap();
        assert_eq!(profile.n_modes, 4 * (order + 1));
        for (m, e) in profile.mean_magnitude.iter().zip(expected) {
            assert!(
                (m - e).abs() <= 5.01e-4,
                "{parameter:?} p={order} {normalization:?}: {m} vs {e}"
            );
        }
        if normalization == Normalization::Orthonormal {
            // Exactly 1/(p+1) of the modal energy per order.
            for e in &profile.mean_energy {
                assert!((e - 1.0 / (order + 1) as f64).abs() < 1e-10);
            }
        }
    }
}

fn eq_6_41_initial(_: f64) -> Vector {
    Vector::from_row_slice(&EQ_6_41_X0)
}

#[test]
fn pc_sigma_against_the_quadrature_reference_follows_section_4() {
    // 20-node Gauss–Hermite reference; σ error (max over the four states,
    // relative) first exceeds 0.1 %, 1 %, 10 % at 10.5, 14.0, 31.0 s
    // (standard) and 16.5, 24.5, 35.0 s (best fit), on a 0.5 s grid.
    let model = eq_6_40(&PRINTED);
    for (parameter, expected) in [
        (STANDARD, [10.5, 14.0, 31.0]),
        (BEST_FIT, [16.5, 24.5, 35.0]),
    ] {
        let sys = expanded(parameter, 5, Normalization::Monic);
        let (grid, traj) = eq_6_41_trajectory(&sys, 0.5, 40.0);
        let reference = quadrature_reference(
            &model,
            Family::Hermite,
            &parameter,
            eq_6_41_initial,
            &grid,
            &InputHistory::Zero,
            20,
        )
        .unwrap();
        let times = grid.times_s();
        let worst: Vec<f64> = (0..times.len())
            .map(|k| {
                (0..4)
                    .map(|i| {
                        let pc =
                            statistics::moments(&sys.basis, traj.state_coefficients(k, i)).unwrap();
                        let r = reference.series[i].std_dev[k];
                        if k == 0 {
                            0.0
                        } else {
                            (pc.std_dev - r).abs() / r
                        }
                    })
                    .fold(0.0, f64::max)
            })
            .collect();
        for (threshold, t_expected) in [1e-3, 1e-2, 1e-1].iter().zip(expected) {
            let first = worst.iter().position(|e| e > threshold).map(|k| times[k]);
            assert_eq!(
                first,
                Some(t_expected),
                "{parameter:?} threshold {threshold}"
            );
        }
        // Up to 3 s the p = 5 expansion is essentially exact (≤ 2e-7).
        assert!(worst[..=grid.index_of(3.0).unwrap()]
            .iter()
            .all(|e| *e < 2e-7));
    }
}

#[test]
fn pc_mean_and_sigma_lie_within_the_monte_carlo_confidence_intervals() {
    let model = eq_6_40(&PRINTED);
    let sys = expanded(STANDARD, 5, Normalization::Monic);
    let (grid, traj) = eq_6_41_trajectory(&sys, 0.05, 10.0);
    let settings = MonteCarloSettings {
        n_samples: 4000,
        seed: 20120501,
        confidence_level: 0.9999,
    };
    let mc = monte_carlo(
        &model,
        Family::Hermite,
        &STANDARD,
        eq_6_41_initial,
        &grid,
        &InputHistory::Zero,
        &settings,
    )
    .unwrap();
    let again = monte_carlo(
        &model,
        Family::Hermite,
        &STANDARD,
        eq_6_41_initial,
        &grid,
        &InputHistory::Zero,
        &settings,
    )
    .unwrap();
    assert_eq!(mc, again, "same seed, same output");
    for t in [0.5, 1.0, 2.0, 3.0, 5.0, 10.0] {
        let k = grid.index_of(t).unwrap();
        for i in 0..4 {
            let pc = statistics::moments(&sys.basis, traj.state_coefficients(k, i)).unwrap();
            let s = &mc.series[i];
            assert!(
                (pc.mean - s.moments.mean[k]).abs() <= s.mean_half_width[k],
                "t={t} state {i}: mean {} vs MC {} ± {}",
                pc.mean,
                s.moments.mean[k],
                s.mean_half_width[k]
            );
            assert!(
                (pc.std_dev - s.moments.std_dev[k]).abs() <= s.std_dev_half_width[k],
                "t={t} state {i}: σ {} vs MC {} ± {}",
                pc.std_dev,
                s.moments.std_dev[k],
                s.std_dev_half_width[k]
            );
        }
    }
}

#[test]
fn moment_errors_decrease_with_the_expansion_order() {
    let model = eq_6_40(&PRINTED);
    let grid = TimeGrid::to_horizon(0.1, 20.0).unwrap();
    let reference = quadrature_reference(
        &model,
        Family::Hermite,
        &STANDARD,
        eq_6_41_initial,
        &grid,
        &InputHistory::Zero,
        30,
    )
    .unwrap();
    let mut previous = f64::INFINITY;
    for order in [3, 5, 7, 9] {
        let sys = expanded(STANDARD, order, Normalization::Orthonormal);
        let (_, traj) = eq_6_41_trajectory(&sys, 0.1, 20.0);
        let mut worst = 0.0f64;
        for i in 0..4 {
            let pc = MomentSeries::from_moments(
                &traj.times_s,
                &state_moments(&sys.basis, &traj, i).unwrap(),
            );
            let e = moment_errors(&reference.series[i], &pc, 20.0).unwrap();
            worst = worst
                .max(e.max_relative_std_error)
                .max(e.max_mean_error_over_std);
        }
        assert!(worst < previous / 5.0, "p={order}: {worst} vs {previous}");
        previous = worst;
    }
    // Energy per order of θ at 20 s: the tail orders carry little.
    let sys = expanded(STANDARD, 9, Normalization::Monic);
    let (grid, traj) = eq_6_41_trajectory(&sys, 0.1, 20.0);
    let energy = energy_per_order(&sys.basis, traj.state_coefficients(grid.n_steps, 3)).unwrap();
    let variance: f64 = energy[1..].iter().sum();
    assert!(energy[9] < 1e-3 * variance);
}

#[test]
fn scalar_decay_with_a_gaussian_rate_has_lognormal_moments() {
    // ẋ = −a x, a = m + sξ, x(0) = 1: x(t) = e^{−at} is lognormal with
    // log-mean −mt and log-variance σ² = s²t²: E = e^{−mt + σ²/2},
    // Var = (e^{σ²} − 1)e^{−2mt + σ²}, skewness (e^{σ²} + 2)√(e^{σ²} − 1),
    // kurtosis e^{4σ²} + 2e^{3σ²} + 3e^{2σ²} − 3.
    let (m, s) = (1.0, 0.3);
    let model = ParametricStateSpace {
        states: vec![Signal::new("x", "1")],
        inputs: vec![],
        parameter: Signal::new("a", "1/s"),
        parameter_reference: 0.0,
        a: vec![Matrix::zeros(1, 1), Matrix::from_element(1, 1, -1.0)],
        b: vec![],
    };
    let basis = Basis::new(Family::Hermite, 12, Normalization::Orthonormal).unwrap();
    let sys = expand(
        &model,
        &basis,
        &RandomParameter {
            center: m,
            scale: s,
        },
    )
    .unwrap();
    let grid = TimeGrid::to_horizon(0.25, 3.0).unwrap();
    let x0 = initial::deterministic(&basis, &[1.0]);
    let traj = simulate_expanded(&sys, &x0, &grid, &InputHistory::Zero).unwrap();
    let stats = state_moments(&basis, &traj, 0).unwrap();
    for (t, pc) in grid.times_s().iter().zip(&stats).skip(1) {
        let sigma2 = (s * t).powi(2);
        let e = sigma2.exp();
        let mean = (-m * t + sigma2 / 2.0).exp();
        let var = (e - 1.0) * (-2.0 * m * t + sigma2).exp();
        let skew = (e + 2.0) * (e - 1.0).sqrt();
        let kurt = e.powi(4) + 2.0 * e.powi(3) + 3.0 * e * e - 3.0;
        assert!((pc.mean - mean).abs() < 1e-12 * mean, "t={t}");
        assert!(
            (pc.variance - var).abs() < 1e-9 * var,
            "t={t}: {} vs {var}",
            pc.variance
        );
        assert!((pc.skewness.unwrap() - skew).abs() < 1e-6 * skew, "t={t}");
        // p = 12 truncation shows first in the fourth moment: 1.3e-5 at 3 s.
        assert!((pc.kurtosis.unwrap() - kurt).abs() < 5e-5 * kurt, "t={t}");
    }
}

#[test]
fn surrogate_kernel_density_and_max_entropy_density_agree() {
    // u at 1 s (standard): skewness 0.14, kurtosis 3.03, a case the
    // maximum-entropy reconstruction supports. Its pdf from the four PC
    // moments and the kernel estimate from 40 000 surrogate samples agree
    // within 3 % of the peak from −2σ to +2σ.
    let sys = expanded(STANDARD, 5, Normalization::Monic);
    let (grid, traj) = eq_6_41_trajectory(&sys, 0.05, 1.0);
    let c = traj.state_coefficients(grid.n_steps, 0);
    let m = statistics::moments(&sys.basis, c).unwrap();
    let maxent =
        MaxEntropyDensity::fit(m.mean, m.variance, m.skewness.unwrap(), m.kurtosis.unwrap())
            .unwrap();
    let germ = sample_germ(Family::Hermite, 40_000, 5).unwrap();
    let samples = evaluate_surrogate(&sys.basis, c, &germ).unwrap();
    let kde = KernelDensity::silverman(&samples).unwrap();
    let peak = maxent.density(m.mean);
    for z in [-2.0, -1.0, 0.0, 1.0, 2.0] {
        let x = m.mean + z * m.std_dev;
        let (a, b) = (maxent.density(x), kde.density(x));
        assert!((a - b).abs() < 0.03 * peak, "z={z}: maxent {a} vs kde {b}");
    }
}

#[cfg(not(debug_assertions))]
#[test]
fn expansion_and_all_eq_6_41_simulations_take_well_under_two_seconds() {
    let start = std::time::Instant::now();
    for parameter in [STANDARD, BEST_FIT] {
        let sys = expanded(parameter, 5, Normalization::Monic);
        let (_, traj) = eq_6_41_trajectory(&sys, 0.05, 100.0);
        for w in output_weights() {
            output_moments(&sys.basis, &traj, &w).unwrap();
        }
    }
    assert!(start.elapsed().as_secs_f64() < 2.0, "{:?}", start.elapsed());
}

/// u of Eq 6-40 (standard parameter, order 5) from the random initial state
/// u(0) = 2 + 0.5ξ (the other states as Eq 6-41), over 0–60 s: its PC
/// coefficients and moments at every time.
fn random_start_u(
    dt_s: f64,
    horizon_s: f64,
) -> (
    ExpandedSystem,
    Vector,
    TimeGrid,
    Vec<Vec<f64>>,
    Vec<StateMoments>,
) {
    let sys = expanded(STANDARD, 5, Normalization::Monic);
    let x0 = initial::from_mean_std(&sys.basis, &EQ_6_41_X0, &[0.5, 0.0, 0.0, 0.0]).unwrap();
    let grid = TimeGrid::to_horizon(dt_s, horizon_s).unwrap();
    let traj = simulate_expanded(&sys, &x0, &grid, &InputHistory::Zero).unwrap();
    let u: Vec<Vec<f64>> = (0..=grid.n_steps)
        .map(|k| traj.state_coefficients(k, 0).to_vec())
        .collect();
    let moments = u
        .iter()
        .map(|c| statistics::moments(&sys.basis, c).unwrap())
        .collect();
    (sys, x0, grid, u, moments)
}

#[test]
fn surrogate_runs_leave_the_3_sigma_bounds_as_often_as_the_exact_germ_set_says() {
    use super::germ_sets::{
        expected_fraction_outside_band, paths_outside_band, probability_outside_band,
        surrogate_path,
    };
    use crate::probability::wilson_interval;
    let (sys, x0, grid, u, moments) = random_start_u(0.1, 60.0);
    let n = 4000;
    let germ = sample_germ(Family::Hermite, n, 52).unwrap();
    let surrogate = |xi: f64| surrogate_path(&sys.basis, &u, xi);
    let paths: Vec<Vec<f64>> = germ.iter().map(|&xi| surrogate(xi)).collect();
    let (outside, fraction) = paths_outside_band(&paths, &moments, 3.0);
    let normal = Family::Hermite.distribution();
    let exact = probability_outside_band(normal, surrogate, &moments, 3.0, 800).unwrap();
    // 99.9 % Wilson interval of the count against the exact probability.
    let ci = wilson_interval(outside as u64, n as u64, 3.29);
    assert!(
        ci.lower <= exact.probability && exact.probability <= ci.upper,
        "surrogate: {outside}/{n} outside, interval [{}, {}], exact {}",
        ci.lower,
        ci.upper,
        exact.probability
    );
    // Not Gaussian: at one time a Gaussian leaves ±3σ with 0.27 %; over the
    // window the surrogate's per-sample share is the germ integral.
    let expected = expected_fraction_outside_band(normal, surrogate, &moments, 3.0, 4000);
    assert!(
        (fraction - expected).abs() < 0.25 * expected + 2e-4,
        "share of samples outside {fraction} vs expected {expected}"
    );
    // The frozen model from the same x(0, ξ) is not what the bounds describe:
    // counted against them (the old Fig 5-2) it leaves them far more often
    // than the surrogate's exact probability allows.
    let model = eq_6_40(&PRINTED);
    let frozen = |xi: f64| {
        let phi = sys.basis.evaluate(xi);
        let terms = sys.n_terms();
        let mut x = Vector::from_fn(4, |i, _| {
            (0..terms).map(|k| x0[i * terms + k] * phi[k]).sum()
        });
        let step = crate::linsys::expm(&(model.a_at(STANDARD.value(xi)) * grid.dt_s));
        let mut path = vec![x[0]];
        for _ in 0..grid.n_steps {
            x = &step * &x;
            path.push(x[0]);
        }
        path
    };
    let frozen_paths: Vec<Vec<f64>> = germ.iter().map(|&xi| frozen(xi)).collect();
    let (frozen_outside, _) = paths_outside_band(&frozen_paths, &moments, 3.0);
    let frozen_ci = wilson_interval(frozen_outside as u64, n as u64, 3.29);
    assert!(
        frozen_ci.lower > exact.probability,
        "frozen: {frozen_outside}/{n} outside, interval [{}, {}], surrogate exact {}",
        frozen_ci.lower,
        frozen_ci.upper,
        exact.probability
    );
    let frozen_exact = probability_outside_band(normal, frozen, &moments, 3.0, 800).unwrap();
    let ci = wilson_interval(frozen_outside as u64, n as u64, 3.29);
    assert!(ci.lower <= frozen_exact.probability && frozen_exact.probability <= ci.upper);
}
