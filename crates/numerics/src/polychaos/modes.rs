//! Modes of an expanded system, grouped around the physical modes of the
//! deterministic model and numbered (Sections 5.4.2.2, 6.5.2).
//!
//! The dissertation groups the expanded eigenvalues into clusters around the
//! parametric ones ("modes 1-6 are short period modes and modes 7-12 are
//! phugoid modes") but does not say how the modes inside a cluster are
//! numbered. Here every mode is assigned to the physical mode of the
//! reference model whose eigenvalue is nearest, and numbered inside its
//! cluster by its *effective parameter value* (below), so mode numbers mean
//! the same thing for every basis, order and normalization.
//!
//! The effective germ value of a mode is E\[ξ X\]/E\[X\] for the expansion
//! X(ξ) = Σ_k c_k φ_k(ξ) of one reference state in the eigenvector. For a
//! model linear in ξ the expanded system is similar to the parametric model
//! frozen at the Gauss nodes x_i of the basis (its modes are
//! v(x_i) ⊗ (φ_k(x_i)/⟨φ_k²⟩)_k), and then E\[ξ X\]/E\[X\] = x_i exactly: the
//! effective value says which parameter value the mode represents. A complex
//! effective value (or one that differs between states) flags a mode that
//! is not of that separable form.

use super::{ExpandedSystem, PolyChaosError};
use crate::linsys::{eigen, Complex, Matrix, Vector};
use nalgebra::DVector;

/// A mode of the deterministic (reference) model: the centre of a cluster.
#[derive(Debug, Clone)]
pub struct PhysicalMode {
    pub eigenvalue: Complex,
    /// Unit 2-norm, largest component real and positive (`linsys::eigen`).
    pub vector: DVector<Complex>,
}

/// One mode of the expanded system (one per conjugate pair; real modes
/// count once).
#[derive(Debug, Clone)]
pub struct ExpandedMode {
    /// 1-based mode number, consecutive over the clusters in order.
    pub number: usize,
    /// Index of the physical mode it clusters around.
    pub cluster: usize,
    /// The eigenvalue with non-negative imaginary part.
    pub eigenvalue: Complex,
    /// State-major eigenvector (coefficient k of physical state i at
    /// i(p + 1) + k), unit 2-norm with its largest component real and
    /// positive.
    pub vector: DVector<Complex>,
    /// E\[ξ X\]/E\[X\] of the reference state's expansion in this mode
    /// (`None` when its 0th coefficient vanishes).
    pub effective_germ: Option<Complex>,
    /// The model parameter at the effective germ value, c + s·ξ_eff.
    pub effective_parameter: Option<Complex>,
}

/// The clusters (physical modes, ordered by decreasing |λ|) and the numbered
/// expanded modes (cluster by cluster, then by increasing real part of the
/// effective parameter).
#[derive(Debug, Clone)]
pub struct ModalClusters {
    pub physical: Vec<PhysicalMode>,
    pub modes: Vec<ExpandedMode>,
}

impl ModalClusters {
    /// The mode numbered `number`.
    pub fn mode(&self, number: usize) -> Result<&ExpandedMode, PolyChaosError> {
        self.modes
            .iter()
            .find(|m| m.number == number)
            .ok_or_else(|| PolyChaosError::InvalidArgument {
                what: "mode number",
                reason: format!("{number}, expected 1…{}", self.modes.len()),
            })
    }

    /// The modes of cluster `cluster`, in number order.
    pub fn in_cluster(&self, cluster: usize) -> impl Iterator<Item = &ExpandedMode> {
        self.modes.iter().filter(move |m| m.cluster == cluster)
    }
}

impl ExpandedMode {
    /// Coefficient `order` of physical state `state` in the eigenvector of a
    /// system with `terms` = p + 1 basis polynomials.
    pub fn component(&self, terms: usize, state: usize, order: usize) -> Complex {
        self.vector[state * terms + order]
    }

    /// The initial coefficient vector that excites this mode alone: the real
    /// part of its eigenvector, so that the response is Re(v e^{λt}).
    pub fn initial_state(&self) -> Vector {
        self.vector.map(|c| c.re)
    }
}

/// Tolerance, relative to |λ|, below which an imaginary part counts as zero.
const REAL_TOLERANCE: f64 = 1e-9;

