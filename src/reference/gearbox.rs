//! The reference propulsion train of `docs/reference-gearbox.md` (the reduction-gear paper), as a scenario
//! description ([`ModelSpec`]): twin gas turbines, a locked-train double-helical gearbox (2
//! input shafts with their high-speed pinions, 4 first-reduction gears, 4 quill shafts, 4
//! low-speed pinions, the bull gear 2RG), the case hard-mounted or on 8 chocked isolators,
//! and the 109 m flexible shaft line with its thrust bearing, ten line bearings and the
//! propeller. Every number is the reference document's; the scenario files
//! `scenarios/hard_mounted.urdf` and `scenarios/resilient.urdf` are this spec written out
//! (a test keeps them equal).
//!
//! Modelling choices where the document leaves room (all documented in the README):
//! the propeller is a rigid body rigidly joined to the line's last node (equivalent to a
//! lumped mass there, and it lets the propeller law act on it); bearing axial damping is the
//! radial damping scaled by the stiffness ratio; the shaft line has 2 % modal damping on its
//! fixed-interface modes.

use crate::analyses::suspension::{REFERENCE_DAMPING_TIME, SuspensionDesign};
use crate::analyses::synthesis::{
    LoadConstraint, Synthesis, SynthesisError, SynthesisOptions, SynthesisResult,
};
use crate::error::Error;
use crate::model::Model;
use crate::reference::shaft_line;
use crate::spec::*;
use std::f64::consts::PI;

/// Turbine speed (rad/s): 3600 rpm.
pub const TURBINE_SPEED: f64 = 376.991;
/// Turbine torque (N m): 22 MW at 3600 rpm.
pub const TURBINE_TORQUE: f64 = 58_357.5;
/// First reduction ratio.
pub const RATIO_1: f64 = 5.0;
/// Second reduction ratio.
pub const RATIO_2: f64 = 36.0 / 7.0;
/// Propeller law maximum power (W).
pub const P_MAX: f64 = 44e6;
/// Propeller speed at maximum power (rad/s).
pub const W_MAX: f64 = 14.6608;
/// y of the input shafts (HSP_L; HSP_R at -y).
pub const Y_HSP: f64 = 2.395223;
/// y of the first-reduction gears and low-speed pinions (left; right at -y).
pub const Y_1RG: f64 = 1.861955;
/// z of the upper first-reduction gears and low-speed pinions.
pub const Z_1RG: f64 = 1.075;
/// Case centre of mass (m).
pub const CASE_CM: [f64; 3] = [1.0, 0.0, 0.0];
/// Coupling-joint bending spring (N m/rad): `K_rot = K_bend / 2 = 19 421` (the reduction-gear paper, s. 3.3).
pub const COUPLING_BENDING: f64 = 38_842.0;
/// Coupling-joint length (m): `K_y = K_bend / (2 L^2) = 1554 N/m`.
pub fn coupling_length() -> f64 {
    (COUPLING_BENDING / (2.0 * 1554.0)).sqrt()
}
/// Stiffness-proportional damping of the quill shafts, `beta` (s; assumed, the reference
/// gives none): about 2 % of critical at the 1RG-quill-LSP torsional mode (31 Hz,
/// `zeta = beta omega / 2`), a usual structural value for steel shafting. Without it that
/// mode rings for many seconds after the start.
pub const QUILL_DAMPING_TIME: f64 = 2e-4;
/// Modal damping ratio of the shaft line's fixed-interface modes (assumed; the reference
/// gives none).
pub const LINE_MODAL_DAMPING: f64 = 0.02;

/// Steady propeller speed of the propeller-law equilibrium: input power
/// `2 T_turbine w_turbine = P_max (w/w_max)^3` with `w_turbine = ratio w`.
pub fn propeller_equilibrium_speed() -> f64 {
    (2.0 * TURBINE_TORQUE * RATIO_1 * RATIO_2 * W_MAX.powi(3) / P_MAX).sqrt()
}

/// How the case is supported.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mounting {
    /// Fixed to ground.
    Hard,
    /// On eight chocked isolators of the given design (paper Table 3 variables).
    Resilient(SuspensionDesign),
}

/// Which fixed-interface modes the shaft line keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShaftLineModes {
    /// The paper's 12 (78 + 12 = 90 coordinates).
    Paper,
    /// Every mode below 250 Hz, clusters never split, plus the static correction vectors.
    Default,
}

