//! [`ModelSpec`] to scenario XML, in plain SI numbers written in their shortest round-trip
//! form, so that reading the result gives an equal spec.
//!
//! Bodies are placed by their URDF joints where a fixed or revolute joint reproduces the
//! body's pose exactly (as it does for every spec read from a file); any other body gets a
//! `floating` joint from ground with its global pose, and joints that cannot place their
//! child are written as `<loop_joint>` extension elements.

use super::attributes::write_table;
use super::units::{fmt, fmt_all};
use crate::spec::attributes::{ANALYSIS_ATTRIBUTES, ANALYSIS_OPTIONAL};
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

/// `<tag x y z rx ry rz/>`.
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

/// An element with `name`, `parent` and `child`.
pub(super) fn two(tag: &'static str, name: &str, parent: &str, child: &str) -> X {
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
    for kind in ElementKind::ALL {
        element_kind(spec, kind, &mut out);
    }
    out
}

/// The elements of kind `kind`, in spec order.
fn element_kind(spec: &ModelSpec, kind: ElementKind, out: &mut Vec<X>) {
    use super::{connectors as c, couplings, flexible, gear_mesh};
    match kind {
        ElementKind::Bushing => out.extend(spec.bushings.iter().map(c::write_bushing)),
        ElementKind::Bearing => out.extend(spec.bearings.iter().map(c::write_bearing)),
        ElementKind::TorsionalSpring => {
            out.extend(spec.torsional_springs.iter().map(c::write_torsional_spring))
        }
        ElementKind::PrescribedSpeed => {
            out.extend(spec.prescribed_speeds.iter().map(c::write_prescribed_speed))
        }
        ElementKind::Load => out.extend(spec.loads.iter().map(c::write_load)),
        ElementKind::Mount => out.extend(spec.mounts.iter().map(c::write_mount)),
        ElementKind::CouplingJoint => {
            out.extend(spec.coupling_joints.iter().map(c::write_coupling_joint))
        }
        ElementKind::Coupling => out.extend(spec.couplings.iter().map(couplings::write_coupling)),
        ElementKind::BallBearing => {
            out.extend(spec.ball_bearings.iter().map(couplings::write_ball_bearing))
        }
        ElementKind::GearMesh => {
            out.extend(spec.gear_meshes.iter().map(gear_mesh::write_gear_mesh))
        }
        ElementKind::QuillShaft => out.extend(spec.quill_shafts.iter().map(c::write_quill_shaft)),
        ElementKind::FlexibleBody => out.extend(
            spec.flexible_bodies
                .iter()
                .map(flexible::write_flexible_body),
        ),
    }
}

fn analysis(a: &AnalysisSpec) -> X {
    let mut x = write_table(X::new("analysis"), &ANALYSIS_ATTRIBUTES, a);
    for o in &ANALYSIS_OPTIONAL {
        if let Some(v) = (o.get)(a) {
            x = x.n(o.info.name, v);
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
