//! Tracking intervals: the target a UAV may sense (srange, infocon) and the UAVs' motion over
//! the interval as a decision (uavdyn, yawcons, colcons). Every distance of a motion interval is
//! taken at the UAVs' end positions (docs/snapshot-format.md, "Tracking intervals").

use serde::{Deserialize, Serialize};

use crate::check::{exceeds, Constraint, Violation};
use crate::error::SnapshotError;
use crate::plan::Plan;
use crate::scenario::{Problem, Sensing, SensorChoice, Uav};

/// The logarithm of the information contribution pi_i (model.md, point 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InfoBase {
    /// Natural logarithm, as the paper writes it (`"ln"`).
    #[default]
    Ln,
    /// Base-10 logarithm (`"log10"`).
    Log10,
}

fn invalid(field: &str, problem: String) -> SnapshotError {
    SnapshotError::Invalid {
        field: field.into(),
        problem,
    }
}

fn require_finite(field: &str, v: f64) -> Result<(), SnapshotError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(field, format!("must be a finite number, got {v}")))
    }
}

impl InfoBase {
    /// The name used in snapshot files: `ln` or `log10`.
    pub fn name(self) -> &'static str {
        match self {
            InfoBase::Ln => "ln",
            InfoBase::Log10 => "log10",
        }
    }

    /// log_b(x) for this base b.
    pub fn log(self, x: f64) -> f64 {
        match self {
            InfoBase::Ln => x.ln(),
            InfoBase::Log10 => x.log10(),
        }
    }
}

/// The tracked target as the optimiser sees it during one interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// Where the tracker expects the target during the interval (the filter's prediction), m.
    pub position: [f64; 2],
    /// Sensing range r_s of (srange), m.
    pub sensing_range_m: f64,
    /// Distance-independent noise coefficient K of R_i = K d^kexp I (m^-kexp units of R).
    pub noise_coeff: f64,
    /// Exponent kexp of the distance in R_i = K d^kexp I (the paper's beta; dimensionless).
    pub noise_exponent: f64,
    /// Number of coordinates the observation matrix H observes (dimensionless, >= 1).
    pub observed_dims: usize,
    /// The logarithm of pi_i.
    pub information: InfoBase,
    /// Minimum information contribution pi_min of (infocon) (dimensionless).
    pub min_info: f64,
}

/// Distances below this are clipped in the information contribution, m (model.md, point 14).
pub const INFO_CLIP_M: f64 = 1.0;

impl Target {
    /// Information contribution pi(d) = dims * log_b(1 / (K max(d, 1 m)^kexp)) of one sensor at
    /// distance `d_m` (m) from the target (dimensionless).
    pub fn info_gain(&self, d_m: f64) -> f64 {
        let d = d_m.max(INFO_CLIP_M);
        self.observed_dims as f64
            * self
                .information
                .log(1.0 / (self.noise_coeff * d.powf(self.noise_exponent)))
    }

    /// Distance from `p` to the target, m.
    pub fn distance_m(&self, p: [f64; 2]) -> f64 {
        (p[0] - self.position[0]).hypot(p[1] - self.position[1])
    }

    /// Checks every field against its domain; the error names the field as a snapshot spells
    /// it (`target.sensing_range_m`, ...). The exponent must not be negative, so that pi_i never
    /// grows with the distance.
    pub fn validate(&self) -> Result<(), SnapshotError> {
        require_finite("target.position[0]", self.position[0])?;
        require_finite("target.position[1]", self.position[1])?;
        for (field, v, unit) in [
            ("target.sensing_range_m", self.sensing_range_m, "m"),
            (
                "target.noise_coeff",
                self.noise_coeff,
                "the coefficient K of R = K d^kexp",
            ),
        ] {
            require_finite(field, v)?;
            if v <= 0.0 {
                return Err(invalid(
                    field,
                    format!("must be greater than zero ({unit}), got {v}"),
                ));
            }
        }
        require_finite("target.noise_exponent", self.noise_exponent)?;
        if self.noise_exponent < 0.0 {
            return Err(invalid(
                "target.noise_exponent",
                format!(
                    "must be zero or positive (the noise must not shrink with the distance; the \
                     paper uses 2), got {}",
                    self.noise_exponent
                ),
            ));
        }
        if self.observed_dims == 0 {
            return Err(invalid(
                "target.observed_dims",
                "must be at least 1 (the number of coordinates H observes; the paper's H \
                 observes 2)"
                    .into(),
            ));
        }
        require_finite("target.min_info", self.min_info)
    }

