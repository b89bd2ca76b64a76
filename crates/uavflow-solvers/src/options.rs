//! Options shared by every backend: limits (time, memory), gaps, threads and a stop flag.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use crate::error::SolveError;

/// Default memory budget of one solve's search structures, bytes (2 GiB): see
/// [`SolveOptions::with_memory_limit_bytes`].
pub const DEFAULT_MEMORY_LIMIT_BYTES: u64 = 2 << 30;

/// Limits and tolerances common to all backends. Build with [`SolveOptions::default`] and the
/// `with_*` methods, which validate their argument.
#[derive(Debug, Clone)]
pub struct SolveOptions {
    time_limit: Option<Duration>,
    memory_limit_bytes: u64,
    relative_gap: f64,
    absolute_gap_j: f64,
    threads: usize,
    stop: Option<Arc<AtomicBool>>,
}

impl Default for SolveOptions {
    /// No time limit, a memory budget of [`DEFAULT_MEMORY_LIMIT_BYTES`], relative gap 1e-7,
    /// absolute gap 1e-12 J, one thread, no stop flag.
    /// (1e-7 keeps every exact backend's optimum within the parity tests' 1e-6 of the others.)
    fn default() -> Self {
        SolveOptions {
            time_limit: None,
            memory_limit_bytes: DEFAULT_MEMORY_LIMIT_BYTES,
            relative_gap: 1e-7,
            absolute_gap_j: 1e-12,
            threads: 1,
            stop: None,
        }
    }
}

impl SolveOptions {
    /// Sets the wall-clock limit of one solve, s; must be finite and positive.
    pub fn with_time_limit_s(mut self, seconds: f64) -> Result<Self, SolveError> {
        let limit = Duration::try_from_secs_f64(seconds)
            .ok()
            .filter(|_| seconds > 0.0)
            .ok_or_else(|| SolveError::InvalidOptions {
                field: "time_limit",
                problem: format!("must be a positive, finite number of seconds, got {seconds}"),
            })?;
        self.time_limit = Some(limit);
        Ok(self)
    }

    /// Sets the memory budget of one solve, bytes (at least 1 MiB): the `dp` backend counts
    /// what its coupled search keeps (open nodes, known forests, memo) and stops like at the
    /// time limit when that passes the budget, with its best plan and a proven bound (status
    /// `feasible`, or `limit_reached` without a plan). Its per-type DP tables are not counted
    /// (at most a few hundred MB at 18 tracked UAVs). Other backends ignore it.
    pub fn with_memory_limit_bytes(mut self, bytes: u64) -> Result<Self, SolveError> {
        if bytes < 1 << 20 {
            return Err(SolveError::InvalidOptions {
                field: "memory_limit_bytes",
                problem: format!("must be at least 1 MiB (1048576 bytes), got {bytes}"),
            });
        }
        self.memory_limit_bytes = bytes;
        Ok(self)
    }

    /// Sets the relative optimality gap (dimensionless, in [0, 1)): optimal means
    /// energy - bound <= max(relative_gap * energy, absolute_gap_j).
    pub fn with_relative_gap(mut self, gap: f64) -> Result<Self, SolveError> {
        if !(gap.is_finite() && (0.0..1.0).contains(&gap)) {
            return Err(SolveError::InvalidOptions {
                field: "relative_gap",
                problem: format!("must lie in [0, 1), got {gap}"),
            });
        }
        self.relative_gap = gap;
        Ok(self)
    }

    /// Sets the absolute optimality gap, J; must be finite and non-negative.
    pub fn with_absolute_gap_j(mut self, gap: f64) -> Result<Self, SolveError> {
        if !(gap.is_finite() && gap >= 0.0) {
            return Err(SolveError::InvalidOptions {
                field: "absolute_gap_j",
                problem: format!("must be zero or positive (J), got {gap}"),
            });
        }
        self.absolute_gap_j = gap;
        Ok(self)
    }

    /// Sets the number of threads a backend may use (at least 1).
    pub fn with_threads(mut self, threads: usize) -> Result<Self, SolveError> {
        if threads == 0 {
            return Err(SolveError::InvalidOptions {
                field: "threads",
                problem: "must be at least 1".into(),
            });
        }
        self.threads = threads;
        Ok(self)
    }

    /// Sets a flag that, once true, asks the backend to stop and return what it has.
    pub fn with_stop_flag(mut self, stop: Arc<AtomicBool>) -> Self {
        self.stop = Some(stop);
        self
    }

    /// Wall-clock limit of one solve, if any.
    pub fn time_limit(&self) -> Option<Duration> {
        self.time_limit
    }

    /// Memory budget of one solve's search structures, bytes (honoured by `dp`).
    pub fn memory_limit_bytes(&self) -> u64 {
        self.memory_limit_bytes
    }

    /// Relative optimality gap (dimensionless).
    pub fn relative_gap(&self) -> f64 {
        self.relative_gap
    }

    /// Absolute optimality gap, J.
    pub fn absolute_gap_j(&self) -> f64 {
        self.absolute_gap_j
    }

    /// Threads a backend may use.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// The stop flag, if one was set (for backends that poll it themselves).
    pub fn stop_flag(&self) -> Option<&Arc<AtomicBool>> {
        self.stop.as_ref()
    }

    /// Whether the stop flag has been raised.
    pub fn stop_requested(&self) -> bool {
        self.stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
    }

    /// Whether `energy_j` is proven optimal by `bound_j` within the gaps.
    pub fn gap_closed(&self, energy_j: f64, bound_j: f64) -> bool {
        energy_j - bound_j <= (self.relative_gap * energy_j.abs()).max(self.absolute_gap_j)
    }
}
