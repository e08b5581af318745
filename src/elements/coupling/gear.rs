//! Gear (dental) coupling (the couplings paper, "Modeling of gear couplings", Figs. 24-26): a
//! moment
//! release with a lumped bending spring, Mancuso's friction moments under misalignment,
//! torsional backlash between hub and sleeve teeth, and axial friction lock-up or sliding.
//!
//! - **Bending**: a spring `K_b` on the tilt (the lumped bending spring of the moment
//!   release, Fig. 20; `K_b = 0` is a pure release) plus, optionally, Mancuso's moments
//!   (Fig. 24) for the transmitted torque and misalignment `psi` (`sin psi = |e_x x b|`):
//!   `M_y` restoring, in the plane of the misalignment, and `M_z` in the normal plane with
//!   the sign of the torque. Both are friction moments of sliding teeth and vanish without
//!   misalignment; they are switched on smoothly by `psi / sqrt(psi^2 + psi_s^2)` with an
//!   explicit sharpness angle `psi_s` (Fig. 24 gives a finite moment as `psi -> 0`).
//! - **Torsion**: tooth stiffness `k_t` acting outside a backlash of total width `b`,
//!   **smoothed** dead zone `g(phi) = ((phi - h) + sqrt((phi - h)^2 + eps^2))/2 + ((phi + h) -
//!   sqrt((phi + h)^2 + eps^2))/2`, `h = b/2`, sharpness `eps` (rad, reported); damping
//!   `c_t g'(phi) phi'` acts only in contact.
//! - **Axial**: **state-based** friction (a Jenkins element): a lock-up spring `k_a` in
//!   series with a Coulomb slider of capacity `F_f = F_0 + mu |T| / (R cos alpha_p)` (the
//!   tooth friction force of the transmitted torque). While `|k_a (d - s)| <= F_f` the
//!   teeth are locked; beyond, they slide at the capacity, and the slip `s` is updated by a
//!   return mapping at every accepted step (element memory). Sliding occurs "so long as the
//!   axial force is larger than the frictional force" (the couplings paper).
//! - **Radial**: the teeth carry shear: a stiff radial spring.
//!
//! ```
//! use driveline::elements::coupling::gear::GearCoupling;
//! use driveline::elements::coupling::MancusoParams;
//! let g = GearCoupling::new("gc", "a", "b")
//!     .radial(1e9, 0.0)
//!     .bending(2e4, 0.0)
//!     .torsion(5e6, 0.0, 1e-3, 1e-5)
//!     .axial_friction(5e7, 0.1, 0.1, 20f64.to_radians(), 0.0)
//!     .mancuso(MancusoParams { mu: 0.1, pitch_radius: 0.1, contact_angle: 0.5, crown_radius: 0.5 }, 1e-4);
//! assert_eq!(g.friction_capacity(1000.0), 0.1 * 1000.0 / (0.1 * 20f64.to_radians().cos()));
//! ```

use super::linearization::{self, LinearizationError};
use super::{
    AXIAL_FRICTION_PARAMS, GEAR_COUPLING_PARAMS, KC, MANCUSO_PARAMS, MancusoParams, ROLE,
    TWIST_MEMORY, apply, commit_twist, deflection, init_twist, mancuso_generic,
};
use crate::math::Real;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::params::concat_params;
use crate::model::{ElementError, Output, ParamInfo, Role, check_params};
use nalgebra::Vector3;

/// The parameters of a gear coupling with axial friction.
const WITH_AXIAL: [ParamInfo; 14] = concat_params(&[&GEAR_COUPLING_PARAMS, &AXIAL_FRICTION_PARAMS]);
/// The parameters of a gear coupling with Mancuso's moments.
const WITH_MANCUSO: [ParamInfo; 13] = concat_params(&[&GEAR_COUPLING_PARAMS, &MANCUSO_PARAMS]);
/// The parameters of a gear coupling with both.
const WITH_BOTH: [ParamInfo; 19] = concat_params(&[
    &GEAR_COUPLING_PARAMS,
    &AXIAL_FRICTION_PARAMS,
    &MANCUSO_PARAMS,
]);

