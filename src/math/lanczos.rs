//! The sparse path of [`super::eigen`]: block shift-invert Lanczos with full
//! re-orthogonalisation and thick restarts on the operator `A = (K - sigma M)^-1 M`,
//! self-adjoint in the M inner product, checked by a Sturm count.

use super::eigen::{EigenError, EigenOptions, sturm_count};
use super::sparse::{self, Ldlt};
use faer::sparse::SparseColMatRef;
use faer::{Mat, MatRef, Side};

/// Deterministic pseudo-random numbers in [-1, 1) (SplitMix64), so results are reproducible.
pub(crate) struct Rng(u64);
impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn trace(a: SparseColMatRef<'_, usize, f64>) -> f64 {
    sparse::diagonal(a).iter().sum()
}

/// The factor of the Lanczos operator and its shift: K itself if positive definite and no
/// shift is requested, else K - sigma M.
fn operator(
    k: SparseColMatRef<'_, usize, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    options: &EigenOptions,
) -> Result<(Ldlt, f64), EigenError> {
    let shifted = |sigma: f64| -> Result<(Ldlt, f64), EigenError> {
        let a = sparse::combine(1.0, k, -sigma, m)?;
        let f =
            Ldlt::new(a.as_ref()).map_err(|source| EigenError::SingularShift { sigma, source })?;
        Ok((f, sigma))
    };
    match options.shift {
        Some(s) => shifted(s),
        None => {
            let kd = sparse::diagonal(k);
            match Ldlt::new(k) {
                Ok(f) if f.first_non_positive(&kd, 1e-11).is_none() => Ok((f, 0.0)),
                _ => shifted(-1e-6 * trace(k) / trace(m).max(f64::MIN_POSITIVE)),
            }
        }
    }
}

/// The `count` lowest eigenpairs of (K, M) by block Lanczos, enlarging the block until
/// the Sturm check (if enabled) finds no eigenvalue missed.
pub(crate) fn lowest(
    k: SparseColMatRef<'_, usize, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    count: usize,
    options: &EigenOptions,
) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = k.nrows();
    let (factor, sigma) = operator(k, m, options)?;
    let mut p = options.block_size.unwrap_or(count.min(24)).max(4).min(n);
    let mut rng = Rng::new(0x5eed_0000_0000_0001);
    for _attempt in 0..4 {
        let (lam, x) = block_lanczos(&factor, m, sigma, count, p, options.tolerance, &mut rng)?;
        if !options.sturm_check {
            return Ok((lam[..count].to_vec(), x.subcols(0, count).to_owned()));
        }
        // every eigenvalue below tau must be among the converged ones
        let top = lam[count - 1];
        let tau = top + 1e-6 * top.abs().max(sigma.abs()) + f64::MIN_POSITIVE;
        let expected = sturm_count(k, m, tau)?;
        let found = lam.iter().filter(|&&l| l < tau).count();
        if expected <= found {
            return Ok((lam[..count].to_vec(), x.subcols(0, count).to_owned()));
        }
        // missed (multiple) eigenvalues: enlarge the block beyond the multiplicity
        p = (2 * p + expected - found).min(n);
    }
    Err(EigenError::MissedEigenvalues)
}

/// M-orthonormalises the columns of `w` against `v[:, ..nv]` (with `mv` = M v) and among
/// themselves (CGS2 + MGS); a column that vanishes (breakdown) is replaced by a random
/// vector. Returns (Q, M Q).
fn m_orthonormalize(
    w: &mut Mat<f64>,
    v: MatRef<'_, f64>,
    mv: MatRef<'_, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    rng: &mut Rng,
) -> (Mat<f64>, Mat<f64>) {
    let n = w.nrows();
    let pass = |w: &mut Mat<f64>| {
        if v.ncols() > 0 {
            let c = mv.transpose() * &*w;
            *w -= v * &c;
        }
    };
    pass(w);
    pass(w);
    let p = w.ncols();
    let mut q = Mat::<f64>::zeros(n, p);
    let mut mq = Mat::<f64>::zeros(n, p);
    for j in 0..p {
        let mut x = w.col(j).to_owned();
        let norm0 = x.norm_l2();
        let mut fresh = false;
        for attempt in 0..3 {
            for _ in 0..2 {
                // the block passes above already removed V; a fresh random vector has not
                if fresh && v.ncols() > 0 {
                    let c = mv.transpose() * &x;
                    x -= v * &c;
                }
                for i in 0..j {
                    let c = mq.col(i).transpose() * &x;
                    x -= c * q.col(i);
                }
            }
            let mx = sparse::spmm(m, x.as_mat());
            let nrm = (x.transpose() * mx.col(0)).max(0.0).sqrt();
            let scale = x.norm_l2();
            if nrm > 1e-10 * (if fresh { scale } else { norm0.max(scale) }) && nrm > 0.0 {
                q.col_mut(j).copy_from(&x * (1.0 / nrm));
                mq.col_mut(j).copy_from(mx.col(0) * (1.0 / nrm));
                break;
            }
            // breakdown: the Krylov space is (nearly) invariant in this direction
            x = faer::Col::from_fn(n, |_| rng.next());
            fresh = true;
            let _ = attempt;
        }
    }
    (q, mq)
}

