//! Two-node 3D Timoshenko beam element (Euler-Bernoulli as the limit of no shear
//! deformation): local stiffness, consistent mass with rotary inertia, gyroscopic matrix,
//! and the local frame.
//!
//! Local DOF order: node 1 `[ux, uy, uz, rx, ry, rz]`, then node 2, local x from node 1 to
//! node 2. Bending in the local x-y plane uses (uy, rz) and Iz; bending in the x-z plane
//! uses (uz, ry) and Iy; for Euler-Bernoulli rz = duy/dx and ry = -duz/dx.
//!
//! Sources:
//! - stiffness: J. S. Przemieniecki, *Theory of Matrix Structural Analysis*, McGraw-Hill
//!   (1968), eq. (5.116), with the shear parameter phi = 12 E I / (k G A L^2);
//! - mass and gyroscopic matrices: integrals of the exact Timoshenko interpolation of
//!   Z. Friedman, J. B. Kosmatka, "An improved two-node Timoshenko beam finite element",
//!   Comput. Struct. 47 (1993) 473-481, eqs. (14)-(15); the same interpolation gives the
//!   translational, rotary and gyroscopic matrices of H. D. Nelson, "A finite rotating shaft
//!   element using Timoshenko beam theory", J. Mech. Des. 102 (1980) 793-803 (Euler-Bernoulli
//!   limit: Nelson & McVaugh, J. Eng. Ind. 98 (1976) 593-600). The integrals are evaluated by
//!   5-point Gauss quadrature, which is exact for these degree-6 polynomials.

use super::error::{FeError, FeResult, InputProblem};
use super::material::Material;
use super::section::Section;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// 12x12 element matrix.
pub type Mat12 = SMatrix<f64, 12, 12>;

/// Shear deformation model of a beam element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, Default)]
pub enum ShearModel {
    /// Timoshenko beam: shear deformation with the section's shear coefficients.
    #[default]
    Timoshenko,
    /// Euler-Bernoulli beam: no shear deformation (phi = 0, infinite shear area).
    EulerBernoulli,
}

/// Shear parameters (phi_y, phi_z) = 12 E I / (k G A L^2) for bending in the local x-y
/// plane (Iz, ky) and in the x-z plane (Iy, kz). Zero for Euler-Bernoulli.
pub fn shear_parameters(
    length: f64,
    section: &Section,
    material: &Material,
    shear: ShearModel,
) -> FeResult<(f64, f64)> {
    match shear {
        ShearModel::EulerBernoulli => Ok((0.0, 0.0)),
        ShearModel::Timoshenko => {
            let (ky, kz) = section.shear_coefficients(material)?;
            let c = 12.0 * material.e() / (material.g() * section.area() * length * length);
            Ok((c * section.iz() / ky, c * section.iy() / kz))
        }
    }
}

fn check_length(length: f64) -> FeResult<()> {
    if length.is_finite() && length > 0.0 {
        Ok(())
    } else {
        Err(FeError::InvalidInput(InputProblem::BeamLength { length }))
    }
}

/// Local 12x12 stiffness of a straight 2-node beam (Przemieniecki 1968, eq. 5.116).
///
/// Local frame: x along the beam from node 1 to node 2; DOF order `[ux, uy, uz, rx, ry, rz]`
/// per node. This is the contract function for the quill-shaft element. The length must be
/// positive and finite (a `Section` and a `Material` are valid by construction); otherwise
/// the result is non-finite: use [`try_beam_local_stiffness`] for a checked call. A circular
/// section whose material has an E/G ratio outside the Cowper range falls back to
/// Euler-Bernoulli (the checked variant reports it instead).
pub fn beam_local_stiffness(
    length: f64,
    section: &Section,
    material: &Material,
    shear: ShearModel,
) -> SMatrix<f64, 12, 12> {
    let (py, pz) = shear_parameters(length, section, material, shear).unwrap_or((0.0, 0.0));
    stiffness_with_phi(length, section, material, py, pz)
}

