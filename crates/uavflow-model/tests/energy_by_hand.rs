//! Energies and violations of hand-built plans, checked against arithmetic done by hand.
//!
//! Constants are the paper's (section "Simulation settings"): eps_s = 50 nJ/bit, eps_p = 10 nJ/bit,
//! eps_r = 135 nJ/bit, eps_t = 45 nJ/bit, eps_rf = 0.1 nJ/bit/m^2, beta = 2, L = 1024 bit,
//! lambda_bar = 5 packets, gamma = 0.7. Per packet (x 1024 bit): sensing 51.2 uJ, processing
//! 10.24 uJ, receiving 138.24 uJ, transmitting over 100 m (45 + 0.1 * 100^2 = 1045 nJ/bit)
//! 1070.08 uJ.

use uavflow_model::{
    evaluate, evaluate_with, CheckOptions, Constraint, DataType, DeliveryRule, Link, Node, Plan,
    Problem, Radio, Sensing, Uav,
};

const SENSE_PER_PACKET: f64 = 50e-9 * 1024.0; // 5.12e-5 J
const PROCESS_PER_PACKET: f64 = 10e-9 * 1024.0; // 1.024e-5 J
const RECEIVE_PER_PACKET: f64 = 135e-9 * 1024.0; // 1.3824e-4 J
const TX100_PER_PACKET: f64 = (45e-9 + 0.1e-9 * 100.0 * 100.0) * 1024.0; // 1.07008e-3 J

fn radio(bandwidth_bps: f64) -> Radio {
    Radio {
        bandwidth_bps,
        ..Radio::PAPER_TRACKING
    }
}

fn problem(positions: &[[f64; 2]], sensors: Vec<Vec<usize>>, m: usize, bw: f64) -> Problem {
    Problem::new(
        positions
            .iter()
            .map(|&p| Uav {
                position: p,
                battery_j: None,
                energy_weight: 1.0,
            })
            .collect(),
        [0.0, 0.0],
        vec![
            DataType {
                gamma: 0.7,
                sensing_rate: 5.0
            };
            m
        ],
        Sensing::Fixed(sensors),
        radio(bw),
    )
    .expect("valid problem")
}

fn link(from: usize, to: Node, data_type: usize, packets: f64) -> Link {
    Link {
        from,
        to,
        data_type,
        packets,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1e-9)
}

#[test]
fn single_uav_sending_directly() {
    // UAV at (0, 100), base at the origin: 5 packets sensed and sent 100 m.
    // E = 5 * (51.2 uJ + 1070.08 uJ) = 5 * 1121.28 uJ = 5.6064 mJ.
    let p = problem(&[[0.0, 100.0]], vec![vec![0]], 1, 7000.0);
    let plan = Plan {
        sensors: vec![vec![0]],
        links: vec![link(0, Node::Base(0), 0, 5.0)],
        aggregators: vec![vec![]],
    };
    let e = evaluate(&p, &plan);
    assert!(e.is_feasible(), "{:?}", e.violations);
    assert!(close(e.energy_j, 5.6064e-3), "{}", e.energy_j);
    assert!(close(e.uavs[0].sense_j, 2.56e-4));
    assert!(close(e.uavs[0].transmit_j, 5.3504e-3));
    assert!(close(e.uavs[0].load_bits, 5120.0));
}

#[test]
fn relay_forwards_without_processing() {
    // UAV 0 at (200, 0) senses and sends 100 m to UAV 1 at (100, 0), which relays 100 m to base.
    // UAV 0: 5 * (51.2 + 1070.08) uJ = 5.6064 mJ.
    // UAV 1: receives 5 * 138.24 uJ = 0.6912 mJ, sends 5 * 1070.08 uJ = 5.3504 mJ: 6.0416 mJ.
    // Total 11.648 mJ (direct from 200 m would cost 5120 * (95 + 4000) nJ = 20.9664 mJ).
    let p = problem(
        &[[200.0, 0.0], [100.0, 0.0]],
        vec![vec![0], vec![]],
        1,
        20_000.0,
    );
    let plan = Plan {
        sensors: vec![vec![0], vec![]],
        links: vec![
            link(0, Node::Uav(1), 0, 5.0),
            link(1, Node::Base(0), 0, 5.0),
        ],
        aggregators: vec![vec![], vec![]],
    };
    let e = evaluate(&p, &plan);
    assert!(e.is_feasible(), "{:?}", e.violations);
    assert!(close(e.uavs[0].energy_j, 5.6064e-3));
    assert!(close(e.uavs[1].energy_j, 6.0416e-3));
    assert_eq!(e.uavs[1].process_j, 0.0);
    assert!(close(e.energy_j, 11.648e-3));
    // UAV 1 receives and sends 5 packets: 10240 bit of load.
    assert!(close(e.uavs[1].load_bits, 10240.0));
    let roles = plan.roles(2, 1);
    assert_eq!(roles[1].relay, vec![0]);
    assert!(roles[1].aggregator.is_empty());
}

