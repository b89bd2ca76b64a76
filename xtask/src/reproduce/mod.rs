//! `cargo xtask reproduce`: the paper's example intervals with every compiled backend, then the
//! paper's mapping missions and its tracking missions with the default backend, each beside the
//! paper's claim; the protocols (direct, MTE, LEACH, LEACH-C, PEGASIS) beside the optimiser,
//! and their lifetimes with finite batteries (`cargo xtask compare`'s flights); every figure
//! of the two experiments; the named values the documents quote (`quoted.json`), checked
//! against the documents with `--check`.

mod mapping;
mod parts;
pub mod quotes;
mod snapshots;
pub(crate) mod strategies;
pub mod sweep;
mod tracking;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};

/// The parts of the task, in the order they run.
const PARTS: [&str; 5] = ["snapshots", "mapping", "tracking", "strategies", "compare"];

/// Where and how a part runs.
pub struct Ctx<'a> {
    /// The workspace root.
    pub root: &'a Path,
    /// The output folder (`target/reproduce` by default).
    pub out_dir: &'a Path,
    /// Threads for the missions of a sweep.
    pub jobs: usize,
}

/// Runs the task; `args` may hold `--out DIR`, `--only PART` (snapshots, mapping, tracking,
/// strategies or compare; every part by default), `--jobs N` (all cores by default), `--check`,
/// `--refresh` and `--resume` (parts finished by an earlier run of the same tree are taken from
/// `DIR/parts/`).
pub fn run(args: &[String]) -> Result<()> {
    let started = Instant::now();
    let root = crate::provenance::root();
    let mut out_dir = root.join("target/reproduce");
    let mut only: Option<String> = None;
    let mut jobs = sweep::default_jobs();
    let mut check = false;
    let mut refresh = false;
    let mut resume = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => {
                out_dir = PathBuf::from(it.next().context("--out needs a directory")?);
            }
            "--only" => {
                let part = it.next().context("--only needs a part")?;
                if !PARTS.contains(&part.as_str()) {
                    bail!("unknown part `{part}` (one of {})", PARTS.join(", "));
                }
                only = Some(part.clone());
            }
            "--jobs" => jobs = sweep::parse_jobs(it.next())?,
            "--check" => check = true,
            "--refresh" => refresh = true,
            "--resume" => resume = true,
            other => bail!(
                "unknown option `{other}` (only --out DIR, --only PART, --jobs N, --check, \
                 --refresh, --resume)"
            ),
        }
    }
    std::fs::create_dir_all(&out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let ctx = Ctx {
        root: &root,
        out_dir: &out_dir,
        jobs,
    };
    let mut q = quotes::Quotes::default();
    let runs = |part: &str| only.as_deref().is_none_or(|o| o == part);
    let key = crate::provenance::tree_key(&root);
    for part in PARTS.into_iter().filter(|p| runs(p)) {
        if let Some(kept) = parts::kept(&out_dir, part, &key).filter(|_| resume) {
            println!("\n{part}: kept from an earlier run of this tree ({key}), not run again");
            q.extend(kept);
            continue;
        }
        let mut part_q = quotes::Quotes::default();
        match part {
            "snapshots" => snapshots::run(&root, &out_dir, &mut part_q)?,
            "mapping" => mapping::run(&ctx, &mut part_q)?,
            "tracking" => tracking::run(&ctx, &mut part_q)?,
            "strategies" => strategies::run(&ctx, &mut part_q)?,
            _ => crate::compare::part(&ctx, &mut part_q)?,
        }
        parts::keep(&out_dir, part, &key, &part_q)?;
        q.extend(part_q);
    }
    let path = out_dir.join("quoted.json");
    q.write(&path)?;
    println!(
        "\nwrote {} (the values the documents quote)",
        path.display()
    );
    if check || refresh {
        let prefixes: Vec<String> = PARTS
            .iter()
            .filter(|p| runs(p))
            .map(|p| format!("{p}."))
            .collect();
        let prefixes: Vec<&str> = prefixes.iter().map(String::as_str).collect();
        quotes::check(&root, &q, &prefixes, refresh)?;
    }
    println!(
        "reproduce: {:.1} s with {jobs} threads",
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
