//! Reading and writing `<coupling>` and `<ball_bearing>` (schema: `scenarios/README.md`,
//! "Couplings" and "Ball bearings").
//!
//! A coupling's type selects the attributes it accepts; every other attribute is an error
//! at its position, so a parameter of another type (say `backlash` on an elastomeric
//! coupling) is never silently ignored. Tables are `<point .../>` children, one row each.
//! The numbers go through the types' attribute tables ([`crate::spec::attributes`]).

use super::ScenarioError;
use super::attributes::{names, read_all, read_table, write_table};
use super::extensions::two_body;
use super::read::Reader;
use super::units::Dim;
use super::write::{X, two};
use super::xml::El;
use crate::elements::bearing::hertz_ball::{Arrangement, BallBearingGeometry, Material};
use crate::elements::coupling::diaphragm::DiaphragmPlate;
use crate::spec::attributes::*;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

/// The spring-damper pairs `<what>_stiffness` and `<what>_damping` (read by the table).
const SD: SpringDamperSpec = SpringDamperSpec {
    stiffness: 0.0,
    damping: 0.0,
};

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

/// The type `ty` with its numbers zero (the table reads them), its tables and children read.
fn kind(e: &El<'_, '_>, kids: &[El<'_, '_>], ty: &str) -> R<CouplingKindSpec> {
    Ok(match ty {
        "flange" => CouplingKindSpec::Flange,
        "gear" => CouplingKindSpec::Gear {
            radial: SD,
            bending: SD,
            torsion: SD,
            backlash: 0.0,
            smoothing: 0.0,
            axial: match e.one(kids, "axial_friction")? {
                Some(a) => {
                    a.attrs(&names(&AXIAL_FRICTION_ATTRIBUTES))?;
                    a.children(&[])?;
                    let mut x = GearAxialSpec {
                        stiffness: 0.0,
                        damping: 0.0,
                        friction: 0.0,
                        pitch_radius: 0.0,
                        pressure_angle: 0.0,
                        friction_force: 0.0,
                    };
                    read_all(&a, &AXIAL_FRICTION_ATTRIBUTES, &mut x)?;
                    Some(x)
                }
                None => None,
            },
            mancuso: match e.one(kids, "mancuso")? {
                Some(m) => {
                    m.attrs(&names(&MANCUSO_ATTRIBUTES))?;
                    m.children(&[])?;
                    let mut x = MancusoSpec {
                        friction: 0.0,
                        pitch_radius: 0.0,
                        contact_angle: 0.0,
                        crown_radius: 0.0,
                        sharpness: 0.0,
                    };
                    read_all(&m, &MANCUSO_ATTRIBUTES, &mut x)?;
                    Some(x)
                }
                None => None,
            },
        },
        "disc" => {
            let t = points(
                e,
                kids,
                &[("deflection", Dim::Length), ("force", Dim::Force)],
            )?;
            CouplingKindSpec::Disc {
                deflection: t[0].clone(),
                force: t[1].clone(),
                axial_damping: 0.0,
                radial: SD,
                bending: SD,
                torsion: SD,
            }
        }
        "diaphragm" => {
            let (speed, axial_stiffness) = if kids.iter().any(|k| k.tag() == "point") {
                let t = points(
                    e,
                    kids,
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
                    outer_radius: 0.0,
                    hub_radius: 0.0,
                    thickness: 0.0,
                    youngs_modulus: 0.0,
                    poisson: 0.0,
                },
                speed,
                axial_stiffness,
                axial_damping: 0.0,
                radial: SD,
                bending_damping: 0.0,
                torsion: SD,
            }
        }
        "fluid" => {
            let t = points(
                e,
                kids,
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
                slip: 0.0,
            }
        }
        _ => CouplingKindSpec::Elastomeric {
            axial: SD,
            radial: SD,
            bending: SD,
            torsion: SD,
        },
    })
}

/// `<coupling type=... name parent child ...>`.
pub(super) fn coupling(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let ty = e.choice("type", &CouplingKindSpec::TYPES, None)?;
    let mut allowed = vec!["name", "type", "parent", "child"];
    let mut children = vec!["origin"];
    match ty {
        "gear" => children.extend_from_slice(&["axial_friction", "mancuso"]),
        "disc" | "diaphragm" => children.push("point"),
        "fluid" => {
            allowed.push("speed_source");
            children.push("point");
        }
        _ => {}
    }
    let table = CouplingKindSpec::attributes_of(ty);
    allowed.extend(names(table));
    e.attrs(&allowed)?;
    let kids = e.children(&children)?;
    let (name, parent, child, origin) = two_body(r, e, &kids, None)?;
    let mut c = CouplingSpec {
        name,
        parent,
        child,
        origin,
        kind: kind(e, &kids, ty)?,
    };
    read_table(e, &c.attributes(), &mut c)?;
    r.spec.couplings.push(c);
    Ok(())
}

