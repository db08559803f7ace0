//! The tunnel data files: their schemas, and their rows as typed runs.
//!
//! Shared by the Chapter 4 steps. A user's own data must follow these schemas
//! (also documented in `data/README.md`); `mavpc reconstruct-data` writes
//! files that do.

use mavpc_aero::tunnel::columns::{self, Column, ColumnKind};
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

/// The ingestion spec of a declared column, under `name`.
fn spec_named(name: impl Into<String>, column: &Column) -> ColumnSpec {
    match column.kind {
        ColumnKind::Number => ColumnSpec::number(name, column.unit, column.meaning),
        ColumnKind::Text => ColumnSpec::text(name, column.meaning),
    }
}

/// The ingestion spec of a declared column.
fn spec(column: &Column) -> ColumnSpec {
    spec_named(column.name, column)
}

/// Schema of `data/tunnel/static_rmit.csv`; `with_raw` adds the raw balance
/// readings (pre, main, post, wind-off) used for drift correction.
pub fn static_schema(levels: &StaticLevels, with_raw: bool) -> CsvSchema {
    let mut specs = vec![
        with_levels(spec(&columns::SWEEP_LE), &levels.sweep_le_deg),
        with_levels(
            spec(&columns::TURBULENCE_INTENSITY),
            &levels.turbulence_intensity_pct,
        ),
        with_levels(spec(&columns::ALPHA), &levels.alpha_deg),
        with_levels(spec(&columns::BETA), &levels.beta_deg),
        spec(&columns::AIRSPEED),
    ];
    specs.extend(columns::STATIC_LOADS.iter().map(spec));
    if with_raw {
        for reading in columns::RAW_READINGS {
            for (name, column) in columns::raw_reading_columns(reading) {
                specs.push(spec_named(name, &column));
            }
        }
    }
    CsvSchema {
        description: "static RMIT tunnel data (Sec 4.1)",
        columns: specs,
        key: columns::STATIC_KEY.to_vec(),
    }
}

