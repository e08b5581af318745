//! Gear couplings with Mancuso's moments: the misalignment iteration of
//! [`ShaftLine::solve`] (see there), by Newton's method with a finite-difference Jacobian
//! and backtracking on the misalignments of those couplings.

use super::error::AlignmentError;
use super::line::{CouplingKind, Plane, ShaftLine};
use super::solution::PlaneSolution;
use crate::elements::coupling::{MancusoParams, mancuso_moments};
use nalgebra::{DMatrix, DVector};

/// Misalignment at which the friction moments switch on (rad): they act along
/// `a / sqrt(psi^2 + PSI_S^2)`.
const PSI_S: f64 = 1e-7;

/// Largest number of Newton iterations.
const MAX_ITERATIONS: usize = 100;

/// A line's gear couplings with Mancuso's moments, at one condition.
pub(super) struct MancusoProblem<'a> {
    line: &'a ShaftLine,
    /// vertical offsets of the bearings
    ov: &'a [f64],
    /// horizontal offsets of the bearings
    oh: &'a [f64],
    /// the lumped bending springs of every coupling
    base: &'a [f64],
    /// the bending springs with the Mancuso couplings as pure releases
    k_rel: Vec<f64>,
    /// the Mancuso couplings: (coupling index, parameters, torque, lumped spring)
    couplings: Vec<(usize, MancusoParams, f64, f64)>,
}

impl<'a> MancusoProblem<'a> {
    pub(super) fn of(line: &'a ShaftLine, ov: &'a [f64], oh: &'a [f64], base: &'a [f64]) -> Self {
        let couplings: Vec<(usize, MancusoParams, f64, f64)> = line
            .couplings
            .iter()
            .enumerate()
            .filter_map(|(i, c)| match &c.kind {
                CouplingKind::Gear {
                    bending_stiffness,
                    mancuso: Some((p, t)),
                } => Some((i, *p, *t, *bending_stiffness)),
                _ => None,
            })
            .collect();
        // the Mancuso couplings become pure releases carrying the computed moments
        let mut k_rel = base.to_vec();
        for m in &couplings {
            k_rel[m.0] = 0.0;
        }
        Self {
            line,
            ov,
            oh,
            base,
            k_rel,
            couplings,
        }
    }

    /// Whether the line has no coupling with Mancuso's moments.
    pub(super) fn is_empty(&self) -> bool {
        self.couplings.is_empty()
    }

    /// Position of coupling `i`'s slope jump among the gear couplings' states.
    fn gear_pos(&self, i: usize) -> usize {
        self.line.couplings[..i]
            .iter()
            .filter(|c| matches!(c.kind, CouplingKind::Gear { .. }))
            .count()
    }

    /// The internal couples (vertical, horizontal) of every coupling at misalignments `a`.
    fn moments(&self, a: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let nc = self.line.couplings.len();
        let (mut cv, mut ch) = (vec![0.0; nc], vec![0.0; nc]);
        for (n, &(i, p, t, kb)) in self.couplings.iter().enumerate() {
            let (av, ah) = (a[2 * n], a[2 * n + 1]);
            let psi = av.hypot(ah);
            let (my, mz) = mancuso_moments(
                t.abs(),
                psi,
                p.mu,
                p.pitch_radius,
                p.contact_angle,
                p.crown_radius,
            );
            let mz = mz * t.signum();
            let reg = (psi * psi + PSI_S * PSI_S).sqrt();
            // the hinge carries M - C = 0: the coupling's moment is the couple
            cv[i] = kb * av + (my * av - mz * ah) / reg;
            ch[i] = kb * ah + (my * ah + mz * av) / reg;
        }
        (cv, ch)
    }

    /// Both planes with the moments of misalignments `a`, and the residual
    /// `a_computed - a`.
    fn solve_at(
        &self,
        a: &[f64],
    ) -> Result<(PlaneSolution, PlaneSolution, Vec<f64>), AlignmentError> {
        let (cv, ch) = self.moments(a);
        let (v, _) = self
            .line
            .plane_solution(Plane::Vertical, self.ov, &self.k_rel, &cv)?;
        let (h, _) = self
            .line
            .plane_solution(Plane::Horizontal, self.oh, &self.k_rel, &ch)?;
        let mut r = vec![0.0; a.len()];
        for (n, &(i, ..)) in self.couplings.iter().enumerate() {
            let g = self.gear_pos(i);
            r[2 * n] = v.couplings[g].slope_jump - a[2 * n];
            r[2 * n + 1] = h.couplings[g].slope_jump - a[2 * n + 1];
        }
        Ok((v, h, r))
    }

