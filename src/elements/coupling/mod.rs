//! Shaft couplings (the couplings paper, "Modeling of ... couplings"; the UUV shaft paper,
//! eq. 4-6) as connectors between two markers, A on the driving side and B on the driven
//! side, with A's x axis along the shaft:
//! - [`flexible::FlexibleCoupling`]: elastomeric 6-DOF spring-damper (the UUV shaft paper
//!   eq. 4-6), torsion included;
//! - [`gear::GearCoupling`]: dental coupling, moment release with a lumped bending spring,
//!   Mancuso's friction moments (Fig. 24), torsional backlash, axial friction lock-up or
//!   sliding;
//! - [`disc::DiscCoupling`]: nonlinear axial force-deflection table (Fig. 31);
//! - [`diaphragm::DiaphragmCoupling`]: circular-plate bending stiffness (Figs. 28-29) and a
//!   speed-dependent axial stiffness table (Fig. 30);
//! - [`fluid::FluidCoupling`]: speed-dependent torsional stiffness and damping between two
//!   lumped inertias, no bending, shear or axial transfer (Figs. 33-34).
//!
//! A rigid flange is the engine's [`FixedJoint`](crate::elements::constraint::fixed::FixedJoint)
//! in the multibody model; for beam and transfer-matrix models [`FlangeEquivalent`] gives
//! the reduced-diameter segment with the lost mass added back (Fig. 21). Nonlinear couplings
//! enter linear analyses through [`linearization`] (the couplings paper, "Nonlinear
//! systems").
//!
//! Every coupling reports [`Role::Coupling`] and exposes its linear spring-dampers (and
//! the other numbers of its law) as parameters named as the scenario's `<coupling>`
//! attributes ([`ELASTOMERIC_PARAMS`], ...); tables and the diaphragm's plate (from which
//! its stiffnesses are derived) are not runtime parameters.
//!
//! # Kinematics shared by the couplings
//! Deflections are measured in A's frame: translation `d = R_A^T (p_B - p_A)`; tilt
//! `theta_s = e_x x b` of B's axis `b = R_A^T R_B e_x` (`|theta_s| = sin psi`, psi the
//! misalignment angle; its y and z components are the small tilts about y and z); twist
//! `phi` of B about A's x axis, unwrapped through any number of turns (element memory).
//! Forces derive from generalized forces `(F_d, f_tilt, m_twist)` conjugate to
//! `(d, theta_s, phi)`: on B a force `R_A F_d` at `p_B` and a moment
//! `R_A (Gamma^T f_tilt + g m_twist)`; on A the opposite force at the material point of A
//! at `p_B` and the opposite moment (Newton's third law about any point). For a law derived
//! from an energy these are its exact generalized forces (as in the bushing).

pub mod diaphragm;
pub mod disc;
pub mod flexible;
pub mod fluid;
pub mod gear;
pub mod linearization;

use crate::elements::torsional_spring::twist_gradient;
use crate::math::Real;
use crate::model::connector::{Kinematics, MarkerKin, relative_twist};
use crate::model::{ElementError, ParamInfo, Role, Rule, check_params};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// The role of every coupling.
pub(crate) const ROLE: Role = Role::Coupling;

const AXIAL_K: ParamInfo = ParamInfo::new("axial_stiffness", "N/m", Rule::NonNegative);
const AXIAL_C: ParamInfo = ParamInfo::new("axial_damping", "N s/m", Rule::NonNegative);
const RADIAL_K: ParamInfo = ParamInfo::new("radial_stiffness", "N/m", Rule::NonNegative);
const RADIAL_C: ParamInfo = ParamInfo::new("radial_damping", "N s/m", Rule::NonNegative);
const BENDING_K: ParamInfo = ParamInfo::new("bending_stiffness", "N m/rad", Rule::NonNegative);
const BENDING_C: ParamInfo = ParamInfo::new("bending_damping", "N m s/rad", Rule::NonNegative);
const TORSION_K: ParamInfo = ParamInfo::new("torsional_stiffness", "N m/rad", Rule::NonNegative);
const TORSION_C: ParamInfo = ParamInfo::new("torsional_damping", "N m s/rad", Rule::NonNegative);

