//! Every way a run can stop leaves a valid trace of the finished intervals and says why it
//! stopped: the stop flag (raised half way by an observer, as Ctrl-C does from another thread),
//! a battery that would go below zero, the interval limit; and the figures are written from a
//! trace.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use uavflow_mapping::figures::{vector_field_svg, VECTOR_FIELD_FILE};
use uavflow_mapping::{MappingConfig, Region, Survey};
use uavflow_sim::figures::{
    aggregator_timeline_svg, normalised_energy_svg, AGGREGATORS_FILE, ENERGY_FILE,
};
use uavflow_sim::trace::{read_jsonl, read_summary, CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{
    Observer, RunOptions, Runner, SimError, StopReason, TraceRow, TraceWriter, Until,
};
use uavflow_solvers::Backend;

fn out_dir(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name)
}

/// A short mission: 7 lanes over 600 m x 300 m, about 40 intervals.
fn small() -> MappingConfig {
    MappingConfig {
        region: Region {
            length_m: 600.0,
            width_m: 300.0,
        },
        ..MappingConfig::default()
    }
}

/// Raises the stop flag once interval `at` has been recorded.
struct StopAt {
    at: usize,
    flag: Arc<AtomicBool>,
}

impl Observer for StopAt {
    fn interval(&mut self, row: &TraceRow) -> Result<(), SimError> {
        if row.interval == self.at {
            self.flag.store(true, Ordering::SeqCst);
        }
        Ok(())
    }
}

#[test]
fn a_run_stopped_half_way_keeps_a_valid_trace_of_the_finished_intervals() {
    let dir = out_dir("stopped_half_way");
    let mut mission = Survey::new(small()).unwrap();
    let planned = mission.planned_intervals();
    let half = planned / 2;
    let solver = Backend::default_backend().solver().unwrap();
    let flag = Arc::new(AtomicBool::new(false));
    let mut stopper = StopAt {
        at: half,
        flag: flag.clone(),
    };
    let mut writer = TraceWriter::create(&dir).unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .stop_flag(flag)
        .observer(&mut writer)
        .observer(&mut stopper)
        .run()
        .unwrap();
    assert_eq!(outcome.summary.stop, StopReason::Interrupted);
    assert_eq!(outcome.rows.len(), half + 1);
    let rows = read_jsonl(&dir.join(JSONL_FILE)).unwrap();
    assert_eq!(rows.len(), half + 1);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.interval, k);
    }
    let csv = std::fs::read_to_string(dir.join(CSV_FILE)).unwrap();
    assert_eq!(csv.lines().count(), half + 2);
    let summary = read_summary(&dir.join(SUMMARY_FILE)).unwrap();
    assert_eq!(summary.stop, StopReason::Interrupted);
    assert_eq!(summary.intervals, half + 1);
    assert_eq!(summary.info.planned_intervals, Some(planned));
}

#[test]
fn a_raised_flag_stops_before_the_first_interval() {
    let mut mission = Survey::new(small()).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .stop_flag(Arc::new(AtomicBool::new(true)))
        .run()
        .unwrap();
    assert_eq!(outcome.summary.stop, StopReason::Interrupted);
    assert!(outcome.rows.is_empty());
    assert_eq!(outcome.summary.saving, 0.0);
}

