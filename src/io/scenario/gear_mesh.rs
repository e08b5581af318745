//! `<gear_mesh>`: the data of a gear mesh (seed 002 section 3.6; issue 3).

use super::ScenarioError;
use super::read::{Reader, origin};
use super::units::Dim;
use super::xml::El;
use crate::elements::iso6336::E_STEEL_ISO;
use crate::spec::*;

type R<T> = Result<T, ScenarioError>;

fn harmonic(e: &El<'_, '_>, amplitude: Dim) -> R<HarmonicSpec> {
    e.attrs(&["order", "amplitude", "phase"])?;
    e.children(&[])?;
    let order = e
        .count("order")?
        .ok_or_else(|| e.err("missing required attribute 'order'"))?;
    Ok(HarmonicSpec {
        order: u32::try_from(order).map_err(|_| e.attr_err("order", "too large"))?,
        amplitude: e.num("amplitude", amplitude)?,
        phase: e.num_or("phase", Dim::Angle, 0.0)?,
    })
}

fn iso6336(e: &El<'_, '_>) -> R<Iso6336Spec> {
    e.attrs(&[
        "normal_module",
        "teeth",
        "face_width",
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
    Ok(Iso6336Spec {
        normal_module: e.num("normal_module", Dim::Length)?,
        teeth: [teeth[0] as u32, teeth[1] as u32],
        face_width: e.num("face_width", Dim::Length)?,
        profile_shift: e.vec_or("profile_shift", Dim::Ratio, [0.0; 2])?,
        elastic_modulus: e.vec_or("elastic_modulus", Dim::Modulus, [E_STEEL_ISO; 2])?,
    })
}

/// Read a `<gear_mesh>`.
pub(super) fn gear_mesh(r: &mut Reader<'_, '_>, e: &El<'_, '_>) -> R<()> {
    e.attrs(&[
        "name",
        "pinion",
        "gear",
        "carrier",
        "type",
        "pinion_radius",
        "gear_radius",
        "transverse_pressure_angle",
        "normal_pressure_angle",
        "helix",
        "helix_angle",
        "hand",
        "torsional_stiffness",
        "line_of_action_stiffness",
        "damping",
        "line_of_action_damping",
        "damping_ratio",
        "backlash",
        "pinion_teeth",
        "loaded_flank",
    ])?;
    let kids = e.children(&["origin", "iso6336", "stiffness_harmonic", "te_harmonic"])?;
    let name = e.req("name")?.to_string();
    r.register(&name, e)?;
    let pressure_angle = match (
        e.num_opt("transverse_pressure_angle", Dim::Angle)?,
        e.num_opt("normal_pressure_angle", Dim::Angle)?,
    ) {
        (Some(a), None) => PressureAngleSpec::Transverse(a),
        (None, Some(a)) => PressureAngleSpec::Normal(a),
        (Some(_), Some(_)) => {
            return Err(e.err("give transverse_pressure_angle or normal_pressure_angle, not both"));
        }
        (None, None) => {
            return Err(e.err("missing transverse_pressure_angle (or normal_pressure_angle)"));
        }
    };
    let helix = match e.choice("helix", &["spur", "single", "double"], Some("spur"))? {
        "spur" => {
            for a in ["helix_angle", "hand"] {
                if e.opt(a).is_some() {
                    return Err(e.attr_err(a, "a spur mesh has no helix"));
                }
            }
            HelixSpec::Spur
        }
        "single" => HelixSpec::Single {
            helix_angle: e.num("helix_angle", Dim::Angle)?,
            hand: match e.choice("hand", &["left", "right"], None)? {
                "left" => HandSpec::Left,
                _ => HandSpec::Right,
            },
        },
        _ => {
            if e.opt("hand").is_some() {
                return Err(e.attr_err("hand", "a double-helical mesh has both hands"));
            }
            HelixSpec::Double {
                helix_angle: e.num("helix_angle", Dim::Angle)?,
            }
        }
    };
    let iso = e.one(&kids, "iso6336")?;
    let stiffness = match (
        e.num_opt("torsional_stiffness", Dim::RotationalStiffness)?,
        e.num_opt("line_of_action_stiffness", Dim::Stiffness)?,
        iso,
    ) {
        (Some(k), None, None) => MeshStiffnessSpec::Torsional(k),
        (None, Some(k), None) => MeshStiffnessSpec::LineOfAction(k),
        (None, None, Some(i)) => MeshStiffnessSpec::Iso6336(iso6336(&i)?),
        (None, None, None) => {
            return Err(e.err(
                "missing the mesh stiffness: torsional_stiffness, line_of_action_stiffness or an <iso6336> child",
            ));
        }
        _ => {
            return Err(e.err(
                "give only one of torsional_stiffness, line_of_action_stiffness and <iso6336>",
            ));
        }
    };
    let damping = match (
        e.num_opt("damping", Dim::RotationalDamping)?,
        e.num_opt("line_of_action_damping", Dim::Damping)?,
        e.num_opt("damping_ratio", Dim::Ratio)?,
    ) {
        (Some(d), None, None) => MeshDampingSpec::Torsional(d),
        (None, Some(d), None) => MeshDampingSpec::LineOfAction(d),
        (None, None, Some(z)) => MeshDampingSpec::Ratio(z),
        (None, None, None) => MeshDampingSpec::Torsional(0.0),
        _ => {
            return Err(e.err("give only one of damping, line_of_action_damping and damping_ratio"));
        }
    };
    let harmonics = |tag: &str, dim: Dim| -> R<Vec<HarmonicSpec>> {
        kids.iter()
            .filter(|k| k.tag() == tag)
            .map(|k| harmonic(k, dim))
            .collect()
    };
    r.spec.gear_meshes.push(GearMeshSpec {
        name,
        pinion: e.req("pinion")?.into(),
        gear: e.req("gear")?.into(),
        carrier: e.opt("carrier").unwrap_or(GROUND).into(),
        origin: origin(e, &kids, true)?,
        kind: match e.choice("type", &["external", "internal"], Some("external"))? {
            "external" => MeshKind::External,
            _ => MeshKind::Internal,
        },
        pinion_radius: e.num("pinion_radius", Dim::Length)?,
        gear_radius: e.num("gear_radius", Dim::Length)?,
        pressure_angle,
        helix,
        stiffness,
        damping,
        backlash: e.num_or("backlash", Dim::Length, 0.0)?,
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
        stiffness_harmonics: harmonics("stiffness_harmonic", Dim::Ratio)?,
        te_harmonics: harmonics("te_harmonic", Dim::Angle)?,
    });
    Ok(())
}
