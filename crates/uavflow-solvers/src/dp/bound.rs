//! Lower bounds on the energy still to be spent, used to prune the subset DP.
//!
//! Flows are linear in what the sensors inject: a packet that leaves UAV v is multiplied by
//! gamma at every aggregator it passes, so everything downstream of v costs at least the packets
//! times `reach[v]`, the cheapest per-packet cost of a walk from v to the base in which every
//! UAV may aggregate (paying eps_p L and multiplying by gamma) or relay (neither). Walks that
//! bounce between two UAVs (v -> w -> v) would collect discounts that no forest can have, so the
//! walk may not return to the UAV it just came from; the iteration runs n + 1 Gauss-Seidel
//! rounds, which covers every simple path (at most n hops), so the values never exceed the
//! cheapest simple path: a valid bound. A sensor not yet placed costs at least
//! own * (eps_s L + min(reach, eps_p L + gamma reach)) (leaf, or aggregator of its own data).

use super::forest::{LeastInflow, TypeData};
use crate::costs::Costs;

/// The bounds of one data type.
#[derive(Debug, Clone, Default)]
pub(super) struct Bounds {
    /// Per-packet cost from a UAV's outflow to the base, J/packet.
    pub reach: Vec<f64>,
    /// Per-packet cost of a packet that arrives at UAV p from another UAV, J/packet.
    pub arrive: Vec<f64>,
    /// Least energy UAV p spends on its own sensed packets (0 for a non-sensor), J.
    pub own_lb: Vec<f64>,
    /// Same as `own_lb`, but for a sensor that has a child (so it aggregates), J.
    pub own_agg_lb: Vec<f64>,
    /// Least inflow of a parent by the number of sensors below it, packets.
    pub least_in: LeastInflow,
    walk: Vec<f64>,
}

impl Bounds {
    /// Computes the bounds of type `t`.
    pub fn compute(&mut self, costs: &Costs, t: &TypeData) {
        let n = costs.n;
        let g = t.gamma;
        let (rx, proc) = (costs.per_packet.receive_j, costs.per_packet.process_j);
        let sensor = |q: usize| t.own[q] > 0.0;
        // After-arrival continuation at q for a packet that reached q and will leave q with cost
        // c per packet of q's outflow.
        let cont = |q: usize, c: f64| {
            let agg = proc + g * c;
            if sensor(q) {
                agg
            } else {
                agg.min(c)
            }
        };
        // walk[p * n + v]: from v, having arrived from p, never stepping straight back to p.
        self.walk.clear();
        self.walk.resize(n * n, f64::INFINITY);
        self.reach.clear();
        self.reach.resize(n, f64::INFINITY);
        for _ in 0..=n {
            for v in 0..n {
                for p in 0..n {
                    if p == v {
                        continue;
                    }
                    let mut best = costs.tx(v, n);
                    for q in 0..n {
                        if q == v || q == p {
                            continue;
                        }
                        let w = self.walk[v * n + q];
                        if w.is_finite() {
                            best = best.min(costs.tx(v, q) + rx + cont(q, w));
                        }
                    }
                    self.walk[p * n + v] = best;
                }
            }
        }
        for v in 0..n {
            let mut best = costs.tx(v, n);
            for q in 0..n {
                if q != v {
                    best = best.min(costs.tx(v, q) + rx + cont(q, self.walk[v * n + q]));
                }
            }
            self.reach[v] = best;
        }
        self.arrive.clear();
        self.own_lb.clear();
        self.own_agg_lb.clear();
        for p in 0..n {
            let c = self.reach[p];
            self.arrive.push(rx + cont(p, c));
            let o = t.own[p];
            self.own_lb
                .push(o * (costs.per_packet.sense_j + c.min(proc + g * c)));
            self.own_agg_lb
                .push(o * (costs.per_packet.sense_j + proc + g * c));
        }
        self.least_in = t.least_inflows(t.sensors.count_ones() as usize);
    }
}

/// A lower bound on what UAV i spends on its own data as a sensor of `rate` packets, valid for
/// every choice of sensors (the walk bounds computed with no UAV forced to aggregate), J.
pub(super) fn universal_own_lb(costs: &Costs, rate: f64, gamma: f64) -> Vec<f64> {
    let none = TypeData::new(costs.n, 0, rate, gamma);
    let mut b = Bounds::default();
    b.compute(costs, &none);
    b.reach
        .iter()
        .map(|&c| rate * (costs.per_packet.sense_j + c.min(costs.per_packet.process_j + gamma * c)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_model::{DataType, Problem, Radio, Sensing, Uav};

    fn costs(positions: &[[f64; 2]]) -> Costs {
        let uavs = positions
            .iter()
            .map(|&position| Uav {
                position,
                battery_j: None,
                energy_weight: 1.0,
            })
            .collect();
        let n = positions.len();
        let p = Problem::new(
            uavs,
            [0.0, 0.0],
            vec![DataType {
                gamma: 0.5,
                sensing_rate: 1.0,
            }],
            Sensing::Fixed(vec![vec![0]; n]),
            Radio::PAPER_TRACKING,
        )
        .unwrap();
        Costs::new(&p)
    }

    #[test]
    fn reach_of_a_chain_is_the_discounted_path() {
        // 1 at 200 m, 0 at 100 m from the base, on a line, both sensors, gamma 0.5: from 1 the
        // cheapest walk is 1 -> 0 -> base: tx(100 m) + rx + proc + 0.5 tx(100 m).
        let c = costs(&[[100.0, 0.0], [200.0, 0.0]]);
        let t = TypeData::new(2, 0b11, 1.0, 0.5);
        let mut b = Bounds::default();
        b.compute(&c, &t);
        let hop = c.tx(1, 0);
        let expected = hop + c.per_packet.receive_j + c.per_packet.process_j + 0.5 * c.tx(0, 2);
        assert!((b.reach[1] - expected.min(c.tx(1, 2))).abs() < 1e-18);
        assert!((b.reach[0] - c.tx(0, 2)).abs() < 1e-18);
    }

    #[test]
    fn bouncing_is_not_rewarded() {
        // Two UAVs 1 m apart, 1 km from the base: a walk 0 -> 1 -> 0 -> ... would discount the
        // long hop to nothing; without the step back, the bound is at least gamma * tx(1 km).
        let c = costs(&[[1000.0, 0.0], [1000.0, 1.0]]);
        let t = TypeData::new(2, 0b11, 1.0, 0.5);
        let mut b = Bounds::default();
        b.compute(&c, &t);
        assert!(b.reach[0] >= 0.5 * c.tx(1, 2));
    }

    #[test]
    fn own_bounds_are_zero_for_non_sensors() {
        let c = costs(&[[100.0, 0.0], [200.0, 0.0], [300.0, 0.0]]);
        let t = TypeData::new(3, 0b101, 1.0, 0.5);
        let mut b = Bounds::default();
        b.compute(&c, &t);
        assert_eq!(b.own_lb[1], 0.0);
        assert!(b.own_lb[0] > 0.0 && b.own_agg_lb[2] >= b.own_lb[2]);
    }
}
