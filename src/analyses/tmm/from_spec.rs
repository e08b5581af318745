//! The torsional transfer-matrix chain of a scenario's shaft line ([`torsional_chain`]).
//!
//! How a [`ModelSpec`] maps to a chain (seed 000, "Transfer Matrices": lumped inertias
//! joined by in-line springs, Fig. 19):
//! - **Stations** are the bodies, grouped where they are joined rigidly (fixed joints and
//!   flange couplings, seed 000 Fig. 21: a flange transmits everything). A station's
//!   inertia is the sum of its bodies' polar inertias about the global X axis through each
//!   centre of mass (the shaft line runs along X, as in every reference model).
//! - **In-line springs** between stations: quill shafts (`G Ip / L`, damping `beta G Ip / L`
//!   from the stiffness-proportional damping time; massless, as in the multibody model,
//!   unless `split_mass`, then a distributed shaft field carrying the tube's inertia),
//!   torsional springs, bushings without a free spin about x (their `rx` entries), and every
//!   coupling except a flange with its torsion at rest
//!   ([`CouplingKindSpec::torsion_at_rest`]: a fluid coupling's tables at speed 0, a gear
//!   coupling's backlash ignored).
//! - **To ground**: a prescribed speed holds the angle of its body in a linear vibration
//!   analysis (a rigid support, reference-uuv.md "Torsional model": "a prescribed speed
//!   fixes the angle history of that section"), as does a fixed joint to ground; springs to
//!   ground become grounded springs; revolute joints, bearings, ball bearings, mounts and
//!   coupling joints carry no torsion and are left out.
//! - The stations joined by springs must form **one open chain** (each station with at
//!   most two neighbours, connected). Gear meshes (geared branches) and flexible bodies are
//!   not mapped: the call fails with [`SpecChainError::Unsupported`] naming the element.
//!
//! ```
//! use driveline::analyses::tmm::from_spec::torsional_chain;
//! use driveline::analyses::tmm::{FreeVibrationOptions, free_vibration};
//! use driveline::io::scenario::Scenario;
//! let sc = Scenario::open("torsional_chain").unwrap();
//! let line = torsional_chain(&sc.spec).unwrap();
//! assert_eq!(line.stations.len(), 10);
//! let fv = free_vibration(&line.chain, &FreeVibrationOptions::up_to(200.0)).unwrap();
//! assert!(fv.check.unwrap().passed);
//! ```

use super::{Boundary, Chain, Field, Motion, Point, Spring};
use crate::spec::*;
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;

/// Why a spec has no torsional chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpecChainError {
    /// An element the mapping does not handle.
    #[error("{kind} '{name}': {why}")]
    Unsupported {
        /// element kind
        kind: &'static str,
        /// its name
        name: String,
        /// why
        why: String,
    },
    /// The torsional elements do not form a single open chain.
    #[error("not a single torsional chain: {0}")]
    NotAChain(String),
    /// The spec is invalid.
    #[error(transparent)]
    Spec(#[from] SpecError),
}

/// A scenario's torsional chain and how its stations relate to the scenario's names.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecChain {
    /// The chain (free ends, supports where angles are held).
    pub chain: Chain,
    /// Station names in chain order (the first body of each rigid group).
    pub stations: Vec<String>,
    /// Bodies of each station.
    pub bodies: Vec<Vec<String>>,
    /// Polar inertia of each station (kg m^2).
    pub inertias: Vec<f64>,
    /// Stations whose angle is held (prescribed speed or fixed to ground).
    pub held: Vec<String>,
    /// The springs between consecutive stations: `(element names, k N m/rad, c N m s/rad)`.
    pub springs: Vec<(Vec<String>, f64, f64)>,
}

/// Elements between two stations: names, summed stiffness and damping, and the field of a
/// split-mass quill shaft `(length, GJ, rho Ip)`.
type Between = (Vec<String>, f64, f64, Option<(f64, f64, f64)>);

/// Union-find over body indices.
struct Groups(Vec<usize>);

