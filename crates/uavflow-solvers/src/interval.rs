//! Solving a whole decision interval as a mission states it: fixed positions go to the backend
//! directly; a motion interval goes to the motion search, which uses the backend for its
//! fixed-position subproblems. Either way the answer is a checked [`IntervalSolution`].

use uavflow_model::{Decision, Interval, Motion, MotionProblem, Problem};

use crate::error::SolveError;
use crate::options::SolveOptions;
use crate::solution::Solution;
use crate::solver::Solver;

/// The answer for one [`Interval`]: the backend's solution, the problem its plan was checked
/// against (the fixed one, or the interval at the chosen end positions) and, for a motion
/// interval with a plan, every UAV's motion. Only built after both checks passed.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalSolution {
    problem: Problem,
    solution: Solution,
    motion: Option<Vec<Motion>>,
}

impl IntervalSolution {
    /// The answer of a fixed-position interval.
    pub fn fixed(problem: Problem, solution: Solution) -> IntervalSolution {
        IntervalSolution {
            problem,
            solution,
            motion: None,
        }
    }

    /// The answer of a motion interval whose plan (if any) was checked against `ends_problem`,
    /// the interval at the end positions of `motion`; the motion is checked here against the
    /// interval's limits (uavdyn, yawcons, colcons) and refused when it breaks one.
    pub fn moving(
        interval: &MotionProblem,
        ends_problem: Problem,
        solution: Solution,
        motion: Option<Vec<Motion>>,
    ) -> Result<IntervalSolution, SolveError> {
        if let Some(m) = &motion {
            let violations = interval.check_motion(m);
            if !violations.is_empty() {
                return Err(SolveError::PlanRejected {
                    solver: solution.solver(),
                    violations,
                });
            }
        }
        Ok(IntervalSolution {
            problem: ends_problem,
            solution,
            motion,
        })
    }

    /// The problem the plan was checked against: the fixed interval, or the motion interval at
    /// the chosen end positions (at its start positions when there is no plan).
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The backend's solution (status, checked plan, bound, statistics).
    pub fn solution(&self) -> &Solution {
        &self.solution
    }

    /// Every UAV's motion, for a motion interval with a plan.
    pub fn motion(&self) -> Option<&[Motion]> {
        self.motion.as_deref()
    }

    /// The decision (plan and motion), when there is a plan.
    pub fn decision(&self) -> Option<Decision> {
        self.solution.plan().map(|p| Decision {
            plan: p.plan().clone(),
            motion: self.motion.clone(),
        })
    }
}

/// Solves `interval` with `solver`: directly when positions are fixed, through the motion search
/// (which hands its fixed-position subproblems to `solver`) when motion is a decision.
pub fn solve_interval(
    solver: &dyn Solver,
    interval: &Interval,
    options: &SolveOptions,
) -> Result<IntervalSolution, SolveError> {
    match interval {
        Interval::Fixed(p) => Ok(IntervalSolution::fixed(
            p.clone(),
            solver.solve(p, options)?,
        )),
        Interval::Moving(m) => crate::motion::solve(solver, m, options),
    }
}
