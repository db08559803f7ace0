//! The tunnel data files: their schemas, and their rows as typed runs.
//!
//! Shared by the Chapter 4 steps. A user's own data must follow these schemas
//! (also documented in `data/README.md`); `mavpc reconstruct-data` writes
//! files that do.

use mavpc_aero::tunnel::{
    BalanceLoads, BalanceReading, DynamicFamily, DynamicRun, LoadChannel, PointType,
    RawBalanceReadings, StaticRun, TurbulenceGrid,
};
use mavpc_engine::InputFile;
use mavpc_ingest::{ColumnSpec, CsvSchema};

/// Allowed levels of the static test matrix (Sec 4.1.2); an empty list allows
/// any value.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StaticLevels {
    pub sweep_le_deg: Vec<f64>,
    pub turbulence_intensity_pct: Vec<f64>,
    pub alpha_deg: Vec<f64>,
    pub beta_deg: Vec<f64>,
}

impl Default for StaticLevels {
    /// The RMIT test matrix of Sec 4.1.2.
    fn default() -> Self {
        Self {
            sweep_le_deg: vec![0.0, 10.0],
            turbulence_intensity_pct: vec![1.2, 7.4],
            alpha_deg: vec![-5.0, 0.0, 5.0, 10.0, 15.0],
            beta_deg: vec![0.0, -3.0, -6.0, -9.0],
        }
    }
}

fn with_levels(spec: ColumnSpec, levels: &[f64]) -> ColumnSpec {
    if levels.is_empty() {
        spec
    } else {
        spec.levels(levels)
    }
}

const READINGS: [&str; 4] = ["pre", "main", "post", "wind_off"];

/// Schema of `data/tunnel/static_rmit.csv`; `with_raw` adds the raw balance
/// readings (pre, main, post, wind-off) used for drift correction.
pub fn static_schema(levels: &StaticLevels, with_raw: bool) -> CsvSchema {
    let mut columns = vec![
        with_levels(
            ColumnSpec::number("sweep_le_deg", "deg", "leading-edge sweep Λ"),
            &levels.sweep_le_deg,
        ),
        with_levels(
            ColumnSpec::number("turbulence_intensity_pct", "%", "turbulence intensity I"),
            &levels.turbulence_intensity_pct,
        ),
        with_levels(
            ColumnSpec::number("alpha_deg", "deg", "angle of attack α"),
            &levels.alpha_deg,
        ),
        with_levels(
            ColumnSpec::number("beta_deg", "deg", "sideslip β (negative as tested)"),
            &levels.beta_deg,
        ),
        ColumnSpec::number("airspeed_m_s", "m/s", "tunnel speed"),
        ColumnSpec::number("drag_N", "N", "drag (drift-corrected 2-min average)"),
        ColumnSpec::number("sideforce_N", "N", "side force"),
        ColumnSpec::number("lift_N", "N", "lift"),
        ColumnSpec::number("mx_Nm", "N·m", "rolling moment"),
        ColumnSpec::number("my_Nm", "N·m", "pitching moment"),
        ColumnSpec::number("mz_Nm", "N·m", "yawing moment"),
    ];
    if with_raw {
        for reading in READINGS {
            columns.push(ColumnSpec::number(
                format!("{reading}_mid_time_s"),
                "s",
                "mid-time of the raw reading",
            ));
            for channel in LoadChannel::ALL {
                columns.push(ColumnSpec::number(
                    format!("{reading}_{}", channel.column()),
                    if channel.column().ends_with("_N") {
                        "N"
                    } else {
                        "N·m"
                    },
                    "raw balance reading",
                ));
            }
        }
    }
    CsvSchema {
        description: "static RMIT tunnel data (Sec 4.1)",
        columns,
        key: vec![
            "sweep_le_deg",
            "turbulence_intensity_pct",
            "alpha_deg",
            "beta_deg",
        ],
    }
}

