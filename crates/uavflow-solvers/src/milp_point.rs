//! From a MILP point to a checked solution: shared by the MILP backends (HiGHS, branch and bound).

use uavflow_formulation::{decode, Delivery, IntervalMilp};
use uavflow_model::{infeasibility_reason, CheckOptions, DeliveryRule, Problem};

use crate::error::SolveError;
use crate::solution::{CheckedPlan, Solution, SolveStats};

/// The checker's options that match the formulation: literal-paper MILPs are checked against
/// the paper's literal constraints, every other one with delivery required.
pub(crate) fn check_options(f: &IntervalMilp) -> CheckOptions {
    CheckOptions {
        delivery: match f.options().delivery {
            Delivery::PaperLiteralAllowsDataLoss => DeliveryRule::PaperLiteralAllowsDataLoss,
            Delivery::Potentials | Delivery::SingleCommodityFlow => DeliveryRule::Required,
        },
    }
}

/// Decodes `x` and checks the plan; a plan the checker rejects is a backend bug, returned as
/// [`SolveError::PlanRejected`].
pub(crate) fn checked_plan(
    solver: &'static str,
    problem: &Problem,
    f: &IntervalMilp,
    x: &[f64],
) -> Result<CheckedPlan, SolveError> {
    let plan = decode(problem, f, x).map_err(|e| SolveError::Backend {
        solver,
        message: e.to_string(),
    })?;
    CheckedPlan::check_with(solver, problem, plan, &check_options(f))
}

/// A solution from a MILP point: optimal when `bound_j` is `None` (the solver proved the gap
/// closed), feasible with the bound otherwise.
pub(crate) fn solution_from_point(
    solver: &'static str,
    problem: &Problem,
    f: &IntervalMilp,
    x: &[f64],
    bound_j: Option<f64>,
    stats: SolveStats,
) -> Result<Solution, SolveError> {
    let plan = checked_plan(solver, problem, f, x)?;
    match bound_j {
        None => Ok(Solution::optimal_checked(solver, plan, stats)),
        Some(b) => {
            let objective = plan.objective_j();
            Solution::feasible_checked(solver, plan, b.min(objective), stats)
        }
    }
}

/// The reason given when a MILP solver proves the interval infeasible: a sound necessary
/// condition of the model if one fails, otherwise the coupling constraints in general.
pub(crate) fn infeasible_reason(problem: &Problem, solver_name: &str) -> String {
    infeasibility_reason(problem).unwrap_or_else(|| {
        format!(
            "{solver_name} proved the interval MILP infeasible: no delivering routing satisfies \
             (bw), (eupdate) and (infocon) together"
        )
    })
}