/// The parameters of an elastomeric (flexible) coupling: its four spring-damper pairs.
pub const ELASTOMERIC_PARAMS: [ParamInfo; 8] = [
    AXIAL_K, AXIAL_C, RADIAL_K, RADIAL_C, BENDING_K, BENDING_C, TORSION_K, TORSION_C,
];
/// The parameters of a disc coupling (its axial stiffness is the table).
pub const DISC_PARAMS: [ParamInfo; 7] = [
    AXIAL_C, RADIAL_K, RADIAL_C, BENDING_K, BENDING_C, TORSION_K, TORSION_C,
];
/// The parameters of a diaphragm coupling with the plate's axial stiffness (its bending
/// and axial stiffness come from the plate).
pub const DIAPHRAGM_PARAMS: [ParamInfo; 5] = [RADIAL_K, RADIAL_C, BENDING_C, TORSION_K, TORSION_C];
/// The parameters of a diaphragm coupling with an axial stiffness-speed table.
pub const DIAPHRAGM_TABLE_PARAMS: [ParamInfo; 6] =
    [AXIAL_C, RADIAL_K, RADIAL_C, BENDING_C, TORSION_K, TORSION_C];
/// The parameters of a gear coupling's teeth: shear, bending release, torsion and backlash.
pub const GEAR_COUPLING_PARAMS: [ParamInfo; 8] = [
    RADIAL_K,
    RADIAL_C,
    BENDING_K,
    BENDING_C,
    TORSION_K,
    TORSION_C,
    ParamInfo::new("backlash", "rad", Rule::NonNegative),
    ParamInfo::new("smoothing", "rad", Rule::NonNegative),
];
/// The parameters of a gear coupling's axial lock-up and sliding (the scenario's
/// `<axial_friction>` child).
pub const AXIAL_FRICTION_PARAMS: [ParamInfo; 6] = [
    ParamInfo::new("axial_friction.stiffness", "N/m", Rule::Positive),
    ParamInfo::new("axial_friction.damping", "N s/m", Rule::NonNegative),
    ParamInfo::new("axial_friction.friction", "", Rule::NonNegative),
    ParamInfo::new("axial_friction.pitch_radius", "m", Rule::Positive),
    ParamInfo::new(
        "axial_friction.pressure_angle",
        "rad",
        Rule::HalfOpen {
            min: 0.0,
            max: FRAC_PI_2,
        },
    ),
    ParamInfo::new("axial_friction.friction_force", "N", Rule::NonNegative),
];
/// The parameters of Mancuso's moments (the scenario's `<mancuso>` child): the four of
/// [`MancusoParams`], then the switch-on sharpness angle.
pub const MANCUSO_PARAMS: [ParamInfo; 5] = [
    ParamInfo::new("mancuso.friction", "", Rule::NonNegative),
    ParamInfo::new("mancuso.pitch_radius", "m", Rule::Positive),
    ParamInfo::new(
        "mancuso.contact_angle",
        "rad",
        Rule::Within {
            min: 0.0,
            max: 2.0 * PI,
        },
    ),
    ParamInfo::new("mancuso.crown_radius", "m", Rule::NonNegative),
    ParamInfo::new("mancuso.sharpness", "rad", Rule::Positive),
];
/// The parameter of a fluid coupling (its coefficients are tables against speed).
pub const FLUID_PARAMS: [ParamInfo; 1] = [ParamInfo::new("slip", "rad/s", Rule::Finite)];

/// Every entry of a coefficient table (a stiffness or damping against speed) must be >= 0:
/// `what` names the table's quantity (e.g. "axial stiffness"), `unit` its unit.
pub fn check_coefficient_table(
    what: &str,
    unit: &'static str,
    values: &[f64],
) -> Result<(), ElementError> {
    let entry = ParamInfo::new("", unit, Rule::NonNegative);
    match values.iter().find(|v| !entry.rule.accepts(**v)) {
        Some(v) => Err(ElementError::OutOfRange {
            parameter: format!("{what} table entry"),
            value: *v,
            requirement: entry.rule,
            unit,
        }),
        None => Ok(()),
    }
}

/// Deflections of B relative to A and their rates, in A's frame.
#[derive(Clone, Copy, Debug)]
pub struct Deflection<T: Real> {
    /// translation `d = R_A^T (p_B - p_A)` (m)
    pub d: Vector3<T>,
    /// its rate (velocity of B's origin relative to A's material point there)
    pub d_rate: Vector3<T>,
    /// tilt `e_x x b` (its x component is zero)
    pub tilt: Vector3<T>,
    /// tilt rate
    pub tilt_rate: Vector3<T>,
    /// `cos psi = e_x . b`
    pub cos_psi: T,
    /// twist about A's x axis (rad), unwrapped, relative to the initial twist
    pub twist: T,
    /// twist rate (rad/s)
    pub twist_rate: T,
    /// spin speed of A about its x axis (rad/s)
    pub spin_a: T,
    /// spin speed of B about A's x axis (rad/s)
    pub spin_b: T,
    /// `Gamma` with `d tilt = Gamma eps`
    gamma: Matrix3<T>,
    /// twist gradient `g` with `d phi = g . eps`
    grad: Vector3<T>,
}

