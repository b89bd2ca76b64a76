//! What a run records, as plain data: the run's start information ([`RunInfo`]), one
//! [`TraceRow`] per finished interval, why the run stopped ([`StopReason`]), its totals
//! ([`Summary`]) and its [`Lifetime`]. The writers and readers of these live in [`crate::trace`].

mod lifetime;
mod row;
mod summary;

use serde::{Deserialize, Serialize};
use uavflow_mission::Column;

pub use lifetime::{Depletion, Lifetime, Until};
pub(crate) use row::IntervalRecord;
pub use row::{normalised, LinkRow, LinkTarget, MotionRow, TraceRow, UavRow, RULE};
pub use summary::{median, StopReason, Summary, UavSummary};

/// What is known when a run starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// Mission name, such as `mapping`.
    pub application: String,
    /// Backend name, such as `enumerate`.
    pub solver: String,
    /// Fleet size n, UAVs.
    pub uavs: usize,
    /// Intervals the mission takes, if the mission knows (the interval limit applied).
    pub planned_intervals: Option<usize>,
    /// Seed handed to the mission.
    pub seed: u64,
    /// Whether the mission decides the UAVs' motion (the trace then has motion columns).
    #[serde(default)]
    pub decides_motion: bool,
    /// The mission's own trace columns, in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub columns: Vec<Column>,
}
