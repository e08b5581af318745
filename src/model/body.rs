//! The rigid-body element: inertia (d'Alembert forces, gyroscopic moments) and gravity of
//! one rigid node. Written by hand because it is the hottest element and its Jacobian is
//! short.
//!
//! With the spatial angular velocity `w` and the spatial inertia `J_s = R J R^T` about the
//! centre of mass, the Euler equations read `J_s dw/dt + w x J_s w = M` (global axes).

use super::{
    Connectivity, Element, ElementContext, ElementError, ElementOutput, Output, ParamInfo, Rule,
    check_params,
};
use crate::math::rotation::skew;
use nalgebra::{Matrix3, Vector3};

/// The parameters of a body: its mass and its inertia about the centre of mass in body axes
/// (named as URDF's `<mass value>` and `<inertia ixx ...>`; the tensor as a whole must be
/// symmetric, positive definite and satisfy the triangle inequality).
pub const BODY_PARAMS: [ParamInfo; 7] = [
    ParamInfo::new("mass", "kg", Rule::Positive),
    ParamInfo::new("ixx", "kg m^2", Rule::Finite),
    ParamInfo::new("ixy", "kg m^2", Rule::Finite),
    ParamInfo::new("ixz", "kg m^2", Rule::Finite),
    ParamInfo::new("iyy", "kg m^2", Rule::Finite),
    ParamInfo::new("iyz", "kg m^2", Rule::Finite),
    ParamInfo::new("izz", "kg m^2", Rule::Finite),
];

/// Entries `(row, column)` of the inertia parameters `ixx, ixy, ixz, iyy, iyz, izz`.
const INERTIA_ENTRIES: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// Inertia tensor checks: symmetric, positive definite, principal moments satisfying the
/// triangle inequality (a real mass distribution has I1 + I2 >= I3). The error says what
/// the tensor is not (the model prefixes "inertia tensor").
pub(crate) fn check_inertia(j: &Matrix3<f64>) -> Result<(), ElementError> {
    let bad = |what: String| Err(ElementError::Inconsistent { what });
    let scale = j.abs().max();
    if (j - j.transpose()).abs().max() > 1e-9 * scale {
        return bad("is not symmetric".into());
    }
    let eig = nalgebra::SymmetricEigen::new(*j);
    let mut p: Vec<f64> = eig.eigenvalues.iter().copied().collect();
    p.sort_by(f64::total_cmp);
    if p[0] <= 0.0 {
        return bad(format!(
            "is not positive definite (principal moments {:.6e}, {:.6e}, {:.6e} kg m^2)",
            p[0], p[1], p[2]
        ));
    }
    if p[0] + p[1] < p[2] * (1.0 - 1e-9) {
        return bad(format!(
            "violates the triangle inequality: principal moments {:.6e} + {:.6e} < {:.6e} kg m^2",
            p[0], p[1], p[2]
        ));
    }
    Ok(())
}

/// Inertia and weight of one rigid body.
#[derive(Clone, Debug)]
pub struct BodyElement {
    name: String,
    marker: String,
    mass: f64,
    /// Inertia about the centre of mass in body axes.
    inertia: Matrix3<f64>,
}

impl BodyElement {
    /// The body element for a body whose centre-of-mass marker is `marker`.
    pub fn new(name: &str, marker: &str, mass: f64, inertia: Matrix3<f64>) -> Self {
        Self {
            name: name.to_string(),
            marker: marker.to_string(),
            mass,
            inertia,
        }
    }

    /// Mass (kg).
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Inertia about the centre of mass, body axes (kg m^2).
    pub fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }
}

impl Element for BodyElement {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "body"
    }
    fn role(&self) -> super::Role {
        super::Role::Body
    }
    fn params(&self) -> &[ParamInfo] {
        &BODY_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        match index {
            0 => self.mass,
            1..7 => {
                let (r, c) = INERTIA_ENTRIES[index - 1];
                self.inertia[(r, c)]
            }
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Box<dyn Element>> {
        let mut b = self.clone();
        match index {
            0 => b.mass = value,
            1..7 => {
                let (r, c) = INERTIA_ENTRIES[index - 1];
                b.inertia[(r, c)] = value;
                b.inertia[(c, r)] = value;
            }
            _ => return None,
        }
        Some(Box::new(b))
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_params(&BODY_PARAMS, |i| self.param(i))?;
        check_inertia(&self.inertia).map_err(|e| ElementError::Inconsistent {
            what: format!("inertia tensor {e}"),
        })
    }
    fn connectivity(&self) -> Connectivity {
        Connectivity::markers(&[self.marker.as_str()])
    }
    fn evaluate(&self, ctx: &ElementContext<'_>, out: &mut ElementOutput<'_>) {
        let s = ctx.rigid(0);
        let r = s.orientation.to_rotation_matrix().into_inner();
        let w = s.angular_velocity;
        let al = s.angular_acceleration;
        let f = (ctx.gravity() - s.acceleration) * self.mass;
        out.force[..3].copy_from_slice(f.as_slice());
        if out.jacobian.is_none() {
            // residual only: J_s x = R (J (R^T x)) costs less than forming J_s
            let rt = r.transpose();
            let jw = r * (self.inertia * (rt * w));
            let ja = r * (self.inertia * (rt * al));
            let m = -(ja + w.cross(&jw));
            out.force[3..6].copy_from_slice(m.as_slice());
            return;
        }
        let js = r * self.inertia * r.transpose();
        let jw = js * w;
        let ja = js * al;
        let m = -(ja + w.cross(&jw));
        out.force[3..6].copy_from_slice(m.as_slice());
        let c = out.coeffs;
        let wx = skew(&w);
        // d(J_s a)/dtheta = J_s a^ - (J_s a)^ ; d(w x J_s w)/dw = w^ J_s - (J_s w)^
        let k_rot = js * skew(&al) - skew(&ja) + wx * (js * wx - skew(&jw));
        let c_rot = wx * js - skew(&jw);
        for i in 0..3 {
            out.add_jacobian(i, i, c.mass * self.mass);
            for j in 0..3 {
                let v =
                    c.mass * js[(i, j)] + c.damping * c_rot[(i, j)] + c.stiffness * k_rot[(i, j)];
                out.add_jacobian(3 + i, 3 + j, v);
            }
        }
    }
    fn outputs(&self, ctx: &ElementContext<'_>) -> Vec<Output> {
        let s = ctx.rigid(0);
        let r = s.orientation.to_rotation_matrix().into_inner();
        let js = r * self.inertia * r.transpose();
        let ke = 0.5 * self.mass * s.velocity.norm_squared()
            + 0.5 * s.angular_velocity.dot(&(js * s.angular_velocity));
        let pe = -self.mass * ctx.gravity().dot(&s.position);
        let h: Vector3<f64> = js * s.angular_velocity;
        vec![
            Output::new("kinetic_energy_j", ke),
            Output::new("potential_energy_j", pe),
            Output::new("angular_momentum_x_nms", h.x),
            Output::new("angular_momentum_y_nms", h.y),
            Output::new("angular_momentum_z_nms", h.z),
        ]
    }
}
