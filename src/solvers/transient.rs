//! Generalized-alpha time integration on the Lie group R^3 x SO(3) per rigid node
//! (Bruls, Cardona & Arnold, Mech. Mach. Theory 48 (2012); Chung & Hulbert, J. Appl. Mech.
//! 60 (1993)), index-3 constraints with the row/multiplier scaling of Bottasso, Bauchau &
//! Cardona (SIAM J. Sci. Comput. 29 (2007)), Newton with the exact element Jacobians and a
//! sparse LU whose symbolic analysis is done once per model.
//!
//! Per step, with `dq` the configuration increment per unit time,
//! `q_{n+1} = q_n o exp(h dq)`, `dq = v_n + h (1/2 - beta) a_n + h beta a_{n+1}`,
//! `v_{n+1} = v_n + h (1 - gamma) a_n + h gamma a_{n+1}`,
//! `(1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) vdot_{n+1} + alpha_f vdot_n`,
//! and the equations of motion and constraints hold at `t_{n+1}`.
//!
//! The iteration matrix `M + h gamma (1-af)/(1-am) C + h^2 beta (1-af)/(1-am) K` (dynamics
//! rows scaled by `h^2 beta (1-af)/(1-am)`, multipliers by its inverse) is factorised only
//! when needed: the numeric factorisation is reused across iterations and steps while Newton
//! contracts fast (modified Newton), and refreshed when it slows down or the step changes.
//! With the spatial angular velocity and spin-invariant element rows, a train spinning
//! about fixed axes keeps a valid factorisation for thousands of steps.

use super::newton;
use crate::assembly::{JacobianRequest, Workspace, assemble};
use crate::error::{Contributor, SolveError};
use crate::math::sparse::{LuFailure, SparseLu};
use crate::model::retract::{retract, retract_scaled};
use crate::model::{Coefficients, Model, Params, State};

/// Adaptive step-size control on the local error of the positions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveStep {
    /// Local error tolerance per step (m or rad), absolute part.
    pub abs_tol: f64,
    /// Relative part (of the step's motion).
    pub rel_tol: f64,
    /// Smallest step (s); below it the solve fails with `StepSizeUnderflow`.
    pub h_min: f64,
    /// Largest step (s).
    pub h_max: f64,
}

/// Options of the generalized-alpha integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransientOptions {
    /// Step (s): fixed, or initial when adaptive.
    pub step: f64,
    /// Spectral radius at infinite frequency, 0 (maximal damping) to 1 (none).
    pub rho_inf: f64,
    /// Newton iterations allowed per step.
    pub max_iterations: usize,
    /// Absolute tolerance on Newton corrections (m, rad, or coordinate units).
    pub abs_tol: f64,
    /// Tolerance relative to the step's motion (and to each multiplier's magnitude).
    pub rel_tol: f64,
    /// Absolute tolerance on multiplier corrections (N or N m): constraint reactions are
    /// converged to `abs_tol_force + rel_tol max |lambda|`, independently of the position
    /// tolerance (a residual force in a constrained direction moves a multiplier, not a
    /// coordinate, so position corrections alone cannot bound reaction errors).
    pub abs_tol_force: f64,
    /// Reuse the factorisation across iterations and steps (modified Newton).
    pub reuse_jacobian: bool,
    /// Adaptive step control (`None` = fixed step).
    pub adaptive: Option<AdaptiveStep>,
}

impl Default for TransientOptions {
    fn default() -> Self {
        Self {
            step: 1e-4,
            rho_inf: 0.9,
            max_iterations: 20,
            abs_tol: 1e-10,
            rel_tol: 1e-8,
            abs_tol_force: 1e-6,
            reuse_jacobian: true,
            adaptive: None,
        }
    }
}

/// Counters of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TransientStats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (adaptive).
    pub rejected: usize,
    /// Newton iterations (linear solves).
    pub iterations: usize,
    /// Residual evaluations.
    pub residuals: usize,
    /// Jacobian assemblies and numeric factorisations.
    pub factorizations: usize,
}

/// The generalized-alpha integrator for one model (owns the factorisation and scratch).
pub struct GeneralizedAlpha<'m> {
    model: &'m Model,
    params: Params,
    opts: TransientOptions,
    alpha_m: f64,
    alpha_f: f64,
    gamma: f64,
    beta: f64,
    ws: Workspace,
    lu: SparseLu,
    values: Vec<f64>,
    diag: Vec<usize>,
    forces: Vec<f64>,
    phi: Vec<f64>,
    rhs: Vec<f64>,
    dq: Vec<f64>,
    /// `1 / (abs_tol + rel_tol |h dq_i|)` per DOF for the step being solved.
    inv_weight: Vec<f64>,
    prev: State,
    factor_h: f64,
    h: f64,
    stats: TransientStats,
}

