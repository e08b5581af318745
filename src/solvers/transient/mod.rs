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

mod adaptive;
mod consistent;
mod step;

use super::newton;
use crate::assembly::{JacobianRequest, Workspace, assemble};
use crate::error::SolveError;
use crate::math::sparse::{LuFailure, SparseLu};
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

    /// One step of size `h` from `state` (which must hold a consistent state at `t_n`).
    /// On success `state` holds `t_{n+1}`; on failure it is left unchanged.
    pub fn step(&mut self, state: &mut State, h: f64) -> Result<(), SolveError> {
        let result = self.step_inner(state, h);
        if result.is_err() {
            state.clone_from(&self.prev);
        }
        result
    }

    fn accept(&mut self, state: &mut State) -> Result<(), SolveError> {
        self.model.commit_memory(&self.params, state);
        self.stats.steps += 1;
        Ok(())
    }

    /// Integrate from `state.t` to `t_end`, calling `observer` after every accepted step.
    /// The state must be consistent (see [`Self::initialize`]).
    pub fn run(
        &mut self,
        state: &mut State,
        t_end: f64,
        observer: &mut dyn crate::model::Observer,
    ) -> Result<TransientStats, SolveError> {
        match self.opts.adaptive {
            None => self.run_fixed(state, t_end, observer)?,
            Some(a) => self.run_adaptive(state, t_end, observer, a)?,
        }
        Ok(self.stats)
    }

    /// [`Self::run`] with fixed steps, the last one shortened to end at `t_end`.
    fn run_fixed(
        &mut self,
        state: &mut State,
        t_end: f64,
        observer: &mut dyn crate::model::Observer,
    ) -> Result<(), SolveError> {
        let t0 = state.t;
        let mut n: u64 = 0;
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
        Ok(())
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
