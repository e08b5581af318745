//! The attribute tables of `<coupling>` (per type, with the gear type's `<axial_friction>`
//! and `<mancuso>` children) and `<ball_bearing>`.

use super::{Attribute, Item, Write, attr, in_variant, param, set_child_in};
use crate::elements::bearing::ball_element::BALL_BEARING_PARAMS;
use crate::elements::bearing::hertz_ball::{Arrangement, Material};
use crate::elements::coupling::diaphragm::PLATE_PARAMS;
use crate::elements::coupling::{
    AXIAL_FRICTION_PARAMS, DIAPHRAGM_TABLE_PARAMS, DISC_PARAMS, ELASTOMERIC_PARAMS, FLUID_PARAMS,
    GEAR_COUPLING_PARAMS, MANCUSO_PARAMS,
};
use crate::model::{ParamInfo, Rule};
use crate::spec::*;

/// A spring-damper number of a coupling of type `$V` (`$sd` its field, `$f` stiffness or
/// damping), written when not zero.
macro_rules! sd {
    ($params:expr, $name:literal, $dim:expr, $V:ident, $sd:ident . $f:ident) => {
        Attribute::with_access(
            param(&$params, $name),
            $dim,
            Some(0.0),
            Write::NonZero,
            in_variant!(CouplingSpec, kind, CouplingKindSpec::$V { $sd }.$f),
        )
    };
}

/// A number of a coupling of type `$V` (field `$f`), written when not zero.
macro_rules! nz {
    ($info:expr, $dim:expr, $V:ident, $f:ident) => {
        Attribute::with_access(
            $info,
            $dim,
            Some(0.0),
            Write::NonZero,
            in_variant!(CouplingSpec, kind, CouplingKindSpec::$V { $f }),
        )
    };
}

/// The attributes of `<coupling type="gear">`.
pub const GEAR_COUPLING_ATTRIBUTES: [Attribute<CouplingSpec>; 8] = [
    sd!(
        GEAR_COUPLING_PARAMS,
        "radial_stiffness",
        Dim::Stiffness,
        Gear,
        radial.stiffness
    ),
    sd!(
        GEAR_COUPLING_PARAMS,
        "radial_damping",
        Dim::Damping,
        Gear,
        radial.damping
    ),
    sd!(
        GEAR_COUPLING_PARAMS,
        "bending_stiffness",
        Dim::RotationalStiffness,
        Gear,
        bending.stiffness
    ),
    sd!(
        GEAR_COUPLING_PARAMS,
        "bending_damping",
        Dim::RotationalDamping,
        Gear,
        bending.damping
    ),
    sd!(
        GEAR_COUPLING_PARAMS,
        "torsional_stiffness",
        Dim::RotationalStiffness,
        Gear,
        torsion.stiffness
    ),
    sd!(
        GEAR_COUPLING_PARAMS,
        "torsional_damping",
        Dim::RotationalDamping,
        Gear,
        torsion.damping
    ),
    nz!(
        param(&GEAR_COUPLING_PARAMS, "backlash"),
        Dim::Angle,
        Gear,
        backlash
    ),
    nz!(
        param(&GEAR_COUPLING_PARAMS, "smoothing"),
        Dim::Angle,
        Gear,
        smoothing
    ),
];

/// The attributes of a gear coupling's `<axial_friction>` (messages name them
/// `axial_friction.<attribute>`, as the element's parameters).
pub const AXIAL_FRICTION_ATTRIBUTES: [Attribute<GearAxialSpec>; 6] = [
    attr!(req GearAxialSpec, AXIAL_FRICTION_PARAMS[0], Dim::Stiffness, stiffness)
        .named("stiffness"),
    attr!(opt GearAxialSpec, AXIAL_FRICTION_PARAMS[1], Dim::Damping, 0.0, damping).named("damping"),
    attr!(req GearAxialSpec, AXIAL_FRICTION_PARAMS[2], Dim::Ratio, friction).named("friction"),
    attr!(req GearAxialSpec, AXIAL_FRICTION_PARAMS[3], Dim::Length, pitch_radius)
        .named("pitch_radius"),
    attr!(req GearAxialSpec, AXIAL_FRICTION_PARAMS[4], Dim::Angle, pressure_angle)
        .named("pressure_angle"),
    attr!(opt GearAxialSpec, AXIAL_FRICTION_PARAMS[5], Dim::Force, 0.0, friction_force)
        .named("friction_force"),
];

