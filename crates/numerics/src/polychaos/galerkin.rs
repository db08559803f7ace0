//! Galerkin projection of a linear parametric model (Eq 5-16…5-20) and the
//! expansion of feedback gains (Eq 8-10).

use super::{Basis, PolyChaosError, RandomParameter};
use crate::linsys::{serde_matrix, Matrix, ParametricStateSpace, Signal, StateSpace};
use serde::{Deserialize, Serialize};

/// The deterministic model of the PC coefficients of a random linear model.
///
/// States are ordered state-major: physical state i, order k sits at index
/// i(p + 1) + k, named `<state>_<k>` (`u_0 … u_5, w_0 …`), so for 4 states and
/// p = 5 the 19th state is θ_0, as Section 6.5.5 says. That ordering is
/// A_pc = Σ_d kron(A_d, G_d), with A(ξ) = Σ_d ξ^d A_d and G_d the basis's
/// Galerkin operators.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExpandedSystem {
    pub basis: Basis,
    pub parameter: RandomParameter,
    pub physical_states: Vec<Signal>,
    pub physical_inputs: Vec<Signal>,
    /// ẋ_pc = A_pc x_pc + B_pc u for *deterministic* inputs u (the m physical
    /// inputs): B_pc = Σ_d kron(B_d, G_d e_0), i.e. the projection of B(ξ)u.
    pub state_space: StateSpace,
    /// n(p+1) × m(p+1) input matrix Σ_d kron(B_d, G_d) for inputs that are
    /// themselves expanded (input-major: input l, order k at l(p+1) + k), as
    /// for state feedback u = −K x(ξ) (Eq 5-20, Eq 8-10).
    #[serde(with = "serde_matrix")]
    pub coefficient_input_matrix: Matrix,
}

/// Galerkin projection of ẋ = A(p)x + B(p)u with p = c + s·ξ (Eq 5-16…5-20).
///
/// The model's A(p), B(p) (any degree) are re-expanded in ξ, and row block k
/// of the projected equations is ⟨(A(ξ)x(ξ) + B(ξ)u) φ_k⟩ / ⟨φ_k²⟩. This is
/// Eq 5-17…5-19 with two corrections: Eq 5-17 divides by ⟨Δ²⟩ where
/// ⟨φ_k²⟩ is meant, and the index pattern of Eq 5-18 is garbled in print
/// (its first column repeats e_{1k1}). Working per monomial ξ^d instead of
/// first projecting A(ξ) on φ_k keeps the projection exact also when the
/// degree of A(ξ) exceeds p (Eq 5-17 would truncate A(ξ) first).
pub fn expand(
    model: &ParametricStateSpace,
    basis: &Basis,
    parameter: &RandomParameter,
) -> Result<ExpandedSystem, PolyChaosError> {
    let (n, m) = (model.states.len(), model.inputs.len());
    check_shapes("parametric A", &model.a, n, n)?;
    check_shapes("parametric B", &model.b, n, m)?;
    if model.a.is_empty() {
        return Err(PolyChaosError::InvalidArgument {
            what: "parametric model",
            reason: "A(p) has no coefficient matrices; expected at least A_0".into(),
        });
    }
    let terms = basis.n_terms();
    let a_in_germ = parameter.coefficients_in_germ(&model.a);
    let b_in_germ = parameter.coefficients_in_germ(&model.b);
    let mut a = Matrix::zeros(n * terms, n * terms);
    for (d, ad) in a_in_germ.iter().enumerate() {
        a += ad.kronecker(&basis.galerkin_operator(d)?);
    }
    let mut b_coefficients = Matrix::zeros(n * terms, m * terms);
    let mut b_deterministic = Matrix::zeros(n * terms, m);
    for (d, bd) in b_in_germ.iter().enumerate() {
        let g = basis.galerkin_operator(d)?;
        b_coefficients += bd.kronecker(&g);
        b_deterministic += bd.kronecker(&g.column(0));
    }
    let states = expanded_signals(&model.states, terms);
    let state_space =
        StateSpace::new(states, model.inputs.clone(), a, b_deterministic).map_err(|reason| {
            PolyChaosError::InvalidArgument {
                what: "expanded state space",
                reason,
            }
        })?;
    Ok(ExpandedSystem {
        basis: basis.clone(),
        parameter: *parameter,
        physical_states: model.states.clone(),
        physical_inputs: model.inputs.clone(),
        state_space,
        coefficient_input_matrix: b_coefficients,
    })
}

