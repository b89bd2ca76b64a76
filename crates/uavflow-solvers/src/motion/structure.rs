//! The routing structures of a motion interval: a sensor set S and a routing forest F (each
//! UAV's parent: a base, another UAV, or none). Fixing one fixes every flow and load, and
//! every energy term but the amplifier one: the energy is
//! E(p) = C(S, F) + sum over links e = (i -> j) of w_e |p_i - p_j|^beta, w_e = eps_rf L f_e.
//! This module lists the structures whose loads keep (bw), whose sensors can reach the sensing
//! range and meet (infocon) at all, and whose batteries can hold; with each, a lower bound
//! over every motion from the least distances its links can have.

use uavflow_model::{Node, PacketEnergy, Problem, Radio, Routing, REL_TOL};

use crate::costs::NO_LINK;
use crate::motion::geometry::Region;
use crate::motion::scene::{Scene, MAX_N};

/// One sensor set and routing forest with its constants.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Structure {
    /// Parent code of every UAV: a UAV index, n + k for base k, [`NO_LINK`] when the UAV holds
    /// no data (it neither senses nor relays).
    pub parent: [u8; MAX_N],
    /// Bit i set when UAV i senses.
    pub sensors: u8,
    /// Per UAV, its energy besides the amplifier term times its energy weight w_i, J: w_i
    /// (sensing, processing (o3), receiving (o4) and eps_t L f of transmitting (o5)).
    pub fixed_j: [f64; MAX_N],
    /// Per UAV, the amplifier weight of its link in the objective, w_i eps_rf L f, J/m^beta (0
    /// without a link).
    pub weight: [f64; MAX_N],
    /// C(S, F) = sum of `fixed_j`, J of the objective sum_i w_i E_i.
    pub constant_j: f64,
    /// Per UAV, the longest link its battery allows, m, with e_i read as the fixed-position
    /// backends read it (e_i plus half the checker's slack) and 1e-12 more for rounding: the
    /// relaxations' limit. Infinite without a battery limit or without amplifier cost.
    pub link_max: [f64; MAX_N],
    /// The same without the 1e-12: the limit incumbents keep, m.
    pub link_max_kept: [f64; MAX_N],
    /// A lower bound on the objective sum_i w_i E_i over every motion (`constant_j` plus each
    /// link's weight times its least possible length to the beta), J.
    pub cheap_j: f64,
}

impl Structure {
    /// Whether UAV `i` holds data (senses or relays) and so has a link.
    pub fn active(&self, i: usize) -> bool {
        self.parent[i] != NO_LINK
    }

    /// Whether UAV `i` senses.
    pub fn senses(&self, i: usize) -> bool {
        self.sensors >> i & 1 == 1
    }

    /// Number of sensors |S|.
    pub fn sensor_count(&self) -> usize {
        self.sensors.count_ones() as usize
    }

    /// The parent of UAV `i` in a fleet of `n` (`None`: no link; code n + k is base k).
    pub fn parent_node(&self, i: usize, n: usize) -> Option<Node> {
        match usize::from(self.parent[i]) {
            _ if self.parent[i] == NO_LINK => None,
            c if c >= n => Some(Node::Base(c - n)),
            c => Some(Node::Uav(c)),
        }
    }

    /// The parent code (n + k) of the base where the stream of active UAV `i` ends.
    pub fn root_base(&self, i: usize, n: usize) -> usize {
        let last = self.path(i, n).last().unwrap_or(i);
        usize::from(self.parent[last])
    }

    /// The structure's sensor lists (`[0]` for a sensor) and routing, as a plan states them.
    pub fn plan_parts(&self, n: usize) -> (Vec<Vec<usize>>, Routing) {
        let sensors = crate::sensor_sets::chosen_sensors(n, u64::from(self.sensors));
        let mut routing = Routing::new(n, 1);
        for i in 0..n {
            routing.set(i, 0, self.parent_node(i, n));
        }
        (sensors, routing)
    }

    /// The UAVs on the way from UAV `i` to its base, `i` first (the links i -> parent(i), ...).
    pub fn path(&self, i: usize, n: usize) -> impl Iterator<Item = usize> + '_ {
        let mut at = Some(i);
        std::iter::from_fn(move || {
            let k = at?;
            let p = usize::from(self.parent[k]);
            at = (p < n).then_some(p);
            Some(k)
        })
    }
}

/// The region of UAV `i` with no branching: its annulus, and for a sensor the disk of radius
/// `rho` round the target.
pub(crate) fn base_region(scene: &Scene, i: usize, rho: Option<f64>) -> Region {
    Region {
        q: scene.q[i],
        r: scene.r_min,
        big_r: scene.r_max,
        sector: None,
        disk: rho.map(|rho| (scene.t(), rho)),
    }
}

