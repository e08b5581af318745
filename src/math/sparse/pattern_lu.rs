//! The model's sparse system: a fixed compressed-column pattern computed once per model and
//! a sparse LU whose symbolic analysis is done once and whose numeric factorisation and
//! solves reuse preallocated scratch (numerics-notes section 1: "keep the sparsity pattern
//! fixed per Model").

use super::triangular::TriangularFactors;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::lu::simplicial::{
    SimplicialLu, factorize_simplicial_numeric_lu, factorize_simplicial_numeric_lu_scratch,
};
use faer::sparse::linalg::lu::{
    LuRef, LuSymbolicParams, NumericLu, SymbolicLu, factorize_symbolic_lu,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par};

/// A square compressed-column sparsity pattern with sorted row indices.
#[derive(Clone, Debug)]
pub struct SparsePattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
}

impl SparsePattern {
    /// Build from (row, col) entries; duplicates are merged.
    pub fn from_entries(n: usize, entries: &[(usize, usize)]) -> Self {
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(r, c) in entries {
            cols[c].push(r);
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for col in &mut cols {
            col.sort_unstable();
            col.dedup();
            row_idx.extend_from_slice(col);
            col_ptr.push(row_idx.len());
        }
        Self {
            n,
            col_ptr,
            row_idx,
        }
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) in the value array, if it is in the pattern.
    pub fn index(&self, row: usize, col: usize) -> Option<usize> {
        let (a, b) = (self.col_ptr[col], self.col_ptr[col + 1]);
        self.row_idx[a..b].binary_search(&row).ok().map(|k| a + k)
    }

    /// Row index of each stored value (column-major order).
    pub fn row_indices(&self) -> &[usize] {
        &self.row_idx
    }

    /// Column pointers.
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// `y += A x` for values in this pattern.
    pub fn mul_add(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        for c in 0..self.n {
            let xc = x[c];
            for k in self.col_ptr[c]..self.col_ptr[c + 1] {
                y[self.row_idx[k]] += values[k] * xc;
            }
        }
    }

    fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        SymbolicSparseColMatRef::new_checked(self.n, self.n, &self.col_ptr, None, &self.row_idx)
    }
}

/// Why a sparse factorisation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LuFailure {
    /// The structure is singular, or a pivot was zero or not finite; `index` is the
    /// (permuted-back) unknown where elimination failed, when known.
    #[error("sparse LU: singular matrix{}", index.map(|i| format!(" (unknown {i})")).unwrap_or_default())]
    Singular {
        /// Unknown (row of the original system) most likely responsible.
        index: Option<usize>,
    },
    /// Memory could not be allocated.
    #[error("sparse LU: out of memory")]
    OutOfMemory,
}

/// Sparse LU with a fixed pattern: symbolic analysis once per distinct set of nonzero
/// entries, numeric factorisation per call.
///
/// Entries that are exactly zero in the values being factorised are dropped before the
/// analysis (the diagonal is always kept). The model's pattern is the union of everything
/// an element may ever touch, and most of it is zero in a given state: the torsional chain
/// of 100 disks has 19 228 pattern entries of which 2 686 are nonzero (a spring's 6x6 blocks
/// with only the spin-axis terms set, a body's mass block that is diagonal). Factorising the
/// nonzeros only is the same matrix, exactly, at a fraction of the fill, so the repeated
/// triangular solves of a reused factorisation cost a fraction too. The analysis is
/// redone only when the set of nonzeros changes between factorisations.
///
/// [`SparseLu::for_repeated_solves`] factorises left-looking (simplicial) and keeps the
/// factors as plain columns (`math/sparse/triangular.rs`), whose solve skips faer's permutation copies (the
/// 100-disk chain runs 3 % faster); for solvers that solve many times per factorisation
/// (time integration).
///
/// # Example
/// ```
/// use driveline::math::sparse::{SparseLu, SparsePattern};
/// // a full 2x2 pattern; the values leave the off-diagonal entries exactly zero
/// let p = SparsePattern::from_entries(2, &[(0, 0), (1, 0), (0, 1), (1, 1)]);
/// let mut lu = SparseLu::for_repeated_solves(p);
/// lu.factor(&[2.0, 0.0, 0.0, 4.0]).unwrap(); // column-major: a00, a10, a01, a11
/// assert_eq!(lu.factored_nnz(), Some(2)); // only the diagonal is factorised
/// let mut x = [1.0, 1.0];
/// lu.solve_in_place(&mut x).unwrap();
/// assert_eq!(x, [0.5, 0.25]);
/// ```
pub struct SparseLu {
    pattern: SparsePattern,
    /// Simplicial factors with the fused-permutation solve, instead of faer's general LU.
    repeated_solves: Option<RepeatedSolves>,
    /// Position in the full pattern of each entry factorised, with its pattern.
    active: Option<ActivePattern>,
    kept_scratch: Vec<usize>,
    reduced_values: Vec<f64>,
    numeric: NumericLu<usize, f64>,
    factor_scratch: MemBuffer,
    solve_scratch: MemBuffer,
    factored: bool,
    analyses: usize,
    par: Par,
}

