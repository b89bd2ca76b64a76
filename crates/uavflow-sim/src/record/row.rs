//! One trace row: everything the runner knows about one finished decision interval.

use serde::{Deserialize, Serialize};
use uavflow_mission::Record;
use uavflow_model::{Evaluation, Motion, Node, Plan, Problem};
use uavflow_solvers::Solution;

use super::lifetime::Depletion;

/// Where a link goes: another UAV or a base station, written as the snapshot writes it
/// (`{"uav": j}`, `"base"` for the one `base`, `{"base": k}` for base k of a `bases` list).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "LinkTargetText", into = "LinkTargetText")]
pub enum LinkTarget {
    /// UAV with this 0-based index.
    Uav(usize),
    /// The base station of a problem with one `base` (node n+1).
    Base,
    /// Base station k (0-based) of a problem with a `bases` list.
    ListedBase(usize),
}

impl LinkTarget {
    /// Whether the link goes into a base station (data delivered).
    pub fn is_base(self) -> bool {
        !matches!(self, LinkTarget::Uav(_))
    }

    /// The target of a link to `to` in `problem`, with the problem's spelling of bases.
    pub fn of(problem: &Problem, to: Node) -> LinkTarget {
        match to {
            Node::Uav(j) => LinkTarget::Uav(j),
            Node::Base(k) if problem.lists_bases() => LinkTarget::ListedBase(k),
            Node::Base(_) => LinkTarget::Base,
        }
    }

    /// The model's node of this target.
    pub fn node(self) -> Node {
        match self {
            LinkTarget::Uav(j) => Node::Uav(j),
            LinkTarget::Base => Node::Base(0),
            LinkTarget::ListedBase(k) => Node::Base(k),
        }
    }
}

/// The JSON shapes of a [`LinkTarget`].
#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum LinkTargetText {
    Word(String),
    Uav { uav: usize },
    Base { base: usize },
}

impl From<LinkTarget> for LinkTargetText {
    fn from(t: LinkTarget) -> LinkTargetText {
        match t {
            LinkTarget::Uav(uav) => LinkTargetText::Uav { uav },
            LinkTarget::Base => LinkTargetText::Word("base".into()),
            LinkTarget::ListedBase(base) => LinkTargetText::Base { base },
        }
    }
}

impl TryFrom<LinkTargetText> for LinkTarget {
    type Error = String;

    fn try_from(t: LinkTargetText) -> Result<LinkTarget, String> {
        match t {
            LinkTargetText::Word(w) if w == "base" => Ok(LinkTarget::Base),
            LinkTargetText::Word(w) => Err(format!(
                "a link goes to \"base\", {{\"uav\": j}} or {{\"base\": k}}, not {w:?}"
            )),
            LinkTargetText::Uav { uav } => Ok(LinkTarget::Uav(uav)),
            LinkTargetText::Base { base } => Ok(LinkTarget::ListedBase(base)),
        }
    }
}

/// One active link c_ijz = 1 of the applied plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinkRow {
    /// Sending UAV i (0-based).
    pub from: usize,
    /// Receiving node.
    pub to: LinkTarget,
    /// Data type z (0-based).
    pub data_type: usize,
    /// Flow lambda_ijz, packets per interval.
    pub packets: f64,
}

/// One UAV's motion over one interval (uavdyn), when the optimiser decides it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotionRow {
    /// Speed v_i, m/s.
    pub speed_mps: f64,
    /// Heading psi_i, rad.
    pub heading_rad: f64,
    /// End position x, m.
    pub end_x_m: f64,
    /// End position y, m.
    pub end_y_m: f64,
}

impl From<&Motion> for MotionRow {
    fn from(m: &Motion) -> MotionRow {
        MotionRow {
            speed_mps: m.speed_mps,
            heading_rad: m.heading_rad,
            end_x_m: m.end_position[0],
            end_y_m: m.end_position[1],
        }
    }
}

/// One UAV in one interval.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UavRow {
    /// Position x at the start of the interval, m.
    pub x_m: f64,
    /// Position y at the start of the interval, m.
    pub y_m: f64,
    /// Remaining energy e_i(k+1) after the interval, J (`None`: no battery limit).
    pub battery_j: Option<f64>,
    /// Total energy E_i, J.
    pub energy_j: f64,
    /// Sensing energy E^s_i, J.
    pub sense_j: f64,
    /// Processing energy E^p_i (o3), J.
    pub process_j: f64,
    /// Receiving energy E^r_i (o4), J.
    pub receive_j: f64,
    /// Transmitting energy E^t_i (o5), J.
    pub transmit_j: f64,
    /// Bits sent plus received from UAVs, the left side of (bw), bit.
    pub load_bits: f64,
    /// Energy of this UAV in the baseline plan at the same state, J.
    pub baseline_j: f64,
    /// Data types the UAV senses.
    pub sensor: Vec<usize>,
    /// Data types the UAV relays.
    pub relay: Vec<usize>,
    /// Data types the UAV aggregates (a_iz = 1).
    pub aggregator: Vec<usize>,
    /// The UAV's motion, when the optimiser decides it (energies are then at its end position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<MotionRow>,
}

/// Status and solver name of an interval whose decision the mission made itself (a rule or a
/// protocol, re-checked by the model like a solver's plan).
pub const RULE: &str = "rule";

