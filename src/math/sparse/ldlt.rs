//! Simplicial sparse LDL^T that also reports the inertia (number of negative pivots), which
//! gives Sturm-sequence eigenvalue counts (Bathe, *Finite Element Procedures*, 2nd ed.
//! 2014, sec. 11.4.3: the number of negative pivots of K - sigma M equals the number of
//! eigenvalues below sigma).

use super::SparseError;
use super::ops::diagonal;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::{LdltError, LdltRegularization};
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LdltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::{Conj, Mat, MatMut, MatRef, Par, Side};

/// Relative size below which a pivot of [`Ldlt::positive_definite`] counts as not positive.
const SPD_PIVOT_TOLERANCE: f64 = 1e-11;

/// Simplicial sparse LDL^T (AMD ordering, no pivoting) of a symmetric matrix, lower
/// triangle read. Without pivoting it is the classical structural Sturm-count tool; it is
/// used on SPD matrices and on shifted K - sigma M, which are well conditioned for it away
/// from the eigenvalues.
pub(crate) struct Ldlt {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    /// Pivots D in original DOF numbering.
    pivots: Vec<f64>,
}

impl Ldlt {
    /// Factorises `a`. An exactly zero pivot is [`SparseError::ZeroPivot`] at its original
    /// index.
    pub fn new(a: SparseColMatRef<'_, usize, f64>) -> Result<Self, SparseError> {
        let out_of_memory = |_| SparseError::OutOfMemory {
            operation: "LDL^T factorisation",
        };
        let symbolic = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
                ..Default::default()
            },
        )
        .map_err(out_of_memory)?;
        let mut values = vec![0.0; symbolic.len_val()];
        let mut buf = MemBuffer::try_new(
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
        )
        .map_err(|_| SparseError::OutOfMemory {
            operation: "LDL^T factorisation",
        })?;
        let fwd: Vec<usize> = match symbolic.perm() {
            Some(p) => p.arrays().0.to_vec(),
            None => (0..a.nrows()).collect(),
        };
        if let Err(e) = symbolic.factorize_numeric_ldlt(
            &mut values,
            a,
            Side::Lower,
            LdltRegularization::default(),
            Par::Seq,
            MemStack::new(&mut buf),
            Default::default(),
        ) {
            let LdltError::ZeroPivot { index } = e;
            return Err(SparseError::ZeroPivot {
                index: fwd.get(index).copied().unwrap_or(index),
            });
        }
        let col_ptr = match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => s.col_ptr().to_vec(),
            SymbolicCholeskyRaw::Supernodal(_) => return Err(SparseError::NotSimplicial),
        };
        let mut pivots = vec![0.0; a.nrows()];
        for (j, &orig) in fwd.iter().enumerate() {
            pivots[orig] = values[col_ptr[j]];
        }
        Ok(Self {
            symbolic,
            values,
            pivots,
        })
    }

    /// Factorises a matrix that must be positive definite: a pivot that is not clearly
    /// positive (see [`Self::first_non_positive`]) is [`SparseError::NonPositivePivot`], an
    /// exactly zero one [`SparseError::ZeroPivot`], both at the original index.
    pub fn positive_definite(a: SparseColMatRef<'_, usize, f64>) -> Result<Self, SparseError> {
        let f = Self::new(a)?;
        match f.first_non_positive(&diagonal(a), SPD_PIVOT_TOLERANCE) {
            Some(index) => Err(SparseError::NonPositivePivot { index }),
            None => Ok(f),
        }
    }

    /// Number of negative pivots = number of negative eigenvalues (Sylvester's law of inertia).
    pub fn negative_pivots(&self) -> usize {
        self.pivots.iter().filter(|&&d| d < 0.0).count()
    }

    /// First original index whose pivot is not clearly positive: D_j <= rel * |A_jj|
    /// (a rigid-body mode left free shows up as a round-off pivot ~1e-16 A_jj).
    pub fn first_non_positive(&self, diag: &[f64], rel: f64) -> Option<usize> {
        (0..self.pivots.len())
            .filter(|&j| self.pivots[j] <= rel * diag[j].abs())
            .min()
    }

    /// Solves A X = B in place.
    pub fn solve_in_place(&self, mut rhs: MatMut<'_, f64>) {
        let k = rhs.ncols();
        let mut buf = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(k, Par::Seq));
        LdltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs.as_mut(),
            Par::Seq,
            MemStack::new(&mut buf),
        );
    }

    /// A^-1 B.
    pub fn solve(&self, rhs: MatRef<'_, f64>) -> Mat<f64> {
        let mut x = rhs.to_owned();
        self.solve_in_place(x.as_mut());
        x
    }
}
