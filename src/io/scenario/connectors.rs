//! Reading and writing the force elements and loads between bodies: `<bushing>`,
//! `<bearing>`, `<torsional_spring>`, `<prescribed_speed>`, `<load>`, `<mount>`,
//! `<coupling_joint>` and `<quill_shaft>` (schema: `scenarios/README.md`). Their numeric
//! attributes go through their kinds' attribute tables ([`crate::spec::attributes`]).

use super::ScenarioError;
use super::attributes::{names, read_all, read_table, write_table};
use super::extensions::{SIX, six, table, two_body};
use super::read::{Reader, origin};
use super::write::{X, six as write_six, two};
use super::xml::El;
use crate::spec::attributes::{Item, LIMITS_ATTRIBUTES};
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

/// `name`, `parent`, `child` and the table's attribute names.
fn two_body_attrs<S: Item>(item: &S) -> Vec<&'static str> {
    let mut v = vec!["name", "parent", "child"];
    v.extend(names(item.attributes()));
    v
}

fn matrix36(e: &El<'_, '_>) -> R<[[f64; 6]; 6]> {
    e.attrs(&["values"])?;
    e.children(&[])?;
    let v = e.list("values", Dim::Plain)?;
    if v.len() != 36 {
        return Err(e.attr_err(
            "values",
            format!(
                "a 6x6 matrix needs 36 numbers (row-major, SI), got {}",
                v.len()
            ),
        ));
    }
    Ok(std::array::from_fn(|i| {
        std::array::from_fn(|j| v[6 * i + j])
    }))
}

fn curve(e: &El<'_, '_>) -> R<CurveSpec> {
    e.attrs(&["dof", "deflection", "force"])?;
    e.children(&[])?;
    let dof = e.choice("dof", &SIX, None)?;
    let i = SIX.iter().position(|s| *s == dof).unwrap_or(0);
    let (dd, fd) = if i < 3 {
        (Dim::Length, Dim::Force)
    } else {
        (Dim::Angle, Dim::Torque)
    };
    Ok(CurveSpec {
        dof: i,
        deflection: e.list("deflection", dd)?,
        force: e.list("force", fd)?,
    })
}

/// `<bushing>`.
pub(super) fn bushing(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&["name", "parent", "child"])?;
    let kids = e.children(&[
        "origin",
        "stiffness",
        "stiffness_matrix",
        "damping",
        "damping_matrix",
        "preload",
        "free_spin",
        "curve",
    ])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    let matrix = |diag: &str, full: &str, lin: Dim, rot: Dim| -> R<Matrix6Spec> {
        match (e.one(&kids, diag)?, e.one(&kids, full)?) {
            (Some(_), Some(f)) => Err(f.err(format!("give <{diag}> or <{full}>, not both"))),
            (Some(d), None) => Ok(Matrix6Spec::Diagonal(six(&d, lin, rot)?)),
            (None, Some(f)) => Ok(Matrix6Spec::Full(Box::new(matrix36(&f)?))),
            (None, None) => Ok(Matrix6Spec::default()),
        }
    };
    let stiffness = matrix(
        "stiffness",
        "stiffness_matrix",
        Dim::Stiffness,
        Dim::RotationalStiffness,
    )?;
    let damping = matrix(
        "damping",
        "damping_matrix",
        Dim::Damping,
        Dim::RotationalDamping,
    )?;
    let preload = match e.one(&kids, "preload")? {
        Some(p) => six(&p, Dim::Force, Dim::Torque)?,
        None => [0.0; 6],
    };
    let free_spin = match e.one(&kids, "free_spin")? {
        Some(f) => {
            f.attrs(&["axis"])?;
            f.children(&[])?;
            Some(match f.choice("axis", &["x", "y", "z"], None)? {
                "x" => AxisSpec::X,
                "y" => AxisSpec::Y,
                _ => AxisSpec::Z,
            })
        }
        None => None,
    };
    let curves = kids
        .iter()
        .filter(|k| k.tag() == "curve")
        .map(curve)
        .collect::<R<Vec<_>>>()?;
    r.spec.bushings.push(BushingSpec {
        name,
        parent,
        child,
        origin,
        stiffness,
        damping,
        preload,
        free_spin,
        curves,
    });
    Ok(())
}

