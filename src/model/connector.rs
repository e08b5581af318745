//! Connectors: elements written once, generically over [`Real`], whose exact Jacobians come
//! from forward-mode dual numbers. Bushings, springs, joints, gear meshes and beams are
//! connectors; users write their own the same way.
//!
//! # Example: a cubic hardening spring between two markers
//! ```
//! use driveline::model::connector::{Connector, ConnectorOut, Kinematics};
//! use driveline::math::Real;
//!
//! #[derive(Debug)]
//! struct CubicSpring { name: String, a: String, b: String, k1: f64, k3: f64 }
//!
//! impl Connector for CubicSpring {
//!     fn name(&self) -> &str { &self.name }
//!     fn kind(&self) -> &'static str { "cubic_spring" }
//!     fn markers(&self) -> Vec<String> { vec![self.a.clone(), self.b.clone()] }
//!     fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
//!         let (pa, pb) = (k.marker(0).position, k.marker(1).position);
//!         let d = pb - pa;
//!         // force on B: -(k1 + k3 |d|^2) d
//!         let f = d * -(T::cst(self.k1) + T::cst(self.k3) * d.dot(&d));
//!         k.apply_force(out, 1, &f);
//!         k.apply_force(out, 0, &-f);
//!     }
//! }
//! ```

use super::params::ParamInfo;
use super::{Connectivity, Element, ElementContext, ElementError, ElementOutput, Output, Role};
use crate::math::{Dual, Quat, Real};
use nalgebra::{Matrix3, Vector3};

/// Most markers a connector may use.
pub const MAX_MARKERS: usize = 4;
/// Most local DOF groups (nodes) a connector may touch.
pub const MAX_GROUPS: usize = 4;
/// Most local DOFs.
pub const MAX_DOF: usize = 36;
/// Most constraint equations.
pub const MAX_MULT: usize = 6;
/// Most linear coordinates.
pub const MAX_LIN: usize = 12;

/// A marker's frame and motion in scalar type `T`.
#[derive(Clone, Copy, Debug)]
pub struct MarkerKin<T: Real> {
    /// Origin, global.
    pub position: Vector3<T>,
    /// Orientation (marker axes to global).
    pub orientation: Quat<T>,
    /// Rotation matrix of `orientation`: columns are the marker axes in global.
    pub rotation: Matrix3<T>,
    /// Velocity of the origin.
    pub velocity: Vector3<T>,
    /// Angular velocity.
    pub angular_velocity: Vector3<T>,
    /// Origin minus the node reference point.
    pub lever: Vector3<T>,
    /// Local DOF group, `None` on ground.
    pub group: Option<usize>,
}

impl<T: Real> MarkerKin<T> {
    fn ground(p: Vector3<f64>, q: &nalgebra::UnitQuaternion<f64>) -> Self {
        let qt = Quat::from_unit(q);
        Self {
            position: p.map(T::cst),
            orientation: qt,
            // ground markers with global axes (the common case) need no conversion
            rotation: if *q == nalgebra::UnitQuaternion::identity() {
                Matrix3::identity()
            } else {
                qt.to_matrix()
            },
            velocity: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
            lever: Vector3::zeros(),
            group: None,
        }
    }

    /// Axis `i` (0 = x, 1 = y, 2 = z) of the marker frame, global.
    #[inline]
    pub fn axis(&self, i: usize) -> Vector3<T> {
        self.rotation.column(i).into_owned()
    }
}

/// Forces and constraint residuals a connector adds to (both start at zero).
#[derive(Debug)]
pub struct ConnectorOut<'a, T: Real> {
    /// Local generalized forces (DOF groups in order; rigid: force then moment).
    pub force: &'a mut [T],
    /// Constraint residuals.
    pub phi: &'a mut [T],
}

#[derive(Clone, Copy, Debug)]
struct GroupKin {
    offset: usize,
    count: usize,
    rigid: bool,
}

