//! The paper's tracking mission as a [`Mission`]: every interval h the fleet plans against the
//! filter's prediction of the target (never the truth), the decision fixes the sensors, the
//! routing and each UAV's motion, the chosen sensors measure the true target from their end
//! positions (R_i at the true distance), and the filter fuses the measurements (R_i at the
//! distance to its prediction) and predicts the next interval.
//!
//! Timeline of interval k (k = 0, 1, ...): the truth is X_0(k + 1) in the paper's numbering
//! (the start (20, 20, 10, 15) at k = 0), the filter holds hat q(k+1|k) (hat q(1|0) = 0 at
//! k = 0), the interval's target position is the filter's predicted position; after the
//! decision the sensors measure, the filter estimates hat q(k+1|k+1), then predicts, and the
//! truth moves by F_0 (with w_0 when seeded).

use uavflow_mission::{Column, Mission, MissionError, Record, Step};
use uavflow_model::{
    direct_plan, evaluate, Decision, Interval, Motion, MotionLimits, MotionProblem, Problem,
    Sensing, Target, Uav,
};

use crate::config::{ProcessNoise, Strategy, TrackingConfig};
use crate::error::TrackingError;
use crate::filter::InformationFilter;
use crate::history::{History, IntervalHistory};
use crate::pursuit::{pursue_fleet, STANDOFF_OF_RANGE};
use crate::rng::Rng;
use crate::sensor::{distance_m, SensorModel};
use crate::target::{State, StateMatrix, TargetModel, TargetTruth, TruthNoise};
use uavflow_protocols::Ruled;

/// Two-sided 95 % band of the mean of `runs` independent chi-square(`dof`) values, by the
/// Wilson-Hilferty approximation of the chi-square(dof * runs) quantiles (within 0.5 % of the
/// exact quantiles for dof * runs >= 20).
pub fn nees_band(dof: usize, runs: usize) -> [f64; 2] {
    let k = (dof * runs) as f64;
    let z = 1.959_963_984_540_054;
    let q = |z: f64| k * (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt()).powi(3);
    [q(-z) / runs as f64, q(z) / runs as f64]
}

/// Running sums over the finished intervals, for the summary.
#[derive(Debug, Clone, Default, PartialEq)]
struct Totals {
    intervals: usize,
    squared_error_m2: f64,
    nees: f64,
    met_min_info: usize,
    baseline_b_j: f64,
    energy_j: f64,
    sensed: Vec<usize>,
}

/// A tracking mission in progress.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracker {
    config: TrackingConfig,
    model: TargetModel,
    sensor: SensorModel,
    truth: TargetTruth,
    filter: InformationFilter,
    rng: Rng,
    positions: Vec<[f64; 2]>,
    interval: usize,
    totals: Totals,
    history: History,
    /// The strategy's protocol (`None` for the optimiser), set up by [`Mission::start`].
    protocol: Option<Ruled>,
    /// Why this interval's protocol plan was replaced by the direct one, if it was.
    fallback: Option<String>,
}

impl Tracker {
    /// Validates `config` and sets the mission at its start: UAVs at their start positions, the
    /// truth at `target_start`, the filter at the paper's hat q(1|0) = 0, Q(1|0) = I.
    pub fn new(config: TrackingConfig) -> Result<Tracker, TrackingError> {
        config.validate()?;
        let h = config.radio.interval_s;
        let q0 = StateMatrix::from_diagonal(&State::from(config.process_noise_diag));
        let model = TargetModel::constant_velocity(h, q0)?;
        let sensor = SensorModel {
            noise_coeff: config.noise_coeff,
            noise_exponent: config.noise_exponent,
            observed_dims: 2,
        };
        sensor.validate()?;
        let noise = match config.process_noise {
            ProcessNoise::Seeded => TruthNoise::Sampled,
            ProcessNoise::Off => TruthNoise::Off,
        };
        let truth = TargetTruth::new(State::from(config.target_start), noise)?;
        let history = History::new(
            config.base_positions(),
            config.uavs_m.clone(),
            vec![config.battery_j; config.uavs_m.len()],
            h,
        );
        Ok(Tracker {
            history,
            positions: config.uavs_m.clone(),
            totals: Totals {
                sensed: vec![0; config.uavs_m.len()],
                ..Totals::default()
            },
            config,
            model,
            sensor,
            truth,
            filter: InformationFilter::paper(),
            rng: Rng::seed_from_u64(0),
            interval: 0,
            protocol: None,
            fallback: None,
        })
    }

