//! Transfer-matrix method (seed 000, "Transfer Matrices", Figs. 15-20, eq. 4-6) for axial,
//! torsional and bending vibration of shaft lines with lumped couplings, supports and
//! geared branches.
//!
//! A [`Chain`] is a start boundary, a list of [`Item`]s (uniform [`Field`]s, lumped
//! [`Point`]s, named stations, geared [`Branch`]es) and an end boundary. The state after the
//! whole chain is `s_n = T_n s_0` with `T_n = F_n P_{n-1} ... P_1 F_1` (eq. 4-5) and
//! `P = I + D` (eq. 6).
//!
//! # Intermediate conditions without loss of precision
//! Rigid supports, pure moment releases, separations and branches add unknowns (a
//! reaction, a slope jump, the far side's state, a branch torque) and conditions (zero
//! deflection, zero moment, ...). The state is carried as `s = S u + s_p` over the current
//! unknowns `u` (and a particular part `s_p` for loads and support offsets); every
//! condition is eliminated as soon as it appears by pivoting on its largest coefficient,
//! and in bending the columns of `S` are re-orthonormalised after every field step (the
//! growing `cosh` solutions otherwise swamp the decaying ones on long lines, the classical
//! weakness of the method). Each elimination or change of basis multiplies the boundary
//! determinant by a known factor whose sign is tracked, so [`determinant`] keeps the sign
//! of the true boundary determinant and its zeros, with no poles (no branch is ever
//! divided out).
//!
//! # Free vibration that misses no root
//! [`free_vibration`] brackets sign changes of the determinant on a frequency grid, refines
//! each by bisection, and checks the result against the Sturm count (negative pivots of
//! `K - lambda M`) of an independent finite-element model of the same chain, meshed finely
//! enough to be an accurate upper bound: between consecutive roots, and at the top of the
//! band, the counts must agree; an interval that holds more FE eigenvalues than roots is
//! searched again on a finer grid (and for touching double roots), and if roots are still
//! missing the call fails with [`TmmError::MissedRoots`] instead of returning a short list.
//!
//! ```
//! use driveline::analyses::tmm::{Boundary, Chain, Field, FreeVibrationOptions, Motion, free_vibration};
//! // steel shaft 1 m, fixed-free: f_n = (2n - 1) c / 4L with c = sqrt(G / rho)
//! let (g, rho, d) = (80.8e9_f64, 7850.0_f64, 0.05_f64);
//! let ip = std::f64::consts::PI * d.powi(4) / 32.0;
//! let chain = Chain::new(Motion::Torsional, Boundary::Fixed)
//!     .field(Field::Shaft { length: 1.0, gj: g * ip, inertia_per_length: rho * ip })
//!     .end(Boundary::Free);
//! let fv = free_vibration(&chain, &FreeVibrationOptions::up_to(5000.0)).unwrap();
//! let c = (g / rho).sqrt();
//! assert!((fv.modes[0].frequency_hz / (c / 4.0) - 1.0).abs() < 1e-10);
//! assert!(fv.check.unwrap().passed);
//! ```

mod check;
pub mod couplings;
pub mod from_spec;
pub mod matrices;
mod propagate;
mod search;

pub use search::{FreeVibration, FreeVibrationOptions, RootCheck, TmmMode, free_vibration};

use crate::fe::{Material, Section};
use serde::{Deserialize, Serialize};

/// Complex scalar of the frequency-domain analyses.
pub type C64 = nalgebra::Complex<f64>;

/// Complex numbers as `[re, im]` in serialised data.
mod c64_serde {
    use super::C64;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};
    pub fn serialize<S: Serializer>(c: &C64, s: S) -> Result<S::Ok, S::Error> {
        [c.re, c.im].serialize(s)
    }
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<C64, D::Error> {
        let [re, im] = <[f64; 2]>::deserialize(d)?;
        Ok(C64::new(re, im))
    }
}

