//! # driveline
//!
//! Multibody dynamics of geared propulsion trains: prime movers, couplings, a gearbox
//! (case, pinions, gears) on hard or resilient mounts, a long flexible shaft line and the
//! propeller.
//!
//! The pipeline follows `DESIGN.md`: a [`model::ModelBuilder`] (everything by name)
//! compiles into an immutable [`model::Model`]; a [`state::State`] holds everything that
//! changes; solvers are functions of both.
//!
//! Vocabulary: a *node* carries coordinates, an *element* carries equations (bodies,
//! bushings, gear meshes, beams, constraints, loads), a *marker* is a frame on a node where
//! elements attach.

pub mod analyses;
pub mod assembly;
pub mod elements;
pub mod error;
pub mod fe;
pub mod io;
pub mod math;
pub mod model;
pub mod prelude;
pub mod reference;
pub mod solvers;
pub mod spec;

pub use error::Error;

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
