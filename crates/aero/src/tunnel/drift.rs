//! Balance drift correction of the static runs (Sec 4.1.2).
//!
//! The text fixes the procedure but not the algorithm: the balance is tared, the tunnel
//! is brought to speed, a 5-s average ("pre"), a 2-min average ("main") and another 5-s
//! average ("post") are taken, the turbine is switched off and a last 5-s average
//! ("wind off") is taken; "the three short measurements are then used to find the rates
//! of drift and the average amount of drift present during the two minute test".
//!
//! The algorithm chosen here assumes a drift d(t) linear in time over the run and a
//! constant aerodynamic load while the wind is on:
//! - pre and post both read load + drift, so their difference is pure drift:
//!   rate r = (post − pre)/(t_post − t_pre);
//! - with the wind off the balance reads drift only, so the wind-off reading is the zero
//!   at its own time: d(t) = wind_off + r·(t − t_wind_off);
//! - the average of a linear drift over the 2-min window is its value at the window's
//!   mid-time, so corrected = main − d(t_main).
//!
//! It uses all three short readings, needs no assumption that the tare at t = 0 held,
//! and is exact for any linear drift.

use super::static_runs::{BalanceLoads, RawBalanceReadings, StaticRun};
use super::TunnelError;

/// Drift-corrected 2-min averages of one run (see the module documentation).
pub fn drift_corrected_loads(raw: &RawBalanceReadings) -> Result<BalanceLoads, TunnelError> {
    let interval_s = raw.post.mid_time_s - raw.pre.mid_time_s;
    if interval_s == 0.0 {
        return Err(TunnelError::CoincidentDriftReadings {
            time_s: raw.pre.mid_time_s,
        });
    }
    let rate = raw
        .post
        .loads
        .zip_with(&raw.pre.loads, |post, pre| (post - pre) / interval_s);
    let lag_s = raw.main.mid_time_s - raw.wind_off.mid_time_s;
    let drift_at_main = raw
        .wind_off
        .loads
        .zip_with(&rate, |zero, r| zero + r * lag_s);
    Ok(raw
        .main
        .loads
        .zip_with(&drift_at_main, |main, drift| main - drift))
}

/// The runs with their loads replaced by the drift-corrected values wherever raw readings
/// are present (runs without raw readings are returned unchanged).
pub fn drift_correct_runs(runs: &[StaticRun]) -> Result<Vec<StaticRun>, TunnelError> {
    runs.iter()
        .map(|run| {
            let mut corrected = run.clone();
            if let Some(raw) = &run.raw {
                corrected.loads = drift_corrected_loads(raw)?;
            }
            Ok(corrected)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tunnel::{BalanceReading, LoadChannel};

    #[test]
    fn removes_any_linear_drift_exactly() {
        let load = BalanceLoads {
            drag_N: 1.1,
            sideforce_N: 0.4,
            lift_N: 6.2,
            mx_Nm: 0.12,
            my_Nm: -0.21,
            mz_Nm: -0.08,
        };
        // Drift d(t) = d0 + r·t with a nonzero offset (the tare need not hold).
        let offset = BalanceLoads {
            lift_N: 0.05,
            my_Nm: -0.01,
            ..Default::default()
        };
        let rate = BalanceLoads {
            drag_N: 2e-4,
            lift_N: -1e-3,
            mz_Nm: 3e-5,
            ..Default::default()
        };
        let reading = |t: f64, wind_on: bool| BalanceReading {
            mid_time_s: t,
            loads: offset
                .zip_with(&rate, |d0, r| d0 + r * t)
                .zip_with(&load, |d, l| if wind_on { d + l } else { d }),
        };
        let raw = RawBalanceReadings {
            pre: reading(32.5, true),
            main: reading(95.0, true),
            post: reading(157.5, true),
            wind_off: reading(222.5, false),
        };
        let corrected = drift_corrected_loads(&raw).unwrap();
        for c in LoadChannel::ALL {
            assert!((corrected.get(c) - load.get(c)).abs() < 1e-12, "{c:?}");
        }
        let mut bad = raw;
        bad.post.mid_time_s = bad.pre.mid_time_s;
        assert!(drift_corrected_loads(&bad).is_err());
    }
}
