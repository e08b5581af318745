//! The 6-DOF bushing between two markers (seed 002 sections 3.3-3.4, seed 001 eq. 4-6),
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

use crate::math::table::Table;
use crate::math::{Quat, Real};
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{Output, ParamInfo, Role, Rule};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// How a bushing's stiffness and damping are given: its parameters (named as the
/// scenario's attributes) and the role it plays. Every form but [`BushingForm::General`]
/// derives the 6x6 diagonals from a few physical numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BushingForm {
    /// Any 6x6 stiffness and damping (`<bushing>`); the diagonals are parameters.
    General,
    /// A linear bearing about the frame's x axis (`<bearing>`): stiffness
    /// `[K_a, K_r, K_r, 0, K_t, K_t]`, damping `[C_a, C_r, C_r, 0, C_t, C_t]`, free in spin.
    Bearing(BearingParams),
    /// A cylindrical isolator with its axis along the frame's x axis (`<mount>`, the
    /// reduction-gear paper, section 6): stiffness `[K_a, K_r, K_r, 0, 0, 0]`.
    Isolator(IsolatorParams),
    /// A coupling joint (`<coupling_joint>`, the reduction-gear paper, section 3.3): two
    /// bending springs `K_bend` a distance `L` apart in series with the axial spring,
    /// `[K_ax, K_bend/(2 L^2), K_bend/(2 L^2), 0, K_bend/2, K_bend/2]`, free in torsion.
    CouplingJoint(CouplingJointParams),
}

/// Parameters of a linear bearing ([`BushingForm::Bearing`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct BearingParams {
    /// Radial stiffness `K_r` (N/m), along y and z.
    pub radial_stiffness: f64,
    /// Axial stiffness `K_a` (N/m); 0 for a floating bearing.
    pub axial_stiffness: f64,
    /// Radial damping (N s/m).
    pub radial_damping: f64,
    /// Axial damping (N s/m).
    pub axial_damping: f64,
    /// Tilting stiffness about y and z (N m/rad).
    pub tilt_stiffness: f64,
    /// Tilting damping (N m s/rad).
    pub tilt_damping: f64,
}

/// How an isolator's damping is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IsolatorDamping {
    /// Axial and radial coefficients (N s/m).
    Coefficients {
        /// Axial.
        axial: f64,
        /// Radial.
        radial: f64,
    },
    /// A damping time `tau` (s): `D = tau K`, axially and radially.
    Time(f64),
}

/// Parameters of a cylindrical isolator ([`BushingForm::Isolator`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsolatorParams {
    /// Axial stiffness `K_a` (N/m).
    pub axial_stiffness: f64,
    /// Radial stiffness `K_r` (N/m).
    pub radial_stiffness: f64,
    /// Damping.
    pub damping: IsolatorDamping,
}

/// Parameters of a coupling joint ([`BushingForm::CouplingJoint`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CouplingJointParams {
    /// Axial stiffness `K_ax` (N/m).
    pub axial_stiffness: f64,
    /// Bending stiffness `K_bend` of each flexible element (N m/rad).
    pub bending_stiffness: f64,
    /// Distance `L` between the flexible elements (m).
    pub length: f64,
    /// Translational damping (N s/m), all three directions.
    pub translational_damping: f64,
    /// Rotational damping about y and z (N m s/rad).
    pub rotational_damping: f64,
}

const N_M: &str = "N/m";
const NS_M: &str = "N s/m";
const NM_RAD: &str = "N m/rad";
const NMS_RAD: &str = "N m s/rad";

/// The parameters of a general bushing: diagonal stiffness, damping and preload.
const GENERAL_PARAMS: [ParamInfo; 18] = [
    ParamInfo::new("stiffness_x", N_M, Rule::NonNegative),
    ParamInfo::new("stiffness_y", N_M, Rule::NonNegative),
    ParamInfo::new("stiffness_z", N_M, Rule::NonNegative),
    ParamInfo::new("stiffness_rx", NM_RAD, Rule::NonNegative),
    ParamInfo::new("stiffness_ry", NM_RAD, Rule::NonNegative),
    ParamInfo::new("stiffness_rz", NM_RAD, Rule::NonNegative),
    ParamInfo::new("damping_x", NS_M, Rule::NonNegative),
    ParamInfo::new("damping_y", NS_M, Rule::NonNegative),
    ParamInfo::new("damping_z", NS_M, Rule::NonNegative),
    ParamInfo::new("damping_rx", NMS_RAD, Rule::NonNegative),
    ParamInfo::new("damping_ry", NMS_RAD, Rule::NonNegative),
    ParamInfo::new("damping_rz", NMS_RAD, Rule::NonNegative),
    ParamInfo::new("preload_x", "N", Rule::Finite),
    ParamInfo::new("preload_y", "N", Rule::Finite),
    ParamInfo::new("preload_z", "N", Rule::Finite),
    ParamInfo::new("preload_rx", "N m", Rule::Finite),
    ParamInfo::new("preload_ry", "N m", Rule::Finite),
    ParamInfo::new("preload_rz", "N m", Rule::Finite),
];

