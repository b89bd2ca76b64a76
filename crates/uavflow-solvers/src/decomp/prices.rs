//! Prices on the streams handed between parts: per UAV j and type z, pi_jz, what a stream of z
//! that enters j from another part earns j's part per bit, and what its sender pays.
//!
//! Lagrangian relaxation of the hand-over: in a plan of the whole, a sender outside j's part
//! pays min_z pi_jz per bit it sends to j and j's part earns pi_jz per bit of z it receives, so
//! the charges are at most the credits and any prices keep the sum of the parts' optima below
//! the whole's optimum, provided every part's relaxation has a plan no dearer than its share.
//! A sensor j (or a non-sensor of a type with gamma_z = 1) needs nothing more: pi_jz is at
//! most what dropping an inflow X >= f_z saves the part per bit. A non-sensor of a type with
//! gamma_z < 1 expresses the inflow by a virtual sensor of rate f_z that earns pi_jz f_z by
//! attaching to j (`relax.rs`); with the plan's roles fixed every energy is affine in X, so a
//! price at most the slope (capped where several outside streams make j an aggregator) keeps
//! that plan no dearer. Both bounds are in terms of sigma, the cost per bit of j's outflow on
//! to a base, which is at least V_out(j): the least cost over every walk, by value iteration
//! from 0 (the iteration is monotone, so each iterate is at most its image), where a hop
//! inside j's leaf pays transmit, receive and processing at the size left after the
//! aggregations passed and a hop to another leaf's UAV pays that UAV's price. Merged parts
//! only lengthen the walks that stay inside, so the leaves' prices hold for every part.
//! `docs/decomp.md` ("Prices") has the derivation.

use uavflow_model::{Node, Problem, Sensing};

/// Value-iteration sweeps at most (any iterate is valid; most fleets settle in far fewer).
const MAX_SWEEPS: usize = 400;

/// Relative change below which the iteration stops.
const SETTLED: f64 = 1e-9;

/// Relative amount taken off every price against rounding.
const SLACK: f64 = 1e-9;

/// The stream prices of a fleet, weighted J/bit (the objective's weights included).
#[derive(Debug, Clone)]
pub(crate) struct Prices {
    /// Types m.
    m: usize,
    /// pi_jz at index j m + z: what a bit of z entering UAV j from another part earns there.
    entry: Vec<f64>,
    /// min_z pi_jz per UAV j: what a sender pays per bit it sends to j (its part's relaxation
    /// has one sink column for every type).
    pay: Vec<f64>,
    /// Whether UAV j has a virtual sensor of z in every relaxation that holds it (index j m + z).
    virtualised: Vec<bool>,
}

impl Prices {
    /// The price pi_jz a virtual sensor of z at UAV j earns per bit it sends to j, weighted
    /// J/bit (0 when j has no virtual sensor of z).
    pub fn entry(&self, j: usize, z: usize) -> f64 {
        if self.virtualised[j * self.m + z] {
            self.entry[j * self.m + z]
        } else {
            0.0
        }
    }

    /// What a sender outside UAV j's part pays per bit it sends to j, weighted J/bit.
    pub fn pay(&self, j: usize) -> f64 {
        self.pay[j]
    }

    /// Whether UAV j carries a virtual sensor of type z in the relaxations that hold it.
    pub fn virtualised(&self, j: usize, z: usize) -> bool {
        self.virtualised[j * self.m + z]
    }
}

/// Which UAVs carry a virtual sensor of a type: the non-sensors of z when gamma_z < 1 (an
/// outside stream could make one an aggregator, which a plan without it cannot express).
fn virtual_sensors(problem: &Problem) -> Vec<bool> {
    let Sensing::Fixed(types) = problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    let m = problem.m();
    let mut out = vec![false; problem.n() * m];
    for (j, sensed) in types.iter().enumerate() {
        for (z, t) in problem.data_types().iter().enumerate() {
            out[j * m + z] = t.gamma < 1.0 && !sensed.contains(&z);
        }
    }
    out
}

