//! Newton's method on the shooting equations: the Jacobian factorised with a check for
//! unknowns the period does not determine, chord iterations while they contract, and step
//! halving.

use super::shooting::{Shooter, Shot};
use super::{PeriodicOptions, not_found};
use crate::error::SolveError;
use nalgebra::{DVector, Dyn, LU};

/// The unknowns of the converged shooting equations and the counters so far.
pub(super) struct Converged {
    pub(super) z: Vec<f64>,
    pub(super) history: Vec<f64>,
    pub(super) shots: usize,
    pub(super) jacobians: usize,
    pub(super) iterations: usize,
}

/// Newton on the shooting equations from the reference state (`z = 0`): converged when
/// both the periodicity residual and the Newton correction are within tolerance (a slow
/// mode, such as the speed settling against its load over many periods, makes the
/// correction much larger than the residual).
pub(super) fn newton(
    shooter: &Shooter<'_>,
    opts: &PeriodicOptions,
) -> Result<Converged, SolveError> {
    let m = 3 * shooter.n;
    let mut z = vec![0.0; m];
    let mut shot = shooter.shoot(&z, None)?;
    let mut norm = shooter.scaled_norm(&shot.residual);
    let mut history = vec![norm];
    let (mut shots, mut jacobians, mut iterations) = (1usize, 0usize, 0usize);
    let mut jac: Option<LU<f64, Dyn, Dyn>> = None;
    loop {
        let mut fresh = false;
        if jac.is_none() {
            jac = Some(factor(shooter, &z, &shot.residual, opts)?);
            shots += m;
            jacobians += 1;
            fresh = true;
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
            return Err(not_converged(
                shooter, opts, norm, correction, &history, &shot,
            ));
        }
        iterations += 1;
        match line_search(shooter, &z, &dzs, norm, &mut shots)? {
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
    Ok(Converged {
        z,
        history,
        shots,
        jacobians,
        iterations,
    })
}

/// The shooting Jacobian at `z` (residual `r0`), factorised; an error naming the unknown
/// of a vanishing pivot.
fn factor(
    shooter: &Shooter<'_>,
    z: &[f64],
    r0: &[f64],
    opts: &PeriodicOptions,
) -> Result<LU<f64, Dyn, Dyn>, SolveError> {
    let m = z.len();
    let j = shooter.jacobian(z, r0, opts.fd_step, opts.parallel)?;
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
    Ok(lu)
}

/// Step halving: the first fraction of the Newton step `dzs` (scaled) that reduces the
/// scaled residual below `norm` (or keeps it within tolerance while the correction
/// converges), with its shot and residual; `None` if none of eight does.
fn line_search(
    shooter: &Shooter<'_>,
    z: &[f64],
    dzs: &DVector<f64>,
    norm: f64,
    shots: &mut usize,
) -> Result<Option<(Vec<f64>, Shot, f64)>, SolveError> {
    let m = z.len();
    let mut lam = 1.0;
    for _ in 0..8 {
        let zt: Vec<f64> = (0..m)
            .map(|j| z[j] + lam * dzs[j] * shooter.scales[j])
            .collect();
        let (period, _) = shooter.period_advance(&zt);
        if period.is_finite() && period > 0.0 {
            *shots += 1;
            match shooter.shoot(&zt, None) {
                Ok(s) => {
                    let nt = shooter.scaled_norm(&s.residual);
                    if nt < norm || nt <= 1.0 {
                        return Ok(Some((zt, s, nt)));
                    }
                }
                // a step too long for the integrator: shorten it, unless it is short
                Err(e) if lam <= 1.0 / 64.0 => return Err(e),
                Err(_) => {}
            }
        }
        lam *= 0.5;
    }
    Ok(None)
}

/// The error of a Newton iteration out of iterations.
fn not_converged(
    shooter: &Shooter<'_>,
    opts: &PeriodicOptions,
    norm: f64,
    correction: f64,
    history: &[f64],
    shot: &Shot,
) -> SolveError {
    not_found(format!(
        "periodic steady state: Newton on the shooting equations did not converge in {} iterations (scaled residual {:.3e}, correction {:.3e}, history {:?}); largest mismatch after one period: {}",
        opts.max_iterations,
        norm,
        correction,
        history
            .iter()
            .map(|x| format!("{x:.2e}"))
            .collect::<Vec<_>>(),
        shooter.worst(&shot.residual)
    ))
}
