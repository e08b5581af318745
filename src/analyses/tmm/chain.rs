//! The description of a chain: its motion, end conditions, uniform fields, lumped points,
//! named stations and geared branches (the items of the couplings paper's "Transfer
//! Matrices", Figs. 15-20).

use super::C64;
use crate::fe::{Material, Section};
use serde::{Deserialize, Serialize};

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

/// A linear spring-damper: complex stiffness `k (1 + i eta) + i omega c` (the couplings
/// paper, Figs. 18-19: springs, dampers, and hysteretic loss).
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

/// A uniform segment (the field matrices of the couplings paper, Figs. 15-17).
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
    /// The motion the field belongs to.
    pub(super) fn motion(&self) -> Motion {
        match self {
            Field::Rod { .. } => Motion::Axial,
            Field::Shaft { .. } => Motion::Torsional,
            Field::Beam(_) => Motion::Bending,
        }
    }
}

/// A lumped element at a point (discontinuity matrices, the couplings paper, Figs. 18-20).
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
    /// Rigid clamp (bending): the deflection is held at `offset` (m) and the slope at 0,
    /// with unknown force and moment reactions; a clamp to ground at a station that is not
    /// an end of the line. In axial or torsional chains it holds the displacement, as
    /// [`Point::Support`] does.
    Clamp {
        /// prescribed deflection (m); only loads a forced or static solution
        offset: f64,
    },
    /// No transmission at all: both sides free (a fluid coupling in bending, as in the couplings
    /// paper).
    Separation,
    /// External harmonic force (N, axial or bending) or torque (N m, torsion), amplitude
    /// (complex: phase) in the positive displacement direction; serialised as `[re, im]`.
    Force(#[serde(with = "c64_serde")] C64),
    /// External harmonic moment (bending), N m, about +theta; serialised as `[re, im]`.
    Moment(#[serde(with = "c64_serde")] C64),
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
}
