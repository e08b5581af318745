//! Preloads of chocked mounts: each isolator's free length is set so that, with the train
//! at rest under gravity, the supported body (the case) sits exactly at its installed pose
//! (reference-gearbox document, "Isolator preload").
//!
//! 1. The wrench `W` the chocked isolators must carry: solve the static equilibrium of the
//!    spec's rest model ([`ModelSpec::rest_builder`]: at rest under gravity, each chocked
//!    body held to ground by a fixed joint, free spins locked) and read the fixed joint's
//!    reaction on the body (force and moment about its centre of mass).
//! 2. Share `W` among the body's chocked isolators as their stiffnesses would
//!    ([`ModelSpec::share_chock_wrench`]).

use crate::model::{Model, ModelBuilder, State};
use crate::solvers::statics::StaticOptions;
use crate::spec::chock::{Preloads, chock_joint};
use crate::spec::{ModelSpec, SpecError};
use nalgebra::Vector6;

/// Preloads of every chocked mount of `spec` (see the module documentation); empty when
/// it has none.
pub fn preloads(spec: &ModelSpec) -> Result<Preloads, SpecError> {
    let mut out = Preloads::new();
    let bodies = spec.chocked_bodies();
    if bodies.is_empty() {
        return Ok(out);
    }
    let model = spec.rest_builder()?.compile()?;
    let params = model.params();
    let mut state = State::initial(&model);
    StaticOptions::default().solve(&model, &params, &mut state)?;
    for body in bodies {
        let joint = chock_joint(body);
        let get = |q: &str| {
            model
                .element_output(&params, &joint, q, &state)
                .ok_or_else(|| SpecError::Chock {
                    body: body.into(),
                    reason: format!("no output {q} of the chock joint"),
                })
        };
        let w = Vector6::new(
            get("reaction_x_n")?,
            get("reaction_y_n")?,
            get("reaction_z_n")?,
            get("reaction_moment_x_nm")?,
            get("reaction_moment_y_nm")?,
            get("reaction_moment_z_nm")?,
        );
        out.extend(spec.share_chock_wrench(body, &w)?);
    }
    Ok(out)
}

/// The model builder of `spec` with the preloads of its chocked mounts resolved.
pub fn builder(spec: &ModelSpec) -> Result<ModelBuilder, SpecError> {
    spec.to_builder_with_preloads(&preloads(spec)?)
}

/// The initial state of `model` (compiled from `spec`) with its configuration replaced by
/// the equilibrium at rest under gravity: the spec's rest model (spins locked, chocked
/// bodies at their installed pose), whose static solution gives every node's pose; the
/// initial velocities and the elements' memory (their free configurations) stay those of
/// `model`.
pub fn rest_state(spec: &ModelSpec, model: &Model) -> Result<State, SpecError> {
    let rest = spec.rest_builder()?.compile()?;
    let mut rs = State::initial(&rest);
    StaticOptions::default().solve(&rest, &rest.params(), &mut rs)?;
    let mut s = State::initial(model);
    if rs.rigid.len() != s.rigid.len() || rs.linear.len() != s.linear.len() {
        return Err(SpecError::Chock {
            body: "model".into(),
            reason: "the rest model does not have the model's nodes".into(),
        });
    }
    s.rigid.clone_from(&rs.rigid);
    s.linear.clone_from(&rs.linear);
    Ok(s)
}
