//! The state of a mapping mission between decision intervals: every UAV's kinematic state and
//! progress through its lanes, the decision problem of the current interval, and the flight
//! over one interval.
//!
//! Conventions (documented choices where the paper is silent):
//! - Every UAV starts at the start waypoint of its first lane, heading along it.
//! - A UAV switches to its next lane when its along-track progress reaches the lane's end, that
//!   is when it crosses the line through the end waypoint perpendicular to the lane.
//! - A UAV senses in every interval that starts before it has finished its last lane (turns
//!   between lanes included). A finished UAV (or one without lanes, when there are more UAVs
//!   than lanes) loiters on a circle at the turn-rate limit, senses nothing, and can still
//!   relay; the mission is complete when every UAV has finished.
//! - Positions and the sensor assignment of an interval are those at its start.

use uavflow_model::{DataType, Problem, Sensing, Uav};
use uavflow_protocols::Ruled;

use crate::config::MappingConfig;
use crate::error::MappingError;
use crate::guidance::{Line, VectorField};
use crate::kinematics::Unicycle;
use crate::lanes::LanePlan;
use crate::sensing::Assignment;

/// One UAV: its state, its route as lines, and how far along the route it is.
#[derive(Debug, Clone, PartialEq)]
struct Track {
    body: Unicycle,
    lines: Vec<Line>,
    leg: usize,
}

impl Track {
    fn line(&self) -> Option<&Line> {
        self.lines.get(self.leg)
    }
}

/// A mapping mission in progress.
#[derive(Debug, Clone, PartialEq)]
pub struct Survey {
    config: MappingConfig,
    plan: LanePlan,
    field: VectorField,
    tracks: Vec<Track>,
    interval: usize,
    steps_per_interval: usize,
    step_s: f64,
    planned_intervals: usize,
    /// The strategy's protocol (`None` for the optimiser), set up by the mission's start.
    pub(crate) protocol: Option<Ruled>,
    /// Why this interval's protocol plan was replaced by the direct one, if it was.
    pub(crate) fallback: Option<String>,
}

impl Survey {
    /// Validates `config`, lays out the lanes, puts every UAV at the start of its first lane and
    /// flies the mission once without solving (cheap) to know how many intervals it takes.
    pub fn new(config: MappingConfig) -> Result<Survey, MappingError> {
        config.validate()?;
        let n = config.uavs;
        let plan = LanePlan::new(
            config.region.length_m,
            config.region.width_m,
            config.lane_spacing_m(),
            n,
        );
        let mut tracks = Vec::with_capacity(n);
        for i in 0..n {
            let mut lines = Vec::new();
            for &leg in plan.route(i) {
                let (a, b) = plan.waypoints(leg);
                let line = Line::new(a, b).ok_or_else(|| {
                    MappingError::invalid("region.width_m", "lanes of zero length cannot be flown")
                })?;
                lines.push(line);
            }
            let body = match (plan.route(i).first(), lines.first()) {
                (Some(&leg), Some(line)) => Unicycle {
                    position: plan.waypoints(leg).0,
                    heading_rad: line.course_rad(),
                    speed_m_s: config.speed_m_s,
                },
                _ => Unicycle {
                    position: config.base_positions()[0],
                    heading_rad: 0.0,
                    speed_m_s: config.speed_m_s,
                },
            };
            tracks.push(Track {
                body,
                lines,
                leg: 0,
            });
        }
        let h = config.radio.interval_s;
        let steps_per_interval = (h / config.guidance.step_s).ceil().max(1.0) as usize;
        let mut mission = Survey {
            field: VectorField::new(&config.guidance),
            config,
            plan,
            tracks,
            interval: 0,
            steps_per_interval,
            step_s: h / steps_per_interval as f64,
            planned_intervals: 0,
            protocol: None,
            fallback: None,
        };
        mission.planned_intervals = mission.dry_run()?;
        Ok(mission)
    }

