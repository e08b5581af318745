//! The mount layout of a scenario: which mount fills which slot of the design, read from
//! the scenario and written back with a new design.

use super::SuspensionFullError;
use crate::analyses::suspension::SuspensionDesign;
use crate::spec::{ModelSpec, MountDampingSpec, MountSpec};
use nalgebra::Vector3;
use serde::Serialize;

/// Which slot of the layout a mount fills: the index into [`SuspensionDesign::isolators`].
fn slot_of(p: [f64; 3], axis: [f64; 3]) -> Option<usize> {
    let tol = 1e-9;
    let along = |i: usize| (axis[i].abs() - 1.0).abs() < tol;
    if along(2) {
        // order of `isolators`: x in [x_A, 0, -x_A], y in [y_A, -y_A]
        let xi = if p[0] > tol {
            0
        } else if p[0] < -tol {
            2
        } else {
            1
        };
        let yi = if p[1] > 0.0 { 0 } else { 1 };
        Some(xi * 2 + yi)
    } else if along(0) {
        Some(if p[1] > 0.0 { 6 } else { 7 })
    } else {
        None
    }
}

/// The design and the mount names of the case's eight isolators, in
/// [`SuspensionDesign::isolators`] order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MountLayout {
    /// The suspended body.
    pub body: String,
    /// The design the mounts describe.
    pub design: SuspensionDesign,
    /// Mount names by slot.
    pub names: [String; 8],
    /// Damping time `D / K` of the mounts (s).
    pub damping_time: f64,
}

/// Read the eight isolators of `body` in `spec` as a [`SuspensionDesign`]; errors name the
/// mount that does not fit the layout (positions to 1e-6 m, stiffnesses to 1e-9 relative).
pub fn read_layout(spec: &ModelSpec, body: &str) -> Result<MountLayout, SuspensionFullError> {
    let b = spec
        .bodies
        .iter()
        .find(|b| b.name == body)
        .ok_or_else(|| SuspensionFullError::NoBody(body.into()))?;
    let bad = |mount: &str, why: String| SuspensionFullError::Layout {
        body: body.into(),
        mount: mount.into(),
        why,
    };
    if b.pose.rpy.iter().any(|a| *a != 0.0) {
        return Err(bad(
            "*",
            "the body's link frame must be aligned with the global axes".into(),
        ));
    }
    let mounts: Vec<&MountSpec> = spec.mounts.iter().filter(|m| m.body == body).collect();
    if mounts.len() != 8 {
        return Err(bad(
            "*",
            format!("{} mounts found, the layout has 8", mounts.len()),
        ));
    }
    let mut slots: [Option<&MountSpec>; 8] = [None; 8];
    for m in &mounts {
        let s = slot_of(m.position, m.axis)
            .ok_or_else(|| bad(&m.name, format!("axis {:?} is neither z nor x", m.axis)))?;
        if let Some(o) = slots[s] {
            return Err(bad(
                &m.name,
                format!("takes the same place in the layout as '{}'", o.name),
            ));
        }
        slots[s] = Some(m);
    }
    let m: Vec<&MountSpec> = slots
        .iter()
        .map(|s| s.expect("8 distinct slots of 8"))
        .collect();
    let design = SuspensionDesign {
        k_a: m[0].axial_stiffness,
        k_r: m[0].radial_stiffness,
        x_a: m[0].position[0],
        y_a: m[0].position[1],
        z_a: m[0].position[2],
        x_b: m[6].position[0],
        y_b: m[6].position[1],
        z_b: m[6].position[2],
    };
    let damping_time = match &m[0].damping {
        MountDampingSpec::Time(t) => *t,
        // coefficients: the equivalent damping time of the axial direction (the 6x6
        // damping is then exact for the axial and approximate for the radial direction)
        MountDampingSpec::Coefficients { axial, .. } if design.k_a > 0.0 => axial / design.k_a,
        MountDampingSpec::Coefficients { .. } => 0.0,
    };
    let want = design.isolators(damping_time)?;
    for (mm, iso) in m.iter().zip(&want) {
        let dp = (Vector3::from(mm.position) - Vector3::from(iso.position)).norm();
        if dp > 1e-6 {
            return Err(bad(
                &mm.name,
                format!(
                    "position {:?} does not match the layout's {:?}",
                    mm.position, iso.position
                ),
            ));
        }
        let rel = |a: f64, b: f64| (a - b).abs() > 1e-9 * b.abs().max(1.0);
        if rel(mm.axial_stiffness, design.k_a) || rel(mm.radial_stiffness, design.k_r) {
            return Err(bad(
                &mm.name,
                "all isolators must share one K_a and one K_r".into(),
            ));
        }
    }
    Ok(MountLayout {
        body: body.into(),
        design,
        names: std::array::from_fn(|i| m[i].name.clone()),
        damping_time,
    })
}

/// A copy of `spec` with the mounts of `layout` moved and re-stiffened to design `d`
/// (names, damping law and chocking kept): the resilient model of a candidate design.
pub fn with_design(
    spec: &ModelSpec,
    layout: &MountLayout,
    d: &SuspensionDesign,
) -> Result<ModelSpec, SuspensionFullError> {
    let isos = d.isolators(layout.damping_time)?;
    let mut s = spec.clone();
    for (name, iso) in layout.names.iter().zip(&isos) {
        let m = s
            .mounts
            .iter_mut()
            .find(|m| &m.name == name)
            .ok_or_else(|| SuspensionFullError::Layout {
                body: layout.body.clone(),
                mount: name.clone(),
                why: "not in the scenario".into(),
            })?;
        m.position = iso.position;
        m.axis = iso.axis;
        m.axial_stiffness = iso.k_axial;
        m.radial_stiffness = iso.k_radial;
    }
    Ok(s)
}
