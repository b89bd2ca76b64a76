//! The shared channel split exactly between the types: each type's front of (energy, sent
//! bits), and the cheapest choice of one point per type whose bits fit B*h.
//!
//! With the types' coupling through each UAV's battery relaxed (each type within its battery
//! less the other types' reserves) and the channel kept whole, the problem separates into one
//! front per type, which one DP run gives exactly: under a finite total cap the DP keeps the
//! sent bits as a coordinate of its fronts, so its complete structures hold, for every number
//! of bits, the cheapest structure that sends at most that many (`SubsetDp::answer_front`).
//! The fronts' cheapest fitting combination is a min-plus product over the types, type by
//! type, each partial front kept Pareto (bits up, energy down). A chosen point that uses an
//! untracked UAV twice (a structure of the DP's relaxation, not a forest) has those UAVs
//! tracked and its type run again; every front so obtained lies below the type's true one, so
//! every combination is a lower bound of the whole. Once every chosen point is a forest, the
//! combination is the optimum of the relaxation; if the forests also keep every UAV's battery
//! it is the optimum of the interval, else its value is a lower bound for the channel's search.

use super::couple::scratch::Scratch;
use super::single::{FrontPoint, TypeSolution, TypeSolver};
use super::split::worst_violation;
use super::Budget;
use crate::costs::Costs;

/// Most points a partial combination may hold before the products stop (the channel's search
/// takes over).
const MOST_POINTS: usize = 1 << 18;

/// What splitting the channel between the types' fronts found.
pub(super) enum Shared {
    /// The interval's optimum: one forest per type.
    Optimal(Vec<TypeSolution>),
    /// The relaxation's optimum breaks a UAV's battery across the types: its value, a lower
    /// bound on the interval (J).
    Bound(f64),
    /// No plan fits the channel (and each type's own caps).
    Infeasible,
    /// A limit stopped it (budget, tracking past the DP's limit, too many combined points),
    /// with the best lower bound found (J; minus infinity: none).
    Stopped(f64),
}

/// Splits the channel of `limit_bits` bits between the types of `solvers`, each within its
/// own per-UAV and total caps on the sent bits (`sent_cap`, `sent_total_cap`, set by the
/// caller) and its load and battery less the other types' reserves.
pub(super) fn solve(
    costs: &Costs,
    solvers: &mut [TypeSolver],
    limit_bits: f64,
    budget: &mut Budget<'_>,
    runs: &mut u64,
) -> Shared {
    let m = solvers.len();
    let mut scratch = Scratch::new(costs, solvers);
    let mut tracked: Vec<u32> = vec![0; m];
    let mut fronts: Vec<Vec<FrontPoint>> = vec![Vec::new(); m];
    let mut stale = vec![true; m];
    let mut levels: Vec<Vec<Combined>> = Vec::with_capacity(m + 1);
    let mut bound = f64::NEG_INFINITY;
    // Rounding of the DP's packet counts never excludes a point that fits.
    let limit = limit_bits * (1.0 + 1e-12);
    loop {
        for z in 0..m {
            if stale[z] {
                scratch.set(costs, &[], &[], z, None);
                *runs += 1;
                if !solvers[z].front(costs, scratch.caps(), tracked[z], budget, &mut fronts[z]) {
                    // Each type costs at least its last front's cheapest point (a relaxation
                    // of it), or what its sensors spend on their own data.
                    let each: f64 = fronts
                        .iter()
                        .zip(solvers.iter())
                        .map(|(f, s)| f.last().map_or(s.forest_bound(), |p| p.value))
                        .sum();
                    return Shared::Stopped(bound.max(each));
                }
                if fronts[z].is_empty() {
                    return Shared::Infeasible;
                }
                stale[z] = false;
            }
        }
        let Some(value) = cheapest(&fronts, limit, &mut levels) else {
            return Shared::Stopped(bound);
        };
        let Some(value) = value else {
            return Shared::Infeasible;
        };
        bound = bound.max(value);
        let chosen = choice(&levels);
        for (z, &k) in chosen.iter().enumerate() {
            let c = fronts[z][k].conflicts;
            if c != 0 {
                tracked[z] |= c;
                stale[z] = true;
            }
        }
        if stale.iter().any(|&s| s) {
            continue;
        }
        let mut sols = Vec::with_capacity(m);
        for (z, &k) in chosen.iter().enumerate() {
            scratch.set(costs, &[], &[], z, None);
            match solvers[z].front_solution(costs, scratch.caps(), &fronts[z][k]) {
                Some(sol) => sols.push(sol),
                None => return Shared::Stopped(bound),
            }
        }
        let sent: f64 = sols.iter().flat_map(|s| s.sent_bits.iter()).sum();
        let refs: Vec<&TypeSolution> = sols.iter().collect();
        if sent <= limit_bits && worst_violation(costs, &refs, &[]).is_none() {
            return Shared::Optimal(sols);
        }
        return Shared::Bound(bound);
    }
}

/// A point of a partial combination: its value (J), its sent bits, and the point of the
/// previous level and of the type's front it extends.
#[derive(Debug, Clone, Copy)]
struct Combined {
    value: f64,
    sent: f64,
    prev: u32,
    point: u32,
}

