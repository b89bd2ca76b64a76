//! Where a run comes from: the workspace it was run in and the git revision of that tree, as
//! every task records them.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Workspace root (the parent of `xtask/`).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// The trimmed standard output of `cmd`, or `None` when it cannot run or fails.
pub fn command_output(cmd: &mut Command) -> Option<String> {
    cmd.output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

/// The short git revision of `root` (`git rev-parse --short HEAD`), with `-dirty` when
/// `git status --porcelain` lists anything, so that results from a modified tree say so;
/// `unknown` outside a git checkout.
pub fn revision(root: &Path) -> String {
    let Some(rev) = command_output(
        Command::new("git")
            .args(["rev-parse", "--short", "HEAD"])
            .current_dir(root),
    ) else {
        return "unknown".into();
    };
    let dirty = command_output(
        Command::new("git")
            .args(["status", "--porcelain"])
            .current_dir(root),
    )
    .is_some_and(|s| !s.is_empty());
    if dirty {
        format!("{rev}-dirty")
    } else {
        rev
    }
}

/// What a result of `root` depends on, to tell whether a result kept from an earlier run may be
/// reused: the [`revision`], and for a modified tree also a hash of its changes (`git diff HEAD`
/// and the untracked files' names and contents), so that an edit between two runs of a dirty
/// tree gives another key.
pub fn tree_key(root: &Path) -> String {
    use std::hash::{Hash, Hasher};
    let rev = revision(root);
    if !rev.ends_with("-dirty") {
        return rev;
    }
    // DefaultHasher::new() has fixed keys: the same changes give the same hash in every run.
    let mut h = std::collections::hash_map::DefaultHasher::new();
    command_output(Command::new("git").args(["diff", "HEAD"]).current_dir(root)).hash(&mut h);
    let untracked = command_output(
        Command::new("git")
            .args(["ls-files", "--others", "--exclude-standard"])
            .current_dir(root),
    )
    .unwrap_or_default();
    for file in untracked.lines() {
        file.hash(&mut h);
        std::fs::read(root.join(file)).ok().hash(&mut h);
    }
    format!("{rev}-{:016x}", h.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_holds_the_workspace_manifest() {
        assert!(root().join("xtask/Cargo.toml").is_file());
    }

    #[test]
    fn revision_marks_a_dirty_tree() {
        // A fresh repository with one commit: clean, then with an untracked file, dirty.
        let dir = std::env::temp_dir().join(format!("xtask-revision-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let git = |args: &[&str]| {
            command_output(Command::new("git").args(args).current_dir(&dir)).is_some()
        };
        let made = git(&["init", "-q"])
            && git(&[
                "-c",
                "user.name=t",
                "-c",
                "user.email=t@t",
                "-c",
                "commit.gpgsign=false",
                "commit",
                "-q",
                "--allow-empty",
                "-m",
                "t",
            ]);
        if !made {
            // No usable git on this machine: nothing to check.
            let _ = std::fs::remove_dir_all(&dir);
            return;
        }
        let clean = revision(&dir);
        assert!(!clean.is_empty() && clean != "unknown" && !clean.ends_with("-dirty"));
        assert_eq!(tree_key(&dir), clean);
        std::fs::write(dir.join("new.txt"), "x").unwrap();
        assert_eq!(revision(&dir), format!("{clean}-dirty"));
        // The key of a dirty tree follows its content.
        let first = tree_key(&dir);
        assert!(first.starts_with(&format!("{clean}-dirty-")), "{first}");
        assert_eq!(tree_key(&dir), first);
        std::fs::write(dir.join("new.txt"), "y").unwrap();
        assert_ne!(tree_key(&dir), first);
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(revision(&dir), "unknown");
    }
}
