//! Torsional spring-damper between two markers about marker A's x axis, acting on the
//! unwrapped relative spin angle (valid through any number of revolutions).

use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics, MarkerKin, relative_twist};
use crate::model::{ElementError, Output, ParamInfo, Role, Rule, check_params};
use nalgebra::{Matrix3, Vector3};

/// The parameters of a torsional spring (the scenario's `<torsional_spring>` attributes).
pub const TORSIONAL_SPRING_PARAMS: [ParamInfo; 2] = [
    ParamInfo::new("stiffness", "N m/rad", Rule::NonNegative),
    ParamInfo::new("damping", "N m s/rad", Rule::NonNegative),
];

/// Gradient `dphi/deps` of the twist angle of `q_rel = q_A^* q_B` about `axis` (A's frame)
/// with respect to a left rotation increment `eps` of `q_rel`; equal to `axis` when there
/// is no swing. From `phi = 2 atan2(v.a, w)` and `dq = (0, eps/2) q`.
pub fn twist_gradient<T: Real>(
    a: &MarkerKin<T>,
    b: &MarkerKin<T>,
    axis: &Vector3<T>,
) -> Vector3<T> {
    let q = a.orientation.conj().mul(&b.orientation);
    let t = q.v.dot(axis);
    let w = q.w;
    let den = w * w + t * t;
    (axis * (w * w) + q.v.cross(axis) * w + q.v * t) / den
}

/// Moment of a scalar torque `m` about the twist axis, as generalized moments on B and A
/// (global axes): `(R_A g m, -R_A g m)`.
pub fn twist_moments<T: Real>(
    a: &MarkerKin<T>,
    b: &MarkerKin<T>,
    axis: &Vector3<T>,
    m: T,
) -> Vector3<T> {
    let g = twist_gradient(a, b, axis);
    let ra: Matrix3<T> = a.rotation;
    ra * (g * m)
}

/// Linear torsional spring-damper on the relative twist about marker A's x axis.
#[derive(Clone, Debug)]
pub struct TorsionalSpring {
    name: String,
    a: String,
    b: String,
    k: f64,
    c: f64,
}

impl TorsionalSpring {
    /// Spring `k` (N m/rad) and damper `c` (N m s/rad) between markers `a` and `b`; the
    /// spring is unloaded in the initial configuration.
    pub fn new(name: &str, a: &str, b: &str, k: f64, c: f64) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            k,
            c,
        }
    }

    fn twist<T: Real>(&self, k: &Kinematics<'_, T>) -> (T, T, Vector3<T>) {
        let (ma, mb) = (k.marker(0), k.marker(1));
        let axis = Vector3::x();
        let phi = relative_twist(ma, mb, &axis, k.memory[0]) - T::cst(k.memory[1]);
        let g = twist_gradient(ma, mb, &axis.map(T::cst));
        let w_rel = ma.rotation.transpose() * (mb.angular_velocity - ma.angular_velocity);
        (phi, g.dot(&w_rel), g)
    }
}

impl Connector for TorsionalSpring {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "torsional_spring"
    }
    fn role(&self) -> Role {
        Role::Shaft
    }
    fn params(&self) -> &[ParamInfo] {
        &TORSIONAL_SPRING_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        match index {
            0 => self.k,
            1 => self.c,
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let mut s = self.clone();
        match index {
            0 => s.k = value,
            1 => s.c = value,
            _ => return None,
        }
        Some(s)
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn memory_len(&self) -> usize {
        2 // [unwrapped twist at last step, twist in the initial configuration]
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_params(&TORSIONAL_SPRING_PARAMS, |i| self.param(i))
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let phi = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), 0.0);
        mem[0] = phi;
        mem[1] = phi;
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        mem[0] = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), mem[0]);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (phi, rate, g) = self.twist(k);
        let m = -(phi.scale(self.k) + rate.scale(self.c));
        let mom = k.marker(0).rotation * (g * m);
        k.apply_moment(out, 1, &mom);
        k.apply_moment(out, 0, &-mom);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let (phi, rate, _) = self.twist(k);
        vec![
            Output::new("twist_rad", phi),
            Output::new("twist_rate_rad_s", rate),
            Output::new("torque_nm", -(self.k * phi + self.c * rate)),
        ]
    }
}