/// Appends columns to a dense matrix.
fn hcat(a: &Mat<f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    let (n, ka, kb) = (a.nrows(), a.ncols(), b.ncols());
    let mut c = Mat::<f64>::zeros(n, ka + kb);
    c.subcols_mut(0, ka).copy_from(a);
    c.subcols_mut(ka, kb).copy_from(b);
    c
}

/// The Krylov basis V (M-orthonormal columns), M V, and the projected operator
/// T = V^T M A^-1 M V built so far.
struct Krylov {
    v: Mat<f64>,
    mv: Mat<f64>,
    t: Mat<f64>,
}

/// The next block of the recurrence: its M-orthonormal columns Q, M Q, and the residual
/// coefficients B with `(I - V V^T M) A^-1 M V_last = Q B`.
struct NextBlock {
    q: Mat<f64>,
    mq: Mat<f64>,
    b: Mat<f64>,
}

impl Krylov {
    /// The start block: one application of the operator filters a random start.
    fn start(factor: &Ldlt, m: SparseColMatRef<'_, usize, f64>, p: usize, rng: &mut Rng) -> Self {
        let n = m.nrows();
        let v = Mat::<f64>::zeros(n, 0);
        let mv = Mat::<f64>::zeros(n, 0);
        let x0 = Mat::from_fn(n, p, |_, _| rng.next());
        let mut w = factor.solve(sparse::spmm(m, x0.as_ref()).as_ref());
        let (q, mq) = m_orthonormalize(&mut w, v.as_ref(), mv.as_ref(), m, rng);
        Self {
            v: q,
            mv: mq,
            t: Mat::<f64>::zeros(0, 0),
        }
    }

    /// Applies the operator to the block `j0..j1` (the last one), adds its block column
    /// (and row) to T, and orthonormalises the result against the basis.
    fn expand(
        &mut self,
        factor: &Ldlt,
        m: SparseColMatRef<'_, usize, f64>,
        (j0, j1): (usize, usize),
        rng: &mut Rng,
    ) -> NextBlock {
        let mut w = factor.solve(self.mv.subcols(j0, j1 - j0));
        // projected operator T = V^T M A^-1 M V: new block column (and row)
        let tcol = self.mv.transpose() * &w;
        let mut tn = Mat::<f64>::zeros(j1, j1);
        tn.submatrix_mut(0, 0, j0, j0)
            .copy_from(self.t.submatrix(0, 0, j0, j0));
        for c in 0..(j1 - j0) {
            for r in 0..j1 {
                tn[(r, j0 + c)] = tcol[(r, c)];
                tn[(j0 + c, r)] = tcol[(r, c)];
            }
        }
        self.t = tn;
        let c = self.mv.transpose() * &w;
        w -= &self.v * &c;
        let w_before = w.clone();
        let (q, mq) = m_orthonormalize(&mut w, self.v.as_ref(), self.mv.as_ref(), m, rng);
        let b = mq.transpose() * &w_before;
        NextBlock { q, mq, b }
    }

    /// Appends the next block to the basis.
    fn append(&mut self, next: &NextBlock) {
        self.v = hcat(&self.v, next.q.as_ref());
        self.mv = hcat(&self.mv, next.mq.as_ref());
    }
}

/// Rayleigh-Ritz on the projected operator of `nt` columns: the eigenpairs of T, with the
/// order of descending theta (= ascending lambda, theta > 0 for lambda > sigma).
struct Ritz {
    e: faer::linalg::solvers::SelfAdjointEigen<f64>,
    order: Vec<usize>,
}