/// The configuration seen by a connector, in scalar type `T`.
pub struct Kinematics<'a, T: Real> {
    /// Time (s).
    pub t: f64,
    markers: [Option<MarkerKin<T>>; MAX_MARKERS],
    groups: [Option<GroupKin>; MAX_GROUPS],
    lin_q: [T; MAX_LIN],
    lin_v: [T; MAX_LIN],
    lin_base: [usize; MAX_GROUPS],
    /// Element memory (values at the last accepted step).
    pub memory: &'a [f64],
    /// The element's multipliers.
    pub lambda: &'a [f64],
}

impl<T: Real> Kinematics<'_, T> {
    /// Marker `k` of the connector.
    #[inline]
    pub fn marker(&self, k: usize) -> &MarkerKin<T> {
        self.markers[k]
            .as_ref()
            .expect("connector marker index within its connectivity")
    }

    /// Add force `f` acting at marker `k`'s origin (global axes) to the generalized forces.
    #[inline]
    pub fn apply_force(&self, out: &mut ConnectorOut<'_, T>, k: usize, f: &Vector3<T>) {
        let m = self.marker(k);
        if let Some(g) = m.group {
            let o = self.group_offset(g);
            let mom = m.lever.cross(f);
            for i in 0..3 {
                out.force[o + i] += f[i];
                out.force[o + 3 + i] += mom[i];
            }
        }
    }

    /// Add force `f` acting at the global point `point` on the body of marker `k`
    /// (e.g. the material point of a carrier that coincides with a gear centre).
    #[inline]
    pub fn apply_force_at(
        &self,
        out: &mut ConnectorOut<'_, T>,
        k: usize,
        point: &Vector3<T>,
        f: &Vector3<T>,
    ) {
        let m = self.marker(k);
        if let Some(g) = m.group {
            let o = self.group_offset(g);
            let node = m.position - m.lever;
            let mom = (point - node).cross(f);
            for i in 0..3 {
                out.force[o + i] += f[i];
                out.force[o + 3 + i] += mom[i];
            }
        }
    }

    /// Add a pure moment `m` (global axes) on the body of marker `k`.
    #[inline]
    pub fn apply_moment(&self, out: &mut ConnectorOut<'_, T>, k: usize, m: &Vector3<T>) {
        if let Some(g) = self.marker(k).group {
            let o = self.group_offset(g);
            for i in 0..3 {
                out.force[o + 3 + i] += m[i];
            }
        }
    }

    /// Local DOF offset of group `g`.
    #[inline]
    pub fn group_offset(&self, g: usize) -> usize {
        self.groups[g].map(|x| x.offset).unwrap_or(0)
    }

    /// Coordinates of linear group `g` (position `i` within the group).
    #[inline]
    pub fn linear_q(&self, g: usize, i: usize) -> T {
        self.lin_q[self.lin_base[g] + i]
    }

    /// Velocity of linear group `g`.
    #[inline]
    pub fn linear_v(&self, g: usize, i: usize) -> T {
        self.lin_v[self.lin_base[g] + i]
    }

    /// Number of coordinates in group `g`.
    pub fn group_len(&self, g: usize) -> usize {
        self.groups[g].map(|x| x.count).unwrap_or(0)
    }

    /// Whether group `g` is a rigid node.
    pub fn group_is_rigid(&self, g: usize) -> bool {
        self.groups[g].map(|x| x.rigid).unwrap_or(false)
    }
}

/// Relative twist of marker `b` with respect to marker `a` about `a`'s local `axis`
/// (swing-twist decomposition), unwrapped against `prev` (numerics-notes section 2).
pub fn relative_twist<T: Real>(
    a: &MarkerKin<T>,
    b: &MarkerKin<T>,
    axis: &Vector3<f64>,
    prev: f64,
) -> T {
    let q_rel = a.orientation.conj().mul(&b.orientation);
    let raw = q_rel.twist_angle(&axis.map(T::cst));
    raw + T::cst(crate::math::rotation::unwrap_offset(raw.re(), prev))
}

