//! The `Solver` trait: one decision interval in, one checked solution out.

use uavflow_model::Problem;

use crate::error::SolveError;
use crate::options::SolveOptions;
use crate::solution::Solution;

/// A backend that solves one decision interval. Object safe, so callers hold `&dyn Solver` and
/// pick the backend at run time ([`crate::Backend`]).
///
/// Contract: every plan in the returned [`Solution`] has been re-checked by the model's
/// evaluator (the [`Solution`] constructors do it and refuse plans that fail), `Optimal` means
/// proven within `options`' gaps, and infeasibility is an answer with a reason, not an error.
pub trait Solver: Send + Sync {
    /// Short name of the backend, as accepted by `--solver` (for example `enumerate`).
    fn name(&self) -> &'static str;

    /// Solves `problem` within the limits of `options`.
    fn solve(&self, problem: &Problem, options: &SolveOptions) -> Result<Solution, SolveError>;
}
