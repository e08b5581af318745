//! The forms of a bushing: how its stiffness and damping are given (general 6x6, or derived
//! from a bearing's, an isolator's or a coupling joint's physical numbers), their
//! parameters (named as the scenario's attributes, each with its one [`Rule`]) and the
//! diagonals derived from them.

use crate::model::{ParamInfo, Rule};

/// How a bushing's stiffness and damping are given: its parameters (named as the
/// scenario's attributes) and the role it plays. Every form but [`BushingForm::General`]
/// derives the 6x6 diagonals from a few physical numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BushingForm {
    /// Any 6x6 stiffness and damping (`<bushing>`); the diagonals are parameters.
    General,
    /// A linear bearing about the frame's x axis (`<bearing>`): stiffness
    /// `[K_a, K_r, K_r, 0, K_t, K_t]`, damping `[C_a, C_r, C_r, 0, C_t, C_t]`, free in spin.
    Bearing(BearingParams),
    /// A cylindrical isolator with its axis along the frame's x axis (`<mount>`, the
    /// reduction-gear paper (Codda et al.), section 6): stiffness `[K_a, K_r, K_r, 0, 0, 0]`.
    Isolator(IsolatorParams),
    /// A coupling joint (`<coupling_joint>`, the reduction-gear paper, section 3.3): two
    /// bending springs `K_bend` a distance `L` apart in series with the axial spring,
    /// `[K_ax, K_bend/(2 L^2), K_bend/(2 L^2), 0, K_bend/2, K_bend/2]`, free in torsion.
    CouplingJoint(CouplingJointParams),
}

/// Parameters of a linear bearing ([`BushingForm::Bearing`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct BearingParams {
    /// Radial stiffness `K_r` (N/m), along y and z.
    pub radial_stiffness: f64,
    /// Axial stiffness `K_a` (N/m); 0 for a floating bearing.
    pub axial_stiffness: f64,
    /// Radial damping (N s/m).
    pub radial_damping: f64,
    /// Axial damping (N s/m).
    pub axial_damping: f64,
    /// Tilting stiffness about y and z (N m/rad).
    pub tilt_stiffness: f64,
    /// Tilting damping (N m s/rad).
    pub tilt_damping: f64,
}

/// How an isolator's damping is given (the scenario's `<mount>` damping attributes).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum IsolatorDamping {
    /// Axial and radial coefficients (N s/m).
    Coefficients {
        /// Axial.
        axial: f64,
        /// Radial.
        radial: f64,
    },
    /// A damping time `tau` (s): `D = tau K`, axially and radially.
    Time(f64),
}

/// Parameters of a cylindrical isolator ([`BushingForm::Isolator`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsolatorParams {
    /// Axial stiffness `K_a` (N/m).
    pub axial_stiffness: f64,
    /// Radial stiffness `K_r` (N/m).
    pub radial_stiffness: f64,
    /// Damping.
    pub damping: IsolatorDamping,
}

/// Parameters of a coupling joint ([`BushingForm::CouplingJoint`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CouplingJointParams {
    /// Axial stiffness `K_ax` (N/m).
    pub axial_stiffness: f64,
    /// Bending stiffness `K_bend` of each flexible element (N m/rad).
    pub bending_stiffness: f64,
    /// Distance `L` between the flexible elements (m).
    pub length: f64,
    /// Translational damping (N s/m), all three directions.
    pub translational_damping: f64,
    /// Rotational damping about y and z (N m s/rad).
    pub rotational_damping: f64,
}

const N_M: &str = "N/m";
const NS_M: &str = "N s/m";
const NM_RAD: &str = "N m/rad";
const NMS_RAD: &str = "N m s/rad";