/// Errors of the transfer-matrix analyses.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TmmError {
    /// An item has an invalid parameter or does not belong to the chain's motion.
    #[error("transfer-matrix chain, {item}: {why}")]
    InvalidItem {
        /// where in the chain (e.g. `item 3 (field)`, `branch 1 / item 0`)
        item: String,
        /// what is wrong
        why: String,
    },
    /// Options are out of range.
    #[error("transfer-matrix options: {0}")]
    InvalidOptions(String),
    /// The boundary matrix is singular at a forcing frequency (a natural frequency of the
    /// undamped chain) or the chain is a mechanism under static load.
    #[error(
        "the boundary matrix is singular at {frequency_hz} Hz (a natural frequency, or a mechanism under static load)"
    )]
    Singular {
        /// the frequency
        frequency_hz: f64,
    },
    /// The finite-element Sturm count finds more natural frequencies than the root search.
    #[error(
        "root search missed natural frequencies: {fe_count} FE eigenvalues but {found} TMM roots in ({low_hz}, {high_hz}) Hz"
    )]
    MissedRoots {
        /// lower end of the interval, Hz
        low_hz: f64,
        /// upper end of the interval, Hz
        high_hz: f64,
        /// eigenvalues of the checking FE model in it
        fe_count: usize,
        /// roots found in it
        found: usize,
    },
    /// The finite-element check failed.
    #[error(transparent)]
    Fe(#[from] crate::fe::FeError),
    /// The Sturm count of the finite-element check failed.
    #[error(transparent)]
    Eigen(#[from] crate::math::EigenError),
}

/// Which motion a chain describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Motion {
    /// Axial vibration, state `{u, N}`.
    Axial,
    /// Torsional vibration, state `{phi, Q}`.
    Torsional,
    /// Bending in one plane, state `{w, theta, M, V}`.
    Bending,
}

impl Motion {
    /// Length of the state vector.
    pub fn dim(self) -> usize {
        match self {
            Motion::Bending => 4,
            _ => 2,
        }
    }
    /// Names of the state components (SI units).
    pub fn state_names(self) -> &'static [&'static str] {
        match self {
            Motion::Axial => &["u_m", "n_n"],
            Motion::Torsional => &["phi_rad", "q_nm"],
            Motion::Bending => &["w_m", "theta_rad", "m_nm", "v_n"],
        }
    }
}

/// End conditions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Boundary {
    /// Free: `N = 0` / `Q = 0`; bending `M = V = 0`.
    Free,
    /// Axial or torsion: displacement held (`u = 0` / `phi = 0`).
    Fixed,
    /// Bending: `w = 0`, `M = 0`.
    Pinned,
    /// Bending: `w = 0`, `theta = 0`.
    Clamped,
    /// Bending: `theta = 0`, `V = 0` (sliding clamp, symmetry plane).
    Guided,
}

impl Boundary {
    /// State components that vanish (indices into the state vector), or `None` if the
    /// boundary does not apply to the motion.
    pub(crate) fn zero_components(self, motion: Motion) -> Option<&'static [usize]> {
        match (motion, self) {
            (Motion::Bending, Boundary::Free) => Some(&[2, 3]),
            (Motion::Bending, Boundary::Pinned) => Some(&[0, 2]),
            (Motion::Bending, Boundary::Clamped) => Some(&[0, 1]),
            (Motion::Bending, Boundary::Guided) => Some(&[1, 3]),
            (Motion::Bending, Boundary::Fixed) => None,
            (_, Boundary::Free) => Some(&[1]),
            (_, Boundary::Fixed) => Some(&[0]),
            _ => None,
        }
    }
}

/// A linear spring-damper: complex stiffness `k (1 + i eta) + i omega c` (seed 000 Figs.
/// 18-19: springs, dampers, and hysteretic loss).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spring {
    /// stiffness (N/m, N m/rad)
    pub stiffness: f64,
    /// viscous damping (N s/m, N m s/rad)
    pub damping: f64,
    /// hysteretic loss factor
    pub loss_factor: f64,
}

