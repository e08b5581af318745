//! Compilation: validate the builder's contents and freeze them into a [`Model`].

use super::builder::{LinearNodeSpec, Marker, MarkerPose, ModelBuilder, RigidBody};
use super::{BodyInfo, DofGroup, ElementLayout, MarkerInfo, Model};
use crate::error::CompileError;
use crate::math::sparse::SparsePattern;
use crate::model::body::{self, BODY_PARAMS, BodyElement};
use crate::model::ids::{MarkerId, NodeId};
use crate::model::nodes::{Node, NodeInit, NodeKind};
use crate::model::{Coefficients, Element, ElementContext, ElementOutput, State};
use nalgebra::{Isometry3, Matrix3, Translation3};
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

/// Largest allowed constraint residual in the initial configuration (m or rad).
const ASSEMBLY_TOLERANCE: f64 = 1e-6;

fn check_finite(item: &str, field: &str, values: &[f64]) -> Result<(), CompileError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(CompileError::NotFinite {
            item: item.to_string(),
            field: field.to_string(),
        })
    }
}

/// The inertia tensor checks of a body ([`body::check_inertia`]).
fn check_inertia(body: &str, j: &Matrix3<f64>) -> Result<(), CompileError> {
    body::check_inertia(j).map_err(|e| CompileError::InvalidInertia {
        body: body.to_string(),
        reason: e.to_string(),
    })
}

impl ModelBuilder {
    /// Validate everything and compile into an immutable [`Model`].
    pub fn compile(self) -> Result<Model, CompileError> {
        let ModelBuilder {
            bodies,
            linear_nodes,
            markers: marker_specs,
            elements: user_elements,
            gravity,
        } = self;
        check_finite("model", "gravity", gravity.as_slice())?;
        let nodes = compile_nodes(&bodies, &linear_nodes)?;
        let markers = compile_markers(&bodies, &marker_specs, &nodes.names)?;
        let elements = compile_elements(&bodies, user_elements)?;
        let mut layouts = Vec::with_capacity(elements.len());
        let (mut n_mult, mut n_mem) = (0, 0);
        for e in &elements {
            let l = element_layout(e.as_ref(), &markers, &nodes, n_mult, n_mem)?;
            n_mult += l.n_mult;
            n_mem += l.mem_len;
            layouts.push(l);
        }
        if nodes.n_dof == 0 {
            return Err(CompileError::Empty);
        }
        let (pattern, max_local) = sparsity(&mut layouts, nodes.n_dof + n_mult);
        let model = Model {
            tag: super::params::next_tag(),
            nodes: nodes.nodes,
            bodies: nodes.bodies,
            markers: markers.markers,
            elements,
            layouts,
            gravity,
            n_dof: nodes.n_dof,
            n_mult,
            n_mem,
            pattern,
            max_local,
        };
        check_assembly(&model)?;
        Ok(model)
    }
}

/// The nodes of a model (its rigid bodies, then its linear nodes) by name, the bodies' mass
/// properties and the number of DOFs.
struct Nodes {
    names: HashMap<String, NodeId>,
    nodes: Vec<Node>,
    bodies: Vec<BodyInfo>,
    n_dof: usize,
}

/// The markers of a model (ground, the bodies' centres of mass, then the user's) by name.
struct Markers {
    names: HashMap<String, MarkerId>,
    markers: Vec<MarkerInfo>,
}