/// The least total value over one point per front whose bits sum to at most `limit`:
/// `Some(None)` when no choice fits, `None` when a partial front grew past [`MOST_POINTS`].
/// `levels` keeps every partial front for [`choice`].
fn cheapest(
    fronts: &[Vec<FrontPoint>],
    limit: f64,
    levels: &mut Vec<Vec<Combined>>,
) -> Option<Option<f64>> {
    levels.clear();
    levels.push(vec![Combined {
        value: 0.0,
        sent: 0.0,
        prev: 0,
        point: 0,
    }]);
    for front in fronts {
        let acc = levels.last().expect("the first level is pushed above");
        let mut next = Vec::with_capacity(acc.len() * front.len().min(64));
        for (a, c) in acc.iter().enumerate() {
            // Points come by increasing bits: stop at the first that does not fit.
            for (k, p) in front.iter().enumerate() {
                let sent = c.sent + p.sent_bits;
                if sent > limit {
                    break;
                }
                next.push(Combined {
                    value: c.value + p.value,
                    sent,
                    prev: a as u32,
                    point: k as u32,
                });
            }
            if next.len() > MOST_POINTS {
                return None;
            }
        }
        pareto(&mut next);
        if next.is_empty() {
            return Some(None);
        }
        levels.push(next);
    }
    // The last point of a Pareto front (bits up, value down) is its cheapest.
    Some(levels.last().and_then(|l| l.last()).map(|c| c.value))
}

/// Keeps the points of `points` that no other is at most in bits and value, by increasing
/// bits and strictly decreasing value.
fn pareto(points: &mut Vec<Combined>) {
    points.sort_unstable_by(|a, b| a.sent.total_cmp(&b.sent).then(a.value.total_cmp(&b.value)));
    let mut least = f64::INFINITY;
    points.retain(|c| {
        let keep = c.value < least;
        least = least.min(c.value);
        keep
    });
}

/// The point of each type's front that the cheapest combination of [`cheapest`] takes.
fn choice(levels: &[Vec<Combined>]) -> Vec<usize> {
    let m = levels.len() - 1;
    let mut chosen = vec![0; m];
    let mut at = levels[m].len() - 1;
    for z in (0..m).rev() {
        let c = levels[z + 1][at];
        chosen[z] = c.point as usize;
        at = c.prev as usize;
    }
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(value: f64, sent_bits: f64) -> FrontPoint {
        FrontPoint {
            value,
            sent_bits,
            entry: 0,
            conflicts: 0,
        }
    }

    /// The value and the bits of the choice [`choice`] reads from `levels`.
    fn totals(levels: &[Vec<Combined>], fronts: &[Vec<FrontPoint>]) -> (f64, f64) {
        let chosen = choice(levels);
        let points = || chosen.iter().zip(fronts).map(|(&k, f)| f[k]);
        (
            points().map(|p| p.value).sum(),
            points().map(|p| p.sent_bits).sum(),
        )
    }

    /// Every choice of one point per front, by brute force: the least value that fits.
    fn brute(fronts: &[Vec<FrontPoint>], limit: f64) -> Option<f64> {
        let mut best: Option<f64> = None;
        let mut idx = vec![0usize; fronts.len()];
        loop {
            let sent: f64 = idx.iter().zip(fronts).map(|(&k, f)| f[k].sent_bits).sum();
            let value: f64 = idx.iter().zip(fronts).map(|(&k, f)| f[k].value).sum();
            if sent <= limit && best.is_none_or(|b| value < b) {
                best = Some(value);
            }
            let mut z = 0;
            loop {
                if z == fronts.len() {
                    return best;
                }
                idx[z] += 1;
                if idx[z] < fronts[z].len() {
                    break;
                }
                idx[z] = 0;
                z += 1;
            }
        }
    }

    #[test]
    fn three_fronts_by_hand() {
        // Type 0: 10 J at 1 bit or 4 J at 5 bit; type 1: 7 J at 2 bit or 1 J at 6 bit;
        // type 2: 3 J at 1 bit. Within 8 bit: (4, 7, 3) = 14 J at 8 bit beats (10, 1, 3) at
        // 8 bit = 14 J (a tie) and (10, 7, 3) = 20 J; within 7 bit only (10, 7, 3) = 20 J.
        let fronts = vec![
            vec![point(10.0, 1.0), point(4.0, 5.0)],
            vec![point(7.0, 2.0), point(1.0, 6.0)],
            vec![point(3.0, 1.0)],
        ];
        let mut levels = Vec::new();
        assert_eq!(cheapest(&fronts, 8.0, &mut levels), Some(Some(14.0)));
        assert_eq!(totals(&levels, &fronts), (14.0, 8.0));
        assert_eq!(cheapest(&fronts, 7.0, &mut levels), Some(Some(20.0)));
        assert_eq!(choice(&levels), vec![0, 0, 0]);
        assert_eq!(cheapest(&fronts, 3.0, &mut levels), Some(None));
    }

    #[test]
    fn products_agree_with_brute_force() {
        // A fixed pseudo-random stream (xorshift), so the test is the same on every run.
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for _ in 0..300 {
            let m = 1 + (next() % 4) as usize;
            let fronts: Vec<Vec<FrontPoint>> = (0..m)
                .map(|_| {
                    let k = 1 + (next() % 5) as usize;
                    let mut sent = 0.0;
                    let mut value = 100.0;
                    (0..k)
                        .map(|_| {
                            sent += (next() % 7) as f64 + 1.0;
                            value -= (next() % 9) as f64 + 1.0;
                            point(value, sent)
                        })
                        .collect()
                })
                .collect();
            let limit = (next() % 40) as f64;
            let mut levels = Vec::new();
            let got = cheapest(&fronts, limit, &mut levels).expect("small fronts");
            assert_eq!(got, brute(&fronts, limit));
            if let Some(v) = got {
                let (total, sent) = totals(&levels, &fronts);
                assert_eq!(total, v);
                assert!(sent <= limit);
            }
        }
    }
}