/// Checked [`beam_local_stiffness`]: errors on a non-positive length or invalid shear data.
pub fn try_beam_local_stiffness(
    length: f64,
    section: &Section,
    material: &Material,
    shear: ShearModel,
) -> FeResult<Mat12> {
    check_length(length)?;
    let (py, pz) = shear_parameters(length, section, material, shear)?;
    Ok(stiffness_with_phi(length, section, material, py, pz))
}

fn stiffness_with_phi(l: f64, s: &Section, m: &Material, py: f64, pz: f64) -> Mat12 {
    let mut k = Mat12::zeros();
    let ea = m.e() * s.area() / l;
    let gj = m.g() * s.j() / l;
    // axial and torsion
    set_sym(&mut k, 0, 0, ea);
    set_sym(&mut k, 6, 6, ea);
    set_sym(&mut k, 0, 6, -ea);
    set_sym(&mut k, 3, 3, gj);
    set_sym(&mut k, 9, 9, gj);
    set_sym(&mut k, 3, 9, -gj);
    // bending in x-y: (uy, rz) = (1, 5), (7, 11)
    let a = m.e() * s.iz() / ((1.0 + py) * l.powi(3));
    set_sym(&mut k, 1, 1, 12.0 * a);
    set_sym(&mut k, 1, 5, 6.0 * a * l);
    set_sym(&mut k, 1, 7, -12.0 * a);
    set_sym(&mut k, 1, 11, 6.0 * a * l);
    set_sym(&mut k, 5, 5, (4.0 + py) * a * l * l);
    set_sym(&mut k, 5, 7, -6.0 * a * l);
    set_sym(&mut k, 5, 11, (2.0 - py) * a * l * l);
    set_sym(&mut k, 7, 7, 12.0 * a);
    set_sym(&mut k, 7, 11, -6.0 * a * l);
    set_sym(&mut k, 11, 11, (4.0 + py) * a * l * l);
    // bending in x-z: (uz, ry) = (2, 4), (8, 10); ry = -duz/dx flips the coupling signs
    let b = m.e() * s.iy() / ((1.0 + pz) * l.powi(3));
    set_sym(&mut k, 2, 2, 12.0 * b);
    set_sym(&mut k, 2, 4, -6.0 * b * l);
    set_sym(&mut k, 2, 8, -12.0 * b);
    set_sym(&mut k, 2, 10, -6.0 * b * l);
    set_sym(&mut k, 4, 4, (4.0 + pz) * b * l * l);
    set_sym(&mut k, 4, 8, 6.0 * b * l);
    set_sym(&mut k, 4, 10, (2.0 - pz) * b * l * l);
    set_sym(&mut k, 8, 8, 12.0 * b);
    set_sym(&mut k, 8, 10, 6.0 * b * l);
    set_sym(&mut k, 10, 10, (4.0 + pz) * b * l * l);
    k
}

fn set_sym(k: &mut Mat12, i: usize, j: usize, v: f64) {
    k[(i, j)] = v;
    k[(j, i)] = v;
}

/// Interpolation rows at xi = x / L in [0, 1]: the fields u, v, w, rx, ry, rz of the section
/// in terms of the 12 local DOFs (Friedman & Kosmatka 1993, eqs. 14-15), plus the
/// x-derivatives of v, w, ry, rz (for the stiffness cross-check).
pub(crate) struct Interp {
    pub u: SVector<f64, 12>,
    pub v: SVector<f64, 12>,
    pub w: SVector<f64, 12>,
    pub rx: SVector<f64, 12>,
    pub ry: SVector<f64, 12>,
    pub rz: SVector<f64, 12>,
    pub dv: SVector<f64, 12>,
    pub dw: SVector<f64, 12>,
    pub dry: SVector<f64, 12>,
    pub drz: SVector<f64, 12>,
}

