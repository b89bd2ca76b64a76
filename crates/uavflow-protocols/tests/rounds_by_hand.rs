//! One round of every protocol worked by hand on four UAVs: who heads, who sends where, and
//! the energy of the round, each asserted against the model's checker (`evaluate`) of the
//! protocol's plan.
//!
//! The example: UAVs 0-3 at x = 500, 1000, 1500, 2000 m on the x axis, the base at the origin,
//! remaining batteries 1, 5, 5, 9 J; every UAV senses the one data type (gamma = 0.7,
//! lambda_bar = 5 packets of L = 1024 bit: S = 5120 bit per stream); B h = 1 Gbit (never
//! binding). Constants: eps_s = 50, eps_p = 10, eps_r = 135, eps_t = 45 nJ/bit, eps_rf = 0.1
//! nJ/bit/m^2, beta = 2.
//!
//! Energies of UAV i (model.md): sensing eps_s S = 0.256 mJ; an aggregator (own stream plus at
//! least one received) processes everything entering it, eps_p (S + R_i), receives eps_r R_i and
//! sends gamma (S + R_i); any UAV sends T_i bit at (eps_t + eps_rf d^2) per bit. Per-bit
//! transmit costs by distance: 500 m: 45e-9 + 1e-10 * 250000 = 2.5045e-5 J/bit; 1000 m:
//! 1.00045e-4; 1500 m: 2.25045e-4; 2000 m: 4.00045e-4.
//!
//! Two recurring UAVs: a leaf 500 m from where it sends spends 0.256e-3 + 5120 * 2.5045e-5 =
//! 0.1284864 J; an aggregator of two streams (R = 5120) sending 0.7 * 10240 = 7168 bit over
//! 500 m spends 0.256e-3 + 1.024e-4 + 6.912e-4 + 7168 * 2.5045e-5 = 0.18057216 J.

use uavflow_model::{evaluate, Node, Plan, Problem, Snapshot};
use uavflow_protocols::{Ruled, Strategy};

/// The four-UAV example of this file (`four_in_a_line.json`).
fn example() -> Problem {
    Snapshot::parse_problem(include_str!("four_in_a_line.json")).unwrap()
}

/// Round `round` of `strategy` (head probability `p`, LEACH's draws from `seed`): the plan,
/// which must keep every constraint (no fallback).
fn round(strategy: Strategy, seed: u64, p: Option<f64>, round: usize) -> Plan {
    let mut ruled = Ruled::with_head_probability(strategy, seed, p).unwrap();
    let r = ruled.plan(round, &example());
    assert!(r.fallback.is_none(), "{strategy}: {:?}", r.fallback);
    r.plan
}

/// Asserts that `plan` sends exactly along `next` (UAV i's receiver, with `bits[i]` bit), that
/// `aggregators` aggregate, and that the checker gives `energies_j` per UAV.
fn assert_round(
    plan: &Plan,
    next: [Node; 4],
    bits: [f64; 4],
    aggregators: &[usize],
    energies_j: [f64; 4],
) {
    let packet_bits = 1024.0;
    let mut links: Vec<(usize, Node, f64)> = plan
        .links
        .iter()
        .map(|l| {
            assert_eq!(l.data_type, 0);
            (l.from, l.to, l.packets * packet_bits)
        })
        .collect();
    links.sort_by_key(|l| l.0);
    assert_eq!(links.len(), 4, "{links:?}");
    for (i, (from, to, sent)) in links.into_iter().enumerate() {
        assert_eq!((from, to), (i, next[i]), "UAV {i}");
        assert!(
            (sent - bits[i]).abs() <= 1e-9 * bits[i],
            "UAV {i}: {sent} bit"
        );
    }
    for i in 0..4 {
        let aggregates = !plan.aggregators[i].is_empty();
        assert_eq!(aggregates, aggregators.contains(&i), "aggregator UAV {i}");
    }
    let e = evaluate(&example(), plan);
    assert!(e.is_feasible(), "{:?}", e.violations);
    for (i, want) in energies_j.iter().enumerate() {
        let got = e.uavs[i].energy_j;
        assert!(
            (got - want).abs() <= 1e-12 * want,
            "UAV {i}: {got} J, not {want} J"
        );
    }
    let total: f64 = energies_j.iter().sum();
    assert!((e.energy_j - total).abs() <= 1e-12 * total);
}

#[test]
fn direct_every_uav_sends_its_own_stream_to_the_base() {
    // E_i = 0.256e-3 + 5120 (45e-9 + 1e-10 d_i^2): 0.1284864, 0.5124864, 1.1524864 and
    // 2.0484864 J; the round: 3.8419456 J.
    let plan = round(Strategy::Direct, 0, None, 0);
    assert_round(
        &plan,
        [Node::Base(0); 4],
        [5120.0; 4],
        &[],
        [0.1284864, 0.5124864, 1.1524864, 2.0484864],
    );
}