/// `<ball_bearing name parent child library="uuv1".."uuv4" | geometry ...>`.
pub(super) fn ball_bearing(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut allowed = vec!["name", "parent", "child"];
    allowed.extend(names(&BALL_BEARING_ATTRIBUTES));
    let mut geometry = names(&BALL_PITCH_ATTRIBUTES);
    geometry.push("ball_count");
    geometry.extend(names(
        BALL_SIZE_ATTRIBUTES
            .iter()
            .chain(&DEEP_GROOVE_ATTRIBUTES)
            .chain(&ANGULAR_CONTACT_ATTRIBUTES)
            .chain(&BALL_MATERIAL_ATTRIBUTES),
    ));
    let library = e.opt("library").is_some();
    if library {
        allowed.push("library");
        if let Some(a) = geometry.iter().find(|a| e.opt(a).is_some()) {
            return Err(e.attr_err(
                a,
                "give a 'library' entry or an explicit geometry, not both",
            ));
        }
    } else {
        allowed.extend(geometry);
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
        let (clearance, angle) = (
            DEEP_GROOVE_ATTRIBUTES[0].name,
            ANGULAR_CONTACT_ATTRIBUTES[0].name,
        );
        let arrangement = match (e.opt(clearance), e.opt(angle)) {
            (Some(_), Some(_)) => {
                return Err(e.attr_err(
                    angle,
                    "give 'radial_clearance' (deep groove) or 'contact_angle' (angular contact), not both",
                ));
            }
            (_, Some(_)) => Arrangement::AngularContact { contact_angle: 0.0 },
            _ => Arrangement::DeepGroove {
                radial_clearance: 0.0,
            },
        };
        let ball_count = e.count("ball_count")?.ok_or_else(|| {
            e.err("missing required attribute 'ball_count' (or a 'library' entry)")
        })?;
        let m = Material {
            elastic_modulus: 0.0,
            poisson_ratio: 0.0,
        };
        BallBearingSource::Geometry(BallBearingGeometry {
            pitch_diameter: 0.0,
            ball_count,
            ball_diameter: 0.0,
            inner_groove_radius: 0.0,
            outer_groove_radius: 0.0,
            arrangement,
            ball_material: m,
            ring_material: m,
        })
    };
    let mut b = BallBearingSpec {
        name,
        parent,
        child,
        origin,
        source,
        damping: 0.0,
        cage_angle: 0.0,
    };
    read_table(e, &b.attributes(), &mut b)?;
    r.spec.ball_bearings.push(b);
    Ok(())
}

/// `<coupling>` in plain SI numbers.
pub(super) fn write_coupling(c: &CouplingSpec) -> X {
    let x = two("coupling", &c.name, &c.parent, &c.child).a("type", c.kind.type_name());
    let mut x = match &c.kind {
        CouplingKindSpec::Fluid { source, .. } => x.a(
            "speed_source",
            match source {
                FluidSpeedSpec::Input => "input",
                FluidSpeedSpec::Slip => "slip",
            },
        ),
        _ => x,
    };
    x = write_table(x, c.kind.attributes(), c);
    match &c.kind {
        CouplingKindSpec::Flange | CouplingKindSpec::Elastomeric { .. } => {}
        CouplingKindSpec::Gear { axial, mancuso, .. } => {
            if let Some(a) = axial {
                x = x.k(write_table(
                    X::new("axial_friction"),
                    &AXIAL_FRICTION_ATTRIBUTES,
                    a,
                ));
            }
            if let Some(m) = mancuso {
                x = x.k(write_table(X::new("mancuso"), &MANCUSO_ATTRIBUTES, m));
            }
        }
        CouplingKindSpec::Disc {
            deflection, force, ..
        } => {
            for (d, f) in deflection.iter().zip(force) {
                x = x.k(X::new("point").n("deflection", *d).n("force", *f));
            }
        }
        CouplingKindSpec::Diaphragm {
            speed,
            axial_stiffness,
            ..
        } => {
            for (s, k) in speed.iter().zip(axial_stiffness) {
                x = x.k(X::new("point").n("speed", *s).n("axial_stiffness", *k));
            }
        }
        CouplingKindSpec::Fluid {
            speed,
            stiffness,
            damping,
            ..
        } => {
            for i in 0..speed.len() {
                x = x.k(X::new("point")
                    .n("speed", speed[i])
                    .n("stiffness", stiffness[i])
                    .n("damping", damping[i]));
            }
        }
    }
    x.origin(&c.origin)
}

/// `<ball_bearing>` in plain SI numbers.
pub(super) fn write_ball_bearing(b: &BallBearingSpec) -> X {
    let mut x = two("ball_bearing", &b.name, &b.parent, &b.child);
    let [pitch, sizes, arrangement, materials] = b.geometry_attributes();
    match &b.source {
        BallBearingSource::Table1(n) => x = x.a("library", format!("uuv{n}")),
        BallBearingSource::Geometry(g) => {
            x = write_table(x, pitch, b).a("ball_count", g.ball_count.to_string());
            x = write_table(x, sizes.iter().chain(arrangement).chain(materials), b);
        }
    }
    write_table(x, &BALL_BEARING_ATTRIBUTES, b).origin(&b.origin)
}
