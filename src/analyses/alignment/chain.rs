//! The transfer-matrix chain of one plane of a shaft line: its segments as beams under
//! their weight, bearings as supports with prescribed offsets (or springs), gear couplings
//! as moment releases, flanges as equivalent segments, fluid couplings as separations.

use super::error::{AlignmentError, LineProblem};
use super::line::{CouplingKind, Plane, ShaftLine};
use crate::analyses::tmm::{Boundary, C64, Chain, Field, Motion, Point, Spring};
use crate::fe::Section;

/// What sits at a station of the line.
#[derive(Clone, Copy)]
enum Event {
    /// a segment ends
    Break,
    /// bearing `i`
    Bearing(usize),
    /// coupling `i` (a flange has one at each end of its equivalent segment)
    Coupling(usize),
    /// weight `i`
    Weight(usize),
}

/// The events along the line, sorted: `(s, order, what)`, and the equivalent segments of
/// the flanges `(from, to, coupling)`.
type Events = (Vec<(f64, u8, Event)>, Vec<(f64, f64, usize)>);

impl ShaftLine {
    /// The transfer-matrix chain of a plane with the given bearing offsets, gear-coupling
    /// bending stiffnesses (`k_gear[i]`, per coupling; unused for other kinds), internal
    /// couples of the gear couplings (N m) and gravity on or off.
    pub(super) fn chain(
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
        let (ev, flange_ranges) = self.events(total)?;
        let mut c = Chain::new(Motion::Bending, Boundary::Free);
        let mut s = 0.0;
        for &(se, _, e) in &ev {
            if se > s + 1e-12 * total {
                c = c.field(self.field(s, se, &flange_ranges, g)?);
                s = se;
            }
            match e {
                Event::Break => {}
                Event::Bearing(i) => {
                    let b = &self.bearings[i];
                    c = c.station(&format!("bearing:{}", b.name));
                    c = match b.stiffness {
                        None if b.clamped => c.point(Point::Clamp { offset: offsets[i] }),
                        None => c.point(Point::Support { offset: offsets[i] }),
                        Some(k) => c
                            .point(Point::Ground(Spring::new(k)))
                            .point(Point::Force(C64::new(k * offsets[i], 0.0))),
                    };
                }
                Event::Weight(i) => {
                    if g > 0.0 {
                        c = c.point(Point::Force(C64::new(-self.weights[i].2, 0.0)));
                    }
                }
                Event::Coupling(i) => c = self.coupling(c, i, k_gear[i], couples[i], g),
            }
        }
        Ok(c.end(Boundary::Free))
    }

    /// The events along the line (see [`Events`]).
    fn events(&self, total: f64) -> Result<Events, AlignmentError> {
        let mut ev: Vec<(f64, u8, Event)> = Vec::new();
        for s in &self.segments {
            ev.push((self.s_of(s.x_end), 0, Event::Break));
        }
        let mut flange_ranges = Vec::new();
        for (i, c) in self.couplings.iter().enumerate() {
            let s = self.s_of(c.x);
            if let CouplingKind::Flange(f) = &c.kind {
                let (a, b) = (s - 0.5 * f.length, s + 0.5 * f.length);
                if a < 0.0 || b > total {
                    return Err(AlignmentError::InvalidLine(LineProblem::FlangeOutside {
                        name: c.name.clone(),
                    }));
                }
                flange_ranges.push((a, b, i));
                ev.push((a, 1, Event::Coupling(i)));
                ev.push((b, 1, Event::Coupling(i)));
            } else {
                ev.push((s, 2, Event::Coupling(i)));
            }
        }
        for (i, b) in self.bearings.iter().enumerate() {
            ev.push((self.s_of(b.x), 3, Event::Bearing(i)));
        }
        for (i, w) in self.weights.iter().enumerate() {
            ev.push((self.s_of(w.1), 4, Event::Weight(i)));
        }
        ev.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        Ok((ev, flange_ranges))
    }

    /// The beam from `s0` to `s1` (a flange's equivalent segment inside its range, else the
    /// line's segment) under its weight at gravity `g`.
    fn field(
        &self,
        s0: f64,
        s1: f64,
        flange_ranges: &[(f64, f64, usize)],
        g: f64,
    ) -> Result<Field, AlignmentError> {
        let mid = 0.5 * (s0 + s1);
        let sec =
            if let Some((_, _, i)) = flange_ranges.iter().find(|(a, b, _)| mid > *a && mid < *b) {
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
    }

    /// Appends coupling `i`: a gear coupling's hinge (bending spring `k`, internal couple
    /// `couple`) between named stations, a flange's end mass, a fluid coupling's separation
    /// between its halves' weights.
    fn coupling(&self, mut c: Chain, i: usize, k: f64, couple: f64, g: f64) -> Chain {
        let cp = &self.couplings[i];
        match &cp.kind {
            CouplingKind::Gear { .. } => {
                let hinge = if k > 0.0 {
                    Point::Hinge(Some(Spring::new(k)))
                } else {
                    Point::Hinge(None)
                };
                // an internal couple C: the hinge carries M - C
                c = c.station(&format!("coupling:{}:before", cp.name));
                if couple != 0.0 {
                    c = c.point(Point::Moment(C64::new(couple, 0.0)));
                }
                c = c.point(hinge);
                if couple != 0.0 {
                    c = c.point(Point::Moment(C64::new(-couple, 0.0)));
                }
                c.station(&format!("coupling:{}:after", cp.name))
            }
            CouplingKind::Flange(f) => {
                if g > 0.0 {
                    c = c.point(Point::Force(C64::new(-f.end_mass * g, 0.0)));
                }
                c
            }
            CouplingKind::Fluid {
                driving_weight,
                driven_weight,
            } => {
                let gw = if g > 0.0 { 1.0 } else { 0.0 };
                c.point(Point::Force(C64::new(-driving_weight * gw, 0.0)))
                    .point(Point::Separation)
                    .point(Point::Force(C64::new(-driven_weight * gw, 0.0)))
            }
        }
    }
}
