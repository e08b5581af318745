//! The propagation engine: states `s = S u + s_p` over the current unknowns, conditions
//! eliminated as they appear, determinant sign tracked (see the module docs of `tmm`).
//! `state` holds the propagation state and its eliminations, `items` what each item of a
//! chain does to it; here are the three uses: the boundary determinant, its log-modulus,
//! and the recorded solution.

mod items;
mod state;

use super::{C64, Chain, Response, StationState};
use nalgebra::{DMatrix, DVector};
use state::{Prop, one};

/// What a recorded solve computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Solve {
    /// steady response to the loads
    Forced,
    /// null vector of the boundary matrix (loads ignored)
    Mode,
}

/// The boundary determinant at `omega` (sign-exact, see the module docs). `damped`:
/// include dampers and loss factors (complex result).
pub(crate) fn determinant(chain: &Chain, omega: f64, damped: bool) -> C64 {
    let mut p = Prop::new(chain, omega, false, damped, false, None);
    let a = p.run(chain);
    if p.degenerate {
        return C64::new(0.0, 0.0);
    }
    let n = p.n;
    if a.nrows() != n {
        return C64::new(f64::NAN, 0.0);
    }
    let d = if n == 0 {
        one()
    } else {
        a.columns(0, n).into_owned().determinant()
    };
    d * p.sign
}

/// `ln |det|` of the undamped boundary conditions with every divided-out magnitude put
/// back: an entire function's modulus, whose touching (double) zeros show as deep
/// minima even where a pivot vanishes with them (identical geared branches).
pub(crate) fn log_abs_determinant(chain: &Chain, omega: f64) -> f64 {
    let mut p = Prop::new(chain, omega, false, false, false, None);
    let a = p.run(chain);
    if p.degenerate {
        return f64::NEG_INFINITY;
    }
    let n = p.n;
    let d = if n == 0 {
        1.0
    } else {
        a.columns(0, n).into_owned().determinant().norm()
    };
    d.ln() + p.log_scale
}

/// The boundary matrix is singular where the solution needs it regular (a forced response
/// at a natural frequency, a mechanism under static load), or the conditions degenerate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SingularBoundary;

/// Solve and record the states; [`SingularBoundary`] when the boundary matrix is singular
/// (forced) or degenerate.
pub(crate) fn solve(
    chain: &Chain,
    omega: f64,
    what: Solve,
    spacing: Option<f64>,
) -> Result<(Response, Vec<C64>), SingularBoundary> {
    let forced = what == Solve::Forced;
    let mut p = Prop::new(chain, omega, forced, forced, true, spacing);
    let a = p.run(chain);
    let n = p.n;
    if a.nrows() != n || (p.degenerate && forced) {
        return Err(SingularBoundary);
    }
    let u = if forced {
        forced_unknowns(&a, n)?
    } else {
        null_vector(&a, n)?
    };
    let mut stations = states(&mut p, &u);
    if !forced {
        normalise(&mut stations, p.dim);
    }
    Ok((
        Response {
            motion: chain.motion,
            frequency_hz: omega / (2.0 * std::f64::consts::PI),
            stations,
        },
        u.iter().copied().collect(),
    ))
}

/// The unknowns `[u; 1]` of the end conditions `A [u; 1] = 0` with the loads.
fn forced_unknowns(a: &DMatrix<C64>, n: usize) -> Result<DVector<C64>, SingularBoundary> {
    let mut u = DVector::<C64>::zeros(n + 1);
    u[n] = one();
    if n > 0 {
        let ah = a.columns(0, n).into_owned();
        let rhs = -a.column(n).into_owned();
        let lu = ah.lu();
        let x = lu.solve(&rhs).ok_or(SingularBoundary)?;
        if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return Err(SingularBoundary);
        }
        u.rows_mut(0, n).copy_from(&x);
    }
    Ok(u)
}

/// The null vector of the homogeneous end conditions (the right singular vector of the
/// smallest singular value), particular part zero.
fn null_vector(a: &DMatrix<C64>, n: usize) -> Result<DVector<C64>, SingularBoundary> {
    let mut u = DVector::<C64>::zeros(n + 1);
    if n > 0 {
        let ah = a.columns(0, n).into_owned();
        let svd = ah.svd(false, true);
        let vt = svd.v_t.ok_or(SingularBoundary)?;
        let (imin, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |acc, (i, &s)| if s < acc.1 { (i, s) } else { acc },
                );
        for j in 0..n {
            u[j] = vt[(imin, j)].conj();
        }
    }
    Ok(u)
}

/// The recorded stations' states for the final unknowns `u`, back-substituted through the
/// changes of unknowns made after each was recorded.
fn states(p: &mut Prop, u: &DVector<C64>) -> Vec<StationState> {
    let stages = p.stages.take().unwrap_or_default();
    let mut us = vec![DVector::zeros(0); stages.len() + 1];
    us[stages.len()] = u.clone();
    for k in (0..stages.len()).rev() {
        us[k] = &stages[k] * &us[k + 1];
    }
    let dim = p.dim;
    let mut stations = Vec::with_capacity(p.recs.len());
    for r in &p.recs {
        let uk = &us[r.stage];
        let cols = uk.len();
        let s = DMatrix::from_column_slice(dim, cols, r.s.as_slice());
        let v = &s * uk;
        stations.push(StationState {
            branch: r.branch.clone(),
            item: r.item,
            kind: r.kind,
            name: r.name.clone(),
            support: r.support,
            x: r.x,
            re: v.iter().map(|c| c.re).collect(),
            im: v.iter().map(|c| c.im).collect(),
        });
    }
    stations
}

/// Normalises a mode shape: largest displacement component = 1.
fn normalise(stations: &mut [StationState], dim: usize) {
    let (mut best, mut scale) = (0.0, one());
    for s in stations.iter() {
        let c = C64::new(s.re[0], s.im[0]);
        if c.norm() > best {
            best = c.norm();
            scale = c;
        }
    }
    if best > 0.0 {
        for s in stations.iter_mut() {
            for i in 0..dim {
                let c = C64::new(s.re[i], s.im[i]) / scale;
                s.re[i] = c.re;
                s.im[i] = c.im;
            }
        }
    }
}
