//! The gear mesh (the reduction-gear paper (Codda et al.) section 3.6; numerics-notes
//! section 3): pinion, gear and the carrier (the case both are mounted in).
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

mod kinematics;

use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics, relative_twist};
use crate::model::{ElementError, Output, ParamInfo, Rule, check_params};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// External (opposite rotation) or internal (ring gear, same rotation) mesh (the scenario's
/// `type="external|internal"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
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

/// The parameters of a gear mesh: the numbers of its force law (named as the scenario's
/// `<gear_mesh>` attributes). The stiffness and the damping are each exposed along the line
/// of action and referred to the pinion (`K = k r_b1^2`); setting either re-derives the
/// line-of-action value the law uses.
pub const GEAR_MESH_PARAMS: [ParamInfo; 5] = [
    ParamInfo::new("line_of_action_stiffness", "N/m", Rule::Positive),
    ParamInfo::new("torsional_stiffness", "N m/rad", Rule::Positive),
    ParamInfo::new("line_of_action_damping", "N s/m", Rule::NonNegative),
    ParamInfo::new("damping", "N m s/rad", Rule::NonNegative),
    ParamInfo::new("backlash", "m", Rule::NonNegative),
];

/// The rules of a mesh's geometry: pitch radii, pressure angle (transverse or normal) and
/// helix angle. Not parameters (the markers are placed from them), but limits stated once
/// for the element and the scenario validation.
pub const GEAR_MESH_GEOMETRY: [ParamInfo; 4] = [
    ParamInfo::new("pinion_radius", "m", Rule::Positive),
    ParamInfo::new("gear_radius", "m", Rule::Positive),
    ParamInfo::new(
        "pressure angle",
        "rad",
        Rule::Between {
            min: 0.0,
            max: FRAC_PI_2,
        },
    ),
    ParamInfo::new(
        "helix_angle",
        "rad",
        Rule::Between {
            min: 0.0,
            max: FRAC_PI_2,
        },
    ),
];

/// An internal (ring) gear must be larger than its pinion.
pub fn check_sizes(
    kind: MeshKind,
    pinion_radius: f64,
    gear_radius: f64,
) -> Result<(), ElementError> {
    if kind == MeshKind::Internal && gear_radius <= pinion_radius {
        return Err(ElementError::inconsistent(
            "an internal (ring) gear must be larger than its pinion",
        ));
    }
    Ok(())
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
    fn params(&self) -> &[ParamInfo] {
        &GEAR_MESH_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        let rb = self.base_radii().0;
        match index {
            0 => self.k,
            1 => self.k * rb * rb,
            2 => self.c,
            3 => self.c * rb * rb,
            4 => self.backlash,
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        let m = self.clone();
        Some(match index {
            0 => m.line_of_action_stiffness(value),
            1 => m.torsional_stiffness(value),
            2 => m.line_of_action_damping(value),
            3 => m.torsional_damping(value),
            4 => m.backlash(value),
            _ => return None,
        })
    }
    fn markers(&self) -> Vec<String> {
        vec![self.pinion.clone(), self.gear.clone(), self.carrier.clone()]
    }
    fn memory_len(&self) -> usize {
        MEM
    }
    fn validate(&self) -> Result<(), ElementError> {
        let [pinion, gear, pressure, helix] = &GEAR_MESH_GEOMETRY;
        pinion.check(self.r_p)?;
        gear.check(self.r_g)?;
        check_sizes(self.kind, self.r_p, self.r_g)?;
        pressure.check(self.alpha_t)?;
        if let Helix::Single { helix_angle, .. } | Helix::Double { helix_angle } = self.helix {
            helix.check(helix_angle)?;
        }
        check_params(&GEAR_MESH_PARAMS, |i| self.param(i))?;
        if self.is_mesh_periodic() && self.teeth_pinion == 0 {
            return Err(ElementError::inconsistent(
                "mesh-cycle harmonics need the pinion's number of teeth",
            ));
        }
        if self
            .stiffness_harmonics
            .iter()
            .map(|h| h.amplitude.abs())
            .sum::<f64>()
            >= 1.0
        {
            return Err(ElementError::inconsistent(
                "stiffness variation amplitudes must sum to less than 1 (stiffness stays positive)",
            ));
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
    fn check_initial(&self, k: &Kinematics<'_, f64>) -> Result<(), ElementError> {
        let (mp, mg, mc) = (k.marker(0), k.marker(1), k.marker(2));
        let ax = mc.axis(0);
        for (what, m) in [("pinion", mp), ("gear", mg)] {
            let tilt = ax.cross(&m.axis(0)).norm();
            if tilt > 1e-6 {
                return Err(ElementError::geometry(format!(
                    "the {what} axis is not parallel to the carrier axis (angle {:.3e} rad); a gear mesh needs parallel axes",
                    tilt.asin()
                )));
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
            return Err(ElementError::geometry(format!(
                "centre distance {centre:.6} m does not match the pitch radii ({expected:.6} m expected)"
            )));
        }
        if axial.abs() > 1e-6 * expected.max(1.0) {
            return Err(ElementError::geometry(format!(
                "pinion and gear markers are {axial:.3e} m apart along the axis; put both in the mesh plane"
            )));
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
