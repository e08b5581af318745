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
    InvalidSection(SectionProblem),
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
        reason: ElementProblem,
    },
    /// A node index or name does not exist in the model.
    #[error("unknown node {0}")]
    UnknownNode(String),
    /// Two nodes share a name.
    #[error("duplicate node name '{0}'")]
    DuplicateName(String),
    /// A numeric input (mass, inertia, stiffness, frequency, count, ...) is invalid.
    #[error("invalid input: {0}")]
    InvalidInput(InputProblem),
    /// A shaft-line description cannot be meshed.
    #[error("shaft line: {0}")]
    InvalidLine(ShaftLineProblem),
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
    DofConflict(DofConflict),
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

/// What is wrong with a section.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SectionProblem {
    /// The outer diameter of a circle is not finite and positive.
    #[error("outer diameter {outer} must be finite and > 0")]
    OuterDiameter {
        /// outer diameter (m)
        outer: f64,
    },
    /// The inner diameter of a hollow circle is negative or not below the outer one.
    #[error("inner diameter {inner} must satisfy 0 <= d_i < d_o = {outer}")]
    InnerDiameter {
        /// inner diameter (m)
        inner: f64,
        /// outer diameter (m)
        outer: f64,
    },
    /// A property of a general section is not finite and positive.
    #[error("{property} = {value} must be finite and > 0")]
    Property {
        /// the property (`area`, `iy`, ...)
        property: &'static str,
        /// its value
        value: f64,
    },
    /// The Cowper shear coefficient comes out invalid (E and G inconsistent).
    #[error(
        "Cowper shear coefficient {coefficient} invalid for Poisson's ratio {poisson} (E/G inconsistent?)"
    )]
    ShearCoefficient {
        /// the coefficient
        coefficient: f64,
        /// Poisson's ratio from E and G
        poisson: f64,
    },
}

/// What is wrong with a shaft-line description ([`crate::fe::ShaftLineSpec`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ShaftLineProblem {
    /// The line has no segments.
    #[error("no segments")]
    NoSegments,
    /// The maximum element length is not finite and positive.
    #[error("maximum element length {length} must be finite and > 0")]
    ElementLength {
        /// the length (m)
        length: f64,
    },
    /// The line has zero or non-finite length.
    #[error("the line has zero or non-finite length")]
    Length,
    /// A segment's end station does not advance along the line.
    #[error("segment {segment}: station x = {x} does not advance monotonically")]
    SegmentOrder {
        /// index of the segment
        segment: usize,
        /// its end station (m)
        x: f64,
    },
    /// A segment's section is invalid.
    #[error("segment {segment}: section: {problem}")]
    Section {
        /// index of the segment
        segment: usize,
        /// what is wrong with its section
        problem: SectionProblem,
    },
    /// A named point lies outside the line.
    #[error("point '{name}' at x = {x} lies outside the line")]
    PointOutside {
        /// the point
        name: String,
        /// its station (m)
        x: f64,
    },
    /// Two named points fall on the same node.
    #[error("points '{first}' and '{second}' fall on the same node")]
    SameNode {
        /// the point already there
        first: String,
        /// the point that falls on it
        second: String,
    },
}

/// A DOF asked for in two incompatible roles.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DofConflict {
    /// A prescribed DOF that the system does not fix.
    #[error("prescribed DOF {dof} is not a fixed DOF of the system")]
    PrescribedFree {
        /// the global DOF
        dof: usize,
    },
    /// An interface node listed twice.
    #[error("interface node {node} given twice")]
    InterfaceTwice {
        /// the node
        node: String,
    },
    /// An interface node without DOFs.
    #[error("interface node {node} has no DOFs")]
    InterfaceWithoutDofs {
        /// the node
        node: String,
    },
    /// An interface DOF that the system fixes.
    #[error(
        "interface node {node}: DOF {dof} is fixed in the system; interface DOFs must be free (apply supports to the reduced model instead)"
    )]
    InterfaceFixed {
        /// the node
        node: String,
        /// the global DOF
        dof: usize,
    },
}