#[test]
fn mte_chains_every_uav_through_its_inner_neighbour() {
    // Per-bit hop costs in units of 1e-10 J/bit: eps_t = 450, eps_r = 1350, eps_rf d^2 = d^2.
    // Dijkstra from the base: UAV 0 direct 250450 (final). UAV 1: direct 1000450, via 0: 450 +
    // 250000 + 1350 + 250450 = 502250 (final). UAV 2: via 0 1252250, via 1 450 + 250000 + 1350
    // + 502250 = 754050 (final). UAV 3: via 2 1005850, below direct 4000450, via 0 and via 1.
    // So 3 -> 2 -> 1 -> 0 -> base, every inner UAV aggregating what it receives with its own:
    // UAV 3 sends 5120 bit; UAV 2 0.7 * 10240 = 7168; UAV 1 0.7 * (5120 + 7168) = 8601.6;
    // UAV 0 0.7 * (5120 + 8601.6) = 9605.12 bit, every hop 500 m.
    // UAV 3: a leaf, 0.1284864 J. UAV 2: 0.18057216 J (two streams, 7168 bit out).
    // UAV 1: 0.256e-3 + 1e-8 * 12288 + 1.35e-7 * 7168 + 8601.6 * 2.5045e-5 = 0.256e-3 +
    // 0.12288e-3 + 0.96768e-3 + 0.215427072 = 0.216773632 J.
    // UAV 0: 0.256e-3 + 1e-8 * 13721.6 + 1.35e-7 * 8601.6 + 9605.12 * 2.5045e-5 = 0.256e-3 +
    // 0.137216e-3 + 1.161216e-3 + 0.2405602304 = 0.2421146624 J.
    // The round: 0.7679468544 J, a fifth of direct's 3.8419456 J.
    let plan = round(Strategy::Mte, 0, None, 0);
    assert_round(
        &plan,
        [Node::Base(0), Node::Uav(0), Node::Uav(1), Node::Uav(2)],
        [9605.12, 8601.6, 7168.0, 5120.0],
        &[0, 1, 2],
        [0.2421146624, 0.216773632, 0.18057216, 0.1284864],
    );
}

#[test]
fn leach_heads_are_the_uavs_whose_draw_is_below_the_threshold() {
    // p = 1/4, round 0: T = 0.25 / (1 - 0.25 * 0) = 0.25. With seed 10 the draws (SplitMix64's
    // finaliser on seed ^ r * 0x9E3779B97F4A7C15 ^ i * 0xD1B54A32D192ED03, worked with Python's
    // integers) are 0.0288, 0.3390, 0.4841, 0.2032 for UAVs 0-3: heads 0 and 3.
    // UAV 1 joins the nearer head, 0 (500 m against 1000 m); UAV 2 joins 3 (500 m against
    // 1000 m). Each head aggregates two streams into 7168 bit for the base.
    // UAVs 1 and 2: leaves 500 m from their heads, 0.1284864 J each. UAV 0 (500 m from the
    // base): 0.18057216 J. UAV 3 (2000 m): 0.256e-3 + 1.024e-4 + 6.912e-4 + 7168 * 4.00045e-4
    // = 2.86857216 J. The round: 3.30611712 J.
    let plan = round(Strategy::Leach, 10, Some(0.25), 0);
    assert_round(
        &plan,
        [Node::Base(0), Node::Uav(0), Node::Uav(3), Node::Base(0)],
        [7168.0, 5120.0, 5120.0, 7168.0],
        &[0, 3],
        [0.18057216, 0.1284864, 0.1284864, 2.86857216],
    );
}

