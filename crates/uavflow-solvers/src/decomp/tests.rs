//! Tests of the `decomp` backend: the least stream size and a relaxation by hand, a cross-part
//! relay by hand, and seeded fleets against `dp`'s proven optimum and the direct plan.

use uavflow_model::{baseline_plan, evaluate, DataType, Node, Problem, Radio, Sensing, Uav};
use uavflow_testkit::{seeded_problem, with_weights, BandwidthRegime, Family};

use super::*;
use crate::dp;

/// A fleet on the x axis at `xs` (m, y = 0), base at the origin, one data type (`gamma`,
/// 1 packet per interval) sensed by `sensors`, the paper's radio.
fn on_a_line(xs: &[f64], sensors: &[usize], gamma: f64) -> Problem {
    let at: Vec<[f64; 2]> = xs.iter().map(|&x| [x, 0.0]).collect();
    one_type(&at, sensors, gamma)
}

/// A fleet at `at` (m), base at the origin, one data type (`gamma`, 1 packet per interval)
/// sensed by `sensors`, the paper's radio.
fn one_type(at: &[[f64; 2]], sensors: &[usize], gamma: f64) -> Problem {
    let uavs = at.iter().map(|&q| Uav::new(q, None)).collect();
    let s = (0..at.len())
        .map(|i| {
            if sensors.contains(&i) {
                vec![0]
            } else {
                vec![]
            }
        })
        .collect();
    Problem::new(
        uavs,
        [0.0, 0.0],
        vec![DataType {
            gamma,
            sensing_rate: 1.0,
        }],
        Sensing::Fixed(s),
        Radio::PAPER_TRACKING,
    )
    .unwrap()
}

/// `dp`'s answer on `p` within 60 s (the reference optimum of these tests).
fn proven(p: &Problem) -> Solution {
    Dp::default()
        .solve(p, &SolveOptions::default().with_time_limit_s(60.0).unwrap())
        .unwrap()
}

/// gamma = 0.3, o = 5, three sensors: g(1) = 5, g(2) = 0.3 (5 + 5) = 3, g(3) = min(0.3 (5 + 3),
/// 0.3 (5 + 3)) = 2.4, so f = 2.4; with gamma = 0.6 >= 1/2, f = o = 5.
#[test]
fn least_stream_by_hand() {
    for (gamma, f) in [(0.3, 2.4), (0.6, 5.0)] {
        let uavs = (0..3)
            .map(|i| Uav::new([100.0 * (i + 1) as f64, 0.0], None))
            .collect();
        let p = Problem::new(
            uavs,
            [0.0, 0.0],
            vec![DataType {
                gamma,
                sensing_rate: 5.0,
            }],
            Sensing::Fixed(vec![vec![0]; 3]),
            Radio::PAPER_TRACKING,
        )
        .unwrap();
        let least = relax::least_stream(&p);
        assert!((least[0] - f).abs() < 1e-12, "{least:?} against {f}");
    }
}

