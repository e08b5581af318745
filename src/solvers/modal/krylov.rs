//! The damped eigenproblem restricted to the low end of the spectrum: block shift-invert
//! Arnoldi on the same first-order matrix as [`super::eigen::damped_eigen`], for models
//! whose reduced size makes the dense solve the whole cost (a flexible line kept to a high
//! cut-off: 1 669 reduced coordinates take about 40 s dense, here about 2 s).
//!
//! With `A = [[0, w0 I], [-K~/w0, -C~]]` (`K~ = L^-1 K L^-T`, `C~` likewise, `M = L L^T`),
//! the operator `(A - sigma I)^-1` needs one LU of the n x n matrix
//! `P = K~ + sigma C~ + sigma^2 I`: for `(A - sigma I) [x; y] = [a; b]`,
//! `P x = -w0 b - (C~ + sigma I) a` and `y = (a + sigma x) / w0`.
//! Its eigenvalues `theta = 1 / (s - sigma)` are largest for the `s` nearest the real shift
//! `sigma < 0`, so the Krylov space fills from the low end up. The block (4 vectors) finds
//! the double eigenvalues of axisymmetric lines (equal lateral modes in y and z), which a
//! single start vector cannot. The result is `None` (the caller solves dense) when the
//! iteration does not settle within its dimension limit.

use super::C64;
use faer::Mat;
use faer::linalg::solvers::Solve;

/// Block size: the largest multiplicity of an eigenvalue found reliably.
const BLOCK: usize = 4;

