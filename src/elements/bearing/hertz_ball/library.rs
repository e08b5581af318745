//! Library entries: the four bearings of the UUV shaft paper, Table 1 and the ISO 5753-1 radial
//! internal clearance of deep-groove ball bearings.

use super::{Arrangement, BallBearing, BallBearingGeometry, BearingError, Material};

/// ISO 5753-1 radial internal clearance groups for deep-groove ball bearings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Iso5753Group {
    /// Group 2 (C2), smaller than normal.
    C2,
    /// Group N ("Normal", written C0 in many catalogues and in the UUV shaft paper).
    Normal,
    /// Group 3 (C3), larger than normal.
    C3,
    /// Group 4 (C4).
    C4,
}

/// ISO 5753-1:2009, table of radial internal clearance of radial deep-groove ball bearings
/// with cylindrical bore (the same values are in the SKF and NSK catalogues), in um:
/// `(bore over, bore incl., [C2 min, C2 max, N min, N max, C3 min, C3 max, C4 min, C4 max])`.
const ISO5753_DEEP_GROOVE_UM: [(f64, f64, [f64; 8]); 11] = [
    (6.0, 10.0, [0.0, 7.0, 2.0, 13.0, 8.0, 23.0, 14.0, 29.0]),
    (10.0, 18.0, [0.0, 9.0, 3.0, 18.0, 11.0, 25.0, 18.0, 33.0]),
    (18.0, 24.0, [0.0, 10.0, 5.0, 20.0, 13.0, 28.0, 20.0, 36.0]),
    (24.0, 30.0, [1.0, 11.0, 5.0, 20.0, 13.0, 28.0, 23.0, 41.0]),
    (30.0, 40.0, [1.0, 11.0, 6.0, 20.0, 15.0, 33.0, 28.0, 46.0]),
    (40.0, 50.0, [1.0, 11.0, 6.0, 23.0, 18.0, 36.0, 30.0, 51.0]),
    (50.0, 65.0, [1.0, 15.0, 8.0, 28.0, 23.0, 43.0, 38.0, 61.0]),
    (65.0, 80.0, [1.0, 15.0, 10.0, 30.0, 25.0, 51.0, 46.0, 71.0]),
    (80.0, 100.0, [1.0, 18.0, 12.0, 36.0, 30.0, 58.0, 53.0, 84.0]),
    (
        100.0,
        120.0,
        [2.0, 20.0, 15.0, 41.0, 36.0, 66.0, 61.0, 97.0],
    ),
    (
        120.0,
        140.0,
        [2.0, 23.0, 18.0, 48.0, 41.0, 81.0, 71.0, 114.0],
    ),
];

/// `(min, max)` radial internal clearance (m) of a deep-groove ball bearing of bore `bore`
/// (m) in the given ISO 5753-1 group. Bores from 6 mm (exclusive) to 140 mm (inclusive).
///
/// ```
/// use driveline::elements::bearing::hertz_ball::{iso5753_deep_groove_clearance, Iso5753Group};
/// let (lo, hi) = iso5753_deep_groove_clearance(0.060, Iso5753Group::Normal).unwrap();
/// assert!((lo - 8e-6).abs() < 1e-12 && (hi - 28e-6).abs() < 1e-12);
/// ```
pub fn iso5753_deep_groove_clearance(
    bore: f64,
    group: Iso5753Group,
) -> Result<(f64, f64), BearingError> {
    let mm = bore * 1e3;
    let col = match group {
        Iso5753Group::C2 => 0,
        Iso5753Group::Normal => 2,
        Iso5753Group::C3 => 4,
        Iso5753Group::C4 => 6,
    };
    ISO5753_DEEP_GROOVE_UM
        .iter()
        // the standard's ranges are "over .. incl."; a small tolerance absorbs mm -> m -> mm
        .find(|(over, incl, _)| mm > *over + 1e-9 && mm <= *incl + 1e-9)
        .map(|(_, _, v)| (v[col] * 1e-6, v[col + 1] * 1e-6))
        .ok_or_else(|| BearingError::InvalidGeometry {
            what: "bore",
            why: format!("{mm} mm is outside the tabulated 6 to 140 mm"),
        })
}

/// The UUV shaft paper Table 1 (mm) with the assumed bores of `docs/reference-uuv.md` (mm):
/// `(pitch dia, balls, ball dia, r_i, r_o, bore)`.
const TABLE1: [(f64, usize, f64, f64, f64, f64); 4] = [
    (102.500, 18, 10.319, 5.260, 5.370, 85.0),
    (69.014, 20, 5.820, 3.026, 3.085, 60.0),
    (51.510, 20, 4.236, 2.203, 2.245, 45.0),
    (57.511, 22, 4.253, 2.211, 2.254, 50.0),
];

impl BallBearing {
    /// Bearing `#n` (1 to 4) of the UUV shaft paper, Table 1: deep-groove, steel balls and rings
    /// ([`Material::STEEL`], E = 210 GPa, nu = 0.3), clearance "C0" = ISO 5753-1 group N
    /// taken at the middle of its range for the bore of `docs/reference-uuv.md`:
    /// #1 bore 85 mm: 12-36 um -> 24 um; #2 60 mm: 8-28 um -> 18 um;
    /// #3 45 mm: 6-23 um -> 14.5 um; #4 50 mm (range "over 40 incl. 50"): 6-23 um -> 14.5 um.
    pub fn uuv_table1(n: usize) -> Result<Self, BearingError> {
        let &(dm, z, d, ri, ro, bore) = TABLE1
            .get(n.wrapping_sub(1))
            .ok_or(BearingError::UnknownEntry(n))?;
        let (lo, hi) = iso5753_deep_groove_clearance(bore * 1e-3, Iso5753Group::Normal)?;
        BallBearing::new(BallBearingGeometry {
            pitch_diameter: dm * 1e-3,
            ball_count: z,
            ball_diameter: d * 1e-3,
            inner_groove_radius: ri * 1e-3,
            outer_groove_radius: ro * 1e-3,
            arrangement: Arrangement::DeepGroove {
                radial_clearance: 0.5 * (lo + hi),
            },
            ball_material: Material::STEEL,
            ring_material: Material::STEEL,
        })
    }

    /// The bore (m) assumed for the UUV shaft paper, Table 1 bearing `#n` (`docs/reference-uuv.md`).
    pub fn uuv_table1_bore(n: usize) -> Result<f64, BearingError> {
        TABLE1
            .get(n.wrapping_sub(1))
            .map(|t| t.5 * 1e-3)
            .ok_or(BearingError::UnknownEntry(n))
    }
}
