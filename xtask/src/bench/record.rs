//! One measurement (a backend on an instance) and the line format in which a worker process
//! reports it to the harness.

use std::fmt;
use std::str::FromStr;

use anyhow::{bail, Context, Result};

/// What a backend answered, including the harness's own outcomes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Proven optimal.
    Optimal,
    /// Proven infeasible.
    Infeasible,
    /// The time limit stopped the search with a plan and a bound.
    Feasible,
    /// The time limit stopped the search before any plan was found.
    LimitReached,
    /// The backend refused the instance (`SolveError::TooLarge`).
    TooLarge,
    /// The backend returned an error, or its worker died or hung.
    Error,
    /// Not run: the backend reached the time limit on every instance of a smaller group of the
    /// same kind.
    Skipped,
}

impl Outcome {
    /// Whether the answer is a proof (an optimum or infeasibility), so that its time counts as a
    /// time to proof.
    pub fn proved(self) -> bool {
        matches!(self, Outcome::Optimal | Outcome::Infeasible)
    }

    /// Whether a time limit stopped the search.
    pub fn at_limit(self) -> bool {
        matches!(self, Outcome::Feasible | Outcome::LimitReached)
    }

    fn as_str(self) -> &'static str {
        match self {
            Outcome::Optimal => "optimal",
            Outcome::Infeasible => "infeasible",
            Outcome::Feasible => "feasible",
            Outcome::LimitReached => "limit_reached",
            Outcome::TooLarge => "too_large",
            Outcome::Error => "error",
            Outcome::Skipped => "skipped",
        }
    }
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for Outcome {
    type Err = anyhow::Error;

    fn from_str(s: &str) -> Result<Self> {
        Ok(match s {
            "optimal" => Outcome::Optimal,
            "infeasible" => Outcome::Infeasible,
            "feasible" => Outcome::Feasible,
            "limit_reached" => Outcome::LimitReached,
            "too_large" => Outcome::TooLarge,
            "error" => Outcome::Error,
            "skipped" => Outcome::Skipped,
            other => bail!("unknown outcome `{other}`"),
        })
    }
}

/// One backend on one instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// Instance name.
    pub instance: String,
    /// Backend name (`scip` for the external column).
    pub backend: String,
    /// What it answered.
    pub outcome: Outcome,
    /// Energy of its plan, J.
    pub energy_j: Option<f64>,
    /// Its proven lower bound, J.
    pub bound_j: Option<f64>,
    /// Median wall-clock time of the runs, s.
    pub median_s: f64,
    /// Slowest run, s.
    pub worst_s: f64,
    /// Runs measured.
    pub runs: u32,
    /// Search nodes of the first run.
    pub nodes: Option<u64>,
    /// Peak resident memory of the measuring process up to and including this instance, KiB.
    pub peak_rss_kib: Option<u64>,
    /// Free text: the refusal or error message.
    pub note: String,
}

impl Measurement {
    /// A measurement without a solve (refusal, error, dead worker).
    pub fn failed(instance: &str, backend: &str, outcome: Outcome, note: String) -> Self {
        Measurement {
            instance: instance.to_string(),
            backend: backend.to_string(),
            outcome,
            energy_j: None,
            bound_j: None,
            median_s: 0.0,
            worst_s: 0.0,
            runs: 0,
            nodes: None,
            peak_rss_kib: None,
            note,
        }
    }

    /// Relative gap (energy - bound) / energy of a plan stopped by a limit.
    pub fn gap(&self) -> Option<f64> {
        match (self.energy_j, self.bound_j) {
            (Some(e), Some(b)) if e > 0.0 => Some(((e - b) / e).max(0.0)),
            _ => None,
        }
    }

    /// The worker protocol line (tab-separated, starting with `result`).
    pub fn to_line(&self) -> String {
        let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
        format!(
            "result\t{}\t{}\t{}\t{}\t{}\t{:e}\t{:e}\t{}\t{}\t{}\t{}",
            self.instance,
            self.backend,
            self.outcome,
            opt(self.energy_j),
            opt(self.bound_j),
            self.median_s,
            self.worst_s,
            self.runs,
            self.nodes.map_or(String::new(), |n| n.to_string()),
            self.peak_rss_kib.map_or(String::new(), |n| n.to_string()),
            one_line(&self.note)
        )
    }

    /// Parses a line written by [`Measurement::to_line`] (or the SCIP script).
    pub fn from_line(line: &str) -> Result<Self> {
        let f: Vec<&str> = line.trim_end_matches(['\r', '\n']).split('\t').collect();
        if f.len() != 12 || f[0] != "result" {
            bail!("malformed worker line: {line:?}");
        }
        let opt_f = |s: &str| -> Result<Option<f64>> {
            if s.is_empty() {
                Ok(None)
            } else {
                s.parse().map(Some).with_context(|| format!("number {s:?}"))
            }
        };
        let opt_u = |s: &str| -> Result<Option<u64>> {
            if s.is_empty() {
                Ok(None)
            } else {
                s.parse().map(Some).with_context(|| format!("count {s:?}"))
            }
        };
        Ok(Measurement {
            instance: f[1].to_string(),
            backend: f[2].to_string(),
            outcome: f[3].parse()?,
            energy_j: opt_f(f[4])?,
            bound_j: opt_f(f[5])?,
            median_s: f[6].parse().with_context(|| format!("time {:?}", f[6]))?,
            worst_s: f[7].parse().with_context(|| format!("time {:?}", f[7]))?,
            runs: f[8].parse().with_context(|| format!("runs {:?}", f[8]))?,
            nodes: opt_u(f[9])?,
            peak_rss_kib: opt_u(f[10])?,
            note: f[11].to_string(),
        })
    }
}

/// `text` on one line without tabs (for the line protocol and the CSV).
pub fn one_line(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_round_trip() {
        let m = Measurement {
            instance: "n05-t2-loosebw-nobat-s1".into(),
            backend: "highs".into(),
            outcome: Outcome::Feasible,
            energy_j: Some(1.25e-3),
            bound_j: Some(1.2e-3),
            median_s: 0.5,
            worst_s: 0.75,
            runs: 3,
            nodes: Some(17),
            peak_rss_kib: Some(4096),
            note: "a\tb\nc".into(),
        };
        let back = Measurement::from_line(&m.to_line()).unwrap();
        assert_eq!(back.note, "a b c");
        assert_eq!(back.energy_j, m.energy_j);
        assert_eq!(back.outcome, m.outcome);
        assert!(Measurement::from_line("garbage").is_err());
    }
}
