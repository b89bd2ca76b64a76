//! Why a run stopped, and the totals of a run computed from its trace rows.

use serde::{Deserialize, Serialize};
use uavflow_mission::Record;

use super::lifetime::Lifetime;
use super::row::{normalised, TraceRow, UavRow};
use super::RunInfo;

/// Why a run stopped (a normal end, not an error).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StopReason {
    /// Every UAV finished its part of the mission.
    MissionComplete,
    /// Interval `interval` cannot be flown: UAV `uav` needs `needed_j` J (in the cheapest plan
    /// without battery limits) and has `left_j` J.
    BatteryDepleted {
        /// The interval that could not be flown (0-based).
        interval: usize,
        /// The UAV whose battery would go below zero (0-based).
        uav: usize,
        /// Its energy in the cheapest plan without battery limits, J.
        needed_j: f64,
        /// Its remaining energy, J.
        left_j: f64,
    },
    /// Interval `interval` is infeasible for a reason other than the batteries.
    Infeasible {
        /// The interval (0-based).
        interval: usize,
        /// The solver's reason.
        reason: String,
    },
    /// A solver limit stopped interval `interval` before any plan was found.
    LimitReached {
        /// The interval (0-based).
        interval: usize,
        /// The solver's reason.
        reason: String,
    },
    /// The stop flag was raised (Ctrl-C); the run stopped after the interval in progress.
    Interrupted,
    /// The configured maximum number of intervals was reached.
    IntervalLimit,
}

impl StopReason {
    /// The reason in words.
    pub fn describe(&self) -> String {
        match self {
            StopReason::MissionComplete => "mission complete".into(),
            StopReason::BatteryDepleted {
                interval,
                uav,
                needed_j,
                left_j,
            } => format!(
                "battery depleted: interval {interval} needs {needed_j:.6e} J from UAV {uav}, \
                 which has {left_j:.6e} J left"
            ),
            StopReason::Infeasible { interval, reason } => {
                format!("interval {interval} is infeasible: {reason}")
            }
            StopReason::LimitReached { interval, reason } => {
                format!("the solver's limit stopped interval {interval} without a plan: {reason}")
            }
            StopReason::Interrupted => "interrupted (stop flag raised)".into(),
            StopReason::IntervalLimit => "interval limit reached".into(),
        }
    }
}

/// One UAV over the whole run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UavSummary {
    /// Total energy sum_k E_i(k), J.
    pub energy_j: f64,
    /// Total baseline energy at the same states, J.
    pub baseline_j: f64,
    /// Intervals in which the UAV aggregated at least one data type.
    pub aggregator_intervals: usize,
    /// Intervals in which the UAV relayed at least one data type.
    pub relay_intervals: usize,
    /// Intervals in which the UAV sensed at least one data type.
    pub sensor_intervals: usize,
    /// Remaining energy at the end, J (`None`: no battery limit).
    pub battery_left_j: Option<f64>,
}

/// The totals of a run; every sum is over the trace rows, in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// The run's start information.
    pub info: RunInfo,
    /// Why the run stopped.
    pub stop: StopReason,
    /// Finished intervals.
    pub intervals: usize,
    /// Mission time flown, sum of the intervals' h, s.
    pub mission_time_s: f64,
    /// Total energy, J.
    pub energy_j: f64,
    /// Total baseline energy, J.
    pub baseline_j: f64,
    /// energy_j / baseline_j (dimensionless).
    pub normalised: f64,
    /// 1 - normalised, the fraction of the baseline energy saved (dimensionless).
    pub saving: f64,
    /// Median of the per-interval normalised energies (dimensionless; 1 without intervals).
    pub normalised_median: f64,
    /// Per UAV.
    pub uavs: Vec<UavSummary>,
    /// Median solve time, s.
    pub solve_s_median: f64,
    /// Longest solve time, s.
    pub solve_s_worst: f64,
    /// The mission's own summary fields.
    #[serde(default, skip_serializing_if = "Record::is_empty")]
    pub mission: Record,
    /// FND, HND, LND and the data delivered (every UAV out of energy, in order).
    #[serde(default)]
    pub lifetime: Lifetime,
}

/// The sum of `values` in order, starting from +0 (an empty sum is 0, not -0).
fn total(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |a, b| a + b)
}

/// Median of `v`, in `v`'s unit (mean of the two middle values for an even count), 0 when empty;
/// the one median of the workspace (xtask's measurements use it too).
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => 0.0,
        k if k % 2 == 1 => s[k / 2],
        k => 0.5 * (s[k / 2 - 1] + s[k / 2]),
    }
}

impl Summary {
    /// The summary of `rows` (in interval order) for a run that stopped for `stop`, with the
    /// mission's own fields `mission` and its `lifetime`.
    pub fn new(
        info: RunInfo,
        stop: StopReason,
        rows: &[TraceRow],
        interval_s: f64,
        mission: Record,
        lifetime: Lifetime,
    ) -> Summary {
        let n = info.uavs;
        let energy_j = total(rows.iter().map(|r| r.energy_j));
        let baseline_j = total(rows.iter().map(|r| r.baseline_j));
        let count = |i: usize, f: &dyn Fn(&UavRow) -> bool| {
            rows.iter().filter(|r| r.uavs.get(i).is_some_and(f)).count()
        };
        let uavs = (0..n)
            .map(|i| UavSummary {
                energy_j: total(
                    rows.iter()
                        .filter_map(|r| r.uavs.get(i))
                        .map(|u| u.energy_j),
                ),
                baseline_j: total(
                    rows.iter()
                        .filter_map(|r| r.uavs.get(i))
                        .map(|u| u.baseline_j),
                ),
                aggregator_intervals: count(i, &|u| !u.aggregator.is_empty()),
                relay_intervals: count(i, &|u| !u.relay.is_empty()),
                sensor_intervals: count(i, &|u| !u.sensor.is_empty()),
                battery_left_j: rows
                    .last()
                    .and_then(|r| r.uavs.get(i))
                    .and_then(|u| u.battery_j),
            })
            .collect();
        let solve: Vec<f64> = rows.iter().map(|r| r.solve_s).collect();
        let norm: Vec<f64> = rows.iter().map(|r| r.normalised).collect();
        let total_normalised = normalised(energy_j, baseline_j);
        Summary {
            info,
            stop,
            intervals: rows.len(),
            mission_time_s: rows.len() as f64 * interval_s,
            energy_j,
            baseline_j,
            normalised: total_normalised,
            saving: 1.0 - total_normalised,
            normalised_median: if norm.is_empty() { 1.0 } else { median(&norm) },
            uavs,
            solve_s_median: median(&solve),
            solve_s_worst: solve.iter().copied().fold(0.0, f64::max),
            mission,
            lifetime,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_run_totals_plus_zero() {
        let info = RunInfo {
            application: "mapping".into(),
            solver: "enumerate".into(),
            uavs: 2,
            planned_intervals: None,
            seed: 0,
            decides_motion: false,
            columns: Vec::new(),
        };
        let s = Summary::new(
            info,
            StopReason::Interrupted,
            &[],
            5.0,
            Record::new(),
            Lifetime::default(),
        );
        assert!(s.energy_j == 0.0 && s.energy_j.is_sign_positive());
        assert!(s.uavs[1].baseline_j.is_sign_positive());
        assert_eq!(s.normalised, 1.0);
    }

    #[test]
    fn medians() {
        assert_eq!(median(&[]), 0.0);
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        // Six values: (3 + 5) / 2 = 4.
        assert_eq!(median(&[9.0, 1.0, 5.0, 3.0, 2.0, 7.0]), 4.0);
    }
}
