//! The 6-DOF bushing between two markers (the reduction-gear paper (Codda et al.) sections
//! 3.3-3.4, the UUV shaft paper eq. 4-6),
//! and its bearing form with a free spin axis.
//!
//! Deflections are measured in marker A's frame (put A on the non-rotating body), from the
//! initial configuration (the bushing is unloaded there but for its preload):
//! translation `d = R_A^T (p_B - p_A) - d_0`; rotation either the rotation vector
//! `theta = log(q_A^* q_B q_0^*)` (general bushing) or, with a free spin axis `a`, the tilt
//! `theta_s = a x b` of B's axis `b = R_rel a` (bearing: no torque about the shaft's own
//! axis, and, with both markers on the spin axis, forces independent of the spin angle;
//! numerics-notes section 2).
//!
//! Forces are the exact generalized forces of the energy `1/2 [d; theta]^T K [d; theta]`
//! (and the dissipation function of `C`): the force on B acts at `p_B`, its reaction on A at
//! the material point of A that coincides with `p_B`, and moments are mapped with the
//! parametrisation's Jacobian `Gamma` (`dtheta = Gamma eps`, `eps` the relative rotation
//! increment in A's frame). Hence Newton's third law about any point and a symmetric
//! stiffness for conservative bushings.

mod form;

pub use form::{
    BEARING_PARAMS, BearingParams, BushingForm, COUPLING_JOINT_PARAMS, CouplingJointParams,
    GENERAL_PARAMS, ISOLATOR_PARAMS, ISOLATOR_TIME_PARAMS, IsolatorDamping, IsolatorParams,
};

use crate::math::table::Table;
use crate::math::{Quat, Real};
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{ElementError, Output, ParamInfo, Role, Rule, check_params};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// A linear (optionally tabulated) 6-DOF spring-damper between two markers.
#[derive(Clone, Debug)]
pub struct Bushing {
    name: String,
    marker_a: String,
    marker_b: String,
    form: BushingForm,
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
    preload: Vector6<f64>,
    free_spin: Option<usize>,
    tables: [Option<Table>; 6],
    kind: Option<&'static str>,
}

impl Bushing {
    /// A bushing with zero stiffness and damping between markers `a` (reference) and `b`.
    pub fn new(name: &str, a: &str, b: &str) -> Self {
        Self {
            name: name.to_string(),
            marker_a: a.to_string(),
            marker_b: b.to_string(),
            form: BushingForm::General,
            stiffness: Matrix6::zeros(),
            damping: Matrix6::zeros(),
            preload: Vector6::zeros(),
            free_spin: None,
            tables: Default::default(),
            kind: None,
        }
    }

    /// A linear bearing about marker A's x axis, free in spin.
    pub fn bearing(name: &str, a: &str, b: &str, p: BearingParams) -> Self {
        let mut s = Self::new(name, a, b).free_spin(0);
        s.form = BushingForm::Bearing(p);
        s.derive();
        s
    }

    /// A cylindrical isolator with its axis along marker A's x axis.
    pub fn isolator(name: &str, a: &str, b: &str, p: IsolatorParams) -> Self {
        let mut s = Self::new(name, a, b);
        s.form = BushingForm::Isolator(p);
        s.derive();
        s
    }

    /// A coupling joint about marker A's x axis, free in torsion.
    pub fn coupling_joint(name: &str, a: &str, b: &str, p: CouplingJointParams) -> Self {
        let mut s = Self::new(name, a, b).free_spin(0);
        s.form = BushingForm::CouplingJoint(p);
        s.derive();
        s
    }

    /// Its form.
    pub fn form(&self) -> &BushingForm {
        &self.form
    }

    /// The matrices of a derived form from its parameters.
    fn derive(&mut self) {
        if let Some((k, c)) = self.form.diagonals() {
            self.stiffness = Matrix6::from_diagonal(&Vector6::from_column_slice(&k));
            self.damping = Matrix6::from_diagonal(&Vector6::from_column_slice(&c));
        }
    }

    /// Parameter `i` of [`BushingForm::params`].
    fn param_value(&self, i: usize) -> f64 {
        match self.form {
            BushingForm::General => match i {
                0..6 => self.stiffness[(i, i)],
                6..12 => self.damping[(i - 6, i - 6)],
                12..18 => self.preload[i - 12],
                _ => f64::NAN,
            },
            f => f.value(i).unwrap_or_else(|| {
                self.preload
                    .get(i.wrapping_sub(f.preload_start()))
                    .copied()
                    .unwrap_or(f64::NAN)
            }),
        }
    }