/// The attributes of a gear coupling's `<mancuso>`.
pub const MANCUSO_ATTRIBUTES: [Attribute<MancusoSpec>; 5] = [
    attr!(req MancusoSpec, MANCUSO_PARAMS[0], Dim::Ratio, friction).named("friction"),
    attr!(req MancusoSpec, MANCUSO_PARAMS[1], Dim::Length, pitch_radius).named("pitch_radius"),
    attr!(req MancusoSpec, MANCUSO_PARAMS[2], Dim::Angle, contact_angle).named("contact_angle"),
    attr!(req MancusoSpec, MANCUSO_PARAMS[3], Dim::Length, crown_radius).named("crown_radius"),
    attr!(req MancusoSpec, MANCUSO_PARAMS[4], Dim::Angle, sharpness).named("sharpness"),
];

/// The attributes of `<coupling type="disc">` (its axial curve is a table).
pub const DISC_COUPLING_ATTRIBUTES: [Attribute<CouplingSpec>; 7] = [
    nz!(
        param(&DISC_PARAMS, "axial_damping"),
        Dim::Damping,
        Disc,
        axial_damping
    ),
    sd!(
        DISC_PARAMS,
        "radial_stiffness",
        Dim::Stiffness,
        Disc,
        radial.stiffness
    ),
    sd!(
        DISC_PARAMS,
        "radial_damping",
        Dim::Damping,
        Disc,
        radial.damping
    ),
    sd!(
        DISC_PARAMS,
        "bending_stiffness",
        Dim::RotationalStiffness,
        Disc,
        bending.stiffness
    ),
    sd!(
        DISC_PARAMS,
        "bending_damping",
        Dim::RotationalDamping,
        Disc,
        bending.damping
    ),
    sd!(
        DISC_PARAMS,
        "torsional_stiffness",
        Dim::RotationalStiffness,
        Disc,
        torsion.stiffness
    ),
    sd!(
        DISC_PARAMS,
        "torsional_damping",
        Dim::RotationalDamping,
        Disc,
        torsion.damping
    ),
];

/// A number of a diaphragm coupling's plate.
macro_rules! plate {
    ($i:expr, $dim:expr, $f:ident) => {
        Attribute::with_access(
            PLATE_PARAMS[$i],
            $dim,
            None,
            Write::Always,
            in_variant!(CouplingSpec, kind, CouplingKindSpec::Diaphragm { plate }.$f),
        )
    };
}

/// The attributes of `<coupling type="diaphragm">`: its plate (from which its bending and
/// axial stiffness are derived), dampings and spring-dampers (the optional axial
/// stiffness-speed curve is a table; `axial_damping` is used with it).
pub const DIAPHRAGM_COUPLING_ATTRIBUTES: [Attribute<CouplingSpec>; 11] = [
    plate!(0, Dim::Length, outer_radius),
    plate!(1, Dim::Length, hub_radius),
    plate!(2, Dim::Length, thickness),
    plate!(3, Dim::Modulus, youngs_modulus),
    Attribute::with_access(
        PLATE_PARAMS[4],
        Dim::Ratio,
        Some(0.3),
        Write::Always,
        in_variant!(
            CouplingSpec,
            kind,
            CouplingKindSpec::Diaphragm { plate }.poisson
        ),
    ),
    nz!(
        param(&DIAPHRAGM_TABLE_PARAMS, "axial_damping"),
        Dim::Damping,
        Diaphragm,
        axial_damping
    ),
    nz!(
        param(&DIAPHRAGM_TABLE_PARAMS, "bending_damping"),
        Dim::RotationalDamping,
        Diaphragm,
        bending_damping
    ),
    sd!(
        DIAPHRAGM_TABLE_PARAMS,
        "radial_stiffness",
        Dim::Stiffness,
        Diaphragm,
        radial.stiffness
    ),
    sd!(
        DIAPHRAGM_TABLE_PARAMS,
        "radial_damping",
        Dim::Damping,
        Diaphragm,
        radial.damping
    ),
    sd!(
        DIAPHRAGM_TABLE_PARAMS,
        "torsional_stiffness",
        Dim::RotationalStiffness,
        Diaphragm,
        torsion.stiffness
    ),
    sd!(
        DIAPHRAGM_TABLE_PARAMS,
        "torsional_damping",
        Dim::RotationalDamping,
        Diaphragm,
        torsion.damping
    ),
];

/// The attribute of `<coupling type="fluid">` (its coefficients are tables).
pub const FLUID_COUPLING_ATTRIBUTES: [Attribute<CouplingSpec>; 1] =
    [nz!(FLUID_PARAMS[0], Dim::AngularVelocity, Fluid, slip)];

