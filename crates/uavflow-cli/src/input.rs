//! Reading a snapshot file into a validated [`Interval`] (fixed positions, or a tracking
//! interval whose motion is a decision), with errors that name the file, the field and what is
//! wrong (exit status 2).

use std::path::Path;

use anyhow::anyhow;
use uavflow_model::{Interval, Snapshot, SnapshotError};

use crate::exit::{Code, Failure};

/// An invalid-input failure (exit status 2) whose message starts with the file name.
pub fn invalid_input(path: &Path, message: &str) -> Failure {
    Failure::new(Code::InvalidInput, anyhow!("{}: {message}", path.display()))
}

/// Reads and validates the snapshot at `path` as an interval; every failure has exit status 2
/// and a message that starts with the file name.
pub fn load_interval(path: &Path) -> Result<Interval, Failure> {
    let text = read_snapshot(path)?;
    Snapshot::parse_interval(&text).map_err(|e| invalid_input(path, &describe(&e)))
}

/// The text of the snapshot file at `path`: readable, UTF-8 and not empty.
fn read_snapshot(path: &Path) -> Result<String, Failure> {
    let fail = |message: String| invalid_input(path, &message);
    let bytes = std::fs::read(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        fail(format!(
            "not UTF-8 text (invalid byte at offset {}): a snapshot is a JSON file",
            e.utf8_error().valid_up_to()
        ))
    })?;
    if text.trim().is_empty() {
        return Err(fail(
            "the file is empty: expected a JSON snapshot object".to_string(),
        ));
    }
    Ok(text)
}

/// A hint for parser messages whose cause is not obvious from the JSON alone.
fn hint(message: &str) -> &'static str {
    if message.starts_with("expected value") {
        " (not a JSON value: JSON has no NaN or Infinity, numbers must be finite and written out)"
    } else if message.starts_with("number out of range") {
        " (a number must be finite: its magnitude must be below about 1.8e308)"
    } else if message.starts_with("trailing characters") {
        " (the array has more elements than allowed: positions are [x, y] in m)"
    } else {
        ""
    }
}

/// Describes a snapshot error as `field `PATH`: what is wrong`, and as `invalid JSON ...` for
/// syntax errors, where no field could be read.
pub fn describe(err: &SnapshotError) -> String {
    let (field, message) = match err {
        SnapshotError::Invalid { .. } => return err.to_string(),
        SnapshotError::Parse { field, message } => (field.as_str(), message.as_str()),
    };
    let hint = hint(message);
    if let Some(parent) = field.strip_suffix('?') {
        // The parser stopped where it expected a field name: a syntax error.
        let parent = parent.strip_suffix('.').unwrap_or(parent);
        return if parent.is_empty() || parent == "." {
            format!("invalid JSON: {message}{hint}")
        } else {
            format!("invalid JSON inside `{parent}`: {message}{hint}")
        };
    }
    if field == "." || field.is_empty() {
        format!("top level: {message}{hint}")
    } else {
        format!("field `{field}`: {message}{hint}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(field: &str, message: &str) -> String {
        describe(&SnapshotError::Parse {
            field: field.into(),
            message: message.into(),
        })
    }

    #[test]
    fn syntax_errors_name_the_enclosing_field() {
        assert_eq!(
            parse("data_types[0].?", "trailing comma at line 6 column 56"),
            "invalid JSON inside `data_types[0]`: trailing comma at line 6 column 56"
        );
        assert_eq!(
            parse("?", "expected `,` or `}` at line 6 column 3"),
            "invalid JSON: expected `,` or `}` at line 6 column 3"
        );
    }

    #[test]
    fn other_errors_keep_the_parser_path() {
        assert_eq!(
            parse(".", "invalid type: integer `4`, expected struct Snapshot"),
            "top level: invalid type: integer `4`, expected struct Snapshot"
        );
        assert!(parse(
            "uavs[1].position[0]",
            "number out of range at line 3 column 32"
        )
        .starts_with("field `uavs[1].position[0]`: number out of range"));
        let invalid = SnapshotError::Invalid {
            field: "data_types[0].gamma".into(),
            problem: "must lie in [0, 1]".into(),
        };
        assert_eq!(
            describe(&invalid),
            "field `data_types[0].gamma`: must lie in [0, 1]"
        );
    }
}
