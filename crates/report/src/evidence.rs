//! The evidence classes of the report's comparisons.

use serde::{Deserialize, Serialize};

/// What kind of evidence an agreement is: only independent evidence and
/// arithmetic on printed numbers reproduce anything; the other classes are
/// listed, and tallied apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Evidence {
    /// Computed from inputs that do not contain the compared number.
    Independent,
    /// Arithmetic on other printed numbers of the publication (Eq 4-10…4-14).
    PrintedArithmetic,
    /// Computed from inputs that were reconstructed from the very numbers
    /// compared (the Chapter 4 tunnel data): agreement shows consistency.
    ByConstruction,
    /// The compared number is one of our inputs, read back.
    InputEcho,
    /// Computed with a value calibrated on the compared numbers.
    Fitted,
}

impl Evidence {
    /// Every class, in the order the report tallies them.
    pub const ALL: [Evidence; 5] = [
        Evidence::Independent,
        Evidence::PrintedArithmetic,
        Evidence::ByConstruction,
        Evidence::InputEcho,
        Evidence::Fitted,
    ];

    /// The machine-readable name (`printed_arithmetic`).
    pub fn id(self) -> &'static str {
        match self {
            Evidence::Independent => "independent",
            Evidence::PrintedArithmetic => "printed_arithmetic",
            Evidence::ByConstruction => "by_construction",
            Evidence::InputEcho => "input_echo",
            Evidence::Fitted => "fitted",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Evidence::Independent => "independent",
            Evidence::PrintedArithmetic => "arithmetic on printed numbers",
            Evidence::ByConstruction => "consistent by construction",
            Evidence::InputEcho => "input echo",
            Evidence::Fitted => "fitted",
        }
    }

    /// What an agreement of this class shows.
    pub fn meaning(self) -> &'static str {
        match self {
            Evidence::Independent => "computed from inputs that do not contain the compared number: a reproduction",
            Evidence::PrintedArithmetic => "recomputed from other printed numbers of the publication: a check of its arithmetic",
            Evidence::ByConstruction => "computed from tunnel data reconstructed from the very statistics compared: shows that the analysis is implemented as described and the printed statistics are mutually consistent, not that an experiment was repeated",
            Evidence::InputEcho => "the printed number is one of our inputs, read back: checks the transcription only",
            Evidence::Fitted => "computed with a value calibrated on the compared numbers: agreement is not a reproduction",
        }
    }

    /// Whether agreement of this class counts in the report's headline.
    pub fn in_headline(self) -> bool {
        matches!(self, Evidence::Independent | Evidence::PrintedArithmetic)
    }
}
