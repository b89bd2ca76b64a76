//! Reading back the trace of a run that stopped, to resume it: only lines the writer finished
//! (ended by a newline) count, and the first field in which two rows or run records differ is
//! named by its JSON path.

use std::path::Path;

use serde_json::Value;

use crate::error::SimError;
use crate::record::TraceRow;

/// The complete part of a JSON Lines trace.
#[derive(Debug, Clone, PartialEq)]
pub struct CompleteTrace {
    /// Every row whose line ends with a newline, in order (intervals 0, 1, ...).
    pub rows: Vec<TraceRow>,
    /// Bytes of the file those lines take, from its start, bytes.
    pub complete_bytes: u64,
    /// Bytes after them: a last line the run had not finished writing when it stopped, bytes.
    pub partial_bytes: u64,
}

/// Reads the rows of a JSON Lines trace that a run may have left half written: a last line
/// without its newline (the run was killed while writing it) is left out, even when it parses,
/// and reported in [`CompleteTrace::partial_bytes`]. A complete line that is not a row, or rows
/// not numbered 0, 1, ... in order, are an error naming the line.
pub fn read_complete_jsonl(path: &Path) -> Result<CompleteTrace, SimError> {
    let bytes = std::fs::read(path).map_err(|source| SimError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let complete = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
    let bad = |line: usize, message: String| SimError::BadTrace {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut rows: Vec<TraceRow> = Vec::new();
    for (k, line) in bytes[..complete]
        .split_inclusive(|&b| b == b'\n')
        .enumerate()
    {
        let line = &line[..line.len() - 1];
        let text = std::str::from_utf8(line).map_err(|e| bad(k + 1, e.to_string()))?;
        let row: TraceRow = serde_json::from_str(text).map_err(|e| bad(k + 1, e.to_string()))?;
        if row.interval != k {
            return Err(bad(
                k + 1,
                format!(
                    "the row is interval {}, expected interval {k}",
                    row.interval
                ),
            ));
        }
        rows.push(row);
    }
    Ok(CompleteTrace {
        rows,
        complete_bytes: complete as u64,
        partial_bytes: (bytes.len() - complete) as u64,
    })
}

/// The first place where `a` and `b` differ: its JSON path (`uavs[1].energy_j`; empty for the
/// top level) and the two values there, or `None` when they are equal.
pub fn first_difference(a: &Value, b: &Value) -> Option<(String, Value, Value)> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys = x.keys().chain(y.keys().filter(|k| !x.contains_key(*k)));
            for key in keys {
                let (p, q) = (
                    x.get(key).unwrap_or(&Value::Null),
                    y.get(key).unwrap_or(&Value::Null),
                );
                if let Some((path, u, v)) = first_difference(p, q) {
                    let sep = if path.is_empty() || path.starts_with('[') {
                        ""
                    } else {
                        "."
                    };
                    return Some((format!("{key}{sep}{path}"), u, v));
                }
            }
            None
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            x.iter().zip(y).enumerate().find_map(|(i, (p, q))| {
                first_difference(p, q).map(|(path, u, v)| {
                    let sep = if path.is_empty() || path.starts_with('[') {
                        ""
                    } else {
                        "."
                    };
                    (format!("[{i}]{sep}{path}"), u, v)
                })
            })
        }
        _ if a == b => None,
        _ => Some((String::new(), a.clone(), b.clone())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn the_first_difference_is_named_by_its_path() {
        let a = json!({"interval": 3, "uavs": [{"x_m": 1.0}, {"x_m": 2.0, "y_m": 0.5}]});
        let mut b = a.clone();
        assert_eq!(first_difference(&a, &b), None);
        b["uavs"][1]["y_m"] = json!(0.25);
        assert_eq!(
            first_difference(&a, &b),
            Some(("uavs[1].y_m".into(), json!(0.5), json!(0.25)))
        );
        let c = json!({"interval": 3, "links": [1]});
        let d = json!({"interval": 3, "links": [1, 2]});
        assert_eq!(
            first_difference(&c, &d),
            Some(("links".into(), json!([1]), json!([1, 2])))
        );
        assert_eq!(
            first_difference(&json!({"a": 1}), &json!({"a": 1, "b": true})),
            Some(("b".into(), Value::Null, json!(true)))
        );
    }
}
