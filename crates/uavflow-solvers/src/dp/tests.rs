//! Unit tests of the dp backend on instances whose optimum is worked out by hand below, and on
//! a few whose reference is the enumerate backend (an independent method).
//!
//! Constants: the paper's tracking radio (L = 1024 bit, eps_s = 50, eps_p = 10, eps_r = 135,
//! eps_t = 45 nJ/bit, eps_rf = 0.1 nJ/bit/m^2, beta = 2). A link over d metres costs
//! 45 + 0.1 d^2 nJ/bit: 1045 over 100 m, 2295 over 150 m, 4045 over 200 m, 9045 over 300 m.
//! Every sensor senses 4 packets (4096 bit) per interval.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use uavflow_model::{evaluate, DataType, Node, Problem, Radio, Sensing, SensorChoice, Uav};

use super::*;
use crate::costs::NO_LINK;
use crate::enumerate::Enumerate;
use crate::test_support::{assert_optimal, parent};
use crate::Status;

/// 4096 bit times `nj` nanojoules per bit, in J.
fn packets4(nj: f64) -> f64 {
    4096.0 * nj * 1e-9
}

fn problem(
    positions: &[[f64; 2]],
    gammas: &[f64],
    sensing: Sensing,
    bandwidth_bps: f64,
    battery_j: Option<f64>,
) -> Problem {
    let uavs = positions
        .iter()
        .map(|&position| Uav {
            position,
            battery_j,
            energy_weight: 1.0,
        })
        .collect();
    let types = gammas
        .iter()
        .map(|&gamma| DataType {
            gamma,
            sensing_rate: 4.0,
        })
        .collect();
    let radio = Radio {
        bandwidth_bps,
        ..Radio::PAPER_TRACKING
    };
    Problem::new(uavs, [0.0, 0.0], types, sensing, radio).unwrap()
}

fn solve(p: &Problem) -> Solution {
    Dp::default().solve(p, &SolveOptions::default()).unwrap()
}

/// Two sensors on a line at 100 and 200 m from the base, gamma 0.5, loose bandwidth.
fn two_on_a_line() -> Problem {
    problem(
        &[[100.0, 0.0], [200.0, 0.0]],
        &[0.5],
        Sensing::Fixed(vec![vec![0], vec![0]]),
        1e6,
        None,
    )
}

#[test]
fn two_sensors_aggregate_at_the_nearer() {
    // 0 at 100 m, 1 at 200 m on a line, both sense, gamma 0.5. Direct: 4096 (50 + 1045) +
    // 4096 (50 + 4045) nJ = 21.258 mJ. 1 -> 0 -> base: UAV 1 4096 (50 + 1045); UAV 0 senses
    // 4096 * 50, receives 4096 * 135, processes 8192 * 10, sends 0.5 * 8 packets over 100 m:
    // 4096 * 1045. Total 9.60512 mJ. 0 -> 1 -> base costs 21.893 mJ.
    let p = two_on_a_line();
    let s = solve(&p);
    let expected = packets4(50.0 + 1045.0)
        + packets4(50.0)
        + packets4(135.0)
        + 2.0 * packets4(10.0)
        + packets4(1045.0);
    assert!((expected - 9.60512e-3).abs() < 1e-12);
    assert_optimal(&s, expected);
    assert_eq!(parent(&s, 1, 0), Some(Node::Uav(0)));
    assert_eq!(parent(&s, 0, 0), Some(Node::Base(0)));
}

/// Sensor 0 at 300 m, non-sensor 1 halfway, non-sensor 2 far off the path.
fn relay_problem(bandwidth_bps: f64, types: usize) -> Problem {
    problem(
        &[[300.0, 0.0], [150.0, 0.0], [0.0, 3000.0]],
        &vec![1.0; types],
        Sensing::Fixed(vec![(0..types).collect(), vec![], vec![]]),
        bandwidth_bps,
        None,
    )
}

/// Energy of one stream relayed 0 -> 1 -> base: UAV 0 senses and sends 150 m, UAV 1 receives
/// and sends 150 m: 4096 (50 + 2295) + 4096 (135 + 2295) nJ = 19.5584 mJ.
fn relayed() -> f64 {
    packets4(50.0 + 2295.0) + packets4(135.0 + 2295.0)
}

