//! The attribute tables of `<bushing>`, `<bearing>`, `<torsional_spring>`,
//! `<prescribed_speed>`, `<load>`, `<mount>` and `<coupling_joint>` (with its `<limits>`).

use super::{Attribute, Item, Write, attr, in_variant, param, set_child_in};
use crate::elements::bushing::{
    BEARING_PARAMS, COUPLING_JOINT_PARAMS, GENERAL_PARAMS, ISOLATOR_PARAMS, ISOLATOR_TIME_PARAMS,
};
use crate::elements::constraint::speed::SPEED_PARAMS;
use crate::elements::loads::{
    CONSTANT_LOAD_PARAMS, LINEAR_LAW_PARAMS, PROPELLER_PARAMS, QUADRATIC_PARAMS,
};
use crate::elements::torsional_spring::TORSIONAL_SPRING_PARAMS;
use crate::model::{ParamInfo, Rule};
use crate::spec::*;

/// The attributes of `<bearing>`.
pub const BEARING_ATTRIBUTES: [Attribute<BearingSpec>; 6] = [
    attr!(req BearingSpec, param(&BEARING_PARAMS, "radial_stiffness"), Dim::Stiffness, radial_stiffness),
    attr!(opt BearingSpec, param(&BEARING_PARAMS, "axial_stiffness"), Dim::Stiffness, 0.0, axial_stiffness),
    attr!(opt BearingSpec, param(&BEARING_PARAMS, "radial_damping"), Dim::Damping, 0.0, radial_damping),
    attr!(opt BearingSpec, param(&BEARING_PARAMS, "axial_damping"), Dim::Damping, 0.0, axial_damping),
    attr!(opt BearingSpec, param(&BEARING_PARAMS, "tilt_stiffness"), Dim::RotationalStiffness, 0.0, tilt_stiffness),
    attr!(opt BearingSpec, param(&BEARING_PARAMS, "tilt_damping"), Dim::RotationalDamping, 0.0, tilt_damping),
];

impl Item for BearingSpec {
    const KIND: &'static str = ElementKind::Bearing.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        BEARING_ATTRIBUTES.iter().collect()
    }
}

/// The attributes of `<torsional_spring>`.
pub const TORSIONAL_SPRING_ATTRIBUTES: [Attribute<TorsionalSpringSpec>; 2] = [
    attr!(req TorsionalSpringSpec, TORSIONAL_SPRING_PARAMS[0], Dim::RotationalStiffness, stiffness),
    attr!(opt TorsionalSpringSpec, TORSIONAL_SPRING_PARAMS[1], Dim::RotationalDamping, 0.0, damping),
];

impl Item for TorsionalSpringSpec {
    const KIND: &'static str = ElementKind::TorsionalSpring.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        TORSIONAL_SPRING_ATTRIBUTES.iter().collect()
    }
}

/// The attribute of a constant `<prescribed_speed>` (a tabulated one has none: its speeds
/// are a `<table>`).
pub const PRESCRIBED_SPEED_ATTRIBUTES: [Attribute<PrescribedSpeedSpec>; 1] = [Attribute::required(
    SPEED_PARAMS[0],
    Dim::AngularVelocity,
    |s| match s.profile {
        SpeedProfileSpec::Constant(w) => w,
        SpeedProfileSpec::Table { .. } => f64::NAN,
    },
    |s, v| {
        if let SpeedProfileSpec::Constant(w) = &mut s.profile {
            *w = v;
        }
    },
)];

impl Item for PrescribedSpeedSpec {
    const KIND: &'static str = ElementKind::PrescribedSpeed.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        match self.profile {
            SpeedProfileSpec::Constant(_) => PRESCRIBED_SPEED_ATTRIBUTES.iter().collect(),
            SpeedProfileSpec::Table { .. } => Vec::new(),
        }
    }
}