/// Four UAVs at x = 100, 200, 300, 400 m, only the last one senses (gamma = 1, 1 packet of
/// 1024 bit). Per bit: a 100 m hop costs 45 + 0.1 * 100^2 = 1045 nJ to send and 135 nJ to
/// receive, so the chain 3 -> 2 -> 1 -> 0 -> base costs 4 * 1045 + 3 * 135 = 4585 nJ, the
/// cheapest (3 -> 1 -> base: 4045 + 135 + 4045 = 8225; 3 -> 2 -> 1 -> base: 6405; direct
/// 16045), plus 50 nJ sensing: 4635 nJ/bit * 1024 bit = 4.74624 mJ. The leaves {0, 1} and
/// {2, 3} cut the chain at 2 -> 1. Prices (gamma = 1, non-sensors: receiving plus the cheapest
/// walk on): UAV 0 pays 135 + 1045 = 1180 nJ/bit, UAV 1 135 + (1045 + 1180) = 2360 (its base
/// 4045 is dearer). The relaxation of {2, 3}: UAV 2's sink is UAV 1 at 1045 + 2360 = 3405
/// nJ/bit (its base 9045), UAV 3's UAV 1 at 4045 + 2360 = 6405; its optimum 3 -> 2 -> sink
/// costs 1045 + 135 + 3405 = 4585 nJ/bit plus 50 sensing: the whole optimum, 4.74624 mJ. The
/// part {0, 1} senses nothing: bound 0.
#[test]
fn cross_part_relay_by_hand() {
    let p = on_a_line(&[100.0, 200.0, 300.0, 400.0], &[3], 1.0);
    let least = relax::least_stream(&p);
    let prices = prices::prices(&p, &[0, 0, 1, 1], &least);
    let r = relax::relaxation(&p, &[2, 3], &least, &prices, 32).unwrap();
    let s = Dp::default()
        .solve(&r.problem, &SolveOptions::default())
        .unwrap();
    assert_eq!(s.status(), Status::Optimal);
    let far = relax::part_bound(&r, s.bound_j().unwrap());
    let optimum = 4635e-9 * 1024.0;
    // Slacks of 1e-9 (the prices, the encoded sink distance, the bound) lower it by a few 1e-9.
    assert!(
        far <= optimum && far >= optimum * (1.0 - 1e-8),
        "{far} against {optimum}"
    );
    assert_eq!(relax::weak_bound(&p, &[0, 1], &least), 0.0);

    let options = SolveOptions::default().with_time_limit_s(5.0).unwrap();
    let solver = Decomp {
        leaf_size: 2,
        threads: 2,
    };
    let (s, stats) = solver.solve_with_stats(&p, &options).unwrap();
    assert_eq!(stats.parts, 2);
    assert_eq!(
        s.status(),
        Status::Optimal,
        "the whole fleet is one merged part"
    );
    let e = s.energy_j().unwrap();
    assert!((e - optimum).abs() <= 1e-12, "{e} against {optimum}");
    let plan = s.plan().unwrap().plan();
    let routing = plan.routing(4, 1);
    assert_eq!(routing.get(3, 0), Some(Node::Uav(2)));
    assert_eq!(routing.get(2, 0), Some(Node::Uav(1)));
    assert_eq!(routing.get(1, 0), Some(Node::Uav(0)));
    assert_eq!(routing.get(0, 0), Some(Node::Base(0)));
    assert!(evaluate(&p, plan).is_feasible());
}

/// The same line with only the leaves solved (the merged part is past the work cap): the
/// answer is the parts' optima, 2 -> base and 3 -> 2 (1045 + 135 + 9045 + 50 = 10275 nJ/bit),
/// with the leaves' bound the optimum 4.74624 mJ (the prices carry the whole walk on).
#[test]
fn leaves_only_give_the_parts_plans_and_bound() {
    let p = on_a_line(&[100.0, 200.0, 300.0, 400.0], &[3], 1.0);
    let tree = Tree::build(&p, |_| 0, 2);
    let least = relax::least_stream(&p);
    let mut upper = vec![None; tree.parts.len()];
    let mut lower = vec![0.0; tree.parts.len()];
    for leaf in tree.leaves() {
        let uavs = &tree.parts[leaf].uavs;
        upper[leaf] = direct_part_plan(&p, uavs);
        lower[leaf] = relax::weak_bound(&p, uavs, &least);
        let o = SolveOptions::default().with_time_limit_s(5.0).unwrap();
        for job in [Job::Upper(leaf), Job::Lower(leaf)] {
            let prices = prices::prices(&p, &tree.leaf_of(p.n()), &least);
            let relax_in = RelaxIn {
                least: &least,
                prices: &prices,
            };
            match run_job(&p, &tree, &relax_in, job, Duration::from_secs(5), &o) {
                Found::Upper(q, Some(plan), _, _)
                    if upper[q].as_ref().is_none_or(|u| plan.0 < u.0) =>
                {
                    upper[q] = Some(plan)
                }
                Found::Lower(q, Some(b), _) => lower[q] = lower[q].max(b),
                _ => {}
            }
        }
    }
    let (plan, bound) = combine(&tree, tree.root, &upper, &lower);
    let (e, links) = plan.unwrap();
    assert!((e - 10275e-9 * 1024.0).abs() <= 1e-12, "{e}");
    assert!(links.contains(&(3, 0, Node::Uav(2))) && links.contains(&(2, 0, Node::Base(0))));
    let b = bound.unwrap();
    let optimum = 4635e-9 * 1024.0;
    // Proved to within the default relative gap 1e-7, which the bound gives away.
    assert!(b <= optimum && b >= optimum * (1.0 - 2e-7), "{b}");
}

