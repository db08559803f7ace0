//! The Eq 8-2 model, the Eq 8-9 gains, the Eq 8-10 PC closed loop and the
//! kinematics, against the analysis notes' independently verified numbers
//! (model: Eq 8-2 at I = 0 with B(3,1) = 3.798 and the L_r/N_p sign fix).

mod gen_mav;

use gen_mav::*;
use mavpc_numerics::control::*;
use mavpc_numerics::linsys::{eigen, Matrix, Vector};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn eq_8_2_rule_and_lateral_modes() {
    let model =
        lateral_parametric_model(&eq_6_40(), &eq_8_1(), &LateralModelOptions::default()).unwrap();
    // Printed Eq 8-2 slopes in the v column: 0.0219, 3.893, 0.0490.
    assert!((model.a[1][(4, 4)] - 0.02187).abs() < 1e-12);
    assert!((model.a[1][(5, 4)] - 3.893).abs() < 1e-12);
    assert!((model.a[1][(6, 4)] - 0.04904).abs() < 1e-12);
    assert_eq!(model.a[1].view((4, 5), (5, 4)).amax(), 0.0);
    // Sign-fixed lateral block: roll −20.83, Dutch roll −1.96 ± 8.31j,
    // spiral −0.347, heading 0 (analysis notes §3).
    let lateral = model.a[0].view((4, 4), (5, 5)).into_owned();
    let mut eig: Vec<_> = eigen(&lateral)
        .unwrap()
        .into_iter()
        .map(|m| m.eigenvalue)
        .collect();
    eig.sort_by(|x, y| x.re.total_cmp(&y.re));
    assert!((eig[0].re + 20.83).abs() < 0.01);
    assert!((eig[1].re + 1.96).abs() < 0.01 && (eig[1].im.abs() - 8.31).abs() < 0.01);
    assert!((eig[3].re + 0.347).abs() < 0.001);
    assert!(eig[4].norm() < 1e-9);
    // The printed signs give the unstable set {2.90, 0.507, 0, −14.25 ± 7.47j}.
    let printed = LateralModelOptions {
        flip_roll_yaw_coupling_signs: false,
        ..Default::default()
    };
    let model = lateral_parametric_model(&eq_6_40(), &eq_8_1(), &printed).unwrap();
    let lateral = model.a[0].view((4, 4), (5, 5)).into_owned();
    let max_re = eigen(&lateral)
        .unwrap()
        .iter()
        .map(|m| m.eigenvalue.re)
        .fold(f64::MIN, f64::max);
    assert!((max_re - 2.90).abs() < 0.01, "{max_re}");
}

#[test]
fn input_matrix_from_longitudinal_model_propagates_its_b() {
    let mut long = eq_6_40();
    long.b[0][(2, 0)] = 13.798; // Eq 6-40 as printed
    let opts = LateralModelOptions {
        input_matrix: InputMatrixSource::LongitudinalModel,
        ..Default::default()
    };
    let model = lateral_parametric_model(&long, &eq_8_1(), &opts).unwrap();
    assert_eq!(model.b[0][(2, 0)], 13.798);
    let default =
        lateral_parametric_model(&long, &eq_8_1(), &LateralModelOptions::default()).unwrap();
    assert_eq!(default.b[0][(2, 0)], 3.798);
}

