//! The gear mesh (seed 002 section 3.6; numerics-notes section 3): pinion, gear and the
//! carrier (the case both are mounted in).
//!
//! The transmission error follows from the unwrapped spin angles of pinion and gear
//! relative to the carrier, `E_theta = theta_1 + tau theta_2` (paper; minus for internal
//! meshes), and the mesh deflection along the line of action adds the displacements of
//! both centres relative to the carrier and, for helical gears, the tilts that the axial
//! force component couples to:
//!
//! `delta = r_b1 theta_1 + r_b2 theta_2 + N . (u_1 - u_2) + (rho_1 x N) . psi_1 - (rho_2 x N) . psi_2`
//!
//! with base radii `r_b = r cos(alpha_t)`, `N` the line of action of the loaded flank in the
//! transverse plane (plus `tan(beta_b)` axially for single helical gears), `rho_i` the
//! contact (pitch) point relative to centre `i` and `psi_i` the tilt of gear `i`'s axis. The
//! flank force is `F = k (delta - b/2) + c d(delta)/dt` while in contact, never tensile;
//! the generalized forces are `-F d(delta)/dq`, so the element is conservative (without
//! damping) and its reactions on the carrier close the force loop exactly. The paper's
//! tangential force `M/R_p` and separating force `|M|/R_p tan(alpha)` are the two
//! components of this line-of-action force (`M = F r_b1`). The torsional stiffness of the
//! paper (referred to the pinion) is `K = k r_b1^2`.

use super::torsional_spring::twist_gradient;
use crate::math::Real;
use crate::model::Output;
use crate::model::connector::{Connector, ConnectorOut, Kinematics, relative_twist};
use nalgebra::{Matrix3, Vector3};

/// External (opposite rotation) or internal (ring gear, same rotation) mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshKind {
    /// Two external gears.
    External,
    /// Pinion inside a ring gear.
    Internal,
}

/// Tooth form along the face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Helix {
    /// Straight teeth.
    Spur,
    /// Single helical: the contact normal tilts by the base helix angle, giving an axial
    /// force `F tan(beta_b)` and tilting moments. `hand` = +1 pushes the gear towards +x
    /// under positive (drive-flank) load, -1 towards -x.
    Single {
        /// Helix angle at the pitch circle (rad).
        helix_angle: f64,
        /// Hand (+1 or -1).
        hand: f64,
    },
    /// Double helical (herringbone): the two halves' axial forces and tilting moments cancel.
    Double {
        /// Helix angle at the pitch circle (rad).
        helix_angle: f64,
    },
}

/// One harmonic `amplitude cos(order z_1 theta_1 + phase)` of a mesh-periodic quantity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshHarmonic {
    /// Harmonic of the mesh frequency (1, 2, ...).
    pub order: u32,
    /// Amplitude (relative for stiffness, m for static transmission error).
    pub amplitude: f64,
    /// Phase (rad).
    pub phase: f64,
}

/// Equivalent critical damping of a mesh along its line of action: `2 sqrt(k m_eq)` with
/// `1/m_eq = r_b1^2/J_1 + r_b2^2/J_2` (the two-inertia torsional mode of the pair).
pub fn critical_damping(k: f64, r_b1: f64, j1: f64, r_b2: f64, j2: f64) -> f64 {
    let m_eq = 1.0 / (r_b1 * r_b1 / j1 + r_b2 * r_b2 / j2);
    2.0 * (k * m_eq).sqrt()
}

/// A gear mesh between a pinion and a gear, both carried by a third body (or ground).
#[derive(Clone, Debug)]
pub struct GearMesh {
    name: String,
    pinion: String,
    gear: String,
    carrier: String,
    r_p: f64,
    r_g: f64,
    kind: MeshKind,
    alpha_t: f64,
    helix: Helix,
    k: f64,
    c: f64,
    backlash: f64,
    flanks: Flanks,
    teeth_pinion: u32,
    stiffness_harmonics: Vec<MeshHarmonic>,
    te_harmonics: Vec<MeshHarmonic>,
}

/// Which flanks can carry load.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flanks {
    /// Both, with the backlash as a dead zone between them (a zero backlash is a tight
    /// mesh: if the centre distance closes, both flanks touch).
    Both,
    /// Only the positive flank, loaded when the deflection is positive (the pinion pushing
    /// the gear in the +x sense of the carrier): the paper's law for a drive that does not
    /// reverse, whatever the centre distance does (backlash ample on the other side).
    Positive,
    /// Only the negative flank.
    Negative,
}

