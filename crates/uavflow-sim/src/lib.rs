//! The mission runner of uavflow: it flies an [`Application`] (a mission that states one
//! decision problem per interval) with any `&dyn Solver`, one interval at a time, and owns the
//! time loop, the batteries, the stop flag, the observers and the traces.
//!
//! - [`Runner`]: the loop (argmin-style: the solver solves one interval, the runner does the
//!   rest); [`RunOptions`], [`Outcome`], [`StopReason`], [`Summary`].
//! - [`Application`]: the trait a mission implements; implemented for
//!   [`uavflow_mapping::Mission`].
//! - [`trace`]: [`TraceRow`], the CSV and JSON Lines [`TraceWriter`] (flushed per interval) and
//!   readers. [`Observer`]: progress and other watchers.
//! - [`config`]: the TOML/JSON mission file of `uavflow simulate mapping`.
//! - [`figures`]: SVG figures.
//!
//! ```
//! use uavflow_mapping::{MappingConfig, Mission, Region};
//! use uavflow_sim::{Runner, StopReason};
//! use uavflow_solvers::Backend;
//!
//! // A small region so that the example runs quickly: 4 lanes, 2 UAVs.
//! let config = MappingConfig {
//!     uavs: 2,
//!     region: Region { length_m: 300.0, width_m: 100.0 },
//!     ..MappingConfig::default()
//! };
//! let mut mission = Mission::new(config)?;
//! let solver = Backend::default_backend().solver()?;
//! let outcome = Runner::new(&mut mission, solver.as_ref()).run()?;
//! assert_eq!(outcome.summary.stop, StopReason::MissionComplete);
//! assert!(outcome.summary.energy_j <= outcome.summary.baseline_j);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod application;
pub mod config;
mod error;
pub mod figures;
mod observer;
mod runner;
mod summary;
pub mod trace;

pub use application::Application;
pub use config::{MappingRun, RunSettings};
pub use error::{ApplicationError, ConfigError, SimError};
pub use observer::{Observer, RunInfo};
pub use runner::{Outcome, RunOptions, Runner};
pub use summary::{median, StopReason, Summary, UavSummary};
pub use trace::{TraceRow, TraceWriter};
