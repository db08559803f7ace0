//! Figures as data, rendered to PNG and SVG by one drawing function.
//!
//! A step describes *what* to plot as a [`Figure`] (panels, axes, series); this
//! module decides *how*, so every figure of the project shares one publication
//! style. The font (DejaVu Sans, bundled under `fonts/`) is compiled in, so text
//! renders identically on a headless machine without system fonts, and the same
//! figure always renders to the same bytes.

mod render;
mod style;

pub use render::{render_png, render_svg, RenderError};

use serde::{Deserialize, Serialize};

/// A figure: a grid of panels plus a caption (used by the report) and an
/// optional footnote drawn under the panels (e.g. "reconstructed data").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Figure {
    pub caption: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub footnote: Option<String>,
    /// Panels per row; panels fill the grid row by row.
    pub columns: usize,
    pub width_px: u32,
    pub height_px: u32,
    pub panels: Vec<Panel>,
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Panel {
    pub title: String,
    pub x: Axis,
    pub y: Axis,
    pub series: Vec<Series>,
    pub legend: Legend,
}

/// An axis: label (with unit) and optional fixed range; automatic ranges pad
/// the data extent by 5 %.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    pub label: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range: Option<[f64; 2]>,
    #[serde(default)]
    pub scale: Scale,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scale {
    #[default]
    Linear,
    Log10,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Legend {
    #[default]
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
    Hidden,
}

/// A data series. `color` indexes the shared palette (None: next in order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Series {
    pub label: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color: Option<usize>,
    #[serde(default)]
    pub dash: Dash,
    pub kind: SeriesKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dash {
    #[default]
    Solid,
    Dashed,
    Dotted,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Marker {
    Circle,
    Cross,
    Triangle,
    Square,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeriesKind {
    /// A polyline through (x, y) points; non-finite points break the line.
    Line { points: Vec<[f64; 2]> },
    /// Unconnected markers.
    Markers {
        points: Vec<[f64; 2]>,
        marker: Marker,
    },
    /// A shaded region between two curves sampled at the same x.
    Band {
        x: Vec<f64>,
        lower: Vec<f64>,
        upper: Vec<f64>,
    },
    /// Points with vertical error bars: (x, y, y_low, y_high).
    ErrorBars { points: Vec<[f64; 4]> },
    /// An axis-aligned rectangle (no-fly zones, target boxes).
    Rect {
        x: [f64; 2],
        y: [f64; 2],
        filled: bool,
    },
    /// A scalar field on a grid (`z[i][j]` at `x[j]`, `y[i]`), drawn as coloured
    /// cells (viridis) — joint probability densities.
    Heatmap {
        x: Vec<f64>,
        y: Vec<f64>,
        z: Vec<Vec<f64>>,
    },
    /// A vertical reference line.
    VLine { x: f64 },
    /// A horizontal reference line.
    HLine { y: f64 },
}

impl Figure {
    /// A single-panel figure of the default size.
    pub fn single(caption: impl Into<String>, panel: Panel) -> Self {
        Self::grid(caption, 1, vec![panel])
    }

    /// A figure of `panels` laid out `columns` per row, sized for readability
    /// (480 × 360 px per panel).
    pub fn grid(caption: impl Into<String>, columns: usize, panels: Vec<Panel>) -> Self {
        let columns = columns.max(1);
        let rows = panels.len().div_ceil(columns).max(1);
        Self {
            caption: caption.into(),
            footnote: None,
            columns,
            width_px: 480 * columns as u32 + 40,
            height_px: 360 * rows as u32 + 68,
            panels,
        }
    }

    pub fn with_footnote(mut self, footnote: impl Into<String>) -> Self {
        self.footnote = Some(footnote.into());
        self
    }
}

impl Panel {
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Self {
            title: title.into(),
            x: Axis::new(x_label),
            y: Axis::new(y_label),
            series: Vec::new(),
            legend: Legend::default(),
        }
    }

    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x.range = Some([lo, hi]);
        self
    }

    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y.range = Some([lo, hi]);
        self
    }

    pub fn x_log(mut self) -> Self {
        self.x.scale = Scale::Log10;
        self
    }

    pub fn y_log(mut self) -> Self {
        self.y.scale = Scale::Log10;
        self
    }

    pub fn legend(mut self, legend: Legend) -> Self {
        self.legend = legend;
        self
    }

    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    pub fn push(&mut self, series: Series) {
        self.series.push(series);
    }
}

impl Axis {
    pub fn new(label: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            range: None,
            scale: Scale::Linear,
        }
    }
}

impl Series {
    pub fn new(label: impl Into<String>, kind: SeriesKind) -> Self {
        Self {
            label: label.into(),
            color: None,
            dash: Dash::Solid,
            kind,
        }
    }

    /// A line through `(x[i], y[i])`.
    pub fn line(label: impl Into<String>, x: &[f64], y: &[f64]) -> Self {
        Self::new(
            label,
            SeriesKind::Line {
                points: zip_points(x, y),
            },
        )
    }

    /// Markers at `(x[i], y[i])`.
    pub fn markers(label: impl Into<String>, x: &[f64], y: &[f64], marker: Marker) -> Self {
        Self::new(
            label,
            SeriesKind::Markers {
                points: zip_points(x, y),
                marker,
            },
        )
    }

    /// A shaded band between `lower` and `upper` at `x`.
    pub fn band(label: impl Into<String>, x: &[f64], lower: &[f64], upper: &[f64]) -> Self {
        Self::new(
            label,
            SeriesKind::Band {
                x: x.to_vec(),
                lower: lower.to_vec(),
                upper: upper.to_vec(),
            },
        )
    }

    pub fn color(mut self, index: usize) -> Self {
        self.color = Some(index);
        self
    }

    pub fn dashed(mut self) -> Self {
        self.dash = Dash::Dashed;
        self
    }

    pub fn dotted(mut self) -> Self {
        self.dash = Dash::Dotted;
        self
    }
}

fn zip_points(x: &[f64], y: &[f64]) -> Vec<[f64; 2]> {
    assert_eq!(x.len(), y.len(), "series x and y lengths differ");
    x.iter().zip(y).map(|(&a, &b)| [a, b]).collect()
}
