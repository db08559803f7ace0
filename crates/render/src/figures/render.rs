//! Rendering a [`Figure`] with plotters; PNG and SVG share [`draw`].

use super::style::{self, palette};
use super::{Dash, Figure, Legend, Marker, Panel, Scale, Series, SeriesKind};
use plotters::chart::SeriesAnno;
use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters_backend::{BackendCoord, DrawingErrorKind};

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("figure `{caption}`: {message}")]
    Draw { caption: String, message: String },
    #[error("figure `{caption}`: PNG encoding failed: {message}")]
    Png { caption: String, message: String },
}

/// The figure as PNG bytes.
pub fn render_png(fig: &Figure) -> Result<Vec<u8>, RenderError> {
    style::ensure_font().map_err(|message| draw_error(fig, message))?;
    let (w, h) = (fig.width_px, fig.height_px);
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    draw_and_present(
        &BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area(),
        fig,
    )?;
    let png_err = |e: png::EncodingError| RenderError::Png {
        caption: fig.caption.clone(),
        message: e.to_string(),
    };
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(png_err)?;
        writer.write_image_data(&rgb).map_err(png_err)?;
    }
    Ok(out)
}

/// The figure as an SVG document.
pub fn render_svg(fig: &Figure) -> Result<String, RenderError> {
    style::ensure_font().map_err(|message| draw_error(fig, message))?;
    let mut svg = String::new();
    draw_and_present(
        &SVGBackend::with_string(&mut svg, (fig.width_px, fig.height_px)).into_drawing_area(),
        fig,
    )?;
    Ok(svg)
}

fn draw_error(fig: &Figure, message: String) -> RenderError {
    RenderError::Draw {
        caption: fig.caption.clone(),
        message,
    }
}

/// Draws the figure on `root` and presents it (writes the backend's output).
fn draw_and_present<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
) -> Result<(), RenderError> {
    draw(root, fig).map_err(|e| draw_error(fig, e.to_string()))?;
    root.present().map_err(|e| draw_error(fig, e.to_string()))
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    // The caption as a title line, shrunk to fit the width (plotters does not wrap).
    let title_px = 28u32;
    let (head, root) = root.split_vertically(title_px);
    let size = (fig.width_px as f64 / (0.56 * fig.caption.chars().count().max(1) as f64))
        .clamp(9.0, style::TITLE_SIZE);
    head.draw_text(
        &fig.caption,
        &(style::FONT_FAMILY, size).into_font().color(&BLACK),
        (12, 7),
    )?;
    let body = match &fig.footnote {
        Some(note) => {
            let style = (style::FONT_FAMILY, style::FOOTNOTE_SIZE)
                .into_font()
                .color(&BLACK.mix(0.75));
            let lines = wrap_words(&root, note, &style, fig.width_px.saturating_sub(24))?;
            let line_px = (style::FOOTNOTE_SIZE * 1.4).round() as u32;
            let foot_px = 28 + line_px * (lines.len().max(1) as u32 - 1);
            let (body, foot) =
                root.split_vertically(fig.height_px.saturating_sub(foot_px + title_px));
            for (k, line) in lines.iter().enumerate() {
                foot.draw_text(line, &style, (12, 6 + (line_px * k as u32) as i32))?;
            }
            body
        }
        None => root.clone(),
    };
    let columns = fig.columns.max(1);
    let rows = fig.panels.len().div_ceil(columns).max(1);
    let areas = body.margin(8, 8, 8, 8).split_evenly((rows, columns));
    for (panel, area) in fig.panels.iter().zip(&areas) {
        draw_panel(area, panel)?;
    }
    Ok(())
}

