//! Observers of a run: the runner reports the start, every interval's problem, every finished
//! interval and the end to each of them (progress bars, trace files). An observer's error stops the run.

use uavflow_model::Interval;

use crate::error::SimError;
use crate::record::{RunInfo, Summary, TraceRow};

/// Something that watches a run. Every method has a default that does nothing.
pub trait Observer {
    /// Called once before the first interval.
    fn start(&mut self, _info: &RunInfo) -> Result<(), SimError> {
        Ok(())
    }

    /// Called with interval `k`'s problem before it is decided.
    fn question(&mut self, _k: usize, _interval: &Interval) -> Result<(), SimError> {
        Ok(())
    }

    /// Called after every finished interval, with its trace row.
    fn interval(&mut self, _row: &TraceRow) -> Result<(), SimError> {
        Ok(())
    }

    /// Called once when the run stops, whatever the reason.
    fn finish(&mut self, _summary: &Summary) -> Result<(), SimError> {
        Ok(())
    }
}