/// The line with sensors 1 and 3 and gamma = 0.75 (f = o = 1 packet), nJ/bit. Optimum:
/// 3 -> 2 -> 1 -> 0 -> base, UAV 1 aggregating two packets into 1.5: 1045 + (135 + 1045) +
/// (2 * 135 + 2 * 10 + 1.5 * 1045) + 1.5 (135 + 1045) + 2 * 50 sensing = 5817.5. Walks and
/// prices, leaves {0, 1} and {2, 3}: UAV 0 (non-sensor) sends on at 1045 (its base) and is
/// paid min(135 + 1045, 145 + 0.75 * 1045, 155 + 0.5 * 1045) = 677.5; UAV 1 (sensor) sends on
/// at 1045 + (145 + 0.75 * 1045) = 1973.75 and is paid 145 + min(0.75 * 1973.75, 10 + 0.5 *
/// 1973.75) = 1141.875; UAV 2 sends on at 1045 + 1141.875 = 2186.875 and is paid 155 + 0.5 *
/// 2186.875 = 1248.4375. Relaxation of {2, 3}: sinks 2186.875 (UAV 2, via UAV 1) and 5186.875
/// (UAV 3, 4045 + 1141.875); a virtual sensor at UAV 2 earns 1248.4375 by attaching, exactly
/// what the aggregation costs there, so 3 -> 2 -> sink with the virtual sensor at its sink is
/// optimal: 1045 + 135 + 2186.875 + 50 = 3416.875. Relaxation of {0, 1}: 1 -> 0 -> base, the
/// virtual sensor at 0 likewise: 1045 + 135 + 1045 + 50 = 2275. The bound: 5691.875.
#[test]
fn priced_hand_over_by_hand() {
    let p = on_a_line(&[100.0, 200.0, 300.0, 400.0], &[1, 3], 0.75);
    let whole = Dp::default().solve(&p, &SolveOptions::default()).unwrap();
    assert_eq!(whole.status(), Status::Optimal);
    let optimum = 5817.5e-9 * 1024.0;
    let e = whole.objective_j().unwrap();
    assert!((e - optimum).abs() <= 1e-12, "{e} against {optimum}");
    let least = relax::least_stream(&p);
    let prices = prices::prices(&p, &[0, 0, 1, 1], &least);
    let by_hand = [
        (&[0usize, 1][..], 2275e-9 * 1024.0),
        (&[2, 3][..], 3416.875e-9 * 1024.0),
    ];
    let mut total = 0.0;
    for (part, hand) in by_hand {
        let r = relax::relaxation(&p, part, &least, &prices, 32).unwrap();
        let s = Dp::default()
            .solve(&r.problem, &SolveOptions::default())
            .unwrap();
        assert_eq!(s.status(), Status::Optimal);
        let b = relax::part_bound(&r, s.bound_j().unwrap());
        assert!(
            b <= hand && b >= hand * (1.0 - 1e-8),
            "part {part:?}: {b} against {hand}"
        );
        total += b;
    }
    assert!(total < optimum);
}

