//! The reference train (reference-gearbox.md): scenario files equal to the code, element
//! counts, and the hard-mounted steady state against closed forms and symmetry.

use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::reference::gearbox;
use driveline::reference::gearbox::{ReferenceGearbox, ShaftLineModes};
use driveline::solvers::steady::SteadyOptions;
use std::path::Path;

#[test]
fn scenario_files_are_the_reference_spec() {
    for g in [ReferenceGearbox::hard(), ReferenceGearbox::resilient()] {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{}.urdf", g.name()));
        let mut from_file = Scenario::from_file(&p).unwrap().spec;
        let code = g.spec();
        from_file.assets = code.assets.clone();
        assert_eq!(
            from_file,
            code,
            "{} differs from ReferenceGearbox (run the write_reference_scenarios example)",
            g.name()
        );
        // and the embedded copy is the file
        let mut embedded = Scenario::builtin(g.name()).unwrap().unwrap().spec;
        embedded.assets = code.assets.clone();
        assert_eq!(embedded, code);
    }
}

#[test]
fn reference_train_has_the_documented_parts() {
    let s = ReferenceGearbox::hard().spec();
    // 12 bodies of the paper (2 input shafts, 4 1RG, 4 LSP, 2RG, case) + the propeller
    assert_eq!(s.bodies.len(), 13);
    assert_eq!(s.bearings.len(), 26);
    assert_eq!(s.gear_meshes.len(), 8);
    assert_eq!(s.quill_shafts.len(), 4);
    assert_eq!(s.coupling_joints.len(), 2);
    assert_eq!(s.flexible_bodies[0].supports.len(), 11);
    assert_eq!(ReferenceGearbox::resilient().spec().mounts.len(), 8);
    // the paper's reduction: 13 interfaces x 6 + 12 = 90 coordinates
    let paper = ReferenceGearbox {
        modes: ShaftLineModes::Paper,
        ..ReferenceGearbox::hard()
    }
    .build()
    .unwrap();
    let line = paper.node_id("shaft_line").unwrap();
    assert_eq!(paper.nodes()[line.index()].n_dof, 90);
}

#[test]
fn hard_mounted_steady_state() {
    // Without the quills' (rotating) internal damping nothing dissipates in the steady state
    // and the power balance fixes the speed exactly.
    let mut spec = ReferenceGearbox::hard().spec();
    for q in &mut spec.quill_shafts {
        q.damping_time = 0.0;
    }
    let m = driveline::analyses::chock::builder(&spec)
        .unwrap()
        .compile()
        .unwrap();
    let mut s = State::initial(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let w = s.node_velocity(&m, m.node_id("2RG").unwrap())[3];
    let w_eq = gearbox::propeller_equilibrium_speed();
    eprintln!("2RG at {w:.9} rad/s, propeller-law equilibrium {w_eq:.9} rad/s");
    // Tolerance 1e-8: power balance is exact (nothing dissipates); the torque balance is
    // resolved down to the round-off of the ~1e6 N bearing forces (residual ~1e-4 N m on
    // 5.8e4 N m, i.e. ~1e-9 in speed).
    assert!(((w - w_eq) / w_eq).abs() < 1e-8);
    // With the reference's quill damping, the quills' steady bending deflection turns at the
    // spin speed in their co-rotating frame, so their internal damping dissipates a little
    // power and the speed settles slightly lower (about 6e-8 here).
    let m = ReferenceGearbox::hard().build().unwrap();
    let mut s = State::initial(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let wd = s.node_velocity(&m, m.node_id("2RG").unwrap())[3];
    eprintln!("with quill damping: 2RG at {wd:.9} rad/s");
    assert!(wd < w && ((wd - w_eq) / w_eq).abs() < 1e-6);
    for mesh in gearbox::mesh_names() {
        let o = |q: &str| m.element_output(&m.params(), &mesh, q, &s).unwrap();
        let (te, corr, defl, mom) = (
            o("transmission_error_rad"),
            o("centre_motion_rad"),
            o("mesh_deflection_rad"),
            o("moment_nm"),
        );
        let k = if mesh.starts_with("M1") {
            3.96e8
        } else {
            2.07e9
        };
        eprintln!(
            "{mesh}: TE {te:.4e} + centre motion {corr:.4e} = {defl:.6e} rad; M/K = {:.6e}",
            mom / k
        );
        // the spin-angle TE equals M/K once the centre displacements along the line of action
        // (bearing and quill deflections) are added back; tolerance 1e-9 (exact identity
        // at steady state, where the mesh damping force vanishes)
        assert!((te + corr - defl).abs() < 1e-9 * defl.abs());
        assert!(((defl - mom / k) / defl).abs() < 1e-9);
    }
}

#[test]
fn second_stage_shares_torque_by_symmetry_without_gravity() {
    // Without gravity the train is symmetric under a half turn about x (UR <-> LL, LR <-> UL;
    // the input shafts turn the same way, so left and right are not mirror images).
    let mut spec = ReferenceGearbox::hard().spec();
    spec.gravity = [0.0; 3];
    let m = driveline::analyses::chock::builder(&spec)
        .unwrap()
        .compile()
        .unwrap();
    let mut s = State::initial(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let t = |q: &str| {
        m.element_output(&m.params(), &format!("M2_{q}"), "moment_nm", &s)
            .unwrap()
    };
    let (ur, lr, ul, ll) = (t("UR"), t("LR"), t("UL"), t("LL"));
    eprintln!(
        "second-stage moments without gravity: UR {ur:.3} LR {lr:.3} UL {ul:.3} LL {ll:.3} N m"
    );
    // Tolerance 1e-6 relative: the symmetric pairs are equal up to the Newton tolerance.
    assert!(((ur - ll) / ur).abs() < 1e-6 && ((lr - ul) / lr).abs() < 1e-6);
    // all four carry a quarter of the output torque within 1 % (the line of action tilts
    // differently relative to each pinion's bearing deflection)
    let total = ur + lr + ul + ll;
    for x in [ur, lr, ul, ll] {
        assert!((x / (total / 4.0) - 1.0).abs() < 1e-2);
    }
}
