//! Force elements and loads between bodies: bushings, bearings, torsional springs,
//! prescribed speeds, loads, mounts, coupling joints.

use super::Pose;
use serde::{Deserialize, Serialize};

/// A 6x6 matrix in the order `[x, y, z, rx, ry, rz]` (N/m and N m/rad, or the damping
/// units N s/m and N m s/rad).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Matrix6Spec {
    /// Diagonal entries.
    Diagonal([f64; 6]),
    /// Full matrix, row-major, symmetric.
    Full(Box<[[f64; 6]; 6]>),
}

impl Default for Matrix6Spec {
    fn default() -> Self {
        Matrix6Spec::Diagonal([0.0; 6])
    }
}

impl Matrix6Spec {
    /// The diagonal entries.
    pub fn diagonal(&self) -> [f64; 6] {
        match self {
            Matrix6Spec::Diagonal(d) => *d,
            Matrix6Spec::Full(m) => std::array::from_fn(|i| m[i][i]),
        }
    }
    /// Set diagonal entry `i`.
    pub fn set_diagonal(&mut self, i: usize, v: f64) {
        match self {
            Matrix6Spec::Diagonal(d) => d[i] = v,
            Matrix6Spec::Full(m) => m[i][i] = v,
        }
    }
    /// All entries, row-major.
    pub fn entries(&self) -> [[f64; 6]; 6] {
        match self {
            Matrix6Spec::Diagonal(d) => {
                std::array::from_fn(|i| std::array::from_fn(|j| if i == j { d[i] } else { 0.0 }))
            }
            Matrix6Spec::Full(m) => **m,
        }
    }
}

/// A coordinate axis of an element frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AxisSpec {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl AxisSpec {
    /// 0, 1 or 2.
    pub fn index(self) -> usize {
        match self {
            AxisSpec::X => 0,
            AxisSpec::Y => 1,
            AxisSpec::Z => 2,
        }
    }
}

/// A tabulated force-deflection curve replacing one diagonal stiffness term of a bushing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveSpec {
    /// Direction, 0..6 in `[x, y, z, rx, ry, rz]`.
    pub dof: usize,
    /// Deflections (m or rad), strictly increasing.
    pub deflection: Vec<f64>,
    /// Restoring force (N or N m) at each deflection.
    pub force: Vec<f64>,
}

/// A 6-DOF bushing between two bodies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BushingSpec {
    /// Name.
    pub name: String,
    /// Reference body (deflections in its frame; put it on the non-rotating side).
    pub parent: String,
    /// Other body.
    pub child: String,
    /// Bushing frame in the parent's link frame.
    #[serde(default)]
    pub origin: Pose,
    /// Stiffness (N/m, N m/rad).
    #[serde(default)]
    pub stiffness: Matrix6Spec,
    /// Damping (N s/m, N m s/rad).
    #[serde(default)]
    pub damping: Matrix6Spec,
    /// Generalized force on the child at zero deflection (N, N m), bushing frame.
    #[serde(default)]
    pub preload: [f64; 6],
    /// Free spin axis of the bushing frame (a bearing).
    #[serde(default)]
    pub free_spin: Option<AxisSpec>,
    /// Tabulated curves.
    #[serde(default)]
    pub curves: Vec<CurveSpec>,
}

/// A linear bearing: a bushing with a free spin axis along the x axis of its frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    /// Name.
    pub name: String,
    /// Non-rotating side (housing).
    pub parent: String,
    /// Rotating side (shaft).
    pub child: String,
    /// Bearing frame in the parent's link frame; x is the shaft axis.
    #[serde(default)]
    pub origin: Pose,
    /// Radial stiffness (N/m), along y and z.
    pub radial_stiffness: f64,
    /// Axial stiffness (N/m), along x; 0 for a floating bearing.
    #[serde(default)]
    pub axial_stiffness: f64,
    /// Radial damping (N s/m).
    #[serde(default)]
    pub radial_damping: f64,
    /// Axial damping (N s/m).
    #[serde(default)]
    pub axial_damping: f64,
    /// Tilting stiffness about y and z (N m/rad).
    #[serde(default)]
    pub tilt_stiffness: f64,
    /// Tilting damping (N m s/rad).
    #[serde(default)]
    pub tilt_damping: f64,
}

/// A torsional spring-damper about the x axis of its frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TorsionalSpringSpec {
    /// Name.
    pub name: String,
    /// Reference body.
    pub parent: String,
    /// Other body.
    pub child: String,
    /// Frame in the parent's link frame; x is the twist axis.
    #[serde(default)]
    pub origin: Pose,
    /// Stiffness (N m/rad).
    pub stiffness: f64,
    /// Damping (N m s/rad).
    #[serde(default)]
    pub damping: f64,
}

/// A spin speed as a function of time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedProfileSpec {
    /// Constant speed (rad/s).
    Constant(f64),
    /// Piecewise-linear speed (rad/s) vs time (s).
    Table {
        /// Times (s), strictly increasing.
        time: Vec<f64>,
        /// Speeds (rad/s).
        speed: Vec<f64>,
    },
}

/// A prescribed spin speed of `child` relative to `parent` about the frame's x axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PrescribedSpeedSpec {
    /// Name.
    pub name: String,
    /// Reference body (usually `"ground"`).
    pub parent: String,
    /// Driven body.
    pub child: String,
    /// Frame in the parent's link frame; x is the spin axis.
    #[serde(default)]
    pub origin: Pose,
    /// Speed profile.
    pub profile: SpeedProfileSpec,
}

