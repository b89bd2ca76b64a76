//! The `dp` backend: exact dynamic programming over subsets of the sensors, the default solver.
//!
//! 1. One data type (`subset.rs`, `single.rs`): a subtree is summarised by its energy and its
//!    root's outflow, and everything an ancestor pays or checks grows with the outflow, so per
//!    (root, node set) a Pareto front of (energy, outflow) is all that matters. The sets range
//!    over the sensors only; a non-sensor is a relay or aggregator that may appear several times
//!    (a relaxation, so a lower bound). When its optimum uses some non-sensor twice, those
//!    UAVs are tracked (put into the sets) and the DP runs again; an optimum that uses every
//!    untracked UAV at most once is a forest, hence optimal. About n 3^s work for s sensors.
//! 2. Several types (`couple/`): they share only each UAV's bandwidth and battery. When the
//!    independent optima fit together they are optimal; otherwise a best-first branch and bound
//!    splits the violated UAV's resource between the types and re-solves the affected types
//!    exactly within their new caps.
//! 3. The shared channel (`share.rs`, `channel.rs`): first the channel split exactly between
//!    the types' fronts of (energy, sent bits), the optimum when its forests keep every
//!    battery; else a branch and bound over limits on what sets of (type, UAV) pairs send,
//!    from that split's bound, each node solved by (2) with caps on the sent bits.
//! 4. Sensor choice (`choice.rs`): admissible sensor sets in increasing order of a bound valid
//!    for all of them, each solved exactly, until the bound reaches the incumbent.
//!
//! Limits are applied with half the checker's tolerance, so every plan passes the checker.
//! `README.md` beside this file is the design note: the algorithm, its invariants, the profile
//! and the measured range.

mod bound;
mod channel;
mod choice;
mod couple;
mod forest;
mod front;
mod greedy;
mod lagrange;
mod master;
mod memo;
mod priced;
mod reason;
mod share;
mod single;
mod split;
mod subset;
#[cfg(test)]
mod tests;

use std::time::Instant;

use uavflow_model::{Plan, Problem, Routing, Sensing, SensorChoice};

use crate::budget::Budget;
use crate::costs::Costs;
use crate::sensor_sets::chosen_sensors;
use crate::{Solution, SolveError, SolveOptions, SolveStats, Solver};
use forest::{set_routing, TypeData};
use single::{TypeSolution, TypeSolver};
use subset::{Caps, MAX_TRACKED};

const NAME: &str = "dp";

/// Largest fleet the backend takes (UAV sets are 32-bit masks).
pub const MAX_UAVS: usize = 32;

/// Most data types the backend takes (type sets are 32-bit masks; 16 is far beyond any mission).
pub const MAX_TYPES: usize = 16;

/// Without a time limit, the most front combinations ((n + 1) 3^s per type with s sensors, about
/// 10 ns each) the backend starts on: about a minute of work.
const MAX_UNLIMITED_WORK: f64 = 5e9;

/// Exact backend by dynamic programming over sensor subsets; it has no settings.
#[derive(Debug, Clone, Default)]
pub struct Dp {}

impl Solver for Dp {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solve(&self, problem: &Problem, options: &SolveOptions) -> Result<Solution, SolveError> {
        let start = Instant::now();
        check_size(problem, options)?;
        let costs = Costs::new(problem);
        let mut budget = Budget::new(options, start).in_units_of(costs.weight_unit);
        match problem.sensing() {
            Sensing::Fixed(types) => fixed(problem, &costs, types, &mut budget),
            Sensing::Choice(choice) => chosen(problem, &costs, choice, &mut budget),
        }
    }
}

/// What [`relaxed_bound`] proves about a relaxation's optimum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum RelaxedBound {
    /// Solved to within the options' gaps: its optimum (the objective sum_i w_i E_i) less
    /// those gaps, a proven lower bound, J.
    Optimal(f64),
    /// Stopped by a limit: a proven lower bound on its optimum, J.
    Stopped(f64),
    /// No forests fit every UAV's limits.
    Infeasible,
}

