//! Quill shafts and flexible bodies (shaft lines).

use super::Pose;
use serde::{Deserialize, Serialize};

/// A quill shaft: a beam from a frame on `parent` along its x axis to `child`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuillShaftSpec {
    /// Name.
    pub name: String,
    /// Body at end A.
    pub parent: String,
    /// Body at end B.
    pub child: String,
    /// Frame of end A in the parent's link frame; the beam runs along its +x.
    #[serde(default)]
    pub origin: Pose,
    /// Length (m).
    pub length: f64,
    /// Outer diameter (m).
    pub outer_diameter: f64,
    /// Bore (m), 0 for solid.
    #[serde(default)]
    pub inner_diameter: f64,
    /// Young's modulus (Pa).
    pub youngs_modulus: f64,
    /// Shear modulus (Pa).
    pub shear_modulus: f64,
    /// Density (kg/m^3).
    pub density: f64,
    /// Add half the beam's mass to each end body (false: already included in them).
    #[serde(default)]
    pub split_mass: bool,
    /// Stiffness-proportional damping `beta` (s): `C = beta K` (0: undamped).
    #[serde(default)]
    pub damping_time: f64,
}

/// A beam segment of a flexible body's line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    /// Start station (m along the line).
    pub x_start: f64,
    /// End station (m).
    pub x_end: f64,
    /// Outer diameter (m).
    pub outer_diameter: f64,
    /// Bore (m).
    #[serde(default)]
    pub inner_diameter: f64,
    /// Young's modulus (Pa).
    pub youngs_modulus: f64,
    /// Shear modulus (Pa).
    pub shear_modulus: f64,
    /// Density (kg/m^3).
    pub density: f64,
    /// Largest element length (m).
    pub max_element_length: f64,
}

/// A lumped mass on a flexible body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassSpec {
    /// Name.
    pub name: String,
    /// Station (m).
    pub station: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Polar inertia (kg m^2).
    #[serde(default)]
    pub polar_inertia: f64,
    /// Diametral inertia (kg m^2).
    #[serde(default)]
    pub diametral_inertia: f64,
}

/// A node of an imported FE model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeNodeSpec {
    /// Station (m along the line) the node is at.
    pub station: f64,
    /// Index of its first DOF in the matrices (0-based; 6 DOFs ux uy uz rx ry rz follow).
    pub first_dof: usize,
}

/// The structural model of a flexible body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FlexModelSpec {
    /// Meshed from a beam-line description.
    BeamLine {
        /// Segments, contiguous.
        segments: Vec<SegmentSpec>,
        /// Lumped masses.
        point_masses: Vec<PointMassSpec>,
    },
    /// Imported Matrix Market mass and stiffness matrices.
    Imported {
        /// Mass matrix file.
        mass_file: String,
        /// Stiffness matrix file.
        stiffness_file: String,
        /// Node/DOF map.
        nodes: Vec<FeNodeSpec>,
    },
}

/// How a flexible body's interface is joined to a rigid body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum InterfaceConnection {
    /// Rigidly (a flange).
    Fixed,
    /// Through a bushing, stiffness and damping diagonal in the line's axes.
    Bushing {
        /// Stiffness (N/m, N m/rad).
        stiffness: [f64; 6],
        /// Damping (N s/m, N m s/rad).
        damping: [f64; 6],
    },
}

/// An interface node of a flexible body joined to a body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InterfaceSpec {
    /// Name.
    pub name: String,
    /// Station (m).
    pub station: f64,
    /// Body it is joined to.
    pub body: String,
    /// How.
    pub connection: InterfaceConnection,
}

/// Kind of a bearing support on a flexible body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SupportKind {
    /// Lateral displacements fixed.
    Lateral,
    /// Lateral and axial displacements fixed (thrust bearing).
    LateralAxial,
}

/// A rigid bearing constraint at a station of a flexible body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSpec {
    /// Name.
    pub name: String,
    /// Station (m).
    pub station: f64,
    /// Kind.
    pub kind: SupportKind,
}

/// Fixed-interface normal modes kept in the Craig-Bampton reduction.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeSelection {
    /// This many modes.
    Count(usize),
    /// All modes below this frequency (Hz), never splitting a cluster.
    Cutoff(f64),
}

/// A flexible body (shaft line).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlexibleBodySpec {
    /// Name.
    pub name: String,
    /// Global frame of the line: stations are measured along its x axis from its origin.
    #[serde(default)]
    pub origin: Pose,
    /// Structural model.
    pub model: FlexModelSpec,
    /// Interface nodes.
    pub interfaces: Vec<InterfaceSpec>,
    /// Bearing constraints.
    pub supports: Vec<SupportSpec>,
    /// Mode selection.
    pub modes: ModeSelection,
    /// Modal damping ratio.
    #[serde(default)]
    pub modal_damping: f64,
}
