//! One-dimensional and design analyses built on the library: signal metrics, suspension
//! synthesis, transfer matrices.

pub mod alignment;
pub mod chain_sweep;
pub mod chock;
pub mod compare;
pub mod report;
pub mod roles;
pub mod settle;
pub mod signals;
pub mod study;
pub mod suspension;
pub mod suspension_full;
pub mod synthesis;
pub mod tmm;
pub mod torsional;
