//! Modal analysis of the parametric longitudinal model over turbulence
//! intensity (Sec 6.3, 6.4.2–6.4.3): eigenvalues tracked continuously along
//! the parameter, mode shapes relative to θ, and the intensity at which the
//! phugoid splits into two real roots.

use super::{min_cost_assignment, LongitudinalError, LongitudinalStates};
use mavpc_numerics::linsys::{eigen, Complex, Matrix, Mode, ParametricStateSpace};
use serde::{Deserialize, Serialize};

/// Eigenpairs of A(p) at each of `parameters`, grouped into branches that are
/// continuous in p (result: branch-major, `branches[k][j]` at `parameters[j]`).
///
/// Eigenvalue solvers return roots in an order that changes with p (linsys
/// sorts by imaginary part, so two modes whose frequencies cross swap places).
/// Each new set is therefore matched to the branches by a minimum-cost
/// assignment of |λ_new − λ_predicted|², the prediction extrapolating each
/// branch linearly from its last two points; this keeps branches through
/// near-crossings and through the coalescence of a complex pair into two real
/// roots (where the two members are symmetric, so either continuation is
/// continuous).
pub fn track_modes(
    parameters: &[f64],
    a_at: impl Fn(f64) -> Matrix,
) -> Result<Vec<Vec<Mode>>, LongitudinalError> {
    let mut branches: Vec<Vec<Mode>> = Vec::new();
    for (j, &p) in parameters.iter().enumerate() {
        let modes = eigen(&a_at(p)).map_err(|message| LongitudinalError::Eigen {
            parameter: p,
            message,
        })?;
        if j == 0 {
            branches = modes.into_iter().map(|m| vec![m]).collect();
            continue;
        }
        let predicted: Vec<Complex> = branches
            .iter()
            .map(|b| {
                let last = b[j - 1].eigenvalue;
                if j < 2 {
                    return last;
                }
                let (p1, p2) = (parameters[j - 1], parameters[j - 2]);
                let slope = (last - b[j - 2].eigenvalue) / (p1 - p2);
                last + slope * (p - p1)
            })
            .collect();
        let cost: Vec<Vec<f64>> = predicted
            .iter()
            .map(|pred| {
                modes
                    .iter()
                    .map(|m| (m.eigenvalue - pred).norm_sqr())
                    .collect()
            })
            .collect();
        let assigned = min_cost_assignment(&cost);
        let mut modes: Vec<Option<Mode>> = modes.into_iter().map(Some).collect();
        for (branch, &i) in branches.iter_mut().zip(&assigned) {
            branch.push(modes[i].take().expect("an assignment is a permutation"));
        }
    }
    Ok(branches)
}

/// A state's oscillation relative to θ in one mode (Sec 6.3.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RelativeComponent {
    /// |x/θ| (u in (m/s)/rad, α in rad/rad, q in (rad/s)/rad).
    pub magnitude: f64,
    /// arg(x/θ) in [0°, 360°): the phase by which the state leads θ.
    pub phase_lead_deg: f64,
}

/// Relative magnitude and phase of u, α and q with respect to θ
/// (Tables 6-1…6-4, Figs 6-3…6-5 and 6-8…6-10).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeShape {
    pub u: RelativeComponent,
    pub alpha: RelativeComponent,
    pub q: RelativeComponent,
}

/// The shape of `mode` relative to θ, with α = w/U0 (Eq 6-30 at small
/// angles; the tables use U0 = `flight_speed_m_s`). An oscillatory mode is
/// described by its member with Im λ ≥ 0 (the conjugate member has the
/// conjugate shape), so both branches of a pair give the same shape and
/// q/θ = λ gives the q phase as arg λ.
pub fn mode_shape(mode: &Mode, states: &LongitudinalStates, flight_speed_m_s: f64) -> ModeShape {
    let v = |i: usize| {
        let x = mode.vector[i];
        if mode.eigenvalue.im < 0.0 {
            x.conj()
        } else {
            x
        }
    };
    let theta = v(states.theta);
    let relative = |x: Complex| {
        let r = x / theta;
        RelativeComponent {
            magnitude: r.norm(),
            phase_lead_deg: r.arg().to_degrees().rem_euclid(360.0),
        }
    };
    ModeShape {
        u: relative(v(states.u)),
        alpha: relative(v(states.w) / flight_speed_m_s),
        q: relative(v(states.q)),
    }
}

