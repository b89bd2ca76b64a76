//! Mixed-integer linear programs with hand-computed optima.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use approx::assert_abs_diff_eq;
use proptest::prelude::*;
use uavflow_bnb::{
    solve, solve_with, BnbError, BranchingRule, HeuristicContext, NodeSelection, Outcome, Problem,
    ProblemBuilder, PseudoCostInit, RelaxationSettings, Settings, Status, VarId,
};

const TOL: f64 = 1e-6;

/// Proptest case count: `BNB_PROPTEST_CASES` from the environment, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("BNB_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn all_rules() -> Vec<Settings> {
    let mut v = Vec::new();
    for branching in [
        BranchingRule::MostFractional,
        BranchingRule::PseudoCost {
            reliability: 4,
            init: PseudoCostInit::StrongBranching { max_candidates: 8 },
        },
        BranchingRule::PseudoCost {
            reliability: 2,
            init: PseudoCostInit::MostFractional,
        },
    ] {
        for node_selection in [
            NodeSelection::BestBound,
            NodeSelection::BestBoundWithDives { period: 3 },
        ] {
            for rounding in [true, false] {
                v.push(
                    Settings::builder()
                        .branching(branching)
                        .node_selection(node_selection)
                        .rounding_heuristic(rounding)
                        .build()
                        .unwrap(),
                );
            }
        }
    }
    v
}

/// min -(sum v_i x_i)  s.t.  sum w_i x_i <= cap, x binary.
fn knapsack(values: &[f64], weights: &[f64], cap: f64) -> (Problem, Vec<VarId>) {
    let mut b = ProblemBuilder::new();
    let x: Vec<VarId> = (0..values.len())
        .map(|i| b.add_binary(format!("item{i}")))
        .collect();
    b.add_le(
        "capacity",
        x.iter().zip(weights).map(|(&v, &w)| (v, w)),
        cap,
    );
    for (&v, &val) in x.iter().zip(values) {
        b.set_objective_coefficient(v, -val);
    }
    (b.build().unwrap(), x)
}

fn five_item_knapsack() -> Problem {
    knapsack(
        &[10.0, 40.0, 30.0, 50.0, 35.0],
        &[5.0, 4.0, 6.0, 3.0, 5.0],
        10.0,
    )
    .0
}

fn assert_optimal(out: &Outcome, obj: f64) {
    assert_eq!(out.status, Status::Optimal, "{out:?}");
    assert_abs_diff_eq!(
        out.objective.unwrap(),
        obj,
        epsilon = TOL * obj.abs().max(1.0)
    );
    assert!(out.bound <= out.objective.unwrap() + 1e-9, "{out:?}");
    assert!(
        out.objective.unwrap() - out.bound <= 1e-6 * obj.abs().max(1e-3),
        "{out:?}"
    );
}

#[test]
fn knapsack_five_items() {
    // values 10,40,30,50,35; weights 5,4,6,3,5; capacity 10.
    // Any three items weigh at least 3+4+5 = 12 > 10, so at most two items fit.
    // Best pairs: {2,4}: 40+50 = 90 (w 7); {4,5}: 85 (w 8); {3,4}: 80; {2,5}: 75; {2,3}: 70 (w 10).
    // Optimum: items 2 and 4 (1-based), value 90 -> objective -90.
    let p = five_item_knapsack();
    for s in all_rules() {
        let out = solve(&p, &s, &[]).unwrap();
        assert_optimal(&out, -90.0);
        assert_eq!(
            out.x.as_ref().unwrap(),
            &vec![0.0, 1.0, 0.0, 1.0, 0.0],
            "{s:?}"
        );
    }
}