/// One stream sent straight from 300 m: 4096 (50 + 9045) nJ = 37.25312 mJ.
fn direct() -> f64 {
    packets4(50.0 + 9045.0)
}

#[test]
fn a_non_sensor_relays() {
    let s = solve(&relay_problem(1e6, 1));
    assert_optimal(&s, relayed());
    assert_eq!(parent(&s, 0, 0), Some(Node::Uav(1)));
    assert_eq!(parent(&s, 1, 0), Some(Node::Base(0)));
    assert_eq!(parent(&s, 2, 0), None);
}

#[test]
fn bandwidth_forbids_the_relay() {
    // The relay would send and receive 8 packets = 8192 bit; B*h = 8000 bit.
    let s = solve(&relay_problem(8000.0, 1));
    assert_optimal(&s, direct());
    assert_eq!(parent(&s, 0, 0), Some(Node::Base(0)));
}

#[test]
fn two_types_share_the_relay_bandwidth() {
    // B*h = 12288 bit: UAV 0 sends its two streams (8192 bit), the relay can carry one stream
    // (8192 bit) but not two (16384 bit): one type is relayed, the other goes straight.
    let s = solve(&relay_problem(12288.0, 2));
    assert_optimal(&s, relayed() + direct());
    assert_eq!(relayed_types(&s), 1);
    // With room for both, both are relayed.
    assert_optimal(&solve(&relay_problem(1e6, 2)), 2.0 * relayed());
}

/// `relay_problem(channel_bits, 2)` on one channel shared by the fleet: every bit sent by any
/// UAV in either type counts against B*h = `channel_bits`; the relay (UAV 1) holds
/// `relay_battery_j`.
fn shared_relay_problem(channel_bits: f64, relay_battery_j: Option<f64>) -> Problem {
    let uavs = [[300.0, 0.0], [150.0, 0.0], [0.0, 3000.0]]
        .iter()
        .enumerate()
        .map(|(i, &position)| Uav {
            position,
            battery_j: if i == 1 { relay_battery_j } else { None },
            energy_weight: 1.0,
        })
        .collect();
    let types = vec![
        DataType {
            gamma: 1.0,
            sensing_rate: 4.0,
        };
        2
    ];
    let radio = Radio {
        bandwidth_bps: channel_bits,
        bandwidth_scope: uavflow_model::BandwidthScope::Shared,
        ..Radio::PAPER_TRACKING
    };
    let sensing = Sensing::Fixed(vec![vec![0, 1], vec![], vec![]]);
    Problem::new(uavs, [0.0, 0.0], types, sensing, radio).unwrap()
}

#[test]
fn the_shared_channel_is_split_between_two_types() {
    // Each type's stream sends 8192 bit relayed (4096 by UAV 0, 4096 by UAV 1) or 4096 bit
    // straight. Both relayed: 16384 bit; one relayed, one straight: 12288; both straight: 8192.
    // Per B h, the types relayed (none: no plan).
    let cases = [
        (16384.0, Some(2)),
        (16383.0, Some(1)),
        (12288.0, Some(1)),
        (12287.0, Some(0)),
        (8192.0, Some(0)),
        (8191.0, None),
    ];
    for (bits, relays) in cases {
        let s = solve(&shared_relay_problem(bits, None));
        match relays {
            Some(k) => {
                assert_optimal(&s, k as f64 * relayed() + (2 - k) as f64 * direct());
                assert_eq!(relayed_types(&s), k, "B h = {bits} bit");
            }
            None => assert_eq!(s.status(), Status::Infeasible, "B h = {bits} bit"),
        }
    }
}

/// The types whose stream UAV 0 sends through the relay (UAV 1) in `s`.
fn relayed_types(s: &Solution) -> usize {
    (0..2)
        .filter(|&z| parent(s, 0, z) == Some(Node::Uav(1)))
        .count()
}

#[test]
fn the_relays_battery_and_the_shared_channel_together() {
    // Relaying one stream costs UAV 1 4096 (135 + 2295) nJ = 9.95328 mJ, two 19.90656 mJ. With
    // 15 mJ it relays one type only, though the channel (16384 bit) would carry both relayed:
    // the types' split of the channel breaks the battery, and the search finds one relayed,
    // one straight.
    assert!((packets4(135.0 + 2295.0) - 9.95328e-3).abs() < 1e-12);
    let s = solve(&shared_relay_problem(16384.0, Some(15e-3)));
    assert_optimal(&s, relayed() + direct());
    assert_eq!(relayed_types(&s), 1);
    // Below one relay's energy, no relay at all.
    let s = solve(&shared_relay_problem(16384.0, Some(9.9e-3)));
    assert_optimal(&s, 2.0 * direct());
}

