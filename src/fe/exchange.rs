//! Export and import of whole models (full or reduced) as Matrix Market text plus a DOF
//! map (formats in [`super::matrix_market`]); `io::matrix_market` reads and writes the
//! files.

use super::dof_map::{format_dof_map, format_map, parse_dof_map};
use super::error::{FeError, FeResult};
use super::matrix_market::{Symmetry, format_dense, format_sparse, parse_matrix, perr};
use super::reduced::{Basis, InterfaceNode, ReducedModel};
use super::system::{DofId, FeNode, FeSystem};
use faer::Mat;
use std::path::Path;

/// The text of an exported model: Matrix Market K and M, G (if any), and the DOF map.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExportedText {
    /// Stiffness.
    pub k: String,
    /// Mass.
    pub m: String,
    /// Gyroscopic (per unit spin), if any.
    pub g: Option<String>,
    /// DOF map.
    pub dofs: String,
}

/// A text to import and the name that labels its errors (usually its file).
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The text.
    pub text: &'a str,
    /// Where it comes from.
    pub label: &'a Path,
}

/// Exports a full system: K and M symmetric, G skew-symmetric, and the DOF map.
pub fn export_system(system: &FeSystem) -> FeResult<ExportedText> {
    Ok(ExportedText {
        k: format_sparse(
            system.k(),
            Symmetry::Symmetric,
            "stiffness K (driveline fe)",
        )?,
        m: format_sparse(system.m(), Symmetry::Symmetric, "mass M (driveline fe)")?,
        g: system
            .g()
            .map(|g| {
                format_sparse(
                    g,
                    Symmetry::SkewSymmetric,
                    "gyroscopic G per unit spin (driveline fe)",
                )
            })
            .transpose()?,
        dofs: format_dof_map(system)?,
    })
}

/// Imports a full model: K, M (and optionally G) files and a DOF map without `modal` rows.
/// No DOF is fixed and gravity is zero; set them with [`FeSystem::fix`] and
/// [`FeSystem::set_gravity`]. The result can be analysed and reduced like a native model
/// (section forces are not available: there are no beam elements).
pub fn import_system(
    k: Source<'_>,
    m: Source<'_>,
    g: Option<Source<'_>>,
    dof_map: Source<'_>,
) -> FeResult<FeSystem> {
    let map = parse_dof_map(dof_map.text, dof_map.label)?;
    let dofs: Vec<DofId> = map
        .rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            r.ok_or_else(|| {
                perr(
                    dof_map.label,
                    0,
                    format!(
                        "row {} is 'modal': a full model has physical DOFs only",
                        i + 1
                    ),
                )
            })
        })
        .collect::<FeResult<_>>()?;
    let ks = parse_matrix(k.text, k.label)?.to_sparse()?;
    let ms = parse_matrix(m.text, m.label)?.to_sparse()?;
    let gs = match g {
        Some(g) => Some(parse_matrix(g.text, g.label)?.to_sparse()?),
        None => None,
    };
    let n = dofs.len();
    FeSystem::from_parts(
        ks,
        ms,
        gs,
        map.nodes,
        dofs,
        vec![false; n],
        [0.0; 3],
        Vec::new(),
    )
}

/// Exports a reduced model: dense M_r, K_r (symmetric), G_r (skew) in array format and a
/// DOF map (boundary rows with node ids, `modal` for the other coordinates).
pub fn export_reduced(reduced: &ReducedModel) -> FeResult<ExportedText> {
    if reduced.basis() != Basis::CraigBampton {
        return Err(FeError::NotAvailable(
            "export of an orthonormalised basis (its coordinates are not interface DOFs)".into(),
        ));
    }
    let k = format_dense(
        reduced.stiffness(),
        Symmetry::Symmetric,
        "reduced stiffness (Craig-Bampton)",
        "K",
    )?;
    let m = format_dense(
        reduced.mass(),
        Symmetry::Symmetric,
        "reduced mass (Craig-Bampton)",
        "M",
    )?;
    let g = format_dense(
        reduced.gyroscopic(),
        Symmetry::SkewSymmetric,
        "reduced gyroscopic per unit spin",
        "G",
    )?;
    let mut nodes = Vec::new();
    let mut rows = vec![None; reduced.n()];
    for (k, i) in reduced.interfaces().iter().enumerate() {
        nodes.push(FeNode {
            id: i.node as i64,
            name: i.name.clone(),
            position: i.position,
        });
        for (c, &d) in i.coordinates.iter().zip(&i.local_dofs) {
            rows[*c] = Some(DofId { node: k, dof: d });
        }
    }
    Ok(ExportedText {
        k,
        m,
        g: Some(g),
        dofs: format_map(&nodes, &rows)?,
    })
}

