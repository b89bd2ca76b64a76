//! Several base stations (`bases`), worked by hand: the snapshot `tests/snapshots/valid/two_bases.json`
//! has UAV 0 at (0, 100) and UAV 1 at (300, 100), bases at (0, 0) and (300, 0), each UAV sensing
//! its own 5 packets of one type (gamma 0.7), the paper's tracking radio (L = 1024 bit,
//! eps_s = 50, eps_p = 10, eps_r = 135, eps_t = 45 nJ/bit, eps_rf = 0.1 nJ/bit/m^2, beta = 2).
//!
//! Each UAV's nearest base is 100 m away: 45 + 0.1 * 100^2 = 1045 nJ/bit, 1070.08 uJ per
//! packet. The other base is sqrt(300^2 + 100^2) m away (d^2 = 100000: 10045 nJ/bit) and the
//! other UAV 300 m (9045 nJ/bit, plus 138.24 uJ per packet received), so every other plan pays
//! more on some hop: the optimum sends both streams straight to their nearest bases,
//! E = 2 * 5 * (51.2 + 1070.08) uJ = 11.2128 mJ. With one base at the origin UAV 1 would pay
//! 5 * (51.2 + 10045 * 1.024) uJ = 51.6864 mJ for its stream alone.

use uavflow::model::{evaluate, Constraint, Link, Node, Plan, Snapshot};
use uavflow::solvers::report::SolutionReport;
use uavflow::solvers::{Backend, SolveOptions, Status};

const FILE: &str = include_str!("snapshots/valid/two_bases.json");

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs()
}

fn link(from: usize, to: Node) -> Link {
    Link {
        from,
        to,
        data_type: 0,
        packets: 5.0,
    }
}

#[test]
fn nearest_bases_and_real_costs() {
    let p = Snapshot::parse_problem(FILE).unwrap();
    assert_eq!(p.n_bases(), 2);
    assert!(p.lists_bases());
    assert_eq!((p.nearest_base(0), p.nearest_base(1)), (0, 1));
    assert!(close(p.tx_j_per_bit(1, Node::Base(1)), 1045e-9));
    assert!(close(p.tx_j_per_bit(1, Node::Base(0)), 10045e-9));
    assert!(close(p.distance_m(1, Node::Base(0)), 100000f64.sqrt()));
    // The backends' view: column n is the nearest base.
    assert!(close(p.tx_row(1)[2], 1045e-9));
    assert!(close(p.tx_row(0)[2], 1045e-9));
}

#[test]
fn every_backend_finds_the_nearest_bases_by_hand() {
    let p = Snapshot::parse_problem(FILE).unwrap();
    for backend in Backend::compiled() {
        let s = backend
            .solver()
            .unwrap()
            .solve(&p, &SolveOptions::default())
            .unwrap();
        assert_eq!(s.status(), Status::Optimal, "{backend}");
        assert!(
            close(s.energy_j().unwrap(), 11.2128e-3),
            "{backend}: {:?}",
            s.energy_j()
        );
        let plan = s.plan().unwrap().plan();
        let mut to: Vec<(usize, Node)> = plan.links.iter().map(|l| (l.from, l.to)).collect();
        to.sort();
        assert_eq!(
            to,
            vec![(0, Node::Base(0)), (1, Node::Base(1))],
            "{backend}"
        );
        // The answer keeps the file's spelling: {"base": k}.
        let answer: serde_json::Value =
            serde_json::from_str(&SolutionReport::new(&p, &s).to_json()).unwrap();
        let targets: Vec<&serde_json::Value> = answer["links"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| &l["to"])
            .collect();
        assert!(
            targets.contains(&&serde_json::json!({"base": 0})),
            "{answer}"
        );
        assert!(
            targets.contains(&&serde_json::json!({"base": 1})),
            "{answer}"
        );
    }
}

#[test]
fn the_checker_charges_the_base_a_link_names() {
    let p = Snapshot::parse_problem(FILE).unwrap();
    // UAV 1 to the far base: 5 * (51.2 + 10286.08) uJ = 51.6864 mJ; UAV 0 5.6064 mJ.
    let far = Plan {
        sensors: vec![vec![0], vec![0]],
        links: vec![link(0, Node::Base(0)), link(1, Node::Base(0))],
        aggregators: vec![vec![], vec![]],
    };
    let e = evaluate(&p, &far);
    assert!(e.is_feasible(), "{:?}", e.violations);
    assert!(
        close(e.uavs[1].energy_j, 51.6864e-3),
        "{}",
        e.uavs[1].energy_j
    );
    assert!(close(e.energy_j, 57.2928e-3), "{}", e.energy_j);
    // A base that does not exist is a shape error, not a panic.
    let beyond = Plan {
        links: vec![link(0, Node::Base(0)), link(1, Node::Base(5))],
        ..far
    };
    let e = evaluate(&p, &beyond);
    assert!(e
        .violations
        .iter()
        .any(|v| v.constraint == Constraint::PlanShape && v.message.contains("base 5")));
}

#[test]
fn base_and_bases_errors_name_the_field() {
    let value: serde_json::Value = serde_json::from_str(FILE).unwrap();
    let with = |edit: &dyn Fn(&mut serde_json::Map<String, serde_json::Value>)| {
        let mut v = value.clone();
        edit(v.as_object_mut().unwrap());
        Snapshot::parse_problem(&v.to_string()).unwrap_err()
    };
    let both = with(&|o| {
        o.insert("base".into(), serde_json::json!([0.0, 0.0]));
    });
    assert_eq!(both.field(), "bases", "{both}");
    let neither = with(&|o| {
        o.remove("bases");
    });
    assert_eq!(neither.field(), "base", "{neither}");
    let empty = with(&|o| {
        o.insert("bases".into(), serde_json::json!([]));
    });
    assert_eq!(empty.field(), "bases", "{empty}");
    let not_finite = with(&|o| {
        o.insert(
            "bases".into(),
            serde_json::json!([[0.0, 0.0], [1e308, 0.0]]),
        );
    });
    assert_eq!(not_finite.field(), "uavs[0].position", "{not_finite}");
}

#[test]
fn one_listed_base_is_the_single_base_spelled_as_a_list() {
    let mut value: serde_json::Value = serde_json::from_str(FILE).unwrap();
    value["bases"] = serde_json::json!([[0.0, 0.0]]);
    let listed = Snapshot::parse_problem(&value.to_string()).unwrap();
    let o = value.as_object_mut().unwrap();
    o.remove("bases");
    o.insert("base".into(), serde_json::json!([0.0, 0.0]));
    let single = Snapshot::parse_problem(&value.to_string()).unwrap();
    assert!(listed.lists_bases() && !single.lists_bases());
    let solve = |p| {
        Backend::Dp
            .solver()
            .unwrap()
            .solve(p, &SolveOptions::default())
            .unwrap()
    };
    let (a, b) = (solve(&listed), solve(&single));
    assert_eq!(a.energy_j(), b.energy_j());
    let spelled = |p, s| {
        let answer: serde_json::Value =
            serde_json::from_str(&SolutionReport::new(p, s).to_json()).unwrap();
        answer["links"][0]["to"].clone()
    };
    assert_eq!(spelled(&listed, &a), serde_json::json!({"base": 0}));
    assert_eq!(spelled(&single, &b), serde_json::json!("base"));
    // The snapshot written back keeps the spelling.
    let back = serde_json::to_value(Snapshot::from_problem(&listed)).unwrap();
    assert!(back.get("bases").is_some() && back.get("base").is_none());
}
