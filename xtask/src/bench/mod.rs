//! `cargo xtask bench`: the fixed seeded suite with every compiled backend (and SCIP when
//! PySCIPOpt is importable), agreement check, ratios to HiGHS, `docs/benchmarks.md` and a CSV.
//!
//! Each (backend, group) is measured in a child process (`xtask bench-worker`, hidden) so that
//! its peak memory (`VmHWM`) is that backend's; results stream back one line per instance and
//! are appended to the CSV at once, so Ctrl-C keeps everything that finished.

mod child;
mod machine;
mod record;
mod report;
mod resume;
mod scip;
mod suite;
mod worker;

use std::collections::HashMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use uavflow_model::Snapshot;
use uavflow_solvers::Backend;

use crate::provenance::root;
use machine::Machine;
use record::{Measurement, Outcome};
use report::{Results, RunInfo};
use suite::{fleet_groups, suite, Group, Kind};

pub use worker::run as run_worker;

/// Default per-solve time limit up to 10 UAVs, s.
const DEFAULT_TIME_LIMIT_S: f64 = 5.0;
/// Default per-solve time limit at 15 and 20 UAVs, s.
const DEFAULT_LARGE_TIME_LIMIT_S: f64 = 10.0;
/// Default per-solve time limit of `--quick`, s.
const DEFAULT_QUICK_TIME_LIMIT_S: f64 = 2.0;
/// Up to this fleet size every backend runs on every group (the paper's range); beyond it a
/// backend that reached the limit on every instance of a smaller group of the same kind is
/// skipped.
const SKIP_ABOVE_UAVS: usize = 10;
/// Default most runs per instance (full suite; `--quick` makes one).
const DEFAULT_REPEATS: u32 = 5;

/// The per-solve time limit of group `g`, s: its own (the fleet groups'), else `--time-limit`,
/// else the default for its size.
fn limit_for(opts: &Options, g: &Group) -> f64 {
    let uavs = g.uavs;
    if let Some(s) = g.limit_s {
        return s;
    }
    match opts.time_limit_s {
        Some(s) => s,
        None if opts.quick => DEFAULT_QUICK_TIME_LIMIT_S,
        None if uavs >= 15 => DEFAULT_LARGE_TIME_LIMIT_S,
        None => DEFAULT_TIME_LIMIT_S,
    }
}

/// The limits of a run, in words.
fn limits_words(opts: &Options) -> String {
    match opts.time_limit_s {
        Some(s) => format!("{s} s"),
        None if opts.quick => format!("{DEFAULT_QUICK_TIME_LIMIT_S} s"),
        None => format!(
            "{DEFAULT_TIME_LIMIT_S} s up to 10 UAVs, {DEFAULT_LARGE_TIME_LIMIT_S} s at 15 and 20 UAVs \
             (fleet groups: the limit in their id)"
        ),
    }
}

/// Options of `cargo xtask bench`.
#[derive(Debug, Clone, PartialEq)]
struct Options {
    quick: bool,
    out: Option<PathBuf>,
    repeats: Option<u32>,
    time_limit_s: Option<f64>,
    /// Only the groups whose identifiers start with one of these (`--groups n03-motion,n10-t2`).
    groups: Option<Vec<String>>,
    /// Keep the rows of an earlier, stopped run in the CSV and measure only the rest.
    resume: bool,
}

fn parse(args: &[String]) -> Result<Options> {
    let mut o = Options {
        quick: false,
        out: None,
        repeats: None,
        time_limit_s: None,
        groups: None,
        resume: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().with_context(|| format!("{a} needs a value"));
        match a.as_str() {
            "--quick" => o.quick = true,
            "--resume" => o.resume = true,
            "--out" => o.out = Some(PathBuf::from(value()?)),
            "--repeats" => {
                let v = value()?;
                let n: u32 =
                    v.parse().ok().filter(|&n| n >= 1).with_context(|| {
                        format!("--repeats must be a whole number >= 1, got `{v}`")
                    })?;
                o.repeats = Some(n);
            }
            "--time-limit" => {
                let v = value()?;
                let s: f64 = v
                    .parse()
                    .ok()
                    .filter(|s: &f64| s.is_finite() && *s > 0.0 && *s <= 86_400.0)
                    .with_context(|| {
                        format!("--time-limit must be seconds in (0, 86400], got `{v}`")
                    })?;
                o.time_limit_s = Some(s);
            }
            "--groups" | "--group" => {
                o.groups = Some(value()?.split(',').map(|g| g.trim().to_string()).collect());
            }
            other => bail!(
                "unknown option `{other}` (bench takes --quick, --out DIR, --repeats N, \
                 --time-limit S, --groups IDS, --resume)"
            ),
        }
    }
    Ok(o)
}

