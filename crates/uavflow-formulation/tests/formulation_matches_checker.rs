//! The MILP and the model's checker define the same feasible set and the same energy: a
//! delivering plan encoded as a MILP point is feasible for the MILP exactly when the checker
//! accepts it, its objective is the checker's energy, and decoding gives the plan back.

use proptest::prelude::*;
use uavflow_formulation::{build, decode, encode, Delivery, FormulationOptions};
use uavflow_model::{evaluate, Plan, Problem, Snapshot};
use uavflow_testkit::{
    arb_bases, arb_problem, arb_shared_problem, arb_weighted, plan_from_choices, Size,
};

/// Absolute feasibility tolerance on MILP rows, in packets or J.
const TOL: f64 = 1e-7;

fn agree(problem: &Problem, plan: &Plan, delivery: Delivery) -> Result<(), TestCaseError> {
    let f = build(problem, &FormulationOptions { delivery });
    let x = encode(problem, &f, plan);
    let eval = evaluate(problem, plan);
    let broken = f.milp.violations(&x, TOL);
    prop_assert_eq!(
        eval.is_feasible(),
        broken.is_empty(),
        "checker: {:?}\nmilp: {:?}",
        eval.violations,
        broken
    );
    let obj = f.milp.objective(&x);
    prop_assert!(
        (obj - eval.objective_j).abs() <= 1e-9 * eval.objective_j.abs().max(1e-12),
        "MILP objective {} vs the checker's sum_i w_i E_i {}",
        obj,
        eval.objective_j
    );
    let back = decode(problem, &f, &x).unwrap();
    prop_assert_eq!(
        back.routing(problem.n(), problem.m()),
        plan.routing(problem.n(), problem.m())
    );
    prop_assert_eq!(&back.sensors, &plan.sensors);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn encoded_plans_are_feasible_iff_the_checker_accepts_them(
        problem in arb_problem(Size { max_uavs: 5, max_types: 3 }),
        draws in prop::collection::vec(prop::collection::vec(any::<u32>(), 40), 30),
    ) {
        for d in &draws {
            let plan = plan_from_choices(&problem, d);
            agree(&problem, &plan, Delivery::Potentials)?;
            agree(&problem, &plan, Delivery::SingleCommodityFlow)?;
        }
        // The baseline is a delivering forest too, and always encodable.
        let base = uavflow_model::baseline_plan(&problem);
        agree(&problem, &base, Delivery::Potentials)?;
    }

    /// With energy weights the MILP's objective is the checker's sum_i w_i E_i.
    #[test]
    fn weighted_objective_is_the_checkers(
        problem in arb_weighted(arb_problem(Size { max_uavs: 5, max_types: 3 })),
        draws in prop::collection::vec(prop::collection::vec(any::<u32>(), 40), 20),
    ) {
        for d in &draws {
            let plan = plan_from_choices(&problem, d);
            agree(&problem, &plan, Delivery::Potentials)?;
        }
        agree(&problem, &uavflow_model::baseline_plan(&problem), Delivery::Potentials)?;
    }

    /// With two or three bases the random plans send to any base, nearest or not: the MILP
    /// has a link per base and charges each its real cost, as the checker does.
    #[test]
    fn plans_into_several_bases_are_feasible_iff_the_checker_accepts_them(
        problem in arb_weighted(arb_bases(arb_problem(Size { max_uavs: 5, max_types: 3 }))),
        draws in prop::collection::vec(prop::collection::vec(any::<u32>(), 40), 20),
    ) {
        for d in &draws {
            let plan = plan_from_choices(&problem, d);
            agree(&problem, &plan, Delivery::Potentials)?;
            agree(&problem, &plan, Delivery::SingleCommodityFlow)?;
        }
        agree(&problem, &uavflow_model::baseline_plan(&problem), Delivery::Potentials)?;
    }

    /// The same under the shared bandwidth scope (row `bwshared`), whose channel often binds.
    #[test]
    fn shared_channel_plans_are_feasible_iff_the_checker_accepts_them(
        problem in arb_shared_problem(Size { max_uavs: 5, max_types: 3 }),
        draws in prop::collection::vec(prop::collection::vec(any::<u32>(), 40), 30),
    ) {
        for d in &draws {
            let plan = plan_from_choices(&problem, d);
            agree(&problem, &plan, Delivery::Potentials)?;
        }
    }
}

/// The shared scope replaces the per-UAV rows `bw_u*` by one row `bwshared` over every flow
/// (UAV 0 to UAV 1 or the base, and UAV 1 to UAV 0 or the base: 4 flows of one type for two
/// UAVs) with B h / L = 3000 / 1000 = 3 packets, in the MPS and LP exports too.
#[test]
fn the_shared_scope_is_one_row_named_bwshared() {
    let text = include_str!("../../../tests/snapshots/valid/shared_channel.json");
    let mut s = Snapshot::from_json(text).unwrap();
    s.uavs.truncate(2);
    s.sensors = Some(vec![vec![0], vec![0]]);
    let problem = s.into_problem().unwrap();
    let f = build(&problem, &FormulationOptions::default());
    let shared: Vec<_> = f
        .milp
        .rows()
        .iter()
        .filter(|r| r.name.starts_with("bw"))
        .collect();
    assert_eq!(shared.len(), 1);
    assert_eq!(shared[0].name, "bwshared");
    assert_eq!(shared[0].terms.len(), 4);
    assert!(shared[0].terms.iter().all(|&(_, c)| c == 1.0));
    assert_eq!(shared[0].upper, 3.0);
    let mut mps = Vec::new();
    uavflow_formulation::export::write_mps(&f.milp, "t", &mut mps).unwrap();
    assert!(String::from_utf8(mps).unwrap().contains(" bwshared\n"));
    let mut lp = Vec::new();
    uavflow_formulation::export::write_lp(&f.milp, "t", &mut lp).unwrap();
    assert!(String::from_utf8(lp).unwrap().contains(" bwshared:"));
}

