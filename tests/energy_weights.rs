//! Energy weights change the optimum, worked out by hand, in every compiled backend; weights of
//! 1 give the unweighted answer bit for bit; a uniform weight scales the objective only.
//!
//! `tests/snapshots/valid/energy_weights.json`: UAV 0 at 100 m and UAV 1 at 200 m from the base
//! on a line (100 m apart), both sensing 5 packets of 1024 bit, gamma 0.5, the paper's
//! constants. Per packet: sensing 51.2 uJ, processing 10.24 uJ, receiving 138.24 uJ,
//! transmitting over 100 m (45 + 0.1 * 100^2) * 1.024 = 1070.08 uJ, over 200 m
//! (45 + 0.1 * 200^2) * 1.024 = 4142.08 uJ. The three delivering forests:
//! - (a) both direct: E_0 = 5 (51.2 + 1070.08) = 5606.4 uJ, E_1 = 5 (51.2 + 4142.08) =
//!   20966.4 uJ; energy 26572.8 uJ.
//! - (b) 1 -> 0 -> base: E_1 = 5 (51.2 + 1070.08) = 5606.4 uJ; UAV 0 aggregates 10 packets:
//!   256 + 102.4 + 5 * 138.24 + 5 * 1070.08 = 256 + 102.4 + 691.2 + 5350.4 = 6400 uJ; energy
//!   12006.4 uJ.
//! - (c) 0 -> 1 -> base: E_0 = 5606.4 uJ; UAV 1 aggregates: 256 + 102.4 + 691.2 + 5 * 4142.08
//!   = 21760 uJ; energy 27366.4 uJ.
//!
//! Unweighted, (b) is optimal (12006.4 uJ). With w_0 = 25: (a) 25 * 5606.4 + 20966.4 =
//! 161126.4 uJ, (b) 25 * 6400 + 5606.4 = 165606.4 uJ, (c) 25 * 5606.4 + 21760 = 161920 uJ, so
//! (a) is optimal: the objective is 161126.4 uJ and the energy 26572.8 uJ.

use uavflow::model::{Node, Problem, Snapshot};
use uavflow::solvers::report::SolutionReport;
use uavflow::solvers::{Backend, Solution, SolveOptions, Status};
use uavflow_testkit::{arb_problem, with_weights, Size};

const FILE: &str = include_str!("snapshots/valid/energy_weights.json");

fn solve(backend: Backend, problem: &Problem) -> Solution {
    backend
        .solver()
        .unwrap()
        .solve(problem, &SolveOptions::default())
        .unwrap_or_else(|e| panic!("{backend}: {e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs()
}

/// Within the default relative gap of the solve options (1e-6).
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * b.abs().max(1e-12)
}

fn parent_of(s: &Solution, uav: usize) -> Node {
    let plan = s.plan().unwrap().plan();
    plan.links.iter().find(|l| l.from == uav).unwrap().to
}

#[test]
fn a_heavy_weight_makes_both_uavs_send_directly() {
    let weighted = Snapshot::parse_problem(FILE).unwrap();
    let plain = with_weights(&weighted, &[1.0, 1.0]);
    for backend in Backend::exact() {
        let s = solve(backend, &plain);
        assert_eq!(s.status(), Status::Optimal, "{backend}");
        assert!(
            close(s.energy_j().unwrap(), 12006.4e-6),
            "{backend}: {:?}",
            s.energy_j()
        );
        assert_eq!(parent_of(&s, 1), Node::Uav(0), "{backend}: (b) unweighted");

        let s = solve(backend, &weighted);
        assert_eq!(s.status(), Status::Optimal, "{backend}");
        assert_eq!(parent_of(&s, 0), Node::Base(0), "{backend}: (a) weighted");
        assert_eq!(parent_of(&s, 1), Node::Base(0), "{backend}: (a) weighted");
        assert!(
            close(s.energy_j().unwrap(), 26572.8e-6),
            "{backend}: {:?}",
            s.energy_j()
        );
        assert!(close(s.objective_j().unwrap(), 161126.4e-6), "{backend}");
        assert!(
            close(s.bound_j().unwrap(), 161126.4e-6),
            "{backend}: the bound is on the objective"
        );
        let report = SolutionReport::new(&weighted, &s);
        assert_eq!(report.objective, s.objective_j());
        assert_eq!(report.energy_j, s.energy_j());
        // The baseline (every sensor direct) is forest (a).
        assert!(close(report.baseline_energy_j, 26572.8e-6));
    }
}

/// Writing `"energy_weight": 1.0` for every UAV changes nothing: the same plan, energy and
/// bound to the last bit, and no `objective` in the answer; a uniform weight of 2 keeps the
/// plan and doubles objective and bound.
#[test]
fn weights_of_one_are_the_unweighted_answer_bit_for_bit() {
    use proptest::strategy::{Strategy, ValueTree};
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = arb_problem(Size {
        max_uavs: 5,
        max_types: 2,
    });
    for _ in 0..40 {
        let plain = strategy.new_tree(&mut runner).unwrap().current();
        let mut text = Snapshot::from_problem(&plain);
        for u in &mut text.uavs {
            u.energy_weight = Some(1.0);
        }
        let json = text.to_json();
        assert!(json.contains("\"energy_weight\": 1.0"), "{json}");
        let ones = Snapshot::parse_problem(&json).unwrap();
        let doubled = with_weights(&plain, &[2.0; 5]);
        for backend in Backend::exact() {
            let (a, b) = (solve(backend, &plain), solve(backend, &ones));
            assert_eq!(a.status(), b.status(), "{backend}");
            assert_eq!(
                a.plan().map(|p| p.plan()),
                b.plan().map(|p| p.plan()),
                "{backend}"
            );
            assert_eq!(
                a.energy_j().map(f64::to_bits),
                b.energy_j().map(f64::to_bits)
            );
            assert_eq!(a.objective_j(), a.energy_j(), "{backend}");
            assert_eq!(a.bound_j().map(f64::to_bits), b.bound_j().map(f64::to_bits));
            assert_eq!(SolutionReport::new(&ones, &b).objective, None);
            let d = solve(backend, &doubled);
            assert_eq!(d.status(), a.status(), "{backend}");
            if let (Some(e), Some(o)) = (a.energy_j(), d.objective_j()) {
                assert!(near(o, 2.0 * e), "{backend}: {o} vs 2 * {e}");
                assert!(near(d.energy_j().unwrap(), e), "{backend}");
                assert!(near(d.bound_j().unwrap(), 2.0 * a.bound_j().unwrap()));
            }
        }
    }
}
