//! Reading and writing `<coupling>` and `<ball_bearing>` (schema: `scenarios/README.md`,
//! "Couplings" and "Ball bearings").
//!
//! A coupling's type selects the attributes it accepts; every other attribute is an error
//! at its position, so a parameter of another type (say `backlash` on an elastomeric
//! coupling) is never silently ignored. Tables are `<point .../>` children, one row each.

use super::ScenarioError;
use super::extensions::two_body;
use super::read::Reader;
use super::units::Dim;
use super::write::X;
use super::xml::El;
use crate::elements::bearing::hertz_ball::{Arrangement, BallBearingGeometry, Material};
use crate::elements::coupling::diaphragm::DiaphragmPlate;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

/// Coupling types, in the order of the schema.
const TYPES: [&str; 6] = [
    "flange",
    "gear",
    "disc",
    "diaphragm",
    "fluid",
    "elastomeric",
];

/// The spring-damper attribute pairs `<what>_stiffness` and `<what>_damping`.
fn sd(e: &El<'_, '_>, what: &str, rotational: bool) -> R<SpringDamperSpec> {
    let (k, c) = if rotational {
        (Dim::RotationalStiffness, Dim::RotationalDamping)
    } else {
        (Dim::Stiffness, Dim::Damping)
    };
    Ok(SpringDamperSpec {
        stiffness: e.num_or(&format!("{what}_stiffness"), k, 0.0)?,
        damping: e.num_or(&format!("{what}_damping"), c, 0.0)?,
    })
}

/// The `<point>` rows of a table, each with the attributes `cols` (all required); at least
/// two rows.
fn points(e: &El<'_, '_>, kids: &[El<'_, '_>], cols: &[(&str, Dim)]) -> R<Vec<Vec<f64>>> {
    let names: Vec<&str> = cols.iter().map(|c| c.0).collect();
    let mut out = vec![Vec::new(); cols.len()];
    for p in kids.iter().filter(|k| k.tag() == "point") {
        p.attrs(&names)?;
        p.children(&[])?;
        for (i, (n, d)) in cols.iter().enumerate() {
            out[i].push(p.num(n, *d)?);
        }
    }
    if out[0].len() < 2 {
        return Err(e.err(format!(
            "a {} coupling needs a table of at least two <point {}/> rows, got {}",
            e.opt("type").unwrap_or(""),
            names
                .iter()
                .map(|n| format!("{n}=\"..\""))
                .collect::<Vec<_>>()
                .join(" "),
            out[0].len()
        )));
    }
    Ok(out)
}

const SD_ATTRS: [&str; 8] = [
    "axial_stiffness",
    "axial_damping",
    "radial_stiffness",
    "radial_damping",
    "bending_stiffness",
    "bending_damping",
    "torsional_stiffness",
    "torsional_damping",
];

