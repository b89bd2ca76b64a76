//! The lawn-mower decomposition of the region into lanes and their assignment to UAVs (paper
//! section "Area mapping"; model.md, point 8).
//!
//! The region is [0, T] x [0, W]. Lane kappa = 1..N_l, with N_l = ceil(T / (2 zeta r_s)) + 1, is
//! the vertical segment x = (kappa - 1) 2 zeta r_s from its bottom waypoint omega^b = (x, 0) to
//! its top waypoint omega^t = (x, W): lane 1 lies on the region's left edge x = 0, and the last
//! lane at x = ceil(T / (2 zeta r_s)) 2 zeta r_s >= T, on or just beyond the right edge.
//! UAV i (1-based) flies lane i from bottom to top, then lane i + n from top to bottom, lane
//! i + 2n from bottom to top, and so on while lanes remain: the alternating order avoids the
//! unproductive transit from omega_i^t back to omega_{i+n}^b.

/// One lane ell_kappa, given by its two waypoints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lane {
    /// Lane number kappa, 1-based as in the paper.
    pub kappa: usize,
    /// Bottom waypoint omega^b = (x, 0), m.
    pub bottom: [f64; 2],
    /// Top waypoint omega^t = (x, W), m.
    pub top: [f64; 2],
}

/// One lane as a UAV flies it: the lane and the direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Leg {
    /// Index of the lane in [`LanePlan::lanes`] (kappa - 1).
    pub lane: usize,
    /// False: bottom to top (omega^b, omega^t); true: top to bottom (omega^t, omega^b).
    pub downwards: bool,
}

/// Relative tolerance under which T / (2 zeta r_s) counts as a whole number, so that rounding in
/// 2 zeta r_s (for example 2 * 0.3 * 100 = 59.999999999999993) does not add a lane.
const WHOLE_TOL: f64 = 1e-9;

/// Number of lanes N_l = ceil(T / spacing) + 1 for region length `length_m` and lane spacing
/// `spacing_m` (both m); a ratio within 1e-9 (relative) of a whole number counts as whole.
pub fn lane_count(length_m: f64, spacing_m: f64) -> usize {
    let ratio = length_m / spacing_m;
    let nearest = ratio.round();
    let whole = if (ratio - nearest).abs() <= WHOLE_TOL * nearest.max(1.0) {
        nearest
    } else {
        ratio.ceil()
    };
    // Saturating float-to-int conversion; validation keeps the count small.
    whole as usize + 1
}

/// The lanes of a region and the legs every UAV flies, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct LanePlan {
    lanes: Vec<Lane>,
    routes: Vec<Vec<Leg>>,
}

impl LanePlan {
    /// Lanes of the region [0, `length_m`] x [0, `width_m`] spaced `spacing_m` apart (all m),
    /// assigned to `uavs` UAVs in the paper's alternating order.
    pub fn new(length_m: f64, width_m: f64, spacing_m: f64, uavs: usize) -> LanePlan {
        let count = lane_count(length_m, spacing_m);
        let lanes = (0..count)
            .map(|k| {
                let x = k as f64 * spacing_m;
                Lane {
                    kappa: k + 1,
                    bottom: [x, 0.0],
                    top: [x, width_m],
                }
            })
            .collect();
        let routes = (0..uavs)
            .map(|i| {
                (i..count)
                    .step_by(uavs.max(1))
                    .enumerate()
                    .map(|(j, lane)| Leg {
                        lane,
                        downwards: j % 2 == 1,
                    })
                    .collect()
            })
            .collect();
        LanePlan { lanes, routes }
    }

    /// All lanes, lane kappa at index kappa - 1.
    pub fn lanes(&self) -> &[Lane] {
        &self.lanes
    }

    /// The legs UAV `i` (0-based) flies, in order; empty when there are fewer lanes than UAVs.
    pub fn route(&self, i: usize) -> &[Leg] {
        self.routes.get(i).map_or(&[], Vec::as_slice)
    }

    /// Start and end waypoints of `leg`, m.
    pub fn waypoints(&self, leg: Leg) -> ([f64; 2], [f64; 2]) {
        let lane = &self.lanes[leg.lane];
        if leg.downwards {
            (lane.top, lane.bottom)
        } else {
            (lane.bottom, lane.top)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_in_the_spacing_adds_no_lane() {
        assert_eq!(lane_count(3000.0, 2.0 * 0.3 * 100.0), 51);
        assert_eq!(lane_count(3000.0, 100.0), 31);
        assert_eq!(lane_count(3000.0, 2.0 * 0.7 * 100.0), 23);
        assert_eq!(lane_count(3000.0, 2.0 * 0.9 * 100.0), 18);
    }

    #[test]
    fn more_uavs_than_lanes_leaves_some_idle() {
        let plan = LanePlan::new(100.0, 50.0, 100.0, 3);
        assert_eq!(plan.lanes().len(), 2);
        assert_eq!(plan.route(0).len(), 1);
        assert_eq!(plan.route(1).len(), 1);
        assert!(plan.route(2).is_empty());
        assert!(plan.route(7).is_empty());
    }
}
