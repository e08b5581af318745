//! The drivetrain extension elements (everything URDF lacks), read with roxmltree. Values
//! may carry unit suffixes (see [`super::units`]); references are checked by
//! [`ModelSpec::validate`](crate::spec::ModelSpec::validate) and reported at the
//! referring element.

use super::ScenarioError;
use super::read::{Reader, origin};
use super::units::Dim;
use super::xml::El;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

/// Attribute names of a 6-vector, `[x, y, z, rx, ry, rz]`.
pub(super) const SIX: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// `<tag x y z rx ry rz/>`: translational entries in `lin`, rotational in `rot`.
pub(super) fn six(e: &El<'_, '_>, lin: Dim, rot: Dim) -> R<[f64; 6]> {
    e.attrs(&SIX)?;
    e.children(&[])?;
    let mut v = [0.0; 6];
    for (i, a) in SIX.iter().enumerate() {
        v[i] = e.num_or(a, if i < 3 { lin } else { rot }, 0.0)?;
    }
    Ok(v)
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

/// Name, parent, child and origin of a two-body element (`parent` defaults to
/// `parent_default` when given).
pub(super) fn two_body(
    r: &mut Reader<'_, '_>,
    e: &El<'_, '_>,
    kids: &[El<'_, '_>],
    parent_default: Option<&str>,
) -> R<(String, String, String, Pose)> {
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let parent = match (e.opt("parent"), parent_default) {
        (Some(_), _) | (None, None) => e.req("parent")?.to_string(),
        (None, Some(d)) => d.to_string(),
    };
    let child = e.req("child")?.to_string();
    Ok((name, parent, child, origin(e, kids, true)?))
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

fn bushing(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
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

/// An ideal joint that does not place its child (closes a loop of the joint tree).
fn loop_joint(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&["name", "type", "parent", "child", "axis"])?;
    let kids = e.children(&["origin"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    let kind = match e.choice("type", &["fixed", "continuous", "revolute"], None)? {
        "fixed" => JointKind::Fixed,
        _ => JointKind::Revolute,
    };
    r.spec.joints.push(JointSpec {
        name,
        kind,
        parent,
        child,
        origin,
        axis: e.vec_or("axis", Dim::Ratio, [1.0, 0.0, 0.0])?,
    });
    Ok(())
}

fn bearing(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&[
        "name",
        "parent",
        "child",
        "radial_stiffness",
        "axial_stiffness",
        "radial_damping",
        "axial_damping",
        "tilt_stiffness",
        "tilt_damping",
    ])?;
    let kids = e.children(&["origin"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    r.spec.bearings.push(BearingSpec {
        name,
        parent,
        child,
        origin,
        radial_stiffness: e.num("radial_stiffness", Dim::Stiffness)?,
        axial_stiffness: e.num_or("axial_stiffness", Dim::Stiffness, 0.0)?,
        radial_damping: e.num_or("radial_damping", Dim::Damping, 0.0)?,
        axial_damping: e.num_or("axial_damping", Dim::Damping, 0.0)?,
        tilt_stiffness: e.num_or("tilt_stiffness", Dim::RotationalStiffness, 0.0)?,
        tilt_damping: e.num_or("tilt_damping", Dim::RotationalDamping, 0.0)?,
    });
    Ok(())
}

fn torsional_spring(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&["name", "parent", "child", "stiffness", "damping"])?;
    let kids = e.children(&["origin"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    r.spec.torsional_springs.push(TorsionalSpringSpec {
        name,
        parent,
        child,
        origin,
        stiffness: e.num("stiffness", Dim::RotationalStiffness)?,
        damping: e.num_or("damping", Dim::RotationalDamping, 0.0)?,
    });
    Ok(())
}

/// `<table x="..." y="..."/>` with the given attribute names and dimensions.
fn table(
    e: &El<'_, '_>,
    kids: &[El<'_, '_>],
    x: (&str, Dim),
    y: (&str, Dim),
) -> R<Option<(Vec<f64>, Vec<f64>)>> {
    let Some(t) = e.one(kids, "table")? else {
        return Ok(None);
    };
    t.attrs(&[x.0, y.0])?;
    t.children(&[])?;
    Ok(Some((t.list(x.0, x.1)?, t.list(y.0, y.1)?)))
}

fn prescribed_speed(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&["name", "parent", "child", "speed"])?;
    let kids = e.children(&["origin", "table"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, Some(GROUND))?;
    let tab = table(
        e,
        &kids,
        ("time", Dim::Time),
        ("speed", Dim::AngularVelocity),
    )?;
    let profile = match (e.num_opt("speed", Dim::AngularVelocity)?, tab) {
        (Some(w), None) => SpeedProfileSpec::Constant(w),
        (None, Some((time, speed))) => SpeedProfileSpec::Table { time, speed },
        (Some(_), Some(_)) => return Err(e.err("give a 'speed' attribute or a <table>, not both")),
        (None, None) => return Err(e.err("missing 'speed' attribute (or a <table time speed>)")),
    };
    r.spec.prescribed_speeds.push(PrescribedSpeedSpec {
        name,
        parent,
        child,
        origin,
        profile,
    });
    Ok(())
}

fn load(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let kind = e.choice(
        "type",
        &["constant", "propeller", "quadratic", "linear", "table"],
        None,
    )?;
    let mut allowed = vec!["name", "type", "link"];
    allowed.extend_from_slice(match kind {
        "constant" => &["force", "torque", "frame"][..],
        "propeller" => &["reference", "p_max", "w_max"],
        "quadratic" => &["reference", "t0", "w0"],
        "linear" => &["reference", "c"],
        _ => &["reference"],
    });
    e.attrs(&allowed)?;
    let kids = e.children(if kind == "table" {
        &["origin", "table"]
    } else {
        &["origin"]
    })?;
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let body = e.req("link")?.to_string();
    let origin = origin(e, &kids, true)?;
    let reference = || -> R<String> { Ok(e.opt("reference").unwrap_or(GROUND).to_string()) };
    let kind = match kind {
        "constant" => {
            if e.opt("force").is_none() && e.opt("torque").is_none() {
                return Err(e.err("a constant load needs a 'force' or a 'torque'"));
            }
            LoadKind::Constant {
                force: e.vec_or("force", Dim::Force, [0.0; 3])?,
                torque: e.vec_or("torque", Dim::Torque, [0.0; 3])?,
                frame: match e.choice("frame", &["global", "local"], Some("global"))? {
                    "global" => LoadFrameSpec::Global,
                    _ => LoadFrameSpec::Local,
                },
            }
        }
        "propeller" => LoadKind::SpeedTorque {
            reference: reference()?,
            law: TorqueLawSpec::Propeller {
                p_max: e.num("p_max", Dim::Power)?,
                w_max: e.num("w_max", Dim::AngularVelocity)?,
            },
        },
        "quadratic" => LoadKind::SpeedTorque {
            reference: reference()?,
            law: TorqueLawSpec::Quadratic {
                t0: e.num("t0", Dim::Torque)?,
                w0: e.num("w0", Dim::AngularVelocity)?,
            },
        },
        "linear" => LoadKind::SpeedTorque {
            reference: reference()?,
            law: TorqueLawSpec::Linear {
                c: e.num("c", Dim::RotationalDamping)?,
            },
        },
        _ => {
            let (speed, torque) = table(
                e,
                &kids,
                ("speed", Dim::AngularVelocity),
                ("torque", Dim::Torque),
            )?
            .ok_or_else(|| e.err("a table load needs a <table speed torque> child"))?;
            LoadKind::SpeedTorque {
                reference: reference()?,
                law: TorqueLawSpec::Table { speed, torque },
            }
        }
    };
    r.spec.loads.push(LoadSpec {
        name,
        body,
        origin,
        kind,
    });
    Ok(())
}

fn mount(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&[
        "name",
        "link",
        "axis",
        "axial_stiffness",
        "radial_stiffness",
        "axial_damping",
        "radial_damping",
        "damping_time",
        "chocked",
    ])?;
    let kids = e.children(&["origin"])?;
    if let Some(o) = e.one(&kids, "origin")?
        && o.opt("rpy").is_some()
    {
        return Err(o.attr_err("rpy", "a mount's orientation is its 'axis' attribute"));
    }
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let damping = match (
        e.opt("damping_time"),
        e.opt("axial_damping"),
        e.opt("radial_damping"),
    ) {
        (Some(_), None, None) => MountDampingSpec::Time(e.num("damping_time", Dim::Time)?),
        (Some(_), _, _) => {
            return Err(e.err("give 'damping_time' or 'axial_damping'/'radial_damping', not both"));
        }
        _ => MountDampingSpec::Coefficients {
            axial: e.num_or("axial_damping", Dim::Damping, 0.0)?,
            radial: e.num_or("radial_damping", Dim::Damping, 0.0)?,
        },
    };
    r.spec.mounts.push(MountSpec {
        name,
        body: e.req("link")?.into(),
        position: origin(e, &kids, true)?.xyz,
        axis: e.vec_or("axis", Dim::Ratio, [0.0, 0.0, 1.0])?,
        axial_stiffness: e.num("axial_stiffness", Dim::Stiffness)?,
        radial_stiffness: e.num("radial_stiffness", Dim::Stiffness)?,
        damping,
        chocked: e.flag("chocked", false)?,
    });
    Ok(())
}

fn coupling_joint(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&[
        "name",
        "parent",
        "child",
        "axial_stiffness",
        "bending_stiffness",
        "length",
        "translational_damping",
        "rotational_damping",
    ])?;
    let kids = e.children(&["origin", "limits"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    let limits = match e.one(&kids, "limits")? {
        Some(l) => {
            l.attrs(&["dx_min", "dx_max", "dy", "dz", "theta_y", "theta_z"])?;
            l.children(&[])?;
            Some(MisalignmentLimits {
                dx_min: l.num("dx_min", Dim::Length)?,
                dx_max: l.num("dx_max", Dim::Length)?,
                dy: l.num("dy", Dim::Length)?,
                dz: l.num("dz", Dim::Length)?,
                theta_y: l.num("theta_y", Dim::Angle)?,
                theta_z: l.num("theta_z", Dim::Angle)?,
            })
        }
        None => None,
    };
    r.spec.coupling_joints.push(CouplingJointSpec {
        name,
        parent,
        child,
        origin,
        axial_stiffness: e.num("axial_stiffness", Dim::Stiffness)?,
        bending_stiffness: e.num("bending_stiffness", Dim::RotationalStiffness)?,
        length: e.num("length", Dim::Length)?,
        translational_damping: e.num_or("translational_damping", Dim::Damping, 0.0)?,
        rotational_damping: e.num_or("rotational_damping", Dim::RotationalDamping, 0.0)?,
        limits,
    });
    Ok(())
}

fn quill_shaft(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&[
        "name",
        "parent",
        "child",
        "length",
        "outer_diameter",
        "inner_diameter",
        "youngs_modulus",
        "shear_modulus",
        "density",
        "split_mass",
        "damping_time",
    ])?;
    let kids = e.children(&["origin"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    r.spec.quill_shafts.push(QuillShaftSpec {
        name,
        parent,
        child,
        origin,
        length: e.num("length", Dim::Length)?,
        outer_diameter: e.num("outer_diameter", Dim::Length)?,
        inner_diameter: e.num_or("inner_diameter", Dim::Length, 0.0)?,
        youngs_modulus: e.num("youngs_modulus", Dim::Modulus)?,
        shear_modulus: e.num("shear_modulus", Dim::Modulus)?,
        density: e.num("density", Dim::Density)?,
        split_mass: e.flag("split_mass", false)?,
        damping_time: e.num_or("damping_time", Dim::Time, 0.0)?,
    });
    Ok(())
}

fn analysis(e: &El<'_, '_>) -> R<AnalysisSpec> {
    e.attrs(&[
        "step",
        "rho_inf",
        "end_time",
        "output_interval",
        "settle_window",
        "settle_tolerance",
        "average_window",
        "steady_tolerance",
        "start",
    ])?;
    e.children(&[])?;
    let d = AnalysisSpec::default();
    Ok(AnalysisSpec {
        step: e.num_or("step", Dim::Time, d.step)?,
        rho_inf: e.num_or("rho_inf", Dim::Ratio, d.rho_inf)?,
        end_time: e.num_or("end_time", Dim::Time, d.end_time)?,
        output_interval: e.num_or("output_interval", Dim::Time, d.output_interval)?,
        settle_window: e.num_opt("settle_window", Dim::Time)?,
        settle_tolerance: e.num_opt("settle_tolerance", Dim::Ratio)?,
        average_window: e.num_opt("average_window", Dim::Time)?,
        steady_tolerance: e.num_opt("steady_tolerance", Dim::Ratio)?,
        start_from_rest: e.choice("start", &["as_given", "rest_equilibrium"], Some("as_given"))?
            == "rest_equilibrium",
    })
}

fn output(e: &El<'_, '_>) -> R<OutputSpec> {
    let kind = e.choice(
        "type",
        &["speed", "position", "spin_angle", "element"],
        None,
    )?;
    let extra: &[&str] = match kind {
        "speed" => &["link", "axis"],
        "position" => &["link", "component"],
        "spin_angle" => &["a", "b"],
        _ => &["element", "quantity"],
    };
    let mut allowed = vec!["type"];
    allowed.extend_from_slice(extra);
    e.attrs(&allowed)?;
    e.children(&[])?;
    Ok(match kind {
        "speed" => OutputSpec::Speed {
            body: e.req("link")?.into(),
            axis: e.vec_or("axis", Dim::Ratio, [1.0, 0.0, 0.0])?,
        },
        "position" => OutputSpec::Position {
            body: e.req("link")?.into(),
            component: match e.choice("component", &["x", "y", "z"], None)? {
                "x" => AxisSpec::X,
                "y" => AxisSpec::Y,
                _ => AxisSpec::Z,
            },
        },
        "spin_angle" => OutputSpec::SpinAngle {
            a: e.req("a")?.into(),
            b: e.req("b")?.into(),
        },
        _ => OutputSpec::Element {
            element: e.req("element")?.into(),
            quantity: e.req("quantity")?.into(),
        },
    })
}

/// Read every extension element, in document order.
pub(super) fn read_extensions<'a, 'i>(r: &mut Reader<'a, 'i>, kids: &[El<'a, 'i>]) -> R<()> {
    let mut gravity: Option<El<'a, 'i>> = None;
    let mut analysis_el: Option<El<'a, 'i>> = None;
    let mut velocities: Vec<(String, El<'a, 'i>)> = Vec::new();
    for e in kids {
        let once = |seen: &mut Option<El<'a, 'i>>| -> R<()> {
            if let Some(first) = seen {
                return Err(e.err(format!(
                    "<{}> may appear only once (first at line {})",
                    e.tag(),
                    first.loc().line
                )));
            }
            *seen = Some(*e);
            Ok(())
        };
        match e.tag() {
            "link" | "joint" | "material" => {}
            "gravity" => {
                once(&mut gravity)?;
                e.attrs(&["xyz"])?;
                e.children(&[])?;
                r.spec.gravity = e.vec("xyz", Dim::Acceleration)?;
            }
            "analysis" => {
                once(&mut analysis_el)?;
                r.spec.analysis = analysis(e)?;
                r.locate("analysis", e);
            }
            "marker" => {
                e.attrs(&["name", "link"])?;
                let mk = e.children(&["origin"])?;
                let name = e.req("name")?.to_string();
                r.register(&name, e)?;
                r.spec.markers.push(MarkerSpec {
                    name,
                    body: e.req("link")?.into(),
                    origin: origin(e, &mk, true)?,
                });
            }
            "initial_velocity" => {
                e.attrs(&["link", "linear", "angular"])?;
                e.children(&[])?;
                let link = e.req("link")?.to_string();
                if let Some((_, first)) = velocities.iter().find(|(l, _)| *l == link) {
                    return Err(e.err(format!(
                        "link '{link}' already has an initial velocity (line {})",
                        first.loc().line
                    )));
                }
                let lin = e.vec_or("linear", Dim::Velocity, [0.0; 3])?;
                let ang = e.vec_or("angular", Dim::AngularVelocity, [0.0; 3])?;
                let Some(b) = r.spec.bodies.iter_mut().find(|b| b.name == link) else {
                    return Err(e.attr_err("link", format!("link '{link}' does not exist")));
                };
                b.velocity = lin;
                b.angular_velocity = ang;
                velocities.push((link, *e));
            }
            "loop_joint" => loop_joint(r, e)?,
            "bushing" => bushing(r, e)?,
            "bearing" => bearing(r, e)?,
            "torsional_spring" => torsional_spring(r, e)?,
            "prescribed_speed" => prescribed_speed(r, e)?,
            "load" => load(r, e)?,
            "mount" => mount(r, e)?,
            "coupling_joint" => coupling_joint(r, e)?,
            "coupling" => super::couplings::coupling(r, e)?,
            "ball_bearing" => super::couplings::ball_bearing(r, e)?,
            "quill_shaft" => quill_shaft(r, e)?,
            "gear_mesh" => super::gear_mesh::gear_mesh(r, e)?,
            "flexible_body" => super::flexible::flexible_body(r, e)?,
            "output" => {
                let o = output(e)?;
                r.spec.outputs.push(o);
                let key = format!("output {}", r.spec.outputs.len());
                r.locate(&key, e);
            }
            other => return Err(e.err(format!("unknown element <{other}>"))),
        }
    }
    Ok(())
}