/// A phase series without wrap-around jumps: a step of more than 270°
/// between neighbours is a crossing of the 0°/360° cut and is undone by whole
/// turns; smaller steps are kept, so a genuine 180° flip (a component, or θ,
/// passing through zero, as past the phugoid split) stays a flip. The first
/// value is kept.
pub fn unwrap_phase_deg(phases_deg: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(phases_deg.len());
    for &p in phases_deg {
        let next = match out.last() {
            Some(&prev) if (p - prev).abs() > 270.0 => p + 360.0 * ((prev - p) / 360.0).round(),
            _ => p,
        };
        out.push(next);
    }
    out
}

/// The longitudinal modes the dissertation follows along I.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeRole {
    /// Either member of the short-period pair.
    ShortPeriod,
    /// The phugoid branch that becomes the divergent real root past the split
    /// (Figs 6-4/6-9); before the split it is one member of the phugoid pair.
    PhugoidDivergent,
    /// The phugoid branch that becomes the convergent real root (Figs 6-5/6-10).
    PhugoidConvergent,
}

/// One continuous eigenvalue branch with its mode shapes.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackedBranch {
    pub role: ModeRole,
    pub eigenvalues: Vec<Complex>,
    pub shapes: Vec<ModeShape>,
}

/// The four longitudinal branches over a sweep of turbulence intensity.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalSweep {
    /// Turbulence intensity I in % (physical, not the model's deviation).
    pub intensity_pct: Vec<f64>,
    /// Short-period pair first (the member with Im λ > 0 at the start first),
    /// then the divergent and the convergent phugoid branch.
    pub branches: Vec<TrackedBranch>,
}

impl ModalSweep {
    /// The first branch with `role` (for the short period: its member with
    /// Im λ > 0 at the start of the sweep).
    pub fn branch(&self, role: ModeRole) -> &TrackedBranch {
        self.branches
            .iter()
            .find(|b| b.role == role)
            .expect("a modal sweep has every role")
    }
}

/// Eigen-analysis of a four-state longitudinal model at every intensity of
/// `intensity_pct` (physical intensity; the model's parameter is I minus its
/// reference), with the branches tracked by [`track_modes`] and labelled: the
/// pair of largest |λ| at the first intensity is the short period (it must be
/// oscillatory), the other two are the phugoid; of those, the branch with the
/// larger real part at the last intensity is the one that "becomes divergent".
pub fn modal_sweep(
    model: &ParametricStateSpace,
    intensity_pct: &[f64],
    flight_speed_m_s: f64,
) -> Result<ModalSweep, LongitudinalError> {
    let states = LongitudinalStates::of(&model.states)?;
    if model.states.len() != 4 {
        return Err(LongitudinalError::Modes {
            what: "modal sweep",
            message: format!(
                "expected the four longitudinal states u, w, q, theta, got {}",
                model.states.len()
            ),
        });
    }
    if intensity_pct.is_empty() || !(flight_speed_m_s.is_finite() && flight_speed_m_s > 0.0) {
        return Err(LongitudinalError::Modes {
            what: "modal sweep",
            message: format!(
                "expected at least one intensity and a positive flight speed, got {} intensities and {flight_speed_m_s} m/s",
                intensity_pct.len()
            ),
        });
    }
    let reference = model.parameter_reference;
    let tracked = track_modes(intensity_pct, |i| model.a_at(i - reference))?;
    let roles = branch_roles(&tracked, intensity_pct[0])?;
    let branches = roles
        .iter()
        .map(|&(k, role)| TrackedBranch {
            role,
            eigenvalues: tracked[k].iter().map(|m| m.eigenvalue).collect(),
            shapes: tracked[k]
                .iter()
                .map(|m| mode_shape(m, &states, flight_speed_m_s))
                .collect(),
        })
        .collect();
    Ok(ModalSweep {
        intensity_pct: intensity_pct.to_vec(),
        branches,
    })
}

