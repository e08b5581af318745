//! Joints between a rigid body and a flexible body's interface node, and kinematic
//! constraints on flexible-body coordinates (bearings of a shaft line).

use super::torsional_spring::twist_gradient;
use crate::elements::bushing::GENERAL_PARAMS;
use crate::elements::loads::TorqueLaw;
use crate::math::{Quat, Real};
use crate::model::connector::{Connector, ConnectorOut, Kinematics, MarkerKin, relative_twist};
use crate::model::{ElementError, Output, ParamInfo, Role, Rule, check_params};
use nalgebra::Vector3;

/// The parameters of a bushing interface link: its diagonal stiffness and damping
/// (`stiffness_x` .. `damping_rz`, the scenario's `<stiffness>` and `<damping>` children of
/// an `<interface connection="bushing">`), with a bushing's rules.
pub const INTERFACE_BUSHING_PARAMS: &[ParamInfo] = GENERAL_PARAMS.split_at(12).0;

/// How an interface node of a flexible body is joined to a rigid body's marker.
#[derive(Clone, Debug, PartialEq)]
pub enum InterfaceLink {
    /// Rigidly (six constraint equations with multipliers): a flange.
    Fixed,
    /// Through a spring-damper, diagonal in the line's axes `[ux, uy, uz, rx, ry, rz]`.
    Bushing {
        /// Stiffness (N/m, N m/rad).
        stiffness: [f64; 6],
        /// Damping (N s/m, N m s/rad).
        damping: [f64; 6],
    },
}

/// Joint between a marker on a rigid body and the six coordinates
/// `[ux, uy, uz, rx, ry, rz]` of a flexible body's interface node (global axes, shaft along
/// x). The node's *target* is the marker's motion since the initial configuration: its
/// displacement, its tilt (`ry = -b_z`, `rz = b_y` with `b` the marker's turned x axis) and
/// its unwrapped spin about x (numerics-notes section 5). A fixed link holds the node on
/// the target (constraints); a bushing link pulls it there with a spring-damper.
#[derive(Clone, Debug)]
pub struct FlexibleJoint {
    name: String,
    marker: String,
    node: String,
    first: usize,
    link: InterfaceLink,
}

const M_TW: usize = 0;
const M_P0: usize = 1;
const M_Q0: usize = 4;

/// Target of the node and the spatial gradients of its rotational rows.
struct Target<T: Real> {
    value: [T; 6],
    rate: [T; 6],
    grad: [Vector3<T>; 3],
}

impl FlexibleJoint {
    /// Join `marker` rigidly to coordinates `first..first + 6` of linear node `node`.
    pub fn new(name: &str, marker: &str, node: &str, first: usize) -> Self {
        Self {
            name: name.into(),
            marker: marker.into(),
            node: node.into(),
            first,
            link: InterfaceLink::Fixed,
        }
    }

    /// Join through a spring-damper instead.
    pub fn with_link(mut self, link: InterfaceLink) -> Self {
        self.link = link;
        self
    }

    fn reference<T: Real>(mem: &[f64]) -> MarkerKin<T> {
        let q = Quat {
            w: T::cst(mem[M_Q0]),
            v: Vector3::new(
                T::cst(mem[M_Q0 + 1]),
                T::cst(mem[M_Q0 + 2]),
                T::cst(mem[M_Q0 + 3]),
            ),
        };
        MarkerKin {
            position: Vector3::zeros(),
            orientation: q,
            rotation: q.to_matrix(),
            velocity: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
            lever: Vector3::zeros(),
            group: None,
        }
    }

    fn target<T: Real>(k: &Kinematics<'_, T>) -> Target<T> {
        let m = k.marker(0);
        let mem = k.memory;
        let r = Self::reference::<T>(mem);
        let p0 = Vector3::new(
            T::cst(mem[M_P0]),
            T::cst(mem[M_P0 + 1]),
            T::cst(mem[M_P0 + 2]),
        );
        let d = m.position - p0;
        // b: the marker's x axis turned since the initial configuration
        let b = m.rotation * r.rotation.transpose() * Vector3::x().map(T::cst);
        let twist = relative_twist(&r, m, &Vector3::x(), mem[M_TW]);
        // spatial gradients: twist (R_ref g), -b_z (-(b x e_z)), b_y (b x e_y)
        let grad = [
            r.rotation * twist_gradient(&r, m, &Vector3::x().map(T::cst)),
            -b.cross(&Vector3::z().map(T::cst)),
            b.cross(&Vector3::y().map(T::cst)),
        ];
        let w = m.angular_velocity;
        Target {
            value: [d.x, d.y, d.z, twist, -b.z, b.y],
            rate: [
                m.velocity.x,
                m.velocity.y,
                m.velocity.z,
                grad[0].dot(&w),
                grad[1].dot(&w),
                grad[2].dot(&w),
            ],
            grad,
        }
    }

