//! Flexible (elastomeric) coupling: a 6-DOF spring-damper with torsion (the UUV shaft paper,
//! eq. 4-6), and the elastic core shared with the disc and diaphragm couplings.
//!
//! ```
//! use driveline::elements::coupling::flexible::FlexibleCoupling;
//! use driveline::prelude::*;
//! let mut b = ModelBuilder::new();
//! b.add_body(RigidBody::new("hub").mass(1.0).inertia_diag([1e-3, 6e-4, 6e-4]));
//! b.add_marker(Marker::new("g", "ground"));
//! // the UUV shaft paper's coupling: torsion 300 N m/deg, the assumed radial/axial/bending values
//! let k_t = 300.0 * 180.0 / std::f64::consts::PI;
//! b.add_connector(FlexibleCoupling::new("coupling", "g", "hub").torsion(k_t, 0.0)
//!     .radial(1.0e6, 0.0).axial(2.0e5, 0.0).bending(2.0e3, 0.0));
//! let model = b.compile().unwrap();
//! assert_eq!(model.n_dof(), 6);
//! ```

use super::{
    Deflection, ELASTOMERIC_PARAMS, KC, TWIST_MEMORY, apply, check_coefficient_table, commit_twist,
    deflection, init_twist,
};
use crate::math::Real;
use crate::math::table::Table;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{ElementError, Output, ParamInfo, check_params};
use nalgebra::Vector3;

/// The axial law of a coupling.
#[derive(Clone, Debug, PartialEq)]
pub enum AxialLaw {
    /// linear spring-damper
    Linear(KC),
    /// tabulated restoring force `F(d)` (N vs m, with the sign of `d`; the couplings paper,
    /// Fig. 31)
    /// plus viscous damping
    Table {
        /// force-deflection curve
        force: Table,
        /// damping (N s/m)
        damping: f64,
    },
    /// stiffness tabulated against the spin speed of A (N/m vs rad/s; the couplings paper,
    /// Fig. 30)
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
    /// The axial stiffness table's entries must be >= 0 (the linear law's numbers are
    /// parameters, checked by their rules).
    fn validate(&self) -> Result<(), ElementError> {
        match self {
            AxialLaw::SpeedTable { stiffness, .. } => {
                check_coefficient_table("axial stiffness", "N/m", stiffness.ys())
            }
            _ => Ok(()),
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
    /// Check the parameters `params` (the owning coupling's) and the axial law.
    pub(crate) fn validate(&self, params: &[ParamInfo]) -> Result<(), ElementError> {
        check_params(params, |i| self.value(params[i].name))?;
        self.axial.validate()
    }

    /// The value of the spring-damper attribute `name` (`axial_stiffness`, ...,
    /// `torsional_damping`; NaN if the core has no such number, e.g. the axial stiffness of
    /// a tabulated law).
    pub(crate) fn value(&self, name: &str) -> f64 {
        let kc = |kc: &KC, what: &str| if what == "stiffness" { kc.k } else { kc.c };
        match name.split_once('_') {
            Some(("axial", what)) => match &self.axial {
                AxialLaw::Linear(l) => kc(l, what),
                AxialLaw::Table { damping, .. } | AxialLaw::SpeedTable { damping, .. }
                    if what == "damping" =>
                {
                    *damping
                }
                _ => f64::NAN,
            },
            Some(("radial", what)) => kc(&self.radial, what),
            Some(("bending", what)) => kc(&self.bending, what),
            Some(("torsional", what)) => kc(&self.torsion, what),
            _ => f64::NAN,
        }
    }

    /// Set the spring-damper attribute `name`; `false` if the core has no such number.
    pub(crate) fn set(&mut self, name: &str, v: f64) -> bool {
        let set = |kc: &mut KC, what: &str| match what {
            "stiffness" => kc.k = v,
            _ => kc.c = v,
        };
        match name.split_once('_') {
            Some(("axial", what)) => match &mut self.axial {
                AxialLaw::Linear(l) => set(l, what),
                AxialLaw::Table { damping, .. } | AxialLaw::SpeedTable { damping, .. }
                    if what == "damping" =>
                {
                    *damping = v
                }
                _ => return false,
            },
            Some(("radial", what)) => set(&mut self.radial, what),
            Some(("bending", what)) => set(&mut self.bending, what),
            Some(("torsional", what)) => set(&mut self.torsion, what),
            _ => return false,
        }
        true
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
/// along the shaft. The UUV shaft paper's eq. 4-6 with the paper's axes mapped to A's: its
/// radial `k_x = k_y` is our y and z, its axial `k_z` our x, its `k_theta_x = k_theta_y`
/// our bending on the tilt, its `k_theta_z` our torsion.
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
    /// From the UUV shaft paper's diagonals (eq. 4-5) in the paper's order
    /// `[k_x, k_y, k_z, k_theta_x, k_theta_y, k_theta_z]` (radial, radial, axial, bending,
    /// bending, torsion), SI units. The paper requires `k_x = k_y`, `k_theta_x = k_theta_y`
    /// (and the same for damping); unequal values are rejected when the model compiles.
    pub fn from_uuv_paper_diagonals(
        name: &str,
        a: &str,
        b: &str,
        k: [f64; 6],
        c: [f64; 6],
    ) -> Self {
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

/// The connector body shared by the couplings built on [`ElasticCore`]; the type provides
/// `fn param_infos(&self) -> &'static [ParamInfo]` (its spring-dampers of the core).
macro_rules! elastic_connector {
    ($ty:ty, $kind:literal) => {
        impl Connector for $ty {
            fn name(&self) -> &str {
                &self.name
            }
            fn kind(&self) -> &'static str {
                $kind
            }
            fn role(&self) -> crate::model::Role {
                super::ROLE
            }
            fn params(&self) -> &[crate::model::ParamInfo] {
                self.param_infos()
            }
            fn param(&self, index: usize) -> f64 {
                self.param_infos()
                    .get(index)
                    .map_or(f64::NAN, |p| self.core.value(p.name))
            }
            fn with_param(&self, index: usize, value: f64) -> Option<Self> {
                let name = self.param_infos().get(index)?.name;
                let mut c = self.clone();
                c.core.set(name, value).then_some(c)
            }
            fn markers(&self) -> Vec<String> {
                vec![self.a.clone(), self.b.clone()]
            }
            fn memory_len(&self) -> usize {
                TWIST_MEMORY
            }
            fn validate(&self) -> Result<(), crate::model::ElementError> {
                self.core.validate(self.param_infos())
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

impl FlexibleCoupling {
    fn param_infos(&self) -> &'static [ParamInfo] {
        &ELASTOMERIC_PARAMS
    }
}

elastic_connector!(FlexibleCoupling, "flexible_coupling");
