//! The reference shaft line of `docs/reference-gearbox.md` ("Shaft line"), the reduction-gear paper, section 3.5.
//!
//! Hollow steel shaft, d_o = 0.60 m, d_i = 0.25 m, E = 210 GPa, G = 80.8 GPa,
//! rho = 7850 kg/m^3, from the flange at x = -1.0 m to the propeller at x = -110.0 m,
//! 436 Timoshenko elements of 0.25 m with rotary inertia (437 nodes, 2622 DOFs). Thrust
//! bearing TB at x = -3.0 (lateral + axial), line bearings B1..B10 (lateral), propeller
//! 30 000 kg, polar 95 000 kg m^2, diametral 50 000 kg m^2 at x = -110.0, gravity 9.81 m/s^2
//! along -z. Interfaces: flange, propeller, TB, B1..B10 (13 x 6 = 78 constraint modes).

use crate::analyses::alignment::{Bearing, ShaftLine};
use crate::fe::beam::ShearModel;
use crate::fe::craig_bampton::{ModeSelection, ReductionOptions};
use crate::fe::error::FeResult;
use crate::fe::material::Material;
use crate::fe::mesh::{Segment, ShaftLineSpec};
use crate::fe::model::{BeamModel, DofMask, NodeRef};
use crate::fe::reduced::ReducedModel;

/// Line-bearing stations B1..B10 (m).
pub const BEARING_X: [f64; 10] = [
    -12.0, -22.0, -33.0, -43.5, -54.5, -65.0, -76.0, -86.0, -97.0, -107.5,
];
/// Thrust-bearing station (m).
pub const THRUST_BEARING_X: f64 = -3.0;
/// Flange station (m).
pub const FLANGE_X: f64 = -1.0;
/// Propeller station (m).
pub const PROPELLER_X: f64 = -110.0;
/// Propeller mass (kg), polar and diametral inertia (kg m^2), entrained water included.
pub const PROPELLER: (f64, f64, f64) = (30_000.0, 95_000.0, 50_000.0);
/// Interface node names in reduced-coordinate order: flange, propeller, TB, B1..B10.
pub const INTERFACE_NODES: [&str; 13] = [
    "flange",
    "propeller",
    "TB",
    "B1",
    "B2",
    "B3",
    "B4",
    "B5",
    "B6",
    "B7",
    "B8",
    "B9",
    "B10",
];
/// Names of the 11 bearings (TB first).
pub const BEARINGS: [&str; 11] = [
    "TB", "B1", "B2", "B3", "B4", "B5", "B6", "B7", "B8", "B9", "B10",
];
/// Default fixed-interface cut-off (Hz). The paper gives no frequency range; 250 Hz is 5x
/// a highest frequency of interest of 50 Hz (suspended-gearbox modes, blade-rate
/// harmonics at 140 rpm). It is set by the axial and torsional fixed-interface modes of the
/// 9-11 m spans (146-260 Hz): below them a span's axial/torsional inertia is represented
/// only statically, which costs 0.4-1.6 % on the line's axial and torsional modes at
/// 15-32 Hz. Measured (tests/fe_reference_line.rs): every supported-line mode below 50 Hz
/// within 0.1 % of the full FE model.
pub const DEFAULT_CUTOFF_HZ: f64 = 250.0;

/// The line description (stations, section, element length, named points).
pub fn shaft_line_spec() -> ShaftLineSpec {
    let mut points = vec![
        ("flange".to_string(), FLANGE_X),
        ("TB".to_string(), THRUST_BEARING_X),
        ("propeller".to_string(), PROPELLER_X),
    ];
    points.extend(
        BEARING_X
            .iter()
            .enumerate()
            .map(|(i, &x)| (format!("B{}", i + 1), x)),
    );
    ShaftLineSpec {
        x_start: FLANGE_X,
        segments: vec![Segment {
            x_end: PROPELLER_X,
            outer: 0.60,
            inner: 0.25,
        }],
        material: Material::steel(),
        max_element_length: 0.25,
        points,
        shear: ShearModel::Timoshenko,
        rotary_inertia: true,
    }
}

