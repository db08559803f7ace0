//! Step `pc_expand`: the Galerkin polynomial-chaos expansion of Eq 6-40 with
//! a random turbulence intensity (Sections 5.3, 6.5.2, 6.5.3), its modes
//! clustered into short-period and phugoid groups and numbered, the
//! expanded-system columns of Tables 6-1…6-4, Table 6-5, and Fig 6-13 — for
//! the standard expansion and for the labelled "as-published" variant.

use crate::channels::longitudinal_indices;
use crate::expansion::{
    AsPublishedVariant, Convention, ConventionExpansion, ExpansionSettings, PcExpansion,
};
use crate::figures::{cluster_eigenvalue_markers, covering_range, Coordinate};
use crate::modes::{
    expansion_notes, longitudinal_clusters, modes_table, ratio_magnitude_phase, CLUSTER_NAMES,
};
use anyhow::Context;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{InputSpec, Inputs, OutputSpec, Outputs, Step, StepContext};
use mavpc_numerics::linsys::{eigen, Complex};
use mavpc_numerics::polychaos::modes::ModalClusters;
use mavpc_numerics::polychaos::{Family, Normalization};
use mavpc_render::figures::{Figure, Legend, Marker, Panel, Series};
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

/// Tables 6-1…6-4: (id, cluster, phases?, caption).
const MODE_SHAPE_TABLES: [(&str, usize, bool, &str); 4] = [
    (
        "table_6_1",
        0,
        false,
        "Magnitudes of state fluctuations relative to θ for short period modes",
    ),
    (
        "table_6_2",
        0,
        true,
        "Phase lead of states relative to θ for short period modes",
    ),
    (
        "table_6_3",
        1,
        false,
        "Magnitudes of state fluctuations relative to θ for phugoid modes",
    ),
    (
        "table_6_4",
        1,
        true,
        "Phase lead of states relative to θ for phugoid modes",
    ),
];

/// Published id of a table for the standard expansion or the variant
/// (`table_6_1` / `ch6_table_6_1_as_published`; `pc_modes` becomes
/// `ch6_pc_modes` / `ch6_pc_modes_as_published`).
fn table_id(base: &str, variant: bool) -> String {
    let base = if base.starts_with("table_") {
        base.to_owned()
    } else {
        format!("ch6_{base}")
    };
    if variant {
        format!("{}_as_published", base.replace("table_", "ch6_table_"))
    } else {
        base
    }
}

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
    const VERSION: u32 = 2;
    const SUMMARY: &'static str =
        "PC expansion of Eq 6-40 (Sec 6.5.2-6.5.3): modes, Tables 6-1…6-5, Fig 6-13, standard and as-published";

    fn inputs() -> Vec<InputSpec> {
        vec![InputSpec::artifact(
            "model",
            "Eq 6-40: the model linear in the intensity deviation Ĩ (states u, w, q, theta)",
        )]
    }

    fn outputs(p: &PcExpandParams) -> Vec<OutputSpec> {
        let mut out = vec![OutputSpec::internal(
            "expansion",
            "the model, the settings and the standard and as-published expanded systems",
        )];
        let variants: &[bool] = if p.as_published == AsPublishedVariant::None {
            &[false]
        } else {
            &[false, true]
        };
        for &variant in variants {
            let which = if variant {
                "as-published variant"
            } else {
                "standard expansion"
            };
            for (id, _, _, caption) in MODE_SHAPE_TABLES {
                out.push(OutputSpec::table(
                    &table_id(id, variant),
                    format!("{caption} ({which})"),
                ));
            }
            out.push(OutputSpec::table(
                &table_id("table_6_5", variant),
                format!("phases of the θ coefficients of selected phugoid modes ({which})"),
            ));
            out.push(OutputSpec::table(
                &table_id("pc_modes", variant),
                format!("every expanded mode: number, cluster, eigenvalue, effective intensity ({which})"),
            ));
        }
        out.push(OutputSpec::figure(
            "fig_6_13",
            "expanded eigenvalues over the parametric loci, short period and phugoid",
        ));
        out
    }

    fn run(p: &PcExpandParams, inputs: &Inputs, _: &StepContext) -> anyhow::Result<Outputs> {
        let model: ModelArtifact = inputs
            .value("model")
            .context("input `model`: expected the Eq 6-40 model artifact")?;
        longitudinal_indices(&model)?;
        let settings = settings(p);
        let standard = settings.expansion(
            &model.model,
            Convention::Standard,
            p.intensity_std_pct,
            p.order,
            p.normalization,
        )?;
        let as_published = settings
            .as_published_convention()
            .map(|c| {
                settings.expansion(
                    &model.model,
                    c,
                    p.intensity_std_pct,
                    p.order,
                    p.normalization,
                )
            })
            .transpose()?;
        let expansion = PcExpansion {
            model,
            settings,
            u0_m_s: p.u0_m_s,
            standard,
            as_published,
        };

        let mut out = Outputs::new();
        let mut clustered = Vec::new();
        for (variant, conv) in expansion.conventions().enumerate() {
            let variant = variant == 1;
            let clusters = longitudinal_clusters(&expansion.model, &conv.system)?;
            let notes = table_notes(&expansion, conv);
            for (id, cluster, phases, caption) in MODE_SHAPE_TABLES {
                out.table(
                    &table_id(id, variant),
                    mode_shape_table(
                        &expansion, conv, &clusters, cluster, phases, caption, &notes,
                    )?,
                );
            }
            out.table(
                &table_id("table_6_5", variant),
                theta_phase_table(&expansion, conv, &clusters, &p.table_6_5_modes, &notes)?,
            );
            out.table(
                &table_id("pc_modes", variant),
                modes_table(&expansion, conv, &clusters, &notes),
            );
            clustered.push((conv, clusters));
        }
        out.figure("fig_6_13", eigenvalue_figure(&expansion, &clustered, p)?);
        out.value("expansion", &expansion)?;
        Ok(out)
    }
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
        _ => "As-published variant: an expansion centred near 7 % with σ ≈ 0.7 %, which \
            approximates the dissertation's expanded-system columns; no standard (separable) \
            expansion reproduces them exactly."
            .to_owned(),
    });
    notes
}

