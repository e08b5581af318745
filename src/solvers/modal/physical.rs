//! Mode shapes in physical coordinates: the rigid-body DOFs of every body and the flexible
//! bodies recovered at their FE nodes through the Craig-Bampton basis (`u = Psi q`,
//! Craig & Bampton, AIAA J. 6 (1968)), with the stations of their bearings, interfaces and
//! point masses; and the direction split of a flexible body's mass that the motion shares
//! of [`super::MotionShares`] use.

use super::{C64, Mode};
use crate::solvers::linearize::{LinearError, LinearModel};
use crate::spec::{FlexModelSpec, InterfaceConnection, ModelSpec, SupportKind};
use faer::Mat;
use serde::{Deserialize, Serialize};

/// What a station marked on a line's shape is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StationKind {
    /// A bearing support (lateral, or lateral and axial).
    Bearing,
    /// An interface rigidly joined to a body (a flange).
    Flange,
    /// An interface joined to a body through a bushing (a coupling).
    Coupling,
    /// An interface to a body that carries a propeller load.
    Propeller,
    /// A lumped mass on the line.
    Mass,
}

/// A marked station of a line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Station {
    /// The support's, interface's or point mass's name (an interface's body in brackets).
    pub name: String,
    /// What it is.
    pub kind: StationKind,
    /// Station along the line from its origin (m).
    pub station_m: f64,
}

/// One flexible body's shape at its FE nodes (sorted by station). Complex amplitudes of
/// the unit-modal-mass shape: translations (m) and rotations (rad) in global axes, the line
/// running along global x, so `rx` is torsion, `ux` axial, the rest lateral.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineShape {
    /// The flexible body.
    pub name: String,
    /// Station of each FE node along the line (m).
    pub station_m: Vec<f64>,
    /// Global x of each FE node (m).
    pub x_m: Vec<f64>,
    /// `[ux, uy, uz, rx, ry, rz]` at each node, `[re, im]` pairs in JSON.
    #[serde(with = "dof6_serde")]
    pub dofs: Vec<[C64; 6]>,
    /// Bearings, interfaces and masses on the line.
    pub stations: Vec<Station>,
}

/// One rigid body's (node's) shape: `[x, y, z, rx, ry, rz]` in global axes (m, rad).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BodyShape {
    /// Body name.
    pub name: String,
    /// Complex amplitudes, `[re, im]` pairs in JSON.
    #[serde(with = "super::complex_serde::vec")]
    pub dofs: Vec<C64>,
}

/// A mode's shape in physical coordinates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeShape {
    /// Rigid bodies, in model order.
    pub bodies: Vec<BodyShape>,
    /// Flexible bodies recovered at their FE nodes.
    pub lines: Vec<LineShape>,
    /// Flexible bodies whose shape cannot be recovered, with the reason.
    pub not_recovered: Vec<(String, String)>,
}

/// What the shape recovery of one flexible body needs.
struct LineMap {
    name: String,
    /// First DOF of its linear node in the model.
    first: usize,
    /// Psi restricted to one DOF per (node, local dof): `rows[node][d]` row of Psi.
    psi: Mat<f64>,
    rows: Vec<[Option<usize>; 6]>,
    station_m: Vec<f64>,
    x_m: Vec<f64>,
    stations: Vec<Station>,
    /// `Psi_d^T M_fe Psi` for d = axial, torsional, lateral (they sum to `Psi^T M Psi`).
    dir_mass: [Mat<f64>; 3],
}

/// The physical-coordinate map of a linearised scenario: build once, then
/// [`ShapeMap::shape`] of any of its modes. Also gives the modal analysis the direction
/// split of the flexible bodies' kinetic energy ([`super::ModalOptions::modes_mapped`]).
pub struct ShapeMap {
    lines: Vec<LineMap>,
    not_recovered: Vec<(String, String)>,
}

