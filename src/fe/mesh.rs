//! Meshing of a shaft line from a simple description: stations along global x, outer and
//! inner diameters per segment, a maximum element length, and named points (bearings,
//! flange, propeller) that must be nodes.

use super::beam::ShearModel;
use super::error::{FeError, FeResult, ShaftLineProblem};
use super::material::Material;
use super::model::BeamModel;
use super::section::Section;

/// One segment of constant section, from the previous station to `x_end`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Segment {
    /// Station (x, m) where the segment ends.
    pub x_end: f64,
    /// Outer diameter (m).
    pub outer: f64,
    /// Inner diameter (m), 0 for a solid shaft.
    pub inner: f64,
}

/// Description of a straight shaft line along global x (y = z = 0).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShaftLineSpec {
    /// First station (x, m). Nodes are numbered from here to the last station, which may
    /// lie at smaller or larger x (the reference line runs from -1 m to -110 m).
    pub x_start: f64,
    /// Consecutive segments; stations must move monotonically away from `x_start`.
    pub segments: Vec<Segment>,
    /// Material of every segment.
    pub material: Material,
    /// Maximum element length (m); each interval between breakpoints is divided into the
    /// fewest equal elements not longer than this.
    pub max_element_length: f64,
    /// Named points (name, x) that become named nodes.
    pub points: Vec<(String, f64)>,
    /// Shear model of every element.
    pub shear: ShearModel,
    /// Rotary inertia of the sections.
    pub rotary_inertia: bool,
}

impl ShaftLineSpec {
    /// Meshes the line into a [`BeamModel`] (no constraints, no point masses, no gravity).
    pub fn mesh(&self) -> FeResult<BeamModel> {
        let err = |p: ShaftLineProblem| Err(FeError::InvalidLine(p));
        if self.segments.is_empty() {
            return err(ShaftLineProblem::NoSegments);
        }
        if !(self.max_element_length.is_finite() && self.max_element_length > 0.0) {
            return err(ShaftLineProblem::ElementLength {
                length: self.max_element_length,
            });
        }
        let x_end = self.segments[self.segments.len() - 1].x_end;
        let dir = (x_end - self.x_start).signum();
        if !(x_end - self.x_start).is_finite() || dir == 0.0 {
            return err(ShaftLineProblem::Length);
        }
        let total = (x_end - self.x_start).abs();
        let tol = 1e-9 * total;
        // s = distance along the line from x_start
        let s_of = |x: f64| (x - self.x_start) * dir;
        let mut seg_ends = Vec::with_capacity(self.segments.len());
        let mut sections = Vec::with_capacity(self.segments.len());
        let mut prev = 0.0;
        for (i, sg) in self.segments.iter().enumerate() {
            let s = s_of(sg.x_end);
            if !(s.is_finite() && s > prev + tol) {
                return err(ShaftLineProblem::SegmentOrder {
                    segment: i,
                    x: sg.x_end,
                });
            }
            let sec = Section::hollow_circle(sg.outer, sg.inner).map_err(|e| match e {
                FeError::InvalidSection(problem) => {
                    FeError::InvalidLine(ShaftLineProblem::Section {
                        segment: i,
                        problem,
                    })
                }
                e => e,
            })?;
            sections.push(sec);
            seg_ends.push(s);
            prev = s;
        }
        let mut breaks: Vec<(f64, Option<&str>)> = vec![(0.0, None)];
        breaks.extend(seg_ends.iter().map(|&s| (s, None)));
        for (name, x) in &self.points {
            let s = s_of(*x);
            if !(s.is_finite() && s >= -tol && s <= total + tol) {
                return err(ShaftLineProblem::PointOutside {
                    name: name.clone(),
                    x: *x,
                });
            }
            breaks.push((s.clamp(0.0, total), Some(name.as_str())));
        }
        let merged = merge_breaks(breaks, tol)?;
        let mut model = BeamModel::new();
        let x_at = |s: f64| self.x_start + dir * s;
        let mut prev_node = model.add_node([x_at(0.0), 0.0, 0.0], merged[0].1)?;
        for w in merged.windows(2) {
            let (s0, s1) = (w[0].0, w[1].0);
            let mid = 0.5 * (s0 + s1);
            let seg = seg_ends
                .iter()
                .position(|&e| mid < e)
                .unwrap_or(seg_ends.len() - 1);
            let len = s1 - s0;
            let n_el = ((len / self.max_element_length) * (1.0 - 1e-12))
                .ceil()
                .max(1.0) as usize;
            for k in 1..=n_el {
                let s = if k == n_el {
                    s1
                } else {
                    s0 + len * k as f64 / n_el as f64
                };
                let name = if k == n_el { w[1].1 } else { None };
                let node = model.add_node([x_at(s), 0.0, 0.0], name)?;
                let e = model.add_beam(prev_node, node, sections[seg], self.material)?;
                model.elements[e].shear = self.shear;
                model.elements[e].rotary_inertia = self.rotary_inertia;
                prev_node = node;
            }
        }
        Ok(model)
    }
}

/// Sorts the breakpoints `(s, name)` along the line and merges those within `tol`, keeping
/// their names (one name per node).
fn merge_breaks(
    mut breaks: Vec<(f64, Option<&str>)>,
    tol: f64,
) -> FeResult<Vec<(f64, Option<&str>)>> {
    breaks.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, Option<&str>)> = Vec::new();
    for (s, name) in breaks {
        match merged.last_mut() {
            Some(last) if (s - last.0).abs() <= tol => {
                if let Some(n) = name {
                    if let Some(old) = last.1 {
                        return Err(FeError::InvalidLine(ShaftLineProblem::SameNode {
                            first: old.to_string(),
                            second: n.to_string(),
                        }));
                    }
                    last.1 = Some(n);
                }
            }
            _ => merged.push((s, name)),
        }
    }
    Ok(merged)
}