/// The simplicial path of [`SparseLu::for_repeated_solves`].
#[derive(Default)]
struct RepeatedSolves {
    lu: SimplicialLu<usize, f64>,
    row_perm: Vec<usize>,
    row_perm_inv: Vec<usize>,
    factors: TriangularFactors,
}

/// The nonzero sub-pattern a factorisation was analysed for.
struct ActivePattern {
    kept: Vec<usize>,
    pattern: SparsePattern,
    symbolic: SymbolicLu<usize>,
}

impl std::fmt::Debug for SparseLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseLu")
            .field("n", &self.pattern.n)
            .field("nnz", &self.pattern.nnz())
            .field("factored_nnz", &self.active.as_ref().map(|a| a.kept.len()))
            .field("factored", &self.factored)
            .finish()
    }
}

impl SparseLu {
    /// A solver for matrices in `pattern` (the analysis waits for the first values).
    pub fn new(pattern: SparsePattern) -> Self {
        Self {
            pattern,
            repeated_solves: None,
            active: None,
            kept_scratch: Vec::new(),
            reduced_values: Vec::new(),
            numeric: NumericLu::new(),
            factor_scratch: MemBuffer::new(StackReq::EMPTY),
            solve_scratch: MemBuffer::new(StackReq::EMPTY),
            factored: false,
            analyses: 0,
            // Sequential: the systems here are small enough that threads cost more than
            // they save (rust-deps.md: 1.77 ms sequential vs 2.36 ms on 2 threads, n = 300).
            par: Par::Seq,
        }
    }

    /// A solver for many solves per factorisation (see the type's documentation).
    pub fn for_repeated_solves(pattern: SparsePattern) -> Self {
        Self {
            repeated_solves: Some(RepeatedSolves::default()),
            ..Self::new(pattern)
        }
    }

    /// The pattern the values must follow.
    pub fn pattern(&self) -> &SparsePattern {
        &self.pattern
    }

    /// Entries of the last factorisation (the nonzeros and the diagonal), if any.
    pub fn factored_nnz(&self) -> Option<usize> {
        self.active.as_ref().map(|a| a.kept.len())
    }

    /// Symbolic analyses done so far (one per distinct set of nonzeros factorised).
    pub fn analyses(&self) -> usize {
        self.analyses
    }

