//! Errors of the model crate: invalid snapshots.

use thiserror::Error;

/// Why a snapshot was rejected; every variant names the offending field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SnapshotError {
    /// The text is not JSON of the snapshot's shape (syntax error, unknown or missing field,
    /// wrong type); `field` is the path where the parser stopped.
    #[error("field `{field}`: {message}")]
    Parse {
        /// Path of the field, such as `uavs[1].position` (`.` for the top level).
        field: String,
        /// The parser's message, such as "unknown field `foo`, expected ...".
        message: String,
    },
    /// The snapshot parses but a value is out of its domain.
    #[error("field `{field}`: {problem}")]
    Invalid {
        /// Path of the field, such as `data_types[0].gamma`.
        field: String,
        /// What is wrong and how to fix it.
        problem: String,
    },
}

impl SnapshotError {
    /// Path of the offending field.
    pub fn field(&self) -> &str {
        match self {
            SnapshotError::Parse { field, .. } | SnapshotError::Invalid { field, .. } => field,
        }
    }
}
