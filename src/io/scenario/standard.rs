//! The standard URDF part: links, joints, materials. Validated element by element with
//! roxmltree (positions, unknown elements and attributes), then read with urdf-rs; joints
//! place their child links (child frame = parent frame * origin), `fixed` and
//! `continuous`/`revolute` joints also become ideal joints, `floating` ones only place.

use super::ScenarioError;
use super::read::{Reader, origin};
use super::units::Dim;
use super::xml::El;
use crate::spec::{
    BodySpec, GROUND, GeometrySpec, InertiaSpec, InertialSpec, JointKind, JointSpec, MassSpec,
    MaterialSpec, Pose, ShapeSpec, VisualSpec,
};
use std::collections::HashMap;

type R<T> = Result<T, ScenarioError>;

struct LinkInfo<'a, 'i> {
    el: El<'a, 'i>,
    name: String,
    density: Option<f64>,
    has_inertial: bool,
    visual_inner: Vec<f64>,
    collision_inner: Vec<f64>,
}

struct JointInfo<'a, 'i> {
    el: El<'a, 'i>,
    name: String,
    kind: &'static str,
    parent: String,
    child: String,
}

const UNSUPPORTED_JOINT_CHILDREN: &[(&str, &str)] = &[
    (
        "dynamics",
        "joint damping and friction are not modelled: use a <torsional_spring> or <bushing>",
    ),
    (
        "mimic",
        "mimic joints are not supported: couple bodies with a <gear_mesh>",
    ),
    ("calibration", "calibration is not used by driveline"),
    (
        "safety_controller",
        "safety controllers are not used by driveline",
    ),
];

fn check_geometry(g: &El<'_, '_>) -> R<f64> {
    g.attrs(&[])?;
    let kids = g.children(&["box", "cylinder", "sphere", "mesh", "capsule"])?;
    if kids.len() != 1 {
        return Err(g.err(format!(
            "<geometry> needs exactly one shape (box, cylinder, sphere or mesh), found {}",
            kids.len()
        )));
    }
    let s = &kids[0];
    s.children(&[])?;
    match s.tag() {
        "box" => {
            s.attrs(&["size"])?;
            s.vec::<3>("size", Dim::Plain)?;
        }
        "cylinder" => {
            s.attrs(&["radius", "length", "inner_radius"])?;
            s.num("radius", Dim::Plain)?;
            s.num("length", Dim::Plain)?;
            return s.num_or("inner_radius", Dim::Plain, 0.0);
        }
        "sphere" => {
            s.attrs(&["radius"])?;
            s.num("radius", Dim::Plain)?;
        }
        "mesh" => {
            s.attrs(&["filename", "scale"])?;
            s.req("filename")?;
            s.vec_opt::<3>("scale", Dim::Plain)?;
        }
        _ => {
            return Err(s.err(
                "capsule geometry is not supported for mass properties: use a cylinder and spheres",
            ));
        }
    }
    Ok(0.0)
}

/// A `<material>` (top level, or inside a visual).
fn read_material(m: &El<'_, '_>) -> R<MaterialSpec> {
    m.attrs(&["name"])?;
    let kids = m.children(&["color", "texture"])?;
    if let Some(t) = m.one(&kids, "texture")? {
        return Err(t.err("textures are not supported (use <color rgba>)"));
    }
    let rgba = match m.one(&kids, "color")? {
        Some(c) => {
            c.attrs(&["rgba"])?;
            c.children(&[])?;
            Some(c.vec::<4>("rgba", Dim::Plain)?)
        }
        None => None,
    };
    Ok(MaterialSpec {
        name: m.req("name")?.into(),
        rgba,
    })
}