/// Memory slots.
const M_TH1: usize = 0;
const M_TH2: usize = 1;
const M_TH1_0: usize = 2;
const M_TH2_0: usize = 3;
const M_C1: usize = 4;
const M_C2: usize = 7;
const MEM: usize = 10;

impl GearMesh {
    /// A spur mesh with 20 deg pressure angle between markers on the pinion and the gear
    /// (origins on the gear axes, in the mesh plane, x axes along the axes) and a carrier
    /// marker (its x axis is the reference axis), with pitch radii `r_p`, `r_g` (m).
    /// Stiffness and damping are zero until set.
    pub fn new(name: &str, pinion: &str, gear: &str, carrier: &str, r_p: f64, r_g: f64) -> Self {
        Self {
            name: name.into(),
            pinion: pinion.into(),
            gear: gear.into(),
            carrier: carrier.into(),
            r_p,
            r_g,
            kind: MeshKind::External,
            alpha_t: 20f64.to_radians(),
            helix: Helix::Spur,
            k: 0.0,
            c: 0.0,
            backlash: 0.0,
            flanks: Flanks::Both,
            teeth_pinion: 0,
            stiffness_harmonics: Vec::new(),
            te_harmonics: Vec::new(),
        }
    }
    /// Internal mesh (the gear is a ring).
    pub fn internal(mut self) -> Self {
        self.kind = MeshKind::Internal;
        self
    }
    /// Transverse pressure angle (rad), spur teeth.
    pub fn pressure_angle(mut self, alpha_t: f64) -> Self {
        self.alpha_t = alpha_t;
        self
    }
    /// Normal pressure angle (rad) and tooth form: the transverse pressure angle is
    /// `atan(tan(alpha_n) / cos(beta))`.
    pub fn normal_pressure_angle(mut self, alpha_n: f64, helix: Helix) -> Self {
        let beta = match helix {
            Helix::Spur => 0.0,
            Helix::Single { helix_angle, .. } | Helix::Double { helix_angle } => helix_angle,
        };
        self.alpha_t = (alpha_n.tan() / beta.cos()).atan();
        self.helix = helix;
        self
    }
    /// Tooth form (keeps the transverse pressure angle as set).
    pub fn helix(mut self, helix: Helix) -> Self {
        self.helix = helix;
        self
    }
    /// Torsional mesh stiffness referred to the pinion, `K` (N m/rad, the paper's form).
    pub fn torsional_stiffness(mut self, k_theta: f64) -> Self {
        let rb = self.base_radii().0;
        self.k = k_theta / (rb * rb);
        self
    }
    /// Stiffness along the line of action (N/m).
    pub fn line_of_action_stiffness(mut self, k: f64) -> Self {
        self.k = k;
        self
    }
    /// Torsional mesh damping referred to the pinion, `D` (N m s/rad).
    pub fn torsional_damping(mut self, d: f64) -> Self {
        let rb = self.base_radii().0;
        self.c = d / (rb * rb);
        self
    }
    /// Damping along the line of action (N s/m).
    pub fn line_of_action_damping(mut self, c: f64) -> Self {
        self.c = c;
        self
    }
    /// Total backlash along the line of action (m): a dead zone of `b/2` each side.
    pub fn backlash(mut self, b: f64) -> Self {
        self.backlash = b;
        self
    }
    /// Which flanks can carry load (default both).
    pub fn flanks(mut self, f: Flanks) -> Self {
        self.flanks = f;
        self
    }
    /// Periodic mesh-stiffness variation `k (1 + sum a_j cos(j z_1 theta_1 + phi_j))` with
    /// `z_1` pinion teeth (a function of the pinion angle, so it follows speed changes).
    pub fn stiffness_variation(mut self, teeth_pinion: u32, harmonics: Vec<MeshHarmonic>) -> Self {
        self.teeth_pinion = teeth_pinion;
        self.stiffness_harmonics = harmonics;
        self
    }
    /// Static transmission error along the line of action (m) over a mesh cycle, the
    /// mesh-frequency excitation: `e_s = sum b_j cos(j z_1 theta_1 + phi_j)`.
    pub fn static_transmission_error(
        mut self,
        teeth_pinion: u32,
        harmonics: Vec<MeshHarmonic>,
    ) -> Self {
        self.teeth_pinion = teeth_pinion;
        self.te_harmonics = harmonics;
        self
    }

