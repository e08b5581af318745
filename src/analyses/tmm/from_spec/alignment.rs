//! Alignment models ([`crate::analyses::alignment::ShaftLine`]) of a scenario's shaft line:
//! a flexible body's beam line ([`alignment_line`]) or rigid links joined by quill shafts
//! ([`quill_alignment_line`]).

use super::line::{LineEvent, grounded_unsupported, line_view, one_hold_per_station};
use super::{SpecChain, SpecChainError, torsional_chain};
use crate::analyses::alignment::{Bearing, Coupling, CouplingKind, ShaftLine};
use crate::fe::Material;
use crate::spec::*;

/// Standard gravity (m/s^2) used by [`alignment_line`] when the scenario has none (the
/// alignment is a self-weight calculation).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// The alignment model ([`crate::analyses::alignment::ShaftLine`]) of flexible body
/// `name`'s beam line: its segments at their global X stations (one material), its supports
/// as rigid bearings with zero offsets, its point masses and the bodies attached only to it
/// (a propeller) as weights; interfaces to the rest of the train carry no lateral load (the
/// line-alone convention, as in [`line_chain`](super::line_chain)), but their stations are
/// points of the line; an interface fixed to `ground` is a clamp
/// ([`Bearing::clamp`]: deflection and slope held), one through a bushing is refused.
/// The line is sampled at every node of the body's FE mesh
/// ([`line_node_spacing`](super::line_node_spacing)), so its largest deflection is the
/// mesh's. Gravity is the scenario's magnitude, or [`STANDARD_GRAVITY`] when the scenario
/// has none. For the reference gearbox scenarios this is
/// [`crate::reference::shaft_line::alignment_line`].
pub fn alignment_line(
    spec: &ModelSpec,
    name: &str,
) -> Result<crate::analyses::alignment::ShaftLine, SpecChainError> {
    let v = line_view(spec, name)?;
    one_hold_per_station(&v, true)?;
    let iso = v.flex.origin.isometry();
    let gx = |s: f64| (iso * nalgebra::Point3::new(s, 0.0, 0.0)).x;
    let first = v.segments[0];
    if let Some(s) = v.segments.iter().find(|s| {
        (s.youngs_modulus, s.shear_modulus, s.density)
            != (first.youngs_modulus, first.shear_modulus, first.density)
    }) {
        return Err(SpecChainError::Unsupported {
            kind: "flexible_body",
            name: name.into(),
            why: format!(
                "the alignment line has one material; segment {}..{} m differs from the first",
                s.x_start, s.x_end
            ),
        });
    }
    let material = Material::new(first.youngs_modulus, first.shear_modulus, first.density)
        .map_err(|e| SpecChainError::Unsupported {
            kind: "flexible_body",
            name: name.into(),
            why: e.to_string(),
        })?;
    let mut line = ShaftLine::new(gx(first.x_start), material);
    let g = nalgebra::Vector3::from(spec.gravity).norm();
    line.gravity = if g > 0.0 { g } else { STANDARD_GRAVITY };
    for s in &v.segments {
        line.segment(gx(s.x_end), s.outer_diameter, s.inner_diameter);
    }
    // the deflection line at every FE node of the body's mesh
    line.sample_spacing = Some(super::line_node_spacing(&v.segments));
    for (x, e) in &v.events {
        match e {
            LineEvent::Support(n) => line.bearings.push(Bearing::rigid(n, gx(*x))),
            LineEvent::Lumped(n, m, _, _) => {
                line.weights.push((n.clone(), gx(*x), m * line.gravity))
            }
            // no lateral load, but a field end, as in the FE mesh (a node there)
            LineEvent::Held(n) => line.weights.push((n.clone(), gx(*x), 0.0)),
            LineEvent::Grounded(n, None) => line.bearings.push(Bearing::clamp(n, gx(*x))),
            LineEvent::Grounded(n, Some(_)) => {
                return Err(grounded_unsupported(n, "the alignment"));
            }
        }
    }
    Ok(line)
}

/// A shaft line of rigid links joined by quill shafts (e.g. `scenarios/uuv_shaft.urdf`) as
/// an alignment model, and how its stations map back to the scenario's X.
#[derive(Debug, Clone, PartialEq)]
pub struct QuillLine {
    /// The line, in line coordinates (coupling gaps closed).
    pub line: crate::analyses::alignment::ShaftLine,
    /// Couplings `(line station, gap)` where the line coordinate jumps: a scenario X beyond
    /// a coupling is its line coordinate plus the sum of the gaps before it.
    pub gaps: Vec<(f64, f64)>,
}