    /// A copy with parameter `i` set; `None` for a tabulated direction's stiffness (the
    /// table replaces it) or an index out of range.
    fn with_param_value(&self, i: usize, v: f64) -> Option<Self> {
        let mut c = self.clone();
        match c.form {
            BushingForm::General => match i {
                0..6 if self.tables[i].is_none() => c.stiffness[(i, i)] = v,
                6..12 => c.damping[(i - 6, i - 6)] = v,
                12..18 => c.preload[i - 12] = v,
                _ => return None,
            },
            ref mut f => {
                if !f.set(i, v) {
                    let k = i.checked_sub(f.preload_start()).filter(|k| *k < 6)?;
                    c.preload[k] = v;
                }
                c.derive();
            }
        }
        Some(c)
    }

    /// Diagonal stiffness `[kx, ky, kz, krx, kry, krz]` (N/m, N m/rad) in A's frame.
    pub fn stiffness_diag(mut self, k: [f64; 6]) -> Self {
        self.stiffness = Matrix6::from_diagonal(&Vector6::from_column_slice(&k));
        self
    }

    /// Diagonal damping (N s/m, N m s/rad) in A's frame.
    pub fn damping_diag(mut self, c: [f64; 6]) -> Self {
        self.damping = Matrix6::from_diagonal(&Vector6::from_column_slice(&c));
        self
    }

    /// Full 6x6 stiffness in A's frame, order `[tx, ty, tz, rx, ry, rz]`.
    pub fn stiffness(mut self, k: Matrix6<f64>) -> Self {
        self.stiffness = k;
        self
    }

    /// Full 6x6 damping in A's frame.
    pub fn damping(mut self, c: Matrix6<f64>) -> Self {
        self.damping = c;
        self
    }

    /// Preload: generalized force on B (A's frame) at zero deflection.
    pub fn preload(mut self, p: [f64; 6]) -> Self {
        self.preload = Vector6::from_column_slice(&p);
        self
    }

    /// Make axis `axis` (0 = x, 1 = y, 2 = z of marker A) a free spin axis (a bearing).
    pub fn free_spin(mut self, axis: usize) -> Self {
        self.free_spin = Some(axis);
        self
    }

    /// Replace the linear diagonal term of direction `dof` (0..6) by a tabulated
    /// force-deflection curve `F(d)` (N vs m or N m vs rad; force the spring exerts *against*
    /// the deflection, i.e. the restoring force magnitude with sign of `d`).
    pub fn table(mut self, dof: usize, table: Table) -> Self {
        if dof < 6 {
            self.tables[dof] = Some(table);
        }
        self
    }

    /// Report this element under another kind label (e.g. `"beam"` for a quill shaft that
    /// uses the bushing law with a beam's stiffness).
    pub fn with_kind(mut self, kind: &'static str) -> Self {
        self.kind = Some(kind);
        self
    }

    /// Generalized forces on B (A's frame) and B's deflection `[d; theta]` at the state.
    pub fn deflection_and_load(&self, k: &Kinematics<'_, f64>) -> (Vector6<f64>, Vector6<f64>) {
        let (x, xd, _) = self.deflection(k);
        (x, self.generalized(&x, &xd))
    }

    /// Stiffness matrix (A's frame).
    pub fn stiffness_matrix(&self) -> &Matrix6<f64> {
        &self.stiffness
    }

    /// Marker names `(a, b)`.
    pub fn marker_names(&self) -> (&str, &str) {
        (&self.marker_a, &self.marker_b)
    }

