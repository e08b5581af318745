//! Linearisation of the equations of motion about a state (by default the direct steady
//! state), with the constraints eliminated by a null-space basis.
//!
//! # Equations
//! The engine's dynamics are `F(q, v, vdot, lambda, t) = 0` with `F` the generalized forces
//! (d'Alembert forces included, reactions `-B^T lambda`) and `Phi(q, t) = 0` the constraints.
//! The element Jacobians (sign convention of [`crate::elements`]) give
//! `M = -dF/dvdot`, `C = -dF/dv` (damping and gyroscopic), `K = -dF/dq` (elastic, geometric
//! and centrifugal terms, geometric stiffness of the constraint forces included) and
//! `B = dPhi/dq`, so a small motion about the reference obeys
//! `M dv' + C dv + K dq + B^T dlambda = f`, `B dq = 0`.
//!
//! # Kinematics of the perturbation
//! A rigid node's velocity is (linear velocity, *spatial* angular velocity) and a
//! configuration perturbation is a left (spatial) increment `R -> exp(dtheta^) R`. About a
//! reference turning at `w_ref`, `R_p = exp(dtheta^) R` has the spatial angular velocity
//! `w_p = w_ref + dtheta' + dtheta x w_ref` to first order, so
//! `dv = dq' - W dq`, `W = blockdiag(0, w_ref^)` per rigid node (zero for linear nodes)
//! (Bruls, Cardona & Arnold, Mech. Mach. Theory 48 (2012), left-invariant form of the
//! tangent map; the steady solver uses the same `dw/dtheta = -w^`).
//!
//! # Constraint elimination
//! With `B` stationary along the reference (the engine writes joint rows that do not change
//! with the spin angle), `B dq(t) = 0` for all `t` gives `dq = N y` with `N` an orthonormal
//! basis of the null space of `B` (column-pivoted QR of `B^T`, rows of `B` normalised first).
//! Then `dv = N y' - W N y` (which is the linearised velocity constraint
//! `B dv = -B W dq`, not `B dv = 0`, whenever `B W N != 0`), and projecting the dynamics
//! with `N^T` (virtual displacements `N dy`, which annihilate the reactions) gives
//!
//! `M_r y'' + C_r y' + K_r y = N^T f`, with
//! `M_r = N^T M N`, `C_r = N^T (C - M W) N`, `K_r = N^T (K - C W) N`.
//!
//! For a disk spinning at `Omega` about x (`J_s = diag(Jp, Jt, Jt)`), `C - M W` is exactly
//! the gyroscopic matrix `Jp Omega [[0, 1], [-1, 0]]` on (theta_y, theta_z) (Nelson &
//! McVaugh, J. Eng. Ind. 98 (1976)) and the centrifugal terms of `K` cancel against `-C W`.
//!
//! The coefficient matrices are frozen at the reference: for a body that is not
//! axisymmetric about its spin axis the true linear system is periodic in time.
//!
//! # Example: the gear pair at its steady state
//! ```
//! use driveline::reference::GearPair;
//! use driveline::solvers::linearize::{LinearizeOptions};
//! use driveline::solvers::steady::SteadyOptions;
//! use driveline::model::State;
//!
//! let model = GearPair::benchmark().builder().compile().unwrap();
//! let mut guess = State::initial(&model);
//! // the speed pattern (ratio 4) the steady solver scales
//! guess.set_angular_velocity(&model, "pinion", [200.0, 0.0, 0.0]).unwrap();
//! guess.set_angular_velocity(&model, "gear", [-50.0, 0.0, 0.0]).unwrap();
//! let (lin, report) =
//!     LinearizeOptions::default().at_steady_state(&model, &model.params(), &guess, &SteadyOptions::default())
//!         .unwrap();
//! assert!(report.speed_scale > 0.0);
//! assert_eq!(lin.n_dof(), 12);
//! assert_eq!(lin.n_reduced(), 12); // bushings only: nothing to eliminate
//! assert_eq!(lin.dof_names()[3], "body pinion dof rx");
//! ```

use crate::error::SolveError;
use crate::math::sparse::SparsePattern;
use crate::model::nodes::NodeKind;
use crate::model::{Coefficients, ElementId, ElementOutput, Model, Params, Role, State};
use crate::solvers::steady::{SteadyOptions, SteadyReport};
use faer::Mat;
use nalgebra::{Matrix3, Vector3};

