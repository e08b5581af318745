//! Errors of the model layer: a model description that cannot be compiled.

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
