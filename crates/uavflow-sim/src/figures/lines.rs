//! A line chart of any series: one line per run over a common x axis, both axes named with
//! their units, and a legend.

use std::path::Path;

use plotters::prelude::*;

use super::{drawing, COLOURS};
use crate::error::SimError;

/// One line of a [`lines_svg`] chart: its legend label and its points (x, y) in the axes' units,
/// in drawing order; non-finite points are left out.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend's label.
    pub label: String,
    /// The points (x, y), in the units of [`Axes`].
    pub points: Vec<(f64, f64)>,
}

/// Where a chart's legend sits inside the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    /// Top left.
    UpperLeft,
    /// Top right.
    UpperRight,
    /// Bottom left.
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

/// The caption, the axis descriptions (with units) and the legend's place of a chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Axes<'a> {
    /// The chart's caption.
    pub caption: &'a str,
    /// The x axis, with its unit, such as `mission time (s)`.
    pub x_desc: &'a str,
    /// The y axis, with its unit.
    pub y_desc: &'a str,
    /// Where the legend goes.
    pub legend: Corner,
}

/// Writes `series` as lines to `path` (SVG), 900 x 480 px; the axes start at 0 (or at the
/// smallest value below it) and end 5 % above the largest value.
pub fn lines_svg(path: &Path, axes: &Axes<'_>, series: &[Series]) -> Result<(), SimError> {
    let err = drawing(path);
    let finite = || {
        series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .filter(|(x, y)| x.is_finite() && y.is_finite())
    };
    let span = |lo: f64, hi: f64| {
        let hi = if hi > lo { hi } else { lo + 1.0 };
        lo..hi + 0.05 * (hi - lo)
    };
    let x_lo = finite().map(|p| p.0).fold(0.0f64, f64::min);
    let x_hi = finite().map(|p| p.0).fold(0.0f64, f64::max);
    let y_lo = finite().map(|p| p.1).fold(0.0f64, f64::min);
    let y_hi = finite().map(|p| p.1).fold(0.0f64, f64::max);
    let root = SVGBackend::new(path, (900, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(axes.caption, ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(span(x_lo, x_hi), span(y_lo, y_hi))
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc(axes.x_desc)
        .y_desc(axes.y_desc)
        .draw()
        .map_err(&err)?;
    for (k, s) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                s.points
                    .iter()
                    .copied()
                    .filter(|(x, y)| x.is_finite() && y.is_finite()),
                colour.stroke_width(2),
            ))
            .map_err(&err)?
            .label(s.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    if !series.is_empty() {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .position(match axes.legend {
                Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
                Corner::UpperRight => SeriesLabelPosition::UpperRight,
                Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
                Corner::LowerRight => SeriesLabelPosition::LowerRight,
            })
            .draw()
            .map_err(&err)?;
    }
    root.present().map_err(&err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chart_names_its_axes_and_every_series_in_the_legend() {
        let dir = std::env::temp_dir().join(format!("uavflow-lines-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("lines.svg");
        let series = [
            Series {
                label: "alpha".into(),
                points: vec![(0.0, 3.0), (5.0, 2.0), (10.0, f64::NAN)],
            },
            Series {
                label: "beta".into(),
                points: vec![(0.0, 3.0), (10.0, 1.0)],
            },
        ];
        let axes = Axes {
            caption: "UAVs alive",
            x_desc: "mission time (s)",
            y_desc: "UAVs with energy left",
            legend: Corner::UpperRight,
        };
        lines_svg(&path, &axes, &series).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for text in [
            "UAVs alive",
            "mission time (s)",
            "UAVs with energy left",
            "alpha",
            "beta",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
