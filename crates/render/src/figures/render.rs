//! Drawing a [`Figure`] from its [`layout`](super::layout): plotters draws the
//! SVG (axes, ticks, grid, and every element in pixel coordinates, clipped to
//! the axes here); the PNG is that SVG rasterized by resvg, so strokes keep
//! their width perpendicular to every segment, joins included, text is
//! shaped (combining accents sit on their base), and both files show the same.

use super::layout::{self, clip_segment, figure_layout, FigureLayout, PanelLayout, Rect};
use super::style::{self, palette};
use super::text;
use super::{Dash, Figure, Marker, Panel, Scale, Series, SeriesKind};
use plotters::coord::Shift as AreaShift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("figure `{caption}`: {message}")]
    Draw { caption: String, message: String },
    #[error("figure `{caption}`: PNG encoding failed: {message}")]
    Png { caption: String, message: String },
}

/// The figure as PNG bytes: the SVG rasterized on white.
pub fn render_png(fig: &Figure) -> Result<Vec<u8>, RenderError> {
    let svg = render_svg(fig)?;
    let png_err = |message: String| RenderError::Png {
        caption: fig.caption.clone(),
        message,
    };
    let options = resvg::usvg::Options {
        font_family: "DejaVu Sans".into(),
        ..Default::default()
    };
    let resolvers = resvg::usvg::Resolvers {
        font: &BundledFont,
        ..Default::default()
    };
    let tree = resvg::usvg::Tree::from_str(&svg, &options, &resolvers)
        .map_err(|e| png_err(e.to_string()))?;
    let (w, h) = (fig.width_px, fig.height_px);
    let mut pixmap = resvg::tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| png_err(format!("cannot allocate {w}×{h} pixels")))?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(&tree, Default::default(), &mut pixmap.as_mut());
    // Opaque on white, so the premultiplied RGBA is plain RGB.
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| png_err(e.to_string()))?;
        writer
            .write_image_data(&rgb)
            .map_err(|e| png_err(e.to_string()))?;
    }
    Ok(out)
}

/// The bundled font as resvg's only font, for every family the SVG names
/// (no system fonts: the PNG is the same on every machine).
struct BundledFont;

impl resvg::usvg::FontResolver for BundledFont {
    fn select_font(&self, _: &resvg::usvg::Font) -> Option<resvg::usvg::FontKey> {
        Some(resvg::usvg::FontKey(0))
    }

    fn select_fallback(
        &self,
        _: char,
        _: &resvg::usvg::Font,
        _: &[resvg::usvg::FontKey],
    ) -> Option<resvg::usvg::FontKey> {
        None
    }

    fn load(&self, _: resvg::usvg::FontKey) -> Option<resvg::usvg::FontData> {
        Some(resvg::usvg::FontData::new(style::FONT_BYTES, 0))
    }
}

/// The figure as an SVG document.
pub fn render_svg(fig: &Figure) -> Result<String, RenderError> {
    style::ensure_font().map_err(|message| draw_error(fig, message))?;
    let layout = figure_layout(fig);
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (fig.width_px, fig.height_px)).into_drawing_area();
        draw(&root, fig, &layout).map_err(|e| draw_error(fig, e.to_string()))?;
        root.present().map_err(|e| draw_error(fig, e.to_string()))?;
    }
    Ok(svg)
}

