//! The tracking mission's own figures as SVG files (plotters' SVG backend), drawn from the
//! tracker's [`History`]:
//!
//! - [`trajectories_svg`]: the target's true path, the filter's estimates and predictions,
//!   every UAV's path (straight within an interval: constant speed and heading) with a filled
//!   dot where it sensed, and the base station, in the plane (equal scales on both axes);
//! - [`position_error_svg`]: the estimate's distance to the truth per decision cycle, over the
//!   band [0, 2 sqrt(P_xx + P_yy)], twice the root-mean-square position error the filter's own
//!   covariance expects (one band for both axes, not a per-axis band);
//! - [`batteries_svg`]: every UAV's remaining energy at the start of each decision cycle (or,
//!   without battery limits, the energy it has drawn so far).

use std::path::Path;

use plotters::prelude::*;

use crate::error::TrackingError;
use crate::history::History;

/// File name of the trajectories figure in a run's output folder.
pub const TRAJECTORIES_FILE: &str = "trajectories.svg";
/// File name of the position-error figure in a run's output folder.
pub const POSITION_ERROR_FILE: &str = "position_error.svg";
/// File name of the batteries figure in a run's output folder.
pub const BATTERIES_FILE: &str = "batteries.svg";

/// Line colours of the UAVs, repeated beyond six.
const COLOURS: [RGBColor; 6] = [
    RGBColor(40, 90, 200),
    RGBColor(30, 150, 60),
    RGBColor(150, 60, 170),
    RGBColor(220, 130, 20),
    RGBColor(20, 150, 160),
    RGBColor(120, 120, 40),
];

/// The colour of UAV `i`.
fn colour(i: usize) -> RGBColor {
    COLOURS[i % COLOURS.len()]
}

/// Turns a plotting error into a [`TrackingError::Figure`] for `path`.
fn drawing<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> TrackingError + '_ {
    move |e| TrackingError::Figure {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The caption `title`, with `label` after a colon when it is not empty.
fn caption(title: &str, label: &str) -> String {
    if label.is_empty() {
        title.to_string()
    } else {
        format!("{title}: {label}")
    }
}

/// A point of finite coordinates as a plotting coordinate.
fn finite(p: [f64; 2]) -> Option<(f64, f64)> {
    (p[0].is_finite() && p[1].is_finite()).then_some((p[0], p[1]))
}

/// A square window (equal spans, 5 % margin) around `points`, m; [-1, 1] around the origin
/// when there is none.
fn square_window(points: impl Iterator<Item = (f64, f64)>) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        return ((-1.0, 1.0), (-1.0, 1.0));
    }
    let half = 0.5 * (x1 - x0).max(y1 - y0).max(1.0) * 1.05;
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    ((cx - half, cx + half), (cy - half, cy + half))
}

/// The top of a value axis that starts at 0: 5 % above the largest finite value, at least
/// `least`.
fn top_of(values: impl Iterator<Item = f64>, least: f64) -> f64 {
    values.filter(|v| v.is_finite()).fold(least, f64::max) * 1.05
}