/// Greedy word wrap of `text` into lines at most `width_px` wide in `style`
/// (plotters draws a text on one line, however long).
fn wrap_words<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle,
    width_px: u32,
) -> Result<Vec<String>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_owned()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && area.estimate_text_size(&candidate, style)?.0 > width_px {
            lines.push(std::mem::replace(&mut line, word.to_owned()));
        } else {
            line = candidate;
        }
    }
    lines.push(line);
    Ok(lines)
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> DrawResult<DB> {
    let (x_lo, x_hi) = axis_range(panel, Extent::X);
    let (y_lo, y_hi) = axis_range(panel, Extent::Y);
    // Ticks of a log axis are never float noise around zero: span 0 turns
    // the zero snapping of `tick_label` off (1e-11 on a 1e-12…1 axis).
    let span = |lo: f64, hi: f64, scale: Scale| match scale {
        Scale::Linear => hi - lo,
        Scale::Log10 => 0.0,
    };
    let spans = [
        span(x_lo, x_hi, panel.x.scale),
        span(y_lo, y_hi, panel.y.scale),
    ];
    match (panel.x.scale, panel.y.scale) {
        (Scale::Linear, Scale::Linear) => draw_in(area, panel, x_lo..x_hi, y_lo..y_hi, spans),
        (Scale::Log10, Scale::Linear) => {
            draw_in(area, panel, (x_lo..x_hi).log_scale(), y_lo..y_hi, spans)
        }
        (Scale::Linear, Scale::Log10) => {
            draw_in(area, panel, x_lo..x_hi, (y_lo..y_hi).log_scale(), spans)
        }
        (Scale::Log10, Scale::Log10) => draw_in(
            area,
            panel,
            (x_lo..x_hi).log_scale(),
            (y_lo..y_hi).log_scale(),
            spans,
        ),
    }
}

fn draw_in<DB, X, Y>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    x: X,
    y: Y,
    spans: [f64; 2],
) -> DrawResult<DB>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (style::FONT_FAMILY, style::TITLE_SIZE))
        .margin(6)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(panel.x.label.as_str())
        .y_desc(panel.y.label.as_str())
        .axis_desc_style((style::FONT_FAMILY, style::LABEL_SIZE))
        .label_style((style::FONT_FAMILY, style::TICK_SIZE))
        .light_line_style(BLACK.mix(0.04))
        .bold_line_style(BLACK.mix(0.12))
        .x_labels(7)
        .y_labels(7)
        .x_label_formatter(&|v| tick_label(*v, spans[0]))
        .y_label_formatter(&|v| tick_label(*v, spans[1]))
        .draw()?;

    let x_span = chart.x_range();
    let y_span = chart.y_range();
    let mut labelled = false;
    for (i, series) in panel.series.iter().enumerate() {
        labelled |= !series.label.is_empty();
        draw_series(&mut chart, series, i, &x_span, &y_span)?;
    }
    if labelled {
        if let Some(position) = legend_position(panel.legend) {
            chart
                .configure_series_labels()
                .position(position)
                .label_font((style::FONT_FAMILY, style::LEGEND_SIZE))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.4))
                .draw()?;
        }
    }
    Ok(())
}

/// The legend handle of a drawn series (or the drawing error).
type Drawn<'a, 'b, DB> =
    Result<&'b mut SeriesAnno<'a, DB>, DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Draws series number `index` of a panel whose axes span `x_span` × `y_span`
/// (vertical and horizontal lines run across them) and gives it its legend entry.
fn draw_series<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    series: &Series,
    index: usize,
    x_span: &std::ops::Range<f64>,
    y_span: &std::ops::Range<f64>,
) -> DrawResult<DB>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let color = palette(series.color.unwrap_or(index));
    let stroke = ShapeStyle::from(&color).stroke_width(style::LINE_WIDTH);
    let annotate = |anno: &mut SeriesAnno<'_, DB>| label_series(anno, series, color, stroke);
    match &series.kind {
        SeriesKind::Line { points } => {
            let mut first = true;
            for segment in finite_segments(points) {
                let anno = draw_polyline(chart, segment, series.dash, stroke)?;
                if first {
                    annotate(anno);
                    first = false;
                }
            }
        }
        SeriesKind::Markers { points, marker } => {
            annotate(draw_markers(chart, points, *marker, color, stroke)?)
        }
        SeriesKind::Band { x, lower, upper } => {
            let mut outline: Vec<(f64, f64)> = x.iter().zip(upper).map(|(&a, &b)| (a, b)).collect();
            outline.extend(x.iter().zip(lower).rev().map(|(&a, &b)| (a, b)));
            outline.retain(|p| p.0.is_finite() && p.1.is_finite());
            annotate(chart.draw_series(std::iter::once(Polygon::new(
                outline,
                color.mix(0.22).filled(),
            )))?);
        }
        SeriesKind::ErrorBars { points } => {
            annotate(draw_error_bars(chart, points, color, stroke)?)
        }
        SeriesKind::Rect { x, y, filled } => {
            let shape = if *filled {
                color.mix(0.25).filled()
            } else {
                stroke
            };
            annotate(chart.draw_series(std::iter::once(Rectangle::new(
                [(x[0], y[0]), (x[1], y[1])],
                shape,
            )))?);
        }
        SeriesKind::Heatmap { x, y, z } => annotate(draw_heatmap(chart, x, y, z)?),
        SeriesKind::VLine { x } => {
            let (lo, hi) = (y_span.start, y_span.end);
            annotate(draw_polyline(
                chart,
                vec![(*x, lo), (*x, hi)],
                series.dash,
                stroke,
            )?);
        }
        SeriesKind::HLine { y } => {
            let (lo, hi) = (x_span.start, x_span.end);
            annotate(draw_polyline(
                chart,
                vec![(lo, *y), (hi, *y)],
                series.dash,
                stroke,
            )?);
        }
    }
    Ok(())
}

