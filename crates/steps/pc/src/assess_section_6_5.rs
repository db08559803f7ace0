//! Chapter 6, Section 6.5: how the published tables, figures and quoted values
//! of the polynomial chaos expansion of Eq 6-40 are compared with ours.

use crate::expansion::ExpansionSettings;
use crate::modes::{ModeRow, CLUSTER_NAMES, PHUGOID, SHORT_PERIOD};
use crate::pc_convergence::{ExpansionSize, CONVERGENCE, FIG_6_11, FIG_6_12, MODAL_ORDER_PROFILE};
use crate::pc_expand::{
    ModeShapeTable, AS_PUBLISHED, CLEAN_SHIFT, EXPANSION, FIG_6_13, MODE_SHAPE_TABLES, STANDARD,
};
use crate::pc_simulate::{
    EnvelopeRow, EXAMPLE_ENVELOPES, EXAMPLE_SIMULATION, FIG_6_14, FIG_6_15, FIG_6_16, FIG_6_17,
    FIG_6_18, FIG_6_19, FIG_6_20, FIG_6_21, WIDE_DISTRIBUTION_MODES,
};
use crate::printed_control::{deviation_with_frequency, parameterized_shapes, printed_eq_6_40};
use mavpc_engine::TableId;
use mavpc_published::PublishedEntry;
use mavpc_render::tables::format_significant;
use mavpc_report::assess::{
    figure, nearest_branch_deg, printed_cell, short, worst_absolute, Assessment, ClaimVerdict,
    Evidence,
};
use mavpc_report::comparison::{check, Printed, Tolerance};
use mavpc_report::context::{Comparison, Context};
use std::fmt::Write as _;

/// The assessment of a Section 6.5 item (the polynomial chaos expansion of
/// Eq 6-40), if it has one.
pub fn assess_section_6_5(ctx: &Context, entry: &PublishedEntry) -> Option<Assessment> {
    let id = entry.id.as_str();
    if let Some(table) = STANDARD.mode_shapes.iter().position(|t| t.is(id)) {
        return Some(mode_shapes(ctx, entry, table));
    }
    Some(match id {
        "eq_6_41" => Assessment::new(&[EXAMPLE_SIMULATION.id(), FIG_6_18.id()]).note(
            "The initial condition is an input of the example simulation (pc_simulate's `initial_state`: u0 = 2 m/s, \
w0 = 1 m/s, q0 = −0.2 rad/s, θ0 = 0.1 rad, every higher-order coefficient 0); its results are Figs 6-18 and 6-19.",
        ),
        _ if STANDARD.theta_phases.is(id) => theta_phases(ctx, entry),
        "prose_6_mode_shape_phases" => mode_shape_phases(ctx),
        "prose_6_pc_order" => pc_order(ctx),
        "prose_6_mode_numbering" => mode_numbering(ctx),
        "prose_6_table_6_5_phases" => table_6_5_prose(ctx),
        "prose_6_example_simulation" => example_simulation(ctx),
        "prose_6_distribution" => wide_distribution_counts(ctx),
        _ if FIG_6_11.is(id) || FIG_6_12.is(id) => modal_order_profile(ctx, entry),
        _ if FIG_6_13.is(id) => expanded_eigenvalues(ctx, entry),
        _ if FIG_6_18.is(id) || FIG_6_19.is(id) => example_figure(ctx, entry),
        _ if FIG_6_20.is(id) => figure(ctx, entry).not_reproducible(wide_distribution_reason(ctx)),
        _ if FIG_6_21.is(id) => figure(ctx, entry).note(MODAL_SCALE).not_reproducible(format!(
            "Fig 6-21 shows the \"five stable phugoid modes\" left after one pair of Fig 6-20 split; {}",
            wide_distribution_reason(ctx)
        )),
        _ if [FIG_6_14, FIG_6_15, FIG_6_16, FIG_6_17].iter().any(|f| f.is(id)) => {
            figure(ctx, entry).note(MODAL_SCALE)
        }
        _ => return None,
    })
}

/// Why a modal response may leave the printed axes.
pub const MODAL_SCALE: &str = "A modal response starts from x(0) = Re v with v the unit-norm eigenvector of the \
expanded system; the text does not state how its modes were excited, so the amplitude is arbitrary and curves outside \
the printed axes reflect that scale, not a different mode shape.";

/// The printed values of `state` in the expanded-mode columns of published
/// table `table` (our table's id): (mode number, value).
fn printed_expanded(ctx: &Context, table: TableId, state: &str) -> Vec<(usize, f64)> {
    let Some(p) = ctx.published(table.id()) else {
        return Vec::new();
    };
    p.columns
        .iter()
        .filter_map(|c| {
            let k = c.strip_prefix("expanded_mode_")?.parse().ok()?;
            Some((k, Printed::parse(printed_cell(p, state, c)?)?.value))
        })
        .collect()
}

/// Published expanded-mode numbers paired with ours. The dissertation numbers
/// modes in its eigen-solver's output order, ours by effective intensity; the
/// pairing ranks the published modes by their printed |q/θ| (= |λ|, the modal
/// frequency, which falls with intensity in both clusters) and takes ours in
/// increasing order. `magnitudes` is Table 6-1 or 6-3 (the printed table has
/// our table's id).
fn mode_pairs(ctx: &Context, magnitudes: TableId) -> Vec<(usize, usize)> {
    let mut modes = printed_expanded(ctx, magnitudes, "q");
    let first = modes.iter().map(|m| m.0).min().unwrap_or(1);
    modes.sort_by(|a, b| b.1.total_cmp(&a.1));
    modes
        .iter()
        .enumerate()
        .map(|(rank, (k, _))| (*k, first + rank))
        .collect()
}

