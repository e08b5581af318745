//! Diaphragm coupling (the couplings paper, Figs. 28-30): bending stiffness from
//! circular-plate theory
//! (a thin annular plate clamped at its rim, the hub a rigid inclusion), axial stiffness
//! from the same plate at rest or tabulated against speed (centrifugal stiffening, Fig. 30).
//!
//! Plate results (Kirchhoff theory, `D = E t^3 / (12 (1 - nu^2))`, rim radius `a`, hub
//! radius `b`):
//! - axial: the axisymmetric solution with the rim clamped and the hub guided (zero
//!   slope) under a hub load `W`; `theta(r) = P (r ln r / 2 - r / 4) + C1 r / 2 + C2 / r`
//!   with `P = W / (2 pi D)`, `theta(a) = theta(b) = 0`, and the hub travel
//!   `delta = int_b^a theta dr`. Limits: `16 pi D / a^2` for `b -> 0` (clamped plate
//!   under a central load), `2 pi a 12 D / (a - b)^3` for `b -> a` (a strip clamped and
//!   guided at its ends).
//! - bending (tilting the hub by `alpha`): `w = R(r) cos(phi)` with
//!   `R = A r + B r^3 + C / r + E r ln r`, `R(a) = R'(a) = 0`, `R(b) = alpha b`,
//!   `R'(b) = alpha`; the moment `k alpha` from the strain energy `k alpha^2 / 2`
//!   (Timoshenko & Woinowsky-Krieger, *Theory of Plates and Shells*, ch. 2 and 9, the
//!   solution for a load depending on `cos(phi)`). Limit `12 pi D b^3 / (a - b)^3` for a
//!   thin annulus.
//!
//! ```
//! use driveline::elements::coupling::diaphragm::{DiaphragmPlate, DiaphragmCoupling};
//! let plate = DiaphragmPlate { outer_radius: 0.15, hub_radius: 0.05, thickness: 2e-3, youngs_modulus: 200e9, poisson: 0.3 };
//! let kb = plate.bending_stiffness().unwrap();
//! let ka = plate.axial_stiffness().unwrap();
//! assert!(kb > 0.0 && ka > 0.0);
//! let c = DiaphragmCoupling::from_plate("diaphragm", "a", "b", &plate).unwrap().torsion(1e6, 0.0).radial(1e8, 0.0);
//! ```

use super::flexible::{AxialLaw, ElasticCore, elastic_connector};
use super::{
    DIAPHRAGM_PARAMS, DIAPHRAGM_TABLE_PARAMS, KC, TWIST_MEMORY, apply, commit_twist, deflection,
    init_twist,
};
use crate::math::Real;
use crate::math::table::Table;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{ElementError, Output, ParamInfo, Rule, check_params};
use nalgebra::{Matrix4, Vector4};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A thin annular diaphragm clamped at its rim, with a rigid hub.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DiaphragmPlate {
    /// rim (clamped) radius a (m)
    pub outer_radius: f64,
    /// hub radius b (m), 0 < b < a
    pub hub_radius: f64,
    /// thickness t (m)
    pub thickness: f64,
    /// Young's modulus (Pa)
    pub youngs_modulus: f64,
    /// Poisson's ratio
    pub poisson: f64,
}

/// The numbers of a plate, named as the scenario's `<coupling type="diaphragm">`
/// attributes (the hub radius must also be below the rim radius). Not runtime parameters:
/// the coupling's stiffnesses are derived from them when it is built.
pub const PLATE_PARAMS: [ParamInfo; 5] = [
    ParamInfo::new("outer_radius", "m", Rule::Positive),
    ParamInfo::new("hub_radius", "m", Rule::Positive),
    ParamInfo::new("thickness", "m", Rule::Positive),
    ParamInfo::new("youngs_modulus", "Pa", Rule::Positive),
    ParamInfo::new(
        "poisson",
        "",
        Rule::Between {
            min: -1.0,
            max: 0.5,
        },
    ),
];

