//! Disc (flexible-membrane) coupling: nonlinear axial force-deflection (the couplings paper,
//! Fig. 31:
//! "disc couplings exhibit nonlinear characteristics in all modes of vibration"), with linear
//! radial, bending and torsional spring-dampers. For linear analyses its axial curve enters
//! through [`super::linearization`].
//!
//! ```
//! use driveline::elements::coupling::disc::DiscCoupling;
//! use driveline::math::table::Table;
//! // a hardening curve: 1 kN at 1 mm, 5 kN at 2 mm (odd-symmetric)
//! let curve = Table::new(vec![-2e-3, -1e-3, 0.0, 1e-3, 2e-3], vec![-5e3, -1e3, 0.0, 1e3, 5e3]).unwrap();
//! let c = DiscCoupling::new("disc", "a", "b", curve).torsion(1e6, 0.0).bending(5e4, 0.0).radial(1e8, 0.0);
//! assert_eq!(c.axial_force(1.5e-3), 3e3);
//! ```

use super::flexible::{AxialLaw, ElasticCore, elastic_connector};
use super::linearization::{self, LinearizationError};
use super::{DISC_PARAMS, KC, TWIST_MEMORY, apply, commit_twist, deflection, init_twist};
use crate::math::Real;
use crate::math::table::Table;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{Output, ParamInfo};

/// Disc coupling between markers `a` and `b` (A's x axis along the shaft).
#[derive(Clone, Debug)]
pub struct DiscCoupling {
    name: String,
    a: String,
    b: String,
    core: ElasticCore,
}

impl DiscCoupling {
    /// A disc coupling with the axial restoring-force curve `F(d)` (N vs m, sign of `d`).
    pub fn new(name: &str, a: &str, b: &str, axial_force: Table) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            core: ElasticCore {
                axial: AxialLaw::Table {
                    force: axial_force,
                    damping: 0.0,
                },
                ..Default::default()
            },
        }
    }
    /// Axial viscous damping (N s/m).
    pub fn axial_damping(mut self, c: f64) -> Self {
        if let AxialLaw::Table { damping, .. } = &mut self.core.axial {
            *damping = c;
        }
        self
    }
    /// Radial spring-damper.
    pub fn radial(mut self, k: f64, c: f64) -> Self {
        self.core.radial = KC::new(k, c);
        self
    }
    /// Bending spring-damper on the tilt.
    pub fn bending(mut self, k: f64, c: f64) -> Self {
        self.core.bending = KC::new(k, c);
        self
    }
    /// Torsional spring-damper.
    pub fn torsion(mut self, k: f64, c: f64) -> Self {
        self.core.torsion = KC::new(k, c);
        self
    }
    /// Axial restoring force at deflection `d` (N).
    pub fn axial_force(&self, d: f64) -> f64 {
        match &self.core.axial {
            AxialLaw::Table { force, .. } => force.eval(d),
            _ => unreachable!("a disc coupling has a tabulated axial law"),
        }
    }
    /// Equivalent axial stiffness (N/m) at an axial amplitude (m): the first-harmonic
    /// gain of the curve ([`super::linearization`]).
    pub fn equivalent_axial_stiffness(&self, amplitude: f64) -> Result<f64, LinearizationError> {
        let law = |x: f64| self.axial_force(x);
        linearization::equivalent_stiffness(&law, amplitude, 4096)
    }

    /// The elastic core.
    pub fn elastic_core(&self) -> &ElasticCore {
        &self.core
    }

    fn param_infos(&self) -> &'static [ParamInfo] {
        &DISC_PARAMS
    }
}

elastic_connector!(DiscCoupling, "disc_coupling");
