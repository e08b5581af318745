//! Linear elastic isotropic material.

use super::error::{FeError, FeResult};

/// Linear elastic isotropic material (SI: Pa, Pa, kg/m^3). Fields are private so that a
/// `Material` is valid by construction.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Material {
    e: f64,
    g: f64,
    density: f64,
}

impl Material {
    /// Material from Young's modulus `e`, shear modulus `g` and `density`.
    /// `e`, `g` must be positive and finite, `density` non-negative (zero gives a massless
    /// beam, useful for Jeffcott-type models).
    pub fn new(e: f64, g: f64, density: f64) -> FeResult<Self> {
        check_pos("E", e)?;
        check_pos("G", g)?;
        if !(density.is_finite() && density >= 0.0) {
            return Err(FeError::InvalidMaterial {
                what: "density",
                value: density,
                requirement: "finite and >= 0",
            });
        }
        Ok(Self { e, g, density })
    }

    /// Material from `e`, Poisson's ratio `nu` (-1 < nu < 0.5) and `density`; G = E / (2 (1 + nu)).
    pub fn from_poisson(e: f64, nu: f64, density: f64) -> FeResult<Self> {
        if !(nu > -1.0 && nu < 0.5) {
            return Err(FeError::InvalidMaterial {
                what: "nu",
                value: nu,
                requirement: "in (-1, 0.5)",
            });
        }
        Self::new(e, e / (2.0 * (1.0 + nu)), density)
    }

    /// Shaft steel of the reference line: E = 210 GPa, G = 80.8 GPa, density 7850 kg/m^3
    /// (`docs/reference-gearbox.md`, "Shaft line").
    pub fn steel() -> Self {
        Self {
            e: 210e9,
            g: 80.8e9,
            density: 7850.0,
        }
    }

    /// Young's modulus E (Pa).
    pub fn e(&self) -> f64 {
        self.e
    }
    /// Shear modulus G (Pa).
    pub fn g(&self) -> f64 {
        self.g
    }
    /// Density (kg/m^3).
    pub fn density(&self) -> f64 {
        self.density
    }
    /// Poisson's ratio implied by E and G, nu = E / (2 G) - 1 (0.2995 for the reference steel).
    /// Used only by the shear coefficients of circular sections.
    pub fn poisson(&self) -> f64 {
        self.e / (2.0 * self.g) - 1.0
    }
    /// Same material with another density (e.g. zero for a massless shaft).
    pub fn with_density(&self, density: f64) -> FeResult<Self> {
        Self::new(self.e, self.g, density)
    }
}

fn check_pos(what: &'static str, v: f64) -> FeResult<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(FeError::InvalidMaterial {
            what,
            value: v,
            requirement: "finite and > 0",
        })
    }
}
