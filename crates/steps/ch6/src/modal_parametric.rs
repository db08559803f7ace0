//! Step `modal_parametric`: eigen-analysis of the quadratic (Eq 6-38) and the
//! linearized (Eq 6-40) models over turbulence intensity (Sec 6.3, 6.4.2,
//! 6.4.3): root loci (Figs 6-1, 6-6), damping and frequency (6-2, 6-7), mode
//! shapes relative to θ (6-3…6-5, 6-8…6-10; drawn in [`crate::modal_figures`]),
//! the phugoid split, and the parameterized columns of Tables 6-1…6-4 at the
//! nominal intensity.

use crate::modal_figures::{damping_frequency, root_locus, shape_figure, ModelNames};
use crate::modal_params::{role_label, ModalParametricParams, ROLES};
use mavpc_aero::longitudinal::{
    find_phugoid_split, modal_sweep, mode_shape, LongitudinalStates, ModalSweep, ModeRole,
    ModeShape, PhugoidSplit,
};
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::control::ComplexValue;
use mavpc_numerics::linsys::{damping_ratio, eigen, natural_frequency, ParametricStateSpace};
use mavpc_render::tables::{columns_of, format_full, Precision, Table};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// The parametric modal-analysis step.
pub struct ModalParametric;

/// One mode at the nominal intensity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NominalMode {
    /// The member with Im λ > 0.
    pub eigenvalue: ComplexValue,
    pub damping_ratio: f64,
    pub natural_frequency_rad_s: f64,
    pub shape: ModeShape,
}

/// The `nominal_modes` artifact: the parameterized columns of Tables
/// 6-1…6-4, for steps that put them beside the expanded system's modes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NominalModes {
    pub equation: String,
    pub turbulence_intensity_pct: f64,
    pub flight_speed_m_s: f64,
    pub short_period: NominalMode,
    pub phugoid: NominalMode,
    pub data_note: String,
}

/// Fig 6-1: root locus of Eq 6-38 over I.
pub const FIG_6_1: FigureId = FigureId::new("fig_6_1");
/// Fig 6-2: damping ratio and frequency of the Eq 6-38 modes.
pub const FIG_6_2: FigureId = FigureId::new("fig_6_2");
/// Fig 6-3: short-period shape of Eq 6-38.
pub const FIG_6_3: FigureId = FigureId::new("fig_6_3");
/// Fig 6-4: shape of the phugoid branch that becomes divergent (Eq 6-38).
pub const FIG_6_4: FigureId = FigureId::new("fig_6_4");
/// Fig 6-5: shape of the phugoid branch that becomes convergent (Eq 6-38).
pub const FIG_6_5: FigureId = FigureId::new("fig_6_5");
/// Fig 6-6: root locus of Eq 6-40 over I.
pub const FIG_6_6: FigureId = FigureId::new("fig_6_6");
/// Fig 6-7: damping ratio and frequency, Eq 6-38 against Eq 6-40.
pub const FIG_6_7: FigureId = FigureId::new("fig_6_7");
/// Fig 6-8: short-period shape, Eq 6-38 against Eq 6-40.
pub const FIG_6_8: FigureId = FigureId::new("fig_6_8");
/// Fig 6-9: divergent phugoid branch shape, Eq 6-38 against Eq 6-40.
pub const FIG_6_9: FigureId = FigureId::new("fig_6_9");
/// Fig 6-10: convergent phugoid branch shape, Eq 6-38 against Eq 6-40.
pub const FIG_6_10: FigureId = FigureId::new("fig_6_10");
/// Figs 6-1…6-10 in order (Figs 6-11 onwards belong to Section 6.5).
pub const FIGURES: [FigureId; 10] = [
    FIG_6_1, FIG_6_2, FIG_6_3, FIG_6_4, FIG_6_5, FIG_6_6, FIG_6_7, FIG_6_8, FIG_6_9, FIG_6_10,
];

