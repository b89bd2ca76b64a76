//! The paper's example intervals, solved with every compiled backend.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use uavflow_model::{baseline_plan, evaluate, Problem, Snapshot};
use uavflow_solvers::{Backend, SolveError, SolveOptions, Status};

use super::quotes::Quotes;

/// The git revision of the tree, `-dirty` when modified (the one definition is in
/// `crate::provenance`; `mapping.rs` takes it from here).
pub use crate::provenance::revision;

/// Solves every snapshot of `tests/snapshots/paper`, prints the table, writes
/// `out_dir/paper_snapshots.csv` and records `snapshots.NAME.energy_mj` (the first proven
/// optimum) and `snapshots.NAME.baseline_mj` in `q`.
pub fn run(root: &Path, out_dir: &Path, q: &mut Quotes) -> Result<()> {
    let dir = root.join("tests/snapshots/paper");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    if files.is_empty() {
        bail!("no snapshots in {}", dir.display());
    }
    let backends = Backend::exact();
    let rev = revision(root);
    println!(
        "uavflow reproduce: {} paper snapshots, backends: {} (revision {rev})\n",
        files.len(),
        backends
            .iter()
            .map(|b| b.name())
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!(
        "{:<28} {:<10} {:<9} {:>13} {:>13} {:>8} {:>10}  roles",
        "snapshot", "solver", "status", "energy (mJ)", "baseline (mJ)", "saving", "time (ms)"
    );
    let mut csv = String::from(
        "revision,snapshot,solver,status,energy_j,bound_j,baseline_energy_j,saving_percent,solve_seconds,nodes\n",
    );
    let mut disagreements = Vec::new();
    for file in &files {
        let name = file.file_name().unwrap_or_default().to_string_lossy();
        let text =
            std::fs::read_to_string(file).with_context(|| format!("reading {}", file.display()))?;
        let problem: Problem =
            Snapshot::parse_problem(&text).with_context(|| format!("{}", file.display()))?;
        let baseline = evaluate(&problem, &baseline_plan(&problem)).energy_j;
        let mut energies = Vec::new();
        for &backend in &backends {
            let solver = backend.solver()?;
            let solution =
                match solver.solve(&problem, &SolveOptions::default().with_time_limit_s(60.0)?) {
                    Ok(s) => s,
                    Err(SolveError::TooLarge { message, .. }) => {
                        println!("{name:<28} {:<10} skipped: {message}", backend.name());
                        continue;
                    }
                    Err(e) => return Err(e).with_context(|| format!("{name}: backend {backend}")),
                };
            let energy = solution.energy_j();
            let saving = energy.map(|e| 100.0 * (1.0 - e / baseline));
            let roles = solution
                .plan()
                .map(|p| {
                    p.plan()
                        .roles(problem.n(), problem.m())
                        .iter()
                        .enumerate()
                        .map(|(i, r)| format!("{i}:{r}"))
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .unwrap_or_else(|| solution.reason().unwrap_or("").to_string());
            let fmt_mj = |v: Option<f64>| v.map_or("-".into(), |v| format!("{:.4}", v * 1e3));
            println!(
                "{:<28} {:<10} {:<9} {:>13} {:>13.4} {:>8} {:>10.3}  {}",
                name,
                backend.name(),
                solution.status(),
                fmt_mj(energy),
                baseline * 1e3,
                saving.map_or("-".into(), |s| format!("{s:.1}%")),
                solution.stats().seconds * 1e3,
                roles
            );
            let _ = writeln!(
                csv,
                "{rev},{name},{},{},{},{},{baseline},{},{},{}",
                backend.name(),
                solution.status(),
                energy.map_or(String::new(), |e| e.to_string()),
                solution.bound_j().map_or(String::new(), |e| e.to_string()),
                saving.map_or(String::new(), |s| s.to_string()),
                solution.stats().seconds,
                solution.stats().nodes
            );
            if solution.status() == Status::Optimal {
                energies.push((backend, energy.unwrap_or(f64::NAN)));
            }
        }
        let stem = name.trim_end_matches(".json");
        q.value(format!("snapshots.{stem}.baseline_mj"), baseline * 1e3);
        if let Some(&(_, e0)) = energies.first() {
            q.value(format!("snapshots.{stem}.energy_mj"), e0 * 1e3);
        }
        if let Some(&(first, e0)) = energies.first() {
            for &(b, e) in &energies[1..] {
                if (e - e0).abs() > 1e-6 * e0.abs().max(1e-12) {
                    disagreements.push(format!("{name}: {first} {e0} J vs {b} {e} J"));
                }
            }
        }
    }
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let csv_path = out_dir.join("paper_snapshots.csv");
    std::fs::write(&csv_path, csv).with_context(|| format!("writing {}", csv_path.display()))?;
    println!("\nwrote {}", csv_path.display());
    if !disagreements.is_empty() {
        bail!(
            "backends disagree on the optimum:\n{}",
            disagreements.join("\n")
        );
    }
    Ok(())
}
