//! The JSON answer of `uavflow solve FILE --format json` (snapshot contract, "Output").

use serde::Serialize;
use uavflow_model::{baseline_plan, evaluate, Node, Problem, UavEnergy};

use crate::solution::Solution;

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
    /// Total energy of the plan recomputed by the model, J.
    pub energy_j: Option<f64>,
    /// Proven lower bound on the optimum, J.
    pub bound_j: Option<f64>,
    /// Energy of the single-hop baseline at the same state, J.
    pub baseline_energy_j: f64,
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
}

impl SolutionReport {
    /// Builds the report of `solution` for `problem`, with the baseline computed by the model.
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
                            Node::Base => serde_json::Value::from("base"),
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
        SolutionReport {
            status: solution.status().as_str(),
            solver: solution.solver(),
            reason: solution.reason().map(str::to_string),
            energy_j: solution.energy_j(),
            bound_j: solution.bound_j(),
            baseline_energy_j,
            sensors,
            links,
            aggregators,
            uavs,
            solve_seconds: solution.stats().seconds,
            nodes: solution.stats().nodes,
        }
    }

    /// The report as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self)
            .expect("a report of plain numbers and strings serialises")
    }
}
