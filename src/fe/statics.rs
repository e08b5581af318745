//! Linear static solution K u = f with fixed (optionally prescribed) DOFs, and the
//! reactions at the fixed DOFs.

use super::error::{DofConflict, FeError, FeResult, InputProblem};
use super::system::FeSystem;
use crate::math::sparse::{self, Ldlt};
use faer::Mat;

/// Result of a static solve.
#[derive(Debug, Clone)]
pub struct StaticSolution {
    /// Displacements of every DOF (prescribed values at fixed DOFs).
    pub displacement: Vec<f64>,
    /// Reactions r = K u - f at every DOF: the force (moment) the supports apply to the
    /// structure; zero to round-off at free DOFs.
    pub reaction: Vec<f64>,
}

impl StaticSolution {
    /// Reactions at the fixed DOFs only, as (DOF index, value).
    pub fn reactions_at(&self, system: &FeSystem) -> Vec<(usize, f64)> {
        (0..system.n_dofs())
            .filter(|&i| system.fixed()[i])
            .map(|i| (i, self.reaction[i]))
            .collect()
    }
}

/// Solves K u = f on the free DOFs, with u = `prescribed` values at the listed fixed DOFs
/// (others fixed at zero), by sparse LDL^T of K_ff. Errors with [`FeError::Mechanism`] if the
/// constraints leave a rigid-body mode free, and on a prescribed DOF that is not fixed.
pub fn solve_static(
    system: &FeSystem,
    load: &[f64],
    prescribed: &[(usize, f64)],
) -> FeResult<StaticSolution> {
    let n = system.n_dofs();
    if load.len() != n {
        return Err(FeError::InvalidInput(InputProblem::LoadLength {
            len: load.len(),
            dofs: n,
        }));
    }
    if load.iter().any(|v| !v.is_finite()) {
        return Err(FeError::InvalidInput(InputProblem::NotFinite {
            what: "load vector",
        }));
    }
    let mut u = vec![0.0; n];
    for &(i, v) in prescribed {
        if i >= n || !system.fixed()[i] {
            return Err(FeError::DofConflict(DofConflict::PrescribedFree { dof: i }));
        }
        if !v.is_finite() {
            return Err(FeError::InvalidInput(InputProblem::PrescribedValue {
                dof: i,
            }));
        }
        u[i] = v;
    }
    let free = system.free_dofs();
    if !free.is_empty() {
        let map = sparse::index_map(n, &free);
        let kff = sparse::submatrix(system.k().as_ref(), &map, free.len(), &free)?;
        let factor = factor_or_mechanism(system, &kff, &free)?;
        // f_f - K_fc u_c
        let ku = sparse::spmv(system.k().as_ref(), &u);
        let rhs = Mat::from_fn(free.len(), 1, |r, _| load[free[r]] - ku[free[r]]);
        let x = factor.solve(rhs.as_ref());
        for (r, &g) in free.iter().enumerate() {
            u[g] = x[(r, 0)];
        }
    }
    let ku = sparse::spmv(system.k().as_ref(), &u);
    let reaction: Vec<f64> = ku.iter().zip(load).map(|(a, b)| a - b).collect();
    Ok(StaticSolution {
        displacement: u,
        reaction,
    })
}

/// LDL^T of a stiffness restricted to `keep`, mapping a bad pivot to a named DOF.
pub(crate) fn factor_or_mechanism(
    system: &FeSystem,
    k: &sparse::Sparse,
    keep: &[usize],
) -> FeResult<Ldlt> {
    Ldlt::positive_definite(k.as_ref()).map_err(|e| match e.pivot_index() {
        Some(j) => {
            let d = system.dofs()[keep[j]];
            FeError::Mechanism {
                dof: keep[j],
                node: d.node,
                local: d.dof as usize,
            }
        }
        None => e.into(),
    })
}
