//! `--resume` and its guard: a run continued in its output folder must have the recorded
//! settings (`config.toml`), and a run started afresh over an earlier trace says so on stderr.

use std::path::Path;

use anyhow::anyhow;
use uavflow_sim::trace::{first_difference, JSONL_FILE};
use uavflow_sim::{config, SimError, TraceRow, TraceWriter};

use super::{failed, invalid, CONFIG_FILE};
use crate::exit::Failure;

/// Opens the stopped run in `out` to continue it with the configuration `config_toml`: the
/// recorded `config.toml` must hold the same settings (an error naming the first field that
/// differs, exit 2). Returns the trace writer and the recorded rows to fly again.
pub(super) fn open(out: &Path, config_toml: &str) -> Result<(TraceWriter, Vec<TraceRow>), Failure> {
    let trace = out.join(JSONL_FILE);
    if !trace.is_file() {
        return Err(invalid(
            format!(
                "--resume: there is no run to continue in {} ({} is missing); start it without \
                 --resume",
                out.display(),
                trace.display()
            ),
            None,
        ));
    }
    let config_path = out.join(CONFIG_FILE);
    let recorded = std::fs::read_to_string(&config_path)
        .map_err(|e| invalid(format!("--resume: {}: {e}", config_path.display()), None))?;
    let parse = |text: &str, what: &str| {
        config::from_toml::<serde_json::Value>(text)
            .map_err(|e| invalid(format!("--resume: {what}: {e}"), None))
    };
    let was = parse(&recorded, &config_path.display().to_string())?;
    let now = parse(config_toml, "this run's configuration")?;
    if let Some((field, a, b)) = first_difference(&was, &now) {
        return Err(invalid(
            format!(
                "--resume: the recorded run ({}) has `{field}` = {a}, this run {b}; resume with \
                 the recorded mission file and options, or start again without --resume",
                config_path.display()
            ),
            None,
        ));
    }
    let (writer, complete) = TraceWriter::resume(out).map_err(failure)?;
    if complete.partial_bytes > 0 {
        eprintln!(
            "{}: dropped a partly written last line ({} bytes)",
            trace.display(),
            complete.partial_bytes
        );
    }
    eprintln!(
        "resuming {}: {} recorded intervals flown again from the trace, then solving on",
        out.display(),
        complete.rows.len()
    );
    Ok((writer, complete.rows))
}

/// Notes on stderr that the trace of an earlier run in `out`, if any, is being replaced.
pub(super) fn warn_if_replacing(out: &Path) {
    let trace = out.join(JSONL_FILE);
    let lines = std::fs::read(&trace)
        .map(|b| b.iter().filter(|&&c| c == b'\n').count())
        .unwrap_or(0);
    if lines > 0 {
        eprintln!(
            "{}: replacing the trace of an earlier run ({lines} intervals); --resume continues \
             it instead",
            trace.display()
        );
    }
}

/// The failure of a run: a resume that does not match the recorded run is invalid input
/// (exit 2), anything else a failure of the solver or the files (exit 4).
pub(super) fn failure(e: SimError) -> Failure {
    match e {
        SimError::ResumeMismatch { .. } | SimError::ResumeSettings { .. } => invalid(e, None),
        SimError::BadTrace { .. } => invalid(anyhow!("--resume: {e}"), None),
        other => failed(other),
    }
}
