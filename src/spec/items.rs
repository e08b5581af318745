//! The kinds of extension elements a scenario holds (the one list of their tags: the reader,
//! the writer and the validation match on [`ElementKind`], so a kind added here must be
//! read, written and validated), and the dispatch of
//! [`ModelSpec::set_attribute`] to the item of a name.

use super::attributes::{ANALYSIS_ATTRIBUTES, Item, set_in, set_item};
use super::attributes::{AnalysisOptional, analysis_optional};
use super::*;

/// A kind of extension element, in the order a scenario is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ElementKind {
    /// `<bushing>`
    Bushing,
    /// `<bearing>`
    Bearing,
    /// `<torsional_spring>`
    TorsionalSpring,
    /// `<prescribed_speed>`
    PrescribedSpeed,
    /// `<load>`
    Load,
    /// `<mount>`
    Mount,
    /// `<coupling_joint>`
    CouplingJoint,
    /// `<coupling>`
    Coupling,
    /// `<ball_bearing>`
    BallBearing,
    /// `<gear_mesh>`
    GearMesh,
    /// `<quill_shaft>`
    QuillShaft,
    /// `<flexible_body>`
    FlexibleBody,
}

impl ElementKind {
    /// Every kind, in the order a scenario is written.
    pub const ALL: [ElementKind; 12] = [
        ElementKind::Bushing,
        ElementKind::Bearing,
        ElementKind::TorsionalSpring,
        ElementKind::PrescribedSpeed,
        ElementKind::Load,
        ElementKind::Mount,
        ElementKind::CouplingJoint,
        ElementKind::Coupling,
        ElementKind::BallBearing,
        ElementKind::GearMesh,
        ElementKind::QuillShaft,
        ElementKind::FlexibleBody,
    ];

    /// The scenario tag (also the kind named in messages).
    pub const fn tag(self) -> &'static str {
        match self {
            ElementKind::Bushing => "bushing",
            ElementKind::Bearing => "bearing",
            ElementKind::TorsionalSpring => "torsional_spring",
            ElementKind::PrescribedSpeed => "prescribed_speed",
            ElementKind::Load => "load",
            ElementKind::Mount => "mount",
            ElementKind::CouplingJoint => "coupling_joint",
            ElementKind::Coupling => "coupling",
            ElementKind::BallBearing => "ball_bearing",
            ElementKind::GearMesh => "gear_mesh",
            ElementKind::QuillShaft => "quill_shaft",
            ElementKind::FlexibleBody => "flexible_body",
        }
    }

    /// The kind of scenario tag `tag`.
    pub fn from_tag(tag: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.tag() == tag)
    }
}

impl ModelSpec {
    /// The names of the items of kind `kind`, in spec order.
    pub fn names_of(&self, kind: ElementKind) -> Vec<&str> {
        fn names<T: Item>(v: &[T]) -> Vec<&str> {
            v.iter().map(|x| x.item_name()).collect()
        }
        match kind {
            ElementKind::Bushing => names(&self.bushings),
            ElementKind::Bearing => names(&self.bearings),
            ElementKind::TorsionalSpring => names(&self.torsional_springs),
            ElementKind::PrescribedSpeed => names(&self.prescribed_speeds),
            ElementKind::Load => names(&self.loads),
            ElementKind::Mount => names(&self.mounts),
            ElementKind::CouplingJoint => names(&self.coupling_joints),
            ElementKind::Coupling => names(&self.couplings),
            ElementKind::BallBearing => names(&self.ball_bearings),
            ElementKind::GearMesh => names(&self.gear_meshes),
            ElementKind::QuillShaft => names(&self.quill_shafts),
            ElementKind::FlexibleBody => names(&self.flexible_bodies),
        }
    }
}

/// Set `attribute` of the item of `items` called `name`, if there is one.
fn set_named<T: Item>(
    items: &mut [T],
    name: &str,
    attribute: &str,
    value: f64,
) -> Option<Result<(), SpecError>> {
    let item = items.iter_mut().find(|x| x.item_name() == name)?;
    Some(set_item(item, attribute, value))
}

/// [`ModelSpec::set_attribute`]: the item called `element` (a body, an element of any
/// kind, a sub-item of a flexible body, or `analysis`).
pub(super) fn set_attribute(
    spec: &mut ModelSpec,
    element: &str,
    attribute: &str,
    value: f64,
) -> Result<(), SpecError> {
    let (a, v) = (attribute, value);
    if let Some(r) = set_named(&mut spec.bodies, element, a, v) {
        return r;
    }
    for kind in ElementKind::ALL {
        let r = match kind {
            ElementKind::Bushing => set_named(&mut spec.bushings, element, a, v),
            ElementKind::Bearing => set_named(&mut spec.bearings, element, a, v),
            ElementKind::TorsionalSpring => set_named(&mut spec.torsional_springs, element, a, v),
            ElementKind::PrescribedSpeed => set_named(&mut spec.prescribed_speeds, element, a, v),
            ElementKind::Load => set_named(&mut spec.loads, element, a, v),
            ElementKind::Mount => set_named(&mut spec.mounts, element, a, v),
            ElementKind::CouplingJoint => set_named(&mut spec.coupling_joints, element, a, v),
            ElementKind::Coupling => set_named(&mut spec.couplings, element, a, v),
            ElementKind::BallBearing => set_named(&mut spec.ball_bearings, element, a, v),
            ElementKind::GearMesh => set_named(&mut spec.gear_meshes, element, a, v),
            ElementKind::QuillShaft => set_named(&mut spec.quill_shafts, element, a, v),
            ElementKind::FlexibleBody => set_named(&mut spec.flexible_bodies, element, a, v),
        };
        if let Some(r) = r {
            return r;
        }
    }
    for f in &mut spec.flexible_bodies {
        if let Some(r) = set_named(&mut f.interfaces, element, a, v)
            .or_else(|| set_named(&mut f.supports, element, a, v))
        {
            return r;
        }
        if let FlexModelSpec::BeamLine { point_masses, .. } = &mut f.model
            && let Some(r) = set_named(point_masses, element, a, v)
        {
            return r;
        }
    }
    if element == "analysis" {
        if let Some(o) = analysis_optional(attribute) {
            return set_optional(&mut spec.analysis, o, value);
        }
        let t: Vec<_> = ANALYSIS_ATTRIBUTES.iter().collect();
        return set_in("analysis", "analysis", &t, &mut spec.analysis, a, v);
    }
    Err(SpecError::UnknownItem {
        name: element.into(),
    })
}

fn set_optional(a: &mut AnalysisSpec, o: &AnalysisOptional, value: f64) -> Result<(), SpecError> {
    o.info.check(value).map_err(|error| SpecError::Element {
        kind: "analysis",
        item: "analysis".into(),
        error,
    })?;
    *(o.field)(a) = Some(value);
    Ok(())
}
