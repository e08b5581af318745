//! Single damped oscillators: a rigid body on one 6-DOF bushing at its centre of mass is six
//! uncoupled oscillators `m x'' + c x' + k x = f`, with the exact modes
//! `w_n = sqrt(k/m)`, `zeta = c / (2 sqrt(k m))` and the exact receptance
//! `H = 1 / (k - m w^2 + i c w)` (any vibration text, e.g. Inman, Engineering Vibration,
//! ch. 1-2), whose peak is at `w_n sqrt(1 - 2 zeta^2)` with height
//! `1 / (2 zeta sqrt(1 - zeta^2) k)`.

use driveline::prelude::*;
use driveline::solvers::frequency_response::{FrfMethod, FrfOptions, HarmonicLoad, Response};
use driveline::solvers::linearize::{LinearError, LinearizeOptions};
use driveline::solvers::modal::{ModalMethod, ModalOptions, ModeKind};
use nalgebra::Complex;
use std::f64::consts::PI;

const M: f64 = 10.0;
const J: [f64; 3] = [0.2, 0.3, 0.4];
const K: [f64; 6] = [1e6, 2e6, 3e6, 1e4, 2e4, 3e4];
const C: [f64; 6] = [200.0, 150.0, 900.0, 2.0, 4.0, 1.0];

fn model() -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("mass").mass(M).inertia_diag(J));
    b.add_marker(Marker::new("seat", "ground"));
    b.add_connector(
        Bushing::new("spring", "seat", "mass")
            .stiffness_diag(K)
            .damping_diag(C),
    );
    b.compile().unwrap()
}

fn inertia(i: usize) -> f64 {
    if i < 3 { M } else { J[i - 3] }
}

#[test]
fn damped_modes_are_exact() {
    let m = model();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    assert_eq!(lin.n_reduced(), 6);
    assert!(!lin.is_undamped());
    let set = ModalOptions::default().modes(&lin).unwrap();
    assert_eq!(set.method, ModalMethod::Damped);
    assert_eq!(set.modes.len(), 6);
    let mut worst: f64 = 0.0;
    for mode in &set.modes {
        assert_eq!(mode.kind, ModeKind::Oscillatory);
        // the DOF it lives in
        let i = (0..6)
            .max_by(|&a, &b| mode.shape[a].norm().total_cmp(&mode.shape[b].norm()))
            .unwrap();
        let wn = (K[i] / inertia(i)).sqrt();
        let zeta = C[i] / (2.0 * (K[i] * inertia(i)).sqrt());
        let e_f = (mode.natural_frequency_hz - wn / (2.0 * PI)).abs() / (wn / (2.0 * PI));
        let e_d = (mode.frequency_hz - wn * (1.0 - zeta * zeta).sqrt() / (2.0 * PI)).abs()
            / (wn / (2.0 * PI));
        let e_z = (mode.damping_ratio - zeta).abs() / zeta;
        eprintln!(
            "dof {i}: {:.6} Hz (exact {:.6}), zeta {:.6e} (exact {:.6e}); errors {e_f:.1e} {e_d:.1e} {e_z:.1e}",
            mode.natural_frequency_hz,
            wn / (2.0 * PI),
            mode.damping_ratio,
            zeta
        );
        worst = worst.max(e_f).max(e_d).max(e_z);
        // all its energy in the one bushing and the one body
        assert!((mode.strain_fraction("spring") - 1.0).abs() < 1e-12);
        assert!((mode.kinetic_fraction("mass") - 1.0).abs() < 1e-12);
    }
    eprintln!("worst relative error {worst:.2e}");
    // Tolerance 1e-10: a 12x12 balanced eigenproblem with well-separated eigenvalues is
    // accurate to ~1e-14 relative; 1e-10 leaves room without hiding a wrong formula
    // (a wrong zeta or a missing kinematic term would be O(1) or O(zeta^2) = 1e-4).
    assert!(worst < 1e-10);
}

#[test]
fn undamped_modes_are_exact() {
    let m = model();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    let set = ModalOptions {
        method: ModalMethod::Undamped,
        ..Default::default()
    }
    .modes(&lin)
    .unwrap();
    let mut exact: Vec<f64> = (0..6)
        .map(|i| (K[i] / inertia(i)).sqrt() / (2.0 * PI))
        .collect();
    exact.sort_by(f64::total_cmp);
    for (mode, f) in set.modes.iter().zip(&exact) {
        let e = (mode.natural_frequency_hz - f).abs() / f;
        eprintln!("{:.9} Hz vs {f:.9} Hz: {e:.1e}", mode.natural_frequency_hz);
        // Tolerance 1e-12: symmetric generalized eigen of a diagonal pencil.
        assert!(e < 1e-12);
        assert_eq!(mode.damping_ratio, 0.0);
    }
}

