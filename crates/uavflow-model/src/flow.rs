//! Flows of one data type recomputed from the routing alone: (ai) and (3a) along a forest.

use crate::scenario::{DataType, Node};

/// The flows of one data type z, in packets per interval, as the links imply them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TypeFlows {
    /// Packets of type z UAV i receives from other UAVs, sum_j lambda_jiz.
    pub inflow: Vec<f64>,
    /// Packets of type z UAV i sends on its outgoing link, lambda_i(next)z.
    pub outflow: Vec<f64>,
    /// In-degree of UAV i for type z with its own sensing counted, sum_{j=0..n} c_jiz.
    pub in_degree: Vec<u32>,
    /// False for UAVs on a cycle, whose flows the links do not determine (their data never
    /// reaches the base; model.md, defect 1).
    pub resolved: Vec<bool>,
}

impl TypeFlows {
    /// Whether UAV i aggregates type z, a_iz = 1 iff its in-degree exceeds one (ai).
    pub fn aggregates(&self, i: usize) -> bool {
        self.in_degree[i] > 1
    }

    /// Recomputes the flows of one data type from `parent[i]` (the target of UAV i's outgoing link
    /// of this type, if any) and `sensed[i]` (c_0iz): leaves first, each UAV sends
    /// g * (own + received) with g = gamma_z when it aggregates and 1 otherwise (3a).
    /// Runs in O(n); UAVs on a cycle are left unresolved with zero flows.
    pub fn recompute(parent: &[Option<Node>], sensed: &[bool], data_type: &DataType) -> TypeFlows {
        let n = parent.len();
        let mut flows = TypeFlows {
            inflow: vec![0.0; n],
            outflow: vec![0.0; n],
            in_degree: sensed.iter().map(|&s| u32::from(s)).collect(),
            resolved: vec![false; n],
        };
        let mut pending = vec![0u32; n];
        for p in parent.iter().flatten() {
            if let Node::Uav(j) = *p {
                if j < n {
                    pending[j] += 1;
                    flows.in_degree[j] += 1;
                }
            }
        }
        let mut ready: Vec<usize> = (0..n).filter(|&i| pending[i] == 0).collect();
        while let Some(i) = ready.pop() {
            flows.resolved[i] = true;
            let own = if sensed[i] {
                data_type.sensing_rate
            } else {
                0.0
            };
            let g = if flows.in_degree[i] > 1 {
                data_type.gamma
            } else {
                1.0
            };
            let out = if parent[i].is_some() {
                g * (own + flows.inflow[i])
            } else {
                0.0
            };
            flows.outflow[i] = out;
            if let Some(Node::Uav(j)) = parent[i] {
                if j < n {
                    flows.inflow[j] += out;
                    pending[j] -= 1;
                    if pending[j] == 0 {
                        ready.push(j);
                    }
                }
            }
        }
        flows
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: DataType = DataType {
        gamma: 0.5,
        sensing_rate: 4.0,
    };

    #[test]
    fn chain_relays_without_reduction() {
        // 0 -> 1 -> base, only 0 senses: 1 relays 4 packets unchanged.
        let f = TypeFlows::recompute(
            &[Some(Node::Uav(1)), Some(Node::Base(0))],
            &[true, false],
            &T,
        );
        assert_eq!(f.outflow, vec![4.0, 4.0]);
        assert_eq!(f.inflow, vec![0.0, 4.0]);
        assert!(!f.aggregates(1));
    }

    #[test]
    fn sensor_with_child_aggregates() {
        // 0 -> 1 -> base, both sense: 1 sends 0.5 * (4 + 4) = 4.
        let f = TypeFlows::recompute(
            &[Some(Node::Uav(1)), Some(Node::Base(0))],
            &[true, true],
            &T,
        );
        assert_eq!(f.outflow[1], 4.0);
        assert!(f.aggregates(1));
    }

    #[test]
    fn cycle_is_unresolved() {
        let f = TypeFlows::recompute(
            &[Some(Node::Uav(1)), Some(Node::Uav(0)), Some(Node::Base(0))],
            &[true, true, true],
            &T,
        );
        assert_eq!(f.resolved, vec![false, false, true]);
    }
}