fn features() -> String {
    if cfg!(feature = "highs") {
        "default+highs".into()
    } else {
        "default".into()
    }
}

/// The command line that reproduces this run.
fn command_line(args: &[String]) -> String {
    let base = if cfg!(feature = "highs") {
        "cargo run -p xtask --release --features highs -- bench"
    } else {
        "cargo xtask bench"
    };
    std::iter::once(base.to_string())
        .chain(args.iter().cloned())
        .collect::<Vec<_>>()
        .join(" ")
}

fn utc_now() -> String {
    Command::new("date")
        .args(["-u", "+%Y-%m-%d %H:%M UTC"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}

/// Writes every instance of the full suite as a snapshot under `benches/snapshots/` (rewriting
/// only files whose content changed) and removes the JSON files of instances no longer in it.
fn write_snapshots(root: &Path, groups: &[Group]) -> Result<PathBuf> {
    let dir = root.join("benches/snapshots");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let wanted: std::collections::HashSet<String> = groups
        .iter()
        .flat_map(|g| g.instances.iter().map(|i| format!("{}.json", i.name)))
        .collect();
    for entry in std::fs::read_dir(&dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        if let Some(name) = name.filter(|n| n.ends_with(".json") && !wanted.contains(n)) {
            std::fs::remove_file(&path).with_context(|| format!("removing stale {name}"))?;
        }
    }
    for g in groups {
        for inst in &g.instances {
            if matches!(inst.source, suite::Source::File(_)) {
                continue;
            }
            let snapshot = Snapshot::from_interval(&inst.interval()?);
            let text = serde_json::to_string_pretty(&snapshot)? + "\n";
            let path = dir.join(format!("{}.json", inst.name));
            if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
                std::fs::write(&path, text)
                    .with_context(|| format!("writing {}", path.display()))?;
            }
        }
    }
    Ok(dir)
}

/// A private copy of this binary for the workers, so that a rebuild of `target/release/xtask`
/// by someone else during the run (with other features) cannot change what is measured.
struct WorkerExe(PathBuf);

impl WorkerExe {
    fn copy() -> Result<Self> {
        let exe = std::env::current_exe().context("locating the xtask binary")?;
        let copy =
            std::env::temp_dir().join(format!("uavflow-bench-worker-{}", std::process::id()));
        std::fs::copy(&exe, &copy)
            .with_context(|| format!("copying {} to {}", exe.display(), copy.display()))?;
        Ok(WorkerExe(copy))
    }
}

impl Drop for WorkerExe {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// Progress on stderr.
struct Progress {
    start: Instant,
    done: usize,
    total: usize,
}

impl Progress {
    fn report(&mut self, group: &str, m: &Measurement) {
        self.done += 1;
        let what = match m.outcome {
            o if o.proved() => format!("{o} {}", report::fmt_time(m.median_s)),
            o if o.at_limit() => format!(
                "limit after {} (gap {})",
                report::fmt_time(m.median_s),
                m.gap().map_or("-".into(), |g| format!("{:.2}%", 100.0 * g))
            ),
            o => format!("{o} {}", m.note.chars().take(80).collect::<String>()),
        };
        eprintln!(
            "[{:>4}/{} {:>9}] {group} {:<10} {:<28} {what}",
            self.done,
            self.total,
            report::fmt_duration(self.start.elapsed().as_secs_f64()),
            m.backend,
            m.instance,
        );
    }
}

/// How many of `g`'s first instances already have a measurement of `backend` (kept by
/// `--resume`; a worker measures a group's instances in order).
fn kept_prefix(g: &Group, backend: &str, results: &Results) -> usize {
    g.instances
        .iter()
        .take_while(|i| {
            results
                .cells
                .contains_key(&(i.name.clone(), backend.to_string()))
        })
        .count()
}

/// Usage of `cargo xtask bench`.
const USAGE: &str = "usage: cargo xtask bench [--quick] [--out DIR] [--repeats N] [--time-limit S] [--groups IDS] [--resume]
       cargo run -p xtask --release --features highs -- bench [...]   (with ratios to HiGHS)

  --quick         3-8 UAVs, one seed per regime (and the shared channel at 5 UAVs), 2 s limit,
                  one run: checks that the compiled backends agree; writes only DIR/quick.csv and DIR/quick.md
  --out DIR       where the CSV and the report go (default target/bench)
  --repeats N     most runs per instance (default 5, 1 with --quick)
  --time-limit S  per-solve limit for every size (default 5 s up to 10 UAVs, 10 s beyond)
  --groups IDS    only the groups whose identifiers start with one of IDS, comma-separated
                  (such as n03-motion,n05-motion,n03-mission or n10-t2shared; --group is the
                  same); the report then goes to DIR/partial.csv and DIR/partial.md only
  --resume        keep the rows that an earlier run with the same options, tree and host left
                  in the CSV (stopped by Ctrl-C or a kill) and measure only the other cells

With UAVFLOW_BENCH_KEEP=1 in the environment, the folder of SCIP's model files (MPS, and the
motion intervals' MINLP as JSON) is kept and its path printed.

A full run also writes docs/benchmarks.md (between its markers), docs/benchmarks.csv and
benches/snapshots/. See docs/benchmarks.md for what is measured and how.";

/// Runs `cargo xtask bench`; `args` are the options after `bench`.
pub fn run(args: &[String]) -> Result<()> {
    if args.iter().any(|a| a == "-h" || a == "--help") {
        // Ignore a closed pipe (`... --help | head`).
        let _ = writeln!(std::io::stdout(), "{USAGE}");
        return Ok(());
    }
    let opts = parse(args)?;
    let root = root();
    // Before the run writes anything into the tree (the suite's snapshots).
    let key = crate::provenance::tree_key(&root);
    let out_dir = opts
        .out
        .clone()
        .unwrap_or_else(|| root.join("target/bench"));
    let repeats = opts
        .repeats
        .unwrap_or(if opts.quick { 1 } else { DEFAULT_REPEATS });
    let mut groups = suite(opts.quick);
    if let Some(wanted) = &opts.groups {
        // The fleet groups are opt-in by name.
        groups.extend(fleet_groups());
        let known: Vec<String> = groups.iter().map(|g| g.id.clone()).collect();
        if let Some(bad) = wanted
            .iter()
            .find(|w| !known.iter().any(|k| k.starts_with(w.as_str())))
        {
            bail!(
                "--groups: no group of the suite has an id starting with `{bad}` (groups: {})",
                known.join(", ")
            );
        }
        groups.retain(|g| wanted.iter().any(|w| g.id.starts_with(w.as_str())));
    }
    let mut backends = Backend::exact();
    if groups.iter().any(|g| g.kind == Kind::Fleet) {
        backends.push(Backend::Decomp);
    }
    let scip = if opts.quick {
        Err("not run in --quick (it checks the compiled backends only)".to_string())
    } else {
        scip::detect()
    };
    let mut names: Vec<String> = backends.iter().map(|b| b.name().to_string()).collect();
    if scip.is_ok() {
        names.push("scip".into());
    }
    let info = RunInfo {
        machine: Machine::detect(&root),
        features: features(),
        command: command_line(args),
        quick: opts.quick,
        limits: limits_words(&opts),
        repeats,
        scip: scip.clone(),
        date: utc_now(),
        wall_s: 0.0,
        interrupted: false,
    };
    let instances: usize = groups.iter().map(|g| g.instances.len()).sum();
    eprintln!(
        "uavflow bench{}: {} groups, {instances} instances, backends {}; one thread per solve (decomp: two), limit {} \
         per solve, up to {repeats} runs; revision {}",
        if opts.quick { " --quick" } else { "" },
        groups.len(),
        names.join(", "),
        info.limits,
        info.machine.revision
    );
    match &scip {
        Ok(v) => eprintln!("SCIP column: {v}"),
        Err(why) => eprintln!("SCIP column skipped: {why}"),
    }
    if !cfg!(feature = "highs") {
        eprintln!(
            "HiGHS is not compiled in: no ratios (cargo run -p xtask --release --features highs -- bench)"
        );
    }
    let partial = opts.quick || opts.groups.is_some();
    if !partial {
        let dir = write_snapshots(&root, &groups)?;
        eprintln!("suite snapshots in {}", dir.display());
    }

    std::fs::create_dir_all(&out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let stem = match (opts.quick, &opts.groups) {
        (true, _) => "quick",
        (false, Some(_)) => "partial",
        (false, None) => "bench",
    };
    let csv_path = out_dir.join(format!("{stem}.csv"));
    let settings = resume::settings(&info, &key);
    let kept = if opts.resume {
        resume::read(&csv_path, &settings)?
    } else {
        resume::Kept::default()
    };
    let selected: std::collections::HashSet<&str> = groups
        .iter()
        .flat_map(|g| g.instances.iter().map(|i| i.name.as_str()))
        .collect();
    let mut csv = std::io::BufWriter::new(
        std::fs::File::create(&csv_path)
            .with_context(|| format!("creating {}", csv_path.display()))?,
    );
    writeln!(csv, "{}", report::CSV_HEADER)?;
    let mut kept_cells: HashMap<(String, String), Measurement> = HashMap::new();
    for (line, m) in kept.rows {
        if selected.contains(m.instance.as_str()) {
            writeln!(csv, "{line}")?;
            kept_cells.insert((m.instance.clone(), m.backend.clone()), m);
        }
    }
    csv.flush()?;
    resume::write_settings(&csv_path, &settings)?;
    if opts.resume {
        eprintln!(
            "--resume: {} measurements kept from {}",
            kept_cells.len(),
            csv_path.display()
        );
    }

    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = Arc::clone(&stop);
        // Children share the terminal's process group, so they get the same SIGINT and end.
        ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
            eprintln!("\ninterrupted: keeping what finished (Ctrl-C again to quit at once)");
        })
        .context("installing the Ctrl-C handler")?;
    }

    let exe = WorkerExe::copy()?;
    let mut results = Results {
        groups: Vec::new(),
        backends: names.clone(),
        cells: kept_cells,
        ..Results::default()
    };
    let mut progress = Progress {
        start: Instant::now(),
        done: 0,
        total: instances * names.len(),
    };
    let scip_dir = match scip {
        Ok(_) => Some(scip::Workdir::new()?),
        Err(_) => None,
    };
    let mut interrupted = false;
    // (backend, kind) -> the group on whose every instance the backend reached the limit.
    let mut hopeless: HashMap<(String, Kind), String> = HashMap::new();
    'groups: for g in &groups {
        let time_limit_s = limit_for(&opts, g);
        let silence = Duration::from_secs_f64(3.0 * time_limit_s + 60.0);
        let inst_names: Vec<String> = g.instances.iter().map(|i| i.name.clone()).collect();
        results.groups.push(g.clone());
        // The kept measurements of this group count as done.
        progress.done += names
            .iter()
            .map(|b| kept_prefix(g, b, &results))
            .sum::<usize>();
        let mut record = |m: &Measurement, results: &mut Results| -> Result<()> {
            let inst = g
                .instances
                .iter()
                .find(|i| i.name == m.instance)
                .context("result for an unknown instance")?;
            writeln!(csv, "{}", report::csv_row(&info, g, inst, m, time_limit_s))?;
            csv.flush()?;
            progress.report(&g.id, m);
            results
                .cells
                .insert((m.instance.clone(), m.backend.clone()), m.clone());
            Ok(())
        };
        // Beyond 10 UAVs, backends that reached the limit everywhere on a smaller group of this
        // kind are skipped, except the command line's default backend, whose limits and gaps the
        // report is for.
        let skip = |name: &str, hopeless: &HashMap<(String, Kind), String>| {
            if g.kind == Kind::Fleet && name != Backend::Dp.name() && name != Backend::Decomp.name()
            {
                return Some("not run on the fleet groups (decomp and dp only)".to_string());
            }
            if g.kind == Kind::Fleet {
                // decomp always stops at its limit: its gaps are what the fleet groups report.
                return None;
            }
            if g.kind != Kind::Fleet && name == Backend::Decomp.name() {
                return Some("run on the fleet groups only".to_string());
            }
            if g.uavs <= SKIP_ABOVE_UAVS || name == Backend::default_backend().name() {
                return None;
            }
            hopeless.get(&(name.to_string(), g.kind)).map(|smaller| {
                format!("skipped: reached the time limit on every instance of {smaller}")
            })
        };
        let mark_hopeless =
            |name: &str, results: &Results, hopeless: &mut HashMap<(String, Kind), String>| {
                let all_limit = g.instances.iter().all(|i| {
                    results
                        .cells
                        .get(&(i.name.clone(), name.to_string()))
                        .is_some_and(|m| m.outcome.at_limit())
                });
                if all_limit {
                    hopeless
                        .entry((name.to_string(), g.kind))
                        .or_insert_with(|| g.id.clone());
                }
            };
        for backend in &backends {
            let done = kept_prefix(g, backend.name(), &results);
            if done == g.instances.len() {
                mark_hopeless(backend.name(), &results, &mut hopeless);
                continue;
            }
            if let Some(note) = skip(backend.name(), &hopeless) {
                for inst in &g.instances[done..] {
                    let m = Measurement::failed(
                        &inst.name,
                        backend.name(),
                        Outcome::Skipped,
                        note.clone(),
                    );
                    record(&m, &mut results)?;
                }
                continue;
            }
            let run = child::run_children(
                &inst_names[done..],
                backend.name(),
                silence,
                &stop,
                |from| {
                    let w = worker::WorkerArgs {
                        backend: backend.name().to_string(),
                        group: g.id.clone(),
                        quick: opts.quick,
                        time_limit_s,
                        repeats,
                        from: done + from,
                    };
                    let mut cmd = Command::new(&exe.0);
                    cmd.arg("bench-worker").args(w.to_args());
                    cmd
                },
                |m| record(m, &mut results),
            )?;
            if let Some(kib) = run.start_rss_kib {
                let e = results
                    .floor_kib
                    .entry(backend.name().to_string())
                    .or_insert(kib);
                *e = (*e).min(kib);
            }
            if run.interrupted {
                interrupted = true;
                break 'groups;
            }
            mark_hopeless(backend.name(), &results, &mut hopeless);
        }
        let done = kept_prefix(g, "scip", &results);
        if done == g.instances.len() && scip_dir.is_some() {
            mark_hopeless("scip", &results, &mut hopeless);
        } else if let Some(note) = skip("scip", &hopeless).filter(|_| scip_dir.is_some()) {
            for inst in &g.instances[done..] {
                let m = Measurement::failed(&inst.name, "scip", Outcome::Skipped, note.clone());
                record(&m, &mut results)?;
            }
        } else if let Some(dir) = &scip_dir {
            let mut files = Vec::new();
            for inst in &g.instances[done..] {
                files.push((inst.name.clone(), dir.write_model(inst)?));
            }
            let run = child::run_children(
                &inst_names[done..],
                "scip",
                silence,
                &stop,
                |from| dir.command(time_limit_s, &files[from..]),
                |m| record(m, &mut results),
            )?;
            if let Some(kib) = run.start_rss_kib {
                results.floor_kib.insert("scip".into(), kib);
            }
            if run.interrupted {
                interrupted = true;
                break 'groups;
            }
            mark_hopeless("scip", &results, &mut hopeless);
        }
    }
    drop(scip_dir);
    csv.flush()?;

    let info = RunInfo {
        wall_s: progress.start.elapsed().as_secs_f64(),
        interrupted,
        ..info
    };
    let disagreements = report::disagreements(&results);
    let section = report::generated(&results, &info, &disagreements, |g| limit_for(&opts, g));
    let md_path = out_dir.join(format!("{stem}.md"));
    std::fs::write(&md_path, report::merge(None, &section))
        .with_context(|| format!("writing {}", md_path.display()))?;
    let mut written = vec![csv_path.clone(), md_path];
    if !partial && !interrupted {
        let doc = root.join("docs/benchmarks.md");
        let existing = std::fs::read_to_string(&doc).ok();
        std::fs::write(&doc, report::merge(existing.as_deref(), &section))
            .with_context(|| format!("writing {}", doc.display()))?;
        let doc_csv = root.join("docs/benchmarks.csv");
        std::fs::copy(&csv_path, &doc_csv)
            .with_context(|| format!("copying to {}", doc_csv.display()))?;
        written.push(doc);
        written.push(doc_csv);
    }
    println!("{}", report::headline(&results));
    println!(
        "wall time {}; wrote {}",
        report::fmt_duration(info.wall_s),
        written
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let errors = report::errors(&results);
    match (disagreements.is_empty(), errors.is_empty()) {
        (true, true) => {}
        (false, _) => bail!(
            "{} disagreement(s) between backends:\n{}{}",
            disagreements.len(),
            disagreements.join("\n"),
            if errors.is_empty() {
                String::new()
            } else {
                format!(
                    "\nand {} backend error(s):\n{}",
                    errors.len(),
                    errors.join("\n")
                )
            }
        ),
        (true, false) => bail!("{} backend error(s):\n{}", errors.len(), errors.join("\n")),
    }
    if interrupted {
        bail!("interrupted; results so far are in {}", csv_path.display());
    }
    println!("all backends agree on all {instances} instances");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_parse_and_reject() {
        let a = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let o = parse(&a(&["--quick", "--repeats", "3", "--time-limit", "2.5"])).unwrap();
        assert!(o.quick);
        assert_eq!(o.repeats, Some(3));
        assert_eq!(o.time_limit_s, Some(2.5));
        assert!(parse(&a(&["--repeats", "0"])).is_err());
        assert!(parse(&a(&["--time-limit", "nan"])).is_err());
        assert!(parse(&a(&["--time-limit"])).is_err());
        assert!(parse(&a(&["--frobnicate"])).is_err());
    }
}