impl Groups {
    fn find(&mut self, i: usize) -> usize {
        let mut r = i;
        while self.0[r] != r {
            r = self.0[r];
        }
        self.0[i] = r;
        r
    }
    fn join(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.0[ra.max(rb)] = ra.min(rb);
        }
    }
}

/// An elastic connection between two bodies (or a body and ground).
struct Edge {
    name: String,
    a: String,
    b: String,
    k: f64,
    c: f64,
    /// distributed inertia of a split-mass quill shaft: (length, GJ, rho Ip)
    field: Option<(f64, f64, f64)>,
}

fn polar(outer: f64, inner: f64) -> f64 {
    std::f64::consts::PI * (outer.powi(4) - inner.powi(4)) / 32.0
}

/// Polar inertia of `body` about the global X axis through its centre of mass.
fn inertia_x(spec: &ModelSpec, body: &BodySpec) -> Result<f64, SpecError> {
    let mp = spec.mass_properties(body)?;
    let r: Matrix3<f64> = body
        .pose
        .isometry()
        .rotation
        .to_rotation_matrix()
        .into_inner();
    let x = Vector3::x();
    Ok(x.dot(&(r * mp.inertia * r.transpose() * x)))
}

/// The torsional chain of `spec` (see the module documentation for the mapping).
pub fn torsional_chain(spec: &ModelSpec) -> Result<SpecChain, SpecChainError> {
    spec.validate()?;
    if let Some(g) = spec.gear_meshes.first() {
        return Err(SpecChainError::Unsupported {
            kind: "gear_mesh",
            name: g.name.clone(),
            why: "a geared system is a branched chain; build it with tmm::Branch (the \
                  scenario mapping handles single shaft lines)"
                .into(),
        });
    }
    if let Some(f) = spec.flexible_bodies.first() {
        return Err(SpecChainError::Unsupported {
            kind: "flexible_body",
            name: f.name.clone(),
            why: "flexible bodies are not mapped to transfer matrices; describe the shaft as \
                  links joined by quill shafts"
                .into(),
        });
    }
    let idx: HashMap<&str, usize> = spec
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (b.name.as_str(), i))
        .collect();
    let nb = spec.bodies.len();
    if nb == 0 {
        return Err(SpecChainError::NotAChain(
            "the scenario has no bodies".into(),
        ));
    }
    let mut groups = Groups((0..nb).collect());
    let mut held_bodies: Vec<usize> = Vec::new();
    // rigid connections
    let mut rigid = |a: &str, b: &str, held: &mut Vec<usize>| match (idx.get(a), idx.get(b)) {
        (Some(&i), Some(&j)) => groups.join(i, j),
        (Some(&i), None) | (None, Some(&i)) => held.push(i),
        (None, None) => {}
    };
    for j in spec.joints.iter().filter(|j| j.kind == JointKind::Fixed) {
        rigid(&j.parent, &j.child, &mut held_bodies);
    }
    for c in &spec.couplings {
        if c.kind == CouplingKindSpec::Flange {
            rigid(&c.parent, &c.child, &mut held_bodies);
        }
    }
    for p in &spec.prescribed_speeds {
        rigid(&p.parent, &p.child, &mut held_bodies);
    }
    // elastic connections
    let mut edges: Vec<Edge> = Vec::new();
    let edge = |name: &str, a: &str, b: &str, k: f64, c: f64| Edge {
        name: name.into(),
        a: a.into(),
        b: b.into(),
        k,
        c,
        field: None,
    };
    for q in &spec.quill_shafts {
        let gj = q.shear_modulus * polar(q.outer_diameter, q.inner_diameter);
        let k = gj / q.length;
        let mut e = edge(&q.name, &q.parent, &q.child, k, q.damping_time * k);
        if q.split_mass {
            e.field = Some((
                q.length,
                gj,
                q.density * polar(q.outer_diameter, q.inner_diameter),
            ));
        }
        edges.push(e);
    }
    for s in &spec.torsional_springs {
        edges.push(edge(&s.name, &s.parent, &s.child, s.stiffness, s.damping));
    }
    for s in &spec.bushings {
        if s.free_spin != Some(AxisSpec::X) {
            let (k, c) = (s.stiffness.entries()[3][3], s.damping.entries()[3][3]);
            if k != 0.0 || c != 0.0 {
                edges.push(edge(&s.name, &s.parent, &s.child, k, c));
            }
        }
    }
    for c in &spec.couplings {
        if let Some((k, d)) = c.kind.torsion_at_rest() {
            if k == 0.0 && d == 0.0 {
                continue; // a pure release transmits no torque
            }
            edges.push(edge(&c.name, &c.parent, &c.child, k, d));
        }
    }
    // stations: the rigid groups
    let roots: Vec<usize> = (0..nb).map(|i| groups.find(i)).collect();
    let mut order: Vec<usize> = roots.clone();
    order.sort();
    order.dedup();
    let station_of = |body: &str| -> Option<usize> {
        idx.get(body)
            .map(|&i| order.binary_search(&roots[i]).expect("root is a group"))
    };
    let ns = order.len();
    let mut inertia = vec![0.0; ns];
    let mut bodies: Vec<Vec<String>> = vec![Vec::new(); ns];
    let mut x_pos = vec![f64::INFINITY; ns];
    for b in &spec.bodies {
        let s = station_of(&b.name).expect("a body");
        inertia[s] += inertia_x(spec, b)?;
        bodies[s].push(b.name.clone());
        x_pos[s] = x_pos[s].min(b.pose.xyz[0]);
    }
    let mut held = vec![false; ns];
    for &i in &held_bodies {
        held[station_of(&spec.bodies[i].name).expect("a body")] = true;
    }
    // springs between stations (parallel ones summed) and to ground
    let mut between: HashMap<(usize, usize), Between> = HashMap::new();
    let mut grounded: Vec<(usize, Spring)> = Vec::new();
    for e in &edges {
        match (station_of(&e.a), station_of(&e.b)) {
            (Some(i), Some(j)) if i == j => {} // inside a rigid group: no deformation
            (Some(i), Some(j)) => {
                let key = (i.min(j), i.max(j));
                let slot = between
                    .entry(key)
                    .or_insert_with(|| (Vec::new(), 0.0, 0.0, None));
                if e.field.is_some() && (slot.3.is_some() || !slot.0.is_empty()) {
                    return Err(SpecChainError::Unsupported {
                        kind: "quill_shaft",
                        name: e.name.clone(),
                        why: "a split-mass quill shaft in parallel with another element".into(),
                    });
                }
                slot.0.push(e.name.clone());
                slot.1 += e.k;
                slot.2 += e.c;
                if e.field.is_some() {
                    slot.3 = e.field;
                }
            }
            (Some(i), None) | (None, Some(i)) => {
                grounded.push((i, Spring::damped(e.k, e.c)));
            }
            (None, None) => {}
        }
    }
    // the stations joined by springs must form one path
    let mut nbrs: Vec<Vec<usize>> = vec![Vec::new(); ns];
    for &(i, j) in between.keys() {
        nbrs[i].push(j);
        nbrs[j].push(i);
    }
    if let Some(s) = (0..ns).find(|&s| nbrs[s].len() > 2) {
        return Err(SpecChainError::NotAChain(format!(
            "station '{}' is joined elastically to {} others (a branched system)",
            bodies[s][0],
            nbrs[s].len()
        )));
    }
    let ends: Vec<usize> = (0..ns).filter(|&s| nbrs[s].len() < 2).collect();
    if ends.is_empty() {
        return Err(SpecChainError::NotAChain(
            "the torsional springs form a closed loop".into(),
        ));
    }
    let start = *ends
        .iter()
        .min_by(|a, b| x_pos[**a].total_cmp(&x_pos[**b]))
        .expect("an end");
    let mut path = vec![start];
    let mut prev = usize::MAX;
    let mut cur = start;
    while let Some(&next) = nbrs[cur].iter().find(|&&n| n != prev) {
        prev = cur;
        cur = next;
        path.push(cur);
    }
    if path.len() != ns {
        let missing: Vec<&str> = (0..ns)
            .filter(|s| !path.contains(s))
            .map(|s| bodies[s][0].as_str())
            .collect();
        return Err(SpecChainError::NotAChain(format!(
            "{} bodies are not joined torsionally to the line starting at '{}' (e.g. '{}')",
            missing.len(),
            bodies[start][0],
            missing[0]
        )));
    }
    let mut chain = Chain::new(Motion::Torsional, Boundary::Free);
    let mut springs = Vec::new();
    for (n, &s) in path.iter().enumerate() {
        chain = chain.point(Point::Inertia(inertia[s]));
        if held[s] {
            chain = chain.point(Point::Support { offset: 0.0 });
        }
        for (_, sp) in grounded.iter().filter(|(g, _)| *g == s) {
            chain = chain.point(Point::Ground(*sp));
        }
        chain = chain.station(&bodies[s][0]);
        if let Some(&t) = path.get(n + 1) {
            let (names, k, c, field) = between[&(s.min(t), s.max(t))].clone();
            chain = match field {
                Some((length, gj, ipl)) => {
                    // stiffness-proportional damping enters the field as a loss factor would
                    // at one frequency only: the distributed field stays undamped
                    chain.field(Field::Shaft {
                        length,
                        gj,
                        inertia_per_length: ipl,
                    })
                }
                None => chain.point(Point::Series(Spring::damped(k, c))),
            };
            springs.push((names, k, c));
        }
    }
    let stations: Vec<String> = path.iter().map(|&s| bodies[s][0].clone()).collect();
    Ok(SpecChain {
        chain: chain.end(Boundary::Free),
        held: path
            .iter()
            .filter(|&&s| held[s])
            .map(|&s| bodies[s][0].clone())
            .collect(),
        inertias: path.iter().map(|&s| inertia[s]).collect(),
        bodies: path.iter().map(|&s| bodies[s].clone()).collect(),
        springs,
        stations,
    })
}