/// The static runs of a file, drift-corrected when it carries raw readings.
pub fn read_static(
    file: &InputFile,
    levels: &StaticLevels,
) -> anyhow::Result<(Vec<StaticRun>, bool)> {
    let raw_names: Vec<Vec<String>> = columns::RAW_READINGS
        .iter()
        .map(|reading| {
            columns::raw_reading_columns(reading)
                .into_iter()
                .map(|(name, _)| name)
                .collect()
        })
        .collect();
    let with_raw = mavpc_ingest::header_columns(&file.bytes)
        .iter()
        .any(|c| *c == raw_names[0][0]);
    let df = mavpc_ingest::read_csv(&file.path, &file.bytes, &static_schema(levels, with_raw))?;
    let col = |name: &str| mavpc_ingest::numbers(&df, name);
    // The loads of every row from the six load columns `names` (channel order).
    let loads_of = |names: &[&str]| -> Vec<BalanceLoads> {
        let c: Vec<Vec<f64>> = names.iter().map(|name| col(name)).collect();
        (0..df.height())
            .map(|i| {
                let mut loads = BalanceLoads::default();
                for (k, &channel) in LoadChannel::ALL.iter().enumerate() {
                    *loads.get_mut(channel) = c[k][i];
                }
                loads
            })
            .collect()
    };
    let loads = loads_of(&columns::STATIC_LOADS.map(|c| c.name));
    let raw: Vec<Option<RawBalanceReadings>> = if with_raw {
        let readings: Vec<(Vec<f64>, Vec<BalanceLoads>)> = raw_names
            .iter()
            .map(|names| {
                let loads: Vec<&str> = names[1..].iter().map(String::as_str).collect();
                (col(&names[0]), loads_of(&loads))
            })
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
    let [sweep, intensity, alpha, beta, speed] = columns::STATIC_CONDITIONS.map(|c| col(c.name));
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

/// The ingestion spec of a dynamic column: the label columns allow the names
/// of their kind only.
fn dynamic_spec(column: &Column) -> ColumnSpec {
    let labels: Vec<&'static str> = if *column == columns::FAMILY {
        DynamicFamily::ALL.map(DynamicFamily::name).to_vec()
    } else if *column == columns::POINT_TYPE {
        PointType::ALL.map(PointType::name).to_vec()
    } else if *column == columns::GRID {
        TurbulenceGrid::ALL.map(TurbulenceGrid::name).to_vec()
    } else {
        return spec(column);
    };
    spec(column).text_levels(&labels)
}

/// Schema of `data/tunnel/dynamic_reef_{sweep,dihedral}.csv` (Sec 4.2).
pub fn dynamic_schema() -> CsvSchema {
    CsvSchema {
        description: "dynamic REEF tunnel data (Sec 4.2)",
        columns: columns::DYNAMIC.iter().map(dynamic_spec).collect(),
        key: vec![columns::RUN_ID.name],
    }
}

/// The one of `all` whose `name` is `label` (a cell validated against those names).
fn labelled<T: Copy>(all: &[T], name: fn(T) -> &'static str, label: &str) -> T {
    *all.iter()
        .find(|&&v| name(v) == label)
        .expect("the cell was validated against these names")
}

/// The dynamic runs of a file.
pub fn read_dynamic(file: &InputFile) -> anyhow::Result<Vec<DynamicRun>> {
    let df = mavpc_ingest::read_csv(&file.path, &file.bytes, &dynamic_schema())?;
    let num = |c: &Column| mavpc_ingest::numbers(&df, c.name);
    let text = |c: &Column| mavpc_ingest::texts(&df, c.name);
    let [run_id, family, point, grid] = [
        columns::RUN_ID,
        columns::FAMILY,
        columns::POINT_TYPE,
        columns::GRID,
    ]
    .map(|c| text(&c));
    let [std_order, run_order] = [columns::STD_ORDER, columns::RUN_ORDER].map(|c| num(&c));
    let [intensity, sweep, dihedral, alpha, alpha_dot, theta_dot, airspeed, pressure] = [
        columns::TURBULENCE_INTENSITY,
        columns::SWEEP_LE,
        columns::DIHEDRAL,
        columns::ALPHA,
        columns::ALPHA_DOT,
        columns::THETA_DOT,
        columns::AIRSPEED,
        columns::DYNAMIC_PRESSURE,
    ]
    .map(|c| num(&c));
    let [cl, cd, cm, lift, drag, pitch_moment] = [
        columns::CL,
        columns::CD,
        columns::CM,
        columns::LIFT,
        columns::DRAG,
        columns::PITCH_MOMENT,
    ]
    .map(|c| num(&c));
    Ok((0..df.height())
        .map(|i| DynamicRun {
            run_id: run_id[i].clone(),
            family: labelled(&DynamicFamily::ALL, DynamicFamily::name, &family[i]),
            std_order: std_order[i] as u32,
            run_order: run_order[i] as u32,
            point_type: labelled(&PointType::ALL, PointType::name, &point[i]),
            grid: labelled(&TurbulenceGrid::ALL, TurbulenceGrid::name, &grid[i]),
            turbulence_intensity_pct: intensity[i],
            sweep_le_deg: sweep[i],
            dihedral_deg: dihedral[i],
            alpha_deg: alpha[i],
            alpha_dot_deg_s: alpha_dot[i],
            theta_dot_deg_s: theta_dot[i],
            airspeed_m_s: airspeed[i],
            dynamic_pressure_Pa: pressure[i],
            CL: cl[i],
            CD: cd[i],
            CM: cm[i],
            lift_N: lift[i],
            drag_N: drag[i],
            pitch_moment_Nm: pitch_moment[i],
        })
        .collect())
}

/// The provenance note every table and figure computed from `file` carries:
/// files written by `mavpc reconstruct-data` declare themselves reconstructed
/// in their header comment.
pub fn provenance_note(file: &InputFile) -> String {
    let reconstructed = mavpc_ingest::without_byte_order_mark(&file.bytes)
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