    /// The (validated) configuration.
    pub fn config(&self) -> &TrackingConfig {
        &self.config
    }

    /// The UAVs' positions at the start of the current interval, m.
    pub fn positions(&self) -> &[[f64; 2]] {
        &self.positions
    }

    /// Every finished interval so far (truth, estimate, covariance, UAV positions, sensors,
    /// batteries), for the mission's figures.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// The target's true state now.
    pub fn truth(&self) -> &TargetTruth {
        &self.truth
    }

    /// The filter (holding its prediction for the current interval).
    pub fn filter(&self) -> &InformationFilter {
        &self.filter
    }

    /// The target as the optimiser sees it in the current interval: at the filter's prediction.
    pub fn target(&self) -> Target {
        Target {
            position: self.filter.position_m(),
            sensing_range_m: self.config.sensing_range_m,
            noise_coeff: self.config.noise_coeff,
            noise_exponent: self.config.noise_exponent,
            observed_dims: 2,
            information: self.config.information.into(),
            min_info: self.config.min_info,
        }
    }

    /// The motion limits of every interval.
    pub fn limits(&self) -> MotionLimits {
        MotionLimits {
            speed_mps: self.config.speed_mps,
            safety_m: self.config.safety_m,
            comm_range_m: self.config.comm_range_m,
        }
    }

    /// The current interval with remaining energies `batteries_j` (J per UAV).
    pub fn motion_problem(
        &self,
        batteries_j: &[Option<f64>],
    ) -> Result<MotionProblem, MissionError> {
        let c = &self.config;
        let target = self.target();
        let uavs: Vec<Uav> = self
            .positions
            .iter()
            .enumerate()
            .map(|(i, &position)| {
                let battery_j = batteries_j.get(i).copied().flatten();
                Uav {
                    position,
                    battery_j,
                    energy_weight: c.strategy.energy_weight(c.battery_j, battery_j),
                }
            })
            .collect();
        let data_types = vec![uavflow_model::DataType {
            gamma: c.gamma,
            sensing_rate: c.sensing_rate_packets,
        }];
        let sensing = Sensing::Choice(target.sensor_choice(&self.positions));
        let start = match &c.bases_m {
            Some(bases) => {
                Problem::new_with_bases(uavs, bases.clone(), data_types, sensing, c.radio)?
            }
            None => Problem::new(uavs, c.base_m, data_types, sensing, c.radio)?,
        }
        .with_target(target)?;
        Ok(MotionProblem::new(start, target, self.limits())?)
    }

    /// A protocol's decision for `interval`: every UAV's pursuit motion, every UAV within
    /// sensing range at its end position sensing, and the protocol's routing there (the direct
    /// plan when it breaks a constraint).
    fn pursuit(
        &mut self,
        interval: &MotionProblem,
        protocol: &mut Ruled,
    ) -> Result<Decision, MissionError> {
        let h = interval.interval_s();
        let t = interval.target().position;
        let standoff = STANDOFF_OF_RANGE * self.config.sensing_range_m;
        let c = &self.config;
        let motion: Vec<Motion> = pursue_fleet(
            &self.positions,
            t,
            standoff,
            c.speed_mps,
            h,
            c.safety_m,
            c.comm_range_m,
        );
        let ends: Vec<[f64; 2]> = motion.iter().map(|m| m.end_position).collect();
        let at = interval.at(&ends)?;
        let ruled = protocol.plan(self.interval, &at);
        self.fallback = ruled.fallback;
        Ok(Decision {
            plan: ruled.plan,
            motion: Some(motion),
        })
    }
}

impl Mission for Tracker {
    fn name(&self) -> &str {
        "tracking"
    }

    fn fleet_size(&self) -> usize {
        self.positions.len()
    }

    fn initial_batteries_j(&self) -> Vec<Option<f64>> {
        vec![self.config.battery_j; self.positions.len()]
    }

