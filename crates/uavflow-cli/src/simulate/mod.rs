//! `uavflow simulate MISSION`: fly a whole mission, one decision interval at a time, with a
//! progress bar on stderr, Ctrl-C to stop after the current interval, the trace in the output
//! folder and a summary table on stdout. This module holds what every mission shares (the
//! subcommands, Ctrl-C, progress, the run itself); each mission's own file, figures and table
//! live in its submodule.

mod mapping;
mod resume;
mod tracking;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::anyhow;
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use uavflow_mission::Mission;
use uavflow_protocols::Strategy;
use uavflow_sim::{
    Observer, Outcome, RunInfo, RunOptions, Runner, SimError, SnapshotWriter, StopReason, Summary,
    TraceRow, TraceWriter,
};
use uavflow_solvers::Solver;

use crate::exit::{Code, Failure};

/// Exit statuses of `uavflow simulate`.
const SIMULATE_EXIT_HELP: &str = "\
Exit status:
  0  the run ended and its trace is complete: mission complete, a battery ran out, the
     interval limit, or Ctrl-C (the run stops after the interval in progress); the summary
     says which
  1  an interval was infeasible for a reason other than the batteries (the trace holds the
     intervals before it)
  2  the mission file or an option is invalid; stderr names the field
  3  a solver limit stopped an interval before any plan was found
  4  the solver failed, or the trace or figures could not be written";

/// The file with the configuration of a run, written next to its trace.
const CONFIG_FILE: &str = "config.toml";

/// Arguments of `uavflow simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The mission to fly.
    #[command(subcommand)]
    pub mission: MissionCommand,
}

/// The missions `simulate` can fly.
#[derive(Debug, Subcommand)]
pub enum MissionCommand {
    /// Survey a rectangle along lawn-mower lanes (the paper's area mapping): the overlap of the
    /// UAVs' footprints fixes the data types of every 5 s interval, the solver routes and
    /// aggregates them. Without --config the paper's setting runs (3 UAVs, 3000 m x 3000 m,
    /// r_s = 100 m, zeta = 0.5, B = 10 Mbit/s).
    #[command(after_help = SIMULATE_EXIT_HELP)]
    Mapping(mapping::MappingArgs),
    /// Track a moving target (the paper's target tracking): every 1 s the optimiser chooses
    /// which UAVs sense, the routing and aggregation, and every UAV's speed and heading,
    /// against the information filter's prediction. Without --config the paper's setting runs
    /// (3 UAVs, B = 7 kbit/s, pi_min = 6 with ln, 10 J each, 60 intervals).
    #[command(after_help = SIMULATE_EXIT_HELP)]
    Tracking(tracking::TrackingArgs),
}

/// Runs `uavflow simulate`.
pub fn run(args: &SimulateArgs) -> Result<Code, Failure> {
    match &args.mission {
        MissionCommand::Mapping(m) => mapping::run(m),
        MissionCommand::Tracking(t) => tracking::run(t),
    }
}

/// The flags every mission takes beside its own.
#[derive(Debug, Args)]
pub struct RunFlags {
    /// Who routes (overrides the mission file's `strategy`): `optimal` (the optimiser),
    /// `optimal-lifetime` (the optimiser with energy weights w_i = e_i(0) / e_i(k), initial
    /// over remaining battery), or a protocol: `direct`, `mte`, `leach`, `leach-c`, `pegasis`.
    #[arg(long, value_name = "NAME", value_parser = parse_strategy)]
    pub strategy: Option<Strategy>,

    /// With finite batteries, when the run stops as UAVs run out of energy (overrides
    /// `run.until`): `first` (FND), `half` (HND) or `last` (LND, the default). A UAV that is
    /// out no longer senses or relays, and the others fly on.
    #[arg(long, value_name = "WHEN", value_parser = parse_until)]
    pub until: Option<uavflow_sim::Until>,

    /// Also write every interval's problem as a snapshot file `DIR/k.json` (k = 0, 1, ...),
    /// before it is decided, so that `uavflow solve DIR/k.json` solves interval k again.
    #[arg(long, value_name = "DIR")]
    pub snapshots: Option<PathBuf>,

    /// Continue the run in --out that stopped (Ctrl-C, kill, crash) from its last complete
    /// interval in trace.jsonl (a partly written last line is dropped): the recorded intervals
    /// are flown again from their recorded decisions, without solving, which rebuilds the
    /// mission's state, and must give the recorded rows; then the run solves on. The finished
    /// trace, summary and figures are those of an uninterrupted run. The settings (mission
    /// file, options, --solver) must be the recorded run's (config.toml, run.json in --out);
    /// a difference is an error naming it.
    #[arg(long)]
    pub resume: bool,
}

