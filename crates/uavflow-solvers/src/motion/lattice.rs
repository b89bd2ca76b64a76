//! The candidate motions of the local search: per UAV a lattice of speeds and headings, and the
//! starting motions of the fleet.

use std::f64::consts::{PI, TAU};

use uavflow_model::{Motion, MotionProblem, Problem};

use crate::motion::bound::dist;

/// Headings of the lattice besides those towards the target and the nearest base: 16, 22.5
/// degrees apart.
const HEADINGS: usize = 16;

/// `heading` (rad) wrapped into (-pi, pi].
pub(crate) fn wrap(heading: f64) -> f64 {
    let w = heading.rem_euclid(TAU);
    if w > PI {
        w - TAU
    } else {
        w
    }
}

/// Heading from `from` to `to` (rad), or 0 when they coincide.
fn towards(from: [f64; 2], to: [f64; 2]) -> f64 {
    (to[1] - from[1]).atan2(to[0] - from[0])
}

/// Position of UAV `i`'s nearest base at its start position, m.
fn nearest_base(start: &Problem, i: usize) -> [f64; 2] {
    start.bases()[start.nearest_base(i)]
}

/// The speed (m/s) within [v_min, v_max] that covers the distance from `from` to `to` in `h_s`
/// (s) as nearly as the limits allow.
fn speed_to(from: [f64; 2], to: [f64; 2], h_s: f64, speeds: [f64; 2]) -> f64 {
    (dist(from, to) / h_s).clamp(speeds[0], speeds[1])
}

/// Per UAV, the (speed m/s, heading rad) pairs the coordinate descent tries: speeds
/// {v_min, (v_min + v_max) / 2, v_max} times the 16 lattice headings and the headings towards
/// the target and the UAV's nearest base (at its start position), plus flying towards the
/// target and towards that base at the speed that gets as near to it as the limits allow.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Lattice {
    per_uav: Vec<Vec<(f64, f64)>>,
}

impl Lattice {
    /// The lattice of every UAV of `problem`.
    pub fn new(problem: &MotionProblem) -> Lattice {
        let [v_min, v_max] = problem.limits().speed_mps;
        let mut speeds = vec![v_min, 0.5 * (v_min + v_max), v_max];
        speeds.dedup();
        let h = problem.interval_s();
        let t = problem.target().position;
        let start = problem.start();
        let per_uav = start
            .uavs()
            .iter()
            .enumerate()
            .map(|(i, u)| {
                let q = u.position;
                let b = nearest_base(start, i);
                let mut headings: Vec<f64> = (0..HEADINGS)
                    .map(|k| wrap(k as f64 * TAU / HEADINGS as f64))
                    .collect();
                headings.push(towards(q, t));
                headings.push(towards(q, b));
                let mut pairs: Vec<(f64, f64)> = speeds
                    .iter()
                    .flat_map(|&v| headings.iter().map(move |&psi| (v, psi)))
                    .collect();
                pairs.push((speed_to(q, t, h, [v_min, v_max]), towards(q, t)));
                pairs.push((speed_to(q, b, h, [v_min, v_max]), towards(q, b)));
                pairs
            })
            .collect();
        Lattice { per_uav }
    }

    /// The candidates of UAV `i`.
    pub fn of(&self, i: usize) -> &[(f64, f64)] {
        &self.per_uav[i]
    }
}

/// The starting motions of the descent: every UAV towards the target, every UAV towards its
/// nearest base (each at the speed that gets as near as the limits allow), every UAV at v_min
/// with heading 0.
pub(crate) fn starts(problem: &MotionProblem) -> [Vec<Motion>; 3] {
    let speeds = problem.limits().speed_mps;
    let h = problem.interval_s();
    let t = problem.target().position;
    let start = problem.start();
    let fleet = |aim: &dyn Fn(usize, [f64; 2]) -> (f64, f64)| -> Vec<Motion> {
        start
            .uavs()
            .iter()
            .enumerate()
            .map(|(i, u)| {
                let (v, psi) = aim(i, u.position);
                Motion::fly(u.position, v, psi, h)
            })
            .collect()
    };
    [
        fleet(&|_, q| (speed_to(q, t, h, speeds), towards(q, t))),
        fleet(&|i, q| {
            let b = nearest_base(start, i);
            (speed_to(q, b, h, speeds), towards(q, b))
        }),
        fleet(&|_, _| (speeds[0], 0.0)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_wrap_into_the_half_open_circle() {
        assert_eq!(wrap(0.0), 0.0);
        assert!((wrap(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap(-PI) - PI).abs() < 1e-12);
        assert!((wrap(1.5 * PI) + 0.5 * PI).abs() < 1e-12);
    }
}