impl Spring {
    /// An undamped spring.
    pub fn new(stiffness: f64) -> Self {
        Self {
            stiffness,
            damping: 0.0,
            loss_factor: 0.0,
        }
    }
    /// A spring with viscous damping.
    pub fn damped(stiffness: f64, damping: f64) -> Self {
        Self {
            stiffness,
            damping,
            loss_factor: 0.0,
        }
    }
    /// Complex stiffness at `omega` (rad/s).
    pub fn at(&self, omega: f64) -> C64 {
        C64::new(
            self.stiffness,
            self.stiffness * self.loss_factor + omega * self.damping,
        )
    }
    fn validate(&self) -> Result<(), String> {
        for (n, v) in [
            ("stiffness", self.stiffness),
            ("damping", self.damping),
            ("loss factor", self.loss_factor),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{n} must be finite and >= 0, got {v}"));
            }
        }
        Ok(())
    }
}

/// A uniform beam segment in bending.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BeamField {
    /// length (m)
    pub length: f64,
    /// bending stiffness EI (N m^2)
    pub ei: f64,
    /// mass per length (kg/m)
    pub mass_per_length: f64,
    /// shear stiffness `k G A` (N); `None` for Euler-Bernoulli (no shear deformation)
    pub shear_stiffness: Option<f64>,
    /// rotary inertia per length `rho I` (kg m); 0 for Euler-Bernoulli
    pub rotary_inertia_per_length: f64,
    /// distributed load `q` (N/m, in +w) for forced response and statics (gravity)
    pub load_per_length: f64,
}

/// A uniform segment (the field matrices of seed 000 Figs. 15-17).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Field {
    /// Axial rod (Fig. 15).
    Rod {
        /// length (m)
        length: f64,
        /// axial stiffness EA (N)
        ea: f64,
        /// mass per length (kg/m)
        mass_per_length: f64,
    },
    /// Torsional shaft (Fig. 16).
    Shaft {
        /// length (m)
        length: f64,
        /// torsional stiffness G J (N m^2)
        gj: f64,
        /// polar mass moment per length `rho Ip` (kg m)
        inertia_per_length: f64,
    },
    /// Beam in bending (Fig. 17; Timoshenko when `shear_stiffness` is set).
    Beam(BeamField),
}

