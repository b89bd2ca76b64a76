//! The JSON answer of `uavflow solve FILE --format json` (snapshot contract, "Output").

use serde::Serialize;
use uavflow_model::{baseline_plan, evaluate, Interval, Motion, Node, Problem, Sensing, UavEnergy};

use crate::interval::IntervalSolution;
use crate::solution::Solution;

/// One UAV's motion in the JSON output of a motion interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MotionReport {
    /// Speed v_i, m/s.
    pub speed_mps: f64,
    /// Heading psi_i, rad (counter-clockwise from the x axis).
    pub heading_rad: f64,
    /// End position p_i, m.
    pub end_position: [f64; 2],
}

impl From<&Motion> for MotionReport {
    fn from(m: &Motion) -> MotionReport {
        MotionReport {
            speed_mps: m.speed_mps,
            heading_rad: m.heading_rad,
            end_position: m.end_position,
        }
    }
}

/// One link in the JSON output; `to` is a UAV index or the string `"base"`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinkReport {
    /// Sending UAV (0-based).
    pub from: usize,
    /// Receiving UAV index, or `"base"`.
    pub to: serde_json::Value,
    /// Data type (0-based).
    pub data_type: usize,
    /// Flow, packets per interval.
    pub packets: f64,
}

/// The JSON answer for one interval, field for field as the contract specifies.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SolutionReport {
    /// `optimal`, `feasible`, `infeasible` or `limit_reached`.
    pub status: &'static str,
    /// Backend name.
    pub solver: &'static str,
    /// Why there is no plan (infeasible or limit reached).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Total energy of the plan recomputed by the model, sum_i E_i (unweighted), J.
    pub energy_j: Option<f64>,
    /// Proven lower bound on the optimal objective sum_i w_i E_i, J.
    pub bound_j: Option<f64>,
    /// Energy of the single-hop baseline at the same state, J.
    pub baseline_energy_j: f64,
    /// The plan's objective sum_i w_i E_i recomputed by the model, J: present when some
    /// energy weight differs from 1 and there is a plan.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub objective: Option<f64>,
    /// `sensors[i]`: types UAV i senses.
    pub sensors: Vec<Vec<usize>>,
    /// Active links with flows.
    pub links: Vec<LinkReport>,
    /// `aggregators[i]`: types UAV i aggregates.
    pub aggregators: Vec<Vec<usize>>,
    /// Energy components and load per UAV.
    pub uavs: Vec<UavEnergy>,
    /// Wall-clock time of the solve, s.
    pub solve_seconds: f64,
    /// Search nodes the backend explored (an addition to the contract).
    pub nodes: u64,
    /// For a `target` file: the information contribution pi of the chosen sensors
    /// (dimensionless; `null` without a plan). Absent for other files.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub information: Option<Option<f64>>,
    /// For a `motion` file: every UAV's motion (empty without a plan). Absent for other files.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub motion: Option<Vec<MotionReport>>,
}

impl SolutionReport {
    /// Builds the report of `answer` for `interval`: energies, loads, baseline and information
    /// at the problem the plan was checked on (the end positions of a motion interval), plus
    /// every UAV's motion for a motion interval.
    pub fn of_interval(interval: &Interval, answer: &IntervalSolution) -> SolutionReport {
        let mut report = SolutionReport::new(answer.problem(), answer.solution());
        if matches!(interval, Interval::Moving(_)) {
            report.motion = Some(
                answer
                    .motion()
                    .unwrap_or_default()
                    .iter()
                    .map(MotionReport::from)
                    .collect(),
            );
        }
        report
    }

    /// Builds the report of `solution` for `problem`, with the baseline computed by the model
    /// (for a problem with a target: every UAV within sensing range senses and sends straight
    /// to the base) and, when the problem has a target, the information of the plan.
    pub fn new(problem: &Problem, solution: &Solution) -> SolutionReport {
        let baseline_energy_j = evaluate(problem, &baseline_plan(problem)).energy_j;
        let (sensors, links, aggregators, uavs) = match solution.plan() {
            Some(p) => {
                let plan = p.plan();
                let links = plan
                    .links
                    .iter()
                    .map(|l| LinkReport {
                        from: l.from,
                        to: match l.to {
                            Node::Uav(j) => serde_json::Value::from(j),
                            // The file's spelling: "base", or {"base": k} with `bases`.
                            Node::Base(k) if problem.lists_bases() => {
                                serde_json::json!({ "base": k })
                            }
                            Node::Base(_) => serde_json::Value::from("base"),
                        },
                        data_type: l.data_type,
                        packets: l.packets,
                    })
                    .collect();
                (
                    plan.sensors.clone(),
                    links,
                    plan.aggregators.clone(),
                    p.evaluation().uavs.clone(),
                )
            }
            None => (Vec::new(), Vec::new(), Vec::new(), Vec::new()),
        };
        let information = match (problem.target(), problem.sensing()) {
            (Some(_), Sensing::Choice(choice)) => Some(
                solution
                    .plan()
                    .map(|p| choice.information(&p.plan().sensors)),
            ),
            _ => None,
        };
        SolutionReport {
            status: solution.status().as_str(),
            solver: solution.solver(),
            reason: solution.reason().map(str::to_string),
            energy_j: solution.energy_j(),
            bound_j: solution.bound_j(),
            baseline_energy_j,
            objective: solution.objective_j().filter(|_| problem.is_weighted()),
            sensors,
            links,
            aggregators,
            uavs,
            solve_seconds: solution.stats().seconds,
            nodes: solution.stats().nodes,
            information,
            motion: None,
        }
    }

    /// The report as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self)
            .expect("a report of plain numbers and strings serialises")
    }
}
