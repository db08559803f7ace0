//! Where everything of a [`Figure`] goes, in pixels, computed from the
//! description alone: wrapped caption and titles, plot rectangles, the data
//! to pixel maps, the legend box and the colour bar. The renderer draws this
//! layout and the checker ([`super::check`]) inspects it, so what is checked
//! is what is drawn.

use super::style;
use super::text;
use super::{Figure, Legend, Panel, Scale, Series, SeriesKind};

/// An axis-aligned rectangle in pixels (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }
    pub fn contains(&self, p: (f64, f64)) -> bool {
        (self.x0..=self.x1).contains(&p.0) && (self.y0..=self.y1).contains(&p.1)
    }
    pub fn inflate(&self, d: f64) -> Rect {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
}

/// One axis: its data range and how a value maps to a pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisMap {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    /// Pixels of `lo` and `hi` (for y, `px_lo` is the bottom).
    pub px_lo: f64,
    pub px_hi: f64,
}

impl AxisMap {
    fn t(&self, v: f64) -> f64 {
        if self.log {
            (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }
    /// The pixel of `v` (non-finite for a non-positive value on a log axis).
    pub fn px(&self, v: f64) -> f64 {
        self.px_lo + self.t(v) * (self.px_hi - self.px_lo)
    }
    /// Whether `v` lies on the axis (within a relative 1e-9 of its ends).
    pub fn covers(&self, v: f64) -> bool {
        let t = self.t(v);
        t.is_finite() && (-1e-9..=1.0 + 1e-9).contains(&t)
    }
}

/// The legend of a panel: its box and whether it sits outside the axes.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendBox {
    pub rect: Rect,
    pub outside: bool,
    /// Indices of the series with an entry, in order.
    pub entries: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PanelLayout {
    pub area: Rect,
    pub title_lines: Vec<String>,
    pub plot: Rect,
    pub x: AxisMap,
    pub y: AxisMap,
    pub legend: Option<LegendBox>,
    pub colorbar: Option<Rect>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FigureLayout {
    pub caption_lines: Vec<String>,
    pub footnote_lines: Vec<String>,
    pub footnote_top: f64,
    pub panels: Vec<PanelLayout>,
}

pub const PANEL_TITLE_SIZE: f64 = 15.0;
pub const CAPTION_TOP: f64 = 8.0;
pub const MARGIN: f64 = 8.0;
/// Space below the plot for tick labels and the x label.
pub const X_LABEL_AREA: f64 = 48.0;
/// Space left of the plot for tick labels and the y label.
pub const Y_LABEL_AREA: f64 = 72.0;
pub const RIGHT_MARGIN: f64 = 14.0;
pub const COLORBAR_AREA: f64 = 84.0;
pub const LEGEND_ROW: f64 = 20.0;
pub const LEGEND_SAMPLE: f64 = 24.0;
pub const LEGEND_PAD: f64 = 6.0;

/// The layout of a whole figure.
pub fn figure_layout(fig: &Figure) -> FigureLayout {
    let w = f64::from(fig.width_px);
    let h = f64::from(fig.height_px);
    let caption_lines = text::wrap(&fig.caption, style::TITLE_SIZE, w - 24.0);
    let caption_h =
        CAPTION_TOP + text::line_height_px(style::TITLE_SIZE) * caption_lines.len() as f64;
    let footnote_lines = fig
        .footnote
        .as_deref()
        .map(|n| text::wrap(n, style::FOOTNOTE_SIZE, w - 24.0))
        .unwrap_or_default();
    let foot_h = if footnote_lines.is_empty() {
        0.0
    } else {
        10.0 + text::line_height_px(style::FOOTNOTE_SIZE) * footnote_lines.len() as f64
    };
    let body = Rect {
        x0: MARGIN,
        y0: caption_h + MARGIN,
        x1: w - MARGIN,
        y1: h - foot_h - MARGIN,
    };
    let columns = fig.columns.max(1);
    let rows = fig.panels.len().div_ceil(columns).max(1);
    let (cw, rh) = (
        (body.width() / columns as f64).floor(),
        (body.height() / rows as f64).floor(),
    );
    let panels = fig
        .panels
        .iter()
        .enumerate()
        .map(|(k, panel)| {
            let (r, c) = (k / columns, k % columns);
            let area = Rect {
                x0: body.x0 + c as f64 * cw,
                y0: body.y0 + r as f64 * rh,
                x1: body.x0 + (c + 1) as f64 * cw,
                y1: body.y0 + (r + 1) as f64 * rh,
            };
            panel_layout(panel, area)
        })
        .collect();
    FigureLayout {
        caption_lines,
        footnote_lines,
        footnote_top: h - foot_h,
        panels,
    }
}

/// The height of a panel's title block.
pub fn title_block_px(lines: usize) -> f64 {
    if lines == 0 {
        4.0
    } else {
        6.0 + text::line_height_px(PANEL_TITLE_SIZE) * lines as f64
    }
}

fn panel_layout(panel: &Panel, area: Rect) -> PanelLayout {
    let title_lines = if panel.title.is_empty() {
        Vec::new()
    } else {
        text::wrap(&panel.title, PANEL_TITLE_SIZE, area.width() - 16.0)
    };
    let colorbar_w = if has_heatmap(panel) {
        COLORBAR_AREA
    } else {
        0.0
    };
    let plot_for = |right: f64| Rect {
        x0: area.x0 + Y_LABEL_AREA,
        y0: area.y0 + title_block_px(title_lines.len()) + 6.0,
        x1: area.x1 - RIGHT_MARGIN - right,
        y1: area.y1 - X_LABEL_AREA,
    };
    let mut plot = plot_for(colorbar_w);
    let mut legend = None;
    let entries = legend_entries(panel);
    if panel.legend != Legend::Hidden && !entries.is_empty() {
        let size = legend_size(panel, &entries);
        let maps = axis_maps(panel, &plot);
        match place_inside(panel, &plot, &maps, size) {
            Some(rect) => {
                legend = Some(LegendBox {
                    rect,
                    outside: false,
                    entries,
                })
            }
            None => {
                plot = plot_for(colorbar_w + size.0 + 10.0);
                let x0 = plot.x1 + colorbar_w + 10.0;
                legend = Some(LegendBox {
                    rect: Rect {
                        x0,
                        y0: plot.y0,
                        x1: x0 + size.0,
                        y1: plot.y0 + size.1,
                    },
                    outside: true,
                    entries,
                });
            }
        }
    }
    let (x, y) = axis_maps(panel, &plot);
    let colorbar = (colorbar_w > 0.0).then_some(Rect {
        x0: plot.x1 + 10.0,
        y0: plot.y0,
        x1: plot.x1 + 24.0,
        y1: plot.y1,
    });
    PanelLayout {
        area,
        title_lines,
        plot,
        x,
        y,
        legend,
        colorbar,
    }
}

fn has_heatmap(panel: &Panel) -> bool {
    panel
        .series
        .iter()
        .any(|s| matches!(s.kind, SeriesKind::Heatmap { .. }))
}

/// The series that get a legend entry: labelled ones, heatmaps excepted (their
/// label titles the colour bar).
pub fn legend_entries(panel: &Panel) -> Vec<usize> {
    panel
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.label.is_empty() && !matches!(s.kind, SeriesKind::Heatmap { .. }))
        .map(|(i, _)| i)
        .collect()
}

fn legend_size(panel: &Panel, entries: &[usize]) -> (f64, f64) {
    let widest = entries
        .iter()
        .map(|&i| text::rich_width_px(&panel.series[i].label, style::LEGEND_SIZE))
        .fold(0.0, f64::max);
    (
        LEGEND_PAD * 3.0 + LEGEND_SAMPLE + widest + 4.0,
        LEGEND_PAD * 2.0 + LEGEND_ROW * entries.len() as f64,
    )
}

fn axis_maps(panel: &Panel, plot: &Rect) -> (AxisMap, AxisMap) {
    let (xl, xh) = axis_range(panel, Extent::X);
    let (yl, yh) = axis_range(panel, Extent::Y);
    (
        AxisMap {
            lo: xl,
            hi: xh,
            log: panel.x.scale == Scale::Log10,
            px_lo: plot.x0,
            px_hi: plot.x1,
        },
        AxisMap {
            lo: yl,
            hi: yh,
            log: panel.y.scale == Scale::Log10,
            px_lo: plot.y1,
            px_hi: plot.y0,
        },
    )
}

/// The first candidate position inside the axes (the panel's preference
/// first, then corners, then edge centres) where the legend box covers no
/// drawn data; None if every one does.
fn place_inside(
    panel: &Panel,
    plot: &Rect,
    maps: &(AxisMap, AxisMap),
    (w, h): (f64, f64),
) -> Option<Rect> {
    let inset = 6.0;
    if w + 2.0 * inset > plot.width() || h + 2.0 * inset > plot.height() {
        return None;
    }
    let (left, right) = (plot.x0 + inset, plot.x1 - inset - w);
    let (top, bottom) = (plot.y0 + inset, plot.y1 - inset - h);
    let (mid_x, mid_y) = (0.5 * (left + right), 0.5 * (top + bottom));
    let mut candidates = vec![
        (right, top),
        (left, top),
        (right, bottom),
        (left, bottom),
        (mid_x, top),
        (mid_x, bottom),
        (right, mid_y),
        (left, mid_y),
    ];
    let preferred = match panel.legend {
        Legend::UpperLeft => Some(1),
        Legend::LowerRight => Some(2),
        Legend::LowerLeft => Some(3),
        _ => None,
    };
    if let Some(k) = preferred {
        let c = candidates.remove(k);
        candidates.insert(0, c);
    }
    let shapes = drawn_shapes(panel, plot, maps);
    candidates
        .into_iter()
        .map(|(x0, y0)| Rect {
            x0,
            y0,
            x1: x0 + w,
            y1: y0 + h,
        })
        .find(|r| !shapes.iter().any(|s| s.meets(&r.inflate(2.0))))
}

/// What a series puts on the plot, in pixels, for overlap tests.
#[derive(Debug, Clone)]
pub enum Shape {
    Segment((f64, f64), (f64, f64)),
    Dot((f64, f64), f64),
    Area(Vec<(f64, f64)>),
}

impl Shape {
    /// Whether the shape touches rectangle `r`.
    pub fn meets(&self, r: &Rect) -> bool {
        match self {
            Shape::Segment(a, b) => segment_meets(*a, *b, r),
            Shape::Dot(p, rad) => r.inflate(*rad).contains(*p),
            Shape::Area(poly) => {
                let n = poly.len();
                (0..n).any(|i| segment_meets(poly[i], poly[(i + 1) % n], r))
                    || point_in_polygon((r.x0, r.y0), poly)
                    || poly.first().is_some_and(|&p| r.contains(p))
            }
        }
    }
}

/// Liang–Barsky: whether segment a–b meets rectangle `r`.
pub fn segment_meets(a: (f64, f64), b: (f64, f64), r: &Rect) -> bool {
    clip_segment(a, b, r).is_some()
}

/// The part of segment a–b inside `r` (Liang–Barsky), if any.
pub fn clip_segment(a: (f64, f64), b: (f64, f64), r: &Rect) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

fn point_in_polygon(p: (f64, f64), poly: &[(f64, f64)]) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < (b.0 - a.0) * (p.1 - a.1) / (b.1 - a.1) + a.0 {
            inside = !inside;
        }
    }
    inside
}

