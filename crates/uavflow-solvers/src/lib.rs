//! Solver backends of uavflow behind one [`Solver`] trait.
//!
//! Pick a backend at run time with [`Backend`] (`"enumerate".parse::<Backend>()`), call
//! [`Solver::solve`] with [`SolveOptions`], and read a [`Solution`] whose plan the model's
//! checker has already verified. [`report`] writes a solution as the JSON of the snapshot
//! contract.

mod backend;
#[cfg(feature = "clarabel")]
pub mod bnb;
mod budget;
mod costs;
pub mod decomp;
pub mod dp;
pub mod enumerate;
mod error;
#[cfg(feature = "clarabel")]
mod greedy;
#[cfg(feature = "highs")]
pub mod highs;
mod interval;
#[cfg(any(feature = "highs", feature = "clarabel"))]
mod milp_point;
pub mod motion;
mod options;
mod reason;
pub mod report;
mod sensor_sets;
mod solution;
mod solver;
#[cfg(test)]
mod test_support;

pub use backend::Backend;
pub use error::{BackendError, SolveError};
pub use interval::{solve_interval, IntervalSolution};
pub use options::{SolveOptions, DEFAULT_MEMORY_LIMIT_BYTES};
pub use solution::{CheckedPlan, Solution, SolveStats, Status};
pub use solver::Solver;
