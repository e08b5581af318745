//! The built-in reference scenarios agree with their reference documents, and the
//! repository's user-facing text names no machine paths and no internal paper numbers.
//!
//! - `docs/reference-gearbox.md` against `scenarios/hard_mounted.urdf`,
//!   `scenarios/resilient.urdf` and `scenarios/chocked_block.urdf`;
//! - `docs/reference-uuv.md` against `scenarios/uuv_shaft.urdf` (and its Table 2 against
//!   `analyses::uuv::TABLE2`).
//!
//! Each key number is held once, in the tables of this file. Every test checks (a) that the
//! number is printed in the row and column of the document's markdown table it belongs to
//! (the tables are parsed; a cell's numbers are its decimal tokens), and (b) that the
//! scenario file, loaded through the library (`Scenario::from_file`), has it in its
//! `ModelSpec`.
//!
//! Tolerances:
//! - a number written literally, in plain SI, in a scenario file is compared exactly with
//!   the literal here (the same decimal text parses to the same f64);
//! - a number the reader or the comparison derives (a unit suffix such as `mm`, `GPa` or
//!   `N m/deg`, degrees to radians, a case-frame or line-station coordinate turned global,
//!   the coupling-joint length, a clearance from the ISO table, a mass from geometry) is
//!   compared to 1e-12 relative (round-off of a few operations; zero must be exactly zero);
//! - a number printed in a document is compared exactly with the literal here, except
//!   computed results printed rounded (segment and hub masses, the mass report), which must
//!   round to the printed digits (within half a unit of the last printed digit).
//!
//! Module paths may move; all imports are here.

use driveline::elements::bearing::hertz_ball::{Arrangement, BallBearing};
use driveline::io::scenario::Scenario;
use driveline::reference::uuv::TABLE2;
use driveline::spec::{
    BallBearingSource, BodySpec, CouplingKindSpec, FlanksSpec, FlexModelSpec, GeometrySpec,
    HelixSpec, InertialSpec, InterfaceConnection, JointKind, LoadFrameSpec, LoadKind, MassSpec,
    MeshDampingSpec, MeshKind, MeshStiffnessSpec, ModeSelection, ModelSpec, MountDampingSpec,
    PressureAngleSpec, SpeedProfileSpec, SupportKind, TorqueLawSpec,
};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::Command;

// ---------------------------------------------------------------------------------------
// The key numbers: docs/reference-gearbox.md
// ---------------------------------------------------------------------------------------

/// Body: (name, mass kg, CM global m, [Ixx, Iyy, Izz] kg m^2, initial spin about x rad/s).
type Body = (&'static str, f64, [f64; 3], [f64; 3], f64);
#[rustfmt::skip]
const BODIES: [Body; 13] = [
    ("HSP_R", 1500.0, [2.5, -2.395223, 0.0], [60.0, 900.0, 900.0], 376.991),
    ("HSP_L", 1500.0, [2.5, 2.395223, 0.0], [60.0, 900.0, 900.0], 376.991),
    ("1RG_UR", 3500.0, [2.0, -1.861955, 1.075], [1750.0, 950.0, 950.0], -75.3982),
    ("1RG_LR", 3500.0, [2.0, -1.861955, -1.075], [1750.0, 950.0, 950.0], -75.3982),
    ("1RG_UL", 3500.0, [2.0, 1.861955, 1.075], [1750.0, 950.0, 950.0], -75.3982),
    ("1RG_LL", 3500.0, [2.0, 1.861955, -1.075], [1750.0, 950.0, 950.0], -75.3982),
    ("LSP_UR", 3000.0, [0.0, -1.861955, 1.075], [185.0, 340.0, 340.0], -75.3982),
    ("LSP_LR", 3000.0, [0.0, -1.861955, -1.075], [185.0, 340.0, 340.0], -75.3982),
    ("LSP_UL", 3000.0, [0.0, 1.861955, 1.075], [185.0, 340.0, 340.0], -75.3982),
    ("LSP_LL", 3000.0, [0.0, 1.861955, -1.075], [185.0, 340.0, 340.0], -75.3982),
    ("2RG", 22000.0, [0.0, 0.0, 0.0], [40000.0, 22000.0, 22000.0], 14.66076111111111),
    ("case", 35000.0, [1.0, 0.0, 0.0], [1.6e5, 1.2e5, 1.6e5], 0.0),
    ("propeller", 30000.0, [-110.0, 0.0, 0.0], [95000.0, 50000.0, 50000.0], 14.66076111111111),
];

/// Drive: turbine speed (rad/s), torque (N m), global x of its application (m), ratios.
const TURBINE_SPEED: f64 = 376.991;
const TURBINE_TORQUE: f64 = 58357.5;
const TURBINE_TORQUE_X: f64 = 3.6;
const RATIO_1: f64 = 5.0;
const RATIO_2: [f64; 2] = [36.0, 7.0];
/// Propeller law `T = -P_max w |w| / w_max^3`: P_max (W), w_max (rad/s).
const P_MAX: f64 = 44e6;
const W_MAX: f64 = 14.6608;

/// A mesh stage: (doc row, [(mesh, pinion, gear)], mesh plane global x m, pinion and gear
/// pitch radii m, torsional stiffness N m/rad, damping ratio, normal pressure angle deg,
/// helix angle deg, backlash m).
#[rustfmt::skip]
type Stage = (&'static str, [(&'static str, &'static str, &'static str); 4],
              f64, f64, f64, f64, f64, f64, f64, f64);
#[rustfmt::skip]
const MESH_STAGES: [Stage; 2] = [
    ("first stage",
     [("M1_UR", "HSP_R", "1RG_UR"), ("M1_LR", "HSP_R", "1RG_LR"),
      ("M1_UL", "HSP_L", "1RG_UL"), ("M1_LL", "HSP_L", "1RG_LL")],
     2.0, 0.2, 1.0, 3.96e8, 0.05, 20.0, 30.0, 0.0),
    ("second stage",
     [("M2_UR", "LSP_UR", "2RG"), ("M2_LR", "LSP_LR", "2RG"),
      ("M2_UL", "LSP_UL", "2RG"), ("M2_LL", "LSP_LL", "2RG")],
     0.0, 0.35, 1.8, 2.07e9, 0.05, 20.0, 30.0, 0.0),
];