/// Table 6-1, parameterized column: short-period magnitudes.
pub const TABLE_6_1_PARAMETERIZED: TableId<ShortPeriodMagnitudeRow> =
    TableId::new("ch6_table_6_1_parameterized");
/// Table 6-2, parameterized column: short-period phase leads.
pub const TABLE_6_2_PARAMETERIZED: TableId<ShortPeriodPhaseRow> =
    TableId::new("ch6_table_6_2_parameterized");
/// Table 6-3, parameterized column: phugoid magnitudes.
pub const TABLE_6_3_PARAMETERIZED: TableId<PhugoidMagnitudeRow> =
    TableId::new("ch6_table_6_3_parameterized");
/// Table 6-4, parameterized column: phugoid phase leads.
pub const TABLE_6_4_PARAMETERIZED: TableId<PhugoidPhaseRow> =
    TableId::new("ch6_table_6_4_parameterized");
/// The intensity of the phugoid split, both models.
pub const PHUGOID_SPLIT: TableId<PhugoidSplitRow> = TableId::new("ch6_phugoid_split");
/// The modes at the start, nominal and end of the sweep.
pub const PARAMETRIC_MODES: TableId<ParametricModeRow> = TableId::new("ch6_parametric_modes");
/// The modes at the nominal intensity, for the polynomial chaos steps.
pub const NOMINAL_MODES: ValueId<NominalModes> = ValueId::new("nominal_modes");

/// One state of Table 6-1, parameterized column: |x/θ| of the short period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShortPeriodMagnitudeRow {
    pub state: String,
    pub parameterized_short_period: f64,
}

/// One state of Table 6-2, parameterized column: arg(x/θ) of the short
/// period in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShortPeriodPhaseRow {
    pub state: String,
    pub parameterized_short_period_deg: f64,
}

/// One state of Table 6-3, parameterized column: |x/θ| of the phugoid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhugoidMagnitudeRow {
    pub state: String,
    pub parameterized_phugoid: f64,
}

/// One state of Table 6-4, parameterized column: arg(x/θ) of the phugoid
/// in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhugoidPhaseRow {
    pub state: String,
    pub parameterized_phugoid_deg: f64,
}

/// A row of one of the parameterized columns of Tables 6-1…6-4: which mode
/// and which part of its shape the table lists.
trait NominalShapeRow: Serialize + DeserializeOwned {
    /// The short period (Tables 6-1, 6-2), else the phugoid (6-3, 6-4).
    const SHORT_PERIOD: bool;
    /// Phase leads (Tables 6-2, 6-4), else magnitudes (6-1, 6-3).
    const PHASE: bool;
    fn new(state: String, value: f64) -> Self;
}

impl NominalShapeRow for ShortPeriodMagnitudeRow {
    const SHORT_PERIOD: bool = true;
    const PHASE: bool = false;
    fn new(state: String, parameterized_short_period: f64) -> Self {
        Self {
            state,
            parameterized_short_period,
        }
    }
}

impl NominalShapeRow for ShortPeriodPhaseRow {
    const SHORT_PERIOD: bool = true;
    const PHASE: bool = true;
    fn new(state: String, parameterized_short_period_deg: f64) -> Self {
        Self {
            state,
            parameterized_short_period_deg,
        }
    }
}

impl NominalShapeRow for PhugoidMagnitudeRow {
    const SHORT_PERIOD: bool = false;
    const PHASE: bool = false;
    fn new(state: String, parameterized_phugoid: f64) -> Self {
        Self {
            state,
            parameterized_phugoid,
        }
    }
}

impl NominalShapeRow for PhugoidPhaseRow {
    const SHORT_PERIOD: bool = false;
    const PHASE: bool = true;
    fn new(state: String, parameterized_phugoid_deg: f64) -> Self {
        Self {
            state,
            parameterized_phugoid_deg,
        }
    }
}

