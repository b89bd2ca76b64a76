//! Builds the exact MILP of one decision interval from a validated problem.
//!
//! Variables (UAV i, target j a UAV or a base, type z): c_ijz links, lambda_ijz flows (one pair
//! per base when the problem has several, so the solvers that read this model solve it without
//! the reduction to the nearest base),
//! a_iz aggregator flags, w_iz = a_iz T_iz (the exact linear form of aggregator times entering
//! data), s_i sensor choice (tracking only), and the delivery variables. Row names start with
//! the paper's label: `c1`, `c2`, `c3`, `c7` (link-flow coupling, including the structural
//! "a link exists iff its UAV holds data" rows `c7own`, `c7fwd`, `c7hold`), `ai1`/`ai2`, `agg1`-`agg3`
//! (the product w = a T), `eq3a` ((3a); LP names cannot start with a digit), `bw` (or one row `bwshared` for the
//! shared bandwidth scope), `eupdate`, `infocon`, and `deliv` (no cycles).

use uavflow_model::{Node, Problem, Sensing};

use crate::bounds::flow_bounds;
use crate::milp::{Milp, VarId, VarKind};

/// How delivery to the base (no cycles) is enforced, or not.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Delivery {
    /// Ordering potentials p_iz in [0, n-1] with lifted Miller-Tucker-Zemlin rows
    /// p_i - p_j + n c_ij + (n-2) c_ji <= n-1 per type (the default: see docs/model.md for the
    /// measured comparison).
    #[default]
    Potentials,
    /// A single-commodity flow per type: every UAV holding data injects one unit, which must
    /// drain to the base along active links.
    SingleCommodityFlow,
    /// The paper's formulation as written: no delivery rows, (c7) with its epsilon lower bound.
    /// Admits plans whose data circulates in a cycle and never arrives (model.md, defect 1).
    PaperLiteralAllowsDataLoss,
}

/// Options of the formulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FormulationOptions {
    /// How delivery is enforced.
    pub delivery: Delivery,
}

/// Where each decision of the interval lives in the MILP.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Index {
    pub(crate) n: usize,
    pub(crate) m: usize,
    /// Number of base stations K.
    pub(crate) bases: usize,
    /// c_ijz, at `(z * n + i) * (n + K) + j` with j = n + k base k; `None` for j = i.
    pub(crate) c: Vec<Option<VarId>>,
    /// lambda_ijz, same layout as `c`.
    pub(crate) lam: Vec<Option<VarId>>,
    /// a_iz at `z * n + i`.
    pub(crate) a: Vec<VarId>,
    /// s_i, present for eligible UAVs in sensor-choice mode.
    pub(crate) s: Vec<Option<VarId>>,
    /// w_iz = a_iz T_iz at `z * n + i`.
    pub(crate) w: Vec<VarId>,
    /// Ordering potential p_iz at `z * n + i` ([`Delivery::Potentials`]).
    pub(crate) p: Vec<Option<VarId>>,
    /// Delivery commodity flow f_ijz, layout of `c` ([`Delivery::SingleCommodityFlow`]).
    pub(crate) f: Vec<Option<VarId>>,
}

impl Index {
    pub(crate) fn link(&self, i: usize, j: usize, z: usize) -> usize {
        (z * self.n + i) * (self.n + self.bases) + j
    }

    /// The node of target column `j`: UAV j for j < n, base j - n otherwise.
    pub(crate) fn node(&self, j: usize) -> Node {
        node_of(self.n, j)
    }

    /// The column of node `to` (a UAV's index, or n + k for base k).
    pub(crate) fn column(&self, to: Node) -> usize {
        match to {
            Node::Uav(j) => j,
            Node::Base(k) => self.n + k,
        }
    }
}

/// The MILP of one interval with the index needed to decode its solutions.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalMilp {
    /// The program, minimising total energy in J.
    pub milp: Milp,
    pub(crate) index: Index,
    pub(crate) options: FormulationOptions,
}

impl IntervalMilp {
    /// The options it was built with.
    pub fn options(&self) -> FormulationOptions {
        self.options
    }
}

/// The node of target column `j` of a fleet of `n`: UAV j for j < n, base j - n otherwise.
fn node_of(n: usize, j: usize) -> Node {
    if j < n {
        Node::Uav(j)
    } else {
        Node::Base(j - n)
    }
}

/// The name of target column `j` in variable and row names: `u{j}`, `base` (one base) or
/// `b{k}` (base k of several).
fn node_name(n: usize, bases: usize, j: usize) -> String {
    if j < n {
        format!("u{j}")
    } else if bases == 1 {
        "base".into()
    } else {
        format!("b{}", j - n)
    }
}

/// Whether UAV i senses type z: a constant (fixed sensors) or the variable s_i (sensor choice).
#[derive(Clone, Copy)]
enum Own {
    Never,
    Always,
    Chosen(VarId),
}

