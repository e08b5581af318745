//! Frequency response of a constraint reaction (a Lagrange multiplier): a hub on a rigid
//! (revolute) bearing at x = 0, an overhung disk joined to it by a shaft bushing and carried
//! by a resilient bearing (bushing) at x = 1 m, loaded laterally at x = 1.5 m. The rigid
//! bearing's reaction is statically indeterminate (it depends on the stiffness split), so
//! it is a real test of the multiplier rows of the response.
//!
//! Independent values: the static influence `(R(F + dF) - R(F)) / dF` from two nonlinear
//! static solves, and the harmonic part of a time integration (generalized-alpha) after the
//! free motion has decayed.

use driveline::model::{Model, Params};
use driveline::prelude::*;
use driveline::solvers::frequency_response::{
    FrfMethod, FrfOptions, HarmonicLoad, Response, ZeroResponse,
};
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::statics::StaticOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{Complex, Vector3};
use std::cell::RefCell;
use std::f64::consts::PI;

/// The model, with `extra` loads added at the tip marker.
fn rotor(extra: impl FnOnce(&mut ModelBuilder)) -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("hub")
            .mass(40.0)
            .inertia_diag([0.8, 1.5, 1.5])
            .position([0.25, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("disk")
            .mass(120.0)
            .inertia_diag([6.0, 3.5, 3.5])
            .position([1.2, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("g0", "ground").at([0.0, 0.0, 0.0]));
    b.add_marker(Marker::new("h0", "hub").at([0.0, 0.0, 0.0]));
    b.add_marker(Marker::new("h1", "hub").at([0.5, 0.0, 0.0]));
    b.add_marker(Marker::new("d1", "disk").at([0.5, 0.0, 0.0]));
    b.add_marker(Marker::new("g2", "ground").at([1.0, 0.0, 0.0]));
    b.add_marker(Marker::new("d2", "disk").at([1.0, 0.0, 0.0]));
    b.add_marker(Marker::new("tip", "disk").at([1.5, 0.0, 0.0]));
    b.add_connector(RevoluteJoint::new("rigid_bearing", "g0", "h0"));
    // damping on every direction: the free motion decays within the integration
    b.add_connector(
        Bushing::new("shaft", "h1", "d1")
            .stiffness_diag([5e8, 2e7, 2e7, 2e6, 4e6, 4e6])
            .damping_diag([2e4, 4e3, 4e3, 4e2, 6e2, 6e2]),
    );
    b.add_connector(
        Bushing::new("aft_bearing", "g2", "d2")
            .stiffness_diag([1e7, 8e6, 8e6, 1e5, 1e5, 1e5])
            .damping_diag([2e3, 3e3, 3e3, 1e2, 1e2, 1e2]),
    );
    extra(&mut b);
    b.compile().unwrap()
}

fn static_reaction(f: f64) -> f64 {
    let m = rotor(|b| {
        b.add_connector(ConstantLoad::force(
            "push",
            "tip",
            [0.0, 0.0, f],
            LoadFrame::Global,
        ));
    });
    let mut s = State::initial(&m);
    StaticOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    m.element_output(&m.params(), "rigid_bearing", "reaction_z_n", &s)
        .unwrap()
}

fn responses() -> Vec<Response> {
    vec![
        Response::element("rigid_bearing", "reaction_z_n"),
        Response::element("rigid_bearing", "reaction_moment_y_nm"),
        Response::element("aft_bearing", "force_z_n"),
        // a lateral load does not reach the axial reaction (linear model, no preload)
        Response::element("rigid_bearing", "reaction_x_n"),
    ]
}

#[test]
fn constraint_reaction_tends_to_the_static_influence() {
    let m = rotor(|_| {});
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    let load = HarmonicLoad::force("tip", [0.0, 0.0, 1.0], LoadFrame::Global);
    // the static influence by differences of two nonlinear static solves (1 N on a preload
    // of 1 kN: the geometric nonlinearity is ~ the rotation, 1e-8 rad)
    let (f0, df) = (1e3, 1.0);
    let influence = (static_reaction(f0 + df) - static_reaction(f0)) / df;
    eprintln!("static influence of the rigid bearing's reaction: {influence:.12}");
    assert!(influence.abs() > 0.1, "a real share of the load");
    for method in [FrfMethod::Sparse, FrfMethod::Dense] {
        let opts = FrfOptions {
            method,
            ..FrfOptions::default()
        };
        let r = opts
            .response(&m, &lin, &[load.clone()], &responses(), &[0.0, 1e-4])
            .unwrap();
        let c = &r.responses[0];
        assert!(c.zero.is_none());
        for (k, y) in c.values.iter().enumerate() {
            let rel = (y - influence).norm() / influence.abs();
            eprintln!(
                "{method:?} at {} Hz: Y = {y:.12}, relative error {rel:.2e}",
                r.frequencies_hz[k]
            );
            // 1e-6: the difference quotient carries the load's nonlinearity (~1e-8) and
            // the static solve's tolerance; at 0.1 mHz the response differs from the
            // static one by the damping term i w c / k ~ 2e-7 (damping over stiffness of
            // the bearings ~4e-4 s)
            assert!(rel < 1e-6, "{method:?}: {rel:.2e}");
        }
        let zero = &r.responses[3];
        assert_eq!(zero.zero, Some(ZeroResponse::NotExcited), "{zero:?}");
    }
    // the two solvers agree to round-off at a resonance-rich frequency too
    let f = [7.0, 23.0];
    let a = FrfOptions::default()
        .response(&m, &lin, &[load.clone()], &responses(), &f)
        .unwrap();
    let b = FrfOptions {
        method: FrfMethod::Dense,
        ..FrfOptions::default()
    }
    .response(&m, &lin, &[load], &responses(), &f)
    .unwrap();
    for (ca, cb) in a.responses.iter().zip(&b.responses) {
        assert_eq!(ca.zero, cb.zero, "{}", ca.name);
        if ca.zero.is_some() {
            continue; // round-off on both sides
        }
        for (ya, yb) in ca.values.iter().zip(&cb.values) {
            let scale = ya.norm().max(1e-12);
            assert!((ya - yb).norm() < 1e-8 * scale, "{}: {ya} vs {yb}", ca.name);
        }
    }
}

#[test]
fn constraint_reaction_agrees_with_a_time_integration() {
    let f_hz = 5.0;
    let w = 2.0 * PI * f_hz;
    let amp = 100.0;
    let base = rotor(|_| {});
    let lin = LinearizeOptions::default()
        .linearize(&base, &base.params(), &State::initial(&base))
        .unwrap();
    let load = HarmonicLoad::force("tip", [0.0, 0.0, 1.0], LoadFrame::Global).amplitude(amp);
    let frf = FrfOptions::default()
        .response(&base, &lin, &[load], &responses()[..3], &[f_hz])
        .unwrap();
    let forced = rotor(|b| {
        b.add_element(Box::new(UserLoad::new("shaker", "tip", move |t, _| {
            (
                Vector3::new(0.0, 0.0, amp * (w * t).cos()),
                Vector3::zeros(),
            )
        })));
    });
    let mut s = State::initial(&forced);
    let h = 1e-4;
    let opts = TransientOptions {
        step: h,
        rho_inf: 1.0,
        abs_tol: 1e-14,
        rel_tol: 1e-12,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&forced, &forced.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    // the least damped mode decays at zeta w >= 3 1/s: after 6 s the free motion is below
    // 1e-7 of the forced one; then 10 whole periods are transformed
    let periods = 10.0;
    let t_end = 8.0;
    let t_fit = t_end - periods / f_hz;
    let outputs = [
        ("rigid_bearing", "reaction_z_n"),
        ("rigid_bearing", "reaction_moment_y_nm"),
        ("aft_bearing", "force_z_n"),
    ];
    let samples = RefCell::new(Vec::new());
    let mut obs = |m: &Model, _: &Params, st: &State| {
        if st.t >= t_fit - 0.5 * h {
            let mut row = vec![st.t];
            for (e, q) in outputs {
                row.push(m.element_output(&m.params(), e, q, st).unwrap());
            }
            samples.borrow_mut().push(row);
        }
        true
    };
    ga.run(&mut s, t_end, &mut obs).unwrap();
    let samples = samples.into_inner();
    // one-frequency DFT over whole periods (trapezoid rule in t: exact for the
    // trigonometric polynomial of the steady response), y = Re(Y e^{i w t})
    let dft = |col: usize| -> Complex<f64> {
        let mut acc = Complex::new(0.0, 0.0);
        for p in samples.windows(2) {
            let (t0, t1) = (p[0][0], p[1][0]);
            let g = |r: &Vec<f64>| Complex::from_polar(r[col], -w * r[0]);
            acc += (g(&p[0]) + g(&p[1])) * (0.5 * (t1 - t0));
        }
        let span = samples.last().unwrap()[0] - samples[0][0];
        acc * (2.0 / span)
    };
    let span = samples.last().unwrap()[0] - samples[0][0];
    assert!(
        ((span * f_hz) - periods).abs() < 1e-6,
        "whole periods: {span}"
    );
    for (k, (e, q)) in outputs.iter().enumerate() {
        let y_frf = frf.responses[k].values[0];
        let y_ti = dft(k + 1);
        let rel = (y_frf - y_ti).norm() / y_frf.norm();
        eprintln!(
            "{e} {q}: FRF {:.6} at {:.3} deg, integration {:.6} at {:.3} deg, relative {rel:.2e}",
            y_frf.norm(),
            y_frf.arg().to_degrees(),
            y_ti.norm(),
            y_ti.arg().to_degrees()
        );
        // 1e-3: the integrator's phase error (w h)^2 / 12 ~ 1e-6 and the decayed free
        // motion ~ 1e-7 leave a wide margin; the bound is the issue's
        assert!(rel < 1e-3, "{e} {q}: {rel:.2e}");
    }
}
