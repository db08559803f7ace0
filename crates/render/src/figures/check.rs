//! The figure checker: what a referee checks first, decided from the figure
//! description and its [`layout`](super::layout) (not from pixels).
//!
//! - no data outside the axes, unless the panel declares the clipping;
//! - the legend box disjoint from every drawn point, line and area;
//! - caption, titles and axis labels fit at the standard font size;
//! - no raw markup, internal ids, variant strings or float noise in any text;
//! - every axis labelled, with a unit in parentheses (`(–)` when dimensionless);
//! - as many panels and legend entries as the figure's spec declares (for
//!   figures whose caption fixes them).

use super::layout::{self, drawn_shapes, Extent, FigureLayout, PanelLayout};
use super::{style, text, Figure, Legend, Panel};
use std::fmt;

/// Which rule a finding breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Rule {
    DataOutsideAxes,
    LegendOverData,
    TextDoesNotFit,
    RawMarkup,
    AxisWithoutUnit,
    Spec,
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Rule::DataOutsideAxes => "data outside the axes",
            Rule::LegendOverData => "legend over data",
            Rule::TextDoesNotFit => "text does not fit",
            Rule::RawMarkup => "raw markup or ids",
            Rule::AxisWithoutUnit => "axis without unit",
            Rule::Spec => "spec",
        })
    }
}

/// One defect of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    pub rule: Rule,
    /// The panel (0-based), or None for the figure as a whole.
    pub panel: Option<usize>,
    pub message: String,
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.panel {
            Some(p) => write!(f, "panel {}: {}: {}", p + 1, self.rule, self.message),
            None => write!(f, "{}: {}", self.rule, self.message),
        }
    }
}

/// Most lines a caption and a panel title may wrap to.
pub const MAX_CAPTION_LINES: usize = 3;
pub const MAX_TITLE_LINES: usize = 2;
pub const MAX_FOOTNOTE_LINES: usize = 4;

/// Every finding of the checker on `fig`.
pub fn check(fig: &Figure) -> Vec<Finding> {
    let layout = layout::figure_layout(fig);
    let mut out = Vec::new();
    figure_text(fig, &layout, &mut out);
    check_spec(fig, &mut out);
    for (k, (panel, pl)) in fig.panels.iter().zip(&layout.panels).enumerate() {
        let mut push = |rule, message: String| {
            out.push(Finding {
                rule,
                panel: Some(k),
                message,
            })
        };
        outside_axes(panel, pl, &mut push);
        legend_over_data(panel, pl, &mut push);
        panel_text(panel, pl, &mut push);
    }
    out
}

fn figure_text(fig: &Figure, layout: &FigureLayout, out: &mut Vec<Finding>) {
    let mut push = |rule, message: String| {
        out.push(Finding {
            rule,
            panel: None,
            message,
        })
    };
    let width = f64::from(fig.width_px) - 24.0;
    fits(
        "caption",
        &fig.caption,
        &layout.caption_lines,
        MAX_CAPTION_LINES,
        style::TITLE_SIZE,
        width,
        &mut push,
    );
    markup("caption", &fig.caption, &mut push);
    if let Some(note) = &fig.footnote {
        fits(
            "footnote",
            note,
            &layout.footnote_lines,
            MAX_FOOTNOTE_LINES,
            style::FOOTNOTE_SIZE,
            width,
            &mut push,
        );
        markup("footnote", note, &mut push);
    }
}

fn fits(
    what: &str,
    text_: &str,
    lines: &[String],
    max_lines: usize,
    size: f64,
    width: f64,
    push: &mut impl FnMut(Rule, String),
) {
    if lines.len() > max_lines {
        push(
            Rule::TextDoesNotFit,
            format!(
                "{what} wraps to {} lines at {size} px (at most {max_lines}): \"{}\"",
                lines.len(),
                short(text_)
            ),
        );
    }
    if let Some(l) = lines.iter().find(|l| text::rich_width_px(l, size) > width) {
        push(
            Rule::TextDoesNotFit,
            format!("{what}: \"{}\" is wider than {width:.0} px", short(l)),
        );
    }
}

