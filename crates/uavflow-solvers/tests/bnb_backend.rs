//! The `bnb` backend under limits: a plan with a proven bound that is at most the true
//! optimum (found by the `enumerate` reference), and paper examples worked out by hand.
#![cfg(feature = "clarabel")]

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use uavflow_model::{Node, Snapshot};
use uavflow_solvers::bnb::Bnb;
use uavflow_solvers::enumerate::Enumerate;
use uavflow_solvers::{SolveOptions, Solver, Status};
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

/// The optimum of the exhaustive reference, J.
fn reference_optimum(problem: &uavflow_model::Problem) -> f64 {
    Enumerate::default()
        .solve(problem, &SolveOptions::default())
        .unwrap()
        .energy_j()
        .unwrap()
}

#[test]
fn time_limit_gives_a_feasible_plan_with_a_valid_bound() {
    let family = Family {
        uavs: 6,
        types: 1,
        sensor_choice: false,
        bandwidth: BandwidthRegime::Loose,
        binding_batteries: false,
    };
    let short = SolveOptions::default().with_time_limit_s(0.003).unwrap();
    let mut limited = 0;
    for seed in 0..6 {
        let problem = seeded_problem(family, seed);
        let optimum = reference_optimum(&problem);
        let s = Bnb::default().solve(&problem, &short).unwrap();
        match s.status() {
            Status::Feasible => {
                limited += 1;
                let (e, b) = (s.energy_j().unwrap(), s.bound_j().unwrap());
                assert!(b < e, "seed {seed}: bound {b} not below energy {e}");
                assert!(
                    b <= optimum * (1.0 + 1e-9),
                    "seed {seed}: bound {b} above optimum {optimum}"
                );
                assert!(
                    e >= optimum * (1.0 - 1e-9),
                    "seed {seed}: plan {e} below optimum {optimum}"
                );
            }
            Status::Optimal => {
                assert!((s.energy_j().unwrap() - optimum).abs() <= 1e-6 * optimum);
            }
            other => panic!("seed {seed}: unexpected status {other}"),
        }
    }
    assert!(
        limited > 0,
        "3 ms never stopped the search: the test does not test the limit"
    );
}

#[test]
fn a_raised_stop_flag_returns_the_seed_plan_with_a_valid_bound() {
    // Raised before the solve: the search stops at its first check, so every answer is the
    // baseline or greedy seed (feasible) or no plan, never a proof, and the bound stays at
    // most the optimum of the exhaustive reference.
    let family = Family {
        uavs: 6,
        types: 2,
        sensor_choice: false,
        bandwidth: BandwidthRegime::Tight,
        binding_batteries: false,
    };
    let flag = Arc::new(AtomicBool::new(true));
    let stopped = SolveOptions::default().with_stop_flag(Arc::clone(&flag));
    for seed in 1..4 {
        let problem = seeded_problem(family, seed);
        let optimum = reference_optimum(&problem);
        let s = Bnb::default().solve(&problem, &stopped).unwrap();
        match s.status() {
            Status::Feasible => {
                let (e, b) = (s.energy_j().unwrap(), s.bound_j().unwrap());
                assert!(
                    b <= optimum * (1.0 + 1e-9),
                    "seed {seed}: bound {b} > {optimum}"
                );
                assert!(
                    e >= optimum * (1.0 - 1e-9),
                    "seed {seed}: plan {e} < {optimum}"
                );
            }
            Status::LimitReached => assert!(s.energy_j().is_none()),
            other => panic!("seed {seed}: {other} with the stop flag raised"),
        }
    }
}

#[test]
fn cycle_example_optimum_worked_by_hand() {
    // docs/model.md: 1 -> 0 -> 2 -> base costs 592.85 mJ, the cheapest delivering plan.
    let text = include_str!("../../../tests/snapshots/paper/cycle_example.json");
    let p = Snapshot::parse_problem(text).unwrap();
    let s = Bnb::default().solve(&p, &SolveOptions::default()).unwrap();
    assert_eq!(s.status(), Status::Optimal);
    assert!((s.energy_j().unwrap() - 0.592852992).abs() < 1e-6);
    let r = s.plan().unwrap().plan().routing(3, 1);
    assert_eq!(r.get(0, 0), Some(Node::Uav(2)));
}

#[test]
fn a_fleet_past_its_size_is_refused_before_any_work_and_names_decomp() {
    // 33 UAVs, one more than `MAX_UAVS`: the first factorization of such a relaxation could
    // not be interrupted by the 1-s limit, so the backend refuses instead of overrunning it.
    let family = Family {
        uavs: uavflow_solvers::bnb::MAX_UAVS + 1,
        types: 1,
        sensor_choice: false,
        bandwidth: BandwidthRegime::Loose,
        binding_batteries: false,
    };
    let problem = seeded_problem(family, 1);
    let options = SolveOptions::default().with_time_limit_s(1.0).unwrap();
    match Bnb::default().solve(&problem, &options) {
        Err(uavflow_solvers::SolveError::TooLarge { solver, message }) => {
            assert_eq!(solver, "bnb");
            assert!(message.contains("33 UAVs"), "{message}");
            assert!(message.contains("decomp"), "{message}");
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
}
