//! LQR heading tracker of Section 8.2 (Eq 8-3…8-10, Fig 8-1).

use super::care::{eigenvalues, solve_care, CareSolution};
use super::ControlError;
use crate::linsys::{serde_matrix, Complex, Matrix, Signal, StateSpace};
use serde::{Deserialize, Serialize};

/// Name of the integral state that Eq 8-4 puts first.
pub fn integral_state_name(tracked_state: &str) -> String {
    format!("int_{tracked_state}")
}

/// Eq 8-4/8-5: x_supp = [∫ψ; x], A_supp = [[0, e_ψᵀ], [0, A]], B_supp = [0; B].
/// The integral state comes first, as the Eq 8-9 gains require.
pub fn supplemented_system(
    plant: &StateSpace,
    tracked_state: &str,
) -> Result<StateSpace, ControlError> {
    let tracked = plant
        .state_index(tracked_state)
        .ok_or_else(|| ControlError::UnknownState(tracked_state.to_owned()))?;
    let (n, m) = (plant.n_states(), plant.inputs.len());
    let mut a = Matrix::zeros(n + 1, n + 1);
    a[(0, 1 + tracked)] = 1.0;
    a.view_mut((1, 1), (n, n)).copy_from(&plant.a);
    let mut b = Matrix::zeros(n + 1, m);
    b.view_mut((1, 0), (n, m)).copy_from(&plant.b);
    let unit = plant.states[tracked].unit.clone();
    let mut states = vec![Signal::new(
        &integral_state_name(tracked_state),
        &format!("{unit}*s"),
    )];
    states.extend(plant.states.iter().cloned());
    StateSpace::new(states, plant.inputs.clone(), a, b).map_err(ControlError::Model)
}

/// LQR tracking gains in the Eq 8-9 layout: u = −Kff·∫(ψ − ψ_cmd) − K·x.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TrackerGains {
    /// State tracked by the integral (ψ in Section 8.2).
    pub tracked_state: String,
    /// Physical plant states, the columns of K.
    pub states: Vec<Signal>,
    /// Control inputs, the rows of Kff and K.
    pub inputs: Vec<Signal>,
    /// Kff: first column of K_supp = R⁻¹B_suppᵀX (Eq 8-7), one entry per input.
    pub kff: Vec<f64>,
    /// K: remaining columns of K_supp (m × n).
    #[serde(with = "serde_matrix")]
    pub k: Matrix,
    /// The Riccati solution behind the gains.
    pub care: CareSolution,
    /// Eigenvalues of A_supp − B_supp·K_supp, by decreasing imaginary part.
    pub closed_loop_eigenvalues: Vec<ComplexValue>,
}

/// A complex number as (re, im), for serialized results.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ComplexValue {
    pub re: f64,
    pub im: f64,
}

impl From<Complex> for ComplexValue {
    fn from(c: Complex) -> Self {
        Self { re: c.re, im: c.im }
    }
}

impl TrackerGains {
    /// K_supp = [Kff, K] (m × (n+1)).
    pub fn supplemented_gain(&self) -> Matrix {
        let (m, n) = self.k.shape();
        let mut k = Matrix::zeros(m, n + 1);
        k.set_column(0, &nalgebra::DVector::from_column_slice(&self.kff));
        k.view_mut((0, 1), (m, n)).copy_from(&self.k);
        k
    }
}

/// Designs the tracker of Eq 8-6…8-9 on `plant`: CARE with the weights `q`
/// ((n+1) × (n+1), integral state first, Eq 8-8) and `r` (m × m).
pub fn design_tracker(
    plant: &StateSpace,
    tracked_state: &str,
    q: &Matrix,
    r: &Matrix,
) -> Result<TrackerGains, ControlError> {
    let supp = supplemented_system(plant, tracked_state)?;
    let care = solve_care(&supp.a, &supp.b, q, r)?;
    let r_chol = r.clone().cholesky().ok_or(ControlError::NotPositive {
        name: "R",
        expected: "positive definite",
        min_eigenvalue: f64::NAN,
    })?;
    let k_supp = r_chol.solve(&(supp.b.transpose() * &care.x));
    let closed = &supp.a - &supp.b * &k_supp;
    let n = plant.n_states();
    Ok(TrackerGains {
        tracked_state: tracked_state.to_owned(),
        states: plant.states.clone(),
        inputs: plant.inputs.clone(),
        kff: k_supp.column(0).iter().copied().collect(),
        k: k_supp.view((0, 1), (k_supp.nrows(), n)).into_owned(),
        care,
        closed_loop_eigenvalues: eigenvalues(&closed)?.into_iter().map(Into::into).collect(),
    })
}

