//! The one publication style: palette, fonts, line widths.

use plotters::style::{FontStyle, RGBColor};
use std::sync::OnceLock;

/// The bundled font (DejaVu Sans; licence in `fonts/LICENSE-DejaVu.txt`).
pub const FONT_BYTES: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");

/// The family name every text element uses.
pub const FONT_FAMILY: &str = "sans-serif";

pub const TITLE_SIZE: f64 = 17.0;
pub const LABEL_SIZE: f64 = 15.0;
pub const TICK_SIZE: f64 = 13.0;
pub const LEGEND_SIZE: f64 = 13.0;
pub const FOOTNOTE_SIZE: f64 = 13.0;
pub const LINE_WIDTH: u32 = 2;
pub const MARKER_SIZE: i32 = 4;

/// Okabe–Ito colour-blind-safe palette (yellow darkened for white paper).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(230, 159, 0),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(160, 130, 0),
];

pub fn palette(index: usize) -> RGBColor {
    PALETTE[index % PALETTE.len()]
}

/// Registers the bundled font once per process.
pub fn ensure_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES)
                .map_err(|_| "bundled font DejaVuSans.ttf could not be parsed".to_string())
        })
        .clone()
}
