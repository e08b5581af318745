//! [`ModelSpec::to_builder`]: a validated spec into a [`ModelBuilder`].
//!
//! Every element frame is resolved to a global pose in the initial configuration and
//! attached to both bodies as two generated markers, `"<element>@<body>"`; bodies are
//! placed at their centres of mass with the link frame's axes. Gear meshes, quill shafts and
//! flexible bodies are built in `build_elements`.

use super::chock::Preloads;
use super::pose::x_to;
use super::validate::table;
use super::*;
use crate::elements::bushing::{
    BearingParams, Bushing, BushingForm, CouplingJointParams, IsolatorParams,
};
use crate::elements::constraint::fixed::FixedJoint;
use crate::elements::constraint::revolute::RevoluteJoint;
use crate::elements::constraint::speed::{SpeedConstraint, SpeedProfile};
use crate::elements::loads::{ConstantLoad, LoadFrame, SpeedTorque, TorqueLaw};
use crate::elements::torsional_spring::TorsionalSpring;
use crate::model::{Marker, ModelBuilder, RigidBody};
use crate::spec::mass_properties::{GeometryError, MassProperties};
use nalgebra::{Isometry3, Matrix3, Matrix6, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;

/// Why a builder is made: the model itself, or the rest model from which the chocked
/// preloads are computed (see the `chock` module).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Purpose {
    /// The model as described.
    Model,
    /// At rest under gravity, without loads, chocked bodies fixed to ground, free spins
    /// locked.
    Rest,
}

/// Global frames of the bodies: link frame and centre of mass.
pub(super) struct Frames {
    link: HashMap<String, Isometry3<f64>>,
    mass: HashMap<String, MassProperties>,
}

impl Frames {
    /// The global link frame of `body` (identity for ground).
    pub(super) fn link(&self, body: &str) -> Isometry3<f64> {
        self.link
            .get(body)
            .copied()
            .unwrap_or_else(Isometry3::identity)
    }
    /// The global pose of a frame `origin` given in `body`'s link frame.
    pub(super) fn frame(&self, body: &str, origin: &Pose) -> Isometry3<f64> {
        self.link(body) * origin.isometry()
    }
    /// Markers of a two-body element whose frame is `origin` in `parent`'s link frame.
    fn attach(
        &self,
        b: &mut ModelBuilder,
        element: &str,
        parent: &str,
        child: &str,
        origin: &Pose,
    ) -> (String, String) {
        attach_pair(b, element, parent, child, &self.frame(parent, origin))
    }
    /// Moment of inertia of `body` about the axis `axis` (unit, global) through its CM.
    pub(super) fn inertia_about(&self, body: &str, axis: &Vector3<f64>) -> f64 {
        let j = self
            .mass
            .get(body)
            .map(|m| m.inertia)
            .unwrap_or_else(Matrix3::zeros);
        let r = self.link(body).rotation.to_rotation_matrix().into_inner();
        axis.dot(&(r * j * r.transpose() * axis))
    }
    /// Global centre of mass of `body`.
    pub(super) fn com(&self, body: &str) -> Vector3<f64> {
        let c = self
            .mass
            .get(body)
            .map(|m| m.com)
            .unwrap_or_else(Vector3::zeros);
        (self.link(body) * nalgebra::Point3::from(c)).coords
    }
}

/// A marker name generated for element `element` on `body`.
pub fn marker_name(element: &str, body: &str) -> String {
    format!("{element}@{body}")
}

/// The element name a generated marker or helper element belongs to (the part before '@').
pub fn owner(name: &str) -> &str {
    name.split('@').next().unwrap_or(name)
}

/// A marker for `element` on `body` at the global `pose` (named `"<element>@<body>"`).
pub(super) fn attach_at(
    b: &mut ModelBuilder,
    element: &str,
    body: &str,
    pose: &Isometry3<f64>,
) -> String {
    attach(b, element, body, pose)
}

fn attach(b: &mut ModelBuilder, element: &str, body: &str, pose: &Isometry3<f64>) -> String {
    let name = marker_name(element, body);
    b.add_marker(Marker::new(&name, body).global_pose(*pose));
    name
}

/// Markers of a two-body element at `pose` (global): `(on parent, on child)`.
fn attach_pair(
    b: &mut ModelBuilder,
    element: &str,
    parent: &str,
    child: &str,
    pose: &Isometry3<f64>,
) -> (String, String) {
    (
        attach(b, element, parent, pose),
        attach(b, element, child, pose),
    )
}