/// A backlash needs a smoothing sharpness > 0 (the dead zone is smoothed).
pub fn check_backlash(backlash: f64, smoothing: f64) -> Result<(), ElementError> {
    if backlash > 0.0 && !(smoothing > 0.0) {
        return Err(ElementError::inconsistent(
            "a backlash needs a smoothing sharpness > 0 (the dead zone is smoothed)",
        ));
    }
    Ok(())
}

/// Axial lock-up and sliding parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
struct AxialFriction {
    k: f64,
    c: f64,
    mu: f64,
    radius: f64,
    pressure_angle: f64,
    f0: f64,
}

/// Gear coupling between markers `a` and `b` (A's x axis along the shaft).
#[derive(Clone, Debug)]
pub struct GearCoupling {
    name: String,
    a: String,
    b: String,
    radial: KC,
    bending: KC,
    torsion: KC,
    backlash: f64,
    smoothing: f64,
    axial: Option<AxialFriction>,
    mancuso: Option<(MancusoParams, f64)>,
}

/// Smoothed dead zone `g` and its slope.
fn dead_zone<T: Real>(phi: T, h: f64, eps: f64) -> (T, T) {
    if h == 0.0 {
        return (phi, T::one());
    }
    let e2 = T::cst(eps * eps);
    let (p, m) = (phi - T::cst(h), phi + T::cst(h));
    let (sp, sm) = ((p * p + e2).sqrt(), (m * m + e2).sqrt());
    let half = T::cst(0.5);
    let g = (p + sp) * half + (m - sm) * half;
    let dg = (T::one() + p / sp) * half + (T::one() - m / sm) * half;
    (g, dg)
}