/// Does any element other than flexible body `line`'s interfaces connect `body`?
pub(crate) fn connected_elsewhere(spec: &ModelSpec, body: &str, line: &str) -> bool {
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
pub(crate) enum LineEvent {
    /// a rigid bearing support (lateral)
    Support(String),
    /// a lumped mass: name, mass, polar inertia, diametral inertia
    Lumped(String, f64, f64, f64),
    /// an interface to a body that belongs to the rest of the train: the line alone is
    /// held in torsion there (the convention of `driveline::reference::shaft_line::add_supports`)
    Held(String),
}

/// A flexible body's beam line, read for the 1D analyses: the segments (station from, to,
/// outer, inner, material) and the events at stations, sorted.
pub(crate) struct LineView<'a> {
    pub flex: &'a FlexibleBodySpec,
    pub segments: Vec<&'a SegmentSpec>,
    pub events: Vec<(f64, LineEvent)>,
}

pub(crate) fn line_view<'a>(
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
        if connected_elsewhere(spec, &i.body, &f.name) {
            events.push((i.station, LineEvent::Held(i.name.clone())));
        } else {
            let b = spec
                .bodies
                .iter()
                .find(|b| b.name == i.body)
                .expect("validated reference");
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
    let bad = |e: crate::fe::FeError| SpecChainError::Unsupported {
        kind: "flexible_body",
        name: name.into(),
        why: e.to_string(),
    };
    let mut chain = Chain::new(motion, Boundary::Free);
    let mut stations = Vec::new();
    let mut inertias = Vec::new();
    let mut held = Vec::new();
    let mut ev = v.events.iter().peekable();
    let mut emit = |chain: Chain, e: &LineEvent| -> Chain {
        match e {
            LineEvent::Support(n) => {
                stations.push(n.clone());
                if motion == Motion::Bending {
                    chain.point(Point::Support { offset: 0.0 }).station(n)
                } else {
                    chain.station(n)
                }
            }
            LineEvent::Held(n) => {
                stations.push(n.clone());
                if motion == Motion::Torsional {
                    held.push(n.clone());
                    chain.point(Point::Support { offset: 0.0 }).station(n)
                } else {
                    chain.station(n)
                }
            }
            LineEvent::Lumped(n, m, jp, jd) => {
                stations.push(n.clone());
                if motion == Motion::Torsional {
                    inertias.push(*jp);
                    chain.point(Point::Inertia(*jp)).station(n)
                } else {
                    inertias.push(*jd);
                    chain
                        .point(Point::Mass(*m))
                        .point(Point::Inertia(*jd))
                        .station(n)
                }
            }
        }
    };
    let eps = 1e-9;
    for seg in &v.segments {
        let sec = if seg.inner_diameter > 0.0 {
            crate::fe::Section::hollow_circle(seg.outer_diameter, seg.inner_diameter)
        } else {
            crate::fe::Section::solid_circle(seg.outer_diameter)
        }
        .map_err(bad)?;
        let mat = crate::fe::Material::new(seg.youngs_modulus, seg.shear_modulus, seg.density)
            .map_err(bad)?;
        let mut s = seg.x_start;
        loop {
            while let Some((x, e)) = ev.peek() {
                if *x <= s + eps * (1.0 + s.abs()) {
                    chain = emit(chain, e);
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
        chain = emit(chain, e);
    }
    Ok(SpecChain {
        chain: chain.end(Boundary::Free),
        stations,
        bodies: Vec::new(),
        inertias,
        held,
        springs: Vec::new(),
    })
}

/// Standard gravity (m/s^2) used by [`alignment_line`] when the scenario has none (the
/// alignment is a self-weight calculation).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// The alignment model ([`crate::analyses::alignment::ShaftLine`]) of flexible body
/// `name`'s beam line: its segments at their global X stations (one material), its supports
/// as rigid bearings with zero offsets, its point masses and the bodies attached only to it
/// (a propeller) as weights; interfaces to the rest of the train carry no lateral load (the
/// line-alone convention, as in [`line_chain`]). Gravity is the scenario's magnitude, or
/// [`STANDARD_GRAVITY`] when the scenario has none. For the reference gearbox scenarios
/// this is [`crate::reference::shaft_line::alignment_line`].
pub fn alignment_line(
    spec: &ModelSpec,
    name: &str,
) -> Result<crate::analyses::alignment::ShaftLine, SpecChainError> {
    use crate::analyses::alignment::{Bearing, ShaftLine};
    let v = line_view(spec, name)?;
    let iso = v.flex.origin.isometry();
    let gx = |s: f64| (iso * nalgebra::Point3::new(s, 0.0, 0.0)).x;
    let first = v.segments[0];
    if let Some(s) = v.segments.iter().find(|s| {
        (s.youngs_modulus, s.shear_modulus, s.density)
            != (first.youngs_modulus, first.shear_modulus, first.density)
    }) {
        return Err(SpecChainError::Unsupported {
            kind: "flexible_body",
            name: name.into(),
            why: format!(
                "the alignment line has one material; segment {}..{} m differs from the first",
                s.x_start, s.x_end
            ),
        });
    }
    let material =
        crate::fe::Material::new(first.youngs_modulus, first.shear_modulus, first.density)
            .map_err(|e| SpecChainError::Unsupported {
                kind: "flexible_body",
                name: name.into(),
                why: e.to_string(),
            })?;
    let mut line = ShaftLine::new(gx(first.x_start), material);
    let g = nalgebra::Vector3::from(spec.gravity).norm();
    line.gravity = if g > 0.0 { g } else { STANDARD_GRAVITY };
    for s in &v.segments {
        line.segment(gx(s.x_end), s.outer_diameter, s.inner_diameter);
    }
    for (x, e) in &v.events {
        match e {
            LineEvent::Support(n) => line.bearings.push(Bearing::rigid(n, gx(*x))),
            LineEvent::Lumped(n, m, _, _) => {
                line.weights.push((n.clone(), gx(*x), m * line.gravity))
            }
            LineEvent::Held(_) => {}
        }
    }
    Ok(line)
}

/// A shaft line of rigid links joined by quill shafts (e.g. `scenarios/uuv_shaft.urdf`) as
/// an alignment model, and how its stations map back to the scenario's X.
#[derive(Debug, Clone, PartialEq)]
pub struct QuillLine {
    /// The line, in line coordinates (coupling gaps closed).
    pub line: crate::analyses::alignment::ShaftLine,
    /// Couplings `(line station, gap)` where the line coordinate jumps: a scenario X beyond
    /// a coupling is its line coordinate plus the sum of the gaps before it.
    pub gaps: Vec<(f64, f64)>,
}

impl QuillLine {
    /// Scenario X of a line coordinate (points at a coupling station stay on its driving
    /// side).
    pub fn scenario_x(&self, x: f64) -> f64 {
        x + self
            .gaps
            .iter()
            .filter(|(at, _)| x > *at + 1e-12 * (1.0 + at.abs()))
            .map(|(_, g)| g)
            .sum::<f64>()
    }
}

/// The alignment model of a shaft line made of rigid links joined by quill shafts, in the
/// order of its torsional chain ([`torsional_chain`]):
/// - each quill shaft is a segment of its diameters (one material for the whole line);
/// - a coupling between two stations is a moment release with the coupling's lumped
///   bending spring (seed 000 Fig. 20; rigid in shear, the TMM point of every flexible
///   coupling), of zero length: its axial gap is closed in the line coordinate (as in
///   reference-uuv.md, "the axial gap only places the stern shaft"); a fluid coupling is a
///   separation; a flange joins its bodies rigidly;
/// - ball bearings and bearings from ground to a link are bearings at the link's X (ball
///   bearings rigid, linear bearings with their radial stiffness), zero offsets;
/// - the links' weight beyond the beams' own (each beam's tube weight is distributed along
///   it; a link's mass minus half of each adjacent tube, or all of it for split-mass
///   beams) is lumped at the link: the total weight is the scenario's;
/// - gravity is the scenario's magnitude, or [`STANDARD_GRAVITY`] when it has none.
pub fn quill_alignment_line(spec: &ModelSpec) -> Result<QuillLine, SpecChainError> {
    use crate::analyses::alignment::{Bearing, Coupling, CouplingKind, ShaftLine};
    let c = torsional_chain(spec)?;
    let first_q = spec.quill_shafts.first().ok_or_else(|| {
        SpecChainError::NotAChain("the scenario has no quill shafts to make a line of".into())
    })?;
    let x_of = |body: &str| {
        spec.bodies
            .iter()
            .find(|b| b.name == body)
            .map(|b| b.pose.xyz[0])
            .unwrap_or(0.0)
    };
    let unsupported = |kind: &'static str, name: &str, why: String| SpecChainError::Unsupported {
        kind,
        name: name.into(),
        why,
    };
    let material = crate::fe::Material::new(
        first_q.youngs_modulus,
        first_q.shear_modulus,
        first_q.density,
    )
    .map_err(|e| unsupported("quill_shaft", &first_q.name, e.to_string()))?;
    let station_x: Vec<f64> = c.stations.iter().map(|s| x_of(s)).collect();
    let mut line = ShaftLine::new(station_x[0], material);
    let g = nalgebra::Vector3::from(spec.gravity).norm();
    line.gravity = if g > 0.0 { g } else { STANDARD_GRAVITY };
    let mut gaps = Vec::new();
    let mut shift = 0.0;
    // line coordinate of each station
    let mut lx = vec![station_x[0]; c.stations.len()];
    // tube mass attributed to each station
    let mut tube = vec![0.0; c.stations.len()];
    for (j, (names, _, _)) in c.springs.iter().enumerate() {
        let name = &names[0];
        if names.len() > 1 {
            return Err(unsupported(
                "coupling",
                name,
                format!("elements {names:?} in parallel between two stations"),
            ));
        }
        if let Some(q) = spec.quill_shafts.iter().find(|q| &q.name == name) {
            if (q.youngs_modulus, q.shear_modulus, q.density)
                != (
                    first_q.youngs_modulus,
                    first_q.shear_modulus,
                    first_q.density,
                )
            {
                return Err(unsupported(
                    "quill_shaft",
                    name,
                    "the alignment line has one material; this beam's differs".into(),
                ));
            }
            lx[j + 1] = station_x[j + 1] - shift;
            line.segment(lx[j + 1], q.outer_diameter, q.inner_diameter);
            if !q.split_mass {
                let m = q.density * std::f64::consts::PI / 4.0
                    * (q.outer_diameter.powi(2) - q.inner_diameter.powi(2))
                    * q.length;
                tube[j] += 0.5 * m;
                tube[j + 1] += 0.5 * m;
            }
        } else if let Some(cp) = spec.couplings.iter().find(|k| &k.name == name) {
            let gap = station_x[j + 1] - station_x[j];
            lx[j + 1] = lx[j];
            let kind = match &cp.kind {
                CouplingKindSpec::Fluid { .. } => CouplingKind::Fluid {
                    driving_weight: 0.0,
                    driven_weight: 0.0,
                },
                CouplingKindSpec::Gear { bending, .. }
                | CouplingKindSpec::Disc { bending, .. }
                | CouplingKindSpec::Elastomeric { bending, .. } => CouplingKind::Gear {
                    bending_stiffness: bending.stiffness,
                    mancuso: None,
                },
                CouplingKindSpec::Diaphragm { plate, .. } => CouplingKind::Gear {
                    bending_stiffness: plate
                        .bending_stiffness()
                        .map_err(|e| unsupported("coupling", name, e.to_string()))?,
                    mancuso: None,
                },
                CouplingKindSpec::Flange => unreachable!("a flange joins one station"),
            };
            line.couplings.push(Coupling {
                name: name.clone(),
                x: lx[j],
                kind,
            });
            gaps.push((lx[j], gap));
            shift += gap;
        } else {
            return Err(unsupported(
                "torsional_spring",
                name,
                "a torsional spring has no bending or shear description for alignment".into(),
            ));
        }
    }
    for (s, bodies) in c.bodies.iter().enumerate() {
        let m: f64 = bodies
            .iter()
            .map(|b| {
                let body = spec.bodies.iter().find(|x| &x.name == b).expect("a body");
                spec.mass_properties(body).map(|mp| mp.mass)
            })
            .sum::<Result<f64, _>>()?;
        let extra = m - tube[s];
        if extra != 0.0 {
            line.weights
                .push((c.stations[s].clone(), lx[s], extra * line.gravity));
        }
    }
    let station_of = |body: &str| c.bodies.iter().position(|bs| bs.iter().any(|b| b == body));
    let mut supports: Vec<(f64, Bearing)> = Vec::new();
    for b in &spec.ball_bearings {
        let (g, s) = (&b.parent, &b.child);
        let body = if g == GROUND {
            s
        } else if s == GROUND {
            g
        } else {
            continue;
        };
        if let Some(k) = station_of(body) {
            supports.push((lx[k], Bearing::rigid(&b.name, lx[k])));
        }
    }
    for b in &spec.bearings {
        let body = if b.parent == GROUND {
            &b.child
        } else if b.child == GROUND {
            &b.parent
        } else {
            continue;
        };
        if let Some(k) = station_of(body) {
            let mut br = Bearing::rigid(&b.name, lx[k]);
            br.stiffness = Some(b.radial_stiffness);
            supports.push((lx[k], br));
        }
    }
    supports.sort_by(|a, b| a.0.total_cmp(&b.0));
    line.bearings = supports.into_iter().map(|(_, b)| b).collect();
    Ok(QuillLine { line, gaps })
}
