//! Craig-Bampton reduction (R. R. Craig, M. C. C. Bampton, "Coupling of substructures for
//! dynamic analyses", AIAA J. 6 (1968) 1313-1319).
//!
//! Boundary b = every DOF of the chosen interface nodes, interior i = the other free DOFs.
//! Basis `Psi = [[I, 0], [Phi_c, Phi_n]]` with the static constraint modes
//! `Phi_c = -K_ii^-1 K_ib` and the fixed-interface normal modes `Phi_n` of (K_ii, M_ii),
//! mass-normalised. Reduced matrices `X_r = Psi^T X Psi` for X = M, K, G. Reduced
//! coordinates: the boundary DOFs (interface node order as given, local DOF order, physical
//! displacements), then the modal coordinates, then the optional acceleration (gravity)
//! correction vectors.
//!
//! Axisymmetric shafts have pairs (and, with equal spans, larger clusters) of equal
//! fixed-interface frequencies; a cut inside a cluster gives a model that depends on the
//! eigensolver's arbitrary basis of the cluster. Clusters are detected with a relative
//! frequency tolerance (default 1e-3): modes j and j+1 belong to one cluster when
//! `f_{j+1} - f_j <= tol * f_j`.

use super::eigen::{self, EigenOptions};
use super::error::{DofConflict, FeError, FeResult, InputProblem};
use super::model::NodeRef;
use super::reduced::{Basis, InterfaceNode, ReducedModel};
use super::system::FeSystem;
use crate::math::sparse::{self, Ldlt};
use faer::Mat;

/// How fixed-interface modes are selected.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModeSelection {
    /// The lowest `n` modes (the paper's 12 for the reference line).
    Count(usize),
    /// Every mode below the cut-off frequency (Hz), extended to close a cluster that
    /// straddles the cut-off. Choose it at least 3x the highest frequency of interest, and
    /// above the first axial and torsional fixed-interface modes (c / 2L of the longest span
    /// between interface nodes) if those families matter: without any span mode of a family
    /// its inertia is represented only statically and the 3x rule fails for it (measured on
    /// a 20 m shaft with 10 m spans: 2.6 % on the first axial mode at a 200 Hz cut-off,
    /// 0.06 % at 300 Hz; tests/fe_craig_bampton.rs).
    CutoffHz(f64),
}

/// Damping of the reduced model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Damping {
    /// No damping (C_r = 0).
    #[default]
    None,
    /// Modal damping ratio on the fixed-interface modes (and the correction vectors, with
    /// their Rayleigh-quotient frequency): C_r[j, j] = 2 zeta omega_j; the boundary block is undamped (the bearings and
    /// couplings that attach there carry their own damping).
    Modal(f64),
    /// Rayleigh damping C_r = alpha M_r + beta K_r.
    Rayleigh {
        /// Mass-proportional coefficient (1/s).
        alpha: f64,
        /// Stiffness-proportional coefficient (s).
        beta: f64,
    },
}

/// Options of [`reduce`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReductionOptions {
    /// Fixed-interface mode selection.
    pub selection: ModeSelection,
    /// Relative frequency gap below which two modes are one cluster (default 1e-3).
    pub cluster_tolerance: f64,
    /// With `Count`: extend the count to close a split cluster (default false: keep the
    /// count and report [`ReductionWarning::ClusterSplit`]). `CutoffHz` always closes.
    pub close_clusters: bool,
    /// Add acceleration (gravity) correction vectors: the interior static responses
    /// K_ii^-1 M_ib r to unit rigid accelerations along global x, y and z with the boundary
    /// fixed, M-orthonormalised against the kept modes and each other (a vector already
    /// represented by the modes is skipped). With them the static response to gravity in
    /// any direction (or any uniform quasi-static acceleration, e.g. ship heel) is exact;
    /// without them the sag between interface nodes is only as good as the kept modes make
    /// it, since constraint modes are exact only for loads applied at the boundary.
    /// Three directions keep an axisymmetric basis axisymmetric.
    pub gravity_correction: bool,
    /// Replace the basis by the M-orthonormal eigenbasis of the reduced pair (see
    /// [`Basis::Orthonormal`]).
    pub orthonormalize: bool,
    /// Damping model.
    pub damping: Damping,
    /// Eigensolver options for the fixed-interface modes.
    pub eigen: EigenOptions,
}

