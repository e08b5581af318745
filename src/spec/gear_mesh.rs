//! Gear meshes (the reduction-gear paper (Codda et al.) section 3.6); built into
//! [`crate::elements::gear_mesh::GearMesh`].

use super::Pose;
use crate::elements::iso6336::GearPair;
use serde::{Deserialize, Serialize};

pub use crate::elements::gear_mesh::MeshKind;

/// Pressure angle, in the transverse or the normal plane.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PressureAngleSpec {
    /// Transverse pressure angle (rad).
    Transverse(f64),
    /// Normal pressure angle (rad), with the helix angle below.
    Normal(f64),
}

/// Hand of a single-helical gear (of the pinion).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HandSpec {
    /// Left hand.
    Left,
    /// Right hand.
    Right,
}

/// Tooth form along the face.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum HelixSpec {
    /// Straight teeth.
    Spur,
    /// Single helical: axial force and tilting moments.
    Single {
        /// Helix angle (rad).
        helix_angle: f64,
        /// Pinion hand.
        hand: HandSpec,
    },
    /// Double helical: no net axial force.
    Double {
        /// Helix angle (rad).
        helix_angle: f64,
    },
}

/// ISO 6336-1 gear geometry for the mesh stiffness
/// ([`crate::elements::iso6336::GearPair`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Iso6336Spec {
    /// Normal module (m).
    pub normal_module: f64,
    /// Teeth of pinion and gear.
    pub teeth: [u32; 2],
    /// Face width (m).
    pub face_width: f64,
    /// Profile shift coefficients.
    #[serde(default)]
    pub profile_shift: [f64; 2],
    /// Young's moduli of pinion and gear (Pa).
    pub elastic_modulus: [f64; 2],
}

/// How the mesh stiffness is given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshStiffnessSpec {
    /// Torsional stiffness referred to the pinion (N m/rad).
    Torsional(f64),
    /// Stiffness along the line of action (N/m).
    LineOfAction(f64),
    /// From ISO 6336-1 geometry.
    Iso6336(Iso6336Spec),
}

/// How the mesh damping is given.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshDampingSpec {
    /// Torsional damping referred to the pinion (N m s/rad).
    Torsional(f64),
    /// Damping along the line of action (N s/m).
    LineOfAction(f64),
    /// Fraction of critical damping of the mesh's two-inertia torsional mode.
    Ratio(f64),
}

/// One harmonic over the mesh cycle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarmonicSpec {
    /// Order (multiple of the mesh frequency), >= 1.
    pub order: u32,
    /// Amplitude: relative (stiffness variation) or rad (static TE, referred to the pinion).
    pub amplitude: f64,
    /// Phase (rad).
    #[serde(default)]
    pub phase: f64,
}

/// Which flanks of a mesh can carry load.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FlanksSpec {
    /// Both flanks, with the backlash as a dead zone between them.
    #[default]
    Both,
    /// Only the positive flank (pinion pushing the gear in the +x sense of the mesh frame).
    Positive,
    /// Only the negative flank.
    Negative,
    /// Only the flank the pinion drives on, from its initial spin direction (a drive that
    /// does not reverse: the paper's law).
    DrivingPinion,
}

/// A gear mesh (the reduction-gear paper (Codda et al.) section 3.6). Spin axes are the
/// link frames' x axes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearMeshSpec {
    /// Name.
    pub name: String,
    /// Pinion body.
    pub pinion: String,
    /// Gear body.
    pub gear: String,
    /// Carrier body (the case both are mounted in), or `"ground"`.
    pub carrier: String,
    /// A frame in the carrier's link frame whose origin lies in the mesh plane.
    #[serde(default)]
    pub origin: Pose,
    /// External or internal.
    pub kind: MeshKind,
    /// Pitch radius of the pinion (m).
    pub pinion_radius: f64,
    /// Pitch radius of the gear (m).
    pub gear_radius: f64,
    /// Pressure angle.
    pub pressure_angle: PressureAngleSpec,
    /// Spur, single or double helical.
    pub helix: HelixSpec,
    /// Stiffness.
    pub stiffness: MeshStiffnessSpec,
    /// Damping.
    pub damping: MeshDampingSpec,
    /// Total backlash along the line of action (m), 0 for none.
    #[serde(default)]
    pub backlash: f64,
    /// Which flanks can carry load.
    #[serde(default)]
    pub flanks: FlanksSpec,
    /// Number of pinion teeth (needed for mesh-cycle harmonics: the mesh frequency is
    /// `teeth x pinion speed`); taken from the ISO 6336 geometry if absent.
    #[serde(default)]
    pub pinion_teeth: Option<u32>,
    /// Relative mesh-stiffness variation harmonics.
    #[serde(default)]
    pub stiffness_harmonics: Vec<HarmonicSpec>,
    /// Static transmission-error harmonics.
    #[serde(default)]
    pub te_harmonics: Vec<HarmonicSpec>,
}

impl GearMeshSpec {
    /// The pinion's tooth count: `pinion_teeth`, or else the ISO 6336 geometry's (`None`
    /// when neither gives it). The mesh (tooth-passing) frequency is `teeth x pinion speed`.
    pub fn pinion_tooth_count(&self) -> Option<u32> {
        match &self.stiffness {
            MeshStiffnessSpec::Iso6336(i) => self.pinion_teeth.or(Some(i.teeth[0])),
            _ => self.pinion_teeth,
        }
        .filter(|z| *z > 0)
    }
    /// The ISO 6336-1 gear pair of geometry `i` with this mesh's pressure and helix angles
    /// (spur: the transverse pressure angle is the normal one).
    pub fn iso_pair(&self, i: &Iso6336Spec) -> GearPair {
        let mut pair = GearPair::spur(i.normal_module, i.teeth[0], i.teeth[1], i.face_width);
        pair.profile_shift = i.profile_shift;
        pair.elastic_modulus = i.elastic_modulus;
        pair.normal_pressure_angle = match self.pressure_angle {
            PressureAngleSpec::Normal(a) | PressureAngleSpec::Transverse(a) => a,
        };
        pair.helix_angle = match self.helix {
            HelixSpec::Spur => 0.0,
            HelixSpec::Single { helix_angle, .. } | HelixSpec::Double { helix_angle } => {
                helix_angle
            }
        };
        pair
    }
}
