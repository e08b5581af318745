//! Couplings (the couplings paper, "Modeling of ... couplings"; the UUV shaft paper eq. 4-6)
//! and Hertzian ball bearings (the UUV shaft paper eq. 1-3) as spec items: plain data with
//! SI values, turned into the element types of [`crate::elements::coupling`] and
//! [`crate::elements::bearing::ball_element`] by [`ModelSpec::to_builder`] (see
//! `build_couplings`).
//!
//! Both attach like the other two-body elements: a frame `origin` in the parent's link
//! frame whose x axis is the shaft (bearing) axis, attached to both bodies at the initial
//! configuration. For a coupling the parent is the driving side (marker A), for a ball
//! bearing the parent is the housing (outer ring, often `"ground"`) and the child the shaft
//! (inner ring).
//!
//! ```
//! use driveline::spec::*;
//! let mut spec = ModelSpec::new("hub_on_coupling");
//! spec.bodies.push(BodySpec::new(
//!     "hub",
//!     MassSpec::Inertial(InertialSpec::new(1.0, [1e-3, 6e-4, 6e-4])),
//! ));
//! spec.couplings.push(CouplingSpec {
//!     name: "coupling".into(),
//!     parent: "ground".into(),
//!     child: "hub".into(),
//!     origin: Pose::default(),
//!     kind: CouplingKindSpec::Elastomeric {
//!         axial: SpringDamperSpec::new(2.0e5, 0.0),
//!         radial: SpringDamperSpec::new(1.0e6, 0.0),
//!         bending: SpringDamperSpec::new(2.0e3, 0.0),
//!         torsion: SpringDamperSpec::new(300.0 * 180.0 / std::f64::consts::PI, 0.0),
//!     },
//! });
//! let model = spec.to_builder()?.compile()?;
//! assert_eq!(model.n_dof(), 6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use super::*;
use crate::elements::bearing::hertz_ball::{
    Arrangement, BallBearing, BallBearingGeometry, BearingError,
};
use crate::elements::coupling::diaphragm::DiaphragmPlate;
use crate::elements::coupling::fluid::SpeedSource;

/// A linear spring-damper pair (N/m and N s/m, or N m/rad and N m s/rad).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringDamperSpec {
    /// Stiffness.
    #[serde(default)]
    pub stiffness: f64,
    /// Viscous damping.
    #[serde(default)]
    pub damping: f64,
}

impl SpringDamperSpec {
    /// A spring-damper.
    pub fn new(stiffness: f64, damping: f64) -> Self {
        Self { stiffness, damping }
    }
}

/// Axial lock-up and sliding of a gear coupling (the couplings paper: the teeth slide axially "so long
/// as the axial force is larger than the frictional force").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearAxialSpec {
    /// Lock-up spring (N/m).
    pub stiffness: f64,
    /// Damping of the locked spring (N s/m).
    #[serde(default)]
    pub damping: f64,
    /// Tooth friction coefficient.
    pub friction: f64,
    /// Pitch radius of the teeth (m).
    pub pitch_radius: f64,
    /// Pressure angle (rad).
    pub pressure_angle: f64,
    /// Torque-independent friction force (N).
    #[serde(default)]
    pub friction_force: f64,
}

/// Mancuso's moments of a misaligned gear coupling (the couplings paper, Fig. 24).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MancusoSpec {
    /// Tooth friction coefficient `mu`.
    pub friction: f64,
    /// Pitch radius `R` (m).
    pub pitch_radius: f64,
    /// Angle `chi` subtended by the tooth contact range (rad).
    pub contact_angle: f64,
    /// Hub tooth crowning radius `R_c` (m).
    pub crown_radius: f64,
    /// Switch-on sharpness angle `psi_s` (rad).
    pub sharpness: f64,
}

/// The speed that selects a fluid coupling's coefficients: the element's own type.
pub type FluidSpeedSpec = SpeedSource;

