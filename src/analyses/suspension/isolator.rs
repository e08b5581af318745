//! Cylindrical isolators and the coupled 6x6 stiffness and damping they give about the
//! body's centre of mass.

use super::error::{IsolatorProblem, SuspensionError};
use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3};

/// A cylindrical isolator between ground and the body: axial stiffness along its axis,
/// radial stiffness in the two perpendicular directions (the reduction-gear paper, section 6).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Isolator {
    /// attachment point relative to the body's CM, m
    pub position: [f64; 3],
    /// unit axis direction
    pub axis: [f64; 3],
    /// axial stiffness K_a, N/m
    pub k_axial: f64,
    /// radial stiffness K_r, N/m
    pub k_radial: f64,
    /// axial damping D_a, N s/m
    pub c_axial: f64,
    /// radial damping D_r, N s/m
    pub c_radial: f64,
}

impl Isolator {
    /// An isolator with damping `D = damping_time * K` (axial and radial alike;
    /// `docs/reference-gearbox.md` uses 1e-3 s). The axis is normalised.
    pub fn new(
        position: [f64; 3],
        axis: [f64; 3],
        k_axial: f64,
        k_radial: f64,
        damping_time: f64,
    ) -> Result<Self, SuspensionError> {
        let n = Vector3::from(axis).norm();
        let iso = Isolator {
            position,
            axis: if n > 0.0 {
                [axis[0] / n, axis[1] / n, axis[2] / n]
            } else {
                axis
            },
            k_axial,
            k_radial,
            c_axial: damping_time * k_axial,
            c_radial: damping_time * k_radial,
        };
        iso.validate(0)?;
        Ok(iso)
    }

    pub(super) fn validate(&self, index: usize) -> Result<(), SuspensionError> {
        let bad = |why: IsolatorProblem| SuspensionError::InvalidIsolator { index, why };
        if self
            .position
            .iter()
            .chain(&self.axis)
            .any(|v| !v.is_finite())
        {
            return Err(bad(IsolatorProblem::NotFinite));
        }
        let n = Vector3::from(self.axis).norm();
        if (n - 1.0).abs() > 1e-9 {
            return Err(bad(IsolatorProblem::Axis { norm: n }));
        }
        for (name, v) in [
            ("k_axial", self.k_axial),
            ("k_radial", self.k_radial),
            ("c_axial", self.c_axial),
            ("c_radial", self.c_radial),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(IsolatorProblem::Coefficient {
                    what: name,
                    value: v,
                }));
            }
        }
        Ok(())
    }

    /// 3x3 translational stiffness in the body frame: `K_r I + (K_a - K_r) a a^T`.
    pub fn stiffness3(&self) -> Matrix3<f64> {
        cylindrical(self.axis, self.k_axial, self.k_radial)
    }

    /// 3x3 translational damping in the body frame.
    pub fn damping3(&self) -> Matrix3<f64> {
        cylindrical(self.axis, self.c_axial, self.c_radial)
    }

    /// 6x6 stiffness about the CM: `T^T K3 T`, `T = [I, -[p]x]` (the attachment point moves
    /// by `u + theta x p` for a CM translation `u` and small rotation `theta`).
    pub fn stiffness6(&self) -> Matrix6<f64> {
        to_cm(&self.stiffness3(), self.position)
    }

    /// 6x6 damping about the CM.
    pub fn damping6(&self) -> Matrix6<f64> {
        to_cm(&self.damping3(), self.position)
    }
}

fn cylindrical(axis: [f64; 3], ka: f64, kr: f64) -> Matrix3<f64> {
    let a = Vector3::from(axis);
    Matrix3::identity() * kr + a * a.transpose() * (ka - kr)
}

fn to_cm(k3: &Matrix3<f64>, p: [f64; 3]) -> Matrix6<f64> {
    let px = Vector3::from(p).cross_matrix();
    let mut t = SMatrix::<f64, 3, 6>::zeros();
    t.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-px));
    let k = t.transpose() * k3 * t;
    0.5 * (k + k.transpose())
}

/// Coupled 6x6 stiffness about the CM of a set of isolators (sum of [`Isolator::stiffness6`]).
pub fn stiffness_matrix(isolators: &[Isolator]) -> Matrix6<f64> {
    isolators.iter().map(Isolator::stiffness6).sum()
}

/// Coupled 6x6 damping about the CM.
pub fn damping_matrix(isolators: &[Isolator]) -> Matrix6<f64> {
    isolators.iter().map(Isolator::damping6).sum()
}
