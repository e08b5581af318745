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

use crate::assembly::{JacobianRequest, Workspace, assemble};
use crate::error::{Contributor, SolveError};
use crate::math::rotation::skew;
use crate::math::sparse::{LuFailure, SparseLu, SparsePattern};
use crate::model::nodes::NodeKind;
use crate::model::retract::{retract, retract_scaled};
use crate::model::{Coefficients, Model, State};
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

/// Solve for the steady state in place. `state` holds the initial guess: the train at its
/// nominal speeds (their pattern fixes the speed ratios) in the undeformed configuration.
pub fn solve_steady(
    model: &Model,
    state: &mut State,
    opts: SteadyOptions,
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
    // Rheonomic constraints (prescribed speeds) fix the speed; otherwise border the system.
    let tdep_rows: Vec<usize> = model
        .elements()
        .iter()
        .enumerate()
        .filter(|(_, e)| e.is_time_dependent() && e.n_multipliers() > 0)
        .flat_map(|(i, _)| {
            let l = model.layout(crate::model::ElementId(i));
            l.mult_offset..l.mult_offset + l.n_mult
        })
        .collect();
    let prescribed = !tdep_rows.is_empty();
    let nb = if prescribed { n } else { n + 1 };
    // Pattern: the model's, plus a dense last row and column when bordered.
    let base = model.pattern();
    let mut entries = Vec::with_capacity(base.nnz() + 2 * nb);
    for c in 0..n {
        for k in base.col_ptr()[c]..base.col_ptr()[c + 1] {
            entries.push((base.row_indices()[k], c));
        }
    }
    if !prescribed {
        for i in 0..nb {
            entries.push((i, n));
            entries.push((n, i));
        }
    }
    let bpat = SparsePattern::from_entries(nb, &entries);
    let map: Vec<usize> = (0..base.nnz())
        .map(|k| {
            let c = base.col_ptr().partition_point(|&p| p <= k) - 1;
            bpat.index(base.row_indices()[k], c).unwrap_or(0)
        })
        .collect();
    let mut lu = SparseLu::new(bpat.clone());
    let mut ws = Workspace::new(model);
    let mut kvals = vec![0.0; base.nnz()];
    let mut cvals = vec![0.0; base.nnz()];
    let mut vals = vec![0.0; bpat.nnz()];
    let mut forces = vec![0.0; n_dof];
    let mut phi = vec![0.0; n_mult];
    let mut phi_t = vec![0.0; n_mult];
    // Phase of the train along the speed pattern, accumulated from the corrections (the
    // gauge that removes the free spin from the Newton system).
    let mut phase = 0.0;
    let mut s = 1.0;
    let mut rhs = vec![0.0; nb];
    let coeff = |m: f64, d: f64, k: f64, l: f64, c: f64| Coefficients {
        mass: m,
        damping: d,
        stiffness: k,
        multiplier: l,
        constraint: c,
    };
    let describe = |i: usize| -> String {
        if i < n {
            model.describe_unknown(i)
        } else {
            "train speed".into()
        }
    };
    for it in 0..opts.max_iterations {
        state.t = t0;
        steady_velocity(model, &reference, &pat, s, state);
        let bad = assemble(
            model,
            state,
            &mut ws,
            &mut forces,
            &mut phi,
            Some(JacobianRequest {
                coeffs: coeff(0.0, 0.0, 1.0, 1.0, 1.0),
                values: &mut kvals,
            }),
        );
        if let Some(e) = bad {
            let el = &model.elements()[e];
            return Err(SolveError::NotFinite {
                t: t0,
                iteration: it,
                equation: format!("{} {}", el.kind(), el.name()),
                hint: format!(
                    "{} {} returned a NaN or infinite force or residual: check its parameters (and a user load's closure) at this state",
                    el.kind(),
                    el.name()
                ),
            });
        }
        assemble(
            model,
            state,
            &mut ws,
            &mut forces,
            &mut phi,
            Some(JacobianRequest {
                coeffs: coeff(0.0, 1.0, 0.0, 0.0, 0.0),
                values: &mut cvals,
            }),
        );
        // J = K + C dv/dq: the spin follows the body's tilt, dw_i/dtheta_i = -(w_i)^
        vals.fill(0.0);
        for (k, &p) in map.iter().enumerate() {
            vals[p] += kvals[k];
        }
        for node in model.nodes() {
            if !node.is_rigid() {
                continue;
            }
            let o = node.dof_offset + 3;
            let w = Vector3::new(state.v[o], state.v[o + 1], state.v[o + 2]);
            if w.norm() == 0.0 {
                continue;
            }
            let dw = -skew(&w);
            for c in 0..3 {
                // column o + c of C*dv/dq = sum_j C[:, o+j] dw[j, c]
                for j in 0..3 {
                    let f = dw[(j, c)];
                    if f == 0.0 {
                        continue;
                    }
                    let col = o + j;
                    for k in base.col_ptr()[col]..base.col_ptr()[col + 1] {
                        let r = base.row_indices()[k];
                        if let Some(p) = bpat.index(r, o + c) {
                            vals[p] += cvals[k] * f;
                        }
                    }
                }
            }
        }
        // speed direction in velocity space at this configuration
        let vdir: Vec<f64> = {
            let mut tmp = state.clone();
            steady_velocity(model, &reference, &pat, 1.0, &mut tmp);
            tmp.v
        };
        if prescribed {
            // s from the velocity-level condition of the prescribed speeds: B v(s) + phi_t = 0
            let eps = 1e-6;
            let mut sp = state.clone();
            sp.t = t0 + eps;
            assemble(model, &sp, &mut ws, &mut forces, &mut phi_t, None);
            let mut sm = state.clone();
            sm.t = t0 - eps;
            let mut phi_m = vec![0.0; n_mult];
            assemble(model, &sm, &mut ws, &mut forces, &mut phi_m, None);
            let mut bv = vec![0.0; n];
            let mut x = vec![0.0; n];
            x[..n_dof].copy_from_slice(&vdir);
            base.mul_add(&kvals, &x, &mut bv);
            let (mut num, mut den) = (0.0, 0.0);
            for &r in &tdep_rows {
                let pt = (phi_t[r] - phi_m[r]) / (2.0 * eps);
                let b = bv[n_dof + r];
                num -= pt * b;
                den += b * b;
            }
            if !(den > 0.0) {
                return Err(SolveError::SteadyStateNotFound {
                    reason: "the prescribed speed does not act on the initial speed pattern (the constrained body is not turning)".into(),
                });
            }
            s = num / den;
            steady_velocity(model, &reference, &pat, s, state);
            assemble(model, state, &mut ws, &mut forces, &mut phi, None);
        } else {
            // speed column dF/ds -> J column C vdir; gauge row: phase along the pattern
            let mut cv = vec![0.0; n];
            let mut x = vec![0.0; n];
            x[..n_dof].copy_from_slice(&vdir);
            base.mul_add(&cvals, &x, &mut cv);
            for i in 0..n {
                if let Some(p) = bpat.index(i, n) {
                    vals[p] += cv[i];
                }
            }
            for j in 0..n_dof {
                if let Some(p) = bpat.index(n, j) {
                    vals[p] += vdir[j] / pat.norm;
                }
            }
            let sensitivity: f64 = vdir.iter().zip(&cv).map(|(a, b)| a * b).sum();
            let scale: f64 = cv.iter().map(|x| x.abs()).fold(0.0, f64::max).max(1e-300);
            if sensitivity.abs() <= 1e-12 * scale * pat.norm {
                if it == 0 {
                    return Err(SolveError::SteadyStateNotFound {
                        reason: "the speed is not determined: the train has no speed-dependent load (e.g. a propeller law) or prescribed speed".into(),
                    });
                }
                // the loads have stopped responding to speed part-way: nothing balances
                let (i, f) = forces.iter().enumerate().fold((0, 0.0f64), |a, (i, f)| {
                    if f.abs() > a.1 { (i, f.abs()) } else { a }
                });
                return Err(SolveError::SteadyStateNotFound {
                    reason: format!(
                        "no equilibrium: at iteration {it} (speed scale {s:.6e} of the initial speeds) the speed-dependent loads no longer change with speed, with residual {f:.3e} on {} (acting: {}); hint: the drive exceeds what the loads absorb at any speed (a saturating torque table?)",
                        describe(i),
                        super::diagnose::describe_elements_on(model, i)
                    ),
                });
            }
        }
        rhs[..n_dof].copy_from_slice(&forces);
        for m in 0..n_mult {
            rhs[n_dof + m] = -phi[m];
        }
        if !prescribed {
            rhs[n] = -phase;
        }
        let singular = |f: LuFailure| SolveError::Singular {
            t: t0,
            iteration: it,
            equation: match f {
                LuFailure::Singular { index: Some(i) } => describe(i),
                _ => "the steady-state Jacobian".into(),
            },
            hint: format!(
                "a body may be held in no direction but its spin, or the speed may be undetermined{}",
                match f {
                    LuFailure::Singular { index: Some(i) } if i < n_dof => format!(
                        "; acting on {}: {}",
                        model.describe_unknown(i),
                        super::diagnose::describe_elements_on(model, i)
                    ),
                    _ => String::new(),
                }
            ),
        };
        lu.factor(&vals).map_err(singular)?;
        lu.solve_in_place(&mut rhs).map_err(singular)?;
        // Damped Newton: a correction larger than MAX_STEP (m or rad) is scaled down as a
        // whole. It is taken only when a direction is (nearly) unrestrained at the guess,
        // e.g. gears resting inside their backlash with no mesh stiffness; the scaled step
        // closes the gap and the next Jacobian has the mesh back.
        const MAX_STEP: f64 = 1.0;
        let largest = rhs[..n_dof].iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if largest > MAX_STEP {
            let f = MAX_STEP / largest;
            rhs.iter_mut().for_each(|x| *x *= f);
        }
        let mut step: f64 = 0.0;
        for i in 0..n_dof {
            step = step.max(rhs[i].abs());
        }
        // Backtracking: while far from the solution, halve the correction until the
        // largest residual force drops (a guess with gears inside their backlash makes
        // full Newton steps cycle between the flanks). Near the solution the full step is
        // always taken: its residual is round-off. Each correction is a left increment of
        // the current configuration, the perturbation the element Jacobians are taken for.
        // (Accumulating a total increment from the start and retracting exp(dq) R0 instead
        // mixes the tilt directions by the SO(3) Jacobian of the accumulated spin phase,
        // J_l(dq), and Newton converges only linearly: a 0.33 rad phase gave a contraction
        // of (1 - cos 0.33) / 0.33 = 0.16.)
        let r0 = forces.iter().fold(0.0f64, |a, f| a.max(f.abs()));
        if step > 1e-8 {
            let mut f_step = 1.0;
            let mut best = (f64::INFINITY, 1.0);
            let mut trial = state.clone();
            for _ in 0..7 {
                retract_scaled(model, state, &rhs[..n_dof], f_step, &mut trial);
                for m in 0..n_mult {
                    trial.lambda[m] = state.lambda[m] + f_step * rhs[n_dof + m];
                }
                let st = if prescribed { s } else { s + f_step * rhs[n] };
                steady_velocity(model, &reference, &pat, st, &mut trial);
                assemble(model, &trial, &mut ws, &mut forces, &mut phi, None);
                let r = forces.iter().fold(0.0f64, |a, f| a.max(f.abs()));
                if r < best.0 {
                    best = (r, f_step);
                }
                if r < r0 {
                    break;
                }
                f_step *= 0.5;
            }
            if best.1 < 1.0 {
                rhs.iter_mut().for_each(|x| *x *= best.1);
                step *= best.1;
            }
        }
        if !prescribed {
            phase += vdir.iter().zip(&rhs).map(|(a, b)| a * b).sum::<f64>() / pat.norm;
        }
        let current = state.clone();
        retract(model, &current, &rhs[..n_dof], state);
        for m in 0..n_mult {
            state.lambda[m] += rhs[n_dof + m];
        }
        let ds = if prescribed { 0.0 } else { rhs[n] };
        s += ds;
        if !s.is_finite() || !step.is_finite() {
            return Err(SolveError::SteadyStateNotFound {
                reason: format!("Newton produced a non-finite correction at iteration {it}"),
            });
        }
        if step <= opts.abs_tol && ds.abs() <= opts.speed_tol * s.abs().max(1e-300) {
            steady_velocity(model, &reference, &pat, s, state);
            model.commit_memory(state);
            assemble(model, state, &mut ws, &mut forces, &mut phi, None);
            return Ok(SteadyReport {
                iterations: it + 1,
                speed_scale: s,
                residual_force: forces.iter().fold(0.0f64, |a, f| a.max(f.abs())),
                residual_constraint: phi.iter().fold(0.0f64, |a, f| a.max(f.abs())),
                speed_prescribed: prescribed,
            });
        }
    }
    let mut idx: Vec<usize> = (0..n_dof).collect();
    idx.sort_by(|&a, &b| forces[b].abs().total_cmp(&forces[a].abs()));
    let worst: Vec<Contributor> = idx
        .into_iter()
        .take(3)
        .map(|i| Contributor {
            equation: model.describe_unknown(i),
            value: forces[i].abs(),
        })
        .collect();
    Err(SolveError::NewtonDiverged {
        t: t0,
        iterations: opts.max_iterations,
        residual: forces.iter().fold(0.0f64, |a, f| a.max(f.abs())),
        worst,
        hint: "the steady state may not exist (input torque exceeding what the loads absorb at any speed), or the initial speeds are far from it".into(),
    })
}
