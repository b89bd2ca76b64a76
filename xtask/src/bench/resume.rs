//! `cargo xtask bench --resume`: the rows a stopped run left in its CSV are kept and their
//! (backend, instance) cells not measured again. The run's settings go to `DIR/STEM.run.json`
//! when it starts; a resume whose settings (tree, features, mode, limits, repeats, host) differ
//! is refused naming the first one, since its rows would not be comparable.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde_json::{json, Value};

use super::record::Measurement;
use super::report::{RunInfo, CSV_HEADER};

/// The settings file next to the CSV `csv_path`.
pub fn settings_path(csv_path: &Path) -> PathBuf {
    csv_path.with_extension("run.json")
}

/// The settings a row depends on: the tree's key, features, mode, limits, repeats and host.
pub fn settings(info: &RunInfo, key: &str) -> Value {
    json!({
        "tree": key,
        "features": info.features,
        "quick": info.quick,
        "limits": info.limits,
        "repeats": info.repeats,
        "host": info.machine.host,
    })
}

/// Writes the run's `settings` next to `csv_path`.
pub fn write_settings(csv_path: &Path, settings: &Value) -> Result<()> {
    let path = settings_path(csv_path);
    let text = serde_json::to_string_pretty(settings)? + "\n";
    std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))
}

/// The cells of a CSV line (RFC 4180 quoting, as `report::csv_row` writes them).
fn cells(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cell = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                cell.push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cell)),
            (c, _) => cell.push(c),
        }
    }
    out.push(cell);
    out
}

/// What a stopped run left: its complete CSV rows (without the header), each as written and
/// as a measurement.
#[derive(Debug, Default)]
pub struct Kept {
    /// The rows in order: the line and its measurement.
    pub rows: Vec<(String, Measurement)>,
}

/// Reads the rows of the stopped run in `csv_path` whose settings file holds `settings`: an
/// error names the first setting that differs; a last line without its newline is dropped.
pub fn read(csv_path: &Path, settings: &Value) -> Result<Kept> {
    let path = settings_path(csv_path);
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "--resume: no settings of an earlier run ({}); run without --resume",
            path.display()
        )
    })?;
    let recorded: Value =
        serde_json::from_str(&text).with_context(|| format!("reading {}", path.display()))?;
    if let Some((k, now)) = settings
        .as_object()
        .into_iter()
        .flatten()
        .find(|(k, v)| recorded.get(k.as_str()) != Some(v))
    {
        bail!(
            "--resume: the run in {} has {k} = {}, this run {now}; resume with the same options \
             and tree, or run without --resume",
            path.display(),
            recorded.get(k.as_str()).unwrap_or(&Value::Null)
        );
    }
    let text = std::fs::read_to_string(csv_path)
        .with_context(|| format!("--resume: reading {}", csv_path.display()))?;
    let complete = text.rfind('\n').map_or("", |p| &text[..p]);
    let mut lines = complete.lines();
    if lines.next() != Some(CSV_HEADER) {
        bail!(
            "--resume: {} does not start with the bench header",
            csv_path.display()
        );
    }
    let header: Vec<&str> = CSV_HEADER.split(',').collect();
    let col = |name: &str| header.iter().position(|&h| h == name);
    let fields = [
        "instance",
        "backend",
        "status",
        "energy_j",
        "bound_j",
        "median_s",
        "worst_s",
        "runs",
        "nodes",
        "peak_rss_kib",
        "note",
    ];
    let at: Vec<usize> = fields
        .iter()
        .map(|f| col(f).with_context(|| format!("the bench header has no `{f}`")))
        .collect::<Result<_>>()?;
    let mut kept = Kept::default();
    for (k, line) in lines.enumerate() {
        let c = cells(line);
        if c.len() != header.len() {
            bail!(
                "--resume: {} line {}: {} cells, the header has {}",
                csv_path.display(),
                k + 2,
                c.len(),
                header.len()
            );
        }
        let worker_line: Vec<&str> = std::iter::once("result")
            .chain(at.iter().map(|&i| c[i].as_str()))
            .collect();
        let m = Measurement::from_line(&worker_line.join("\t"))
            .with_context(|| format!("--resume: {} line {}", csv_path.display(), k + 2))?;
        kept.rows.push((line.to_string(), m));
    }
    Ok(kept)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_follow_the_quoting_of_the_writer() {
        assert_eq!(cells("a,,b"), ["a", "", "b"]);
        assert_eq!(
            cells("x,\"say \"\"hi\"\", then, go\",y"),
            ["x", "say \"hi\", then, go", "y"]
        );
    }
}