/// `<bushing>` in plain SI numbers.
pub(super) fn write_bushing(s: &BushingSpec) -> X {
    let mut x = two("bushing", &s.name, &s.parent, &s.child).origin(&s.origin);
    for (diag, full, m) in [
        ("stiffness", "stiffness_matrix", &s.stiffness),
        ("damping", "damping_matrix", &s.damping),
    ] {
        x = match m {
            Matrix6Spec::Diagonal(d) if *d == [0.0; 6] => x,
            Matrix6Spec::Diagonal(d) => x.k(write_six(diag, d)),
            Matrix6Spec::Full(f) => {
                x.k(X::new(full).v("values", &f.iter().flatten().copied().collect::<Vec<_>>()))
            }
        };
    }
    if s.preload != [0.0; 6] {
        x = x.k(write_six("preload", &s.preload));
    }
    if let Some(a) = s.free_spin {
        x = x.k(X::new("free_spin").a("axis", ["x", "y", "z"][a.index()]));
    }
    for c in &s.curves {
        let dof = SIX.get(c.dof).copied().unwrap_or("x");
        x = x.k(X::new("curve")
            .a("dof", dof)
            .v("deflection", &c.deflection)
            .v("force", &c.force));
    }
    x
}

/// `<bearing>`.
pub(super) fn bearing(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut b = BearingSpec {
        name: String::new(),
        parent: String::new(),
        child: String::new(),
        origin: Pose::default(),
        radial_stiffness: 0.0,
        axial_stiffness: 0.0,
        radial_damping: 0.0,
        axial_damping: 0.0,
        tilt_stiffness: 0.0,
        tilt_damping: 0.0,
    };
    e.attrs(&two_body_attrs(&b))?;
    let kids = e.children(&["origin"])?;
    (b.name, b.parent, b.child, b.origin) = two_body(r, e, &kids, None)?;
    read_table(e, &b.attributes(), &mut b)?;
    r.spec.bearings.push(b);
    Ok(())
}

/// A two-body element whose numbers are all in its table (`<bearing>`,
/// `<torsional_spring>`, `<coupling_joint>`).
fn write_two_body<S: Item>(
    tag: &'static str,
    s: &S,
    parent: &str,
    child: &str,
    origin: &Pose,
) -> X {
    write_table(two(tag, s.item_name(), parent, child), s.attributes(), s).origin(origin)
}

/// `<bearing>` in plain SI numbers.
pub(super) fn write_bearing(s: &BearingSpec) -> X {
    write_two_body("bearing", s, &s.parent, &s.child, &s.origin)
}

/// `<torsional_spring>`.
pub(super) fn torsional_spring(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut s = TorsionalSpringSpec {
        name: String::new(),
        parent: String::new(),
        child: String::new(),
        origin: Pose::default(),
        stiffness: 0.0,
        damping: 0.0,
    };
    e.attrs(&two_body_attrs(&s))?;
    let kids = e.children(&["origin"])?;
    (s.name, s.parent, s.child, s.origin) = two_body(r, e, &kids, None)?;
    read_table(e, &s.attributes(), &mut s)?;
    r.spec.torsional_springs.push(s);
    Ok(())
}

/// `<torsional_spring>` in plain SI numbers.
pub(super) fn write_torsional_spring(s: &TorsionalSpringSpec) -> X {
    write_two_body("torsional_spring", s, &s.parent, &s.child, &s.origin)
}

