//! Building gear meshes, quill shafts and flexible bodies from their specs.

use super::build::{Frames, attach_at};
use super::validate::invalid;
use super::*;
use crate::elements::beam::QuillShaft;
use crate::elements::flexible_joint::{CoordinateSupport, FlexibleJoint, InterfaceLink};
use crate::elements::gear_mesh::{Flanks, GearMesh, Helix, MeshHarmonic, critical_damping};
use crate::elements::superelement::Superelement;
use crate::fe;
use crate::fe::{Material, ReducedModel, Section, ShearModel};
use crate::model::ModelBuilder;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

type R = Result<(), SpecError>;

/// Point of `body`'s spin axis (its link frame's x axis through its centre of mass) in the
/// plane through `plane` normal to `axis`.
fn on_axis(fr: &Frames, body: &str, plane: &Vector3<f64>, axis: &Vector3<f64>) -> Vector3<f64> {
    let c = fr.com(body);
    c + axis * (plane - c).dot(axis)
}

/// The element's tooth form of `g` (hand +1 for a right-hand pinion).
fn helix(g: &GearMeshSpec) -> Helix {
    match g.helix {
        HelixSpec::Spur => Helix::Spur,
        HelixSpec::Single { helix_angle, hand } => Helix::Single {
            helix_angle,
            hand: match hand {
                HandSpec::Right => 1.0,
                HandSpec::Left => -1.0,
            },
        },
        HelixSpec::Double { helix_angle } => Helix::Double { helix_angle },
    }
}

/// The flanks that carry load; `driving_pinion` from the pinion's initial spin about
/// `axis`.
fn flanks(spec: &ModelSpec, g: &GearMeshSpec, axis: &Vector3<f64>) -> Result<Flanks, SpecError> {
    Ok(match g.flanks {
        FlanksSpec::Both => Flanks::Both,
        FlanksSpec::Positive => Flanks::Positive,
        FlanksSpec::Negative => Flanks::Negative,
        FlanksSpec::DrivingPinion => {
            let w = spec
                .bodies
                .iter()
                .find(|bd| bd.name == g.pinion)
                .map(|bd| Vector3::from(bd.angular_velocity).dot(axis))
                .unwrap_or(0.0);
            if w > 0.0 {
                Flanks::Positive
            } else if w < 0.0 {
                Flanks::Negative
            } else {
                return Err(invalid(
                    "gear_mesh",
                    &g.name,
                    "loaded_flank=\"driving_pinion\" needs the pinion's initial spin speed".into(),
                ));
            }
        }
    })
}

/// A gear mesh: markers on the pinion and gear axes in the mesh plane (the spec's frame
/// origin), a carrier marker at that frame; the frame's x axis is the spin axis.
pub(super) fn gear_mesh(
    b: &mut ModelBuilder,
    fr: &Frames,
    spec: &ModelSpec,
    g: &GearMeshSpec,
) -> R {
    let frame = fr.frame(&g.carrier, &g.origin);
    let axis = frame.rotation * Vector3::x();
    let plane = frame.translation.vector;
    let pose = |p: Vector3<f64>| Isometry3::from_parts(Translation3::from(p), frame.rotation);
    let pm = attach_at(
        b,
        &g.name,
        &g.pinion,
        &pose(on_axis(fr, &g.pinion, &plane, &axis)),
    );
    let gm = attach_at(
        b,
        &g.name,
        &g.gear,
        &pose(on_axis(fr, &g.gear, &plane, &axis)),
    );
    let cm = attach_at(b, &g.name, &g.carrier, &frame);
    let helix = helix(g);
    let mut m = GearMesh::new(&g.name, &pm, &gm, &cm, g.pinion_radius, g.gear_radius);
    if g.kind == MeshKind::Internal {
        m = m.internal();
    }
    m = match g.pressure_angle {
        PressureAngleSpec::Transverse(a) => m.pressure_angle(a).helix(helix),
        PressureAngleSpec::Normal(a) => m.normal_pressure_angle(a, helix),
    };
    m = match &g.stiffness {
        MeshStiffnessSpec::Torsional(k) => m.torsional_stiffness(*k),
        MeshStiffnessSpec::LineOfAction(k) => m.line_of_action_stiffness(*k),
        MeshStiffnessSpec::Iso6336(i) => {
            let pair = g.iso_pair(i);
            let s = pair
                .mesh_stiffness()
                .map_err(|e| invalid("gear_mesh", &g.name, format!("ISO 6336 stiffness: {e}")))?;
            m.line_of_action_stiffness(s.line_of_action_stiffness)
        }
    };
    let (rb1, rb2) = m.base_radii();
    m = match g.damping {
        MeshDampingSpec::Torsional(d) => m.torsional_damping(d),
        MeshDampingSpec::LineOfAction(c) => m.line_of_action_damping(c),
        MeshDampingSpec::Ratio(z) => {
            let j1 = fr.inertia_about(&g.pinion, &axis);
            let j2 = fr.inertia_about(&g.gear, &axis);
            let c = z * critical_damping(m.stiffness(), rb1, j1, rb2, j2);
            m.line_of_action_damping(c)
        }
    };
    m = m.backlash(g.backlash);
    m = m.flanks(flanks(spec, g, &axis)?);
    let z = g.pinion_tooth_count().unwrap_or(0);
    let h = |v: &[HarmonicSpec], scale: f64| -> Vec<MeshHarmonic> {
        v.iter()
            .map(|h| MeshHarmonic {
                order: h.order,
                amplitude: h.amplitude * scale,
                phase: h.phase,
            })
            .collect()
    };
    if !g.stiffness_harmonics.is_empty() {
        m = m.stiffness_variation(z, h(&g.stiffness_harmonics, 1.0));
    }
    if !g.te_harmonics.is_empty() {
        // the spec gives static TE in rad referred to the pinion; the element in m along
        // the line of action
        m = m.static_transmission_error(z, h(&g.te_harmonics, rb1));
    }
    b.add_connector(m);
    Ok(())
}

