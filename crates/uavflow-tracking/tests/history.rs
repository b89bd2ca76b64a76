//! The tracker's history after one interval of the pursuit rule from the paper's start, against
//! values worked out by hand.

use uavflow_mission::{Mission, Step};
use uavflow_model::{evaluate, Interval, Node, Plan};
use uavflow_tracking::{Strategy, Tracker, TrackingConfig};

/// The tracker of `config` after its first interval, with that interval's plan.
fn first_interval(config: TrackingConfig) -> (Tracker, Plan) {
    let mut tracker = Tracker::new(config).unwrap();
    tracker.start(0).unwrap();
    assert!(tracker.history().is_empty());
    let batteries = tracker.initial_batteries_j();
    let interval = tracker.interval(&batteries).unwrap().unwrap();
    let decision = tracker.decide(&interval).unwrap().unwrap();
    let Interval::Moving(m) = &interval else {
        panic!("tracking states motion intervals");
    };
    let ends: Vec<[f64; 2]> = decision
        .motion
        .as_ref()
        .unwrap()
        .iter()
        .map(|m| m.end_position)
        .collect();
    let problem = m.at(&ends).unwrap();
    let evaluation = evaluate(&problem, &decision.plan);
    tracker
        .advance(&Step {
            interval: 0,
            decision: &decision,
            problem: &problem,
            evaluation: &evaluation,
        })
        .unwrap();
    (tracker, decision.plan)
}

#[test]
fn one_pursuit_interval_is_kept_with_its_positions_sensors_and_batteries() {
    let config = TrackingConfig {
        strategy: Strategy::Direct,
        ..TrackingConfig::default()
    };
    let (tracker, _) = first_interval(config);
    let h = tracker.history();
    assert_eq!(h.len(), 1);
    assert_eq!(h.bases_m, vec![[0.0, 0.0]]);
    assert_eq!(h.start_m, vec![[0.0, 100.0], [100.0, 0.0], [100.0, 100.0]]);
    let k = &h.intervals[0];
    // The paper's start: planned against the origin, truth at (20, 20) m.
    assert_eq!(k.predicted_m, [0.0, 0.0]);
    assert_eq!(k.truth_m, [20.0, 20.0]);
    // Pursuit with stand-off 100 m around (0, 0): UAVs 0 and 1 are on the stand-off circle and
    // circle it counter-clockwise at 10 m/s, to (-10, 100) and (100, 10); UAV 2 flies at 30 m/s
    // towards (70.7, 70.7), to 100 - 30 / sqrt(2) on both axes.
    let d = 100.0 - 30.0 / 2f64.sqrt();
    let expected = [[-10.0, 100.0], [100.0, 10.0], [d, d]];
    for (got, want) in k.ends_m.iter().zip(expected) {
        assert!((got[0] - want[0]).abs() < 1e-9 && (got[1] - want[1]).abs() < 1e-9);
    }
    assert_eq!(k.starts_m, h.start_m);
    assert_eq!(h.path_m(2).len(), 2);
    // All three end within 200 m of the prediction: all sense and send 5 x 1024 bit straight
    // to the base: 50 nJ/bit sensing, (45 nJ/bit + 0.1 nJ/bit/m^2 d^2) transmitting.
    assert_eq!(k.sensed, vec![true, true, true]);
    let bits = 5120.0;
    for (i, e) in expected.iter().enumerate() {
        let d2 = e[0] * e[0] + e[1] * e[1];
        let energy = bits * 50e-9 + bits * (45e-9 + 0.1e-9 * d2);
        assert!((k.energy_j[i] - energy).abs() < 1e-12, "UAV {i}");
        let left = k.battery_after_j[i].unwrap();
        assert!((left - (10.0 - energy)).abs() < 1e-12, "UAV {i}");
    }
    assert_eq!(h.battery_j(0).unwrap().len(), 2);
    // The estimate and its covariance are the filter's after fusing the three measurements.
    assert!(k.error_m() < 1.0, "{}", k.error_m());
    // (es2n) from Q(1|0) = I with R_i = 1e-6 d_i^2 I at the distance to the prediction (the
    // origin): the position information per axis is 1 + sum_i 1 / (1e-6 d_i^2), no cross terms.
    let info = 1.0
        + expected
            .iter()
            .map(|e| 1.0 / (1e-6 * (e[0] * e[0] + e[1] * e[1])))
            .sum::<f64>();
    assert!((k.position_covariance_m2[0][0] - 1.0 / info).abs() < 1e-12);
    assert!((k.position_covariance_trace_m2() - 2.0 / info).abs() < 1e-12);
    assert!((k.two_sigma_m() - 2.0 * (2.0 / info).sqrt()).abs() < 1e-12);
    assert_eq!(
        k.position_covariance_m2[0][1],
        k.position_covariance_m2[1][0]
    );
}

#[test]
fn with_two_bases_the_pursuit_rule_sends_each_sensor_to_its_nearest_base() {
    // The interval above with a second base at (150, 150). The ends are the same (the pursuit
    // rule does not look at the bases): UAV 0 at (-10, 100) and UAV 1 at (100, 10) are
    // 10100 m^2 from b0 (squared distance) against 160^2 + 50^2 = 28100 and 50^2 + 140^2 =
    // 22100 m^2 from b1; UAV 2 at (d, d), d = 100 - 30 / sqrt(2) = 78.787 m, is
    // 2 (150 - d)^2 = 10142.6 m^2 from b1 against 2 d^2 = 12414.8 m^2 from b0. So UAVs 0 and 1
    // send to base 0 and UAV 2 to base 1, each 5 x 1024 bit at 50 nJ/bit sensing and
    // 45 nJ/bit + 0.1 nJ/bit/m^2 d^2 transmitting.
    let config = TrackingConfig {
        strategy: Strategy::Direct,
        bases_m: Some(vec![[0.0, 0.0], [150.0, 150.0]]),
        ..TrackingConfig::default()
    };
    let (tracker, plan) = first_interval(config);
    let h = tracker.history();
    assert_eq!(h.bases_m, vec![[0.0, 0.0], [150.0, 150.0]]);
    let mut to: Vec<(usize, Node)> = plan.links.iter().map(|l| (l.from, l.to)).collect();
    to.sort();
    assert_eq!(
        to,
        vec![(0, Node::Base(0)), (1, Node::Base(0)), (2, Node::Base(1))]
    );
    let d = 100.0 - 30.0 / 2f64.sqrt();
    let d2 = [10100.0, 10100.0, 2.0 * (150.0 - d) * (150.0 - d)];
    assert!((d2[2] - 10142.6).abs() < 0.1);
    let k = &h.intervals[0];
    for (i, d2) in d2.iter().enumerate() {
        let energy = 5120.0 * (50e-9 + 45e-9 + 0.1e-9 * d2);
        assert!((k.energy_j[i] - energy).abs() < 1e-12, "UAV {i}");
    }
}
