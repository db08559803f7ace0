//! The report's statistical claims S1–S9 (Sections 4.3 and V), judged on
//! replicate means with 95 % intervals. Case ran one pair per case, so his
//! single-pair values are compared with the spread of single-pair η.
//!
//! Judging rules (stated here because the report's claims are qualitative):
//! - "significant" means outside the 95 % interval; differences between cases
//!   of one aircraft and scale are paired (same gust samples), across
//!   aircraft or scales they are Welch intervals of independent samples;
//! - a trend claim is *supported* when the predicted sign is significant in
//!   at least half of the comparisons and the opposite sign is significant in
//!   none, *not supported* when the opposite sign is significant more often
//!   than the predicted one, and *inconclusive* otherwise;
//! - "far smaller" (S6) means at most a third.

use super::program::RunCase;
use super::response::Variable;
use super::runs::{CaseResult, ExtraLengthResult, ProgramResult};
use super::statistics::{paired_eta, Measure};
use mavpc_numerics::statistics::{Difference, MeanInterval};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Supported,
    NotSupported,
    Inconclusive,
}

/// One row of the claims table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClaimRow {
    pub id: String,
    pub claim: String,
    pub measured: String,
    pub verdict: Verdict,
    pub variants_label: String,
}

/// Predicted-sign and opposite-sign counts over a set of comparisons.
#[derive(Debug, Clone, Copy, Default)]
struct Tally {
    total: usize,
    predicted: usize,
    opposite: usize,
}

impl Tally {
    fn add(&mut self, d: &Difference) {
        self.total += 1;
        self.predicted += usize::from(d.significantly_positive());
        self.opposite += usize::from(d.significantly_negative());
    }

    fn verdict(&self) -> Verdict {
        if self.opposite > self.predicted {
            Verdict::NotSupported
        } else if self.opposite == 0 && 2 * self.predicted >= self.total && self.total > 0 {
            Verdict::Supported
        } else {
            Verdict::Inconclusive
        }
    }

    fn describe(&self) -> String {
        format!(
            "{} of {} comparisons significant as claimed, {} significant the other way",
            self.predicted, self.total, self.opposite
        )
    }
}

fn matches(
    c: &RunCase,
    aircraft: u8,
    scale_ft: f64,
    nu: f64,
    rho: f64,
    clphi: f64,
    beta0: f64,
) -> bool {
    let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
    c.aircraft == aircraft
        && close(c.scale_ft, scale_ft)
        && close(c.condition.frequency_ratio_nu, nu)
        && close(c.correlation_rho, rho)
        && close(c.condition.roll_stiffness_clphi, clphi)
        && close(c.condition.equilibrium_sideslip_rad, beta0)
}

/// Evaluates S1–S9 on a program result (one variant set), with the
/// extra-length run if available, for Case's circuit measure or the plain
/// one.
pub fn evaluate_claims(
    result: &ProgramResult,
    extra_length: Option<&ExtraLengthResult>,
    measure: Measure,
) -> Vec<ClaimRow> {
    let judge = Judge { result, measure };
    let rows = vec![
        judge.s1(extra_length),
        judge.s2(),
        judge.s3(),
        judge.s4(),
        judge.s5(),
        judge.s6(),
        judge.s7(),
        judge.s8(),
        judge.s9_rise(),
        judge.s9_scale(),
    ];
    rows.into_iter()
        .map(|(id, claim, measured, verdict)| ClaimRow {
            id: id.into(),
            claim: claim.into(),
            measured,
            verdict,
            variants_label: result.variants_label.clone(),
        })
        .collect()
}

type Row = (&'static str, &'static str, String, Verdict);

struct Judge<'r> {
    result: &'r ProgramResult,
    measure: Measure,
}