impl DiaphragmPlate {
    fn check(&self) -> Result<f64, ElementError> {
        let (a, b) = (self.outer_radius, self.hub_radius);
        let v = [a, b, self.thickness, self.youngs_modulus, self.poisson];
        check_params(&PLATE_PARAMS, |i| v[i])?;
        if b >= a {
            return Err(ElementError::inconsistent(format!(
                "need 0 < hub radius < rim radius, got {b} and {a}"
            )));
        }
        Ok(self.flexural_rigidity())
    }

    /// Flexural rigidity `D = E t^3 / (12 (1 - nu^2))` (N m).
    pub fn flexural_rigidity(&self) -> f64 {
        self.youngs_modulus * self.thickness.powi(3) / (12.0 * (1.0 - self.poisson * self.poisson))
    }

    /// Axial stiffness of the hub at rest (N/m): load over hub travel.
    pub fn axial_stiffness(&self) -> Result<f64, ElementError> {
        let d = self.check()?;
        let (a, b) = (self.outer_radius, self.hub_radius);
        let p = 1.0 / (2.0 * PI * d); // W = 1
        // theta(r) = p (r ln r / 2 - r / 4) + c1 r / 2 + c2 / r, theta(a) = theta(b) = 0
        let f = |r: f64| p * (0.5 * r * r.ln() - 0.25 * r);
        let m = nalgebra::Matrix2::new(a / 2.0, 1.0 / a, b / 2.0, 1.0 / b);
        let c =
            m.lu()
                .solve(&nalgebra::Vector2::new(-f(a), -f(b)))
                .ok_or(ElementError::Singular {
                    what: "plate conditions",
                })?;
        let big = |r: f64| {
            p * (0.25 * r * r * r.ln() - 0.25 * r * r) + c[0] * r * r / 4.0 + c[1] * r.ln()
        };
        let delta = (big(a) - big(b)).abs();
        Ok(1.0 / delta)
    }

    /// Coefficients `[A, B, C, E]` of `R(r) = A r + B r^3 + C / r + E r ln r` for a unit
    /// hub tilt.
    pub fn tilt_solution(&self) -> Result<[f64; 4], ElementError> {
        self.check()?;
        let (a, b) = (self.outer_radius, self.hub_radius);
        let row = |r: f64| [r, r.powi(3), 1.0 / r, r * r.ln()];
        let drow = |r: f64| [1.0, 3.0 * r * r, -1.0 / (r * r), r.ln() + 1.0];
        let (ra, rb, da, db) = (row(a), row(b), drow(a), drow(b));
        let m = Matrix4::from_row_slice(&[
            ra[0], ra[1], ra[2], ra[3], da[0], da[1], da[2], da[3], rb[0], rb[1], rb[2], rb[3],
            db[0], db[1], db[2], db[3],
        ]);
        let x = m
            .lu()
            .solve(&Vector4::new(0.0, 0.0, b, 1.0))
            .ok_or(ElementError::Singular {
                what: "plate conditions",
            })?;
        Ok([x[0], x[1], x[2], x[3]])
    }

    /// Bending (tilt) stiffness of the hub (N m/rad): `2 U / alpha^2` with the plate's
    /// strain energy integrated by 64-point Gauss-Legendre in `ln r` (smooth for any b/a).
    pub fn bending_stiffness(&self) -> Result<f64, ElementError> {
        let d = self.check()?;
        let [ca, cb, cc, ce] = self.tilt_solution()?;
        let nu = self.poisson;
        let (a, b) = (self.outer_radius, self.hub_radius);
        // R, R', R''
        let r0 = |r: f64| ca * r + cb * r.powi(3) + cc / r + ce * r * r.ln();
        let r1 = |r: f64| ca + 3.0 * cb * r * r - cc / (r * r) + ce * (r.ln() + 1.0);
        let r2 = |r: f64| 6.0 * cb * r + 2.0 * cc / r.powi(3) + ce / r;
        // energy density per unit area, integrated over phi (pi for cos^2 and sin^2)
        let dens = |r: f64| {
            let (w, w1, w2) = (r0(r), r1(r), r2(r));
            let k1 = w1 / r - w / (r * r); // (w_r/r + w_pp/r^2) and d/dr(w_p/r) share it
            let lap = w2 + k1;
            PI * (lap * lap - 2.0 * (1.0 - nu) * (w2 * k1 - k1 * k1))
        };
        let (s0, s1) = (b.ln(), a.ln());
        let (xs, ws) = gauss_legendre_64();
        let mut u = 0.0;
        for (x, w) in xs.iter().zip(ws.iter()) {
            let s = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * x;
            let r = s.exp();
            // dr = r ds; area element r dr
            u += w * 0.5 * (s1 - s0) * dens(r) * r * r;
        }
        // U = D/2 * integral; k = 2 U
        Ok(d * u)
    }
}