    /// The start: the misalignments with the lumped springs alone.
    fn start(&self) -> Result<Vec<f64>, AlignmentError> {
        let zero = vec![0.0; self.line.couplings.len()];
        let (v0, _) = self
            .line
            .plane_solution(Plane::Vertical, self.ov, self.base, &zero)?;
        let (h0, _) = self
            .line
            .plane_solution(Plane::Horizontal, self.oh, self.base, &zero)?;
        let mut a = vec![0.0; 2 * self.couplings.len()];
        for (n, &(i, ..)) in self.couplings.iter().enumerate() {
            let g = self.gear_pos(i);
            a[2 * n] = v0.couplings[g].slope_jump;
            a[2 * n + 1] = h0.couplings[g].slope_jump;
        }
        Ok(a)
    }

    /// The finite-difference Jacobian of the residual `r` at `a`.
    fn jacobian(&self, a: &[f64], r: &[f64]) -> Result<DMatrix<f64>, AlignmentError> {
        let nu = a.len();
        let mut jac = DMatrix::zeros(nu, nu);
        for j in 0..nu {
            let step = 1e-7 * a[j].abs().max(1e-6);
            let mut ap = a.to_vec();
            ap[j] += step;
            let (_, _, rp) = self.solve_at(&ap)?;
            for i in 0..nu {
                jac[(i, j)] = (rp[i] - r[i]) / step;
            }
        }
        Ok(jac)
    }

    /// Newton's method on the misalignments: the solution `a`, both planes there, and the
    /// iterations used.
    pub(super) fn solve(
        &self,
    ) -> Result<(Vec<f64>, PlaneSolution, PlaneSolution, usize), AlignmentError> {
        let norm = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>().sqrt();
        let mut a = self.start()?;
        let nu = a.len();
        let (mut v, mut h, mut r) = self.solve_at(&a)?;
        let mut iterations = 0;
        loop {
            let scale = norm(&a).max(PSI_S);
            if norm(&r) <= 1e-12 * scale {
                break;
            }
            iterations += 1;
            if iterations > MAX_ITERATIONS {
                return Err(AlignmentError::NoConvergence(iterations));
            }
            let jac = self.jacobian(&a, &r)?;
            let rhs = DVector::from_iterator(nu, r.iter().map(|x| -x));
            let delta = jac
                .lu()
                .solve(&rhs)
                .ok_or(AlignmentError::NoConvergence(iterations))?;
            // backtracking: halve the step until the residual drops
            let mut t = 1.0;
            loop {
                let trial: Vec<f64> = a.iter().zip(delta.iter()).map(|(x, d)| x + t * d).collect();
                let (tv, th, tr) = self.solve_at(&trial)?;
                if norm(&tr) < norm(&r) || t < 1e-6 {
                    a = trial;
                    v = tv;
                    h = th;
                    r = tr;
                    break;
                }
                t *= 0.5;
            }
        }
        Ok((a, v, h, iterations))
    }

    /// The bending springs with the secant stiffness of the Mancuso couplings at
    /// misalignments `a` (for the influence coefficients at the solution).
    pub(super) fn secant_stiffness(&self, a: &[f64]) -> Vec<f64> {
        let mut k_sec = self.base.to_vec();
        for (n, &(i, p, t, kb)) in self.couplings.iter().enumerate() {
            let psi = a[2 * n].hypot(a[2 * n + 1]);
            let (my, _) = mancuso_moments(
                t.abs(),
                psi,
                p.mu,
                p.pitch_radius,
                p.contact_angle,
                p.crown_radius,
            );
            k_sec[i] = kb + my / (psi * psi + PSI_S * PSI_S).sqrt();
        }
        k_sec
    }
}