    /// Deflection `[d; theta]`, its rate, and the moment map `Gamma^T` (A's frame).
    fn deflection<T: Real>(&self, k: &Kinematics<'_, T>) -> (Vector6<T>, Vector6<T>, Matrix3<T>) {
        let a = k.marker(0);
        let b = k.marker(1);
        let ra_t = a.rotation.transpose();
        let u = b.position - a.position;
        // deflection from the initial (free) configuration kept in memory
        let m = k.memory;
        let d = ra_t * u - Vector3::new(T::cst(m[0]), T::cst(m[1]), T::cst(m[2]));
        // velocity of B's point relative to A's material point at p_B
        let va_at_pb = a.velocity + a.angular_velocity.cross(&u);
        let dd = ra_t * (b.velocity - va_at_pb);
        let w_rel = ra_t * (b.angular_velocity - a.angular_velocity);
        let (theta, gamma) = match self.free_spin {
            Some(i) => {
                let mut e = Vector3::zeros();
                e[i] = T::one();
                let rel = ra_t * b.rotation;
                let bax = rel * e;
                let th = e.cross(&bax);
                // d(a x b) = ((a.b) I - b a^T) eps
                let gamma = Matrix3::identity() * e.dot(&bax) - bax * e.transpose();
                (th, gamma)
            }
            None => {
                // elastic rotation E = R_rel R_rel0^T (left in A's frame)
                let q0 = Quat {
                    w: T::cst(m[3]),
                    v: Vector3::new(T::cst(-m[4]), T::cst(-m[5]), T::cst(-m[6])),
                };
                let q = a.orientation.conj().mul(&b.orientation).mul(&q0);
                // theta = log(q), the rotation vector: a pure twist phi gives exactly
                // theta = phi, so torque = k phi at any angle (2 vec(q) would give k sin phi)
                let sgn = if q.w.re() < 0.0 { -T::one() } else { T::one() };
                let v = q.v * sgn;
                let w = q.w * sgn;
                let s2 = v.dot(&v);
                let f = if s2.re() > 1e-12 {
                    let sn = s2.sqrt();
                    T::cst(2.0) * sn.atan2(w) / sn
                } else {
                    // 2 atan(s/w)/s = (2/w)(1 - s^2/(3 w^2) + ...), error ~ s^4 < 1e-24
                    (T::one() - s2 / (T::cst(3.0) * w * w)) * T::cst(2.0) / w
                };
                let th = v * f;
                // d(theta) = J_l^-1(theta) eps, J_l^-1 = I - theta^/2 + c theta^ theta^ with
                // c = 1/t^2 - (1 + cos t)/(2 t sin t) (Chirikjian, Stochastic Models, vol. 2, 10.6)
                let t2 = th.dot(&th);
                let c = if t2.re() > 1e-8 {
                    let t = t2.sqrt();
                    T::one() / t2 - (T::one() + t.cos()) / (T::cst(2.0) * t * t.sin())
                } else {
                    T::cst(1.0 / 12.0) + t2 * T::cst(1.0 / 720.0)
                };
                let tx = Matrix3::new(
                    T::zero(),
                    -th.z,
                    th.y,
                    th.z,
                    T::zero(),
                    -th.x,
                    -th.y,
                    th.x,
                    T::zero(),
                );
                (th, Matrix3::identity() - tx * T::cst(0.5) + tx * tx * c)
            }
        };
        let dth = gamma * w_rel;
        let mut x = Vector6::zeros();
        let mut xd = Vector6::zeros();
        for i in 0..3 {
            x[i] = d[i];
            x[3 + i] = theta[i];
            xd[i] = dd[i];
            xd[3 + i] = dth[i];
        }
        (x, xd, gamma.transpose())
    }

    /// Generalized force on B in A's frame, `[F; f_theta]`.
    fn generalized<T: Real>(&self, x: &Vector6<T>, xd: &Vector6<T>) -> Vector6<T> {
        let mut f = Vector6::zeros();
        for i in 0..6 {
            let mut s = T::cst(self.preload[i]);
            for j in 0..6 {
                let kij = self.stiffness[(i, j)];
                if i == j {
                    if let Some(t) = &self.tables[i] {
                        s -= t.eval(x[i]);
                        continue;
                    }
                }
                if kij != 0.0 {
                    s -= x[j].scale(kij);
                }
            }
            for j in 0..6 {
                let cij = self.damping[(i, j)];
                if cij != 0.0 {
                    s -= xd[j].scale(cij);
                }
            }
            f[i] = s;
        }
        f
    }
}

