//! `delivery`: which formulation of "no cycles" gives the tighter relaxation and faster solves.

use std::time::Instant;

use anyhow::{bail, Result};
use uavflow_formulation::{build, Delivery, FormulationOptions};
use uavflow_solvers::highs::{solve_relaxation, Highs, HighsSettings};
use uavflow_solvers::{SolveOptions, Solver, Status};
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

use uavflow_sim::median;

/// Seeds per family.
const SEEDS: u64 = 6;

/// Runs the comparison and prints a Markdown table.
pub fn run() -> Result<()> {
    let kinds = [Delivery::Potentials, Delivery::SingleCommodityFlow];
    println!("| UAVs | types | bandwidth | formulation | mean root gap | median HiGHS time (ms) | median nodes |");
    println!("|---|---|---|---|---|---|---|");
    for (n, m) in [(4, 1), (6, 1), (8, 1), (4, 2), (6, 2), (5, 3)] {
        for bandwidth in [BandwidthRegime::Loose, BandwidthRegime::Binding] {
            let family = Family {
                uavs: n,
                types: m,
                sensor_choice: false,
                bandwidth,
                binding_batteries: false,
            };
            let mut rows = Vec::new();
            let mut optimum = vec![f64::NAN; SEEDS as usize];
            for (k, &delivery) in kinds.iter().enumerate() {
                let (mut gaps, mut times, mut nodes) = (Vec::new(), Vec::new(), Vec::new());
                for seed in 0..SEEDS {
                    let problem = seeded_problem(family, seed);
                    let formulation = FormulationOptions { delivery };
                    let root = solve_relaxation(&build(&problem, &formulation).milp);
                    let solver = Highs {
                        settings: HighsSettings { formulation },
                    };
                    let start = Instant::now();
                    let s = solver.solve(&problem, &SolveOptions::default())?;
                    times.push(start.elapsed().as_secs_f64() * 1e3);
                    nodes.push(s.stats().nodes as f64);
                    if s.status() != Status::Optimal {
                        continue;
                    }
                    let e = s.energy_j().unwrap_or(f64::NAN);
                    if k == 0 {
                        optimum[seed as usize] = e;
                    } else if (e - optimum[seed as usize]).abs() > 1e-6 * e {
                        bail!(
                            "formulations disagree on {family:?} seed {seed}: {e} vs {}",
                            optimum[seed as usize]
                        );
                    }
                    if let Some(lp) = root {
                        gaps.push(100.0 * (e - lp) / e);
                    }
                }
                let mean_gap = gaps.iter().sum::<f64>() / gaps.len().max(1) as f64;
                rows.push(format!(
                    "| {n} | {m} | {bandwidth:?} | {delivery:?} | {mean_gap:.2}% | {:.1} | {:.0} |",
                    median(&times),
                    median(&nodes)
                ));
            }
            for r in rows {
                println!("{r}");
            }
        }
    }
    Ok(())
}
