//! The protocols against hand-worked rounds, and every strategy's plan on random problems: either
//! it keeps every constraint of the model, or it is the direct plan with the reason.

use proptest::prelude::*;
use uavflow_model::{baseline_plan, evaluate, Node, Problem, Snapshot};
use uavflow_protocols::leach::{Leach, LeachC};
use uavflow_protocols::mte::cheapest_next_hops;
use uavflow_protocols::topology::{live_direct_plan, live_sensors};
use uavflow_protocols::{pegasis, Ruled, Strategy};
use uavflow_testkit::{arb_problem, Size};

/// UAVs at `(x, 0)` sensing one type, with `batteries` (J) and bandwidth `bandwidth_bps`.
fn line(xs: &[f64], batteries: &[Option<f64>], bandwidth_bps: f64) -> Problem {
    let uavs: Vec<String> = xs
        .iter()
        .zip(batteries)
        .map(|(x, b)| match b {
            Some(b) => format!(r#"{{ "position": [{x}, 0.0], "battery_j": {b} }}"#),
            None => format!(r#"{{ "position": [{x}, 0.0] }}"#),
        })
        .collect();
    let sensors = vec!["[0]"; xs.len()].join(", ");
    Snapshot::parse_problem(&format!(
        r#"{{ "uavs": [{}], "base": [0.0, 0.0],
          "data_types": [ {{ "gamma": 0.7, "sensing_rate": 5.0 }} ],
          "sensors": [{sensors}],
          "radio": {{ "packet_bits": 1024, "bandwidth_bps": {bandwidth_bps}, "interval_s": 1.0,
            "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
            "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
            "path_loss_exponent": 2.0 }} }}"#,
        uavs.join(", ")
    ))
    .unwrap()
}

/// The link of UAV `i` (type 0) in `plan`, if any.
fn link_of(plan: &uavflow_model::Plan, i: usize) -> Option<Node> {
    plan.links.iter().find(|l| l.from == i).map(|l| l.to)
}

#[test]
fn mte_relays_a_far_uav_through_a_near_one_when_the_hop_saves_energy() {
    // UAV 0 at 2000 m, UAV 1 at 1000 m on the same line. Direct from 0: 45e-9 + 1e-10 *
    // 2000^2 = 4.00045e-4 J/bit; via 1: (45e-9 + 1e-4 + 135e-9) + (45e-9 + 1e-4) =
    // 2.00225e-4 J/bit, cheaper. UAV 1 goes straight to the base.
    let p = line(&[2000.0, 1000.0], &[None; 2], 1e9);
    assert_eq!(cheapest_next_hops(&p), vec![Node::Uav(1), Node::Base(0)]);
    // At 30 m and 20 m: direct from 0 costs 45e-9 + 1e-10 * 900 = 1.35e-7 J/bit; via 1:
    // (45e-9 + 1e-8 + 135e-9) + (45e-9 + 4e-8) = 2.75e-7 J/bit, dearer: both go direct.
    let p = line(&[30.0, 20.0], &[None; 2], 1e9);
    assert_eq!(cheapest_next_hops(&p), vec![Node::Base(0), Node::Base(0)]);
    // A UAV without energy left relays nothing: UAV 0 goes direct.
    let p = line(&[2000.0, 1000.0], &[None, Some(0.0)], 1e9);
    assert_eq!(cheapest_next_hops(&p), vec![Node::Base(0), Node::Base(0)]);
}

#[test]
fn pegasis_chains_from_the_farthest_uav_and_passes_data_to_the_leader() {
    // UAVs at x = 100, 300, 200: the farthest is UAV 1 (300 m); nearest to it UAV 2 (100 m
    // away), then UAV 0: the chain is 1, 2, 0. Round 1's leader is the chain's second UAV, 2:
    // UAV 1 sends to 2, UAV 0 sends to 2, UAV 2 fuses the three streams and sends to the base.
    let p = line(&[100.0, 300.0, 200.0], &[None; 3], 1e9);
    assert_eq!(pegasis::chain(&p), vec![1, 2, 0]);
    let mut ruled = Ruled::new(Strategy::Pegasis, 0).unwrap();
    let r = ruled.plan(1, &p);
    assert!(r.fallback.is_none());
    assert_eq!(link_of(&r.plan, 1), Some(Node::Uav(2)));
    assert_eq!(link_of(&r.plan, 0), Some(Node::Uav(2)));
    assert_eq!(link_of(&r.plan, 2), Some(Node::Base(0)));
    assert_eq!(r.plan.aggregators, vec![vec![], vec![], vec![0]]);
    // Round 3 wraps around to the chain's first UAV, 1: 0 -> 2 -> 1 -> base.
    let r = ruled.plan(3, &p);
    assert_eq!(link_of(&r.plan, 0), Some(Node::Uav(2)));
    assert_eq!(link_of(&r.plan, 2), Some(Node::Uav(1)));
    assert_eq!(link_of(&r.plan, 1), Some(Node::Base(0)));
}

