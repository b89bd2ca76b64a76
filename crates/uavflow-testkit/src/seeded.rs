//! Seeded, reproducible problem families for benchmarks and reproduction runs (no proptest).

use uavflow_model::{DataType, Problem, Radio, Sensing, SensorChoice, Uav};

/// A tiny deterministic generator (SplitMix64), so that a seed means the same problem on every
/// machine and in every version of the dependencies.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// How much bandwidth the family gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandwidthRegime {
    /// B h fits 40 sensing streams: bandwidth never binds.
    Loose,
    /// B h fits 2.5 sensing streams: a UAV can relay about one other stream. With several types,
    /// a UAV that senses three of them cannot send its own data, so most such problems are
    /// infeasible; [`BandwidthRegime::Tight`] avoids that.
    Binding,
    /// B h fits 1.5 sensing streams more than the UAV that senses the most types produces:
    /// every sensor can send its own data, and relaying binds. The same bandwidth as
    /// [`BandwidthRegime::Binding`] with one type and in sensor choice, and the same draws
    /// (positions, sensors, batteries) as every regime for a given seed.
    Tight,
    /// One channel for the fleet (the shared bandwidth scope) with B h = everything the fleet
    /// senses: the single-hop plan just fits, and every relay must be paid for by aggregation
    /// elsewhere, so the channel binds where relaying pays.
    Shared,
}

/// One family of seeded problems.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Family {
    /// Fleet size n.
    pub uavs: usize,
    /// Data types m (1 in sensor-choice mode).
    pub types: usize,
    /// Sensor choice with information gains (tracking) instead of fixed sensors (mapping).
    pub sensor_choice: bool,
    /// Bandwidth regime.
    pub bandwidth: BandwidthRegime,
    /// Whether some batteries are set below the energy of sending directly, which binds.
    pub binding_batteries: bool,
}

