//! The search budget of the combinatorial backends (`enumerate`, `dp`): wall-clock limit and
//! stop flag, looked at every thousand units of work, and the memory budget a search reports
//! its size to.

use std::time::Instant;

use crate::SolveOptions;

/// Units of work between two looks at the clock and the stop flag.
const CHECK_EVERY: u32 = 1024;

/// Tracks the deadline and the stop flag of one solve.
#[derive(Debug)]
pub(crate) struct Budget<'o> {
    options: &'o SolveOptions,
    start: Instant,
    deadline: Option<Instant>,
    countdown: u32,
    stopped: bool,
    /// Whether the memory budget stopped the search.
    memory_out: bool,
    /// J per unit of the searched objective (the `dp` backend's is in units of the lightest
    /// energy weight), so that the absolute gap stays one in J.
    unit_j: f64,
}

impl<'o> Budget<'o> {
    /// Starts the clock of a solve with `options`' limits.
    pub fn new(options: &'o SolveOptions, start: Instant) -> Self {
        Budget {
            options,
            start,
            // A limit too far away to represent is no limit.
            deadline: options.time_limit().and_then(|d| start.checked_add(d)),
            countdown: CHECK_EVERY,
            stopped: false,
            memory_out: false,
            unit_j: 1.0,
        }
    }

    /// The same budget for a search whose objective is in units of `unit_j` J (> 0).
    pub fn in_units_of(mut self, unit_j: f64) -> Self {
        self.unit_j = unit_j;
        self
    }

    /// Counts one unit of work; true once the time limit has passed or a stop was requested.
    #[inline]
    pub fn tick(&mut self) -> bool {
        self.tick_many(1)
    }

    /// Counts `units` of work; true once the time limit has passed or a stop was requested.
    #[inline]
    pub fn tick_many(&mut self, units: u32) -> bool {
        if self.countdown > units {
            self.countdown -= units;
            return self.stopped;
        }
        self.countdown = CHECK_EVERY;
        self.stopped = self.stopped
            || self.options.stop_requested()
            || self.deadline.is_some_and(|d| Instant::now() >= d);
        self.stopped
    }

    /// Reports that the search holds `bytes` bytes now: past the options' memory budget the
    /// budget counts as run out (as at the time limit). True once it has run out.
    pub fn hold_bytes(&mut self, bytes: usize) -> bool {
        if bytes as u64 > self.options.memory_limit_bytes() {
            self.memory_out = true;
            self.stopped = true;
        }
        self.stopped
    }

    /// Whether the memory budget (rather than the clock or a stop request) ended the search.
    pub fn memory_out(&self) -> bool {
        self.memory_out
    }

    /// Whether the budget has run out (looks at the clock now).
    pub fn exhausted(&mut self) -> bool {
        self.countdown = 1;
        self.tick_many(1)
    }

    /// Seconds since the solve started.
    pub fn seconds(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// The solve's options.
    pub fn options(&self) -> &'o SolveOptions {
        self.options
    }

    /// The largest objective (in the search's units) a candidate may have and still improve on
    /// `incumbent_j` by more than the options' gaps; a subtree whose lower bound reaches it can
    /// be pruned.
    pub fn prune_at(&self, incumbent_j: f64) -> f64 {
        let o = self.options;
        incumbent_j - (o.relative_gap() * incumbent_j.abs()).max(o.absolute_gap_j() / self.unit_j)
    }
}