/// The finite points of a marker series, each drawn as `marker`.
fn draw_markers<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    points: &[[f64; 2]],
    marker: Marker,
    color: RGBColor,
    stroke: ShapeStyle,
) -> Drawn<'a, 'b, DB>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .map(|p| (p[0], p[1]))
        .collect();
    let s = style::MARKER_SIZE;
    match marker {
        Marker::Circle => chart.draw_series(pts.iter().map(|&c| Circle::new(c, s, color.filled()))),
        Marker::Cross => chart.draw_series(pts.iter().map(|&c| Cross::new(c, s, stroke))),
        Marker::Triangle => chart.draw_series(
            pts.iter()
                .map(|&c| TriangleMarker::new(c, s + 1, color.filled())),
        ),
        Marker::Square => chart
            .draw_series(pts.iter().map(|&c| {
                EmptyElement::at(c) + Rectangle::new([(-s, -s), (s, s)], color.filled())
            })),
    }
}

/// Error bars `[x, y, lower, upper]`: a vertical bar from lower to upper and a
/// circle at y, for every finite point.
fn draw_error_bars<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    points: &[[f64; 4]],
    color: RGBColor,
    stroke: ShapeStyle,
) -> Drawn<'a, 'b, DB>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let finite: Vec<[f64; 4]> = points
        .iter()
        .copied()
        .filter(|p| p.iter().all(|v| v.is_finite()))
        .collect();
    chart.draw_series(
        finite
            .iter()
            .map(|p| PathElement::new(vec![(p[0], p[2]), (p[0], p[3])], stroke)),
    )?;
    chart.draw_series(
        finite
            .iter()
            .map(|p| Circle::new((p[0], p[1]), style::MARKER_SIZE, color.filled())),
    )
}

/// Cells of `z` (rows along y, columns along x) coloured on the viridis scale
/// from 0 to the largest finite value; empty and non-positive cells stay blank.
fn draw_heatmap<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x: &[f64],
    y: &[f64],
    z: &[Vec<f64>],
) -> Drawn<'a, 'b, DB>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let z_max = z
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max);
    let xe = cell_edges(x);
    let ye = cell_edges(y);
    let mut cells = Vec::new();
    for (i, row) in z.iter().enumerate().take(y.len()) {
        for (j, &v) in row.iter().enumerate().take(x.len()) {
            if v.is_finite() && z_max > 0.0 && v > 0.0 {
                let c = ViridisRGB::get_color_normalized(v, 0.0, z_max);
                cells.push(Rectangle::new(
                    [(xe[j], ye[i]), (xe[j + 1], ye[i + 1])],
                    c.filled(),
                ));
            }
        }
    }
    chart.draw_series(cells)
}

fn draw_polyline<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    points: Vec<(f64, f64)>,
    dash: Dash,
    stroke: ShapeStyle,
) -> Drawn<'a, 'b, DB>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    match dash {
        Dash::Solid => chart.draw_series(LineSeries::new(points, stroke)),
        Dash::Dashed => chart.draw_series(DashedLineSeries::new(points, 8, 5, stroke)),
        Dash::Dotted => chart.draw_series(DashedLineSeries::new(points, 2, 4, stroke)),
    }
}

