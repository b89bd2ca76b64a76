//! A mission defined only here, outside every crate of the workspace, flies through the runner:
//! two UAVs watch a fixed point and move by the optimiser's choice within a speed range (the
//! interval states `target` and `motion`), the runner solves and re-checks each decision and
//! hands it back, the mission moves its UAVs to the chosen end positions, and the trace carries
//! the motion and the mission's own columns and summary fields.

use std::path::PathBuf;

use uavflow_mission::{Column, Mission, MissionError, Record, Step};
use uavflow_model::{
    DataType, InfoBase, Interval, MotionLimits, MotionProblem, Problem, Radio, Sensing, Target, Uav,
};
use uavflow_sim::trace::{read_jsonl, read_summary, CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{Runner, StopReason, TraceWriter};
use uavflow_solvers::Backend;

/// The watched point, m.
const CENTRE: [f64; 2] = [300.0, 0.0];

/// Two UAVs that watch `CENTRE` for a number of 1 s intervals, flying where the optimiser says.
struct Watch {
    positions: Vec<[f64; 2]>,
    intervals_left: usize,
    flown_m: f64,
}

impl Watch {
    fn radius_m(p: [f64; 2]) -> f64 {
        (p[0] - CENTRE[0]).hypot(p[1] - CENTRE[1])
    }
}

impl Mission for Watch {
    fn name(&self) -> &str {
        "watch"
    }

    fn fleet_size(&self) -> usize {
        self.positions.len()
    }

    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![Some(10.0); self.positions.len()]
    }

    fn planned_intervals(&self) -> Option<usize> {
        Some(self.intervals_left)
    }

    fn decides_motion(&self) -> bool {
        true
    }

    fn columns(&self) -> Vec<Column> {
        (0..self.positions.len())
            .map(|i| Column::new(format!("uav{i}_radius_m"), "end distance to the centre, m"))
            .chain(std::iter::once(Column::new("sensors", "UAVs that sensed")))
            .collect()
    }

    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
        if self.intervals_left == 0 {
            return Ok(None);
        }
        let target = Target {
            position: CENTRE,
            sensing_range_m: 200.0,
            noise_coeff: 1e-6,
            noise_exponent: 2.0,
            observed_dims: 2,
            information: InfoBase::Ln,
            min_info: 6.0,
        };
        let uavs: Vec<Uav> = self
            .positions
            .iter()
            .zip(batteries_j)
            .map(|(&position, &battery_j)| Uav {
                position,
                battery_j,
                energy_weight: 1.0,
            })
            .collect();
        let start = Problem::new(
            uavs,
            [0.0, 0.0],
            vec![DataType {
                gamma: 0.7,
                sensing_rate: 5.0,
            }],
            Sensing::Choice(target.sensor_choice(&self.positions)),
            Radio::PAPER_TRACKING,
        )?;
        let limits = MotionLimits {
            speed_mps: [10.0, 30.0],
            safety_m: 50.0,
            comm_range_m: 500.0,
        };
        Ok(Some(Interval::Moving(MotionProblem::new(
            start, target, limits,
        )?)))
    }

    fn advance(&mut self, step: &Step<'_>) -> Result<Record, MissionError> {
        let motion = step
            .decision
            .motion
            .as_ref()
            .ok_or("a motion interval came back without motion")?;
        let mut record = Record::new();
        for (p, m) in self.positions.iter_mut().zip(motion) {
            self.flown_m += (m.end_position[0] - p[0]).hypot(m.end_position[1] - p[1]);
            *p = m.end_position;
        }
        for (i, p) in self.positions.iter().enumerate() {
            record.push(format!("uav{i}_radius_m"), Watch::radius_m(*p));
        }
        let sensors: Vec<usize> = (0..self.positions.len())
            .filter(|&i| !step.decision.plan.sensors[i].is_empty())
            .collect();
        record.push("sensors", sensors);
        self.intervals_left -= 1;
        Ok(record)
    }

    fn summary(&self) -> Record {
        let mut r = Record::new();
        r.push("flown_m", self.flown_m);
        r
    }
}

