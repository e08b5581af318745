//! Checks of a spec that the engine cannot make: names and references, positive
//! stiffnesses of bearings, mounts and couplings, tables, analysis settings (gear meshes and
//! flexible bodies: `validate_pending`; unit warnings: `warnings`).
//! Mass, inertia, finiteness and element parameters the engine validates itself when the
//! model compiles (its errors name the item too).

use super::*;
use crate::math::table::Table;
use nalgebra::Vector3;
use std::collections::HashMap;

pub(super) type R = Result<(), SpecError>;

pub(super) fn invalid(kind: &'static str, item: &str, reason: String) -> SpecError {
    SpecError::Invalid {
        kind,
        item: item.into(),
        reason,
    }
}

/// `v > 0` and finite.
pub(super) fn pos(kind: &'static str, item: &str, what: &str, v: f64) -> R {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(kind, item, format!("{what} must be > 0, got {v}")))
    }
}

/// `v >= 0` and finite.
pub(super) fn nonneg(kind: &'static str, item: &str, what: &str, v: f64) -> R {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(kind, item, format!("{what} must be >= 0, got {v}")))
    }
}

fn nonzero_axis(kind: &'static str, item: &str, what: &str, a: &[f64; 3]) -> R {
    let v = Vector3::from(*a);
    if v.iter().all(|x| x.is_finite()) && v.norm() > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            kind,
            item,
            format!("{what} must be a non-zero vector, got {a:?}"),
        ))
    }
}

/// A piecewise-linear table, or an error naming the item and which table.
pub(super) fn table(
    kind: &'static str,
    item: &str,
    what: &str,
    x: &[f64],
    y: &[f64],
) -> Result<Table, SpecError> {
    Table::new(x.to_vec(), y.to_vec()).map_err(|e| invalid(kind, item, format!("{what}: {e}")))
}

pub(super) struct Names<'a> {
    pub kinds: HashMap<&'a str, &'static str>,
    pub bodies: HashMap<&'a str, &'a BodySpec>,
}

impl<'a> Names<'a> {
    fn add(&mut self, kind: &'static str, name: &'a str) -> R {
        if name.trim().is_empty() {
            return Err(invalid(kind, name, "the name is empty".into()));
        }
        if name == GROUND {
            return Err(SpecError::DuplicateName {
                kind,
                name: name.into(),
                first: "reserved name (the fixed frame)",
            });
        }
        if name.contains('@') {
            return Err(invalid(
                kind,
                name,
                "names may not contain '@' (reserved for generated markers)".into(),
            ));
        }
        if let Some(first) = self.kinds.insert(name, kind) {
            return Err(SpecError::DuplicateName {
                kind,
                name: name.into(),
                first,
            });
        }
        Ok(())
    }

    /// `name` must be a body, or ground when `ground_ok`.
    pub fn body(&self, kind: &'static str, item: &str, name: &str, ground_ok: bool) -> R {
        if (ground_ok && name == GROUND) || self.bodies.contains_key(name) {
            Ok(())
        } else if name == GROUND {
            Err(invalid(
                kind,
                item,
                "this end cannot be ground (it must be a body)".into(),
            ))
        } else {
            Err(SpecError::UnknownReference {
                kind,
                item: item.into(),
                what: "body",
                name: name.into(),
            })
        }
    }

    pub(super) fn pair(&self, kind: &'static str, item: &str, parent: &str, child: &str) -> R {
        self.body(kind, item, parent, true)?;
        self.body(kind, item, child, true)?;
        if parent == child {
            return Err(invalid(
                kind,
                item,
                format!("parent and child are the same body '{parent}'"),
            ));
        }
        Ok(())
    }

    /// A marker name: a user marker, a body (its centre of mass) or ground.
    fn marker(&self, kind: &'static str, item: &str, name: &str) -> R {
        match self.kinds.get(name) {
            Some(&"marker") | Some(&"body") => Ok(()),
            _ if name == GROUND => Ok(()),
            _ => Err(SpecError::UnknownReference {
                kind,
                item: item.into(),
                what: "marker",
                name: name.into(),
            }),
        }
    }
}