fn check_link<'a, 'i>(r: &mut Reader<'a, 'i>, el: El<'a, 'i>) -> R<Option<LinkInfo<'a, 'i>>> {
    el.attrs(&["name"])?;
    let name = el.req("name")?.to_string();
    let kids = el.children(&["inertial", "visual", "collision", "density"])?;
    if name == GROUND {
        if !kids.is_empty() {
            return Err(el.err("the ground link is the fixed frame: it takes no child elements"));
        }
        return Ok(None);
    }
    r.register(&name, &el)?;
    let inertial = el.one(&kids, "inertial")?;
    if let Some(i) = inertial {
        i.attrs(&[])?;
        let ik = i.children(&["origin", "mass", "inertia"])?;
        origin(&i, &ik, false)?;
        let m = i.required(&ik, "mass")?;
        m.attrs(&["value"])?;
        m.children(&[])?;
        m.num("value", Dim::Plain)?;
        let j = i.required(&ik, "inertia")?;
        let six = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
        j.attrs(&six)?;
        j.children(&[])?;
        for a in six {
            j.num(a, Dim::Plain)?;
        }
    }
    let density = match el.one(&kids, "density")? {
        Some(d) => {
            d.attrs(&["value"])?;
            d.children(&[])?;
            Some(d.num("value", Dim::Density)?)
        }
        None => None,
    };
    match (inertial.is_some(), density.is_some()) {
        (false, false) => {
            return Err(el.err(
                "no <inertial> and no <density>: give the mass properties, or a density to compute them from the <collision> geometry",
            ));
        }
        (true, true) => {
            return Err(el.err("give either <inertial> or <density>, not both"));
        }
        _ => {}
    }
    let mut info = LinkInfo {
        el,
        name,
        density,
        has_inertial: inertial.is_some(),
        visual_inner: Vec::new(),
        collision_inner: Vec::new(),
    };
    for k in &kids {
        match k.tag() {
            "visual" | "collision" => {
                let visual = k.tag() == "visual";
                k.attrs(&["name"])?;
                let allowed: &[&str] = if visual {
                    &["origin", "geometry", "material"]
                } else {
                    &["origin", "geometry"]
                };
                let vk = k.children(allowed)?;
                origin(k, &vk, false)?;
                let inner = check_geometry(&k.required(&vk, "geometry")?)?;
                if let Some(m) = k.one(&vk, "material")? {
                    let mat = read_material(&m)?;
                    if mat.rgba.is_none() && !r.spec.materials.iter().any(|x| x.name == mat.name) {
                        return Err(m.err(format!(
                            "material '{}' has no colour and is not defined by a top-level <material> before this link",
                            mat.name
                        )));
                    }
                }
                if visual {
                    info.visual_inner.push(inner);
                } else {
                    info.collision_inner.push(inner);
                }
            }
            _ => {}
        }
    }
    Ok(Some(info))
}

fn check_joint<'a, 'i>(r: &mut Reader<'a, 'i>, el: El<'a, 'i>) -> R<JointInfo<'a, 'i>> {
    el.attrs(&["name", "type"])?;
    let name = el.req("name")?.to_string();
    r.register(&name, &el)?;
    let kind = el.choice(
        "type",
        &[
            "fixed",
            "continuous",
            "revolute",
            "floating",
            "prismatic",
            "planar",
            "spherical",
        ],
        None,
    )?;
    if matches!(kind, "prismatic" | "planar" | "spherical") {
        return Err(el.attr_err(
            "type",
            format!(
                "joint type '{kind}' is not supported (use fixed, continuous, revolute or floating)"
            ),
        ));
    }
    let mut allowed = vec!["origin", "parent", "child", "axis", "limit"];
    allowed.extend(UNSUPPORTED_JOINT_CHILDREN.iter().map(|(t, _)| *t));
    let kids = el.children(&allowed)?;
    for (tag, why) in UNSUPPORTED_JOINT_CHILDREN {
        if let Some(k) = el.one(&kids, tag)? {
            return Err(k.err(*why));
        }
    }
    origin(&el, &kids, false)?;
    let link_of = |tag: &str| -> R<String> {
        let k = el.required(&kids, tag)?;
        k.attrs(&["link"])?;
        k.children(&[])?;
        Ok(k.req("link")?.to_string())
    };
    let parent = link_of("parent")?;
    let child = link_of("child")?;
    if let Some(a) = el.one(&kids, "axis")? {
        if kind == "floating" {
            return Err(a.err("a floating joint has no axis"));
        }
        a.attrs(&["xyz"])?;
        a.children(&[])?;
        a.vec::<3>("xyz", Dim::Plain)?;
    }
    if let Some(l) = el.one(&kids, "limit")? {
        if kind != "revolute" {
            return Err(l.err(format!("a {kind} joint takes no <limit>")));
        }
        l.attrs(&["lower", "upper", "effort", "velocity"])?;
        l.children(&[])?;
        for a in ["lower", "upper"] {
            l.num_opt(a, Dim::Plain)?;
        }
        for a in ["effort", "velocity"] {
            l.num(a, Dim::Plain)?;
        }
        r.warn(
            &el,
            "joint limits are not enforced: the revolute joint is an ideal bearing (continuous)"
                .into(),
        );
    }
    Ok(JointInfo {
        el,
        name,
        kind,
        parent,
        child,
    })
}

