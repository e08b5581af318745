//! Poses as URDF writes them: a translation and roll-pitch-yaw angles
//! (`R = Rz(yaw) Ry(pitch) Rx(roll)`, fixed axes x, y, z).

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// A frame relative to another: translation `xyz` (m) and roll-pitch-yaw `rpy` (rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// Translation (m).
    #[serde(default)]
    pub xyz: [f64; 3],
    /// Roll, pitch, yaw (rad).
    #[serde(default)]
    pub rpy: [f64; 3],
}

impl Pose {
    /// A pure translation.
    pub fn at(xyz: [f64; 3]) -> Self {
        Self { xyz, rpy: [0.0; 3] }
    }

    /// Whether this is the identity (exactly).
    pub fn is_identity(&self) -> bool {
        self.xyz == [0.0; 3] && self.rpy == [0.0; 3]
    }

    /// The rotation.
    pub fn rotation(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_euler_angles(self.rpy[0], self.rpy[1], self.rpy[2])
    }

    /// As an isometry.
    pub fn isometry(&self) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::from(Vector3::from(self.xyz)), self.rotation())
    }

    /// From an isometry.
    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        let (r, p, y) = iso.rotation.euler_angles();
        Self {
            xyz: iso.translation.vector.into(),
            rpy: [r, p, y],
        }
    }

    /// `self * child`: the pose of a frame given as `child` in this frame. Composition with
    /// an identity side returns the other side unchanged (bit for bit), so that a body
    /// placed from ground keeps exactly the numbers written in the file.
    pub fn compose(&self, child: &Pose) -> Pose {
        if self.is_identity() {
            return *child;
        }
        if child.is_identity() {
            return *self;
        }
        Self::from_isometry(&(self.isometry() * child.isometry()))
    }
}

/// A rotation taking the x axis to the unit vector along `axis` (non-zero): the shortest
/// one, or a half turn about z when `axis` points along -x.
pub fn x_to(axis: &Vector3<f64>) -> UnitQuaternion<f64> {
    let a = axis.normalize();
    let x = Vector3::x();
    let c = x.cross(&a);
    if c.norm() < 1e-12 {
        if a.x > 0.0 {
            UnitQuaternion::identity()
        } else {
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
        }
    } else {
        UnitQuaternion::from_axis_angle(&Unit::new_normalize(c), x.dot(&a).clamp(-1.0, 1.0).acos())
    }
}
