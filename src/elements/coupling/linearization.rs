//! Equivalent linearisation of nonlinear couplings for linear analyses (the couplings paper,
//! "Nonlinear systems"): "a stiffness is assumed corresponding to a specific element
//! displacement; the calculation is performed, and if the resulting displacement differs
//! from that assumed, a new stiffness is selected corresponding to the computed response
//! and the calculation is repeated; convergence can be accelerated by the equivalent
//! linearization method".
//!
//! The equivalent stiffness of a restoring law `F(x)` at harmonic amplitude `A` is its
//! first-harmonic (describing-function) gain
//! `k_eq(A) = (1 / (pi A)) int_0^{2 pi} F(A sin t) sin t dt`, which minimises the mean square
//! of `F(A sin t) - k A sin t` over a cycle. Closed forms: cubic `k1 x + k3 x^3` gives
//! `k1 + 3/4 k3 A^2`; a backlash (dead zone of half-width `h`) spring `k` gives
//! `k (1 - (2/pi)(asin(h/A) + (h/A) sqrt(1 - (h/A)^2)))` for `A > h`.
//!
//! [`iterate`] closes the loop: given the linear analysis `A(k)` (e.g. a transfer-matrix
//! forced response with the coupling as a spring `k`), it finds the self-consistent `k`,
//! `k = k_eq(A(k))`, by a secant iteration on `k_eq(A(k)) - k` safeguarded by the plain
//! substitution the paper describes.
//!
//! ```
//! use driveline::elements::coupling::linearization::{equivalent_stiffness, iterate, IterateOptions};
//! // a hardening spring 1e4 x + 1e9 x^3 at 2 mm: 1e4 + 0.75 * 1e9 * 4e-6 = 1.3e4
//! let law = |x: f64| 1e4 * x + 1e9 * x.powi(3);
//! let k = equivalent_stiffness(&law, 2e-3, 256).unwrap();
//! assert!((k / 1.3e4 - 1.0).abs() < 1e-12);
//! // a 1 kg oscillator, 10 N at 10 Hz: A = F / |k - m w^2| solved self-consistently
//! let w2 = (2.0 * std::f64::consts::PI * 10.0f64).powi(2);
//! let sol = iterate(&law, |k| Ok::<_, String>(10.0 / (k - w2).abs()), 1e4, &IterateOptions::default()).unwrap();
//! assert!((sol.amplitude * (sol.stiffness - w2).abs() - 10.0).abs() < 1e-6);
//! ```

use crate::model::{ElementError, ParamInfo, Rule};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Why an equivalent linearisation fails.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LinearizationError {
    /// An input out of range (amplitude, quadrature points, initial stiffness).
    #[error(transparent)]
    Input(#[from] ElementError),
    /// The law is not finite at a point of the cycle.
    #[error("the law is not finite at x = {x}")]
    LawNotFinite {
        /// The deflection.
        x: f64,
    },
    /// The linear analysis failed at a stiffness.
    #[error("linear analysis at k = {stiffness}: {reason}")]
    Analysis {
        /// The stiffness it was run with.
        stiffness: f64,
        /// Its error.
        reason: String,
    },
    /// The linear analysis gave an amplitude that is not finite and positive.
    #[error("linear analysis at k = {stiffness} gave amplitude {amplitude}")]
    BadAmplitude {
        /// The stiffness it was run with.
        stiffness: f64,
        /// The amplitude.
        amplitude: f64,
    },
    /// No self-consistent stiffness within the iteration limit.
    #[error(
        "equivalent linearisation did not converge in {iterations} iterations (last k = {stiffness}, amplitude {amplitude})"
    )]
    NoConvergence {
        /// The limit.
        iterations: usize,
        /// The last stiffness.
        stiffness: f64,
        /// Its amplitude.
        amplitude: f64,
    },
}

/// First-harmonic equivalent stiffness of `law` at amplitude `a` (> 0), by the
/// trapezoidal rule on `n` points of the period (spectrally accurate for smooth laws; for
/// laws with kinks, e.g. tables and dead zones, the error falls as `1/n^2`).
pub fn equivalent_stiffness(
    law: &dyn Fn(f64) -> f64,
    a: f64,
    n: usize,
) -> Result<f64, LinearizationError> {
    ParamInfo::new("amplitude", "", Rule::Positive).check(a)?;
    ParamInfo::new(
        "quadrature points",
        "",
        Rule::Within {
            min: 8.0,
            max: f64::MAX,
        },
    )
    .check(n as f64)?;
    let mut s = 0.0;
    for i in 0..n {
        let t = 2.0 * PI * (i as f64 + 0.5) / n as f64;
        let st = t.sin();
        let f = law(a * st);
        if !f.is_finite() {
            return Err(LinearizationError::LawNotFinite { x: a * st });
        }
        s += f * st;
    }
    Ok(s * (2.0 * PI / n as f64) / (PI * a))
}

/// Options of [`iterate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IterateOptions {
    /// relative tolerance on the stiffness
    pub tolerance: f64,
    /// iteration limit
    pub max_iterations: usize,
    /// quadrature points of [`equivalent_stiffness`]
    pub quadrature: usize,
}

impl Default for IterateOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 100,
            quadrature: 1024,
        }
    }
}

/// A converged equivalent linearisation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Linearized {
    /// the self-consistent stiffness
    pub stiffness: f64,
    /// the element's response amplitude at that stiffness
    pub amplitude: f64,
    /// iterations used
    pub iterations: usize,
}

/// Find `k = k_eq(A(k))` for the linear analysis `analysis(k) -> A` from `k0`.
pub fn iterate<E: std::fmt::Display>(
    law: &dyn Fn(f64) -> f64,
    mut analysis: impl FnMut(f64) -> Result<f64, E>,
    k0: f64,
    opts: &IterateOptions,
) -> Result<Linearized, LinearizationError> {
    ParamInfo::new("initial stiffness", "", Rule::Positive).check(k0)?;
    let mut g = |k: f64| -> Result<(f64, f64), LinearizationError> {
        let a = analysis(k).map_err(|e| LinearizationError::Analysis {
            stiffness: k,
            reason: e.to_string(),
        })?;
        if !(a.is_finite() && a > 0.0) {
            return Err(LinearizationError::BadAmplitude {
                stiffness: k,
                amplitude: a,
            });
        }
        Ok((equivalent_stiffness(law, a, opts.quadrature)?, a))
    };
    // substitution step, then secant on r(k) = k_eq(A(k)) - k
    let (mut k_prev, (ke, mut a)) = (k0, g(k0)?);
    let mut r_prev = ke - k0;
    let mut k = ke;
    for it in 1..=opts.max_iterations {
        let (ke, ak) = g(k)?;
        a = ak;
        let r = ke - k;
        if r.abs() <= opts.tolerance * k.abs() {
            return Ok(Linearized {
                stiffness: k,
                amplitude: a,
                iterations: it,
            });
        }
        let denom = r - r_prev;
        let mut next = if denom != 0.0 {
            k - r * (k - k_prev) / denom
        } else {
            ke
        };
        // keep the stiffness positive; fall back to a damped substitution
        if !(next.is_finite() && next > 0.0) {
            next = 0.5 * (k + ke.max(f64::MIN_POSITIVE));
        }
        k_prev = k;
        r_prev = r;
        k = next;
    }
    Err(LinearizationError::NoConvergence {
        iterations: opts.max_iterations,
        stiffness: k,
        amplitude: a,
    })
}
