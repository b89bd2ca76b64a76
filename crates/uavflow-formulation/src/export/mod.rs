//! Writers of a [`Milp`](crate::Milp) as standard model files that SCIP, HiGHS, Gurobi or CPLEX
//! read unchanged: free MPS ([`write_mps`]) and CPLEX LP ([`write_lp`]).
//!
//! The objective's constant term is carried by a variable `obj_constant` fixed to 1 whose cost
//! is the constant, so that every reader agrees on the objective value (readers differ on the
//! sign convention of an objective RHS in MPS, and LP readers differ on constants). Numbers are
//! written in shortest round-trip exponent form, so the file holds exactly the in-memory model.

mod lp;
mod mps;

pub use lp::write_lp;
pub use mps::write_mps;

/// Name of the fixed variable that carries the objective constant.
pub const OBJ_CONSTANT: &str = "obj_constant";

/// A number as written to a model file: integers plainly, others in shortest round-trip
/// exponent form.
fn num(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{v:.0}")
    } else {
        format!("{v:e}")
    }
}
