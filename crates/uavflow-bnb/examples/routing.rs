//! Synthetic energy-routing MILP (single-path data gathering to a sink with link activation,
//! big-M flow rows and aggregators that need two incoming links); prints the outcome and time.
//!
//! Run with `cargo run --release --example routing -- [sensors] [seed]`.

use std::time::Instant;

use uavflow_bnb::{
    solve, BranchingRule, NodeSelection, ProblemBuilder, PseudoCostInit, Settings, VarId,
};

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(10);
    let seed: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut rnd = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    // Sensors 0..n at random positions in a 100 m square; the sink is node n at the centre.
    let mut pos: Vec<(f64, f64)> = (0..n).map(|_| (100.0 * rnd(), 100.0 * rnd())).collect();
    pos.push((50.0, 50.0));
    let data: Vec<f64> = (0..n).map(|_| 1e5 + 9e5 * rnd()).collect();
    let total: f64 = data.iter().sum();
    let mut b = ProblemBuilder::new();
    let mut links: Vec<(usize, usize, VarId, VarId)> = Vec::new();
    for i in 0..n {
        for j in 0..=n {
            let d = ((pos[i].0 - pos[j].0).powi(2) + (pos[i].1 - pos[j].1).powi(2)).sqrt();
            if i != j && d < 45.0 {
                let l = b.add_binary(format!("l{i}_{j}"));
                let f = b.add_continuous(format!("f{i}_{j}"), 0.0, total);
                // energy per bit: electronics 5e-8 J/bit + amplifier 1e-11 J/bit/m^2
                b.set_objective_coefficient(f, 5e-8 + 1e-11 * d * d);
                b.set_objective_coefficient(l, 1e-2);
                b.add_le(format!("bigM{i}_{j}"), [(f, 1.0), (l, -total)], 0.0);
                links.push((i, j, l, f));
            }
        }
    }
    for (i, &demand) in data.iter().enumerate() {
        let out: Vec<_> = links.iter().filter(|t| t.0 == i).collect();
        let inc: Vec<_> = links.iter().filter(|t| t.1 == i).collect();
        b.add_le(
            format!("single_path{i}"),
            out.iter().map(|t| (t.2, 1.0)),
            1.0,
        );
        let terms = out
            .iter()
            .map(|t| (t.3, 1.0))
            .chain(inc.iter().map(|t| (t.3, -1.0)));
        b.add_eq(format!("conserve{i}"), terms, demand);
        // aggregator: saves 0.05 J but needs two incoming links
        let a = b.add_binary(format!("agg{i}"));
        b.set_objective_coefficient(a, -0.05);
        b.add_le(
            format!("agg_in{i}"),
            std::iter::once((a, 2.0)).chain(inc.iter().map(|t| (t.2, -1.0))),
            0.0,
        );
    }
    let p = b.build().expect("valid model");
    println!(
        "sensors {n}, variables {}, rows {}",
        p.num_vars(),
        p.num_rows()
    );
    let t = Instant::now();
    // BNB_RULE selects a settings variant: default | mostfrac | bestbound | pcfrac
    let settings = match std::env::var("BNB_RULE").as_deref() {
        Ok("mostfrac") => Settings {
            branching: BranchingRule::MostFractional,
            ..Settings::default()
        },
        Ok("bestbound") => Settings {
            node_selection: NodeSelection::BestBound,
            ..Settings::default()
        },
        Ok("pcfrac") => Settings {
            branching: BranchingRule::PseudoCost {
                reliability: 4,
                init: PseudoCostInit::MostFractional,
            },
            ..Settings::default()
        },
        _ => Settings::default(),
    };
    let settings = match std::env::var("BNB_PERIOD")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        Some(period) => Settings {
            node_selection: NodeSelection::BestBoundWithDives { period },
            ..settings
        },
        None => settings,
    };
    let out = solve(&p, &settings, &[]).expect("solve");
    println!(
        "status {:?}  objective {:?}  bound {:.9e}  nodes {}  relaxations {}  unresolved {}  time {:.3?}",
        out.status,
        out.objective,
        out.bound,
        out.nodes,
        out.relaxations,
        out.unresolved_nodes,
        t.elapsed()
    );
}