#[test]
fn batteries_drain_by_each_intervals_energy_and_the_run_says_which_one_ran_out() {
    // UAV 2 (index 2) relays and aggregates near the start and spends about 3.6 kJ per
    // interval; 20 kJ each lasts a few intervals.
    let config = MappingConfig {
        battery_j: Some(20_000.0),
        ..small()
    };
    let mut mission = Survey::new(config).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .options(RunOptions {
            until: Until::First,
            ..RunOptions::default()
        })
        .run()
        .unwrap();
    let StopReason::BatteryDepleted {
        interval,
        uav,
        needed_j,
        left_j,
    } = outcome.summary.stop.clone()
    else {
        panic!("stopped for {:?}", outcome.summary.stop);
    };
    assert_eq!(interval, outcome.rows.len());
    assert!(needed_j > left_j, "{needed_j} {left_j}");
    let mut left = [20_000.0; 3];
    for r in &outcome.rows {
        for (i, u) in r.uavs.iter().enumerate() {
            left[i] = f64::max(left[i] - u.energy_j, 0.0);
            let b = u.battery_j.unwrap();
            assert!(
                (b - left[i]).abs() < 1e-9,
                "interval {} UAV {i}",
                r.interval
            );
            assert!(b >= 0.0);
        }
    }
    assert!((left[uav] - left_j).abs() < 1e-9);
    assert!(outcome.summary.uavs[uav].battery_left_j.unwrap() < needed_j);
    let l = &outcome.summary.lifetime;
    assert_eq!(l.first_depleted, Some(interval));
    assert_eq!((l.half_depleted, l.last_depleted), (None, None));
}

#[test]
fn with_every_uav_short_of_energy_the_run_goes_on_to_the_last_one() {
    // With 20 kJ each the relay UAV 2 runs out first (interval 20 of the run above); with it
    // out, UAVs 0 and 1 would each have to send their own data straight to the base, which
    // neither can afford any more: all three are out at interval 20, in that order (each named
    // by the cheapest plan without their limits), and the run stops at LND.
    let config = MappingConfig {
        battery_j: Some(20_000.0),
        ..small()
    };
    let mut mission = Survey::new(config).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref()).run().unwrap();
    let l = &outcome.summary.lifetime;
    let fnd = l.first_depleted.unwrap();
    assert_eq!(l.depletions.len(), 3);
    assert_eq!(l.depletions[0].uav, 2);
    assert!(l
        .depletions
        .iter()
        .all(|d| d.interval == fnd && d.needed_j > d.left_j));
    assert_eq!((l.half_depleted, l.last_depleted), (Some(fnd), Some(fnd)));
    assert_eq!(outcome.rows.len(), fnd);
    assert!(matches!(
        outcome.summary.stop,
        StopReason::BatteryDepleted { .. }
    ));
    // The delivered bits before FND are the sum over the intervals before it.
    let bits: f64 = outcome
        .rows
        .iter()
        .flat_map(|r| &r.links)
        .filter(|k| k.to == uavflow_sim::record::LinkTarget::Base)
        .map(|k| k.packets * 921_600.0)
        .sum();
    assert!((l.delivered_bits_before[0].unwrap() - bits).abs() <= 1e-9 * bits);
}

#[test]
fn the_interval_limit_stops_the_run() {
    let mut mission = Survey::new(small()).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .options(RunOptions {
            max_intervals: Some(3),
            ..RunOptions::default()
        })
        .run()
        .unwrap();
    assert_eq!(outcome.summary.stop, StopReason::IntervalLimit);
    assert_eq!(outcome.rows.len(), 3);
    assert_eq!(outcome.summary.info.planned_intervals, Some(3));
}

#[test]
fn figures_are_written_as_svg() {
    let dir = out_dir("figures");
    std::fs::create_dir_all(&dir).unwrap();
    let mut mission = Survey::new(small()).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref()).run().unwrap();
    vector_field_svg(&dir.join(VECTOR_FIELD_FILE), &small().guidance).unwrap();
    normalised_energy_svg(&dir.join(ENERGY_FILE), &[("B = 10 Mbit/s", &outcome.rows)]).unwrap();
    aggregator_timeline_svg(&dir.join(AGGREGATORS_FILE), &outcome.rows, 3).unwrap();
    for name in [VECTOR_FIELD_FILE, ENERGY_FILE, AGGREGATORS_FILE] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.contains("<svg"), "{name}");
        assert!(text.trim_end().ends_with("</svg>"), "{name}");
    }
    let timeline = std::fs::read_to_string(dir.join(AGGREGATORS_FILE)).unwrap();
    assert!(timeline.contains("UAV 2"));
    // An empty trace still draws.
    normalised_energy_svg(&dir.join("empty.svg"), &[]).unwrap();
}