/// Every shape the panel's series draw, in pixels (unclipped).
pub fn drawn_shapes(panel: &Panel, plot: &Rect, (x, y): &(AxisMap, AxisMap)) -> Vec<Shape> {
    let px = |p: (f64, f64)| (x.px(p.0), y.px(p.1));
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let mut shapes = Vec::new();
    for s in &panel.series {
        match &s.kind {
            SeriesKind::Line { points } => {
                for w in points.windows(2) {
                    let (a, b) = (px((w[0][0], w[0][1])), px((w[1][0], w[1][1])));
                    if finite(&a) && finite(&b) {
                        shapes.push(Shape::Segment(a, b));
                    }
                }
            }
            SeriesKind::Markers { points, .. } => shapes.extend(
                points
                    .iter()
                    .map(|p| px((p[0], p[1])))
                    .filter(finite)
                    .map(|p| Shape::Dot(p, f64::from(style::MARKER_SIZE) + 1.0)),
            ),
            SeriesKind::ErrorBars { points } => {
                for p in points {
                    let (a, b) = (px((p[0], p[2])), px((p[0], p[3])));
                    if finite(&a) && finite(&b) {
                        shapes.push(Shape::Segment(a, b));
                    }
                }
            }
            SeriesKind::Band { .. } | SeriesKind::Rect { filled: true, .. } => {
                let poly: Vec<_> = outline(s).into_iter().map(px).filter(finite).collect();
                shapes.push(Shape::Area(poly));
            }
            SeriesKind::Rect { .. } => {
                let poly: Vec<_> = outline(s).into_iter().map(px).collect();
                for i in 0..poly.len() {
                    shapes.push(Shape::Segment(poly[i], poly[(i + 1) % poly.len()]));
                }
            }
            SeriesKind::Heatmap { .. } => {
                let poly: Vec<_> = outline(s).into_iter().map(px).filter(finite).collect();
                shapes.push(Shape::Area(poly));
            }
            SeriesKind::VLine { x: v } => {
                let p = x.px(*v);
                shapes.push(Shape::Segment((p, plot.y0), (p, plot.y1)));
            }
            SeriesKind::HLine { y: v } => {
                let p = y.px(*v);
                shapes.push(Shape::Segment((plot.x0, p), (plot.x1, p)));
            }
        }
    }
    shapes
}