#[test]
fn facility_location_toy() {
    // Open costs f = (10, 12); assignment costs (facility 1 | facility 2) for 4 unit-demand
    // customers: (2|8), (4|3), (10|2), (5|7).
    // Only 1 open: 10 + 2+4+10+5 = 31.  Only 2 open: 12 + 8+3+2+7 = 32.
    // Both: 22 + min per customer (2+3+2+5 = 12) = 34.  Optimum 31: open facility 1 only.
    let f = [10.0, 12.0];
    let c = [[2.0, 8.0], [4.0, 3.0], [10.0, 2.0], [5.0, 7.0]];
    let mut b = ProblemBuilder::new();
    let open: Vec<VarId> = (0..2).map(|i| b.add_binary(format!("open{i}"))).collect();
    for (i, &fi) in f.iter().enumerate() {
        b.set_objective_coefficient(open[i], fi);
    }
    let mut assign = Vec::new();
    for (j, cj) in c.iter().enumerate() {
        let y: Vec<VarId> = (0..2)
            .map(|i| b.add_continuous(format!("y{i}_{j}"), 0.0, 1.0))
            .collect();
        b.add_eq(format!("serve{j}"), y.iter().map(|&v| (v, 1.0)), 1.0);
        for i in 0..2 {
            b.add_le(format!("link{i}_{j}"), [(y[i], 1.0), (open[i], -1.0)], 0.0);
            b.set_objective_coefficient(y[i], cj[i]);
        }
        assign.push(y);
    }
    let p = b.build().unwrap();
    for s in all_rules() {
        let out = solve(&p, &s, &[]).unwrap();
        assert_optimal(&out, 31.0);
        let x = out.x.unwrap();
        assert_eq!((x[open[0].index()], x[open[1].index()]), (1.0, 0.0));
        for y in &assign {
            assert_abs_diff_eq!(x[y[0].index()], 1.0, epsilon = 1e-6);
        }
    }
}

#[test]
fn general_integers_with_equality_row() {
    // min a + b  s.t.  3a + 5b = 34, a, b integer in [0, 20].
    // 34 - 5b must be a non-negative multiple of 3: b = 2 (a = 8, sum 10) or b = 5 (a = 3, sum 8).
    // Optimum 8 at (3, 5); the LP relaxation (a = 0, b = 6.8, value 6.8) is fractional.
    let mut b = ProblemBuilder::new();
    let a = b.add_integer("a", 0.0, 20.0);
    let bb = b.add_integer("b", 0.0, 20.0);
    b.add_eq("sum", [(a, 3.0), (bb, 5.0)], 34.0);
    b.set_objective_coefficient(a, 1.0);
    b.set_objective_coefficient(bb, 1.0);
    let p = b.build().unwrap();
    for s in all_rules() {
        let out = solve(&p, &s, &[]).unwrap();
        assert_optimal(&out, 8.0);
        assert_eq!(out.x.unwrap(), vec![3.0, 5.0]);
    }
}

#[test]
fn negative_integer_domain() {
    // min k + 2m  s.t.  k - m >= -3.5, k + m >= 0.5, k, m integers in [-10, 10].
    // The rows read m <= k + 3.5 and m >= 0.5 - k. For integer k the cheapest m is
    // ceil(0.5 - k) = 1 - k, allowed when 1 - k <= k + 3.5 (k >= -1) and 1 - k >= -10 (k <= 11).
    // The objective k + 2(1 - k) = 2 - k decreases in k, so k = 10, m = -9, value -8.
    let mut b = ProblemBuilder::new();
    let k = b.add_integer("k", -10.0, 10.0);
    let m = b.add_integer("m", -10.0, 10.0);
    b.add_ge("r1", [(k, 1.0), (m, -1.0)], -3.5);
    b.add_ge("r2", [(k, 1.0), (m, 1.0)], 0.5);
    b.set_objective_coefficient(k, 1.0);
    b.set_objective_coefficient(m, 2.0);
    let p = b.build().unwrap();
    let out = solve(&p, &Settings::default(), &[]).unwrap();
    assert_optimal(&out, -8.0);
    assert_eq!(out.x.unwrap(), vec![10.0, -9.0]);
}

