//! The eigenproblems: the reduced mass factorised, the undamped symmetric problem, the
//! damped first-order problem, and the basis that keeps one shape per rigid motion.

use super::C64;
use super::shapes::mat_vec;
use crate::solvers::linearize::{LinearError, LinearModel};
use faer::{Mat, Side};

/// Lower Cholesky factor of the reduced mass, or the named massless direction.
fn mass_factor(lin: &LinearModel) -> Result<Mat<f64>, LinearError> {
    let m = lin.reduced_mass();
    let n = m.nrows();
    let ms = Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]));
    let massless = |lin: &LinearModel| -> LinearError {
        // the direction of the smallest eigenvalue of M_r, mapped to the DOFs
        let dof = ms
            .self_adjoint_eigen(Side::Lower)
            .ok()
            .map(|e| {
                let y: Vec<C64> = (0..n).map(|i| C64::new(e.U()[(i, 0)], 0.0)).collect();
                let x = lin.expand(&y);
                let i = (0..x.len())
                    .max_by(|&a, &b| x[a].norm().total_cmp(&x[b].norm()))
                    .unwrap_or(0);
                lin.dof_names().get(i).cloned().unwrap_or_default()
            })
            .unwrap_or_default();
        LinearError::MassNotPositiveDefinite { dof }
    };
    let l = ms
        .llt(Side::Lower)
        .map_err(|_| massless(lin))?
        .L()
        .to_owned();
    // reject a numerically singular factor: pivot^2 / diagonal below round-off
    let dmin = (0..n)
        .map(|i| l[(i, i)] * l[(i, i)] / ms[(i, i)].abs().max(f64::MIN_POSITIVE))
        .fold(f64::INFINITY, f64::min);
    if n > 0 && (dmin.is_nan() || dmin <= 1e-13) {
        return Err(massless(lin));
    }
    Ok(l)
}

/// `(s, y)` pairs of the undamped problem (s = i w, or real for negative w^2).
/// With `s_max` (rad/s) on a large model, only (at least) the modes with `w <= s_max`, by
/// the Krylov iteration on the first-order form with no damping.
pub(super) fn undamped_eigen(
    lin: &LinearModel,
    s_max: Option<f64>,
) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let l = mass_factor(lin)?;
    let k = lin.reduced_stiffness();
    let n = k.nrows();
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    if let Some(s_max) = s_max.filter(|s| n >= KRYLOV_FROM && *s > 0.0)
        && let Some(found) = undamped_low(&l, &ks, s_max)
    {
        return Ok(found);
    }
    let ms = {
        let m = lin.reduced_mass();
        Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
    };
    let (lam, x) = match crate::math::eigen::dense_generalized(ks.as_ref(), ms.as_ref()) {
        Ok(r) if r.0.iter().all(|v| v.is_finite()) => r,
        _ => {
            // K_r indefinite: Cholesky-of-M form, y = L^-T u
            let mut d = ks.clone();
            l.solve_lower_triangular_in_place(d.as_mut());
            let mut at = d.transpose().to_owned();
            l.solve_lower_triangular_in_place(at.as_mut());
            let a = Mat::from_fn(n, n, |i, j| 0.5 * (at[(i, j)] + at[(j, i)]));
            let e = a
                .self_adjoint_eigen(Side::Lower)
                .map_err(|e| LinearError::Eigen(format!("{e:?}")))?;
            let mut x = e.U().to_owned();
            l.transpose().solve_upper_triangular_in_place(x.as_mut());
            ((0..n).map(|i| e.S()[i]).collect(), x)
        }
    };
    Ok((0..n)
        .map(|c| {
            let w2 = lam[c];
            let s = if w2 >= 0.0 {
                C64::new(0.0, w2.sqrt())
            } else {
                C64::new((-w2).sqrt(), 0.0)
            };
            (s, (0..n).map(|i| C64::new(x[(i, c)], 0.0)).collect())
        })
        .collect())
}

