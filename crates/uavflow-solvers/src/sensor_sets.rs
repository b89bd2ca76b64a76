//! The sensor sets of sensor choice as the exact searches (`dp`, `enumerate`) see them: masks
//! (bit i: UAV i senses data type 0), their information contribution, which of them meet
//! min_info exactly as the checker decides (infocon), and the plan's sensor lists of a mask.

use uavflow_model::{SensorChoice, REL_TOL};

/// Whether a sensor set contributing `info` meets `min_info` (infocon) as the checker decides,
/// with its tolerance; `info` must be summed in UAV index order like the checker's.
pub(crate) fn meets_min_info(info: f64, min_info: f64) -> bool {
    min_info <= info + REL_TOL * info.abs().max(1.0)
}

/// The information contribution of the sensor set `mask`, the sum of its UAVs' `info_gain`
/// (dimensionless) in UAV index order, like the checker.
pub(crate) fn info_of(mask: u64, info_gain: &[f64]) -> f64 {
    let mut info = 0.0;
    for (i, g) in info_gain.iter().enumerate() {
        if mask >> i & 1 == 1 {
            info += g;
        }
    }
    info
}

/// The admissible sensor sets of `choice` as masks: non-empty sets of eligible UAVs meeting
/// min_info, in increasing order of their index among the eligible.
pub(crate) fn admissible_sets(choice: &SensorChoice) -> impl Iterator<Item = u64> + '_ {
    let eligible: Vec<usize> = (0..choice.eligible.len())
        .filter(|&i| choice.eligible[i])
        .collect();
    (1u64..(1u64 << eligible.len()))
        .map(move |sub| {
            eligible
                .iter()
                .enumerate()
                .filter(|&(b, _)| sub >> b & 1 == 1)
                .fold(0u64, |m, (_, &i)| m | 1 << i)
        })
        .filter(|&mask| meets_min_info(info_of(mask, &choice.info_gain), choice.min_info))
}

/// The sensors of a sensor-choice plan whose set is `mask`, per UAV of a fleet of `n`: `[0]`
/// for a member, nothing otherwise.
pub(crate) fn chosen_sensors(n: usize, mask: u64) -> Vec<Vec<usize>> {
    (0..n)
        .map(|i| {
            if mask >> i & 1 == 1 {
                vec![0]
            } else {
                Vec::new()
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn admissible_sets_by_hand() {
        // UAVs 0, 2, 3 eligible with gains 1, 2, 0.5 (UAV 1's gain 10 does not count: it is not
        // eligible); min_info 2: {2} (2), {0, 2} (3), {2, 3} (2.5), {0, 2, 3} (3.5) meet it,
        // {0} (1), {3} (0.5) and {0, 3} (1.5) do not. Order: by the subset of the eligible.
        let choice = SensorChoice {
            info_gain: vec![1.0, 10.0, 2.0, 0.5],
            min_info: 2.0,
            eligible: vec![true, false, true, true],
        };
        let sets: Vec<u64> = admissible_sets(&choice).collect();
        assert_eq!(sets, vec![0b0100, 0b0101, 0b1100, 0b1101]);
        assert_eq!(info_of(0b1101, &choice.info_gain), 3.5);
        assert_eq!(
            chosen_sensors(4, 0b0101),
            vec![vec![0], vec![], vec![0], vec![]]
        );
    }

    #[test]
    fn min_info_with_the_checkers_tolerance() {
        // 1e-9 relative below is still met, 1e-8 is not.
        assert!(meets_min_info(2.0 - 1e-9, 2.0));
        assert!(!meets_min_info(2.0 - 1e-8, 2.0));
    }
}
