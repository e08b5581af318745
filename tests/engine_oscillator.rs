//! A mass-spring-damper on a bushing against the closed form, and the observed order of
//! accuracy of the generalized-alpha integrator.

use driveline::model::Params;
use driveline::prelude::*;
use driveline::reference::oscillator::BushingOscillator;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

const M: f64 = 100.0;
const K: f64 = 1e6;
const ZETA: f64 = 0.02;
const X0: f64 = 1e-3;

/// A 100 kg body on a bushing to ground (unloaded at x = 0), released from x0 = 1 mm:
/// omega_n = 100 rad/s, zeta = 0.02. Other directions are stiff and unexcited.
const OSC: BushingOscillator = BushingOscillator {
    mass: M,
    stiffness: K,
    zeta: ZETA,
};

fn model() -> Model {
    OSC.builder().compile().unwrap()
}

fn exact(t: f64) -> f64 {
    OSC.exact(t, X0)
}

/// Largest |x - x_exact| over 0.2 s (three periods) sampled every step.
fn max_error(h: f64, rho: f64) -> f64 {
    let m = model();
    let mut s = State::initial(&m);
    s.rigid[0].position.x = X0;
    let opts = TransientOptions {
        step: h,
        rho_inf: rho,
        abs_tol: 1e-14,
        rel_tol: 1e-12,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let mut err: f64 = 0.0;
    let mut obs = |_: &Model, _: &Params, st: &State| {
        err = err.max((st.rigid[0].position.x - exact(st.t)).abs());
        true
    };
    ga.run(&mut s, 0.2, &mut obs).unwrap();
    err
}

#[test]
fn bushing_oscillator_matches_closed_form() {
    // Tolerance 1e-6 of the amplitude: a second-order method at omega h = 1e-4 has a phase
    // error ~ (omega h)^2 omega t / 12 = 2e-8 * 20 rad, far inside it; a wrong damping or
    // stiffness mapping would be off by percent.
    let e = max_error(1e-6, 0.9);
    eprintln!("max |x - x_exact| / x0 at h = 1e-6: {:.3e}", e / X0);
    assert!(e / X0 < 1e-6);
}

#[test]
fn observed_order_of_accuracy_is_two() {
    let hs = [4e-4, 2e-4, 1e-4];
    let e: Vec<f64> = hs.iter().map(|&h| max_error(h, 0.8)).collect();
    let p1 = (e[0] / e[1]).log2();
    let p2 = (e[1] / e[2]).log2();
    eprintln!("errors {e:?}, observed orders {p1:.3} {p2:.3}");
    // Tolerance: the asymptotic ratio is 4 (order 2); +-0.1 on the exponent allows for the
    // higher-order terms at omega h = 0.01..0.04.
    assert!((p1 - 2.0).abs() < 0.1 && (p2 - 2.0).abs() < 0.1);
}
