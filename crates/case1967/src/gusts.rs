//! Case's gust block (Fig 3, Appendix C): three independent noise sources, the
//! correlator, the α_g/β_g filters and the p̂_g filter, discretised exactly and
//! driven by one seeded ChaCha8 stream per gust sample.
//!
//! A *unit* sample (σ̂ = 1, no correlation) is generated once per
//! (aircraft, scale, sample index) and then scaled for each case: α_g and β_g
//! are the correlator's mix of two independent filter outputs (by linearity,
//! the same joint process as mixing the noises ahead of identical filters), so
//! the sample does not depend on ν, on ρ, on C_lφ, β0 or on any variant switch.
//! Coupled and uncoupled arms, and every case of the same aircraft and scale,
//! see the same noise: common random numbers.

use super::data::{AircraftData, PgLevel, ProgramData};
use super::model::{GustInputs, GustLanes, LANES};
use super::Case1967Error;
use mavpc_numerics::turbulence::filters::{GUST_ANGLE, GUST_ANGLE_RATE, ROLL_RATE_GUST};
use mavpc_numerics::turbulence::{
    case_gust_angle_filter, case_roll_gradient_filter, Correlator, DiscreteShapingFilter,
    FixedGustProcess, ShapingFilter,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Which family of gust samples a stream belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SampleKind {
    /// The ≈400 s replicate runs.
    Replicate,
    /// The extra-length run(s).
    ExtraLength,
}

/// Identifies one gust sample: the ChaCha8 stream number is
/// kind (bit 63) | aircraft (bits 56–62) | scale in ft (bits 32–55) | index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct GustSampleId {
    pub kind: SampleKind,
    pub aircraft: u8,
    pub scale_ft: u32,
    pub index: u32,
}

impl GustSampleId {
    pub fn stream(&self) -> u64 {
        let kind = match self.kind {
            SampleKind::Replicate => 0u64,
            SampleKind::ExtraLength => 1u64,
        };
        (kind << 63)
            | (u64::from(self.aircraft & 0x7f) << 56)
            | (u64::from(self.scale_ft & 0x00ff_ffff) << 32)
            | u64::from(self.index)
    }

    /// The generator of this sample: ChaCha8 seeded with `base_seed`, on
    /// its own stream.
    pub fn rng(&self, base_seed: u64) -> ChaCha8Rng {
        let mut rng = ChaCha8Rng::seed_from_u64(base_seed);
        rng.set_stream(self.stream());
        rng
    }
}

/// The scale L in whole feet, as used in stream numbers.
pub fn scale_ft_key(scale_ft: f64) -> Result<u32, Case1967Error> {
    if scale_ft.fract() == 0.0 && scale_ft > 0.0 && scale_ft < f64::from(1u32 << 24) {
        Ok(scale_ft as u32)
    } else {
        Err(Case1967Error::InvalidSetting {
            name: "scale_ft",
            reason: format!("expected a whole number of feet below 2^24, got {scale_ft}"),
        })
    }
}

/// Filters of one aircraft and scale, continuous and discretised at the
/// gust step h (airseconds).
#[derive(Debug, Clone)]
pub struct GustFilterBank {
    pub k0: f64,
    pub step_asec: f64,
    pub angle: ShapingFilter,
    pub roll: ShapingFilter,
    angle_discrete: DiscreteShapingFilter,
    roll_discrete: DiscreteShapingFilter,
    outputs: [usize; 3],
}