impl QuillLine {
    /// Scenario X of a line coordinate (points at a coupling station stay on its driving
    /// side).
    pub fn scenario_x(&self, x: f64) -> f64 {
        x + self
            .gaps
            .iter()
            .filter(|(at, _)| x > *at + 1e-12 * (1.0 + at.abs()))
            .map(|(_, g)| g)
            .sum::<f64>()
    }
}

/// The alignment model of a shaft line made of rigid links joined by quill shafts, in the
/// order of its torsional chain ([`torsional_chain`]):
/// - each quill shaft is a segment of its diameters (one material for the whole line);
/// - a coupling between two stations is a moment release with the coupling's lumped
///   bending spring (the couplings paper, Fig. 20; rigid in shear, the TMM point of every flexible
///   coupling), of zero length: its axial gap is closed in the line coordinate (as in
///   reference-uuv.md, "the axial gap only places the stern shaft"); a fluid coupling is a
///   separation; a flange joins its bodies rigidly;
/// - ball bearings and bearings from ground to a link are bearings at the link's X (ball
///   bearings rigid, linear bearings with their radial stiffness), zero offsets;
/// - the links' weight beyond the beams' own (each beam's tube weight is distributed along
///   it; a link's mass minus half of each adjacent tube, or all of it for split-mass
///   beams) is lumped at the link: the total weight is the scenario's;
/// - gravity is the scenario's magnitude, or [`STANDARD_GRAVITY`] when it has none.
pub fn quill_alignment_line(spec: &ModelSpec) -> Result<QuillLine, SpecChainError> {
    let c = torsional_chain(spec)?;
    let first_q = spec.quill_shafts.first().ok_or_else(|| {
        SpecChainError::NotAChain("the scenario has no quill shafts to make a line of".into())
    })?;
    let x_of = |body: &str| {
        spec.bodies
            .iter()
            .find(|b| b.name == body)
            .map(|b| b.pose.xyz[0])
            .unwrap_or(0.0)
    };
    let material = Material::new(
        first_q.youngs_modulus,
        first_q.shear_modulus,
        first_q.density,
    )
    .map_err(|e| unsupported("quill_shaft", &first_q.name, e.to_string()))?;
    let station_x: Vec<f64> = c.stations.iter().map(|s| x_of(s)).collect();
    let mut line = ShaftLine::new(station_x[0], material);
    let g = nalgebra::Vector3::from(spec.gravity).norm();
    line.gravity = if g > 0.0 { g } else { STANDARD_GRAVITY };
    let placed = place_stations(spec, &c, first_q, &station_x, &mut line)?;
    for (s, bodies) in c.bodies.iter().enumerate() {
        let m: f64 = bodies
            .iter()
            .map(|b| {
                let body = spec.bodies.iter().find(|x| &x.name == b).ok_or_else(|| {
                    SpecChainError::Unsupported {
                        kind: "station",
                        name: b.clone(),
                        why: "names no body of the scenario".into(),
                    }
                })?;
                Ok::<f64, SpecChainError>(spec.mass_properties(body)?.mass)
            })
            .sum::<Result<f64, SpecChainError>>()?;
        let extra = m - placed.tube[s];
        if extra != 0.0 {
            line.weights
                .push((c.stations[s].clone(), placed.lx[s], extra * line.gravity));
        }
    }
    line.bearings = ground_bearings(spec, &c, &placed.lx);
    Ok(QuillLine {
        line,
        gaps: placed.gaps,
    })
}

/// An element of a quill line that has no alignment description.
fn unsupported(kind: &'static str, name: &str, why: String) -> SpecChainError {
    SpecChainError::Unsupported {
        kind,
        name: name.into(),
        why,
    }
}

/// The stations of a quill line in line coordinates.
struct PlacedStations {
    /// line coordinate of each station
    lx: Vec<f64>,
    /// tube mass attributed to each station
    tube: Vec<f64>,
    /// couplings `(line station, gap)`
    gaps: Vec<(f64, f64)>,
}

