//! The paper's baseline: every sensor sends its own data straight to its nearest base (single
//! hop).

use crate::plan::{Plan, Routing};
use crate::scenario::{Node, Problem, Sensing};

/// The sensors the baseline uses: the fixed assignment, or every eligible UAV in sensor choice
/// (model.md, point 6, reading (a)).
pub fn baseline_sensors(problem: &Problem) -> Vec<Vec<usize>> {
    match problem.sensing() {
        Sensing::Fixed(s) => s.clone(),
        Sensing::Choice(c) => c
            .eligible
            .iter()
            .map(|&e| if e { vec![0] } else { Vec::new() })
            .collect(),
    }
}

/// The single-hop plan in which `sensors` each send their own data straight to their nearest
/// base station ([`Problem::nearest_base`]), with no relaying and no aggregation.
pub fn direct_plan(problem: &Problem, sensors: Vec<Vec<usize>>) -> Plan {
    let mut routing = Routing::new(problem.n(), problem.m());
    for (i, types) in sensors.iter().enumerate() {
        for &z in types {
            routing.set(i, z, Some(Node::Base(problem.nearest_base(i))));
        }
    }
    Plan::from_routing(problem, sensors, &routing)
}

/// The baseline plan of the snapshot contract: [`baseline_sensors`] sending directly.
pub fn baseline_plan(problem: &Problem) -> Plan {
    direct_plan(problem, baseline_sensors(problem))
}
