//! The bordered Newton system of the steady state and every buffer of the iteration: the
//! stiffness and damping blocks, the speed column, residuals and the sparse LU.

use crate::assembly::{JacobianRequest, Workspace, assemble};
use crate::error::SolveError;
use crate::math::rotation::skew;
use crate::math::sparse::{SparseLu, SparsePattern};
use crate::model::{Coefficients, ElementId, Model, Params, State};
use crate::solvers::newton;
use nalgebra::Vector3;

/// Coefficients of the iteration-matrix blocks.
const fn coeffs(
    mass: f64,
    damping: f64,
    stiffness: f64,
    multiplier: f64,
    constraint: f64,
) -> Coefficients {
    Coefficients {
        mass,
        damping,
        stiffness,
        multiplier,
        constraint,
    }
}
/// `K` and the constraint blocks.
const STIFFNESS: Coefficients = coeffs(0.0, 0.0, 1.0, 1.0, 1.0);
/// `C`.
const DAMPING: Coefficients = coeffs(0.0, 1.0, 0.0, 0.0, 0.0);
/// The bordered system and every buffer of the iteration, allocated once per solve.
pub(super) struct SteadyWorkspace {
    pub(super) ws: Workspace,
    /// Rows of the rheonomic constraints (prescribed speeds); empty: bordered by the speed.
    pub(super) tdep_rows: Vec<usize>,
    /// The model's pattern, bordered by a dense last row and column unless prescribed.
    pub(super) bpat: SparsePattern,
    /// Position in `bpat` of each entry of the model's pattern.
    pub(super) map: Vec<usize>,
    pub(super) lu: SparseLu,
    pub(super) kvals: Vec<f64>,
    pub(super) cvals: Vec<f64>,
    pub(super) vals: Vec<f64>,
    pub(super) forces: Vec<f64>,
    pub(super) phi: Vec<f64>,
    pub(super) phi_p: Vec<f64>,
    pub(super) phi_m: Vec<f64>,
    pub(super) rhs: Vec<f64>,
    /// Speed direction in velocity space at the current configuration.
    pub(super) vdir: Vec<f64>,
    /// Scratch of length `n` (products with the pattern).
    pub(super) x: Vec<f64>,
    pub(super) y: Vec<f64>,
    /// Scratch states (a trial configuration, the current one).
    pub(super) trial: State,
    pub(super) current: State,
}

impl SteadyWorkspace {
    pub(super) fn new(model: &Model, state: &State) -> Self {
        let n = model.n_unknowns();
        let tdep_rows: Vec<usize> = model
            .elements()
            .iter()
            .enumerate()
            .filter(|(_, e)| e.is_time_dependent() && e.n_multipliers() > 0)
            .flat_map(|(i, _)| {
                let l = model.layout(ElementId(i));
                l.mult_offset..l.mult_offset + l.n_mult
            })
            .collect();
        let nb = if tdep_rows.is_empty() { n + 1 } else { n };
        let base = model.pattern();
        let mut entries = Vec::with_capacity(base.nnz() + 2 * nb);
        for c in 0..n {
            for k in base.col_ptr()[c]..base.col_ptr()[c + 1] {
                entries.push((base.row_indices()[k], c));
            }
        }
        if tdep_rows.is_empty() {
            for i in 0..nb {
                entries.push((i, n));
                entries.push((n, i));
            }
        }
        let bpat = SparsePattern::from_entries(nb, &entries);
        let map: Vec<usize> = (0..base.nnz())
            .map(|k| {
                let c = base.col_ptr().partition_point(|&p| p <= k) - 1;
                bpat.index(base.row_indices()[k], c).unwrap_or(0)
            })
            .collect();
        let n_mult = model.n_multipliers();
        Self {
            ws: Workspace::new(model),
            tdep_rows,
            lu: SparseLu::new(bpat.clone()),
            vals: vec![0.0; bpat.nnz()],
            bpat,
            map,
            kvals: vec![0.0; base.nnz()],
            cvals: vec![0.0; base.nnz()],
            forces: vec![0.0; model.n_dof()],
            phi: vec![0.0; n_mult],
            phi_p: vec![0.0; n_mult],
            phi_m: vec![0.0; n_mult],
            rhs: vec![0.0; nb],
            vdir: vec![0.0; model.n_dof()],
            x: vec![0.0; n],
            y: vec![0.0; n],
            trial: state.clone(),
            current: state.clone(),
        }
    }

    pub(super) fn prescribed(&self) -> bool {
        !self.tdep_rows.is_empty()
    }

    /// Forces and residuals only.
    pub(super) fn residual(
        &mut self,
        model: &Model,
        params: &Params,
        state: &State,
        it: usize,
    ) -> Result<(), SolveError> {
        match assemble(
            model,
            params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            None,
        ) {
            Some(e) => Err(newton::not_finite(params, state.t, it, e)),
            None => Ok(()),
        }
    }

    /// `J = K + C dv/dq` into `vals` (bordered pattern), with forces and residuals; the spin
    /// follows the body's tilt, `dw_i/dtheta_i = -(w_i)^`.
    pub(super) fn jacobian(
        &mut self,
        model: &Model,
        params: &Params,
        state: &State,
        it: usize,
    ) -> Result<(), SolveError> {
        let bad = assemble(
            model,
            params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            Some(JacobianRequest {
                coeffs: STIFFNESS,
                values: &mut self.kvals,
            }),
        );
        if let Some(e) = bad {
            return Err(newton::not_finite(params, state.t, it, e));
        }
        assemble(
            model,
            params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            Some(JacobianRequest {
                coeffs: DAMPING,
                values: &mut self.cvals,
            }),
        );
        self.vals.fill(0.0);
        for (k, &p) in self.map.iter().enumerate() {
            self.vals[p] += self.kvals[k];
        }
        let base = model.pattern();
        for node in model.nodes() {
            if !node.is_rigid() {
                continue;
            }
            let o = node.dof_offset + 3;
            let w = Vector3::new(state.v[o], state.v[o + 1], state.v[o + 2]);
            if w.norm() == 0.0 {
                continue;
            }
            let dw = -skew(&w);
            for c in 0..3 {
                // column o + c of C*dv/dq = sum_j C[:, o+j] dw[j, c]
                for j in 0..3 {
                    let f = dw[(j, c)];
                    if f == 0.0 {
                        continue;
                    }
                    let col = o + j;
                    for k in base.col_ptr()[col]..base.col_ptr()[col + 1] {
                        let r = base.row_indices()[k];
                        if let Some(p) = self.bpat.index(r, o + c) {
                            self.vals[p] += self.cvals[k] * f;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// `y = A x` for block values `a` of the model's pattern and `x = (vdir, 0)`.
    pub(super) fn times_vdir(&mut self, model: &Model, block: Block) {
        let n_dof = model.n_dof();
        self.x[..n_dof].copy_from_slice(&self.vdir);
        self.x[n_dof..].fill(0.0);
        self.y.fill(0.0);
        let a = match block {
            Block::Stiffness => &self.kvals,
            Block::Damping => &self.cvals,
        };
        model.pattern().mul_add(a, &self.x, &mut self.y);
    }
}

#[derive(Clone, Copy)]
pub(super) enum Block {
    Stiffness,
    Damping,
}
