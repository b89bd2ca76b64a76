//! Observers of a run: the runner reports the start, every finished interval and the end to each
//! of them (progress bars, trace files). An observer's error stops the run.

use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::summary::Summary;
use crate::trace::TraceRow;

/// What is known when a run starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// Application name, such as `mapping`.
    pub application: String,
    /// Backend name, such as `enumerate`.
    pub solver: String,
    /// Fleet size n, UAVs.
    pub uavs: usize,
    /// Intervals the mission takes, if the application knows (the interval limit applied).
    pub planned_intervals: Option<usize>,
    /// Seed handed to the application.
    pub seed: u64,
}

/// Something that watches a run. Every method has a default that does nothing.
pub trait Observer {
    /// Called once before the first interval.
    fn start(&mut self, _info: &RunInfo) -> Result<(), SimError> {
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
