//! A 1500 kg shaft spinning at 3600 rpm for 10 s on two bearing bushings under gravity:
//! reactions equal the static weight shares, the orientation stays orthonormal, the spin
//! angle is omega t. And revolute-joint constraint violation on a spinning chain.

use driveline::math::rotation::orthonormality_error;
use driveline::model::Params;
use driveline::prelude::*;
use driveline::solvers::sensors::{Recorder, SensorSpec};
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::cell::Cell;

const W: f64 = 3600.0 * std::f64::consts::PI / 30.0;

fn shaft() -> Model {
    let mut b = ModelBuilder::new();
    b.gravity([0.0, 0.0, -9.81]);
    // CM at x = 0.2; bearings at x = -0.5 and +1.5: shares 0.65 and 0.35 of the weight
    b.add_body(
        RigidBody::new("shaft")
            .mass(1500.0)
            .inertia_diag([60.0, 900.0, 900.0])
            .position([0.2, 0.0, 0.0])
            .angular_velocity([W, 0.0, 0.0]),
    );
    for (name, x) in [("A", -0.5), ("B", 1.5)] {
        b.add_marker(Marker::new(&format!("case_{name}"), "ground").at([x, 0.0, 0.0]));
        b.add_marker(Marker::new(&format!("journal_{name}"), "shaft").at([x, 0.0, 0.0]));
        let axial = if name == "A" { 1e8 } else { 0.0 };
        b.add_connector(
            Bushing::new(
                &format!("bearing_{name}"),
                &format!("case_{name}"),
                &format!("journal_{name}"),
            )
            .stiffness_diag([axial, 1e9, 1e9, 0.0, 0.0, 0.0])
            .damping_diag([1e4, 1e6, 1e6, 0.0, 0.0, 0.0])
            .free_spin(0),
        );
    }
    b.add_marker(Marker::new("ref", "ground").at([0.2, 0.0, 0.0]));
    b.compile().unwrap()
}

#[test]
fn spinning_shaft_on_bearings_carries_its_weight() {
    let m = shaft();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    let mut rec = Recorder::new(
        &m,
        &[SensorSpec::SpinAngle {
            a: "ref".into(),
            b: "shaft".into(),
        }],
        0.5,
    )
    .unwrap();
    let worst = Cell::new(0.0f64);
    let mut obs = |model: &Model, params: &Params, st: &State| {
        let r = st.rigid[0].orientation.to_rotation_matrix().into_inner();
        worst.set(worst.get().max(orthonormality_error(&r)));
        driveline::model::Observer::observe(&mut rec, model, params, st)
    };
    let stats = ga.run(&mut s, 10.0, &mut obs).unwrap();
    assert_eq!(stats.steps, 100_000);
    let weight = 1500.0 * 9.81;
    let fa = m
        .element_output(&m.params(), "bearing_A", "force_z_n", &s)
        .unwrap();
    let fb = m
        .element_output(&m.params(), "bearing_B", "force_z_n", &s)
        .unwrap();
    // force on the shaft from each bearing: upward shares 0.65 and 0.35 of the weight
    let (ea, eb) = (
        (fa - 0.65 * weight) / (0.65 * weight),
        (fb - 0.35 * weight) / (0.35 * weight),
    );
    eprintln!(
        "bearing A {fa:.6} N (rel. error {ea:.2e}), B {fb:.6} N ({eb:.2e}); orthonormality {:.2e}",
        worst.get()
    );
    // Tolerance 1e-6 relative (issue): the start transient (1.2 kHz, zeta ~ 0.3) has
    // decayed by exp(-2000) after 10 s; what is left is the Newton tolerance.
    assert!(ea.abs() < 1e-6 && eb.abs() < 1e-6);
    assert!(worst.get() < 1e-12);
    let phi = *rec.channel("shaft.spin_angle_rad").unwrap().last().unwrap();
    let t = *rec.time.last().unwrap();
    eprintln!("spin angle {phi:.9} rad vs omega t = {:.9} rad", W * t);
    // Tolerance 1e-9 relative: a bearing transmits no spin torque, so omega is exactly
    // conserved up to the Newton tolerance on the 3770 rad turned.
    assert!(((phi - W * t) / (W * t)).abs() < 1e-9);
}

#[test]
fn revolute_constraints_hold_below_1e10() {
    // An unbalanced rotor (CM 5 mm off its axis) on a revolute joint whose axis is tilted
    // 30 deg, under gravity, spun up to ~250 rad/s by a torque about the axis: the joint
    // reactions rotate and change all the time. Every residual (m and rad) stays below
    // 1e-10 (issue) at every step.
    use nalgebra::{Isometry3, UnitQuaternion, Vector3};
    let tilt = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 30f64.to_radians());
    let axis = tilt * Vector3::x();
    let mut b = ModelBuilder::new();
    b.gravity([0.0, 0.0, -9.81]);
    let cm = Vector3::new(0.3, 0.0, 0.0) + tilt * Vector3::new(0.0, 0.005, 0.0);
    b.add_body(
        RigidBody::new("rotor")
            .mass(300.0)
            .inertia_diag([20.0, 12.0, 12.0])
            .orientation(tilt)
            .position(cm.into()),
    );
    let pose = Isometry3::from_parts(Vector3::new(0.3, 0.0, 0.0).into(), tilt);
    b.add_marker(Marker::new("case", "ground").global_pose(pose));
    b.add_marker(Marker::new("hub", "rotor").global_pose(pose));
    b.add_connector(RevoluteJoint::new("bearing", "case", "hub"));
    b.add_connector(ConstantLoad::torque(
        "drive",
        "hub",
        [5000.0, 0.0, 0.0],
        LoadFrame::Marker,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    let worst = Cell::new(0.0f64);
    let mut ws = driveline::assembly::Workspace::new(&m);
    let mut f = vec![0.0; m.n_dof()];
    let mut p = vec![0.0; m.n_multipliers()];
    let mut obs = |model: &Model, _: &Params, st: &State| {
        driveline::assembly::assemble(model, &model.params(), st, &mut ws, &mut f, &mut p, None);
        worst.set(p.iter().fold(worst.get(), |a, x| a.max(x.abs())));
        true
    };
    ga.run(&mut s, 1.0, &mut obs).unwrap();
    let w = Vector3::new(s.v[3], s.v[4], s.v[5]).dot(&axis);
    eprintln!(
        "largest constraint residual over 1e4 steps: {:.2e} (final speed {w:.1} rad/s)",
        worst.get()
    );
    assert!(w > 200.0);
    assert!(worst.get() < 1e-10);
}
