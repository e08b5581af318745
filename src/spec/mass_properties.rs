//! Mass properties of link geometry: cylinders, tubes, boxes, spheres and closed triangle
//! meshes (STL, OBJ), and their sums.
//!
//! Solid primitives and meshes use parry3d-f64; parry has no hollow cylinder, so the tube is
//! the closed form `m = rho pi (R^2 - r^2) L`, `I_axis = m (R^2 + r^2) / 2`,
//! `I_diam = m (3 (R^2 + r^2) + L^2) / 12`. parry's mesh integral takes the absolute
//! volume, so inside-out or open meshes would pass silently: [`check_closed_mesh`] checks
//! that every edge is shared by exactly two faces with opposite orientations and that the
//! signed volume is positive (outward normals) first.
//!
//! ```
//! use driveline::spec::mass_properties::MassProperties;
//! let c = MassProperties::cylinder(7850.0, 0.1, 0.0, 1.0)?;
//! let m = 7850.0 * std::f64::consts::PI * 0.01;
//! assert!((c.mass - m).abs() < 1e-9 * m);
//! assert!((c.inertia[(2, 2)] - m * 0.01 / 2.0).abs() < 1e-9 * m);
//! # Ok::<(), driveline::spec::mass_properties::GeometryError>(())
//! ```

use nalgebra::{Isometry3, Matrix3, Vector3};
use parry3d_f64::math::Vector as PVec;
use parry3d_f64::shape::{Ball, Cuboid, Cylinder, Shape};
use std::collections::{BTreeMap, HashMap};

/// Vertices (m) and triangles (vertex indices) of a mesh.
pub type TriangleMesh = (Vec<[f64; 3]>, Vec<[usize; 3]>);

/// Mass, centre of mass and inertia about the centre of mass, in one frame's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m).
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass (kg m^2).
    pub inertia: Matrix3<f64>,
}

/// Why geometry has no mass properties.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A dimension or the density is not positive and finite.
    #[error("{0}")]
    BadDimension(String),
    /// The mesh file cannot be read.
    #[error("cannot read mesh '{path}': {reason}")]
    Read {
        /// File.
        path: String,
        /// Why.
        reason: String,
    },
    /// The mesh is not a closed, consistently wound, outward-facing surface.
    #[error("mesh '{path}': {reason}")]
    BadMesh {
        /// File.
        path: String,
        /// What is wrong.
        reason: MeshProblem,
    },
}

fn positive(what: &str, v: f64) -> Result<(), GeometryError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(GeometryError::BadDimension(format!(
            "{what} must be positive and finite, got {v}"
        )))
    }
}

fn from_parry(mp: parry3d_f64::mass_properties::MassProperties) -> MassProperties {
    let c = mp.reconstruct_inertia_matrix().to_cols_array();
    MassProperties {
        mass: mp.mass(),
        com: Vector3::new(mp.local_com.x, mp.local_com.y, mp.local_com.z),
        inertia: Matrix3::from_column_slice(&c),
    }
}

