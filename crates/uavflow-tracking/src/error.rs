//! Errors of the tracking layer: invalid parameters, mismatched dimensions, and matrices that
//! must be positive definite but are not.

use std::path::PathBuf;

use thiserror::Error;

/// Why a tracking computation was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrackingError {
    /// A parameter is outside its domain; `name` is the parameter and its symbol.
    #[error("parameter `{name}`: {problem}")]
    Invalid {
        /// The parameter, with the paper's symbol where it has one (for example `h`).
        name: &'static str,
        /// What is wrong and what would be accepted.
        problem: String,
    },
    /// A matrix that must be symmetric positive definite is not (its Cholesky factorisation
    /// failed or it is not symmetric).
    #[error("{what} is not symmetric positive definite")]
    NotPositiveDefinite {
        /// The matrix, with the paper's symbol (for example `Q(t|t)`).
        what: &'static str,
    },
    /// A vector or matrix has the wrong size.
    #[error("{what} has dimension {got}, expected {expected}")]
    Dimension {
        /// The vector or matrix, with the paper's symbol (for example `Z_i`).
        what: &'static str,
        /// The size the computation needs.
        expected: String,
        /// The size given.
        got: String,
    },
    /// A mission-configuration field is outside its domain; `field` is its path in
    /// [`crate::TrackingConfig`] (for example `speed_mps`).
    #[error("field `{field}`: {problem}")]
    Config {
        /// Path of the field.
        field: String,
        /// What is wrong and what would be accepted.
        problem: String,
    },
    /// A value that must be a finite number is NaN or infinite.
    #[error("{what} contains a value that is not a finite number")]
    NotFinite {
        /// The value, with the paper's symbol.
        what: &'static str,
    },
    /// A figure could not be drawn or written.
    #[error("figure {}: {message}", path.display())]
    Figure {
        /// The SVG file.
        path: PathBuf,
        /// The plotting library's message.
        message: String,
    },
}