fn matrix6(m: &Matrix6Spec) -> Matrix6<f64> {
    let e = m.entries();
    Matrix6::from_fn(|i, j| e[i][j])
}

impl ModelSpec {
    /// Validate the spec and turn it into a [`ModelBuilder`], ready to compile.
    ///
    /// Chocked mounts get their preloads from a static solution of the model at rest under
    /// gravity (see [`MountSpec::chocked`] and `scenarios/README.md`).
    ///
    /// ```
    /// use driveline::spec::*;
    /// let mut spec = ModelSpec::new("pair");
    /// for (name, x) in [("a", 0.0), ("b", 1.0)] {
    ///     spec.bodies.push(
    ///         BodySpec::new(name, MassSpec::Inertial(InertialSpec::new(5.0, [0.2, 0.1, 0.1])))
    ///             .at([x, 0.0, 0.0]),
    ///     );
    ///     spec.joints.push(JointSpec::revolute(&format!("j_{name}"), "ground", name, [1.0, 0.0, 0.0]));
    /// }
    /// spec.joints[1].origin = Pose::at([1.0, 0.0, 0.0]);
    /// spec.torsional_springs.push(TorsionalSpringSpec {
    ///     name: "k".into(), parent: "a".into(), child: "b".into(),
    ///     origin: Pose::default(), stiffness: 1e4, damping: 0.0,
    /// });
    /// let model = spec.to_builder()?.compile()?;
    /// assert_eq!(model.n_dof(), 12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn to_builder(&self) -> Result<ModelBuilder, SpecError> {
        if let Some(body) = self.chocked_bodies().first() {
            return Err(SpecError::ChockPending {
                body: body.to_string(),
            });
        }
        self.to_builder_with_preloads(&Preloads::new())
    }

    /// Mass properties of `body` in its link frame (from `<inertial>` or its geometry).
    pub fn mass_properties(&self, body: &BodySpec) -> Result<MassProperties, SpecError> {
        let err = |e: GeometryError| SpecError::MassProperties {
            body: body.name.clone(),
            reason: e.to_string(),
        };
        match &body.mass {
            MassSpec::Inertial(i) => {
                let j = &i.inertia;
                let local = Matrix3::new(
                    j.ixx, j.ixy, j.ixz, j.ixy, j.iyy, j.iyz, j.ixz, j.iyz, j.izz,
                );
                let mp = MassProperties {
                    mass: i.mass,
                    com: Vector3::zeros(),
                    inertia: local,
                };
                Ok(if i.origin.is_identity() {
                    mp
                } else {
                    mp.transformed(&i.origin.isometry())
                })
            }
            MassSpec::Geometry { density } => {
                let mut parts = Vec::new();
                for s in &body.collisions {
                    let mp = self.shape_mass(*density, &s.geometry).map_err(err)?;
                    parts.push(mp.transformed(&s.origin.isometry()));
                }
                Ok(MassProperties::sum(&parts))
            }
        }
    }

    fn shape_mass(&self, rho: f64, g: &GeometrySpec) -> Result<MassProperties, GeometryError> {
        match g {
            GeometrySpec::Box { size } => MassProperties::cuboid(rho, *size),
            GeometrySpec::Cylinder {
                radius,
                length,
                inner_radius,
            } => MassProperties::cylinder(rho, *radius, *inner_radius, *length),
            GeometrySpec::Sphere { radius } => MassProperties::sphere(rho, *radius),
            GeometrySpec::Mesh { filename, scale } => {
                let (mut v, t) = self.assets.mesh(filename).map_err(|e| match e {
                    AssetError::NotFound { file, looked_for } => GeometryError::Read {
                        path: file,
                        reason: format!("file not found (looked for {looked_for})"),
                    },
                    AssetError::Unreadable { file, reason } => {
                        GeometryError::Read { path: file, reason }
                    }
                    other => GeometryError::Read {
                        path: filename.clone(),
                        reason: other.to_string(),
                    },
                })?;
                for p in &mut v {
                    for k in 0..3 {
                        p[k] *= scale[k];
                    }
                }
                // a mirroring scale turns the faces inside out: keep the outward winding
                let t = if scale.iter().product::<f64>() < 0.0 {
                    t.iter().map(|f| [f[0], f[2], f[1]]).collect()
                } else {
                    t
                };
                MassProperties::mesh(rho, filename, &v, &t)
            }
        }
    }

    pub(super) fn frames(&self) -> Result<Frames, SpecError> {
        let mut f = Frames {
            link: HashMap::new(),
            mass: HashMap::new(),
        };
        for b in &self.bodies {
            f.link.insert(b.name.clone(), b.pose.isometry());
            f.mass.insert(b.name.clone(), self.mass_properties(b)?);
        }
        // quill shafts with split mass: half of the tube to each end body (the half next to
        // it), as the paper does (the reduction-gear paper, section 3.2)
        for q in self.quill_shafts.iter().filter(|q| q.split_mass) {
            let a = f.frame(&q.parent, &q.origin);
            let axis = a.rotation * Vector3::x();
            let half = MassProperties::cylinder(
                q.density,
                0.5 * q.outer_diameter,
                0.5 * q.inner_diameter,
                0.5 * q.length,
            )
            .map_err(|e| SpecError::MassProperties {
                body: q.parent.clone(),
                reason: format!("quill shaft '{}': {e}", q.name),
            })?;
            // the cylinder's axis is z: turn it onto the beam axis
            let turn =
                UnitQuaternion::rotation_between(&Vector3::z(), &axis).unwrap_or_else(|| {
                    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
                });
            let start = a.translation.vector;
            for (body, centre) in [
                (&q.parent, start + axis * (0.25 * q.length)),
                (&q.child, start + axis * (0.75 * q.length)),
            ] {
                let local = f.link(body).inverse()
                    * Isometry3::from_parts(Translation3::from(centre), turn);
                if let Some(mp) = f.mass.get_mut(body.as_str()) {
                    *mp = MassProperties::sum(&[*mp, half.transformed(&local)]);
                }
            }
        }
        Ok(f)
    }

    /// The builder for `purpose`; `preloads` of chocked mounts (ignored for the chock
    /// model, which has no chocked mounts).
    pub(super) fn builder_for(
        &self,
        purpose: Purpose,
        preloads: &Preloads,
    ) -> Result<ModelBuilder, SpecError> {
        let fr = self.frames()?;
        let at_rest = purpose == Purpose::Rest;
        let mut b = ModelBuilder::new();
        b.gravity(self.gravity);
        for body in &self.bodies {
            let mp = &fr.mass[&body.name];
            let link = fr.link(&body.name);
            let mut rb = RigidBody::new(&body.name)
                .mass(mp.mass)
                .inertia(mp.inertia)
                .position(fr.com(&body.name).into())
                .orientation(link.rotation);
            if !at_rest {
                rb = rb
                    .velocity(body.velocity)
                    .angular_velocity(body.angular_velocity);
            }
            b.add_body(rb);
        }
        for m in &self.markers {
            b.add_marker(Marker::new(&m.name, &m.body).global_pose(fr.frame(&m.body, &m.origin)));
        }
        // Free-spin connections get a torsional lock in the chock model (the static solve
        // needs every DOF held; at rest the locks carry no torque).
        let mut locks: Vec<(String, String, String, usize)> = Vec::new();
        for j in &self.joints {
            let mut pose = fr.frame(&j.parent, &j.origin);
            if j.kind == JointKind::Revolute {
                pose.rotation *= x_to(&Vector3::from(j.axis));
            }
            let (a, c) = attach_pair(&mut b, &j.name, &j.parent, &j.child, &pose);
            match j.kind {
                JointKind::Fixed => b.add_connector(FixedJoint::new(&j.name, &a, &c)),
                JointKind::Revolute => {
                    locks.push((j.name.clone(), a.clone(), c.clone(), 0));
                    b.add_connector(RevoluteJoint::new(&j.name, &a, &c))
                }
            };
        }
        for kind in ElementKind::ALL {
            self.add_kind(&mut b, &fr, kind, purpose, preloads, &mut locks)?;
        }
        if at_rest {
            super::chock::add_constraints(&mut b, &fr, self, &locks);
        }
        Ok(b)
    }

    /// Add the elements of kind `kind` (free spins to lock at rest into `locks`).
    fn add_kind(
        &self,
        b: &mut ModelBuilder,
        fr: &Frames,
        kind: ElementKind,
        purpose: Purpose,
        preloads: &Preloads,
        locks: &mut Vec<(String, String, String, usize)>,
    ) -> Result<(), SpecError> {
        let at_rest = purpose == Purpose::Rest;
        match kind {
            ElementKind::Bushing => {
                for s in &self.bushings {
                    add_bushing(b, fr, s, locks)?;
                }
            }
            ElementKind::Bearing => {
                for s in &self.bearings {
                    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
                    locks.push((s.name.clone(), a.clone(), c.clone(), 0));
                    b.add_connector(Bushing::bearing(&s.name, &a, &c, s.params()));
                }
            }
            ElementKind::TorsionalSpring => {
                for s in &self.torsional_springs {
                    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
                    b.add_connector(TorsionalSpring::new(
                        &s.name,
                        &a,
                        &c,
                        s.stiffness,
                        s.damping,
                    ));
                }
            }
            ElementKind::PrescribedSpeed => {
                for s in &self.prescribed_speeds {
                    add_prescribed_speed(b, fr, s)?;
                }
            }
            ElementKind::Load => {
                if !at_rest {
                    for l in &self.loads {
                        self.add_load(b, fr, l)?;
                    }
                }
            }
            ElementKind::Mount => {
                for m in &self.mounts {
                    if m.chocked && at_rest {
                        continue;
                    }
                    let pose = mount_frame(fr, m);
                    let (g, c) = attach_pair(b, &m.name, GROUND, &m.body, &pose);
                    let preload = preloads.get(&m.name).copied().unwrap_or([0.0; 6]);
                    b.add_connector(
                        Bushing::isolator(&m.name, &g, &c, m.params()).preload(preload),
                    );
                }
            }
            ElementKind::CouplingJoint => {
                for s in &self.coupling_joints {
                    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
                    locks.push((s.name.clone(), a.clone(), c.clone(), 0));
                    b.add_connector(Bushing::coupling_joint(&s.name, &a, &c, s.params()));
                }
            }
            ElementKind::Coupling => {
                for s in &self.couplings {
                    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
                    super::build_couplings::add_coupling(b, s, &a, &c)?;
                }
            }
            ElementKind::BallBearing => {
                for s in &self.ball_bearings {
                    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
                    // the spin is free: the chock model locks it like a bearing's
                    locks.push((s.name.clone(), a.clone(), c.clone(), 0));
                    super::build_couplings::add_ball_bearing(b, s, &a, &c)?;
                }
            }
            ElementKind::GearMesh => {
                for g in &self.gear_meshes {
                    super::build_elements::gear_mesh(b, fr, self, g)?;
                }
            }
            ElementKind::QuillShaft => {
                for q in &self.quill_shafts {
                    super::build_elements::quill_shaft(b, fr, q)?;
                }
            }
            ElementKind::FlexibleBody => {
                for f in &self.flexible_bodies {
                    super::build_elements::flexible_body(b, self, f, at_rest)?;
                }
            }
        }
        Ok(())
    }

    fn add_load(&self, b: &mut ModelBuilder, fr: &Frames, l: &LoadSpec) -> Result<(), SpecError> {
        let pose = fr.frame(&l.body, &l.origin);
        match &l.kind {
            LoadKind::Constant {
                force,
                torque,
                frame,
            } => {
                let m = attach(b, &l.name, &l.body, &pose);
                let lf = match frame {
                    LoadFrameSpec::Global => LoadFrame::Global,
                    LoadFrameSpec::Local => LoadFrame::Marker,
                };
                // The engine's constant load is a force or a torque: a load with both
                // becomes two elements, the torque one named "<load>@torque".
                let has_torque = torque.iter().any(|v| *v != 0.0);
                let has_force = force.iter().any(|v| *v != 0.0);
                if has_force || !has_torque {
                    b.add_connector(ConstantLoad::force(&l.name, &m, *force, lf));
                }
                if has_torque {
                    let name = if has_force {
                        format!("{}@torque", l.name)
                    } else {
                        l.name.clone()
                    };
                    b.add_connector(ConstantLoad::torque(&name, &m, *torque, lf));
                }
            }
            LoadKind::SpeedTorque { reference, law } => {
                let (m, r) = attach_pair(b, &l.name, &l.body, reference, &pose);
                let law = match law {
                    TorqueLawSpec::Propeller { p_max, w_max, .. } => TorqueLaw::Propeller {
                        p_max: *p_max,
                        w_max: *w_max,
                    },
                    TorqueLawSpec::Quadratic { t0, w0 } => {
                        TorqueLaw::Quadratic { t0: *t0, w0: *w0 }
                    }
                    TorqueLawSpec::Linear { c } => TorqueLaw::Linear { c: *c },
                    TorqueLawSpec::Table { speed, torque } => {
                        TorqueLaw::Table(table("load", &l.name, "torque table", speed, torque)?)
                    }
                };
                b.add_connector(SpeedTorque::new(&l.name, &m, &r, law));
            }
        }
        Ok(())
    }
}