fn short(s: &str) -> String {
    let plain: String = s.chars().take(60).collect();
    if s.chars().count() > 60 {
        format!("{plain}…")
    } else {
        plain
    }
}

fn check_spec(fig: &Figure, out: &mut Vec<Finding>) {
    let mut push = |message| {
        out.push(Finding {
            rule: Rule::Spec,
            panel: None,
            message,
        })
    };
    let Some(spec) = &fig.spec else {
        return;
    };
    if spec.panels != fig.panels.len() {
        push(format!(
            "{} panels where the spec declares {}",
            fig.panels.len(),
            spec.panels
        ));
    }
    for (k, (panel, &want)) in fig.panels.iter().zip(&spec.entries).enumerate() {
        let got = if panel.legend == Legend::Hidden {
            0
        } else {
            layout::legend_entries(panel).len()
        };
        if got != want {
            push(format!(
                "panel {}: {got} legend entries where the spec declares {want}",
                k + 1
            ));
        }
    }
}

fn outside_axes(panel: &Panel, pl: &PanelLayout, push: &mut impl FnMut(Rule, String)) {
    if panel.clipping.is_some() {
        return;
    }
    for s in &panel.series {
        for (which, map, name) in [(Extent::X, &pl.x, "x"), (Extent::Y, &pl.y, "y")] {
            let values = layout::series_values(s, which);
            let out: Vec<f64> = values
                .iter()
                .copied()
                .filter(|v| v.is_finite() && !map.covers(*v))
                .collect();
            let (lo, hi) = (map.lo.min(map.hi), map.lo.max(map.hi));
            let beyond = |v: f64| (lo - v).max(v - hi);
            if let Some(worst) = out
                .iter()
                .copied()
                .max_by(|a, b| beyond(*a).total_cmp(&beyond(*b)))
            {
                push(
                    Rule::DataOutsideAxes,
                    format!(
                        "series \"{}\": {} of {} {name} values outside {}…{} (e.g. {})",
                        text::plain(&s.label),
                        out.len(),
                        values.len(),
                        text::format_number(map.lo, 4),
                        text::format_number(map.hi, 4),
                        text::format_number(worst, 4),
                    ),
                );
                break;
            }
        }
    }
}

fn legend_over_data(panel: &Panel, pl: &PanelLayout, push: &mut impl FnMut(Rule, String)) {
    let Some(legend) = &pl.legend else {
        return;
    };
    if !legend.outside {
        let shapes = drawn_shapes(panel, &pl.plot, &(pl.x, pl.y));
        let hit = shapes.iter().filter(|s| s.meets(&legend.rect)).count();
        if hit > 0 {
            push(
                Rule::LegendOverData,
                format!("the legend box covers {hit} drawn segments, points or areas"),
            );
        }
    }
    if legend.rect.x1 > pl.area.x1 + 0.5 || legend.rect.y1 > pl.area.y1 + 0.5 {
        push(
            Rule::TextDoesNotFit,
            "the legend does not fit in its panel".into(),
        );
    }
}

fn panel_text(panel: &Panel, pl: &PanelLayout, push: &mut impl FnMut(Rule, String)) {
    fits(
        "title",
        &panel.title,
        &pl.title_lines,
        MAX_TITLE_LINES,
        layout::PANEL_TITLE_SIZE,
        pl.area.width() - 16.0,
        push,
    );
    markup("title", &panel.title, push);
    for (name, label, room) in [
        ("x", &panel.x.label, pl.plot.width()),
        ("y", &panel.y.label, pl.plot.height()),
    ] {
        markup(&format!("{name} label"), label, push);
        if !has_unit(label) {
            push(
                Rule::AxisWithoutUnit,
                format!("{name} axis \"{label}\" has no unit in parentheses"),
            );
        }
        let w = text::rich_width_px(label, style::LABEL_SIZE);
        if w > room {
            push(
                Rule::TextDoesNotFit,
                format!(
                    "{name} label \"{}\" is {w:.0} px, the axis {room:.0} px",
                    short(label)
                ),
            );
        }
    }
    for s in &panel.series {
        markup("legend entry", &s.label, push);
    }
}