/// Parameters `(alpha_m, alpha_f, gamma, beta)` from `rho_inf` (Chung & Hulbert 1993).
pub fn alpha_parameters(rho: f64) -> (f64, f64, f64, f64) {
    let am = (2.0 * rho - 1.0) / (rho + 1.0);
    let af = rho / (rho + 1.0);
    let g = 0.5 + af - am;
    let b = 0.25 * (g + 0.5) * (g + 0.5);
    (am, af, g, b)
}

impl<'m> GeneralizedAlpha<'m> {
    /// An integrator for `model` with the parameters `params`.
    pub fn new(
        model: &'m Model,
        params: &Params,
        opts: TransientOptions,
    ) -> Result<Self, SolveError> {
        if !(opts.step.is_finite() && opts.step > 0.0) {
            return Err(SolveError::InvalidOptions(format!(
                "step must be > 0, got {}",
                opts.step
            )));
        }
        if !(0.0..=1.0).contains(&opts.rho_inf) {
            return Err(SolveError::InvalidOptions(format!(
                "rho_inf must be in [0, 1], got {}",
                opts.rho_inf
            )));
        }
        if !(opts.abs_tol > 0.0 && opts.rel_tol >= 0.0 && opts.abs_tol_force > 0.0)
            || opts.max_iterations == 0
        {
            return Err(SolveError::InvalidOptions(
                "tolerances must be > 0 and max_iterations >= 1".into(),
            ));
        }
        if let Some(a) = opts.adaptive {
            if !(a.h_min > 0.0 && a.h_max >= a.h_min && a.abs_tol > 0.0) {
                return Err(SolveError::InvalidOptions(
                    "adaptive: need 0 < h_min <= h_max and abs_tol > 0".into(),
                ));
            }
        }
        let (alpha_m, alpha_f, gamma, beta) = alpha_parameters(opts.rho_inf);
        let lu = SparseLu::for_repeated_solves(model.pattern().clone());
        let n = model.n_unknowns();
        let diag = (0..n)
            .map(|i| model.pattern().index(i, i).unwrap_or(0))
            .collect();
        Ok(Self {
            model,
            params: params.clone(),
            opts,
            alpha_m,
            alpha_f,
            gamma,
            beta,
            ws: Workspace::new(model),
            values: vec![0.0; model.pattern().nnz()],
            lu,
            diag,
            forces: vec![0.0; model.n_dof()],
            phi: vec![0.0; model.n_multipliers()],
            rhs: vec![0.0; n],
            dq: vec![0.0; model.n_dof()],
            inv_weight: vec![0.0; model.n_dof()],
            prev: State::initial(model),
            factor_h: f64::NAN,
            h: opts.step,
            stats: TransientStats::default(),
        })
    }

    /// Counters so far.
    pub fn stats(&self) -> TransientStats {
        self.stats
    }

    /// Current step size (s).
    pub fn step_size(&self) -> f64 {
        self.h
    }

    fn singular(&self, t: f64, iteration: usize, f: LuFailure) -> SolveError {
        newton::singular(
            self.model,
            t,
            iteration,
            f,
            "the iteration matrix",
            "a body may be unconstrained in some direction with no mass or stiffness, or two constraints remove the same motion (redundant constraints)",
        )
    }

    fn factor(
        &mut self,
        state: &State,
        coeffs: Coefficients,
        iteration: usize,
    ) -> Result<(), SolveError> {
        let bad = assemble(
            self.model,
            &self.params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            Some(JacobianRequest {
                coeffs,
                values: &mut self.values,
            }),
        );
        self.stats.residuals += 1;
        if let Some(e) = bad {
            return Err(self.not_finite(state.t, iteration, e));
        }
        self.stats.factorizations += 1;
        self.lu
            .factor(&self.values)
            .map_err(|f| self.singular(state.t, iteration, f))
    }

    fn not_finite(&self, t: f64, iteration: usize, element: usize) -> SolveError {
        newton::not_finite(&self.params, t, iteration, element)
    }

