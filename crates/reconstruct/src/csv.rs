//! CSV text of the reconstructed data sets, with a header block labelling them as
//! reconstructed. Writing the files is the caller's business.

use mavpc_aero::tunnel::{columns, DynamicRun, LoadChannel, RawBalanceReadings, StaticRun};

/// Significant digits of every number written (enough for the analyses to return the
/// generating statistics far inside their printed rounding intervals).
pub const CSV_SIGNIFICANT_DIGITS: usize = 10;

/// Shortest decimal text of `value` rounded to `digits` significant digits (plain
/// notation for magnitudes 1e−4…1e12, exponent notation otherwise). The table
/// formatter `mavpc_render::tables::format_significant` rounds the same way but
/// pads to `digits` figures for display (0.521 → `0.5210000000` at 10 digits,
/// here `0.521`).
pub fn format_shortest_significant(value: f64, digits: usize) -> String {
    let rounded = mavpc_numerics::decimal::round_significant(value, digits);
    if rounded == 0.0 {
        "0".to_owned()
    } else if (1e-4..1e12).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// What a data file is and how it was made (header comment lines).
#[derive(Debug, Clone, PartialEq)]
pub struct CsvProvenance {
    /// One line: which data set (e.g. "Roberts (2012) Sec 4.1 static tests, 80 runs").
    pub title: String,
    /// Generator settings (seed, noise, design), one line each.
    pub details: Vec<String>,
}

/// The comment block of a reconstructed data file.
fn reconstructed_banner(provenance: &CsvProvenance) -> Vec<String> {
    let mut lines: Vec<String> = [
        "RECONSTRUCTED DATA - NOT MEASUREMENTS",
        provenance.title.as_str(),
        "Reconstructed from the summary statistics published in B. C. Roberts, \"Polynomial Chaos",
        "Analysis of Micro Air Vehicles in Turbulence\", PhD dissertation, University of Florida, 2012,",
        "Chapter 4. The raw tunnel measurements were never published; these values are built so that",
        "this project's analyses recover the published statistics, and carry no other information.",
        "Regenerate with: cargo run --release -- reconstruct-data",
    ]
    .map(str::to_owned)
    .to_vec();
    lines.extend(provenance.details.iter().cloned());
    lines
}

/// `#` comment lines (`banner`, then the digits written), the header, the rows.
fn write_csv(banner: &[String], header: &[String], rows: &[Vec<String>]) -> String {
    let mut text = String::new();
    let mut comment = |line: &str| {
        text.push_str("# ");
        text.push_str(line);
        text.push('\n');
    };
    for line in banner {
        comment(line);
    }
    comment(&format!(
        "Numbers have {CSV_SIGNIFICANT_DIGITS} significant digits."
    ));
    text.push_str(&header.join(","));
    text.push('\n');
    for row in rows {
        text.push_str(&row.join(","));
        text.push('\n');
    }
    text
}

fn number(value: f64) -> String {
    format_shortest_significant(value, CSV_SIGNIFICANT_DIGITS)
}

fn raw_cells(raw: &RawBalanceReadings) -> Vec<String> {
    [raw.pre, raw.main, raw.post, raw.wind_off]
        .iter()
        .flat_map(|r| {
            std::iter::once(number(r.mid_time_s))
                .chain(LoadChannel::ALL.iter().map(|&c| number(r.loads.get(c))))
        })
        .collect()
}

/// `data/tunnel/static_rmit.csv`: one row per run; if any run carries raw readings, the
/// raw-reading columns (empty where a run has none). Columns as [`columns`] declares.
pub fn static_runs_to_csv_string(runs: &[StaticRun], provenance: &CsvProvenance) -> String {
    let with_raw = runs.iter().any(|r| r.raw.is_some());
    let raw_header: Vec<String> = if with_raw {
        columns::RAW_READINGS
            .iter()
            .flat_map(|reading| columns::raw_reading_columns(reading))
            .map(|(name, _)| name)
            .collect()
    } else {
        Vec::new()
    };
    let header: Vec<String> = columns::STATIC_CONDITIONS
        .iter()
        .chain(&columns::STATIC_LOADS)
        .map(|c| c.name.to_owned())
        .chain(raw_header.iter().cloned())
        .collect();
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|r| {
            let mut row: Vec<String> = [
                r.sweep_le_deg,
                r.turbulence_intensity_pct,
                r.alpha_deg,
                r.beta_deg,
                r.airspeed_m_s,
            ]
            .into_iter()
            .chain(LoadChannel::ALL.iter().map(|&c| r.loads.get(c)))
            .map(number)
            .collect();
            if with_raw {
                match &r.raw {
                    Some(raw) => row.extend(raw_cells(raw)),
                    None => row.extend(std::iter::repeat_n(String::new(), raw_header.len())),
                }
            }
            row
        })
        .collect();
    write_csv(&reconstructed_banner(provenance), &header, &rows)
}

