//! Step `pc_expand`: the Galerkin polynomial-chaos expansion of Eq 6-40 with
//! a random turbulence intensity (Sections 5.3, 6.5.2, 6.5.3), its modes
//! clustered into short-period and phugoid groups and numbered, the
//! expanded-system columns of Tables 6-1…6-4, Table 6-5, and Fig 6-13 — for
//! the standard expansion and for the labelled "as-published" variant.

use crate::channels::longitudinal_indices;
use crate::expansion::{
    AsPublishedVariant, Convention, ConventionExpansion, ExpansionSettings, PcExpansion,
};
use crate::figures::{cluster_eigenvalue_markers, eigenvalue_panel};
use crate::modes::{
    expansion_notes, longitudinal_clusters, modes_table, ratio_magnitude_phase, with_notes,
    ModeRow, CLUSTER_NAMES, PHUGOID, SHORT_PERIOD,
};
use anyhow::Context;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{
    FigureId, InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext, TableId, ValueId,
};
use mavpc_numerics::linsys::{eigen, Complex, ParametricStateSpace};
use mavpc_numerics::polychaos::modes::ModalClusters;
use mavpc_numerics::polychaos::{Family, Normalization};
use mavpc_render::figures::{Figure, Legend, Marker, Series};
use mavpc_render::tables::{Cell, Precision, Table};

mavpc_engine::step_params! {
    /// Parameters of `pc_expand`.
    pub struct PcExpandParams {
        /// Wiener–Askey family of the germ ξ (Table 5-1): `{name: hermite}` (Gaussian,
        /// the dissertation's), `{name: legendre}`, `{name: laguerre, alpha: a}` or
        /// `{name: jacobi, alpha: a, beta: b}`.
        family: Family = Family::Hermite, unit "";
        /// Basis scaling: `monic` (He_k, the dissertation's) or `orthonormal`. The
        /// eigenvalues, statistics and 0th-order mode shapes do not depend on it; the
        /// Table 6-5 magnitudes do.
        normalization: Normalization = Normalization::Monic, unit "";
        /// Highest polynomial order p (Section 6.5.1 settles on 5: 4(p + 1) = 24 states).
        order: usize = 5, unit "1";
        /// Mean of the turbulence intensity I (Section 6.5.7).
        intensity_mean_pct: f64 = 3.5, unit "%";
        /// Standard deviation of I (Section 6.5.7).
        intensity_std_pct: f64 = 1.0, unit "%";
        /// As-published variant written beside the standard results: `none`,
        /// `best_fit` (Ĩ with the best-fit mean and σ below) or `clean_shift` (Ĩ
        /// centred at the mean intensity — 3.5 % counted twice — with σ/√2, the
        /// physicists' weight e^(−x²) read as the pdf).
        as_published: AsPublishedVariant = AsPublishedVariant::BestFit, unit "";
        /// Mean of the deviation Ĩ in the best-fit variant: calibrated against the
        /// publication (least squares over the 72 numbers of Tables 6-1…6-4, log
        /// ratios and phases), not derived.
        best_fit_mean_pct: f64 = 3.681, unit "%";
        /// σ of Ĩ in the best-fit variant: calibrated like best_fit_mean_pct, not derived.
        best_fit_std_pct: f64 = 0.6735, unit "%";
        /// Also write Tables 6-1…6-5 and the mode list of the clean-shift reading
        /// (ch6_*_clean_shift: Ĩ centred at the mean intensity with σ/√2, nothing
        /// fitted) beside the as-published variant; tables only. Ignored when
        /// `as_published` is itself `clean_shift`.
        clean_shift: bool = true, unit "";
        /// Trim speed U0 for α = w/U0 (the tunnel speed of Sec 4.2.2).
        u0_m_s: f64 = 13.0, unit "m/s";
        /// Lower end of the parametric eigenvalue loci under Fig 6-13 (the Chapter 6
        /// sweep).
        locus_intensity_min_pct: f64 = 0.0, unit "%";
        /// Upper end of the parametric eigenvalue loci under Fig 6-13.
        locus_intensity_max_pct: f64 = 10.0, unit "%";
        /// Modes whose θ coefficients Table 6-5 lists, in this step's numbering.
        table_6_5_modes: Vec<usize> = vec![10, 11], unit "";
    }
}

/// The expansion step.
pub struct PcExpand;