/// UAVs 0 at (100, 100) and 1 at (-100, 100) send to UAV 2 at (0, 100), which aggregates and
/// sends 0.7 * 10 = 7 packets to the base; bandwidth `bw` bit/s.
fn two_children(bw: f64) -> (Problem, Plan) {
    let p = problem(
        &[[100.0, 100.0], [-100.0, 100.0], [0.0, 100.0]],
        vec![vec![0], vec![0], vec![]],
        1,
        bw,
    );
    let plan = Plan {
        sensors: vec![vec![0], vec![0], vec![]],
        links: vec![
            link(0, Node::Uav(2), 0, 5.0),
            link(1, Node::Uav(2), 0, 5.0),
            link(2, Node::Base(0), 0, 7.0),
        ],
        aggregators: vec![vec![], vec![], vec![0]],
    };
    (p, plan)
}

#[test]
fn aggregator_with_two_children() {
    // UAVs 0 at (100, 100) and 1 at (-100, 100) sense and send 100 m to UAV 2 at (0, 100),
    // which aggregates 10 packets into 0.7 * 10 = 7 and sends them 100 m to the base.
    // UAV 0 and 1: 5.6064 mJ each.
    // UAV 2: receive 10 * 138.24 uJ = 1.3824 mJ; process 10 * 10.24 uJ = 0.1024 mJ;
    //        transmit 7 * 1070.08 uJ = 7.49056 mJ; total 8.97536 mJ.
    // Total 2 * 5.6064 + 8.97536 = 20.18816 mJ; UAV 2 load (10 + 7) * 1024 = 17408 bit.
    let (p, plan) = two_children(20_000.0);
    let e = evaluate(&p, &plan);
    assert!(e.is_feasible(), "{:?}", e.violations);
    assert!(close(e.uavs[2].receive_j, 1.3824e-3));
    assert!(close(e.uavs[2].process_j, 0.1024e-3));
    assert!(close(e.uavs[2].transmit_j, 7.49056e-3));
    assert!(close(e.energy_j, 20.18816e-3), "{}", e.energy_j);
    assert!(close(e.uavs[2].load_bits, 17408.0));
}

/// The paper's "Aggregation Network Topology Example" (nodes 1..5 are UAVs 0..4, types 1..3
/// are 0..2): node 3 senses type 2 and aggregates types 1 and 2; node 5 senses type 3 and
/// relays types 1 and 2 to the base. All hops are 100 m long.
fn paper_example() -> (Problem, Plan) {
    // base (0,0); UAV 4 (node 5) at (0,100); UAV 2 (node 3) at (0,200); UAV 0 (node 1) at
    // (-100,200); UAV 1 (node 2) at (0,300); UAV 3 (node 4) at (100,200).
    let p = problem(
        &[
            [-100.0, 200.0],
            [0.0, 300.0],
            [0.0, 200.0],
            [100.0, 200.0],
            [0.0, 100.0],
        ],
        vec![vec![0], vec![0, 1], vec![1], vec![1], vec![2]],
        3,
        1e6,
    );
    let plan = Plan {
        sensors: vec![vec![0], vec![0, 1], vec![1], vec![1], vec![2]],
        links: vec![
            link(0, Node::Uav(2), 0, 5.0), // lambda_131
            link(1, Node::Uav(2), 0, 5.0), // lambda_231
            link(1, Node::Uav(2), 1, 5.0), // lambda_232
            link(3, Node::Uav(2), 1, 5.0), // lambda_432
            // lambda_351 = 0.7 * (5 + 5) = 7; lambda_352 = 0.7 * (5 + 5 + 5) = 10.5
            link(2, Node::Uav(4), 0, 7.0),
            link(2, Node::Uav(4), 1, 10.5),
            link(4, Node::Base(0), 0, 7.0),
            link(4, Node::Base(0), 1, 10.5),
            link(4, Node::Base(0), 2, 5.0),
        ],
        aggregators: vec![vec![], vec![], vec![0, 1], vec![], vec![]],
    };
    (p, plan)
}