/// One model's phugoid split (empty if none up to the search limit).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhugoidSplitRow {
    pub model: String,
    pub phugoid_split_intensity_pct: Option<f64>,
    pub double_root_per_s: Option<f64>,
    /// `yes` if the split lies inside the plotted range, `no` if beyond it.
    pub within_plotted_range: Option<String>,
}

/// One tracked branch of one model at one intensity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParametricModeRow {
    pub model: String,
    pub turbulence_intensity_pct: f64,
    pub mode: String,
    pub eigenvalue_real_per_s: f64,
    pub eigenvalue_imag_rad_s: f64,
    pub damping_ratio: f64,
    pub natural_frequency_rad_s: f64,
}

impl Step for ModalParametric {
    type Params = ModalParametricParams;
    const KIND: &'static str = "modal_parametric";
    const VERSION: u32 = 1;
    const SUMMARY: &'static str =
        "modes of Eq 6-38 and Eq 6-40 over turbulence intensity: Figs 6-1…6-10, phugoid split, Tables 6-1…6-4 (parameterized)";

    fn inputs() -> Vec<InputSpec> {
        vec![
            InputSpec::artifact(
                "quadratic",
                "the quadratic model (avl_scaling `model`, Eq 6-38)",
            ),
            InputSpec::artifact(
                "linear",
                "the linearized model (linearize `model`, Eq 6-40)",
            ),
        ]
    }

    fn outputs(_: &ModalParametricParams) -> Vec<OutputSpec> {
        vec![
            FIG_6_1.output("root locus of Eq 6-38 over I, with the phugoid zoom"),
            FIG_6_2.output("damping ratio and frequency of the Eq 6-38 modes against I"),
            FIG_6_3.output("short-period shape of Eq 6-38 relative to θ against I"),
            FIG_6_4.output("shape of the phugoid branch that becomes divergent (Eq 6-38)"),
            FIG_6_5.output("shape of the phugoid branch that becomes convergent (Eq 6-38)"),
            FIG_6_6.output("root locus of Eq 6-40 over I, with the phugoid zoom"),
            FIG_6_7.output("damping ratio and frequency: Eq 6-38 against Eq 6-40"),
            FIG_6_8.output("short-period shape: Eq 6-38 against Eq 6-40"),
            FIG_6_9.output("divergent phugoid branch shape: Eq 6-38 against Eq 6-40"),
            FIG_6_10.output("convergent phugoid branch shape: Eq 6-38 against Eq 6-40"),
            nominal_output(TABLE_6_1_PARAMETERIZED),
            nominal_output(TABLE_6_2_PARAMETERIZED),
            nominal_output(TABLE_6_3_PARAMETERIZED),
            nominal_output(TABLE_6_4_PARAMETERIZED),
            PHUGOID_SPLIT
                .output("intensity at which the phugoid splits into two real roots, both models"),
            PARAMETRIC_MODES.output(
                "eigenvalues, damping and frequency at the start, nominal and end of the sweep",
            ),
            NOMINAL_MODES
                .output("short-period and phugoid eigenvalues and shapes at the nominal intensity"),
        ]
    }

    fn run(
        p: &ModalParametricParams,
        inputs: &Inputs,
        ctx: &StepContext,
    ) -> anyhow::Result<Outputs> {
        let quadratic: ModelArtifact = inputs.value("quadratic")?;
        let linear: ModelArtifact = inputs.value("linear")?;
        let grid = intensity_grid(p)?;
        ctx.set_work(2 * grid.len() as u64, "intensities");
        let (q_sweep, l_sweep) = (
            sweep(&quadratic, &grid, p, ctx)?,
            sweep(&linear, &grid, p, ctx)?,
        );
        let (q_split, l_split) = (phugoid_split(&quadratic, p)?, phugoid_split(&linear, p)?);
        let nominal = nominal_modes(&linear, p)?;
        let note = format!(
            "{} α = w/U0 with U0 = {} m/s.",
            quadratic.data_note,
            format_full(p.flight_speed_m_s)
        );
        let names = ModelNames {
            quadratic: &quadratic.equation,
            linear: &linear.equation,
        };

        let mut out = Outputs::new();
        figures(&mut out, [&q_sweep, &l_sweep], names, p, &note);
        nominal_tables(&mut out, &nominal, &note);
        out.table(
            PHUGOID_SPLIT,
            split_table(&[(&quadratic, q_split), (&linear, l_split)], p, &note),
        );
        out.table(
            PARAMETRIC_MODES,
            modes_table(&[(&quadratic, &q_sweep), (&linear, &l_sweep)], p, &note),
        );
        out.value(NOMINAL_MODES, &nominal)?;
        Ok(out)
    }
}

