//! The mutable side of the Model/State split: everything that changes during a solve.

use crate::model::Model;
use crate::model::nodes::NodeInit;
use nalgebra::{UnitQuaternion, Vector3};

/// Pose of a rigid node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidPose {
    /// Position of the reference point (centre of mass), global.
    pub position: Vector3<f64>,
    /// Orientation, body axes to global.
    pub orientation: UnitQuaternion<f64>,
}

/// Time, coordinates, velocities, accelerations, multipliers and element memory.
///
/// Velocities of rigid nodes are (linear velocity, spatial angular velocity), both in
/// global axes, at the DOFs `node.dof_offset..+6`.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Time (s).
    pub t: f64,
    /// Poses of the rigid nodes.
    pub rigid: Vec<RigidPose>,
    /// Linear coordinates of all linear nodes.
    pub linear: Vec<f64>,
    /// Velocities (one per DOF).
    pub v: Vec<f64>,
    /// Accelerations (one per DOF).
    pub vdot: Vec<f64>,
    /// Generalized-alpha algorithmic accelerations (one per DOF).
    pub a: Vec<f64>,
    /// Lagrange multipliers of the constraints.
    pub lambda: Vec<f64>,
    /// Internal memory of elements (e.g. unwrapped spin angles at the last accepted step).
    pub memory: Vec<f64>,
}

impl State {
    /// The initial state of a model (initial poses and twists, zero accelerations and
    /// multipliers, element memory initialised by each element).
    pub fn initial(model: &Model) -> Self {
        let mut s = State {
            t: 0.0,
            rigid: Vec::new(),
            linear: Vec::new(),
            v: vec![0.0; model.n_dof()],
            vdot: vec![0.0; model.n_dof()],
            a: vec![0.0; model.n_dof()],
            lambda: vec![0.0; model.n_multipliers()],
            memory: vec![0.0; model.memory_len()],
        };
        for node in model.nodes() {
            match &node.init {
                NodeInit::Rigid {
                    position,
                    orientation,
                    velocity,
                    angular_velocity,
                } => {
                    s.rigid.push(RigidPose {
                        position: *position,
                        orientation: *orientation,
                    });
                    let o = node.dof_offset;
                    s.v[o..o + 3].copy_from_slice(velocity.as_slice());
                    s.v[o + 3..o + 6].copy_from_slice(angular_velocity.as_slice());
                }
                NodeInit::Linear { q, v } => {
                    s.linear.extend_from_slice(q);
                    let o = node.dof_offset;
                    s.v[o..o + v.len()].copy_from_slice(v);
                }
            }
        }
        model.init_memory(&mut s);
        s
    }

    /// Set the angular velocity (rad/s, global axes) of rigid body `body`.
    pub fn set_angular_velocity(
        &mut self,
        model: &Model,
        body: &str,
        w: [f64; 3],
    ) -> Result<(), StateError> {
        let o = rigid_dof(model, body)?;
        self.v[o + 3..o + 6].copy_from_slice(&w);
        Ok(())
    }

    /// Set the velocity of the centre of mass (m/s, global axes) of rigid body `body`.
    pub fn set_velocity(
        &mut self,
        model: &Model,
        body: &str,
        v: [f64; 3],
    ) -> Result<(), StateError> {
        let o = rigid_dof(model, body)?;
        self.v[o..o + 3].copy_from_slice(&v);
        Ok(())
    }

    /// The angular velocity (rad/s, global axes) of rigid body `body`.
    pub fn angular_velocity(&self, model: &Model, body: &str) -> Result<[f64; 3], StateError> {
        let o = rigid_dof(model, body)?;
        Ok([self.v[o + 3], self.v[o + 4], self.v[o + 5]])
    }

    /// Velocity DOFs of a node.
    pub fn node_velocity(&self, model: &Model, node: crate::model::NodeId) -> &[f64] {
        let n = &model.nodes()[node.0];
        &self.v[n.dof_offset..n.dof_offset + n.n_dof]
    }
}

/// A state accessor given a name the model does not have.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StateError {
    /// No rigid body of that name.
    #[error("no rigid body named '{body}'")]
    UnknownBody {
        /// The name asked for.
        body: String,
    },
}

/// First DOF of rigid body `body`.
fn rigid_dof(model: &Model, body: &str) -> Result<usize, StateError> {
    model
        .node_id(body)
        .map(|id| &model.nodes()[id.0])
        .filter(|n| n.is_rigid())
        .map(|n| n.dof_offset)
        .ok_or_else(|| StateError::UnknownBody { body: body.into() })
}
