//! The torsional chain of a scenario's rigid-body shaft line ([`torsional_chain`]): the
//! stations (rigid groups of bodies), the elastic connections between them and to ground,
//! and the one open path they must form.

use super::{SpecChain, SpecChainError};
use crate::analyses::tmm::{Boundary, Chain, Field, Motion, Point, Spring};
use crate::spec::*;
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;

/// Elements between two stations: names, summed stiffness and damping, and the field of a
/// split-mass quill shaft `(length, GJ, rho Ip)`.
type Between = (Vec<String>, f64, f64, Option<(f64, f64, f64)>);

/// The elements between each pair of stations `(lower, higher)`.
type SpringsBetween = HashMap<(usize, usize), Between>;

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
    reject_unmapped(spec)?;
    if spec.bodies.is_empty() {
        return Err(SpecChainError::NotAChain(
            "the scenario has no bodies".into(),
        ));
    }
    let stations = Stations::of(spec)?;
    let edges = elastic_edges(spec);
    let (between, grounded) = stations.connect(&edges)?;
    let path = stations.path(&between)?;
    Ok(stations.chain(&path, &between, &grounded))
}

/// Gear meshes and flexible bodies are not mapped.
fn reject_unmapped(spec: &ModelSpec) -> Result<(), SpecChainError> {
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
    Ok(())
}

/// The elastic connections of `spec` that carry torsion.
fn elastic_edges(spec: &ModelSpec) -> Vec<Edge> {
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
    edges
}

/// The stations of a spec: its bodies grouped where they are joined rigidly, with their
/// inertias, names, positions and whether their angle is held.
struct Stations<'a> {
    /// body index by name
    idx: HashMap<&'a str, usize>,
    /// group root of each body
    roots: Vec<usize>,
    /// the distinct roots, ascending: station `s` is the group `order[s]`
    order: Vec<usize>,
    /// polar inertia of each station
    inertia: Vec<f64>,
    /// bodies of each station
    bodies: Vec<Vec<String>>,
    /// smallest X of the bodies of each station
    x_pos: Vec<f64>,
    /// whether the station's angle is held (prescribed speed or fixed to ground)
    held: Vec<bool>,
}

impl<'a> Stations<'a> {
    fn of(spec: &'a ModelSpec) -> Result<Self, SpecError> {
        let idx: HashMap<&str, usize> = spec
            .bodies
            .iter()
            .enumerate()
            .map(|(i, b)| (b.name.as_str(), i))
            .collect();
        let nb = spec.bodies.len();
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
        // stations: the rigid groups
        let roots: Vec<usize> = (0..nb).map(|i| groups.find(i)).collect();
        let mut order: Vec<usize> = roots.clone();
        order.sort();
        order.dedup();
        let ns = order.len();
        let mut st = Self {
            idx,
            roots,
            order,
            inertia: vec![0.0; ns],
            bodies: vec![Vec::new(); ns],
            x_pos: vec![f64::INFINITY; ns],
            held: vec![false; ns],
        };
        for b in &spec.bodies {
            let s = st.station_of(&b.name).expect("a body");
            st.inertia[s] += inertia_x(spec, b)?;
            st.bodies[s].push(b.name.clone());
            st.x_pos[s] = st.x_pos[s].min(b.pose.xyz[0]);
        }
        for &i in &held_bodies {
            let s = st.station_of(&spec.bodies[i].name).expect("a body");
            st.held[s] = true;
        }
        Ok(st)
    }

    fn len(&self) -> usize {
        self.order.len()
    }

    /// The station of a body, `None` for ground.
    fn station_of(&self, body: &str) -> Option<usize> {
        self.idx.get(body).map(|&i| {
            self.order
                .binary_search(&self.roots[i])
                .expect("root is a group")
        })
    }

    /// The springs between stations (parallel ones summed) and to ground.
    fn connect(
        &self,
        edges: &[Edge],
    ) -> Result<(SpringsBetween, Vec<(usize, Spring)>), SpecChainError> {
        let mut between: SpringsBetween = HashMap::new();
        let mut grounded: Vec<(usize, Spring)> = Vec::new();
        for e in edges {
            match (self.station_of(&e.a), self.station_of(&e.b)) {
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
        Ok((between, grounded))
    }

    /// The stations in chain order: the stations joined by springs must form one path,
    /// which starts at its end of smallest X.
    fn path(&self, between: &SpringsBetween) -> Result<Vec<usize>, SpecChainError> {
        let ns = self.len();
        let bodies = &self.bodies;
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
            .min_by(|a, b| self.x_pos[**a].total_cmp(&self.x_pos[**b]))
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
        Ok(path)
    }

    /// The chain along `path`: each station's inertia, support and grounded springs, then
    /// the in-line spring (or split-mass shaft field) to the next.
    fn chain(
        &self,
        path: &[usize],
        between: &SpringsBetween,
        grounded: &[(usize, Spring)],
    ) -> SpecChain {
        let bodies = &self.bodies;
        let mut chain = Chain::new(Motion::Torsional, Boundary::Free);
        let mut springs = Vec::new();
        for (n, &s) in path.iter().enumerate() {
            chain = chain.point(Point::Inertia(self.inertia[s]));
            if self.held[s] {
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
                        // stiffness-proportional damping enters the field as a loss factor
                        // would at one frequency only: the distributed field stays undamped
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
        SpecChain {
            chain: chain.end(Boundary::Free),
            held: path
                .iter()
                .filter(|&&s| self.held[s])
                .map(|&s| bodies[s][0].clone())
                .collect(),
            inertias: path.iter().map(|&s| self.inertia[s]).collect(),
            masses: Vec::new(),
            axis: None,
            bodies: path.iter().map(|&s| bodies[s].clone()).collect(),
            springs,
            stations,
        }
    }
}