    /// Base radii `(r_b1, r_b2)` (m).
    pub fn base_radii(&self) -> (f64, f64) {
        (self.r_p * self.alpha_t.cos(), self.r_g * self.alpha_t.cos())
    }
    /// Line-of-action stiffness (N/m).
    pub fn stiffness(&self) -> f64 {
        self.k
    }
    /// Torsional stiffness referred to the pinion (N m/rad).
    pub fn torsional_stiffness_value(&self) -> f64 {
        let rb = self.base_radii().0;
        self.k * rb * rb
    }
    /// Transverse pressure angle (rad).
    pub fn transverse_pressure_angle(&self) -> f64 {
        self.alpha_t
    }
    /// Ratio `tau = r_g / r_p`.
    pub fn ratio(&self) -> f64 {
        self.r_g / self.r_p
    }
    /// Whether the stiffness or static transmission error varies over the mesh cycle
    /// (then the steady state is periodic, not stationary).
    pub fn is_mesh_periodic(&self) -> bool {
        !self.stiffness_harmonics.is_empty() || !self.te_harmonics.is_empty()
    }
    /// Pinion teeth (0 if not given).
    pub fn teeth_pinion(&self) -> u32 {
        self.teeth_pinion
    }
    /// Marker names `(pinion, gear, carrier)`.
    pub fn marker_names(&self) -> (&str, &str, &str) {
        (&self.pinion, &self.gear, &self.carrier)
    }

    fn sigma(&self) -> f64 {
        match self.kind {
            MeshKind::External => 1.0,
            MeshKind::Internal => -1.0,
        }
    }

    /// Axial slope of the contact normal per unit transverse force (single helical only).
    fn axial_slope(&self) -> f64 {
        match self.helix {
            Helix::Single { helix_angle, hand } => {
                // base helix angle: tan(beta_b) = tan(beta) cos(alpha_t)
                hand.signum() * helix_angle.tan() * self.alpha_t.cos()
            }
            _ => 0.0,
        }
    }

