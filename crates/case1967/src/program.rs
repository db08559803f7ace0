//! Case's program of runs (Section 4.1) as a list of cases.

use super::data::CaseData;
use super::model::FlightCondition;
use serde::{Deserialize, Serialize};

/// One case: a coupled run paired with an uncoupled run on the same gust
/// sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunCase {
    /// e.g. `a2_l500_nu2.00_rho0.00_clphi0.00_beta0_0.00`.
    pub id: String,
    pub aircraft: u8,
    pub scale_ft: f64,
    pub condition: FlightCondition,
    pub correlation_rho: f64,
    /// Index of the program row the case comes from.
    pub program_row: usize,
    /// True for a ν the report's text gives instead of its table's.
    pub from_text_reading: bool,
}

impl RunCase {
    fn new(
        aircraft: u8,
        scale_ft: f64,
        condition: FlightCondition,
        rho: f64,
        row: usize,
        text: bool,
    ) -> Self {
        Self {
            id: format!(
                "a{aircraft}_l{scale_ft}_nu{:.2}_rho{rho:.2}_clphi{:.2}_beta0_{:.2}",
                condition.frequency_ratio_nu,
                condition.roll_stiffness_clphi,
                condition.equilibrium_sideslip_rad
            ),
            aircraft,
            scale_ft,
            condition,
            correlation_rho: rho,
            program_row: row,
            from_text_reading: text,
        }
    }

    /// Same settings (ignoring where the case came from).
    fn same_settings(&self, other: &Self) -> bool {
        self.aircraft == other.aircraft
            && self.scale_ft == other.scale_ft
            && self.condition == other.condition
            && self.correlation_rho == other.correlation_rho
    }

    /// No roll stiffness and no equilibrium sideslip.
    pub fn is_unstabilised(&self) -> bool {
        self.condition.roll_stiffness_clphi == 0.0 && self.condition.equilibrium_sideslip_rad == 0.0
    }
}

/// The program: the replicated cases and the extra-length case(s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Program {
    pub cases: Vec<RunCase>,
    pub extra_length: Vec<RunCase>,
}

/// Every case of the program: each row expanded over its ν (table and text
/// readings) and ρ values, duplicates (e.g. ρ = 0 of the correlation row, the
/// same as the ν = 2 row) kept once, in table order. Extra-length rows give
/// the long runs.
pub fn program_of_runs(data: &CaseData) -> Program {
    let mut program = Program {
        cases: Vec::new(),
        extra_length: Vec::new(),
    };
    for (row_index, row) in data.program.runs.iter().enumerate() {
        let nus = row
            .nu
            .iter()
            .map(|nu| (*nu, false))
            .chain(row.text_reading_nu.iter().map(|nu| (*nu, true)));
        for (nu, text) in nus {
            for &rho in &row.rho {
                let condition = FlightCondition {
                    frequency_ratio_nu: nu,
                    roll_stiffness_clphi: row.roll_stiffness_clphi,
                    equilibrium_sideslip_rad: row.equilibrium_sideslip_rad,
                };
                let case =
                    RunCase::new(row.aircraft, row.scale_ft, condition, rho, row_index, text);
                let list = if row.extra_length {
                    &mut program.extra_length
                } else {
                    &mut program.cases
                };
                if !list.iter().any(|c| c.same_settings(&case)) {
                    list.push(case);
                }
            }
        }
    }
    program
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::tests::case_data;

    #[test]
    fn the_program_lists_every_case_once() {
        let p = program_of_runs(&case_data());
        // A1: 9 + C_lφ at ν = 2.76 and 2.0 (table and text); A2: 12 + C_lφ + β0 + 4 ρ > 0.
        assert_eq!(p.cases.len(), 11 + 18);
        assert_eq!(p.extra_length.len(), 1);
        let long = &p.extra_length[0];
        assert_eq!(
            (
                long.aircraft,
                long.scale_ft,
                long.condition.frequency_ratio_nu
            ),
            (2, 500.0, 2.0)
        );
        let ids: Vec<&str> = p.cases.iter().map(|c| c.id.as_str()).collect();
        assert!(ids.iter().enumerate().all(|(i, id)| !ids[..i].contains(id)));
        assert!(ids.contains(&"a2_l500_nu2.00_rho0.75_clphi0.00_beta0_0.00"));
        assert_eq!(p.cases.iter().filter(|c| c.from_text_reading).count(), 1);
    }
}
