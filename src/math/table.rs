//! Piecewise-linear tables `y(x)` (nonlinear bushing curves, speed-dependent coefficients,
//! speed profiles), evaluable on dual numbers.

use crate::math::Real;

/// Why points do not make a [`Table`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// `x` and `y` differ in length.
    #[error("table has {x} x values but {y} y values")]
    LengthMismatch {
        /// Number of x values.
        x: usize,
        /// Number of y values.
        y: usize,
    },
    /// Fewer than two points.
    #[error("a table needs at least two points")]
    TooFewPoints {
        /// Number of points given.
        points: usize,
    },
    /// A value is NaN or infinite.
    #[error("table has a non-finite value")]
    NotFinite {
        /// Index of the first point with a non-finite x or y.
        index: usize,
    },
    /// The x values do not increase strictly.
    #[error("table x values must be strictly increasing")]
    NotIncreasing {
        /// Index of the first x value not above its predecessor.
        index: usize,
    },
}

/// A piecewise-linear function through sorted points, extrapolated linearly.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Table {
    /// A table through `(x, y)` points; `x` strictly increasing, at least two points, all
    /// finite.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, TableError> {
        if x.len() != y.len() {
            return Err(TableError::LengthMismatch {
                x: x.len(),
                y: y.len(),
            });
        }
        if x.len() < 2 {
            return Err(TableError::TooFewPoints { points: x.len() });
        }
        if let Some(index) = x
            .iter()
            .zip(&y)
            .position(|(a, b)| !(a.is_finite() && b.is_finite()))
        {
            return Err(TableError::NotFinite { index });
        }
        if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
            return Err(TableError::NotIncreasing { index: i + 1 });
        }
        Ok(Self { x, y })
    }

    /// Abscissae.
    pub fn xs(&self) -> &[f64] {
        &self.x
    }

    /// Ordinates.
    pub fn ys(&self) -> &[f64] {
        &self.y
    }

    /// Index `i` of the segment `[x_i, x_i+1]` used at `x` (end segments extrapolate).
    fn segment(&self, x: f64) -> usize {
        let n = self.x.len();
        match self.x.binary_search_by(|p| p.total_cmp(&x)) {
            Ok(i) => i.min(n - 2),
            Err(i) => i.saturating_sub(1).min(n - 2),
        }
    }

    /// `y(x)`.
    pub fn eval<T: Real>(&self, x: T) -> T {
        let i = self.segment(x.re());
        let slope = (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]);
        T::cst(self.y[i]) + (x - T::cst(self.x[i])).scale(slope)
    }

    /// `dy/dx` at `x`.
    pub fn slope(&self, x: f64) -> f64 {
        let i = self.segment(x);
        (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i])
    }

    /// Exact integral of `y` from `a` to `b` (used to turn a speed profile into an angle).
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        if b < a {
            return -self.integral(b, a);
        }
        // Integrate piece by piece between breakpoints inside (a, b).
        let mut total = 0.0;
        let mut x0 = a;
        let mut pts: Vec<f64> = self.x.iter().copied().filter(|&x| x > a && x < b).collect();
        pts.push(b);
        for x1 in pts {
            let ym = self.eval(0.5 * (x0 + x1));
            total += ym * (x1 - x0); // exact for a linear piece (midpoint rule)
            x0 = x1;
        }
        total
    }
}
