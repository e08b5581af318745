//! Newton machinery shared by the static, steady-state and time-integration solvers: the
//! workspace they iterate in (allocated once per solve, nothing allocated per iteration)
//! and the one report of each failure (a non-finite element contribution, a singular
//! iteration matrix, a Newton iteration that does not converge), each naming the
//! equations and elements responsible.

use super::diagnose;
use crate::assembly::{JacobianRequest, Workspace, assemble};
use crate::error::{Contributor, SolveError};
use crate::math::sparse::{LuFailure, SparseLu};
use crate::model::{Coefficients, Model, Params, State};

/// Buffers of a Newton iteration on the model's iteration matrix.
pub(crate) struct NewtonSystem {
    /// Element scratch.
    pub ws: Workspace,
    /// Factorisation of the iteration matrix.
    pub lu: SparseLu,
    /// Iteration-matrix values, in the model's pattern order.
    pub values: Vec<f64>,
    /// Generalized forces (one per DOF).
    pub forces: Vec<f64>,
    /// Constraint residuals (one per multiplier).
    pub phi: Vec<f64>,
    /// Right-hand side, then correction (DOFs, then multipliers).
    pub rhs: Vec<f64>,
}

impl NewtonSystem {
    /// Buffers for `model`; `lu` is the factorisation to use (general, or held for
    /// repeated solves).
    pub fn new(model: &Model, lu: SparseLu) -> Self {
        Self {
            ws: Workspace::new(model),
            lu,
            values: vec![0.0; model.pattern().nnz()],
            forces: vec![0.0; model.n_dof()],
            phi: vec![0.0; model.n_multipliers()],
            rhs: vec![0.0; model.n_unknowns()],
        }
    }

    /// Assemble forces and residuals (and the iteration matrix with `coeffs`, if given) at
    /// `state`; a non-finite contribution is reported as [`not_finite`].
    pub fn assemble(
        &mut self,
        model: &Model,
        params: &Params,
        state: &State,
        coeffs: Option<Coefficients>,
        iteration: usize,
    ) -> Result<(), SolveError> {
        let jacobian = coeffs.map(|coeffs| JacobianRequest {
            coeffs,
            values: &mut self.values,
        });
        match assemble(
            model,
            params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            jacobian,
        ) {
            Some(e) => Err(not_finite(params, state.t, iteration, e)),
            None => Ok(()),
        }
    }

    /// The largest generalized force and the largest constraint residual.
    pub fn residuals(&self) -> (f64, f64) {
        (max_abs(&self.forces), max_abs(&self.phi))
    }
}

/// `max |x_i|`.
pub(crate) fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |a, v| a.max(v.abs()))
}

/// An element returned a NaN or an infinite force, residual or Jacobian entry.
pub(crate) fn not_finite(params: &Params, t: f64, iteration: usize, element: usize) -> SolveError {
    let e = &params.elements()[element];
    SolveError::NotFinite {
        t,
        iteration,
        equation: format!("{} {}", e.kind(), e.name()),
        hint: format!(
            "{} {} returned a NaN or infinite force or residual: check its parameters (and a user load's closure) at this state",
            e.kind(),
            e.name()
        ),
    }
}

/// The iteration matrix is singular. `matrix` names it (e.g. "the stiffness matrix"),
/// `cause` says what usually makes it so for this solver; the pivot's equation and the
/// elements acting on it are appended. `describe` names unknowns beyond the model's (a
/// bordered system's extra row).
pub(crate) fn singular(
    model: &Model,
    t: f64,
    iteration: usize,
    failure: LuFailure,
    matrix: &str,
    cause: &str,
) -> SolveError {
    let describe = |i: usize| {
        if i < model.n_unknowns() {
            model.describe_unknown(i)
        } else {
            "train speed".into()
        }
    };
    let equation = match failure {
        LuFailure::Singular { index: Some(i) } => describe(i),
        LuFailure::Singular { index: None } => matrix.into(),
        LuFailure::OutOfMemory => "out of memory".into(),
    };
    let acting = match failure {
        LuFailure::Singular { index: Some(i) } if i < model.n_dof() => format!(
            "; acting on {}: {}",
            model.describe_unknown(i),
            diagnose::describe_elements_on(model, i)
        ),
        LuFailure::Singular { index: Some(i) } if i < model.n_unknowns() => format!(
            "; {} may duplicate another constraint",
            model.describe_unknown(i)
        ),
        _ => String::new(),
    };
    SolveError::Singular {
        t,
        iteration,
        equation,
        hint: format!("{cause}{acting}"),
    }
}

/// The `k` equations with the largest weighted values, named (NaN first).
pub(crate) fn worst(
    model: &Model,
    values: &[f64],
    weights: impl Fn(usize) -> f64,
    k: usize,
) -> Vec<Contributor> {
    diagnose::largest(values, weights, k)
        .into_iter()
        .map(|(i, value)| Contributor {
            equation: model.describe_unknown(i),
            value,
        })
        .collect()
}

/// Newton did not converge in `iterations`: the largest residual forces, named.
pub(crate) fn diverged(
    model: &Model,
    t: f64,
    iterations: usize,
    forces: &[f64],
    hint: String,
) -> SolveError {
    SolveError::NewtonDiverged {
        t,
        iterations,
        residual: max_abs(forces),
        worst: worst(model, forces, |_| 1.0, 3),
        hint,
    }
}
