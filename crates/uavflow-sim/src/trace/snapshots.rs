//! The [`SnapshotWriter`] observer: every interval's question as a snapshot file in the
//! contract's format (`docs/snapshot-format.md`), so that `uavflow solve DIR/k.json` solves
//! interval k again.

use std::path::{Path, PathBuf};

use uavflow_model::{Interval, Snapshot};

use crate::error::SimError;
use crate::observer::Observer;

/// An observer that writes interval k's problem (start positions, batteries, and for tracking
/// the target and the motion limits) to `k.json` in a folder, before the interval is decided.
#[derive(Debug)]
pub struct SnapshotWriter {
    dir: PathBuf,
}

impl SnapshotWriter {
    /// Creates `dir` if needed; files of an earlier run in it are replaced as intervals are
    /// written.
    pub fn create(dir: &Path) -> Result<SnapshotWriter, SimError> {
        std::fs::create_dir_all(dir).map_err(|source| SimError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        Ok(SnapshotWriter {
            dir: dir.to_path_buf(),
        })
    }

    /// The file of interval `k`: `DIR/k.json`.
    pub fn path(&self, k: usize) -> PathBuf {
        self.dir.join(format!("{k}.json"))
    }
}

impl Observer for SnapshotWriter {
    fn question(&mut self, k: usize, interval: &Interval) -> Result<(), SimError> {
        let path = self.path(k);
        let mut text =
            serde_json::to_string_pretty(&Snapshot::from_interval(interval)).map_err(|e| {
                SimError::BadTrace {
                    path: path.clone(),
                    line: 1,
                    message: format!("cannot encode the snapshot: {e}"),
                }
            })?;
        text.push('\n');
        // Written to a temporary name and renamed, so that a file named k.json is complete.
        let partial = self.dir.join(format!(".{k}.json.partial"));
        std::fs::write(&partial, text)
            .and_then(|()| std::fs::rename(&partial, &path))
            .map_err(|source| SimError::Io { path, source })
    }
}