/// Gearbox bearings of one body: (body, bearing names in order, class, global x of each m,
/// radial stiffness N/m, radial damping N s/m, axial stiffness and damping of the first).
#[rustfmt::skip]
type Bearings = (&'static str, &'static [&'static str], &'static str, &'static [f64],
                 f64, f64, f64, f64);
const HSP_X: &[f64] = &[1.6, 2.4, 3.0, 3.4];
const RG_X: &[f64] = &[1.6, 2.4];
const LSP_X: &[f64] = &[-0.6, 0.6];
const BULL_X: &[f64] = &[-0.8, 0.8];
#[rustfmt::skip]
const BEARINGS: [Bearings; 11] = [
    ("HSP_R", &["gB1", "gB2", "gB3", "gB4"], "high-speed", HSP_X, 1e9, 1e7, 1e8, 1e6),
    ("HSP_L", &["gB5", "gB6", "gB7", "gB8"], "high-speed", HSP_X, 1e9, 1e7, 1e8, 1e6),
    ("1RG_UR", &["gB9", "gB10"], "intermediate", RG_X, 1e9, 1e8, 1e8, 1e7),
    ("1RG_LR", &["gB11", "gB12"], "intermediate", RG_X, 1e9, 1e8, 1e8, 1e7),
    ("1RG_UL", &["gB13", "gB14"], "intermediate", RG_X, 1e9, 1e8, 1e8, 1e7),
    ("1RG_LL", &["gB15", "gB16"], "intermediate", RG_X, 1e9, 1e8, 1e8, 1e7),
    ("LSP_UR", &["gB17", "gB18"], "intermediate", LSP_X, 1e9, 1e8, 1e8, 1e7),
    ("LSP_LR", &["gB19", "gB20"], "intermediate", LSP_X, 1e9, 1e8, 1e8, 1e7),
    ("LSP_UL", &["gB21", "gB22"], "intermediate", LSP_X, 1e9, 1e8, 1e8, 1e7),
    ("LSP_LL", &["gB23", "gB24"], "intermediate", LSP_X, 1e9, 1e8, 1e8, 1e7),
    ("2RG", &["GB1", "GB2"], "low-speed", BULL_X, 1e9, 1e8, 1e8, 1e7),
];

/// Quill shafts: (name, 1RG, LSP); length m, diameters m, E Pa, G Pa, density kg/m^3,
/// stiffness-proportional damping time s.
const QUILLS: [(&str, &str, &str); 4] = [
    ("Q_UR", "1RG_UR", "LSP_UR"),
    ("Q_LR", "1RG_LR", "LSP_LR"),
    ("Q_UL", "1RG_UL", "LSP_UL"),
    ("Q_LL", "1RG_LL", "LSP_LL"),
];
const QUILL_LENGTH: f64 = 2.0;
const QUILL_OD: f64 = 0.2;
const QUILL_ID: f64 = 0.0;
const STEEL_E: f64 = 210e9;
const STEEL_G: f64 = 80.8e9;
const STEEL_RHO: f64 = 7850.0;
const QUILL_DAMPING_TIME: f64 = 2e-4;

/// Coupling joints: (name, input shaft, global y m); global x (m); paper stiffnesses
/// (N/m, N/m, N m/rad); the element's K_bend (N m/rad); damping (N s/m, N m s/rad);
/// misalignment limits in the document's units (mm, mm, mm, mm, deg, deg).
const COUPLING_JOINTS: [(&str, &str, f64); 2] =
    [("CJ_R", "HSP_R", -2.395223), ("CJ_L", "HSP_L", 2.395223)];
const CJ_X: f64 = 3.6;
const CJ_Y: f64 = 2.395223;
const CJ_K_AX: f64 = 8.82e5;
const CJ_K_LATERAL: f64 = 1554.0;
const CJ_K_TILT: f64 = 19421.0;
const CJ_K_BEND: f64 = 38842.0;
const CJ_LENGTH: f64 = 3.5351698682561206;
const CJ_C_TRANSLATION: f64 = 1e3;
const CJ_C_ROTATION: f64 = 10.0;
const CJ_LIMITS_MM_DEG: [f64; 6] = [-20.2, 8.83, 24.0, 24.0, 0.55, 0.55];

/// Shaft line: flange and propeller global x (m), section (m), element length (m),
/// cut-off (Hz), modal damping ratio; supports (name, global x m, station m, lateral+axial).
const FLANGE_X: f64 = -1.0;
const PROPELLER_X: f64 = -110.0;
const LINE_LENGTH: f64 = 109.0;
const LINE_OD: f64 = 0.6;
const LINE_ID: f64 = 0.25;
const LINE_ELEMENT: f64 = 0.25;
const LINE_CUTOFF_HZ: f64 = 250.0;
const LINE_PAPER_MODES: f64 = 12.0;
const LINE_MODAL_DAMPING: f64 = 0.02;
const LINE_SUPPORTS: [(&str, f64, f64, bool); 11] = [
    ("TB", -3.0, 2.0, true),
    ("B1", -12.0, 11.0, false),
    ("B2", -22.0, 21.0, false),
    ("B3", -33.0, 32.0, false),
    ("B4", -43.5, 42.5, false),
    ("B5", -54.5, 53.5, false),
    ("B6", -65.0, 64.0, false),
    ("B7", -76.0, 75.0, false),
    ("B8", -86.0, 85.0, false),
    ("B9", -97.0, 96.0, false),
    ("B10", -107.5, 106.5, false),
];

/// Isolators (Table 3 iteration 0): K_a, K_r (N/m), x_A, y_A, z_A, x_B, y_B, z_B (m),
/// damping time (s).
const K_A: f64 = 1e8;
const K_R: f64 = 1e7;
const DESIGN: [(&str, f64); 6] = [
    ("x_A", 1.7),
    ("y_A", 2.1108),
    ("z_A", 0.7),
    ("x_B", 1.3),
    ("y_B", 0.84115),
    ("z_B", 0.7),
];
const ISOLATOR_DAMPING_TIME: f64 = 1e-3;
/// (name in resilient, name in chocked_block, position relative to the case CM m, axis).
type Isolator = (&'static str, &'static str, [f64; 3], [f64; 3]);
const ISOLATORS: [Isolator; 8] = [
    ("iso_A1", "A1", [1.7, 2.1108, 0.7], [0.0, 0.0, 1.0]),
    ("iso_A2", "A2", [1.7, -2.1108, 0.7], [0.0, 0.0, 1.0]),
    ("iso_A3", "A5", [0.0, 2.1108, 0.7], [0.0, 0.0, 1.0]),
    ("iso_A4", "A6", [0.0, -2.1108, 0.7], [0.0, 0.0, 1.0]),
    ("iso_A5", "A3", [-1.7, 2.1108, 0.7], [0.0, 0.0, 1.0]),
    ("iso_A6", "A4", [-1.7, -2.1108, 0.7], [0.0, 0.0, 1.0]),
    ("iso_B1", "B1", [1.3, 0.84115, 0.7], [1.0, 0.0, 0.0]),
    ("iso_B2", "B2", [1.3, -0.84115, 0.7], [1.0, 0.0, 0.0]),
];

/// Analysis settings: (doc row, train scenarios, chocked_block); `None` is "none".
const GRAVITY: f64 = 9.81;
const ANALYSIS: [(&str, Option<f64>, Option<f64>); 7] = [
    ("gravity along -z", Some(9.81), Some(9.81)),
    ("time step", Some(1e-4), Some(1e-4)),
    ("rho_inf (generalized-alpha)", Some(0.9), Some(0.9)),
    ("end time", Some(3.0), Some(0.1)),
    ("output interval", Some(1e-3), Some(1e-3)),
    ("settle window", Some(1.0), None),
    ("average window", Some(2.0), None),
];

// ---------------------------------------------------------------------------------------
// The key numbers: docs/reference-uuv.md
// ---------------------------------------------------------------------------------------

/// Segments: (name, X from m, X to m, diameter mm, length mm).
const SEGMENTS: [(&str, f64, f64, f64, f64); 7] = [
    ("D1", 0.000, 0.030, 85.0, 30.0),
    ("D2", 0.030, 0.122, 75.0, 92.0),
    ("D3", 0.122, 0.167, 60.0, 45.0),
    ("S1", 0.187, 0.227, 45.0, 40.0),
    ("S2", 0.227, 0.374, 65.0, 147.0),
    ("S3", 0.374, 0.404, 50.0, 30.0),
    ("S4", 0.404, 0.434, 40.0, 30.0),
];

/// Bearings: (doc row, scenario name, journal link, pitch dia mm, balls, ball dia mm,
/// inner and outer groove radius mm, clearance um, bore mm, width mm, centre X m).
#[rustfmt::skip]
type UuvBearing = (&'static str, &'static str, &'static str,
                   f64, usize, f64, f64, f64, f64, f64, f64, f64);
#[rustfmt::skip]
const UUV_BEARINGS: [UuvBearing; 4] = [
    ("#1", "bearing1", "journal1", 102.500, 18, 10.319, 5.260, 5.370, 24.0, 85.0, 18.0, 0.015),
    ("#2", "bearing2", "journal2", 69.014, 20, 5.820, 3.026, 3.085, 18.0, 60.0, 10.0, 0.132),
    ("#3", "bearing3", "journal3", 51.510, 20, 4.236, 2.203, 2.245, 14.5, 45.0, 7.0, 0.222),
    ("#4", "bearing4", "journal4", 57.511, 22, 4.253, 2.211, 2.254, 14.5, 50.0, 7.0, 0.389),
];
/// Ball and ring steel: E (Pa), Poisson's ratio.
const BALL_STEEL: (f64, f64) = (210e9, 0.3);

/// Hubs: (doc row, link, outer diameter mm, bore mm, length mm, node X m).
const HUBS: [(&str, &str, f64, f64, f64, f64); 2] = [
    ("drive-side hub", "drive_hub", 90.0, 60.0, 30.0, 0.167),
    ("stern-side hub", "stern_hub", 90.0, 45.0, 30.0, 0.187),
];

/// Coupling: torsional stiffness N m/deg, radial N/m, axial N/m, bending N m/rad, element
/// frame X (m).
const COUPLING_TORSION_NM_PER_DEG: f64 = 300.0;
const COUPLING_RADIAL: f64 = 1e6;
const COUPLING_AXIAL: f64 = 2e5;
const COUPLING_BENDING: f64 = 2e3;
const COUPLING_FRAME_X: f64 = 0.177;

/// Scenario discretisation: (doc row, X from m, X to m, slices, slice length mm).
const INTERVALS: [(&str, f64, f64, usize, f64); 13] = [
    ("drive 1", 0.000, 0.015, 2, 7.5),
    ("drive 2", 0.015, 0.030, 2, 7.5),
    ("drive 3", 0.030, 0.122, 10, 9.2),
    ("drive 4", 0.122, 0.132, 1, 10.0),
    ("drive 5", 0.132, 0.137, 1, 5.0),
    ("drive 6", 0.137, 0.167, 3, 10.0),
    ("stern 1", 0.187, 0.217, 3, 10.0),
    ("stern 2", 0.217, 0.222, 1, 5.0),
    ("stern 3", 0.222, 0.227, 1, 5.0),
    ("stern 4", 0.227, 0.374, 15, 9.8),
    ("stern 5", 0.374, 0.389, 2, 7.5),
    ("stern 6", 0.389, 0.404, 2, 7.5),
    ("stern 7", 0.404, 0.434, 3, 10.0),
];
const DRIVE_NODES: usize = 20;
const STERN_NODES: usize = 28;
const LARGEST_SLICE_MM: f64 = 10.0;
/// Scenario settings: step, rho_inf, end time, output interval (s or -), prescribed speed
/// (rpm) and its X (m).
const UUV_STEP: f64 = 1e-5;
const UUV_RHO_INF: f64 = 0.9;
const UUV_END_TIME: f64 = 0.2;
const UUV_OUTPUT_INTERVAL: f64 = 1e-4;
const UUV_SPEED_RPM: f64 = 0.0;
const UUV_SPEED_X: f64 = 0.015;
/// Table 2 (k N m/deg, Hz), as the paper prints it.
const UUV_TABLE2: [(f64, f64); 8] = [
    (300.0, 335.0),
    (400.0, 385.0),
    (500.0, 430.0),
    (600.0, 470.0),
    (700.0, 503.0),
    (800.0, 537.0),
    (900.0, 568.0),
    (1000.0, 594.0),
];

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scenario(name: &str) -> ModelSpec {
    let p = root().join("scenarios").join(format!("{name}.urdf"));
    Scenario::from_file(&p)
        .unwrap_or_else(|e| panic!("{e}"))
        .spec
}

/// `a` equals `b` to 1e-12 relative (zero only exactly zero).
fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

#[track_caller]
fn assert_close(what: &str, got: f64, want: f64) {
    assert!(
        close(got, want),
        "{what}: {got:e} vs {want:e} (1e-12 relative)"
    );
}

fn deg(x: f64) -> f64 {
    x * PI / 180.0
}

fn body<'a>(s: &'a ModelSpec, name: &str) -> &'a BodySpec {
    s.bodies
        .iter()
        .find(|b| b.name == name)
        .unwrap_or_else(|| panic!("{}: no body {name}", s.name))
}

