//! `<flexible_body>`: a shaft line as a beam-line description or imported Matrix Market
//! matrices, its interfaces, bearing supports and mode selection (issue 4).

use super::ScenarioError;
use super::extensions::six;
use super::read::{Reader, origin};
use super::units::Dim;
use super::xml::El;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

fn segment(e: &El<'_, '_>) -> R<SegmentSpec> {
    e.attrs(&[
        "x_start",
        "x_end",
        "outer_diameter",
        "inner_diameter",
        "youngs_modulus",
        "shear_modulus",
        "density",
        "max_element_length",
    ])?;
    e.children(&[])?;
    Ok(SegmentSpec {
        x_start: e.num("x_start", Dim::Length)?,
        x_end: e.num("x_end", Dim::Length)?,
        outer_diameter: e.num("outer_diameter", Dim::Length)?,
        inner_diameter: e.num_or("inner_diameter", Dim::Length, 0.0)?,
        youngs_modulus: e.num("youngs_modulus", Dim::Modulus)?,
        shear_modulus: e.num("shear_modulus", Dim::Modulus)?,
        density: e.num("density", Dim::Density)?,
        max_element_length: e.num("max_element_length", Dim::Length)?,
    })
}

fn interface(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<InterfaceSpec> {
    e.attrs(&["name", "station", "link", "connection"])?;
    let kids = e.children(&["stiffness", "damping"])?;
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let connection = match e.choice("connection", &["fixed", "bushing"], Some("fixed"))? {
        "fixed" => {
            if let Some(k) = kids.first() {
                return Err(k.err("a fixed interface takes no stiffness or damping"));
            }
            InterfaceConnection::Fixed
        }
        _ => {
            let get = |tag: &str, lin: Dim, rot: Dim| -> R<[f64; 6]> {
                match e.one(&kids, tag)? {
                    Some(k) => six(&k, lin, rot),
                    None => Ok([0.0; 6]),
                }
            };
            InterfaceConnection::Bushing {
                stiffness: get("stiffness", Dim::Stiffness, Dim::RotationalStiffness)?,
                damping: get("damping", Dim::Damping, Dim::RotationalDamping)?,
            }
        }
    };
    Ok(InterfaceSpec {
        name,
        station: e.num("station", Dim::Length)?,
        body: e.req("link")?.into(),
        connection,
    })
}

fn of_tag<'b, 'a, 'i>(
    kids: &'b [El<'a, 'i>],
    tag: &'static str,
) -> impl Iterator<Item = &'b El<'a, 'i>> {
    kids.iter().filter(move |k| k.tag() == tag)
}

/// Read a `<flexible_body>`.
pub(super) fn flexible_body(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&["name", "modes", "cutoff_frequency", "modal_damping"])?;
    let kids = e.children(&[
        "origin",
        "segment",
        "point_mass",
        "import",
        "fe_node",
        "interface",
        "support",
    ])?;
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let of = |tag: &'static str| of_tag(&kids, tag);
    let model = match e.one(&kids, "import")? {
        Some(imp) => {
            if let Some(k) = of("segment").chain(of("point_mass")).next() {
                return Err(
                    k.err("an imported flexible body has no beam-line segments or point masses")
                );
            }
            imp.attrs(&["mass", "stiffness"])?;
            imp.children(&[])?;
            let nodes = of("fe_node")
                .map(|n| {
                    n.attrs(&["station", "first_dof"])?;
                    n.children(&[])?;
                    Ok(FeNodeSpec {
                        station: n.num("station", Dim::Length)?,
                        first_dof: n
                            .count("first_dof")?
                            .ok_or_else(|| n.err("missing required attribute 'first_dof'"))?,
                    })
                })
                .collect::<R<Vec<_>>>()?;
            FlexModelSpec::Imported {
                mass_file: imp.req("mass")?.into(),
                stiffness_file: imp.req("stiffness")?.into(),
                nodes,
            }
        }
        None => {
            if let Some(k) = of("fe_node").next() {
                return Err(
                    k.err("<fe_node> belongs to an imported model (<import mass stiffness>)")
                );
            }
            let segments = of("segment").map(segment).collect::<R<Vec<_>>>()?;
            let mut point_masses = Vec::new();
            for p in of("point_mass") {
                p.attrs(&[
                    "name",
                    "station",
                    "mass",
                    "polar_inertia",
                    "diametral_inertia",
                ])?;
                p.children(&[])?;
                let pname = p.req("name")?.to_string();
                r.register(&pname, p)?;
                point_masses.push(PointMassSpec {
                    name: pname,
                    station: p.num("station", Dim::Length)?,
                    mass: p.num("mass", Dim::Mass)?,
                    polar_inertia: p.num_or("polar_inertia", Dim::Inertia, 0.0)?,
                    diametral_inertia: p.num_or("diametral_inertia", Dim::Inertia, 0.0)?,
                });
            }
            FlexModelSpec::BeamLine {
                segments,
                point_masses,
            }
        }
    };
    let mut interfaces = Vec::new();
    for i in of("interface") {
        interfaces.push(interface(r, i)?);
    }
    let mut supports = Vec::new();
    for s in of("support") {
        s.attrs(&["name", "station", "type"])?;
        s.children(&[])?;
        let sname = s.req("name")?.to_string();
        r.register(&sname, s)?;
        supports.push(SupportSpec {
            name: sname,
            station: s.num("station", Dim::Length)?,
            kind: match s.choice("type", &["lateral", "lateral_axial"], Some("lateral"))? {
                "lateral" => SupportKind::Lateral,
                _ => SupportKind::LateralAxial,
            },
        });
    }
    let modes = match (
        e.count("modes")?,
        e.num_opt("cutoff_frequency", Dim::Frequency)?,
    ) {
        (Some(n), None) => ModeSelection::Count(n),
        (None, Some(f)) => ModeSelection::Cutoff(f),
        (None, None) => return Err(e.err("missing 'modes' (a count) or 'cutoff_frequency'")),
        _ => return Err(e.err("give 'modes' or 'cutoff_frequency', not both")),
    };
    r.spec.flexible_bodies.push(FlexibleBodySpec {
        name,
        origin: origin(e, &kids, true)?,
        model,
        interfaces,
        supports,
        modes,
        modal_damping: e.num_or("modal_damping", Dim::Ratio, 0.0)?,
    });
    Ok(())
}
