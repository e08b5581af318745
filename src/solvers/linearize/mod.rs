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

mod elements;
mod linear_model;

use crate::error::SolveError;
use crate::math::sparse::SparsePattern;
use crate::model::nodes::NodeKind;
use crate::model::{Model, Params, Role, State};
use crate::solvers::steady::{SteadyOptions, SteadyReport};
use faer::Mat;
use nalgebra::Vector3;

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
    let elements::Dense {
        mass,
        damping,
        stiffness,
        constraint,
        elements,
        forces,
        residuals,
    } = elements::assemble(model, params, state)?;
    let (spin, nodes) = spin_blocks(model, state);
    let (null_space, rank) = linear_model::null_space(&constraint, opts.rank_tolerance);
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

/// The kinematic coupling blocks of the spinning rigid nodes and the summary of every node,
/// from the velocities of `state`.
fn spin_blocks(model: &Model, state: &State) -> (Vec<SpinBlock>, Vec<NodeSummary>) {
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
    (spin, nodes)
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
