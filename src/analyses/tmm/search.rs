//! Free vibration: grid bracketing of the boundary determinant, bisection, and the
//! finite-element Sturm-count check that no root is missed.

use super::check::CheckModel;
use super::propagate;
use super::{Chain, OptionProblem, Response, ResponseOptions, TmmError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Options of [`free_vibration`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FreeVibrationOptions {
    /// lower end of the band (Hz); 0 reports rigid-body modes (from the FE count) as 0 Hz
    pub f_min_hz: f64,
    /// upper end of the band (Hz)
    pub f_max_hz: f64,
    /// smallest number of grid points; with the FE check the grid is made at least 12
    /// points per FE eigenvalue in the band. Without the check, make it at least ~10 per
    /// expected root: two roots inside one grid cell cancel in sign and go unseen.
    pub grid_points: usize,
    /// check the roots against the FE Sturm count (recommended)
    pub fe_check: bool,
    /// mesh refinement factor of the checking FE model (1 = default density)
    pub fe_refinement: f64,
    /// relative tolerance of the bisection
    pub tolerance: f64,
    /// compute mode shapes
    pub mode_shapes: bool,
    /// sample spacing of the mode shapes inside fields (m)
    pub sample_spacing: Option<f64>,
}

impl FreeVibrationOptions {
    /// Defaults for the band `(0, f_max_hz]`.
    pub fn up_to(f_max_hz: f64) -> Self {
        Self {
            f_min_hz: 0.0,
            f_max_hz,
            grid_points: 100,
            fe_check: true,
            fe_refinement: 1.0,
            tolerance: 1e-13,
            mode_shapes: false,
            sample_spacing: None,
        }
    }
}

/// One natural frequency.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TmmMode {
    /// natural frequency (Hz)
    pub frequency_hz: f64,
    /// multiplicity (from the FE count for touching roots; 1 for sign changes)
    pub multiplicity: usize,
    /// mode shape, if requested
    pub shape: Option<Response>,
}

/// Outcome of the FE cross-check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct RootCheck {
    /// free DOFs of the checking FE model
    pub fe_dofs: usize,
    /// rigid-body modes (FE eigenvalues below the bottom of the search)
    pub rigid_modes: usize,
    /// FE eigenvalues in the band
    pub fe_count: usize,
    /// TMM roots in the band (with multiplicity)
    pub tmm_count: usize,
    /// intervals searched again
    pub refined_intervals: usize,
    /// FE mesh refinements needed to resolve close roots
    pub fe_refinements: usize,
    /// every interval between roots holds as many FE eigenvalues as roots
    pub passed: bool,
}

/// Result of [`free_vibration`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FreeVibration {
    /// natural frequencies in the band, ascending (rigid modes first at 0 Hz)
    pub modes: Vec<TmmMode>,
    /// the FE check, if run
    pub check: Option<RootCheck>,
    /// determinant evaluations
    pub evaluations: usize,
}

impl FreeVibration {
    /// The frequencies (Hz), each repeated by its multiplicity, rigid modes excluded.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.modes
            .iter()
            .filter(|m| m.frequency_hz > 0.0)
            .flat_map(|m| std::iter::repeat_n(m.frequency_hz, m.multiplicity))
            .collect()
    }
}

struct Eval<'a> {
    chain: &'a Chain,
    count: usize,
}

impl Eval<'_> {
    fn d(&mut self, f: f64) -> f64 {
        self.count += 1;
        propagate::determinant(self.chain, 2.0 * PI * f, false).re
    }
}

/// Sign-change roots of the determinant on a uniform grid of `n` points in `[a, b]`.
fn grid_roots(ev: &mut Eval<'_>, a: f64, b: f64, n: usize, tol: f64) -> Vec<f64> {
    let n = n.max(2);
    let mut roots = Vec::new();
    let mut f0 = a;
    let mut d0 = ev.d(f0);
    for i in 1..n {
        let f1 = a + (b - a) * i as f64 / (n - 1) as f64;
        let d1 = ev.d(f1);
        if d1 == 0.0 {
            roots.push(f1);
        } else if d0 != 0.0 && d0.is_finite() && d1.is_finite() && d0.signum() != d1.signum() {
            roots.push(bisect(ev, f0, f1, d0, tol));
        }
        f0 = f1;
        d0 = d1;
    }
    roots
}

