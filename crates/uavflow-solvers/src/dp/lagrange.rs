//! Lagrangian prices for the coupled search: a price on every coupling row of a node (a UAV's
//! load or energy limit, or a split over several types) makes the types' DPs avoid the UAVs
//! they would overload together; for any prices at least 0, the sum of the priced optima minus
//! the priced limits bounds the node's optimum from below.

use super::single::TypeSolution;
use super::split::{own_limits, used, Resource, Split};
use crate::costs::Costs;

/// The coupling rows of a node: every UAV's finite load and energy limit over all `types`
/// data types, then the node's splits over two or more types (a split over one type is a cap
/// of that type's DP instead).
pub(super) fn rows(costs: &Costs, types: usize, splits: &[Split]) -> Vec<Split> {
    own_limits(costs, types)
        .chain(splits.iter().copied().filter(|s| s.types.count_ones() > 1))
        .collect()
}

/// What forest `sol` uses of `row`'s resource at its UAV (bit or J).
pub(super) fn usage(sol: &TypeSolution, row: &Split) -> f64 {
    used(sol, row.uav, row.resource)
}

/// Prices of a node's rows.
#[derive(Debug, Clone)]
pub(super) struct Prices {
    /// The rows priced.
    pub rows: Vec<Split>,
    /// Price of each row, J per bit (load) or J per J (energy), at least 0.
    pub price: Vec<f64>,
}

impl Prices {
    /// What the prices subtract from the bound: sum over rows of price * limit, J.
    pub fn charge(&self) -> f64 {
        self.rows
            .iter()
            .zip(&self.price)
            .map(|(r, p)| p * r.limit)
            .sum()
    }

    /// Writes type z's DP weights (`base`, the objective's weight w_i / min_j w_j, + the prices
    /// of the energy rows containing z) and load prices (the prices of the load rows containing
    /// z), per UAV.
    pub fn weights(&self, z: usize, base: &[f64], weight: &mut [f64], price: &mut [f64]) {
        weight.copy_from_slice(base);
        price.iter_mut().for_each(|p| *p = 0.0);
        for (r, &p) in self.rows.iter().zip(&self.price) {
            if r.types >> z & 1 == 1 {
                match r.resource {
                    Resource::Load => price[r.uav] += p,
                    Resource::Energy => weight[r.uav] += p,
                }
            }
        }
    }
}
