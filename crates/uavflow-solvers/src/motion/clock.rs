//! The wall clock and stop flag of one motion solve, and the options each fixed-position
//! subproblem gets: the same gaps and stop flag, with what is left of the time limit.

use std::borrow::Cow;
use std::time::{Duration, Instant};

use crate::error::SolveError;
use crate::options::SolveOptions;

/// Deadline and stop flag of one motion solve.
#[derive(Debug)]
pub(crate) struct Clock<'o> {
    options: &'o SolveOptions,
    start: Instant,
    deadline: Option<Instant>,
}

impl<'o> Clock<'o> {
    /// Starts the clock of a solve with `options`' limits at `start`.
    pub fn new(options: &'o SolveOptions, start: Instant) -> Clock<'o> {
        Clock {
            options,
            start,
            // A limit too far away to represent is no limit.
            deadline: options.time_limit().and_then(|d| start.checked_add(d)),
        }
    }

    /// The options of the whole solve.
    pub fn options(&self) -> &'o SolveOptions {
        self.options
    }

    /// Seconds since the solve started.
    pub fn seconds(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// Time left before the deadline (`None`: no time limit); zero once it has passed.
    fn remaining(&self) -> Option<Duration> {
        self.deadline
            .map(|d| d.saturating_duration_since(Instant::now()))
    }

    /// Seconds left before the deadline; infinite without a time limit.
    #[cfg_attr(not(feature = "clarabel"), allow(dead_code))]
    pub fn remaining_s(&self) -> f64 {
        self.remaining().map_or(f64::INFINITY, |r| r.as_secs_f64())
    }

    /// Whether the time limit has passed or a stop was requested.
    pub fn expired(&self) -> bool {
        self.options.stop_requested() || self.remaining().is_some_and(|r| r.is_zero())
    }

    /// `base` with the time left as its time limit, for one subproblem; `None` once the clock
    /// has expired. Without a time limit `base` is lent as it is.
    pub fn limited<'b>(
        &self,
        base: &'b SolveOptions,
    ) -> Result<Option<Cow<'b, SolveOptions>>, SolveError> {
        if self.expired() {
            return Ok(None);
        }
        match self.remaining() {
            None => Ok(Some(Cow::Borrowed(base))),
            Some(left) => Ok(Some(Cow::Owned(
                base.clone().with_time_limit_s(left.as_secs_f64())?,
            ))),
        }
    }
}