/// Per sensor of `sensors`, the greatest distance from the target that (srange) and
/// (infocon) leave it given that every other sensor is at least `least[j]` away (m;
/// `least[j]` below 1 m counts as 1 m, like pi); `None` when (infocon) cannot be met.
pub(crate) fn sensing_radii(
    scene: &Scene,
    sensors: u8,
    least: &[f64],
    min_info: f64,
) -> Option<[f64; MAX_N]> {
    let count = sensors.count_ones() as usize;
    let budget = scene.info.log_budget(count, min_info);
    if budget < 0.0 {
        return None;
    }
    let used: f64 = (0..scene.n)
        .filter(|&j| sensors >> j & 1 == 1)
        .map(|j| least[j].max(1.0).ln())
        .sum();
    if used > budget {
        return None;
    }
    let mut rho = [0.0; MAX_N];
    for (k, r) in rho.iter_mut().enumerate().take(scene.n) {
        if sensors >> k & 1 == 1 {
            let own = least[k].max(1.0).ln();
            // exp of the budget left to sensor k; infinite budgets stay infinite.
            let by_info = (budget - (used - own)).exp();
            *r = scene.sensing().min(by_info);
        }
    }
    Some(rho)
}

/// Bit-for-bit the checker's (bw) acceptance with half its slack, bit.
fn load_limit(radio: &Radio) -> f64 {
    let cap = radio.capacity_bits();
    cap + 0.5 * REL_TOL * cap.abs().max(1.0)
}

/// Every structure of the interval (the fleet at `start`, its radio and batteries; `scene` its
/// motion) worth looking at: (bw) kept, every sensor able to reach the sensing range, (infocon)
/// possible with every sensor at its nearest reachable point, each battery able to pay its
/// fixed part and its link's least length; sorted by `cheap_j`. At most [`MAX_N`] UAVs.
pub(crate) fn structures(scene: &Scene, start: &Problem) -> Vec<Structure> {
    let n = scene.n;
    debug_assert!(n <= MAX_N);
    let radio = *start.radio();
    let data_type = start.data_types()[0];
    let per_packet = PacketEnergy::new(&radio);
    let limit = load_limit(&radio);
    // The least distance from the target each UAV can end at, and whether it can sense.
    let mut least_to_target = [0.0; MAX_N];
    let mut can_sense = [false; MAX_N];
    for i in 0..n {
        let d = base_region(scene, i, None).gap_to_point(scene.t());
        least_to_target[i] = d;
        can_sense[i] = d <= scene.sensing() * (1.0 + 1e-12);
    }
    let relaxed_min = scene.info.relaxed_min(n);
    let batteries: Vec<Option<f64>> = start.uavs().iter().map(|u| u.battery_j).collect();
    let weights: Vec<f64> = start.uavs().iter().map(|u| u.energy_weight).collect();

    let mut out = Vec::new();
    let mut parent = [NO_LINK; MAX_N];
    // Per UAV: no link, the bases it may send to in some optimal decision, or a UAV (itself
    // included, which `forest` rejects: with one base the order of the single-base search).
    let choices: Vec<Vec<u8>> = (0..n)
        .map(|i| {
            std::iter::once(NO_LINK)
                .chain(scene.base_codes(i))
                .chain(0..n as u8)
                .collect()
        })
        .collect();
    let total: usize = choices.iter().map(Vec::len).product();
    for code in 0..total {
        let mut c = code;
        for (p, options) in parent.iter_mut().zip(&choices) {
            *p = options[c % options.len()];
            c /= options.len();
        }
        let Some(children) = forest(&parent, n) else {
            continue;
        };
        // Leaves must sense; a UAV with children may or may not.
        let mut leaves = 0u8;
        let mut inner = Vec::with_capacity(n);
        for i in 0..n {
            if parent[i] == NO_LINK {
                continue;
            }
            if children[i] == 0 {
                leaves |= 1 << i;
            } else {
                inner.push(i);
            }
        }
        if (0..n).any(|i| leaves >> i & 1 == 1 && !can_sense[i]) {
            continue;
        }
        for sub in 0..1u32 << inner.len() {
            let mut sensors = leaves;
            for (b, &i) in inner.iter().enumerate() {
                if sub >> b & 1 == 1 {
                    sensors |= 1 << i;
                }
            }
            if (0..n).any(|i| sensors >> i & 1 == 1 && !can_sense[i]) {
                continue;
            }
            let Some(rho) = sensing_radii(scene, sensors, &least_to_target, relaxed_min) else {
                continue;
            };
            let Some(s) = constants(
                scene,
                &parent,
                &children,
                sensors,
                &rho,
                &per_packet,
                &radio,
                data_type,
                &batteries,
                &weights,
                limit,
            ) else {
                continue;
            };
            out.push(s);
        }
    }
    out.sort_by(|a, b| a.cheap_j.total_cmp(&b.cheap_j));
    out
}

/// Number of children of every UAV when `parent` is a forest rooted at the bases whose UAVs
/// with children all have a link; `None` for a cycle, a self link, a link to a UAV without a
/// link, or no link at all.
fn forest(parent: &[u8; MAX_N], n: usize) -> Option<[u8; MAX_N]> {
    let mut children = [0u8; MAX_N];
    let mut any = false;
    for i in 0..n {
        let p = parent[i];
        if p == NO_LINK {
            continue;
        }
        any = true;
        let p = usize::from(p);
        if p == i {
            return None;
        }
        if p < n {
            if parent[p] == NO_LINK {
                return None;
            }
            children[p] += 1;
        }
    }
    if !any {
        return None;
    }
    // Every walk up must reach a base within n steps.
    for i in 0..n {
        let mut k = i;
        let mut steps = 0;
        while parent[k] != NO_LINK && usize::from(parent[k]) < n {
            k = usize::from(parent[k]);
            steps += 1;
            if steps > n {
                return None;
            }
        }
    }
    Some(children)
}

