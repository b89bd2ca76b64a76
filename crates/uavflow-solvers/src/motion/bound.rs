//! The lower bound of a motion interval: the fixed-position relaxation at the closest reachable
//! positions (the module doc of [`crate::motion`] says why it is valid), and the pairs whose
//! (colcons) no motion can satisfy.

use uavflow_model::{MotionProblem, Problem, Sensing, SensorChoice, REL_TOL};

use crate::error::SolveError;
use crate::motion::clock::Clock;
use crate::solution::Status;
use crate::solver::Solver;

/// Whether `value` exceeds `limit` beyond the model checker's tolerance (as the checker
/// compares), so that an interval called infeasible here is infeasible to the checker too.
fn beyond(value: f64, limit: f64) -> bool {
    value > limit + REL_TOL * limit.abs().max(1.0)
}

/// |a - b|, m.
pub(crate) fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// A pair of UAVs that no motion can place within [r_safe, r_c] of each other (colcons), in
/// words; `None` when every pair can. Each UAV ends within h v_max of its start, so a pair ends
/// between max(0, |q_i - q_j| - 2 h v_max) and |q_i - q_j| + 2 h v_max apart.
pub(crate) fn separation_conflict(problem: &MotionProblem) -> Option<String> {
    let limits = problem.limits();
    let h = problem.interval_s();
    let reach = limits.reach_m(h)[1];
    let uavs = problem.start().uavs();
    for i in 0..uavs.len() {
        for j in i + 1..uavs.len() {
            let d = dist(uavs[i].position, uavs[j].position);
            let least = (d - 2.0 * reach).max(0.0);
            let most = d + 2.0 * reach;
            if beyond(least, limits.comm_range_m) {
                return Some(format!(
                    "(colcons): UAVs {i} and {j} start {d:.3} m apart; flying at most {} m/s for \
                     {h} s each, they end at least {least:.3} m apart, beyond the communication \
                     range r_c = {} m",
                    limits.speed_mps[1], limits.comm_range_m
                ));
            }
            if beyond(limits.safety_m, most) {
                return Some(format!(
                    "(colcons): UAVs {i} and {j} start {d:.3} m apart; flying at most {} m/s for \
                     {h} s each, they end at most {most:.3} m apart, closer than the safety \
                     distance r_safe = {} m",
                    limits.speed_mps[1], limits.safety_m
                ));
            }
        }
    }
    None
}

/// The relaxation of `problem` at the closest reachable positions: UAV i may sense when some
/// reachable point is within r_s of the target (|q_i - t| - h v_max <= r_s), with the largest
/// reachable gain pi(max(0, |q_i - t| - h v_max)); every distance is the least the motion
/// allows, max(0, |q_i - q_j| - 2 h v_max) between UAVs and max(0, |q_i - b_k| - h v_max) to
/// every base k; batteries, data type and radio as given.
pub(crate) fn relaxation(problem: &MotionProblem) -> Result<Problem, SolveError> {
    let start = problem.start();
    let target = problem.target();
    let reach = problem.limits().reach_m(problem.interval_s())[1];
    let n = start.n();
    let positions: Vec<[f64; 2]> = start.uavs().iter().map(|u| u.position).collect();
    let closest_to_target: Vec<f64> = positions
        .iter()
        .map(|&q| (target.distance_m(q) - reach).max(0.0))
        .collect();
    let choice = SensorChoice {
        info_gain: closest_to_target
            .iter()
            .map(|&d| target.info_gain(d))
            .collect(),
        min_info: target.min_info,
        // The slack only widens the relaxation: rounding cannot exclude a UAV that can sense.
        eligible: closest_to_target
            .iter()
            .map(|&d| d <= target.sensing_range_m * (1.0 + 1e-12))
            .collect(),
    };
    let width = n + start.n_bases();
    let mut distance_m = vec![0.0; n * width];
    for i in 0..n {
        for j in i + 1..n {
            let d = (dist(positions[i], positions[j]) - 2.0 * reach).max(0.0);
            distance_m[i * width + j] = d;
            distance_m[j * width + i] = d;
        }
        for (k, &b) in start.bases().iter().enumerate() {
            distance_m[i * width + n + k] = (dist(positions[i], b) - reach).max(0.0);
        }
    }
    let internal = |e: uavflow_model::SnapshotError| SolveError::Backend {
        solver: "motion",
        message: format!("the relaxation at the closest reachable positions is invalid: {e}"),
    };
    start
        .rebuilt(
            start.uavs().to_vec(),
            start.data_types().to_vec(),
            Sensing::Choice(choice),
            *start.radio(),
        )
        .and_then(|p| p.with_distances(distance_m))
        .map_err(internal)
}

/// What the relaxation says about the motion interval.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Relaxed {
    /// No plan exists even at the closest reachable positions: the interval is infeasible.
    Infeasible(String),
    /// Every decision of the interval costs at least this much, J (the backend's proven bound,
    /// or 0, when a limit stopped the relaxation's solve).
    Bound(f64),
}

/// Solves the relaxation exactly with `solver` (at half the gaps of `clock`'s options, so that
/// a proven optimum less its allowed gap is a valid bound that still closes the interval's gap)
/// and reads a lower bound of the motion interval from the answer; `solves` counts the solve.
pub(crate) fn lower_bound(
    solver: &dyn Solver,
    relaxed: &Problem,
    clock: &Clock<'_>,
    solves: &mut u64,
) -> Result<Relaxed, SolveError> {
    let options = clock.options();
    let tighter = options
        .clone()
        .with_relative_gap(options.relative_gap() / 2.0)?
        .with_absolute_gap_j(options.absolute_gap_j() / 2.0)?;
    let Some(tighter) = clock.limited(&tighter)? else {
        return Ok(Relaxed::Bound(0.0));
    };
    *solves += 1;
    let solution = solver.solve(relaxed, &tighter)?;
    Ok(match solution.status() {
        Status::Infeasible => Relaxed::Infeasible(
            solution
                .reason()
                .unwrap_or("the backend gives no reason")
                .to_string(),
        ),
        Status::Optimal => {
            let e = solution.objective_j().unwrap_or(0.0);
            let allowed = (tighter.relative_gap() * e.abs()).max(tighter.absolute_gap_j());
            Relaxed::Bound((e - allowed).max(0.0))
        }
        Status::Feasible | Status::LimitReached => {
            Relaxed::Bound(solution.bound_j().unwrap_or(0.0).max(0.0))
        }
    })
}
