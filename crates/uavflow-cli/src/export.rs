//! `uavflow export FILE --format mps|lp [-o OUT]`: the interval MILP as a standard model file.
//! Only fixed-position intervals have one: a file with `motion` is refused (exit status 2).

use std::io::Write;
use std::path::PathBuf;

use anyhow::anyhow;
use clap::{Args, ValueEnum};
use uavflow_formulation::{build, export, Delivery, FormulationOptions};
use uavflow_model::Interval;

use crate::exit::{Code, Failure};
use crate::input::{invalid_input, load_interval};

/// File format of the export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelFormat {
    /// Free-format MPS.
    Mps,
    /// CPLEX LP.
    Lp,
}

/// How the exported MILP forbids cycles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DeliveryArg {
    /// Ordering potentials (lifted Miller-Tucker-Zemlin rows); the default.
    Potentials,
    /// A single-commodity flow per data type.
    Flow,
    /// The paper's constraints as written: cycles allowed, data can be lost (defect 1 of
    /// docs/model.md). For reproducing the defect only.
    PaperLiteralAllowsDataLoss,
}

/// Arguments of `uavflow export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// Snapshot of one decision interval (JSON, SI units). The MILP covers fixed-position
    /// intervals (`sensors`, `sensor_choice`, or `target` without `motion`); a file with
    /// `motion` decides the UAVs' motion, which the MILP does not describe, and is refused with
    /// exit status 2.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,

    /// Model file format.
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub format: ModelFormat,

    /// Output file; standard output when absent.
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub output: Option<PathBuf>,

    /// Delivery formulation (rows named `deliv_*`).
    #[arg(long, value_enum, value_name = "KIND", default_value_t = DeliveryArg::Potentials)]
    pub delivery: DeliveryArg,
}

/// Runs `uavflow export`.
pub fn run(args: &ExportArgs) -> Result<Code, Failure> {
    let problem =
        match load_interval(&args.file)? {
            Interval::Fixed(problem) => problem,
            Interval::Moving(_) => return Err(invalid_input(
                &args.file,
                "field `motion`: the MILP export covers fixed-position intervals only, and this \
                 file decides the UAVs' motion (distances depend on it); remove `motion` to \
                 export the interval at its start positions, or solve it with `uavflow solve`",
            )),
        };
    let delivery = match args.delivery {
        DeliveryArg::Potentials => Delivery::Potentials,
        DeliveryArg::Flow => Delivery::SingleCommodityFlow,
        DeliveryArg::PaperLiteralAllowsDataLoss => Delivery::PaperLiteralAllowsDataLoss,
    };
    let f = build(&problem, &FormulationOptions { delivery });
    let name = args.file.file_stem().map_or_else(
        || "uavflow".to_string(),
        |s| s.to_string_lossy().into_owned(),
    );
    let mut buffer = Vec::new();
    let written = match args.format {
        ModelFormat::Mps => export::write_mps(&f.milp, &name, &mut buffer),
        ModelFormat::Lp => export::write_lp(&f.milp, &name, &mut buffer),
    };
    written
        .map_err(|e| Failure::new(Code::SolverFailed, anyhow!("cannot format the model: {e}")))?;
    match &args.output {
        Some(path) => std::fs::write(path, &buffer).map_err(|e| {
            Failure::new(
                Code::InvalidInput,
                anyhow!("{}: cannot write the model: {e}", path.display()),
            )
        })?,
        None => std::io::stdout().write_all(&buffer).map_err(|e| {
            Failure::new(Code::SolverFailed, anyhow!("cannot write to stdout: {e}"))
        })?,
    }
    Ok(Code::Plan)
}
