//! Symmetric generalised eigenproblems `K x = lambda M x` (K, M symmetric, M positive
//! semi-definite), the lowest eigenpairs in ascending order, `x^T M x = 1`.
//!
//! - Dense path (small problems, and each decoupled part of a split problem):
//!   shift-inverted form, Cholesky `K - sigma M = L L^T` and self-adjoint eigen of
//!   `L^-1 M L^-T` (see [`dense_generalized`]), then M re-orthonormalisation.
//! - Sparse path (large problems): block shift-invert Lanczos with full
//!   re-orthogonalisation (Grimes, Lewis & Simon, "A shifted block Lanczos algorithm for
//!   solving sparse symmetric generalized eigenproblems", SIAM J. Matrix Anal. Appl. 15
//!   (1994) 228-272) on the sparse LDL^T of `K - sigma M`, Rayleigh-Ritz on the projected
//!   operator, and a Sturm-sequence check (negative pivots of `K - tau M`) that no
//!   eigenvalue below the highest returned one was missed; the block is enlarged and the
//!   run repeated if one was (exactly repeated eigenvalues, e.g. equal spans of a shaft
//!   line, need a block at least as large as the multiplicity).
//!
//! The finite-element wrappers (a system's free DOFs, mode shapes over every DOF) are in
//! [`crate::fe::eigen`].

use super::lanczos;
use super::sparse::{self, Ldlt, Sparse, SparseError};
use faer::sparse::SparseColMatRef;
use faer::{Mat, MatRef, Side};

/// Why an eigenproblem could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EigenError {
    /// No trial shift sigma makes `K - sigma M` positive definite (dense solver).
    #[error("singular: K - sigma M is not positive definite for any trial shift")]
    NoDefiniteShift,
    /// The mass matrix has no positive part.
    #[error("mass matrix is not positive definite (a coordinate without mass?)")]
    MassNotPositiveDefinite,
    /// A dense eigen decomposition did not converge.
    #[error("{problem}: the eigen decomposition did not converge")]
    NoConvergence {
        /// Which decomposition (`"dense eigen"`, `"Ritz eigen"`, ...).
        problem: &'static str,
    },
    /// The operator `K - sigma M` of the sparse solver cannot be factorised at its shift.
    #[error("K - sigma M is singular at sigma = {sigma}: {source}")]
    SingularShift {
        /// The shift (rad^2/s^2).
        sigma: f64,
        /// The factorisation's failure.
        source: SparseError,
    },
    /// `K - lambda M` stays singular near `lambda` for every nudge of the Sturm count.
    #[error("Sturm count: K - lambda M singular near lambda = {lambda}")]
    SturmSingular {
        /// The value counted below (rad^2/s^2).
        lambda: f64,
    },
    /// Block Lanczos did not converge.
    #[error(
        "eigensolver did not converge: block Lanczos: {count} eigenpairs not converged to {tolerance:e} after {restarts} restarts"
    )]
    LanczosNotConverged {
        /// Eigenpairs asked for.
        count: usize,
        /// Relative residual tolerance.
        tolerance: f64,
        /// Thick restarts done.
        restarts: usize,
    },
    /// The Sturm check keeps finding eigenvalues the Lanczos runs missed.
    #[error("eigensolver did not converge: Sturm check keeps finding missed eigenvalues")]
    MissedEigenvalues,
    /// A sparse operation failed.
    #[error(transparent)]
    Sparse(#[from] SparseError),
}

/// Which eigensolver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EigenMethod {
    /// Dense for at most [`DENSE_LIMIT`] unknowns, sparse above.
    #[default]
    Auto,
    /// Dense shift-inverted Cholesky + self-adjoint eigen (O(n^3): small problems).
    Dense,
    /// Sparse block shift-invert Lanczos.
    Sparse,
}

/// Unknown count up to which `Auto` uses the dense solver.
pub const DENSE_LIMIT: usize = 300;

/// Eigensolver options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EigenOptions {
    /// Solver choice.
    pub method: EigenMethod,
    /// Shift sigma (rad^2/s^2) of the sparse solver; `None`: 0 if K is positive definite,
    /// else a small negative shift (1e-6 trace(K) / trace(M)) so that rigid modes are found.
    pub shift: Option<f64>,
    /// Relative residual tolerance of the sparse solver, ||A^-1 M x - theta x||_M / theta.
    pub tolerance: f64,
    /// Block size of the sparse solver (`None`: min(count, 24), at least 4).
    pub block_size: Option<usize>,
    /// Sturm-sequence check of the sparse result (one extra factorisation).
    pub sturm_check: bool,
}

