//! The decision checker of tracking intervals, worked by hand: each motion constraint
//! ((uavdyn), (yawcons), (colcons)) and each target constraint measured at the end positions
//! ((srange), (infocon)) is rejected by its label, and energies are those at the end positions.

use std::f64::consts::{FRAC_PI_2, PI};

use uavflow_model::{
    direct_plan, evaluate, evaluate_decision, Constraint, DataType, Decision, Evaluation, Interval,
    Motion, Plan, Problem, Radio, Sensing, Snapshot, Uav,
};

/// A motion interval, h = 1 s, v in [10, 30] m/s, r_safe = 50 m, r_c = `comm_range_m`: base at
/// (0, 0), target at (200, 0) with r_s = 100 m, K = 1e-6, kexp = 2, 2 observed dims, ln,
/// pi_min = `min_info`; UAV 0 starts at (150, 0), UAV 1 at (150, 70); the paper's radio.
fn interval(min_info: f64, comm_range_m: f64) -> Interval {
    let text = format!(
        r#"{{
      "uavs": [ {{ "position": [150.0, 0.0] }}, {{ "position": [150.0, 70.0] }} ],
      "base": [0.0, 0.0],
      "data_types": [ {{ "gamma": 0.7, "sensing_rate": 5.0 }} ],
      "target": {{ "position": [200.0, 0.0], "sensing_range_m": 100.0, "noise_coeff": 1e-6,
                   "noise_exponent": 2.0, "observed_dims": 2, "information": "ln",
                   "min_info": {min_info} }},
      "motion": {{ "speed_mps": [10.0, 30.0], "safety_m": 50.0, "comm_range_m": {comm_range_m} }},
      "radio": {{ "packet_bits": 1024, "bandwidth_bps": 7000.0, "interval_s": 1.0,
                 "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
                 "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
                 "path_loss_exponent": 2.0 }}
    }}"#
    );
    Snapshot::parse_interval(&text).expect("the fixture is valid")
}

/// UAV 0 west at 20 m/s to (130, 0); UAV 1 north at 10 m/s to (150, 80).
fn good_motion() -> Vec<Motion> {
    vec![
        Motion::fly([150.0, 0.0], 20.0, PI, 1.0),
        Motion::fly([150.0, 70.0], 10.0, FRAC_PI_2, 1.0),
    ]
}

/// `sensor` alone senses and sends straight to the base.
fn plan_of(interval: &Interval, sensor: usize) -> Plan {
    let mut sensors = vec![Vec::new(); interval.n()];
    sensors[sensor].push(0);
    direct_plan(interval.start(), sensors)
}

fn check(interval: &Interval, plan: Plan, motion: Vec<Motion>) -> (Problem, Evaluation) {
    evaluate_decision(
        interval,
        &Decision {
            plan,
            motion: Some(motion),
        },
    )
    .expect("the end positions make a problem")
}

/// The labels of the violations, in order.
fn labels(e: &Evaluation) -> Vec<&'static str> {
    e.violations.iter().map(|v| v.constraint.label()).collect()
}

#[test]
fn a_good_decision_is_feasible_with_the_energy_at_the_end_positions() {
    let interval = interval(6.0, 500.0);
    let (problem, e) = check(&interval, plan_of(&interval, 0), good_motion());
    assert!(e.is_feasible(), "{:?}", e.violations);
    // UAV 0 ends at (130, 0), 70 m from the target (pi = 2 ln(1 / (1e-6 * 4900)) = 10.637 >= 6)
    // and 130 m from the base: 5 packets * 1024 bit = 5120 bit,
    //   sensing  50e-9 * 5120                         = 2.56e-4 J
    //   transmit (45e-9 + 0.1e-9 * 130^2) * 5120      = 1.735e-6 * 5120 = 8.8832e-3 J
    //   total                                         = 9.1392e-3 J
    // (at the start, 150 m from the base, it would be 2.56e-4 + 2.295e-6 * 5120 = 1.20064e-2 J).
    assert!((e.energy_j - 9.1392e-3).abs() < 1e-15, "{}", e.energy_j);
    let [x, y] = problem.uavs()[0].position;
    assert!((x - 130.0).abs() < 1e-12 && y.abs() < 1e-12, "({x}, {y})");
    assert!(
        problem.target().is_some(),
        "the end problem remembers the target"
    );
    let Sensing::Choice(c) = problem.sensing() else {
        panic!("sensors are chosen");
    };
    assert!((c.information(&[vec![0], vec![]]) - 2.0 * (1e6 / 4900.0f64).ln()).abs() < 1e-9);
}

