//! Infeasibility reasons in words shared by the exact searches (`dp`, `enumerate`): what is
//! known before any routing is searched, and the wording of what a search proved.

use uavflow_model::{infeasibility_reason, Problem, SensorChoice};

use crate::costs::Costs;

/// Why no plan exists in sensor choice before any routing is searched, if that is known: no
/// UAV is eligible to sense (c1), the model's necessary condition fails
/// ([`infeasibility_reason`]), or, when `admissible` is false, no non-empty set of eligible UAVs
/// meets min_info (infocon). `None` when none of these applies.
pub(crate) fn choice_precondition(
    problem: &Problem,
    choice: &SensorChoice,
    admissible: bool,
) -> Option<String> {
    if !choice.eligible.iter().any(|&e| e) {
        return Some(
            "(c1): no UAV is eligible to sense data type 0 (none is within sensing range), so no \
             sensor can be chosen"
                .into(),
        );
    }
    if let Some(reason) = infeasibility_reason(problem) {
        return Some(reason);
    }
    (!admissible).then(|| {
        format!(
            "(infocon): no non-empty set of eligible UAVs contributes at least min_info = {}",
            choice.min_info
        )
    })
}

/// What a search proved: "`what` keeps every UAV within its bandwidth (B*h, shown to the bit)
/// and its battery at once", or with the shared scope "`what` keeps the fleet within its shared
/// channel (B*h) and every UAV within its battery at once".
pub(crate) fn beyond_limits(what: &str, costs: &Costs) -> String {
    let capacity_bits = costs.capacity_bits;
    if costs.shared_channel {
        format!(
            "{what} keeps the fleet within its shared channel (B*h = {capacity_bits:.0} bit) \
             and every UAV within its battery at once"
        )
    } else {
        format!(
            "{what} keeps every UAV within its bandwidth (B*h = {capacity_bits:.0} bit) and its \
             battery at once"
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_model::{DataType, Radio, Sensing, Uav};

    /// Two UAVs at 100 m, gains 1 and 2, with `eligible` and `min_info`.
    fn choice_problem(eligible: Vec<bool>, min_info: f64) -> Problem {
        let uav = |x: f64| Uav {
            position: [x, 0.0],
            battery_j: None,
            energy_weight: 1.0,
        };
        Problem::new(
            vec![uav(100.0), uav(-100.0)],
            [0.0, 0.0],
            vec![DataType {
                gamma: 0.5,
                sensing_rate: 5.0,
            }],
            Sensing::Choice(SensorChoice {
                info_gain: vec![1.0, 2.0],
                min_info,
                eligible,
            }),
            Radio::PAPER_TRACKING,
        )
        .unwrap()
    }

    fn choice(p: &Problem) -> &SensorChoice {
        match p.sensing() {
            Sensing::Choice(c) => c,
            Sensing::Fixed(_) => unreachable!(),
        }
    }

    #[test]
    fn preconditions_in_order() {
        // Nobody eligible: (c1), whatever min_info asks.
        let p = choice_problem(vec![false, false], 0.5);
        let r = choice_precondition(&p, choice(&p), false).unwrap();
        assert!(r.starts_with("(c1)"), "{r}");
        // Both eligible, 1 + 2 = 3 < 4: the model's own (infocon) reason comes first.
        let p = choice_problem(vec![true, true], 4.0);
        let r = choice_precondition(&p, choice(&p), false).unwrap();
        assert!(r.contains("3.000000") && r.contains("min_info = 4"), "{r}");
        // Reachable min_info, but the caller found no admissible set.
        let p = choice_problem(vec![true, true], 2.5);
        let r = choice_precondition(&p, choice(&p), false).unwrap();
        assert!(
            r.starts_with("(infocon)") && r.contains("min_info = 2.5"),
            "{r}"
        );
        assert_eq!(choice_precondition(&p, choice(&p), true), None);
    }

    #[test]
    fn limits_wording() {
        let p = choice_problem(vec![true, true], 1.0);
        let mut costs = Costs::new(&p);
        costs.capacity_bits = 7000.4;
        assert_eq!(
            beyond_limits("no routing", &costs),
            "no routing keeps every UAV within its bandwidth (B*h = 7000 bit) and its battery at \
             once"
        );
        costs.shared_channel = true;
        assert_eq!(
            beyond_limits("no routing", &costs),
            "no routing keeps the fleet within its shared channel (B*h = 7000 bit) and every UAV \
             within its battery at once"
        );
    }
}
