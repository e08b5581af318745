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

use crate::error::SolveError;
use crate::math::rotation::orthogonal_unit;
use crate::model::nodes::NodeKind;
use crate::model::retract::retract;
use crate::model::{Model, Params, State};
use crate::solvers::sensors::{Recorder, SensorSpec};
use crate::solvers::steady::SteadyOptions;
use crate::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{Complex, DMatrix, DVector, UnitQuaternion, Vector3};
use rayon::prelude::*;
use std::f64::consts::PI;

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

/// One harmonic of a channel: `amplitude cos(2 pi order t / T + phase)`, `t` from the
/// period's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// Multiple of the cycle frequency (1 = the mesh frequency).
    pub order: usize,
    /// Amplitude (channel units).
    pub amplitude: f64,
    /// Phase (rad).
    pub phase: f64,
}

/// One period of a channel and its summary.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelPeriod {
    /// Channel name, `"<item>.<quantity>"` as the [`Recorder`] names it.
    pub name: String,
    /// `N + 1` samples at the steps of the period, both ends included.
    pub values: Vec<f64>,
    /// Change over the period, `values[N] - values[0]` (zero to tolerance for a periodic
    /// quantity; the spin angle advance for an angle).
    pub drift: f64,
    /// Time average over the period.
    pub mean: f64,
    /// Smallest of the `N` samples of the period.
    pub min: f64,
    /// Largest of the `N` samples of the period.
    pub max: f64,
    /// `max - min` of the samples (a sampled peak: the continuous one can lie higher by
    /// up to about `(pi / N)^2 / 2` of the amplitude).
    pub peak_to_peak: f64,
    /// Harmonics 1, 2, ... of the cycle frequency (exact DFT bins of the `N` samples).
    pub harmonics: Vec<Harmonic>,
    /// DFT bins `0..=N/2` of the drift-free samples.
    coefficients: Vec<Complex<f64>>,
}

impl ChannelPeriod {
    fn new(name: String, values: Vec<f64>, harmonics: usize) -> Self {
        let n = values.len() - 1;
        let drift = values[n] - values[0];
        let p: Vec<f64> = (0..n)
            .map(|k| values[k] - drift * k as f64 / n as f64)
            .collect();
        let coefficients: Vec<Complex<f64>> = (0..=n / 2)
            .map(|m| {
                let mut s = Complex::new(0.0, 0.0);
                for (k, &x) in p.iter().enumerate() {
                    // twiddle angle reduced in integers: exact to round-off for any N
                    let th = -2.0 * PI * ((m * k) % n) as f64 / n as f64;
                    s += Complex::new(x * th.cos(), x * th.sin());
                }
                s
            })
            .collect();
        let harm = (1..=harmonics.min(n / 2))
            .map(|m| {
                let c = coefficients[m];
                let f = if 2 * m == n { 1.0 } else { 2.0 };
                Harmonic {
                    order: m,
                    amplitude: f * c.norm() / n as f64,
                    phase: c.im.atan2(c.re),
                }
            })
            .collect();
        let (min, max) = values[..n]
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        Self {
            name,
            drift,
            mean: coefficients[0].re / n as f64 + 0.5 * drift,
            min,
            max,
            peak_to_peak: max - min,
            harmonics: harm,
            coefficients,
            values,
        }
    }

    /// Harmonic of order `order` (1-based), if reported.
    pub fn harmonic(&self, order: usize) -> Option<&Harmonic> {
        self.harmonics.iter().find(|h| h.order == order)
    }