impl Default for ReductionOptions {
    fn default() -> Self {
        Self {
            selection: ModeSelection::Count(12),
            cluster_tolerance: 1e-3,
            close_clusters: false,
            gravity_correction: false,
            orthonormalize: false,
            damping: Damping::None,
            eigen: EigenOptions::default(),
        }
    }
}

/// Something about the reduction the caller should know (returned, never printed).
#[derive(Debug, Clone, PartialEq)]
pub enum ReductionWarning {
    /// The count cuts a cluster of (near-)equal fixed-interface frequencies.
    ClusterSplit {
        /// Modes kept.
        kept: usize,
        /// Frequency of the last kept mode (Hz).
        last_kept_hz: f64,
        /// Frequency of the first dropped mode (Hz).
        first_dropped_hz: f64,
        /// Modes needed to close the cluster.
        count_to_close: usize,
    },
    /// The selection was extended to close a cluster.
    ClusterClosed {
        /// Modes the plain selection would have kept.
        requested: usize,
        /// Modes kept.
        kept: usize,
    },
    /// No fixed-interface mode lies below the cut-off.
    NoModesBelowCutoff {
        /// The cut-off (Hz).
        cutoff_hz: f64,
    },
    /// A correction vector was requested but is already represented by the kept modes (or
    /// the interior has no mass in that direction); it was not added.
    CorrectionSkipped {
        /// Global direction 0..2 (x, y, z).
        direction: usize,
    },
}

/// Resolves interface node references into (node, DOF list), rejecting duplicates and
/// fixed DOFs.
fn interface_nodes(system: &FeSystem, interfaces: &[NodeRef]) -> FeResult<Vec<InterfaceNode>> {
    let mut out: Vec<InterfaceNode> = Vec::with_capacity(interfaces.len());
    let mut next = 0;
    for r in interfaces {
        let node = system.node_index(r)?;
        if out.iter().any(|i| i.node == node) {
            return Err(FeError::DofConflict(DofConflict::InterfaceTwice {
                node: r.to_string(),
            }));
        }
        let full_dofs = system.node_dofs(node).to_vec();
        if full_dofs.is_empty() {
            return Err(FeError::DofConflict(DofConflict::InterfaceWithoutDofs {
                node: r.to_string(),
            }));
        }
        if let Some(&d) = full_dofs.iter().find(|&&d| system.fixed()[d]) {
            return Err(FeError::DofConflict(DofConflict::InterfaceFixed {
                node: r.to_string(),
                dof: d,
            }));
        }
        let nd = full_dofs.len();
        out.push(InterfaceNode {
            node,
            name: system.nodes()[node].name.clone(),
            position: system.nodes()[node].position,
            local_dofs: full_dofs.iter().map(|&d| system.dofs()[d].dof).collect(),
            full_dofs,
            coordinates: (next..next + nd).collect(),
        });
        next += nd;
    }
    Ok(out)
}

