//! Between MILP points and plans: decoding a solution into a `Plan` from its binaries, and
//! encoding a plan as a MILP point (for warm starts and for testing the formulation).

use uavflow_model::{Node, Plan, Problem, Routing, Sensing, TypeFlows};

use crate::build::{Delivery, IntervalMilp};
use crate::error::FormulationError;

/// A binary counts as 1 above this value.
const ONE: f64 = 0.5;

fn sensors_of(problem: &Problem, f: &IntervalMilp, x: &[f64]) -> Vec<Vec<usize>> {
    match problem.sensing() {
        Sensing::Fixed(s) => s.clone(),
        Sensing::Choice(_) => f
            .index
            .s
            .iter()
            .map(|s| match s {
                Some(v) if x[v.0] > ONE => vec![0],
                _ => Vec::new(),
            })
            .collect(),
    }
}

/// Turns a MILP solution into a plan. With delivery enforced the plan is built from the
/// binaries alone (sensors s, links c) and its flows follow from (3a); the model's checker then
/// verifies it. In the literal-paper model, whose cycles the links do not determine, the plan
/// carries the MILP's flows lambda and flags a, for the checker's literal mode to verify.
pub fn decode(problem: &Problem, f: &IntervalMilp, x: &[f64]) -> Result<Plan, FormulationError> {
    let expected = f.milp.vars().len();
    if x.len() != expected {
        return Err(FormulationError::SolutionLength {
            expected,
            got: x.len(),
        });
    }
    let (n, m) = (f.index.n, f.index.m);
    let sensors = sensors_of(problem, f, x);
    let mut routing = Routing::new(n, m);
    for z in 0..m {
        for i in 0..n {
            for j in (0..n + f.index.bases).filter(|&j| j != i) {
                if let Some(c) = f.index.c[f.index.link(i, j, z)] {
                    if x[c.0] > ONE {
                        routing.set(i, z, Some(f.index.node(j)));
                    }
                }
            }
        }
    }
    let mut plan = Plan::from_routing(problem, sensors, &routing);
    if f.options.delivery == Delivery::PaperLiteralAllowsDataLoss {
        for link in &mut plan.links {
            let j = f.index.column(link.to);
            if let Some(v) = f.index.lam[f.index.link(link.from, j, link.data_type)] {
                link.packets = x[v.0];
            }
        }
        for i in 0..n {
            plan.aggregators[i] = (0..m)
                .filter(|&z| x[f.index.a[z * n + i].0] > ONE)
                .collect();
        }
    }
    Ok(plan)
}

/// The MILP point of a delivering plan (every type's links a forest into the bases): links,
/// recomputed flows, aggregator flags, the products w = a T, sensors, and the delivery
/// variables. The point is feasible for the MILP exactly when the plan passes the checker.
pub fn encode(problem: &Problem, f: &IntervalMilp, plan: &Plan) -> Vec<f64> {
    let (n, m) = (f.index.n, f.index.m);
    let mut x = vec![0.0; f.milp.vars().len()];
    for (i, s) in f.index.s.iter().enumerate() {
        if let Some(v) = s {
            x[v.0] = f64::from(u8::from(plan.sensors[i].contains(&0)));
        }
    }
    let routing = plan.routing(n, m);
    let mut sensed = vec![false; n];
    for z in 0..m {
        let dt = problem.data_types()[z];
        for (i, s) in sensed.iter_mut().enumerate() {
            *s = plan.sensors[i].contains(&z);
        }
        let parent = routing.of_type(z);
        let flows = TypeFlows::recompute(parent, &sensed, &dt);
        // Depth below the base (1 for UAVs linked to it) and holders per subtree.
        let mut depth = vec![0usize; n];
        let mut subtree = vec![0usize; n];
        for i in 0..n {
            let mut k = i;
            let mut d = 0;
            while let Some(Node::Uav(j)) = parent[k] {
                d += 1;
                k = j;
                if d > n {
                    break;
                }
            }
            depth[i] = d + usize::from(matches!(parent[k], Some(Node::Base(_))));
            if parent[i].is_some() {
                let mut k = i;
                loop {
                    subtree[k] += 1;
                    match parent[k] {
                        Some(Node::Uav(j)) if subtree[j] <= n => k = j,
                        _ => break,
                    }
                }
            }
        }
        for i in 0..n {
            let own = if sensed[i] { dt.sensing_rate } else { 0.0 };
            let agg = flows.aggregates(i);
            x[f.index.a[z * n + i].0] = f64::from(u8::from(agg));
            x[f.index.w[z * n + i].0] = if agg { own + flows.inflow[i] } else { 0.0 };
            if let Some(p) = f.index.p[z * n + i] {
                x[p.0] = if depth[i] > 0 {
                    (n - depth[i]) as f64
                } else {
                    0.0
                };
            }
            if let Some(to) = parent[i] {
                let k = f.index.link(i, f.index.column(to), z);
                if let (Some(c), Some(l)) = (f.index.c[k], f.index.lam[k]) {
                    x[c.0] = 1.0;
                    x[l.0] = flows.outflow[i];
                }
                if let Some(fv) = f.index.f[k] {
                    x[fv.0] = subtree[i] as f64;
                }
            }
        }
    }
    x
}