/// What one of Tables 6-1…6-4 shows.
#[derive(Debug, Clone, Copy)]
pub struct ModeShapeTable {
    /// Index into [`CLUSTER_NAMES`].
    pub cluster: usize,
    /// Phase leads relative to θ (Tables 6-2, 6-4) rather than magnitude
    /// ratios (Tables 6-1, 6-3).
    pub phases: bool,
    caption: &'static str,
}

/// Tables 6-1…6-4, in order.
pub const MODE_SHAPE_TABLES: [ModeShapeTable; 4] = [
    ModeShapeTable {
        cluster: SHORT_PERIOD,
        phases: false,
        caption: "Magnitudes of state fluctuations relative to θ for short period modes",
    },
    ModeShapeTable {
        cluster: SHORT_PERIOD,
        phases: true,
        caption: "Phase lead of states relative to θ for short period modes",
    },
    ModeShapeTable {
        cluster: PHUGOID,
        phases: false,
        caption: "Magnitudes of state fluctuations relative to θ for phugoid modes",
    },
    ModeShapeTable {
        cluster: PHUGOID,
        phases: true,
        caption: "Phase lead of states relative to θ for phugoid modes",
    },
];

/// The tables of one expansion.
pub struct ConventionIds {
    /// Tables 6-1…6-4, in the order of [`MODE_SHAPE_TABLES`] (their columns
    /// are the modes of the expansion).
    pub mode_shapes: [TableId; 4],
    /// Table 6-5: the θ coefficients of selected phugoid modes (a column per
    /// mode).
    pub theta_phases: TableId,
    /// Every expanded mode: number, cluster, eigenvalue, effective intensity.
    pub modes: TableId<ModeRow>,
}

impl ConventionIds {
    /// The table of `cluster` with phases or magnitudes.
    pub fn mode_shape(&self, cluster: usize, phases: bool) -> TableId {
        let i = MODE_SHAPE_TABLES
            .iter()
            .position(|t| t.cluster == cluster && t.phases == phases)
            .expect("Tables 6-1…6-4 cover magnitudes and phases of both clusters");
        self.mode_shapes[i]
    }
}

/// The standard expansion's tables.
pub const STANDARD: ConventionIds = ConventionIds {
    mode_shapes: [
        TableId::new("table_6_1"),
        TableId::new("table_6_2"),
        TableId::new("table_6_3"),
        TableId::new("table_6_4"),
    ],
    theta_phases: TableId::new("table_6_5"),
    modes: TableId::new("ch6_pc_modes"),
};

/// The as-published variant's tables.
pub const AS_PUBLISHED: ConventionIds = ConventionIds {
    mode_shapes: [
        TableId::new("ch6_table_6_1_as_published"),
        TableId::new("ch6_table_6_2_as_published"),
        TableId::new("ch6_table_6_3_as_published"),
        TableId::new("ch6_table_6_4_as_published"),
    ],
    theta_phases: TableId::new("ch6_table_6_5_as_published"),
    modes: TableId::new("ch6_pc_modes_as_published"),
};

/// The clean-shift reading's tables (nothing fitted), written beside the
/// as-published variant.
pub const CLEAN_SHIFT: ConventionIds = ConventionIds {
    mode_shapes: [
        TableId::new("ch6_table_6_1_clean_shift"),
        TableId::new("ch6_table_6_2_clean_shift"),
        TableId::new("ch6_table_6_3_clean_shift"),
        TableId::new("ch6_table_6_4_clean_shift"),
    ],
    theta_phases: TableId::new("ch6_table_6_5_clean_shift"),
    modes: TableId::new("ch6_pc_modes_clean_shift"),
};

/// The input slot that takes the Eq 6-40 model.
pub const MODEL_INPUT: &str = "model";

/// The model, the settings and the expanded systems, for the downstream steps.
pub const EXPANSION: ValueId<PcExpansion> = ValueId::new("expansion");
/// Fig 6-13: the expanded eigenvalues over the parametric loci.
pub const FIG_6_13: FigureId = FigureId::new("fig_6_13");
/// Fig 6-13's twin from the as-published expansion (its own file: the two
/// expansions disagree, and one figure shows one result).
pub const FIG_6_13_AS_PUBLISHED: FigureId = FigureId::new("ch6_fig_6_13_as_published");