/// The static runs of a file, drift-corrected when it carries raw readings.
pub fn read_static(
    file: &InputFile,
    levels: &StaticLevels,
) -> anyhow::Result<(Vec<StaticRun>, bool)> {
    let with_raw = mavpc_ingest::header_columns(&file.bytes)
        .iter()
        .any(|c| c == "pre_mid_time_s");
    let df = mavpc_ingest::read_csv(&file.path, &file.bytes, &static_schema(levels, with_raw))?;
    let col = |name: &str| mavpc_ingest::numbers(&df, name);
    let loads_of = |prefix: &str| -> Vec<BalanceLoads> {
        let c: Vec<Vec<f64>> = LoadChannel::ALL
            .iter()
            .map(|ch| col(&format!("{prefix}{}", ch.column())))
            .collect();
        (0..df.height())
            .map(|i| BalanceLoads {
                drag_N: c[0][i],
                sideforce_N: c[1][i],
                lift_N: c[2][i],
                mx_Nm: c[3][i],
                my_Nm: c[4][i],
                mz_Nm: c[5][i],
            })
            .collect()
    };
    let loads = loads_of("");
    let raw: Vec<Option<RawBalanceReadings>> = if with_raw {
        let readings: Vec<(Vec<f64>, Vec<BalanceLoads>)> = READINGS
            .iter()
            .map(|r| (col(&format!("{r}_mid_time_s")), loads_of(&format!("{r}_"))))
            .collect();
        let reading = |k: usize, i: usize| BalanceReading {
            mid_time_s: readings[k].0[i],
            loads: readings[k].1[i],
        };
        (0..df.height())
            .map(|i| {
                Some(RawBalanceReadings {
                    pre: reading(0, i),
                    main: reading(1, i),
                    post: reading(2, i),
                    wind_off: reading(3, i),
                })
            })
            .collect()
    } else {
        vec![None; df.height()]
    };
    let (sweep, intensity, alpha, beta, speed) = (
        col("sweep_le_deg"),
        col("turbulence_intensity_pct"),
        col("alpha_deg"),
        col("beta_deg"),
        col("airspeed_m_s"),
    );
    let runs: Vec<StaticRun> = (0..df.height())
        .map(|i| StaticRun {
            sweep_le_deg: sweep[i],
            turbulence_intensity_pct: intensity[i],
            alpha_deg: alpha[i],
            beta_deg: beta[i],
            airspeed_m_s: speed[i],
            loads: loads[i],
            raw: raw[i],
        })
        .collect();
    let runs = if with_raw {
        mavpc_aero::tunnel::drift_correct_runs(&runs)
            .map_err(|e| anyhow::anyhow!("{}: drift correction: {e}", file.path))?
    } else {
        runs
    };
    Ok((runs, with_raw))
}

/// Schema of `data/tunnel/dynamic_reef_{sweep,dihedral}.csv` (Sec 4.2).
pub fn dynamic_schema() -> CsvSchema {
    CsvSchema {
        description: "dynamic REEF tunnel data (Sec 4.2)",
        columns: vec![
            ColumnSpec::text("run_id", "run identifier"),
            ColumnSpec::text("family", "model family").text_levels(&["sweep", "dihedral"]),
            ColumnSpec::number("std_order", "1", "standard order of the design point"),
            ColumnSpec::number("run_order", "1", "randomized run order"),
            ColumnSpec::text("point_type", "design point").text_levels(&[
                "factorial",
                "axial",
                "center",
            ]),
            ColumnSpec::text("grid", "turbulence grid").text_levels(&["none", "grid1", "grid2"]),
            ColumnSpec::number("turbulence_intensity_pct", "%", "turbulence intensity I"),
            ColumnSpec::number("sweep_le_deg", "deg", "leading-edge sweep Λ"),
            ColumnSpec::number("dihedral_deg", "deg", "dihedral Γ"),
            ColumnSpec::number("alpha_deg", "deg", "angle of attack α"),
            ColumnSpec::number("alpha_dot_deg_s", "deg/s", "pitch-plunge rate α̇"),
            ColumnSpec::number("theta_dot_deg_s", "deg/s", "pitch rate θ̇ (signed)"),
            ColumnSpec::number("airspeed_m_s", "m/s", "tunnel speed"),
            ColumnSpec::number("dynamic_pressure_Pa", "Pa", "dynamic pressure"),
            ColumnSpec::number("CL", "1", "lift coefficient"),
            ColumnSpec::number("CD", "1", "drag coefficient"),
            ColumnSpec::number("CM", "1", "pitching-moment coefficient"),
            ColumnSpec::number("lift_N", "N", "lift"),
            ColumnSpec::number("drag_N", "N", "drag"),
            ColumnSpec::number("pitch_moment_Nm", "N·m", "pitching moment"),
        ],
        key: vec!["run_id"],
    }
}