/// Craig-Bampton reduction of `system` (with its fixed DOFs removed) onto the interface
/// nodes `interfaces`.
pub fn reduce(
    system: &FeSystem,
    interfaces: &[NodeRef],
    options: &ReductionOptions,
) -> FeResult<ReducedModel> {
    if interfaces.is_empty() {
        return Err(FeError::InvalidInput(InputProblem::NoInterface));
    }
    if !(options.cluster_tolerance.is_finite() && options.cluster_tolerance >= 0.0) {
        return Err(FeError::InvalidInput(InputProblem::ClusterTolerance {
            tolerance: options.cluster_tolerance,
        }));
    }
    let mut ifaces = interface_nodes(system, interfaces)?;
    let part = Partition::of(system, &ifaces)?;
    let (n, nb) = (system.n_dofs(), part.boundary.len());
    let mut warnings = Vec::new();
    let kfac = part.interior_factor(system)?;

    // static constraint modes Phi_c = -K_ii^-1 K_ib
    let mut phi_c = sparse::submatrix_dense(
        system.k().as_ref(),
        &part.imap,
        part.interior.len(),
        &part.boundary,
    );
    if let Some(f) = &kfac {
        f.solve_in_place(phi_c.as_mut());
    }
    phi_c *= faer::Scale(-1.0);

    let (lam, phi_all, nm) = part.fixed_interface_modes(options, &mut warnings)?;
    let phi_n = phi_all.subcols(0, nm).to_owned();
    let fixed_interface_hz: Vec<f64> = lam[..nm].iter().map(|&l| eigen::lambda_to_hz(l)).collect();
    let next_fixed_interface_hz = lam.get(nm).map(|&l| eigen::lambda_to_hz(l));

    let corr = if options.gravity_correction {
        part.correction_vectors(system, kfac.as_ref(), &phi_n, &mut warnings)
    } else {
        Vec::new()
    };
    let nc = corr.len();

    let nr = nb + nm + nc;
    let mut psi = part.basis(n, &phi_c, &phi_n, &corr);
    // Psi is sparse (a fixed-interface mode lives on one span, a constraint mode on the spans
    // next to its node): the projections Psi^T A Psi run over its nonzero entries only.
    let columns = BasisColumns::of(&psi);
    let project = |a: &sparse::Sparse, sign: f64| -> Mat<f64> {
        let r = columns.project(a);
        Mat::from_fn(nr, nr, |i, j| 0.5 * (r[(i, j)] + sign * r[(j, i)]))
    };
    let mut mass = project(system.m(), 1.0);
    let mut stiffness = project(system.k(), 1.0);
    let mut gyroscopic = match system.g() {
        Some(g) => project(g, -1.0),
        None => Mat::zeros(nr, nr),
    };
    let fg = system.gravity_load();
    let mut gravity_load: Vec<f64> = columns
        .cols
        .iter()
        .map(|(rows, vals)| rows.iter().zip(vals).map(|(&r, &v)| v * fg[r]).sum())
        .collect();
    let mut damping = reduced_damping(options.damping, &mass, &stiffness, nb)?;
    let mut basis = Basis::CraigBampton;
    if options.orthonormalize {
        let tr_by = |x: &Mat<f64>, a: &Mat<f64>, sign: f64| {
            let r = x.transpose() * a * x;
            Mat::from_fn(nr, nr, |i, j| 0.5 * (r[(i, j)] + sign * r[(j, i)]))
        };
        // The modes of the reduced pencil carry an error of about eps ||K|| ||x||^2, and
        // ||x||^2 ~ 1 / (smallest mass) is large with light rotational coordinates; a second
        // solve on the nearly diagonal pencil they give takes it back to round-off.
        let (_, x1) = eigen::dense_generalized(stiffness.as_ref(), mass.as_ref())?;
        let (_, x2) = eigen::dense_generalized(
            tr_by(&x1, &stiffness, 1.0).as_ref(),
            tr_by(&x1, &mass, 1.0).as_ref(),
        )?;
        let x = &x1 * &x2;
        let tr = |a: &Mat<f64>, sign: f64| tr_by(&x, a, sign);
        mass = tr(&mass, 1.0);
        stiffness = tr(&stiffness, 1.0);
        gyroscopic = tr(&gyroscopic, -1.0);
        damping = tr(&damping, 1.0);
        gravity_load = (0..nr)
            .map(|c| (0..nr).map(|r| x[(r, c)] * gravity_load[r]).sum())
            .collect();
        psi = &psi * &x;
        basis = Basis::Orthonormal;
        for i in &mut ifaces {
            i.coordinates.clear();
        }
    }
    Ok(ReducedModel {
        mass,
        stiffness,
        gyroscopic,
        damping,
        gravity_load,
        interfaces: ifaces,
        n_boundary: nb,
        n_modes: nm,
        n_correction: nc,
        fixed_interface_hz,
        next_fixed_interface_hz,
        basis,
        psi: Some(psi),
        positions: system.positions(),
        system: Some(Box::new(system.clone())),
        warnings,
    })
}

