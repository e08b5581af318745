//! `ReducedModel`: the result of a Craig-Bampton reduction (or of an imported reduced
//! model): dense reduced matrices, interface-node coordinate map, and recovery of full
//! displacements, section forces and stresses.

use super::craig_bampton::ReductionWarning;
use super::eigen;
use super::error::{FeError, FeResult, InputProblem};
use super::forces::{self, SectionResult};
use super::model::NodeRef;
use super::system::FeSystem;
use faer::Mat;

/// Meaning of the reduced coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Basis {
    /// Boundary DOFs (physical) then fixed-interface modal coordinates (then the gravity
    /// correction amplitude).
    CraigBampton,
    /// Orthonormalised: coordinates eta are the eigenvectors X of the reduced pair
    /// (K_r X = M_r X Lambda, X^T M_r X = I), so M = I and K = diag(omega^2), including the
    /// free-interface rigid-body modes. The basis spans the same space as the Craig-Bampton
    /// one, so the physics is identical; interface DOFs are no longer coordinates but stay
    /// addressable through [`ReducedModel::interface_matrix`] (u_node = B_node eta).
    Orthonormal,
}

/// An interface node of a reduced model.
#[derive(Debug, Clone, PartialEq)]
pub struct InterfaceNode {
    /// Node index in the full system.
    pub node: usize,
    /// Node name, if any.
    pub name: Option<String>,
    /// Node position (m), if known.
    pub position: Option<[f64; 3]>,
    /// Local DOFs (0..5) of the node, in order.
    pub local_dofs: Vec<u8>,
    /// Full-system DOF indices.
    pub full_dofs: Vec<usize>,
    /// Reduced-coordinate indices of these DOFs (Craig-Bampton basis).
    pub coordinates: Vec<usize>,
}

/// A reduced (superelement) model.
#[derive(Debug, Clone)]
pub struct ReducedModel {
    pub(crate) mass: Mat<f64>,
    pub(crate) stiffness: Mat<f64>,
    pub(crate) gyroscopic: Mat<f64>,
    pub(crate) damping: Mat<f64>,
    pub(crate) gravity_load: Vec<f64>,
    pub(crate) interfaces: Vec<InterfaceNode>,
    pub(crate) n_boundary: usize,
    pub(crate) n_modes: usize,
    pub(crate) n_correction: usize,
    pub(crate) fixed_interface_hz: Vec<f64>,
    pub(crate) next_fixed_interface_hz: Option<f64>,
    pub(crate) basis: Basis,
    /// Psi (full DOFs x reduced coordinates) and the full system, if recovery is possible.
    pub(crate) psi: Option<Mat<f64>>,
    pub(crate) system: Option<Box<FeSystem>>,
    pub(crate) positions: Vec<Option<[f64; 3]>>,
    pub(crate) warnings: Vec<ReductionWarning>,
}

impl ReducedModel {
    /// Number of reduced coordinates.
    pub fn n(&self) -> usize {
        self.mass.nrows()
    }
    /// Reduced mass M_r.
    pub fn mass(&self) -> &Mat<f64> {
        &self.mass
    }
    /// Reduced stiffness K_r.
    pub fn stiffness(&self) -> &Mat<f64> {
        &self.stiffness
    }
    /// Reduced gyroscopic matrix G_r per unit spin (skew-symmetric).
    pub fn gyroscopic(&self) -> &Mat<f64> {
        &self.gyroscopic
    }
    /// Reduced damping C_r.
    pub fn damping(&self) -> &Mat<f64> {
        &self.damping
    }
    /// Reduced gravity load Psi^T f_g.
    pub fn gravity_load(&self) -> &[f64] {
        &self.gravity_load
    }
    /// Number of boundary coordinates (6 per beam interface node).
    pub fn n_boundary(&self) -> usize {
        self.n_boundary
    }
    /// Number of fixed-interface modes kept.
    pub fn n_modes(&self) -> usize {
        self.n_modes
    }
    /// Number of acceleration correction vectors (0 to 3).
    pub fn n_correction(&self) -> usize {
        self.n_correction
    }
    /// Frequencies (Hz) of the kept fixed-interface modes.
    pub fn fixed_interface_frequencies_hz(&self) -> &[f64] {
        &self.fixed_interface_hz
    }
    /// Frequency (Hz) of the first dropped fixed-interface mode, if computed.
    pub fn first_dropped_frequency_hz(&self) -> Option<f64> {
        self.next_fixed_interface_hz
    }
    /// Meaning of the coordinates.
    pub fn basis(&self) -> Basis {
        self.basis
    }
    /// Warnings of the reduction.
    pub fn warnings(&self) -> &[ReductionWarning] {
        &self.warnings
    }
    /// Interface nodes, in the order given to [`super::reduce`].
    pub fn interfaces(&self) -> &[InterfaceNode] {
        &self.interfaces
    }
    /// Positions of every FE node (m), `None` where unknown.
    pub fn node_positions(&self) -> &[Option<[f64; 3]>] {
        &self.positions
    }
    /// Basis Psi (full DOFs x reduced coordinates), if kept.
    pub fn psi(&self) -> Option<&Mat<f64>> {
        self.psi.as_ref()
    }

    /// The full FE system the basis recovers to (its DOF map and mass), if kept.
    pub fn system(&self) -> Option<&FeSystem> {
        self.system.as_deref()
    }