/// Memory layout shared by the couplings: `[unwrapped twist at the last accepted step,
/// initial twist]`.
pub(crate) const TWIST_MEMORY: usize = 2;

/// Initial twist memory.
pub(crate) fn init_twist(k: &Kinematics<'_, f64>, mem: &mut [f64]) {
    let phi = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), 0.0);
    mem[0] = phi;
    mem[1] = phi;
}

/// Commit the unwrapped twist.
pub(crate) fn commit_twist(k: &Kinematics<'_, f64>, mem: &mut [f64]) {
    mem[0] = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), mem[0]);
}

/// The deflection of marker 1 relative to marker 0 (`mem[0..2]` the twist memory).
pub fn deflection<T: Real>(k: &Kinematics<'_, T>, mem: &[f64]) -> Deflection<T> {
    let (a, b): (&MarkerKin<T>, &MarkerKin<T>) = (k.marker(0), k.marker(1));
    let ra_t = a.rotation.transpose();
    let u = b.position - a.position;
    let d = ra_t * u;
    let va_at_pb = a.velocity + a.angular_velocity.cross(&u);
    let d_rate = ra_t * (b.velocity - va_at_pb);
    let w_rel = ra_t * (b.angular_velocity - a.angular_velocity);
    let e = Vector3::new(T::one(), T::zero(), T::zero());
    let bax = (ra_t * b.rotation) * e;
    let tilt = e.cross(&bax);
    let cos_psi = e.dot(&bax);
    // d(e x b) = ((e . b) I - b e^T) eps (the bushing's free-spin map)
    let gamma = Matrix3::identity() * cos_psi - bax * e.transpose();
    let tilt_rate = gamma * w_rel;
    let twist = relative_twist(a, b, &Vector3::x(), mem[0]) - T::cst(mem[1]);
    let grad = twist_gradient(a, b, &e);
    let twist_rate = grad.dot(&w_rel);
    let ax = a.rotation.column(0).into_owned();
    let spin_a = ax.dot(&a.angular_velocity);
    let spin_b = ax.dot(&b.angular_velocity);
    Deflection {
        d,
        d_rate,
        tilt,
        tilt_rate,
        cos_psi,
        twist,
        twist_rate,
        spin_a,
        spin_b,
        gamma,
        grad,
    }
}

/// Apply generalized forces conjugate to `(d, tilt, twist)` (force on B in A's frame, tilt
/// moment, twist torque) to B and, reversed, to A.
pub fn apply<T: Real>(
    k: &Kinematics<'_, T>,
    out: &mut crate::model::connector::ConnectorOut<'_, T>,
    def: &Deflection<T>,
    f_d: &Vector3<T>,
    f_tilt: &Vector3<T>,
    m_twist: T,
) {
    let ra = k.marker(0).rotation;
    let f_b = ra * f_d;
    let m_b = ra * (def.gamma.transpose() * f_tilt + def.grad * m_twist);
    k.apply_force(out, 1, &f_b);
    k.apply_moment(out, 1, &m_b);
    let u = k.marker(1).position - k.marker(0).position;
    k.apply_force(out, 0, &-f_b);
    k.apply_moment(out, 0, &-(m_b + u.cross(&f_b)));
}

/// A linear spring-damper pair `(stiffness, damping)` (SI).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct KC {
    /// stiffness (N/m, N m/rad)
    pub k: f64,
    /// viscous damping (N s/m, N m s/rad)
    pub c: f64,
}

impl KC {
    /// A spring-damper.
    pub fn new(k: f64, c: f64) -> Self {
        Self { k, c }
    }
    /// `-(k x + c v)`.
    #[inline]
    pub(crate) fn force<T: Real>(&self, x: T, v: T) -> T {
        -(x.scale(self.k) + v.scale(self.c))
    }
}

/// Mancuso's moments of a misaligned gear (dental) coupling (the couplings paper, Fig. 24):
/// `M_y = (M_x / R) ((mu / 3) R sin(chi/2) cos psi + R_c sin psi)` in the plane of the
/// misalignment and
/// `M_z = M_x (sin psi + mu cos psi) sqrt(R^2 - (R/3 sin(chi/2))^2) / (R (cos psi - mu sin psi))`
/// in the plane normal to it, for transmitted torque `M_x` (N m), misalignment `psi` (rad),
/// friction coefficient `mu`, pitch radius `R` (m), angle `chi` subtended by the tooth
/// contact range (rad) and hub tooth curvature radius `R_c` (m). Returns `(M_y, M_z)`.
pub fn mancuso_moments(
    torque: f64,
    misalignment: f64,
    mu: f64,
    pitch_radius: f64,
    contact_angle: f64,
    crown_radius: f64,
) -> (f64, f64) {
    mancuso_generic(
        torque,
        misalignment.sin(),
        misalignment.cos(),
        &MancusoParams {
            mu,
            pitch_radius,
            contact_angle,
            crown_radius,
        },
    )
}

