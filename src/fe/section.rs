//! Beam cross-sections: solid circle, hollow circle, general.
//!
//! Local section axes are the element's local y and z (see [`super::beam`]); `iy` is the
//! second moment of area about local y (bending in the local x-z plane), `iz` about local z
//! (bending in the local x-y plane).

use super::error::{FeError, FeResult, SectionProblem};
use super::material::Material;
use std::f64::consts::PI;

/// How the shear coefficients of a section are obtained.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum SectionShape {
    /// Solid circle of the given diameter (m).
    SolidCircle {
        /// Diameter (m).
        diameter: f64,
    },
    /// Hollow circle (tube) with outer and inner diameters (m).
    HollowCircle {
        /// Outer diameter (m).
        outer: f64,
        /// Inner diameter (m), `0 <= inner < outer`.
        inner: f64,
    },
    /// General section with given shear coefficients (shear area = k A).
    General {
        /// Shear coefficient for shear force along local y (bending in the x-y plane).
        ky: f64,
        /// Shear coefficient for shear force along local z (bending in the x-z plane).
        kz: f64,
    },
}

/// Properties of a general section, for [`Section::general`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GeneralSection {
    /// Area A (m^2).
    pub area: f64,
    /// Second moment of area about local y, Iy (m^4).
    pub iy: f64,
    /// Second moment of area about local z, Iz (m^4).
    pub iz: f64,
    /// Saint-Venant torsion constant J (m^4).
    pub j: f64,
    /// Shear coefficient along local y.
    pub ky: f64,
    /// Shear coefficient along local z.
    pub kz: f64,
    /// Largest |y| of the section (m), for the bending stress from Mz.
    pub max_y: f64,
    /// Largest |z| of the section (m), for the bending stress from My.
    pub max_z: f64,
    /// Torsion section modulus W_t (m^3): max torsional shear stress = T / W_t.
    pub torsion_modulus: f64,
}

/// A beam cross-section, valid by construction.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Section {
    area: f64,
    iy: f64,
    iz: f64,
    j: f64,
    max_y: f64,
    max_z: f64,
    torsion_modulus: f64,
    shape: SectionShape,
}

impl Section {
    /// Solid circle of diameter `d` (m).
    pub fn solid_circle(d: f64) -> FeResult<Self> {
        Self::hollow_circle(d, 0.0).map(|mut s| {
            s.shape = SectionShape::SolidCircle { diameter: d };
            s
        })
    }

    /// Hollow circle with outer diameter `d_o` and inner diameter `d_i` (m), `0 <= d_i < d_o`.
    pub fn hollow_circle(d_o: f64, d_i: f64) -> FeResult<Self> {
        if !(d_o.is_finite() && d_o > 0.0) {
            return Err(FeError::InvalidSection(SectionProblem::OuterDiameter {
                outer: d_o,
            }));
        }
        if !(d_i.is_finite() && d_i >= 0.0 && d_i < d_o) {
            return Err(FeError::InvalidSection(SectionProblem::InnerDiameter {
                inner: d_i,
                outer: d_o,
            }));
        }
        let (ro, ri) = (0.5 * d_o, 0.5 * d_i);
        let area = PI * (ro * ro - ri * ri);
        let i = PI / 4.0 * (ro.powi(4) - ri.powi(4));
        Ok(Self {
            area,
            iy: i,
            iz: i,
            j: 2.0 * i,
            max_y: ro,
            max_z: ro,
            torsion_modulus: 2.0 * i / ro,
            shape: SectionShape::HollowCircle {
                outer: d_o,
                inner: d_i,
            },
        })
    }

    /// General section; every property must be positive and finite.
    pub fn general(p: GeneralSection) -> FeResult<Self> {
        let all = [
            ("area", p.area),
            ("iy", p.iy),
            ("iz", p.iz),
            ("j", p.j),
            ("ky", p.ky),
            ("kz", p.kz),
            ("max_y", p.max_y),
            ("max_z", p.max_z),
            ("torsion_modulus", p.torsion_modulus),
        ];
        for (name, v) in all {
            if !(v.is_finite() && v > 0.0) {
                return Err(FeError::InvalidSection(SectionProblem::Property {
                    property: name,
                    value: v,
                }));
            }
        }
        Ok(Self {
            area: p.area,
            iy: p.iy,
            iz: p.iz,
            j: p.j,
            max_y: p.max_y,
            max_z: p.max_z,
            torsion_modulus: p.torsion_modulus,
            shape: SectionShape::General { ky: p.ky, kz: p.kz },
        })
    }

    /// Area A (m^2).
    pub fn area(&self) -> f64 {
        self.area
    }
    /// Second moment of area about local y (m^4).
    pub fn iy(&self) -> f64 {
        self.iy
    }
    /// Second moment of area about local z (m^4).
    pub fn iz(&self) -> f64 {
        self.iz
    }
    /// Torsion constant J (m^4); equals the polar moment for circular sections.
    pub fn j(&self) -> f64 {
        self.j
    }
    /// Polar second moment about the centroid, Iy + Iz (m^4): torsional and gyroscopic
    /// inertia per unit length is density * polar().
    pub fn polar(&self) -> f64 {
        self.iy + self.iz
    }
    /// Largest |y| and |z| of the section (m).
    pub fn max_fibre(&self) -> (f64, f64) {
        (self.max_y, self.max_z)
    }
    /// Torsion section modulus W_t (m^3).
    pub fn torsion_modulus(&self) -> f64 {
        self.torsion_modulus
    }
    /// The shape description.
    pub fn shape(&self) -> SectionShape {
        self.shape
    }
    /// True for solid and hollow circles (bending stress uses the resultant moment).
    pub fn is_circular(&self) -> bool {
        !matches!(self.shape, SectionShape::General { .. })
    }

    /// Shear coefficients (ky, kz), shear area = k A.
    ///
    /// Circular sections use Cowper's coefficients, G. R. Cowper, "The shear coefficient in
    /// Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335-340, Table 1:
    /// solid circle k = 6 (1 + nu) / (7 + 6 nu); hollow circle with m = d_i / d_o,
    /// k = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2).
    /// nu = E / (2 G) - 1 comes from the material. (Hutchinson, J. Appl. Mech. 68 (2001)
    /// gives slightly different values for thick sections; Cowper's is the one most FE and
    /// rotordynamics codes use, so results compare directly.)
    pub fn shear_coefficients(&self, material: &Material) -> FeResult<(f64, f64)> {
        let nu = material.poisson();
        let k = match self.shape {
            SectionShape::General { ky, kz } => return Ok((ky, kz)),
            SectionShape::SolidCircle { .. } => 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu),
            SectionShape::HollowCircle { outer, inner } => {
                let m2 = (inner / outer).powi(2);
                let a = (1.0 + m2).powi(2);
                6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)
            }
        };
        if k.is_finite() && k > 0.0 {
            Ok((k, k))
        } else {
            Err(FeError::InvalidSection(SectionProblem::ShearCoefficient {
                coefficient: k,
                poisson: nu,
            }))
        }
    }
}
