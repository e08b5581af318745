//! Revolute joint (ideal bearing): coincident origins and B's x axis along A's x axis.

use super::{coincident_points, perpendicular_axes};
use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{Output, Role};

/// Revolute joint about marker A's x axis; B spins freely about its own x axis.
#[derive(Clone, Debug)]
pub struct RevoluteJoint {
    name: String,
    a: String,
    b: String,
}

impl RevoluteJoint {
    /// Joint between markers `a` (reference) and `b`, whose frames coincide initially.
    pub fn new(name: &str, a: &str, b: &str) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
        }
    }
}

impl Connector for RevoluteJoint {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "revolute_joint"
    }
    fn role(&self) -> Role {
        Role::Joint
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn n_multipliers(&self) -> usize {
        5
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        coincident_points(k, out, 0);
        let (ma, mb) = (k.marker(0), k.marker(1));
        let wx = mb.axis(0);
        perpendicular_axes(k, out, 3, &ma.axis(1), &wx);
        perpendicular_axes(k, out, 4, &ma.axis(2), &wx);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        // reaction on B: -lambda (force); moments from the alignment rows
        let l = k.lambda;
        let ma = k.marker(0);
        let wx = k.marker(1).axis(0);
        let m = ma.axis(1).cross(&wx) * l[3] + ma.axis(2).cross(&wx) * l[4];
        vec![
            Output::new("reaction_x_n", -l[0]),
            Output::new("reaction_y_n", -l[1]),
            Output::new("reaction_z_n", -l[2]),
            Output::new(
                "reaction_magnitude_n",
                (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt(),
            ),
            Output::new("reaction_moment_x_nm", m.x),
            Output::new("reaction_moment_y_nm", m.y),
            Output::new("reaction_moment_z_nm", m.z),
        ]
    }
}
