//! The whole paper mission flown without solving: every UAV flies its lanes in the assigned
//! order, switching at the waypoints; it reaches each new lane (within 1 m) within 60 s of the
//! switch (a 300 m transit and two turns), holds it within 0.1 m from 30 s after arriving, and
//! stays near the region; every interval's problem has the paper's constants.

use uavflow_mapping::{MappingConfig, Survey, TypeRule};

#[test]
fn the_fleet_flies_its_lanes_in_order_and_holds_them() {
    let config = MappingConfig::default();
    let mut mission = Survey::new(config.clone()).unwrap();
    let n = config.uavs;
    let mut seen: Vec<Vec<usize>> = vec![Vec::new(); n];
    // Intervals each UAV has spent on its current lane, and since it arrived on it.
    let mut on_lane = vec![0usize; n];
    let mut arrived: Vec<Option<usize>> = vec![None; n];
    let mut intervals = 0;
    while let Some(problem) = mission.problem(&[]).unwrap() {
        assert_eq!(problem.radio().packet_bits, 921_600.0);
        assert_eq!(problem.radio().interval_s, 5.0);
        for i in 0..n {
            let Some(kappa) = mission.lane_of(i) else {
                continue;
            };
            if seen[i].last() != Some(&kappa) {
                seen[i].push(kappa);
                on_lane[i] = 0;
                arrived[i] = None;
            }
            let x_lane = (kappa - 1) as f64 * config.lane_spacing_m();
            let p = mission.uav(i).unwrap().position;
            if arrived[i].is_none() && (p[0] - x_lane).abs() < 1.0 {
                arrived[i] = Some(on_lane[i]);
            }
            assert!(
                arrived[i].is_some() || on_lane[i] < 12,
                "UAV {i} has not reached lane {kappa} after 60 s"
            );
            if arrived[i].is_some_and(|a| on_lane[i] >= a + 6) {
                assert!(
                    (p[0] - x_lane).abs() < 0.1,
                    "UAV {i} is {} m off lane {kappa} at t = {} s",
                    (p[0] - x_lane).abs(),
                    mission.time_s()
                );
            }
            // Turns between lanes stay within a turn diameter or so of the region.
            assert!(p[1] > -40.0 && p[1] < config.region.width_m + 40.0, "{p:?}");
            on_lane[i] += 1;
        }
        mission.advance();
        intervals += 1;
    }
    assert_eq!(intervals, mission.planned_intervals());
    for (i, lanes) in seen.iter().enumerate() {
        let expected: Vec<usize> = mission
            .lanes()
            .route(i)
            .iter()
            .map(|l| mission.lanes().lanes()[l.lane].kappa)
            .collect();
        assert_eq!(lanes, &expected, "UAV {i}");
    }
}

#[test]
fn finished_uavs_sense_nothing_and_the_others_keep_their_types() {
    let mut mission = Survey::new(MappingConfig::default()).unwrap();
    let mut saw_partial = false;
    while let Some(problem) = mission.problem(&[]).unwrap() {
        let surveying: Vec<usize> = (0..3).filter(|&i| mission.is_surveying(i)).collect();
        let uavflow_model::Sensing::Fixed(sensors) = problem.sensing() else {
            panic!("mapping fixes its sensors");
        };
        for (i, types) in sensors.iter().enumerate() {
            assert_eq!(!types.is_empty(), surveying.contains(&i), "UAV {i}");
        }
        if surveying.len() == 1 {
            saw_partial = true;
            assert_eq!(problem.m(), 1);
        }
        mission.advance();
    }
    // UAV 1 has 11 lanes, the others 10: it surveys alone at the end.
    assert!(saw_partial);
}

#[test]
fn the_stipulated_rule_follows_zeta_and_the_clique_rule_follows_geometry() {
    let at = |zeta: f64, rule: TypeRule| {
        let config = MappingConfig {
            overlap_factor: zeta,
            data_types: rule,
            ..MappingConfig::default()
        };
        Survey::new(config)
            .unwrap()
            .problem(&[])
            .unwrap()
            .unwrap()
            .m()
    };
    // Stipulated: chain (2 types) below 0.75, one type from 0.75.
    assert_eq!(at(0.3, TypeRule::PaperStipulated), 2);
    assert_eq!(at(0.9, TypeRule::PaperStipulated), 1);
    // Geometry: lanes 60 m apart put all three within 2 r_s (one type); 180 m apart, a chain.
    assert_eq!(at(0.3, TypeRule::OverlapCliques), 1);
    assert_eq!(at(0.5, TypeRule::OverlapCliques), 2);
    assert_eq!(at(0.9, TypeRule::OverlapCliques), 2);
    // zeta = 1: lanes 200 m apart, no overlap at all (3 types).
    assert_eq!(at(1.0, TypeRule::OverlapCliques), 3);
}
