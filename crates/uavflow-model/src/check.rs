//! The plan checker: recomputes every flow and energy from a plan's links and verifies each
//! constraint of the paper, reporting violations as typed values.

use std::fmt;

use crate::energy::UavEnergy;
use crate::flow::TypeFlows;
use crate::plan::Plan;
use crate::scenario::{Node, Problem, Sensing};

/// Relative tolerance of every comparison in the checker (flows, loads, energies): a value may
/// exceed its limit by `REL_TOL * max(1, |limit|)` in the limit's own unit.
pub const REL_TOL: f64 = 1e-9;

/// Whether `value` exceeds `limit` beyond the checker's tolerance.
pub(crate) fn exceeds(value: f64, limit: f64) -> bool {
    value > limit + REL_TOL * limit.abs().max(1.0)
}

fn differs(a: f64, b: f64) -> bool {
    (a - b).abs() > REL_TOL * a.abs().max(b.abs()).max(1.0)
}

/// A constraint of the interval problem, with the paper's label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Constraint {
    /// The plan's vectors do not match the problem's sizes or use indices that do not exist.
    PlanShape,
    /// Fixed sensors c_0iz = C_i of mapping (sensorAss).
    SensorAssignment,
    /// Only UAVs within sensing range may sense (srange).
    SensingRange,
    /// Minimum information contribution pi >= pi_min (infocon).
    InfoContribution,
    /// Every data type has a sensor (c1).
    C1Sensor,
    /// Every data type has a link into some base station (c2).
    C2LinkToBase,
    /// At most one outgoing link per UAV and data type (c3).
    C3SingleOutLink,
    /// No self links (c4).
    C4NoSelfLink,
    /// A link exists exactly when it carries data, and carries at most |G_z| lambda_bar_z (c7).
    C7LinkFlow,
    /// a_iz = 1 exactly when the in-degree, own sensing counted, exceeds one (ai).
    Ai,
    /// Outflow equals inflow, times gamma_z at an aggregator (3a).
    FlowConservation,
    /// Bits sent plus received per UAV at most B h (bw).
    Bandwidth,
    /// Bits sent by the whole fleet over its one shared channel at most B h (the `shared`
    /// bandwidth scope of (bw)).
    SharedBandwidth,
    /// Remaining energy e_i - E_i at least zero (eupdate).
    Battery,
    /// Every sensed packet reaches the base station (the project's fix of defect 1; no cycles).
    Delivery,
    /// The end position is where constant speed and heading take the UAV (uavdyn).
    Dynamics,
    /// Speed within [v_min, v_max] (yawcons).
    Speed,
    /// Every pair of UAVs between r_safe and r_c apart at the end positions (colcons).
    Separation,
}

impl Constraint {
    /// The paper's label of the constraint, such as `(bw)`.
    pub fn label(self) -> &'static str {
        match self {
            Constraint::PlanShape => "(shape)",
            Constraint::SensorAssignment => "(sensorAss)",
            Constraint::SensingRange => "(srange)",
            Constraint::InfoContribution => "(infocon)",
            Constraint::C1Sensor => "(c1)",
            Constraint::C2LinkToBase => "(c2)",
            Constraint::C3SingleOutLink => "(c3)",
            Constraint::C4NoSelfLink => "(c4)",
            Constraint::C7LinkFlow => "(c7)",
            Constraint::Ai => "(ai)",
            Constraint::FlowConservation => "(3a)",
            Constraint::Bandwidth => "(bw)",
            Constraint::SharedBandwidth => "(bw-shared)",
            Constraint::Battery => "(eupdate)",
            Constraint::Delivery => "(delivery)",
            Constraint::Dynamics => "(uavdyn)",
            Constraint::Speed => "(yawcons)",
            Constraint::Separation => "(colcons)",
        }
    }
}

/// One broken constraint: where, by how much, and in words.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// The constraint that is broken.
    pub constraint: Constraint,
    /// The UAV concerned (0-based), if the constraint is per UAV.
    pub uav: Option<usize>,
    /// The data type concerned (0-based), if the constraint is per type.
    pub data_type: Option<usize>,
    /// By how much the constraint is broken, in `unit`.
    pub amount: f64,
    /// Unit of `amount`: "bit", "J", "packets", "links" or "" (dimensionless).
    pub unit: &'static str,
    /// What is wrong, in words.
    pub message: String,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.constraint.label())?;
        if let Some(i) = self.uav {
            write!(f, " UAV {i}")?;
        }
        if let Some(z) = self.data_type {
            write!(f, " type {z}")?;
        }
        write!(f, ": {}", self.message)
    }
}