/// The reference train.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceGearbox {
    /// Case support.
    pub mounting: Mounting,
    /// Shaft-line reduction.
    pub modes: ShaftLineModes,
}

struct Rotor {
    name: &'static str,
    mass: f64,
    cm: [f64; 3],
    inertia: [f64; 3],
    speed: f64,
}

/// The four quadrants: (suffix, y, z). "R"ight is starboard (-y), "U"pper is +z.
const QUADRANTS: [(&str, f64, f64); 4] = [
    ("UR", -Y_1RG, Z_1RG),
    ("LR", -Y_1RG, -Z_1RG),
    ("UL", Y_1RG, Z_1RG),
    ("LL", Y_1RG, -Z_1RG),
];

fn rotors() -> Vec<Rotor> {
    let w1 = TURBINE_SPEED;
    let w2 = -w1 / RATIO_1;
    let w3 = -w2 / RATIO_2;
    let mut v = vec![
        Rotor {
            name: "HSP_R",
            mass: 1500.0,
            cm: [2.5, -Y_HSP, 0.0],
            inertia: [60.0, 900.0, 900.0],
            speed: w1,
        },
        Rotor {
            name: "HSP_L",
            mass: 1500.0,
            cm: [2.5, Y_HSP, 0.0],
            inertia: [60.0, 900.0, 900.0],
            speed: w1,
        },
    ];
    const RG: [&str; 4] = ["1RG_UR", "1RG_LR", "1RG_UL", "1RG_LL"];
    const LSP: [&str; 4] = ["LSP_UR", "LSP_LR", "LSP_UL", "LSP_LL"];
    for (i, (_, y, z)) in QUADRANTS.iter().enumerate() {
        v.push(Rotor {
            name: RG[i],
            mass: 3500.0,
            cm: [2.0, *y, *z],
            inertia: [1750.0, 950.0, 950.0],
            speed: w2,
        });
    }
    for (i, (_, y, z)) in QUADRANTS.iter().enumerate() {
        v.push(Rotor {
            name: LSP[i],
            mass: 3000.0,
            cm: [0.0, *y, *z],
            inertia: [185.0, 340.0, 340.0],
            speed: w2,
        });
    }
    v.push(Rotor {
        name: "2RG",
        mass: 22000.0,
        cm: [0.0, 0.0, 0.0],
        inertia: [40000.0, 22000.0, 22000.0],
        speed: w3,
    });
    v
}

/// Gearbox bearings in order: (name, body, x, axial stiffness, radial damping). The first
/// bearing of each body also locates it axially (1e8 N/m, assumed).
fn bearings() -> Vec<(String, &'static str, f64, f64, f64)> {
    let mut v = Vec::new();
    let mut k = 1;
    let mut add = |body: &'static str, xs: &[f64], c: f64| {
        for (i, &x) in xs.iter().enumerate() {
            let name = if body == "2RG" {
                format!("GB{}", i + 1)
            } else {
                format!("gB{k}")
            };
            v.push((name, body, x, if i == 0 { 1e8 } else { 0.0 }, c));
            k += 1;
        }
    };
    for b in ["HSP_R", "HSP_L"] {
        add(b, &[1.6, 2.4, 3.0, 3.4], 1e7);
    }
    for b in ["1RG_UR", "1RG_LR", "1RG_UL", "1RG_LL"] {
        add(b, &[1.6, 2.4], 1e8);
    }
    for b in ["LSP_UR", "LSP_LR", "LSP_UL", "LSP_LL"] {
        add(b, &[-0.6, 0.6], 1e8);
    }
    add("2RG", &[-0.8, 0.8], 1e8);
    v
}

/// Names of the 26 gearbox bearings (gB1..gB24, GB1, GB2).
pub fn bearing_names() -> Vec<String> {
    bearings().into_iter().map(|b| b.0).collect()
}

/// Names of the eight meshes, `M1_<quadrant>` (first stage) and `M2_<quadrant>`.
pub fn mesh_names() -> Vec<String> {
    QUADRANTS
        .iter()
        .flat_map(|(q, _, _)| [format!("M1_{q}"), format!("M2_{q}")])
        .collect()
}

fn pose(xyz: [f64; 3]) -> Pose {
    Pose { xyz, rpy: [0.0; 3] }
}

