//! Campbell orders and critical speeds against crossings computed independently, and the
//! onset speed of instability.
//!
//! 1. A gyroscopic disk on one bushing (tilt stiffness `k_t`, `Jp / Jt = 1.6`, the other
//!    directions stiff): the tilt whirl frequencies are `w = -+ a Omega + sqrt((a Omega)^2 +
//!    w0^2)` with `a = Jp / (2 Jt)` (Lalanne & Ferraris, Rotordynamics Prediction in
//!    Engineering, 2nd ed., ch. 2: the disk's equations with the gyroscopic couple). Orders
//!    0.5x, 3x and 7x: each crossing found by bisection on the closed form.
//! 2. The gear pair (pinion reference): the mesh order (20 teeth x pinion) and 3x of the
//!    gear (a body turning 4 x slower): crossings by bisection on direct modal solves at
//!    single speeds.
//! 3. The onset of instability on tracks with a known growth rate.

use driveline::prelude::*;
use driveline::reference::GearPair;
use driveline::solvers::campbell::{
    CampbellOptions, ExcitationOrder, ModeTrack, TrackPoint, scaled_state, stability,
};
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalMethod, ModalOptions, MotionKind, Whirl};
use driveline::solvers::steady::SteadyOptions;
use nalgebra::{Matrix6, Vector6};
use std::f64::consts::PI;

const MASS: f64 = 25.0;
const JT: f64 = 0.5;
const JP: f64 = 0.8;
const F0: f64 = 22.0; // tilt natural frequency at rest (Hz)

fn disk() -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("disk")
            .mass(MASS)
            .inertia_diag([JP, JT, JT])
            .angular_velocity([100.0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("seat", "ground"));
    let kt = JT * (2.0 * PI * F0).powi(2);
    // translations stiff (above 400 Hz): they stay out of the sweep's range
    let kx = MASS * (2.0 * PI * 450.0).powi(2);
    let k = Matrix6::from_diagonal(&Vector6::new(kx, 1.1 * kx, 1.2 * kx, 0.0, kt, kt));
    b.add_connector(
        Bushing::new("bearing", "seat", "disk")
            .stiffness(k)
            .free_spin(0),
    );
    b.compile().unwrap()
}

/// Forward (`sign = 1`) or backward (`-1`) tilt whirl (Hz) at spin `spin_hz`.
fn whirl(spin_hz: f64, sign: f64) -> f64 {
    let a = JP / (2.0 * JT) * spin_hz;
    sign * a + (a * a + F0 * F0).sqrt()
}

/// Zero of `g` in `[a, b]` by bisection (g(a) g(b) <= 0).
fn bisect(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let ga = g(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (g(m) > 0.0) == (ga > 0.0) {
            a = m;
        } else {
            b = m;
        }
        if b - a < 1e-12 * b.abs().max(1.0) {
            break;
        }
    }
    0.5 * (a + b)
}

#[test]
fn critical_speeds_of_any_order_match_the_closed_form_crossings() {
    let model = disk();
    let base = State::initial(&model);
    let (n_max, n_speeds) = (6000.0, 121);
    let mut opts = CampbellOptions::new("disk", CampbellOptions::rpm_range(0.0, n_max, n_speeds));
    opts.modal.max_frequency_hz = Some(300.0);
    let multiples = [0.5, 3.0, 7.0];
    opts.orders = multiples
        .iter()
        .map(|k| ExcitationOrder::harmonic("disk", *k))
        .collect();
    let d = opts.run(&model, &model.params(), &base).unwrap();
    let dn = n_max / (n_speeds - 1) as f64;
    let mut checked = 0;
    for (o, k) in d.orders.iter().zip(multiples) {
        for (sign, w) in [(1.0, Whirl::Forward), (-1.0, Whirl::Backward)] {
            // the exact crossing: whirl(n / 60) = k n / 60
            let g = |n: f64| whirl(n / 60.0, sign) - k * n / 60.0;
            if g(n_max) > 0.0 {
                continue; // no crossing in the sweep
            }
            let exact = bisect(g, 0.0, n_max);
            let found: Vec<_> = d
                .critical_speeds
                .iter()
                .filter(|c| c.order == o.order.label && c.whirl == w)
                .collect();
            assert_eq!(found.len(), 1, "{} {w:?}: {found:?}", o.order.label);
            let c = found[0];
            // linear interpolation of a curved track: error <= dn^2 max|f''| / 8 in
            // frequency, over the slope difference in speed; f'' of the closed form
            // (per rpm^2) is largest at rest: a^2 / F0 / 3600
            let a = JP / (2.0 * JT);
            let curvature = a * a / F0 / 3600.0;
            let slope = (k / 60.0 - sign * a / 60.0).abs().min(k / 60.0);
            let bound = dn * dn * curvature / 8.0 / slope;
            let err = (c.speed_rpm - exact).abs();
            eprintln!(
                "{} {w:?}: Campbell {:.4} rpm, closed form {exact:.4} rpm, error {err:.2e} (bound {bound:.2e}), {:.4} Hz, {:?}",
                o.order.label, c.speed_rpm, c.frequency_hz, c.motion_kind
            );
            assert!(err <= bound.max(1e-9 * exact), "{err} > {bound}");
            assert_eq!(c.motion_kind, MotionKind::Lateral);
            assert!((c.frequency_hz - k * c.speed_rpm / 60.0).abs() < 1e-9 * c.frequency_hz);
            checked += 1;
        }
    }
    // 0.5x meets neither branch? the backward one falls to ~F0^2/(2 a n): 3x and 7x meet
    // both, 0.5x the backward one only if it gets below 0.5 n / 60
    assert!(checked >= 4, "{checked} crossings checked");
    assert!(d.stability.onset.is_none(), "{:?}", d.stability);
}

