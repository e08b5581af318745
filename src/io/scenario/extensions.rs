//! The drivetrain extension elements (everything URDF lacks), read with roxmltree. Values
//! may carry unit suffixes (see [`super::units`]); references are checked by
//! [`ModelSpec::validate`](crate::spec::ModelSpec::validate) and reported at the
//! referring element.

use super::ScenarioError;
use super::attributes::{names, read_all};
use super::read::{Reader, origin};
use super::units::Dim;
use super::xml::El;
use crate::spec::attributes::{ANALYSIS_ATTRIBUTES, ANALYSIS_OPTIONAL};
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

/// `<table x="..." y="..."/>` with the given attribute names and dimensions.
pub(super) fn table(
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

fn analysis(e: &El<'_, '_>) -> R<AnalysisSpec> {
    let mut allowed = names(&ANALYSIS_ATTRIBUTES);
    allowed.extend(ANALYSIS_OPTIONAL.iter().map(|o| o.info.name));
    allowed.push("start");
    e.attrs(&allowed)?;
    e.children(&[])?;
    let mut a = AnalysisSpec::default();
    read_all(e, &ANALYSIS_ATTRIBUTES, &mut a)?;
    for o in &ANALYSIS_OPTIONAL {
        *(o.field)(&mut a) = e.num_opt(o.info.name, o.dim)?;
    }
    a.start_from_rest = e.choice("start", &["as_given", "rest_equilibrium"], Some("as_given"))?
        == "rest_equilibrium";
    Ok(a)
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
            "output" => {
                let o = output(e)?;
                r.spec.outputs.push(o);
                let key = format!("output {}", r.spec.outputs.len());
                r.locate(&key, e);
            }
            other => match ElementKind::from_tag(other) {
                Some(kind) => read_element(r, e, kind)?,
                None => return Err(e.err(format!("unknown element <{other}>"))),
            },
        }
    }
    Ok(())
}

/// Read an element of kind `kind`.
fn read_element(r: &mut Reader<'_, '_>, e: &El<'_, '_>, kind: ElementKind) -> R<()> {
    use super::{connectors as c, couplings, flexible, gear_mesh};
    match kind {
        ElementKind::Bushing => c::bushing(r, e),
        ElementKind::Bearing => c::bearing(r, e),
        ElementKind::TorsionalSpring => c::torsional_spring(r, e),
        ElementKind::PrescribedSpeed => c::prescribed_speed(r, e),
        ElementKind::Load => c::load(r, e),
        ElementKind::Mount => c::mount(r, e),
        ElementKind::CouplingJoint => c::coupling_joint(r, e),
        ElementKind::Coupling => couplings::coupling(r, e),
        ElementKind::BallBearing => couplings::ball_bearing(r, e),
        ElementKind::GearMesh => gear_mesh::gear_mesh(r, e),
        ElementKind::QuillShaft => c::quill_shaft(r, e),
        ElementKind::FlexibleBody => flexible::flexible_body(r, e),
    }
}