/// `<coupling type=... name parent child ...>`.
pub(super) fn coupling(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let ty = e.choice("type", &TYPES, None)?;
    let mut allowed = vec!["name", "type", "parent", "child"];
    let mut children = vec!["origin"];
    match ty {
        "flange" => {}
        "gear" => {
            allowed.extend_from_slice(&SD_ATTRS[2..]);
            allowed.extend_from_slice(&["backlash", "smoothing"]);
            children.extend_from_slice(&["axial_friction", "mancuso"]);
        }
        "disc" => {
            allowed.push("axial_damping");
            allowed.extend_from_slice(&SD_ATTRS[2..]);
            children.push("point");
        }
        "diaphragm" => {
            allowed.extend_from_slice(&[
                "outer_radius",
                "hub_radius",
                "thickness",
                "youngs_modulus",
                "poisson",
                "axial_damping",
                "radial_stiffness",
                "radial_damping",
                "bending_damping",
                "torsional_stiffness",
                "torsional_damping",
            ]);
            children.push("point");
        }
        "fluid" => {
            allowed.extend_from_slice(&["speed_source", "slip"]);
            children.push("point");
        }
        _ => allowed.extend_from_slice(&SD_ATTRS),
    }
    e.attrs(&allowed)?;
    let kids = e.children(&children)?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    let kind = match ty {
        "flange" => CouplingKindSpec::Flange,
        "gear" => {
            let axial = match e.one(&kids, "axial_friction")? {
                Some(a) => {
                    a.attrs(&[
                        "stiffness",
                        "damping",
                        "friction",
                        "pitch_radius",
                        "pressure_angle",
                        "friction_force",
                    ])?;
                    a.children(&[])?;
                    Some(GearAxialSpec {
                        stiffness: a.num("stiffness", Dim::Stiffness)?,
                        damping: a.num_or("damping", Dim::Damping, 0.0)?,
                        friction: a.num("friction", Dim::Ratio)?,
                        pitch_radius: a.num("pitch_radius", Dim::Length)?,
                        pressure_angle: a.num("pressure_angle", Dim::Angle)?,
                        friction_force: a.num_or("friction_force", Dim::Force, 0.0)?,
                    })
                }
                None => None,
            };
            let mancuso = match e.one(&kids, "mancuso")? {
                Some(m) => {
                    m.attrs(&[
                        "friction",
                        "pitch_radius",
                        "contact_angle",
                        "crown_radius",
                        "sharpness",
                    ])?;
                    m.children(&[])?;
                    Some(MancusoSpec {
                        friction: m.num("friction", Dim::Ratio)?,
                        pitch_radius: m.num("pitch_radius", Dim::Length)?,
                        contact_angle: m.num("contact_angle", Dim::Angle)?,
                        crown_radius: m.num("crown_radius", Dim::Length)?,
                        sharpness: m.num("sharpness", Dim::Angle)?,
                    })
                }
                None => None,
            };
            CouplingKindSpec::Gear {
                radial: sd(e, "radial", false)?,
                bending: sd(e, "bending", true)?,
                torsion: sd(e, "torsional", true)?,
                backlash: e.num_or("backlash", Dim::Angle, 0.0)?,
                smoothing: e.num_or("smoothing", Dim::Angle, 0.0)?,
                axial,
                mancuso,
            }
        }
        "disc" => {
            let t = points(
                e,
                &kids,
                &[("deflection", Dim::Length), ("force", Dim::Force)],
            )?;
            CouplingKindSpec::Disc {
                deflection: t[0].clone(),
                force: t[1].clone(),
                axial_damping: e.num_or("axial_damping", Dim::Damping, 0.0)?,
                radial: sd(e, "radial", false)?,
                bending: sd(e, "bending", true)?,
                torsion: sd(e, "torsional", true)?,
            }
        }
        "diaphragm" => {
            let (speed, axial_stiffness) = if kids.iter().any(|k| k.tag() == "point") {
                let t = points(
                    e,
                    &kids,
                    &[
                        ("speed", Dim::AngularVelocity),
                        ("axial_stiffness", Dim::Stiffness),
                    ],
                )?;
                (t[0].clone(), t[1].clone())
            } else {
                (Vec::new(), Vec::new())
            };
            CouplingKindSpec::Diaphragm {
                plate: DiaphragmPlate {
                    outer_radius: e.num("outer_radius", Dim::Length)?,
                    hub_radius: e.num("hub_radius", Dim::Length)?,
                    thickness: e.num("thickness", Dim::Length)?,
                    youngs_modulus: e.num("youngs_modulus", Dim::Modulus)?,
                    poisson: e.num_or("poisson", Dim::Ratio, 0.3)?,
                },
                speed,
                axial_stiffness,
                axial_damping: e.num_or("axial_damping", Dim::Damping, 0.0)?,
                radial: sd(e, "radial", false)?,
                bending_damping: e.num_or("bending_damping", Dim::RotationalDamping, 0.0)?,
                torsion: sd(e, "torsional", true)?,
            }
        }
        "fluid" => {
            let t = points(
                e,
                &kids,
                &[
                    ("speed", Dim::AngularVelocity),
                    ("stiffness", Dim::RotationalStiffness),
                    ("damping", Dim::RotationalDamping),
                ],
            )?;
            CouplingKindSpec::Fluid {
                speed: t[0].clone(),
                stiffness: t[1].clone(),
                damping: t[2].clone(),
                source: match e.choice("speed_source", &["input", "slip"], Some("input"))? {
                    "input" => FluidSpeedSpec::Input,
                    _ => FluidSpeedSpec::Slip,
                },
                slip: e.num_or("slip", Dim::AngularVelocity, 0.0)?,
            }
        }
        _ => CouplingKindSpec::Elastomeric {
            axial: sd(e, "axial", false)?,
            radial: sd(e, "radial", false)?,
            bending: sd(e, "bending", true)?,
            torsion: sd(e, "torsional", true)?,
        },
    };
    r.spec.couplings.push(CouplingSpec {
        name,
        parent,
        child,
        origin,
        kind,
    });
    Ok(())
}

