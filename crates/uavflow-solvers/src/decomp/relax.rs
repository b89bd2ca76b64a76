//! The problems the decomposition hands to `dp`: a part as its own sub-problem (its plans are
//! plans of the whole), and the relaxation R_P of a part, whose optimum (less its constants) is
//! a lower bound on what the part's UAVs spend in every plan of the whole.

use uavflow_model::{DataType, Node, PacketEnergy, Problem, Sensing, Uav};

use super::prices::Prices;

/// Distance from a virtual sensor to every node but its host and the sink, m: far enough that
/// no plan relays through it.
const FAR_M: f64 = 1e9;

/// Relative amount taken off the encoded sink distances and off the bound, against rounding.
const SLACK: f64 = 1e-9;

/// The sink of UAV `i` in the whole problem: its nearest base (a base receives for free and
/// no constraint depends on which base, so every base link may go there).
pub(crate) fn sink_of(problem: &Problem, i: usize) -> Node {
    Node::Base(problem.nearest_base(i))
}

/// Which base group UAV `i` belongs to (the index of its nearest base).
pub(crate) fn group_of(problem: &Problem, i: usize) -> usize {
    problem.nearest_base(i)
}

/// Per data type z: the least size f_z of any stream of z in any plan, packets per interval.
/// f_z = o_z when 2 gamma_z >= 1; else min_k g(k) with g(1) = o_z, g(k) = min(gamma_z (o_z +
/// g(k-1)), min_{a+b=k} gamma_z (g(a) + g(b))) over k up to the number of sensors of z (a
/// stream holds the data of k >= 1 sensors; an aggregator has two or more inputs, or its own
/// data and one input).
pub(crate) fn least_stream(problem: &Problem) -> Vec<f64> {
    problem
        .data_types()
        .iter()
        .enumerate()
        .map(|(z, t)| {
            let o = t.sensing_rate;
            if 2.0 * t.gamma >= 1.0 {
                return o;
            }
            let s = problem.max_sensors(z).max(1);
            let mut g = vec![f64::INFINITY; s + 1];
            g[1] = o;
            let mut least = o;
            for k in 2..=s {
                let mut v = t.gamma * (o + g[k - 1]);
                for a in 1..k {
                    v = v.min(t.gamma * (g[a] + g[k - a]));
                }
                g[k] = v;
                least = least.min(v);
            }
            least
        })
        .collect()
}

/// A part as its own problem: `problem` over the part's UAVs and `types`, the data types
/// (fleet indices) that have a sensor in the part, in order.
#[derive(Debug, Clone)]
pub(crate) struct SubProblem {
    /// The part's problem; `None` when no UAV of the part senses anything (nothing to route).
    pub problem: Option<Problem>,
    /// Fleet index of each of its data types.
    pub types: Vec<usize>,
}

/// The sub-problem of the UAVs `part` (fleet indices): their positions, batteries, weights and
/// sensors of the types they sense, with the sink column the distance to each UAV's nearest
/// base. A plan of it is a plan of the whole with the same per-UAV energies.
pub(crate) fn sub_problem(problem: &Problem, part: &[usize]) -> SubProblem {
    let Sensing::Fixed(types) = problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    let kept: Vec<usize> = (0..problem.m())
        .filter(|&z| part.iter().any(|&i| types[i].contains(&z)))
        .collect();
    if kept.is_empty() {
        return SubProblem {
            problem: None,
            types: kept,
        };
    }
    let uavs: Vec<Uav> = part.iter().map(|&i| problem.uavs()[i]).collect();
    let sensors: Vec<Vec<usize>> = part
        .iter()
        .map(|&i| local_types(&types[i], &kept))
        .collect();
    let p = part.len();
    let mut d = Vec::with_capacity(p * (p + 1));
    for &i in part {
        d.extend(part.iter().map(|&j| problem.distance_m(i, Node::Uav(j))));
        d.push(problem.distance_m(i, sink_of(problem, i)));
    }
    let sub = Problem::new(
        uavs,
        problem.bases()[0],
        kept.iter().map(|&z| problem.data_types()[z]).collect(),
        Sensing::Fixed(sensors),
        *problem.radio(),
    )
    .and_then(|s| s.with_distances(d))
    .expect("a part of a valid problem is valid");
    SubProblem {
        problem: Some(sub),
        types: kept,
    }
}