/// Errors of the linear analyses (linearisation, modes, Campbell, frequency response).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LinearError {
    /// The steady state to linearise about was not found.
    #[error("steady state for the linearisation: {0}")]
    Steady(#[from] SolveError),
    /// The state was not made for this model.
    #[error("the state does not belong to the model: {0}")]
    StateMismatch(String),
    /// An element produced a non-finite force or Jacobian entry at the reference state.
    #[error(
        "{kind} '{element}' has a non-finite force or Jacobian entry at the linearisation state"
    )]
    NotFinite {
        /// Element name.
        element: String,
        /// Element kind.
        kind: &'static str,
    },
    /// After constraint elimination some direction carries no inertia.
    #[error(
        "the reduced mass matrix is not positive definite: the direction mostly along '{dof}' has no inertia after constraint elimination (give it mass, or constrain it)"
    )]
    MassNotPositiveDefinite {
        /// The DOF with the largest component in the massless direction.
        dof: String,
    },
    /// The dense eigenvalue solver failed.
    #[error("eigenvalue solver failed: {0}")]
    Eigen(String),
    /// A name given by the user does not exist in the model.
    #[error("unknown {kind} '{name}'{hint}")]
    Unknown {
        /// What was looked up ("body", "marker", "element", "quantity", ...).
        kind: &'static str,
        /// The name.
        name: String,
        /// Extra information, e.g. the available names.
        hint: String,
    },
    /// Invalid options or inputs.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// The dynamic stiffness is singular (an undamped resonance or an unrestrained motion).
    #[error(
        "the dynamic stiffness is singular at {frequency_hz} Hz (near {unknown}); hint: an undamped resonance or rigid-body mode sits at this frequency"
    )]
    Singular {
        /// Frequency (Hz).
        frequency_hz: f64,
        /// The unknown where elimination failed.
        unknown: String,
    },
}

/// Options of the linearisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearizeOptions {
    /// Rank tolerance of the (row-normalised) constraint Jacobian, relative to its largest
    /// pivot: redundant constraint rows below it are dropped.
    pub rank_tolerance: f64,
}

impl Default for LinearizeOptions {
    fn default() -> Self {
        // Rows are normalised, so exactly redundant rows give pivots ~1e-15; real rows of
        // a drivetrain (levers 0.01..100 m) stay above 1e-4.
        Self {
            rank_tolerance: 1e-10,
        }
    }
}

/// One rigid node's kinematic coupling block `W = w_ref^` on its rotational DOFs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpinBlock {
    /// First rotational DOF (the node's `dof_offset + 3`).
    pub dof: usize,
    /// Reference angular velocity (rad/s, global).
    pub omega: Vector3<f64>,
}

/// A node as the linear analyses report it.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeSummary {
    /// Name (a body's node has the body's name).
    pub name: String,
    /// First DOF.
    pub first_dof: usize,
    /// Number of DOFs.
    pub n_dof: usize,
    /// Whether it is a rigid node (x, y, z, rx, ry, rz).
    pub rigid: bool,
    /// Reference angular velocity (zero for linear nodes), rad/s.
    pub omega: Vector3<f64>,
}

/// One element's own local blocks at the reference (DOF part only).
#[derive(Clone, Debug, PartialEq)]
pub struct ElementBlocks {
    /// Element name.
    pub name: String,
    /// Element kind, e.g. `"bushing"`.
    pub kind: &'static str,
    /// What it is in the train.
    pub role: Role,
    /// Global DOF of each local DOF.
    pub dofs: Vec<usize>,
    /// Local mass block `-dF/dvdot`, column-major `dofs.len()^2`.
    pub mass: Vec<f64>,
    /// Local damping block `-dF/dv`.
    pub damping: Vec<f64>,
    /// Local stiffness block `-dF/dq`.
    pub stiffness: Vec<f64>,
}

impl ElementBlocks {
    /// `Re(x_e^H A_e x_e)` of local block `a` for a global complex vector `x`.
    pub(crate) fn quadratic(&self, a: &[f64], x: &[nalgebra::Complex<f64>]) -> f64 {
        let n = self.dofs.len();
        let mut s = 0.0;
        for j in 0..n {
            let xj = x[self.dofs[j]];
            for i in 0..n {
                let v = a[i + j * n];
                if v != 0.0 {
                    s += v * (x[self.dofs[i]].conj() * xj).re;
                }
            }
        }
        s
    }
}

