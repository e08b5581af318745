//! Whirl (complex) modes of a spinning linear rotor, `M q'' + (C + Omega G) q' + K q = 0`,
//! by the dense eigenvalues of the first-order form
//! `[[0, I], [-M^-1 K, -M^-1 (C + Omega G)]]`. Meant for small and reduced models (the state
//! matrix is 2n x 2n, dense); Campbell diagrams of the reduced shaft line (n ~ 100-200) are
//! cheap.
//!
//! Forward/backward: with q = Re(q^ e^{i w t}), w > 0, the orbit of a node in the (uy, uz)
//! plane runs in the sense of the spin (+x) when Im(conj(uy^) uz^) < 0. The sum of
//! -2 Im(conj(uy^) uz^) over the lateral node pairs, relative to sum(|uy^|^2 + |uz^|^2),
//! classifies the mode (|ratio| < 1e-6, or lateral motion below 1e-10 of the mode's
//! squared norm: no whirl, i.e. axial or torsional).

use super::error::{FeError, FeResult, InputProblem};
use super::reduced::ReducedModel;
use super::system::FeSystem;
use crate::math::EigenError;
use crate::math::sparse;
use faer::Mat;

/// Whirl sense of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WhirlDirection {
    /// Orbit in the sense of the spin.
    Forward,
    /// Orbit against the spin.
    Backward,
    /// No lateral orbit (axial, torsional) or a planar one.
    None,
}

/// One complex mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Whirl {
    /// Damped natural frequency |Im s| / 2 pi (Hz).
    pub frequency_hz: f64,
    /// Damping ratio -Re s / |s|.
    pub damping_ratio: f64,
    /// Whirl sense.
    pub direction: WhirlDirection,
    /// Eigenvalue s = (re, im), im > 0.
    pub eigenvalue: (f64, f64),
}

/// Complex modes (Im s > 0, ascending frequency) of dense M, C, G, K at spin `omega`
/// (rad/s). `lateral` lists (uy, uz) coordinate pairs used for the whirl sense; `shape`
/// maps a complex coordinate vector to those pairs if the coordinates are not physical
/// (pass `None` to use the coordinates directly).
pub fn whirl_dense(
    m: &Mat<f64>,
    c: &Mat<f64>,
    g: &Mat<f64>,
    k: &Mat<f64>,
    omega: f64,
    lateral: &[(usize, usize)],
    shape: Option<&Mat<f64>>,
) -> FeResult<Vec<Whirl>> {
    let n = m.nrows();
    if [c, g, k].iter().any(|a| a.nrows() != n || a.ncols() != n) || m.ncols() != n {
        return Err(FeError::InvalidInput(InputProblem::WhirlShapes));
    }
    if !omega.is_finite() {
        return Err(FeError::InvalidInput(InputProblem::NotFinite {
            what: "spin speed",
        }));
    }
    let lu = m.partial_piv_lu();
    let minv_k = faer::linalg::solvers::Solve::solve(&lu, k);
    let d = Mat::from_fn(n, n, |i, j| c[(i, j)] + omega * g[(i, j)]);
    let minv_d = faer::linalg::solvers::Solve::solve(&lu, &d);
    if !(minv_k.norm_max().is_finite() && minv_d.norm_max().is_finite()) {
        return Err(FeError::MassNotPositiveDefinite);
    }
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -minv_k[(i - n, j)],
        (false, false) => -minv_d[(i - n, j - n)],
    });
    let e = a.eigen().map_err(|_| EigenError::NoConvergence {
        problem: "state-space eigen",
    })?;
    let (s, u) = (e.S(), e.U());
    let mut out = Vec::new();
    for i in 0..2 * n {
        let si = s[i];
        if si.im <= 0.0 {
            continue;
        }
        // displacement part of the eigenvector, mapped to physical DOFs if needed
        let q: Vec<(f64, f64)> = (0..n).map(|r| (u[(r, i)].re, u[(r, i)].im)).collect();
        let phys: Vec<(f64, f64)> = match shape {
            None => q,
            Some(psi) => (0..psi.nrows())
                .map(|r| {
                    (0..n).fold((0.0, 0.0), |acc, c| {
                        (acc.0 + psi[(r, c)] * q[c].0, acc.1 + psi[(r, c)] * q[c].1)
                    })
                })
                .collect(),
        };
        let (mut w, mut norm) = (0.0, 0.0);
        for &(iy, iz) in lateral {
            let (a, b) = (phys[iy], phys[iz]);
            // Im(conj(a) b) = a.re b.im - a.im b.re
            w += -2.0 * (a.0 * b.1 - a.1 * b.0);
            norm += a.0 * a.0 + a.1 * a.1 + b.0 * b.0 + b.1 * b.1;
        }
        // a mode without lateral motion (axial, torsion) has round-off orbits: no sense
        let total: f64 = phys.iter().map(|p| p.0 * p.0 + p.1 * p.1).sum();
        let ratio = if norm > 1e-10 * total { w / norm } else { 0.0 };
        let direction = if ratio > 1e-6 {
            WhirlDirection::Forward
        } else if ratio < -1e-6 {
            WhirlDirection::Backward
        } else {
            WhirlDirection::None
        };
        let mag = (si.re * si.re + si.im * si.im).sqrt();
        out.push(Whirl {
            frequency_hz: si.im / (2.0 * std::f64::consts::PI),
            damping_ratio: if mag > 0.0 { -si.re / mag } else { 0.0 },
            direction,
            eigenvalue: (si.re, si.im),
        });
    }
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(out)
}

