//! The model side of the Model/State split: a [`ModelBuilder`] collects bodies, markers,
//! elements, constraints and loads by name; [`ModelBuilder::compile`] validates everything
//! and produces an immutable [`Model`] with resolved indices, DOF offsets and the fixed
//! sparsity pattern of the system.

pub mod body;
pub mod builder;
mod compile;
pub mod connector;
pub mod element;
pub mod error;
pub mod ids;
pub mod nodes;
pub mod observer;
pub mod params;
pub mod retract;
pub mod state;

pub use builder::{Marker, ModelBuilder, RigidBody};
pub use element::{
    Coefficients, Connectivity, Element, ElementContext, ElementError, ElementOutput, MarkerState,
    Output, RigidNodeState, Role,
};
pub use ids::{ElementId, MarkerId, NodeId};
pub use observer::Observer;
pub use params::{ParamError, ParamId, ParamInfo, Params, Rule, check_params};
pub use state::{RigidPose, State, StateError};

use crate::math::sparse::SparsePattern;
use nalgebra::{Isometry3, Matrix3, Vector3};
use nodes::{Node, RIGID_DOF_NAMES};
use std::sync::Arc;

/// A frame on a node (or on ground when `node` is `None`).
#[derive(Clone, Debug)]
pub struct MarkerInfo {
    /// Name.
    pub name: String,
    /// Node it is on (`None` = ground).
    pub node: Option<NodeId>,
    /// Pose in the node's frame (centre of mass, body axes); global pose on ground.
    pub local: Isometry3<f64>,
}

/// Mass properties of a rigid body, for reports and mass totals.
#[derive(Clone, Debug)]
pub struct BodyInfo {
    /// Name.
    pub name: String,
    /// Its node.
    pub node: NodeId,
    /// Mass (kg).
    pub mass: f64,
    /// Inertia about the centre of mass, body axes (kg m^2).
    pub inertia: Matrix3<f64>,
}

/// A contiguous range of a node's DOFs used by an element.
#[derive(Clone, Debug, PartialEq)]
pub struct DofGroup {
    /// The node.
    pub node: NodeId,
    /// First DOF within the node.
    pub first: usize,
    /// Number of DOFs.
    pub count: usize,
    /// Offset in the element's local DOF vector.
    pub local: usize,
}

/// How one element maps onto the global system (resolved at compile time).
#[derive(Clone, Debug)]
pub struct ElementLayout {
    /// Resolved markers, in the element's order.
    pub markers: Vec<MarkerId>,
    /// Local DOF group of each marker's node (`None` on ground).
    pub marker_group: Vec<Option<usize>>,
    /// DOF groups.
    pub groups: Vec<DofGroup>,
    /// Local DOF count.
    pub n_dof: usize,
    /// Multiplier count.
    pub n_mult: usize,
    /// First multiplier in the state's `lambda`.
    pub mult_offset: usize,
    /// First memory slot.
    pub mem_offset: usize,
    /// Memory length.
    pub mem_len: usize,
    /// Global unknown of each local unknown (DOFs, then multipliers at `n_dof + offset`).
    pub global: Vec<usize>,
    /// Position in the sparse value array of each local Jacobian entry (column-major).
    pub jacobian_map: Vec<usize>,
}

impl ElementLayout {
    /// Local size (DOFs plus multipliers).
    pub fn n_local(&self) -> usize {
        self.n_dof + self.n_mult
    }
}

/// An immutable, compiled model. Solvers are functions of `(&Model, &mut State)`.
#[derive(Debug)]
pub struct Model {
    pub(crate) tag: u64,
    pub(crate) nodes: Vec<Node>,
    pub(crate) bodies: Vec<BodyInfo>,
    pub(crate) markers: Vec<MarkerInfo>,
    pub(crate) elements: Vec<Arc<dyn Element>>,
    pub(crate) layouts: Vec<ElementLayout>,
    pub(crate) gravity: Vector3<f64>,
    pub(crate) n_dof: usize,
    pub(crate) n_mult: usize,
    pub(crate) n_mem: usize,
    pub(crate) pattern: SparsePattern,
    pub(crate) max_local: usize,
}