    /// The sensor choice of UAVs at `positions`: each UAV's pi_i and whether it is within
    /// sensing range (srange).
    pub fn sensor_choice(&self, positions: &[[f64; 2]]) -> SensorChoice {
        SensorChoice {
            info_gain: positions
                .iter()
                .map(|&p| self.info_gain(self.distance_m(p)))
                .collect(),
            min_info: self.min_info,
            eligible: positions
                .iter()
                .map(|&p| self.distance_m(p) <= self.sensing_range_m)
                .collect(),
        }
    }
}

/// The limits of the UAVs' motion over one interval (yawcons, colcons).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionLimits {
    /// Speed range [v_min, v_max] of (yawcons), m/s.
    pub speed_mps: [f64; 2],
    /// Safety distance r_safe of (colcons): every pair at least this far apart, m.
    pub safety_m: f64,
    /// Communication range r_c of (colcons): every pair at most this far apart, m.
    pub comm_range_m: f64,
}

impl MotionLimits {
    /// Checks the limits; the error names the field as a snapshot spells it
    /// (`motion.speed_mps`, ...): 0 <= v_min <= v_max, 0 <= r_safe < r_c, all finite.
    pub fn validate(&self) -> Result<(), SnapshotError> {
        let [v_min, v_max] = self.speed_mps;
        if !(v_min.is_finite() && v_max.is_finite()) {
            return Err(invalid(
                "motion.speed_mps",
                format!("must be two finite numbers [v_min, v_max] in m/s, got [{v_min}, {v_max}]"),
            ));
        }
        if v_min < 0.0 {
            return Err(invalid(
                "motion.speed_mps",
                format!("v_min must be zero or positive (m/s), got {v_min}"),
            ));
        }
        if v_min > v_max {
            return Err(invalid(
                "motion.speed_mps",
                format!("is reversed: v_min = {v_min} m/s is above v_max = {v_max} m/s"),
            ));
        }
        require_finite("motion.safety_m", self.safety_m)?;
        if self.safety_m < 0.0 {
            return Err(invalid(
                "motion.safety_m",
                format!("must be zero or positive (m), got {}", self.safety_m),
            ));
        }
        require_finite("motion.comm_range_m", self.comm_range_m)?;
        if self.comm_range_m <= 0.0 {
            return Err(invalid(
                "motion.comm_range_m",
                format!("must be greater than zero (m), got {}", self.comm_range_m),
            ));
        }
        if self.comm_range_m <= self.safety_m {
            return Err(invalid(
                "motion.safety_m",
                format!(
                    "the safety distance {} m must be below the communication range \
                     `comm_range_m` = {} m, or no two UAVs can ever be placed",
                    self.safety_m, self.comm_range_m
                ),
            ));
        }
        Ok(())
    }

    /// Least and greatest distance a UAV flies in `h_s` (s): [h v_min, h v_max], m.
    pub fn reach_m(&self, h_s: f64) -> [f64; 2] {
        [h_s * self.speed_mps[0], h_s * self.speed_mps[1]]
    }
}

/// One UAV's motion over the interval: constant speed and heading (uavdyn).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// Speed v_i, m/s.
    pub speed_mps: f64,
    /// Heading psi_i, rad (counter-clockwise from the x axis).
    pub heading_rad: f64,
    /// End position p_i = q_i + h v_i (cos psi_i, sin psi_i), m.
    pub end_position: [f64; 2],
}

impl Motion {
    /// The motion from `start` at `speed_mps` (m/s) and `heading_rad` (rad) over `h_s` (s).
    pub fn fly(start: [f64; 2], speed_mps: f64, heading_rad: f64, h_s: f64) -> Motion {
        let step = h_s * speed_mps;
        Motion {
            speed_mps,
            heading_rad,
            end_position: [
                start[0] + step * heading_rad.cos(),
                start[1] + step * heading_rad.sin(),
            ],
        }
    }

    /// The motion that takes a UAV from `start` to `end` (m) in `h_s` (s).
    pub fn between(start: [f64; 2], end: [f64; 2], h_s: f64) -> Motion {
        let (dx, dy) = (end[0] - start[0], end[1] - start[1]);
        Motion {
            speed_mps: dx.hypot(dy) / h_s,
            heading_rad: dy.atan2(dx),
            end_position: end,
        }
    }
}

