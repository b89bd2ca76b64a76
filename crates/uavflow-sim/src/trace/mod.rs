//! Trace files: the [`TraceWriter`] observer writes one [`TraceRow`] per finished interval as
//! CSV and JSON Lines, flushed after every interval (so a stopped run keeps every finished
//! interval), and the run's [`Summary`] as JSON at the end; readers load them back.

pub mod csv;
mod resume;
mod snapshots;

pub use resume::{first_difference, read_complete_jsonl, CompleteTrace};
pub use snapshots::SnapshotWriter;

use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::SimError;
use crate::observer::Observer;
use crate::record::{RunInfo, Summary, TraceRow};

/// File name of the CSV trace.
pub const CSV_FILE: &str = "trace.csv";
/// File name of the JSON Lines trace.
pub const JSONL_FILE: &str = "trace.jsonl";
/// File name of the run summary.
pub const SUMMARY_FILE: &str = "summary.json";
/// File name of the run's start information ([`RunInfo`] as JSON), written when it starts, so
/// that a resumed run can be checked against it.
pub const RUN_FILE: &str = "run.json";

/// An observer that writes `trace.csv`, `trace.jsonl` and, at the end, `summary.json` into a
/// folder.
#[derive(Debug)]
pub struct TraceWriter {
    dir: PathBuf,
    csv: BufWriter<File>,
    jsonl: BufWriter<File>,
    /// The run's start information (set by [`Observer::start`]; it fixes the CSV columns).
    info: Option<RunInfo>,
    /// Intervals already in the JSON Lines trace of a resumed run: their rows, flown again,
    /// go to the (rewritten) CSV only.
    resumed: usize,
    /// The start information of the run that wrote the trace being resumed, and the bytes of
    /// its complete rows.
    recorded: Option<(RunInfo, u64)>,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SimError + '_ {
    move |source| SimError::Io {
        path: path.to_path_buf(),
        source,
    }
}

impl TraceWriter {
    /// Creates `dir` if needed and the two trace files in it (replacing earlier ones).
    pub fn create(dir: &Path) -> Result<TraceWriter, SimError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let open = |name: &str| -> Result<BufWriter<File>, SimError> {
            let path = dir.join(name);
            File::create(&path).map(BufWriter::new).map_err(io(&path))
        };
        Ok(TraceWriter {
            csv: open(CSV_FILE)?,
            jsonl: open(JSONL_FILE)?,
            dir: dir.to_path_buf(),
            info: None,
            resumed: 0,
            recorded: None,
        })
    }

    /// Opens the trace in `dir` of a run that stopped, to continue it: the JSON Lines trace
    /// keeps its complete rows (a partly written last line is cut off) and is appended to, the
    /// CSV is written again as the rows are flown again. Returns the writer and the kept rows
    /// (which the runner flies again, [`crate::Runner::resume`]) with the bytes cut off. [`Observer::start`] then fails
    /// when the run's start information differs from the recorded `run.json`.
    pub fn resume(dir: &Path) -> Result<(TraceWriter, CompleteTrace), SimError> {
        let jsonl_path = dir.join(JSONL_FILE);
        let trace = read_complete_jsonl(&jsonl_path)?;
        let run_path = dir.join(RUN_FILE);
        let text = std::fs::read_to_string(&run_path).map_err(io(&run_path))?;
        let recorded: RunInfo = serde_json::from_str(&text).map_err(|e| SimError::BadTrace {
            path: run_path.clone(),
            line: e.line(),
            message: e.to_string(),
        })?;
        // The files are cut (the partial line, the old CSV) only once the run's start
        // information has been checked against the record (in `start`).
        let jsonl = std::fs::OpenOptions::new()
            .append(true)
            .open(&jsonl_path)
            .map(BufWriter::new)
            .map_err(io(&jsonl_path))?;
        let csv_path = dir.join(CSV_FILE);
        let csv = std::fs::OpenOptions::new()
            .write(true)
            .create(true)
            .truncate(false)
            .open(&csv_path)
            .map(BufWriter::new)
            .map_err(io(&csv_path))?;
        let writer = TraceWriter {
            dir: dir.to_path_buf(),
            csv,
            jsonl,
            info: None,
            resumed: trace.rows.len(),
            recorded: Some((recorded, trace.complete_bytes)),
        };
        Ok((writer, trace))
    }

    /// The folder the files are written to.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    fn write(&mut self, csv: &str, jsonl: Option<&str>) -> Result<(), SimError> {
        let csv_path = self.dir.join(CSV_FILE);
        writeln!(self.csv, "{csv}")
            .and_then(|()| self.csv.flush())
            .map_err(io(&csv_path))?;
        if let Some(j) = jsonl {
            let jsonl_path = self.dir.join(JSONL_FILE);
            writeln!(self.jsonl, "{j}")
                .and_then(|()| self.jsonl.flush())
                .map_err(io(&jsonl_path))?;
        }
        Ok(())
    }
}