/// The boundary (every DOF of the interface nodes) and interior (the other free DOFs) of a
/// reduction, with the interior stiffness and mass.
struct Partition {
    boundary: Vec<usize>,
    interior: Vec<usize>,
    /// interior index of each system DOF (`usize::MAX` outside the interior)
    imap: Vec<usize>,
    kii: sparse::Sparse,
    mii: sparse::Sparse,
}

impl Partition {
    fn of(system: &FeSystem, ifaces: &[InterfaceNode]) -> FeResult<Self> {
        let n = system.n_dofs();
        let boundary: Vec<usize> = ifaces
            .iter()
            .flat_map(|i| i.full_dofs.iter().copied())
            .collect();
        let mut is_b = vec![false; n];
        boundary.iter().for_each(|&b| is_b[b] = true);
        let interior: Vec<usize> = (0..n).filter(|&d| !system.fixed()[d] && !is_b[d]).collect();
        let ni = interior.len();
        let imap = sparse::index_map(n, &interior);
        let kii = sparse::submatrix(system.k().as_ref(), &imap, ni, &interior)?;
        let mii = sparse::submatrix(system.m().as_ref(), &imap, ni, &interior)?;
        Ok(Self {
            boundary,
            interior,
            imap,
            kii,
            mii,
        })
    }

    /// The LDL^T of K_ii (`None` without interior), which must be positive definite: the
    /// boundary has to remove every rigid-body mode.
    fn interior_factor(&self, system: &FeSystem) -> FeResult<Option<Ldlt>> {
        if self.interior.is_empty() {
            return Ok(None);
        }
        let singular = |j: usize| {
            let d = system.dofs()[self.interior[j]];
            FeError::SingularInterior {
                dof: self.interior[j],
                node: d.node,
                local: d.dof as usize,
            }
        };
        Ldlt::positive_definite(self.kii.as_ref())
            .map(Some)
            .map_err(|e| match e.pivot_index() {
                Some(j) => singular(j),
                None => e.into(),
            })
    }

    /// The fixed-interface modes, solved per decoupled part of the interior (the spans
    /// between interface nodes of a line are independent once the interface is fixed):
    /// `(lambda, shapes, number kept)`, the selection extended or cut to respect clusters.
    fn fixed_interface_modes(
        &self,
        options: &ReductionOptions,
        warnings: &mut Vec<ReductionWarning>,
    ) -> FeResult<(Vec<f64>, Mat<f64>, usize)> {
        let ni = self.interior.len();
        let want = match options.selection {
            ModeSelection::Count(c) => eigen::Want::Count(c.min(ni)),
            ModeSelection::CutoffHz(fc) => {
                if !(fc.is_finite() && fc > 0.0) {
                    return Err(FeError::InvalidInput(InputProblem::Cutoff {
                        cutoff_hz: fc,
                    }));
                }
                eigen::Want::Below(eigen::hz_to_lambda(fc))
            }
        };
        let tol = options.cluster_tolerance;
        let closing =
            matches!(options.selection, ModeSelection::CutoffHz(_)) || options.close_clusters;
        let mut extra = 4usize;
        loop {
            let (lam, phi, wanted) = if ni > 0 {
                eigen::lowest_split(
                    self.kii.as_ref(),
                    self.mii.as_ref(),
                    want,
                    extra,
                    &options.eigen,
                )?
            } else {
                (Vec::new(), Mat::zeros(0, 0), 0)
            };
            let f: Vec<f64> = lam.iter().map(|&l| eigen::lambda_to_hz(l)).collect();
            let mut cut = wanted;
            while cut > 0 && cut < f.len() && f[cut] - f[cut - 1] <= tol * f[cut - 1].abs() {
                cut += 1;
            }
            if cut == f.len() && f.len() < ni && cut > wanted {
                // the cluster may continue beyond what was computed
                extra *= 4;
                continue;
            }
            if let ModeSelection::CutoffHz(fc) = options.selection
                && wanted == 0
            {
                warnings.push(ReductionWarning::NoModesBelowCutoff { cutoff_hz: fc });
            }
            if cut > wanted {
                if closing {
                    warnings.push(ReductionWarning::ClusterClosed {
                        requested: wanted,
                        kept: cut,
                    });
                } else {
                    warnings.push(ReductionWarning::ClusterSplit {
                        kept: wanted,
                        last_kept_hz: f[wanted - 1],
                        first_dropped_hz: f[wanted],
                        count_to_close: cut,
                    });
                    cut = wanted;
                }
            }
            return Ok((lam, phi, cut));
        }
    }