impl Field {
    /// Axial rod of a section and material.
    pub fn rod(length: f64, section: &Section, material: &Material) -> Self {
        Field::Rod {
            length,
            ea: material.e() * section.area(),
            mass_per_length: material.density() * section.area(),
        }
    }
    /// Torsional shaft of a section and material (`G J`, `rho Ip`).
    pub fn shaft(length: f64, section: &Section, material: &Material) -> Self {
        Field::Shaft {
            length,
            gj: material.g() * section.j(),
            inertia_per_length: material.density() * section.polar(),
        }
    }
    /// Euler-Bernoulli beam (bending about the section's `z` axis, `Iz`).
    pub fn euler_bernoulli(length: f64, section: &Section, material: &Material) -> Self {
        Field::Beam(BeamField {
            length,
            ei: material.e() * section.iz(),
            mass_per_length: material.density() * section.area(),
            shear_stiffness: None,
            rotary_inertia_per_length: 0.0,
            load_per_length: 0.0,
        })
    }
    /// Timoshenko beam with rotary inertia; shear coefficient from the section (Cowper).
    pub fn timoshenko(
        length: f64,
        section: &Section,
        material: &Material,
    ) -> Result<Self, crate::fe::FeError> {
        let (ky, _) = section.shear_coefficients(material)?;
        Ok(Field::Beam(BeamField {
            length,
            ei: material.e() * section.iz(),
            mass_per_length: material.density() * section.area(),
            shear_stiffness: Some(ky * material.g() * section.area()),
            rotary_inertia_per_length: material.density() * section.iz(),
            load_per_length: 0.0,
        }))
    }
    /// The same field with a distributed load (N/m; bending only, ignored otherwise).
    pub fn with_load(self, q: f64) -> Self {
        match self {
            Field::Beam(mut b) => {
                b.load_per_length = q;
                Field::Beam(b)
            }
            f => f,
        }
    }
    /// Length (m).
    pub fn length(&self) -> f64 {
        match self {
            Field::Rod { length, .. } | Field::Shaft { length, .. } => *length,
            Field::Beam(b) => b.length,
        }
    }
    /// Mass (kg) or, for a shaft, polar mass moment (kg m^2) of the segment.
    pub fn mass(&self) -> f64 {
        match self {
            Field::Rod {
                length,
                mass_per_length,
                ..
            } => length * mass_per_length,
            Field::Shaft {
                length,
                inertia_per_length,
                ..
            } => length * inertia_per_length,
            Field::Beam(b) => b.length * b.mass_per_length,
        }
    }
    fn motion(&self) -> Motion {
        match self {
            Field::Rod { .. } => Motion::Axial,
            Field::Shaft { .. } => Motion::Torsional,
            Field::Beam(_) => Motion::Bending,
        }
    }
    fn validate(&self) -> Result<(), String> {
        let pos = |n: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{n} must be finite and > 0, got {v}"))
            }
        };
        let nonneg = |n: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("{n} must be finite and >= 0, got {v}"))
            }
        };
        match *self {
            Field::Rod {
                length,
                ea,
                mass_per_length,
            } => {
                pos("length", length)?;
                pos("EA", ea)?;
                nonneg("mass per length", mass_per_length)
            }
            Field::Shaft {
                length,
                gj,
                inertia_per_length,
            } => {
                pos("length", length)?;
                pos("GJ", gj)?;
                nonneg("inertia per length", inertia_per_length)
            }
            Field::Beam(b) => {
                pos("length", b.length)?;
                pos("EI", b.ei)?;
                nonneg("mass per length", b.mass_per_length)?;
                nonneg("rotary inertia per length", b.rotary_inertia_per_length)?;
                if let Some(k) = b.shear_stiffness {
                    pos("shear stiffness", k)?;
                }
                if !b.load_per_length.is_finite() {
                    return Err("distributed load is not finite".into());
                }
                Ok(())
            }
        }
    }
}