/// Whether data must reach the base station.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DeliveryRule {
    /// Every stream ends at the base: cycles are violations (the project's model).
    #[default]
    Required,
    /// The paper as written: only (c1)-(3a) as printed, so data may circulate in a cycle and
    /// never arrive. For reproducing defect 1 only.
    PaperLiteralAllowsDataLoss,
}

/// Options of the checker.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CheckOptions {
    /// Whether delivery to the base is required (default) or the paper's literal constraints apply.
    pub delivery: DeliveryRule,
}

/// What the checker found: energies recomputed from the links, and every violation.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Energy and load per UAV, recomputed from the plan's links.
    pub uavs: Vec<UavEnergy>,
    /// Total energy sum_i E_i, J.
    pub energy_j: f64,
    /// The objective sum_i w_i E_i with the problem's energy weights, J (equal to `energy_j`
    /// bit for bit when every weight is 1).
    pub objective_j: f64,
    /// Bits sent over every link by every UAV, sum_i sum_z sum_j L lambda_ijz (bit): the left
    /// side of (bw) with the shared bandwidth scope.
    pub channel_bits: f64,
    /// Every violated constraint; empty for a feasible plan.
    pub violations: Vec<Violation>,
}

impl Evaluation {
    /// True when the plan satisfies every constraint.
    pub fn is_feasible(&self) -> bool {
        self.violations.is_empty()
    }
}

/// Checks `plan` against `problem` with the project's model (delivery required).
pub fn evaluate(problem: &Problem, plan: &Plan) -> Evaluation {
    evaluate_with(problem, plan, &CheckOptions::default())
}

fn list(types: &[usize]) -> String {
    let v: Vec<String> = types.iter().map(|z| z.to_string()).collect();
    format!("[{}]", v.join(", "))
}

