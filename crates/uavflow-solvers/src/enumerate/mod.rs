//! The `enumerate` backend: the exact reference solver, which enumerates every routing forest of
//! every data type (and every admissible sensor set in sensor choice) and proves the optimum.
//!
//! 1. `forest.rs` enumerates the valid routing forests of one type (acyclic, every holder of
//!    data linked, no empty links) and evaluates each one's per-UAV load and energy in place.
//!    Forests that alone break some UAV's (bw) or battery limit are discarded: every type adds
//!    a non-negative load and energy to every UAV, so no plan can use them.
//! 2. With one type (or sensor choice, which has one type) the cheapest remaining forest is the
//!    optimum; sensor sets are tried in increasing order of a lower bound and the search stops
//!    when the bound reaches the incumbent. With several types, `combine.rs` searches the
//!    combinations of one forest per type depth-first with energy and per-UAV resource bounds.
//! 3. A size guard ([`InstanceSize`], [`MAX_FORESTS`], [`MAX_COMBINATIONS`]) refuses instances
//!    whose worst case would take more than a few seconds, before any work.
//!
//! Limits are applied with half the checker's tolerance ([`uavflow_model::REL_TOL`]), so every
//! plan returned passes the checker; sensor sets meet min_info exactly as the checker decides.

mod combine;
mod forest;
mod reason;
mod search;
mod size;
#[cfg(test)]
mod tests;

use std::time::Instant;

use uavflow_model::{Problem, Sensing};

use crate::budget::Budget;
use crate::costs::Costs;
use crate::{Solution, SolveError, SolveOptions, Solver};
use search::Search;
pub use size::{InstanceSize, MAX_COMBINATIONS, MAX_FORESTS};

const NAME: &str = "enumerate";

/// Exact backend that enumerates routing forests per data type; it has no settings.
#[derive(Debug, Clone, Default)]
pub struct Enumerate {}

impl Enumerate {
    /// Upper bounds on the work `problem` needs; [`InstanceSize::accepted`] says whether this
    /// backend takes it.
    pub fn instance_size(problem: &Problem) -> InstanceSize {
        InstanceSize::of(problem)
    }
}

impl Solver for Enumerate {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solve(&self, problem: &Problem, options: &SolveOptions) -> Result<Solution, SolveError> {
        let start = Instant::now();
        InstanceSize::of(problem).check(problem, NAME)?;
        let costs = Costs::new(problem);
        let mut search = Search::new(problem, &costs, Budget::new(options, start));
        match problem.sensing() {
            Sensing::Choice(choice) => search.choice(choice),
            Sensing::Fixed(types) if problem.m() == 1 => search.single(types),
            Sensing::Fixed(types) => search.multi(types),
        }
    }
}