/// Whether an axis label names a unit: `(unit)` or `[unit]` with something in it.
pub fn has_unit(label: &str) -> bool {
    let plain = text::plain(label);
    [('(', ')'), ('[', ']')].iter().any(|&(o, c)| {
        plain
            .rfind(o)
            .zip(plain.rfind(c))
            .is_some_and(|(a, b)| b > a + 1)
    })
}

/// Reports raw markup and machine text in `text_`: braces or TeX left after
/// the markup is applied, internal ids (`a2_l500_nu1.00`, `fig_6_12`),
/// variant strings (`pg=spectral,`), float noise and `e`-notation.
fn markup(what: &str, text_: &str, push: &mut impl FnMut(Rule, String)) {
    for problem in markup_problems(text_) {
        push(
            Rule::RawMarkup,
            format!("{what} \"{}\": {problem}", short(text_)),
        );
    }
}

/// What is wrong with the text as a reader would see it (empty: nothing).
pub fn markup_problems(text_: &str) -> Vec<String> {
    let plain = text::plain(text_);
    let mut found = Vec::new();
    if plain.contains(['{', '}', '\\', '$']) {
        found.push("braces, backslashes or $ left after the markup".to_string());
    }
    for token in text_.split_whitespace() {
        let t = token.trim_matches(|c: char| ",.;:()[]".contains(c));
        // A file path (`data/tunnel/dynamic_reef_sweep.csv`) is a reference, not an id;
        // ids are ASCII, so a token with Greek letters or brackets such as
        // `c_k²⟨φ_k²⟩` or `He_0…He_5` is subscript markup of a formula.
        let path = t.contains('/');
        if !path && ((t.is_ascii() && t.matches('_').count() >= 2) || snake_case(t)) {
            found.push(format!("internal id `{t}`"));
        } else if key_value(t) {
            found.push(format!("variant string `{t}`"));
        }
    }
    for token in plain.split(|c: char| c.is_whitespace() || c == '(' || c == ')') {
        if float_noise(token) {
            found.push(format!("unformatted number `{token}`"));
        }
    }
    found.dedup();
    found
}

fn snake_case(t: &str) -> bool {
    t.split_once('_').is_some_and(|(a, b)| {
        a.chars().count() >= 3
            && a.chars().all(|c| c.is_ascii_lowercase())
            && b.chars().next().is_some_and(|c| c.is_ascii_lowercase())
    })
}

fn key_value(t: &str) -> bool {
    t.split_once('=').is_some_and(|(k, v)| {
        k.len() >= 2
            && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && v.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
    })
}