/// Axes a constant load is given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadFrameSpec {
    /// Global axes.
    Global,
    /// The load frame's axes (turning with the body).
    Local,
}

/// A speed-dependent torque law (relative spin speed `w`, rad/s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum TorqueLawSpec {
    /// `T = -P_max w |w| / w_max^3`.
    Propeller {
        /// Power at `w_max` (W).
        p_max: f64,
        /// Speed at maximum power (rad/s).
        w_max: f64,
        /// Blade count (dimensionless, >= 1; `None`: not given). Not part of the torque
        /// law: it gives the blade-passing excitation order (`campbell --orders
        /// blades*BODY`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        blades: Option<u32>,
    },
    /// `T = -T0 w |w| / w0^2`.
    Quadratic {
        /// Torque at `w0` (N m).
        t0: f64,
        /// Reference speed (rad/s).
        w0: f64,
    },
    /// `T = -c w`.
    Linear {
        /// Coefficient (N m s/rad).
        c: f64,
    },
    /// Tabulated `T(w)`.
    Table {
        /// Speeds (rad/s), strictly increasing.
        speed: Vec<f64>,
        /// Torques (N m).
        torque: Vec<f64>,
    },
}

/// What a load applies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum LoadKind {
    /// Constant force at the frame origin and constant torque.
    Constant {
        /// Force (N).
        force: [f64; 3],
        /// Torque (N m).
        torque: [f64; 3],
        /// Axes of `force` and `torque`.
        frame: LoadFrameSpec,
    },
    /// Torque about the frame's x axis depending on the body's spin speed relative to
    /// `reference`; the reaction acts on `reference`.
    SpeedTorque {
        /// Reference body (usually `"ground"`).
        reference: String,
        /// The law.
        law: TorqueLawSpec,
    },
}

/// A load on a body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadSpec {
    /// Name.
    pub name: String,
    /// Loaded body.
    pub body: String,
    /// Load frame in the body's link frame (point of application; x = torque axis of a
    /// speed torque).
    #[serde(default)]
    pub origin: Pose,
    /// What it applies.
    pub kind: LoadKind,
}

impl LoadSpec {
    /// The scenario's load types (`<load type="...">`), in the order of the schema.
    pub const TYPES: [&'static str; 5] = ["constant", "propeller", "quadratic", "linear", "table"];

    /// The load's type.
    pub fn type_name(&self) -> &'static str {
        match &self.kind {
            LoadKind::Constant { .. } => "constant",
            LoadKind::SpeedTorque { law, .. } => match law {
                TorqueLawSpec::Propeller { .. } => "propeller",
                TorqueLawSpec::Quadratic { .. } => "quadratic",
                TorqueLawSpec::Linear { .. } => "linear",
                TorqueLawSpec::Table { .. } => "table",
            },
        }
    }
}

/// Damping of an isolator: the element's own type (coefficients, or a damping time).
pub type MountDampingSpec = crate::elements::bushing::IsolatorDamping;

/// A cylindrical isolator between ground and a body (the reduction-gear paper (Codda et al.)
/// section 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MountSpec {
    /// Name.
    pub name: String,
    /// Supported body (the case).
    pub body: String,
    /// Isolator position in the body's link frame (m).
    pub position: [f64; 3],
    /// Isolator axis in the body's link frame.
    pub axis: [f64; 3],
    /// Axial stiffness `K_a` (N/m).
    pub axial_stiffness: f64,
    /// Radial stiffness `K_r` (N/m).
    pub radial_stiffness: f64,
    /// Damping.
    pub damping: MountDampingSpec,
    /// Preloaded so that at rest under gravity the body sits at its installed position.
    #[serde(default)]
    pub chocked: bool,
}

/// Allowed misalignments of a coupling joint (the reduction-gear paper (Codda et al.) Table
/// 2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct MisalignmentLimits {
    /// Axial (m), lower bound.
    pub dx_min: f64,
    /// Axial (m), upper bound.
    pub dx_max: f64,
    /// |dy| (m).
    pub dy: f64,
    /// |dz| (m).
    pub dz: f64,
    /// |theta_y| (rad).
    pub theta_y: f64,
    /// |theta_z| (rad).
    pub theta_z: f64,
}

/// A coupling joint: an axial spring and two bending springs in series over a length `L`
/// (the reduction-gear paper (Codda et al.) section 3.3), free in torsion. It becomes a
/// bushing with
/// `K_x = K_ax`, `K_y = K_z = K_bend / (2 L^2)`, `K_rotY = K_rotZ = K_bend / 2`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CouplingJointSpec {
    /// Name.
    pub name: String,
    /// Driving side (often `"ground"`, the turbine).
    pub parent: String,
    /// Driven side.
    pub child: String,
    /// Coupling frame in the parent's link frame; x is the shaft axis.
    #[serde(default)]
    pub origin: Pose,
    /// Axial stiffness `K_ax` (N/m).
    pub axial_stiffness: f64,
    /// Bending stiffness `K_bend` of each of the two flexible elements (N m/rad).
    pub bending_stiffness: f64,
    /// Distance `L` between the flexible elements (m).
    pub length: f64,
    /// Translational damping (N s/m), all three directions.
    #[serde(default)]
    pub translational_damping: f64,
    /// Rotational damping about y and z (N m s/rad).
    #[serde(default)]
    pub rotational_damping: f64,
    /// Allowed misalignments.
    #[serde(default)]
    pub limits: Option<MisalignmentLimits>,
}
