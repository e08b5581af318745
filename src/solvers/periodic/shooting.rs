//! The shooting map: one period integrated from the start given by the unknowns, the
//! periodicity residual `x(t0 + T) - S_Delta x(t0)`, its forward-difference Jacobian, and
//! the names of unknowns and equations for the reports.

use super::not_found;
use super::setup::SpinPattern;
use super::{Cycle, PeriodicOptions};
use crate::error::SolveError;
use crate::math::rotation::orthogonal_unit;
use crate::model::nodes::NodeKind;
use crate::model::retract::retract;
use crate::model::{Model, Params, State};
use crate::solvers::sensors::Recorder;
use crate::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{DMatrix, UnitQuaternion, Vector3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// How each node's coordinates advance over one period (per unit advance of the reference).
#[derive(Clone, Debug)]
pub(super) enum Advance {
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
pub(super) enum Mode {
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
pub(super) struct Phase {
    slot: usize,
    basis: [Vector3<f64>; 3],
}

/// The shooting equations about a reference state: `3 n` unknowns (configuration
/// increment, velocity, acceleration variable) and as many periodicity residuals.
pub(super) struct Shooter<'m> {
    model: &'m Model,
    params: &'m Params,
    reference: State,
    pub(super) n: usize,
    steps: usize,
    topts: TransientOptions,
    advances: Vec<Advance>,
    mode: Mode,
    /// Residual weights (tolerances), `3 n`.
    pub(super) weights: Vec<f64>,
    /// Unknown scales, `3 n`.
    pub(super) scales: Vec<f64>,
}

/// One integrated period: the periodicity residual and the consistent start state.
pub(super) struct Shot {
    pub(super) residual: Vec<f64>,
    pub(super) start: State,
}

impl<'m> Shooter<'m> {
    /// The shooting equations about `state` (the start after the warm-up): the unknown
    /// that takes the reference body's phase slot, and the residual weights and unknown
    /// scales of configuration, velocity and acceleration.
    pub(super) fn new(
        model: &'m Model,
        params: &'m Params,
        state: &State,
        cycle: &Cycle,
        spin: SpinPattern,
        topts: TransientOptions,
        opts: &PeriodicOptions,
    ) -> Self {
        let n = model.n_dof();
        let SpinPattern {
            reference,
            w_ref,
            advances,
            period0,
        } = spin;
        let big_omega = 2.0 * PI / period0;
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
        Self {
            model,
            params,
            reference: state.clone(),
            n,
            steps: opts.steps_per_period,
            topts,
            advances,
            mode,
            weights,
            scales,
        }
    }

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
    pub(super) fn period_advance(&self, z: &[f64]) -> (f64, f64) {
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
    pub(super) fn shoot(
        &self,
        z: &[f64],
        mut rec: Option<&mut Recorder>,
    ) -> Result<Shot, SolveError> {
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
        let residual = self.residual(z, advance, &start, &s);
        Ok(Shot { residual, start })
    }

    /// The periodicity residual `x(t0 + T) - S_Delta x(t0)` of the period from `start` to
    /// `s` at the unknowns `z` and reference advance `advance`.
    fn residual(&self, z: &[f64], advance: f64, start: &State, s: &State) -> Vec<f64> {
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
        r
    }

    pub(super) fn scaled_norm(&self, r: &[f64]) -> f64 {
        r.iter()
            .zip(&self.weights)
            .fold(0.0f64, |m, (x, w)| m.max((x / w).abs()))
    }

    /// Scaled Jacobian `diag(1/w) dr/dz diag(u)` by forward differences.
    pub(super) fn jacobian(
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
    pub(super) fn describe_column(&self, j: usize) -> String {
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

    pub(super) fn worst(&self, r: &[f64]) -> String {
        crate::solvers::diagnose::largest(r, |i| self.weights[i], 3)
            .iter()
            .map(|&(i, _)| format!("{} ({:.3e})", self.describe(i), r[i]))
            .collect::<Vec<_>>()
            .join(", ")
    }
}
