//! The mission runner of uavflow: it flies any [`uavflow_mission::Mission`] (a mission that
//! states one decision interval at a time) with any `&dyn Solver`, and owns the time loop, the
//! batteries, the re-check of every decision, the stop flag, the observers and the traces. It
//! names no mission: each mission implements the trait in its own crate.
//!
//! - [`Runner`]: the loop (argmin-style: the solver solves one interval, the runner does the
//!   rest); [`RunOptions`], [`Outcome`].
//! - [`record`]: what a run records, as data: [`RunInfo`], [`TraceRow`], [`StopReason`],
//!   [`Summary`].
//! - [`Observer`]: progress and other watchers; [`trace`]: the CSV and JSON Lines
//!   [`TraceWriter`] (flushed per interval) and readers.
//! - [`config`]: the `[run]` table of mission files and the mission-file parsers.
//! - [`figures`]: SVG figures of any trace.
//!
//! ```
//! use uavflow_mission::{Mission, MissionError, Record, Step};
//! use uavflow_model::{Interval, Snapshot};
//! use uavflow_sim::{Runner, StopReason};
//! use uavflow_solvers::Backend;
//!
//! /// Three intervals of one UAV 100 m from the base.
//! struct Hover { left: usize }
//!
//! impl Mission for Hover {
//!     fn name(&self) -> &str { "hover" }
//!     fn fleet_size(&self) -> usize { 1 }
//!     fn interval(&mut self, _: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
//!         if self.left == 0 { return Ok(None); }
//!         Ok(Some(Interval::Fixed(Snapshot::parse_problem(r#"{
//!           "uavs": [ { "position": [0.0, 100.0] } ], "base": [0.0, 0.0],
//!           "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ], "sensors": [ [0] ],
//!           "radio": { "packet_bits": 1024, "bandwidth_bps": 7000.0, "interval_s": 1.0,
//!             "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
//!             "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
//!             "path_loss_exponent": 2.0 } }"#)?)))
//!     }
//!     fn advance(&mut self, _: &Step<'_>) -> Result<Record, MissionError> {
//!         self.left -= 1;
//!         Ok(Record::new())
//!     }
//! }
//!
//! let solver = Backend::default_backend().solver()?;
//! let mut mission = Hover { left: 3 };
//! let outcome = Runner::new(&mut mission, solver.as_ref()).run()?;
//! assert_eq!(outcome.summary.stop, StopReason::MissionComplete);
//! // 5 packets * 1024 bit * (50 + 45 + 0.1 * 100^2) nJ/bit = 5.6064 mJ per interval.
//! assert!((outcome.summary.energy_j - 3.0 * 5.6064e-3).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod config;
mod error;
pub mod figures;
mod observer;
pub mod record;
mod runner;
pub mod trace;

pub use config::RunSettings;
pub use error::{ConfigError, SimError};
pub use observer::Observer;
pub use record::{
    median, Depletion, Lifetime, RunInfo, StopReason, Summary, TraceRow, UavSummary, Until,
};
pub use runner::{Outcome, RunOptions, Runner};
pub use trace::{SnapshotWriter, TraceWriter};
