//! A seeded family of large clustered fleets with several bases: UAVs gathered around the bases
//! of a 3 km x 3 km area, the kind of fleet the `decomp` backend is for.

use uavflow_model::{DataType, Problem, Radio, Sensing, Uav};

use crate::seeded::SplitMix64;

/// One family of clustered fleets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ClusterFamily {
    /// Fleet size n.
    pub uavs: usize,
    /// Bases (at least 1), each the centre of a cluster: a disc of radius 300 m.
    pub bases: usize,
    /// Data types m (1-3).
    pub types: usize,
    /// Whether B h fits only the busiest sensor's streams plus 1.5 more (else 40 streams).
    pub tight_bandwidth: bool,
    /// Whether some batteries are set below the energy of sending straight to the base.
    pub binding_batteries: bool,
}

/// The fleet of `family` drawn with `seed`: bases uniform in [0, 3000 m]^2, every UAV uniform
/// in the disc of radius 300 m around base i mod bases; gamma_z in [0.3, 0.9], 5 packets per interval, each UAV senses each type with
/// probability 0.6 (every type gets a sensor); the paper's radio; with binding batteries half
/// the UAVs get 60-95 % of the energy of sensing and sending one stream straight to the base.
pub fn clustered_problem(family: ClusterFamily, seed: u64) -> Problem {
    let mut rng = SplitMix64::new(seed ^ 0xC1A5_7E4D_0000_0000);
    let n = family.uavs.max(1);
    let k = family.bases.max(1);
    let m = family.types.max(1);
    let centres: Vec<[f64; 2]> = (0..k)
        .map(|_| [rng.uniform(0.0, 3000.0), rng.uniform(0.0, 3000.0)])
        .collect();
    let positions: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let c = centres[i % k];
            let r = 300.0 * rng.uniform(0.0, 1.0).sqrt();
            let a = rng.uniform(0.0, std::f64::consts::TAU);
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect();
    let data_types: Vec<DataType> = (0..m)
        .map(|_| DataType {
            gamma: (rng.uniform(0.3, 0.9) * 100.0).round() / 100.0,
            sensing_rate: 5.0,
        })
        .collect();
    let mut sensors: Vec<Vec<usize>> = (0..n)
        .map(|_| (0..m).filter(|_| rng.uniform(0.0, 1.0) < 0.6).collect())
        .collect();
    for z in 0..m {
        if !sensors.iter().any(|l| l.contains(&z)) {
            let i = (rng.next_u64() % n as u64) as usize;
            sensors[i].push(z);
            sensors[i].sort_unstable();
        }
    }
    let stream = 5.0 * Radio::PAPER_TRACKING.packet_bits;
    let busiest = sensors.iter().map(Vec::len).max().unwrap_or(1) as f64;
    let radio = Radio {
        bandwidth_bps: if family.tight_bandwidth {
            (busiest + 1.5) * stream
        } else {
            40.0 * stream
        },
        ..Radio::PAPER_TRACKING
    };
    let uavs = positions
        .iter()
        .map(|&p| {
            let direct =
                stream * (radio.sense_j_per_bit + radio.transmit_j_per_bit_over(p[0].hypot(p[1])));
            let battery_j = (family.binding_batteries && rng.uniform(0.0, 1.0) < 0.5)
                .then(|| direct * rng.uniform(0.6, 0.95));
            Uav::new(p, battery_j)
        })
        .collect();
    Problem::new_with_bases(uavs, centres, data_types, Sensing::Fixed(sensors), radio)
        .expect("clustered problems are valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_fleet_and_every_uav_in_its_cluster_disc() {
        let f = ClusterFamily {
            uavs: 40,
            bases: 4,
            types: 2,
            tight_bandwidth: false,
            binding_batteries: true,
        };
        assert_eq!(clustered_problem(f, 3), clustered_problem(f, 3));
        assert_ne!(clustered_problem(f, 3), clustered_problem(f, 4));
        let p = clustered_problem(f, 3);
        for z in 0..p.m() {
            assert!(p.max_sensors(z) > 0);
        }
        assert_eq!(p.n_bases(), 4);
        // UAV i is within 300 m of base i mod 4.
        for i in 0..40 {
            let (a, b) = (p.uavs()[i].position, p.bases()[i % 4]);
            assert!((a[0] - b[0]).hypot(a[1] - b[1]) <= 300.0 + 1e-9);
        }
    }

    /// `tests/snapshots/valid/fleet200.json` is this family's 200 UAVs, 8 bases, 2 types,
    /// loose bandwidth, free batteries, seed 1 (written by the `decomp_gaps` example, `WRITE`).
    #[test]
    fn the_fleet200_fixture_is_the_generators() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tests/snapshots/valid/fleet200.json"
        );
        let text = std::fs::read_to_string(path).expect("the fixture is readable");
        let file = uavflow_model::Snapshot::parse_problem(&text).expect("the fixture is valid");
        let f = ClusterFamily {
            uavs: 200,
            bases: 8,
            types: 2,
            tight_bandwidth: false,
            binding_batteries: false,
        };
        assert_eq!(file, clustered_problem(f, 1));
    }
}
