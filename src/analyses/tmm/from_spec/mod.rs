//! The transfer-matrix chains and alignment lines of a scenario: the torsional chain of its
//! rigid-body shaft line ([`torsional_chain`], in `torsional`), the chain of a flexible
//! body's beam line ([`line_chain`], in `line`) and the alignment models of either
//! ([`alignment_line`], [`quill_alignment_line`], in `alignment`).
//!
//! How a [`ModelSpec`](crate::spec::ModelSpec) maps to a chain (the couplings paper,
//! "Transfer Matrices": lumped inertias joined by in-line springs, Fig. 19):
//! - **Stations** are the bodies, grouped where they are joined rigidly (fixed joints and
//!   flange couplings, the couplings paper, Fig. 21: a flange transmits everything). A
//!   station's inertia is the sum of its bodies' polar inertias about the global X axis
//!   through each centre of mass (the shaft line runs along X, as in every reference
//!   model).
//! - **In-line springs** between stations: quill shafts (`G Ip / L`, damping `beta G Ip / L`
//!   from the stiffness-proportional damping time; massless, as in the multibody model,
//!   unless `split_mass`, then a distributed shaft field carrying the tube's inertia),
//!   torsional springs, bushings without a free spin about x (their `rx` entries), and every
//!   coupling except a flange with its torsion at rest
//!   ([`CouplingKindSpec::torsion_at_rest`](crate::spec::CouplingKindSpec::torsion_at_rest):
//!   a fluid coupling's tables at speed 0, a gear coupling's backlash ignored).
//! - **To ground**: a prescribed speed holds the angle of its body in a linear vibration
//!   analysis (a rigid support, reference-uuv.md "Torsional model": "a prescribed speed
//!   fixes the angle history of that section"), as does a fixed joint to ground; springs to
//!   ground become grounded springs; revolute joints, bearings, ball bearings, mounts and
//!   coupling joints carry no torsion and are left out.
//! - The stations joined by springs must form **one open chain** (each station with at
//!   most two neighbours, connected). Gear meshes (geared branches) and flexible bodies are
//!   not mapped: the call fails with [`SpecChainError::Unsupported`] naming the element.
//!
//! ```
//! use driveline::analyses::tmm::from_spec::torsional_chain;
//! use driveline::analyses::tmm::{FreeVibrationOptions, free_vibration};
//! use driveline::io::scenario::Scenario;
//! let sc = Scenario::open("torsional_chain").unwrap();
//! let line = torsional_chain(&sc.spec).unwrap();
//! assert_eq!(line.stations.len(), 10);
//! let fv = free_vibration(&line.chain, &FreeVibrationOptions::up_to(200.0)).unwrap();
//! assert!(fv.check.unwrap().passed);
//! ```

mod alignment;
mod line;
mod torsional;

pub use alignment::{QuillLine, STANDARD_GRAVITY, alignment_line, quill_alignment_line};
pub use line::{line_chain, line_node_spacing};
pub use torsional::torsional_chain;

use super::Chain;
use crate::spec::SpecError;

/// Why a spec has no torsional chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpecChainError {
    /// An element the mapping does not handle.
    #[error("{kind} '{name}': {why}")]
    Unsupported {
        /// element kind
        kind: &'static str,
        /// its name
        name: String,
        /// why
        why: String,
    },
    /// The torsional elements do not form a single open chain.
    #[error("not a single torsional chain: {0}")]
    NotAChain(String),
    /// The spec is invalid.
    #[error(transparent)]
    Spec(#[from] SpecError),
}

/// A scenario's torsional chain and how its stations relate to the scenario's names.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecChain {
    /// The chain (free ends, supports where angles are held).
    pub chain: Chain,
    /// Station names in chain order (the first body of each rigid group).
    pub stations: Vec<String>,
    /// Bodies of each station.
    pub bodies: Vec<Vec<String>>,
    /// Lumped inertia at each station (kg m^2), in station order: polar in torsion,
    /// diametral in a bending chain; 0 at a station without one (a support).
    pub inertias: Vec<f64>,
    /// Lumped mass at each station of a line's bending chain (kg; 0 without one); empty
    /// for torsional chains.
    pub masses: Vec<f64>,
    /// Where the stations sit along the shaft and how to sample it, for a flexible body's
    /// line; `None` for the torsional chain of rigid bodies.
    pub axis: Option<LineAxis>,
    /// Stations whose angle is held (prescribed speed or fixed to ground).
    pub held: Vec<String>,
    /// The springs between consecutive stations: `(element names, k N m/rad, c N m s/rad)`.
    pub springs: Vec<(Vec<String>, f64, f64)>,
}

/// The axis of a flexible body's line chain: positions along the chain (m from its start,
/// the `x` of a [`Response`](crate::analyses::tmm::Response)) mapped to global X, the
/// stations' global X, and the sample spacing that puts a response point on every node of
/// the body's FE mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct LineAxis {
    /// global X of the start of the chain (m)
    pub x_start: f64,
    /// +1 if the line runs towards +X, -1 towards -X
    pub direction: f64,
    /// global X of each station, in station order (m)
    pub station_x: Vec<f64>,
    /// what each station is, in station order
    pub station_kinds: Vec<StationRole>,
    /// sample spacing (m) for [`ResponseOptions::sample_spacing`](crate::analyses::tmm::ResponseOptions):
    /// the FE mesh's element length, so that every FE node is a response point
    pub node_spacing: f64,
}

impl LineAxis {
    /// Global X (m) of a position along the chain (m from its start).
    pub fn global_x(&self, s: f64) -> f64 {
        self.x_start + self.direction * s
    }
}

/// What a station of a line chain is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StationRole {
    /// a lateral support (bearing)
    Support,
    /// a lumped mass or a body hung only on the line
    Lumped,
    /// an interface to a body of the rest of the train
    Interface,
    /// an interface to ground (a clamp or a bushing to ground)
    Grounded,
}