#[test]
fn sensor_choice_picks_the_cheapest_admissible_set() {
    // Gains 1 (UAV 0 at 100 m) and 2 (UAV 1 at 200 m), min_info 1.5: UAV 1 must sense. Alone,
    // relayed by UAV 0: 4096 (50 + 1045) + 4096 (135 + 1045) nJ = 9.3184 mJ, cheaper than both
    // sensing (9.60512 mJ, above) or UAV 1 straight to the base (16.77 mJ).
    let choice = SensorChoice {
        info_gain: vec![1.0, 2.0],
        min_info: 1.5,
        eligible: vec![true, true],
    };
    let p = problem(
        &[[100.0, 0.0], [200.0, 0.0]],
        &[0.5],
        Sensing::Choice(choice),
        1e6,
        None,
    );
    let s = solve(&p);
    assert_optimal(&s, packets4(50.0 + 1045.0) + packets4(135.0 + 1045.0));
    assert_eq!(s.plan().unwrap().plan().sensors, vec![vec![], vec![0]]);
}

#[test]
fn an_empty_battery_is_infeasible_with_a_reason() {
    let p = problem(
        &[[100.0, 0.0]],
        &[0.5],
        Sensing::Fixed(vec![vec![0]]),
        1e6,
        Some(1e-6),
    );
    let s = solve(&p);
    assert_eq!(s.status(), Status::Infeasible);
    assert!(s.reason().is_some_and(|r| !r.is_empty()));
}

#[test]
fn a_relay_wanted_twice_is_tracked_and_used_once() {
    // Two sensors 20 m apart at 300 m, one relay halfway with room for one stream only
    // (B*h = 10240 bit, a relayed stream is 8192 bit, two are 16384): the relaxation first
    // uses the relay for both; tracking it makes the answer a forest. The reference is the
    // enumerate backend.
    let p = problem(
        &[[300.0, 10.0], [300.0, -10.0], [150.0, 0.0]],
        &[1.0],
        Sensing::Fixed(vec![vec![0], vec![0], vec![]]),
        10240.0,
        None,
    );
    let s = solve(&p);
    let r = Enumerate::default()
        .solve(&p, &SolveOptions::default())
        .unwrap();
    assert_optimal(&s, r.energy_j().unwrap());
    assert!(evaluate(&p, s.plan().unwrap().plan()).is_feasible());
}

#[test]
fn a_stop_request_ends_a_large_search_with_a_valid_answer() {
    // 20 UAVs, 16 of them sensing both types: far beyond an instant answer.
    let n = 20;
    let positions: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            [
                100.0 + 37.0 * (i * 7 % 20) as f64,
                100.0 + 41.0 * (i * 11 % 20) as f64,
            ]
        })
        .collect();
    let p = problem(
        &positions,
        &[0.5, 0.7],
        Sensing::Fixed(
            (0..n)
                .map(|i| if i < 16 { vec![0, 1] } else { vec![] })
                .collect(),
        ),
        1e6,
        None,
    );
    let options = SolveOptions::default().with_stop_flag(Arc::new(AtomicBool::new(true)));
    let s = Dp::default().solve(&p, &options).unwrap();
    assert_ne!(s.status(), Status::Infeasible);
    if let (Some(e), Some(b)) = (s.energy_j(), s.bound_j()) {
        assert!(b <= e);
    }
}

#[test]
fn too_many_sensors_are_refused_before_any_work() {
    let n = MAX_TRACKED + 1;
    let positions: Vec<[f64; 2]> = (0..n).map(|i| [100.0 + i as f64, 50.0]).collect();
    let p = problem(
        &positions,
        &[0.5],
        Sensing::Fixed(vec![vec![0]; n]),
        1e6,
        None,
    );
    let err = Dp::default()
        .solve(&p, &SolveOptions::default())
        .unwrap_err();
    assert!(matches!(err, SolveError::TooLarge { .. }), "{err}");
    assert!(err.to_string().contains("at most"), "{err}");
}

