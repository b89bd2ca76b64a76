//! The optimiser's round on the four-UAV example of
//! `crates/uavflow-protocols/tests/rounds_by_hand.rs` (UAVs at x = 500, 1000, 1500, 2000 m, the
//! base at the origin, one type sensed by all, gamma = 0.7, 5120 bit per stream): every compiled
//! backend proves the same optimum, the chain 3 -> 2 -> 1 -> 0 -> base that MTE also flies,
//! whose energy is worked by hand there and again below; no protocol's round is cheaper.

use uavflow_model::{evaluate, Node, Snapshot};
use uavflow_protocols::{Ruled, Strategy};
use uavflow_solvers::{Backend, SolveOptions, Status};

#[test]
fn the_optimum_of_the_four_uav_round_is_the_aggregating_chain() {
    let problem = Snapshot::parse_problem(include_str!(
        "../crates/uavflow-protocols/tests/four_in_a_line.json"
    ))
    .unwrap();
    // Every hop of the chain is 500 m (2.5045e-5 J/bit); the flows are 5120, 0.7 * 10240 =
    // 7168, 0.7 * 12288 = 8601.6 and 0.7 * 13721.6 = 9605.12 bit out of UAVs 3, 2, 1, 0.
    // UAV 3: 0.256e-3 + 5120 * 2.5045e-5 = 0.1284864 J.
    // UAV 2: 0.256e-3 + 1e-8 * 10240 + 1.35e-7 * 5120 + 7168 * 2.5045e-5 = 0.18057216 J.
    // UAV 1: 0.256e-3 + 1e-8 * 12288 + 1.35e-7 * 7168 + 8601.6 * 2.5045e-5 = 0.216773632 J.
    // UAV 0: 0.256e-3 + 1e-8 * 13721.6 + 1.35e-7 * 8601.6 + 9605.12 * 2.5045e-5 = 0.2421146624 J.
    let optimum_j: f64 = 0.1284864 + 0.18057216 + 0.216773632 + 0.2421146624;
    assert!((optimum_j - 0.7679468544).abs() < 1e-12);
    for backend in Backend::exact() {
        let solution = backend
            .solver()
            .unwrap()
            .solve(&problem, &SolveOptions::default())
            .unwrap();
        assert_eq!(solution.status(), Status::Optimal, "{backend}");
        let plan = solution.plan().unwrap();
        let energy = plan.energy_j();
        assert!(
            (energy - optimum_j).abs() <= 1e-9 * optimum_j,
            "{backend}: {energy} J"
        );
        let mut next: Vec<(usize, Node)> =
            plan.plan().links.iter().map(|l| (l.from, l.to)).collect();
        next.sort_by_key(|l| l.0);
        assert_eq!(
            next,
            vec![
                (0, Node::Base(0)),
                (1, Node::Uav(0)),
                (2, Node::Uav(1)),
                (3, Node::Uav(2))
            ],
            "{backend}"
        );
    }
    // Rounds 0-3 of every protocol cost at least the optimum.
    for strategy in Strategy::ALL {
        // A strategy that is no protocol (the optimiser) has no rounds of its own.
        let Ok(mut ruled) = Ruled::new(strategy, 0) else {
            continue;
        };
        for round in 0..4 {
            let e = evaluate(&problem, &ruled.plan(round, &problem).plan).energy_j;
            assert!(
                e >= optimum_j * (1.0 - 1e-12),
                "{strategy} round {round}: {e} J"
            );
        }
    }
}