/// [`relative_twist`] of two markers of a model at a state, in f64.
pub fn relative_twist_f64(
    model: &crate::model::Model,
    state: &crate::model::State,
    a: crate::model::MarkerId,
    b: crate::model::MarkerId,
    prev: f64,
) -> f64 {
    let q = |m: crate::model::MarkerId| {
        let mk = &model.markers()[m.0];
        let qn = match mk.node {
            None => nalgebra::UnitQuaternion::identity(),
            Some(n) => state.rigid[model.nodes()[n.0].config_offset].orientation,
        };
        Quat::<f64>::from_unit(&(qn * mk.local.rotation))
    };
    let qa = q(a);
    let qb = q(b);
    let raw = qa.conj().mul(&qb).twist_angle(&Vector3::x());
    crate::math::rotation::unwrap_angle(raw, prev)
}

/// A force law between markers (and optionally linear coordinates), written generically.
pub trait Connector: Send + Sync + std::fmt::Debug + 'static {
    /// Name, unique in the model.
    fn name(&self) -> &str;
    /// Kind label, e.g. `"bushing"`.
    fn kind(&self) -> &'static str;
    /// What it is in the train.
    fn role(&self) -> Role {
        Role::Other
    }
    /// Numeric parameters (see [`Element::params`]).
    fn params(&self) -> &[ParamInfo] {
        &[]
    }
    /// The value of parameter `index`.
    fn param(&self, _index: usize) -> f64 {
        f64::NAN
    }
    /// A copy with parameter `index` set to `value` (see [`Element::with_param`]).
    fn with_param(&self, _index: usize, _value: f64) -> Option<Self>
    where
        Self: Sized,
    {
        None
    }
    /// Marker names, in the order `eval` indexes them.
    fn markers(&self) -> Vec<String>;
    /// Linear coordinates it touches: `(node, first, count)`; groups follow the marker nodes.
    fn linear(&self) -> Vec<(String, usize, usize)> {
        Vec::new()
    }
    /// Number of constraint equations.
    fn n_multipliers(&self) -> usize {
        0
    }
    /// Memory length.
    fn memory_len(&self) -> usize {
        0
    }
    /// Parameter checks.
    fn validate(&self) -> Result<(), ElementError> {
        Ok(())
    }
    /// Whether forces depend on time explicitly.
    fn is_time_dependent(&self) -> bool {
        false
    }
    /// Check against the initial configuration (called once at compile time, after
    /// `init_memory`, so `k.memory` holds the initial memory).
    fn check_initial(&self, _k: &Kinematics<'_, f64>) -> Result<(), ElementError> {
        Ok(())
    }
    /// Initialise memory.
    fn init_memory(&self, _k: &Kinematics<'_, f64>, _mem: &mut [f64]) {}
    /// Update memory at an accepted step.
    fn commit(&self, _k: &Kinematics<'_, f64>, _mem: &mut [f64]) {}
    /// Forces on the local DOFs and constraint residuals. A constraint writes `phi` and its
    /// reaction forces `-B^T lambda` (with `B = dphi/dq` consistent with `phi`).
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>);
    /// Named results.
    fn outputs(&self, _k: &Kinematics<'_, f64>) -> Vec<Output> {
        Vec::new()
    }
}

/// Wraps a [`Connector`] into an [`Element`] with exact dual-number Jacobians.
#[derive(Debug)]
pub struct AutoDiff<C: Connector>(pub C);

