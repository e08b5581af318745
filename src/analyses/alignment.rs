//! Shaft alignment (seed 000, "Shafting system calculations" and "Modeling of flange /
//! gear couplings", Figs. 21-26): a shaft line on bearings with vertical and horizontal
//! offsets in the cold and hot states, its bearing reactions, the reaction
//! influence-coefficient matrix, deflection, slope, moment and shear lines, gear couplings
//! as moment releases with a lumped bending spring and Mancuso's moments (solved
//! iteratively, as the seed describes), rigid flanges as equivalent segments (Fig. 21),
//! fluid couplings as separations, and the optimisation of bearing offsets towards target
//! reactions with every reaction positive.
//!
//! The static solution of each plane is the exact transfer-matrix solution at 0 Hz
//! ([`crate::analyses::tmm`]): piecewise-uniform Timoshenko (or Euler-Bernoulli) beams
//! under their weight, bearings as supports with prescribed offsets (or springs), point
//! weights. Offsets and displacements are positive up (vertical plane) or towards +y
//! (horizontal plane); reactions are the forces the bearings exert on the shaft, positive
//! up: under gravity a bearing that carries load has a positive reaction.
//!
//! ```
//! use driveline::analyses::alignment::{Bearing, ShaftLine, Condition};
//! use driveline::fe::Material;
//! // a 3 m solid shaft of 100 mm on three bearings, straight
//! let mut line = ShaftLine::new(0.0, Material::steel());
//! line.segment(3.0, 0.1, 0.0);
//! for (i, x) in [0.0, 1.5, 3.0].iter().enumerate() {
//!     line.bearings.push(Bearing::rigid(&format!("B{i}"), *x));
//! }
//! let r = line.solve(Condition::Cold).unwrap();
//! let w = 7850.0 * std::f64::consts::PI * 0.0025 * 3.0 * 9.81; // weight, N
//! let sum: f64 = r.vertical.reactions.iter().map(|b| b.reaction).sum();
//! assert!((sum - w).abs() < 1e-9 * w);
//! assert!((r.vertical.reactions[1].reaction / (0.625 * w) - 1.0).abs() < 1e-3); // 5wL/4
//! ```

use crate::analyses::tmm;
use crate::analyses::tmm::{
    Boundary, C64, Chain, Field, Motion, Point, Response, ResponseOptions, Spring, StationKind,
    TmmError,
};
use crate::elements::coupling::{FlangeEquivalent, MancusoParams, mancuso_moments};
use crate::fe::{Material, Section};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Errors of the alignment analyses.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AlignmentError {
    /// The line description is invalid.
    #[error("shaft line: {0}")]
    InvalidLine(String),
    /// The static solution failed (e.g. a mechanism: fewer than two supports).
    #[error(transparent)]
    Tmm(#[from] TmmError),
    /// A section or material is invalid.
    #[error(transparent)]
    Fe(#[from] crate::fe::FeError),
    /// The gear-coupling misalignment iteration did not converge.
    #[error("gear-coupling misalignment iteration did not converge in {0} iterations")]
    NoConvergence(usize),
    /// The offset optimisation found no feasible or optimal point.
    #[error("offset optimisation: {0}")]
    Optimisation(String),
}

/// A bearing of the line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Bearing {
    /// name
    pub name: String,
    /// station x (m)
    pub x: f64,
    /// cold offsets `[vertical, horizontal]` (m)
    pub cold_offset: [f64; 2],
    /// thermal rise from cold to hot `[vertical, horizontal]` (m)
    pub thermal_rise: [f64; 2],
    /// radial stiffness (N/m); `None` is rigid
    pub stiffness: Option<f64>,
}

impl Bearing {
    /// A rigid bearing at `x`, no offsets.
    pub fn rigid(name: &str, x: f64) -> Self {
        Self {
            name: name.into(),
            x,
            cold_offset: [0.0; 2],
            thermal_rise: [0.0; 2],
            stiffness: None,
        }
    }
}

/// A coupling of the line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum CouplingKind {
    /// Gear (dental) coupling: a moment release with a lumped bending spring (N m/rad, 0
    /// = pure release), optionally with Mancuso's moments for a transmitted torque.
    Gear {
        /// lumped bending spring (N m/rad)
        bending_stiffness: f64,
        /// Mancuso's parameters and the transmitted torque (N m)
        mancuso: Option<(MancusoParams, f64)>,
    },
    /// Rigid flange pair as the equivalent reduced-diameter segment with the lost weight
    /// added back (Fig. 21), centred on the station.
    Flange(FlangeEquivalent),
    /// Fluid coupling: no bending or shear transfer; the two halves' weights (N) on either
    /// side.
    Fluid {
        /// weight of the driving half (N)
        driving_weight: f64,
        /// weight of the driven half (N)
        driven_weight: f64,
    },
}

