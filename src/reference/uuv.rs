//! The reference UUV propulsion shaft of `docs/reference-uuv.md` (the UUV shaft paper): drive shaft,
//! flexible coupling with two hubs, stern shaft, clamped at bearing #1 for vibration.
//! Every number below is the reference document's; the studies built on it are in
//! [`super::uuv_study`] and [`super::uuv_sweep`].
//!
//! ```
//! use driveline::reference::uuv;
//! let m = uuv::mass_properties();
//! // shafts 10.6 kg plus two hubs of about 0.8 and 1.1 kg
//! assert!(m.total_mass > 11.0 && m.total_mass < 14.0);
//! // the exact torsional chain (transfer matrices) at k = 300 N m/deg
//! let chain = uuv::torsional_chain(uuv::stiffness_from_nm_per_deg(300.0), None);
//! assert_eq!(chain.motion, driveline::analyses::tmm::Motion::Torsional);
//! ```

use crate::analyses::tmm::{Boundary, C64, Chain, Field, Point, Spring};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Shear modulus of the shaft steel (Pa), *assumed* in `docs/reference-uuv.md`.
pub const SHEAR_MODULUS: f64 = 80.8e9;
/// Young's modulus (Pa).
pub const YOUNGS_MODULUS: f64 = 210e9;
/// Density (kg/m^3).
pub const DENSITY: f64 = 7850.0;
/// Centre of bearing #1, where the speed is prescribed (clamped for vibration), X (m).
pub const CLAMP_X: f64 = 0.015;
/// Drive hub node (end of the drive shaft), X (m).
pub const DRIVE_HUB_X: f64 = 0.167;
/// Stern hub node (start of the stern shaft), X (m).
pub const STERN_HUB_X: f64 = 0.187;
/// Stern-shaft end where the load torque acts, X (m).
pub const END_X: f64 = 0.434;
/// Bearing centres #1..#4, X (m).
pub const BEARING_X: [f64; 4] = [0.015, 0.132, 0.222, 0.389];
/// Coupling stiffnesses of the study, N m/deg (the UUV shaft paper, Table 2 and Fig. 8).
pub const STIFFNESS_NM_PER_DEG: [f64; 9] = [
    200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0, 900.0, 1000.0,
];
/// Speeds of the study, rpm (the UUV shaft paper, Figs. 9-11).
pub const SPEEDS_RPM: [f64; 9] = [
    12_000.0, 18_000.0, 24_000.0, 30_000.0, 36_000.0, 42_000.0, 48_000.0, 54_000.0, 60_000.0,
];
/// The UUV shaft paper Table 2: (k N m/deg, first natural frequency Hz).
pub const TABLE2: [(f64, f64); 8] = [
    (300.0, 335.0),
    (400.0, 385.0),
    (500.0, 430.0),
    (600.0, 470.0),
    (700.0, 503.0),
    (800.0, 537.0),
    (900.0, 568.0),
    (1000.0, 594.0),
];
/// Modal damping ratio of the forced-response definition.
pub const MODAL_DAMPING: f64 = 0.02;
/// Ripple torque amplitude (N m).
pub const RIPPLE_TORQUE: f64 = 1.0;
/// The assumed coupling stiffnesses of the 6-DOF model: radial (N/m), axial (N/m),
/// bending (N m/rad).
pub const COUPLING_OTHER_STIFFNESS: (f64, f64, f64) = (1.0e6, 2.0e5, 2.0e3);

/// N m/deg (the seed's unit, at this edge only) to N m/rad: `k * 180 / pi`.
pub fn stiffness_from_nm_per_deg(k: f64) -> f64 {
    k * 180.0 / PI
}

/// Which shaft a segment belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Shaft {
    /// drive (motor) shaft, X 0 to 0.167 m
    Drive,
    /// stern (propeller) shaft, X 0.187 to 0.434 m
    Stern,
}

/// A solid segment of constant diameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// name in `docs/reference-uuv.md` (D1..D3, S1..S4)
    pub name: &'static str,
    /// shaft
    pub shaft: Shaft,
    /// start X (m)
    pub x_from: f64,
    /// end X (m)
    pub x_to: f64,
    /// diameter (m)
    pub diameter: f64,
}

