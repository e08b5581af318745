//! Nodes carry coordinates and nothing else (no mass, no stiffness): a rigid node has a
//! position and an orientation on SO(3) with 6 velocity DOFs; a linear node has `n` plain
//! coordinates (modal coordinates of a flexible body).

use nalgebra::{UnitQuaternion, Vector3};

/// What coordinates a node carries.
#[derive(Clone, Debug, PartialEq)]
pub enum NodeKind {
    /// Position of a reference point (the centre of mass for bodies) and orientation.
    /// Velocity DOFs: linear velocity and *spatial* angular velocity, both in global axes.
    Rigid,
    /// `n` linear coordinates with `n` velocity DOFs.
    Linear {
        /// Number of coordinates.
        n: usize,
    },
}

/// Initial configuration and velocity of a node.
#[derive(Clone, Debug, PartialEq)]
pub enum NodeInit {
    /// Rigid node initial pose and twist.
    Rigid {
        /// Position of the reference point, global.
        position: Vector3<f64>,
        /// Orientation (body axes to global).
        orientation: UnitQuaternion<f64>,
        /// Linear velocity of the reference point, global.
        velocity: Vector3<f64>,
        /// Angular velocity, global axes.
        angular_velocity: Vector3<f64>,
    },
    /// Linear node initial coordinates and velocities.
    Linear {
        /// Coordinates.
        q: Vec<f64>,
        /// Velocities.
        v: Vec<f64>,
    },
}

/// A node of a compiled model.
#[derive(Clone, Debug)]
pub struct Node {
    /// Name (a body's node has the body's name).
    pub name: String,
    /// Kind of coordinates.
    pub kind: NodeKind,
    /// First velocity DOF in the global unknown vector.
    pub dof_offset: usize,
    /// Number of velocity DOFs.
    pub n_dof: usize,
    /// Index into the state's rigid poses (rigid nodes) or first linear coordinate.
    pub config_offset: usize,
    /// Initial values.
    pub init: NodeInit,
}

impl Node {
    /// Whether this is a rigid node.
    pub fn is_rigid(&self) -> bool {
        matches!(self.kind, NodeKind::Rigid)
    }
}

/// Names of the six DOFs of a rigid node, for diagnostics.
pub const RIGID_DOF_NAMES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];