#[test]
fn row_names_carry_the_paper_labels() {
    let text = include_str!("../../../tests/snapshots/paper/aggregation_example.json");
    let problem = Snapshot::parse_problem(text).unwrap();
    let f = build(&problem, &FormulationOptions::default());
    for label in [
        "c2_", "c3_", "c7_", "ai1_", "ai2_", "agg1_", "eq3a_", "bw_", "deliv_",
    ] {
        assert!(
            f.milp.rows().iter().any(|r| r.name.starts_with(label)),
            "no row labelled {label}"
        );
    }
}

#[test]
fn exports_name_every_row_and_variable() {
    let text = include_str!("../../../tests/snapshots/paper/tracking_t0_b7k.json");
    let problem = Snapshot::parse_problem(text).unwrap();
    let f = build(&problem, &FormulationOptions::default());
    let mut mps = Vec::new();
    uavflow_formulation::export::write_mps(&f.milp, "t", &mut mps).unwrap();
    let mps = String::from_utf8(mps).unwrap();
    let mut lp = Vec::new();
    uavflow_formulation::export::write_lp(&f.milp, "t", &mut lp).unwrap();
    let lp = String::from_utf8(lp).unwrap();
    for r in f.milp.rows() {
        assert!(
            mps.contains(&format!(" {}\n", r.name)),
            "{} missing from MPS",
            r.name
        );
        assert!(
            lp.contains(&format!(" {}:", r.name)),
            "{} missing from LP",
            r.name
        );
    }
    assert!(mps.contains("infocon") && lp.contains("Binaries"));
}

/// Two UAVs 100 m apart on a line with the base, w = (2, 0.5), paper constants (L = 1024 bit,
/// eps_s 50, eps_p 10, eps_r 135, eps_t 45 nJ/bit, eps_rf 0.1 nJ/bit/m^2): UAV 0 at 200 m and
/// UAV 1 at 100 m from the base. A packet UAV 0 sends to UAV 1 costs w_0 (45 + 0.1 * 100^2) L +
/// w_1 135 L = (2 * 1045 + 0.5 * 135) * 1024 nJ = 2.209280 mJ; one UAV 1 sends to UAV 0 costs
/// (0.5 * 1045 + 2 * 135) * 1024 nJ = 0.811520 mJ; processing costs w_i 10 L. The LP export
/// writes those coefficients.
#[test]
fn weighted_coefficients_by_hand() {
    let text = r#"{
      "uavs": [ { "position": [200.0, 0.0], "energy_weight": 2.0 },
                { "position": [100.0, 0.0], "energy_weight": 0.5 } ],
      "base": [0.0, 0.0],
      "data_types": [ { "gamma": 0.5, "sensing_rate": 5.0 } ],
      "sensors": [ [0], [0] ],
      "radio": { "packet_bits": 1024, "bandwidth_bps": 1e6, "interval_s": 1.0,
                 "sense_j_per_bit": 50e-9, "process_j_per_bit": 10e-9,
                 "receive_j_per_bit": 135e-9, "transmit_j_per_bit": 45e-9,
                 "amplifier_j_per_bit_m_beta": 1e-10, "path_loss_exponent": 2.0 }
    }"#;
    let problem = Snapshot::parse_problem(text).unwrap();
    let f = build(&problem, &FormulationOptions::default());
    let cost = |name: &str| {
        f.milp
            .vars()
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .cost
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    assert!(
        close(cost("lam_u0_u1_z0"), 2.209280e-3),
        "{}",
        cost("lam_u0_u1_z0")
    );
    assert!(
        close(cost("lam_u1_u0_z0"), 0.811520e-3),
        "{}",
        cost("lam_u1_u0_z0")
    );
    assert!(close(cost("w_u0_z0"), 2.0 * 10.24e-6));
    assert!(close(cost("w_u1_z0"), 0.5 * 10.24e-6));
    // Sensing is fixed: (2 + 0.5) * 5 packets * 51.2 uJ = 0.64 mJ of objective constant.
    assert!(
        close(f.milp.objective_constant(), 0.64e-3),
        "{}",
        f.milp.objective_constant()
    );
    let mut lp = Vec::new();
    uavflow_formulation::export::write_lp(&f.milp, "t", &mut lp).unwrap();
    let lp = String::from_utf8(lp).unwrap();
    assert!(lp.contains("lam_u0_u1_z0"), "{lp}");
}