fn pairs_note(pairs: &[(usize, usize)]) -> String {
    format!(
        "Published mode numbers follow the dissertation's eigen-solver order, ours the effective intensity; modes are \
paired by their printed |q/θ| = |λ| (the modal frequency): {}.",
        pairs
            .iter()
            .map(|(k, m)| format!("{k} ↔ our {m}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// The settings of our expansion (from `pc_expand.expansion`).
fn expansion_settings(ctx: &Context) -> Option<ExpansionSettings> {
    ctx.decode(&EXPANSION).map(|e| e.settings)
}

fn describe_standard(s: Option<&ExpansionSettings>) -> String {
    match s {
        Some(s) => format!(
            "I ~ N({} %, {} %), Hermite order {}",
            short(s.intensity_mean_pct),
            short(s.intensity_std_pct),
            s.order
        ),
        None => "I ~ N(3.5 %, 1 %)".into(),
    }
}

fn describe_as_published(s: Option<&ExpansionSettings>) -> String {
    match s {
        Some(s) => format!(
            "centred at Ĩ = {} % (I ≈ {} %) with σ = {} %",
            short(s.best_fit_mean_pct),
            short(s.intensity_mean_pct + s.best_fit_mean_pct),
            short(s.best_fit_std_pct)
        ),
        None => "centred near 7 % with σ ≈ 0.7 %".into(),
    }
}

/// The clean-shift reading of the settings: the mean of Ĩ and σ.
fn describe_clean_shift(s: Option<&ExpansionSettings>) -> String {
    match s {
        Some(s) => format!(
            "Ĩ centred at {} % with σ = {} %: the stated mean counted twice, and σ/√2, the physicists' weight e^(−x²) read \
as the pdf",
            short(s.intensity_mean_pct),
            short(s.intensity_std_pct / 2f64.sqrt())
        ),
        None => "centred at 7 % with σ = 1/√2 %".into(),
    }
}

/// Tables 6-1…6-4 (`table` indexes [`MODE_SHAPE_TABLES`]): the
/// parameterized column against ours and the printed-model control; the
/// expanded columns against our standard expansion, the unfitted clean-shift
/// reading and the fitted as-published variant.
fn mode_shapes(ctx: &Context, entry: &PublishedEntry, table: usize) -> Assessment {
    let kind = MODE_SHAPE_TABLES[table];
    let pairs = mode_pairs(ctx, STANDARD.mode_shape(kind.cluster, false));
    let c = compare_mode_shapes(ctx, entry, table, &pairs);
    let control = parameterized_control(ctx, table);
    let settings = expansion_settings(ctx);
    let s = settings.as_ref();
    let count = |c: &[Comparison]| format!("{} of {}", accurate(kind, c), c.len());
    let reason = format!(
        "No standard (separable) Galerkin expansion of Eq 6-40 gives the printed expanded-system columns. Our standard \
expansion ({}) differs from them by up to {}. The clean-shift reading, nothing fitted ({}), comes within {} ({} values \
inside the approximation accuracy below); the fitted as-published variant ({}; least squares on these tables) within {} \
({}). Even that is not exact: in any separable expansion each mode is the parametric mode frozen at one real Gauss node, \
whereas solving the printed modes for the intensity they represent gives different, complex intensities for their u and w \
columns, so the published system was built in a way the text does not document.",
        describe_standard(s),
        spread(kind.phases, &c.standard),
        describe_clean_shift(s),
        spread(kind.phases, &c.clean_shift),
        count(&c.clean_shift),
        describe_as_published(s),
        spread(kind.phases, &c.variant),
        count(&c.variant),
    );
    let mut ours = vec![STANDARD.mode_shapes[table].id()];
    ours.extend(Some(CLEAN_SHIFT.mode_shapes[table].id()).filter(|t| ctx.table(*t).is_some()));
    ours.push(AS_PUBLISHED.mode_shapes[table].id());
    let mut a = Assessment::new(&ours)
        .not_reproducible(reason)
        .note(parameterized_note(kind.phases, &c.own, &control))
        .note(pairs_note(&pairs))
        .note(
            "Tolerances: the parameterized, standard and clean-shift columns half a unit of the last printed digit; the \
as-published variant its accuracy as an approximation, 2 % (short-period magnitudes), 7 % (phugoid magnitudes), 2° (phases) \
and 5° (phugoid α phase) — not a claim of reproduction. The clean-shift reading is counted against the same accuracy.",
        )
        .note(CLEAN_SHIFT_EVIDENCE);
    if !kind.phases && kind.cluster == SHORT_PERIOD {
        a = a.note(
            "α = w/U0 with U0 = 13 m/s (Sec 4.2.2); the printed 0.9891 would need U0 ≈ 13.004 m/s, a sign of an \
unrounded speed behind the printed tables.",
        );
    }
    a = with_best_fit_calibration(a, s);
    if table == 0 {
        a = with_printed_intensities(ctx, a.note(all_controls_note(ctx)));
    }
    a.with(c.own)
        .with_evidence(Evidence::PrintedArithmetic, control)
        .with(c.standard)
        .with(c.clean_shift)
        .with_evidence(Evidence::Fitted, c.variant)
}

/// Why the clean-shift comparisons are independent evidence.
const CLEAN_SHIFT_EVIDENCE: &str = "Evidence class of the clean-shift reading: independent. No number of Tables 6-1…6-4 \
enters it and nothing in it is calibrated: its two choices are the readings the text itself invites (the mean 3.5 % of Sec \
6.5.7 fed into Eq 6-40, whose Ĩ is already the deviation from 3.5 %; the physicists' Hermite weight e^(−x²) taken as the \
pdf). It was picked out of the four such readings (centre 3.5 % or 7 %, σ 1 % or 1/√2 %) as the one nearest the printed \
tables, so its closeness supports the shift diagnosis without being a reproduction, and it is compared at the half-unit \
rule like the standard expansion.";

/// The as-published variant's accuracy as an approximation, for a value of
/// `state` in a table of `kind`.
fn approximation_accuracy(kind: ModeShapeTable, state: &str) -> Tolerance {
    match (kind.phases, kind.cluster == PHUGOID) {
        (false, false) => Tolerance::Relative(0.02),
        (false, true) => Tolerance::Relative(0.07),
        (true, true) if state == "alpha" => Tolerance::Absolute(5.0),
        (true, _) => Tolerance::Absolute(2.0),
    }
}

/// How many of `c` lie within the approximation accuracy.
fn accurate(kind: ModeShapeTable, c: &[Comparison]) -> usize {
    c.iter()
        .filter(|c| {
            let state = c.item.split(':').next().unwrap_or("");
            check(&c.printed, c.ours, approximation_accuracy(kind, state)).within
        })
        .count()
}

/// The parameterized column: ours and the printed-model control, and what
/// a miss of each means.
fn parameterized_note(phases: bool, own: &[Comparison], control: &[Comparison]) -> String {
    let state = |c: &Comparison| c.item.split(':').next().unwrap_or("").to_owned();
    let misses =
        |c: &[Comparison]| -> Vec<String> { c.iter().filter(|c| !c.within).map(state).collect() };
    let (ours, printed) = (misses(own), misses(control));
    let of = |a: &[String], in_b: bool, b: &[String]| -> String {
        let v: Vec<&str> = a
            .iter()
            .filter(|s| b.contains(s) == in_b)
            .map(String::as_str)
            .collect();
        v.join(", ")
    };
    let mut text = format!(
        "Parameterized column (Eq 6-40 at 3.5 %): ours {} of {} values round to the printed ones (largest difference {}); \
the printed-model control, the same mode of the printed Eq 6-40, {} of {}.",
        own.len() - ours.len(),
        own.len(),
        spread(phases, own),
        control.len() - printed.len(),
        control.len(),
    );
    let readings = [
        (
            "Missed by both",
            of(&ours, true, &printed),
            "the printed table does not follow from the printed Eq 6-40 to its digits, so that miss is not our drift",
        ),
        (
            "Missed by ours alone",
            of(&ours, false, &printed),
            "the Table 4-13 drift of the reconstructed data that our Eq 6-40 carries (see Eq 6-40)",
        ),
        (
            "Missed by the control alone",
            of(&printed, false, &ours),
            "ours rounds to the printed digits although the printed Eq 6-40 does not",
        ),
    ];
    for (label, states, meaning) in readings.iter().filter(|r| !r.1.is_empty()) {
        let _ = write!(text, " {label} ({states}): {meaning}.");
    }
    text
}

/// The U0 of our α = w/U0 (pc_expand's trim speed).
fn trim_speed(ctx: &Context) -> Option<f64> {
    ctx.decode(&EXPANSION).map(|e| e.u0_m_s)
}

/// The parameterized column of Table 6-1…6-4 (`table`) computed from the
/// printed Eq 6-40 at Ĩ = 0, against the printed column (items `… (printed-model control)`).
fn parameterized_control(ctx: &Context, table: usize) -> Vec<Comparison> {
    let kind = MODE_SHAPE_TABLES[table];
    let id = STANDARD.mode_shapes[table].id();
    let model = ctx.published("eq_6_40").and_then(printed_eq_6_40);
    let shapes = model
        .zip(trim_speed(ctx))
        .and_then(|(m, u0)| parameterized_shapes(&m[0], u0));
    let (Some(entry), Some(shapes)) = (ctx.published(id), shapes) else {
        return Vec::new();
    };
    let column = entry.columns.get(1).cloned().unwrap_or_default();
    ["u", "alpha", "q"]
        .iter()
        .zip(shapes[kind.cluster])
        .filter_map(|(state, (magnitude, phase))| {
            let text = printed_cell(entry, state, &column)?;
            let ours = if kind.phases {
                nearest_branch_deg(Some(phase), text)
            } else {
                Some(magnitude)
            };
            ctx.compare(
                id,
                &format!("{state}: parameterized (printed-model control)"),
                text,
                ours,
                Tolerance::default(),
            )
        })
        .collect()
}

/// The control over all four tables, for Table 6-1.
fn all_controls_note(ctx: &Context) -> String {
    let mut within = 0;
    let mut misses = Vec::new();
    let mut total = 0;
    for t in 0..MODE_SHAPE_TABLES.len() {
        for c in parameterized_control(ctx, t) {
            total += 1;
            if c.within {
                within += 1;
                continue;
            }
            misses.push(format!(
                "Table 6-{} {} {} (printed {})",
                t + 1,
                c.item.split(':').next().unwrap_or(""),
                format_significant(c.ours, 5),
                c.printed.text
            ));
        }
    }
    format!(
        "Printed-model control over Tables 6-1…6-4: the parameterized modes of the printed Eq 6-40 round to the printed \
digits for {within} of {total} entries; the others are {}.",
        misses.join(", ")
    )
}

/// The intensities (%) the printed expanded columns represent: per cluster
/// (short period, phugoid), the intensity at which the printed Eq 6-40 has the
/// printed |q/θ| of each mode as its modal frequency, about the printed
/// linearization point of Eq 6-39.
fn printed_intensities(ctx: &Context) -> Option<[Vec<f64>; 2]> {
    let model = printed_eq_6_40(ctx.published("eq_6_40")?)?;
    let i0 = Printed::parse(
        &ctx.published("eq_6_39")?
            .values
            .get("nominal_intensity_pct")?
            .printed,
    )?
    .value;
    let cluster = |c: usize| -> Option<Vec<f64>> {
        let mut v: Vec<f64> = printed_expanded(ctx, STANDARD.mode_shape(c, false), "q")
            .iter()
            .map(|(_, f)| deviation_with_frequency(&model, c, *f, -i0).map(|d| i0 + d))
            .collect::<Option<_>>()?;
        v.sort_by(f64::total_cmp);
        (!v.is_empty()).then_some(v)
    };
    Some([cluster(SHORT_PERIOD)?, cluster(PHUGOID)?])
}

/// The intensities of our standard expansion's modes and their Gauss nodes,
/// per cluster, in increasing order.
fn standard_nodes(ctx: &Context) -> [Vec<(f64, f64)>; 2] {
    let modes = expanded_modes(ctx, &STANDARD.modes);
    [SHORT_PERIOD, PHUGOID].map(|c| {
        let mut v: Vec<(f64, f64)> = modes
            .iter()
            .filter(|m| m.cluster == CLUSTER_NAMES[c])
            .filter_map(|m| Some((m.effective_germ?, m.effective_intensity_pct?)))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    })
}

/// Span, centre and node scale of intensities placed at Gauss nodes: the
/// least-squares line I = centre + scale·x over the (node x, intensity) pairs.
fn node_fit(pairs: &[(f64, f64)]) -> String {
    let n = pairs.len() as f64;
    let (mx, mi) = pairs
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, i)| (a + x / n, b + i / n));
    let sxx: f64 = pairs.iter().map(|(x, _)| (x - mx).powi(2)).sum();
    let sxi: f64 = pairs.iter().map(|(x, i)| (x - mx) * (i - mi)).sum();
    let scale = sxi / sxx;
    let intensities: Vec<f64> = pairs.iter().map(|p| p.1).collect();
    format!(
        "{} % (centre {} %, node scale {} %)",
        span(&intensities),
        format_significant(mi - scale * mx, 3),
        format_significant(scale, 2)
    )
}

/// The claim that Tables 6-1…6-4 describe I ~ N(3.5 %, 1 %), decided by the
/// intensities their printed |q/θ| imply through the printed Eq 6-40, and the
/// front-page finding it supports.
fn with_printed_intensities(ctx: &Context, a: Assessment) -> Assessment {
    let (Some(printed), nodes) = (printed_intensities(ctx), standard_nodes(ctx)) else {
        return a;
    };
    let paired: Vec<(f64, f64)> = (0..2)
        .flat_map(|c| {
            nodes[c]
                .iter()
                .zip(&printed[c])
                .map(|((x, _), i)| (*x, *i))
                .collect::<Vec<_>>()
        })
        .collect();
    let standard: Vec<(f64, f64)> = nodes.iter().flatten().copied().collect();
    if paired.len() != standard.len() || paired.is_empty() {
        return a;
    }
    let centre = |p: &[(f64, f64)]| p.iter().map(|q| q.1).sum::<f64>() / p.len() as f64;
    let shift = centre(&paired) - centre(&standard);
    let verdict = if shift.abs() > 1.0 {
        ClaimVerdict::NotSupported
    } else {
        ClaimVerdict::Supported
    };
    let implied = node_fit(&paired);
    a.claim(
        "the expanded system of Tables 6-1…6-4 is that of I ~ N(3.5 %, 1 %) about the linearization point 3.5 % (Sec 6.4.1, 6.5.7; read as: its modes centred within 1 % of 3.5 %)",
        verdict,
        format!(
            "Each printed |q/θ| (Tables 6-1, 6-3) is the modal frequency |λ| of its mode; inverted through the printed Eq 6-40 \
it places the short-period modes at {} % and the phugoid modes at {} %: together {implied}, against {} for I ~ N(3.5 %, 1 %) \
(our standard expansion's nodes). Nothing is fitted.",
            span(&printed[0]),
            span(&printed[1]),
            node_fit(&standard),
        ),
        Evidence::PrintedArithmetic,
    )
    .finding(
        format!(
            "The printed expanded-system columns of Tables 6-1…6-4 (and Figs 6-13…6-21) are not those of I ~ N(3.5 %, 1 %): their printed |q/θ|, inverted through the printed Eq 6-40, place the modes at {implied}, where the stated distribution puts them at {} — the 3.5 % counted twice.",
            node_fit(&standard)
        ),
        "Every Section 6.5 statistic describes a vehicle at about twice the stated mean turbulence; ours are given for the stated distribution, with the unfitted clean-shift reading and the fitted variant beside them for comparison only.",
    )
}

/// The as-published variant's centre and spread are least-squares fits to
/// Tables 6-1…6-4: a calibration of every item compared with that variant.
fn with_best_fit_calibration(a: Assessment, s: Option<&ExpansionSettings>) -> Assessment {
    let Some(s) = s else {
        return a;
    };
    a.calibration(
        format!(
            "pc_expand.best_fit_mean_pct = {} % and best_fit_std_pct = {} % (the as-published variant)",
            short(s.best_fit_mean_pct),
            short(s.best_fit_std_pct)
        ),
        "the 72 printed numbers of Tables 6-1…6-4 (least squares on log ratios and phases); its comparisons with them are fitted",
    )
}

/// One printed mode-shape table against ours.
struct ModeShapeComparisons {
    /// The parameterized column.
    own: Vec<Comparison>,
    /// The expanded columns against our standard expansion.
    standard: Vec<Comparison>,
    /// The expanded columns against the clean-shift reading.
    clean_shift: Vec<Comparison>,
    /// The expanded columns against the as-published variant.
    variant: Vec<Comparison>,
}

/// Every printed value of Table 6-1…6-4 (`table`) against ours, the expanded
/// modes paired by `pairs`.
fn compare_mode_shapes(
    ctx: &Context,
    entry: &PublishedEntry,
    table: usize,
    pairs: &[(usize, usize)],
) -> ModeShapeComparisons {
    let id = entry.id.as_str();
    let kind = MODE_SHAPE_TABLES[table];
    let suffix = if kind.phases { "_deg" } else { "" };
    let parameterized = entry.columns.get(1).cloned().unwrap_or_default();
    let value = |ours: TableId, state: &str, column: &str, printed: &str| {
        let v = ctx.cell(ours, "state", state, column);
        if kind.phases {
            nearest_branch_deg(v, printed)
        } else {
            v
        }
    };
    let expansions = [
        (STANDARD.mode_shapes[table], "standard"),
        (CLEAN_SHIFT.mode_shapes[table], "clean shift"),
        (AS_PUBLISHED.mode_shapes[table], "as-published variant"),
    ];
    let mut own = Vec::new();
    let mut expanded: [Vec<Comparison>; 3] = Default::default();
    for row in &entry.rows {
        let Some(state) = row.first().and_then(|c| c.as_deref()) else {
            continue;
        };
        if let Some(text) = printed_cell(entry, state, &parameterized) {
            own.extend(ctx.compare(
                id,
                &format!("{state}: parameterized"),
                text,
                value(STANDARD.mode_shapes[table], state, &parameterized, text),
                Tolerance::default(),
            ));
        }
        for (k, m) in pairs {
            let Some(text) = printed_cell(entry, state, &format!("expanded_mode_{k}{suffix}"))
            else {
                continue;
            };
            let ours = format!("expanded_mode_{m}{suffix}");
            for ((ours_table, label), out) in expansions.iter().zip(expanded.iter_mut()) {
                let tolerance = if *label == "as-published variant" {
                    approximation_accuracy(kind, state)
                } else {
                    Tolerance::default()
                };
                out.extend(ctx.compare(
                    id,
                    &format!("{state}: mode {k}, {label} (our mode {m})"),
                    text,
                    value(*ours_table, state, &ours, text),
                    tolerance,
                ));
            }
        }
    }
    let [standard, clean_shift, variant] = expanded;
    ModeShapeComparisons {
        own,
        standard,
        clean_shift,
        variant,
    }
}

/// The largest difference among `c`: of the phases in degrees (u and q apart
/// from α), or of the magnitudes in %.
fn spread(phases: bool, c: &[Comparison]) -> String {
    if phases {
        let (alpha, rest): (Vec<&Comparison>, Vec<&Comparison>) =
            c.iter().partition(|c| c.item.starts_with("alpha"));
        format!(
            "{}° in the u and q phases and {}° in the α phase",
            short(worst_absolute(&rest)),
            short(worst_absolute(&alpha))
        )
    } else {
        let worst = c
            .iter()
            .map(|c| c.relative_difference)
            .filter(|r| r.is_finite())
            .fold(0.0, f64::max);
        format!("{:.2} % in magnitude", 100.0 * worst)
    }
}

/// "+" for a phase within 90° of 0, "−" otherwise.
fn sign_pattern(phases: &[Option<f64>]) -> String {
    phases
        .iter()
        .map(|p| match p {
            Some(p) if p.to_radians().cos() >= 0.0 => "+",
            Some(_) => "−",
            None => "?",
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// Table 6-5: θ-coefficient phases of two phugoid modes.
fn theta_phases(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let id = entry.id.as_str();
    let pairs = mode_pairs(ctx, STANDARD.mode_shape(PHUGOID, false));
    let states: Vec<&str> = entry
        .rows
        .iter()
        .filter_map(|r| r.first().and_then(|c| c.as_deref()))
        .collect();
    let mut comparisons = Vec::new();
    let mut patterns = Vec::new();
    let mut off_axis: f64 = 0.0;
    for column in entry.columns.iter().skip(1) {
        let Some(k) = column
            .strip_prefix("mode_")
            .and_then(|r| r.strip_suffix("_deg"))
            .and_then(|k| k.parse::<usize>().ok())
        else {
            continue;
        };
        let Some(m) = pairs.iter().find(|p| p.0 == k).map(|p| p.1) else {
            continue;
        };
        let ours_column = format!("mode_{m}_deg");
        let (mut printed_phases, mut our_phases) = (Vec::new(), Vec::new());
        for state in states.iter().skip(1) {
            let Some(text) = printed_cell(entry, state, column) else {
                continue;
            };
            for (table, label, is_standard) in [
                (STANDARD.theta_phases, "standard", true),
                (AS_PUBLISHED.theta_phases, "as-published variant", false),
            ] {
                let ours = nearest_branch_deg(ctx.cell(table, "state", state, &ours_column), text);
                if is_standard {
                    our_phases.push(ours);
                    if let Some(o) = ours {
                        off_axis = off_axis.max((o - 180.0 * (o / 180.0).round()).abs());
                    }
                }
                comparisons.extend(ctx.compare(
                    id,
                    &format!("{state}: mode {k}, {label} (our mode {m})"),
                    text,
                    ours,
                    Tolerance::default(),
                ));
            }
            printed_phases.push(Printed::parse(text).map(|p| p.value));
        }
        patterns.push(format!(
            "mode {k} printed ({}), ours ({})",
            sign_pattern(&printed_phases),
            sign_pattern(&our_phases)
        ));
    }
    let (variant, standard): (Vec<Comparison>, Vec<Comparison>) = comparisons
        .into_iter()
        .partition(|c| c.item.contains("as-published variant"));
    with_best_fit_calibration(
        Assessment::new(&[STANDARD.theta_phases.id(), AS_PUBLISHED.theta_phases.id()]),
        expansion_settings(ctx).as_ref(),
    )
        .with(standard)
        .with_evidence(Evidence::Fitted, variant)
        .not_reproducible(format!(
            "In any separable expansion θ_k/θ_0 = φ_k(node)/⟨φ_k²⟩ is real, so every phase is exactly 0° or 180° (ours, both \
conventions: within {}° of a multiple of 180°); the printed −0.5°, −3.4°, 145.7° and the like cannot occur, and are themselves \
evidence of a non-standard construction (or of phases read from simulated time histories). The signs of θ1…θ5 differ as well: \
{}. The printed θ3 sign of mode 10 needs the largest root of φ_3 above the second-largest root of φ_6, which holds for \
light-tailed weights (Legendre) but never for a Gaussian germ.",
            format_significant(off_axis.max(1e-12), 1),
            patterns.join("; ")
        ))
        .note(pairs_note(&pairs))
}

/// Sec 6.3.2's qualitative phase statements, with our numbers.
fn mode_shape_phases(ctx: &Context) -> Assessment {
    let (short_period, phugoid) = (
        STANDARD.mode_shape(SHORT_PERIOD, true),
        STANDARD.mode_shape(PHUGOID, true),
    );
    let get = |table: TableId, state: &str, column: &str| {
        ctx.cell(table, "state", state, column)
            .map_or("–".into(), |v| format!("{v:.1}°"))
    };
    Assessment::new(&[short_period.id(), phugoid.id()]).note(format!(
        "Qualitative bounds, listed with our values at 3.5 % (Tables 6-2 and 6-4): short-period q leads θ by {} (\"just over \
90°\"), short-period u by {} (\"closer to 180°\"); phugoid q by {} and u by {} (\"about 90°\").",
        get(short_period, "q", "parameterized_short_period_deg"),
        get(short_period, "u", "parameterized_short_period_deg"),
        get(phugoid, "q", "parameterized_phugoid_deg"),
        get(phugoid, "u", "parameterized_phugoid_deg"),
    ))
}

/// The expanded modes of our mode list `table` (not the parameterized ones).
fn expanded_modes(ctx: &Context, table: &TableId<ModeRow>) -> Vec<ModeRow> {
    ctx.rows(table)
        .into_iter()
        .filter(|m| m.mode.is_some())
        .collect()
}

/// The expansion order behind our fifth-order tables: 2(p + 1) modes.
fn expansion_order(ctx: &Context) -> Option<usize> {
    let n = expanded_modes(ctx, &STANDARD.modes).len();
    (n >= 2).then(|| n / 2 - 1)
}

/// The numbers of the modes in `cluster`.
fn cluster_numbers(modes: &[ModeRow], cluster: &str) -> Vec<usize> {
    modes
        .iter()
        .filter(|m| m.cluster == cluster)
        .filter_map(|m| m.mode)
        .collect()
}

fn extreme(values: &[usize], max: bool) -> Option<f64> {
    let v = if max {
        values.iter().max()
    } else {
        values.iter().min()
    };
    v.map(|&x| x as f64)
}

/// Sec 6.5.2/6.5.4: modes 1–6 short period, 7–12 phugoid, θ0 the 19th state.
fn mode_numbering(ctx: &Context) -> Assessment {
    let modes = expanded_modes(ctx, &STANDARD.modes);
    let sp = cluster_numbers(&modes, "short_period");
    let ph = cluster_numbers(&modes, "phugoid");
    // State-major ordering (u_0…u_p, w_0…w_p, q_0…q_p, θ_0…θ_p): θ_k is state 3(p + 1) + k + 1.
    let theta = |k: usize| expansion_order(ctx).map(|p| (3 * (p + 1) + k + 1) as f64);
    let p = expansion_order(ctx);
    Assessment::new(&[STANDARD.modes.id()])
        .with(ctx.compare_values(
            "prose_6_mode_numbering",
            &[
                ("short_period_modes_first", extreme(&sp, false)),
                ("short_period_modes_last", extreme(&sp, true)),
                ("phugoid_modes_first", extreme(&ph, false)),
                ("phugoid_modes_last", extreme(&ph, true)),
                ("short_period_mode_count", Some(sp.len() as f64)),
                ("phugoid_mode_count", Some(ph.len() as f64)),
                ("theta0_state_index", theta(0)),
                ("theta_higher_order_first_index", theta(1)),
                ("theta_higher_order_last_index", p.and_then(theta)),
            ],
            Tolerance::Absolute(0.0),
        ))
        .note(
            "Counts and indices are exact. Our expanded states are ordered state-major (u_0…u_p, w_0…w_p, q_0…q_p, \
θ_0…θ_p), as Sec 6.5.5 describes; inside each cluster our modes are numbered by effective intensity, the dissertation's \
by its eigen-solver's output order (see Tables 6-1…6-4 for the pairing).",
        )
}

/// Sec 6.5.1: orders and sizes, and the "declines once the order passes four" claim.
fn pc_order(ctx: &Context) -> Assessment {
    let sizes: Vec<ExpansionSize> = ctx
        .table(CONVERGENCE)
        .and_then(|t| t.rows().ok())
        .unwrap_or_default();
    let states = |order: usize| {
        sizes
            .iter()
            .find(|s| s.order == order)
            .map(|s| s.expanded_states as f64)
    };
    let max_order = sizes.iter().map(|s| s.order as f64).reduce(f64::max);
    let profile = order_profile(ctx, 9, "standard_monic");
    let peak = profile
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(k, _)| k as f64);
    Assessment::new(&[CONVERGENCE.id(), MODAL_ORDER_PROFILE.id(), STANDARD.modes.id()])
        .with(ctx.compare_values(
            "prose_6_pc_order",
            &[
                ("convergence_check_order", max_order),
                ("convergence_check_states", states(9)),
                ("states_per_physical_state", states(9).map(|n| n / 4.0)),
                ("analysis_order", expansion_order(ctx).map(|p| p as f64)),
                ("decline_after_order", peak),
            ],
            Tolerance::Absolute(0.0),
        ))
        .deviation(format!(
            "The sizes reproduce exactly. \"Declines once the order passes four\" does not: the Fig 6-11 quantity of our \
ninth-order expansion (monic basis) peaks at order {} and declines from there, and with an orthonormal basis it is flat \
(see Fig 6-11).",
            peak.map_or("–".into(), |k| format!("{k}"))
        ))
        .note(
            "The 20 oscillatory modes of the ninth-order system are 2 × (9 + 1): one short-period and one phugoid mode per \
Gauss node, as in our fifth-order system's 12.",
        )
}

/// Our Fig 6-11/6-12 quantity per order (`variant` e.g. `standard_monic`).
fn order_profile(ctx: &Context, order: usize, variant: &str) -> Vec<f64> {
    let column = format!("p{order}_{variant}_mean_magnitude");
    (0..=order)
        .map_while(|k| {
            ctx.cell(
                MODAL_ORDER_PROFILE,
                "polynomial_order",
                &k.to_string(),
                &column,
            )
        })
        .collect()
}

fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format_significant(*v, 2))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Figs 6-11 / 6-12: average relative magnitude of the modal components per order.
fn modal_order_profile(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let order = if FIG_6_11.is(&entry.id) { 9 } else { 5 };
    let monic = order_profile(ctx, order, "standard_monic");
    let orthonormal = order_profile(ctx, order, "standard_orthonormal");
    let peak = monic
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(k, _)| k);
    let mut a = figure(ctx, entry);
    a.ours.extend([
        MODAL_ORDER_PROFILE.id().to_owned(),
        CONVERGENCE.id().to_owned(),
    ]);
    a.not_reproducible(format!(
        "The quantity (mean |component| of the unit-norm eigenvectors per polynomial order) depends on the basis scaling, \
which the text does not state, and measures that scaling rather than convergence. Ours, order {order}: monic He_k {} — \
peaking at order {peak}; orthonormal {} — flat, because for a separable expansion in an orthonormal basis each order \
carries exactly 1/(p + 1) of every mode's energy. Neither declines \"once the order passes four\", nor does any scaling \
examined. Convergence proper is in ch6_pc_convergence (mean and σ errors against order, against quadrature and a \
high-order reference).",
        list(&monic),
        list(&orthonormal)
    ))
}

/// Real parts of the short-period and phugoid eigenvalues implied by the
/// printed Tables 6-1/6-2 (short period) or 6-3/6-4 (phugoid): λ = q0/θ0 =
/// |q/θ|·e^{i·phase}.
fn implied_real_parts(ctx: &Context, cluster: usize) -> Vec<f64> {
    let (magnitudes, phases) = (
        STANDARD.mode_shape(cluster, false),
        STANDARD.mode_shape(cluster, true),
    );
    let (Some(m), Some(p)) = (ctx.published(magnitudes.id()), ctx.published(phases.id())) else {
        return Vec::new();
    };
    m.columns
        .iter()
        .filter(|c| c.starts_with("expanded_mode_"))
        .filter_map(|c| {
            let magnitude = Printed::parse(printed_cell(m, "q", c)?)?.value;
            let phase = Printed::parse(printed_cell(p, "q", &format!("{c}_deg"))?)?.value;
            Some(magnitude * phase.to_radians().cos())
        })
        .collect()
}

fn span(values: &[f64]) -> String {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if values.is_empty() {
        "–".into()
    } else {
        format!(
            "{} … {}",
            format_significant(lo, 3),
            format_significant(hi, 3)
        )
    }
}

fn real_parts(ctx: &Context, table: &TableId<ModeRow>, cluster: &str) -> Vec<f64> {
    expanded_modes(ctx, table)
        .into_iter()
        .filter(|m| m.cluster == cluster)
        .map(|m| m.eigenvalue_real_per_s)
        .collect()
}

/// Fig 6-13, with the eigenvalues the printed tables imply.
fn expanded_eigenvalues(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let settings = expansion_settings(ctx);
    figure(ctx, entry)
        .note(format!(
            "Expanded real parts — short period: implied by the printed Tables 6-1/6-2 (λ = q0/θ0) {}, ours standard {}, \
as-published variant {}; phugoid: implied by Tables 6-3/6-4 {}, ours standard {}, as-published {}. The published expanded \
system sits where the variant {} puts it, not where {} does.",
            span(&implied_real_parts(ctx, SHORT_PERIOD)),
            span(&real_parts(ctx, &STANDARD.modes, "short_period")),
            span(&real_parts(ctx, &AS_PUBLISHED.modes, "short_period")),
            span(&implied_real_parts(ctx, PHUGOID)),
            span(&real_parts(ctx, &STANDARD.modes, "phugoid")),
            span(&real_parts(ctx, &AS_PUBLISHED.modes, "phugoid")),
            describe_as_published(settings.as_ref()),
            describe_standard(settings.as_ref()),
        ))
        .note(
            "Galerkin projection with the test-function norms ⟨φ_k²⟩ (E5.1): for a model linear in Ĩ the expanded \
eigenvalues are the parametric ones at the Gauss nodes, so they lie on the parametric loci.",
        )
}

/// Figs 6-18 / 6-19 with the envelope evidence for the shifted convention.
fn example_figure(ctx: &Context, entry: &PublishedEntry) -> Assessment {
    let long = FIG_6_18.is(&entry.id);
    let window = if long { 100.0 } else { 4.0 };
    let envelopes = ctx.rows(&EXAMPLE_ENVELOPES);
    let get = |convention: &str, value: fn(&EnvelopeRow) -> f64| {
        envelopes
            .iter()
            .find(|r| r.convention == convention && r.window_s == window)
            .map_or("–".into(), |r| format_significant(value(r), 3))
    };
    let mut a = figure(ctx, entry);
    a.ours.push(EXAMPLE_ENVELOPES.id().into());
    a.note(format!(
        "Both conventions are drawn. Envelopes over 0–{window} s (mean ± 3σ, σ with the basis norms, E5.2): q up to {} \
deg/s (standard) and {} (as-published); θ down to {} deg (standard) and {} (as-published). The printed q axis ends at 30 \
and the θ axis at {}: the axes fit the as-published (shifted) convention and not the standard one.",
        get("standard", |r| r.q_max_deg_s),
        get("as_published_best_fit", |r| r.q_max_deg_s),
        get("standard", |r| r.theta_min_deg),
        get("as_published_best_fit", |r| r.theta_min_deg),
        if long { "−10" } else { "−5" },
    ))
}

/// Sec 6.5.7 counts: one phugoid pair split, five stable phugoid modes.
fn wide_distribution_counts(ctx: &Context) -> Assessment {
    let (split, stable) = wide_phugoid_counts(ctx);
    Assessment::new(&[WIDE_DISTRIBUTION_MODES.id()])
        .with(ctx.compare_values(
            "prose_6_distribution",
            &[
                ("wide_split_phugoid_pairs", split),
                ("wide_stable_phugoid_modes", stable),
            ],
            Tolerance::Absolute(0.0),
        ))
        .not_reproducible(wide_distribution_reason(ctx))
        .note("The means and standard deviations quoted are inputs (pc_expand and pc_simulate parameters).")
}

/// (phugoid pairs on the real axis, stable oscillatory phugoid modes) of our
/// σ = 2 % expansion.
fn wide_phugoid_counts(ctx: &Context) -> (Option<f64>, Option<f64>) {
    let modes = expanded_modes(ctx, &WIDE_DISTRIBUTION_MODES);
    if modes.is_empty() {
        return (None, None);
    }
    let phugoid: Vec<_> = modes.iter().filter(|m| m.cluster == "phugoid").collect();
    let real = phugoid
        .iter()
        .filter(|m| m.eigenvalue_imag_rad_s.abs() < 1e-9)
        .count();
    let stable = phugoid
        .iter()
        .filter(|m| m.eigenvalue_imag_rad_s.abs() >= 1e-9 && m.eigenvalue_real_per_s < 0.0)
        .count();
    (Some(real as f64), Some(stable as f64))
}

fn wide_distribution_reason(ctx: &Context) -> String {
    let (split, _) = wide_phugoid_counts(ctx);
    format!(
        "Fig 6-20 (σ = 2 %) needs one phugoid pair pushed onto the real axis and short-period real parts inside the plotted \
−4.5 … −3. Our standard expansion with σ = 2 % has short-period real parts {} and {} phugoid pairs on the real axis. In \
the separable picture both requirements together need Gauss nodes spanning about 0.9 … 12 % (centre ≈ 6 %, Hermite scale \
≈ 1.7 %), which contradicts the σ = 1 % tables under any spread proportional to σ; no convention examined meets both.",
        span(&real_parts(ctx, &WIDE_DISTRIBUTION_MODES, "short_period")),
        split.map_or("–".into(), |n| format!("{n}")),
    )
}

/// Sec 6.5.5 prose about the Table 6-5 phases.
fn table_6_5_prose(ctx: &Context) -> Assessment {
    let pairs = mode_pairs(ctx, STANDARD.mode_shape(PHUGOID, false));
    let ours = pairs.iter().find(|p| p.0 == 11).and_then(|(_, m)| {
        let v = ctx.cell(
            STANDARD.theta_phases,
            "state",
            "theta_3",
            &format!("mode_{m}_deg"),
        );
        nearest_branch_deg(v, "145")
    });
    Assessment::new(&[STANDARD.theta_phases.id()])
        .with(ctx.compare_values(
            "prose_6_table_6_5_phases",
            &[("mode_11_theta3_phase_deg", ours)],
            Tolerance::default(),
        ))
        .not_reproducible(
            "Every θ phase of a separable expansion is exactly 0° or 180° (so \"nearly in phase or 180° out of phase\" holds \
exactly for ours), and the 145° of θ3 in mode 11 cannot occur (see Table 6-5).",
        )
}

/// Sec 6.5.6: "a settling time of around one second".
fn example_simulation(ctx: &Context) -> Assessment {
    let settling = parameterized_short_period_real(ctx).map(|re| 4.0 / re.abs());
    Assessment::new(&[STANDARD.modes.id(), FIG_6_19.id()])
        .with(ctx.compare_values(
            "prose_6_example_simulation",
            &[("short_period_settling_time_s", settling)],
            Tolerance::default(),
        ))
        .note(
            "Settling time: the 2 % criterion 4/(ζω_n) = 4/|Re λ| of the parameterized short period at 3.5 %. Our Fig 6-19 \
spans the 0–4 s of the printed tick labels (the text says three seconds).",
        )
}

/// Real part of the parameterized short-period eigenvalue at the nominal intensity.
fn parameterized_short_period_real(ctx: &Context) -> Option<f64> {
    ctx.rows(&STANDARD.modes)
        .iter()
        .find(|r| r.system == "parameterized" && r.cluster == "short_period")
        .map(|r| r.eigenvalue_real_per_s)
}
