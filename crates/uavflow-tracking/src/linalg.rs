//! Checks and factorisations shared by the models and the filter: finiteness, symmetry and
//! Cholesky factorisation with typed errors.

use nalgebra::allocator::Allocator;
use nalgebra::{Cholesky, DefaultAllocator, Dim, OMatrix};

use crate::error::TrackingError;

/// Relative tolerance of the symmetry check: |A_ij - A_ji| <= tol * max |A_kl|.
pub(crate) const SYMMETRY_TOL: f64 = 1e-9;

/// `Err(NotFinite)` unless every entry of `values` is finite.
pub(crate) fn finite<'a>(
    what: &'static str,
    values: impl IntoIterator<Item = &'a f64>,
) -> Result<(), TrackingError> {
    if values.into_iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(TrackingError::NotFinite { what })
    }
}

/// `Err(NotPositiveDefinite)` unless the finite square matrix `a` is symmetric within
/// [`SYMMETRY_TOL`] relative to its largest entry.
pub(crate) fn symmetric<D: Dim>(
    what: &'static str,
    a: &OMatrix<f64, D, D>,
) -> Result<(), TrackingError>
where
    DefaultAllocator: Allocator<D, D>,
{
    finite(what, a.iter())?;
    let scale = a.amax();
    let n = a.nrows();
    for i in 0..n {
        for j in i + 1..n {
            if (a[(i, j)] - a[(j, i)]).abs() > SYMMETRY_TOL * scale {
                return Err(TrackingError::NotPositiveDefinite { what });
            }
        }
    }
    Ok(())
}

/// (A + A^T) / 2: removes the rounding asymmetry of computed symmetric matrices.
pub(crate) fn symmetrize<D: Dim>(a: OMatrix<f64, D, D>) -> OMatrix<f64, D, D>
where
    DefaultAllocator: Allocator<D, D>,
{
    let t = a.transpose();
    (a + t) * 0.5
}

/// The Cholesky factorisation of the symmetric matrix `a`, or `Err(NotPositiveDefinite)` if it
/// is not finite, not symmetric or not positive definite.
pub(crate) fn cholesky<D: Dim>(
    what: &'static str,
    a: &OMatrix<f64, D, D>,
) -> Result<Cholesky<f64, D>, TrackingError>
where
    DefaultAllocator: Allocator<D, D>,
{
    symmetric(what, a)?;
    let chol = Cholesky::new(a.clone()).ok_or(TrackingError::NotPositiveDefinite { what })?;
    // A factor with a zero or non-finite diagonal would make the solves produce inf or NaN.
    let l = chol.l_dirty();
    if (0..l.nrows()).all(|i| l[(i, i)].is_finite() && l[(i, i)] > 0.0) {
        Ok(chol)
    } else {
        Err(TrackingError::NotPositiveDefinite { what })
    }
}
