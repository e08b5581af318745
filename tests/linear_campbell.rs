//! Campbell diagrams: MAC tracking through crossings, whirl labels, motion classes, order
//! lines and critical speeds against closed forms.
//!
//! The rotor: a disk (m, Jp = 2 Jt) on one bearing bushing with axial stiffness (50 Hz),
//! unequal lateral stiffnesses (80 Hz in y, 90 Hz in z) and isotropic tilt stiffness
//! (30 Hz at rest). Spin only acts on the tilt (Lalanne & Ferraris, ch. 2), whose forward
//! and backward whirl are, with `w0^2 = k_t / Jt` and `Jp / Jt = 2`,
//! `w_F = Omega + sqrt(Omega^2 + w0^2)`, `w_B = -Omega + sqrt(Omega^2 + w0^2)`.
//! The forward branch rises through the axial (at 16 Hz spin), y (34.375 Hz) and z (40 Hz)
//! modes: sorting by frequency would swap mode identities three times; MAC tracking must
//! not. Critical speeds with 1x and 2x: backward `Omega = w0 / sqrt(3)` (1x) and
//! `w0 / sqrt(8)` (2x); the constant modes at `f / n` exactly.

use driveline::prelude::*;
use driveline::reference::GearPair;
use driveline::solvers::campbell::{CampbellOptions, ExcitationOrder};
use driveline::solvers::linearize::{LinearError, LinearizeOptions};
use driveline::solvers::modal::{ModalOptions, MotionKind, Whirl};
use driveline::solvers::steady::SteadyOptions;
use nalgebra::{Matrix6, Vector6};
use std::f64::consts::PI;

const MASS: f64 = 10.0;
const JT: f64 = 0.1;
const JP: f64 = 0.2;

fn k_of(hz: f64, inertia: f64) -> f64 {
    inertia * (2.0 * PI * hz).powi(2)
}

fn rotor() -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("disk")
            .mass(MASS)
            .inertia_diag([JP, JT, JT])
            .angular_velocity([100.0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("seat", "ground"));
    let k = Matrix6::from_diagonal(&Vector6::new(
        k_of(50.0, MASS),
        k_of(80.0, MASS),
        k_of(90.0, MASS),
        0.0,
        k_of(30.0, JT),
        k_of(30.0, JT),
    ));
    b.add_connector(
        Bushing::new("bearing", "seat", "disk")
            .stiffness(k)
            .free_spin(0),
    );
    b.compile().unwrap()
}

fn forward(spin_hz: f64) -> f64 {
    spin_hz + (spin_hz * spin_hz + 900.0).sqrt()
}
fn backward(spin_hz: f64) -> f64 {
    -spin_hz + (spin_hz * spin_hz + 900.0).sqrt()
}