/// The prices of `problem` for the leaves `leaf_of` (leaf index of every UAV) and the least
/// stream sizes `least` (f_z, packets per interval). All zero when eps_rf = 0 (a price cannot
/// be encoded as a distance).
pub(crate) fn prices(problem: &Problem, leaf_of: &[usize], least: &[f64]) -> Prices {
    let Sensing::Fixed(types) = problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    let (n, m) = (problem.n(), problem.m());
    let radio = problem.radio();
    let virtualised = virtual_sensors(problem);
    let mut entry = vec![0.0; n * m];
    let mut pay = vec![0.0; n];
    if radio.amplifier_j_per_bit_m_beta <= 0.0 || n == 0 {
        return Prices {
            m,
            entry,
            pay,
            virtualised,
        };
    }
    let w: Vec<f64> = (0..n).map(|i| problem.energy_weight(i)).collect();
    let rx: Vec<f64> = w.iter().map(|w| w * radio.receive_j_per_bit).collect();
    let pr: Vec<f64> = w.iter().map(|w| w * radio.process_j_per_bit).collect();
    let senses = |j: usize, z: usize| types[j].contains(&z);
    // Weighted transmit cost per bit, and to the nearest base.
    let tx = |i: usize, k: usize| w[i] * problem.tx_j_per_bit(i, Node::Uav(k));
    let to_base: Vec<f64> = (0..n)
        .map(|i| w[i] * problem.tx_j_per_bit(i, Node::Base(problem.nearest_base(i))))
        .collect();
    // The iteration's yardstick: the dearest direct link to a base, weighted J/bit.
    let scale = to_base.iter().copied().fold(0.0, f64::max);
    // inner[k m + z]: least cost of a bit of z entering k from inside k's leaf.
    let mut inner = vec![0.0; n * m];
    let mut out = vec![0.0; n * m];
    for _ in 0..MAX_SWEEPS {
        // Sending from i: to its base, to a UAV of its leaf, or to another leaf's UAV at
        // that UAV's price.
        for i in 0..n {
            for z in 0..m {
                let mut best = to_base[i];
                for k in (0..n).filter(|&k| k != i) {
                    let next = if leaf_of[k] == leaf_of[i] {
                        inner[k * m + z]
                    } else {
                        pay[k]
                    };
                    best = best.min(tx(i, k) + next);
                }
                out[i * m + z] = best;
            }
        }
        let mut change = 0.0f64;
        for j in 0..n {
            for (z, t) in problem.data_types().iter().enumerate() {
                let v = out[j * m + z];
                let g = t.gamma;
                let relay = rx[j] + v;
                let aggregate = rx[j] + pr[j] + g * v;
                let (inside, price) = if senses(j, z) {
                    // Removing an outside stream X >= f_z from sensor j lowers the part's
                    // energy by X (eps_r + eps_p + gamma sigma) while j keeps another input,
                    // and by X eps_r + eps_p (o + X) + (gamma (o + X) - o') sigma when j turns
                    // leaf (sending o'); per bit the least is at X = f or X -> infinity.
                    let (o, f) = (t.sensing_rate, least[z]);
                    let reduced = o.min(g * (o + f));
                    let kappa = ((g * (o + f) - reduced) / f).max(0.0);
                    (
                        aggregate,
                        rx[j] + pr[j] + (g * v).min(pr[j] * o / f + kappa * v),
                    )
                } else if virtualised[j * m + z] {
                    // The virtual sensor's one stream of f makes j a relay where the real j
                    // may aggregate several outside streams (X >= max(2 f, f / gamma)).
                    let cap = if 2.0 * g >= 1.0 {
                        rx[j] + 2.0 * pr[j] + (2.0 * g - 1.0) * v
                    } else {
                        rx[j] + pr[j] / (1.0 - g)
                    };
                    (relay.min(aggregate), relay.min(aggregate).min(cap))
                } else {
                    // gamma_z = 1: without the outside stream j relays less or nothing, and
                    // every hop on to a base carries X less.
                    (relay.min(aggregate), relay)
                };
                change = change
                    .max(inside - inner[j * m + z])
                    .max(price - entry[j * m + z]);
                inner[j * m + z] = inside;
                entry[j * m + z] = price;
            }
            pay[j] = (0..m)
                .map(|z| entry[j * m + z])
                .fold(f64::INFINITY, f64::min);
        }
        if change <= SETTLED * scale {
            break;
        }
    }
    for e in entry.iter_mut().chain(pay.iter_mut()) {
        *e *= 1.0 - SLACK;
    }
    Prices {
        m,
        entry,
        pay,
        virtualised,
    }
}