/// A tracking interval whose motion is a decision: the fleet at the start of the interval, the
/// target, and the motion limits. Only constructible through [`MotionProblem::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct MotionProblem {
    start: Problem,
    target: Target,
    limits: MotionLimits,
}

impl MotionProblem {
    /// The motion interval whose fleet, data type and radio are those of `start` (positions at
    /// the start of the interval; its sensors must be chosen, not fixed), with `target` and
    /// `limits`, both validated. The start's sensing becomes the target's sensor choice at the
    /// start positions ([`Problem::with_target`]).
    pub fn new(
        start: Problem,
        target: Target,
        limits: MotionLimits,
    ) -> Result<MotionProblem, SnapshotError> {
        if start.m() != 1 || !matches!(start.sensing(), Sensing::Choice(_)) {
            return Err(SnapshotError::Invalid {
                field: "target".into(),
                problem: "a tracking interval has exactly one data type and its sensors are \
                          chosen by the solver (no `sensors`, no `sensor_choice`)"
                    .into(),
            });
        }
        limits.validate()?;
        let start = start.with_target(target)?;
        Ok(MotionProblem {
            start,
            target,
            limits,
        })
    }

    /// The interval at its start positions (distances, gains and eligibility measured there).
    pub fn start(&self) -> &Problem {
        &self.start
    }

    /// The target of the interval.
    pub fn target(&self) -> &Target {
        &self.target
    }

    /// The motion limits of the interval.
    pub fn limits(&self) -> &MotionLimits {
        &self.limits
    }

    /// Number of UAVs n.
    pub fn n(&self) -> usize {
        self.start.n()
    }

    /// Decision interval h, s.
    pub fn interval_s(&self) -> f64 {
        self.start.radio().interval_s
    }

    /// The fixed-position problem with the UAVs at `ends` (m): every distance, pi_i and the
    /// sensing range measured there, batteries as at the start; it remembers the target.
    pub fn at(&self, ends: &[[f64; 2]]) -> Result<Problem, SnapshotError> {
        if ends.len() != self.n() {
            return Err(SnapshotError::Invalid {
                field: "motion".into(),
                problem: format!(
                    "{} end positions for a fleet of {} UAVs",
                    ends.len(),
                    self.n()
                ),
            });
        }
        let uavs: Vec<Uav> = self
            .start
            .uavs()
            .iter()
            .zip(ends)
            .map(|(u, &p)| Uav { position: p, ..*u })
            .collect();
        self.start
            .rebuilt(
                uavs,
                self.start.data_types().to_vec(),
                Sensing::Choice(self.target.sensor_choice(ends)),
                *self.start.radio(),
            )
            .map(|p| p.remembering(self.target))
    }
}

impl MotionProblem {
    /// Every motion constraint `motion` breaks: one motion per UAV (shape), the end position
    /// where speed and heading take the UAV over h (uavdyn), v_min <= v_i <= v_max (yawcons),
    /// r_safe <= |p_i - p_j| <= r_c for every pair at the end positions (colcons). Amounts in m
    /// or m/s, within the checker's relative tolerance.
    pub fn check_motion(&self, motion: &[Motion]) -> Vec<Violation> {
        let mut out = Vec::new();
        if motion.len() != self.n() {
            out.push(Violation {
                constraint: Constraint::PlanShape,
                uav: None,
                data_type: None,
                amount: motion.len().abs_diff(self.n()) as f64,
                unit: "",
                message: format!("{} motions for a fleet of {} UAVs", motion.len(), self.n()),
            });
            return out;
        }
        let h = self.interval_s();
        let [v_min, v_max] = self.limits.speed_mps;
        for (i, (m, u)) in motion.iter().zip(self.start.uavs()).enumerate() {
            let finite = m.speed_mps.is_finite()
                && m.heading_rad.is_finite()
                && m.end_position.iter().all(|c| c.is_finite());
            if !finite {
                out.push(Violation {
                    constraint: Constraint::Dynamics,
                    uav: Some(i),
                    data_type: None,
                    amount: f64::INFINITY,
                    unit: "m",
                    message: "speed, heading and end position must be finite numbers".into(),
                });
                continue;
            }
            let flown = Motion::fly(u.position, m.speed_mps, m.heading_rad, h);
            let off = (flown.end_position[0] - m.end_position[0])
                .hypot(flown.end_position[1] - m.end_position[1]);
            if exceeds(off, 0.0) {
                out.push(Violation {
                    constraint: Constraint::Dynamics,
                    uav: Some(i),
                    data_type: None,
                    amount: off,
                    unit: "m",
                    message: format!(
                        "speed {} m/s and heading {} rad end at ({}, {}), not at the stated \
                         ({}, {}): {off:e} m apart",
                        m.speed_mps,
                        m.heading_rad,
                        flown.end_position[0],
                        flown.end_position[1],
                        m.end_position[0],
                        m.end_position[1]
                    ),
                });
            }
            if exceeds(v_min, m.speed_mps) || exceeds(m.speed_mps, v_max) {
                let amount = (v_min - m.speed_mps).max(m.speed_mps - v_max);
                out.push(Violation {
                    constraint: Constraint::Speed,
                    uav: Some(i),
                    data_type: None,
                    amount,
                    unit: "m/s",
                    message: format!(
                        "speed {} m/s is outside [{v_min}, {v_max}] m/s",
                        m.speed_mps
                    ),
                });
            }
        }
        let MotionLimits {
            safety_m,
            comm_range_m,
            ..
        } = self.limits;
        for i in 0..motion.len() {
            for j in i + 1..motion.len() {
                let (a, b) = (motion[i].end_position, motion[j].end_position);
                let d = (a[0] - b[0]).hypot(a[1] - b[1]);
                if exceeds(safety_m, d) || exceeds(d, comm_range_m) {
                    out.push(Violation {
                        constraint: Constraint::Separation,
                        uav: Some(i),
                        data_type: None,
                        amount: (safety_m - d).max(d - comm_range_m),
                        unit: "m",
                        message: format!(
                            "UAVs {i} and {j} end {d} m apart, outside [r_safe, r_c] = \
                             [{safety_m}, {comm_range_m}] m"
                        ),
                    });
                }
            }
        }
        out
    }
}

