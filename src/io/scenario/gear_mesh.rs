//! Reading and writing `<gear_mesh>`: the data of a gear mesh (the reduction-gear paper
//! (Codda et al.) section 3.6; issue 3). Its numbers go through its attribute tables
//! ([`crate::spec::attributes`]): the radii, one of the pressure angles, the helix angle,
//! one of the stiffnesses (or an `<iso6336>` child), one of the dampings and the backlash.

use super::ScenarioError;
use super::attributes::{names, read_all, read_table, write_table};
use super::read::{Reader, origin};
use super::units::Dim;
use super::write::X;
use super::xml::El;
use crate::elements::iso6336::E_STEEL_ISO;
use crate::spec::attributes::*;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

fn harmonic(e: &El<'_, '_>, table: &'static [Attribute<HarmonicSpec>]) -> R<HarmonicSpec> {
    let mut allowed = vec!["order"];
    allowed.extend(names(table));
    e.attrs(&allowed)?;
    e.children(&[])?;
    let order = e
        .count("order")?
        .ok_or_else(|| e.err("missing required attribute 'order'"))?;
    let mut h = HarmonicSpec {
        order: u32::try_from(order).map_err(|_| e.attr_err("order", "too large"))?,
        amplitude: 0.0,
        phase: 0.0,
    };
    read_all(e, table, &mut h)?;
    Ok(h)
}

fn iso6336(e: &El<'_, '_>) -> R<Iso6336Spec> {
    let [module, width] = &ISO6336_ATTRIBUTES;
    e.attrs(&[
        module.name,
        "teeth",
        width.name,
        "profile_shift",
        "elastic_modulus",
    ])?;
    e.children(&[])?;
    let teeth = e.vec::<2>("teeth", Dim::Ratio)?;
    if teeth
        .iter()
        .any(|z| z.fract() != 0.0 || *z < 0.0 || *z > 1e6)
    {
        return Err(e.attr_err(
            "teeth",
            format!("tooth numbers must be whole numbers, got {teeth:?}"),
        ));
    }
    let mut i = Iso6336Spec {
        normal_module: 0.0,
        teeth: [teeth[0] as u32, teeth[1] as u32],
        face_width: 0.0,
        profile_shift: e.vec_or("profile_shift", Dim::Ratio, [0.0; 2])?,
        elastic_modulus: e.vec_or("elastic_modulus", Dim::Modulus, [E_STEEL_ISO; 2])?,
    };
    read_all(e, &ISO6336_ATTRIBUTES, &mut i)?;
    Ok(i)
}

/// The attributes `<gear_mesh>` accepts.
fn accepted() -> Vec<&'static str> {
    let mut v = vec!["name", "pinion", "gear", "carrier", "type"];
    v.extend(names(&GEAR_MESH_RADII));
    v.extend([TRANSVERSE_PRESSURE_ANGLE.name, NORMAL_PRESSURE_ANGLE.name]);
    v.extend(["helix", HELIX_ANGLE.name, "hand"]);
    v.extend([TORSIONAL_MESH_STIFFNESS.name, LINE_OF_ACTION_STIFFNESS.name]);
    v.extend([
        TORSIONAL_MESH_DAMPING.name,
        LINE_OF_ACTION_DAMPING.name,
        MESH_DAMPING_RATIO.name,
        MESH_BACKLASH.name,
    ]);
    v.extend(["pinion_teeth", "loaded_flank"]);
    v
}

/// Which one of the alternative attributes `alternatives` is given (`None`: none, an error
/// `both` if more than one).
fn one_of(e: &El<'_, '_>, alternatives: &[&str], both: &str) -> R<Option<usize>> {
    let given: Vec<usize> = (0..alternatives.len())
        .filter(|&i| e.opt(alternatives[i]).is_some())
        .collect();
    match given.as_slice() {
        [] => Ok(None),
        [i] => Ok(Some(*i)),
        _ => Err(e.err(both)),
    }
}

fn helix(e: &El<'_, '_>) -> R<HelixSpec> {
    Ok(
        match e.choice("helix", &["spur", "single", "double"], Some("spur"))? {
            "spur" => {
                for a in [HELIX_ANGLE.name, "hand"] {
                    if e.opt(a).is_some() {
                        return Err(e.attr_err(a, "a spur mesh has no helix"));
                    }
                }
                HelixSpec::Spur
            }
            "single" => HelixSpec::Single {
                helix_angle: 0.0,
                hand: match e.choice("hand", &["left", "right"], None)? {
                    "left" => HandSpec::Left,
                    _ => HandSpec::Right,
                },
            },
            _ => {
                if e.opt("hand").is_some() {
                    return Err(e.attr_err("hand", "a double-helical mesh has both hands"));
                }
                HelixSpec::Double { helix_angle: 0.0 }
            }
        },
    )
}