/// The undamped modes with `w <= s_max` of `K_s y = w^2 M y` (`M = L L^T`) from the
/// first-order Krylov iteration with `C = 0` (`s = +-i w`); each shape made real (the
/// eigenvector of a real symmetric problem, up to a complex factor).
fn undamped_low(l: &Mat<f64>, ks: &Mat<f64>, s_max: f64) -> Option<Vec<(C64, Vec<C64>)>> {
    let n = ks.nrows();
    let mut d = ks.clone();
    l.solve_lower_triangular_in_place(d.as_mut());
    let mut t = d.transpose().to_owned();
    l.solve_lower_triangular_in_place(t.as_mut());
    let kt = Mat::from_fn(n, n, |i, j| 0.5 * (t[(i, j)] + t[(j, i)]));
    let kmax = kt.norm_max();
    let w0 = if kmax > 0.0 { kmax.sqrt() } else { 1.0 };
    if !krylov_pays(&kt, s_max) {
        return None;
    }
    let pairs = super::krylov::low_eigen(&kt, &Mat::zeros(n, n), w0, s_max)?;
    let mut y = Mat::<f64>::zeros(n, pairs.len());
    let mut out_s = Vec::with_capacity(pairs.len());
    for (c, (s, u)) in pairs.iter().enumerate() {
        let w2 = -(s * s).re;
        out_s.push(if w2 >= 0.0 {
            C64::new(0.0, w2.sqrt())
        } else {
            C64::new((-w2).sqrt(), 0.0)
        });
        let big = u[..n]
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(C64::new(1.0, 0.0));
        let phase = if big.norm() > 0.0 {
            big.conj() / big.norm()
        } else {
            C64::new(1.0, 0.0)
        };
        for r in 0..n {
            y[(r, c)] = (u[r] * phase).re;
        }
    }
    l.transpose().solve_upper_triangular_in_place(y.as_mut());
    Some(
        out_s
            .into_iter()
            .enumerate()
            .map(|(c, s)| (s, (0..n).map(|r| C64::new(y[(r, c)], 0.0)).collect()))
            .collect(),
    )
}

/// An M-orthonormal basis of the rigid-mode shapes accepted so far.
#[derive(Default)]
pub(super) struct RigidBasis {
    basis: Vec<Vec<C64>>,
}

impl RigidBasis {
    /// Add `y` if it is not (to 1 % of its energy) in the span of the basis.
    pub(super) fn add(&mut self, m: &Mat<f64>, y: &[C64]) -> bool {
        let my = mat_vec(m, y);
        let yy: f64 = y.iter().zip(&my).map(|(a, b)| (a.conj() * b).re).sum();
        if yy.is_nan() || yy <= 0.0 {
            return false;
        }
        let mut r = y.to_vec();
        for q in &self.basis {
            let c: C64 = q.iter().zip(&my).map(|(a, b)| a.conj() * b).sum();
            r.iter_mut().zip(q).for_each(|(ri, qi)| *ri -= c * qi);
        }
        let mr = mat_vec(m, &r);
        let rr: f64 = r.iter().zip(&mr).map(|(a, b)| (a.conj() * b).re).sum();
        if rr > 0.01 * yy {
            let f = 1.0 / rr.sqrt();
            self.basis.push(r.into_iter().map(|v| v * f).collect());
            true
        } else {
            false
        }
    }
}

/// The blocks of the first-order problem: the mass factor `L`, `K~ = L^-1 K L^-T`,
/// `C~ = L^-1 C L^-T`, and the scale `w0` (rad/s) that balances the state matrix
/// `A = [[0, w0 I], [-K~/w0, -C~]]` (state `[u; u' / w0]`, `u = L^T y`).
struct FirstOrder {
    l: Mat<f64>,
    kt: Mat<f64>,
    ct: Mat<f64>,
    w0: f64,
}

fn first_order(lin: &LinearModel) -> Result<FirstOrder, LinearError> {
    let l = mass_factor(lin)?;
    let sandwich = |a: &Mat<f64>| {
        let mut d = a.clone();
        l.solve_lower_triangular_in_place(d.as_mut());
        let mut t = d.transpose().to_owned();
        l.solve_lower_triangular_in_place(t.as_mut());
        t.transpose().to_owned()
    };
    let kt = sandwich(lin.reduced_stiffness());
    let ct = sandwich(lin.reduced_damping());
    let kmax = kt.norm_max();
    let w0 = if kmax > 0.0 {
        kmax.sqrt()
    } else {
        ct.norm_max().max(1.0)
    };
    Ok(FirstOrder { l, kt, ct, w0 })
}

/// Reduced size above which the modes below a frequency limit come from the block
/// shift-invert Arnoldi iteration ([`super::krylov`]) rather than the dense solve: the dense
/// solve costs about 25 (2n)^3 flops, 1 s at n = 400 on one core.
const KRYLOV_FROM: usize = 400;