#[test]
fn receptance_and_bushing_force_match_closed_form() {
    let m = model();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    let load = HarmonicLoad::force("mass", [1.0, 0.0, 0.0], LoadFrame::Global)
        .amplitude(100.0)
        .phase(0.3);
    let resp = [
        Response::dof("mass", 0),
        Response::element("spring", "force_x_n"),
        Response::displacement("mass", [1.0, 0.0, 0.0]),
    ];
    let freqs = [0.0, 10.0, 50.0, 50.329, 80.0, 400.0];
    for method in [FrfMethod::Sparse, FrfMethod::Dense] {
        let opts = FrfOptions {
            method,
            ..Default::default()
        };
        let frf = opts
            .response(&m, &lin, std::slice::from_ref(&load), &resp, &freqs)
            .unwrap();
        let (mut e_x, mut e_f) = (0.0f64, 0.0f64);
        for (k, f) in freqs.iter().enumerate() {
            let w = 2.0 * PI * f;
            let h = Complex::from_polar(100.0, 0.3) / Complex::new(K[0] - M * w * w, C[0] * w);
            let force = -h * Complex::new(K[0], C[0] * w);
            let x = frf.responses[0].values[k];
            e_x = e_x.max((x - h).norm() / h.norm());
            e_x = e_x.max((frf.responses[2].values[k] - h).norm() / h.norm());
            e_f = e_f.max((frf.responses[1].values[k] - force).norm() / force.norm());
        }
        eprintln!("{method:?}: receptance error {e_x:.2e}, bushing force error {e_f:.2e}");
        // Tolerance 1e-12 for the direct solve (one complex division per DOF); 1e-7 for the
        // bushing force, whose gradient is a central difference with h = 1e-6 m (round-off
        // eps |F| / h on the zero preload, truncation zero for a linear bushing).
        assert!(e_x < 1e-12);
        assert!(e_f < 1e-7);
    }
}

#[test]
fn receptance_peak_is_at_the_damped_mode() {
    let m = model();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    let set = ModalOptions::default().modes(&lin).unwrap();
    let mode = set
        .modes
        .iter()
        .find(|md| md.shape[0].norm() > 0.5 * md.shape.iter().map(|v| v.norm()).fold(0.0, f64::max))
        .unwrap();
    let (s, zeta) = (mode.eigenvalue, mode.damping_ratio);
    let load = HarmonicLoad::force("mass", [1.0, 0.0, 0.0], LoadFrame::Global);
    let mag = |f: f64| {
        FrfOptions::default()
            .response(
                &m,
                &lin,
                std::slice::from_ref(&load),
                &[Response::dof("mass", 0)],
                &[f],
            )
            .unwrap()
            .responses[0]
            .magnitude[0]
    };
    // golden-section search for the peak between 0.9 and 1.1 f_n
    let fn_hz = mode.natural_frequency_hz;
    let (mut a, mut b) = (0.9 * fn_hz, 1.1 * fn_hz);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..80 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if mag(c) > mag(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let f_peak = 0.5 * (a + b);
    let expected = s.norm() * (1.0 - 2.0 * zeta * zeta).sqrt() / (2.0 * PI);
    let h_peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt() * K[0]);
    let (e_f, e_h) = (
        (f_peak - expected).abs() / expected,
        (mag(f_peak) - h_peak).abs() / h_peak,
    );
    eprintln!(
        "peak {f_peak:.6} Hz vs w_n sqrt(1 - 2 zeta^2) = {expected:.6} Hz ({e_f:.1e}); height error {e_h:.1e}"
    );
    // Tolerance 1e-6 on the location: the golden search stops at ~1e-8 of the bracket, but
    // the peak is flat (|H| changes by ~(df/f)^2 / zeta^2), so its location is determined to
    // ~sqrt(eps) zeta = 1e-9 only; the height is second order in that error.
    assert!(e_f < 1e-6);
    assert!(e_h < 1e-10);
}

#[test]
fn bad_inputs_are_typed_errors() {
    let m = model();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    let err = FrfOptions::default()
        .response(
            &m,
            &lin,
            &[HarmonicLoad::force(
                "nowhere",
                [1.0, 0.0, 0.0],
                LoadFrame::Global,
            )],
            &[Response::dof("mass", 0)],
            &[1.0],
        )
        .unwrap_err();
    assert!(
        matches!(err, LinearError::Unknown { kind: "marker", .. }),
        "{err}"
    );
    let err = FrfOptions::default()
        .response(
            &m,
            &lin,
            &[HarmonicLoad::force(
                "mass",
                [0.0, 0.0, 0.0],
                LoadFrame::Global,
            )],
            &[Response::dof("mass", 0)],
            &[1.0],
        )
        .unwrap_err();
    assert!(matches!(err, LinearError::InvalidInput(_)), "{err}");
    let err = FrfOptions::default()
        .response(
            &m,
            &lin,
            &[HarmonicLoad::force(
                "mass",
                [1.0, 0.0, 0.0],
                LoadFrame::Global,
            )],
            &[Response::element("spring", "no_such_output")],
            &[1.0],
        )
        .unwrap_err();
    assert!(err.to_string().contains("force_x_n"), "{err}");
    let err = ModalOptions {
        max_frequency_hz: Some(-1.0),
        ..Default::default()
    }
    .modes(&lin)
    .unwrap_err();
    assert!(matches!(err, LinearError::InvalidInput(_)));
    // a state of another model
    let other = driveline::reference::GearPair::benchmark()
        .builder()
        .compile()
        .unwrap();
    let err = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&other))
        .unwrap_err();
    assert!(matches!(err, LinearError::StateMismatch(_)));
}