    /// Flies a copy of the mission to its end; the number of intervals, or an error when the
    /// fleet is still flying after ten times the straight-line flight time plus an hour.
    fn dry_run(&self) -> Result<usize, MappingError> {
        let c = &self.config;
        let longest_m = self
            .tracks
            .iter()
            .map(|t| {
                t.lines.iter().map(Line::length_m).sum::<f64>()
                    + t.lines.len() as f64 * c.uavs as f64 * c.lane_spacing_m()
            })
            .fold(0.0, f64::max);
        let limit_s = 10.0 * longest_m / c.speed_m_s + 3600.0;
        let mut copy = self.clone();
        while !copy.is_complete() {
            if copy.time_s() > limit_s {
                return Err(MappingError::NeverFinishes {
                    simulated_s: copy.time_s(),
                    hint: format!(
                        "the turn radius v / omega_max = {:.1} m may be too large for lanes \
                         {:.1} m apart; raise guidance.max_turn_rate_rad_s",
                        c.speed_m_s / c.guidance.max_turn_rate_rad_s,
                        c.lane_spacing_m()
                    ),
                });
            }
            copy.advance();
        }
        Ok(copy.interval - self.interval)
    }

    /// The (validated) configuration.
    pub fn config(&self) -> &MappingConfig {
        &self.config
    }

    /// The lanes and every UAV's route.
    pub fn lanes(&self) -> &LanePlan {
        &self.plan
    }

    /// The vector field the UAVs follow.
    pub fn field(&self) -> &VectorField {
        &self.field
    }

    /// Intervals flown so far, k.
    pub fn interval(&self) -> usize {
        self.interval
    }

    /// Mission time at the start of the current interval, k h, s.
    pub fn time_s(&self) -> f64 {
        self.interval as f64 * self.config.radio.interval_s
    }

    /// Integration step actually used, s (the largest step not above `guidance.step_s` that
    /// divides h).
    pub fn step_s(&self) -> f64 {
        self.step_s
    }

    /// Total intervals of the mission from its start, as flown by the dry run at construction.
    pub fn planned_intervals(&self) -> usize {
        self.planned_intervals
    }

    /// The kinematic state of UAV `i`, if it exists.
    pub fn uav(&self, i: usize) -> Option<&Unicycle> {
        self.tracks.get(i).map(|t| &t.body)
    }

    /// Positions of all UAVs, m.
    pub fn positions(&self) -> Vec<[f64; 2]> {
        self.tracks.iter().map(|t| t.body.position).collect()
    }

    /// Lane number kappa (1-based) UAV `i` is flying, `None` once it has finished.
    pub fn lane_of(&self, i: usize) -> Option<usize> {
        let t = self.tracks.get(i)?;
        self.plan
            .route(i)
            .get(t.leg)
            .map(|leg| self.plan.lanes()[leg.lane].kappa)
    }

    /// Whether UAV `i` is still surveying (has lanes left).
    pub fn is_surveying(&self, i: usize) -> bool {
        self.tracks.get(i).is_some_and(|t| t.line().is_some())
    }

    /// Whether every UAV has finished its lanes.
    pub fn is_complete(&self) -> bool {
        self.tracks.iter().all(|t| t.line().is_none())
    }

    /// The data types and sensors of the current interval.
    pub fn assignment(&self) -> Assignment {
        let sensing: Vec<bool> = (0..self.tracks.len())
            .map(|i| self.is_surveying(i))
            .collect();
        Assignment::new(
            self.config.data_types,
            &self.positions(),
            &sensing,
            self.config.overlap_factor,
            self.config.sensing_range_m,
        )
    }