#[test]
fn infeasible_milp_needs_branching() {
    // 2x + 2y + 2z = 7 with integers in [0, 5]: the left side is even, so there is no solution,
    // while the LP relaxation (e.g. x = 3.5) is feasible. Propagation only reaches the box
    // [0, 3]^3 (2x <= 7 -> x <= 3; lower bounds 7 - 2*3 - 2*3 < 0 give nothing), so branching
    // is required to prove infeasibility.
    let mut b = ProblemBuilder::new();
    let x: Vec<VarId> = (0..3)
        .map(|i| b.add_integer(format!("x{i}"), 0.0, 5.0))
        .collect();
    b.add_eq("odd", x.iter().map(|&v| (v, 2.0)), 7.0);
    b.set_objective_coefficient(x[0], 1.0);
    let p = b.build().unwrap();
    for s in all_rules() {
        let out = solve(&p, &s, &[]).unwrap();
        assert_eq!(out.status, Status::Infeasible, "{out:?}");
        assert_eq!(out.bound, f64::INFINITY);
        assert!(out.x.is_none() && out.nodes > 1, "{out:?}");
    }
}

#[test]
fn propagation_alone_proves_infeasibility() {
    // x1 + x2 <= 0 forces x1 = x2 = 0; then x1 + x2 + x3 >= 2 needs x3 >= 2 > 1.
    let mut b = ProblemBuilder::new();
    let x: Vec<VarId> = (0..3).map(|i| b.add_binary(format!("x{i}"))).collect();
    b.add_le("off", [(x[0], 1.0), (x[1], 1.0)], 0.0);
    b.add_ge("two", x.iter().map(|&v| (v, 1.0)), 2.0);
    let p = b.build().unwrap();
    let out = solve(&p, &Settings::default(), &[]).unwrap();
    assert_eq!(out.status, Status::Infeasible);
    assert_eq!(
        (out.nodes, out.relaxations),
        (0, 0),
        "no node, no relaxation needed"
    );
}

#[test]
fn propagation_fixes_flow_and_aggregator() {
    // Routing fragment: link l in {0,1}, flow f in [0, 1e4] with f - 1e4 l <= 0, aggregator a
    // with 2a - (l) <= 0 (needs two incoming links but only one exists), reward -f - 5a, and a
    // cost 3e3 * l. With l = 1: f = 1e4, a = 0 (2a <= 1) -> -1e4 + 3e3 = -7e3. With l = 0:
    // f = 0, a = 0 -> 0. Optimum -7000 with l = 1, a = 0.
    let mut b = ProblemBuilder::new();
    let l = b.add_binary("link");
    let f = b.add_continuous("flow", 0.0, 1e4);
    let a = b.add_binary("agg");
    b.add_le("bigM", [(f, 1.0), (l, -1e4)], 0.0);
    b.add_le("agg_in", [(a, 2.0), (l, -1.0)], 0.0);
    b.set_objective_coefficient(f, -1.0);
    b.set_objective_coefficient(a, -5.0);
    b.set_objective_coefficient(l, 3e3);
    let p = b.build().unwrap();
    let out = solve(&p, &Settings::default(), &[]).unwrap();
    assert_optimal(&out, -7000.0);
    let x = out.x.unwrap();
    assert_eq!((x[0], x[2]), (1.0, 0.0));
}

#[test]
fn unbounded_relaxation_is_reported_unbounded() {
    // min -x - y, x integer >= 0 without upper bound, y binary, x - y >= 0: x -> infinity.
    let mut b = ProblemBuilder::new();
    let x = b.add_integer("x", 0.0, f64::INFINITY);
    let y = b.add_binary("y");
    b.add_ge("r", [(x, 1.0), (y, -1.0)], 0.0);
    b.set_objective_coefficient(x, -1.0);
    b.set_objective_coefficient(y, -1.0);
    let p = b.build().unwrap();
    let out = solve(&p, &Settings::default(), &[]).unwrap();
    assert_eq!(out.status, Status::Unbounded, "{out:?}");
    assert_eq!(out.bound, f64::NEG_INFINITY);
}