impl Own {
    /// Adds `coef * own_indicator` to `terms`, returning the constant part (`coef` or 0).
    fn add(self, terms: &mut Vec<(VarId, f64)>, coef: f64) -> f64 {
        match self {
            Own::Never => 0.0,
            Own::Always => coef,
            Own::Chosen(s) => {
                terms.push((s, coef));
                0.0
            }
        }
    }
}

/// Builds the interval MILP of `problem`.
pub fn build(problem: &Problem, options: &FormulationOptions) -> IntervalMilp {
    let (n, m) = (problem.n(), problem.m());
    let nb = problem.n_bases();
    // Target columns: the n UAVs, then the K bases.
    let width = n + nb;
    let radio = problem.radio();
    let l = radio.packet_bits;
    let literal = options.delivery == Delivery::PaperLiteralAllowsDataLoss;
    let mut milp = Milp::default();
    let mut index = Index {
        n,
        m,
        bases: nb,
        c: vec![None; n * width * m],
        lam: vec![None; n * width * m],
        a: Vec::with_capacity(n * m),
        s: vec![None; n],
        w: Vec::with_capacity(n * m),
        p: vec![None; n * m],
        f: vec![None; n * width * m],
    };
    let name = |j: usize| node_name(n, nb, j);

    // Sensor choice s_i (tracking) or fixed sensing (mapping): sensing energy eps_s L lambda_bar.
    let mut own = vec![Own::Never; n * m];
    match problem.sensing() {
        Sensing::Fixed(types) => {
            for (i, list) in types.iter().enumerate() {
                for &z in list {
                    own[z * n + i] = Own::Always;
                    milp.add_objective_constant(
                        problem.energy_weight(i)
                            * (radio.sense_j_per_bit * l * problem.data_types()[z].sensing_rate),
                    );
                }
            }
        }
        Sensing::Choice(choice) => {
            let rate = problem.data_types()[0].sensing_rate;
            for (i, &eligible) in choice.eligible.iter().enumerate() {
                if eligible {
                    let s = milp.add_var(
                        format!("s_u{i}"),
                        VarKind::Binary,
                        0.0,
                        1.0,
                        problem.energy_weight(i) * (radio.sense_j_per_bit * l * rate),
                    );
                    index.s[i] = Some(s);
                    own[i] = Own::Chosen(s);
                }
            }
            let all: Vec<(VarId, f64)> = index.s.iter().flatten().map(|&s| (s, 1.0)).collect();
            milp.add_ge("c1_z0".into(), all, 1.0);
            let info: Vec<(VarId, f64)> = index
                .s
                .iter()
                .enumerate()
                .filter_map(|(i, s)| s.map(|s| (s, choice.info_gain[i])))
                .collect();
            milp.add_ge("infocon".into(), info, choice.min_info);
        }
    }

    // Links and flows: lambda_ijz costs (eps_t + eps_rf d^beta) L to send and eps_r L to
    // receive when j is a UAV.
    for z in 0..m {
        for i in 0..n {
            let b = flow_bounds(problem, i, z, literal);
            for j in 0..width {
                if j == i {
                    continue;
                }
                let to = node_of(n, j);
                let tag = format!("u{i}_{}_z{z}", name(j));
                let k = index.link(i, j, z);
                index.c[k] = Some(milp.add_var(format!("c_{tag}"), VarKind::Binary, 0.0, 1.0, 0.0));
                // Weighted: the sender's w_i on transmitting, the receiver's w_j on receiving.
                let rx = if j < n {
                    problem.energy_weight(j) * radio.receive_j_per_bit
                } else {
                    0.0
                };
                index.lam[k] = Some(milp.add_var(
                    format!("lam_{tag}"),
                    VarKind::Continuous,
                    0.0,
                    b.link,
                    (problem.energy_weight(i) * problem.tx_j_per_bit(i, to) + rx) * l,
                ));
            }
        }
    }
    let (c_ids, lam_ids) = (index.c.clone(), index.lam.clone());
    let link = |i: usize, j: usize, z: usize| (z * n + i) * width + j;
    let c = |i: usize, j: usize, z: usize| c_ids[link(i, j, z)].expect("link variable");
    let lam = |i: usize, j: usize, z: usize| lam_ids[link(i, j, z)].expect("flow variable");

    let mut w_ids = vec![VarId(0); n * m];
    let mut a_ids = vec![VarId(0); n * m];
    for z in 0..m {
        for i in 0..n {
            let b = flow_bounds(problem, i, z, literal);
            a_ids[z * n + i] = milp.add_var(format!("a_u{i}_z{z}"), VarKind::Binary, 0.0, 1.0, 0.0);
            w_ids[z * n + i] = milp.add_var(
                format!("w_u{i}_z{z}"),
                VarKind::Continuous,
                0.0,
                b.entering,
                problem.energy_weight(i) * (radio.process_j_per_bit * l),
            );
        }
    }
    index.a = a_ids.clone();
    index.w = w_ids.clone();

    for z in 0..m {
        let dt = problem.data_types()[z];
        for i in 0..n {
            let b = flow_bounds(problem, i, z, literal);
            let o = own[z * n + i];
            let a = a_ids[z * n + i];
            let w = w_ids[z * n + i];
            let outs: Vec<VarId> = (0..width).filter(|&j| j != i).map(|j| c(i, j, z)).collect();
            let ins: Vec<VarId> = (0..n).filter(|&k| k != i).map(|k| c(k, i, z)).collect();
            let out_flow: Vec<VarId> = (0..width)
                .filter(|&j| j != i)
                .map(|j| lam(i, j, z))
                .collect();
            let in_flow: Vec<VarId> = (0..n).filter(|&k| k != i).map(|k| lam(k, i, z)).collect();

            // (c3) at most one outgoing link per UAV and type.
            milp.add_le(
                format!("c3_u{i}_z{z}"),
                outs.iter().map(|&v| (v, 1.0)).collect(),
                1.0,
            );

            // (c7) lambda_ijz <= U_z c_ijz, and in the literal model lambda_ijz >= eps c_ijz.
            for j in (0..width).filter(|&j| j != i) {
                let tag = format!("u{i}_{}_z{z}", name(j));
                milp.add_le(
                    format!("c7_{tag}"),
                    vec![(lam(i, j, z), 1.0), (c(i, j, z), -b.link)],
                    0.0,
                );
                if literal {
                    let eps = 1e-6 * dt.sensing_rate;
                    milp.add_ge(
                        format!("c7lo_{tag}"),
                        vec![(lam(i, j, z), 1.0), (c(i, j, z), -eps)],
                        0.0,
                    );
                }
            }
            if !literal {
                // (c7), structural: a UAV holding data of z (own sensing or an incoming link)
                // has an outgoing link of z, and one holding none has none.
                let mut t: Vec<(VarId, f64)> = outs.iter().map(|&v| (v, 1.0)).collect();
                let k = o.add(&mut t, -1.0);
                if !matches!(o, Own::Never) {
                    milp.add_ge(format!("c7own_u{i}_z{z}"), t, -k);
                }
                for (&cin, kk) in ins.iter().zip((0..n).filter(|&k| k != i)) {
                    let mut t: Vec<(VarId, f64)> = outs.iter().map(|&v| (v, 1.0)).collect();
                    t.push((cin, -1.0));
                    milp.add_ge(format!("c7fwd_u{kk}_u{i}_z{z}"), t, 0.0);
                }
                let mut t: Vec<(VarId, f64)> = outs.iter().map(|&v| (v, 1.0)).collect();
                t.extend(ins.iter().map(|&v| (v, -1.0)));
                let k = o.add(&mut t, -1.0);
                milp.add_le(format!("c7hold_u{i}_z{z}"), t, -k);
            }

            // (ai): a_iz = 1 iff in-degree (own sensing counted) exceeds one.
            let mut t: Vec<(VarId, f64)> = ins.iter().map(|&v| (v, 1.0)).collect();
            t.push((a, 1.0 - n as f64));
            let k = o.add(&mut t, 1.0);
            milp.add_le(format!("ai1_u{i}_z{z}"), t, 1.0 - k);
            let mut t: Vec<(VarId, f64)> = ins.iter().map(|&v| (v, -1.0)).collect();
            t.push((a, 2.0));
            let k = o.add(&mut t, -1.0);
            milp.add_le(format!("ai2_u{i}_z{z}"), t, -k);

            // w_iz = a_iz T_iz exactly, T_iz = lambda_bar own_iz + sum_k lambda_kiz <= M_iz.
            let big_m = b.entering;
            milp.add_le(format!("agg1_u{i}_z{z}"), vec![(w, 1.0), (a, -big_m)], 0.0);
            let mut t: Vec<(VarId, f64)> = vec![(w, 1.0)];
            t.extend(in_flow.iter().map(|&v| (v, -1.0)));
            let k = o.add(&mut t, -dt.sensing_rate);
            milp.add_le(format!("agg2_u{i}_z{z}"), t, -k);
            let mut t: Vec<(VarId, f64)> = vec![(w, 1.0), (a, -big_m)];
            t.extend(in_flow.iter().map(|&v| (v, -1.0)));
            let k = o.add(&mut t, -dt.sensing_rate);
            milp.add_ge(format!("agg3_u{i}_z{z}"), t, -big_m - k);

            // (3a): sum_j lambda_ijz = T_iz - (1 - gamma_z) w_iz.
            let mut t: Vec<(VarId, f64)> = out_flow.iter().map(|&v| (v, 1.0)).collect();
            t.extend(in_flow.iter().map(|&v| (v, -1.0)));
            t.push((w, 1.0 - dt.gamma));
            let k = o.add(&mut t, -dt.sensing_rate);
            milp.add_eq(format!("eq3a_u{i}_z{z}"), t, -k);
        }

        // (c2): some UAV sends type z to some base.
        milp.add_ge(
            format!("c2_z{z}"),
            (0..n)
                .flat_map(|i| (n..width).map(move |j| (i, j)))
                .map(|(i, j)| (c(i, j, z), 1.0))
                .collect(),
            1.0,
        );

        match options.delivery {
            Delivery::Potentials => {
                let p: Vec<VarId> = (0..n)
                    .map(|i| {
                        milp.add_var(
                            format!("p_u{i}_z{z}"),
                            VarKind::Continuous,
                            0.0,
                            n.saturating_sub(1) as f64,
                            0.0,
                        )
                    })
                    .collect();
                for (i, &v) in p.iter().enumerate() {
                    index.p[z * n + i] = Some(v);
                }
                let nf = n as f64;
                for i in 0..n {
                    for j in (0..n).filter(|&j| j != i) {
                        milp.add_le(
                            format!("deliv_u{i}_u{j}_z{z}"),
                            vec![
                                (p[i], 1.0),
                                (p[j], -1.0),
                                (c(i, j, z), nf),
                                (c(j, i, z), nf - 2.0),
                            ],
                            nf - 1.0,
                        );
                    }
                }
            }
            Delivery::SingleCommodityFlow => {
                let mut f = vec![None; n * width];
                for i in 0..n {
                    for j in (0..width).filter(|&j| j != i) {
                        let cap = if j >= n { n as f64 } else { (n - 1) as f64 };
                        let v = milp.add_var(
                            format!("f_u{i}_{}_z{z}", name(j)),
                            VarKind::Continuous,
                            0.0,
                            cap,
                            0.0,
                        );
                        f[i * width + j] = Some(v);
                        index.f[link(i, j, z)] = Some(v);
                        milp.add_le(
                            format!("delivcap_u{i}_{}_z{z}", name(j)),
                            vec![(v, 1.0), (c(i, j, z), -cap)],
                            0.0,
                        );
                    }
                }
                for i in 0..n {
                    let mut t = Vec::new();
                    for j in (0..width).filter(|&j| j != i) {
                        t.push((f[i * width + j].expect("flow"), 1.0));
                        t.push((c(i, j, z), -1.0));
                    }
                    for k in (0..n).filter(|&k| k != i) {
                        t.push((f[k * width + i].expect("flow"), -1.0));
                    }
                    milp.add_eq(format!("deliv_u{i}_z{z}"), t, 0.0);
                }
            }
            Delivery::PaperLiteralAllowsDataLoss => {}
        }
    }

    // (bw) per UAV: packets sent plus received from UAVs <= B h / L; (eupdate) E_i <= e_i.
    // With the shared scope one row `bwshared` replaces the per-UAV rows: every packet sent
    // over any link by any UAV counts once, and their sum <= B h / L (it implies each UAV's
    // row, whose terms are some of its terms).
    let k_packets = radio.capacity_bits() / l;
    let shared = radio.shared_channel();
    if shared {
        let mut sent = Vec::new();
        for z in 0..m {
            for i in 0..n {
                for j in (0..width).filter(|&j| j != i) {
                    sent.push((lam(i, j, z), 1.0));
                }
            }
        }
        milp.add_le("bwshared".to_string(), sent, k_packets);
    }
    for i in 0..n {
        let mut load = Vec::new();
        let mut energy = Vec::new();
        let mut constant = 0.0;
        for z in 0..m {
            for j in (0..width).filter(|&j| j != i) {
                load.push((lam(i, j, z), 1.0));
                let to = node_of(n, j);
                energy.push((lam(i, j, z), problem.tx_j_per_bit(i, to) * l));
            }
            for k in (0..n).filter(|&k| k != i) {
                load.push((lam(k, i, z), 1.0));
                energy.push((lam(k, i, z), radio.receive_j_per_bit * l));
            }
            energy.push((w_ids[z * n + i], radio.process_j_per_bit * l));
            constant += own[z * n + i].add(
                &mut energy,
                radio.sense_j_per_bit * l * problem.data_types()[z].sensing_rate,
            );
        }
        if !shared {
            milp.add_le(format!("bw_u{i}"), load, k_packets);
        }
        if let Some(battery) = problem.uavs()[i].battery_j {
            milp.add_le(format!("eupdate_u{i}"), energy, battery - constant);
        }
    }

    IntervalMilp {
        milp,
        index,
        options: *options,
    }
}