fn inertial(b: &BodySpec) -> &InertialSpec {
    match &b.mass {
        MassSpec::Inertial(i) => i,
        other => panic!("{}: expected <inertial>, got {other:?}", b.name),
    }
}

/// Global x of a frame given as `x` in the link frame of `parent` (unrotated links).
fn global_x(s: &ModelSpec, parent: &str, x: f64) -> f64 {
    if parent == "ground" {
        return x;
    }
    let b = body(s, parent);
    assert_eq!(b.pose.rpy, [0.0; 3], "{parent} is not axis-aligned");
    b.pose.xyz[0] + x
}

/// One markdown table: header cells and rows of cells (backticks removed, trimmed).
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

fn cells(line: &str) -> Vec<String> {
    let t = line.trim();
    t[1..t.len() - 1]
        .split('|')
        .map(|c| c.trim().replace('`', ""))
        .collect()
}

fn is_row(line: &str) -> bool {
    let t = line.trim();
    t.len() > 1 && t.starts_with('|') && t.ends_with('|')
}

fn is_separator(line: &str) -> bool {
    is_row(line)
        && cells(line)
            .iter()
            .all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':'))
}

fn tables(md: &str) -> Vec<Table> {
    let lines: Vec<&str> = md.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if is_row(lines[i]) && i + 1 < lines.len() && is_separator(lines[i + 1]) {
            let header = cells(lines[i]);
            let mut rows = Vec::new();
            i += 2;
            while i < lines.len() && is_row(lines[i]) {
                rows.push(cells(lines[i]));
                i += 1;
            }
            out.push(Table { header, rows });
        } else {
            i += 1;
        }
    }
    out
}