#[test]
fn tracks_follow_modes_through_crossings_and_critical_speeds_match_closed_form() {
    let m = rotor();
    let base = State::initial(&m);
    let mut opts = CampbellOptions::new("disk", CampbellOptions::rpm_range(0.0, 3600.0, 61));
    opts.modal.max_frequency_hz = Some(150.0);
    opts.orders = vec![
        ExcitationOrder::once_per_revolution("disk"),
        ExcitationOrder::harmonic("disk", 2.0),
    ];
    let d = opts.run(&m, &m.params(), &base).unwrap();
    assert_eq!(d.speeds_rpm.len(), 61);
    assert!(d.rigid_modes.iter().all(|&n| n == 1));
    assert_eq!(
        d.tracks.len(),
        5,
        "{:#?}",
        d.tracks
            .iter()
            .map(|t| t.frequencies_hz())
            .collect::<Vec<_>>()
    );
    let mut seen = Vec::new();
    let mut worst = 0.0f64;
    for t in &d.tracks {
        // every track spans the whole sweep
        assert!(
            t.points.iter().all(|p| p.is_some()),
            "track {} has gaps",
            t.id
        );
        let kind = match (t.motion_kind, t.whirl) {
            (MotionKind::Axial, Whirl::None) => "axial",
            (MotionKind::Lateral, Whirl::Forward) => "forward",
            (MotionKind::Lateral, Whirl::Backward) => "backward",
            (MotionKind::Lateral, Whirl::None) => {
                if t.points[0].unwrap().frequency_hz < 85.0 {
                    "y"
                } else {
                    "z"
                }
            }
            other => panic!("unexpected track class {other:?}"),
        };
        seen.push(kind);
        for (k, p) in t.points.iter().enumerate() {
            let p = p.unwrap();
            let spin = d.speeds_rpm[k] / 60.0;
            let exact = match kind {
                "axial" => 50.0,
                "y" => 80.0,
                "z" => 90.0,
                "forward" => forward(spin),
                _ => backward(spin),
            };
            let e = (p.frequency_hz - exact).abs() / exact;
            worst = worst.max(e);
            if k > 0 && (kind == "forward" || kind == "backward") {
                let expect = if kind == "forward" {
                    Whirl::Forward
                } else {
                    Whirl::Backward
                };
                assert_eq!(p.whirl, expect, "{kind} at {spin} Hz");
            }
            if k > 1 {
                assert!(p.mac > 0.99, "{kind} at {spin} Hz: MAC {}", p.mac);
            }
        }
    }
    seen.sort();
    assert_eq!(seen, ["axial", "backward", "forward", "y", "z"]);
    eprintln!("worst relative frequency error along the tracks {worst:.2e}");
    // Tolerance 1e-10: each point is a closed-form frequency (measured ~1e-15); a tracking
    // error would put another mode's frequency on the track (errors of 10-100 %).
    assert!(worst < 1e-10);

    // critical speeds (disk rpm)
    let crit = |order: &str, class: &str| -> Vec<f64> {
        d.critical_speeds
            .iter()
            .filter(|c| c.order == order)
            .filter(|c| match class {
                "axial" => c.motion_kind == MotionKind::Axial,
                "backward" => c.whirl == Whirl::Backward,
                "forward" => c.whirl == Whirl::Forward,
                _ => c.motion_kind == MotionKind::Lateral && c.whirl == Whirl::None,
            })
            .map(|c| c.speed_rpm)
            .collect()
    };
    for c in &d.critical_speeds {
        eprintln!(
            "{:6} track {} {:?} {:?}: {:.4} rpm, {:.4} Hz",
            c.order, c.track, c.motion_kind, c.whirl, c.speed_rpm, c.frequency_hz
        );
    }
    // interpolation bound for the curved backward branch: dn^2 max|f''| / 8 / |g'|
    // (f'' <= 1/w0 = 0.033 /Hz, |g'| >= 1.5 at the crossings, dn = 1 Hz): 2.8e-3 Hz
    let bound_rpm = 60.0 * 1.0 / 30.0 / 8.0 / 1.5;
    let b1 = crit("1x disk", "backward");
    let b2 = crit("2x disk", "backward");
    assert_eq!(b1.len(), 1);
    assert_eq!(b2.len(), 1);
    let (e1, e2) = (
        (b1[0] - 60.0 * 30.0 / 3f64.sqrt()).abs(),
        (b2[0] - 60.0 * 30.0 / 8f64.sqrt()).abs(),
    );
    eprintln!(
        "backward critical speeds: errors {e1:.2e} rpm (1x), {e2:.2e} rpm (2x); bound {bound_rpm:.2e} rpm"
    );
    assert!(e1 < bound_rpm && e2 < bound_rpm);
    // forward whirl of a disk (Jp > Jt) never meets 1x or 2x
    assert!(crit("1x disk", "forward").is_empty() && crit("2x disk", "forward").is_empty());
    // straight lines: interpolation exact up to round-off
    let a1 = crit("1x disk", "axial");
    let a2 = crit("2x disk", "axial");
    assert_eq!((a1.len(), a2.len()), (1, 1));
    assert!((a1[0] - 3000.0).abs() < 1e-8 && (a2[0] - 1500.0).abs() < 1e-8);
    let mut l2 = crit("2x disk", "lateral");
    l2.sort_by(f64::total_cmp);
    assert_eq!(l2.len(), 2);
    assert!((l2[0] - 2400.0).abs() < 1e-8 && (l2[1] - 2700.0).abs() < 1e-8);
    assert!(crit("1x disk", "lateral").is_empty());
}