/// Friedman-Kosmatka shape functions of one bending plane: returns (N_v, N_theta, N_v',
/// N_theta') for the DOFs (v1, theta1, v2, theta2), theta = dv/dx in the EB limit.
fn plane_shapes(xi: f64, l: f64, phi: f64) -> ([f64; 4], [f64; 4], [f64; 4], [f64; 4]) {
    let c = 1.0 / (1.0 + phi);
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let nv = [
        c * (2.0 * x3 - 3.0 * x2 - phi * xi + 1.0 + phi),
        c * l * (x3 - (2.0 + 0.5 * phi) * x2 + (1.0 + 0.5 * phi) * xi),
        c * (-2.0 * x3 + 3.0 * x2 + phi * xi),
        c * l * (x3 - (1.0 - 0.5 * phi) * x2 - 0.5 * phi * xi),
    ];
    let nt = [
        c * 6.0 / l * (x2 - xi),
        c * (3.0 * x2 - (4.0 + phi) * xi + 1.0 + phi),
        -c * 6.0 / l * (x2 - xi),
        c * (3.0 * x2 - (2.0 - phi) * xi),
    ];
    // d/dx = (1/L) d/dxi
    let dnv = [
        c / l * (6.0 * x2 - 6.0 * xi - phi),
        c * (3.0 * x2 - (4.0 + phi) * xi + 1.0 + 0.5 * phi),
        c / l * (-6.0 * x2 + 6.0 * xi + phi),
        c * (3.0 * x2 - (2.0 - phi) * xi - 0.5 * phi),
    ];
    let dnt = [
        c * 6.0 / (l * l) * (2.0 * xi - 1.0),
        c / l * (6.0 * xi - 4.0 - phi),
        -c * 6.0 / (l * l) * (2.0 * xi - 1.0),
        c / l * (6.0 * xi - 2.0 + phi),
    ];
    (nv, nt, dnv, dnt)
}

pub(crate) fn interpolation(xi: f64, l: f64, py: f64, pz: f64) -> Interp {
    let z = SVector::<f64, 12>::zeros;
    let mut it = Interp {
        u: z(),
        v: z(),
        w: z(),
        rx: z(),
        ry: z(),
        rz: z(),
        dv: z(),
        dw: z(),
        dry: z(),
        drz: z(),
    };
    it.u[0] = 1.0 - xi;
    it.u[6] = xi;
    it.rx[3] = 1.0 - xi;
    it.rx[9] = xi;
    // x-y plane: (v, theta = rz) at DOFs 1, 5, 7, 11
    let (nv, nt, dnv, dnt) = plane_shapes(xi, l, py);
    for (a, &dof) in [1usize, 5, 7, 11].iter().enumerate() {
        it.v[dof] = nv[a];
        it.rz[dof] = nt[a];
        it.dv[dof] = dnv[a];
        it.drz[dof] = dnt[a];
    }
    // x-z plane: theta = -ry, so w = Nv1 w1 - Nv2 ry1 + Nv3 w2 - Nv4 ry2 and ry = -theta
    let (nv, nt, dnv, dnt) = plane_shapes(xi, l, pz);
    let sign_w = [1.0, -1.0, 1.0, -1.0];
    for (a, &dof) in [2usize, 4, 8, 10].iter().enumerate() {
        it.w[dof] = sign_w[a] * nv[a];
        it.dw[dof] = sign_w[a] * dnv[a];
        it.ry[dof] = -sign_w[a] * nt[a];
        it.dry[dof] = -sign_w[a] * dnt[a];
    }
    it
}

/// 5-point Gauss-Legendre nodes and weights on [0, 1].
pub(crate) fn gauss5() -> [(f64, f64); 5] {
    let x = [
        0.0,
        0.538_469_310_105_683_1,
        -0.538_469_310_105_683_1,
        0.906_179_845_938_664,
        -0.906_179_845_938_664,
    ];
    let w = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
        0.236_926_885_056_189_1,
    ];
    std::array::from_fn(|i| (0.5 * (x[i] + 1.0), 0.5 * w[i]))
}

