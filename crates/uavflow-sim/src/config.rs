//! Mission files: the `[run]` settings every mission file shares ([`RunSettings`]), and the
//! parsers that read a whole mission file (TOML, or JSON by extension) into the mission's own
//! configuration type, rejecting unknown fields and naming the field of every error.

use std::path::Path;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use uavflow_solvers::SolveOptions;

use crate::error::ConfigError;
use crate::record::Until;
use crate::runner::RunOptions;

/// Settings of the run itself (not of the mission): the `[run]` table of a mission file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RunSettings {
    /// Seed handed to the mission (missions without random elements ignore it).
    pub seed: u64,
    /// Stop after this many intervals; absent: run to the mission's end.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_intervals: Option<usize>,
    /// Wall-clock limit of each solve, s; absent: no limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solve_time_limit_s: Option<f64>,
    /// Memory budget of each solve's search, MiB (at least 1); absent: 2048 MiB. Past it the
    /// `dp` backend stops like at the time limit, with its best plan and a proven bound.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solve_memory_limit_mib: Option<u64>,
    /// When the run ends as batteries run out: `first`, `half` or `last` (the default).
    pub until: Until,
}

impl RunSettings {
    /// Checks every value; the error names the field (`run.max_intervals`, ...).
    pub fn validate(&self) -> Result<(), ConfigError> {
        if self.max_intervals == Some(0) {
            return Err(ConfigError::Invalid {
                field: "run.max_intervals".into(),
                problem: "must be at least 1 interval (leave it out to run the whole mission)"
                    .into(),
            });
        }
        self.run_options().map(|_| ())
    }

    /// The runner's options: seed, interval limit, solve time and memory limits.
    pub fn run_options(&self) -> Result<RunOptions, ConfigError> {
        let mut solve = SolveOptions::default();
        if let Some(s) = self.solve_time_limit_s {
            solve = solve
                .with_time_limit_s(s)
                .map_err(|e| ConfigError::Invalid {
                    field: "run.solve_time_limit_s".into(),
                    problem: match e {
                        uavflow_solvers::SolveError::InvalidOptions { problem, .. } => problem,
                        other => other.to_string(),
                    },
                })?;
        }
        if let Some(mib) = self.solve_memory_limit_mib {
            solve = solve
                .with_memory_limit_bytes(mib.saturating_mul(1 << 20))
                .map_err(|_| ConfigError::Invalid {
                    field: "run.solve_memory_limit_mib".into(),
                    problem: format!("must be at least 1 MiB, got {mib}"),
                })?;
        }
        Ok(RunOptions {
            seed: self.seed,
            max_intervals: self.max_intervals,
            solve,
            until: self.until,
        })
    }

    /// The `[run]` table as commented TOML: every field with its unit; parsing it gives back
    /// these settings.
    pub fn to_documented_toml(&self) -> String {
        format!(
            r#"[run]
# Seed handed to the mission (missions without random elements ignore it).
seed = {seed}
# Stop after this many decision intervals; absent: fly the whole mission.
{max_intervals}
# Wall-clock limit of each solve, s; absent: no limit.
{time_limit}
# Memory budget of each solve's search, MiB; absent: 2048. Past it the search stops like at
# the time limit, with its best plan and a proven bound.
{memory_limit}
# With finite batteries, a UAV that cannot take part in an interval any more is out (it no
# longer senses or relays) and the run goes on; it stops when "first" [the first UAV is out,
# FND], "half" [half of them, HND] or "last" [every UAV, LND] is.
until = "{until}"
"#,
            until = self.until.name(),
            seed = self.seed,
            max_intervals = optional(
                "max_intervals",
                self.max_intervals.map(|v| v.to_string()),
                "100"
            ),
            time_limit = optional(
                "solve_time_limit_s",
                self.solve_time_limit_s.map(toml_float),
                "10.0"
            ),
            memory_limit = optional(
                "solve_memory_limit_mib",
                self.solve_memory_limit_mib.map(|v| v.to_string()),
                "2048"
            ),
        )
    }
}

/// A float as TOML: Rust's shortest round-trip form, which always has a `.` or an exponent.
pub fn toml_float(v: f64) -> String {
    format!("{v:?}")
}