/// Which coupling, with its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum CouplingKindSpec {
    /// Rigid flange: a fixed joint in the multibody model (the couplings paper, Fig. 21; the
    /// reduced-diameter equivalent is for beam and transfer-matrix models).
    Flange,
    /// Gear (dental) coupling: moment release with a lumped bending spring, tooth torsion
    /// outside a backlash, optional axial friction and Mancuso moments (the couplings paper, Figs.
    /// 24-26).
    Gear {
        /// Radial spring-damper (the teeth carry shear).
        radial: SpringDamperSpec,
        /// Lumped bending spring of the release (N m/rad; 0 = pure release).
        bending: SpringDamperSpec,
        /// Tooth torsional spring-damper (N m/rad).
        torsion: SpringDamperSpec,
        /// Total torsional backlash (rad).
        #[serde(default)]
        backlash: f64,
        /// Smoothing sharpness of the backlash dead zone (rad; > 0 with backlash).
        #[serde(default)]
        smoothing: f64,
        /// Axial lock-up and sliding (none: no axial transmission).
        #[serde(default)]
        axial: Option<GearAxialSpec>,
        /// Mancuso's friction moments.
        #[serde(default)]
        mancuso: Option<MancusoSpec>,
    },
    /// Disc coupling: tabulated axial force-deflection (the couplings paper, Fig. 31).
    Disc {
        /// Axial deflections (m), increasing.
        deflection: Vec<f64>,
        /// Restoring forces (N), with the sign of the deflection.
        force: Vec<f64>,
        /// Axial damping (N s/m).
        #[serde(default)]
        axial_damping: f64,
        /// Radial spring-damper.
        radial: SpringDamperSpec,
        /// Bending spring-damper on the tilt.
        bending: SpringDamperSpec,
        /// Torsional spring-damper.
        torsion: SpringDamperSpec,
    },
    /// Diaphragm coupling: circular-plate bending and axial stiffness (the couplings paper, Figs.
    /// 28-29), optionally an axial stiffness table against speed (Fig. 30).
    Diaphragm {
        /// The plate.
        plate: DiaphragmPlate,
        /// Speeds (rad/s) of the axial stiffness table (empty: the plate's static value).
        #[serde(default)]
        speed: Vec<f64>,
        /// Axial stiffnesses (N/m) at those speeds.
        #[serde(default)]
        axial_stiffness: Vec<f64>,
        /// Axial damping (N s/m), used with the table.
        #[serde(default)]
        axial_damping: f64,
        /// Radial spring-damper.
        radial: SpringDamperSpec,
        /// Bending damping (the stiffness comes from the plate).
        #[serde(default)]
        bending_damping: f64,
        /// Torsional spring-damper.
        torsion: SpringDamperSpec,
    },
    /// Fluid coupling: speed-dependent torsional stiffness and damping between impeller
    /// (parent) and runner (child), no bending, shear or axial transfer (Figs. 33-34).
    Fluid {
        /// Speeds (rad/s), increasing.
        speed: Vec<f64>,
        /// Torsional stiffness (N m/rad) at those speeds.
        stiffness: Vec<f64>,
        /// Torsional damping (N m s/rad) at those speeds.
        damping: Vec<f64>,
        /// The speed that selects the coefficients.
        source: FluidSpeedSpec,
        /// Steady slip of the operating point (rad/s).
        #[serde(default)]
        slip: f64,
    },
    /// Flexible (elastomeric) coupling: a 6-DOF linear spring-damper (the UUV shaft paper, eq. 4-6).
    Elastomeric {
        /// Axial.
        axial: SpringDamperSpec,
        /// Radial (both lateral directions).
        radial: SpringDamperSpec,
        /// Bending on the tilt.
        bending: SpringDamperSpec,
        /// Torsion.
        torsion: SpringDamperSpec,
    },
}

impl CouplingKindSpec {
    /// The scenario's coupling types (`type="..."`), in the order of the schema.
    pub const TYPES: [&'static str; 6] = [
        "flange",
        "gear",
        "disc",
        "diaphragm",
        "fluid",
        "elastomeric",
    ];

