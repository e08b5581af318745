//! Flexible (elastomeric) coupling: a 6-DOF spring-damper with torsion (seed 001, eq. 4-6),
//! and the elastic core shared with the disc and diaphragm couplings.
//!
//! ```
//! use driveline::elements::coupling::flexible::FlexibleCoupling;
//! use driveline::prelude::*;
//! let mut b = ModelBuilder::new();
//! b.add_body(RigidBody::new("hub").mass(1.0).inertia_diag([1e-3, 6e-4, 6e-4]));
//! b.add_marker(Marker::new("g", "ground"));
//! // the seed-001 coupling: torsion 300 N m/deg, the assumed radial/axial/bending values
//! let k_t = 300.0 * 180.0 / std::f64::consts::PI;
//! b.add_connector(FlexibleCoupling::new("coupling", "g", "hub").torsion(k_t, 0.0)
//!     .radial(1.0e6, 0.0).axial(2.0e5, 0.0).bending(2.0e3, 0.0));
//! let model = b.compile().unwrap();
//! assert_eq!(model.n_dof(), 6);
//! ```

use super::{Deflection, KC, TWIST_MEMORY, apply, commit_twist, deflection, init_twist};
use crate::math::Real;
use crate::math::table::Table;
use crate::model::Output;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use nalgebra::Vector3;

/// The axial law of a coupling.
#[derive(Clone, Debug, PartialEq)]
pub enum AxialLaw {
    /// linear spring-damper
    Linear(KC),
    /// tabulated restoring force `F(d)` (N vs m, with the sign of `d`; seed 000 Fig. 31)
    /// plus viscous damping
    Table {
        /// force-deflection curve
        force: Table,
        /// damping (N s/m)
        damping: f64,
    },
    /// stiffness tabulated against the spin speed of A (N/m vs rad/s; seed 000 Fig. 30)
    SpeedTable {
        /// stiffness-speed curve
        stiffness: Table,
        /// damping (N s/m)
        damping: f64,
    },
}

impl AxialLaw {
    fn force<T: Real>(&self, def: &Deflection<T>) -> T {
        let (x, v) = (def.d.x, def.d_rate.x);
        match self {
            AxialLaw::Linear(kc) => kc.force(x, v),
            AxialLaw::Table { force, damping } => -(force.eval(x) + v.scale(*damping)),
            AxialLaw::SpeedTable { stiffness, damping } => {
                // the diaphragm spins with both hubs; |.| so both directions of rotation
                // read the same curve
                let k = stiffness.eval(((def.spin_a + def.spin_b) * T::cst(0.5)).abs());
                -(k * x + v.scale(*damping))
            }
        }
    }
    fn validate(&self) -> Result<(), String> {
        match self {
            AxialLaw::Linear(kc) => kc.validate("axial"),
            AxialLaw::Table { damping, .. } | AxialLaw::SpeedTable { damping, .. } => {
                if !(damping.is_finite() && *damping >= 0.0) {
                    return Err(format!(
                        "axial damping must be finite and >= 0, got {damping}"
                    ));
                }
                if let AxialLaw::SpeedTable { stiffness, .. } = self
                    && stiffness.ys().iter().any(|k| *k < 0.0)
                {
                    return Err("axial stiffness table has a negative stiffness".into());
                }
                Ok(())
            }
        }
    }
}

/// The elastic core: axial law, radial, bending (on the tilt) and torsional spring-dampers.
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticCore {
    /// axial law
    pub axial: AxialLaw,
    /// radial (both lateral directions)
    pub radial: KC,
    /// bending, on the tilt `e_x x b` (N m/rad)
    pub bending: KC,
    /// torsion, on the unwrapped twist (N m/rad)
    pub torsion: KC,
}

impl Default for ElasticCore {
    fn default() -> Self {
        Self {
            axial: AxialLaw::Linear(KC::default()),
            radial: KC::default(),
            bending: KC::default(),
            torsion: KC::default(),
        }
    }
}

impl ElasticCore {
    pub(crate) fn validate(&self) -> Result<(), String> {
        self.axial.validate()?;
        self.radial.validate("radial")?;
        self.bending.validate("bending")?;
        self.torsion.validate("torsion")
    }

    /// Generalized forces `(F_d, f_tilt, m_twist)`.
    pub(crate) fn generalized<T: Real>(&self, def: &Deflection<T>) -> (Vector3<T>, Vector3<T>, T) {
        let f = Vector3::new(
            self.axial.force(def),
            self.radial.force(def.d.y, def.d_rate.y),
            self.radial.force(def.d.z, def.d_rate.z),
        );
        let ft = Vector3::new(
            T::zero(),
            self.bending.force(def.tilt.y, def.tilt_rate.y),
            self.bending.force(def.tilt.z, def.tilt_rate.z),
        );
        (f, ft, self.torsion.force(def.twist, def.twist_rate))
    }