    /// Numeric factorisation of the matrix with `values` in [`Self::pattern`] order.
    pub fn factor(&mut self, values: &[f64]) -> Result<(), LuFailure> {
        self.factored = false;
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(LuFailure::Singular {
                index: Some(self.pattern.row_idx[k]),
            });
        }
        let p = &self.pattern;
        self.kept_scratch.clear();
        for c in 0..p.n {
            for k in p.col_ptr[c]..p.col_ptr[c + 1] {
                if values[k] != 0.0 || p.row_idx[k] == c {
                    self.kept_scratch.push(k);
                }
            }
        }
        if self
            .active
            .as_ref()
            .is_none_or(|a| a.kept != self.kept_scratch)
        {
            self.analyse()?;
        }
        let active = self.active.as_ref().expect("analysed above");
        self.reduced_values.clear();
        self.reduced_values
            .extend(active.kept.iter().map(|&k| values[k]));
        let a = SparseColMatRef::new(active.pattern.symbolic(), &self.reduced_values);
        let stack = MemStack::new(&mut self.factor_scratch);
        if let Some(rs) = self.repeated_solves.as_mut() {
            let n = self.pattern.n;
            rs.row_perm.resize(n, 0);
            rs.row_perm_inv.resize(n, 0);
            let col_perm = active.symbolic.col_perm();
            return match factorize_simplicial_numeric_lu(
                &mut rs.row_perm,
                &mut rs.row_perm_inv,
                &mut rs.lu,
                a,
                col_perm,
                stack,
            ) {
                Ok(()) => {
                    rs.factors = TriangularFactors::from_faer(
                        rs.lu.l_factor_unsorted(),
                        rs.lu.u_factor_unsorted(),
                        &rs.row_perm,
                        col_perm.arrays().0,
                    );
                    self.factored = true;
                    Ok(())
                }
                Err(faer::sparse::linalg::LuError::SymbolicSingular { index }) => {
                    Err(LuFailure::Singular { index: Some(index) })
                }
                Err(_) => Err(LuFailure::OutOfMemory),
            };
        }
        match active.symbolic.factorize_numeric_lu(
            &mut self.numeric,
            a,
            self.par,
            stack,
            Default::default(),
        ) {
            Ok(_) => {
                self.factored = true;
                Ok(())
            }
            Err(faer::sparse::linalg::LuError::SymbolicSingular { index }) => {
                Err(LuFailure::Singular { index: Some(index) })
            }
            Err(_) => Err(LuFailure::OutOfMemory),
        }
    }

    /// Symbolic analysis (fill-reducing ordering, elimination structure) of the entries in
    /// `kept_scratch`.
    fn analyse(&mut self) -> Result<(), LuFailure> {
        self.active = None;
        let p = &self.pattern;
        let kept = std::mem::take(&mut self.kept_scratch);
        let mut col_ptr = Vec::with_capacity(p.n + 1);
        let mut row_idx = Vec::with_capacity(kept.len());
        col_ptr.push(0);
        let mut next = 0;
        for c in 0..p.n {
            while next < kept.len() && kept[next] < p.col_ptr[c + 1] {
                row_idx.push(p.row_idx[kept[next]]);
                next += 1;
            }
            col_ptr.push(row_idx.len());
        }
        let pattern = SparsePattern {
            n: p.n,
            col_ptr,
            row_idx,
        };
        let params = if self.repeated_solves.is_some() {
            LuSymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
                ..Default::default()
            }
        } else {
            LuSymbolicParams::default()
        };
        let symbolic = factorize_symbolic_lu(pattern.symbolic(), params)
            .map_err(|_| LuFailure::OutOfMemory)?;
        let factor_req = if self.repeated_solves.is_some() {
            factorize_simplicial_numeric_lu_scratch::<usize, f64>(p.n, p.n)
        } else {
            symbolic.factorize_numeric_lu_scratch::<f64>(self.par, Default::default())
        };
        let solve_req = symbolic.solve_in_place_scratch::<f64>(1, self.par);
        self.factor_scratch = MemBuffer::new(factor_req);
        self.solve_scratch = MemBuffer::new(solve_req);
        self.numeric = NumericLu::new();
        self.analyses += 1;
        self.active = Some(ActivePattern {
            kept,
            pattern,
            symbolic,
        });
        Ok(())
    }

    /// Whether a valid factorisation is held.
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// Solve `A x = b` in place. Returns `Err` with the first non-finite unknown if the
    /// factorisation was numerically singular (faer does not stop on a zero pivot).
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LuFailure> {
        let Some(active) = self.active.as_ref().filter(|_| self.factored) else {
            return Err(LuFailure::Singular { index: None });
        };
        if let Some(rs) = self.repeated_solves.as_mut() {
            return match rs.factors.solve_in_place(rhs) {
                Some(i) => Err(LuFailure::Singular { index: Some(i) }),
                None => Ok(()),
            };
        }
        let lu = LuRef::new_unchecked(&active.symbolic, &self.numeric);
        let n = rhs.len();
        let mat = MatMut::from_column_major_slice_mut(rhs, n, 1);
        let stack = MemStack::new(&mut self.solve_scratch);
        lu.solve_in_place_with_conj(Conj::No, mat, self.par, stack);
        match rhs.iter().position(|v| !v.is_finite()) {
            Some(i) => Err(LuFailure::Singular { index: Some(i) }),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A full n x n pattern (the values set some of its entries exactly zero).
    fn full_pattern(n: usize) -> SparsePattern {
        let entries: Vec<(usize, usize)> =
            (0..n).flat_map(|r| (0..n).map(move |c| (r, c))).collect();
        SparsePattern::from_entries(n, &entries)
    }

    /// The values of `p` taken from the dense matrix `a(row, col)`.
    fn values_of(p: &SparsePattern, a: impl Fn(usize, usize) -> f64) -> Vec<f64> {
        let mut v = vec![0.0; p.nnz()];
        for c in 0..p.n() {
            for k in p.col_ptr()[c]..p.col_ptr()[c + 1] {
                v[k] = a(p.row_indices()[k], c);
            }
        }
        v
    }

    /// Solving with the exact zeros dropped gives the dense solution (checked by the
    /// residual A x - b, independent of the factorisation), and the analysis is redone only
    /// when the set of nonzeros changes.
    #[test]
    fn dropping_exact_zeros_solves_the_same_system() {
        let p = full_pattern(4);
        // a KKT-like matrix: zero diagonal in the last row, zeros off the diagonal
        let a1 = [
            [4.0, 0.0, 1.0, 1.0],
            [0.0, 3.0, 0.0, 2.0],
            [1.0, 0.0, 5.0, 0.0],
            [1.0, 2.0, 0.0, 0.0],
        ];
        let mut a2 = a1;
        a2[0][1] = 0.5; // one more nonzero: a new analysis
        let b = [1.0, -2.0, 3.0, 0.5];
        let mut lu = SparseLu::new(p.clone());
        for (a, analyses) in [(a1, 1), (a1, 1), (a2, 2), (a2, 2)] {
            lu.factor(&values_of(&p, |r, c| a[r][c])).unwrap();
            let mut x = b.to_vec();
            lu.solve_in_place(&mut x).unwrap();
            for r in 0..4 {
                let ax: f64 = (0..4).map(|c| a[r][c] * x[c]).sum();
                assert!((ax - b[r]).abs() < 1e-14, "row {r}: {ax} vs {}", b[r]);
            }
            assert_eq!(lu.analyses(), analyses);
        }
        // the nonzeros plus the (kept) zero diagonal of the last row
        let nonzeros = a2.iter().flatten().filter(|v| **v != 0.0).count();
        assert_eq!(lu.factored_nnz(), Some(nonzeros + 1));
    }

    /// The simplicial factors with the fused-permutation solve give faer's general solution
    /// on a sparse, unsymmetric, pivoting-prone system (a KKT block with zero diagonal),
    /// to round-off.
    #[test]
    fn repeated_solves_path_agrees_with_the_general_lu() {
        let n = 60;
        let mut entries = Vec::new();
        let mut dense = vec![vec![0.0; n]; n];
        // pseudo-random but fixed: a banded matrix with a few far couplings
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
        };
        for r in 0..n {
            for c in 0..n {
                let near = r.abs_diff(c) <= 2;
                let far = (r * 7 + c * 3) % 17 == 0;
                if near || far {
                    entries.push((r, c));
                    // rows 50.. are constraint rows: zero diagonal, force pivoting
                    dense[r][c] = if r == c && r >= 50 { 0.0 } else { rnd() };
                }
            }
            if r < 50 {
                dense[r][r] += 3.0;
            }
        }
        let p = SparsePattern::from_entries(n, &entries);
        let v = values_of(&p, |r, c| dense[r][c]);
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut general = SparseLu::new(p.clone());
        let mut repeated = SparseLu::for_repeated_solves(p.clone());
        general.factor(&v).unwrap();
        repeated.factor(&v).unwrap();
        let (mut x1, mut x2) = (b.clone(), b.clone());
        general.solve_in_place(&mut x1).unwrap();
        for _ in 0..3 {
            // the factors are reused: each solve starts from b again
            x2.copy_from_slice(&b);
            repeated.solve_in_place(&mut x2).unwrap();
        }
        let scale = x1.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let diff = x1
            .iter()
            .zip(&x2)
            .fold(0.0f64, |m, (a, c)| m.max((a - c).abs()));
        assert!(diff < 1e-12 * scale, "difference {diff:e} of {scale:e}");
        for r in 0..n {
            let ax: f64 = (0..n).map(|c| dense[r][c] * x2[c]).sum();
            assert!(
                (ax - b[r]).abs() < 1e-12,
                "row {r}: residual {:e}",
                ax - b[r]
            );
        }
    }

    /// A matrix singular in its nonzero structure is reported, not solved.
    #[test]
    fn structurally_singular_values_are_reported() {
        let p = full_pattern(4);
        let a = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        for mut lu in [
            SparseLu::new(p.clone()),
            SparseLu::for_repeated_solves(p.clone()),
        ] {
            let r = lu.factor(&values_of(&p, |r, c| a[r][c]));
            let solved = r.is_ok() && lu.solve_in_place(&mut [1.0; 4]).is_ok();
            assert!(!solved, "a zero row must not solve");
        }
    }
}
