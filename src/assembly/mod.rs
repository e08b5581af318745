//! Assembly of the global system from element contributions: generalized forces, constraint
//! residuals and the iteration matrix in the model's fixed sparsity pattern. The elements
//! evaluated are the instances of the [`Params`] given (the model supplies the structure:
//! layouts and pattern). Nothing here allocates after [`Workspace::new`].

use crate::model::{Coefficients, Element, ElementContext, ElementOutput, Model, Params, State};

/// Scratch space for element evaluation, sized once per model.
#[derive(Debug, Clone)]
pub struct Workspace {
    force: Vec<f64>,
    phi: Vec<f64>,
    jac: Vec<f64>,
}

impl Workspace {
    /// Scratch for `model`.
    pub fn new(model: &Model) -> Self {
        let m = model.max_local();
        Self {
            force: vec![0.0; m],
            phi: vec![0.0; m],
            jac: vec![0.0; m * m],
        }
    }
}

/// What to assemble besides forces and constraint residuals.
#[derive(Debug)]
pub struct JacobianRequest<'a> {
    /// Block weights.
    pub coeffs: Coefficients,
    /// Values in the model's pattern order; overwritten.
    pub values: &'a mut [f64],
}

/// Assemble the generalized forces (`forces`, length `n_dof`) and the constraint residuals
/// (`phi`, length `n_mult`) at `state`, and the iteration matrix if `jacobian` is given.
///
/// Returns the index of the first element whose contribution is not finite, if any.
pub fn assemble(
    model: &Model,
    params: &Params,
    state: &State,
    ws: &mut Workspace,
    forces: &mut [f64],
    phi: &mut [f64],
    mut jacobian: Option<JacobianRequest<'_>>,
) -> Option<usize> {
    forces.fill(0.0);
    phi.fill(0.0);
    if let Some(j) = jacobian.as_mut() {
        j.values.fill(0.0);
    }
    let n_dof = model.n_dof();
    let coeffs = jacobian
        .as_ref()
        .map(|j| j.coeffs)
        .unwrap_or(Coefficients::STATIC);
    // The local force and residual buffers are zero on entry (Workspace::new) and are
    // zeroed again as they are scattered, instead of a fill before every element.
    debug_assert!(params.belongs_to(model), "parameters of another model");
    for (i, e) in params.elements().iter().enumerate() {
        let l = &model.layouts[i];
        let nl = l.n_local();
        evaluate_into(
            model,
            state,
            ws,
            i,
            e.as_ref(),
            coeffs,
            jacobian.is_some(),
            false,
        );
        let (dof_rows, mult_rows) = l.global.split_at(l.n_dof);
        for (&g, f) in dof_rows.iter().zip(&mut ws.force[..l.n_dof]) {
            forces[g] += *f;
            *f = 0.0;
        }
        for (&g, p) in mult_rows.iter().zip(&mut ws.phi[..l.n_mult]) {
            phi[g - n_dof] += *p;
            *p = 0.0;
        }
        if let Some(j) = jacobian.as_mut() {
            for (&pos, &v) in l.jacobian_map.iter().zip(&ws.jac[..nl * nl]) {
                j.values[pos] += v;
            }
        }
    }
    // One finiteness check of the sums instead of one per entry (a NaN or infinity
    // propagates into the sum); only on failure are the elements re-evaluated to name the
    // first one responsible.
    let finite = forces.iter().chain(phi.iter()).all(|v| v.is_finite())
        && jacobian
            .as_ref()
            .is_none_or(|j| j.values.iter().all(|v| v.is_finite()));
    if finite {
        return None;
    }
    (0..params.elements().len())
        .find(|&i| {
            let l = &model.layouts[i];
            let nl = l.n_local();
            let e = params.elements()[i].as_ref();
            let want_jac = jacobian.is_some();
            evaluate_into(model, state, ws, i, e, coeffs, want_jac, true);
            let bad = |v: &f64| !v.is_finite();
            let found = ws.force[..l.n_dof].iter().any(bad)
                || ws.phi[..l.n_mult].iter().any(bad)
                || (want_jac && ws.jac[..nl * nl].iter().any(bad));
            // leave the buffers zero for the next assembly
            ws.force.fill(0.0);
            ws.phi.fill(0.0);
            found
        })
        // every term finite but the sum overflowed: no single element is to blame, so
        // the first is named (forces near 1e308 N do not arise from valid parameters)
        .or(Some(0))
}

/// Evaluate element `i` into the workspace's local force, residual and Jacobian (the
/// Jacobian is zeroed here; force and residual too if `zero`, else they must be zero).
#[allow(clippy::too_many_arguments)]
fn evaluate_into(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    i: usize,
    e: &dyn Element,
    coeffs: Coefficients,
    want_jac: bool,
    zero: bool,
) {
    let l = &model.layouts[i];
    let nl = l.n_local();
    let ctx = ElementContext::new(model, l, state);
    if want_jac {
        ws.jac[..nl * nl].fill(0.0);
    }
    if zero {
        ws.force[..l.n_dof].fill(0.0);
        ws.phi[..l.n_mult].fill(0.0);
    }
    let mut out = ElementOutput {
        force: &mut ws.force[..l.n_dof],
        phi: &mut ws.phi[..l.n_mult],
        jacobian: if want_jac {
            Some(&mut ws.jac[..nl * nl])
        } else {
            None
        },
        coeffs,
        n: nl,
    };
    e.evaluate(&ctx, &mut out);
}