/// A quill shaft: end A at the spec's frame on the parent, end B `length` along its x axis
/// on the child.
pub(super) fn quill_shaft(b: &mut ModelBuilder, fr: &Frames, q: &QuillShaftSpec) -> R {
    let bad = |e: fe::FeError| invalid("quill_shaft", &q.name, e.to_string());
    let a = fr.frame(&q.parent, &q.origin);
    let end = Isometry3::from_parts(
        Translation3::from(a.translation.vector + a.rotation * Vector3::x() * q.length),
        a.rotation,
    );
    let ma = attach_at(b, &q.name, &q.parent, &a);
    let mb = attach_at(b, &q.name, &q.child, &end);
    let section = if q.inner_diameter > 0.0 {
        Section::hollow_circle(q.outer_diameter, q.inner_diameter)
    } else {
        Section::solid_circle(q.outer_diameter)
    }
    .map_err(bad)?;
    let material = Material::new(q.youngs_modulus, q.shear_modulus, q.density).map_err(bad)?;
    b.add_connector(QuillShaft::new(
        &q.name,
        &ma,
        &mb,
        q.length,
        section,
        material,
        ShearModel::Timoshenko,
        q.damping_time,
    ));
    Ok(())
}

/// Unique stations (1e-9 m) of the flexible body's interfaces and supports, in order of
/// first appearance, each a node named `s<i>`.
fn stations(f: &FlexibleBodySpec) -> Vec<f64> {
    let mut v: Vec<f64> = Vec::new();
    for x in f
        .interfaces
        .iter()
        .map(|i| i.station)
        .chain(f.supports.iter().map(|s| s.station))
    {
        if !v.iter().any(|y| (y - x).abs() <= 1e-9 * (1.0 + x.abs())) {
            v.push(x);
        }
    }
    v
}

fn station_index(st: &[f64], x: f64) -> usize {
    st.iter()
        .position(|y| (y - x).abs() <= 1e-9 * (1.0 + x.abs()))
        .unwrap_or(0)
}

/// Direction of the line along global x (+1 or -1): the FE model and the interface joints
/// use global axes with the shaft along x, so the line's origin may only turn it end for end
/// (e.g. `rpy = 0 0 pi` for a line running aft towards -x).
fn line_direction(f: &FlexibleBodySpec) -> Result<f64, SpecError> {
    let ax = f.origin.rotation() * Vector3::x();
    if (ax - Vector3::x()).norm() < 1e-9 {
        Ok(1.0)
    } else if (ax + Vector3::x()).norm() < 1e-9 {
        Ok(-1.0)
    } else {
        Err(invalid(
            "flexible_body",
            &f.name,
            "a flexible body's line must run along the global x axis (its origin may only reverse it)".into(),
        ))
    }
}

