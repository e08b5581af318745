//! Fluid (hydraulic) coupling (the couplings paper, "Modeling of hydraulic couplings",
//! Figs. 33-34):
//! the impeller and the runner are two lumped inertias (two bodies of the model) joined by
//! a torsional spring and damper in parallel whose coefficients depend on speed; the
//! coupling transmits no bending, shear or axial load ("the driving and driven ends are
//! always separated"; axially "essentially isolated").
//!
//! The spring acts on the twist relative to a steady slip `s0` (rad/s) of the operating
//! point, `phi - phi_0 - s0 t`, and the damper on `phi' - s0`: the linear dynamic model of
//! the coupling about its operating point (Draminsky's coefficients, the couplings paper's Ref. 39); the
//! mean torque is carried by the spring at a constant offset. The speed that selects the
//! coefficients is the impeller's spin (`SpeedSource::Input`, the abscissa of Figs. 33-34)
//! or the slip speed (`SpeedSource::Slip`).
//!
//! ```
//! use driveline::elements::coupling::fluid::{FluidCoupling, SpeedSource};
//! use driveline::math::table::Table;
//! let k = Table::new(vec![0.0, 100.0], vec![2e4, 5e4]).unwrap();   // N m/rad vs rad/s
//! let c = Table::new(vec![0.0, 100.0], vec![40.0, 25.0]).unwrap(); // N m s/rad vs rad/s
//! let f = FluidCoupling::new("fluid", "impeller", "runner", k, c, SpeedSource::Input, 0.0);
//! let pts = driveline::analyses::tmm::couplings::fluid_torsion_points(&f, 0.8, 1.1, 50.0);
//! assert_eq!(pts.len(), 3);
//! ```

use super::{
    FLUID_PARAMS, ROLE, TWIST_MEMORY, apply, check_coefficient_table, commit_twist, deflection,
    init_twist,
};
use crate::math::Real;
use crate::math::table::Table;
use crate::model::connector::{Connector, ConnectorOut, Kinematics};
use crate::model::{ElementError, Output, ParamInfo, Role, check_params};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The speed that selects the coefficients (the scenario's `speed_source="input|slip"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedSource {
    /// |spin of the impeller (marker A) about its axis| (the abscissa of the couplings
    /// paper's Figs. 33-34)
    Input,
    /// |relative spin (slip) of the runner|
    Slip,
}

/// Fluid coupling between the impeller marker `a` and the runner marker `b`.
#[derive(Clone, Debug)]
pub struct FluidCoupling {
    name: String,
    a: String,
    b: String,
    stiffness: Table,
    damping: Table,
    source: SpeedSource,
    slip: f64,
}

impl FluidCoupling {
    /// Stiffness (N m/rad) and damping (N m s/rad) tables against speed (rad/s), the speed
    /// source and the steady slip of the operating point (rad/s, runner relative to
    /// impeller).
    pub fn new(
        name: &str,
        a: &str,
        b: &str,
        stiffness: Table,
        damping: Table,
        source: SpeedSource,
        slip: f64,
    ) -> Self {
        Self {
            name: name.into(),
            a: a.into(),
            b: b.into(),
            stiffness,
            damping,
            source,
            slip,
        }
    }

    /// `(k, c)` at speed `speed` (rad/s).
    pub fn coefficients(&self, speed: f64) -> (f64, f64) {
        (
            self.stiffness.eval(speed.abs()),
            self.damping.eval(speed.abs()),
        )
    }

    fn torque<T: Real>(&self, k: &Kinematics<'_, T>) -> (super::Deflection<T>, T, T) {
        let def = deflection(k, k.memory);
        let s0 = T::cst(self.slip);
        let phi = def.twist - T::cst(self.slip * k.t);
        let rate = def.twist_rate - s0;
        let speed = match self.source {
            SpeedSource::Input => def.spin_a.abs(),
            SpeedSource::Slip => def.twist_rate.abs(),
        };
        let kk = self.stiffness.eval(speed);
        let cc = self.damping.eval(speed);
        let m = -(kk * phi + cc * rate);
        (def, m, phi)
    }
}

impl Connector for FluidCoupling {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "fluid_coupling"
    }
    fn role(&self) -> Role {
        ROLE
    }
    fn params(&self) -> &[ParamInfo] {
        &FLUID_PARAMS
    }
    fn param(&self, index: usize) -> f64 {
        match index {
            0 => self.slip,
            _ => f64::NAN,
        }
    }
    fn with_param(&self, index: usize, value: f64) -> Option<Self> {
        (index == 0).then(|| Self {
            slip: value,
            ..self.clone()
        })
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn memory_len(&self) -> usize {
        TWIST_MEMORY
    }
    fn is_time_dependent(&self) -> bool {
        self.slip != 0.0
    }
    fn validate(&self) -> Result<(), ElementError> {
        check_coefficient_table("stiffness", "N m/rad", self.stiffness.ys())?;
        check_coefficient_table("damping", "N m s/rad", self.damping.ys())?;
        check_params(&FLUID_PARAMS, |i| self.param(i))
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        init_twist(k, mem);
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        commit_twist(k, mem);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let (def, m, _) = self.torque(k);
        let z = Vector3::zeros();
        apply(k, out, &def, &z, &z, m);
    }
    fn outputs(&self, k: &Kinematics<'_, f64>) -> Vec<Output> {
        let (def, m, phi) = self.torque(k);
        vec![
            Output::new("twist_rad", def.twist),
            Output::new("dynamic_twist_rad", phi),
            Output::new("slip_rad_s", def.twist_rate),
            Output::new("torque_nm", m),
        ]
    }
}
