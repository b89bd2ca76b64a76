//! What a [`crate::Tracker`] keeps of every finished interval for its own figures: the truth,
//! the filter's prediction and estimate with its position covariance, every UAV's start and
//! end position, who sensed, and the energies and batteries.

use serde::{Deserialize, Serialize};

/// One finished decision interval as the tracker saw it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntervalHistory {
    /// Decision interval k (0-based).
    pub interval: usize,
    /// The target position the interval was planned against (the filter's prediction), m.
    pub predicted_m: [f64; 2],
    /// The true target position the sensors measured, m.
    pub truth_m: [f64; 2],
    /// The estimated target position after fusing the interval's measurements, m.
    pub estimate_m: [f64; 2],
    /// The position block [[P_xx, P_xy], [P_yx, P_yy]] of the estimate's covariance, m^2.
    pub position_covariance_m2: [[f64; 2]; 2],
    /// Every UAV's position at the start of the interval, m.
    pub starts_m: Vec<[f64; 2]>,
    /// Every UAV's position at the end of the interval (where it sensed and sent from), m.
    pub ends_m: Vec<[f64; 2]>,
    /// Per UAV, whether it sensed the target in this interval.
    pub sensed: Vec<bool>,
    /// Per UAV, its energy E_i in this interval, J.
    pub energy_j: Vec<f64>,
    /// Per UAV, its remaining energy after the interval, J (`None`: no battery limit).
    pub battery_after_j: Vec<Option<f64>>,
}

impl IntervalHistory {
    /// The estimate's error |hat p - p|, m.
    pub fn error_m(&self) -> f64 {
        let dx = self.estimate_m[0] - self.truth_m[0];
        let dy = self.estimate_m[1] - self.truth_m[1];
        dx.hypot(dy)
    }

    /// The trace of the position covariance, P_xx + P_yy, m^2.
    pub fn position_covariance_trace_m2(&self) -> f64 {
        self.position_covariance_m2[0][0] + self.position_covariance_m2[1][1]
    }

    /// Twice the root of the position covariance's trace, 2 sqrt(P_xx + P_yy), m: twice the
    /// root-mean-square position error the filter expects (0 for a non-positive trace).
    pub fn two_sigma_m(&self) -> f64 {
        2.0 * self.position_covariance_trace_m2().max(0.0).sqrt()
    }
}

/// The tracker's record of a whole mission so far, one [`IntervalHistory`] per finished
/// interval, with the fixed points of the mission (the bases, the UAVs' start positions and
/// batteries).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    /// Base-station positions, m (at least one in a mission's history).
    pub bases_m: Vec<[f64; 2]>,
    /// The UAVs' start positions at interval 0, m.
    pub start_m: Vec<[f64; 2]>,
    /// The UAVs' initial energies e_i(0), J (`None`: no battery limit).
    pub initial_batteries_j: Vec<Option<f64>>,
    /// The decision interval h, s.
    pub interval_s: f64,
    /// The finished intervals, in order.
    pub intervals: Vec<IntervalHistory>,
}

impl History {
    /// An empty history of a mission that starts with UAVs at `start_m` (m) and batteries
    /// `initial_batteries_j` (J), bases at `bases_m` (m), interval `interval_s` (s).
    pub fn new(
        bases_m: Vec<[f64; 2]>,
        start_m: Vec<[f64; 2]>,
        initial_batteries_j: Vec<Option<f64>>,
        interval_s: f64,
    ) -> History {
        History {
            bases_m,
            start_m,
            initial_batteries_j,
            interval_s,
            intervals: Vec::new(),
        }
    }

    /// Number of UAVs, from the start positions.
    pub fn uavs(&self) -> usize {
        self.start_m.len()
    }

    /// Number of finished intervals.
    pub fn len(&self) -> usize {
        self.intervals.len()
    }

