//! Observers of a running solve (progress, sensors, settle detection); hooks with a no-op
//! default, so `&mut ()` observes nothing.

use super::{Model, State};

/// Called after every accepted step; return `false` to stop the run.
pub trait Observer {
    /// Observe the state after an accepted step.
    fn observe(&mut self, model: &Model, state: &State) -> bool;
}

/// An observer that does nothing.
impl Observer for () {
    fn observe(&mut self, _: &Model, _: &State) -> bool {
        true
    }
}

impl<F: FnMut(&Model, &State) -> bool> Observer for F {
    fn observe(&mut self, model: &Model, state: &State) -> bool {
        self(model, state)
    }
}
