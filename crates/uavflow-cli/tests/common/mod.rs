//! Helpers shared by the binary's end-to-end tests: running `uavflow`, reading its output, and
//! checking every JSON answer against the contract's schema (`docs/answer.schema.json`).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

use serde_json::Value;

/// The `tests/snapshots` folder at the top of the repository.
pub fn snapshots() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/snapshots")
}

/// Runs `uavflow` with `args`.
pub fn uavflow<I, S>(args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    Command::new(env!("CARGO_BIN_EXE_uavflow"))
        .args(args)
        .output()
        .expect("the uavflow binary runs")
}

/// Runs `uavflow solve FILE EXTRA...`.
pub fn solve(file: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        std::ffi::OsString::from("solve"),
        file.as_os_str().to_owned(),
    ];
    args.extend(extra.iter().map(std::ffi::OsString::from));
    uavflow(args)
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).expect("stdout is UTF-8")
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).expect("stderr is UTF-8")
}

/// Runs `solve FILE --format json`, checks the exit status, and parses stdout (checked against
/// the answer schema).
pub fn solve_json(file: &Path, code: i32) -> Value {
    let out = solve(file, &["--format", "json"]);
    assert_eq!(
        out.status.code(),
        Some(code),
        "{}: stdout {} stderr {}",
        file.display(),
        stdout(&out),
        stderr(&out)
    );
    answer_json(&out, &file.display().to_string())
}

/// Text of a process's output bytes.
pub fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).expect("UTF-8")
}

/// A fresh, empty folder `group/name` under cargo's temporary directory.
pub fn fresh(group: &str, name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(group)
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `content` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, content: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, content).unwrap();
    p
}

/// The validator of `docs/answer.schema.json`, the JSON Schema of the answer.
pub fn answer_schema() -> &'static jsonschema::Validator {
    static SCHEMA: OnceLock<jsonschema::Validator> = OnceLock::new();
    SCHEMA.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/answer.schema.json");
        let text = std::fs::read_to_string(&path).expect("docs/answer.schema.json is readable");
        let schema: Value = serde_json::from_str(&text).expect("the answer schema is JSON");
        jsonschema::validator_for(&schema).expect("the answer schema is a valid JSON Schema")
    })
}

/// Parses the stdout of a `--format json` run and checks it against the answer schema.
pub fn answer_json(out: &Output, what: &str) -> Value {
    let json: Value = serde_json::from_str(&stdout(out))
        .unwrap_or_else(|e| panic!("{what}: stdout is not JSON: {e}\n{}", stdout(out)));
    let errors: Vec<String> = answer_schema()
        .iter_errors(&json)
        .map(|e| format!("  {e} at `{}`", e.instance_path()))
        .collect();
    assert!(
        errors.is_empty(),
        "{what}: the answer does not match docs/answer.schema.json:\n{}\n{json}",
        errors.join("\n")
    );
    json
}