/// The stiffness and damping alternatives given (their values are read by the table).
fn stiffness_and_damping(
    e: &El<'_, '_>,
    iso: Option<El<'_, '_>>,
) -> R<(MeshStiffnessSpec, MeshDampingSpec)> {
    let k = [TORSIONAL_MESH_STIFFNESS.name, LINE_OF_ACTION_STIFFNESS.name];
    let only = "give only one of torsional_stiffness, line_of_action_stiffness and <iso6336>";
    let stiffness = match (one_of(e, &k, only)?, iso) {
        (Some(0), None) => MeshStiffnessSpec::Torsional(0.0),
        (Some(_), None) => MeshStiffnessSpec::LineOfAction(0.0),
        (None, Some(i)) => MeshStiffnessSpec::Iso6336(iso6336(&i)?),
        (None, None) => {
            return Err(e.err(
                "missing the mesh stiffness: torsional_stiffness, line_of_action_stiffness or an <iso6336> child",
            ));
        }
        (Some(_), Some(_)) => return Err(e.err(only)),
    };
    let c = [
        TORSIONAL_MESH_DAMPING.name,
        LINE_OF_ACTION_DAMPING.name,
        MESH_DAMPING_RATIO.name,
    ];
    let damping = match one_of(
        e,
        &c,
        "give only one of damping, line_of_action_damping and damping_ratio",
    )? {
        Some(1) => MeshDampingSpec::LineOfAction(0.0),
        Some(2) => MeshDampingSpec::Ratio(0.0),
        _ => MeshDampingSpec::Torsional(0.0),
    };
    Ok((stiffness, damping))
}

/// Read a `<gear_mesh>`.
pub(super) fn gear_mesh(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&accepted())?;
    let kids = e.children(&["origin", "iso6336", "stiffness_harmonic", "te_harmonic"])?;
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let pressure_angle = match one_of(
        e,
        &[TRANSVERSE_PRESSURE_ANGLE.name, NORMAL_PRESSURE_ANGLE.name],
        "give transverse_pressure_angle or normal_pressure_angle, not both",
    )? {
        Some(0) => PressureAngleSpec::Transverse(0.0),
        Some(_) => PressureAngleSpec::Normal(0.0),
        None => {
            return Err(e.err("missing transverse_pressure_angle (or normal_pressure_angle)"));
        }
    };
    let helix = helix(e)?;
    let (stiffness, damping) = stiffness_and_damping(e, e.one(&kids, "iso6336")?)?;
    let harmonics = |tag: &str, table| -> R<Vec<HarmonicSpec>> {
        kids.iter()
            .filter(|k| k.tag() == tag)
            .map(|k| harmonic(k, table))
            .collect()
    };
    let mut g = GearMeshSpec {
        name,
        pinion: e.req("pinion")?.into(),
        gear: e.req("gear")?.into(),
        carrier: e.opt("carrier").unwrap_or(GROUND).into(),
        origin: origin(e, &kids, true)?,
        kind: match e.choice("type", &["external", "internal"], Some("external"))? {
            "external" => MeshKind::External,
            _ => MeshKind::Internal,
        },
        pinion_radius: 0.0,
        gear_radius: 0.0,
        pressure_angle,
        helix,
        stiffness,
        damping,
        backlash: 0.0,
        flanks: match e.choice(
            "loaded_flank",
            &["both", "positive", "negative", "driving_pinion"],
            Some("both"),
        )? {
            "positive" => FlanksSpec::Positive,
            "negative" => FlanksSpec::Negative,
            "driving_pinion" => FlanksSpec::DrivingPinion,
            _ => FlanksSpec::Both,
        },
        pinion_teeth: match e.count("pinion_teeth")? {
            Some(z) => Some(u32::try_from(z).map_err(|_| e.attr_err("pinion_teeth", "too large"))?),
            None => None,
        },
        stiffness_harmonics: harmonics("stiffness_harmonic", &STIFFNESS_HARMONIC_ATTRIBUTES)?,
        te_harmonics: harmonics("te_harmonic", &TE_HARMONIC_ATTRIBUTES)?,
    };
    read_table(e, &g.attributes(), &mut g)?;
    r.spec.gear_meshes.push(g);
    Ok(())
}

/// `<gear_mesh>` in plain SI numbers.
pub(super) fn write_gear_mesh(g: &GearMeshSpec) -> X {
    let [radii, pressure, helix, stiffness, damping] = g.attribute_groups();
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
        );
    x = write_table(x, radii, g);
    x = write_table(x, pressure, g);
    x = x.a(
        "helix",
        match g.helix {
            HelixSpec::Spur => "spur",
            HelixSpec::Single { .. } => "single",
            HelixSpec::Double { .. } => "double",
        },
    );
    x = write_table(x, helix, g);
    if let HelixSpec::Single { hand, .. } = g.helix {
        x = x.a(
            "hand",
            match hand {
                HandSpec::Left => "left",
                HandSpec::Right => "right",
            },
        );
    }
    x = write_table(x, stiffness, g);
    if let MeshStiffnessSpec::Iso6336(i) = &g.stiffness {
        let [module, width] = &ISO6336_ATTRIBUTES;
        let iso = write_table(X::new("iso6336"), [module], i)
            .v("teeth", &[i.teeth[0] as f64, i.teeth[1] as f64]);
        x = x.k(write_table(iso, [width], i)
            .v("profile_shift", &i.profile_shift)
            .v("elastic_modulus", &i.elastic_modulus));
    }
    x = write_table(x, damping, g);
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
    for (tag, hs, table) in [
        (
            "stiffness_harmonic",
            &g.stiffness_harmonics,
            &STIFFNESS_HARMONIC_ATTRIBUTES,
        ),
        ("te_harmonic", &g.te_harmonics, &TE_HARMONIC_ATTRIBUTES),
    ] {
        for h in hs {
            x = x.k(write_table(
                X::new(tag).a("order", h.order.to_string()),
                table,
                h,
            ));
        }
    }
    x
}