/// A component of a constant load's `force` or `torque`.
macro_rules! load_component {
    ($i:expr, $field:ident, $c:expr, $dim:expr) => {
        Attribute::required(
            CONSTANT_LOAD_PARAMS[$i],
            $dim,
            |l: &LoadSpec| match &l.kind {
                LoadKind::Constant { $field, .. } => $field[$c],
                _ => f64::NAN,
            },
            |l: &mut LoadSpec, v| {
                if let LoadKind::Constant { $field, .. } = &mut l.kind {
                    $field[$c] = v;
                }
            },
        )
    };
}

/// The components of a constant `<load>`'s `force` and `torque` (vectors: read and written
/// by hand, validated and set through the table).
pub const CONSTANT_LOAD_COMPONENTS: [Attribute<LoadSpec>; 6] = [
    load_component!(0, force, 0, Dim::Force),
    load_component!(1, force, 1, Dim::Force),
    load_component!(2, force, 2, Dim::Force),
    load_component!(3, torque, 0, Dim::Torque),
    load_component!(4, torque, 1, Dim::Torque),
    load_component!(5, torque, 2, Dim::Torque),
];

/// A number of a speed-dependent load's law.
macro_rules! law_number {
    ($info:expr, $dim:expr, $V:ident, $f:ident) => {
        Attribute::required(
            $info,
            $dim,
            |l: &LoadSpec| match &l.kind {
                LoadKind::SpeedTorque {
                    law: TorqueLawSpec::$V { $f, .. },
                    ..
                } => *$f,
                _ => f64::NAN,
            },
            |l: &mut LoadSpec, v| {
                if let LoadKind::SpeedTorque {
                    law: TorqueLawSpec::$V { $f, .. },
                    ..
                } = &mut l.kind
                {
                    *$f = v;
                }
            },
        )
    };
}

/// The attributes of `<load type="propeller">`.
pub const PROPELLER_ATTRIBUTES: [Attribute<LoadSpec>; 2] = [
    law_number!(PROPELLER_PARAMS[0], Dim::Power, Propeller, p_max),
    law_number!(PROPELLER_PARAMS[1], Dim::AngularVelocity, Propeller, w_max),
];
/// The attributes of `<load type="quadratic">`.
pub const QUADRATIC_ATTRIBUTES: [Attribute<LoadSpec>; 2] = [
    law_number!(QUADRATIC_PARAMS[0], Dim::Torque, Quadratic, t0),
    law_number!(QUADRATIC_PARAMS[1], Dim::AngularVelocity, Quadratic, w0),
];
/// The attribute of `<load type="linear">`.
pub const LINEAR_LOAD_ATTRIBUTES: [Attribute<LoadSpec>; 1] = [law_number!(
    LINEAR_LAW_PARAMS[0],
    Dim::RotationalDamping,
    Linear,
    c
)];

impl Item for LoadSpec {
    const KIND: &'static str = ElementKind::Load.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        let t: &'static [Attribute<Self>] = match &self.kind {
            LoadKind::Constant { .. } => &[],
            LoadKind::SpeedTorque { law, .. } => match law {
                TorqueLawSpec::Propeller { .. } => &PROPELLER_ATTRIBUTES,
                TorqueLawSpec::Quadratic { .. } => &QUADRATIC_ATTRIBUTES,
                TorqueLawSpec::Linear { .. } => &LINEAR_LOAD_ATTRIBUTES,
                TorqueLawSpec::Table { .. } => &[],
            },
        };
        t.iter().collect()
    }
    fn components(&self) -> Vec<&'static Attribute<Self>> {
        match self.kind {
            LoadKind::Constant { .. } => CONSTANT_LOAD_COMPONENTS.iter().collect(),
            LoadKind::SpeedTorque { .. } => Vec::new(),
        }
    }
}

