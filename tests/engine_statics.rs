//! Static deflection of a body on several bushings against K^-1 F, and a user-written
//! connector (cubic hardening spring) against its closed-form equilibrium.

use driveline::prelude::*;
use driveline::solvers::statics::StaticOptions;
use nalgebra::{Isometry3, Matrix6, SMatrix, UnitQuaternion, Vector3, Vector6};

fn skew(a: &Vector3<f64>) -> nalgebra::Matrix3<f64> {
    driveline::math::rotation::skew(a)
}

#[test]
fn body_on_bushings_deflects_by_k_inverse_f() {
    let mounts = [
        (
            [1.0, 0.5, -0.2],
            [0.1, 0.0, 0.3],
            [1e8, 2e8, 3e8, 1e5, 2e5, 3e5],
        ),
        (
            [-1.0, 0.5, -0.2],
            [0.0, 0.4, 0.0],
            [2e8, 1e8, 1e8, 0.0, 0.0, 0.0],
        ),
        (
            [0.0, -0.7, 0.3],
            [0.0, 0.0, 1.0],
            [3e8, 3e8, 1e8, 1e4, 1e4, 1e4],
        ),
        (
            [0.4, 0.1, 0.9],
            [-0.5, 0.2, 0.1],
            [1e8, 1e8, 1e8, 0.0, 0.0, 0.0],
        ),
    ];
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("block")
            .mass(1000.0)
            .inertia_diag([100.0, 150.0, 200.0]),
    );
    let mut k_total = Matrix6::zeros();
    for (i, (p, rpy, k)) in mounts.iter().enumerate() {
        let rot = UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]);
        let pose = Isometry3::from_parts(Vector3::from(*p).into(), rot);
        b.add_marker(Marker::new(&format!("g{i}"), "ground").global_pose(pose));
        b.add_marker(Marker::new(&format!("m{i}"), "block").global_pose(pose));
        b.add_connector(
            Bushing::new(&format!("mount{i}"), &format!("g{i}"), &format!("m{i}"))
                .stiffness_diag(*k),
        );
        // independent assembly: d = R^T (u - p^ theta), theta_m = R^T theta
        let r = rot.to_rotation_matrix().into_inner();
        let pv = Vector3::from(*p);
        let mut t = SMatrix::<f64, 6, 6>::zeros();
        t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r.transpose());
        t.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-r.transpose() * skew(&pv)));
        t.fixed_view_mut::<3, 3>(3, 3).copy_from(&r.transpose());
        k_total += t.transpose() * Matrix6::from_diagonal(&Vector6::from_column_slice(k)) * t;
    }
    let load = Vector6::new(300.0, -200.0, 500.0, 40.0, -10.0, 25.0);
    b.add_connector(ConstantLoad::force(
        "f",
        "block",
        [load[0], load[1], load[2]],
        LoadFrame::Global,
    ));
    b.add_connector(ConstantLoad::torque(
        "t",
        "block",
        [load[3], load[4], load[5]],
        LoadFrame::Global,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let rep = StaticOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let x = k_total.lu().solve(&load).unwrap();
    let u = s.rigid[0].position;
    let th = s.rigid[0].orientation.scaled_axis();
    let got = Vector6::new(u.x, u.y, u.z, th.x, th.y, th.z);
    let err = (got - x).norm() / x.norm();
    eprintln!(
        "static deflection vs K^-1 F: relative error {err:.2e} ({} iterations)",
        rep.iterations
    );
    // Tolerance 1e-6: deflections are ~1e-6 m/rad, so geometric nonlinearity contributes
    // ~1e-6 relative at most; an error in a lever arm or frame would be O(1).
    assert!(err < 1e-6);
}

/// The user connector from the `connector` module documentation.
#[derive(Debug)]
struct CubicSpring {
    name: String,
    a: String,
    b: String,
    k1: f64,
    k3: f64,
}

impl Connector for CubicSpring {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "cubic_spring"
    }
    fn markers(&self) -> Vec<String> {
        vec![self.a.clone(), self.b.clone()]
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let d = k.marker(1).position - k.marker(0).position;
        let f = d * -(T::cst(self.k1) + T::cst(self.k3) * d.dot(&d));
        k.apply_force(out, 1, &f);
        k.apply_force(out, 0, &-f);
    }
}

#[test]
fn user_cubic_spring_reaches_its_closed_form_equilibrium() {
    let (k1, k3, f) = (1e4, 1e10, 2e3);
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("slider").mass(1.0));
    b.add_marker(Marker::new("anchor", "ground"));
    b.add_connector(CubicSpring {
        name: "cubic".into(),
        a: "anchor".into(),
        b: "slider".into(),
        k1,
        k3,
    });
    // hold the other five directions
    b.add_connector(
        Bushing::new("guide", "anchor", "slider").stiffness_diag([0.0, 1e6, 1e6, 1e3, 1e3, 1e3]),
    );
    b.add_connector(ConstantLoad::force(
        "push",
        "slider",
        [f, 0.0, 0.0],
        LoadFrame::Global,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    StaticOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    // Cardano: k3 x^3 + k1 x - f = 0
    let p = k1 / (3.0 * k3);
    let q = f / (2.0 * k3);
    let r = (q * q + p * p * p).sqrt();
    let exact = (q + r).cbrt() + (q - r).cbrt();
    let x = s.rigid[0].position.x;
    eprintln!("cubic spring: x = {x:.12e}, closed form {exact:.12e}");
    // Tolerance 1e-9 relative: Newton converges quadratically with the exact dual-number
    // Jacobian of the user's force law; the cancellation in Cardano's formula is ~1e-12.
    assert!(((x - exact) / exact).abs() < 1e-9);
}
