//! Writing gear meshes and flexible bodies (the element types pending in the engine).

use super::write::{X, six};
use crate::spec::*;

pub(super) fn gear_mesh(g: &GearMeshSpec) -> X {
    let mut x = X::new("gear_mesh")
        .a("name", g.name.clone())
        .a("pinion", g.pinion.clone())
        .a("gear", g.gear.clone())
        .a("carrier", g.carrier.clone())
        .a(
            "type",
            match g.kind {
                MeshKind::External => "external",
                MeshKind::Internal => "internal",
            },
        )
        .n("pinion_radius", g.pinion_radius)
        .n("gear_radius", g.gear_radius);
    x = match g.pressure_angle {
        PressureAngleSpec::Transverse(a) => x.n("transverse_pressure_angle", a),
        PressureAngleSpec::Normal(a) => x.n("normal_pressure_angle", a),
    };
    x = match g.helix {
        HelixSpec::Spur => x.a("helix", "spur"),
        HelixSpec::Single { helix_angle, hand } => {
            x.a("helix", "single").n("helix_angle", helix_angle).a(
                "hand",
                match hand {
                    HandSpec::Left => "left",
                    HandSpec::Right => "right",
                },
            )
        }
        HelixSpec::Double { helix_angle } => x.a("helix", "double").n("helix_angle", helix_angle),
    };
    x = match &g.stiffness {
        MeshStiffnessSpec::Torsional(k) => x.n("torsional_stiffness", *k),
        MeshStiffnessSpec::LineOfAction(k) => x.n("line_of_action_stiffness", *k),
        MeshStiffnessSpec::Iso6336(i) => x.k(X::new("iso6336")
            .n("normal_module", i.normal_module)
            .v("teeth", &[i.teeth[0] as f64, i.teeth[1] as f64])
            .n("face_width", i.face_width)
            .v("profile_shift", &i.profile_shift)
            .v("elastic_modulus", &i.elastic_modulus)),
    };
    x = match g.damping {
        MeshDampingSpec::Torsional(d) => x.n("damping", d),
        MeshDampingSpec::LineOfAction(d) => x.n("line_of_action_damping", d),
        MeshDampingSpec::Ratio(z) => x.n("damping_ratio", z),
    };
    x = x.n("backlash", g.backlash);
    match g.flanks {
        FlanksSpec::Both => {}
        FlanksSpec::Positive => x = x.a("loaded_flank", "positive"),
        FlanksSpec::Negative => x = x.a("loaded_flank", "negative"),
        FlanksSpec::DrivingPinion => x = x.a("loaded_flank", "driving_pinion"),
    }
    if let Some(z) = g.pinion_teeth {
        x = x.a("pinion_teeth", z.to_string());
    }
    x = x.origin(&g.origin);
    for (tag, hs) in [
        ("stiffness_harmonic", &g.stiffness_harmonics),
        ("te_harmonic", &g.te_harmonics),
    ] {
        for h in hs {
            x = x.k(X::new(tag)
                .a("order", h.order.to_string())
                .n("amplitude", h.amplitude)
                .n("phase", h.phase));
        }
    }
    x
}

pub(super) fn flexible(f: &FlexibleBodySpec) -> X {
    let mut x = X::new("flexible_body").a("name", f.name.clone());
    x = match f.modes {
        ModeSelection::Count(n) => x.a("modes", n.to_string()),
        ModeSelection::Cutoff(c) => x.n("cutoff_frequency", c),
    };
    x = x.n("modal_damping", f.modal_damping).origin(&f.origin);
    match &f.model {
        FlexModelSpec::BeamLine {
            segments,
            point_masses,
        } => {
            for s in segments {
                x = x.k(X::new("segment")
                    .n("x_start", s.x_start)
                    .n("x_end", s.x_end)
                    .n("outer_diameter", s.outer_diameter)
                    .n("inner_diameter", s.inner_diameter)
                    .n("youngs_modulus", s.youngs_modulus)
                    .n("shear_modulus", s.shear_modulus)
                    .n("density", s.density)
                    .n("max_element_length", s.max_element_length));
            }
            for p in point_masses {
                x = x.k(X::new("point_mass")
                    .a("name", p.name.clone())
                    .n("station", p.station)
                    .n("mass", p.mass)
                    .n("polar_inertia", p.polar_inertia)
                    .n("diametral_inertia", p.diametral_inertia));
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
                x = x.k(X::new("fe_node")
                    .n("station", n.station)
                    .a("first_dof", n.first_dof.to_string()));
            }
        }
    }
    for i in &f.interfaces {
        let e = X::new("interface")
            .a("name", i.name.clone())
            .n("station", i.station)
            .a("link", i.body.clone());
        x = x.k(match &i.connection {
            InterfaceConnection::Fixed => e.a("connection", "fixed"),
            InterfaceConnection::Bushing { stiffness, damping } => e
                .a("connection", "bushing")
                .k(six("stiffness", stiffness))
                .k(six("damping", damping)),
        });
    }
    for s in &f.supports {
        x = x.k(X::new("support")
            .a("name", s.name.clone())
            .n("station", s.station)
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