impl ModelSpec {
    /// Check names, references and the values the engine does not check (see the module
    /// documentation of [`super`]).
    pub fn validate(&self) -> Result<(), SpecError> {
        let mut n = Names {
            kinds: HashMap::new(),
            bodies: HashMap::new(),
        };
        for b in &self.bodies {
            n.add("body", &b.name)?;
            n.bodies.insert(&b.name, b);
        }
        for m in &self.markers {
            n.add("marker", &m.name)?;
        }
        self.register_elements(&mut n)?;
        self.check_bodies()?;
        for m in &self.markers {
            n.body("marker", &m.name, &m.body, true)?;
        }
        for j in &self.joints {
            n.pair("joint", &j.name, &j.parent, &j.child)?;
            n.body("joint", &j.name, &j.child, false)?;
            if j.kind == JointKind::Revolute {
                nonzero_axis("joint", &j.name, "axis", &j.axis)?;
            }
        }
        for b in &self.bushings {
            self.check_bushing(&n, b)?;
        }
        for b in &self.bearings {
            let k = "bearing";
            n.pair(k, &b.name, &b.parent, &b.child)?;
            pos(k, &b.name, "radial_stiffness", b.radial_stiffness)?;
            for (w, v) in [
                ("axial_stiffness", b.axial_stiffness),
                ("radial_damping", b.radial_damping),
                ("axial_damping", b.axial_damping),
                ("tilt_stiffness", b.tilt_stiffness),
                ("tilt_damping", b.tilt_damping),
            ] {
                nonneg(k, &b.name, w, v)?;
            }
        }
        for s in &self.torsional_springs {
            let k = "torsional_spring";
            n.pair(k, &s.name, &s.parent, &s.child)?;
            nonneg(k, &s.name, "stiffness", s.stiffness)?;
            nonneg(k, &s.name, "damping", s.damping)?;
            if s.stiffness == 0.0 && s.damping == 0.0 {
                return Err(invalid(
                    k,
                    &s.name,
                    "stiffness and damping are both zero".into(),
                ));
            }
        }
        for s in &self.prescribed_speeds {
            n.pair("prescribed_speed", &s.name, &s.parent, &s.child)?;
            if let SpeedProfileSpec::Table { time, speed } = &s.profile {
                table("prescribed_speed", &s.name, "speed table", time, speed)?;
            }
        }
        for l in &self.loads {
            n.body("load", &l.name, &l.body, false)?;
            if let LoadKind::SpeedTorque { reference, law } = &l.kind {
                n.body("load", &l.name, reference, true)?;
                if reference == &l.body {
                    return Err(invalid(
                        "load",
                        &l.name,
                        "reference is the loaded body".into(),
                    ));
                }
                if let TorqueLawSpec::Table { speed, torque } = law {
                    table("load", &l.name, "torque table", speed, torque)?;
                }
            }
        }
        for m in &self.mounts {
            self.check_mount(&n, m)?;
        }
        for c in &self.coupling_joints {
            self.check_coupling(&n, c)?;
        }
        self.check_couplings(&n)?;
        for g in &self.gear_meshes {
            self.check_gear_mesh(&n, g)?;
        }
        for q in &self.quill_shafts {
            let k = "quill_shaft";
            n.pair(k, &q.name, &q.parent, &q.child)?;
            for (w, v) in [
                ("length", q.length),
                ("outer_diameter", q.outer_diameter),
                ("youngs_modulus", q.youngs_modulus),
                ("shear_modulus", q.shear_modulus),
                ("density", q.density),
            ] {
                pos(k, &q.name, w, v)?;
            }
            bore(k, &q.name, q.inner_diameter, q.outer_diameter)?;
            nonneg(k, &q.name, "damping_time", q.damping_time)?;
        }
        for f in &self.flexible_bodies {
            self.check_flexible(&n, f)?;
        }
        self.check_analysis()?;
        for (i, o) in self.outputs.iter().enumerate() {
            let item = format!("output {}", i + 1);
            match o {
                OutputSpec::Speed { body, axis } => {
                    n.body("output", &item, body, false)?;
                    nonzero_axis("output", &item, "axis", axis)?;
                }
                OutputSpec::Position { body, .. } => n.body("output", &item, body, false)?,
                OutputSpec::SpinAngle { a, b } => {
                    n.marker("output", &item, a)?;
                    n.marker("output", &item, b)?;
                }
                OutputSpec::Element { element, .. } => match n.kinds.get(element.as_str()) {
                    Some(k) if *k != "marker" => {}
                    _ => {
                        return Err(SpecError::UnknownReference {
                            kind: "output",
                            item,
                            what: "element",
                            name: element.clone(),
                        });
                    }
                },
            }
        }
        Ok(())
    }

