//! `uavflow simulate mapping`: the mission file ([`MappingRun`]: `[run]` plus `[mapping]`), the
//! survey flown through the runner, its figures and its summary table.

use std::path::{Path, PathBuf};

use clap::Args;
use serde::{Deserialize, Serialize};
use uavflow_mapping::figures::{vector_field_svg, VECTOR_FIELD_FILE};
use uavflow_mapping::{MappingConfig, MappingError, Survey};
use uavflow_sim::figures::{
    aggregator_timeline_svg, normalised_energy_svg, AGGREGATORS_FILE, ENERGY_FILE,
};
use uavflow_sim::trace::{CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{config, ConfigError, Outcome, RunOptions, RunSettings, Summary};
use uavflow_solvers::Backend;

use super::RunFlags;
use super::{
    exit_code, failed, files_line, fleet_table, fly, invalid, stopped_line, CONFIG_FILE, KJ,
};
use crate::exit::{Code, Failure};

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
    /// of an earlier run there are replaced (a note on stderr says so), unless --resume
    /// continues that run.
    #[arg(long, value_name = "DIR", default_value = "mapping-run")]
    pub out: PathBuf,

    /// The flags every mission takes (strategy, until, snapshots, resume).
    #[command(flatten)]
    pub run_flags: RunFlags,

    /// Print the mission file (the paper's setting, or the one --config reads, with every
    /// field and its unit) on stdout and exit without flying.
    #[arg(long)]
    pub print_config: bool,
}

/// A whole mapping mission file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct MappingRun {
    /// Run settings (`[run]`).
    pub run: RunSettings,
    /// The mission (`[mapping]`); defaults to the paper's setting.
    pub mapping: MappingConfig,
}

/// The problem of a mapping error, without its field (the caller names the field).
fn problem_of(e: MappingError) -> String {
    match e {
        MappingError::Invalid { problem, .. } => problem,
        other => other.to_string(),
    }
}

impl MappingRun {
    /// Reads and validates `path` (JSON when it ends in `.json`, TOML otherwise).
    pub fn from_path(path: &Path) -> Result<MappingRun, ConfigError> {
        let run: MappingRun = config::from_path(path)?;
        config::refuse_both(path, "mapping", "base_m", "bases_m")?;
        run.validate()?;
        Ok(run)
    }

    /// Checks every value; the error names the field (`mapping.overlap_factor`, ...).
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.mapping.validate().map_err(|e| ConfigError::Invalid {
            field: format!("mapping.{}", e.field().unwrap_or("")),
            problem: problem_of(e),
        })?;
        self.run.validate()
    }

    /// The runner's options: seed, interval limit, solve time limit.
    pub fn run_options(&self) -> Result<RunOptions, ConfigError> {
        self.run.run_options()
    }

    /// This configuration as a commented TOML file to edit: every field with its unit, paper
    /// symbol and the paper's value. Parsing it gives back exactly this configuration.
    pub fn to_documented_toml(&self) -> String {
        format!(
            "# uavflow simulate mapping: a mission file. SI units throughout (m, s, rad, bit, \
             bit/s, J).\n# Every field may be left out; a missing field takes the paper's value \
             (section \"Area mapping\",\n# \"Simulation Setting\"), shown in brackets. The \
             paper's communication range r_c = 500 m is not a\n# parameter: the mapping problem \
             has no range constraint and every UAV may reach every node.\n\n{}\n{}",
            self.run.to_documented_toml(),
            self.mapping.to_documented_toml()
        )
    }
}

/// Runs `uavflow simulate mapping`.
pub fn run(args: &MappingArgs) -> Result<Code, Failure> {
    let file = args.config.as_deref();
    let mut config = match file {
        Some(path) => MappingRun::from_path(path).map_err(|e| invalid(e, file))?,
        None => MappingRun::default(),
    };
    args.run_flags
        .apply(&mut config.run, &mut config.mapping.strategy);
    if args.print_config {
        print!("{}", config.to_documented_toml());
        return Ok(Code::Plan);
    }
    let options = config.run_options().map_err(|e| invalid(e, file))?;
    let mut survey = Survey::new(config.mapping.clone()).map_err(|e| {
        let shown = match e.field() {
            Some(field) => format!("field `mapping.{field}`: {e}"),
            None => e.to_string(),
        };
        invalid(shown, file)
    })?;
    let solver = args.solver.solver().map_err(|e| invalid(e, None))?;
    let outcome = fly(
        &mut survey,
        solver.as_ref(),
        options,
        &args.out,
        &args.run_flags,
        &config.to_documented_toml(),
    )?;
    write_figures(&args.out, &config, &outcome)?;
    print!("{}", summary_table(&config, &outcome.summary, &args.out));
    Ok(exit_code(&outcome.summary.stop))
}

fn write_figures(out: &Path, config: &MappingRun, outcome: &Outcome) -> Result<(), Failure> {
    let b = config.mapping.radio.bandwidth_bps / 1e6;
    let label = format!("B = {b} Mbit/s, zeta = {}", config.mapping.overlap_factor);
    normalised_energy_svg(&out.join(ENERGY_FILE), &[(&label, &outcome.rows)]).map_err(failed)?;
    aggregator_timeline_svg(
        &out.join(AGGREGATORS_FILE),
        &outcome.rows,
        config.mapping.uavs,
    )
    .map_err(failed)?;
    vector_field_svg(&out.join(VECTOR_FIELD_FILE), &config.mapping.guidance).map_err(failed)
}

