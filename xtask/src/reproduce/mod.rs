//! `cargo xtask reproduce`: the paper's example intervals with every compiled backend, then the
//! paper's mapping missions with the default backend, each beside the paper's claim.

mod mapping;
mod snapshots;

use std::path::PathBuf;

use anyhow::{bail, Context, Result};

/// Runs the task; `args` may hold `--out DIR`.
pub fn run(args: &[String]) -> Result<()> {
    let root = crate::provenance::root();
    let mut out_dir = root.join("target/reproduce");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => {
                out_dir = PathBuf::from(it.next().context("--out needs a directory")?);
            }
            other => bail!("unknown option `{other}` (only --out DIR)"),
        }
    }
    snapshots::run(&root, &out_dir)?;
    mapping::run(&root, &out_dir)
}
