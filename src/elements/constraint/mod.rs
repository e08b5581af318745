//! Kinematic constraints with Lagrange multipliers (index-3): fixed joint, revolute joint,
//! prescribed spin speed. Each writes its residual `phi(q, t)` and its reaction forces
//! `-B^T lambda`; the exact `B` and the geometric stiffness come from dual numbers.
//!
//! Rows are chosen so that for a body spinning about the joint axis their Jacobian does not
//! change with the spin angle (e.g. the revolute's alignment rows project B's *axis* on A's
//! transverse axes): the iteration matrix then stays valid for thousands of steps.

pub mod fixed;
pub mod revolute;
pub mod speed;

use crate::math::Real;
use crate::model::connector::{ConnectorOut, Kinematics};
use nalgebra::Vector3;

/// Rows `p_B - p_A = 0` (global) with their reactions; `lam` are the three multipliers.
pub(crate) fn coincident_points<T: Real>(
    k: &Kinematics<'_, T>,
    out: &mut ConnectorOut<'_, T>,
    first: usize,
) {
    let d = k.marker(1).position - k.marker(0).position;
    let lam = Vector3::new(
        T::cst(k.lambda[first]),
        T::cst(k.lambda[first + 1]),
        T::cst(k.lambda[first + 2]),
    );
    for i in 0..3 {
        out.phi[first + i] = d[i];
    }
    k.apply_force(out, 1, &-lam);
    k.apply_force(out, 0, &lam);
}

/// Row `u . w = 0` for a unit axis `u` of A and `w` of B, with multiplier `lambda[row]`:
/// `d(u.w) = dth_A . (u x w) + dth_B . (w x u)`.
pub(crate) fn perpendicular_axes<T: Real>(
    k: &Kinematics<'_, T>,
    out: &mut ConnectorOut<'_, T>,
    row: usize,
    u: &Vector3<T>,
    w: &Vector3<T>,
) {
    out.phi[row] = u.dot(w);
    let lam = T::cst(k.lambda[row]);
    let uw = u.cross(w);
    k.apply_moment(out, 0, &(uw * -lam));
    k.apply_moment(out, 1, &(uw * lam));
}