/// The optimum (or, stopped by a limit, a proven lower bound) of `problem` with fixed sensors
/// when UAV i senses `own[z][i]` packets of type z per interval instead of the type's rate (0:
/// not a sensor of z), the decomposition's relaxations: the model has one rate per type, so no
/// plan of it is checked, only the DP's value is returned.
pub(crate) fn relaxed_bound(
    problem: &Problem,
    own: &[Vec<f64>],
    options: &SolveOptions,
) -> Result<RelaxedBound, SolveError> {
    let start = Instant::now();
    check_size(problem, options)?;
    let n = problem.n();
    let costs = Costs::new(problem);
    if costs.shared_channel || own.len() != problem.m() || own.iter().any(|o| o.len() != n) {
        return Err(SolveError::Unsupported {
            solver: NAME,
            message: "a relaxation with per-UAV rates needs the per-UAV (bw) and one rate per \
                      UAV and data type"
                .into(),
        });
    }
    let mut budget = Budget::new(options, start).in_units_of(costs.weight_unit);
    let mut solvers: Vec<TypeSolver> = problem
        .data_types()
        .iter()
        .zip(own)
        .map(|(t, rates)| {
            let mask = (0..n)
                .filter(|&i| rates[i] > 0.0)
                .fold(0, |m, i| m | 1 << i);
            let data = TypeData {
                own: rates.clone(),
                gamma: t.gamma,
                sensors: mask,
            };
            TypeSolver::new(&costs, data)
        })
        .collect();
    let mut nodes = 0;
    Ok(
        match couple::solve(&costs, &mut solvers, &mut budget, &mut nodes) {
            couple::Coupled::Optimal(sols) => {
                let value = costs.weight_unit * sols.iter().map(|s| s.energy_j).sum::<f64>();
                let gap = (options.relative_gap() * value).max(options.absolute_gap_j());
                RelaxedBound::Optimal((value - gap).max(0.0))
            }
            couple::Coupled::Stopped { bound_j, .. } => {
                RelaxedBound::Stopped(costs.weight_unit * bound_j.max(0.0))
            }
            couple::Coupled::Infeasible => RelaxedBound::Infeasible,
        },
    )
}

/// Refuses, before any work, instances whose sets would not fit the DP's tables, and without
/// a time limit those whose DP alone would take more than about a minute.
fn check_size(problem: &Problem, options: &SolveOptions) -> Result<(), SolveError> {
    let (n, m) = (problem.n(), problem.m());
    let too_large = |what: String| SolveError::TooLarge {
        solver: NAME,
        message: format!(
            "{what}; this backend handles at most {MAX_UAVS} UAVs, {MAX_TYPES} data types, \
             {MAX_TRACKED} sensors per data type and {} UAVs eligible to sense in sensor \
             choice",
            choice::MAX_ELIGIBLE.min(MAX_TRACKED)
        ),
    };
    if n > MAX_UAVS {
        return Err(too_large(format!("the fleet has {n} UAVs")));
    }
    if m > MAX_TYPES {
        return Err(too_large(format!("the snapshot has {m} data types")));
    }
    let work: f64 = (0..m)
        .map(|z| (n + 1) as f64 * 3f64.powi(problem.max_sensors(z) as i32))
        .sum();
    if options.time_limit().is_none() && work > MAX_UNLIMITED_WORK {
        return Err(SolveError::TooLarge {
            solver: NAME,
            message: format!(
                "{n} UAVs with up to {} sensors per data type need about {work:.1e} DP steps \
                 (minutes); without a time limit this backend starts on at most \
                 {MAX_UNLIMITED_WORK:.0e}: give a time limit to get the best plan found and a \
                 proven bound",
                (0..m).map(|z| problem.max_sensors(z)).max().unwrap_or(0)
            ),
        });
    }
    match problem.sensing() {
        Sensing::Fixed(_) => {
            if let Some(z) = (0..problem.m()).find(|&z| problem.max_sensors(z) > MAX_TRACKED) {
                let s = problem.max_sensors(z);
                return Err(too_large(format!("data type {z} has {s} sensors")));
            }
        }
        Sensing::Choice(c) => {
            let e = c.eligible.iter().filter(|&&e| e).count();
            if e > choice::MAX_ELIGIBLE.min(MAX_TRACKED) {
                return Err(too_large(format!("{e} UAVs are eligible to sense")));
            }
        }
    }
    Ok(())
}

/// Sensor mask of type `z`.
fn sensor_mask(problem: &Problem, z: usize) -> u32 {
    (0..problem.n())
        .filter(|&i| problem.may_sense(i, z))
        .fold(0, |m, i| m | 1 << i)
}

