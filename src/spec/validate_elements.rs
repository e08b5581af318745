//! Checks of every element kind: references, each numeric attribute against its rule
//! ([`super::attributes`], the element's own rule where it has one) and the rules across
//! attributes, stated once in the element where the element has them (a gear coupling's
//! backlash smoothing, an internal mesh's sizes, a diaphragm's plate, coefficient tables).

use super::attributes::check_item;
use super::validate::{Names, R, bore, invalid, nonzero_axis, table};
use super::*;
use crate::elements::coupling::check_coefficient_table;
use crate::elements::coupling::gear::check_backlash;
use crate::elements::gear_mesh::check_sizes;
use nalgebra::Vector3;

/// An element error of item `item` (kind `kind`) as a spec error.
fn element(kind: &'static str, item: &str) -> impl Fn(crate::model::ElementError) -> SpecError {
    move |error| SpecError::Element {
        kind,
        item: item.into(),
        error,
    }
}

impl ModelSpec {
    /// Check every item of kind `kind`.
    pub(super) fn check_kind(&self, n: &Names<'_>, kind: ElementKind) -> R {
        let k = kind.tag();
        match kind {
            ElementKind::Bushing => self.bushings.iter().try_for_each(|b| check_bushing(n, b)),
            ElementKind::Bearing => self.bearings.iter().try_for_each(|b| {
                n.pair(k, &b.name, &b.parent, &b.child)?;
                check_item(b)
            }),
            ElementKind::TorsionalSpring => self.torsional_springs.iter().try_for_each(|s| {
                n.pair(k, &s.name, &s.parent, &s.child)?;
                check_item(s)?;
                if s.stiffness == 0.0 && s.damping == 0.0 {
                    return Err(invalid(
                        k,
                        &s.name,
                        "stiffness and damping are both zero".into(),
                    ));
                }
                Ok(())
            }),
            ElementKind::PrescribedSpeed => self.prescribed_speeds.iter().try_for_each(|s| {
                n.pair(k, &s.name, &s.parent, &s.child)?;
                if let SpeedProfileSpec::Table { time, speed } = &s.profile {
                    table(k, &s.name, "speed table", time, speed)?;
                }
                check_item(s)
            }),
            ElementKind::Load => self.loads.iter().try_for_each(|l| check_load(n, l)),
            ElementKind::Mount => self.mounts.iter().try_for_each(|m| {
                n.body(k, &m.name, &m.body, false)?;
                nonzero_axis(k, &m.name, "axis", &m.axis)?;
                check_item(m)
            }),
            ElementKind::CouplingJoint => self
                .coupling_joints
                .iter()
                .try_for_each(|c| check_coupling_joint(n, c)),
            ElementKind::Coupling => self.couplings.iter().try_for_each(|c| {
                n.pair(k, &c.name, &c.parent, &c.child)?;
                check_item(c)?;
                check_coupling(c)
            }),
            ElementKind::BallBearing => self.ball_bearings.iter().try_for_each(|b| {
                n.pair(k, &b.name, &b.parent, &b.child)?;
                b.source
                    .bearing()
                    .map_err(|e| invalid(k, &b.name, e.to_string()))?;
                check_item(b)
            }),
            ElementKind::GearMesh => self
                .gear_meshes
                .iter()
                .try_for_each(|g| check_gear_mesh(n, g)),
            ElementKind::QuillShaft => self.quill_shafts.iter().try_for_each(|q| {
                n.pair(k, &q.name, &q.parent, &q.child)?;
                check_item(q)?;
                bore(k, &q.name, q.inner_diameter, q.outer_diameter)
            }),
            ElementKind::FlexibleBody => self
                .flexible_bodies
                .iter()
                .try_for_each(|f| self.check_flexible(n, f)),
        }
    }
}

/// A bushing needs some stiffness, damping or a curve; its matrices the engine checks.
fn check_bushing(n: &Names<'_>, b: &BushingSpec) -> R {
    let k = ElementKind::Bushing.tag();
    n.pair(k, &b.name, &b.parent, &b.child)?;
    let stiff = b.stiffness.entries();
    let damp = b.damping.entries();
    let any = |m: &[[f64; 6]; 6]| m.iter().flatten().any(|v| *v != 0.0);
    if !any(&stiff) && !any(&damp) && b.curves.is_empty() {
        return Err(invalid(
            k,
            &b.name,
            "has neither stiffness nor damping".into(),
        ));
    }
    for (i, c) in b.curves.iter().enumerate() {
        if c.dof > 5 {
            return Err(invalid(
                k,
                &b.name,
                format!("curve {}: direction must be 0..5, got {}", i + 1, c.dof),
            ));
        }
        table(
            k,
            &b.name,
            &format!("curve {}", i + 1),
            &c.deflection,
            &c.force,
        )?;
    }
    Ok(())
}

fn check_load(n: &Names<'_>, l: &LoadSpec) -> R {
    let k = ElementKind::Load.tag();
    n.body(k, &l.name, &l.body, false)?;
    if let LoadKind::SpeedTorque { reference, law } = &l.kind {
        n.body(k, &l.name, reference, true)?;
        if reference == &l.body {
            return Err(invalid(k, &l.name, "reference is the loaded body".into()));
        }
        if let TorqueLawSpec::Table { speed, torque } = law {
            table(k, &l.name, "torque table", speed, torque)?;
        }
        if let TorqueLawSpec::Propeller {
            blades: Some(0), ..
        } = law
        {
            return Err(invalid(k, &l.name, "blades must be an integer >= 1".into()));
        }
    }
    check_item(l)
}

