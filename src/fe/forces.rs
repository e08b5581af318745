//! Recovery of beam section forces and stresses from nodal displacements.
//!
//! For each element the end forces follow from its own equilibrium,
//! f_e = K_e u_e + M_e (a_e - g_e) (local frame; a the nodal accelerations, g the rigid
//! gravity field, both optional), which includes the fixed-end effect of the distributed
//! weight and inertia. Internal resultants use the positive-face convention: at end 1 the
//! section force is -f_e[0..6], at end 2 +f_e[6..12].

use super::error::{FeError, FeResult, InputProblem};
use super::section::Section;
use super::system::{BeamRecovery, FeSystem};
use nalgebra::SVector;

/// Section force resultants in the element's local frame (N, N m).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct SectionForces {
    /// Axial force N (tension positive).
    pub n: f64,
    /// Shear force along local y.
    pub vy: f64,
    /// Shear force along local z.
    pub vz: f64,
    /// Torque T about local x.
    pub t: f64,
    /// Bending moment about local y.
    pub my: f64,
    /// Bending moment about local z.
    pub mz: f64,
}

/// Stresses at the outer fibre (Pa).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Stresses {
    /// Axial stress N / A.
    pub axial: f64,
    /// Maximum bending stress: circle sqrt(My^2 + Mz^2) r_o / I; general section
    /// |My| z_max / Iy + |Mz| y_max / Iz (an upper bound).
    pub bending: f64,
    /// Maximum torsional shear stress |T| / W_t (W_t = J / r_o for circles).
    pub torsion: f64,
    /// Von Mises stress sqrt((|axial| + bending)^2 + 3 torsion^2) at the outer fibre (exact
    /// for circular sections, where both maxima coincide; conservative otherwise). Transverse
    /// shear stress (zero at the outer fibre of a circle) is not included.
    pub von_mises: f64,
}

/// Section result at one end of one element.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SectionResult {
    /// Node index.
    pub node: usize,
    /// Element index.
    pub element: usize,
    /// 1 or 2: which end of the element the node is.
    pub end: u8,
    /// Resultants.
    pub forces: SectionForces,
    /// Stresses.
    pub stresses: Stresses,
}

/// Stresses of a section under given resultants.
pub fn stresses(section: &Section, f: &SectionForces) -> Stresses {
    let axial = f.n / section.area();
    let (ymax, zmax) = section.max_fibre();
    let bending = if section.is_circular() {
        (f.my * f.my + f.mz * f.mz).sqrt() * ymax / section.iy()
    } else {
        f.my.abs() * zmax / section.iy() + f.mz.abs() * ymax / section.iz()
    };
    let torsion = f.t.abs() / section.torsion_modulus();
    let s = axial.abs() + bending;
    Stresses {
        axial,
        bending,
        torsion,
        von_mises: (s * s + 3.0 * torsion * torsion).sqrt(),
    }
}

/// Section forces and stresses at both ends of every beam element, ordered by node, then
/// element (an interior node of a line appears twice: the jump between the two entries is
/// the nodal load, e.g. a bearing reaction). `u` (and `acceleration`, if given) are full
/// system vectors; `gravity` includes the system's gravity field.
pub fn section_forces(
    system: &FeSystem,
    u: &[f64],
    acceleration: Option<&[f64]>,
    gravity: bool,
) -> FeResult<Vec<SectionResult>> {
    if !system.has_beams() {
        return Err(FeError::NotAvailable(
            "section forces need beam elements (imported matrices have none)".into(),
        ));
    }
    let n = system.n_dofs();
    if u.len() != n || acceleration.is_some_and(|a| a.len() != n) {
        return Err(FeError::InvalidInput(InputProblem::ResponseLength {
            dofs: n,
        }));
    }
    let g = system.gravity();
    let mut out = Vec::with_capacity(2 * system.beams.len());
    for b in &system.beams {
        let f = end_forces(
            system,
            b,
            u,
            acceleration,
            if gravity { Some(g) } else { None },
        );
        for (end, node, sign, off) in [(1u8, b.node1, -1.0, 0usize), (2, b.node2, 1.0, 6)] {
            let forces = SectionForces {
                n: sign * f[off],
                vy: sign * f[off + 1],
                vz: sign * f[off + 2],
                t: sign * f[off + 3],
                my: sign * f[off + 4],
                mz: sign * f[off + 5],
            };
            out.push(SectionResult {
                node,
                element: b.element,
                end,
                forces,
                stresses: stresses(&b.section, &forces),
            });
        }
    }
    out.sort_by_key(|r| (r.node, r.element));
    Ok(out)
}

fn end_forces(
    system: &FeSystem,
    b: &BeamRecovery,
    u: &[f64],
    acc: Option<&[f64]>,
    gravity: Option<[f64; 3]>,
) -> SVector<f64, 12> {
    // element vector in local frame from a per-(node, local dof) value function
    let gather = |value: &dyn Fn(usize, usize) -> f64| -> SVector<f64, 12> {
        let mut x = SVector::<f64, 12>::zeros();
        for blk in 0..4 {
            let node = if blk < 2 { b.node1 } else { b.node2 };
            let off = 3 * (blk % 2);
            let gv = nalgebra::Vector3::from_fn(|i, _| value(node, off + i));
            x.fixed_rows_mut::<3>(3 * blk).copy_from(&(b.rotation * gv));
        }
        x
    };
    let from = |v: &[f64], node: usize, l: usize| system.dof_index(node, l).map_or(0.0, |j| v[j]);
    let mut f = b.k_local * gather(&|n, l| from(u, n, l));
    let mut a = SVector::<f64, 12>::zeros();
    if let Some(acc) = acc {
        a += gather(&|n, l| from(acc, n, l));
    }
    if let Some(g) = gravity {
        a -= gather(&|_, l| if l < 3 { g[l] } else { 0.0 });
    }
    if a.iter().any(|&x| x != 0.0) {
        f += b.m_local * a;
    }
    f
}
