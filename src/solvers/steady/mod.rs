//! Direct steady state of a train turning at constant speed (numerics-notes section 4).
//!
//! In the steady state every speed is constant and every deformation is stationary in the
//! case frame: bearings carry spin-independent loads, meshes and quill shafts a constant
//! deflection. The unknowns are the configuration (centre deflections, tilts and the spin
//! offsets the meshes and shafts deflect by), the multipliers, and the train speed: the
//! initial velocities give the speed *pattern* (their ratios follow the gear ratios) and
//! one scale factor `s` multiplies it. Each rotating body spins about its own (possibly
//! tilted) axis, `w_i = s R_i R_i0^T w_i0`, so the state is exactly stationary.
//!
//! The equations are the dynamic equilibrium with zero accelerations (gyroscopic and
//! centrifugal terms included through the body elements), the constraints, and either the
//! velocity-level condition of a prescribed speed (which then fixes `s`) or a gauge
//! condition on the spin phase, bordered by the speed column `dF/ds` (the torque balance
//! with speed-dependent loads such as the propeller law fixes `s`). Newton uses the same
//! element Jacobians as the integrator, `J = K + C dv/dq`, started from the initial state.

mod workspace;

use workspace::{Block, SteadyWorkspace};

use super::diagnose::describe_elements_on;
use super::newton::{self, max_abs};
use crate::assembly::assemble;
use crate::error::SolveError;
use crate::model::nodes::NodeKind;
use crate::model::retract::{retract, retract_scaled};
use crate::model::{Model, Params, State};
use nalgebra::Vector3;

/// Options of the direct steady-state solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyOptions {
    /// Newton iterations allowed.
    pub max_iterations: usize,
    /// Convergence tolerance on configuration corrections (m or rad).
    pub abs_tol: f64,
    /// Convergence tolerance on the relative speed correction.
    pub speed_tol: f64,
}

impl Default for SteadyOptions {
    fn default() -> Self {
        Self {
            max_iterations: 50,
            abs_tol: 1e-12,
            speed_tol: 1e-12,
        }
    }
}

/// Result of a direct steady-state solve.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyReport {
    /// Newton iterations.
    pub iterations: usize,
    /// Speed scale factor relative to the initial speeds.
    pub speed_scale: f64,
    /// Largest generalized force left (N or N m).
    pub residual_force: f64,
    /// Largest constraint residual left (m or rad).
    pub residual_constraint: f64,
    /// Whether a prescribed speed fixed the speed (otherwise the torque balance did).
    pub speed_prescribed: bool,
}

/// Speed pattern bookkeeping.
struct Pattern {
    v0: Vec<f64>,
    norm: f64,
}

/// Velocities of the steady state with speed scale `s` at the configuration in `state`.
fn steady_velocity(model: &Model, reference: &State, pat: &Pattern, s: f64, state: &mut State) {
    for node in model.nodes() {
        let o = node.dof_offset;
        match node.kind {
            NodeKind::Rigid => {
                let r0 = reference.rigid[node.config_offset].orientation;
                let r = state.rigid[node.config_offset].orientation;
                let w0 = Vector3::new(pat.v0[o + 3], pat.v0[o + 4], pat.v0[o + 5]);
                let w = (r * r0.inverse()) * w0 * s;
                for i in 0..3 {
                    state.v[o + i] = s * pat.v0[o + i];
                    state.v[o + 3 + i] = w[i];
                }
            }
            NodeKind::Linear { n } => {
                for i in 0..n {
                    state.v[o + i] = s * pat.v0[o + i];
                }
            }
        }
    }
    state.vdot.fill(0.0);
    state.a.fill(0.0);
}

/// A correction larger than this (m or rad) is scaled down as a whole (damped Newton).
const MAX_STEP: f64 = 1.0;