/// The problem of `family` drawn with `seed`: UAVs uniform in a 800 m x 800 m square whose
/// corner is 100 m from the base, paper radio constants, gamma_z in [0.3, 0.9], 5 packets per
/// interval; each UAV senses each type with probability 0.6 (every type gets a sensor); in
/// sensor choice the target is uniform in the square, gains are 2 ln(1 / (1e-6 d^2)), UAVs
/// within 300 m are eligible (the nearest always), and min_info asks for about two sensors.
pub fn seeded_problem(family: Family, seed: u64) -> Problem {
    let mut rng = SplitMix64::new(seed ^ 0x5EED_0000_0000_0000);
    let n = family.uavs.max(1);
    let m = if family.sensor_choice {
        1
    } else {
        family.types.max(1)
    };
    let positions: Vec<[f64; 2]> = (0..n)
        .map(|_| [rng.uniform(100.0, 900.0), rng.uniform(100.0, 900.0)])
        .collect();
    let data_types: Vec<DataType> = (0..m)
        .map(|_| DataType {
            gamma: (rng.uniform(0.3, 0.9) * 100.0).round() / 100.0,
            sensing_rate: 5.0,
        })
        .collect();
    let sensing = if family.sensor_choice {
        let target = [rng.uniform(100.0, 900.0), rng.uniform(100.0, 900.0)];
        let d: Vec<f64> = positions
            .iter()
            .map(|p| (p[0] - target[0]).hypot(p[1] - target[1]).max(1.0))
            .collect();
        let nearest = (0..n).min_by(|&a, &b| d[a].total_cmp(&d[b])).unwrap_or(0);
        let info_gain: Vec<f64> = d
            .iter()
            .map(|&d| 2.0 * (1.0 / (1e-6 * d * d)).ln())
            .collect();
        let eligible: Vec<bool> = (0..n).map(|i| i == nearest || d[i] <= 300.0).collect();
        let min_info = 1.5 * info_gain[nearest].max(1.0);
        Sensing::Choice(SensorChoice {
            info_gain,
            min_info,
            eligible,
        })
    } else {
        let mut s: Vec<Vec<usize>> = (0..n)
            .map(|_| (0..m).filter(|_| rng.uniform(0.0, 1.0) < 0.6).collect())
            .collect();
        for z in 0..m {
            if !s.iter().any(|l| l.contains(&z)) {
                let i = (rng.next_u64() % n as u64) as usize;
                s[i].push(z);
                s[i].sort_unstable();
            }
        }
        Sensing::Fixed(s)
    };
    let stream = 5.0 * Radio::PAPER_TRACKING.packet_bits;
    let radio = Radio {
        bandwidth_bps: match family.bandwidth {
            BandwidthRegime::Loose => 40.0 * stream,
            BandwidthRegime::Binding | BandwidthRegime::Shared => 2.5 * stream,
            BandwidthRegime::Tight => {
                let most = match &sensing {
                    Sensing::Fixed(s) => s.iter().map(Vec::len).max().unwrap_or(1),
                    Sensing::Choice(_) => 1,
                };
                (most as f64 + 1.5) * stream
            }
        },
        ..Radio::PAPER_TRACKING
    };
    let uavs = positions
        .iter()
        .map(|&p| {
            // Sending one stream straight to the base from p, J.
            let direct =
                stream * (radio.sense_j_per_bit + radio.transmit_j_per_bit_over(p[0].hypot(p[1])));
            let battery_j = (family.binding_batteries && rng.uniform(0.0, 1.0) < 0.5)
                .then(|| direct * rng.uniform(0.6, 0.95));
            Uav {
                position: p,
                battery_j,
                energy_weight: 1.0,
            }
        })
        .collect();
    let problem = Problem::new(uavs, [0.0, 0.0], data_types, sensing, radio)
        .expect("seeded problems are valid");
    if family.bandwidth != BandwidthRegime::Shared {
        return problem;
    }
    let sensed: f64 = (0..n)
        .flat_map(|i| (0..problem.m()).map(move |z| (i, z)))
        .filter(|&(i, z)| problem.may_sense(i, z))
        .count() as f64
        * stream;
    let mut snapshot = uavflow_model::Snapshot::from_problem(&problem);
    snapshot.radio.bandwidth_scope = uavflow_model::BandwidthScope::Shared;
    snapshot.radio.bandwidth_bps = sensed / snapshot.radio.interval_s;
    snapshot
        .into_problem()
        .expect("a seeded problem with another bandwidth is valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_problem_other_seed_other_problem() {
        let f = Family {
            uavs: 5,
            types: 2,
            sensor_choice: false,
            bandwidth: BandwidthRegime::Binding,
            binding_batteries: true,
        };
        assert_eq!(seeded_problem(f, 7), seeded_problem(f, 7));
        assert_ne!(seeded_problem(f, 7), seeded_problem(f, 8));
    }

    #[test]
    fn tight_bandwidth_fits_every_sensor_and_matches_binding_for_one_type() {
        let family = |types, bandwidth| Family {
            uavs: 8,
            types,
            sensor_choice: false,
            bandwidth,
            binding_batteries: true,
        };
        for seed in 0..20 {
            let tight = seeded_problem(family(1, BandwidthRegime::Tight), seed);
            assert_eq!(
                tight,
                seeded_problem(family(1, BandwidthRegime::Binding), seed)
            );
            let p = seeded_problem(family(3, BandwidthRegime::Tight), seed);
            let Sensing::Fixed(s) = p.sensing() else {
                panic!("fixed sensors expected")
            };
            let own = s.iter().map(Vec::len).max().unwrap() as f64;
            let stream = 5.0 * p.radio().packet_bits;
            assert!(p.radio().bandwidth_bps * p.radio().interval_s >= (own + 1.5) * stream - 1e-9);
            let binding = seeded_problem(family(3, BandwidthRegime::Binding), seed);
            assert_eq!(p.uavs(), binding.uavs());
            assert_eq!(p.sensing(), binding.sensing());
        }
    }

    #[test]
    fn splitmix_matches_reference_values() {
        // First outputs of SplitMix64 seeded with 0 (Vigna's reference implementation).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }
}
