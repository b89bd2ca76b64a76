//! The aggregator timeline (the paper's "aggregator node assignments at different time steps"):
//! one band per UAV, filled in every decision cycle in which the UAV aggregates a data type.

use std::path::Path;

use plotters::prelude::*;

use super::drawing;
use crate::error::SimError;
use crate::record::TraceRow;

/// Writes the aggregator timeline of a run of `uavs` UAVs to `path` (SVG).
pub fn aggregator_timeline_svg(
    path: &Path,
    rows: &[TraceRow],
    uavs: usize,
) -> Result<(), SimError> {
    let err = drawing(path);
    let cycles = rows.len().max(1) as f64;
    let n = uavs.max(1);
    let height = 140 + 60 * n as u32;
    let root = SVGBackend::new(path, (900, height.min(2000))).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Aggregator role per decision cycle (filled: aggregates a data type)",
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..cycles, -0.5..(n as f64 - 0.5))
        .map_err(&err)?;
    let label = |v: &f64| {
        let i = v.round();
        if (v - i).abs() < 1e-6 && i >= 0.0 {
            format!("UAV {i}")
        } else {
            String::new()
        }
    };
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(n)
        .y_label_formatter(&label)
        .x_desc("decision cycle k (h each)")
        .draw()
        .map_err(&err)?;
    let green = RGBColor(30, 150, 60);
    let bars = rows.iter().flat_map(|r| {
        (0..n).filter(|&i| r.aggregates(i)).map(move |i| {
            let k = r.interval as f64;
            Rectangle::new(
                [(k, i as f64 - 0.35), (k + 1.0, i as f64 + 0.35)],
                green.filled(),
            )
        })
    });
    chart.draw_series(bars).map_err(&err)?;
    root.present().map_err(&err)?;
    Ok(())
}
