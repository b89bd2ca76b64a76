//! The `dp` backend on the bench's shared-channel instances at one fleet size: status, energy,
//! bound, time and work (search nodes plus DP entries) per instance.
//!
//! `cargo run -p uavflow-solvers --release --example dp_shared -- [UAVS] [--limit S] [--choice]`
//! (default 10 UAVs, limit 5 s; `--choice`: the optimiser also picks the sensors); one thread;
//! every plan is re-checked by the model's evaluator.

use uavflow_solvers::dp::Dp;
use uavflow_solvers::{SolveOptions, Solver};
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

fn main() {
    let mut uavs = 10;
    let mut limit = 5.0;
    let mut sensor_choice = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let parsed = if a == "--choice" {
            sensor_choice = true;
            Some(())
        } else if a == "--limit" {
            args.next()
                .and_then(|v| v.parse::<f64>().ok())
                .filter(|s| *s > 0.0 && s.is_finite())
                .map(|s| limit = s)
        } else {
            a.parse::<usize>()
                .ok()
                .filter(|n| (1..=32).contains(n))
                .map(|n| uavs = n)
        };
        if parsed.is_none() {
            eprintln!(
                "usage: dp_shared [UAVS in 1..=32] [--limit SECONDS > 0] [--choice], got `{a}`"
            );
            std::process::exit(2);
        }
    }
    let options = match SolveOptions::default().with_time_limit_s(limit) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    println!("| instance | status | energy (J) | bound (J) | time | nodes and DP entries |");
    println!("|---|---|---|---|---|---|");
    // Sensor choice has one data type.
    let most_types = if sensor_choice { 1 } else { 3 };
    for types in 1..=most_types {
        for binding_batteries in [false, true] {
            for seed in [1, 2] {
                let family = Family {
                    uavs,
                    types,
                    sensor_choice,
                    bandwidth: BandwidthRegime::Shared,
                    binding_batteries,
                };
                let name = format!(
                    "n{uavs:02}-{}shared-{}-s{seed}",
                    if sensor_choice {
                        "choice".to_string()
                    } else {
                        format!("t{types}")
                    },
                    if binding_batteries { "lowbat" } else { "nobat" }
                );
                let problem = seeded_problem(family, seed);
                match Dp::default().solve(&problem, &options) {
                    Ok(s) => println!(
                        "| {name} | {:?} | {} | {} | {:.2} ms | {} |",
                        s.status(),
                        s.energy_j().map_or("-".into(), |e| format!("{e:.6}")),
                        s.bound_j().map_or("-".into(), |b| format!("{b:.6}")),
                        1e3 * s.stats().seconds,
                        s.stats().nodes
                    ),
                    Err(e) => println!("| {name} | error: {e} | - | - | - | - |"),
                }
            }
        }
    }
}
