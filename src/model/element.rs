//! Elements: everything that carries equations. Bodies (inertia and gravity), bushings,
//! springs, gear meshes, beams, constraints and loads all implement one object-safe trait,
//! [`Element`]; users add their own mechanisms the same way.
//!
//! Two ways to write an element:
//! - implement [`Element`] directly: write the local generalized forces and the local
//!   Jacobian yourself (used for bodies and linear superelements);
//! - implement [`Connector`](connector::Connector): write the forces (and constraint
//!   residuals) once, generically over [`Real`](crate::math::Real), and get the exact
//!   Jacobian from dual numbers ([`connector::AutoDiff`]).
//!
//! # Sign conventions
//! Local generalized forces are the forces *acting on* the element's nodes, d'Alembert
//! inertia forces included, so the dynamics equations are `sum of forces = 0`. A rigid
//! node's generalized force is (force, moment about its reference point), global axes. The
//! local Jacobian is `-(c_m dF/dvdot + c_d dF/dv + c_k dF/dq)` on the DOF block, `c_l B^T`
//! on the (DOF, multiplier) block and `c_c B` on the (multiplier, DOF) block, where
//! `B = dPhi/dq` and perturbations of a rigid node's pose are `(dx, dtheta)` with
//! `R -> exp(dtheta^) R` (spatial, left).

use crate::model::params::{ParamInfo, Rule};
use crate::model::{ElementLayout, Model, NodeId, State};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// What an element attaches to, by name; resolved once when the model compiles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Connectivity {
    /// Markers, in the order the element refers to them.
    pub markers: Vec<String>,
    /// Ranges of coordinates of linear nodes (by node name): `(node, first, count)`.
    pub linear: Vec<(String, usize, usize)>,
}

impl Connectivity {
    /// Connectivity through markers only.
    pub fn markers<S: AsRef<str>>(names: &[S]) -> Self {
        Self {
            markers: names.iter().map(|s| s.as_ref().to_string()).collect(),
            linear: Vec::new(),
        }
    }
}

/// Weights of the blocks of the local Jacobian an element must write.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// Weight of `-dF/dvdot` (mass).
    pub mass: f64,
    /// Weight of `-dF/dv` (damping and gyroscopic).
    pub damping: f64,
    /// Weight of `-dF/dq` (stiffness, including geometric terms of constraint forces).
    pub stiffness: f64,
    /// Weight of the `B^T` block (derivative of `-F` with respect to the multipliers).
    pub multiplier: f64,
    /// Weight of the `B` block in the constraint rows.
    pub constraint: f64,
}

impl Coefficients {
    /// Stiffness only (statics).
    pub const STATIC: Self = Self {
        mass: 0.0,
        damping: 0.0,
        stiffness: 1.0,
        multiplier: 1.0,
        constraint: 1.0,
    };
}

/// Where an element writes its contribution. Slices are local: the element's DOFs (its
/// DOF groups in order) followed by its multipliers.
#[derive(Debug)]
pub struct ElementOutput<'a> {
    /// Generalized forces on the element's DOFs (length `n_dof`).
    pub force: &'a mut [f64],
    /// Constraint residuals (length `n_mult`).
    pub phi: &'a mut [f64],
    /// Local Jacobian, column-major, `(n_dof + n_mult)^2`, when requested.
    pub jacobian: Option<&'a mut [f64]>,
    /// Block weights for the Jacobian.
    pub coeffs: Coefficients,
    /// Local size `n_dof + n_mult`.
    pub n: usize,
}

impl ElementOutput<'_> {
    /// Add `value` to local Jacobian entry (row, col), if a Jacobian is requested.
    #[inline]
    pub fn add_jacobian(&mut self, row: usize, col: usize, value: f64) {
        if let Some(j) = self.jacobian.as_deref_mut() {
            j[row + col * self.n] += value;
        }
    }
}

/// A marker's frame and motion, as an element sees it.
#[derive(Clone, Copy, Debug)]
pub struct MarkerState {
    /// Origin, global.
    pub position: Vector3<f64>,
    /// Orientation, marker axes to global.
    pub orientation: UnitQuaternion<f64>,
    /// Rotation matrix of `orientation`.
    pub rotation: Matrix3<f64>,
    /// Velocity of the origin, global.
    pub velocity: Vector3<f64>,
    /// Angular velocity, global.
    pub angular_velocity: Vector3<f64>,
    /// Origin minus the node's reference point (zero for ground markers), global.
    pub lever: Vector3<f64>,
    /// Local DOF group of the node the marker is on (`None` on ground).
    pub group: Option<usize>,
}

