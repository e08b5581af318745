//! The attribute tables of `<quill_shaft>` and `<flexible_body>` (its segments, point
//! masses, interfaces, supports and FE nodes).

use super::{Attribute, Item, Write, attr, param, set_child_in};
use crate::elements::beam::{QUILL_GEOMETRY, QUILL_PARAMS};
use crate::elements::flexible_joint::INTERFACE_BUSHING_PARAMS;
use crate::model::{ParamInfo, Rule};
use crate::spec::*;

const BORE: ParamInfo = ParamInfo::new("inner_diameter", "m", Rule::NonNegative);

/// The attributes of `<quill_shaft>` before its `split_mass` flag (its bore must also be
/// below its outer diameter).
pub const QUILL_ATTRIBUTES: [Attribute<QuillShaftSpec>; 6] = [
    attr!(req QuillShaftSpec, param(&QUILL_GEOMETRY, "length"), Dim::Length, length),
    attr!(req QuillShaftSpec, param(&QUILL_GEOMETRY, "outer_diameter"), Dim::Length, outer_diameter),
    attr!(opt QuillShaftSpec, BORE, Dim::Length, 0.0, inner_diameter),
    attr!(req QuillShaftSpec, param(&QUILL_PARAMS, "youngs_modulus"), Dim::Modulus, youngs_modulus),
    attr!(req QuillShaftSpec, param(&QUILL_PARAMS, "shear_modulus"), Dim::Modulus, shear_modulus),
    attr!(req QuillShaftSpec, param(&QUILL_GEOMETRY, "density"), Dim::Density, density),
];
/// The attribute of `<quill_shaft>` after its `split_mass` flag.
pub const QUILL_DAMPING_ATTRIBUTES: [Attribute<QuillShaftSpec>; 1] = [attr!(
    opt QuillShaftSpec,
    param(&QUILL_PARAMS, "damping_time"),
    Dim::Time,
    0.0,
    damping_time
)];

impl Item for QuillShaftSpec {
    const KIND: &'static str = ElementKind::QuillShaft.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        QUILL_ATTRIBUTES
            .iter()
            .chain(&QUILL_DAMPING_ATTRIBUTES)
            .collect()
    }
}

const POSITIVE_LENGTH: ParamInfo = ParamInfo::new("", "m", Rule::Positive);
const MODULUS: ParamInfo = ParamInfo::new("", "Pa", Rule::Positive);

/// The attributes of a `<segment>` of a flexible body's beam line (contiguous, `x_end >
/// x_start`, bore below the outer diameter, one material per line).
pub const SEGMENT_ATTRIBUTES: [Attribute<SegmentSpec>; 8] = [
    attr!(req SegmentSpec, ParamInfo::new("x_start", "m", Rule::Finite), Dim::Length, x_start),
    attr!(req SegmentSpec, ParamInfo::new("x_end", "m", Rule::Finite), Dim::Length, x_end),
    attr!(req SegmentSpec, POSITIVE_LENGTH.renamed("outer_diameter"), Dim::Length, outer_diameter),
    attr!(opt SegmentSpec, BORE, Dim::Length, 0.0, inner_diameter),
    attr!(req SegmentSpec, MODULUS.renamed("youngs_modulus"), Dim::Modulus, youngs_modulus),
    attr!(req SegmentSpec, MODULUS.renamed("shear_modulus"), Dim::Modulus, shear_modulus),
    attr!(req SegmentSpec, ParamInfo::new("density", "kg/m^3", Rule::Positive), Dim::Density, density),
    attr!(req SegmentSpec, POSITIVE_LENGTH.renamed("max_element_length"), Dim::Length, max_element_length),
];

const INERTIA: ParamInfo = ParamInfo::new("", "kg m^2", Rule::NonNegative);
const STATION: ParamInfo = ParamInfo::new("station", "m", Rule::Finite);

/// The attributes of a `<point_mass>` on a beam line.
pub const POINT_MASS_ATTRIBUTES: [Attribute<PointMassSpec>; 4] = [
    attr!(req PointMassSpec, STATION, Dim::Length, station),
    attr!(req PointMassSpec, ParamInfo::new("mass", "kg", Rule::Positive), Dim::Mass, mass),
    attr!(opt PointMassSpec, INERTIA.renamed("polar_inertia"), Dim::Inertia, 0.0, polar_inertia),
    attr!(opt PointMassSpec, INERTIA.renamed("diametral_inertia"), Dim::Inertia, 0.0, diametral_inertia),
];

impl Item for PointMassSpec {
    const KIND: &'static str = "point_mass";
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        POINT_MASS_ATTRIBUTES.iter().collect()
    }
}

/// The station of an `<interface>`.
pub const INTERFACE_ATTRIBUTES: [Attribute<InterfaceSpec>; 1] =
    [attr!(req InterfaceSpec, STATION, Dim::Length, station)];