impl GustFilterBank {
    pub fn new(k0: f64, step_asec: f64) -> Result<Self, Case1967Error> {
        let angle = case_gust_angle_filter(k0)?;
        let roll = case_roll_gradient_filter(k0)?;
        let missing =
            |name: &str| Case1967Error::Numerical(format!("filter output '{name}' missing"));
        let outputs = [
            angle
                .output_index(GUST_ANGLE)
                .ok_or_else(|| missing(GUST_ANGLE))?,
            angle
                .output_index(GUST_ANGLE_RATE)
                .ok_or_else(|| missing(GUST_ANGLE_RATE))?,
            roll.output_index(ROLL_RATE_GUST)
                .ok_or_else(|| missing(ROLL_RATE_GUST))?,
        ];
        Ok(Self {
            k0,
            step_asec,
            angle_discrete: DiscreteShapingFilter::new(&angle, step_asec)?,
            roll_discrete: DiscreteShapingFilter::new(&roll, step_asec)?,
            angle,
            roll,
            outputs,
        })
    }
}

/// One instant of the unit gust sample: two independent unit α/β-type
/// filter outputs with their rates, and the unit p̂_g filter output.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct UnitGust {
    pub angle: [f64; 2],
    pub angle_rate: [f64; 2],
    pub roll_rate: f64,
}

/// States of Case's α_g/β_g filter and of his p̂_g filter.
const ANGLE_STATES: usize = 3;
const ROLL_STATES: usize = 5;

/// Generates a unit gust sample at the bank's step (fixed-size filters: this
/// is the inner loop of the program of runs).
pub struct UnitGustGenerator {
    outputs: [usize; 3],
    rng: ChaCha8Rng,
    first: FixedGustProcess<ANGLE_STATES>,
    second: FixedGustProcess<ANGLE_STATES>,
    roll: FixedGustProcess<ROLL_STATES>,
}

impl UnitGustGenerator {
    /// Stationary start; draws in the fixed order first, second, roll.
    pub fn new(bank: &GustFilterBank, mut rng: ChaCha8Rng) -> Result<Self, Case1967Error> {
        let first = FixedGustProcess::stationary(&bank.angle_discrete, &mut rng)?;
        let second = FixedGustProcess::stationary(&bank.angle_discrete, &mut rng)?;
        let roll = FixedGustProcess::stationary(&bank.roll_discrete, &mut rng)?;
        Ok(Self {
            outputs: bank.outputs,
            rng,
            first,
            second,
            roll,
        })
    }

    pub fn current(&self) -> UnitGust {
        let [y, dy, p] = self.outputs;
        UnitGust {
            angle: [self.first.output(y), self.second.output(y)],
            angle_rate: [self.first.output(dy), self.second.output(dy)],
            roll_rate: self.roll.output(p),
        }
    }

    /// Advances by one step h and returns the new sample.
    pub fn advance(&mut self) -> UnitGust {
        self.first.advance(&mut self.rng);
        self.second.advance(&mut self.rng);
        self.roll.advance(&mut self.rng);
        self.current()
    }
}

/// Scales a unit sample into the gust inputs of one case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GustScaling {
    pub sigma_hat: f64,
    pub correlator: Correlator,
    pub roll_gain: f64,
}

impl GustScaling {
    pub fn new(
        aircraft: &AircraftData,
        program: &ProgramData,
        scale_ft: f64,
        correlation_rho: f64,
        pg_level: PgLevel,
    ) -> Result<Self, Case1967Error> {
        let sigma_hat = program.gust_intensity_fps.value / aircraft.airspeed_fps.value;
        Ok(Self {
            sigma_hat,
            correlator: Correlator::from_correlation(correlation_rho)?,
            roll_gain: roll_gust_gain(pg_level, aircraft.break_frequency_k0(scale_ft), sigma_hat),
        })
    }

    /// α_g = σ̂·n4-mix, β_g = σ̂·n5-mix (Appendix C correlator), α̇_g alike,
    /// p̂_g = gain·unit output.
    #[inline(always)]
    pub fn apply(&self, u: &UnitGust) -> GustInputs {
        let (alpha_g, beta_g) = self.correlator.mix(u.angle[0], u.angle[1]);
        let (alpha_g_rate, _) = self.correlator.mix(u.angle_rate[0], u.angle_rate[1]);
        GustInputs {
            alpha_g: self.sigma_hat * alpha_g,
            alpha_g_rate: self.sigma_hat * alpha_g_rate,
            beta_g: self.sigma_hat * beta_g,
            p_g: self.roll_gain * u.roll_rate,
        }
    }
}