/// A coupling at a station.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Coupling {
    /// name
    pub name: String,
    /// station x (m)
    pub x: f64,
    /// kind
    pub kind: CouplingKind,
}

/// A solid or hollow segment of the line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LineSegment {
    /// station where it ends (m)
    pub x_end: f64,
    /// outer diameter (m)
    pub outer: f64,
    /// inner diameter (m)
    pub inner: f64,
}

/// The shaft line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShaftLine {
    /// first station (m); segments run monotonically from it (either direction)
    pub x_start: f64,
    /// segments
    pub segments: Vec<LineSegment>,
    /// material
    pub material: Material,
    /// Timoshenko beams (true) or Euler-Bernoulli
    pub timoshenko: bool,
    /// gravity (m/s^2), acting downwards in the vertical plane
    pub gravity: f64,
    /// bearings
    pub bearings: Vec<Bearing>,
    /// couplings
    pub couplings: Vec<Coupling>,
    /// lumped weights `(name, x, weight N)` (propeller, gears, ...)
    pub weights: Vec<(String, f64, f64)>,
    /// spacing of the reported line points inside segments (m)
    pub sample_spacing: Option<f64>,
}

/// Which offsets apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Condition {
    /// installation (cold) offsets
    Cold,
    /// operating (hot) offsets: cold plus the thermal rise
    Hot,
}

