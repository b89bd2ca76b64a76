//! Figures of any mission's trace as SVG files (plotters' SVG backend, no fonts or bitmaps): the
//! normalised energy per decision cycle, the aggregator timeline, and line charts of any series
//! over time. A mission's own figures live in its crate.

mod energy;
mod lines;
mod timeline;

use std::path::Path;

use plotters::style::RGBColor;

pub use energy::{normalised_energy_svg, ratio_per_cycle_svg};
pub use lines::{lines_svg, Axes, Corner, Series};
pub use timeline::aggregator_timeline_svg;

/// Line colours of up to eight runs, then repeated.
const COLOURS: [RGBColor; 8] = [
    RGBColor(40, 90, 200),
    RGBColor(200, 40, 40),
    RGBColor(30, 150, 60),
    RGBColor(150, 60, 170),
    RGBColor(220, 130, 20),
    RGBColor(20, 150, 160),
    RGBColor(110, 110, 110),
    RGBColor(160, 110, 40),
];

use crate::error::SimError;

/// File name of the normalised-energy figure.
pub const ENERGY_FILE: &str = "normalised_energy.svg";
/// File name of the aggregator-timeline figure.
pub const AGGREGATORS_FILE: &str = "aggregators.svg";

/// Turns a plotting error into a [`SimError::Figure`] for `path`.
fn drawing<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> SimError + '_ {
    move |e| SimError::Figure {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}
