//! Bodies (URDF links): mass properties given or from geometry, shapes, markers, ideal joints.

use super::Pose;
use serde::{Deserialize, Serialize};

/// A named colour for visuals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Name.
    pub name: String,
    /// Colour, red green blue alpha in 0..1.
    pub rgba: Option<[f64; 4]>,
}

/// A rigid body (URDF link).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Name.
    pub name: String,
    /// Initial global pose of the link frame.
    #[serde(default)]
    pub pose: Pose,
    /// Mass properties: given, or from the collision geometry and a density.
    pub mass: MassSpec,
    /// Initial velocity of the centre of mass (m/s), global.
    #[serde(default)]
    pub velocity: [f64; 3],
    /// Initial angular velocity (rad/s), global.
    #[serde(default)]
    pub angular_velocity: [f64; 3],
    /// Visual shapes (not used physically).
    #[serde(default)]
    pub visuals: Vec<VisualSpec>,
    /// Collision shapes: the solid geometry mass properties are computed from.
    #[serde(default)]
    pub collisions: Vec<ShapeSpec>,
}

impl BodySpec {
    /// A body at the global origin, at rest, without geometry.
    pub fn new(name: &str, mass: MassSpec) -> Self {
        Self {
            name: name.into(),
            pose: Pose::default(),
            mass,
            velocity: [0.0; 3],
            angular_velocity: [0.0; 3],
            visuals: Vec::new(),
            collisions: Vec::new(),
        }
    }
    /// Place the link frame at `xyz` (global, m).
    pub fn at(mut self, xyz: [f64; 3]) -> Self {
        self.pose.xyz = xyz;
        self
    }
}

/// How a body's mass properties are given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum MassSpec {
    /// URDF `<inertial>`.
    Inertial(InertialSpec),
    /// Computed from the body's collision shapes, all of one density (kg/m^3).
    Geometry {
        /// Density (kg/m^3).
        density: f64,
    },
}

/// Mass, centre of mass and inertia (URDF `<inertial>`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InertialSpec {
    /// Centre of mass and inertia axes in the link frame.
    #[serde(default)]
    pub origin: Pose,
    /// Mass (kg).
    pub mass: f64,
    /// Inertia about the centre of mass in the inertial frame (kg m^2).
    pub inertia: InertiaSpec,
}

impl InertialSpec {
    /// Mass `m` at the link origin with principal moments `[ixx, iyy, izz]`.
    pub fn new(mass: f64, diag: [f64; 3]) -> Self {
        Self {
            origin: Pose::default(),
            mass,
            inertia: InertiaSpec {
                ixx: diag[0],
                ixy: 0.0,
                ixz: 0.0,
                iyy: diag[1],
                iyz: 0.0,
                izz: diag[2],
            },
        }
    }
}

/// The six independent entries of a symmetric inertia tensor (kg m^2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct InertiaSpec {
    pub ixx: f64,
    pub ixy: f64,
    pub ixz: f64,
    pub iyy: f64,
    pub iyz: f64,
    pub izz: f64,
}

/// A shape placed in a link frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeSpec {
    /// Optional name.
    pub name: Option<String>,
    /// Pose of the shape in the link frame.
    #[serde(default)]
    pub origin: Pose,
    /// The shape.
    pub geometry: GeometrySpec,
}

/// A visual shape with an optional material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisualSpec {
    /// Shape and pose.
    pub shape: ShapeSpec,
    /// Material (a reference to a named material, or a local colour).
    pub material: Option<MaterialSpec>,
}

/// Geometry primitives (URDF `<geometry>`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum GeometrySpec {
    /// Box centred on its frame with edge lengths `size` (m).
    Box {
        /// Edge lengths along x, y, z (m).
        size: [f64; 3],
    },
    /// Cylinder along its frame's z axis, centred; hollow when `inner_radius > 0`.
    Cylinder {
        /// Outer radius (m).
        radius: f64,
        /// Length (m).
        length: f64,
        /// Bore radius (m), 0 for a solid cylinder.
        #[serde(default)]
        inner_radius: f64,
    },
    /// Sphere centred on its frame.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// A closed triangle mesh (STL or OBJ), vertices in metres before `scale`.
    Mesh {
        /// File name, relative to the scenario's directory unless absolute.
        filename: String,
        /// Scale factors along x, y, z.
        scale: [f64; 3],
    },
}

/// A named frame on a body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MarkerSpec {
    /// Name.
    pub name: String,
    /// Body (or `"ground"`).
    pub body: String,
    /// Pose in the body's link frame.
    #[serde(default)]
    pub origin: Pose,
}

/// Kind of an ideal joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// Rigid connection (flange).
    Fixed,
    /// Ideal bearing: free rotation about `axis`.
    Revolute,
}

/// An ideal joint (URDF `fixed`, `continuous`/`revolute`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
    /// Name.
    pub name: String,
    /// Kind.
    pub kind: JointKind,
    /// Parent body (or `"ground"`).
    pub parent: String,
    /// Child body.
    pub child: String,
    /// Joint frame in the parent's link frame.
    #[serde(default)]
    pub origin: Pose,
    /// Rotation axis in the joint frame (revolute; ignored for fixed).
    pub axis: [f64; 3],
}

impl JointSpec {
    /// A revolute joint at the parent's link origin about `axis`.
    pub fn revolute(name: &str, parent: &str, child: &str, axis: [f64; 3]) -> Self {
        Self {
            name: name.into(),
            kind: JointKind::Revolute,
            parent: parent.into(),
            child: child.into(),
            origin: Pose::default(),
            axis,
        }
    }
    /// A fixed joint at the parent's link origin.
    pub fn fixed(name: &str, parent: &str, child: &str) -> Self {
        Self {
            kind: JointKind::Fixed,
            ..Self::revolute(name, parent, child, [1.0, 0.0, 0.0])
        }
    }
}
