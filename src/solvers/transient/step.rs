//! One generalized-alpha step: the predictor, Newton on the step's equations with the
//! (possibly reused) factorisation, and the report of a step that does not converge.

use super::GeneralizedAlpha;
use crate::assembly::assemble;
use crate::error::{Contributor, SolveError};
use crate::model::retract::retract_scaled;
use crate::model::{Coefficients, State};

/// Coefficients of one step of size `h`: `vdot` and `v` per unit correction of `h dq`,
/// the dynamics row scaling and the acceleration variable per unit correction.
#[derive(Clone, Copy)]
struct StepCoefficients {
    beta_p: f64,
    gamma_p: f64,
    /// Dynamics rows are scaled by `s = 1 / beta_p`, multipliers by its inverse.
    s: f64,
    a_fac: f64,
    coeffs: Coefficients,
}

impl GeneralizedAlpha<'_> {
    pub(super) fn step_inner(&mut self, state: &mut State, h: f64) -> Result<(), SolveError> {
        let model = self.model;
        self.prev.clone_from(state);
        self.predict(state, h);
        let c = self.step_coefficients(h);
        // `fresh`: the factorisation is of this step's matrix; `assembled`: forces and phi
        // hold the residual at the current iterate (a factorisation assembles both).
        let mut fresh = false;
        let mut assembled = false;
        if !(self.opts.reuse_jacobian && self.factor_h == h && self.lu.is_factored()) {
            self.factor(state, c.coeffs, 0)?;
            self.factor_h = h;
            fresh = true;
            assembled = true;
        }
        let mut last_norm = f64::INFINITY;
        let mut last_norm_l = f64::INFINITY;
        for it in 0..self.opts.max_iterations {
            if !assembled {
                self.residual(state, it)?;
            }
            assembled = false;
            let (norm, norm_l) = self.correct(state, h, &c, it)?;
            // Stagnation at round-off: positions converged far below tolerance but the
            // multiplier correction no longer shrinks. A constraint on an absolute spin
            // angle phi carries round-off eps |phi| into the multipliers amplified by
            // A_jj / s (mass over h^2 beta), which grows with time; nothing more can be had.
            if norm <= 1e-2 && norm_l > 1.0 && norm_l >= 0.5 * last_norm_l {
                return self.accept(state);
            }
            last_norm_l = norm_l;
            let norm = norm.max(norm_l);
            retract_scaled(model, &self.prev, &self.dq, h, state);
            if !norm.is_finite() {
                break;
            }
            if norm <= 1.0 {
                return self.accept(state);
            }
            // No early acceptance from a contraction estimate (the simplified-Newton rule
            // eta * |correction| <= kappa, Hairer & Wanner IV.8): the max-norm ratio of
            // successive corrections follows the fast modes and underestimates the slow
            // contraction of a stale matrix (the mesh stiffness drifts with the mesh
            // phase); it accepted steps short of the tolerance. The correction itself
            // must be within tolerance.
            let theta = norm / last_norm;
            last_norm = norm;
            // slow or diverging with an old matrix: refresh it at the current iterate
            if self.opts.reuse_jacobian && !fresh && (theta > 0.5 || it >= 4) {
                self.factor(state, c.coeffs, it + 1)?;
                fresh = true;
                assembled = true;
                last_norm = f64::INFINITY;
            }
        }
        Err(self.diverged(state, h, c.s))
    }

    /// The predictor `vdot_{n+1} = vdot_n` from `self.prev`, and the configuration it
    /// implies at `t_n + h`.
    fn predict(&mut self, state: &mut State, h: f64) {
        let (am, b, g) = (self.alpha_m, self.beta, self.gamma);
        // Correction weights of this step: the relative part scales with the predicted
        // motion h dq, which the Newton corrections change by a small fraction only, so one
        // set of weights serves every iteration.
        let inv_1am = 1.0 / (1.0 - am);
        let (abs_tol, rel_tol) = (self.opts.abs_tol, self.opts.rel_tol);
        let p = &self.prev;
        for (i, (((dq, v), a), iw)) in self
            .dq
            .iter_mut()
            .zip(state.v.iter_mut())
            .zip(state.a.iter_mut())
            .zip(self.inv_weight.iter_mut())
            .enumerate()
        {
            let (pv, pa) = (p.v[i], p.a[i]);
            let a_new = (p.vdot[i] - am * pa) * inv_1am;
            *dq = pv + h * (0.5 - b) * pa + h * b * a_new;
            *v = pv + h * (1.0 - g) * pa + h * g * a_new;
            *a = a_new;
            *iw = 1.0 / (abs_tol + rel_tol * (h * *dq).abs());
        }
        retract_scaled(self.model, &self.prev, &self.dq, h, state);
        state.t = self.prev.t + h;
    }

    fn step_coefficients(&self, h: f64) -> StepCoefficients {
        let (am, af, g, b) = (self.alpha_m, self.alpha_f, self.gamma, self.beta);
        let beta_p = (1.0 - am) / (h * h * b * (1.0 - af));
        let gamma_p = g / (h * b);
        let s = 1.0 / beta_p;
        let coeffs = Coefficients {
            mass: 1.0,
            damping: gamma_p / beta_p,
            stiffness: s,
            multiplier: 1.0,
            constraint: 1.0,
        };
        let a_fac = beta_p * (1.0 - af) / (1.0 - am);
        StepCoefficients {
            beta_p,
            gamma_p,
            s,
            a_fac,
            coeffs,
        }
    }

    /// Forces and constraints at the current iterate.
    fn residual(&mut self, state: &State, it: usize) -> Result<(), SolveError> {
        let bad = assemble(
            self.model,
            &self.params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            None,
        );
        self.stats.residuals += 1;
        if let Some(e) = bad {
            return Err(self.not_finite(state.t, it, e));
        }
        Ok(())
    }

    /// Solve for the Newton correction from the assembled residual and apply it to the
    /// step's unknowns; the weighted norms of the position and multiplier corrections.
    fn correct(
        &mut self,
        state: &mut State,
        h: f64,
        coef: &StepCoefficients,
        it: usize,
    ) -> Result<(f64, f64), SolveError> {
        let n_dof = self.model.n_dof();
        let n_mult = self.model.n_multipliers();
        let (beta_p, gamma_p, s, a_fac) = (coef.beta_p, coef.gamma_p, coef.s, coef.a_fac);
        let (rhs_f, rhs_c) = self.rhs.split_at_mut(n_dof);
        for (r, f) in rhs_f.iter_mut().zip(&self.forces) {
            *r = s * f;
        }
        for (r, c) in rhs_c.iter_mut().zip(&self.phi) {
            *r = -c;
        }
        // Convergence is judged on the Newton correction only (below), never on the
        // residual alone: with a reused factorisation, and with the strongly coupled
        // mesh equations even with a fresh one, a diagonal estimate of the correction
        // from the residual is not a bound on it (it accepted steps whose true
        // correction was far above the tolerance: a 3e-9 relative speed offset at
        // tol 1e-12 on the gear pair with mesh-stiffness variation).
        if let Err(f) = self.lu.solve_in_place(&mut self.rhs) {
            return Err(self.singular(state.t, it, f));
        }
        self.stats.iterations += 1;
        // (the solve rejects non-finite corrections, so plain comparisons suffice)
        let mut norm: f64 = 0.0;
        let inv_h = 1.0 / h;
        for (((((&d, iw), dq), v), vdot), a) in self.rhs[..n_dof]
            .iter()
            .zip(&self.inv_weight)
            .zip(self.dq.iter_mut())
            .zip(state.v.iter_mut())
            .zip(state.vdot.iter_mut())
            .zip(state.a.iter_mut())
        {
            let r = d.abs() * iw;
            if r > norm {
                norm = r;
            }
            *dq += d * inv_h;
            *v += gamma_p * d;
            *vdot += beta_p * d;
            *a += a_fac * d;
        }
        // multipliers: relative to the largest reaction of the system (round-off in a
        // small multiplier scales with the large ones it is solved together with)
        let mut norm_l: f64 = 0.0;
        let mut lam_max: f64 = 0.0;
        for m in 0..n_mult {
            let d = self.rhs[n_dof + m] / s;
            state.lambda[m] += d;
            lam_max = lam_max.max(state.lambda[m].abs());
            norm_l = norm_l.max(d.abs());
        }
        let norm_l = norm_l / (self.opts.abs_tol_force + self.opts.rel_tol * lam_max);
        Ok((norm, norm_l))
    }

    /// The error of a step whose Newton iteration did not converge, with the equations of
    /// the largest residuals (`s`: the dynamics row scaling).
    fn diverged(&self, state: &State, h: f64, s: f64) -> SolveError {
        let model = self.model;
        let n_dof = model.n_dof();
        let weights = |i: usize| {
            if i < n_dof {
                (self.opts.abs_tol + self.opts.rel_tol * (h * self.dq[i]).abs())
                    * self.values[self.diag[i]].abs()
                    / s
            } else {
                self.opts.abs_tol
            }
        };
        let mut all = self.forces.clone();
        all.extend_from_slice(&self.phi);
        let top = crate::solvers::diagnose::largest(&all, weights, 3);
        // the residual the last correction was solved from, as a diagonal estimate of the
        // correction in tolerance units (for the report only)
        let residual_norm = top.first().map_or(0.0, |&(_, v)| v);
        let worst = top
            .iter()
            .map(|&(i, v)| Contributor {
                equation: model.describe_unknown(i),
                value: v,
            })
            .collect();
        let unknowns: Vec<usize> = top.iter().map(|&(i, _)| i).collect();
        let hint = crate::solvers::diagnose::step_hint(model, state, &unknowns, h);
        SolveError::NewtonDiverged {
            t: state.t,
            iterations: self.opts.max_iterations,
            residual: residual_norm,
            worst,
            hint,
        }
    }
}