/// The local indices (positions in `kept`) of the fleet types `sensed`.
fn local_types(sensed: &[usize], kept: &[usize]) -> Vec<usize> {
    sensed
        .iter()
        .filter_map(|z| kept.iter().position(|k| k == z))
        .collect()
}

/// The relaxation R_P of one part and the constants that turn its optimum into a bound.
#[derive(Debug, Clone)]
pub(crate) struct Relaxation {
    /// R_P: the part's UAVs, then the virtual sensors.
    pub problem: Problem,
    /// Packets UAV i of R_P senses of its type z per interval, at `own[z][i]`: r_z = o'_z for
    /// a real sensor, f_z for a virtual one, 0 for a non-sensor (the problem's own rates are
    /// the real sensors').
    pub own: Vec<Vec<f64>>,
    /// Energy the virtual sensors spend in every plan of R_P, J (subtracted from its optimum).
    pub virtual_j: f64,
    /// Weighted sensing energy the reduced rates leave out, sum w_i eps_s L (o_z - r_z) over
    /// the part's sensors, J (added to its optimum).
    pub sensing_j: f64,
}

/// The lower bound of a part from a bound `r_bound_j` of its relaxation's objective: plus the
/// sensing constant, minus the virtual sensors' energy, 1e-9 relative off, never below zero.
pub(crate) fn part_bound(relax: &Relaxation, r_bound_j: f64) -> f64 {
    ((r_bound_j + relax.sensing_j - relax.virtual_j) * (1.0 - SLACK)).max(0.0)
}