/// A plane of the analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Plane {
    /// vertical, with gravity
    Vertical,
    /// horizontal
    Horizontal,
}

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
    /// An empty line from `x_start`, Timoshenko beams, gravity 9.81 m/s^2.
    pub fn new(x_start: f64, material: Material) -> Self {
        Self {
            x_start,
            segments: Vec::new(),
            material,
            timoshenko: true,
            gravity: 9.81,
            bearings: Vec::new(),
            couplings: Vec::new(),
            weights: Vec::new(),
            sample_spacing: None,
        }
    }

    /// Append a segment ending at `x_end`.
    pub fn segment(&mut self, x_end: f64, outer: f64, inner: f64) -> &mut Self {
        self.segments.push(LineSegment {
            x_end,
            outer,
            inner,
        });
        self
    }

    fn dir(&self) -> f64 {
        let end = self.segments.last().map_or(self.x_start, |s| s.x_end);
        if end >= self.x_start { 1.0 } else { -1.0 }
    }

    /// Distance along the line from the start.
    fn s_of(&self, x: f64) -> f64 {
        (x - self.x_start) * self.dir()
    }

    fn validate(&self) -> Result<f64, AlignmentError> {
        let bad = |s: String| Err(AlignmentError::InvalidLine(s));
        if self.segments.is_empty() {
            return bad("no segments".into());
        }
        let mut prev = 0.0;
        for (i, s) in self.segments.iter().enumerate() {
            let e = self.s_of(s.x_end);
            if !(e.is_finite() && e > prev) {
                return bad(format!(
                    "segment {i} does not advance from the previous station"
                ));
            }
            Section::hollow_circle(s.outer, s.inner)?;
            prev = e;
        }
        let total = prev;
        let inside = |x: f64| {
            let s = self.s_of(x);
            s.is_finite() && s >= -1e-12 * total && s <= total * (1.0 + 1e-12)
        };
        for b in &self.bearings {
            if !inside(b.x) {
                return bad(format!(
                    "bearing '{}' at x = {} lies outside the line",
                    b.name, b.x
                ));
            }
            if b.cold_offset
                .iter()
                .chain(&b.thermal_rise)
                .any(|v| !v.is_finite())
            {
                return bad(format!("bearing '{}': offsets must be finite", b.name));
            }
            if let Some(k) = b.stiffness
                && !(k.is_finite() && k > 0.0)
            {
                return bad(format!(
                    "bearing '{}': stiffness must be finite and > 0",
                    b.name
                ));
            }
        }
        for c in &self.couplings {
            if !inside(c.x) {
                return bad(format!(
                    "coupling '{}' at x = {} lies outside the line",
                    c.name, c.x
                ));
            }
            if let CouplingKind::Gear {
                bending_stiffness,
                mancuso,
            } = &c.kind
            {
                if !(bending_stiffness.is_finite() && *bending_stiffness >= 0.0) {
                    return bad(format!(
                        "coupling '{}': bending stiffness must be >= 0",
                        c.name
                    ));
                }
                if let Some((p, t)) = mancuso {
                    p.validate()
                        .map_err(|e| AlignmentError::InvalidLine(e.to_string()))?;
                    if !t.is_finite() {
                        return bad(format!("coupling '{}': torque must be finite", c.name));
                    }
                }
            }
        }
        for (n, x, w) in &self.weights {
            if !inside(*x) || !w.is_finite() {
                return bad(format!("weight '{n}' is outside the line or not finite"));
            }
        }
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return bad("gravity must be finite and >= 0".into());
        }
        Ok(total)
    }

    /// Offsets of the bearings in a plane at a condition.
    pub fn offsets(&self, plane: Plane, condition: Condition) -> Vec<f64> {
        let p = plane as usize;
        self.bearings
            .iter()
            .map(|b| {
                b.cold_offset[p]
                    + if condition == Condition::Hot {
                        b.thermal_rise[p]
                    } else {
                        0.0
                    }
            })
            .collect()
    }

    /// The transfer-matrix chain of a plane with the given bearing offsets, gear-coupling
    /// bending stiffnesses (`k_gear[i]`, per coupling; unused for other kinds), internal
    /// couples of the gear couplings (N m) and gravity on or off.
    fn chain(
        &self,
        plane: Plane,
        offsets: &[f64],
        k_gear: &[f64],
        couples: &[f64],
        gravity: bool,
    ) -> Result<Chain, AlignmentError> {
        let total = self.validate()?;
        let g = if gravity && plane == Plane::Vertical {
            self.gravity
        } else {
            0.0
        };
        // events along the line: (s, order, what)
        #[derive(Clone, Copy)]
        enum Ev {
            Break,
            Bearing(usize),
            Coupling(usize),
            Weight(usize),
        }
        let mut ev: Vec<(f64, u8, Ev)> = Vec::new();
        for s in &self.segments {
            ev.push((self.s_of(s.x_end), 0, Ev::Break));
        }
        let mut flange_ranges = Vec::new();
        for (i, c) in self.couplings.iter().enumerate() {
            let s = self.s_of(c.x);
            if let CouplingKind::Flange(f) = &c.kind {
                let (a, b) = (s - 0.5 * f.length, s + 0.5 * f.length);
                if a < 0.0 || b > total {
                    return Err(AlignmentError::InvalidLine(format!(
                        "flange '{}' extends beyond the line",
                        c.name
                    )));
                }
                flange_ranges.push((a, b, i));
                ev.push((a, 1, Ev::Coupling(i)));
                ev.push((b, 1, Ev::Coupling(i)));
            } else {
                ev.push((s, 2, Ev::Coupling(i)));
            }
        }
        for (i, b) in self.bearings.iter().enumerate() {
            ev.push((self.s_of(b.x), 3, Ev::Bearing(i)));
        }
        for (i, w) in self.weights.iter().enumerate() {
            ev.push((self.s_of(w.1), 4, Ev::Weight(i)));
        }
        ev.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let field = |s0: f64, s1: f64| -> Result<Field, AlignmentError> {
            let mid = 0.5 * (s0 + s1);
            let sec = if let Some((_, _, i)) =
                flange_ranges.iter().find(|(a, b, _)| mid > *a && mid < *b)
            {
                let CouplingKind::Flange(f) = &self.couplings[*i].kind else {
                    unreachable!("flange range")
                };
                Section::solid_circle(f.diameter)?
            } else {
                let seg = self
                    .segments
                    .iter()
                    .find(|sg| self.s_of(sg.x_end) > mid)
                    .unwrap_or(&self.segments[self.segments.len() - 1]);
                Section::hollow_circle(seg.outer, seg.inner)?
            };
            let f = if self.timoshenko {
                Field::timoshenko(s1 - s0, &sec, &self.material)?
            } else {
                Field::euler_bernoulli(s1 - s0, &sec, &self.material)
            };
            let q = -self.material.density() * sec.area() * g;
            Ok(f.with_load(q))
        };
        let mut c = Chain::new(Motion::Bending, Boundary::Free);
        let mut s = 0.0;
        for &(se, _, e) in &ev {
            if se > s + 1e-12 * total {
                c = c.field(field(s, se)?);
                s = se;
            }
            match e {
                Ev::Break => {}
                Ev::Bearing(i) => {
                    let b = &self.bearings[i];
                    c = c.station(&format!("bearing:{}", b.name));
                    c = match b.stiffness {
                        None => c.point(Point::Support { offset: offsets[i] }),
                        Some(k) => c
                            .point(Point::Ground(Spring::new(k)))
                            .point(Point::Force(C64::new(k * offsets[i], 0.0))),
                    };
                }
                Ev::Weight(i) => {
                    if g > 0.0 {
                        c = c.point(Point::Force(C64::new(-self.weights[i].2, 0.0)));
                    }
                }
                Ev::Coupling(i) => {
                    let cp = &self.couplings[i];
                    match &cp.kind {
                        CouplingKind::Gear { .. } => {
                            let k = k_gear[i];
                            let hinge = if k > 0.0 {
                                Point::Hinge(Some(Spring::new(k)))
                            } else {
                                Point::Hinge(None)
                            };
                            // an internal couple C: the hinge carries M - C
                            let cc = couples[i];
                            c = c.station(&format!("coupling:{}:before", cp.name));
                            if cc != 0.0 {
                                c = c.point(Point::Moment(C64::new(cc, 0.0)));
                            }
                            c = c.point(hinge);
                            if cc != 0.0 {
                                c = c.point(Point::Moment(C64::new(-cc, 0.0)));
                            }
                            c = c.station(&format!("coupling:{}:after", cp.name));
                        }
                        CouplingKind::Flange(f) => {
                            if g > 0.0 {
                                c = c.point(Point::Force(C64::new(-f.end_mass * g, 0.0)));
                            }
                        }
                        CouplingKind::Fluid {
                            driving_weight,
                            driven_weight,
                        } => {
                            let gw = if g > 0.0 { 1.0 } else { 0.0 };
                            c = c
                                .point(Point::Force(C64::new(-driving_weight * gw, 0.0)))
                                .point(Point::Separation)
                                .point(Point::Force(C64::new(-driven_weight * gw, 0.0)));
                        }
                    }
                }
            }
        }
        Ok(c.end(Boundary::Free))
    }

    fn plane_solution(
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
    fn influence_with(&self, k_gear: &[f64]) -> Result<Vec<Vec<f64>>, AlignmentError> {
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
    /// iteratively, as seed 000 describes ("starting with an assumed misalignment,
    /// computing the transmitted moment and comparing the assumed and computed
    /// misalignments until the results converge"): the unknowns are the misalignment
    /// vectors `a = (slope jump vertical, horizontal)` of those couplings; each coupling
    /// then transmits `K_b a + M_y(psi) a / sqrt(psi^2 + psi_s^2)` (in the plane of the
    /// misalignment) plus `M_z(psi)` across it (sign of the torque), `psi = |a|`,
    /// `psi_s = 1e-7 rad` (the friction moments switch on with sliding, as in the
    /// connector); the line is solved with these moments, and Newton's method (finite-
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
        let mancuso: Vec<(usize, MancusoParams, f64, f64)> = self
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
        // slope jumps of the gear couplings in order of `couplings` (gear ones only)
        let gear_pos = |i: usize| {
            self.couplings[..i]
                .iter()
                .filter(|c| matches!(c.kind, CouplingKind::Gear { .. }))
                .count()
        };
        if mancuso.is_empty() {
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
        const PSI_S: f64 = 1e-7;
        // the Mancuso couplings become pure releases carrying the computed moments
        let mut k_rel = base.clone();
        for m in &mancuso {
            k_rel[m.0] = 0.0;
        }
        let moments = |a: &[f64]| -> (Vec<f64>, Vec<f64>) {
            let (mut cv, mut ch) = (vec![0.0; nc], vec![0.0; nc]);
            for (n, &(i, p, t, kb)) in mancuso.iter().enumerate() {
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
        };
        let solve_at =
            |a: &[f64]| -> Result<(PlaneSolution, PlaneSolution, Vec<f64>), AlignmentError> {
                let (cv, ch) = moments(a);
                let (v, _) = self.plane_solution(Plane::Vertical, &ov, &k_rel, &cv)?;
                let (h, _) = self.plane_solution(Plane::Horizontal, &oh, &k_rel, &ch)?;
                let mut r = vec![0.0; a.len()];
                for (n, &(i, ..)) in mancuso.iter().enumerate() {
                    let g = gear_pos(i);
                    r[2 * n] = v.couplings[g].slope_jump - a[2 * n];
                    r[2 * n + 1] = h.couplings[g].slope_jump - a[2 * n + 1];
                }
                Ok((v, h, r))
            };
        // start: the lumped springs alone
        let (v0, _) = self.plane_solution(Plane::Vertical, &ov, &base, &zero)?;
        let (h0, _) = self.plane_solution(Plane::Horizontal, &oh, &base, &zero)?;
        let nu = 2 * mancuso.len();
        let mut a = vec![0.0; nu];
        for (n, &(i, ..)) in mancuso.iter().enumerate() {
            let g = gear_pos(i);
            a[2 * n] = v0.couplings[g].slope_jump;
            a[2 * n + 1] = h0.couplings[g].slope_jump;
        }
        let norm = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>().sqrt();
        let (mut v, mut h, mut r) = solve_at(&a)?;
        let mut iterations = 0;
        loop {
            let scale = norm(&a).max(PSI_S);
            if norm(&r) <= 1e-12 * scale {
                break;
            }
            iterations += 1;
            if iterations > 100 {
                return Err(AlignmentError::NoConvergence(iterations));
            }
            // finite-difference Jacobian of r(a)
            let mut jac = DMatrix::zeros(nu, nu);
            for j in 0..nu {
                let step = 1e-7 * a[j].abs().max(1e-6);
                let mut ap = a.clone();
                ap[j] += step;
                let (_, _, rp) = solve_at(&ap)?;
                for i in 0..nu {
                    jac[(i, j)] = (rp[i] - r[i]) / step;
                }
            }
            let rhs = DVector::from_iterator(nu, r.iter().map(|x| -x));
            let delta = jac
                .lu()
                .solve(&rhs)
                .ok_or(AlignmentError::NoConvergence(iterations))?;
            let mut t = 1.0;
            loop {
                let trial: Vec<f64> = a.iter().zip(delta.iter()).map(|(x, d)| x + t * d).collect();
                let (tv, th, tr) = solve_at(&trial)?;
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
        // the influence coefficients with the secant bending stiffness at the solution
        let mut k_sec = base.clone();
        for (n, &(i, p, t, kb)) in mancuso.iter().enumerate() {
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
        Ok(AlignmentReport {
            condition,
            vertical: v,
            horizontal: h,
            influence: self.influence_with(&k_sec)?,
            iterations,
        })
    }
}

fn gear_k(c: &Coupling) -> f64 {
    match c.kind {
        CouplingKind::Gear {
            bending_stiffness, ..
        } => bending_stiffness,
        _ => 0.0,
    }
}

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
    let bad = |s: String| AlignmentError::Optimisation(s);
    if opts.adjustable.is_empty() || opts.adjustable.iter().any(|&j| j >= n) {
        return Err(bad(
            "adjustable bearings must be valid indices, at least one".into(),
        ));
    }
    if !(opts.regularisation.is_finite()
        && opts.regularisation > 0.0
        && opts.min_reaction.is_finite())
    {
        return Err(bad(
            "regularisation must be > 0 and the minimum reaction finite".into(),
        ));
    }
    let base = line.solve(Condition::Cold)?;
    let r0: Vec<f64> = base.vertical.reactions.iter().map(|r| r.reaction).collect();
    let total: f64 = r0.iter().sum();
    let targets: Vec<Option<f64>> = match &opts.targets {
        ReactionTargets::EqualSharing => vec![Some(total / n as f64); n],
        ReactionTargets::Explicit(t) => {
            if t.len() != n {
                return Err(bad(format!("{} targets for {n} bearings", t.len())));
            }
            t.clone()
        }
    };
    let a_full = &base.influence;
    let m = opts.adjustable.len();
    let a = DMatrix::from_fn(n, m, |i, j| a_full[i][opts.adjustable[j]]);
    // scale offsets to reaction units: the influence matrix's magnitude
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
    let w = DVector::from_fn(n, |i, _| if targets[i].is_some() { 1.0 } else { 0.0 });
    let e0 = DVector::from_fn(n, |i, _| r0[i] - targets[i].unwrap_or(0.0));
    let aw = DMatrix::from_fn(n, m, |i, j| w[i] * a[(i, j)]);
    let h = a.transpose() * &aw + DMatrix::identity(m, m) * (opts.regularisation * scale * scale);
    let g = aw.transpose() * &e0;
    // constraints: A d >= r_min - R0
    let cmat = a.clone();
    let d = DVector::from_fn(n, |i, _| opts.min_reaction - r0[i]);
    let mut active: Vec<usize> = Vec::new();
    let solve_kkt = |act: &[usize]| -> Option<(DVector<f64>, DVector<f64>)> {
        let k = act.len();
        let mut kkt = DMatrix::zeros(m + k, m + k);
        kkt.view_mut((0, 0), (m, m)).copy_from(&h);
        let mut rhs = DVector::zeros(m + k);
        rhs.rows_mut(0, m).copy_from(&(-&g));
        for (r, &i) in act.iter().enumerate() {
            for j in 0..m {
                kkt[(m + r, j)] = cmat[(i, j)];
                kkt[(j, m + r)] = -cmat[(i, j)];
            }
            rhs[m + r] = d[i];
        }
        let x = kkt.lu().solve(&rhs)?;
        Some((x.rows(0, m).into_owned(), x.rows(m, k).into_owned()))
    };
    let mut x = DVector::zeros(m);
    let mut ok = false;
    for _ in 0..(4 * n + 20) {
        let (xs, lam) = solve_kkt(&active).ok_or_else(|| bad("singular KKT system".into()))?;
        x = xs;
        // drop the constraint with the most negative multiplier
        if let Some((pos, _)) = lam
            .iter()
            .enumerate()
            .filter(|(_, l)| **l < -1e-9 * scale)
            .min_by(|a, b| a.1.total_cmp(b.1))
        {
            active.remove(pos);
            continue;
        }
        // add the most violated constraint
        let slack = &cmat * &x - &d;
        let tol = 1e-9 * (1.0 + total.abs());
        match (0..n)
            .filter(|i| !active.contains(i) && slack[*i] < -tol)
            .min_by(|&a, &b| slack[a].total_cmp(&slack[b]))
        {
            Some(i) => active.push(i),
            None => {
                ok = true;
                break;
            }
        }
    }
    if !ok {
        return Err(bad("the active-set iteration did not settle".into()));
    }
    let mut line2 = line.clone();
    for (j, &b) in opts.adjustable.iter().enumerate() {
        line2.bearings[b].cold_offset[0] += x[j];
    }
    let sol = line2.solve(Condition::Cold)?;
    let reactions: Vec<f64> = sol.vertical.reactions.iter().map(|r| r.reaction).collect();
    if let Some(i) = (0..n).find(|&i| reactions[i] < opts.min_reaction - 1e-6 * (1.0 + total.abs()))
    {
        return Err(bad(format!(
            "bearing {} ends below the minimum reaction ({} N): no feasible offsets",
            line.bearings[i].name, reactions[i]
        )));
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
