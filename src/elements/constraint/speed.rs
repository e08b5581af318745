//! Prescribed spin speed: the relative twist of B about A's x axis follows
//! `phi0 + integral of Omega(t) dt`. Written at position level (a rheonomic holonomic
//! constraint) so that index-3 integration does not drift.

use crate::elements::torsional_spring::twist_gradient;
use crate::math::Real;
use crate::math::table::Table;
use crate::model::connector::{Connector, ConnectorOut, Kinematics, relative_twist};
use crate::model::{ElementError, Output, ParamInfo, Role, Rule, check_params};
use nalgebra::Vector3;

/// A spin speed as a function of time.
#[derive(Clone, Debug, PartialEq)]
pub enum SpeedProfile {
    /// Constant speed (rad/s).
    Constant(f64),
    /// Piecewise-linear speed (rad/s) vs time (s).
    Table(Table),
}

impl SpeedProfile {
    /// Speed at `t`.
    pub fn speed(&self, t: f64) -> f64 {
        match self {
            SpeedProfile::Constant(w) => *w,
            SpeedProfile::Table(tb) => tb.eval(t),
        }
    }
    /// Angle turned from 0 to `t`.
    pub fn angle(&self, t: f64) -> f64 {
        match self {
            SpeedProfile::Constant(w) => w * t,
            SpeedProfile::Table(tb) => tb.integral(0.0, t),
        }
    }
}

/// The parameter of a constant prescribed speed (the scenario's `speed` attribute).
pub const SPEED_PARAMS: [ParamInfo; 1] = [ParamInfo::new("speed", "rad/s", Rule::Finite)];

/// Prescribed angular velocity of marker B relative to marker A about A's x axis.
#[derive(Clone, Debug)]
pub struct SpeedConstraint {
    name: String,
    a: String,
    b: String,
    profile: SpeedProfile,
}

impl SpeedConstraint {
    /// B turns relative to A at `profile` about A's x axis.
    pub fn new(name: &str, a: &str, b: &str, profile: SpeedProfile) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            profile,
        }
    }

    /// The prescribed speed profile.
    pub fn profile(&self) -> &SpeedProfile {
        &self.profile
    }
}

impl Connector for SpeedConstraint {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "speed_constraint"
    }
    fn role(&self) -> Role {
        Role::Prescribed
    }
    fn params(&self) -> &[ParamInfo] {
        match self.profile {
            SpeedProfile::Constant(_) => &SPEED_PARAMS,
            SpeedProfile::Table(_) => &[],
        }
    }
    fn param(&self, index: usize) -> f64 {
        match (&self.profile, index) {
            (SpeedProfile::Constant(w), 0) => *w,
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        match (&self.profile, index) {
            (SpeedProfile::Constant(_), 0) => Some(Self {
                profile: SpeedProfile::Constant(value),
                ..self.clone()
            }),
            _ => None,
        }
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn n_multipliers(&self) -> usize {
        1
    }
    fn memory_len(&self) -> usize {
        2 // [unwrapped twist at last step, initial twist]
    }
    fn is_time_dependent(&self) -> bool {
        true
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_params(self.params(), |i| self.param(i))
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let phi = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), 0.0);
        mem[0] = phi;
        mem[1] = phi - self.profile.angle(k.t);
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        mem[0] = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), mem[0]);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (ma, mb) = (k.marker(0), k.marker(1));
        let phi = relative_twist(ma, mb, &Vector3::x(), k.memory[0]);
        out.phi[0] = phi - T::cst(k.memory[1] + self.profile.angle(k.t));
        let g = twist_gradient(ma, mb, &Vector3::x().map(T::cst));
        let mom = ma.rotation * (g * T::cst(-k.lambda[0]));
        k.apply_moment(out, 1, &mom);
        k.apply_moment(out, 0, &-mom);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        vec![
            Output::new("torque_nm", -k.lambda[0]),
            Output::new("speed_rad_s", self.profile.speed(k.t)),
        ]
    }
}