    pub(crate) fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let def = deflection(k, k.memory);
        let (f, ft, m) = self.generalized(&def);
        vec![
            Output::new("twist_rad", def.twist),
            Output::new("twist_rate_rad_s", def.twist_rate),
            Output::new("torque_nm", m),
            Output::new("axial_deflection_m", def.d.x),
            Output::new("radial_deflection_y_m", def.d.y),
            Output::new("radial_deflection_z_m", def.d.z),
            Output::new("tilt_y_rad", def.tilt.y),
            Output::new("tilt_z_rad", def.tilt.z),
            Output::new("axial_force_n", f.x),
            Output::new("radial_force_y_n", f.y),
            Output::new("radial_force_z_n", f.z),
            Output::new("bending_moment_y_nm", ft.y),
            Output::new("bending_moment_z_nm", ft.z),
        ]
    }
}

/// Flexible coupling between markers `a` (driving side) and `b` (driven side), A's x axis
/// along the shaft. Seed 001 eq. 4-6 with the seed's axes mapped to A's: the seed's radial
/// `k_x = k_y` is our y and z, its axial `k_z` our x, its `k_theta_x = k_theta_y` our
/// bending on the tilt, its `k_theta_z` our torsion.
#[derive(Clone, Debug)]
pub struct FlexibleCoupling {
    name: String,
    a: String,
    b: String,
    core: ElasticCore,
}

impl FlexibleCoupling {
    /// A coupling with no stiffness yet.
    pub fn new(name: &str, a: &str, b: &str) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            core: ElasticCore::default(),
        }
    }
    /// From seed 001's diagonals (eq. 4-5) in the seed's order
    /// `[k_x, k_y, k_z, k_theta_x, k_theta_y, k_theta_z]` (radial, radial, axial, bending,
    /// bending, torsion), SI units. The seed requires `k_x = k_y`, `k_theta_x = k_theta_y`
    /// (and the same for damping); unequal values are rejected when the model compiles.
    pub fn from_seed001_diagonals(name: &str, a: &str, b: &str, k: [f64; 6], c: [f64; 6]) -> Self {
        let mut s = Self::new(name, a, b);
        s.core = ElasticCore {
            axial: AxialLaw::Linear(KC::new(k[2], c[2])),
            radial: KC::new(k[0], c[0]),
            bending: KC::new(k[3], c[3]),
            torsion: KC::new(k[5], c[5]),
        };
        if k[0] != k[1] || k[3] != k[4] || c[0] != c[1] || c[3] != c[4] {
            s.core.radial = KC::new(f64::NAN, f64::NAN);
        }
        s
    }
    /// Axial spring-damper (N/m, N s/m).
    pub fn axial(mut self, k: f64, c: f64) -> Self {
        self.core.axial = AxialLaw::Linear(KC::new(k, c));
        self
    }
    /// Radial spring-damper, both lateral directions (N/m, N s/m).
    pub fn radial(mut self, k: f64, c: f64) -> Self {
        self.core.radial = KC::new(k, c);
        self
    }
    /// Bending spring-damper on the tilt (N m/rad, N m s/rad).
    pub fn bending(mut self, k: f64, c: f64) -> Self {
        self.core.bending = KC::new(k, c);
        self
    }
    /// Torsional spring-damper (N m/rad, N m s/rad).
    pub fn torsion(mut self, k: f64, c: f64) -> Self {
        self.core.torsion = KC::new(k, c);
        self
    }
    /// Replace the whole elastic core.
    pub fn core(mut self, core: ElasticCore) -> Self {
        self.core = core;
        self
    }
    /// The elastic core.
    pub fn elastic_core(&self) -> &ElasticCore {
        &self.core
    }
}

/// The connector body shared by the couplings built on [`ElasticCore`].
macro_rules! elastic_connector {
    ($ty:ty, $kind:literal) => {
        impl Connector for $ty {
            fn name(&self) -> &str {
                &self.name
            }
            fn kind(&self) -> &'static str {
                $kind
            }
            fn markers(&self) -> Vec<String> {
                vec![self.a.clone(), self.b.clone()]
            }
            fn memory_len(&self) -> usize {
                TWIST_MEMORY
            }
            fn validate(&self) -> Result<(), String> {
                self.core.validate()
            }
            fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
                init_twist(k, mem);
            }
            fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
                commit_twist(k, mem);
            }
            fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
                let def = deflection(k, k.memory);
                let (f, ft, m) = self.core.generalized(&def);
                apply(k, out, &def, &f, &ft, m);
            }
            fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
                self.core.outputs(k)
            }
        }
    };
}
pub(crate) use elastic_connector;

elastic_connector!(FlexibleCoupling, "flexible_coupling");