impl ShapeMap {
    /// The map of `lin`, linearised from the model compiled from `spec`.
    pub fn new(spec: &ModelSpec, lin: &LinearModel) -> Result<Self, LinearError> {
        let mut lines = Vec::new();
        let mut not_recovered = Vec::new();
        let propeller_bodies: Vec<&str> = spec
            .loads
            .iter()
            .filter(|l| l.type_name() == "propeller")
            .map(|l| l.body.as_str())
            .collect();
        for f in &spec.flexible_bodies {
            let (red, dir) = crate::spec::flexible_body_reduction(spec, f)
                .map_err(|e| LinearError::InvalidInput(e.to_string()))?;
            let node = lin
                .nodes()
                .iter()
                .find(|n| n.name == f.name && !n.rigid && n.n_dof == red.n());
            let Some(node) = node else {
                not_recovered.push((
                    f.name.clone(),
                    "the linear model has no node with its reduced coordinates".into(),
                ));
                continue;
            };
            let (Some(psi), Some(sys)) = (red.psi(), red.system()) else {
                not_recovered.push((
                    f.name.clone(),
                    "the reduced model keeps no basis to recover from".into(),
                ));
                continue;
            };
            let origin = f.origin.xyz[0];
            let n_nodes = sys.nodes().len();
            let mut rows = vec![[None; 6]; n_nodes];
            for (r, d) in sys.dofs().iter().enumerate() {
                if d.node < n_nodes && d.dof < 6 {
                    rows[d.node][d.dof as usize] = Some(r);
                }
            }
            // nodes with a position, sorted by station
            let mut order: Vec<(usize, f64)> = sys
                .nodes()
                .iter()
                .enumerate()
                .filter_map(|(i, n)| n.position.map(|p| (i, p[0])))
                .collect();
            order.sort_by(|a, b| ((a.1 - origin) * dir).total_cmp(&((b.1 - origin) * dir)));
            let x_m: Vec<f64> = order.iter().map(|o| o.1).collect();
            let station_m: Vec<f64> = x_m.iter().map(|x| (x - origin) * dir).collect();
            let rows: Vec<[Option<usize>; 6]> = order.iter().map(|o| rows[o.0]).collect();
            // direction masks of the FE DOFs: 0 axial (ux), 1 torsional (rx), 2 lateral
            let dir_of = |d: u8| match d {
                0 => 0,
                3 => 1,
                _ => 2,
            };
            let m_psi = crate::math::sparse::spmm(sys.m().as_ref(), psi.as_ref());
            let n = red.n();
            let dir_mass = [0, 1, 2].map(|k| {
                let mut a = Mat::<f64>::zeros(n, n);
                for (r, d) in sys.dofs().iter().enumerate() {
                    if dir_of(d.dof) != k {
                        continue;
                    }
                    for j in 0..n {
                        let mj = m_psi[(r, j)];
                        if mj == 0.0 {
                            continue;
                        }
                        for i in 0..n {
                            a[(i, j)] += psi[(r, i)] * mj;
                        }
                    }
                }
                a
            });
            let mut stations: Vec<Station> = f
                .supports
                .iter()
                .map(|s| Station {
                    name: match s.kind {
                        SupportKind::Lateral => s.name.clone(),
                        SupportKind::LateralAxial => format!("{} (thrust)", s.name),
                    },
                    kind: StationKind::Bearing,
                    station_m: s.station,
                })
                .collect();
            stations.extend(f.interfaces.iter().map(|i| Station {
                name: format!("{} ({})", i.name, i.body),
                kind: if propeller_bodies.contains(&i.body.as_str()) {
                    StationKind::Propeller
                } else {
                    match i.connection {
                        InterfaceConnection::Fixed => StationKind::Flange,
                        InterfaceConnection::Bushing { .. } => StationKind::Coupling,
                    }
                },
                station_m: i.station,
            }));
            if let FlexModelSpec::BeamLine { point_masses, .. } = &f.model {
                stations.extend(point_masses.iter().map(|p| Station {
                    name: p.name.clone(),
                    kind: StationKind::Mass,
                    station_m: p.station,
                }));
            }
            lines.push(LineMap {
                name: f.name.clone(),
                first: node.first_dof,
                psi: psi.clone(),
                rows,
                station_m,
                x_m,
                stations,
                dir_mass,
            });
        }
        Ok(Self {
            lines,
            not_recovered,
        })
    }