const GEOMETRY_ATTRS: [&str; 11] = [
    "pitch_diameter",
    "ball_count",
    "ball_diameter",
    "inner_groove_radius",
    "outer_groove_radius",
    "radial_clearance",
    "contact_angle",
    "ball_modulus",
    "ball_poisson",
    "ring_modulus",
    "ring_poisson",
];

/// `<ball_bearing name parent child library="uuv1".."uuv4" | geometry ...>`.
pub(super) fn ball_bearing(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut allowed = vec!["name", "parent", "child", "damping", "cage_angle"];
    let library = e.opt("library").is_some();
    if library {
        allowed.push("library");
        if let Some(a) = GEOMETRY_ATTRS.iter().find(|a| e.opt(a).is_some()) {
            return Err(e.attr_err(
                a,
                "give a 'library' entry or an explicit geometry, not both",
            ));
        }
    } else {
        allowed.extend_from_slice(&GEOMETRY_ATTRS);
    }
    e.attrs(&allowed)?;
    let kids = e.children(&["origin"])?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    let source = if library {
        let n = match e.choice("library", &["uuv1", "uuv2", "uuv3", "uuv4"], None)? {
            "uuv1" => 1,
            "uuv2" => 2,
            "uuv3" => 3,
            _ => 4,
        };
        BallBearingSource::Table1(n)
    } else {
        let arrangement = match (e.opt("radial_clearance"), e.opt("contact_angle")) {
            (Some(_), Some(_)) => {
                return Err(e.attr_err(
                    "contact_angle",
                    "give 'radial_clearance' (deep groove) or 'contact_angle' (angular contact), not both",
                ));
            }
            (_, Some(_)) => Arrangement::AngularContact {
                contact_angle: e.num("contact_angle", Dim::Angle)?,
            },
            _ => Arrangement::DeepGroove {
                radial_clearance: e.num_or("radial_clearance", Dim::Length, 0.0)?,
            },
        };
        let ball_count = e.count("ball_count")?.ok_or_else(|| {
            e.err("missing required attribute 'ball_count' (or a 'library' entry)")
        })?;
        let steel = Material::STEEL;
        BallBearingSource::Geometry(BallBearingGeometry {
            pitch_diameter: e.num("pitch_diameter", Dim::Length)?,
            ball_count,
            ball_diameter: e.num("ball_diameter", Dim::Length)?,
            inner_groove_radius: e.num("inner_groove_radius", Dim::Length)?,
            outer_groove_radius: e.num("outer_groove_radius", Dim::Length)?,
            arrangement,
            ball_material: Material {
                elastic_modulus: e.num_or("ball_modulus", Dim::Modulus, steel.elastic_modulus)?,
                poisson_ratio: e.num_or("ball_poisson", Dim::Ratio, steel.poisson_ratio)?,
            },
            ring_material: Material {
                elastic_modulus: e.num_or("ring_modulus", Dim::Modulus, steel.elastic_modulus)?,
                poisson_ratio: e.num_or("ring_poisson", Dim::Ratio, steel.poisson_ratio)?,
            },
        })
    };
    r.spec.ball_bearings.push(BallBearingSpec {
        name,
        parent,
        child,
        origin,
        source,
        damping: e.num_or("damping", Dim::Damping, 0.0)?,
        cage_angle: e.num_or("cage_angle", Dim::Angle, 0.0)?,
    });
    Ok(())
}

fn two(tag: &'static str, name: &str, parent: &str, child: &str) -> X {
    X::new(tag)
        .a("name", name)
        .a("parent", parent)
        .a("child", child)
}

/// Attributes `<what>_stiffness` / `<what>_damping` when non-zero.
fn w_sd(x: X, s: &SpringDamperSpec, k: &'static str, c: &'static str) -> X {
    x.nz(k, s.stiffness).nz(c, s.damping)
}