/// `name = value` when set, otherwise the commented example `# name = example`.
pub fn optional(name: &str, v: Option<String>, example: &str) -> String {
    match v {
        Some(v) => format!("{name} = {v}"),
        None => format!("# {name} = {example}"),
    }
}

/// The parser's path and message; for a missing or repeated field the path ends in its name
/// rather than in its parent (for an unknown field the parser's path already does).
fn parse_error(path: String, message: String) -> ConfigError {
    let mut field = path;
    for prefix in ["missing field `", "duplicate field `"] {
        if let Some(rest) = message.strip_prefix(prefix) {
            if let Some(name) = rest.split('`').next() {
                field = if field == "." || field.is_empty() {
                    name.to_string()
                } else {
                    format!("{field}.{name}")
                };
            }
        }
    }
    ConfigError::Parse { field, message }
}

/// Parses a mission file from TOML; unknown fields and wrong types are errors naming the field.
pub fn from_toml<T: DeserializeOwned>(text: &str) -> Result<T, ConfigError> {
    let de = toml::Deserializer::parse(text).map_err(|e| ConfigError::Syntax {
        message: format!("invalid TOML: {}", e.to_string().trim_end()),
    })?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let message = e.inner().message().trim_end().to_string();
        parse_error(e.path().to_string(), message)
    })
}

/// Parses a mission file from JSON; unknown fields and wrong types are errors naming the field.
pub fn from_json<T: DeserializeOwned>(text: &str) -> Result<T, ConfigError> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let value: T = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        if e.inner().is_syntax() || e.inner().is_eof() {
            return ConfigError::Syntax {
                message: format!("invalid JSON: {}", e.inner()),
            };
        }
        let message = e.inner().to_string();
        parse_error(e.path().to_string(), message)
    })?;
    de.end().map_err(|e| ConfigError::Syntax {
        message: format!("invalid JSON: unexpected content after the configuration: {e}"),
    })?;
    Ok(value)
}

/// Reads the mission file `path`: JSON when it ends in `.json`, TOML otherwise (values are not
/// validated here: that is the mission's own check).
pub fn from_path<T: DeserializeOwned>(path: &Path) -> Result<T, ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
    {
        from_json(&text)
    } else {
        from_toml(&text)
    }
}

