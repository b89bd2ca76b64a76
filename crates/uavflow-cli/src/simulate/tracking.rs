//! `uavflow simulate tracking`: the mission file ([`TrackingRun`]: `[run]` plus `[tracking]`),
//! the tracker flown through the runner, its figures and its summary table.

use std::path::{Path, PathBuf};

use clap::Args;
use serde::{Deserialize, Serialize};
use uavflow_sim::figures::{
    aggregator_timeline_svg, normalised_energy_svg, AGGREGATORS_FILE, ENERGY_FILE,
};
use uavflow_sim::trace::{CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{config, ConfigError, Outcome, RunSettings, Summary};
use uavflow_solvers::Backend;
use uavflow_tracking::figures::{
    batteries_svg, position_error_svg, trajectories_svg, BATTERIES_FILE, POSITION_ERROR_FILE,
    TRAJECTORIES_FILE,
};
use uavflow_tracking::{Tracker, TrackingConfig, TrackingError};

use super::RunFlags;
use super::{
    exit_code, failed, files_line, fleet_table, fly, invalid, stopped_line, CONFIG_FILE, J,
};
use crate::exit::{Code, Failure};

/// Arguments of `uavflow simulate tracking`.
#[derive(Debug, Args)]
pub struct TrackingArgs {
    /// Mission file: TOML, or JSON when the name ends in `.json`; fields left out take the
    /// paper's values (see --print-config). Without it the paper's setting runs.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,

    /// Solver backend for the fixed-position subproblems of every interval, by name.
    #[arg(
        long,
        value_name = "NAME",
        value_parser = crate::solve::parse_backend,
        default_value_t = Backend::default_backend(),
        help = crate::solve::solver_help(),
    )]
    pub solver: Backend,

    /// Output folder: trace.csv, trace.jsonl, summary.json, config.toml and the figures
    /// (normalised_energy.svg, aggregators.svg, trajectories.svg, position_error.svg,
    /// batteries.svg). Created if needed; files of an earlier run there are replaced (a note
    /// on stderr says so), unless --resume continues that run.
    #[arg(long, value_name = "DIR", default_value = "tracking-run")]
    pub out: PathBuf,

    /// Seed of the target's process noise and the measurement noise (overrides `run.seed`).
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,

    /// The flags every mission takes (strategy, until, snapshots, resume).
    #[command(flatten)]
    pub run_flags: RunFlags,

    /// Print the mission file (the paper's setting, or the one --config reads, with every
    /// field and its unit) on stdout and exit without flying.
    #[arg(long)]
    pub print_config: bool,
}

/// A whole tracking mission file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct TrackingRun {
    /// Run settings (`[run]`).
    pub run: RunSettings,
    /// The mission (`[tracking]`); defaults to the paper's setting.
    pub tracking: TrackingConfig,
}

/// A tracking error as a configuration error of the field `tracking.FIELD`.
fn config_error(e: TrackingError) -> ConfigError {
    match e {
        TrackingError::Config { field, problem } => ConfigError::Invalid {
            field: format!("tracking.{field}"),
            problem,
        },
        other => ConfigError::Invalid {
            field: "tracking".into(),
            problem: other.to_string(),
        },
    }
}

impl TrackingRun {
    /// Reads and validates `path` (JSON when it ends in `.json`, TOML otherwise).
    pub fn from_path(path: &Path) -> Result<TrackingRun, ConfigError> {
        let run: TrackingRun = config::from_path(path)?;
        config::refuse_both(path, "tracking", "base_m", "bases_m")?;
        run.validate()?;
        Ok(run)
    }

    /// Checks every value; the error names the field (`tracking.speed_mps`, ...).
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.tracking.validate().map_err(config_error)?;
        self.run.validate()
    }

    /// This configuration as a commented TOML file to edit.
    pub fn to_documented_toml(&self) -> String {
        format!(
            "# uavflow simulate tracking: a mission file. SI units throughout (m, s, rad, bit, \
             bit/s, J).\n# Every field may be left out; a missing field takes the paper's value \
             (section \"Target Tracking\",\n# \"Simulation settings\"), shown in brackets.\n\n{}\n{}",
            self.run.to_documented_toml(),
            self.tracking.to_documented_toml()
        )
    }
}

/// Runs `uavflow simulate tracking`.
pub fn run(args: &TrackingArgs) -> Result<Code, Failure> {
    let file = args.config.as_deref();
    let mut config = match file {
        Some(path) => TrackingRun::from_path(path).map_err(|e| invalid(e, file))?,
        None => TrackingRun::default(),
    };
    if let Some(seed) = args.seed {
        config.run.seed = seed;
    }
    args.run_flags
        .apply(&mut config.run, &mut config.tracking.strategy);
    if args.print_config {
        print!("{}", config.to_documented_toml());
        return Ok(Code::Plan);
    }
    let options = config.run.run_options().map_err(|e| invalid(e, file))?;
    let mut tracker =
        Tracker::new(config.tracking.clone()).map_err(|e| invalid(config_error(e), file))?;
    let solver = args.solver.solver().map_err(|e| invalid(e, None))?;
    let outcome = fly(
        &mut tracker,
        solver.as_ref(),
        options,
        &args.out,
        &args.run_flags,
        &config.to_documented_toml(),
    )?;
    write_figures(&args.out, &config, &outcome, &tracker)?;
    print!("{}", summary_table(&config, &outcome.summary, &args.out));
    Ok(exit_code(&outcome.summary.stop))
}

