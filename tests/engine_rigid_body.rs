//! Rigid-body dynamics on SO(3): a torque-free asymmetric body (energy, angular momentum,
//! the intermediate-axis flip) and orthonormality over long runs.

use driveline::math::rotation::orthonormality_error;
use driveline::model::Params;
use driveline::prelude::*;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{Matrix3, Vector3};

fn free_body(w0: [f64; 3]) -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("body")
            .mass(2.0)
            .inertia_diag([1.0, 2.0, 3.0])
            .angular_velocity(w0),
    );
    b.compile().unwrap()
}

fn energy_momentum(s: &State) -> (f64, Vector3<f64>, Vector3<f64>) {
    let r = s.rigid[0].orientation.to_rotation_matrix().into_inner();
    let js = r * Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0)) * r.transpose();
    let w = Vector3::new(s.v[3], s.v[4], s.v[5]);
    let h = js * w;
    (0.5 * w.dot(&h), h, r.transpose() * w)
}

#[test]
fn torque_free_body_conserves_energy_and_momentum_and_flips() {
    // Spin mainly about the intermediate axis (y) with a small perturbation: the unstable
    // axis. omega h = 2e-4: the trapezoidal-type error of generalized-alpha with
    // rho_inf = 1 is O((omega h)^2) ~ 4e-8 per oscillation and does not accumulate.
    let m = free_body([0.2, 2.0, 0.2]);
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        step: 1e-4,
        rho_inf: 1.0,
        // Newton to round-off: a correction dq leaves a velocity error gamma/(h beta) dq,
        // which would otherwise accumulate over 1e4 steps
        abs_tol: 1e-16,
        rel_tol: 1e-14,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let (e0, h0, _) = energy_momentum(&s);
    let drift = std::cell::Cell::new((0.0f64, 0.0f64, f64::INFINITY));
    let mut obs = |_: &Model, _: &Params, st: &State| {
        let (e, h, wb) = energy_momentum(st);
        let (de, dh, mw) = drift.get();
        drift.set((
            de.max(((e - e0) / e0).abs()),
            dh.max((h - h0).norm() / h0.norm()),
            mw.min(wb.y),
        ));
        true
    };
    // 10^4 steps cannot show a flip at this spin (the first flip comes after ~2 s), so the
    // conservation check runs 10^4 steps and the flip check continues the same run.
    ga.run(&mut s, 1.0, &mut obs).unwrap();
    let (de, dh, _) = drift.get();
    eprintln!("after 1e4 steps: |dE|/E = {de:.3e}, |dH|/|H| = {dh:.3e}");
    // Tolerance 1e-8 relative (issue), met with omega h = 2e-4.
    assert!(de < 1e-8, "energy drift {de:.3e}");
    assert!(dh < 1e-8, "momentum drift {dh:.3e}");
    ga.run(&mut s, 6.0, &mut obs).unwrap();
    let (de, dh, min_wy_body) = drift.get();
    eprintln!("body-frame omega_y reached {min_wy_body:.4} rad/s (starts at +2.0)");
    // The intermediate-axis (Dzhanibekov) flip: body-frame omega_y reverses sign.
    assert!(
        min_wy_body < -1.9,
        "no flip seen: min omega_y = {min_wy_body}"
    );
    // over the whole run, energy and momentum stay bounded
    assert!(de < 1e-7 && dh < 1e-7, "drift over 6 s: {de:.3e} {dh:.3e}");
}

#[test]
fn orientation_stays_orthonormal_over_1e5_steps() {
    // A fast tumbling body (up to 380 rad/s), 10^5 steps: quaternion re-normalisation keeps
    // R^T R = I at round-off (issue: < 1e-12).
    let m = free_body([3.0, 377.0, 5.0]);
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        step: 1e-5,
        rho_inf: 0.9,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let worst = std::cell::Cell::new(0.0f64);
    let mut obs = |_: &Model, _: &Params, st: &State| {
        let r = st.rigid[0].orientation.to_rotation_matrix().into_inner();
        worst.set(worst.get().max(orthonormality_error(&r)));
        true
    };
    let stats = ga.run(&mut s, 1.0, &mut obs).unwrap();
    let worst = worst.get();
    assert_eq!(stats.steps, 100_000);
    eprintln!("max |R^T R - I| over 1e5 steps: {worst:.3e}");
    assert!(worst < 1e-12);
}
