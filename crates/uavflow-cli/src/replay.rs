//! `uavflow replay OUT_DIR`: solve the recorded intervals of a run again (from the snapshot
//! files its `--snapshots` wrote) and report, per interval and in total, where the answers
//! differ from the trace: status, energy beyond a relative tolerance, or the plan's links.
//! This is how two backends, or two versions of one, are compared on a whole mission.

use std::collections::BTreeSet;
use std::ops::RangeInclusive;
use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use uavflow_model::Node;
use uavflow_sim::record::RULE;
use uavflow_sim::trace::{read_jsonl, JSONL_FILE};
use uavflow_sim::TraceRow;
use uavflow_solvers::{solve_interval, Backend};

use crate::exit::{Code, Failure};
use crate::input::load_interval;
use crate::solve::{
    parse_backend, parse_memory_limit, parse_time_limit, solver_and_options, solver_help,
};

/// Exit statuses of `uavflow replay`.
const REPLAY_EXIT_HELP: &str = "\
Exit status:
  0  every replayed interval gives the trace's status and energy (within the tolerance)
  1  some interval differs (each is listed)
  2  the run folder, a snapshot or an option is invalid
  4  the solver failed";

/// Arguments of `uavflow replay`.
#[derive(Debug, Args)]
#[command(after_help = REPLAY_EXIT_HELP)]
pub struct ReplayArgs {
    /// The output folder of a finished or stopped `uavflow simulate` run (its `trace.jsonl`).
    #[arg(value_name = "OUT_DIR")]
    pub out: PathBuf,

    /// The run's snapshot folder (its `--snapshots DIR`); default `OUT_DIR/snapshots`.
    #[arg(long, value_name = "DIR")]
    pub snapshots: Option<PathBuf>,

    /// Solver backend for the replay, by name (default: the default backend).
    #[arg(
        long,
        value_name = "NAME",
        value_parser = parse_backend,
        default_value_t = Backend::default_backend(),
        help = solver_help(),
    )]
    pub solver: Backend,

    /// Only these intervals, `A..B` (both included, 0-based) or one `K`.
    #[arg(long, value_name = "A..B", value_parser = parse_range)]
    pub intervals: Option<RangeInclusive<usize>>,

    /// Wall-clock limit of each solve, s.
    #[arg(long, value_name = "SECONDS", value_parser = parse_time_limit)]
    pub time_limit: Option<f64>,

    /// Memory budget of each solve's search, MiB (at least 1); 2048 when absent.
    #[arg(
        long,
        value_name = "MIB",
        value_parser = parse_memory_limit,
        allow_negative_numbers = true
    )]
    pub memory_limit_mib: Option<u64>,

    /// Relative tolerance of an energy difference.
    #[arg(long, value_name = "REL", default_value_t = 1e-9, value_parser = parse_tolerance)]
    pub tolerance: f64,
}

/// Parses `A..B` or `K`.
fn parse_range(text: &str) -> Result<RangeInclusive<usize>, String> {
    let number = |s: &str| {
        s.trim()
            .parse::<usize>()
            .map_err(|_| format!("`{s}` is not an interval number (write, for example, 3..10)"))
    };
    match text.split_once("..") {
        Some((a, b)) => {
            let (a, b) = (number(a)?, number(b)?);
            if a > b {
                return Err(format!("the range {text} is empty: write A..B with A <= B"));
            }
            Ok(a..=b)
        }
        None => number(text).map(|k| k..=k),
    }
}

/// Parses `--tolerance`: a finite number >= 0.
fn parse_tolerance(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!(
            "`{text}` is not a relative tolerance (a number >= 0 such as 1e-9)"
        )),
    }
}

/// The links of a trace row, as (from, to, type).
fn trace_links(row: &TraceRow) -> BTreeSet<(usize, Node, usize)> {
    row.links
        .iter()
        .map(|l| (l.from, l.to.node(), l.data_type))
        .collect()
}