/// Walks the springs of the torsional chain `c`: each quill shaft becomes a segment of
/// `line`, each coupling a zero-length coupling of `line` whose axial gap is closed.
fn place_stations(
    spec: &ModelSpec,
    c: &SpecChain,
    first_q: &QuillShaftSpec,
    station_x: &[f64],
    line: &mut ShaftLine,
) -> Result<PlacedStations, SpecChainError> {
    let mut gaps = Vec::new();
    let mut shift = 0.0;
    let mut lx = vec![station_x[0]; c.stations.len()];
    let mut tube = vec![0.0; c.stations.len()];
    for (j, (names, _, _)) in c.springs.iter().enumerate() {
        let name = &names[0];
        if names.len() > 1 {
            return Err(unsupported(
                "coupling",
                name,
                format!("elements {names:?} in parallel between two stations"),
            ));
        }
        if let Some(q) = spec.quill_shafts.iter().find(|q| &q.name == name) {
            if (q.youngs_modulus, q.shear_modulus, q.density)
                != (
                    first_q.youngs_modulus,
                    first_q.shear_modulus,
                    first_q.density,
                )
            {
                return Err(unsupported(
                    "quill_shaft",
                    name,
                    "the alignment line has one material; this beam's differs".into(),
                ));
            }
            lx[j + 1] = station_x[j + 1] - shift;
            line.segment(lx[j + 1], q.outer_diameter, q.inner_diameter);
            if !q.split_mass {
                let m = q.density * std::f64::consts::PI / 4.0
                    * (q.outer_diameter.powi(2) - q.inner_diameter.powi(2))
                    * q.length;
                tube[j] += 0.5 * m;
                tube[j + 1] += 0.5 * m;
            }
        } else if let Some(cp) = spec.couplings.iter().find(|k| &k.name == name) {
            let gap = station_x[j + 1] - station_x[j];
            lx[j + 1] = lx[j];
            line.couplings.push(Coupling {
                name: name.clone(),
                x: lx[j],
                kind: coupling_kind(cp, name)?,
            });
            gaps.push((lx[j], gap));
            shift += gap;
        } else {
            return Err(unsupported(
                "torsional_spring",
                name,
                "a torsional spring has no bending or shear description for alignment".into(),
            ));
        }
    }
    Ok(PlacedStations { lx, tube, gaps })
}

/// The alignment model of a coupling between two stations.
fn coupling_kind(cp: &CouplingSpec, name: &str) -> Result<CouplingKind, SpecChainError> {
    Ok(match &cp.kind {
        CouplingKindSpec::Fluid { .. } => CouplingKind::Fluid {
            driving_weight: 0.0,
            driven_weight: 0.0,
        },
        CouplingKindSpec::Gear { bending, .. }
        | CouplingKindSpec::Disc { bending, .. }
        | CouplingKindSpec::Elastomeric { bending, .. } => CouplingKind::Gear {
            bending_stiffness: bending.stiffness,
            mancuso: None,
        },
        CouplingKindSpec::Diaphragm { plate, .. } => CouplingKind::Gear {
            bending_stiffness: plate
                .bending_stiffness()
                .map_err(|e| unsupported("coupling", name, e.to_string()))?,
            mancuso: None,
        },
        CouplingKindSpec::Flange => unreachable!("a flange joins one station"),
    })
}

/// Ball bearings and bearings from ground to a station, as bearings at its line
/// coordinate, sorted along the line.
fn ground_bearings(spec: &ModelSpec, c: &SpecChain, lx: &[f64]) -> Vec<Bearing> {
    let station_of = |body: &str| c.bodies.iter().position(|bs| bs.iter().any(|b| b == body));
    let mut supports: Vec<(f64, Bearing)> = Vec::new();
    for b in &spec.ball_bearings {
        let (g, s) = (&b.parent, &b.child);
        let body = if g == GROUND {
            s
        } else if s == GROUND {
            g
        } else {
            continue;
        };
        if let Some(k) = station_of(body) {
            supports.push((lx[k], Bearing::rigid(&b.name, lx[k])));
        }
    }
    for b in &spec.bearings {
        let body = if b.parent == GROUND {
            &b.child
        } else if b.child == GROUND {
            &b.parent
        } else {
            continue;
        };
        if let Some(k) = station_of(body) {
            let mut br = Bearing::rigid(&b.name, lx[k]);
            br.stiffness = Some(b.radial_stiffness);
            supports.push((lx[k], br));
        }
    }
    supports.sort_by(|a, b| a.0.total_cmp(&b.0));
    supports.into_iter().map(|(_, b)| b).collect()
}