/// Sensor choice and the shared channel are refused with the reason.
#[test]
fn out_of_scope_is_refused_with_the_reason() {
    let f = Family {
        uavs: 6,
        types: 1,
        sensor_choice: true,
        bandwidth: BandwidthRegime::Loose,
        binding_batteries: false,
    };
    let err = Decomp::default()
        .solve(&seeded_problem(f, 1), &SolveOptions::default())
        .unwrap_err();
    assert!(err.to_string().contains("sensor choice"), "{err}");
    let f = Family {
        sensor_choice: false,
        bandwidth: BandwidthRegime::Shared,
        ..f
    };
    let err = Decomp::default()
        .solve(&seeded_problem(f, 1), &SolveOptions::default())
        .unwrap_err();
    assert!(err.to_string().contains("shared channel"), "{err}");
}

/// Seeded fleets of 12-16 UAVs (1-2 types, gamma in [0.3, 0.9] so some below 1/2; loose and
/// tight bandwidth; free and binding batteries; plain and unequal weights) against `dp`'s proven
/// optimum: decomp's objective is at least the optimum, its bound at most the optimum, and it
/// is never above the direct plan's objective when that plan is feasible.
#[test]
fn seeded_fleets_against_the_dp_optimum() {
    let mut compared = 0;
    for (n, types, bandwidth, bat, weighted, seed) in [
        (12, 1, BandwidthRegime::Loose, false, false, 1),
        (12, 1, BandwidthRegime::Tight, true, false, 2),
        (12, 2, BandwidthRegime::Loose, false, true, 3),
        (14, 2, BandwidthRegime::Tight, false, false, 4),
        (14, 1, BandwidthRegime::Loose, true, true, 5),
        (16, 1, BandwidthRegime::Tight, false, false, 6),
        (16, 2, BandwidthRegime::Loose, true, false, 7),
        (16, 1, BandwidthRegime::Loose, false, true, 8),
    ] {
        let f = Family {
            uavs: n,
            types,
            sensor_choice: false,
            bandwidth,
            binding_batteries: bat,
        };
        let mut p = seeded_problem(f, seed);
        if seed % 2 == 0 {
            // gamma below 1/2: f_z < o_z, the virtual sensors' rate is f_z.
            let mut snap = uavflow_model::Snapshot::from_problem(&p);
            snap.data_types[0].gamma = 0.35;
            p = snap.into_problem().unwrap();
        }
        if weighted {
            let w: Vec<f64> = (0..n).map(|i| 1.0 + (i % 3) as f64 * 0.75).collect();
            p = with_weights(&p, &w);
        }
        let exact = proven(&p);
        let options = SolveOptions::default().with_time_limit_s(3.0).unwrap();
        let (s, _) = Decomp::default().solve_with_stats(&p, &options).unwrap();
        let name = format!("n{n} t{types} {bandwidth:?} bat={bat} w={weighted} s{seed}");
        if exact.status() != Status::Optimal {
            assert!(
                exact.status() == Status::Infeasible || s.status() != Status::Infeasible,
                "{name}"
            );
            continue;
        }
        if s.objective_j().is_some() {
            against_the_optimum(&name, &p, &s, exact.objective_j().unwrap());
            compared += 1;
        }
    }
    assert!(compared >= 6, "only {compared} instances compared");
}

/// The three checks of an answer `s` on `p` against the proven optimum `opt` (J): its bound
/// is at most `opt`, its plan at least `opt` and at most the direct plan's energy.
fn against_the_optimum(name: &str, p: &Problem, s: &Solution, opt: f64) {
    let tol = 1e-9 * opt.max(1e-12);
    let bound = s.bound_j().unwrap();
    assert!(
        bound <= opt + tol,
        "{name}: bound {bound} above the optimum {opt}"
    );
    let e = s.objective_j().unwrap();
    assert!(e >= opt - tol, "{name}: plan {e} below the optimum {opt}");
    let direct = evaluate(p, &baseline_plan(p));
    if direct.is_feasible() {
        assert!(e <= direct.objective_j + tol, "{name}: {e} above direct");
    }
}