/// A bushing (its free spin, if any, locked at rest).
fn add_bushing(
    b: &mut ModelBuilder,
    fr: &Frames,
    s: &BushingSpec,
    locks: &mut Vec<(String, String, String, usize)>,
) -> Result<(), SpecError> {
    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
    let mut e = Bushing::new(&s.name, &a, &c)
        .stiffness(matrix6(&s.stiffness))
        .damping(matrix6(&s.damping))
        .preload(s.preload);
    if let Some(axis) = s.free_spin {
        e = e.free_spin(axis.index());
        locks.push((s.name.clone(), a.clone(), c.clone(), axis.index()));
    }
    for cv in &s.curves {
        e = e.table(
            cv.dof,
            table("bushing", &s.name, "curve", &cv.deflection, &cv.force)?,
        );
    }
    b.add_connector(e);
    Ok(())
}

/// A prescribed speed, constant or tabulated.
fn add_prescribed_speed(
    b: &mut ModelBuilder,
    fr: &Frames,
    s: &PrescribedSpeedSpec,
) -> Result<(), SpecError> {
    let (a, c) = fr.attach(b, &s.name, &s.parent, &s.child, &s.origin);
    let profile = match &s.profile {
        SpeedProfileSpec::Constant(w) => SpeedProfile::Constant(*w),
        SpeedProfileSpec::Table { time, speed } => SpeedProfile::Table(table(
            "prescribed_speed",
            &s.name,
            "speed table",
            time,
            speed,
        )?),
    };
    b.add_connector(SpeedConstraint::new(&s.name, &a, &c, profile));
    Ok(())
}