fn draw_error(fig: &Figure, message: String) -> RenderError {
    RenderError::Draw {
        caption: fig.caption.clone(),
        message,
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, AreaShift>;
type DrawResult = Result<(), DrawingAreaErrorKind<std::io::Error>>;

fn draw(root: &Area, fig: &Figure, layout: &FigureLayout) -> DrawResult {
    root.fill(&WHITE)?;
    let title_line = text::line_height_px(style::TITLE_SIZE);
    for (k, line) in layout.caption_lines.iter().enumerate() {
        let y = layout::CAPTION_TOP + title_line * k as f64;
        rich_text(root, line, (12.0, y), style::TITLE_SIZE, BLACK, Align::Left)?;
    }
    for (panel, pl) in fig.panels.iter().zip(&layout.panels) {
        draw_panel(root, panel, pl)?;
    }
    let foot_line = text::line_height_px(style::FOOTNOTE_SIZE);
    let grey = RGBColor(64, 64, 64);
    for (k, line) in layout.footnote_lines.iter().enumerate() {
        let y = layout.footnote_top + 4.0 + foot_line * k as f64;
        rich_text(
            root,
            line,
            (12.0, y),
            style::FOOTNOTE_SIZE,
            grey,
            Align::Left,
        )?;
    }
    Ok(())
}

#[derive(Clone, Copy, PartialEq)]
enum Align {
    Left,
    Centre,
    /// Rotated a quarter turn, read bottom to top, centred on the point.
    Vertical,
}

/// Draws marked-up `line` with its top at `at` (left end, or centre),
/// run by run: sub- and superscripts smaller and shifted off the baseline.
fn rich_text(
    root: &Area,
    line: &str,
    at: (f64, f64),
    size: f64,
    color: RGBColor,
    align: Align,
) -> DrawResult {
    let width = text::rich_width_px(line, size);
    let mut advance = match align {
        Align::Left => 0.0,
        Align::Centre | Align::Vertical => -0.5 * width,
    };
    // Plotters puts a top-anchored text's baseline 0.76 em (of size / 1.24) down.
    let baseline = |s: f64| 0.76 * s / 1.24;
    for run in text::runs(line) {
        let s = text::run_size(run.shift, size);
        let drop = baseline(size) + text::run_drop_px(run.shift, size) - baseline(s);
        let base = (style::FONT_FAMILY, s)
            .into_font()
            .color(&color)
            .pos(Pos::new(HPos::Left, VPos::Top));
        let (pos, font) = match align {
            Align::Vertical => (
                (at.0 + drop, at.1 - advance),
                base.transform(FontTransform::Rotate270),
            ),
            _ => ((at.0 + advance, at.1 + drop), base),
        };
        root.draw_text(
            &run.text,
            &font,
            (pos.0.round() as i32, pos.1.round() as i32),
        )?;
        advance += text::width_px(&run.text, s);
    }
    Ok(())
}

fn draw_panel(root: &Area, panel: &Panel, pl: &PanelLayout) -> DrawResult {
    let centre = 0.5 * (pl.area.x0 + pl.area.x1);
    let line = text::line_height_px(layout::PANEL_TITLE_SIZE);
    for (k, t) in pl.title_lines.iter().enumerate() {
        let y = pl.area.y0 + 4.0 + line * k as f64;
        rich_text(
            root,
            t,
            (centre, y),
            layout::PANEL_TITLE_SIZE,
            BLACK,
            Align::Centre,
        )?;
    }
    draw_mesh(root, panel, pl)?;
    let plot_area = pl.plot;
    for (i, series) in panel.series.iter().enumerate() {
        draw_series(root, series, i, pl, &plot_area)?;
    }
    // The frame on top of the data, as the axes' edge.
    root.draw(&Rectangle::new(
        [px(pl.plot.x0, pl.plot.y0), px(pl.plot.x1, pl.plot.y1)],
        BLACK.mix(0.6).stroke_width(1),
    ))?;
    let x_mid = 0.5 * (pl.plot.x0 + pl.plot.x1);
    let y_mid = 0.5 * (pl.plot.y0 + pl.plot.y1);
    rich_text(
        root,
        &panel.x.label,
        (x_mid, pl.plot.y1 + 24.0),
        style::LABEL_SIZE,
        BLACK,
        Align::Centre,
    )?;
    rich_text(
        root,
        &panel.y.label,
        (pl.area.x0 + 2.0, y_mid),
        style::LABEL_SIZE,
        BLACK,
        Align::Vertical,
    )?;
    if let Some(bar) = &pl.colorbar {
        draw_colorbar(root, panel, bar)?;
    }
    if let Some(legend) = &pl.legend {
        draw_legend(root, panel, legend)?;
    }
    Ok(())
}

fn px(x: f64, y: f64) -> (i32, i32) {
    (x.round() as i32, y.round() as i32)
}

/// Grid, ticks and tick labels, by plotters on exactly the layout's plot rectangle.
fn draw_mesh(root: &Area, panel: &Panel, pl: &PanelLayout) -> DrawResult {
    let area = root.clone().shrink(
        px(pl.area.x0, pl.area.y0),
        (
            pl.area.width().round() as u32,
            pl.area.height().round() as u32,
        ),
    );
    let mut builder = ChartBuilder::on(&area);
    builder
        .margin_top((pl.plot.y0 - pl.area.y0).round() as u32)
        .margin_left(0)
        .margin_right((pl.area.x1 - pl.plot.x1).round() as u32)
        .margin_bottom(0)
        .x_label_area_size((pl.area.y1 - pl.plot.y1).round() as u32)
        .y_label_area_size((pl.plot.x0 - pl.area.x0).round() as u32);
    let (x, y) = (pl.x.lo..pl.x.hi, pl.y.lo..pl.y.hi);
    match (panel.x.scale, panel.y.scale) {
        (Scale::Linear, Scale::Linear) => mesh(builder.build_cartesian_2d(x, y)?, pl),
        (Scale::Log10, Scale::Linear) => mesh(builder.build_cartesian_2d(x.log_scale(), y)?, pl),
        (Scale::Linear, Scale::Log10) => mesh(builder.build_cartesian_2d(x, y.log_scale())?, pl),
        (Scale::Log10, Scale::Log10) => mesh(
            builder.build_cartesian_2d(x.log_scale(), y.log_scale())?,
            pl,
        ),
    }
}

fn mesh<X, Y>(
    mut chart: ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
    pl: &PanelLayout,
) -> DrawResult
where
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>
        + plotters::coord::ranged1d::ValueFormatter<f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>
        + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let (xs, ys) = (tick_step(&pl.x), tick_step(&pl.y));
    let (xlog, ylog) = (pl.x.log, pl.y.log);
    let fmt = move |v: f64, step: f64, log: bool| {
        if log {
            text::log_tick(v)
        } else {
            text::linear_tick(v, step)
        }
    };
    chart
        .configure_mesh()
        .label_style((style::FONT_FAMILY, style::TICK_SIZE))
        .light_line_style(BLACK.mix(0.04))
        .bold_line_style(BLACK.mix(0.12))
        .x_labels(7)
        .y_labels(7)
        .x_label_formatter(&|v| fmt(*v, xs, xlog))
        .y_label_formatter(&|v| fmt(*v, ys, ylog))
        .draw()
}

/// The spacing of plotters' linear ticks for about 7 labels (1, 2, 5 × 10ⁿ),
/// which fixes how many decimals every tick label of the axis gets.
fn tick_step(axis: &layout::AxisMap) -> f64 {
    let raw = (axis.hi - axis.lo).abs() / 7.0;
    if raw <= 0.0 || !raw.is_finite() {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|s| *s >= raw * 0.999)
        .unwrap_or(10.0 * p)
}

fn stroke(color: RGBColor) -> ShapeStyle {
    color.stroke_width(style::LINE_WIDTH)
}

/// Draws one series in pixel coordinates, clipped to the plot rectangle.
fn draw_series(
    root: &Area,
    series: &Series,
    index: usize,
    pl: &PanelLayout,
    plot: &Rect,
) -> DrawResult {
    let color = palette(series.color.unwrap_or(index));
    let to_px = |p: (f64, f64)| (pl.x.px(p.0), pl.y.px(p.1));
    match &series.kind {
        SeriesKind::Line { points } => {
            let pts: Vec<(f64, f64)> = points.iter().map(|p| to_px((p[0], p[1]))).collect();
            polyline(root, &pts, series.dash, color, plot)
        }
        SeriesKind::Markers { points, marker } => {
            for p in points {
                let c = to_px((p[0], p[1]));
                if c.0.is_finite() && c.1.is_finite() && plot.contains(c) {
                    draw_marker(root, px(c.0, c.1), *marker, color)?;
                }
            }
            Ok(())
        }
        SeriesKind::ErrorBars { points } => {
            for p in points.iter().filter(|p| p.iter().all(|v| v.is_finite())) {
                let bar = [to_px((p[0], p[2])), to_px((p[0], p[3]))];
                polyline(root, &bar, Dash::Solid, color, plot)?;
                let c = to_px((p[0], p[1]));
                if plot.contains(c) {
                    draw_marker(root, px(c.0, c.1), Marker::Circle, color)?;
                }
            }
            Ok(())
        }
        SeriesKind::Band { .. } | SeriesKind::Rect { filled: true, .. } => {
            let poly: Vec<(f64, f64)> = layout::outline(series).into_iter().map(to_px).collect();
            let alpha = if matches!(series.kind, SeriesKind::Band { .. }) {
                0.22
            } else {
                0.25
            };
            let clipped = clip_polygon(&poly, plot);
            if clipped.len() >= 3 {
                root.draw(&Polygon::new(
                    clipped.iter().map(|p| px(p.0, p.1)).collect::<Vec<_>>(),
                    color.mix(alpha).filled(),
                ))?;
            }
            Ok(())
        }
        SeriesKind::Rect { .. } => {
            let mut poly: Vec<(f64, f64)> =
                layout::outline(series).into_iter().map(to_px).collect();
            poly.push(poly[0]);
            polyline(root, &poly, series.dash, color, plot)
        }
        SeriesKind::Heatmap { x, y, z } => draw_heatmap(root, pl, x, y, z),
        SeriesKind::VLine { x } => {
            let v = pl.x.px(*x);
            polyline(
                root,
                &[(v, plot.y0), (v, plot.y1)],
                series.dash,
                color,
                plot,
            )
        }
        SeriesKind::HLine { y } => {
            let v = pl.y.px(*y);
            polyline(
                root,
                &[(plot.x0, v), (plot.x1, v)],
                series.dash,
                color,
                plot,
            )
        }
    }
}

/// A polyline (non-finite points break it) clipped to `plot`, in `dash`.
fn polyline(
    root: &Area,
    pts: &[(f64, f64)],
    dash: Dash,
    color: RGBColor,
    plot: &Rect,
) -> DrawResult {
    for piece in clipped_pieces(pts, plot) {
        for run in dash_runs(&piece, dash) {
            if run.len() >= 2 {
                root.draw(&PathElement::new(
                    run.iter().map(|p| px(p.0, p.1)).collect::<Vec<_>>(),
                    stroke(color),
                ))?;
            }
        }
    }
    Ok(())
}

/// The parts of a polyline inside `r`, as continuous pieces.
fn clipped_pieces(pts: &[(f64, f64)], r: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    for w in pts.windows(2) {
        let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        let clipped = (finite(&w[0]) && finite(&w[1]))
            .then(|| clip_segment(w[0], w[1], r))
            .flatten();
        match clipped {
            Some((a, b)) => {
                if current.last() != Some(&a) {
                    if current.len() >= 2 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current = vec![a];
                }
                current.push(b);
            }
            None => {
                if current.len() >= 2 {
                    pieces.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() >= 2 {
        pieces.push(current);
    }
    pieces
}

/// The dash pattern (on, off, on, off… in pixels) of each line style.
fn pattern(dash: Dash) -> &'static [f64] {
    match dash {
        Dash::Solid => &[],
        Dash::Dashed => &[9.0, 5.0],
        Dash::Dotted => &[2.0, 4.0],
        Dash::DashDot => &[10.0, 4.0, 2.0, 4.0],
    }
}

/// Splits a polyline into the drawn runs of its dash pattern, the pattern
/// running on across vertices.
fn dash_runs(pts: &[(f64, f64)], dash: Dash) -> Vec<Vec<(f64, f64)>> {
    let pat = pattern(dash);
    if pat.is_empty() {
        return vec![pts.to_vec()];
    }
    let (mut k, mut left) = (0usize, pat[0]);
    let mut runs = vec![vec![pts[0]]];
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut t = 0.0;
        while len - t > left {
            t += left;
            let p = (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
            if k % 2 == 0 {
                runs.last_mut().expect("a run").push(p);
            } else {
                runs.push(vec![p]);
            }
            k = (k + 1) % pat.len();
            left = pat[k];
        }
        left -= len - t;
        if k % 2 == 0 {
            runs.last_mut().expect("a run").push(b);
        }
    }
    runs.retain(|r| r.len() >= 2);
    runs
}

/// Whether a point lies on the inner side of one edge of a rectangle.
type InsideEdge = fn((f64, f64), &Rect) -> bool;

/// Sutherland–Hodgman: the part of polygon `poly` inside `r`.
fn clip_polygon(poly: &[(f64, f64)], r: &Rect) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = poly
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let edges: [(InsideEdge, usize, f64); 4] = [
        (|p, r| p.0 >= r.x0, 0, r.x0),
        (|p, r| p.0 <= r.x1, 0, r.x1),
        (|p, r| p.1 >= r.y0, 1, r.y0),
        (|p, r| p.1 <= r.y1, 1, r.y1),
    ];
    for (inside, axis, at) in edges {
        let input = std::mem::take(&mut out);
        for i in 0..input.len() {
            let (cur, prev) = (input[i], input[(i + input.len() - 1) % input.len()]);
            let cross = |a: (f64, f64), b: (f64, f64)| {
                let (ca, cb) = if axis == 0 { (a.0, b.0) } else { (a.1, b.1) };
                let t = (at - ca) / (cb - ca);
                (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
            };
            match (inside(cur, r), inside(prev, r)) {
                (true, true) => out.push(cur),
                (true, false) => {
                    out.push(cross(prev, cur));
                    out.push(cur);
                }
                (false, true) => out.push(cross(prev, cur)),
                (false, false) => {}
            }
        }
    }
    out
}

fn draw_marker(root: &Area, c: (i32, i32), marker: Marker, color: RGBColor) -> DrawResult {
    let s = style::MARKER_SIZE;
    match marker {
        Marker::Circle => root.draw(&Circle::new(c, s, color.filled())),
        Marker::Cross => root.draw(&Cross::new(c, s, stroke(color))),
        Marker::Triangle => root.draw(&TriangleMarker::new(c, s + 1, color.filled())),
        Marker::Square => root.draw(&Rectangle::new(
            [(c.0 - s, c.1 - s), (c.0 + s, c.1 + s)],
            color.filled(),
        )),
    }
}

/// Side of a heatmap cell as drawn, in pixels: the field is interpolated
/// bilinearly between grid points onto this finer grid (no blocky cells).
const HEAT_CELL_PX: f64 = 4.0;

/// The largest finite value of a field (the top of its colour scale).
fn field_max(z: &[Vec<f64>]) -> f64 {
    z.iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// A scalar field on the viridis scale from 0 to its maximum, interpolated
/// between grid points; cells at or below zero stay blank.
fn draw_heatmap(root: &Area, pl: &PanelLayout, x: &[f64], y: &[f64], z: &[Vec<f64>]) -> DrawResult {
    let z_max = field_max(z);
    if z_max <= 0.0 || x.len() < 2 || y.len() < 2 {
        return Ok(());
    }
    let (x0, x1) = (
        pl.x.px(x[0]).max(pl.plot.x0),
        pl.x.px(x[x.len() - 1]).min(pl.plot.x1),
    );
    let (ya, yb) = (pl.y.px(y[0]), pl.y.px(y[y.len() - 1]));
    let (y0, y1) = (ya.min(yb).max(pl.plot.y0), ya.max(yb).min(pl.plot.y1));
    let mut cells = Vec::new();
    let mut cy = y0;
    while cy < y1 {
        let mut cx = x0;
        while cx < x1 {
            let (vx, vy) = (
                inverse(&pl.x, cx + 0.5 * HEAT_CELL_PX),
                inverse(&pl.y, cy + 0.5 * HEAT_CELL_PX),
            );
            let v = bilinear(x, y, z, vx, vy);
            if v.is_finite() && v > 0.0 {
                let c = ViridisRGB::get_color_normalized(v, 0.0, z_max);
                let (ex, ey) = ((cx + HEAT_CELL_PX).min(x1), (cy + HEAT_CELL_PX).min(y1));
                cells.push(Rectangle::new([px(cx, cy), px(ex, ey)], c.filled()));
            }
            cx += HEAT_CELL_PX;
        }
        cy += HEAT_CELL_PX;
    }
    for cell in cells {
        root.draw(&cell)?;
    }
    Ok(())
}

/// The data value at pixel `p` of an axis.
fn inverse(axis: &layout::AxisMap, p: f64) -> f64 {
    let t = (p - axis.px_lo) / (axis.px_hi - axis.px_lo);
    if axis.log {
        10f64.powf(axis.lo.log10() + t * (axis.hi.log10() - axis.lo.log10()))
    } else {
        axis.lo + t * (axis.hi - axis.lo)
    }
}

/// Bilinear interpolation of `z` (rows along y) at (vx, vy); NaN outside the grid.
fn bilinear(x: &[f64], y: &[f64], z: &[Vec<f64>], vx: f64, vy: f64) -> f64 {
    let find = |c: &[f64], v: f64| -> Option<(usize, f64)> {
        let ascending = c[c.len() - 1] >= c[0];
        (0..c.len() - 1).find_map(|i| {
            let (a, b) = (c[i], c[i + 1]);
            let inside = if ascending {
                (a..=b).contains(&v)
            } else {
                (b..=a).contains(&v)
            };
            inside.then(|| (i, if b == a { 0.0 } else { (v - a) / (b - a) }))
        })
    };
    let (Some((j, tx)), Some((i, ty))) = (find(x, vx), find(y, vy)) else {
        return f64::NAN;
    };
    let at = |r: usize, c: usize| {
        z.get(r)
            .and_then(|row| row.get(c))
            .copied()
            .unwrap_or(f64::NAN)
    };
    let top = at(i, j) * (1.0 - tx) + at(i, j + 1) * tx;
    let bottom = at(i + 1, j) * (1.0 - tx) + at(i + 1, j + 1) * tx;
    top * (1.0 - ty) + bottom * ty
}

/// The colour bar of a panel's heatmap: the viridis scale from 0 to the
/// field's maximum, five labelled ticks, the heatmap's label as its title.
fn draw_colorbar(root: &Area, panel: &Panel, bar: &Rect) -> DrawResult {
    let Some((label, z_max)) = panel.series.iter().find_map(|s| match &s.kind {
        SeriesKind::Heatmap { z, .. } => Some((s.label.as_str(), field_max(z))),
        _ => None,
    }) else {
        return Ok(());
    };
    let steps = 64;
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let t1 = (k + 1) as f64 / steps as f64;
        let c = ViridisRGB::get_color_normalized(t0 + 0.5 / steps as f64, 0.0, 1.0);
        let (ya, yb) = (bar.y1 - t0 * bar.height(), bar.y1 - t1 * bar.height());
        root.draw(&Rectangle::new(
            [px(bar.x0, yb), px(bar.x1, ya)],
            c.filled(),
        ))?;
    }
    root.draw(&Rectangle::new(
        [px(bar.x0, bar.y0), px(bar.x1, bar.y1)],
        BLACK.mix(0.6).stroke_width(1),
    ))?;
    for k in 0..=4 {
        let t = k as f64 / 4.0;
        let y = bar.y1 - t * bar.height();
        root.draw(&PathElement::new(
            vec![px(bar.x1, y), px(bar.x1 + 4.0, y)],
            BLACK.stroke_width(1),
        ))?;
        let label = text::format_number(t * z_max, 2);
        rich_text(
            root,
            &label,
            (bar.x1 + 6.0, y - 8.0),
            style::TICK_SIZE,
            BLACK,
            Align::Left,
        )?;
    }
    let title = if label.is_empty() { "density" } else { label };
    let mid = 0.5 * (bar.y0 + bar.y1);
    rich_text(
        root,
        title,
        (bar.x1 + 52.0, mid),
        style::TICK_SIZE,
        BLACK,
        Align::Vertical,
    )
}

/// The legend: an opaque box with a sample of each series drawn as the
/// series is (line style, marker or swatch) and its label.
fn draw_legend(root: &Area, panel: &Panel, legend: &layout::LegendBox) -> DrawResult {
    let r = legend.rect;
    root.draw(&Rectangle::new(
        [px(r.x0, r.y0), px(r.x1, r.y1)],
        WHITE.filled(),
    ))?;
    root.draw(&Rectangle::new(
        [px(r.x0, r.y0), px(r.x1, r.y1)],
        BLACK.mix(0.4).stroke_width(1),
    ))?;
    let everywhere = r.inflate(1000.0);
    for (row, &i) in legend.entries.iter().enumerate() {
        let series = &panel.series[i];
        let color = palette(series.color.unwrap_or(i));
        let cy = r.y0 + layout::LEGEND_PAD + layout::LEGEND_ROW * (row as f64 + 0.5);
        let (sx0, sx1) = (
            r.x0 + layout::LEGEND_PAD,
            r.x0 + layout::LEGEND_PAD + layout::LEGEND_SAMPLE,
        );
        match &series.kind {
            SeriesKind::Markers { marker, .. } => {
                draw_marker(root, px(0.5 * (sx0 + sx1), cy), *marker, color)?
            }
            SeriesKind::ErrorBars { .. } => {
                draw_marker(root, px(0.5 * (sx0 + sx1), cy), Marker::Circle, color)?
            }
            SeriesKind::Band { .. } | SeriesKind::Rect { filled: true, .. } => {
                root.draw(&Rectangle::new(
                    [px(sx0, cy - 5.0), px(sx1, cy + 5.0)],
                    color.mix(0.4).filled(),
                ))?
            }
            _ => polyline(
                root,
                &[(sx0, cy), (sx1, cy)],
                series.dash,
                color,
                &everywhere,
            )?,
        }
        let tx = sx1 + layout::LEGEND_PAD;
        rich_text(
            root,
            &series.label,
            (tx, cy - 9.0),
            style::LEGEND_SIZE,
            BLACK,
            Align::Left,
        )?;
    }
    Ok(())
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
        let panel = Panel::new("sin α̇ of x_POI", "t (s)", "θ (deg)")
            .with(Series::band("±3σ", &x, &lo, &hi))
            .with(Series::line("mean", &x, &y))
            .with(Series::line("reference", &x, &lo).dash_dot())
            .with(Series::new("VLine", SeriesKind::VLine { x: 2.0 }));
        let heat = Panel::new("pdf", "y (m)", "φ (rad)").with(Series::new(
            "",
            SeriesKind::Heatmap {
                x: vec![0.0, 1.0, 2.0],
                y: vec![0.0, 1.0],
                z: vec![vec![0.1, 0.5, 0.2], vec![0.3, 1.0, 0.0]],
            },
        ));
        let log = Panel::new("spectrum", "k (1/m)", "Φ (m^3/s^2)")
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
        assert_eq!(
            png1,
            render_png(&fig).unwrap(),
            "PNG rendering must be deterministic"
        );
        assert_eq!(&png1[1..4], b"PNG");
        let svg = render_svg(&fig).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("reconstructed data") && svg.contains("mean")
        );
        assert_eq!(svg, render_svg(&fig).unwrap());
        // Subscripts are their own text runs; log ticks read 10⁻².
        assert!(svg.contains("\nPOI\n") && svg.contains("10⁻²"), "{svg}");
    }

    #[test]
    fn lines_are_clipped_to_the_axes_and_dashed_across_vertices() {
        let r = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: 10.0,
            y1: 10.0,
        };
        let pieces = clipped_pieces(
            &[
                (-5.0, 5.0),
                (5.0, 5.0),
                (5.0, 20.0),
                (6.0, 20.0),
                (6.0, 5.0),
            ],
            &r,
        );
        assert_eq!(
            pieces,
            vec![
                vec![(0.0, 5.0), (5.0, 5.0), (5.0, 10.0)],
                vec![(6.0, 10.0), (6.0, 5.0)]
            ]
        );
        let runs = dash_runs(&[(0.0, 0.0), (20.0, 0.0), (20.0, 20.0)], Dash::DashDot);
        // 10 on, 4 off, 2 on, 4 off, then 10 on from the corner at 20 (the
        // dash starts on the corner, so it has no horizontal part).
        assert_eq!(runs[0], vec![(0.0, 0.0), (10.0, 0.0)]);
        assert_eq!(runs[1], vec![(14.0, 0.0), (16.0, 0.0)]);
        assert_eq!(runs[2], vec![(20.0, 0.0), (20.0, 10.0)]);
        let tri = clip_polygon(&[(-5.0, 5.0), (5.0, -5.0), (5.0, 5.0)], &r);
        assert!(tri.iter().all(|p| r.contains(*p)) && tri.len() >= 3);
    }
}