    /// Make `state` consistent at its time: project velocities onto the velocity
    /// constraints, then solve for accelerations and multipliers
    /// (`M vdot + B^T lambda = F`, `B vdot = -(d/dt)^2 phi` along the motion).
    pub fn initialize(&mut self, state: &mut State) -> Result<(), SolveError> {
        let model = self.model;
        let (n_dof, n_mult) = (model.n_dof(), model.n_multipliers());
        state.vdot.fill(0.0);
        state.lambda.fill(0.0);
        let coeffs = Coefficients {
            mass: 1.0,
            damping: 0.0,
            stiffness: 0.0,
            multiplier: 1.0,
            constraint: 1.0,
        };
        self.factor(state, coeffs, 0)?;
        if n_mult > 0 {
            // velocity projection: [M B^T; B 0][dv; mu] = [0; -(B v + phi_t)]
            let eps_t = 1e-6 * self.h.max(1e-9);
            let phi_t = self.phi_time_derivative(state, eps_t)?;
            let mut x = vec![0.0; n_dof + n_mult];
            x[..n_dof].copy_from_slice(&state.v);
            let mut bv = vec![0.0; n_dof + n_mult];
            self.model.pattern().mul_add(&self.values, &x, &mut bv);
            let mut rhs = vec![0.0; n_dof + n_mult];
            for m in 0..n_mult {
                rhs[n_dof + m] = -(bv[n_dof + m] + phi_t[m]);
            }
            if rhs.iter().any(|v| v.abs() > 0.0) {
                self.lu
                    .solve_in_place(&mut rhs)
                    .map_err(|f| self.singular(state.t, 0, f))?;
                for i in 0..n_dof {
                    state.v[i] += rhs[i];
                }
            }
        }
        // accelerations
        let bias = if n_mult > 0 {
            self.acceleration_bias(state)?
        } else {
            Vec::new()
        };
        let bad = assemble(
            model,
            &self.params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            None,
        );
        if let Some(e) = bad {
            return Err(self.not_finite(state.t, 0, e));
        }
        let mut rhs = vec![0.0; n_dof + n_mult];
        rhs[..n_dof].copy_from_slice(&self.forces);
        for m in 0..n_mult {
            rhs[n_dof + m] = -bias[m];
        }
        self.lu
            .solve_in_place(&mut rhs)
            .map_err(|f| self.singular(state.t, 0, f))?;
        state.vdot.copy_from_slice(&rhs[..n_dof]);
        state.a.copy_from_slice(&rhs[..n_dof]);
        state.lambda.copy_from_slice(&rhs[n_dof..]);
        self.factor_h = f64::NAN;
        Ok(())
    }

    /// `phi` at `state` with time `t` and configuration `exp(eps v) q`.
    fn phi_along(
        &mut self,
        state: &State,
        eps: f64,
        t: f64,
        out: &mut [f64],
    ) -> Result<(), SolveError> {
        let mut s = state.clone();
        let step: Vec<f64> = state.v.iter().map(|v| v * eps).collect();
        retract(self.model, state, &step, &mut s);
        s.t = t;
        let bad = assemble(
            self.model,
            &self.params,
            &s,
            &mut self.ws,
            &mut self.forces,
            out,
            None,
        );
        match bad {
            Some(e) => Err(self.not_finite(t, 0, e)),
            None => Ok(()),
        }
    }

    fn phi_time_derivative(&mut self, state: &State, eps: f64) -> Result<Vec<f64>, SolveError> {
        let n = self.model.n_multipliers();
        let (mut p, mut m) = (vec![0.0; n], vec![0.0; n]);
        self.phi_along(state, 0.0, state.t + eps, &mut p)?;
        self.phi_along(state, 0.0, state.t - eps, &mut m)?;
        Ok(p.iter()
            .zip(&m)
            .map(|(a, b)| (a - b) / (2.0 * eps))
            .collect())
    }