/// Global frame of a mount: at its position on the body, x along its axis.
pub(super) fn mount_frame(fr: &Frames, m: &MountSpec) -> Isometry3<f64> {
    let local = Isometry3::from_parts(
        Translation3::from(Vector3::from(m.position)),
        x_to(&Vector3::from(m.axis)),
    );
    fr.link(&m.body) * local
}

/// Stiffness and damping diagonals of a mount (isolator frame, x = axis): translational
/// only, `[K_a, K_r, K_r, 0, 0, 0]` (the element's own formula, [`BushingForm::diagonals`]).
pub(super) fn mount_coefficients(m: &MountSpec) -> ([f64; 6], [f64; 6]) {
    diagonals(BushingForm::Isolator(m.params()))
}

/// Bushing diagonals of a coupling joint (reduction-gear paper, section 3.3): two bending
/// springs `K_bend` a distance `L` apart in series with the axial spring give
/// `[K_ax, K_bend/(2 L^2), K_bend/(2 L^2), 0, K_bend/2, K_bend/2]`, free in torsion.
pub fn coupling_coefficients(c: &CouplingJointSpec) -> ([f64; 6], [f64; 6]) {
    diagonals(BushingForm::CouplingJoint(c.params()))
}

fn diagonals(form: BushingForm) -> ([f64; 6], [f64; 6]) {
    form.diagonals().unwrap_or(([0.0; 6], [0.0; 6]))
}

impl BearingSpec {
    /// The bearing's element parameters.
    pub fn params(&self) -> BearingParams {
        BearingParams {
            radial_stiffness: self.radial_stiffness,
            axial_stiffness: self.axial_stiffness,
            radial_damping: self.radial_damping,
            axial_damping: self.axial_damping,
            tilt_stiffness: self.tilt_stiffness,
            tilt_damping: self.tilt_damping,
        }
    }
}

impl MountSpec {
    /// The isolator's element parameters.
    pub fn params(&self) -> IsolatorParams {
        IsolatorParams {
            axial_stiffness: self.axial_stiffness,
            radial_stiffness: self.radial_stiffness,
            damping: self.damping,
        }
    }
}

impl CouplingJointSpec {
    /// The coupling joint's element parameters.
    pub fn params(&self) -> CouplingJointParams {
        CouplingJointParams {
            axial_stiffness: self.axial_stiffness,
            bending_stiffness: self.bending_stiffness,
            length: self.length,
            translational_damping: self.translational_damping,
            rotational_damping: self.rotational_damping,
        }
    }
}
