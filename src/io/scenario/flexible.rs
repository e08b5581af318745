//! Reading and writing `<flexible_body>`: a shaft line as a beam-line description or
//! imported Matrix Market matrices, its interfaces, bearing supports and mode selection
//! (issue 4). Its numbers go through the attribute tables of the body and its sub-elements
//! ([`crate::spec::attributes`]).

use super::ScenarioError;
use super::attributes::{names, read_all, read_table as read_all_of, write_table};
use super::extensions::six;
use super::read::{Reader, origin};
use super::units::Dim;
use super::write::{X, six as write_six};
use super::xml::El;
use crate::spec::attributes::*;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

fn segment(e: &El<'_, '_>) -> R<SegmentSpec> {
    e.attrs(&names(&SEGMENT_ATTRIBUTES))?;
    e.children(&[])?;
    let mut s = SegmentSpec {
        x_start: 0.0,
        x_end: 0.0,
        outer_diameter: 0.0,
        inner_diameter: 0.0,
        youngs_modulus: 0.0,
        shear_modulus: 0.0,
        density: 0.0,
        max_element_length: 0.0,
    };
    read_all(e, &SEGMENT_ATTRIBUTES, &mut s)?;
    Ok(s)
}

fn interface(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<InterfaceSpec> {
    let mut allowed = vec!["name"];
    allowed.extend(names(&INTERFACE_ATTRIBUTES));
    allowed.extend(["link", "connection"]);
    e.attrs(&allowed)?;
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
    let mut i = InterfaceSpec {
        name,
        station: 0.0,
        body: e.req("link")?.into(),
        connection,
    };
    read_all(e, &INTERFACE_ATTRIBUTES, &mut i)?;
    Ok(i)
}

fn of_tag<'b, 'a, 'i>(
    kids: &'b [El<'a, 'i>],
    tag: &'static str,
) -> impl Iterator<Item = &'b El<'a, 'i>> {
    kids.iter().filter(move |k| k.tag() == tag)
}

/// Read a `<flexible_body>`.
pub(super) fn flexible_body(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    let mut allowed = vec!["name", "modes"];
    allowed.extend(names(
        CUTOFF_ATTRIBUTES.iter().chain(&MODAL_DAMPING_ATTRIBUTES),
    ));
    e.attrs(&allowed)?;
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
                    let mut allowed = names(&FE_NODE_ATTRIBUTES);
                    allowed.push("first_dof");
                    n.attrs(&allowed)?;
                    n.children(&[])?;
                    let mut node = FeNodeSpec {
                        station: 0.0,
                        first_dof: 0,
                    };
                    read_all(n, &FE_NODE_ATTRIBUTES, &mut node)?;
                    node.first_dof = n
                        .count("first_dof")?
                        .ok_or_else(|| n.err("missing required attribute 'first_dof'"))?;
                    Ok(node)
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
                let mut allowed = vec!["name"];
                allowed.extend(names(&POINT_MASS_ATTRIBUTES));
                p.attrs(&allowed)?;
                p.children(&[])?;
                let mut m = PointMassSpec {
                    name: p.req("name")?.to_string(),
                    station: 0.0,
                    mass: 0.0,
                    polar_inertia: 0.0,
                    diametral_inertia: 0.0,
                };
                r.register(&m.name, p)?;
                read_all(p, &POINT_MASS_ATTRIBUTES, &mut m)?;
                point_masses.push(m);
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
        let mut allowed = vec!["name"];
        allowed.extend(names(&SUPPORT_ATTRIBUTES));
        allowed.push("type");
        s.attrs(&allowed)?;
        s.children(&[])?;
        let sname = s.req("name")?.to_string();
        r.register(&sname, s)?;
        let mut support = SupportSpec {
            name: sname,
            station: 0.0,
            kind: match s.choice("type", &["lateral", "lateral_axial"], Some("lateral"))? {
                "lateral" => SupportKind::Lateral,
                _ => SupportKind::LateralAxial,
            },
        };
        read_all(s, &SUPPORT_ATTRIBUTES, &mut support)?;
        supports.push(support);
    }
    let cutoff = CUTOFF_ATTRIBUTES[0].name;
    let modes = match (e.count("modes")?, e.opt(cutoff)) {
        (Some(n), None) => ModeSelection::Count(n),
        (None, Some(_)) => ModeSelection::Cutoff(0.0),
        (None, None) => return Err(e.err("missing 'modes' (a count) or 'cutoff_frequency'")),
        _ => return Err(e.err("give 'modes' or 'cutoff_frequency', not both")),
    };
    let mut f = FlexibleBodySpec {
        name,
        origin: origin(e, &kids, true)?,
        model,
        interfaces,
        supports,
        modes,
        modal_damping: 0.0,
    };
    read_all_of(e, &f.attributes(), &mut f)?;
    r.spec.flexible_bodies.push(f);
    Ok(())
}

/// `<flexible_body>` in plain SI numbers.
pub(super) fn write_flexible_body(f: &FlexibleBodySpec) -> X {
    let mut x = X::new("flexible_body").a("name", f.name.clone());
    if let ModeSelection::Count(n) = f.modes {
        x = x.a("modes", n.to_string());
    }
    x = write_table(x, f.attributes(), f).origin(&f.origin);
    match &f.model {
        FlexModelSpec::BeamLine {
            segments,
            point_masses,
        } => {
            for s in segments {
                x = x.k(write_table(X::new("segment"), &SEGMENT_ATTRIBUTES, s));
            }
            for p in point_masses {
                let m = X::new("point_mass").a("name", p.name.clone());
                x = x.k(write_table(m, &POINT_MASS_ATTRIBUTES, p));
            }
        }
        FlexModelSpec::Imported {
            mass_file,
            stiffness_file,
            nodes,
        } => {
            x = x.k(X::new("import")
                .a("mass", mass_file.clone())
                .a("stiffness", stiffness_file.clone()));
            for n in nodes {
                x = x.k(write_table(X::new("fe_node"), &FE_NODE_ATTRIBUTES, n)
                    .a("first_dof", n.first_dof.to_string()));
            }
        }
    }
    for i in &f.interfaces {
        let e = write_table(
            X::new("interface").a("name", i.name.clone()),
            &INTERFACE_ATTRIBUTES,
            i,
        )
        .a("link", i.body.clone());
        x = x.k(match &i.connection {
            InterfaceConnection::Fixed => e.a("connection", "fixed"),
            InterfaceConnection::Bushing { stiffness, damping } => e
                .a("connection", "bushing")
                .k(write_six("stiffness", stiffness))
                .k(write_six("damping", damping)),
        });
    }
    for s in &f.supports {
        x = x.k(write_table(
            X::new("support").a("name", s.name.clone()),
            &SUPPORT_ATTRIBUTES,
            s,
        )
        .a(
            "type",
            match s.kind {
                SupportKind::Lateral => "lateral",
                SupportKind::LateralAxial => "lateral_axial",
            },
        ));
    }
    x
}
