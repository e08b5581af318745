//! Loads: forces and torques applied at markers. Gravity is a model setting applied by the
//! body elements; everything here is an [`Element`] like the rest.

use crate::math::Real;
use crate::math::table::Table;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{
    Connectivity, Element, ElementContext, ElementError, ElementOutput, MarkerState, Output,
    ParamInfo, Role, Rule, check_params,
};
use nalgebra::Vector3;
use std::sync::Arc;

/// Axes a constant load is expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadFrame {
    /// Global axes (the load keeps its direction in space).
    Global,
    /// The marker's axes (the load turns with the body).
    Marker,
}

/// The parameters of a constant load: its force (N) and torque (N m) components, in its
/// frame's axes (the scenario's `force="x y z"` and `torque="x y z"`).
pub const CONSTANT_LOAD_PARAMS: [ParamInfo; 6] = [
    ParamInfo::new("force_x", "N", Rule::Finite),
    ParamInfo::new("force_y", "N", Rule::Finite),
    ParamInfo::new("force_z", "N", Rule::Finite),
    ParamInfo::new("torque_x", "N m", Rule::Finite),
    ParamInfo::new("torque_y", "N m", Rule::Finite),
    ParamInfo::new("torque_z", "N m", Rule::Finite),
];

/// A constant force and moment at a marker.
#[derive(Clone, Debug)]
pub struct ConstantLoad {
    name: String,
    marker: String,
    force: Vector3<f64>,
    moment: Vector3<f64>,
    frame: LoadFrame,
}

impl ConstantLoad {
    /// A force (N) at marker `marker`'s origin.
    pub fn force(name: &str, marker: &str, force: [f64; 3], frame: LoadFrame) -> Self {
        Self {
            name: name.into(),
            marker: marker.into(),
            force: Vector3::from(force),
            moment: Vector3::zeros(),
            frame,
        }
    }
    /// A torque (N m) on marker `marker`'s body.
    pub fn torque(name: &str, marker: &str, torque: [f64; 3], frame: LoadFrame) -> Self {
        Self {
            name: name.into(),
            marker: marker.into(),
            force: Vector3::zeros(),
            moment: Vector3::from(torque),
            frame,
        }
    }
}

impl Connector for ConstantLoad {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "constant_load"
    }
    fn role(&self) -> Role {
        Role::Load
    }
    fn params(&self) -> &[ParamInfo] {
        &CONSTANT_LOAD_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        match index {
            0..3 => self.force[index],
            3..6 => self.moment[index - 3],
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let mut s = self.clone();
        match index {
            0..3 => s.force[index] = value,
            3..6 => s.moment[index - 3] = value,
            _ => return None,
        }
        Some(s)
    }
    fn markers(&self) -> Vec<String> {
        vec![self.marker.clone()]
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_params(&CONSTANT_LOAD_PARAMS, |i| self.param(i))
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let m = k.marker(0);
        let (f, mo) = match self.frame {
            LoadFrame::Global => (self.force.map(T::cst), self.moment.map(T::cst)),
            LoadFrame::Marker => (
                m.rotation * self.force.map(T::cst),
                m.rotation * self.moment.map(T::cst),
            ),
        };
        k.apply_force(out, 0, &f);
        k.apply_moment(out, 0, &mo);
    }
}

/// How a speed-dependent torque depends on the relative spin speed `w`.
#[derive(Clone, Debug, PartialEq)]
pub enum TorqueLaw {
    /// Propeller (the reduction-gear paper (Codda et al.) section 5):
    /// `T = -P_max w |w| / w_max^3`, opposing rotation.
    Propeller {
        /// Maximum power (W).
        p_max: f64,
        /// Speed at maximum power (rad/s).
        w_max: f64,
    },
    /// `T = -T0 w |w| / w0^2`.
    Quadratic {
        /// Torque at `w0` (N m).
        t0: f64,
        /// Reference speed (rad/s).
        w0: f64,
    },
    /// `T = -c w` (viscous, N m s/rad).
    Linear {
        /// Coefficient.
        c: f64,
    },
    /// Tabulated `T(w)` (N m vs rad/s).
    Table(Table),
}

impl TorqueLaw {
    /// Torque at speed `w`.
    pub fn torque<T: Real>(&self, w: T) -> T {
        match self {
            TorqueLaw::Propeller { p_max, w_max } => -(w * w.abs()).scale(p_max / w_max.powi(3)),
            TorqueLaw::Quadratic { t0, w0 } => -(w * w.abs()).scale(t0 / (w0 * w0)),
            TorqueLaw::Linear { c } => -w.scale(*c),
            TorqueLaw::Table(t) => t.eval(w),
        }
    }

    /// Its parameters (none for a table), named as the scenario's `<load>` attributes.
    pub fn params(&self) -> &'static [ParamInfo] {
        match self {
            TorqueLaw::Propeller { .. } => &PROPELLER_PARAMS,
            TorqueLaw::Quadratic { .. } => &QUADRATIC_PARAMS,
            TorqueLaw::Linear { .. } => &LINEAR_LAW_PARAMS,
            TorqueLaw::Table(_) => &[],
        }
    }

    /// The value of parameter `i` of [`TorqueLaw::params`].
    pub fn param(&self, i: usize) -> f64 {
        match (self, i) {
            (TorqueLaw::Propeller { p_max, .. }, 0) => *p_max,
            (TorqueLaw::Propeller { w_max, .. }, 1) => *w_max,
            (TorqueLaw::Quadratic { t0, .. }, 0) => *t0,
            (TorqueLaw::Quadratic { w0, .. }, 1) => *w0,
            (TorqueLaw::Linear { c }, 0) => *c,
            _ => f64::NAN,
        }
    }

    /// The law with parameter `i` set to `v` (`None` if it has no such parameter).
    pub fn with_param(&self, i: usize, v: f64) -> Option<Self> {
        let mut law = self.clone();
        match (&mut law, i) {
            (TorqueLaw::Propeller { p_max, .. }, 0) => *p_max = v,
            (TorqueLaw::Propeller { w_max, .. }, 1) => *w_max = v,
            (TorqueLaw::Quadratic { t0, .. }, 0) => *t0 = v,
            (TorqueLaw::Quadratic { w0, .. }, 1) => *w0 = v,
            (TorqueLaw::Linear { c }, 0) => *c = v,
            _ => return None,
        }
        Some(law)
    }

    /// Check the parameters against their rules.
    pub fn validate(&self) -> Result<(), ElementError> {
        check_params(self.params(), |i| self.param(i))
    }
}

