//! The HiGHS backend against hand-worked optima, against its own exported model files, and in
//! the paper-literal mode that reproduces defect 1.
#![cfg(feature = "highs")]

use std::path::PathBuf;

use uavflow_formulation::{build, export, Delivery, FormulationOptions};
use uavflow_model::{Node, Problem, Snapshot};
use uavflow_solvers::highs::{solve_model_file, Highs, HighsSettings};
use uavflow_solvers::{SolveOptions, Solver, Status};

fn snapshot(name: &str) -> Problem {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/snapshots/paper")
        .join(name);
    Snapshot::parse_problem(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn highs(delivery: Delivery) -> Highs {
    Highs {
        settings: HighsSettings {
            formulation: FormulationOptions { delivery },
        },
    }
}

#[test]
fn delivering_optimum_of_the_cycle_example() {
    // docs/model.md: 1 -> 0 -> 2 -> base, 0.5376 + 581.98 + 10.335 mJ = 592.85 mJ, worked out
    // by hand and by a brute-force script over all 4^3 parent functions.
    let p = snapshot("cycle_example.json");
    for delivery in [Delivery::Potentials, Delivery::SingleCommodityFlow] {
        let s = highs(delivery).solve(&p, &SolveOptions::default()).unwrap();
        assert_eq!(s.status(), Status::Optimal);
        let e = s.energy_j().unwrap();
        assert!((e - 0.592852992).abs() < 1e-6 * e, "{delivery:?}: {e}");
        let r = s.plan().unwrap().plan().routing(3, 1);
        assert_eq!(r.get(1, 0), Some(Node::Uav(0)));
        assert_eq!(r.get(0, 0), Some(Node::Uav(2)));
        assert_eq!(r.get(2, 0), Some(Node::Base(0)));
    }
}

#[test]
fn paper_literal_option_returns_the_data_losing_cycle() {
    // docs/model.md: 0 <-> 1 in a cycle, 2 -> base, 2 * 2.6965333 + 5.6064 = 10.9994667 mJ.
    let p = snapshot("cycle_example.json");
    let s = highs(Delivery::PaperLiteralAllowsDataLoss)
        .solve(&p, &SolveOptions::default())
        .unwrap();
    assert_eq!(s.status(), Status::Optimal);
    let e = s.energy_j().unwrap();
    assert!((e - 10.9994667e-3).abs() < 1e-6 * e, "{e}");
    let r = s.plan().unwrap().plan().routing(3, 1);
    assert_eq!(r.get(0, 0), Some(Node::Uav(1)));
    assert_eq!(r.get(1, 0), Some(Node::Uav(0)));
    // The model's default checker rejects that plan: its data never reaches the base.
    let eval = uavflow_model::evaluate(&p, s.plan().unwrap().plan());
    assert!(eval
        .violations
        .iter()
        .any(|v| v.constraint == uavflow_model::Constraint::Delivery));
}

#[test]
fn exported_files_read_back_by_highs_give_the_same_optimum() {
    let dir = std::env::temp_dir().join(format!("uavflow-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in [
        "aggregation_example.json",
        "tracking_t0_b7k.json",
        "tracking_t0_b20k.json",
        "mapping_zeta05_b10m.json",
        "cycle_example.json",
    ] {
        let p = snapshot(name);
        let in_memory = Highs::default()
            .solve(&p, &SolveOptions::default())
            .unwrap();
        let f = build(&p, &FormulationOptions::default());
        for ext in ["mps", "lp"] {
            let path = dir.join(format!("{name}.{ext}"));
            let mut file = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
            match ext {
                "mps" => export::write_mps(&f.milp, name, &mut file).unwrap(),
                _ => export::write_lp(&f.milp, name, &mut file).unwrap(),
            }
            drop(file);
            let from_file = solve_model_file(&path, &SolveOptions::default()).unwrap();
            let (a, b) = (in_memory.energy_j().unwrap(), from_file.objective.unwrap());
            assert!(
                (a - b).abs() <= 1e-6 * a,
                "{name}.{ext}: in memory {a} J, file {b} J"
            );
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