impl SteadyOptions {
    /// Solve for the steady state of `model` with `params` in place. `state` holds the
    /// initial guess: the train at its nominal speeds (their pattern fixes the speed
    /// ratios) in the undeformed configuration.
    pub fn solve(
        &self,
        model: &Model,
        params: &Params,
        state: &mut State,
    ) -> Result<SteadyReport, SolveError> {
        let n_dof = model.n_dof();
        let n_mult = model.n_multipliers();
        let n = n_dof + n_mult;
        let v0 = state.v.clone();
        let norm = v0.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(norm > 0.0) {
            return Err(SolveError::SteadyStateNotFound {
                reason: "no initial speeds: give the rotating bodies their nominal speeds, whose ratios define the train".into(),
            });
        }
        let pat = Pattern { v0, norm };
        let reference = state.clone();
        let t0 = state.t;
        let mut w = SteadyWorkspace::new(model, state);
        let prescribed = w.prescribed();
        // Phase of the train along the speed pattern, accumulated from the corrections (the
        // gauge that removes the free spin from the Newton system).
        let mut phase = 0.0;
        let mut s = 1.0;
        for it in 0..self.max_iterations {
            state.t = t0;
            let it_ctx = Iteration {
                model,
                params,
                reference: &reference,
                pat: &pat,
                t0,
                it,
                prescribed,
            };
            s = it_ctx.newton_system(&mut w, state, s, phase)?;
            it_ctx.solve(&mut w)?;
            let step = it_ctx.damped_step(&mut w, state, s);
            if !prescribed {
                phase += w.vdir.iter().zip(&w.rhs).map(|(a, b)| a * b).sum::<f64>() / pat.norm;
            }
            w.current.clone_from(state);
            retract(model, &w.current, &w.rhs[..n_dof], state);
            for m in 0..n_mult {
                state.lambda[m] += w.rhs[n_dof + m];
            }
            let ds = if prescribed { 0.0 } else { w.rhs[n] };
            s += ds;
            if !s.is_finite() || !step.is_finite() {
                return Err(SolveError::SteadyStateNotFound {
                    reason: format!("Newton produced a non-finite correction at iteration {it}"),
                });
            }
            if step <= self.abs_tol && ds.abs() <= self.speed_tol * s.abs().max(1e-300) {
                steady_velocity(model, &reference, &pat, s, state);
                model.commit_memory(params, state);
                w.residual(model, params, state, it)?;
                return Ok(SteadyReport {
                    iterations: it + 1,
                    speed_scale: s,
                    residual_force: max_abs(&w.forces),
                    residual_constraint: max_abs(&w.phi),
                    speed_prescribed: prescribed,
                });
            }
        }
        Err(newton::diverged(
            model,
            t0,
            self.max_iterations,
            &w.forces,
            "the steady state may not exist (input torque exceeding what the loads absorb at any speed), or the initial speeds are far from it".into(),
        ))
    }
}

/// What one Newton iteration of the steady solve works with.
struct Iteration<'a> {
    model: &'a Model,
    params: &'a Params,
    /// The initial guess: configuration and speed pattern the speed scale applies to.
    reference: &'a State,
    pat: &'a Pattern,
    t0: f64,
    it: usize,
    /// Some speeds are prescribed (the speed scale follows from them, not from a border).
    prescribed: bool,
}