/// I = min + k·step, k = 0…n (exact multiples, no accumulated rounding).
fn intensity_grid(p: &ModalParametricParams) -> anyhow::Result<Vec<f64>> {
    let (lo, hi, h) = (
        p.intensity_min_pct,
        p.intensity_max_pct,
        p.intensity_step_pct,
    );
    anyhow::ensure!(
        lo.is_finite() && hi.is_finite() && h.is_finite() && h > 0.0 && hi > lo,
        "params: expected intensity_min_pct < intensity_max_pct and intensity_step_pct > 0, got {lo}, {hi}, {h}"
    );
    let n = ((hi - lo) / h).round();
    anyhow::ensure!(
        (n * h - (hi - lo)).abs() <= 1e-9 * (hi - lo) && n <= 1e6,
        "params: the range {lo}…{hi} % must be a whole number (at most 10⁶) of steps of {h} %"
    );
    Ok((0..=n as usize).map(|k| lo + k as f64 * h).collect())
}

/// The modes of `m` at every intensity of `grid`, branches tracked in I.
fn sweep(
    m: &ModelArtifact,
    grid: &[f64],
    p: &ModalParametricParams,
    ctx: &StepContext,
) -> anyhow::Result<ModalSweep> {
    let s = modal_sweep(&m.model, grid, p.flight_speed_m_s)
        .map_err(|e| anyhow::anyhow!("{}: {e}", m.equation));
    ctx.advance(grid.len() as u64);
    s
}