/// Name of the commanded-heading input of the closed loop.
pub fn command_input_name(tracked_state: &str) -> String {
    format!("{tracked_state}_cmd")
}

/// The closed loop of Fig 8-1 around `plant` (which may differ from the design
/// model, e.g. Eq 8-2 at I ≠ 0): states [∫(ψ − ψ_cmd); x], one input ψ_cmd,
/// ż = ψ − ψ_cmd, ẋ = (A − BK)x − B·Kff·z.
pub fn tracking_closed_loop(
    plant: &StateSpace,
    gains: &TrackerGains,
) -> Result<StateSpace, ControlError> {
    if plant.states != gains.states || plant.inputs != gains.inputs {
        return Err(ControlError::GainLayout);
    }
    let supp = supplemented_system(plant, &gains.tracked_state)?;
    let a = &supp.a - &supp.b * gains.supplemented_gain();
    let mut b = Matrix::zeros(a.nrows(), 1);
    b[(0, 0)] = -1.0;
    let unit = plant.states[plant.state_index(&gains.tracked_state).unwrap_or(0)]
        .unit
        .clone();
    let input = Signal::new(&command_input_name(&gains.tracked_state), &unit);
    StateSpace::new(supp.states, vec![input], a, b).map_err(ControlError::Model)
}

/// Eq 8-10: Kff_PC = Kff ⊗ I_{p+1}, K_PC = K ⊗ I_{p+1} (state-major PC ordering,
/// coefficient k of state j at index j·(p+1) + k). Returns K_supp,PC = [Kff_PC, K_PC].
pub fn kronecker_gains(gains: &TrackerGains, n_terms: usize) -> Matrix {
    gains
        .supplemented_gain()
        .kronecker(&Matrix::identity(n_terms, n_terms))
}

/// State matrix of the PC closed loop of Eq 8-10: the expanded plant (`a_pc`,
/// `b_pc`, state- and input-major with `n_terms` coefficients each) supplemented
/// with one integrator per PC coefficient of the tracked state (Eq 8-5 applied
/// to the expanded system), closed with the Kronecker gains.
pub fn pc_closed_loop_matrix(
    a_pc: &Matrix,
    b_pc: &Matrix,
    n_terms: usize,
    gains: &TrackerGains,
) -> Result<Matrix, ControlError> {
    let (m, n) = gains.k.shape();
    let tracked = gains
        .states
        .iter()
        .position(|s| s.name == gains.tracked_state)
        .ok_or_else(|| ControlError::UnknownState(gains.tracked_state.clone()))?;
    if a_pc.shape() != (n * n_terms, n * n_terms) || b_pc.shape() != (n * n_terms, m * n_terms) {
        return Err(ControlError::Shape {
            name: "expanded plant",
            expected: (n * n_terms, (n + m) * n_terms),
            found: (a_pc.nrows(), a_pc.ncols() + b_pc.ncols()),
        });
    }
    let p1 = n_terms;
    let mut a = Matrix::zeros((n + 1) * p1, (n + 1) * p1);
    for k in 0..p1 {
        a[(k, p1 + tracked * p1 + k)] = 1.0;
    }
    a.view_mut((p1, p1), (n * p1, n * p1)).copy_from(a_pc);
    let mut b = Matrix::zeros((n + 1) * p1, m * p1);
    b.view_mut((p1, 0), (n * p1, m * p1)).copy_from(b_pc);
    Ok(&a - &b * kronecker_gains(gains, n_terms))
}

/// Eigenvalues of a closed-loop matrix, for reports (by decreasing imaginary part).
pub fn closed_loop_eigenvalues(a_closed: &Matrix) -> Result<Vec<ComplexValue>, ControlError> {
    Ok(eigenvalues(a_closed)?.into_iter().map(Into::into).collect())
}