impl Segment {
    /// Length (m).
    pub fn length(&self) -> f64 {
        self.x_to - self.x_from
    }
    /// Polar second moment `pi d^4 / 32` (m^4).
    pub fn polar_moment(&self) -> f64 {
        PI * self.diameter.powi(4) / 32.0
    }
    /// Mass (kg).
    pub fn mass(&self) -> f64 {
        DENSITY * PI * self.diameter * self.diameter / 4.0 * self.length()
    }
    /// Polar mass moment of inertia `rho Ip L` (kg m^2).
    pub fn polar_inertia(&self) -> f64 {
        DENSITY * self.polar_moment() * self.length()
    }
}

/// The seven segments, in X order.
pub fn segments() -> [Segment; 7] {
    let s = |name, shaft, x_from, x_to, d_mm: f64| Segment {
        name,
        shaft,
        x_from,
        x_to,
        diameter: d_mm * 1e-3,
    };
    [
        s("D1", Shaft::Drive, 0.000, 0.030, 85.0),
        s("D2", Shaft::Drive, 0.030, 0.122, 75.0),
        s("D3", Shaft::Drive, 0.122, 0.167, 60.0),
        s("S1", Shaft::Stern, 0.187, 0.227, 45.0),
        s("S2", Shaft::Stern, 0.227, 0.374, 65.0),
        s("S3", Shaft::Stern, 0.374, 0.404, 50.0),
        s("S4", Shaft::Stern, 0.404, 0.434, 40.0),
    ]
}

/// Stations that must be nodes: segment ends, bearing centres, hub-seat ends (X, m).
pub fn breakpoints(shaft: Shaft) -> Vec<f64> {
    match shaft {
        Shaft::Drive => vec![0.0, 0.015, 0.030, 0.122, 0.132, 0.137, 0.167],
        Shaft::Stern => vec![0.187, 0.217, 0.222, 0.227, 0.374, 0.389, 0.404, 0.434],
    }
}

/// A coupling hub: steel annulus lumped as a rigid disk at its shaft's end node.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Hub {
    /// name
    pub name: &'static str,
    /// outer diameter (m)
    pub outer: f64,
    /// bore (m)
    pub bore: f64,
    /// length (m)
    pub length: f64,
    /// node where it is lumped, X (m)
    pub node_x: f64,
}

impl Hub {
    /// Mass `rho pi (D^2 - d^2) L / 4` (kg).
    pub fn mass(&self) -> f64 {
        DENSITY * PI * (self.outer.powi(2) - self.bore.powi(2)) * self.length / 4.0
    }
    /// Polar inertia `rho pi (D^4 - d^4) L / 32` (kg m^2).
    pub fn polar_inertia(&self) -> f64 {
        DENSITY * PI * (self.outer.powi(4) - self.bore.powi(4)) * self.length / 32.0
    }
}

/// The drive-side and stern-side hubs.
pub fn hubs() -> [Hub; 2] {
    [
        Hub {
            name: "drive hub",
            outer: 0.090,
            bore: 0.060,
            length: 0.030,
            node_x: DRIVE_HUB_X,
        },
        Hub {
            name: "stern hub",
            outer: 0.090,
            bore: 0.045,
            length: 0.030,
            node_x: STERN_HUB_X,
        },
    ]
}

/// Mass and polar inertia of one part.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PartMass {
    /// part name
    pub name: String,
    /// mass (kg)
    pub mass: f64,
    /// polar mass moment of inertia about X (kg m^2)
    pub polar_inertia: f64,
}

/// Masses and polar inertias of every part (`docs/reference-uuv.md`, "What a run must report").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MassReport {
    /// each segment
    pub segments: Vec<PartMass>,
    /// drive and stern shafts
    pub shafts: Vec<PartMass>,
    /// the two hubs
    pub hubs: Vec<PartMass>,
    /// total mass (kg)
    pub total_mass: f64,
    /// total polar inertia (kg m^2)
    pub total_polar_inertia: f64,
}

/// The mass report.
pub fn mass_properties() -> MassReport {
    let segs: Vec<PartMass> = segments()
        .iter()
        .map(|s| PartMass {
            name: s.name.to_string(),
            mass: s.mass(),
            polar_inertia: s.polar_inertia(),
        })
        .collect();
    let shaft = |sh: Shaft, name: &str| {
        let (m, j) = segments()
            .iter()
            .filter(|s| s.shaft == sh)
            .fold((0.0, 0.0), |(m, j), s| {
                (m + s.mass(), j + s.polar_inertia())
            });
        PartMass {
            name: name.into(),
            mass: m,
            polar_inertia: j,
        }
    };
    let shafts = vec![
        shaft(Shaft::Drive, "drive shaft"),
        shaft(Shaft::Stern, "stern shaft"),
    ];
    let hubs: Vec<PartMass> = hubs()
        .iter()
        .map(|h| PartMass {
            name: h.name.into(),
            mass: h.mass(),
            polar_inertia: h.polar_inertia(),
        })
        .collect();
    let all = shafts.iter().chain(hubs.iter());
    let (total_mass, total_polar_inertia) =
        all.fold((0.0, 0.0), |(m, j), p| (m + p.mass, j + p.polar_inertia));
    MassReport {
        segments: segs,
        shafts,
        hubs,
        total_mass,
        total_polar_inertia,
    }
}

