//! The suspended rigid body: its mass and inertia, undamped modes (generalized
//! eigenproblem `K phi = w^2 M phi`) and damped complex modes (state space).

use super::error::{InertiaProblem, SuspensionError};
use super::isolator::{Isolator, damping_matrix, stiffness_matrix};
use nalgebra::{Complex, Matrix3, Matrix6, Vector3, Vector6};
use std::f64::consts::PI;

/// Mass and inertia tensor about the CM of a rigid body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBodyInertia {
    /// mass, kg
    pub mass: f64,
    /// inertia tensor about the CM in the body frame, kg m^2 (full, symmetric)
    pub inertia: Matrix3<f64>,
}

impl RigidBodyInertia {
    /// Validates: positive finite mass, symmetric positive-definite inertia.
    pub fn new(mass: f64, inertia: Matrix3<f64>) -> Result<Self, SuspensionError> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(SuspensionError::InvalidInertia(InertiaProblem::Mass {
                mass,
            }));
        }
        if inertia.iter().any(|v| !v.is_finite())
            || (inertia - inertia.transpose()).abs().max() > 1e-9 * inertia.abs().max()
        {
            return Err(SuspensionError::InvalidInertia(
                InertiaProblem::NotSymmetric,
            ));
        }
        if inertia.cholesky().is_none() {
            return Err(SuspensionError::InvalidInertia(
                InertiaProblem::NotPositiveDefinite,
            ));
        }
        Ok(Self { mass, inertia })
    }

    /// Principal-axis body: `diag(Jxx, Jyy, Jzz)`.
    pub fn diagonal(mass: f64, j: [f64; 3]) -> Result<Self, SuspensionError> {
        Self::new(mass, Matrix3::from_diagonal(&Vector3::from(j)))
    }

    /// 6x6 rigid-body mass matrix about the CM: `diag(m I, J)`.
    pub fn mass_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        m
    }
}

/// An undamped mode of the suspended body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// natural frequency, Hz
    pub frequency_hz: f64,
    /// mass-normalised shape `[ux, uy, uz, rx, ry, rz]` (`phi^T M phi = 1`)
    pub shape: Vector6<f64>,
}

/// A damped (complex) mode: one of each conjugate pair (`Im(lambda) >= 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// eigenvalue `lambda` of the first-order system, 1/s
    pub eigenvalue: Complex<f64>,
    /// `|lambda| / 2 pi`, Hz (the undamped natural frequency for viscous modal damping)
    pub natural_frequency_hz: f64,
    /// `Im(lambda) / 2 pi`, Hz
    pub damped_frequency_hz: f64,
    /// `-Re(lambda) / |lambda|` (1 for a real, overdamped eigenvalue)
    pub damping_ratio: f64,
    /// displacement part of the eigenvector, scaled so its largest entry is 1
    pub shape: [Complex<f64>; 6],
}

fn check_all(isolators: &[Isolator]) -> Result<(), SuspensionError> {
    isolators
        .iter()
        .enumerate()
        .try_for_each(|(i, iso)| iso.validate(i))
}

/// Undamped modes, ascending: `K phi = w^2 M phi` by Cholesky of M (`M = L L^T`) and the
/// symmetric eigenproblem of `L^-1 K L^-T`. A zero frequency means a mechanism (a direction
/// the isolators do not restrain).
pub fn undamped_modes(
    isolators: &[Isolator],
    body: &RigidBodyInertia,
) -> Result<Vec<Mode>, SuspensionError> {
    check_all(isolators)?;
    let k = stiffness_matrix(isolators);
    let m = body.mass_matrix();
    let l = m
        .cholesky()
        .ok_or(SuspensionError::InvalidInertia(InertiaProblem::MassMatrix))?
        .l();
    let linv = l.try_inverse().ok_or(SuspensionError::Eigen {
        problem: "singular Cholesky factor",
    })?;
    let a = linv * k * linv.transpose();
    let a = 0.5 * (a + a.transpose());
    let eig = a.symmetric_eigen();
    let mut modes: Vec<Mode> = (0..6)
        .map(|i| {
            let w2 = eig.eigenvalues[i].max(0.0);
            let shape = linv.transpose() * eig.eigenvectors.column(i);
            Mode {
                frequency_hz: w2.sqrt() / (2.0 * PI),
                shape,
            }
        })
        .collect();
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(modes)
}

/// Damped complex modes from the first-order form `x' = [[0, I], [-M^-1 K, -M^-1 C]] x`,
/// sorted by natural frequency; one entry per conjugate pair and one per real eigenvalue.
pub fn damped_modes(
    isolators: &[Isolator],
    body: &RigidBodyInertia,
) -> Result<Vec<DampedMode>, SuspensionError> {
    check_all(isolators)?;
    let k = stiffness_matrix(isolators);
    let c = damping_matrix(isolators);
    let minv = body
        .mass_matrix()
        .try_inverse()
        .ok_or(SuspensionError::InvalidInertia(
            InertiaProblem::SingularMassMatrix,
        ))?;
    let mk = minv * k;
    let mc = minv * c;
    let a = faer::Mat::<f64>::from_fn(12, 12, |i, j| match (i < 6, j < 6) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - 6 == i)),
        (false, true) => -mk[(i - 6, j)],
        (false, false) => -mc[(i - 6, j - 6)],
    });
    let evd = a.eigen().map_err(|_| SuspensionError::Eigen {
        problem: "the state-space eigen decomposition did not converge",
    })?;
    let (s, u) = (evd.S(), evd.U());
    let scale = a.norm_max().max(1.0);
    let mut out = Vec::new();
    for i in 0..12 {
        let lam = Complex::new(s[i].re, s[i].im);
        if lam.im < -1e-12 * scale {
            continue; // keep one of each conjugate pair
        }
        let mut shape = [Complex::new(0.0, 0.0); 6];
        for (r, v) in shape.iter_mut().enumerate() {
            *v = Complex::new(u[(r, i)].re, u[(r, i)].im);
        }
        let big = shape
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(Complex::new(1.0, 0.0));
        if big.norm() > 0.0 {
            for v in shape.iter_mut() {
                *v /= big;
            }
        }
        let mag = lam.norm();
        out.push(DampedMode {
            eigenvalue: lam,
            natural_frequency_hz: mag / (2.0 * PI),
            damped_frequency_hz: lam.im.max(0.0) / (2.0 * PI),
            damping_ratio: if mag > 0.0 { -lam.re / mag } else { 0.0 },
            shape,
        });
    }
    out.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Ok(out)
}
