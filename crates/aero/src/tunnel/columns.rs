//! The columns of the tunnel data files `data/tunnel/*.csv`, declared once: `mavpc
//! reconstruct-data` writes them in this order, the Chapter 4 steps read and validate
//! them against these names and units, and `data/README.md` documents them (its schema
//! tables list every column here with its unit; a test checks that they agree).
//!
//! Each file may carry more columns (they are ignored) and `#` comment lines before the
//! header. Names carry their unit (`_deg`, `_N`, `_Nm`, `_pct`) so that a file reads
//! unambiguously without this schema.

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// A finite number in the column's unit.
    Number,
    /// A label (an identifier or one of a set of names).
    Text,
}

/// One column of a tunnel data file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Column {
    /// The name in the header line.
    pub name: &'static str,
    pub kind: ColumnKind,
    /// Unit of a number column (`1` when dimensionless); empty for text.
    pub unit: &'static str,
    /// What the column is, in the dissertation's terms.
    pub meaning: &'static str,
}

impl Column {
    const fn number(name: &'static str, unit: &'static str, meaning: &'static str) -> Self {
        Self {
            name,
            kind: ColumnKind::Number,
            unit,
            meaning,
        }
    }

    const fn text(name: &'static str, meaning: &'static str) -> Self {
        Self {
            name,
            kind: ColumnKind::Text,
            unit: "",
            meaning,
        }
    }
}

/// Leading-edge sweep Λ_LE (both files; 0 for the dihedral family).
pub const SWEEP_LE: Column = Column::number("sweep_le_deg", "deg", "leading-edge sweep Λ");
/// Turbulence intensity I (both files).
pub const TURBULENCE_INTENSITY: Column =
    Column::number("turbulence_intensity_pct", "%", "turbulence intensity I");
/// Angle of attack α (both files).
pub const ALPHA: Column = Column::number("alpha_deg", "deg", "angle of attack α");
/// Tunnel speed (both files).
pub const AIRSPEED: Column = Column::number("airspeed_m_s", "m/s", "tunnel speed");

/// Sideslip β of a static run.
pub const BETA: Column = Column::number("beta_deg", "deg", "sideslip β (negative as tested)");

/// `static_rmit.csv`: the conditions of a run, in file order; the first four
/// ([`STATIC_KEY`]) identify it.
pub const STATIC_CONDITIONS: [Column; 5] = [SWEEP_LE, TURBULENCE_INTENSITY, ALPHA, BETA, AIRSPEED];

/// `static_rmit.csv`: the columns that identify a run (Λ, I, α, β).
pub const STATIC_KEY: [&str; 4] = [
    SWEEP_LE.name,
    TURBULENCE_INTENSITY.name,
    ALPHA.name,
    BETA.name,
];

/// `static_rmit.csv`: the drift-corrected 2-min averages of the six balance channels,
/// after the conditions, in [`LoadChannel::ALL`](super::LoadChannel::ALL) order.
pub const STATIC_LOADS: [Column; 6] = [
    Column::number("drag_N", "N", "drag (drift-corrected 2-min average)"),
    Column::number("sideforce_N", "N", "side force"),
    Column::number("lift_N", "N", "lift"),
    Column::number("mx_Nm", "N·m", "rolling moment"),
    Column::number("my_Nm", "N·m", "pitching moment"),
    Column::number("mz_Nm", "N·m", "yawing moment"),
];

/// `static_rmit.csv`, optional: the raw balance readings of a run (Sec 4.1.2), in file
/// order after the loads. Each adds [`raw_reading_columns`].
pub const RAW_READINGS: [&str; 4] = ["pre", "main", "post", "wind_off"];

/// The seven columns of raw reading `reading`: `<reading>_mid_time_s`, then
/// `<reading>_<load column>` in [`STATIC_LOADS`] order.
pub fn raw_reading_columns(reading: &str) -> Vec<(String, Column)> {
    let mid_time = Column::number("mid_time_s", "s", "mid-time of the raw reading");
    std::iter::once(mid_time)
        .chain(STATIC_LOADS.iter().map(|load| Column {
            meaning: "raw balance reading",
            ..*load
        }))
        .map(|column| (format!("{reading}_{}", column.name), column))
        .collect()
}

/// `dynamic_reef_*.csv`: the run's identifier.
pub const RUN_ID: Column = Column::text("run_id", "run identifier");
/// `dynamic_reef_*.csv`: the model family (`sweep` or `dihedral`).
pub const FAMILY: Column = Column::text("family", "model family");
/// `dynamic_reef_*.csv`: the standard order of the design point.
pub const STD_ORDER: Column =
    Column::number("std_order", "1", "standard order of the design point");
