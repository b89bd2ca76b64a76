//! Errors of the simulation layer: one enum for runs, one for configuration files. A mission's
//! own error arrives boxed ([`uavflow_mission::MissionError`]) and is carried unchanged.

use std::path::PathBuf;

use thiserror::Error;
use uavflow_mission::MissionError;
use uavflow_model::Violation;
use uavflow_solvers::SolveError;

/// Why a run ended with an error rather than a [`crate::StopReason`].
#[derive(Debug, Error)]
pub enum SimError {
    /// The mission failed at interval `interval`.
    #[error("interval {interval}: the mission failed: {source}")]
    Mission {
        /// The decision interval k (0-based).
        interval: usize,
        /// The mission's own error.
        source: MissionError,
    },
    /// The mission stated a motion interval but declared fixed positions
    /// (`Mission::decides_motion` is false), so the trace has no motion columns for it.
    #[error(
        "interval {interval}: the mission stated a motion interval but declares fixed positions \
         (Mission::decides_motion returns false)"
    )]
    MotionUndeclared {
        /// The decision interval k (0-based).
        interval: usize,
    },
    /// The mission's record of an interval does not have the columns it declared.
    #[error(
        "interval {interval}: the mission declared the columns [{declared}] but recorded [{got}]"
    )]
    ColumnsMismatch {
        /// The decision interval k (0-based).
        interval: usize,
        /// Declared column names, comma separated.
        declared: String,
        /// Recorded names, comma separated.
        got: String,
    },
    /// The solver returned an error (not an answer) at interval `interval`.
    #[error("interval {interval}: {source}")]
    Solver {
        /// The decision interval k (0-based).
        interval: usize,
        /// The solver's error.
        source: SolveError,
    },
    /// The runner's own re-check with `uavflow_model::evaluate` rejected the solver's plan.
    #[error("interval {interval}: solver `{solver}` returned a plan the checker rejects: {}", .violations.iter().map(|v| v.to_string()).collect::<Vec<_>>().join("; "))]
    PlanRejected {
        /// The decision interval k (0-based).
        interval: usize,
        /// Backend name.
        solver: &'static str,
        /// What the checker found.
        violations: Vec<Violation>,
    },
    /// The mission changed the fleet size during the mission.
    #[error("interval {interval}: the mission stated {got} UAVs, the mission has {expected}")]
    FleetChanged {
        /// The decision interval k (0-based).
        interval: usize,
        /// Fleet size at the start, UAVs.
        expected: usize,
        /// Fleet size of this interval, UAVs.
        got: usize,
    },
    /// A trace or figure file could not be written or read.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A trace file does not have the expected content.
    #[error("{}, line {line}: {message}", .path.display())]
    BadTrace {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A resumed run's interval, flown again from its recorded decision, does not give the
    /// recorded row: the run is not the one that wrote the trace (other code, other settings).
    #[error(
        "interval {interval}: flown again from the trace, `{field}` is {got}, the trace records \
         {recorded}; the trace was not written by this run (start it again without --resume)"
    )]
    ResumeMismatch {
        /// The decision interval k (0-based).
        interval: usize,
        /// The first field that differs, as a JSON path such as `uavs[1].energy_j`.
        field: String,
        /// Its recorded value (JSON).
        recorded: String,
        /// Its value flown again (JSON).
        got: String,
    },
    /// A resumed run's settings differ from those of the run that wrote the trace.
    #[error(
        "{}: the recorded run has {field} = {recorded}, this run {got}; resume with the \
         recorded settings, or start again without --resume",
        .path.display()
    )]
    ResumeSettings {
        /// The file holding the recorded settings.
        path: PathBuf,
        /// The setting that differs, such as `solver`.
        field: String,
        /// Its recorded value (JSON).
        recorded: String,
        /// This run's value (JSON).
        got: String,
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

/// Why a mission configuration file was rejected; `Parse` and `Invalid` name the field.
#[derive(Debug, Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("{}: cannot read the file: {source}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The text is not valid TOML or JSON at all; the message gives the line and column.
    #[error("{message}")]
    Syntax {
        /// The parser's message, starting with `invalid TOML` or `invalid JSON`.
        message: String,
    },
    /// The text is not TOML/JSON of the configuration's shape (syntax error, unknown field,
    /// wrong type); `field` is the path where the parser stopped (`.` for the top level).
    #[error("field `{field}`: {message}")]
    Parse {
        /// Path such as `mapping.guidance.transition_m`.
        field: String,
        /// The parser's message.
        message: String,
    },
    /// A value is out of its domain.
    #[error("field `{field}`: {problem}")]
    Invalid {
        /// Path such as `mapping.overlap_factor`.
        field: String,
        /// What is wrong and how to fix it.
        problem: String,
    },
}

impl ConfigError {
    /// The path of the field at fault, if any.
    pub fn field(&self) -> Option<&str> {
        match self {
            ConfigError::Parse { field, .. } | ConfigError::Invalid { field, .. } => Some(field),
            ConfigError::Io { .. } | ConfigError::Syntax { .. } => None,
        }
    }
}
