//! Adaptive step-size control of the generalized-alpha integrator against the closed form
//! of a damped oscillator: the error follows the tolerance, the step grows as the motion
//! decays, and a load step makes it shrink again.

use driveline::model::Params;
use driveline::prelude::*;
use driveline::reference::oscillator::BushingOscillator;
use driveline::solvers::transient::{AdaptiveStep, GeneralizedAlpha, TransientOptions};
use nalgebra::Vector3;

const M: f64 = 100.0;
const K: f64 = 1e6;
const ZETA: f64 = 0.05;
const X0: f64 = 1e-3;

const OSC: BushingOscillator = BushingOscillator {
    mass: M,
    stiffness: K,
    zeta: ZETA,
};

/// 100 kg on a bushing to ground, released from 1 mm: omega_n = 100 rad/s, zeta = 0.05;
/// optionally a 1 kN step load along x at `load_at`.
fn model(load_at: Option<f64>) -> Model {
    let mut b = OSC.builder();
    if let Some(t1) = load_at {
        // 1 kN along x switched on at t1 (a user closure load)
        b.add_element(Box::new(UserLoad::new("kick", "attach", move |t, _| {
            let f = if t >= t1 { 1e3 } else { 0.0 };
            (Vector3::new(f, 0.0, 0.0), Vector3::zeros())
        })));
    }
    b.compile().unwrap()
}

fn exact(t: f64) -> f64 {
    OSC.exact(t, X0)
}

struct Run {
    max_error: f64,
    steps: usize,
    /// (t, h) of every accepted step.
    steps_taken: Vec<(f64, f64)>,
}

fn run(m: &Model, tol: f64, t_end: f64, reference: impl Fn(f64) -> f64) -> Run {
    let mut s = State::initial(m);
    s.rigid[0].position.x = X0;
    let opts = TransientOptions {
        step: 1e-5,
        rho_inf: 0.9,
        abs_tol: 1e-14,
        rel_tol: 1e-12,
        adaptive: Some(AdaptiveStep {
            abs_tol: tol,
            rel_tol: 0.0,
            h_min: 1e-9,
            h_max: 5e-3,
        }),
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let (mut err, mut last_t) = (0.0f64, 0.0);
    let mut taken = Vec::new();
    let mut obs = |_: &Model, _: &Params, st: &State| {
        err = err.max((st.rigid[0].position.x - reference(st.t)).abs());
        taken.push((st.t, st.t - last_t));
        last_t = st.t;
        true
    };
    let stats = ga.run(&mut s, t_end, &mut obs).unwrap();
    Run {
        max_error: err,
        steps: stats.steps,
        steps_taken: taken,
    }
}

#[test]
fn error_follows_the_tolerance() {
    let m = model(None);
    let coarse = run(&m, 1e-8, 0.3, exact);
    let fine = run(&m, 1e-10, 0.3, exact);
    eprintln!(
        "tol 1e-8: {} steps, max error {:.3e} m; tol 1e-10: {} steps, max error {:.3e} m",
        coarse.steps, coarse.max_error, fine.steps, fine.max_error
    );
    // The local error is O(h^3) and the controller keeps it at the tolerance, so steps
    // grow as tol^(-1/3): 100x tighter needs about 100^(1/3) = 4.6x the steps (3..7 allows
    // for the start-up and the rounding of the last step).
    let ratio = fine.steps as f64 / coarse.steps as f64;
    assert!((3.0..7.0).contains(&ratio), "step ratio {ratio}");
    // The global error is the accumulated local error, so it shrinks too (by about
    // 100^(2/3) = 21 for a second-order method); at least 10x.
    assert!(fine.max_error * 10.0 < coarse.max_error);
    // and stays a small fraction of the amplitude
    assert!(coarse.max_error < 1e-2 * X0, "{}", coarse.max_error);
}

#[test]
fn step_grows_as_the_motion_decays_and_shrinks_at_a_load_step() {
    let t1 = 0.5;
    let m = model(Some(t1));
    // After t1 the static offset is F/K = 1 mm and the kick rings down like the release.
    let reference = |t: f64| {
        if t < t1 {
            exact(t)
        } else {
            exact(t) + 1e3 / K * (1.0 - exact(t - t1) / X0)
        }
    };
    let r = run(&m, 1e-9, 1.0, reference);
    let h_at = |a: f64, b: f64| {
        r.steps_taken
            .iter()
            .filter(|(t, _)| *t > a && *t <= b)
            .map(|(_, h)| *h)
            .fold(f64::NAN, f64::min)
    };
    let (early, late, after) = (h_at(0.01, 0.05), h_at(0.4, 0.5), h_at(t1, t1 + 0.02));
    eprintln!(
        "{} steps; smallest h: {early:.3e} s early, {late:.3e} s before the kick, {after:.3e} s after; max error {:.3e} m",
        r.steps, r.max_error
    );
    // By t = 0.4 s the motion has decayed by exp(-zeta wn 0.4) = exp(-2): the step must
    // have grown by more than the third root of that (the controller's exponent).
    assert!(late > 1.5 * early, "{late} vs {early}");
    // The load step (a discontinuity in acceleration) forces small steps again.
    assert!(after < 0.5 * late, "{after} vs {late}");
    assert!(r.max_error < 1e-2 * X0, "{}", r.max_error);
}
