//! `uavflow`: the command line of uavflow. Each subcommand lives in its own module; this file
//! only parses the arguments, dispatches, and turns the outcome into the process exit status
//! (see [`exit::EXIT_CODES_HELP`]).

mod exit;
mod export;
mod input;
mod replay;
mod simulate;
mod solve;
mod text;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::exit::EXIT_CODES_HELP;

/// Energy-optimal routing, relaying and aggregation for a UAV fleet, one decision interval at a
/// time. SI units throughout (m, s, bit, bit/s, J).
#[derive(Debug, Parser)]
#[command(name = "uavflow", version, after_help = EXIT_CODES_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Solve one decision interval given as a snapshot file and print the plan.
    Solve(solve::SolveArgs),
    /// Write the exact MILP of one fixed-position decision interval as a free MPS or CPLEX LP
    /// file, for SCIP, HiGHS, Gurobi or CPLEX (objective in J, flows in packets per interval);
    /// a file with `motion` is refused.
    Export(export::ExportArgs),
    /// Fly a whole mission, one decision interval at a time, and write its trace (CSV, JSON
    /// Lines), summary and figures; Ctrl-C stops it after the interval in progress.
    Simulate(simulate::SimulateArgs),
    /// Solve the recorded intervals of a run again (from the snapshot files its `--snapshots`
    /// wrote) and report where the answers differ from the trace.
    Replay(replay::ReplayArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Solve(args) => solve::run(&args),
        Command::Export(args) => export::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Replay(args) => replay::run(&args),
    };
    match result {
        Ok(code) => code.into(),
        Err(failure) => {
            eprintln!("error: {:#}", failure.error);
            failure.code.into()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
