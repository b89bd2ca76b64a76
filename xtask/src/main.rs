//! Project tasks, run as `cargo xtask TASK`: `reproduce` solves the paper's example intervals,
//! `compare` flies every strategy with finite batteries until the fleet is out, `bench`
//! measures every compiled backend on the seeded benchmark suite.

mod bench;
mod compare;
#[cfg(feature = "highs")]
mod delivery;
mod provenance;
mod reproduce;

use std::process::ExitCode;

const USAGE: &str =
    "usage: cargo xtask reproduce [--out DIR] [--only snapshots|mapping|tracking|strategies|compare]
                                 [--jobs N] [--check | --refresh] [--resume]
       cargo xtask compare [--out DIR] [--only mapping|tracking] [--jobs N] [--check | --refresh]
       cargo xtask bench [--quick] [--out DIR] [--repeats N] [--time-limit S] [--groups IDS]
                         [--resume]
       cargo run -p xtask --release --features highs -- bench [...]   (with HiGHS ratios)
       cargo run -p xtask --release --features highs -- delivery

tasks:
  reproduce   solve the paper's example snapshots (tests/snapshots/paper) with every compiled
              backend and check that the backends agree, then fly the paper's mapping and
              tracking missions; print each beside the paper's statement and write
              DIR/paper_snapshots.csv, DIR/mapping.csv, DIR/tracking.csv, every figure of the
              two experiments with its CSV in DIR/figures/, compare's table and figures (below)
              and the named values the documents quote in DIR/quoted.json (default DIR:
              target/reproduce); --only runs one of the parts; --jobs N flies the missions on N threads (default: all cores; the
              results do not depend on N); --check fails naming each value quoted in
              docs/reproduction.md, docs/mapping.md, docs/tracking.md, docs/strategies.md or
              README.md that differs from the code beyond 0.5 % or one unit of its last digit;
              --refresh rewrites them; --resume takes every part that an earlier run of the same
              tree finished (after a kill, say) from DIR/parts/ instead of running it again
  compare     fly the paper's survey and tracking mission with finite batteries under every
              strategy until the last UAV is out of energy (LND) or the mission ends; print and
              write DIR/compare.csv, the figures (UAVs alive, cumulative energy, data delivered)
              with their CSVs in DIR/figures/ and DIR/quoted.json (default DIR: target/compare);
              --check fails naming each `compare.*` value quoted in the documents that differs
              from the code, and each figure in docs/figures that differs from the drawn one;
              --refresh rewrites the quotes and copies the figures to docs/figures
  bench       time every compiled backend (and SCIP when python3 imports pyscipopt) on the
              seeded suite, one thread, check that they agree, write docs/benchmarks.md,
              docs/benchmarks.csv and DIR/bench.csv (default DIR: target/bench); --quick runs
              a subset in under a minute, checks agreement and writes only DIR/quick.{csv,md};
              --resume keeps the rows of an earlier, stopped run with the same options and
              tree in DIR and measures only the rest
  delivery    compare the delivery formulations (potentials, single-commodity flow) by
              root relaxation gap and HiGHS solve time on seeded problems";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("reproduce") => reproduce::run(&args[1..]),
        Some("compare") => compare::run(&args[1..]),
        Some("bench") => bench::run(&args[1..]),
        // Hidden: one backend on one group in a process of its own (started by `bench`).
        Some("bench-worker") => bench::run_worker(&args[1..]),
        #[cfg(feature = "highs")]
        Some("delivery") => delivery::run(),
        #[cfg(not(feature = "highs"))]
        Some("delivery") => Err(anyhow::anyhow!(
            "the delivery comparison needs HiGHS: cargo run -p xtask --release --features highs -- delivery"
        )),
        Some("-h" | "--help") | None => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Some(other) => Err(anyhow::anyhow!("unknown task `{other}`\n\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
