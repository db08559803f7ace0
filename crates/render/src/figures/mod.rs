//! Figures as data, rendered to PNG and SVG by one drawing function.
//!
//! A step describes *what* to plot as a [`Figure`] (panels, axes, series); this
//! module decides *how*, so every figure of the project shares one publication
//! style. The font (DejaVu Sans, bundled under `fonts/`) is compiled in, so text
//! renders identically on a headless machine without system fonts, and the same
//! figure always renders to the same bytes.

pub mod check;
pub mod layout;
mod render;
mod style;
pub mod text;

pub use check::{check, Finding, Rule};
pub use render::{render_png, render_svg, RenderError};
pub use text::format_number;

use serde::{Deserialize, Serialize};

/// A figure: a grid of panels plus a caption (used by the report) and an
/// optional footnote drawn under the panels (e.g. "reconstructed data").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Figure {
    pub caption: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub footnote: Option<String>,
    /// One line on how the figure compares with the publication's (for the
    /// contact sheet, `paper_figures/README.md`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comparison: Option<String>,
    /// Panels per row; panels fill the grid row by row.
    pub columns: usize,
    pub width_px: u32,
    pub height_px: u32,
    pub panels: Vec<Panel>,
    /// What the caption implies the figure shows; the checker compares.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spec: Option<FigureSpec>,
}

/// The panel count and, per panel, the legend entries a figure's caption
/// implies (e.g. "the five stable phugoid modes": five panels of one entry).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FigureSpec {
    pub panels: usize,
    pub entries: Vec<usize>,
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Panel {
    pub title: String,
    pub x: Axis,
    pub y: Axis,
    pub series: Vec<Series>,
    pub legend: Legend,
    /// Why data beyond the axes is left out (a zoom, a published frame); None:
    /// every point lies on the axes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clipping: Option<String>,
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
    /// Whether a fixed range widens to cover the data (a published frame our
    /// curves may leave: the frame when they fit it, else wider).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub cover: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scale {
    #[default]
    Linear,
    Log10,
}

/// Where the legend goes: a preferred corner (taken when it covers no data),
/// or anywhere. The legend is never drawn over data: without a free place
/// inside the axes it goes outside, right of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Legend {
    #[default]
    Auto,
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
    DashDot,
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
    Line {
        #[serde(deserialize_with = "nan::points")]
        points: Vec<[f64; 2]>,
    },
    /// Unconnected markers.
    Markers {
        #[serde(deserialize_with = "nan::points")]
        points: Vec<[f64; 2]>,
        marker: Marker,
    },
    /// A shaded region between two curves sampled at the same x.
    Band {
        #[serde(deserialize_with = "nan::values")]
        x: Vec<f64>,
        #[serde(deserialize_with = "nan::values")]
        lower: Vec<f64>,
        #[serde(deserialize_with = "nan::values")]
        upper: Vec<f64>,
    },
    /// Points with vertical error bars: (x, y, y_low, y_high).
    ErrorBars {
        #[serde(deserialize_with = "nan::bars")]
        points: Vec<[f64; 4]>,
    },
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
        #[serde(deserialize_with = "nan::grid")]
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
            comparison: None,
            columns,
            width_px: 480 * columns as u32 + 40,
            height_px: 360 * rows as u32 + 68,
            panels,
            spec: None,
        }
    }

    /// Declares the panel count and the legend entries of each panel that the
    /// caption implies (one count for every panel if `entries` has one).
    pub fn declare(mut self, panels: usize, entries: &[usize]) -> Self {
        let entries = if entries.len() == 1 {
            vec![entries[0]; panels]
        } else {
            entries.to_vec()
        };
        self.spec = Some(FigureSpec { panels, entries });
        self
    }

    /// One line on how this figure compares with the publication's.
    pub fn comparing(mut self, line: impl Into<String>) -> Self {
        self.comparison = Some(line.into());
        self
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
            clipping: None,
        }
    }

    /// Declares that data beyond the axes is left out on purpose, and why.
    pub fn clipping(mut self, reason: impl Into<String>) -> Self {
        self.clipping = Some(reason.into());
        self
    }

    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x.range = Some([lo, hi]);
        self
    }

    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y.range = Some([lo, hi]);
        self
    }

    /// The published x range `lo…hi`, widened where the data leave it.
    pub fn x_range_covering(mut self, lo: f64, hi: f64) -> Self {
        self.x.range = Some([lo, hi]);
        self.x.cover = true;
        self
    }

    /// The published y range `lo…hi`, widened where the data leave it.
    pub fn y_range_covering(mut self, lo: f64, hi: f64) -> Self {
        self.y.range = Some([lo, hi]);
        self.y.cover = true;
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
            cover: false,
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

    pub fn dash_dot(mut self) -> Self {
        self.dash = Dash::DashDot;
        self
    }
}