fn pose(p: &urdf_rs::Pose) -> Pose {
    Pose {
        xyz: p.xyz.0,
        rpy: p.rpy.0,
    }
}

fn geometry(g: &urdf_rs::Geometry, inner: f64) -> GeometrySpec {
    match g {
        urdf_rs::Geometry::Box { size } => GeometrySpec::Box { size: size.0 },
        urdf_rs::Geometry::Cylinder { radius, length } => GeometrySpec::Cylinder {
            radius: *radius,
            length: *length,
            inner_radius: inner,
        },
        urdf_rs::Geometry::Sphere { radius } => GeometrySpec::Sphere { radius: *radius },
        urdf_rs::Geometry::Mesh { filename, scale } => GeometrySpec::Mesh {
            filename: filename.clone(),
            scale: scale.map(|s| s.0).unwrap_or([1.0; 3]),
        },
        // rejected by check_geometry before urdf-rs runs
        urdf_rs::Geometry::Capsule { radius, .. } => GeometrySpec::Sphere { radius: *radius },
    }
}

/// Validate, read with urdf-rs, and place the links.
pub(super) fn read_standard<'a, 'i>(
    r: &mut Reader<'a, 'i>,
    xml: &str,
    kids: &[El<'a, 'i>],
) -> R<()> {
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for k in kids {
        match k.tag() {
            "link" => links.extend(check_link(r, *k)?),
            "joint" => joints.push(check_joint(r, *k)?),
            "material" => {
                let m = read_material(k)?;
                if r.spec.materials.iter().any(|x| x.name == m.name) {
                    return Err(k.err(format!("duplicate material '{}'", m.name)));
                }
                r.spec.materials.push(m);
            }
            _ => {}
        }
    }
    let robot = urdf_rs::read_from_string(xml).map_err(|e| {
        ScenarioError::in_file(r.cx.file, format!("the URDF part cannot be read: {e}"))
    })?;
    for li in &links {
        let Some(ul) = robot.links.iter().find(|l| l.name == li.name) else {
            return Err(li.el.err("urdf-rs did not read this link"));
        };
        let mass = if li.has_inertial {
            let i = &ul.inertial;
            MassSpec::Inertial(InertialSpec {
                origin: pose(&i.origin),
                mass: i.mass.value,
                inertia: InertiaSpec {
                    ixx: i.inertia.ixx,
                    ixy: i.inertia.ixy,
                    ixz: i.inertia.ixz,
                    iyy: i.inertia.iyy,
                    iyz: i.inertia.iyz,
                    izz: i.inertia.izz,
                },
            })
        } else {
            MassSpec::Geometry {
                density: li.density.unwrap_or(0.0),
            }
        };
        let mut body = BodySpec::new(&li.name, mass);
        body.visuals = ul
            .visual
            .iter()
            .zip(&li.visual_inner)
            .map(|(v, inner)| VisualSpec {
                shape: ShapeSpec {
                    name: v.name.clone(),
                    origin: pose(&v.origin),
                    geometry: geometry(&v.geometry, *inner),
                },
                material: v.material.as_ref().map(|m| MaterialSpec {
                    name: m.name.clone(),
                    rgba: m.color.as_ref().map(|c| c.rgba.0),
                }),
            })
            .collect();
        body.collisions = ul
            .collision
            .iter()
            .zip(&li.collision_inner)
            .map(|(c, inner)| ShapeSpec {
                name: c.name.clone(),
                origin: pose(&c.origin),
                geometry: geometry(&c.geometry, *inner),
            })
            .collect();
        if body.visuals.len() != li.visual_inner.len()
            || body.collisions.len() != li.collision_inner.len()
        {
            return Err(li
                .el
                .err("urdf-rs read a different number of shapes than the file has"));
        }
        r.spec.bodies.push(body);
    }
    place(r, &links, &joints, &robot)
}