/// The stiffness attributes of `<mount>` (then its damping, by kind).
pub const MOUNT_ATTRIBUTES: [Attribute<MountSpec>; 2] = [
    attr!(req MountSpec, param(&ISOLATOR_PARAMS, "axial_stiffness"), Dim::Stiffness, axial_stiffness),
    attr!(req MountSpec, param(&ISOLATOR_PARAMS, "radial_stiffness"), Dim::Stiffness, radial_stiffness),
];
/// The damping coefficients of `<mount>`.
pub const MOUNT_DAMPING_ATTRIBUTES: [Attribute<MountSpec>; 2] = [
    Attribute::with_access(
        param(&ISOLATOR_PARAMS, "axial_damping"),
        Dim::Damping,
        Some(0.0),
        Write::Always,
        in_variant!(MountSpec, damping, MountDampingSpec::Coefficients { axial }),
    ),
    Attribute::with_access(
        param(&ISOLATOR_PARAMS, "radial_damping"),
        Dim::Damping,
        Some(0.0),
        Write::Always,
        in_variant!(
            MountSpec,
            damping,
            MountDampingSpec::Coefficients { radial }
        ),
    ),
];
/// The damping time of `<mount damping_time>`.
pub const MOUNT_TIME_ATTRIBUTES: [Attribute<MountSpec>; 1] = [Attribute::required(
    param(&ISOLATOR_TIME_PARAMS, "damping_time"),
    Dim::Time,
    |m| match m.damping {
        MountDampingSpec::Time(t) => t,
        MountDampingSpec::Coefficients { .. } => f64::NAN,
    },
    |m, v| {
        if let MountDampingSpec::Time(t) = &mut m.damping {
            *t = v;
        }
    },
)];

impl Item for MountSpec {
    const KIND: &'static str = ElementKind::Mount.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        let damping: &'static [Attribute<Self>] = match self.damping {
            MountDampingSpec::Coefficients { .. } => &MOUNT_DAMPING_ATTRIBUTES,
            MountDampingSpec::Time(_) => &MOUNT_TIME_ATTRIBUTES,
        };
        MOUNT_ATTRIBUTES.iter().chain(damping).collect()
    }
}

/// The attributes of `<coupling_joint>`.
pub const COUPLING_JOINT_ATTRIBUTES: [Attribute<CouplingJointSpec>; 5] = [
    attr!(req CouplingJointSpec, COUPLING_JOINT_PARAMS[0], Dim::Stiffness, axial_stiffness),
    attr!(req CouplingJointSpec, COUPLING_JOINT_PARAMS[1], Dim::RotationalStiffness, bending_stiffness),
    attr!(req CouplingJointSpec, COUPLING_JOINT_PARAMS[2], Dim::Length, length),
    attr!(opt CouplingJointSpec, COUPLING_JOINT_PARAMS[3], Dim::Damping, 0.0, translational_damping),
    attr!(opt CouplingJointSpec, COUPLING_JOINT_PARAMS[4], Dim::RotationalDamping, 0.0, rotational_damping),
];

const LIMIT: ParamInfo = ParamInfo::new("", "m", Rule::NonNegative);
const ANGLE_LIMIT: ParamInfo = ParamInfo::new("", "rad", Rule::NonNegative);

/// The attributes of a coupling joint's `<limits>` (the axial bounds must also be
/// ordered, `dx_min <= dx_max`).
pub const LIMITS_ATTRIBUTES: [Attribute<MisalignmentLimits>; 6] = [
    attr!(req MisalignmentLimits, ParamInfo::new("dx_min", "m", Rule::Finite), Dim::Length, dx_min),
    attr!(req MisalignmentLimits, ParamInfo::new("dx_max", "m", Rule::Finite), Dim::Length, dx_max),
    attr!(req MisalignmentLimits, LIMIT.renamed("dy"), Dim::Length, dy),
    attr!(req MisalignmentLimits, LIMIT.renamed("dz"), Dim::Length, dz),
    attr!(req MisalignmentLimits, ANGLE_LIMIT.renamed("theta_y"), Dim::Angle, theta_y),
    attr!(req MisalignmentLimits, ANGLE_LIMIT.renamed("theta_z"), Dim::Angle, theta_z),
];

