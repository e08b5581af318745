//! Rotations on SO(3): exponential map, skew matrices, swing-twist, unwrapping.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

/// Skew-symmetric matrix `a^` with `a^ b = a x b`.
#[inline]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Exponential map: the unit quaternion of the rotation vector `phi` (angle |phi| about
/// phi/|phi|). Uses the series near zero so it is accurate for tiny increments.
pub fn exp_map(phi: &Vector3<f64>) -> UnitQuaternion<f64> {
    let t2 = phi.norm_squared();
    let (c, s) = if t2 < 0.01 {
        // |phi| < 0.1 rad (every integration step): Taylor series of cos(x/2) and
        // sin(x/2)/x to x^8; the first omitted terms are below 3e-20.
        let x = 0.25 * t2; // (x/2)^2
        (
            1.0 - x / 2.0 * (1.0 - x / 12.0 * (1.0 - x / 30.0 * (1.0 - x / 56.0))),
            0.5 * (1.0 - x / 6.0 * (1.0 - x / 20.0 * (1.0 - x / 42.0 * (1.0 - x / 72.0)))),
        )
    } else {
        let th = t2.sqrt();
        ((0.5 * th).cos(), (0.5 * th).sin() / th)
    };
    UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
        c,
        s * phi.x,
        s * phi.y,
        s * phi.z,
    ))
}

/// Left (spatial) update `exp(phi^) q`, re-normalised so orthonormality stays at round-off
/// over millions of steps.
#[inline]
pub fn rotate_left(phi: &Vector3<f64>, q: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    let r = (exp_map(phi) * q).into_inner();
    // one reciprocal square root and four products instead of nalgebra's four divisions
    let inv = 1.0 / r.norm();
    UnitQuaternion::new_unchecked(r * inv)
}

/// Unwrap an angle known modulo 2 pi against the previous unwrapped value
/// (numerics-notes section 2): `phi + 2 pi round((prev - phi) / 2 pi)`.
#[inline]
pub fn unwrap_angle(raw: f64, prev: f64) -> f64 {
    raw + unwrap_offset(raw, prev)
}

/// The whole turns `2 pi n` that [`unwrap_angle`] adds to `raw`.
#[inline]
pub fn unwrap_offset(raw: f64, prev: f64) -> f64 {
    2.0 * PI * round_nearest((prev - raw) * (0.5 / PI))
}

/// `x.round()` (half away from zero) without a libm call: the x86-64 baseline has no
/// rounding instruction, and the spin-angle unwrapping calls this in every element
/// evaluation. Exact for |x| < 2^52; beyond that every f64 is an integer already.
#[inline]
pub fn round_nearest(x: f64) -> f64 {
    if x.abs() < 4.5e15 {
        ((x.abs() + 0.5) as i64 as f64).copysign(x)
    } else {
        x
    }
}

/// Largest entry of `R^T R - I`: how far a rotation matrix is from orthonormal.
pub fn orthonormality_error(r: &Matrix3<f64>) -> f64 {
    (r.transpose() * r - Matrix3::identity()).abs().max()
}

/// Any unit vector orthogonal to the unit vector `a`.
pub fn orthogonal_unit(a: &Vector3<f64>) -> Vector3<f64> {
    let t = if a.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    a.cross(&t).normalize()
}
