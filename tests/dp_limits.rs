//! The `dp` backend stopped by a time limit anywhere in its search still answers soundly: on
//! the bench snapshots with 3 and 5 UAVs and 2 or 3 data types (where the coupled search runs),
//! with limits from 20 us to 2 ms, every answer is either the optimum of the `enumerate`
//! reference, or a plan that passes the checker and costs at least that optimum with a bound at
//! most it, or no plan with a bound at most it; an infeasible answer only where the reference
//! finds no plan either.

use std::path::Path;

use uavflow::model::{evaluate, Snapshot};
use uavflow::solvers::{Backend, SolveError, SolveOptions, Status};

#[test]
fn answers_at_a_time_limit_are_sound() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/snapshots");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("benches/snapshots exists")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| {
            (n.starts_with("n03-t") || n.starts_with("n05-t"))
                && !n.contains("-t1-")
                && n.ends_with(".json")
        })
        .collect();
    names.sort();
    assert!(names.len() >= 32, "found {names:?}");
    let reference = Backend::Enumerate.solver().unwrap();
    let dp = Backend::Dp.solver().unwrap();
    let (mut checked, mut stopped) = (0, 0);
    for name in &names {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        let problem = Snapshot::parse_problem(&text).unwrap();
        let best = match reference.solve(&problem, &SolveOptions::default()) {
            Ok(s) => s,
            Err(SolveError::TooLarge { .. }) => continue,
            Err(e) => panic!("{name}: enumerate failed: {e}"),
        };
        for limit in [2e-5, 1e-4, 5e-4, 2e-3] {
            let options = SolveOptions::default().with_time_limit_s(limit).unwrap();
            let s = dp.solve(&problem, &options).unwrap();
            let tol = |v: f64| 1e-6 * v.abs().max(1e-12);
            if let Some(plan) = s.plan() {
                assert!(
                    evaluate(&problem, plan.plan()).is_feasible(),
                    "{name} at {limit} s"
                );
            }
            match (s.status(), best.energy_j()) {
                (Status::Infeasible, None) => {}
                (Status::Optimal, Some(opt)) => {
                    let e = s.energy_j().unwrap();
                    assert!(
                        (e - opt).abs() <= tol(opt),
                        "{name} at {limit} s: {e} vs {opt}"
                    );
                }
                (Status::Feasible, Some(opt)) => {
                    stopped += 1;
                    let (e, b) = (s.energy_j().unwrap(), s.bound_j().unwrap());
                    assert!(
                        e >= opt - tol(opt),
                        "{name} at {limit} s: plan {e} < optimum {opt}"
                    );
                    assert!(
                        b <= opt + tol(opt),
                        "{name} at {limit} s: bound {b} > {opt}"
                    );
                }
                (Status::LimitReached, opt) => {
                    stopped += 1;
                    if let (Some(b), Some(opt)) = (s.bound_j(), opt) {
                        assert!(
                            b <= opt + tol(opt),
                            "{name} at {limit} s: bound {b} > {opt}"
                        );
                    }
                }
                (status, opt) => panic!("{name} at {limit} s: dp says {status}, reference {opt:?}"),
            }
            checked += 1;
        }
    }
    assert!(checked >= 100, "only {checked} answers checked");
    // The limits must actually stop some searches, or the test shows nothing.
    assert!(stopped > 0, "no search was stopped by a limit");
    eprintln!("{checked} answers checked, {stopped} stopped by the limit");
}

/// The 10-UAV survey's first interval with two bases at B = 10 Mbit/s (9 data types in a
/// chain, each UAV sensing two): the coupled search holds hundreds of thousands of open nodes
/// before it could close its gap, so a small memory budget stops it.
const SURVEY_INTERVAL: &str = "tests/snapshots/limits/survey_n10_two_bases_b10_interval0.json";

#[test]
fn answers_at_the_memory_budget_are_sound() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(SURVEY_INTERVAL);
    let problem = Snapshot::parse_problem(&std::fs::read_to_string(path).unwrap()).unwrap();
    let dp = Backend::Dp.solver().unwrap();
    let small = SolveOptions::default()
        .with_memory_limit_bytes(1 << 20)
        .unwrap();
    let s = dp.solve(&problem, &small).unwrap();
    assert_eq!(s.status(), Status::Feasible, "{:?}", s.reason());
    let plan = s.plan().unwrap();
    assert!(evaluate(&problem, plan.plan()).is_feasible());
    let (e, b) = (s.energy_j().unwrap(), s.bound_j().unwrap());
    assert!(b <= e && b > 0.0, "bound {b} J, plan {e} J");
    // Every plan costs at least the optimum, hence at least any valid bound: the plan found
    // with four times the budget is one, and the first plan bounds the second run's bound.
    let larger = SolveOptions::default()
        .with_memory_limit_bytes(4 << 20)
        .unwrap();
    let l = dp.solve(&problem, &larger).unwrap();
    let le = l.energy_j().unwrap();
    assert!(b <= le * (1.0 + 1e-9), "bound {b} J above a plan of {le} J");
    assert!(l.bound_j().unwrap() <= e * (1.0 + 1e-9));
    // Below 1 MiB the option is refused, naming the field.
    let err = SolveOptions::default()
        .with_memory_limit_bytes(1000)
        .unwrap_err();
    assert!(err.to_string().contains("memory_limit_bytes"), "{err}");
}
