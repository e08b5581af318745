//! The description of a shaft line: segments, material, bearings with their offsets,
//! couplings, lumped weights, and its checks.

use super::error::{AlignmentError, LineProblem};
use crate::elements::coupling::{FlangeEquivalent, MancusoParams};
use crate::fe::{Material, Section};
use serde::{Deserialize, Serialize};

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
    /// a clamp (a built-in end, e.g. a flexible body's interface fixed to ground): the
    /// slope is held at zero as well as the deflection at the offset; rigid
    #[serde(default)]
    pub clamped: bool,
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
            clamped: false,
        }
    }

    /// A rigid clamp at `x` (deflection and slope held), no offsets.
    pub fn clamp(name: &str, x: f64) -> Self {
        Self {
            clamped: true,
            ..Self::rigid(name, x)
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

    /// +1 if the line runs towards +x, -1 towards -x.
    pub(super) fn dir(&self) -> f64 {
        let end = self.segments.last().map_or(self.x_start, |s| s.x_end);
        if end >= self.x_start { 1.0 } else { -1.0 }
    }

    /// Distance along the line from the start.
    pub(super) fn s_of(&self, x: f64) -> f64 {
        (x - self.x_start) * self.dir()
    }

    /// Checks the line; returns its length.
    pub(super) fn validate(&self) -> Result<f64, AlignmentError> {
        let bad = |p: LineProblem| Err(AlignmentError::InvalidLine(p));
        if self.segments.is_empty() {
            return bad(LineProblem::NoSegments);
        }
        let mut prev = 0.0;
        for (index, s) in self.segments.iter().enumerate() {
            let e = self.s_of(s.x_end);
            if !(e.is_finite() && e > prev) {
                return bad(LineProblem::SegmentOrder { index });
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
            let name = || b.name.clone();
            if !inside(b.x) {
                return bad(LineProblem::BearingOutside {
                    name: name(),
                    x: b.x,
                });
            }
            if b.cold_offset
                .iter()
                .chain(&b.thermal_rise)
                .any(|v| !v.is_finite())
            {
                return bad(LineProblem::BearingOffsets { name: name() });
            }
            if b.clamped && b.stiffness.is_some() {
                return bad(LineProblem::ClampStiffness { name: name() });
            }
            if let Some(k) = b.stiffness
                && !(k.is_finite() && k > 0.0)
            {
                return bad(LineProblem::BearingStiffness {
                    name: name(),
                    stiffness: k,
                });
            }
        }
        for c in &self.couplings {
            let name = || c.name.clone();
            if !inside(c.x) {
                return bad(LineProblem::CouplingOutside {
                    name: name(),
                    x: c.x,
                });
            }
            if let CouplingKind::Gear {
                bending_stiffness,
                mancuso,
            } = &c.kind
            {
                if !(bending_stiffness.is_finite() && *bending_stiffness >= 0.0) {
                    return bad(LineProblem::BendingStiffness {
                        name: name(),
                        stiffness: *bending_stiffness,
                    });
                }
                if let Some((p, t)) = mancuso {
                    if let Err(reason) = p.validate() {
                        return bad(LineProblem::Mancuso {
                            coupling: name(),
                            reason,
                        });
                    }
                    if !t.is_finite() {
                        return bad(LineProblem::Torque { name: name() });
                    }
                }
            }
        }
        for (n, x, w) in &self.weights {
            if !inside(*x) || !w.is_finite() {
                return bad(LineProblem::Weight {
                    name: n.clone(),
                    x: *x,
                    weight: *w,
                });
            }
        }
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return bad(LineProblem::Gravity {
                gravity: self.gravity,
            });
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
}

/// The lumped bending spring of a gear coupling (0 for other kinds).
pub(super) fn gear_k(c: &Coupling) -> f64 {
    match c.kind {
        CouplingKind::Gear {
            bending_stiffness, ..
        } => bending_stiffness,
        _ => 0.0,
    }
}