    /// Forces of a generalized interface load `lam` (the force on the *body* side along
    /// each target row; the node gets `-lam`).
    fn apply<T: Real>(
        k: &Kinematics<'_, T>,
        out: &mut ConnectorOut<'_, T>,
        gi: usize,
        grad: &[Vector3<T>; 3],
        lam: &[T; 6],
    ) {
        let o = k.group_offset(gi);
        for i in 0..6 {
            out.force[o + i] -= lam[i];
        }
        k.apply_force(out, 0, &Vector3::new(lam[0], lam[1], lam[2]));
        let mom = grad[0] * lam[3] + grad[1] * lam[4] + grad[2] * lam[5];
        k.apply_moment(out, 0, &mom);
    }
}

impl Connector for FlexibleJoint {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        match self.link {
            InterfaceLink::Fixed => "flexible_joint",
            InterfaceLink::Bushing { .. } => "flexible_bushing",
        }
    }
    fn role(&self) -> Role {
        Role::Joint
    }
    fn params(&self) -> &[ParamInfo] {
        match self.link {
            InterfaceLink::Fixed => &[],
            InterfaceLink::Bushing { .. } => INTERFACE_BUSHING_PARAMS,
        }
    }
    fn param(&self, index: usize) -> f64 {
        match (&self.link, index) {
            (InterfaceLink::Bushing { stiffness, .. }, 0..6) => stiffness[index],
            (InterfaceLink::Bushing { damping, .. }, 6..12) => damping[index - 6],
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let mut j = self.clone();
        match (&mut j.link, index) {
            (InterfaceLink::Bushing { stiffness, .. }, 0..6) => stiffness[index] = value,
            (InterfaceLink::Bushing { damping, .. }, 6..12) => damping[index - 6] = value,
            _ => return None,
        }
        Some(j)
    }
    fn markers(&self) -> Vec<String> {
        vec![self.marker.clone()]
    }
    fn linear(&self) -> Vec<(String, usize, usize)> {
        vec![(self.node.clone(), self.first, 6)]
    }
    fn n_multipliers(&self) -> usize {
        match self.link {
            InterfaceLink::Fixed => 6,
            InterfaceLink::Bushing { .. } => 0,
        }
    }
    fn memory_len(&self) -> usize {
        8 // [unwrapped twist, initial position (3), initial orientation (4)]
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_params(self.params(), |i| self.param(i))
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let m = k.marker(0);
        mem[M_TW] = 0.0;
        mem[M_P0..M_P0 + 3].copy_from_slice(m.position.as_slice());
        mem[M_Q0] = m.orientation.w;
        mem[M_Q0 + 1..M_Q0 + 4].copy_from_slice(m.orientation.v.as_slice());
    }
    fn check_initial(&self, k: &Kinematics<'_, f64>) -> Result<(), ElementError> {
        let tilt = k.marker(0).axis(0).cross(&Vector3::x()).norm();
        if tilt > 1e-6 {
            return Err(ElementError::geometry(
                "the marker's x axis must be along the shaft line (global x)",
            ));
        }
        Ok(())
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let r = Self::reference::<f64>(mem);
        mem[M_TW] = relative_twist(&r, k.marker(0), &Vector3::x(), mem[M_TW]);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let t = Self::target(k);
        // the linear group follows the marker's node group (if the marker is not on ground)
        let gi = if k.marker(0).group.is_some() { 1 } else { 0 };
        let lam: [T; 6] = match &self.link {
            InterfaceLink::Fixed => {
                for i in 0..6 {
                    out.phi[i] = k.linear_q(gi, i) - t.value[i];
                }
                std::array::from_fn(|i| T::cst(k.lambda[i]))
            }
            InterfaceLink::Bushing { stiffness, damping } => std::array::from_fn(|i| {
                (k.linear_q(gi, i) - t.value[i]).scale(stiffness[i])
                    + (k.linear_v(gi, i) - t.rate[i]).scale(damping[i])
            }),
        };
        Self::apply(k, out, gi, &t.grad, &lam);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        // load on the flexible body's node (the body side carries the opposite)
        let lam: [f64; 6] = match &self.link {
            InterfaceLink::Fixed => std::array::from_fn(|i| -k.lambda[i]),
            InterfaceLink::Bushing { stiffness, damping } => {
                let t = Self::target(k);
                let gi = if k.marker(0).group.is_some() { 1 } else { 0 };
                std::array::from_fn(|i| {
                    -((k.linear_q(gi, i) - t.value[i]) * stiffness[i]
                        + (k.linear_v(gi, i) - t.rate[i]) * damping[i])
                })
            }
        };
        let names = [
            "force_x_n",
            "force_y_n",
            "force_z_n",
            "torque_nm",
            "moment_y_nm",
            "moment_z_nm",
        ];
        names
            .iter()
            .zip(lam)
            .map(|(n, v)| Output::new(*n, v))
            .collect()
    }
}