impl MassProperties {
    /// A point-free body: zero mass.
    pub fn zero() -> Self {
        Self {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// Cylinder along z, centred, outer radius `r`, bore radius `r_in` (0 for solid),
    /// length `l`, density `rho`.
    pub fn cylinder(rho: f64, r: f64, r_in: f64, l: f64) -> Result<Self, GeometryError> {
        positive("density", rho)?;
        positive("cylinder radius", r)?;
        positive("cylinder length", l)?;
        if !(r_in.is_finite() && r_in >= 0.0 && r_in < r) {
            return Err(GeometryError::BadDimension(format!(
                "cylinder inner radius must be in [0, radius = {r}), got {r_in}"
            )));
        }
        if r_in == 0.0 {
            // parry's cylinder is along y: rotate its inertia to z (swap y and z)
            let p = from_parry(Cylinder::new(l / 2.0, r).mass_properties(rho));
            let mut j = p.inertia;
            j.swap_rows(1, 2);
            j.swap_columns(1, 2);
            return Ok(Self {
                mass: p.mass,
                com: Vector3::zeros(),
                inertia: j,
            });
        }
        let s = r * r + r_in * r_in;
        let m = rho * std::f64::consts::PI * (r * r - r_in * r_in) * l;
        let d = m * (3.0 * s + l * l) / 12.0;
        Ok(Self {
            mass: m,
            com: Vector3::zeros(),
            inertia: Matrix3::from_diagonal(&Vector3::new(d, d, m * s / 2.0)),
        })
    }

    /// Box centred on its frame with edge lengths `size`.
    pub fn cuboid(rho: f64, size: [f64; 3]) -> Result<Self, GeometryError> {
        positive("density", rho)?;
        for s in size {
            positive("box size", s)?;
        }
        let half = PVec::new(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0);
        Ok(from_parry(Cuboid::new(half).mass_properties(rho)))
    }

    /// Sphere of radius `r` centred on its frame.
    pub fn sphere(rho: f64, r: f64) -> Result<Self, GeometryError> {
        positive("density", rho)?;
        positive("sphere radius", r)?;
        Ok(from_parry(Ball::new(r).mass_properties(rho)))
    }

    /// A closed, outward-wound triangle mesh (checked with [`check_closed_mesh`]); `name`
    /// is used in messages.
    pub fn mesh(
        rho: f64,
        name: &str,
        vertices: &[[f64; 3]],
        triangles: &[[usize; 3]],
    ) -> Result<Self, GeometryError> {
        positive("density", rho)?;
        check_closed_mesh(vertices, triangles).map_err(|reason| GeometryError::BadMesh {
            path: name.into(),
            reason,
        })?;
        let v: Vec<PVec> = vertices
            .iter()
            .map(|p| PVec::new(p[0], p[1], p[2]))
            .collect();
        let idx: Vec<[u32; 3]> = triangles
            .iter()
            .map(|t| [t[0] as u32, t[1] as u32, t[2] as u32])
            .collect();
        Ok(from_parry(
            parry3d_f64::mass_properties::MassProperties::from_trimesh(rho, &v, &idx),
        ))
    }

    /// The same body seen from a parent frame in which this frame sits at `pose`.
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Self {
        let r = pose.rotation.to_rotation_matrix();
        Self {
            mass: self.mass,
            com: (pose * nalgebra::Point3::from(self.com)).coords,
            inertia: r.matrix() * self.inertia * r.matrix().transpose(),
        }
    }

    /// The sum of several bodies (parallel-axis theorem), all in one frame.
    pub fn sum(parts: &[MassProperties]) -> Self {
        let mass: f64 = parts.iter().map(|p| p.mass).sum();
        if mass <= 0.0 {
            return Self::zero();
        }
        let com = parts.iter().map(|p| p.com * p.mass).sum::<Vector3<f64>>() / mass;
        let mut inertia = Matrix3::zeros();
        for p in parts {
            let d = p.com - com;
            inertia +=
                p.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * p.mass;
        }
        Self { mass, com, inertia }
    }
}

/// Why a triangle mesh does not bound a solid with outward normals.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshProblem {
    /// No triangles at all.
    #[error("has no triangles")]
    Empty,
    /// A vertex coordinate is NaN or infinite.
    #[error("has a non-finite vertex coordinate")]
    NonFiniteVertex,
    /// A triangle refers to a vertex index past the end.
    #[error("triangle {triangle} refers to a vertex that does not exist")]
    MissingVertex {
        /// The triangle.
        triangle: usize,
    },
    /// A triangle repeats a vertex.
    #[error("triangle {triangle} is degenerate (repeated vertex)")]
    Degenerate {
        /// The triangle.
        triangle: usize,
    },
    /// A directed edge is used by two faces.
    #[error(
        "edge {from}-{to} is used twice in the same direction: the faces are not consistently wound (or the surface is not a manifold)"
    )]
    Inconsistent {
        /// First vertex.
        from: usize,
        /// Second vertex.
        to: usize,
    },
    /// An edge belongs to one face only.
    #[error("edge {from}-{to} belongs to only one face: the surface is not closed")]
    Open {
        /// First vertex.
        from: usize,
        /// Second vertex.
        to: usize,
    },
    /// The signed volume is not positive.
    #[error(
        "signed volume {volume:.6e} m^3 is not positive: the faces are wound inward (normals must point out)"
    )]
    Inward {
        /// The signed volume (m^3).
        volume: f64,
    },
}

/// Check that a triangle mesh bounds a solid with outward normals: no degenerate or
/// out-of-range triangles, every directed edge used once and its reverse used once (closed
/// and consistently wound), and a positive signed volume. Edges are checked in order, so
/// the edge named is the same on every run.
pub fn check_closed_mesh(
    vertices: &[[f64; 3]],
    triangles: &[[usize; 3]],
) -> Result<(), MeshProblem> {
    if triangles.is_empty() {
        return Err(MeshProblem::Empty);
    }
    if vertices.iter().flatten().any(|v| !v.is_finite()) {
        return Err(MeshProblem::NonFiniteVertex);
    }
    let mut edges: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    for (k, t) in triangles.iter().enumerate() {
        if t.iter().any(|&i| i >= vertices.len()) {
            return Err(MeshProblem::MissingVertex { triangle: k });
        }
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(MeshProblem::Degenerate { triangle: k });
        }
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            *edges.entry((a, b)).or_insert(0) += 1;
        }
    }
    for (&(from, to), &n) in &edges {
        if n > 1 {
            return Err(MeshProblem::Inconsistent { from, to });
        }
        if !edges.contains_key(&(to, from)) {
            return Err(MeshProblem::Open { from, to });
        }
    }
    let p = |i: usize| Vector3::from(vertices[i]);
    let volume: f64 = triangles
        .iter()
        .map(|t| p(t[0]).dot(&p(t[1]).cross(&p(t[2]))) / 6.0)
        .sum();
    if volume.is_nan() || volume <= 0.0 {
        return Err(MeshProblem::Inward { volume });
    }
    Ok(())
}

/// Merge vertices with bit-identical coordinates (OBJ files may repeat a position with
/// different normals or texture coordinates), so that shared edges are recognised.
pub fn weld(v: Vec<[f64; 3]>, t: Vec<[usize; 3]>) -> TriangleMesh {
    let mut index: HashMap<[u64; 3], usize> = HashMap::new();
    let mut out = Vec::new();
    let map: Vec<usize> = v
        .iter()
        .map(|p| {
            *index.entry(p.map(f64::to_bits)).or_insert_with(|| {
                out.push(*p);
                out.len() - 1
            })
        })
        .collect();
    let t = t
        .iter()
        .map(|f| f.map(|i| map.get(i).copied().unwrap_or(usize::MAX)))
        .collect();
    (out, t)
}