#[test]
fn a_mission_of_its_own_with_motion_runs_through_the_runner() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("custom_mission");
    // Both start 150 m from the centre, 212 m apart, 150 m and 335 m from the base.
    let mut mission = Watch {
        positions: vec![[150.0, 0.0], [300.0, 150.0]],
        intervals_left: 4,
        flown_m: 0.0,
    };
    let solver = Backend::default_backend().solver().unwrap();
    let mut writer = TraceWriter::create(&dir).unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .observer(&mut writer)
        .run()
        .unwrap();
    assert_eq!(outcome.summary.stop, StopReason::MissionComplete);
    assert_eq!(outcome.rows.len(), 4);

    // Each interval starts where the optimiser's motion of the last one ended, every speed is
    // within [10, 30] m/s, and the end positions keep 50 m <= |p_0 - p_1| <= 500 m.
    let mut start = [[150.0, 0.0], [300.0, 150.0]];
    for row in &outcome.rows {
        let mut ends = Vec::new();
        for (i, u) in row.uavs.iter().enumerate() {
            assert_eq!([u.x_m, u.y_m], start[i], "interval {}", row.interval);
            let m = u.motion.expect("every UAV's motion is in the trace");
            assert!((10.0 - 1e-9..=30.0 + 1e-9).contains(&m.speed_mps));
            let flown = (m.end_x_m - u.x_m).hypot(m.end_y_m - u.y_m);
            assert!((flown - m.speed_mps).abs() < 1e-6, "h = 1 s: flown = v");
            ends.push([m.end_x_m, m.end_y_m]);
        }
        let apart = (ends[0][0] - ends[1][0]).hypot(ends[0][1] - ends[1][1]);
        assert!((50.0 - 1e-6..=500.0 + 1e-6).contains(&apart));
        // The mission's own columns: the end radius it recorded is the trace's end position's.
        for (i, e) in ends.iter().enumerate() {
            let r = row.mission.get(&format!("uav{i}_radius_m")).unwrap();
            assert!((r.as_f64().unwrap() - Watch::radius_m(*e)).abs() < 1e-9);
        }
        // At least one sensor, within 200 m of the centre at its end position (srange).
        let sensors = row.mission.get("sensors").unwrap().as_array().unwrap();
        assert!(!sensors.is_empty());
        for s in sensors {
            let i = s.as_u64().unwrap() as usize;
            assert!(Watch::radius_m(ends[i]) <= 200.0 + 1e-6);
        }
        start = [ends[0], ends[1]];
    }

    // The files: motion and mission columns in the CSV, the mission object in JSON Lines, the
    // mission's summary fields in summary.json.
    let csv = std::fs::read_to_string(dir.join(CSV_FILE)).unwrap();
    let header = csv.lines().next().unwrap();
    for col in [
        "uav0_speed_mps",
        "uav0_heading_rad",
        "uav1_end_x_m",
        "uav1_end_y_m",
        "uav0_radius_m",
        "uav1_radius_m",
        "sensors",
    ] {
        assert!(header.split(',').any(|h| h == col), "{col} missing");
    }
    let width = header.split(',').count();
    assert!(csv.lines().skip(1).all(|l| l.split(',').count() == width));
    let rows = read_jsonl(&dir.join(JSONL_FILE)).unwrap();
    assert_eq!(rows.len(), 4);
    assert!(rows
        .iter()
        .all(|r| r.mission.get("uav1_radius_m").is_some()));
    let summary = read_summary(&dir.join(SUMMARY_FILE)).unwrap();
    assert!(summary.info.decides_motion);
    let flown = summary.mission.get("flown_m").unwrap().as_f64().unwrap();
    // Two UAVs, four intervals, at least 10 m each per interval.
    assert!(flown >= 80.0 - 1e-6, "{flown}");
}

/// One UAV 100 m north of the base that decides itself: it senses and sends straight to the
/// base every interval (a rule, not the optimiser), until its battery runs out.
struct DirectRule {
    battery_j: f64,
}

impl Mission for DirectRule {
    fn name(&self) -> &str {
        "direct-rule"
    }

    fn fleet_size(&self) -> usize {
        1
    }

    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![Some(self.battery_j)]
    }

    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
        let problem = Problem::new(
            vec![Uav {
                position: [0.0, 100.0],
                battery_j: batteries_j[0],
                energy_weight: 1.0,
            }],
            [0.0, 0.0],
            vec![DataType {
                gamma: 0.7,
                sensing_rate: 5.0,
            }],
            Sensing::Fixed(vec![vec![0]]),
            Radio::PAPER_TRACKING,
        )?;
        Ok(Some(Interval::Fixed(problem)))
    }

    fn decide(
        &mut self,
        interval: &Interval,
    ) -> Result<Option<uavflow_model::Decision>, MissionError> {
        Ok(Some(uavflow_model::Decision {
            plan: uavflow_model::baseline_plan(interval.start()),
            motion: None,
        }))
    }

    fn advance(&mut self, _step: &Step<'_>) -> Result<Record, MissionError> {
        Ok(Record::new())
    }
}

#[test]
fn a_missions_own_rule_is_checked_and_stops_when_its_battery_runs_out() {
    // Each interval: 5 packets * 1024 bit * (50 + 45 + 0.1 * 100^2) nJ/bit = 5.6064 mJ. With
    // 12 mJ, intervals 0 and 1 fly (11.2128 mJ), interval 2 needs 5.6064 mJ with 0.7872 mJ left.
    let mut mission = DirectRule { battery_j: 12e-3 };
    let solver = Backend::default_backend().solver().unwrap();
    let outcome = Runner::new(&mut mission, solver.as_ref()).run().unwrap();
    assert_eq!(outcome.rows.len(), 2);
    assert!(outcome.rows.iter().all(|r| r.status == "rule"));
    match outcome.summary.stop {
        StopReason::BatteryDepleted {
            interval,
            uav,
            needed_j,
            left_j,
        } => {
            assert_eq!((interval, uav), (2, 0));
            assert!((needed_j - 5.6064e-3).abs() < 1e-12, "{needed_j}");
            assert!((left_j - 0.7872e-3).abs() < 1e-12, "{left_j}");
        }
        other => panic!("{other:?}"),
    }
}
