//! Setup of the shooting problem: the options checked, the stationary start, the reference
//! body and every node's advance over the period (with the check that the shift is a
//! symmetry), and the warm-up integration.

use super::shooting::Advance;
use super::{Cycle, PeriodicOptions, bad, not_found};
use crate::error::SolveError;
use crate::math::rotation::orthogonal_unit;
use crate::model::nodes::{Node, NodeKind};
use crate::model::{Model, Params, State};
use crate::solvers::steady::SteadyOptions;
use crate::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// The options the shooting solver cannot work with.
pub(super) fn check_options(opts: &PeriodicOptions) -> Result<(), SolveError> {
    if opts.steps_per_period < 8 {
        return Err(bad(format!(
            "steps_per_period must be at least 8, got {}",
            opts.steps_per_period
        )));
    }
    if !(opts.abs_tol > 0.0 && opts.fd_step > 0.0 && opts.abs_tol.is_finite()) {
        return Err(bad("abs_tol and fd_step must be positive".into()));
    }
    if opts.max_iterations == 0 {
        return Err(bad("max_iterations must be at least 1".into()));
    }
    Ok(())
}

/// The direct stationary steady state from the nominal speeds in `state` (speeds, speed
/// ratios, mean deflections), if asked for and anything moves.
pub(super) fn stationary_start(
    model: &Model,
    params: &Params,
    state: &mut State,
    opts: &PeriodicOptions,
) -> Result<(), SolveError> {
    let moving = state.v.iter().any(|v| *v != 0.0);
    if opts.steady_start && moving {
        SteadyOptions::default().solve(model, params, state).map_err(|e| {
            not_found(format!(
                "no stationary starting point (direct steady state with the mesh stiffness at the start angle): {e}"
            ))
        })?;
    }
    Ok(())
}

/// The reference body and every node's advance per unit reference advance, from the
/// speeds of the stationary start.
pub(super) struct SpinPattern {
    /// Index of the reference node (`None` if nothing spins).
    pub(super) reference: Option<usize>,
    /// Spin speed of the reference body (0 if nothing spins).
    pub(super) w_ref: f64,
    /// Per node, in the model's order.
    pub(super) advances: Vec<Advance>,
    /// Period at the start speeds (s).
    pub(super) period0: f64,
}

impl SpinPattern {
    /// The pattern of `state` over `cycle`; errors for a bad cycle, a reference that does
    /// not spin, or a shift that is not a symmetry of the train.
    pub(super) fn new(model: &Model, state: &State, cycle: &Cycle) -> Result<Self, SolveError> {
        let w_max = model
            .nodes()
            .iter()
            .filter(|nd| nd.is_rigid())
            .map(|nd| omega(state, nd).norm())
            .fold(0.0, f64::max);
        let reference = reference_body(model, state, cycle)?;
        let w_ref = reference
            .map(|i| omega(state, &model.nodes()[i]).norm())
            .unwrap_or(0.0);
        let advances = node_advances(model, state, w_max, w_ref)?;
        check_symmetry(model, cycle, &advances)?;
        let period0 = match cycle {
            Cycle::Spin { angle, .. } => angle / w_ref,
            Cycle::Time { period } => *period,
        };
        Ok(Self {
            reference,
            w_ref,
            advances,
            period0,
        })
    }
}

/// Spatial angular velocity of a rigid node.
fn omega(state: &State, node: &Node) -> Vector3<f64> {
    let o = node.dof_offset;
    Vector3::new(state.v[o + 3], state.v[o + 4], state.v[o + 5])
}

/// The node whose spin gives the phase of the period: the named body of a spin cycle, the
/// fastest spinning body of a time cycle (none if nothing spins).
fn reference_body(
    model: &Model,
    state: &State,
    cycle: &Cycle,
) -> Result<Option<usize>, SolveError> {
    Ok(match cycle {
        Cycle::Spin { body, angle } => {
            if !(angle.is_finite() && *angle > 0.0) {
                return Err(bad(format!(
                    "cycle angle must be positive, got {angle} rad"
                )));
            }
            let id = model
                .node_id(body)
                .filter(|id| model.nodes()[id.index()].is_rigid())
                .ok_or_else(|| bad(format!("cycle reference body '{body}' does not exist")))?;
            let w = omega(state, &model.nodes()[id.index()]).norm();
            if w.is_nan() || w <= 0.0 {
                return Err(not_found(format!(
                    "the cycle reference body '{body}' does not spin in the stationary state, so its mesh cycle takes forever"
                )));
            }
            Some(id.index())
        }
        Cycle::Time { period } => {
            if !(period.is_finite() && *period > 0.0) {
                return Err(bad(format!("period must be positive, got {period} s")));
            }
            model
                .nodes()
                .iter()
                .enumerate()
                .filter(|(_, nd)| nd.is_rigid() && omega(state, nd).norm() > 0.0)
                .max_by(|a, b| {
                    omega(state, a.1)
                        .norm()
                        .total_cmp(&omega(state, b.1).norm())
                })
                .map(|(i, _)| i)
        }
    })
}