/// Local 12x12 consistent mass: translational part rho A (u, v, w), torsional part
/// rho (Iy + Iz) rx, and, when `rotary_inertia` is true, the rotary inertia of the section
/// rotations rho Iz rz and rho Iy ry (Nelson 1980, M_T + M_R).
pub fn beam_local_mass(
    length: f64,
    section: &Section,
    material: &Material,
    shear: ShearModel,
    rotary_inertia: bool,
) -> FeResult<Mat12> {
    check_length(length)?;
    let (py, pz) = shear_parameters(length, section, material, shear)?;
    let rho = material.density();
    let (ra, rp) = (rho * section.area(), rho * section.polar());
    let (riy, riz) = if rotary_inertia {
        (rho * section.iy(), rho * section.iz())
    } else {
        (0.0, 0.0)
    };
    let mut m = Mat12::zeros();
    for (xi, wq) in gauss5() {
        let n = interpolation(xi, length, py, pz);
        let w = wq * length;
        m += w
            * (ra * (n.u * n.u.transpose() + n.v * n.v.transpose() + n.w * n.w.transpose())
                + rp * n.rx * n.rx.transpose()
                + riz * n.rz * n.rz.transpose()
                + riy * n.ry * n.ry.transpose());
    }
    Ok(0.5 * (m + m.transpose()))
}

/// Local 12x12 gyroscopic matrix per unit spin speed about local +x (multiply by Omega):
/// G = integral of rho (Iy + Iz) (N_ry^T N_rz - N_rz^T N_ry) dx. Each slice acts as a thin
/// disk with G[ry, rz] = +Ip, G[rz, ry] = -Ip, the convention of the module
/// (Nelson 1980; Nelson & McVaugh 1976). Skew-symmetric.
pub fn beam_local_gyroscopic(
    length: f64,
    section: &Section,
    material: &Material,
    shear: ShearModel,
) -> FeResult<Mat12> {
    check_length(length)?;
    let (py, pz) = shear_parameters(length, section, material, shear)?;
    let rp = material.density() * section.polar();
    let mut g = Mat12::zeros();
    for (xi, wq) in gauss5() {
        let n = interpolation(xi, length, py, pz);
        let a = n.ry * n.rz.transpose();
        g += (wq * length * rp) * (a - a.transpose());
    }
    Ok(0.5 * (g - g.transpose()))
}

/// Element frame: rows are the local x, y, z axes in global coordinates, so that
/// `local = R * global`. Local x points from `p1` to `p2`. The reference vector lies in the
/// local x-z plane (OpenSees `vecxz` convention): local y = ref x e_x / |.|, local z = e_x x e_y.
/// Default reference: global z, or global y when the beam is (nearly) vertical; a shaft along
/// +x then has local = global axes, along -x local y = -Y, local z = +Z.
pub fn element_frame(
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
    reference: Option<Vector3<f64>>,
) -> FeResult<(f64, Matrix3<f64>)> {
    let d = p2 - p1;
    let l = d.norm();
    if !(l.is_finite() && l > 0.0) {
        return Err(FeError::InvalidInput(InputProblem::ElementLength {
            length: l,
        }));
    }
    let ex = d / l;
    let r = match reference {
        Some(r) => r,
        None if ex.cross(&Vector3::z()).norm() > 1e-6 => Vector3::z(),
        None => Vector3::y(),
    };
    let ey = r.cross(&ex);
    let n = ey.norm();
    if !(n > 1e-9 * r.norm() && n.is_finite()) {
        return Err(FeError::InvalidInput(InputProblem::ReferenceParallel));
    }
    let ey = ey / n;
    let ez = ex.cross(&ey);
    Ok((
        l,
        Matrix3::from_rows(&[ex.transpose(), ey.transpose(), ez.transpose()]),
    ))
}