/// Clustered fleets of 16-32 UAVs around 2-4 bases (every base group bisected) against `dp`'s
/// proven optimum, with the same three checks; the plan's base links go to the nearest base.
#[test]
fn clustered_several_bases_against_the_dp_optimum() {
    let mut compared = 0;
    for (n, bases, types, tight, bat, seed) in [
        (16, 2, 1, false, false, 1),
        (18, 3, 1, true, true, 2),
        (16, 2, 2, false, true, 3),
        (20, 2, 1, false, false, 4),
        // Two types: the per-type relaxations with their own extras.
        (20, 2, 2, false, false, 6),
        (24, 3, 1, false, false, 5),
        // Up to dp's 32 UAVs: the whole fleet solved on a thread of its own beside the parts.
        (28, 3, 1, true, true, 1),
        (32, 4, 1, false, true, 1),
    ] {
        let f = uavflow_testkit::ClusterFamily {
            uavs: n,
            bases,
            types,
            tight_bandwidth: tight,
            binding_batteries: bat,
        };
        let p = uavflow_testkit::clustered_problem(f, seed);
        let exact = proven(&p);
        if exact.status() != Status::Optimal {
            continue;
        }
        // Two threads (the whole fleet's dp solve on one of them) and one (all jobs in turn).
        for threads in [2, 1] {
            let name = format!("{f:?} s{seed}, {threads} threads");
            let options = SolveOptions::default().with_time_limit_s(3.0).unwrap();
            let solver = Decomp {
                threads,
                ..Decomp::default()
            };
            let (s, stats) = solver.solve_with_stats(&p, &options).unwrap();
            assert!(
                stats.parts >= bases,
                "{name}: every base group is a part at least"
            );
            against_the_optimum(&name, &p, &s, exact.objective_j().unwrap());
            let plan = s.plan().unwrap().plan();
            for l in &plan.links {
                if let Node::Base(b) = l.to {
                    assert_eq!(b, p.nearest_base(l.from), "{name}");
                }
            }
        }
        compared += 1;
    }
    assert!(compared >= 3, "only {compared} instances compared");
}

/// The sum of the leaves' bounds, the prices included, never above `dp`'s proven optimum, on
/// 240 seeded fleets of 6-10 UAVs cut into leaves of 2 and 3 (many hand-overs), with gamma from
/// 0.25 to 1, 1-3 types, unequal weights, binding batteries, tight bandwidth and 1-3 bases.
#[test]
fn priced_leaf_bounds_never_exceed_the_optimum() {
    use uavflow_testkit::{clustered_problem, ClusterFamily};
    let gammas = [0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 1.0];
    let mut compared = 0;
    for seed in 0..240u64 {
        let n = 6 + (seed % 5) as usize;
        let types = 1 + (seed % 3) as usize;
        let bat = seed % 4 == 1;
        let mut p = if seed % 2 == 0 {
            seeded_problem(
                Family {
                    uavs: n,
                    types,
                    sensor_choice: false,
                    bandwidth: if seed % 3 == 0 {
                        BandwidthRegime::Tight
                    } else {
                        BandwidthRegime::Loose
                    },
                    binding_batteries: bat,
                },
                seed,
            )
        } else {
            clustered_problem(
                ClusterFamily {
                    uavs: n,
                    bases: 1 + (seed % 3) as usize,
                    types,
                    tight_bandwidth: seed % 3 == 0,
                    binding_batteries: bat,
                },
                seed,
            )
        };
        let mut snap = uavflow_model::Snapshot::from_problem(&p);
        for (z, t) in snap.data_types.iter_mut().enumerate() {
            t.gamma = gammas[(seed as usize + 3 * z) % gammas.len()];
        }
        p = snap.into_problem().unwrap();
        if seed % 5 == 2 {
            let w: Vec<f64> = (0..n).map(|i| 0.5 + (i % 4) as f64 * 0.5).collect();
            p = with_weights(&p, &w);
        }
        let exact = proven(&p);
        if exact.status() != Status::Optimal {
            continue;
        }
        let opt = exact.objective_j().unwrap();
        let least = relax::least_stream(&p);
        for leaf in [2, 3] {
            let tree = Tree::build(&p, |i| relax::group_of(&p, i), leaf);
            let prices = prices::prices(&p, &tree.leaf_of(p.n()), &least);
            let mut sum = 0.0;
            for l in tree.leaves() {
                let part = &tree.parts[l].uavs;
                let weak = relax::weak_bound(&p, part, &least);
                let b = relax::relaxation(&p, part, &least, &prices, 32)
                    .and_then(|r| {
                        match dp::relaxed_bound(&r.problem, &r.own, &SolveOptions::default()) {
                            Ok(RelaxedBound::Optimal(b) | RelaxedBound::Stopped(b)) => {
                                Some(relax::part_bound(&r, b))
                            }
                            _ => None,
                        }
                    })
                    .unwrap_or(weak);
                sum += b.max(weak);
            }
            assert!(
                sum <= opt * (1.0 + 1e-9),
                "seed {seed}, leaves of {leaf}: bound {sum} above the optimum {opt}"
            );
            compared += 1;
        }
    }
    assert!(compared >= 300, "only {compared} comparisons");
}