/// Imports an already reduced model (e.g. Craig-Bampton matrices from another code): K, M,
/// optional G, and a DOF map whose physical rows are the interface DOFs and whose `modal`
/// rows are the other coordinates. Coordinates are reordered to the contract order
/// (interface DOFs grouped by node in order of appearance, then modal). There is no basis,
/// so `recover` and section forces are not available; gravity load is zero.
pub fn import_reduced(
    k: Source<'_>,
    m: Source<'_>,
    g: Option<Source<'_>>,
    dof_map: Source<'_>,
) -> FeResult<ReducedModel> {
    let map = parse_dof_map(dof_map.text, dof_map.label)?;
    let n = map.rows.len();
    let read = |s: Source<'_>| -> FeResult<Mat<f64>> {
        let d = parse_matrix(s.text, s.label)?;
        if d.nrows != n || d.ncols != n {
            return Err(FeError::BadMatrix {
                name: s.label.display().to_string(),
                reason: format!("is {}x{}, the DOF map has {n} rows", d.nrows, d.ncols),
            });
        }
        Ok(d.to_dense())
    };
    let (kd, md) = (read(k)?, read(m)?);
    let gd = match g {
        Some(g) => read(g)?,
        None => Mat::zeros(n, n),
    };
    // new order: boundary rows grouped by node (first appearance), then modal rows
    let mut order = Vec::with_capacity(n);
    let mut node_order: Vec<usize> = Vec::new();
    for r in map.rows.iter().flatten() {
        if !node_order.contains(&r.node) {
            node_order.push(r.node);
        }
    }
    let mut interfaces = Vec::new();
    for &node in &node_order {
        let mut rows: Vec<(u8, usize)> = map
            .rows
            .iter()
            .enumerate()
            .filter_map(|(i, r)| r.filter(|d| d.node == node).map(|d| (d.dof, i)))
            .collect();
        rows.sort();
        let start = order.len();
        order.extend(rows.iter().map(|&(_, i)| i));
        let nd = &map.nodes[node];
        interfaces.push(InterfaceNode {
            node,
            name: nd.name.clone(),
            position: nd.position,
            local_dofs: rows.iter().map(|&(d, _)| d).collect(),
            full_dofs: Vec::new(),
            coordinates: (start..order.len()).collect(),
        });
    }
    let nb = order.len();
    order.extend((0..n).filter(|&i| map.rows[i].is_none()));
    let perm = |a: &Mat<f64>| Mat::from_fn(n, n, |i, j| a[(order[i], order[j])]);
    let (kr, mr, gr) = (perm(&kd), perm(&md), perm(&gd));
    for (name, a, s) in [("K", &kr, 1.0), ("M", &mr, 1.0), ("G", &gr, -1.0)] {
        let sc = a.norm_max().max(f64::MIN_POSITIVE);
        if (0..n).any(|j| (0..n).any(|i| (a[(i, j)] - s * a[(j, i)]).abs() > 1e-10 * sc)) {
            return Err(FeError::BadMatrix {
                name: name.into(),
                reason: "imported reduced matrix lacks the required (skew-)symmetry".into(),
            });
        }
    }
    Ok(ReducedModel {
        mass: mr,
        stiffness: kr,
        gyroscopic: gr,
        damping: Mat::zeros(n, n),
        gravity_load: vec![0.0; n],
        interfaces,
        n_boundary: nb,
        n_modes: n - nb,
        n_correction: 0,
        fixed_interface_hz: Vec::new(),
        next_fixed_interface_hz: None,
        basis: Basis::CraigBampton,
        psi: None,
        system: None,
        positions: map.nodes.iter().map(|n| n.position).collect(),
        warnings: Vec::new(),
    })
}