/// The linearised model: full matrices in the DOF space, the constraint Jacobian, the
/// kinematic coupling, the null-space basis and the reduced (effective) matrices, with the
/// names of every DOF and constraint equation for reports.
#[derive(Clone, Debug)]
pub struct LinearModel {
    mass: Mat<f64>,
    damping: Mat<f64>,
    stiffness: Mat<f64>,
    constraint: Mat<f64>,
    spin: Vec<SpinBlock>,
    null_space: Mat<f64>,
    rank: usize,
    reduced_mass: Mat<f64>,
    reduced_damping: Mat<f64>,
    reduced_stiffness: Mat<f64>,
    dof_names: Vec<String>,
    constraint_names: Vec<String>,
    nodes: Vec<NodeSummary>,
    elements: Vec<ElementBlocks>,
    pattern: SparsePattern,
    state: State,
    params: Params,
    residual_force: f64,
    residual_constraint: f64,
}

impl LinearizeOptions {
    /// Linearise `model` with `params` about `state` (any state: equilibrium or not; its
    /// velocities define the spin of every node, its multipliers the constraint forces).
    pub fn linearize(
        &self,
        model: &Model,
        params: &Params,
        state: &State,
    ) -> Result<LinearModel, LinearError> {
        linearize(model, params, state, self)
    }

    /// Solve the direct steady state from `guess` (the nominal speed pattern, see
    /// [`SteadyOptions::solve`]) and linearise about it: the default linearisation point.
    pub fn at_steady_state(
        &self,
        model: &Model,
        params: &Params,
        guess: &State,
        steady: &SteadyOptions,
    ) -> Result<(LinearModel, SteadyReport), LinearError> {
        check_state(model, guess)?;
        let mut s = guess.clone();
        let report = steady.solve(model, params, &mut s)?;
        Ok((linearize(model, params, &s, self)?, report))
    }
}