    /// The channel at `fraction` of the period (0 = start, 1 = end; any real number),
    /// by trigonometric interpolation of the samples plus the linear drift.
    pub fn value_at(&self, fraction: f64) -> f64 {
        let n = self.values.len() - 1;
        let mut x = self.coefficients[0].re;
        for (m, c) in self.coefficients.iter().enumerate().skip(1) {
            let (s, co) = (2.0 * PI * m as f64 * fraction).sin_cos();
            let re = c.re * co - c.im * s;
            x += if 2 * m == n { re } else { 2.0 * re };
        }
        x / n as f64 + self.drift * fraction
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

/// How each node's coordinates advance over one period (per unit advance of the reference).
#[derive(Clone, Debug)]
enum Advance {
    /// Rigid node turning about its body-frame axis `axis` at `ratio` times the reference.
    Rigid { axis: Vector3<f64>, ratio: f64 },
    /// Linear node whose coordinates advance at `ratio[i]` times the reference.
    Linear(Vec<f64>),
}

/// Which extra unknown takes the reference body's phase slot. The unknown `y` is relative
/// to the reference body's start speed `w_s`, `T = Delta (1 + y) / w_s` or
/// `Delta = w_s T (1 + y)`, so that the dominant term of the spin-angle condition,
/// `w_s T = Delta`, is linear in the unknowns (with `T` itself as the unknown, a Newton step
/// that changes the speed by tens of percent misses the angle by the product of the two
/// changes, and the iteration stalls).
#[derive(Clone, Copy, Debug)]
enum Mode {
    /// Autonomous: the advance is given, the period is unknown.
    Period { advance: f64, phase: Phase },
    /// Periodic in time: the period is given, the reference advance is unknown.
    Advance { period: f64, phase: Phase },
    /// Nothing spins: the period is given.
    Fixed { period: f64 },
}

/// The reference body's phase slot: unknowns `slot..slot + 3` are the rotation increment
/// in the basis (spin axis, two normals); the first is replaced by the extra unknown.
#[derive(Clone, Copy, Debug)]
struct Phase {
    slot: usize,
    basis: [Vector3<f64>; 3],
}

struct Shooter<'m> {
    model: &'m Model,
    params: &'m Params,
    reference: State,
    n: usize,
    steps: usize,
    topts: TransientOptions,
    advances: Vec<Advance>,
    mode: Mode,
    /// Residual weights (tolerances), `3 n`.
    weights: Vec<f64>,
    /// Unknown scales, `3 n`.
    scales: Vec<f64>,
}

struct Shot {
    residual: Vec<f64>,
    start: State,
}

impl Shooter<'_> {
    fn phase(&self) -> Option<Phase> {
        match self.mode {
            Mode::Period { phase, .. } | Mode::Advance { phase, .. } => Some(phase),
            Mode::Fixed { .. } => None,
        }
    }

    /// Spin speed of the reference body about its axis at the start given by `z`.
    fn start_speed(&self, p: &Phase, z: &[f64]) -> f64 {
        let o = p.slot;
        let v = &self.reference.v;
        let w = Vector3::new(
            v[o] + z[self.n + o],
            v[o + 1] + z[self.n + o + 1],
            v[o + 2] + z[self.n + o + 2],
        );
        w.dot(&p.basis[0])
    }

    /// Period and reference advance at the unknowns `z`.
    fn period_advance(&self, z: &[f64]) -> (f64, f64) {
        match self.mode {
            Mode::Period { advance, phase } => (
                advance / self.start_speed(&phase, z) * (1.0 + z[phase.slot]),
                advance,
            ),
            Mode::Advance { period, phase } => (
                period,
                self.start_speed(&phase, z) * period * (1.0 + z[phase.slot]),
            ),
            Mode::Fixed { period } => (period, 0.0),
        }
    }

    /// Start state of a shot: `x_r` moved by the unknowns `z`, made consistent (`vdot`,
    /// multipliers) by the integrator, with the acceleration variable set from `z`.
    fn start(&self, z: &[f64], ga: &mut GeneralizedAlpha<'_>) -> Result<State, SolveError> {
        let n = self.n;
        let mut dq = z[..n].to_vec();
        if let Some(p) = self.phase() {
            // no component along the spin axis (basis[0]): the phase condition; its slot
            // holds the period or the advance
            let [_, b1, b2] = p.basis;
            let phi = b1 * z[p.slot + 1] + b2 * z[p.slot + 2];
            dq[p.slot..p.slot + 3].copy_from_slice(phi.as_slice());
        }
        let mut s = self.reference.clone();
        retract(self.model, &self.reference, &dq, &mut s);
        for i in 0..n {
            s.v[i] = self.reference.v[i] + z[n + i];
        }
        ga.initialize(&mut s)?;
        for i in 0..n {
            s.a[i] = self.reference.a[i] + z[2 * n + i];
        }
        Ok(s)
    }