/// The settings that define the expansions, from the parameters.
fn settings(p: &PcExpandParams) -> ExpansionSettings {
    ExpansionSettings {
        family: p.family,
        normalization: p.normalization,
        order: p.order,
        intensity_mean_pct: p.intensity_mean_pct,
        intensity_std_pct: p.intensity_std_pct,
        as_published: p.as_published,
        best_fit_mean_pct: p.best_fit_mean_pct,
        best_fit_std_pct: p.best_fit_std_pct,
    }
}

impl Step for PcExpand {
    type Params = PcExpandParams;
    const KIND: &'static str = "pc_expand";
    const VERSION: u32 = 3;
    const SUMMARY: &'static str =
        "PC expansion of Eq 6-40 (Sec 6.5.2-6.5.3): modes, Tables 6-1…6-5, Fig 6-13, standard and as-published";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            MODEL_INPUT,
            "Eq 6-40: the model linear in the intensity deviation Ĩ (states u, w, q, theta)",
        )]
    }

    fn outputs(p: &PcExpandParams) -> Vec<OutputSpec> {
        let mut out = vec![EXPANSION
            .output("the model, the settings and the standard and as-published expanded systems")];
        out.extend(convention_outputs(&STANDARD, "standard expansion"));
        if settings(p).as_published_convention().is_some() {
            out.extend(convention_outputs(&AS_PUBLISHED, "as-published variant"));
        }
        if wants_clean_shift(p) {
            out.extend(convention_outputs(&CLEAN_SHIFT, "clean-shift reading"));
        }
        out.push(
            FIG_6_13
                .output("expanded eigenvalues over the parametric loci, short period and phugoid"),
        );
        if settings(p).as_published_convention().is_some() {
            out.push(FIG_6_13_AS_PUBLISHED.output(
                "Fig 6-13 from the as-published expansion, for comparison with the dissertation's",
            ));
        }
        out
    }

    fn run(p: &PcExpandParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let model: ModelArtifact = inputs
            .value(MODEL_INPUT)
            .context("input `model`: expected the Eq 6-40 model artifact")?;
        let expansion = expand_model(p, model)?;
        let mut out = Outputs::new();
        let mut clustered = Vec::new();
        for (conv, ids) in expansion.conventions().zip([&STANDARD, &AS_PUBLISHED]) {
            let clusters = longitudinal_clusters(&expansion.model, &conv.system)?;
            publish_tables(&mut out, ids, (&expansion, conv), &clusters, p)?;
            clustered.push((conv, clusters));
        }
        if wants_clean_shift(p) {
            let conv = expand(
                p,
                &expansion.settings,
                &expansion.model,
                Convention::CleanShift,
            )?;
            let clusters = longitudinal_clusters(&expansion.model, &conv.system)?;
            publish_tables(&mut out, &CLEAN_SHIFT, (&expansion, &conv), &clusters, p)?;
        }
        for (k, id) in [FIG_6_13, FIG_6_13_AS_PUBLISHED].into_iter().enumerate() {
            if let Some(one) = clustered.get(k) {
                let centres = &clustered[0].1;
                out.figure(id, eigenvalue_figure(&expansion, centres, one, p)?);
            }
        }
        out.value(EXPANSION, &expansion)?;
        Ok(out)
    }
}

/// Whether the clean-shift tables are written beside the as-published ones.
fn wants_clean_shift(p: &PcExpandParams) -> bool {
    p.clean_shift && settings(p).as_published_convention() != Some(Convention::CleanShift)
}

/// The tables `ids` of one expansion (`which`, for their descriptions).
fn convention_outputs(ids: &ConventionIds, which: &str) -> Vec<OutputSpec> {
    let mut out: Vec<OutputSpec> = ids
        .mode_shapes
        .iter()
        .zip(MODE_SHAPE_TABLES)
        .map(|(id, table)| id.output(format!("{} ({which})", table.caption)))
        .collect();
    out.push(ids.theta_phases.output(format!(
        "phases of the θ coefficients of selected phugoid modes ({which})"
    )));
    out.push(ids.modes.output(format!(
        "every expanded mode: number, cluster, eigenvalue, effective intensity ({which})"
    )));
    out
}

