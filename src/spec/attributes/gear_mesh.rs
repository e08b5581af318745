//! The attribute tables of `<gear_mesh>` (its alternatives for the pressure angle, the
//! stiffness and the damping, its `<iso6336>` child and its harmonics).

use super::{Attribute, Item, Write, attr, param, set_child_in};
use crate::elements::gear_mesh::{GEAR_MESH_GEOMETRY, GEAR_MESH_PARAMS};
use crate::model::{ParamInfo, Rule};
use crate::spec::*;

/// A number held by a one-field variant `$V` of the enum field `$e` of a gear mesh.
macro_rules! one_of {
    ($info:expr, $dim:expr, $e:ident, $V:path) => {
        one_of!($info, $dim, None, $e, $V)
    };
    ($info:expr, $dim:expr, $default:expr, $e:ident, $V:path) => {
        Attribute::with_access(
            $info,
            $dim,
            $default,
            Write::Always,
            (
                |g: &GearMeshSpec| match g.$e {
                    $V(v) => v,
                    #[allow(unreachable_patterns)]
                    _ => f64::NAN,
                },
                |g: &mut GearMeshSpec, x| {
                    if let $V(v) = &mut g.$e {
                        *v = x;
                    }
                },
            ),
        )
    };
}

/// The pitch radii of `<gear_mesh>`.
pub const GEAR_MESH_RADII: [Attribute<GearMeshSpec>; 2] = [
    attr!(req GearMeshSpec, GEAR_MESH_GEOMETRY[0], Dim::Length, pinion_radius),
    attr!(req GearMeshSpec, GEAR_MESH_GEOMETRY[1], Dim::Length, gear_radius),
];
/// `transverse_pressure_angle` (its messages say "pressure angle").
pub const TRANSVERSE_PRESSURE_ANGLE: Attribute<GearMeshSpec> = one_of!(
    GEAR_MESH_GEOMETRY[2],
    Dim::Angle,
    pressure_angle,
    PressureAngleSpec::Transverse
)
.named("transverse_pressure_angle");
/// `normal_pressure_angle`.
pub const NORMAL_PRESSURE_ANGLE: Attribute<GearMeshSpec> = one_of!(
    GEAR_MESH_GEOMETRY[2],
    Dim::Angle,
    pressure_angle,
    PressureAngleSpec::Normal
)
.named("normal_pressure_angle");
/// `helix_angle` of a helical mesh.
pub const HELIX_ANGLE: Attribute<GearMeshSpec> = Attribute::with_access(
    GEAR_MESH_GEOMETRY[3],
    Dim::Angle,
    None,
    Write::Always,
    (
        |g| match g.helix {
            HelixSpec::Single { helix_angle, .. } | HelixSpec::Double { helix_angle } => {
                helix_angle
            }
            HelixSpec::Spur => f64::NAN,
        },
        |g, v| {
            if let HelixSpec::Single { helix_angle, .. } | HelixSpec::Double { helix_angle } =
                &mut g.helix
            {
                *helix_angle = v;
            }
        },
    ),
);
/// `torsional_stiffness` (referred to the pinion).
pub const TORSIONAL_MESH_STIFFNESS: Attribute<GearMeshSpec> = one_of!(
    param(&GEAR_MESH_PARAMS, "torsional_stiffness"),
    Dim::RotationalStiffness,
    stiffness,
    MeshStiffnessSpec::Torsional
);
/// `line_of_action_stiffness`.
pub const LINE_OF_ACTION_STIFFNESS: Attribute<GearMeshSpec> = one_of!(
    param(&GEAR_MESH_PARAMS, "line_of_action_stiffness"),
    Dim::Stiffness,
    stiffness,
    MeshStiffnessSpec::LineOfAction
);
/// `damping` (torsional, referred to the pinion; 0 when no damping is given).
pub const TORSIONAL_MESH_DAMPING: Attribute<GearMeshSpec> = one_of!(
    param(&GEAR_MESH_PARAMS, "damping"),
    Dim::RotationalDamping,
    Some(0.0),
    damping,
    MeshDampingSpec::Torsional
);
/// `line_of_action_damping`.
pub const LINE_OF_ACTION_DAMPING: Attribute<GearMeshSpec> = one_of!(
    param(&GEAR_MESH_PARAMS, "line_of_action_damping"),
    Dim::Damping,
    damping,
    MeshDampingSpec::LineOfAction
);
/// `damping_ratio`: a fraction of the critical damping of the mesh's two-inertia mode
/// (turned into a line-of-action damping when the model is built).
pub const MESH_DAMPING_RATIO: Attribute<GearMeshSpec> = one_of!(
    ParamInfo::new("damping_ratio", "", Rule::NonNegative),
    Dim::Ratio,
    damping,
    MeshDampingSpec::Ratio
);
/// `backlash`.
pub const MESH_BACKLASH: Attribute<GearMeshSpec> =
    attr!(opt GearMeshSpec, param(&GEAR_MESH_PARAMS, "backlash"), Dim::Length, 0.0, backlash);