/// One eigenpair per conjugate pair (those with Im λ ≥ 0; real ones once).
fn upper_half_plane(a: &Matrix) -> Result<Vec<crate::linsys::Mode>, PolyChaosError> {
    Ok(eigen(a)
        .map_err(PolyChaosError::Eigen)?
        .into_iter()
        .filter(|m| m.eigenvalue.im > -REAL_TOLERANCE * m.eigenvalue.norm())
        .collect())
}

/// Clusters and numbers the modes of `system` around the modes of the
/// deterministic model `reference` (n × n, the physical states of the
/// expansion; typically A at the mean parameter). `reference_state` is the
/// physical state whose expansion defines the effective germ value.
pub fn cluster_modes(
    system: &ExpandedSystem,
    reference: &Matrix,
    reference_state: usize,
) -> Result<ModalClusters, PolyChaosError> {
    let n = system.n_physical_states();
    if reference.shape() != (n, n) {
        return Err(PolyChaosError::DimensionMismatch {
            what: "reference model (physical states squared)",
            expected: n * n,
            got: reference.nrows() * reference.ncols(),
        });
    }
    if reference_state >= n {
        return Err(PolyChaosError::InvalidArgument {
            what: "reference state",
            reason: format!("index {reference_state}, expected < {n} physical states"),
        });
    }
    let mut physical: Vec<PhysicalMode> = upper_half_plane(reference)?
        .into_iter()
        .map(|m| PhysicalMode {
            eigenvalue: m.eigenvalue,
            vector: m.vector,
        })
        .collect();
    physical.sort_by(|a, b| {
        b.eigenvalue
            .norm()
            .total_cmp(&a.eigenvalue.norm())
            .then(b.eigenvalue.im.total_cmp(&a.eigenvalue.im))
    });
    let terms = system.n_terms();
    let first_row = system.basis.galerkin_operator(1)?.row(0).into_owned();
    let parameter = system.parameter;
    let mut modes: Vec<ExpandedMode> = upper_half_plane(&system.state_space.a)?
        .into_iter()
        .map(|m| {
            let cluster = nearest(&physical, m.eigenvalue);
            let c: Vec<Complex> = (0..terms)
                .map(|k| m.vector[reference_state * terms + k])
                .collect();
            let scale = c.iter().map(|x| x.norm()).fold(0.0, f64::max);
            // Row 0 of G_1 is ⟨ξ φ_j⟩, so Σ_j G_1[0, j] c_j = E[ξ X].
            let effective_germ = (c[0].norm() > 1e-12 * scale).then(|| {
                let moment: Complex = first_row.iter().zip(&c).map(|(g, cj)| cj * *g).sum();
                moment / c[0]
            });
            ExpandedMode {
                number: 0,
                cluster,
                eigenvalue: m.eigenvalue,
                vector: m.vector,
                effective_germ,
                effective_parameter: effective_germ.map(|x| x * parameter.scale + parameter.center),
            }
        })
        .collect();
    modes.sort_by(|a, b| {
        let key = |m: &ExpandedMode| m.effective_parameter.map_or(f64::INFINITY, |p| p.re);
        a.cluster
            .cmp(&b.cluster)
            .then(key(a).total_cmp(&key(b)))
            .then(b.eigenvalue.im.total_cmp(&a.eigenvalue.im))
            .then(b.eigenvalue.re.total_cmp(&a.eigenvalue.re))
    });
    for (i, m) in modes.iter_mut().enumerate() {
        m.number = i + 1;
    }
    Ok(ModalClusters { physical, modes })
}