#[test]
fn a_floor_forces_the_sensor_to_receive() {
    // The instance of `two_sensors_aggregate_at_the_nearer`: the optimum 1 -> 0 -> base
    // (9.60512 mJ) leaves UAV 1 a leaf with a load of 4096 bit. A floor of 4096 bit at UAV 1
    // (its load must exceed it) forces 0 -> 1 -> base: UAV 0 senses and sends over 100 m,
    // 4096 (50 + 1045); UAV 1 senses, receives, processes 8 packets and sends 4 over 200 m,
    // 4096 (50 + 135 + 20 + 4045); total 4096 * 5345 nJ = 21.89312 mJ.
    let p = two_on_a_line();
    let costs = Costs::new(&p);
    let mut solver = TypeSolver::new(&costs, TypeData::new(2, 0b11, 4.0, 0.5));
    let options = SolveOptions::default();
    let mut budget = Budget::new(&options, std::time::Instant::now());
    let (load, energy) = (vec![1e6; 2], vec![f64::INFINITY; 2]);
    let (weight, price) = (vec![1.0; 2], vec![0.0; 2]);
    let mut solve_above = |floor: &[f64]| {
        let caps = Caps {
            load_bits: &load,
            load_floor_bits: floor,
            energy_j: &energy,
            energy_weight: &weight,
            load_price: &price,
            sent_bits: &[f64::INFINITY; 2],
            sent_price: &[0.0; 2],
            sent_total_bits: f64::INFINITY,
        };
        match solver.solve(&costs, caps, f64::INFINITY, &mut budget) {
            single::TypeOutcome::Solved(sol) => sol,
            other => panic!("expected a forest, got {other:?}"),
        }
    };
    let free = solve_above(&[f64::NEG_INFINITY; 2]);
    assert!(
        (free.energy_j - 9.60512e-3).abs() < 1e-12,
        "{}",
        free.energy_j
    );
    let forced = solve_above(&[f64::NEG_INFINITY, 4096.0]);
    assert!((packets4(5345.0) - 21.89312e-3).abs() < 1e-12);
    assert!(
        (forced.energy_j - 21.89312e-3).abs() < 1e-12,
        "{}",
        forced.energy_j
    );
    assert!(forced.load_bits[1] > 4096.0);
    // UAV 0's parent is UAV 1 and UAV 1's the base (parent codes: UAV index, n = the base).
    assert_eq!(forced.parent, vec![1, 2]);
}

/// The one type of `relay_problem(1e6, 1)` solved with a price of `sent_price` J per sent bit
/// on every UAV and a cap of `sent_total_bits` on the total sent, no other limit binding.
fn solve_relay(sent_price: f64, sent_total_bits: f64) -> single::TypeOutcome {
    let p = relay_problem(1e6, 1);
    let costs = Costs::new(&p);
    let mut solver = TypeSolver::new(&costs, TypeData::new(3, 0b001, 4.0, 1.0));
    let options = SolveOptions::default();
    let mut budget = Budget::new(&options, std::time::Instant::now());
    let (load, energy) = (vec![1e6; 3], vec![f64::INFINITY; 3]);
    let (weight, price, floor) = (vec![1.0; 3], vec![0.0; 3], vec![f64::NEG_INFINITY; 3]);
    let (sent_cap, sent_price) = (vec![f64::INFINITY; 3], vec![sent_price; 3]);
    let caps = Caps {
        load_bits: &load,
        load_floor_bits: &floor,
        energy_j: &energy,
        energy_weight: &weight,
        load_price: &price,
        sent_bits: &sent_cap,
        sent_price: &sent_price,
        sent_total_bits,
    };
    solver.solve(&costs, caps, f64::INFINITY, &mut budget)
}

