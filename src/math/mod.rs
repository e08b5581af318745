//! Mathematics shared by every layer: rotations on SO(3), forward-mode dual numbers for
//! exact element Jacobians, piecewise-linear tables, sparse linear algebra around faer
//! (the model's pattern and LU, LDL^T with Sturm counts, products and sub-matrices) and the
//! symmetric generalised eigensolvers (dense, and sparse block Lanczos).

pub mod dual;
pub mod eigen;
mod lanczos;
pub mod quat;
pub mod real;
pub mod rotation;
pub mod sparse;
pub mod table;

pub use dual::Dual;
pub use eigen::EigenError;
pub use quat::Quat;
pub use real::Real;
pub use sparse::SparseError;
pub use table::TableError;
