//! The solution of a shaft line: reactions, deflection, slope, moment and shear lines,
//! gear-coupling states, the reaction influence coefficients, and [`ShaftLine::solve`].

use super::error::AlignmentError;
use super::line::Condition;
use super::line::{CouplingKind, Plane, ShaftLine, gear_k};
use super::mancuso::MancusoProblem;
use crate::analyses::tmm;
use crate::analyses::tmm::{Response, ResponseOptions, StationKind};
use serde::{Deserialize, Serialize};

/// A point of the deflection, slope, moment and shear lines.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinePoint {
    /// station (m)
    pub x: f64,
    /// deflection (m)
    pub deflection: f64,
    /// slope `dw/dx` (rad)
    pub slope: f64,
    /// bending moment `EI w''` (N m)
    pub moment: f64,
    /// shear `dM/dx` (N)
    pub shear: f64,
}

/// A bearing reaction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reaction {
    /// bearing name
    pub name: String,
    /// station (m)
    pub x: f64,
    /// offset used (m)
    pub offset: f64,
    /// reaction on the shaft (N, + up / + y)
    pub reaction: f64,
}

/// A coupling's state in one plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CouplingState {
    /// coupling name
    pub name: String,
    /// slope jump across it (rad)
    pub slope_jump: f64,
    /// moment it transmits (N m)
    pub moment: f64,
}

/// The solution of one plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlaneSolution {
    /// the plane
    pub plane: Plane,
    /// reactions in bearing order
    pub reactions: Vec<Reaction>,
    /// the lines along the shaft
    pub line: Vec<LinePoint>,
    /// gear couplings
    pub couplings: Vec<CouplingState>,
}

/// Both planes at one condition, with the influence coefficients.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlignmentReport {
    /// cold or hot
    pub condition: Condition,
    /// vertical plane
    pub vertical: PlaneSolution,
    /// horizontal plane
    pub horizontal: PlaneSolution,
    /// reaction influence coefficients `dR_i / d offset_j` (N/m), the same in both
    /// planes (bearing order)
    pub influence: Vec<Vec<f64>>,
    /// Mancuso iterations used (0 without Mancuso moments)
    pub iterations: usize,
}

impl ShaftLine {
    /// The solution of one plane with the given offsets, gear-coupling bending stiffnesses
    /// and internal couples, under gravity, and the TMM response it comes from.
    pub(super) fn plane_solution(
        &self,
        plane: Plane,
        offsets: &[f64],
        k_gear: &[f64],
        couples: &[f64],
    ) -> Result<(PlaneSolution, Response), AlignmentError> {
        let chain = self.chain(plane, offsets, k_gear, couples, true)?;
        let r = tmm::forced_response(
            &chain,
            0.0,
            &ResponseOptions {
                sample_spacing: self.sample_spacing,
            },
        )?;
        let dir = self.dir();
        let supports = r.reactions();
        let mut it = supports.iter();
        let mut reactions = Vec::with_capacity(self.bearings.len());
        let mut order: Vec<usize> = (0..self.bearings.len()).collect();
        order.sort_by(|&a, &b| {
            self.s_of(self.bearings[a].x)
                .total_cmp(&self.s_of(self.bearings[b].x))
        });
        let mut by_index = vec![0.0; self.bearings.len()];
        for &i in &order {
            let b = &self.bearings[i];
            by_index[i] = match b.stiffness {
                None => it.next().map_or(0.0, |(_, v)| v.re),
                Some(k) => {
                    let w = r
                        .at(&format!("bearing:{}", b.name))
                        .map_or(0.0, |s| s[0].re);
                    k * (offsets[i] - w)
                }
            };
        }
        for (i, b) in self.bearings.iter().enumerate() {
            reactions.push(Reaction {
                name: b.name.clone(),
                x: b.x,
                offset: offsets[i],
                reaction: by_index[i],
            });
        }
        let line = r
            .stations
            .iter()
            .filter(|s| s.kind != StationKind::Named)
            .map(|s| LinePoint {
                x: self.x_start + dir * s.x,
                deflection: s.re[0],
                slope: dir * s.re[1],
                moment: s.re[2],
                shear: dir * s.re[3],
            })
            .collect();
        let couplings = self
            .couplings
            .iter()
            .filter(|c| matches!(c.kind, CouplingKind::Gear { .. }))
            .map(|c| {
                let before = r
                    .at(&format!("coupling:{}:before", c.name))
                    .unwrap_or_default();
                let after = r
                    .at(&format!("coupling:{}:after", c.name))
                    .unwrap_or_default();
                let (b1, a1) = (
                    before.get(1).map_or(0.0, |v| v.re),
                    after.get(1).map_or(0.0, |v| v.re),
                );
                CouplingState {
                    name: c.name.clone(),
                    slope_jump: dir * (a1 - b1),
                    moment: after.get(2).map_or(0.0, |v| v.re),
                }
            })
            .collect();
        Ok((
            PlaneSolution {
                plane,
                reactions,
                line,
                couplings,
            },
            r,
        ))
    }

