//! Unit tests of the enumerate backend on instances whose optimum is worked out by hand below.
//!
//! Constants: the paper's tracking radio (L = 1024 bit, eps_s = 50, eps_p = 10, eps_r = 135,
//! eps_t = 45 nJ/bit, eps_rf = 0.1 nJ/bit/m^2, beta = 2); only the bandwidth varies. A link over
//! d metres costs 45e-9 + 1e-10 d^2 J/bit: 1.045e-6 over 100 m, 1.055e-6 over sqrt(10100) m,
//! 55e-9 over 10 m, 4.045e-6 over 200 m.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

use uavflow_model::{
    evaluate, evaluate_with, CheckOptions, DataType, DeliveryRule, Node, Plan, Problem, Radio,
    Routing, Sensing, SensorChoice, Uav,
};

use super::*;
use crate::test_support::{assert_optimal, parent};
use crate::Status;

fn radio(bandwidth_bps: f64) -> Radio {
    Radio {
        bandwidth_bps,
        ..Radio::PAPER_TRACKING
    }
}

fn uavs(positions: &[[f64; 2]], batteries: &[Option<f64>]) -> Vec<Uav> {
    positions
        .iter()
        .enumerate()
        .map(|(i, &position)| Uav {
            position,
            battery_j: batteries.get(i).copied().flatten(),
            energy_weight: 1.0,
        })
        .collect()
}

fn fixed(
    positions: &[[f64; 2]],
    batteries: &[Option<f64>],
    types: &[(f64, f64)],
    sensors: Vec<Vec<usize>>,
    bandwidth_bps: f64,
) -> Problem {
    let types = types
        .iter()
        .map(|&(gamma, sensing_rate)| DataType {
            gamma,
            sensing_rate,
        })
        .collect();
    Problem::new(
        uavs(positions, batteries),
        [0.0, 0.0],
        types,
        Sensing::Fixed(sensors),
        radio(bandwidth_bps),
    )
    .unwrap()
}

fn solve(p: &Problem) -> Solution {
    Enumerate::default()
        .solve(p, &SolveOptions::default())
        .unwrap()
}

/// UAV 0 at 200 m senses 5 packets, UAV 1 sits half way.
fn relay_line(bandwidth_bps: f64) -> Problem {
    fixed(
        &[[200.0, 0.0], [100.0, 0.0]],
        &[],
        &[(0.7, 5.0)],
        vec![vec![0], vec![]],
        bandwidth_bps,
    )
}

#[test]
fn relaying_beats_direct_by_the_square_law() {
    // Direct: 5120 bit * (50e-9 + 4.045e-6) = 20.9664 mJ. Relay 0 -> 1 -> base: UAV 0
    // 5120 * (50e-9 + 1.045e-6) = 5.6064 mJ, UAV 1 5120 * (135e-9 + 1.045e-6) = 6.0416 mJ,
    // 11.648 mJ; UAV 1 sends and receives 10240 bit.
    let s = solve(&relay_line(20_000.0));
    assert_optimal(&s, 0.011648);
    assert_eq!(parent(&s, 0, 0), Some(Node::Uav(1)));
    assert_eq!(parent(&s, 1, 0), Some(Node::Base(0)));
}

#[test]
fn tight_bandwidth_forces_the_direct_link() {
    // B*h = 10000 bit < 10240 bit of the relay: only the direct link is left, 20.9664 mJ.
    let s = solve(&relay_line(10_000.0));
    assert_optimal(&s, 0.0209664);
    assert_eq!(parent(&s, 0, 0), Some(Node::Base(0)));
    assert_eq!(parent(&s, 1, 0), None);
}

/// UAV 0 at (100, 0) and UAV 1 at (100, 10) both sense 4 packets of each type.
fn close_pair(gamma: f64, m: usize, batteries: &[Option<f64>], bandwidth_bps: f64) -> Problem {
    fixed(
        &[[100.0, 0.0], [100.0, 10.0]],
        batteries,
        &vec![(gamma, 4.0); m],
        vec![(0..m).collect(), (0..m).collect()],
        bandwidth_bps,
    )
}

