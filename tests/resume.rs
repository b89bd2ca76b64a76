//! A run resumed from the first k rows of its trace ([`Runner::resume`]) ends with the rows and
//! summary of the uninterrupted run, solve times aside, for k before, at and after a UAV runs
//! out of energy (the recorded depletion is applied instead of the solver's diagnosis); a
//! recorded row that is not what the run flies again is an error naming the interval and field.

mod common;

use std::path::PathBuf;

use uavflow_mapping::{MappingConfig, Region, Survey};
use uavflow_mission::{Column, Mission, MissionError, Record, Step};
use uavflow_model::{Decision, Interval};
use uavflow_sim::trace::{read_jsonl, JSONL_FILE};
use uavflow_sim::{Outcome, Runner, SimError, TraceRow, TraceWriter};
use uavflow_solvers::Backend;

use common::without_times;

/// The short survey (7 lanes over 600 m x 300 m) in which only UAV 2, the relay, has a
/// battery (5 kJ): it runs out part way, and the others fly on without it.
struct OneBattery(Survey);

impl OneBattery {
    fn new() -> OneBattery {
        let config = MappingConfig {
            region: Region {
                length_m: 600.0,
                width_m: 300.0,
            },
            ..MappingConfig::default()
        };
        OneBattery(Survey::new(config).unwrap())
    }
}

impl Mission for OneBattery {
    fn name(&self) -> &str {
        Mission::name(&self.0)
    }
    fn fleet_size(&self) -> usize {
        Mission::fleet_size(&self.0)
    }
    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![None, None, Some(5_000.0)]
    }
    fn planned_intervals(&self) -> Option<usize> {
        Mission::planned_intervals(&self.0)
    }
    fn columns(&self) -> Vec<Column> {
        Mission::columns(&self.0)
    }
    fn start(&mut self, seed: u64) -> Result<(), MissionError> {
        Mission::start(&mut self.0, seed)
    }
    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
        Mission::interval(&mut self.0, batteries_j)
    }
    fn decide(&mut self, interval: &Interval) -> Result<Option<Decision>, MissionError> {
        Mission::decide(&mut self.0, interval)
    }
    fn advance(&mut self, step: &Step<'_>) -> Result<Record, MissionError> {
        Mission::advance(&mut self.0, step)
    }
    fn summary(&self) -> Record {
        Mission::summary(&self.0)
    }
}

/// Runs the mission, resuming from `rows` (none: from the start).
fn fly(rows: Vec<TraceRow>) -> Result<Outcome, SimError> {
    let mut mission = OneBattery::new();
    let solver = Backend::default_backend().solver().unwrap();
    Runner::new(&mut mission, solver.as_ref())
        .resume(rows)
        .run()
}

#[test]
fn a_run_resumed_before_at_and_after_a_depletion_ends_as_the_uninterrupted_one() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("resume_depletion");
    let mut writer = TraceWriter::create(&dir).unwrap();
    let mut mission = OneBattery::new();
    let solver = Backend::default_backend().solver().unwrap();
    let full = Runner::new(&mut mission, solver.as_ref())
        .observer(&mut writer)
        .run()
        .unwrap();
    let recorded = read_jsonl(&dir.join(JSONL_FILE)).unwrap();
    assert_eq!(recorded, full.rows);
    // The premise: UAV 2 runs out part way, and the run goes on without it.
    let out = full
        .rows
        .iter()
        .position(|r| !r.depleted.is_empty())
        .expect("UAV 2 runs out");
    assert_eq!(full.rows[out].depleted[0].uav, 2);
    assert_eq!(full.rows[out].uavs[2].battery_j, Some(0.0));
    assert!(out + 1 < full.rows.len());
    assert_eq!(full.summary.lifetime.depletions.len(), 1);

    for k in [0, 1, out, out + 1, full.rows.len()] {
        let resumed = fly(recorded[..k].to_vec()).unwrap();
        assert_eq!(
            without_times(&resumed.rows),
            without_times(&full.rows),
            "resumed at {k}"
        );
        // The recorded rows keep their solve times.
        assert_eq!(resumed.rows[..k], full.rows[..k]);
        assert_eq!(resumed.summary.lifetime, full.summary.lifetime, "at {k}");
        assert_eq!(resumed.summary.stop, full.summary.stop);
        assert_eq!(resumed.summary.energy_j, full.summary.energy_j);
        assert_eq!(resumed.summary.uavs, full.summary.uavs);
    }
}

#[test]
fn a_recorded_row_unlike_the_run_is_an_error_naming_it() {
    let full = fly(Vec::new()).unwrap();
    let mut rows = full.rows[..5].to_vec();
    rows[3].uavs[1].x_m += 1.0;
    let err = fly(rows).unwrap_err();
    assert!(
        matches!(&err, SimError::ResumeMismatch { interval: 3, field, .. } if field == "uavs[1].x_m"),
        "{err}"
    );

    // Twice the recorded flow on a link breaks flow conservation: the checker rejects the
    // recorded decision.
    let mut rows = full.rows[..5].to_vec();
    rows[2].links[0].packets *= 2.0;
    let err = fly(rows).unwrap_err();
    assert!(
        matches!(&err, SimError::ResumeMismatch { interval: 2, field, .. } if field == "decision"),
        "{err}"
    );

    // More rows than the mission has intervals.
    let mut rows = full.rows.clone();
    let mut extra = rows.last().unwrap().clone();
    extra.interval += 1;
    rows.push(extra);
    let err = fly(rows).unwrap_err();
    assert!(
        matches!(&err, SimError::ResumeMismatch { interval, .. } if *interval == full.rows.len()),
        "{err}"
    );
}