    fn register_elements<'a>(&'a self, n: &mut Names<'a>) -> R {
        let groups: [(&'static str, Vec<&'a str>); 13] = [
            (
                "coupling",
                self.couplings.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "ball_bearing",
                self.ball_bearings.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "joint",
                self.joints.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "bushing",
                self.bushings.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "bearing",
                self.bearings.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "torsional_spring",
                self.torsional_springs
                    .iter()
                    .map(|x| x.name.as_str())
                    .collect(),
            ),
            (
                "prescribed_speed",
                self.prescribed_speeds
                    .iter()
                    .map(|x| x.name.as_str())
                    .collect(),
            ),
            ("load", self.loads.iter().map(|x| x.name.as_str()).collect()),
            (
                "mount",
                self.mounts.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "coupling_joint",
                self.coupling_joints
                    .iter()
                    .map(|x| x.name.as_str())
                    .collect(),
            ),
            (
                "gear_mesh",
                self.gear_meshes.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "quill_shaft",
                self.quill_shafts.iter().map(|x| x.name.as_str()).collect(),
            ),
            (
                "flexible_body",
                self.flexible_bodies
                    .iter()
                    .map(|x| x.name.as_str())
                    .collect(),
            ),
        ];
        for (kind, names) in groups {
            for name in names {
                n.add(kind, name)?;
            }
        }
        for f in &self.flexible_bodies {
            for i in &f.interfaces {
                n.add("interface", &i.name)?;
            }
            for s in &f.supports {
                n.add("support", &s.name)?;
            }
            if let FlexModelSpec::BeamLine { point_masses, .. } = &f.model {
                for p in point_masses {
                    n.add("point_mass", &p.name)?;
                }
            }
        }
        Ok(())
    }

    fn check_bodies(&self) -> R {
        for b in &self.bodies {
            if let MassSpec::Geometry { density } = b.mass {
                pos("body", &b.name, "density", density)?;
                if b.collisions.is_empty() {
                    return Err(invalid(
                        "body",
                        &b.name,
                        "mass from geometry needs at least one collision shape".into(),
                    ));
                }
            }
        }
        Ok(())
    }

    fn check_bushing(&self, n: &Names<'_>, b: &BushingSpec) -> R {
        let k = "bushing";
        n.pair(k, &b.name, &b.parent, &b.child)?;
        let stiff = b.stiffness.entries();
        let damp = b.damping.entries();
        let any = |m: &[[f64; 6]; 6]| m.iter().flatten().any(|v| *v != 0.0);
        if !any(&stiff) && !any(&damp) && b.curves.is_empty() {
            return Err(invalid(
                k,
                &b.name,
                "has neither stiffness nor damping".into(),
            ));
        }
        for (i, c) in b.curves.iter().enumerate() {
            if c.dof > 5 {
                return Err(invalid(
                    k,
                    &b.name,
                    format!("curve {}: direction must be 0..5, got {}", i + 1, c.dof),
                ));
            }
            table(
                k,
                &b.name,
                &format!("curve {}", i + 1),
                &c.deflection,
                &c.force,
            )?;
        }
        Ok(())
    }

    fn check_mount(&self, n: &Names<'_>, m: &MountSpec) -> R {
        let k = "mount";
        n.body(k, &m.name, &m.body, false)?;
        nonzero_axis(k, &m.name, "axis", &m.axis)?;
        pos(k, &m.name, "axial_stiffness", m.axial_stiffness)?;
        pos(k, &m.name, "radial_stiffness", m.radial_stiffness)?;
        match m.damping {
            MountDampingSpec::Coefficients { axial, radial } => {
                nonneg(k, &m.name, "axial_damping", axial)?;
                nonneg(k, &m.name, "radial_damping", radial)
            }
            MountDampingSpec::Time(t) => nonneg(k, &m.name, "damping_time", t),
        }
    }

    fn check_coupling(&self, n: &Names<'_>, c: &CouplingJointSpec) -> R {
        let k = "coupling_joint";
        n.pair(k, &c.name, &c.parent, &c.child)?;
        pos(k, &c.name, "axial_stiffness", c.axial_stiffness)?;
        pos(k, &c.name, "bending_stiffness", c.bending_stiffness)?;
        pos(k, &c.name, "length", c.length)?;
        nonneg(k, &c.name, "translational_damping", c.translational_damping)?;
        nonneg(k, &c.name, "rotational_damping", c.rotational_damping)?;
        if let Some(l) = &c.limits {
            if !(l.dx_min.is_finite() && l.dx_max.is_finite() && l.dx_min <= l.dx_max) {
                return Err(invalid(
                    k,
                    &c.name,
                    format!(
                        "misalignment limits need dx_min <= dx_max, got {} and {}",
                        l.dx_min, l.dx_max
                    ),
                ));
            }
            for (w, v) in [
                ("dy", l.dy),
                ("dz", l.dz),
                ("theta_y", l.theta_y),
                ("theta_z", l.theta_z),
            ] {
                nonneg(k, &c.name, w, v)?;
            }
        }
        Ok(())
    }

    fn check_analysis(&self) -> R {
        let a = &self.analysis;
        let k = "analysis";
        pos(k, k, "step", a.step)?;
        pos(k, k, "end_time", a.end_time)?;
        nonneg(k, k, "output_interval", a.output_interval)?;
        if !(0.0..=1.0).contains(&a.rho_inf) {
            return Err(invalid(
                k,
                k,
                format!("rho_inf must be in [0, 1], got {}", a.rho_inf),
            ));
        }
        for (w, v) in [
            ("settle_window", a.settle_window),
            ("settle_tolerance", a.settle_tolerance),
            ("average_window", a.average_window),
            ("steady_tolerance", a.steady_tolerance),
        ] {
            if let Some(v) = v {
                pos(k, k, w, v)?;
            }
        }
        Ok(())
    }
}

pub(super) fn bore(kind: &'static str, item: &str, inner: f64, outer: f64) -> R {
    if inner.is_finite() && inner >= 0.0 && inner < outer {
        Ok(())
    } else {
        Err(invalid(
            kind,
            item,
            format!("inner_diameter must be in [0, outer_diameter = {outer}), got {inner}"),
        ))
    }
}