/// The FE system of a flexible body (meshed beam line or imported matrices), with the
/// stations of [`stations`] as nodes named `s<i>`.
fn fe_system(
    spec: &ModelSpec,
    f: &FlexibleBodySpec,
    st: &[f64],
) -> Result<fe::FeSystem, SpecError> {
    let o = f.origin.xyz;
    let dir = line_direction(f)?;
    let gx = |s: f64| o[0] + dir * s;
    match &f.model {
        FlexModelSpec::BeamLine {
            segments,
            point_masses,
        } => beam_line_system(spec, f, st, segments, point_masses, &gx),
        FlexModelSpec::Imported {
            mass_file,
            stiffness_file,
            nodes,
        } => imported_system(spec, f, st, (mass_file, stiffness_file), nodes, &gx),
    }
}

/// The FE system of a beam line: meshed with the stations (and the point masses') nodes,
/// one material, the point masses added; `gx` maps a station to global x.
fn beam_line_system(
    spec: &ModelSpec,
    f: &FlexibleBodySpec,
    st: &[f64],
    segments: &[SegmentSpec],
    point_masses: &[PointMassSpec],
    gx: &dyn Fn(f64) -> f64,
) -> Result<fe::FeSystem, SpecError> {
    let bad = |e: fe::FeError| invalid("flexible_body", &f.name, e.to_string());
    let s0 = &segments[0];
    if segments.iter().any(|s| {
        s.youngs_modulus != s0.youngs_modulus
            || s.shear_modulus != s0.shear_modulus
            || s.density != s0.density
    }) {
        return Err(invalid(
            "flexible_body",
            &f.name,
            "all segments of a line must share one material".into(),
        ));
    }
    let max_len = segments
        .iter()
        .map(|s| s.max_element_length)
        .fold(f64::INFINITY, f64::min);
    let mut points: Vec<(String, f64)> = st
        .iter()
        .enumerate()
        .map(|(i, &x)| (format!("s{i}"), gx(x)))
        .collect();
    // a point mass at an interface or support station shares that station's node
    let on_station = |x: f64| {
        st.iter()
            .position(|y| (y - x).abs() <= 1e-9 * (1.0 + x.abs()))
    };
    let mass_node: Vec<String> = point_masses
        .iter()
        .map(|p| match on_station(p.station) {
            Some(i) => format!("s{i}"),
            None => p.name.clone(),
        })
        .collect();
    for (p, node) in point_masses.iter().zip(&mass_node) {
        if !points.iter().any(|(n, _)| n == node) {
            points.push((node.clone(), gx(p.station)));
        }
    }
    let line = fe::ShaftLineSpec {
        x_start: gx(s0.x_start),
        segments: segments
            .iter()
            .map(|s| fe::Segment {
                x_end: gx(s.x_end),
                outer: s.outer_diameter,
                inner: s.inner_diameter,
            })
            .collect(),
        material: Material::new(s0.youngs_modulus, s0.shear_modulus, s0.density).map_err(bad)?,
        max_element_length: max_len,
        points,
        shear: ShearModel::Timoshenko,
        rotary_inertia: true,
    };
    let mut model = line.mesh().map_err(bad)?;
    for (p, node) in point_masses.iter().zip(&mass_node) {
        model
            .add_point_mass(node.as_str(), p.mass, p.polar_inertia, p.diametral_inertia)
            .map_err(bad)?;
    }
    model.gravity = spec.gravity;
    model.assemble().map_err(bad)
}