    /// Acceleration correction vectors (x, y, z): the interior static responses to unit
    /// rigid accelerations, M-orthonormalised against the kept modes `phi_n` and each
    /// other; a direction already represented is skipped with a warning.
    fn correction_vectors(
        &self,
        system: &FeSystem,
        kfac: Option<&Ldlt>,
        phi_n: &Mat<f64>,
        warnings: &mut Vec<ReductionWarning>,
    ) -> Vec<faer::Col<f64>> {
        let ni = self.interior.len();
        let mut corr: Vec<faer::Col<f64>> = Vec::new();
        for dir in 0..3 {
            let mut e = [0.0; 3];
            e[dir] = 1.0;
            let fa = system.load_of_acceleration(e);
            let fi = Mat::from_fn(ni, 1, |r, _| fa[self.interior[r]]);
            let Some(f) = kfac else { break };
            let x = f.solve(fi.as_ref());
            let m_norm = |y: faer::ColRef<'_, f64>| {
                let my = sparse::spmm(self.mii.as_ref(), y.as_mat());
                (y.transpose() * my.col(0)).max(0.0).sqrt()
            };
            let norm0 = m_norm(x.col(0));
            let mut y = x.col(0).to_owned();
            for _ in 0..2 {
                let my = sparse::spmm(self.mii.as_ref(), y.as_mat());
                let c = phi_n.transpose() * my.col(0);
                y -= phi_n * &c;
                for z in &corr {
                    let c = z.transpose() * my.col(0);
                    y -= c * z;
                }
            }
            let nrm = m_norm(y.as_ref());
            if norm0 > 0.0 && nrm > 1e-8 * norm0 {
                corr.push(y * (1.0 / nrm));
            } else {
                warnings.push(ReductionWarning::CorrectionSkipped { direction: dir });
            }
        }
        corr
    }

    /// Psi over all `n` DOFs (fixed rows stay zero): the boundary identity, the constraint
    /// modes, the fixed-interface modes and the correction vectors.
    fn basis(
        &self,
        n: usize,
        phi_c: &Mat<f64>,
        phi_n: &Mat<f64>,
        corr: &[faer::Col<f64>],
    ) -> Mat<f64> {
        let (nb, nm) = (self.boundary.len(), phi_n.ncols());
        let nr = nb + nm + corr.len();
        let mut psi = Mat::<f64>::zeros(n, nr);
        for (c, &b) in self.boundary.iter().enumerate() {
            psi[(b, c)] = 1.0;
        }
        for (r, &g) in self.interior.iter().enumerate() {
            for c in 0..nb {
                psi[(g, c)] = phi_c[(r, c)];
            }
            for c in 0..nm {
                psi[(g, nb + c)] = phi_n[(r, c)];
            }
            for (c, y) in corr.iter().enumerate() {
                psi[(g, nb + nm + c)] = y[r];
            }
        }
        psi
    }
}

/// The nonzero entries of each column of a basis (rows ascending), for products that skip
/// its zeros.
struct BasisColumns {
    cols: Vec<(Vec<usize>, Vec<f64>)>,
}

impl BasisColumns {
    fn of(psi: &Mat<f64>) -> Self {
        let cols = (0..psi.ncols())
            .map(|c| {
                let col = psi.col(c);
                (0..psi.nrows())
                    .filter(|&r| col[r] != 0.0)
                    .map(|r| (r, col[r]))
                    .unzip()
            })
            .collect();
        Self { cols }
    }