impl Iteration<'_> {
    /// The Newton system at `state` with speed scale `s` and accumulated `phase`, in
    /// `w.vals` and `w.rhs`; the speed scale (fixed by the prescribed speeds if any, else
    /// `s`).
    fn newton_system(
        &self,
        w: &mut SteadyWorkspace,
        state: &mut State,
        mut s: f64,
        phase: f64,
    ) -> Result<f64, SolveError> {
        let (model, params, reference, pat) = (self.model, self.params, self.reference, self.pat);
        let (t0, it, prescribed) = (self.t0, self.it, self.prescribed);
        let n_dof = model.n_dof();
        let n_mult = model.n_multipliers();
        let n = n_dof + n_mult;
        steady_velocity(model, reference, pat, s, state);
        w.jacobian(model, params, state, it)?;
        // speed direction in velocity space at this configuration
        w.trial.clone_from(state);
        steady_velocity(model, reference, pat, 1.0, &mut w.trial);
        w.vdir.copy_from_slice(&w.trial.v);
        if prescribed {
            s = prescribed_speed(model, params, w, state, t0)?;
            steady_velocity(model, reference, pat, s, state);
            w.residual(model, params, state, it)?;
        } else {
            border(model, w, pat, it, s)?;
        }
        w.rhs[..n_dof].copy_from_slice(&w.forces);
        for m in 0..n_mult {
            w.rhs[n_dof + m] = -w.phi[m];
        }
        if !prescribed {
            w.rhs[n] = -phase;
        }
        Ok(s)
    }

    /// Factorise the Newton matrix and solve for the correction in place of `w.rhs`.
    fn solve(&self, w: &mut SteadyWorkspace) -> Result<(), SolveError> {
        let singular = |f| {
            newton::singular(
                self.model,
                self.t0,
                self.it,
                f,
                "the steady-state Jacobian",
                "a body may be held in no direction but its spin, or the speed may be undetermined",
            )
        };
        w.lu.factor(&w.vals).map_err(singular)?;
        w.lu.solve_in_place(&mut w.rhs).map_err(singular)?;
        Ok(())
    }

    /// The correction in `w.rhs` limited and backtracked; its largest configuration part.
    fn damped_step(&self, w: &mut SteadyWorkspace, state: &State, s: f64) -> f64 {
        let n_dof = self.model.n_dof();
        // Damped Newton: a correction larger than MAX_STEP (m or rad) is scaled down as
        // a whole. It is taken only when a direction is (nearly) unrestrained at the
        // guess, e.g. gears resting inside their backlash with no mesh stiffness; the
        // scaled step closes the gap and the next Jacobian has the mesh back.
        let largest = max_abs(&w.rhs[..n_dof]);
        if largest > MAX_STEP {
            let f = MAX_STEP / largest;
            w.rhs.iter_mut().for_each(|x| *x *= f);
        }
        let mut step = max_abs(&w.rhs[..n_dof]);
        if step > 1e-8 {
            let f = backtrack(
                self.model,
                self.params,
                w,
                state,
                self.reference,
                self.pat,
                s,
                self.prescribed,
            );
            if f < 1.0 {
                w.rhs.iter_mut().for_each(|x| *x *= f);
                step *= f;
            }
        }
        step
    }
}

/// The speed scale fixed by the velocity-level condition of the prescribed speeds,
/// `B v(s) + phi_t = 0` (least squares over their rows).
fn prescribed_speed(
    model: &Model,
    params: &Params,
    w: &mut SteadyWorkspace,
    state: &State,
    t0: f64,
) -> Result<f64, SolveError> {
    let n_dof = model.n_dof();
    let eps = 1e-6;
    w.trial.clone_from(state);
    w.trial.t = t0 + eps;
    assemble(
        model,
        params,
        &w.trial,
        &mut w.ws,
        &mut w.forces,
        &mut w.phi_p,
        None,
    );
    w.trial.t = t0 - eps;
    assemble(
        model,
        params,
        &w.trial,
        &mut w.ws,
        &mut w.forces,
        &mut w.phi_m,
        None,
    );
    w.times_vdir(model, Block::Stiffness);
    let (mut num, mut den) = (0.0, 0.0);
    for &r in &w.tdep_rows {
        let pt = (w.phi_p[r] - w.phi_m[r]) / (2.0 * eps);
        let b = w.y[n_dof + r];
        num -= pt * b;
        den += b * b;
    }
    if !(den > 0.0) {
        return Err(SolveError::SteadyStateNotFound {
            reason: "the prescribed speed does not act on the initial speed pattern (the constrained body is not turning)".into(),
        });
    }
    Ok(num / den)
}

