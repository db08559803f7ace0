//! The design of a dynamic data set (Sec 4.2.2) read from the runs themselves:
//! the levels of each factor and how many runs use each, whether the design
//! can support the full quadratic model, and runs off the design's levels.
//!
//! Nothing is assumed about the design but that it is meant to support a full
//! quadratic: other levels, more or fewer runs, replicates, missing centre
//! points and unbalanced designs are all fine.

use super::{DynamicFactor, DynamicFamily, DynamicRun, TunnelError};
use serde::{Deserialize, Serialize};

/// One tested value of a factor and the number of runs at it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Level {
    pub value: f64,
    pub runs: usize,
}

/// The levels of one factor, ascending.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FactorLevels {
    pub factor: DynamicFactor,
    pub levels: Vec<Level>,
}

/// A run whose value of a factor is used by no other run while the factor's
/// other values are each used by several runs (a run at α = 7° in a ±10°
/// design).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OffDesignPoint {
    /// 0-based index of the run in the family's runs (file order).
    pub run: usize,
    pub run_id: String,
    pub factor: DynamicFactor,
    pub value: f64,
}

/// The design of one family's runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignSummary {
    pub runs: usize,
    /// In `family.factors()` order.
    pub factors: Vec<FactorLevels>,
    pub off_design: Vec<OffDesignPoint>,
    /// Runs at a factor combination that another run already has (replicates).
    pub replicates: usize,
}

/// Two factor values are the same level to 1e-9 relative.
fn same_level(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// The levels of `values`, ascending, with their run counts.
fn levels_of(values: &[f64]) -> Vec<Level> {
    let mut levels: Vec<Level> = Vec::new();
    for &v in values {
        match levels.iter_mut().find(|l| same_level(l.value, v)) {
            Some(l) => l.runs += 1,
            None => levels.push(Level { value: v, runs: 1 }),
        }
    }
    levels.sort_by(|a, b| a.value.total_cmp(&b.value));
    levels
}

/// The design of `runs` (one family's) over the family's five factors.
pub fn design_summary(runs: &[&DynamicRun], family: DynamicFamily) -> DesignSummary {
    let factors = family.factors();
    let mut summary = DesignSummary {
        runs: runs.len(),
        factors: Vec::new(),
        off_design: Vec::new(),
        replicates: 0,
    };
    for factor in factors {
        let values: Vec<f64> = runs.iter().map(|r| r.factor(factor)).collect();
        let levels = levels_of(&values);
        let established = levels.iter().filter(|l| l.runs >= 2).count();
        if established >= 3 {
            for (run, &v) in values.iter().enumerate() {
                if levels.iter().any(|l| l.runs == 1 && same_level(l.value, v)) {
                    summary.off_design.push(OffDesignPoint {
                        run,
                        run_id: runs[run].run_id.clone(),
                        factor,
                        value: v,
                    });
                }
            }
        }
        summary.factors.push(FactorLevels { factor, levels });
    }
    summary.off_design.sort_by_key(|p| p.run);
    summary.replicates = (0..runs.len())
        .filter(|&i| {
            (0..i).any(|j| {
                factors
                    .iter()
                    .all(|&f| same_level(runs[i].factor(f), runs[j].factor(f)))
            })
        })
        .count();
    summary
}

impl DesignSummary {
    /// A full quadratic needs at least 3 levels of every factor (for its
    /// square term); an error names the first factor with fewer.
    pub fn check_supports_full_quadratic(&self) -> Result<(), TunnelError> {
        match self.factors.iter().find(|f| f.levels.len() < 3) {
            Some(f) => Err(TunnelError::TooFewLevels {
                column: f.factor.column(),
                key: f.factor.key(),
                levels: f.levels.iter().map(|l| l.value).collect(),
            }),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tunnel::{PointType, TurbulenceGrid};

    fn run(id: usize, alpha: f64, intensity: f64) -> DynamicRun {
        DynamicRun {
            run_id: format!("r{id}"),
            family: DynamicFamily::Sweep,
            std_order: id as u32,
            run_order: id as u32,
            point_type: PointType::Factorial,
            grid: TurbulenceGrid::None,
            turbulence_intensity_pct: intensity,
            sweep_le_deg: [0.0, 15.0, 30.0][id % 3],
            dihedral_deg: 0.0,
            alpha_deg: alpha,
            alpha_dot_deg_s: [0.0, 10.0, 20.0][id % 3],
            theta_dot_deg_s: [-20.0, 0.0, 20.0][(id / 3) % 3],
            airspeed_m_s: 13.0,
            dynamic_pressure_Pa: 100.0,
            CL: 0.0,
            CD: 0.0,
            CM: 0.0,
            lift_N: 0.0,
            drag_N: 0.0,
            pitch_moment_Nm: 0.0,
        }
    }

    #[test]
    fn levels_off_design_points_and_replicates_come_from_the_runs() {
        let mut runs: Vec<DynamicRun> = (0..12)
            .map(|i| run(i, [-10.0, 0.0, 10.0][i % 3], [1.0, 2.0, 4.0][(i / 4) % 3]))
            .collect();
        runs.push(run(12, 7.0, 2.0));
        runs.push(run(0, -10.0, 1.0)); // a replicate of run 0
        let refs: Vec<&DynamicRun> = runs.iter().collect();
        let s = design_summary(&refs, DynamicFamily::Sweep);
        assert_eq!(s.runs, 14);
        let alpha = &s.factors[0];
        assert_eq!(alpha.factor, DynamicFactor::AngleOfAttack);
        let values: Vec<f64> = alpha.levels.iter().map(|l| l.value).collect();
        assert_eq!(values, vec![-10.0, 0.0, 7.0, 10.0]);
        assert_eq!(s.off_design.len(), 1);
        assert_eq!((s.off_design[0].run, s.off_design[0].value), (12, 7.0));
        assert_eq!(s.replicates, 1);
        assert!(s.check_supports_full_quadratic().is_ok());
    }

    #[test]
    fn a_factor_with_two_levels_is_named() {
        let runs: Vec<DynamicRun> = (0..12)
            .map(|i| run(i, [-10.0, 0.0, 10.0][i % 3], [1.0, 4.0][i % 2]))
            .collect();
        let refs: Vec<&DynamicRun> = runs.iter().collect();
        let e = design_summary(&refs, DynamicFamily::Sweep)
            .check_supports_full_quadratic()
            .unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("`turbulence_intensity_pct`") && text.contains("2 level(s) (1, 4)"),
            "{text}"
        );
    }
}
