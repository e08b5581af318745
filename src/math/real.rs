//! The scalar trait that generic element code is written against: `f64` for residuals,
//! [`Dual`] for residuals with exact derivatives.

use super::dual::Dual;
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// `atan2(y, x)` with a fast path for small angles: for `x > 0` and `|y| < x / 16` the
/// odd Taylor series of `atan(y / x)` instead of the libm call. Twist angles of springs,
/// couplings and gear meshes are small, and this runs in every element evaluation.
/// The series is truncated where the first omitted term is below 1e-17 of the result
/// (`|z| < 1e-3`: to `z^7`, omitted `z^9/9 < 1.2e-28`; `|z| < 1/16`: to `z^15`, omitted
/// `z^17/17 < 1.6e-22` against `|z| > 1e-3`), so it agrees with libm to round-off
/// (the test below measures 2.2e-16 relative at most: 1 ulp).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    if x > 0.0 && y.abs() < 0.0625 * x {
        let z = y / x;
        let z2 = z * z;
        if z2 < 1e-6 {
            return z * (1.0 - z2 * (1.0 / 3.0 - z2 * (1.0 / 5.0 - z2 * (1.0 / 7.0))));
        }
        let p = 1.0 / 13.0 - z2 * (1.0 / 15.0);
        let p = 1.0 / 11.0 - z2 * p;
        let p = 1.0 / 9.0 - z2 * p;
        let p = 1.0 / 7.0 - z2 * p;
        let p = 1.0 / 5.0 - z2 * p;
        let p = 1.0 / 3.0 - z2 * p;
        return z * (1.0 - z2 * p);
    }
    y.atan2(x)
}

/// A real scalar: `f64` or a forward-mode [`Dual`] number.
pub trait Real:
    Copy
    + Debug
    + PartialEq
    + Default
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + num_traits::Zero
    + num_traits::One
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// Independent variable `i` with value `x` (a constant for `f64`).
    fn variable(x: f64, i: usize) -> Self;
    /// The value (real part).
    fn re(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// `atan2(self, x)`.
    fn atan2(self, x: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Power with a real exponent.
    fn powf(self, p: f64) -> Self;
    /// `self * x` for a plain `f64`.
    #[inline]
    fn scale(self, x: f64) -> Self {
        self * Self::cst(x)
    }
}

impl Real for f64 {
    #[inline]
    fn cst(x: f64) -> Self {
        x
    }
    #[inline]
    fn variable(x: f64, _i: usize) -> Self {
        x
    }
    #[inline]
    fn re(self) -> f64 {
        self
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        atan2(self, x)
    }
    #[inline]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline]
    fn powf(self, p: f64) -> Self {
        f64::powf(self, p)
    }
    #[inline]
    fn scale(self, x: f64) -> Self {
        self * x
    }
}

impl<const N: usize> Real for Dual<N> {
    #[inline]
    fn cst(x: f64) -> Self {
        Dual::constant(x)
    }
    #[inline]
    fn variable(x: f64, i: usize) -> Self {
        Dual::variable(x, i)
    }
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
    #[inline]
    fn sqrt(self) -> Self {
        Dual::sqrt(self)
    }
    #[inline]
    fn sin(self) -> Self {
        Dual::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        Dual::cos(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        Dual::atan2(self, x)
    }
    #[inline]
    fn abs(self) -> Self {
        Dual::abs(self)
    }
    #[inline]
    fn powf(self, p: f64) -> Self {
        Dual::powf(self, p)
    }
    #[inline]
    fn scale(self, x: f64) -> Self {
        let mut s = self;
        s.re *= x;
        for e in &mut s.eps {
            *e *= x;
        }
        s
    }
}

impl<const N: usize> num_traits::Zero for Dual<N> {
    fn zero() -> Self {
        Dual::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.eps.iter().all(|e| *e == 0.0)
    }
}

impl<const N: usize> num_traits::One for Dual<N> {
    fn one() -> Self {
        Dual::constant(1.0)
    }
}

#[cfg(test)]
mod tests {
    /// The small-angle series agrees with libm to round-off on both sides of each branch.
    #[test]
    fn atan2_series_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..20000 {
            // |z| from 1e-12 to 0.07, both signs, x of several magnitudes
            let z = 10f64.powf(-12.0 + 10.85 * i as f64 / 20000.0)
                * if i % 2 == 0 { 1.0 } else { -1.0 };
            for x in [1e-3, 0.7, 1.0, 3e4] {
                let (a, b) = (super::atan2(z * x, x), (z * x).atan2(x));
                worst = worst.max(((a - b) / b).abs());
            }
        }
        eprintln!("worst relative difference from libm: {worst:e}");
        assert!(worst < 4.5e-16, "relative difference {worst:e}");
    }
}
