//! The shared bandwidth scope on a fleet small enough to work out by hand: every compiled exact
//! backend, the checker and the infeasibility reason against energies computed in the comments.
//!
//! Two sensors at (0, 400) and (0, -400) m, a non-sensor halfway to the base at (0, 200) and
//! (0, -200) m, the base at the origin; one data type, 1 packet of L = 1000 bit per interval,
//! gamma = 1; eps_s = 50, eps_r = 135, eps_t = 45 nJ/bit, eps_rf = 0.1 nJ/bit/m^2, beta = 2.
//!
//! Transmitting costs (eps_t + eps_rf d^2) per bit: 200 m: 45 + 4000 = 4045 nJ/bit, 4.045 mJ
//! per packet; 400 m: 45 + 16000 = 16045 nJ/bit, 16.045 mJ per packet.
//! - A sensor straight to the base: 50 uJ sensing + 16.045 mJ = 16.095 mJ, 1000 bit sent.
//! - A sensor through its relay: 50 uJ + 4.045 mJ, and the relay 135 uJ receiving + 4.045 mJ:
//!   8.275 mJ, 2000 bit sent (1000 by the sensor, 1000 by the relay); the relay's load (bits
//!   sent plus received) is 2000 bit.
//!
//! Every other link is longer (600 m or more, at least 36 mJ per packet), so no other plan
//! comes close.

use uavflow::model::{evaluate, BandwidthScope, Constraint, Problem, Snapshot};
use uavflow::solvers::{Backend, SolveOptions, Status};

fn fleet(bandwidth_bps: f64, scope: BandwidthScope) -> Problem {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/snapshots/valid/shared_channel.json"),
    )
    .unwrap();
    let mut s = Snapshot::from_json(&text).unwrap();
    s.radio.bandwidth_bps = bandwidth_bps;
    s.radio.bandwidth_scope = scope;
    s.into_problem().unwrap()
}

/// Every compiled exact backend's answer (greedy is a heuristic: it may miss the optimum).
fn answers(problem: &Problem) -> Vec<(Backend, uavflow::solvers::Solution)> {
    Backend::exact()
        .into_iter()
        .map(|b| {
            let s = b
                .solver()
                .unwrap()
                .solve(problem, &SolveOptions::default())
                .unwrap();
            (b, s)
        })
        .collect()
}

#[test]
fn the_shared_channel_forbids_the_second_relay() {
    // B h = 3000 bit. Per UAV both sensors relay: loads 1000 (sensors) and 2000 (relays) bit,
    // all within 3000; energy 2 * 8.275 = 16.550 mJ.
    let per_uav = fleet(3000.0, BandwidthScope::PerUav);
    // Shared: both relayed would send 4000 bit; one relayed and one direct send 2000 + 1000 =
    // 3000 bit, 8.275 + 16.095 = 24.370 mJ; both direct 2 * 16.095 = 32.190 mJ.
    let shared = fleet(3000.0, BandwidthScope::Shared);
    for (backend, s) in answers(&per_uav) {
        assert_eq!(s.status(), Status::Optimal, "{backend}");
        let e = s.energy_j().unwrap();
        assert!((e - 16.550e-3).abs() < 1e-9, "{backend}: {e} J");
    }
    for (backend, s) in answers(&shared) {
        assert_eq!(s.status(), Status::Optimal, "{backend}");
        let e = s.energy_j().unwrap();
        assert!((e - 24.370e-3).abs() < 1e-9, "{backend}: {e} J");
        let eval = evaluate(&shared, s.plan().unwrap().plan());
        assert!(eval.is_feasible(), "{backend}: {:?}", eval.violations);
        assert!((eval.channel_bits - 3000.0).abs() < 1e-9, "{backend}");
    }
    // The per-UAV optimum under the shared scope: 4000 bit on a 3000 bit channel.
    let both_relayed = answers(&per_uav).remove(0).1;
    let eval = evaluate(&shared, both_relayed.plan().unwrap().plan());
    assert_eq!(eval.violations.len(), 1, "{:?}", eval.violations);
    let v = &eval.violations[0];
    assert_eq!(v.constraint, Constraint::SharedBandwidth);
    assert_eq!(v.constraint.label(), "(bw-shared)");
    assert_eq!((v.amount, v.unit), (1000.0, "bit"));
}

#[test]
fn a_channel_below_the_fleets_own_data_is_infeasible() {
    // B h = 1500 bit: each sensor must send its own 1000 bit (gamma = 1, no other sensor to
    // aggregate with on a cheap link; any plan sends at least 2 * 1000 = 2000 bit).
    let shared = fleet(1500.0, BandwidthScope::Shared);
    let reason = uavflow::model::infeasibility_reason(&shared).unwrap();
    assert_eq!(
        reason,
        "(bw-shared): the fleet's own data needs 2000 bit per interval, the channel carries \
         B h = 1500 bit"
    );
    for (backend, s) in answers(&shared) {
        assert_eq!(s.status(), Status::Infeasible, "{backend}");
        assert!(s.reason().unwrap().contains("(bw-shared)"), "{backend}");
    }
    // Per UAV both sensors send straight to the base (loads 1000 bit each): 32.190 mJ.
    for (backend, s) in answers(&fleet(1500.0, BandwidthScope::PerUav)) {
        let e = s.energy_j().unwrap();
        assert!((e - 32.190e-3).abs() < 1e-9, "{backend}: {e} J");
    }
}
