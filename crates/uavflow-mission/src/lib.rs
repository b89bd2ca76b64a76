//! The mission interface of uavflow: the [`Mission`] trait that every application (mapping,
//! tracking, a user's own) implements in its own crate, and the [`Record`] of columns a mission
//! adds to the trace. The runner (`uavflow-sim`) flies any `&mut dyn Mission` with any solver;
//! it names no mission, and a mission never sees a solver.
//!
//! Each decision interval k:
//! 1. the runner asks [`Mission::interval`] for the interval at the current state, with the
//!    remaining batteries: fixed positions ([`Interval::Fixed`]) or motion as a decision too
//!    ([`Interval::Moving`], the contract's `target` and `motion`);
//! 2. it solves the interval with the user's solver, re-checks the decision with the model's
//!    checker and drains the batteries;
//! 3. it hands the checked [`Step`] to [`Mission::advance`], which moves the mission's state by
//!    one interval and returns the interval's [`Record`] (one value per declared column).
//!
//! ```
//! use uavflow_mission::{Column, Mission, MissionError, Record, Step};
//! use uavflow_model::{Interval, Snapshot};
//!
//! /// One interval of a fixed two-UAV relay, then done.
//! struct Once(bool);
//!
//! impl Mission for Once {
//!     fn name(&self) -> &str { "once" }
//!     fn fleet_size(&self) -> usize { 2 }
//!     fn columns(&self) -> Vec<Column> { vec![Column::new("note", "a word")] }
//!     fn interval(&mut self, _: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
//!         if self.0 { return Ok(None); }
//!         let problem = Snapshot::parse_problem(r#"{
//!           "uavs": [ { "position": [200.0, 0.0] }, { "position": [100.0, 0.0] } ],
//!           "base": [0.0, 0.0],
//!           "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
//!           "sensors": [ [0], [] ],
//!           "radio": { "packet_bits": 1024, "bandwidth_bps": 20000.0, "interval_s": 1.0,
//!             "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
//!             "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
//!             "path_loss_exponent": 2.0 } }"#)?;
//!         Ok(Some(Interval::Fixed(problem)))
//!     }
//!     fn advance(&mut self, step: &Step<'_>) -> Result<Record, MissionError> {
//!         self.0 = true;
//!         let mut r = Record::new();
//!         r.push("note", format!("{} links", step.decision.plan.links.len()));
//!         Ok(r)
//!     }
//! }
//! let mut m = Once(false);
//! assert!(m.interval(&[None, None])?.is_some());
//! # Ok::<(), MissionError>(())
//! ```

pub mod file;
mod record;

pub use record::{Column, Record};

use uavflow_model::{Decision, Evaluation, Interval, Problem};

/// An application's own error, carried up to the runner unchanged (the runner adds the interval).
pub type MissionError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// One finished interval as the runner hands it back to the mission: the checked decision, the
/// problem it was checked against (for a motion interval: at the chosen end positions) and the
/// checker's evaluation of it.
#[derive(Debug, Clone, Copy)]
pub struct Step<'a> {
    /// Decision interval k (0-based).
    pub interval: usize,
    /// The routing plan and, for a motion interval, every UAV's motion; already checked.
    pub decision: &'a Decision,
    /// The problem the decision was checked against (end positions for a motion interval).
    pub problem: &'a Problem,
    /// Energies and loads recomputed by the model's checker.
    pub evaluation: &'a Evaluation,
}

/// A mission the runner can fly, one decision interval at a time. The runner owns the loop, the
/// solver, the batteries and the traces; the mission owns everything else (positions, sensors,
/// data types, filters) and never sees a solver.
pub trait Mission {
    /// Short name written into traces, such as `mapping`.
    fn name(&self) -> &str;

    /// Fleet size n, UAVs; constant over the mission.
    fn fleet_size(&self) -> usize;

    /// Initial energy e_i(0) of every UAV, J (`None`: no battery limit). Default: no limits.
    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![None; self.fleet_size()]
    }

    /// Number of intervals the whole mission takes, if known in advance (for progress).
    fn planned_intervals(&self) -> Option<usize> {
        None
    }

    /// Whether the mission states motion intervals, so that the trace carries every UAV's
    /// speed, heading and end position. Default: positions are fixed data.
    fn decides_motion(&self) -> bool {
        false
    }

    /// The mission's own trace columns, in order; every [`Record`] that
    /// [`Mission::advance`] returns has exactly these. Default: none.
    fn columns(&self) -> Vec<Column> {
        Vec::new()
    }

    /// Called once before the first interval; missions that draw random numbers seed their
    /// generator with `seed`. Default: nothing to do.
    fn start(&mut self, _seed: u64) -> Result<(), MissionError> {
        Ok(())
    }

    /// The decision interval at the current state with remaining energies `batteries_j` (J per
    /// UAV), or `None` when the mission is complete.
    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError>;

    /// The mission's own decision for `interval` (a rule or a protocol flown for comparison,
    /// such as every sensor sending straight to the base), or `None` (the default) to have the
    /// runner solve the interval with the user's solver. The runner checks a mission's decision
    /// exactly as it checks a solver's, and stops the run with the checker's reason when it
    /// breaks a constraint.
    fn decide(&mut self, _interval: &Interval) -> Result<Option<Decision>, MissionError> {
        Ok(None)
    }

    /// Applies the checked decision of `step`, advances the state by one interval h, and returns
    /// the interval's values of [`Mission::columns`].
    fn advance(&mut self, step: &Step<'_>) -> Result<Record, MissionError>;

    /// The mission's own summary fields at the end of the run (default: none).
    fn summary(&self) -> Record {
        Record::new()
    }
}