impl Ritz {
    fn of(t: &Mat<f64>, nt: usize) -> Result<Self, EigenError> {
        let ts = Mat::from_fn(nt, nt, |i, j| 0.5 * (t[(i, j)] + t[(j, i)]));
        let e = ts
            .self_adjoint_eigen(Side::Lower)
            .map_err(|_| EigenError::NoConvergence {
                problem: "Ritz eigen",
            })?;
        Ok(Self {
            e,
            order: (0..nt).rev().collect(),
        })
    }

    /// Whether each Ritz pair (in `order`) has converged: residual `||B s_last|| <= tol theta`.
    fn converged(&self, b: &Mat<f64>, (j0, j1): (usize, usize), tol: f64) -> Vec<bool> {
        let s = self.e.U();
        self.order
            .iter()
            .map(|&i| {
                let th = self.e.S()[i];
                let r = (b * s.col(i).subrows(j0, j1 - j0)).norm_l2();
                th > 0.0 && r <= tol * th
            })
            .collect()
    }

    /// The first `kept` Ritz pairs as `(lambda, X)`.
    fn pairs(&self, v: &Mat<f64>, sigma: f64, kept: usize) -> (Vec<f64>, Mat<f64>) {
        let s = self.e.U();
        let mut lam = Vec::with_capacity(kept);
        let mut x = Mat::<f64>::zeros(v.nrows(), kept);
        for (c, &i) in self.order.iter().take(kept).enumerate() {
            lam.push(sigma + 1.0 / self.e.S()[i]);
            x.col_mut(c).copy_from(v * s.col(i));
        }
        (lam, x)
    }

    /// Thick restart: V = [Y, Q], T = [[Theta, (B S_l)^T], [B S_l, .]] with the best `k`
    /// Ritz vectors Y, since A Y = Y Theta + Q B S.
    fn restart(&self, basis: &mut Krylov, next: &NextBlock, k: usize) {
        let s = self.e.U();
        let nt = self.order.len();
        let sk = Mat::from_fn(nt, k, |r, c| s[(r, self.order[c])]);
        let y = &basis.v * &sk;
        let my = &basis.mv * &sk;
        let mut tt = Mat::<f64>::zeros(k, k);
        for c in 0..k {
            tt[(c, c)] = self.e.S()[self.order[c]];
        }
        basis.v = hcat(&y, next.q.as_ref());
        basis.mv = hcat(&my, next.mq.as_ref());
        basis.t = tt;
    }
}

/// Block shift-invert Lanczos, full re-orthogonalisation, operator A = (K - sigma M)^-1 M,
/// self-adjoint in the M inner product, with thick restarts (Wu & Simon, SIAM J. Matrix
/// Anal. Appl. 22 (2000) 602-616): on restart the best Ritz vectors Y and the residual
/// block Q are kept, since A Y = Y Theta + Q B S. Returns the converged Ritz pairs (at least
/// `count`), ascending in lambda = sigma + 1 / theta.
fn block_lanczos(
    factor: &Ldlt,
    m: SparseColMatRef<'_, usize, f64>,
    sigma: f64,
    count: usize,
    p: usize,
    tol: f64,
    rng: &mut Rng,
) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = m.nrows();
    let max_dim = n.min((2 * count + 2 * p).max(count + 6 * p));
    let keep_on_restart = (count + p)
        .min(max_dim.saturating_sub(2 * p))
        .max(count.min(n));
    let mut basis = Krylov::start(factor, m, p, rng);
    let mut block = (0, basis.v.ncols());
    let mut restarts = 0;
    loop {
        let (j0, j1) = block;
        let next = basis.expand(factor, m, block, rng);
        let nt = j1;
        let full = nt + next.q.ncols() > max_dim;
        if nt >= count + p.min(4) || full {
            let ritz = Ritz::of(&basis.t, nt)?;
            let conv = ritz.converged(&next.b, (j0, j1), tol);
            if conv.iter().take(count).all(|&c| c) {
                // keep the converged prefix (it may extend beyond `count`)
                let kept = conv.iter().take_while(|&&c| c).count();
                return Ok(ritz.pairs(&basis.v, sigma, kept));
            }
            if full {
                restarts += 1;
                if restarts > 50 {
                    return Err(EigenError::LanczosNotConverged {
                        count,
                        tolerance: tol,
                        restarts,
                    });
                }
                let k = keep_on_restart.min(nt);
                ritz.restart(&mut basis, &next, k);
                block = (k, k + next.q.ncols());
                continue;
            }
        }
        basis.append(&next);
        block = (j1, j1 + next.q.ncols());
    }
}