/// The role of each tracked branch, short-period pair first: the pair of
/// largest |λ| at the first intensity (`first_intensity_pct`, where it must be
/// oscillatory), then the phugoid branch with the larger real part at the last
/// intensity (the divergent one), then the other.
fn branch_roles(
    tracked: &[Vec<Mode>],
    first_intensity_pct: f64,
) -> Result<[(usize, ModeRole); 4], LongitudinalError> {
    let mut order: Vec<usize> = (0..tracked.len()).collect();
    // Largest |λ| first, then Im λ > 0 first (deterministic).
    order.sort_by(|&x, &y| {
        let (a, b) = (tracked[x][0].eigenvalue, tracked[y][0].eigenvalue);
        b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im))
    });
    let start = |k: usize| tracked[order[k]][0].eigenvalue;
    if start(0).im == 0.0 || start(1).im == 0.0 {
        return Err(LongitudinalError::Modes {
            what: "modal sweep",
            message: format!(
                "expected an oscillatory short-period pair at I = {first_intensity_pct} %, the largest roots are {} and {}",
                start(0),
                start(1)
            ),
        });
    }
    let last = |k: usize| {
        *tracked[order[k]]
            .last()
            .map(|m| &m.eigenvalue)
            .expect("a sample")
    };
    let (divergent, convergent) = {
        let (a, b) = (last(2), last(3));
        if a.re > b.re || (a.re == b.re && a.im >= b.im) {
            (order[2], order[3])
        } else {
            (order[3], order[2])
        }
    };
    Ok([
        (order[0], ModeRole::ShortPeriod),
        (order[1], ModeRole::ShortPeriod),
        (divergent, ModeRole::PhugoidDivergent),
        (convergent, ModeRole::PhugoidConvergent),
    ])
}

/// d = (λa − λb)² for the phugoid pair of `a` (its two eigenvalues of smallest
/// modulus), computed from the pair's sum and product, which stay accurate
/// where the pair coalesces (the individual roots of a double root do not):
/// d = −4ω_d² < 0 for an oscillatory pair, d > 0 for two real roots.
/// Returns d and the pair's mean (λa + λb)/2 (the double root where d = 0).
pub fn phugoid_discriminant(a: &Matrix) -> Result<(f64, Complex), String> {
    let mut roots: Vec<Complex> = eigen(a)?.into_iter().map(|m| m.eigenvalue).collect();
    if roots.len() < 2 {
        return Err(format!(
            "expected at least two eigenvalues, got {}",
            roots.len()
        ));
    }
    roots.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let (sum, product) = (roots[0] + roots[1], roots[0] * roots[1]);
    Ok(((sum * sum - product * 4.0).re, sum / 2.0))
}

/// Where the phugoid pair becomes two real roots.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhugoidSplit {
    /// Turbulence intensity of the split (physical, %).
    pub intensity_pct: f64,
    /// The double real root there (1/s).
    pub double_root_per_s: f64,
}