/// A frame on the case at global point `p`.
fn on_case(p: [f64; 3]) -> Pose {
    pose([p[0] - CASE_CM[0], p[1] - CASE_CM[1], p[2] - CASE_CM[2]])
}

impl ReferenceGearbox {
    /// The hard-mounted reference with the default shaft-line reduction.
    pub fn hard() -> Self {
        Self {
            mounting: Mounting::Hard,
            modes: ShaftLineModes::Default,
        }
    }

    /// The resilient reference (paper Table 3, iteration 0) with the default reduction.
    pub fn resilient() -> Self {
        Self {
            mounting: Mounting::Resilient(SuspensionDesign::table3_iteration0()),
            modes: ShaftLineModes::Default,
        }
    }

    /// The same train on isolators of design `d`.
    pub fn with_design(d: SuspensionDesign) -> Self {
        Self {
            mounting: Mounting::Resilient(d),
            modes: ShaftLineModes::Default,
        }
    }

    /// Scenario name.
    pub fn name(&self) -> &'static str {
        match self.mounting {
            Mounting::Hard => "hard_mounted",
            Mounting::Resilient(_) => "resilient",
        }
    }

    /// The model, at full power with every rotating part at its nominal speed.
    pub fn build(&self) -> Result<Model, Error> {
        Ok(crate::analyses::chock::builder(&self.spec())?.compile()?)
    }

    /// The scenario description.
    pub fn spec(&self) -> ModelSpec {
        let mut s = ModelSpec::new(self.name());
        s.gravity = [0.0, 0.0, -9.81];
        s.analysis = AnalysisSpec {
            step: 1e-4,
            rho_inf: 0.9,
            end_time: 3.0,
            output_interval: 1e-3,
            // the paper: settled after about 1 s, then averaged over 2 s
            settle_window: Some(1.0),
            settle_tolerance: None,
            average_window: Some(2.0),
            steady_tolerance: None,
            // the line lies sagged on its bearings before start-up
            start_from_rest: true,
        };
        // --- bodies ---
        for r in rotors() {
            let mut b = BodySpec::new(
                r.name,
                MassSpec::Inertial(InertialSpec::new(r.mass, r.inertia)),
            )
            .at(r.cm);
            b.angular_velocity = [r.speed, 0.0, 0.0];
            s.bodies.push(b);
        }
        s.bodies.push(
            BodySpec::new(
                "case",
                MassSpec::Inertial(InertialSpec::new(35_000.0, [1.6e5, 1.2e5, 1.6e5])),
            )
            .at(CASE_CM),
        );
        let w3 = TURBINE_SPEED / RATIO_1 / RATIO_2;
        let mut prop = BodySpec::new(
            "propeller",
            MassSpec::Inertial(InertialSpec::new(
                shaft_line::PROPELLER.0,
                [
                    shaft_line::PROPELLER.1,
                    shaft_line::PROPELLER.2,
                    shaft_line::PROPELLER.2,
                ],
            )),
        )
        .at([shaft_line::PROPELLER_X, 0.0, 0.0]);
        prop.angular_velocity = [w3, 0.0, 0.0];
        s.bodies.push(prop);
        // --- case support ---
        match self.mounting {
            Mounting::Hard => {
                let mut j = JointSpec::fixed("case_mount", GROUND, "case");
                j.origin = pose(CASE_CM);
                s.joints.push(j);
            }
            Mounting::Resilient(d) => {
                let isos = d.isolators(REFERENCE_DAMPING_TIME).unwrap_or_default();
                for (i, iso) in isos.iter().enumerate() {
                    let name = if i < 6 {
                        format!("iso_A{}", i + 1)
                    } else {
                        format!("iso_B{}", i - 5)
                    };
                    s.mounts.push(MountSpec {
                        name,
                        body: "case".into(),
                        position: iso.position,
                        axis: iso.axis,
                        axial_stiffness: iso.k_axial,
                        radial_stiffness: iso.k_radial,
                        damping: MountDampingSpec::Time(REFERENCE_DAMPING_TIME),
                        chocked: true,
                    });
                }
            }
        }
        // --- gearbox bearings (linear, free spin) ---
        let cm_of = |n: &str| {
            rotors()
                .into_iter()
                .find(|r| r.name == n)
                .map(|r| r.cm)
                .unwrap_or([0.0; 3])
        };
        for (name, body, x, k_ax, c) in bearings() {
            let p = cm_of(body);
            s.bearings.push(BearingSpec {
                name,
                parent: "case".into(),
                child: body.into(),
                origin: on_case([x, p[1], p[2]]),
                radial_stiffness: 1e9,
                axial_stiffness: k_ax,
                radial_damping: c,
                // axial damping in proportion to the axial stiffness (assumed)
                axial_damping: c * k_ax / 1e9,
                tilt_stiffness: 0.0,
                tilt_damping: 0.0,
            });
        }
        // --- meshes and quill shafts ---
        for (q, y, z) in QUADRANTS {
            let hsp = if y < 0.0 { "HSP_R" } else { "HSP_L" };
            let mesh =
                |name: String, pinion: &str, gear: &str, x: f64, rp: f64, rg: f64, k: f64| {
                    GearMeshSpec {
                        name,
                        pinion: pinion.into(),
                        gear: gear.into(),
                        carrier: "case".into(),
                        origin: on_case([x, 0.0, 0.0]),
                        kind: MeshKind::External,
                        pinion_radius: rp,
                        gear_radius: rg,
                        pressure_angle: PressureAngleSpec::Normal(20f64.to_radians()),
                        helix: HelixSpec::Double {
                            helix_angle: 30f64.to_radians(),
                        },
                        stiffness: MeshStiffnessSpec::Torsional(k),
                        damping: MeshDampingSpec::Ratio(0.05),
                        backlash: 0.0,
                        // the paper's law: the load stays on the flank the pinion drives on
                        flanks: FlanksSpec::DrivingPinion,
                        pinion_teeth: None,
                        stiffness_harmonics: Vec::new(),
                        te_harmonics: Vec::new(),
                    }
                };
            let rg = format!("1RG_{q}");
            let lsp = format!("LSP_{q}");
            s.gear_meshes
                .push(mesh(format!("M1_{q}"), hsp, &rg, 2.0, 0.20, 1.00, 3.96e8));
            s.gear_meshes.push(mesh(
                format!("M2_{q}"),
                &lsp,
                "2RG",
                0.0,
                0.35,
                1.80,
                2.07e9,
            ));
            // quill 1RG (x = 2) -> LSP (x = 0): end A at the 1RG centre, x axis towards -x
            s.quill_shafts.push(QuillShaftSpec {
                name: format!("Q_{q}"),
                parent: rg.clone(),
                child: lsp.clone(),
                origin: Pose {
                    xyz: [0.0; 3],
                    rpy: [0.0, 0.0, PI],
                },
                length: 2.0,
                outer_diameter: 0.20,
                inner_diameter: 0.0,
                youngs_modulus: 210e9,
                shear_modulus: 80.8e9,
                density: 7850.0,
                split_mass: false,
                damping_time: QUILL_DAMPING_TIME,
            });
            let _ = z;
        }
        // --- coupling joints to the turbines and the turbine torques ---
        for (side, y) in [("R", -Y_HSP), ("L", Y_HSP)] {
            let hsp = format!("HSP_{side}");
            s.coupling_joints.push(CouplingJointSpec {
                name: format!("CJ_{side}"),
                parent: GROUND.into(),
                child: hsp.clone(),
                origin: pose([3.6, y, 0.0]),
                axial_stiffness: 8.82e5,
                bending_stiffness: COUPLING_BENDING,
                length: coupling_length(),
                translational_damping: 1e3,
                rotational_damping: 10.0,
                limits: Some(MisalignmentLimits {
                    dx_min: -20.2e-3,
                    dx_max: 8.83e-3,
                    dy: 24e-3,
                    dz: 24e-3,
                    theta_y: 0.55f64.to_radians(),
                    theta_z: 0.55f64.to_radians(),
                }),
            });
            s.loads.push(LoadSpec {
                name: format!("GT_{side}"),
                body: hsp,
                origin: pose([1.1, 0.0, 0.0]), // fore end of the input shaft, x = 3.6
                kind: LoadKind::Constant {
                    force: [0.0; 3],
                    torque: [TURBINE_TORQUE, 0.0, 0.0],
                    frame: LoadFrameSpec::Global,
                },
            });
        }
        s.loads.push(LoadSpec {
            name: "propeller_law".into(),
            body: "propeller".into(),
            origin: Pose::default(),
            kind: LoadKind::SpeedTorque {
                reference: GROUND.into(),
                law: TorqueLawSpec::Propeller {
                    p_max: P_MAX,
                    w_max: W_MAX,
                    blades: None,
                },
            },
        });
        // --- shaft line: stations from the flange (x = -1) aft ---
        let station = |x: f64| shaft_line::FLANGE_X - x;
        let mut supports = vec![SupportSpec {
            name: "TB".into(),
            station: station(shaft_line::THRUST_BEARING_X),
            kind: SupportKind::LateralAxial,
        }];
        for (i, &x) in shaft_line::BEARING_X.iter().enumerate() {
            supports.push(SupportSpec {
                name: format!("B{}", i + 1),
                station: station(x),
                kind: SupportKind::Lateral,
            });
        }
        s.flexible_bodies.push(FlexibleBodySpec {
            name: "shaft_line".into(),
            origin: Pose {
                xyz: [shaft_line::FLANGE_X, 0.0, 0.0],
                rpy: [0.0, 0.0, PI],
            },
            model: FlexModelSpec::BeamLine {
                segments: vec![SegmentSpec {
                    x_start: 0.0,
                    x_end: station(shaft_line::PROPELLER_X),
                    outer_diameter: 0.60,
                    inner_diameter: 0.25,
                    youngs_modulus: 210e9,
                    shear_modulus: 80.8e9,
                    density: 7850.0,
                    max_element_length: 0.25,
                }],
                point_masses: Vec::new(),
            },
            interfaces: vec![
                InterfaceSpec {
                    name: "flange".into(),
                    station: 0.0,
                    body: "2RG".into(),
                    connection: InterfaceConnection::Fixed,
                },
                InterfaceSpec {
                    name: "propeller_flange".into(),
                    station: station(shaft_line::PROPELLER_X),
                    body: "propeller".into(),
                    connection: InterfaceConnection::Fixed,
                },
            ],
            supports,
            modes: match self.modes {
                ShaftLineModes::Paper => ModeSelection::Count(12),
                ShaftLineModes::Default => ModeSelection::Cutoff(shaft_line::DEFAULT_CUTOFF_HZ),
            },
            modal_damping: LINE_MODAL_DAMPING,
        });
        // --- outputs: the paper's Fig. 9 quantities ---
        s.outputs = vec![
            OutputSpec::Speed {
                body: "2RG".into(),
                axis: [1.0, 0.0, 0.0],
            },
            OutputSpec::Element {
                element: "M1_UR".into(),
                quantity: "transmission_error_rad".into(),
            },
            OutputSpec::Element {
                element: "M2_UR".into(),
                quantity: "transmission_error_rad".into(),
            },
            OutputSpec::Element {
                element: "gB1".into(),
                quantity: "force_magnitude_n".into(),
            },
            OutputSpec::Element {
                element: "TB".into(),
                quantity: "force_z_n".into(),
            },
            OutputSpec::Element {
                element: "GB1".into(),
                quantity: "force_magnitude_n".into(),
            },
            OutputSpec::Element {
                element: "GB2".into(),
                quantity: "force_magnitude_n".into(),
            },
        ];
        s
    }
}