/// Index of the physical mode nearest to λ (or to its conjugate).
fn nearest(physical: &[PhysicalMode], lambda: Complex) -> usize {
    let distance = |m: &PhysicalMode| {
        (m.eigenvalue - lambda)
            .norm()
            .min((m.eigenvalue.conj() - lambda).norm())
    };
    physical
        .iter()
        .enumerate()
        .min_by(|(_, a), (_, b)| distance(a).total_cmp(&distance(b)))
        .map_or(0, |(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linsys::{expm, ParametricStateSpace, Signal};
    use crate::polychaos::family::tests::all_families;
    use crate::polychaos::{expand, gauss_rule, Basis, Family, Normalization, RandomParameter};

    /// Two lightly coupled oscillators (a fast and a slow one), linear in p.
    fn two_oscillators() -> ParametricStateSpace {
        #[rustfmt::skip]
        let a0 = Matrix::from_row_slice(4, 4, &[
            -1.0, 6.0, 0.1, 0.0,
            -6.0, -1.0, 0.0, 0.1,
            0.0, 0.0, -0.1, 1.0,
            0.05, 0.0, -1.0, -0.1,
        ]);
        #[rustfmt::skip]
        let a1 = Matrix::from_row_slice(4, 4, &[
            0.02, 0.3, 0.0, 0.0,
            -0.3, 0.02, 0.0, 0.0,
            0.0, 0.0, 0.01, 0.05,
            0.0, 0.0, -0.05, 0.01,
        ]);
        ParametricStateSpace {
            states: ["x1", "x2", "y1", "y2"]
                .iter()
                .map(|s| Signal::new(s, "1"))
                .collect(),
            inputs: vec![],
            parameter: Signal::new("p", "1"),
            parameter_reference: 0.0,
            a: vec![a0, a1],
            b: vec![],
        }
    }

    #[test]
    fn effective_germ_values_are_the_gauss_nodes_for_a_linear_model() {
        let model = two_oscillators();
        for family in all_families() {
            for normalization in [Normalization::Monic, Normalization::Orthonormal] {
                let p = 4;
                let basis = Basis::new(family, p, normalization).unwrap();
                let parameter = RandomParameter {
                    center: 0.2,
                    scale: 0.5,
                };
                let sys = expand(&model, &basis, &parameter).unwrap();
                let reference = model.a_at(parameter.mean(family));
                let clusters = cluster_modes(&sys, &reference, 0).unwrap();
                let nodes = gauss_rule(family, p + 1).unwrap().nodes;
                assert_eq!(clusters.physical.len(), 2);
                assert_eq!(clusters.modes.len(), 2 * (p + 1));
                for cluster in 0..2 {
                    let members: Vec<&ExpandedMode> = clusters.in_cluster(cluster).collect();
                    assert_eq!(members.len(), p + 1, "{family:?}");
                    // Numbered by increasing parameter: the i-th member sits
                    // at the i-th node, and has the frozen model's eigenvalue
                    // there.
                    for (m, &x) in members.iter().zip(&nodes) {
                        let g = m.effective_germ.unwrap();
                        assert!(
                            (g.re - x).abs() < 1e-9 && g.im.abs() < 1e-9,
                            "{family:?} {normalization:?}: {g} vs node {x}"
                        );
                        let frozen = eigen(&model.a_at(parameter.value(x))).unwrap();
                        let d = frozen
                            .iter()
                            .map(|f| (f.eigenvalue - m.eigenvalue).norm())
                            .fold(f64::INFINITY, f64::min);
                        assert!(d < 1e-9, "{family:?}: {}", m.eigenvalue);
                        let pe = m.effective_parameter.unwrap();
                        assert!((pe.re - parameter.value(x)).abs() < 1e-9);
                    }
                }
                // The fast oscillator (|λ| ≈ 6) is cluster 0.
                assert!(clusters.physical[0].eigenvalue.norm() > 5.0);
                assert!(clusters.in_cluster(0).all(|m| m.eigenvalue.im > 4.0));
                assert_eq!(
                    clusters.modes.iter().map(|m| m.number).collect::<Vec<_>>(),
                    (1..=2 * (p + 1)).collect::<Vec<_>>()
                );
            }
        }
    }

    #[test]
    fn the_initial_state_excites_one_mode_alone() {
        let model = two_oscillators();
        let basis = Basis::new(Family::Hermite, 3, Normalization::Monic).unwrap();
        let parameter = RandomParameter {
            center: 0.0,
            scale: 1.0,
        };
        let sys = expand(&model, &basis, &parameter).unwrap();
        let clusters = cluster_modes(&sys, &model.a[0], 0).unwrap();
        let mode = clusters.mode(6).unwrap();
        let x0 = mode.initial_state();
        let t = 1.7;
        let simulated = expm(&(&sys.state_space.a * t)) * &x0;
        let growth = (mode.eigenvalue * t).exp();
        for (i, s) in simulated.iter().enumerate() {
            let exact = (mode.vector[i] * growth).re;
            assert!((s - exact).abs() < 1e-12, "{s} vs {exact}");
        }
        assert!(clusters.mode(0).is_err() && clusters.mode(9).is_err());
        assert_eq!(
            mode.component(sys.n_terms(), 1, 2),
            mode.vector[sys.n_terms() + 2]
        );
        assert!(cluster_modes(&sys, &Matrix::zeros(3, 3), 0).is_err());
        assert!(cluster_modes(&sys, &model.a[0], 4).is_err());
    }
}