/// Fixed sensors, any number of types: the coupled search.
fn fixed(
    problem: &Problem,
    costs: &Costs,
    types: &[Vec<usize>],
    budget: &mut Budget<'_>,
) -> Result<Solution, SolveError> {
    let n = problem.n();
    let mut solvers: Vec<TypeSolver> = problem
        .data_types()
        .iter()
        .enumerate()
        .map(|(z, t)| {
            let data = TypeData::new(n, sensor_mask(problem, z), t.sensing_rate, t.gamma);
            TypeSolver::new(costs, data)
        })
        .collect();
    let mut nodes = 0;
    let outcome = if costs.shared_channel {
        shared_fixed(costs, &mut solvers, budget, &mut nodes)
    } else {
        couple::solve(costs, &mut solvers, budget, &mut nodes)
    };
    let stats = SolveStats {
        seconds: budget.seconds(),
        nodes: nodes + solvers.iter().map(TypeSolver::entries).sum::<u64>(),
    };
    let plan_of = |sols: &[TypeSolution]| {
        let mut routing = Routing::new(n, problem.m());
        for (z, s) in sols.iter().enumerate() {
            set_routing(problem, &mut routing, z, &s.parent);
        }
        Plan::from_routing(problem, types.to_vec(), &routing)
    };
    match outcome {
        couple::Coupled::Optimal(sols) => Solution::optimal(NAME, problem, plan_of(&sols), stats),
        couple::Coupled::Stopped { best, bound_j } => answer_at_limit(
            problem,
            budget,
            best.map(|s| plan_of(&s)),
            costs.weight_unit * bound_j,
            stats,
        ),
        couple::Coupled::Infeasible => Ok(Solution::infeasible(
            NAME,
            reason::fixed(problem, costs),
            stats,
        )),
    }
}

/// Bits type `t` sends at each UAV in every forest (`t.own` a sensor's packets): a leaf sends
/// its own packets, an aggregating sensor gamma (own + at least the least outflow of a child).
fn reserve_sent_bits(costs: &Costs, t: &TypeData, out: &mut Vec<f64>) {
    let floor = t.least_outflow();
    out.extend(t.own.iter().map(|&o| {
        if o > 0.0 {
            o.min(t.gamma * (o + floor)) * costs.per_packet.packet_bits
        } else {
            0.0
        }
    }));
}