// Per type, 4 packets = 4096 bit each:
// direct: UAV 0 4096 (50e-9 + 1.045e-6) = 4.48512 mJ, UAV 1 4096 (50e-9 + 1.055e-6) =
//   4.52608 mJ, 9.0112 mJ in total.
// 1 -> 0 -> base, gamma 0.5: UAV 1 4096 (50e-9 + 55e-9) = 0.43008 mJ; UAV 0 aggregates 8
//   packets into 4: sense 0.2048, process 8192 * 10e-9 = 0.08192, receive 4096 * 135e-9 =
//   0.55296, send 4096 * 1.045e-6 = 4.28032 mJ, 5.12 mJ; 5.55008 mJ in total. UAV 0 sends and
//   receives 8192 bit, UAV 1 4096 bit.
// 0 -> 1 -> base, gamma 0.5: 0.43008 + (0.2048 + 0.08192 + 0.55296 + 4096 * 1.055e-6 =
//   4.32128) = 5.59104 mJ; UAV 1 aggregates (5.16096 mJ).
// With gamma 1 the aggregator sends all 8 packets: 1 -> 0 -> base costs 0.43008 + 0.2048 +
//   0.08192 + 0.55296 + 8192 * 1.045e-6 = 9.8304 mJ, 0 -> 1 -> base 9.91232 mJ, both above
//   the direct 9.0112 mJ.
const DIRECT: f64 = 0.0090112;
const AGG_AT_0: f64 = 0.00555008;
const AGG_AT_1: f64 = 0.00559104;

#[test]
fn aggregation_wins_only_when_it_reduces_data() {
    let s = solve(&close_pair(0.5, 1, &[], 1e6));
    assert_optimal(&s, AGG_AT_0);
    assert_eq!(parent(&s, 1, 0), Some(Node::Uav(0)));
    assert_eq!(s.plan().unwrap().plan().aggregators, vec![vec![0], vec![]]);
    let s = solve(&close_pair(1.0, 1, &[], 1e6));
    assert_optimal(&s, DIRECT);
}

#[test]
fn a_binding_battery_moves_the_aggregator() {
    // UAV 0 has 5 mJ < 5.12 mJ it spends as aggregator: UAV 1 aggregates instead (UAV 0 then
    // spends 0.43008 mJ).
    let s = solve(&close_pair(0.5, 1, &[Some(0.005)], 1e6));
    assert_optimal(&s, AGG_AT_1);
    assert_eq!(parent(&s, 0, 0), Some(Node::Uav(1)));
    // Both at 5 mJ: neither can aggregate, both send directly (4.48512 and 4.52608 mJ).
    let s = solve(&close_pair(0.5, 1, &[Some(0.005), Some(0.005)], 1e6));
    assert_optimal(&s, DIRECT);
}

#[test]
fn bandwidth_couples_the_types() {
    // Two types. Loose: both aggregate at UAV 0 (16384 bit there), 2 * 5.55008 mJ.
    assert_optimal(&solve(&close_pair(0.5, 2, &[], 16_384.0)), 2.0 * AGG_AT_0);
    // B*h = 12288 bit: an aggregator carries 8192 bit of its type and at least 4096 of the
    // other, so the two types must aggregate at different UAVs: 5.55008 + 5.59104 mJ.
    let s = solve(&close_pair(0.5, 2, &[], 12_288.0));
    assert_optimal(&s, AGG_AT_0 + AGG_AT_1);
    let aggs = &s.plan().unwrap().plan().aggregators;
    assert_eq!(aggs[0].len() + aggs[1].len(), 2);
    assert_eq!(aggs[0].len(), 1);
    // B*h = 12000 bit: no aggregation at all, both types direct.
    assert_optimal(&solve(&close_pair(0.5, 2, &[], 12_000.0)), 2.0 * DIRECT);
}

#[test]
fn the_cheap_cycle_is_never_returned() {
    // Base (0,0); UAVs 0 (1000,0), 1 (1000,10), 2 (100,0); all sense 5 packets, gamma 0.7.
    let p = fixed(
        &[[1000.0, 0.0], [1000.0, 10.0], [100.0, 0.0]],
        &[],
        &[(0.7, 5.0)],
        vec![vec![0]; 3],
        1e6,
    );
    // The cyclic plan 0 -> 1 -> 0, 2 -> base: on the cycle each UAV aggregates, x = 0.7 (5 + x),
    // x = 3.5 / 0.3 packets per link; UAV 2 spends 5120 * (50e-9 + 1.045e-6) J.
    let x = 3.5 / 0.3;
    let l = 1024.0;
    let on_cycle = l * (50e-9 * 5.0 + 10e-9 * (5.0 + x) + 135e-9 * x + 55e-9 * x);
    let cyclic_j = 2.0 * on_cycle + 5.0 * l * (50e-9 + 1.045e-6);
    let mut routing = Routing::new(3, 1);
    routing.set(0, 0, Some(Node::Uav(1)));
    routing.set(1, 0, Some(Node::Uav(0)));
    routing.set(2, 0, Some(Node::Base(0)));
    let cyclic = Plan::from_routing(&p, vec![vec![0]; 3], &routing);
    let mut claimed = cyclic.clone();
    for link in &mut claimed.links {
        if link.to != Node::Base(0) {
            link.packets = x;
        }
    }
    let literal = CheckOptions {
        delivery: DeliveryRule::PaperLiteralAllowsDataLoss,
    };
    let e = evaluate_with(&p, &claimed, &literal);
    assert!(e.is_feasible(), "{:?}", e.violations);
    assert!((e.energy_j - cyclic_j).abs() < 1e-12);
    assert!(!evaluate(&p, &claimed).is_feasible());

    let s = solve(&p);
    assert_eq!(s.status(), Status::Optimal);
    let plan = s.plan().unwrap().plan();
    let r = plan.routing(3, 1);
    for i in 0..3 {
        // Every parent chain reaches the base within n hops.
        let mut k = i;
        let mut hops = 0;
        while let Some(Node::Uav(j)) = r.get(k, 0) {
            k = j;
            hops += 1;
            assert!(hops <= 3, "UAV {i} is on a cycle");
        }
        assert_eq!(r.get(k, 0), Some(Node::Base(0)));
    }
    assert!(evaluate(&p, plan).is_feasible());
    // At least 5 packets must leave the pair {0, 1} over at least 900 m:
    // 5120 * (45e-9 + 1e-10 * 900^2) = 0.415 J.
    let energy = s.energy_j().unwrap();
    assert!(energy > cyclic_j && energy > 0.41, "{energy} J");
}

