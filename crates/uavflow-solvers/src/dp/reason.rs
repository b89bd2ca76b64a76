//! Infeasibility reasons in words: the model's own necessary conditions first, then what the
//! search proved.

use uavflow_model::{infeasibility_reason, Problem, Sensing};

use crate::costs::Costs;
use crate::reason::{beyond_limits, choice_precondition};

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
            "{} (proven by exhaustive dynamic programming)",
            beyond_limits(&what, costs)
        )
    })
}

/// Why no plan exists in sensor choice; `admissible` says whether some non-empty set of
/// eligible UAVs meets min_info.
pub(super) fn chosen(problem: &Problem, costs: &Costs, admissible: bool) -> String {
    let Sensing::Choice(choice) = problem.sensing() else {
        return fixed(problem, costs);
    };
    choice_precondition(problem, choice, admissible).unwrap_or_else(|| {
        let what = "no admissible choice of sensors has a routing that";
        format!(
            "{} (proven by exhaustive dynamic programming over the sensor sets)",
            beyond_limits(what, costs)
        )
    })
}