impl Judge<'_> {
    fn find(
        &self,
        aircraft: u8,
        scale_ft: f64,
        nu: f64,
        rho: f64,
        clphi: f64,
        beta0: f64,
    ) -> Option<&CaseResult> {
        self.result
            .cases
            .iter()
            .find(|c| matches(&c.case, aircraft, scale_ft, nu, rho, clphi, beta0))
    }

    fn base(&self, aircraft: u8, scale_ft: f64, nu: f64) -> Option<&CaseResult> {
        self.find(aircraft, scale_ft, nu, 0.0, 0.0, 0.0)
    }

    fn eta(&self, c: &CaseResult, v: Variable) -> MeanInterval {
        c.summary.eta(self.measure).get(v).per_pair
    }

    /// Paired η difference a − b (same gust samples).
    fn paired(&self, a: &CaseResult, b: &CaseResult, v: Variable) -> Difference {
        let (x, y) = paired_eta(&a.pairs, &b.pairs, v, self.measure);
        Difference::paired(&x, &y)
    }

    /// η_i(c)/η_i(base), matched by gust sample.
    fn ratio(&self, c: &CaseResult, base: &CaseResult, v: Variable) -> Vec<f64> {
        let (x, y) = paired_eta(&c.pairs, &base.pairs, v, self.measure);
        x.iter().zip(&y).map(|(a, b)| a / b).collect()
    }

    /// (aircraft, scale) groups of unstabilised, uncorrelated cases, with
    /// their ν sorted.
    fn nu_series(&self) -> Vec<(u8, f64, Vec<&CaseResult>)> {
        let mut out: Vec<(u8, f64, Vec<&CaseResult>)> = Vec::new();
        for c in self
            .result
            .cases
            .iter()
            .filter(|c| c.case.is_unstabilised() && c.case.correlation_rho == 0.0)
        {
            match out
                .iter_mut()
                .find(|(a, l, _)| *a == c.case.aircraft && *l == c.case.scale_ft)
            {
                Some((_, _, list)) => list.push(c),
                None => out.push((c.case.aircraft, c.case.scale_ft, vec![c])),
            }
        }
        for (_, _, list) in &mut out {
            list.sort_by(|a, b| {
                a.case
                    .condition
                    .frequency_ratio_nu
                    .total_cmp(&b.case.condition.frequency_ratio_nu)
            });
        }
        out
    }

    fn s1(&self, extra: Option<&ExtraLengthResult>) -> Row {
        let pairs: usize = self.result.cases.iter().map(|c| c.summary.n_pairs).sum();
        let diverged: usize = self
            .result
            .cases
            .iter()
            .map(|c| c.summary.n_diverged_coupled)
            .sum();
        let (long_text, long_ok) = match extra {
            Some(e) => {
                let ok = e.pair.coupled.divergence.is_none();
                let eta = |v: Variable| e.batch_eta.get(v);
                (
                    format!(
                        "; extra-length run ({:.0} s, {}): {}, batch η_β {:.3}±{:.3}, η_φ {:.3}±{:.3}, η_r {:.3}±{:.3}",
                        e.pair.duration_s,
                        e.case.id,
                        if ok { "no divergence" } else { "DIVERGED" },
                        eta(Variable::Beta).mean,
                        eta(Variable::Beta).half_width_95,
                        eta(Variable::Phi).mean,
                        eta(Variable::Phi).half_width_95,
                        eta(Variable::YawRate).mean,
                        eta(Variable::YawRate).half_width_95,
                    ),
                    Some(ok),
                )
            }
            None => ("; extra-length run not made".into(), None),
        };
        let verdict = match (diverged, long_ok) {
            (0, Some(true)) => Verdict::Supported,
            (0, None) => Verdict::Inconclusive,
            _ => Verdict::NotSupported,
        };
        (
            "S1",
            "No divergence: bounded means and variances in every coupled run, including a run of over one hour for A2, L = 500 ft, ν = 2",
            format!("{diverged} of {pairs} coupled runs diverged{long_text}"),
            verdict,
        )
    }

    fn s2(&self) -> Row {
        let cases: Vec<&CaseResult> = self
            .result
            .cases
            .iter()
            .filter(|c| c.case.condition.roll_stiffness_clphi == 0.0)
            .collect();
        let (mut below_one, mut above_one, mut above_band, mut n) = (0, 0, 0, 0);
        let mut best: Option<(f64, f64, &str, Variable)> = None;
        let mut best_single = (f64::NEG_INFINITY, "", Variable::Beta);
        for c in &cases {
            for v in Variable::LATERAL_ETA {
                let m = self.eta(c, v);
                n += 1;
                below_one += usize::from(m.upper() < 1.0);
                above_one += usize::from(m.lower() > 1.0);
                above_band += usize::from(m.lower() > 1.2);
                if best.is_none_or(|b| m.mean > b.0) {
                    best = Some((m.mean, m.half_width_95, c.case.id.as_str(), v));
                }
                if m.max > best_single.0 {
                    best_single = (m.max, c.case.id.as_str(), v);
                }
            }
        }
        let Some((best_mean, best_hw, best_id, best_var)) = best else {
            return (
                "S2",
                S2_TEXT,
                "no unstabilised cases".into(),
                Verdict::Inconclusive,
            );
        };
        let verdict = if below_one > 0 || above_band > 0 {
            Verdict::NotSupported
        } else if best_mean >= 1.10 {
            Verdict::Supported
        } else if best_single.0 >= 1.10 {
            Verdict::Inconclusive
        } else {
            Verdict::NotSupported
        };
        (
            "S2",
            S2_TEXT,
            format!(
                "{above_one} of {n} mean η significantly > 1, {below_one} significantly < 1, {above_band} significantly > 1.2; \
                 largest mean η {best_mean:.3}±{best_hw:.3} ({best_id}, {}); largest single-pair η {:.3} ({}, {})",
                best_var.name(),
                best_single.0,
                best_single.1,
                best_single.2.name()
            ),
            verdict,
        )
    }

    fn s3(&self) -> Row {
        let mut tally = Tally::default();
        let mut parts = Vec::new();
        for scale in [500.0, 1000.0, 2000.0] {
            let (Some(a1), Some(a2)) = (self.base(1, scale, 2.0), self.base(2, scale, 2.0)) else {
                continue;
            };
            for v in Variable::LATERAL_ETA {
                let d = MeanInterval::difference(&self.eta(a2, v), &self.eta(a1, v));
                tally.add(&d);
                parts.push(format!(
                    "L{scale} {}: {:+.3}±{:.3}",
                    v.name(),
                    d.estimate,
                    d.half_width_95
                ));
            }
        }
        (
            "S3",
            "Aircraft 2 is more sensitive than Aircraft 1: η(A2) > η(A1) at comparable settings (ν = 2)",
            format!("η(A2) − η(A1): {}; {}", parts.join(", "), tally.describe()),
            tally.verdict(),
        )
    }

    fn s4(&self) -> Row {
        // β and φ per aircraft (index 0, 1), and r.
        let mut tallies = [Tally::default(); 2];
        let mut r_tally = Tally::default();
        let mut parts = Vec::new();
        for (aircraft, scale, list) in self.nu_series() {
            let (Some(low), Some(high)) = (list.first(), list.last()) else {
                continue;
            };
            if list.len() < 2 {
                continue;
            }
            for v in Variable::LATERAL_ETA {
                let d = self.paired(high, low, v);
                match v {
                    Variable::YawRate => r_tally.add(&d),
                    _ => tallies[usize::from(aircraft == 2)].add(&d),
                }
                parts.push(format!(
                    "A{aircraft} L{scale} {}: {:+.3}±{:.3}",
                    v.name(),
                    d.estimate,
                    d.half_width_95
                ));
            }
        }
        let mut all = tallies[0];
        all.total += tallies[1].total;
        all.predicted += tallies[1].predicted;
        all.opposite += tallies[1].opposite;
        (
            "S4",
            "η rises with ν, clearest for β and φ (r relatively insensitive)",
            format!(
                "η(ν_max) − η(ν_min), paired: {}; β and φ: A1 {}, A2 {}; r: {}",
                parts.join(", "),
                tallies[0].describe(),
                tallies[1].describe(),
                r_tally.describe()
            ),
            all.verdict(),
        )
    }

    fn s5(&self) -> Row {
        let mut tally = Tally::default();
        let mut parts = Vec::new();
        for c in self.result.cases.iter().filter(|c| {
            c.case.is_unstabilised() && c.case.correlation_rho == 0.0 && c.case.scale_ft == 500.0
        }) {
            let Some(large) =
                self.base(c.case.aircraft, 2000.0, c.case.condition.frequency_ratio_nu)
            else {
                continue;
            };
            for v in Variable::LATERAL_ETA {
                let d = MeanInterval::difference(&self.eta(c, v), &self.eta(large, v));
                tally.add(&d);
                parts.push(format!(
                    "A{} ν{:.2} {}: {:+.3}±{:.3}",
                    c.case.aircraft,
                    c.case.condition.frequency_ratio_nu,
                    v.name(),
                    d.estimate,
                    d.half_width_95
                ));
            }
        }
        (
            "S5",
            "η falls as the scale L grows",
            format!(
                "η(L = 500) − η(L = 2000): {}; {}",
                parts.join(", "),
                tally.describe()
            ),
            tally.verdict(),
        )
    }

    fn s6(&self) -> Row {
        let (mut satisfied, mut violated, mut total) = (0, 0, 0);
        let mut satisfied_by_aircraft = [0usize; 2];
        let mut parts = Vec::new();
        for stiff in self
            .result
            .cases
            .iter()
            .filter(|c| c.case.condition.roll_stiffness_clphi != 0.0)
        {
            let k = &stiff.case;
            let Some(free) = self.base(k.aircraft, k.scale_ft, k.condition.frequency_ratio_nu)
            else {
                continue;
            };
            for v in Variable::LATERAL_ETA {
                let (e_s, e_u) = (self.eta(stiff, v), self.eta(free, v));
                let reduction = self.paired(free, stiff, v);
                let excess = e_s.mean - 1.0;
                total += 1;
                let within_zero = excess.abs() <= e_s.half_width_95;
                let far_smaller =
                    reduction.significantly_positive() && excess <= (e_u.mean - 1.0) / 3.0;
                if within_zero || far_smaller {
                    satisfied += 1;
                    satisfied_by_aircraft[usize::from(k.aircraft == 2)] += 1;
                } else if e_s.lower() > 1.0 && !reduction.significantly_positive() {
                    violated += 1;
                }
                parts.push(format!(
                    "{} {}: η {:.3}±{:.3} vs {:.3}±{:.3} without",
                    k.id,
                    v.name(),
                    e_s.mean,
                    e_s.half_width_95,
                    e_u.mean,
                    e_u.half_width_95
                ));
            }
        }
        let verdict = if violated > 0 {
            Verdict::NotSupported
        } else if satisfied == total && total > 0 {
            Verdict::Supported
        } else {
            Verdict::Inconclusive
        };
        (
            "S6",
            "Roll stiffness C_lφ = −0.05 almost eliminates the effect: η − 1 ≈ 0 or far smaller than without it",
            format!(
                "{}; {satisfied} of {total} comparisons eliminated or cut to ≤ 1/3 (A1 {}, A2 {}), {violated} with a significant excess not reduced",
                parts.join(", "),
                satisfied_by_aircraft[0],
                satisfied_by_aircraft[1]
            ),
            verdict,
        )
    }

    fn s7(&self) -> Row {
        let (Some(beta0), Some(base)) = (
            self.find(2, 500.0, 2.0, 0.0, 0.0, 0.1),
            self.base(2, 500.0, 2.0),
        ) else {
            return (
                "S7",
                S7_TEXT,
                "β0 case not run".into(),
                Verdict::Inconclusive,
            );
        };
        let (mut raised, mut lowered, mut top) = (0, 0, 0);
        let mut parts = Vec::new();
        for v in Variable::LATERAL_ETA {
            let d = self.paired(beta0, base, v);
            raised += usize::from(d.significantly_positive());
            lowered += usize::from(d.significantly_negative());
            let best_other = self
                .result
                .cases
                .iter()
                .filter(|c| c.case.id != beta0.case.id)
                .map(|c| self.eta(c, v).mean)
                .fold(f64::NEG_INFINITY, f64::max);
            let mine = self.eta(beta0, v).mean;
            top += usize::from(mine > best_other);
            parts.push(format!(
                "{}: η {mine:.3} (next best case {best_other:.3}), vs β0 = 0 {:+.3}±{:.3}",
                v.name(),
                d.estimate,
                d.half_width_95
            ));
        }
        let verdict = if lowered > 0 || raised == 0 {
            Verdict::NotSupported
        } else if raised == 3 && top >= 2 {
            Verdict::Supported
        } else {
            Verdict::Inconclusive
        };
        (
            "S7",
            S7_TEXT,
            format!(
                "{}; largest of all cases for {top} of 3 variables",
                parts.join(", ")
            ),
            verdict,
        )
    }

    fn s8(&self) -> Row {
        let Some(base) = self.base(2, 500.0, 2.0) else {
            return (
                "S8",
                S8_TEXT,
                "correlation cases not run".into(),
                Verdict::Inconclusive,
            );
        };
        let (mut rising, mut falling, mut saturating) = (0, 0, 0);
        let mut parts = Vec::new();
        for v in Variable::LATERAL_ETA {
            let (Some(at_075), Some(at_1)) = (
                self.find(2, 500.0, 2.0, 0.75, 0.0, 0.0),
                self.find(2, 500.0, 2.0, 1.0, 0.0, 0.0),
            ) else {
                continue;
            };
            let (r075, r1) = (self.ratio(at_075, base, v), self.ratio(at_1, base, v));
            let m1 = MeanInterval::of(&r1);
            let m075 = MeanInterval::of(&r075);
            let late = Difference::paired(&r1, &r075);
            let is_rising = m1.lower() > 1.0;
            rising += usize::from(is_rising);
            falling += usize::from(m1.upper() < 1.0);
            saturating += usize::from(
                is_rising
                    && (!late.significantly_positive() || late.estimate <= (m075.mean - 1.0) / 3.0),
            );
            parts.push(format!(
                "{}: η(0.75)/η(0) {:.3}±{:.3}, η(1)/η(0) {:.3}±{:.3}",
                v.name(),
                m075.mean,
                m075.half_width_95,
                m1.mean,
                m1.half_width_95
            ));
        }
        let verdict = if falling > rising {
            Verdict::NotSupported
        } else if rising >= 2 && saturating == rising {
            Verdict::Supported
        } else {
            Verdict::Inconclusive
        };
        (
            "S8",
            S8_TEXT,
            format!("{}; rising for {rising}, falling for {falling}, saturating by 0.75 for {saturating} of 3", parts.join(", ")),
            verdict,
        )
    }

    fn sigma_alpha(&self, c: &CaseResult) -> MeanInterval {
        c.summary.coupled_stationary_rms.alpha
    }

    fn s9_rise(&self) -> Row {
        let mut tally = Tally::default();
        let mut parts = Vec::new();
        for (aircraft, scale, list) in self.nu_series() {
            let (Some(low), Some(high)) = (list.first(), list.last()) else {
                continue;
            };
            let alpha = |c: &CaseResult| -> Vec<f64> {
                c.pairs
                    .iter()
                    .map(|p| p.coupled.stationary_rms.alpha)
                    .collect()
            };
            let d = Difference::paired(&alpha(high), &alpha(low));
            tally.add(&d);
            parts.push(format!(
                "A{aircraft} L{scale}: {:.4} → {:.4} rad",
                self.sigma_alpha(low).mean,
                self.sigma_alpha(high).mean
            ));
        }
        (
            "S9a",
            "RMS α rises with ν (Fig 13)",
            format!(
                "σ_α from ν_min to ν_max: {}; {}",
                parts.join(", "),
                tally.describe()
            ),
            tally.verdict(),
        )
    }

    fn s9_scale(&self) -> Row {
        // Spread of σ_α across L at fixed ν against the spread across ν at fixed L.
        let series = self.nu_series();
        let mut parts = Vec::new();
        let mut worst: f64 = 0.0;
        let mut nu_spread: f64 = 0.0;
        for aircraft in [1, 2] {
            let of_aircraft: Vec<&(u8, f64, Vec<&CaseResult>)> =
                series.iter().filter(|s| s.0 == aircraft).collect();
            for (_, _, list) in &of_aircraft {
                let values: Vec<f64> = list.iter().map(|c| self.sigma_alpha(c).mean).collect();
                nu_spread = nu_spread.max(spread(&values));
            }
            if let Some((_, _, first)) = of_aircraft.first() {
                for c in first {
                    let nu = c.case.condition.frequency_ratio_nu;
                    let values: Vec<f64> = of_aircraft
                        .iter()
                        .filter_map(|(_, _, l)| {
                            l.iter().find(|x| x.case.condition.frequency_ratio_nu == nu)
                        })
                        .map(|x| self.sigma_alpha(x).mean)
                        .collect();
                    let s = spread(&values);
                    worst = worst.max(s);
                    parts.push(format!("A{aircraft} ν{nu:.2}: {:.0} %", 100.0 * s));
                }
            }
        }
        let verdict = if worst < 0.5 * nu_spread {
            Verdict::Supported
        } else if worst >= nu_spread {
            Verdict::NotSupported
        } else {
            Verdict::Inconclusive
        };
        (
            "S9b",
            "RMS α is relatively independent of the scale L",
            format!(
                "spread max/min − 1 of σ_α across L: {}; largest {:.0} % against {:.0} % across ν",
                parts.join(", "),
                100.0 * worst,
                100.0 * nu_spread
            ),
            verdict,
        )
    }
}