    fn planned_intervals(&self) -> Option<usize> {
        Some(self.config.intervals)
    }

    fn decides_motion(&self) -> bool {
        true
    }

    fn columns(&self) -> Vec<Column> {
        [
            (
                "predicted_x_m",
                "target position planned against (the prediction), x, m",
            ),
            (
                "predicted_y_m",
                "target position planned against (the prediction), y, m",
            ),
            ("truth_x_m", "true target position, x, m"),
            ("truth_y_m", "true target position, y, m"),
            (
                "estimate_x_m",
                "estimated target position after the interval, x, m",
            ),
            (
                "estimate_y_m",
                "estimated target position after the interval, y, m",
            ),
            ("error_m", "distance from estimate to truth, m"),
            (
                "position_cov_trace_m2",
                "trace of the position covariance, m^2",
            ),
            (
                "nees",
                "normalised estimation error squared of the 4-D state",
            ),
            (
                "information",
                "sum of the chosen sensors' pi_i at the end positions",
            ),
            ("met_min_info", "whether the information reached pi_min"),
            ("sensors", "UAVs that sensed"),
            (
                "baseline_b_j",
                "the plan's own sensors straight to the nearest base, same positions, J",
            ),
            (
                "fallback",
                "why the protocol's plan was replaced by the direct one; empty when it was not",
            ),
        ]
        .into_iter()
        .map(|(n, d)| Column::new(n, d))
        .collect()
    }

    fn start(&mut self, seed: u64) -> Result<(), MissionError> {
        self.rng = Rng::seed_from_u64(seed);
        self.protocol = match self.config.strategy {
            Strategy::Optimal | Strategy::OptimalLifetime => None,
            s => Some(Ruled::with_head_probability(
                s,
                seed,
                self.config.head_probability,
            )?),
        };
        Ok(())
    }

    fn interval(&mut self, batteries_j: &[Option<f64>]) -> Result<Option<Interval>, MissionError> {
        if self.interval >= self.config.intervals {
            return Ok(None);
        }
        Ok(Some(Interval::Moving(self.motion_problem(batteries_j)?)))
    }

    fn decide(&mut self, interval: &Interval) -> Result<Option<Decision>, MissionError> {
        self.fallback = None;
        let Some(mut protocol) = self.protocol.take() else {
            return Ok(None);
        };
        let decided = match interval {
            Interval::Moving(m) => self.pursuit(m, &mut protocol).map(Some),
            Interval::Fixed(_) => Err("the tracking mission states motion intervals only".into()),
        };
        self.protocol = Some(protocol);
        decided
    }

