//! The tracking mission with several base stations (`bases_m`): the optimiser's intervals are
//! proved with every stream ending at some base, a second base can only lower the first
//! interval's optimum (the same start, prediction and batteries, and every plan of one base
//! is a plan of two), and a list of one base flies exactly as `base_m`.

use uavflow_sim::record::LinkTarget;
use uavflow_sim::{Outcome, Runner};
use uavflow_solvers::Backend;
use uavflow_tracking::{Tracker, TrackingConfig};

/// The paper's tracking mission at 20 kbit/s (relaying fits), 40 intervals, with `bases_m`.
fn fly(bases_m: Option<Vec<[f64; 2]>>) -> Outcome {
    let mut config = TrackingConfig {
        intervals: 40,
        bases_m,
        ..TrackingConfig::default()
    };
    config.radio.bandwidth_bps = 20_000.0;
    let mut tracker = Tracker::new(config).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    Runner::new(&mut tracker, solver.as_ref()).run().unwrap()
}

#[test]
fn a_second_base_on_the_targets_way_is_used_and_never_costs_more_at_the_start() {
    // The target starts at (20, 20) m and moves at (10, 15) m/s: it passes (300, 440) m about
    // 28 s later, near the second base; the first is then over 500 m behind it.
    let one = fly(None);
    let two = fly(Some(vec![[0.0, 0.0], [300.0, 450.0]]));
    assert_eq!(one.rows.len(), 40);
    assert_eq!(two.rows.len(), 40);
    for r in &two.rows {
        assert_eq!(r.status, "optimal", "interval {}", r.interval);
        assert!(
            r.links.iter().any(|l| l.to.is_base()),
            "interval {}",
            r.interval
        );
        assert!(r
            .links
            .iter()
            .all(|l| matches!(l.to, LinkTarget::Uav(_) | LinkTarget::ListedBase(0 | 1))));
    }
    let to_second = two
        .rows
        .iter()
        .filter(|r| r.links.iter().any(|l| l.to == LinkTarget::ListedBase(1)))
        .count();
    assert!(to_second > 0, "the second base is never used");
    // Interval 0 starts from the same state in both missions.
    let (e1, e2) = (one.rows[0].energy_j, two.rows[0].energy_j);
    assert!(
        e2 <= e1 * (1.0 + 1e-9),
        "{e2} J with two bases > {e1} J with one"
    );
}

#[test]
fn a_list_of_one_base_flies_as_the_single_base() {
    let single = fly(None);
    let listed = fly(Some(vec![[0.0, 0.0]]));
    assert_eq!(single.rows.len(), listed.rows.len());
    for (a, b) in single.rows.iter().zip(&listed.rows) {
        assert_eq!(a.energy_j, b.energy_j, "interval {}", a.interval);
        assert_eq!(a.status, b.status);
        assert_eq!(a.links.len(), b.links.len());
        for (x, y) in a.links.iter().zip(&b.links) {
            assert_eq!(x.from, y.from);
            match (x.to, y.to) {
                (LinkTarget::Base, LinkTarget::ListedBase(0)) => {}
                (LinkTarget::Uav(i), LinkTarget::Uav(j)) => assert_eq!(i, j),
                other => panic!("interval {}: {other:?}", a.interval),
            }
        }
    }
}

#[test]
fn an_empty_list_of_bases_is_refused_naming_the_field() {
    let config = TrackingConfig {
        bases_m: Some(Vec::new()),
        ..TrackingConfig::default()
    };
    let Err(e) = Tracker::new(config) else {
        panic!("an empty list is an error");
    };
    assert!(e.to_string().contains("bases_m"), "{e}");
    let config = TrackingConfig {
        bases_m: Some(vec![[0.0, 0.0], [f64::NAN, 1.0]]),
        ..TrackingConfig::default()
    };
    let Err(e) = Tracker::new(config) else {
        panic!("a NaN base is an error");
    };
    assert!(e.to_string().contains("bases_m[1]"), "{e}");
}
