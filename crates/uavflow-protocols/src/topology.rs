//! A protocol's topology (every UAV's next hop) turned into a plan: each sensed stream follows
//! the next hops to the base, and the model derives flows and aggregators ((3a), (ai)).

use uavflow_model::{baseline_sensors, direct_plan, Node, Plan, Problem, Routing};

/// Whether UAV `i` has energy left to act as a head or relay: no battery limit, or a remaining
/// battery above 0 J.
pub fn alive(problem: &Problem, i: usize) -> bool {
    problem.uavs()[i].battery_j.is_none_or(|b| b > 0.0)
}

/// The sensors of [`baseline_sensors`] (the fixed assignment, or every UAV in sensing range)
/// that have energy left ([`alive`]).
pub fn live_sensors(problem: &Problem) -> Vec<Vec<usize>> {
    let mut sensors = baseline_sensors(problem);
    for (i, s) in sensors.iter_mut().enumerate() {
        if !alive(problem, i) {
            s.clear();
        }
    }
    sensors
}

/// Every live sensor ([`live_sensors`]) straight to the base.
pub fn live_direct_plan(problem: &Problem) -> Plan {
    direct_plan(problem, live_sensors(problem))
}

/// The plan in which the [`live_sensors`] send along `next` (UAV i's next hop `next[i]`). Only the UAVs on some sensed
/// stream's path get a link of that type. A stream whose path does not reach the base within n
/// hops (a cycle in `next`) is sent straight to the base from where it was sensed.
pub fn plan_along(problem: &Problem, next: &[Node]) -> Plan {
    let (n, m) = (problem.n(), problem.m());
    let sensors = live_sensors(problem);
    let mut routing = Routing::new(n, m);
    for (i, types) in sensors.iter().enumerate() {
        let reaches = {
            let (mut at, mut hops) = (i, 0);
            loop {
                match next[at] {
                    Node::Base(_) => break true,
                    Node::Uav(j) if hops < n && j != at => {
                        at = j;
                        hops += 1;
                    }
                    Node::Uav(_) => break false,
                }
            }
        };
        for &z in types {
            if !reaches {
                routing.set(i, z, Some(Node::Base(problem.nearest_base(i))));
                continue;
            }
            let mut at = i;
            loop {
                routing.set(at, z, Some(next[at]));
                match next[at] {
                    Node::Base(_) => break,
                    Node::Uav(j) => at = j,
                }
            }
        }
    }
    Plan::from_routing(problem, sensors, &routing)
}

/// The nearest of `heads` to UAV `i` (ties: the lower index), or `None` when `heads` is empty.
pub fn nearest(problem: &Problem, i: usize, heads: &[usize]) -> Option<usize> {
    heads.iter().copied().min_by(|&a, &b| {
        let (da, db) = (
            problem.distance_m(i, Node::Uav(a)),
            problem.distance_m(i, Node::Uav(b)),
        );
        da.total_cmp(&db).then(a.cmp(&b))
    })
}

/// The clustering topology: every head sends to the base, every other UAV to its nearest head
/// (with no head, straight to the base).
pub fn clusters(problem: &Problem, heads: &[usize]) -> Vec<Node> {
    (0..problem.n())
        .map(|i| {
            let base = Node::Base(problem.nearest_base(i));
            if heads.contains(&i) {
                return base;
            }
            nearest(problem, i, heads).map_or(base, Node::Uav)
        })
        .collect()
}