impl Default for EigenOptions {
    fn default() -> Self {
        Self {
            method: EigenMethod::Auto,
            shift: None,
            tolerance: 1e-10,
            block_size: None,
            sturm_check: true,
        }
    }
}

impl EigenOptions {
    /// Whether a problem of `n` unknowns takes the dense path.
    fn dense(&self, n: usize) -> bool {
        match self.method {
            EigenMethod::Dense => true,
            EigenMethod::Sparse => false,
            EigenMethod::Auto => n <= DENSE_LIMIT,
        }
    }
}

/// sign(lambda) sqrt(|lambda|) / 2 pi.
pub fn lambda_to_hz(l: f64) -> f64 {
    l.signum() * l.abs().sqrt() / (2.0 * std::f64::consts::PI)
}

/// (2 pi f)^2.
pub fn hz_to_lambda(f: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * f;
    w * w
}

/// Number of eigenvalues of (K, M) below `lambda`: negative pivots of K - lambda M.
/// A pivot that vanishes (lambda is an eigenvalue to round-off) moves lambda by 1e-9.
pub(crate) fn sturm_count(
    k: SparseColMatRef<'_, usize, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    lambda: f64,
) -> Result<usize, EigenError> {
    let mut l = lambda;
    for _ in 0..4 {
        let a = sparse::combine(1.0, k, -l, m)?;
        match Ldlt::new(a.as_ref()) {
            Ok(f) => return Ok(f.negative_pivots()),
            Err(SparseError::ZeroPivot { .. }) => l = l * (1.0 + 1e-9) + 1e-12,
            Err(e) => return Err(e.into()),
        }
    }
    Err(EigenError::SturmSingular { lambda })
}

/// Lowest `count` eigenpairs of (K, M) (both symmetric, full storage).
pub(crate) fn lowest(
    k: SparseColMatRef<'_, usize, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    count: usize,
    options: &EigenOptions,
) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = k.nrows();
    let count = count.min(n);
    if count == 0 {
        return Ok((Vec::new(), Mat::zeros(n, 0)));
    }
    if options.dense(n) || count * 3 > n {
        let (l, x) = dense_generalized(sparse::to_dense(k).as_ref(), sparse::to_dense(m).as_ref())?;
        return Ok((l[..count].to_vec(), x.subcols(0, count).to_owned()));
    }
    lanczos::lowest(k, m, count, options)
}

/// What part of the spectrum [`lowest_split`] computes.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Want {
    /// The lowest `n`, plus `extra` beyond.
    Count(usize),
    /// Every eigenvalue below lambda, plus `extra` beyond.
    Below(f64),
}

