//! `mavpc check-data FILE…`: validates tunnel data files against their schema
//! and their design without running anything, and says what it found in a
//! few lines: the kind of file, the runs, the levels of every factor, the
//! rank of the full quadratic model, replicates and off-design points.

use super::tunnel_data::{read_dynamic, read_static, StaticLevels};
use mavpc_aero::tunnel::{
    columns, design_summary, family_design_points, DesignSummary, DynamicFamily, DynamicRun,
    FactorLevels, StaticRun,
};
use mavpc_engine::InputFile;
use mavpc_numerics::regression::Units;

/// What checking one file found.
pub struct CheckedFile {
    /// The summary lines (the first names the file and the verdict).
    pub lines: Vec<String>,
    /// False when the file cannot be used (schema or design error).
    pub usable: bool,
}

/// Checks `file` (its path for messages and its bytes).
pub fn check_file(path: &str, bytes: Vec<u8>) -> CheckedFile {
    let file = InputFile {
        path: path.to_owned(),
        bytes,
        hash: String::new(),
    };
    let header = mavpc_ingest::header_columns(&file.bytes);
    let has = |name: &str| header.iter().any(|c| c == name);
    let result = if has(columns::RUN_ID.name) {
        check_dynamic(&file)
    } else if has(columns::BETA.name) {
        check_static(&file)
    } else {
        Err(anyhow::anyhow!(
            "{path}: neither dynamic REEF data (no `{}` column) nor static RMIT data (no `{}` column); \
             `mavpc steps dynamic_regression` and data/README.md give the schemas",
            columns::RUN_ID.name,
            columns::BETA.name
        ))
    };
    match result {
        Ok(lines) => CheckedFile {
            usable: !lines.iter().any(|l| l.contains(": ERROR")),
            lines,
        },
        Err(e) => CheckedFile {
            lines: vec![format!("{path}: ERROR {e:#}")],
            usable: false,
        },
    }
}

/// `-10 (17), 0 (14), 10 (17)`: the levels with their run counts.
fn levels_text(f: &FactorLevels) -> String {
    f.levels
        .iter()
        .map(|l| format!("{} ({})", l.value, l.runs))
        .collect::<Vec<_>>()
        .join(", ")
}

fn check_dynamic(file: &InputFile) -> anyhow::Result<Vec<String>> {
    let runs = read_dynamic(file)?;
    let mut lines = Vec::new();
    for family in DynamicFamily::ALL {
        let family_runs: Vec<&DynamicRun> = runs.iter().filter(|r| r.family == family).collect();
        if family_runs.is_empty() {
            continue;
        }
        let design = design_summary(&family_runs, family);
        let (verdict, rank) = match full_quadratic_rank(&family_runs, family, &design) {
            Ok(rank) => ("OK", rank),
            Err(e) => ("ERROR", format!("{e}")),
        };
        lines.push(format!(
            "{}: {verdict}: dynamic REEF data, {} family, {} runs",
            file.path,
            family.name(),
            design.runs
        ));
        for f in &design.factors {
            lines.push(format!("  {:<26} {}", f.factor.column(), levels_text(f)));
        }
        lines.push(format!("  full quadratic: {rank}"));
        lines.push(format!(
            "  replicates: {} run(s) repeat another run's factor settings",
            design.replicates
        ));
        lines.extend(off_design_lines(&design));
    }
    Ok(lines)
}

/// `21 terms, rank 21 (supported)`, or the design error.
fn full_quadratic_rank(
    runs: &[&DynamicRun],
    family: DynamicFamily,
    design: &DesignSummary,
) -> anyhow::Result<String> {
    design.check_supports_full_quadratic()?;
    let (surface, points) = family_design_points(runs, family)?;
    let terms = surface.full_quadratic_terms();
    let x = surface.model_matrix(&points, &terms, Units::Coded)?;
    let rank = x.rank(1e-9 * x.amax().max(1.0));
    if rank < terms.len() {
        anyhow::bail!(
            "{} terms but the model matrix has rank {rank}: the runs cannot separate every term \
             (add runs that vary the factors independently)",
            terms.len()
        );
    }
    Ok(format!(
        "{} terms, rank {rank}, {} residual degrees of freedom (supported)",
        terms.len(),
        runs.len().saturating_sub(terms.len())
    ))
}

