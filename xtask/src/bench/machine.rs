//! What the run was made on and from: CPU, cores, memory, host, revision, compiler.

use std::path::Path;
use std::process::Command;

use crate::provenance::{command_output, revision};

/// The machine and source tree of a run.
#[derive(Debug, Clone)]
pub struct Machine {
    /// CPU model (`model name` of /proc/cpuinfo).
    pub cpu: String,
    /// Logical CPUs available to this process.
    pub cores: usize,
    /// Total memory (`MemTotal` of /proc/meminfo), GiB.
    pub memory_gib: Option<f64>,
    /// Host name.
    pub host: String,
    /// Kernel release.
    pub kernel: String,
    /// `git rev-parse --short HEAD`, with `-dirty` when the tree has changes.
    pub revision: String,
    /// `rustc --version`.
    pub rustc: String,
}

fn read(path: &str) -> String {
    std::fs::read_to_string(path).unwrap_or_default()
}

impl Machine {
    /// Reads the machine's description (unknown fields say so).
    pub fn detect(root: &Path) -> Machine {
        let cpuinfo = read("/proc/cpuinfo");
        let cpu = cpuinfo
            .lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
            .unwrap_or_else(|| "unknown CPU".into());
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let memory_gib = read("/proc/meminfo")
            .lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
            .map(|kib| kib / (1024.0 * 1024.0));
        let host = read("/proc/sys/kernel/hostname").trim().to_string();
        let kernel = read("/proc/sys/kernel/osrelease").trim().to_string();
        let rustc = command_output(Command::new("rustc").arg("--version"))
            .unwrap_or_else(|| "rustc (unknown version)".into());
        Machine {
            cpu,
            cores,
            memory_gib,
            host: if host.is_empty() {
                "unknown".into()
            } else {
                host
            },
            kernel,
            revision: revision(root),
            rustc,
        }
    }
}
