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
pub(super) fn undamped_eigen(lin: &LinearModel) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let l = mass_factor(lin)?;
    let k = lin.reduced_stiffness();
    let n = k.nrows();
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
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

/// `(s, y)` of the damped first-order problem: one per conjugate pair, every real one, and
/// every eigenvalue below `rigid_s` (rad/s; deduplicated by the caller).
pub(super) fn damped_eigen(
    lin: &LinearModel,
    rigid_s: f64,
) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let l = mass_factor(lin)?;
    let n = l.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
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
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                w0
            } else {
                0.0
            }
        }
        (false, true) => -kt[(i - n, j)] / w0,
        (false, false) => -ct[(i - n, j - n)],
    });
    let e = a
        .eigen()
        .map_err(|e| LinearError::Eigen(format!("state-space eigen: {e:?}")))?;
    let (sv, u) = (e.S(), e.U());
    let smax = (0..2 * n).map(|i| sv[i].norm()).fold(0.0f64, f64::max);
    let tol_im = 1e-12 * smax.max(1.0);
    let keep: Vec<usize> = (0..2 * n)
        .filter(|&i| sv[i].im > -tol_im || sv[i].norm() < rigid_s)
        .collect();
    // y = L^-T z, real and imaginary parts together
    let mut z = Mat::<f64>::zeros(n, 2 * keep.len());
    for (c, &i) in keep.iter().enumerate() {
        for r in 0..n {
            z[(r, 2 * c)] = u[(r, i)].re;
            z[(r, 2 * c + 1)] = u[(r, i)].im;
        }
    }
    l.transpose().solve_upper_triangular_in_place(z.as_mut());
    Ok(keep
        .iter()
        .enumerate()
        .map(|(c, &i)| {
            let mut s = C64::new(sv[i].re, sv[i].im);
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
