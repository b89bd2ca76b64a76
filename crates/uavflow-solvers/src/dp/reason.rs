//! Infeasibility reasons in words: the model's own necessary conditions first, then what the
//! search proved.

use uavflow_model::{infeasibility_reason, Problem, Sensing};

use super::costs::Costs;

/// Why no plan exists with fixed sensors.
pub(super) fn fixed(problem: &Problem, costs: &Costs) -> String {
    infeasibility_reason(problem).unwrap_or_else(|| {
        let what = if problem.m() == 1 {
            "no routing of the data type".to_string()
        } else {
            format!(
                "no combination of routings of the {} data types",
                problem.m()
            )
        };
        format!(
            "{what} keeps every UAV within its bandwidth (B*h = {:.0} bit) and its battery at \
             once (proven by exhaustive dynamic programming)",
            costs.capacity_bits
        )
    })
}

/// Why no plan exists in sensor choice; `admissible` says whether some non-empty set of
/// eligible UAVs meets min_info.
pub(super) fn chosen(problem: &Problem, costs: &Costs, admissible: bool) -> String {
    let Sensing::Choice(choice) = problem.sensing() else {
        return fixed(problem, costs);
    };
    if !choice.eligible.iter().any(|&e| e) {
        return "(c1): no UAV is eligible to sense data type 0 (none is within sensing range), \
                so no sensor can be chosen"
            .into();
    }
    if let Some(reason) = infeasibility_reason(problem) {
        return reason;
    }
    if !admissible {
        return format!(
            "(infocon): no non-empty set of eligible UAVs contributes at least min_info = {}",
            choice.min_info
        );
    }
    format!(
        "no admissible choice of sensors has a routing that keeps every UAV within its \
         bandwidth (B*h = {:.0} bit) and its battery at once (proven by exhaustive dynamic \
         programming over the sensor sets)",
        costs.capacity_bits
    )
}
