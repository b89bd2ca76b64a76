//! Finished parts of a reproduction, kept for `--resume`: after a part has run, its quoted
//! values and blocks go to `DIR/parts/PART.json` with the key of the tree they came from
//! ([`crate::provenance::tree_key`]); a rerun with `--resume` takes a part from there instead
//! of running it again when the key is that of the tree now (its CSVs and figures in DIR are
//! the ones that run wrote). A part killed half way has no such file and runs again.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde_json::json;

use super::quotes::Quotes;

/// The file of a finished part.
fn path(out_dir: &Path, part: &str) -> PathBuf {
    out_dir.join("parts").join(format!("{part}.json"))
}

/// The quotes of `part` kept in `out_dir` from a run of the tree `key`, if there are any.
pub fn kept(out_dir: &Path, part: &str, key: &str) -> Option<Quotes> {
    let text = std::fs::read_to_string(path(out_dir, part)).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    if json.get("key")?.as_str()? != key {
        return None;
    }
    Quotes::from_json(json.get("quotes")?)
}

/// Keeps the quotes `q` of the finished `part`, from the tree `key` (written to a temporary
/// file first, so that a kill leaves either the old file or the new one).
pub fn keep(out_dir: &Path, part: &str, key: &str, q: &Quotes) -> Result<()> {
    let file = path(out_dir, part);
    let dir = file.parent().context("a part file has a folder")?;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let text = serde_json::to_string_pretty(&json!({ "key": key, "quotes": q.to_json() }))?;
    let tmp = file.with_extension("json.tmp");
    std::fs::write(&tmp, text + "\n").with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, &file).with_context(|| format!("writing {}", file.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kept_part_is_reused_only_for_its_own_tree() {
        let dir = std::env::temp_dir().join(format!("xtask-parts-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut q = Quotes::default();
        q.value("mapping.x", 0.1 + 0.2);
        q.block("mapping.table", "| a |");
        assert!(kept(&dir, "mapping", "abc").is_none());
        keep(&dir, "mapping", "abc", &q).unwrap();
        let back = kept(&dir, "mapping", "abc").unwrap();
        assert_eq!(back.to_json(), q.to_json());
        assert_eq!(
            back.to_json()["values"]["mapping.x"],
            json!(0.30000000000000004)
        );
        assert!(kept(&dir, "mapping", "abd").is_none());
        assert!(kept(&dir, "tracking", "abc").is_none());
        std::fs::write(path(&dir, "mapping"), "{\"key\": \"abc\", \"quo").unwrap();
        assert!(kept(&dir, "mapping", "abc").is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
