//! Errors of the mapping application: invalid configuration values and intervals the model
//! refuses.

use std::path::PathBuf;

use thiserror::Error;
use uavflow_model::SnapshotError;

/// Why a mapping mission could not be set up or could not produce an interval.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MappingError {
    /// A configuration value is out of its domain; `field` is its path in the configuration
    /// (for example `overlap_factor` or `guidance.transition_m`).
    #[error("field `{field}`: {problem}")]
    Invalid {
        /// Path of the field in [`crate::MappingConfig`].
        field: String,
        /// What is wrong and how to fix it.
        problem: String,
    },
    /// The fleet does not finish its lanes in a reasonable time (the guidance cannot fly them).
    #[error("the fleet has not finished its lanes after {simulated_s} s of flight: {hint}")]
    NeverFinishes {
        /// Simulated flight time, s.
        simulated_s: f64,
        /// Which setting is the likely cause.
        hint: String,
    },
    /// The model rejected the interval built from the mission state (a bug or an extreme
    /// configuration); the inner error names the snapshot field.
    #[error("the interval is not a valid problem: {0}")]
    Problem(#[from] SnapshotError),
    /// Every UAV that would sense in this interval is out of energy.
    #[error("interval {interval}: every UAV that would sense is out of energy")]
    NoSensorLeft {
        /// The interval (0-based).
        interval: usize,
    },
    /// A figure could not be drawn.
    #[error("{}: cannot draw the figure: {message}", .path.display())]
    Figure {
        /// The SVG file.
        path: PathBuf,
        /// The plotting library's message.
        message: String,
    },
}

impl MappingError {
    /// An [`MappingError::Invalid`] for `field`.
    pub fn invalid(field: impl Into<String>, problem: impl Into<String>) -> MappingError {
        MappingError::Invalid {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// The configuration field at fault, if the error is about one.
    pub fn field(&self) -> Option<&str> {
        match self {
            MappingError::Invalid { field, .. } => Some(field),
            MappingError::Problem(e) => Some(e.field()),
            MappingError::NeverFinishes { .. }
            | MappingError::NoSensorLeft { .. }
            | MappingError::Figure { .. } => None,
        }
    }
}