/// Writes the trajectories of `history` to `path` (SVG): the truth, the estimates and the
/// predictions planned against, every UAV's path with its sensing intervals, and the base;
/// `label` (for example the bandwidth and strategy) is added to the caption.
pub fn trajectories_svg(path: &Path, history: &History, label: &str) -> Result<(), TrackingError> {
    let err = drawing(path);
    let n = history.uavs();
    let paths: Vec<Vec<(f64, f64)>> = (0..n)
        .map(|i| history.path_m(i).into_iter().filter_map(finite).collect())
        .collect();
    let truth: Vec<(f64, f64)> = history
        .intervals
        .iter()
        .filter_map(|h| finite(h.truth_m))
        .collect();
    let estimates: Vec<(f64, f64)> = history
        .intervals
        .iter()
        .filter_map(|h| finite(h.estimate_m))
        .collect();
    let predictions: Vec<(f64, f64)> = history
        .intervals
        .iter()
        .filter_map(|h| finite(h.predicted_m))
        .collect();
    let bases: Vec<(f64, f64)> = history.bases_m.iter().filter_map(|&b| finite(b)).collect();
    let ((x0, x1), (y0, y1)) = square_window(
        paths
            .iter()
            .flatten()
            .chain(&truth)
            .chain(&estimates)
            .chain(&predictions)
            .chain(&bases)
            .copied(),
    );
    let root = SVGBackend::new(path, (800, 820)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            caption("Target and UAV trajectories", label),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .draw()
        .map_err(&err)?;
    if !bases.is_empty() {
        chart
            .draw_series(
                bases
                    .iter()
                    .map(|&b| TriangleMarker::new(b, 9, BLACK.filled())),
            )
            .map_err(&err)?
            .label(if bases.len() == 1 {
                "base station"
            } else {
                "base stations"
            })
            .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, BLACK.filled()));
    }
    let grey = RGBColor(150, 150, 150);
    chart
        .draw_series(
            predictions
                .iter()
                .map(|&p| Circle::new(p, 3, grey.stroke_width(1))),
        )
        .map_err(&err)?
        .label("prediction planned against")
        .legend(move |(x, y)| Circle::new((x + 10, y), 3, grey.stroke_width(1)));
    chart
        .draw_series(LineSeries::new(
            truth.iter().copied(),
            BLACK.stroke_width(2),
        ))
        .map_err(&err)?
        .label("target (truth)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    let red = RGBColor(200, 40, 40);
    chart
        .draw_series(
            estimates
                .iter()
                .map(|&p| Cross::new(p, 4, red.stroke_width(1))),
        )
        .map_err(&err)?
        .label("estimate after the interval")
        .legend(move |(x, y)| Cross::new((x + 10, y), 4, red.stroke_width(1)));
    for (i, p) in paths.iter().enumerate() {
        let c = colour(i);
        chart
            .draw_series(LineSeries::new(p.iter().copied(), c.stroke_width(2)))
            .map_err(&err)?
            .label(format!("UAV {i} (square: start; dot: sensed there)"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        if let Some(&s) = p.first() {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(s) + Rectangle::new([(-4, -4), (4, 4)], c.stroke_width(2)),
                ))
                .map_err(&err)?;
        }
        let sensed = history.intervals.iter().filter_map(|h| {
            h.sensed
                .get(i)
                .copied()
                .unwrap_or(false)
                .then(|| h.ends_m.get(i).copied().and_then(finite))
                .flatten()
        });
        chart
            .draw_series(sensed.map(|p| Circle::new(p, 4, c.filled())))
            .map_err(&err)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(&err)?;
    root.present().map_err(&err)?;
    Ok(())
}

/// Writes the position error of `history` per decision cycle to `path` (SVG): |hat p - p| in m
/// over the shaded band [0, 2 sqrt(P_xx + P_yy)]; `label` is added to the caption.
pub fn position_error_svg(
    path: &Path,
    history: &History,
    label: &str,
) -> Result<(), TrackingError> {
    let err = drawing(path);
    let cycles = history.len().max(1) as f64;
    let top = top_of(
        history
            .intervals
            .iter()
            .flat_map(|h| [h.error_m(), h.two_sigma_m()]),
        1e-3,
    );
    let root = SVGBackend::new(path, (900, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            caption("Position error of the estimate", label),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..cycles, 0.0..top)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc("decision cycle k (h each)")
        .y_desc("position error (m)")
        .draw()
        .map_err(&err)?;
    let band: Vec<(f64, f64)> = history
        .intervals
        .iter()
        .map(|h| (h.interval as f64, h.two_sigma_m()))
        .filter(|(_, s)| s.is_finite())
        .collect();
    let shade = RGBColor(120, 160, 230);
    if let (Some(first), Some(last)) = (band.first(), band.last()) {
        let mut outline = vec![(first.0, 0.0)];
        outline.extend(band.iter().copied());
        outline.push((last.0, 0.0));
        chart
            .draw_series(std::iter::once(Polygon::new(outline, shade.mix(0.35))))
            .map_err(&err)?
            .label("2 sqrt(P_xx + P_yy), the filter's 2-sigma")
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 20, y + 5)], shade.mix(0.35).filled())
            });
    }
    let red = RGBColor(200, 40, 40);
    chart
        .draw_series(LineSeries::new(
            history
                .intervals
                .iter()
                .map(|h| (h.interval as f64, h.error_m()))
                .filter(|(_, e)| e.is_finite()),
            red.stroke_width(2),
        ))
        .map_err(&err)?
        .label("|estimate - truth|")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(2)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(&err)?;
    root.present().map_err(&err)?;
    Ok(())
}