/// The parameters of a general bushing: diagonal stiffness, damping and preload (the
/// rules of the matrices' diagonals).
pub const GENERAL_PARAMS: [ParamInfo; 18] = [
    ParamInfo::new("stiffness_x", N_M, Rule::NonNegative),
    ParamInfo::new("stiffness_y", N_M, Rule::NonNegative),
    ParamInfo::new("stiffness_z", N_M, Rule::NonNegative),
    ParamInfo::new("stiffness_rx", NM_RAD, Rule::NonNegative),
    ParamInfo::new("stiffness_ry", NM_RAD, Rule::NonNegative),
    ParamInfo::new("stiffness_rz", NM_RAD, Rule::NonNegative),
    ParamInfo::new("damping_x", NS_M, Rule::NonNegative),
    ParamInfo::new("damping_y", NS_M, Rule::NonNegative),
    ParamInfo::new("damping_z", NS_M, Rule::NonNegative),
    ParamInfo::new("damping_rx", NMS_RAD, Rule::NonNegative),
    ParamInfo::new("damping_ry", NMS_RAD, Rule::NonNegative),
    ParamInfo::new("damping_rz", NMS_RAD, Rule::NonNegative),
    ParamInfo::new("preload_x", "N", Rule::Finite),
    ParamInfo::new("preload_y", "N", Rule::Finite),
    ParamInfo::new("preload_z", "N", Rule::Finite),
    ParamInfo::new("preload_rx", "N m", Rule::Finite),
    ParamInfo::new("preload_ry", "N m", Rule::Finite),
    ParamInfo::new("preload_rz", "N m", Rule::Finite),
];

