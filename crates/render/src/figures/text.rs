//! Figure text: a small markup for sub- and superscripts, its measurement
//! with the bundled font, word wrapping, and numbers formatted for a reader.
//!
//! Markup: `x_POI` or `x_{POI 1}` is x with a subscript, `10^{-4}` or `m^2` a
//! superscript; a subscript or superscript without braces runs to the end of
//! the letters and digits after the mark. Combining accents (α̇, σ̂) are plain
//! Unicode: the SVG text is shaped, so they sit on their base. Plotters draws
//! a text on one line in one size, so a styled text is drawn run by run.

use super::style;
use plotters::style::{IntoFont, TextStyle};

/// Where a run of text sits relative to the baseline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shift {
    Base,
    Sub,
    Sup,
}

/// A piece of text drawn in one size at one height.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub text: String,
    pub shift: Shift,
}

/// Sub- and superscripts are drawn at this fraction of the text size.
pub const SCRIPT_SCALE: f64 = 0.72;

/// The runs of a marked-up text.
pub fn runs(text: &str) -> Vec<Run> {
    fn push(out: &mut Vec<Run>, text: String, shift: Shift) {
        if text.is_empty() {
            return;
        }
        match out.last_mut() {
            Some(last) if last.shift == shift => last.text.push_str(&text),
            _ => out.push(Run { text, shift }),
        }
    }
    let mut out: Vec<Run> = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut base = String::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let shift = match c {
            '_' => Shift::Sub,
            '^' => Shift::Sup,
            _ => Shift::Base,
        };
        let script = (shift != Shift::Base && is_symbol_before(&chars, i))
            .then(|| script_at(&chars, i + 1))
            .flatten();
        match script {
            Some((script, next)) if !base.is_empty() || !out.is_empty() => {
                push(&mut out, std::mem::take(&mut base), Shift::Base);
                push(&mut out, script, shift);
                i = next;
            }
            _ => {
                base.push(c);
                i += 1;
            }
        }
    }
    push(&mut out, base, Shift::Base);
    out
}

/// Whether the text before the mark at `i` is a symbol that takes a script:
/// one or two letters or digits (`x`, `C`, `10`, `k1`), or a closing bracket;
/// not a word (`dynamic_reef_sweep.csv` stays as it is).
fn is_symbol_before(chars: &[char], i: usize) -> bool {
    let word = chars[..i]
        .iter()
        .rev()
        .take_while(|c| c.is_alphanumeric() || is_combining(**c))
        .filter(|c| c.is_alphanumeric())
        .count();
    match word {
        0 => i > 0 && matches!(chars[i - 1], ')' | '}' | ']'),
        n => n <= 2,
    }
}

/// The script after a `_` or `^` at `start`: a braced group or a run of
/// letters and digits (with a leading sign), and the index after it.
fn script_at(chars: &[char], start: usize) -> Option<(String, usize)> {
    if chars.get(start) == Some(&'{') {
        let close = chars[start..].iter().position(|&c| c == '}')? + start;
        return Some((chars[start + 1..close].iter().collect(), close + 1));
    }
    let mut end = start;
    if matches!(chars.get(end), Some('-' | '−' | '+')) {
        end += 1;
    }
    while end < chars.len() && (chars[end].is_alphanumeric() || is_combining(chars[end])) {
        end += 1;
    }
    let has_body = chars[start..end].iter().any(|c| c.is_alphanumeric());
    has_body.then(|| (chars[start..end].iter().collect(), end))
}

/// A combining diacritical mark (U+0300–U+036F), drawn on the character before it.
pub fn is_combining(c: char) -> bool {
    ('\u{0300}'..='\u{036F}').contains(&c)
}

/// The text as a reader sees it (markup removed), for the report and the checks.
pub fn plain(text: &str) -> String {
    runs(text).into_iter().map(|r| r.text).collect()
}

fn font(size: f64) -> TextStyle<'static> {
    (style::FONT_FAMILY, size).into_font().into()
}

/// The advance width of an unstyled string at `size`, in pixels, with the
/// bundled font (the same metrics the drawing uses).
pub fn width_px(text: &str, size: f64) -> f64 {
    if text.is_empty() {
        return 0.0;
    }
    style::ensure_font().expect("bundled font");
    // Plotters measures with the font scaled to `size` pixels of height
    // (ascent + descent) but writes the SVG font size as `size / 1.24` em;
    // DejaVu Sans is 1.164 em high, so the drawn text is this much narrower.
    const DRAWN_PER_MEASURED: f64 = 1.164 / 1.24;
    match font(size).font.layout_box(text) {
        Ok(((x0, _), (x1, _))) => f64::from(x1 - x0) * DRAWN_PER_MEASURED,
        Err(_) => 0.6 * size * text.chars().count() as f64,
    }
}

/// The width of a marked-up text at `size`, in pixels.
pub fn rich_width_px(text: &str, size: f64) -> f64 {
    runs(text)
        .iter()
        .map(|r| width_px(&r.text, run_size(r.shift, size)))
        .sum()
}

/// The size a run is drawn at.
pub fn run_size(shift: Shift, size: f64) -> f64 {
    match shift {
        Shift::Base => size,
        Shift::Sub | Shift::Sup => size * SCRIPT_SCALE,
    }
}

/// How far a run's baseline is moved down (positive) or up, in pixels.
pub fn run_drop_px(shift: Shift, size: f64) -> f64 {
    match shift {
        Shift::Base => 0.0,
        Shift::Sub => 0.22 * size,
        Shift::Sup => -0.36 * size,
    }
}

