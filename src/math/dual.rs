//! Forward-mode dual numbers with `N` partial derivatives.
//!
//! Elements written generically over [`Real`](super::Real) are evaluated once with `f64`
//! (residual) and once with `Dual<N>` (residual and its exact first derivatives with respect
//! to the `N` seeded perturbations). This gives analytic Jacobians (exact to round-off, no
//! finite-difference step) without hand-deriving every geometric stiffness term.

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A value with `N` first-order partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// Value.
    pub re: f64,
    /// Partial derivatives with respect to the seeded variables.
    pub eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// A constant (all derivatives zero).
    #[inline]
    pub const fn constant(re: f64) -> Self {
        Self { re, eps: [0.0; N] }
    }

    /// The independent variable number `i` with value `re` (derivative 1 in slot `i`).
    #[inline]
    pub fn variable(re: f64, i: usize) -> Self {
        let mut eps = [0.0; N];
        eps[i] = 1.0;
        Self { re, eps }
    }

    /// `f(x)` with derivative `df = f'(x)` applied by the chain rule.
    #[inline]
    fn chain(self, f: f64, df: f64) -> Self {
        let mut eps = self.eps;
        for e in &mut eps {
            *e *= df;
        }
        Self { re: f, eps }
    }
}

impl<const N: usize> Default for Dual<N> {
    fn default() -> Self {
        Self::constant(0.0)
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(mut self, o: Self) -> Self {
        self.re += o.re;
        for i in 0..N {
            self.eps[i] += o.eps[i];
        }
        self
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(mut self, o: Self) -> Self {
        self.re -= o.re;
        for i in 0..N {
            self.eps[i] -= o.eps[i];
        }
        self
    }
}

impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut eps = [0.0; N];
        for (i, e) in eps.iter_mut().enumerate() {
            *e = self.eps[i] * o.re + self.re * o.eps[i];
        }
        Self {
            re: self.re * o.re,
            eps,
        }
    }
}

impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let re = self.re * inv;
        let mut eps = [0.0; N];
        for (i, e) in eps.iter_mut().enumerate() {
            *e = (self.eps[i] - re * o.eps[i]) * inv;
        }
        Self { re, eps }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline]
    fn neg(mut self) -> Self {
        self.re = -self.re;
        for e in &mut self.eps {
            *e = -*e;
        }
        self
    }
}

macro_rules! assign_op {
    ($tr:ident, $m:ident, $op:tt) => {
        impl<const N: usize> $tr for Dual<N> {
            #[inline]
            fn $m(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
assign_op!(AddAssign, add_assign, +);
assign_op!(SubAssign, sub_assign, -);
assign_op!(MulAssign, mul_assign, *);
assign_op!(DivAssign, div_assign, /);

impl<const N: usize> Dual<N> {
    /// Square root.
    #[inline]
    pub fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        // d sqrt(x) = 1 / (2 sqrt x); at x = 0 the derivative is taken as 0 (norm of a zero
        // vector), which keeps elements finite at exactly zero deflection.
        let d = if s > 0.0 { 0.5 / s } else { 0.0 };
        self.chain(s, d)
    }
    /// Sine.
    #[inline]
    pub fn sin(self) -> Self {
        self.chain(self.re.sin(), self.re.cos())
    }
    /// Cosine.
    #[inline]
    pub fn cos(self) -> Self {
        self.chain(self.re.cos(), -self.re.sin())
    }
    /// Four-quadrant arctangent of `self / x`.
    #[inline]
    pub fn atan2(self, x: Self) -> Self {
        let (y0, x0) = (self.re, x.re);
        let r2 = x0 * x0 + y0 * y0;
        let re = crate::math::real::atan2(y0, x0);
        let mut eps = [0.0; N];
        if r2 > 0.0 {
            for (i, e) in eps.iter_mut().enumerate() {
                *e = (x0 * self.eps[i] - y0 * x.eps[i]) / r2;
            }
        }
        Self { re, eps }
    }
    /// Absolute value (derivative sign(x), 0 at 0).
    #[inline]
    pub fn abs(self) -> Self {
        if self.re < 0.0 { -self } else { self }
    }
    /// Power with a real exponent.
    #[inline]
    pub fn powf(self, p: f64) -> Self {
        let v = self.re.powf(p);
        let d = if self.re != 0.0 {
            p * self.re.powf(p - 1.0)
        } else {
            0.0
        };
        self.chain(v, d)
    }
}