/// A kinematic support of flexible-body coordinates: `count` consecutive coordinates held at
/// their initial values (an infinitely stiff bearing: lateral, or lateral and axial; the
/// reduction-gear paper (Codda et al.) section 3.5). Reports the reactions the support exerts on the shaft.
#[derive(Clone, Debug)]
pub struct CoordinateSupport {
    name: String,
    node: String,
    first: usize,
    count: usize,
}

impl CoordinateSupport {
    /// Hold coordinates `first..first + count` of linear node `node`.
    pub fn new(name: &str, node: &str, first: usize, count: usize) -> Self {
        Self {
            name: name.into(),
            node: node.into(),
            first,
            count,
        }
    }
}

impl Connector for CoordinateSupport {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "support"
    }
    fn role(&self) -> crate::model::Role {
        crate::model::Role::Bearing
    }
    fn markers(&self) -> Vec<String> {
        Vec::new()
    }
    fn linear(&self) -> Vec<(String, usize, usize)> {
        vec![(self.node.clone(), self.first, self.count)]
    }
    fn n_multipliers(&self) -> usize {
        self.count
    }
    fn memory_len(&self) -> usize {
        self.count
    }
    fn validate(&self) -> Result<(), ElementError> {
        // a support holds 1 to 6 coordinates
        ParamInfo::new("coordinate count", "", Rule::Within { min: 1.0, max: 6.0 })
            .check(self.count as f64)
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        for (i, m) in mem.iter_mut().enumerate() {
            *m = k.linear_q(0, i);
        }
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        for i in 0..self.count {
            out.phi[i] = k.linear_q(0, i) - T::cst(k.memory[i]);
            out.force[i] -= T::cst(k.lambda[i]);
        }
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let names = ["x", "y", "z", "rx", "ry", "rz"];
        (0..self.count)
            .map(|i| {
                let what = if self.first % 6 + i < 3 {
                    "force"
                } else {
                    "moment"
                };
                let unit = if what == "force" { "n" } else { "nm" };
                Output::new(
                    format!("{what}_{}_{unit}", names[(self.first + i) % 6]),
                    -k.lambda[i],
                )
            })
            .collect()
    }
}

/// A speed-dependent torque on one coordinate of a flexible body (the propeller law on the
/// propeller node's torsion coordinate).
#[derive(Clone, Debug)]
pub struct CoordinateTorque {
    name: String,
    node: String,
    coordinate: usize,
    law: TorqueLaw,
}

impl CoordinateTorque {
    /// Torque `law(v)` on coordinate `coordinate` of linear node `node`.
    pub fn new(name: &str, node: &str, coordinate: usize, law: TorqueLaw) -> Self {
        Self {
            name: name.into(),
            node: node.into(),
            coordinate,
            law,
        }
    }
}

impl Connector for CoordinateTorque {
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
    fn validate(&self) -> Result<(), ElementError> {
        self.law.validate()
    }
    fn markers(&self) -> Vec<String> {
        Vec::new()
    }
    fn linear(&self) -> Vec<(String, usize, usize)> {
        vec![(self.node.clone(), self.coordinate, 1)]
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        out.force[0] += self.law.torque(k.linear_v(0, 0));
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let w = k.linear_v(0, 0);
        let t = self.law.torque(w);
        vec![
            Output::new("speed_rad_s", w),
            Output::new("torque_nm", t),
            Output::new("power_w", t * w),
        ]
    }
}
