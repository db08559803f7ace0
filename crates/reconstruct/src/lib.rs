//! Deterministic reconstruction of the unpublished Chapter 4 tunnel data.
//!
//! Roberts (2012) publishes only summary statistics of the RMIT static tests and the
//! selected regression models of the REEF dynamic tests. The generators here build data
//! sets on which this project's own analyses (`mavpc_aero::tunnel`) return those published
//! statistics; they are labelled as reconstructed wherever they are written. Only these
//! generators read the published values (as typed input, through the loaders in
//! [`published`] and [`reconciled`]); the analyses never do.
//!
//! - Static data: a constructive recipe (exact slopes, residuals orthogonal to each
//!   subset's line and scaled to the printed NRMSD), free of random numbers.
//! - Dynamic data: a 48-run face-centred central composite design per family, responses
//!   from reconciled unrounded coefficients plus noise orthogonal to the full quadratic
//!   model (seeded ChaCha8), or i.i.d. noise for robustness tests.
//!
//! The same machinery writes the synthetic worked examples of [`example`] (`mavpc
//! generate-example`): data from a truth chosen in a `truth.yaml`, not from the
//! dissertation.

mod csv;
mod dynamic_data;
pub mod example;
pub mod reconciled;
mod static_data;

pub use csv::{
    dynamic_runs_to_csv_string, format_shortest_significant, static_runs_to_csv_string,
    CsvProvenance, CSV_SIGNIFICANT_DIGITS,
};
pub use dynamic_data::{
    generate_dynamic, DesignPoint, DynamicDesign, DynamicNoise, DynamicTruth, NoiseKind,
    ResponseTruth, TunnelFlow,
};
pub use static_data::{
    generate_static, AxisLimits, ConfigurationTargets, DerivativeTargets, DragPolar, RunTimeline,
    StaticGeneratorOptions, StaticTargets, SyntheticDrift,
};

use mavpc_aero::tunnel::{LoadChannel, StaticDerivative, TunnelError};
use mavpc_numerics::regression::RegressionError;