/// The dynamic runs of a file.
pub fn read_dynamic(file: &InputFile) -> anyhow::Result<Vec<DynamicRun>> {
    let df = mavpc_ingest::read_csv(&file.path, &file.bytes, &dynamic_schema())?;
    let num = |name: &str| mavpc_ingest::numbers(&df, name);
    let text = |name: &str| mavpc_ingest::texts(&df, name);
    let (run_id, family, point, grid) = (
        text("run_id"),
        text("family"),
        text("point_type"),
        text("grid"),
    );
    let columns: Vec<Vec<f64>> = [
        "std_order",
        "run_order",
        "turbulence_intensity_pct",
        "sweep_le_deg",
        "dihedral_deg",
        "alpha_deg",
        "alpha_dot_deg_s",
        "theta_dot_deg_s",
        "airspeed_m_s",
        "dynamic_pressure_Pa",
        "CL",
        "CD",
        "CM",
        "lift_N",
        "drag_N",
        "pitch_moment_Nm",
    ]
    .iter()
    .map(|c| num(c))
    .collect();
    Ok((0..df.height())
        .map(|i| DynamicRun {
            run_id: run_id[i].clone(),
            family: if family[i] == "sweep" {
                DynamicFamily::Sweep
            } else {
                DynamicFamily::Dihedral
            },
            std_order: columns[0][i] as u32,
            run_order: columns[1][i] as u32,
            point_type: match point[i].as_str() {
                "factorial" => PointType::Factorial,
                "axial" => PointType::Axial,
                _ => PointType::Center,
            },
            grid: match grid[i].as_str() {
                "none" => TurbulenceGrid::None,
                "grid1" => TurbulenceGrid::Grid1,
                _ => TurbulenceGrid::Grid2,
            },
            turbulence_intensity_pct: columns[2][i],
            sweep_le_deg: columns[3][i],
            dihedral_deg: columns[4][i],
            alpha_deg: columns[5][i],
            alpha_dot_deg_s: columns[6][i],
            theta_dot_deg_s: columns[7][i],
            airspeed_m_s: columns[8][i],
            dynamic_pressure_Pa: columns[9][i],
            CL: columns[10][i],
            CD: columns[11][i],
            CM: columns[12][i],
            lift_N: columns[13][i],
            drag_N: columns[14][i],
            pitch_moment_Nm: columns[15][i],
        })
        .collect())
}

/// The provenance note every table and figure computed from `file` carries:
/// files written by `mavpc reconstruct-data` declare themselves reconstructed
/// in their header comment.
pub fn provenance_note(file: &InputFile) -> String {
    let reconstructed = file
        .bytes
        .split(|&b| b == b'\n')
        .take_while(|l| l.first() == Some(&b'#'))
        .any(|l| {
            String::from_utf8_lossy(l)
                .to_ascii_lowercase()
                .contains("reconstructed")
        });
    if reconstructed {
        format!(
            "Computed from reconstructed data ({}), not measurements: see data/README.md.",
            file.path
        )
    } else {
        format!("Computed from {}.", file.path)
    }
}