/// `<name>_<k>` for k = 0…p, signal-major.
pub fn expanded_signals(signals: &[Signal], terms: usize) -> Vec<Signal> {
    signals
        .iter()
        .flat_map(|s| (0..terms).map(move |k| Signal::new(&format!("{}_{k}", s.name), &s.unit)))
        .collect()
}

impl ExpandedSystem {
    pub fn n_physical_states(&self) -> usize {
        self.physical_states.len()
    }

    /// p + 1.
    pub fn n_terms(&self) -> usize {
        self.basis.n_terms()
    }

    /// Index of coefficient k of physical state `state` (state-major).
    pub fn coefficient_index(&self, state: usize, order: usize) -> usize {
        state * self.n_terms() + order
    }

    /// Eq 8-10: K_PC = K ⊗ I_{p+1} for a gain acting on the physical states
    /// (m × n), and likewise Kff_PC = Kff ⊗ I_{p+1} for a feed-forward gain
    /// acting on an expanded reference or integrator state. A deterministic
    /// gain applied to a random signal acts on every coefficient alike, so
    /// the Kronecker form is exact, not an approximation.
    pub fn expand_gain(&self, gain: &Matrix) -> Matrix {
        gain.kronecker(&Matrix::identity(self.n_terms(), self.n_terms()))
    }

    /// A_pc − B_coef (K ⊗ I): the expanded closed loop of u = −K x (the
    /// LQR sign convention of Eq 8-9), equal to the Galerkin projection of
    /// A(ξ) − B(ξ)K.
    pub fn closed_loop_state_matrix(&self, gain: &Matrix) -> Result<Matrix, PolyChaosError> {
        let (m, n) = (self.physical_inputs.len(), self.n_physical_states());
        if gain.shape() != (m, n) {
            return Err(PolyChaosError::DimensionMismatch {
                what: "state-feedback gain (inputs × states)",
                expected: m * n,
                got: gain.nrows() * gain.ncols(),
            });
        }
        Ok(&self.state_space.a - &self.coefficient_input_matrix * self.expand_gain(gain))
    }
}