    /// Integrate one period from the start given by `z`; the residual
    /// `x(t0 + T) - S_Delta x(t0)` (configuration as a spatial rotation vector per rigid
    /// node, velocities, accelerations).
    fn shoot(&self, z: &[f64], mut rec: Option<&mut Recorder>) -> Result<Shot, SolveError> {
        let (period, advance) = self.period_advance(z);
        if !(period.is_finite() && period > 0.0) {
            return Err(not_found(format!(
                "the period became {period:.3e} s: the reference body stopped or reversed"
            )));
        }
        let h = period / self.steps as f64;
        let topts = TransientOptions {
            step: h,
            adaptive: None,
            ..self.topts
        };
        let mut ga = GeneralizedAlpha::new(self.model, self.params, topts)?;
        let start = self.start(z, &mut ga)?;
        let mut s = start.clone();
        let t0 = s.t;
        if let Some(r) = rec.as_deref_mut() {
            r.record(self.model, self.params, &s);
        }
        for k in 0..self.steps {
            ga.step(&mut s, h)?;
            s.t = t0 + (k + 1) as f64 * h;
            if let Some(r) = rec.as_deref_mut() {
                r.record(self.model, self.params, &s);
            }
        }
        let n = self.n;
        let mut r = vec![0.0; 3 * n];
        for (node, adv) in self.model.nodes().iter().zip(&self.advances) {
            let o = node.dof_offset;
            match (&node.kind, adv) {
                (NodeKind::Rigid, Advance::Rigid { axis, ratio }) => {
                    let c = node.config_offset;
                    let (p0, q0) = (start.rigid[c].position, start.rigid[c].orientation);
                    let (p1, q1) = (s.rigid[c].position, s.rigid[c].orientation);
                    let spin = UnitQuaternion::from_scaled_axis(q0 * axis * (ratio * advance));
                    let target = spin * q0;
                    let rot = (q1 * target.inverse()).scaled_axis();
                    let dp = p1 - p0;
                    r[o..o + 3].copy_from_slice(dp.as_slice());
                    r[o + 3..o + 6].copy_from_slice(rot.as_slice());
                }
                (NodeKind::Linear { n: m }, Advance::Linear(ratios)) => {
                    let c = node.config_offset;
                    for i in 0..*m {
                        r[o + i] = s.linear[c + i] - start.linear[c + i] - ratios[i] * advance;
                    }
                }
                _ => unreachable!("advances are built node by node from the same model"),
            }
        }
        for i in 0..n {
            // against the unknown, not the start after `initialize` projected it onto the
            // velocity constraints: a constrained velocity then has the column -1 instead
            // of 0, and the solution lies on the constraints because the end state does
            r[n + i] = s.v[i] - (self.reference.v[i] + z[n + i]);
            r[2 * n + i] = s.a[i] - start.a[i];
        }
        Ok(Shot { residual: r, start })
    }

    fn scaled_norm(&self, r: &[f64]) -> f64 {
        r.iter()
            .zip(&self.weights)
            .fold(0.0f64, |m, (x, w)| m.max((x / w).abs()))
    }

    /// Scaled Jacobian `diag(1/w) dr/dz diag(u)` by forward differences.
    fn jacobian(
        &self,
        z: &[f64],
        r0: &[f64],
        fd: f64,
        parallel: bool,
    ) -> Result<DMatrix<f64>, SolveError> {
        let m = z.len();
        let column = |j: usize| -> Result<Vec<f64>, SolveError> {
            let mut zp = z.to_vec();
            let eps = fd * self.scales[j];
            zp[j] += eps;
            let shot = self.shoot(&zp, None)?;
            Ok(shot
                .residual
                .iter()
                .zip(r0)
                .zip(&self.weights)
                .map(|((a, b), w)| (a - b) / w / fd)
                .collect())
        };
        let cols: Vec<Vec<f64>> = if parallel {
            (0..m)
                .into_par_iter()
                .map(column)
                .collect::<Result<_, _>>()?
        } else {
            (0..m).map(column).collect::<Result<_, _>>()?
        };
        Ok(DMatrix::from_fn(m, m, |i, j| cols[j][i]))
    }

    fn describe(&self, i: usize) -> String {
        let n = self.n;
        let (what, k) = match i / n {
            0 => ("configuration", i),
            1 => ("velocity", i - n),
            _ => ("acceleration", i - 2 * n),
        };
        let unknown = self.model.describe_unknown(k);
        match self.phase() {
            Some(p) if k == p.slot && i / n == 0 => match self.mode {
                Mode::Period { .. } => {
                    format!("{unknown} (spin about its axis; unknown: the period)")
                }
                _ => format!("{unknown} (spin about its axis; unknown: the advance)"),
            },
            _ => format!("{what} of {unknown}"),
        }
    }