/// Check the bodies and linear nodes and number their DOFs.
fn compile_nodes(
    bodies: &[RigidBody],
    linear_nodes: &[LinearNodeSpec],
) -> Result<Nodes, CompileError> {
    let mut node_names: HashMap<String, NodeId> = HashMap::new();
    let mut nodes: Vec<Node> = Vec::new();
    let mut infos: Vec<BodyInfo> = Vec::new();
    let mut n_dof = 0;
    for (ri, b) in bodies.iter().enumerate() {
        if b.name == "ground" || node_names.contains_key(&b.name) {
            return Err(CompileError::DuplicateName {
                kind: "body",
                name: b.name.clone(),
            });
        }
        if !BODY_PARAMS[0].rule.accepts(b.mass) {
            return Err(CompileError::NonPositiveMass {
                body: b.name.clone(),
                mass: b.mass,
            });
        }
        check_finite(&b.name, "inertia", b.inertia.as_slice())?;
        check_finite(&b.name, "position", b.position.as_slice())?;
        check_finite(&b.name, "velocity", b.velocity.as_slice())?;
        check_finite(&b.name, "angular velocity", b.angular_velocity.as_slice())?;
        check_finite(&b.name, "orientation", b.orientation.coords.as_slice())?;
        check_inertia(&b.name, &b.inertia)?;
        let id = NodeId(nodes.len());
        node_names.insert(b.name.clone(), id);
        nodes.push(Node {
            name: b.name.clone(),
            kind: NodeKind::Rigid,
            dof_offset: n_dof,
            n_dof: 6,
            config_offset: ri,
            init: NodeInit::Rigid {
                position: b.position,
                orientation: b.orientation,
                velocity: b.velocity,
                angular_velocity: b.angular_velocity,
            },
        });
        n_dof += 6;
        infos.push(BodyInfo {
            name: b.name.clone(),
            node: id,
            mass: b.mass,
            inertia: b.inertia,
        });
    }
    let mut lin_offset = 0;
    for ln in linear_nodes {
        if ln.name == "ground" || node_names.contains_key(&ln.name) {
            return Err(CompileError::DuplicateName {
                kind: "node",
                name: ln.name.clone(),
            });
        }
        if ln.q.len() != ln.v.len() {
            return Err(CompileError::BadNodeReference {
                element: ln.name.clone(),
                node: ln.name.clone(),
                reason: format!("{} coordinates but {} velocities", ln.q.len(), ln.v.len()),
            });
        }
        check_finite(&ln.name, "initial coordinates", &ln.q)?;
        check_finite(&ln.name, "initial velocities", &ln.v)?;
        let n = ln.q.len();
        node_names.insert(ln.name.clone(), NodeId(nodes.len()));
        nodes.push(Node {
            name: ln.name.clone(),
            kind: NodeKind::Linear { n },
            dof_offset: n_dof,
            n_dof: n,
            config_offset: lin_offset,
            init: NodeInit::Linear {
                q: ln.q.clone(),
                v: ln.v.clone(),
            },
        });
        n_dof += n;
        lin_offset += n;
    }
    Ok(Nodes {
        names: node_names,
        nodes,
        bodies: infos,
        n_dof,
    })
}

/// Check the markers and place them on their nodes.
fn compile_markers(
    bodies: &[RigidBody],
    marker_specs: &[Marker],
    node_names: &HashMap<String, NodeId>,
) -> Result<Markers, CompileError> {
    let mut markers = vec![MarkerInfo {
        name: "ground".into(),
        node: None,
        local: Isometry3::identity(),
    }];
    for b in bodies {
        markers.push(MarkerInfo {
            name: b.name.clone(),
            node: node_names.get(&b.name).copied(),
            local: Isometry3::identity(),
        });
    }
    let mut marker_names: HashMap<String, MarkerId> = markers
        .iter()
        .enumerate()
        .map(|(i, m)| (m.name.clone(), MarkerId(i)))
        .collect();
    for m in marker_specs {
        if marker_names.contains_key(&m.name) {
            return Err(CompileError::DuplicateName {
                kind: "marker",
                name: m.name.clone(),
            });
        }
        let iso = match &m.pose {
            MarkerPose::Global(i) | MarkerPose::Local(i) => i,
        };
        check_finite(&m.name, "pose", iso.translation.vector.as_slice())?;
        check_finite(&m.name, "orientation", iso.rotation.coords.as_slice())?;
        let (node, local) = if m.body == "ground" {
            (None, *iso)
        } else {
            let Some(bi) = bodies.iter().position(|b| b.name == m.body) else {
                return Err(CompileError::UnknownBody {
                    marker: m.name.clone(),
                    body: m.body.clone(),
                });
            };
            let b = &bodies[bi];
            let body_pose = Isometry3::from_parts(Translation3::from(b.position), b.orientation);
            let local = match &m.pose {
                MarkerPose::Global(g) => body_pose.inverse() * g,
                MarkerPose::Local(l) => *l,
            };
            (node_names.get(&m.body).copied(), local)
        };
        marker_names.insert(m.name.clone(), MarkerId(markers.len()));
        markers.push(MarkerInfo {
            name: m.name.clone(),
            node,
            local,
        });
    }
    Ok(Markers {
        names: marker_names,
        markers,
    })
}

/// The bodies' inertia elements, then the user's elements, each validated.
fn compile_elements(
    bodies: &[RigidBody],
    user_elements: Vec<Box<dyn Element>>,
) -> Result<Vec<Arc<dyn Element>>, CompileError> {
    let mut elements: Vec<Arc<dyn Element>> = Vec::new();
    for b in bodies {
        elements.push(Arc::new(BodyElement::new(
            &b.name, &b.name, b.mass, b.inertia,
        )));
    }
    let mut element_names: HashSet<String> = bodies.iter().map(|b| b.name.clone()).collect();
    for e in user_elements {
        if !element_names.insert(e.name().to_string()) {
            return Err(CompileError::DuplicateName {
                kind: "element",
                name: e.name().to_string(),
            });
        }
        e.validate()
            .map_err(|reason| CompileError::InvalidElement {
                element: e.name().to_string(),
                kind: e.kind(),
                reason,
            })?;
        elements.push(Arc::from(e));
    }
    Ok(elements)
}