/// Gauss-Legendre nodes and weights on [-1, 1] (64 points, Newton on P_64).
fn gauss_legendre_64() -> (Vec<f64>, Vec<f64>) {
    let n = 64;
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (mut p1, mut p2) = (1.0, 0.0);
            for j in 0..n {
                let p3 = p2;
                p2 = p1;
                p1 = ((2 * j + 1) as f64 * z * p2 - j as f64 * p3) / (j + 1) as f64;
            }
            let pp = n as f64 * (z * p1 - p2) / (z * z - 1.0);
            let dz = p1 / pp;
            z -= dz;
            if dz.abs() < 1e-16 {
                let (mut q1, mut q2) = (1.0, 0.0);
                for j in 0..n {
                    let q3 = q2;
                    q2 = q1;
                    q1 = ((2 * j + 1) as f64 * z * q2 - j as f64 * q3) / (j + 1) as f64;
                }
                let qp = n as f64 * (z * q1 - q2) / (z * z - 1.0);
                x[i] = z;
                w[i] = 2.0 / ((1.0 - z * z) * qp * qp);
                break;
            }
        }
    }
    (x, w)
}

/// Diaphragm coupling between markers `a` and `b` (A's x axis along the shaft).
#[derive(Clone, Debug)]
pub struct DiaphragmCoupling {
    name: String,
    a: String,
    b: String,
    core: ElasticCore,
}

impl DiaphragmCoupling {
    /// Bending and (constant) axial stiffness from the plate; no damping, no radial or
    /// torsional stiffness yet.
    pub fn from_plate(
        name: &str,
        a: &str,
        b: &str,
        plate: &DiaphragmPlate,
    ) -> Result<Self, ElementError> {
        Ok(Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            core: ElasticCore {
                axial: AxialLaw::Linear(KC::new(plate.axial_stiffness()?, 0.0)),
                bending: KC::new(plate.bending_stiffness()?, 0.0),
                ..Default::default()
            },
        })
    }
    /// Axial stiffness against the coupling's spin speed (the mean of both sides, rad/s;
    /// N/m, the couplings paper, Fig. 30) and axial damping (N s/m).
    pub fn axial_speed_table(mut self, stiffness: Table, damping: f64) -> Self {
        self.core.axial = AxialLaw::SpeedTable { stiffness, damping };
        self
    }
    /// Radial spring-damper.
    pub fn radial(mut self, k: f64, c: f64) -> Self {
        self.core.radial = KC::new(k, c);
        self
    }
    /// Bending damping (the stiffness comes from the plate).
    pub fn bending_damping(mut self, c: f64) -> Self {
        self.core.bending.c = c;
        self
    }
    /// Torsional spring-damper.
    pub fn torsion(mut self, k: f64, c: f64) -> Self {
        self.core.torsion = KC::new(k, c);
        self
    }
    /// The elastic core.
    pub fn elastic_core(&self) -> &ElasticCore {
        &self.core
    }

    fn param_infos(&self) -> &'static [ParamInfo] {
        match self.core.axial {
            AxialLaw::SpeedTable { .. } => &DIAPHRAGM_TABLE_PARAMS,
            _ => &DIAPHRAGM_PARAMS,
        }
    }
}

elastic_connector!(DiaphragmCoupling, "diaphragm_coupling");
