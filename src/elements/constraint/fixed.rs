//! Fixed joint (a flange): coincident origins and parallel frames.

use super::{coincident_points, perpendicular_axes};
use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{Output, Role};

/// Fixed joint between markers whose frames coincide initially.
#[derive(Clone, Debug)]
pub struct FixedJoint {
    name: String,
    a: String,
    b: String,
    role: Role,
}

impl FixedJoint {
    /// Joint between markers `a` and `b`.
    pub fn new(name: &str, a: &str, b: &str) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            role: Role::Joint,
        }
    }

    /// The same joint in another role (a flange coupling is a fixed joint in the role of a
    /// coupling).
    pub fn with_role(mut self, role: Role) -> Self {
        self.role = role;
        self
    }
}

impl Connector for FixedJoint {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "fixed_joint"
    }
    fn role(&self) -> Role {
        self.role
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn n_multipliers(&self) -> usize {
        6
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        coincident_points(k, out, 0);
        let (ma, mb) = (k.marker(0), k.marker(1));
        // y_A . z_B, z_A . x_B, x_A . y_B: rows along x, y, z when aligned (regular).
        perpendicular_axes(k, out, 3, &ma.axis(1), &mb.axis(2));
        perpendicular_axes(k, out, 4, &ma.axis(2), &mb.axis(0));
        perpendicular_axes(k, out, 5, &ma.axis(0), &mb.axis(1));
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let l = k.lambda;
        let (ma, mb) = (k.marker(0), k.marker(1));
        let m = ma.axis(1).cross(&mb.axis(2)) * l[3]
            + ma.axis(2).cross(&mb.axis(0)) * l[4]
            + ma.axis(0).cross(&mb.axis(1)) * l[5];
        vec![
            Output::new("reaction_x_n", -l[0]),
            Output::new("reaction_y_n", -l[1]),
            Output::new("reaction_z_n", -l[2]),
            Output::new("reaction_moment_x_nm", m.x),
            Output::new("reaction_moment_y_nm", m.y),
            Output::new("reaction_moment_z_nm", m.z),
        ]
    }
}