/// The standard expansion of `model` and the as-published variant the
/// parameters ask for.
fn expand_model(p: &PcExpandParams, model: ModelArtifact) -> anyhow::Result<PcExpansion> {
    longitudinal_indices(&model)?;
    let settings = settings(p);
    let standard = expand(p, &settings, &model, Convention::Standard)?;
    let as_published = settings
        .as_published_convention()
        .map(|c| expand(p, &settings, &model, c))
        .transpose()?;
    Ok(PcExpansion {
        model,
        settings,
        u0_m_s: p.u0_m_s,
        standard,
        as_published,
    })
}

/// The expansion of `model` in `convention` at the parameters' order, basis
/// scaling and spread.
fn expand(
    p: &PcExpandParams,
    settings: &ExpansionSettings,
    model: &ModelArtifact,
    convention: Convention,
) -> anyhow::Result<ConventionExpansion> {
    settings.expansion(
        &model.model,
        convention,
        p.intensity_std_pct,
        p.order,
        p.normalization,
    )
}

/// Tables 6-1…6-5 and the mode list (`ids`) of one expansion.
fn publish_tables(
    out: &mut Outputs,
    ids: &ConventionIds,
    (expansion, conv): (&PcExpansion, &ConventionExpansion),
    clusters: &ModalClusters,
    p: &PcExpandParams,
) -> anyhow::Result<()> {
    let notes = table_notes(expansion, conv);
    for (id, table) in ids.mode_shapes.iter().zip(MODE_SHAPE_TABLES) {
        out.table(
            id,
            mode_shape_table(expansion, conv, clusters, table, &notes)?,
        );
    }
    out.table(
        ids.theta_phases,
        theta_phase_table(expansion, conv, clusters, &p.table_6_5_modes, &notes)?,
    );
    out.table(
        ids.modes,
        modes_table(ids.modes, expansion, conv, clusters, &notes),
    );
    Ok(())
}

/// Notes of the tables of one convention: the expansion and how it relates
/// to the publication.
fn table_notes(expansion: &PcExpansion, conv: &ConventionExpansion) -> Vec<String> {
    let mut notes = expansion_notes(expansion, conv);
    notes.push(match conv.convention {
        Convention::Standard => "The mathematically standard expansion. The dissertation's \
            expanded-system columns are not reproduced by it; the as-published variant \
            (ch6_*_as_published) approximates them."
            .to_owned(),
        Convention::BestFit => {
            "As-published variant: an expansion centred near 7 % with σ ≈ 0.7 %, which \
            approximates the dissertation's expanded-system columns; no standard (separable) \
            expansion reproduces them exactly."
                .to_owned()
        }
        Convention::CleanShift => {
            "Clean-shift reading, nothing fitted: the stated mean 3.5 % taken \
            as the mean of the deviation Ĩ (3.5 % counted twice) and the physicists' weight \
            e^(−x²) read as the pdf (σ/√2). The report sets it beside the dissertation's \
            expanded-system columns; no standard (separable) expansion reproduces them exactly."
                .to_owned()
        }
    });
    notes
}

/// Magnitude ratios and phase leads of u, α = w/U0 and q relative to θ from
/// the components (u, w, q, θ) of a mode.
pub(crate) fn shape(components: [Complex; 4], u0_m_s: f64) -> [(f64, f64); 3] {
    let [u, w, q, theta] = components;
    [
        ratio_magnitude_phase(u, theta),
        ratio_magnitude_phase(w / u0_m_s, theta),
        ratio_magnitude_phase(q, theta),
    ]
}