/// Flows of the structure in packets per interval: per UAV (own, inflow, outflow, aggregates),
/// leaves first, by (3a) and (ai).
fn flows(
    parent: &[u8; MAX_N],
    sensors: u8,
    children: &[u8; MAX_N],
    gamma: f64,
    rate: f64,
    n: usize,
) -> [(f64, f64, f64, bool); MAX_N] {
    let mut f = [(0.0, 0.0, 0.0, false); MAX_N];
    let mut pending = *children;
    let mut ready: Vec<usize> = (0..n)
        .filter(|&i| parent[i] != NO_LINK && pending[i] == 0)
        .collect();
    while let Some(i) = ready.pop() {
        let own = if sensors >> i & 1 == 1 { rate } else { 0.0 };
        let in_degree = u32::from(sensors >> i & 1) + u32::from(children[i]);
        let aggregates = in_degree > 1;
        let g = if aggregates { gamma } else { 1.0 };
        let inflow = f[i].1;
        let out = g * (own + inflow);
        f[i] = (own, inflow, out, aggregates);
        let p = usize::from(parent[i]);
        if p < n {
            f[p].1 += out;
            pending[p] -= 1;
            if pending[p] == 0 {
                ready.push(p);
            }
        }
    }
    f
}

/// The constants of one structure, or `None` when a load breaks (bw) (`limit`, bit: each UAV's
/// load, or with the shared scope the bits the fleet sends), a link
/// cannot be short enough for (colcons), or a battery cannot pay for it. Batteries are checked
/// on the UAV's energy; the objective's terms carry its energy weight `weights[i]`.
#[allow(clippy::too_many_arguments)]
fn constants(
    scene: &Scene,
    parent: &[u8; MAX_N],
    children: &[u8; MAX_N],
    sensors: u8,
    rho: &[f64; MAX_N],
    per_packet: &PacketEnergy,
    radio: &Radio,
    data_type: uavflow_model::DataType,
    batteries: &[Option<f64>],
    weights: &[f64],
    limit: f64,
) -> Option<Structure> {
    let n = scene.n;
    let l = per_packet.packet_bits;
    let f = flows(
        parent,
        sensors,
        children,
        data_type.gamma,
        data_type.sensing_rate,
        n,
    );
    let mut s = Structure {
        parent: *parent,
        sensors,
        fixed_j: [0.0; MAX_N],
        weight: [0.0; MAX_N],
        constant_j: 0.0,
        link_max: [f64::INFINITY; MAX_N],
        link_max_kept: [f64::INFINITY; MAX_N],
        cheap_j: 0.0,
    };
    // On the stack: this runs for every candidate sensor set of every forest.
    let mut regions = [base_region(scene, 0, None); MAX_N];
    for (i, region) in regions.iter_mut().enumerate().take(n) {
        *region = base_region(scene, i, (sensors >> i & 1 == 1).then_some(rho[i]));
    }
    // With the shared scope (bw) limits the bits the whole fleet sends, not each UAV's load.
    let shared = radio.shared_channel();
    let mut channel_bits = 0.0;
    for i in 0..n {
        if parent[i] == NO_LINK {
            continue;
        }
        let (own, inflow, out, aggregates) = f[i];
        channel_bits += l * out;
        if (shared && channel_bits > limit) || (!shared && l * (inflow + out) > limit) {
            return None;
        }
        let fixed =
            per_packet.local_j(own, inflow, aggregates) + radio.transmit_j_per_bit * l * out;
        let w = radio.amplifier_j_per_bit_m_beta * l * out;
        s.fixed_j[i] = weights[i] * fixed;
        s.weight[i] = weights[i] * w;
        s.constant_j += s.fixed_j[i];
        let p = usize::from(parent[i]);
        let least = if p < n {
            regions[i].gap_to(&regions[p]).max(scene.safety)
        } else {
            regions[i].gap_to_point(scene.base_of(p))
        };
        if p < n && least > scene.comm * (1.0 + 1e-12) {
            return None;
        }
        if let Some(e) = batteries[i] {
            // Half the checker's slack, as `Costs::battery_limit` of the backends.
            let kept = e + 0.5 * REL_TOL * e.abs().max(1.0);
            let loose = kept * (1.0 + 1e-12);
            if fixed > loose {
                return None;
            }
            if w > 0.0 {
                s.link_max[i] = ((loose - fixed) / w).powf(1.0 / scene.beta);
                s.link_max_kept[i] = ((kept - fixed).max(0.0) / w).powf(1.0 / scene.beta);
                if least > s.link_max[i] {
                    return None;
                }
            }
        }
        s.cheap_j += s.weight[i] * least.powf(scene.beta);
    }
    s.cheap_j += s.constant_j;
    Some(s)
}