/// What the outputs of the reference scenarios are, for titles (`driveline compare`): the
/// paper's Fig. 9 quantities and the bull-gear bearing loads.
pub const OUTPUTS_TITLE: &str = "Fig. 9 quantities and GB1, GB2";

/// The paper's synthesis problem (the reduction-gear paper, section 6, Table 2): the case on its eight
/// isolators, the thrust bearing's vertical reaction and the bull-gear bearings' load
/// magnitudes within 85-115 % of the hard-mounted steady state.
pub fn paper_synthesis_options() -> SynthesisOptions {
    SynthesisOptions {
        body: Some("case".into()),
        loads: vec![
            LoadConstraint::vertical("TB"),
            LoadConstraint::magnitude("GB1"),
            LoadConstraint::magnitude("GB2"),
        ],
        ..SynthesisOptions::default()
    }
}

/// The synthesis of the embedded reference: the resilient scenario, with the hard-mounted
/// one as the load reference, with `opts` (the paper's: [`paper_synthesis_options`]).
pub fn synthesize_reference(opts: &SynthesisOptions) -> Result<SynthesisResult, SynthesisError> {
    let res = ReferenceGearbox::resilient().spec();
    let hard = ReferenceGearbox::hard().spec();
    Synthesis::with_reference(&res, &hard, opts.clone())?.run()
}