/// Lowest eigenpairs of (K, M) solved per connected component of the sparsity graph and
/// merged in ascending order; returns (lambda, X, number wanted without the extra ones).
/// Exact multiplicities across decoupled parts (equal spans) cost nothing here, and each
/// small component takes the robust dense path.
pub(crate) fn lowest_split(
    k: SparseColMatRef<'_, usize, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    want: Want,
    extra: usize,
    options: &EigenOptions,
) -> Result<(Vec<f64>, Mat<f64>, usize), EigenError> {
    let n = k.nrows();
    let comps = sparse::components(k, m);
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new(); // (lambda, component, column)
    let mut vecs: Vec<Mat<f64>> = Vec::with_capacity(comps.len());
    let mut wanted = 0usize;
    // components already solved, by their (K, M): equal spans of a line give bitwise equal
    // matrices, and their eigenpairs are then computed once
    let mut solved: Vec<(Sparse, Sparse, usize)> = Vec::new();
    let mut map = vec![usize::MAX; n];
    for (ci, comp) in comps.iter().enumerate() {
        for (local, &g) in comp.iter().enumerate() {
            map[g] = local;
        }
        let kc = sparse::submatrix(k, &map, comp.len(), comp)?;
        let mc = sparse::submatrix(m, &map, comp.len(), comp)?;
        for &g in comp {
            map[g] = usize::MAX;
        }
        let nc = comp.len();
        // the other bending plane of a span is the same pencil up to the signs of its
        // rotations: K2 = D K1 D, M2 = D M1 D with D = diag(+-1), so X2 = D X1
        if let Some((first, d)) = solved
            .iter()
            .find_map(|(ks, ms, first)| sign_similarity(ks, ms, &kc, &mc).map(|d| (*first, d)))
        {
            let lam = pairs_of(&pairs, first);
            let mut x = vecs[first].clone();
            for (r, &dr) in d.iter().enumerate() {
                if dr < 0.0 {
                    for c in 0..x.ncols() {
                        x[(r, c)] = -x[(r, c)];
                    }
                }
            }
            match want {
                Want::Count(c) => wanted = wanted.max(c.min(n)),
                Want::Below(t) => wanted += lam.iter().filter(|&&v| v < t).count(),
            }
            for (j, &l) in lam.iter().enumerate() {
                pairs.push((l, ci, j));
            }
            vecs.push(x);
            continue;
        }
        let (lam, x) = if options.dense(nc) {
            let (l, x) = dense_generalized(
                sparse::to_dense(kc.as_ref()).as_ref(),
                sparse::to_dense(mc.as_ref()).as_ref(),
            )?;
            match want {
                Want::Count(c) => wanted = wanted.max(c.min(n)),
                Want::Below(t) => wanted += l.iter().filter(|&&v| v < t).count(),
            }
            (l, x)
        } else {
            let c = match want {
                Want::Count(c) => {
                    wanted = wanted.max(c.min(n));
                    c
                }
                Want::Below(t) => {
                    let c = sturm_count(kc.as_ref(), mc.as_ref(), t)?;
                    wanted += c;
                    c
                }
            };
            let c = (c + extra).min(nc);
            if c == 0 {
                (Vec::new(), Mat::zeros(nc, 0))
            } else {
                lowest(kc.as_ref(), mc.as_ref(), c, options)?
            }
        };
        for (j, &l) in lam.iter().enumerate() {
            pairs.push((l, ci, j));
        }
        vecs.push(x);
        solved.push((kc, mc, ci));
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total = match want {
        Want::Count(c) => (c + extra).min(pairs.len()),
        Want::Below(_) => (wanted + extra).min(pairs.len()),
    };
    let mut x = Mat::<f64>::zeros(n, total);
    let mut lam = Vec::with_capacity(total);
    for (c, &(l, ci, j)) in pairs.iter().take(total).enumerate() {
        lam.push(l);
        for (r, &g) in comps[ci].iter().enumerate() {
            x[(g, c)] = vecs[ci][(r, j)];
        }
    }
    Ok((lam, x, wanted.min(total)))
}

/// The eigenvalues of component `ci`, in its own order, from the merged list.
fn pairs_of(pairs: &[(f64, usize, usize)], ci: usize) -> Vec<f64> {
    let mut own: Vec<(usize, f64)> = pairs
        .iter()
        .filter(|p| p.1 == ci)
        .map(|p| (p.2, p.0))
        .collect();
    own.sort_by_key(|p| p.0);
    own.into_iter().map(|p| p.1).collect()
}

/// `D` (entries +-1) with `K2 = D K1 D` and `M2 = D M1 D` bit for bit, if there is one
/// (`D = I`: the same pencil): same shapes, same patterns, entries equal in magnitude and
/// their signs consistent with one `D`, found along the pattern from `d_0 = 1`.
fn sign_similarity(k1: &Sparse, m1: &Sparse, k2: &Sparse, m2: &Sparse) -> Option<Vec<f64>> {
    let same_pattern = |a: &Sparse, b: &Sparse| {
        let (a, b) = (a.as_ref(), b.as_ref());
        a.nrows() == b.nrows()
            && a.ncols() == b.ncols()
            && a.symbolic().col_ptr() == b.symbolic().col_ptr()
            && a.symbolic().row_idx() == b.symbolic().row_idx()
            && a.val()
                .iter()
                .zip(b.val())
                .all(|(x, y)| x.abs().to_bits() == y.abs().to_bits())
    };
    if !(same_pattern(k1, k2) && same_pattern(m1, m2)) {
        return None;
    }
    let n = k1.nrows();
    let mut d = vec![0.0f64; n];
    let mut stack = Vec::new();
    for start in 0..n {
        if d[start] != 0.0 {
            continue;
        }
        d[start] = 1.0;
        stack.push(start);
        while let Some(j) = stack.pop() {
            for (a, b) in [(k1, k2), (m1, m2)] {
                let (rows, v1) = sparse::col(a.as_ref(), j);
                let v2 = sparse::col(b.as_ref(), j).1;
                for ((&i, &x), &y) in rows.iter().zip(v1).zip(v2) {
                    if x != 0.0 && d[i] == 0.0 {
                        d[i] = if (x < 0.0) == (y < 0.0) { d[j] } else { -d[j] };
                        stack.push(i);
                    }
                }
            }
        }
    }
    let consistent = |a: &Sparse, b: &Sparse| {
        (0..n).all(|j| {
            let (rows, v1) = sparse::col(a.as_ref(), j);
            let v2 = sparse::col(b.as_ref(), j).1;
            rows.iter()
                .zip(v1)
                .zip(v2)
                .all(|((&i, &x), &y)| (d[i] * d[j] * x).to_bits() == y.to_bits())
        })
    };
    (consistent(k1, k2) && consistent(m1, m2)).then_some(d)
}

/// Dense generalized symmetric eigenproblem K x = lambda M x (all pairs, ascending,
/// x^T M x = 1), in shift-inverted form: with K - sigma M = L L^T (sigma = 0 if K is
/// positive definite, else a small negative shift), the standard problem
/// L^-1 M L^-T y = mu y gives lambda = sigma + 1 / mu and x = L^-T y / sqrt(mu). The lowest
/// modes are the largest mu, so their absolute error is eps mu_max: relative accuracy at the
/// bottom of the spectrum even when it spans many decades (beams with short elements; the
/// Cholesky-of-M form loses up to 1e-5 there). M may be singular: massless directions come
/// out as lambda = +inf at the end.
pub fn dense_generalized(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = k.nrows();
    if n == 0 {
        return Ok((Vec::new(), Mat::zeros(0, 0)));
    }
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let ms = Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]));
    let (sigma, l) = definite_shift(&ks, &ms).ok_or(EigenError::NoDefiniteShift)?;
    let mut d = ms.clone();
    l.solve_lower_triangular_in_place(d.as_mut());
    let mut ct = d.transpose().to_owned();
    l.solve_lower_triangular_in_place(ct.as_mut());
    let c = Mat::from_fn(n, n, |i, j| 0.5 * (ct[(i, j)] + ct[(j, i)]));
    let e = c
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| EigenError::NoConvergence {
            problem: "dense eigen",
        })?;
    let mu_max = (0..n).map(|i| e.S()[i]).fold(0.0f64, f64::max);
    if mu_max <= 0.0 || mu_max.is_nan() {
        return Err(EigenError::MassNotPositiveDefinite);
    }
    // descending mu = ascending lambda
    let mut lam = Vec::with_capacity(n);
    let mut x = Mat::<f64>::zeros(n, n);
    let mut y = e.U().to_owned();
    l.transpose().solve_upper_triangular_in_place(y.as_mut());
    let mut finite = 0;
    for (c, i) in (0..n).rev().enumerate() {
        let mu = e.S()[i];
        if mu > 1e-14 * mu_max {
            lam.push(sigma + 1.0 / mu);
            x.col_mut(c).copy_from(y.col(i) * (1.0 / mu.sqrt()));
            finite += 1;
        } else {
            lam.push(f64::INFINITY);
        }
    }
    reorthonormalize(&ks, &ms, &mut lam, &mut x, finite);
    Ok((lam, x))
}

