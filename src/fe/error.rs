//! Typed errors of the finite-element module.

use std::path::PathBuf;

/// Any error returned by [`crate::fe`]. Bad input never panics; it ends up here, naming the
/// offending item (node, element, DOF, file and line).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FeError {
    /// A material constant is not positive and finite (density may be zero).
    #[error("material: {what} = {value} must be {requirement}")]
    InvalidMaterial {
        /// Name of the constant (`E`, `G`, `density`).
        what: &'static str,
        /// The value given.
        value: f64,
        /// What was expected.
        requirement: &'static str,
    },
    /// A section property is not positive and finite, or a hollow section has inner >= outer.
    #[error("section: {0}")]
    InvalidSection(String),
    /// An element has zero (or non-finite) length, or its frame is undefined.
    #[error("element {element} (nodes {node1} -> {node2}): {reason}")]
    InvalidElement {
        /// Element index.
        element: usize,
        /// First node index.
        node1: usize,
        /// Second node index.
        node2: usize,
        /// What is wrong.
        reason: String,
    },
    /// A node index or name does not exist in the model.
    #[error("unknown node {0}")]
    UnknownNode(String),
    /// Two nodes share a name.
    #[error("duplicate node name '{0}'")]
    DuplicateName(String),
    /// A numeric input (mass, inertia, stiffness, frequency, count, ...) is invalid.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// A shaft-line description cannot be meshed.
    #[error("shaft line: {0}")]
    InvalidLine(String),
    /// The stiffness matrix of the free DOFs is singular or not positive definite: the
    /// constraints leave a mechanism (rigid-body mode) free.
    #[error(
        "stiffness of the free DOFs is singular (a rigid-body mode is not constrained); first bad pivot at DOF {dof} (node {node}, local dof {local})"
    )]
    Mechanism {
        /// Global DOF index of the first vanishing pivot.
        dof: usize,
        /// Node index of that DOF.
        node: usize,
        /// Local DOF 0..5 of that DOF.
        local: usize,
    },
    /// Craig-Bampton: the interior stiffness K_ii is singular, i.e. fixing the interface DOFs
    /// does not remove every rigid-body mode (e.g. a single interface node on a free-free
    /// chain is fine, but no interface at all, or a part connected to the rest only through a
    /// hinge, is not).
    #[error(
        "Craig-Bampton: interior stiffness K_ii is singular at DOF {dof} (node {node}, local dof {local}): the interface DOFs do not remove all rigid-body modes"
    )]
    SingularInterior {
        /// Global DOF index of the first vanishing pivot.
        dof: usize,
        /// Node index of that DOF.
        node: usize,
        /// Local DOF 0..5 of that DOF.
        local: usize,
    },
    /// The reduced stiffness of the free coordinates is not positive definite: a rigid-body
    /// mode is left free by the reduced model's supports.
    #[error(
        "singular: reduced stiffness of the free coordinates is not positive definite (a rigid-body mode is left free)"
    )]
    ReducedMechanism,
    /// The mass matrix is singular or has no positive part (the whirl solver needs M^-1,
    /// the eigen solvers some mass).
    #[error("mass matrix of the free DOFs is not positive definite (a DOF without mass?)")]
    MassNotPositiveDefinite,
    /// A matrix has the wrong shape or is not symmetric where it must be.
    #[error("matrix {name}: {reason}")]
    BadMatrix {
        /// Which matrix.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// A DOF is requested in two incompatible roles (e.g. an interface DOF that is also fixed).
    #[error("DOF conflict: {0}")]
    DofConflict(String),
    /// An eigensolver failed ([`crate::math::eigen`]).
    #[error(transparent)]
    Eigen(#[from] crate::math::EigenError),
    /// A sparse operation (assembly, sub-matrix, LDL^T) failed ([`crate::math::sparse`]).
    #[error("linear algebra: {0}")]
    Sparse(#[from] crate::math::SparseError),
    /// A matrix read from a file could not be built (the Matrix Market exchange).
    #[error("linear algebra: {0}")]
    LinearAlgebra(String),
    /// The operation needs data the model does not have (e.g. section forces of an
    /// imported model without beam elements, or interface coordinates of an orthonormalised
    /// basis).
    #[error("not available: {0}")]
    NotAvailable(String),
    /// Reading or writing a file failed.
    #[error("{}: {source}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// A file (Matrix Market, DOF map) is malformed.
    #[error("{}:{line}: {message}", file.display())]
    Parse {
        /// The file.
        file: PathBuf,
        /// 1-based line number (0 when the problem is the file as a whole).
        line: usize,
        /// What is wrong.
        message: String,
    },
}

/// Result alias of the FE module.
pub type FeResult<T> = Result<T, FeError>;