pub(crate) fn linearize(
    model: &Model,
    params: &Params,
    state: &State,
    opts: &LinearizeOptions,
) -> Result<LinearModel, LinearError> {
    check_state(model, state)?;
    if !(opts.rank_tolerance > 0.0 && opts.rank_tolerance < 1.0) {
        return Err(LinearError::InvalidInput(format!(
            "rank tolerance must be in (0, 1), got {}",
            opts.rank_tolerance
        )));
    }
    let n = model.n_dof();
    let nm = model.n_multipliers();
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut damping = Mat::<f64>::zeros(n, n);
    let mut stiffness = Mat::<f64>::zeros(n, n);
    let mut constraint = Mat::<f64>::zeros(nm, n);
    let mut elements = Vec::new();
    let ml = model.max_local();
    let mut force = vec![0.0; ml];
    let mut phi = vec![0.0; ml];
    let mut jac = vec![0.0; ml * ml];
    let mut forces = vec![0.0; n];
    let mut residuals = vec![0.0; nm];
    let unit = |m: f64, d: f64, k: f64, c: f64| Coefficients {
        mass: m,
        damping: d,
        stiffness: k,
        multiplier: 0.0,
        constraint: c,
    };
    let passes = [
        unit(1.0, 0.0, 0.0, 0.0),
        unit(0.0, 1.0, 0.0, 0.0),
        unit(0.0, 0.0, 1.0, 0.0),
        unit(0.0, 0.0, 0.0, 1.0),
    ];
    for (i, e) in params.elements().iter().enumerate() {
        let id = ElementId(i);
        let l = model.layout(id);
        let (nd, nl) = (l.n_dof, l.n_local());
        if nl == 0 {
            continue;
        }
        let ctx = model.context(id, state);
        let mut blocks = ElementBlocks {
            name: e.name().to_string(),
            kind: e.kind(),
            role: e.role(),
            dofs: l.global[..nd].to_vec(),
            mass: vec![0.0; nd * nd],
            damping: vec![0.0; nd * nd],
            stiffness: vec![0.0; nd * nd],
        };
        for (p, coeffs) in passes.iter().enumerate() {
            force[..nd].fill(0.0);
            phi[..l.n_mult].fill(0.0);
            jac[..nl * nl].fill(0.0);
            let mut out = ElementOutput {
                force: &mut force[..nd],
                phi: &mut phi[..l.n_mult],
                jacobian: Some(&mut jac[..nl * nl]),
                coeffs: *coeffs,
                n: nl,
            };
            e.evaluate(&ctx, &mut out);
            let finite = force[..nd].iter().all(|v| v.is_finite())
                && phi[..l.n_mult].iter().all(|v| v.is_finite())
                && jac[..nl * nl].iter().all(|v| v.is_finite());
            if !finite {
                return Err(LinearError::NotFinite {
                    element: e.name().to_string(),
                    kind: e.kind(),
                });
            }
            if p == 0 {
                for a in 0..nd {
                    forces[l.global[a]] += force[a];
                }
                for m in 0..l.n_mult {
                    residuals[l.global[nd + m] - n] += phi[m];
                }
            }
            if p < 3 {
                let (dense, local) = match p {
                    0 => (&mut mass, &mut blocks.mass),
                    1 => (&mut damping, &mut blocks.damping),
                    _ => (&mut stiffness, &mut blocks.stiffness),
                };
                for b in 0..nd {
                    for a in 0..nd {
                        let v = jac[a + b * nl];
                        local[a + b * nd] = v;
                        dense[(l.global[a], l.global[b])] += v;
                    }
                }
            } else {
                for m in 0..l.n_mult {
                    let r = l.global[nd + m] - n;
                    for b in 0..nd {
                        constraint[(r, l.global[b])] += jac[(nd + m) + b * nl];
                    }
                }
            }
        }
        let any = |v: &[f64]| v.iter().any(|x| *x != 0.0);
        if any(&blocks.mass) || any(&blocks.damping) || any(&blocks.stiffness) {
            elements.push(blocks);
        }
    }
    let mut spin = Vec::new();
    let mut nodes = Vec::new();
    for node in model.nodes() {
        let o = node.dof_offset;
        let omega = match node.kind {
            NodeKind::Rigid => Vector3::new(state.v[o + 3], state.v[o + 4], state.v[o + 5]),
            NodeKind::Linear { .. } => Vector3::zeros(),
        };
        if node.is_rigid() && omega.norm() > 0.0 {
            spin.push(SpinBlock { dof: o + 3, omega });
        }
        nodes.push(NodeSummary {
            name: node.name.clone(),
            first_dof: o,
            n_dof: node.n_dof,
            rigid: node.is_rigid(),
            omega,
        });
    }
    let (null_space, rank) = null_space(&constraint, opts.rank_tolerance);
    let mut lin = LinearModel {
        mass,
        damping,
        stiffness,
        constraint,
        spin,
        null_space,
        rank,
        reduced_mass: Mat::zeros(0, 0),
        reduced_damping: Mat::zeros(0, 0),
        reduced_stiffness: Mat::zeros(0, 0),
        dof_names: (0..n).map(|i| model.describe_unknown(i)).collect(),
        constraint_names: (0..nm).map(|i| model.describe_unknown(n + i)).collect(),
        nodes,
        elements,
        pattern: model.pattern().clone(),
        state: state.clone(),
        params: params.clone(),
        residual_force: forces.iter().fold(0.0, |a: f64, f| a.max(f.abs())),
        residual_constraint: residuals.iter().fold(0.0, |a: f64, f| a.max(f.abs())),
    };
    let ce = lin.effective_damping();
    let ke = lin.effective_stiffness();
    lin.reduced_mass = lin.project(&lin.mass);
    lin.reduced_damping = lin.project(&ce);
    lin.reduced_stiffness = lin.project(&ke);
    Ok(lin)
}

pub(crate) fn check_state(model: &Model, state: &State) -> Result<(), LinearError> {
    let n_rigid = model.nodes().iter().filter(|n| n.is_rigid()).count();
    if state.v.len() != model.n_dof()
        || state.vdot.len() != model.n_dof()
        || state.lambda.len() != model.n_multipliers()
        || state.memory.len() != model.memory_len()
        || state.rigid.len() != n_rigid
    {
        return Err(LinearError::StateMismatch(format!(
            "model has {} DOFs, {} multipliers, {} rigid nodes; state has {} velocities, {} multipliers, {} rigid poses",
            model.n_dof(),
            model.n_multipliers(),
            n_rigid,
            state.v.len(),
            state.lambda.len(),
            state.rigid.len()
        )));
    }
    if state.v.iter().chain(&state.vdot).any(|v| !v.is_finite()) {
        return Err(LinearError::StateMismatch(
            "the state has non-finite velocities or accelerations".into(),
        ));
    }
    Ok(())
}

/// Orthonormal basis of the null space of `b` (rows normalised, column-pivoted QR of `b^T`)
/// and the rank of `b`.
fn null_space(b: &Mat<f64>, tol: f64) -> (Mat<f64>, usize) {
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
