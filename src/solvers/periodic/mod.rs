//! Periodic steady state of a train whose mesh stiffness or static transmission error
//! varies over the mesh cycle (issue 3 part 4; numerics-notes sections 3 and 4), by
//! shooting on the generalized-alpha integrator.
//!
//! # Formulation
//! With a mesh-cycle variation the train never becomes stationary: every quantity repeats
//! once per mesh cycle, i.e. each time the pinion has turned `2 pi / z_1`. The state is
//! periodic in the *mesh angle*, not in the nominal time: the speed carries a small ripple,
//! and with a speed-dependent load (the propeller law) the mean speed itself is unknown. The
//! periodicity condition after one period `T` is
//!
//! `x(t0 + T) = S_Delta x(t0)`,
//!
//! where `S_Delta` turns every spinning body about its own spin axis by its share of the
//! cycle angle `Delta` (`Delta_i = Delta w_i / w_ref`, the exact kinematic ratios of the
//! stationary state) and advances spinning linear coordinates likewise. For a body that is
//! axisymmetric about its spin axis, with its elements attached on that axis, the right
//! rotation `R -> R exp(Delta_i e_i)` leaves the equations of motion unchanged (inertia
//! `R J R^T`, the spatial angular velocity and the unwrapped mesh deflection are invariant),
//! so `S_Delta` is a symmetry and the shooting condition is well posed.
//!
//! Unknowns, relative to a reference state `x_r`: the configuration increment (as in
//! [`retract`]), the velocity and the generalized-alpha acceleration `a` (the
//! integrator's own state variable, so that the solution is an exact periodic orbit of the
//! discrete map and continues unchanged under [`GeneralizedAlpha::step`]), `3 n` in all.
//! For an autonomous train ([`Cycle::Spin`]) the spin phase of the reference body is fixed
//! (the phase condition) and the period takes its place, as `T = Delta (1 + y) / w_s`
//! relative to the reference body's start speed `w_s` (so that the dominant part of the
//! spin-angle condition, `w_s T = Delta`, stays linear when Newton changes the speed a lot);
//! for a forcing periodic in time ([`Cycle::Time`]) `T` is given and the reference body's
//! advance `Delta = w_s T (1 + y)` takes the place of its phase. This is the standard
//! shooting method for autonomous systems, the period an unknown closed by a phase
//! condition (Nayfeh & Balachandran, *Applied Nonlinear Dynamics*, Wiley 1995, numerical
//! methods for periodic solutions; Seydel, *Practical Bifurcation and Stability Analysis*,
//! 3rd ed., Springer 2010, shooting for periodic solutions).
//!
//! Newton's method solves the `3 n` equations. The Jacobian (the monodromy matrix minus the
//! shift, with the period column) is formed by forward differences of whole-period
//! integrations, in parallel over columns; it is reused while Newton contracts by at least
//! 4x per iteration (chord iterations) and rebuilt otherwise, with step halving when a full
//! step does not reduce the residual. Every shot starts a fresh integrator, so results do
//! not depend on the order or the thread the columns ran on.
//!
//! The starting point is the direct stationary steady state ([`SteadyOptions::solve`], with the
//! mesh stiffness frozen at the start angle) followed by a few periods of integration.
//!
//! # Why shooting rather than harmonic balance
//! - The result is the periodic orbit of the same discretisation the transient solver
//!   uses: a long run at the same step settles onto it (measured on the gear pair: 2e-9 of
//!   the ripple with a fresh Newton matrix every step, 2e-7 with the default modified
//!   Newton), which makes the check against long time integration sharp, and the returned
//!   state continues the orbit. The step error itself is second order, about 2e-3 of the
//!   TE ripple at 64 steps per mesh period on the gear pair.
//! - Every element enters unchanged: large rotations on SO(3), constraints with multipliers,
//!   the gear mesh with its unwrapped angles and contact loss. Harmonic balance would need an
//!   alternating frequency/time evaluation of all element forces on the rotating
//!   configuration and, with contact loss, many harmonics (Gibbs oscillation at the kinks).
//! - Its cost, `3 n + 1` period integrations per Jacobian, is small for trains of tens to a
//!   few hundred DOFs; harmonic balance would win for large models with smooth forces.
//!
//! # Limits
//! - The Jacobian costs `3 n` whole-period integrations (forward differences); for models
//!   of many hundred DOFs a linearised (variational) propagation would be cheaper.
//! - The stability of the orbit (Floquet multipliers) is not reported; a long run from the
//!   returned state shows it.
//! - With contact loss (backlash) the finite differences see a non-smooth map; this is not
//!   tested yet.
//! - [`Cycle::Time`] with forces that also depend on spin angles is quasi-periodic in
//!   general and will not converge unless the two periods are commensurate.
//!
//! # Example
//! ```
//! use driveline::elements::gear_mesh::MeshHarmonic;
//! use driveline::reference::GearPair;
//! use driveline::solvers::sensors::SensorSpec;
//! use driveline::solvers::periodic::{Cycle, PeriodicOptions};
//! use driveline::model::State;
//!
//! // the gear-pair benchmark with a 10 % first-harmonic mesh-stiffness variation, z_1 = 25
//! let ripple = MeshHarmonic { order: 1, amplitude: 0.1, phase: 0.0 };
//! let model = GearPair::benchmark()
//!     .builder_with_mesh(|m| m.stiffness_variation(25, vec![ripple]))
//!     .compile()
//!     .unwrap();
//! let mut state = State::initial(&model);
//! // nominal speed pattern (ratio 4); the solver finds the speed
//! let (p, g) = (model.node_id("pinion").unwrap(), model.node_id("gear").unwrap());
//! state.v[model.nodes()[p.index()].dof_offset + 3] = 200.0;
//! state.v[model.nodes()[g.index()].dof_offset + 3] = -50.0;
//! let channels = [SensorSpec::Element { element: "mesh".into(), quantity: "mesh_force_n".into() }];
//! let opts = PeriodicOptions { steps_per_period: 32, ..PeriodicOptions::default() };
//! let sol = opts.solve(&model, &model.params(), &mut state, &Cycle::mesh("pinion", 25), &channels)
//!     .unwrap();
//! let force = sol.channel("mesh.mesh_force_n").unwrap();
//! assert!((sol.reference_speed - 400.0).abs() < 0.1); // mean pinion speed, rad/s
//! assert!((force.mean - 106_417.8).abs() < 1e3); // T_p / r_bp, N
//! assert!(force.peak_to_peak > 1e3); // the stiffness variation makes the force ripple
//! ```