    /// The decision problem of the current interval with remaining energies `batteries_j`
    /// (J per UAV; `None` or a missing entry: no limit), or `None` once the mission is complete.
    pub fn problem(&self, batteries_j: &[Option<f64>]) -> Result<Option<Problem>, MappingError> {
        if self.is_complete() {
            return Ok(None);
        }
        let c = &self.config;
        let assignment = self.assignment();
        let data_type = DataType {
            gamma: c.gamma_value(),
            sensing_rate: c.sensing_rate_packets,
        };
        let uavs = self
            .tracks
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let battery_j = batteries_j.get(i).copied().flatten();
                Uav {
                    position: t.body.position,
                    battery_j,
                    energy_weight: c.strategy.energy_weight(c.battery_j, battery_j),
                }
            })
            .collect();
        // A UAV out of energy (0 J left) no longer senses; a data type only it sensed is gone,
        // and the others are numbered again in order.
        let out = |i: usize| {
            batteries_j
                .get(i)
                .copied()
                .flatten()
                .is_some_and(|b| b <= 0.0)
        };
        let mut sensors = assignment.sensors(c.uavs);
        for (i, s) in sensors.iter_mut().enumerate() {
            if out(i) {
                s.clear();
            }
        }
        let mut kept = 0;
        let renumber: Vec<Option<usize>> = (0..assignment.types())
            .map(|z| {
                sensors.iter().any(|s| s.contains(&z)).then(|| {
                    kept += 1;
                    kept - 1
                })
            })
            .collect();
        for s in &mut sensors {
            *s = s.iter().filter_map(|&z| renumber[z]).collect();
        }
        if kept == 0 {
            return Err(MappingError::NoSensorLeft {
                interval: self.interval,
            });
        }
        let problem = c.problem(uavs, vec![data_type; kept], Sensing::Fixed(sensors))?;
        Ok(Some(problem))
    }

    /// Flies every UAV through one decision interval h and counts it.
    pub fn advance(&mut self) {
        for _ in 0..self.steps_per_interval {
            for t in &mut self.tracks {
                step_track(t, &self.field, self.step_s);
            }
        }
        self.interval += 1;
    }
}

/// One integration step of one UAV: switch lanes at the end waypoint, follow the field (or
/// loiter at the turn-rate limit once finished), move.
fn step_track(t: &mut Track, field: &VectorField, dt: f64) {
    if let Some(line) = t.line() {
        if line.along_track_m(t.body.position) >= line.length_m() {
            t.leg += 1;
        }
    }
    let omega = match t.line() {
        Some(line) => field.turn_rate_rad_s(line, &t.body),
        None => field.max_turn_rate_rad_s(),
    };
    t.body.step(omega, dt);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> MappingConfig {
        MappingConfig {
            region: crate::config::Region {
                length_m: 600.0,
                width_m: 300.0,
            },
            ..MappingConfig::default()
        }
    }

    #[test]
    fn starts_at_the_bottom_of_lanes_one_to_three() {
        let m = Survey::new(small()).unwrap();
        assert_eq!(m.positions(), vec![[0.0, 0.0], [100.0, 0.0], [200.0, 0.0]]);
        assert_eq!(m.lane_of(0), Some(1));
        let p = m.problem(&[]).unwrap().unwrap();
        assert_eq!(p.m(), 2);
    }

    #[test]
    fn the_mission_ends_and_the_dry_run_counts_its_intervals() {
        let mut m = Survey::new(small()).unwrap();
        let planned = m.planned_intervals();
        // 7 lanes, UAV 0 flies lanes 1, 4, 7: three 300 m lanes and two 300 m transits at
        // 10 m/s is at least 150 s, 30 intervals of 5 s.
        assert!((30..60).contains(&planned), "{planned}");
        let mut k = 0;
        while m.problem(&[]).unwrap().is_some() {
            m.advance();
            k += 1;
        }
        assert_eq!(k, planned);
        assert!(m.is_complete());
    }

    #[test]
    fn too_slow_a_turn_is_reported_not_looped() {
        let mut c = small();
        c.guidance.max_turn_rate_rad_s = 1e-4;
        c.guidance.sliding_gain_rad_s = 1e-4;
        assert!(matches!(
            Survey::new(c),
            Err(MappingError::NeverFinishes { .. })
        ));
    }
}
