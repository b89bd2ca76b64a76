//! `uavflow simulate tracking` writes the tracking mission's own figures (trajectories,
//! position error, batteries) as whole SVG files and lists them, also when the run stops at
//! once (B = 5 kbit/s is below one sensor's 5 x 1024 bit per second).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const FIGURES: [&str; 5] = [
    "normalised_energy.svg",
    "aggregators.svg",
    "trajectories.svg",
    "position_error.svg",
    "batteries.svg",
];

fn fresh(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("tracking_figures")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn fly(dir: &Path, toml: &str) -> Output {
    let config = dir.join("mission.toml");
    std::fs::write(&config, toml).unwrap();
    Command::new(env!("CARGO_BIN_EXE_uavflow"))
        .args(["simulate", "tracking", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .expect("the uavflow binary runs")
}

/// The file's text, checked to be one whole SVG document.
fn whole_svg(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(text.trim_start().starts_with("<svg"), "{}", path.display());
    assert!(text.trim_end().ends_with("</svg>"), "{}", path.display());
    assert_eq!(text.matches("<svg").count(), 1, "{}", path.display());
    text
}

/// The paths on the summary's `files:` line.
fn listed(stdout: &str) -> Vec<String> {
    stdout
        .lines()
        .find_map(|l| l.strip_prefix("files: "))
        .expect("a files: line")
        .split(", ")
        .map(str::to_string)
        .collect()
}

#[test]
fn a_short_mission_writes_and_lists_the_tracking_figures() {
    let dir = fresh("short");
    let out = fly(&dir, "[tracking]\nintervals = 5\n");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let files = listed(&stdout);
    for f in FIGURES {
        let path = dir.join("out").join(f);
        assert!(
            files.contains(&path.display().to_string()),
            "{f} not listed: {stdout}"
        );
        whole_svg(&path);
    }
    let t = whole_svg(&dir.join("out/trajectories.svg"));
    assert!(t.contains("x (m)") && t.contains("y (m)"));
    assert!(
        t.contains("B = 7 kbit/s, optimal, pi_min = 6 (ln)"),
        "caption"
    );
    let e = whole_svg(&dir.join("out/position_error.svg"));
    assert!(e.contains("position error (m)"));
    let b = whole_svg(&dir.join("out/batteries.svg"));
    assert!(b.contains("remaining energy e_i (J)"));
}

#[test]
fn a_run_that_stops_at_once_still_writes_whole_figures() {
    let dir = fresh("stopped");
    let out = fly(&dir, "[tracking.radio]\nbandwidth_bps = 5000.0\n");
    assert_eq!(out.status.code(), Some(1));
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("interval 0 is infeasible"), "{stdout}");
    for f in FIGURES {
        whole_svg(&dir.join("out").join(f));
    }
}
