//! The sparse helpers of the FE module live in [`crate::math::sparse`]; this path keeps
//! the [`Sparse`] matrix type where FE users and the Matrix Market exchange name it.

pub use crate::math::sparse::Sparse;
pub(crate) use crate::math::sparse::{asymmetry, col};
