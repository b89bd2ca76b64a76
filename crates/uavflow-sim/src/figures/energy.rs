//! Normalised energy per decision cycle (the paper's "normalised total energy ... with respect
//! to the baseline scheme" figures), one line per run.

use std::path::Path;

use plotters::prelude::*;

use super::{drawing, COLOURS};
use crate::error::SimError;
use crate::record::TraceRow;

/// Writes energy / baseline per decision cycle k for each `(label, rows)` run to `path` (SVG).
pub fn normalised_energy_svg(path: &Path, runs: &[(&str, &[TraceRow])]) -> Result<(), SimError> {
    let series: Vec<(&str, Vec<(usize, f64)>)> = runs
        .iter()
        .map(|(label, rows)| {
            let points = rows.iter().map(|r| (r.interval, r.normalised)).collect();
            (*label, points)
        })
        .collect();
    ratio_per_cycle_svg(
        path,
        "Normalised total energy per decision cycle (1 = baseline)",
        "energy / baseline",
        &series,
    )
}

/// Writes a ratio per decision cycle k (one `(label, [(k, ratio)])` line per run, a dashed line
/// at 1) to `path` (SVG), with `caption` and the y axis named `y_desc`; non-finite ratios are
/// left out.
pub fn ratio_per_cycle_svg(
    path: &Path,
    caption: &str,
    y_desc: &str,
    runs: &[(&str, Vec<(usize, f64)>)],
) -> Result<(), SimError> {
    let err = drawing(path);
    let cycles = runs
        .iter()
        .flat_map(|(_, points)| points.iter().map(|&(k, _)| k + 1))
        .max()
        .unwrap_or(0)
        .max(1);
    let top = runs
        .iter()
        .flat_map(|(_, points)| points.iter().map(|&(_, v)| v))
        .filter(|v| v.is_finite())
        .fold(1.0f64, f64::max)
        * 1.05;
    let root = SVGBackend::new(path, (900, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..cycles as f64, 0.0..top)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc("decision cycle k (h each)")
        .y_desc(y_desc)
        .draw()
        .map_err(&err)?;
    chart
        .draw_series(DashedLineSeries::new(
            vec![(0.0, 1.0), (cycles as f64, 1.0)],
            6,
            4,
            BLACK.stroke_width(1),
        ))
        .map_err(&err)?;
    for (k, (label, points)) in runs.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                points
                    .iter()
                    .filter(|(_, v)| v.is_finite())
                    .map(|&(k, v)| (k as f64, v)),
                colour.stroke_width(2),
            ))
            .map_err(&err)?
            .label(*label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    if !runs.is_empty() {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(&err)?;
    }
    root.present().map_err(&err)?;
    Ok(())
}