#[test]
fn a_price_on_sent_bits_turns_the_relay_into_a_direct_link() {
    // relay_problem: relayed, 19.5584 mJ with 8192 bit sent (4096 by each of UAVs 0 and 1);
    // direct, 37.25312 mJ with 4096 bit sent. At a price of lambda J per sent bit the relay
    // is worth 4096 (4775 nJ + 2 lambda), the direct link 4096 (9095 nJ + lambda): they tie
    // at lambda = 4320 nJ/bit. At 4000 nJ/bit the relay's value is 4096 * 12775 nJ, at
    // 5000 nJ/bit the direct link's is 4096 * 14095 nJ.
    let solve_at = |lambda: f64| match solve_relay(lambda, f64::INFINITY) {
        single::TypeOutcome::Solved(sol) => sol,
        other => panic!("expected a forest, got {other:?}"),
    };
    let low = solve_at(4000e-9);
    assert_eq!(low.parent, vec![1, 3, NO_LINK]);
    assert!((low.energy_j - relayed()).abs() < 1e-12, "{}", low.energy_j);
    assert!(
        (low.value - packets4(12775.0)).abs() < 1e-12,
        "{}",
        low.value
    );
    let high = solve_at(5000e-9);
    assert_eq!(high.parent, vec![3, NO_LINK, NO_LINK]);
    assert!(
        (high.energy_j - direct()).abs() < 1e-12,
        "{}",
        high.energy_j
    );
    assert!(
        (high.value - packets4(14095.0)).abs() < 1e-12,
        "{}",
        high.value
    );
}

#[test]
fn a_cap_on_the_total_sent_bits_turns_the_relay_into_a_direct_link() {
    // relay_problem: relayed, 19.5584 mJ with 8192 bit sent (4096 by each of UAVs 0 and 1);
    // direct, 37.25312 mJ with 4096 bit sent. Within a total of 8192 bit the relay fits; one
    // bit less leaves the direct link only; below 4096 bit nothing fits.
    let solve_within = |total: f64| solve_relay(0.0, total);
    let single::TypeOutcome::Solved(relay) = solve_within(8192.0) else {
        panic!("the relay fits 8192 bit");
    };
    assert_eq!(relay.parent, vec![1, 3, NO_LINK]);
    assert!(
        (relay.energy_j - relayed()).abs() < 1e-12,
        "{}",
        relay.energy_j
    );
    let single::TypeOutcome::Solved(alone) = solve_within(8191.0) else {
        panic!("the direct link fits 8191 bit");
    };
    assert_eq!(alone.parent, vec![3, NO_LINK, NO_LINK]);
    assert!(
        (alone.energy_j - direct()).abs() < 1e-12,
        "{}",
        alone.energy_j
    );
    assert!(matches!(
        solve_within(4095.0),
        single::TypeOutcome::NoneBelow
    ));
}

#[test]
fn probing_thresholds_from_below_finds_the_same_optimum() {
    // The instance of `two_sensors_aggregate_at_the_nearer`, optimum 9.60512 mJ (worked out
    // there). Probes from 9.0 mJ by a factor 1.03 fail at 9.0, 9.27 and 9.548 mJ and find the
    // optimum under 9.835 mJ; below a threshold of 9.5 mJ there is none.
    let p = two_on_a_line();
    let costs = Costs::new(&p);
    let mut solver = TypeSolver::new(&costs, TypeData::new(2, 0b11, 4.0, 0.5));
    let options = SolveOptions::default();
    let mut budget = Budget::new(&options, std::time::Instant::now());
    let (load, energy) = (vec![1e6; 2], vec![f64::INFINITY; 2]);
    let (weight, price, floor) = (vec![1.0; 2], vec![0.0; 2], vec![f64::NEG_INFINITY; 2]);
    let caps = Caps {
        load_bits: &load,
        load_floor_bits: &floor,
        energy_j: &energy,
        energy_weight: &weight,
        load_price: &price,
        sent_bits: &[f64::INFINITY; 2],
        sent_price: &[0.0; 2],
        sent_total_bits: f64::INFINITY,
    };
    for (threshold, start) in [(20e-3, 9.0e-3), (20e-3, 1e-3), (f64::INFINITY, 9.0e-3)] {
        match solver.solve_probing(&costs, caps, threshold, Some(start), &mut budget) {
            single::TypeOutcome::Solved(sol) => {
                assert!(
                    (sol.energy_j - 9.60512e-3).abs() < 1e-12,
                    "{}",
                    sol.energy_j
                );
                assert_eq!(sol.parent, vec![2, 0]);
            }
            other => panic!("expected the optimum, got {other:?}"),
        }
    }
    let below = solver.solve_probing(&costs, caps, 9.5e-3, Some(5e-3), &mut budget);
    assert!(matches!(below, single::TypeOutcome::NoneBelow), "{below:?}");
}