/// The relaxation R_P of the UAVs `part`, or `None` when it would not fit `max_uavs` UAVs.
///
/// - Sink column of UAV i: the cheapest of its nearest base and, for every UAV j outside the
///   part, c(i->j) + pi_j / w_i J/bit (`prices`), encoded as the distance
///   ((c - eps_t) / eps_rf)^(1/beta) less 1e-9 relative.
/// - A UAV's battery raised by the most it can be charged: the dearest pi_j / w_i outside the
///   part times B h (what it may send at most), so a battery that holds in the whole holds here.
/// - Sensing rate of every real sensor of z: o'_z = min(o_z, gamma_z (o_z + f_z)); of a
///   virtual sensor f_z (its rate must not exceed the stream it stands for). The model has one
///   rate per type, so the rates are handed to `dp` per UAV (`own`).
/// - A virtual sensor of z (weight 1, 0 m from its host, 1e9 m from every other UAV, from the
///   sink as far as its host's price pi_jz) for every UAV of the part that does not sense z,
///   when gamma_z < 1, z has a sensor and some UAV is outside the part (its own data may
///   leave it and return). Its battery is exactly what it spends sensing and sending its own
///   packets to the sink, so attaching to its host earns pi_jz per bit and it cannot forward
///   a stream of at least f_z (distances are symmetric: its host is 0 m from it too).
/// - Only the data types with a sensor (real or virtual) in the part.
pub(crate) fn relaxation(
    problem: &Problem,
    part: &[usize],
    least: &[f64],
    prices: &Prices,
    max_uavs: usize,
) -> Option<Relaxation> {
    let Sensing::Fixed(types) = problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    let radio = problem.radio();
    let m = problem.m();
    let p = part.len();
    let inside = |j: usize| part.binary_search(&j).is_ok();
    // Virtual sensors: (host local index, type).
    let mut virtuals: Vec<(usize, usize)> = Vec::new();
    // A stream of a type with a sensor may enter from outside whenever some UAV is outside,
    // even when every sensor of the type is inside: the part's own data may leave and return.
    let whole = p == problem.n();
    for z in (0..m).filter(|&z| !whole && problem.max_sensors(z) > 0) {
        for (a, &i) in part.iter().enumerate() {
            if prices.virtualised(i, z) {
                virtuals.push((a, z));
            }
        }
    }
    let n = p + virtuals.len();
    if n > max_uavs {
        return None;
    }
    // A real sensor's rate; a virtual sensor's is f_z (it stands for a stream of at least f_z).
    let rates: Vec<f64> = problem
        .data_types()
        .iter()
        .enumerate()
        .map(|(z, t)| t.sensing_rate.min(t.gamma * (t.sensing_rate + least[z])))
        .collect();
    if rates.iter().chain(least).any(|&r| r <= 0.0 || r.is_nan()) {
        return None;
    }
    let mut d = vec![FAR_M; n * (n + 1)];
    let w = n + 1;
    for (a, &i) in part.iter().enumerate() {
        for (b, &j) in part.iter().enumerate() {
            d[a * w + b] = problem.distance_m(i, Node::Uav(j));
        }
        d[a * w + n] = sink_distance(problem, i, &inside, prices);
    }
    // A virtual sensor's sink is as far as its price: sending there costs at least
    // eps_t + pi per bit, pi more than sending to its host (0 m), so attaching earns pi.
    let sink_m: Vec<f64> = virtuals
        .iter()
        .map(|&(host, z)| price_distance(problem, prices.entry(part[host], z)))
        .collect();
    for (k, &(host, _)) in virtuals.iter().enumerate() {
        let v = p + k;
        d[v * w + v] = 0.0;
        d[v * w + host] = 0.0;
        d[host * w + v] = 0.0;
        d[v * w + n] = sink_m[k];
    }
    let per_packet = PacketEnergy::new(radio);
    // What virtual sensor k spends sensing its packets and sending them to its sink.
    let virtual_energy = |k: usize| {
        let r = least[virtuals[k].1];
        let tx = radio.transmit_j_per_bit_over(sink_m[k]) * per_packet.packet_bits;
        per_packet.type_energy(r, 0.0, r, tx, false).energy_j
    };
    let kept: Vec<usize> = (0..m)
        .filter(|&z| {
            part.iter().any(|&i| types[i].contains(&z)) || virtuals.iter().any(|&(_, y)| y == z)
        })
        .collect();
    if kept.is_empty() {
        return None;
    }
    // A battery is raised by the most its UAV can be charged: the dearest price it may pay
    // per bit (over the UAVs outside the part) on everything it may send, B h.
    let dearest = (0..problem.n())
        .filter(|&j| !inside(j))
        .map(|j| prices.pay(j))
        .fold(0.0, f64::max);
    let mut uavs: Vec<Uav> = part
        .iter()
        .map(|&i| {
            let mut u = problem.uavs()[i];
            if let Some(b) = u.battery_j.as_mut() {
                *b += dearest / problem.energy_weight(i) * radio.capacity_bits();
            }
            u
        })
        .collect();
    let mut sensors: Vec<Vec<usize>> = part
        .iter()
        .map(|&i| local_types(&types[i], &kept))
        .collect();
    for (k, &(host, z)) in virtuals.iter().enumerate() {
        let mut v = Uav::new(problem.uavs()[part[host]].position, Some(virtual_energy(k)));
        v.energy_weight = 1.0;
        uavs.push(v);
        sensors.push(local_types(&[z], &kept));
    }
    let own: Vec<Vec<f64>> = kept
        .iter()
        .enumerate()
        .map(|(local, &z)| {
            let real = sensors
                .iter()
                .take(p)
                .map(|l| if l.contains(&local) { rates[z] } else { 0.0 });
            let virtual_ = virtuals
                .iter()
                .map(|&(_, y)| if y == z { least[z] } else { 0.0 });
            real.chain(virtual_).collect()
        })
        .collect();
    let data_types: Vec<DataType> = kept
        .iter()
        .map(|&z| DataType {
            gamma: problem.data_types()[z].gamma,
            sensing_rate: rates[z],
        })
        .collect();
    let relaxed = Problem::new(
        uavs,
        problem.bases()[0],
        data_types,
        Sensing::Fixed(sensors),
        *radio,
    )
    .and_then(|s| s.with_distances(d))
    .ok()?;
    let virtual_j: f64 = (0..virtuals.len()).map(virtual_energy).sum();
    let mut sensing_j = 0.0;
    for &i in part {
        for &z in &types[i] {
            let o = problem.data_types()[z].sensing_rate;
            let full = per_packet.type_energy(o, 0.0, 0.0, 0.0, false).sense_j;
            let reduced = per_packet
                .type_energy(rates[z], 0.0, 0.0, 0.0, false)
                .sense_j;
            sensing_j += problem.energy_weight(i) * (full - reduced);
        }
    }
    Some(Relaxation {
        problem: relaxed,
        own,
        virtual_j,
        sensing_j,
    })
}

