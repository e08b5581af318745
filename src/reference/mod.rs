//! Built-in reference models with published or closed-form answers, used by the command
//! line's default job, the tests and the benchmarks.

pub mod gearbox;
pub mod oscillator;
pub mod shaft_line;
pub mod spinning_line;
pub mod tmm_line;
pub mod uuv;
pub mod uuv_study;
pub mod uuv_sweep;

use crate::elements::constraint::revolute::RevoluteJoint;
use crate::elements::loads::{ConstantLoad, LoadFrame, SpeedTorque, TorqueLaw};
use crate::elements::torsional_spring::TorsionalSpring;
use crate::model::{Marker, ModelBuilder, RigidBody};

/// Parameters of the torsional chain benchmark (issue "core engine").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorsionalChain {
    /// Number of disks.
    pub n: usize,
    /// Disk mass (kg).
    pub mass: f64,
    /// Disk inertia diagonal (kg m^2), polar first.
    pub inertia: [f64; 3],
    /// Spring stiffness between adjacent disks (N m/rad).
    pub k: f64,
    /// Spring damping (N m s/rad).
    pub c: f64,
    /// Drive torque on disk 1 (N m).
    pub drive: f64,
    /// Viscous load on the last disk (N m s/rad).
    pub load: f64,
    /// Axial spacing of the disks (m); irrelevant to the torsional answer.
    pub spacing: f64,
}

impl TorsionalChain {
    /// The benchmark chain of `n` disks: 10 kg, diag(0.5, 0.25, 0.25) kg m^2, springs
    /// 1e6 N m/rad and 10 N m s/rad, 1000 N m on disk 1, -10 N m s/rad * omega on disk n.
    pub fn benchmark(n: usize) -> Self {
        Self {
            n,
            mass: 10.0,
            inertia: [0.5, 0.25, 0.25],
            k: 1e6,
            c: 10.0,
            drive: 1000.0,
            load: 10.0,
            spacing: 0.1,
        }
    }

    /// Name of disk `i` (1-based).
    pub fn disk(i: usize) -> String {
        format!("disk{i}")
    }

    /// Name of the spring between disk `i` and `i + 1`.
    pub fn spring(i: usize) -> String {
        format!("spring{i}")
    }

    /// The chain as a model: every disk a full 6-DOF rigid body on a revolute joint to
    /// ground about global x.
    pub fn builder(&self) -> ModelBuilder {
        let mut b = ModelBuilder::new();
        for i in 1..=self.n {
            let x = (i - 1) as f64 * self.spacing;
            let d = Self::disk(i);
            b.add_body(
                RigidBody::new(&d)
                    .mass(self.mass)
                    .inertia_diag(self.inertia)
                    .position([x, 0.0, 0.0]),
            );
            let m = format!("bearing{i}");
            b.add_marker(Marker::new(&m, "ground").at([x, 0.0, 0.0]));
            b.add_connector(RevoluteJoint::new(&format!("joint{i}"), &m, &d));
            if i > 1 {
                b.add_connector(TorsionalSpring::new(
                    &Self::spring(i - 1),
                    &Self::disk(i - 1),
                    &d,
                    self.k,
                    self.c,
                ));
            }
        }
        b.add_connector(ConstantLoad::torque(
            "drive",
            &Self::disk(1),
            [self.drive, 0.0, 0.0],
            LoadFrame::Global,
        ));
        b.add_connector(SpeedTorque::new(
            "load",
            &Self::disk(self.n),
            "ground",
            TorqueLaw::Linear { c: self.load },
        ));
        b
    }
}

/// The gear-pair benchmark (issue "gear mesh", benchmark section): a spur pinion and gear,
/// each a 6-DOF body on two translational bushings, the pinion driven by 10 kN m, the gear
/// loaded by `-T0 w|w|/w0^2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GearPair {
    /// Drive torque on the pinion (N m).
    pub drive: f64,
    /// Load torque at the reference speed (N m).
    pub t0: f64,
    /// Reference speed of the load law (rad/s).
    pub w0: f64,
    /// Line-of-action stiffness (N/m).
    pub k_mesh: f64,
    /// Line-of-action damping (N s/m).
    pub c_mesh: f64,
    /// Backlash (m).
    pub backlash: f64,
}