fn write_figures(
    out: &Path,
    config: &TrackingRun,
    outcome: &Outcome,
    tracker: &Tracker,
) -> Result<(), Failure> {
    let c = &config.tracking;
    let b = c.radio.bandwidth_bps / 1e3;
    let label = format!("B = {b} kbit/s, {}", c.strategy.name());
    normalised_energy_svg(&out.join(ENERGY_FILE), &[(&label, &outcome.rows)]).map_err(failed)?;
    aggregator_timeline_svg(&out.join(AGGREGATORS_FILE), &outcome.rows, c.uavs_m.len())
        .map_err(failed)?;
    let label = format!(
        "{label}, pi_min = {} ({})",
        c.min_info,
        c.information.name()
    );
    let history = tracker.history();
    trajectories_svg(&out.join(TRAJECTORIES_FILE), history, &label).map_err(failed)?;
    position_error_svg(&out.join(POSITION_ERROR_FILE), history, &label).map_err(failed)?;
    batteries_svg(&out.join(BATTERIES_FILE), history, &label).map_err(failed)
}

/// A number of the mission's summary, formatted, or `-` when absent.
fn field(s: &Summary, name: &str, digits: usize) -> String {
    s.mission
        .get(name)
        .and_then(|v| v.as_f64())
        .map_or_else(|| "-".into(), |v| format!("{v:.digits$}"))
}

/// The table printed at the end of a run.
fn summary_table(config: &TrackingRun, s: &Summary, out: &Path) -> String {
    let c = &config.tracking;
    let mut t = format!(
        "uavflow simulate tracking: {} UAVs, strategy {}, solver {}, B = {} kbit/s, pi_min = {} \
         ({}), seed {}\n",
        s.info.uavs,
        c.strategy.name(),
        s.info.solver,
        c.radio.bandwidth_bps / 1e3,
        c.min_info,
        c.information.name(),
        s.info.seed,
    );
    t.push_str(&stopped_line(s));
    t.push_str(&fleet_table(s, J));
    let band = s
        .mission
        .get("nees_band_95")
        .and_then(|v| v.as_array())
        .map_or_else(
            || "-".into(),
            |b| {
                let v: Vec<String> = b
                    .iter()
                    .filter_map(|x| x.as_f64())
                    .map(|x| format!("{x:.3}"))
                    .collect();
                v.join(", ")
            },
        );
    t.push_str(&format!(
        "baseline (a) every UAV in range straight to the nearest base: energy/baseline {:.4}\n\
         baseline (b) the plan's own sensors straight to the nearest base: energy/baseline {}\n\
         position RMSE {} m; average NEES {} (95 % band [{band}]); intervals meeting pi_min {}\n",
        s.normalised,
        field(s, "normalised_b", 4),
        field(s, "position_rmse_m", 3),
        field(s, "nees_mean", 3),
        field(s, "met_min_info_share", 3),
    ));
    t.push_str(&files_line(
        out,
        &[
            CSV_FILE,
            JSONL_FILE,
            SUMMARY_FILE,
            CONFIG_FILE,
            ENERGY_FILE,
            AGGREGATORS_FILE,
            TRAJECTORIES_FILE,
            POSITION_ERROR_FILE,
            BATTERIES_FILE,
        ],
    ));
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_protocols::Strategy;
    use uavflow_sim::config::from_toml;

    #[test]
    fn the_printed_default_parses_back_to_the_default() {
        let text = TrackingRun::default().to_documented_toml();
        assert_eq!(
            from_toml::<TrackingRun>(&text).unwrap(),
            TrackingRun::default()
        );
    }

    #[test]
    fn a_file_with_a_protocol_and_its_head_probability_parses_back() {
        let mut run = TrackingRun::default();
        run.tracking.strategy = Strategy::Leach;
        run.tracking.head_probability = Some(0.5);
        run.run.until = uavflow_sim::Until::Half;
        let text = run.to_documented_toml();
        assert_eq!(from_toml::<TrackingRun>(&text).unwrap(), run);
        let err = from_toml::<TrackingRun>("[tracking]\nstrategy = \"leachc\"\n").unwrap_err();
        assert!(err.to_string().contains("strategy"), "{err}");
        let bad = from_toml::<TrackingRun>("[tracking]\nhead_probability = 2.0\n")
            .and_then(|r| {
                r.tracking
                    .validate()
                    .map_err(|e| uavflow_sim::ConfigError::Invalid {
                        field: "tracking.head_probability".into(),
                        problem: e.to_string(),
                    })
            })
            .unwrap_err();
        assert!(bad.to_string().contains("head_probability"), "{bad}");
    }

    #[test]
    fn a_partial_radio_table_keeps_the_papers_other_values() {
        let run: TrackingRun = from_toml("[tracking.radio]\nbandwidth_bps = 20000.0\n").unwrap();
        assert_eq!(run.tracking.radio.bandwidth_bps, 20000.0);
        assert_eq!(run.tracking.radio.packet_bits, 1024.0);
    }

    #[test]
    fn errors_name_the_field() {
        let err = from_toml::<TrackingRun>("[tracking]\nspeed = 3.0\n").unwrap_err();
        assert_eq!(err.field(), Some("tracking.speed"), "{err}");
        let run: TrackingRun = from_toml("[tracking]\nspeed_mps = [30.0, 10.0]\n").unwrap();
        let err = run.validate().unwrap_err();
        assert_eq!(err.field(), Some("tracking.speed_mps"), "{err}");
        let err = from_toml::<TrackingRun>("[tracking.radio]\nbandwidth = 1.0\n").unwrap_err();
        assert_eq!(err.field(), Some("tracking.radio.bandwidth"), "{err}");
    }
}