#[test]
fn eq_8_9_gains_reproduced() {
    let g = reproducing_gains();
    assert!(
        g.care.relative_residual < 1e-12,
        "{}",
        g.care.relative_residual
    );
    // Analysis notes §3 (reproduced gains).
    let kff = [-2.1691e-08, -0.35025, 1.1736];
    #[rustfmt::skip]
    let k = [
        [-0.18095, -0.37349, 0.41490, 5.3246, 4.9598e-09, 6.3012e-09, -5.3578e-08, -2.0592e-08, -6.8479e-08],
        [-5.548e-09, -5.2239e-09, 1.303e-09, 4.7085e-08, 0.020113, -0.080133, -0.24323, -0.88966, -1.1403],
        [5.0542e-09, -7.2363e-09, 2.1196e-09, 9.9817e-08, -0.17235, -0.13221, 2.1215, 1.7545, 3.7480],
    ];
    for (i, &v) in kff.iter().enumerate() {
        assert!(rel(g.kff[i], v) < 1e-3, "Kff[{i}] = {} vs {v}", g.kff[i]);
    }
    for (i, row) in k.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            assert!(
                rel(g.k[(i, j)], v) < 1e-3,
                "K[{i},{j}] = {:e} vs {v:e}",
                g.k[(i, j)]
            );
        }
    }
    // A_supp's integral column is zero, so Kffᵀ R Kff = Q(1,1) = 1.5.
    let kff_norm2: f64 = g.kff.iter().map(|v| v * v).sum();
    assert!((kff_norm2 - 1.5).abs() < 1e-9);
    // Closed-loop eigenvalues −21.00, −5.267 ± 13.94j, −2.357 ± 8.373j, −0.690,
    // −0.331 ± 0.487j, −0.247 ± 1.004j.
    let expected = [
        (-21.00, 0.0),
        (-5.267, 13.94),
        (-5.267, -13.94),
        (-2.357, 8.373),
        (-2.357, -8.373),
        (-0.690, 0.0),
        (-0.331, 0.487),
        (-0.331, -0.487),
        (-0.247, 1.004),
        (-0.247, -1.004),
    ];
    for (re, im) in expected {
        let found = g.closed_loop_eigenvalues.iter().any(|l| {
            (l.re - re).abs() < 2e-3 * re.abs().max(1.0)
                && (l.im - im).abs() < 2e-3 * im.abs().max(1.0)
        });
        assert!(found, "closed-loop eigenvalue {re} + {im}j not found");
    }
}

/// Galerkin matrices for monic probabilists' Hermite He_0..He_p: ⟨φ_jφ_k⟩/⟨φ_k²⟩ = δ,
/// ⟨ξφ_jφ_k⟩/⟨φ_k²⟩ = 1 for k = j + 1 and j for k = j − 1.
fn hermite_galerkin_g1(n_terms: usize) -> Matrix {
    let mut g1 = Matrix::zeros(n_terms, n_terms);
    for j in 0..n_terms {
        if j + 1 < n_terms {
            g1[(j + 1, j)] = 1.0;
        }
        if j >= 1 {
            g1[(j - 1, j)] = j as f64;
        }
    }
    g1
}

#[test]
fn eq_8_10_pc_closed_loop_stability_needs_the_sign_fix() {
    // Analysis notes §3: p = 5, He, I ~ N(0, 1): max Re = −0.190 with the fix, +1.869 without.
    let gains = reproducing_gains();
    let n_terms = 6;
    let g1 = hermite_galerkin_g1(n_terms);
    let eye = Matrix::identity(n_terms, n_terms);
    for (flip, expected) in [(true, -0.190), (false, 1.869)] {
        let opts = LateralModelOptions {
            flip_roll_yaw_coupling_signs: flip,
            ..Default::default()
        };
        let model = lateral_parametric_model(&eq_6_40(), &eq_8_1(), &opts).unwrap();
        let a_pc = model.a[0].kronecker(&eye) + model.a[1].kronecker(&g1);
        let b_pc = model.b[0].kronecker(&eye);
        let closed = pc_closed_loop_matrix(&a_pc, &b_pc, n_terms, &gains).unwrap();
        let max_re = closed_loop_eigenvalues(&closed)
            .unwrap()
            .iter()
            .map(|l| l.re)
            .fold(f64::MIN, f64::max);
        assert!((max_re - expected).abs() < 2e-3, "flip {flip}: {max_re}");
    }
}