/// An entry of a bushing interface's stiffness (`$field` `stiffness`) or damping.
macro_rules! interface_entry {
    ($p:expr, $field:ident, $i:expr, $dim:expr) => {
        Attribute::optional(
            INTERFACE_BUSHING_PARAMS[$p],
            $dim,
            0.0,
            Write::Always,
            |s: &InterfaceSpec| match &s.connection {
                InterfaceConnection::Bushing { $field, .. } => $field[$i],
                InterfaceConnection::Fixed => f64::NAN,
            },
            |s: &mut InterfaceSpec, v| {
                if let InterfaceConnection::Bushing { $field, .. } = &mut s.connection {
                    $field[$i] = v;
                }
            },
        )
    };
}

/// The stiffness and damping entries of a bushing `<interface>` (its `<stiffness>` and
/// `<damping>` children, with the element's rules).
pub const INTERFACE_BUSHING_COMPONENTS: [Attribute<InterfaceSpec>; 12] = [
    interface_entry!(0, stiffness, 0, Dim::Stiffness),
    interface_entry!(1, stiffness, 1, Dim::Stiffness),
    interface_entry!(2, stiffness, 2, Dim::Stiffness),
    interface_entry!(3, stiffness, 3, Dim::RotationalStiffness),
    interface_entry!(4, stiffness, 4, Dim::RotationalStiffness),
    interface_entry!(5, stiffness, 5, Dim::RotationalStiffness),
    interface_entry!(6, damping, 0, Dim::Damping),
    interface_entry!(7, damping, 1, Dim::Damping),
    interface_entry!(8, damping, 2, Dim::Damping),
    interface_entry!(9, damping, 3, Dim::RotationalDamping),
    interface_entry!(10, damping, 4, Dim::RotationalDamping),
    interface_entry!(11, damping, 5, Dim::RotationalDamping),
];

impl Item for InterfaceSpec {
    const KIND: &'static str = "interface";
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        INTERFACE_ATTRIBUTES.iter().collect()
    }
    fn components(&self) -> Vec<&'static Attribute<Self>> {
        match self.connection {
            InterfaceConnection::Fixed => Vec::new(),
            InterfaceConnection::Bushing { .. } => INTERFACE_BUSHING_COMPONENTS.iter().collect(),
        }
    }
}

/// The station of a `<support>`.
pub const SUPPORT_ATTRIBUTES: [Attribute<SupportSpec>; 1] =
    [attr!(req SupportSpec, STATION, Dim::Length, station)];

impl Item for SupportSpec {
    const KIND: &'static str = "support";
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        SUPPORT_ATTRIBUTES.iter().collect()
    }
}

/// The station of an `<fe_node>` of an imported model (then its `first_dof`, an integer).
pub const FE_NODE_ATTRIBUTES: [Attribute<FeNodeSpec>; 1] =
    [attr!(req FeNodeSpec, STATION, Dim::Length, station)];

/// The modal cut-off of a `<flexible_body cutoff_frequency>` (below the module's bound).
pub const CUTOFF_ATTRIBUTES: [Attribute<FlexibleBodySpec>; 1] = [Attribute::required(
    ParamInfo::new("cutoff_frequency", "Hz", Rule::Positive),
    Dim::Frequency,
    |f| match f.modes {
        ModeSelection::Cutoff(c) => c,
        ModeSelection::Count(_) => f64::NAN,
    },
    |f, v| {
        if let ModeSelection::Cutoff(c) = &mut f.modes {
            *c = v;
        }
    },
)];
/// The modal damping of `<flexible_body>`.
pub const MODAL_DAMPING_ATTRIBUTES: [Attribute<FlexibleBodySpec>; 1] = [attr!(
    opt FlexibleBodySpec,
    ParamInfo::new("modal_damping", "", Rule::HalfOpen { min: 0.0, max: 1.0 }),
    Dim::Ratio,
    0.0,
    modal_damping
)];

impl Item for FlexibleBodySpec {
    const KIND: &'static str = ElementKind::FlexibleBody.tag();
    fn item_name(&self) -> &str {
        &self.name
    }
    fn attributes(&self) -> Vec<&'static Attribute<Self>> {
        let cutoff: &'static [Attribute<Self>] = match self.modes {
            ModeSelection::Cutoff(_) => &CUTOFF_ATTRIBUTES,
            ModeSelection::Count(_) => &[],
        };
        cutoff.iter().chain(&MODAL_DAMPING_ATTRIBUTES).collect()
    }
    /// Segment `i` (1-based, in line order) as the child `segment<i>`.
    fn set_child(
        &mut self,
        child: &str,
        attribute: &str,
        value: f64,
    ) -> Option<Result<(), SpecError>> {
        let i: usize = child.strip_prefix("segment")?.parse().ok()?;
        let FlexModelSpec::BeamLine { segments, .. } = &mut self.model else {
            return None;
        };
        let s = segments.get_mut(i.checked_sub(1)?)?;
        Some(set_child_in(
            Self::KIND,
            &self.name,
            &SEGMENT_ATTRIBUTES,
            s,
            attribute,
            value,
        ))
    }
    fn child_attributes(&self) -> Vec<String> {
        match &self.model {
            FlexModelSpec::BeamLine { segments, .. } if !segments.is_empty() => SEGMENT_ATTRIBUTES
                .iter()
                .map(|a| format!("segment<i>.{}", a.name))
                .collect(),
            _ => Vec::new(),
        }
    }
}
