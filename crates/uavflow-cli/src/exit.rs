//! Exit statuses of `uavflow` and the error type that carries one.

use std::process::ExitCode;

/// The exit status of a `uavflow` run; the numbers are part of the command line's contract.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Code {
    /// 0: a plan was found (status `optimal` or `feasible`).
    Plan = 0,
    /// 1: the interval is proven infeasible (the report is still printed).
    Infeasible = 1,
    /// 2: invalid or unreadable input, or bad command-line options (nothing on stdout).
    InvalidInput = 2,
    /// 3: a limit stopped the solver before any plan was found (status `limit_reached`).
    LimitReached = 3,
    /// 4: the solver failed (backend bug, instance too large) or the output could not be
    /// written.
    SolverFailed = 4,
}

impl From<Code> for ExitCode {
    fn from(code: Code) -> ExitCode {
        ExitCode::from(code as u8)
    }
}

/// The exit-status table shown at the end of `--help`.
pub const EXIT_CODES_HELP: &str = "\
Exit status:
  0  a plan was found (status `optimal` or `feasible`)
  1  the interval is proven infeasible (the report, with its reason, is still printed)
  2  the snapshot is invalid or unreadable, or an option is bad; nothing is printed on
     stdout and stderr names the file, the field and what is wrong
  3  a limit (such as --time-limit) stopped the solver before it found any plan
     (status `limit_reached`; the report is still printed)
  4  the solver failed (a backend bug, or an instance too large for the backend), or the
     output could not be written";

/// A failed run: the exit status and the error to print on stderr.
#[derive(Debug)]
pub struct Failure {
    /// Exit status of the process.
    pub code: Code,
    /// What went wrong; printed as `error: {error:#}` (context chain joined by `: `).
    pub error: anyhow::Error,
}

impl Failure {
    /// A failure with exit status `code`.
    pub fn new(code: Code, error: impl Into<anyhow::Error>) -> Failure {
        Failure {
            code,
            error: error.into(),
        }
    }
}