/// The smallest intensity in [`from_pct`, `to_pct`] at which the phugoid pair
/// of the model splits into two real roots, or `None` if it stays oscillatory.
/// A scan in steps of `bracket_step_pct` only brackets the sign change of
/// [`phugoid_discriminant`]; the split itself is then found by bisection to
/// 1e-12 % (the discriminant is smooth and changes sign at the split).
pub fn find_phugoid_split(
    model: &ParametricStateSpace,
    from_pct: f64,
    to_pct: f64,
    bracket_step_pct: f64,
) -> Result<Option<PhugoidSplit>, LongitudinalError> {
    if !(bracket_step_pct > 0.0 && from_pct.is_finite() && to_pct.is_finite()) {
        return Err(LongitudinalError::InvalidValue {
            what: "the split-search bracket step",
            expected: "positive, with a finite range",
            value: bracket_step_pct,
        });
    }
    let d = |i: f64| {
        phugoid_discriminant(&model.a_at(i - model.parameter_reference)).map_err(|message| {
            LongitudinalError::Eigen {
                parameter: i,
                message,
            }
        })
    };
    let mut lo = from_pct;
    let (d_lo, _) = d(lo)?;
    if d_lo >= 0.0 {
        return Ok(None);
    }
    let mut step = 1usize;
    let hi = loop {
        let i = (from_pct + step as f64 * bracket_step_pct).min(to_pct);
        if d(i)?.0 >= 0.0 {
            break i;
        }
        if i >= to_pct {
            return Ok(None);
        }
        lo = i;
        step += 1;
    };
    let mut hi = hi;
    for _ in 0..200 {
        if hi - lo <= 1e-12 * hi.abs().max(1.0) {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if d(mid)?.0 < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let at = 0.5 * (lo + hi);
    Ok(Some(PhugoidSplit {
        intensity_pct: at,
        double_root_per_s: d(at)?.1.re,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_numerics::linsys::Signal;

    /// Two oscillatory modes whose frequencies cross at p = 0.5 while their
    /// dampings differ: sorting by frequency swaps them, tracking must not.
    fn crossing(p: f64) -> Matrix {
        let (s1, w1, s2, w2) = (-0.1, 1.0 + p, -0.3, 1.5 - p);
        #[rustfmt::skip]
        let a = Matrix::from_row_slice(4, 4, &[
            s1, w1, 0.0, 0.0,
            -w1, s1, 0.0, 0.0,
            0.0, 0.0, s2, w2,
            0.0, 0.0, -w2, s2,
        ]);
        // A fixed similarity transform couples the states without changing
        // the eigenvalues.
        let t = Matrix::from_fn(4, 4, |i, j| {
            if i == j {
                1.0
            } else {
                0.2 * (i + 2 * j) as f64 / 7.0
            }
        });
        &t * a * t.try_inverse().expect("invertible")
    }

    #[test]
    fn tracking_keeps_modes_through_a_frequency_crossing() {
        let p: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
        let branches = track_modes(&p, crossing).unwrap();
        assert_eq!(branches.len(), 4);
        for b in &branches {
            let re0 = b[0].eigenvalue.re;
            // Each branch keeps its damping (real part) and changes its
            // frequency linearly: no jumps.
            for (j, m) in b.iter().enumerate() {
                assert!(
                    (m.eigenvalue.re - re0).abs() < 1e-9,
                    "branch jumped at p = {}",
                    p[j]
                );
            }
            for w in b.windows(3) {
                let second = w[0].eigenvalue - w[1].eigenvalue * 2.0 + w[2].eigenvalue;
                assert!(second.norm() < 1e-9);
            }
        }
        // The plain solver order does swap the two upper modes at the crossing.
        let upper_re = |p: f64| eigen(&crossing(p)).unwrap()[0].eigenvalue.re;
        assert!((upper_re(0.2) - upper_re(0.8)).abs() > 0.1);
    }

    #[test]
    fn unwrapping_removes_only_full_turns() {
        let u = unwrap_phase_deg(&[350.0, 355.0, 2.0, 10.0, 190.0, 185.0, 5.0]);
        assert_eq!(u, vec![350.0, 355.0, 362.0, 370.0, 190.0, 185.0, 5.0]);
        assert_eq!(unwrap_phase_deg(&[10.0, 355.0, 5.0]), vec![10.0, -5.0, 5.0]);
    }

    /// A 4-state model whose "phugoid" block is s² + 2ζω s + ω² with
    /// ζ = 0.1 + 0.1·I: the pair becomes real at ζ = 1, i.e. I = 9 exactly.
    fn synthetic_phugoid() -> ParametricStateSpace {
        let omega: f64 = 0.8;
        let block = |zeta: f64| {
            Matrix::from_row_slice(2, 2, &[0.0, 1.0, -omega * omega, -2.0 * zeta * omega])
        };
        let embed = |ph: Matrix, sp: Matrix| {
            let mut a = Matrix::zeros(4, 4);
            a.view_mut((0, 0), (2, 2)).copy_from(&ph);
            a.view_mut((2, 2), (2, 2)).copy_from(&sp);
            a
        };
        let sp = Matrix::from_row_slice(2, 2, &[0.0, 1.0, -200.0, -8.0]);
        let a0 = embed(block(0.1), sp);
        let a1 = embed(block(0.1) - block(0.0), Matrix::zeros(2, 2));
        ParametricStateSpace {
            states: ["u", "w", "q", "theta"]
                .iter()
                .map(|n| Signal::new(n, "1"))
                .collect(),
            inputs: vec![],
            parameter: Signal::new("turbulence_intensity", "%"),
            parameter_reference: 0.0,
            a: vec![a0, a1],
            b: vec![Matrix::zeros(4, 0)],
        }
    }

    #[test]
    fn split_is_found_by_root_finding_to_full_precision() {
        let m = synthetic_phugoid();
        // A coarse bracket step far from the split still gives it to 1e-9.
        let split = find_phugoid_split(&m, 0.0, 20.0, 0.7).unwrap().unwrap();
        assert!(
            (split.intensity_pct - 9.0).abs() < 1e-9,
            "{}",
            split.intensity_pct
        );
        assert!((split.double_root_per_s + 0.8).abs() < 1e-6);
        assert!(find_phugoid_split(&m, 0.0, 8.0, 0.5).unwrap().is_none());
    }

    #[test]
    fn sweep_labels_and_continues_through_the_split() {
        let m = synthetic_phugoid();
        let i: Vec<f64> = (0..=1200).map(|k| k as f64 * 0.01).collect();
        let s = modal_sweep(&m, &i, 13.0).unwrap();
        let div = s.branch(ModeRole::PhugoidDivergent);
        let conv = s.branch(ModeRole::PhugoidConvergent);
        // Past the split the divergent branch is the larger real root.
        let end = i.len() - 1;
        assert!(div.eigenvalues[end].re > conv.eigenvalues[end].re);
        assert_eq!(div.eigenvalues[end].im, 0.0);
        // Continuity: no step larger than the square-root growth allows.
        for b in [div, conv] {
            for w in b.eigenvalues.windows(2) {
                assert!((w[1] - w[0]).norm() < 0.1);
            }
        }
        let sp = s.branch(ModeRole::ShortPeriod);
        assert!(sp.eigenvalues[0].im > 0.0);
    }

    /// Eq 6-38 from the printed Table 4-13 and reference set S4, and its
    /// tangent at 3.5 % (Eq 6-40).
    fn printed_models() -> (ParametricStateSpace, ParametricStateSpace) {
        use super::super::scaling::tests::{eq_6_36, printed_table_4_13, s4};
        use super::super::{scale_avl_model, tangent_linearization, ScalingConventions};
        let q = scale_avl_model(
            &eq_6_36(),
            &printed_table_4_13(),
            &s4(),
            &ScalingConventions::default(),
        )
        .unwrap()
        .model;
        let l = tangent_linearization(&q, 3.5, Signal::new("turbulence_intensity_deviation", "%"))
            .unwrap();
        (q, l)
    }

    /// Eq 6-40 as printed (with the AVL B; only A matters here).
    fn printed_eq_6_40() -> ParametricStateSpace {
        #[rustfmt::skip]
        let a0 = Matrix::from_row_slice(4, 4, &[
            -0.02798, 1.045, -2.515, -9.81,
            -1.216, -3.250, 12.31, 0.0,
            0.6060, -15.97, -6.222, 0.0,
            0.0, 0.0, 1.0, 0.0,
        ]);
        #[rustfmt::skip]
        let a1 = Matrix::from_row_slice(4, 4, &[
            0.003352, -0.1107, 0.0, 0.0,
            0.1292, 0.2448, 0.0, 0.0,
            -0.03324, 0.5494, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0,
        ]);
        let (q, _) = printed_models();
        ParametricStateSpace {
            parameter: Signal::new("turbulence_intensity_deviation", "%"),
            parameter_reference: 3.5,
            a: vec![a0, a1],
            ..q
        }
    }

    #[test]
    fn phugoid_split_of_the_reference_models() {
        // Analysis notes: 7.346 % for Eq 6-38 (set S4) and 13.10 % for Eq 6-40
        // (as printed; its unrounded S4 tangent splits at 13.09 %).
        let (q, l) = printed_models();
        let sq = find_phugoid_split(&q, 0.0, 20.0, 0.01).unwrap().unwrap();
        let sp = find_phugoid_split(&printed_eq_6_40(), 0.0, 20.0, 0.01)
            .unwrap()
            .unwrap();
        let sl = find_phugoid_split(&l, 0.0, 20.0, 0.01).unwrap().unwrap();
        assert!(
            (sq.intensity_pct - 7.346).abs() < 5e-4,
            "{}",
            sq.intensity_pct
        );
        assert!(
            (sp.intensity_pct - 13.10).abs() < 5e-3,
            "{}",
            sp.intensity_pct
        );
        assert!(
            (sl.intensity_pct - 13.10).abs() < 0.01,
            "{}",
            sl.intensity_pct
        );
        // Just below each split the pair is oscillatory, just above it is real.
        let im = |m: &ParametricStateSpace, i: f64| {
            let a = m.a_at(i - m.parameter_reference);
            let mut r: Vec<Complex> = eigen(&a)
                .unwrap()
                .into_iter()
                .map(|x| x.eigenvalue)
                .collect();
            r.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
            r[0].im.abs().max(r[1].im.abs())
        };
        for (m, s) in [(&q, sq), (&l, sl)] {
            assert!(im(m, s.intensity_pct - 1e-6) > 0.0);
            assert_eq!(im(m, s.intensity_pct + 1e-6), 0.0);
        }
    }

    /// Characteristic-polynomial coefficients of a 4×4 matrix by the
    /// Faddeev–LeVerrier recursion (independent of any eigen-solver):
    /// det(sI − A) = s⁴ + c[0]s³ + c[1]s² + c[2]s + c[3].
    fn characteristic_polynomial(a: &Matrix) -> [f64; 4] {
        let n = 4;
        let mut m = Matrix::identity(n, n);
        let mut c = [0.0; 4];
        for k in 1..=n {
            let am = a * &m;
            c[k - 1] = -am.trace() / k as f64;
            m = am + Matrix::identity(n, n) * c[k - 1];
        }
        c
    }

    #[test]
    fn eigenvalues_agree_with_independent_methods() {
        let (q, l) = printed_models();
        for model in [&q, &l] {
            for i in [0.0, 1.0, 3.5, 5.0, 7.0, 7.5, 10.0] {
                let a = model.a_at(i - model.parameter_reference);
                let mut ours: Vec<Complex> = eigen(&a)
                    .unwrap()
                    .into_iter()
                    .map(|m| m.eigenvalue)
                    .collect();
                // nalgebra's Schur-based eigenvalues (a second library).
                let mut theirs: Vec<Complex> = a.complex_eigenvalues().iter().copied().collect();
                let key =
                    |x: &Complex, y: &Complex| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im));
                ours.sort_by(key);
                theirs.sort_by(key);
                for (x, y) in ours.iter().zip(&theirs) {
                    assert!(
                        (x - y).norm() < 1e-9 * (1.0 + x.norm()),
                        "I = {i}: {x} vs {y}"
                    );
                }
                // Roots of the characteristic polynomial: |p(λ)| small relative
                // to the size of its terms.
                let c = characteristic_polynomial(&a);
                for x in &ours {
                    let terms = [
                        x.powi(4),
                        x.powi(3) * c[0],
                        x.powi(2) * c[1],
                        x * c[2],
                        Complex::new(c[3], 0.0),
                    ];
                    let value: Complex = terms.iter().sum();
                    let size: f64 = terms.iter().map(|t| t.norm()).sum();
                    assert!(value.norm() < 1e-12 * size, "I = {i}: p({x}) = {value}");
                }
            }
        }
    }

    #[test]
    fn reference_sweep_is_continuous_and_labelled() {
        let (q, _) = printed_models();
        let i: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
        let s = modal_sweep(&q, &i, 13.0).unwrap();
        // Steps stay small (a mislabelled root would jump by ≥ 1.8, twice the
        // phugoid frequency, or by ≈ 14 between modes); only at the split do
        // the roots move like √(I − I*).
        let split = find_phugoid_split(&q, 0.0, 20.0, 0.01)
            .unwrap()
            .unwrap()
            .intensity_pct;
        for b in &s.branches {
            for (k, w) in b.eigenvalues.windows(2).enumerate() {
                let near_split = (i[k] - split).abs() < 0.2;
                let bound = if near_split { 0.1 } else { 0.02 };
                assert!(
                    (w[1] - w[0]).norm() < bound,
                    "{:?} jumps from {} to {}",
                    b.role,
                    w[0],
                    w[1]
                );
            }
        }
        let sp = s.branch(ModeRole::ShortPeriod);
        assert!(sp.eigenvalues.iter().all(|l| l.norm() > 10.0 && l.im > 0.0));
        // Past the 7.346 % split: one divergent, one convergent real root.
        let end = i.len() - 1;
        let div = s.branch(ModeRole::PhugoidDivergent).eigenvalues[end];
        let conv = s.branch(ModeRole::PhugoidConvergent).eigenvalues[end];
        assert!(div.re > 0.0 && conv.re < 0.0 && div.im == 0.0 && conv.im == 0.0);
    }

    #[test]
    fn nominal_shapes_match_tables_6_1_to_6_4() {
        // Parameterized columns of Tables 6-1…6-4 from the printed Eq 6-40 at
        // Ĩ = 0 with α = w/13: within one unit of the last printed digit,
        // except the SP α magnitude (0.98943 for 0.9891) and the phugoid α
        // phase (8.691 for 8.655), which the analysis notes find as well.
        let l = printed_eq_6_40();
        let states = LongitudinalStates::of(&l.states).unwrap();
        let mut modes: Vec<Mode> = eigen(&l.a_at(0.0))
            .unwrap()
            .into_iter()
            .filter(|m| m.eigenvalue.im > 0.0)
            .collect();
        modes.sort_by(|x, y| y.eigenvalue.norm().total_cmp(&x.eigenvalue.norm()));
        let sp = mode_shape(&modes[0], &states, 13.0);
        let ph = mode_shape(&modes[1], &states, 13.0);
        let check = |got: f64, printed: f64, unit: f64| {
            assert!((got - printed).abs() <= unit, "{got} vs {printed}")
        };
        check(sp.u.magnitude, 2.427, 1e-3);
        check(sp.alpha.magnitude, 0.98943, 1e-4);
        check(sp.q.magnitude, 14.71, 1e-2);
        check(sp.u.phase_lead_deg, 186.6, 0.1);
        check(sp.alpha.phase_lead_deg, 11.79, 1e-2);
        check(sp.q.phase_lead_deg, 108.3, 0.1);
        check(ph.u.magnitude, 9.921, 1e-3);
        check(ph.alpha.magnitude, 0.0042, 1e-4);
        check(ph.q.magnitude, 0.9846, 1e-4);
        check(ph.u.phase_lead_deg, 98.49, 1e-2);
        check(ph.alpha.phase_lead_deg, 8.691, 2e-3);
        check(ph.q.phase_lead_deg, 97.68, 1e-2);
    }
}