/// The decimal tokens of a cell (`"2.5, -2.395223, 0"`, `"36/7"`, `"1e-3"`).
fn tokens(cell: &str) -> Vec<&str> {
    cell.split(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-')))
        .map(|t| t.trim_end_matches('.'))
        .filter(|t| t.parse::<f64>().is_ok())
        .collect()
}

fn numbers(cell: &str) -> Vec<f64> {
    tokens(cell).iter().map(|t| t.parse().unwrap()).collect()
}

/// `value` rounds to the printed decimal `token` (within half a unit of its last digit).
fn rounds_to(token: &str, value: f64) -> bool {
    let (mantissa, exponent) = match token.find(['e', 'E']) {
        Some(i) => (&token[..i], token[i + 1..].parse::<i32>().unwrap()),
        None => (token, 0),
    };
    let decimals = mantissa.find('.').map_or(0, |i| mantissa.len() - i - 1) as i32;
    let half_unit = 0.5 * 10f64.powi(exponent - decimals);
    let printed: f64 = token.parse().unwrap();
    (value - printed).abs() <= half_unit * (1.0 + 1e-9)
}

/// A reference document's tables. A table is named by its first header cell (several
/// tables may share it: their rows are searched together); a row by its first cell.
struct Doc {
    path: &'static str,
    tables: Vec<Table>,
}

impl Doc {
    fn load(path: &'static str) -> Doc {
        let text = std::fs::read_to_string(root().join(path))
            .unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
        Doc {
            path,
            tables: tables(&text),
        }
    }

    /// The cell of `row` in `column` of the table(s) named `table`.
    #[track_caller]
    fn cell(&self, table: &str, row: &str, column: &str) -> &str {
        let mut found = Vec::new();
        for t in self.tables.iter().filter(|t| t.header[0] == table) {
            let col = t
                .header
                .iter()
                .position(|h| h == column)
                .unwrap_or_else(|| {
                    panic!(
                        "{}: table '{table}' has no column '{column}' (columns {:?})",
                        self.path, t.header
                    )
                });
            for r in t.rows.iter().filter(|r| r[0] == row) {
                found.push(r.get(col).map(String::as_str).unwrap_or(""));
            }
        }
        match found.as_slice() {
            [c] => c,
            [] => panic!("{}: table '{table}' has no row '{row}'", self.path),
            _ => panic!("{}: table '{table}' has several rows '{row}'", self.path),
        }
    }

    /// The cell's numbers are exactly `values`, in order.
    #[track_caller]
    fn expect_list(&self, table: &str, row: &str, column: &str, values: &[f64]) {
        let c = self.cell(table, row, column);
        assert_eq!(
            numbers(c),
            values,
            "{}: table '{table}', row '{row}', column '{column}': '{c}'",
            self.path
        );
    }

    /// Each of `values` is among the cell's numbers.
    #[track_caller]
    fn expect(&self, table: &str, row: &str, column: &str, values: &[f64]) {
        let c = self.cell(table, row, column);
        let n = numbers(c);
        for v in values {
            assert!(
                n.contains(v),
                "{}: table '{table}', row '{row}', column '{column}': {v} not in '{c}'",
                self.path
            );
        }
    }

    /// The cell holds one number that `value` rounds to.
    #[track_caller]
    fn expect_rounded(&self, table: &str, row: &str, column: &str, value: f64) {
        let c = self.cell(table, row, column);
        let t = tokens(c);
        assert!(
            t.len() == 1 && rounds_to(t[0], value),
            "{}: table '{table}', row '{row}', column '{column}': '{c}' is not {value:e} rounded",
            self.path
        );
    }

    /// The cell's text contains `text`.
    #[track_caller]
    fn expect_text(&self, table: &str, row: &str, column: &str, text: &str) {
        let c = self.cell(table, row, column);
        assert!(
            c.contains(text),
            "{}: table '{table}', row '{row}', column '{column}': '{text}' not in '{c}'",
            self.path
        );
    }
}

fn gearbox_doc() -> Doc {
    Doc::load("docs/reference-gearbox.md")
}

fn uuv_doc() -> Doc {
    Doc::load("docs/reference-uuv.md")
}

/// The two train scenarios (same train, different case support).
fn trains() -> [ModelSpec; 2] {
    [scenario("hard_mounted"), scenario("resilient")]
}

// ---------------------------------------------------------------------------------------
// docs/reference-gearbox.md
// ---------------------------------------------------------------------------------------

#[test]
fn gearbox_bodies() {
    let doc = gearbox_doc();
    for (name, mass, cm, inertia, spin) in BODIES {
        doc.expect_list("body", name, "mass (kg)", &[mass]);
        doc.expect_list("body", name, "CM x, y, z (m)", &cm);
        doc.expect_list("body", name, "Ixx, Iyy, Izz (kg m^2)", &inertia);
        doc.expect_list("body", name, "initial spin (rad/s)", &[spin]);
    }
    for s in trains() {
        assert_eq!(s.bodies.len(), BODIES.len(), "{}", s.name);
        for (name, mass, cm, inertia, spin) in BODIES {
            let b = body(&s, name);
            let i = inertial(b);
            let what = format!("{}: {name}", s.name);
            assert_eq!(i.mass, mass, "{what} mass");
            assert_eq!(i.origin.xyz, [0.0; 3], "{what}: CM at the link origin");
            assert_eq!(i.origin.rpy, [0.0; 3], "{what}: inertia axes");
            assert_eq!(b.pose.xyz, cm, "{what} CM");
            assert_eq!(b.pose.rpy, [0.0; 3], "{what} axes");
            let j = &i.inertia;
            assert_eq!([j.ixx, j.iyy, j.izz], inertia, "{what} inertia");
            assert_eq!(
                [j.ixy, j.ixz, j.iyz],
                [0.0; 3],
                "{what} products of inertia"
            );
            assert_eq!(b.angular_velocity, [spin, 0.0, 0.0], "{what} initial spin");
            assert_eq!(b.velocity, [0.0; 3], "{what} initial velocity");
        }
    }
    // chocked_block: the case alone
    let s = scenario("chocked_block");
    assert_eq!(s.bodies.len(), 1);
    let (_, mass, cm, inertia, _) = BODIES[11];
    let b = body(&s, "case");
    let i = inertial(b);
    assert_eq!(i.mass, mass);
    assert_eq!(i.origin.xyz, [0.0; 3]);
    assert_eq!(b.pose.xyz, cm);
    assert_eq!([i.inertia.ixx, i.inertia.iyy, i.inertia.izz], inertia);
}

#[test]
fn gearbox_drive_and_propeller_law() {
    let doc = gearbox_doc();
    let v = "value";
    doc.expect("drive quantity", "turbine speed", v, &[TURBINE_SPEED]);
    doc.expect(
        "drive quantity",
        "turbine torque, each",
        v,
        &[TURBINE_TORQUE],
    );
    doc.expect(
        "drive quantity",
        "point of application",
        v,
        &[TURBINE_TORQUE_X],
    );
    doc.expect("drive quantity", "first reduction ratio", v, &[RATIO_1]);
    doc.expect_list("drive quantity", "second reduction ratio", v, &RATIO_2);
    doc.expect("drive quantity", "propeller law power P_max", v, &[P_MAX]);
    doc.expect("drive quantity", "propeller law speed w_max", v, &[W_MAX]);
    for s in trains() {
        // the ratios are in the initial speeds (1e-12 relative: derived)
        let w = |n: &str| body(&s, n).angular_velocity[0];
        assert_eq!(w("HSP_R"), TURBINE_SPEED);
        assert_close("ratio 1", -w("HSP_R") / w("1RG_UR"), RATIO_1);
        assert_close("ratio 2", -w("LSP_UR") / w("2RG"), RATIO_2[0] / RATIO_2[1]);
        assert_eq!(s.loads.len(), 3, "{}", s.name);
        for (load, hsp) in [("GT_R", "HSP_R"), ("GT_L", "HSP_L")] {
            let l = s.loads.iter().find(|l| l.name == load).unwrap();
            assert_eq!(l.body, hsp);
            assert_close(
                &format!("{load} x"),
                global_x(&s, hsp, l.origin.xyz[0]),
                TURBINE_TORQUE_X,
            );
            assert_eq!(
                l.kind,
                LoadKind::Constant {
                    force: [0.0; 3],
                    torque: [TURBINE_TORQUE, 0.0, 0.0],
                    frame: LoadFrameSpec::Global,
                },
                "{load}"
            );
        }
        let l = s.loads.iter().find(|l| l.name == "propeller_law").unwrap();
        assert_eq!(l.body, "propeller");
        assert_eq!(l.origin.xyz, [0.0; 3]);
        assert_eq!(
            l.kind,
            LoadKind::SpeedTorque {
                reference: "ground".into(),
                law: TorqueLawSpec::Propeller {
                    p_max: P_MAX,
                    w_max: W_MAX,
                    blades: None,
                },
            }
        );
    }
}

#[test]
fn gearbox_meshes() {
    let doc = gearbox_doc();
    let t = "mesh stage";
    for (row, meshes, x, rp, rg, k, zeta, alpha, beta, backlash) in MESH_STAGES {
        doc.expect_list(t, row, "mesh plane x (m)", &[x]);
        doc.expect_list(t, row, "pinion pitch radius (m)", &[rp]);
        doc.expect_list(t, row, "gear pitch radius (m)", &[rg]);
        doc.expect_list(t, row, "torsional stiffness (N m/rad)", &[k]);
        doc.expect_list(t, row, "damping ratio", &[zeta]);
        doc.expect_list(t, row, "normal pressure angle (deg)", &[alpha]);
        doc.expect_list(t, row, "helix angle (deg)", &[beta]);
        doc.expect_list(t, row, "backlash (m)", &[backlash]);
        for (_, pinion, gear) in meshes {
            doc.expect_text(t, row, "pinion, gear", pinion);
            doc.expect_text(t, row, "pinion, gear", gear);
        }
    }
    for s in trains() {
        assert_eq!(s.gear_meshes.len(), 8, "{}", s.name);
        for (_, meshes, x, rp, rg, k, zeta, alpha, beta, backlash) in MESH_STAGES {
            for (name, pinion, gear) in meshes {
                let m = s.gear_meshes.iter().find(|m| m.name == name).unwrap();
                let what = format!("{}: {name}", s.name);
                assert_eq!(
                    (m.pinion.as_str(), m.gear.as_str()),
                    (pinion, gear),
                    "{what}"
                );
                assert_eq!(m.carrier, "case", "{what}");
                assert_eq!(m.kind, MeshKind::External, "{what}");
                assert_close(&what, global_x(&s, "case", m.origin.xyz[0]), x);
                assert_eq!((m.pinion_radius, m.gear_radius), (rp, rg), "{what}");
                assert_eq!(m.stiffness, MeshStiffnessSpec::Torsional(k), "{what}");
                assert_eq!(m.damping, MeshDampingSpec::Ratio(zeta), "{what}");
                match m.pressure_angle {
                    PressureAngleSpec::Normal(a) => assert_close(&what, a, deg(alpha)),
                    other => panic!("{what}: {other:?}"),
                }
                match m.helix {
                    HelixSpec::Double { helix_angle } => {
                        assert_close(&what, helix_angle, deg(beta))
                    }
                    other => panic!("{what}: {other:?}"),
                }
                assert_eq!(m.backlash, backlash, "{what}");
                assert_eq!(m.flanks, FlanksSpec::DrivingPinion, "{what}");
                assert!(m.stiffness_harmonics.is_empty() && m.te_harmonics.is_empty());
            }
        }
    }
}

#[test]
fn gearbox_bearings() {
    let doc = gearbox_doc();
    let t = "bearing body";
    for (b, names, class, xs, kr, cr, ka, ca) in BEARINGS {
        doc.expect_text(t, b, "bearings", names[0]);
        doc.expect_text(t, b, "bearings", names[names.len() - 1]);
        assert_eq!(doc.cell(t, b, "class"), class, "{b}");
        doc.expect_list(t, b, "x (m)", xs);
        doc.expect_list(t, b, "radial stiffness (N/m)", &[kr]);
        doc.expect_list(t, b, "radial damping (N s/m)", &[cr]);
        doc.expect_list(t, b, "axial stiffness, first bearing (N/m)", &[ka]);
        doc.expect_list(t, b, "axial damping, first bearing (N s/m)", &[ca]);
    }
    for s in trains() {
        assert_eq!(s.bearings.len(), 26, "{}", s.name);
        assert_eq!(
            BEARINGS.iter().map(|b| b.1.len()).sum::<usize>(),
            26,
            "every bearing in the table"
        );
        for (b, names, _, xs, kr, cr, ka, ca) in BEARINGS {
            let axis = body(&s, b).pose.xyz;
            for (i, (name, x)) in names.iter().zip(xs).enumerate() {
                let what = format!("{}: {name}", s.name);
                let g = s.bearings.iter().find(|g| g.name == *name).unwrap();
                assert_eq!((g.parent.as_str(), g.child.as_str()), ("case", b), "{what}");
                assert_close(&what, global_x(&s, "case", g.origin.xyz[0]), *x);
                // on the rotor's axis (the case frame is the global one shifted along x)
                assert_eq!(
                    [g.origin.xyz[1], g.origin.xyz[2]],
                    [axis[1], axis[2]],
                    "{what}"
                );
                assert_eq!(g.origin.rpy, [0.0; 3], "{what}");
                assert_eq!((g.radial_stiffness, g.radial_damping), (kr, cr), "{what}");
                let (a, c) = if i == 0 { (ka, ca) } else { (0.0, 0.0) };
                assert_eq!((g.axial_stiffness, g.axial_damping), (a, c), "{what}");
                assert_eq!((g.tilt_stiffness, g.tilt_damping), (0.0, 0.0), "{what}");
            }
        }
        let case = body(&s, "case");
        assert_eq!(case.pose.xyz, [1.0, 0.0, 0.0]);
    }
}

#[test]
fn gearbox_quill_shafts() {
    let doc = gearbox_doc();
    let (t, v) = ("quill shaft quantity", "value");
    doc.expect(t, "length", v, &[QUILL_LENGTH]);
    doc.expect(t, "outer diameter", v, &[QUILL_OD]);
    doc.expect(t, "inner diameter", v, &[QUILL_ID]);
    doc.expect(t, "Young's modulus", v, &[STEEL_E]);
    doc.expect(t, "shear modulus", v, &[STEEL_G]);
    doc.expect(t, "density", v, &[STEEL_RHO]);
    doc.expect(
        t,
        "stiffness-proportional damping time",
        v,
        &[QUILL_DAMPING_TIME],
    );
    assert_eq!(doc.cell(t, "mass added to the end bodies", v), "no");
    for s in trains() {
        assert_eq!(s.quill_shafts.len(), 4, "{}", s.name);
        for (name, rg, lsp) in QUILLS {
            let q = s.quill_shafts.iter().find(|q| q.name == name).unwrap();
            let what = format!("{}: {name}", s.name);
            assert_eq!((q.parent.as_str(), q.child.as_str()), (rg, lsp), "{what}");
            // from the 1RG centre along -x (yaw 180 deg) to the LSP centre
            assert_eq!(q.origin.xyz, [0.0; 3], "{what}");
            assert_eq!(q.origin.rpy, [0.0, 0.0, PI], "{what}");
            assert_eq!(
                body(&s, rg).pose.xyz[0] - q.length,
                body(&s, lsp).pose.xyz[0]
            );
            assert_eq!(q.length, QUILL_LENGTH, "{what}");
            assert_eq!(
                (q.outer_diameter, q.inner_diameter),
                (QUILL_OD, QUILL_ID),
                "{what}"
            );
            assert_eq!(
                (q.youngs_modulus, q.shear_modulus),
                (STEEL_E, STEEL_G),
                "{what}"
            );
            assert_eq!(q.density, STEEL_RHO, "{what}");
            assert!(!q.split_mass, "{what}");
            assert_eq!(q.damping_time, QUILL_DAMPING_TIME, "{what}");
        }
    }
}

#[test]
fn gearbox_coupling_joints() {
    let doc = gearbox_doc();
    let (t, v) = ("coupling-joint quantity", "value");
    doc.expect(t, "position x", v, &[CJ_X]);
    doc.expect(t, "position y", v, &[CJ_Y]);
    doc.expect(t, "axial stiffness K_x = K_ax", v, &[CJ_K_AX]);
    doc.expect(t, "lateral stiffness K_y = K_z", v, &[CJ_K_LATERAL]);
    doc.expect(t, "tilt stiffness K_rotY = K_rotZ", v, &[CJ_K_TILT]);
    doc.expect(t, "bending spring K_bend", v, &[CJ_K_BEND]);
    doc.expect(t, "length L", v, &[CJ_LENGTH]);
    doc.expect(t, "translational damping", v, &[CJ_C_TRANSLATION]);
    doc.expect(t, "rotational damping", v, &[CJ_C_ROTATION]);
    let limit_rows = [
        "axial misalignment, lower limit",
        "axial misalignment, upper limit",
        "lateral misalignment dy, either sign",
        "vertical misalignment dz, either sign",
        "angular misalignment theta_y, either sign",
        "angular misalignment theta_z, either sign",
    ];
    for (row, value) in limit_rows.iter().zip(CJ_LIMITS_MM_DEG) {
        doc.expect(t, row, v, &[value]);
    }
    // the element's K_bend and L reproduce the paper's three global stiffnesses
    assert_close(
        "K_y",
        CJ_K_BEND / (2.0 * CJ_LENGTH * CJ_LENGTH),
        CJ_K_LATERAL,
    );
    assert_eq!(CJ_K_BEND / 2.0, CJ_K_TILT);
    for s in trains() {
        assert_eq!(s.coupling_joints.len(), 2, "{}", s.name);
        for (name, hsp, y) in COUPLING_JOINTS {
            let c = s.coupling_joints.iter().find(|c| c.name == name).unwrap();
            let what = format!("{}: {name}", s.name);
            assert_eq!(
                (c.parent.as_str(), c.child.as_str()),
                ("ground", hsp),
                "{what}"
            );
            assert_eq!(c.origin.xyz, [CJ_X, y, 0.0], "{what}");
            assert_eq!(y.abs(), CJ_Y);
            assert_eq!(c.axial_stiffness, CJ_K_AX, "{what}");
            assert_eq!(c.bending_stiffness, CJ_K_BEND, "{what}");
            assert_close(&what, c.length, CJ_LENGTH);
            assert_close(&what, c.length, (CJ_K_BEND / (2.0 * CJ_K_LATERAL)).sqrt());
            assert_eq!(c.translational_damping, CJ_C_TRANSLATION, "{what}");
            assert_eq!(c.rotational_damping, CJ_C_ROTATION, "{what}");
            let l = c.limits.unwrap_or_else(|| panic!("{what}: no limits"));
            let [dx_min, dx_max, dy, dz, ty, tz] = CJ_LIMITS_MM_DEG;
            assert_close(&what, l.dx_min, dx_min * 1e-3);
            assert_close(&what, l.dx_max, dx_max * 1e-3);
            assert_close(&what, l.dy, dy * 1e-3);
            assert_close(&what, l.dz, dz * 1e-3);
            assert_close(&what, l.theta_y, deg(ty));
            assert_close(&what, l.theta_z, deg(tz));
        }
    }
}

#[test]
fn gearbox_shaft_line() {
    let doc = gearbox_doc();
    let (t, v) = ("shaft-line quantity", "value");
    doc.expect(t, "flange position x", v, &[FLANGE_X]);
    doc.expect(t, "propeller position x", v, &[PROPELLER_X]);
    doc.expect(t, "length", v, &[LINE_LENGTH]);
    doc.expect(t, "outer diameter", v, &[LINE_OD]);
    doc.expect(t, "inner diameter", v, &[LINE_ID]);
    doc.expect(t, "Young's modulus", v, &[STEEL_E]);
    doc.expect(t, "shear modulus", v, &[STEEL_G]);
    doc.expect(t, "density", v, &[STEEL_RHO]);
    doc.expect(t, "largest element length", v, &[LINE_ELEMENT]);
    doc.expect(t, "fixed-interface cut-off frequency", v, &[LINE_CUTOFF_HZ]);
    doc.expect(
        t,
        "fixed-interface modes, the paper's option",
        v,
        &[LINE_PAPER_MODES],
    );
    doc.expect(t, "modal damping ratio", v, &[LINE_MODAL_DAMPING]);
    for (name, x, station, axial) in LINE_SUPPORTS {
        doc.expect_list("line bearing", name, "x (m)", &[x]);
        doc.expect_list("line bearing", name, "station (m)", &[station]);
        let kind = if axial {
            "lateral and axial"
        } else {
            "lateral"
        };
        assert_eq!(doc.cell("line bearing", name, "constraint"), kind, "{name}");
    }
    assert_eq!(FLANGE_X - PROPELLER_X, LINE_LENGTH);
    for s in trains() {
        assert_eq!(s.flexible_bodies.len(), 1, "{}", s.name);
        let f = &s.flexible_bodies[0];
        assert_eq!(f.name, "shaft_line");
        // stations run aft from the flange: global x = FLANGE_X - station
        assert_eq!(f.origin.xyz, [FLANGE_X, 0.0, 0.0]);
        assert_eq!(f.origin.rpy, [0.0, 0.0, PI]);
        match &f.model {
            FlexModelSpec::BeamLine {
                segments,
                point_masses,
            } => {
                assert_eq!(segments.len(), 1);
                let g = &segments[0];
                assert_eq!((g.x_start, g.x_end), (0.0, LINE_LENGTH));
                assert_eq!((g.outer_diameter, g.inner_diameter), (LINE_OD, LINE_ID));
                assert_eq!((g.youngs_modulus, g.shear_modulus), (STEEL_E, STEEL_G));
                assert_eq!(g.density, STEEL_RHO);
                assert_eq!(g.max_element_length, LINE_ELEMENT);
                assert!(point_masses.is_empty(), "the propeller is a body");
            }
            other => panic!("{other:?}"),
        }
        let iface: Vec<_> = f
            .interfaces
            .iter()
            .map(|i| {
                (
                    i.name.as_str(),
                    i.station,
                    i.body.as_str(),
                    i.connection.clone(),
                )
            })
            .collect();
        assert_eq!(
            iface,
            [
                ("flange", 0.0, "2RG", InterfaceConnection::Fixed),
                (
                    "propeller_flange",
                    LINE_LENGTH,
                    "propeller",
                    InterfaceConnection::Fixed
                ),
            ]
        );
        assert_eq!(f.supports.len(), LINE_SUPPORTS.len());
        for (name, x, station, axial) in LINE_SUPPORTS {
            let sp = f.supports.iter().find(|p| p.name == name).unwrap();
            assert_eq!(sp.station, station, "{name}");
            assert_close(name, FLANGE_X - sp.station, x);
            let kind = if axial {
                SupportKind::LateralAxial
            } else {
                SupportKind::Lateral
            };
            assert_eq!(sp.kind, kind, "{name}");
        }
        assert_eq!(f.modes, ModeSelection::Cutoff(LINE_CUTOFF_HZ));
        assert_eq!(f.modal_damping, LINE_MODAL_DAMPING);
        assert_close("propeller x", FLANGE_X - LINE_LENGTH, PROPELLER_X);
    }
}

#[test]
fn gearbox_case_support_and_isolators() {
    let doc = gearbox_doc();
    let (t, v) = ("isolator quantity", "value");
    doc.expect(t, "axial stiffness K_a", v, &[K_A]);
    doc.expect(t, "radial stiffness K_r", v, &[K_R]);
    for (name, value) in DESIGN {
        doc.expect(t, name, v, &[value]);
    }
    doc.expect(
        t,
        "damping time (D = tau K, axial and radial)",
        v,
        &[ISOLATOR_DAMPING_TIME],
    );
    assert_eq!(doc.cell(t, "chocked (preloaded)", v), "yes");
    for (name, chocked_name, position, axis) in ISOLATORS {
        assert_eq!(
            doc.cell("isolator", name, "name in chocked_block"),
            chocked_name
        );
        doc.expect_list(
            "isolator",
            name,
            "position relative to the case CM (m)",
            &position,
        );
        doc.expect_list("isolator", name, "axis", &axis);
    }
    // the positions are the paper's layout of the six design variables
    let d = |n: &str| DESIGN.iter().find(|(k, _)| *k == n).unwrap().1;
    let (xa, ya, za, xb, yb, zb) = (d("x_A"), d("y_A"), d("z_A"), d("x_B"), d("y_B"), d("z_B"));
    let layout = [
        [xa, ya, za],
        [xa, -ya, za],
        [0.0, ya, za],
        [0.0, -ya, za],
        [-xa, ya, za],
        [-xa, -ya, za],
        [xb, yb, zb],
        [xb, -yb, zb],
    ];
    for (iso, p) in ISOLATORS.iter().zip(layout) {
        assert_eq!(iso.2, p, "{}", iso.0);
    }

    // hard_mounted: the case fixed to ground at its CM, no isolators
    let hard = scenario("hard_mounted");
    assert!(hard.mounts.is_empty());
    let j = hard.joints.iter().find(|j| j.child == "case").unwrap();
    assert_eq!((j.kind, j.parent.as_str()), (JointKind::Fixed, "ground"));
    assert_eq!(j.origin.xyz, BODIES[11].2);

    // resilient and chocked_block: the eight chocked isolators
    for (s, by_resilient_name) in [
        (scenario("resilient"), true),
        (scenario("chocked_block"), false),
    ] {
        assert!(
            !s.joints
                .iter()
                .any(|j| j.child == "case" && j.kind == JointKind::Fixed)
        );
        assert_eq!(s.mounts.len(), 8, "{}", s.name);
        assert_eq!(
            inertial(body(&s, "case")).origin.xyz,
            [0.0; 3],
            "positions are from the CM"
        );
        for (name, chocked_name, position, axis) in ISOLATORS {
            let n = if by_resilient_name {
                name
            } else {
                chocked_name
            };
            let what = format!("{}: {n}", s.name);
            let m = s.mounts.iter().find(|m| m.name == n).unwrap();
            assert_eq!(m.body, "case", "{what}");
            assert_eq!(m.position, position, "{what}");
            assert_eq!(m.axis, axis, "{what}");
            assert_close(&what, m.axial_stiffness, K_A);
            assert_close(&what, m.radial_stiffness, K_R);
            match m.damping {
                MountDampingSpec::Time(tau) => assert_close(&what, tau, ISOLATOR_DAMPING_TIME),
                other => panic!("{what}: {other:?}"),
            }
            assert!(m.chocked, "{what}");
        }
    }
}

#[test]
fn gearbox_analysis_settings() {
    let doc = gearbox_doc();
    let t = "analysis setting";
    let (train_col, block_col) = ("hard_mounted and resilient", "chocked_block");
    for (row, train, block) in ANALYSIS {
        for (col, v) in [(train_col, train), (block_col, block)] {
            match v {
                Some(v) => doc.expect_list(t, row, col, &[v]),
                None => assert_eq!(doc.cell(t, row, col), "none", "{row}, {col}"),
            }
        }
    }
    let start = "start from the equilibrium at rest";
    assert_eq!(doc.cell(t, start, train_col), "yes");
    assert_eq!(doc.cell(t, start, block_col), "no");
    let get = |row: &str, train: bool| {
        let r = ANALYSIS.iter().find(|r| r.0 == row).unwrap();
        if train { r.1 } else { r.2 }
    };
    for (s, train) in [
        (scenario("hard_mounted"), true),
        (scenario("resilient"), true),
        (scenario("chocked_block"), false),
    ] {
        let a = &s.analysis;
        let what = s.name.clone();
        assert_eq!(s.gravity, [0.0, 0.0, -GRAVITY], "{what}");
        assert_eq!(Some(-s.gravity[2]), get("gravity along -z", train));
        assert_close(&what, a.step, get("time step", train).unwrap());
        assert_close(
            &what,
            a.rho_inf,
            get("rho_inf (generalized-alpha)", train).unwrap(),
        );
        assert_close(&what, a.end_time, get("end time", train).unwrap());
        assert_close(
            &what,
            a.output_interval,
            get("output interval", train).unwrap(),
        );
        assert_eq!(a.settle_window, get("settle window", train), "{what}");
        assert_eq!(a.average_window, get("average window", train), "{what}");
        assert_eq!(a.settle_tolerance, None, "{what}");
        assert_eq!(a.steady_tolerance, None, "{what}");
        assert_eq!(a.start_from_rest, train, "{what}");
    }
}

// ---------------------------------------------------------------------------------------
// docs/reference-uuv.md
// ---------------------------------------------------------------------------------------

fn x_of(s: &ModelSpec, name: &str) -> f64 {
    body(s, name).pose.xyz[0]
}

/// Mass (kg) and polar inertia (kg m^2) of a solid segment.
fn segment_mass(d_mm: f64, length: f64) -> (f64, f64) {
    let d = d_mm * 1e-3;
    (
        STEEL_RHO * PI * d * d / 4.0 * length,
        STEEL_RHO * PI * d.powi(4) / 32.0 * length,
    )
}

/// Mass (kg) and polar inertia (kg m^2) of a hub annulus.
fn hub_mass(od_mm: f64, bore_mm: f64, length_mm: f64) -> (f64, f64) {
    let (od, bore, l) = (od_mm * 1e-3, bore_mm * 1e-3, length_mm * 1e-3);
    (
        STEEL_RHO * PI * (od * od - bore * bore) * l / 4.0,
        STEEL_RHO * PI * (od.powi(4) - bore.powi(4)) * l / 32.0,
    )
}

#[test]
fn uuv_material_and_segments() {
    let doc = uuv_doc();
    let (t, v) = ("material quantity", "value");
    doc.expect(t, "Young's modulus", v, &[STEEL_E]);
    doc.expect(t, "shear modulus", v, &[STEEL_G]);
    doc.expect(t, "density", v, &[STEEL_RHO]);
    for (name, x0, x1, d, l) in SEGMENTS {
        doc.expect_list("segment", name, "X from (m)", &[x0]);
        doc.expect_list("segment", name, "X to (m)", &[x1]);
        doc.expect_list("segment", name, "diameter (mm)", &[d]);
        doc.expect_list("segment", name, "length (mm)", &[l]);
        assert_close(name, (x1 - x0) * 1e3, l);
        let (m, j) = segment_mass(d, x1 - x0);
        doc.expect_rounded("segment", name, "mass (kg)", m);
        doc.expect_rounded("segment", name, "polar inertia (kg m^2)", j);
    }
    let s = scenario("uuv_shaft");
    for b in &s.bodies {
        match b.mass {
            MassSpec::Geometry { density } => assert_close(&b.name, density, STEEL_RHO),
            ref other => panic!("{}: {other:?}", b.name),
        }
    }
    for q in &s.quill_shafts {
        assert_close(&q.name, q.youngs_modulus, STEEL_E);
        assert_close(&q.name, q.shear_modulus, STEEL_G);
        assert_close(&q.name, q.density, STEEL_RHO);
        assert_eq!(q.inner_diameter, 0.0, "{}", q.name);
        assert_eq!(q.origin.xyz, [0.0; 3], "{}", q.name);
        assert_close(&q.name, x_of(&s, &q.child) - x_of(&s, &q.parent), q.length);
    }
    for (name, x0, x1, d, _) in SEGMENTS {
        assert!(
            s.bodies.iter().any(|b| close(b.pose.xyz[0], x0)),
            "{name}: no node at {x0}"
        );
        assert!(
            s.bodies.iter().any(|b| close(b.pose.xyz[0], x1)),
            "{name}: no node at {x1}"
        );
        let beams: Vec<_> = s
            .quill_shafts
            .iter()
            .filter(|q| {
                let mid = 0.5 * (x_of(&s, &q.parent) + x_of(&s, &q.child));
                mid > x0 && mid < x1
            })
            .collect();
        assert!(!beams.is_empty(), "{name}");
        for q in &beams {
            assert_close(&q.name, q.outer_diameter, d * 1e-3);
        }
        let total: f64 = beams.iter().map(|q| q.length).sum();
        assert_close(name, total, x1 - x0);
    }
}

#[test]
fn uuv_bearings() {
    let doc = uuv_doc();
    let t = "bearing";
    for (row, _, _, dm, z, d, ri, ro, clearance, bore, width, x) in UUV_BEARINGS {
        doc.expect_list(t, row, "pitch diameter (mm)", &[dm]);
        doc.expect_list(t, row, "balls", &[z as f64]);
        doc.expect_list(t, row, "ball diameter (mm)", &[d]);
        doc.expect_list(t, row, "inner groove radius (mm)", &[ri]);
        doc.expect_list(t, row, "outer groove radius (mm)", &[ro]);
        assert_eq!(doc.cell(t, row, "clearance class"), "C0");
        doc.expect_list(t, row, "radial clearance (um)", &[clearance]);
        doc.expect_list(t, row, "bore (mm)", &[bore]);
        doc.expect_list(t, row, "width (mm)", &[width]);
        doc.expect_list(t, row, "centre X (m)", &[x]);
    }
    let s = scenario("uuv_shaft");
    assert_eq!(s.ball_bearings.len(), 4);
    for (i, (row, name, journal, dm, z, d, ri, ro, clearance, bore, _, x)) in
        UUV_BEARINGS.into_iter().enumerate()
    {
        let what = format!("{name} ({row})");
        let b = s.ball_bearings.iter().find(|b| b.name == name).unwrap();
        assert_eq!(
            (b.parent.as_str(), b.child.as_str()),
            ("ground", journal),
            "{what}"
        );
        assert_eq!(b.origin.xyz, [x, 0.0, 0.0], "{what}");
        assert_eq!(x_of(&s, journal), x, "{what}");
        assert_eq!(b.damping, 0.0, "{what}");
        assert_eq!(b.source, BallBearingSource::Table1(i + 1), "{what}");
        // the library entry the scenario names holds the table
        let lib = b.source.bearing().unwrap();
        let g = lib.geometry();
        assert_close(&what, g.pitch_diameter, dm * 1e-3);
        assert_eq!(g.ball_count, z, "{what}");
        assert_close(&what, g.ball_diameter, d * 1e-3);
        assert_close(&what, g.inner_groove_radius, ri * 1e-3);
        assert_close(&what, g.outer_groove_radius, ro * 1e-3);
        match g.arrangement {
            Arrangement::DeepGroove { radial_clearance } => {
                assert_close(&what, radial_clearance, clearance * 1e-6)
            }
            other => panic!("{what}: {other:?}"),
        }
        assert_close(
            &what,
            BallBearing::uuv_table1_bore(i + 1).unwrap(),
            bore * 1e-3,
        );
        for m in [g.ball_material, g.ring_material] {
            assert_eq!((m.elastic_modulus, m.poisson_ratio), BALL_STEEL, "{what}");
        }
    }
}

#[test]
fn uuv_hubs_and_coupling() {
    let doc = uuv_doc();
    for (row, _, od, bore, l, x) in HUBS {
        doc.expect_list("hub", row, "outer diameter (mm)", &[od]);
        doc.expect_list("hub", row, "bore (mm)", &[bore]);
        doc.expect_list("hub", row, "length (mm)", &[l]);
        doc.expect_list("hub", row, "lumped at X (m)", &[x]);
        let (m, j) = hub_mass(od, bore, l);
        doc.expect_rounded("hub", row, "mass (kg)", m);
        doc.expect_rounded("hub", row, "polar inertia (kg m^2)", j);
    }
    let (t, v) = ("coupling quantity", "value");
    doc.expect(
        t,
        "torsional stiffness in the scenario",
        v,
        &[COUPLING_TORSION_NM_PER_DEG],
    );
    doc.expect(t, "radial stiffness", v, &[COUPLING_RADIAL]);
    doc.expect(t, "axial stiffness", v, &[COUPLING_AXIAL]);
    doc.expect(t, "bending stiffness", v, &[COUPLING_BENDING]);
    doc.expect(t, "damping in the scenario", v, &[0.0]);
    doc.expect(t, "drive-side node X", v, &[HUBS[0].5]);
    doc.expect(t, "stern-side node X", v, &[HUBS[1].5]);
    doc.expect(t, "element frame X", v, &[COUPLING_FRAME_X]);

    let s = scenario("uuv_shaft");
    for (row, link, od, bore, l, x) in HUBS {
        let b = body(&s, link);
        assert_eq!(b.pose.xyz, [x, 0.0, 0.0], "{row}");
        let hub = b
            .collisions
            .iter()
            .find(|c| c.name.as_deref() == Some("hub"))
            .unwrap_or_else(|| panic!("{row}: no collision named hub"));
        assert_eq!(hub.origin.xyz, [0.0; 3], "{row}: centred on its node");
        match hub.geometry {
            GeometrySpec::Cylinder {
                radius,
                length,
                inner_radius,
            } => {
                assert_close(row, 2.0 * radius, od * 1e-3);
                assert_close(row, 2.0 * inner_radius, bore * 1e-3);
                assert_close(row, length, l * 1e-3);
            }
            ref other => panic!("{row}: {other:?}"),
        }
    }
    assert_eq!(s.couplings.len(), 1);
    let c = &s.couplings[0];
    assert_eq!(
        (c.name.as_str(), c.parent.as_str(), c.child.as_str()),
        ("coupling", HUBS[0].1, HUBS[1].1)
    );
    assert_close(
        "coupling frame",
        global_x(&s, &c.parent, c.origin.xyz[0]),
        COUPLING_FRAME_X,
    );
    assert_close("mid-gap", COUPLING_FRAME_X, 0.5 * (HUBS[0].5 + HUBS[1].5));
    match &c.kind {
        CouplingKindSpec::Elastomeric {
            axial,
            radial,
            bending,
            torsion,
        } => {
            assert_close(
                "torsion",
                torsion.stiffness,
                COUPLING_TORSION_NM_PER_DEG * 180.0 / PI,
            );
            assert_close("radial", radial.stiffness, COUPLING_RADIAL);
            assert_close("axial", axial.stiffness, COUPLING_AXIAL);
            assert_close("bending", bending.stiffness, COUPLING_BENDING);
            for sd in [axial, radial, bending, torsion] {
                assert_eq!(sd.damping, 0.0);
            }
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn uuv_discretisation_and_settings() {
    let doc = uuv_doc();
    for (row, x0, x1, n, l) in INTERVALS {
        doc.expect_list("interval", row, "X from (m)", &[x0]);
        doc.expect_list("interval", row, "X to (m)", &[x1]);
        doc.expect_list("interval", row, "slices", &[n as f64]);
        doc.expect_list("interval", row, "slice length (mm)", &[l]);
        assert_close(row, n as f64 * l * 1e-3, x1 - x0);
    }
    let (t, v) = ("scenario setting", "value");
    doc.expect(t, "time step", v, &[UUV_STEP]);
    doc.expect(t, "rho_inf (generalized-alpha)", v, &[UUV_RHO_INF]);
    doc.expect(t, "end time", v, &[UUV_END_TIME]);
    doc.expect(t, "output interval", v, &[UUV_OUTPUT_INTERVAL]);
    doc.expect(t, "prescribed speed at bearing #1", v, &[UUV_SPEED_RPM]);
    doc.expect(t, "prescribed speed position X", v, &[UUV_SPEED_X]);
    doc.expect(t, "largest slice", v, &[LARGEST_SLICE_MM]);

    let s = scenario("uuv_shaft");
    // every node of the file is listed in the document, in X order (exact: file literals)
    let mut xs: Vec<f64> = s.bodies.iter().map(|b| b.pose.xyz[0]).collect();
    xs.sort_by(f64::total_cmp);
    let (drive_xs, stern_xs): (Vec<f64>, Vec<f64>) = xs.iter().partition(|&&x| x <= HUBS[0].5);
    doc.expect_list("shaft nodes", "drive shaft", "node X (m)", &drive_xs);
    doc.expect_list("shaft nodes", "stern shaft", "node X (m)", &stern_xs);
    let drive = s
        .bodies
        .iter()
        .filter(|b| b.pose.xyz[0] <= HUBS[0].5)
        .count();
    let stern = s
        .bodies
        .iter()
        .filter(|b| b.pose.xyz[0] >= HUBS[1].5)
        .count();
    assert_eq!((drive, stern), (DRIVE_NODES, STERN_NODES));
    assert_eq!(s.bodies.len(), DRIVE_NODES + STERN_NODES);
    assert_eq!(
        s.quill_shafts.len(),
        INTERVALS.iter().map(|i| i.3).sum::<usize>()
    );
    for (row, x0, x1, n, l) in INTERVALS {
        let beams: Vec<_> = s
            .quill_shafts
            .iter()
            .filter(|q| {
                let mid = 0.5 * (x_of(&s, &q.parent) + x_of(&s, &q.child));
                mid > x0 && mid < x1
            })
            .collect();
        assert_eq!(beams.len(), n, "{row}");
        for q in beams {
            assert_close(&q.name, q.length, l * 1e-3);
            assert!(q.length <= LARGEST_SLICE_MM * 1e-3 * (1.0 + 1e-12));
        }
    }
    let a = &s.analysis;
    assert_close("step", a.step, UUV_STEP);
    assert_close("rho_inf", a.rho_inf, UUV_RHO_INF);
    assert_close("end time", a.end_time, UUV_END_TIME);
    assert_close("output interval", a.output_interval, UUV_OUTPUT_INTERVAL);
    assert_eq!(s.gravity, [0.0; 3], "no gravity (paper)");
    assert!(s.loads.is_empty(), "no load torque in the scenario");
    assert_eq!(s.prescribed_speeds.len(), 1);
    let p = &s.prescribed_speeds[0];
    assert_eq!(
        (p.parent.as_str(), p.child.as_str()),
        ("ground", UUV_BEARINGS[0].2)
    );
    assert_eq!(p.origin.xyz, [UUV_SPEED_X, 0.0, 0.0]);
    assert_eq!(
        UUV_SPEED_X, UUV_BEARINGS[0].11,
        "at the centre of bearing #1"
    );
    assert_eq!(
        p.profile,
        SpeedProfileSpec::Constant(UUV_SPEED_RPM * PI / 30.0)
    );
}

#[test]
fn uuv_table2_and_mass_report() {
    let doc = uuv_doc();
    // Table 2: the header holds k, the row the frequencies
    let t = doc
        .tables
        .iter()
        .find(|t| t.header[0] == "k (N m/deg)")
        .expect("the Table 2 table");
    let ks: Vec<f64> = t.header[1..].iter().map(|c| c.parse().unwrap()).collect();
    let row = t
        .rows
        .iter()
        .find(|r| r[0] == "first torsional natural frequency, UUV paper Table 2 (Hz)")
        .expect("the Table 2 row");
    let hz: Vec<f64> = row[1..].iter().map(|c| c.parse().unwrap()).collect();
    let doc_table: Vec<(f64, f64)> = ks.into_iter().zip(hz).collect();
    assert_eq!(doc_table, UUV_TABLE2);
    assert_eq!(TABLE2, UUV_TABLE2, "analyses::uuv::TABLE2");

    // mass report: from the segment and hub tables, printed rounded, and the scenario's
    let part = |shaft: char| {
        SEGMENTS
            .iter()
            .filter(|s| s.0.starts_with(shaft))
            .map(|s| segment_mass(s.3, s.2 - s.1))
            .fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1))
    };
    let hubs = HUBS
        .iter()
        .map(|h| hub_mass(h.2, h.3, h.4))
        .fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    let (d, st) = (part('D'), part('S'));
    let total = (d.0 + st.0 + hubs.0, d.1 + st.1 + hubs.1);
    for (row, (m, j)) in [
        ("drive shaft", d),
        ("stern shaft", st),
        ("hubs", hubs),
        ("total", total),
    ] {
        doc.expect_rounded("mass report", row, "mass (kg)", m);
        doc.expect_rounded("mass report", row, "polar inertia (kg m^2)", j);
    }
    let s = scenario("uuv_shaft");
    let (mut m, mut j) = (0.0, 0.0);
    for b in &s.bodies {
        let mp = s.mass_properties(b).unwrap();
        m += mp.mass;
        // polar inertia about the line (the CM lies on it)
        j += mp.inertia[(0, 0)] + mp.mass * (mp.com[1].powi(2) + mp.com[2].powi(2));
    }
    assert_close("total mass", m, total.0);
    assert_close("total polar inertia", j, total.1);
}

// ---------------------------------------------------------------------------------------
// User-facing text
// ---------------------------------------------------------------------------------------

/// Files of the repository that git tracks (relative paths).
fn tracked_files() -> Vec<String> {
    let out = Command::new("git")
        .arg("ls-files")
        .arg("-z")
        .current_dir(root())
        .output()
        .unwrap_or_else(|e| panic!("cannot run git ls-files: {e}"));
    assert!(
        out.status.success(),
        "git ls-files failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .expect("file names are UTF-8")
        .split('\0')
        .filter(|p| !p.is_empty())
        .map(str::to_string)
        .collect()
}

/// A text file's content, or `None` for a binary (NUL byte or not UTF-8) or missing file.
fn text_of(path: &Path) -> Option<String> {
    let bytes = std::fs::read(path).ok()?;
    if bytes.contains(&0) {
        return None;
    }
    String::from_utf8(bytes).ok()
}

/// Positions in `line` where `needle` starts a path: the relative one (`NEEDLES[0]`)
/// anywhere; an absolute directory where its slash is not part of a longer relative path (not
/// preceded by a name character: sub-directories of `target` and URLs are not machine paths).
fn path_hits(line: &str, needle: &str) -> bool {
    line.match_indices(needle).any(|(i, _)| {
        needle.starts_with("..")
            || !line[..i]
                .chars()
                .next_back()
                .is_some_and(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | '-'))
    })
}

#[test]
fn no_paths_outside_repository() {
    // spelled in pieces, so that this file names no such path itself
    const NEEDLES: [&str; 5] = [
        concat!("..", "/shared"),
        concat!("/", "work/"),
        concat!("/", "home/"),
        concat!("/", "root/"),
        concat!("/", "tmp/"),
    ];
    const SKIP: [&str; 1] = ["Cargo.lock"];
    let root = root();
    let mut found = Vec::new();
    let files = tracked_files();
    assert!(
        files.iter().any(|f| f == "Cargo.toml"),
        "git ls-files listed no Cargo.toml"
    );
    for f in files.iter().filter(|f| !SKIP.contains(&f.as_str())) {
        let Some(text) = text_of(&root.join(f)) else {
            continue;
        };
        for (n, line) in text.lines().enumerate() {
            for needle in NEEDLES {
                if path_hits(line, needle) {
                    found.push(format!("{f}:{}: {needle}: {}", n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "{} references to paths outside the repository (users have only the repository):\n{}",
        found.len(),
        found.join("\n")
    );
}

fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.filter_map(Result::ok).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// "seed" then one or more spaces or backticks then "00" (`seed 002`, ``seed `000_...` ``),
/// case-insensitive. Identifiers such as `seed001_8x9` (benchmark names) are not text.
fn names_a_seed(line: &str) -> bool {
    let l = line.to_lowercase();
    l.match_indices("seed").any(|(i, _)| {
        let rest = &l[i + 4..];
        let trimmed = rest.trim_start_matches([' ', '`']);
        trimmed.len() < rest.len() && trimmed.starts_with("00")
    })
}

#[test]
fn no_seed_numbers_in_user_text() {
    let root = root();
    let mut files = vec![root.join("README.md"), root.join("scenarios/README.md")];
    let mut docs = Vec::new();
    files_under(&root.join("docs"), &mut docs);
    files.extend(
        docs.into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "md")),
    );
    let mut src = Vec::new();
    files_under(&root.join("src"), &mut src);
    files.extend(src.into_iter().filter(|p| {
        p.strip_prefix(&root)
            .is_ok_and(|r| r.to_string_lossy().contains("cli"))
    }));
    let mut found = Vec::new();
    for p in &files {
        let text = std::fs::read_to_string(p)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
        let rel = p.strip_prefix(&root).unwrap_or(p).display().to_string();
        for (n, line) in text.lines().enumerate() {
            if names_a_seed(line) {
                found.push(format!("{rel}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "{} mentions of the papers by seed number in user-facing text (use the short names of docs/references.md):\n{}",
        found.len(),
        found.join("\n")
    );
}
