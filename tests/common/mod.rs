//! Helpers shared by the cross-crate tests.

use uavflow_sim::TraceRow;

/// Rows with their solve times zeroed (the only field that differs between identical runs).
pub fn without_times(rows: &[TraceRow]) -> Vec<TraceRow> {
    rows.iter()
        .cloned()
        .map(|mut r| {
            r.solve_s = 0.0;
            r
        })
        .collect()
}