/// Gives a series its legend entry (none for an empty label).
fn label_series<DB: DrawingBackend>(
    anno: &mut SeriesAnno<'_, DB>,
    series: &Series,
    color: RGBColor,
    stroke: ShapeStyle,
) {
    if series.label.is_empty() {
        return;
    }
    let (kind, dash) = (legend_kind(&series.kind), series.dash);
    anno.label(series.label.as_str())
        .legend(move |at| LegendSample {
            at,
            kind,
            dash,
            color,
            stroke,
        });
}

/// What a legend entry shows of its series.
#[derive(Clone, Copy)]
enum LegendKind {
    Line,
    Marker(Marker),
    Fill,
}

fn legend_kind(kind: &SeriesKind) -> LegendKind {
    match kind {
        SeriesKind::Markers { marker, .. } => LegendKind::Marker(*marker),
        SeriesKind::ErrorBars { .. } => LegendKind::Marker(Marker::Circle),
        SeriesKind::Band { .. } | SeriesKind::Heatmap { .. } => LegendKind::Fill,
        SeriesKind::Rect { filled: true, .. } => LegendKind::Fill,
        _ => LegendKind::Line,
    }
}

/// The legend sample of a series, drawn as the series is: dashed and dotted
/// lines as dashes and dots (captions describe curves by line style), markers
/// as their marker, bands as a swatch. An element of its own because plotters'
/// legend closure must return one element type for every series.
struct LegendSample {
    at: (i32, i32),
    kind: LegendKind,
    dash: Dash,
    color: RGBColor,
    stroke: ShapeStyle,
}

impl<'a> PointCollection<'a, (i32, i32)> for &'a LegendSample {
    type Point = &'a (i32, i32);
    type IntoIter = std::iter::Once<&'a (i32, i32)>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<DB: DrawingBackend> Drawable<DB> for LegendSample {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        dim: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        const WIDTH: i32 = 22;
        let Some((px, py)) = pos.next() else {
            return Ok(());
        };
        let s = style::MARKER_SIZE;
        let centre = [(px + WIDTH / 2, py)];
        let line = [(px, py), (px + WIDTH, py)];
        let (fill, stroke) = (self.color.filled(), self.stroke);
        // Each sample delegates to the element the series itself uses, placed
        // at backend coordinates.
        match self.kind {
            LegendKind::Marker(Marker::Circle) => {
                Circle::new(centre[0], s, fill).draw(centre.into_iter(), backend, dim)
            }
            LegendKind::Marker(Marker::Cross) => {
                Cross::new(centre[0], s, stroke).draw(centre.into_iter(), backend, dim)
            }
            LegendKind::Marker(Marker::Triangle) => {
                TriangleMarker::new(centre[0], s + 1, fill).draw(centre.into_iter(), backend, dim)
            }
            LegendKind::Marker(Marker::Square) => {
                let corners = [(centre[0].0 - s, py - s), (centre[0].0 + s, py + s)];
                Rectangle::new(corners, fill).draw(corners.into_iter(), backend, dim)
            }
            LegendKind::Fill => {
                let corners = [(px, py - 5), (px + WIDTH, py + 5)];
                Rectangle::new(corners, self.color.mix(0.4).filled()).draw(
                    corners.into_iter(),
                    backend,
                    dim,
                )
            }
            // Dash and gap lengths in pixels, as `draw_polyline` draws them.
            LegendKind::Line => match self.dash {
                Dash::Solid => {
                    PathElement::new(line.to_vec(), stroke).draw(line.into_iter(), backend, dim)
                }
                Dash::Dashed => {
                    DashedPathElement::new(line, 8, 5, stroke).draw(line.into_iter(), backend, dim)
                }
                Dash::Dotted => {
                    DashedPathElement::new(line, 2, 4, stroke).draw(line.into_iter(), backend, dim)
                }
            },
        }
    }
}

fn legend_position(legend: Legend) -> Option<SeriesLabelPosition> {
    match legend {
        Legend::UpperRight => Some(SeriesLabelPosition::UpperRight),
        Legend::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
        Legend::LowerRight => Some(SeriesLabelPosition::LowerRight),
        Legend::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
        Legend::Hidden => None,
    }
}

