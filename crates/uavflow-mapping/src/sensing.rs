//! The sensor assignment c_0iz of an interval (sensorAss): which data types exist and which
//! UAVs sense each one, by one of the two rules of [`TypeRule`].

use crate::config::TypeRule;
use crate::overlap::clique_types;

/// The overlap factor from which the paper stipulates the all-overlap case (its text says
/// "zeta < 0.75" for the chain and "zeta > 0.75" for all-overlap; 0.75 itself is taken as
/// all-overlap).
pub const ALL_OVERLAP_FROM_ZETA: f64 = 0.75;

/// The data types of one interval: `members[z]` lists the UAVs that sense type z, sorted.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Assignment {
    /// UAVs sensing each type, sorted; types in lexicographic order of these lists.
    pub members: Vec<Vec<usize>>,
}

impl Assignment {
    /// The types and sensors of an interval: `positions` of all `n` UAVs (m), `sensing[i]`
    /// whether UAV i is still surveying, overlap factor `zeta`, sensing range `sensing_range_m`.
    pub fn new(
        rule: TypeRule,
        positions: &[[f64; 2]],
        sensing: &[bool],
        zeta: f64,
        sensing_range_m: f64,
    ) -> Assignment {
        let members = match rule {
            TypeRule::OverlapCliques => clique_types(positions, sensing, sensing_range_m),
            TypeRule::PaperStipulated => stipulated(sensing, zeta),
        };
        Assignment { members }
    }

    /// Number of data types m.
    pub fn types(&self) -> usize {
        self.members.len()
    }

    /// Per UAV, the sorted types it senses (the snapshot's `sensors`), for a fleet of `n`.
    pub fn sensors(&self, n: usize) -> Vec<Vec<usize>> {
        let mut s = vec![Vec::new(); n];
        for (z, m) in self.members.iter().enumerate() {
            for &i in m {
                if i < n {
                    s[i].push(z);
                }
            }
        }
        s
    }

    /// The c_0iz values as (i, z) pairs with c_0iz = 1, 0-based, sorted by UAV then type.
    pub fn ones(&self, n: usize) -> Vec<(usize, usize)> {
        self.sensors(n)
            .into_iter()
            .enumerate()
            .flat_map(|(i, types)| types.into_iter().map(move |z| (i, z)))
            .collect()
    }
}

/// The paper's stipulated case among the surveying UAVs, in fleet order: one type for all when
/// zeta >= 0.75 (or a single UAV), otherwise the chain in which neighbours share a type.
fn stipulated(sensing: &[bool], zeta: f64) -> Vec<Vec<usize>> {
    let active: Vec<usize> = (0..sensing.len()).filter(|&i| sensing[i]).collect();
    match active.len() {
        0 => Vec::new(),
        1 => vec![active],
        _ if zeta >= ALL_OVERLAP_FROM_ZETA => vec![active],
        _ => active.windows(2).map(|w| w.to_vec()).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stipulated_chain_and_all_overlap() {
        let all = [true; 3];
        let chain = Assignment::new(TypeRule::PaperStipulated, &[[0.0; 2]; 3], &all, 0.5, 100.0);
        assert_eq!(chain.members, vec![vec![0, 1], vec![1, 2]]);
        assert_eq!(chain.sensors(3), vec![vec![0], vec![0, 1], vec![1]]);
        let one = Assignment::new(TypeRule::PaperStipulated, &[[0.0; 2]; 3], &all, 0.9, 100.0);
        assert_eq!(one.members, vec![vec![0, 1, 2]]);
        let partial = Assignment::new(
            TypeRule::PaperStipulated,
            &[[0.0; 2]; 3],
            &[true, false, true],
            0.5,
            100.0,
        );
        assert_eq!(partial.members, vec![vec![0, 2]]);
        let none = Assignment::new(
            TypeRule::PaperStipulated,
            &[[0.0; 2]; 2],
            &[false; 2],
            0.5,
            100.0,
        );
        assert_eq!(none.types(), 0);
    }
}