/// Refuses a mission file whose table `table` gives both `a` and `b`, two fields that exclude
/// each other (for example `base_m` and `bases_m`): a configuration cannot tell a field left
/// at its default from one written at that value, so the file's own keys are read. A file
/// that does not parse is left to the configuration's own parser to report.
pub fn refuse_both(path: &Path, table: &str, a: &str, b: &str) -> Result<(), ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let both = if json {
        serde_json::from_str::<serde_json::Value>(&text)
            .ok()
            .is_some_and(|v| {
                v.get(table)
                    .is_some_and(|t| t.get(a).and(t.get(b)).is_some())
            })
    } else {
        text.parse::<toml::Table>().ok().is_some_and(|v| {
            v.get(table)
                .is_some_and(|t| t.get(a).and(t.get(b)).is_some())
        })
    };
    if both {
        return Err(ConfigError::Invalid {
            field: format!("{table}.{b}"),
            problem: format!("both `{a}` and `{b}` are given: keep exactly one"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_of_two_exclusive_fields_are_refused_in_toml_and_json() {
        let dir = std::env::temp_dir().join(format!("uavflow-refuse-both-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let toml_file = dir.join("m.toml");
        // The default value written out still counts as given.
        std::fs::write(
            &toml_file,
            "[mapping]\nbase_m = [1500.0, 1500.0]\nbases_m = [[0.0, 0.0]]\n",
        )
        .unwrap();
        let e = refuse_both(&toml_file, "mapping", "base_m", "bases_m").unwrap_err();
        assert_eq!(e.field(), Some("mapping.bases_m"));
        assert!(e.to_string().contains("keep exactly one"), "{e}");
        std::fs::write(&toml_file, "[mapping]\nbases_m = [[0.0, 0.0]]\n").unwrap();
        assert!(refuse_both(&toml_file, "mapping", "base_m", "bases_m").is_ok());
        let json_file = dir.join("m.json");
        std::fs::write(
            &json_file,
            r#"{"tracking": {"base_m": [0, 0], "bases_m": [[1, 1]]}}"#,
        )
        .unwrap();
        let e = refuse_both(&json_file, "tracking", "base_m", "bases_m").unwrap_err();
        assert_eq!(e.field(), Some("tracking.bases_m"));
        std::fs::write(&json_file, r#"{"tracking": {"base_m": [0, 0]}}"#).unwrap();
        assert!(refuse_both(&json_file, "tracking", "base_m", "bases_m").is_ok());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A mission file of the shape every mission uses: `[run]` plus the mission's table.
    #[derive(Debug, Default, PartialEq, Deserialize)]
    #[serde(deny_unknown_fields, default)]
    struct File {
        run: RunSettings,
        demo: Demo,
    }

    #[derive(Debug, Default, PartialEq, Deserialize)]
    #[serde(deny_unknown_fields, default)]
    struct Demo {
        speed_m_s: f64,
        inner: Inner,
    }

    #[derive(Debug, Default, PartialEq, Deserialize)]
    #[serde(deny_unknown_fields, default)]
    struct Inner {
        lanes: usize,
    }

    #[test]
    fn the_printed_run_table_parses_back() {
        let run = RunSettings {
            seed: 7,
            max_intervals: Some(3),
            solve_time_limit_s: Some(2.5),
            solve_memory_limit_mib: Some(512),
            until: Until::First,
        };
        let file: File = from_toml(&run.to_documented_toml()).unwrap();
        assert_eq!(file.run, run);
        let default: File = from_toml(&RunSettings::default().to_documented_toml()).unwrap();
        assert_eq!(default.run, RunSettings::default());
    }

    #[test]
    fn the_memory_budget_reaches_the_solver_in_bytes() {
        let file: File = from_toml("[run]\nsolve_memory_limit_mib = 3\n").unwrap();
        let options = file.run.run_options().unwrap();
        assert_eq!(options.solve.memory_limit_bytes(), 3 * 1024 * 1024);
        let default = RunSettings::default().run_options().unwrap();
        assert_eq!(
            default.solve.memory_limit_bytes(),
            uavflow_solvers::DEFAULT_MEMORY_LIMIT_BYTES
        );
    }

    #[test]
    fn an_empty_file_is_the_default() {
        assert_eq!(from_toml::<File>("").unwrap(), File::default());
        assert_eq!(from_json::<File>("{}").unwrap(), File::default());
    }

    #[test]
    fn errors_name_the_field() {
        let cases = [
            ("[demo]\nspeed_m_s = \"fast\"\n", "demo.speed_m_s"),
            ("[demo.inner]\ntau = 20.0\n", "demo.inner.tau"),
            ("[run]\nseed = -1\n", "run.seed"),
            ("[demo.inner]\nlanes = true\n", "demo.inner.lanes"),
        ];
        for (text, field) in cases {
            let err = from_toml::<File>(text).unwrap_err();
            assert_eq!(err.field(), Some(field), "{text}: {err}");
        }
        let err = from_json::<File>(r#"{"demo": {"inner": {"lanes": 2.5}}}"#).unwrap_err();
        assert_eq!(err.field(), Some("demo.inner.lanes"), "{err}");
        let err = from_toml::<File>("[demo\n").unwrap_err();
        assert!(err.to_string().starts_with("invalid TOML"), "{err}");
        let err = from_json::<File>("{\"run\": ").unwrap_err();
        assert!(err.to_string().starts_with("invalid JSON"), "{err}");
        let err = from_json::<File>("{} {}").unwrap_err();
        assert!(err.to_string().starts_with("invalid JSON"), "{err}");
    }

    #[test]
    fn out_of_range_run_settings_name_the_field() {
        for (text, field) in [
            ("[run]\nmax_intervals = 0\n", "run.max_intervals"),
            (
                "[run]\nsolve_time_limit_s = 0.0\n",
                "run.solve_time_limit_s",
            ),
            (
                "[run]\nsolve_memory_limit_mib = 0\n",
                "run.solve_memory_limit_mib",
            ),
        ] {
            let file: File = from_toml(text).unwrap();
            let err = file.run.validate().unwrap_err();
            assert_eq!(err.field(), Some(field), "{text}: {err}");
        }
    }
}