/// Rotates a local 12x12 matrix to global: T^T A T with T = blockdiag(R, R, R, R).
pub fn local_to_global(r: &Matrix3<f64>, a: &Mat12) -> Mat12 {
    let mut t = Mat12::zeros();
    for b in 0..4 {
        t.fixed_view_mut::<3, 3>(3 * b, 3 * b).copy_from(r);
    }
    t.transpose() * a * t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data() -> (Section, Material) {
        (
            Section::hollow_circle(0.6, 0.25).unwrap(),
            Material::steel(),
        )
    }

    /// The integrated stiffness of the Friedman-Kosmatka interpolation (bending +
    /// shear energy) must equal the closed-form Przemieniecki matrix: this checks the shape
    /// functions that the mass and gyroscopic matrices are built from.
    #[test]
    fn interpolation_reproduces_closed_form_stiffness() {
        let (s, m) = data();
        for l in [0.25, 1.0, 4.0] {
            let (py, pz) = shear_parameters(l, &s, &m, ShearModel::Timoshenko).unwrap();
            let (ky, kz) = s.shear_coefficients(&m).unwrap();
            let mut k = Mat12::zeros();
            for (xi, wq) in gauss5() {
                let n = interpolation(xi, l, py, pz);
                let w = wq * l;
                let (e, g) = (m.e(), m.g());
                let gy = n.dv - n.rz; // shear strain x-y
                let gz = n.dw + n.ry; // shear strain x-z (ry = -w')
                k += w
                    * (e * s.iz() * n.drz * n.drz.transpose()
                        + e * s.iy() * n.dry * n.dry.transpose()
                        + ky * g * s.area() * gy * gy.transpose()
                        + kz * g * s.area() * gz * gz.transpose());
            }
            let kc = beam_local_stiffness(l, &s, &m, ShearModel::Timoshenko);
            for i in [1, 2, 4, 5, 7, 8, 10, 11] {
                for j in [1, 2, 4, 5, 7, 8, 10, 11] {
                    let scale = (kc[(i, i)] * kc[(j, j)]).sqrt();
                    assert!(
                        (k[(i, j)] - kc[(i, j)]).abs() < 1e-12 * scale,
                        "L={l} ({i},{j}): {} vs {}",
                        k[(i, j)],
                        kc[(i, j)]
                    );
                }
            }
        }
    }

    /// Euler-Bernoulli consistent mass without rotary inertia is the textbook
    /// rho A L / 420 [156 22L 54 -13L; ...] matrix (Przemieniecki eq. 11.29).
    #[test]
    fn euler_bernoulli_mass_is_textbook() {
        let (s, m) = data();
        let l = 2.0;
        let mm = beam_local_mass(l, &s, &m, ShearModel::EulerBernoulli, false).unwrap();
        let c = m.density() * s.area() * l / 420.0;
        let expect = [
            (1, 1, 156.0),
            (1, 5, 22.0 * l),
            (1, 7, 54.0),
            (1, 11, -13.0 * l),
            (5, 5, 4.0 * l * l),
            (5, 11, -3.0 * l * l),
            (2, 4, -22.0 * l),
            (2, 10, 13.0 * l),
        ];
        for (i, j, v) in expect {
            assert!((mm[(i, j)] - c * v).abs() < 1e-12 * c * 156.0, "({i},{j})");
        }
        assert!((mm[(0, 0)] - m.density() * s.area() * l / 3.0).abs() < 1e-9);
    }

    #[test]
    fn gyroscopic_is_skew_and_frame_is_proper() {
        let (s, m) = data();
        let g = beam_local_gyroscopic(0.25, &s, &m, ShearModel::Timoshenko).unwrap();
        assert!((g + g.transpose()).norm() < 1e-15 * g.norm());
        let (l, r) = element_frame(&Vector3::zeros(), &Vector3::new(-2.0, 0.0, 0.0), None).unwrap();
        assert_eq!(l, 2.0);
        assert!((r.determinant() - 1.0).abs() < 1e-15);
        assert!(element_frame(&Vector3::zeros(), &Vector3::zeros(), None).is_err());
    }
}
