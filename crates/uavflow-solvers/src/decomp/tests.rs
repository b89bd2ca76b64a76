//! Tests of the `decomp` backend: the least stream size and a relaxation by hand, a cross-part
//! relay by hand, and seeded fleets against `dp`'s proven optimum and the direct plan.

use uavflow_model::{baseline_plan, evaluate, DataType, Node, Problem, Radio, Sensing, Uav};
use uavflow_testkit::{seeded_problem, with_weights, BandwidthRegime, Family};

use super::*;

/// A fleet on the x axis at `xs` (m, y = 0), base at the origin, one data type (`gamma`,
/// 1 packet per interval) sensed by `sensors`, the paper's radio.
fn on_a_line(xs: &[f64], sensors: &[usize], gamma: f64) -> Problem {
    let uavs = xs.iter().map(|&x| Uav::new([x, 0.0], None)).collect();
    let s = (0..xs.len())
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
/// {2, 3} cut the chain at 2 -> 1. The relaxation of {2, 3}: UAV 2's sink is UAV 1 at
/// 1045 + 135 = 1180 nJ/bit (its base 9045), UAV 3's UAV 1 at 4045 + 135 = 4180 (base
/// 16045); its optimum 3 -> 2 -> sink costs 1045 + 135 + 1180 = 2360 nJ/bit plus 50 sensing
/// (against 4180 + 50 straight to the sink): 2410 nJ/bit * 1024 bit = 2.46784 mJ. The part {0, 1}
/// senses nothing: bound 0.
#[test]
fn cross_part_relay_by_hand() {
    let p = on_a_line(&[100.0, 200.0, 300.0, 400.0], &[3], 1.0);
    let least = relax::least_stream(&p);
    let r = relax::relaxation(&p, &[2, 3], &least, 32).unwrap();
    let s = Dp::default()
        .solve(&r.problem, &SolveOptions::default())
        .unwrap();
    assert_eq!(s.status(), Status::Optimal);
    let far = relax::part_bound(&r, s.bound_j().unwrap());
    let by_hand = 2410e-9 * 1024.0;
    // Two slacks of 1e-9 (the encoded sink distance, the bound) lower it by a few 1e-9.
    assert!(
        (far - by_hand).abs() <= 1e-8 * by_hand,
        "{far} against {by_hand}"
    );
    assert_eq!(relax::weak_bound(&p, &[0, 1], &least), 0.0);
    let optimum = 4635e-9 * 1024.0;
    assert!(far < optimum);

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
/// with the leaves' bound 2.46784 mJ, below the optimum 4.74624 mJ.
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
            match run_job(&p, &tree, &least, job, Duration::from_secs(5), &o) {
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
    assert!((b - 2410e-9 * 1024.0).abs() <= 1e-8 * b, "{b}");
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
        let exact = Dp::default()
            .solve(
                &p,
                &SolveOptions::default().with_time_limit_s(60.0).unwrap(),
            )
            .unwrap();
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
        let opt = exact.objective_j().unwrap();
        let tol = 1e-9 * opt.max(1e-12);
        let bound = s.bound_j().unwrap();
        assert!(
            bound <= opt + tol,
            "{name}: bound {bound} above the optimum {opt}"
        );
        if let Some(e) = s.objective_j() {
            assert!(e >= opt - tol, "{name}: plan {e} below the optimum {opt}");
            let direct = evaluate(&p, &baseline_plan(&p));
            if direct.is_feasible() {
                assert!(e <= direct.objective_j + tol, "{name}: {e} above direct");
            }
            compared += 1;
        }
    }
    assert!(compared >= 6, "only {compared} instances compared");
}

/// Clustered fleets of 16-24 UAVs around 2-3 bases (every base group bisected) against `dp`'s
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
    ] {
        let f = uavflow_testkit::ClusterFamily {
            uavs: n,
            bases,
            types,
            tight_bandwidth: tight,
            binding_batteries: bat,
        };
        let p = uavflow_testkit::clustered_problem(f, seed);
        let name = format!("{f:?} s{seed}");
        let exact = Dp::default()
            .solve(
                &p,
                &SolveOptions::default().with_time_limit_s(60.0).unwrap(),
            )
            .unwrap();
        let options = SolveOptions::default().with_time_limit_s(3.0).unwrap();
        let (s, stats) = Decomp::default().solve_with_stats(&p, &options).unwrap();
        assert!(
            stats.parts >= bases,
            "{name}: every base group is a part at least"
        );
        if exact.status() != Status::Optimal {
            continue;
        }
        let opt = exact.objective_j().unwrap();
        let tol = 1e-9 * opt.max(1e-12);
        let bound = s.bound_j().unwrap();
        assert!(
            bound <= opt + tol,
            "{name}: bound {bound} above the optimum {opt}"
        );
        let e = s.objective_j().unwrap();
        assert!(e >= opt - tol, "{name}: plan {e} below the optimum {opt}");
        let direct = evaluate(&p, &baseline_plan(&p));
        if direct.is_feasible() {
            assert!(e <= direct.objective_j + tol, "{name}: {e} above direct");
        }
        let plan = s.plan().unwrap().plan();
        for l in &plan.links {
            if let Node::Base(b) = l.to {
                assert_eq!(b, p.nearest_base(l.from), "{name}");
            }
        }
        compared += 1;
    }
    assert!(compared >= 3, "only {compared} instances compared");
}