/// The FE system of imported Matrix Market matrices with their node map (every matrix row
/// on a listed node's DOF); `gx` maps a station to global x.
fn imported_system(
    spec: &ModelSpec,
    f: &FlexibleBodySpec,
    st: &[f64],
    (mass_file, stiffness_file): (&str, &str),
    nodes: &[FeNodeSpec],
    gx: &dyn Fn(f64) -> f64,
) -> Result<fe::FeSystem, SpecError> {
    let bad = |e: fe::FeError| invalid("flexible_body", &f.name, e.to_string());
    let o = f.origin.xyz;
    let read = |file: &str| {
        let text = spec
            .assets
            .text(file)
            .map_err(|e| invalid("flexible_body", &f.name, e.to_string()))?;
        fe::matrix_market::parse_matrix(&text, std::path::Path::new(file))
            .and_then(|m| m.to_sparse())
            .map_err(bad)
    };
    let k = read(stiffness_file)?;
    let m = read(mass_file)?;
    let n = k.nrows();
    let mut dofs = vec![None; n];
    let mut fe_nodes = Vec::new();
    for (i, nd) in nodes.iter().enumerate() {
        let name = if st
            .iter()
            .any(|x| (x - nd.station).abs() <= 1e-9 * (1.0 + x.abs()))
        {
            Some(format!("s{}", station_index(st, nd.station)))
        } else {
            None
        };
        fe_nodes.push(fe::system::FeNode {
            id: i as i64,
            name,
            position: Some([gx(nd.station), o[1], o[2]]),
        });
        for d in 0..6 {
            let row = nd.first_dof + d;
            if row >= n {
                return Err(invalid(
                    "flexible_body",
                    &f.name,
                    format!(
                        "node at station {} has DOF {row} beyond the {n} matrix rows",
                        nd.station
                    ),
                ));
            }
            dofs[row] = Some(fe::system::DofId {
                node: i,
                dof: d as u8,
            });
        }
    }
    let dofs: Vec<_> = dofs
        .into_iter()
        .enumerate()
        .map(|(r, d)| {
            d.ok_or_else(|| {
                invalid(
                    "flexible_body",
                    &f.name,
                    format!("matrix row {r} belongs to no listed node"),
                )
            })
        })
        .collect::<Result<_, _>>()?;
    let mut sys = fe::FeSystem::from_parts(
        k,
        m,
        None,
        fe_nodes,
        dofs,
        vec![false; n],
        [0.0; 3],
        Vec::new(),
    )
    .map_err(bad)?;
    sys.set_gravity(spec.gravity).map_err(bad)?;
    Ok(sys)
}

/// Reduced flexible bodies, by the inputs that determine them (the line's spec, gravity,
/// and the assets it reads): a spec compiled again (its rest model for chocked preloads,
/// a study's next design, a sweep point) reuses the reduction of an unchanged line instead
/// of redoing the FE assembly and the Craig-Bampton reduction. Bounded: the oldest entry
/// goes first.
static REDUCED: std::sync::Mutex<Vec<(String, std::sync::Arc<ReducedModel>)>> =
    std::sync::Mutex::new(Vec::new());
const REDUCED_CAPACITY: usize = 8;

/// The Craig-Bampton reduction of flexible body `f` on its stations `st` (named `names`),
/// from the cache when the same line was reduced before.
fn reduced_line(
    spec: &ModelSpec,
    f: &FlexibleBodySpec,
    st: &[f64],
    names: &[String],
) -> Result<std::sync::Arc<ReducedModel>, SpecError> {
    // the bit patterns of every input number are in the Debug form (shortest round trip)
    let mut key = format!("{f:?}|{:?}|{}", spec.gravity, spec.assets.key());
    if let FlexModelSpec::Imported {
        mass_file,
        stiffness_file,
        ..
    } = &f.model
    {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for file in [mass_file, stiffness_file] {
            spec.assets.text(file).ok().hash(&mut h);
        }
        key += &format!("|{:x}", h.finish());
    }
    if let Ok(cache) = REDUCED.lock()
        && let Some((_, r)) = cache.iter().find(|(k, _)| *k == key)
    {
        return Ok(r.clone());
    }
    let sys = fe_system(spec, f, st)?;
    let nodes: Vec<fe::NodeRef> = names
        .iter()
        .map(|n| fe::NodeRef::from(n.as_str()))
        .collect();
    let opts = fe::ReductionOptions {
        selection: match f.modes {
            ModeSelection::Count(n) => fe::ModeSelection::Count(n),
            ModeSelection::Cutoff(hz) => fe::ModeSelection::CutoffHz(hz),
        },
        // with a cut-off the static correction vectors make the static sag exact; a count
        // keeps the paper's exact number of coordinates
        gravity_correction: matches!(f.modes, ModeSelection::Cutoff(_)),
        damping: if f.modal_damping > 0.0 {
            fe::Damping::Modal(f.modal_damping)
        } else {
            fe::Damping::None
        },
        ..Default::default()
    };
    let red = std::sync::Arc::new(
        fe::reduce(&sys, &nodes, &opts)
            .map_err(|e| invalid("flexible_body", &f.name, e.to_string()))?,
    );
    if let Ok(mut cache) = REDUCED.lock() {
        if cache.len() >= REDUCED_CAPACITY {
            cache.remove(0);
        }
        cache.push((key, red.clone()));
    }
    Ok(red)
}