/// A rigid node's configuration and motion, as an element sees it.
#[derive(Clone, Copy, Debug)]
pub struct RigidNodeState {
    /// Reference point (centre of mass), global.
    pub position: Vector3<f64>,
    /// Orientation, body axes to global.
    pub orientation: UnitQuaternion<f64>,
    /// Linear velocity, global.
    pub velocity: Vector3<f64>,
    /// Angular velocity, global.
    pub angular_velocity: Vector3<f64>,
    /// Linear acceleration, global.
    pub acceleration: Vector3<f64>,
    /// Angular acceleration, global.
    pub angular_acceleration: Vector3<f64>,
}

/// Read access to the state seen through one element's connectivity.
pub struct ElementContext<'a> {
    /// Time (s).
    pub t: f64,
    model: &'a Model,
    layout: &'a ElementLayout,
    state: &'a State,
}

impl<'a> ElementContext<'a> {
    /// Context of the element with `layout` in `model` at `state`.
    pub fn new(model: &'a Model, layout: &'a ElementLayout, state: &'a State) -> Self {
        Self {
            t: state.t,
            model,
            layout,
            state,
        }
    }

    /// The compiled model.
    pub fn model(&self) -> &Model {
        self.model
    }

    /// The element's layout (resolved markers, DOF groups, offsets).
    pub fn layout(&self) -> &ElementLayout {
        self.layout
    }

    /// The full state.
    pub fn state(&self) -> &State {
        self.state
    }

    /// Gravity vector of the model (m/s^2).
    pub fn gravity(&self) -> Vector3<f64> {
        self.model.gravity()
    }

    /// The `k`-th marker of the element.
    pub fn marker(&self, k: usize) -> MarkerState {
        let m = &self.model.markers()[self.layout.markers[k].0];
        let group = self.layout.marker_group[k];
        match m.node {
            None => {
                let q = m.local.rotation;
                MarkerState {
                    position: m.local.translation.vector,
                    orientation: q,
                    rotation: q.to_rotation_matrix().into_inner(),
                    velocity: Vector3::zeros(),
                    angular_velocity: Vector3::zeros(),
                    lever: Vector3::zeros(),
                    group,
                }
            }
            Some(node) => {
                let r = self.rigid_node_by_id(node);
                let lever = r.orientation * m.local.translation.vector;
                let q = r.orientation * m.local.rotation;
                MarkerState {
                    position: r.position + lever,
                    orientation: q,
                    rotation: q.to_rotation_matrix().into_inner(),
                    velocity: r.velocity + r.angular_velocity.cross(&lever),
                    angular_velocity: r.angular_velocity,
                    lever,
                    group,
                }
            }
        }
    }

    /// Position, orientation, velocity and angular velocity of the rigid node of local
    /// DOF group `g` (no accelerations: the cheap accessor for force elements).
    #[inline]
    pub fn rigid_pose_velocity(
        &self,
        g: usize,
    ) -> (
        Vector3<f64>,
        UnitQuaternion<f64>,
        Vector3<f64>,
        Vector3<f64>,
    ) {
        let n = &self.model.nodes()[self.layout.groups[g].node.0];
        let p = &self.state.rigid[n.config_offset];
        let o = n.dof_offset;
        let v = &self.state.v[o..o + 6];
        (
            p.position,
            p.orientation,
            Vector3::new(v[0], v[1], v[2]),
            Vector3::new(v[3], v[4], v[5]),
        )
    }

    /// The rigid node of local DOF group `g`.
    pub fn rigid(&self, g: usize) -> RigidNodeState {
        self.rigid_node_by_id(self.layout.groups[g].node)
    }

    fn rigid_node_by_id(&self, id: NodeId) -> RigidNodeState {
        let n = &self.model.nodes()[id.0];
        let p = &self.state.rigid[n.config_offset];
        let o = n.dof_offset;
        let v = &self.state.v;
        let a = &self.state.vdot;
        RigidNodeState {
            position: p.position,
            orientation: p.orientation,
            velocity: Vector3::new(v[o], v[o + 1], v[o + 2]),
            angular_velocity: Vector3::new(v[o + 3], v[o + 4], v[o + 5]),
            acceleration: Vector3::new(a[o], a[o + 1], a[o + 2]),
            angular_acceleration: Vector3::new(a[o + 3], a[o + 4], a[o + 5]),
        }
    }

