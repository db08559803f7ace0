//! The response variables Case recorded (α, β, φ, r̂; Fig 5 adds roll rate),
//! and a named set of one value per variable.

use super::model::{ALPHA, BETA, PHI, ROLL_RATE, YAW_RATE};
use serde::{Deserialize, Serialize};

/// A recorded response variable; angles in rad, rates non-dimensional
/// (r̂ = r t*, p̂ = p t*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Variable {
    Alpha,
    Beta,
    Phi,
    YawRate,
    RollRate,
}

impl Variable {
    pub const ALL: [Variable; 5] = [
        Variable::Alpha,
        Variable::Beta,
        Variable::Phi,
        Variable::YawRate,
        Variable::RollRate,
    ];
    /// The variables of Case's coupling ratio η (Figs 7–12).
    pub const LATERAL_ETA: [Variable; 3] = [Variable::Beta, Variable::Phi, Variable::YawRate];

    /// Index in the model state (α, q̂, β, p̂, r̂, φ).
    pub fn state_index(self) -> usize {
        match self {
            Variable::Alpha => ALPHA,
            Variable::Beta => BETA,
            Variable::Phi => PHI,
            Variable::YawRate => YAW_RATE,
            Variable::RollRate => ROLL_RATE,
        }
    }

    /// Position in [`Variable::ALL`].
    pub fn position(self) -> usize {
        match self {
            Variable::Alpha => 0,
            Variable::Beta => 1,
            Variable::Phi => 2,
            Variable::YawRate => 3,
            Variable::RollRate => 4,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Variable::Alpha => "alpha",
            Variable::Beta => "beta",
            Variable::Phi => "phi",
            Variable::YawRate => "yaw_rate_r",
            Variable::RollRate => "roll_rate_p",
        }
    }
}

/// One value per recorded variable.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ResponseSet<T> {
    pub alpha: T,
    pub beta: T,
    pub phi: T,
    pub yaw_rate_r: T,
    pub roll_rate_p: T,
}

impl<T> ResponseSet<T> {
    pub fn from_fn(mut f: impl FnMut(Variable) -> T) -> Self {
        Self {
            alpha: f(Variable::Alpha),
            beta: f(Variable::Beta),
            phi: f(Variable::Phi),
            yaw_rate_r: f(Variable::YawRate),
            roll_rate_p: f(Variable::RollRate),
        }
    }

    pub fn get(&self, v: Variable) -> &T {
        match v {
            Variable::Alpha => &self.alpha,
            Variable::Beta => &self.beta,
            Variable::Phi => &self.phi,
            Variable::YawRate => &self.yaw_rate_r,
            Variable::RollRate => &self.roll_rate_p,
        }
    }

    pub fn get_mut(&mut self, v: Variable) -> &mut T {
        match v {
            Variable::Alpha => &mut self.alpha,
            Variable::Beta => &mut self.beta,
            Variable::Phi => &mut self.phi,
            Variable::YawRate => &mut self.yaw_rate_r,
            Variable::RollRate => &mut self.roll_rate_p,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_and_state_indices() {
        for (i, v) in Variable::ALL.iter().enumerate() {
            assert_eq!(v.position(), i);
        }
        let indices: Vec<usize> = Variable::ALL.iter().map(|v| v.state_index()).collect();
        assert_eq!(indices, [ALPHA, BETA, PHI, YAW_RATE, ROLL_RATE]);
        let set = ResponseSet::from_fn(|v| v.position());
        assert!(Variable::ALL.iter().all(|v| *set.get(*v) == v.position()));
    }
}