impl Observer for TraceWriter {
    fn start(&mut self, info: &RunInfo) -> Result<(), SimError> {
        let run_path = self.dir.join(RUN_FILE);
        let encode = |v: &RunInfo| serde_json::to_value(v).unwrap_or(serde_json::Value::Null);
        if let Some((recorded, complete_bytes)) = &self.recorded {
            if let Some((field, was, now)) = first_difference(&encode(recorded), &encode(info)) {
                return Err(SimError::ResumeSettings {
                    path: run_path,
                    field,
                    recorded: was.to_string(),
                    got: now.to_string(),
                });
            }
            let jsonl_path = self.dir.join(JSONL_FILE);
            self.jsonl
                .get_ref()
                .set_len(*complete_bytes)
                .map_err(io(&jsonl_path))?;
            let csv_path = self.dir.join(CSV_FILE);
            self.csv.get_ref().set_len(0).map_err(io(&csv_path))?;
        }
        write_pretty(&run_path, info, "the run's start information")?;
        self.info = Some(info.clone());
        self.write(&csv::header(info), None)
    }

    fn interval(&mut self, row: &TraceRow) -> Result<(), SimError> {
        let json = serde_json::to_string(row).map_err(|e| SimError::BadTrace {
            path: self.dir.join(JSONL_FILE),
            line: row.interval + 1,
            message: format!("cannot encode the row: {e}"),
        })?;
        let line = match &self.info {
            Some(info) => csv::line(row, info),
            None => {
                return Err(SimError::BadTrace {
                    path: self.dir.join(CSV_FILE),
                    line: row.interval + 1,
                    message: "an interval was reported before the run started".into(),
                })
            }
        };
        let resumed = row.interval < self.resumed;
        self.write(&line, (!resumed).then_some(json.as_str()))
    }

    fn finish(&mut self, summary: &Summary) -> Result<(), SimError> {
        write_pretty(&self.dir.join(SUMMARY_FILE), summary, "the summary")
    }
}

/// Writes `value` (`what`, for the error) to `path` as pretty JSON with a final newline.
fn write_pretty(path: &Path, value: &impl serde::Serialize, what: &str) -> Result<(), SimError> {
    let mut text = serde_json::to_string_pretty(value).map_err(|e| SimError::BadTrace {
        path: path.to_path_buf(),
        line: 1,
        message: format!("cannot encode {what}: {e}"),
    })?;
    text.push('\n');
    std::fs::write(path, text).map_err(io(path))
}

/// Reads a JSON Lines trace back; every line must be a complete row.
pub fn read_jsonl(path: &Path) -> Result<Vec<TraceRow>, SimError> {
    let file = File::open(path).map_err(io(path))?;
    let mut rows = Vec::new();
    for (k, line) in BufReader::new(file).lines().enumerate() {
        let line = line.map_err(io(path))?;
        let row = serde_json::from_str(&line).map_err(|e| SimError::BadTrace {
            path: path.to_path_buf(),
            line: k + 1,
            message: e.to_string(),
        })?;
        rows.push(row);
    }
    Ok(rows)
}

/// Reads a run summary back.
pub fn read_summary(path: &Path) -> Result<Summary, SimError> {
    let text = std::fs::read_to_string(path).map_err(io(path))?;
    serde_json::from_str(&text).map_err(|e| SimError::BadTrace {
        path: path.to_path_buf(),
        line: e.line(),
        message: e.to_string(),
    })
}
