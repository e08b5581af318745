//! [`ModelSpec`] to scenario XML, in plain SI numbers written in their shortest round-trip
//! form, so that reading the result gives an equal spec.
//!
//! Bodies are placed by their URDF joints where a fixed or revolute joint reproduces the
//! body's pose exactly (as it does for every spec read from a file); any other body gets a
//! `floating` joint from ground with its global pose, and joints that cannot place their
//! child are written as `<loop_joint>` extension elements.

use super::units::{fmt, fmt_all};
use crate::spec::*;
use std::collections::HashSet;

/// An XML attribute value, escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One element: tag, attributes, children.
pub(super) struct X {
    tag: &'static str,
    attrs: Vec<(&'static str, String)>,
    kids: Vec<X>,
}

impl X {
    pub(super) fn new(tag: &'static str) -> Self {
        Self {
            tag,
            attrs: Vec::new(),
            kids: Vec::new(),
        }
    }
    pub(super) fn a(mut self, name: &'static str, v: impl Into<String>) -> Self {
        self.attrs.push((name, v.into()));
        self
    }
    pub(super) fn n(self, name: &'static str, v: f64) -> Self {
        self.a(name, fmt(v))
    }
    pub(super) fn v(self, name: &'static str, v: &[f64]) -> Self {
        self.a(name, fmt_all(v))
    }
    /// Attribute only when non-zero.
    pub(super) fn nz(self, name: &'static str, v: f64) -> Self {
        if v != 0.0 { self.n(name, v) } else { self }
    }
    pub(super) fn k(mut self, x: X) -> Self {
        self.kids.push(x);
        self
    }
    pub(super) fn origin(self, p: &Pose) -> Self {
        if p.is_identity() {
            self
        } else {
            self.k(X::new("origin").v("xyz", &p.xyz).v("rpy", &p.rpy))
        }
    }
    fn render(&self, depth: usize, out: &mut String) {
        let pad = "  ".repeat(depth);
        out.push_str(&format!("{pad}<{}", self.tag));
        for (k, v) in &self.attrs {
            out.push_str(&format!(" {k}=\"{}\"", esc(v)));
        }
        if self.kids.is_empty() {
            out.push_str("/>\n");
        } else {
            out.push_str(">\n");
            for k in &self.kids {
                k.render(depth + 1, out);
            }
            out.push_str(&format!("{pad}</{}>\n", self.tag));
        }
    }
}

pub(super) fn six(tag: &'static str, v: &[f64; 6]) -> X {
    let names = ["x", "y", "z", "rx", "ry", "rz"];
    names
        .iter()
        .zip(v)
        .fold(X::new(tag), |x, (n, v)| x.n(n, *v))
}

fn geometry(g: &GeometrySpec) -> X {
    let shape = match g {
        GeometrySpec::Box { size } => X::new("box").v("size", size),
        GeometrySpec::Cylinder {
            radius,
            length,
            inner_radius,
        } => X::new("cylinder")
            .n("radius", *radius)
            .n("length", *length)
            .nz("inner_radius", *inner_radius),
        GeometrySpec::Sphere { radius } => X::new("sphere").n("radius", *radius),
        GeometrySpec::Mesh { filename, scale } => {
            let m = X::new("mesh").a("filename", filename.clone());
            if *scale == [1.0; 3] {
                m
            } else {
                m.v("scale", scale)
            }
        }
    };
    X::new("geometry").k(shape)
}

fn shape(tag: &'static str, s: &ShapeSpec) -> X {
    let mut x = X::new(tag);
    if let Some(n) = &s.name {
        x = x.a("name", n.clone());
    }
    x.origin(&s.origin).k(geometry(&s.geometry))
}

fn material(m: &MaterialSpec) -> X {
    let x = X::new("material").a("name", m.name.clone());
    match &m.rgba {
        Some(c) => x.k(X::new("color").v("rgba", c)),
        None => x,
    }
}

fn link(b: &BodySpec) -> X {
    let mut x = X::new("link").a("name", b.name.clone());
    x = match &b.mass {
        MassSpec::Inertial(i) => {
            let j = &i.inertia;
            x.k(X::new("inertial")
                .origin(&i.origin)
                .k(X::new("mass").n("value", i.mass))
                .k(X::new("inertia")
                    .n("ixx", j.ixx)
                    .n("ixy", j.ixy)
                    .n("ixz", j.ixz)
                    .n("iyy", j.iyy)
                    .n("iyz", j.iyz)
                    .n("izz", j.izz)))
        }
        MassSpec::Geometry { density } => x.k(X::new("density").n("value", *density)),
    };
    for v in &b.visuals {
        let mut e = shape("visual", &v.shape);
        if let Some(m) = &v.material {
            e = e.k(material(m));
        }
        x = x.k(e);
    }
    for c in &b.collisions {
        x = x.k(shape("collision", c));
    }
    x
}

fn joint_element(tag: &'static str, j: &JointSpec) -> X {
    let kind = match j.kind {
        JointKind::Fixed => "fixed",
        JointKind::Revolute => "continuous",
    };
    let x = X::new(tag).a("name", j.name.clone()).a("type", kind);
    if tag == "joint" {
        x.origin(&j.origin)
            .k(X::new("parent").a("link", j.parent.clone()))
            .k(X::new("child").a("link", j.child.clone()))
            .k(X::new("axis").v("xyz", &j.axis))
    } else {
        x.a("parent", j.parent.clone())
            .a("child", j.child.clone())
            .v("axis", &j.axis)
            .origin(&j.origin)
    }
}

/// Placing joints (URDF), floating joints, and loop joints.
fn joints(spec: &ModelSpec) -> Vec<X> {
    let pose_of = |name: &str| -> Option<Pose> {
        if name == GROUND {
            Some(Pose::default())
        } else {
            spec.bodies.iter().find(|b| b.name == name).map(|b| b.pose)
        }
    };
    let mut placed: HashSet<&str> = HashSet::from([GROUND]);
    let mut placing: Vec<Option<usize>> = vec![None; spec.bodies.len()];
    let mut used = vec![false; spec.joints.len()];
    loop {
        let mut progress = false;
        for (bi, b) in spec.bodies.iter().enumerate() {
            if placed.contains(b.name.as_str()) {
                continue;
            }
            let found = spec.joints.iter().enumerate().find(|(k, j)| {
                !used[*k]
                    && j.child == b.name
                    && placed.contains(j.parent.as_str())
                    && pose_of(&j.parent).map(|p| p.compose(&j.origin)) == Some(b.pose)
            });
            if let Some((k, _)) = found {
                used[k] = true;
                placing[bi] = Some(k);
                placed.insert(&b.name);
                progress = true;
            }
        }
        if !progress {
            break;
        }
    }
    let mut names: HashSet<String> = spec.bodies.iter().map(|b| b.name.clone()).collect();
    names.extend(spec.joints.iter().map(|j| j.name.clone()));
    let mut out = Vec::new();
    for (bi, b) in spec.bodies.iter().enumerate() {
        match placing[bi] {
            Some(_) => {}
            None => {
                let mut name = format!("{}_floating", b.name);
                let mut i = 1;
                while names.contains(&name) {
                    i += 1;
                    name = format!("{}_floating{i}", b.name);
                }
                names.insert(name.clone());
                out.push(
                    X::new("joint")
                        .a("name", name)
                        .a("type", "floating")
                        .origin(&b.pose)
                        .k(X::new("parent").a("link", GROUND))
                        .k(X::new("child").a("link", b.name.clone())),
                );
            }
        }
    }
    // in spec order (the reader keeps document order across both kinds)
    for (k, j) in spec.joints.iter().enumerate() {
        out.push(joint_element(
            if used[k] { "joint" } else { "loop_joint" },
            j,
        ));
    }
    out
}

fn two(tag: &'static str, name: &str, parent: &str, child: &str) -> X {
    X::new(tag)
        .a("name", name)
        .a("parent", parent)
        .a("child", child)
}

fn elements(spec: &ModelSpec) -> Vec<X> {
    let mut out = Vec::new();
    for m in &spec.markers {
        out.push(
            X::new("marker")
                .a("name", m.name.clone())
                .a("link", m.body.clone())
                .origin(&m.origin),
        );
    }
    for b in &spec.bodies {
        if b.velocity != [0.0; 3] || b.angular_velocity != [0.0; 3] {
            out.push(
                X::new("initial_velocity")
                    .a("link", b.name.clone())
                    .v("linear", &b.velocity)
                    .v("angular", &b.angular_velocity),
            );
        }
    }
    for s in &spec.bushings {
        let mut x = two("bushing", &s.name, &s.parent, &s.child).origin(&s.origin);
        for (diag, full, m) in [
            ("stiffness", "stiffness_matrix", &s.stiffness),
            ("damping", "damping_matrix", &s.damping),
        ] {
            x = match m {
                Matrix6Spec::Diagonal(d) if *d == [0.0; 6] => x,
                Matrix6Spec::Diagonal(d) => x.k(six(diag, d)),
                Matrix6Spec::Full(f) => {
                    x.k(X::new(full).v("values", &f.iter().flatten().copied().collect::<Vec<_>>()))
                }
            };
        }
        if s.preload != [0.0; 6] {
            x = x.k(six("preload", &s.preload));
        }
        if let Some(a) = s.free_spin {
            x = x.k(X::new("free_spin").a("axis", ["x", "y", "z"][a.index()]));
        }
        for c in &s.curves {
            let dof = ["x", "y", "z", "rx", "ry", "rz"]
                .get(c.dof)
                .copied()
                .unwrap_or("x");
            x = x.k(X::new("curve")
                .a("dof", dof)
                .v("deflection", &c.deflection)
                .v("force", &c.force));
        }
        out.push(x);
    }
    for s in &spec.bearings {
        out.push(
            two("bearing", &s.name, &s.parent, &s.child)
                .n("radial_stiffness", s.radial_stiffness)
                .n("axial_stiffness", s.axial_stiffness)
                .n("radial_damping", s.radial_damping)
                .n("axial_damping", s.axial_damping)
                .n("tilt_stiffness", s.tilt_stiffness)
                .n("tilt_damping", s.tilt_damping)
                .origin(&s.origin),
        );
    }
    for s in &spec.torsional_springs {
        out.push(
            two("torsional_spring", &s.name, &s.parent, &s.child)
                .n("stiffness", s.stiffness)
                .n("damping", s.damping)
                .origin(&s.origin),
        );
    }
    for s in &spec.prescribed_speeds {
        let x = two("prescribed_speed", &s.name, &s.parent, &s.child).origin(&s.origin);
        out.push(match &s.profile {
            SpeedProfileSpec::Constant(w) => x.n("speed", *w),
            SpeedProfileSpec::Table { time, speed } => {
                x.k(X::new("table").v("time", time).v("speed", speed))
            }
        });
    }
    for l in &spec.loads {
        let x = X::new("load").a("name", l.name.clone());
        let x = match &l.kind {
            LoadKind::Constant {
                force,
                torque,
                frame,
            } => x
                .a("type", "constant")
                .a("link", l.body.clone())
                .v("force", force)
                .v("torque", torque)
                .a(
                    "frame",
                    match frame {
                        LoadFrameSpec::Global => "global",
                        LoadFrameSpec::Local => "local",
                    },
                ),
            LoadKind::SpeedTorque { reference, law } => {
                let x = |t: &str| {
                    X::new("load")
                        .a("name", l.name.clone())
                        .a("type", t)
                        .a("link", l.body.clone())
                        .a("reference", reference.clone())
                };
                match law {
                    TorqueLawSpec::Propeller { p_max, w_max } => {
                        x("propeller").n("p_max", *p_max).n("w_max", *w_max)
                    }
                    TorqueLawSpec::Quadratic { t0, w0 } => x("quadratic").n("t0", *t0).n("w0", *w0),
                    TorqueLawSpec::Linear { c } => x("linear").n("c", *c),
                    TorqueLawSpec::Table { speed, torque } => {
                        x("table").k(X::new("table").v("speed", speed).v("torque", torque))
                    }
                }
            }
        };
        out.push(x.origin(&l.origin));
    }
    for m in &spec.mounts {
        let x = X::new("mount")
            .a("name", m.name.clone())
            .a("link", m.body.clone())
            .v("axis", &m.axis)
            .n("axial_stiffness", m.axial_stiffness)
            .n("radial_stiffness", m.radial_stiffness);
        let x = match m.damping {
            MountDampingSpec::Time(t) => x.n("damping_time", t),
            MountDampingSpec::Coefficients { axial, radial } => {
                x.n("axial_damping", axial).n("radial_damping", radial)
            }
        };
        let x = x.a("chocked", if m.chocked { "true" } else { "false" });
        out.push(if m.position == [0.0; 3] {
            x
        } else {
            x.k(X::new("origin").v("xyz", &m.position))
        });
    }
    for c in &spec.coupling_joints {
        let mut x = two("coupling_joint", &c.name, &c.parent, &c.child)
            .n("axial_stiffness", c.axial_stiffness)
            .n("bending_stiffness", c.bending_stiffness)
            .n("length", c.length)
            .n("translational_damping", c.translational_damping)
            .n("rotational_damping", c.rotational_damping)
            .origin(&c.origin);
        if let Some(l) = &c.limits {
            x = x.k(X::new("limits")
                .n("dx_min", l.dx_min)
                .n("dx_max", l.dx_max)
                .n("dy", l.dy)
                .n("dz", l.dz)
                .n("theta_y", l.theta_y)
                .n("theta_z", l.theta_z));
        }
        out.push(x);
    }
    for c in &spec.couplings {
        out.push(super::couplings::write_coupling(c));
    }
    for b in &spec.ball_bearings {
        out.push(super::couplings::write_ball_bearing(b));
    }
    for g in &spec.gear_meshes {
        out.push(super::write_pending::gear_mesh(g));
    }
    for q in &spec.quill_shafts {
        out.push(
            two("quill_shaft", &q.name, &q.parent, &q.child)
                .n("length", q.length)
                .n("outer_diameter", q.outer_diameter)
                .n("inner_diameter", q.inner_diameter)
                .n("youngs_modulus", q.youngs_modulus)
                .n("shear_modulus", q.shear_modulus)
                .n("density", q.density)
                .a("split_mass", if q.split_mass { "true" } else { "false" })
                .n("damping_time", q.damping_time)
                .origin(&q.origin),
        );
    }
    for f in &spec.flexible_bodies {
        out.push(super::write_pending::flexible(f));
    }
    out
}

fn analysis(a: &AnalysisSpec) -> X {
    let mut x = X::new("analysis")
        .n("step", a.step)
        .n("rho_inf", a.rho_inf)
        .n("end_time", a.end_time)
        .n("output_interval", a.output_interval);
    for (n, v) in [
        ("settle_window", a.settle_window),
        ("settle_tolerance", a.settle_tolerance),
        ("average_window", a.average_window),
        ("steady_tolerance", a.steady_tolerance),
    ] {
        if let Some(v) = v {
            x = x.n(n, v);
        }
    }
    if a.start_from_rest {
        x = x.a("start", "rest_equilibrium");
    }
    x
}

fn output(o: &OutputSpec) -> X {
    let x = X::new("output");
    match o {
        OutputSpec::Speed { body, axis } => {
            x.a("type", "speed").a("link", body.clone()).v("axis", axis)
        }
        OutputSpec::Position { body, component } => x
            .a("type", "position")
            .a("link", body.clone())
            .a("component", ["x", "y", "z"][component.index()]),
        OutputSpec::SpinAngle { a, b } => x
            .a("type", "spin_angle")
            .a("a", a.clone())
            .a("b", b.clone()),
        OutputSpec::Element { element, quantity } => x
            .a("type", "element")
            .a("element", element.clone())
            .a("quantity", quantity.clone()),
    }
}

/// The scenario XML of `spec`.
pub(super) fn write(spec: &ModelSpec) -> String {
    let mut robot = X::new("robot").a("name", spec.name.clone());
    for m in &spec.materials {
        robot = robot.k(material(m));
    }
    if spec.gravity != [0.0; 3] {
        robot = robot.k(X::new("gravity").v("xyz", &spec.gravity));
    }
    robot = robot.k(analysis(&spec.analysis));
    for b in &spec.bodies {
        robot = robot.k(link(b));
    }
    for j in joints(spec) {
        robot = robot.k(j);
    }
    for e in elements(spec) {
        robot = robot.k(e);
    }
    for o in &spec.outputs {
        robot = robot.k(output(o));
    }
    let mut s =
        String::from("<?xml version=\"1.0\"?>\n<!-- written by driveline: plain SI units -->\n");
    robot.render(0, &mut s);
    s
}
