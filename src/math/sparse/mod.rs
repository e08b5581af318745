//! Sparse linear algebra on faer 0.24, for every layer:
//!
//! - `pattern_lu`: the model's fixed sparsity pattern ([`SparsePattern`]) and the sparse LU
//!   of its system ([`SparseLu`]), symbolic analysis once, numeric factorisation and solves
//!   in preallocated scratch;
//! - `ldlt`: a simplicial LDL^T that reports the inertia (Sturm-sequence counts) and the
//!   first pivot that is not positive;
//! - `ops`: products, sub-matrices, combinations and connected components of
//!   [`Sparse`] matrices.
//!
//! Failures are [`LuFailure`] (the LU) and [`SparseError`] (everything else); they name
//! the operation and the index at fault, and the layers above map them into their own
//! errors (the FE module's `FeError`, the solvers' `SolveError`).

mod ldlt;
mod ops;
mod pattern_lu;
mod triangular;

pub(crate) use ldlt::Ldlt;
pub(crate) use ops::{
    asymmetry, col, combine, components, diagonal, index_map, spmm, spmv, submatrix,
    submatrix_dense, to_dense,
};
pub use pattern_lu::{LuFailure, SparseLu, SparsePattern};

use faer::sparse::{CreationError, SparseColMat};

/// Sparse column-major matrix (`usize` indices, `f64` values).
pub type Sparse = SparseColMat<usize, f64>;

/// Why a sparse operation other than the LU failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SparseError {
    /// An entry lies outside the matrix being built.
    #[error("{operation}: entry ({row}, {col}) is outside the matrix")]
    OutOfBounds {
        /// What was being built (`"sub-matrix"`, `"combination"`, `"sparse assembly"`).
        operation: &'static str,
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
    },
    /// Memory could not be allocated, or an index overflowed.
    #[error("{operation}: out of memory (or index overflow)")]
    OutOfMemory {
        /// What was being built or factorised.
        operation: &'static str,
    },
    /// A pivot of an LDL^T factorisation is exactly zero.
    #[error("LDL^T: zero pivot at index {index}")]
    ZeroPivot {
        /// Index (original numbering) of the pivot.
        index: usize,
    },
    /// A pivot of a matrix that must be positive definite is not clearly positive.
    #[error("LDL^T: non-positive pivot at index {index}")]
    NonPositivePivot {
        /// Index (original numbering) of the pivot.
        index: usize,
    },
    /// faer returned a supernodal factor where a simplicial one was forced.
    #[error("LDL^T: expected a simplicial factor")]
    NotSimplicial,
}

impl SparseError {
    /// The error of building a matrix from triplets in `operation`.
    pub(crate) fn creation(operation: &'static str, e: CreationError) -> Self {
        match e {
            CreationError::OutOfBounds { row, col } => Self::OutOfBounds {
                operation,
                row,
                col,
            },
            CreationError::Generic(_) => Self::OutOfMemory { operation },
        }
    }

    /// The index of the pivot at fault, for a zero or non-positive pivot.
    pub fn pivot_index(&self) -> Option<usize> {
        match self {
            Self::ZeroPivot { index } | Self::NonPositivePivot { index } => Some(*index),
            _ => None,
        }
    }
}
