//! The motion search: a tracking interval whose UAV motions are decisions (uavdyn, yawcons,
//! colcons; every distance at the end positions), solved over the continuous end positions
//! with a fixed-position backend for the routing of each candidate. Generic over that backend:
//! whatever it proves about a fixed-position problem is all this search relies on.
//!
//! 1. **Impossible pairs** (`bound.rs`). Each UAV ends within h v_max of its start q_i, so a
//!    pair ends between max(0, |q_i - q_j| - 2 h v_max) and |q_i - q_j| + 2 h v_max apart. If
//!    the first is beyond r_c or the second below r_safe, no motion keeps (colcons): the
//!    interval is infeasible.
//! 2. **Lower bound** (`bound.rs`): the fixed-position problem at the closest reachable
//!    positions, solved exactly by the backend. Its distances are the least the motion allows
//!    (max(0, |q_i - q_j| - 2 h v_max) between UAVs, max(0, |q_i - b_k| - h v_max) to every
//!    base k),
//!    UAV i is eligible when some reachable point is within r_s of the target
//!    (|q_i - t| - h v_max <= r_s) and its gain is the largest reachable one,
//!    pi(max(0, |q_i - t| - h v_max)). Every decision of the interval (end positions p and a
//!    plan) gives a plan of this relaxation that costs no more: its sensors are eligible there
//!    (|q_i - t| - h v_max <= |p_i - t| <= r_s), their gains are at least those at p (pi does
//!    not grow with the distance), the loads do not depend on positions (bw unchanged), and
//!    every per-bit transmit cost eps_t + eps_rf d^beta is monotone in d, so each UAV's energy,
//!    hence its battery use and the total, is at most that at p. (v_min and r_safe are simply
//!    dropped.) So the relaxation's optimum is a valid lower bound; it is solved at half the
//!    options' gaps and its optimum less that allowed gap is used (a backend stopped by a limit
//!    gives its own proven bound). If the relaxation has no plan, neither has the interval:
//!    `infeasible`, "even at the closest reachable positions: ...".
//! 3. **Incumbent** (`search.rs`, `lattice.rs`; without the exact search below): a local search
//!    over end positions. Each UAV
//!    has a lattice of candidate motions: speeds {v_min, (v_min + v_max) / 2, v_max} times 16
//!    headings 22.5 degrees apart plus the headings towards the target and its nearest base,
//!    and the flights towards the target and that base at the speed that gets nearest. Coordinate
//!    descent moves one UAV at a time to its best candidate, the others fixed, and repeats
//!    while some UAV improves, from three starts (all towards the target, all towards the
//!    nearest base, all at v_min with heading 0). Fleet motions are compared first by how far they
//!    break (colcons), then by how far the end positions are from (srange) and (infocon), then
//!    by the energy of the backend's plan at the end positions ([`MotionProblem::at`]), which
//!    is solved only for motions that keep the first two. The best motion found is then
//!    refined by a pattern search on every UAV's speed and heading with halving steps (from
//!    (v_max - v_min) / 4 and pi/16 down to 1e-9 rad).
//! 4. **Status**: `optimal` only when the incumbent's energy and the lower bound close the gap
//!    of the options ([`SolveOptions::gap_closed`]), which happens when the motion cannot
//!    change the cost of the best plan (for example eps_rf = 0); otherwise `feasible` with the
//!    bound. The search is local, so the gap it leaves is not a measure of how far the
//!    incumbent is from the optimum. Without any feasible motion found, `limit_reached` with
//!    the bound (infeasibility is not proven then). The plan is checked by the model at the end
//!    positions and the motion against the interval's limits before it is returned.
//!
//! **The exact search** (`exact/`, with the `clarabel` feature, fleets of up to six UAVs, up
//! to 64 bases, at most 2^20 combinations of the UAVs' link choices (no link, a UAV, or a
//! candidate base below: every fleet of six with one base, or with three candidate bases
//! each), and v_max > 0; steps 3 and 4 above are then replaced, and the bound of step 2 is
//! kept as a floor):
//! - Every routing structure (a sensor set S and a forest F, `structure.rs`) fixes every flow,
//!   load and energy term but the amplifier one: E(p) = C(S, F) + sum over links of
//!   w_e |p_i - p_j|^beta with w_e = eps_rf L f_e. A link into a base names its base: every
//!   base but those some other base beats from every reachable end position
//!   (|q_i - b_j| + h v_max < |q_i - b_k| - h v_max drops b_k). Structures whose loads break (bw), whose
//!   sensors cannot reach the sensing range or pi_min, or whose batteries cannot hold, are
//!   dropped; each of the others starts with the bound from the least distances its links can
//!   have.
//! - All structures share one queue of nodes ordered by lower bound (`node.rs`; the roots,
//!   sorted by their bounds, join it one at a time as they come first): a node is one
//!   structure and a part of the continuous decisions (a sector of headings per UAV, a sector
//!   of directions per pair, an interval of distances to the target per sensor). Its
//!   relaxation (`program.rs`, solved by Clarabel in `conic.rs` with a bound that allows for
//!   the duality gap and residuals Clarabel reports) keeps the convex constraints (reach
//!   h v_max, r_c, r_s, batteries; those the reach disks imply are left out) and replaces the nonconvex ones by valid cuts: within a heading sector of width at most pi the
//!   chord through the ends of the inner arc for v_min, within a direction sector the half-plane
//!   u . (p_i - p_j) >= r_safe cos(D / 2) for r_safe, and on a distance interval the secant of
//!   the concave log for (infocon). A relaxed point that breaks a nonconvex constraint splits
//!   the node on it (a free heading or direction into a pi/4 sector centred on the relaxed
//!   direction and three for the rest of the circle, a sector or interval into two parts);
//!   sectors and intervals shrink towards the true set. Violations that can
//!   raise the bound are split first: r_safe between two UAVs that both have links and no link
//!   joining them (a link's length variable is already at least r_safe, and a UAV without a
//!   link is not in the objective), v_min of a UAV with a link, and (infocon).
//! - Incumbents come from restrictions at anchor points (the nonconvex constraints replaced by
//!   tangent half-planes and the log by its tangent: every point they give is feasible),
//!   re-anchored for a few rounds, then mended to meet every constraint strictly (`finish.rs`)
//!   and polished by Newton's method on the active constraints (`polish.rs`); they start at the
//!   roots, while there is no incumbent, and at near-feasible relaxed points more than 0.1 %
//!   below the incumbent (relaxed points that meet every constraint are always tried). The
//!   best one is routed again by the backend at its end positions (which can only lower its
//!   energy) and checked by the model.
//! - `optimal` when the queue's least bound meets the best energy within the options' gaps
//!   (the search is complete), otherwise `feasible` with that bound; a complete search without
//!   any feasible decision proves the interval `infeasible`. On the paper's tracking mission
//!   (3 UAVs, 60 intervals, seed 0; release build, one thread) every interval is proven
//!   optimal; median and worst time per interval: 0.5 ms and 4.6 ms at B = 7 kbit/s under ln
//!   (the default mission, 0.05 s in all), 7 ms and 32 ms under log10; 3 ms and 11 ms at
//!   B = 20 kbit/s under ln, 4 ms and 20 ms under log10, where relaying is possible. On seeded
//!   intervals (`uavflow_testkit::seeded_motion_problem`, B = 7 and 20 kbit/s, both
//!   readings) 3 UAVs take at most 6 ms and 5 UAVs at most 30 ms.
//!
//! The time limit and the stop flag of the options are looked at before every subproblem, and
//! each subproblem gets the time left. `nodes` in the statistics counts the fixed-position
//! subproblems solved, the relaxation included.