    /// `d^2/ds^2 phi(exp(s v) q, t + s)` at `s = 0` by central differences: the part of the
    /// acceleration-level constraint that does not multiply `vdot`.
    fn acceleration_bias(&mut self, state: &State) -> Result<Vec<f64>, SolveError> {
        let n = self.model.n_multipliers();
        let vmax = state.v.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1.0);
        // step small against every motion yet far above round-off: 1e-4 rad or m of motion
        let eps = 1e-4 / vmax;
        let (mut p, mut z, mut m) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.phi_along(state, eps, state.t + eps, &mut p)?;
        self.phi_along(state, 0.0, state.t, &mut z)?;
        self.phi_along(state, -eps, state.t - eps, &mut m)?;
        Ok((0..n)
            .map(|i| (p[i] - 2.0 * z[i] + m[i]) / (eps * eps))
            .collect())
    }

    /// One step of size `h` from `state` (which must hold a consistent state at `t_n`).
    /// On success `state` holds `t_{n+1}`; on failure it is left unchanged.
    pub fn step(&mut self, state: &mut State, h: f64) -> Result<(), SolveError> {
        let result = self.step_inner(state, h);
        if result.is_err() {
            state.clone_from(&self.prev);
        }
        result
    }

    fn step_inner(&mut self, state: &mut State, h: f64) -> Result<(), SolveError> {
        let model = self.model;
        let n_dof = model.n_dof();
        let n_mult = model.n_multipliers();
        let (am, af, g, b) = (self.alpha_m, self.alpha_f, self.gamma, self.beta);
        self.prev.clone_from(state);
        // predictor: vdot_{n+1} = vdot_n. Correction weights of this step: the relative
        // part scales with the predicted motion h dq, which the Newton corrections change
        // by a small fraction only, so one set of weights serves every iteration.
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
        retract_scaled(model, &self.prev, &self.dq, h, state);
        state.t = self.prev.t + h;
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
        // `fresh`: the factorisation is of this step's matrix; `assembled`: forces and phi
        // hold the residual at the current iterate (a factorisation assembles both).
        let mut fresh = false;
        let mut assembled = false;
        if !(self.opts.reuse_jacobian && self.factor_h == h && self.lu.is_factored()) {
            self.factor(state, coeffs, 0)?;
            self.factor_h = h;
            fresh = true;
            assembled = true;
        }
        let mut last_norm = f64::INFINITY;
        let mut last_norm_l = f64::INFINITY;
        for it in 0..self.opts.max_iterations {
            if !assembled {
                let bad = assemble(
                    model,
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
            }
            assembled = false;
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
                self.factor(state, coeffs, it + 1)?;
                fresh = true;
                assembled = true;
                last_norm = f64::INFINITY;
            }
        }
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
        let top = super::diagnose::largest(&all, weights, 3);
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
        let hint = super::diagnose::step_hint(model, state, &unknowns, h);
        Err(SolveError::NewtonDiverged {
            t: state.t,
            iterations: self.opts.max_iterations,
            residual: residual_norm,
            worst,
            hint,
        })
    }

    fn accept(&mut self, state: &mut State) -> Result<(), SolveError> {
        self.model.commit_memory(&self.params, state);
        self.stats.steps += 1;
        Ok(())
    }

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
        super::diagnose::largest(&errs, |_| 1.0, 3)
    }

    /// Integrate from `state.t` to `t_end`, calling `observer` after every accepted step.
    /// The state must be consistent (see [`Self::initialize`]).
    pub fn run(
        &mut self,
        state: &mut State,
        t_end: f64,
        observer: &mut dyn crate::model::Observer,
    ) -> Result<TransientStats, SolveError> {
        let t0 = state.t;
        let mut n: u64 = 0;
        match self.opts.adaptive {
            None => {
                let h = self.opts.step;
                let n_steps = ((t_end - t0) / h - 1e-9).ceil().max(0.0) as u64;
                while n < n_steps {
                    let h_n = if n + 1 == n_steps {
                        t_end - (t0 + n as f64 * h)
                    } else {
                        h
                    };
                    self.step(state, h_n)?;
                    n += 1;
                    // keep t exact on the grid (no accumulation of round-off)
                    state.t = if n == n_steps {
                        t_end
                    } else {
                        t0 + n as f64 * h
                    };
                    if !observer.observe(self.model, &self.params, state) {
                        break;
                    }
                }
            }
            Some(a) => {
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
                                h = (h_try * (0.9 * err.powf(-1.0 / 3.0)).max(0.2))
                                    .max(a.h_min * 0.999);
                                if h_try <= a.h_min {
                                    let worst = top
                                        .iter()
                                        .map(|&(i, value)| Contributor {
                                            equation: self.model.describe_unknown(i),
                                            value,
                                        })
                                        .collect();
                                    let unknowns: Vec<usize> =
                                        top.iter().map(|&(i, _)| i).collect();
                                    return Err(SolveError::StepSizeUnderflow {
                                        t: state.t,
                                        h: h_try,
                                        h_min: a.h_min,
                                        iterations: self.stats.iterations - it0,
                                        residual: err,
                                        worst,
                                        hint: format!(
                                            "the local error stays above the tolerance (abs_tol {:.1e}) at the minimum step; {}",
                                            a.abs_tol,
                                            super::diagnose::step_hint(
                                                self.model, state, &unknowns, h_try
                                            )
                                        ),
                                    });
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
                                return Err(match e {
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
                                        hint: format!(
                                            "Newton fails even at the minimum step: {hint}"
                                        ),
                                    },
                                    other => other,
                                });
                            }
                            h = (h_try * 0.25).max(a.h_min);
                        }
                    }
                }
                self.h = h;
            }
        }
        Ok(self.stats)
    }
}

#[cfg(test)]
mod tests {
    use super::TransientOptions;
    use crate::spec::AnalysisSpec;

    #[test]
    fn scenario_defaults_are_the_integrators() {
        let (a, t) = (AnalysisSpec::default(), TransientOptions::default());
        assert_eq!((a.step, a.rho_inf), (t.step, t.rho_inf));
    }
}