/// Illinois (modified regula falsi) on the bracket `[a, b]`, with a bisection step
/// whenever two steps did not halve the bracket: the determinant's divided-out scale
/// jumps where a pivot switches, so only its sign is relied on for convergence.
fn bisect(ev: &mut Eval<'_>, mut a: f64, mut b: f64, mut da: f64, tol: f64) -> f64 {
    let mut db = ev.d(b);
    if db == 0.0 {
        return b;
    }
    let mut side = 0i8;
    let mut width = [b - a, b - a];
    for it in 0..200 {
        if (b - a) <= tol * b.abs() {
            break;
        }
        let mut c = (a * db - b * da) / (db - da);
        let stalled = it >= 2 && (b - a) > 0.5 * width[0];
        if stalled || !(c > a && c < b) || !c.is_finite() {
            c = 0.5 * (a + b);
        }
        let dc = ev.d(c);
        if dc == 0.0 {
            return c;
        }
        width = [width[1], b - a];
        if dc.signum() == db.signum() {
            b = c;
            db = dc;
            if side == -1 {
                da *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            da = dc;
            if side == 1 {
                db *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

/// Touching (even-multiplicity) roots in `[a, b]`: local minima of `ln |det|` (every
/// divided-out scale restored) on a fine grid, refined by golden section, that drop at
/// least 20 (a factor 5e8) below the grid's median: a smooth minimum of a determinant
/// without a zero does not, a double zero refined to 1e-15 relative drops by ~50.
fn touching_roots(ev: &mut Eval<'_>, a: f64, b: f64, n: usize) -> Vec<f64> {
    let ind = |ev: &mut Eval<'_>, f: f64| -> f64 {
        ev.count += 1;
        propagate::log_abs_determinant(ev.chain, 2.0 * PI * f)
    };
    let fs: Vec<f64> = (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect();
    let vs: Vec<f64> = fs.iter().map(|&f| ind(ev, f)).collect();
    let mut sorted: Vec<f64> = vs.iter().copied().filter(|v| v.is_finite()).collect();
    sorted.sort_by(f64::total_cmp);
    let median = sorted.get(sorted.len() / 2).copied().unwrap_or(0.0);
    let mut out = Vec::new();
    for i in 1..n - 1 {
        if vs[i] <= vs[i - 1] && vs[i] <= vs[i + 1] {
            let (mut x0, mut x3) = (fs[i - 1], fs[i + 1]);
            let g = 0.5 * (5f64.sqrt() - 1.0);
            let mut x1 = x3 - g * (x3 - x0);
            let mut x2 = x0 + g * (x3 - x0);
            let (mut v1, mut v2) = (ind(ev, x1), ind(ev, x2));
            for _ in 0..90 {
                if v1 < v2 {
                    x3 = x2;
                    x2 = x1;
                    v2 = v1;
                    x1 = x3 - g * (x3 - x0);
                    v1 = ind(ev, x1);
                } else {
                    x0 = x1;
                    x1 = x2;
                    v1 = v2;
                    x2 = x0 + g * (x3 - x0);
                    v2 = ind(ev, x2);
                }
                if x3 - x0 <= 1e-15 * x3 {
                    break;
                }
            }
            let x = 0.5 * (x1 + x2);
            if ind(ev, x) <= median - 20.0 {
                out.push(x);
            }
        }
    }
    out
}

impl FreeVibrationOptions {
    /// Checks the band, the tolerance, the grid and the FE refinement.
    fn validate(&self) -> Result<(), TmmError> {
        let (fmin, fmax) = (self.f_min_hz, self.f_max_hz);
        if !(fmax.is_finite() && fmax > 0.0 && fmin.is_finite() && fmin >= 0.0 && fmin < fmax) {
            return Err(TmmError::InvalidOptions(OptionProblem::Band {
                f_min_hz: fmin,
                f_max_hz: fmax,
            }));
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) || self.grid_points < 2 {
            return Err(TmmError::InvalidOptions(OptionProblem::Grid {
                tolerance: self.tolerance,
                grid_points: self.grid_points,
            }));
        }
        if !(self.fe_refinement.is_finite() && self.fe_refinement > 0.0) {
            return Err(TmmError::InvalidOptions(OptionProblem::FeRefinement {
                fe_refinement: self.fe_refinement,
            }));
        }
        Ok(())
    }
}

/// Natural frequencies of the undamped chain in `(f_min, f_max]` (see the module docs).
pub fn free_vibration(
    chain: &Chain,
    opts: &FreeVibrationOptions,
) -> Result<FreeVibration, TmmError> {
    chain.validate()?;
    opts.validate()?;
    let (fmin, fmax) = (opts.f_min_hz, opts.f_max_hz);
    // a rigid-body mode sits at exactly 0 Hz, where the determinant vanishes: start above
    let f_lo = if fmin > 0.0 { fmin } else { 1e-4 * fmax };
    let mut ev = Eval { chain, count: 0 };
    let (mut roots, check, rigid) = if opts.fe_check {
        let (roots, check, rigid) = checked_roots(&mut ev, opts, f_lo)?;
        (roots, Some(check), rigid)
    } else {
        let roots = grid_roots(&mut ev, f_lo, fmax, opts.grid_points, opts.tolerance)
            .into_iter()
            .map(|f| (f, 1))
            .collect();
        (roots, None, 0)
    };
    roots.sort_by(|a: &(f64, usize), b| a.0.total_cmp(&b.0));
    let mut modes = Vec::new();
    if fmin == 0.0 && rigid > 0 {
        modes.push(TmmMode {
            frequency_hz: 0.0,
            multiplicity: rigid,
            shape: None,
        });
    }
    for (f, mult) in roots {
        let shape = if opts.mode_shapes {
            Some(super::mode_shape(
                chain,
                f,
                &ResponseOptions {
                    sample_spacing: opts.sample_spacing,
                },
            )?)
        } else {
            None
        };
        modes.push(TmmMode {
            frequency_hz: f,
            multiplicity: mult,
            shape,
        });
    }
    Ok(FreeVibration {
        modes,
        check,
        evaluations: ev.count,
    })
}

/// The top of a band `(0, f]` that holds the first `n` natural frequencies of `chain`
/// (rigid-body modes excluded), from the Sturm count of the checking FE model meshed for
/// `f_max_hz`; `None` when the FE model has fewer than `n` eigenvalues below `f_max_hz`.
///
/// The FE eigenvalues are Rayleigh-Ritz upper bounds of the chain's, so below the FE
/// model's `n`-th eigenvalue the chain has at least `n` roots; the band returned is that
/// eigenvalue (found by bisection on the count, to 0.1 %) plus 5 %, so that a search of it
/// (and its FE cross-check) covers the modes asked for and few more, however many the
/// chain has below `f_max_hz` (a long thin line has hundreds below 100 Hz).
pub fn band_for_modes(chain: &Chain, n: usize, f_max_hz: f64) -> Result<Option<f64>, TmmError> {
    chain.validate()?;
    if !(f_max_hz.is_finite() && f_max_hz > 0.0) {
        return Err(TmmError::InvalidOptions(OptionProblem::Band {
            f_min_hz: 0.0,
            f_max_hz,
        }));
    }
    let model = CheckModel::new(chain, f_max_hz * 1.05, 1.0)?;
    // elastic eigenvalues below g, rigid-body modes counted below 1e-4 g as in
    // `free_vibration` of the band (0, g]
    let elastic_below = |g: f64| -> Result<usize, TmmError> {
        Ok(model
            .count_below(g)?
            .saturating_sub(model.count_below(1e-4 * g)?))
    };
    if elastic_below(f_max_hz)? < n {
        return Ok(None);
    }
    // geometric bisection for the smallest g holding n eigenvalues
    let (mut lo, mut hi) = (1e-6 * f_max_hz, f_max_hz);
    while hi / lo > 1.001 {
        let mid = (lo * hi).sqrt();
        if elastic_below(mid)? >= n {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some((hi * 1.05).min(f_max_hz)))
}

/// The FE counts against the roots: below each interval end (`f_lo`, the midpoints
/// between roots, `f_max`), and the first interval holding more FE eigenvalues than roots.
struct Comparison {
    /// the first interval short of roots: (low, high, FE eigenvalues, roots)
    missing: Option<(f64, f64, usize, usize)>,
    /// an interval (not the top one) holds fewer FE eigenvalues than roots
    fe_short: bool,
    /// FE eigenvalues in the band
    fe_total: usize,
    /// roots in the band, with multiplicity
    tmm_total: usize,
}

impl Comparison {
    fn of(
        model: &CheckModel,
        roots: &mut [(f64, usize)],
        f_lo: f64,
        fmax: f64,
    ) -> Result<Self, TmmError> {
        roots.sort_by(|a, b| a.0.total_cmp(&b.0));
        // interval ends: f_lo, midpoints between roots, f_max
        let mut ends = vec![f_lo];
        for w in roots.windows(2) {
            ends.push(0.5 * (w[0].0 + w[1].0));
        }
        ends.push(fmax);
        let counts: Vec<usize> = ends
            .iter()
            .map(|&f| model.count_below(f))
            .collect::<Result<_, _>>()?;
        let nint = ends.len() - 1;
        let mut missing = None;
        let mut fe_short = false;
        for j in 0..nint {
            let fe_n = counts[j + 1].saturating_sub(counts[j]);
            let tmm_n = if roots.is_empty() { 0 } else { roots[j].1 };
            if fe_n > tmm_n {
                missing = Some((ends[j], ends[j + 1], fe_n, tmm_n));
                break;
            }
            // an FE eigenvalue may sit just above the top of the band
            if fe_n < tmm_n && j + 1 < nint {
                fe_short = true;
            }
        }
        Ok(Self {
            missing,
            fe_short,
            fe_total: counts[nint].saturating_sub(counts[0]),
            tmm_total: roots.iter().map(|r| r.1).sum(),
        })
    }
}

/// The roots of the band checked against the FE Sturm count (see the module docs): the
/// roots with their multiplicities, the check, and the number of rigid-body modes.
fn checked_roots(
    ev: &mut Eval<'_>,
    opts: &FreeVibrationOptions,
    f_lo: f64,
) -> Result<(Vec<(f64, usize)>, RootCheck, usize), TmmError> {
    let (chain, fmax) = (ev.chain, opts.f_max_hz);
    let mut model = CheckModel::new(chain, fmax * 1.05, opts.fe_refinement)?;
    let rigid = model.count_below(f_lo)?;
    let n_band = model.count_below(fmax)?.saturating_sub(rigid);
    let grid = opts.grid_points.max(12 * (n_band + 1));
    // (frequency, multiplicity)
    let mut roots: Vec<(f64, usize)> = grid_roots(ev, f_lo, fmax, grid, opts.tolerance)
        .into_iter()
        .map(|f| (f, 1))
        .collect();
    let mut refinements = 0;
    let mut refined = 0;
    let mut refine = opts.fe_refinement;
    let mut searched: Vec<(f64, f64)> = Vec::new();
    loop {
        let cmp = Comparison::of(&model, &mut roots, f_lo, fmax)?;
        let check = |passed: bool| RootCheck {
            fe_dofs: model.n,
            rigid_modes: rigid,
            fe_count: cmp.fe_total,
            tmm_count: cmp.tmm_total,
            refined_intervals: refined,
            fe_refinements: refinements,
            passed,
        };
        if cmp.missing.is_none() && !cmp.fe_short {
            return Ok((roots, check(true), rigid));
        }
        if refinements < 2 {
            // close roots: make the FE model accurate enough to separate them first
            refinements += 1;
            refine *= 3.0;
            model = CheckModel::new(chain, fmax * 1.05, refine)?;
            continue;
        }
        let Some((a, b, fe_n, tmm_n)) = cmp.missing else {
            // the FE model cannot separate two roots: report, do not fail
            return Ok((roots, check(false), rigid));
        };
        if searched.iter().any(|&(x, y)| x == a && y == b) {
            // searched before: an excess on an interval whose only root is a touching
            // one is that root's multiplicity (touching roots come in even numbers)
            let inside: Vec<usize> = (0..roots.len())
                .filter(|&k| roots[k].0 > a && roots[k].0 <= b)
                .collect();
            if inside.len() == 1 && roots[inside[0]].1 >= 2 && (fe_n - tmm_n) % 2 == 0 {
                roots[inside[0]].1 += fe_n - tmm_n;
                continue;
            }
            return Err(TmmError::MissedRoots {
                low_hz: a,
                high_hz: b,
                fe_count: fe_n,
                found: tmm_n,
            });
        }
        searched.push((a, b));
        refined += 1;
        let new = search_again(ev, &roots, (a, b), grid, opts.tolerance);
        roots.extend(new);
    }
}

/// Roots in `[a, b]` not yet among `roots`: sign changes on a fine grid, or, if there are
/// none, touching roots (multiplicity at least two; the count check raises it).
fn search_again(
    ev: &mut Eval<'_>,
    roots: &[(f64, usize)],
    (a, b): (f64, f64),
    grid: usize,
    tol: f64,
) -> Vec<(f64, usize)> {
    let n_fine = (grid * 20).clamp(200, 20_000);
    let mut new: Vec<(f64, usize)> = grid_roots(ev, a, b, n_fine, tol)
        .into_iter()
        .map(|f| (f, 1))
        .collect();
    let known: Vec<f64> = roots.iter().map(|r| r.0).collect();
    new.retain(|r| known.iter().all(|k| (k - r.0).abs() > 1e-9 * r.0));
    if new.is_empty() {
        for f in touching_roots(ev, a, b, 400) {
            if known.iter().all(|k| (k - f).abs() > 1e-9 * f) {
                // even multiplicity, at least two; the count check raises it
                new.push((f, 2));
            }
        }
    }
    new
}