/// `<prescribed_speed>`.
pub(super) fn prescribed_speed(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut s = PrescribedSpeedSpec {
        name: String::new(),
        parent: String::new(),
        child: String::new(),
        origin: Pose::default(),
        profile: SpeedProfileSpec::Constant(0.0),
    };
    e.attrs(&two_body_attrs(&s))?;
    let kids = e.children(&["origin", "table"])?;
    (s.name, s.parent, s.child, s.origin) = two_body(r, e, &kids, Some(GROUND))?;
    let tab = table(
        e,
        &kids,
        ("time", Dim::Time),
        ("speed", Dim::AngularVelocity),
    )?;
    let constant = s.attributes();
    match (constant.iter().any(|a| e.opt(a.name).is_some()), tab) {
        (true, None) => read_table(e, &constant, &mut s)?,
        (false, Some((time, speed))) => s.profile = SpeedProfileSpec::Table { time, speed },
        (true, Some(_)) => return Err(e.err("give a 'speed' attribute or a <table>, not both")),
        (false, None) => {
            return Err(e.err("missing 'speed' attribute (or a <table time speed>)"));
        }
    }
    r.spec.prescribed_speeds.push(s);
    Ok(())
}

/// `<prescribed_speed>` in plain SI numbers.
pub(super) fn write_prescribed_speed(s: &PrescribedSpeedSpec) -> X {
    let x = two("prescribed_speed", &s.name, &s.parent, &s.child).origin(&s.origin);
    let x = write_table(x, s.attributes(), s);
    match &s.profile {
        SpeedProfileSpec::Constant(_) => x,
        SpeedProfileSpec::Table { time, speed } => {
            x.k(X::new("table").v("time", time).v("speed", speed))
        }
    }
}

/// The load of type `ty` with its numbers zero (the table reads them).
fn load_kind(ty: &str, reference: String) -> LoadKind {
    let law = match ty {
        "constant" => {
            return LoadKind::Constant {
                force: [0.0; 3],
                torque: [0.0; 3],
                frame: LoadFrameSpec::Global,
            };
        }
        "propeller" => TorqueLawSpec::Propeller {
            p_max: 0.0,
            w_max: 0.0,
            blades: None,
        },
        "quadratic" => TorqueLawSpec::Quadratic { t0: 0.0, w0: 0.0 },
        "linear" => TorqueLawSpec::Linear { c: 0.0 },
        _ => TorqueLawSpec::Table {
            speed: Vec::new(),
            torque: Vec::new(),
        },
    };
    LoadKind::SpeedTorque { reference, law }
}

/// `<load>`.
pub(super) fn load(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let ty = e.choice("type", &LoadSpec::TYPES, None)?;
    let reference = e.opt("reference").unwrap_or(GROUND).to_string();
    let mut l = LoadSpec {
        name: String::new(),
        body: String::new(),
        origin: Pose::default(),
        kind: load_kind(ty, reference),
    };
    let mut allowed = vec!["name", "type", "link"];
    match l.kind {
        LoadKind::Constant { .. } => allowed.extend_from_slice(&["force", "torque", "frame"]),
        LoadKind::SpeedTorque { ref law, .. } => {
            allowed.push("reference");
            if matches!(law, TorqueLawSpec::Propeller { .. }) {
                allowed.push("blades");
            }
        }
    }
    allowed.extend(names(l.attributes()));
    e.attrs(&allowed)?;
    let kids = e.children(if ty == "table" {
        &["origin", "table"]
    } else {
        &["origin"]
    })?;
    l.name = e.req("name")?.to_string();
    r.register(&l.name, e)?;
    l.body = e.req("link")?.to_string();
    l.origin = origin(e, &kids, true)?;
    read_table(e, &l.attributes(), &mut l)?;
    match &mut l.kind {
        LoadKind::Constant {
            force,
            torque,
            frame,
        } => {
            if e.opt("force").is_none() && e.opt("torque").is_none() {
                return Err(e.err("a constant load needs a 'force' or a 'torque'"));
            }
            *force = e.vec_or("force", Dim::Force, [0.0; 3])?;
            *torque = e.vec_or("torque", Dim::Torque, [0.0; 3])?;
            *frame = match e.choice("frame", &["global", "local"], Some("global"))? {
                "global" => LoadFrameSpec::Global,
                _ => LoadFrameSpec::Local,
            };
        }
        LoadKind::SpeedTorque {
            law: TorqueLawSpec::Table { speed, torque },
            ..
        } => {
            (*speed, *torque) = table(
                e,
                &kids,
                ("speed", Dim::AngularVelocity),
                ("torque", Dim::Torque),
            )?
            .ok_or_else(|| e.err("a table load needs a <table speed torque> child"))?;
        }
        LoadKind::SpeedTorque {
            law: TorqueLawSpec::Propeller { blades, .. },
            ..
        } => *blades = blade_count(e)?,
        LoadKind::SpeedTorque { .. } => {}
    }
    r.spec.loads.push(l);
    Ok(())
}

