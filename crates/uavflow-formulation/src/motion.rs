//! The tracking interval with motion as one mixed-integer nonlinear program, for solvers that
//! take nonlinear terms (SCIP): the interval's MILP without its amplifier term, plus the terms
//! that depend on the end positions p_i (the UAVs' motion is the decision).
//!
//! Every distance is measured at the end positions (model.md point 10). The program is
//! [`MotionMinlp::milp`] with these changes, which an outside modeller applies:
//! - UAV i's battery row (eupdate) gains, for every flow lambda_e of a link e = (i, j), the
//!   amplifier energy k_e lambda_e |p_i - p_j|^beta, and the objective the same term times the
//!   sender's energy weight w_i ([`AmplifierTerm`]);
//! - the coefficient of s_i in the (infocon) row is pi_i(p_i) = a - b ln max(|p_i - t|^2, 1)
//!   ([`Information`]), and s_i = 1 needs |p_i - t| <= r_s (srange);
//! - every UAV ends within [h v_min, h v_max] of its start (yawcons), and every pair ends
//!   r_safe to r_c apart (colcons).

use uavflow_model::{MotionProblem, Node, Radio, Sensing, SensorChoice};

use crate::build::{build, FormulationOptions};
use crate::milp::{Milp, VarId};

/// The amplifier energy of one flow, k lambda |p_from - p_to|^beta, J (in the objective
/// w_from k lambda |p_from - p_to|^beta, w_from the sender's energy weight).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AmplifierTerm {
    /// The flow lambda_ijz of the link, packets.
    pub flow: VarId,
    /// The sending UAV i.
    pub from: usize,
    /// The receiver: a UAV or the base.
    pub to: Node,
    /// k = eps_rf L, J per packet per m^beta: the coefficient in the sender's battery row.
    pub weight: f64,
    /// w_i k, J per packet per m^beta: the coefficient in the objective sum_i w_i E_i.
    pub objective_weight: f64,
}

/// The information contribution pi(d) = a - b ln max(d^2, 1) of a sensor at distance d from
/// the target (the model's pi = dims log_B(1 / (K max(d, 1)^kexp)) rewritten).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Information {
    /// a = dims log_B(1 / K) (dimensionless).
    pub a: f64,
    /// b = dims kexp / (2 ln B) (dimensionless).
    pub b: f64,
}

/// The program of one motion interval.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionMinlp {
    /// The MILP at the start positions with eps_rf = 0, every UAV eligible to sense and every
    /// information gain 0: everything of the interval that does not depend on positions.
    pub milp: Milp,
    /// The amplifier terms, one per flow variable.
    pub amplifier: Vec<AmplifierTerm>,
    /// The sensor choice s_i of every UAV.
    pub sensors: Vec<VarId>,
    /// The row of (infocon): sum_i pi_i s_i >= pi_min.
    pub infocon: usize,
    /// UAV i's battery row (eupdate), when it has a battery limit.
    pub batteries: Vec<Option<usize>>,
    /// pi as a function of the distance to the target.
    pub information: Information,
    /// Path-loss exponent beta (dimensionless).
    pub beta: f64,
}

/// Builds the program of `problem` (the formulation's options as for fixed positions).
pub fn build_motion(problem: &MotionProblem, options: &FormulationOptions) -> MotionMinlp {
    let start = problem.start();
    let n = start.n();
    let radio = *start.radio();
    let free = start
        .rebuilt(
            start.uavs().to_vec(),
            start.data_types().to_vec(),
            Sensing::Choice(SensorChoice {
                info_gain: vec![0.0; n],
                min_info: problem.target().min_info,
                eligible: vec![true; n],
            }),
            Radio {
                amplifier_j_per_bit_m_beta: 0.0,
                ..radio
            },
        )
        .expect("the start problem with eps_rf = 0 and every UAV eligible is valid");
    let interval = build(&free, options);
    let index = &interval.index;
    let weight = radio.amplifier_j_per_bit_m_beta * radio.packet_bits;
    let mut amplifier = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in (0..n + index.bases).filter(|&j| j != i) {
            let to = index.node(j);
            if let Some(flow) = index.lam[index.link(i, j, 0)] {
                amplifier.push(AmplifierTerm {
                    flow,
                    from: i,
                    to,
                    weight,
                    objective_weight: start.energy_weight(i) * weight,
                });
            }
        }
    }
    let row = |name: &str| interval.milp.rows().iter().position(|r| r.name == name);
    let target = problem.target();
    let ln_base = target.information.log(std::f64::consts::E).recip();
    let dims = target.observed_dims as f64;
    MotionMinlp {
        sensors: index
            .s
            .iter()
            .map(|s| s.expect("every UAV is eligible"))
            .collect(),
        infocon: row("infocon").expect("sensor choice has an (infocon) row"),
        batteries: (0..n).map(|i| row(&format!("eupdate_u{i}"))).collect(),
        information: Information {
            a: dims * target.information.log(1.0 / target.noise_coeff),
            b: dims * target.noise_exponent / (2.0 * ln_base),
        },
        beta: radio.path_loss_exponent,
        amplifier,
        milp: interval.milp,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_model::InfoBase;
    use uavflow_testkit::{seeded_motion_problem, MotionFamily};

    /// A seeded 2-UAV interval (every UAV has a 10 J battery).
    fn interval(information: InfoBase) -> MotionProblem {
        let family = MotionFamily {
            uavs: 2,
            bandwidth_bps: 7000.0,
            information,
        };
        seeded_motion_problem(family, 1)
    }

    #[test]
    fn the_information_terms_reproduce_pi_by_hand() {
        // pi(d) = 2 ln(1 / (1e-6 d^2)): at d = 100 m, 2 ln(100) = 9.2103...; log10: 4.
        for (base, at_100) in [(InfoBase::Ln, 2.0 * 100f64.ln()), (InfoBase::Log10, 4.0)] {
            let m = build_motion(&interval(base), &FormulationOptions::default());
            let pi = m.information.a - m.information.b * (100.0f64 * 100.0).ln();
            assert!((pi - at_100).abs() < 1e-12, "{base:?}: {pi}");
        }
    }

    #[test]
    fn every_flow_has_an_amplifier_term_and_no_coefficient_depends_on_positions() {
        let m = build_motion(&interval(InfoBase::Ln), &FormulationOptions::default());
        // Two UAVs: u0 -> u1, u0 -> base, u1 -> u0, u1 -> base.
        assert_eq!(m.amplifier.len(), 4);
        let w = Radio::PAPER_TRACKING.amplifier_j_per_bit_m_beta * 1024.0;
        assert!(m
            .amplifier
            .iter()
            .all(|t| t.weight == w && t.objective_weight == w));
        // Sending one packet to the base costs (eps_t) L; receiving from a UAV adds eps_r L.
        let l = 1024.0;
        for t in &m.amplifier {
            let cost = m.milp.vars()[t.flow.0].cost;
            let want = match t.to {
                Node::Base(_) => 45e-9 * l,
                Node::Uav(_) => (45e-9 + 135e-9) * l,
            };
            assert!((cost - want).abs() < 1e-18, "{cost} vs {want}");
        }
        assert_eq!(m.sensors.len(), 2);
        assert_eq!(m.milp.rows()[m.infocon].name, "infocon");
        assert!(m.batteries.iter().all(Option::is_some));
    }
}