#[test]
fn pure_lp_and_empty_problem() {
    // min -x - 2y s.t. x + y <= 4, x <= 3, y <= 2.5 -> (1.5, 2.5), -6.5.
    let mut b = ProblemBuilder::new();
    let x = b.add_continuous("x", 0.0, 3.0);
    let y = b.add_continuous("y", 0.0, 2.5);
    b.add_le("c", [(x, 1.0), (y, 1.0)], 4.0);
    b.set_objective_coefficient(x, -1.0);
    b.set_objective_coefficient(y, -2.0);
    let out = solve(&b.build().unwrap(), &Settings::default(), &[]).unwrap();
    assert_optimal(&out, -6.5);
    // No variables at all: the objective constant is optimal.
    let mut b = ProblemBuilder::new();
    b.set_objective_constant(4.0);
    let out = solve(&b.build().unwrap(), &Settings::default(), &[]).unwrap();
    assert_optimal(&out, 4.0);
}

fn outcome_key(o: &Outcome) -> (Status, Option<Vec<f64>>, Option<f64>, f64, u64, u64) {
    (
        o.status,
        o.x.clone(),
        o.objective,
        o.bound,
        o.nodes,
        o.relaxations,
    )
}

fn lcg_knapsack(n: usize, seed: u64) -> (Problem, Vec<f64>, Vec<f64>, f64) {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) % 1000) as f64
    };
    let w: Vec<f64> = (0..n).map(|_| 10.0 + next() / 10.0).collect();
    let v: Vec<f64> = w.iter().map(|w| w + next() / 20.0).collect();
    let cap = (w.iter().sum::<f64>() / 2.0).floor();
    let (p, _) = knapsack(&v, &w, cap);
    (p, v, w, cap)
}

/// Exact 0-1 knapsack optimum by dynamic programming over integer-scaled weights (weights here
/// have one decimal, so scaling by 10 makes them integral).
fn knapsack_dp(v: &[f64], w: &[f64], cap: f64) -> f64 {
    let c = (cap * 10.0).round() as usize;
    let mut best = vec![0.0f64; c + 1];
    for (vi, wi) in v.iter().zip(w) {
        let wi = (wi * 10.0).round() as usize;
        for r in (wi..=c).rev() {
            best[r] = best[r].max(best[r - wi] + vi);
        }
    }
    best[c]
}

#[test]
fn determinism_same_problem_twice() {
    let (p, ..) = lcg_knapsack(18, 7);
    for s in all_rules().into_iter().step_by(3) {
        let a = solve(&p, &s, &[]).unwrap();
        let b = solve(&p, &s, &[]).unwrap();
        assert_eq!(outcome_key(&a), outcome_key(&b));
        assert!(a.nodes > 1, "the instance should need branching");
    }
}

#[test]
fn node_limit_returns_feasible_with_valid_bound() {
    // Five-item knapsack (optimum -90, see `knapsack_five_items`), seeded with items {1, 4}
    // (value 60, weight 8), one node only. The root LP bound is
    // 50 + 40 + 35 * 3/5 = 111 -> -111, far from -60, so the gap cannot close at the root.
    let p = five_item_knapsack();
    let s = Settings::builder()
        .node_limit(1)
        .rounding_heuristic(false)
        .build()
        .unwrap();
    let seed = vec![1.0, 0.0, 0.0, 1.0, 0.0];
    let out = solve(&p, &s, &[seed]).unwrap();
    assert_eq!(out.status, Status::Feasible, "{out:?}");
    assert_eq!(out.nodes, 1);
    assert_eq!(out.seeded_from, Some(0));
    assert!(
        out.bound <= -90.0 + 1e-9 && -90.0 <= out.objective.unwrap() + 1e-9,
        "{out:?}"
    );
}