impl GearCoupling {
    /// A coupling with no stiffness yet (a pure moment release that transmits nothing).
    pub fn new(name: &str, a: &str, b: &str) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            radial: KC::default(),
            bending: KC::default(),
            torsion: KC::default(),
            backlash: 0.0,
            smoothing: 0.0,
            axial: None,
            mancuso: None,
        }
    }
    /// Radial spring-damper (the teeth carry shear), N/m.
    pub fn radial(mut self, k: f64, c: f64) -> Self {
        self.radial = KC::new(k, c);
        self
    }
    /// Lumped bending spring of the moment release (N m/rad); 0 = pure release.
    pub fn bending(mut self, k: f64, c: f64) -> Self {
        self.bending = KC::new(k, c);
        self
    }
    /// Tooth torsional stiffness and damping, total backlash (rad) and the smoothing
    /// sharpness of the dead zone (rad; > 0 when there is backlash).
    pub fn torsion(mut self, k: f64, c: f64, backlash: f64, smoothing: f64) -> Self {
        self.torsion = KC::new(k, c);
        self.backlash = backlash;
        self.smoothing = smoothing;
        self
    }
    /// Axial lock-up spring `k` (N/m), tooth friction `mu`, pitch radius (m), pressure
    /// angle (rad) and a torque-independent friction force `f0` (N).
    pub fn axial_friction(
        mut self,
        k: f64,
        mu: f64,
        radius: f64,
        pressure_angle: f64,
        f0: f64,
    ) -> Self {
        self.axial = Some(AxialFriction {
            k,
            c: 0.0,
            mu,
            radius,
            pressure_angle,
            f0,
        });
        self
    }
    /// Viscous damping of the locked axial spring (N s/m).
    pub fn axial_damping(mut self, c: f64) -> Self {
        if let Some(a) = &mut self.axial {
            a.c = c;
        }
        self
    }
    /// Mancuso's moments (Fig. 24) with the switch-on sharpness angle `psi_s` (rad).
    pub fn mancuso(mut self, p: MancusoParams, psi_s: f64) -> Self {
        self.mancuso = Some((p, psi_s));
        self
    }
    /// Axial friction capacity (N) at transmitted torque `torque` (N m).
    pub fn friction_capacity(&self, torque: f64) -> f64 {
        self.axial.map_or(0.0, |a| {
            a.f0 + a.mu * torque.abs() / (a.radius * a.pressure_angle.cos())
        })
    }
    /// The lumped bending spring of the moment release (`k` N m/rad, `c` N m s/rad).
    pub fn bending_spring(&self) -> KC {
        self.bending
    }

    /// Equivalent torsional stiffness (N m/rad) at a twist amplitude `amplitude` (rad),
    /// the first-harmonic gain of the backlash law ([`super::linearization`], the couplings
    /// paper, "Nonlinear systems"): `k_t` far outside the backlash, 0 inside it.
    pub fn equivalent_torsional_stiffness(
        &self,
        amplitude: f64,
    ) -> Result<f64, LinearizationError> {
        let h = 0.5 * self.backlash;
        let (k, eps) = (self.torsion.k, self.smoothing);
        let law = move |x: f64| k * dead_zone(x, h, eps).0;
        linearization::equivalent_stiffness(&law, amplitude, 4096)
    }

    /// The value of parameter `name` (of [`GEAR_COUPLING_PARAMS`], [`AXIAL_FRICTION_PARAMS`]
    /// or [`MANCUSO_PARAMS`]); NaN if the coupling has no such number.
    fn value(&self, name: &str) -> f64 {
        let kc = |kc: &KC, what: &str| if what == "stiffness" { kc.k } else { kc.c };
        if let Some(what) = name.strip_prefix("axial_friction.") {
            let Some(a) = self.axial else {
                return f64::NAN;
            };
            return match what {
                "stiffness" => a.k,
                "damping" => a.c,
                "friction" => a.mu,
                "pitch_radius" => a.radius,
                "pressure_angle" => a.pressure_angle,
                "friction_force" => a.f0,
                _ => f64::NAN,
            };
        }
        if let Some(what) = name.strip_prefix("mancuso.") {
            let Some((p, psi_s)) = self.mancuso else {
                return f64::NAN;
            };
            return match what {
                "friction" => p.mu,
                "pitch_radius" => p.pitch_radius,
                "contact_angle" => p.contact_angle,
                "crown_radius" => p.crown_radius,
                "sharpness" => psi_s,
                _ => f64::NAN,
            };
        }
        match name.split_once('_') {
            Some(("radial", what)) => kc(&self.radial, what),
            Some(("bending", what)) => kc(&self.bending, what),
            Some(("torsional", what)) => kc(&self.torsion, what),
            _ if name == "backlash" => self.backlash,
            _ if name == "smoothing" => self.smoothing,
            _ => f64::NAN,
        }
    }

    /// A copy with parameter `name` set to `v` (`None` if it has no such number).
    fn with_value(&self, name: &str, v: f64) -> Option<Self> {
        let mut c = self.clone();
        let set = |kc: &mut KC, what: &str| match what {
            "stiffness" => kc.k = v,
            _ => kc.c = v,
        };
        if let Some(what) = name.strip_prefix("axial_friction.") {
            let a = c.axial.as_mut()?;
            match what {
                "stiffness" => a.k = v,
                "damping" => a.c = v,
                "friction" => a.mu = v,
                "pitch_radius" => a.radius = v,
                "pressure_angle" => a.pressure_angle = v,
                "friction_force" => a.f0 = v,
                _ => return None,
            }
        } else if let Some(what) = name.strip_prefix("mancuso.") {
            let (p, psi_s) = c.mancuso.as_mut()?;
            match what {
                "friction" => p.mu = v,
                "pitch_radius" => p.pitch_radius = v,
                "contact_angle" => p.contact_angle = v,
                "crown_radius" => p.crown_radius = v,
                "sharpness" => *psi_s = v,
                _ => return None,
            }
        } else {
            match (name.split_once('_'), name) {
                (Some(("radial", what)), _) => set(&mut c.radial, what),
                (Some(("bending", what)), _) => set(&mut c.bending, what),
                (Some(("torsional", what)), _) => set(&mut c.torsion, what),
                (_, "backlash") => c.backlash = v,
                (_, "smoothing") => c.smoothing = v,
                _ => return None,
            }
        }
        Some(c)
    }

    /// `(torque on B, slope of the dead zone)` about the axis.
    fn torque<T: Real>(&self, phi: T, rate: T) -> T {
        let (g, dg) = dead_zone(phi, 0.5 * self.backlash, self.smoothing);
        -(g.scale(self.torsion.k) + dg * rate.scale(self.torsion.c))
    }

    /// Axial force on B and whether the teeth slide, for the committed slip `s`.
    fn axial_force<T: Real>(&self, d: T, rate: T, torque: T, s: f64) -> (T, bool) {
        let Some(a) = self.axial else {
            return (T::zero(), false);
        };
        let cap = torque
            .abs()
            .scale(a.mu / (a.radius * a.pressure_angle.cos()))
            + T::cst(a.f0);
        let el = -(d - T::cst(s)).scale(a.k);
        if el.abs().re() <= cap.re() {
            (el - rate.scale(a.c), false)
        } else if el.re() > 0.0 {
            (cap, true)
        } else {
            (-cap, true)
        }
    }

    fn loads<T: Real>(
        &self,
        k: &Kinematics<'_, T>,
    ) -> (super::Deflection<T>, Vector3<T>, Vector3<T>, T, bool) {
        let def = deflection(k, k.memory);
        let m = self.torque(def.twist, def.twist_rate);
        let (fx, sliding) = self.axial_force(def.d.x, def.d_rate.x, m, k.memory[TWIST_MEMORY]);
        let f = Vector3::new(
            fx,
            self.radial.force(def.d.y, def.d_rate.y),
            self.radial.force(def.d.z, def.d_rate.z),
        );
        let mut ft = Vector3::new(
            T::zero(),
            self.bending.force(def.tilt.y, def.tilt_rate.y),
            self.bending.force(def.tilt.z, def.tilt_rate.z),
        );
        if let Some((p, psi_s)) = &self.mancuso {
            let s2 = def.tilt.y * def.tilt.y + def.tilt.z * def.tilt.z;
            let sin_psi = (s2 + T::cst(1e-300)).sqrt();
            let reg = (s2 + T::cst(psi_s * psi_s)).sqrt();
            // |T| for the restoring in-plane moment, the signed torque for the normal one
            let (my, _) = mancuso_generic(m.abs(), sin_psi, def.cos_psi, p);
            let (_, mz) = mancuso_generic(m, sin_psi, def.cos_psi, p);
            // in-plane: along -tilt; normal plane: along -(e_x x tilt) = (0, tilt_z, -tilt_y)
            ft.y -= (my * def.tilt.y - mz * def.tilt.z) / reg;
            ft.z -= (my * def.tilt.z + mz * def.tilt.y) / reg;
        }
        (def, f, ft, m, sliding)
    }
}