/// Tick labels with at most 4 significant figures and no float noise (a tick
/// within 1e-9 of the axis span from zero is zero).
fn tick_label(v: f64, span: f64) -> String {
    if v == 0.0 || v.abs() <= 1e-9 * span.abs() {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.1e}");
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_owned()
    }
}

/// Splits a polyline at non-finite points.
fn finite_segments(points: &[[f64; 2]]) -> Vec<Vec<(f64, f64)>> {
    let mut segments = vec![Vec::new()];
    for p in points {
        if p[0].is_finite() && p[1].is_finite() {
            segments.last_mut().expect("never empty").push((p[0], p[1]));
        } else if !segments.last().expect("never empty").is_empty() {
            segments.push(Vec::new());
        }
    }
    segments.retain(|s| !s.is_empty());
    segments
}

/// Cell boundaries half-way between grid points, extrapolated at the ends.
fn cell_edges(c: &[f64]) -> Vec<f64> {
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

#[derive(Clone, Copy)]
enum Extent {
    X,
    Y,
}

/// The fixed range if given, else the data extent padded by 5 % (log axes:
/// positive data only, padded by 10 % in ratio).
fn axis_range(panel: &Panel, which: Extent) -> (f64, f64) {
    let axis = match which {
        Extent::X => &panel.x,
        Extent::Y => &panel.y,
    };
    if let Some([lo, hi]) = axis.range {
        return (lo, hi);
    }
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

fn series_values(series: &Series, which: Extent) -> Vec<f64> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::Panel;

    fn sample() -> Figure {
        let x: Vec<f64> = (0..50).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
        let lo: Vec<f64> = y.iter().map(|v| v - 0.2).collect();
        let hi: Vec<f64> = y.iter().map(|v| v + 0.2).collect();
        let panel = Panel::new("sin α", "t (s)", "θ (deg)")
            .with(Series::band("±3σ", &x, &lo, &hi))
            .with(Series::line("mean", &x, &y))
            .with(Series::line("reference", &x, &lo).dashed())
            .with(Series::new("VLine", SeriesKind::VLine { x: 2.0 }));
        let heat = Panel::new("pdf", "y (m)", "φ (rad)").with(Series::new(
            "",
            SeriesKind::Heatmap {
                x: vec![0.0, 1.0, 2.0],
                y: vec![0.0, 1.0],
                z: vec![vec![0.1, 0.5, 0.2], vec![0.3, 1.0, 0.0]],
            },
        ));
        let log = Panel::new("spectrum", "k", "Φ")
            .x_log()
            .y_log()
            .with(Series::line(
                "Φ",
                &[0.01, 0.1, 1.0, 10.0],
                &[1.0, 0.9, 0.1, 0.001],
            ));
        Figure::grid("test figure", 2, vec![panel, heat, log]).with_footnote("reconstructed data")
    }

    #[test]
    fn renders_deterministic_png_and_svg() {
        let fig = sample();
        let png1 = render_png(&fig).unwrap();
        let png2 = render_png(&fig).unwrap();
        assert_eq!(png1, png2, "PNG rendering must be deterministic");
        assert_eq!(&png1[1..4], b"PNG");
        let svg = render_svg(&fig).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("reconstructed data") && svg.contains("mean")
        );
        assert_eq!(svg, render_svg(&fig).unwrap());
    }

    #[test]
    fn segments_split_at_gaps_and_ranges_pad() {
        let segs = finite_segments(&[[0.0, 1.0], [1.0, f64::NAN], [2.0, 2.0], [3.0, 3.0]]);
        assert_eq!(segs.len(), 2);
        assert_eq!(segs[1], vec![(2.0, 2.0), (3.0, 3.0)]);
        assert_eq!(cell_edges(&[0.0, 1.0, 3.0]), vec![-0.5, 0.5, 2.0, 4.0]);
        assert_eq!(tick_label(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(-5.6e-17, 0.3), "0");
        assert_eq!(tick_label(2e-9, 1e-8), "2.0e-9");
        assert_eq!(tick_label(1e-11, 0.0), "1.0e-11");
    }
}
