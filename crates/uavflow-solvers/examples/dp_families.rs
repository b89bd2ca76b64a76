//! The `dp` backend over every seeded family of `uavflow-testkit` (fixed sensors with 1-3
//! types and sensor choice; loose, binding and tight bandwidth; free and low batteries), two
//! seeds each: median and worst time per fleet size, and the instances a limit stopped.
//!
//! `cargo run -p uavflow-solvers --release --example dp_families -- [SIZES...] [--limit S]`
//! (default sizes 3 5 8 10, limit 10 s). Wider than the bench suite, which at 8 and 10 UAVs keeps
//! two regimes; one thread; every plan is re-checked by the model's evaluator.

use uavflow_solvers::dp::Dp;
use uavflow_solvers::{SolveOptions, Solver, Status};
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

fn main() {
    let mut sizes = Vec::new();
    let mut limit = 10.0;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--limit" {
            let v = args.next().unwrap_or_default();
            limit = match v.parse::<f64>() {
                Ok(s) if s > 0.0 && s.is_finite() => s,
                _ => {
                    eprintln!("--limit takes seconds > 0, got `{v}`");
                    std::process::exit(2);
                }
            };
        } else {
            match a.parse::<usize>() {
                Ok(n) if (1..=32).contains(&n) => sizes.push(n),
                _ => {
                    eprintln!("a fleet size is a whole number in 1..=32, got `{a}`");
                    std::process::exit(2);
                }
            }
        }
    }
    if sizes.is_empty() {
        sizes = vec![3, 5, 8, 10];
    }
    let options = match SolveOptions::default().with_time_limit_s(limit) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    println!("| UAVs | instances | dp median | dp worst | over 200 ms | stopped by the limit |");
    println!("|---|---|---|---|---|---|");
    for &n in &sizes {
        let mut times: Vec<(f64, String)> = Vec::new();
        let mut stopped = Vec::new();
        for kind in [Some(1), Some(2), Some(3), None] {
            for bandwidth in [
                BandwidthRegime::Loose,
                BandwidthRegime::Binding,
                BandwidthRegime::Tight,
            ] {
                for binding_batteries in [false, true] {
                    // Sensor choice has one type; its bandwidth regimes are the same.
                    let family = Family {
                        uavs: n,
                        types: kind.unwrap_or(1),
                        sensor_choice: kind.is_none(),
                        bandwidth,
                        binding_batteries,
                    };
                    for seed in [1, 2] {
                        let name = format!(
                            "n{n:02}-{}-{bandwidth:?}-{}-s{seed}",
                            kind.map_or("choice".to_string(), |m| format!("t{m}")),
                            if binding_batteries { "lowbat" } else { "nobat" }
                        );
                        let problem = seeded_problem(family, seed);
                        match Dp::default().solve(&problem, &options) {
                            Ok(s) => {
                                let t = s.stats().seconds;
                                if !matches!(s.status(), Status::Optimal | Status::Infeasible) {
                                    let gap = match (s.energy_j(), s.bound_j()) {
                                        (Some(e), Some(b)) if e > 0.0 => {
                                            format!("gap {:.1} %", 100.0 * (e - b) / e)
                                        }
                                        _ => "no plan".into(),
                                    };
                                    stopped.push(format!("{name} ({gap})"));
                                }
                                times.push((t, name));
                            }
                            Err(e) => stopped.push(format!("{name}: {e}")),
                        }
                    }
                }
            }
        }
        times.sort_by(|a, b| a.0.total_cmp(&b.0));
        let ms = |t: f64| format!("{:.2} ms", 1e3 * t);
        let median = times.get(times.len() / 2).map_or(0.0, |t| t.0);
        let worst = times.last().map_or(0.0, |t| t.0);
        let slow: Vec<String> = times
            .iter()
            .rev()
            .filter(|t| t.0 > 0.2)
            .map(|(t, name)| format!("{name} {:.2} s", t))
            .collect();
        println!(
            "| {n} | {} | {} | {} | {} | {} |",
            times.len(),
            ms(median),
            ms(worst),
            if slow.is_empty() {
                "none".to_string()
            } else {
                slow.join("; ")
            },
            if stopped.is_empty() {
                "none".to_string()
            } else {
                stopped.join("; ")
            }
        );
    }
}
