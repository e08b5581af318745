//! A body on a bushing to ground: the damped single-DOF oscillator with a closed form,
//! for tests of the integrator (accuracy, order, adaptive steps).

use crate::elements::bushing::Bushing;
use crate::model::{Marker, ModelBuilder, RigidBody};

/// A body `mass` on the bushing `spring` (markers `anchor` on ground, `attach` on the
/// body) with axial stiffness `stiffness` and damping ratio `zeta` along x; the other
/// directions are stiff (1e7 N/m, 1e5 N m/rad) and undamped, and stay unexcited by a
/// release along x.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BushingOscillator {
    /// Mass (kg).
    pub mass: f64,
    /// Stiffness along x (N/m).
    pub stiffness: f64,
    /// Damping ratio along x.
    pub zeta: f64,
}

impl BushingOscillator {
    /// The builder of the model (body `mass`, bushing `spring`).
    ///
    /// ```
    /// use driveline::reference::oscillator::BushingOscillator;
    /// let osc = BushingOscillator { mass: 100.0, stiffness: 1e6, zeta: 0.02 };
    /// let model = osc.builder().compile().unwrap();
    /// assert_eq!(model.n_dof(), 6);
    /// assert!((osc.exact(0.0, 1e-3) - 1e-3).abs() < 1e-18);
    /// ```
    pub fn builder(&self) -> ModelBuilder {
        let c = 2.0 * self.zeta * (self.stiffness * self.mass).sqrt();
        let mut b = ModelBuilder::new();
        b.add_body(
            RigidBody::new("mass")
                .mass(self.mass)
                .inertia_diag([1.0, 1.0, 1.0]),
        );
        b.add_marker(Marker::new("anchor", "ground"));
        b.add_marker(Marker::new("attach", "mass"));
        b.add_connector(
            Bushing::new("spring", "anchor", "attach")
                .stiffness_diag([self.stiffness, 1e7, 1e7, 1e5, 1e5, 1e5])
                .damping_diag([c, 0.0, 0.0, 0.0, 0.0, 0.0]),
        );
        b
    }

    /// Displacement (m) at `t` after release from `x0` at rest (underdamped closed form).
    pub fn exact(&self, t: f64, x0: f64) -> f64 {
        let wn = (self.stiffness / self.mass).sqrt();
        let wd = wn * (1.0 - self.zeta * self.zeta).sqrt();
        (-self.zeta * wn * t).exp() * x0 * ((wd * t).cos() + self.zeta * wn / wd * (wd * t).sin())
    }
}