#[test]
fn a_raised_stop_flag_ends_the_search_like_a_time_limit() {
    // The flag is raised before the solve: as with zero time, the feasible seed (items {1, 4},
    // value 60) comes back with a bound at most the optimum -90, and without a seed nothing.
    let p = five_item_knapsack();
    let flag = Arc::new(AtomicBool::new(true));
    let s = Settings::builder()
        .stop_flag(Arc::clone(&flag))
        .build()
        .unwrap();
    let out = solve(&p, &s, &[vec![1.0, 0.0, 0.0, 1.0, 0.0]]).unwrap();
    assert_eq!(out.status, Status::Feasible, "{out:?}");
    assert_eq!(out.objective, Some(-60.0));
    assert!(out.bound <= -90.0, "{out:?}");
    assert_eq!(solve(&p, &s, &[]).unwrap().status, Status::LimitNoSolution);
    // Lowered again, the same settings solve to the optimum.
    flag.store(false, Ordering::Relaxed);
    let out = solve(&p, &s, &[]).unwrap();
    assert_eq!(out.status, Status::Optimal, "{out:?}");
    assert_abs_diff_eq!(out.objective.unwrap(), -90.0, epsilon = TOL);
}

#[test]
fn time_limit_returns_incumbent_and_valid_bound() {
    // Zero time: nothing is explored, the feasible seed is returned with the trivial bound.
    let p = five_item_knapsack();
    let s = Settings::builder()
        .time_limit(Duration::ZERO)
        .build()
        .unwrap();
    let out = solve(&p, &s, &[vec![1.0, 0.0, 0.0, 1.0, 0.0]]).unwrap();
    assert_eq!(out.status, Status::Feasible);
    assert_eq!(out.objective, Some(-60.0));
    assert!(out.bound <= -90.0);
    // No seed and no time: no solution.
    let out = solve(&p, &s, &[]).unwrap();
    assert_eq!(out.status, Status::LimitNoSolution);
    assert!(out.x.is_none());
    // A short limit on a larger instance: whatever is reached, bound <= optimum <= objective.
    let (p, v, w, cap) = lcg_knapsack(40, 3);
    let opt = -knapsack_dp(&v, &w, cap);
    let s = Settings::builder()
        .time_limit(Duration::from_millis(30))
        .build()
        .unwrap();
    let out = solve(&p, &s, &[]).unwrap();
    assert!(
        matches!(
            out.status,
            Status::Feasible | Status::Optimal | Status::LimitNoSolution
        ),
        "{out:?}"
    );
    assert!(out.bound <= opt + 1e-6, "{} > {opt}", out.bound);
    if let Some(z) = out.objective {
        assert!(opt <= z + 1e-6);
    }
}

#[test]
fn initial_incumbents_are_checked() {
    let p = five_item_knapsack();
    // Overweight (5 + 4 + 6 = 15 > 10), fractional, and feasible-but-poor seeds.
    let seeds = vec![
        vec![1.0, 1.0, 1.0, 0.0, 0.0],
        vec![0.5, 0.0, 0.0, 1.0, 0.0],
        vec![0.0, 0.0, 0.0, 1.0, 0.0],
    ];
    let s = Settings::builder().node_limit(0).build().unwrap();
    let out = solve(&p, &s, &seeds).unwrap();
    assert_eq!(out.seeded_from, Some(2));
    assert_eq!(out.objective, Some(-50.0));
    // Wrong length is an error, not a silent rejection.
    assert!(matches!(
        solve(&p, &Settings::default(), &[vec![0.0; 3]]),
        Err(BnbError::IncumbentDimension {
            index: 0,
            expected: 5,
            got: 3
        })
    ));
}

#[test]
fn user_heuristic_is_called_and_verified() {
    let p = five_item_knapsack();
    let mut calls = 0;
    let mut h = |ctx: &HeuristicContext<'_>| {
        calls += 1;
        assert_eq!(ctx.relaxation.len(), 5);
        // Propose the optimum once, and an infeasible point otherwise (must be ignored).
        if calls == 1 {
            Some(vec![0.0, 1.0, 0.0, 1.0, 0.0])
        } else {
            Some(vec![1.0; 5])
        }
    };
    let s = Settings::builder()
        .rounding_heuristic(false)
        .build()
        .unwrap();
    let out = solve_with(&p, &s, &[], Some(&mut h)).unwrap();
    assert_optimal(&out, -90.0);
    assert!(calls >= 1);
}