    /// Whether no interval has finished yet.
    pub fn is_empty(&self) -> bool {
        self.intervals.is_empty()
    }

    /// UAV `i`'s path: its start position, then its end position of every interval, m
    /// (empty for a UAV the history does not have).
    pub fn path_m(&self, i: usize) -> Vec<[f64; 2]> {
        let Some(&start) = self.start_m.get(i) else {
            return Vec::new();
        };
        std::iter::once(start)
            .chain(
                self.intervals
                    .iter()
                    .filter_map(|h| h.ends_m.get(i).copied()),
            )
            .collect()
    }

    /// UAV `i`'s remaining energy at the start of every decision cycle k = 0..=len (the
    /// initial battery, then after each interval), J; `None` when it has no battery limit.
    pub fn battery_j(&self, i: usize) -> Option<Vec<f64>> {
        let first = self.initial_batteries_j.get(i).copied().flatten()?;
        let mut v = vec![first];
        for h in &self.intervals {
            v.push(h.battery_after_j.get(i).copied().flatten()?);
        }
        Some(v)
    }

    /// UAV `i`'s energy drawn up to the start of every decision cycle k = 0..=len, J (0 first).
    pub fn cumulative_energy_j(&self, i: usize) -> Vec<f64> {
        let mut total = 0.0;
        std::iter::once(0.0)
            .chain(self.intervals.iter().map(|h| {
                total += h.energy_j.get(i).copied().unwrap_or(0.0);
                total
            }))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(k: usize, ends: [[f64; 2]; 2], energy: [f64; 2], after: [f64; 2]) -> IntervalHistory {
        IntervalHistory {
            interval: k,
            predicted_m: [0.0, 0.0],
            truth_m: [3.0, 4.0],
            estimate_m: [0.0, 0.0],
            position_covariance_m2: [[0.5, 0.1], [0.1, 1.5]],
            starts_m: vec![[0.0, 0.0]; 2],
            ends_m: ends.to_vec(),
            sensed: vec![true, false],
            energy_j: energy.to_vec(),
            battery_after_j: after.iter().map(|&b| Some(b)).collect(),
        }
    }

    #[test]
    fn paths_batteries_and_errors_follow_the_intervals() {
        let mut h = History::new(
            vec![[0.0, 0.0]],
            vec![[0.0, 100.0], [100.0, 0.0]],
            vec![Some(10.0), Some(10.0)],
            1.0,
        );
        assert!(h.is_empty());
        assert_eq!(h.battery_j(0), Some(vec![10.0]));
        h.intervals.push(entry(
            0,
            [[10.0, 100.0], [90.0, 0.0]],
            [1.0, 0.5],
            [9.0, 9.5],
        ));
        h.intervals.push(entry(
            1,
            [[20.0, 100.0], [80.0, 0.0]],
            [2.0, 0.0],
            [7.0, 9.5],
        ));
        assert_eq!(h.len(), 2);
        assert_eq!(h.path_m(1), vec![[100.0, 0.0], [90.0, 0.0], [80.0, 0.0]]);
        assert!(h.path_m(2).is_empty());
        assert_eq!(h.battery_j(0), Some(vec![10.0, 9.0, 7.0]));
        assert_eq!(h.cumulative_energy_j(0), vec![0.0, 1.0, 3.0]);
        assert_eq!(h.battery_j(5), None);
        // |(0, 0) - (3, 4)| = 5 m; 2 sqrt(0.5 + 1.5) = 2 sqrt(2) m.
        assert_eq!(h.intervals[0].error_m(), 5.0);
        assert!((h.intervals[0].two_sigma_m() - 2.0 * 2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn no_battery_limit_gives_no_battery_series() {
        let h = History::new(vec![[0.0, 0.0]], vec![[0.0, 0.0]], vec![None], 1.0);
        assert_eq!(h.battery_j(0), None);
        assert_eq!(h.cumulative_energy_j(0), vec![0.0]);
    }
}
