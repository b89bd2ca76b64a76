//! Every compiled backend agrees with the `enumerate` reference on feasibility and on the
//! optimal energy (to 1e-6 relative), and every plan it returns passes the model's checker.

use proptest::prelude::*;
use uavflow::model::{evaluate, Problem};
use uavflow::solvers::{Backend, SolveOptions, Status};
use uavflow_testkit::{arb_problem, Size};

fn compare(problem: &Problem) -> Result<(), TestCaseError> {
    let options = SolveOptions::default();
    let reference = Backend::Enumerate
        .solver()
        .unwrap()
        .solve(problem, &options)
        .unwrap();
    prop_assert!(matches!(
        reference.status(),
        Status::Optimal | Status::Infeasible
    ));
    for backend in Backend::compiled()
        .into_iter()
        .filter(|&b| b != Backend::Enumerate)
    {
        let s = backend.solver().unwrap().solve(problem, &options).unwrap();
        prop_assert_eq!(s.status(), reference.status(), "{} vs enumerate", backend);
        if let (Some(e), Some(r)) = (s.energy_j(), reference.energy_j()) {
            prop_assert!(
                (e - r).abs() <= 1e-6 * r.abs().max(1e-12),
                "{}: {} J, enumerate: {} J",
                backend,
                e,
                r
            );
            let eval = evaluate(problem, s.plan().unwrap().plan());
            prop_assert!(eval.is_feasible(), "{:?}", eval.violations);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 192, ..ProptestConfig::default() })]

    /// Up to 5 UAVs with one type (fixed sensors or sensor choice).
    #[test]
    fn backends_agree_one_type(problem in arb_problem(Size { max_uavs: 5, max_types: 1 })) {
        compare(&problem)?;
    }

    /// Up to 4 UAVs with up to 3 types, where types couple through bandwidth and battery.
    #[test]
    fn backends_agree_several_types(problem in arb_problem(Size { max_uavs: 4, max_types: 3 })) {
        compare(&problem)?;
    }
}
