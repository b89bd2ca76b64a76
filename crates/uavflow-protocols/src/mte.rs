//! Minimum transmission energy routing: every stream follows the cheapest path to the base.
//!
//! A hop i -> j costs eps_t + eps_rf d_ij^beta per bit sent, plus eps_r per bit received when j
//! is a UAV; the cheapest path of every UAV to the base is found by Dijkstra's algorithm from
//! the base over the complete graph (O(n^2)), UAVs without energy left carrying no one else's
//! data. Ties go to the lower index, the base first. With several bases a UAV's hop into "the
//! base" goes to its nearest one ([`Problem::nearest_base`]), the cheapest base hop.

use uavflow_model::{Node, Plan, Problem};

use crate::topology::{alive, plan_along};

/// The minimum transmission energy protocol (no state between rounds).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Mte;

/// Per-bit cost of the hop from `i` to `to`, J/bit.
fn hop_j_per_bit(problem: &Problem, i: usize, to: Node) -> f64 {
    let receive = match to {
        Node::Uav(_) => problem.radio().receive_j_per_bit,
        Node::Base(_) => 0.0,
    };
    problem.tx_j_per_bit(i, to) + receive
}

/// Every UAV's next hop on its cheapest path to the base.
pub fn cheapest_next_hops(problem: &Problem) -> Vec<Node> {
    let n = problem.n();
    let mut cost: Vec<f64> = (0..n)
        .map(|i| hop_j_per_bit(problem, i, Node::Base(problem.nearest_base(i))))
        .collect();
    let mut next: Vec<Node> = (0..n)
        .map(|i| Node::Base(problem.nearest_base(i)))
        .collect();
    let mut done = vec![false; n];
    for _ in 0..n {
        let Some(j) = (0..n)
            .filter(|&j| !done[j])
            .min_by(|&a, &b| cost[a].total_cmp(&cost[b]).then(a.cmp(&b)))
        else {
            break;
        };
        done[j] = true;
        if !alive(problem, j) {
            continue;
        }
        for i in (0..n).filter(|&i| !done[i]) {
            let via = hop_j_per_bit(problem, i, Node::Uav(j)) + cost[j];
            if via < cost[i] {
                cost[i] = via;
                next[i] = Node::Uav(j);
            }
        }
    }
    next
}

impl crate::Protocol for Mte {
    fn name(&self) -> &'static str {
        "mte"
    }

    fn plan(&mut self, _round: usize, problem: &Problem) -> Plan {
        plan_along(problem, &cheapest_next_hops(problem))
    }
}