    /// The unknown `j` (a Jacobian column), which differs from the residual row `j` only
    /// in the reference body's rotation block (spin slot and the two tilts about normals).
    fn describe_column(&self, j: usize) -> String {
        match self.phase() {
            Some(p) if j == p.slot => match self.mode {
                Mode::Period { .. } => "the period".into(),
                _ => "the spin advance over the period".into(),
            },
            Some(p) if j > p.slot && j < p.slot + 3 => {
                let body = self.model.describe_unknown(p.slot - 3);
                let body = body.split(" dof").next().unwrap_or(&body).to_string();
                format!("the tilt of {body} about a normal to its spin axis")
            }
            _ => self.describe(j),
        }
    }

    fn worst(&self, r: &[f64]) -> String {
        super::diagnose::largest(r, |i| self.weights[i], 3)
            .iter()
            .map(|&(i, _)| format!("{} ({:.3e})", self.describe(i), r[i]))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

fn not_found(reason: String) -> SolveError {
    SolveError::SteadyStateNotFound { reason }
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
    let bad = |s: String| SolveError::InvalidOptions(s);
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
    let mut rec = Recorder::new(model, channels, 0.0).map_err(|e| bad(e.to_string()))?;
    let n = model.n_dof();
    let nsteps = opts.steps_per_period;

    // 1. stationary start (speeds, speed ratios, mean deflections)
    let moving = state.v.iter().any(|v| *v != 0.0);
    if opts.steady_start && moving {
        SteadyOptions::default().solve(model, params, state).map_err(|e| {
            not_found(format!(
                "no stationary starting point (direct steady state with the mesh stiffness at the start angle): {e}"
            ))
        })?;
    }

    // 2. the reference body and every node's advance per unit reference advance
    let omega = |node: &crate::model::nodes::Node| {
        let o = node.dof_offset;
        Vector3::new(state.v[o + 3], state.v[o + 4], state.v[o + 5])
    };
    let w_max = model
        .nodes()
        .iter()
        .filter(|nd| nd.is_rigid())
        .map(|nd| omega(nd).norm())
        .fold(0.0, f64::max);
    let reference = match cycle {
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
            let w = omega(&model.nodes()[id.index()]).norm();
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
                .filter(|(_, nd)| nd.is_rigid() && omega(nd).norm() > 0.0)
                .max_by(|a, b| omega(a.1).norm().total_cmp(&omega(b.1).norm()))
                .map(|(i, _)| i)
        }
    };
    let w_ref = reference
        .map(|i| omega(&model.nodes()[i]).norm())
        .unwrap_or(0.0);
    let mut advances = Vec::with_capacity(model.nodes().len());
    for node in model.nodes() {
        match node.kind {
            NodeKind::Rigid => {
                let w = omega(node);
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
    // the shift must be a symmetry: spinning bodies axisymmetric about their spin axes
    // (or turned by whole revolutions)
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
    let period0 = match cycle {
        Cycle::Spin { angle, .. } => angle / w_ref,
        Cycle::Time { period } => *period,
    };
    let big_omega = 2.0 * PI / period0;

    // 3. a few periods of integration from the stationary start
    let topts = TransientOptions {
        step: period0 / nsteps as f64,
        adaptive: None,
        ..opts.transient
    };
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

    // 4. shooting unknowns and scales
    let phase = reference.map(|i| {
        let node = &model.nodes()[i];
        let q = state.rigid[node.config_offset].orientation;
        let axis = match &advances[i] {
            Advance::Rigid { axis, .. } => q * axis,
            Advance::Linear(_) => Vector3::x(),
        };
        let b1 = orthogonal_unit(&axis);
        Phase {
            slot: node.dof_offset + 3,
            basis: [axis, b1, axis.cross(&b1)],
        }
    });
    let mode = match (cycle, phase) {
        (Cycle::Spin { angle, .. }, Some(phase)) => Mode::Period {
            advance: *angle,
            phase,
        },
        (Cycle::Time { period }, Some(phase)) => Mode::Advance {
            period: *period,
            phase,
        },
        (_, None) => Mode::Fixed { period: period0 },
    };
    let mut weights = vec![opts.abs_tol; 3 * n];
    let mut scales = vec![1.0; 3 * n];
    for i in 0..n {
        weights[n + i] = opts.abs_tol * big_omega;
        weights[2 * n + i] = opts.abs_tol * big_omega * big_omega;
        scales[n + i] = big_omega;
        scales[2 * n + i] = big_omega * big_omega;
    }
    if let Some(p) = phase {
        // a relative change of the period (or advance) that turns the reference body by
        // about one unit of configuration
        scales[p.slot] = 1.0 / (w_ref * period0);
    }
    let shooter = Shooter {
        model,
        params,
        reference: state.clone(),
        n,
        steps: nsteps,
        topts,
        advances,
        mode,
        weights,
        scales,
    };

    // 5. Newton on the shooting equations: converged when both the periodicity residual
    // and the Newton correction are within tolerance (a slow mode, such as the speed
    // settling against its load over many periods, makes the correction much larger than
    // the residual)
    let m = 3 * n;
    let mut z = vec![0.0; m];
    let mut shot = shooter.shoot(&z, None)?;
    let mut norm = shooter.scaled_norm(&shot.residual);
    let mut history = vec![norm];
    let (mut shots, mut jacobians, mut iterations) = (1usize, 0usize, 0usize);
    let mut jac: Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>> = None;
    loop {
        let mut fresh = false;
        if jac.is_none() {
            let j = shooter.jacobian(&z, &shot.residual, opts.fd_step, opts.parallel)?;
            shots += m;
            jacobians += 1;
            fresh = true;
            let lu = j.lu();
            // a vanishing pivot names an unknown the period does not determine
            let u = lu.u();
            let dmax = (0..m).map(|i| u[(i, i)].abs()).fold(0.0, f64::max);
            if let Some(i) = (0..m).find(|&i| {
                let d = u[(i, i)].abs();
                d.is_nan() || d <= 1e-13 * dmax
            }) {
                return Err(not_found(format!(
                    "the shooting Jacobian is singular at {}: the period does not determine it (a free spin phase, or an undetermined speed)",
                    shooter.describe_column(i)
                )));
            }
            jac = Some(lu);
        }
        let rs = DVector::from_iterator(
            m,
            shot.residual
                .iter()
                .zip(&shooter.weights)
                .map(|(r, w)| -r / w),
        );
        let dzs = jac
            .as_ref()
            .and_then(|lu| lu.solve(&rs))
            .ok_or_else(|| not_found("the shooting Jacobian is singular".into()))?;
        let correction = dzs.iter().fold(0.0f64, |a, d| a.max(d.abs())) / opts.abs_tol;
        if norm <= 1.0 && correction <= 1.0 {
            for j in 0..m {
                z[j] += dzs[j] * shooter.scales[j];
            }
            break;
        }
        if iterations >= opts.max_iterations {
            return Err(not_found(format!(
                "periodic steady state: Newton on the shooting equations did not converge in {} iterations (scaled residual {:.3e}, correction {:.3e}, history {:?}); largest mismatch after one period: {}",
                opts.max_iterations,
                norm,
                correction,
                history
                    .iter()
                    .map(|x| format!("{x:.2e}"))
                    .collect::<Vec<_>>(),
                shooter.worst(&shot.residual)
            )));
        }
        iterations += 1;
        // step halving: accept the first fraction that reduces the scaled residual (or
        // keeps it within tolerance while the correction converges)
        let mut lam = 1.0;
        let mut accepted = None;
        for _ in 0..8 {
            let zt: Vec<f64> = (0..m)
                .map(|j| z[j] + lam * dzs[j] * shooter.scales[j])
                .collect();
            let (period, _) = shooter.period_advance(&zt);
            if period.is_finite() && period > 0.0 {
                shots += 1;
                match shooter.shoot(&zt, None) {
                    Ok(s) => {
                        let nt = shooter.scaled_norm(&s.residual);
                        if nt < norm || nt <= 1.0 {
                            accepted = Some((zt, s, nt));
                            break;
                        }
                    }
                    // a step too long for the integrator: shorten it, unless it is short
                    Err(e) if lam <= 1.0 / 64.0 => return Err(e),
                    Err(_) => {}
                }
            }
            lam *= 0.5;
        }
        match accepted {
            Some((zt, s, nt)) => {
                // chord iterations while they contract by 4x or better
                if nt > 1.0 && nt > 0.25 * norm {
                    jac = None;
                }
                z = zt;
                shot = s;
                norm = nt;
                history.push(norm);
            }
            None if fresh => {
                return Err(not_found(format!(
                    "periodic steady state: no Newton step reduces the shooting residual (scaled {:.3e}) even with a fresh Jacobian; largest mismatch after one period: {}",
                    norm,
                    shooter.worst(&shot.residual)
                )));
            }
            None => jac = None,
        }
    }

    // 6. the converged period, recorded
    let final_shot = shooter.shoot(&z, Some(&mut rec))?;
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
        reference_speed: if reference.is_some() {
            advance / period
        } else {
            0.0
        },
        advance,
        time: rec.time.clone(),
        channels,
        report,
    })
}
