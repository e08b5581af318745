//! Solvers: functions of `(&Model, &mut State)`.
//!
//! - [`transient`]: generalized-alpha time integration (Lie-group, index 3, scaled).
//! - [`statics`]: static equilibrium by Newton.
//! - [`linearize`]: M, C, K, B about a state (the steady state by default), null-space
//!   elimination of the constraints, kinematic coupling of spinning nodes.
//! - [`modal`]: undamped and damped modes, energy shares, whirl and motion labels.
//! - [`campbell`]: modes over speed, MAC tracking, orders and critical speeds.
//! - [`frequency_response`]: harmonic loads at markers, direct complex solution.

pub mod campbell;
mod diagnose;
pub mod error;
pub mod frequency_response;
pub mod linearize;
pub mod modal;
mod newton;
pub mod periodic;
pub mod sensors;
pub mod settle;
pub mod statics;
pub mod steady;
pub mod transient;

pub use transient::{GeneralizedAlpha, TransientOptions, TransientStats};
