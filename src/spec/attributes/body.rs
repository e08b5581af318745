//! The numeric attributes of a link (`<mass value>`, `<inertia ixx ...>` or `<density
//! value>`), for [`ModelSpec::set_attribute`](crate::spec::ModelSpec::set_attribute): the
//! standard URDF part is read and written with its own code, and the engine checks the
//! mass properties when the model compiles.

use super::{Attribute, Item};
use crate::model::body::BODY_PARAMS;
use crate::model::{ParamInfo, Rule};
use crate::spec::{BodySpec, Dim, MassSpec};

/// A number of a link's `<inertial>`.
macro_rules! inertial {
    ($i:expr, $dim:expr, $($f:tt)+) => {
        Attribute::with_access(
            BODY_PARAMS[$i],
            $dim,
            None,
            super::Write::Always,
            (
                |b: &BodySpec| match &b.mass {
                    MassSpec::Inertial(i) => i.$($f)+,
                    MassSpec::Geometry { .. } => f64::NAN,
                },
                |b: &mut BodySpec, v| {
                    if let MassSpec::Inertial(i) = &mut b.mass {
                        i.$($f)+ = v;
                    }
                },
            ),
        )
    };
}

/// The `<inertial>` numbers of a link: mass and inertia (about the centre of mass, in the
/// `<inertial>` frame).
pub const INERTIAL_ATTRIBUTES: [Attribute<BodySpec>; 7] = [
    inertial!(0, Dim::Mass, mass),
    inertial!(1, Dim::Inertia, inertia.ixx),
    inertial!(2, Dim::Inertia, inertia.ixy),
    inertial!(3, Dim::Inertia, inertia.ixz),
    inertial!(4, Dim::Inertia, inertia.iyy),
    inertial!(5, Dim::Inertia, inertia.iyz),
    inertial!(6, Dim::Inertia, inertia.izz),
];

/// The `<density value>` of a link whose mass comes from its geometry.
pub const DENSITY_ATTRIBUTES: [Attribute<BodySpec>; 1] = [Attribute::with_access(
    ParamInfo::new("density", "kg/m^3", Rule::Positive),
    Dim::Density,
    None,
    super::Write::Always,
    (
        |b| match b.mass {
            MassSpec::Geometry { density } => density,
            MassSpec::Inertial(_) => f64::NAN,
        },
        |b, v| {
            if let MassSpec::Geometry { density } = &mut b.mass {
                *density = v;
            }
        },
    ),
)];

impl Item for BodySpec {
    const KIND: &'static str = "body";
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        match self.mass {
            MassSpec::Inertial(_) => INERTIAL_ATTRIBUTES.iter().collect(),
            MassSpec::Geometry { .. } => DENSITY_ATTRIBUTES.iter().collect(),
        }
    }
}