/// One finished decision interval.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceRow {
    /// Decision interval k (0-based).
    pub interval: usize,
    /// Mission time at the start of the interval, t_k, s.
    pub time_s: f64,
    /// Solver status: `optimal` or `feasible`, or `rule` when the mission decided itself.
    pub status: String,
    /// Backend name (`rule` when the mission decided itself).
    pub solver: String,
    /// Number of data types m.
    pub data_types: usize,
    /// Total energy sum_i E_i of the applied plan, J.
    pub energy_j: f64,
    /// Total energy of the baseline plan (every sensor straight to the base) at the same state, J.
    pub baseline_j: f64,
    /// energy_j / baseline_j (dimensionless).
    pub normalised: f64,
    /// Whether the baseline plan itself satisfies every constraint ((bw), battery).
    pub baseline_feasible: bool,
    /// Proven lower bound on the interval's optimal objective sum_i w_i E_i (its optimal
    /// energy unless the problem has energy weights, as under `optimal-lifetime`), J.
    pub bound_j: Option<f64>,
    /// Wall-clock time of the solve, s (the only field that differs between identical runs).
    pub solve_s: f64,
    /// Search nodes the backend explored.
    pub nodes: u64,
    /// Per UAV, indexed by UAV.
    pub uavs: Vec<UavRow>,
    /// Active links of the applied plan.
    pub links: Vec<LinkRow>,
    /// The mission's own columns of this interval, in the order it declared them.
    #[serde(default, skip_serializing_if = "Record::is_empty")]
    pub mission: Record,
    /// The UAVs found out of energy while this interval was decided, in order (each then set to
    /// 0 J and the interval decided again without it).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub depleted: Vec<Depletion>,
}

/// What the runner hands to [`TraceRow::new`] for one interval.
pub(crate) struct IntervalRecord<'a> {
    pub interval: usize,
    pub time_s: f64,
    /// Start positions of the interval, m.
    pub start: &'a [[f64; 2]],
    /// The problem the plan was checked against (end positions for a motion interval).
    pub problem: &'a Problem,
    pub motion: Option<&'a [Motion]>,
    pub mission: Record,
    pub plan: &'a Plan,
    pub evaluation: &'a Evaluation,
    pub baseline: &'a Evaluation,
    /// The solver's answer, or `None` when the mission made the decision itself (a rule).
    pub solution: Option<&'a Solution>,
    pub batteries_after_j: &'a [Option<f64>],
}

impl TraceRow {
    /// The row of one finished interval.
    pub(crate) fn new(r: IntervalRecord<'_>) -> TraceRow {
        let n = r.problem.n();
        let roles = r.plan.roles(n, r.problem.m());
        let uavs = (0..n)
            .map(|i| {
                let e = &r.evaluation.uavs[i];
                UavRow {
                    x_m: r.start[i][0],
                    y_m: r.start[i][1],
                    battery_j: r.batteries_after_j.get(i).copied().flatten(),
                    energy_j: e.energy_j,
                    sense_j: e.sense_j,
                    process_j: e.process_j,
                    receive_j: e.receive_j,
                    transmit_j: e.transmit_j,
                    load_bits: e.load_bits,
                    baseline_j: r.baseline.uavs.get(i).map_or(0.0, |b| b.energy_j),
                    sensor: roles[i].sensor.clone(),
                    relay: roles[i].relay.clone(),
                    aggregator: roles[i].aggregator.clone(),
                    motion: r.motion.and_then(|m| m.get(i)).map(MotionRow::from),
                }
            })
            .collect();
        let links = r
            .plan
            .links
            .iter()
            .map(|l| LinkRow {
                from: l.from,
                to: LinkTarget::of(r.problem, l.to),
                data_type: l.data_type,
                packets: l.packets,
            })
            .collect();
        let (status, solver, bound_j, seconds, nodes) = match r.solution {
            Some(s) => (
                s.status().as_str().to_string(),
                s.solver().to_string(),
                s.bound_j(),
                s.stats().seconds,
                s.stats().nodes,
            ),
            None => (RULE.to_string(), RULE.to_string(), None, 0.0, 0),
        };
        TraceRow {
            interval: r.interval,
            time_s: r.time_s,
            status,
            solver,
            data_types: r.problem.m(),
            energy_j: r.evaluation.energy_j,
            baseline_j: r.baseline.energy_j,
            normalised: normalised(r.evaluation.energy_j, r.baseline.energy_j),
            baseline_feasible: r.baseline.is_feasible(),
            bound_j,
            solve_s: seconds,
            nodes,
            uavs,
            links,
            mission: r.mission,
            depleted: Vec::new(),
        }
    }

    /// Whether UAV `i` aggregates at least one data type in this interval.
    pub fn aggregates(&self, i: usize) -> bool {
        self.uavs.get(i).is_some_and(|u| !u.aggregator.is_empty())
    }
}

/// energy / baseline, 1 when both are zero (dimensionless).
pub fn normalised(energy_j: f64, baseline_j: f64) -> f64 {
    if baseline_j > 0.0 {
        energy_j / baseline_j
    } else if energy_j == 0.0 {
        1.0
    } else {
        f64::INFINITY
    }
}