    /// A map without flexible bodies (shapes of rigid bodies only; flexible coordinates
    /// then count as "other" motion).
    pub fn rigid_only() -> Self {
        Self {
            lines: Vec::new(),
            not_recovered: Vec::new(),
        }
    }

    /// The physical shape of `mode` (a mode of `lin`).
    pub fn shape(&self, lin: &LinearModel, mode: &Mode) -> ModeShape {
        self.shape_of(lin, &mode.shape)
    }

    /// The physical shape of a DOF vector `phi` of `lin`.
    pub fn shape_of(&self, lin: &LinearModel, phi: &[C64]) -> ModeShape {
        let bodies = lin
            .nodes()
            .iter()
            .filter(|n| n.rigid)
            .map(|n| BodyShape {
                name: n.name.clone(),
                dofs: phi[n.first_dof..n.first_dof + 6].to_vec(),
            })
            .collect();
        let lines = self
            .lines
            .iter()
            .map(|l| {
                let q = &phi[l.first..l.first + l.psi.ncols()];
                let at = |r: Option<usize>| -> C64 {
                    r.map_or(C64::new(0.0, 0.0), |r| {
                        (0..q.len()).map(|c| q[c] * l.psi[(r, c)]).sum()
                    })
                };
                LineShape {
                    name: l.name.clone(),
                    station_m: l.station_m.clone(),
                    x_m: l.x_m.clone(),
                    dofs: l.rows.iter().map(|r| r.map(at)).collect(),
                    stations: l.stations.clone(),
                }
            })
            .collect();
        ModeShape {
            bodies,
            lines,
            not_recovered: self.not_recovered.clone(),
        }
    }

    /// Kinetic-energy split `[axial, torsional, lateral]` of the linear node starting at
    /// DOF `first` for velocity amplitudes `dv` (`Re(dv^H Psi_d^T M Psi dv)`), if it is a
    /// mapped flexible body.
    pub(crate) fn split(&self, first: usize, dv: &[C64]) -> Option<[f64; 3]> {
        let l = self.lines.iter().find(|l| l.first == first)?;
        let n = l.psi.ncols();
        let v = &dv[first..first + n];
        Some(l.dir_mass.each_ref().map(|a| {
            let mut s = 0.0;
            for j in 0..n {
                for i in 0..n {
                    s += a[(i, j)] * (v[i].conj() * v[j]).re;
                }
            }
            s
        }))
    }
}

/// The modal assurance criterion `|a^H b|^2 / ((a^H a)(b^H b))` (Allemang & Brown 1982),
/// unweighted, of two complex vectors (0 when either vanishes).
pub fn mac_vectors(a: &[C64], b: &[C64]) -> f64 {
    let ab: C64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let bb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if aa > 0.0 && bb > 0.0 {
        ab.norm_sqr() / (aa * bb)
    } else {
        0.0
    }
}

/// Serde of `[C64; 6]` rows as arrays of `[re, im]`.
mod dof6_serde {
    use super::C64;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &[[C64; 6]], s: S) -> Result<S::Ok, S::Error> {
        v.iter()
            .map(|r| r.map(|c| [c.re, c.im]))
            .collect::<Vec<_>>()
            .serialize(s)
    }
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[C64; 6]>, D::Error> {
        let v = Vec::<[[f64; 2]; 6]>::deserialize(d)?;
        Ok(v.into_iter()
            .map(|r| r.map(|[re, im]| C64::new(re, im)))
            .collect())
    }
}
