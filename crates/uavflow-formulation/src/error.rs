//! Errors of the formulation layer.

use thiserror::Error;

/// Why a MILP solution could not be turned into a plan, or a model not be exported.
#[derive(Debug, Error)]
pub enum FormulationError {
    /// The solution vector has the wrong length.
    #[error("solution has {got} values, the MILP has {expected} variables")]
    SolutionLength {
        /// Variables in the MILP.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// Writing an export failed.
    #[error("cannot write the model: {0}")]
    Io(#[from] std::io::Error),
}