/// Errors of the loaders and generators.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReconstructError {
    #[error("cannot read `{path}`: {message}")]
    Io { path: String, message: String },
    #[error("cannot parse {what}: {message}")]
    Parse { what: String, message: String },
    #[error(transparent)]
    Published(#[from] mavpc_published::PublishedError),
    #[error("published entry `{id}` has no {what}")]
    MissingField { id: String, what: String },
    #[error("no {derivative:?} target for sweep {sweep_le_deg} deg, turbulence {turbulence_intensity_pct} %; expected all five derivatives per configuration")]
    MissingTarget {
        derivative: StaticDerivative,
        sweep_le_deg: f64,
        turbulence_intensity_pct: f64,
    },
    #[error("expected {expected} {what}, got {got}")]
    LengthMismatch {
        what: String,
        expected: usize,
        got: usize,
    },
    #[error("{what} must be standardized (mean 0, sample sd 1); got mean {mean}, sd {sd}")]
    PatternNotStandardized { what: String, mean: f64, sd: f64 },
    #[error("{derivative:?} subset at {held_angle_deg} deg: NRMSD {target_pct} % is not reachable with this residual shape (supremum {supremum_pct} %)")]
    UnattainableNrmsd {
        derivative: StaticDerivative,
        held_angle_deg: f64,
        target_pct: f64,
        supremum_pct: f64,
    },
    #[error(
        "{channel:?} data span {data_span} exceeds the axis range {lower}…{upper} less its margins"
    )]
    AxisTooNarrow {
        channel: LoadChannel,
        data_span: f64,
        lower: f64,
        upper: f64,
    },
    #[error("no coding for factor `{key}`; expected a centre and half-range per factor")]
    MissingCoding { key: String },
    #[error("design levels of factor `{key}` code to {low_coded}…{high_coded}; expected −1…+1 with the coding of the truth coefficients")]
    CodingMismatch {
        key: String,
        low_coded: f64,
        high_coded: f64,
    },
    #[error("no truth coefficients for {coefficient} of the {family} family")]
    MissingTruth { family: String, coefficient: String },
    #[error("{file}: `{key}`: {message}")]
    ExampleTruth {
        file: String,
        key: String,
        message: String,
    },
    #[error("inconsistent published values: {0}")]
    Inconsistent(String),
    #[error(transparent)]
    Regression(#[from] RegressionError),
    #[error(transparent)]
    Tunnel(#[from] TunnelError),
}

/// The three Chapter 4 data files, as CSV text.
#[derive(Debug, Clone, PartialEq)]
pub struct Chapter4Data {
    pub static_rmit: String,
    pub dynamic_sweep: String,
    pub dynamic_dihedral: String,
}

/// Default seed of the orthogonal noise of the dynamic data sets (the fitted
/// statistics do not depend on it; it fixes the noise pattern in the files).
pub const DEFAULT_DYNAMIC_SEED: u64 = 2012;

/// Rebuilds the three Chapter 4 data sets from the published statistics
/// (`published_ch4`: `data/published/roberts2012_ch4.yaml`) and the reconciled
/// unrounded coefficients (`reconciled`: `data/reconstruction/…json`).
pub fn reconstruct_chapter_4(
    published_ch4: &std::path::Path,
    reconciled: &std::path::Path,
    seed: u64,
) -> Result<Chapter4Data, ReconstructError> {
    use mavpc_aero::tunnel::DynamicFamily;
    use mavpc_numerics::regression::Units;
    let doc = mavpc_published::PublishedDocument::load(published_ch4)?;
    let targets = StaticTargets::from_published(&doc)?;
    let static_runs = generate_static(&targets, &StaticGeneratorOptions::default())?;
    let static_rmit = static_runs_to_csv_string(
        &static_runs,
        &CsvProvenance {
            title: "Roberts (2012) Sec 4.1, RMIT static tests: 80 runs (5 alpha x 4 beta x 2 sweeps x 2 turbulence levels)".into(),
            details: vec![
                "Recipe: exact per-subset slopes with the printed mean and sample sd (Tables 4-6...4-11), residuals".into(),
                "orthogonal to each subset's line scaled to the printed NRMSD (Tables 4-1...4-5); drag from an assumed polar.".into(),
            ],
        },
    );
    let design = DynamicDesign::from_published(&doc)?;
    let truth = DynamicTruth::from_reconciled(
        &reconciled::ReconciledCoefficients::load(reconciled)?,
        Units::Coded,
    );
    let dynamic = |family: DynamicFamily| -> Result<String, ReconstructError> {
        let runs = generate_dynamic(&design, &truth, family, &DynamicNoise::recommended(seed))?;
        Ok(dynamic_runs_to_csv_string(
            &runs,
            &CsvProvenance {
                title: format!(
                    "Roberts (2012) Sec 4.2, REEF dynamic tests, {} family: face-centred CCD, 2^5 factorial + 10 axial + 6 centre runs",
                    family.name()
                ),
                details: vec![
                    "Recipe: responses from the reconciled unrounded coefficients of Tables 4-13...4-16 (three printed typos".into(),
                    "corrected, see data/reconstruction/README.md) plus noise orthogonal to the full quadratic model".into(),
                    format!("(sigma CL 0.005, CD 0.0005, CM 0.005; ChaCha8 seed {seed}), so the fits return those coefficients."),
                ],
            },
        ))
    };
    Ok(Chapter4Data {
        static_rmit,
        dynamic_sweep: dynamic(DynamicFamily::Sweep)?,
        dynamic_dihedral: dynamic(DynamicFamily::Dihedral)?,
    })
}

/// Read a whole text file (the loaders' only I/O).
fn read_text(path: &std::path::Path) -> Result<String, ReconstructError> {
    std::fs::read_to_string(path).map_err(|e| ReconstructError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// Test fixtures: the shipped generator inputs.
#[cfg(test)]
pub(crate) mod fixtures {
    use super::reconciled::ReconciledCoefficients;
    use mavpc_published::PublishedDocument;
    use std::path::Path;

    pub fn published_chapter_4() -> PublishedDocument {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/published/roberts2012_ch4.yaml");
        PublishedDocument::load(&path).expect("shipped published values load")
    }

    pub fn reconciled_chapter_4() -> ReconciledCoefficients {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../data/reconstruction/ch4_reconciled_coefficients.json");
        ReconciledCoefficients::load(&path).expect("shipped reconciled coefficients load")
    }

    /// `value` printed with as many decimals as `printed` has.
    pub fn as_printed(value: f64, printed: &str) -> String {
        let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len());
        format!("{value:.decimals$}")
    }
}