impl<C: Connector> AutoDiff<C> {
    /// Build the kinematics seen by the connector; with `SEED`, dual seeds: position
    /// perturbation of local DOF `d` is variable `d`, velocity perturbation `n_dof + d`.
    fn kinematics<'a, T: Real, const SEED: bool>(ctx: &'a ElementContext<'_>) -> Kinematics<'a, T> {
        let layout = ctx.layout();
        let n_dof = layout.n_dof;
        let seed = |v: f64, i: usize| if SEED { T::variable(v, i) } else { T::cst(v) };
        let mut k = Kinematics {
            t: ctx.t,
            markers: [None; MAX_MARKERS],
            groups: [None; MAX_GROUPS],
            lin_q: [T::zero(); MAX_LIN],
            lin_v: [T::zero(); MAX_LIN],
            lin_base: [0; MAX_GROUPS],
            memory: ctx.memory(),
            lambda: ctx.lambda(),
        };
        // Rigid node states per group: (x, q, R, v, w).
        type Rig<T> = (Vector3<T>, Quat<T>, Matrix3<T>, Vector3<T>, Vector3<T>);
        let mut rigid: [Option<Rig<T>>; MAX_GROUPS] = [None; MAX_GROUPS];
        let mut lin_used = 0;
        for (g, grp) in layout.groups.iter().enumerate() {
            let node = &ctx.model().nodes()[grp.node.0];
            let o = grp.local;
            k.groups[g] = Some(GroupKin {
                offset: o,
                count: grp.count,
                rigid: node.is_rigid(),
            });
            if node.is_rigid() {
                let (p, q0, v0, w0) = ctx.rigid_pose_velocity(g);
                let x = Vector3::from_fn(|i, _| seed(p[i], o + i));
                let q = if SEED {
                    let dth = Vector3::from_fn(|i, _| seed(0.0, o + 3 + i));
                    Quat::from_unit(&q0).perturbed_left(&dth)
                } else {
                    Quat::from_unit(&q0)
                };
                let v = Vector3::from_fn(|i, _| seed(v0[i], n_dof + o + i));
                let w = Vector3::from_fn(|i, _| seed(w0[i], n_dof + o + 3 + i));
                rigid[g] = Some((x, q, q.to_matrix(), v, w));
            } else {
                let (q, v, _) = ctx.linear(g);
                k.lin_base[g] = lin_used;
                for i in 0..grp.count.min(MAX_LIN - lin_used) {
                    k.lin_q[lin_used + i] = seed(q[i], o + i);
                    k.lin_v[lin_used + i] = seed(v[i], n_dof + o + i);
                }
                lin_used += grp.count;
            }
        }
        for (mk, &mid) in layout.markers.iter().enumerate() {
            let m = &ctx.model().markers()[mid.0];
            k.markers[mk] = Some(match layout.marker_group[mk] {
                None => MarkerKin::ground(m.local.translation.vector, &m.local.rotation),
                Some(g) => {
                    let (x, q, r, v, w) = rigid[g].expect("marker group is a rigid node");
                    let s = &m.local.translation.vector;
                    let lever = if s.x == 0.0 && s.y == 0.0 && s.z == 0.0 {
                        Vector3::zeros()
                    } else {
                        r * s.map(T::cst)
                    };
                    // markers with body axes (the common case) share the node's rotation
                    let (qm, rm) = if m.local.rotation == nalgebra::UnitQuaternion::identity() {
                        (q, r)
                    } else {
                        let qm = q.mul(&Quat::from_unit(&m.local.rotation));
                        (qm, qm.to_matrix())
                    };
                    MarkerKin {
                        position: x + lever,
                        orientation: qm,
                        rotation: rm,
                        velocity: v + w.cross(&lever),
                        angular_velocity: w,
                        lever,
                        group: Some(g),
                    }
                }
            });
        }
        k
    }