impl GustScaling {
    /// [`GustScaling::apply`] in every lane.
    #[inline(always)]
    pub fn apply_lanes(&self, u: &[UnitGust; LANES]) -> GustLanes {
        let mut lanes = GustLanes::default();
        for (l, u) in u.iter().enumerate() {
            let g = self.apply(u);
            lanes.alpha_g[l] = g.alpha_g;
            lanes.alpha_g_rate[l] = g.alpha_g_rate;
            lanes.beta_g[l] = g.beta_g;
            lanes.p_g[l] = g.p_g;
        }
        lanes
    }
}

/// Gain on the unit p̂_g filter: σ̂ at the spectral level; σ̂/√k0 at the
/// Table IV level (its printed σ_pg = 6.94√k0·σ̂ against the filter's
/// 6.92k0·σ̂); 0 when off.
pub fn roll_gust_gain(pg_level: PgLevel, k0: f64, sigma_hat: f64) -> f64 {
    match pg_level {
        PgLevel::Spectral => sigma_hat,
        PgLevel::TableIv => sigma_hat / k0.sqrt(),
        PgLevel::Off => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_distinct_and_reproducible() {
        let id = |kind, aircraft, scale_ft, index| GustSampleId {
            kind,
            aircraft,
            scale_ft,
            index,
        };
        let a = id(SampleKind::Replicate, 2, 500, 7);
        let others = [
            id(SampleKind::ExtraLength, 2, 500, 7),
            id(SampleKind::Replicate, 1, 500, 7),
            id(SampleKind::Replicate, 2, 1000, 7),
            id(SampleKind::Replicate, 2, 500, 8),
        ];
        for o in others {
            assert_ne!(a.stream(), o.stream());
        }
        let bank = GustFilterBank::new(0.075, 0.0173).unwrap();
        let draw = |id: GustSampleId| {
            let mut g = UnitGustGenerator::new(&bank, id.rng(42)).unwrap();
            (0..50).map(|_| g.advance().angle[0]).collect::<Vec<_>>()
        };
        assert_eq!(draw(a), draw(a));
        assert_ne!(draw(a), draw(others[3]));
        assert!(scale_ft_key(500.5).is_err());
    }

    #[test]
    fn correlated_gusts_have_the_set_correlation() {
        // Sample correlation of α_g and β_g against ρ, Fisher-z interval on
        // effectively independent samples (thinned to 10/k0 apart).
        let k0 = 0.13;
        let bank = GustFilterBank::new(k0, 1.0 / k0).unwrap();
        let id = GustSampleId {
            kind: SampleKind::Replicate,
            aircraft: 1,
            scale_ft: 500,
            index: 0,
        };
        let mut g = UnitGustGenerator::new(&bank, id.rng(1)).unwrap();
        let scaling = GustScaling {
            sigma_hat: 0.04,
            correlator: Correlator::from_correlation(0.5).unwrap(),
            roll_gain: 0.04,
        };
        let n = 20_000;
        let (mut saa, mut sbb, mut sab) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            for _ in 0..9 {
                g.advance();
            }
            let gi = scaling.apply(&g.advance());
            saa += gi.alpha_g * gi.alpha_g;
            sbb += gi.beta_g * gi.beta_g;
            sab += gi.alpha_g * gi.beta_g;
        }
        let r: f64 = sab / (saa * sbb).sqrt();
        // Lag-1 correlation at 10/k0 is ≈ e^{−10}: independent for this purpose.
        assert!(
            (r.atanh() - 0.5f64.atanh()).abs() < 3.0 / (n as f64 - 3.0).sqrt(),
            "{r}"
        );
    }
}
