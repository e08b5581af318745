//! `BeamModel`: nodes, beam elements, point masses, nodal springs, constraints, gravity.
//! It is plain data; [`BeamModel::assemble`] validates it and builds the sparse global
//! matrices ([`FeSystem`]).

use super::beam::{self, ShearModel};
use super::error::{ElementProblem, FeError, FeResult, InputProblem};
use super::material::Material;
use super::section::Section;
use super::system::{BeamRecovery, DofId, FeNode, FeSystem, Triplets};
use nalgebra::{Matrix3, Matrix6, Vector3};

/// Number of DOFs per beam node: `[ux, uy, uz, rx, ry, rz]`, global frame.
pub const DOF_PER_NODE: usize = 6;

/// A node given by index or by name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NodeRef {
    /// Node index (position in [`BeamModel::nodes`], or in [`FeSystem::nodes`]).
    Index(usize),
    /// Node name.
    Name(String),
}

impl From<usize> for NodeRef {
    fn from(i: usize) -> Self {
        NodeRef::Index(i)
    }
}
impl From<&str> for NodeRef {
    fn from(s: &str) -> Self {
        NodeRef::Name(s.to_owned())
    }
}
impl From<String> for NodeRef {
    fn from(s: String) -> Self {
        NodeRef::Name(s)
    }
}
impl std::fmt::Display for NodeRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NodeRef::Index(i) => write!(f, "#{i}"),
            NodeRef::Name(s) => write!(f, "'{s}'"),
        }
    }
}

/// Which of the 6 DOFs of a node (`[ux, uy, uz, rx, ry, rz]`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct DofMask(pub [bool; 6]);

impl DofMask {
    /// All six DOFs ("clamped").
    pub const ALL: DofMask = DofMask([true; 6]);
    /// The three translations.
    pub const TRANSLATIONS: DofMask = DofMask([true, true, true, false, false, false]);
    /// Lateral translations uy, uz ("supported" for a shaft along x).
    pub const LATERAL: DofMask = DofMask([false, true, true, false, false, false]);
    /// Axial translation ux.
    pub const AXIAL: DofMask = DofMask([true, false, false, false, false, false]);
    /// Torsion rx.
    pub const TORSION: DofMask = DofMask([false, false, false, true, false, false]);
    /// Union of two masks.
    pub fn union(self, other: DofMask) -> DofMask {
        DofMask(std::array::from_fn(|i| self.0[i] || other.0[i]))
    }
    /// Iterator over the selected local DOFs.
    pub fn dofs(self) -> impl Iterator<Item = usize> {
        (0..6).filter(move |&i| self.0[i])
    }
}

/// A beam node.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Node {
    /// Position (m), global frame.
    pub position: [f64; 3],
    /// Optional unique name (bearing, flange, propeller, ...).
    pub name: Option<String>,
}

/// A 2-node beam element.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BeamElement {
    /// First node index.
    pub node1: usize,
    /// Second node index.
    pub node2: usize,
    /// Cross-section.
    pub section: Section,
    /// Material.
    pub material: Material,
    /// Shear model (Timoshenko or Euler-Bernoulli).
    pub shear: ShearModel,
    /// Include the rotary inertia of the section rotations (Rayleigh/Timoshenko beam).
    pub rotary_inertia: bool,
    /// Optional reference vector in the local x-z plane (see [`beam::element_frame`]).
    pub reference: Option<[f64; 3]>,
}

/// A lumped mass with an axisymmetric inertia at a node (disk, propeller with entrained
/// water, coupling half).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PointMass {
    /// Node index.
    pub node: usize,
    /// Mass (kg).
    pub mass: f64,
    /// Polar inertia about the model's spin axis ([`BeamModel::spin_axis`], default +x) (kg m^2).
    pub polar: f64,
    /// Diametral inertia about any axis normal to the spin axis (kg m^2).
    pub diametral: f64,
}

/// A 6-DOF spring from a node to ground (bearing, foundation), symmetric 6x6 stiffness in
/// the global frame and DOF order `[ux, uy, uz, rx, ry, rz]`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NodalSpring {
    /// Node index.
    pub node: usize,
    /// Stiffness matrix (N/m, N m/rad, N/rad).
    pub stiffness: [[f64; 6]; 6],
}