    /// Coordinates, velocities and accelerations of linear DOF group `g`.
    pub fn linear(&self, g: usize) -> (&[f64], &[f64], &[f64]) {
        let grp = &self.layout.groups[g];
        let n = &self.model.nodes()[grp.node.0];
        let c = n.config_offset + grp.first;
        let d = n.dof_offset + grp.first;
        (
            &self.state.linear[c..c + grp.count],
            &self.state.v[d..d + grp.count],
            &self.state.vdot[d..d + grp.count],
        )
    }

    /// The element's multipliers.
    pub fn lambda(&self) -> &[f64] {
        let o = self.layout.mult_offset;
        &self.state.lambda[o..o + self.layout.n_mult]
    }

    /// The element's memory (values at the last accepted step).
    pub fn memory(&self) -> &[f64] {
        let o = self.layout.mem_offset;
        &self.state.memory[o..o + self.layout.mem_len]
    }
}

/// A named scalar an element reports (SI units in the name's suffix, e.g. `force_y_n`).
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    /// Quantity name, e.g. `"transmission_error_rad"`.
    pub name: String,
    /// Value (SI).
    pub value: f64,
}

impl Output {
    /// A named value.
    pub fn new(name: impl Into<String>, value: f64) -> Self {
        Self {
            name: name.into(),
            value,
        }
    }
}

/// What an element is in a train. Reports and analyses select elements by role, never by
/// name or kind label.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Role {
    /// Inertia and gravity of a rigid body.
    Body,
    /// A bearing carrying a rotating body (linear, Hertzian, or a shaft-line support).
    Bearing,
    /// A mount between ground and a suspended body (isolator, chock, hard mount).
    Mount,
    /// A shaft coupling or coupling joint.
    Coupling,
    /// A gear mesh.
    Mesh,
    /// A shaft: quill shaft, torsional spring between bodies.
    Shaft,
    /// A flexible body (superelement).
    Flexible,
    /// An ideal joint (fixed, revolute) or a flexible body's interface joint.
    Joint,
    /// A prescribed motion.
    Prescribed,
    /// A load: constant, speed-dependent or user-defined.
    Load,
    /// Anything else (a user's element that does not say).
    Other,
}

/// Why an element's parameters, or the initial configuration it finds, are invalid: what
/// [`Element::validate`] and [`Element::check_initial`] return (the model adds the element's
/// name and kind, [`CompileError::InvalidElement`](crate::error::CompileError)).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ElementError {
    /// A parameter breaks its [`Rule`] (see [`ParamInfo::check`]).
    OutOfRange {
        /// The parameter (its scenario attribute name).
        parameter: String,
        /// The value given.
        value: f64,
        /// What it must satisfy.
        requirement: Rule,
        /// Its SI unit ("" if dimensionless).
        unit: &'static str,
    },
    /// Parameters that do not fit together (e.g. a ring gear smaller than its pinion).
    Inconsistent {
        /// What is wrong.
        what: String,
    },
    /// A matrix or vector with a non-finite entry.
    NotFinite {
        /// Which (e.g. "stiffness").
        what: &'static str,
    },
    /// A negative diagonal entry of a stiffness or damping matrix.
    NegativeEntry {
        /// "stiffness" or "damping".
        matrix: &'static str,
        /// Direction (0..6, `[x, y, z, rx, ry, rz]`).
        direction: usize,
        /// The entry.
        value: f64,
    },
    /// A matrix that must be symmetric is not.
    NotSymmetric {
        /// "stiffness" or "damping".
        matrix: &'static str,
    },
    /// A matrix or vector of the wrong size or with non-finite entries.
    BadShape {
        /// What (e.g. "mass matrix").
        what: &'static str,
        /// What it must be (e.g. "3x3 matrix").
        expected: String,
    },
    /// A connector uses more of something than the automatic differentiation supports.
    TooMany {
        /// What (e.g. "markers").
        what: &'static str,
        /// The limit.
        limit: usize,
    },
    /// A computation from the parameters has no solution (a singular system).
    Singular {
        /// What (e.g. "plate conditions").
        what: &'static str,
    },
    /// The initial configuration does not fit the element (axes not aligned, a distance
    /// that does not match, ...).
    Geometry {
        /// What is wrong.
        what: String,
    },
}

