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
        std::fs::write(dir.join("new.txt"), "x").unwrap();
        assert_eq!(revision(&dir), format!("{clean}-dirty"));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(revision(&dir), "unknown");
    }
}