/// The local search from the leaves' plan of the four-UAV line (3 -> 2 -> base, 10275
/// nJ/bit): 2 -> 1 -> base costs 1045 + 135 + 4045 = 5225 against 9045 for 2 -> base, then
/// 1 -> 0 -> base 1045 + 135 + 1045 = 2225 against 4045, which is the optimum
/// 3 -> 2 -> 1 -> 0 -> base, 4635 nJ/bit.
#[test]
fn local_search_crosses_the_parts_by_hand() {
    let p = on_a_line(&[100.0, 200.0, 300.0, 400.0], &[3], 1.0);
    let mut routing = Routing::new(4, 1);
    routing.set(3, 0, Some(Node::Uav(2)));
    routing.set(2, 0, Some(Node::Base(0)));
    let before = evaluate(&p, &plan_of(&p, &routing));
    assert!((before.objective_j - 10275e-9 * 1024.0).abs() <= 1e-12);
    let far = Instant::now() + Duration::from_secs(60);
    let polished = polish::polish(&p, &routing, far, &AtomicBool::new(false)).unwrap();
    let after = evaluate(&p, &plan_of(&p, &polished));
    assert!(after.is_feasible());
    assert!(
        (after.objective_j - 4635e-9 * 1024.0).abs() <= 1e-12,
        "{}",
        after.objective_j
    );
    assert_eq!(polished.get(1, 0), Some(Node::Uav(0)));
    assert_eq!(polished.get(0, 0), Some(Node::Base(0)));
    // A plan no single move improves is left alone.
    assert!(polish::polish(&p, &polished, far, &AtomicBool::new(false)).is_none());
}

/// From the direct plan of clustered fleets of 30-60 UAVs (tight bandwidth and binding
/// batteries on half of them, 1-3 types, 1-3 bases), the local search's plan passes the
/// model's checker and is cheaper: its own account of (bw), batteries and flows is the
/// checker's.
#[test]
fn local_search_plans_pass_the_checker() {
    use uavflow_testkit::{clustered_problem, ClusterFamily};
    let mut improved = 0;
    for seed in 0..16u64 {
        let p = clustered_problem(
            ClusterFamily {
                uavs: 30 + 2 * seed as usize,
                bases: 1 + (seed % 3) as usize,
                types: 1 + (seed % 3) as usize,
                tight_bandwidth: seed % 2 == 1,
                binding_batteries: seed % 2 == 1,
            },
            seed,
        );
        let direct = baseline_plan(&p);
        let before = evaluate(&p, &direct);
        if !before.is_feasible() {
            continue;
        }
        let routing = direct.routing(p.n(), p.m());
        let far = Instant::now() + Duration::from_secs(60);
        let Some(polished) = polish::polish(&p, &routing, far, &AtomicBool::new(false)) else {
            continue;
        };
        let after = evaluate(&p, &plan_of(&p, &polished));
        assert!(after.is_feasible(), "seed {seed}: {:?}", after.violations);
        assert!(after.objective_j < before.objective_j, "seed {seed}");
        improved += 1;
    }
    assert!(improved >= 8, "only {improved} fleets improved");
}

