//! Intervals of the paper's tracking mission (3 UAVs, seed 0) that were slow for the exact
//! motion search: each is proven optimal with every compiled inner backend, the energies agree
//! to 1e-6 relative, and they match the optimum pinned here (found by the search before its
//! speed-ups, with a different order of nodes and incumbents).

#![cfg(feature = "clarabel")]

use std::path::Path;

use uavflow_model::{evaluate, Interval, Snapshot};
use uavflow_solvers::{solve_interval, Backend, SolveOptions, Status};

/// File under `tests/snapshots/tracking`, what makes it hard, its optimum (J), and a budget of
/// subproblems (convex programs and fixed-position solves) for the search with `dp`: a few
/// times what it takes, far below the thousands it once took.
const CASES: [(&str, &str, f64, u64); 4] = [
    (
        "b20_log10_k51.json",
        "B = 20 kbit/s, log10, interval 51: a relay chain 0 -> 2 -> 1 -> base whose relaxations \
         Clarabel solves only to reduced accuracy",
        2.405441381e-1,
        100,
    ),
    (
        "b20_log10_k22.json",
        "B = 20 kbit/s, log10, interval 22: the relay chain, r_safe broken on its links at no \
         cost in the relaxation",
        2.516643130e-2,
        100,
    ),
    (
        "b20_log10_k56.json",
        "B = 20 kbit/s, log10, interval 56: two sensors and a relay",
        3.057816981e-1,
        200,
    ),
    (
        "b7_log10_k19.json",
        "B = 7 kbit/s, log10, interval 19: two sensors straight to the base, r_safe between them",
        4.516237002e-2,
        300,
    ),
];

fn interval(file: &str) -> Interval {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/snapshots/tracking")
        .join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    Snapshot::from_json(&text).unwrap().into_interval().unwrap()
}

#[test]
fn slow_mission_intervals_are_proven_and_agree_across_backends() {
    for (file, what, expected, budget) in CASES {
        let interval = interval(file);
        assert!(matches!(interval, Interval::Moving(_)), "{file}");
        for backend in Backend::exact() {
            let solver = backend.solver().unwrap();
            let answer = solve_interval(solver.as_ref(), &interval, &SolveOptions::default())
                .unwrap_or_else(|e| panic!("{file} ({what}), {backend}: {e}"));
            let s = answer.solution();
            assert_eq!(s.status(), Status::Optimal, "{file} ({what}), {backend}");
            let e = s.energy_j().unwrap();
            if backend == Backend::Dp {
                let nodes = s.stats().nodes;
                assert!(nodes <= budget, "{file} ({what}): {nodes} subproblems");
            }
            assert!(
                (e - expected).abs() <= 1e-6 * expected,
                "{file} ({what}), {backend}: {e} J, expected {expected} J"
            );
            let bound = s.bound_j().unwrap_or(e);
            assert!(
                bound <= e && e - bound <= 1e-6 * e,
                "{file}, {backend}: {bound}"
            );
            let at = answer.problem();
            let eval = evaluate(at, s.plan().unwrap().plan());
            assert!(
                eval.is_feasible(),
                "{file}, {backend}: {:?}",
                eval.violations
            );
        }
    }
}
