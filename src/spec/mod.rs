//! [`ModelSpec`]: the plain-data description of a model, with the user's names and SI
//! units, as a scenario file holds it (DESIGN.md: scenario -> ModelSpec -> compile -> Model).
//!
//! Everything here is (de)serialisable data; nothing is resolved. Bodies are placed by their
//! initial global pose (URDF link frames); two-body elements attach URDF-style: a frame
//! `origin` given in the `parent` body's link frame, attached to both `parent` and `child`
//! at the initial configuration. `"ground"` is the fixed frame (global axes).
//!
//! [`ModelSpec::to_builder`] turns a spec into a [`ModelBuilder`](crate::model::ModelBuilder)
//! (see [`build`]); [`ModelSpec::validate`] checks what the engine cannot (references,
//! positive stiffnesses, gear axes, flexible-body stations) and [`ModelSpec::warnings`]
//! lists values that are legal but probably in the wrong unit.
//!
//! ```
//! use driveline::spec::*;
//!
//! let mut spec = ModelSpec::new("one_disk");
//! spec.bodies.push(BodySpec::new(
//!     "disk",
//!     MassSpec::Inertial(InertialSpec::new(10.0, [0.5, 0.25, 0.25])),
//! ));
//! spec.joints.push(JointSpec::revolute("bearing", "ground", "disk", [1.0, 0.0, 0.0]));
//! let model = spec.to_builder()?.compile()?;
//! assert_eq!(model.n_dof(), 6);
//! assert_eq!(model.n_multipliers(), 5);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod analysis;
pub mod assets;
pub mod attributes;
mod body;
pub mod build;
mod build_couplings;
mod build_elements;
pub mod chock;
pub use build_elements::{flexible_body_masses, flexible_body_reduction};
mod connector;
mod coupling;
mod dim;
pub mod error;
mod flexible;
mod gear_mesh;
mod items;
pub mod mass_properties;
pub mod pose;
mod validate;
mod validate_elements;
mod validate_flexible;
mod warnings;

pub use analysis::*;
pub use assets::{AssetError, AssetSource, Assets};
pub use body::*;
pub use connector::*;
pub use coupling::*;
pub use dim::Dim;
pub use error::{SpecError, SpecWarning};
pub use flexible::*;
pub use gear_mesh::*;
pub use items::ElementKind;
pub use pose::Pose;

use serde::{Deserialize, Serialize};

/// The fixed frame's name, usable wherever a body is referenced.
pub const GROUND: &str = "ground";

/// A complete model description.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// Model name (`<robot name>`).
    pub name: String,
    /// Gravity (m/s^2), global.
    #[serde(default)]
    pub gravity: [f64; 3],
    /// Named visual materials.
    #[serde(default)]
    pub materials: Vec<MaterialSpec>,
    /// Rigid bodies (URDF links).
    #[serde(default)]
    pub bodies: Vec<BodySpec>,
    /// Named frames on bodies (for loads and outputs).
    #[serde(default)]
    pub markers: Vec<MarkerSpec>,
    /// Ideal joints: fixed (flange) and revolute (ideal bearing).
    #[serde(default)]
    pub joints: Vec<JointSpec>,
    /// 6-DOF bushings.
    #[serde(default)]
    pub bushings: Vec<BushingSpec>,
    /// Linear bearings (bushings with a free spin axis).
    #[serde(default)]
    pub bearings: Vec<BearingSpec>,
    /// Torsional spring-dampers.
    #[serde(default)]
    pub torsional_springs: Vec<TorsionalSpringSpec>,
    /// Prescribed spin speeds.
    #[serde(default)]
    pub prescribed_speeds: Vec<PrescribedSpeedSpec>,
    /// Loads.
    #[serde(default)]
    pub loads: Vec<LoadSpec>,
    /// Cylindrical isolators between ground and a body.
    #[serde(default)]
    pub mounts: Vec<MountSpec>,
    /// Coupling joints (the reduction-gear paper, section 3.3).
    #[serde(default)]
    pub coupling_joints: Vec<CouplingJointSpec>,
    /// Couplings (flange, gear, disc, diaphragm, fluid, elastomeric; the couplings paper, the UUV shaft paper).
    #[serde(default)]
    pub couplings: Vec<CouplingSpec>,
    /// Hertzian ball bearings (the UUV shaft paper, eq. 1-3).
    #[serde(default)]
    pub ball_bearings: Vec<BallBearingSpec>,
    /// Gear meshes.
    #[serde(default)]
    pub gear_meshes: Vec<GearMeshSpec>,
    /// Quill-shaft beams between two bodies.
    #[serde(default)]
    pub quill_shafts: Vec<QuillShaftSpec>,
    /// Flexible bodies (Craig-Bampton superelements).
    #[serde(default)]
    pub flexible_bodies: Vec<FlexibleBodySpec>,
    /// Analysis settings.
    #[serde(default)]
    pub analysis: AnalysisSpec,
    /// Outputs (sensors) wanted.
    #[serde(default)]
    pub outputs: Vec<OutputSpec>,
    /// Where the assets it refers to (meshes, matrices) come from.
    #[serde(skip)]
    pub assets: Assets,
}

impl ModelSpec {
    /// An empty spec called `name` with default analysis settings and no gravity.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.into(),
            ..Default::default()
        }
    }
}