    /// The scenario name of the type (`type="..."`).
    pub fn type_name(&self) -> &'static str {
        Self::TYPES[match self {
            CouplingKindSpec::Flange => 0,
            CouplingKindSpec::Gear { .. } => 1,
            CouplingKindSpec::Disc { .. } => 2,
            CouplingKindSpec::Diaphragm { .. } => 3,
            CouplingKindSpec::Fluid { .. } => 4,
            CouplingKindSpec::Elastomeric { .. } => 5,
        }]
    }

    /// The linear torsional spring-damper of the coupling at rest, `(k, c)` (N m/rad,
    /// N m s/rad), for linear torsional analyses: `None` for a rigid flange. A fluid
    /// coupling's tables are read at speed 0, a gear coupling's backlash is ignored (use
    /// [`crate::elements::coupling::linearization`] for an amplitude-dependent value).
    pub fn torsion_at_rest(&self) -> Option<(f64, f64)> {
        match self {
            CouplingKindSpec::Flange => None,
            CouplingKindSpec::Gear { torsion, .. }
            | CouplingKindSpec::Disc { torsion, .. }
            | CouplingKindSpec::Diaphragm { torsion, .. }
            | CouplingKindSpec::Elastomeric { torsion, .. } => {
                Some((torsion.stiffness, torsion.damping))
            }
            CouplingKindSpec::Fluid {
                speed,
                stiffness,
                damping,
                ..
            } => {
                let k = crate::math::table::Table::new(speed.clone(), stiffness.clone()).ok()?;
                let c = crate::math::table::Table::new(speed.clone(), damping.clone()).ok()?;
                Some((k.eval(0.0), c.eval(0.0)))
            }
        }
    }
}

/// A coupling between two bodies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CouplingSpec {
    /// Name.
    pub name: String,
    /// Driving side (marker A).
    pub parent: String,
    /// Driven side (marker B).
    pub child: String,
    /// Coupling frame in the parent's link frame; x is the shaft axis.
    #[serde(default)]
    pub origin: Pose,
    /// Type and parameters.
    pub kind: CouplingKindSpec,
}

/// Where a ball bearing's geometry comes from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum BallBearingSource {
    /// The UUV shaft paper's Table 1 entry `#n`, 1 to 4 ([`BallBearing::uuv_table1`]).
    Table1(usize),
    /// Explicit geometry and materials.
    Geometry(BallBearingGeometry),
}

impl BallBearingSource {
    /// The bearing model.
    pub fn bearing(&self) -> Result<BallBearing, BearingError> {
        match self {
            BallBearingSource::Table1(n) => BallBearing::uuv_table1(*n),
            BallBearingSource::Geometry(g) => BallBearing::new(*g),
        }
    }
}

/// A Hertzian ball bearing between a housing (outer ring) and a shaft (inner ring).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallBearingSpec {
    /// Name.
    pub name: String,
    /// Housing body (outer ring), often `"ground"`.
    pub parent: String,
    /// Shaft body (inner ring).
    pub child: String,
    /// Bearing frame in the parent's link frame; x is the bearing axis.
    #[serde(default)]
    pub origin: Pose,
    /// Geometry.
    pub source: BallBearingSource,
    /// Viscous damping of the translations (N s/m, the UUV shaft paper eq. 1).
    #[serde(default)]
    pub damping: f64,
    /// Azimuth of ball 0 from +y towards +z (rad).
    #[serde(default)]
    pub cage_angle: f64,
}

/// A deep-groove geometry of steel balls and rings (the defaults of the scenario reader).
pub fn deep_groove_steel(
    pitch_diameter: f64,
    ball_count: usize,
    ball_diameter: f64,
    inner_groove_radius: f64,
    outer_groove_radius: f64,
    radial_clearance: f64,
) -> BallBearingGeometry {
    use crate::elements::bearing::hertz_ball::Material;
    BallBearingGeometry {
        pitch_diameter,
        ball_count,
        ball_diameter,
        inner_groove_radius,
        outer_groove_radius,
        arrangement: Arrangement::DeepGroove { radial_clearance },
        ball_material: Material::STEEL,
        ring_material: Material::STEEL,
    }
}