impl Connector for GearCoupling {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "gear_coupling"
    }
    fn role(&self) -> Role {
        ROLE
    }
    fn params(&self) -> &[ParamInfo] {
        match (self.axial.is_some(), self.mancuso.is_some()) {
            (false, false) => &GEAR_COUPLING_PARAMS,
            (true, false) => &WITH_AXIAL,
            (false, true) => &WITH_MANCUSO,
            (true, true) => &WITH_BOTH,
        }
    }
    fn param(&self, index: usize) -> f64 {
        self.params()
            .get(index)
            .map_or(f64::NAN, |p| self.value(p.name))
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        self.with_value(self.params().get(index)?.name, value)
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn memory_len(&self) -> usize {
        TWIST_MEMORY + 1 // + axial slip (m)
    }
    fn validate(&self) -> Result<(), ElementError> {
        let params = self.params();
        check_params(params, |i| self.value(params[i].name))?;
        check_backlash(self.backlash, self.smoothing)
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        init_twist(k, mem);
        // the teeth start locked with the initial axial position unloaded
        mem[TWIST_MEMORY] = deflection(k, mem).d.x;
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        let (def, f, _, _, sliding) = self.loads(k);
        if sliding && let Some(a) = self.axial {
            // return mapping: the elastic part stays at the capacity
            mem[TWIST_MEMORY] = def.d.x + f.x / a.k;
        }
        commit_twist(k, mem);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (def, f, ft, m, _) = self.loads(k);
        apply(k, out, &def, &f, &ft, m);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let (def, f, ft, m, sliding) = self.loads(k);
        vec![
            Output::new("twist_rad", def.twist),
            Output::new("torque_nm", m),
            Output::new("axial_deflection_m", def.d.x),
            Output::new("axial_slip_m", k.memory[TWIST_MEMORY]),
            Output::new("axial_force_n", f.x),
            Output::new("friction_capacity_n", self.friction_capacity(m)),
            Output::new("sliding", if sliding { 1.0 } else { 0.0 }),
            Output::new("misalignment_rad", def.tilt.norm().asin()),
            Output::new("bending_moment_y_nm", ft.y),
            Output::new("bending_moment_z_nm", ft.z),
            Output::new("radial_force_y_n", f.y),
            Output::new("radial_force_z_n", f.z),
        ]
    }
}