#[test]
fn relaxation_failures_are_pessimistic() {
    // With one interior-point iteration every relaxation is MaxIterations ("unknown").
    let it1 = Settings::builder()
        .relaxation(RelaxationSettings {
            max_iter: 1,
            ..Default::default()
        })
        .build()
        .unwrap();
    // Pure integer: branching down to fully fixed leaves, which are evaluated exactly, still
    // proves the optimum -90.
    let out = solve(&five_item_knapsack(), &it1, &[]).unwrap();
    assert_optimal(&out, -90.0);
    // With a continuous variable the leaves stay unresolved: never claimed optimal, bound valid.
    // min -x - y, x binary, y in [0, 1.5], x + y <= 2 -> optimum -2 (x = 1, y = 1).
    let mut b = ProblemBuilder::new();
    let x = b.add_binary("x");
    let y = b.add_continuous("y", 0.0, 1.5);
    b.add_le("r", [(x, 1.0), (y, 1.0)], 2.0);
    b.set_objective_coefficient(x, -1.0);
    b.set_objective_coefficient(y, -1.0);
    let out = solve(&b.build().unwrap(), &it1, &[]).unwrap();
    assert!(
        matches!(out.status, Status::Feasible | Status::Inconclusive),
        "{out:?}"
    );
    assert!(out.unresolved_nodes > 0 && out.bound <= -2.0);
}

/// The same routing-like MILP in energy units multiplied by `k` (objective and energy rows).
fn energy_problem(k: f64) -> Problem {
    // Two links with per-bit energies 1e-7 J and 3e-7 J (plus a fixed 2e-2 J activation each)
    // carry 1e6 bits in total; link 2 alone can carry at most 6e5 bits, link 1 at most 8e5.
    // Energy E_i = e_i * bits_i + a_i * on_i (equality rows, in J, times k).
    // Options: both on (needs both since neither alone carries 1e6):
    // minimise 1e-7 b1 + 3e-7 b2 with b1 <= 8e5 -> b1 = 8e5, b2 = 2e5:
    // E = 0.08 + 0.06 + 0.02 + 0.02 = 0.18 J.
    let mut b = ProblemBuilder::new();
    let on: Vec<VarId> = (0..2).map(|i| b.add_binary(format!("on{i}"))).collect();
    let bits: Vec<VarId> = (0..2)
        .map(|i| b.add_continuous(format!("bits{i}"), 0.0, 1e6))
        .collect();
    let e: Vec<VarId> = (0..2)
        .map(|i| b.add_continuous(format!("E{i}"), 0.0, f64::INFINITY))
        .collect();
    let per_bit = [1e-7, 3e-7];
    let cap = [8e5, 6e5];
    for i in 0..2 {
        b.add_eq(
            format!("energy{i}"),
            [(e[i], k), (bits[i], -k * per_bit[i]), (on[i], -k * 2e-2)],
            0.0,
        );
        b.add_le(format!("cap{i}"), [(bits[i], 1.0), (on[i], -cap[i])], 0.0);
        b.set_objective_coefficient(e[i], k);
    }
    b.add_eq("demand", bits.iter().map(|&v| (v, 1.0)), 1e6);
    b.build().unwrap()
}