/// The layout of element `e`: its markers and DOF groups resolved, its local DOFs, its
/// multipliers after `n_mult` others and its memory after `n_mem`.
fn element_layout(
    e: &dyn Element,
    markers: &Markers,
    nodes: &Nodes,
    n_mult: usize,
    n_mem: usize,
) -> Result<ElementLayout, CompileError> {
    let conn = e.connectivity();
    let mut groups: Vec<DofGroup> = Vec::new();
    let mut mids = Vec::new();
    let mut mgroups = Vec::new();
    let mut local = 0;
    for name in &conn.markers {
        let Some(&mid) = markers.names.get(name) else {
            return Err(CompileError::UnknownMarker {
                element: e.name().to_string(),
                marker: name.clone(),
            });
        };
        mids.push(mid);
        let g = markers.markers[mid.0].node.map(|node| {
            if let Some(g) = groups
                .iter()
                .position(|g| g.node == node && g.first == 0 && g.count == 6)
            {
                g
            } else {
                groups.push(DofGroup {
                    node,
                    first: 0,
                    count: 6,
                    local,
                });
                local += 6;
                groups.len() - 1
            }
        });
        mgroups.push(g);
    }
    for (node_name, first, count) in &conn.linear {
        let Some(&node) = nodes.names.get(node_name) else {
            return Err(CompileError::BadNodeReference {
                element: e.name().to_string(),
                node: node_name.clone(),
                reason: "no such node".into(),
            });
        };
        let n = &nodes.nodes[node.0];
        if n.is_rigid() || first + count > n.n_dof || *count == 0 {
            return Err(CompileError::BadNodeReference {
                element: e.name().to_string(),
                node: node_name.clone(),
                reason: format!(
                    "coordinates {first}..{} are not a range of this linear node's {} coordinates",
                    first + count,
                    if n.is_rigid() { 0 } else { n.n_dof }
                ),
            });
        }
        groups.push(DofGroup {
            node,
            first: *first,
            count: *count,
            local,
        });
        local += count;
    }
    let n_m = e.n_multipliers();
    let mut global = Vec::with_capacity(local + n_m);
    for g in &groups {
        let o = nodes.nodes[g.node.0].dof_offset + g.first;
        global.extend(o..o + g.count);
    }
    global.extend((0..n_m).map(|m| nodes.n_dof + n_mult + m));
    Ok(ElementLayout {
        markers: mids,
        marker_group: mgroups,
        groups,
        n_dof: local,
        n_mult: n_m,
        mult_offset: n_mult,
        mem_offset: n_mem,
        mem_len: e.memory_len(),
        global,
        jacobian_map: Vec::new(),
    })
}

/// The sparsity pattern of `n` unknowns (every element's dense local block, plus the
/// diagonal), with each layout's map from its local Jacobian into it, and the largest local
/// size.
fn sparsity(layouts: &mut [ElementLayout], n: usize) -> (SparsePattern, usize) {
    let mut entries: Vec<(usize, usize)> = (0..n).map(|i| (i, i)).collect();
    for l in layouts.iter() {
        for &c in &l.global {
            for &r in &l.global {
                entries.push((r, c));
            }
        }
    }
    let pattern = SparsePattern::from_entries(n, &entries);
    let mut max_local = 0;
    for l in layouts.iter_mut() {
        let nl = l.global.len();
        max_local = max_local.max(nl);
        l.jacobian_map = Vec::with_capacity(nl * nl);
        for c in 0..nl {
            for r in 0..nl {
                // every local entry is in the pattern by construction
                let k = pattern
                    .index(l.global[r], l.global[c])
                    .unwrap_or(usize::MAX);
                l.jacobian_map.push(k);
            }
        }
    }
    (pattern, max_local)
}

/// Every constraint must hold in the initial configuration (within [`ASSEMBLY_TOLERANCE`]).
fn check_assembly(model: &Model) -> Result<(), CompileError> {
    let state = State::initial(model);
    let mut force = vec![0.0; model.max_local()];
    let mut phi = vec![0.0; model.max_local()];
    for (i, e) in model.elements.iter().enumerate() {
        let l = &model.layouts[i];
        let ctx = ElementContext::new(model, l, &state);
        e.check_initial(&ctx)
            .map_err(|reason| CompileError::InvalidElement {
                element: e.name().to_string(),
                kind: e.kind(),
                reason,
            })?;
        if l.n_mult == 0 {
            continue;
        }
        let mut out = ElementOutput {
            force: &mut force[..l.n_dof],
            phi: &mut phi[..l.n_mult],
            jacobian: None,
            coeffs: Coefficients::STATIC,
            n: l.n_local(),
        };
        e.evaluate(&ctx, &mut out);
        let (k, r) =
            out.phi
                .iter()
                .enumerate()
                .map(|(k, v)| (k, v.abs()))
                .fold(
                    (0, 0.0),
                    |a, b| if b.1 > a.1 || b.1.is_nan() { b } else { a },
                );
        if !(r <= ASSEMBLY_TOLERANCE) {
            return Err(CompileError::NotAssembled {
                element: e.name().to_string(),
                kind: e.kind(),
                residual: r,
                equation: k,
            });
        }
    }
    Ok(())
}
