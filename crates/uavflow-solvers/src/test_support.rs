//! Assertions shared by the backends' unit tests.

use uavflow_model::Node;

use crate::{Solution, Status};

/// Asserts that `s` is optimal with energy `energy_j` (J) to 1e-12 J.
pub(crate) fn assert_optimal(s: &Solution, energy_j: f64) {
    assert_eq!(s.status(), Status::Optimal, "{:?}", s.reason());
    let e = s.energy_j().unwrap();
    assert!(
        (e - energy_j).abs() <= 1e-12,
        "energy {e} J, expected {energy_j} J"
    );
}

/// The parent of UAV `i` for data type `z` in the plan of `s` (types 0..=z routed).
pub(crate) fn parent(s: &Solution, i: usize, z: usize) -> Option<Node> {
    let plan = s.plan().unwrap().plan();
    plan.routing(plan.sensors.len(), z + 1).get(i, z)
}
