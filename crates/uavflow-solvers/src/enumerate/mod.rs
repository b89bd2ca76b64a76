//! Exact enumeration of routing forests (placeholder until implemented).

use uavflow_model::Problem;

use crate::{Solution, SolveError, SolveOptions, Solver};

/// Exact backend that enumerates routing forests per data type.
#[derive(Debug, Clone, Default)]
pub struct Enumerate {}

impl Solver for Enumerate {
    fn name(&self) -> &'static str {
        "enumerate"
    }

    fn solve(&self, _problem: &Problem, _options: &SolveOptions) -> Result<Solution, SolveError> {
        Err(SolveError::Backend {
            solver: "enumerate",
            message: "not implemented yet".into(),
        })
    }
}