/// Checks `plan` against `problem`: recomputes every flow from the links alone, compares it
/// with the flows the plan claims, and verifies (sensorAss)/(srange)/(infocon), (c1)-(c4),
/// (c7), (ai), (3a), (bw) (per UAV, or (bw-shared) for the fleet's channel), the battery limit and (unless `options` says otherwise) delivery.
pub fn evaluate_with(problem: &Problem, plan: &Plan, options: &CheckOptions) -> Evaluation {
    let (n, m) = (problem.n(), problem.m());
    let mut violations = Vec::new();
    let mut v = |constraint, uav, data_type, amount, unit, message: String| {
        violations.push(Violation {
            constraint,
            uav,
            data_type,
            amount,
            unit,
            message,
        })
    };
    // Shape first: nothing else can be checked on vectors of the wrong size.
    let mut shape_ok = true;
    if plan.sensors.len() != n || plan.aggregators.len() != n {
        v(
            Constraint::PlanShape,
            None,
            None,
            0.0,
            "",
            format!(
                "plan lists sensors for {} and aggregators for {} UAVs, the problem has {n}",
                plan.sensors.len(),
                plan.aggregators.len()
            ),
        );
        shape_ok = false;
    }
    for (i, types) in plan.sensors.iter().chain(&plan.aggregators).enumerate() {
        if let Some(&z) = types.iter().find(|&&z| z >= m) {
            v(
                Constraint::PlanShape,
                Some(i % n.max(1)),
                Some(z),
                0.0,
                "",
                format!("data type {z} does not exist (there are {m})"),
            );
            shape_ok = false;
        }
    }
    for l in &plan.links {
        let bad_to = match l.to {
            Node::Uav(j) => j >= n,
            Node::Base(k) => k >= problem.n_bases(),
        };
        if l.from >= n || bad_to || l.data_type >= m || !l.packets.is_finite() || l.packets < 0.0 {
            v(
                Constraint::PlanShape,
                None,
                None,
                0.0,
                "",
                format!(
                    "link from UAV {} to {} of type {} with {} packets refers to a node or type \
                     that does not exist, or has a negative or non-finite flow",
                    l.from, l.to, l.data_type, l.packets
                ),
            );
            shape_ok = false;
        }
    }
    if !shape_ok {
        return Evaluation {
            uavs: vec![UavEnergy::default(); n],
            energy_j: 0.0,
            objective_j: 0.0,
            channel_bits: 0.0,
            violations,
        };
    }

    // Sensors: (sensorAss) in mapping; (srange) and (infocon) in sensor choice.
    match problem.sensing() {
        Sensing::Fixed(fixed) => {
            for (i, fixed_i) in fixed.iter().enumerate() {
                let mut s = plan.sensors[i].clone();
                s.sort_unstable();
                s.dedup();
                if s != *fixed_i {
                    v(
                        Constraint::SensorAssignment,
                        Some(i),
                        None,
                        0.0,
                        "",
                        format!(
                            "senses {} but the snapshot fixes {}",
                            list(&s),
                            list(fixed_i)
                        ),
                    );
                }
            }
        }
        Sensing::Choice(choice) => {
            let mut info = 0.0;
            for i in 0..n {
                for &z in &plan.sensors[i] {
                    if z != 0 {
                        v(
                            Constraint::SensorAssignment,
                            Some(i),
                            Some(z),
                            0.0,
                            "",
                            "sensor choice allows data type 0 only".into(),
                        );
                    } else if !choice.eligible[i] {
                        v(
                            Constraint::SensingRange,
                            Some(i),
                            Some(0),
                            0.0,
                            "",
                            "senses but is not eligible (outside sensing range)".into(),
                        );
                    }
                }
                if plan.sensors[i].contains(&0) {
                    info += choice.info_gain[i];
                }
            }
            if exceeds(choice.min_info, info) {
                v(
                    Constraint::InfoContribution,
                    None,
                    Some(0),
                    choice.min_info - info,
                    "",
                    format!(
                        "chosen sensors contribute {info:.6}, at least {} is required",
                        choice.min_info
                    ),
                );
            }
        }
    }

    // Links: (c3) one outgoing link per UAV and type, (c4) no self links.
    let mut out_links = vec![0u32; n * m];
    let mut claimed = vec![0.0; n * m];
    for l in &plan.links {
        let k = l.data_type * n + l.from;
        out_links[k] += 1;
        if out_links[k] == 1 {
            claimed[k] = l.packets;
        }
        if l.to == Node::Uav(l.from) {
            v(
                Constraint::C4NoSelfLink,
                Some(l.from),
                Some(l.data_type),
                1.0,
                "links",
                "sends to itself".into(),
            );
        }
    }
    for (k, &c) in out_links.iter().enumerate() {
        if c > 1 {
            v(
                Constraint::C3SingleOutLink,
                Some(k % n),
                Some(k / n),
                f64::from(c - 1),
                "links",
                format!("has {c} outgoing links of one type, at most 1 is allowed"),
            );
        }
    }

    let routing = plan.routing(n, m);
    let radio = problem.radio();
    let mut uavs = vec![UavEnergy::default(); n];
    let mut channel_bits = 0.0;
    let mut sensed = vec![false; n];
    for z in 0..m {
        let dt = problem.data_types()[z];
        for (s, types) in sensed.iter_mut().zip(&plan.sensors) {
            *s = types.contains(&z);
        }
        if !sensed.iter().any(|&s| s) {
            v(
                Constraint::C1Sensor,
                None,
                Some(z),
                1.0,
                "sensors",
                "no UAV senses this data type".into(),
            );
            continue;
        }
        let parent = routing.of_type(z);
        let flows = TypeFlows::recompute(parent, &sensed, &dt);
        // Flows used for energy: recomputed where the links determine them, claimed on cycles.
        let mut inflow = flows.inflow.clone();
        for i in 0..n {
            if !flows.resolved[i] {
                if let Some(Node::Uav(j)) = parent[i] {
                    inflow[j] += claimed[z * n + i];
                }
            }
        }
        let mut reported_cycle = vec![false; n];
        let cap = problem.max_sensors(z) as f64 * dt.sensing_rate;
        if !parent.iter().any(|p| matches!(p, Some(Node::Base(_)))) {
            v(
                Constraint::C2LinkToBase,
                None,
                Some(z),
                1.0,
                "links",
                "no UAV sends this data type to a base station".into(),
            );
        }
        for i in 0..n {
            let own = if sensed[i] { dt.sensing_rate } else { 0.0 };
            let holds = sensed[i] || flows.in_degree[i] > 0;
            let aggregates = flows.aggregates(i);
            let g = if aggregates { dt.gamma } else { 1.0 };
            let expected = g * (own + inflow[i]);
            let out = if flows.resolved[i] {
                flows.outflow[i]
            } else {
                claimed[z * n + i]
            };
            match parent[i] {
                None if holds => v(
                    Constraint::FlowConservation,
                    Some(i),
                    Some(z),
                    expected,
                    "packets",
                    format!("holds {expected:.6} packets but has no outgoing link to send them on"),
                ),
                None => {}
                Some(to) => {
                    if !holds {
                        v(
                            Constraint::C7LinkFlow,
                            Some(i),
                            Some(z),
                            claimed[z * n + i],
                            "packets",
                            format!("has a link to {to} but neither senses nor receives this type"),
                        );
                    }
                    if differs(claimed[z * n + i], expected) {
                        v(
                            Constraint::FlowConservation,
                            Some(i),
                            Some(z),
                            (claimed[z * n + i] - expected).abs(),
                            "packets",
                            format!(
                                "link to {to} claims {} packets, the links imply {expected:.6}",
                                claimed[z * n + i]
                            ),
                        );
                    }
                    if exceeds(out, cap) {
                        v(
                            Constraint::C7LinkFlow,
                            Some(i),
                            Some(z),
                            out - cap,
                            "packets",
                            format!("sends {out:.6} packets, above |G_z| lambda_bar_z = {cap}"),
                        );
                    }
                    channel_bits += radio.packet_bits * out;
                    uavs[i].add_type(
                        radio,
                        own,
                        inflow[i],
                        out,
                        problem.tx_j_per_bit(i, to),
                        aggregates,
                    );
                }
            }
            if parent[i].is_none() && holds {
                // No link: the UAV still senses, receives and (maybe) processes.
                uavs[i].add_type(radio, own, inflow[i], 0.0, 0.0, aggregates);
            }
            if plan.aggregators[i].contains(&z) != aggregates {
                v(
                    Constraint::Ai,
                    Some(i),
                    Some(z),
                    1.0,
                    "",
                    format!(
                        "plan says a_iz = {}, in-degree {} (own sensing counted) implies a_iz = {}",
                        u8::from(!aggregates),
                        flows.in_degree[i],
                        u8::from(aggregates)
                    ),
                );
            }
            if !flows.resolved[i]
                && !reported_cycle[i]
                && options.delivery == DeliveryRule::Required
            {
                // Walk the cycle through i once, summing what enters it and never leaves.
                let mut cycle = vec![i];
                let mut lost = 0.0;
                let mut k = i;
                loop {
                    reported_cycle[k] = true;
                    lost += if sensed[k] { dt.sensing_rate } else { 0.0 } + flows.inflow[k];
                    match parent[k] {
                        Some(Node::Uav(j)) if j != i && !reported_cycle[j] => {
                            cycle.push(j);
                            k = j;
                        }
                        _ => break,
                    }
                }
                let path: Vec<String> = cycle
                    .iter()
                    .chain(std::iter::once(&i))
                    .map(|c| c.to_string())
                    .collect();
                v(
                    Constraint::Delivery,
                    Some(i),
                    Some(z),
                    lost,
                    "packets",
                    format!(
                        "{lost:.6} packets per interval circulate in the cycle {} and never reach the base",
                        path.join(" -> ")
                    ),
                );
            }
        }
    }

    let capacity = radio.capacity_bits();
    let shared = radio.shared_channel();
    if shared && exceeds(channel_bits, capacity) {
        v(
            Constraint::SharedBandwidth,
            None,
            None,
            channel_bits - capacity,
            "bit",
            format!(
                "the fleet sends {channel_bits:.0} bit over its shared channel, B*h = \
                 {capacity:.0} bit"
            ),
        );
    }
    for (i, e) in uavs.iter().enumerate() {
        if !shared && exceeds(e.load_bits, capacity) {
            v(
                Constraint::Bandwidth,
                Some(i),
                None,
                e.load_bits - capacity,
                "bit",
                format!(
                    "sends and receives {:.0} bit, B*h = {capacity:.0} bit",
                    e.load_bits
                ),
            );
        }
        if let Some(b) = problem.uavs()[i].battery_j {
            if exceeds(e.energy_j, b) {
                v(
                    Constraint::Battery,
                    Some(i),
                    None,
                    e.energy_j - b,
                    "J",
                    format!(
                        "spends {:.6e} J with {b:.6e} J left in its battery",
                        e.energy_j
                    ),
                );
            }
        }
    }
    let energy_j = uavs.iter().map(|e| e.energy_j).sum();
    let objective_j = problem.objective_of(uavs.iter().map(|e| e.energy_j));
    Evaluation {
        uavs,
        energy_j,
        objective_j,
        channel_bits,
        violations,
    }
}