/// The first of the shifts 0, a small negative one and a larger negative one for which
/// `K - sigma M` has a Cholesky factor that is not numerically singular: `(sigma, L)`.
fn definite_shift(ks: &Mat<f64>, ms: &Mat<f64>) -> Option<(f64, Mat<f64>)> {
    let n = ks.nrows();
    let tr = |a: &Mat<f64>| (0..n).map(|i| a[(i, i)]).sum::<f64>();
    let auto = -1e-6 * tr(ks).abs() / tr(ms).abs().max(f64::MIN_POSITIVE);
    for sigma in [0.0, auto, 1e3 * auto] {
        let a = Mat::from_fn(n, n, |i, j| ks[(i, j)] - sigma * ms[(i, j)]);
        if let Ok(llt) = a.llt(Side::Lower) {
            let l = llt.L().to_owned();
            // reject a numerically singular factor (rigid modes at sigma = 0)
            let dmin = (0..n)
                .map(|i| l[(i, i)] * l[(i, i)] / a[(i, i)].abs().max(f64::MIN_POSITIVE))
                .fold(f64::INFINITY, f64::min);
            if dmin > 1e-11 {
                return Some((sigma, l));
            }
        }
    }
    None
}

/// M-orthogonality of mode j holds to ~eps mu_max / mu_j: restores it by Cholesky
/// re-orthonormalisation of the first `finite` columns of `x` in ascending order (the
/// accurate low modes move least) and takes the Rayleigh quotients as eigenvalues.
fn reorthonormalize(
    ks: &Mat<f64>,
    ms: &Mat<f64>,
    lam: &mut [f64],
    x: &mut Mat<f64>,
    finite: usize,
) {
    let xf = x.subcols(0, finite).to_owned();
    let g = xf.transpose() * ms * &xf;
    let g = Mat::from_fn(finite, finite, |i, j| 0.5 * (g[(i, j)] + g[(j, i)]));
    if let Ok(llt) = g.llt(Side::Lower) {
        let mut xt = xf.transpose().to_owned();
        llt.L().solve_lower_triangular_in_place(xt.as_mut());
        let xn = xt.transpose().to_owned();
        let kx = ks * &xn;
        for c in 0..finite {
            lam[c] = xn.col(c).transpose() * kx.col(c);
        }
        x.subcols_mut(0, finite).copy_from(&xn);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// Four decoupled chains, the first and the third equal, the fourth the first with
    /// alternating signs (D K D, D = diag(1, -1, 1, ...)): the split solve (the third and
    /// fourth taken from the first) gives the spectrum of the whole pencil solved densely,
    /// with the repeated pairs three times, and exact eigenvectors; tolerance 1e-12 relative
    /// (dense solves of the same eigenvalues in different orders of operations).
    #[test]
    fn equal_and_sign_similar_components_are_solved_once() {
        let blocks = [(5usize, 1.0f64), (4, 2.5), (5, 1.0), (5, -1.0)];
        let n: usize = blocks.iter().map(|b| b.0).sum();
        let (mut tk, mut tm) = (Vec::new(), Vec::new());
        let mut o = 0;
        for &(len, k) in &blocks {
            for i in 0..len {
                tk.push(Triplet::new(o + i, o + i, 2.0 * k.abs()));
                tm.push(Triplet::new(o + i, o + i, 1.0 + 0.1 * i as f64));
                if i + 1 < len {
                    tk.push(Triplet::new(o + i, o + i + 1, -k));
                    tk.push(Triplet::new(o + i + 1, o + i, -k));
                }
            }
            o += len;
        }
        let k = Sparse::try_new_from_triplets(n, n, &tk).unwrap();
        let m = Sparse::try_new_from_triplets(n, n, &tm).unwrap();
        let (all, _) = dense_generalized(
            sparse::to_dense(k.as_ref()).as_ref(),
            sparse::to_dense(m.as_ref()).as_ref(),
        )
        .unwrap();
        let (lam, x, wanted) = lowest_split(
            k.as_ref(),
            m.as_ref(),
            Want::Count(n),
            0,
            &EigenOptions::default(),
        )
        .unwrap();
        assert_eq!((lam.len(), wanted), (n, n));
        for (a, b) in lam.iter().zip(&all) {
            assert!((a - b).abs() <= 1e-12 * b.abs(), "{a} vs {b}");
        }
        // every vector is M-normalised and satisfies K x = lambda M x
        let (kd, md) = (sparse::to_dense(k.as_ref()), sparse::to_dense(m.as_ref()));
        for c in 0..n {
            let xc = x.col(c);
            let r = &kd * xc - (&md * xc) * lam[c];
            assert!(r.norm_max() <= 1e-12 * lam[c].abs().max(1.0));
            assert!(((xc.transpose() * (&md * xc)) - 1.0).abs() <= 1e-12);
        }
    }
}