#[test]
fn sensor_choice_picks_the_cheapest_admissible_set() {
    // Gains 1, 1, 2 and min_info 2: admissible sets are {2} and every set of two or more.
    // UAVs 0 (100,0) and 1 (0,100) direct: 2 * 5120 * (50e-9 + 1.045e-6) = 11.2128 mJ. Any set
    // with UAV 2 (400,0) pays at least 5120 * (50e-9 + 45e-9 + 1e-10 * 300^2) = 46.31 mJ.
    let p = Problem::new(
        uavs(&[[100.0, 0.0], [0.0, 100.0], [400.0, 0.0]], &[]),
        [0.0, 0.0],
        vec![DataType {
            gamma: 0.7,
            sensing_rate: 5.0,
        }],
        Sensing::Choice(SensorChoice {
            info_gain: vec![1.0, 1.0, 2.0],
            min_info: 2.0,
            eligible: vec![true; 3],
        }),
        radio(1e6),
    )
    .unwrap();
    let s = solve(&p);
    assert_optimal(&s, 0.0112128);
    assert_eq!(
        s.plan().unwrap().plan().sensors,
        vec![vec![0], vec![0], vec![]]
    );
}

#[test]
fn twelve_uavs_are_refused_at_once() {
    let positions: Vec<[f64; 2]> = (0..12).map(|i| [10.0 * i as f64, 50.0]).collect();
    let p = fixed(&positions, &[], &[(0.7, 5.0)], vec![vec![0]; 12], 1e6);
    let start = Instant::now();
    let err = Enumerate::default()
        .solve(&p, &SolveOptions::default())
        .unwrap_err();
    assert!(start.elapsed().as_secs_f64() < 0.1);
    let text = err.to_string();
    assert!(matches!(err, SolveError::TooLarge { .. }), "{text}");
    assert!(
        text.contains("12 UAVs") && text.contains("at most"),
        "{text}"
    );
}

#[test]
fn the_required_sizes_are_accepted() {
    let size = |n: usize, m: usize| {
        let positions: Vec<[f64; 2]> = (0..n).map(|i| [10.0 * i as f64, 50.0]).collect();
        let types = vec![(0.7, 5.0); m];
        // One sensor per type is the largest case (more non-sensors that may relay).
        let mut sensors = vec![Vec::new(); n];
        sensors[0] = (0..m).collect();
        Enumerate::instance_size(&fixed(&positions, &[], &types, sensors, 1e6))
    };
    let all = |n: usize, m: usize| {
        let positions: Vec<[f64; 2]> = (0..n).map(|i| [10.0 * i as f64, 50.0]).collect();
        let types = vec![(0.7, 5.0); m];
        Enumerate::instance_size(&fixed(
            &positions,
            &[],
            &types,
            vec![(0..m).collect(); n],
            1e6,
        ))
    };
    for (n, m) in [(6, 1), (7, 1), (8, 1), (4, 3), (5, 2), (5, 3)] {
        assert!(
            size(n, m).accepted(),
            "{n} UAVs, {m} types: {:?}",
            size(n, m)
        );
    }
    for (n, m) in [(6, 1), (7, 1), (8, 1), (4, 3), (5, 2), (3, 6)] {
        assert!(all(n, m).accepted(), "{n} UAVs, {m} types: {:?}", all(n, m));
    }
    for (n, m) in [(9, 1), (5, 3), (6, 2), (4, 4)] {
        assert!(!all(n, m).accepted(), "{n} UAVs, {m} types");
    }
}

