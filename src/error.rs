//! Typed errors. Every variant names the item (body, marker, element) responsible, so a
//! scenario loader can point at the file and line that defined it.

/// Anything the library returns as an error.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The model description is invalid.
    #[error(transparent)]
    Compile(#[from] CompileError),
    /// A solver failed.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A model description (scenario data) is invalid.
    #[error(transparent)]
    Spec(#[from] crate::spec::SpecError),
    /// A parameter cannot be found or set.
    #[error(transparent)]
    Param(#[from] crate::model::ParamError),
}

/// A model that cannot be compiled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CompileError {
    /// Two items of the same kind share a name.
    #[error("duplicate {kind} name '{name}'")]
    DuplicateName {
        /// "body", "marker" or "element".
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// A marker refers to a body that does not exist.
    #[error("marker '{marker}' is on body '{body}', which does not exist")]
    UnknownBody {
        /// Marker.
        marker: String,
        /// Missing body.
        body: String,
    },
    /// An element refers to a marker that does not exist.
    #[error("element '{element}' refers to marker '{marker}', which does not exist")]
    UnknownMarker {
        /// Element.
        element: String,
        /// Missing marker.
        marker: String,
    },
    /// An element refers to a node that does not exist or to coordinates out of range.
    #[error("element '{element}' refers to node '{node}': {reason}")]
    BadNodeReference {
        /// Element.
        element: String,
        /// Node.
        node: String,
        /// What is wrong.
        reason: String,
    },
    /// A body's mass is zero, negative or not finite.
    #[error("body '{body}': mass must be positive and finite, got {mass} kg")]
    NonPositiveMass {
        /// Body.
        body: String,
        /// Mass given.
        mass: f64,
    },
    /// A body's inertia tensor is not physical.
    #[error("body '{body}': inertia tensor {reason}")]
    InvalidInertia {
        /// Body.
        body: String,
        /// What is wrong.
        reason: String,
    },
    /// A value that must be finite is NaN or infinite.
    #[error("{item}: {field} is not finite")]
    NotFinite {
        /// Item name.
        item: String,
        /// Which value.
        field: String,
    },
    /// An element's parameters are invalid.
    #[error("{kind} '{element}': {reason}")]
    InvalidElement {
        /// Element.
        element: String,
        /// Element kind.
        kind: &'static str,
        /// What is wrong.
        reason: crate::model::ElementError,
    },
    /// A constraint is not satisfied in the initial configuration.
    #[error(
        "{kind} '{element}' is not assembled in the initial configuration: residual {residual:.3e} (m or rad) in equation {equation}"
    )]
    NotAssembled {
        /// Element.
        element: String,
        /// Element kind.
        kind: &'static str,
        /// Largest residual.
        residual: f64,
        /// Equation index.
        equation: usize,
    },
    /// The model has nothing to solve for.
    #[error("the model has no degrees of freedom")]
    Empty,
    /// The symbolic factorisation of the system failed.
    #[error("sparse factorisation of the model's system failed: {0}")]
    Factorisation(String),
}

impl CompileError {
    /// The name of the item the error is about, if any.
    pub fn item(&self) -> Option<&str> {
        match self {
            CompileError::DuplicateName { name, .. } => Some(name),
            CompileError::UnknownBody { marker, .. } => Some(marker),
            CompileError::UnknownMarker { element, .. }
            | CompileError::BadNodeReference { element, .. }
            | CompileError::InvalidElement { element, .. }
            | CompileError::NotAssembled { element, .. } => Some(element),
            CompileError::NonPositiveMass { body, .. }
            | CompileError::InvalidInertia { body, .. } => Some(body),
            CompileError::NotFinite { item, .. } => Some(item),
            CompileError::Empty | CompileError::Factorisation(_) => None,
        }
    }
}

/// One contributor to a residual, for diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct Contributor {
    /// Body, node or element name and the equation, e.g. `"body HSP_R dof ry"`.
    pub equation: String,
    /// Scaled residual or increment magnitude.
    pub value: f64,
}

impl std::fmt::Display for Contributor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({:.3e})", self.equation, self.value)
    }
}

fn list(c: &[Contributor]) -> String {
    c.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// A solver failure, with the time, iteration, residual and the equations responsible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SolveError {
    /// Newton did not converge.
    #[error("Newton did not converge at t = {t:.6} s after {iterations} iterations (scaled residual {residual:.3e}); largest: {}; hint: {hint}", list(.worst))]
    NewtonDiverged {
        /// Time (s).
        t: f64,
        /// Iterations done.
        iterations: usize,
        /// Final scaled residual norm.
        residual: f64,
        /// Equations with the largest scaled residuals.
        worst: Vec<Contributor>,
        /// What to try.
        hint: String,
    },
    /// The iteration matrix is singular.
    #[error("singular system at t = {t:.6} s (iteration {iteration}): {equation}; hint: {hint}")]
    Singular {
        /// Time (s).
        t: f64,
        /// Newton iteration.
        iteration: usize,
        /// The equation or unknown where elimination failed.
        equation: String,
        /// What to try.
        hint: String,
    },
    /// A residual or state became NaN or infinite.
    #[error("non-finite value at t = {t:.6} s (iteration {iteration}) in {equation}; hint: {hint}")]
    NotFinite {
        /// Time (s).
        t: f64,
        /// Newton iteration.
        iteration: usize,
        /// Where: the element whose force or constraint residual is NaN or infinite.
        equation: String,
        /// What to check.
        hint: String,
    },
    /// The adaptive step size fell below its minimum.
    #[error("step size {h:.3e} s fell below the minimum {h_min:.3e} s at t = {t:.6} s after {iterations} Newton iterations in the last try (scaled error {residual:.3e}); largest: {}; hint: {hint}", list(.worst))]
    StepSizeUnderflow {
        /// Time (s).
        t: f64,
        /// Last step size tried.
        h: f64,
        /// Minimum allowed.
        h_min: f64,
        /// Newton iterations of the last try.
        iterations: usize,
        /// Scaled residual (Newton failure) or local error estimate (rejection) of the
        /// last try.
        residual: f64,
        /// Equations with the largest error estimates.
        worst: Vec<Contributor>,
        /// What to try.
        hint: String,
    },
    /// Invalid solver options.
    #[error("invalid solver options: {0}")]
    InvalidOptions(String),
    /// A steady state could not be determined.
    #[error("steady state not found: {reason}")]
    SteadyStateNotFound {
        /// Why.
        reason: String,
    },
}