fn zip_points(x: &[f64], y: &[f64]) -> Vec<[f64; 2]> {
    assert_eq!(x.len(), y.len(), "series x and y lengths differ");
    x.iter().zip(y).map(|(&a, &b)| [a, b]).collect()
}

/// The figure's data, one row per point per series (a heatmap: per grid
/// point, with its value in `z`), so a reader can replot or diff it:
/// `panel,series,label,kind,x,y,y_lower,y_upper,z`. Panels and series count
/// from 1; empty cells are absent values.
pub fn data_csv(fig: &Figure) -> String {
    let mut out = String::from("panel,series,label,kind,x,y,y_lower,y_upper,z\n");
    for (p, panel) in fig.panels.iter().enumerate() {
        for (s, series) in panel.series.iter().enumerate() {
            let label = csv_field(&text::plain(&series.label));
            let mut row = |kind: &str, v: [Option<f64>; 5]| {
                let cells: Vec<String> = v
                    .iter()
                    .map(|c| {
                        c.filter(|x| x.is_finite())
                            .map(|x| x.to_string())
                            .unwrap_or_default()
                    })
                    .collect();
                out.push_str(&format!(
                    "{},{},{label},{kind},{}\n",
                    p + 1,
                    s + 1,
                    cells.join(",")
                ));
            };
            data_rows(&series.kind, &mut row);
        }
    }
    out
}

fn data_rows(kind: &SeriesKind, row: &mut impl FnMut(&str, [Option<f64>; 5])) {
    match kind {
        SeriesKind::Line { points } => points
            .iter()
            .for_each(|p| row("line", [Some(p[0]), Some(p[1]), None, None, None])),
        SeriesKind::Markers { points, .. } => points
            .iter()
            .for_each(|p| row("markers", [Some(p[0]), Some(p[1]), None, None, None])),
        SeriesKind::Band { x, lower, upper } => {
            for ((&x, &lo), &hi) in x.iter().zip(lower).zip(upper) {
                row("band", [Some(x), None, Some(lo), Some(hi), None]);
            }
        }
        SeriesKind::ErrorBars { points } => points.iter().for_each(|p| {
            row(
                "error_bars",
                [Some(p[0]), Some(p[1]), Some(p[2]), Some(p[3]), None],
            )
        }),
        SeriesKind::Rect { x, y, .. } => {
            for (a, b) in [(x[0], y[0]), (x[1], y[0]), (x[1], y[1]), (x[0], y[1])] {
                row("rect", [Some(a), Some(b), None, None, None]);
            }
        }
        SeriesKind::Heatmap { x, y, z } => {
            for (i, &yi) in y.iter().enumerate() {
                for (j, &xj) in x.iter().enumerate() {
                    let v = z.get(i).and_then(|r| r.get(j)).copied();
                    row("heatmap", [Some(xj), Some(yi), None, None, v]);
                }
            }
        }
        SeriesKind::VLine { x } => row("vline", [Some(*x), None, None, None, None]),
        SeriesKind::HLine { y } => row("hline", [None, Some(*y), None, None, None]),
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// Reading back what serde_json writes for a non-finite number (`null`) as
/// NaN, so a published description (`results/figures/<id>.json`) parses.
mod nan {
    use serde::{Deserialize, Deserializer};

    #[derive(Deserialize)]
    #[serde(transparent)]
    struct Value(Option<f64>);

    impl Value {
        fn get(&self) -> f64 {
            self.0.unwrap_or(f64::NAN)
        }
    }

    pub fn values<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Ok(Vec::<Value>::deserialize(d)?
            .iter()
            .map(Value::get)
            .collect())
    }

    pub fn points<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[f64; 2]>, D::Error> {
        let raw = Vec::<[Value; 2]>::deserialize(d)?;
        Ok(raw.iter().map(|p| [p[0].get(), p[1].get()]).collect())
    }

    pub fn bars<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[f64; 4]>, D::Error> {
        let raw = Vec::<[Value; 4]>::deserialize(d)?;
        Ok(raw.iter().map(|p| p.each_ref().map(Value::get)).collect())
    }

    pub fn grid<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Vec<f64>>, D::Error> {
        let raw = Vec::<Vec<Value>>::deserialize(d)?;
        Ok(raw
            .iter()
            .map(|r| r.iter().map(Value::get).collect())
            .collect())
    }
}