/// The table printed at the end of a run.
fn summary_table(config: &MappingRun, s: &Summary, out: &Path) -> String {
    let m = &config.mapping;
    let mut t = format!(
        "uavflow simulate mapping: {} UAVs, solver {}, B = {} Mbit/s, zeta = {}, gamma = {} ({}), \
         data types {}\n",
        s.info.uavs,
        s.info.solver,
        m.radio.bandwidth_bps / 1e6,
        m.overlap_factor,
        m.gamma_value(),
        m.gamma.name(),
        m.data_types.name(),
    );
    t.push_str(&stopped_line(s));
    t.push_str(&fleet_table(s, KJ));
    t.push_str(&files_line(
        out,
        &[
            CSV_FILE,
            JSONL_FILE,
            SUMMARY_FILE,
            CONFIG_FILE,
            ENERGY_FILE,
            AGGREGATORS_FILE,
            VECTOR_FIELD_FILE,
        ],
    ));
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_mapping::{GammaRule, TypeRule};
    use uavflow_protocols::Strategy;
    use uavflow_sim::config::{from_json, from_toml};

    #[test]
    fn the_printed_default_parses_back_to_the_default() {
        let text = MappingRun::default().to_documented_toml();
        assert_eq!(
            from_toml::<MappingRun>(&text).unwrap(),
            MappingRun::default()
        );
    }

    #[test]
    fn every_field_appears_in_the_printed_file() {
        let full = MappingRun {
            run: RunSettings {
                seed: 7,
                max_intervals: Some(3),
                solve_time_limit_s: Some(2.5),
                solve_memory_limit_mib: Some(512),
                until: uavflow_sim::Until::Half,
            },
            mapping: MappingConfig {
                battery_j: Some(100.0),
                strategy: Strategy::LeachC,
                head_probability: Some(0.5),
                data_types: TypeRule::OverlapCliques,
                gamma: GammaRule::OneMinusZeta,
                ..MappingConfig::default()
            },
        };
        let text = full.to_documented_toml();
        assert_eq!(from_toml::<MappingRun>(&text).unwrap(), full);
        // The serde form has no field the printed file lacks.
        let printed: toml::Table = toml::from_str(&text).unwrap();
        let serialised: toml::Table = toml::from_str(&toml::to_string(&full).unwrap()).unwrap();
        assert_eq!(printed, serialised);
    }

    #[test]
    fn an_empty_file_is_the_papers_setting() {
        assert_eq!(from_toml::<MappingRun>("").unwrap(), MappingRun::default());
        assert_eq!(
            from_json::<MappingRun>("{}").unwrap(),
            MappingRun::default()
        );
    }

    #[test]
    fn errors_name_the_field() {
        let cases = [
            (
                "[mapping]\noverlap_factor = \"half\"\n",
                "mapping.overlap_factor",
            ),
            ("[mapping.guidance]\ntau = 20.0\n", "mapping.guidance.tau"),
            ("[run]\nseed = -1\n", "run.seed"),
            (
                "[mapping.radio]\nbandwidth_bps = true\n",
                "mapping.radio.bandwidth_bps",
            ),
        ];
        for (text, field) in cases {
            let err = from_toml::<MappingRun>(text).unwrap_err();
            assert_eq!(err.field(), Some(field), "{text}: {err}");
        }
        let err = from_json::<MappingRun>(r#"{"mapping": {"uavs": 2.5}}"#).unwrap_err();
        assert_eq!(err.field(), Some("mapping.uavs"), "{err}");
        let err = from_toml::<MappingRun>("[mapping\n").unwrap_err();
        assert!(err.to_string().starts_with("invalid TOML"), "{err}");
        let err = from_json::<MappingRun>("{\"run\": ").unwrap_err();
        assert!(err.to_string().starts_with("invalid JSON"), "{err}");
        let err = from_json::<MappingRun>("{} {}").unwrap_err();
        assert!(err.to_string().starts_with("invalid JSON"), "{err}");
    }

    #[test]
    fn out_of_range_values_name_the_field() {
        let cases = [
            (
                "[mapping]\noverlap_factor = 0.0\n",
                "mapping.overlap_factor",
            ),
            (
                "[mapping.radio]\nbandwidth_bps = -1.0\n",
                "mapping.radio.bandwidth_bps",
            ),
            ("[run]\nmax_intervals = 0\n", "run.max_intervals"),
            (
                "[run]\nsolve_time_limit_s = 0.0\n",
                "run.solve_time_limit_s",
            ),
            (
                "[mapping.guidance]\nentry_angle_rad = 2.0\n",
                "mapping.guidance.entry_angle_rad",
            ),
        ];
        for (text, field) in cases {
            let err = from_toml::<MappingRun>(text)
                .unwrap()
                .validate()
                .unwrap_err();
            assert_eq!(err.field(), Some(field), "{text}: {err}");
        }
    }
}