#[test]
fn scaling_invariance_energy_units() {
    let base = solve(&energy_problem(1.0), &Settings::default(), &[]).unwrap();
    assert_optimal(&base, 0.18);
    let xb = base.x.clone().unwrap();
    assert_eq!((xb[0], xb[1]), (1.0, 1.0));
    assert_abs_diff_eq!(xb[2], 8e5, epsilon = 1e-2);
    for k in [1e-6, 1e4] {
        let out = solve(&energy_problem(k), &Settings::default(), &[]).unwrap();
        assert_optimal(&out, 0.18 * k);
        let x = out.x.unwrap();
        assert_eq!(&x[..2], &xb[..2], "same binaries for k = {k}");
        for j in 2..4 {
            assert!(
                (x[j] - xb[j]).abs() <= 1e-6 * xb[j].abs().max(1.0),
                "k = {k}: {x:?} vs {xb:?}"
            );
        }
        for j in 4..6 {
            assert!(
                (x[j] - xb[j]).abs() <= 1e-6 * xb[j].abs().max(1e-3),
                "k = {k}: {x:?} vs {xb:?}"
            );
        }
        assert_abs_diff_eq!(
            out.objective.unwrap() / k,
            base.objective.unwrap(),
            epsilon = 1e-8
        );
    }
    // Without scaling the same answer is expected on this small instance too.
    let unscaled = solve(
        &energy_problem(1.0),
        &Settings::builder().scaling(false).build().unwrap(),
        &[],
    )
    .unwrap();
    assert_optimal(&unscaled, 0.18);
}

fn brute_force_knapsack(v: &[f64], w: &[f64], cap: f64) -> f64 {
    let n = v.len();
    (0u32..1 << n)
        .filter(|m| {
            (0..n)
                .filter(|i| m >> i & 1 == 1)
                .map(|i| w[i])
                .sum::<f64>()
                <= cap
        })
        .map(|m| {
            (0..n)
                .filter(|i| m >> i & 1 == 1)
                .map(|i| v[i])
                .sum::<f64>()
        })
        .fold(0.0, f64::max)
}

fn permutations(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    for p in permutations(n - 1) {
        for pos in 0..=p.len() {
            let mut q = p.clone();
            q.insert(pos, n - 1);
            out.push(q);
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(48), ..ProptestConfig::default() })]

    #[test]
    fn random_knapsack_matches_brute_force(
        items in prop::collection::vec((1u32..30, 1u32..20), 1..9),
        cap_frac in 0.1f64..0.9,
        rule in 0usize..12,
    ) {
        let v: Vec<f64> = items.iter().map(|t| f64::from(t.0)).collect();
        let w: Vec<f64> = items.iter().map(|t| f64::from(t.1)).collect();
        let cap = (w.iter().sum::<f64>() * cap_frac).floor();
        let (p, _) = knapsack(&v, &w, cap);
        let out = solve(&p, &all_rules()[rule], &[]).unwrap();
        let best = brute_force_knapsack(&v, &w, cap);
        prop_assert_eq!(out.status, Status::Optimal);
        prop_assert!((out.objective.unwrap() + best).abs() <= 1e-6 * best.max(1.0),
            "bnb {:?} vs brute force {}", out.objective, -best);
        prop_assert!(out.bound <= -best + 1e-9);
    }

    #[test]
    fn random_assignment_matches_brute_force(
        n in 2usize..5,
        costs in prop::collection::vec(0u32..50, 16),
        forbid in prop::collection::vec(any::<bool>(), 16),
        rule in 0usize..12,
    ) {
        // x_ij binary, each row and column assigned once; some pairs forbidden (may be infeasible).
        let mut b = ProblemBuilder::new();
        let x: Vec<Vec<VarId>> = (0..n).map(|i| (0..n).map(|j| b.add_binary(format!("x{i}{j}"))).collect()).collect();
        for i in 0..n {
            b.add_eq(format!("row{i}"), (0..n).map(|j| (x[i][j], 1.0)), 1.0);
            b.add_eq(format!("col{i}"), (0..n).map(|j| (x[j][i], 1.0)), 1.0);
            for j in 0..n {
                b.set_objective_coefficient(x[i][j], f64::from(costs[i * 4 + j]));
                if forbid[i * 4 + j] && (i + j) % 2 == 0 {
                    b.add_le(format!("forbid{i}{j}"), [(x[i][j], 1.0)], 0.0);
                }
            }
        }
        let p = b.build().unwrap();
        let allowed = |i: usize, j: usize| !(forbid[i * 4 + j] && (i + j) % 2 == 0);
        let best = permutations(n)
            .into_iter()
            .filter(|perm| perm.iter().enumerate().all(|(i, &j)| allowed(i, j)))
            .map(|perm| perm.iter().enumerate().map(|(i, &j)| f64::from(costs[i * 4 + j])).sum::<f64>())
            .reduce(f64::min);
        let out = solve(&p, &all_rules()[rule], &[]).unwrap();
        match best {
            None => prop_assert_eq!(out.status, Status::Infeasible),
            Some(best) => {
                prop_assert_eq!(out.status, Status::Optimal);
                prop_assert!((out.objective.unwrap() - best).abs() <= 1e-6 * best.max(1.0),
                    "bnb {:?} vs brute force {}", out.objective, best);
            }
        }
    }
}

