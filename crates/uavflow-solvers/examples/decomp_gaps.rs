//! Gaps of the `decomp` backend on seeded families: energy, proven bound, gap, time and the
//! nearest-base direct plan's energy per instance.
//! `cargo run -p uavflow-solvers --release --example decomp_gaps -- [LIMIT_S] [SIZES...]`;
//! with `CLUSTERED=1` the clustered family (n / 25 bases, at least 2); with
//! `WRITE=FILE` only writes the 200-UAV snapshot of `tests/snapshots/valid/fleet200.json`
//! (`clustered_problem`: 200 UAVs, 8 bases, 2 types, loose bandwidth, free batteries, seed 1).

use uavflow_model::{baseline_plan, evaluate};
use uavflow_solvers::decomp::Decomp;
use uavflow_solvers::SolveOptions;
use uavflow_testkit::{clustered_problem, seeded_problem, BandwidthRegime, ClusterFamily, Family};

fn main() {
    if let Ok(file) = std::env::var("WRITE") {
        let f = ClusterFamily {
            uavs: 200,
            bases: 8,
            types: 2,
            tight_bandwidth: false,
            binding_batteries: false,
        };
        let json = uavflow_model::Snapshot::from_problem(&clustered_problem(f, 1)).to_json();
        std::fs::write(file, json + "\n").unwrap();
        return;
    }
    let clustered = std::env::var("CLUSTERED").is_ok();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let limit: f64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(1.0);
    let sizes: Vec<usize> = args.iter().skip(1).filter_map(|a| a.parse().ok()).collect();
    let sizes = if sizes.is_empty() {
        vec![50, 100, 200]
    } else {
        sizes
    };
    let options = SolveOptions::default().with_time_limit_s(limit).unwrap();
    let leaf: usize = std::env::var("LEAF")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(4);
    let solver = Decomp {
        leaf_size: leaf,
        ..Decomp::default()
    };
    let mut gaps = Vec::new();
    for &n in &sizes {
        for types in 1..=3 {
            for bandwidth in [BandwidthRegime::Loose, BandwidthRegime::Tight] {
                for bat in [false, true] {
                    for seed in 1..=2 {
                        let f = Family {
                            uavs: n,
                            types,
                            sensor_choice: false,
                            bandwidth,
                            binding_batteries: bat,
                        };
                        let p = if clustered {
                            clustered_problem(
                                ClusterFamily {
                                    uavs: n,
                                    bases: (n / 25).max(2),
                                    types,
                                    tight_bandwidth: bandwidth == BandwidthRegime::Tight,
                                    binding_batteries: bat,
                                },
                                seed,
                            )
                        } else {
                            seeded_problem(f, seed)
                        };
                        let direct = evaluate(&p, &baseline_plan(&p));
                        let (s, st) = solver.solve_with_stats(&p, &options).unwrap();
                        let (e, b) = (
                            s.objective_j().unwrap_or(f64::NAN),
                            s.bound_j().unwrap_or(0.0),
                        );
                        let gap = (e - b) / e * 100.0;
                        gaps.push(gap);
                        println!(
                            "n{n} t{types} {bandwidth:?} bat={bat} s{seed}: {} E {e:.5} B {b:.5} gap {gap:.2}% direct {:.5}{} {:.3}s parts {} merges {} levels {} weak {} stopped {}",
                            s.status().as_str(),
                            direct.objective_j,
                            if direct.is_feasible() { "" } else { "(inf)" },
                            s.stats().seconds,
                            st.parts, st.merges, st.levels, st.weak_parts, st.stopped
                        );
                    }
                }
            }
        }
    }
    gaps.sort_by(f64::total_cmp);
    println!(
        "median gap {:.2}% worst {:.2}%",
        gaps[gaps.len() / 2],
        gaps[gaps.len() - 1]
    );
}