#[test]
fn kinematics_match_numerical_jacobian_of_eq_3_49_3_50() {
    let reference = ReferenceFlight {
        u0_m_s: 12.75,
        w0_m_s: 2.52,
        theta0_rad: 0.1,
    };
    // Eq 3-49/3-50 as functions of (u, v, w, θ, φ, ψ).
    let xdot = |s: [f64; 6]| {
        let [u, v, w, th, ph, ps] = s;
        u * th.cos() * ps.cos()
            + v * (ph.sin() * th.sin() * ps.cos() - ph.cos() * ps.sin())
            + w * (ph.cos() * th.sin() * ps.cos() + ph.sin() * ps.sin())
    };
    let ydot = |s: [f64; 6]| {
        let [u, v, w, th, ph, ps] = s;
        u * th.cos() * ps.sin()
            + v * (ph.sin() * th.sin() * ps.sin() + ph.cos() * ps.cos())
            + w * (ph.cos() * th.sin() * ps.sin() - ph.sin() * ps.cos())
    };
    let trim = [
        reference.u0_m_s,
        0.0,
        reference.w0_m_s,
        reference.theta0_rad,
        0.0,
        0.0,
    ];
    let base = eq_8_1();
    let model = append_position_kinematics(&base, &reference).unwrap();
    let names = ["u", "v", "w", "theta", "phi", "psi"];
    let (xr, yr) = (model.n_states() - 2, model.n_states() - 1);
    for (k, name) in names.iter().enumerate() {
        let h = 1e-6;
        let (mut sp, mut sm) = (trim, trim);
        sp[k] += h;
        sm[k] -= h;
        let col = model.state_index(name).unwrap();
        assert!(
            (model.a[(xr, col)] - (xdot(sp) - xdot(sm)) / (2.0 * h)).abs() < 1e-8,
            "x row, {name}"
        );
        assert!(
            (model.a[(yr, col)] - (ydot(sp) - ydot(sm)) / (2.0 * h)).abs() < 1e-8,
            "y row, {name}"
        );
    }
    assert!((model.b[(xr, 3)] - xdot(trim)).abs() < 1e-12);
    assert_eq!(model.b[(yr, 3)], 0.0);
}

#[test]
fn heading_step_is_tracked_without_steady_state_error() {
    let gains = reproducing_gains();
    let model =
        lateral_parametric_model(&eq_6_40(), &eq_8_1(), &LateralModelOptions::default()).unwrap();
    let closed = tracking_closed_loop(&model.at(1.0), &gains).unwrap();
    let grid = TimeGrid {
        start_s: 0.0,
        dt_s: 0.05,
        n_steps: 1200,
    };
    let step = InputSignal::PiecewiseLinear {
        times_s: vec![0.0, 0.05],
        values: vec![0.0, 0.2],
    };
    let sim = DiscreteSimulation::new(&closed, &[step], &grid).unwrap();
    let xs = sim.run(&Vector::zeros(10));
    let psi = closed.state_index("psi").unwrap();
    assert!((xs.last().unwrap()[psi] - 0.2).abs() < 1e-6);
}

/// The parametric closed loop with positions is exactly linear in I and equals
/// the Fig 8-1 loop with the Eq 3-56 kinematics at every I; its PC expansion
/// contains the Eq 8-10 closed loop (Kronecker gains, expanded integrator) as
/// the block of the non-position states.
#[test]
fn parametric_tracking_loop_is_the_closed_loop_at_every_intensity() {
    use mavpc_numerics::polychaos::{expand, Basis, Family, Normalization, RandomParameter};
    let gains = reproducing_gains();
    let plant =
        lateral_parametric_model(&eq_6_40(), &eq_8_1(), &LateralModelOptions::default()).unwrap();
    let loop_model = parametric_tracking_loop(&plant, &gains, &REFERENCE).unwrap();
    assert_eq!(loop_model.a.len(), 2);
    for intensity in [-2.5, 0.0, 1.0, 3.0] {
        let direct = append_position_kinematics(
            &tracking_closed_loop(&plant.at(intensity), &gains).unwrap(),
            &REFERENCE,
        )
        .unwrap();
        let at = loop_model.at(intensity);
        assert_eq!(at.states, direct.states);
        assert!((&at.a - &direct.a).amax() < 1e-12, "I = {intensity}");
        assert_eq!(at.b, direct.b);
    }
    let n_terms = 6;
    let basis = Basis::new(Family::Hermite, n_terms - 1, Normalization::Monic).unwrap();
    let parameter = RandomParameter {
        center: 0.0,
        scale: 1.0,
    };
    let expanded = expand(&loop_model, &basis, &parameter).unwrap();
    let plant_pc = expand(&plant, &basis, &parameter).unwrap();
    let eq_8_10 = pc_closed_loop_matrix(
        &plant_pc.state_space.a,
        &plant_pc.coefficient_input_matrix,
        n_terms,
        &gains,
    )
    .unwrap();
    let k = eq_8_10.nrows();
    assert_eq!(k, 60);
    assert!((expanded.state_space.a.view((0, 0), (k, k)) - &eq_8_10).amax() < 1e-12);
}