/// Finite-element beam model. Fields are public plain data; add items with the builder
/// methods, which check indices, and call [`BeamModel::assemble`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BeamModel {
    /// Nodes; node `i` owns global DOFs `6 i .. 6 i + 6`.
    pub nodes: Vec<Node>,
    /// Beam elements.
    pub elements: Vec<BeamElement>,
    /// Lumped masses.
    pub point_masses: Vec<PointMass>,
    /// Springs to ground.
    pub springs: Vec<NodalSpring>,
    /// Fixed DOFs per node (zero displacement unless prescribed in a static solve).
    pub fixed: Vec<DofMask>,
    /// Gravity acceleration (m/s^2), global frame; the load vector is M g (consistent).
    pub gravity: [f64; 3],
    /// Spin axis (unit vector) of the gyroscopic matrix: elements and point masses spin
    /// about it at the common speed Omega. Default +x (shaft lines run along x).
    pub spin_axis: [f64; 3],
}

impl Default for BeamModel {
    fn default() -> Self {
        Self::new()
    }
}

impl BeamModel {
    /// Empty model, no gravity, spin axis +x.
    pub fn new() -> Self {
        Self {
            nodes: Vec::new(),
            elements: Vec::new(),
            point_masses: Vec::new(),
            springs: Vec::new(),
            fixed: Vec::new(),
            gravity: [0.0; 3],
            spin_axis: [1.0, 0.0, 0.0],
        }
    }

    /// Adds a node and returns its index. Errors on a non-finite position or a duplicate name.
    pub fn add_node(&mut self, position: [f64; 3], name: Option<&str>) -> FeResult<usize> {
        if position.iter().any(|v| !v.is_finite()) {
            return Err(FeError::InvalidInput(InputProblem::NodePosition {
                position,
            }));
        }
        if let Some(n) = name
            && self.node_index(&NodeRef::Name(n.to_owned())).is_ok()
        {
            return Err(FeError::DuplicateName(n.to_owned()));
        }
        self.nodes.push(Node {
            position,
            name: name.map(str::to_owned),
        });
        self.fixed.push(DofMask([false; 6]));
        Ok(self.nodes.len() - 1)
    }

    /// Index of a node given by index or name.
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

    /// Adds a Timoshenko beam with rotary inertia between two nodes; returns its index.
    pub fn add_beam(
        &mut self,
        node1: impl Into<NodeRef>,
        node2: impl Into<NodeRef>,
        section: Section,
        material: Material,
    ) -> FeResult<usize> {
        let (a, b) = (
            self.node_index(&node1.into())?,
            self.node_index(&node2.into())?,
        );
        self.elements.push(BeamElement {
            node1: a,
            node2: b,
            section,
            material,
            shear: ShearModel::Timoshenko,
            rotary_inertia: true,
            reference: None,
        });
        Ok(self.elements.len() - 1)
    }

    /// Sets the shear model and rotary inertia of every element (e.g. Euler-Bernoulli
    /// without rotary inertia for comparisons with the classical closed forms).
    pub fn set_beam_theory(&mut self, shear: ShearModel, rotary_inertia: bool) {
        for e in &mut self.elements {
            e.shear = shear;
            e.rotary_inertia = rotary_inertia;
        }
    }

