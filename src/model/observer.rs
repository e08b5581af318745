//! Observers of a running solve (progress, sensors, settle detection). The hook has a
//! no-op default, so `&mut ()` observes nothing.

use super::{Model, Params, State};

/// Called after every accepted step; return `false` to stop the run.
pub trait Observer {
    /// Observe the state after an accepted step.
    fn observe(&mut self, _model: &Model, _params: &Params, _state: &State) -> bool {
        true
    }
}

/// An observer that does nothing.
impl Observer for () {}

impl<F: FnMut(&Model, &Params, &State) -> bool> Observer for F {
    fn observe(&mut self, model: &Model, params: &Params, state: &State) -> bool {
        self(model, params, state)
    }
}