/// Tables 6-1…6-4: the parameterized mode at Ĩ = 0 and the 0th-order
/// coefficients of every expanded mode of one cluster.
fn mode_shape_table(
    expansion: &PcExpansion,
    conv: &ConventionExpansion,
    clusters: &ModalClusters,
    table: ModeShapeTable,
    notes: &[String],
) -> anyhow::Result<Table> {
    let ModeShapeTable {
        cluster,
        phases,
        caption,
    } = table;
    let idx = longitudinal_indices(&expansion.model)?;
    let terms = conv.system.n_terms();
    let suffix = if phases { "_deg" } else { "" };
    let modes: Vec<_> = clusters.in_cluster(cluster).collect();
    let name = CLUSTER_NAMES[cluster];
    let mut columns = vec!["state".to_owned(), format!("parameterized_{name}{suffix}")];
    columns.extend(
        modes
            .iter()
            .map(|m| format!("expanded_mode_{}{suffix}", m.number)),
    );
    let column_refs: Vec<&str> = columns.iter().map(String::as_str).collect();
    let physical = &clusters.physical[cluster].vector;
    let mut shapes = vec![shape(idx.map(|i| physical[i]), expansion.u0_m_s)];
    shapes.extend(
        modes
            .iter()
            .map(|m| shape(idx.map(|i| m.component(terms, i, 0)), expansion.u0_m_s)),
    );
    // One column per mode of the cluster: the columns depend on the expansion.
    let mut t = Table::new(format!("{caption} — {}", conv.label), &column_refs)
        .with_all_precision(Precision::Significant(4))
        .with_precision("state", Precision::Plain);
    for (row, state) in ["u", "alpha", "q"].iter().enumerate() {
        let mut cells: Vec<Cell> = vec![(*state).into()];
        cells.extend(
            shapes
                .iter()
                .map(|s| Cell::from(if phases { s[row].1 } else { s[row].0 })),
        );
        t.push(cells);
    }
    let t = t.note(format!(
        "Parameterized: the {} eigenvector of the model at I = {} % (Ĩ = 0). Expanded: the \
         0th-order coefficients u_0, α_0 = w_0/U0, q_0 relative to θ_0 (U0 = {} m/s), in the \
         model's units (m/s per rad, rad per rad, rad/s per rad){}.",
        name.replace('_', " "),
        expansion.model.model.parameter_reference,
        expansion.u0_m_s,
        if phases {
            "; phase lead in degrees wrapped to [−90°, 270°)"
        } else {
            ""
        }
    ));
    Ok(with_notes(t, notes))
}

/// Table 6-5: phases (and magnitudes) of θ_k relative to θ_0 for the listed
/// modes.
fn theta_phase_table(
    expansion: &PcExpansion,
    conv: &ConventionExpansion,
    clusters: &ModalClusters,
    numbers: &[usize],
    notes: &[String],
) -> anyhow::Result<Table> {
    let [.., theta] = longitudinal_indices(&expansion.model)?;
    let terms = conv.system.n_terms();
    let modes = numbers
        .iter()
        .map(|&n| clusters.mode(n).context("table_6_5_modes"))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let mut columns = vec!["state".to_owned()];
    columns.extend(modes.iter().map(|m| format!("mode_{}_deg", m.number)));
    columns.extend(
        modes
            .iter()
            .map(|m| format!("mode_{}_relative_magnitude", m.number)),
    );
    let column_refs: Vec<&str> = columns.iter().map(String::as_str).collect();
    // Two columns per listed mode: the columns depend on the parameters.
    let mut t = Table::new(
        format!("Phase lag of states of expanded system — {}", conv.label),
        &column_refs,
    )
    .with_all_precision(Precision::Significant(4))
    .with_precision("state", Precision::Plain);
    for m in &modes {
        t = t.with_precision(&format!("mode_{}_deg", m.number), Precision::Decimals(1));
    }
    for k in 0..terms {
        let ratios: Vec<(f64, f64)> = modes
            .iter()
            .map(|m| {
                ratio_magnitude_phase(m.component(terms, theta, k), m.component(terms, theta, 0))
            })
            .collect();
        let mut cells: Vec<Cell> = vec![format!("theta_{k}").into()];
        cells.extend(ratios.iter().map(|r| Cell::from(r.1)));
        cells.extend(ratios.iter().map(|r| Cell::from(r.0)));
        t.push(cells);
    }
    let t = t.note(format!(
        "θ_k relative to θ_0 (phase in degrees wrapped to [−90°, 270°); magnitudes depend on the \
         basis scaling, here {:?}). For any standard expansion of a model linear in Ĩ, \
         θ_k/θ_0 = φ_k(x)/⟨φ_k²⟩ at the mode's Gauss node x is real, so every phase is 0° or 180° \
         up to round-off.",
        conv.system.basis.normalization()
    ));
    Ok(with_notes(t, notes))
}

/// The dissertation's axes of Fig 6-13: short period, phugoid (x, y).
const FIG_6_13_AXES: [([f64; 2], [f64; 2]); 2] =
    [([-6.0, 2.0], [-15.0, 15.0]), ([-1.5, 1.5], [-1.0, 1.0])];

