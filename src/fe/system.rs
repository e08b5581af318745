//! `FeSystem`: assembled sparse matrices with their DOF map. Built from a [`BeamModel`]
//! (`assemble`) or imported from Matrix Market files; everything downstream (static solve,
//! eigen, Craig-Bampton) works on it.
//!
//! [`BeamModel`]: super::model::BeamModel

use super::beam::Mat12;
use super::error::{FeError, FeResult, InputProblem};
use super::model::{DofMask, NodeRef};
use super::section::Section;
use crate::math::sparse::{self, Sparse, SparseError};
use nalgebra::Matrix3;

/// One DOF: node index (into [`FeSystem::nodes`]) and local DOF 0..5
/// (`ux, uy, uz, rx, ry, rz`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct DofId {
    /// Node index.
    pub node: usize,
    /// Local DOF 0..5.
    pub dof: u8,
}

/// A node of an assembled system.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FeNode {
    /// User id (the node index for a `BeamModel`; the id of the file for an import).
    pub id: i64,
    /// Optional name.
    pub name: Option<String>,
    /// Position (m), if known.
    pub position: Option<[f64; 3]>,
}

/// Per-element data kept for the recovery of section forces (local frame).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct BeamRecovery {
    pub element: usize,
    pub node1: usize,
    pub node2: usize,
    pub rotation: Matrix3<f64>,
    pub k_local: Mat12,
    pub m_local: Mat12,
    pub section: Section,
}

/// Sparse triplet accumulator (duplicates are summed).
pub(crate) struct Triplets {
    n: usize,
    t: Vec<faer::sparse::Triplet<usize, usize, f64>>,
}

impl Triplets {
    pub fn new(n: usize) -> Self {
        Self { n, t: Vec::new() }
    }
    pub fn push(&mut self, i: usize, j: usize, v: f64) {
        self.t.push(faer::sparse::Triplet::new(i, j, v));
    }
    pub fn add_block(&mut self, dofs: &[usize; 12], a: &Mat12) {
        for (c, &j) in dofs.iter().enumerate() {
            for (r, &i) in dofs.iter().enumerate() {
                let v = a[(r, c)];
                if v != 0.0 {
                    self.push(i, j, v);
                }
            }
        }
    }
    pub fn build(self) -> FeResult<Sparse> {
        Sparse::try_new_from_triplets(self.n, self.n, &self.t)
            .map_err(|e| SparseError::creation("sparse assembly", e).into())
    }
}

/// Assembled linear structural system `M q'' + (C + Omega G) q' + K q = f` over all DOFs,
/// with its DOF map and constraints.
#[derive(Debug, Clone)]
pub struct FeSystem {
    k: Sparse,
    m: Sparse,
    g: Option<Sparse>,
    nodes: Vec<FeNode>,
    dofs: Vec<DofId>,
    node_dofs: Vec<Vec<usize>>,
    fixed: Vec<bool>,
    gravity: [f64; 3],
    pub(crate) beams: Vec<BeamRecovery>,
}

