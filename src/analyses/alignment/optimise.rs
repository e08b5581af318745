//! Optimisation of the bearing offsets towards target reactions with every reaction
//! above a minimum ([`optimise_offsets`]).

use super::error::{AlignmentError, OptimisationProblem};
use super::line::{Condition, ShaftLine};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Reaction targets for [`optimise_offsets`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ReactionTargets {
    /// every bearing carries the same share of the total load
    EqualSharing,
    /// per bearing target (N), `None` for no target
    Explicit(Vec<Option<f64>>),
}

/// Options of [`optimise_offsets`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OptimiseOptions {
    /// bearings whose vertical offsets may change (indices); the others stay
    pub adjustable: Vec<usize>,
    /// targets
    pub targets: ReactionTargets,
    /// every reaction must be at least this (N); positive reactions
    pub min_reaction: f64,
    /// Tikhonov weight on the offsets (N^2/m^2, relative to the reaction errors):
    /// selects the smallest adjustment when the targets leave freedom (a straight-line
    /// shift of all offsets changes no reaction)
    pub regularisation: f64,
}

/// Result of [`optimise_offsets`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OptimisedOffsets {
    /// vertical offsets of every bearing (m), cold condition
    pub offsets: Vec<f64>,
    /// the reactions there (N)
    pub reactions: Vec<f64>,
    /// the target per bearing (N), where set
    pub targets: Vec<Option<f64>>,
    /// bearings at the minimum-reaction bound
    pub active: Vec<usize>,
}

/// Choose the vertical cold offsets of the adjustable bearings so that the reactions
/// approach the targets in least squares, with every reaction at least `min_reaction`:
/// the reactions are affine in the offsets, `R = R0 + A d` (influence coefficients), so
/// this is a small strictly convex quadratic programme, solved by a primal-dual
/// active-set method on the reaction bounds; the result satisfies the KKT conditions
/// (checked). The line is re-solved at the optimum.
pub fn optimise_offsets(
    line: &ShaftLine,
    opts: &OptimiseOptions,
) -> Result<OptimisedOffsets, AlignmentError> {
    let n = line.bearings.len();
    let bad = AlignmentError::Optimisation;
    opts.validate(n).map_err(bad)?;
    let base = line.solve(Condition::Cold)?;
    let r0: Vec<f64> = base.vertical.reactions.iter().map(|r| r.reaction).collect();
    let total: f64 = r0.iter().sum();
    let targets: Vec<Option<f64>> = match &opts.targets {
        ReactionTargets::EqualSharing => vec![Some(total / n as f64); n],
        ReactionTargets::Explicit(t) => {
            if t.len() != n {
                return Err(bad(OptimisationProblem::TargetCount {
                    targets: t.len(),
                    bearings: n,
                }));
            }
            t.clone()
        }
    };
    let qp = Programme::new(&base.influence, &r0, &targets, opts);
    let (x, active) = qp.solve(total).map_err(bad)?;
    let mut line2 = line.clone();
    for (j, &b) in opts.adjustable.iter().enumerate() {
        line2.bearings[b].cold_offset[0] += x[j];
    }
    let sol = line2.solve(Condition::Cold)?;
    let reactions: Vec<f64> = sol.vertical.reactions.iter().map(|r| r.reaction).collect();
    if let Some(i) = (0..n).find(|&i| reactions[i] < opts.min_reaction - 1e-6 * (1.0 + total.abs()))
    {
        return Err(bad(OptimisationProblem::Infeasible {
            name: line.bearings[i].name.clone(),
            reaction: reactions[i],
        }));
    }
    let mut act = active.clone();
    act.sort_unstable();
    Ok(OptimisedOffsets {
        offsets: line2.bearings.iter().map(|b| b.cold_offset[0]).collect(),
        reactions,
        targets,
        active: act,
    })
}

impl OptimiseOptions {
    /// Checks the adjustable bearings (of `n`) and the weights.
    fn validate(&self, n: usize) -> Result<(), OptimisationProblem> {
        if self.adjustable.is_empty() || self.adjustable.iter().any(|&j| j >= n) {
            return Err(OptimisationProblem::Adjustable {
                adjustable: self.adjustable.clone(),
                bearings: n,
            });
        }
        if !(self.regularisation.is_finite()
            && self.regularisation > 0.0
            && self.min_reaction.is_finite())
        {
            return Err(OptimisationProblem::Weights {
                regularisation: self.regularisation,
                min_reaction: self.min_reaction,
            });
        }
        Ok(())
    }
}

