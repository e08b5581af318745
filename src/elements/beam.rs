//! Beam force element between two bodies: the quill shaft of the reduction-gear paper
//! (Codda et al.) section 3.2.
//!
//! A linear 2-node beam between markers A and B (origins at the two ends, A's x axis along
//! the beam from A to B). With the rigid-body motion of end A removed, a linear beam's
//! strain energy is `1/2 x^T K_BB x` where `x` is B's displacement and rotation relative to
//! the frame of A and `K_BB` the end-B block of the 12x12 beam stiffness (Przemieniecki,
//! Theory of Matrix Structural Analysis, eq. 5.116, via [`crate::fe::beam_local_stiffness`]).
//! Measuring `x` in A's frame, which co-rotates with the shaft, keeps the element exact
//! while both ends spin through any number of revolutions; the forces are the exact
//! generalized forces of that energy (the bushing law with a full 6x6 stiffness), so the
//! element is conservative and its end loads balance.
//!
//! The beam's mass is not part of the element: split it to the end bodies (see
//! [`QuillShaft::end_mass`]); the paper does the same.

use super::bushing::Bushing;
use crate::fe::{Material, Section, ShearModel, beam_local_stiffness};
use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{ElementError, Output, ParamInfo, Role, Rule, check_params};
use nalgebra::{Matrix6, Vector3};

/// The parameters of a quill shaft: the moduli its stiffness derives from and its
/// stiffness-proportional damping (the scenario's `<quill_shaft>` attributes; its length
/// and diameters are geometry, not parameters).
pub const QUILL_PARAMS: [ParamInfo; 3] = [
    ParamInfo::new("youngs_modulus", "Pa", Rule::Positive),
    ParamInfo::new("shear_modulus", "Pa", Rule::Positive),
    ParamInfo::new("damping_time", "s", Rule::NonNegative),
];

/// The rules of a quill shaft's geometry and mass: length, outer diameter, density (the
/// bore must be in `[0, outer_diameter)`).
pub const QUILL_GEOMETRY: [ParamInfo; 3] = [
    ParamInfo::new("length", "m", Rule::Positive),
    ParamInfo::new("outer_diameter", "m", Rule::Positive),
    ParamInfo::new("density", "kg/m^3", Rule::Positive),
];

/// A quill shaft (beam) between two bodies.
#[derive(Clone, Debug)]
pub struct QuillShaft {
    law: Bushing,
    length: f64,
    section: Section,
    material: Material,
    shear: ShearModel,
    beta: f64,
}

impl QuillShaft {
    /// A beam of `length` (m) between markers `a` and `b`, with `section`, `material` and
    /// shear model; `damping` is a stiffness-proportional coefficient `beta` (s): `C = beta K`.
    pub fn new(
        name: &str,
        a: &str,
        b: &str,
        length: f64,
        section: Section,
        material: Material,
        shear: ShearModel,
        beta: f64,
    ) -> Self {
        let k12 = beam_local_stiffness(length, &section, &material, shear);
        let kbb: Matrix6<f64> = k12.fixed_view::<6, 6>(6, 6).into_owned();
        // exact symmetry (the 12x12 is symmetric to round-off)
        let kbb = (kbb + kbb.transpose()) * 0.5;
        Self {
            law: Bushing::new(name, a, b)
                .stiffness(kbb)
                .damping(kbb * beta)
                .with_kind("beam"),
            length,
            section,
            material,
            shear,
            beta,
        }
    }

    /// The same beam with `material` and damping `beta`: the stiffness and damping
    /// re-derived (exactly as [`QuillShaft::new`] derives them).
    fn rebuilt(&self, material: Material, beta: f64) -> Self {
        let (a, b) = self.law.marker_names();
        Self::new(
            self.law.name(),
            a,
            b,
            self.length,
            self.section,
            material,
            self.shear,
            beta,
        )
    }

    /// End-B stiffness block in A's frame.
    pub fn stiffness(&self) -> &Matrix6<f64> {
        self.law.stiffness_matrix()
    }

    /// Half of the beam's mass and of its polar and diametral inertias about its own centre
    /// `(mass kg, polar kg m^2, diametral kg m^2)`: what to add to each end body.
    pub fn end_mass(&self) -> (f64, f64, f64) {
        let rho = self.material.density();
        let l = self.length;
        let m = rho * self.section.area() * l;
        let ip = rho * self.section.polar() * l;
        let id = m * l * l / 12.0 + rho * self.section.iy() * l;
        (0.5 * m, 0.5 * ip, 0.5 * id)
    }
}

impl Connector for QuillShaft {
    fn name(&self) -> &str {
        self.law.name()
    }
    fn kind(&self) -> &'static str {
        "beam"
    }
    fn role(&self) -> Role {
        Role::Shaft
    }
    fn params(&self) -> &[ParamInfo] {
        &QUILL_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        match index {
            0 => self.material.e(),
            1 => self.material.g(),
            2 => self.beta,
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let m = &self.material;
        let material = match index {
            0 => Material::new(value, m.g(), m.density()).ok()?,
            1 => Material::new(m.e(), value, m.density()).ok()?,
            2 => return Some(self.rebuilt(*m, value)),
            _ => return None,
        };
        Some(self.rebuilt(material, self.beta))
    }
    fn markers(&self) -> Vec<String> {
        self.law.markers()
    }
    fn memory_len(&self) -> usize {
        self.law.memory_len()
    }
    fn validate(&self) -> Result<(), ElementError> {
        QUILL_GEOMETRY[0].check(self.length)?;
        check_params(&QUILL_PARAMS, |i| self.param(i))?;
        self.law.validate()
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        self.law.init_memory(k, mem);
    }
    fn check_initial(&self, k: &Kinematics<'_, f64>) -> Result<(), ElementError> {
        let (a, b) = (k.marker(0), k.marker(1));
        let d = a.rotation.transpose() * (b.position - a.position);
        if ((d.x - self.length) / self.length).abs() > 1e-6 || d.y.hypot(d.z) > 1e-6 * self.length {
            return Err(ElementError::geometry(format!(
                "marker B must lie on marker A's x axis at the beam length {} m; it is at ({:.6}, {:.6}, {:.6}) m in A's frame",
                self.length, d.x, d.y, d.z
            )));
        }
        Ok(())
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        self.law.eval(k, out);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        // end loads the beam exerts on B, in A's (co-rotating) frame; moments at both ends
        let (x, g) = self.law.deflection_and_load(k);
        let f = Vector3::new(g[0], g[1], g[2]);
        let m_b = Vector3::new(g[3], g[4], g[5]);
        let m_a = m_b + Vector3::new(self.length, 0.0, 0.0).cross(&f);
        vec![
            Output::new("axial_force_n", -f.x),
            Output::new("shear_force_y_n", -f.y),
            Output::new("shear_force_z_n", -f.z),
            Output::new("torque_nm", -m_b.x),
            Output::new("bending_moment_b_nm", m_b.y.hypot(m_b.z)),
            Output::new("bending_moment_a_nm", m_a.y.hypot(m_a.z)),
            Output::new("twist_rad", x[3]),
            Output::new("deflection_y_m", x[1]),
            Output::new("deflection_z_m", x[2]),
        ]
    }
}
