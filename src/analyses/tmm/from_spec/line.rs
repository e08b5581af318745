//! A flexible body's beam line read for the 1D analyses ([`line_view`]) and its
//! transfer-matrix chain ([`line_chain`]).

use super::{SpecChain, SpecChainError};
use crate::analyses::tmm::{Boundary, Chain, Field, Motion, Point, Spring};
use crate::spec::*;

/// Does any element other than flexible body `line`'s interfaces connect `body`?
pub(super) fn connected_elsewhere(spec: &ModelSpec, body: &str, line: &str) -> bool {
    let two = |p: &str, c: &str| p == body || c == body;
    spec.joints.iter().any(|j| two(&j.parent, &j.child))
        || spec.bushings.iter().any(|e| two(&e.parent, &e.child))
        || spec.bearings.iter().any(|e| two(&e.parent, &e.child))
        || spec
            .torsional_springs
            .iter()
            .any(|e| two(&e.parent, &e.child))
        || spec
            .prescribed_speeds
            .iter()
            .any(|e| two(&e.parent, &e.child))
        || spec.couplings.iter().any(|e| two(&e.parent, &e.child))
        || spec.ball_bearings.iter().any(|e| two(&e.parent, &e.child))
        || spec
            .coupling_joints
            .iter()
            .any(|e| two(&e.parent, &e.child))
        || spec.quill_shafts.iter().any(|e| two(&e.parent, &e.child))
        || spec.mounts.iter().any(|m| m.body == body)
        || spec
            .gear_meshes
            .iter()
            .any(|g| g.pinion == body || g.gear == body || g.carrier == body)
        || spec
            .flexible_bodies
            .iter()
            .filter(|f| f.name != line)
            .any(|f| f.interfaces.iter().any(|i| i.body == body))
}

/// What sits at a station of a flexible body's line.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum LineEvent {
    /// a rigid bearing support (lateral)
    Support(String),
    /// a lumped mass: name, mass, polar inertia, diametral inertia
    Lumped(String, f64, f64, f64),
    /// an interface to a body that belongs to the rest of the train: the line alone is
    /// held in torsion there (the convention of `driveline::reference::shaft_line::add_supports`)
    Held(String),
    /// an interface to `ground`: the line is clamped there (connection fixed, `None`), or
    /// held by a bushing to ground (its torsional stiffness and damping, N m/rad, N m s/rad)
    Grounded(String, Option<(f64, f64)>),
}

/// A flexible body's beam line, read for the 1D analyses: the segments (station from, to,
/// outer, inner, material) and the events at stations, sorted.
pub(super) struct LineView<'a> {
    pub flex: &'a FlexibleBodySpec,
    pub segments: Vec<&'a SegmentSpec>,
    pub events: Vec<(f64, LineEvent)>,
}

