//! Figures of any mission's trace as SVG files (plotters' SVG backend, no fonts or bitmaps): the
//! normalised energy per decision cycle and the aggregator timeline. A mission's own figures
//! live in its crate.

mod energy;
mod timeline;

use std::path::Path;

pub use energy::{normalised_energy_svg, ratio_per_cycle_svg};
pub use timeline::aggregator_timeline_svg;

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
