//! Adaptive step-size control: the local error estimate of a step, rejection and step
//! changes, and the report of a step size that cannot be reduced further.

use super::{AdaptiveStep, GeneralizedAlpha};
use crate::error::{Contributor, SolveError};
use crate::model::{Observer, State};

impl GeneralizedAlpha<'_> {
    /// Local error estimate of the last step (weighted max norm; <= 1 is within tolerance):
    /// the Newmark-family displacement error `(beta - 1/6) h^2 (vdot_{n+1} - vdot_n)`.
    fn local_error(&self, state: &State, h: f64, a: &AdaptiveStep) -> f64 {
        let c = (self.beta - 1.0 / 6.0).abs() * h * h;
        let mut worst: f64 = 0.0;
        for i in 0..self.model.n_dof() {
            let e = c * (state.vdot[i] - self.prev.vdot[i]);
            let w = a.abs_tol + a.rel_tol * (h * self.dq[i]).abs();
            worst = worst.max((e / w).abs());
        }
        worst
    }

    /// The DOFs with the largest local errors of the last step (for the report of a step
    /// size that cannot be reduced further; only then is the ranking worth its sort).
    fn local_error_ranking(&self, state: &State, h: f64, a: &AdaptiveStep) -> Vec<(usize, f64)> {
        let c = (self.beta - 1.0 / 6.0).abs() * h * h;
        let errs: Vec<f64> = (0..self.model.n_dof())
            .map(|i| {
                c * (state.vdot[i] - self.prev.vdot[i])
                    / (a.abs_tol + a.rel_tol * (h * self.dq[i]).abs())
            })
            .collect();
        crate::solvers::diagnose::largest(&errs, |_| 1.0, 3)
    }

    /// [`Self::run`] with adaptive steps `a`.
    pub(super) fn run_adaptive(
        &mut self,
        state: &mut State,
        t_end: f64,
        observer: &mut dyn Observer,
        a: AdaptiveStep,
    ) -> Result<(), SolveError> {
        let mut h = self.h.min(a.h_max);
        while state.t < t_end - 1e-12 * t_end.abs().max(1.0) {
            let h_try = h.min(t_end - state.t);
            let it0 = self.stats.iterations;
            match self.step(state, h_try) {
                Ok(()) => {
                    let err = self.local_error(state, h_try, &a);
                    if err > 1.0 {
                        // the ranking of the rejected step, at its state, only when
                        // it is reported
                        let top = if h_try <= a.h_min {
                            self.local_error_ranking(state, h_try, &a)
                        } else {
                            Vec::new()
                        };
                        // reject: back to the previous state
                        state.clone_from(&self.prev);
                        self.stats.steps -= 1;
                        self.stats.rejected += 1;
                        h = (h_try * (0.9 * err.powf(-1.0 / 3.0)).max(0.2)).max(a.h_min * 0.999);
                        if h_try <= a.h_min {
                            let iterations = self.stats.iterations - it0;
                            return Err(
                                self.error_underflow(state, h_try, &a, iterations, err, &top)
                            );
                        }
                        continue;
                    }
                    // grow only by a margin, so the factorisation survives most steps
                    let f = (0.9 * err.max(1e-10).powf(-1.0 / 3.0)).min(2.0);
                    if f > 1.5 {
                        h = (h_try * f).min(a.h_max);
                    }
                    if !observer.observe(self.model, &self.params, state) {
                        break;
                    }
                }
                Err(e) => {
                    self.stats.rejected += 1;
                    if h_try <= a.h_min {
                        return Err(newton_underflow(e, state, h_try, &a));
                    }
                    h = (h_try * 0.25).max(a.h_min);
                }
            }
        }
        self.h = h;
        Ok(())
    }

    /// The error of a step rejected for its local error at the minimum step, with the
    /// DOFs of the largest errors `top`.
    fn error_underflow(
        &self,
        state: &State,
        h_try: f64,
        a: &AdaptiveStep,
        iterations: usize,
        err: f64,
        top: &[(usize, f64)],
    ) -> SolveError {
        let worst = top
            .iter()
            .map(|&(i, value)| Contributor {
                equation: self.model.describe_unknown(i),
                value,
            })
            .collect();
        let unknowns: Vec<usize> = top.iter().map(|&(i, _)| i).collect();
        SolveError::StepSizeUnderflow {
            t: state.t,
            h: h_try,
            h_min: a.h_min,
            iterations,
            residual: err,
            worst,
            hint: format!(
                "the local error stays above the tolerance (abs_tol {:.1e}) at the minimum step; {}",
                a.abs_tol,
                crate::solvers::diagnose::step_hint(self.model, state, &unknowns, h_try)
            ),
        }
    }
}

/// The error of a step whose Newton iteration fails at the minimum step: a divergence
/// becomes a step-size underflow, any other error stays as it is.
fn newton_underflow(e: SolveError, state: &State, h_try: f64, a: &AdaptiveStep) -> SolveError {
    match e {
        SolveError::NewtonDiverged {
            worst,
            iterations,
            residual,
            hint,
            ..
        } => SolveError::StepSizeUnderflow {
            t: state.t,
            h: h_try,
            h_min: a.h_min,
            iterations,
            residual,
            worst,
            hint: format!("Newton fails even at the minimum step: {hint}"),
        },
        other => other,
    }
}
