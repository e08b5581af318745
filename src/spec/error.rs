//! Errors and warnings of a [`ModelSpec`](super::ModelSpec), each naming the item so a
//! scenario loader can point at the file and line that defined it.

use crate::error::{CompileError, SolveError};
use crate::model::ElementError;

/// A spec that cannot be turned into a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpecError {
    /// An item's values are invalid.
    #[error("{kind} '{item}': {reason}")]
    Invalid {
        /// Kind of item, e.g. "bearing".
        kind: &'static str,
        /// Its name.
        item: String,
        /// What is wrong.
        reason: String,
    },
    /// An item's attribute breaks the attribute's rule (the element's own where the element
    /// has it).
    #[error("{kind} '{item}': {error}")]
    Element {
        /// Kind of item, e.g. "bearing".
        kind: &'static str,
        /// Its name.
        item: String,
        /// What is wrong.
        error: ElementError,
    },
    /// No item of that name ([`ModelSpec::set_attribute`](super::ModelSpec::set_attribute)).
    #[error("no item named '{name}'")]
    UnknownItem {
        /// The name asked for.
        name: String,
    },
    /// The item has no such numeric attribute.
    #[error("{kind} '{item}' has no numeric attribute '{attribute}' (it has: {known})")]
    UnknownAttribute {
        /// Kind of item.
        kind: &'static str,
        /// Its name.
        item: String,
        /// The attribute asked for.
        attribute: String,
        /// The attributes it has, comma-separated (or "none").
        known: String,
    },
    /// An item refers to a body or marker that does not exist.
    #[error("{kind} '{item}': {what} '{name}' does not exist")]
    UnknownReference {
        /// Kind of the referring item.
        kind: &'static str,
        /// Its name.
        item: String,
        /// "body", "marker" or "element".
        what: &'static str,
        /// The missing name.
        name: String,
    },
    /// Two items share a name (bodies, markers and elements share one namespace).
    #[error("{kind} '{name}': the name is already used by a {first}")]
    DuplicateName {
        /// Kind of the second item.
        kind: &'static str,
        /// The name.
        name: String,
        /// Kind of the first item.
        first: &'static str,
    },
    /// The mass properties of a body's geometry cannot be computed.
    #[error("body '{body}': {reason}")]
    MassProperties {
        /// Body.
        body: String,
        /// What is wrong.
        reason: String,
    },
    /// Computing the chocked preload of a body's mounts failed.
    #[error("mounts of body '{body}': cannot compute the chocked preload: {reason}")]
    Chock {
        /// The supported body.
        body: String,
        /// Why.
        reason: String,
    },
    /// The spec has chocked mounts, whose preloads need a static solution of the train at
    /// rest: a spec alone cannot build them.
    #[error(
        "mounts of body '{body}' are chocked: their preloads come from a static solution at rest; build the model with driveline::analyses::chock::builder (scenario files do this)"
    )]
    ChockPending {
        /// The supported body.
        body: String,
    },
    /// The engine rejected the model built from the spec (while computing chock preloads).
    #[error(transparent)]
    Compile(#[from] CompileError),
    /// A solver failed while computing chock preloads.
    #[error(transparent)]
    Solve(#[from] SolveError),
}

impl SpecError {
    /// The name of the item the error is about, if any.
    pub fn item(&self) -> Option<&str> {
        match self {
            SpecError::Invalid { item, .. }
            | SpecError::Element { item, .. }
            | SpecError::UnknownAttribute { item, .. }
            | SpecError::UnknownReference { item, .. } => Some(item),
            SpecError::UnknownItem { name } => Some(name),
            SpecError::DuplicateName { name, .. } => Some(name),
            SpecError::MassProperties { body, .. }
            | SpecError::Chock { body, .. }
            | SpecError::ChockPending { body } => Some(body),
            SpecError::Compile(c) => c.item(),
            SpecError::Solve(_) => None,
        }
    }
}

/// A legal value that is probably in the wrong unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SpecWarning {
    /// Kind of item.
    pub kind: &'static str,
    /// Item name.
    pub item: String,
    /// What looks wrong.
    pub message: String,
}

impl std::fmt::Display for SpecWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} '{}': {}", self.kind, self.item, self.message)
    }
}