    /// The influence coefficients `dR_i / d offset_j` (N/m) with the gear couplings'
    /// bending stiffnesses `k_gear` (the linearisation at the solution): unit-offset
    /// solutions without gravity.
    pub(super) fn influence_with(&self, k_gear: &[f64]) -> Result<Vec<Vec<f64>>, AlignmentError> {
        let n = self.bearings.len();
        let zero = vec![0.0; self.couplings.len()];
        let mut a = vec![vec![0.0; n]; n];
        for j in 0..n {
            let mut off = vec![0.0; n];
            off[j] = 1.0;
            let mut line = self.clone();
            line.gravity = 0.0;
            line.weights.clear();
            let (sol, _) = line.plane_solution(Plane::Horizontal, &off, k_gear, &zero)?;
            for (row, r) in a.iter_mut().zip(&sol.reactions) {
                row[j] = r.reaction;
            }
        }
        Ok(a)
    }

    /// The reaction influence-coefficient matrix `dR_i / d offset_j` (N/m) of the line
    /// with the gear couplings' lumped springs (Mancuso's moments excluded).
    pub fn influence(&self) -> Result<Vec<Vec<f64>>, AlignmentError> {
        self.validate()?;
        let k: Vec<f64> = self.couplings.iter().map(gear_k).collect();
        self.influence_with(&k)
    }

    /// Solve both planes at a condition. Gear couplings with Mancuso's moments are solved
    /// iteratively, as the couplings paper describes ("starting with an assumed
    /// misalignment, computing the transmitted moment and comparing the assumed and
    /// computed misalignments until the results converge"): the unknowns are the
    /// misalignment vectors `a = (slope jump vertical, horizontal)` of those couplings;
    /// each coupling then transmits `K_b a + M_y(psi) a / sqrt(psi^2 + psi_s^2)` (in the
    /// plane of the misalignment) plus `M_z(psi)` across it (sign of the torque),
    /// `psi = |a|`, `psi_s = 1e-7 rad` (the friction moments switch on with sliding, as in
    /// the connector); the line is solved with these moments, and Newton's method (finite-
    /// difference Jacobian, backtracking) drives `a_computed - a_assumed` to zero.
    ///
    /// `M_z` is a follower moment (always across the misalignment): when it exceeds what
    /// the line's stiffness can balance, or the friction moments exceed the line's demand
    /// at zero misalignment (the teeth stick), no static equilibrium of this form exists
    /// and the call returns [`AlignmentError::NoConvergence`].
    pub fn solve(&self, condition: Condition) -> Result<AlignmentReport, AlignmentError> {
        self.validate()?;
        let nc = self.couplings.len();
        let ov = self.offsets(Plane::Vertical, condition);
        let oh = self.offsets(Plane::Horizontal, condition);
        let base: Vec<f64> = self.couplings.iter().map(gear_k).collect();
        let zero = vec![0.0; nc];
        let problem = MancusoProblem::of(self, &ov, &oh, &base);
        if problem.is_empty() {
            let (v, _) = self.plane_solution(Plane::Vertical, &ov, &base, &zero)?;
            let (h, _) = self.plane_solution(Plane::Horizontal, &oh, &base, &zero)?;
            return Ok(AlignmentReport {
                condition,
                vertical: v,
                horizontal: h,
                influence: self.influence_with(&base)?,
                iterations: 0,
            });
        }
        let (a, v, h, iterations) = problem.solve()?;
        Ok(AlignmentReport {
            condition,
            vertical: v,
            horizontal: h,
            influence: self.influence_with(&problem.secant_stiffness(&a))?,
            iterations,
        })
    }
}
