//! Lane geometry of the paper's setting against values worked out by hand: T = W = 3000 m,
//! r_s = 100 m, zeta = 0.5, n = 3.
//!
//! Spacing 2 zeta r_s = 100 m; N_l = ceil(3000 / 100) + 1 = 31 lanes; lane kappa lies at
//! x = (kappa - 1) * 100 m, from omega^b = (x, 0) to omega^t = (x, 3000). UAV 1 flies lanes
//! 1, 4, 7, ..., 31 (11 lanes), UAV 2 lanes 2, 5, ..., 29 and UAV 3 lanes 3, 6, ..., 30 (10 each),
//! upwards on their 1st, 3rd, 5th, ... lane and downwards on the 2nd, 4th, ...

use uavflow_mapping::lanes::{lane_count, LanePlan, Leg};
use uavflow_mapping::{MappingConfig, Survey};

#[test]
fn papers_region_has_31_lanes_100_m_apart() {
    let plan = LanePlan::new(3000.0, 3000.0, 100.0, 3);
    let lanes = plan.lanes();
    assert_eq!(lanes.len(), 31);
    assert_eq!(lanes[0].kappa, 1);
    assert_eq!(lanes[0].bottom, [0.0, 0.0]);
    assert_eq!(lanes[0].top, [0.0, 3000.0]);
    assert_eq!(lanes[1].bottom, [100.0, 0.0]);
    assert_eq!(lanes[15].bottom, [1500.0, 0.0]);
    assert_eq!(lanes[30].kappa, 31);
    assert_eq!(lanes[30].top, [3000.0, 3000.0]);
}

#[test]
fn uav_i_takes_lane_i_then_lane_i_plus_n_in_the_opposite_direction() {
    let plan = LanePlan::new(3000.0, 3000.0, 100.0, 3);
    let kappas = |i: usize| -> Vec<usize> {
        plan.route(i)
            .iter()
            .map(|l| plan.lanes()[l.lane].kappa)
            .collect()
    };
    assert_eq!(kappas(0), vec![1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31]);
    assert_eq!(kappas(1), vec![2, 5, 8, 11, 14, 17, 20, 23, 26, 29]);
    assert_eq!(kappas(2), vec![3, 6, 9, 12, 15, 18, 21, 24, 27, 30]);
    for i in 0..3 {
        for (j, leg) in plan.route(i).iter().enumerate() {
            assert_eq!(leg.downwards, j % 2 == 1, "UAV {i} leg {j}");
        }
    }
    // UAV 1: lane 1 is (omega_1^b, omega_1^t), lane 4 is (omega_4^t, omega_4^b): the second
    // lane starts at the top, where the first one ended, 300 m to the right.
    assert_eq!(
        plan.waypoints(plan.route(0)[0]),
        ([0.0, 0.0], [0.0, 3000.0])
    );
    assert_eq!(
        plan.waypoints(Leg {
            lane: 3,
            downwards: true
        }),
        ([300.0, 3000.0], [300.0, 0.0])
    );
    assert_eq!(
        plan.waypoints(plan.route(0)[1]),
        ([300.0, 3000.0], [300.0, 0.0])
    );
    assert_eq!(
        plan.waypoints(plan.route(0)[10]),
        ([3000.0, 0.0], [3000.0, 3000.0])
    );
}

#[test]
fn lane_counts_for_the_papers_overlap_factors() {
    // zeta = 0.3: 60 m, ceil(50) + 1 = 51; 0.7: 140 m, ceil(21.43) + 1 = 23;
    // 0.9: 180 m, ceil(16.67) + 1 = 18; 1.0: 200 m, ceil(15) + 1 = 16.
    for (zeta, lanes) in [(0.3, 51), (0.5, 31), (0.7, 23), (0.9, 18), (1.0, 16)] {
        assert_eq!(lane_count(3000.0, 2.0 * zeta * 100.0), lanes, "zeta {zeta}");
        let config = MappingConfig {
            overlap_factor: zeta,
            ..MappingConfig::default()
        };
        let mission = Survey::new(config).unwrap();
        assert_eq!(mission.lanes().lanes().len(), lanes, "zeta {zeta}");
    }
}

#[test]
fn the_fleet_starts_at_the_bottom_of_lanes_one_to_three_heading_up() {
    let mission = Survey::new(MappingConfig::default()).unwrap();
    for i in 0..3 {
        let u = mission.uav(i).unwrap();
        assert_eq!(u.position, [100.0 * i as f64, 0.0]);
        assert!((u.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(mission.lane_of(i), Some(i + 1));
    }
}