    /// `Psi^T A Psi` (not symmetrised) for a sparse `A`: each `A psi_j` is gathered into one
    /// dense work vector, then dotted with the columns whose rows reach the rows it touches.
    fn project(&self, a: &sparse::Sparse) -> Mat<f64> {
        let (n, nr) = (a.nrows(), self.cols.len());
        let span = |rows: &[usize]| match (rows.first(), rows.last()) {
            (Some(&lo), Some(&hi)) => (lo, hi),
            _ => (usize::MAX, 0),
        };
        let spans: Vec<(usize, usize)> = self.cols.iter().map(|(r, _)| span(r)).collect();
        let mut y = vec![0.0; n];
        let mut touched: Vec<usize> = Vec::new();
        let mut seen = vec![false; n];
        let mut out = Mat::<f64>::zeros(nr, nr);
        for (j, (rows, vals)) in self.cols.iter().enumerate() {
            for (&r, &v) in rows.iter().zip(vals) {
                let (ri, av) = sparse::col(a.as_ref(), r);
                for (&i, &x) in ri.iter().zip(av) {
                    if !seen[i] {
                        seen[i] = true;
                        touched.push(i);
                    }
                    y[i] += x * v;
                }
            }
            let (lo, hi) = match (touched.iter().min(), touched.iter().max()) {
                (Some(&lo), Some(&hi)) => (lo, hi),
                _ => continue,
            };
            for (i, (ri, vi)) in self.cols.iter().enumerate() {
                if spans[i].0 > hi || spans[i].1 < lo {
                    continue;
                }
                out[(i, j)] = ri.iter().zip(vi).map(|(&r, &v)| v * y[r]).sum();
            }
            for &i in &touched {
                y[i] = 0.0;
                seen[i] = false;
            }
            touched.clear();
        }
        out
    }
}

/// The reduced damping matrix: none, modal on the coordinates beyond the `nb` boundary
/// ones (with their Rayleigh-quotient frequency), or Rayleigh.
fn reduced_damping(
    damping: Damping,
    mass: &Mat<f64>,
    stiffness: &Mat<f64>,
    nb: usize,
) -> FeResult<Mat<f64>> {
    let nr = mass.nrows();
    Ok(match damping {
        Damping::None => Mat::zeros(nr, nr),
        Damping::Modal(z) => {
            if !(z.is_finite() && z >= 0.0) {
                return Err(FeError::InvalidInput(InputProblem::ModalDamping {
                    ratio: z,
                }));
            }
            let mut c = Mat::zeros(nr, nr);
            for j in nb..nr {
                let w = (stiffness[(j, j)] / mass[(j, j)]).max(0.0).sqrt();
                c[(j, j)] = 2.0 * z * w * mass[(j, j)];
            }
            c
        }
        Damping::Rayleigh { alpha, beta } => {
            if !(alpha.is_finite() && beta.is_finite() && alpha >= 0.0 && beta >= 0.0) {
                return Err(FeError::InvalidInput(InputProblem::RayleighDamping {
                    alpha,
                    beta,
                }));
            }
            Mat::from_fn(nr, nr, |i, j| {
                alpha * mass[(i, j)] + beta * stiffness[(i, j)]
            })
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// The projection over the basis's nonzeros equals the dense product Psi^T (A Psi) to
    /// round-off (the sums run in another order: 1e-14 of the largest entry is fair).
    #[test]
    fn sparse_projection_equals_the_dense_product() {
        let n = 9;
        let mut t = Vec::new();
        for i in 0..n {
            t.push(Triplet::new(i, i, 4.0 + i as f64));
            if i + 1 < n {
                t.push(Triplet::new(i, i + 1, -1.0 - 0.1 * i as f64));
                t.push(Triplet::new(i + 1, i, -1.0 - 0.1 * i as f64));
            }
        }
        let a = sparse::Sparse::try_new_from_triplets(n, n, &t).unwrap();
        // columns living on parts of the rows, one empty, one full
        let psi = Mat::from_fn(n, 4, |r, c| match c {
            0 if r < 3 => 1.0 + r as f64,
            1 if (4..7).contains(&r) => (r as f64).sin(),
            2 => 0.0,
            3 => 0.5 - r as f64 * 0.05,
            _ => 0.0,
        });
        let dense = psi.transpose() * sparse::to_dense(a.as_ref()) * &psi;
        let got = BasisColumns::of(&psi).project(&a);
        let scale = dense.norm_max();
        for i in 0..4 {
            for j in 0..4 {
                assert!((got[(i, j)] - dense[(i, j)]).abs() <= 1e-14 * scale);
            }
        }
    }
}