fn shaft_field(seg: &Segment, length: f64) -> Field {
    Field::Shaft {
        length,
        gj: SHEAR_MODULUS * seg.polar_moment(),
        inertia_per_length: DENSITY * seg.polar_moment(),
    }
}

/// Fields of one shaft between its breakpoints.
fn shaft_fields(sh: Shaft) -> Vec<(f64, f64, Field)> {
    let b = breakpoints(sh);
    let segs = segments();
    b.windows(2)
        .map(|w| {
            let mid = 0.5 * (w[0] + w[1]);
            let seg = segs
                .iter()
                .find(|s| s.shaft == sh && mid > s.x_from && mid < s.x_to)
                .expect("every interval lies in a segment");
            (w[0], w[1], shaft_field(seg, w[1] - w[0]))
        })
        .collect()
}

/// The exact torsional chain (transfer matrices; every segment a uniform shaft): free at
/// X = 0, clamped at bearing #1 (a rigid support), hubs, the coupling spring `k` (N m/rad)
/// with optional viscous damping, the stern shaft, an optional harmonic torque (N m) at the
/// end. Named stations: `bearing1..4`, `drive_hub`, `stern_hub`, `end`.
pub fn torsional_chain(coupling_stiffness: f64, end_torque: Option<C64>) -> Chain {
    let [hd, hs] = hubs();
    let mut c = Chain::new(crate::analyses::tmm::Motion::Torsional, Boundary::Free);
    let name_at = |x: f64| -> Option<String> {
        BEARING_X
            .iter()
            .position(|&b| (b - x).abs() < 1e-12)
            .map(|i| format!("bearing{}", i + 1))
    };
    for (_, x1, f) in shaft_fields(Shaft::Drive) {
        c = c.field(f);
        if (x1 - CLAMP_X).abs() < 1e-12 {
            c = c.point(Point::Support { offset: 0.0 });
        }
        if let Some(n) = name_at(x1) {
            c = c.station(&n);
        }
    }
    c = c
        .point(Point::Inertia(hd.polar_inertia()))
        .station("drive_hub")
        .point(Point::Series(Spring::new(coupling_stiffness)))
        .point(Point::Inertia(hs.polar_inertia()))
        .station("stern_hub");
    for (_, x1, f) in shaft_fields(Shaft::Stern) {
        c = c.field(f);
        if let Some(n) = name_at(x1) {
            c = c.station(&n);
        }
    }
    if let Some(t) = end_torque {
        c = c.point(Point::Force(t));
    }
    c.station("end").end(Boundary::Free)
}

/// The torsional FE of `docs/reference-uuv.md` ("Torsional model"): 2-node elements (at most
/// `max_element_length` in every interval between breakpoints) with stiffness `G Ip / l`
/// and consistent mass `rho Ip l / 6 [[2, 1], [1, 2]]`, hub disks at the shaft end nodes,
/// the coupling spring between them, the node at bearing #1 removed (clamped). Nodes are
/// numbered in X order, so K and M are tridiagonal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TorsionalFe {
    /// X of every node (clamped node included), m
    pub x: Vec<f64>,
    /// index of the clamped node in `x`
    pub clamped: usize,
    /// diagonal of K over the free DOFs (node order, clamped node skipped)
    pub k_diag: Vec<f64>,
    /// sub-diagonal of K (entry i couples free DOFs i and i + 1)
    pub k_off: Vec<f64>,
    /// diagonal of M
    pub m_diag: Vec<f64>,
    /// sub-diagonal of M
    pub m_off: Vec<f64>,
    /// free-DOF index of the drive hub node (X = 0.167)
    pub drive_hub: usize,
    /// free-DOF index of the stern hub node (X = 0.187)
    pub stern_hub: usize,
    /// free-DOF index of the stern end (X = 0.434)
    pub end: usize,
}