/// The free-free reference line (no supports): beams, propeller, gravity along -z.
/// Nodes run from the flange (node 0, x = -1) to the propeller (node 436, x = -110).
pub fn shaft_line() -> BeamModel {
    build().expect("the reference line is constant data and meshes without error")
}

fn build() -> FeResult<BeamModel> {
    let mut model = shaft_line_spec().mesh()?;
    let (m, ip, id) = PROPELLER;
    model.add_point_mass("propeller", m, ip, id)?;
    model.gravity = [0.0, 0.0, -9.81];
    Ok(model)
}

/// Interface nodes for the Craig-Bampton reduction, in [`INTERFACE_NODES`] order.
pub fn interface_nodes() -> Vec<NodeRef> {
    INTERFACE_NODES.iter().map(|&s| NodeRef::from(s)).collect()
}

/// Adds the supports of the line alone: TB lateral + axial, B1..B10 lateral (infinitely
/// stiff, paper s. 3.5), and the torsion at the flange (the gearbox holds the spin angle in
/// a static analysis). The flange is otherwise free: in the train it hangs on the gearbox.
pub fn add_supports(model: &mut BeamModel) -> FeResult<()> {
    model.fix("TB", DofMask::LATERAL.union(DofMask::AXIAL))?;
    for i in 1..=10 {
        model.fix(format!("B{i}").as_str(), DofMask::LATERAL)?;
    }
    model.fix("flange", DofMask::TORSION)
}

/// The reference line with the supports of [`add_supports`].
pub fn supported_line() -> BeamModel {
    let mut m = shaft_line();
    add_supports(&mut m).expect("the reference line has every bearing node");
    m
}

/// The paper's reduction: 12 fixed-interface modes (78 + 12 = 90 coordinates). A
/// cluster split is reported, not closed.
pub fn paper_options() -> ReductionOptions {
    ReductionOptions {
        selection: ModeSelection::Count(12),
        ..Default::default()
    }
}

/// The default reduction: every fixed-interface mode below [`DEFAULT_CUTOFF_HZ`], clusters
/// closed, plus the three acceleration correction vectors (exact static sag under gravity).
pub fn default_options() -> ReductionOptions {
    ReductionOptions {
        selection: ModeSelection::CutoffHz(DEFAULT_CUTOFF_HZ),
        gravity_correction: true,
        ..Default::default()
    }
}

/// Reduced coordinates fixed by the supports of [`add_supports`] (for a Craig-Bampton
/// basis of the line reduced on [`interface_nodes`]).
pub fn support_coordinates(reduced: &ReducedModel) -> FeResult<Vec<usize>> {
    let mut out = Vec::new();
    let tb = reduced.interface_coordinates("TB")?;
    out.extend_from_slice(&tb[0..3]);
    for i in 1..=10 {
        let c = reduced.interface_coordinates(format!("B{i}").as_str())?;
        out.extend_from_slice(&c[1..3]);
    }
    out.push(reduced.interface_coordinates("flange")?[3]);
    Ok(out)
}

/// The reference shaft line for alignment ([`crate::analyses::alignment`]): hollow 0.60/0.25 m
/// steel from the flange (-1 m) to the propeller (-110 m), its bearings (the thrust bearing
/// and the ten line bearings, named and placed as in [`BEARINGS`]) rigid, the propeller's
/// weight (30 000 kg) at -110 m.
pub fn alignment_line() -> ShaftLine {
    let mut l = ShaftLine::new(FLANGE_X, Material::steel());
    l.segment(PROPELLER_X, 0.60, 0.25);
    // BEARINGS lists the thrust bearing first, then the line bearings of BEARING_X
    let stations = std::iter::once(THRUST_BEARING_X).chain(BEARING_X);
    for (name, x) in BEARINGS.iter().zip(stations) {
        l.bearings.push(Bearing::rigid(name, x));
    }
    l.weights
        .push(("propeller".into(), PROPELLER_X, PROPELLER.0 * 9.81));
    l
}