/// `data/tunnel/dynamic_reef_{sweep,dihedral}.csv`, columns as [`columns::DYNAMIC`]
/// declares them.
pub fn dynamic_runs_to_csv_string(runs: &[DynamicRun], provenance: &CsvProvenance) -> String {
    dynamic_runs_with_banner(runs, &reconstructed_banner(provenance))
}

/// Dynamic runs as CSV after the comment lines `banner`.
pub(crate) fn dynamic_runs_with_banner(runs: &[DynamicRun], banner: &[String]) -> String {
    let header: Vec<String> = columns::DYNAMIC.iter().map(|c| c.name.to_owned()).collect();
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|r| {
            let mut row = vec![
                r.run_id.clone(),
                r.family.name().to_owned(),
                r.std_order.to_string(),
                r.run_order.to_string(),
                r.point_type.name().to_owned(),
                r.grid.name().to_owned(),
            ];
            row.extend(
                [
                    r.turbulence_intensity_pct,
                    r.sweep_le_deg,
                    r.dihedral_deg,
                    r.alpha_deg,
                    r.alpha_dot_deg_s,
                    r.theta_dot_deg_s,
                    r.airspeed_m_s,
                    r.dynamic_pressure_Pa,
                    r.CL,
                    r.CD,
                    r.CM,
                    r.lift_N,
                    r.drag_N,
                    r.pitch_moment_Nm,
                ]
                .into_iter()
                .map(number),
            );
            row
        })
        .collect();
    write_csv(banner, &header, &rows)
}

/// Test-only reader (the pipeline reads these files with its own ingestion): records
/// from CSV text, skipping `#` lines and empty cells; cells that parse as numbers become
/// JSON numbers.
#[cfg(test)]
pub(crate) fn parse_records<T: serde::de::DeserializeOwned>(text: &str) -> Vec<T> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header line").split(',').collect();
    lines
        .map(|line| {
            let map: serde_json::Map<String, serde_json::Value> = header
                .iter()
                .zip(line.split(','))
                .filter(|(_, cell)| !cell.is_empty())
                .map(|(name, cell)| {
                    let value = if let Ok(i) = cell.parse::<i64>() {
                        serde_json::Value::from(i)
                    } else if let Ok(x) = cell.parse::<f64>() {
                        serde_json::Value::from(x)
                    } else {
                        serde_json::Value::from(cell)
                    };
                    (name.to_string(), value)
                })
                .collect();
            serde_json::from_value(serde_json::Value::Object(map))
                .expect("record matches the schema")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_significant_digits() {
        assert_eq!(format_shortest_significant(0.5210, 10), "0.521");
        assert_eq!(format_shortest_significant(1.0 / 3.0, 10), "0.3333333333");
        assert_eq!(
            format_shortest_significant(-123456.789012345, 10),
            "-123456.789"
        );
        assert_eq!(format_shortest_significant(6.92994e-5, 10), "6.92994e-5");
        assert_eq!(format_shortest_significant(0.0, 10), "0");
        let x = std::f64::consts::E;
        let back: f64 = format_shortest_significant(x, 10).parse().unwrap();
        assert!(((back - x) / x).abs() < 5e-10);
    }
}
