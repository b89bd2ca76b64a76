//! The motion search: a tracking interval whose UAV motions are decisions, solved over the
//! continuous end positions with a fixed-position backend for the routing of each candidate.

use uavflow_model::MotionProblem;

use crate::error::SolveError;
use crate::interval::IntervalSolution;
use crate::options::SolveOptions;
use crate::solver::Solver;

/// Solves the motion interval `problem`, handing fixed-position subproblems to `solver`.
pub fn solve(
    solver: &dyn Solver,
    problem: &MotionProblem,
    options: &SolveOptions,
) -> Result<IntervalSolution, SolveError> {
    let _ = (problem, options);
    Err(SolveError::Backend {
        solver: solver.name(),
        message: "motion intervals are not solved yet".into(),
    })
}