/// One decision interval as a mission states it: positions fixed, or motion decided too.
#[derive(Debug, Clone, PartialEq)]
pub enum Interval {
    /// Positions are data (mapping, or a tracking interval without `motion`).
    Fixed(Problem),
    /// Each UAV's speed and heading are decided with the routing (tracking with `motion`).
    Moving(MotionProblem),
}

impl Interval {
    /// Number of UAVs n.
    pub fn n(&self) -> usize {
        self.start().n()
    }

    /// The interval at its start positions.
    pub fn start(&self) -> &Problem {
        match self {
            Interval::Fixed(p) => p,
            Interval::Moving(m) => m.start(),
        }
    }
}

/// One interval's decision: the routing plan and, for a motion interval, every UAV's motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// Sensors, links, flows and aggregators.
    pub plan: Plan,
    /// Per UAV, its motion over the interval (`None` when positions are fixed).
    pub motion: Option<Vec<Motion>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper_target(information: InfoBase) -> Target {
        Target {
            position: [0.0, 0.0],
            sensing_range_m: 200.0,
            noise_coeff: 1e-6,
            noise_exponent: 2.0,
            observed_dims: 2,
            information,
            min_info: 6.0,
        }
    }

    #[test]
    fn information_by_hand() {
        // At 100 m: R = 1e-6 * 1e4 = 1e-2, pi = 2 * ln(100) = 9.2103..., 2 * log10(100) = 4.
        let ln = paper_target(InfoBase::Ln);
        assert!((ln.info_gain(100.0) - 2.0 * 100f64.ln()).abs() < 1e-12);
        assert!((paper_target(InfoBase::Log10).info_gain(100.0) - 4.0).abs() < 1e-12);
        // Clipped at 1 m: 2 * ln(1e6) whatever the distance below.
        assert_eq!(ln.info_gain(0.0), ln.info_gain(1.0));
        // model.md point 3: one sensor within about 223 m gives pi >= 6 with ln
        // (2 ln(1 / (1e-6 d^2)) = 6 at d = e^(-1.5) * 1e3 = 223.13 m).
        assert!(ln.info_gain(223.0) > 6.0 && ln.info_gain(223.2) < 6.0);
    }

    #[test]
    fn flying_and_back() {
        let m = Motion::fly([10.0, 20.0], 20.0, std::f64::consts::FRAC_PI_2, 1.0);
        assert!((m.end_position[0] - 10.0).abs() < 1e-12);
        assert!((m.end_position[1] - 40.0).abs() < 1e-12);
        let back = Motion::between([10.0, 20.0], m.end_position, 1.0);
        assert!((back.speed_mps - 20.0).abs() < 1e-12);
        assert!((back.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}
