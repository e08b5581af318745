//! Configuration updates and error weights shared by the solvers.

use crate::math::rotation::rotate_left;
use crate::model::nodes::NodeKind;
use crate::model::{Model, State};
use nalgebra::Vector3;

/// `q = q_ref o exp(dq)` for every node: rigid translations add, rotations compose on the
/// left (spatial increments), linear coordinates add. `dq` is indexed by DOF.
pub fn retract(model: &Model, reference: &State, dq: &[f64], out: &mut State) {
    retract_scaled(model, reference, dq, 1.0, out);
}

/// [`retract`] of the scaled increment `f dq` (a time step `h` times a velocity-level
/// increment, or a damped Newton correction).
pub fn retract_scaled(model: &Model, reference: &State, dq: &[f64], f: f64, out: &mut State) {
    for node in model.nodes() {
        let o = node.dof_offset;
        match node.kind {
            NodeKind::Rigid => {
                let r = &reference.rigid[node.config_offset];
                let p = &mut out.rigid[node.config_offset];
                p.position = r.position + Vector3::new(dq[o], dq[o + 1], dq[o + 2]) * f;
                p.orientation = rotate_left(
                    &(Vector3::new(dq[o + 3], dq[o + 4], dq[o + 5]) * f),
                    &r.orientation,
                );
            }
            NodeKind::Linear { n } => {
                let c = node.config_offset;
                for i in 0..n {
                    out.linear[c + i] = reference.linear[c + i] + f * dq[o + i];
                }
            }
        }
    }
}

/// Kind of each DOF for tolerances: 0 translation (m), 1 rotation (rad), 2 linear coordinate.
pub fn dof_kinds(model: &Model) -> Vec<u8> {
    let mut k = vec![2u8; model.n_dof()];
    for node in model.nodes() {
        if node.is_rigid() {
            let o = node.dof_offset;
            k[o..o + 3].fill(0);
            k[o + 3..o + 6].fill(1);
        }
    }
    k
}