/// Runs `uavflow replay`.
pub fn run(args: &ReplayArgs) -> Result<Code, Failure> {
    let invalid = |e: String| Failure::new(Code::InvalidInput, anyhow!(e));
    let trace = args.out.join(JSONL_FILE);
    let rows = read_jsonl(&trace).map_err(|e| invalid(e.to_string()))?;
    let dir = args
        .snapshots
        .clone()
        .unwrap_or_else(|| args.out.join("snapshots"));
    let (solver, options) =
        solver_and_options(args.solver, args.time_limit, args.memory_limit_mib)?;
    let chosen: Vec<&TraceRow> = rows
        .iter()
        .filter(|r| {
            args.intervals
                .as_ref()
                .is_none_or(|k| k.contains(&r.interval))
        })
        .collect();
    if chosen.is_empty() {
        return Err(invalid(format!(
            "{}: no recorded interval to replay{}",
            trace.display(),
            args.intervals.as_ref().map_or(String::new(), |k| format!(
                " in {}..{}",
                k.start(),
                k.end()
            ))
        )));
    }
    let (mut differ, mut plans, mut rules) = (0usize, 0usize, 0usize);
    let (mut trace_j, mut replay_j) = (0.0, 0.0);
    for row in chosen.iter().copied() {
        let file = dir.join(format!("{}.json", row.interval));
        if !file.exists() {
            return Err(invalid(format!(
                "{}: missing; fly the run with `--snapshots {}` to replay it",
                file.display(),
                dir.display()
            )));
        }
        let interval = load_interval(&file)?;
        if row.status == RULE {
            // The mission decided this interval itself (a protocol): nothing to solve again.
            rules += 1;
            continue;
        }
        let answer = solve_interval(solver.as_ref(), &interval, &options).map_err(|e| {
            Failure::new(
                Code::SolverFailed,
                anyhow!("interval {}: {e}", row.interval),
            )
        })?;
        let s = answer.solution();
        let status = s.status().to_string();
        let energy = s.energy_j();
        trace_j += row.energy_j;
        replay_j += energy.unwrap_or(f64::NAN);
        let mut why = Vec::new();
        if status != row.status {
            why.push(format!("status {status}, trace {}", row.status));
        }
        match energy {
            Some(e) => {
                let scale = e.abs().max(row.energy_j.abs()).max(1e-300);
                let rel = (e - row.energy_j).abs() / scale;
                if rel > args.tolerance {
                    why.push(format!(
                        "energy {e:.9e} J, trace {:.9e} J ({rel:.1e} relative)",
                        row.energy_j
                    ));
                }
            }
            None => why.push(format!("no plan, trace {:.9e} J", row.energy_j)),
        }
        let same_plan = s.plan().is_some_and(|p| {
            let links: BTreeSet<(usize, Node, usize)> = p
                .plan()
                .links
                .iter()
                .map(|l| (l.from, l.to, l.data_type))
                .collect();
            links == trace_links(row)
        });
        if why.is_empty() {
            if !same_plan {
                plans += 1;
                println!(
                    "interval {}: another plan of the same energy (a tie)",
                    row.interval
                );
            }
            continue;
        }
        differ += 1;
        println!("interval {}: {}", row.interval, why.join("; "));
    }
    let solved = chosen.len() - rules;
    println!(
        "replayed {solved} of {} recorded intervals with {} ({} decided by the mission's own \
         rule, not solved again): {differ} differ{}; energy {trace_j:.9e} J in the trace, \
         {replay_j:.9e} J replayed",
        chosen.len(),
        solver.name(),
        rules,
        if plans > 0 {
            format!(", {plans} other plans of the same energy")
        } else {
            String::new()
        }
    );
    Ok(if differ > 0 {
        Code::Infeasible
    } else {
        Code::Plan
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_tolerances_parse_or_say_why() {
        assert_eq!(parse_range("3..10"), Ok(3..=10));
        assert_eq!(parse_range("7"), Ok(7..=7));
        assert!(parse_range("10..3").unwrap_err().contains("empty"));
        assert!(parse_range("a..3").unwrap_err().contains("`a`"));
        assert_eq!(parse_tolerance("1e-6"), Ok(1e-6));
        assert!(parse_tolerance("-1").is_err());
    }
}