/// A flexible body: its FE model reduced (Craig-Bampton) on the interface and support
/// stations, a linear node with the reduced coordinates, the superelement, its interface
/// joints and its bearing supports. The line spins with the body of its first interface.
pub(super) fn flexible_body(
    b: &mut ModelBuilder,
    spec: &ModelSpec,
    f: &FlexibleBodySpec,
    at_rest: bool,
) -> R {
    let dir = line_direction(f)?;
    let st = stations(f);
    let names: Vec<String> = (0..st.len()).map(|i| format!("s{i}")).collect();
    let red = reduced_line(spec, f, &st, &names)?;
    let coords = |x: f64| -> Vec<usize> {
        red.interface_coordinates(names[station_index(&st, x)].as_str())
            .map(|c| c.to_vec())
            .unwrap_or_default()
    };
    let spin_coordinate = f.interfaces.first().map(|i| coords(i.station)[3]);
    let w = match (f.interfaces.first(), at_rest) {
        (Some(i), false) => spec
            .bodies
            .iter()
            .find(|bd| bd.name == i.body)
            .map(|bd| bd.angular_velocity[0])
            .unwrap_or(0.0),
        _ => 0.0,
    };
    let mut v0 = vec![0.0; red.n()];
    for &x in &st {
        v0[coords(x)[3]] = w;
    }
    b.add_linear_node(&f.name, vec![0.0; red.n()], v0);
    b.add_element(Box::new(Superelement::new(
        &f.name,
        &f.name,
        &red,
        spin_coordinate,
    )));
    let o = Vector3::from(f.origin.xyz);
    for i in &f.interfaces {
        let p = o + Vector3::x() * (dir * i.station);
        let pose = Isometry3::from_parts(Translation3::from(p), UnitQuaternion::identity());
        let m = attach_at(b, &i.name, &i.body, &pose);
        let link = match &i.connection {
            InterfaceConnection::Fixed => InterfaceLink::Fixed,
            InterfaceConnection::Bushing { stiffness, damping } => InterfaceLink::Bushing {
                stiffness: *stiffness,
                damping: *damping,
            },
        };
        b.add_connector(
            FlexibleJoint::new(&i.name, &m, &f.name, coords(i.station)[0]).with_link(link),
        );
    }
    for s in &f.supports {
        let c = coords(s.station);
        let (first, count) = match s.kind {
            SupportKind::Lateral => (c[1], 2),
            SupportKind::LateralAxial => (c[0], 3),
        };
        b.add_connector(CoordinateSupport::new(&s.name, &f.name, first, count));
    }
    Ok(())
}

/// The Craig-Bampton reduction flexible body `f` of `spec` compiles to (the same one, from
/// the cache), and the line's direction along global x (+1 or -1): what mode-shape
/// recovery (`u = Psi q`) needs. Its FE node positions are global (m).
pub fn flexible_body_reduction(
    spec: &ModelSpec,
    f: &FlexibleBodySpec,
) -> Result<(std::sync::Arc<ReducedModel>, f64), SpecError> {
    let st = stations(f);
    let names: Vec<String> = (0..st.len()).map(|i| format!("s{i}")).collect();
    Ok((reduced_line(spec, f, &st, &names)?, line_direction(f)?))
}

/// Mass (kg) of each flexible body of `spec`, by name: `u^T M u` of its FE model before
/// reduction (beams and point masses) for a unit translation field `u`, so imported
/// matrices are weighed the same way as meshed lines.
pub fn flexible_body_masses(spec: &ModelSpec) -> Result<Vec<(String, f64)>, SpecError> {
    spec.flexible_bodies
        .iter()
        .map(|f| {
            let sys = fe_system(spec, f, &stations(f))?;
            let u = sys.translation_field([1.0, 0.0, 0.0]);
            let mu = sys.load_of_acceleration([1.0, 0.0, 0.0]);
            Ok((f.name.clone(), u.iter().zip(&mu).map(|(a, b)| a * b).sum()))
        })
        .collect()
}
