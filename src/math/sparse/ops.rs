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
///
/// Row j of A (its row-major copy) is merged with column j of A (its column-major copy,
/// which sorts and sums any duplicated entries): both have sorted, distinct indices, so one
/// pass per j visits every pair (i, j) and (j, i) without a map.
pub(crate) fn asymmetry(a: SparseColMatRef<'_, usize, f64>, sign: f64) -> f64 {
    let amax = a.val().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if amax == 0.0 {
        return 0.0;
    }
    let n = a.nrows().min(a.ncols());
    let Ok(rows) = a.to_row_major() else {
        return f64::INFINITY; // no memory for the copy: report "not symmetric"
    };
    let Ok(cols) = rows.as_ref().to_col_major() else {
        return f64::INFINITY;
    };
    let mut worst: f64 = 0.0;
    for j in 0..n {
        let (ra, va) = col(cols.as_ref(), j);
        let (rt, vt) = (rows.col_idx_of_row_raw(j), rows.val_of_row(j));
        let (mut p, mut q) = (0, 0);
        while p < ra.len() || q < rt.len() {
            let (x, y) = match (ra.get(p), rt.get(q)) {
                (Some(&i), Some(&k)) if i == k => {
                    p += 1;
                    q += 1;
                    (va[p - 1], vt[q - 1])
                }
                (Some(&i), Some(&k)) if i < k => {
                    p += 1;
                    (va[p - 1], 0.0)
                }
                (Some(_), None) => {
                    p += 1;
                    (va[p - 1], 0.0)
                }
                _ => {
                    q += 1;
                    (0.0, vt[q - 1])
                }
            };
            worst = worst.max((x - sign * y).abs());
        }
    }
    // entries beyond the square part have no transposed partner
    for j in n..a.ncols() {
        worst = col(cols.as_ref(), j)
            .1
            .iter()
            .fold(worst, |w, x| w.max(x.abs()));
    }
    for i in n..a.nrows() {
        worst = rows.val_of_row(i).iter().fold(worst, |w, x| w.max(x.abs()));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn from(n: usize, m: usize, entries: &[(usize, usize, f64)]) -> Sparse {
        let t: Vec<Triplet<usize, usize, f64>> = entries
            .iter()
            .map(|&(i, j, v)| Triplet::new(i, j, v))
            .collect();
        Sparse::try_new_from_triplets(n, m, &t).unwrap()
    }

    /// The merge over sorted rows and columns equals the definition, max |a_ij - s a_ji|
    /// over all pairs divided by max |a|, computed here entry by entry on a dense copy.
    #[test]
    fn asymmetry_equals_the_dense_definition() {
        let a = from(
            4,
            4,
            &[
                (0, 0, 2.0),
                (1, 0, 1.0),
                (0, 1, 1.0 + 1e-9),
                (3, 1, -0.5),
                (2, 2, 4.0),
                (1, 3, 0.25),
                (3, 3, 1.0),
            ],
        );
        let d = to_dense(a.as_ref());
        for sign in [1.0, -1.0] {
            let mut worst: f64 = 0.0;
            for i in 0..4 {
                for j in 0..4 {
                    worst = worst.max((d[(i, j)] - sign * d[(j, i)]).abs());
                }
            }
            assert_eq!(asymmetry(a.as_ref(), sign), worst / 4.0);
        }
        let sym = from(3, 3, &[(0, 0, 1.0), (2, 0, 3.0), (0, 2, 3.0), (1, 1, 2.0)]);
        assert_eq!(asymmetry(sym.as_ref(), 1.0), 0.0);
        let rect = from(2, 3, &[(0, 0, 1.0), (1, 2, 2.0)]);
        assert_eq!(asymmetry(rect.as_ref(), 1.0), 1.0);
    }
}
