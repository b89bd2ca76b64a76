//! Errors of the solver layer.

use thiserror::Error;
use uavflow_model::Violation;

/// Why a solve produced no answer (infeasibility is an answer, not an error).
#[derive(Debug, Error)]
pub enum SolveError {
    /// The backend produced a plan that the model's checker rejects: a bug in the backend.
    #[error("backend `{solver}` returned a plan the checker rejects: {}", .violations.iter().map(|v| v.to_string()).collect::<Vec<_>>().join("; "))]
    PlanRejected {
        /// Backend name.
        solver: &'static str,
        /// What the checker found.
        violations: Vec<Violation>,
    },
    /// The backend claimed a lower bound above the objective of its own plan.
    #[error(
        "backend `{solver}` claims bound {bound_j} J above its plan's objective {objective_j} J"
    )]
    BoundAbovePlan {
        /// Backend name.
        solver: &'static str,
        /// Claimed bound on the objective sum_i w_i E_i, J.
        bound_j: f64,
        /// Objective sum_i w_i E_i of the plan, J.
        objective_j: f64,
    },
    /// The instance is beyond what this backend can handle; says what it can.
    #[error("backend `{solver}` cannot solve this instance: {message}")]
    TooLarge {
        /// Backend name.
        solver: &'static str,
        /// The size of the instance and the size the backend handles.
        message: String,
    },
    /// The backend does not handle this kind of instance (for example sensor choice); says
    /// why and which backend does.
    #[error("backend `{solver}` does not handle this instance: {message}")]
    Unsupported {
        /// Backend name.
        solver: &'static str,
        /// What the instance has that the backend does not take, and what to use instead.
        message: String,
    },
    /// An option is out of range.
    #[error("option `{field}`: {problem}")]
    InvalidOptions {
        /// The option's name.
        field: &'static str,
        /// What is wrong with it.
        problem: String,
    },
    /// The backend failed for a reason of its own (for example an external solver's error).
    #[error("backend `{solver}` failed: {message}")]
    Backend {
        /// Backend name.
        solver: &'static str,
        /// The backend's message.
        message: String,
    },
}

/// Why a backend cannot be selected by name.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum BackendError {
    /// No backend of that name exists.
    #[error("unknown solver `{name}`; available: {available}")]
    Unknown {
        /// The name asked for.
        name: String,
        /// Comma-separated names of the backends compiled in.
        available: String,
    },
    /// The backend exists but this build does not include it.
    #[error("solver `{name}` is not compiled in: rebuild with `--features {feature}`")]
    NotCompiled {
        /// The backend's name.
        name: &'static str,
        /// The cargo feature that enables it.
        feature: &'static str,
    },
}