impl Connector for Bushing {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        if let Some(k) = self.kind {
            return k;
        }
        match self.form {
            BushingForm::Isolator(_) => "isolator",
            BushingForm::CouplingJoint(_) => "coupling_joint",
            BushingForm::Bearing(_) => "bearing",
            BushingForm::General if self.free_spin.is_some() => "bearing",
            BushingForm::General => "bushing",
        }
    }
    fn role(&self) -> Role {
        match self.form {
            BushingForm::Isolator(_) => Role::Mount,
            BushingForm::CouplingJoint(_) => Role::Coupling,
            BushingForm::Bearing(_) => Role::Bearing,
            BushingForm::General if self.free_spin.is_some() => Role::Bearing,
            BushingForm::General => Role::Other,
        }
    }
    fn params(&self) -> &[ParamInfo] {
        self.form.params()
    }
    fn param(&self, index: usize) -> f64 {
        self.param_value(index)
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        self.with_param_value(index, value)
    }
    fn markers(&self) -> Vec<String> {
        vec![self.marker_a.clone(), self.marker_b.clone()]
    }
    fn validate(&self) -> Result<(), ElementError> {
        if !matches!(self.form, BushingForm::General) {
            check_params(self.form.params(), |i| self.param_value(i))?;
        }
        // the diagonals' rules are the general form's parameters' (stiffness, then damping)
        for (k, (matrix, m)) in [("stiffness", &self.stiffness), ("damping", &self.damping)]
            .into_iter()
            .enumerate()
        {
            if m.iter().any(|v| !v.is_finite()) {
                return Err(ElementError::NotFinite { what: matrix });
            }
            for i in 0..6 {
                if !GENERAL_PARAMS[6 * k + i].rule.accepts(m[(i, i)]) {
                    return Err(ElementError::NegativeEntry {
                        matrix,
                        direction: i,
                        value: m[(i, i)],
                    });
                }
            }
            if (m - m.transpose()).abs().max() > 1e-9 * m.abs().max() {
                return Err(ElementError::NotSymmetric { matrix });
            }
        }
        if self.preload.iter().any(|v| !v.is_finite()) {
            return Err(ElementError::NotFinite { what: "preload" });
        }
        if let Some(a) = self.free_spin {
            if a > 2 {
                return Err(ElementError::OutOfRange {
                    parameter: "free spin axis".into(),
                    value: a as f64,
                    requirement: Rule::Within { min: 0.0, max: 2.0 },
                    unit: "",
                });
            }
            let r = 3 + a;
            for j in 0..6 {
                if self.stiffness[(r, j)] != 0.0 || self.damping[(r, j)] != 0.0 {
                    return Err(ElementError::inconsistent(
                        "a bearing with a free spin axis cannot have stiffness or damping about that axis",
                    ));
                }
            }
        }
        Ok(())
    }
    fn memory_len(&self) -> usize {
        7 // initial [d (3), relative orientation quaternion (4)]: the free configuration
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let (a, b) = (k.marker(0), k.marker(1));
        let d0 = a.rotation.transpose() * (b.position - a.position);
        let q0 = a.orientation.conj().mul(&b.orientation);
        mem[..3].copy_from_slice(d0.as_slice());
        mem[3] = q0.w;
        mem[4..7].copy_from_slice(q0.v.as_slice());
    }
    fn check_initial(&self, k: &Kinematics<'_, f64>) -> Result<(), ElementError> {
        if let Some(i) = self.free_spin {
            let (a, b) = (k.marker(0), k.marker(1));
            let tilt = a.axis(i).cross(&b.axis(i)).norm();
            if tilt > 1e-6 {
                return Err(ElementError::geometry(format!(
                    "the free spin axes of the two markers are not aligned in the initial configuration (angle {:.3e} rad)",
                    tilt.asin()
                )));
            }
        }
        Ok(())
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (x, xd, gamma_t) = self.deflection(k);
        let g = self.generalized(&x, &xd);
        let ra = k.marker(0).rotation;
        let f_b = ra * Vector3::new(g[0], g[1], g[2]);
        let m_b = ra * (gamma_t * Vector3::new(g[3], g[4], g[5]));
        // B: force at p_B; A: reaction at the point of A coinciding with p_B.
        k.apply_force(out, 1, &f_b);
        k.apply_moment(out, 1, &m_b);
        let u = k.marker(1).position - k.marker(0).position;
        k.apply_force(out, 0, &-f_b);
        k.apply_moment(out, 0, &-(m_b + u.cross(&f_b)));
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let (x, xd, gamma_t) = self.deflection(k);
        let g = self.generalized(&x, &xd);
        let ra = k.marker(0).rotation;
        // The load the bearing carries = force exerted on B, reported in global axes
        let f = ra * Vector3::new(g[0], g[1], g[2]);
        let m = ra * (gamma_t * Vector3::new(g[3], g[4], g[5]));
        let mut o = vec![
            Output::new("force_x_n", f.x),
            Output::new("force_y_n", f.y),
            Output::new("force_z_n", f.z),
            Output::new("force_magnitude_n", f.norm()),
            Output::new("moment_x_nm", m.x),
            Output::new("moment_y_nm", m.y),
            Output::new("moment_z_nm", m.z),
        ];
        let names = [
            "dx_m",
            "dy_m",
            "dz_m",
            "theta_x_rad",
            "theta_y_rad",
            "theta_z_rad",
        ];
        for (i, n) in names.iter().enumerate() {
            o.push(Output::new(format!("deflection_{n}"), x[i]));
        }
        o
    }
}