#[test]
fn gear_pair_campbell_is_consistent_with_direct_modes_and_serialises() {
    let gp = GearPair::benchmark();
    let model = gp.builder().compile().unwrap();
    let mut base = State::initial(&model);
    base.set_angular_velocity(&model, "pinion", [200.0, 0.0, 0.0])
        .unwrap();
    base.set_angular_velocity(&model, "gear", [-50.0, 0.0, 0.0])
        .unwrap();
    SteadyOptions::default()
        .solve(&model, &model.params(), &mut base)
        .unwrap();
    let n_pinion = base.v[3].abs() * 30.0 / PI;
    // the steady speed is the 5th of 9 speeds
    let speeds = CampbellOptions::rpm_range(0.0, 2.0 * n_pinion, 9);
    let mut opts = CampbellOptions::new("pinion", speeds);
    opts.orders = vec![
        ExcitationOrder::once_per_revolution("gear"),
        ExcitationOrder::mesh("mesh", "pinion", 20),
    ];
    let d = opts.run(&model, &model.params(), &base).unwrap();
    let seq = CampbellOptions {
        parallel: false,
        ..opts.clone()
    }
    .run(&model, &model.params(), &base)
    .unwrap();
    // threads only change the order of floating-point reductions inside faer
    assert_eq!(d.tracks.len(), seq.tracks.len());
    assert_eq!(d.critical_speeds.len(), seq.critical_speeds.len());
    for (a, b) in d.tracks.iter().zip(&seq.tracks) {
        for (p, q) in a.points.iter().zip(&b.points) {
            let (p, q) = (p.unwrap(), q.unwrap());
            assert!((p.frequency_hz - q.frequency_hz).abs() < 1e-10 * q.frequency_hz);
            assert_eq!((p.whirl, p.motion_kind), (q.whirl, q.motion_kind));
        }
    }
    // order lines: 1x gear = pinion / 4, mesh = 20 x pinion
    for (k, n) in d.speeds_rpm.iter().enumerate() {
        let f1 = d.orders[0].frequencies_hz[k];
        let fm = d.orders[1].frequencies_hz[k];
        assert!((f1 - n / 60.0 / 4.0).abs() < 1e-9 * (1.0 + f1));
        assert!((fm - 20.0 * n / 60.0).abs() < 1e-9 * (1.0 + fm));
    }
    // at the steady speed the tracks are the direct modes
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &base)
        .unwrap();
    let direct = ModalOptions::default().modes(&lin).unwrap();
    let mut at: Vec<f64> = d
        .tracks
        .iter()
        .filter_map(|t| t.points[4].map(|p| p.frequency_hz))
        .collect();
    at.sort_by(f64::total_cmp);
    let mut dm: Vec<f64> = direct.oscillatory().map(|m| m.frequency_hz).collect();
    dm.sort_by(f64::total_cmp);
    assert_eq!(at.len(), dm.len());
    for (a, b) in at.iter().zip(&dm) {
        assert!((a - b).abs() < 1e-9 * b, "{a} vs {b}");
    }
    // each critical speed lies on its track and its order line
    for c in &d.critical_speeds {
        let t = &d.tracks[c.track];
        let k = d
            .speeds_rpm
            .windows(2)
            .position(|w| c.speed_rpm >= w[0] && c.speed_rpm <= w[1])
            .unwrap();
        let (a, b) = (t.points[k].unwrap(), t.points[k + 1].unwrap());
        let x = (c.speed_rpm - d.speeds_rpm[k]) / (d.speeds_rpm[k + 1] - d.speeds_rpm[k]);
        let f_track = a.frequency_hz + x * (b.frequency_hz - a.frequency_hz);
        assert!((f_track - c.frequency_hz).abs() < 1e-9 * c.frequency_hz);
        let mult = if c.order == "mesh" { 20.0 } else { 0.25 };
        assert!((c.frequency_hz - mult * c.speed_rpm / 60.0).abs() < 1e-9 * c.frequency_hz);
        assert!(
            (c.body_speed_rpm
                - if c.order == "mesh" {
                    c.speed_rpm
                } else {
                    c.speed_rpm / 4.0
                })
            .abs()
                < 1e-9 * c.speed_rpm
        );
    }
    assert!(!d.critical_speeds.is_empty());
    let json = serde_json::to_string(&d).unwrap();
    let back: driveline::solvers::campbell::CampbellDiagram = serde_json::from_str(&json).unwrap();
    // serde_json parses floats to within 1 ulp (no float_roundtrip feature)
    assert_eq!(back.tracks.len(), d.tracks.len());
    assert_eq!(back.critical_speeds.len(), d.critical_speeds.len());
    for (a, b) in back.critical_speeds.iter().zip(&d.critical_speeds) {
        assert_eq!((a.track, &a.order, a.whirl), (b.track, &b.order, b.whirl));
        assert!((a.speed_rpm - b.speed_rpm).abs() <= 1e-12 * b.speed_rpm);
    }
}

#[test]
fn campbell_rejects_bad_input() {
    let m = rotor();
    let base = State::initial(&m);
    let err = CampbellOptions::new("nobody", vec![0.0, 100.0])
        .run(&m, &m.params(), &base)
        .unwrap_err();
    assert!(matches!(err, LinearError::Unknown { .. }), "{err}");
    let err = CampbellOptions::new("disk", vec![])
        .run(&m, &m.params(), &base)
        .unwrap_err();
    assert!(matches!(err, LinearError::InvalidInput(_)));
    let mut still = base.clone();
    still.v.iter_mut().for_each(|v| *v = 0.0);
    let err = CampbellOptions::new("disk", vec![0.0, 100.0])
        .run(&m, &m.params(), &still)
        .unwrap_err();
    assert!(err.to_string().contains("does not turn"), "{err}");
}