    /// The interface node given by full-model index or name.
    pub fn interface(&self, node: impl Into<NodeRef>) -> FeResult<&InterfaceNode> {
        let r = node.into();
        self.interfaces
            .iter()
            .find(|i| match &r {
                NodeRef::Index(k) => i.node == *k,
                NodeRef::Name(s) => i.name.as_deref() == Some(s.as_str()),
            })
            .ok_or_else(|| FeError::UnknownNode(format!("{r} is not an interface node")))
    }

    /// Reduced-coordinate indices of an interface node's DOFs (6 for a beam node, local DOF
    /// order). Errors for an orthonormalised basis (use [`Self::interface_matrix`]).
    pub fn interface_coordinates(&self, node: impl Into<NodeRef>) -> FeResult<&[usize]> {
        if self.basis == Basis::Orthonormal {
            return Err(FeError::NotAvailable(
                "orthonormalised basis: interface DOFs are not coordinates; use interface_matrix"
                    .into(),
            ));
        }
        Ok(&self.interface(node)?.coordinates)
    }

    /// B_node (DOFs of the node x reduced coordinates): u_node = B_node q. For the
    /// Craig-Bampton basis it is a selection of the boundary coordinates.
    pub fn interface_matrix(&self, node: impl Into<NodeRef>) -> FeResult<Mat<f64>> {
        let i = self.interface(node)?;
        match (&self.basis, &self.psi) {
            (Basis::CraigBampton, _) => Ok(Mat::from_fn(i.coordinates.len(), self.n(), |r, c| {
                if i.coordinates[r] == c { 1.0 } else { 0.0 }
            })),
            (Basis::Orthonormal, Some(psi)) => {
                Ok(Mat::from_fn(i.full_dofs.len(), self.n(), |r, c| {
                    psi[(i.full_dofs[r], c)]
                }))
            }
            (Basis::Orthonormal, None) => Err(FeError::NotAvailable("no basis kept".into())),
        }
    }

    fn check_len(&self, q: &[f64]) -> FeResult<()> {
        if q.len() != self.n() {
            return Err(FeError::InvalidInput(InputProblem::ReducedLength {
                len: q.len(),
                coordinates: self.n(),
            }));
        }
        Ok(())
    }

    /// Full-FE displacements (every DOF of every node) from reduced coordinates: u = Psi q.
    pub fn recover(&self, q: &[f64]) -> FeResult<Vec<f64>> {
        self.check_len(q)?;
        let psi = self
            .psi
            .as_ref()
            .ok_or_else(|| FeError::NotAvailable("imported reduced model has no basis".into()))?;
        Ok((0..psi.nrows())
            .map(|r| (0..q.len()).map(|c| psi[(r, c)] * q[c]).sum())
            .collect())
    }

    /// Section forces and stresses at every FE node from reduced displacements `q`,
    /// optional reduced accelerations `qdd`, and the gravity field if `gravity`.
    pub fn section_forces(
        &self,
        q: &[f64],
        qdd: Option<&[f64]>,
        gravity: bool,
    ) -> FeResult<Vec<SectionResult>> {
        let sys = self
            .system
            .as_ref()
            .ok_or_else(|| FeError::NotAvailable("no full model kept".into()))?;
        let u = self.recover(q)?;
        let a = match qdd {
            Some(a) => Some(self.recover(a)?),
            None => None,
        };
        forces::section_forces(sys, &u, a.as_deref(), gravity)
    }

    /// Lowest `count` undamped modes of the reduced model with the listed reduced
    /// coordinates fixed (e.g. bearing DOFs): eigenvalues and shapes in reduced coordinates.
    pub fn modes(&self, fixed: &[usize], count: usize) -> FeResult<(Vec<f64>, Mat<f64>)> {
        let keep = self.free_coordinates(fixed)?;
        let sub = |a: &Mat<f64>| Mat::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
        let (lam, x) =
            eigen::dense_generalized(sub(&self.stiffness).as_ref(), sub(&self.mass).as_ref())?;
        let count = count.min(lam.len());
        let mut shapes = Mat::zeros(self.n(), count);
        for (r, &g) in keep.iter().enumerate() {
            for c in 0..count {
                shapes[(g, c)] = x[(r, c)];
            }
        }
        Ok((lam[..count].to_vec(), shapes))
    }

    /// Static solution K_r q = f with the listed reduced coordinates fixed at zero.
    pub fn solve_static(&self, load: &[f64], fixed: &[usize]) -> FeResult<Vec<f64>> {
        self.check_len(load)?;
        let keep = self.free_coordinates(fixed)?;
        let k = Mat::from_fn(keep.len(), keep.len(), |i, j| {
            self.stiffness[(keep[i], keep[j])]
        });
        let f = Mat::from_fn(keep.len(), 1, |i, _| load[keep[i]]);
        let llt = k
            .llt(faer::Side::Lower)
            .map_err(|_| FeError::ReducedMechanism)?;
        let x = faer::linalg::solvers::Solve::solve(&llt, f.as_ref());
        let mut q = vec![0.0; self.n()];
        for (i, &g) in keep.iter().enumerate() {
            q[g] = x[(i, 0)];
        }
        Ok(q)
    }

    fn free_coordinates(&self, fixed: &[usize]) -> FeResult<Vec<usize>> {
        let mut is_fixed = vec![false; self.n()];
        for &f in fixed {
            if f >= self.n() {
                return Err(FeError::InvalidInput(InputProblem::CoordinateRange {
                    coordinate: f,
                }));
            }
            is_fixed[f] = true;
        }
        Ok((0..self.n()).filter(|&i| !is_fixed[i]).collect())
    }
}
