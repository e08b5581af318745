//! Products, sub-matrices, combinations and the connected components of faer sparse
//! matrices (compressed columns, `usize` indices, `f64` values).

use super::{Sparse, SparseError};
use faer::sparse::linalg::matmul::sparse_dense_matmul;
use faer::sparse::{SparseColMatRef, Triplet};
use faer::{Accum, Mat, MatRef, Par};

/// Entries of column j: (row indices, values).
pub(crate) fn col(a: SparseColMatRef<'_, usize, f64>, j: usize) -> (&[usize], &[f64]) {
    let r = a.col_range(j);
    (&a.symbolic().row_idx()[r.clone()], &a.val()[r])
}

/// max |a_ij - sign a_ji| / max |a| (sign = +1: symmetry, -1: skew-symmetry).
pub(crate) fn asymmetry(a: SparseColMatRef<'_, usize, f64>, sign: f64) -> f64 {
    use std::collections::HashMap;
    let mut map: HashMap<(usize, usize), f64> = HashMap::new();
    let mut amax: f64 = 0.0;
    for j in 0..a.ncols() {
        let (ri, v) = col(a, j);
        for (&i, &x) in ri.iter().zip(v) {
            *map.entry((i, j)).or_insert(0.0) += x;
            amax = amax.max(x.abs());
        }
    }
    if amax == 0.0 {
        return 0.0;
    }
    let mut worst: f64 = 0.0;
    for (&(i, j), &x) in &map {
        let y = map.get(&(j, i)).copied().unwrap_or(0.0);
        worst = worst.max((x - sign * y).abs());
    }
    worst / amax
}

/// y = A x.
pub(crate) fn spmv(a: SparseColMatRef<'_, usize, f64>, x: &[f64]) -> Vec<f64> {
    let mut y = vec![0.0; a.nrows()];
    for j in 0..a.ncols() {
        let xj = x[j];
        if xj == 0.0 {
            continue;
        }
        let (ri, v) = col(a, j);
        for (&i, &aij) in ri.iter().zip(v) {
            y[i] += aij * xj;
        }
    }
    y
}

/// A X (sparse times dense).
pub(crate) fn spmm(a: SparseColMatRef<'_, usize, f64>, x: MatRef<'_, f64>) -> Mat<f64> {
    let mut y = Mat::zeros(a.nrows(), x.ncols());
    sparse_dense_matmul(y.as_mut(), Accum::Replace, a, x, 1.0, Par::Seq);
    y
}

/// Sub-matrix A[rows, cols] with `row_map[i]` = new row of old row i (or `usize::MAX` to drop).
pub(crate) fn submatrix(
    a: SparseColMatRef<'_, usize, f64>,
    row_map: &[usize],
    n_rows: usize,
    cols: &[usize],
) -> Result<Sparse, SparseError> {
    let mut t = Vec::new();
    for (c, &j) in cols.iter().enumerate() {
        let (ri, v) = col(a, j);
        for (&i, &x) in ri.iter().zip(v) {
            if row_map[i] != usize::MAX {
                t.push(Triplet::new(row_map[i], c, x));
            }
        }
    }
    Sparse::try_new_from_triplets(n_rows, cols.len(), &t)
        .map_err(|e| SparseError::creation("sub-matrix", e))
}

/// Dense sub-matrix A[rows, cols].
pub(crate) fn submatrix_dense(
    a: SparseColMatRef<'_, usize, f64>,
    row_map: &[usize],
    n_rows: usize,
    cols: &[usize],
) -> Mat<f64> {
    let mut d = Mat::zeros(n_rows, cols.len());
    for (c, &j) in cols.iter().enumerate() {
        let (ri, v) = col(a, j);
        for (&i, &x) in ri.iter().zip(v) {
            if row_map[i] != usize::MAX {
                d[(row_map[i], c)] += x;
            }
        }
    }
    d
}

/// Map old index -> new index for a list of kept indices.
pub(crate) fn index_map(n: usize, keep: &[usize]) -> Vec<usize> {
    let mut m = vec![usize::MAX; n];
    for (new, &old) in keep.iter().enumerate() {
        m[old] = new;
    }
    m
}

/// alpha A + beta B (same dimensions).
pub(crate) fn combine(
    alpha: f64,
    a: SparseColMatRef<'_, usize, f64>,
    beta: f64,
    b: SparseColMatRef<'_, usize, f64>,
) -> Result<Sparse, SparseError> {
    let mut t = Vec::with_capacity(a.compute_nnz() + b.compute_nnz());
    for (s, m) in [(alpha, a), (beta, b)] {
        for j in 0..m.ncols() {
            let (ri, v) = col(m, j);
            for (&i, &x) in ri.iter().zip(v) {
                t.push(Triplet::new(i, j, s * x));
            }
        }
    }
    Sparse::try_new_from_triplets(a.nrows(), a.ncols(), &t)
        .map_err(|e| SparseError::creation("combination", e))
}

/// Dense copy of a sparse matrix.
pub(crate) fn to_dense(a: SparseColMatRef<'_, usize, f64>) -> Mat<f64> {
    let mut d = Mat::zeros(a.nrows(), a.ncols());
    for j in 0..a.ncols() {
        let (ri, v) = col(a, j);
        for (&i, &x) in ri.iter().zip(v) {
            d[(i, j)] += x;
        }
    }
    d
}

/// Diagonal of a sparse matrix.
pub(crate) fn diagonal(a: SparseColMatRef<'_, usize, f64>) -> Vec<f64> {
    let mut d = vec![0.0; a.nrows()];
    for j in 0..a.ncols() {
        let (ri, v) = col(a, j);
        for (&i, &x) in ri.iter().zip(v) {
            if i == j {
                d[j] += x;
            }
        }
    }
    d
}

/// Connected components of the graph of the union of the patterns of `a` and `b`
/// (square, same size): each component as an ascending index list, components ordered by
/// their smallest index. Decoupled parts (e.g. the spans between interface nodes of a
/// shaft line) can then be solved separately.
pub(crate) fn components(
    a: SparseColMatRef<'_, usize, f64>,
    b: SparseColMatRef<'_, usize, f64>,
) -> Vec<Vec<usize>> {
    let n = a.nrows();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for m in [a, b] {
        for j in 0..n {
            let (ri, v) = col(m, j);
            for (&i, &x) in ri.iter().zip(v) {
                if x != 0.0 {
                    let (ra, rb) = (root(&mut parent, i), root(&mut parent, j));
                    if ra != rb {
                        parent[ra.max(rb)] = ra.min(rb);
                    }
                }
            }
        }
    }
    let mut label = vec![usize::MAX; n];
    let mut out: Vec<Vec<usize>> = Vec::new();
    for i in 0..n {
        let r = root(&mut parent, i);
        if label[r] == usize::MAX {
            label[r] = out.len();
            out.push(Vec::new());
        }
        out[label[r]].push(i);
    }
    out
}