/// The attributes of `<coupling type="elastomeric">`.
pub const ELASTOMERIC_COUPLING_ATTRIBUTES: [Attribute<CouplingSpec>; 8] = [
    sd!(
        ELASTOMERIC_PARAMS,
        "axial_stiffness",
        Dim::Stiffness,
        Elastomeric,
        axial.stiffness
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "axial_damping",
        Dim::Damping,
        Elastomeric,
        axial.damping
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "radial_stiffness",
        Dim::Stiffness,
        Elastomeric,
        radial.stiffness
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "radial_damping",
        Dim::Damping,
        Elastomeric,
        radial.damping
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "bending_stiffness",
        Dim::RotationalStiffness,
        Elastomeric,
        bending.stiffness
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "bending_damping",
        Dim::RotationalDamping,
        Elastomeric,
        bending.damping
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "torsional_stiffness",
        Dim::RotationalStiffness,
        Elastomeric,
        torsion.stiffness
    ),
    sd!(
        ELASTOMERIC_PARAMS,
        "torsional_damping",
        Dim::RotationalDamping,
        Elastomeric,
        torsion.damping
    ),
];

impl CouplingKindSpec {
    /// The table of the type's attributes.
    pub fn attributes(&self) -> &'static [Attribute<CouplingSpec>] {
        Self::attributes_of(self.type_name())
    }

    /// The table of the attributes of type `type_name` (one of [`CouplingKindSpec::TYPES`];
    /// none for an unknown type).
    pub fn attributes_of(type_name: &str) -> &'static [Attribute<CouplingSpec>] {
        match type_name {
            "gear" => &GEAR_COUPLING_ATTRIBUTES,
            "disc" => &DISC_COUPLING_ATTRIBUTES,
            "diaphragm" => &DIAPHRAGM_COUPLING_ATTRIBUTES,
            "fluid" => &FLUID_COUPLING_ATTRIBUTES,
            "elastomeric" => &ELASTOMERIC_COUPLING_ATTRIBUTES,
            _ => &[],
        }
    }
}

impl Item for CouplingSpec {
    const KIND: &'static str = ElementKind::Coupling.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        self.kind.attributes().iter().collect()
    }
    fn set_child(
        &mut self,
        child: &str,
        attribute: &str,
        value: f64,
    ) -> Option<Result<(), SpecError>> {
        let CouplingKindSpec::Gear { axial, mancuso, .. } = &mut self.kind else {
            return None;
        };
        Some(match child {
            "axial_friction" => set_child_in(
                Self::KIND,
                &self.name,
                &AXIAL_FRICTION_ATTRIBUTES,
                axial.as_mut()?,
                attribute,
                value,
            ),
            "mancuso" => set_child_in(
                Self::KIND,
                &self.name,
                &MANCUSO_ATTRIBUTES,
                mancuso.as_mut()?,
                attribute,
                value,
            ),
            _ => return None,
        })
    }
    fn check_children(&self) -> Result<(), SpecError> {
        if let CouplingKindSpec::Gear { axial, mancuso, .. } = &self.kind {
            if let Some(a) = axial {
                let t: Vec<_> = AXIAL_FRICTION_ATTRIBUTES.iter().collect();
                super::check_all(Self::KIND, &self.name, &t, a)?;
            }
            if let Some(m) = mancuso {
                let t: Vec<_> = MANCUSO_ATTRIBUTES.iter().collect();
                super::check_all(Self::KIND, &self.name, &t, m)?;
            }
        }
        Ok(())
    }
    fn child_attributes(&self) -> Vec<String> {
        let mut v = Vec::new();
        if let CouplingKindSpec::Gear { axial, mancuso, .. } = &self.kind {
            if axial.is_some() {
                v.extend(
                    AXIAL_FRICTION_ATTRIBUTES
                        .iter()
                        .map(|a| a.info.name.to_string()),
                );
            }
            if mancuso.is_some() {
                v.extend(MANCUSO_ATTRIBUTES.iter().map(|a| a.info.name.to_string()));
            }
        }
        v
    }
}

/// A number of a ball bearing's explicit geometry (field path `$f` of the geometry); its
/// ranges are the bearing model's ([`BallBearing::new`](crate::elements::bearing::hertz_ball::BallBearing::new)).
macro_rules! geometry {
    ($name:literal, $unit:literal, $dim:expr, $default:expr, $($f:tt)+) => {
        Attribute::with_access(
            ParamInfo::new($name, $unit, Rule::Finite),
            $dim,
            $default,
            Write::Always,
            (
                |b: &BallBearingSpec| match &b.source {
                    BallBearingSource::Geometry(g) => g.$($f)+,
                    BallBearingSource::Table1(_) => f64::NAN,
                },
                |b: &mut BallBearingSpec, v| {
                    if let BallBearingSource::Geometry(g) = &mut b.source {
                        g.$($f)+ = v;
                    }
                },
            ),
        )
    };
}