mod bound;
mod clock;
#[cfg(feature = "clarabel")]
mod exact;
#[cfg(feature = "clarabel")]
mod geometry;
mod lattice;
#[cfg(feature = "clarabel")]
mod scene;
mod search;
#[cfg(feature = "clarabel")]
mod structure;
#[cfg(test)]
mod tests;

use std::time::Instant;

use uavflow_model::MotionProblem;

use crate::error::SolveError;
use crate::interval::IntervalSolution;
use crate::options::SolveOptions;
use crate::solution::{Solution, SolveStats};
use crate::solver::Solver;
use bound::Relaxed;
use clock::Clock;
use search::{Halt, Search};

/// Solves the motion interval `problem`, handing its fixed-position subproblems (the
/// relaxation and every candidate's end positions) to `solver`; the answer's solution carries
/// `solver`'s name.
pub fn solve(
    solver: &dyn Solver,
    problem: &MotionProblem,
    options: &SolveOptions,
) -> Result<IntervalSolution, SolveError> {
    let clock = Clock::new(options, Instant::now());
    let name = solver.name();
    let stats = |nodes: u64| SolveStats {
        seconds: clock.seconds(),
        nodes,
    };
    let no_plan = |solution: Solution| {
        IntervalSolution::moving(problem, problem.start().clone(), solution, None)
    };
    if let Some(reason) = bound::separation_conflict(problem) {
        return no_plan(Solution::infeasible(name, reason, stats(0)));
    }
    let relaxed = bound::relaxation(problem)?;
    let mut solves = 0;
    let bound_j = match bound::lower_bound(solver, &relaxed, &clock, &mut solves)? {
        Relaxed::Infeasible(reason) => {
            return no_plan(Solution::infeasible(
                name,
                format!("even at the closest reachable positions: {reason}"),
                stats(solves),
            ))
        }
        Relaxed::Bound(bound_j) => bound_j,
    };
    #[cfg(feature = "clarabel")]
    if exact::applies(problem) {
        return solve_exact(solver, problem, &clock, bound_j, solves);
    }
    let mut search = Search::new(solver, problem, &clock, bound_j);
    let limited = match search.run() {
        Ok(()) | Err(Halt::Closed) => false,
        Err(Halt::Limit) => true,
        Err(Halt::Failed(e)) => return Err(e),
    };
    solves += search.solves;
    let Some(best) = search.best else {
        let reason = if limited || clock.expired() {
            "a limit stopped the motion search before it found a feasible motion".to_string()
        } else {
            "the motion search found no feasible motion; the relaxation at the closest \
             reachable positions has a plan, so the interval is not proven infeasible"
                .to_string()
        };
        return no_plan(Solution::limit_reached(
            name,
            Some(bound_j),
            reason,
            stats(solves),
        ));
    };
    let energy_j = best.energy_j();
    let plan = match best.solution.plan() {
        Some(p) => p.plan().clone(),
        None => {
            return Err(SolveError::Backend {
                solver: name,
                message: "the motion search kept a subproblem answer without a plan".into(),
            })
        }
    };
    let solution = if options.gap_closed(energy_j, bound_j) {
        Solution::optimal(name, &best.problem, plan, stats(solves))?
    } else {
        Solution::feasible(name, &best.problem, plan, bound_j, stats(solves))?
    };
    IntervalSolution::moving(problem, best.problem, solution, Some(best.motion))
}

