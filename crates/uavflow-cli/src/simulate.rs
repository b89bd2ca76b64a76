//! `uavflow simulate mapping`: fly a whole mapping mission, one decision interval at a time,
//! with a progress bar on stderr, Ctrl-C to stop after the current interval, the trace and
//! figures in the output folder and a summary table on stdout.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::anyhow;
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use uavflow_mapping::Mission;
use uavflow_sim::figures::{
    aggregator_timeline_svg, normalised_energy_svg, vector_field_svg, AGGREGATORS_FILE,
    ENERGY_FILE, VECTOR_FIELD_FILE,
};
use uavflow_sim::trace::{CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{
    MappingRun, Observer, Outcome, RunInfo, Runner, SimError, StopReason, Summary, TraceRow,
    TraceWriter,
};
use uavflow_solvers::Backend;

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
    Mapping(MappingArgs),
}

/// Arguments of `uavflow simulate mapping`.
#[derive(Debug, Args)]
pub struct MappingArgs {
    /// Mission file: TOML, or JSON when the name ends in `.json`; fields left out take the
    /// paper's values (see --print-config). Without it the paper's setting runs.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,

    /// Solver backend, by name.
    #[arg(
        long,
        value_name = "NAME",
        value_parser = crate::solve::parse_backend,
        default_value_t = Backend::default_backend(),
        help = crate::solve::solver_help(),
    )]
    pub solver: Backend,

    /// Output folder: trace.csv, trace.jsonl, summary.json, config.toml and the figures
    /// (normalised_energy.svg, aggregators.svg, vector_field.svg). Created if needed; files
    /// of an earlier run there are replaced.
    #[arg(long, value_name = "DIR", default_value = "mapping-run")]
    pub out: PathBuf,

    /// Print the mission file (the paper's setting, or the one --config reads, with every
    /// field and its unit) on stdout and exit without flying.
    #[arg(long)]
    pub print_config: bool,
}

/// Runs `uavflow simulate`.
pub fn run(args: &SimulateArgs) -> Result<Code, Failure> {
    match &args.mission {
        MissionCommand::Mapping(m) => run_mapping(m),
    }
}

fn invalid(e: impl std::fmt::Display, file: Option<&Path>) -> Failure {
    let message = match file {
        Some(f) if !e.to_string().starts_with(&f.display().to_string()) => {
            format!("{}: {e}", f.display())
        }
        _ => e.to_string(),
    };
    Failure::new(Code::InvalidInput, anyhow!(message))
}

fn failed(e: impl Into<anyhow::Error>) -> Failure {
    Failure::new(Code::SolverFailed, e)
}

fn run_mapping(args: &MappingArgs) -> Result<Code, Failure> {
    let file = args.config.as_deref();
    let config = match file {
        Some(path) => MappingRun::from_path(path).map_err(|e| invalid(e, file))?,
        None => MappingRun::default(),
    };
    if args.print_config {
        print!("{}", config.to_documented_toml());
        return Ok(Code::Plan);
    }
    let options = config.run_options().map_err(|e| invalid(e, file))?;
    let mut mission = Mission::new(config.mapping.clone()).map_err(|e| {
        let shown = match e.field() {
            Some(field) => format!("field `mapping.{field}`: {e}"),
            None => e.to_string(),
        };
        invalid(shown, file)
    })?;
    let solver = args.solver.solver().map_err(|e| invalid(e, None))?;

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

    let mut writer = TraceWriter::create(&args.out).map_err(failed)?;
    let config_path = args.out.join(CONFIG_FILE);
    std::fs::write(&config_path, config.to_documented_toml())
        .map_err(|e| failed(anyhow!("{}: {e}", config_path.display())))?;
    let mut progress = Progress::default();
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .options(options)
        .stop_flag(stop)
        .observer(&mut writer)
        .observer(&mut progress)
        .run()
        .map_err(failed)?;

    write_figures(&args.out, &config, &outcome).map_err(failed)?;
    print!("{}", summary_table(&config, &outcome.summary, &args.out));
    Ok(match outcome.summary.stop {
        StopReason::Infeasible { .. } => Code::Infeasible,
        StopReason::LimitReached { .. } => Code::LimitReached,
        StopReason::MissionComplete
        | StopReason::BatteryDepleted { .. }
        | StopReason::Interrupted
        | StopReason::IntervalLimit => Code::Plan,
    })
}

fn write_figures(out: &Path, config: &MappingRun, outcome: &Outcome) -> Result<(), SimError> {
    let b = config.mapping.radio.bandwidth_bps / 1e6;
    let label = format!("B = {b} Mbit/s, zeta = {}", config.mapping.overlap_factor);
    normalised_energy_svg(&out.join(ENERGY_FILE), &[(&label, &outcome.rows)])?;
    aggregator_timeline_svg(
        &out.join(AGGREGATORS_FILE),
        &outcome.rows,
        config.mapping.uavs,
    )?;
    vector_field_svg(&out.join(VECTOR_FIELD_FILE), &config.mapping.guidance)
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

fn kj(j: f64) -> String {
    format!("{:.3}", j / 1e3)
}

fn percent(saving: f64) -> String {
    format!("{:.2} %", 100.0 * saving)
}

/// The table printed at the end of a run.
fn summary_table(config: &MappingRun, s: &Summary, out: &Path) -> String {
    let m = &config.mapping;
    let mut t = String::new();
    let planned = s
        .info
        .planned_intervals
        .map_or_else(String::new, |p| format!(" of {p}"));
    t.push_str(&format!(
        "uavflow simulate mapping: {} UAVs, solver {}, B = {} Mbit/s, zeta = {}, gamma = {} ({}), \
         data types {}\n",
        s.info.uavs,
        s.info.solver,
        m.radio.bandwidth_bps / 1e6,
        m.overlap_factor,
        m.gamma_value(),
        m.gamma.name(),
        m.data_types.name(),
    ));
    t.push_str(&format!(
        "stopped after {}{planned} intervals ({} s of flight): {}\n\n",
        s.intervals,
        s.mission_time_s,
        s.stop.describe(),
    ));
    t.push_str(&format!(
        "{:<8} {:>14} {:>14} {:>9} {:>9} {:>11} {:>7} {:>7} {:>15}\n",
        "",
        "energy (kJ)",
        "baseline (kJ)",
        "e/base",
        "saving",
        "aggregator",
        "relay",
        "sensor",
        "battery (kJ)"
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
        let ratio = uavflow_sim::trace::normalised(u.energy_j, u.baseline_j);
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
            u.battery_left_j.map_or_else(|| "no limit".into(), kj),
        ));
    }
    t.push_str(&format!(
        "\n(aggregator, relay, sensor: intervals with that role)\nper-interval energy/baseline: \
         median {:.4}\nsolve time: median {:.3} ms, worst {:.3} ms\n",
        s.normalised_median,
        1e3 * s.solve_s_median,
        1e3 * s.solve_s_worst
    ));
    let files: Vec<String> = [
        CSV_FILE,
        JSONL_FILE,
        SUMMARY_FILE,
        CONFIG_FILE,
        ENERGY_FILE,
        AGGREGATORS_FILE,
        VECTOR_FIELD_FILE,
    ]
    .iter()
    .map(|f| out.join(f).display().to_string())
    .collect();
    t.push_str(&format!("files: {}\n", files.join(", ")));
    t
}