/// The pitch diameter of `<ball_bearing>` with an explicit geometry (then its
/// `ball_count`, an integer).
pub const BALL_PITCH_ATTRIBUTES: [Attribute<BallBearingSpec>; 1] = [geometry!(
    "pitch_diameter",
    "m",
    Dim::Length,
    None,
    pitch_diameter
)];
/// The ball and groove sizes of `<ball_bearing>` with an explicit geometry.
pub const BALL_SIZE_ATTRIBUTES: [Attribute<BallBearingSpec>; 3] = [
    geometry!("ball_diameter", "m", Dim::Length, None, ball_diameter),
    geometry!(
        "inner_groove_radius",
        "m",
        Dim::Length,
        None,
        inner_groove_radius
    ),
    geometry!(
        "outer_groove_radius",
        "m",
        Dim::Length,
        None,
        outer_groove_radius
    ),
];
/// The materials of `<ball_bearing>` with an explicit geometry (default steel).
pub const BALL_MATERIAL_ATTRIBUTES: [Attribute<BallBearingSpec>; 4] = [
    geometry!(
        "ball_modulus",
        "Pa",
        Dim::Modulus,
        Some(Material::STEEL.elastic_modulus),
        ball_material.elastic_modulus
    ),
    geometry!(
        "ball_poisson",
        "",
        Dim::Ratio,
        Some(Material::STEEL.poisson_ratio),
        ball_material.poisson_ratio
    ),
    geometry!(
        "ring_modulus",
        "Pa",
        Dim::Modulus,
        Some(Material::STEEL.elastic_modulus),
        ring_material.elastic_modulus
    ),
    geometry!(
        "ring_poisson",
        "",
        Dim::Ratio,
        Some(Material::STEEL.poisson_ratio),
        ring_material.poisson_ratio
    ),
];

/// The arrangement number of a ball bearing's explicit geometry (variant `$V`, field `$f`).
macro_rules! arrangement {
    ($name:literal, $unit:literal, $dim:expr, $default:expr, $V:ident, $f:ident) => {
        Attribute::with_access(
            ParamInfo::new($name, $unit, Rule::Finite),
            $dim,
            $default,
            Write::Always,
            (
                |b: &BallBearingSpec| match &b.source {
                    BallBearingSource::Geometry(g) => match g.arrangement {
                        Arrangement::$V { $f } => $f,
                        #[allow(unreachable_patterns)]
                        _ => f64::NAN,
                    },
                    BallBearingSource::Table1(_) => f64::NAN,
                },
                |b: &mut BallBearingSpec, v| {
                    if let BallBearingSource::Geometry(g) = &mut b.source
                        && let Arrangement::$V { $f } = &mut g.arrangement
                    {
                        *$f = v;
                    }
                },
            ),
        )
    };
}

/// The clearance of a deep-groove `<ball_bearing>` (negative: preload).
pub const DEEP_GROOVE_ATTRIBUTES: [Attribute<BallBearingSpec>; 1] = [arrangement!(
    "radial_clearance",
    "m",
    Dim::Length,
    Some(0.0),
    DeepGroove,
    radial_clearance
)];
/// The contact angle of an angular-contact `<ball_bearing>`.
pub const ANGULAR_CONTACT_ATTRIBUTES: [Attribute<BallBearingSpec>; 1] = [arrangement!(
    "contact_angle",
    "rad",
    Dim::Angle,
    None,
    AngularContact,
    contact_angle
)];

/// The element attributes of `<ball_bearing>`, library or geometry.
pub const BALL_BEARING_ATTRIBUTES: [Attribute<BallBearingSpec>; 2] = [
    attr!(nz BallBearingSpec, BALL_BEARING_PARAMS[0], Dim::Damping, damping),
    attr!(nz BallBearingSpec, BALL_BEARING_PARAMS[1], Dim::Angle, cage_angle),
];

impl BallBearingSpec {
    /// The attributes of its explicit geometry, in the order they are written (with
    /// `ball_count` after the first): none for a library entry.
    pub fn geometry_attributes(&self) -> [&'static [Attribute<Self>]; 4] {
        match &self.source {
            BallBearingSource::Table1(_) => [&[], &[], &[], &[]],
            BallBearingSource::Geometry(g) => [
                &BALL_PITCH_ATTRIBUTES,
                &BALL_SIZE_ATTRIBUTES,
                match g.arrangement {
                    Arrangement::DeepGroove { .. } => &DEEP_GROOVE_ATTRIBUTES,
                    Arrangement::AngularContact { .. } => &ANGULAR_CONTACT_ATTRIBUTES,
                },
                &BALL_MATERIAL_ATTRIBUTES,
            ],
        }
    }
}

impl Item for BallBearingSpec {
    const KIND: &'static str = ElementKind::BallBearing.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        let mut v: Vec<&'static Attribute<Self>> =
            self.geometry_attributes().into_iter().flatten().collect();
        v.extend(BALL_BEARING_ATTRIBUTES.iter());
        v
    }
}