/// Every node's advance per unit advance of the reference (spinning at `w_ref`; the
/// fastest rigid node spins at `w_max`).
fn node_advances(
    model: &Model,
    state: &State,
    w_max: f64,
    w_ref: f64,
) -> Result<Vec<Advance>, SolveError> {
    let mut advances = Vec::with_capacity(model.nodes().len());
    for node in model.nodes() {
        match node.kind {
            NodeKind::Rigid => {
                let w = omega(state, node);
                // below 1e-9 of the fastest spin: vibration, not rotation
                if w.norm() > 1e-9 * w_max && w_max > 0.0 {
                    let q = state.rigid[node.config_offset].orientation;
                    let axis = q.inverse() * (w / w.norm());
                    advances.push(Advance::Rigid {
                        axis,
                        ratio: w.norm() / w_ref,
                    });
                } else {
                    advances.push(Advance::Rigid {
                        axis: Vector3::x(),
                        ratio: 0.0,
                    });
                }
            }
            NodeKind::Linear { n: m } => {
                let v = &state.v[node.dof_offset..node.dof_offset + m];
                if w_ref > 0.0 {
                    advances.push(Advance::Linear(v.iter().map(|x| x / w_ref).collect()));
                } else if v.iter().any(|x| *x != 0.0) {
                    return Err(not_found(format!(
                        "coordinates of node '{}' move steadily but no rigid body spins to give the phase of the period",
                        node.name
                    )));
                } else {
                    advances.push(Advance::Linear(vec![0.0; m]));
                }
            }
        }
    }
    Ok(advances)
}

/// The shift must be a symmetry: spinning bodies axisymmetric about their spin axes (or
/// turned by whole revolutions).
fn check_symmetry(model: &Model, cycle: &Cycle, advances: &[Advance]) -> Result<(), SolveError> {
    let cycle_angle = match cycle {
        Cycle::Spin { angle, .. } => Some(*angle),
        Cycle::Time { .. } => None,
    };
    for body in model.bodies() {
        if let Advance::Rigid { axis, ratio } = &advances[body.node.index()] {
            if *ratio == 0.0 {
                continue;
            }
            let whole = cycle_angle
                .map(|a| {
                    let turns = a * ratio / (2.0 * PI);
                    (turns - turns.round()).abs() < 1e-9
                })
                .unwrap_or(false);
            if !whole && !axisymmetric(&body.inertia, axis) {
                return Err(not_found(format!(
                    "body '{}' spins but is not axisymmetric about its spin axis, so its motion does not repeat over the cycle; use a cycle of whole revolutions of it",
                    body.name
                )));
            }
        }
    }
    Ok(())
}

/// Whether the inertia `j` (body axes) is symmetric about the unit axis `e`.
fn axisymmetric(j: &nalgebra::Matrix3<f64>, e: &Vector3<f64>) -> bool {
    let scale = j.abs().max().max(1e-300);
    let je = j * e;
    let b1 = orthogonal_unit(e);
    let b2 = e.cross(&b1);
    let tol = 1e-9 * scale;
    (je - e * e.dot(&je)).norm() <= tol
        && (b1.dot(&(j * b1)) - b2.dot(&(j * b2))).abs() <= tol
        && b1.dot(&(j * b2)).abs() <= tol
}

/// A few periods of integration from the stationary start, at the shooting step `topts`.
pub(super) fn warm_up(
    model: &Model,
    params: &Params,
    state: &mut State,
    topts: TransientOptions,
    opts: &PeriodicOptions,
    period0: f64,
) -> Result<(), SolveError> {
    let nsteps = opts.steps_per_period;
    if opts.warmup_periods > 0 {
        let mut ga = GeneralizedAlpha::new(model, params, topts)?;
        ga.initialize(state)?;
        let h = period0 / nsteps as f64;
        let t0 = state.t;
        for k in 0..opts.warmup_periods * nsteps {
            ga.step(state, h)?;
            state.t = t0 + (k + 1) as f64 * h;
        }
    }
    Ok(())
}