/// The parameters of the propeller law (`<load type="propeller">`).
pub const PROPELLER_PARAMS: [ParamInfo; 2] = [
    ParamInfo::new("p_max", "W", Rule::Positive),
    ParamInfo::new("w_max", "rad/s", Rule::Positive),
];
/// The parameters of the quadratic law (`<load type="quadratic">`).
pub const QUADRATIC_PARAMS: [ParamInfo; 2] = [
    ParamInfo::new("t0", "N m", Rule::Finite),
    ParamInfo::new("w0", "rad/s", Rule::Positive),
];
/// The parameter of the linear law (`<load type="linear">`).
pub const LINEAR_LAW_PARAMS: [ParamInfo; 1] = [ParamInfo::new("c", "N m s/rad", Rule::Finite)];

/// A torque about marker B's x axis depending on B's spin speed relative to marker A
/// (ground by default); the reaction acts on A.
#[derive(Clone, Debug)]
pub struct SpeedTorque {
    name: String,
    marker: String,
    reference: String,
    law: TorqueLaw,
}

impl SpeedTorque {
    /// Torque `law(w)` on `marker` (about its x axis) relative to `reference`
    /// (`"ground"` for an absolute speed).
    pub fn new(name: &str, marker: &str, reference: &str, law: TorqueLaw) -> Self {
        Self {
            name: name.into(),
            marker: marker.into(),
            reference: reference.into(),
            law,
        }
    }

    fn speed<T: Real>(k: &Kinematics<'_, T>) -> (T, Vector3<T>) {
        let b = k.marker(0);
        let a = k.marker(1);
        let axis = b.axis(0);
        (axis.dot(&(b.angular_velocity - a.angular_velocity)), axis)
    }
}

impl Connector for SpeedTorque {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "speed_torque"
    }
    fn role(&self) -> Role {
        Role::Load
    }
    fn params(&self) -> &[ParamInfo] {
        self.law.params()
    }
    fn param(&self, index: usize) -> f64 {
        self.law.param(index)
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let law = self.law.with_param(index, value)?;
        Some(Self {
            law,
            ..self.clone()
        })
    }
    fn markers(&self) -> Vec<String> {
        vec![self.marker.clone(), self.reference.clone()]
    }
    fn validate(&self) -> Result<(), ElementError> {
        self.law.validate()
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (w, axis) = Self::speed(k);
        let m = axis * self.law.torque(w);
        k.apply_moment(out, 0, &m);
        k.apply_moment(out, 1, &-m);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let (w, _) = Self::speed(k);
        let t = self.law.torque(w);
        vec![
            Output::new("speed_rad_s", w),
            Output::new("torque_nm", t),
            Output::new("power_w", t * w),
        ]
    }
}

/// A user closure `(t, marker state) -> (force, moment)` in global axes, applied at a marker.
/// Contributes no Jacobian (Newton treats it explicitly), so keep it smooth.
#[derive(Clone)]
pub struct UserLoad {
    name: String,
    marker: String,
    f: Arc<dyn Fn(f64, &MarkerState) -> (Vector3<f64>, Vector3<f64>) + Send + Sync>,
}

impl std::fmt::Debug for UserLoad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "UserLoad({})", self.name)
    }
}

impl UserLoad {
    /// A load computed by `f` at every evaluation.
    pub fn new(
        name: &str,
        marker: &str,
        f: impl Fn(f64, &MarkerState) -> (Vector3<f64>, Vector3<f64>) + Send + Sync + 'static,
    ) -> Self {
        Self {
            name: name.into(),
            marker: marker.into(),
            f: Arc::new(f),
        }
    }
}

impl Element for UserLoad {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "user_load"
    }
    fn role(&self) -> Role {
        Role::Load
    }
    fn connectivity(&self) -> Connectivity {
        Connectivity::markers(&[self.marker.as_str()])
    }
    fn is_time_dependent(&self) -> bool {
        true
    }
    fn evaluate(&self, ctx: &ElementContext<'_>, out: &mut ElementOutput<'_>) {
        let m = ctx.marker(0);
        if m.group.is_none() {
            return;
        }
        let (f, mo) = (self.f)(ctx.t, &m);
        let mom = mo + m.lever.cross(&f);
        out.force[..3].copy_from_slice(f.as_slice());
        out.force[3..6].copy_from_slice(mom.as_slice());
    }
    fn outputs(&self, ctx: &ElementContext<'_>) -> Vec<Output> {
        let m = ctx.marker(0);
        let (f, mo) = (self.f)(ctx.t, &m);
        vec![
            Output::new("force_x_n", f.x),
            Output::new("force_y_n", f.y),
            Output::new("force_z_n", f.z),
            Output::new("moment_x_nm", mo.x),
            Output::new("moment_y_nm", mo.y),
            Output::new("moment_z_nm", mo.z),
        ]
    }
}