/// The quadratic programme of the offsets `x` of the adjustable bearings: minimise
/// `x^T H x / 2 + g^T x` subject to `C x >= d` (every reaction above the minimum).
struct Programme {
    /// number of bearings
    n: usize,
    /// number of adjustable bearings
    m: usize,
    /// the influence matrix's magnitude (offsets in reaction units)
    scale: f64,
    h: DMatrix<f64>,
    g: DVector<f64>,
    cmat: DMatrix<f64>,
    d: DVector<f64>,
}

impl Programme {
    fn new(
        a_full: &[Vec<f64>],
        r0: &[f64],
        targets: &[Option<f64>],
        opts: &OptimiseOptions,
    ) -> Self {
        let n = r0.len();
        let m = opts.adjustable.len();
        let a = DMatrix::from_fn(n, m, |i, j| a_full[i][opts.adjustable[j]]);
        // scale offsets to reaction units: the influence matrix's magnitude
        let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
        let w = DVector::from_fn(n, |i, _| if targets[i].is_some() { 1.0 } else { 0.0 });
        let e0 = DVector::from_fn(n, |i, _| r0[i] - targets[i].unwrap_or(0.0));
        let aw = DMatrix::from_fn(n, m, |i, j| w[i] * a[(i, j)]);
        let h =
            a.transpose() * &aw + DMatrix::identity(m, m) * (opts.regularisation * scale * scale);
        let g = aw.transpose() * &e0;
        // constraints: A d >= r_min - R0
        let cmat = a.clone();
        let d = DVector::from_fn(n, |i, _| opts.min_reaction - r0[i]);
        Self {
            n,
            m,
            scale,
            h,
            g,
            cmat,
            d,
        }
    }

    /// The KKT system with the constraints `act` held as equalities: `(x, multipliers)`.
    fn solve_kkt(&self, act: &[usize]) -> Option<(DVector<f64>, DVector<f64>)> {
        let (m, k) = (self.m, act.len());
        let mut kkt = DMatrix::zeros(m + k, m + k);
        kkt.view_mut((0, 0), (m, m)).copy_from(&self.h);
        let mut rhs = DVector::zeros(m + k);
        rhs.rows_mut(0, m).copy_from(&(-&self.g));
        for (r, &i) in act.iter().enumerate() {
            for j in 0..m {
                kkt[(m + r, j)] = self.cmat[(i, j)];
                kkt[(j, m + r)] = -self.cmat[(i, j)];
            }
            rhs[m + r] = self.d[i];
        }
        let x = kkt.lu().solve(&rhs)?;
        Some((x.rows(0, m).into_owned(), x.rows(m, k).into_owned()))
    }

    /// The primal-dual active-set iteration: the optimum and its active constraints.
    /// `total` (the total reaction) scales the feasibility tolerance.
    fn solve(&self, total: f64) -> Result<(DVector<f64>, Vec<usize>), OptimisationProblem> {
        let n = self.n;
        let mut active: Vec<usize> = Vec::new();
        let iterations = 4 * n + 20;
        for _ in 0..iterations {
            let (x, lam) = self
                .solve_kkt(&active)
                .ok_or(OptimisationProblem::SingularKkt)?;
            // drop the constraint with the most negative multiplier
            if let Some((pos, _)) = lam
                .iter()
                .enumerate()
                .filter(|(_, l)| **l < -1e-9 * self.scale)
                .min_by(|a, b| a.1.total_cmp(b.1))
            {
                active.remove(pos);
                continue;
            }
            // add the most violated constraint
            let slack = &self.cmat * &x - &self.d;
            let tol = 1e-9 * (1.0 + total.abs());
            match (0..n)
                .filter(|i| !active.contains(i) && slack[*i] < -tol)
                .min_by(|&a, &b| slack[a].total_cmp(&slack[b]))
            {
                Some(i) => active.push(i),
                None => return Ok((x, active)),
            }
        }
        Err(OptimisationProblem::NotSettled { iterations })
    }
}