#[test]
fn leach_c_heads_with_the_least_transmit_energy_among_the_uavs_at_the_average_energy() {
    // Batteries 1, 5, 5, 9 J: the average is 5 J, so UAV 0 cannot head; p = 1/4 of 4 UAVs: one
    // head. Every member sends 5120 bit to the head, the head 0.7 * 4 * 5120 = 14336 bit to
    // the base. Transmit energy E^t of each candidate head:
    // head 1: 5120 * (3 * 45e-9 + 1e-10 * (500^2 + 500^2 + 1000^2)) + 14336 * 1.00045e-4
    //   = 0.7686912 + 1.43424512 = 2.20293632 J;
    // head 2: 0.7686912 (members at 1000, 500, 500 m) + 14336 * 2.25045e-4 = 3.99493632 J;
    // head 3: 5120 * (135e-9 + 1e-10 * 3.5e6) + 14336 * 4.00045e-4 = 7.52773632 J.
    // Head 1. UAVs 0 and 2 are leaves 500 m from it: 0.1284864 J each; UAV 3 sends over 1000
    // m: 0.256e-3 + 5120 * 1.00045e-4 = 0.5124864 J. UAV 1: 0.256e-3 + 1e-8 * 20480 +
    // 1.35e-7 * 15360 + 14336 * 1.00045e-4 = 0.256e-3 + 0.2048e-3 + 2.0736e-3 + 1.43424512 =
    // 1.43677952 J. The round: 2.20623872 J.
    let plan = round(Strategy::LeachC, 0, Some(0.25), 0);
    assert_round(
        &plan,
        [Node::Uav(1), Node::Base(0), Node::Uav(1), Node::Uav(1)],
        [5120.0, 14336.0, 5120.0, 5120.0],
        &[1],
        [0.1284864, 1.43677952, 0.1284864, 0.5124864],
    );
}

#[test]
fn pegasis_passes_data_along_the_greedy_chain_to_the_rounds_leader() {
    // The chain starts at the UAV farthest from the base, 3, and appends the nearest remaining
    // UAV each time: 2, then 1, then 0: [3, 2, 1, 0]. Round 1's leader is the chain's UAV at
    // position 1 mod 4 = 1, UAV 2: UAV 3 (before it) sends to its successor 2; UAVs 1 and 0
    // (after it) send to their predecessors, 1 -> 2 and 0 -> 1; UAV 2 sends to the base.
    // UAV 0 and UAV 3: leaves 500 m from their receivers, 0.1284864 J each. UAV 1 fuses UAV 0's
    // stream with its own: 0.18057216 J (7168 bit to UAV 2). UAV 2 receives 7168 + 5120 =
    // 12288 bit and sends 0.7 * (5120 + 12288) = 12185.6 bit over 1500 m: 0.256e-3 + 1e-8 *
    // 17408 + 1.35e-7 * 12288 + 12185.6 * 2.25045e-4 = 0.256e-3 + 0.17408e-3 + 1.65888e-3 +
    // 2.742308352 = 2.744397312 J. The round: 3.181942272 J.
    let plan = round(Strategy::Pegasis, 0, None, 1);
    assert_round(
        &plan,
        [Node::Uav(1), Node::Uav(2), Node::Base(0), Node::Uav(2)],
        [5120.0, 7168.0, 12185.6, 5120.0],
        &[1, 2],
        [0.1284864, 0.18057216, 2.744397312, 0.1284864],
    );
}

#[test]
fn leach_draws_every_epoch_afresh_once_every_uav_has_headed() {
    // Three UAVs, p = 1/3: epochs of 3 rounds, T = 1/3, 1/2, 1 in their rounds 0, 1, 2. Draws of
    // seed 0 (as above, with Python's integers) for UAVs 0-2:
    // round 0: 0.0000, 0.5080, 0.4224 -> UAV 0 (below 1/3);
    // round 1: 0.8833, 0.8225, 0.5147 -> UAVs 1 and 2 are in G, neither below 1/2;
    // round 2: T = 1 -> UAVs 1 and 2, the rest of G;
    // round 3, a new epoch, every UAV in G again: 0.0264, 0.3043, 0.8970 -> UAVs 0 and 1;
    // round 4: 0.9709, 0.0454, 0.0130 -> UAV 2, the only one left in G, below 1/2;
    // round 5: G is empty -> no head (every UAV sends direct).
    // (A window of the last 3 rounds instead of epochs would lock the heads to rounds 0, 2 mod
    // 3 after the first epoch: UAV 0 alone in round 3, none in 4, UAVs 1 and 2 in 5.)
    let problem = Snapshot::parse_problem(
        r#"{ "uavs": [ { "position": [500.0, 0.0] }, { "position": [1000.0, 0.0] },
            { "position": [1500.0, 0.0] } ],
          "base": [0.0, 0.0],
          "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
          "sensors": [ [0], [0], [0] ],
          "radio": { "packet_bits": 1024, "bandwidth_bps": 1e9, "interval_s": 1.0,
            "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
            "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
            "path_loss_exponent": 2.0 } }"#,
    )
    .unwrap();
    let mut leach = uavflow_protocols::leach::Leach::new(Some(1.0 / 3.0), 0).unwrap();
    let heads: Vec<Vec<usize>> = (0..6).map(|r| leach.heads(r, &problem)).collect();
    let expected: Vec<Vec<usize>> = vec![vec![0], vec![], vec![1, 2], vec![0, 1], vec![2], vec![]];
    assert_eq!(heads, expected);
}