#[test]
fn mesh_and_other_body_orders_match_direct_modal_crossings() {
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
    let n_base = base.v[3].abs() * 30.0 / PI;
    let n_max = 8000.0;
    let mut opts = CampbellOptions::new("pinion", CampbellOptions::rpm_range(0.0, n_max, 41));
    opts.orders = vec![
        ExcitationOrder::mesh("mesh 20x pinion", "pinion", 20),
        ExcitationOrder::harmonic("gear", 3.0),
    ];
    let d = opts.run(&model, &model.params(), &base).unwrap();
    assert!(!d.critical_speeds.is_empty());
    // the body speed ratio of the order (gear / pinion = 1/4)
    let ratio = [1.0, 0.25];
    let modal = ModalOptions {
        method: ModalMethod::Damped,
        energies: false,
        ..ModalOptions::default()
    };
    // the oscillatory frequencies at pinion speed n, directly
    let freqs = |n: f64| -> Vec<f64> {
        let st = scaled_state(&base, n / n_base);
        let lin = LinearizeOptions::default()
            .linearize(&model, &model.params(), &st)
            .unwrap();
        modal
            .modes(&lin)
            .unwrap()
            .oscillatory()
            .map(|m| m.frequency_hz)
            .collect()
    };
    let dn = n_max / 40.0;
    let mut worst: f64 = 0.0;
    for c in &d.critical_speeds {
        let k = d
            .orders
            .iter()
            .position(|o| o.order.label == c.order)
            .unwrap();
        let mult = opts.orders[k].multiple * ratio[k];
        // the mode: the direct one nearest the crossing's frequency, followed by frequency
        // continuity inside the bracket of the speed grid
        let lo = (c.speed_rpm / dn).floor() * dn;
        let hi = (lo + dn).min(n_max);
        let f_near = |n: f64| -> f64 {
            freqs(n)
                .into_iter()
                .min_by(|a, b| {
                    (a - c.frequency_hz)
                        .abs()
                        .total_cmp(&(b - c.frequency_hz).abs())
                })
                .unwrap()
        };
        let g = |n: f64| f_near(n) - mult * n / 60.0;
        let exact = if g(lo) * g(hi) <= 0.0 {
            bisect(g, lo, hi)
        } else {
            // the grid point itself (a crossing at a sample)
            if g(lo).abs() < g(hi).abs() { lo } else { hi }
        };
        let err = (c.speed_rpm - exact).abs();
        worst = worst.max(err / exact.max(1.0));
        eprintln!(
            "{} track {}: Campbell {:.4} rpm ({:.2} rpm of its body), direct {exact:.4} rpm, error {err:.2e}, {:?} {:?}",
            c.order, c.track, c.speed_rpm, c.body_speed_rpm, c.motion_kind, c.whirl
        );
        assert!(
            (c.body_speed_rpm - c.speed_rpm * ratio[k]).abs() < 1e-9 * c.speed_rpm.max(1.0),
            "the order's body speed"
        );
        // the gear pair's frequencies barely move with speed (its gyroscopic terms are
        // small): the interpolation error is ~1e-6 of the speed
        assert!(err < 1e-4 * exact.max(1.0), "{err}");
    }
    eprintln!("worst relative error {worst:.2e}");
}

fn point(f: f64, growth: f64) -> TrackPoint {
    TrackPoint {
        frequency_hz: f,
        natural_frequency_hz: f,
        damping_ratio: -growth / (2.0 * PI * f),
        whirl: Whirl::Forward,
        whirl_ratio: 1.0,
        motion_kind: MotionKind::Lateral,
        mac: 1.0,
        growth_rate_per_s: growth,
        unstable: growth > 1e-9 * 2.0 * PI * f,
    }
}

#[test]
fn onset_of_instability_is_the_zero_of_the_growth_rate() {
    let rpm = CampbellOptions::rpm_range(0.0, 1000.0, 11);
    // growth rate -0.5 + 0.002 n (1/s): zero at 250 rpm; a second track grows from the
    // first speed on
    let t1 = ModeTrack {
        id: 0,
        points: rpm
            .iter()
            .map(|n| Some(point(10.0 + 0.01 * n, -0.5 + 0.002 * n)))
            .collect(),
        whirl: Whirl::Forward,
        motion_kind: MotionKind::Lateral,
    };
    let st = stability(&[t1.clone()], &rpm);
    let o = st.onset.unwrap();
    assert_eq!(o.track, 0);
    assert!(!o.at_sweep_start);
    assert!((o.speed_rpm - 250.0).abs() < 1e-9, "{}", o.speed_rpm);
    assert!((o.frequency_hz - 12.5).abs() < 1e-9);
    let t2 = ModeTrack {
        id: 1,
        points: rpm.iter().map(|_| Some(point(30.0, 0.1))).collect(),
        ..t1.clone()
    };
    let st = stability(&[t1, t2], &rpm);
    assert_eq!(st.unstable_tracks.len(), 2);
    let o = st.onset.unwrap();
    assert_eq!((o.track, o.at_sweep_start, o.speed_rpm), (1, true, 0.0));
}