#[test]
fn leach_makes_every_uav_head_exactly_once_in_every_period_of_1_over_p_rounds() {
    // With p = 1/3, T(n) = (1/3) / (1 - (r mod 3) / 3) reaches 1 in the third round of each
    // period, so every UAV still in G heads then: each UAV heads exactly once per period.
    let p = line(&[100.0, 200.0, 300.0], &[None; 3], 1e9);
    for seed in 0..20 {
        let mut leach = Leach::new(Some(1.0 / 3.0), seed).unwrap();
        let mut count = [0usize; 3];
        for round in 0..30 {
            for h in leach.heads(round, &p) {
                count[h] += 1;
            }
            if round % 3 == 2 {
                assert_eq!(count, [1, 1, 1], "seed {seed}, period ending at {round}");
                count = [0; 3];
            }
        }
    }
}

#[test]
fn leach_c_heads_only_among_uavs_with_the_average_energy_and_picks_the_cheapest() {
    // Energies 1, 5, 5, 9 J: the average is 5 J, so UAV 0 cannot head. p = 1/4: one head.
    // UAVs at 1000, 1010, 2000 and 990 m. Head 3 (990 m): members' d^2 = 10^2 + 20^2 +
    // 1010^2 = 1020600, the head's 990^2 = 980100. Head 1 (1010 m): 10^2 + 20^2 + 990^2 =
    // 980600 and 1010^2 = 1020100. Members send 5120 bit each, the head 0.7 * 4 * 5120 =
    // 14336 bit; so head 3 saves 40000 * (14336 - 5120) * 1e-10 J of amplifier energy over
    // head 1, and head 2 (2000 m) is far worse than both.
    let p = line(
        &[1000.0, 1010.0, 2000.0, 990.0],
        &[Some(1.0), Some(5.0), Some(5.0), Some(9.0)],
        1e9,
    );
    let leach_c = LeachC::new(Some(0.25)).unwrap();
    assert_eq!(leach_c.heads(&p), vec![3]);
}

#[test]
fn a_plan_that_breaks_the_bandwidth_falls_back_to_direct_with_the_reason() {
    // Two UAVs, B h = 7000 bit: each can send its own 5120 bit, but a head that also receives
    // the other's 5120 bit carries 10240 + its fused output > 7000 bit: (bw) breaks.
    let p = line(&[100.0, 200.0], &[None, None], 7000.0);
    let mut ruled = Ruled::with_head_probability(Strategy::LeachC, 0, Some(0.5)).unwrap();
    let r = ruled.plan(0, &p);
    let why = r.fallback.expect("the head breaks (bw)");
    assert!(why.contains("(bw)") && why.contains("leach-c"), "{why}");
    assert_eq!(r.plan, baseline_plan(&p));
    assert!(evaluate(&p, &r.plan).is_feasible());
}

#[test]
fn a_uav_without_energy_left_neither_senses_nor_relays() {
    // UAV 1 (1000 m) has 0 J, and the mission has taken its sensing away: MTE would relay UAV 0
    // (2000 m) through it, but it is out, so UAV 0 goes direct.
    let p = Snapshot::parse_problem(
        r#"{ "uavs": [ { "position": [2000.0, 0.0] },
                       { "position": [1000.0, 0.0], "battery_j": 0.0 } ],
          "base": [0.0, 0.0],
          "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
          "sensors": [ [0], [] ],
          "radio": { "packet_bits": 1024, "bandwidth_bps": 1e9, "interval_s": 1.0,
            "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
            "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
            "path_loss_exponent": 2.0 } }"#,
    )
    .unwrap();
    let mut ruled = Ruled::new(Strategy::Mte, 0).unwrap();
    let r = ruled.plan(0, &p);
    assert!(r.fallback.is_none(), "{:?}", r.fallback);
    assert_eq!(r.plan.sensors, vec![vec![0], vec![]]);
    assert_eq!(link_of(&r.plan, 0), Some(Node::Base(0)));
    assert_eq!(link_of(&r.plan, 1), None);
}

#[test]
fn the_optimiser_is_not_a_protocol_and_p_is_checked() {
    assert!(Ruled::new(Strategy::Optimal, 0).is_err());
    for bad in [0.0, -0.1, 1.5, f64::NAN] {
        let e = Ruled::with_head_probability(Strategy::Leach, 0, Some(bad)).unwrap_err();
        assert!(e.to_string().contains("(0, 1]"), "{e}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn every_strategy_keeps_the_model_or_falls_back_to_direct(
        problem in arb_problem(Size { max_uavs: 6, max_types: 3 }),
        seed in 0u64..1000,
        round in 0usize..12,
    ) {
        for strategy in Strategy::ALL.into_iter().filter(|s| !s.is_optimal()) {
            let mut ruled = Ruled::new(strategy, seed).unwrap();
            let r = ruled.plan(round, &problem);
            prop_assert_eq!(&r.plan.sensors, &live_sensors(&problem));
            match r.fallback {
                None => prop_assert!(
                    evaluate(&problem, &r.plan).is_feasible(),
                    "{} plan breaks the model without a fallback", strategy
                ),
                Some(_) => prop_assert_eq!(&r.plan, &live_direct_plan(&problem)),
            }
        }
    }
}