/// Writes every UAV's remaining energy at the start of each decision cycle k = 0..=K of
/// `history` to `path` (SVG), J; without battery limits (any UAV's), the energy each UAV has
/// drawn so far instead. `label` is added to the caption.
pub fn batteries_svg(path: &Path, history: &History, label: &str) -> Result<(), TrackingError> {
    let err = drawing(path);
    let n = history.uavs();
    let batteries: Option<Vec<Vec<f64>>> = (0..n).map(|i| history.battery_j(i)).collect();
    let (series, title, y_desc) = match batteries {
        Some(b) if n > 0 => (b, "Remaining energy per UAV", "remaining energy e_i (J)"),
        _ => (
            (0..n).map(|i| history.cumulative_energy_j(i)).collect(),
            "Energy drawn per UAV (no battery limit)",
            "energy drawn since the start (J)",
        ),
    };
    let cycles = history.len().max(1) as f64;
    let top = top_of(series.iter().flatten().copied(), 1e-6);
    let root = SVGBackend::new(path, (900, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption(title, label), ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..cycles, 0.0..top)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc("start of decision cycle k (h each)")
        .y_desc(y_desc)
        .draw()
        .map_err(&err)?;
    for (i, s) in series.iter().enumerate() {
        let c = colour(i);
        chart
            .draw_series(LineSeries::new(
                s.iter()
                    .enumerate()
                    .map(|(k, &e)| (k as f64, e))
                    .filter(|(_, e)| e.is_finite()),
                c.stroke_width(2),
            ))
            .map_err(&err)?
            .label(format!("UAV {i}"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    if n > 0 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerLeft)
            .draw()
            .map_err(&err)?;
    }
    root.present().map_err(&err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::history::IntervalHistory;

    /// A two-interval history of two UAVs: UAV 0 senses in interval 1 only.
    fn history(batteries: bool) -> History {
        let battery = |b: f64| batteries.then_some(b);
        let mut h = History::new(
            vec![[0.0, 0.0]],
            vec![[0.0, 100.0], [100.0, 0.0]],
            vec![battery(10.0), battery(10.0)],
            1.0,
        );
        for k in 0..2 {
            let t = k as f64;
            h.intervals.push(IntervalHistory {
                interval: k,
                predicted_m: [20.0 + 10.0 * t, 20.0 + 15.0 * t],
                truth_m: [20.0 + 10.0 * t, 20.0 + 15.0 * t],
                estimate_m: [20.5 + 10.0 * t, 20.0 + 15.0 * t],
                position_covariance_m2: [[0.04, 0.0], [0.0, 0.05]],
                starts_m: vec![[10.0 * t, 100.0], [100.0 - 10.0 * t, 0.0]],
                ends_m: vec![[10.0 * t + 10.0, 100.0], [90.0 - 10.0 * t, 0.0]],
                sensed: vec![k == 1, true],
                energy_j: vec![0.5, 1.0],
                battery_after_j: vec![battery(10.0 - 0.5 * (t + 1.0)), battery(9.0 - t)],
            });
        }
        h
    }

    /// A fresh directory for one test's files.
    fn out_dir(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "uavflow-tracking-figures-{name}-{}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// The file's text, checked to be one whole SVG document.
    fn whole_svg(path: &Path) -> String {
        let text = std::fs::read_to_string(path).unwrap();
        assert!(text.trim_start().starts_with("<svg"), "{}", path.display());
        assert!(text.trim_end().ends_with("</svg>"), "{}", path.display());
        assert_eq!(text.matches("<svg").count(), 1);
        text
    }

    #[test]
    fn every_figure_is_a_whole_svg_with_labelled_axes() {
        let dir = out_dir("whole");
        let h = history(true);
        let t = dir.join(TRAJECTORIES_FILE);
        trajectories_svg(&t, &h, "B = 7 kbit/s").unwrap();
        let text = whole_svg(&t);
        assert!(text.contains("x (m)") && text.contains("y (m)"));
        assert!(text.contains("Target and UAV trajectories: B = 7 kbit/s"));
        assert!(
            text.contains("UAV 1 (square: start; dot: sensed there)")
                && text.contains("base station")
        );
        // Sensing dots: UAV 0 once, UAV 1 twice, filled with the UAVs' colours.
        assert_eq!(text.matches(r##"fill="#285AC8""##).count(), 1, "{text}");
        assert_eq!(text.matches(r##"fill="#1E963C""##).count(), 2, "{text}");

        let e = dir.join(POSITION_ERROR_FILE);
        position_error_svg(&e, &h, "").unwrap();
        let text = whole_svg(&e);
        assert!(text.contains("position error (m)") && text.contains("decision cycle k"));
        assert!(text.contains("<polygon"), "the 2-sigma band");

        let b = dir.join(BATTERIES_FILE);
        batteries_svg(&b, &h, "").unwrap();
        let text = whole_svg(&b);
        assert!(text.contains("remaining energy e_i (J)"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn empty_and_unlimited_histories_still_draw() {
        let dir = out_dir("empty");
        let empty = History::new(vec![[0.0, 0.0]], vec![[0.0, 100.0]], vec![Some(10.0)], 1.0);
        trajectories_svg(&dir.join("t.svg"), &empty, "").unwrap();
        position_error_svg(&dir.join("e.svg"), &empty, "").unwrap();
        batteries_svg(&dir.join("b.svg"), &empty, "").unwrap();
        for f in ["t.svg", "e.svg", "b.svg"] {
            whole_svg(&dir.join(f));
        }
        batteries_svg(&dir.join("u.svg"), &history(false), "").unwrap();
        let text = whole_svg(&dir.join("u.svg"));
        assert!(text.contains("energy drawn since the start (J)"));
        let mut two = history(true);
        two.bases_m.push([150.0, 150.0]);
        trajectories_svg(&dir.join("2.svg"), &two, "").unwrap();
        let text = whole_svg(&dir.join("2.svg"));
        assert!(text.contains("base stations"), "{text}");
        let nobody = History::default();
        trajectories_svg(&dir.join("n.svg"), &nobody, "").unwrap();
        batteries_svg(&dir.join("n2.svg"), &nobody, "").unwrap();
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_unwritable_path_is_an_error_naming_the_file() {
        let path = std::env::temp_dir()
            .join(format!("uavflow-no-such-dir-{}", std::process::id()))
            .join("t.svg");
        let e = trajectories_svg(&path, &history(true), "").unwrap_err();
        assert!(matches!(e, TrackingError::Figure { .. }));
        assert!(e.to_string().contains("t.svg"), "{e}");
    }

    #[test]
    fn the_window_is_square_around_the_points() {
        let ((x0, x1), (y0, y1)) = square_window([(0.0, 0.0), (100.0, 20.0)].into_iter());
        assert!((x1 - x0 - 105.0).abs() < 1e-9 && (y1 - y0 - 105.0).abs() < 1e-9);
        assert!((0.5 * (y0 + y1) - 10.0).abs() < 1e-9);
        assert_eq!(
            square_window(std::iter::empty()),
            ((-1.0, 1.0), (-1.0, 1.0))
        );
    }
}
