//! LU factors held as plain compressed columns for fast repeated solves.
//!
//! The transient integrator factorises rarely (a handful of times in 20 000 steps of the
//! torsional chain) and solves twice per step, so the solve is what costs. faer's general
//! solve permutes the right-hand side into a scratch matrix and back around its triangular
//! solves; here the permutations are fused into one gather before and one scatter after, the
//! diagonal of `U` is stored inverted, and the loops run over `u32` indices.

use faer::sparse::SparseColMatRef;

/// `P A Q = L U` with unit lower `L` and upper `U`, strictly triangular parts by column.
#[derive(Clone, Debug, Default)]
pub struct TriangularFactors {
    n: usize,
    /// `y[i] = b[row_perm[i]]` before the forward solve.
    row_perm: Vec<u32>,
    /// `x[col_perm[i]] = z[i]` after the backward solve.
    col_perm: Vec<u32>,
    l_ptr: Vec<u32>,
    l_idx: Vec<u32>,
    l_val: Vec<f64>,
    u_ptr: Vec<u32>,
    u_idx: Vec<u32>,
    u_val: Vec<f64>,
    u_inv_diag: Vec<f64>,
    work: Vec<f64>,
}

impl TriangularFactors {
    /// Copy the factors of a faer simplicial LU: `l` and `u` (row indices in pivoted order,
    /// unsorted), the row permutation `row_perm` (forward array) and the column permutation
    /// `col_perm` (forward array), as faer's simplicial solve uses them.
    pub fn from_faer(
        l: SparseColMatRef<'_, usize, f64>,
        u: SparseColMatRef<'_, usize, f64>,
        row_perm: &[usize],
        col_perm: &[usize],
    ) -> Self {
        let n = l.ncols();
        let mut f = Self {
            n,
            row_perm: row_perm.iter().map(|&i| i as u32).collect(),
            col_perm: col_perm.iter().map(|&i| i as u32).collect(),
            l_ptr: Vec::with_capacity(n + 1),
            u_ptr: Vec::with_capacity(n + 1),
            u_inv_diag: vec![0.0; n],
            work: vec![0.0; n],
            ..Default::default()
        };
        f.l_ptr.push(0);
        f.u_ptr.push(0);
        for j in 0..n {
            for (&i, &v) in l.row_idx_of_col_raw(j).iter().zip(l.val_of_col(j)) {
                if i != j && v != 0.0 {
                    f.l_idx.push(i as u32);
                    f.l_val.push(v);
                }
            }
            f.l_ptr.push(f.l_idx.len() as u32);
            for (&i, &v) in u.row_idx_of_col_raw(j).iter().zip(u.val_of_col(j)) {
                if i == j {
                    f.u_inv_diag[j] = 1.0 / v;
                } else if v != 0.0 {
                    f.u_idx.push(i as u32);
                    f.u_val.push(v);
                }
            }
            f.u_ptr.push(f.u_idx.len() as u32);
        }
        f
    }

    /// Solve `A x = b` in place; returns the first non-finite unknown, if any (a zero pivot
    /// gives an infinite inverse diagonal).
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Option<usize> {
        let n = self.n;
        let w = &mut self.work;
        for (wi, &p) in w.iter_mut().zip(&self.row_perm) {
            *wi = rhs[p as usize];
        }
        for j in 0..n {
            let xj = w[j];
            if xj != 0.0 {
                let (a, b) = (self.l_ptr[j] as usize, self.l_ptr[j + 1] as usize);
                for (&i, &v) in self.l_idx[a..b].iter().zip(&self.l_val[a..b]) {
                    w[i as usize] -= v * xj;
                }
            }
        }
        for j in (0..n).rev() {
            let xj = w[j] * self.u_inv_diag[j];
            w[j] = xj;
            if xj != 0.0 {
                let (a, b) = (self.u_ptr[j] as usize, self.u_ptr[j + 1] as usize);
                for (&i, &v) in self.u_idx[a..b].iter().zip(&self.u_val[a..b]) {
                    w[i as usize] -= v * xj;
                }
            }
        }
        let mut bad = None;
        for (&wi, &p) in w.iter().zip(&self.col_perm) {
            if !wi.is_finite() && bad.is_none() {
                bad = Some(p as usize);
            }
            rhs[p as usize] = wi;
        }
        bad
    }
}