#[test]
fn an_end_position_that_the_speed_and_heading_do_not_reach_breaks_uavdyn() {
    let interval = interval(6.0, 500.0);
    let mut motion = good_motion();
    // 20 m/s west for 1 s ends at (130, 0), not at (131, 0): 1 m off.
    motion[0].end_position = [131.0, 0.0];
    let (_, e) = check(&interval, plan_of(&interval, 0), motion);
    assert_eq!(labels(&e), vec!["(uavdyn)"]);
    assert_eq!(e.violations[0].uav, Some(0));
    assert!((e.violations[0].amount - 1.0).abs() < 1e-9);
}

#[test]
fn speeds_below_v_min_and_above_v_max_break_yawcons() {
    let interval = interval(6.0, 500.0);
    // 5 m/s is 5 m/s below v_min = 10 m/s.
    let mut motion = good_motion();
    motion[1] = Motion::fly([150.0, 70.0], 5.0, FRAC_PI_2, 1.0);
    let (_, e) = check(&interval, plan_of(&interval, 0), motion);
    assert_eq!(labels(&e), vec!["(yawcons)"]);
    assert_eq!(e.violations[0].uav, Some(1));
    assert!((e.violations[0].amount - 5.0).abs() < 1e-12);
    // 35 m/s is 5 m/s above v_max = 30 m/s (UAV 1 then ends at (150, 105), 106.0 m from UAV 0).
    let mut motion = good_motion();
    motion[1] = Motion::fly([150.0, 70.0], 35.0, FRAC_PI_2, 1.0);
    let (_, e) = check(&interval, plan_of(&interval, 0), motion);
    assert_eq!(labels(&e), vec!["(yawcons)"]);
    assert!((e.violations[0].amount - 5.0).abs() < 1e-12);
}

#[test]
fn ending_closer_than_the_safety_distance_breaks_colcons() {
    let interval = interval(6.0, 500.0);
    // UAV 1 south at 30 m/s ends at (150, 40), sqrt(20^2 + 40^2) = sqrt(2000) = 44.721 m from
    // UAV 0 at (130, 0): 50 - 44.721 = 5.279 m too close.
    let mut motion = good_motion();
    motion[1] = Motion::fly([150.0, 70.0], 30.0, -FRAC_PI_2, 1.0);
    let (_, e) = check(&interval, plan_of(&interval, 0), motion);
    assert_eq!(labels(&e), vec!["(colcons)"]);
    assert!((e.violations[0].amount - (50.0 - 2000f64.sqrt())).abs() < 1e-9);
    assert!(
        e.violations[0].message.contains("UAVs 0 and 1"),
        "{}",
        e.violations[0]
    );
}

#[test]
fn ending_beyond_the_communication_range_breaks_colcons() {
    // r_c = 80 m: the good motion ends sqrt(20^2 + 80^2) = sqrt(6800) = 82.462 m apart,
    // 2.462 m beyond it.
    let interval = interval(6.0, 80.0);
    let (_, e) = check(&interval, plan_of(&interval, 0), good_motion());
    assert_eq!(labels(&e), vec!["(colcons)"]);
    assert!((e.violations[0].amount - (6800f64.sqrt() - 80.0)).abs() < 1e-9);
}

#[test]
fn sensing_range_is_checked_at_the_end_positions() {
    let interval = interval(6.0, 500.0);
    // UAV 1 starts sqrt(50^2 + 70^2) = 86.0 m from the target (within r_s = 100 m), but north at
    // 30 m/s it ends at (150, 100), sqrt(50^2 + 100^2) = 111.8 m away: it may not sense there.
    // (UAV 0 at (130, 0) is sqrt(20^2 + 100^2) = 102.0 m from it: colcons holds.)
    let plan = plan_of(&interval, 1);
    assert!(evaluate(interval.start(), &plan).is_feasible());
    let mut motion = good_motion();
    motion[1] = Motion::fly([150.0, 70.0], 30.0, FRAC_PI_2, 1.0);
    let (_, e) = check(&interval, plan, motion);
    assert!(labels(&e).contains(&"(srange)"), "{:?}", e.violations);
    let v = e
        .violations
        .iter()
        .find(|v| v.constraint == Constraint::SensingRange)
        .unwrap();
    assert_eq!(v.uav, Some(1));
}