pub(super) fn line_view<'a>(
    spec: &'a ModelSpec,
    name: &str,
) -> Result<LineView<'a>, SpecChainError> {
    spec.validate()?;
    let f = spec
        .flexible_bodies
        .iter()
        .find(|f| f.name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = spec
                .flexible_bodies
                .iter()
                .map(|f| f.name.as_str())
                .collect();
            SpecChainError::NotAChain(format!(
                "no flexible body '{name}' (flexible bodies: {})",
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            ))
        })?;
    let FlexModelSpec::BeamLine {
        segments,
        point_masses,
    } = &f.model
    else {
        return Err(SpecChainError::Unsupported {
            kind: "flexible_body",
            name: f.name.clone(),
            why: "an imported FE model has no beam-line description to map".into(),
        });
    };
    let mut events: Vec<(f64, LineEvent)> = Vec::new();
    for s in &f.supports {
        events.push((s.station, LineEvent::Support(s.name.clone())));
    }
    for p in point_masses {
        events.push((
            p.station,
            LineEvent::Lumped(p.name.clone(), p.mass, p.polar_inertia, p.diametral_inertia),
        ));
    }
    for i in &f.interfaces {
        if i.body == GROUND {
            // a clamped end (or a bushing to ground): not a body to lump
            let torsion = match &i.connection {
                InterfaceConnection::Fixed => None,
                InterfaceConnection::Bushing { stiffness, damping } => {
                    Some((stiffness[3], damping[3]))
                }
            };
            events.push((i.station, LineEvent::Grounded(i.name.clone(), torsion)));
        } else if connected_elsewhere(spec, &i.body, &f.name) {
            events.push((i.station, LineEvent::Held(i.name.clone())));
        } else {
            let b = spec
                .bodies
                .iter()
                .find(|b| b.name == i.body)
                .ok_or_else(|| SpecChainError::Unsupported {
                    kind: "interface",
                    name: i.name.clone(),
                    why: format!("no body '{}' to attach to", i.body),
                })?;
            let mp = spec.mass_properties(b)?;
            // inertia in the line's axes: the body's link frame rotated into the line frame
            let r = (f.origin.isometry().rotation.inverse() * b.pose.isometry().rotation)
                .to_rotation_matrix()
                .into_inner();
            let j = r * mp.inertia * r.transpose();
            events.push((
                i.station,
                LineEvent::Lumped(i.name.clone(), mp.mass, j[(0, 0)], j[(1, 1)]),
            ));
        }
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(LineView {
        flex: f,
        segments: segments.iter().collect(),
        events,
    })
}

/// The transfer-matrix chain of flexible body `name`'s beam line alone (torsional or
/// bending in one plane): its segments as uniform fields (shaft in torsion, Timoshenko in
/// bending), point masses and the bodies attached only to it (a propeller) lumped at their
/// stations, its supports as rigid lateral supports in bending, and in torsion the angle
/// held at interfaces to bodies of the rest of the train (the line-alone convention of
/// [`crate::reference::shaft_line::add_supports`]: "the gearbox holds the spin angle"). Both ends
/// are otherwise free.
///
/// ```
/// use driveline::analyses::tmm::from_spec::line_chain;
/// use driveline::analyses::tmm::{FreeVibrationOptions, Motion, free_vibration};
/// use driveline::io::scenario::Scenario;
/// let sc = Scenario::open("hard_mounted").unwrap();
/// let line = line_chain(&sc.spec, "shaft_line", Motion::Torsional).unwrap();
/// assert_eq!(line.held, vec!["flange".to_string()]);
/// let fv = free_vibration(&line.chain, &FreeVibrationOptions::up_to(20.0)).unwrap();
/// assert!(fv.frequencies_hz()[0] > 1.0);
/// ```
pub fn line_chain(
    spec: &ModelSpec,
    name: &str,
    motion: Motion,
) -> Result<SpecChain, SpecChainError> {
    if motion == Motion::Axial {
        return Err(SpecChainError::NotAChain(
            "axial chains of a line are not mapped (torsional or bending)".into(),
        ));
    }
    let v = line_view(spec, name)?;
    if motion == Motion::Bending
        && let Some(n) = v.events.iter().find_map(|(_, e)| match e {
            LineEvent::Grounded(n, _) => Some(n),
            _ => None,
        })
    {
        return Err(grounded_unsupported(n, "the bending chain"));
    }
    let bad = |e: crate::fe::FeError| SpecChainError::Unsupported {
        kind: "flexible_body",
        name: name.into(),
        why: e.to_string(),
    };
    let mut chain = Chain::new(motion, Boundary::Free);
    let mut st = LineStations {
        motion,
        stations: Vec::new(),
        inertias: Vec::new(),
        held: Vec::new(),
    };
    let mut ev = v.events.iter().peekable();
    let eps = 1e-9;
    for seg in &v.segments {
        let (sec, mat) = segment_section(seg).map_err(bad)?;
        let mut s = seg.x_start;
        loop {
            while let Some((x, e)) = ev.peek() {
                if *x <= s + eps * (1.0 + s.abs()) {
                    chain = st.emit(chain, e);
                    ev.next();
                } else {
                    break;
                }
            }
            let next = ev
                .peek()
                .map(|(x, _)| *x)
                .filter(|x| *x < seg.x_end - eps * (1.0 + seg.x_end.abs()))
                .unwrap_or(seg.x_end);
            if next <= s {
                break;
            }
            chain = match motion {
                Motion::Bending => {
                    chain.field(Field::timoshenko(next - s, &sec, &mat).map_err(bad)?)
                }
                _ => chain.field(Field::shaft(next - s, &sec, &mat)),
            };
            s = next;
            if s >= seg.x_end {
                break;
            }
        }
    }
    for (_, e) in ev {
        chain = st.emit(chain, e);
    }
    Ok(SpecChain {
        chain: chain.end(Boundary::Free),
        stations: st.stations,
        bodies: Vec::new(),
        inertias: st.inertias,
        held: st.held,
        springs: Vec::new(),
    })
}