#[test]
fn paper_five_uav_three_type_example() {
    let (p, plan) = paper_example();
    let e = evaluate(&p, &plan);
    assert!(e.is_feasible(), "{:?}", e.violations);
    // UAV 0: sense 5 -> 0.256 mJ, send 5 -> 5.3504 mJ: 5.6064 mJ.
    // UAV 1: sense 10 -> 0.512 mJ, send 10 -> 10.7008 mJ: 11.2128 mJ.
    // UAV 2: sense 5 -> 0.256 mJ; receive 20 -> 2.7648 mJ; process 10 (type 0) + 15 (type 1)
    //        = 25 -> 0.256 mJ; send 7 + 10.5 = 17.5 -> 18.7264 mJ: 22.0032 mJ.
    // UAV 3: 5.6064 mJ.
    // UAV 4: sense 5 -> 0.256 mJ; receive 17.5 -> 2.4192 mJ; send 22.5 -> 24.0768 mJ: 26.752 mJ.
    // Total 71.1808 mJ.
    let expected = [5.6064e-3, 11.2128e-3, 22.0032e-3, 5.6064e-3, 26.752e-3];
    for (i, &x) in expected.iter().enumerate() {
        assert!(
            close(e.uavs[i].energy_j, x),
            "UAV {i}: {} vs {x}",
            e.uavs[i].energy_j
        );
    }
    assert!(close(e.uavs[2].process_j, 25.0 * PROCESS_PER_PACKET));
    assert!(close(e.uavs[4].receive_j, 17.5 * RECEIVE_PER_PACKET));
    assert!(close(e.uavs[4].transmit_j, 22.5 * TX100_PER_PACKET));
    assert!(close(e.uavs[1].sense_j, 10.0 * SENSE_PER_PACKET));
    assert!(close(e.energy_j, 71.1808e-3), "{}", e.energy_j);
    // UAV 4 receives 17.5 and sends 22.5 packets: 40 * 1024 = 40960 bit.
    assert!(close(e.uavs[4].load_bits, 40960.0));
    let roles = plan.roles(5, 3);
    assert_eq!(roles[2].sensor, vec![1]);
    assert_eq!(roles[2].aggregator, vec![0, 1]);
    assert_eq!(roles[4].sensor, vec![2]);
    assert_eq!(roles[4].relay, vec![0, 1]);
    assert!(roles[4].aggregator.is_empty());
}

#[test]
fn wrong_claimed_flow_and_aggregator_flag_are_reported() {
    let (p, mut plan) = paper_example();
    plan.links[4].packets = 10.0; // no aggregation applied: (3a) broken by 3 packets
    plan.aggregators[4] = vec![0]; // UAV 4 relays type 0, it does not aggregate: (ai)
    let e = evaluate(&p, &plan);
    let flow = e
        .violations
        .iter()
        .find(|v| v.constraint == Constraint::FlowConservation)
        .expect("(3a) violation");
    assert_eq!((flow.uav, flow.data_type), (Some(2), Some(0)));
    assert!(close(flow.amount, 3.0));
    assert!(e
        .violations
        .iter()
        .any(|v| v.constraint == Constraint::Ai && v.uav == Some(4)));
}

#[test]
fn bandwidth_violation_names_uav_and_excess() {
    // The aggregator example with B*h = 16000 bit: UAV 2 needs 17408 bit, over by 1408 bit.
    let (p, plan) = two_children(16_000.0);
    let e = evaluate(&p, &plan);
    assert_eq!(e.violations.len(), 1, "{:?}", e.violations);
    let v = &e.violations[0];
    assert_eq!(v.constraint, Constraint::Bandwidth);
    assert_eq!(v.uav, Some(2));
    assert!(close(v.amount, 1408.0));
    assert!(v.to_string().starts_with("(bw) UAV 2"), "{v}");
}

