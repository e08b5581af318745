//! Static equilibrium: Newton on `F(q) = 0`, `phi(q) = 0` with velocities and accelerations
//! held at their current values (zero for a system at rest).

use crate::assembly::{JacobianRequest, Workspace, assemble};
use crate::error::{Contributor, SolveError};
use crate::math::sparse::{LuFailure, SparseLu};
use crate::model::retract::retract;
use crate::model::{Coefficients, Model, State};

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

/// Solve the static equilibrium in place.
pub fn solve_static(
    model: &Model,
    state: &mut State,
    opts: StaticOptions,
) -> Result<StaticReport, SolveError> {
    let n_dof = model.n_dof();
    let n_mult = model.n_multipliers();
    let mut ws = Workspace::new(model);
    let mut lu = SparseLu::new(model.pattern().clone());
    let mut values = vec![0.0; model.pattern().nnz()];
    let mut forces = vec![0.0; n_dof];
    let mut phi = vec![0.0; n_mult];
    let mut rhs = vec![0.0; n_dof + n_mult];
    let mut reference = state.clone();
    for it in 0..opts.max_iterations {
        let bad = assemble(
            model,
            state,
            &mut ws,
            &mut forces,
            &mut phi,
            Some(JacobianRequest {
                coeffs: Coefficients::STATIC,
                values: &mut values,
            }),
        );
        if let Some(e) = bad {
            let el = &model.elements()[e];
            return Err(SolveError::NotFinite {
                t: state.t,
                iteration: it,
                equation: format!("{} {}", el.kind(), el.name()),
                hint: format!(
                    "{} {} returned a NaN or infinite force or residual: check its parameters (and a user load's closure) at this state",
                    el.kind(),
                    el.name()
                ),
            });
        }
        rhs[..n_dof].copy_from_slice(&forces);
        for m in 0..n_mult {
            rhs[n_dof + m] = -phi[m];
        }
        let singular = |f: LuFailure| SolveError::Singular {
            t: state.t,
            iteration: it,
            equation: match f {
                LuFailure::Singular { index: Some(i) } => model.describe_unknown(i),
                _ => "the stiffness matrix".into(),
            },
            hint: format!(
                "a body has a direction with no stiffness (free spin, missing support); static equilibrium needs every DOF held{}",
                match f {
                    LuFailure::Singular { index: Some(i) } if i < n_dof => format!(
                        "; acting on {}: {}",
                        model.describe_unknown(i),
                        super::diagnose::describe_elements_on(model, i)
                    ),
                    _ => String::new(),
                }
            ),
        };
        lu.factor(&values).map_err(singular)?;
        lu.solve_in_place(&mut rhs).map_err(singular)?;
        let norm = rhs[..n_dof].iter().fold(0.0f64, |a, d| a.max(d.abs()));
        reference.clone_from(state);
        retract(model, &reference, &rhs[..n_dof], state);
        for m in 0..n_mult {
            state.lambda[m] += rhs[n_dof + m];
        }
        if norm <= opts.abs_tol {
            model.commit_memory(state);
            assemble(model, state, &mut ws, &mut forces, &mut phi, None);
            return Ok(StaticReport {
                iterations: it + 1,
                residual_force: forces.iter().fold(0.0f64, |a, f| a.max(f.abs())),
                residual_constraint: phi.iter().fold(0.0f64, |a, f| a.max(f.abs())),
            });
        }
        model.commit_memory(state);
    }
    let mut idx: Vec<usize> = (0..n_dof).collect();
    idx.sort_by(|&a, &b| forces[b].abs().total_cmp(&forces[a].abs()));
    Err(SolveError::NewtonDiverged {
        t: state.t,
        iterations: opts.max_iterations,
        residual: forces.iter().fold(0.0f64, |a, f| a.max(f.abs())),
        worst: idx
            .into_iter()
            .take(3)
            .map(|i| Contributor {
                equation: model.describe_unknown(i),
                value: forces[i].abs(),
            })
            .collect(),
        hint: "the equilibrium may not exist (a mechanism under load) or be far from the start"
            .into(),
    })
}