fn spread(values: &[f64]) -> f64 {
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    max / min - 1.0
}

const S2_TEXT: &str = "1 < η ≲ 1.2 for β, φ, r in the unstabilised cases, increases \"of the order of 10 percent\" and \"as high as 1▯ percent\" (A2 or β0 case)";
const S7_TEXT: &str = "An equilibrium sideslip β0 = 0.1 raises η and gives the largest η obtained";
const S8_TEXT: &str =
    "η(ρ)/η(0) rises slowly with the α_g/β_g correlation ρ, flattening by about ρ = 0.5–0.75";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::tests::case_data;
    use crate::data::VariantSet;
    use crate::program::program_of_runs;
    use crate::runs::{run_extra_length, run_program, ProgramConfig};
    use crate::simulate::SimulationConfig;

    fn d(estimate: f64, half_width_95: f64) -> Difference {
        Difference {
            estimate,
            half_width_95,
        }
    }

    #[test]
    fn trend_verdicts() {
        let tally = |ds: &[Difference]| {
            let mut t = Tally::default();
            ds.iter().for_each(|x| t.add(x));
            t.verdict()
        };
        assert_eq!(tally(&[d(0.02, 0.01), d(0.01, 0.02)]), Verdict::Supported);
        assert_eq!(
            tally(&[d(0.02, 0.01), d(0.0, 0.01), d(0.0, 0.01)]),
            Verdict::Inconclusive
        );
        assert_eq!(
            tally(&[d(0.02, 0.01), d(-0.02, 0.01)]),
            Verdict::Inconclusive
        );
        assert_eq!(
            tally(&[d(0.02, 0.01), d(-0.02, 0.01), d(-0.03, 0.01)]),
            Verdict::NotSupported
        );
        assert_eq!(tally(&[]), Verdict::Inconclusive);
    }

    #[test]
    fn claims_table_rows() {
        let data = case_data();
        let program = program_of_runs(&data);
        let cases: Vec<_> = program
            .cases
            .iter()
            .filter(|c| c.scale_ft == 500.0)
            .cloned()
            .collect();
        let config = ProgramConfig {
            replicates: 2,
            base_seed: 3,
            variants: VariantSet::default(),
            simulation: SimulationConfig::default(),
        };
        let result = run_program(&data, &cases, &config).unwrap();
        let rows = evaluate_claims(&result, None, Measure::Circuit);
        let ids: Vec<&str> = rows.iter().map(|r| r.id.as_str()).collect();
        assert_eq!(
            ids,
            ["S1", "S2", "S3", "S4", "S5", "S6", "S7", "S8", "S9a", "S9b"]
        );
        // Without the extra-length run S1 cannot be supported; S5 has no L = 2000 ft cases.
        assert_eq!(rows[0].verdict, Verdict::Inconclusive);
        assert!(rows[4]
            .measured
            .starts_with("η(L = 500) − η(L = 2000): ; 0 of 0"));
        assert_eq!(rows[4].verdict, Verdict::Inconclusive);
        let long = run_extra_length(&data, &program.extra_length[0], &config, 150.0).unwrap();
        let rows = evaluate_claims(&result, Some(&long), Measure::Circuit);
        assert_eq!(rows[0].verdict, Verdict::Supported);
        assert!(rows
            .iter()
            .all(|r| r.variants_label == VariantSet::default().label()));
    }
}