#[test]
fn own_data_beyond_the_bandwidth_is_infeasible_with_the_models_reason() {
    // A sole sensor must send 5120 bit, B*h = 5000 bit.
    let p = fixed(&[[100.0, 0.0]], &[], &[(0.7, 5.0)], vec![vec![0]], 5000.0);
    let s = solve(&p);
    assert_eq!(s.status(), Status::Infeasible);
    assert!(
        s.reason().unwrap().starts_with("(bw): UAV 0"),
        "{:?}",
        s.reason()
    );
}

#[test]
fn coupled_types_beyond_the_bandwidth_name_the_uav() {
    // Both UAVs sense 2 packets of two types (gamma 0.5). Per type a UAV sends at least its own
    // 2048 bit (a leaf) or receives 2048 and sends 2048 (an aggregator of a leaf): 4096 bit over
    // both types, B*h = 3000 bit. The model's necessary condition (gamma * own = 1024 bit per
    // type) does not see it; each type alone fits (both direct: 2048 bit per UAV).
    let p = fixed(
        &[[100.0, 0.0], [100.0, 10.0]],
        &[],
        &[(0.5, 2.0), (0.5, 2.0)],
        vec![vec![0, 1], vec![0, 1]],
        3000.0,
    );
    assert!(uavflow_model::infeasibility_reason(&p).is_none());
    let s = solve(&p);
    assert_eq!(s.status(), Status::Infeasible);
    let reason = s.reason().unwrap();
    assert!(
        reason.contains("UAV 0") && reason.contains("4096 bit") && reason.contains("3000 bit"),
        "{reason}"
    );
}

#[test]
fn an_empty_battery_is_infeasible_with_the_models_reason() {
    let p = close_pair(0.5, 1, &[None, Some(0.0)], 1e6);
    let s = solve(&p);
    assert_eq!(s.status(), Status::Infeasible);
    assert!(s.reason().unwrap().contains("UAV 1"), "{:?}", s.reason());
}

#[test]
fn sensor_choice_without_eligible_uavs_is_infeasible() {
    let p = Problem::new(
        uavs(&[[100.0, 0.0], [0.0, 100.0]], &[]),
        [0.0, 0.0],
        vec![DataType {
            gamma: 0.7,
            sensing_rate: 5.0,
        }],
        Sensing::Choice(SensorChoice {
            info_gain: vec![1.0, 1.0],
            min_info: 0.0,
            eligible: vec![false; 2],
        }),
        radio(1e6),
    )
    .unwrap();
    let s = solve(&p);
    assert_eq!(s.status(), Status::Infeasible);
    assert!(s.reason().unwrap().starts_with("(c1)"), "{:?}", s.reason());
}

/// Seven UAVs scattered around the base, all sensing one type, and a 4-UAV 3-type instance
/// with a bandwidth that binds.
fn big_instances() -> Vec<Problem> {
    let positions: Vec<[f64; 2]> = (0..7)
        .map(|i| {
            let a = i as f64 * 0.9;
            [150.0 * (1.0 + a.cos()), 120.0 * a.sin() + 30.0 * i as f64]
        })
        .collect();
    let seven = fixed(&positions, &[], &[(0.6, 5.0)], vec![vec![0]; 7], 1e6);
    let multi = fixed(
        &positions[..4],
        &[],
        &[(0.5, 3.0), (0.7, 2.0), (0.9, 4.0)],
        vec![vec![0, 1, 2]; 4],
        20_000.0,
    );
    vec![seven, multi]
}

#[test]
fn a_stop_request_returns_a_valid_bound() {
    for p in big_instances() {
        let optimum = solve(&p).energy_j().unwrap();
        let stop = Arc::new(AtomicBool::new(true));
        let options = SolveOptions::default().with_stop_flag(stop);
        let s = Enumerate::default().solve(&p, &options).unwrap();
        let bound = s.bound_j().unwrap();
        assert!(bound <= optimum * (1.0 + 1e-12), "{bound} > {optimum}");
        match s.status() {
            Status::Feasible => assert!(s.energy_j().unwrap() >= optimum * (1.0 - 1e-12)),
            Status::LimitReached => assert!(s.plan().is_none()),
            Status::Optimal => assert!((s.energy_j().unwrap() - optimum).abs() <= 1e-9 * optimum),
            Status::Infeasible => panic!("a feasible instance was called infeasible"),
        }
    }
}

#[test]
fn stats_count_the_work() {
    let s = solve(&relay_line(20_000.0));
    // Two forests: 0 -> base, 0 -> 1 -> base.
    assert_eq!(s.stats().nodes, 2);
    assert!(s.stats().seconds >= 0.0);
}