/// Uncapacitated facility location: open binaries, continuous assignments y_ij in [0, 1] with
/// y_ij <= open_i, each customer served once; objective scaled by `k`.
fn facility_problem(f: &[f64], c: &[Vec<f64>], k: f64) -> Problem {
    let mut b = ProblemBuilder::new();
    let open: Vec<VarId> = (0..f.len())
        .map(|i| b.add_binary(format!("open{i}")))
        .collect();
    for (i, &fi) in f.iter().enumerate() {
        b.set_objective_coefficient(open[i], k * fi);
    }
    for (j, cj) in c.iter().enumerate() {
        let y: Vec<VarId> = (0..f.len())
            .map(|i| b.add_continuous(format!("y{i}_{j}"), 0.0, 1.0))
            .collect();
        b.add_eq(format!("serve{j}"), y.iter().map(|&v| (v, 1.0)), 1.0);
        for i in 0..f.len() {
            b.add_le(format!("link{i}_{j}"), [(y[i], 1.0), (open[i], -1.0)], 0.0);
            b.set_objective_coefficient(y[i], k * cj[i]);
        }
    }
    b.build().unwrap()
}

/// Brute force: for every non-empty open set, each customer uses its cheapest open facility.
fn facility_brute_force(f: &[f64], c: &[Vec<f64>]) -> f64 {
    (1u32..1 << f.len())
        .map(|m| {
            let open: Vec<usize> = (0..f.len()).filter(|i| m >> i & 1 == 1).collect();
            open.iter().map(|&i| f[i]).sum::<f64>()
                + c.iter()
                    .map(|cj| open.iter().map(|&i| cj[i]).fold(f64::INFINITY, f64::min))
                    .sum::<f64>()
        })
        .fold(f64::INFINITY, f64::min)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(32), ..ProptestConfig::default() })]

    #[test]
    fn random_facility_location_matches_brute_force(
        nf in 2usize..5,
        nc in 2usize..6,
        fixed in prop::collection::vec(1u32..40, 4),
        assign in prop::collection::vec(1u32..30, 20),
        rule in 0usize..12,
        k_exp in prop::sample::select(vec![-6i32, 0, 4]),
    ) {
        let f: Vec<f64> = fixed[..nf].iter().map(|&v| f64::from(v)).collect();
        let c: Vec<Vec<f64>> = (0..nc).map(|j| (0..nf).map(|i| f64::from(assign[j * 4 + i])).collect()).collect();
        let k = 10f64.powi(k_exp);
        let out = solve(&facility_problem(&f, &c, k), &all_rules()[rule], &[]).unwrap();
        let best = facility_brute_force(&f, &c);
        prop_assert_eq!(out.status, Status::Optimal);
        let z = out.objective.unwrap() / k;
        prop_assert!((z - best).abs() <= 1e-6 * best, "bnb {} vs brute force {} (k = {})", z, best, k);
        prop_assert!(out.bound / k <= best * (1.0 + 1e-9));
    }
}
