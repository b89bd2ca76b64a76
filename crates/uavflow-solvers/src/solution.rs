//! Solutions: a status, a plan re-checked by the model, a proven bound, and statistics.

use std::fmt;

use uavflow_model::{evaluate_with, CheckOptions, Evaluation, Plan, Problem};

use crate::error::SolveError;

/// Outcome of a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The plan is proven optimal within the options' gaps.
    Optimal,
    /// A limit stopped the search; the plan is feasible and `bound_j` is a proven lower bound
    /// on the objective sum_i w_i E_i.
    Feasible,
    /// No plan exists; `reason` says why.
    Infeasible,
    /// A limit stopped the search before any plan was found; `bound_j` may hold a lower bound.
    LimitReached,
}

impl Status {
    /// The status as written in the JSON output (`optimal`, `feasible`, `infeasible`,
    /// `limit_reached`).
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Optimal => "optimal",
            Status::Feasible => "feasible",
            Status::Infeasible => "infeasible",
            Status::LimitReached => "limit_reached",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Statistics of one solve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SolveStats {
    /// Wall-clock time of the solve, s.
    pub seconds: f64,
    /// Search nodes explored (backend-specific meaning: routings, branch-and-bound nodes).
    pub nodes: u64,
}

/// A plan together with the model's evaluation of it; only built by checking.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedPlan {
    plan: Plan,
    evaluation: Evaluation,
}

impl CheckedPlan {
    /// Checks `plan` with the model's evaluator; a violation is a backend bug, returned as
    /// [`SolveError::PlanRejected`].
    pub fn check(solver: &'static str, problem: &Problem, plan: Plan) -> Result<Self, SolveError> {
        Self::check_with(solver, problem, plan, &CheckOptions::default())
    }

    /// Checks `plan` under `options` (for example the paper's literal constraints).
    pub fn check_with(
        solver: &'static str,
        problem: &Problem,
        plan: Plan,
        options: &CheckOptions,
    ) -> Result<Self, SolveError> {
        let evaluation = evaluate_with(problem, &plan, options);
        if !evaluation.is_feasible() {
            return Err(SolveError::PlanRejected {
                solver,
                violations: evaluation.violations,
            });
        }
        Ok(CheckedPlan { plan, evaluation })
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The model's evaluation of the plan (energies recomputed from its links).
    pub fn evaluation(&self) -> &Evaluation {
        &self.evaluation
    }

    /// Total energy of the plan as the model computes it, sum_i E_i, J.
    pub fn energy_j(&self) -> f64 {
        self.evaluation.energy_j
    }

    /// The plan's objective sum_i w_i E_i as the model computes it, J (the energy when every
    /// weight is 1).
    pub fn objective_j(&self) -> f64 {
        self.evaluation.objective_j
    }
}

/// The answer of a backend for one interval.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    solver: &'static str,
    status: Status,
    plan: Option<CheckedPlan>,
    bound_j: Option<f64>,
    reason: Option<String>,
    stats: SolveStats,
}

impl Solution {
    /// A proven optimum: the plan is checked, and the bound equals its objective.
    pub fn optimal(
        solver: &'static str,
        problem: &Problem,
        plan: Plan,
        stats: SolveStats,
    ) -> Result<Solution, SolveError> {
        let plan = CheckedPlan::check(solver, problem, plan)?;
        Ok(Solution::optimal_checked(solver, plan, stats))
    }

    /// A proven optimum from an already checked plan.
    pub fn optimal_checked(solver: &'static str, plan: CheckedPlan, stats: SolveStats) -> Solution {
        Solution {
            solver,
            status: Status::Optimal,
            bound_j: Some(plan.objective_j()),
            plan: Some(plan),
            reason: None,
            stats,
        }
    }

    /// A feasible plan with a proven lower bound `bound_j` (J) on the optimal objective, which
    /// must not exceed the plan's objective.
    pub fn feasible(
        solver: &'static str,
        problem: &Problem,
        plan: Plan,
        bound_j: f64,
        stats: SolveStats,
    ) -> Result<Solution, SolveError> {
        let plan = CheckedPlan::check(solver, problem, plan)?;
        Solution::feasible_checked(solver, plan, bound_j, stats)
    }

    /// A feasible, already checked plan with a proven lower bound `bound_j` (J).
    pub fn feasible_checked(
        solver: &'static str,
        plan: CheckedPlan,
        bound_j: f64,
        stats: SolveStats,
    ) -> Result<Solution, SolveError> {
        let objective_j = plan.objective_j();
        if !bound_j.is_finite()
            || bound_j > objective_j + uavflow_model::REL_TOL * objective_j.abs().max(1e-12)
        {
            return Err(SolveError::BoundAbovePlan {
                solver,
                bound_j,
                objective_j,
            });
        }
        Ok(Solution {
            solver,
            status: Status::Feasible,
            bound_j: Some(bound_j.min(objective_j)),
            plan: Some(plan),
            reason: None,
            stats,
        })
    }

    /// Proven infeasibility, with the reason in words.
    pub fn infeasible(solver: &'static str, reason: String, stats: SolveStats) -> Solution {
        Solution {
            solver,
            status: Status::Infeasible,
            plan: None,
            bound_j: None,
            reason: Some(reason),
            stats,
        }
    }

    /// A limit reached before any plan was found, with the best lower bound proven so far (J).
    pub fn limit_reached(
        solver: &'static str,
        bound_j: Option<f64>,
        reason: String,
        stats: SolveStats,
    ) -> Solution {
        Solution {
            solver,
            status: Status::LimitReached,
            plan: None,
            bound_j,
            reason: Some(reason),
            stats,
        }
    }

    /// Name of the backend that produced the solution.
    pub fn solver(&self) -> &'static str {
        self.solver
    }

    /// Outcome.
    pub fn status(&self) -> Status {
        self.status
    }

    /// The checked plan, present for `Optimal` and `Feasible`.
    pub fn plan(&self) -> Option<&CheckedPlan> {
        self.plan.as_ref()
    }

    /// Energy of the plan sum_i E_i, J, as recomputed by the model.
    pub fn energy_j(&self) -> Option<f64> {
        self.plan.as_ref().map(CheckedPlan::energy_j)
    }

    /// Objective of the plan sum_i w_i E_i, J, as recomputed by the model (its energy when
    /// every weight is 1).
    pub fn objective_j(&self) -> Option<f64> {
        self.plan.as_ref().map(CheckedPlan::objective_j)
    }

    /// Proven lower bound on the optimal objective sum_i w_i E_i, J.
    pub fn bound_j(&self) -> Option<f64> {
        self.bound_j
    }

    /// Why there is no plan (infeasible or limit reached).
    pub fn reason(&self) -> Option<&str> {
        self.reason.as_deref()
    }

    /// Statistics.
    pub fn stats(&self) -> SolveStats {
        self.stats
    }
}
