//! The hidden `bench-worker` task: one backend on the instances of one group, in a process of
//! its own so that its peak memory is the backend's; results go to stdout one line each.

use std::io::Write;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use uavflow_solvers::{solve_interval, Backend, SolveError, SolveOptions, Solver, Status};

use super::record::{Measurement, Outcome};
use super::suite::{find_group, Instance};
use uavflow_sim::median;

/// Everything a worker needs, passed on its command line.
#[derive(Debug, Clone, PartialEq)]
pub struct WorkerArgs {
    /// Backend name.
    pub backend: String,
    /// Group identifier (`n08-t2`).
    pub group: String,
    /// Whether the group comes from the `--quick` suite.
    pub quick: bool,
    /// Per-solve time limit, s.
    pub time_limit_s: f64,
    /// Most runs per instance.
    pub repeats: u32,
    /// Index of the first instance of the group to solve (after a dead worker).
    pub from: usize,
}

impl WorkerArgs {
    /// The arguments after `bench-worker`.
    pub fn to_args(&self) -> Vec<String> {
        let mut v = vec![
            "--backend".into(),
            self.backend.clone(),
            "--group".into(),
            self.group.clone(),
            "--time-limit".into(),
            self.time_limit_s.to_string(),
            "--repeats".into(),
            self.repeats.to_string(),
            "--from".into(),
            self.from.to_string(),
        ];
        if self.quick {
            v.push("--quick".into());
        }
        v
    }

    fn parse(args: &[String]) -> Result<Self> {
        let mut w = WorkerArgs {
            backend: String::new(),
            group: String::new(),
            quick: false,
            time_limit_s: 0.0,
            repeats: 1,
            from: 0,
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let mut value = || it.next().with_context(|| format!("{a} needs a value"));
            match a.as_str() {
                "--backend" => w.backend = value()?.clone(),
                "--group" => w.group = value()?.clone(),
                "--time-limit" => w.time_limit_s = value()?.parse()?,
                "--repeats" => w.repeats = value()?.parse()?,
                "--from" => w.from = value()?.parse()?,
                "--quick" => w.quick = true,
                other => bail!("bench-worker: unknown option `{other}`"),
            }
        }
        Ok(w)
    }
}

/// Peak resident set size of this process so far (`VmHWM` of /proc/self/status), KiB.
pub fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Runs of an instance whose first run proved its answer in `first_s` seconds: all `repeats`
/// up to 0.1 s, at most 3 up to 1 s, and 1 beyond.
pub fn runs_for(first_s: f64, repeats: u32) -> u32 {
    if first_s <= 0.1 {
        repeats
    } else if first_s <= 1.0 {
        repeats.min(3)
    } else {
        1
    }
}

fn outcome(status: Status) -> Outcome {
    match status {
        Status::Optimal => Outcome::Optimal,
        Status::Infeasible => Outcome::Infeasible,
        Status::Feasible => Outcome::Feasible,
        Status::LimitReached => Outcome::LimitReached,
    }
}

/// Solves `instance` with `solver` as many times as [`runs_for`] says.
fn measure(
    solver: &dyn Solver,
    instance: &Instance,
    options: &SolveOptions,
    repeats: u32,
) -> Measurement {
    let name = solver.name();
    let interval = match instance.interval() {
        Ok(i) => i,
        Err(e) => {
            return Measurement::failed(&instance.name, name, Outcome::Error, format!("{e:#}"))
        }
    };
    let mut times = Vec::new();
    let mut first = None;
    let mut note = String::new();
    let mut runs = 1;
    while times.len() < runs as usize {
        let start = Instant::now();
        let result = solve_interval(solver, &interval, options);
        let seconds = start.elapsed().as_secs_f64();
        let solution = match result {
            Ok(s) => s.solution().clone(),
            Err(SolveError::TooLarge { message, .. }) => {
                return Measurement::failed(&instance.name, name, Outcome::TooLarge, message)
            }
            Err(e) => {
                return Measurement::failed(&instance.name, name, Outcome::Error, e.to_string())
            }
        };
        times.push(seconds);
        match &first {
            None => {
                if solution.status() == Status::Optimal || solution.status() == Status::Infeasible {
                    runs = runs_for(seconds, repeats.max(1));
                }
                first = Some(solution);
            }
            Some(f) => {
                if f.status() != solution.status() || f.energy_j() != solution.energy_j() {
                    note = format!(
                        "run {} answered {} {:?} J after {} {:?} J",
                        times.len(),
                        solution.status(),
                        solution.energy_j(),
                        f.status(),
                        f.energy_j()
                    );
                }
            }
        }
    }
    let Some(s) = first else {
        return Measurement::failed(&instance.name, name, Outcome::Error, "no run".into());
    };
    if note.is_empty() {
        note = s.reason().unwrap_or("").to_string();
    }
    Measurement {
        instance: instance.name.clone(),
        backend: name.to_string(),
        outcome: outcome(s.status()),
        energy_j: s.energy_j(),
        bound_j: s.bound_j(),
        median_s: median(&times),
        worst_s: times.iter().copied().fold(0.0, f64::max),
        runs: times.len() as u32,
        nodes: Some(s.stats().nodes),
        peak_rss_kib: peak_rss_kib(),
        note,
    }
}

/// Runs the worker; `args` are those after `bench-worker`.
pub fn run(args: &[String]) -> Result<()> {
    let w = WorkerArgs::parse(args)?;
    let mut out = std::io::stdout().lock();
    writeln!(out, "start\t{}", peak_rss_kib().unwrap_or(0))?;
    out.flush()?;
    let backend: Backend = w.backend.parse()?;
    let solver = backend.solver()?;
    let options = SolveOptions::default()
        .with_threads(1)?
        .with_time_limit_s(w.time_limit_s)?;
    let group = find_group(&w.group, w.quick)
        .with_context(|| format!("no group `{}` in the suite", w.group))?;
    for instance in group.instances.iter().skip(w.from) {
        let m = measure(solver.as_ref(), instance, &options, w.repeats);
        writeln!(out, "{}", m.to_line())?;
        out.flush()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeat_rule() {
        assert_eq!(runs_for(0.01, 5), 5);
        assert_eq!(runs_for(0.5, 5), 3);
        assert_eq!(runs_for(0.5, 2), 2);
        assert_eq!(runs_for(3.0, 5), 1);
    }

    #[test]
    fn worker_args_round_trip() {
        let w = WorkerArgs {
            backend: "enumerate".into(),
            group: "n03-t1".into(),
            quick: true,
            time_limit_s: 2.5,
            repeats: 3,
            from: 1,
        };
        assert_eq!(WorkerArgs::parse(&w.to_args()).unwrap(), w);
    }
}