/// A lumped element at a point (discontinuity matrices, seed 000 Figs. 18-20).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Point {
    /// Lumped mass (kg): axial, or bending translation (Fig. 18).
    Mass(f64),
    /// Lumped inertia (kg m^2): polar in torsion (Fig. 19), diametral (rotary) in bending.
    Inertia(f64),
    /// Spring-damper to ground: axial, torsional, or bending translation.
    Ground(Spring),
    /// Rotational spring-damper to ground (bending only).
    GroundRotation(Spring),
    /// In-line spring-damper (axial or torsion): the two sides move apart by `N / k*`
    /// (Figs. 18-19). A flexible coupling, a fluid coupling's dynamic stiffness.
    Series(Spring),
    /// Moment release (bending): with a lumped bending spring, `theta+ - theta- = M/K`
    /// (Fig. 20, a gear coupling); `None` is a pure hinge (`M = 0`, free slope jump).
    Hinge(Option<Spring>),
    /// Rigid support: the displacement is held at `offset` (m or rad; bearing offsets in
    /// alignment, 0 for vibration) and an unknown reaction acts.
    Support {
        /// prescribed displacement (m, rad); only loads a forced or static solution
        offset: f64,
    },
    /// No transmission at all: both sides free (a fluid coupling in bending, seed 000).
    Separation,
    /// External harmonic force (N, axial or bending) or torque (N m, torsion), amplitude
    /// (complex: phase) in the positive displacement direction; serialised as `[re, im]`.
    Force(#[serde(with = "c64_serde")] C64),
    /// External harmonic moment (bending), N m, about +theta; serialised as `[re, im]`.
    Moment(#[serde(with = "c64_serde")] C64),
}

impl Point {
    fn validate(&self, motion: Motion) -> Result<(), String> {
        let bending = motion == Motion::Bending;
        let need = |ok: bool, what: &str| {
            if ok {
                Ok(())
            } else {
                Err(format!("{what} does not apply to {motion:?} motion"))
            }
        };
        match self {
            Point::Mass(m) | Point::Inertia(m) => {
                if !(m.is_finite() && *m >= 0.0) {
                    return Err(format!(
                        "lumped mass/inertia must be finite and >= 0, got {m}"
                    ));
                }
                // axial chains have no inertia, torsional ones no translational mass
                let misplaced = (motion == Motion::Axial && matches!(self, Point::Inertia(_)))
                    || (motion == Motion::Torsional && matches!(self, Point::Mass(_)));
                need(!misplaced, "this lumped element")
            }
            Point::Ground(s) => s.validate(),
            Point::GroundRotation(s) => {
                s.validate()?;
                need(bending, "a rotational spring to ground")
            }
            Point::Series(s) => {
                s.validate()?;
                if s.stiffness == 0.0 && s.damping == 0.0 && s.loss_factor == 0.0 {
                    return Err(
                        "an in-line spring needs stiffness or damping (use Separation for none)"
                            .into(),
                    );
                }
                need(!bending, "an in-line spring (use Hinge in bending)")
            }
            Point::Hinge(s) => {
                if let Some(s) = s {
                    s.validate()?;
                }
                need(bending, "a moment release")
            }
            Point::Support { offset } => {
                if offset.is_finite() {
                    Ok(())
                } else {
                    Err("support offset is not finite".into())
                }
            }
            Point::Separation => Ok(()),
            Point::Force(f) => {
                if f.re.is_finite() && f.im.is_finite() {
                    Ok(())
                } else {
                    Err("force is not finite".into())
                }
            }
            Point::Moment(f) => {
                if !(f.re.is_finite() && f.im.is_finite()) {
                    return Err("moment is not finite".into());
                }
                need(bending, "a point moment")
            }
        }
    }
}

/// A geared branch (axial or torsion): a sub-chain attached at the current station through
/// a signed ratio `r = phi_branch / phi_main` (e.g. `-z_main / z_branch` for an external
/// mesh). The branch's torque acts on the main chain multiplied by `r` (virtual work).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Branch {
    /// signed ratio of branch to main displacement at the junction
    pub ratio: f64,
    /// the branch's items, from the junction outwards
    pub items: Vec<Item>,
    /// the condition at the branch's far end
    pub end: Boundary,
}

impl Branch {
    /// A branch with ratio `ratio` and no items yet (free far end).
    pub fn new(ratio: f64) -> Self {
        Self {
            ratio,
            items: Vec::new(),
            end: Boundary::Free,
        }
    }
    /// Append a field.
    pub fn field(mut self, f: Field) -> Self {
        self.items.push(Item::Field(f));
        self
    }
    /// Append a point element.
    pub fn point(mut self, p: Point) -> Self {
        self.items.push(Item::Point(p));
        self
    }
    /// Append a named station.
    pub fn station(mut self, name: &str) -> Self {
        self.items.push(Item::Station(name.into()));
        self
    }
    /// Set the far-end condition.
    pub fn end(mut self, b: Boundary) -> Self {
        self.end = b;
        self
    }
}

/// One item of a chain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Item {
    /// A uniform segment.
    Field(Field),
    /// A lumped element.
    Point(Point),
    /// A named station (no physics; its state is reported under this name).
    Station(String),
    /// A geared branch attached here.
    Branch(Branch),
}

/// A chain: start boundary, items, end boundary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Chain {
    /// the motion
    pub motion: Motion,
    /// condition at the start (x = 0)
    pub start: Boundary,
    /// items in order
    pub items: Vec<Item>,
    /// condition at the end
    pub end: Boundary,
}

