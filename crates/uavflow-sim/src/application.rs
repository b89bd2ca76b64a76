//! The [`Application`] trait: what a mission must tell the runner (the decision problem of each
//! interval) and do for it (advance its state once a plan is applied). Implemented here for the
//! mapping application; tracking will implement it too.

use uavflow_mapping::Mission;
use uavflow_model::{Plan, Problem};

use crate::error::ApplicationError;

/// A mission the runner can fly, one decision interval at a time. The runner owns the loop, the
/// solver and the batteries; the application owns everything else (positions, sensors, data
/// types) and never sees a solver.
pub trait Application {
    /// Short name written into traces, such as `mapping`.
    fn name(&self) -> &'static str;

    /// Fleet size n, UAVs; constant over the mission.
    fn fleet_size(&self) -> usize;

    /// Initial energy e_i(0) of every UAV, J (`None`: no battery limit).
    fn initial_batteries_j(&self) -> Vec<Option<f64>>;

    /// Number of intervals the whole mission takes, if known in advance (for progress).
    fn planned_intervals(&self) -> Option<usize>;

    /// Called once before the first interval; applications that draw random numbers seed their
    /// generator with `seed` (mapping has no random element and ignores it).
    fn start(&mut self, seed: u64) -> Result<(), ApplicationError>;

    /// The decision problem of the current interval with remaining energies `batteries_j` (J),
    /// or `None` when the mission is complete.
    fn problem(&mut self, batteries_j: &[Option<f64>])
        -> Result<Option<Problem>, ApplicationError>;

    /// Applies `plan` (already checked) and advances the state by one interval h.
    fn advance(&mut self, plan: &Plan) -> Result<(), ApplicationError>;
}

impl Application for Mission {
    fn name(&self) -> &'static str {
        "mapping"
    }

    fn fleet_size(&self) -> usize {
        self.config().uavs
    }

    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![self.config().battery_j; self.config().uavs]
    }

    fn planned_intervals(&self) -> Option<usize> {
        Some(Mission::planned_intervals(self))
    }

    fn start(&mut self, _seed: u64) -> Result<(), ApplicationError> {
        Ok(())
    }

    fn problem(
        &mut self,
        batteries_j: &[Option<f64>],
    ) -> Result<Option<Problem>, ApplicationError> {
        Ok(Mission::problem(self, batteries_j)?)
    }

    /// The paths are fixed in mapping: the plan does not change the flight.
    fn advance(&mut self, _plan: &Plan) -> Result<(), ApplicationError> {
        Mission::advance(self);
        Ok(())
    }
}
