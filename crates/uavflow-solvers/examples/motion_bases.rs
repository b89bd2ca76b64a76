//! The motion search with one base against the same intervals with two more bases: seeded
//! tracking intervals (`uavflow_testkit::seeded_motion_problem`, 3, 5 and 6 UAVs, B = 7 and
//! 20 kbit/s, seeds 1-3), each solved with its base at (0, 0) and again with two bases added
//! within 250 m of the target; status, time and objective of both.
//!
//! `cargo run -p uavflow-solvers --release --example motion_bases`

use std::time::Instant;

use uavflow_model::InfoBase;
use uavflow_solvers::dp::Dp;
use uavflow_solvers::{motion, SolveOptions};
use uavflow_testkit::{motion_with_bases, seeded_motion_problem, MotionFamily, SplitMix64};

fn main() {
    let options = SolveOptions::default()
        .with_time_limit_s(30.0)
        .expect("a valid limit");
    println!("UAVs  B (bit/s)  seed  | one base: status, s, J | three bases: status, s, J");
    for n in [3usize, 5, 6] {
        for bandwidth_bps in [7000.0, 20000.0] {
            for seed in 1..4u64 {
                let family = MotionFamily {
                    uavs: n,
                    bandwidth_bps,
                    information: InfoBase::Ln,
                };
                let one = seeded_motion_problem(family, seed);
                let mut rng = SplitMix64::new(seed);
                let t = one.target().position;
                let mut bases = vec![[0.0, 0.0]];
                for _ in 0..2 {
                    bases.push([
                        t[0] + rng.uniform(-250.0, 250.0),
                        t[1] + rng.uniform(-250.0, 250.0),
                    ]);
                }
                let three = motion_with_bases(&one, bases);
                let mut cells = Vec::new();
                for p in [&one, &three] {
                    let start = Instant::now();
                    let answer = motion::solve(&Dp::default(), p, &options).expect("solved");
                    let s = answer.solution();
                    cells.push(format!(
                        "{} {:.4} {}",
                        s.status(),
                        start.elapsed().as_secs_f64(),
                        s.objective_j().map_or("-".into(), |e| format!("{e:.6e}"))
                    ));
                }
                println!(
                    "{n:>4}  {bandwidth_bps:>9}  {seed:>4}  | {} | {}",
                    cells[0], cells[1]
                );
            }
        }
    }
}
