//! The static (RMIT) runs as the data file records them (Sec 4.1.2): the balance
//! channels, one reading of all six, the raw readings of a run and the run itself
//! at its configuration and flight angles.

use super::columns;
use serde::{Deserialize, Serialize};

/// The six balance channels of the JR3 force balance (wind axes as in Figures 4-3…4-6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum LoadChannel {
    Drag,
    Sideforce,
    Lift,
    RollMoment,
    PitchMoment,
    YawMoment,
}

impl LoadChannel {
    /// All channels, in column order.
    pub const ALL: [LoadChannel; 6] = [
        LoadChannel::Drag,
        LoadChannel::Sideforce,
        LoadChannel::Lift,
        LoadChannel::RollMoment,
        LoadChannel::PitchMoment,
        LoadChannel::YawMoment,
    ];

    /// Column name in `data/tunnel/static_rmit.csv` ([`columns::STATIC_LOADS`], in
    /// the order of [`LoadChannel::ALL`], which is the declaration order).
    pub fn column(self) -> &'static str {
        columns::STATIC_LOADS[self as usize].name
    }
}

/// Forces (N) and moments (N·m) of one balance reading. Field names keep the SI unit
/// symbols of the data-file columns (`drag_N`, `mx_Nm`), hence the lint exception.
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BalanceLoads {
    pub drag_N: f64,
    pub sideforce_N: f64,
    pub lift_N: f64,
    pub mx_Nm: f64,
    pub my_Nm: f64,
    pub mz_Nm: f64,
}

impl BalanceLoads {
    /// Value of one channel.
    pub fn get(&self, channel: LoadChannel) -> f64 {
        match channel {
            LoadChannel::Drag => self.drag_N,
            LoadChannel::Sideforce => self.sideforce_N,
            LoadChannel::Lift => self.lift_N,
            LoadChannel::RollMoment => self.mx_Nm,
            LoadChannel::PitchMoment => self.my_Nm,
            LoadChannel::YawMoment => self.mz_Nm,
        }
    }

    /// Mutable access to one channel.
    pub fn get_mut(&mut self, channel: LoadChannel) -> &mut f64 {
        match channel {
            LoadChannel::Drag => &mut self.drag_N,
            LoadChannel::Sideforce => &mut self.sideforce_N,
            LoadChannel::Lift => &mut self.lift_N,
            LoadChannel::RollMoment => &mut self.mx_Nm,
            LoadChannel::PitchMoment => &mut self.my_Nm,
            LoadChannel::YawMoment => &mut self.mz_Nm,
        }
    }

    /// Channel-wise combination f(self, other).
    pub fn zip_with(&self, other: &BalanceLoads, f: impl Fn(f64, f64) -> f64) -> BalanceLoads {
        let mut out = BalanceLoads::default();
        for c in LoadChannel::ALL {
            *out.get_mut(c) = f(self.get(c), other.get(c));
        }
        out
    }
}

/// One averaged balance reading and the mid-time of its averaging window (s after tare).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BalanceReading {
    pub mid_time_s: f64,
    pub loads: BalanceLoads,
}

/// The four readings of one static run (Sec 4.1.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RawBalanceReadings {
    /// 5-s average just after reaching speed.
    pub pre: BalanceReading,
    /// 2-min average.
    pub main: BalanceReading,
    /// 5-s average just after the main window.
    pub post: BalanceReading,
    /// 5-s average after the turbine is switched off (drift only).
    pub wind_off: BalanceReading,
}

/// One static run: a drift-corrected 2-minute average at one (Λ, I, α, β).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticRun {
    pub sweep_le_deg: f64,
    pub turbulence_intensity_pct: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub airspeed_m_s: f64,
    /// Drift-corrected averages (Sec 4.1.2).
    #[serde(flatten)]
    pub loads: BalanceLoads,
    /// The four raw readings of the run, when the file carries them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub raw: Option<RawBalanceReadings>,
}

impl StaticRun {
    /// The configuration (Λ_LE, I) the run belongs to.
    pub fn configuration(&self) -> StaticConfiguration {
        StaticConfiguration {
            sweep_le_deg: self.sweep_le_deg,
            turbulence_intensity_pct: self.turbulence_intensity_pct,
        }
    }

    /// Angle of attack or sideslip, in degrees.
    pub fn angle_deg(&self, angle: FlightAngle) -> f64 {
        match angle {
            FlightAngle::Alpha => self.alpha_deg,
            FlightAngle::Beta => self.beta_deg,
        }
    }
}

/// A wing/flow configuration of the static tests (one of Figures 4-3…4-6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StaticConfiguration {
    pub sweep_le_deg: f64,
    pub turbulence_intensity_pct: f64,
}

/// The two flight angles of the static test matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FlightAngle {
    Alpha,
    Beta,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn load_columns_follow_the_channel_order() {
        let names: Vec<&str> = LoadChannel::ALL.iter().map(|c| c.column()).collect();
        assert_eq!(
            names,
            ["drag_N", "sideforce_N", "lift_N", "mx_Nm", "my_Nm", "mz_Nm"]
        );
        // The field names of a reading are the column names.
        let loads = serde_json::to_value(BalanceLoads::default()).unwrap();
        for name in names {
            assert!(loads.get(name).is_some(), "{name}");
        }
    }
}