/// Why the torsional FE model of the reference shaft cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TorsionalFeError {
    /// A size or stiffness is not a finite positive number.
    #[error("{quantity} must be finite and > 0, got {value}")]
    NotPositive {
        /// `"coupling stiffness"` (N m/rad) or `"element length"` (m).
        quantity: &'static str,
        /// The value given.
        value: f64,
    },
}

impl TorsionalFe {
    /// Build the model for coupling stiffness `k` (N m/rad) and element length bound (m).
    pub fn new(coupling_stiffness: f64, max_element_length: f64) -> Result<Self, TorsionalFeError> {
        for (quantity, value) in [
            ("coupling stiffness", coupling_stiffness),
            ("element length", max_element_length),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(TorsionalFeError::NotPositive { quantity, value });
            }
        }
        let mut x = Vec::new();
        // elements: (node a, node b, G Ip / l, rho Ip l / 6)
        let mut el = Vec::new();
        for sh in [Shaft::Drive, Shaft::Stern] {
            let first = x.len();
            x.push(breakpoints(sh)[0]);
            for (x0, x1, f) in shaft_fields(sh) {
                let Field::Shaft {
                    gj,
                    inertia_per_length,
                    ..
                } = f
                else {
                    unreachable!("torsional fields")
                };
                let n = (((x1 - x0) / max_element_length) * (1.0 - 1e-12))
                    .ceil()
                    .max(1.0) as usize;
                let l = (x1 - x0) / n as f64;
                for i in 1..=n {
                    let a = x.len() - 1;
                    x.push(if i == n { x1 } else { x0 + l * i as f64 });
                    el.push((a, a + 1, gj / l, inertia_per_length * l / 6.0));
                }
            }
            let _ = first;
        }
        let nn = x.len();
        let idx = |xv: f64| {
            x.iter()
                .position(|&v| (v - xv).abs() < 1e-12)
                .expect("breakpoint is a node")
        };
        let (clamped, dh, sh, en) = (idx(CLAMP_X), idx(DRIVE_HUB_X), idx(STERN_HUB_X), idx(END_X));
        let mut kd = vec![0.0; nn];
        let mut ko = vec![0.0; nn - 1];
        let mut md = vec![0.0; nn];
        let mut mo = vec![0.0; nn - 1];
        for &(a, b, k, m) in &el {
            kd[a] += k;
            kd[b] += k;
            ko[a] -= k;
            md[a] += 2.0 * m;
            md[b] += 2.0 * m;
            mo[a] += m;
        }
        let [hd, hs] = hubs();
        md[dh] += hd.polar_inertia();
        md[sh] += hs.polar_inertia();
        // the coupling spring joins the two adjacent hub nodes
        kd[dh] += coupling_stiffness;
        kd[sh] += coupling_stiffness;
        ko[dh] -= coupling_stiffness;
        // remove the clamped node: its couplings vanish, the rest stays tridiagonal
        let free = |i: usize| if i < clamped { i } else { i - 1 };
        let mut k_diag = Vec::with_capacity(nn - 1);
        let mut m_diag = Vec::with_capacity(nn - 1);
        let mut k_off = Vec::with_capacity(nn - 2);
        let mut m_off = Vec::with_capacity(nn - 2);
        for i in 0..nn {
            if i == clamped {
                continue;
            }
            k_diag.push(kd[i]);
            m_diag.push(md[i]);
        }
        for i in 0..nn - 1 {
            if i == clamped {
                continue;
            }
            if i + 1 == clamped {
                // free DOFs i and i + 2 become neighbours with no coupling
                k_off.push(0.0);
                m_off.push(0.0);
            } else {
                k_off.push(ko[i]);
                m_off.push(mo[i]);
            }
        }
        // the entry pushed for i = clamped - 1 stands between free(clamped - 1) and
        // free(clamped + 1); the loop skipped i = clamped, so lengths match
        debug_assert_eq!(k_off.len(), nn - 2);
        Ok(Self {
            x,
            clamped,
            k_diag,
            k_off,
            m_diag,
            m_off,
            drive_hub: free(dh),
            stern_hub: free(sh),
            end: free(en),
        })
    }

    /// Number of free DOFs.
    pub fn n(&self) -> usize {
        self.k_diag.len()
    }

    /// X of free DOF `i` (m).
    pub fn x_of(&self, i: usize) -> f64 {
        self.x[if i < self.clamped { i } else { i + 1 }]
    }
}