/// A sender with a battery pays the price too, its battery raised by the most it can be
/// charged. The four-UAV line (gamma = 1, UAV 3 senses) with UAV 3 alone in its leaf and a
/// 1.2 mJ battery on it, which the optimum 3 -> 2 -> 1 -> 0 -> base keeps (UAV 3 spends
/// (50 + 1045) nJ/bit * 1024 bit = 1.12128 mJ). Prices over the leaf {0, 1, 2}: UAV 2 pays
/// 135 + (1045 + 135 + 1045 + 135 + 1045) = 3540 nJ/bit, so UAV 3's sink costs 1045 + 3540 =
/// 4585 and its relaxation is the optimum, 4635 nJ/bit. Charged without the raise, UAV 3 would
/// spend 4.74624 mJ against its 1.2 mJ: no plan.
#[test]
fn a_battery_sender_pays_the_price_by_hand() {
    let line = on_a_line(&[100.0, 200.0, 300.0, 400.0], &[3], 1.0);
    let mut uavs = line.uavs().to_vec();
    uavs[3].battery_j = Some(1.2e-3);
    let p = Problem::new(
        uavs,
        [0.0, 0.0],
        line.data_types().to_vec(),
        line.sensing().clone(),
        *line.radio(),
    )
    .unwrap();
    let optimum = 4635e-9 * 1024.0;
    let e = proven(&p).objective_j().unwrap();
    assert!((e - optimum).abs() <= 1e-12, "{e}");
    let least = relax::least_stream(&p);
    let prices = prices::prices(&p, &[0, 0, 0, 1], &least);
    assert!(
        (prices.pay(2) - 3540e-9).abs() <= 1e-8 * 3540e-9,
        "{}",
        prices.pay(2)
    );
    let r = relax::relaxation(&p, &[3], &least, &prices, 32).unwrap();
    let s = Dp::default()
        .solve(&r.problem, &SolveOptions::default())
        .unwrap();
    assert_eq!(s.status(), Status::Optimal);
    let b = relax::part_bound(&r, s.bound_j().unwrap());
    assert!(b <= optimum && b >= optimum * (1.0 - 1e-8), "{b}");
}

/// The caller's stop flag ends the search, with the whole fleet's own `dp` solve running on a
/// thread of its own (24 UAVs) and without it (60 UAVs): the answer still carries a plan the
/// checker passed (the leaves' direct plans at least) and a bound no higher than it; a flag
/// raised before the call starts no `dp` solve at all.
#[test]
fn the_stop_flag_ends_the_search_with_a_checked_plan() {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;
    use uavflow_testkit::{clustered_problem, ClusterFamily};
    for (uavs, bases, raise_after_ms) in [(24, 2, 0), (24, 2, 30), (60, 3, 0), (60, 3, 30)] {
        let p = clustered_problem(
            ClusterFamily {
                uavs,
                bases,
                types: 3,
                tight_bandwidth: true,
                binding_batteries: true,
            },
            1,
        );
        let stop = Arc::new(AtomicBool::new(raise_after_ms == 0));
        let options = SolveOptions::default()
            .with_time_limit_s(120.0)
            .unwrap()
            .with_stop_flag(Arc::clone(&stop));
        let s = std::thread::scope(|scope| {
            if raise_after_ms > 0 {
                let stop = Arc::clone(&stop);
                scope.spawn(move || {
                    std::thread::sleep(std::time::Duration::from_millis(raise_after_ms));
                    stop.store(true, Ordering::Relaxed);
                });
            }
            Decomp::default().solve_with_stats(&p, &options).unwrap()
        });
        let (s, stats) = s;
        let name = format!("{uavs} UAVs, stop after {raise_after_ms} ms");
        let plan = s.plan().unwrap_or_else(|| panic!("{name}: no plan"));
        let report = evaluate(&p, plan.plan());
        assert!(report.is_feasible(), "{name}: {:?}", report.violations);
        let e = s.objective_j().unwrap();
        assert!(
            (report.objective_j - e).abs() <= 1e-9 * e.max(1e-12),
            "{name}"
        );
        assert!(s.bound_j().unwrap() <= e, "{name}");
        if raise_after_ms == 0 {
            assert_eq!(
                (stats.levels, stats.merges, stats.stopped),
                (0, 0, 0),
                "{name}"
            );
        }
    }
}

