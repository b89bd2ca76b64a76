//! PEGASIS (Lindsey and Raghavendra 2002): a greedy chain through the UAVs, data passed and
//! fused along it towards a leader that sends to the base.
//!
//! The chain starts at the UAV farthest from the base (ties: the lower index) and repeatedly
//! appends the UAV nearest to its last one among those not yet in it. It is built again every
//! round, because UAVs move between rounds (the protocol builds it once for static sensors and
//! again when a node dies). In round r the leader is the chain's UAV at position r mod (chain
//! length); every UAV before it sends to its successor, every UAV after it to its predecessor,
//! and the leader to the base. UAVs without energy left are not in the chain (their own data,
//! if any, goes straight to the base). With several bases "the base" of a UAV is its nearest
//! one ([`Problem::nearest_base`]).

use uavflow_model::{Node, Plan, Problem};

use crate::topology::{alive, plan_along};
use crate::Protocol;

/// The PEGASIS protocol (no state between rounds: the chain is built every round).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pegasis;

/// The greedy chain through the UAVs with energy left.
pub fn chain(problem: &Problem) -> Vec<usize> {
    let mut rest: Vec<usize> = (0..problem.n()).filter(|&i| alive(problem, i)).collect();
    let Some(first) = rest.iter().copied().max_by(|&a, &b| {
        let base = |i: usize| problem.distance_m(i, Node::Base(problem.nearest_base(i)));
        base(a).total_cmp(&base(b)).then(b.cmp(&a))
    }) else {
        return Vec::new();
    };
    rest.retain(|&i| i != first);
    let mut chain = vec![first];
    while let Some((k, &next)) = rest.iter().enumerate().min_by(|(_, &a), (_, &b)| {
        let last = Node::Uav(*chain.last().expect("the chain is not empty"));
        problem
            .distance_m(a, last)
            .total_cmp(&problem.distance_m(b, last))
            .then(a.cmp(&b))
    }) {
        chain.push(next);
        rest.swap_remove(k);
    }
    chain
}

/// Every UAV's next hop in round `round`.
pub fn next_hops(problem: &Problem, round: usize) -> Vec<Node> {
    let chain = chain(problem);
    let mut next: Vec<Node> = (0..problem.n())
        .map(|i| Node::Base(problem.nearest_base(i)))
        .collect();
    if chain.is_empty() {
        return next;
    }
    let leader = round % chain.len();
    for (k, &i) in chain.iter().enumerate() {
        next[i] = match k.cmp(&leader) {
            std::cmp::Ordering::Less => Node::Uav(chain[k + 1]),
            std::cmp::Ordering::Greater => Node::Uav(chain[k - 1]),
            std::cmp::Ordering::Equal => Node::Base(problem.nearest_base(i)),
        };
    }
    next
}

impl Protocol for Pegasis {
    fn name(&self) -> &'static str {
        "pegasis"
    }

    fn plan(&mut self, round: usize, problem: &Problem) -> Plan {
        plan_along(problem, &next_hops(problem, round))
    }
}
