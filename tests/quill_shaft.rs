//! Quill shaft (beam element between bodies): torsional and bending stiffness vs closed
//! form while both ends spin.

use driveline::elements::beam::QuillShaft;
use driveline::fe::{Material, Section, ShearModel};
use driveline::prelude::*;
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

const L: f64 = 2.0;
const D: f64 = 0.2;
const W: f64 = 75.4; // 720 rpm, the first-reduction gear speed of the reference train

fn section() -> Section {
    Section::solid_circle(D).unwrap()
}

fn material() -> Material {
    Material::new(210e9, 80.8e9, 7850.0).unwrap()
}

/// Gear body at x = 0 on a revolute joint, pinion body at x = -L, joined by the quill.
fn model(pinion_on_joint: bool, damping: f64) -> ModelBuilder {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("gear")
            .mass(3500.0)
            .inertia_diag([1750.0, 950.0, 950.0])
            .angular_velocity([W, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("pinion")
            .mass(if pinion_on_joint { 3000.0 } else { 1.0 })
            .inertia_diag(if pinion_on_joint {
                [185.0, 340.0, 340.0]
            } else {
                [0.1, 0.06, 0.06]
            })
            .position([-L, 0.0, 0.0])
            .angular_velocity([W, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("gear_seat", "ground"));
    b.add_connector(RevoluteJoint::new("gear_bearing", "gear_seat", "gear"));
    if pinion_on_joint {
        b.add_marker(Marker::new("pinion_seat", "ground").at([-L, 0.0, 0.0]));
        b.add_connector(RevoluteJoint::new(
            "pinion_bearing",
            "pinion_seat",
            "pinion",
        ));
    }
    // beam from the gear end towards -x: marker A's x axis points along the beam
    let flip = nalgebra::UnitQuaternion::from_axis_angle(
        &nalgebra::Vector3::z_axis(),
        std::f64::consts::PI,
    );
    b.add_marker(
        Marker::new("quill_a", "gear").global_pose(nalgebra::Isometry3::from_parts(
            nalgebra::Vector3::zeros().into(),
            flip,
        )),
    );
    b.add_marker(
        Marker::new("quill_b", "pinion").global_pose(nalgebra::Isometry3::from_parts(
            nalgebra::Vector3::new(-L, 0.0, 0.0).into(),
            flip,
        )),
    );
    b.add_connector(QuillShaft::new(
        "quill",
        "quill_a",
        "quill_b",
        L,
        section(),
        material(),
        ShearModel::Timoshenko,
        damping,
    ));
    b
}

#[test]
fn quill_torsional_stiffness_while_spinning() {
    // Torque T on the gear, the pinion's speed prescribed: twist = T L / (G J) (closed
    // form), by time integration for 5 s at 720 rpm (60 revolutions; the element's frame
    // co-rotates with the shaft, so the count does not matter).
    let t = 1e5;
    let mut b = model(true, 1e-2);
    b.add_connector(ConstantLoad::torque(
        "drive",
        "gear",
        [t, 0.0, 0.0],
        LoadFrame::Global,
    ));
    b.add_marker(Marker::new("ref", "ground").at([-L, 0.0, 0.0]));
    b.add_connector(SpeedConstraint::new(
        "hold",
        "ref",
        "pinion",
        SpeedProfile::Constant(W),
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    ga.run(&mut s, 5.0, &mut ()).unwrap();
    let twist = m
        .element_output(&m.params(), "quill", "twist_rad", &s)
        .unwrap();
    let sec = section();
    // B (pinion) lags A (gear) about +x, i.e. leads it about A's x axis, which points to -x
    let exact = t * L / (80.8e9 * sec.j());
    let turns = W * 5.0 / (2.0 * std::f64::consts::PI);
    eprintln!("twist after {turns:.0} revolutions: {twist:.9e} rad, closed form {exact:.9e}");
    // Tolerance 1e-6: the torsional vibration (9.6 Hz, beta = 1e-2 s: zeta = 0.3) has
    // decayed after 5 s; the remaining error is the Newton tolerance.
    assert!(((twist - exact) / exact).abs() < 1e-6);
    let tq = m
        .element_output(&m.params(), "quill", "torque_nm", &s)
        .unwrap();
    assert!(((tq.abs() - t) / t).abs() < 1e-6, "torque {tq}");
}

#[test]
fn quill_bending_stiffness_while_spinning() {
    // Cantilever: the gear end held by its joint (spinning), a constant lateral force on
    // the light pinion end. Timoshenko tip deflection F L^3/(3EI) + F L/(k G A), tip
    // rotation F L^2/(2EI). Direct steady state at 720 rpm, no damping (rotating damping
    // would turn the deflection).
    let f = 2e4;
    let mut b = model(false, 0.0);
    b.add_connector(ConstantLoad::force(
        "side",
        "pinion",
        [0.0, f, 0.0],
        LoadFrame::Global,
    ));
    // a speed-dependent load fixes the steady speed (tiny, so it barely twists the quill)
    b.add_connector(SpeedTorque::new(
        "drag",
        "gear",
        "ground",
        TorqueLaw::Linear { c: 1.0 },
    ));
    b.add_connector(ConstantLoad::torque(
        "drive",
        "gear",
        [W, 0.0, 0.0],
        LoadFrame::Global,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let y = s.rigid[1].position.y;
    let sec = section();
    let (e, g) = (210e9, 80.8e9);
    let nu = e / (2.0 * g) - 1.0;
    let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu); // Cowper, solid circle
    let exact = f * L.powi(3) / (3.0 * e * sec.iy()) + f * L / (kappa * g * sec.area());
    let speed = s.node_velocity(&m, m.node_id("gear").unwrap())[3];
    eprintln!("tip deflection {y:.9e} m at {speed:.3} rad/s, closed form {exact:.9e} m");
    // Tolerance 1e-6: the beam element is exact for end loads (cubic Hermite + Timoshenko
    // shear); geometric nonlinearity at a 0.08 mm tip deflection is ~1e-8.
    assert!(((y - exact) / exact).abs() < 1e-6);
    assert!((speed - W).abs() / W < 1e-6);
}
