//! The `expansion` artifact of `pc_expand` and what defines it: the settings,
//! the standard and as-published intensity conventions (Sec 6.5.7), the Eq 6-41
//! initial state of the examples, and how every σ computed from it is stated.

use crate::channels::{channels, Channel};
use anyhow::Context;
use mavpc_aero::models::ModelArtifact;
use mavpc_engine::{InputSpec, Inputs};
use mavpc_numerics::linsys::ParametricStateSpace;
use mavpc_numerics::polychaos::{
    expand, Basis, ExpandedSystem, Family, Normalization, RandomParameter,
};
use serde::{Deserialize, Serialize};

/// Eq 6-41: u = 2 m/s, w = 1 m/s, q = −0.2 rad/s, θ = 0.1 rad, known exactly
/// (all higher-order coefficients zero).
pub const EQ_6_41_INITIAL_STATE: [f64; 4] = [2.0, 1.0, -0.2, 0.1];

/// How every σ of these steps is computed (stated in table and figure notes).
pub const VARIANCE_NOTE: &str = "σ from Var = Σ_{k≥1} c_k²⟨φ_k²⟩ (Eq 5-26 corrected for the basis \
    norms: Eq 5-26 as printed, Σ c_k², holds only for an orthonormal basis); bounds are mean ± 3σ.";

/// Which "as-published" reading of the expansion is written beside the
/// standard one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AsPublishedVariant {
    /// No as-published variant.
    None,
    /// The least-squares fit of the expansion centre and spread to the 72
    /// numbers of Tables 6-1…6-4.
    BestFit,
    /// The clean reading: 3.5 % counted twice (Ĩ centred at 3.5) and the
    /// physicists' weight e^{−x²} used as the pdf (spread σ/√2).
    CleanShift,
}

/// The convention of one expansion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Convention {
    /// I ~ (mean, σ) as stated in Section 6.5.7: Ĩ = (mean − 3.5) + (σ/σ_ξ)·(ξ − E ξ).
    Standard,
    BestFit,
    CleanShift,
}

impl Convention {
    /// Identifier for table cells and column names.
    pub fn id(&self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::BestFit => "as_published_best_fit",
            Self::CleanShift => "as_published_clean_shift",
        }
    }

    /// Short name for legends and captions.
    pub fn short_label(&self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::BestFit => "as published (best fit)",
            Self::CleanShift => "as published (clean shift)",
        }
    }
}

/// Caption-sized statement of how σ is computed.
pub const SIGMA_SHORT: &str = "σ² = Σ_{k≥1} c_k²⟨φ_k²⟩";

/// The settings that define the expansions, as `pc_expand` received them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExpansionSettings {
    pub family: Family,
    pub normalization: Normalization,
    pub order: usize,
    pub intensity_mean_pct: f64,
    pub intensity_std_pct: f64,
    pub as_published: AsPublishedVariant,
    /// Mean and σ of Ĩ for the best-fit variant.
    pub best_fit_mean_pct: f64,
    pub best_fit_std_pct: f64,
}

/// One expansion of the model: its convention, a label for captions, the
/// intensity distribution it implies and the expanded system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConventionExpansion {
    pub convention: Convention,
    pub label: String,
    /// Mean and σ of the absolute intensity I the expansion represents.
    pub intensity_mean_pct: f64,
    pub intensity_std_pct: f64,
    pub system: ExpandedSystem,
}

/// The `expansion` artifact of `pc_expand`: the model it expanded (with its
/// provenance), the settings, the standard expansion and the as-published
/// variant, and the trim speed for α = w/U0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PcExpansion {
    pub model: ModelArtifact,
    pub settings: ExpansionSettings,
    pub u0_m_s: f64,
    pub standard: ConventionExpansion,
    pub as_published: Option<ConventionExpansion>,
}