/// The parameters of [`mancuso_moments`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MancusoParams {
    /// tooth friction coefficient
    pub mu: f64,
    /// pitch radius R (m)
    pub pitch_radius: f64,
    /// angle subtended by the tooth contact range chi (rad)
    pub contact_angle: f64,
    /// hub tooth crowning radius R_c (m)
    pub crown_radius: f64,
}

impl MancusoParams {
    /// Its values in the order of [`MANCUSO_PARAMS`] (the first four).
    pub(crate) fn values(&self) -> [f64; 4] {
        [
            self.mu,
            self.pitch_radius,
            self.contact_angle,
            self.crown_radius,
        ]
    }

    /// Check the parameters against their rules ([`MANCUSO_PARAMS`]).
    pub fn validate(&self) -> Result<(), ElementError> {
        let v = self.values();
        check_params(MANCUSO_PARAMS.split_at(4).0, |i| v[i])
    }
}

/// Fig. 24 in terms of `sin psi`, `cos psi` (generic over the scalar for the connector).
pub(crate) fn mancuso_generic<T: Real>(
    torque: T,
    sin_psi: T,
    cos_psi: T,
    p: &MancusoParams,
) -> (T, T) {
    let r = p.pitch_radius;
    let s = (0.5 * p.contact_angle).sin();
    let my =
        torque.scale(1.0 / r) * (cos_psi.scale(p.mu / 3.0 * r * s) + sin_psi.scale(p.crown_radius));
    let root = (r * r - (r / 3.0 * s).powi(2)).sqrt();
    let mz = torque * (sin_psi + cos_psi.scale(p.mu)).scale(root)
        / ((cos_psi - sin_psi.scale(p.mu)).scale(r));
    (my, mz)
}

/// A rigid flange coupling for beam and transfer-matrix models (the couplings paper, Fig.
/// 21): an
/// equivalent shaft segment of reduced diameter over the flange length, which carries the
/// flange's effective stiffness, with the mass the reduction removes added back as two
/// equal lumped masses at the segment ends (statically equivalent: same total and centre).
///
/// The effective diameter ratio (the couplings paper, Fig. 22, from the FLANGE program,
/// applies to solid shafts of equal diameter under Ref. (11) proportions) is an input: the
/// figure's data are not in the paper's text.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlangeEquivalent {
    /// diameter of the equivalent segment (m)
    pub diameter: f64,
    /// length of the flange pair (m)
    pub length: f64,
    /// mass added at each end (kg)
    pub end_mass: f64,
    /// polar inertia added at each end (kg m^2)
    pub end_polar_inertia: f64,
    /// diametral inertia added at each end (kg m^2), about the end's own centre
    pub end_diametral_inertia: f64,
}

impl FlangeEquivalent {
    /// From the shaft diameter, the flange outer diameter and length (both flanges
    /// together), the effective diameter ratio `d_eff / d_shaft` and the density.
    pub fn new(
        shaft_diameter: f64,
        flange_diameter: f64,
        flange_length: f64,
        effective_ratio: f64,
        density: f64,
    ) -> Result<Self, ElementError> {
        for (name, unit, v) in [
            ("shaft diameter", "m", shaft_diameter),
            ("flange diameter", "m", flange_diameter),
            ("flange length", "m", flange_length),
            ("effective diameter ratio", "", effective_ratio),
            ("density", "kg/m^3", density),
        ] {
            ParamInfo::new(name, unit, Rule::Positive).check(v)?;
        }
        let d = effective_ratio * shaft_diameter;
        if d > flange_diameter {
            return Err(ElementError::inconsistent(format!(
                "the equivalent diameter {d} exceeds the flange diameter {flange_diameter}"
            )));
        }
        let pi = std::f64::consts::PI;
        let lost_area = pi / 4.0 * (flange_diameter.powi(2) - d * d);
        let lost_mass = density * lost_area * flange_length;
        let lost_polar =
            density * pi / 32.0 * (flange_diameter.powi(4) - d.powi(4)) * flange_length;
        Ok(Self {
            diameter: d,
            length: flange_length,
            end_mass: 0.5 * lost_mass,
            end_polar_inertia: 0.5 * lost_polar,
            // each half a thin disk of half the length about its own centre: Ip/2 + m l^2/12
            end_diametral_inertia: 0.5 * (0.5 * lost_polar)
                + 0.5 * lost_mass * (0.5 * flange_length).powi(2) / 12.0,
        })
    }
}
