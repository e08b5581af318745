//! Static equilibrium: Newton on `F(q) = 0`, `phi(q) = 0` with velocities and accelerations
//! held at their current values (zero for a system at rest).

use super::newton::{self, NewtonSystem};
use crate::error::SolveError;
use crate::math::sparse::SparseLu;
use crate::model::retract::retract;
use crate::model::{Coefficients, Model, Params, State};

/// Options of the static solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticOptions {
    /// Newton iterations allowed.
    pub max_iterations: usize,
    /// Convergence tolerance on corrections (m, rad or coordinate units).
    pub abs_tol: f64,
}

impl Default for StaticOptions {
    fn default() -> Self {
        Self {
            max_iterations: 50,
            abs_tol: 1e-12,
        }
    }
}

/// Result of a static solve.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticReport {
    /// Newton iterations.
    pub iterations: usize,
    /// Largest generalized force left (N or N m).
    pub residual_force: f64,
    /// Largest constraint residual left (m or rad).
    pub residual_constraint: f64,
}

impl StaticOptions {
    /// Solve the static equilibrium of `model` with `params` in place (`state` holds the
    /// guess; its velocities and accelerations are held).
    pub fn solve(
        &self,
        model: &Model,
        params: &Params,
        state: &mut State,
    ) -> Result<StaticReport, SolveError> {
        let n_dof = model.n_dof();
        let mut sys = NewtonSystem::new(model, SparseLu::new(model.pattern().clone()));
        let mut reference = state.clone();
        for it in 0..self.max_iterations {
            sys.assemble(model, params, state, Some(Coefficients::STATIC), it)?;
            let (rf, rc) = sys.rhs.split_at_mut(n_dof);
            rf.copy_from_slice(&sys.forces);
            for (r, p) in rc.iter_mut().zip(&sys.phi) {
                *r = -p;
            }
            let singular = |f| {
                newton::singular(
                    model,
                    state.t,
                    it,
                    f,
                    "the stiffness matrix",
                    "a body has a direction with no stiffness (free spin, missing support); static equilibrium needs every DOF held",
                )
            };
            sys.lu.factor(&sys.values).map_err(singular)?;
            sys.lu.solve_in_place(&mut sys.rhs).map_err(singular)?;
            let norm = newton::max_abs(&sys.rhs[..n_dof]);
            reference.clone_from(state);
            retract(model, &reference, &sys.rhs[..n_dof], state);
            for (l, d) in state.lambda.iter_mut().zip(&sys.rhs[n_dof..]) {
                *l += d;
            }
            model.commit_memory(params, state);
            if norm <= self.abs_tol {
                sys.assemble(model, params, state, None, it)?;
                let (residual_force, residual_constraint) = sys.residuals();
                return Ok(StaticReport {
                    iterations: it + 1,
                    residual_force,
                    residual_constraint,
                });
            }
        }
        Err(newton::diverged(
            model,
            state.t,
            self.max_iterations,
            &sys.forces,
            "the equilibrium may not exist (a mechanism under load) or be far from the start"
                .into(),
        ))
    }
}