/// Fixed sensors under the shared channel: its branch and bound around the coupled search.
fn shared_fixed(
    costs: &Costs,
    solvers: &mut [TypeSolver],
    budget: &mut Budget<'_>,
    nodes: &mut u64,
) -> couple::Coupled {
    let (n, m) = (costs.n, solvers.len());
    let mut reserve = Vec::with_capacity(n * m);
    for s in solvers.iter() {
        reserve_sent_bits(costs, &s.data, &mut reserve);
    }
    let channel = channel::Channel {
        n,
        m,
        limit_bits: costs.capacity_limit,
        reserve_bits: &reserve,
    };
    // The channel split exactly between the types' fronts: optimal when the forests it picks
    // also keep every battery, else a lower bound for the search.
    let mut root = Vec::new();
    channel.root_caps(&mut root);
    for (z, s) in solvers.iter_mut().enumerate() {
        s.sent_cap.copy_from_slice(&root[z * n..(z + 1) * n]);
        s.sent_total_cap = root[n * m + z];
    }
    let floor_j = match share::solve(costs, solvers, channel.limit_bits, budget, nodes) {
        share::Shared::Optimal(sols) => return couple::Coupled::Optimal(sols),
        share::Shared::Infeasible => return couple::Coupled::Infeasible,
        share::Shared::Bound(b) => b,
        share::Shared::Stopped(b) if budget.exhausted() => {
            return couple::Coupled::Stopped {
                best: None,
                bound_j: b.max(0.0),
            }
        }
        share::Shared::Stopped(b) => b,
    };
    let with_sent = |sols: Vec<TypeSolution>| {
        let energy: f64 = sols.iter().map(|s| s.energy_j).sum();
        let sent: Vec<f64> = sols
            .iter()
            .flat_map(|s| s.sent_bits.iter().copied())
            .collect();
        (energy, sent, sols)
    };
    // The relaxation and the priced minima both solve the types: they share them in turn.
    let solvers = std::cell::RefCell::new(solvers);
    let counted = std::cell::Cell::new(0u64);
    let memo = std::cell::RefCell::new(priced::PricedMemo::new(m));
    let zero = vec![0.0; n];
    let relax = |caps: &[f64], budget: &mut Budget<'_>| {
        let mut solvers = solvers.borrow_mut();
        for (z, s) in solvers.iter_mut().enumerate() {
            s.sent_cap.copy_from_slice(&caps[z * n..(z + 1) * n]);
            s.sent_total_cap = caps[n * m + z];
        }
        let mut nodes = counted.get() + 1;
        let outcome = couple::solve(costs, &mut solvers, budget, &mut nodes);
        counted.set(nodes);
        match outcome {
            couple::Coupled::Optimal(sols) => {
                if let [sol] = sols.as_slice() {
                    // One type: the relaxation is its priced minimum at prices 0, whose value
                    // is its energy.
                    let sol = TypeSolution {
                        value: sol.energy_j,
                        ..sol.clone()
                    };
                    memo.borrow_mut().store(0, &caps[..n], caps[n], &zero, &sol);
                }
                let (e, sent, sols) = with_sent(sols);
                channel::Relaxed::Optimal(e, sent, sols)
            }
            couple::Coupled::Stopped { best, bound_j } => {
                channel::Relaxed::Stopped(best.map(with_sent), bound_j)
            }
            couple::Coupled::Infeasible => channel::Relaxed::Infeasible,
        }
    };
    // Each type alone within its battery (a relaxation of the batteries' coupling), at the
    // prices of its pairs.
    let load = vec![costs.capacity_limit; n];
    let no_floor = vec![f64::NEG_INFINITY; n];
    let no_price = vec![0.0; n];
    let price = |caps: &[f64], prices: &[f64], budget: &mut Budget<'_>| {
        let mut solvers = solvers.borrow_mut();
        counted.set(counted.get() + 1);
        let mut value = 0.0;
        let mut sols = Vec::with_capacity(m);
        let mut memo = memo.borrow_mut();
        for (z, s) in solvers.iter_mut().enumerate() {
            let (sent_caps, sent_prices) = (&caps[z * n..(z + 1) * n], &prices[z * n..(z + 1) * n]);
            let total = caps[n * m + z];
            if let Some(sol) = memo.recall(z, sent_caps, total, sent_prices) {
                value += sol.value;
                sols.push(sol);
                continue;
            }
            let type_caps = Caps {
                load_bits: &load,
                load_floor_bits: &no_floor,
                energy_j: &costs.battery_limit,
                energy_weight: &costs.unit_weight,
                load_price: &no_price,
                sent_bits: sent_caps,
                sent_price: sent_prices,
                sent_total_bits: total,
            };
            match s.solve(costs, type_caps, f64::INFINITY, budget) {
                single::TypeOutcome::Solved(sol) => {
                    memo.store(z, sent_caps, total, sent_prices, &sol);
                    value += sol.value;
                    sols.push(sol);
                }
                single::TypeOutcome::NoneBelow => return channel::Priced::Infeasible,
                single::TypeOutcome::Stopped(_) => return channel::Priced::Stopped,
            }
        }
        let refs: Vec<&TypeSolution> = sols.iter().collect();
        let fits = split::worst_violation(costs, &refs, &[]).is_none();
        let (e, sent, sols) = with_sent(sols);
        channel::Priced::Solved(value, e, sent, fits.then_some(sols))
    };
    let searched = channel::search(&channel, floor_j, budget, relax, Some(price));
    *nodes += counted.get();
    match searched {
        channel::Searched::Optimal(sols) => couple::Coupled::Optimal(sols),
        channel::Searched::Stopped(best, bound_j) => couple::Coupled::Stopped { best, bound_j },
        channel::Searched::Infeasible => couple::Coupled::Infeasible,
    }
}