/// The three-UAV cycle of docs/model.md: UAVs 0 at (1000, 0) and 1 at (1000, 10) send to each
/// other, UAV 2 at (100, 0) sends to the base; all three sense, B = 1 Mbit/s.
fn cycle_example() -> (Problem, Plan) {
    let p = problem(
        &[[1000.0, 0.0], [1000.0, 10.0], [100.0, 0.0]],
        vec![vec![0], vec![0], vec![0]],
        1,
        1e6,
    );
    // Literal (3a) around the cycle: x = 0.7 (5 + x), so x = 3.5 / 0.3 = 11.666... packets.
    let x = 3.5 / 0.3;
    let plan = Plan {
        sensors: vec![vec![0], vec![0], vec![0]],
        links: vec![
            link(0, Node::Uav(1), 0, x),
            link(1, Node::Uav(0), 0, x),
            link(2, Node::Base(0), 0, 5.0),
        ],
        aggregators: vec![vec![0], vec![0], vec![]],
    };
    (p, plan)
}

#[test]
fn cycle_loses_data_and_is_rejected() {
    let (p, plan) = cycle_example();
    let e = evaluate(&p, &plan);
    let lost: Vec<_> = e
        .violations
        .iter()
        .filter(|v| v.constraint == Constraint::Delivery)
        .collect();
    assert_eq!(lost.len(), 1, "{:?}", e.violations);
    // UAVs 0 and 1 each sense 5 packets that never reach the base: 10 packets lost.
    assert!(close(lost[0].amount, 10.0));
    assert_eq!(lost[0].data_type, Some(0));
}

#[test]
fn paper_literal_constraints_accept_the_cycle() {
    let (p, plan) = cycle_example();
    let literal = CheckOptions {
        delivery: DeliveryRule::PaperLiteralAllowsDataLoss,
    };
    let e = evaluate_with(&p, &plan, &literal);
    assert!(e.is_feasible(), "{:?}", e.violations);
    // UAV 0 (and UAV 1): sense 5 -> 0.256 mJ; receive x = 35/3 packets -> x * 138.24 uJ;
    // process 5 + x = 50/3 packets -> 50/3 * 10.24 uJ; transmit x over 10 m at
    // (45 + 0.1 * 10^2) nJ/bit = 55 nJ/bit -> x * 56.32 uJ.
    let x = 35.0 / 3.0;
    let e0: f64 = 2.56e-4 + x * 138.24e-6 + 50.0 / 3.0 * 10.24e-6 + x * 56.32e-6;
    // = 2.56e-4 + 1.61280e-3 + 1.706667e-4 + 6.570667e-4 = 2.6965333e-3 J
    assert!((e0 - 2.6965333e-3).abs() < 1e-9);
    // UAV 2: 5.6064 mJ. Total = 2 * 2.6965333 + 5.6064 = 10.9994667 mJ.
    assert!(close(e.uavs[0].energy_j, e0), "{:?} vs {e0}", e.uavs[0]);
    assert!(close(e.uavs[1].energy_j, e0));
    assert!(close(e.energy_j, 2.0 * e0 + 5.6064e-3));
}

#[test]
fn weighted_objective_of_two_direct_senders() {
    // UAV 0 at (0, 100) and UAV 1 at (100, 0), each 100 m from the base, each sensing 5
    // packets and sending them directly: E_0 = E_1 = 5 * (51.2 + 1070.08) uJ = 5.6064 mJ.
    // With w = (3, 0.5) the objective is 3 * 5.6064 + 0.5 * 5.6064 = 19.6224 mJ; the energy
    // stays 11.2128 mJ.
    let mut p = problem(
        &[[0.0, 100.0], [100.0, 0.0]],
        vec![vec![0], vec![0]],
        1,
        7000.0,
    );
    let plan = Plan {
        sensors: vec![vec![0], vec![0]],
        links: vec![
            link(0, Node::Base(0), 0, 5.0),
            link(1, Node::Base(0), 0, 5.0),
        ],
        aggregators: vec![vec![], vec![]],
    };
    let plain = evaluate(&p, &plan);
    assert_eq!(plain.objective_j, plain.energy_j);
    let mut uavs = p.uavs().to_vec();
    uavs[0].energy_weight = 3.0;
    uavs[1].energy_weight = 0.5;
    p = Problem::new(
        uavs,
        p.bases()[0],
        p.data_types().to_vec(),
        p.sensing().clone(),
        *p.radio(),
    )
    .unwrap();
    let e = evaluate(&p, &plan);
    assert!(e.is_feasible(), "{:?}", e.violations);
    assert!(close(e.energy_j, 11.2128e-3), "{}", e.energy_j);
    assert!(close(e.objective_j, 19.6224e-3), "{}", e.objective_j);
    assert_eq!(e.energy_j, plain.energy_j);
}