#[test]
fn information_is_checked_at_the_end_positions() {
    // pi_min = 11. UAV 0 starts 50 m from the target: pi = 2 ln(1 / (1e-6 * 2500)) = 2 ln 400
    // = 11.983 >= 11. West at 30 m/s it ends at (120, 0), 80 m away: pi = 2 ln(1 / 6.4e-3)
    // = 2 ln 156.25 = 10.103, short by 0.897. East at 10 m/s it ends at (160, 0), 40 m away:
    // pi = 2 ln 625 = 12.876, enough.
    let interval = interval(11.0, 500.0);
    let plan = plan_of(&interval, 0);
    assert!(evaluate(interval.start(), &plan).is_feasible());
    let mut away = good_motion();
    away[0] = Motion::fly([150.0, 0.0], 30.0, PI, 1.0);
    let (_, e) = check(&interval, plan.clone(), away);
    assert_eq!(labels(&e), vec!["(infocon)"]);
    let short = 11.0 - 2.0 * 156.25f64.ln();
    assert!(
        (e.violations[0].amount - short).abs() < 1e-9,
        "{}",
        e.violations[0].amount
    );
    assert!((short - 0.897).abs() < 1e-3);
    let mut towards = good_motion();
    towards[0] = Motion::fly([150.0, 0.0], 10.0, 0.0, 1.0);
    let (_, e) = check(&interval, plan, towards);
    assert!(e.is_feasible(), "{:?}", e.violations);
}

#[test]
fn motion_must_match_the_kind_of_interval() {
    let moving = interval(6.0, 500.0);
    let plan = plan_of(&moving, 0);
    let (_, e) = evaluate_decision(
        &moving,
        &Decision {
            plan: plan.clone(),
            motion: None,
        },
    )
    .unwrap();
    assert_eq!(labels(&e), vec!["(shape)"]);
    let (_, e) = check(&moving, plan.clone(), good_motion()[..1].to_vec());
    assert_eq!(labels(&e)[0], "(shape)");
    let Interval::Moving(m) = &moving else {
        panic!("moving")
    };
    let fixed = Interval::Fixed(m.start().clone());
    let (_, e) = check(&fixed, plan.clone(), good_motion());
    assert_eq!(labels(&e), vec!["(shape)"]);
    let (_, e) = evaluate_decision(&fixed, &Decision { plan, motion: None }).unwrap();
    assert!(e.is_feasible(), "{:?}", e.violations);
}

#[test]
fn non_finite_motions_are_violations_not_errors() {
    let interval = interval(6.0, 500.0);
    let mut motion = good_motion();
    motion[0].end_position = [f64::NAN, 0.0];
    let (_, e) = check(&interval, plan_of(&interval, 0), motion);
    assert_eq!(labels(&e)[0], "(uavdyn)");
}

/// One UAV at (0, 100) sensing 5 packets, base at (0, 0).
fn one_uav() -> Problem {
    Problem::new(
        vec![Uav {
            position: [0.0, 100.0],
            battery_j: None,
            energy_weight: 1.0,
        }],
        [0.0, 0.0],
        vec![DataType {
            gamma: 0.7,
            sensing_rate: 5.0,
        }],
        Sensing::Fixed(vec![vec![0]]),
        Radio::PAPER_TRACKING,
    )
    .unwrap()
}

#[test]
fn given_distances_replace_the_positions_distances() {
    // The base 10 m away instead of 100 m: 5120 bit * (50e-9 + 45e-9 + 0.1e-9 * 10^2) J/bit
    // = 5120 * 105e-9 = 5.376e-4 J.
    let p = one_uav().with_distances(vec![0.0, 10.0]).unwrap();
    assert_eq!(p.distance_m(0, uavflow_model::Node::Base(0)), 10.0);
    let e = evaluate(&p, &direct_plan(&p, vec![vec![0]]));
    assert!((e.energy_j - 5.376e-4).abs() < 1e-16, "{}", e.energy_j);
}

#[test]
fn bad_distance_matrices_are_refused_naming_the_entry() {
    for (d, field) in [
        (vec![0.0], "distance_m"),
        (vec![0.0, -1.0], "distance_m[0][1]"),
        (vec![1.0, 10.0], "distance_m[0][0]"),
        (vec![0.0, f64::NAN], "distance_m[0][1]"),
        (vec![0.0, 1e200], "distance_m[0][1]"),
    ] {
        let err = one_uav().with_distances(d).unwrap_err();
        assert_eq!(err.field(), field, "{err}");
    }
    // Two UAVs: d_01 = 5 but d_10 = 6 is not symmetric.
    let two = Problem::new(
        vec![
            Uav {
                position: [0.0, 0.0],
                battery_j: None,
                energy_weight: 1.0,
            },
            Uav {
                position: [1.0, 0.0],
                battery_j: None,
                energy_weight: 1.0,
            },
        ],
        [0.0, 0.0],
        vec![DataType {
            gamma: 0.7,
            sensing_rate: 5.0,
        }],
        Sensing::Fixed(vec![vec![0], vec![]]),
        Radio::PAPER_TRACKING,
    )
    .unwrap();
    let err = two
        .with_distances(vec![0.0, 5.0, 1.0, 6.0, 0.0, 1.0])
        .unwrap_err();
    assert_eq!(err.field(), "distance_m[0][1]", "{err}");
}