impl Model {
    /// Nodes.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }
    /// Rigid bodies.
    pub fn bodies(&self) -> &[BodyInfo] {
        &self.bodies
    }
    /// Markers.
    pub fn markers(&self) -> &[MarkerInfo] {
        &self.markers
    }
    /// Elements as compiled (bodies' inertia elements included): their structure, and the
    /// default values of their parameters. Solvers evaluate the instances of a
    /// [`Params`] instead.
    pub fn elements(&self) -> &[Arc<dyn Element>] {
        &self.elements
    }
    /// Layout of element `id`.
    pub fn layout(&self, id: ElementId) -> &ElementLayout {
        &self.layouts[id.0]
    }
    /// Gravity (m/s^2).
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }
    /// Number of velocity DOFs.
    pub fn n_dof(&self) -> usize {
        self.n_dof
    }
    /// Number of Lagrange multipliers.
    pub fn n_multipliers(&self) -> usize {
        self.n_mult
    }
    /// Number of unknowns of the iteration matrix.
    pub fn n_unknowns(&self) -> usize {
        self.n_dof + self.n_mult
    }
    /// Total element memory length.
    pub fn memory_len(&self) -> usize {
        self.n_mem
    }
    /// Sparsity pattern of the iteration matrix.
    pub fn pattern(&self) -> &SparsePattern {
        &self.pattern
    }
    /// Largest local size of any element.
    pub fn max_local(&self) -> usize {
        self.max_local
    }
    /// Total mass of the rigid bodies (kg).
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// Find a body by name.
    pub fn body(&self, name: &str) -> Option<&BodyInfo> {
        self.bodies.iter().find(|b| b.name == name)
    }
    /// Find a node by name.
    pub fn node_id(&self, name: &str) -> Option<NodeId> {
        self.nodes.iter().position(|n| n.name == name).map(NodeId)
    }
    /// Find a marker by name.
    pub fn marker_id(&self, name: &str) -> Option<MarkerId> {
        self.markers
            .iter()
            .position(|m| m.name == name)
            .map(MarkerId)
    }
    /// Find an element by name.
    pub fn element_id(&self, name: &str) -> Option<ElementId> {
        self.elements
            .iter()
            .position(|e| e.name() == name)
            .map(ElementId)
    }

    /// Context for evaluating element `id` at `state`.
    pub fn context<'a>(&'a self, id: ElementId, state: &'a State) -> ElementContext<'a> {
        ElementContext::new(self, &self.layouts[id.0], state)
    }

    /// Named outputs of element `id` at `state`, with the parameters `params`.
    pub fn element_outputs(&self, params: &Params, id: ElementId, state: &State) -> Vec<Output> {
        params.element(id).outputs(&self.context(id, state))
    }

    /// One named output of an element (`None` if either is unknown).
    pub fn element_output(
        &self,
        params: &Params,
        element: &str,
        quantity: &str,
        state: &State,
    ) -> Option<f64> {
        let id = self.element_id(element)?;
        self.element_outputs(params, id, state)
            .into_iter()
            .find(|o| o.name == quantity)
            .map(|o| o.value)
    }

    /// A readable description of global unknown `i`, e.g. `"body HSP_R dof ry"` or
    /// `"revolute_joint J1 equation 3"`.
    pub fn describe_unknown(&self, i: usize) -> String {
        if i < self.n_dof {
            for n in &self.nodes {
                if i >= n.dof_offset && i < n.dof_offset + n.n_dof {
                    let k = i - n.dof_offset;
                    return if n.is_rigid() {
                        format!("body {} dof {}", n.name, RIGID_DOF_NAMES[k])
                    } else {
                        format!("node {} coordinate {k}", n.name)
                    };
                }
            }
        } else {
            let m = i - self.n_dof;
            for (e, l) in self.elements.iter().zip(&self.layouts) {
                if l.n_mult > 0 && m >= l.mult_offset && m < l.mult_offset + l.n_mult {
                    return format!("{} {} equation {}", e.kind(), e.name(), m - l.mult_offset);
                }
            }
        }
        format!("unknown {i}")
    }

    /// Initialise element memory of `state` at its configuration. Memory is geometric (free
    /// configurations, unwrapped angles): the compiled elements initialise it, whatever the
    /// parameters.
    pub fn init_memory(&self, state: &mut State) {
        self.update_memory(&self.elements, state, true);
    }

    /// Commit element memory after an accepted step, with the parameters `params`.
    pub fn commit_memory(&self, params: &Params, state: &mut State) {
        self.update_memory(params.elements(), state, false);
    }

    fn update_memory(&self, elements: &[Arc<dyn Element>], state: &mut State, init: bool) {
        for (i, e) in elements.iter().enumerate() {
            let l = &self.layouts[i];
            if l.mem_len == 0 {
                continue;
            }
            // Copy out, update against the (immutable) state, copy back; no allocation for
            // the small memories elements use.
            let range = l.mem_offset..l.mem_offset + l.mem_len;
            let mut small = [0.0; 16];
            let mut large = Vec::new();
            let mem: &mut [f64] = if l.mem_len <= small.len() {
                &mut small[..l.mem_len]
            } else {
                large.resize(l.mem_len, 0.0);
                &mut large
            };
            mem.copy_from_slice(&state.memory[range.clone()]);
            {
                let ctx = ElementContext::new(self, l, state);
                if init {
                    e.init_memory(&ctx, mem);
                } else {
                    e.commit(&ctx, mem);
                }
            }
            state.memory[range].copy_from_slice(mem);
        }
    }
}