/// Greedy word wrap of a marked-up text into lines at most `width_px` wide at
/// `size` (a single word wider than that stays on its own line).
pub fn wrap(text: &str, size: f64, width_px: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_owned()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && rich_width_px(&candidate, size) > width_px {
            lines.push(std::mem::replace(&mut line, word.to_owned()));
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// The line height of text at `size`, in pixels.
pub fn line_height_px(size: f64) -> f64 {
    (size * 1.35).round()
}

/// A number for a reader: at most `significant` significant figures, no float
/// noise, no trailing zeros, and powers of ten as `×10^{n}` markup outside
/// 10⁻³…10⁵ (legends and notes; `3.5000000000000004` is `3.5`).
pub fn format_number(v: f64, significant: usize) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "–".into()
        } else {
            "∞".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    let significant = significant.max(1);
    let exponent = v.abs().log10().floor() as i32;
    if !(-3..5).contains(&exponent) {
        let mantissa = v / 10f64.powi(exponent);
        let m = trim_decimal(&format!("{mantissa:.*}", significant - 1));
        return if m == "1" || m == "-1" {
            format!(
                "{}10^{{{}}}",
                if m == "-1" { "−" } else { "" },
                minus(exponent)
            )
        } else {
            format!("{}×10^{{{}}}", minus_str(&m), minus(exponent))
        };
    }
    let decimals = (significant as i32 - 1 - exponent).max(0) as usize;
    minus_str(&trim_decimal(&format!("{v:.decimals$}")))
}

fn trim_decimal(s: &str) -> String {
    let t = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    };
    if t == "-0" {
        "0".into()
    } else {
        t.to_owned()
    }
}

/// A typographic minus sign instead of a hyphen.
fn minus_str(s: &str) -> String {
    s.replacen('-', "−", 1)
}

fn minus(e: i32) -> String {
    minus_str(&e.to_string())
}

/// A tick label of a log axis: powers of ten as 10ⁿ with Unicode superscripts
/// (tick labels are drawn by plotters as one plain string), others as
/// m×10ⁿ; every label of such an axis has this one form.
pub fn log_tick(v: f64) -> String {
    if v <= 0.0 || !v.is_finite() {
        return String::new();
    }
    let e = v.log10().round() as i32;
    let m = v / 10f64.powi(e);
    let power = format!("10{}", superscript(e));
    if (m - 1.0).abs() < 1e-6 {
        power
    } else {
        let e = v.log10().floor() as i32;
        let m = v / 10f64.powi(e);
        format!("{}×10{}", trim_decimal(&format!("{m:.1}")), superscript(e))
    }
}

fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// A tick label of a linear axis whose ticks are `step` apart: as many
/// decimals as the step needs and no float noise; a typographic minus.
pub fn linear_tick(v: f64, step: f64) -> String {
    if v.abs() <= 1e-9 * step.abs() {
        return "0".into();
    }
    let magnitude = v.abs().max(step.abs());
    if !(1e-3..1e5).contains(&magnitude) {
        return scientific_tick(v);
    }
    let decimals = if step > 0.0 {
        (-(step.log10() - 1e-9).floor()).clamp(0.0, 8.0) as usize
    } else {
        4
    };
    minus_str(&trim_decimal(&format!("{v:.decimals$}")))
}

fn scientific_tick(v: f64) -> String {
    let e = v.abs().log10().floor() as i32;
    let m = v / 10f64.powi(e);
    format!(
        "{}×10{}",
        minus_str(&trim_decimal(&format!("{m:.2}"))),
        superscript(e)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_splits_into_runs() {
        let r = runs("Λ_LE (deg)");
        assert_eq!(r.len(), 3);
        assert_eq!((r[1].text.as_str(), r[1].shift), ("LE", Shift::Sub));
        assert_eq!(plain("x_{POI 1} and 10^{-4} m^2"), "xPOI 1 and 10-4 m2");
        assert_eq!(runs("σ_u")[1].shift, Shift::Sub);
        // Underscores that are not markup stay text.
        assert_eq!(plain("a _ b"), "a _ b");
        assert_eq!(plain("_x"), "_x");
        assert_eq!(
            plain("data/dynamic_reef_sweep.csv"),
            "data/dynamic_reef_sweep.csv"
        );
        assert_eq!(runs("(k1)_SP")[1].text, "SP");
    }

    #[test]
    fn numbers_read_like_numbers() {
        assert_eq!(format_number(3.5000000000000004, 4), "3.5");
        assert_eq!(format_number(-0.000_123_4, 3), "−1.23×10^{−4}");
        assert_eq!(format_number(1e-6, 3), "10^{−6}");
        assert_eq!(format_number(123.456, 4), "123.5");
        assert_eq!(format_number(0.1 + 0.2, 6), "0.3");
        assert_eq!(log_tick(1e-4), "10⁻⁴");
        assert_eq!(log_tick(0.01), "10⁻²");
        assert_eq!(log_tick(3e-3), "3×10⁻³");
        assert_eq!(linear_tick(0.30000000000000004, 0.1), "0.3");
        assert_eq!(linear_tick(-5.6e-17, 0.1), "0");
        assert_eq!(linear_tick(-2.5, 0.5), "−2.5");
        assert_eq!(linear_tick(2e-9, 1e-9), "2×10⁻⁹");
    }

    #[test]
    fn wrapping_keeps_lines_inside_the_width() {
        let text = "a long caption that cannot possibly fit on one line of a small panel";
        let lines = wrap(text, 15.0, 200.0);
        assert!(lines.len() > 1);
        assert!(lines.iter().all(|l| rich_width_px(l, 15.0) <= 200.0));
        assert_eq!(lines.join(" "), text);
    }
}
