//! The spec side of chocked mounts (reference-gearbox document, "Isolator preload"): the
//! rest model from which their preloads are computed, and how a wrench is shared among a
//! body's chocked isolators. The static solution itself is an analysis
//! ([`crate::analyses::chock`]); this module runs no solver.
//!
//! The rest model is the model at rest under gravity (no loads, no initial velocities) with
//! each chocked body held to ground by a fixed joint at its centre of mass
//! ([`chock_joint`]) and every free spin (revolute joints, bearings, couplings) locked by a
//! stiff torsional bushing. The locks make the static problem regular; at rest nothing
//! drives a spin, so they carry no torque and do not change the wrench `W` the fixed joint
//! reports.
//!
//! [`ModelSpec::share_chock_wrench`] shares `W` among the body's chocked isolators as their
//! stiffnesses would: with `T_i` the map from a small body motion `u = (delta, theta)` about
//! the centre of mass (global) to isolator `i`'s deflection in its frame and
//! `K_i = diag(K_a, K_r, K_r, 0, 0, 0)`, solve `(sum T_i^T K_i T_i) u* = W` (the static
//! solution of the body on unloaded isolators) and set preload `P_i = K_i T_i u*`. Then
//! `sum T_i^T P_i = W`: at the installed pose the preloaded isolators carry exactly the
//! static load, so the static solution of the full model leaves the body where it was
//! installed.

use super::build::{Frames, Purpose, marker_name, mount_coefficients, mount_frame};
use super::*;
use crate::elements::bushing::Bushing;
use crate::elements::constraint::fixed::FixedJoint;
use crate::model::{Marker, ModelBuilder};
use nalgebra::{Isometry3, Matrix3, Matrix6, Vector3, Vector6};
use std::collections::{BTreeSet, HashMap};

/// Preloads of chocked mounts by mount name (bushing frame, N).
pub type Preloads = HashMap<String, [f64; 6]>;

/// Torsional stiffness of the spin locks of the rest model (N m/rad). Its value does not
/// enter the result (the locks carry no torque at rest); it only has to make the static
/// problem regular.
const LOCK_STIFFNESS: f64 = 1e6;

/// Name of the fixed joint that holds chocked `body` in the rest model; its
/// `reaction_*` outputs are the wrench the body's chocked isolators must carry.
pub fn chock_joint(body: &str) -> String {
    format!("{body}@chock")
}

impl ModelSpec {
    /// Bodies carried by chocked mounts, in order of first appearance.
    pub fn chocked_bodies(&self) -> Vec<&str> {
        let mut seen = BTreeSet::new();
        self.mounts
            .iter()
            .filter(|m| m.chocked)
            .filter_map(|m| seen.insert(m.body.as_str()).then_some(m.body.as_str()))
            .collect()
    }

    /// The rest model (see the module documentation), ready to compile.
    pub fn rest_builder(&self) -> Result<ModelBuilder, SpecError> {
        self.validate()?;
        self.builder_for(Purpose::Rest, &Preloads::new())
    }

    /// The builder of the model itself with the given preloads of its chocked mounts.
    pub fn to_builder_with_preloads(&self, preloads: &Preloads) -> Result<ModelBuilder, SpecError> {
        self.validate()?;
        self.builder_for(Purpose::Model, preloads)
    }

    /// Preloads of `body`'s chocked mounts that carry the wrench `w` (force, moment about
    /// the body's centre of mass; global) at the installed pose.
    pub fn share_chock_wrench(&self, body: &str, w: &Vector6<f64>) -> Result<Preloads, SpecError> {
        let fr = self.frames()?;
        let c = fr.com(body);
        let mounts: Vec<&MountSpec> = self
            .mounts
            .iter()
            .filter(|m| m.chocked && m.body == body)
            .collect();
        let mut k_tot = Matrix6::zeros();
        let mut maps = Vec::new();
        for m in &mounts {
            let t = deflection_map(&mount_frame(&fr, m), &c);
            let k = Matrix6::from_diagonal(&Vector6::from(mount_coefficients(m).0));
            k_tot += t.transpose() * k * t;
            maps.push((t, k));
        }
        let u = k_tot
            .lu()
            .solve(w)
            .filter(|u| u.iter().all(|x| x.is_finite()));
        let Some(u) = u else {
            return Err(SpecError::Chock {
                body: body.into(),
                reason: "its chocked isolators cannot carry a general load (their combined stiffness matrix is singular: add isolators or spread them out)".into(),
            });
        };
        Ok(mounts
            .iter()
            .zip(maps)
            .map(|(m, (t, k))| {
                let p = k * t * u;
                (m.name.clone(), std::array::from_fn(|i| p[i]))
            })
            .collect())
    }
}

/// Add the chock model's fixed joints and spin locks (`locks`: element, marker on the
/// parent, marker on the child, spin axis).
pub(super) fn add_constraints(
    b: &mut ModelBuilder,
    fr: &Frames,
    spec: &ModelSpec,
    locks: &[(String, String, String, usize)],
) {
    for body in spec.chocked_bodies() {
        let name = chock_joint(body);
        let pose = Isometry3::from_parts(fr.com(body).into(), fr.link(body).rotation);
        let g = marker_name(&name, GROUND);
        let c = marker_name(&name, body);
        b.add_marker(Marker::new(&g, GROUND).global_pose(pose));
        b.add_marker(Marker::new(&c, body).global_pose(pose));
        b.add_connector(FixedJoint::new(&name, &g, &c));
    }
    for (element, a, c, axis) in locks {
        let mut k = [0.0; 6];
        k[3 + axis] = LOCK_STIFFNESS;
        b.add_connector(Bushing::new(&format!("{element}@lock"), a, c).stiffness_diag(k));
    }
}

/// `T_i`: body motion about the centre of mass `c` (global) to the deflection of an
/// isolator with global frame `frame`.
fn deflection_map(frame: &Isometry3<f64>, c: &Vector3<f64>) -> Matrix6<f64> {
    let rt: Matrix3<f64> = frame.rotation.to_rotation_matrix().matrix().transpose();
    let r = frame.translation.vector - c;
    // d = R^T (delta + theta x r) = R^T delta - R^T [r]x theta
    let rx = r.cross_matrix();
    let mut t = Matrix6::zeros();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-rt * rx));
    t.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
    t
}