/// Seven or more decimals, or `1.0e-4`-style exponents.
fn float_noise(t: &str) -> bool {
    let chars: Vec<char> = t.chars().collect();
    let long_decimals = t
        .split('.')
        .skip(1)
        .any(|d| d.chars().take_while(|c| c.is_ascii_digit()).count() >= 7);
    let e_notation = chars.windows(3).any(|w| {
        w[0].is_ascii_digit()
            && (w[1] == 'e' || w[1] == 'E')
            && (w[2] == '-' || w[2].is_ascii_digit())
    });
    long_decimals || e_notation
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::{Figure, Panel, Series, SeriesKind};

    fn line_panel() -> Panel {
        let x: Vec<f64> = (0..=20).map(|i| f64::from(i) * 0.5).collect();
        let y: Vec<f64> = x.iter().map(|v| v * v).collect();
        Panel::new("A parabola", "t (s)", "y (m)").with(Series::line("y = t²", &x, &y))
    }

    fn rules(fig: &Figure) -> Vec<Rule> {
        check(fig).into_iter().map(|f| f.rule).collect()
    }

    #[test]
    fn a_clean_figure_has_no_findings() {
        let fig = Figure::single("A clean figure", line_panel()).declare(1, &[1]);
        assert_eq!(check(&fig), vec![]);
    }

    #[test]
    fn data_beyond_a_fixed_range_is_found_unless_declared() {
        let clipped = Figure::single("Clipped", line_panel().y_range(0.0, 50.0)).declare(1, &[1]);
        assert!(rules(&clipped).contains(&Rule::DataOutsideAxes));
        let declared = Figure::single(
            "Clipped on purpose",
            line_panel()
                .y_range(0.0, 50.0)
                .clipping("zoom on the start"),
        )
        .declare(1, &[1]);
        assert!(!rules(&declared).contains(&Rule::DataOutsideAxes));
    }

    #[test]
    fn text_rules() {
        let p = Panel::new("Λ_LE sweep of run a2_l500_nu1.00", "x", "U (m/s)")
            .with(Series::line(
                "3.5000000000000004 %",
                &[0.0, 1.0],
                &[0.0, 1.0],
            ))
            .with(Series::line("pg=spectral", &[0.0, 1.0], &[1.0, 0.0]));
        let findings = check(&Figure::single("Σ_{k≥1} {bad}", p).declare(1, &[2]));
        let raw = findings
            .iter()
            .filter(|f| f.rule == Rule::RawMarkup)
            .count();
        assert_eq!(raw, 4, "{findings:#?}");
        assert!(findings.iter().any(|f| f.rule == Rule::AxisWithoutUnit));
        assert!(markup_problems("x_POI (m), σ̂_u, 10^{-4}, ζ (–)").is_empty());
        // Formula subscripts are not ids; an ASCII run id still is.
        assert!(markup_problems("Σ_k c_k²⟨φ_k²⟩ over He_0…He_5").is_empty());
        assert_eq!(markup_problems("run a2_l500_nu1.00").len(), 1);
        let long = "word ".repeat(200);
        let fig = Figure::single(long, line_panel()).declare(1, &[1]);
        assert!(rules(&fig).contains(&Rule::TextDoesNotFit));
    }

    #[test]
    fn spec_counts_panels_and_entries() {
        let fig = Figure::single("Two declared", line_panel()).declare(2, &[1, 1]);
        assert!(rules(&fig).contains(&Rule::Spec));
        let fig = Figure::single("Undeclared", line_panel());
        assert!(!rules(&fig).contains(&Rule::Spec));
        let hidden = Figure::single(
            "Hidden legend",
            line_panel().legend(crate::figures::Legend::Hidden),
        );
        assert!(rules(&hidden.declare(1, &[1])).contains(&Rule::Spec));
    }

    #[test]
    fn legend_is_never_over_data() {
        // Data everywhere but a lower-left gap: the legend goes there or outside.
        let mut p = Panel::new("Crowded", "x (m)", "y (m)");
        for k in 0..12 {
            let x: Vec<f64> = (0..=50).map(|i| f64::from(i) / 5.0).collect();
            let y: Vec<f64> = x.iter().map(|v| f64::from(k) + 0.1 * v).collect();
            p.push(Series::line(format!("curve {k}"), &x, &y));
        }
        p.push(Series::new(
            "zone",
            SeriesKind::Rect {
                x: [0.0, 10.0],
                y: [0.0, 12.0],
                filled: true,
            },
        ));
        let fig = Figure::single("Crowded", p).declare(1, &[13]);
        let layout = layout::figure_layout(&fig);
        assert!(layout.panels[0].legend.as_ref().unwrap().outside);
        assert!(!rules(&fig).contains(&Rule::LegendOverData));
    }
}
