//! Building a model by name: bodies, markers, elements (constraints and loads included).
//!
//! ```
//! use driveline::model::{ModelBuilder, RigidBody, Marker};
//! use driveline::elements::constraint::revolute::RevoluteJoint;
//! use driveline::elements::loads::{ConstantLoad, LoadFrame};
//!
//! let mut b = ModelBuilder::new();
//! b.add_body(RigidBody::new("disk").mass(10.0).inertia_diag([0.5, 0.25, 0.25]));
//! b.add_marker(Marker::new("bearing", "ground"));
//! b.add_connector(RevoluteJoint::new("j", "bearing", "disk"));
//! b.add_connector(ConstantLoad::torque("drive", "disk", [100.0, 0.0, 0.0], LoadFrame::Global));
//! let model = b.compile().unwrap();
//! assert_eq!(model.n_dof(), 6);
//! assert_eq!(model.n_multipliers(), 5);
//! ```

use crate::model::Element;
use crate::model::connector::{AutoDiff, Connector};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

/// A rigid body: mass, centre of mass, inertia, initial pose and twist.
#[derive(Clone, Debug)]
pub struct RigidBody {
    pub(crate) name: String,
    pub(crate) mass: f64,
    pub(crate) inertia: Matrix3<f64>,
    pub(crate) position: Vector3<f64>,
    pub(crate) orientation: UnitQuaternion<f64>,
    pub(crate) velocity: Vector3<f64>,
    pub(crate) angular_velocity: Vector3<f64>,
}

impl RigidBody {
    /// A body named `name` with unit mass and inertia at the origin, at rest.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.into(),
            mass: 1.0,
            inertia: Matrix3::identity(),
            position: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
            velocity: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
        }
    }
    /// Mass (kg).
    pub fn mass(mut self, m: f64) -> Self {
        self.mass = m;
        self
    }
    /// Inertia about the centre of mass in body axes (kg m^2).
    pub fn inertia(mut self, j: Matrix3<f64>) -> Self {
        self.inertia = j;
        self
    }
    /// Diagonal inertia `[Ixx, Iyy, Izz]` about the centre of mass (kg m^2).
    pub fn inertia_diag(mut self, d: [f64; 3]) -> Self {
        self.inertia = Matrix3::from_diagonal(&Vector3::from(d));
        self
    }
    /// Initial position of the centre of mass, global (m).
    pub fn position(mut self, p: [f64; 3]) -> Self {
        self.position = Vector3::from(p);
        self
    }
    /// Initial orientation (body axes to global).
    pub fn orientation(mut self, q: UnitQuaternion<f64>) -> Self {
        self.orientation = q;
        self
    }
    /// Initial velocity of the centre of mass, global (m/s).
    pub fn velocity(mut self, v: [f64; 3]) -> Self {
        self.velocity = Vector3::from(v);
        self
    }
    /// Initial angular velocity, global axes (rad/s).
    pub fn angular_velocity(mut self, w: [f64; 3]) -> Self {
        self.angular_velocity = Vector3::from(w);
        self
    }
    /// Name.
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// Where a marker's pose is given.
#[derive(Clone, Debug)]
pub(crate) enum MarkerPose {
    /// Global pose in the initial configuration.
    Global(Isometry3<f64>),
    /// Pose in the body frame relative to the centre of mass.
    Local(Isometry3<f64>),
}

/// A frame on a body (or on `"ground"`) where elements attach.
#[derive(Clone, Debug)]
pub struct Marker {
    pub(crate) name: String,
    pub(crate) body: String,
    pub(crate) pose: MarkerPose,
}

impl Marker {
    /// A marker on `body` (or `"ground"`), at the body's centre of mass with body axes
    /// (at the global origin with global axes on ground) until placed.
    pub fn new(name: &str, body: &str) -> Self {
        Self {
            name: name.into(),
            body: body.into(),
            pose: MarkerPose::Local(Isometry3::identity()),
        }
    }
    /// Place the origin at a global point of the initial configuration (axes global).
    pub fn at(mut self, p: [f64; 3]) -> Self {
        let rot = match &self.pose {
            MarkerPose::Global(i) => i.rotation,
            MarkerPose::Local(_) => UnitQuaternion::identity(),
        };
        self.pose = MarkerPose::Global(Isometry3::from_parts(
            Translation3::from(Vector3::from(p)),
            rot,
        ));
        self
    }
    /// Place the marker at a global pose of the initial configuration.
    pub fn global_pose(mut self, pose: Isometry3<f64>) -> Self {
        self.pose = MarkerPose::Global(pose);
        self
    }
    /// Place the marker in the body frame relative to the centre of mass.
    pub fn local_pose(mut self, pose: Isometry3<f64>) -> Self {
        self.pose = MarkerPose::Local(pose);
        self
    }
    /// Name.
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// A linear node (e.g. the coordinates of a flexible body).
#[derive(Clone, Debug)]
pub(crate) struct LinearNodeSpec {
    pub name: String,
    pub q: Vec<f64>,
    pub v: Vec<f64>,
}

/// Collects a model by name; [`ModelBuilder::compile`] validates and freezes it.
#[derive(Debug, Default)]
pub struct ModelBuilder {
    pub(crate) bodies: Vec<RigidBody>,
    pub(crate) linear_nodes: Vec<LinearNodeSpec>,
    pub(crate) markers: Vec<Marker>,
    pub(crate) elements: Vec<Box<dyn Element>>,
    pub(crate) gravity: Vector3<f64>,
}

impl ModelBuilder {
    /// An empty model with no gravity. Ground exists implicitly, with a marker `"ground"`
    /// at the origin.
    pub fn new() -> Self {
        Self::default()
    }
    /// Gravity vector (m/s^2), e.g. `[0, 0, -9.81]`.
    pub fn gravity(&mut self, g: [f64; 3]) -> &mut Self {
        self.gravity = Vector3::from(g);
        self
    }
    /// Add a rigid body; a marker with the body's name is created at its centre of mass.
    pub fn add_body(&mut self, body: RigidBody) -> &mut Self {
        self.bodies.push(body);
        self
    }
    /// Add a linear node of `q.len()` coordinates with initial values and velocities.
    pub fn add_linear_node(&mut self, name: &str, q: Vec<f64>, v: Vec<f64>) -> &mut Self {
        self.linear_nodes.push(LinearNodeSpec {
            name: name.into(),
            q,
            v,
        });
        self
    }
    /// Add a marker.
    pub fn add_marker(&mut self, marker: Marker) -> &mut Self {
        self.markers.push(marker);
        self
    }
    /// Add any element.
    pub fn add_element(&mut self, e: Box<dyn Element>) -> &mut Self {
        self.elements.push(e);
        self
    }
    /// Add a connector (an element with dual-number Jacobians).
    pub fn add_connector<C: Connector>(&mut self, c: C) -> &mut Self {
        self.elements.push(Box::new(AutoDiff(c)));
        self
    }
    /// Bodies added so far.
    pub fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }
}