/// The parameters of a linear bearing, with the rules the scenario reader applies too.
pub const BEARING_PARAMS: [ParamInfo; 6] = [
    ParamInfo::new("radial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("axial_stiffness", N_M, Rule::NonNegative),
    ParamInfo::new("radial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("axial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("tilt_stiffness", NM_RAD, Rule::NonNegative),
    ParamInfo::new("tilt_damping", NMS_RAD, Rule::NonNegative),
];

/// The parameters of an isolator with damping coefficients (then its preload).
pub const ISOLATOR_PARAMS: [ParamInfo; 7] = [
    ParamInfo::new("axial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("radial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("axial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("radial_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("preload_x", "N", Rule::Finite),
    ParamInfo::new("preload_y", "N", Rule::Finite),
    ParamInfo::new("preload_z", "N", Rule::Finite),
];

/// The parameters of an isolator with a damping time (then its preload).
pub const ISOLATOR_TIME_PARAMS: [ParamInfo; 6] = [
    ParamInfo::new("axial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("radial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("damping_time", "s", Rule::NonNegative),
    ParamInfo::new("preload_x", "N", Rule::Finite),
    ParamInfo::new("preload_y", "N", Rule::Finite),
    ParamInfo::new("preload_z", "N", Rule::Finite),
];

/// The parameters of a coupling joint.
pub const COUPLING_JOINT_PARAMS: [ParamInfo; 5] = [
    ParamInfo::new("axial_stiffness", N_M, Rule::Positive),
    ParamInfo::new("bending_stiffness", NM_RAD, Rule::Positive),
    ParamInfo::new("length", "m", Rule::Positive),
    ParamInfo::new("translational_damping", NS_M, Rule::NonNegative),
    ParamInfo::new("rotational_damping", NMS_RAD, Rule::NonNegative),
];

impl BushingForm {
    /// Its parameters.
    pub fn params(&self) -> &'static [ParamInfo] {
        match self {
            BushingForm::General => &GENERAL_PARAMS,
            BushingForm::Bearing(_) => &BEARING_PARAMS,
            BushingForm::Isolator(IsolatorParams {
                damping: IsolatorDamping::Coefficients { .. },
                ..
            }) => &ISOLATOR_PARAMS,
            BushingForm::Isolator(_) => &ISOLATOR_TIME_PARAMS,
            BushingForm::CouplingJoint(_) => &COUPLING_JOINT_PARAMS,
        }
    }

    /// The stiffness and damping diagonals of a derived form (`None` for the general one).
    pub fn diagonals(&self) -> Option<([f64; 6], [f64; 6])> {
        match *self {
            BushingForm::General => None,
            BushingForm::Bearing(p) => {
                let (kr, ka, kt) = (p.radial_stiffness, p.axial_stiffness, p.tilt_stiffness);
                let (cr, ca, ct) = (p.radial_damping, p.axial_damping, p.tilt_damping);
                Some(([ka, kr, kr, 0.0, kt, kt], [ca, cr, cr, 0.0, ct, ct]))
            }
            BushingForm::Isolator(p) => {
                let (ka, kr) = (p.axial_stiffness, p.radial_stiffness);
                let (da, dr) = match p.damping {
                    IsolatorDamping::Coefficients { axial, radial } => (axial, radial),
                    IsolatorDamping::Time(t) => (t * ka, t * kr),
                };
                Some(([ka, kr, kr, 0.0, 0.0, 0.0], [da, dr, dr, 0.0, 0.0, 0.0]))
            }
            BushingForm::CouplingJoint(p) => {
                let kl = p.bending_stiffness / (2.0 * p.length * p.length);
                let kr = p.bending_stiffness / 2.0;
                let (ct, cr) = (p.translational_damping, p.rotational_damping);
                Some((
                    [p.axial_stiffness, kl, kl, 0.0, kr, kr],
                    [ct, ct, ct, 0.0, cr, cr],
                ))
            }
        }
    }

    /// The form's own value of its parameter `i` (not the preload).
    pub(super) fn value(&self, i: usize) -> Option<f64> {
        match *self {
            BushingForm::General => None,
            BushingForm::Bearing(p) => [
                p.radial_stiffness,
                p.axial_stiffness,
                p.radial_damping,
                p.axial_damping,
                p.tilt_stiffness,
                p.tilt_damping,
            ]
            .get(i)
            .copied(),
            BushingForm::Isolator(p) => match (i, p.damping) {
                (0, _) => Some(p.axial_stiffness),
                (1, _) => Some(p.radial_stiffness),
                (2, IsolatorDamping::Coefficients { axial, .. }) => Some(axial),
                (3, IsolatorDamping::Coefficients { radial, .. }) => Some(radial),
                (2, IsolatorDamping::Time(t)) => Some(t),
                _ => None,
            },
            BushingForm::CouplingJoint(p) => [
                p.axial_stiffness,
                p.bending_stiffness,
                p.length,
                p.translational_damping,
                p.rotational_damping,
            ]
            .get(i)
            .copied(),
        }
    }

    /// Set the form's own parameter `i`; `false` if `i` is not one (a preload).
    pub(super) fn set(&mut self, i: usize, v: f64) -> bool {
        match self {
            BushingForm::General => return false,
            BushingForm::Bearing(p) => match i {
                0 => p.radial_stiffness = v,
                1 => p.axial_stiffness = v,
                2 => p.radial_damping = v,
                3 => p.axial_damping = v,
                4 => p.tilt_stiffness = v,
                5 => p.tilt_damping = v,
                _ => return false,
            },
            BushingForm::Isolator(p) => match (i, &mut p.damping) {
                (0, _) => p.axial_stiffness = v,
                (1, _) => p.radial_stiffness = v,
                (2, IsolatorDamping::Coefficients { axial, .. }) => *axial = v,
                (3, IsolatorDamping::Coefficients { radial, .. }) => *radial = v,
                (2, IsolatorDamping::Time(t)) => *t = v,
                _ => return false,
            },
            BushingForm::CouplingJoint(p) => match i {
                0 => p.axial_stiffness = v,
                1 => p.bending_stiffness = v,
                2 => p.length = v,
                3 => p.translational_damping = v,
                4 => p.rotational_damping = v,
                _ => return false,
            },
        }
        true
    }

    /// Index of the first preload parameter in [`BushingForm::params`].
    pub(super) fn preload_start(&self) -> usize {
        self.params()
            .iter()
            .position(|p| p.name.starts_with("preload_"))
            .unwrap_or(usize::MAX)
    }
}