mod channel;
mod iteration;
mod setup;
mod shooting;

pub use channel::{ChannelPeriod, Harmonic};

use crate::error::SolveError;
use crate::model::{Model, Params, State};
use crate::solvers::sensors::{Recorder, SensorSpec};
use crate::solvers::transient::TransientOptions;
use iteration::Converged;
use shooting::Shooter;
use std::f64::consts::PI;

// the names of the documentation's links
#[cfg(doc)]
use crate::{
    model::retract::retract,
    solvers::{steady::SteadyOptions, transient::GeneralizedAlpha},
};

/// What repeats over one period.
#[derive(Clone, Debug, PartialEq)]
pub enum Cycle {
    /// The state repeats each time `body` has turned `angle` rad about its spin axis (the
    /// mesh cycle: `2 pi / z_1` of the pinion). The system must be autonomous (or its time
    /// dependence periodic with the resulting period, as a constant prescribed speed is);
    /// the period, and so the mean speed, is solved for.
    Spin {
        /// Reference body (the pinion).
        body: String,
        /// Spin angle of one period (rad).
        angle: f64,
    },
    /// The state repeats after `period` seconds (a forcing periodic in time). If bodies
    /// spin, the fastest is the phase reference and its advance over the period is solved
    /// for; the forces must not depend on the spin angle then.
    Time {
        /// Period (s).
        period: f64,
    },
}

impl Cycle {
    /// The mesh cycle of a pinion with `teeth` teeth: [`Cycle::Spin`] over `2 pi / teeth`.
    pub fn mesh(pinion: &str, teeth: u32) -> Self {
        Cycle::Spin {
            body: pinion.into(),
            angle: 2.0 * PI / teeth as f64,
        }
    }
}