/// Where the phugoid of `m` splits into two real roots (Sec 6.3.1), searched
/// up to `split_search_max_pct`.
fn phugoid_split(
    m: &ModelArtifact,
    p: &ModalParametricParams,
) -> anyhow::Result<Option<PhugoidSplit>> {
    find_phugoid_split(
        &m.model,
        p.intensity_min_pct,
        p.split_search_max_pct,
        p.intensity_step_pct,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", m.equation))
}

/// The short-period and phugoid modes of the linear model at the nominal
/// intensity (Tables 6-1…6-4 use Eq 6-40 at Ĩ = 0): the pair of largest |λ|
/// is the short period, the other pair the phugoid (it must be oscillatory).
fn nominal_modes(
    linear: &ModelArtifact,
    p: &ModalParametricParams,
) -> anyhow::Result<NominalModes> {
    let m: &ParametricStateSpace = &linear.model;
    let states = LongitudinalStates::of(&m.states)
        .map_err(|e| anyhow::anyhow!("{}: {e}", linear.equation))?;
    let i = p.nominal_intensity_pct;
    let mut modes = eigen(&m.a_at(i - m.parameter_reference))
        .map_err(|e| anyhow::anyhow!("{} at I = {i} %: {e}", linear.equation))?;
    modes.retain(|x| x.eigenvalue.im > 0.0);
    modes.sort_by(|x, y| y.eigenvalue.norm().total_cmp(&x.eigenvalue.norm()));
    anyhow::ensure!(
        modes.len() == 2,
        "{} at I = {i} %: expected an oscillatory short period and phugoid, got {} oscillatory pairs",
        linear.equation,
        modes.len()
    );
    let nominal = |k: usize| NominalMode {
        eigenvalue: modes[k].eigenvalue.into(),
        damping_ratio: damping_ratio(modes[k].eigenvalue),
        natural_frequency_rad_s: natural_frequency(modes[k].eigenvalue),
        shape: mode_shape(&modes[k], &states, p.flight_speed_m_s),
    };
    Ok(NominalModes {
        equation: linear.equation.clone(),
        turbulence_intensity_pct: i,
        flight_speed_m_s: p.flight_speed_m_s,
        short_period: nominal(0),
        phugoid: nominal(1),
        data_note: linear.data_note.clone(),
    })
}

/// Figs 6-1…6-5 of the quadratic model and Figs 6-6…6-10 of the linear one
/// (6-7…6-10 beside the quadratic model's curves).
fn figures(
    out: &mut Outputs,
    [quadratic, linear]: [&ModalSweep; 2],
    names: ModelNames,
    p: &ModalParametricParams,
    note: &str,
) {
    let parameterized = format!(
        "Eigenvalues of the parameterized system ({})",
        names.quadratic
    );
    out.figure(FIG_6_1, root_locus(quadratic, &parameterized, p, note));
    let linearized = format!(
        "Eigenvalues of the linearized parametric system ({})",
        names.linear
    );
    out.figure(FIG_6_6, root_locus(linear, &linearized, p, note));
    out.figure(FIG_6_2, damping_frequency(&[quadratic], names, p, note));
    out.figure(
        FIG_6_7,
        damping_frequency(&[quadratic, linear], names, p, note),
    );
    for (single, comparison, role) in [
        (FIG_6_3, FIG_6_8, ModeRole::ShortPeriod),
        (FIG_6_4, FIG_6_9, ModeRole::PhugoidDivergent),
        (FIG_6_5, FIG_6_10, ModeRole::PhugoidConvergent),
    ] {
        out.figure(single, shape_figure(&[quadratic], role, names, p, note));
        out.figure(
            comparison,
            shape_figure(&[quadratic, linear], role, names, p, note),
        );
    }
}

/// The parameterized columns of Tables 6-1…6-4.
fn nominal_tables(out: &mut Outputs, n: &NominalModes, note: &str) {
    out.table(
        TABLE_6_1_PARAMETERIZED,
        nominal_table(TABLE_6_1_PARAMETERIZED, n, note),
    );
    out.table(
        TABLE_6_2_PARAMETERIZED,
        nominal_table(TABLE_6_2_PARAMETERIZED, n, note),
    );
    out.table(
        TABLE_6_3_PARAMETERIZED,
        nominal_table(TABLE_6_3_PARAMETERIZED, n, note),
    );
    out.table(
        TABLE_6_4_PARAMETERIZED,
        nominal_table(TABLE_6_4_PARAMETERIZED, n, note),
    );
}

/// The declaration of one of Tables 6-1…6-4 (parameterized column).
fn nominal_output<R: NominalShapeRow>(id: TableId<R>) -> OutputSpec {
    id.output(format!(
        "{} of u, α, q relative to θ, {} mode, parameterized system",
        if R::PHASE {
            "phase leads"
        } else {
            "magnitudes"
        },
        if R::SHORT_PERIOD {
            "short-period"
        } else {
            "phugoid"
        }
    ))
}

/// Tables 6-1…6-4, parameterized columns: u, α, q of the table's mode
/// relative to θ.
fn nominal_table<R: NominalShapeRow>(id: TableId<R>, n: &NominalModes, note: &str) -> Table {
    let mode = if R::SHORT_PERIOD {
        &n.short_period
    } else {
        &n.phugoid
    };
    let caption = format!(
        "{} relative to θ for the {} mode of the parameterized system ({} at I = {} %)",
        if R::PHASE {
            "Phase lead of states"
        } else {
            "Magnitudes of state fluctuations"
        },
        if R::SHORT_PERIOD {
            "short period"
        } else {
            "phugoid"
        },
        n.equation,
        format_full(n.turbulence_intensity_pct)
    );
    let s = mode.shape;
    let rows: Vec<R> = [("u", s.u), ("alpha", s.alpha), ("q", s.q)]
        .into_iter()
        .map(|(state, c)| {
            let value = if R::PHASE {
                c.phase_lead_deg
            } else {
                c.magnitude
            };
            R::new(state.to_owned(), value)
        })
        .collect();
    let value_column = columns_of::<R>()[1];
    id.table(caption, &rows)
        .with_precision(value_column, Precision::Significant(4))
        .note(note)
        .note(if R::PHASE {
            "Phase lead arg(x/θ) in degrees, in [0, 360), of the mode's member with Im λ > 0."
        } else {
            "|x/θ|: u in (m/s)/rad, α in rad/rad, q in (rad/s)/rad."
        })
}

fn split_table(
    splits: &[(&ModelArtifact, Option<PhugoidSplit>)],
    p: &ModalParametricParams,
    note: &str,
) -> Table {
    let rows: Vec<PhugoidSplitRow> = splits
        .iter()
        .map(|(m, s)| PhugoidSplitRow {
            model: m.equation.clone(),
            phugoid_split_intensity_pct: s.map(|s| s.intensity_pct),
            double_root_per_s: s.map(|s| s.double_root_per_s),
            within_plotted_range: s.map(|s| {
                if s.intensity_pct <= p.intensity_max_pct {
                    "yes".to_owned()
                } else {
                    "no".to_owned()
                }
            }),
        })
        .collect();
    PHUGOID_SPLIT
        .table(
            "Turbulence intensity at which the phugoid splits into two real roots (one convergent, one divergent)",
            &rows,
        )
        .with_precision("phugoid_split_intensity_pct", Precision::Decimals(4))
        .with_precision("double_root_per_s", Precision::Significant(5))
        .note(note)
        .note(format!(
            "Bisection on the phugoid pair's discriminant (λa − λb)² to 1e-12 %, bracketed in steps of {} % up to {} %; \
             empty: no split up to that intensity.",
            format_full(p.intensity_step_pct),
            format_full(p.split_search_max_pct)
        ))
}

/// The grid point nearest the nominal intensity.
fn nearest_index(grid: &[f64], intensity_pct: f64) -> usize {
    grid.iter()
        .enumerate()
        .min_by(|a, b| {
            (a.1 - intensity_pct)
                .abs()
                .total_cmp(&(b.1 - intensity_pct).abs())
        })
        .map_or(0, |(k, _)| k)
}

/// Eigenvalues, damping and frequency of every tracked branch at the first,
/// nominal (nearest grid point) and last intensity of the sweep.
fn modes_table(
    sweeps: &[(&ModelArtifact, &ModalSweep)],
    p: &ModalParametricParams,
    note: &str,
) -> Table {
    let mut rows = Vec::new();
    for (m, sweep) in sweeps {
        let grid = &sweep.intensity_pct;
        let nominal = nearest_index(grid, p.nominal_intensity_pct);
        for k in [0, nominal, grid.len() - 1] {
            for role in ROLES {
                let l = sweep.branch(role).eigenvalues[k];
                rows.push(ParametricModeRow {
                    model: m.equation.clone(),
                    turbulence_intensity_pct: grid[k],
                    mode: role_label(role).to_owned(),
                    eigenvalue_real_per_s: l.re,
                    eigenvalue_imag_rad_s: l.im,
                    damping_ratio: damping_ratio(l),
                    natural_frequency_rad_s: natural_frequency(l),
                });
            }
        }
    }
    PARAMETRIC_MODES
        .table(
            "Longitudinal modes of the parametric models at selected turbulence intensities",
            &rows,
        )
        .with_all_precision(Precision::Significant(5))
        .with_precision("model", Precision::Plain)
        .with_precision("mode", Precision::Plain)
        .with_precision("turbulence_intensity_pct", Precision::Plain)
        .note(note)
        .note("Short period: the member with Im λ > 0 at the start of the sweep; branches tracked continuously in I.")
}
