//! Error types: problem validation, settings validation and solver failures.

use thiserror::Error;

/// A modelling error found by [`crate::ProblemBuilder::build`]; every variant names the variable,
/// row or cone at fault.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProblemError {
    /// A term refers to a variable index that the builder never created.
    #[error("{context}: unknown variable index {index} (the problem has {num_vars} variables)")]
    UnknownVariable {
        /// Where the term was found, e.g. "row `flow_3`", "cone `range_2`" or "objective".
        context: String,
        /// The offending index.
        index: usize,
        /// Number of variables in the builder.
        num_vars: usize,
    },
    /// A coefficient is NaN or infinite.
    #[error("{context}: coefficient {value} of variable `{var}` is not finite")]
    NonFiniteCoefficient {
        /// Where the coefficient was found.
        context: String,
        /// Name of the variable the coefficient multiplies.
        var: String,
        /// The offending value.
        value: f64,
    },
    /// A constant term (objective constant, cone offset) is NaN or infinite.
    #[error("{context}: constant {value} is not finite")]
    NonFiniteConstant {
        /// Where the constant was found.
        context: String,
        /// The offending value.
        value: f64,
    },
    /// A variable bound is NaN, or the lower bound is `+inf`, or the upper bound is `-inf`.
    #[error(
        "variable `{var}`: invalid bounds [{lower}, {upper}] (NaN, lower = +inf or upper = -inf)"
    )]
    InvalidBound {
        /// Variable name.
        var: String,
        /// Lower bound as given.
        lower: f64,
        /// Upper bound as given.
        upper: f64,
    },
    /// A variable's lower bound exceeds its upper bound.
    #[error("variable `{var}`: lower bound {lower} exceeds upper bound {upper}")]
    LowerAboveUpper {
        /// Variable name.
        var: String,
        /// Lower bound as given.
        lower: f64,
        /// Upper bound as given.
        upper: f64,
    },
    /// A binary variable was given bounds outside `[0, 1]`.
    #[error("binary variable `{var}`: bounds [{lower}, {upper}] are not inside [0, 1]")]
    BinaryBoundsOutsideUnit {
        /// Variable name.
        var: String,
        /// Lower bound as given.
        lower: f64,
        /// Upper bound as given.
        upper: f64,
    },
    /// An integer (or binary) variable's bounds contain no integer.
    #[error("integer variable `{var}`: bounds [{lower}, {upper}] contain no integer")]
    EmptyIntegerDomain {
        /// Variable name.
        var: String,
        /// Lower bound as given.
        lower: f64,
        /// Upper bound as given.
        upper: f64,
    },
    /// A row's bounds are NaN, inverted, or `lower = +inf` / `upper = -inf`.
    #[error("row `{row}`: invalid bounds [{lower}, {upper}]")]
    InvalidRowBounds {
        /// Row name.
        row: String,
        /// Lower bound as given.
        lower: f64,
        /// Upper bound as given.
        upper: f64,
    },
}

/// A [`crate::Settings`] value that [`crate::Settings::validate`] rejected.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SettingsError {
    /// A tolerance or gap is NaN, infinite, or outside its allowed range.
    #[error("setting `{field}` = {value} is out of range: {expected}")]
    OutOfRange {
        /// Field name.
        field: &'static str,
        /// The offending value.
        value: f64,
        /// Human-readable description of the allowed range.
        expected: &'static str,
    },
    /// A count (iterations, candidates, period) must be at least one.
    #[error("setting `{field}` must be at least 1")]
    ZeroCount {
        /// Field name.
        field: &'static str,
    },
}

/// A failure of [`crate::solve`] itself (as opposed to a solve that ends with a status).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BnbError {
    /// The settings did not validate.
    #[error("invalid settings: {0}")]
    Settings(#[from] SettingsError),
    /// An initial incumbent has the wrong length.
    #[error(
        "initial incumbent #{index} has {got} entries but the problem has {expected} variables"
    )]
    IncumbentDimension {
        /// Position of the incumbent in the slice passed to `solve`.
        index: usize,
        /// Number of problem variables.
        expected: usize,
        /// Length of the incumbent.
        got: usize,
    },
    /// Clarabel refused the relaxation data (this indicates a bug in the conversion).
    #[error("clarabel rejected a relaxation: {0}")]
    Relaxation(String),
}