/// Options of the periodic steady-state solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicOptions {
    /// Fixed integration steps per period, `N` (the step is `T / N`).
    pub steps_per_period: usize,
    /// Integrator settings: `rho_inf` and the Newton tolerances of each step (`step` and
    /// `adaptive` are ignored: shooting needs `N` fixed steps). Each shot reuses its first
    /// factorisation (modified Newton), whose stopping rule leaves step errors above the
    /// tolerance when stiffness varies along the period; `reuse_jacobian: false` solves
    /// every step to its tolerance, at several times the cost.
    pub transient: TransientOptions,
    /// Periodicity tolerance on the configuration (m or rad); velocities are held to
    /// `abs_tol 2 pi / T` and accelerations to `abs_tol (2 pi / T)^2`.
    pub abs_tol: f64,
    /// Newton iterations allowed on the shooting equations.
    pub max_iterations: usize,
    /// Finite-difference perturbation of the configuration (m or rad), scaled like the
    /// tolerances for velocities and accelerations.
    pub fd_step: f64,
    /// Periods integrated from the stationary start before Newton.
    pub warmup_periods: usize,
    /// Start from the direct stationary steady state (ignored when nothing moves).
    pub steady_start: bool,
    /// Harmonics of the cycle frequency to report per channel (at most `N / 2`).
    pub harmonics: usize,
    /// Integrate the Jacobian columns in parallel (rayon).
    pub parallel: bool,
}

impl Default for PeriodicOptions {
    fn default() -> Self {
        Self {
            steps_per_period: 64,
            transient: TransientOptions {
                // far below the periodicity tolerance, so that finite differences of
                // whole-period integrations see the dynamics, not Newton's stopping noise
                abs_tol: 1e-12,
                rel_tol: 1e-10,
                ..TransientOptions::default()
            },
            abs_tol: 1e-10,
            max_iterations: 20,
            fd_step: 1e-7,
            warmup_periods: 1,
            steady_start: true,
            harmonics: 6,
            parallel: true,
        }
    }
}

/// Convergence record of a periodic solve.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicReport {
    /// Newton steps taken on the shooting equations (0 if the start was periodic
    /// already, with the correction from one Jacobian within tolerance).
    pub iterations: usize,
    /// Jacobian (monodromy) evaluations.
    pub jacobians: usize,
    /// Whole-period integrations.
    pub shots: usize,
    /// Integration steps in all shots.
    pub steps: usize,
    /// Scaled periodicity residual (<= 1 is within tolerance): at the start, after each
    /// Newton step, and last that of the recorded period (after the final correction).
    pub history: Vec<f64>,
    /// Largest configuration mismatch after one period (m or rad).
    pub residual_configuration: f64,
    /// Largest velocity mismatch (m/s or rad/s).
    pub residual_velocity: f64,
    /// Largest mismatch of the integrator's acceleration variable (m/s^2 or rad/s^2).
    pub residual_acceleration: f64,
}

/// A periodic steady state.
#[derive(Clone, Debug)]
pub struct PeriodicSolution {
    /// Period `T` (s).
    pub period: f64,
    /// Cycle frequency `1 / T` (Hz): the mesh frequency for a mesh cycle.
    pub frequency: f64,
    /// Mean spin speed of the reference body over the period (rad/s; 0 if nothing spins).
    pub reference_speed: f64,
    /// Spin advance of the reference body over the period (rad).
    pub advance: f64,
    /// Sample times, `N + 1` from the start of the period to its end (s).
    pub time: Vec<f64>,
    /// The requested channels over one period.
    pub channels: Vec<ChannelPeriod>,
    /// Convergence record.
    pub report: PeriodicReport,
}

impl PeriodicSolution {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&ChannelPeriod> {
        self.channels.iter().find(|c| c.name == name)
    }
}

