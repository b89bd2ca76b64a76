//! `cargo xtask reproduce`: the paper's example intervals with every compiled backend, then the
//! paper's mapping missions and its tracking missions with the default backend, each beside the
//! paper's claim.

mod mapping;
mod snapshots;
mod tracking;

use std::path::PathBuf;

use anyhow::{bail, Context, Result};

/// The parts of the task, in the order they run.
const PARTS: [&str; 3] = ["snapshots", "mapping", "tracking"];

/// Runs the task; `args` may hold `--out DIR` and `--only PART` (snapshots, mapping or
/// tracking; every part by default).
pub fn run(args: &[String]) -> Result<()> {
    let root = crate::provenance::root();
    let mut out_dir = root.join("target/reproduce");
    let mut only: Option<String> = None;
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
            other => bail!("unknown option `{other}` (only --out DIR, --only PART)"),
        }
    }
    let runs = |part: &str| only.as_deref().is_none_or(|o| o == part);
    if runs("snapshots") {
        snapshots::run(&root, &out_dir)?;
    }
    if runs("mapping") {
        mapping::run(&root, &out_dir)?;
    }
    if runs("tracking") {
        tracking::run(&root, &out_dir)?;
    }
    Ok(())
}