impl std::fmt::Display for ElementError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ElementError::OutOfRange {
                parameter,
                value,
                requirement,
                unit,
            } => {
                write!(
                    f,
                    "{parameter} must be {}, got {value}",
                    requirement.requirement(unit)
                )?;
                if unit.is_empty() {
                    Ok(())
                } else {
                    write!(f, " {unit}")
                }
            }
            ElementError::Inconsistent { what } | ElementError::Geometry { what } => {
                f.write_str(what)
            }
            ElementError::NotFinite { what } => write!(f, "{what} has a non-finite entry"),
            ElementError::NegativeEntry {
                matrix,
                direction,
                value,
            } => write!(f, "negative {matrix} in direction {direction}: {value}"),
            ElementError::NotSymmetric { matrix } => write!(f, "{matrix} matrix is not symmetric"),
            ElementError::BadShape { what, expected } => {
                write!(f, "{what} is not a finite {expected}")
            }
            ElementError::TooMany { what, limit } => {
                write!(f, "a connector may use at most {limit} {what}")
            }
            ElementError::Singular { what } => write!(f, "singular {what}"),
        }
    }
}

impl std::error::Error for ElementError {}

impl ElementError {
    /// An [`ElementError::Inconsistent`].
    pub fn inconsistent(what: impl Into<String>) -> Self {
        ElementError::Inconsistent { what: what.into() }
    }
    /// An [`ElementError::Geometry`].
    pub fn geometry(what: impl Into<String>) -> Self {
        ElementError::Geometry { what: what.into() }
    }
}

/// The one extension point: anything that carries equations.
pub trait Element: Send + Sync + std::fmt::Debug {
    /// The element's name (unique in the model).
    fn name(&self) -> &str;

    /// A short kind label for reports and errors, e.g. `"bushing"`.
    fn kind(&self) -> &'static str;

    /// What it is in the train.
    fn role(&self) -> Role {
        Role::Other
    }

    /// The numeric parameters it exposes to the parameter path
    /// ([`Params`](crate::model::Params)), named as the scenario's attributes.
    fn params(&self) -> &[ParamInfo] {
        &[]
    }

    /// The value of parameter `index` (an index into [`Element::params`]).
    fn param(&self, _index: usize) -> f64 {
        f64::NAN
    }

    /// A copy with parameter `index` set to `value` (already checked against the
    /// parameter's rule; the copy is validated next), or `None` if it cannot be set.
    fn with_param(&self, _index: usize, _value: f64) -> Option<Box<dyn Element>> {
        None
    }

    /// What it attaches to.
    fn connectivity(&self) -> Connectivity;

    /// Number of constraint equations (Lagrange multipliers) it adds.
    fn n_multipliers(&self) -> usize {
        0
    }

    /// Length of its internal memory.
    fn memory_len(&self) -> usize {
        0
    }

    /// Check parameters; the error names what is wrong (the model adds the element name).
    fn validate(&self) -> Result<(), ElementError> {
        Ok(())
    }

    /// Initialise memory at the initial state.
    fn init_memory(&self, _ctx: &ElementContext<'_>, _mem: &mut [f64]) {}

    /// Generalized forces, constraint residuals and (if requested) the local Jacobian.
    fn evaluate(&self, ctx: &ElementContext<'_>, out: &mut ElementOutput<'_>);

    /// Update memory after a step has been accepted.
    fn commit(&self, _ctx: &ElementContext<'_>, _mem: &mut [f64]) {}

    /// Named results for reports (forces, deflections, transmission error, ...).
    fn outputs(&self, _ctx: &ElementContext<'_>) -> Vec<Output> {
        Vec::new()
    }

    /// Whether its forces depend on time explicitly (prescribed motions, time loads).
    fn is_time_dependent(&self) -> bool {
        false
    }

    /// Check the element against the initial configuration (geometry that only the
    /// assembled model knows, e.g. parallel gear axes); called once when the model compiles.
    fn check_initial(&self, _ctx: &ElementContext<'_>) -> Result<(), ElementError> {
        Ok(())
    }
}