impl GearMeshSpec {
    /// Its attributes for its alternatives, in the order they are written: the radii, the
    /// pressure angle, the helix angle (helical), the stiffness (unless from ISO 6336), the
    /// damping, the backlash.
    pub fn attribute_groups(&self) -> [Vec<&'static Attribute<Self>>; 5] {
        [
            GEAR_MESH_RADII.iter().collect(),
            vec![match self.pressure_angle {
                PressureAngleSpec::Transverse(_) => &TRANSVERSE_PRESSURE_ANGLE,
                PressureAngleSpec::Normal(_) => &NORMAL_PRESSURE_ANGLE,
            }],
            match self.helix {
                HelixSpec::Spur => vec![],
                _ => vec![&HELIX_ANGLE],
            },
            match self.stiffness {
                MeshStiffnessSpec::Torsional(_) => vec![&TORSIONAL_MESH_STIFFNESS],
                MeshStiffnessSpec::LineOfAction(_) => vec![&LINE_OF_ACTION_STIFFNESS],
                MeshStiffnessSpec::Iso6336(_) => vec![],
            },
            vec![
                match self.damping {
                    MeshDampingSpec::Torsional(_) => &TORSIONAL_MESH_DAMPING,
                    MeshDampingSpec::LineOfAction(_) => &LINE_OF_ACTION_DAMPING,
                    MeshDampingSpec::Ratio(_) => &MESH_DAMPING_RATIO,
                },
                &MESH_BACKLASH,
            ],
        ]
    }
}

/// The single-number attributes of `<iso6336>` (its tooth numbers, profile shifts and
/// moduli are pairs; the ranges are the ISO 6336 model's).
pub const ISO6336_ATTRIBUTES: [Attribute<Iso6336Spec>; 2] = [
    attr!(req Iso6336Spec, ParamInfo::new("iso6336.normal_module", "m", Rule::Finite), Dim::Length, normal_module).named("normal_module"),
    attr!(req Iso6336Spec, ParamInfo::new("iso6336.face_width", "m", Rule::Finite), Dim::Length, face_width).named("face_width"),
];

/// The attributes of a `<stiffness_harmonic>` (relative amplitude) after its `order`.
pub const STIFFNESS_HARMONIC_ATTRIBUTES: [Attribute<HarmonicSpec>; 2] = [
    attr!(req HarmonicSpec, ParamInfo::new("amplitude", "", Rule::Finite), Dim::Ratio, amplitude),
    attr!(opt HarmonicSpec, ParamInfo::new("phase", "rad", Rule::Finite), Dim::Angle, 0.0, phase),
];
/// The attributes of a `<te_harmonic>` (amplitude in rad referred to the pinion).
pub const TE_HARMONIC_ATTRIBUTES: [Attribute<HarmonicSpec>; 2] = [
    attr!(req HarmonicSpec, ParamInfo::new("amplitude", "rad", Rule::Finite), Dim::Angle, amplitude),
    attr!(opt HarmonicSpec, ParamInfo::new("phase", "rad", Rule::Finite), Dim::Angle, 0.0, phase),
];

impl Item for GearMeshSpec {
    const KIND: &'static str = ElementKind::GearMesh.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        self.attribute_groups().into_iter().flatten().collect()
    }
    fn set_child(
        &mut self,
        child: &str,
        attribute: &str,
        value: f64,
    ) -> Option<Result<(), SpecError>> {
        let MeshStiffnessSpec::Iso6336(iso) = &mut self.stiffness else {
            return None;
        };
        (child == "iso6336").then(|| {
            set_child_in(
                Self::KIND,
                &self.name,
                &ISO6336_ATTRIBUTES,
                iso,
                attribute,
                value,
            )
        })
    }
    fn child_attributes(&self) -> Vec<String> {
        match self.stiffness {
            MeshStiffnessSpec::Iso6336(_) => ISO6336_ATTRIBUTES
                .iter()
                .map(|a| a.info.name.to_string())
                .collect(),
            _ => Vec::new(),
        }
    }
}