/// A priced minimum for the shared channel's duals (per-pair caps, per-pair prices).
type PriceFn<S> = fn(&[f64], &[f64], &mut Budget<'_>) -> channel::Priced<S>;

/// Sensor choice: the search over sensor sets.
fn chosen(
    problem: &Problem,
    costs: &Costs,
    choice: &SensorChoice,
    budget: &mut Budget<'_>,
) -> Result<Solution, SolveError> {
    let n = problem.n();
    let t = problem.data_types()[0];
    let load = vec![costs.capacity_limit; n];
    let (weight, price) = (costs.unit_weight.clone(), vec![0.0; n]);
    let floor = vec![f64::NEG_INFINITY; n];
    let sent = vec![f64::INFINITY; n];
    let caps = Caps {
        load_bits: &load,
        load_floor_bits: &floor,
        energy_j: &costs.battery_limit,
        energy_weight: &weight,
        load_price: &price,
        sent_bits: &sent,
        sent_price: &price,
        sent_total_bits: f64::INFINITY,
    };
    let (mut nodes, mut entries) = (0, 0);
    let mut search = |caps: Caps<'_>, budget: &mut Budget<'_>| {
        choice::solve(
            costs,
            choice,
            t.sensing_rate,
            t.gamma,
            caps,
            budget,
            &mut nodes,
            &mut entries,
        )
    };
    let outcome = if costs.shared_channel {
        // Which UAVs sense is open, so no pair has a reserve.
        let reserve = vec![0.0; n];
        let channel = channel::Channel {
            n,
            m: 1,
            limit_bits: costs.capacity_limit,
            reserve_bits: &reserve,
        };
        let with_sent =
            |(mask, sol): (u32, TypeSolution)| (sol.energy_j, sol.sent_bits.clone(), (mask, sol));
        // The channel's caps: per UAV, then the total.
        let relax = |sent: &[f64], budget: &mut Budget<'_>| match search(
            Caps {
                sent_bits: &sent[..n],
                sent_total_bits: sent[n],
                ..caps
            },
            budget,
        ) {
            choice::Chosen::Optimal(mask, sol) => {
                let (e, sent, found) = with_sent((mask, sol));
                channel::Relaxed::Optimal(e, sent, found)
            }
            choice::Chosen::Stopped(best, bound_j) => {
                channel::Relaxed::Stopped(best.map(with_sent), bound_j)
            }
            choice::Chosen::Infeasible | choice::Chosen::NoAdmissibleSet => {
                channel::Relaxed::Infeasible
            }
        };
        let no_price: Option<PriceFn<(u32, TypeSolution)>> = None;
        let searched = channel::search(&channel, 0.0, budget, relax, no_price);
        match searched {
            channel::Searched::Optimal((mask, sol)) => choice::Chosen::Optimal(mask, sol),
            channel::Searched::Stopped(best, bound_j) => choice::Chosen::Stopped(best, bound_j),
            // Distinguish "no admissible set" from "no plan fits" as the plain search does.
            channel::Searched::Infeasible => {
                if crate::sensor_sets::admissible_sets(choice).next().is_some() {
                    choice::Chosen::Infeasible
                } else {
                    choice::Chosen::NoAdmissibleSet
                }
            }
        }
    } else {
        search(caps, budget)
    };
    let stats = SolveStats {
        seconds: budget.seconds(),
        nodes: nodes + entries,
    };
    let plan_of = |mask: u32, sol: &TypeSolution| {
        let mut routing = Routing::new(n, 1);
        set_routing(problem, &mut routing, 0, &sol.parent);
        Plan::from_routing(problem, chosen_sensors(n, u64::from(mask)), &routing)
    };
    match outcome {
        choice::Chosen::Optimal(mask, sol) => {
            Solution::optimal(NAME, problem, plan_of(mask, &sol), stats)
        }
        choice::Chosen::Stopped(best, bound_j) => answer_at_limit(
            problem,
            budget,
            best.map(|(m, s)| plan_of(m, &s)),
            costs.weight_unit * bound_j,
            stats,
        ),
        choice::Chosen::Infeasible => Ok(Solution::infeasible(
            NAME,
            reason::chosen(problem, costs, true),
            stats,
        )),
        choice::Chosen::NoAdmissibleSet => Ok(Solution::infeasible(
            NAME,
            reason::chosen(problem, costs, false),
            stats,
        )),
    }
}

/// The answer when a limit stopped the search: the incumbent with the bound `bound_j` on the
/// objective sum_i w_i E_i (J; optimal if the gap is closed anyway), or no plan with the bound.
fn answer_at_limit(
    problem: &Problem,
    budget: &Budget<'_>,
    plan: Option<Plan>,
    bound_j: f64,
    stats: SolveStats,
) -> Result<Solution, SolveError> {
    let bound = Some(bound_j).filter(|b| b.is_finite());
    let Some(plan) = plan else {
        let why = if budget.memory_out() {
            format!(
                "the memory budget ({} MiB, SolveOptions::with_memory_limit_bytes) ended the \
                 search before it found a plan",
                budget.options().memory_limit_bytes() >> 20
            )
        } else {
            "the time limit or a stop request ended the search before it found a plan".into()
        };
        return Ok(Solution::limit_reached(NAME, bound, why, stats));
    };
    let checked = crate::CheckedPlan::check(NAME, problem, plan)?;
    let objective = checked.objective_j();
    let bound_j = bound.unwrap_or(0.0).min(objective).max(0.0);
    if budget.options().gap_closed(objective, bound_j) {
        Ok(Solution::optimal_checked(NAME, checked, stats))
    } else {
        Solution::feasible_checked(NAME, checked, bound_j, stats)
    }
}