/// The exact search's answer for `problem` (`bound_j`: the relaxation's bound at the closest
/// reachable positions, `solves` the subproblems solved for it), with the backend's routing at
/// the best end positions when it is cheaper.
#[cfg(feature = "clarabel")]
fn solve_exact(
    solver: &dyn Solver,
    problem: &MotionProblem,
    clock: &Clock<'_>,
    bound_j: f64,
    mut solves: u64,
) -> Result<IntervalSolution, SolveError> {
    let name = solver.name();
    let answer = exact::search(problem, clock);
    let stats = |nodes: u64| SolveStats {
        seconds: clock.seconds(),
        nodes,
    };
    let bound_j = answer.bound_j.max(bound_j);
    let Some(found) = answer.best else {
        let nodes = solves + answer.programs;
        let solution = if answer.complete {
            let reason = if answer.structures == 0 {
                "no sensor set and routing can keep (bw), reach the sensing range (srange), meet \
                 (infocon) and keep the batteries at any reachable end positions"
                    .to_string()
            } else {
                format!(
                    "no motion keeps (yawcons), (colcons), (srange), (infocon) and the batteries \
                     for any of the {} sensor sets and routings that keep (bw) (proven over the \
                     continuous motions)",
                    answer.structures
                )
            };
            Solution::infeasible(name, reason, stats(nodes))
        } else {
            Solution::limit_reached(
                name,
                Some(bound_j),
                "a limit stopped the motion search before it found a feasible motion".into(),
                stats(nodes),
            )
        };
        return IntervalSolution::moving(problem, problem.start().clone(), solution, None);
    };
    let mut plan = found.plan;
    let mut energy_j = found.energy_j;
    if let Some(options) = clock.limited(clock.options())? {
        solves += 1;
        let routed = solver.solve(&found.problem, &options)?;
        if let (Some(e), Some(p)) = (routed.objective_j(), routed.plan()) {
            if e < energy_j {
                energy_j = e;
                plan = p.plan().clone();
            }
        }
    }
    let nodes = solves + answer.programs;
    let bound_j = bound_j.min(energy_j);
    let solution = if answer.complete && clock.options().gap_closed(energy_j, bound_j) {
        Solution::optimal(name, &found.problem, plan, stats(nodes))?
    } else {
        Solution::feasible(name, &found.problem, plan, bound_j, stats(nodes))?
    };
    IntervalSolution::moving(problem, found.problem, solution, Some(found.motion))
}