    fn advance(&mut self, step: &Step<'_>) -> Result<Record, MissionError> {
        let problem = step.problem;
        let plan = &step.decision.plan;
        let predicted = self.filter.position_m();
        let ends: Vec<[f64; 2]> = problem.uavs().iter().map(|u| u.position).collect();
        let chosen: Vec<usize> = (0..ends.len())
            .filter(|&i| !plan.sensors[i].is_empty())
            .collect();
        let mut observations = Vec::with_capacity(chosen.len());
        for &i in &chosen {
            let z = self
                .sensor
                .measure(ends[i], self.truth.state(), &mut self.rng)?;
            observations.push(self.sensor.observation(z, ends[i], predicted)?);
        }
        self.filter.fuse(&observations)?;
        let truth = *self.truth.state();
        let estimate = self.filter.position_m();
        let error = distance_m(estimate, [truth[0], truth[1]]);
        let nees = self.filter.nees(&truth);
        let information = match problem.sensing() {
            Sensing::Choice(c) => chosen.iter().map(|&i| c.info_gain[i]).sum::<f64>(),
            Sensing::Fixed(_) => 0.0,
        };
        let met = information >= self.config.min_info - 1e-9 * self.config.min_info.abs().max(1.0);
        let baseline_b = evaluate(problem, &direct_plan(problem, plan.sensors.clone())).energy_j;

        let mut r = Record::new();
        r.push("predicted_x_m", predicted[0]);
        r.push("predicted_y_m", predicted[1]);
        r.push("truth_x_m", truth[0]);
        r.push("truth_y_m", truth[1]);
        r.push("estimate_x_m", estimate[0]);
        r.push("estimate_y_m", estimate[1]);
        r.push("error_m", error);
        r.push(
            "position_cov_trace_m2",
            self.filter.position_covariance_trace(),
        );
        r.push("nees", nees);
        r.push("information", information);
        r.push("met_min_info", met);
        r.push("sensors", chosen.clone());
        r.push("baseline_b_j", baseline_b);
        r.push("fallback", self.fallback.take().unwrap_or_default());

        let t = &mut self.totals;
        t.intervals += 1;
        t.squared_error_m2 += error * error;
        t.nees += nees;
        t.met_min_info += usize::from(met);
        t.baseline_b_j += baseline_b;
        t.energy_j += step.evaluation.energy_j;
        for &i in &chosen {
            t.sensed[i] += 1;
        }

        let p = self.filter.covariance();
        self.history.intervals.push(IntervalHistory {
            interval: step.interval,
            predicted_m: predicted,
            truth_m: [truth[0], truth[1]],
            estimate_m: estimate,
            position_covariance_m2: [[p[(0, 0)], p[(0, 1)]], [p[(1, 0)], p[(1, 1)]]],
            starts_m: self.positions.clone(),
            ends_m: ends.clone(),
            sensed: (0..ends.len()).map(|i| chosen.contains(&i)).collect(),
            energy_j: step.evaluation.uavs.iter().map(|e| e.energy_j).collect(),
            battery_after_j: problem
                .uavs()
                .iter()
                .zip(&step.evaluation.uavs)
                .map(|(u, e)| u.battery_j.map(|b| (b - e.energy_j).max(0.0)))
                .collect(),
        });

        self.filter.predict(&self.model)?;
        self.truth.advance(&self.model, &mut self.rng);
        self.positions = ends;
        self.interval += 1;
        Ok(r)
    }

    fn summary(&self) -> Record {
        let t = &self.totals;
        let k = t.intervals.max(1) as f64;
        let band = nees_band(4, t.intervals.max(1));
        let mut r = Record::new();
        r.push("strategy", self.config.strategy.name());
        r.push("information_log", self.config.information.name());
        r.push("position_rmse_m", (t.squared_error_m2 / k).sqrt());
        r.push("nees_mean", t.nees / k);
        r.push("nees_band_95", vec![band[0], band[1]]);
        r.push("met_min_info_share", t.met_min_info as f64 / k);
        r.push("baseline_b_j", t.baseline_b_j);
        r.push(
            "normalised_b",
            if t.baseline_b_j > 0.0 {
                t.energy_j / t.baseline_b_j
            } else {
                1.0
            },
        );
        r.push("sensor_intervals", t.sensed.clone());
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nees_band_is_near_the_exact_chi_square_quantiles() {
        // chi2(200) quantiles 0.025 / 0.975: 162.728 and 241.058 (tables), over 50 runs.
        let [lo, hi] = nees_band(4, 50);
        assert!((lo - 162.728 / 50.0).abs() < 0.005 * lo, "{lo}");
        assert!((hi - 241.058 / 50.0).abs() < 0.005 * hi, "{hi}");
        // chi2(40): 24.433 and 59.342, over 10 steps.
        let [lo, hi] = nees_band(4, 10);
        assert!((lo - 2.4433).abs() < 0.01 * lo && (hi - 5.9342).abs() < 0.01 * hi);
    }

    #[test]
    fn the_first_interval_plans_against_the_papers_first_prediction() {
        let t = Tracker::new(TrackingConfig::default()).unwrap();
        // hat q(1|0) = 0: the first prediction is the origin (model.md, point 12).
        assert_eq!(t.target().position, [0.0, 0.0]);
        let m = t.motion_problem(&[Some(10.0); 3]).unwrap();
        assert_eq!(m.n(), 3);
        assert_eq!(m.start().uavs()[2].position, [100.0, 100.0]);
    }

    #[test]
    fn bad_configuration_names_the_field() {
        let c = TrackingConfig {
            speed_mps: [30.0, 10.0],
            ..TrackingConfig::default()
        };
        let e = Tracker::new(c).unwrap_err();
        assert!(e.to_string().starts_with("field `speed_mps`"), "{e}");
    }
}
