//! `uavflow solve FILE`: solve one decision interval (fixed positions, or a tracking interval
//! whose motion is decided too) and print the plan as a table or as the snapshot contract's
//! JSON.

use std::io::Write;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::time::Duration;

use anyhow::anyhow;
use clap::{Args, ValueEnum};
use uavflow_model::Interval;
use uavflow_solvers::decomp::Decomp;
use uavflow_solvers::report::SolutionReport;
use uavflow_solvers::{
    solve_interval, Backend, IntervalSolution, SolveError, SolveOptions, Solver, Status,
};

use crate::exit::{Code, Failure, EXIT_CODES_HELP};
use crate::input::load_interval;
use crate::text;

/// How `solve` prints its answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// A table for people: roles, energies (mJ or the unit in the header), loads (kbit, % of B*h).
    Text,
    /// The JSON answer of the snapshot contract (energies in J, loads in bit, time in s).
    Json,
}

/// Arguments of `uavflow solve`.
#[derive(Debug, Args)]
#[command(after_help = EXIT_CODES_HELP)]
pub struct SolveArgs {
    /// Snapshot of one decision interval: a JSON file in the snapshot format (SI units: m, s,
    /// bit, bit/s, J). With `target` the sensors are chosen against the tracked target; with
    /// `motion` too, every UAV's speed and heading are decided as well (the backend then routes
    /// each candidate's end positions, and the answer adds `motion` and `information`).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,

    /// Solver backend, by name. Without it: `dp`, and for a fixed-sensor fleet past its sizes
    /// (more than 32 UAVs or 18 sensors of a type) `decomp`, which says so and prints the gap.
    #[arg(
        long,
        value_name = "NAME",
        value_parser = parse_backend,
        help = solve_solver_help(),
    )]
    pub solver: Option<Backend>,

    /// Wall-clock limit of the solve, in seconds (a positive number such as 0.5); no limit when
    /// absent. If it stops the search with a plan the status is `feasible` (with a lower bound),
    /// without one `limit_reached` (exit status 3).
    #[arg(
        long,
        value_name = "SECONDS",
        value_parser = parse_time_limit,
        allow_negative_numbers = true
    )]
    pub time_limit: Option<f64>,

    /// Memory budget of the search, MiB (a whole number, at least 1); 2048 when absent. Past it
    /// `dp` stops like at the time limit: `feasible` with a lower bound, or `limit_reached`.
    #[arg(
        long,
        value_name = "MIB",
        value_parser = parse_memory_limit,
        allow_negative_numbers = true
    )]
    pub memory_limit_mib: Option<u64>,

    /// Output format on stdout: `text`, a table for people (energies in mJ or the unit shown in
    /// the header, loads in kbit and % of B*h), or `json`, the snapshot contract's answer
    /// (energies in J, loads in bit, time in s).
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t = Format::Text)]
    pub format: Format,
}

/// The help line of `--solver`, listing the backends compiled into this build.
pub(crate) fn solver_help() -> String {
    let names: Vec<&str> = Backend::compiled().iter().map(|b| b.name()).collect();
    format!(
        "Solver backend, by name; compiled into this build: {}",
        names.join(", ")
    )
}

/// The help line of `solve --solver`: the compiled backends and the default with its fallback.
fn solve_solver_help() -> String {
    format!(
        "{}; default `{}`, and `decomp` (parts solved by `dp`, with a proven bound) when the \
         fleet is past the exact backends' sizes",
        solver_help(),
        Backend::default_backend()
    )
}

/// The line `solve` prints when it picked `decomp` by itself.
fn decomposed_line(n: usize, parts: usize) -> String {
    format!(
        "fleet of {n} UAVs past the exact backends' sizes: decomposed into {parts} parts (decomp)"
    )
}

/// Solves `interval` with `solver`; without a `--solver` (`chosen` false), a fixed interval
/// the backend refuses as too large goes to `decomp`, with the line that says so.
fn solve_or_decompose(
    solver: &dyn Solver,
    chosen: bool,
    interval: &Interval,
    options: &SolveOptions,
) -> Result<(IntervalSolution, Option<String>), SolveError> {
    match (solve_interval(solver, interval, options), interval) {
        (Err(SolveError::TooLarge { .. }), Interval::Fixed(p)) if !chosen => {
            let (solution, stats) = Decomp::default().solve_with_stats(p, options)?;
            let line = decomposed_line(p.n(), stats.parts);
            Ok((IntervalSolution::fixed(p.clone(), solution), Some(line)))
        }
        (answer, _) => answer.map(|a| (a, None)),
    }
}

/// Parses `--solver`: a compiled backend, or an error that lists the compiled ones.
pub(crate) fn parse_backend(name: &str) -> Result<Backend, String> {
    name.parse::<Backend>().map_err(|e| e.to_string())
}