/// The optional `blades` of `<load type="propeller">`: a count, an integer >= 1 (a
/// count, so read by hand, like `pinion_teeth`).
fn blade_count(e: &El<'_, '_>) -> R<Option<u32>> {
    let Some(t) = e.opt("blades") else {
        return Ok(None);
    };
    match t.trim().parse::<u32>() {
        Ok(z) if z >= 1 => Ok(Some(z)),
        _ => Err(e.attr_err(
            "blades",
            format!("'{t}' is not a blade count (an integer >= 1)"),
        )),
    }
}

/// `<load>` in plain SI numbers.
pub(super) fn write_load(l: &LoadSpec) -> X {
    let x = X::new("load")
        .a("name", l.name.clone())
        .a("type", l.type_name())
        .a("link", l.body.clone());
    let x = match &l.kind {
        LoadKind::Constant {
            force,
            torque,
            frame,
        } => x.v("force", force).v("torque", torque).a(
            "frame",
            match frame {
                LoadFrameSpec::Global => "global",
                LoadFrameSpec::Local => "local",
            },
        ),
        LoadKind::SpeedTorque { reference, law } => {
            let x = write_table(x.a("reference", reference.clone()), l.attributes(), l);
            match law {
                TorqueLawSpec::Table { speed, torque } => {
                    x.k(X::new("table").v("speed", speed).v("torque", torque))
                }
                TorqueLawSpec::Propeller {
                    blades: Some(z), ..
                } => x.a("blades", z.to_string()),
                _ => x,
            }
        }
    };
    x.origin(&l.origin)
}

/// `<mount>`.
pub(super) fn mount(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut m = MountSpec {
        name: String::new(),
        body: String::new(),
        position: [0.0; 3],
        axis: [0.0, 0.0, 1.0],
        axial_stiffness: 0.0,
        radial_stiffness: 0.0,
        damping: MountDampingSpec::Coefficients {
            axial: 0.0,
            radial: 0.0,
        },
        chocked: false,
    };
    let mut allowed = vec!["name", "link", "axis"];
    allowed.extend(names(m.attributes()));
    m.damping = MountDampingSpec::Time(0.0);
    allowed.extend(names(m.attributes().into_iter().skip(2)));
    allowed.push("chocked");
    e.attrs(&allowed)?;
    let kids = e.children(&["origin"])?;
    if let Some(o) = e.one(&kids, "origin")?
        && o.opt("rpy").is_some()
    {
        return Err(o.attr_err("rpy", "a mount's orientation is its 'axis' attribute"));
    }
    m.name = e.req("name")?.to_string();
    r.register(&m.name, e)?;
    m.damping = match (
        e.opt("damping_time"),
        e.opt("axial_damping"),
        e.opt("radial_damping"),
    ) {
        (Some(_), None, None) => MountDampingSpec::Time(0.0),
        (Some(_), _, _) => {
            return Err(e.err("give 'damping_time' or 'axial_damping'/'radial_damping', not both"));
        }
        _ => MountDampingSpec::Coefficients {
            axial: 0.0,
            radial: 0.0,
        },
    };
    m.body = e.req("link")?.into();
    m.position = origin(e, &kids, true)?.xyz;
    m.axis = e.vec_or("axis", Dim::Ratio, [0.0, 0.0, 1.0])?;
    read_table(e, &m.attributes(), &mut m)?;
    m.chocked = e.flag("chocked", false)?;
    r.spec.mounts.push(m);
    Ok(())
}

