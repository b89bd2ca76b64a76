//! The `dp` backend on the bench suite's coupled groups at 15 and 20 UAVs (1-3 types; tight
//! bandwidth with free batteries, loose bandwidth with low batteries; seed 1): status, time,
//! gap and work per instance.
//!
//! `cargo run -p uavflow-solvers --release --example dp_coupled -- [SIZES...] [--types M]
//! [--limit S] [--only NAME]` (default sizes 15 20, types 1-3, limit 10 s); one thread; every plan is
//! re-checked by the model's evaluator.

use uavflow_solvers::dp::Dp;
use uavflow_solvers::{SolveOptions, Solver};
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

fn main() {
    let mut sizes = Vec::new();
    let mut types = vec![1, 2, 3];
    let mut limit = 10.0;
    let mut only: Option<String> = None;
    let mut args = std::env::args().skip(1);
    let number = |what: &str, v: Option<String>| -> f64 {
        let v = v.unwrap_or_default();
        match v.parse::<f64>() {
            Ok(s) if s > 0.0 && s.is_finite() => s,
            _ => {
                eprintln!("{what} takes a positive number, got `{v}`");
                std::process::exit(2);
            }
        }
    };
    while let Some(a) = args.next() {
        match a.as_str() {
            "--limit" => limit = number("--limit", args.next()),
            "--only" => only = args.next(),
            "--types" => types = vec![number("--types", args.next()) as usize],
            _ => match a.parse::<usize>() {
                Ok(n) if (1..=32).contains(&n) => sizes.push(n),
                _ => {
                    eprintln!("a fleet size is a whole number in 1..=32, got `{a}`");
                    std::process::exit(2);
                }
            },
        }
    }
    if sizes.is_empty() {
        sizes = vec![15, 20];
    }
    let options = match SolveOptions::default().with_time_limit_s(limit) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    println!("| instance | status | time | gap | work |");
    println!("|---|---|---|---|---|");
    for &n in &sizes {
        for &m in &types {
            for (bandwidth, binding_batteries) in [
                (BandwidthRegime::Tight, false),
                (BandwidthRegime::Loose, true),
            ] {
                let family = Family {
                    uavs: n,
                    types: m,
                    sensor_choice: false,
                    bandwidth,
                    binding_batteries,
                };
                let name = format!(
                    "n{n:02}-t{m}-{bandwidth:?}-{}-s1",
                    if binding_batteries { "lowbat" } else { "nobat" }
                );
                if only.as_ref().is_some_and(|o| !name.contains(o.as_str())) {
                    continue;
                }
                let problem = seeded_problem(family, 1);
                match Dp::default().solve(&problem, &options) {
                    Ok(s) => {
                        let gap = match (s.energy_j(), s.bound_j()) {
                            (Some(e), Some(b)) if e > 0.0 => {
                                format!("{:.2} %", 100.0 * (e - b) / e)
                            }
                            _ => "-".into(),
                        };
                        println!(
                            "| {name} | {} | {:.3} s | {gap} | {} |",
                            s.status(),
                            s.stats().seconds,
                            s.stats().nodes
                        );
                    }
                    Err(e) => println!("| {name} | error: {e} | | | |"),
                }
            }
        }
    }
}