/// An interface to ground where a line-alone analysis cannot map it (`what`: which).
pub(super) fn grounded_unsupported(interface: &str, what: &str) -> SpecChainError {
    SpecChainError::Unsupported {
        kind: "interface",
        name: interface.into(),
        why: format!(
            "an interface to ground clamps the line; {what} of a line maps bearing \
             supports, not a clamp (model the support with a <support>, or use the full \
             model: driveline modes)"
        ),
    }
}

/// The section and material of a beam-line segment.
fn segment_section(
    seg: &SegmentSpec,
) -> Result<(crate::fe::Section, crate::fe::Material), crate::fe::FeError> {
    let sec = if seg.inner_diameter > 0.0 {
        crate::fe::Section::hollow_circle(seg.outer_diameter, seg.inner_diameter)
    } else {
        crate::fe::Section::solid_circle(seg.outer_diameter)
    }?;
    let mat = crate::fe::Material::new(seg.youngs_modulus, seg.shear_modulus, seg.density)?;
    Ok((sec, mat))
}

/// The stations of a line's chain as its events are placed.
struct LineStations {
    motion: Motion,
    stations: Vec<String>,
    inertias: Vec<f64>,
    held: Vec<String>,
}

impl LineStations {
    /// Appends the points and the named station of an event.
    fn emit(&mut self, chain: Chain, e: &LineEvent) -> Chain {
        let motion = self.motion;
        match e {
            LineEvent::Support(n) => {
                self.stations.push(n.clone());
                if motion == Motion::Bending {
                    chain.point(Point::Support { offset: 0.0 }).station(n)
                } else {
                    chain.station(n)
                }
            }
            LineEvent::Held(n) => {
                self.stations.push(n.clone());
                if motion == Motion::Torsional {
                    self.held.push(n.clone());
                    chain.point(Point::Support { offset: 0.0 }).station(n)
                } else {
                    chain.station(n)
                }
            }
            LineEvent::Grounded(n, torsion) => {
                // torsion only (the bending chain refuses a clamp before emitting)
                self.stations.push(n.clone());
                match torsion {
                    None => {
                        self.held.push(n.clone());
                        chain.point(Point::Support { offset: 0.0 }).station(n)
                    }
                    Some((k, c)) => chain
                        .point(Point::Ground(Spring::damped(*k, *c)))
                        .station(n),
                }
            }
            LineEvent::Lumped(n, m, jp, jd) => {
                self.stations.push(n.clone());
                if motion == Motion::Torsional {
                    self.inertias.push(*jp);
                    chain.point(Point::Inertia(*jp)).station(n)
                } else {
                    self.inertias.push(*jd);
                    chain
                        .point(Point::Mass(*m))
                        .point(Point::Inertia(*jd))
                        .station(n)
                }
            }
        }
    }
}