/// The parameters of a linear bearing, with the rules the scenario reader applies too.
pub const BEARING_PARAMS: [ParamInfo; 6] = [
    ParamInfo::new("radial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("axial_stiffness", N_M, Rule::NonNegative),
    ParamInfo::new("radial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("axial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("tilt_stiffness", NM_RAD, Rule::NonNegative),
    ParamInfo::new("tilt_damping", NMS_RAD, Rule::NonNegative),
];

/// The parameters of an isolator with damping coefficients (then its preload).
pub const ISOLATOR_PARAMS: [ParamInfo; 7] = [
    ParamInfo::new("axial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("radial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("axial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("radial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("preload_x", "N", Rule::Finite),
    ParamInfo::new("preload_y", "N", Rule::Finite),
    ParamInfo::new("preload_z", "N", Rule::Finite),
];

/// The parameters of an isolator with a damping time (then its preload).
pub const ISOLATOR_TIME_PARAMS: [ParamInfo; 6] = [
    ParamInfo::new("axial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("radial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("damping_time", "s", Rule::NonNegative),
    ParamInfo::new("preload_x", "N", Rule::Finite),
    ParamInfo::new("preload_y", "N", Rule::Finite),
    ParamInfo::new("preload_z", "N", Rule::Finite),
];

/// The parameters of a coupling joint.
pub const COUPLING_JOINT_PARAMS: [ParamInfo; 5] = [
    ParamInfo::new("axial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("bending_stiffness", NM_RAD, Rule::Positive),
    ParamInfo::new("length", "m", Rule::Positive),
    ParamInfo::new("translational_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("rotational_damping", NMS_RAD, Rule::NonNegative),
];

impl BushingForm {
    /// Its parameters.
    pub fn params(&self) -> &'static [ParamInfo] {
        match self {
            BushingForm::General => &GENERAL_PARAMS,
            BushingForm::Bearing(_) => &BEARING_PARAMS,
            BushingForm::Isolator(IsolatorParams {
                damping: IsolatorDamping::Coefficients { .. },
                ..
            }) => &ISOLATOR_PARAMS,
            BushingForm::Isolator(_) => &ISOLATOR_TIME_PARAMS,
            BushingForm::CouplingJoint(_) => &COUPLING_JOINT_PARAMS,
        }
    }

    /// The stiffness and damping diagonals of a derived form (`None` for the general one).
    pub fn diagonals(&self) -> Option<([f64; 6], [f64; 6])> {
        match *self {
            BushingForm::General => None,
            BushingForm::Bearing(p) => {
                let (kr, ka, kt) = (p.radial_stiffness, p.axial_stiffness, p.tilt_stiffness);
                let (cr, ca, ct) = (p.radial_damping, p.axial_damping, p.tilt_damping);
                Some(([ka, kr, kr, 0.0, kt, kt], [ca, cr, cr, 0.0, ct, ct]))
            }
            BushingForm::Isolator(p) => {
                let (ka, kr) = (p.axial_stiffness, p.radial_stiffness);
                let (da, dr) = match p.damping {
                    IsolatorDamping::Coefficients { axial, radial } => (axial, radial),
                    IsolatorDamping::Time(t) => (t * ka, t * kr),
                };
                Some(([ka, kr, kr, 0.0, 0.0, 0.0], [da, dr, dr, 0.0, 0.0, 0.0]))
            }
            BushingForm::CouplingJoint(p) => {
                let kl = p.bending_stiffness / (2.0 * p.length * p.length);
                let kr = p.bending_stiffness / 2.0;
                let (ct, cr) = (p.translational_damping, p.rotational_damping);
                Some((
                    [p.axial_stiffness, kl, kl, 0.0, kr, kr],
                    [ct, ct, ct, 0.0, cr, cr],
                ))
            }
        }
    }

    /// The form's own value of its parameter `i` (not the preload).
    fn value(&self, i: usize) -> Option<f64> {
        match *self {
            BushingForm::General => None,
            BushingForm::Bearing(p) => [
                p.radial_stiffness,
                p.axial_stiffness,
                p.radial_damping,
                p.axial_damping,
                p.tilt_stiffness,
                p.tilt_damping,
            ]
            .get(i)
            .copied(),
            BushingForm::Isolator(p) => match (i, p.damping) {
                (0, _) => Some(p.axial_stiffness),
                (1, _) => Some(p.radial_stiffness),
                (2, IsolatorDamping::Coefficients { axial, .. }) => Some(axial),
                (3, IsolatorDamping::Coefficients { radial, .. }) => Some(radial),
                (2, IsolatorDamping::Time(t)) => Some(t),
                _ => None,
            },
            BushingForm::CouplingJoint(p) => [
                p.axial_stiffness,
                p.bending_stiffness,
                p.length,
                p.translational_damping,
                p.rotational_damping,
            ]
            .get(i)
            .copied(),
        }
    }

    /// Set the form's own parameter `i`; `false` if `i` is not one (a preload).
    fn set(&mut self, i: usize, v: f64) -> bool {
        match self {
            BushingForm::General => return false,
            BushingForm::Bearing(p) => match i {
                0 => p.radial_stiffness = v,
                1 => p.axial_stiffness = v,
                2 => p.radial_damping = v,
                3 => p.axial_damping = v,
                4 => p.tilt_stiffness = v,
                5 => p.tilt_damping = v,
                _ => return false,
            },
            BushingForm::Isolator(p) => match (i, &mut p.damping) {
                (0, _) => p.axial_stiffness = v,
                (1, _) => p.radial_stiffness = v,
                (2, IsolatorDamping::Coefficients { axial, .. }) => *axial = v,
                (3, IsolatorDamping::Coefficients { radial, .. }) => *radial = v,
                (2, IsolatorDamping::Time(t)) => *t = v,
                _ => return false,
            },
            BushingForm::CouplingJoint(p) => match i {
                0 => p.axial_stiffness = v,
                1 => p.bending_stiffness = v,
                2 => p.length = v,
                3 => p.translational_damping = v,
                4 => p.rotational_damping = v,
                _ => return false,
            },
        }
        true
    }

    /// Index of the first preload parameter in [`BushingForm::params`].
    fn preload_start(&self) -> usize {
        self.params()
            .iter()
            .position(|p| p.name.starts_with("preload_"))
            .unwrap_or(usize::MAX)
    }
}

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
    fn validate(&self) -> Result<(), String> {
        if !matches!(self.form, BushingForm::General) {
            for (i, p) in self.form.params().iter().enumerate() {
                let v = self.param_value(i);
                if !p.rule.accepts(v) {
                    return Err(format!(
                        "{} = {v} {} must be {}",
                        p.name,
                        p.unit,
                        p.rule.describe()
                    ));
                }
            }
        }
        for (what, m) in [("stiffness", &self.stiffness), ("damping", &self.damping)] {
            if m.iter().any(|v| !v.is_finite()) {
                return Err(format!("{what} has a non-finite entry"));
            }
            for i in 0..6 {
                if m[(i, i)] < 0.0 {
                    return Err(format!("negative {what} in direction {i}: {}", m[(i, i)]));
                }
            }
            if (m - m.transpose()).abs().max() > 1e-9 * m.abs().max() {
                return Err(format!("{what} matrix is not symmetric"));
            }
        }
        if self.preload.iter().any(|v| !v.is_finite()) {
            return Err("preload has a non-finite entry".into());
        }
        if let Some(a) = self.free_spin {
            if a > 2 {
                return Err(format!("free spin axis must be 0, 1 or 2, got {a}"));
            }
            let r = 3 + a;
            for j in 0..6 {
                if self.stiffness[(r, j)] != 0.0 || self.damping[(r, j)] != 0.0 {
                    return Err(
                        "a bearing with a free spin axis cannot have stiffness or damping about that axis"
                            .into(),
                    );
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
    fn check_initial(&self, k: &Kinematics<'_, f64>) -> Result<(), String> {
        if let Some(i) = self.free_spin {
            let (a, b) = (k.marker(0), k.marker(1));
            let tilt = a.axis(i).cross(&b.axis(i)).norm();
            if tilt > 1e-6 {
                return Err(format!(
                    "the free spin axes of the two markers are not aligned in the initial configuration (angle {:.3e} rad)",
                    tilt.asin()
                ));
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