impl RunFlags {
    /// Applies `--strategy` and `--until` over the mission file's `strategy` and `run.until`.
    fn apply(&self, run: &mut uavflow_sim::RunSettings, strategy: &mut Strategy) {
        if let Some(s) = self.strategy {
            *strategy = s;
        }
        if let Some(u) = self.until {
            run.until = u;
        }
    }
}

/// Parses `--strategy NAME` (clap reports the error and exits 2).
fn parse_strategy(s: &str) -> Result<Strategy, String> {
    s.parse()
        .map_err(|e: uavflow_protocols::ProtocolError| e.to_string())
}

/// An invalid-input failure (exit 2) whose message starts with the file, when there is one.
fn invalid(e: impl std::fmt::Display, file: Option<&Path>) -> Failure {
    let message = match file {
        Some(f) if !e.to_string().starts_with(&f.display().to_string()) => {
            format!("{}: {e}", f.display())
        }
        _ => e.to_string(),
    };
    Failure::new(Code::InvalidInput, anyhow!(message))
}

/// A failure of the solver or of the output files (exit 4).
fn failed(e: impl Into<anyhow::Error>) -> Failure {
    Failure::new(Code::SolverFailed, e)
}

/// Flies `mission` with `solver`: Ctrl-C handling, the trace files and `config.toml` (the text
/// `config_toml`) in `out`, every interval's snapshot in `flags.snapshots` when given, and a
/// progress bar; with `flags.resume`, continues the run recorded in `out`.
fn fly(
    mission: &mut dyn Mission,
    solver: &dyn Solver,
    options: RunOptions,
    out: &Path,
    flags: &RunFlags,
    config_toml: &str,
) -> Result<Outcome, Failure> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    // A second handler cannot be installed in one process; the run then ignores Ctrl-C.
    let _ = ctrlc::set_handler(move || {
        if flag.swap(true, Ordering::SeqCst) {
            // Second Ctrl-C: quit now; the trace files already hold every finished interval.
            std::process::exit(130);
        }
        eprintln!("\nCtrl-C: stopping after the interval in progress (Ctrl-C again: quit now)");
    });

    let (mut writer, replay) = if flags.resume {
        resume::open(out, config_toml)?
    } else {
        resume::warn_if_replacing(out);
        let writer = TraceWriter::create(out).map_err(failed)?;
        let config_path = out.join(CONFIG_FILE);
        std::fs::write(&config_path, config_toml)
            .map_err(|e| failed(anyhow!("{}: {e}", config_path.display())))?;
        (writer, Vec::new())
    };
    let mut progress = Progress::default();
    let mut questions = flags
        .snapshots
        .as_deref()
        .map(SnapshotWriter::create)
        .transpose()
        .map_err(failed)?;
    let mut runner = Runner::new(mission, solver)
        .options(options)
        .stop_flag(stop)
        .resume(replay)
        .observer(&mut writer)
        .observer(&mut progress);
    if let Some(q) = questions.as_mut() {
        runner = runner.observer(q);
    }
    runner.run().map_err(|e| {
        if flags.resume {
            resume::failure(e)
        } else {
            failed(e)
        }
    })
}

/// The exit status of a run that ended normally.
fn exit_code(stop: &StopReason) -> Code {
    match stop {
        StopReason::Infeasible { .. } => Code::Infeasible,
        StopReason::LimitReached { .. } => Code::LimitReached,
        StopReason::MissionComplete
        | StopReason::BatteryDepleted { .. }
        | StopReason::Interrupted
        | StopReason::IntervalLimit => Code::Plan,
    }
}

/// A progress bar on stderr: intervals done, elapsed time and estimate (hidden when stderr
/// is not a terminal).
#[derive(Default)]
struct Progress {
    bar: Option<ProgressBar>,
}

