//! Gear-mesh element: static transmission error, torsional frequency, locked-train torque
//! split, backlash, helical forces.

use driveline::elements::gear_mesh::{GearMesh, Helix};
use driveline::model::Params;
use driveline::prelude::*;
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::cell::RefCell;

const K_THETA: f64 = 3.96e8; // paper Table 1, first stage, N m/rad referred to the pinion

/// A torsional pair on revolute joints (rigid centres): pinion r = 0.2, gear r = 1.0.
fn torsional_pair(
    drive: f64,
    load: Option<TorqueLaw>,
    backlash: f64,
    w_pinion: f64,
    damping: f64,
) -> Model {
    let mut b = ModelBuilder::new();
    let tau = 5.0;
    b.add_body(
        RigidBody::new("pinion")
            .mass(500.0)
            .inertia_diag([60.0, 40.0, 40.0])
            .angular_velocity([w_pinion, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("gear")
            .mass(3500.0)
            .inertia_diag([1750.0, 950.0, 950.0])
            .position([0.0, 1.2, 0.0])
            .angular_velocity([-w_pinion / tau, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("p_seat", "ground"));
    b.add_marker(Marker::new("g_seat", "ground").at([0.0, 1.2, 0.0]));
    b.add_connector(RevoluteJoint::new("p_bearing", "p_seat", "pinion"));
    b.add_connector(RevoluteJoint::new("g_bearing", "g_seat", "gear"));
    b.add_connector(
        GearMesh::new("mesh", "pinion", "gear", "ground", 0.2, 1.0)
            .normal_pressure_angle(
                20f64.to_radians(),
                Helix::Double {
                    helix_angle: 30f64.to_radians(),
                },
            )
            .torsional_stiffness(K_THETA)
            .torsional_damping(damping)
            .backlash(backlash),
    );
    b.add_connector(ConstantLoad::torque(
        "drive",
        "pinion",
        [drive, 0.0, 0.0],
        LoadFrame::Global,
    ));
    if let Some(l) = load {
        b.add_connector(SpeedTorque::new("load", "gear", "ground", l));
    }
    b.compile().unwrap()
}

#[test]
fn static_transmission_error_is_moment_over_stiffness() {
    // Paper check value: first-stage mesh moment 29 179 N m -> TE = M/K = 7.37e-5 rad.
    let m_drive = 29_179.0;
    let law = TorqueLaw::Quadratic {
        t0: 5.0 * m_drive,
        w0: 72.0,
    };
    let m = torsional_pair(m_drive, Some(law.clone()), 0.0, 300.0, 2e4);
    let mut s = State::initial(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let te = m
        .element_output(&m.params(), "mesh", "transmission_error_rad", &s)
        .unwrap();
    let mom = m
        .element_output(&m.params(), "mesh", "moment_nm", &s)
        .unwrap();
    let exact = m_drive / K_THETA;
    eprintln!("direct: TE {te:.9e} rad, moment {mom:.6} N m, M/K = {exact:.9e}");
    // Tolerance 1e-6 relative (issue): rigid centres, so TE = M/K exactly up to Newton.
    assert!(((te - exact) / exact).abs() < 1e-6);
    assert!(((mom - m_drive) / m_drive).abs() < 1e-6);
    // time integration from the operating speeds (gear at w0 = 72 rad/s) in the undeformed
    // configuration: the mesh vibration (557 Hz, zeta = 0.085) decays onto the same TE
    let m = torsional_pair(m_drive, Some(law), 0.0, 360.0, 2e4);
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    ga.run(&mut s, 3.0, &mut ()).unwrap();
    let te_t = m
        .element_output(&m.params(), "mesh", "transmission_error_rad", &s)
        .unwrap();
    eprintln!("time integration: TE {te_t:.9e} rad");
    assert!(((te_t - exact) / exact).abs() < 1e-6);
}

#[test]
fn torsional_frequency_of_the_pair_matches_closed_form() {
    // Free vibration from a pre-twisted mesh: w^2 = k (r_b1^2/J1 + r_b2^2/J2) = K (1/J1 + tau^2/J2).
    let m = torsional_pair(0.0, None, 0.0, 0.0, 0.0);
    let mut s = State::initial(&m);
    // twist the pinion by 1e-5 rad (a rigid rotation of its pose)
    let rot = nalgebra::UnitQuaternion::from_axis_angle(&nalgebra::Vector3::x_axis(), 1e-5);
    s.rigid[0].orientation = rot * s.rigid[0].orientation;
    let h = 2e-6;
    let opts = TransientOptions {
        step: h,
        rho_inf: 1.0,
        abs_tol: 1e-15,
        rel_tol: 1e-12,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let te = RefCell::new(Vec::new());
    let mut obs = |model: &Model, _: &Params, st: &State| {
        te.borrow_mut().push((
            st.t,
            model
                .element_output(&model.params(), "mesh", "transmission_error_rad", st)
                .unwrap(),
        ));
        true
    };
    ga.run(&mut s, 0.02, &mut obs).unwrap();
    // period from upward zero crossings (linear interpolation)
    let te = te.into_inner();
    let mut crossings = Vec::new();
    for w in te.windows(2) {
        if w[0].1 < 0.0 && w[1].1 >= 0.0 {
            crossings.push(w[0].0 + (w[1].0 - w[0].0) * (-w[0].1) / (w[1].1 - w[0].1));
        }
    }
    let f_num = (crossings.len() - 1) as f64 / (crossings.last().unwrap() - crossings[0]);
    let (j1, j2, tau) = (60.0, 1750.0, 5.0);
    let f_exact = (K_THETA * (1.0 / j1 + tau * tau / j2)).sqrt() / (2.0 * std::f64::consts::PI);
    eprintln!("torsional frequency {f_num:.4} Hz, closed form {f_exact:.4} Hz");
    // Tolerance 1e-4: the period error of the trapezoidal rule (rho_inf = 1) is
    // (w h)^2/12 = 4e-6 here; the mesh is undamped for this test.
    assert!(((f_num - f_exact) / f_exact).abs() < 1e-4);
}

#[test]
fn locked_train_splits_torque_by_stiffness() {
    // One pinion drives two gears; each gear drives, through its own torsional quill, a
    // pinion on one bull gear. Quill stiffnesses k_a, k_b differ; with rigid-centred gears
    // and a locked train, the branch torques follow from compatibility: the total twist
    // (mesh 1 + quill + mesh 2, referred to the input) is equal in both branches.
    let (ka, kb) = (2e7, 5e7);
    let km1 = 4e8; // first-stage mesh, referred to the input pinion
    let km2 = 2e9; // second-stage mesh, referred to its pinion
    let mut b = ModelBuilder::new();
    let j = |name: &str, pos: [f64; 3], w: f64, b: &mut ModelBuilder| {
        b.add_body(
            RigidBody::new(name)
                .mass(100.0)
                .inertia_diag([10.0, 6.0, 6.0])
                .position(pos)
                .angular_velocity([w, 0.0, 0.0]),
        );
        let seat = format!("{name}_seat");
        b.add_marker(Marker::new(&seat, "ground").at(pos));
        b.add_connector(RevoluteJoint::new(&format!("{name}_bearing"), &seat, name));
    };
    // input pinion r=0.2 at origin; gears A (y=+1.2) and B (y=-1.2), r = 1.0
    let w_in = 100.0;
    j("input", [0.0, 0.0, 0.0], w_in, &mut b);
    j("gear_a", [0.0, 1.2, 0.0], -w_in / 5.0, &mut b);
    j("gear_b", [0.0, -1.2, 0.0], -w_in / 5.0, &mut b);
    // quill-driven pinions r = 0.3 on the same axes at x = -1, driving bull gear r = 0.9 at
    // (x=-1, y=0, z=+-...) : place pinions at y = +-1.2, bull at y = 0 needs r_p + r_bull = 1.2
    j("pinion_a", [-1.0, 1.2, 0.0], -w_in / 5.0, &mut b);
    j("pinion_b", [-1.0, -1.2, 0.0], -w_in / 5.0, &mut b);
    j("bull", [-1.0, 0.0, 0.0], w_in / 5.0 * 0.3 / 0.9, &mut b);
    b.add_marker(Marker::new("ref", "ground"));
    b.add_marker(Marker::new("ref_aft", "ground").at([-1.0, 0.0, 0.0]));
    b.add_marker(Marker::new("pa_mesh", "pinion_a").at([-1.0, 1.2, 0.0]));
    let mesh = |name: &str, p: &str, g: &str, c: &str, rp: f64, rg: f64, k: f64| {
        GearMesh::new(name, p, g, c, rp, rg)
            .pressure_angle(20f64.to_radians())
            .torsional_stiffness(k)
    };
    b.add_connector(mesh("m1a", "input", "gear_a", "ref", 0.2, 1.0, km1));
    b.add_connector(mesh("m1b", "input", "gear_b", "ref", 0.2, 1.0, km1));
    b.add_connector(mesh("m2a", "pinion_a", "bull", "ref_aft", 0.3, 0.9, km2));
    b.add_connector(mesh("m2b", "pinion_b", "bull", "ref_aft", 0.3, 0.9, km2));
    b.add_connector(TorsionalSpring::new(
        "quill_a", "gear_a", "pinion_a", ka, 0.0,
    ));
    b.add_connector(TorsionalSpring::new(
        "quill_b", "gear_b", "pinion_b", kb, 0.0,
    ));
    let t_in = 1e4;
    b.add_connector(ConstantLoad::torque(
        "drive",
        "input",
        [t_in, 0.0, 0.0],
        LoadFrame::Global,
    ));
    b.add_connector(SpeedTorque::new(
        "load",
        "bull",
        "ground",
        TorqueLaw::Quadratic {
            t0: t_in * 15.0 / 2.0 * 2.0,
            w0: w_in / 15.0,
        },
    ));
    let _ = "pa_mesh";
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let ta = m
        .element_output(&m.params(), "quill_a", "torque_nm", &s)
        .unwrap()
        .abs();
    let tb = m
        .element_output(&m.params(), "quill_b", "torque_nm", &s)
        .unwrap()
        .abs();
    // compliance of each branch referred to the quill (gear shaft): first mesh referred to
    // the gear (km1 * 5^2), the quill, the second mesh referred to its pinion
    let ca = 1.0 / (km1 * 25.0) + 1.0 / ka + 1.0 / km2;
    let cb = 1.0 / (km1 * 25.0) + 1.0 / kb + 1.0 / km2;
    let total = ta + tb;
    let share_a = (1.0 / ca) / (1.0 / ca + 1.0 / cb);
    eprintln!(
        "quill torques {ta:.6} / {tb:.6} N m; share A {:.9}, predicted {share_a:.9}",
        ta / total
    );
    // Tolerance 1e-6 (issue): rigid centres make the compliances exactly additive.
    assert!(((ta / total - share_a) / share_a).abs() < 1e-6);
    // and the total equals the input torque times the first ratio
    assert!(((total - t_in * 5.0) / (t_in * 5.0)).abs() < 1e-6);
}

#[test]
fn backlash_separates_teeth_when_torque_reverses() {
    // Pair spinning with a drive torque that reverses at t = 0.05 s; 50 um backlash.
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("pinion")
            .mass(50.0)
            .inertia_diag([1.0, 0.6, 0.6])
            .angular_velocity([100.0, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("gear")
            .mass(400.0)
            .inertia_diag([32.0, 18.0, 18.0])
            .position([0.0, 0.5, 0.0])
            .angular_velocity([-25.0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("ps", "ground"));
    b.add_marker(Marker::new("gs", "ground").at([0.0, 0.5, 0.0]));
    b.add_connector(RevoluteJoint::new("pj", "ps", "pinion"));
    b.add_connector(RevoluteJoint::new("gj", "gs", "gear"));
    b.add_connector(
        GearMesh::new("mesh", "pinion", "gear", "ground", 0.1, 0.4)
            .line_of_action_stiffness(1e9)
            .line_of_action_damping(1e4)
            .backlash(50e-6),
    );
    b.add_element(Box::new(UserLoad::new("drive", "pinion", |t, _| {
        let tq = if t < 0.05 { 500.0 } else { -500.0 };
        (
            nalgebra::Vector3::zeros(),
            nalgebra::Vector3::new(tq, 0.0, 0.0),
        )
    })));
    b.add_connector(SpeedTorque::new(
        "load",
        "gear",
        "ground",
        TorqueLaw::Linear { c: 50.0 },
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        step: 1e-5,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let log = RefCell::new(Vec::new());
    let mut obs = |model: &Model, _: &Params, st: &State| {
        let f = model
            .element_output(&model.params(), "mesh", "mesh_force_n", st)
            .unwrap();
        let c = model
            .element_output(&model.params(), "mesh", "contact_state", st)
            .unwrap();
        log.borrow_mut().push((st.t, f, c));
        true
    };
    ga.run(&mut s, 0.15, &mut obs).unwrap();
    let log = log.into_inner();
    let drive_before = log
        .iter()
        .filter(|x| x.0 > 0.03 && x.0 < 0.05)
        .all(|x| x.2 == 1.0);
    let separated = log.iter().any(|x| x.0 > 0.05 && x.2 == 0.0);
    let coast_after = log.iter().filter(|x| x.0 > 0.13).all(|x| x.2 == -1.0);
    eprintln!(
        "drive flank before reversal {drive_before}, separation seen {separated}, coast flank at end {coast_after}"
    );
    assert!(drive_before && separated && coast_after);
    // never tensile: the drive-flank force is >= 0 and the coast-flank force <= 0 in the
    // signed convention (mesh_force_n = F_drive - F_coast), and zero when separated
    for &(_, f, c) in &log {
        match c as i32 {
            0 => assert_eq!(f, 0.0),
            1 => assert!(f >= 0.0),
            -1 => assert!(f <= 0.0),
            _ => {}
        }
    }
}