/// Whether the Krylov iteration beats the dense solve: it needs a space of about twice the
/// eigenvalues it finds (both of each conjugate pair), and its full reorthogonalisation
/// and Ritz solves grow with the square and cube of that, so it pays while the modes below
/// the limit are a small part of the spectrum. Their number is that of the undamped
/// problem (Sylvester: the eigenvalues of `K~` below `(1.2 s_max)^2`, from a symmetric
/// eigenvalue solve, about a twentieth of the dense first-order cost); damping moves
/// eigenvalues, not their count, much.
fn krylov_pays(kt: &Mat<f64>, s_max: f64) -> bool {
    let n = kt.nrows();
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * (kt[(i, j)] + kt[(j, i)]));
    let Ok(w2) = ks.self_adjoint_eigenvalues(Side::Lower) else {
        return false;
    };
    let below = w2.iter().filter(|&&v| v <= (1.2 * s_max).powi(2)).count();
    4 * below + 64 < 2 * (2 * n) / 3
}

/// `(s, y)` of the damped first-order problem: one per conjugate pair, every real one, and
/// every eigenvalue below `rigid_s` (rad/s; deduplicated by the caller). With `s_max`
/// (rad/s) on a large model, only (at least) those with `|s| <= s_max`.
pub(super) fn damped_eigen(
    lin: &LinearModel,
    rigid_s: f64,
    s_max: Option<f64>,
) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let fo = first_order(lin)?;
    let n = fo.l.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    let found = match s_max {
        Some(s_max) if n >= KRYLOV_FROM && s_max > 0.0 && krylov_pays(&fo.kt, s_max) => {
            super::krylov::low_eigen(&fo.kt, &fo.ct, fo.w0, s_max.max(2.0 * rigid_s))
        }
        _ => None,
    };
    let pairs: Vec<(C64, Vec<C64>)> = match found {
        Some(p) => p,
        None => dense_first_order(&fo)?,
    };
    // the spectrum's scale, for what counts as real: the dense solve's largest |s|, or the
    // balancing scale w0 (about the largest natural frequency) for the partial set
    let smax = pairs.iter().map(|(s, _)| s.norm()).fold(fo.w0, f64::max);
    let tol_im = 1e-12 * smax.max(1.0);
    let keep: Vec<&(C64, Vec<C64>)> = pairs
        .iter()
        .filter(|(s, _)| s.im > -tol_im || s.norm() < rigid_s)
        .collect();
    // y = L^-T u, real and imaginary parts together
    let mut z = Mat::<f64>::zeros(n, 2 * keep.len());
    for (c, (_, u)) in keep.iter().enumerate() {
        for r in 0..n {
            z[(r, 2 * c)] = u[r].re;
            z[(r, 2 * c + 1)] = u[r].im;
        }
    }
    fo.l.transpose().solve_upper_triangular_in_place(z.as_mut());
    Ok(keep
        .iter()
        .enumerate()
        .map(|(c, (s, _))| {
            let mut s = *s;
            if s.im.abs() <= tol_im || s.norm() < rigid_s {
                s.im = s.im.abs();
            }
            if s.im <= tol_im {
                s.im = 0.0;
            }
            (
                s,
                (0..n)
                    .map(|r| C64::new(z[(r, 2 * c)], z[(r, 2 * c + 1)]))
                    .collect(),
            )
        })
        .collect())
}

/// Every eigenpair `(s, u)` of the first-order matrix by the dense solver (`u`: the
/// displacement half of the eigenvector).
fn dense_first_order(fo: &FirstOrder) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let (n, w0) = (fo.kt.nrows(), fo.w0);
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                w0
            } else {
                0.0
            }
        }
        (false, true) => -fo.kt[(i - n, j)] / w0,
        (false, false) => -fo.ct[(i - n, j - n)],
    });
    let e = a
        .eigen()
        .map_err(|e| LinearError::Eigen(format!("state-space eigen: {e:?}")))?;
    let (sv, u) = (e.S(), e.U());
    Ok((0..2 * n)
        .map(|i| {
            (
                C64::new(sv[i].re, sv[i].im),
                (0..n)
                    .map(|r| C64::new(u[(r, i)].re, u[(r, i)].im))
                    .collect(),
            )
        })
        .collect())
}
