//! Sound necessary conditions for feasibility: when one fails, no plan exists, and the reason
//! names the UAV or constraint in words.

use crate::check::exceeds;
use crate::scenario::{Problem, Sensing};

/// The least data (packets per interval) UAV `i` must put on its outgoing link of type `z` if it
/// senses `z`: all of it when it is the only possible sensor of `z` (it cannot receive that type,
/// every stream of `z` starts at a sensor) or when gamma_z = 1; otherwise gamma_z of it, since an
/// aggregator sends gamma_z (own + received) >= gamma_z own.
fn least_own_outflow(problem: &Problem, i: usize, z: usize) -> f64 {
    let t = problem.data_types()[z];
    let sole = (0..problem.n()).all(|j| j == i || !problem.may_sense(j, z));
    if sole {
        t.sensing_rate
    } else {
        t.gamma * t.sensing_rate
    }
}

/// The fewest bits the fleet sends per interval in every plan with fixed sensors (each sensor's
/// least own outflow, see [`infeasibility_reason`]), bit; 0 in sensor choice. A lower bound on
/// the left side of the shared (bw).
pub fn least_channel_bits(problem: &Problem) -> f64 {
    let l = problem.radio().packet_bits;
    match problem.sensing() {
        Sensing::Choice(_) => 0.0,
        Sensing::Fixed(fixed) => fixed
            .iter()
            .enumerate()
            .flat_map(|(i, types)| types.iter().map(move |&z| (i, z)))
            .map(|(i, z)| least_own_outflow(problem, i, z) * l)
            .sum(),
    }
}

/// The reason of a fleet whose own data does not fit its shared channel.
fn shared_reason(bits: f64, capacity: f64) -> String {
    format!(
        "(bw-shared): the fleet's own data needs {bits:.0} bit per interval, the channel \
         carries B h = {capacity:.0} bit"
    )
}

/// A reason why no plan can exist, if a sound necessary condition fails; `None` says nothing
/// about feasibility. Limits are compared with the checker's tolerance, so a plan the checker
/// accepts is never declared impossible here.
pub fn infeasibility_reason(problem: &Problem) -> Option<String> {
    let radio = problem.radio();
    let l = radio.packet_bits;
    let capacity = radio.capacity_bits();
    match problem.sensing() {
        Sensing::Choice(c) => {
            let best: f64 = c
                .info_gain
                .iter()
                .zip(&c.eligible)
                .filter(|(g, &e)| e && **g > 0.0)
                .map(|(g, _)| g)
                .sum();
            if radio.shared_channel() {
                // Some eligible UAV senses and sends at least its least own outflow.
                let bits = (0..problem.n())
                    .filter(|&i| c.eligible[i])
                    .map(|i| least_own_outflow(problem, i, 0) * l)
                    .fold(f64::INFINITY, f64::min);
                if bits.is_finite() && exceeds(bits, capacity) {
                    return Some(shared_reason(bits, capacity));
                }
            }
            if exceeds(c.min_info, best) {
                return Some(format!(
                    "(infocon): even with every eligible UAV sensing with positive gain, the \
                     information contribution is {best:.6}, below min_info = {}",
                    c.min_info
                ));
            }
            None
        }
        Sensing::Fixed(fixed) => {
            if radio.shared_channel() {
                // Every sensor's own data leaves it on its own link of that type, so the
                // fleet sends at least the sum of the sensors' least own outflows.
                let bits = least_channel_bits(problem);
                if exceeds(bits, capacity) {
                    return Some(shared_reason(bits, capacity));
                }
            }
            for (i, types) in fixed.iter().enumerate() {
                let mut bits = 0.0;
                let mut energy = 0.0;
                let cheapest_tx = problem
                    .tx_row(i)
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .map(|(_, &c)| c)
                    .fold(f64::INFINITY, f64::min);
                for &z in types {
                    let out = least_own_outflow(problem, i, z);
                    bits += out * l;
                    energy += radio.sense_j_per_bit * l * problem.data_types()[z].sensing_rate
                        + cheapest_tx * l * out;
                }
                if !radio.shared_channel() && exceeds(bits, capacity) {
                    return Some(format!(
                        "(bw): UAV {i} cannot fit its own data into the bandwidth: it must send at \
                         least {bits:.0} bit per interval, B*h = {capacity:.0} bit"
                    ));
                }
                if let Some(b) = problem.uavs()[i].battery_j {
                    if exceeds(energy, b) {
                        return Some(format!(
                            "(eupdate): UAV {i} needs at least {energy:.6e} J to sense and send its \
                             own data, its battery holds {b:.6e} J"
                        ));
                    }
                }
            }
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{baseline_plan, evaluate, DataType, Radio, Uav};

    /// One sensor at (0, 100) m needing 5.6064 mJ to send directly (5120 bit * 1095 nJ/bit).
    fn one_sensor(battery_j: f64) -> Problem {
        Problem::new(
            vec![Uav {
                position: [0.0, 100.0],
                battery_j: Some(battery_j),
                energy_weight: 1.0,
            }],
            [0.0, 0.0],
            vec![DataType {
                gamma: 1.0,
                sensing_rate: 5.0,
            }],
            Sensing::Fixed(vec![vec![0]]),
            Radio::PAPER_TRACKING,
        )
        .unwrap()
    }

    #[test]
    fn agrees_with_the_checker_at_the_tolerance() {
        // 0.4 nJ short is within the checker's tolerance: the checker accepts, so must this.
        let p = one_sensor(5.6064e-3 - 0.4e-9);
        assert!(evaluate(&p, &baseline_plan(&p)).is_feasible());
        assert_eq!(infeasibility_reason(&p), None);
        // 1 uJ short is a real shortfall for both.
        let p = one_sensor(5.6064e-3 - 1e-6);
        assert!(!evaluate(&p, &baseline_plan(&p)).is_feasible());
        assert!(infeasibility_reason(&p).unwrap().contains("UAV 0"));
    }
}
