//! A flexible body's beam line read for the 1D analyses ([`line_view`]) and its
//! transfer-matrix chain ([`line_chain`]).

use super::{LineAxis, SpecChain, SpecChainError, StationRole};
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
    /// held by a bushing to ground (its diagonal stiffness and damping in the line's axes,
    /// `[x, y, z, rx, ry, rz]`, N/m, N m/rad and N s/m, N m s/rad)
    Grounded(String, Option<GroundBushing>),
}

/// A bushing from a line's interface to ground: diagonal stiffness and damping.
pub(super) type GroundBushing = ([f64; 6], [f64; 6]);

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
    if segments.is_empty() {
        return Err(SpecChainError::Unsupported {
            kind: "flexible_body",
            name: f.name.clone(),
            why: "a beam line without segments".into(),
        });
    }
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
            let bushing = match &i.connection {
                InterfaceConnection::Fixed => None,
                InterfaceConnection::Bushing { stiffness, damping } => Some((*stiffness, *damping)),
            };
            events.push((i.station, LineEvent::Grounded(i.name.clone(), bushing)));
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
/// [`crate::reference::shaft_line::add_supports`]: "the gearbox holds the spin angle").
/// An interface to `ground` clamps the line ([`Point::Clamp`]: the angle held in torsion,
/// deflection and slope in bending; at an end this is the clamped end condition), or, with
/// a bushing, adds its springs to ground (`rx` in torsion; `y` and `rz` in bending, which
/// must equal `z` and `ry`). Two rigid holds at one station are refused (the reaction split
/// would be undetermined). The ends are otherwise free.
///
/// The result lists every station in order with its lumped inertia (and mass in bending; 0
/// where there is none) and a [`LineAxis`]: the stations' global X and the sample spacing
/// that puts a response point on every node of the body's FE mesh.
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
    one_hold_per_station(&v, motion == Motion::Bending)?;
    if motion == Motion::Bending {
        for (_, e) in &v.events {
            if let LineEvent::Grounded(n, Some((k, c))) = e
                && (k[1] != k[2] || k[4] != k[5] || c[1] != c[2] || c[4] != c[5])
            {
                return Err(SpecChainError::Unsupported {
                    kind: "interface",
                    name: n.clone(),
                    why: "a bushing to ground with different y and z (or ry and rz) \
                          stiffness or damping: one bending plane does not describe both"
                        .into(),
                });
            }
        }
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
        masses: Vec::new(),
        held: Vec::new(),
        x: Vec::new(),
        roles: Vec::new(),
    };
    let mut ev = v.events.iter().peekable();
    let eps = 1e-9;
    for seg in &v.segments {
        let (sec, mat) = segment_section(seg).map_err(bad)?;
        let mut s = seg.x_start;
        loop {
            while let Some((x, e)) = ev.peek() {
                if *x <= s + eps * (1.0 + s.abs()) {
                    chain = st.emit(chain, *x, e);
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
    for (x, e) in ev {
        chain = st.emit(chain, *x, e);
    }
    let iso = v.flex.origin.isometry();
    let gx = |s: f64| (iso * nalgebra::Point3::new(s, 0.0, 0.0)).x;
    let x0 = v.segments[0].x_start;
    let axis = LineAxis {
        x_start: gx(x0),
        direction: if gx(x0 + 1.0) >= gx(x0) { 1.0 } else { -1.0 },
        station_x: st.x.iter().map(|&x| gx(x)).collect(),
        station_kinds: st.roles,
        node_spacing: line_node_spacing(&v.segments),
    };
    Ok(SpecChain {
        chain: chain.end(Boundary::Free),
        stations: st.stations,
        bodies: Vec::new(),
        inertias: st.inertias,
        masses: if motion == Motion::Bending {
            st.masses
        } else {
            Vec::new()
        },
        axis: Some(axis),
        held: st.held,
        springs: Vec::new(),
    })
}

/// Two rigid holds at one station (two supports, a support and a clamp, two clamps; only
/// clamps count when `lateral` is false, in torsion) leave the split of the reaction
/// between them undetermined: the boundary matrix is singular at every frequency. A
/// located error names the second.
pub(super) fn one_hold_per_station(v: &LineView<'_>, lateral: bool) -> Result<(), SpecChainError> {
    let mut last: Option<(f64, &str)> = None;
    for (x, e) in &v.events {
        let (kind, n) = match e {
            LineEvent::Support(n) if lateral => ("support", n),
            LineEvent::Grounded(n, None) => ("interface", n),
            _ => continue,
        };
        if let Some((y, m)) = last
            && (x - y).abs() <= 1e-9 * (1.0 + x.abs())
        {
            return Err(SpecChainError::Unsupported {
                kind,
                name: n.clone(),
                why: format!(
                    "station {x} m is already held by '{m}': two rigid holds at one station \
                     leave the split of the reaction between them undetermined (keep one)"
                ),
            });
        }
        last = Some((*x, n));
    }
    Ok(())
}

/// The sample spacing (m) that puts a response point on every node of a beam line's FE
/// mesh: the mesh divides each interval between its breakpoints (segment ends, interfaces,
/// supports, point masses: the chain's field ends) into the fewest equal elements not
/// longer than the smallest `max_element_length` (`crate::fe::ShaftLineSpec::mesh`); a
/// field of length `L` sampled at this spacing gets `ceil(L / h)` equal steps, the same
/// count (the factor matches the mesh's round-off guard).
pub fn line_node_spacing(segments: &[&SegmentSpec]) -> f64 {
    segments
        .iter()
        .map(|s| s.max_element_length)
        .fold(f64::INFINITY, f64::min)
        * (1.0 + 1e-12)
}

/// An interface to ground that a line-alone analysis cannot map (`what`: which): a
/// bushing to ground in the alignment (its line has rigid or radial-spring bearings and
/// clamps, no rotational spring).
pub(super) fn grounded_unsupported(interface: &str, what: &str) -> SpecChainError {
    SpecChainError::Unsupported {
        kind: "interface",
        name: interface.into(),
        why: format!(
            "a bushing from the line to ground: {what} of a line maps bearing supports and \
             clamps (connection=\"fixed\"), not a spring with a rotational stiffness (model \
             the support with a <support>, or use the full model: driveline modes)"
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
    masses: Vec<f64>,
    held: Vec<String>,
    /// station along the line (m)
    x: Vec<f64>,
    roles: Vec<StationRole>,
}

impl LineStations {
    /// A named station at `x`, with its lumped mass and inertia (0 without).
    fn name(&mut self, n: &str, x: f64, role: StationRole, mass: f64, inertia: f64) {
        self.stations.push(n.to_string());
        self.x.push(x);
        self.roles.push(role);
        self.masses.push(mass);
        self.inertias.push(inertia);
    }

    /// Appends the points and the named station of an event at `x`.
    fn emit(&mut self, chain: Chain, x: f64, e: &LineEvent) -> Chain {
        let motion = self.motion;
        let bending = motion == Motion::Bending;
        match e {
            LineEvent::Support(n) => {
                self.name(n, x, StationRole::Support, 0.0, 0.0);
                if bending {
                    chain.point(Point::Support { offset: 0.0 }).station(n)
                } else {
                    chain.station(n)
                }
            }
            LineEvent::Held(n) => {
                self.name(n, x, StationRole::Interface, 0.0, 0.0);
                if motion == Motion::Torsional {
                    self.held.push(n.clone());
                    chain.point(Point::Support { offset: 0.0 }).station(n)
                } else {
                    chain.station(n)
                }
            }
            LineEvent::Grounded(n, bushing) => {
                self.name(n, x, StationRole::Grounded, 0.0, 0.0);
                match (bushing, bending) {
                    (None, _) => {
                        // a clamp: the angle held in torsion; deflection and slope held in
                        // bending (at an end this is the clamped boundary)
                        self.held.push(n.clone());
                        chain.point(Point::Clamp { offset: 0.0 }).station(n)
                    }
                    (Some((k, c)), false) => chain
                        .point(Point::Ground(Spring::damped(k[3], c[3])))
                        .station(n),
                    // isotropic (checked): the y translation and rz rotation of the plane
                    (Some((k, c)), true) => chain
                        .point(Point::Ground(Spring::damped(k[1], c[1])))
                        .point(Point::GroundRotation(Spring::damped(k[5], c[5])))
                        .station(n),
                }
            }
            LineEvent::Lumped(n, m, jp, jd) => {
                if bending {
                    self.name(n, x, StationRole::Lumped, *m, *jd);
                    chain
                        .point(Point::Mass(*m))
                        .point(Point::Inertia(*jd))
                        .station(n)
                } else {
                    self.name(n, x, StationRole::Lumped, *m, *jp);
                    chain.point(Point::Inertia(*jp)).station(n)
                }
            }
        }
    }
}