fn check_coupling_joint(n: &Names<'_>, c: &CouplingJointSpec) -> R {
    let k = ElementKind::CouplingJoint.tag();
    n.pair(k, &c.name, &c.parent, &c.child)?;
    check_item(c)?;
    if let Some(l) = &c.limits
        && l.dx_min > l.dx_max
    {
        return Err(invalid(
            k,
            &c.name,
            format!(
                "misalignment limits need dx_min <= dx_max, got {} and {}",
                l.dx_min, l.dx_max
            ),
        ));
    }
    Ok(())
}

/// The rules across a coupling's attributes and its tables (its numbers are checked by the
/// table).
fn check_coupling(c: &CouplingSpec) -> R {
    let k = ElementKind::Coupling.tag();
    let n = c.name.as_str();
    let el = element(k, n);
    match &c.kind {
        CouplingKindSpec::Flange | CouplingKindSpec::Elastomeric { .. } => {}
        CouplingKindSpec::Gear {
            backlash,
            smoothing,
            ..
        } => check_backlash(*backlash, *smoothing).map_err(el)?,
        CouplingKindSpec::Disc {
            deflection, force, ..
        } => {
            table(k, n, "axial force-deflection table", deflection, force)?;
        }
        CouplingKindSpec::Diaphragm {
            plate,
            speed,
            axial_stiffness,
            ..
        } => {
            plate
                .bending_stiffness()
                .map_err(|e| invalid(k, n, format!("diaphragm plate: {e}")))?;
            if !speed.is_empty() || !axial_stiffness.is_empty() {
                table(k, n, "axial stiffness-speed table", speed, axial_stiffness)?;
                check_coefficient_table("axial stiffness", "N/m", axial_stiffness).map_err(el)?;
            }
        }
        CouplingKindSpec::Fluid {
            speed,
            stiffness,
            damping,
            ..
        } => {
            table(k, n, "stiffness-speed table", speed, stiffness)?;
            table(k, n, "damping-speed table", speed, damping)?;
            check_coefficient_table("stiffness", "N m/rad", stiffness).map_err(&el)?;
            check_coefficient_table("damping", "N m s/rad", damping).map_err(el)?;
        }
    }
    Ok(())
}

/// The global direction of a body's link-frame x axis (its spin axis for gear meshes).
fn spin_axis(b: &BodySpec) -> Vector3<f64> {
    b.pose.rotation() * Vector3::x()
}

fn check_gear_mesh(n: &Names<'_>, g: &GearMeshSpec) -> R {
    let k = ElementKind::GearMesh.tag();
    n.body(k, &g.name, &g.pinion, false)?;
    n.body(k, &g.name, &g.gear, false)?;
    n.body(k, &g.name, &g.carrier, true)?;
    if g.pinion == g.gear {
        return Err(invalid(
            k,
            &g.name,
            "pinion and gear are the same body".into(),
        ));
    }
    check_item(g)?;
    check_sizes(g.kind, g.pinion_radius, g.gear_radius).map_err(element(k, &g.name))?;
    if let MeshStiffnessSpec::Iso6336(i) = &g.stiffness {
        g.iso_pair(i)
            .check()
            .map_err(|e| invalid(k, &g.name, format!("ISO 6336: {e}")))?;
    }
    for h in g.stiffness_harmonics.iter().chain(&g.te_harmonics) {
        if h.order == 0 || !h.amplitude.is_finite() || !h.phase.is_finite() {
            return Err(invalid(
                k,
                &g.name,
                "harmonics need order >= 1 and finite amplitude and phase".into(),
            ));
        }
    }
    let has_harmonics = !(g.stiffness_harmonics.is_empty() && g.te_harmonics.is_empty());
    let iso_teeth = matches!(g.stiffness, MeshStiffnessSpec::Iso6336(_));
    if has_harmonics && g.pinion_teeth.unwrap_or(0) == 0 && !iso_teeth {
        return Err(invalid(
            k,
            &g.name,
            "mesh-cycle harmonics need pinion_teeth (the mesh frequency is teeth x pinion speed)"
                .into(),
        ));
    }
    let (p, q) = (
        n.bodies.get(g.pinion.as_str()),
        n.bodies.get(g.gear.as_str()),
    );
    if let (Some(p), Some(q)) = (p, q) {
        let (a, b) = (spin_axis(p), spin_axis(q));
        // Parallel or antiparallel within 1e-6 rad: the mesh law assumes parallel axes.
        if a.cross(&b).norm() > 1e-6 {
            return Err(invalid(
                k,
                &g.name,
                format!(
                    "the spin axes (link x axes) of pinion '{}' {:?} and gear '{}' {:?} are not parallel (angle {:.4} deg)",
                    g.pinion,
                    [a.x, a.y, a.z],
                    g.gear,
                    [b.x, b.y, b.z],
                    a.cross(&b).norm().clamp(-1.0, 1.0).asin().to_degrees()
                ),
            ));
        }
    }
    Ok(())
}
