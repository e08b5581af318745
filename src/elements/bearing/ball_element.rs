//! A Hertzian ball bearing ([`BallBearing`], the UUV shaft paper eq. 1-3) as a connector
//! between a
//! housing marker (A, outer ring; its x axis is the bearing axis) and a shaft marker (B,
//! inner ring), with the spin about the axis free.
//!
//! The displacement of the inner ring relative to the outer ring is read in A's frame:
//! `[dx, dy, dz]` = the translation of B's origin, `[ry, rz]` = the y and z components of
//! the tilt `e_x x b` of B's axis (numerics-notes section 2: forces independent of the spin
//! angle, no torque about the axis). The bearing's loads are the exact generalized forces of
//! its Hertz energy `U(dx, dy, dz, ry, rz)`, so with the tilt components as coordinates the
//! element is conservative; its exact Jacobian comes from the bearing's analytic tangent
//! stiffness lifted into the dual numbers (`F(x) ~ F(x0) - K (x - x0)`, exact to first
//! order, which is all a first-order dual sees). Optional viscous damping on the
//! translations (the UUV shaft paper eq. 1, `c x'`). The balls stay at fixed azimuths (cage angle).
//!
//! ```
//! use driveline::elements::bearing::ball_element::BallBearingElement;
//! use driveline::elements::bearing::hertz_ball::BallBearing;
//! use driveline::prelude::*;
//! let mut b = ModelBuilder::new();
//! b.add_body(RigidBody::new("shaft").mass(2.0).inertia_diag([1e-3, 5e-3, 5e-3]));
//! b.add_marker(Marker::new("housing", "ground"));
//! b.add_connector(BallBearingElement::new("b1", "housing", "shaft", BallBearing::uuv_table1(1).unwrap()));
//! assert!(b.compile().is_ok());
//! ```

use super::hertz_ball::{BallBearing, BearingLoads};
use crate::elements::coupling::{apply, deflection};
use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{ElementError, Output, ParamInfo, Role, Rule, check_params};
use nalgebra::Vector3;
use std::cell::RefCell;

thread_local! {
    /// Per-thread scratch of the ball loads, so evaluation does not allocate.
    static SCRATCH: RefCell<BearingLoads> = RefCell::new(BearingLoads::default());
}

/// The parameters of a ball bearing element (its geometry is the bearing model's, not a
/// runtime parameter): the scenario's `damping` and `cage_angle`.
pub const BALL_BEARING_PARAMS: [ParamInfo; 2] = [
    ParamInfo::new("damping", "N s/m", Rule::NonNegative),
    ParamInfo::new("cage_angle", "rad", Rule::Finite),
];

/// A ball bearing between a housing marker and a shaft marker.
#[derive(Clone, Debug)]
pub struct BallBearingElement {
    name: String,
    housing: String,
    shaft: String,
    bearing: BallBearing,
    damping: f64,
    cage_angle: f64,
}

/// Loads of a bearing at a displacement: generalized force `[Fx, Fy, Fz, My, Mz]` and the
/// 5x5 stiffness `-dF/du`.
fn bearing_loads(b: &BallBearing, u: [f64; 5], cage: f64) -> ([f64; 5], [[f64; 5]; 5], usize, f64) {
    SCRATCH.with(|s| {
        let mut s = s.borrow_mut();
        b.loads_into(u, cage, &mut s);
        let k5 = s.stiffness5();
        let f = s.generalized_force();
        let loaded = s.ball_loads.iter().filter(|q| **q > 0.0).count();
        let qmax = s.ball_loads.iter().fold(0.0f64, |m, q| m.max(*q));
        (
            f,
            std::array::from_fn(|i| std::array::from_fn(|j| k5[(i, j)])),
            loaded,
            qmax,
        )
    })
}

impl BallBearingElement {
    /// A bearing between `housing` (outer ring, x = bearing axis) and `shaft`.
    pub fn new(name: &str, housing: &str, shaft: &str, bearing: BallBearing) -> Self {
        Self {
            name: name.into(),
            housing: housing.into(),
            shaft: shaft.into(),
            bearing,
            damping: 0.0,
            cage_angle: 0.0,
        }
    }
    /// Viscous damping of the translations (N s/m, the UUV shaft paper eq. 1).
    pub fn damping(mut self, c: f64) -> Self {
        self.damping = c;
        self
    }
    /// Azimuth of ball 0 from +y towards +z (rad).
    pub fn cage_angle(mut self, a: f64) -> Self {
        self.cage_angle = a;
        self
    }
    /// The bearing model.
    pub fn bearing(&self) -> &BallBearing {
        &self.bearing
    }

    fn generalized<T: Real>(
        &self,
        k: &Kinematics<'_, T>,
    ) -> (
        crate::elements::coupling::Deflection<T>,
        Vector3<T>,
        Vector3<T>,
        usize,
        f64,
    ) {
        // the twist is not used: a zero memory only fixes its (irrelevant) branch
        let def = deflection(k, &[0.0, 0.0]);
        let x = [def.d.x, def.d.y, def.d.z, def.tilt.y, def.tilt.z];
        let u: [f64; 5] = std::array::from_fn(|i| x[i].re());
        let (f0, k5, loaded, qmax) = bearing_loads(&self.bearing, u, self.cage_angle);
        let g: [T; 5] = std::array::from_fn(|i| {
            let mut s = T::cst(f0[i]);
            for j in 0..5 {
                if k5[i][j] != 0.0 {
                    s -= (x[j] - T::cst(u[j])).scale(k5[i][j]);
                }
            }
            s
        });
        let c = self.damping;
        let f = Vector3::new(
            g[0] - def.d_rate.x.scale(c),
            g[1] - def.d_rate.y.scale(c),
            g[2] - def.d_rate.z.scale(c),
        );
        let ft = Vector3::new(T::zero(), g[3], g[4]);
        (def, f, ft, loaded, qmax)
    }
}

impl Connector for BallBearingElement {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "ball_bearing"
    }
    fn role(&self) -> Role {
        Role::Bearing
    }
    fn params(&self) -> &[ParamInfo] {
        &BALL_BEARING_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        match index {
            0 => self.damping,
            1 => self.cage_angle,
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let b = self.clone();
        match index {
            0 => Some(b.damping(value)),
            1 => Some(b.cage_angle(value)),
            _ => None,
        }
    }
    fn markers(&self) -> Vec<String> {
        vec![self.housing.clone(), self.shaft.clone()]
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_params(&BALL_BEARING_PARAMS, |i| self.param(i))
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (def, f, ft, _, _) = self.generalized(k);
        apply(k, out, &def, &f, &ft, T::zero());
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let (def, f, ft, loaded, qmax) = self.generalized(k);
        vec![
            Output::new("dx_m", def.d.x),
            Output::new("dy_m", def.d.y),
            Output::new("dz_m", def.d.z),
            Output::new("tilt_y_rad", def.tilt.y),
            Output::new("tilt_z_rad", def.tilt.z),
            Output::new("force_x_n", f.x),
            Output::new("force_y_n", f.y),
            Output::new("force_z_n", f.z),
            Output::new("moment_y_nm", ft.y),
            Output::new("moment_z_nm", ft.z),
            Output::new("loaded_balls", loaded as f64),
            Output::new("max_ball_load_n", qmax),
        ]
    }
}
