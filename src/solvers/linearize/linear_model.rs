//! The linear model's accessors, the kinematic coupling `W`, the projection onto the null
//! space of the constraints, and the null-space basis itself.

use super::{ElementBlocks, LinearError, LinearModel, NodeSummary, SpinBlock};
use crate::math::sparse::SparsePattern;
use crate::model::{Params, State};
use faer::Mat;
use nalgebra::{Matrix3, Vector3};

// the names of the documentation's links
#[cfg(doc)]
use crate::model::Model;

impl LinearModel {
    /// Number of DOFs of the full model.
    pub fn n_dof(&self) -> usize {
        self.mass.nrows()
    }
    /// Number of constraint equations.
    pub fn n_constraints(&self) -> usize {
        self.constraint.nrows()
    }
    /// Rank of the constraint Jacobian (independent constraints).
    pub fn constraint_rank(&self) -> usize {
        self.rank
    }
    /// Number of independent coordinates after constraint elimination.
    pub fn n_reduced(&self) -> usize {
        self.null_space.ncols()
    }
    /// Mass matrix `M = -dF/dvdot` (DOF space).
    pub fn mass(&self) -> &Mat<f64> {
        &self.mass
    }
    /// Damping and gyroscopic matrix `C = -dF/dv` (DOF space, velocity DOFs).
    pub fn damping(&self) -> &Mat<f64> {
        &self.damping
    }
    /// Stiffness matrix `K = -dF/dq` with geometric and centrifugal terms (DOF space).
    pub fn stiffness(&self) -> &Mat<f64> {
        &self.stiffness
    }
    /// Constraint Jacobian `B = dPhi/dq` (constraint equations x DOFs).
    pub fn constraint_jacobian(&self) -> &Mat<f64> {
        &self.constraint
    }
    /// The spinning rigid nodes and their reference angular velocities (`W` blocks).
    pub fn spin_blocks(&self) -> &[SpinBlock] {
        &self.spin
    }
    /// Whether any node turns in the reference state.
    pub fn is_spinning(&self) -> bool {
        !self.spin.is_empty()
    }
    /// Null-space basis `N` (DOFs x reduced coordinates), orthonormal columns, `B N = 0`.
    pub fn null_space(&self) -> &Mat<f64> {
        &self.null_space
    }
    /// Reduced mass `N^T M N`.
    pub fn reduced_mass(&self) -> &Mat<f64> {
        &self.reduced_mass
    }
    /// Reduced effective damping `N^T (C - M W) N` (damping, gyroscopic, kinematic).
    pub fn reduced_damping(&self) -> &Mat<f64> {
        &self.reduced_damping
    }
    /// Reduced effective stiffness `N^T (K - C W) N`.
    pub fn reduced_stiffness(&self) -> &Mat<f64> {
        &self.reduced_stiffness
    }
    /// `C - M W` in the DOF space (the coefficient of `dq'` once `dv = dq' - W dq`).
    pub fn effective_damping(&self) -> Mat<f64> {
        let mut c = self.damping.clone();
        self.add_times_w(&self.mass, -1.0, &mut c);
        c
    }
    /// `K - C W` in the DOF space (the coefficient of `dq`).
    pub fn effective_stiffness(&self) -> Mat<f64> {
        let mut k = self.stiffness.clone();
        self.add_times_w(&self.damping, -1.0, &mut k);
        k
    }
    /// `out += alpha X W`, touching only the rotational columns of spinning nodes.
    pub(crate) fn add_times_w(&self, x: &Mat<f64>, alpha: f64, out: &mut Mat<f64>) {
        for b in &self.spin {
            let w = skew(&b.omega);
            for c in 0..3 {
                for j in 0..3 {
                    let f = alpha * w[(j, c)];
                    if f == 0.0 {
                        continue;
                    }
                    for r in 0..x.nrows() {
                        out[(r, b.dof + c)] += x[(r, b.dof + j)] * f;
                    }
                }
            }
        }
    }
    /// `W x` for a complex DOF vector.
    pub(crate) fn w_times(&self, x: &[nalgebra::Complex<f64>]) -> Vec<nalgebra::Complex<f64>> {
        let mut y = vec![nalgebra::Complex::new(0.0, 0.0); x.len()];
        for b in &self.spin {
            let w = skew(&b.omega);
            for i in 0..3 {
                for j in 0..3 {
                    y[b.dof + i] += x[b.dof + j] * w[(i, j)];
                }
            }
        }
        y
    }
    /// `N^T A N` (or `A` itself when nothing is constrained).
    pub fn project(&self, a: &Mat<f64>) -> Mat<f64> {
        if self.rank == 0 {
            return a.clone();
        }
        let an = a * &self.null_space;
        self.null_space.transpose() * an
    }
    /// Map reduced coordinates to DOFs, `dq = N y`.
    pub fn expand(&self, y: &[nalgebra::Complex<f64>]) -> Vec<nalgebra::Complex<f64>> {
        let n = self.n_dof();
        if self.rank == 0 {
            return y.to_vec();
        }
        // `N y` as one real product on the (re, im) columns
        let yr = Mat::from_fn(y.len(), 2, |i, c| if c == 0 { y[i].re } else { y[i].im });
        let x = &self.null_space * &yr;
        debug_assert_eq!(x.nrows(), n);
        (0..n)
            .map(|i| nalgebra::Complex::new(x[(i, 0)], x[(i, 1)]))
            .collect()
    }
    /// Names of the DOFs (e.g. `"body pinion dof rx"`), from [`Model::describe_unknown`].
    pub fn dof_names(&self) -> &[String] {
        &self.dof_names
    }
    /// Names of the constraint equations (e.g. `"revolute_joint j1 equation 3"`).
    pub fn constraint_names(&self) -> &[String] {
        &self.constraint_names
    }
    /// The nodes (bodies) with their DOF ranges and reference spin.
    pub fn nodes(&self) -> &[NodeSummary] {
        &self.nodes
    }
    /// The elements with non-zero mass, damping or stiffness blocks, and those blocks.
    pub fn elements(&self) -> &[ElementBlocks] {
        &self.elements
    }
    /// Sparsity pattern of the model's iteration matrix (DOFs then multipliers).
    pub fn pattern(&self) -> &SparsePattern {
        &self.pattern
    }
    /// Values of a DOF-space matrix (e.g. [`Self::mass`], [`Self::effective_stiffness`]) at
    /// the positions of [`Self::pattern`] (zero in the multiplier rows and columns): the
    /// sparse form. Every element contribution lies inside the pattern by construction.
    pub fn sparse_values(&self, a: &Mat<f64>) -> Vec<f64> {
        let p = &self.pattern;
        let n = self.n_dof();
        let mut v = vec![0.0; p.nnz()];
        for c in 0..n.min(a.ncols()) {
            let range = p.col_ptr()[c]..p.col_ptr()[c + 1];
            for (vk, &r) in v[range.clone()].iter_mut().zip(&p.row_indices()[range]) {
                if r < n && r < a.nrows() {
                    *vk = a[(r, c)];
                }
            }
        }
        v
    }
    /// The constraint Jacobian in the pattern: `B` in the multiplier rows, `B^T` in the
    /// multiplier columns.
    pub fn sparse_constraint_values(&self) -> Vec<f64> {
        let p = &self.pattern;
        let n = self.n_dof();
        let b = &self.constraint;
        let mut v = vec![0.0; p.nnz()];
        for c in 0..p.n() {
            let range = p.col_ptr()[c]..p.col_ptr()[c + 1];
            for (vk, &r) in v[range.clone()].iter_mut().zip(&p.row_indices()[range]) {
                *vk = match (r < n, c < n) {
                    (false, true) => b[(r - n, c)],
                    (true, false) => b[(c - n, r)],
                    _ => 0.0,
                };
            }
        }
        v
    }
    /// The reference state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The parameters it was linearised with.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// Largest generalized force at the reference (N or N m): zero at an equilibrium
    /// (a static or steady state); a linearisation about a non-equilibrium state is a
    /// tangent, not a small-motion model.
    pub fn residual_force(&self) -> f64 {
        self.residual_force
    }
    /// Largest constraint residual at the reference (m or rad).
    pub fn residual_constraint(&self) -> f64 {
        self.residual_constraint
    }
    /// Global DOF of `dof` (0..6 for rigid nodes) of the node named `node`.
    pub fn dof_index(&self, node: &str, dof: usize) -> Result<usize, LinearError> {
        let n = self
            .nodes
            .iter()
            .find(|n| n.name == node)
            .ok_or_else(|| LinearError::Unknown {
                kind: "body or node",
                name: node.to_string(),
                hint: String::new(),
            })?;
        if dof >= n.n_dof {
            return Err(LinearError::InvalidInput(format!(
                "node '{node}' has {} DOFs, asked for DOF {dof}",
                n.n_dof
            )));
        }
        Ok(n.first_dof + dof)
    }
    /// Node owning global DOF `i`.
    pub fn node_of_dof(&self, i: usize) -> Option<&NodeSummary> {
        self.nodes
            .iter()
            .find(|n| i >= n.first_dof && i < n.first_dof + n.n_dof)
    }
    /// Whether the effective damping (damping, gyroscopic and kinematic terms) vanishes,
    /// i.e. whether the undamped symmetric eigenproblem is the whole story.
    pub fn is_undamped(&self) -> bool {
        let c = self.reduced_damping.norm_max();
        let scale = (self.reduced_stiffness.norm_max() * self.reduced_mass.norm_max()).sqrt();
        // NaN entries count as damped (the damped solver then reports them)
        c <= 1e-14 * scale
    }
}

fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    crate::math::rotation::skew(a)
}

/// Orthonormal basis of the null space of `b` (rows normalised, column-pivoted QR of `b^T`)
/// and the rank of `b`.
pub(super) fn null_space(b: &Mat<f64>, tol: f64) -> (Mat<f64>, usize) {
    let (m, n) = (b.nrows(), b.ncols());
    let norms: Vec<f64> = (0..m)
        .map(|i| (0..n).map(|j| b[(i, j)] * b[(i, j)]).sum::<f64>().sqrt())
        .collect();
    let rows: Vec<usize> = (0..m).filter(|&i| norms[i] > 0.0).collect();
    if rows.is_empty() {
        return (Mat::identity(n, n), 0);
    }
    let bt = Mat::from_fn(n, rows.len(), |j, c| b[(rows[c], j)] / norms[rows[c]]);
    let qr = bt.col_piv_qr();
    let r = qr.R();
    let k = rows.len().min(n);
    let r0 = r[(0, 0)].abs();
    let rank = (0..k).filter(|&i| r[(i, i)].abs() > tol * r0).count();
    let q = qr.compute_Q();
    (q.subcols(rank, n - rank).to_owned(), rank)
}