impl Chain {
    /// An empty chain with a start boundary; the end defaults to free.
    pub fn new(motion: Motion, start: Boundary) -> Self {
        Self {
            motion,
            start,
            items: Vec::new(),
            end: Boundary::Free,
        }
    }
    /// Append a field.
    pub fn field(mut self, f: Field) -> Self {
        self.items.push(Item::Field(f));
        self
    }
    /// Append a point element.
    pub fn point(mut self, p: Point) -> Self {
        self.items.push(Item::Point(p));
        self
    }
    /// Append a named station.
    pub fn station(mut self, name: &str) -> Self {
        self.items.push(Item::Station(name.into()));
        self
    }
    /// Append a branch.
    pub fn branch(mut self, b: Branch) -> Self {
        self.items.push(Item::Branch(b));
        self
    }
    /// Set the end condition.
    pub fn end(mut self, b: Boundary) -> Self {
        self.end = b;
        self
    }
    /// Total length of the main chain (m).
    pub fn length(&self) -> f64 {
        self.items
            .iter()
            .map(|i| match i {
                Item::Field(f) => f.length(),
                _ => 0.0,
            })
            .sum()
    }

    /// Check every item against the motion; errors name the item.
    pub fn validate(&self) -> Result<(), TmmError> {
        let m = self.motion;
        let bad = |item: String, why: String| TmmError::InvalidItem { item, why };
        for (what, b) in [("start", self.start), ("end", self.end)] {
            if b.zero_components(m).is_none() {
                return Err(bad(
                    format!("{what} boundary"),
                    format!("{b:?} does not apply to {m:?} motion"),
                ));
            }
        }
        fn walk(
            items: &[Item],
            m: Motion,
            prefix: &str,
            bad: &dyn Fn(String, String) -> TmmError,
        ) -> Result<(), TmmError> {
            for (i, it) in items.iter().enumerate() {
                let at = format!("{prefix}item {i}");
                match it {
                    Item::Field(f) => {
                        if f.motion() != m {
                            return Err(bad(
                                at,
                                format!("a {:?} field in a {m:?} chain", f.motion()),
                            ));
                        }
                        f.validate().map_err(|w| bad(at.clone(), w))?;
                    }
                    Item::Point(p) => p.validate(m).map_err(|w| bad(at.clone(), w))?,
                    Item::Station(_) => {}
                    Item::Branch(b) => {
                        if m == Motion::Bending {
                            return Err(bad(
                                at,
                                "branches apply to axial and torsional chains".into(),
                            ));
                        }
                        if !(b.ratio.is_finite() && b.ratio != 0.0) {
                            return Err(bad(
                                at,
                                format!("ratio must be finite and non-zero, got {}", b.ratio),
                            ));
                        }
                        if b.end.zero_components(m).is_none() {
                            return Err(bad(at, format!("branch end {:?} does not apply", b.end)));
                        }
                        walk(&b.items, m, &format!("{at} / branch "), bad)?;
                    }
                }
            }
            Ok(())
        }
        walk(&self.items, m, "", &bad)
    }
}

/// Where a reported state sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StationKind {
    /// the start of the chain or branch
    Start,
    /// just before a point element
    BeforePoint,
    /// just after a point element
    AfterPoint,
    /// inside a field (sampled)
    InField,
    /// at the end of a field
    FieldEnd,
    /// a named station
    Named,
}

/// The state at one station of a solved chain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StationState {
    /// branch path (indices of the branch items, outermost first); empty on the main chain
    pub branch: Vec<usize>,
    /// index of the item in its chain (or branch) the station belongs to
    pub item: usize,
    /// station kind
    pub kind: StationKind,
    /// name of a named station
    pub name: Option<String>,
    /// whether the point element is a rigid support (its reaction is the jump across it)
    pub support: bool,
    /// position along the chain from its start (a branch: from its junction), m
    pub x: f64,
    /// real parts of the state components ([`Motion::state_names`])
    pub re: Vec<f64>,
    /// imaginary parts
    pub im: Vec<f64>,
}