impl Observer for Progress {
    fn start(&mut self, info: &RunInfo) -> Result<(), SimError> {
        let bar = match info.planned_intervals {
            Some(n) => ProgressBar::new(n as u64),
            None => ProgressBar::new_spinner(),
        };
        let style = ProgressStyle::with_template(
            "{bar:30} {pos}/{len} intervals  elapsed {elapsed_precise}  eta {eta_precise}  {msg}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        self.bar = Some(bar);
        Ok(())
    }

    fn interval(&mut self, row: &TraceRow) -> Result<(), SimError> {
        if let Some(bar) = &self.bar {
            bar.inc(1);
            bar.set_message(format!("energy/baseline {:.3}", row.normalised));
        }
        Ok(())
    }

    fn finish(&mut self, _summary: &Summary) -> Result<(), SimError> {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
        Ok(())
    }
}

/// The energy unit of a summary table: its name and how many of it make a joule.
#[derive(Debug, Clone, Copy)]
struct EnergyUnit {
    /// Name in the column headers, such as `kJ`.
    name: &'static str,
    /// Joules per unit.
    j_per_unit: f64,
}

/// Kilojoules, for missions that spend kJ (mapping).
const KJ: EnergyUnit = EnergyUnit {
    name: "kJ",
    j_per_unit: 1e3,
};

/// Joules, for missions that spend J (tracking).
const J: EnergyUnit = EnergyUnit {
    name: "J",
    j_per_unit: 1.0,
};

impl EnergyUnit {
    /// `j` joules in this unit with three decimals.
    fn show(self, j: f64) -> String {
        format!("{:.3}", j / self.j_per_unit)
    }
}

/// A fraction as a percentage with two decimals.
fn percent(saving: f64) -> String {
    format!("{:.2} %", 100.0 * saving)
}

/// The per-fleet and per-UAV table of a summary in `unit`, and the solve times.
fn fleet_table(s: &Summary, unit: EnergyUnit) -> String {
    let kj = |j: f64| unit.show(j);
    let mut t = String::new();
    t.push_str(&format!(
        "{:<8} {:>14} {:>14} {:>9} {:>9} {:>11} {:>7} {:>7} {:>15}\n",
        "",
        format!("energy ({})", unit.name),
        format!("baseline ({})", unit.name),
        "e/base",
        "saving",
        "aggregator",
        "relay",
        "sensor",
        format!("battery ({})", unit.name)
    ));
    t.push_str(&format!(
        "{:<8} {:>14} {:>14} {:>9.4} {:>9} {:>11} {:>7} {:>7} {:>15}\n",
        "fleet",
        kj(s.energy_j),
        kj(s.baseline_j),
        s.normalised,
        percent(s.saving),
        "",
        "",
        "",
        ""
    ));
    for (i, u) in s.uavs.iter().enumerate() {
        let ratio = uavflow_sim::record::normalised(u.energy_j, u.baseline_j);
        t.push_str(&format!(
            "{:<8} {:>14} {:>14} {:>9.4} {:>9} {:>11} {:>7} {:>7} {:>15}\n",
            format!("UAV {i}"),
            kj(u.energy_j),
            kj(u.baseline_j),
            ratio,
            percent(1.0 - ratio),
            u.aggregator_intervals,
            u.relay_intervals,
            u.sensor_intervals,
            u.battery_left_j.map_or_else(|| "no limit".into(), &kj),
        ));
    }
    t.push_str(&format!(
        "\n(aggregator, relay, sensor: intervals with that role)\nper-interval energy/baseline: \
         median {:.4}\nsolve time: median {:.3} ms, worst {:.3} ms\n",
        s.normalised_median,
        1e3 * s.solve_s_median,
        1e3 * s.solve_s_worst
    ));
    t
}

/// The `files: ...` line of a summary table: every file `names` in the output folder `out`.
fn files_line(out: &Path, names: &[&str]) -> String {
    let files: Vec<String> = names
        .iter()
        .map(|f| out.join(f).display().to_string())
        .collect();
    format!("files: {}\n", files.join(", "))
}

/// The `stopped after ...` line of a summary.
fn stopped_line(s: &Summary) -> String {
    let planned = s
        .info
        .planned_intervals
        .map_or_else(String::new, |p| format!(" of {p}"));
    let mut line = format!(
        "stopped after {}{planned} intervals ({} s of flight): {}\n",
        s.intervals,
        s.mission_time_s,
        s.stop.describe(),
    );
    let l = &s.lifetime;
    if !l.depletions.is_empty() {
        let out: Vec<String> = l
            .depletions
            .iter()
            .map(|d| format!("UAV {} at interval {}", d.uav, d.interval))
            .collect();
        let mark = |name: &str, k: Option<usize>, bits: Option<f64>| match (k, bits) {
            (Some(k), Some(b)) => format!("{name} {k} ({b:.0} bit delivered before)"),
            _ => format!("{name} -"),
        };
        line.push_str(&format!(
            "lifetime: {}; {}, {}, {}\n",
            out.join(", "),
            mark("FND", l.first_depleted, l.delivered_bits_before[0]),
            mark("HND", l.half_depleted, l.delivered_bits_before[1]),
            mark("LND", l.last_depleted, l.delivered_bits_before[2]),
        ));
    }
    line.push('\n');
    line
}

/// Parses `--until first|half|last` (clap reports the error and exits 2).
fn parse_until(s: &str) -> Result<uavflow_sim::Until, String> {
    s.parse()
}