impl Item for CouplingJointSpec {
    const KIND: &'static str = ElementKind::CouplingJoint.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        COUPLING_JOINT_ATTRIBUTES.iter().collect()
    }
    fn set_child(
        &mut self,
        child: &str,
        attribute: &str,
        value: f64,
    ) -> Option<Result<(), SpecError>> {
        let limits = self.limits.as_mut().filter(|_| child == "limits")?;
        Some(set_child_in(
            Self::KIND,
            &self.name,
            &LIMITS_ATTRIBUTES,
            limits,
            attribute,
            value,
        ))
    }
    fn check_children(&self) -> Result<(), SpecError> {
        match &self.limits {
            Some(l) => super::check_all(
                Self::KIND,
                &self.name,
                &LIMITS_ATTRIBUTES.iter().collect::<Vec<_>>(),
                l,
            ),
            None => Ok(()),
        }
    }
    fn child_attributes(&self) -> Vec<String> {
        match self.limits {
            Some(_) => LIMITS_ATTRIBUTES
                .iter()
                .map(|a| format!("limits.{}", a.name))
                .collect(),
            None => Vec::new(),
        }
    }
}

/// A diagonal entry of a bushing's stiffness (`k`) or damping matrix, or a preload
/// component, `i` in `[x, y, z, rx, ry, rz]`.
macro_rules! bushing_entry {
    (matrix $p:expr, $field:ident, $i:expr, $dim:expr) => {
        Attribute::optional(
            GENERAL_PARAMS[$p],
            $dim,
            0.0,
            Write::NonZero,
            |b: &BushingSpec| b.$field.diagonal()[$i],
            |b: &mut BushingSpec, v| b.$field.set_diagonal($i, v),
        )
    };
    (preload $p:expr, $i:expr, $dim:expr) => {
        Attribute::optional(
            GENERAL_PARAMS[$p],
            $dim,
            0.0,
            Write::NonZero,
            |b: &BushingSpec| b.preload[$i],
            |b: &mut BushingSpec, v| b.preload[$i] = v,
        )
    };
}

/// The diagonal stiffness and damping entries and the preload of `<bushing>` (the
/// components of its `<stiffness>`, `<damping>` and `<preload>` children; the engine
/// checks the matrices).
pub const BUSHING_COMPONENTS: [Attribute<BushingSpec>; 18] = [
    bushing_entry!(matrix 0, stiffness, 0, Dim::Stiffness),
    bushing_entry!(matrix 1, stiffness, 1, Dim::Stiffness),
    bushing_entry!(matrix 2, stiffness, 2, Dim::Stiffness),
    bushing_entry!(matrix 3, stiffness, 3, Dim::RotationalStiffness),
    bushing_entry!(matrix 4, stiffness, 4, Dim::RotationalStiffness),
    bushing_entry!(matrix 5, stiffness, 5, Dim::RotationalStiffness),
    bushing_entry!(matrix 6, damping, 0, Dim::Damping),
    bushing_entry!(matrix 7, damping, 1, Dim::Damping),
    bushing_entry!(matrix 8, damping, 2, Dim::Damping),
    bushing_entry!(matrix 9, damping, 3, Dim::RotationalDamping),
    bushing_entry!(matrix 10, damping, 4, Dim::RotationalDamping),
    bushing_entry!(matrix 11, damping, 5, Dim::RotationalDamping),
    bushing_entry!(preload 12, 0, Dim::Force),
    bushing_entry!(preload 13, 1, Dim::Force),
    bushing_entry!(preload 14, 2, Dim::Force),
    bushing_entry!(preload 15, 3, Dim::Torque),
    bushing_entry!(preload 16, 4, Dim::Torque),
    bushing_entry!(preload 17, 5, Dim::Torque),
];

impl Item for BushingSpec {
    const KIND: &'static str = ElementKind::Bushing.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        Vec::new()
    }
    fn components(&self) -> Vec<&'static Attribute<Self>> {
        BUSHING_COMPONENTS.iter().collect()
    }
}