/// Find the periodic steady state over `cycle` and record `channels` over one period
/// ([`PeriodicOptions::solve`]).
///
/// `state` holds the initial guess: the train at its nominal speeds (their pattern fixes
/// the speed ratios), as for [`SteadyOptions::solve`]. On success it holds the consistent state at
/// the start of the period, including the integrator's acceleration variable: continue
/// the orbit with [`GeneralizedAlpha::step`] at `period / steps_per_period` without calling
/// `initialize` (which would reset that variable).
///
/// Errors: [`SolveError::InvalidOptions`] for bad options or channels,
/// [`SolveError::SteadyStateNotFound`] naming the equations that stay non-periodic, a
/// reference body that does not spin, or a spinning body that is not axisymmetric; the
/// integrator's own errors if a shot fails.
impl PeriodicOptions {
    /// The periodic steady state of `model` with `params` (see
    /// [`periodic_steady_state`]).
    pub fn solve(
        &self,
        model: &Model,
        params: &Params,
        state: &mut State,
        cycle: &Cycle,
        channels: &[SensorSpec],
    ) -> Result<PeriodicSolution, SolveError> {
        periodic_steady_state(model, params, state, cycle, channels, *self)
    }
}

fn periodic_steady_state(
    model: &Model,
    params: &Params,
    state: &mut State,
    cycle: &Cycle,
    channels: &[SensorSpec],
    opts: PeriodicOptions,
) -> Result<PeriodicSolution, SolveError> {
    setup::check_options(&opts)?;
    let mut rec = Recorder::new(model, channels, 0.0).map_err(|e| bad(e.to_string()))?;
    let nsteps = opts.steps_per_period;

    // 1. stationary start (speeds, speed ratios, mean deflections)
    setup::stationary_start(model, params, state, &opts)?;

    // 2. the reference body and every node's advance per unit reference advance
    let spin = setup::SpinPattern::new(model, state, cycle)?;
    let (reference, period0) = (spin.reference, spin.period0);

    // 3. a few periods of integration from the stationary start
    let topts = TransientOptions {
        step: period0 / nsteps as f64,
        adaptive: None,
        ..opts.transient
    };
    setup::warm_up(model, params, state, topts, &opts, period0)?;

    // 4. shooting unknowns and scales
    let shooter = Shooter::new(model, params, state, cycle, spin, topts, &opts);

    // 5. Newton on the shooting equations
    let converged = iteration::newton(&shooter, &opts)?;

    // 6. the converged period, recorded
    recorded_period(
        &shooter,
        converged,
        &mut rec,
        state,
        &opts,
        reference.is_some(),
    )
}

/// The solution over the converged period: one more shot at the unknowns of `done`,
/// recorded by `rec`, its start left in `state`; `spins`: a reference body gives the phase.
fn recorded_period(
    shooter: &Shooter<'_>,
    done: Converged,
    rec: &mut Recorder,
    state: &mut State,
    opts: &PeriodicOptions,
    spins: bool,
) -> Result<PeriodicSolution, SolveError> {
    let Converged {
        z,
        mut history,
        mut shots,
        jacobians,
        iterations,
    } = done;
    let n = shooter.n;
    let nsteps = opts.steps_per_period;
    let final_shot = shooter.shoot(&z, Some(&mut *rec))?;
    shots += 1;
    let (period, advance) = shooter.period_advance(&z);
    let r = &final_shot.residual;
    let part = |k: usize| {
        r[k * n..(k + 1) * n]
            .iter()
            .fold(0.0f64, |a, x| a.max(x.abs()))
    };
    history.push(shooter.scaled_norm(r));
    let report = PeriodicReport {
        iterations,
        jacobians,
        shots,
        steps: shots * nsteps + opts.warmup_periods * nsteps,
        history,
        residual_configuration: part(0),
        residual_velocity: part(1),
        residual_acceleration: part(2),
    };
    *state = final_shot.start;
    let channels = rec
        .names()
        .iter()
        .zip(&rec.values)
        .map(|(name, v)| ChannelPeriod::new(name.clone(), v.clone(), opts.harmonics))
        .collect();
    Ok(PeriodicSolution {
        period,
        frequency: 1.0 / period,
        reference_speed: if spins { advance / period } else { 0.0 },
        advance,
        time: rec.time.clone(),
        channels,
        report,
    })
}

fn bad(reason: String) -> SolveError {
    SolveError::InvalidOptions(reason)
}

fn not_found(reason: String) -> SolveError {
    SolveError::SteadyStateNotFound { reason }
}