impl GearPair {
    /// The benchmark values.
    pub fn benchmark() -> Self {
        Self {
            drive: 10e3,
            t0: 40e3,
            w0: 100.0,
            k_mesh: 1e9,
            c_mesh: 1e4,
            backlash: 0.0,
        }
    }

    /// Pressure angle (rad).
    pub fn pressure_angle() -> f64 {
        20f64.to_radians()
    }

    /// Closed-form steady state `(gear speed, mesh force, line-of-action deflection,
    /// each bearing's load)`: power balance `T_p w_p = T0 w_g^2/w0^2 |w_g|` with
    /// `w_p = 4 |w_g|`, `F = T_p / r_bp`, `delta = F/k`, each bearing `F/2`.
    pub fn closed_form(&self) -> (f64, f64, f64, f64) {
        let tau = 4.0;
        let wg = (self.drive * tau * self.w0 * self.w0 / self.t0).sqrt();
        let f = self.drive / (0.1 * Self::pressure_angle().cos());
        (-wg, f, f / self.k_mesh, f / 2.0)
    }

    /// The model.
    pub fn builder(&self) -> ModelBuilder {
        self.builder_with_mesh(|mesh| mesh)
    }

    /// The model with its mesh element passed through `mesh` first, e.g. to add a
    /// mesh-stiffness variation or a static transmission error over the mesh cycle
    /// (the benchmark does not fix the tooth count; the periodic tests use 25 pinion teeth).
    ///
    /// ```
    /// use driveline::elements::gear_mesh::MeshHarmonic;
    /// use driveline::reference::GearPair;
    /// let h = MeshHarmonic { order: 1, amplitude: 0.1, phase: 0.0 };
    /// let model = GearPair::benchmark()
    ///     .builder_with_mesh(|m| m.stiffness_variation(25, vec![h]))
    ///     .compile()
    ///     .unwrap();
    /// assert!(model.element_id("mesh").is_some());
    /// ```
    pub fn builder_with_mesh(
        &self,
        mesh: impl FnOnce(crate::elements::gear_mesh::GearMesh) -> crate::elements::gear_mesh::GearMesh,
    ) -> ModelBuilder {
        use crate::elements::bushing::Bushing;
        use crate::elements::gear_mesh::GearMesh;
        let mut b = ModelBuilder::new();
        b.add_body(
            RigidBody::new("pinion")
                .mass(50.0)
                .inertia_diag([1.0, 0.6, 0.6]),
        );
        b.add_body(
            RigidBody::new("gear")
                .mass(400.0)
                .inertia_diag([32.0, 18.0, 18.0])
                .position([0.0, 0.5, 0.0]),
        );
        for (body, y) in [("pinion", 0.0), ("gear", 0.5)] {
            for (side, x) in [("fore", 0.3), ("aft", -0.3)] {
                let g = format!("{body}_{side}_seat");
                let j = format!("{body}_{side}_journal");
                b.add_marker(Marker::new(&g, "ground").at([x, y, 0.0]));
                b.add_marker(Marker::new(&j, body).at([x, y, 0.0]));
                b.add_connector(
                    Bushing::new(&format!("{body}_{side}_bearing"), &g, &j)
                        .stiffness_diag([1e8, 1e9, 1e9, 0.0, 0.0, 0.0])
                        .damping_diag([1e5, 1e5, 1e5, 0.0, 0.0, 0.0]),
                );
            }
        }
        b.add_marker(Marker::new("mesh_ref", "ground"));
        b.add_connector(mesh(
            GearMesh::new("mesh", "pinion", "gear", "mesh_ref", 0.1, 0.4)
                .pressure_angle(Self::pressure_angle())
                .line_of_action_stiffness(self.k_mesh)
                .line_of_action_damping(self.c_mesh)
                .backlash(self.backlash),
        ));
        b.add_connector(ConstantLoad::torque(
            "drive",
            "pinion",
            [self.drive, 0.0, 0.0],
            LoadFrame::Global,
        ));
        b.add_connector(SpeedTorque::new(
            "load",
            "gear",
            "ground",
            TorqueLaw::Quadratic {
                t0: self.t0,
                w0: self.w0,
            },
        ));
        b
    }
}

pub use gearbox::{Mounting, ReferenceGearbox, ShaftLineModes};