/// The outline of an area series in data coordinates: a band's upper curve
/// and its lower curve back, a rectangle's or a heatmap's corners.
pub fn outline(series: &Series) -> Vec<(f64, f64)> {
    match &series.kind {
        SeriesKind::Band { x, lower, upper } => {
            let mut o: Vec<(f64, f64)> = x.iter().zip(upper).map(|(&a, &b)| (a, b)).collect();
            o.extend(x.iter().zip(lower).rev().map(|(&a, &b)| (a, b)));
            o.retain(|p| p.0.is_finite() && p.1.is_finite());
            o
        }
        SeriesKind::Rect { x, y, .. } => {
            vec![(x[0], y[0]), (x[1], y[0]), (x[1], y[1]), (x[0], y[1])]
        }
        SeriesKind::Heatmap { x, y, .. } => {
            let (xe, ye) = (cell_edges(x), cell_edges(y));
            match (xe.first(), xe.last(), ye.first(), ye.last()) {
                (Some(&a), Some(&b), Some(&c), Some(&d)) => vec![(a, c), (b, c), (b, d), (a, d)],
                _ => vec![],
            }
        }
        _ => vec![],
    }
}

/// Cell boundaries half-way between grid points, extrapolated at the ends.
pub fn cell_edges(c: &[f64]) -> Vec<f64> {
    match c.len() {
        0 => vec![],
        1 => vec![c[0] - 0.5, c[0] + 0.5],
        n => {
            let mut e = Vec::with_capacity(n + 1);
            e.push(c[0] - 0.5 * (c[1] - c[0]));
            e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
            e
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Extent {
    X,
    Y,
}

/// The fixed range if given (widened to the padded data extent where the
/// data leave it, if the axis covers its data), else the data extent padded
/// by 5 % (log axes: positive data only, padded by 10 % in ratio).
pub fn axis_range(panel: &Panel, which: Extent) -> (f64, f64) {
    let axis = match which {
        Extent::X => &panel.x,
        Extent::Y => &panel.y,
    };
    match axis.range {
        Some([lo, hi]) if axis.cover => {
            let (dl, dh) = data_range(panel, which);
            let has_data = panel
                .series
                .iter()
                .any(|s| series_values(s, which).iter().any(|v| v.is_finite()));
            if has_data {
                let lo = if dl < lo { dl } else { lo };
                let hi = if dh > hi { dh } else { hi };
                return (lo, hi);
            }
            (lo, hi)
        }
        Some([lo, hi]) => (lo, hi),
        None => data_range(panel, which),
    }
}

/// The padded extent of a panel's data along one axis.
fn data_range(panel: &Panel, which: Extent) -> (f64, f64) {
    let axis = match which {
        Extent::X => &panel.x,
        Extent::Y => &panel.y,
    };
    let log = axis.scale == Scale::Log10;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in panel.series.iter().flat_map(|s| series_values(s, which)) {
        if v.is_finite() && (!log || v > 0.0) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        return (lo / 1.1, hi * 1.1);
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// Every coordinate of a series along one axis (what must fit on it).
pub fn series_values(series: &Series, which: Extent) -> Vec<f64> {
    let pick = |p: &[f64; 2]| match which {
        Extent::X => p[0],
        Extent::Y => p[1],
    };
    match (&series.kind, which) {
        (SeriesKind::Line { points } | SeriesKind::Markers { points, .. }, _) => {
            points.iter().map(pick).collect()
        }
        (SeriesKind::Band { x, .. }, Extent::X) => x.clone(),
        (SeriesKind::Band { lower, upper, .. }, Extent::Y) => {
            lower.iter().chain(upper).copied().collect()
        }
        (SeriesKind::ErrorBars { points }, Extent::X) => points.iter().map(|p| p[0]).collect(),
        (SeriesKind::ErrorBars { points }, Extent::Y) => {
            points.iter().flat_map(|p| [p[2], p[3]]).collect()
        }
        (SeriesKind::Rect { x, .. }, Extent::X) => x.to_vec(),
        (SeriesKind::Rect { y, .. }, Extent::Y) => y.to_vec(),
        (SeriesKind::Heatmap { x, .. }, Extent::X) => cell_edges(x),
        (SeriesKind::Heatmap { y, .. }, Extent::Y) => cell_edges(y),
        (SeriesKind::VLine { x }, Extent::X) => vec![*x],
        (SeriesKind::HLine { y }, Extent::Y) => vec![*y],
        (SeriesKind::VLine { .. }, Extent::Y) | (SeriesKind::HLine { .. }, Extent::X) => vec![],
    }
}