/// The relaxation's sink distance of UAV `i`: its nearest base, or the distance whose transmit
/// cost is at most c(i->j) + pi_j / w_i J/bit for the cheapest UAV j outside the part, pi_j
/// the price a sender pays to j.
fn sink_distance(
    problem: &Problem,
    i: usize,
    inside: &impl Fn(usize) -> bool,
    prices: &Prices,
) -> f64 {
    let radio = problem.radio();
    let base_d = problem.distance_m(i, sink_of(problem, i));
    let base_c = problem.tx_j_per_bit(i, sink_of(problem, i));
    let wi = problem.energy_weight(i);
    let mut best = base_c;
    for j in (0..problem.n()).filter(|&j| !inside(j)) {
        best = best.min(problem.tx_j_per_bit(i, Node::Uav(j)) + prices.pay(j) / wi);
    }
    if best >= base_c {
        return base_d;
    }
    let eps_t = radio.transmit_j_per_bit;
    let beta = radio.path_loss_exponent;
    let mut d = ((best - eps_t).max(0.0) / radio.amplifier_j_per_bit_m_beta).powf(1.0 / beta)
        * (1.0 - SLACK);
    // Rounding must only lower the cost.
    while d > 0.0 && radio.transmit_j_per_bit_over(d) > best {
        d *= 1.0 - SLACK;
    }
    d
}

/// The distance whose transmit cost is at least eps_t + `price` J/bit (0 m for no price):
/// rounding may only raise what a virtual sensor earns by attaching, never lower it.
fn price_distance(problem: &Problem, price: f64) -> f64 {
    let radio = problem.radio();
    if price <= 0.0 || radio.amplifier_j_per_bit_m_beta <= 0.0 {
        return 0.0;
    }
    let target = radio.transmit_j_per_bit + price;
    let beta = radio.path_loss_exponent;
    let mut d = (price / radio.amplifier_j_per_bit_m_beta).powf(1.0 / beta) * (1.0 + SLACK);
    while radio.transmit_j_per_bit_over(d) < target {
        d *= 1.0 + SLACK;
    }
    d
}

/// A bound valid for every part, for parts whose relaxation does not fit `dp`: every sensor of
/// z spends eps_s L o_z sensing and sends at least min(o_z, gamma_z (o_z + f_z)) packets over
/// its cheapest link (to any UAV or its base), weighted by w_i; J.
pub(crate) fn weak_bound(problem: &Problem, part: &[usize], least: &[f64]) -> f64 {
    let Sensing::Fixed(types) = problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    let per_packet = PacketEnergy::new(problem.radio());
    let mut total = 0.0;
    for &i in part {
        let row = problem.tx_row(i);
        let cheapest = row
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != i)
            .map(|(_, &c)| c)
            .fold(f64::INFINITY, f64::min)
            * per_packet.packet_bits;
        for &z in &types[i] {
            let t = problem.data_types()[z];
            let o = t.sensing_rate;
            let out = o.min(t.gamma * (o + least[z]));
            let e = per_packet
                .type_energy(o, 0.0, out, cheapest, false)
                .energy_j;
            total += problem.energy_weight(i) * e;
        }
    }
    (total * (1.0 - SLACK)).max(0.0)
}