/// `<coupling>` in plain SI numbers.
pub(super) fn write_coupling(c: &CouplingSpec) -> X {
    let mut x = two("coupling", &c.name, &c.parent, &c.child).a("type", c.kind.type_name());
    let radial = |x: X, s| w_sd(x, s, "radial_stiffness", "radial_damping");
    let bending = |x: X, s| w_sd(x, s, "bending_stiffness", "bending_damping");
    let torsion = |x: X, s| w_sd(x, s, "torsional_stiffness", "torsional_damping");
    match &c.kind {
        CouplingKindSpec::Flange => {}
        CouplingKindSpec::Gear {
            radial: r,
            bending: b,
            torsion: t,
            backlash,
            smoothing,
            axial,
            mancuso,
        } => {
            x = torsion(bending(radial(x, r), b), t)
                .nz("backlash", *backlash)
                .nz("smoothing", *smoothing);
            if let Some(a) = axial {
                x = x.k(X::new("axial_friction")
                    .n("stiffness", a.stiffness)
                    .n("damping", a.damping)
                    .n("friction", a.friction)
                    .n("pitch_radius", a.pitch_radius)
                    .n("pressure_angle", a.pressure_angle)
                    .n("friction_force", a.friction_force));
            }
            if let Some(m) = mancuso {
                x = x.k(X::new("mancuso")
                    .n("friction", m.friction)
                    .n("pitch_radius", m.pitch_radius)
                    .n("contact_angle", m.contact_angle)
                    .n("crown_radius", m.crown_radius)
                    .n("sharpness", m.sharpness));
            }
        }
        CouplingKindSpec::Disc {
            deflection,
            force,
            axial_damping,
            radial: r,
            bending: b,
            torsion: t,
        } => {
            x = torsion(
                bending(radial(x.nz("axial_damping", *axial_damping), r), b),
                t,
            );
            for (d, f) in deflection.iter().zip(force) {
                x = x.k(X::new("point").n("deflection", *d).n("force", *f));
            }
        }
        CouplingKindSpec::Diaphragm {
            plate,
            speed,
            axial_stiffness,
            axial_damping,
            radial: r,
            bending_damping,
            torsion: t,
        } => {
            x = x
                .n("outer_radius", plate.outer_radius)
                .n("hub_radius", plate.hub_radius)
                .n("thickness", plate.thickness)
                .n("youngs_modulus", plate.youngs_modulus)
                .n("poisson", plate.poisson)
                .nz("axial_damping", *axial_damping)
                .nz("bending_damping", *bending_damping);
            x = torsion(radial(x, r), t);
            for (s, k) in speed.iter().zip(axial_stiffness) {
                x = x.k(X::new("point").n("speed", *s).n("axial_stiffness", *k));
            }
        }
        CouplingKindSpec::Fluid {
            speed,
            stiffness,
            damping,
            source,
            slip,
        } => {
            x = x
                .a(
                    "speed_source",
                    match source {
                        FluidSpeedSpec::Input => "input",
                        FluidSpeedSpec::Slip => "slip",
                    },
                )
                .nz("slip", *slip);
            for i in 0..speed.len() {
                x = x.k(X::new("point")
                    .n("speed", speed[i])
                    .n("stiffness", stiffness[i])
                    .n("damping", damping[i]));
            }
        }
        CouplingKindSpec::Elastomeric {
            axial,
            radial: r,
            bending: b,
            torsion: t,
        } => {
            x = w_sd(x, axial, "axial_stiffness", "axial_damping");
            x = torsion(bending(radial(x, r), b), t);
        }
    }
    x.origin(&c.origin)
}

/// `<ball_bearing>` in plain SI numbers.
pub(super) fn write_ball_bearing(b: &BallBearingSpec) -> X {
    let mut x = two("ball_bearing", &b.name, &b.parent, &b.child);
    match &b.source {
        BallBearingSource::Table1(n) => x = x.a("library", format!("uuv{n}")),
        BallBearingSource::Geometry(g) => {
            x = x
                .n("pitch_diameter", g.pitch_diameter)
                .a("ball_count", g.ball_count.to_string())
                .n("ball_diameter", g.ball_diameter)
                .n("inner_groove_radius", g.inner_groove_radius)
                .n("outer_groove_radius", g.outer_groove_radius);
            x = match g.arrangement {
                Arrangement::DeepGroove { radial_clearance } => {
                    x.n("radial_clearance", radial_clearance)
                }
                Arrangement::AngularContact { contact_angle } => {
                    x.n("contact_angle", contact_angle)
                }
            };
            x = x
                .n("ball_modulus", g.ball_material.elastic_modulus)
                .n("ball_poisson", g.ball_material.poisson_ratio)
                .n("ring_modulus", g.ring_material.elastic_modulus)
                .n("ring_poisson", g.ring_material.poisson_ratio);
        }
    }
    x.nz("damping", b.damping)
        .nz("cage_angle", b.cage_angle)
        .origin(&b.origin)
}