    #[inline(never)]
    fn eval_dual<const N: usize>(&self, ctx: &ElementContext<'_>, out: &mut ElementOutput<'_>) {
        let layout = ctx.layout();
        let (n_dof, n_mult) = (layout.n_dof, layout.n_mult);
        let k = Self::kinematics::<Dual<N>, true>(ctx);
        let mut force = [Dual::<N>::constant(0.0); MAX_DOF];
        let mut phi = [Dual::<N>::constant(0.0); MAX_MULT];
        let mut co = ConnectorOut {
            force: &mut force[..n_dof],
            phi: &mut phi[..n_mult],
        };
        self.0.eval(&k, &mut co);
        for i in 0..n_dof {
            out.force[i] = co.force[i].re;
        }
        for m in 0..n_mult {
            out.phi[m] = co.phi[m].re;
        }
        let c = out.coeffs;
        let n = out.n;
        if let Some(jac) = out.jacobian.as_deref_mut() {
            for i in 0..n_dof {
                let e = &co.force[i].eps;
                for j in 0..n_dof {
                    jac[i + j * n] -= c.stiffness * e[j] + c.damping * e[n_dof + j];
                }
            }
            for m in 0..n_mult {
                let e = &co.phi[m].eps;
                for j in 0..n_dof {
                    // constraint rows: B; multiplier columns: B^T
                    jac[(n_dof + m) + j * n] += c.constraint * e[j];
                    jac[j + (n_dof + m) * n] += c.multiplier * e[j];
                }
            }
        }
    }
}

impl<C: Connector> Element for AutoDiff<C> {
    fn name(&self) -> &str {
        self.0.name()
    }
    fn kind(&self) -> &'static str {
        self.0.kind()
    }
    fn role(&self) -> Role {
        self.0.role()
    }
    fn params(&self) -> &[ParamInfo] {
        self.0.params()
    }
    fn param(&self, index: usize) -> f64 {
        self.0.param(index)
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Box<dyn Element>> {
        self.0
            .with_param(index, value)
            .map(|c| Box::new(AutoDiff(c)) as Box<dyn Element>)
    }
    fn connectivity(&self) -> Connectivity {
        Connectivity {
            markers: self.0.markers(),
            linear: self.0.linear(),
        }
    }
    fn n_multipliers(&self) -> usize {
        self.0.n_multipliers()
    }
    fn memory_len(&self) -> usize {
        self.0.memory_len()
    }
    fn validate(&self) -> Result<(), ElementError> {
        let too_many = |what, limit| Err(ElementError::TooMany { what, limit });
        if self.0.markers().len() > MAX_MARKERS {
            return too_many("markers", MAX_MARKERS);
        }
        if self.0.linear().iter().map(|l| l.2).sum::<usize>() > MAX_LIN {
            return too_many("linear coordinates", MAX_LIN);
        }
        if self.0.n_multipliers() > MAX_MULT {
            return too_many("constraint equations", MAX_MULT);
        }
        self.0.validate()
    }
    fn is_time_dependent(&self) -> bool {
        self.0.is_time_dependent()
    }
    fn init_memory(&self, ctx: &ElementContext<'_>, mem: &mut [f64]) {
        let k = Self::kinematics::<f64, false>(ctx);
        self.0.init_memory(&k, mem);
    }
    fn commit(&self, ctx: &ElementContext<'_>, mem: &mut [f64]) {
        let k = Self::kinematics::<f64, false>(ctx);
        self.0.commit(&k, mem);
    }
    fn outputs(&self, ctx: &ElementContext<'_>) -> Vec<Output> {
        let k = Self::kinematics::<f64, false>(ctx);
        self.0.outputs(&k)
    }
    fn check_initial(&self, ctx: &ElementContext<'_>) -> Result<(), ElementError> {
        let k = Self::kinematics::<f64, false>(ctx);
        self.0.check_initial(&k)
    }
    fn evaluate(&self, ctx: &ElementContext<'_>, out: &mut ElementOutput<'_>) {
        let n_dof = ctx.layout().n_dof;
        if out.jacobian.is_none() {
            // residual only: evaluate in f64 straight into the (zeroed) output
            let k = Self::kinematics::<f64, false>(ctx);
            let mut co = ConnectorOut {
                force: &mut *out.force,
                phi: &mut *out.phi,
            };
            self.0.eval(&k, &mut co);
            return;
        }
        match 2 * n_dof {
            0..=12 => self.eval_dual::<12>(ctx, out),
            13..=24 => self.eval_dual::<24>(ctx, out),
            25..=36 => self.eval_dual::<36>(ctx, out),
            37..=48 => self.eval_dual::<48>(ctx, out),
            _ => self.eval_dual::<72>(ctx, out),
        }
    }
}