/// Border the system by the speed: column `dF/ds = C vdir`, gauge row the phase along the
/// pattern. Fails when the loads do not respond to speed (nothing fixes it).
fn border(
    model: &Model,
    w: &mut SteadyWorkspace,
    pat: &Pattern,
    it: usize,
    s: f64,
) -> Result<(), SolveError> {
    let (n_dof, n) = (model.n_dof(), model.n_unknowns());
    w.times_vdir(model, Block::Damping);
    for i in 0..n {
        if let Some(p) = w.bpat.index(i, n) {
            w.vals[p] += w.y[i];
        }
    }
    for j in 0..n_dof {
        if let Some(p) = w.bpat.index(n, j) {
            w.vals[p] += w.vdir[j] / pat.norm;
        }
    }
    let sensitivity: f64 = w.vdir.iter().zip(&w.y).map(|(a, b)| a * b).sum();
    let scale: f64 = w.y.iter().map(|x| x.abs()).fold(0.0, f64::max).max(1e-300);
    if sensitivity.abs() > 1e-12 * scale * pat.norm {
        return Ok(());
    }
    if it == 0 {
        return Err(SolveError::SteadyStateNotFound {
            reason: "the speed is not determined: the train has no speed-dependent load (e.g. a propeller law) or prescribed speed".into(),
        });
    }
    // the loads have stopped responding to speed part-way: nothing balances
    let (i, f) =
        w.forces.iter().enumerate().fold(
            (0, 0.0f64),
            |a, (i, f)| {
                if f.abs() > a.1 { (i, f.abs()) } else { a }
            },
        );
    Err(SolveError::SteadyStateNotFound {
        reason: format!(
            "no equilibrium: at iteration {it} (speed scale {s:.6e} of the initial speeds) the speed-dependent loads no longer change with speed, with residual {f:.3e} on {} (acting: {}); hint: the drive exceeds what the loads absorb at any speed (a saturating torque table?)",
            model.describe_unknown(i),
            describe_elements_on(model, i)
        ),
    })
}

/// Backtracking: while far from the solution, the fraction of the correction `w.rhs` whose
/// largest residual force is below the current one (halving up to 7 times; the best trial
/// if none is). A guess with gears inside their backlash makes full Newton steps cycle
/// between the flanks; near the solution the full step is always taken. Each correction is
/// a left increment of the current configuration, the perturbation the element Jacobians
/// are taken for. (Accumulating a total increment from the start and retracting
/// exp(dq) R0 instead mixes the tilt directions by the SO(3) Jacobian of the accumulated
/// spin phase, J_l(dq), and Newton converges only linearly: a 0.33 rad phase gave a
/// contraction of (1 - cos 0.33) / 0.33 = 0.16.)
#[allow(clippy::too_many_arguments)]
fn backtrack(
    model: &Model,
    params: &Params,
    w: &mut SteadyWorkspace,
    state: &State,
    reference: &State,
    pat: &Pattern,
    s: f64,
    prescribed: bool,
) -> f64 {
    let (n_dof, n_mult, n) = (model.n_dof(), model.n_multipliers(), model.n_unknowns());
    let r0 = max_abs(&w.forces);
    w.trial.clone_from(state);
    let mut f_step = 1.0;
    let mut best = (f64::INFINITY, 1.0);
    for _ in 0..7 {
        retract_scaled(model, state, &w.rhs[..n_dof], f_step, &mut w.trial);
        for m in 0..n_mult {
            w.trial.lambda[m] = state.lambda[m] + f_step * w.rhs[n_dof + m];
        }
        let st = if prescribed { s } else { s + f_step * w.rhs[n] };
        steady_velocity(model, reference, pat, st, &mut w.trial);
        assemble(
            model,
            params,
            &w.trial,
            &mut w.ws,
            &mut w.forces,
            &mut w.phi,
            None,
        );
        let r = max_abs(&w.forces);
        if r < best.0 {
            best = (r, f_step);
        }
        if r < r0 {
            break;
        }
        f_step *= 0.5;
    }
    best.1
}