/// Global link poses from the joint tree; ideal joints into the spec.
fn place(
    r: &mut Reader<'_, '_>,
    links: &[LinkInfo<'_, '_>],
    joints: &[JointInfo<'_, '_>],
    robot: &urdf_rs::Robot,
) -> R<()> {
    let mut placing: HashMap<&str, usize> = HashMap::new();
    for (k, j) in joints.iter().enumerate() {
        for (what, name) in [("parent", &j.parent), ("child", &j.child)] {
            if !r.is_body(name) {
                return Err(j.el.err(format!("{what} link '{name}' does not exist")));
            }
        }
        if j.child == GROUND {
            return Err(j.el.err("ground cannot be the child of a joint"));
        }
        if j.child == j.parent {
            return Err(j.el.err("parent and child are the same link"));
        }
        if let Some(&first) = placing.get(j.child.as_str()) {
            return Err(j.el.err(format!(
                "link '{}' is already the child of joint '{}': a URDF link has one parent (connect it further with a <bushing>, <bearing> or other extension element)",
                j.child, joints[first].name
            )));
        }
        placing.insert(&j.child, k);
    }
    let origin_of = |j: &JointInfo<'_, '_>| {
        robot
            .joints
            .iter()
            .find(|u| u.name == j.name)
            .map(|u| (pose(&u.origin), u.axis.xyz.0))
    };
    let mut poses: HashMap<String, Pose> = HashMap::new();
    for li in links {
        // walk up to ground or a placed link, then come back down
        let mut chain = vec![li.name.as_str()];
        loop {
            let top = chain[chain.len() - 1];
            if top == GROUND || poses.contains_key(top) {
                break;
            }
            let Some(&k) = placing.get(top) else {
                let el = links
                    .iter()
                    .find(|l| l.name == top)
                    .map(|l| l.el)
                    .unwrap_or(li.el);
                return Err(el.err(format!(
                    "link '{top}' is not placed by any joint: make it the child of a joint (a 'floating' joint from ground gives a free body its initial pose)"
                )));
            };
            let parent = joints[k].parent.as_str();
            if chain.contains(&parent) {
                return Err(joints[k].el.err("the joints form a loop"));
            }
            chain.push(parent);
        }
        while chain.len() > 1 {
            chain.pop();
            let child = chain[chain.len() - 1];
            let j = &joints[placing[child]];
            let parent_pose = poses.get(j.parent.as_str()).copied().unwrap_or_default();
            let (o, _) = origin_of(j).ok_or_else(|| j.el.err("urdf-rs did not read this joint"))?;
            poses.insert(child.to_string(), parent_pose.compose(&o));
        }
    }
    for b in &mut r.spec.bodies {
        b.pose = poses.get(&b.name).copied().unwrap_or_default();
    }
    for j in joints {
        let kind = match j.kind {
            "fixed" => JointKind::Fixed,
            "continuous" | "revolute" => JointKind::Revolute,
            _ => continue,
        };
        let (o, axis) = origin_of(j).ok_or_else(|| j.el.err("urdf-rs did not read this joint"))?;
        r.spec.joints.push(JointSpec {
            name: j.name.clone(),
            kind,
            parent: j.parent.clone(),
            child: j.child.clone(),
            origin: o,
            axis,
        });
    }
    Ok(())
}