/// `dynamic_reef_*.csv`: the randomized run order.
pub const RUN_ORDER: Column = Column::number("run_order", "1", "randomized run order");
/// `dynamic_reef_*.csv`: the kind of design point (`factorial`, `axial`, `center`).
pub const POINT_TYPE: Column = Column::text("point_type", "design point");
/// `dynamic_reef_*.csv`: the turbulence grid (`none`, `grid1`, `grid2`).
pub const GRID: Column = Column::text("grid", "turbulence grid");
/// `dynamic_reef_*.csv`: dihedral Γ (0 for the sweep family).
pub const DIHEDRAL: Column = Column::number("dihedral_deg", "deg", "dihedral Γ");
/// `dynamic_reef_*.csv`: the α̇ of the pitch-plunge motion.
pub const ALPHA_DOT: Column = Column::number("alpha_dot_deg_s", "deg/s", "pitch-plunge rate α̇");
/// `dynamic_reef_*.csv`: the pitch rate θ̇, signed.
pub const THETA_DOT: Column = Column::number("theta_dot_deg_s", "deg/s", "pitch rate θ̇ (signed)");
/// `dynamic_reef_*.csv`: the dynamic pressure of the run.
pub const DYNAMIC_PRESSURE: Column =
    Column::number("dynamic_pressure_Pa", "Pa", "dynamic pressure");
/// `dynamic_reef_*.csv`: the analysed responses CL, CD and CM (Tables 4-13…4-16).
pub const CL: Column = Column::number("CL", "1", "lift coefficient");
/// See [`CL`].
pub const CD: Column = Column::number("CD", "1", "drag coefficient");
/// See [`CL`].
pub const CM: Column = Column::number("CM", "1", "pitching-moment coefficient");
/// `dynamic_reef_*.csv`: the dimensional loads, from the coefficients.
pub const LIFT: Column = Column::number("lift_N", "N", "lift");
/// See [`LIFT`].
pub const DRAG: Column = Column::number("drag_N", "N", "drag");
/// See [`LIFT`].
pub const PITCH_MOMENT: Column = Column::number("pitch_moment_Nm", "N·m", "pitching moment");

/// `dynamic_reef_{sweep,dihedral}.csv`: every column, in file order; [`RUN_ID`]
/// identifies a run.
pub const DYNAMIC: [Column; 20] = [
    RUN_ID,
    FAMILY,
    STD_ORDER,
    RUN_ORDER,
    POINT_TYPE,
    GRID,
    TURBULENCE_INTENSITY,
    SWEEP_LE,
    DIHEDRAL,
    ALPHA,
    ALPHA_DOT,
    THETA_DOT,
    AIRSPEED,
    DYNAMIC_PRESSURE,
    CL,
    CD,
    CM,
    LIFT,
    DRAG,
    PITCH_MOMENT,
];

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows of the schema table under `heading` in `data/README.md`: the
    /// backquoted column names of each row with their units (one for all of
    /// them, or one each).
    fn documented_columns(readme: &str, heading: &str) -> Vec<(String, String)> {
        let section = readme
            .split("\n### ")
            .find(|s| s.starts_with(heading))
            .unwrap_or_else(|| panic!("data/README.md has a section {heading}"));
        let mut columns = Vec::new();
        for row in section.lines().filter(|l| l.starts_with("| `")) {
            let cells: Vec<&str> = row.split('|').map(str::trim).collect();
            let names: Vec<&str> = cells[1].split(", ").map(|n| n.trim_matches('`')).collect();
            let units: Vec<&str> = cells[2].split(", ").collect();
            assert!(units.len() == 1 || units.len() == names.len(), "{row}");
            for (k, name) in names.iter().enumerate() {
                let unit = units[if units.len() == 1 { 0 } else { k }];
                columns.push((name.to_string(), unit.to_string()));
            }
        }
        columns
    }

    /// A declared column as the README writes it (`–` when dimensionless or text).
    fn as_documented(column: &Column) -> (String, String) {
        let unit = match column.unit {
            "" | "1" => "–",
            unit => unit,
        };
        (column.name.to_string(), unit.to_string())
    }

    #[test]
    fn data_readme_documents_these_columns() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/README.md");
        let readme = std::fs::read_to_string(path).expect("data/README.md");
        let static_columns: Vec<_> = STATIC_CONDITIONS
            .iter()
            .chain(&STATIC_LOADS)
            .map(as_documented)
            .collect();
        assert_eq!(
            documented_columns(&readme, "`static_rmit.csv`"),
            static_columns
        );
        let dynamic_columns: Vec<_> = DYNAMIC.iter().map(as_documented).collect();
        assert_eq!(
            documented_columns(&readme, "`dynamic_reef_{sweep,dihedral}.csv`"),
            dynamic_columns
        );
        let raw_count = RAW_READINGS.len() * raw_reading_columns("pre").len();
        let raw = format!(
            "{raw_count} more columns `<r>_mid_time_s` and `<r>_<load column>` for r in {}",
            RAW_READINGS.map(|r| format!("`{r}`")).join(", ")
        );
        let prose = readme.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(prose.contains(&raw), "data/README.md should say: {raw}");
    }

    #[test]
    fn raw_reading_columns_are_prefixed() {
        let names: Vec<String> = raw_reading_columns("wind_off")
            .into_iter()
            .map(|(name, _)| name)
            .collect();
        assert_eq!(names[0], "wind_off_mid_time_s");
        assert_eq!(names[6], "wind_off_mz_Nm");
    }
}