/// A solved chain: states along it (a forced response, a static solution, a mode shape).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Response {
    /// the motion
    pub motion: Motion,
    /// forcing frequency (Hz); 0 for statics
    pub frequency_hz: f64,
    /// states in chain order (branches after their junction)
    pub stations: Vec<StationState>,
}

impl Response {
    /// The state at the named station, as complex numbers.
    pub fn at(&self, name: &str) -> Option<Vec<C64>> {
        self.stations
            .iter()
            .find(|s| s.name.as_deref() == Some(name))
            .map(|s| {
                s.re.iter()
                    .zip(&s.im)
                    .map(|(r, i)| C64::new(*r, *i))
                    .collect()
            })
    }
    /// The reactions of the supports of the main chain, in order: `(x, reaction)`, the
    /// force (moment) the support exerts on the chain (+ displacement direction).
    pub fn reactions(&self) -> Vec<(f64, C64)> {
        self.support_jumps(&[])
    }
    fn support_jumps(&self, branch: &[usize]) -> Vec<(f64, C64)> {
        let f = self.motion.dim() - 1;
        let mut out = Vec::new();
        let sts: Vec<&StationState> = self
            .stations
            .iter()
            .filter(|s| s.branch == branch)
            .collect();
        for w in sts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a.kind == StationKind::BeforePoint
                && b.kind == StationKind::AfterPoint
                && a.item == b.item
                && a.support
            {
                let ja = C64::new(a.re[f], a.im[f]);
                let jb = C64::new(b.re[f], b.im[f]);
                // bending: V+ = V- + R; axial/torsion: N+ = N- - R
                let r = if self.motion == Motion::Bending {
                    jb - ja
                } else {
                    ja - jb
                };
                out.push((a.x, r));
            }
        }
        out
    }
}

/// Evaluate the boundary determinant at `frequency_hz` (undamped or damped; real for an
/// undamped chain). Its zeros are the natural frequencies; its sign is that of the true
/// determinant of the conditions (see the module docs).
pub fn determinant(chain: &Chain, frequency_hz: f64) -> Result<C64, TmmError> {
    chain.validate()?;
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    Ok(propagate::determinant(chain, omega, false))
}

/// Options of [`forced_response`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct ResponseOptions {
    /// largest spacing of the reported states inside fields (m); `None`: field ends only
    pub sample_spacing: Option<f64>,
}

/// Steady harmonic response at `frequency_hz` to the chain's loads (point forces and
/// moments, distributed loads, support offsets): complex amplitudes along the chain.
/// At 0 Hz this is the static solution (shaft alignment).
pub fn forced_response(
    chain: &Chain,
    frequency_hz: f64,
    options: &ResponseOptions,
) -> Result<Response, TmmError> {
    chain.validate()?;
    if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
        return Err(TmmError::InvalidOptions(format!(
            "frequency must be finite and >= 0, got {frequency_hz}"
        )));
    }
    if let Some(h) = options.sample_spacing
        && !(h.is_finite() && h > 0.0)
    {
        return Err(TmmError::InvalidOptions(format!(
            "sample spacing must be finite and > 0, got {h}"
        )));
    }
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    propagate::solve(
        chain,
        omega,
        propagate::Solve::Forced,
        options.sample_spacing,
    )
    .map(|(mut r, _)| {
        r.frequency_hz = frequency_hz;
        r
    })
    .map_err(|_| TmmError::Singular { frequency_hz })
}

/// The undamped mode shape at a natural frequency `frequency_hz` (a root of
/// [`determinant`]), normalised so that its largest displacement component is 1.
pub fn mode_shape(
    chain: &Chain,
    frequency_hz: f64,
    options: &ResponseOptions,
) -> Result<Response, TmmError> {
    chain.validate()?;
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    let (mut r, _) = propagate::solve(chain, omega, propagate::Solve::Mode, options.sample_spacing)
        .map_err(|_| TmmError::Singular { frequency_hz })?;
    r.frequency_hz = frequency_hz;
    Ok(r)
}