/// Magnitude ratios and phase leads of u, α = w/U0 and q relative to θ from
/// the components (u, w, q, θ) of a mode.
fn shape(components: [Complex; 4], u0_m_s: f64) -> [(f64, f64); 3] {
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
    cluster: usize,
    phases: bool,
    caption: &str,
    notes: &[String],
) -> anyhow::Result<Table> {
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
    let mut t = t.note(format!(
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
    for n in notes {
        t = t.note(n.clone());
    }
    Ok(t)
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
    let mut t = t.note(format!(
        "θ_k relative to θ_0 (phase in degrees wrapped to [−90°, 270°); magnitudes depend on the \
         basis scaling, here {:?}). For any standard expansion of a model linear in Ĩ, \
         θ_k/θ_0 = φ_k(x)/⟨φ_k²⟩ at the mode's Gauss node x is real, so every phase is 0° or 180° \
         up to round-off.",
        conv.system.basis.normalization()
    ));
    for n in notes {
        t = t.note(n.clone());
    }
    Ok(t)
}

/// Fig 6-13: expanded eigenvalues (both conjugates) over the parametric
/// loci, short period left, phugoid right.
fn eigenvalue_figure(
    expansion: &PcExpansion,
    clustered: &[(&ConventionExpansion, ModalClusters)],
    p: &PcExpandParams,
) -> anyhow::Result<Figure> {
    let model = &expansion.model.model;
    let reference = model.parameter_reference;
    let (lo, hi) = (p.locus_intensity_min_pct, p.locus_intensity_max_pct);
    anyhow::ensure!(
        lo.is_finite() && hi.is_finite() && lo < hi,
        "locus_intensity_min_pct {lo} and locus_intensity_max_pct {hi}: expected min < max"
    );
    let centres: Vec<Complex> = clustered[0]
        .1
        .physical
        .iter()
        .map(|m| m.eigenvalue)
        .collect();
    // Per cluster, the branch with Im λ ≥ 0 nearest to the cluster centre.
    let mut loci: Vec<Vec<Complex>> = vec![Vec::new(); centres.len()];
    let samples = 201;
    for s in 0..samples {
        let intensity = lo + (hi - lo) * s as f64 / (samples - 1) as f64;
        let modes = eigen(&model.a_at(intensity - reference))
            .map_err(|e| anyhow::anyhow!("parametric eigenvalues at I = {intensity} %: {e}"))?;
        for (c, centre) in centres.iter().enumerate() {
            let nearest = modes
                .iter()
                .map(|m| m.eigenvalue)
                .filter(|l| l.im >= 0.0)
                .min_by(|a, b| (a - centre).norm().total_cmp(&(b - centre).norm()));
            loci[c].extend(nearest);
        }
    }
    let published = [([-6.0, 2.0], [-15.0, 15.0]), ([-1.5, 1.5], [-1.0, 1.0])];
    let mut panels = Vec::new();
    for (c, upper) in loci.iter().enumerate() {
        // Upper branch, a break, then its conjugate.
        let mut xs: Vec<f64> = upper.iter().map(|l| l.re).collect();
        let mut ys: Vec<f64> = upper.iter().map(|l| l.im).collect();
        xs.push(f64::NAN);
        ys.push(f64::NAN);
        xs.extend(upper.iter().map(|l| l.re));
        ys.extend(upper.iter().map(|l| -l.im));
        let mut series = vec![
            Series::line(format!("parametric, I = {lo}…{hi} %"), &xs, &ys)
                .color(6)
                .dotted(),
            Series::markers(
                format!("parametric, I = {reference} %"),
                &[centres[c].re, centres[c].re],
                &[centres[c].im, -centres[c].im],
                Marker::Square,
            )
            .color(6),
        ];
        for (k, (conv, clusters)) in clustered.iter().enumerate() {
            series.push(cluster_eigenvalue_markers(
                clusters,
                c,
                format!("expanded, {}", conv.convention.short_label()),
                k,
            ));
        }
        let (px, py) = published[c];
        let x_range = covering_range(px, &series, Coordinate::X);
        let y_range = covering_range(py, &series, Coordinate::Y);
        let mut panel = Panel::new(
            if c == 0 {
                "Short period modes"
            } else {
                "Phugoid modes"
            },
            "Real Axis",
            "Imaginary Axis",
        )
        .x_range(x_range[0], x_range[1])
        .y_range(y_range[0], y_range[1])
        // One legend serves both panels (same series, same colours): in the
        // dissertation's phugoid axes any legend box would cover a branch.
        .legend(if c == 0 {
            Legend::LowerRight
        } else {
            Legend::Hidden
        });
        for s in series {
            panel.push(s);
        }
        panels.push(panel);
    }
    let names: Vec<&str> = clustered
        .iter()
        .map(|(c, _)| c.convention.short_label())
        .collect();
    Ok(Figure::grid(
        format!(
            "Eigenvalues of PC expanded system over the parametric loci (short period left, \
             phugoid right): {}; expansions described in ch6_pc_modes*",
            names.join(" and ")
        ),
        2,
        panels,
    )
    .with_footnote(expansion.provenance()))
}