/// Whirl modes of a (small) full system at spin `omega` (rad/s), undamped, over its free
/// DOFs. Dense: refuse more than 2000 free DOFs (reduce the model first).
pub fn whirl(system: &FeSystem, omega: f64) -> FeResult<Vec<Whirl>> {
    let free = system.free_dofs();
    if free.len() > 2000 {
        return Err(FeError::InvalidInput(InputProblem::WhirlSize {
            free: free.len(),
        }));
    }
    let map = sparse::index_map(system.n_dofs(), &free);
    let sub = |a: &sparse::Sparse| sparse::submatrix_dense(a.as_ref(), &map, free.len(), &free);
    let (k, m) = (sub(system.k()), sub(system.m()));
    let g = system
        .g()
        .map_or_else(|| Mat::zeros(free.len(), free.len()), sub);
    let c = Mat::zeros(free.len(), free.len());
    let lateral: Vec<(usize, usize)> = (0..system.nodes().len())
        .filter_map(|nd| {
            let y = system.dof_index(nd, 1).map(|d| map[d])?;
            let z = system.dof_index(nd, 2).map(|d| map[d])?;
            (y != usize::MAX && z != usize::MAX).then_some((y, z))
        })
        .collect();
    whirl_dense(&m, &c, &g, &k, omega, &lateral, None)
}

impl ReducedModel {
    /// Whirl modes of the reduced model at spin `omega` (rad/s) with the listed reduced
    /// coordinates fixed (e.g. bearings), damping C_r included. The whirl sense is judged
    /// on the recovered full-model lateral DOFs when the basis is kept, else on the
    /// interface DOFs.
    pub fn whirl(&self, omega: f64, fixed: &[usize]) -> FeResult<Vec<Whirl>> {
        let mut is_fixed = vec![false; self.n()];
        for &f in fixed {
            if f >= self.n() {
                return Err(FeError::InvalidInput(InputProblem::CoordinateRange {
                    coordinate: f,
                }));
            }
            is_fixed[f] = true;
        }
        let keep: Vec<usize> = (0..self.n()).filter(|&i| !is_fixed[i]).collect();
        let sub = |a: &Mat<f64>| Mat::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
        let (m, c, g, k) = (
            sub(&self.mass),
            sub(&self.damping),
            sub(&self.gyroscopic),
            sub(&self.stiffness),
        );
        match (&self.psi, &self.system) {
            (Some(psi), Some(sys)) => {
                let shape = Mat::from_fn(psi.nrows(), keep.len(), |r, c| psi[(r, keep[c])]);
                let lateral: Vec<(usize, usize)> = (0..sys.nodes().len())
                    .filter_map(|nd| Some((sys.dof_index(nd, 1)?, sys.dof_index(nd, 2)?)))
                    .collect();
                whirl_dense(&m, &c, &g, &k, omega, &lateral, Some(&shape))
            }
            _ => {
                let shape = Mat::from_fn(self.n(), keep.len(), |r, c| {
                    f64::from(u8::from(keep[c] == r))
                });
                let lateral: Vec<(usize, usize)> = self
                    .interfaces
                    .iter()
                    .filter_map(|i| {
                        let y = i.local_dofs.iter().position(|&d| d == 1)?;
                        let z = i.local_dofs.iter().position(|&d| d == 2)?;
                        Some((i.coordinates[y], i.coordinates[z]))
                    })
                    .collect();
                whirl_dense(&m, &c, &g, &k, omega, &lateral, Some(&shape))
            }
        }
    }
}
