//! Mathematics shared by every layer: rotations on SO(3), forward-mode dual numbers for
//! exact element Jacobians, piecewise-linear tables, and the sparse LU glue around faer.

pub mod dual;
pub mod quat;
pub mod real;
pub mod rotation;
pub mod sparse;
pub mod table;
pub(crate) mod triangular;

pub use dual::Dual;
pub use quat::Quat;
pub use real::Real;