    /// Adds a lumped mass with polar and diametral inertia at a node.
    pub fn add_point_mass(
        &mut self,
        node: impl Into<NodeRef>,
        mass: f64,
        polar: f64,
        diametral: f64,
    ) -> FeResult<()> {
        let node = self.node_index(&node.into())?;
        for (what, v) in [("mass", mass), ("polar", polar), ("diametral", diametral)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(FeError::InvalidInput(InputProblem::PointMass {
                    node,
                    what,
                    value: v,
                }));
            }
        }
        self.point_masses.push(PointMass {
            node,
            mass,
            polar,
            diametral,
        });
        Ok(())
    }

    /// Adds a diagonal 6-DOF spring to ground at a node.
    pub fn add_spring(&mut self, node: impl Into<NodeRef>, diagonal: [f64; 6]) -> FeResult<()> {
        let mut k = [[0.0; 6]; 6];
        for i in 0..6 {
            k[i][i] = diagonal[i];
        }
        self.add_spring_matrix(node, k)
    }

    /// Adds a full symmetric positive semi-definite 6x6 spring to ground at a node.
    pub fn add_spring_matrix(
        &mut self,
        node: impl Into<NodeRef>,
        stiffness: [[f64; 6]; 6],
    ) -> FeResult<()> {
        let node = self.node_index(&node.into())?;
        let k = Matrix6::from_fn(|i, j| stiffness[i][j]);
        if k.iter().any(|v| !v.is_finite()) || (k - k.transpose()).norm() > 1e-12 * k.norm() {
            return Err(FeError::InvalidInput(InputProblem::SpringNotSymmetric {
                node,
            }));
        }
        if k.symmetric_eigenvalues()
            .iter()
            .any(|&l| l < -1e-12 * k.norm())
        {
            return Err(FeError::InvalidInput(InputProblem::SpringIndefinite {
                node,
            }));
        }
        self.springs.push(NodalSpring { node, stiffness });
        Ok(())
    }

    /// Fixes the selected DOFs of a node (cumulative).
    pub fn fix(&mut self, node: impl Into<NodeRef>, dofs: DofMask) -> FeResult<()> {
        let i = self.node_index(&node.into())?;
        self.fixed[i] = self.fixed[i].union(dofs);
        Ok(())
    }

    /// Removes every constraint (free-free model, e.g. before a Craig-Bampton reduction).
    pub fn clear_constraints(&mut self) {
        self.fixed.iter_mut().for_each(|m| *m = DofMask([false; 6]));
    }

    /// Total mass (kg): elements (rho A L) plus point masses.
    pub fn total_mass(&self) -> f64 {
        let beams: f64 = self
            .elements
            .iter()
            .map(|e| {
                let d = Vector3::from(self.nodes[e.node2].position)
                    - Vector3::from(self.nodes[e.node1].position);
                e.material.density() * e.section.area() * d.norm()
            })
            .sum();
        beams + self.point_masses.iter().map(|p| p.mass).sum::<f64>()
    }

    /// Validates the model and assembles the global sparse K, M, G (G per unit spin about
    /// `spin_axis`), the gravity load and the recovery data.
    pub fn assemble(&self) -> FeResult<FeSystem> {
        let axis = self.check_globals()?;
        let nn = self.nodes.len();
        let n = DOF_PER_NODE * nn;
        let (mut k, mut m, mut g) = (Triplets::new(n), Triplets::new(n), Triplets::new(n));
        let beams = self.add_beams(axis, &mut k, &mut m, &mut g)?;
        self.add_point_masses(axis, &mut m, &mut g)?;
        self.add_springs(&mut k)?;
        let nodes = self
            .nodes
            .iter()
            .enumerate()
            .map(|(i, n)| FeNode {
                id: i as i64,
                name: n.name.clone(),
                position: Some(n.position),
            })
            .collect();
        let dofs = (0..n)
            .map(|i| DofId {
                node: i / DOF_PER_NODE,
                dof: (i % DOF_PER_NODE) as u8,
            })
            .collect();
        let fixed = (0..n)
            .map(|i| self.fixed[i / DOF_PER_NODE].0[i % DOF_PER_NODE])
            .collect();
        FeSystem::from_parts(
            k.build()?,
            m.build()?,
            Some(g.build()?),
            nodes,
            dofs,
            fixed,
            self.gravity,
            beams,
        )
    }

    /// Checks what applies to the whole model (nodes, fixed masks, spin axis, gravity);
    /// returns the spin axis.
    fn check_globals(&self) -> FeResult<Vector3<f64>> {
        let nn = self.nodes.len();
        if nn == 0 {
            return Err(FeError::InvalidInput(InputProblem::NoNodes));
        }
        if self.fixed.len() != nn {
            return Err(FeError::InvalidInput(InputProblem::FixedMasks {
                masks: self.fixed.len(),
                nodes: nn,
            }));
        }
        let axis = Vector3::from(self.spin_axis);
        if !(axis.norm().is_finite() && (axis.norm() - 1.0).abs() < 1e-9) {
            return Err(FeError::InvalidInput(InputProblem::SpinAxis {
                axis: self.spin_axis,
            }));
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return Err(FeError::InvalidInput(InputProblem::NotFinite {
                what: "gravity",
            }));
        }
        Ok(axis)
    }

    /// Adds the beam elements to K, M and G (spin about `axis`); returns their recovery
    /// data.
    fn add_beams(
        &self,
        axis: Vector3<f64>,
        k: &mut Triplets,
        m: &mut Triplets,
        g: &mut Triplets,
    ) -> FeResult<Vec<BeamRecovery>> {
        let nn = self.nodes.len();
        let mut beams = Vec::with_capacity(self.elements.len());
        let mut last: Option<(ElementKey, Box<ElementMatrices>)> = None;
        for (ie, e) in self.elements.iter().enumerate() {
            let bad = |reason: ElementProblem| FeError::InvalidElement {
                element: ie,
                node1: e.node1,
                node2: e.node2,
                reason,
            };
            if e.node1 >= nn || e.node2 >= nn {
                return Err(FeError::UnknownNode(format!(
                    "#{} or #{} (element {ie})",
                    e.node1, e.node2
                )));
            }
            if e.node1 == e.node2 {
                return Err(bad(ElementProblem::SameNode));
            }
            let (p1, p2) = (
                Vector3::from(self.nodes[e.node1].position),
                Vector3::from(self.nodes[e.node2].position),
            );
            let (l, r) = beam::element_frame(&p1, &p2, e.reference.map(Vector3::from))
                .map_err(|err| bad(ElementProblem::Beam(Box::new(err))))?;
            // A line meshes into runs of equal elements (same length, section, material and
            // frame): their matrices are computed once per run, bit for bit the same.
            let key = ElementKey {
                length: l.to_bits(),
                rotation: r.map(f64::to_bits),
                section: e.section,
                material: e.material,
                shear: e.shear,
                rotary_inertia: e.rotary_inertia,
            };
            if last.as_ref().is_none_or(|(k, _)| *k != key) {
                let kl = beam::try_beam_local_stiffness(l, &e.section, &e.material, e.shear)
                    .map_err(|err| bad(ElementProblem::Beam(Box::new(err))))?;
                let ml =
                    beam::beam_local_mass(l, &e.section, &e.material, e.shear, e.rotary_inertia)
                        .map_err(|err| bad(ElementProblem::Beam(Box::new(err))))?;
                let gl = beam::beam_local_gyroscopic(l, &e.section, &e.material, e.shear)
                    .map_err(|err| bad(ElementProblem::Beam(Box::new(err))))?;
                let global = ElementMatrices {
                    k: beam::local_to_global(&r, &kl),
                    m: beam::local_to_global(&r, &ml),
                    g: beam::local_to_global(&r, &gl),
                    kl,
                    ml,
                };
                last = Some((key, Box::new(global)));
            }
            let Some((_, em)) = last.as_ref() else {
                unreachable!("set just above")
            };
            let (kl, ml) = (em.kl, em.ml);
            // spin about `axis` is a spin (axis . e_x) Omega about the element's local x
            let spin = axis.dot(&r.row(0).transpose());
            let dofs: [usize; 12] = std::array::from_fn(|i| {
                let node = if i < 6 { e.node1 } else { e.node2 };
                DOF_PER_NODE * node + i % 6
            });
            k.add_block(&dofs, &em.k);
            m.add_block(&dofs, &em.m);
            if spin != 0.0 {
                g.add_block(&dofs, &(spin * em.g));
            }
            beams.push(BeamRecovery {
                element: ie,
                node1: e.node1,
                node2: e.node2,
                rotation: r,
                k_local: kl,
                m_local: ml,
                section: e.section,
            });
        }
        Ok(beams)
    }

    /// Adds the point masses to M and their polar inertia's gyroscopic terms to G.
    fn add_point_masses(
        &self,
        axis: Vector3<f64>,
        m: &mut Triplets,
        g: &mut Triplets,
    ) -> FeResult<()> {
        let nn = self.nodes.len();
        for p in &self.point_masses {
            if p.node >= nn {
                return Err(FeError::UnknownNode(format!("#{} (point mass)", p.node)));
            }
            let base = DOF_PER_NODE * p.node;
            for i in 0..3 {
                m.push(base + i, base + i, p.mass);
            }
            // rotational inertia Id I + (Ip - Id) a a^T; gyroscopic -Ip [a]x (module convention)
            let j = Matrix3::identity() * p.diametral
                + (p.polar - p.diametral) * axis * axis.transpose();
            let gx = -p.polar * axis.cross_matrix();
            for a in 0..3 {
                for b in 0..3 {
                    m.push(base + 3 + a, base + 3 + b, j[(a, b)]);
                    if gx[(a, b)] != 0.0 {
                        g.push(base + 3 + a, base + 3 + b, gx[(a, b)]);
                    }
                }
            }
        }
        Ok(())
    }

    /// Adds the nodal springs to K.
    fn add_springs(&self, k: &mut Triplets) -> FeResult<()> {
        let nn = self.nodes.len();
        for s in &self.springs {
            if s.node >= nn {
                return Err(FeError::UnknownNode(format!("#{} (spring)", s.node)));
            }
            let base = DOF_PER_NODE * s.node;
            for a in 0..6 {
                for b in 0..6 {
                    if s.stiffness[a][b] != 0.0 {
                        k.push(base + a, base + b, s.stiffness[a][b]);
                    }
                }
            }
        }
        Ok(())
    }
}

/// What a beam element's matrices depend on.
#[derive(PartialEq)]
struct ElementKey {
    /// length and frame, bit for bit
    length: u64,
    rotation: nalgebra::Matrix3<u64>,
    section: Section,
    material: Material,
    shear: beam::ShearModel,
    rotary_inertia: bool,
}

/// A beam element's local stiffness and mass, and its global stiffness, mass and
/// gyroscopic matrices (per unit spin).
struct ElementMatrices {
    kl: beam::Mat12,
    ml: beam::Mat12,
    k: beam::Mat12,
    m: beam::Mat12,
    g: beam::Mat12,
}