/// Fig 6-13: the expanded eigenvalues (both conjugates) of one convention
/// over the parametric loci (traced from the standard expansion's cluster
/// centres, `standard`), short period left, phugoid right.
fn eigenvalue_figure(
    expansion: &PcExpansion,
    standard: &ModalClusters,
    (conv, clusters): &(&ConventionExpansion, ModalClusters),
    p: &PcExpandParams,
) -> anyhow::Result<Figure> {
    let model = &expansion.model.model;
    let (lo, hi) = (p.locus_intensity_min_pct, p.locus_intensity_max_pct);
    anyhow::ensure!(
        lo.is_finite() && hi.is_finite() && lo < hi,
        "locus_intensity_min_pct {lo} and locus_intensity_max_pct {hi}: expected min < max"
    );
    let centres: Vec<Complex> = standard.physical.iter().map(|m| m.eigenvalue).collect();
    let loci = parametric_loci(model, &centres, lo, hi)?;
    let panels = loci
        .iter()
        .zip(&centres)
        .enumerate()
        .map(|(c, (upper, centre))| {
            // Markers first, so the loci stay visible on top of them.
            let mut series = vec![cluster_eigenvalue_markers(
                clusters,
                c,
                format!("expanded, {}", conv.convention.short_label()),
                0,
            )];
            series.extend(locus_series(
                upper,
                *centre,
                lo,
                hi,
                model.parameter_reference,
            ));
            eigenvalue_panel(
                if c == 0 {
                    "Short period modes"
                } else {
                    "Phugoid modes"
                },
                FIG_6_13_AXES[c],
                // One legend serves both panels (same series, same colours): in
                // the dissertation's phugoid axes any legend box would cover a
                // branch.
                if c == 0 {
                    Legend::LowerRight
                } else {
                    Legend::Hidden
                },
                series,
            )
        })
        .collect();
    Ok(Figure::grid(
        format!(
            "Eigenvalues of PC expanded system over the parametric loci (short period left, \
             phugoid right): {} expansion, described in the report",
            conv.convention.short_label()
        ),
        2,
        panels,
    )
    .with_footnote(expansion.provenance()))
}

/// Per mode cluster, the parametric eigenvalue with Im λ ≥ 0 nearest to the
/// cluster's centre (its mode at Ĩ = 0), for I from `lo` to `hi` %.
fn parametric_loci(
    model: &ParametricStateSpace,
    centres: &[Complex],
    lo: f64,
    hi: f64,
) -> anyhow::Result<Vec<Vec<Complex>>> {
    let reference = model.parameter_reference;
    let mut loci: Vec<Vec<Complex>> = vec![Vec::new(); centres.len()];
    let samples = 201;
    for s in 0..samples {
        let intensity = lo + (hi - lo) * s as f64 / (samples - 1) as f64;
        let modes = eigen(&model.a_at(intensity - reference))
            .map_err(|e| anyhow::anyhow!("parametric eigenvalues at I = {intensity} %: {e}"))?;
        for (locus, centre) in loci.iter_mut().zip(centres) {
            let nearest = modes
                .iter()
                .map(|m| m.eigenvalue)
                .filter(|l| l.im >= 0.0)
                .min_by(|a, b| (a - centre).norm().total_cmp(&(b - centre).norm()));
            locus.extend(nearest);
        }
    }
    Ok(loci)
}

/// A parametric locus over I = `lo`…`hi` % (the upper branch, a break, then
/// its conjugate; dotted) and the mode at the reference intensity (squares).
fn locus_series(
    upper: &[Complex],
    centre: Complex,
    lo: f64,
    hi: f64,
    reference: f64,
) -> Vec<Series> {
    let mut xs: Vec<f64> = upper.iter().map(|l| l.re).collect();
    let mut ys: Vec<f64> = upper.iter().map(|l| l.im).collect();
    xs.push(f64::NAN);
    ys.push(f64::NAN);
    xs.extend(upper.iter().map(|l| l.re));
    ys.extend(upper.iter().map(|l| -l.im));
    vec![
        Series::line(format!("parametric, I = {lo}…{hi} %"), &xs, &ys)
            .color(6)
            .dotted(),
        Series::markers(
            format!("parametric, I = {reference} %"),
            &[centre.re, centre.re],
            &[centre.im, -centre.im],
            Marker::Square,
        )
        .color(6),
    ]
}