fn check_shapes(
    what: &'static str,
    matrices: &[Matrix],
    rows: usize,
    cols: usize,
) -> Result<(), PolyChaosError> {
    match matrices.iter().find(|m| m.shape() != (rows, cols)) {
        None => Ok(()),
        Some(bad) => Err(PolyChaosError::DimensionMismatch {
            what,
            expected: rows * cols,
            got: bad.nrows() * bad.ncols(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linsys::eigen;
    use crate::polychaos::family::tests::all_families;
    use crate::polychaos::{gauss_rule, Normalization};

    /// A small damped two-state model with A and B polynomial in p.
    fn toy_model(degree: usize) -> ParametricStateSpace {
        let a0 = Matrix::from_row_slice(2, 2, &[-0.5, 1.0, -4.0, -0.3]);
        let a1 = Matrix::from_row_slice(2, 2, &[0.05, -0.1, 0.4, -0.08]);
        let a2 = Matrix::from_row_slice(2, 2, &[0.0, 0.02, -0.03, 0.01]);
        let b0 = Matrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let b1 = Matrix::from_row_slice(2, 1, &[0.1, -0.2]);
        ParametricStateSpace {
            states: vec![Signal::new("x", "m"), Signal::new("v", "m/s")],
            inputs: vec![Signal::new("f", "N")],
            parameter: Signal::new("p", "1"),
            parameter_reference: 0.0,
            a: [a0, a1, a2].into_iter().take(degree + 1).collect(),
            b: vec![b0, b1],
        }
    }

    fn sorted_eigenvalues(a: &Matrix) -> Vec<crate::linsys::Complex> {
        let mut v: Vec<_> = eigen(a)
            .unwrap()
            .into_iter()
            .map(|m| m.eigenvalue)
            .collect();
        v.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
        v
    }

    #[test]
    fn linear_model_eigenvalues_are_the_parametric_ones_at_the_gauss_nodes() {
        // For A(ξ) = A0 + ξA1 the expanded matrix is similar to
        // blockdiag(A0 + x_i A1) over the p+1 Gauss nodes x_i.
        let model = toy_model(1);
        for family in all_families() {
            for normalization in [Normalization::Monic, Normalization::Orthonormal] {
                let p = 4;
                let basis = Basis::new(family, p, normalization).unwrap();
                let parameter = RandomParameter {
                    center: 0.3,
                    scale: 0.7,
                };
                let sys = expand(&model, &basis, &parameter).unwrap();
                let expanded = sorted_eigenvalues(&sys.state_space.a);
                let rule = gauss_rule(family, p + 1).unwrap();
                let mut nodal = Matrix::zeros(2 * (p + 1), 2 * (p + 1));
                for (i, &x) in rule.nodes.iter().enumerate() {
                    let block = model.a_at(parameter.value(x));
                    nodal.view_mut((2 * i, 2 * i), (2, 2)).copy_from(&block);
                }
                let reference = sorted_eigenvalues(&nodal);
                for (e, r) in expanded.iter().zip(&reference) {
                    assert!(
                        (e - r).norm() < 1e-9 * r.norm().max(1.0),
                        "{family:?}: {e} vs {r}"
                    );
                }
            }
        }
    }

    #[test]
    fn expansion_equals_eq_5_19_assembled_from_triple_products() {
        // Eq 5-17…5-19 with ⟨φ_k²⟩: project each entry A_ij(ξ) on the basis,
        // then A_ij,pc = Σ_l a_ij,l Φ_l with Φ_l[k, j] = ⟨φ_k φ_l φ_j⟩/⟨φ_k²⟩.
        // Exact when deg A(ξ) ≤ p, so it must equal the monomial route.
        let model = toy_model(2);
        let parameter = RandomParameter {
            center: -0.4,
            scale: 1.3,
        };
        for normalization in [Normalization::Monic, Normalization::Orthonormal] {
            let basis = Basis::new(crate::polychaos::Family::Hermite, 3, normalization).unwrap();
            let sys = expand(&model, &basis, &parameter).unwrap();
            let t = basis.n_terms();
            let mut a = Matrix::zeros(2 * t, 2 * t);
            for i in 0..2 {
                for j in 0..2 {
                    let entry = basis
                        .project(|x| model.a_at(parameter.value(x))[(i, j)], 4)
                        .unwrap();
                    for (l, al) in entry.iter().enumerate() {
                        for k in 0..t {
                            for c in 0..t {
                                a[(i * t + k, j * t + c)] +=
                                    al * basis.triple_product(k, l, c) / basis.norm_squared(k);
                            }
                        }
                    }
                }
            }
            assert!((&a - &sys.state_space.a).amax() < 1e-12);
        }
    }

    #[test]
    fn closed_loop_of_expanded_gain_is_the_expansion_of_the_closed_loop() {
        let model = toy_model(1);
        let basis =
            Basis::new(crate::polychaos::Family::Legendre, 3, Normalization::Monic).unwrap();
        let parameter = RandomParameter {
            center: 0.0,
            scale: 2.0,
        };
        let k = Matrix::from_row_slice(1, 2, &[1.5, 0.8]);
        let sys = expand(&model, &basis, &parameter).unwrap();
        let closed = sys.closed_loop_state_matrix(&k).unwrap();
        let mut cl_model = model.clone();
        // A(p) − B(p)K is quadratic in p because B is linear in p.
        let a0 = &model.a[0] - &model.b[0] * &k;
        let a1 = &model.a[1] - &model.b[1] * &k;
        cl_model.a = vec![a0, a1];
        let reference = expand(&cl_model, &basis, &parameter).unwrap();
        assert!((closed - &reference.state_space.a).amax() < 1e-12);
        assert!(sys.closed_loop_state_matrix(&Matrix::zeros(2, 2)).is_err());
    }

    #[test]
    fn states_are_named_and_ordered_state_major() {
        let model = toy_model(1);
        let basis = Basis::new(crate::polychaos::Family::Hermite, 5, Normalization::Monic).unwrap();
        let sys = expand(
            &model,
            &basis,
            &RandomParameter {
                center: 0.0,
                scale: 1.0,
            },
        )
        .unwrap();
        let names: Vec<_> = sys
            .state_space
            .states
            .iter()
            .map(|s| s.name.as_str())
            .collect();
        assert_eq!(
            &names[..7],
            &["x_0", "x_1", "x_2", "x_3", "x_4", "x_5", "v_0"]
        );
        assert_eq!(sys.state_space.states[7].unit, "m/s");
        assert_eq!(sys.coefficient_index(1, 2), 8);
        // Deterministic-input matrix = coefficient-input matrix on u_0 only.
        let b_from_full = sys.coefficient_input_matrix.column(0).into_owned();
        assert!((b_from_full - sys.state_space.b.column(0)).amax() < 1e-15);
    }
}