    /// Geometry in the carrier frame from the initial centres in memory: unit vector `e`
    /// (pinion towards gear for external, ring centre towards pinion for internal), the
    /// tangent `t = x e`, and the levers of the pitch point from both centres.
    fn geometry(&self, mem: &[f64]) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let c1 = Vector3::new(mem[M_C1], mem[M_C1 + 1], mem[M_C1 + 2]);
        let c2 = Vector3::new(mem[M_C2], mem[M_C2 + 1], mem[M_C2 + 2]);
        let mut d = match self.kind {
            MeshKind::External => c2 - c1,
            MeshKind::Internal => c1 - c2,
        };
        d.x = 0.0;
        let e = if d.norm() > 0.0 {
            d.normalize()
        } else {
            Vector3::y()
        };
        let t = Vector3::x().cross(&e);
        let p = c1 + e * self.r_p;
        // levers of the pitch point in the mesh plane (no axial offset)
        let mut rho1 = p - c1;
        let mut rho2 = p - c2;
        rho1.x = 0.0;
        rho2.x = 0.0;
        (e, t, rho1, rho2)
    }

    /// Mesh-cycle modulation of stiffness (factor) and static transmission error (m) at the
    /// absolute pinion angle `th1`.
    fn modulation<T: Real>(&self, th1: T) -> (T, T) {
        let z = self.teeth_pinion as f64;
        let mut kf = T::one();
        for h in &self.stiffness_harmonics {
            kf += (th1.scale(h.order as f64 * z) + T::cst(h.phase))
                .cos()
                .scale(h.amplitude);
        }
        let mut es = T::zero();
        for h in &self.te_harmonics {
            es += (th1.scale(h.order as f64 * z) + T::cst(h.phase))
                .cos()
                .scale(h.amplitude);
        }
        (kf, es)
    }

    /// Everything the force law needs, generic: flank deflections and rates, gradients.
    fn state<T: Real>(&self, k: &Kinematics<'_, T>) -> MeshState<T> {
        let (mp, mg, mc) = (k.marker(0), k.marker(1), k.marker(2));
        let mem = k.memory;
        let x = Vector3::x();
        let xt = x.map(T::cst);
        let rct = mc.rotation.transpose();
        let th1_abs = relative_twist(mc, mp, &x, mem[M_TH1]);
        let th1 = th1_abs - T::cst(mem[M_TH1_0]);
        let th2 = relative_twist(mc, mg, &x, mem[M_TH2]) - T::cst(mem[M_TH2_0]);
        let g1 = twist_gradient(mc, mp, &xt);
        let g2 = twist_gradient(mc, mg, &xt);
        let c1 = Vector3::new(mem[M_C1], mem[M_C1 + 1], mem[M_C1 + 2]).map(T::cst);
        let c2 = Vector3::new(mem[M_C2], mem[M_C2 + 1], mem[M_C2 + 2]).map(T::cst);
        let u1 = rct * (mp.position - mc.position) - c1;
        let u2 = rct * (mg.position - mc.position) - c2;
        // relative rates in the carrier frame
        let w1 = rct * (mp.angular_velocity - mc.angular_velocity);
        let w2 = rct * (mg.angular_velocity - mc.angular_velocity);
        let du1 = rct
            * (mp.velocity - mc.velocity - mc.angular_velocity.cross(&(mp.position - mc.position)));
        let du2 = rct
            * (mg.velocity - mc.velocity - mc.angular_velocity.cross(&(mg.position - mc.position)));
        // tilts psi = x x b and their Jacobians Gamma = (x.b) I - b x^T
        let b1 = rct * mp.axis(0);
        let b2 = rct * mg.axis(0);
        let psi1 = xt.cross(&b1);
        let psi2 = xt.cross(&b2);
        let gam1 = Matrix3::identity() * xt.dot(&b1) - b1 * xt.transpose();
        let gam2 = Matrix3::identity() * xt.dot(&b2) - b2 * xt.transpose();
        let (rb1, rb2) = self.base_radii();
        let sg = self.sigma();
        let rot = th1.scale(rb1) + th2.scale(sg * rb2);
        let rot_rate = g1.dot(&w1).scale(rb1) + g2.dot(&w2).scale(sg * rb2);
        let (e, t, rho1, rho2) = self.geometry(mem);
        let (ca, sa) = (self.alpha_t.cos(), self.alpha_t.sin());
        let ax = self.axial_slope();
        let mut flanks = [Flank::default(), Flank::default()];
        for (f, s) in flanks.iter_mut().zip([1.0, -1.0]) {
            let n = t * ca + e * (s * sa) + x * ax;
            let r1n = rho1.cross(&n).map(T::cst);
            let r2n = rho2.cross(&n).map(T::cst);
            let nt = n.map(T::cst);
            f.delta = rot + nt.dot(&(u1 - u2)) + r1n.dot(&psi1) - r2n.dot(&psi2);
            f.rate =
                rot_rate + nt.dot(&(du1 - du2)) + r1n.dot(&(gam1 * w1)) - r2n.dot(&(gam2 * w2));
            f.n = nt;
            // d(delta)/d(eps_i): twist and tilt parts
            f.grad1 = g1 * T::cst(rb1) + gam1.transpose() * r1n;
            f.grad2 = g2 * T::cst(sg * rb2) - gam2.transpose() * r2n;
        }
        let (kf, es) = self.modulation(th1_abs);
        MeshState {
            th1,
            th2,
            rate1: g1.dot(&w1),
            rate2: g2.dot(&w2),
            flanks,
            kf,
            es,
        }
    }

    /// Contact forces `(F_drive, F_coast)` (magnitudes, >= 0) of the two flanks.
    fn flank_forces<T: Real>(&self, s: &MeshState<T>) -> (T, T) {
        let k = s.kf.scale(self.k);
        let hb = 0.5 * self.backlash;
        // A flank is engaged from zero penetration on (>=): an unloaded mesh in the
        // undeformed start (or linearised at rest) keeps its stiffness and damping. While
        // the teeth are pressed the total force is never tensile (a receding flank lets go);
        // exactly at the onset the linear law is kept, so that its derivatives exist there.
        let contact = |pen: T, rate: T, engaged: bool| -> T {
            if !engaged {
                return T::zero();
            }
            let fe = k * (pen - T::cst(hb));
            let f = fe + rate.scale(self.c);
            if f.re() > 0.0 || fe.re() <= 0.0 {
                f
            } else {
                T::zero()
            }
        };
        let (d0, d1) = (&s.flanks[0], &s.flanks[1]);
        let pen_pos = d0.delta - s.es;
        let pen_neg = -(d1.delta - s.es);
        let fp = contact(
            pen_pos,
            d0.rate,
            pen_pos.re() >= hb && self.flanks != Flanks::Negative,
        );
        // with both flanks and no backlash, only one of them counts at exactly zero
        let neg_engaged = if self.flanks == Flanks::Both {
            pen_neg.re() > hb
        } else {
            pen_neg.re() >= hb
        };
        let fm = contact(
            pen_neg,
            -d1.rate,
            neg_engaged && self.flanks != Flanks::Positive,
        );
        match self.flanks {
            Flanks::Both => (fp, fm),
            Flanks::Positive => (fp, T::zero()),
            Flanks::Negative => (T::zero(), fm),
        }
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct Flank<T: Real> {
    delta: T,
    rate: T,
    n: Vector3<T>,
    grad1: Vector3<T>,
    grad2: Vector3<T>,
}

#[derive(Clone, Copy, Debug)]
struct MeshState<T: Real> {
    th1: T,
    th2: T,
    rate1: T,
    rate2: T,
    flanks: [Flank<T>; 2],
    kf: T,
    es: T,
}

impl Connector for GearMesh {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "gear_mesh"
    }
    fn role(&self) -> crate::model::Role {
        crate::model::Role::Mesh
    }
    fn markers(&self) -> Vec<String> {
        vec![self.pinion.clone(), self.gear.clone(), self.carrier.clone()]
    }
    fn memory_len(&self) -> usize {
        MEM
    }
    fn validate(&self) -> Result<(), String> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        if !(pos(self.r_p) && pos(self.r_g)) {
            return Err(format!(
                "pitch radii must be positive, got {} and {} m",
                self.r_p, self.r_g
            ));
        }
        if self.kind == MeshKind::Internal && self.r_g <= self.r_p {
            return Err("an internal (ring) gear must be larger than its pinion".into());
        }
        if !(self.alpha_t.is_finite() && self.alpha_t > 0.0 && self.alpha_t < 1.2) {
            return Err(format!(
                "pressure angle {} rad is not between 0 and 69 deg",
                self.alpha_t
            ));
        }
        if !(self.k.is_finite() && self.k > 0.0) {
            return Err(format!(
                "mesh stiffness must be positive, got {} N/m",
                self.k
            ));
        }
        if !(self.c.is_finite() && self.c >= 0.0) {
            return Err(format!("mesh damping must be >= 0, got {}", self.c));
        }
        if !(self.backlash.is_finite() && self.backlash >= 0.0) {
            return Err(format!("backlash must be >= 0, got {} m", self.backlash));
        }
        if self.is_mesh_periodic() && self.teeth_pinion == 0 {
            return Err("mesh-cycle harmonics need the pinion's number of teeth".into());
        }
        if self
            .stiffness_harmonics
            .iter()
            .map(|h| h.amplitude.abs())
            .sum::<f64>()
            >= 1.0
        {
            return Err(
                "stiffness variation amplitudes must sum to less than 1 (stiffness stays positive)"
                    .into(),
            );
        }
        Ok(())
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let (mp, mg, mc) = (k.marker(0), k.marker(1), k.marker(2));
        let x = Vector3::x();
        let t1 = relative_twist(mc, mp, &x, 0.0);
        let t2 = relative_twist(mc, mg, &x, 0.0);
        mem[M_TH1] = t1;
        mem[M_TH2] = t2;
        mem[M_TH1_0] = t1;
        mem[M_TH2_0] = t2;
        let rct = mc.rotation.transpose();
        let c1 = rct * (mp.position - mc.position);
        let c2 = rct * (mg.position - mc.position);
        mem[M_C1..M_C1 + 3].copy_from_slice(c1.as_slice());
        mem[M_C2..M_C2 + 3].copy_from_slice(c2.as_slice());
    }
    fn check_initial(&self, k: &Kinematics<'_, f64>) -> Result<(), String> {
        let (mp, mg, mc) = (k.marker(0), k.marker(1), k.marker(2));
        let ax = mc.axis(0);
        for (what, m) in [("pinion", mp), ("gear", mg)] {
            let tilt = ax.cross(&m.axis(0)).norm();
            if tilt > 1e-6 {
                return Err(format!(
                    "the {what} axis is not parallel to the carrier axis (angle {:.3e} rad); a gear mesh needs parallel axes",
                    tilt.asin()
                ));
            }
        }
        let rct = mc.rotation.transpose();
        let mut d = rct * (mg.position - mp.position);
        let axial = d.x;
        d.x = 0.0;
        let centre = d.norm();
        let expected = match self.kind {
            MeshKind::External => self.r_p + self.r_g,
            MeshKind::Internal => self.r_g - self.r_p,
        };
        if ((centre - expected) / expected).abs() > 1e-3 {
            return Err(format!(
                "centre distance {centre:.6} m does not match the pitch radii ({expected:.6} m expected)"
            ));
        }
        if axial.abs() > 1e-6 * expected.max(1.0) {
            return Err(format!(
                "pinion and gear markers are {axial:.3e} m apart along the axis; put both in the mesh plane"
            ));
        }
        Ok(())
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let x = Vector3::x();
        mem[M_TH1] = relative_twist(k.marker(2), k.marker(0), &x, mem[M_TH1]);
        mem[M_TH2] = relative_twist(k.marker(2), k.marker(1), &x, mem[M_TH2]);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let s = self.state(k);
        let (fp, fm) = self.flank_forces(&s);
        let (mp, mg, mc) = (k.marker(0), k.marker(1), k.marker(2));
        let rc = mc.rotation;
        let (pp, pg) = (mp.position, mg.position);
        for (lam, f) in [(fp, &s.flanks[0]), (-fm, &s.flanks[1])] {
            if lam.re() == 0.0 && lam == T::zero() {
                continue;
            }
            let fn_ = rc * (f.n * lam);
            let m1 = rc * (f.grad1 * lam);
            let m2 = rc * (f.grad2 * lam);
            k.apply_force(out, 0, &-fn_);
            k.apply_moment(out, 0, &-m1);
            k.apply_force(out, 1, &fn_);
            k.apply_moment(out, 1, &-m2);
            // carrier: reactions at its material points under both centres, and moments
            k.apply_force_at(out, 2, &pp, &fn_);
            k.apply_force_at(out, 2, &pg, &-fn_);
            k.apply_moment(out, 2, &(m1 + m2));
        }
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let s = self.state(k);
        let (fp, fm) = self.flank_forces(&s);
        let sg = self.sigma();
        let tau = self.ratio();
        let f = fp - fm;
        let state = match (fp > 0.0, fm > 0.0) {
            (true, true) => 2.0,
            (true, false) => 1.0,
            (false, true) => -1.0,
            (false, false) => 0.0,
        };
        let ax = self.axial_slope();
        let (rb1, _) = self.base_radii();
        let d = &s.flanks[if fm > fp { 1 } else { 0 }];
        let rot = s.th1 * rb1 + s.th2 * sg * self.base_radii().1;
        vec![
            // the paper's E_theta: spin angles only, relative to the carrier
            Output::new("transmission_error_rad", s.th1 + sg * tau * s.th2),
            // what loads the teeth, referred to the pinion (= M/K without damping force)
            Output::new("mesh_deflection_rad", d.delta / rb1),
            // the part of it due to centre displacements and tilts (bearing, quill and mount
            // deflections): mesh_deflection = transmission_error + centre_motion
            Output::new("centre_motion_rad", (d.delta - rot) / rb1),
            Output::new(
                "transmission_error_rate_rad_s",
                s.rate1 + sg * tau * s.rate2,
            ),
            Output::new("deflection_m", s.flanks[0].delta),
            Output::new("mesh_force_n", f),
            Output::new("moment_nm", f * rb1),
            Output::new("tangential_force_n", f * self.alpha_t.cos()),
            Output::new("separating_force_n", (fp + fm) * self.alpha_t.sin()),
            Output::new("axial_force_n", (fp - fm) * ax),
            Output::new("contact_state", state),
            Output::new("stiffness_factor", s.kf),
            Output::new("static_transmission_error_m", s.es),
        ]
    }
}
