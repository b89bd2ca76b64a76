//! `uavflow-bnb`: a deterministic, single-threaded branch-and-bound engine for mixed-integer
//! linear and second-order-cone programs whose relaxations are solved by Clarabel.
//!
//! ```
//! use uavflow_bnb::{solve, ProblemBuilder, Settings, Status};
//!
//! // max 5a + 4b + 3c  s.t.  2a + 3b + c <= 4, binaries  ->  a = c = 1, value 8
//! let mut pb = ProblemBuilder::new();
//! let a = pb.add_binary("a");
//! let b = pb.add_binary("b");
//! let c = pb.add_binary("c");
//! pb.add_le("weight", [(a, 2.0), (b, 3.0), (c, 1.0)], 4.0);
//! for (v, value) in [(a, 5.0), (b, 4.0), (c, 3.0)] {
//!     pb.set_objective_coefficient(v, -value); // minimise the negative value
//! }
//! let problem = pb.build().unwrap();
//! let out = solve(&problem, &Settings::default(), &[]).unwrap();
//! assert_eq!(out.status, Status::Optimal);
//! assert!((out.objective.unwrap() + 8.0).abs() < 1e-6);
//! ```
//!
//! The README's example is compiled and run as a doc test:
#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod branch;
mod error;
mod heuristic;
mod node;
mod problem;
mod propagate;
mod relax;
mod settings;
mod solve;

pub use error::{BnbError, ProblemError, SettingsError};
pub use heuristic::{Heuristic, HeuristicContext};
pub use problem::{
    AffineExpr, ConeId, LinearRow, Problem, ProblemBuilder, RowId, SocConstraint, VarId, VarKind,
    Variable, Violation, INFINITE_BOUND,
};
pub use settings::{
    BranchingRule, NodeSelection, PseudoCostInit, RelaxationSettings, Settings, SettingsBuilder,
    StopFlag,
};
pub use solve::{solve, solve_with, Outcome, Status};