/// A numeric input (mass, inertia, stiffness, frequency, count, length, ...) that is
/// invalid, naming the item and the value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InputProblem {
    /// A model without nodes.
    #[error("model has no nodes")]
    NoNodes,
    /// A node position with a non-finite coordinate.
    #[error("node position {position:?} is not finite")]
    NodePosition {
        /// the position (m)
        position: [f64; 3],
    },
    /// A node name that the DOF-map format cannot hold.
    #[error("node name '{name}' contains white space or a comment character")]
    NodeName {
        /// the name
        name: String,
    },
    /// The fixed-DOF masks do not match the nodes.
    #[error("fixed has {masks} entries for {nodes} nodes")]
    FixedMasks {
        /// masks given
        masks: usize,
        /// nodes of the model
        nodes: usize,
    },
    /// The spin axis is not a unit vector.
    #[error("spin axis {axis:?} must be a unit vector")]
    SpinAxis {
        /// the axis
        axis: [f64; 3],
    },
    /// A value that must be finite is not (`gravity`, `load vector`, `spin speed`).
    #[error("{what} is not finite")]
    NotFinite {
        /// the value
        what: &'static str,
    },
    /// A point mass or inertia that is negative or not finite.
    #[error("point mass at node {node}: {what} = {value} must be finite and >= 0")]
    PointMass {
        /// the node
        node: usize,
        /// `mass`, `polar` or `diametral`
        what: &'static str,
        /// its value
        value: f64,
    },
    /// A nodal spring whose stiffness is not finite and symmetric.
    #[error("spring at node {node}: stiffness must be finite and symmetric")]
    SpringNotSymmetric {
        /// the node
        node: usize,
    },
    /// A nodal spring whose stiffness is not positive semi-definite.
    #[error("spring at node {node}: stiffness must be positive semi-definite")]
    SpringIndefinite {
        /// the node
        node: usize,
    },
    /// A beam of zero, negative or non-finite length.
    #[error("beam length {length} must be finite and > 0")]
    BeamLength {
        /// the length (m)
        length: f64,
    },
    /// An element of zero, negative or non-finite length.
    #[error("element length {length} must be finite and > 0")]
    ElementLength {
        /// the length (m)
        length: f64,
    },
    /// An element's reference vector along its axis.
    #[error("reference vector is parallel to the element axis")]
    ReferenceParallel,
    /// A load vector of the wrong length.
    #[error("load vector has {len} entries, system has {dofs} DOFs")]
    LoadLength {
        /// entries given
        len: usize,
        /// DOFs of the system
        dofs: usize,
    },
    /// A prescribed displacement that is not finite.
    #[error("prescribed value at DOF {dof} is not finite")]
    PrescribedValue {
        /// the global DOF
        dof: usize,
    },
    /// Displacement or acceleration vectors of the wrong length.
    #[error("displacement/acceleration vectors must have {dofs} entries")]
    ResponseLength {
        /// DOFs of the system
        dofs: usize,
    },
    /// A reduced vector of the wrong length.
    #[error("reduced vector has {len} entries, model has {coordinates}")]
    ReducedLength {
        /// entries given
        len: usize,
        /// reduced coordinates of the model
        coordinates: usize,
    },
    /// A reduced coordinate beyond the model's.
    #[error("reduced coordinate {coordinate} out of range")]
    CoordinateRange {
        /// the coordinate
        coordinate: usize,
    },
    /// Every DOF of the system is fixed.
    #[error("every DOF is fixed")]
    AllFixed,
    /// Whirl matrices of inconsistent shapes.
    #[error("M, C, G, K must be square and of one size")]
    WhirlShapes,
    /// A system too large for the dense whirl solver.
    #[error("{free} free DOFs: the dense whirl solver is for small or reduced models")]
    WhirlSize {
        /// free DOFs of the system
        free: usize,
    },
    /// A Craig-Bampton reduction without interface nodes.
    #[error("Craig-Bampton needs at least one interface node")]
    NoInterface,
    /// A negative or non-finite mode-cluster tolerance.
    #[error("cluster tolerance {tolerance} must be finite and >= 0")]
    ClusterTolerance {
        /// the relative tolerance
        tolerance: f64,
    },
    /// A cut-off frequency that is not positive.
    #[error("cut-off {cutoff_hz} Hz must be > 0")]
    Cutoff {
        /// the cut-off (Hz)
        cutoff_hz: f64,
    },
    /// A negative modal damping ratio.
    #[error("modal damping ratio {ratio} must be >= 0")]
    ModalDamping {
        /// the ratio
        ratio: f64,
    },
    /// Negative Rayleigh coefficients.
    #[error("Rayleigh coefficients must be >= 0")]
    RayleighDamping {
        /// mass-proportional coefficient (1/s)
        alpha: f64,
        /// stiffness-proportional coefficient (s)
        beta: f64,
    },
}

/// What is wrong with a beam element.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ElementProblem {
    /// Both ends on one node.
    #[error("both ends on the same node")]
    SameNode,
    /// Its frame or its matrices cannot be formed (zero length, a reference vector along
    /// its axis, an invalid section or shear coefficient).
    #[error(transparent)]
    Beam(Box<FeError>),
}