/// Eigenpairs `(s, z)` of `A` (first `n` entries of `z`: the displacement part) with
/// `|s| <= s_max`, from the blocks `kt`, `ct` and `w0` of [`super::eigen::damped_eigen`];
/// `None` when the iteration does not settle.
pub(super) fn low_eigen(
    kt: &Mat<f64>,
    ct: &Mat<f64>,
    w0: f64,
    s_max: f64,
) -> Option<Vec<(C64, Vec<C64>)>> {
    let n = kt.nrows();
    let dim = 2 * n;
    // a real shift below the band: no eigenvalue of a train sits on the negative real
    // axis at a twentieth of the band (and an overdamped one there only slows convergence)
    let sigma = -s_max / 20.0;
    let p = Mat::from_fn(n, n, |i, j| {
        kt[(i, j)] + sigma * ct[(i, j)] + if i == j { sigma * sigma } else { 0.0 }
    });
    let lu = p.partial_piv_lu();
    let apply = |v: &Mat<f64>| -> Mat<f64> {
        // v: 2n x b
        let b = v.ncols();
        let mut rhs = Mat::<f64>::zeros(n, b);
        for c in 0..b {
            for i in 0..n {
                rhs[(i, c)] = -w0 * v[(n + i, c)] - sigma * v[(i, c)];
            }
        }
        let top = v.subrows(0, n).to_owned();
        rhs -= ct * &top;
        let x = lu.solve(&rhs);
        Mat::from_fn(dim, b, |i, c| {
            if i < n {
                x[(i, c)]
            } else {
                (v[(i - n, c)] + sigma * x[(i - n, c)]) / w0
            }
        })
    };
    let max_dim = dim.min(1200);
    let mut basis = Basis {
        v: Mat::zeros(dim, max_dim + BLOCK),
        len: 0,
    };
    let mut h = Mat::<f64>::zeros(max_dim + BLOCK, max_dim + BLOCK);
    // deterministic start block
    let mut seed = 0x2545_F491_4F6C_DD1Du64;
    let mut start = Mat::<f64>::zeros(dim, BLOCK);
    for c in 0..BLOCK {
        for i in 0..dim {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            start[(i, c)] = (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        }
    }
    let mut block = start;
    orthonormalise(&mut basis, &mut block);
    let mut last_count = usize::MAX;
    // eigen solves of the projected matrix cost m^3: check when the space has grown by a
    // quarter, from 16 blocks on
    let mut next_check = 16 * BLOCK;
    while basis.len + BLOCK <= max_dim {
        let j0 = basis.len - BLOCK;
        let cur = basis.v.subcols(j0, BLOCK).to_owned();
        let mut w = apply(&cur);
        if !w.norm_max().is_finite() {
            return None;
        }
        for (row, col, v) in orthonormalise(&mut basis, &mut w) {
            h[(row, j0 + col)] = v;
        }
        let m = j0 + BLOCK;
        if m >= next_check {
            next_check = m + (m / 4).div_ceil(BLOCK) * BLOCK;
            let r = ritz(&h, m, &basis, dim, sigma, s_max, last_count);
            match r? {
                Ritz::Settled(pairs) => return Some(pairs),
                Ritz::Growing(count) => last_count = count,
            }
        }
    }
    None
}

/// Orthonormalise the columns of `w` against `basis` and each other (block classical
/// Gram-Schmidt, twice, then modified Gram-Schmidt within the block), append them, and
/// return the coefficients `(row, column, value)` of the Arnoldi relation (projections
/// onto the basis, then the upper-triangular factor of the new block). A column that
/// vanishes (an invariant subspace, rare) is kept as zeros, which adds nothing.
fn orthonormalise(basis: &mut Basis, w: &mut Mat<f64>) -> Vec<(usize, usize, f64)> {
    let (dim, b) = (w.nrows(), w.ncols());
    let k = basis.len;
    let mut out: Vec<(usize, usize, f64)> = Vec::new();
    if k > 0 {
        let v = basis.v.subcols(0, k);
        let mut proj = Mat::<f64>::zeros(k, b);
        for _pass in 0..2 {
            let d = v.transpose() * &*w;
            *w -= v * &d;
            proj += &d;
        }
        for c in 0..b {
            for r in 0..k {
                out.push((r, c, proj[(r, c)]));
            }
        }
    }
    for c in 0..b {
        let mut r = vec![0.0; c + 1];
        for _pass in 0..2 {
            for (j, rj) in r.iter_mut().enumerate().take(c) {
                let q = basis.v.col(k + j);
                let d: f64 = (0..dim).map(|i| q[i] * w[(i, c)]).sum();
                *rj += d;
                for i in 0..dim {
                    w[(i, c)] -= d * q[i];
                }
            }
        }
        let norm = (0..dim).map(|i| w[(i, c)] * w[(i, c)]).sum::<f64>().sqrt();
        r[c] = norm;
        for i in 0..dim {
            basis.v[(i, k + c)] = if norm > 0.0 { w[(i, c)] / norm } else { 0.0 };
        }
        for (j, v) in r.iter().enumerate() {
            out.push((k + j, c, *v));
        }
    }
    basis.len += b;
    out
}

/// The Krylov basis: `len` orthonormal columns of `v`.
struct Basis {
    v: Mat<f64>,
    len: usize,
}

/// What a look at the Ritz values found.
enum Ritz {
    /// The pairs below `s_max`.
    Settled(Vec<(C64, Vec<C64>)>),
    /// Not yet; the count of Ritz values below `s_max`.
    Growing(usize),
}

/// Ritz pairs of the first `m` columns of the Arnoldi relation mapped back to `s`, and
/// whether the set below `s_max` has settled: every Ritz value there converged (residual
/// below 1e-10 of `|theta|`), a converged one beyond `1.2 s_max` (the space has reached
/// past the band), and the count unchanged since the last check.
#[allow(clippy::too_many_arguments)]
fn ritz(
    h: &Mat<f64>,
    m: usize,
    basis: &Basis,
    dim: usize,
    sigma: f64,
    s_max: f64,
    last_count: usize,
) -> Option<Ritz> {
    let hm = Mat::from_fn(m, m, |i, j| h[(i, j)]);
    let e = hm.eigen().ok()?;
    let (th, u) = (e.S(), e.U());
    // residual of Ritz pair k: || H[m..m+B, m-B..m] u[m-B..m, k] ||
    let resid = |k: usize| -> f64 {
        (0..BLOCK)
            .map(|r| {
                let mut acc = C64::new(0.0, 0.0);
                for c in 0..BLOCK {
                    let j = m - BLOCK + c;
                    acc += u[(j, k)] * h[(m + r, j)];
                }
                acc.norm_sqr()
            })
            .sum::<f64>()
            .sqrt()
    };
    let mut inside = Vec::new();
    let mut all_converged = true;
    let mut beyond = false;
    for k in 0..m {
        let t = C64::new(th[k].re, th[k].im);
        if t.norm() == 0.0 {
            continue;
        }
        let s = C64::new(sigma, 0.0) + C64::new(1.0, 0.0) / t;
        let ok = resid(k) <= 1e-10 * t.norm();
        if s.norm() <= s_max {
            if !ok {
                all_converged = false;
            }
            if s.im >= -1e-12 * s_max {
                inside.push((s, k));
            }
        } else if ok && s.norm() > 1.2 * s_max {
            beyond = true;
        }
    }
    let count = inside.len();
    if !(all_converged && beyond && count == last_count) {
        return Some(Ritz::Growing(count));
    }
    let pairs = inside
        .into_iter()
        .map(|(s, k)| {
            // z = V u, real and imaginary parts
            let ur = Mat::from_fn(
                m,
                2,
                |j, c| if c == 0 { u[(j, k)].re } else { u[(j, k)].im },
            );
            let zr = basis.v.subcols(0, m) * &ur;
            (
                s,
                (0..dim).map(|i| C64::new(zr[(i, 0)], zr[(i, 1)])).collect(),
            )
        })
        .collect();
    Some(Ritz::Settled(pairs))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The low end of a damped, gyroscopic-like spectrum (n = 450: a random symmetric
    /// positive stiffness with a double eigenvalue, light damping and a skew part) against
    /// the dense solve of the same first-order matrix: the same eigenvalues below `s_max`,
    /// to 1e-9 relative (both are backward stable; the band's eigenvalues are well separated
    /// from the shift).
    #[test]
    fn low_end_matches_the_dense_solve() {
        let n = 450;
        let mut seed = 7u64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        // K = Q diag(w^2) Q^T with w from 1 to 3000 rad/s, w[3] = w[4] (a double pair)
        let q = Mat::from_fn(n, n, |_, _| rnd()).qr().compute_Q();
        let w: Vec<f64> = (0..n)
            .map(|i| {
                let i = if i == 4 { 3 } else { i };
                1.0 + 3000.0 * (i as f64 / n as f64).powi(2)
            })
            .collect();
        let kt: Mat<f64> = Mat::from_fn(n, n, |i, j| {
            (0..n).map(|k| q[(i, k)] * w[k] * w[k] * q[(j, k)]).sum()
        });
        let g = Mat::from_fn(n, n, |_, _| rnd());
        let ct = Mat::from_fn(n, n, |i, j| {
            0.02 * (g[(i, j)] - g[(j, i)]) + if i == j { 0.05 } else { 0.0 }
        });
        let w0 = kt.norm_max().sqrt();
        let s_max = 300.0;
        let low = low_eigen(&kt, &ct, w0, s_max).expect("settles");
        let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => f64::from(u8::from(j - n == i)) * w0,
            (false, true) => -kt[(i - n, j)] / w0,
            (false, false) => -ct[(i - n, j - n)],
        });
        let e = a.eigen().unwrap();
        let mut dense: Vec<C64> = (0..2 * n)
            .map(|i| C64::new(e.S()[i].re, e.S()[i].im))
            .filter(|s| s.norm() <= s_max && s.im >= 0.0)
            .collect();
        let mut got: Vec<C64> = low.iter().map(|(s, _)| *s).collect();
        let key = |s: &C64| s.im * 1e6 + s.re;
        dense.sort_by(|x, y| key(x).total_cmp(&key(y)));
        got.sort_by(|x, y| key(x).total_cmp(&key(y)));
        assert_eq!(got.len(), dense.len(), "{got:?}\n{dense:?}");
        assert!(dense.len() >= 20);
        for (x, y) in got.iter().zip(&dense) {
            assert!((x - y).norm() <= 1e-9 * y.norm(), "{x} against {y}");
        }
        // the eigenvectors: A z = s z
        for (s, z) in &low {
            let az: Vec<C64> = (0..2 * n)
                .map(|i| (0..2 * n).map(|j| z[j] * a[(i, j)]).sum())
                .collect();
            let r: f64 = az
                .iter()
                .zip(z)
                .map(|(l, zi)| (l - s * zi).norm_sqr())
                .sum::<f64>()
                .sqrt();
            let zn: f64 = z.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
            assert!(r <= 1e-7 * s.norm().max(1.0) * zn, "residual {r} at {s}");
        }
    }
}