fn off_design_lines(design: &DesignSummary) -> Vec<String> {
    if design.off_design.is_empty() {
        return vec!["  off-design points: none".to_owned()];
    }
    design
        .off_design
        .iter()
        .map(|o| {
            format!(
                "  WARNING off-design point: data row {} (run `{}`): {} = {} is used by no other run",
                o.run + 1,
                o.run_id,
                o.factor.column(),
                o.value
            )
        })
        .collect()
}

/// A condition column of the static tests and its value in a run.
type StaticCondition = (&'static str, fn(&StaticRun) -> f64);

fn check_static(file: &InputFile) -> anyhow::Result<Vec<String>> {
    let (runs, drift_corrected) = read_static(file, &StaticLevels::default())?;
    let mut lines = vec![format!(
        "{}: OK: static RMIT data, {} runs{}",
        file.path,
        runs.len(),
        if drift_corrected {
            ", raw readings present (drift-corrected)"
        } else {
            ""
        }
    )];
    let conditions: [StaticCondition; 4] = [
        (columns::SWEEP_LE.name, |r| r.sweep_le_deg),
        (columns::TURBULENCE_INTENSITY.name, |r| {
            r.turbulence_intensity_pct
        }),
        (columns::ALPHA.name, |r| r.alpha_deg),
        (columns::BETA.name, |r| r.beta_deg),
    ];
    for (name, value) in conditions {
        let mut values: Vec<f64> = runs.iter().map(value).collect();
        values.sort_by(f64::total_cmp);
        values.dedup();
        let text: Vec<String> = values.iter().map(f64::to_string).collect();
        lines.push(format!("  {name:<26} {}", text.join(", ")));
    }
    Ok(lines)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped(name: &str) -> Vec<u8> {
        let path = format!("{}/../../../data/tunnel/{name}", env!("CARGO_MANIFEST_DIR"));
        std::fs::read(path).expect("shipped data")
    }

    #[test]
    fn the_shipped_sweep_data_check_out_with_their_levels_and_rank() {
        let checked = check_file("sweep.csv", shipped("dynamic_reef_sweep.csv"));
        assert!(checked.usable, "{:?}", checked.lines);
        let text = checked.lines.join("\n");
        assert!(
            text.starts_with("sweep.csv: OK: dynamic REEF data, sweep family, 48 runs"),
            "{text}"
        );
        assert!(text.contains("turbulence_intensity_pct   0.89 ("), "{text}");
        assert!(
            text.contains("21 terms, rank 21, 27 residual degrees of freedom"),
            "{text}"
        );
        assert!(text.contains("off-design points: none"), "{text}");
    }

    #[test]
    fn an_off_design_run_and_a_two_level_factor_are_reported() {
        let text = String::from_utf8(shipped("dynamic_reef_sweep.csv")).unwrap();
        // Move run sweep-01 to α = 7°: an off-design point.
        let moved = text.replacen(",0.89,0,0,-10,0,-20,", ",0.89,0,0,7,0,-20,", 1);
        let checked = check_file("moved.csv", moved.into_bytes());
        let lines = checked.lines.join("\n");
        assert!(
            lines.contains("WARNING off-design point: data row 1 (run `sweep-01`): alpha_deg = 7"),
            "{lines}"
        );
        // Every middle intensity moved to the low one: I has two levels.
        let two = text.replace(",2.71,", ",0.89,");
        let checked = check_file("two.csv", two.into_bytes());
        let lines = checked.lines.join("\n");
        assert!(!checked.usable && lines.contains("ERROR"), "{lines}");
        assert!(
            lines.contains("factor `I` (column `turbulence_intensity_pct`) has 2 level(s)"),
            "{lines}"
        );
    }
}
