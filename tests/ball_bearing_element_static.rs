//! The ball-bearing element in the multibody model against `BallBearing::solve_static`:
//! a shaft on one Table 1 bearing under radial, axial and moment loads, at rest and
//! spinning (the loads do not depend on the spin angle or speed). The element's Jacobian
//! is checked against finite differences in `tests/coupling_jacobians.rs`.

use driveline::elements::bearing::ball_element::BallBearingElement;
use driveline::elements::bearing::hertz_ball::{BallBearing, StaticOptions as BearingStatic};
use driveline::prelude::*;
use driveline::solvers::statics::StaticOptions;
use nalgebra::Vector3;

/// Shaft on bearing `n` with its spin held by a soft torsional spring, loaded at the
/// bearing centre; returns `[dx, dy, dz, ry, rz]` of the equilibrium (tilts as the
/// element reads them, `e_x x b`) and the spin angle.
fn engine(n: usize, load: [f64; 5], spin: f64, start: [f64; 5]) -> [f64; 5] {
    let mut b = ModelBuilder::new();
    // a spherical inertia: no gyroscopic moment for any tilt, so a spin held in statics
    // tests the bearing alone
    b.add_body(
        RigidBody::new("shaft")
            .mass(3.0)
            .inertia_diag([3e-3, 3e-3, 3e-3])
            .angular_velocity([spin, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("housing", "ground"));
    b.add_connector(BallBearingElement::new(
        "bearing",
        "housing",
        "shaft",
        BallBearing::uuv_table1(n).unwrap(),
    ));
    b.add_connector(TorsionalSpring::new("spin", "housing", "shaft", 50.0, 0.0));
    b.add_connector(ConstantLoad::force(
        "f",
        "shaft",
        [load[0], load[1], load[2]],
        LoadFrame::Global,
    ));
    b.add_connector(ConstantLoad::torque(
        "m",
        "shaft",
        [0.0, load[3], load[4]],
        LoadFrame::Global,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    // the engine's static solver is a plain Newton: start it near the equilibrium (the
    // clearance makes the contact stiffness vanish at the centre)
    let node = &m.nodes()[m.node_id("shaft").unwrap().0];
    s.rigid[node.config_offset].position = Vector3::new(start[0], start[1], start[2]);
    s.rigid[node.config_offset].orientation =
        nalgebra::UnitQuaternion::from_scaled_axis(Vector3::new(0.0, -start[4], start[3]));
    StaticOptions {
        max_iterations: 200,
        abs_tol: 1e-15,
    }
    .solve(&m, &m.params(), &mut s)
    .unwrap();
    let p = s.rigid[node.config_offset].position;
    let bx = s.rigid[node.config_offset].orientation * Vector3::x();
    let tilt = Vector3::x().cross(&bx);
    [p.x, p.y, p.z, tilt.y, tilt.z]
}

fn solution(n: usize, load: [f64; 5]) -> [f64; 5] {
    BallBearing::uuv_table1(n)
        .unwrap()
        .solve_static(load, &BearingStatic::default())
        .unwrap()
        .displacement
}

/// 5 % away from the bearing's own solution.
fn near(x: [f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| 1.05 * x[i])
}

fn compare(n: usize, load: [f64; 5], spin: f64, tol: f64) {
    let want = solution(n, load);
    let got = engine(n, load, spin, near(want));
    let scale = want[..3].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tscale = want[3..].iter().fold(1e-12f64, |m, v| m.max(v.abs()));
    let et = (0..3).map(|i| (got[i] - want[i]).abs()).fold(0.0, f64::max) / scale;
    let er = (3..5).map(|i| (got[i] - want[i]).abs()).fold(0.0, f64::max) / tscale;
    eprintln!(
        "bearing #{n}, load {load:?}, spin {spin}: engine {got:?}\n    solve_static {want:?}: rel {et:.1e} / {er:.1e}"
    );
    assert!(
        et < tol && er < tol.max(1e-6),
        "translations {et}, tilts {er}"
    );
}

#[test]
fn radial_and_axial_loads_match_solve_static() {
    // force-only loads: the element's equilibrium is the bearing's exactly; Newton to
    // 1e-15 m on both sides leaves ~1e-10 relative
    compare(1, [0.0, 1000.0, 0.0, 0.0, 0.0], 0.0, 1e-9);
    compare(3, [300.0, 800.0, -400.0, 0.0, 0.0], 0.0, 1e-9);
    compare(4, [-150.0, -200.0, 600.0, 0.0, 0.0], 0.0, 1e-9);
}

#[test]
fn loads_do_not_depend_on_spin() {
    // 2000 rad/s about the axis: the balls sit at fixed azimuths and the tilt is the
    // swing of the axis, so the equilibrium is the one at rest
    let load = [200.0, 500.0, 300.0, 0.0, 0.0];
    let x0 = near(solution(2, load));
    let a = engine(2, load, 0.0, x0);
    let b = engine(2, load, 2000.0, x0);
    for i in 0..5 {
        assert!(
            (a[i] - b[i]).abs() <= 1e-12 * a[i].abs().max(1e-9),
            "{i}: {} vs {}",
            a[i],
            b[i]
        );
    }
}

#[test]
fn moment_load_matches_solve_static() {
    // with a moment the element carries M / cos(psi) (its moments map through the tilt's
    // Jacobian) and the spin spring a second-order twist: relative errors of order psi^2,
    // psi ~ 1e-4 rad here
    compare(1, [0.0, 2000.0, 0.0, 0.0, 15.0], 0.0, 1e-6);
}
