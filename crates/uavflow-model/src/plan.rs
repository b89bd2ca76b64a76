//! The decision of one interval: which UAVs sense, which links carry which data type, and the
//! roles (sensor, relay, aggregator) that follow from them.

use std::fmt;

use crate::flow::TypeFlows;
use crate::scenario::{Node, Problem};

/// One active link c_ijz = 1 with its flow lambda_ijz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Sending UAV i (0-based).
    pub from: usize,
    /// Receiving UAV or base station.
    pub to: Node,
    /// Data type z (0-based).
    pub data_type: usize,
    /// Flow lambda_ijz, packets per interval.
    pub packets: f64,
}

/// A plan for one interval as a solver states it. The checker ([`crate::evaluate`]) recomputes
/// every flow and role from `sensors` and the links' endpoints and compares them with what the
/// plan claims.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Plan {
    /// `sensors[i]`: data types UAV i senses (c_0iz = 1), sorted.
    pub sensors: Vec<Vec<usize>>,
    /// Active links with their flows.
    pub links: Vec<Link>,
    /// `aggregators[i]`: data types UAV i aggregates (a_iz = 1), sorted.
    pub aggregators: Vec<Vec<usize>>,
}

/// The outgoing link of every UAV and data type, without flows: the routing forest of each type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Routing {
    n: usize,
    parent: Vec<Option<Node>>,
}

impl Routing {
    /// A routing of `n` UAVs and `m` data types with no links.
    pub fn new(n: usize, m: usize) -> Routing {
        Routing {
            n,
            parent: vec![None; n * m],
        }
    }

    /// Sets the target of UAV `i`'s outgoing link of type `z` (`None`: no link).
    pub fn set(&mut self, i: usize, z: usize, to: Option<Node>) {
        self.parent[z * self.n + i] = to;
    }

    /// Target of UAV `i`'s outgoing link of type `z`.
    pub fn get(&self, i: usize, z: usize) -> Option<Node> {
        self.parent[z * self.n + i]
    }

    /// The parents of all UAVs for data type `z`, indexed by UAV.
    pub fn of_type(&self, z: usize) -> &[Option<Node>] {
        &self.parent[z * self.n..(z + 1) * self.n]
    }
}

impl Plan {
    /// Builds the plan that `sensors` and `routing` imply: flows by (3a) along each type's forest,
    /// aggregators by (ai). UAVs on a cycle get no flow, which the checker reports.
    pub fn from_routing(problem: &Problem, sensors: Vec<Vec<usize>>, routing: &Routing) -> Plan {
        let (n, m) = (problem.n(), problem.m());
        let mut links = Vec::new();
        let mut aggregators = vec![Vec::new(); n];
        let mut sensed = vec![false; n];
        for z in 0..m {
            for (i, s) in sensed.iter_mut().enumerate() {
                *s = sensors.get(i).is_some_and(|l| l.contains(&z));
            }
            let parent = routing.of_type(z);
            let flows = TypeFlows::recompute(parent, &sensed, &problem.data_types()[z]);
            for i in 0..n {
                if flows.aggregates(i) {
                    aggregators[i].push(z);
                }
                if let Some(to) = parent[i] {
                    links.push(Link {
                        from: i,
                        to,
                        data_type: z,
                        packets: flows.outflow[i],
                    });
                }
            }
        }
        Plan {
            sensors,
            links,
            aggregators,
        }
    }

    /// The routing (link endpoints) of this plan; with several links out of one UAV and type
    /// (a (c3) violation) the first one wins.
    pub fn routing(&self, n: usize, m: usize) -> Routing {
        let mut r = Routing::new(n, m);
        for l in self.links.iter().rev() {
            if l.from < n && l.data_type < m {
                r.set(l.from, l.data_type, Some(l.to));
            }
        }
        r
    }

    /// The roles of every UAV, derived from sensors and links alone.
    pub fn roles(&self, n: usize, m: usize) -> Vec<Roles> {
        let mut in_degree = vec![0u32; n * m];
        for (i, types) in self.sensors.iter().enumerate().take(n) {
            for &z in types.iter().filter(|&&z| z < m) {
                in_degree[z * n + i] += 1;
            }
        }
        for l in &self.links {
            if let (Node::Uav(j), true) = (l.to, l.data_type < m) {
                if j < n {
                    in_degree[l.data_type * n + j] += 1;
                }
            }
        }
        (0..n)
            .map(|i| {
                let mut r = Roles::default();
                for z in 0..m {
                    let senses = self.sensors.get(i).is_some_and(|s| s.contains(&z));
                    let d = in_degree[z * n + i];
                    if senses {
                        r.sensor.push(z);
                    }
                    if d > 1 {
                        r.aggregator.push(z);
                    } else if d == 1 && !senses {
                        r.relay.push(z);
                    }
                }
                r
            })
            .collect()
    }
}

/// The roles of one UAV, each with the data types it holds that role for.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Roles {
    /// Types the UAV senses (c_0iz = 1).
    pub sensor: Vec<usize>,
    /// Types the UAV forwards unchanged: one incoming stream and no own sensing.
    pub relay: Vec<usize>,
    /// Types the UAV aggregates: in-degree above one with own sensing counted (ai).
    pub aggregator: Vec<usize>,
}

impl fmt::Display for Roles {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        for (name, types) in [
            ("sensor", &self.sensor),
            ("relay", &self.relay),
            ("aggregator", &self.aggregator),
        ] {
            if !types.is_empty() {
                let list: Vec<String> = types.iter().map(|z| z.to_string()).collect();
                parts.push(format!("{name}({})", list.join(",")));
            }
        }
        if parts.is_empty() {
            f.write_str("idle")
        } else {
            f.write_str(&parts.join(" "))
        }
    }
}

impl fmt::Display for Node {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Node::Uav(i) => write!(f, "UAV {i}"),
            Node::Base(k) => write!(f, "base {k}"),
        }
    }
}