impl ExpansionSettings {
    /// The random parameter Ĩ = c + s·ξ of `convention` for a model whose
    /// parameter is the deviation from `reference` (3.5 % for Eq 6-40), with
    /// spread `std_pct` for the standard and clean-shift conventions.
    pub fn parameter(
        &self,
        convention: Convention,
        reference_pct: f64,
        std_pct: f64,
    ) -> anyhow::Result<RandomParameter> {
        let (mean, std) = match convention {
            Convention::Standard => (self.intensity_mean_pct - reference_pct, std_pct),
            Convention::BestFit => (self.best_fit_mean_pct, self.best_fit_std_pct),
            // The mean intensity taken as the mean of the deviation itself.
            Convention::CleanShift => (self.intensity_mean_pct, std_pct / 2f64.sqrt()),
        };
        RandomParameter::from_mean_std(self.family, mean, std)
            .with_context(|| format!("{convention:?} expansion parameter"))
    }

    /// Expands `model` in `convention` at `order` and `normalization`.
    pub fn expansion(
        &self,
        model: &ParametricStateSpace,
        convention: Convention,
        std_pct: f64,
        order: usize,
        normalization: Normalization,
    ) -> anyhow::Result<ConventionExpansion> {
        let reference = model.parameter_reference;
        let parameter = self.parameter(convention, reference, std_pct)?;
        let basis = Basis::new(self.family, order, normalization)
            .with_context(|| format!("{} basis of order {order}", self.family.name()))?;
        let system = expand(model, &basis, &parameter)
            .with_context(|| format!("expanding {} ({convention:?})", model.parameter.name))?;
        let mean = reference + parameter.mean(self.family);
        let std = parameter.std_dev(self.family);
        let label = match convention {
            Convention::Standard => format!(
                "standard: I ~ {}({mean} %, σ = {std} %)",
                germ_name(self.family)
            ),
            Convention::BestFit => format!(
                "as published, best fit: Ĩ centred at {} % (I at {mean:.4} %) with σ = {std} % \
                 (calibrated against Tables 6-1…6-4, not derived)",
                parameter.mean(self.family)
            ),
            Convention::CleanShift => format!(
                "as published, clean reading: Ĩ centred at {} % (3.5 % counted twice, I at \
                 {mean} %) with σ = {std:.4} % (physicists' weight e^(−x²) taken as the pdf)",
                parameter.mean(self.family)
            ),
        };
        Ok(ConventionExpansion {
            convention,
            label,
            intensity_mean_pct: mean,
            intensity_std_pct: std,
            system,
        })
    }

    /// The as-published convention, if one is requested.
    pub fn as_published_convention(&self) -> Option<Convention> {
        match self.as_published {
            AsPublishedVariant::None => None,
            AsPublishedVariant::BestFit => Some(Convention::BestFit),
            AsPublishedVariant::CleanShift => Some(Convention::CleanShift),
        }
    }
}

fn germ_name(family: Family) -> &'static str {
    match family {
        Family::Hermite => "N",
        Family::Legendre => "Uniform",
        Family::Laguerre { .. } => "Gamma",
        Family::Jacobi { .. } => "Beta",
    }
}

impl PcExpansion {
    /// The expansions to report: the standard one, then the variant.
    pub fn conventions(&self) -> impl Iterator<Item = &ConventionExpansion> {
        std::iter::once(&self.standard).chain(self.as_published.as_ref())
    }

    /// Notes every table and figure computed from this expansion carries.
    pub fn provenance(&self) -> String {
        format!("{} ({})", self.model.data_note, self.model.equation)
    }

    /// The output channels u, α, q, θ of the model.
    pub fn channels(&self) -> anyhow::Result<Vec<Channel>> {
        channels(&self.model, self.u0_m_s)
    }
}

/// The input slot of the steps downstream of `pc_expand` that takes its
/// `expansion` artifact.
pub const EXPANSION_INPUT: &str = "expansion";

/// The inputs of the steps downstream of `pc_expand`: its `expansion`.
pub fn expansion_inputs() -> Vec<InputSpec> {
    vec![InputSpec::artifact(
        EXPANSION_INPUT,
        "the `expansion` artifact of pc_expand",
    )]
}

/// The `expansion` input of the downstream steps.
pub fn expansion_input(inputs: &Inputs) -> anyhow::Result<PcExpansion> {
    inputs
        .value(EXPANSION_INPUT)
        .context("input `expansion`: expected the `expansion` artifact of a pc_expand step")
}
