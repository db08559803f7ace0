//! Figure helpers the polynomial-chaos steps share: mean ± 3σ bounds, axes
//! that cover the dissertation's and every plotted point, eigenvalue markers
//! of a mode cluster, and the width a one-panel caption needs.

use mavpc_numerics::polychaos::modes::ModalClusters;
use mavpc_numerics::polychaos::StateMoments;
use mavpc_render::figures::{Figure, Legend, Marker, Panel, Series, SeriesKind};

/// Widens a single-panel figure so that its caption fits on the title line.
pub fn widened(mut figure: Figure) -> Figure {
    figure.width_px = figure.width_px.max(960);
    figure
}

/// Mean, mean + 3σ and mean − 3σ of one channel as three line series (the
/// bounds dashed, unlabelled when `bounds_label` is empty).
pub fn bounds_series(
    mean_label: &str,
    bounds_label: &str,
    times_s: &[f64],
    moments: &[StateMoments],
    color: usize,
) -> Vec<Series> {
    let mean: Vec<f64> = moments.iter().map(|m| m.mean).collect();
    let upper: Vec<f64> = moments.iter().map(|m| m.mean + 3.0 * m.std_dev).collect();
    let lower: Vec<f64> = moments.iter().map(|m| m.mean - 3.0 * m.std_dev).collect();
    vec![
        Series::line(mean_label, times_s, &mean).color(color),
        Series::line(bounds_label, times_s, &upper)
            .color(color)
            .dashed(),
        Series::line("", times_s, &lower).color(color).dashed(),
    ]
}

/// Which coordinate of the plotted points [`covering_range`] covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    X,
    Y,
}

/// The extent of the finite `coordinate` values of `series` (lines,
/// markers, bands).
fn extent(series: &[Series], coordinate: Coordinate) -> Option<[f64; 2]> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut take = |v: f64| {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    };
    let index = usize::from(coordinate == Coordinate::Y);
    for s in series {
        match &s.kind {
            SeriesKind::Line { points } | SeriesKind::Markers { points, .. } => {
                points.iter().for_each(|p| take(p[index]))
            }
            SeriesKind::Band { x, lower, upper } => match coordinate {
                Coordinate::X => x.iter().for_each(|&v| take(v)),
                Coordinate::Y => lower.iter().chain(upper).for_each(|&v| take(v)),
            },
            _ => {}
        }
    }
    (lo <= hi).then_some([lo, hi])
}

/// The dissertation's axis range, widened to contain every plotted point
/// (so curves that leave the published axes stay visible, and the widening
/// itself shows where they do).
pub fn covering_range(published: [f64; 2], series: &[Series], coordinate: Coordinate) -> [f64; 2] {
    match extent(series, coordinate) {
        Some([lo, hi]) => {
            let pad = 0.03 * (hi.max(published[1]) - lo.min(published[0]));
            [
                if lo < published[0] {
                    lo - pad
                } else {
                    published[0]
                },
                if hi > published[1] {
                    hi + pad
                } else {
                    published[1]
                },
            ]
        }
        None => published,
    }
}

/// The eigenvalues of one mode cluster and their conjugates as a marker series
/// of Figs 6-13 and 6-20: circles for the first expansion drawn, crosses for
/// the second (colour `k`).
pub fn cluster_eigenvalue_markers(
    clusters: &ModalClusters,
    cluster: usize,
    label: String,
    k: usize,
) -> Series {
    let (x, y): (Vec<f64>, Vec<f64>) = clusters
        .in_cluster(cluster)
        .flat_map(|m| {
            [
                (m.eigenvalue.re, m.eigenvalue.im),
                (m.eigenvalue.re, -m.eigenvalue.im),
            ]
        })
        .unzip();
    let marker = if k == 0 {
        Marker::Circle
    } else {
        Marker::Cross
    };
    Series::markers(label, &x, &y, marker).color(k)
}

/// A panel of eigenvalues in the complex plane: `series` over the
/// dissertation's axes `published` (x, y), widened to cover every point.
pub fn eigenvalue_panel(
    title: impl Into<String>,
    published: ([f64; 2], [f64; 2]),
    legend: Legend,
    series: Vec<Series>,
) -> Panel {
    let x = covering_range(published.0, &series, Coordinate::X);
    let y = covering_range(published.1, &series, Coordinate::Y);
    let mut panel = Panel::new(title, "Real part (1/s)", "Imaginary part (rad/s)")
        .x_range(x[0], x[1])
        .y_range(y[0], y[1])
        .legend(legend);
    panel.series.extend(series);
    panel
}

/// `v` with non-positive entries replaced by NaN (gaps on a log axis).
pub fn positive(v: &[f64]) -> Vec<f64> {
    v.iter()
        .map(|&x| if x > 0.0 { x } else { f64::NAN })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covering_range_keeps_the_published_axes_unless_data_leave_them() {
        let inside = [Series::line("", &[0.0, 1.0], &[-1.0, 2.0])];
        assert_eq!(
            covering_range([-3.0, 3.0], &inside, Coordinate::Y),
            [-3.0, 3.0]
        );
        let outside = [Series::line("", &[0.0, 1.0], &[-1.0, 32.4])];
        let r = covering_range([-40.0, 30.0], &outside, Coordinate::Y);
        assert_eq!(r[0], -40.0);
        assert!(r[1] > 32.4 && r[1] < 35.0);
        assert_eq!(
            covering_range([0.0, 1.0], &outside, Coordinate::X),
            [0.0, 1.0]
        );
    }
}