/// Sensors 0 (600, 0) and 1 (400, 100) and non-sensors 2 (400, 0) and 3 (500, 0), base at the
/// origin, gamma 0.25: the optimum (`dp`) relays 0 -> 3 -> 2, so the data of the part {0, 1, 2},
/// which holds every sensor, leaves it and comes back into 2, which aggregates it with 1's.
/// Without it, 2 would relay 1's packet, more than the 0.5 packets it sends, so the part's
/// relaxation still has a virtual sensor at 2, at rate f = 0.5 (g(2) = 0.25 (1 + 1)), and the
/// real sensors keep o' = 0.25 (1 + 0.5) = 0.375 packets.
#[test]
fn a_part_with_every_sensor_still_has_a_virtual_sensor() {
    let p = one_type(
        &[[600.0, 0.0], [400.0, 100.0], [400.0, 0.0], [500.0, 0.0]],
        &[0, 1],
        0.25,
    );
    let plan = proven(&p).plan().unwrap().plan().clone();
    let to = |from: usize| plan.links.iter().find(|l| l.from == from).map(|l| l.to);
    assert_eq!(to(0), Some(Node::Uav(3)));
    assert_eq!(to(3), Some(Node::Uav(2)));
    let least = relax::least_stream(&p);
    assert!((least[0] - 0.5).abs() < 1e-12, "{least:?}");
    let prices = prices::prices(&p, &[0, 0, 0, 1], &least);
    let r = relax::relaxation(&p, &[0, 1, 2], &least, &prices, 32).unwrap();
    assert_eq!(r.problem.n(), 4, "the part's 3 UAVs and one virtual sensor");
    assert_eq!(r.own[0], vec![0.375, 0.375, 0.0, 0.5]);
}

/// Eight UAVs 100 m from the base at the origin, UAV k at 45 k degrees (k = 0..8; UAV 4, at
/// 180 degrees, has the angle pi, the largest): in the sectors' tree with leaves of 2 the
/// leaves are the neighbours by angle, {5, 6}, {7, 0}, {1, 2}, {3, 4} (angles from -pi), and
/// the halves above them {5, 6, 7, 0} and {1, 2, 3, 4}.
#[test]
fn sectors_are_neighbours_by_angle_around_the_base() {
    let at: Vec<[f64; 2]> = (0..8)
        .map(|k| {
            let a = std::f64::consts::FRAC_PI_4 * k as f64;
            [100.0 * a.cos(), 100.0 * a.sin()]
        })
        .collect();
    let p = one_type(&at, &[0, 1, 2, 3, 4, 5, 6, 7], 0.5);
    let tree = Tree::build_split(&p, |i| relax::group_of(&p, i), 2, parts::Split::Sectors);
    let mut leaves: Vec<Vec<usize>> = tree.leaves().map(|l| tree.parts[l].uavs.clone()).collect();
    leaves.sort();
    assert_eq!(leaves, vec![vec![0, 7], vec![1, 2], vec![3, 4], vec![5, 6]]);
    let mut halves: Vec<Vec<usize>> = tree
        .parts
        .iter()
        .filter(|q| q.height == 1)
        .map(|q| q.uavs.clone())
        .collect();
    halves.sort();
    assert_eq!(halves, vec![vec![0, 5, 6, 7], vec![1, 2, 3, 4]]);
    assert_eq!(tree.parts[tree.root].uavs, (0..8).collect::<Vec<_>>());
}