/// `<mount>` in plain SI numbers.
pub(super) fn write_mount(m: &MountSpec) -> X {
    let x = X::new("mount")
        .a("name", m.name.clone())
        .a("link", m.body.clone())
        .v("axis", &m.axis);
    let x =
        write_table(x, m.attributes(), m).a("chocked", if m.chocked { "true" } else { "false" });
    if m.position == [0.0; 3] {
        x
    } else {
        x.k(X::new("origin").v("xyz", &m.position))
    }
}

/// `<coupling_joint>`.
pub(super) fn coupling_joint(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut c = CouplingJointSpec {
        name: String::new(),
        parent: String::new(),
        child: String::new(),
        origin: Pose::default(),
        axial_stiffness: 0.0,
        bending_stiffness: 0.0,
        length: 0.0,
        translational_damping: 0.0,
        rotational_damping: 0.0,
        limits: None,
    };
    e.attrs(&two_body_attrs(&c))?;
    let kids = e.children(&["origin", "limits"])?;
    (c.name, c.parent, c.child, c.origin) = two_body(r, e, &kids, None)?;
    if let Some(l) = e.one(&kids, "limits")? {
        l.attrs(&names(&LIMITS_ATTRIBUTES))?;
        l.children(&[])?;
        let mut limits = MisalignmentLimits {
            dx_min: 0.0,
            dx_max: 0.0,
            dy: 0.0,
            dz: 0.0,
            theta_y: 0.0,
            theta_z: 0.0,
        };
        read_all(&l, &LIMITS_ATTRIBUTES, &mut limits)?;
        c.limits = Some(limits);
    }
    read_table(e, &c.attributes(), &mut c)?;
    r.spec.coupling_joints.push(c);
    Ok(())
}

/// `<coupling_joint>` in plain SI numbers.
pub(super) fn write_coupling_joint(c: &CouplingJointSpec) -> X {
    let mut x = write_two_body("coupling_joint", c, &c.parent, &c.child, &c.origin);
    if let Some(l) = &c.limits {
        x = x.k(write_table(X::new("limits"), &LIMITS_ATTRIBUTES, l));
    }
    x
}

/// `<quill_shaft>`.
pub(super) fn quill_shaft(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut q = QuillShaftSpec {
        name: String::new(),
        parent: String::new(),
        child: String::new(),
        origin: Pose::default(),
        length: 0.0,
        outer_diameter: 0.0,
        inner_diameter: 0.0,
        youngs_modulus: 0.0,
        shear_modulus: 0.0,
        density: 0.0,
        split_mass: false,
        damping_time: 0.0,
    };
    let mut allowed = vec!["name", "parent", "child"];
    allowed.extend(names(&crate::spec::attributes::QUILL_ATTRIBUTES));
    allowed.push("split_mass");
    allowed.extend(names(&crate::spec::attributes::QUILL_DAMPING_ATTRIBUTES));
    e.attrs(&allowed)?;
    let kids = e.children(&["origin"])?;
    (q.name, q.parent, q.child, q.origin) = two_body(r, e, &kids, None)?;
    read_all(e, &crate::spec::attributes::QUILL_ATTRIBUTES, &mut q)?;
    q.split_mass = e.flag("split_mass", false)?;
    read_all(
        e,
        &crate::spec::attributes::QUILL_DAMPING_ATTRIBUTES,
        &mut q,
    )?;
    r.spec.quill_shafts.push(q);
    Ok(())
}

/// `<quill_shaft>` in plain SI numbers.
pub(super) fn write_quill_shaft(q: &QuillShaftSpec) -> X {
    use crate::spec::attributes::{QUILL_ATTRIBUTES, QUILL_DAMPING_ATTRIBUTES};
    let x = write_table(
        two("quill_shaft", &q.name, &q.parent, &q.child),
        &QUILL_ATTRIBUTES,
        q,
    )
    .a("split_mass", if q.split_mass { "true" } else { "false" });
    write_table(x, &QUILL_DAMPING_ATTRIBUTES, q).origin(&q.origin)
}
