//! Undamped modes of an FE system: the generalized symmetric eigenproblem K x = lambda M x
//! over the free DOFs, solved by [`crate::math::eigen`] (dense shift-inverted Cholesky for
//! small systems, sparse block shift-invert Lanczos with a Sturm check for large ones), the
//! shapes put back over every DOF of the system.

pub use crate::math::eigen::{
    DENSE_LIMIT, EigenMethod, EigenOptions, dense_generalized, hz_to_lambda, lambda_to_hz,
};
pub(crate) use crate::math::eigen::{Want, lowest_split, sturm_count};

use super::error::{FeError, FeResult, InputProblem};
use super::system::FeSystem;
use crate::math::eigen::lowest;
use crate::math::sparse;
use faer::Mat;

/// Eigenpairs, ascending. Shapes are mass-normalised (x^T M x = 1) and cover every DOF of
/// the system (zero at fixed DOFs).
#[derive(Debug, Clone)]
pub struct Modes {
    /// Eigenvalues lambda = omega^2 (rad^2/s^2); rigid modes give |lambda| ~ round-off.
    pub eigenvalues: Vec<f64>,
    /// Mode shapes, one column per mode, rows = system DOFs.
    pub shapes: Mat<f64>,
}

impl Modes {
    /// Number of modes.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }
    /// True if there are no modes.
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }
    /// Natural frequencies (Hz), sign(lambda) sqrt(|lambda|) / 2 pi (a rigid mode may come
    /// out as a tiny negative number).
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues.iter().map(|&l| lambda_to_hz(l)).collect()
    }
}

/// The `count` lowest modes of a system with its constraints (fixed DOFs removed).
pub fn modes(system: &FeSystem, count: usize, options: &EigenOptions) -> FeResult<Modes> {
    let free = system.free_dofs();
    if free.is_empty() {
        return Err(FeError::InvalidInput(InputProblem::AllFixed));
    }
    let map = sparse::index_map(system.n_dofs(), &free);
    let k = sparse::submatrix(system.k().as_ref(), &map, free.len(), &free)?;
    let m = sparse::submatrix(system.m().as_ref(), &map, free.len(), &free)?;
    let (lam, x) = lowest(k.as_ref(), m.as_ref(), count, options)?;
    let mut shapes = Mat::zeros(system.n_dofs(), lam.len());
    for (r, &g) in free.iter().enumerate() {
        for c in 0..lam.len() {
            shapes[(g, c)] = x[(r, c)];
        }
    }
    Ok(Modes {
        eigenvalues: lam,
        shapes,
    })
}

/// Number of eigenvalues of the constrained system below `frequency_hz` (Sturm sequence).
pub fn count_below(system: &FeSystem, frequency_hz: f64) -> FeResult<usize> {
    let free = system.free_dofs();
    let map = sparse::index_map(system.n_dofs(), &free);
    let k = sparse::submatrix(system.k().as_ref(), &map, free.len(), &free)?;
    let m = sparse::submatrix(system.m().as_ref(), &map, free.len(), &free)?;
    Ok(sturm_count(
        k.as_ref(),
        m.as_ref(),
        hz_to_lambda(frequency_hz),
    )?)
}
