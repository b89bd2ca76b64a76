//! Solving a model file (MPS or LP) with HiGHS, to check an export against the in-memory model.

#![allow(unsafe_code)]

use std::ffi::CString;
use std::path::Path;

use highs::{ColProblem, HighsModelStatus, Model, Sense};

use super::{configure, map_status, Mapped};
use crate::error::SolveError;
use crate::options::SolveOptions;

/// The answer of HiGHS for a model read from a file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FileSolution {
    /// HiGHS's model status.
    pub status: HighsModelStatus,
    /// Objective value, in the file's units (J for uavflow exports); `None` without a solution.
    pub objective: Option<f64>,
}

/// Reads `path` (free MPS or CPLEX LP, by extension) with HiGHS's own reader and solves it.
pub fn solve_model_file(path: &Path, options: &SolveOptions) -> Result<FileSolution, SolveError> {
    let fail = |message: String| SolveError::Backend {
        solver: "highs",
        message,
    };
    let c_path = CString::new(path.to_string_lossy().as_bytes())
        .map_err(|_| fail(format!("path {} contains a NUL byte", path.display())))?;
    let mut model: Model = ColProblem::default().optimise(Sense::Minimise);
    configure(&mut model, options, options.absolute_gap_j());
    // SAFETY: `model` owns a live Highs instance (created by `Model::new`) for the duration of
    // the call, and `c_path` is a NUL-terminated string that outlives it.
    let status = unsafe { highs_sys::Highs_readModel(model.as_mut_ptr(), c_path.as_ptr()) };
    if status == highs_sys::STATUS_ERROR {
        return Err(fail(format!("HiGHS cannot read {}", path.display())));
    }
    let solved = model
        .try_solve()
        .map_err(|e| fail(format!("HiGHS failed on {}: {e:?}", path.display())))?;
    let status = solved.status();
    let objective = (map_status(status) == Mapped::Optimal).then(|| solved.objective_value());
    Ok(FileSolution { status, objective })
}

/// Branch-and-bound nodes HiGHS explored (`mip_node_count`, a 64-bit info value that the
/// `highs` crate's `int_info_value` cannot read); 0 when HiGHS does not report it.
pub(crate) fn mip_node_count(solved: &highs::SolvedModel) -> u64 {
    let mut value: i64 = 0;
    // SAFETY: `solved` owns a live Highs instance for the duration of the call; the name is a
    // NUL-terminated literal and `value` a valid i64 to write to.
    let status = unsafe {
        highs_sys::Highs_getInt64InfoValue(solved.as_ptr(), c"mip_node_count".as_ptr(), &mut value)
    };
    if status == highs_sys::STATUS_ERROR {
        0
    } else {
        value.max(0) as u64
    }
}
