//! The exact MILP of one uavflow decision interval, independent of any solver.
//!
//! With positions fixed, every product in the paper's model is exactly linearisable
//! (`docs/model.md`): c_ijz lambda_ijz = lambda_ijz under (c7), and
//! a_iz T_iz is a binary times a bounded continuous quantity. [`build`] writes the program with
//! rows named after the paper's labels, big-M values from [`bounds`], and delivery rows that
//! forbid cycles ([`Delivery`]); [`decode`] turns a solution back into a `Plan` from its
//! binaries; [`export`] writes free MPS and CPLEX LP files.

pub mod bounds;
mod build;
mod decode;
mod error;
pub mod export;
mod milp;
mod motion;

pub use build::{build, Delivery, FormulationOptions, IntervalMilp};
pub use decode::{decode, encode};
pub use error::FormulationError;
pub use milp::{Milp, Row, Var, VarId, VarKind};
pub use motion::{build_motion, AmplifierTerm, Information, MotionMinlp};