impl FeSystem {
    /// Builds and validates a system: K and M square, same size, symmetric (relative
    /// 1e-10), G (if any) skew-symmetric; one `DofId` per row, no duplicates.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_parts(
        k: Sparse,
        m: Sparse,
        g: Option<Sparse>,
        nodes: Vec<FeNode>,
        dofs: Vec<DofId>,
        fixed: Vec<bool>,
        gravity: [f64; 3],
        beams: Vec<BeamRecovery>,
    ) -> FeResult<Self> {
        let n = k.nrows();
        for (name, a) in [("K", &k), ("M", &m)] {
            if a.nrows() != n || a.ncols() != n {
                return Err(FeError::BadMatrix {
                    name: name.into(),
                    reason: format!("is {}x{}, expected {n}x{n}", a.nrows(), a.ncols()),
                });
            }
            let asym = sparse::asymmetry(a.as_ref(), 1.0);
            if asym > 1e-10 {
                return Err(FeError::BadMatrix {
                    name: name.into(),
                    reason: format!("not symmetric (relative asymmetry {asym:.3e})"),
                });
            }
        }
        if let Some(g) = &g {
            if g.nrows() != n || g.ncols() != n {
                return Err(FeError::BadMatrix {
                    name: "G".into(),
                    reason: format!("is {}x{}, expected {n}x{n}", g.nrows(), g.ncols()),
                });
            }
            if sparse::asymmetry(g.as_ref(), -1.0) > 1e-10 {
                return Err(FeError::BadMatrix {
                    name: "G".into(),
                    reason: "not skew-symmetric".into(),
                });
            }
        }
        if dofs.len() != n || fixed.len() != n {
            return Err(FeError::BadMatrix {
                name: "DOF map".into(),
                reason: format!("{} DOFs for a {n}x{n} matrix", dofs.len()),
            });
        }
        let mut node_dofs = vec![Vec::new(); nodes.len()];
        for (i, d) in dofs.iter().enumerate() {
            if d.node >= nodes.len() || d.dof > 5 {
                return Err(FeError::BadMatrix {
                    name: "DOF map".into(),
                    reason: format!("row {i}: node {} / dof {} out of range", d.node, d.dof),
                });
            }
            if node_dofs[d.node]
                .iter()
                .any(|&j: &usize| dofs[j].dof == d.dof)
            {
                return Err(FeError::BadMatrix {
                    name: "DOF map".into(),
                    reason: format!("node id {} dof {} appears twice", nodes[d.node].id, d.dof),
                });
            }
            node_dofs[d.node].push(i);
        }
        for list in &mut node_dofs {
            list.sort_by_key(|&j| dofs[j].dof);
        }
        Ok(Self {
            k,
            m,
            g,
            nodes,
            dofs,
            node_dofs,
            fixed,
            gravity,
            beams,
        })
    }

    /// Number of DOFs (rows of K).
    pub fn n_dofs(&self) -> usize {
        self.dofs.len()
    }
    /// Global stiffness K (sparse, both triangles stored).
    pub fn k(&self) -> &Sparse {
        &self.k
    }
    /// Global consistent mass M.
    pub fn m(&self) -> &Sparse {
        &self.m
    }
    /// Gyroscopic matrix per unit spin (multiply by Omega), if the system has one.
    pub fn g(&self) -> Option<&Sparse> {
        self.g.as_ref()
    }
    /// Nodes.
    pub fn nodes(&self) -> &[FeNode] {
        &self.nodes
    }
    /// The DOF map: row i of the matrices is `dofs()[i]`.
    pub fn dofs(&self) -> &[DofId] {
        &self.dofs
    }
    /// Fixed flag per DOF.
    pub fn fixed(&self) -> &[bool] {
        &self.fixed
    }
    /// Gravity acceleration (m/s^2).
    pub fn gravity(&self) -> [f64; 3] {
        self.gravity
    }
    /// True if the system carries beam elements (section-force recovery is available).
    pub fn has_beams(&self) -> bool {
        !self.beams.is_empty()
    }

    /// Index of a node by index or name.
    pub fn node_index(&self, node: &NodeRef) -> FeResult<usize> {
        match node {
            NodeRef::Index(i) if *i < self.nodes.len() => Ok(*i),
            NodeRef::Name(s) => self
                .nodes
                .iter()
                .position(|n| n.name.as_deref() == Some(s.as_str()))
                .ok_or_else(|| FeError::UnknownNode(node.to_string())),
            _ => Err(FeError::UnknownNode(node.to_string())),
        }
    }

    /// Index of the node with a given user id (as in an imported DOF map).
    pub fn node_by_id(&self, id: i64) -> FeResult<usize> {
        self.nodes
            .iter()
            .position(|n| n.id == id)
            .ok_or_else(|| FeError::UnknownNode(format!("id {id}")))
    }

    /// Global DOF indices of a node, ordered by local DOF (6 for a beam node).
    pub fn node_dofs(&self, node: usize) -> &[usize] {
        self.node_dofs.get(node).map_or(&[], |v| v.as_slice())
    }

    /// Global DOF index of (node, local dof), if the node has that DOF.
    pub fn dof_index(&self, node: usize, local: usize) -> Option<usize> {
        self.node_dofs(node)
            .iter()
            .copied()
            .find(|&j| self.dofs[j].dof as usize == local)
    }

    /// Fixes the selected DOFs of a node (cumulative). DOFs the node lacks are ignored.
    pub fn fix(&mut self, node: impl Into<NodeRef>, mask: DofMask) -> FeResult<()> {
        let i = self.node_index(&node.into())?;
        for j in self.node_dofs[i].clone() {
            if mask.0[self.dofs[j].dof as usize] {
                self.fixed[j] = true;
            }
        }
        Ok(())
    }

    /// Sets the gravity acceleration (m/s^2) used by [`Self::gravity_load`].
    pub fn set_gravity(&mut self, g: [f64; 3]) -> FeResult<()> {
        if g.iter().any(|v| !v.is_finite()) {
            return Err(FeError::InvalidInput(InputProblem::NotFinite {
                what: "gravity",
            }));
        }
        self.gravity = g;
        Ok(())
    }

    /// Removes every constraint.
    pub fn clear_constraints(&mut self) {
        self.fixed.iter_mut().for_each(|f| *f = false);
    }

    /// Indices of the free (not fixed) DOFs, ascending.
    pub fn free_dofs(&self) -> Vec<usize> {
        (0..self.n_dofs()).filter(|&i| !self.fixed[i]).collect()
    }

    /// Rigid translation field of unit acceleration `a`: translational DOFs get a, rotations 0.
    pub fn translation_field(&self, a: [f64; 3]) -> Vec<f64> {
        self.dofs
            .iter()
            .map(|d| if d.dof < 3 { a[d.dof as usize] } else { 0.0 })
            .collect()
    }

    /// Consistent gravity load f = M r_g (r_g: every translation equal to the gravity
    /// vector, rotations zero). For beam elements this is the consistent load of the
    /// distributed weight (forces and end moments), point masses included; its resultant
    /// is the total weight.
    pub fn gravity_load(&self) -> Vec<f64> {
        self.load_of_acceleration(self.gravity)
    }

    /// Load M r_a of a uniform translational acceleration field `a` (m/s^2).
    pub fn load_of_acceleration(&self, a: [f64; 3]) -> Vec<f64> {
        sparse::spmv(self.m.as_ref(), &self.translation_field(a))
    }

    /// Node positions (m), `None` for imported nodes without coordinates.
    pub fn positions(&self) -> Vec<Option<[f64; 3]>> {
        self.nodes.iter().map(|n| n.position).collect()
    }
}