/// Parses `--time-limit`: a finite, positive number of seconds that a [`Duration`] can hold.
pub(crate) fn parse_time_limit(text: &str) -> Result<f64, String> {
    let seconds: f64 = text.trim().parse().map_err(|_| {
        format!("`{text}` is not a number of seconds (write, for example, 0.5 or 10)")
    })?;
    if !(seconds.is_finite() && seconds > 0.0) {
        return Err(format!(
            "the time limit must be a positive number of seconds, got {text}"
        ));
    }
    if Duration::try_from_secs_f64(seconds).is_err() {
        return Err(format!("the time limit of {text} s is too large"));
    }
    Ok(seconds)
}

/// Parses `--memory-limit-mib`: a whole number of MiB, at least 1.
pub(crate) fn parse_memory_limit(text: &str) -> Result<u64, String> {
    match text.trim().parse::<u64>() {
        Ok(mib) if mib >= 1 => Ok(mib),
        _ => Err(format!(
            "`{text}` is not a memory budget: write a whole number of MiB, at least 1 (for \
             example 512)"
        )),
    }
}

/// The solver of `backend` and the options of a solve with `time_limit` (s) and
/// `memory_limit_mib` (MiB; each the default when absent), or an invalid-input failure.
pub(crate) fn solver_and_options(
    backend: Backend,
    time_limit: Option<f64>,
    memory_limit_mib: Option<u64>,
) -> Result<(Box<dyn Solver>, SolveOptions), Failure> {
    let mut options = SolveOptions::default();
    if let Some(seconds) = time_limit {
        options = options
            .with_time_limit_s(seconds)
            .map_err(|e| Failure::new(Code::InvalidInput, e))?;
    }
    if let Some(mib) = memory_limit_mib {
        options = options
            .with_memory_limit_bytes(mib.saturating_mul(1 << 20))
            .map_err(|e| Failure::new(Code::InvalidInput, e))?;
    }
    let solver = backend
        .solver()
        .map_err(|e| Failure::new(Code::InvalidInput, e))?;
    Ok((solver, options))
}

/// The exit status that a solution's status calls for.
fn code_of(status: Status) -> Code {
    match status {
        Status::Optimal | Status::Feasible => Code::Plan,
        Status::Infeasible => Code::Infeasible,
        Status::LimitReached => Code::LimitReached,
    }
}

/// Runs `uavflow solve`: reads and validates the snapshot, solves it, prints the answer on
/// stdout, and returns the exit status. Nothing is printed on stdout when it fails.
pub fn run(args: &SolveArgs) -> Result<Code, Failure> {
    let interval = load_interval(&args.file)?;
    let backend = args.solver.unwrap_or_else(Backend::default_backend);
    let (solver, options) = solver_and_options(backend, args.time_limit, args.memory_limit_mib)?;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        solve_or_decompose(solver.as_ref(), args.solver.is_some(), &interval, &options)
    }));
    let (answer, note) = match outcome {
        Ok(Ok(answer)) => answer,
        Ok(Err(e @ SolveError::InvalidOptions { .. })) => {
            return Err(Failure::new(Code::InvalidInput, e))
        }
        Ok(Err(e)) => {
            return Err(Failure::new(
                Code::SolverFailed,
                anyhow!("{}: {e}", args.file.display()),
            ))
        }
        Err(_) => {
            return Err(Failure::new(
                Code::SolverFailed,
                anyhow!(
                    "{}: solver `{}` panicked (a bug in the backend; the message is above)",
                    args.file.display(),
                    solver.name()
                ),
            ))
        }
    };
    let output = match args.format {
        Format::Json => {
            let mut json = SolutionReport::of_interval(&interval, &answer).to_json();
            json.push('\n');
            json
        }
        Format::Text => {
            let text = text::render_interval(&args.file, &interval, &answer);
            match &note {
                Some(line) => format!("{line}\n{text}"),
                None => text,
            }
        }
    };
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_all(output.as_bytes())
        .and_then(|()| stdout.flush())
        .map_err(|e| Failure::new(Code::SolverFailed, anyhow!("cannot write the output: {e}")))?;
    Ok(code_of(answer.solution().status()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_limits_must_be_positive_finite_numbers() {
        assert_eq!(parse_time_limit("0.5"), Ok(0.5));
        assert_eq!(parse_time_limit("10"), Ok(10.0));
        for bad in ["-1", "0", "-0", "nan", "inf", "abc", "", "1e300"] {
            assert!(parse_time_limit(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn unknown_solver_lists_the_compiled_ones() {
        let err = parse_backend("scip").unwrap_err();
        for b in Backend::compiled() {
            assert!(err.contains(b.name()), "{err}");
        }
    }

    #[test]
    fn statuses_map_to_exit_codes() {
        assert_eq!(code_of(Status::Optimal), Code::Plan);
        assert_eq!(code_of(Status::Feasible), Code::Plan);
        assert_eq!(code_of(Status::Infeasible), Code::Infeasible);
        assert_eq!(code_of(Status::LimitReached), Code::LimitReached);
    }
}
