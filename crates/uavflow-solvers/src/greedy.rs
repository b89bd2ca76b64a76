//! A greedy plan used to seed exact searches: sensors join the base or an already placed
//! UAV by cheapest link, nearest to the base first.

use uavflow_model::{evaluate, Node, Plan, Problem, Routing, Sensing};

/// Sensors of the greedy plan: the fixed ones, or in sensor choice the eligible UAVs by
/// decreasing information gain until `min_info` is reached (`None` if it cannot be).
fn greedy_sensors(problem: &Problem) -> Option<Vec<Vec<usize>>> {
    match problem.sensing() {
        Sensing::Fixed(s) => Some(s.clone()),
        Sensing::Choice(c) => {
            let mut order: Vec<usize> = (0..problem.n()).filter(|&i| c.eligible[i]).collect();
            order.sort_by(|&a, &b| c.info_gain[b].total_cmp(&c.info_gain[a]).then(a.cmp(&b)));
            let mut sensors = vec![Vec::new(); problem.n()];
            let mut info = 0.0;
            for i in order {
                if info >= c.min_info && sensors.iter().any(|s: &Vec<usize>| !s.is_empty()) {
                    break;
                }
                sensors[i].push(0);
                info += c.info_gain[i];
            }
            (info >= c.min_info && sensors.iter().any(|s| !s.is_empty())).then_some(sensors)
        }
    }
}

/// The greedy plan, if it passes the checker: per type, sensors in increasing distance to the
/// base each link to the cheapest (per bit) of the base and the sensors placed before them.
pub(crate) fn greedy_plan(problem: &Problem) -> Option<Plan> {
    let (n, m) = (problem.n(), problem.m());
    let sensors = greedy_sensors(problem)?;
    let mut routing = Routing::new(n, m);
    let mut placed = Vec::with_capacity(n);
    for z in 0..m {
        let mut order: Vec<usize> = (0..n).filter(|&i| sensors[i].contains(&z)).collect();
        // Each sensor's own nearest base stands in for "the base" (see [`Problem`]).
        let to_base = |i: usize| Node::Base(problem.nearest_base(i));
        order.sort_by(|&a, &b| {
            let (da, db) = (
                problem.distance_m(a, to_base(a)),
                problem.distance_m(b, to_base(b)),
            );
            da.total_cmp(&db).then(a.cmp(&b))
        });
        placed.clear();
        for &i in &order {
            let mut best = (problem.tx_j_per_bit(i, to_base(i)), to_base(i));
            for &j in &placed {
                let c = problem.tx_j_per_bit(i, Node::Uav(j));
                if c < best.0 {
                    best = (c, Node::Uav(j));
                }
            }
            routing.set(i, z, Some(best.1));
            placed.push(i);
        }
    }
    let plan = Plan::from_routing(problem, sensors, &routing);
    evaluate(problem, &plan).is_feasible().then_some(plan)
}
